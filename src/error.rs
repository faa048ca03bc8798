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
/// Outside the grid's triangles: the value is that of the nearest point of
/// their boundary, as the distributed routine gives it. It is the routine's
/// constant continuation of the grid, not a calibration of this point
/// (Paper II attempts no extrapolation beyond its grid).
pub const IERR_OUTSIDE: i32 = 1;
/// Invalid argument: NaN, Inf, Teff <= 0, tau <= 0, T <= 0, a subnormal
/// number (nonzero, below 2.2e-308 in magnitude), a point outside the
/// physical window (Teff, log g or tau: the window constants below), a null
/// pointer, or an unknown name.
pub const IERR_INVALID: i32 = -1;
/// Data not available: no Hopf-function table loaded, or the data file could
/// not be read or parsed.
pub const IERR_NO_DATA: i32 = -2;
/// No solution: TAU_OF_T with T at or below T(tau -> 0).
pub const IERR_NO_SOLUTION: i32 = -3;
/// TTAU_INIT called after the grid was already loaded from another source,
/// TTAU_SET_RELATION after another relation was already in use, or
/// TTAU_SET_TRIANGULATION after the grid was loaded with another (a load
/// that failed loaded nothing, and fixes nothing).
pub const IERR_ALREADY_LOADED: i32 = -4;
/// Internal error: a bug in trampedach was caught at the library boundary.
pub const IERR_INTERNAL: i32 = -5;
/// The caller's opacity routine failed: it set a non-zero ierr, or returned a
/// kappa that is not finite and positive (or non-finite derivatives).
pub const IERR_OPACITY: i32 = -6;

/// The physical window of (Teff, log g), K and log10(g / cm s^-2): every
/// routine refuses a point outside it with IERR -1, since no star a stellar
/// code models with this boundary has such values and they are what a wrong
/// argument (single precision passed for double, a unit slip) looks like.
/// Inside it but outside the grid the answer is IERR 1 and the nearest
/// boundary value. docs/fortran-and-c.md argues for the bounds.
pub const TEFF_MIN: f64 = 100.0;
/// Upper end of the Teff window, K (the window is described above).
pub const TEFF_MAX: f64 = 1.0e6;
/// Lower end of the log g window (the window is described above).
pub const LOG_G_MIN: f64 = -3.0;
/// Upper end of the log g window (the window is described above).
pub const LOG_G_MAX: f64 = 10.0;

/// The optical depths the routines work at, TAU_MIN to TAU_MAX. A tau
/// deeper than any star's centre (the Sun's is about 1e12 deep) is a wrong
/// argument. A positive tau above TAU_MIN (smaller) is taken as TAU_MIN by
/// the T(tau) routines, unless it is subnormal (a wrong argument): q is
/// constant that high (every relation holds it above log10 tau = -5), so
/// every value is the same to the last bit, and codes
/// that pass a tiny tau for "the top" keep working; the atmosphere's
/// depths must be in the range. Inside it every formula of the relations
/// and the atmosphere stays within the doubles.
pub const TAU_MIN: f64 = 1.0e-100;
/// The deepest optical depth any routine takes (the range is described above).
pub const TAU_MAX: f64 = 1.0e100;

/// Every IERR code, in the order of the documentation.
pub const IERR_CODES: [i32; 8] = [IERR_OK, IERR_OUTSIDE, IERR_INVALID, IERR_NO_DATA, IERR_NO_SOLUTION, IERR_ALREADY_LOADED, IERR_INTERNAL, IERR_OPACITY];

/// Each code's meaning, NUL-terminated so that the C boundary can hand out
/// the same static text.
const MEANINGS: [(i32, &str); 8] = [
    (IERR_OK, "success\0"),
    (IERR_OUTSIDE, "outside the grid: values of the nearest point of its boundary\0"),
    (IERR_INVALID, "invalid argument\0"),
    (IERR_NO_DATA, "data not available: no q(tau) table, or the data file could not be read\0"),
    (IERR_NO_SOLUTION, "no solution: T below T(tau -> 0), or the atmosphere integration could not reach tau_base\0"),
    (IERR_ALREADY_LOADED, "too late: the data source, the triangulation or the T(tau) relation is already fixed\0"),
    (IERR_INTERNAL, "internal error in trampedach (please report it)\0"),
    (IERR_OPACITY, "the opacity routine failed or returned a bad kappa\0"),
];

