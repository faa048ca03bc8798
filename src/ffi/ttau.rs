//! The exports of q(tau) and T(tau): the process's relation on its grid.

use super::args::{arg, input, length, output, point};
use super::boundary::{Outputs, arrays, scalar};
use super::fast::{self, AtDepth};
use super::process::ttau;
use super::FInt;
use crate::hopf::Hopf2;
use crate::ttau::TemperatureD;

impl Outputs<3> for Hopf2 {
    fn outputs(&self) -> [f64; 3] {
        [self.q, self.dq_dtau, self.d2q_dtau2]
    }
}

impl Outputs<4> for TemperatureD {
    fn outputs(&self) -> [f64; 4] {
        [self.t, self.dt_dtau, self.dt_dteff, self.dt_dlog_g]
    }
}

export! {
    /// Generalised Hopf function q and dq/dtau at (TEFF in K, LOGG in cgs) and
    /// Rosseland optical depth TAU > 0. Beyond the tabulated depths q is held at
    /// its end value and DQDTAU = 0.
    ///
    /// Fortran: `CALL HOPF_Q(TEFF, LOGG, TAU, Q, DQDTAU, IERR)`.
    /// IERR: 0, 1 (outside the grid), -1 invalid argument, -2 no q(tau) table
    /// (the data source `table1` has alpha only) or data file unreadable.
    ///
    /// # Safety
    /// Every pointer must be null or point to a valid variable of its type.
    aka [hopf_q__, trampedach_hopf_q]
    fn hopf_q_(teff: *const f64, logg: *const f64, tau: *const f64, q: *mut f64, dqdtau: *mut f64, ierr: *mut FInt) {
        by_isa!((teff: *const f64, logg: *const f64, tau: *const f64, q: *mut f64, dqdtau: *mut f64, ierr: *mut FInt) {
            // SAFETY: the pointers are null or valid (caller contract).
            unsafe {
                if !fast::depth_if_clear([teff, logg, tau], [q, dqdtau], ierr, AtDepth::Hopf) {
                    fast::depth_general(teff, logg, tau, [q, dqdtau], ierr, AtDepth::Hopf)
                }
            }
        })
    }
}

export! {
    /// q, dq/dtau and d2q/dtau2 at (TEFF, LOGG) and TAU > 0: HOPF_Q with the
    /// second derivative, for the Newton matrices of codes that differentiate
    /// the radiative-gradient factor 1 + dq/dtau (ASTEC's `d2qhpf`). For the
    /// grid it is that of the cubic in log10 tau, converted to tau; beyond
    /// the table 0.
    ///
    /// Fortran: `CALL HOPF_Q2(TEFF, LOGG, TAU, Q, DQDTAU, D2QDTAU2, IERR)`. IERR as HOPF_Q.
    ///
    /// # Safety
    /// Every pointer must be null or point to a valid variable of its type.
    aka [hopf_q2__, trampedach_hopf_q2]
    fn hopf_q2_(teff: *const f64, logg: *const f64, tau: *const f64, q: *mut f64, dqdtau: *mut f64, d2qdtau2: *mut f64, ierr: *mut FInt) {
        // SAFETY: the pointers are null or valid (caller contract).
        unsafe {
            scalar(ierr, [q, dqdtau, d2qdtau2], || {
                let relation = ttau()?;
                let (t, l) = point(teff, logg)?;
                relation.hopf_q2(t, l, arg(tau, "tau")?)
            })
        }
    }
}

export! {
    /// HOPF_Q at N depths TAU(1..N) for one (TEFF, LOGG), into Q(1..N) and
    /// DQDTAU(1..N): for building a whole atmosphere, the point is located once.
    ///
    /// Fortran: `CALL HOPF_Q_VEC(TEFF, LOGG, N, TAU, Q, DQDTAU, IERR)`.
    /// IERR as HOPF_Q, for the whole call: -1 if N < 0 or any TAU(K) is not a
    /// finite number > 0 (TTAU_ERRMSG gives the first bad value); on IERR < 0
    /// every Q(K) and DQDTAU(K) is NaN.
    ///
    /// # Safety
    /// `tau`, `q` and `dqdtau` must be valid for N doubles and may not overlap
    /// (Q and DQDTAU are written, TAU read); other pointers as HOPF_Q.
    aka [hopf_q_vec__, trampedach_hopf_q_vec]
    fn hopf_q_vec_(teff: *const f64, logg: *const f64, n: *const FInt, tau: *const f64, q: *mut f64, dqdtau: *mut f64, ierr: *mut FInt) {
        // SAFETY: n is null or valid (caller contract).
        let len = unsafe { length(n, &[!tau.is_null(), !q.is_null(), !dqdtau.is_null()]) };
        let n_ok = *len.as_ref().unwrap_or(&0);
        // SAFETY: valid for n_ok doubles, not overlapping (caller contract).
        let (tau_s, q_s, dq_s) = unsafe { (input(tau, n_ok), output(q, n_ok), output(dqdtau, n_ok)) };
        // SAFETY: ierr is null or valid, teff and logg null or valid (caller contract).
        unsafe {
            arrays(ierr, [q_s, dq_s], |[q_s, dq_s]| {
                len?;
                let (t, l) = point(teff, logg)?;
                ttau()?.hopf_q_many(t, l, tau_s, q_s, dq_s)
            })
        }
    }
}

