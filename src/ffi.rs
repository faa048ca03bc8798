//! The C ABI, as Fortran 77 calls it: every argument by reference, names in
//! lower case with a trailing underscore, CHARACTER lengths passed hidden by
//! value after the explicit arguments.
//!
//! This module is the only home of `unsafe`, `#[no_mangle]`, raw pointers and
//! `catch_unwind`. Every export runs its body through [`boundary`] (numeric
//! routines) or [`ffi_panic_boundary!`] (the others): no panic crosses into
//! the caller, every negative IERR sets the real outputs to NaN, and the
//! thread's last non-zero IERR keeps its message for `TTAU_ERRMSG`.
//!
//! The grid is loaded and triangulated once, on the first call of any
//! routine: from the path given to `TTAU_INIT`, else from the file named by
//! `TRAMPEDACH_DATA`, else from the embedded Table 1. The outcome of that one
//! load, grid or error, is kept for the life of the process. The T(tau)
//! relation is fixed likewise, by `TTAU_SET_RELATION` or `TRAMPEDACH_TTAU`.

use std::cell::{Cell, RefCell};
use libc::{c_char, c_int, size_t};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::Arc;
use std::sync::atomic::{AtomicI32, Ordering};

use once_cell::sync::OnceCell;

use crate::error::{Error, IERR_OK, IERR_OUTSIDE};
use crate::grid::{Grid, Location};
use crate::relation::Relation;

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

thread_local! {
    /// This thread's last non-zero IERR, for TTAU_ERRMSG.
    static LAST_ERROR: RefCell<Option<Error>> = const { RefCell::new(None) };
    /// True while this thread runs the body of an export, so that the panic
    /// hook stays quiet for panics the boundary turns into IERR = -5.
    static IN_BOUNDARY: Cell<bool> = const { Cell::new(false) };
}

/// Nothing is printed behind the caller's back: a panic inside an export is
/// reported through IERR and TTAU_ERRMSG, not by the default hook on stderr
/// (unless TRAMPEDACH_VERBOSE=1). Panics elsewhere in a Rust program that
/// links the static library still reach the previous hook.
fn install_quiet_panic_hook() {
    static INSTALLED: OnceCell<()> = OnceCell::new();
    INSTALLED.get_or_init(|| {
        let previous = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            if verbose() || !IN_BOUNDARY.with(Cell::get) {
                previous(info);
            }
        }));
    });
}

