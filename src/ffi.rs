//! The C ABI, as Fortran 77 calls it: every argument by reference, names in
//! lower case with a trailing underscore, CHARACTER lengths passed hidden by
//! value after the explicit arguments.
//!
//! This module is the only home of `unsafe`, `#[no_mangle]`, raw pointers and
//! `catch_unwind`. Every routine is written once, with `export!`, which
//! also makes its aliases: the `-fsecond-underscore` (g77, f2c) name and the
//! prefixed C name (`trampedach_hopf_q` for `hopf_q_`). Every body runs
//! through `ffi_panic_boundary!`: no panic crosses into the caller, every
//! negative IERR sets the real outputs to NaN, and the thread's last non-zero
//! IERR keeps its message for `TTAU_ERRMSG`.
//!
//! The grid is loaded and triangulated once, on the first call of any
//! routine: from the path given to `TTAU_INIT`, else from the file named by
//! `TRAMPEDACH_DATA`, else from the embedded Table 1. The outcome of that one
//! load, grid or error, is kept for the life of the process. The T(tau)
//! relation is fixed likewise, by `TTAU_SET_RELATION` or `TRAMPEDACH_TTAU`.

use std::cell::RefCell;
use std::ffi::{c_char, c_int, c_void};
use std::fmt::{self, Write as _};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::Arc;
use std::sync::atomic::{AtomicI32, Ordering};

use once_cell::sync::OnceCell;

use crate::atmosphere::Opacity;
use crate::error::{self, Error, IERR_OK, IERR_OUTSIDE};
use crate::grid::{Grid, Location, Outside};
use crate::relation::Relation;

/// A Fortran default INTEGER as the library reads and writes it: a C `int`
/// (4 bytes), or 8 bytes in `libtrampedach_ilp64`, for codes compiled with
/// `-fdefault-integer-8` (the header calls it `trampedach_int`).
#[cfg(not(feature = "ilp64"))]
pub type FInt = c_int;
/// A Fortran default INTEGER: 8 bytes in this ILP64 build.
#[cfg(feature = "ilp64")]
pub type FInt = i64;

/// The caller's opacity routine for `TTAU_ATMOSPHERE`: kappa (cm^2/g) at
/// (ln P, ln T), with d ln kappa / d ln P at constant T and d ln kappa / d ln T
/// at constant P; a non-zero ierr stops the integration (IERR = -6).
/// `kdata` is the caller's KDATA, passed back untouched.
pub type KapFn = Option<
    unsafe extern "C" fn(
        lnp: *const f64,
        lnt: *const f64,
        kdata: *mut c_void,
        kappa: *mut f64,
        dlnkap_dlnp: *mut f64,
        dlnkap_dlnt: *mut f64,
        ierr: *mut FInt,
    ),
>;

/// Major version of the library (the header's `TRAMPEDACH_VERSION_MAJOR`).
pub const VERSION_MAJOR: c_int = 0;
/// Minor version (`TRAMPEDACH_VERSION_MINOR`).
pub const VERSION_MINOR: c_int = 1;
/// Patch version (`TRAMPEDACH_VERSION_PATCH`).
pub const VERSION_PATCH: c_int = 0;

/// `VERSION_*` must be Cargo.toml's version: checked when compiling.
const _: () = {
    const fn number(s: &str) -> c_int {
        let b = s.as_bytes();
        let (mut i, mut v) = (0, 0);
        while i < b.len() {
            v = v * 10 + (b[i] - b'0') as c_int;
            i += 1;
        }
        v
    }
    assert!(number(env!("CARGO_PKG_VERSION_MAJOR")) == VERSION_MAJOR);
    assert!(number(env!("CARGO_PKG_VERSION_MINOR")) == VERSION_MINOR);
    assert!(number(env!("CARGO_PKG_VERSION_PATCH")) == VERSION_PATCH);
};

/// Longest message TTAU_ERRMSG can return, in bytes, not counting the file
/// names a message repeats (a path given to TTAU_INIT or TRAMPEDACH_DATA):
/// CHARACTER*(TTAU_ERRMSG_MAX) holds every other message whole.
pub const ERRMSG_MAX: c_int = 240;

/// The version as text, NUL-terminated.
const VERSION_CSTR: &str = concat!(env!("CARGO_PKG_VERSION"), "\0");

// ---------------------------------------------------------------------------
// Process state: the one load, the one relation, per-thread messages.

/// The one load of the process: what was asked for, and its outcome.
struct Loaded {
    /// The path used (from TTAU_INIT or TRAMPEDACH_DATA), or None for the embedded table.
    path: Option<String>,
    grid: Result<Grid, Error>,
}

static LOADED: OnceCell<Loaded> = OnceCell::new();

/// How many times a grid load was started in this process (0 or 1: the
/// thread tests count it).
static LOADS: AtomicI32 = AtomicI32::new(0);

/// This thread's last non-zero IERR, for TTAU_ERRMSG: an error, or a point
/// outside the grid kept as the fast path found it (its message, with the
/// nearest hull point's Teff, is made only if asked for).
enum Last {
    Error(Error),
    Outside { teff: f64, log_g: f64, nearest: (f64, f64) },
}

thread_local! {
    static LAST_ERROR: RefCell<Option<Last>> = const { RefCell::new(None) };
}