export! {
    /// Temperature T (K) and dT/dtau at Rosseland optical depth TAU from
    /// T^4 = (3/4) TEFF^4 [TAU + q(TAU)].
    ///
    /// Fortran: `CALL T_OF_TAU(TEFF, LOGG, TAU, T, DTDTAU, IERR)`. IERR as HOPF_Q.
    ///
    /// # Safety
    /// Every pointer must be null or point to a valid variable of its type.
    aka [t_of_tau__, trampedach_t_of_tau]
    fn t_of_tau_(teff: *const f64, logg: *const f64, tau: *const f64, t: *mut f64, dtdtau: *mut f64, ierr: *mut FInt) {
        by_isa!((teff: *const f64, logg: *const f64, tau: *const f64, t: *mut f64, dtdtau: *mut f64, ierr: *mut FInt) {
            // SAFETY: the pointers are null or valid (caller contract).
            unsafe {
                if !fast::depth_if_clear([teff, logg, tau], [t, dtdtau], ierr, AtDepth::Temperature) {
                    fast::depth_general(teff, logg, tau, [t, dtdtau], ierr, AtDepth::Temperature)
                }
            }
        })
    }
}

export! {
    /// T and its partial derivatives with respect to TAU, TEFF (K) and LOGG,
    /// from the active T(tau) relation, like the T(tau) laws of CESAM-style codes.
    ///
    /// Fortran: `CALL T_OF_TAU_D(TEFF, LOGG, TAU, T, DTDTAU, DTDTEFF, DTDLOGG, IERR)`.
    /// IERR as T_OF_TAU.
    ///
    /// # Safety
    /// Every pointer must be null or point to a valid variable of its type.
    aka [t_of_tau_d__, trampedach_t_of_tau_d]
    fn t_of_tau_d_(teff: *const f64, logg: *const f64, tau: *const f64, t: *mut f64, dtdtau: *mut f64, dtdteff: *mut f64, dtdlogg: *mut f64, ierr: *mut FInt) {
        // SAFETY: the pointers are null or valid (caller contract).
        unsafe {
            scalar(ierr, [t, dtdtau, dtdteff, dtdlogg], || {
                let relation = ttau()?;
                let (te, l) = point(teff, logg)?;
                relation.t_of_tau_d(te, l, arg(tau, "tau")?)
            })
        }
    }
}

export! {
    /// Rosseland optical depth TAU at which the T(tau) relation gives T (K).
    /// `tau_of_T_` is the same routine under its literal spelling, for C and
    /// `bind(C, name='tau_of_T_')`.
    ///
    /// Fortran: `CALL TAU_OF_T(TEFF, LOGG, T, TAU, IERR)`. IERR as HOPF_Q, and
    /// -3 when T is at or below T(tau -> 0), the lowest temperature of the relation.
    ///
    /// # Safety
    /// Every pointer must be null or point to a valid variable of its type.
    aka [tau_of_t__, tau_of_T_, trampedach_tau_of_t]
    fn tau_of_t_(teff: *const f64, logg: *const f64, t: *const f64, tau: *mut f64, ierr: *mut FInt) {
        // One copy: the AVX2 copy gained 2 % here (docs/performance.md).
        // SAFETY: the pointers are null or valid (caller contract).
        unsafe {
            if !fast::depth_if_clear([teff, logg, t], [tau], ierr, AtDepth::Tau) {
                fast::depth_general(teff, logg, t, [tau], ierr, AtDepth::Tau)
            }
        }
    }
}

export! {
    /// The factor F = 1 + dq/dtau by which the diffusion-approximation
    /// radiative gradient is multiplied so that the structure follows the
    /// T(tau) relation at optical depth TAU: from d T^4 / d tau =
    /// (3/4) Teff^4 (1 + dq/dtau). Deep down (q constant) F = 1.
    ///
    /// Fortran: `CALL TTAU_GRADR_FACTOR(TEFF, LOGG, TAU, F, IERR)`. IERR as HOPF_Q.
    ///
    /// # Safety
    /// Every pointer must be null or point to a valid variable of its type.
    aka [ttau_gradr_factor__, trampedach_gradr_factor]
    fn ttau_gradr_factor_(teff: *const f64, logg: *const f64, tau: *const f64, f: *mut f64, ierr: *mut FInt) {
        // SAFETY: the pointers are null or valid (caller contract).
        unsafe {
            scalar(ierr, [f], || {
                let relation = ttau()?;
                let (t, l) = point(teff, logg)?;
                relation.gradr_factor(t, l, arg(tau, "tau")?)
            })
        }
    }
}