/// `catch_unwind` with IN_BOUNDARY set.
fn guarded<R>(f: impl FnOnce() -> R) -> std::thread::Result<R> {
    let outer = IN_BOUNDARY.with(|b| b.replace(true));
    let r = catch_unwind(AssertUnwindSafe(f));
    IN_BOUNDARY.with(|b| b.set(outer));
    r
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

fn verbose() -> bool {
    static VERBOSE: OnceCell<bool> = OnceCell::new();
    *VERBOSE.get_or_init(|| std::env::var("TRAMPEDACH_VERBOSE").is_ok_and(|v| v.trim() == "1"))
}

/// Remember a non-zero IERR's error for this thread, print it if asked, return its code.
fn record(e: Error) -> c_int {
    let code = e.code();
    if verbose() {
        eprintln!("trampedach: IERR = {code}: {e}");
    }
    LAST_ERROR.with(|l| *l.borrow_mut() = Some(e));
    code
}

fn panic_error(payload: Box<dyn std::any::Any + Send>) -> Error {
    let message: Arc<str> = match payload.downcast_ref::<&str>() {
        Some(s) => (*s).into(),
        None => match payload.downcast_ref::<String>() {
            Some(s) => s.as_str().into(),
            None => "panic".into(),
        },
    };
    Error::Internal { message }
}

/// Panic boundary for the exports without real outputs: evaluates to the
/// IERR of a block returning `Result<(), Error>`.
macro_rules! ffi_panic_boundary {
    ($body:block) => {
        match guarded(|| -> Result<(), Error> { $body }) {
            Ok(Ok(())) => IERR_OK,
            Ok(Err(e)) => record(e),
            Err(payload) => record(panic_error(payload)),
        }
    };
}

/// The IERR of a routine's outcome, recording the error for TTAU_ERRMSG.
fn status(outcome: std::thread::Result<Result<Location, Error>>) -> c_int {
    match outcome {
        Ok(Ok(Location::Inside)) => IERR_OK,
        Ok(Ok(Location::Outside(o))) => {
            let e = Error::Outside { teff: o.teff, log_g: o.log_g, nearest_teff: o.nearest_teff, nearest_log_g: o.nearest_log_g };
            debug_assert_eq!(e.code(), IERR_OUTSIDE);
            record(e)
        }
        Ok(Err(e)) => record(e),
        Err(payload) => record(panic_error(payload)),
    }
}

/// Run a numeric routine: write its N real outputs and IERR, or NaN and a
/// negative IERR on error or panic.
///
/// # Safety
/// `ierr` and every pointer in `outs` must be null or valid for a write.
unsafe fn boundary<const N: usize>(
    ierr: *mut c_int,
    outs: [*mut f64; N],
    body: impl FnOnce() -> Result<([f64; N], Location), Error>,
) {
    let mut values = [f64::NAN; N];
    let code = status(guarded(|| {
        if outs.iter().any(|p| p.is_null()) {
            return Err(Error::InvalidArgument { name: "output", value: f64::NAN, expected: "a non-null pointer" });
        }
        let (v, location) = body()?;
        values = v;
        Ok(location)
    }));
    if code < 0 {
        values = [f64::NAN; N];
    }
    for (p, v) in outs.into_iter().zip(values) {
        if !p.is_null() {
            // SAFETY: non-null output pointers are valid for writes (caller contract).
            unsafe { *p = v };
        }
    }
    unsafe { set_ierr(ierr, code) }
}

/// Write IERR, if the caller passed one.
///
/// # Safety
/// `ierr` must be null or valid for a write.
unsafe fn set_ierr(ierr: *mut c_int, code: c_int) {
    if !ierr.is_null() {
        // SAFETY: non-null and valid (caller contract).
        unsafe { *ierr = code };
    }
}

/// Read an input argument passed by reference.
///
/// # Safety
/// `p` must be null or valid for a read.
unsafe fn arg(p: *const f64, name: &'static str) -> Result<f64, Error> {
    if p.is_null() {
        return Err(Error::InvalidArgument { name, value: f64::NAN, expected: "a non-null pointer" });
    }
    // SAFETY: non-null (checked) and valid for reads (caller contract).
    Ok(unsafe { *p })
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

fn path_string(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

/// A Fortran CHARACTER*(len) being filled: text is cut at `len` bytes, never
/// in the middle of a UTF-8 sequence, and the rest is blank-padded. Messages
/// are formatted straight into it, without allocating.
struct FortranStr<'a> {
    out: &'a mut [u8],
    used: usize,
}

impl std::fmt::Write for FortranStr<'_> {
    fn write_str(&mut self, s: &str) -> std::fmt::Result {
        let room = self.out.len() - self.used;
        let mut n = s.len().min(room);
        while n > 0 && n < s.len() && !s.is_char_boundary(n) {
            n -= 1;
        }
        self.out[self.used..self.used + n].copy_from_slice(&s.as_bytes()[..n]);
        self.used += n;
        if n < s.len() { Err(std::fmt::Error) } else { Ok(()) }
    }
}

/// Write `text` into a Fortran CHARACTER*(len), blank-padded or cut.
///
/// # Safety
/// `p` must be valid for `len` bytes of writes.
unsafe fn write_fortran_str(p: *mut c_char, len: usize, text: &dyn std::fmt::Display) {
    if p.is_null() || len == 0 {
        return;
    }
    // SAFETY: valid for len bytes (caller contract).
    let out = unsafe { std::slice::from_raw_parts_mut(p.cast::<u8>(), len) };
    let mut w = FortranStr { out, used: 0 };
    // An Err only means the text was cut to fit.
    let _ = std::fmt::Write::write_fmt(&mut w, format_args!("{text}"));
    let used = w.used;
    out[used..].fill(b' ');
}

fn init(path: &[u8]) -> Result<(), Error> {
    if path.is_empty() {
        return Err(Error::InvalidArgument { name: "path", value: f64::NAN, expected: "a non-blank file name" });
    }
    let requested = path_string(path);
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

/// This thread's last error, if any (a cheap clone: strings are shared).
fn last_error() -> Option<Error> {
    LAST_ERROR.with(|l| l.borrow().clone())
}

/// Mixing-length parameter alpha at (TEFF in K, LOGG = log10 g in cgs).
///
/// Fortran: `CALL ALPHA_INTERP(TEFF, LOGG, ALPHA, IERR)`.
/// IERR: 0 inside the grid, 1 outside (value of the nearest hull point),
/// -1 invalid argument, -2 data file unreadable; ALPHA = NaN when IERR < 0.
///
/// # Safety
/// Every pointer must be null or point to a valid variable of its type.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn alpha_interp_(teff: *const f64, logg: *const f64, alpha: *mut f64, ierr: *mut c_int) {
    unsafe {
        boundary(ierr, [alpha], || {
            let a = grid()?.alpha(arg(teff, "teff")?, arg(logg, "log_g")?)?;
            Ok(([a.value], a.location))
        })
    }
}

/// Standard deviation of alpha (fluctuations in time of the simulations) at
/// (TEFF in K, LOGG in cgs).
///
/// Fortran: `CALL ALPHA_SIGMA(TEFF, LOGG, SIGMA, IERR)`. IERR as ALPHA_INTERP.
///
/// # Safety
/// Every pointer must be null or point to a valid variable of its type.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn alpha_sigma_(teff: *const f64, logg: *const f64, sigma: *mut f64, ierr: *mut c_int) {
    unsafe {
        boundary(ierr, [sigma], || {
            let s = grid()?.sigma_alpha(arg(teff, "teff")?, arg(logg, "log_g")?)?;
            Ok(([s.value], s.location))
        })
    }
}