/// [`ierr_meaning`] with its terminating NUL.
pub(crate) fn ierr_meaning_nul(code: i32) -> &'static str {
    MEANINGS.iter().find(|m| m.0 == code).map_or("not an IERR code of trampedach\0", |m| m.1)
}

/// What an IERR code means, in a few words (stateless, like `strerror`).
pub fn ierr_meaning(code: i32) -> &'static str {
    let s = ierr_meaning_nul(code);
    &s[..s.len() - 1]
}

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
    /// A point outside the physical window ([`TEFF_MIN`]..[`TEFF_MAX`] K,
    /// [`LOG_G_MIN`]..[`LOG_G_MAX`]): no star has it, and it is what a wrong
    /// argument looks like (single precision passed for double, a unit slip).
    Unphysical {
        /// Argument name as the caller knows it (`"teff"` or `"log_g"`).
        name: &'static str,
        /// The value passed.
        value: f64,
    },
    /// A subnormal number (nonzero, below 2.2e-308 in magnitude): no star's
    /// Teff, log g, depth, temperature or opacity, and what a wrong argument
    /// looks like (two REAL*4 of a COMMON block read as one double).
    Subnormal {
        /// Argument name as the caller knows it.
        name: &'static str,
        /// The value passed.
        value: f64,
    },
    /// A required pointer argument (an array, an output, a routine) is null.
    NullArgument {
        /// Argument name as the caller knows it.
        name: &'static str,
        /// What it must point to.
        expected: &'static str,
    },
    /// A text argument that is blank where a name is needed.
    BlankArgument {
        /// Argument name as the caller knows it (`"path"`, ...).
        name: &'static str,
        /// What was required.
        expected: &'static str,
    },
    /// The point is outside the grid's triangles. Values are still available
    /// (taken at the nearest point of the grid's boundary); this variant is
    /// what a caller gets when it asks for strictly interpolated values, and
    /// what the C boundary reports with IERR = 1.
    Outside {
        /// Requested effective temperature, K.
        teff: f64,
        /// Requested log10 g (cgs).
        log_g: f64,
        /// Effective temperature of the nearest boundary point, K.
        nearest_teff: f64,
        /// log10 g (cgs) of the nearest boundary point.
        nearest_log_g: f64,
    },
    /// A name that is not one of the valid choices: a T(tau) relation
    /// ([`crate::Relation`]) or a triangulation ([`crate::Topology`]).
    UnknownName {
        /// What the name is for: "T(tau) relation", "triangulation".
        what: &'static str,
        /// The name given.
        name: Arc<str>,
        /// The valid names.
        valid: &'static [&'static str],
    },
    /// The relation needs the solar simulation (30), which the grid lacks.
    NoSolarSimulation {
        /// Description of the loaded source.
        source: Arc<str>,
    },
    /// The grid has alpha only (the compiled-in Table 1); q(tau) needs a grid file.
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
        /// 1-based character column where the offending field starts, when
        /// the error is about one field of the line.
        column: Option<usize>,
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
    /// A choice made too late: TTAU_SET_RELATION after another relation was
    /// in use, TTAU_SET_TRIANGULATION after the grid was loaded with another.
    AlreadyFixed {
        /// What was chosen: "T(tau) relation", "triangulation".
        what: &'static str,
        /// The choice asked for.
        requested: &'static str,
        /// The choice in use.
        active: &'static str,
    },
    /// A bug: a panic caught at the library boundary.
    Internal {
        /// Panic payload, if it was a string.
        message: Arc<str>,
    },
    /// The caller's opacity routine failed, or returned an unusable value.
    Opacity {
        /// The ierr it set (0 if it returned a bad value without an error).
        ierr: i64,
        /// ln P (P in dyn cm^-2) it was called at.
        lnp: f64,
        /// ln T (T in K) it was called at.
        lnt: f64,
        /// The kappa it returned (cm^2 g^-1), NaN if it set ierr.
        kappa: f64,
        /// Its d ln kappa / d ln P and d ln kappa / d ln T.
        dlnkap: (f64, f64),
    },
    /// The atmosphere integration could not reach the requested depth.
    Integration {
        /// The optical depth reached.
        tau_reached: f64,
        /// The optical depth asked for.
        tau_target: f64,
        /// Why it stopped.
        reason: &'static str,
    },
}

