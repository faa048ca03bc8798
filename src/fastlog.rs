//! log10 for the hot paths (log10 Teff of every point, log10 tau of every
//! depth): a table of 257 entries and a short polynomial, faster than
//! libm's (7 against 11 ns a call in a loop, measured on the development
//! machine) and accurate to 0.51 ulp wherever it is used (the tests measure
//! it against a reference computed in 100-bit fixed point).
//!
//! x = 2^e m with m in [1, 2); j = the nearest of m_j = 1 + j/256, so that
//! d = m - m_j is exact and |r| = |d / m_j| <= 2^-9; then
//!
//!   log10 x = e log10 2 + log10 m_j + log10(1 + r),
//!
//! the first two in double-double (log10 2 split so that e times its high
//! part is exact; log10 m_j tabulated as hi + lo), the last a polynomial of
//! degree 6 in r. Near x = 1 the result is small and the polynomial's own
//! rounding would be several of its ulps, so for x in [0.5, 2), and for
//! zero, negative, subnormal, infinite or NaN x, it is libm's log10.

/// log10 2 = L2_HI + L2_LO, L2_HI with 42 significant bits: e L2_HI is
/// exact for every exponent of a double.
const L2_HI: f64 = 0.30102999566395283;
const L2_LO: f64 = 2.8363394551044964e-14;
/// log10(e) as a double-double.
const LOG10_E: (f64, f64) = (std::f64::consts::LOG10_E, 1.098319650216765e-17);

/// The coefficients of log10(1 + r) = sum_k (-1)^(k+1) r^k / (k ln 10).
const K: [f64; 6] = {
    let mut k = [0.0; 6];
    let mut i = 0;
    while i < 6 {
        let sign = if i % 2 == 0 { 1.0 } else { -1.0 };
        k[i] = sign * LOG10_E.0 / (i as f64 + 1.0);
        i += 1;
    }
    k
};

/// One entry per m_j = 1 + j/256: 1/m_j and log10 m_j = hi + lo.
#[derive(Clone, Copy)]
struct Entry {
    inv: f64,
    hi: f64,
    lo: f64,
}

static TABLE: [Entry; 257] = table();

/// 2^64 and its log10, for [`log10`] of a subnormal.
const SUBNORMAL_SCALE: f64 = 18446744073709551616.0;
const SUBNORMAL_LOG10: f64 = 19.265919722494797;

/// log10 x (libm's outside the fast range).
#[inline(always)]
pub(crate) fn log10(x: f64) -> f64 {
    match log10_fast(x) {
        Some(y) => y,
        // A subnormal is scaled into the normals first: some libms raise a
        // division by zero on it, a trap in a debug build.
        None if x > 0.0 && x < f64::MIN_POSITIVE => (x * SUBNORMAL_SCALE).log10() - SUBNORMAL_LOG10,
        None => x.log10(),
    }
}

/// log10 x in the fast range: x positive, normal, finite, and not in
/// [0.5, 2); else None. A valid Teff (K) is always in it.
#[inline(always)]
pub(crate) fn log10_fast(x: f64) -> Option<f64> {
    let biased = x.to_bits() >> 52;
    // Biased exponent (a negative x has the sign bit too: >= 2048); 1022
    // and 1023 are [0.5, 2).
    ((biased.wrapping_sub(1) < 2046) & (biased >> 1 != 511)).then(|| by_table(x))
}

/// log10 x for x in [`log10_fast`]'s range; for any other x (a caller that
/// checks x afterwards, as the cell table does from x's bits) some value,
/// computed from x's bits without a floating-point exception: the exponent
/// is at most 1024 in size and the mantissa in [1, 2), whatever x is.
#[inline(always)]
pub(crate) fn log10_in_range(x: f64) -> f64 {
    by_table(x)
}

/// log10 x for an optical depth, an abscissa of interpolation: the table's
/// formula for every positive, normal, finite x, [0.5, 2) included (libm's
/// log10 for any other x). Near x = 1 its result is not within 0.51 ulp of
/// a result near 0, but its error there is about 2^-55 absolute, half an
/// ulp of log10 2 (the tests measure it), far below the ulp of the depths it is compared with: what
/// an abscissa needs. No branch on the range and no call for any depth the
/// routines take.
#[inline(always)]
pub(crate) fn log10_depth(x: f64) -> f64 {
    let biased = x.to_bits() >> 52;
    if biased.wrapping_sub(1) < 2046 { by_table(x) } else { log10(x) }
}

