//! The short paths of the routines called millions of times: ALPHA_INTERP,
//! ALPHA_SIGMA, HOPF_Q, T_OF_TAU and TAU_OF_T. The only hot-path file of
//! the boundary.
//!
//! Each export first tries [`alpha`] or [`depth_if_clear`]: inline, for a
//! loaded grid, non-null pointers and a point its cell's record places
//! clear inside a triangle, with no call and no panic in it (so with no
//! catch_unwind around it). When that does not answer, one call out of line
//! ([`alpha_next`], with the record already found; [`depth_general`]) takes
//! the cell table's other answers (an outside cell of one or two edges in a
//! small frame of its own, [`alpha_outside`]; a cell of several triangles,
//! outside the triangles) and then the general path, which gives every
//! other answer and error, under catch_unwind. The export thus keeps only
//! the short path's registers and a small stack frame.

use super::FInt;
use super::args::{arg, point};
use super::boundary::{guarded, record_outside, scalar};
use super::process::{grid, grid_of_grid_relation, grid_relation_fixed, loaded_grid, publish_grid_relation, ttau};
use crate::error::IERR_OK;
use crate::grid::{First, Grid, Quantity};
use crate::cells::Record;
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
    let Some(grid) = loaded_grid() else {
        return false;
    };
    if any_null(ierr as usize, inputs.map(|p| p as usize), outs.map(|p| p as usize)) {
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

/// Whether any of these addresses is 0: one test of their least, not one
/// branch each.
#[inline(always)]
fn any_null<const M: usize, const N: usize>(first: usize, inputs: [usize; M], outs: [usize; N]) -> bool {
    inputs.into_iter().chain(outs).fold(first, usize::min) == 0
}

/// ALPHA_INTERP or ALPHA_SIGMA: inline, for a loaded grid, non-null
/// pointers and a point its cell's record places clear inside a triangle,
/// the value from the triangle's plane; every other call goes on, with what
/// was found so far, in [`alpha_next`] (one call, out of line, its
/// arguments in registers: a jump).
///
/// # Safety
/// As the exports: every pointer null or valid.
#[inline(always)]
pub(super) unsafe fn alpha(teff: *const f64, logg: *const f64, out: *mut f64, ierr: *mut FInt, q: Quantity) {
    let Some(grid) = loaded_grid() else {
        // SAFETY: the pointers are null or valid (caller contract).
        return unsafe { alpha_general(teff, logg, out, ierr, q) };
    };
    if any_null(ierr as usize, [teff as usize, logg as usize], [out as usize]) {
        // SAFETY: as above.
        return unsafe { alpha_general(teff, logg, out, ierr, q) };
    }
    // SAFETY: non-null (checked) and valid for reads (caller contract).
    let (t, l) = unsafe { (*teff, *logg) };
    // Not under catch_unwind: value_first has no call and no panic in it
    // (every table is read with `get`), as the disassembly of the export
    // shows (make bench's figures are of that code).
    match grid.value_first(t, l, q) {
        First::Inside(value) => {
            // SAFETY: non-null (checked) and valid for writes (caller contract).
            unsafe {
                *out = value;
                *ierr = IERR_OK as FInt;
            }
        }
        // SAFETY: as above, and non-null.
        First::Rest(u, record) => unsafe { alpha_next(teff, logg, out, ierr, q, u, record) },
    }
}

/// ALPHA_INTERP or ALPHA_SIGMA where [`alpha`] did not answer: an outside
/// cell of one or two edges in a small frame ([`alpha_outside`], baseline
/// code in both copies of the exports: an AVX2 copy of it gained 3 %,
/// docs/performance.md), every other point in [`alpha_rest`].
///
/// # Safety
/// As the exports, and every pointer non-null.
#[inline(never)]
unsafe fn alpha_next(teff: *const f64, logg: *const f64, out: *mut f64, ierr: *mut FInt, q: Quantity, u: f64, record: Option<&'static Record>) {
    match (loaded_grid(), record) {
        (Some(grid), Some(r)) if r.outside_pair().is_some() => {
            // SAFETY: non-null and valid (caller contract).
            let (t, l) = unsafe { (*teff, *logg) };
            // SAFETY: as above.
            unsafe { alpha_outside(grid, t, l, out, ierr, q, u, r) }
        }
        // SAFETY: as above.
        _ => unsafe { alpha_rest(teff, logg, out, ierr, q, u, record) },
    }
}

/// ALPHA_INTERP or ALPHA_SIGMA in an outside cell of one or two boundary
/// edges (most calls outside the grid): the value at the nearest boundary
/// point and IERR 1, with no call but the one that keeps the point for the
/// message, and no panic (as value_first), in a frame of its own.
///
/// # Safety
/// `out` and `ierr` non-null and valid for writes.
#[inline(never)]
#[allow(clippy::too_many_arguments)]
unsafe fn alpha_outside(grid: &Grid, t: f64, l: f64, out: *mut f64, ierr: *mut FInt, q: Quantity, u: f64, r: &Record) {
    let (value, code) = match grid.value_in_outside_cell(r, u, l, q) {
        Some((value, nearest)) => (value, record_outside(Outside::new(t, l, nearest))),
        // Never (the record names its edges): the general path's answer.
        None => return unsafe { alpha_general(&t, &l, out, ierr, q) },
    };
    // SAFETY: non-null and valid for writes (caller contract).
    unsafe {
        *out = value;
        *ierr = code;
    }
}

/// ALPHA_INTERP or ALPHA_SIGMA where [`alpha`] did not answer, from what
/// it found (u = log10 Teff, unchecked, and the point's cell record, if
/// any): outside the triangles, the cell table's answer and IERR 1; the
/// cell table's other answers (a cell of several triangles); then the
/// general path, which gives every other answer and error.
///
/// # Safety
/// As the exports, and every pointer non-null.
#[inline(never)]
unsafe fn alpha_rest(teff: *const f64, logg: *const f64, out: *mut f64, ierr: *mut FInt, q: Quantity, u: f64, record: Option<&'static Record>) {
    // SAFETY: non-null, valid (caller contract).
    let (t, l) = unsafe { (*teff, *logg) };
    if let Some(grid) = loaded_grid() {
        if let Ok(Some((value, nearest))) = guarded(|| grid.value_after(t, u, record, l, q)) {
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
    // SAFETY: as above.
    unsafe { alpha_general(teff, logg, out, ierr, q) }
}

/// ALPHA_INTERP or ALPHA_SIGMA by the general path, which gives every
/// answer and error (null pointers and a grid not yet loaded included).
///
/// # Safety
/// As the exports: every pointer null or valid.
#[inline(never)]
unsafe fn alpha_general(teff: *const f64, logg: *const f64, out: *mut f64, ierr: *mut FInt, q: Quantity) {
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
    let Some(grid) = grid_of_grid_relation() else {
        return false;
    };
    if any_null(ierr as usize, inputs.map(|p| p as usize), outs.map(|p| p as usize)) {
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
            publish_grid_relation();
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
        });
        // The relation and the grid are fixed now, if they ever will be.
        publish_grid_relation();
    }
}

/// N values as one result, for [`scalar`].
pub(super) struct Values<const N: usize>(pub [f64; N]);

impl<const N: usize> super::boundary::Outputs<N> for Values<N> {
    fn outputs(&self) -> [f64; N] {
        self.0
    }
}
