//! The process's state: its one grid, loaded and triangulated once, and its
//! one T(tau) relation.
//!
//! The grid is loaded on the first call of any routine: from the source
//! given to `TTAU_INIT`, else the one named by `TRAMPEDACH_DATA`, else the
//! embedded `TtauFeH0.dat`; the source `table1` is the compiled-in Table 1
//! (alpha and sigma only). Its triangles are those of the topology chosen by
//! `TTAU_SET_TRIANGULATION`, else `TRAMPEDACH_TRIANGULATION`, else the
//! routine's. A grid that has loaded is kept for the life of the process. A
//! load that failed loaded nothing: its error answers every call until a
//! later `TTAU_INIT` (or `TTAU_SET_TRIANGULATION`) tries again. The T(tau)
//! relation is fixed by its first use, by `TTAU_SET_RELATION` or
//! `TRAMPEDACH_TTAU`; an invalid name in the environment fixes nothing.

use std::sync::atomic::{AtomicI32, AtomicPtr, AtomicU64, Ordering};
use std::sync::{Mutex, MutexGuard};

use once_cell::sync::OnceCell;

use super::boundary::install_quiet_panic_hook;
use crate::error::Error;
use crate::grid::Grid;
use crate::relation::Relation;
use crate::triangulation::Topology;
use super::FInt;

/// The grid of the process, once a load has succeeded.
pub(super) struct Loaded {
    /// The source given (TTAU_INIT or TRAMPEDACH_DATA), or None for the embedded file.
    path: Option<String>,
    pub(super) grid: Grid,
}

/// Set once, by the first load that succeeds; read without a lock.
static LOADED: OnceCell<Loaded> = OnceCell::new();

/// What a load needs and leaves behind before a grid is loaded. Every load
/// runs under this lock, so that threads racing the first call (or a
/// retry) load once, and a triangulation chosen meanwhile is not lost.
struct Pending {
    /// TTAU_SET_TRIANGULATION's choice (the first one wins).
    topology: Option<Topology>,
    /// The error of the last load, if it failed: the answer of every call
    /// until TTAU_INIT or TTAU_SET_TRIANGULATION lets a load try again.
    failed: Option<Error>,
}

static PENDING: Mutex<Pending> = Mutex::new(Pending { topology: None, failed: None });

/// The lock of [`PENDING`]. A panic under it (caught at the boundary) leaves
/// the state as it was, so a poisoned lock is used as it is.
fn pending() -> MutexGuard<'static, Pending> {
    PENDING.lock().unwrap_or_else(|poisoned| poisoned.into_inner())
}

/// How many grid loads this process has started: 1 after the first use,
/// more only if a load failed and was tried again (the thread tests count it).
pub(super) static LOADS: AtomicI32 = AtomicI32::new(0);

/// Load the grid from `path` (None: TRAMPEDACH_DATA, else the embedded
/// file), under the lock; keep the grid, or the error.
fn load(pending: &mut Pending, path: Option<String>) -> Result<&'static Grid, Error> {
    LOADS.fetch_add(1, Ordering::SeqCst);
    install_quiet_panic_hook();
    let path = path.or_else(|| std::env::var("TRAMPEDACH_DATA").ok().filter(|p| !p.trim().is_empty()));
    let topology = match pending.topology {
        Some(t) => Ok(t),
        None => env_topology(),
    };
    match topology.and_then(|topology| Grid::load(path.as_deref(), topology)) {
        Ok(grid) => {
            pending.failed = None;
            // Under the lock and with LOADED unset, this set is the only one.
            let loaded = LOADED.get_or_init(|| Loaded { path, grid });
            GRID.store((&loaded.grid as *const Grid).cast_mut(), Ordering::Release);
            Ok(&loaded.grid)
        }
        Err(e) => {
            pending.failed = Some(e.clone());
            Err(e)
        }
    }
}

/// The process's grid, loaded on first use.
#[inline]
pub(super) fn grid() -> Result<&'static Grid, Error> {
    match LOADED.get() {
        Some(loaded) => Ok(&loaded.grid),
        None => first_grid(),
    }
}

/// [`grid`] before a load has succeeded: load it, or give the failed load's error.
#[cold]
fn first_grid() -> Result<&'static Grid, Error> {
    let mut pending = pending();
    if let Some(loaded) = LOADED.get() {
        return Ok(&loaded.grid);
    }
    match &pending.failed {
        Some(e) => Err(e.clone()),
        None => load(&mut pending, None),
    }
}

