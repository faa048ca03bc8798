//! The short paths of ALPHA_INTERP, ALPHA_SIGMA, HOPF_Q and T_OF_TAU
//! compiled twice: for the baseline x86-64 the library is built for, and
//! for processors with AVX2, BMI1/2, LZCNT and POPCNT (Intel since 2013,
//! AMD since 2015), chosen when first called. The second copy has the
//! three-operand VEX encoding, which drops most of the register copies of
//! the two-operand SSE code, and BMI2's shifts: 9-24 % faster on those
//! routines' rows of `make bench`, measured against a build with the
//! baseline copy only, run by run in turn. ALPHA_INTERP_VEC, TAU_OF_T and
//! the frame of ALPHA_INTERP's outside cells have one copy: an AVX2 copy
//! gained 2-3 % there (docs/performance.md), not enough to keep. Both
//! copies do the same IEEE operations in the same order (no FMA is enabled,
//! and the compiler never fuses a multiply and an add on its own), so they
//! give the same bits.

// Elsewhere only the baseline copy exists, and the choice is not made.
#![cfg_attr(not(target_arch = "x86_64"), allow(dead_code))]

use std::sync::atomic::{AtomicU8, Ordering};

/// The copy that runs: not yet known, the baseline copy, the AVX2 copy.
pub(super) const UNKNOWN: u8 = 0;
pub(super) const BASELINE: u8 = 1;
pub(super) const AVX2: u8 = 2;

static CHOICE: AtomicU8 = AtomicU8::new(UNKNOWN);

/// The copy that runs, once known.
#[inline(always)]
pub(super) fn choice() -> u8 {
    CHOICE.load(Ordering::Relaxed)
}

/// The choice, made once (a race makes it twice, the same).
#[cold]
pub(super) fn detect() -> u8 {
    let c = if has_avx2() { AVX2 } else { BASELINE };
    CHOICE.store(c, Ordering::Relaxed);
    c
}

#[cfg(target_arch = "x86_64")]
fn has_avx2() -> bool {
    // The features the copy is compiled with (`with_avx2!`), every one.
    std::arch::is_x86_feature_detected!("avx")
        && std::arch::is_x86_feature_detected!("avx2")
        && std::arch::is_x86_feature_detected!("bmi1")
        && std::arch::is_x86_feature_detected!("bmi2")
        && std::arch::is_x86_feature_detected!("lzcnt")
        && std::arch::is_x86_feature_detected!("popcnt")
}

#[cfg(not(target_arch = "x86_64"))]
fn has_avx2() -> bool {
    false
}

/// An item compiled with the features of the AVX2 copy, on x86-64 only:
/// the one list of them, which [`has_avx2`] checks feature by feature.
macro_rules! with_avx2 {
    ($item:item) => {
        #[cfg(target_arch = "x86_64")]
        #[target_feature(enable = "avx,avx2,bmi1,bmi2,lzcnt,popcnt")]
        $item
    };
}

