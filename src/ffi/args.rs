//! Reading the caller's arguments: scalars and arrays by reference,
//! Fortran CHARACTER arguments, an IERR code, and the opacity routine.

use std::ffi::{c_char, c_void};

use super::{FInt, KapFn};
use crate::atmosphere::Opacity;
use crate::error::Error;

/// Write through an output pointer, if the caller passed one.
///
/// # Safety
/// `p` must be null or valid for a write.
#[inline(always)]
pub(super) unsafe fn put<T>(p: *mut T, v: T) {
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
pub(super) unsafe fn arg(p: *const f64, name: &'static str) -> Result<f64, Error> {
    if p.is_null() {
        return Err(Error::NullArgument { name, expected: "a variable holding the value" });
    }
    // SAFETY: non-null (checked) and valid for reads (caller contract).
    Ok(unsafe { *p })
}

/// The arguments (TEFF, LOGG) of a point.
///
/// # Safety
/// Both pointers must be null or valid for a read.
#[inline(always)]
pub(super) unsafe fn point(teff: *const f64, logg: *const f64) -> Result<(f64, f64), Error> {
    // SAFETY: null or valid (caller contract).
    unsafe { Ok((arg(teff, "teff")?, arg(logg, "log_g")?)) }
}

/// An array length N passed by reference: N >= 0, and every array non-null
/// when N > 0.
///
/// # Safety
/// `n` must be null or valid for a read.
pub(super) unsafe fn length(n: *const FInt, arrays: &[bool]) -> Result<usize, Error> {
    // SAFETY: null or valid (caller contract).
    let len = if n.is_null() { None } else { Some(unsafe { *n }) };
    match len {
        Some(0) => Ok(0),
        Some(len) if len > 0 && arrays.iter().all(|&ok| ok) && usize::try_from(len).is_ok() => Ok(len as usize),
        None => Err(Error::NullArgument { name: "n", expected: "a variable holding the number of points" }),
        Some(len) if len > 0 && !arrays.iter().all(|&ok| ok) => Err(Error::NullArgument { name: "an array", expected: "arrays of length n" }),
        Some(len) => Err(Error::InvalidArgument { name: "n", value: len as f64, expected: "n >= 0" }),
    }
}

/// `len` doubles at `p` to read, or none when `len` is 0.
///
/// # Safety
/// `p` must be valid for `len` reads when `len > 0`, not written meanwhile.
pub(super) unsafe fn input<'a>(p: *const f64, len: usize) -> &'a [f64] {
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
pub(super) unsafe fn output<'a, T>(p: *mut T, len: usize) -> &'a mut [T] {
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
pub(super) unsafe fn fortran_str<'a>(p: *const c_char, len: usize) -> &'a [u8] {
    if p.is_null() || len == 0 {
        return &[];
    }
    // SAFETY: valid for len bytes (caller contract).
    let bytes = unsafe { std::slice::from_raw_parts(p.cast::<u8>(), len) };
    let end = bytes.iter().rposition(|&b| b != b' ' && b != 0).map_or(0, |k| k + 1);
    &bytes[..end]
}

/// An IERR given by the caller as the code it is, or none if it does not fit.
#[allow(clippy::useless_conversion, clippy::unnecessary_fallible_conversions)] // FInt is i32 or i64
pub(super) fn code_of(v: FInt) -> i32 {
    i32::try_from(v).unwrap_or(i32::MIN)
}

/// The caller's KAP routine as a Rust closure: foreign code, called with
/// every argument by reference, never given anything to keep. A null KAP
/// is an invalid argument.
///
/// # Safety
/// `kap` must be null or callable with its signature, and `kdata` whatever it expects.
pub(super) unsafe fn opacity(kap: KapFn, kdata: *mut c_void) -> Result<impl FnMut(f64, f64) -> Result<Opacity, i64>, Error> {
    let kap = kap.ok_or(Error::NullArgument { name: "kap", expected: "an opacity routine" })?;
    Ok(move |lnp: f64, lnt: f64| {
        let (mut kappa, mut dp, mut dt, mut ierr) = (f64::NAN, f64::NAN, f64::NAN, 0 as FInt);
        // SAFETY: the caller vouches for kap and kdata; every pointer is to a live local.
        unsafe { kap(&lnp, &lnt, kdata, &mut kappa, &mut dp, &mut dt, &mut ierr) };
        // FInt is i64 in the ILP64 build, where the conversion does nothing.
        #[allow(clippy::useless_conversion)]
        let ierr = i64::from(ierr);
        if ierr != 0 { Err(ierr) } else { Ok(Opacity { kappa, dlnkap_dlnp: dp, dlnkap_dlnt: dt }) }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fortran_strings_are_trimmed() {
        let s = b"abc   ";
        // SAFETY (this test): the pointer is to a local buffer of the length given.
        assert_eq!(unsafe { fortran_str(s.as_ptr().cast(), s.len()) }, b"abc");
        let c = b"abc\0\0";
        assert_eq!(unsafe { fortran_str(c.as_ptr().cast(), c.len()) }, b"abc");
        assert_eq!(unsafe { fortran_str(std::ptr::null(), 5) }, b"");
    }
}