/// Generalised Hopf function q and dq/dtau at (TEFF in K, LOGG in cgs) and
/// Rosseland optical depth TAU > 0. Beyond the tabulated depths q is held at
/// its end value and DQDTAU = 0.
///
/// Fortran: `CALL HOPF_Q(TEFF, LOGG, TAU, Q, DQDTAU, IERR)`.
/// IERR: 0, 1 (outside the grid), -1 invalid argument, -2 no Hopf table
/// (the embedded default has alpha only) or data file unreadable.
///
/// # Safety
/// Every pointer must be null or point to a valid variable of its type.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn hopf_q_(
    teff: *const f64,
    logg: *const f64,
    tau: *const f64,
    q: *mut f64,
    dqdtau: *mut f64,
    ierr: *mut c_int,
) {
    unsafe {
        boundary(ierr, [q, dqdtau], || {
            let h = grid()?.ttau(relation()?).hopf_q(arg(teff, "teff")?, arg(logg, "log_g")?, arg(tau, "tau")?)?;
            Ok(([h.value.q, h.value.dq_dtau], h.location))
        })
    }
}

/// HOPF_Q at N depths TAU(1..N) for one (TEFF, LOGG), into Q(1..N) and
/// DQDTAU(1..N): for building a whole atmosphere, the point is located once.
///
/// Fortran: `CALL HOPF_Q_VEC(TEFF, LOGG, N, TAU, Q, DQDTAU, IERR)`.
/// IERR as HOPF_Q, for the whole call: -1 if N < 0 or any TAU(K) is not a
/// finite number > 0 (TTAU_ERRMSG gives the first bad value); on IERR < 0
/// every Q(K) and DQDTAU(K) is NaN.
///
/// # Safety
/// `tau`, `q` and `dqdtau` must be valid for N doubles; other pointers as HOPF_Q.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn hopf_q_vec_(
    teff: *const f64,
    logg: *const f64,
    n: *const c_int,
    tau: *const f64,
    q: *mut f64,
    dqdtau: *mut f64,
    ierr: *mut c_int,
) {
    // SAFETY: n is null or valid (caller contract).
    let len = if n.is_null() { -1 } else { unsafe { *n } };
    let arrays = len > 0 && !tau.is_null() && !q.is_null() && !dqdtau.is_null();
    let (tau_s, q_s, dq_s): (&[f64], &mut [f64], &mut [f64]) = if arrays {
        // SAFETY: non-null arrays of len doubles (caller contract).
        unsafe {
            let len = len as usize;
            (std::slice::from_raw_parts(tau, len), std::slice::from_raw_parts_mut(q, len), std::slice::from_raw_parts_mut(dqdtau, len))
        }
    } else {
        (&[], &mut [], &mut [])
    };
    let code = status(guarded(|| {
        if !(arrays || len == 0) {
            let value = if n.is_null() { f64::NAN } else { len as f64 };
            return Err(Error::InvalidArgument { name: "n", value, expected: "n >= 0, and non-null arrays of length n" });
        }
        // SAFETY: as in `arg`.
        let (teff, logg) = unsafe { (arg(teff, "teff")?, arg(logg, "log_g")?) };
        grid()?.ttau(relation()?).hopf_q_many(teff, logg, tau_s, q_s, dq_s)
    }));
    if code < 0 {
        q_s.fill(f64::NAN);
        dq_s.fill(f64::NAN);
    }
    unsafe { set_ierr(ierr, code) }
}