/// Nothing is printed behind the caller's back: a panic inside the library
/// is reported through IERR and TTAU_ERRMSG, not by the default hook on
/// stderr (unless TRAMPEDACH_VERBOSE=1). The hook knows a panic as the
/// library's by where it happened, one of this crate's source files or a
/// dependency's, so that no export pays for a thread-local flag; panics
/// elsewhere in a Rust program that links the library still reach the
/// previous hook.
fn install_quiet_panic_hook() {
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

/// This crate's source files (a test keeps the list complete) and its
/// dependencies', as the panic location names them: relative when this
/// crate is built itself, absolute when it is someone's dependency.
const SOURCE_FILES: [&str; 14] = [
    "atmosphere.rs",
    "data.rs",
    "error.rs",
    "fastlog.rs",
    "ffi.rs",
    "grid.rs",
    "hermite.rs",
    "hopf.rs",
    "lib.rs",
    "ode.rs",
    "relation.rs",
    "triangulation.rs",
    "ttau.rs",
    "cells.rs",
];

fn is_ours(file: &str) -> bool {
    const DEPENDENCIES: [&str; 3] = ["/spade-", "/once_cell-", "/libc-"];
    let in_src = |name: &str| {
        file.strip_suffix(name).and_then(|f| f.strip_suffix("src/")).is_some_and(|f| f.is_empty() || f.ends_with('/'))
    };
    SOURCE_FILES.iter().any(|name| in_src(name)) || DEPENDENCIES.iter().any(|d| file.contains(d))
}

/// `catch_unwind`: the hook above keeps the library's panics quiet.
#[inline(always)]
fn guarded<R>(f: impl FnOnce() -> R) -> std::thread::Result<R> {
    catch_unwind(AssertUnwindSafe(f))
}

fn load(path: Option<String>) -> Loaded {
    LOADS.fetch_add(1, Ordering::SeqCst);
    install_quiet_panic_hook();
    let path = path.or_else(|| std::env::var("TRAMPEDACH_DATA").ok().filter(|p| !p.trim().is_empty()));
    let grid = match &path {
        Some(p) => Grid::from_path(p),
        None => Ok(Grid::embedded()),
    };
    Loaded { path, grid }
}

fn grid() -> Result<&'static Grid, Error> {
    LOADED.get_or_init(|| load(None)).grid.as_ref().map_err(Clone::clone)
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
fn ttau() -> Result<crate::Ttau<'static>, Error> {
    Ok(grid()?.ttau(relation()?))
}

fn set_relation(name: &[u8]) -> Result<(), Error> {
    let wanted = Relation::from_name(&String::from_utf8_lossy(name))?;
    let mut set_here = false;
    let active = RELATION.get_or_init(|| {
        set_here = true;
        Ok(wanted)
    });
    match active {
        Ok(r) if set_here || *r == wanted => Ok(()),
        Ok(r) => Err(Error::RelationFixed { requested: wanted.name(), active: r.name() }),
        Err(_) => Err(Error::RelationFixed { requested: wanted.name(), active: "(invalid TRAMPEDACH_TTAU)" }),
    }
}

fn init(path: &[u8]) -> Result<(), Error> {
    if path.is_empty() {
        return Err(Error::InvalidArgument { name: "path", value: f64::NAN, expected: "a non-blank file name" });
    }
    let requested = String::from_utf8_lossy(path).into_owned();
    let mut loaded_here = false;
    let loaded = LOADED.get_or_init(|| {
        loaded_here = true;
        load(Some(requested.clone()))
    });
    if !loaded_here && loaded.path.as_deref() != Some(requested.as_str()) {
        let source = match (&loaded.grid, &loaded.path) {
            (Ok(g), _) => g.source().to_string(),
            (Err(_), Some(p)) => format!("file {p} (which failed to load)"),
            (Err(_), None) => "the embedded table".to_string(),
        };
        return Err(Error::AlreadyLoaded { requested: requested.into(), loaded: source.into() });
    }
    loaded.grid.as_ref().map(|_| ()).map_err(Clone::clone)
}

fn verbose() -> bool {
    static VERBOSE: OnceCell<bool> = OnceCell::new();
    *VERBOSE.get_or_init(|| std::env::var("TRAMPEDACH_VERBOSE").is_ok_and(|v| v.trim() == "1"))
}

// ---------------------------------------------------------------------------
// Messages in the words of the C/Fortran interface.

/// An error as TTAU_ERRMSG gives it: the core's description and, where there
/// is one, how to fix it with this interface.
struct AbiMessage<'a>(&'a Error);

impl fmt::Display for AbiMessage<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.0.description())?;
        let hint = match self.0 {
            Error::NoHopfTable { .. } => "run `make data` in the source tree or download it, then set TRAMPEDACH_DATA or CALL TTAU_INIT",
            Error::AlreadyLoaded { .. } => "CALL TTAU_INIT before any other routine",
            Error::RelationFixed { .. } => "CALL TTAU_SET_RELATION before the first routine that uses q (TRAMPEDACH_TTAU also fixes it)",
            Error::Internal { .. } => "please report it",
            _ => return Ok(()),
        };
        write!(f, "; {hint}")
    }
}

/// Counts the bytes of a message without storing it.
struct Counter(usize);

impl fmt::Write for Counter {
    fn write_str(&mut self, s: &str) -> fmt::Result {
        self.0 += s.len();
        Ok(())
    }
}

/// Remember a non-zero IERR's error for this thread, print it if asked, return its code.
fn record(e: Error) -> FInt {
    let code = e.code();
    if verbose() {
        eprintln!("trampedach: IERR = {code}: {}", AbiMessage(&e));
    }
    LAST_ERROR.with(|l| *l.borrow_mut() = Some(Last::Error(e)));
    code as FInt
}

/// [`record`] for a point outside the grid (nearest hull point in
/// (log10 Teff, log g)), without making its message: IERR 1.
#[inline(never)]
fn record_outside(teff: f64, log_g: f64, nearest: (f64, f64)) -> FInt {
    if verbose() {
        return record(Outside::new(teff, log_g, nearest).into());
    }
    LAST_ERROR.with(|l| *l.borrow_mut() = Some(Last::Outside { teff, log_g, nearest }));
    IERR_OUTSIDE as FInt
}

/// The IERR of a successful evaluation (1 outside the grid, with its message).
#[inline(always)]
fn status(location: Location) -> FInt {
    match location {
        Location::Inside => IERR_OK as FInt,
        Location::Outside(o) => {
            let code = record(o.into());
            debug_assert_eq!(code, IERR_OUTSIDE as FInt);
            code
        }
    }
}

/// This thread's last error, if any (a cheap clone: strings are shared).
fn last_error() -> Option<Error> {
    LAST_ERROR.with(|l| match &*l.borrow() {
        None => None,
        Some(Last::Error(e)) => Some(e.clone()),
        Some(Last::Outside { teff, log_g, nearest }) => Some(Outside::new(*teff, *log_g, *nearest).into()),
    })
}

// ---------------------------------------------------------------------------
// The one panic boundary.

