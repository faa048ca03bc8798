//! The exports of alpha and its standard deviation.

use super::args::{input, length, output, point, put};
use super::boundary::{Outputs, panic_boundary, record, scalar};
use super::fast;
use super::process::grid;
use super::FInt;
use crate::error::{Error, IERR_OK, IERR_OUTSIDE};
use crate::grid::{AlphaD, First, Quantity};
use crate::located::{Location, Outside};

impl Outputs<3> for AlphaD {
    fn outputs(&self) -> [f64; 3] {
        [self.alpha, self.dalpha_dln_teff, self.dalpha_dlog_g]
    }
}

export! {
    /// Mixing-length parameter alpha at (TEFF in K, LOGG = log10 g in cgs).
    ///
    /// Fortran: `CALL ALPHA_INTERP(TEFF, LOGG, ALPHA, IERR)`.
    /// IERR: 0 inside the grid, 1 outside (value of the nearest boundary
    /// point), -1 invalid argument, -2 data file unreadable; ALPHA = NaN when
    /// IERR < 0.
    ///
    /// # Safety
    /// Every pointer must be null or point to a valid variable of its type.
    aka [alpha_interp__, trampedach_alpha_interp]
    fn alpha_interp_(teff: *const f64, logg: *const f64, alpha: *mut f64, ierr: *mut FInt) {
        by_isa!((teff: *const f64, logg: *const f64, alpha: *mut f64, ierr: *mut FInt) {
            // SAFETY: the pointers are null or valid (caller contract).
            unsafe { fast::alpha(teff, logg, alpha, ierr, Quantity::Alpha) }
        })
    }
}

export! {
    /// Standard deviation of alpha (fluctuations in time of the simulations) at
    /// (TEFF in K, LOGG in cgs).
    ///
    /// Fortran: `CALL ALPHA_SIGMA(TEFF, LOGG, SIGMA, IERR)`. IERR as ALPHA_INTERP.
    ///
    /// # Safety
    /// Every pointer must be null or point to a valid variable of its type.
    aka [alpha_sigma__, trampedach_alpha_sigma]
    fn alpha_sigma_(teff: *const f64, logg: *const f64, sigma: *mut f64, ierr: *mut FInt) {
        by_isa!((teff: *const f64, logg: *const f64, sigma: *mut f64, ierr: *mut FInt) {
            // SAFETY: the pointers are null or valid (caller contract).
            unsafe { fast::alpha(teff, logg, sigma, ierr, Quantity::Sigma) }
        })
    }
}

export! {
    /// alpha and its partial derivatives d alpha / d ln Teff and d alpha / d log g
    /// (constant inside a triangle; on an edge those of the lowest-numbered
    /// triangle holding the point, at a node those of the lowest-numbered
    /// triangle at the node; outside, those of the boundary value along the
    /// nearest boundary edge, zero where that is a boundary vertex).
    ///
    /// Fortran: `CALL ALPHA_INTERP_D(TEFF, LOGG, ALPHA, DADLNTEFF, DADLOGG, IERR)`.
    /// IERR as ALPHA_INTERP.
    ///
    /// # Safety
    /// Every pointer must be null or point to a valid variable of its type.
    aka [alpha_interp_d__, trampedach_alpha_interp_d]
    fn alpha_interp_d_(teff: *const f64, logg: *const f64, alpha: *mut f64, dadlnteff: *mut f64, dadlogg: *mut f64, ierr: *mut FInt) {
        // SAFETY: the pointers are null or valid (caller contract).
        unsafe {
            scalar(ierr, [alpha, dadlnteff, dadlogg], || {
                let (t, l) = point(teff, logg)?;
                grid()?.alpha_d(t, l)
            })
        }
    }
}

export! {
    /// ALPHA_INTERP at N points (TEFF(K), LOGG(K)), with one IERR(K) per point:
    /// a map over the HR plane has points inside and outside the grid.
    ///
    /// Fortran: `CALL ALPHA_INTERP_VEC(N, TEFF, LOGG, ALPHA, IERR)`, every
    /// argument but N an array of N. A bad N (< 0) or a null array sets
    /// IERR(1) = -1 when IERR is an array, and nothing else. TTAU_ERRMSG
    /// gives the message of the first point whose IERR is not 0.
    ///
    /// # Safety
    /// `teff`, `logg`, `alpha` and `ierr` must be valid for N elements, and
    /// `alpha` and `ierr` overlap no other array.
    aka [alpha_interp_vec__, trampedach_alpha_interp_vec]
    fn alpha_interp_vec_(n: *const FInt, teff: *const f64, logg: *const f64, alpha: *mut f64, ierr: *mut FInt) {
        // One copy: the AVX2 copy gained 2-3 % here (docs/performance.md).
        let outcome = panic_boundary(|| {
            // SAFETY: n is null or valid (caller contract).
            let len = unsafe { length(n, &[!teff.is_null(), !logg.is_null(), !alpha.is_null(), !ierr.is_null()]) }?;
            // SAFETY: valid for len elements, outputs not aliased (caller contract).
            let (teff, logg, alpha, ierr) = unsafe { (input(teff, len), input(logg, len), output(alpha, len), output(ierr, len)) };
            let grid = grid()?;
            let mut first: Option<Error> = None;
            for k in 0..len {
                let (t, l) = (teff[k], logg[k]);
                // The cell's record (inline: clear inside a triangle, or in
                // an outside cell of one or two edges), then the cell
                // table's other answers, then the general path.
                let found = match grid.value_first(t, l, Quantity::Alpha) {
                    First::Inside(v) => Ok((v, None)),
                    First::Rest(u, Some(r)) if r.outside_pair().is_some() => {
                        grid.value_in_outside_cell(r, u, l, Quantity::Alpha).map(|(v, n)| (v, Some(n))).ok_or(())
                    }
                    First::Rest(u, r) => grid.value_after(t, u, r, l, Quantity::Alpha).ok_or(()),
                };
                let (value, code) = match found {
                    Ok((v, None)) => (v, IERR_OK as FInt),
                    Ok((v, Some(nearest))) => {
                        if first.is_none() {
                            first = Some(Outside::new(t, l, nearest).into());
                        }
                        (v, IERR_OUTSIDE as FInt)
                    }
                    Err(()) => match grid.value_general(t, l, Quantity::Alpha) {
                        Ok(a) => match a.location {
                            Location::Inside => (a.value, IERR_OK as FInt),
                            Location::Outside(o) => {
                                first.get_or_insert_with(|| o.into());
                                (a.value, IERR_OUTSIDE as FInt)
                            }
                        },
                        Err(e) => {
                            let code = e.code() as FInt;
                            first.get_or_insert(e);
                            (f64::NAN, code)
                        }
                    },
                };
                alpha[k] = value;
                ierr[k] = code;
            }
            if let Some(e) = first {
                record(e);
            }
            Ok(())
        });
        if let Err(e) = outcome {
            // A bad N or array, or a panic: the only IERR there is to set.
            // SAFETY: ierr is null or valid for at least one element (caller contract).
            unsafe { put(ierr, record(e)) };
        }
    }
}