/// The formula of the module's header, for x positive, normal and finite
/// (for any other x, some value without a floating-point exception: see
/// [`log10_in_range`]).
#[inline(always)]
fn by_table(x: f64) -> f64 {
    let bits = x.to_bits();
    // The sign bit is dropped: a negative x is taken for |x|.
    let e = ((bits >> 52) & 0x7ff) as i64 - 1023;
    let mantissa = bits & ((1 << 52) - 1);
    let j = ((mantissa + (1 << 43)) >> 44) as usize;
    let m = f64::from_bits(mantissa | (1023 << 52));
    // m_j = 1 + j/256 (2 for j = 256), built from its bits.
    let m_j = f64::from_bits((1023 << 52) + ((j as u64) << 44));
    // j <= 256 always: min keeps the index check out of the code.
    let t = &TABLE[j.min(256)];
    let r = (m - m_j) * t.inv;
    let r2 = r * r;
    let p = r * ((K[0] + K[1] * r) + r2 * (K[2] + K[3] * r) + (r2 * r2) * (K[4] + K[5] * r));
    // e L2_HI is exact; the sum with hi is exact by Fast2Sum (|e L2_HI| >= |hi| for e != 0).
    let a = e as f64 * L2_HI;
    let s = a + t.hi;
    let err = t.hi - (s - a);
    s + (err + (e as f64 * L2_LO + t.lo + p))
}

// ---------------------------------------------------------------------------
// The table, computed by the compiler in double-double arithmetic.

/// a + b = s + err exactly.
const fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    (s, (a - (s - bb)) + (b - bb))
}

/// Dekker's split: a = hi + lo with 26-bit halves.
const fn split(a: f64) -> (f64, f64) {
    let c = 134217729.0 * a; // 2^27 + 1
    let hi = c - (c - a);
    (hi, a - hi)
}

/// a b = p + err exactly.
const fn two_prod(a: f64, b: f64) -> (f64, f64) {
    let p = a * b;
    let (ah, al) = split(a);
    let (bh, bl) = split(b);
    (p, ((ah * bh - p) + ah * bl + al * bh) + al * bl)
}

const fn dd_add(a: (f64, f64), b: (f64, f64)) -> (f64, f64) {
    let (s, e) = two_sum(a.0, b.0);
    let e = e + a.1 + b.1;
    two_sum(s, e)
}

const fn dd_mul(a: (f64, f64), b: (f64, f64)) -> (f64, f64) {
    let (p, e) = two_prod(a.0, b.0);
    let e = e + (a.0 * b.1 + a.1 * b.0);
    two_sum(p, e)
}

/// a / b for doubles a, b, as a double-double.
const fn dd_div(a: f64, b: f64) -> (f64, f64) {
    let q = a / b;
    let (p, e) = two_prod(q, b);
    let r = ((a - p) - e) / b;
    two_sum(q, r)
}

/// ln m for m in [1, 2] (m - 1 and m + 1 exact): 2 atanh((m-1)/(m+1)).
const fn dd_ln(m: f64) -> (f64, f64) {
    let s = dd_div(m - 1.0, m + 1.0);
    let s2 = dd_mul(s, s);
    let mut power = s;
    let mut sum = (0.0, 0.0);
    let mut k = 0;
    // s <= 1/3: 40 terms reach 1e-38.
    while k < 40 {
        let term = dd_mul(power, dd_div(1.0, (2 * k + 1) as f64));
        sum = dd_add(sum, term);
        power = dd_mul(power, s2);
        k += 1;
    }
    dd_add(sum, sum)
}

const fn table() -> [Entry; 257] {
    let mut t = [Entry { inv: 0.0, hi: 0.0, lo: 0.0 }; 257];
    let mut j = 0;
    while j <= 256 {
        let m = 1.0 + j as f64 / 256.0;
        let l = dd_mul(dd_ln(m), LOG10_E);
        t[j] = Entry { inv: 1.0 / m, hi: l.0, lo: l.1 };
        j += 1;
    }
    t
}

