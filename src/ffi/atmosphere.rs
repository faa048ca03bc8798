//! The exports of the outer boundary condition.

use std::ffi::c_void;

use super::args::{arg, input, length, opacity, output, point};
use super::boundary::{Outputs, arrays, scalar};
use super::boundary::status_only;
use super::process::{atmosphere, set_atmosphere, ttau};
use super::{FInt, KapFn};
use crate::atmosphere::{AtmosphereBase, AtmosphereBaseP};

impl Outputs<7> for AtmosphereBase {
    fn outputs(&self) -> [f64; 7] {
        [self.lnp, self.lnt, self.dlnp_dlnteff, self.dlnp_dlng, self.dlnp_dlnkap, self.dlnt_dlnteff, self.dlnt_dlng]
    }
}

impl Outputs<2> for AtmosphereBaseP {
    fn outputs(&self) -> [f64; 2] {
        [self.lnp, self.lnt]
    }
}

export! {
    /// The settings of TTAU_ATMOSPHERE, TTAU_ATMOSPHERE_P and
    /// TTAU_ATMOSPHERE_PROFILE for the whole process: TOL the absolute error allowed per integration step in
    /// ln P and each partial (0 for the default 5e-9, else 1e-14 to 1e-2;
    /// docs/atmosphere.md gives what each costs), PRAD_TOP 1 for P(0) =
    /// a T(0)^4/3 at tau -> 0 (the default: the radiation pressure of the
    /// relation's T(0), a = 7.5657e-15 erg cm^-3 K^-4, with its partials),
    /// 0 for P(0) = 0 (a caller that adds it itself).
    ///
    /// Fortran: `CALL TTAU_SET_ATMOSPHERE(TOL, PRAD_TOP, IERR)`. IERR: 0, -1
    /// bad argument (the settings are then unchanged). Call it at set-up,
    /// before any parallel region: it may be called again at any time (it is
    /// one atomic word, safe from any thread), and each integration uses the
    /// settings it finds when it starts.
    ///
    /// # Safety
    /// Every pointer must be null or point to a valid variable of its type.
    aka [ttau_set_atmosphere__, trampedach_set_atmosphere]
    fn ttau_set_atmosphere_(tol: *const f64, prad_top: *const FInt, ierr: *mut FInt) {
        // SAFETY: the pointers are null or valid (caller contract).
        unsafe {
            status_only(ierr, || {
                let tol = arg(tol, "tol")?;
                if prad_top.is_null() {
                    return Err(crate::error::Error::InvalidArgument { name: "prad_top", value: f64::NAN, expected: "a non-null pointer" });
                }
                set_atmosphere(tol, *prad_top)
            })
        }
    }
}

export! {
    /// The outer boundary condition: ln P and ln T at optical depth TAUB from
    /// hydrostatic equilibrium dP/dtau = g/kappa integrated from tau -> 0
    /// (P -> P(0) = a T(0)^4/3, the radiation pressure of the relation's
    /// T(0), or 0: TTAU_SET_ATMOSPHERE) with the process's T(tau) relation
    /// and the caller's opacity KAP, with their partials (P(0)'s included). P in dyn cm^-2, T in K, natural logarithms,
    /// partials with respect to ln Teff and ln g (g in cm s^-2; LOGG is still
    /// log10 g), and DLNP_DLNKAP the response of ln P to multiplying kappa
    /// everywhere by one factor (-1 for a constant kappa).
    ///
    /// Fortran: `CALL TTAU_ATMOSPHERE(TEFF, LOGG, TAUB, KAP, KDATA, LNP, LNT,
    /// DLNP_DLNTEFF, DLNP_DLNG, DLNP_DLNKAP, DLNT_DLNTEFF, DLNT_DLNG, IERR)`
    /// with `EXTERNAL KAP`; KAP is called as
    /// `CALL KAP(LNP, LNT, KDATA, KAPPA, DLNKAP_DLNP, DLNKAP_DLNT, IERR)`.
    /// IERR: 0, 1 (outside the grid: q(tau) of the nearest boundary point), -1 bad
    /// argument (TAUB <= 0, NaN, null KAP), -2 no q(tau) table, -3 the
    /// integration cannot reach TAUB, -6 KAP set its IERR or returned a kappa
    /// that is not finite and > 0. On IERR < 0 every real output is NaN.
    ///
    /// # Safety
    /// Every pointer must be null or valid; `kap` must be null or a routine of
    /// that signature; `kdata` is passed to it untouched.
    aka [ttau_atmosphere__, trampedach_atmosphere]
    fn ttau_atmosphere_(
        teff: *const f64,
        logg: *const f64,
        tau_base: *const f64,
        kap: KapFn,
        kdata: *mut c_void,
        lnp: *mut f64,
        lnt: *mut f64,
        dlnp_dlnteff: *mut f64,
        dlnp_dlng: *mut f64,
        dlnp_dlnkap: *mut f64,
        dlnt_dlnteff: *mut f64,
        dlnt_dlng: *mut f64,
        ierr: *mut FInt,
    ) {
        // SAFETY: the pointers are null or valid (caller contract).
        unsafe {
            scalar(ierr, [lnp, lnt, dlnp_dlnteff, dlnp_dlng, dlnp_dlnkap, dlnt_dlnteff, dlnt_dlng], || {
                let (t, l) = point(teff, logg)?;
                let tau_base = arg(tau_base, "tau_base")?;
                let kap = opacity(kap, kdata)?;
                atmosphere()?.base(t, l, tau_base, kap)
            })
        }
    }
}