impl Error {
    /// The IERR code of this error (see the `IERR_*` constants).
    pub fn code(&self) -> i32 {
        match self {
            Error::InvalidArgument { .. }
            | Error::Unphysical { .. }
            | Error::Subnormal { .. }
            | Error::NullArgument { .. }
            | Error::BlankArgument { .. }
            | Error::UnknownName { .. } => {
                IERR_INVALID
            }
            Error::NoSolarSimulation { .. } => IERR_NO_DATA,
            Error::Outside { .. } => IERR_OUTSIDE,
            Error::NoHopfTable { .. } | Error::Io { .. } | Error::Parse { .. } => IERR_NO_DATA,
            Error::NoSolution { .. } => IERR_NO_SOLUTION,
            Error::AlreadyLoaded { .. } | Error::AlreadyFixed { .. } => IERR_ALREADY_LOADED,
            Error::Internal { .. } => IERR_INTERNAL,
            Error::Opacity { .. } => IERR_OPACITY,
            Error::Integration { .. } => IERR_NO_SOLUTION,
        }
    }

    pub(crate) fn parse(file: &Arc<str>, line: usize, message: impl Into<String>) -> Error {
        Error::Parse { file: Arc::clone(file), line, column: None, message: message.into().into() }
    }

    /// A parse error about one field of the line, at 1-based character column `column`.
    pub(crate) fn parse_at(file: &Arc<str>, line: usize, column: usize, message: impl Into<String>) -> Error {
        Error::Parse { file: Arc::clone(file), line, column: Some(column), message: message.into().into() }
    }
}

impl Error {
    /// What went wrong, without the advice on how to fix it.
    pub fn description(&self) -> Description<'_> {
        Description(self)
    }

    /// How to fix it, in words true for every caller (the C/Fortran
    /// boundary adds its own for the choices made through it).
    fn hint(&self) -> Option<&'static str> {
        match self {
            Error::Internal { .. } => Some("please report it, with this message, the call and the version (README: Reporting problems)"),
            _ => None,
        }
    }
}

/// [`Error::description`]: the message without its hint.
pub struct Description<'a>(&'a Error);

impl fmt::Display for Description<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.0 {
            Error::InvalidArgument { name, value, expected } => {
                write!(f, "invalid argument: {name} = {}, expected {expected}", Number(*value))
            }
            Error::Unphysical { name, value } => unphysical(f, name, *value),
            Error::Subnormal { name, value } => write!(
                f,
                "invalid argument: {name} = {} is a subnormal number (nonzero, below 2.2e-308 in magnitude), no star's value: {WRONG_ARGUMENT}",
                Number(*value)
            ),
            Error::NullArgument { name, expected } => write!(f, "invalid argument: {name} is a null pointer, expected {expected}"),
            Error::BlankArgument { name, expected } => write!(f, "invalid argument: {name} is blank, expected {expected}"),
            Error::Outside { teff, log_g, nearest_teff, nearest_log_g } => write!(
                f,
                "outside the grid: (Teff = {} K, log g = {}) is outside the triangles \
                 of the simulations; values are taken at the nearest point of their boundary \
                 (Teff = {nearest_teff:.1} K, log g = {nearest_log_g:.4})",
                Number(*teff),
                Number(*log_g)
            ),
            Error::UnknownName { what, name, valid } => {
                write!(f, "invalid argument: unknown {what} '{}'; valid names:", Clip(name))?;
                for (k, v) in valid.iter().enumerate() {
                    write!(f, "{} {v}", if k == 0 { "" } else { "," })?;
                }
                Ok(())
            }
            Error::NoSolarSimulation { source } => write!(
                f,
                "the grid_solar relation needs the solar simulation (Teff = 5774 K, log g = 4.438), \
                 which {source} does not have"
            ),
            Error::NoHopfTable { source } => {
                write!(f, "no q(tau) table: {source} has alpha only; q(tau) needs a grid file such as TtauFeH0.dat")
            }
            Error::NoSolution { t, t_min } => write!(
                f,
                "no solution: T = {} K is not above T(tau -> 0) = {t_min:.2} K, \
                 the lowest temperature of this T(tau) relation",
                Number(*t)
            ),
            Error::Io { file, message } => write!(f, "cannot read data file {file}: {message}"),
            Error::Parse { file, line, column: None, message } => write!(f, "{file}, line {line}: {message}"),
            Error::Parse { file, line, column: Some(column), message } => write!(f, "{file}, line {line}, column {column}: {message}"),
            Error::AlreadyLoaded { requested, loaded } => {
                write!(f, "too late to load {requested}: the grid is already loaded from {loaded}")
            }
            Error::AlreadyFixed { what, requested, active } => {
                write!(f, "too late to choose the {what} '{requested}': '{active}' is already in use")
            }
            Error::Internal { message } => write!(f, "internal error in trampedach: {}", Clip(message)),
            Error::Opacity { ierr, lnp, lnt, kappa, dlnkap } => {
                if *ierr != 0 {
                    write!(f, "the opacity routine set ierr = {ierr}")?;
                } else if !(kappa.is_finite() && *kappa > 0.0) {
                    write!(f, "the opacity routine returned kappa = {}, expected a finite number > 0", Number(*kappa))?;
                } else {
                    write!(
                        f,
                        "the opacity routine returned dlnkap_dlnp = {}, dlnkap_dlnt = {}, expected finite numbers",
                        Number(dlnkap.0),
                        Number(dlnkap.1)
                    )?;
                }
                write!(f, " at ln P = {}, ln T = {}", Number(*lnp), Number(*lnt))
            }
            Error::Integration { tau_reached, tau_target, reason } => write!(
                f,
                "no solution: the atmosphere integration stopped at tau = {} before tau_base = {}: {reason}",
                Number(*tau_reached),
                Number(*tau_target)
            ),
        }
    }
}

