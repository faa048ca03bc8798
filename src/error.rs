//! The one place that defines trampedach's error codes and their messages.
//!
//! Rust callers get [`Error`] in a `Result`; the C/Fortran boundary turns the
//! same value into an `IERR` with [`Error::code`] and a message with its
//! `Display` implementation. The `IERR_*` constants are exported to the C
//! header; the Fortran module repeats them (a test keeps the two equal).

use std::fmt;
use std::sync::Arc;

/// Success.
pub const IERR_OK: i32 = 0;
/// Outside the grid's convex hull: the value was taken at the nearest point of
/// the hull. It is valid, but extrapolated.
pub const IERR_OUTSIDE: i32 = 1;
/// Invalid argument: NaN, Inf, Teff <= 0, tau <= 0, T <= 0, or an unknown name.
pub const IERR_INVALID: i32 = -1;
/// Data not available: no Hopf-function table loaded, or the data file could
/// not be read or parsed.
pub const IERR_NO_DATA: i32 = -2;
/// No solution: TAU_OF_T with T at or below T(tau -> 0).
pub const IERR_NO_SOLUTION: i32 = -3;
/// TTAU_INIT called after the grid was already loaded from another source,
/// or TTAU_SET_RELATION after another relation was already in use.
pub const IERR_ALREADY_LOADED: i32 = -4;
/// Internal error: a bug in trampedach was caught at the library boundary.
pub const IERR_INTERNAL: i32 = -5;

/// Everything that can go wrong, with enough context for a human message.
///
/// Strings are shared (`Arc<str>`) so that cloning an error, as the C boundary
/// does to remember each thread's last error, never copies text.
#[derive(Clone, Debug, PartialEq)]
pub enum Error {
    /// An argument is NaN, infinite or out of its physical domain.
    InvalidArgument {
        /// Argument name as the caller knows it (`"teff"`, `"tau"`, ...).
        name: &'static str,
        /// The value passed.
        value: f64,
        /// What was required, e.g. `"a finite number > 0"`.
        expected: &'static str,
    },
    /// The point is outside the convex hull of the simulation grid. Values are
    /// still available (taken at the nearest hull point); this variant is what
    /// a caller gets when it asks for strictly interpolated values, and what
    /// the C boundary reports with IERR = 1.
    Outside {
        /// Requested effective temperature, K.
        teff: f64,
        /// Requested log10 g (cgs).
        log_g: f64,
        /// Effective temperature of the nearest hull point, K.
        nearest_teff: f64,
        /// log10 g (cgs) of the nearest hull point.
        nearest_log_g: f64,
    },
    /// A T(tau) relation name that is not one of [`crate::Relation::ALL`].
    UnknownRelation {
        /// The name given.
        name: Arc<str>,
    },
    /// The relation needs the solar simulation (30), which the grid lacks.
    NoSolarSimulation {
        /// Description of the loaded source.
        source: Arc<str>,
    },
    /// The grid has alpha only (the embedded Table 1); q(tau) needs the data file.
    NoHopfTable {
        /// Description of the loaded source.
        source: Arc<str>,
    },
    /// `tau_of_t` for a temperature at or below T(tau -> 0).
    NoSolution {
        /// Requested temperature, K.
        t: f64,
        /// T(tau -> 0) at this (Teff, log g), K; no tau > 0 gives T <= this.
        t_min: f64,
    },
    /// The data file could not be read.
    Io {
        /// File as given.
        file: Arc<str>,
        /// What the operating system said.
        message: Arc<str>,
    },
    /// The data file was read but its contents are inconsistent.
    Parse {
        /// File as given (or `<text>` for in-memory input).
        file: Arc<str>,
        /// 1-based line number.
        line: usize,
        /// What was wrong and what was expected.
        message: Arc<str>,
    },
    /// The grid was already loaded from another source.
    AlreadyLoaded {
        /// The source that was asked for.
        requested: Arc<str>,
        /// The source in use.
        loaded: Arc<str>,
    },
    /// TTAU_SET_RELATION after another relation was already in use.
    RelationFixed {
        /// The relation asked for.
        requested: &'static str,
        /// The relation in use.
        active: &'static str,
    },
    /// A bug: a panic caught at the library boundary.
    Internal {
        /// Panic payload, if it was a string.
        message: Arc<str>,
    },
}

