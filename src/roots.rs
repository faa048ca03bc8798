//! Root finding shared by every T(tau) relation: a bracketed Newton
//! iteration that cannot leave its bracket, and a binary search; for the
//! grid's q(tau), the brackets of a root's depth by the bits of r, and the
//! root on one interval solved in log10 tau without a logarithm per step.

use std::f64::consts::LN_10;

use crate::hermite::Cubic;

/// The root of g in [a, b], where g(a) < 0 < g(b): Newton steps from
/// `start`, bisection whenever a step would leave the shrinking bracket,
/// to the resolution of a double. `g` returns (g, dg/dtau), or both times
/// the same positive factor.
pub(crate) fn safeguarded_newton(mut a: f64, mut b: f64, start: f64, g: impl Fn(f64) -> (f64, f64)) -> f64 {
    let mut tau = start;
    let (mut previous, mut newton_before) = (f64::INFINITY, false);
    for _ in 0..200 {
        let (value, slope) = g(tau);
        if value == 0.0 {
            break;
        }
        if value < 0.0 {
            a = tau;
        } else {
            b = tau;
        }
        let newton = tau - value / slope;
        let next = if newton > a && newton < b { newton } else { a + 0.5 * (b - a) };
        let step = (next - tau).abs();
        tau = next;
        if step <= 1e-15 * tau || b - a <= 1e-15 * tau {
            break;
        }
        // Two Newton steps in a row, converging quadratically (each the
        // square of the last, in ratio), predict the error after this one,
        // step (step / previous)^2: when that is below the resolution of a
        // double, one evaluation of g is saved.
        if next == newton && newton_before && step * step * step <= 1e-17 * tau * previous * previous {
            break;
        }
        (previous, newton_before) = (step, next == newton);
    }
    tau
}

/// First i in 0..n for which `below(i)` is false, for `below` true then false.
pub(crate) fn partition(n: usize, below: impl Fn(usize) -> bool) -> usize {
    let (mut lo, mut hi) = (0, n);
    while lo < hi {
        let mid = lo + (hi - lo) / 2;
        if below(mid) {
            lo = mid + 1;
        } else {
            hi = mid;
        }
    }
    lo
}

/// At most this many bins of r (4 KB).
const MAX_BRACKETS: usize = 1024;

/// For r between the envelope's ends, bins uniform in the bits of r (so
/// that finding one is a shift and a subtraction, as for the columns of the
/// cell table), each with the depths [a, b] between which the first depth
/// with tau + q >= r lies for any r of the bin and any row.
#[derive(Clone, Debug)]
pub(crate) struct Brackets {
    shift: u32,
    base: u64,
    /// r <= r_lo: depth 0; r > r_hi: none (past the table).
    r_lo: f64,
    r_hi: f64,
    bins: Vec<(u16, u16)>,
}

impl Brackets {
    pub(crate) fn new(lo: &[f64], hi: &[f64]) -> Option<Brackets> {
        let (r_lo, r_hi) = (*lo.first()?, *hi.last()?);
        if !(r_lo.is_normal() && r_hi.is_normal() && r_lo > 0.0 && r_hi > r_lo && lo.len() <= u16::MAX as usize) {
            return None;
        }
        let (b_lo, b_hi) = (r_lo.to_bits(), r_hi.to_bits());
        let shift = (30..63).find(|&s| ((b_hi >> s) - (b_lo >> s) + 1) as usize <= MAX_BRACKETS)?;
        let base = b_lo >> shift;
        let count = (b_hi >> shift) - base + 1;
        let bins = (0..count)
            .map(|k| {
                let (start, end) = (f64::from_bits((base + k) << shift), f64::from_bits((base + k + 1) << shift));
                (first_at_least(hi, start) as u16, first_at_least(lo, end) as u16)
            })
            .collect();
        Some(Brackets { shift, base, r_lo, r_hi, bins })
    }

    /// [a, b] holding the first depth with tau + q >= r, for any row.
    #[inline(always)]
    pub(crate) fn of(&self, r: f64, n: usize) -> Option<(usize, usize)> {
        if r <= self.r_lo {
            return Some((0, 0));
        }
        if r > self.r_hi {
            return Some((n, n));
        }
        let &(a, b) = self.bins.get(((r.to_bits() >> self.shift).wrapping_sub(self.base)) as usize)?;
        Some((a as usize, b as usize))
    }
}

/// The first i with a\[i\] >= r (a.len() if none), a increasing: a binary
/// search without a branch on the comparisons (they are not predictable
/// from call to call), and without a panic.
#[inline(always)]
pub(crate) fn first_at_least(a: &[f64], r: f64) -> usize {
    let (mut base, mut size) = (0usize, a.len());
    if size == 0 {
        return 0;
    }
    while size > 1 {
        let half = size / 2;
        let mid = base + half;
        base = if a.get(mid).is_some_and(|&x| x < r) { mid } else { base };
        size -= half;
    }
    base + a.get(base).is_some_and(|&x| x < r) as usize
}

/// The widest interval (c = h ln 10) [`root_in_s`] takes: |z| <= c/2 = 1/4
/// keeps its series' remainder below 2e-16.
const MAX_C: f64 = 0.5;

