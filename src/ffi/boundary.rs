//! The panic boundary and everything an export writes back: values, IERR,
//! and this thread's last message for TTAU_ERRMSG.

use std::cell::{Cell, RefCell};
use std::ffi::c_char;
use std::fmt::{self, Write as _};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::Arc;

use once_cell::sync::OnceCell;

use super::FInt;
use super::args::put;
use crate::error::{Error, IERR_OK, IERR_OUTSIDE};
use crate::located::{Interp, Location, Outside};

// ---------------------------------------------------------------------------
// Panics.

/// TRAMPEDACH_VERBOSE=1: every non-zero IERR is also written to stderr.
pub(super) fn verbose() -> bool {
    static VERBOSE: OnceCell<bool> = OnceCell::new();
    *VERBOSE.get_or_init(|| std::env::var("TRAMPEDACH_VERBOSE").is_ok_and(|v| v.trim() == "1"))
}

/// Nothing is printed behind the caller's back: a panic inside the library
/// is reported through IERR and TTAU_ERRMSG, not by the default hook on
/// stderr (unless TRAMPEDACH_VERBOSE=1). The hook knows a panic as the
/// library's by where it happened, one of this crate's source files or a
/// dependency's, so that no export pays for a thread-local flag; panics
/// elsewhere in a Rust program that links the library still reach the
/// previous hook.
pub(super) fn install_quiet_panic_hook() {
    static INSTALLED: OnceCell<()> = OnceCell::new();
    INSTALLED.get_or_init(|| {
        let previous = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            if verbose() || !info.location().is_some_and(|l| is_ours(l.file())) {
                previous(info);
            }
        }));
    });
}

/// This crate's source files under `src/` (a test keeps the list
/// complete), as the panic location names them: relative when this crate is
/// built itself, absolute when it is someone's dependency.
pub(super) const SOURCE_FILES: [&str; 30] = [
    "atmosphere.rs",
    "atmosphere/pressure.rs",
    "cells.rs",
    "cells/columns.rs",
    "cells/geometry.rs",
    "cells/record.rs",
    "data.rs",
    "error.rs",
    "fastlog.rs",
    "ffi/alpha.rs",
    "ffi/args.rs",
    "ffi/atmosphere.rs",
    "ffi/boundary.rs",
    "ffi/fast.rs",
    "ffi/isa.rs",
    "ffi/mod.rs",
    "ffi/process.rs",
    "ffi/setup.rs",
    "ffi/ttau.rs",
    "grid.rs",
    "hermite.rs",
    "hopf.rs",
    "lib.rs",
    "locate.rs",
    "located.rs",
    "ode.rs",
    "relation.rs",
    "roots.rs",
    "triangulation.rs",
    "ttau.rs",
];

pub(super) fn is_ours(file: &str) -> bool {
    const DEPENDENCIES: [&str; 4] = ["/spade-", "/robust-", "/once_cell-", "/libc-"];
    // A path ends in src/NAME, with src at its start or after a '/'.
    let in_src = |name: &str| {
        file.strip_suffix(name).and_then(|f| f.strip_suffix("src/")).is_some_and(|f| f.is_empty() || f.ends_with('/'))
    };
    SOURCE_FILES.iter().any(|name| in_src(name)) || DEPENDENCIES.iter().any(|d| file.contains(d))
}

/// `catch_unwind`: the hook above keeps the library's panics quiet.
#[inline(always)]
pub(super) fn guarded<R>(f: impl FnOnce() -> R) -> std::thread::Result<R> {
    catch_unwind(AssertUnwindSafe(f))
}

/// What an export returns when its body panicked.
pub(super) trait PanicDefault {
    fn panic_default(payload: Box<dyn std::any::Any + Send>) -> Self;
}

impl<T> PanicDefault for Result<T, Error> {
    fn panic_default(payload: Box<dyn std::any::Any + Send>) -> Self {
        let message: Arc<str> = match payload.downcast_ref::<&str>() {
            Some(s) => (*s).into(),
            None => match payload.downcast_ref::<String>() {
                Some(s) => s.as_str().into(),
                None => "panic".into(),
            },
        };
        Err(Error::Internal { message })
    }
}

impl PanicDefault for () {
    fn panic_default(_: Box<dyn std::any::Any + Send>) {}
}

impl PanicDefault for usize {
    fn panic_default(_: Box<dyn std::any::Any + Send>) -> usize {
        0
    }
}

impl PanicDefault for *const c_char {
    fn panic_default(_: Box<dyn std::any::Any + Send>) -> *const c_char {
        c"internal error in trampedach".as_ptr()
    }
}

