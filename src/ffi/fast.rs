//! The short paths of the routines called millions of times: ALPHA_INTERP,
//! ALPHA_SIGMA, HOPF_Q, T_OF_TAU and TAU_OF_T. The only hot-path file of
//! the boundary.
//!
//! Each export first tries [`alpha`] or [`depth_if_clear`]: inline, for a
//! loaded grid, non-null pointers and a point its cell's record places
//! clear inside a triangle, with no call and no panic in it (so with no
//! catch_unwind around it). When that does not answer, one call out of line
//! ([`alpha_rest`], with the record already found; [`depth_general`]) takes
//! the cell table's other answers (a cell of several triangles, outside the
//! triangles) and then the general path, which gives every other answer and
//! error, under catch_unwind. The export thus keeps only the short path's
//! registers and a small stack frame.

use super::FInt;
use super::args::{arg, point};
use super::boundary::{guarded, record_outside, scalar};
use super::process::{LOADED, grid, grid_relation_fixed, ttau};
use crate::error::IERR_OK;
use crate::grid::{Grid, Quantity};
use crate::locate::Probe;
use crate::located::{Interp, Outside};
use crate::relation::Relation;
use crate::ttau::Ttau;

/// The short path of a routine: when the grid is already loaded, no
/// pointer is null, and `f` answers (valid arguments, and a place the cell
/// table gives: the values and, outside, the nearest boundary point), write
/// its values and IERR (0, or 1 with the point kept for its message) and
/// return true. Otherwise, or if `f` panics, false: the caller takes the
/// general path. Inputs 0 and 1 are Teff and log g.
///
/// # Safety
/// Every pointer must be null or valid (reads for `inputs`, writes for
/// `outs` and `ierr`).
#[inline(always)]
unsafe fn short<const M: usize, const N: usize>(
    inputs: [*const f64; M],
    outs: [*mut f64; N],
    ierr: *mut FInt,
    f: impl FnOnce(&'static Grid, [f64; M]) -> Option<([f64; N], Option<(f64, f64)>)>,
) -> bool {
    let Some(Ok(grid)) = LOADED.get().map(|l| l.grid.as_ref()) else {
        return false;
    };
    if ierr.is_null() || inputs.iter().any(|p| p.is_null()) || outs.iter().any(|p| p.is_null()) {
        return false;
    }
    // SAFETY: non-null (checked) and valid for reads (caller contract).
    let x = inputs.map(|p| unsafe { *p });
    match guarded(|| f(grid, x)) {
        Ok(Some((values, nearest))) => {
            for (p, v) in outs.into_iter().zip(values) {
                // SAFETY: non-null (checked) and valid for writes (caller contract).
                unsafe { *p = v };
            }
            let code = match nearest {
                None => IERR_OK as FInt,
                Some(n) => record_outside(Outside::new(x[0], x[1], n)),
            };
            // SAFETY: as above.
            unsafe { *ierr = code };
            true
        }
        _ => false,
    }
}

/// ALPHA_INTERP or ALPHA_SIGMA: inline, for a loaded grid, non-null
/// pointers and a point its cell's record places clear inside a triangle,
/// the value from the triangle's plane; every other call goes on, with what
/// was found so far, in [`alpha_rest`] (one call, out of line).
///
/// # Safety
/// As the exports: every pointer null or valid.
#[inline(always)]
pub(super) unsafe fn alpha(teff: *const f64, logg: *const f64, out: *mut f64, ierr: *mut FInt, q: Quantity) {
    let Some(Ok(grid)) = LOADED.get().map(|l| l.grid.as_ref()) else {
        // SAFETY: the pointers are null or valid (caller contract).
        return unsafe { alpha_rest(teff, logg, out, ierr, q, None) };
    };
    if teff.is_null() || logg.is_null() || out.is_null() || ierr.is_null() {
        // SAFETY: as above.
        return unsafe { alpha_rest(teff, logg, out, ierr, q, None) };
    }
    // SAFETY: non-null (checked) and valid for reads (caller contract).
    let (t, l) = unsafe { (*teff, *logg) };
    // Not under catch_unwind: value_first has no call and no panic in it
    // (every table is read with `get`), as the disassembly of the export
    // shows (make bench's figures are of that code).
    match grid.value_first(t, l, q) {
        Ok(value) => {
            // SAFETY: non-null (checked) and valid for writes (caller contract).
            unsafe {
                *out = value;
                *ierr = IERR_OK as FInt;
            }
        }
        // SAFETY: as above.
        Err(first) => unsafe { alpha_rest(teff, logg, out, ierr, q, first.map(|(u, p)| (grid, u, p))) },
    }
}

/// ALPHA_INTERP or ALPHA_SIGMA where [`alpha`] did not answer: from its
/// probe (`first`: the grid, u = log10 Teff and what the cell held), the
/// cell table's other answers (a cell of several triangles, outside the
/// triangles), then the general path, which gives every other answer and
/// error.
///
/// # Safety
/// As the exports: every pointer null or valid, and non-null when `first`
/// is given.
#[inline(never)]
unsafe fn alpha_rest(teff: *const f64, logg: *const f64, out: *mut f64, ierr: *mut FInt, q: Quantity, first: Option<(&'static Grid, f64, Probe<'static>)>) {
    if let Some((grid, u, p)) = first {
        // SAFETY: non-null when `first` is given, valid (caller contract).
        let (t, l) = unsafe { (*teff, *logg) };
        if let Ok(Some((value, nearest))) = guarded(|| grid.value_rest(u, p, l, q)) {
            let code = match nearest {
                None => IERR_OK as FInt,
                Some(n) => record_outside(Outside::new(t, l, n)),
            };
            // SAFETY: as above.
            unsafe {
                *out = value;
                *ierr = code;
            }
            return;
        }
    }
    // SAFETY: the pointers are null or valid (caller contract).
    unsafe {
        scalar(ierr, [out], || {
            let (t, l) = point(teff, logg)?;
            grid()?.value_general(t, l, q)
        })
    }
}

/// What a routine of (Teff, log g, x) computes on its short paths, x being
/// tau (q, T) or T (tau).
#[derive(Clone, Copy, PartialEq)]
pub(super) enum AtDepth {
    /// HOPF_Q: q and dq/dtau at tau.
    Hopf,
    /// T_OF_TAU: T and dT/dtau at tau.
    Temperature,
    /// TAU_OF_T: tau at T (the second output unused).
    Tau,
}

/// The short path of a routine of (Teff, log g, x), on the grid relation
/// once it is fixed: `f` gets the relation and the three inputs.
///
/// # Safety
/// As the exports: every pointer null or valid.
#[inline(always)]
pub(super) unsafe fn depth<const N: usize>(
    inputs: [*const f64; 3],
    outs: [*mut f64; N],
    ierr: *mut FInt,
    f: impl FnOnce(Ttau<'static>, [f64; 3]) -> Option<([f64; N], Option<(f64, f64)>)>,
) -> bool {
    // SAFETY: the pointers are null or valid (caller contract).
    grid_relation_fixed() && unsafe { short(inputs, outs, ierr, |g, x| f(g.ttau(Relation::Grid), x)) }
}

/// HOPF_Q, T_OF_TAU or TAU_OF_T (`what`, a constant in each export) clear
/// inside a triangle: true when it answered. Not under catch_unwind, as
/// [`alpha`]'s: the `*_if_clear` paths have no
/// call and no panic in it, as the export's disassembly shows; a guard
/// around it would not be inlined, and would cost a call and its spills.
///
/// # Safety
/// As the exports: every pointer null or valid.
#[inline(always)]
pub(super) unsafe fn depth_if_clear<const N: usize>(inputs: [*const f64; 3], outs: [*mut f64; N], ierr: *mut FInt, what: AtDepth) -> bool {
    if !grid_relation_fixed() {
        return false;
    }
    let Some(Ok(grid)) = LOADED.get().map(|l| l.grid.as_ref()) else {
        return false;
    };
    if ierr.is_null() || inputs.iter().any(|p| p.is_null()) || outs.iter().any(|p| p.is_null()) {
        return false;
    }
    // SAFETY: non-null (checked) and valid for reads (caller contract).
    let [t, l, x] = inputs.map(|p| unsafe { *p });
    let r = grid.ttau(Relation::Grid);
    let values = match what {
        AtDepth::Hopf => r.hopf_q_if_clear(t, l, x).map(|h| [h.q, h.dq_dtau]),
        AtDepth::Temperature => r.t_of_tau_if_clear(t, l, x).map(|v| [v.t, v.dt_dtau]),
        AtDepth::Tau => r.tau_of_t_if_clear(t, l, x).map(|tau| [tau, f64::NAN]),
    };
    let Some(v) = values else {
        return false;
    };
    for (p, v) in outs.into_iter().zip(v) {
        // SAFETY: non-null (checked) and valid for writes (caller contract).
        unsafe { *p = v };
    }
    // SAFETY: as above.
    unsafe { *ierr = IERR_OK as FInt };
    true
}

/// HOPF_Q, T_OF_TAU or TAU_OF_T where the short path did not answer: the
/// cell table's other answers, then the general path. The relation is
/// checked before the arguments, as every routine of q orders its errors.
///
/// # Safety
/// As the exports: every pointer null or valid.
#[inline(never)]
pub(super) unsafe fn depth_general<const N: usize>(teff: *const f64, logg: *const f64, x: *const f64, outs: [*mut f64; N], ierr: *mut FInt, what: AtDepth) {
    // SAFETY: the pointers are null or valid (caller contract).
    unsafe {
        let by_cells = depth([teff, logg, x], outs, ierr, |r, [t, l, x]| {
            let (v, n) = match what {
                AtDepth::Hopf => r.hopf_q_by_cells(t, l, x).map(|(h, n)| ([h.q, h.dq_dtau], n)),
                AtDepth::Temperature => r.t_of_tau_by_cells(t, l, x).map(|(v, n)| ([v.t, v.dt_dtau], n)),
                AtDepth::Tau => r.tau_of_t_by_cells(t, l, x).map(|(tau, n)| ([tau, f64::NAN], n)),
            }?;
            Some((std::array::from_fn(|k| v[k]), n))
        });
        if by_cells {
            return;
        }
        scalar(ierr, outs, || {
            let relation = ttau()?;
            let (t, l) = point(teff, logg)?;
            let (v, location) = match what {
                AtDepth::Hopf => {
                    let h = relation.hopf_q_general(t, l, arg(x, "tau")?)?;
                    ([h.value.q, h.value.dq_dtau], h.location)
                }
                AtDepth::Temperature => {
                    let v = relation.t_of_tau_general(t, l, arg(x, "tau")?)?;
                    ([v.value.t, v.value.dt_dtau], v.location)
                }
                AtDepth::Tau => {
                    let tau = relation.tau_of_t_general(t, l, arg(x, "t")?)?;
                    ([tau.value, f64::NAN], tau.location)
                }
            };
            Ok(Interp { value: Values(std::array::from_fn(|k| v[k])), location })
        })
    }
}

/// N values as one result, for [`scalar`].
pub(super) struct Values<const N: usize>(pub [f64; N]);

impl<const N: usize> super::boundary::Outputs<N> for Values<N> {
    fn outputs(&self) -> [f64; N] {
        self.0
    }
}