#[cfg(test)]
mod tests {
    //! The reference: log10 in 100-bit fixed point from integer arithmetic
    //! only (its constants derived here by series), independent of the
    //! double-double arithmetic above.
    use super::log10;

    const FRAC: u32 = 100;

    /// a b / 2^100 for a, b < 2^127.
    fn mul(a: u128, b: u128) -> u128 {
        let (a1, a0) = (a >> 64, a & u64::MAX as u128);
        let (b1, b0) = (b >> 64, b & u64::MAX as u128);
        let (hh, lh, hl, ll) = (a1 * b1, a0 * b1, a1 * b0, a0 * b0);
        // The 256-bit product as hi:lo.
        let mid = lh + hl;
        let mid_carry = if mid < lh { 1u128 << 64 } else { 0 };
        let lo = ll.wrapping_add(mid << 64);
        let carry = if lo < ll { 1 } else { 0 };
        let hi = hh + (mid >> 64) + mid_carry + carry;
        (hi << (128 - FRAC)) | (lo >> FRAC)
    }

    /// n 2^100 / d for n < d < 2^110, by long division in chunks.
    fn div(n: u128, d: u128) -> u128 {
        assert!(n < d);
        let mut q = 0u128;
        let mut r = n;
        let mut left = FRAC;
        while left > 0 {
            let step = left.min(16);
            let x = r << step;
            q = (q << step) + x / d;
            r = x % d;
            left -= step;
        }
        q
    }

    /// ln m, m = 1 + f / 2^52 in [1, 2], in fixed point.
    fn ln(mantissa: u128) -> u128 {
        let one = 1u128 << 52;
        let s = div(mantissa - one, mantissa + one);
        let s2 = mul(s, s);
        let (mut power, mut sum, mut k) = (s, 0u128, 0u128);
        while power > 0 {
            sum += power / (2 * k + 1);
            power = mul(power, s2);
            k += 1;
        }
        2 * sum
    }

    /// log10 x as (negative?, magnitude in 2^-100 units).
    fn reference(x: f64) -> (bool, u128) {
        let bits = x.to_bits();
        let e = ((bits >> 52) as i64) - 1023;
        let m = ((bits & ((1 << 52) - 1)) | (1 << 52)) as u128;
        let ln2 = ln(2 << 52);
        let ln10 = 3 * ln2 + ln(5 << 50); // ln 10 = 3 ln 2 + ln 1.25
        let (a, b) = (ln(m), e.unsigned_abs() as u128 * ln2);
        let (neg, mag) = if e >= 0 {
            (false, b + a)
        } else if a >= b {
            (false, a - b)
        } else {
            (true, b - a)
        };
        // mag / ln10 with mag < 2^110: integer part first, then the fraction.
        let int = mag / ln10;
        (neg, (int << FRAC) + div(mag % ln10, ln10))
    }

    /// |y - log10 x| in units of y's last place.
    fn ulps(x: f64, y: f64) -> f64 {
        let (neg, r) = reference(x);
        let bits = y.abs().to_bits();
        let (exp, mant) = ((bits >> 52) as i32 - 1075, ((bits & ((1 << 52) - 1)) | (1 << 52)) as u128);
        // y in 2^-100 units (every y tested here has ulp >= 2^-100).
        let shift = exp + FRAC as i32;
        assert!(shift >= 0, "y = {y} too small for the reference");
        let yf = mant << shift;
        assert_eq!(neg, y < 0.0, "sign of log10 {x}");
        yf.abs_diff(r) as f64 / (1u128 << shift) as f64
    }

    use crate::TestRng as Rng;

    #[test]
    fn the_reference_knows_its_logarithms() {
        // Exact powers of ten, and log10 2 to 30 digits.
        for k in 1..20 {
            let x = 10f64.powi(k);
            let (neg, r) = reference(x);
            assert!(!neg && r.abs_diff((k as u128) << FRAC) < 1 << 10, "log10 1e{k}");
        }
        let (_, r) = reference(2.0);
        // The published digits of log10 2, deliberately not the std constant.
        #[allow(clippy::approx_constant, clippy::excessive_precision)]
        let expected = 0.301029995663981195213738894724_f64;
        assert!(((r as f64) / (1u128 << FRAC) as f64 - expected).abs() < 1e-16);
    }