/// What an export returns when its body panicked.
trait PanicDefault {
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
macro_rules! ffi_panic_boundary {
    ($body:expr) => {
        match guarded(|| $body) {
            Ok(value) => value,
            Err(payload) => PanicDefault::panic_default(payload),
        }
    };
}

/// A numeric routine with N scalar outputs: writes them and IERR, or NaN
/// and a negative IERR on error or panic.
///
/// # Safety
/// `ierr` and every pointer in `outs` must be null or valid for a write.
#[inline(always)]
unsafe fn scalar<const N: usize>(ierr: *mut FInt, outs: [*mut f64; N], body: impl FnOnce() -> Result<([f64; N], Location), Error>) {
    let outcome = ffi_panic_boundary!({
        if outs.iter().any(|p| p.is_null()) {
            Err(Error::InvalidArgument { name: "output", value: f64::NAN, expected: "a non-null pointer" })
        } else {
            body()
        }
    });
    let (values, code) = match outcome {
        Ok((v, location)) => (v, status(location)),
        Err(e) => ([f64::NAN; N], record(e)),
    };
    for (p, v) in outs.into_iter().zip(values) {
        // SAFETY: null or valid for a write (caller contract).
        unsafe { put(p, v) };
    }
    // SAFETY: null or valid for a write (caller contract).
    unsafe { put(ierr, code) };
}

/// The fast path of a numeric routine: when the grid (and, for q, the
/// relation) is already loaded, no pointer is null, and `f` answers (valid
/// arguments, a point clear inside a triangle, or for alpha outside the
/// hull, when `f` gives the nearest hull point as well), write its values
/// and IERR (0, or 1 with the message kept) and return true. Otherwise, or
/// if `f` panics, false: the caller takes the general path, which gives
/// every other answer and error. Inputs 0 and 1 are Teff and log g.
///
/// # Safety
/// Every pointer must be null or valid (reads for `inputs`, writes for
/// `outs` and `ierr`).
#[inline(always)]
unsafe fn fast<const M: usize, const N: usize>(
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
        Ok(Some((values, outside))) => {
            for (p, v) in outs.into_iter().zip(values) {
                // SAFETY: non-null (checked) and valid for writes (caller contract).
                unsafe { *p = v };
            }
            let code = match outside {
                None => IERR_OK as FInt,
                Some(nearest) => record_outside(x[0], x[1], nearest),
            };
            // SAFETY: as above.
            unsafe { *ierr = code };
            true
        }
        _ => false,
    }
}

// What the exports with a short path do when it does not answer, out of
// line: the exported function then keeps only the short path's registers
// and a small stack frame, and calls here for every other answer and error.

/// ALPHA_INTERP (plane 0) or ALPHA_SIGMA (plane 1) where the short path
/// did not answer: the cell table's answers for mixed cells and outside
/// the hull, then the general path.
///
/// # Safety
/// As the exports: every pointer null or valid.
#[inline(never)]
unsafe fn alpha_rest(teff: *const f64, logg: *const f64, out: *mut f64, ierr: *mut FInt, plane: usize) {
    // SAFETY: the pointers are null or valid (caller contract).
    unsafe {
        if fast([teff, logg], [out], ierr, |g, [t, l]| g.value_fast(t, l, plane).map(|(a, o)| ([a], o))) {
            return;
        }
        scalar(ierr, [out], || {
            let a = grid()?.node_value_located(arg(teff, "teff")?, arg(logg, "log_g")?, plane)?;
            Ok(([a.value], a.location))
        })
    }
}

/// HOPF_Q (`temperature` false: q and dq/dtau) or T_OF_TAU (true: T and
/// dT/dtau) where the short path did not answer: the cell table's answers
/// for mixed cells and outside the hull, then the general path.
///
/// # Safety
/// As the exports: every pointer null or valid.
#[inline(never)]
unsafe fn depth_rest(teff: *const f64, logg: *const f64, tau: *const f64, outs: [*mut f64; 2], ierr: *mut FInt, temperature: bool) {
    // SAFETY: the pointers are null or valid (caller contract).
    unsafe {
        if grid_relation_fixed()
            && fast([teff, logg, tau], outs, ierr, |g, [t, l, x]| {
                let relation = g.ttau(Relation::Grid);
                if temperature {
                    let (v, outside) = relation.t_of_tau_fast(t, l, x)?;
                    Some(([v.t, v.dt_dtau], outside))
                } else {
                    let (h, outside) = relation.hopf_q_fast(t, l, x)?;
                    Some(([h.q, h.dq_dtau], outside))
                }
            })
        {
            return;
        }
        scalar(ierr, outs, || {
            // The relation first, then the arguments: the order of the
            // errors of every routine.
            let relation = ttau()?;
            let (teff, log_g, tau) = (arg(teff, "teff")?, arg(logg, "log_g")?, arg(tau, "tau")?);
            if temperature {
                let r = relation.t_of_tau_located(teff, log_g, tau)?;
                Ok(([r.value.t, r.value.dt_dtau], r.location))
            } else {
                let h = relation.hopf_q_located(teff, log_g, tau)?;
                Ok(([h.value.q, h.value.dq_dtau], h.location))
            }
        })
    }
}

/// The process's relation when it is already fixed as the grid.
#[inline(always)]
fn grid_relation_fixed() -> bool {
    matches!(RELATION.get(), Some(Ok(Relation::Grid)))
}