/// Temperature T (K) and dT/dtau at Rosseland optical depth TAU from
/// T^4 = (3/4) TEFF^4 [TAU + q(TAU)].
///
/// Fortran: `CALL T_OF_TAU(TEFF, LOGG, TAU, T, DTDTAU, IERR)`. IERR as HOPF_Q.
///
/// # Safety
/// Every pointer must be null or point to a valid variable of its type.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn t_of_tau_(
    teff: *const f64,
    logg: *const f64,
    tau: *const f64,
    t: *mut f64,
    dtdtau: *mut f64,
    ierr: *mut c_int,
) {
    unsafe {
        boundary(ierr, [t, dtdtau], || {
            let r = grid()?.ttau(relation()?).t_of_tau(arg(teff, "teff")?, arg(logg, "log_g")?, arg(tau, "tau")?)?;
            Ok(([r.value.t, r.value.dt_dtau], r.location))
        })
    }
}

/// Rosseland optical depth TAU at which the T(tau) relation gives T (K).
///
/// Fortran: `CALL TAU_OF_T(TEFF, LOGG, T, TAU, IERR)`. IERR as HOPF_Q, and
/// -3 when T is at or below T(tau -> 0), the lowest temperature of the relation.
///
/// # Safety
/// Every pointer must be null or point to a valid variable of its type.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn tau_of_t_(teff: *const f64, logg: *const f64, t: *const f64, tau: *mut f64, ierr: *mut c_int) {
    unsafe {
        boundary(ierr, [tau], || {
            let r = grid()?.ttau(relation()?).tau_of_t(arg(teff, "teff")?, arg(logg, "log_g")?, arg(t, "t")?)?;
            Ok(([r.value], r.location))
        })
    }
}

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
#[unsafe(no_mangle)]
pub unsafe extern "C" fn ttau_init_(path: *const c_char, ierr: *mut c_int, path_len: size_t) {
    let code = ffi_panic_boundary!({ init(unsafe { fortran_str(path, path_len) }) });
    unsafe { set_ierr(ierr, code) }
}

/// TTAU_INIT with the length as an explicit argument, for `bind(C)`
/// interfaces (the Fortran module's `ttau_init` calls it) and C callers.
/// A C string may also be passed with its `strlen`.
///
/// # Safety
/// As `ttau_init_`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn ttau_init_c(path: *const c_char, path_len: size_t, ierr: *mut c_int) {
    unsafe { ttau_init_(path, ierr, path_len) }
}

/// The message of this thread's last non-zero IERR, blank-padded (or cut) to
/// the length of MSG; all blanks if there was none.
///
/// Fortran: `CALL TTAU_ERRMSG(MSG)` with MSG a CHARACTER*(*) (256 is enough
/// for every message but the longest file paths). `msg_len` is the hidden length.
///
/// # Safety
/// `msg` must be valid for `msg_len` bytes of writes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn ttau_errmsg_(msg: *mut c_char, msg_len: size_t) {
    let written = guarded(|| match last_error() {
        // SAFETY: msg is valid for msg_len bytes (caller contract).
        Some(e) => unsafe { write_fortran_str(msg, msg_len, &e) },
        None => unsafe { write_fortran_str(msg, msg_len, &"") },
    });
    if written.is_err() {
        // SAFETY: as above.
        unsafe { write_fortran_str(msg, msg_len, &"internal error in trampedach while formatting a message") };
    }
}

/// TTAU_ERRMSG with the length as an explicit argument, for `bind(C)`
/// interfaces and C callers. The result is blank-padded, not NUL-terminated.
///
/// # Safety
/// As `ttau_errmsg_`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn ttau_errmsg_c(msg: *mut c_char, msg_len: size_t) {
    unsafe { ttau_errmsg_(msg, msg_len) }
}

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
#[unsafe(no_mangle)]
pub unsafe extern "C" fn alpha_interp_d_(
    teff: *const f64,
    logg: *const f64,
    alpha: *mut f64,
    dadlnteff: *mut f64,
    dadlogg: *mut f64,
    ierr: *mut c_int,
) {
    unsafe {
        boundary(ierr, [alpha, dadlnteff, dadlogg], || {
            let a = grid()?.alpha_d(arg(teff, "teff")?, arg(logg, "log_g")?)?;
            Ok(([a.value.alpha, a.value.dalpha_dln_teff, a.value.dalpha_dlog_g], a.location))
        })
    }
}