export! {
    /// The outer boundary condition without partials: ln P and ln T at
    /// optical depth TAUB, as TTAU_ATMOSPHERE (the same settings of
    /// TTAU_SET_ATMOSPHERE, the same P(0)) but integrating ln P alone, for
    /// codes that need P and T and no partials. Its ln P is TTAU_ATMOSPHERE's
    /// to within the tolerance, from fewer opacity calls: the step sizes
    /// follow ln P alone (TTAU_ATMOSPHERE's also follow its partials), and
    /// the start asks KAP for kappa only.
    ///
    /// Fortran: `CALL TTAU_ATMOSPHERE_P(TEFF, LOGG, TAUB, KAP, KDATA, LNP,
    /// LNT, IERR)` with `EXTERNAL KAP`, KAP called as TTAU_ATMOSPHERE calls
    /// it, `CALL KAP(LNP, LNT, KDATA, KAPPA, DLNKAP_DLNP, DLNKAP_DLNT, IERR)`,
    /// but asked for KAPPA and IERR only: DLNKAP_DLNP and DLNKAP_DLNT point
    /// to scratch variables that are never read, so KAP may leave them
    /// unset, and a routine that sets them costs only its own time. The
    /// signature is TTAU_ATMOSPHERE's on purpose: one opacity routine serves
    /// both, and no compiler checks a Fortran 77 EXTERNAL, so a routine of
    /// the other signature passed by mistake would write through pointers
    /// that are not there. A code whose opacity gives no derivatives writes
    /// a KAP that sets KAPPA and IERR and nothing else.
    /// IERR as TTAU_ATMOSPHERE: 0, 1 (outside the grid: q(tau) of the nearest
    /// boundary point), -1 bad argument, -2 no q(tau) table, -3 the
    /// integration cannot reach TAUB, -6 KAP set its IERR or returned a kappa
    /// that is not finite and > 0. On IERR < 0 LNP and LNT are NaN.
    ///
    /// # Safety
    /// As `ttau_atmosphere_`.
    aka [ttau_atmosphere_p__, trampedach_atmosphere_p]
    fn ttau_atmosphere_p_(
        teff: *const f64,
        logg: *const f64,
        tau_base: *const f64,
        kap: KapFn,
        kdata: *mut c_void,
        lnp: *mut f64,
        lnt: *mut f64,
        ierr: *mut FInt,
    ) {
        // SAFETY: the pointers are null or valid (caller contract).
        unsafe {
            scalar(ierr, [lnp, lnt], || {
                let (t, l) = point(teff, logg)?;
                let tau_base = arg(tau_base, "tau_base")?;
                let mut kap = opacity(kap, kdata)?;
                atmosphere()?.base_p(t, l, tau_base, |lnp, lnt| kap(lnp, lnt).map(|o| o.kappa))
            })
        }
    }
}