/// Evaluate an export's body with every panic caught and turned into the
/// return type's [`PanicDefault`] (for a `Result`: `Error::Internal`, IERR -5).
pub(super) fn panic_boundary<R: PanicDefault>(body: impl FnOnce() -> R) -> R {
    match guarded(body) {
        Ok(value) => value,
        Err(payload) => R::panic_default(payload),
    }
}

// ---------------------------------------------------------------------------
// This thread's last non-zero IERR.

thread_local! {
    /// This thread's last error (a non-zero IERR other than 1), for
    /// TTAU_ERRMSG.
    static LAST_ERROR: RefCell<Option<Error>> = const { RefCell::new(None) };
    /// This thread's last point outside the grid (IERR 1), when it came
    /// after LAST_ERROR's error: its message, with the nearest boundary
    /// point's Teff, is made only if asked for. A plain copy with a constant
    /// initial value, so that recording it, on every call outside the
    /// grid, is a store.
    static LAST_OUTSIDE: Cell<Option<Outside>> = const { Cell::new(None) };
}

/// Remember a non-zero IERR's error for this thread, print it if asked, return its code.
pub(super) fn record(e: Error) -> FInt {
    let code = e.code();
    if verbose() {
        eprintln!("trampedach: IERR = {code}: {}", AbiMessage(&e));
    }
    LAST_ERROR.with(|l| *l.borrow_mut() = Some(e));
    LAST_OUTSIDE.set(None);
    code as FInt
}

/// [`record`] for a point outside the grid, without making its message: IERR 1.
#[inline(never)]
pub(super) fn record_outside(o: Outside) -> FInt {
    if verbose() {
        return record(o.into());
    }
    LAST_OUTSIDE.set(Some(o));
    IERR_OUTSIDE as FInt
}

/// The IERR of a successful evaluation (1 outside the grid, with its message).
#[inline(always)]
pub(super) fn status(location: Location) -> FInt {
    match location {
        Location::Inside => IERR_OK as FInt,
        Location::Outside(o) => record_outside(o),
    }
}

/// This thread's last error, if any (a cheap clone: strings are shared).
pub(super) fn last_error() -> Option<Error> {
    match LAST_OUTSIDE.get() {
        Some(o) => Some(o.into()),
        None => LAST_ERROR.with(|l| l.borrow().clone()),
    }
}

// ---------------------------------------------------------------------------
// Messages in the words of the C/Fortran interface.

/// An error as TTAU_ERRMSG gives it: the core's description and, where there
/// is one, how to fix it with this interface.
pub(super) struct AbiMessage<'a>(pub &'a Error);

/// An argument's name as the routines of the header and the Fortran module
/// call it (the core names it as Rust does).
fn abi_name(name: &'static str) -> &'static str {
    match name {
        "teff" => "TEFF",
        "log_g" => "LOGG",
        "tau" => "TAU",
        "t" => "T",
        "tau_base" => "TAUB",
        "kappa" => "KAPPA",
        "kap" => "KAP",
        "tol" => "TOL",
        "prad_top" => "PRAD_TOP",
        "path" => "PATH",
        "n" => "N",
        "output" => "an output",
        other => other,
    }
}

/// The error with its argument's name in the words of the interface.
fn with_abi_name(e: &Error) -> Option<Error> {
    Some(match *e {
        Error::InvalidArgument { name, value, expected } => Error::InvalidArgument { name: abi_name(name), value, expected },
        Error::Unphysical { name, value } => Error::Unphysical { name: abi_name(name), value },
        Error::Subnormal { name, value } => Error::Subnormal { name: abi_name(name), value },
        Error::NullArgument { name, expected } => Error::NullArgument { name: abi_name(name), expected },
        Error::BlankArgument { name, expected } => Error::BlankArgument { name: abi_name(name), expected },
        _ => return None,
    })
}

impl fmt::Display for AbiMessage<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match with_abi_name(self.0) {
            Some(renamed) => write!(f, "{}", renamed.description())?,
            None => write!(f, "{}", self.0.description())?,
        }
        let hint = match self.0 {
            Error::NoHopfTable { .. } => "q(tau) needs a grid file: CALL TTAU_INIT with one, or name no source (no TTAU_INIT, no TRAMPEDACH_DATA) for the embedded TtauFeH0.dat",
            Error::Io { .. } | Error::Parse { .. } => "nothing was loaded: CALL TTAU_INIT may try again (a file, or 'table1')",
            Error::AlreadyLoaded { .. } => "a process loads one grid, at its first use: CALL TTAU_INIT before any other routine",
            Error::AlreadyFixed { what: "triangulation", .. } => "CALL TTAU_SET_TRIANGULATION before any other routine (TRAMPEDACH_TRIANGULATION also fixes it)",
            Error::AlreadyFixed { .. } => "CALL TTAU_SET_RELATION before the first routine that uses q (TRAMPEDACH_TTAU also fixes it)",
            Error::Internal { .. } => "please report it, with this message, the call and the version (README: Reporting problems)",
            _ => return Ok(()),
        };
        write!(f, "; {hint}")
    }
}

