//! Every exported routine on arbitrary doubles, through the C ABI: IERR is one
//! of the documented codes, negative IERR means NaN outputs, IERR >= 0 means
//! finite outputs, and nothing panics. The grid is the synthetic curved one
//! (tests/common/synthetic.rs), loaded once.
#![no_main]

#[path = "../../tests/common/synthetic.rs"]
mod synthetic;

use libfuzzer_sys::fuzz_target;
use std::sync::Once;
use trampedach::ffi::{self, FInt};

static INIT: Once = Once::new();
static GRID: std::sync::OnceLock<trampedach::Grid> = std::sync::OnceLock::new();

fn load() {
    INIT.call_once(|| {
        let path = std::env::temp_dir().join(format!("trampedach-fuzz-{}.dat", std::process::id()));
        std::fs::write(&path, synthetic::grid_text(synthetic::Form::Curved, synthetic::Alpha::Table1)).unwrap();
        let p = path.to_str().unwrap();
        let mut ierr: FInt = 99;
        // SAFETY: p is a valid string of p.len() bytes, ierr a valid variable.
        unsafe { ffi::ttau_init_(p.as_ptr().cast(), &mut ierr, p.len()) };
        assert_eq!(ierr, 0);
    });
}

fn honest(ierr: FInt, outs: &[f64]) {
    assert!(matches!(ierr, -6..=1), "undocumented IERR {ierr}");
    assert_ne!(ierr, -5, "internal error");
    for v in outs {
        assert!(if ierr < 0 { v.is_nan() } else { v.is_finite() }, "output {v} with IERR {ierr}");
    }
}

fuzz_target!(|data: &[u8]| {
    load();
    if data.len() < 24 {
        return;
    }
    let f = |k: usize| f64::from_le_bytes(data[8 * k..8 * k + 8].try_into().unwrap());
    let (teff, log_g, x) = (f(0), f(1), f(2));
    // Every relation through the Rust API (the C ABI has one per process).
    let grid = GRID.get_or_init(|| {
        trampedach::Grid::parse(&synthetic::grid_text(synthetic::Form::Curved, synthetic::Alpha::Table1), "fuzz").unwrap()
    });
    let code = |r: &Result<(), trampedach::Error>| r.as_ref().err().map_or(0, |e| e.code());
    for rel in trampedach::Relation::ALL {
        let t = grid.ttau(rel);
        let r = t.hopf_q(teff, log_g, x).map(|h| assert!(h.value.q.is_finite() && h.value.dq_dtau.is_finite()));
        assert_ne!(code(&r), -5);
        let r = t.t_of_tau_d(teff, log_g, x).map(|v| {
            let v = v.value;
            assert!(v.t.is_finite() && v.dt_dtau.is_finite() && v.dt_dteff.is_finite() && v.dt_dlog_g.is_finite(), "{v:?}");
        });
        assert_ne!(code(&r), -5);
        let r = t.tau_of_t(teff, log_g, x).map(|v| assert!(v.value > 0.0 && v.value.is_finite(), "tau {}", v.value));
        assert_ne!(code(&r), -5);
    }
    let (mut a, mut b, mut ierr) = (0.0, 0.0, 0 as FInt);
    // A constant opacity: the atmosphere's own arithmetic is what is fuzzed.
    unsafe extern "C" fn kap(_: *const f64, _: *const f64, _: *mut std::ffi::c_void, k: *mut f64, a: *mut f64, b: *mut f64, ierr: *mut FInt) {
        // SAFETY: the library passes valid output pointers.
        unsafe { (*k, *a, *b, *ierr) = (0.3, 0.0, 0.0, 0) };
    }
    // SAFETY: every pointer is a valid local variable.
    unsafe {
        ffi::alpha_interp_(&teff, &log_g, &mut a, &mut ierr);
        honest(ierr, &[a]);
        ffi::alpha_sigma_(&teff, &log_g, &mut a, &mut ierr);
        honest(ierr, &[a]);
        ffi::hopf_q_(&teff, &log_g, &x, &mut a, &mut b, &mut ierr);
        honest(ierr, &[a, b]);
        ffi::t_of_tau_(&teff, &log_g, &x, &mut a, &mut b, &mut ierr);
        honest(ierr, &[a, b]);
        ffi::tau_of_t_(&teff, &log_g, &x, &mut a, &mut ierr);
        honest(ierr, &[a]);
        let (mut c, mut d) = (0.0, 0.0);
        ffi::alpha_interp_d_(&teff, &log_g, &mut a, &mut b, &mut c, &mut ierr);
        honest(ierr, &[a, b, c]);
        ffi::t_of_tau_d_(&teff, &log_g, &x, &mut a, &mut b, &mut c, &mut d, &mut ierr);
        honest(ierr, &[a, b, c, d]);
        ffi::hopf_q2_(&teff, &log_g, &x, &mut a, &mut b, &mut c, &mut ierr);
        honest(ierr, &[a, b, c]);
        ffi::ttau_gradr_factor_(&teff, &log_g, &x, &mut a, &mut ierr);
        honest(ierr, &[a]);
        let n: FInt = 1;
        let mut e: FInt = 0;
        ffi::alpha_interp_vec_(&n, &teff, &log_g, &mut a, &mut e);
        honest(e, &[a]);
        if data.len() >= 32 && x.is_finite() && x.abs() < 1e4 {
            let (mut p, mut t, mut o) = (0.0, 0.0, [0.0; 5]);
            let [o0, o1, o2, o3, o4] = &mut o;
            ffi::ttau_atmosphere_(&teff, &log_g, &x, Some(kap), std::ptr::null_mut(), &mut p, &mut t, o0, o1, o2, o3, o4, &mut ierr);
            assert_ne!(ierr, -6, "the opacity never fails");
            honest(ierr, &[p, t, o[0], o[1], o[2], o[3], o[4]]);
        }
    }
});
