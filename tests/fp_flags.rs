//! No floating-point exception on any finite input: debug builds of
//! Fortran codes run with -ffpe-trap=invalid,zero,overflow, which turns the
//! first invalid operation, division by zero or overflow into SIGFPE. Each
//! routine of the short paths (ALPHA_INTERP, ALPHA_SIGMA, ALPHA_INTERP_VEC,
//! HOPF_Q, T_OF_TAU, TAU_OF_T) is called at finite points from the
//! smallest to the largest doubles, inside and outside the grid and the
//! physical window, and the processor's sticky exception flags (MXCSR, read
//! and cleared around each call) must show none of the three at every
//! point of the physical window (Teff in [TEFF_MIN, TEFF_MAX], log g in
//! [LOG_G_MIN, LOG_G_MAX]) and outside it (where every routine answers
//! IERR -1 before any arithmetic on the point). The Fortran harness
//! tests/fortran/fpe_f90.f90 runs every routine with the traps on.

#![cfg(target_arch = "x86_64")]

use trampedach::error::{LOG_G_MAX, LOG_G_MIN, TEFF_MAX, TEFF_MIN};
use trampedach::ffi::{self, FInt};

/// Points outside the physical window are checked too: every routine
/// answers them IERR -1 before any arithmetic on them.
const WINDOW_ENFORCED: bool = true;

/// MXCSR's sticky flags: invalid, divide by zero, overflow.
const TRAPPED: u32 = 0b1 | 0b100 | 0b1000;

#[allow(deprecated)]
fn clear_flags() {
    use std::arch::x86_64::{_mm_getcsr, _mm_setcsr};
    // SAFETY: writing MXCSR's status bits (0-5) only, masks untouched.
    unsafe { _mm_setcsr(_mm_getcsr() & !0x3f) };
}

#[allow(deprecated)]
fn flags() -> u32 {
    // SAFETY: reading MXCSR has no side effect.
    unsafe { std::arch::x86_64::_mm_getcsr() & TRAPPED }
}

/// Finite values from the least subnormal to f64::MAX, both signs, and
/// the window's ends and the grid's range.
fn finite(grid: &[f64]) -> Vec<f64> {
    let mut v = vec![0.0, 5e-324, 1e-308, 1e-300, 1e-30, 1e-5, 0.5, 1.0, 2.0, 1e5, 1e30, 1e300, 1e308, f64::MAX];
    v.extend_from_slice(grid);
    let negative: Vec<f64> = v.iter().map(|x| -x).collect();
    v.extend(negative);
    v
}

#[test]
fn no_invalid_division_by_zero_or_overflow_on_finite_inputs() {
    let teffs = finite(&[99.999, 100.0, 100.001, 3000.0, 4185.0, 4300.0, 5777.0, 6900.0, 9000.0, 1e6, 1.000001e6]);
    let loggs = finite(&[-3.0001, -3.0, 0.0, 2.2, 3.5, 4.44, 4.74, 6.0, 10.0, 10.0001]);
    let depths = finite(&[1e-4, 0.3, 2.0 / 3.0, 3.0, 100.0, 1e4]);
    let temps = finite(&[50.0, 3000.0, 5000.0, 1e4, 1e5, 1e8]);
    let (mut calls, mut checked, mut bad) = (0usize, 0usize, Vec::new());
    let mut ierr: FInt = 0;
    let ierr_at: *mut FInt = &mut ierr;
    let mut check = |what: &str, teff: f64, logg: f64, x: f64, f: &mut dyn FnMut()| {
        clear_flags();
        f();
        let raised = flags();
        calls += 1;
        let window = (TEFF_MIN..=TEFF_MAX).contains(&teff) && (LOG_G_MIN..=LOG_G_MAX).contains(&logg);
        if !(window || WINDOW_ENFORCED) {
            return;
        }
        checked += 1;
        if raised != 0 && bad.len() < 40 {
            bad.push(format!("{what}({teff:e}, {logg:e}, {x:e}): MXCSR flags {raised:#x}"));
        }
    };
    let (mut a, mut b) = (0.0, 0.0);
    let ierr = ierr_at;
    for &teff in &teffs {
        for &logg in &loggs {
            // SAFETY: valid pointers to locals.
            check("ALPHA_INTERP", teff, logg, 0.0, &mut || unsafe { ffi::alpha_interp_(&teff, &logg, &mut a, ierr) });
            check("ALPHA_SIGMA", teff, logg, 0.0, &mut || unsafe { ffi::alpha_sigma_(&teff, &logg, &mut a, ierr) });
            let (t3, g3) = ([teff, 5000.0, teff], [logg, logg, 4.0]);
            let (mut a3, mut i3) = ([0.0; 3], [0 as FInt; 3]);
            // SAFETY: arrays of 3; IERR(1) is the point's.
            check("ALPHA_INTERP_VEC", teff, logg, 0.0, &mut || unsafe {
                ffi::alpha_interp_vec_(&3, t3.as_ptr(), g3.as_ptr(), a3.as_mut_ptr(), i3.as_mut_ptr());
                *ierr = i3[0];
            });
            for &tau in &depths {
                // SAFETY: valid pointers to locals.
                check("HOPF_Q", teff, logg, tau, &mut || unsafe { ffi::hopf_q_(&teff, &logg, &tau, &mut a, &mut b, ierr) });
                check("T_OF_TAU", teff, logg, tau, &mut || unsafe { ffi::t_of_tau_(&teff, &logg, &tau, &mut a, &mut b, ierr) });
            }
            for &t in &temps {
                // SAFETY: valid pointers to locals.
                check("TAU_OF_T", teff, logg, t, &mut || unsafe { ffi::tau_of_t_(&teff, &logg, &t, &mut a, ierr) });
            }
        }
    }
    // The check can fail: an overflow raises the flag it reads.
    let huge = std::hint::black_box(1e308);
    clear_flags();
    let _ = std::hint::black_box(huge * 10.0);
    assert_ne!(flags(), 0, "an overflow is seen");
    eprintln!("{calls} calls, {checked} checked (in the window, or all once it is enforced), {} raised a trapped exception", bad.len());
    assert!(checked > calls / 10, "{checked} of {calls}");
    assert!(bad.is_empty(), "{}", bad.join("\n"));
}