/// Counts the bytes of a message without storing it.
pub(super) struct Counter(pub usize);

impl fmt::Write for Counter {
    fn write_str(&mut self, s: &str) -> fmt::Result {
        self.0 += s.len();
        Ok(())
    }
}

/// The message of this thread's last error, blank if none.
pub(super) fn last_message(f: &mut dyn FnMut(&dyn fmt::Display)) {
    match last_error() {
        Some(e) => f(&AbiMessage(&e)),
        None => f(&""),
    }
}

/// The length in bytes of a message.
pub(super) fn length_of(text: &dyn fmt::Display) -> usize {
    let mut c = Counter(0);
    let _ = write!(c, "{text}");
    c.0
}

/// A buffer being filled with text: cut at its end, never in the middle of
/// a UTF-8 sequence. Messages are formatted straight into it, without
/// allocating.
struct Buffer<'a> {
    out: &'a mut [u8],
    used: usize,
}

impl fmt::Write for Buffer<'_> {
    fn write_str(&mut self, s: &str) -> fmt::Result {
        let room = self.out.len() - self.used;
        let mut n = s.len().min(room);
        while n > 0 && n < s.len() && !s.is_char_boundary(n) {
            n -= 1;
        }
        self.out[self.used..self.used + n].copy_from_slice(&s.as_bytes()[..n]);
        self.used += n;
        if n < s.len() { Err(fmt::Error) } else { Ok(()) }
    }
}

/// Write `text` into `out`, cut to fit; returns the bytes written.
pub(super) fn fill(out: &mut [u8], text: &dyn fmt::Display) -> usize {
    let mut w = Buffer { out, used: 0 };
    // An Err only means the text was cut to fit.
    let _ = write!(w, "{text}");
    w.used
}

/// Write `text` into a Fortran CHARACTER*(len): blank-padded or cut.
///
/// # Safety
/// `p` must be null or valid for `len` bytes of writes.
pub(super) unsafe fn write_fortran_str(p: *mut c_char, len: usize, text: &dyn fmt::Display) {
    if p.is_null() || len == 0 {
        return;
    }
    // SAFETY: valid for len bytes (caller contract).
    let out = unsafe { std::slice::from_raw_parts_mut(p.cast::<u8>(), len) };
    let used = fill(out, text);
    out[used..].fill(b' ');
}

// ---------------------------------------------------------------------------
// Result writers.

/// A result of the core with N real outputs for the C boundary.
pub(super) trait Outputs<const N: usize> {
    fn outputs(&self) -> [f64; N];
}

impl Outputs<1> for f64 {
    fn outputs(&self) -> [f64; 1] {
        [*self]
    }
}

impl<const N: usize, T: Outputs<N>> Outputs<N> for Interp<T> {
    fn outputs(&self) -> [f64; N] {
        self.value.outputs()
    }
}

/// A numeric routine with N scalar outputs: writes them and IERR, or NaN
/// and a negative IERR on error or panic.
///
/// # Safety
/// `ierr` and every pointer in `outs` must be null or valid for a write.
#[inline(always)]
pub(super) unsafe fn scalar<const N: usize, T: Outputs<N>>(ierr: *mut FInt, outs: [*mut f64; N], body: impl FnOnce() -> Result<Interp<T>, Error>) {
    let outcome = panic_boundary(|| {
        if outs.iter().any(|p| p.is_null()) {
            Err(Error::NullArgument { name: "output", expected: "a variable to write the result to" })
        } else {
            body()
        }
    });
    let (values, code) = match outcome {
        Ok(r) => (r.outputs(), status(r.location)),
        Err(e) => ([f64::NAN; N], record(e)),
    };
    for (p, v) in outs.into_iter().zip(values) {
        // SAFETY: null or valid for a write (caller contract).
        unsafe { put(p, v) };
    }
    // SAFETY: null or valid for a write (caller contract).
    unsafe { put(ierr, code) };
}

/// A routine with array outputs: IERR from the body's outcome; on a
/// negative IERR every element of every output array is NaN.
///
/// # Safety
/// `ierr` must be null or valid for a write.
pub(super) unsafe fn arrays<const M: usize>(ierr: *mut FInt, mut outs: [&mut [f64]; M], body: impl FnOnce(&mut [&mut [f64]; M]) -> Result<Location, Error>) {
    let code = match panic_boundary(|| body(&mut outs)) {
        Ok(location) => status(location),
        Err(e) => record(e),
    };
    if code < 0 {
        for o in outs.iter_mut() {
            o.fill(f64::NAN);
        }
    }
    // SAFETY: null or valid for a write (caller contract).
    unsafe { put(ierr, code) };
}