export! {
    /// The atmosphere on the caller's mesh: LNP(K) and LNT(K) at the N depths
    /// TAU(K), ascending, from one integration (as TTAU_ATMOSPHERE, without
    /// partials).
    ///
    /// Fortran: `CALL TTAU_ATMOSPHERE_PROFILE(TEFF, LOGG, N, TAU, KAP, KDATA, LNP, LNT, IERR)`.
    /// IERR as TTAU_ATMOSPHERE, and -1 if N < 0 or the depths are not
    /// ascending; on IERR < 0 every LNP(K) and LNT(K) is NaN.
    ///
    /// # Safety
    /// `tau`, `lnp` and `lnt` must be valid for N doubles and may not overlap;
    /// other arguments as `ttau_atmosphere_`.
    aka [ttau_atmosphere_profile__, trampedach_atmosphere_profile]
    fn ttau_atmosphere_profile_(
        teff: *const f64,
        logg: *const f64,
        n: *const FInt,
        tau: *const f64,
        kap: KapFn,
        kdata: *mut c_void,
        lnp: *mut f64,
        lnt: *mut f64,
        ierr: *mut FInt,
    ) {
        // SAFETY: n is null or valid (caller contract).
        let len = unsafe { length(n, &[!tau.is_null(), !lnp.is_null(), !lnt.is_null()]) };
        let n_ok = *len.as_ref().unwrap_or(&0);
        // SAFETY: valid for n_ok doubles, not overlapping (caller contract).
        let (tau_s, lnp_s, lnt_s) = unsafe { (input(tau, n_ok), output(lnp, n_ok), output(lnt, n_ok)) };
        // SAFETY: ierr is null or valid, the scalars null or valid (caller contract).
        unsafe {
            arrays(ierr, [lnp_s, lnt_s], |[lnp_s, lnt_s]| {
                len?;
                let (t, l) = point(teff, logg)?;
                let kap = opacity(kap, kdata)?;
                let (location, _) = atmosphere()?.profile(t, l, tau_s, lnp_s, lnt_s, kap)?;
                Ok(location)
            })
        }
    }
}

export! {
    /// The simple photosphere, the cheap outer boundary condition: ln P and
    /// ln T at optical depth TAU with a constant opacity KAPPA (cm^2 g^-1),
    /// as MESA's `T_tau` with fixed opacity and MESA-contrib's hydro_Ttau
    /// compute it. P = TAU g / KAPPA + a T(0)^4 / 3 (dyn cm^-2: hydrostatic
    /// equilibrium from the radiation pressure at the top, T(0) the
    /// relation's T at tau -> 0), T from the process's T(tau) relation at
    /// TAU. Partials at fixed TAU and KAPPA, with ln Teff and ln g (g in cm
    /// s^-2; LOGG is log10 g), including how q moves with Teff and g;
    /// DLNP_DLNKAP is d ln P / d ln KAPPA.
    ///
    /// Fortran: `CALL TTAU_PHOTOSPHERE(TEFF, LOGG, TAU, KAPPA, LNP, LNT,
    /// DLNP_DLNTEFF, DLNP_DLNG, DLNP_DLNKAP, DLNT_DLNTEFF, DLNT_DLNG, IERR)`.
    /// IERR: 0, 1 (outside the grid: q(tau) of the nearest boundary point),
    /// -1 bad argument (TAU <= 0, KAPPA <= 0, NaN), -2 no q(tau) table. On
    /// IERR < 0 every real output is NaN.
    ///
    /// # Safety
    /// Every pointer must be null or point to a valid variable of its type.
    aka [ttau_photosphere__, trampedach_photosphere]
    fn ttau_photosphere_(
        teff: *const f64,
        logg: *const f64,
        tau: *const f64,
        kappa: *const f64,
        lnp: *mut f64,
        lnt: *mut f64,
        dlnp_dlnteff: *mut f64,
        dlnp_dlng: *mut f64,
        dlnp_dlnkap: *mut f64,
        dlnt_dlnteff: *mut f64,
        dlnt_dlng: *mut f64,
        ierr: *mut FInt,
    ) {
        // SAFETY: the pointers are null or valid (caller contract).
        unsafe {
            scalar(ierr, [lnp, lnt, dlnp_dlnteff, dlnp_dlng, dlnp_dlnkap, dlnt_dlnteff, dlnt_dlng], || {
                let (t, l) = point(teff, logg)?;
                let (tau, kappa) = (arg(tau, "tau")?, arg(kappa, "kappa")?);
                ttau()?.photosphere(t, l, tau, kappa)
            })
        }
    }
}