/// The grid's address once it has loaded (else null), for the fast paths:
/// one load and a test.
static GRID: AtomicPtr<Grid> = AtomicPtr::new(std::ptr::null_mut());

/// The grid, if it has loaded.
#[inline(always)]
pub(super) fn loaded_grid() -> Option<&'static Grid> {
    let p = GRID.load(Ordering::Acquire);
    // SAFETY: null, or the address of the grid in LOADED, which is set once
    // and lives, unmoved and unchanged (a Grid has no interior
    // mutability), for the rest of the process; only shared references
    // are made from it.
    unsafe { p.cast_const().as_ref() }
}

/// TRAMPEDACH_TRIANGULATION, read once: the routine's when unset.
fn env_topology() -> Result<Topology, Error> {
    static ENV: OnceCell<Result<Topology, Error>> = OnceCell::new();
    ENV.get_or_init(|| match std::env::var("TRAMPEDACH_TRIANGULATION") {
        Ok(name) if !name.trim().is_empty() => Topology::from_name(&name),
        _ => Ok(Topology::Routine),
    })
    .clone()
}

/// The T(tau) relation of the process, once fixed: by TTAU_SET_RELATION,
/// else by TRAMPEDACH_TTAU at the first call that uses q, else the grid.
static RELATION: OnceCell<Relation> = OnceCell::new();

/// TRAMPEDACH_TTAU, read once: None when unset.
fn env_relation() -> Result<Option<Relation>, Error> {
    static ENV: OnceCell<Result<Option<Relation>, Error>> = OnceCell::new();
    ENV.get_or_init(|| match std::env::var("TRAMPEDACH_TTAU") {
        Ok(name) if !name.trim().is_empty() => Relation::from_name(&name).map(Some),
        _ => Ok(None),
    })
    .clone()
}

/// The process's relation, fixed by this call if it is the first to use one.
fn relation() -> Result<Relation, Error> {
    if let Some(r) = RELATION.get() {
        return Ok(*r);
    }
    // An invalid TRAMPEDACH_TTAU fixes nothing: each call says so, and
    // TTAU_SET_RELATION may still choose.
    let wanted = env_relation()?.unwrap_or(Relation::Grid);
    Ok(*RELATION.get_or_init(|| wanted))
}

/// The process's relation on the process's grid.
pub(super) fn ttau() -> Result<crate::Ttau<'static>, Error> {
    Ok(grid()?.ttau(relation()?))
}

/// The atmosphere's settings of TTAU_SET_ATMOSPHERE in one word, so that a
/// call reads both at once: the tolerance's bits (0.0 for the default) and,
/// in the sign bit (a tolerance is never negative), P(0) left out.
static ATMOSPHERE: AtomicU64 = AtomicU64::new(0);
const NO_PRAD_TOP: u64 = 1 << 63;

/// Smallest and largest tolerance TTAU_SET_ATMOSPHERE accepts (0 is the default).
pub(super) const TOL_RANGE: (f64, f64) = (1e-14, 1e-2);

pub(super) fn set_atmosphere(tol: f64, prad_top: FInt) -> Result<(), Error> {
    crate::error::not_subnormal("tol", tol)?;
    if !(tol == 0.0 || (TOL_RANGE.0..=TOL_RANGE.1).contains(&tol)) {
        return Err(Error::InvalidArgument { name: "tol", value: tol, expected: "0 (the default) or a tolerance in [1e-14, 1e-2]" });
    }
    let prad = match prad_top {
        1 => 0,
        0 => NO_PRAD_TOP,
        _ => return Err(Error::InvalidArgument { name: "prad_top", value: prad_top as f64, expected: "1 (P(0) = a T(0)^4/3) or 0 (P(0) = 0)" }),
    };
    ATMOSPHERE.store((tol + 0.0).to_bits() | prad, Ordering::Relaxed);
    Ok(())
}

/// The process's atmosphere: its relation with the settings of TTAU_SET_ATMOSPHERE.
pub(super) fn atmosphere() -> Result<crate::Atmosphere<'static>, Error> {
    let word = ATMOSPHERE.load(Ordering::Relaxed);
    let tol = f64::from_bits(word & !NO_PRAD_TOP);
    let atm = ttau()?.atmosphere().radiation_at_top(word & NO_PRAD_TOP == 0);
    Ok(if tol > 0.0 { atm.tolerance(tol) } else { atm })
}