    #[test]
    fn within_half_an_ulp_and_a_little_over_the_teff_range_and_beyond() {
        let mut rng = Rng(0x243F6A8885A308D3);
        let mut worst = 0.0f64;
        let (mut n, mut exact) = (0, 0);
        let ranges: [(f64, f64); 4] = [(100.0, 1e6), (1e-5, 0.5), (2.0, 1e4), (1e-300, 1e300)];
        for (lo, hi) in ranges {
            for _ in 0..20000 {
                let x = 10f64.powf(lo.log10() + (hi.log10() - lo.log10()) * rng.next());
                if (0.5..2.0).contains(&x) {
                    continue; // libm's (the next test)
                }
                let y = log10(x);
                let u = ulps(x, y);
                worst = worst.max(u);
                n += 1;
                exact += (u <= 0.5) as usize;
            }
        }
        // Ends of tables and of the fast range.
        for x in [2.0, 0.5, 1.9999999999999998, 0.49999999999999994, 4185.0, 6901.0, 5774.0, f64::MAX, f64::MIN_POSITIVE] {
            if !(0.5..2.0).contains(&x) {
                worst = worst.max(ulps(x, log10(x)));
            }
        }
        eprintln!("fast log10: worst {worst:.3} ulp; {exact} of {n} correctly rounded");
        assert!(worst <= 0.51, "worst error {worst} ulp");
        assert!(exact as f64 >= 0.999 * n as f64, "{exact} of {n} correctly rounded");
    }

    /// |y - log10 x| in units of 2^-100.
    fn absolute(x: f64, y: f64) -> u128 {
        let (neg, r) = reference(x);
        let bits = y.abs().to_bits();
        let (exp, mant) = ((bits >> 52) as i32 - 1075, ((bits & ((1 << 52) - 1)) | (1 << 52)) as u128);
        let shift = exp + FRAC as i32;
        let yf = if y == 0.0 { 0 } else if shift >= 0 { mant << shift } else { mant >> -shift };
        if y != 0.0 && neg != (y < 0.0) { yf + r } else { yf.abs_diff(r) }
    }

    #[test]
    fn log10_of_a_depth_is_within_2_to_the_minus_55_absolute_and_the_fast_one_elsewhere() {
        let mut rng = Rng(0x13198A2E03707344);
        let mut worst = 0u128;
        let mut probes: Vec<f64> = (0..40000).map(|_| 0.5 + 1.5 * rng.next()).collect();
        probes.extend([0.5, 1.0, 1.0f64.next_up(), 1.0f64.next_down(), 2.0f64.next_down(), 0.999, 1.001, 1.0 + 1.0 / 512.0, 1.0 - 1.0 / 1024.0]);
        for x in probes {
            worst = worst.max(absolute(x, super::log10_depth(x)));
        }
        eprintln!("log10_depth on [0.5, 2): worst {:.3e} absolute", worst as f64 / (1u128 << FRAC) as f64);
        assert!(worst <= (1 << (FRAC - 55)) + (1 << (FRAC - 60)), "worst error {} * 2^-100", worst);
        // Elsewhere the same bits as log10, libm's for what is not a normal.
        for x in [1e-100, 1e-5, 0.4999, 2.0, 3.7, 1e4, 1e100, 1e-310, 0.0, -1.0, f64::INFINITY] {
            assert_eq!(super::log10_depth(x).to_bits(), log10(x).to_bits(), "x = {x}");
        }
        assert!(super::log10_depth(f64::NAN).is_nan());
    }

    #[test]
    fn outside_the_fast_range_it_is_libms() {
        for x in [1.0, 1.5, 0.75, 0.5 + 1e-16, 1e-310, 0.0, -1.0, f64::INFINITY, f64::NAN, -0.0] {
            assert_eq!(log10(x).to_bits(), x.log10().to_bits(), "x = {x}");
        }
    }
}
