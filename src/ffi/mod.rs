//! The C ABI, as Fortran 77 calls it: every argument by reference, names in
//! lower case with a trailing underscore, CHARACTER lengths passed hidden by
//! value after the explicit arguments.
//!
//! This module is the only home of `unsafe`, `#[no_mangle]`, raw pointers and
//! `catch_unwind`. Its rooms, each with one job:
//!
//! - `mod.rs` (here): the ABI's types and version, and `export!`, which
//!   writes every routine once with its aliases: the `-fsecond-underscore`
//!   (g77, f2c) name and the prefixed C name (`trampedach_hopf_q` for
//!   `hopf_q_`);
//! - `process.rs`: the process's one grid and one T(tau) relation;
//! - `boundary.rs`: the panic boundary, the writers of results and IERR,
//!   this thread's last message;
//! - `args.rs`: reading arguments, and the caller's opacity routine;
//! - `fast.rs`: the short paths of the routines called millions of times;
//! - `isa.rs`: those paths compiled for the processor (AVX2 or not);
//! - `alpha.rs`, `ttau.rs`, `atmosphere.rs`, `setup.rs`: the exports.
//!
//! Every export's body runs inside the panic boundary (`boundary.rs`):
//! no panic crosses into the caller, every negative IERR sets the real
//! outputs to NaN, and the thread's last non-zero IERR keeps its message for
//! `TTAU_ERRMSG`. The short paths of `fast.rs` hold no call that can unwind
//! where the compiler can see it, and are wrapped all the same.

use std::ffi::{c_int, c_void};


/// A Fortran default INTEGER as the library reads and writes it: a C `int`
/// (4 bytes), or 8 bytes in `libtrampedach_ilp64`, for codes compiled with
/// `-fdefault-integer-8` (the header calls it `trampedach_int`).
#[cfg(not(feature = "ilp64"))]
pub type FInt = c_int;
/// A Fortran default INTEGER: 8 bytes in this ILP64 build.
#[cfg(feature = "ilp64")]
pub type FInt = i64;

/// The caller's opacity routine for `TTAU_ATMOSPHERE` and the profile:
/// kappa (cm^2/g) at (ln P, ln T), with d ln kappa / d ln P at constant T and
/// d ln kappa / d ln T at constant P; a non-zero ierr refuses the state: the
/// start moves its iterate up, a step is tried shorter, and where neither
/// gets past it the integration stops (IERR = -6). `kdata` is the caller's
/// KDATA, passed back untouched. `TTAU_ATMOSPHERE_P` calls the same
/// signature for kappa and ierr alone: its `dlnkap_dlnp` and `dlnkap_dlnt`
/// point to scratch it never reads.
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
pub const VERSION_MINOR: c_int = 3;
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


#[macro_use]
mod isa;
mod alpha;
mod args;
mod atmosphere;
mod boundary;
mod fast;
mod process;
mod setup;
mod ttau;

pub use alpha::*;
pub use atmosphere::*;
pub use setup::*;
pub use ttau::*;