/// An export's body, compiled twice (see the module's docs): `by_isa!((a:
/// T, ...) { body })` runs the copy for the processor with the arguments
/// named. The body's unsafe operations keep their own `unsafe` blocks.
/// Every copy is out of line, so that the export is a load and a jump, not
/// a frame that saves every register before it chooses; and `extern "C"`,
/// so that no unwinding can leave it and the jump needs no frame to stop
/// one (as the export, a copy aborts on a panic that would leave it: its
/// body lets none).
macro_rules! by_isa {
    (($($a:ident: $t:ty),* $(,)?) $body:block) => {{
        #[inline(never)]
        unsafe extern "C" fn base($($a: $t),*) {
            // Which copy this is, for a body that calls a helper of its own copy.
            #[allow(dead_code)]
            const IN_AVX2: bool = false;
            $body
        }
        with_avx2! {
            #[inline(never)]
            unsafe extern "C" fn avx2($($a: $t),*) {
                #[allow(dead_code)]
                const IN_AVX2: bool = true;
                $body
            }
        }
        #[cfg(target_arch = "x86_64")]
        #[cold]
        #[inline(never)]
        unsafe extern "C" fn first($($a: $t),*) {
            if super::isa::detect() == super::isa::AVX2 {
                // SAFETY: the processor has every feature the copy is
                // compiled with (checked); the arguments keep the export's
                // contract.
                unsafe { avx2($($a),*) }
            } else {
                // SAFETY: the arguments keep the export's contract.
                unsafe { base($($a),*) }
            }
        }
        // The choice, an item per target (an attribute cannot pick one of two
        // expressions).
        #[cfg(target_arch = "x86_64")]
        #[inline(always)]
        unsafe fn run($($a: $t),*) {
            // The AVX2 copy tested first: on most machines one comparison.
            let c = super::isa::choice();
            if c == super::isa::AVX2 {
                // SAFETY: as in `first`.
                unsafe { avx2($($a),*) }
            } else if c == super::isa::BASELINE {
                // SAFETY: as in `first`.
                unsafe { base($($a),*) }
            } else {
                // SAFETY: as in `first`.
                unsafe { first($($a),*) }
            }
        }
        #[cfg(not(target_arch = "x86_64"))]
        #[inline(always)]
        unsafe fn run($($a: $t),*) {
            // SAFETY: the arguments keep the export's contract.
            unsafe { base($($a),*) }
        }
        // SAFETY: the arguments keep the export's contract.
        unsafe { run($($a),*) }
    }};
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ffi::{FInt, alpha_interp_, alpha_interp_vec_, alpha_sigma_, hopf_q_, t_of_tau_, tau_of_t_, ttau_init_c};

    /// MXCSR's sticky flags (all six), cleared before a call and read after.
    #[cfg(target_arch = "x86_64")]
    #[allow(deprecated)]
    fn flags_of(f: impl FnOnce()) -> u32 {
        use std::arch::x86_64::{_mm_getcsr, _mm_setcsr};
        // SAFETY: writing MXCSR's status bits (0-5) only, masks untouched;
        // reading it has no side effect.
        unsafe {
            _mm_setcsr(_mm_getcsr() & !0x3f);
            f();
            _mm_getcsr() & 0x3f
        }
    }

    /// Every short-path export at points inside and outside the grid,
    /// along a track, at depths and temperatures beyond the table and at
    /// bad arguments: the bits of every output, IERR, and the floating-point
    /// flags each call raised.
    #[cfg(target_arch = "x86_64")]
    fn answers() -> Vec<(String, Vec<u64>, FInt, u32)> {
        let mut out = Vec::new();
        let mut keep = |what: String, values: &[f64], ierr: FInt, flags: u32| out.push((what, values.iter().map(|v| v.to_bits()).collect(), ierr, flags));
        let teffs = [f64::NAN, -5000.0, 3000.0, 4000.0, 4185.0, 4600.0, 5000.0, 5777.0, 6200.0, 6901.0, 7500.0, 1e6];
        let loggs = [f64::NAN, 1.0, 2.2, 2.7, 3.3, 3.9, 4.3, 4.438, 4.74, 5.5, 11.0];
        let taus = [-1.0, 1e-300, 1e-7, 1e-5, 3e-4, 0.05, 2.0 / 3.0, 1.0, 7.0, 100.0, 1e4, 1e6];
        let temps = [-1.0, 1000.0, 3500.0, 4500.0, 5777.0, 8000.0, 2e4, 1e7];
        let mut track = Vec::new();
        for k in 0..400 {
            let s = k as f64 / 400.0;
            track.push((4200.0 + 2700.0 * s + 31.0 * (37.0 * s).sin(), 2.1 + 2.7 * s + 0.13 * (53.0 * s).cos()));
        }
        let points = teffs.iter().flat_map(|&t| loggs.iter().map(move |&g| (t, g))).chain(track);
        for (teff, logg) in points {
            let (mut a, mut b, mut ierr) = (0.0, 0.0, 0 as FInt);
            // SAFETY (this test): every pointer is to a local.
            let f = flags_of(|| unsafe { alpha_interp_(&teff, &logg, &mut a, &mut ierr) });
            keep(format!("ALPHA_INTERP({teff}, {logg})"), &[a], ierr, f);
            // SAFETY: as above.
            let f = flags_of(|| unsafe { alpha_sigma_(&teff, &logg, &mut a, &mut ierr) });
            keep(format!("ALPHA_SIGMA({teff}, {logg})"), &[a], ierr, f);
            let (t3, g3, mut a3, mut i3) = ([teff, 5000.0, 9000.0], [logg, 4.0, 4.0], [0.0; 3], [0 as FInt; 3]);
            // SAFETY: arrays of 3.
            let f = flags_of(|| unsafe { alpha_interp_vec_(&3, t3.as_ptr(), g3.as_ptr(), a3.as_mut_ptr(), i3.as_mut_ptr()) });
            keep(format!("ALPHA_INTERP_VEC({teff}, {logg})"), &a3, i3[0] * 100 + i3[2], f);
            for &tau in &taus {
                // SAFETY: as above.
                let f = flags_of(|| unsafe { hopf_q_(&teff, &logg, &tau, &mut a, &mut b, &mut ierr) });
                keep(format!("HOPF_Q({teff}, {logg}, {tau})"), &[a, b], ierr, f);
                // SAFETY: as above.
                let f = flags_of(|| unsafe { t_of_tau_(&teff, &logg, &tau, &mut a, &mut b, &mut ierr) });
                keep(format!("T_OF_TAU({teff}, {logg}, {tau})"), &[a, b], ierr, f);
            }
            for &t in &temps {
                // SAFETY: as above.
                let f = flags_of(|| unsafe { tau_of_t_(&teff, &logg, &t, &mut a, &mut ierr) });
                keep(format!("TAU_OF_T({teff}, {logg}, {t})"), &[a], ierr, f);
            }
        }
        out
    }

    /// The two copies give the same bits, the same IERR and raise the same
    /// floating-point flags, call by call, on the real grid (this is what
    /// lets `fp_flags.rs` and the fidelity tests, which run the copy of the
    /// machine they run on, speak for both).
    #[cfg(target_arch = "x86_64")]
    #[test]
    fn both_copies_give_the_same_bits() {
        if !has_avx2() {
            eprintln!("skipped: this processor has no AVX2, only the baseline copy runs");
            return;
        }
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/data/TtauFeH0.dat");
        let mut ierr: FInt = -9;
        // SAFETY: a path of the length given and a local.
        unsafe { ttau_init_c(path.as_ptr().cast(), path.len(), &mut ierr) };
        assert_eq!(ierr, 0);
        CHOICE.store(BASELINE, Ordering::Relaxed);
        let baseline = answers();
        CHOICE.store(AVX2, Ordering::Relaxed);
        let avx2 = answers();
        CHOICE.store(UNKNOWN, Ordering::Relaxed);
        assert_eq!(baseline.len(), avx2.len());
        let differ: Vec<String> = baseline
            .iter()
            .zip(&avx2)
            .filter(|(b, a)| b != a)
            .take(20)
            .map(|(b, a)| format!("{}: baseline {:?}, AVX2 {:?}", b.0, (&b.1, b.2, b.3), (&a.1, a.2, a.3)))
            .collect();
        assert!(differ.is_empty(), "{}", differ.join("\n"));
        // The short paths of q were open (their grid published by the
        // first general call), so both copies of them were compared.
        assert!(crate::ffi::process::grid_of_grid_relation().is_some());
        // The calls reached every answer: inside, outside, and errors.
        for code in [0, 1, -1] {
            assert!(avx2.iter().any(|r| r.2 == code), "no call answered IERR {code}");
        }
        assert!(avx2.iter().any(|r| r.0.starts_with("TAU_OF_T") && r.2 == -3), "no TAU_OF_T below the relation's T(0)");
    }
}