/// What a value no star has most likely is.
const WRONG_ARGUMENT: &str = "this looks like a wrong argument (single precision passed for double precision, the arguments swapped, or a unit slip)";

/// The message of [`Error::Unphysical`] (the name as the caller knows it:
/// `teff` or `TEFF` has its unit).
fn unphysical(f: &mut fmt::Formatter<'_>, name: &str, value: f64) -> fmt::Result {
    let (unit, low, high) = if name.eq_ignore_ascii_case("teff") { (" K", TEFF_MIN, TEFF_MAX) } else { ("", LOG_G_MIN, LOG_G_MAX) };
    write!(f, "invalid argument: {name} = {}{unit} is outside [{}, {}]{unit}, where every star is: {WRONG_ARGUMENT}", Number(value), Number(low), Number(high))
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.description())?;
        match self.hint() {
            Some(h) => write!(f, "; {h}"),
            None => Ok(()),
        }
    }
}

/// A name from the caller, cut to a length a message can hold.
pub(crate) struct Clip<'a>(pub &'a str);

/// Longest caller-given name a message repeats.
pub(crate) const CLIP: usize = 40;

impl fmt::Display for Clip<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.0.char_indices().nth(CLIP) {
            Some((end, _)) => write!(f, "{}...", &self.0[..end]),
            None => f.write_str(self.0),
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
    if is_finite(value) {
        Ok(value)
    } else {
        Err(Error::InvalidArgument { name, value, expected: "a finite number" })
    }
}

// ---------------------------------------------------------------------------
// Comparisons of arguments by their bits. An argument may be a NaN, and the
// compiler may compare doubles with a signalling predicate (cmpltsd,
// cmpnlesd), which raises the invalid-operation flag on any NaN: a trap in a
// code built with -ffpe-trap=invalid. These decide on the bits alone.

/// x in [lo, hi] (lo <= hi, neither a NaN; a NaN x is outside), decided on
/// the bits: doubles mapped to integers in their order.
#[inline(always)]
pub(crate) fn within(x: f64, lo: f64, hi: f64) -> bool {
    let key = |x: f64| {
        let b = x.to_bits();
        b ^ ((((b as i64) >> 63) as u64) | (1 << 63))
    };
    key(x).wrapping_sub(key(lo)) <= key(hi).wrapping_sub(key(lo))
}

/// x finite and > 0, by its bits.
#[inline(always)]
pub(crate) fn positive_finite(x: f64) -> bool {
    x.to_bits().wrapping_sub(1) < f64::INFINITY.to_bits() - 1
}

/// x finite, by its bits.
#[inline(always)]
pub(crate) fn is_finite(x: f64) -> bool {
    x.to_bits() & !(1 << 63) < f64::INFINITY.to_bits()
}

/// x subnormal (nonzero, below f64::MIN_POSITIVE in magnitude), by its bits:
/// without the sign, the bits of a subnormal are those of 1 to 2^52 - 1.
#[inline(always)]
pub(crate) fn is_subnormal(x: f64) -> bool {
    (x.to_bits() << 1).wrapping_sub(2) < (1 << 53) - 2
}

