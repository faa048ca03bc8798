//! No heap allocation on any evaluation path after the load: every exported
//! routine, on success, outside the grid and on every error, the atmosphere
//! with an opacity routine, and TTAU_ERRMSG, is run under a global allocator
//! that counts this thread's allocations.

mod common;

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::ffi::c_char;

use common::synthetic::{self, Alpha, Form};
use trampedach::ffi::{self, FInt};

/// kappa = 1e-3 P^0.3 T^2 (normalised at 5000 K), an opacity routine called
/// through the C ABI; `kdata` is unused.
unsafe extern "C" fn kap(lnp: *const f64, lnt: *const f64, _kdata: *mut std::ffi::c_void, kappa: *mut f64, dp: *mut f64, dt: *mut f64, ierr: *mut FInt) {
    unsafe {
        *kappa = 1e-3 * (0.3 * *lnp + 2.0 * (*lnt - 5000f64.ln())).exp();
        *dp = 0.3;
        *dt = 2.0;
        *ierr = 0;
    }
}

struct Counting;

thread_local! {
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.with(|c| c.set(c.get() + 1));
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        ALLOCATIONS.with(|c| c.set(c.get() + 1));
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

fn allocations() -> usize {
    ALLOCATIONS.with(Cell::get)
}

/// `rounds` rounds of every routine with good, outside and bad arguments.
/// Returns how often each IERR from -6 to 1 occurred, and the allocations.
fn every_path(rounds: usize) -> ([usize; 8], usize) {
    let mut seen = [0usize; 8];
    let points = [(5400.0, 4.1), (4300.0, 2.5), (9000.0, 4.0), (f64::NAN, 4.0), (-1.0, 4.0), (5774.0, 4.438)];
    let taus = [1e-7, 1e-4, 0.3, 2.0, 1e3, 1e9, 0.0, -1.0, f64::INFINITY];
    let temps = [100.0, 5000.0, 6000.0, 1e5, 1e300, f64::NAN];
    let depths: Vec<f64> = (0..50).map(|k| 10f64.powf(-5.0 + 0.18 * k as f64)).collect();
    let (mut q, mut d) = (vec![0.0; 50], vec![0.0; 50]);
    let mut msg = [b' '; 300];
    let (mut vt, mut vg, mut va, mut vi) = ([5400.0, 9000.0, -1.0], [4.1; 3], [0.0; 3], [0 as FInt; 3]);
    let (mut lnp, mut lnt) = (vec![0.0; 50], vec![0.0; 50]);
    let before = allocations();
    for _ in 0..rounds {
        for &(teff, logg) in &points {
            let (mut a, mut b, mut ierr): (f64, f64, FInt) = (0.0, 0.0, 0);
            unsafe {
                ffi::alpha_interp_(&teff, &logg, &mut a, &mut ierr);
                seen[(ierr + 6) as usize] += 1;
                ffi::alpha_sigma_(&teff, &logg, &mut a, &mut ierr);
                seen[(ierr + 6) as usize] += 1;
                let (mut c, mut e) = (0.0, 0.0);
                ffi::alpha_interp_d_(&teff, &logg, &mut a, &mut b, &mut c, &mut ierr);
                seen[(ierr + 6) as usize] += 1;
                for tau in taus {
                    ffi::hopf_q2_(&teff, &logg, &tau, &mut a, &mut b, &mut c, &mut ierr);
                    seen[(ierr + 6) as usize] += 1;
                    ffi::ttau_gradr_factor_(&teff, &logg, &tau, &mut a, &mut ierr);
                    seen[(ierr + 6) as usize] += 1;
                    ffi::hopf_q_(&teff, &logg, &tau, &mut a, &mut b, &mut ierr);
                    seen[(ierr + 6) as usize] += 1;
                    ffi::t_of_tau_(&teff, &logg, &tau, &mut a, &mut b, &mut ierr);
                    seen[(ierr + 6) as usize] += 1;
                    ffi::t_of_tau_d_(&teff, &logg, &tau, &mut a, &mut b, &mut c, &mut e, &mut ierr);
                    seen[(ierr + 6) as usize] += 1;
                }
                for t in temps {
                    ffi::tau_of_t_(&teff, &logg, &t, &mut a, &mut ierr);
                    seen[(ierr + 6) as usize] += 1;
                }
                let n = depths.len() as FInt;
                ffi::hopf_q_vec_(&teff, &logg, &n, depths.as_ptr(), q.as_mut_ptr(), d.as_mut_ptr(), &mut ierr);
                seen[(ierr + 6) as usize] += 1;
                ffi::ttau_errmsg_(msg.as_mut_ptr().cast::<c_char>(), msg.len());
                ffi::trampedach_errmsg(msg.as_mut_ptr().cast::<c_char>(), msg.len());
                ffi::ttau_errmsg_len_(&mut ierr);
                // The atmosphere's settings (good and bad), the atmosphere (with
                // and without partials) with and without an opacity routine and
                // without P(0), and its profile.
                for (tol, prad) in [(1e-8, 0 as FInt), (-1.0, 1), (0.0, 2), (0.0, 1)] {
                    ffi::ttau_set_atmosphere_(&tol, &prad, &mut ierr);
                    seen[(ierr + 6) as usize] += 1;
                }
                let (mut p, mut t, mut d1, mut d2, mut d3, mut d4, mut d5) = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
                for (k, tau_b) in [0.5, 30.0, -1.0, 0.5].into_iter().enumerate() {
                    let (tol, prad) = (0.0, FInt::from(k != 3));
                    ffi::ttau_set_atmosphere_(&tol, &prad, &mut ierr);
                    ffi::ttau_atmosphere_(&teff, &logg, &tau_b, Some(kap), std::ptr::null_mut(), &mut p, &mut t, &mut d1, &mut d2, &mut d3, &mut d4, &mut d5, &mut ierr);
                    seen[(ierr + 6) as usize] += 1;
                    ffi::ttau_atmosphere_p_(&teff, &logg, &tau_b, Some(kap), std::ptr::null_mut(), &mut p, &mut t, &mut ierr);
                    seen[(ierr + 6) as usize] += 1;
                }
                ffi::ttau_atmosphere_(&teff, &logg, &1.0, None, std::ptr::null_mut(), &mut p, &mut t, &mut d1, &mut d2, &mut d3, &mut d4, &mut d5, &mut ierr);
                seen[(ierr + 6) as usize] += 1;
                ffi::ttau_atmosphere_profile_(&teff, &logg, &n, depths.as_ptr(), Some(kap), std::ptr::null_mut(), lnp.as_mut_ptr(), lnt.as_mut_ptr(), &mut ierr);
                seen[(ierr + 6) as usize] += 1;
                vt[0] = teff;
                vg[0] = logg;
                ffi::alpha_interp_vec_(&3, vt.as_ptr(), vg.as_ptr(), va.as_mut_ptr(), vi.as_mut_ptr());
                seen[(vi[0] + 6) as usize] += 1;
            }
        }
    }
    (seen, allocations() - before)
}

#[test]
fn no_allocation_after_the_load() {
    let dir = std::env::temp_dir().join(format!("trampedach-no-alloc-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("grid.dat");
    std::fs::write(&path, synthetic::grid_text(Form::Curved, Alpha::Table1)).unwrap();
    let p = path.to_str().unwrap();
    let mut ierr: FInt = 99;
    unsafe { ffi::ttau_init_(p.as_ptr().cast::<c_char>(), &mut ierr, p.len()) };
    assert_eq!(ierr, 0);
    // The counter itself works: a Vec allocates.
    let before = allocations();
    let v = std::hint::black_box(vec![1u8; 100]);
    assert!(allocations() > before && v.len() == 100);
    // First round: this thread's thread-locals are set up (once per thread);
    // it may allocate, and is not counted.
    let (warm, _) = every_path(1);
    // Every path was taken: IERR 0, 1, -1 and -3 all occurred.
    for code in [0, 1, -1, -3] {
        assert!(warm[(code + 6) as usize] > 0, "IERR {code} never occurred: {warm:?}");
    }
    let (seen, allocated) = every_path(100);
    assert_eq!(allocated, 0, "allocations on the evaluation paths");
    assert_eq!(seen, warm.map(|n| 100 * n));
    std::fs::remove_dir_all(&dir).unwrap();
}