/// T and its partial derivatives with respect to TAU, TEFF (K) and LOGG,
/// from the active T(tau) relation, like the T(tau) laws of CESAM-style codes.
///
/// Fortran: `CALL T_OF_TAU_D(TEFF, LOGG, TAU, T, DTDTAU, DTDTEFF, DTDLOGG, IERR)`.
/// IERR as T_OF_TAU.
///
/// # Safety
/// Every pointer must be null or point to a valid variable of its type.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn t_of_tau_d_(
    teff: *const f64,
    logg: *const f64,
    tau: *const f64,
    t: *mut f64,
    dtdtau: *mut f64,
    dtdteff: *mut f64,
    dtdlogg: *mut f64,
    ierr: *mut c_int,
) {
    unsafe {
        boundary(ierr, [t, dtdtau, dtdteff, dtdlogg], || {
            let r = grid()?.ttau(relation()?).t_of_tau_d(arg(teff, "teff")?, arg(logg, "log_g")?, arg(tau, "tau")?)?;
            let v = r.value;
            Ok(([v.t, v.dt_dtau, v.dt_dteff, v.dt_dlog_g], r.location))
        })
    }
}

/// Choose the T(tau) relation of HOPF_Q, HOPF_Q_VEC, T_OF_TAU, T_OF_TAU_D
/// and TAU_OF_T, before the first of them is called. NAME (case-insensitive,
/// trailing blanks ignored): grid (default), grid_solar, trampedach_solar,
/// eddington, krishna_swamy, val_c. Overrides TRAMPEDACH_TTAU.
///
/// Fortran: `CALL TTAU_SET_RELATION(NAME, IERR)`. IERR: 0 (also when that
/// relation is already in use), -1 unknown name (the message lists the valid
/// ones), -4 another relation is already in use.
///
/// # Safety
/// `name` must be valid for `name_len` bytes; `ierr` null or valid.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn ttau_set_relation_(name: *const c_char, ierr: *mut c_int, name_len: size_t) {
    let code = ffi_panic_boundary!({ set_relation(unsafe { fortran_str(name, name_len) }) });
    unsafe { set_ierr(ierr, code) }
}

/// TTAU_SET_RELATION with the length as an explicit argument, for `bind(C)`
/// interfaces and C callers.
///
/// # Safety
/// As `ttau_set_relation_`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn ttau_set_relation_c(name: *const c_char, name_len: size_t, ierr: *mut c_int) {
    unsafe { ttau_set_relation_(name, ierr, name_len) }
}

/// How many times this process has loaded the grid: 0 before the first
/// call, 1 after it, never more (the load is done once, whatever the number
/// of threads). A diagnostic for tests; it does not load anything.
///
/// Fortran: `CALL TTAU_LOAD_COUNT(N)`.
///
/// # Safety
/// `n` must be null or valid for a write.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn ttau_load_count_(n: *mut c_int) {
    if !n.is_null() {
        // SAFETY: non-null and valid (caller contract).
        unsafe { *n = LOADS.load(Ordering::SeqCst) };
    }
}

// Aliases. gfortran lowercases `CALL TAU_OF_T` to `tau_of_t_`; `tau_of_T_` is
// the literal spelling for C callers and `bind(C, name='tau_of_T_')`. The
// double-underscore names serve g77, f2c and `gfortran -fsecond-underscore`.

/// Alias of `tau_of_t_` (literal spelling of TAU_OF_T for C and `bind(C)`).
///
/// # Safety
/// As `tau_of_t_`.
#[unsafe(no_mangle)]
#[allow(non_snake_case)]
pub unsafe extern "C" fn tau_of_T_(teff: *const f64, logg: *const f64, t: *const f64, tau: *mut f64, ierr: *mut c_int) {
    unsafe { tau_of_t_(teff, logg, t, tau, ierr) }
}

/// Alias of `alpha_interp_` for `-fsecond-underscore` (g77, f2c).
///
/// # Safety
/// As `alpha_interp_`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn alpha_interp__(teff: *const f64, logg: *const f64, alpha: *mut f64, ierr: *mut c_int) {
    unsafe { alpha_interp_(teff, logg, alpha, ierr) }
}

/// Alias of `alpha_sigma_` for `-fsecond-underscore` (g77, f2c).
///
/// # Safety
/// As `alpha_sigma_`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn alpha_sigma__(teff: *const f64, logg: *const f64, sigma: *mut f64, ierr: *mut c_int) {
    unsafe { alpha_sigma_(teff, logg, sigma, ierr) }
}