/// The process's relation when it is already fixed as the grid: the short
/// paths' test (they answer only for the grid relation).
#[inline(always)]
pub(super) fn grid_relation_fixed() -> bool {
    matches!(RELATION.get(), Some(Relation::Grid))
}

/// The grid, published once it has loaded and the relation is fixed as
/// the grid: the short paths of q read both facts in one load.
static GRID_RELATION: AtomicPtr<Grid> = AtomicPtr::new(std::ptr::null_mut());

/// The grid, if it has loaded and the process's relation is the grid
/// (else None: the general path, which publishes it when it can).
#[inline(always)]
pub(super) fn grid_of_grid_relation() -> Option<&'static Grid> {
    let p = GRID_RELATION.load(Ordering::Acquire);
    // SAFETY: null, or the grid's address as in `loaded_grid`.
    unsafe { p.cast_const().as_ref() }
}

/// Publish the grid for [`grid_of_grid_relation`] once both facts hold.
/// The general path of HOPF_Q, T_OF_TAU and TAU_OF_T (every call their
/// short path does not answer) calls this after its answer, so that the
/// short path answers from the next call on, whichever thread loaded the
/// grid or fixed the relation.
pub(super) fn publish_grid_relation() {
    // Once published, a load and no store: the general path runs for every
    // point outside the triangles, and a store would pass the cache line
    // between the cores of an OpenMP code on every such call.
    if !GRID_RELATION.load(Ordering::Relaxed).is_null() {
        return;
    }
    if let (true, Some(g)) = (grid_relation_fixed(), loaded_grid()) {
        GRID_RELATION.store((g as *const Grid).cast_mut(), Ordering::Release);
    }
}

/// Fix a choice held in `cell`: the first one wins; the same one again is
/// fine; another is too late (IERR -4).
fn fix<T: Copy + PartialEq>(cell: &OnceCell<T>, wanted: T, what: &'static str, name: fn(T) -> &'static str) -> Result<(), Error> {
    let active = *cell.get_or_init(|| wanted);
    if active == wanted { Ok(()) } else { Err(Error::AlreadyFixed { what, requested: name(wanted), active: name(active) }) }
}

pub(super) fn set_relation(name: &[u8]) -> Result<(), Error> {
    let wanted = Relation::from_name(&String::from_utf8_lossy(name))?;
    fix(&RELATION, wanted, "T(tau) relation", Relation::name)
}

/// Choose the triangulation: before a grid has loaded, the first choice
/// wins and lets a failed load try again; after, only the grid's own is fine.
pub(super) fn set_triangulation(name: &[u8]) -> Result<(), Error> {
    let wanted = Topology::from_name(&String::from_utf8_lossy(name))?;
    let too_late = |active: Topology| Error::AlreadyFixed { what: "triangulation", requested: wanted.name(), active: active.name() };
    if let Some(loaded) = LOADED.get() {
        return if loaded.grid.topology() == wanted { Ok(()) } else { Err(too_late(loaded.grid.topology())) };
    }
    let mut pending = pending();
    if let Some(loaded) = LOADED.get() {
        return if loaded.grid.topology() == wanted { Ok(()) } else { Err(too_late(loaded.grid.topology())) };
    }
    match pending.topology {
        Some(active) if active != wanted => Err(too_late(active)),
        _ => {
            pending.topology = Some(wanted);
            pending.failed = None;
            Ok(())
        }
    }
}

/// TTAU_INIT: load `path` now, unless a grid is loaded already (fine if from
/// this same source, else too late). After a failed load it tries again.
pub(super) fn init(path: &[u8]) -> Result<(), Error> {
    if path.is_empty() {
        return Err(Error::BlankArgument { name: "path", expected: "a data file's name, or 'table1'" });
    }
    let requested = String::from_utf8_lossy(path).into_owned();
    let same_source = |loaded: &Loaded| {
        if loaded.path.as_deref() == Some(requested.as_str()) {
            Ok(())
        } else {
            Err(Error::AlreadyLoaded { requested: requested.as_str().into(), loaded: loaded.grid.source().to_string().into() })
        }
    };
    if let Some(loaded) = LOADED.get() {
        return same_source(loaded);
    }
    let mut pending = pending();
    if let Some(loaded) = LOADED.get() {
        return same_source(loaded);
    }
    load(&mut pending, Some(requested.clone())).map(|_| ())
}