/// Refuse a subnormal argument: no physical value of any routine is one.
#[inline(always)]
pub(crate) fn not_subnormal(name: &'static str, value: f64) -> Result<f64, Error> {
    if is_subnormal(value) { Err(Error::Subnormal { name, value }) } else { Ok(value) }
}

/// Check a point of the HR plane: Teff finite and > 0 (K), log g finite,
/// and both inside the physical window.
#[inline(always)]
pub(crate) fn check_point(teff: f64, log_g: f64) -> Result<(f64, f64), Error> {
    let (teff, log_g) = (positive("teff", teff)?, finite("log_g", not_subnormal("log_g", log_g)?)?);
    if !within(teff, TEFF_MIN, TEFF_MAX) {
        return Err(Error::Unphysical { name: "teff", value: teff });
    }
    if !within(log_g, LOG_G_MIN, LOG_G_MAX) {
        return Err(Error::Unphysical { name: "log_g", value: log_g });
    }
    Ok((teff, log_g))
}

/// Check an optical depth of the T(tau) routines: > 0 and at most
/// [`TAU_MAX`]; a normal one below [`TAU_MIN`] is taken as TAU_MIN.
#[inline(always)]
pub(crate) fn depth(name: &'static str, tau: f64) -> Result<f64, Error> {
    if within(tau, f64::MIN_POSITIVE, f64::from_bits(TAU_MIN.to_bits() - 1)) { Ok(TAU_MIN) } else { depth_in_range(name, tau) }
}

/// Check an optical depth of the atmosphere: in [`TAU_MIN`, `TAU_MAX`].
pub(crate) fn depth_in_range(name: &'static str, tau: f64) -> Result<f64, Error> {
    if within(tau, TAU_MIN, TAU_MAX) {
        Ok(tau)
    } else if is_subnormal(tau) {
        Err(Error::Subnormal { name, value: tau })
    } else if positive_finite(tau) {
        Err(Error::InvalidArgument { name, value: tau, expected: "an optical depth in [1e-100, 1e100] (no star's is outside)" })
    } else {
        Err(Error::InvalidArgument { name, value: tau, expected: "a finite number > 0" })
    }
}

/// Check that `value` is finite and strictly positive.
pub(crate) fn positive(name: &'static str, value: f64) -> Result<f64, Error> {
    if is_subnormal(value) {
        Err(Error::Subnormal { name, value })
    } else if positive_finite(value) {
        Ok(value)
    } else {
        Err(Error::InvalidArgument { name, value, expected: "a finite number > 0" })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The comparisons by bits against the comparisons of doubles, over
    /// values of every kind (NaN of both signs, zeros, subnormals, the
    /// window's ends and their neighbours, infinities).
    #[test]
    fn comparisons_by_bits_agree_with_those_of_doubles() {
        let next = |x: f64, k: i64| f64::from_bits((x.to_bits() as i64 + k) as u64);
        let mut values = vec![f64::NAN, -f64::NAN, 0.0, -0.0, f64::INFINITY, f64::NEG_INFINITY, 5e-324, -5e-324, f64::MAX, -f64::MAX];
        for x in [f64::MIN_POSITIVE, 2.2e-308, 5.35e-315] {
            values.extend([x, next(x, 1), next(x, -1), -x]);
        }
        for x in [TEFF_MIN, TEFF_MAX, LOG_G_MIN, LOG_G_MAX, TAU_MIN, TAU_MAX, 1.0, -1.0, 5772.0] {
            values.extend([x, next(x, 1), next(x, -1), -x]);
        }
        let ranges = [(TEFF_MIN, TEFF_MAX), (LOG_G_MIN, LOG_G_MAX), (TAU_MIN, TAU_MAX), (-0.0, 0.0), (f64::NEG_INFINITY, f64::INFINITY), (5e-324, 1e-100)];
        let mut checked = 0;
        for &x in &values {
            for &(lo, hi) in &ranges {
                assert_eq!(within(x, lo, hi), x >= lo && x <= hi, "{x} in [{lo}, {hi}]");
                checked += 1;
            }
            assert_eq!(positive_finite(x), x > 0.0 && x.is_finite(), "{x}");
            assert_eq!(is_finite(x), x.is_finite(), "{x}");
            assert_eq!(is_subnormal(x), x != 0.0 && x.abs() < f64::MIN_POSITIVE, "{x}");
        }
        assert!(checked > 200, "{checked}");
    }
}