impl Error {
    /// The IERR code of this error (see the `IERR_*` constants).
    pub fn code(&self) -> i32 {
        match self {
            Error::InvalidArgument { .. } | Error::UnknownRelation { .. } => IERR_INVALID,
            Error::NoSolarSimulation { .. } => IERR_NO_DATA,
            Error::Outside { .. } => IERR_OUTSIDE,
            Error::NoHopfTable { .. } | Error::Io { .. } | Error::Parse { .. } => IERR_NO_DATA,
            Error::NoSolution { .. } => IERR_NO_SOLUTION,
            Error::AlreadyLoaded { .. } | Error::RelationFixed { .. } => IERR_ALREADY_LOADED,
            Error::Internal { .. } => IERR_INTERNAL,
        }
    }

    pub(crate) fn parse(file: &Arc<str>, line: usize, message: impl Into<String>) -> Error {
        Error::Parse {
            file: Arc::clone(file),
            line,
            message: message.into().into(),
        }
    }
}

/// How to get the data file, repeated wherever it is missing.
pub const GET_DATA_HINT: &str = "q(tau) needs TtauFeH0.dat from the CDS catalogue J/MNRAS/442/805 \
(`make data`, or download it), then set TRAMPEDACH_DATA=/path/to/TtauFeH0.dat or call TTAU_INIT";

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::InvalidArgument { name, value, expected } => {
                write!(f, "invalid argument: {name} = {}, expected {expected}", Number(*value))
            }
            Error::Outside { teff, log_g, nearest_teff, nearest_log_g } => write!(
                f,
                "outside the grid: (Teff = {} K, log g = {}) is outside the convex hull \
                 of the simulations; values are taken at the nearest hull point \
                 (Teff = {nearest_teff:.1} K, log g = {nearest_log_g:.4})",
                Number(*teff),
                Number(*log_g)
            ),
            Error::UnknownRelation { name } => {
                write!(f, "invalid argument: unknown T(tau) relation '{name}'; valid names:")?;
                for (k, r) in crate::Relation::ALL.iter().enumerate() {
                    write!(f, "{} {}", if k == 0 { "" } else { "," }, r.name())?;
                }
                Ok(())
            }
            Error::NoSolarSimulation { source } => write!(
                f,
                "the grid_solar relation needs the solar simulation (Teff = 5774 K, log g = 4.438), \
                 which {source} does not have"
            ),
            Error::NoHopfTable { source } => {
                write!(f, "no Hopf-function table loaded (source: {source}); {GET_DATA_HINT}")
            }
            Error::NoSolution { t, t_min } => write!(
                f,
                "no solution: T = {} K is not above T(tau -> 0) = {t_min:.2} K, \
                 the lowest temperature of this T(tau) relation",
                Number(*t)
            ),
            Error::Io { file, message } => write!(f, "cannot read data file {file}: {message}"),
            Error::Parse { file, line, message } => write!(f, "{file}, line {line}: {message}"),
            Error::AlreadyLoaded { requested, loaded } => write!(
                f,
                "TTAU_INIT({requested}) too late: the grid is already loaded from {loaded}; \
                 call TTAU_INIT before any other routine"
            ),
            Error::RelationFixed { requested, active } => write!(
                f,
                "TTAU_SET_RELATION('{requested}') too late: the T(tau) relation '{active}' is already in use \
                 (fixed by the first call that uses q, or by TRAMPEDACH_TTAU); call TTAU_SET_RELATION first"
            ),
            Error::Internal { message } => {
                write!(f, "internal error in trampedach (please report): {message}")
            }
        }
    }
}

impl std::error::Error for Error {}

/// A number as a person reads it: plain where that is short, else with an exponent.
pub(crate) struct Number(pub f64);

impl fmt::Display for Number {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let a = self.0.abs();
        if a == 0.0 || !a.is_finite() || (1e-4..1e15).contains(&a) { write!(f, "{}", self.0) } else { write!(f, "{:e}", self.0) }
    }
}

/// Check that `value` is finite.
pub(crate) fn finite(name: &'static str, value: f64) -> Result<f64, Error> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(Error::InvalidArgument { name, value, expected: "a finite number" })
    }
}

/// Check that `value` is finite and strictly positive.
pub(crate) fn positive(name: &'static str, value: f64) -> Result<f64, Error> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(Error::InvalidArgument { name, value, expected: "a finite number > 0" })
    }
}
