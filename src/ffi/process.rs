//! The process's state: its one grid, loaded and triangulated once, and its
//! one T(tau) relation.
//!
//! The grid is loaded on the first call of any routine: from the source
//! given to `TTAU_INIT`, else the one named by `TRAMPEDACH_DATA`, else the
//! embedded `TtauFeH0.dat`; the source `table1` is the compiled-in Table 1
//! (alpha and sigma only). Its triangles are those of the topology chosen by
//! `TTAU_SET_TRIANGULATION`, else `TRAMPEDACH_TRIANGULATION`, else the
//! routine's. The outcome of that one load, grid or error, is kept for the
//! life of the process. The T(tau) relation is fixed likewise, by
//! `TTAU_SET_RELATION` or `TRAMPEDACH_TTAU`.

use std::sync::atomic::{AtomicI32, AtomicPtr, AtomicU64, Ordering};

use once_cell::sync::OnceCell;

use super::boundary::install_quiet_panic_hook;
use crate::error::Error;
use crate::grid::Grid;
use crate::relation::Relation;
use crate::triangulation::Topology;
use super::FInt;

/// The one load of the process: what was asked for, and its outcome.
pub(super) struct Loaded {
    /// The source given (TTAU_INIT or TRAMPEDACH_DATA), or None for the embedded file.
    path: Option<String>,
    pub(super) grid: Result<Grid, Error>,
}

pub(super) static LOADED: OnceCell<Loaded> = OnceCell::new();

/// How many times a grid load was started in this process (0 or 1: the
/// thread tests count it).
pub(super) static LOADS: AtomicI32 = AtomicI32::new(0);

fn load(path: Option<String>) -> Loaded {
    LOADS.fetch_add(1, Ordering::SeqCst);
    install_quiet_panic_hook();
    let path = path.or_else(|| std::env::var("TRAMPEDACH_DATA").ok().filter(|p| !p.trim().is_empty()));
    let grid = topology().and_then(|topology| Grid::load(path.as_deref(), topology));
    Loaded { path, grid }
}

/// The process's grid, loaded on first use.
pub(super) fn grid() -> Result<&'static Grid, Error> {
    publish(LOADED.get_or_init(|| load(None))).grid.as_ref().map_err(Clone::clone)
}

/// The grid's address once it has loaded without error (else null), for
/// the fast paths: one load and a test, where LOADED's state and its
/// outcome are two of each.
static GRID: AtomicPtr<Grid> = AtomicPtr::new(std::ptr::null_mut());

/// Make the outcome of the load known to [`loaded_grid`].
fn publish(loaded: &'static Loaded) -> &'static Loaded {
    if let Ok(g) = &loaded.grid {
        GRID.store((g as *const Grid).cast_mut(), Ordering::Release);
    }
    loaded
}

/// The grid, if it has loaded without error.
#[inline(always)]
pub(super) fn loaded_grid() -> Option<&'static Grid> {
    let p = GRID.load(Ordering::Acquire);
    // SAFETY: null, or the address of the grid in LOADED, which is set once
    // and lives, unmoved and unchanged (a Grid has no interior
    // mutability), for the rest of the process; only shared references
    // are made from it.
    unsafe { p.cast_const().as_ref() }
}

/// The triangulation of the process: chosen by TTAU_SET_TRIANGULATION,
/// else by TRAMPEDACH_TRIANGULATION (read once, by the load), else the
/// routine's.
static TOPOLOGY: OnceCell<Result<Topology, Error>> = OnceCell::new();

fn topology() -> Result<Topology, Error> {
    TOPOLOGY
        .get_or_init(|| match std::env::var("TRAMPEDACH_TRIANGULATION") {
            Ok(name) if !name.trim().is_empty() => Topology::from_name(&name),
            _ => Ok(Topology::Routine),
        })
        .clone()
}

/// The T(tau) relation of the process: chosen by TTAU_SET_RELATION, else
/// by TRAMPEDACH_TTAU (read once, by the first call that uses q), else the grid.
static RELATION: OnceCell<Result<Relation, Error>> = OnceCell::new();

fn relation() -> Result<Relation, Error> {
    RELATION
        .get_or_init(|| match std::env::var("TRAMPEDACH_TTAU") {
            Ok(name) if !name.trim().is_empty() => Relation::from_name(&name),
            _ => Ok(Relation::Grid),
        })
        .clone()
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
    matches!(RELATION.get(), Some(Ok(Relation::Grid)))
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
fn fix<T: Copy + PartialEq>(cell: &OnceCell<Result<T, Error>>, wanted: T, what: &'static str, name: fn(T) -> &'static str) -> Result<(), Error> {
    let mut set_here = false;
    let active = cell.get_or_init(|| {
        set_here = true;
        Ok(wanted)
    });
    match active {
        Ok(r) if set_here || *r == wanted => Ok(()),
        Ok(r) => Err(Error::AlreadyFixed { what, requested: name(wanted), active: name(*r) }),
        Err(_) => Err(Error::AlreadyFixed { what, requested: name(wanted), active: "(an invalid name in the environment)" }),
    }
}

pub(super) fn set_relation(name: &[u8]) -> Result<(), Error> {
    let wanted = Relation::from_name(&String::from_utf8_lossy(name))?;
    fix(&RELATION, wanted, "T(tau) relation", Relation::name)
}

pub(super) fn set_triangulation(name: &[u8]) -> Result<(), Error> {
    let wanted = Topology::from_name(&String::from_utf8_lossy(name))?;
    // After the load the grid's own topology is the one in use.
    if let Some(Loaded { grid: Ok(g), .. }) = LOADED.get() {
        if g.topology() != wanted {
            return Err(Error::AlreadyFixed { what: "triangulation", requested: wanted.name(), active: g.topology().name() });
        }
    }
    fix(&TOPOLOGY, wanted, "triangulation", Topology::name)
}

pub(super) fn init(path: &[u8]) -> Result<(), Error> {
    if path.is_empty() {
        return Err(Error::BlankArgument { name: "path", expected: "a data file's name, or 'table1'" });
    }
    let requested = String::from_utf8_lossy(path).into_owned();
    let mut loaded_here = false;
    let loaded = publish(LOADED.get_or_init(|| {
        loaded_here = true;
        load(Some(requested.clone()))
    }));
    if !loaded_here && loaded.path.as_deref() != Some(requested.as_str()) {
        let source = match (&loaded.grid, &loaded.path) {
            (Ok(g), _) => g.source().to_string(),
            (Err(_), Some(p)) => format!("file {p} (which failed to load)"),
            (Err(_), None) => "the embedded TtauFeH0.dat".to_string(),
        };
        return Err(Error::AlreadyLoaded { requested: requested.into(), loaded: source.into() });
    }
    loaded.grid.as_ref().map(|_| ()).map_err(Clone::clone)
}
