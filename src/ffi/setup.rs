//! The exports that set the process up and report on it: the data source,
//! the triangulation and the relation, messages, the version.

use std::ffi::c_char;

use super::args::{code_of, fortran_str, put};
use super::boundary::{last_message, length_of, fill, panic_boundary, status_only, write_fortran_str};
use super::process::{LOADS, init, set_relation, set_triangulation};
use super::{FInt, VERSION_MAJOR, VERSION_MINOR, VERSION_PATCH};
use crate::error::{self, Error};

/// The version as text, NUL-terminated.
const VERSION_CSTR: &str = concat!(env!("CARGO_PKG_VERSION"), "\0");

/// A routine of one CHARACTER argument that sets something up.
///
/// # Safety
/// `p` must be valid for `len` bytes; `ierr` null or valid.
unsafe fn named(p: *const c_char, len: usize, ierr: *mut FInt, set: fn(&[u8]) -> Result<(), Error>) {
    // SAFETY: as the caller's contract.
    unsafe { status_only(ierr, || set(fortran_str(p, len))) }
}

export! {
    /// Choose the data source before any other call, and load it now: a
    /// file in the layout of `TtauFeH0.dat`, or `table1` for the compiled-in
    /// Table 1 of Paper II (alpha and sigma only; a file of that name is
    /// `./table1`). PATH is a Fortran CHARACTER*(*); trailing blanks are
    /// ignored. `path_len` is the hidden length Fortran passes. Without it,
    /// the embedded `TtauFeH0.dat` is used.
    ///
    /// Fortran: `CALL TTAU_INIT(PATH, IERR)`. IERR: 0 loaded (or already loaded
    /// from this same path), -1 blank path, -2 the file cannot be read or parsed
    /// (see TTAU_ERRMSG), -4 the grid was already loaded from another source.
    /// A load that failed loaded nothing: a later TTAU_INIT tries again (racing
    /// threads load once), and until then every routine returns the failure's -2.
    ///
    /// # Safety
    /// `path` must be valid for `path_len` bytes; `ierr` null or valid.
    aka [ttau_init__]
    fn ttau_init_(path: *const c_char, ierr: *mut FInt, path_len: usize) {
        // SAFETY: as the caller's contract.
        unsafe { named(path, path_len, ierr, init) }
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
        // SAFETY: as the caller's contract.
        unsafe { named(path, path_len, ierr, init) }
    }
}

export! {
    /// Choose the triangles of the grid before any other call: `routine`
    /// (the default: the topology of the routine distributed with the
    /// paper, as MESA-contrib's hydro_Ttau runs it) or `delaunay` (the
    /// Delaunay triangulation of (log10 Teff, log g)). Case-insensitive,
    /// trailing blanks ignored. Overrides TRAMPEDACH_TRIANGULATION.
    ///
    /// Fortran: `CALL TTAU_SET_TRIANGULATION(NAME, IERR)`. IERR: 0 (also
    /// when that one is already in use, and after a failed load, which it
    /// lets the next call try again), -1 unknown name, -4 the grid was
    /// already loaded with the other, or the other was chosen first.
    ///
    /// # Safety
    /// `name` must be valid for `name_len` bytes; `ierr` null or valid.
    aka [ttau_set_triangulation__]
    fn ttau_set_triangulation_(name: *const c_char, ierr: *mut FInt, name_len: usize) {
        // SAFETY: as the caller's contract.
        unsafe { named(name, name_len, ierr, set_triangulation) }
    }
}

export! {
    /// TTAU_SET_TRIANGULATION with the length as an explicit argument, for
    /// `bind(C)` interfaces and C callers.
    ///
    /// # Safety
    /// As `ttau_set_triangulation_`.
    aka [trampedach_set_triangulation]
    fn ttau_set_triangulation_c(name: *const c_char, name_len: usize, ierr: *mut FInt) {
        // SAFETY: as the caller's contract.
        unsafe { named(name, name_len, ierr, set_triangulation) }
    }
}

export! {
    /// Choose the T(tau) relation of HOPF_Q, HOPF_Q2, HOPF_Q_VEC, T_OF_TAU,
    /// T_OF_TAU_D, TAU_OF_T, TTAU_GRADR_FACTOR, TTAU_ATMOSPHERE and
    /// TTAU_PHOTOSPHERE, before the first of them is called. NAME
    /// (case-insensitive, trailing blanks ignored): grid (default),
    /// grid_solar, trampedach_solar, eddington, krishna_swamy, val_c.
    /// Overrides TRAMPEDACH_TTAU.
    ///
    /// Fortran: `CALL TTAU_SET_RELATION(NAME, IERR)`. IERR: 0 (also when that
    /// relation is already in use), -1 unknown name (the message lists the valid
    /// ones), -4 another relation is already in use. An invalid TRAMPEDACH_TTAU
    /// fixes nothing: this call may still choose.
    ///
    /// # Safety
    /// `name` must be valid for `name_len` bytes; `ierr` null or valid.
    aka [ttau_set_relation__]
    fn ttau_set_relation_(name: *const c_char, ierr: *mut FInt, name_len: usize) {
        // SAFETY: as the caller's contract.
        unsafe { named(name, name_len, ierr, set_relation) }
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
        // SAFETY: as the caller's contract.
        unsafe { named(name, name_len, ierr, set_relation) }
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
        panic_boundary(|| {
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
        panic_boundary(|| {
            let mut full = 0;
            last_message(&mut |text| {
                full = length_of(text);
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
        let len = panic_boundary(|| {
            let mut len = 0;
            last_message(&mut |text| len = length_of(text));
            len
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
        panic_boundary(|| {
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
        panic_boundary(|| error::ierr_meaning_nul(code_of(code)).as_ptr().cast())
    }
}

export! {
    /// How many grid loads this process has started: 0 before the first call,
    /// 1 after it (the load is done once, whatever the number of threads), one
    /// more for each TTAU_INIT that retried after a failed load. A diagnostic
    /// for tests; it does not load anything.
    ///
    /// Fortran: `CALL TTAU_LOAD_COUNT(N)`.
    ///
    /// # Safety
    /// `n` must be null or valid for a write.
    aka [ttau_load_count__, trampedach_load_count]
    fn ttau_load_count_(n: *mut FInt) {
        // SAFETY: null or valid (caller contract).
        unsafe { put(n, LOADS.load(std::sync::atomic::Ordering::SeqCst) as FInt) };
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
    /// The library's version as a static C string, e.g. "0.3.0" (the
    /// header's TRAMPEDACH_VERSION_STRING).
    ///
    /// # Safety
    /// None.
    aka []
    fn trampedach_version_string() -> *const c_char {
        VERSION_CSTR.as_ptr().cast()
    }
}