/// A routine without real outputs: IERR 0 or the error's code.
///
/// # Safety
/// `ierr` must be null or valid for a write.
pub(super) unsafe fn status_only(ierr: *mut FInt, body: impl FnOnce() -> Result<(), Error>) {
    let code = match panic_boundary(body) {
        Ok(()) => IERR_OK as FInt,
        Err(e) => record(e),
    };
    // SAFETY: null or valid for a write (caller contract).
    unsafe { put(ierr, code) };
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The last event of a thread is the one TTAU_ERRMSG describes, whether
    /// an error or a point outside the grid came last (the two are kept
    /// apart, the outside point as a plain copy).
    #[test]
    fn the_last_event_is_the_one_described() {
        let outside = |teff: f64| Outside::new(teff, 4.4, (3.76, 4.4));
        let bad = || Error::InvalidArgument { name: "tau", value: -1.0, expected: "tau > 0" };
        assert_eq!(record(bad()), bad().code() as FInt);
        assert!(matches!(last_error(), Some(Error::InvalidArgument { .. })));
        assert_eq!(record_outside(outside(9000.0)), IERR_OUTSIDE as FInt);
        assert!(matches!(last_error(), Some(Error::Outside { teff, .. }) if teff == 9000.0));
        assert_eq!(record_outside(outside(9100.0)), IERR_OUTSIDE as FInt);
        assert!(matches!(last_error(), Some(Error::Outside { teff, .. }) if teff == 9100.0));
        record(bad());
        assert!(matches!(last_error(), Some(Error::InvalidArgument { .. })));
        // Another thread has its own.
        std::thread::spawn(|| assert!(last_error().is_none())).join().unwrap();
    }

    #[test]
    fn fortran_strings_are_padded_and_cut_at_characters() {
        let mut buf = [0u8; 8];
        // SAFETY (this test): every pointer is to a local buffer of the length given.
        unsafe { write_fortran_str(buf.as_mut_ptr().cast(), buf.len(), &"hello") };
        assert_eq!(&buf, b"hello   ");
        unsafe { write_fortran_str(buf.as_mut_ptr().cast(), 3, &"hello") };
        assert_eq!(&buf[..3], b"hel");
        // A two-byte character is not cut in half.
        unsafe { write_fortran_str(buf.as_mut_ptr().cast(), 2, &"aé") };
        assert_eq!(&buf[..2], b"a ");
    }

    #[test]
    fn a_panic_becomes_internal_error_and_nan() {
        install_quiet_panic_hook();
        let mut out = 0.0f64;
        let mut ierr = 0;
        // SAFETY: both pointers are to local variables.
        unsafe { scalar(&mut ierr, [&mut out as *mut f64], || -> Result<Interp<f64>, Error> { panic!("boom") }) };
        assert_eq!(ierr, crate::error::IERR_INTERNAL as FInt);
        assert!(out.is_nan());
        assert!(last_error().unwrap().to_string().contains("boom"));
    }

    #[test]
    fn the_panic_hook_knows_every_source_file_of_the_crate() {
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
        let mut files = Vec::new();
        let mut stack = vec![dir.clone()];
        while let Some(d) = stack.pop() {
            for e in std::fs::read_dir(&d).unwrap().filter_map(Result::ok) {
                let p = e.path();
                let rel = p.strip_prefix(&dir).unwrap().to_string_lossy().replace('\\', "/");
                if p.is_dir() {
                    // The tool's own binary is not part of the library.
                    if rel != "bin" {
                        stack.push(p);
                    }
                } else if rel.ends_with(".rs") {
                    files.push(rel);
                }
            }
        }
        files.sort();
        let mut listed: Vec<String> = SOURCE_FILES.iter().map(|s| s.to_string()).collect();
        listed.sort();
        assert_eq!(files, listed, "every file of src/ (but bin/) is in SOURCE_FILES");
        assert!(is_ours(file!()), "{}", file!());
        assert!(is_ours("/home/x/trampedach/src/grid.rs") && is_ours("src/ffi/fast.rs") && is_ours("/a/src/ffi/mod.rs"));
        assert!(is_ours("/root/.cargo/registry/src/index.crates.io-1/spade-2.15.0/src/delaunay_core/dcel.rs"));
        assert!(!is_ours("tests/no_alloc.rs") && !is_ours("src/main.rs") && !is_ours("xsrc/grid.rs") && !is_ours("src/ffix/fast.rs"));
    }
}