/// Alias of `hopf_q_` for `-fsecond-underscore` (g77, f2c).
///
/// # Safety
/// As `hopf_q_`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn hopf_q__(
    teff: *const f64,
    logg: *const f64,
    tau: *const f64,
    q: *mut f64,
    dqdtau: *mut f64,
    ierr: *mut c_int,
) {
    unsafe { hopf_q_(teff, logg, tau, q, dqdtau, ierr) }
}

/// Alias of `hopf_q_vec_` for `-fsecond-underscore` (g77, f2c).
///
/// # Safety
/// As `hopf_q_vec_`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn hopf_q_vec__(
    teff: *const f64,
    logg: *const f64,
    n: *const c_int,
    tau: *const f64,
    q: *mut f64,
    dqdtau: *mut f64,
    ierr: *mut c_int,
) {
    unsafe { hopf_q_vec_(teff, logg, n, tau, q, dqdtau, ierr) }
}

/// Alias of `t_of_tau_` for `-fsecond-underscore` (g77, f2c).
///
/// # Safety
/// As `t_of_tau_`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn t_of_tau__(
    teff: *const f64,
    logg: *const f64,
    tau: *const f64,
    t: *mut f64,
    dtdtau: *mut f64,
    ierr: *mut c_int,
) {
    unsafe { t_of_tau_(teff, logg, tau, t, dtdtau, ierr) }
}

/// Alias of `tau_of_t_` for `-fsecond-underscore` (g77, f2c).
///
/// # Safety
/// As `tau_of_t_`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn tau_of_t__(teff: *const f64, logg: *const f64, t: *const f64, tau: *mut f64, ierr: *mut c_int) {
    unsafe { tau_of_t_(teff, logg, t, tau, ierr) }
}

/// Alias of `alpha_interp_d_` for `-fsecond-underscore` (g77, f2c).
///
/// # Safety
/// As `alpha_interp_d_`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn alpha_interp_d__(
    teff: *const f64,
    logg: *const f64,
    alpha: *mut f64,
    dadlnteff: *mut f64,
    dadlogg: *mut f64,
    ierr: *mut c_int,
) {
    unsafe { alpha_interp_d_(teff, logg, alpha, dadlnteff, dadlogg, ierr) }
}

/// Alias of `t_of_tau_d_` for `-fsecond-underscore` (g77, f2c).
///
/// # Safety
/// As `t_of_tau_d_`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn t_of_tau_d__(
    teff: *const f64,
    logg: *const f64,
    tau: *const f64,
    t: *mut f64,
    dtdtau: *mut f64,
    dtdteff: *mut f64,
    dtdlogg: *mut f64,
    ierr: *mut c_int,
) {
    unsafe { t_of_tau_d_(teff, logg, tau, t, dtdtau, dtdteff, dtdlogg, ierr) }
}

/// Alias of `ttau_set_relation_` for `-fsecond-underscore` (g77, f2c).
///
/// # Safety
/// As `ttau_set_relation_`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn ttau_set_relation__(name: *const c_char, ierr: *mut c_int, name_len: size_t) {
    unsafe { ttau_set_relation_(name, ierr, name_len) }
}

/// Alias of `ttau_init_` for `-fsecond-underscore` (g77, f2c).
///
/// # Safety
/// As `ttau_init_`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn ttau_init__(path: *const c_char, ierr: *mut c_int, path_len: size_t) {
    unsafe { ttau_init_(path, ierr, path_len) }
}

/// Alias of `ttau_errmsg_` for `-fsecond-underscore` (g77, f2c).
///
/// # Safety
/// As `ttau_errmsg_`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn ttau_errmsg__(msg: *mut c_char, msg_len: size_t) {
    unsafe { ttau_errmsg_(msg, msg_len) }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fortran_strings_are_trimmed_and_padded() {
        let s = b"abc   ";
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

    #[test]
    fn a_panic_becomes_internal_error_and_nan() {
        install_quiet_panic_hook();
        let mut out = 0.0f64;
        let mut ierr = 0;
        unsafe { boundary(&mut ierr, [&mut out as *mut f64], || -> Result<([f64; 1], Location), Error> { panic!("boom") }) };
        assert_eq!(ierr, crate::error::IERR_INTERNAL);
        assert!(out.is_nan());
        assert!(last_error().unwrap().to_string().contains("boom"));
    }
}