/// e^z for |z| <= 1/4, by its Taylor series to z^11 (remainder below
/// z^12/12! < 1.2e-16 relative): no libm call, no table. Evaluated by
/// Estrin's scheme (pairs, then pairs of pairs in z^2, z^4, z^8): a chain
/// of 5 dependent products and sums instead of Horner's 22, which is what
/// each Newton step of [`root_in_s`] waits for.
#[inline(always)]
fn exp_series(z: f64) -> f64 {
    const C: [f64; 12] = {
        let mut c = [1.0; 12];
        let mut k = 1;
        while k < 12 {
            c[k] = c[k - 1] / k as f64;
            k += 1;
        }
        c
    };
    let (z2, pair) = (z * z, |k: usize| C[k] + C[k + 1] * z);
    let (z4, quad) = (z2 * z2, |k: usize| pair(k) + pair(k + 2) * z2);
    (quad(0) + quad(4) * z4) + quad(8) * (z4 * z4)
}

/// The root of tau + q = r on an interval [a, b] of tau, with q the
/// interval's cubic, solved in s = (x - x0)/h in [0, 1] (x = log10 tau):
/// tau = tau_m e^(c (s - 1/2)) with tau_m = sqrt(a b) (tau at the middle in
/// x) and c = h ln 10, the exponential by its series, so that each Newton
/// step costs a polynomial and a division, no logarithm. Newton from the
/// secant, kept inside a shrinking bracket, to the resolution of a double.
/// None for an interval wider than [`MAX_C`], or when the steps do not
/// settle (then the caller iterates in tau).
#[inline]
pub(crate) fn root_in_s(q: &Cubic, a: f64, b: f64, r: f64) -> Option<f64> {
    let c = q.h * LN_10;
    if !(c <= MAX_C) {
        return None;
    }
    let tau_m = (a * b).sqrt();
    // q in s: y0 + s (d1 + s (d2 + s d3)), its derivative d1 + s (2 d2 + 3 s d3).
    let (d1, hm1, dy) = (q.m0 * q.h, q.m1 * q.h, q.y1 - q.y0);
    let (d2, d3) = (3.0 * dy - 2.0 * d1 - hm1, d1 + hm1 - 2.0 * dy);
    let (ga, gb) = (a + q.y0 - r, b + q.y1 - r);
    let (mut lo, mut hi) = (0.0f64, 1.0f64);
    let secant = (-ga / (gb - ga)).clamp(0.0, 1.0);
    // One Newton step from the secant on the Hermite cubic of g (its end
    // values ga, gb and slopes c a + d1, c b + hm1 in s: no exponential),
    // within 3e-6 tau of g (c^4 e^c / 384, c <= 1/2): the steps on g
    // itself then start where one of them would have brought the secant.
    // Kept only inside (0, 1) (the slope made 1 where it is not > 0: no
    // division by 0, taken on every path).
    let (sa, sb) = (c * a + d1, c * b + hm1);
    let big_d = gb - ga;
    let (e2, e3) = (3.0 * big_d - 2.0 * sa - sb, sa + sb - 2.0 * big_d);
    let s0 = secant;
    let value = ga + s0 * (sa + s0 * (e2 + s0 * e3));
    let slope = sa + s0 * (2.0 * e2 + 3.0 * s0 * e3);
    let guess = s0 - value / if slope > 0.0 { slope } else { 1.0 };
    let mut s = if guess > 0.0 && guess < 1.0 { guess } else { secant };
    let mut previous = f64::INFINITY;
    for _ in 0..16 {
        let tau = tau_m * exp_series(c * (s - 0.5));
        // Each by pairs (Estrin): a shorter chain than Horner's, beside the exponential.
        let s2 = s * s;
        let qv = (q.y0 + s * d1) + s2 * (d2 + s * d3);
        let dq = (d1 + s * (2.0 * d2)) + s2 * (3.0 * d3);
        let g = tau + qv - r;
        if g == 0.0 {
            return Some(tau);
        }
        if g < 0.0 {
            lo = s;
        } else {
            hi = s;
        }
        let newton = s - g / (c * tau + dq);
        let next = if newton > lo && newton < hi { newton } else { 0.5 * (lo + hi) };
        let step = (next - s).abs();
        // Converged, or (two Newton steps in a row converging
        // quadratically) predicted to be after this step: the error after
        // it is about step^3 / previous^2.
        let settled = next == newton && previous.is_finite() && step * step * step <= 1e-17 * previous * previous;
        if step <= 2e-16 || hi - lo <= 2e-16 || settled {
            // tau at the last s from tau at this one: e^(c d) to its
            // square, |c d| < 1.1e-6 on every exit (d <= 2.2e-6 when
            // settled, as step^3 <= 1e-17 with previous <= 1; c <= 1/2), so
            // the remainder (c d)^3/6 is below 3e-19.
            let z = c * (next - s);
            // (Clamped by comparisons: f64::clamp has a panic, for a > b.)
            let tau = tau + tau * (z * (1.0 + 0.5 * z));
            return Some(if tau < a { a } else if tau > b { b } else { tau });
        }
        s = next;
        previous = if next == newton { step } else { f64::INFINITY };
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn newton_finds_closed_form_roots_to_rounding() {
        // tau^3 = 2 on [0, 4]; and a root where Newton from the start would
        // leave the bracket (atan is flat far out).
        let r = safeguarded_newton(0.0, 4.0, 3.9, |t| (t * t * t - 2.0, 3.0 * t * t));
        assert!((r - 2f64.cbrt()).abs() <= 2e-15 * r, "{r}");
        let r = safeguarded_newton(-1.0, 30.0, 29.0, |t| ((t - 1.0).atan(), 1.0 / (1.0 + (t - 1.0) * (t - 1.0))));
        assert!((r - 1.0).abs() <= 1e-15, "{r}");
    }

    #[test]
    fn partition_is_the_first_false() {
        for n in 0..20 {
            for k in 0..=n {
                assert_eq!(partition(n, |i| i < k), k);
            }
        }
    }
}