/// A routine with array outputs: IERR from the body's outcome; on a
/// negative IERR every element of every output array is NaN.
///
/// # Safety
/// `ierr` must be null or valid for a write.
unsafe fn arrays<const M: usize>(ierr: *mut FInt, mut outs: [&mut [f64]; M], body: impl FnOnce(&mut [&mut [f64]; M]) -> Result<Location, Error>) {
    let code = match ffi_panic_boundary!(body(&mut outs)) {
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
unsafe fn status_only(ierr: *mut FInt, body: impl FnOnce() -> Result<(), Error>) {
    let code = match ffi_panic_boundary!(body()) {
        Ok(()) => IERR_OK as FInt,
        Err(e) => record(e),
    };
    // SAFETY: null or valid for a write (caller contract).
    unsafe { put(ierr, code) };
}

// ---------------------------------------------------------------------------
// Arguments.

/// Write through an output pointer, if the caller passed one.
///
/// # Safety
/// `p` must be null or valid for a write.
#[inline(always)]
unsafe fn put<T>(p: *mut T, v: T) {
    if !p.is_null() {
        // SAFETY: non-null and valid (caller contract).
        unsafe { *p = v };
    }
}

/// Read an input argument passed by reference.
///
/// # Safety
/// `p` must be null or valid for a read.
#[inline(always)]
unsafe fn arg(p: *const f64, name: &'static str) -> Result<f64, Error> {
    if p.is_null() {
        return Err(Error::InvalidArgument { name, value: f64::NAN, expected: "a non-null pointer" });
    }
    // SAFETY: non-null (checked) and valid for reads (caller contract).
    Ok(unsafe { *p })
}

/// An array length N passed by reference: N >= 0, and every array non-null
/// when N > 0.
///
/// # Safety
/// `n` must be null or valid for a read.
unsafe fn length(n: *const FInt, arrays: &[bool]) -> Result<usize, Error> {
    // SAFETY: null or valid (caller contract).
    let len = if n.is_null() { None } else { Some(unsafe { *n }) };
    match len {
        Some(0) => Ok(0),
        Some(len) if len > 0 && arrays.iter().all(|&ok| ok) && usize::try_from(len).is_ok() => Ok(len as usize),
        _ => Err(Error::InvalidArgument {
            name: "n",
            value: len.map_or(f64::NAN, |v| v as f64),
            expected: "n >= 0, and non-null arrays of length n",
        }),
    }
}

/// `len` doubles at `p` to read, or none when `len` is 0.
///
/// # Safety
/// `p` must be valid for `len` reads when `len > 0`, not written meanwhile.
unsafe fn input<'a>(p: *const f64, len: usize) -> &'a [f64] {
    if len == 0 {
        return &[];
    }
    // SAFETY: valid for len reads (caller contract).
    unsafe { std::slice::from_raw_parts(p, len) }
}

/// `len` values at `p` to write, or none when `len` is 0.
///
/// # Safety
/// `p` must be valid for `len` writes when `len > 0`, and overlap no other array of the call.
unsafe fn output<'a, T>(p: *mut T, len: usize) -> &'a mut [T] {
    if len == 0 {
        return &mut [];
    }
    // SAFETY: valid for len writes, not aliased (caller contract).
    unsafe { std::slice::from_raw_parts_mut(p, len) }
}

/// A Fortran CHARACTER argument as bytes, trailing blanks (and NULs, for C
/// callers) removed.
///
/// # Safety
/// `p` must be valid for `len` bytes.
unsafe fn fortran_str<'a>(p: *const c_char, len: usize) -> &'a [u8] {
    if p.is_null() || len == 0 {
        return &[];
    }
    // SAFETY: valid for len bytes (caller contract).
    let bytes = unsafe { std::slice::from_raw_parts(p.cast::<u8>(), len) };
    let end = bytes.iter().rposition(|&b| b != b' ' && b != 0).map_or(0, |k| k + 1);
    &bytes[..end]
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
fn fill(out: &mut [u8], text: &dyn fmt::Display) -> usize {
    let mut w = Buffer { out, used: 0 };
    // An Err only means the text was cut to fit.
    let _ = write!(w, "{text}");
    w.used
}

/// Write `text` into a Fortran CHARACTER*(len): blank-padded or cut.
///
/// # Safety
/// `p` must be null or valid for `len` bytes of writes.
unsafe fn write_fortran_str(p: *mut c_char, len: usize, text: &dyn fmt::Display) {
    if p.is_null() || len == 0 {
        return;
    }
    // SAFETY: valid for len bytes (caller contract).
    let out = unsafe { std::slice::from_raw_parts_mut(p.cast::<u8>(), len) };
    let used = fill(out, text);
    out[used..].fill(b' ');
}

/// The message of this thread's last error, blank if none.
fn last_message(f: &mut dyn FnMut(&dyn fmt::Display)) {
    match last_error() {
        Some(e) => f(&AbiMessage(&e)),
        None => f(&""),
    }
}

// ---------------------------------------------------------------------------
// The exports.

/// Aliases of an export: the same function under another name.
macro_rules! aliases {
    ($name:ident ($($a:ident: $t:ty),*) -> $r:ty; []) => {};
    ($name:ident ($($a:ident: $t:ty),*) -> $r:ty; [$first:ident $(, $rest:ident)*]) => {
        #[doc = concat!(" Alias of `", stringify!($name), "`.")]
        ///
        /// # Safety
        #[doc = concat!(" As `", stringify!($name), "`.")]
        #[unsafe(no_mangle)]
        #[allow(non_snake_case)]
        pub unsafe extern "C" fn $first($($a: $t),*) -> $r {
            // SAFETY: the caller keeps the contract of the aliased routine.
            unsafe { $name($($a),*) }
        }
        aliases!($name ($($a: $t),*) -> $r; [$($rest),*]);
    };
}

/// An exported routine and its aliases, written once.
macro_rules! export {
    ($(#[$m:meta])* aka [$($alias:ident),*] fn $name:ident($($a:ident: $t:ty),* $(,)?) $(-> $r:ty)? $body:block) => {
        $(#[$m])*
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name($($a: $t),*) $(-> $r)? $body
        aliases!($name ($($a: $t),*) -> export!(@ret $($r)?); [$($alias),*]);
    };
    (@ret) => { () };
    (@ret $r:ty) => { $r };
}

export! {
    /// Mixing-length parameter alpha at (TEFF in K, LOGG = log10 g in cgs).
    ///
    /// Fortran: `CALL ALPHA_INTERP(TEFF, LOGG, ALPHA, IERR)`.
    /// IERR: 0 inside the grid, 1 outside (value of the nearest hull point),
    /// -1 invalid argument, -2 data file unreadable; ALPHA = NaN when IERR < 0.
    ///
    /// # Safety
    /// Every pointer must be null or point to a valid variable of its type.
    aka [alpha_interp__, trampedach_alpha_interp]
    fn alpha_interp_(teff: *const f64, logg: *const f64, alpha: *mut f64, ierr: *mut FInt) {
        // SAFETY: the pointers are null or valid (caller contract).
        unsafe {
            if fast([teff, logg], [alpha], ierr, |g, [t, l]| Some(([g.plane_value(t, l, 0)?], None))) {
                return;
            }
            alpha_rest(teff, logg, alpha, ierr, 0)
        }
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
        // SAFETY: the pointers are null or valid (caller contract).
        unsafe {
            if fast([teff, logg], [sigma], ierr, |g, [t, l]| Some(([g.plane_value(t, l, 1)?], None))) {
                return;
            }
            alpha_rest(teff, logg, sigma, ierr, 1)
        }
    }
}

export! {
    /// alpha and its partial derivatives d alpha / d ln Teff and d alpha / d log g
    /// (constant inside a triangle; on an edge those of the lowest-numbered
    /// triangle holding the point, at a node those of the lowest-numbered
    /// triangle at the node; outside, those of the hull value along the nearest
    /// hull edge, zero where that is a hull vertex).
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
                let a = grid()?.alpha_d(arg(teff, "teff")?, arg(logg, "log_g")?)?;
                Ok(([a.value.alpha, a.value.dalpha_dln_teff, a.value.dalpha_dlog_g], a.location))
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
        let outcome = ffi_panic_boundary!({
            // SAFETY: n is null or valid (caller contract).
            let len = unsafe { length(n, &[!teff.is_null(), !logg.is_null(), !alpha.is_null(), !ierr.is_null()]) }?;
            // SAFETY: valid for len elements, outputs not aliased (caller contract).
            let (teff, logg, alpha, ierr) = unsafe { (input(teff, len), input(logg, len), output(alpha, len), output(ierr, len)) };
            let grid = grid()?;
            let mut first: Option<Error> = None;
            for k in 0..len {
                // The cell table's answer where it has one, else the general path.
                let (value, code) = match grid.node_value(teff[k], logg[k], 0) {
                    Ok(a) => match a.location {
                        Location::Inside => (a.value, IERR_OK as FInt),
                        Location::Outside(o) => {
                            if first.is_none() {
                                first = Some(o.into());
                            }
                            (a.value, IERR_OUTSIDE as FInt)
                        }
                    },
                    Err(e) => {
                        let code = e.code() as FInt;
                        if first.is_none() {
                            first = Some(e);
                        }
                        (f64::NAN, code)
                    }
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

export! {
    /// Generalised Hopf function q and dq/dtau at (TEFF in K, LOGG in cgs) and
    /// Rosseland optical depth TAU > 0. Beyond the tabulated depths q is held at
    /// its end value and DQDTAU = 0.
    ///
    /// Fortran: `CALL HOPF_Q(TEFF, LOGG, TAU, Q, DQDTAU, IERR)`.
    /// IERR: 0, 1 (outside the grid), -1 invalid argument, -2 no q(tau) table
    /// (the embedded default has alpha only) or data file unreadable.
    ///
    /// # Safety
    /// Every pointer must be null or point to a valid variable of its type.
    aka [hopf_q__, trampedach_hopf_q]
    fn hopf_q_(teff: *const f64, logg: *const f64, tau: *const f64, q: *mut f64, dqdtau: *mut f64, ierr: *mut FInt) {
        // SAFETY: the pointers are null or valid (caller contract).
        unsafe {
            if grid_relation_fixed()
                && fast([teff, logg, tau], [q, dqdtau], ierr, |g, [t, l, x]| {
                    let h = g.ttau(Relation::Grid).hopf_q_clear(t, l, x)?;
                    Some(([h.q, h.dq_dtau], None))
                })
            {
                return;
            }
            depth_rest(teff, logg, tau, [q, dqdtau], ierr, false)
        }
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
                let h = ttau()?.hopf_q2(arg(teff, "teff")?, arg(logg, "log_g")?, arg(tau, "tau")?)?;
                Ok(([h.value.q, h.value.dq_dtau, h.value.d2q_dtau2], h.location))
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
                let (teff, logg) = (arg(teff, "teff")?, arg(logg, "log_g")?);
                ttau()?.hopf_q_many(teff, logg, tau_s, q_s, dq_s)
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
        // SAFETY: the pointers are null or valid (caller contract).
        unsafe {
            if grid_relation_fixed()
                && fast([teff, logg, tau], [t, dtdtau], ierr, |g, [te, l, x]| {
                    let v = g.ttau(Relation::Grid).t_of_tau_clear(te, l, x)?;
                    Some(([v.t, v.dt_dtau], None))
                })
            {
                return;
            }
            depth_rest(teff, logg, tau, [t, dtdtau], ierr, true)
        }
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
    fn t_of_tau_d_(
        teff: *const f64,
        logg: *const f64,
        tau: *const f64,
        t: *mut f64,
        dtdtau: *mut f64,
        dtdteff: *mut f64,
        dtdlogg: *mut f64,
        ierr: *mut FInt,
    ) {
        // SAFETY: the pointers are null or valid (caller contract).
        unsafe {
            scalar(ierr, [t, dtdtau, dtdteff, dtdlogg], || {
                let r = ttau()?.t_of_tau_d(arg(teff, "teff")?, arg(logg, "log_g")?, arg(tau, "tau")?)?;
                let v = r.value;
                Ok(([v.t, v.dt_dtau, v.dt_dteff, v.dt_dlog_g], r.location))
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
        // SAFETY: the pointers are null or valid (caller contract).
        unsafe {
            if grid_relation_fixed()
                && fast([teff, logg, t], [tau], ierr, |g, [te, l, x]| {
                    let (tau, outside) = g.ttau(Relation::Grid).tau_of_t_fast(te, l, x)?;
                    Some(([tau], outside))
                })
            {
                return;
            }
            scalar(ierr, [tau], || {
                let r = ttau()?.tau_of_t_located(arg(teff, "teff")?, arg(logg, "log_g")?, arg(t, "t")?)?;
                Ok(([r.value], r.location))
            })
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
                let r = ttau()?.gradr_factor(arg(teff, "teff")?, arg(logg, "log_g")?, arg(tau, "tau")?)?;
                Ok(([r.value], r.location))
            })
        }
    }
}

/// The caller's KAP routine as a Rust closure: foreign code, called with every
/// argument by reference, never given anything to keep.
///
/// # Safety
/// `kap` must be callable with that signature, and `kdata` whatever it expects.
unsafe fn opacity(kap: unsafe extern "C" fn(*const f64, *const f64, *mut c_void, *mut f64, *mut f64, *mut f64, *mut FInt), kdata: *mut c_void) -> impl FnMut(f64, f64) -> Result<Opacity, i64> {
    move |lnp: f64, lnt: f64| {
        let (mut kappa, mut dp, mut dt, mut ierr) = (f64::NAN, f64::NAN, f64::NAN, 0 as FInt);
        // SAFETY: the caller vouches for kap and kdata; every pointer is to a live local.
        unsafe { kap(&lnp, &lnt, kdata, &mut kappa, &mut dp, &mut dt, &mut ierr) };
        // FInt is i64 in the ILP64 build, where the conversion does nothing.
        #[allow(clippy::useless_conversion)]
        let ierr = i64::from(ierr);
        if ierr != 0 { Err(ierr) } else { Ok(Opacity { kappa, dlnkap_dlnp: dp, dlnkap_dlnt: dt }) }
    }
}

/// An IERR given by the caller as the code it is, or none if it does not fit.
#[allow(clippy::useless_conversion, clippy::unnecessary_fallible_conversions)] // FInt is i32 or i64
fn code_of(v: FInt) -> i32 {
    i32::try_from(v).unwrap_or(i32::MIN)
}

fn null_kap() -> Error {
    Error::InvalidArgument { name: "kap", value: f64::NAN, expected: "an opacity routine (a non-null function pointer)" }
}

export! {
    /// The outer boundary condition: ln P and ln T at optical depth TAUB from
    /// hydrostatic equilibrium dP/dtau = g/kappa integrated from tau -> 0
    /// (P -> 0) with the process's T(tau) relation and the caller's opacity
    /// KAP, with their partials. P in dyn cm^-2, T in K, natural logarithms,
    /// partials with respect to ln Teff and ln g (g in cm s^-2; LOGG is still
    /// log10 g), and DLNP_DLNKAP the response of ln P to multiplying kappa
    /// everywhere by one factor (-1 for a constant kappa).
    ///
    /// Fortran: `CALL TTAU_ATMOSPHERE(TEFF, LOGG, TAUB, KAP, KDATA, LNP, LNT,
    /// DLNP_DLNTEFF, DLNP_DLNG, DLNP_DLNKAP, DLNT_DLNTEFF, DLNT_DLNG, IERR)`
    /// with `EXTERNAL KAP`; KAP is called as
    /// `CALL KAP(LNP, LNT, KDATA, KAPPA, DLNKAP_DLNP, DLNKAP_DLNT, IERR)`.
    /// IERR: 0, 1 (outside the grid: q(tau) of the nearest hull point), -1 bad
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
                let (teff, logg, tau_base) = (arg(teff, "teff")?, arg(logg, "log_g")?, arg(tau_base, "tau_base")?);
                let kap = kap.ok_or_else(null_kap)?;
                let r = ttau()?.atmosphere().base(teff, logg, tau_base, opacity(kap, kdata))?;
                let v = r.value;
                Ok(([v.lnp, v.lnt, v.dlnp_dlnteff, v.dlnp_dlng, v.dlnp_dlnkap, v.dlnt_dlnteff, v.dlnt_dlng], r.location))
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
                let (teff, logg) = (arg(teff, "teff")?, arg(logg, "log_g")?);
                let kap = kap.ok_or_else(null_kap)?;
                let (location, _) = ttau()?.atmosphere().profile(teff, logg, tau_s, lnp_s, lnt_s, opacity(kap, kdata))?;
                Ok(location)
            })
        }
    }
}

export! {
    /// Choose the data file (layout of `TtauFeH0.dat`) before any other call,
    /// and load it now. PATH is a Fortran CHARACTER*(*); trailing blanks are
    /// ignored. `path_len` is the hidden length Fortran passes.
    ///
    /// Fortran: `CALL TTAU_INIT(PATH, IERR)`. IERR: 0 loaded (or already loaded
    /// from this same path), -1 blank path, -2 the file cannot be read or parsed
    /// (see TTAU_ERRMSG), -4 the grid was already loaded from another source.
    ///
    /// # Safety
    /// `path` must be valid for `path_len` bytes; `ierr` null or valid.
    aka [ttau_init__]
    fn ttau_init_(path: *const c_char, ierr: *mut FInt, path_len: usize) {
        // SAFETY: path is valid for path_len bytes, ierr null or valid (caller contract).
        unsafe { status_only(ierr, || init(fortran_str(path, path_len))) }
    }
}

export! {
    /// TTAU_INIT with the length as an explicit argument, for `bind(C)`
    /// interfaces (the Fortran module's `ttau_init` calls it) and C callers.
    /// A C string may be passed with its `strlen`.
    ///
    /// # Safety
    /// As `ttau_init_`.
    aka [trampedach_init]
    fn ttau_init_c(path: *const c_char, path_len: usize, ierr: *mut FInt) {
        // SAFETY: as ttau_init_.
        unsafe { ttau_init_(path, ierr, path_len) }
    }
}

export! {
    /// Choose the T(tau) relation of HOPF_Q, HOPF_Q2, HOPF_Q_VEC, T_OF_TAU,
    /// T_OF_TAU_D, TAU_OF_T, TTAU_GRADR_FACTOR and TTAU_ATMOSPHERE, before the
    /// first of them is called. NAME (case-insensitive, trailing blanks
    /// ignored): grid (default), grid_solar, trampedach_solar, eddington,
    /// krishna_swamy, val_c. Overrides TRAMPEDACH_TTAU.
    ///
    /// Fortran: `CALL TTAU_SET_RELATION(NAME, IERR)`. IERR: 0 (also when that
    /// relation is already in use), -1 unknown name (the message lists the valid
    /// ones), -4 another relation is already in use.
    ///
    /// # Safety
    /// `name` must be valid for `name_len` bytes; `ierr` null or valid.
    aka [ttau_set_relation__]
    fn ttau_set_relation_(name: *const c_char, ierr: *mut FInt, name_len: usize) {
        // SAFETY: name is valid for name_len bytes, ierr null or valid (caller contract).
        unsafe { status_only(ierr, || set_relation(fortran_str(name, name_len))) }
    }
}

export! {
    /// TTAU_SET_RELATION with the length as an explicit argument, for `bind(C)`
    /// interfaces and C callers.
    ///
    /// # Safety
    /// As `ttau_set_relation_`.
    aka [trampedach_set_relation]
    fn ttau_set_relation_c(name: *const c_char, name_len: usize, ierr: *mut FInt) {
        // SAFETY: as ttau_set_relation_.
        unsafe { ttau_set_relation_(name, ierr, name_len) }
    }
}

export! {
    /// The message of this thread's last non-zero IERR, blank-padded (or cut) to
    /// the length of MSG; all blanks if there was none. TTAU_ERRMSG_LEN gives
    /// the length it needs.
    ///
    /// Fortran: `CALL TTAU_ERRMSG(MSG)` with MSG a CHARACTER*(*). `msg_len` is the hidden length.
    ///
    /// # Safety
    /// `msg` must be valid for `msg_len` bytes of writes.
    aka [ttau_errmsg__]
    fn ttau_errmsg_(msg: *mut c_char, msg_len: usize) {
        ffi_panic_boundary!({
            // SAFETY: msg is valid for msg_len bytes (caller contract).
            last_message(&mut |text| unsafe { write_fortran_str(msg, msg_len, text) })
        })
    }
}

export! {
    /// TTAU_ERRMSG with the length as an explicit argument, for `bind(C)`
    /// interfaces. The result is blank-padded, not NUL-terminated (C callers
    /// who want a C string use `trampedach_errmsg`).
    ///
    /// # Safety
    /// As `ttau_errmsg_`.
    aka []
    fn ttau_errmsg_c(msg: *mut c_char, msg_len: usize) {
        // SAFETY: as ttau_errmsg_.
        unsafe { ttau_errmsg_(msg, msg_len) }
    }
}

export! {
    /// The message of this thread's last non-zero IERR as a C string: at most
    /// `size - 1` bytes (cut at a character boundary) and a NUL, like
    /// `snprintf`. Returns the length of the whole message, so that a buffer
    /// of that length + 1 holds it; 0 (and "") when there was no error.
    ///
    /// # Safety
    /// `buf` must be null or valid for `size` bytes of writes.
    aka []
    fn trampedach_errmsg(buf: *mut c_char, size: usize) -> usize {
        ffi_panic_boundary!({
            let mut full = 0;
            last_message(&mut |text| {
                let mut c = Counter(0);
                let _ = write!(c, "{text}");
                full = c.0;
                if !buf.is_null() && size > 0 {
                    // SAFETY: valid for size bytes (caller contract).
                    let out = unsafe { std::slice::from_raw_parts_mut(buf.cast::<u8>(), size) };
                    let used = fill(&mut out[..size - 1], text);
                    out[used] = 0;
                }
            });
            full
        })
    }
}

export! {
    /// The length (bytes) of this thread's last message, 0 if none: the
    /// CHARACTER length TTAU_ERRMSG needs to give it whole.
    ///
    /// Fortran: `CALL TTAU_ERRMSG_LEN(N)`.
    ///
    /// # Safety
    /// `n` must be null or valid for a write.
    aka [ttau_errmsg_len__, trampedach_errmsg_len]
    fn ttau_errmsg_len_(n: *mut FInt) {
        let len = ffi_panic_boundary!({
            let mut c = Counter(0);
            last_message(&mut |text| {
                let _ = write!(c, "{text}");
            });
            c.0
        });
        // SAFETY: null or valid (caller contract).
        unsafe { put(n, len as FInt) };
    }
}

export! {
    /// What an IERR code means (stateless, like `strerror`), blank-padded
    /// into the CHARACTER*(*) MSG.
    ///
    /// Fortran: `CALL TTAU_IERR_STRING(IERR, MSG)`.
    ///
    /// # Safety
    /// `code` must be null or valid; `msg` valid for `msg_len` bytes of writes.
    aka [ttau_ierr_string__]
    fn ttau_ierr_string_(code: *const FInt, msg: *mut c_char, msg_len: usize) {
        ffi_panic_boundary!({
            // SAFETY: null or valid (caller contract).
            let meaning = if code.is_null() { error::ierr_meaning(i32::MIN) } else { error::ierr_meaning(code_of(unsafe { *code })) };
            // SAFETY: msg is valid for msg_len bytes (caller contract).
            unsafe { write_fortran_str(msg, msg_len, &meaning) }
        })
    }
}

export! {
    /// What an IERR code means, as a static C string (like `sqlite3_errstr`
    /// and zlib's `zError`); never NULL, never to be freed.
    ///
    /// # Safety
    /// None: any value is accepted.
    aka []
    fn trampedach_ierr_string(code: FInt) -> *const c_char {
        ffi_panic_boundary!(error::ierr_meaning_nul(code_of(code)).as_ptr().cast())
    }
}

export! {
    /// How many times this process has loaded the grid: 0 before the first
    /// call, 1 after it, never more (the load is done once, whatever the number
    /// of threads). A diagnostic for tests; it does not load anything.
    ///
    /// Fortran: `CALL TTAU_LOAD_COUNT(N)`.
    ///
    /// # Safety
    /// `n` must be null or valid for a write.
    aka [ttau_load_count__, trampedach_load_count]
    fn ttau_load_count_(n: *mut FInt) {
        // SAFETY: null or valid (caller contract).
        unsafe { put(n, LOADS.load(Ordering::SeqCst) as FInt) };
    }
}

export! {
    /// The library's version at run time, to compare with the header's
    /// TRAMPEDACH_VERSION_MAJOR, _MINOR and _PATCH.
    ///
    /// Fortran: `CALL TTAU_VERSION(MAJOR, MINOR, PATCH)`.
    ///
    /// # Safety
    /// Every pointer must be null or valid for a write.
    aka [ttau_version__, trampedach_version]
    fn ttau_version_(major: *mut FInt, minor: *mut FInt, patch: *mut FInt) {
        // SAFETY: null or valid (caller contract).
        unsafe {
            put(major, VERSION_MAJOR as FInt);
            put(minor, VERSION_MINOR as FInt);
            put(patch, VERSION_PATCH as FInt);
        }
    }
}

export! {
    /// The library's version as a static C string, e.g. "0.1.0" (the
    /// header's TRAMPEDACH_VERSION_STRING).
    ///
    /// # Safety
    /// None.
    aka []
    fn trampedach_version_string() -> *const c_char {
        VERSION_CSTR.as_ptr().cast()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fortran_strings_are_trimmed_and_padded() {
        let s = b"abc   ";
        // SAFETY (this test): every pointer is to a local buffer of the length given.
        assert_eq!(unsafe { fortran_str(s.as_ptr().cast(), s.len()) }, b"abc");
        let mut buf = [0u8; 8];
        unsafe { write_fortran_str(buf.as_mut_ptr().cast(), buf.len(), &"hello") };
        assert_eq!(&buf, b"hello   ");
        unsafe { write_fortran_str(buf.as_mut_ptr().cast(), 3, &"hello") };
        assert_eq!(&buf[..3], b"hel");
        // A two-byte character is not cut in half.
        unsafe { write_fortran_str(buf.as_mut_ptr().cast(), 2, &"aé") };
        assert_eq!(&buf[..2], b"a ");
    }

    /// Outside the grid, the exports' fast path keeps the point and makes
    /// the message only when asked: it is the general path's message, and
    /// the value and IERR are the general path's.
    #[test]
    fn outside_messages_of_the_fast_path_are_the_general_paths() {
        let grid = grid().expect("the embedded grid loads");
        let mut checked = 0;
        // In the bounding box, beyond it, and far away.
        for (teff, log_g) in [(7200.0, 4.3), (4400.0, 4.9), (6500.0, 2.4), (3000.0, 4.4), (9000.0, 1.0), (40000.0, 8.0), (2000.0, -1.0)] {
            let (mut alpha, mut ierr) = (0.0, 0);
            // SAFETY: every pointer is to a local variable.
            unsafe { alpha_interp_(&teff, &log_g, &mut alpha, &mut ierr) };
            let general = grid.node_value_located(teff, log_g, 0).expect("a valid point");
            let Location::Outside(o) = general.location else { panic!("({teff}, {log_g}) is outside") };
            assert_eq!((ierr, alpha.to_bits()), (IERR_OUTSIDE as FInt, general.value.to_bits()), "({teff}, {log_g})");
            let message = AbiMessage(&last_error().expect("IERR 1 has a message")).to_string();
            assert_eq!(message, AbiMessage(&Error::from(o)).to_string());
            assert!(message.contains("nearest hull point"), "{message}");
            checked += 1;
        }
        assert_eq!(checked, 7);
    }

    #[test]
    fn a_panic_becomes_internal_error_and_nan() {
        install_quiet_panic_hook();
        let mut out = 0.0f64;
        let mut ierr = 0;
        // SAFETY: both pointers are to local variables.
        unsafe { scalar(&mut ierr, [&mut out as *mut f64], || -> Result<([f64; 1], Location), Error> { panic!("boom") }) };
        assert_eq!(ierr, crate::error::IERR_INTERNAL as FInt);
        assert!(out.is_nan());
        assert!(last_error().unwrap().to_string().contains("boom"));
    }

    #[test]
    fn the_panic_hook_knows_every_source_file_of_the_crate() {
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
        let mut files: Vec<String> = std::fs::read_dir(&dir)
            .unwrap()
            .filter_map(|e| e.ok()?.file_name().into_string().ok())
            .filter(|n| n.ends_with(".rs"))
            .collect();
        files.sort();
        let mut listed: Vec<String> = SOURCE_FILES.iter().map(|s| s.to_string()).collect();
        listed.sort();
        assert_eq!(files, listed);
        assert!(is_ours(file!()), "{}", file!());
        assert!(is_ours("/home/x/trampedach/src/grid.rs"));
        assert!(is_ours("/root/.cargo/registry/src/index.crates.io-1/spade-2.15.0/src/delaunay_core/dcel.rs"));
        assert!(!is_ours("tests/no_alloc.rs") && !is_ours("src/main.rs") && !is_ours("xsrc/grid.rs"));
    }

    /// The longest message of each kind, with the widest numbers a double
    /// prints as, the longest `expected` text, and caller names at their clip
    /// length; file names (which a message repeats in full) left empty.
    #[test]
    fn messages_fit_in_errmsg_max_characters_plus_any_file_name() {
        let wide = -2.2250738585072014e-300;
        let long_name: Arc<str> = "x".repeat(200).into();
        let empty: Arc<str> = "".into();
        let expected = ["a Teff for which dT/dTeff is within the range of a double", "Teff and tau for which T is within the range of a double"];
        let mut errors: Vec<Error> = expected.iter().map(|e| Error::InvalidArgument { name: "tau_base", value: wide, expected: e }).collect();
        errors.extend([
            Error::Outside { teff: wide, log_g: wide, nearest_teff: 123456.7, nearest_log_g: -12.3456 },
            Error::UnknownRelation { name: long_name.clone() },
            Error::NoSolarSimulation { source: "file ".into() },
            Error::NoHopfTable { source: "the embedded Table 1".into() },
            Error::NoHopfTable { source: "file ".into() },
            Error::NoSolution { t: wide, t_min: 123456.78 },
            Error::Io { file: empty.clone(), message: "Permission denied (os error 13)".into() },
            Error::AlreadyLoaded { requested: "file ".into(), loaded: "file ".into() },
            Error::RelationFixed { requested: "trampedach_solar", active: "krishna_swamy" },
            Error::Internal { message: long_name },
            Error::Opacity { ierr: i64::MIN, lnp: wide, lnt: wide, kappa: f64::NAN, dlnkap: (0.0, 0.0) },
            Error::Opacity { ierr: 0, lnp: wide, lnt: wide, kappa: wide, dlnkap: (0.0, 0.0) },
            Error::Opacity { ierr: 0, lnp: wide, lnt: wide, kappa: 1.0, dlnkap: (wide, wide) },
            Error::Integration { tau_reached: wide, tau_target: wide, reason: "ln P or a partial is not finite" },
        ]);
        let longest = errors.iter().map(|e| AbiMessage(e).to_string().len()).max().unwrap();
        let longest = longest as c_int;
        assert!(longest <= ERRMSG_MAX, "longest message {longest} > {ERRMSG_MAX}");
        // The bound is tight enough to mean something.
        assert!(longest > ERRMSG_MAX - 40, "longest message {longest}");
    }

    #[test]
    #[allow(clippy::unnecessary_cast)] // FInt is i32 or i64
    fn the_c_strings_of_ierr_codes_are_the_core_meanings() {
        for code in error::IERR_CODES.into_iter().chain([7, -7, i32::MAX]) {
            // SAFETY: the routine returns a static NUL-terminated string.
            let c = unsafe { std::ffi::CStr::from_ptr(trampedach_ierr_string(code as FInt)) };
            assert_eq!(c.to_str().unwrap(), error::ierr_meaning(code), "code {code}");
        }
    }
}
