//! Piecewise-cubic Hermite interpolation: Steffen's (1990, A&A 239, 443)
//! monotone node slopes, and the one cubic every interpolant here uses.
//!
//! Steffen's interpolant is C1, passes through every node, and has no extrema
//! other than at nodes (so it never overshoots the data). Here the abscissa
//! is x = log10 tau, common to every simulation of the grid.

/// Node slopes of Steffen's interpolant through (x[i], y[i]); `x` strictly
/// increasing: the whole row at once (the library's tables need only the
/// slopes around one interval; the tests compare the two).
#[cfg(test)]
pub(crate) fn slopes(x: &[f64], y: &[f64]) -> Vec<f64> {
    let n = x.len();
    debug_assert_eq!(n, y.len());
    if n < 3 {
        // One interval (or none): the straight line.
        let s = if n == 2 { (y[1] - y[0]) / (x[1] - x[0]) } else { 0.0 };
        return vec![s; n];
    }
    let h: Vec<f64> = x.windows(2).map(|w| w[1] - w[0]).collect();
    let s: Vec<f64> = (0..n - 1).map(|i| (y[i + 1] - y[i]) / h[i]).collect();
    let mut m = vec![0.0; n];
    for i in 1..n - 1 {
        let w = h[i] / (h[i - 1] + h[i]);
        m[i] = interior_slope(s[i - 1], s[i], (0.5 * w, 0.5 * (1.0 - w)));
    }
    m[0] = end_slope(s[0], s[1], h[0] / (h[0] + h[1]));
    m[n - 1] = end_slope(s[n - 2], s[n - 3], h[n - 2] / (h[n - 2] + h[n - 3]));
    m
}

// Steffen's slopes are piecewise linear in the data: at each node the rule
// picks one of a few linear candidates. Written as the weights (a, b) of
// the slope m = a s0 + b s1 on the slopes s0, s1 of the two intervals it
// depends on, the same pick applies to any quantity that moves with the
// data, such as the derivatives of q across the grid.

/// Steffen's slope at an interior node from the slopes of the intervals
/// before and after it, as MESA's `interp_pm` writes it:
/// m = (sign s_before + sign s_after) min(|s_before|, |s_after|, |p|/2),
/// p = w s_before + (1 - w) s_after, w = h_after/(h_before + h_after), with
/// Fortran's sign (the sign of +0 is +1). `half` is (w/2, (1 - w)/2), so
/// that |p|/2 is one dot product (halving is exact). Without a branch on
/// which candidate is the least: that is not predictable from call to call.
#[inline(always)]
pub(crate) fn interior_slope(s_before: f64, s_after: f64, half: (f64, f64)) -> f64 {
    let half_p = half.0 * s_before + half.1 * s_after;
    // The sum of the signs is 2, -2 or 0 (at a local extremum of the data).
    (1f64.copysign(s_before) + 1f64.copysign(s_after)) * least(least(s_before.abs(), s_after.abs()), half_p.abs())
}

/// The lesser of a and b by one comparison (one instruction, minsd: f64::min
/// also handles a NaN, which the tables never hold).
#[inline(always)]
fn least(a: f64, b: f64) -> f64 {
    if a < b { a } else { b }
}

/// Steffen's end slope from the end interval's slope and the next's,
/// r = h_end/(h_end + h_next): [`end`]'s rule, as a value.
#[inline(always)]
pub(crate) fn end_slope(s_end: f64, s_next: f64, r: f64) -> f64 {
    let p = s_end * (1.0 + r) - s_next * r;
    let limited = least(p.abs(), 2.0 * s_end.abs()).copysign(s_end);
    if p * s_end > 0.0 { limited } else { 0.0 }
}

/// Steffen's slope at an interior node, as weights on the slopes of the
/// interval before (`s_before`) and after (`s_after`) it: the parabola's
/// slope p = w s_before + (1 - w) s_after, w = h_after/(h_before + h_after),
/// limited as m = (sign s_before + sign s_after) min(|s_before|, |s_after|, |p|/2).
#[inline(always)]
pub(crate) fn interior(s_before: f64, s_after: f64, w: f64) -> (f64, f64) {
    // Opposite signs or a zero: a local extremum of the data, m = 0.
    if !(s_before * s_after > 0.0) {
        return (0.0, 0.0);
    }
    // Same signs: p has it too, and m is twice the smallest candidate.
    let (a, b, half_p) = (s_before.abs(), s_after.abs(), 0.5 * (w * s_before + (1.0 - w) * s_after).abs());
    if half_p <= a && half_p <= b {
        (w, 1.0 - w)
    } else if a <= b {
        (2.0, 0.0)
    } else {
        (0.0, 2.0)
    }
}

/// Steffen's one-sided end slope (his eqs. 26-27, MESA's `interp_pm`), as
/// weights on the slopes of the end interval (`s_end`) and the next
/// (`s_next`): the slope of the parabola through the three end points,
/// p = s_end (1 + r) - s_next r with r = h_end/(h_end + h_next), set to 0
/// when its sign is not s_end's and limited to 2 s_end.
#[inline(always)]
pub(crate) fn end(s_end: f64, s_next: f64, r: f64) -> (f64, f64) {
    let p = s_end * (1.0 + r) - s_next * r;
    if p * s_end <= 0.0 {
        (0.0, 0.0)
    } else if p.abs() > 2.0 * s_end.abs() {
        (2.0, 0.0)
    } else {
        (1.0 + r, -r)
    }
}

/// The cubic Hermite interpolant of one interval [x0, x0 + h] through
/// (y0, slope m0) and (y1, slope m1). The one cubic of the library: the
/// Hopf-function tables, their combination over three simulations, and the
/// tests all evaluate it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Cubic {
    pub x0: f64,
    pub h: f64,
    pub inv_h: f64,
    pub y0: f64,
    pub m0: f64,
    pub y1: f64,
    pub m1: f64,
}

impl Cubic {
    /// The cubic through (x0, y0, m0) and (x0 + h, y1, m1).
    #[cfg(test)]
    pub(crate) fn new(x0: f64, h: f64, (y0, m0): (f64, f64), (y1, m1): (f64, f64)) -> Cubic {
        Cubic { x0, h, inv_h: 1.0 / h, y0, m0, y1, m1 }
    }

    /// Power-basis coefficients in t = (x - x0)/h: y = y0 + t (c1 + t (c2 + t c3)).
    #[inline(always)]
    fn coefficients(&self) -> (f64, f64, f64) {
        let dy = self.y1 - self.y0;
        let (c1, hm1) = (self.h * self.m0, self.h * self.m1);
        (c1, 3.0 * dy - 2.0 * c1 - hm1, c1 + hm1 - 2.0 * dy)
    }

    /// (y, dy/dx) at x.
    #[inline(always)]
    pub(crate) fn eval(&self, x: f64) -> (f64, f64) {
        let t = (x - self.x0) * self.inv_h;
        let (c1, c2, c3) = self.coefficients();
        let y = self.y0 + t * (c1 + t * (c2 + t * c3));
        let dy = (c1 + t * (2.0 * c2 + 3.0 * t * c3)) * self.inv_h;
        (y, dy)
    }

    /// (y, dy/dx, d2y/dx2) at x.
    #[inline(always)]
    pub(crate) fn eval2(&self, x: f64) -> (f64, f64, f64) {
        let t = (x - self.x0) * self.inv_h;
        let (c1, c2, c3) = self.coefficients();
        let y = self.y0 + t * (c1 + t * (c2 + t * c3));
        let dy = (c1 + t * (2.0 * c2 + 3.0 * t * c3)) * self.inv_h;
        let d2y = (2.0 * c2 + 6.0 * t * c3) * self.inv_h * self.inv_h;
        (y, dy, d2y)
    }

    /// y alone at x.
    #[inline(always)]
    pub(crate) fn value(&self, x: f64) -> f64 {
        let t = (x - self.x0) * self.inv_h;
        let (c1, c2, c3) = self.coefficients();
        self.y0 + t * (c1 + t * (c2 + t * c3))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cubic(x: &[f64], y: &[f64], m: &[f64], i: usize) -> Cubic {
        Cubic::new(x[i], x[i + 1] - x[i], (y[i], m[i]), (y[i + 1], m[i + 1]))
    }

    fn eval(x: &[f64], y: &[f64], m: &[f64], xv: f64) -> (f64, f64) {
        let i = x.windows(2).position(|w| xv <= w[1]).unwrap();
        cubic(x, y, m, i).eval(xv)
    }

    #[test]
    fn exact_at_nodes_and_on_straight_lines() {
        let x: Vec<f64> = (0..8).map(|i| -1.0 + 0.3 * i as f64 + 0.01 * (i * i) as f64).collect();
        let y: Vec<f64> = x.iter().map(|v| 2.0 - 0.5 * v).collect();
        let m = slopes(&x, &y);
        for s in &m {
            assert!((s + 0.5).abs() < 1e-14, "slope {s} on a straight line");
        }
        for i in 0..x.len() - 1 {
            let c = cubic(&x, &y, &m, i);
            assert_eq!(c.eval(x[i]).0, y[i]);
            assert!((c.eval(x[i + 1]).0 - y[i + 1]).abs() <= 1e-15);
            let xm = 0.5 * (x[i] + x[i + 1]);
            assert!((eval(&x, &y, &m, xm).0 - (2.0 - 0.5 * xm)).abs() < 1e-14);
            assert!(c.eval2(xm).2.abs() < 1e-12, "a straight line has no curvature");
        }
    }

    #[test]
    fn reproduces_a_cubic_with_its_two_derivatives() {
        // p(x) = 1 - 2x + 0.5x^2 + 0.25x^3 on [0.3, 1.1], given its end values
        // and slopes, is the Hermite cubic itself.
        let p = |x: f64| (1.0 - 2.0 * x + 0.5 * x * x + 0.25 * x * x * x, -2.0 + x + 0.75 * x * x, 1.0 + 1.5 * x);
        let (a, b) = (0.3, 1.1);
        let c = Cubic::new(a, b - a, (p(a).0, p(a).1), (p(b).0, p(b).1));
        for k in 0..=20 {
            let x = a + (b - a) * k as f64 / 20.0;
            let (y, dy, d2y) = c.eval2(x);
            let (ey, edy, ed2y) = p(x);
            assert!((y - ey).abs() < 1e-14 && (dy - edy).abs() < 1e-13 && (d2y - ed2y).abs() < 1e-12, "x = {x}");
            assert_eq!(c.value(x), y);
            assert_eq!(c.eval(x), (y, dy));
        }
    }

    #[test]
    fn monotone_data_gives_monotone_interpolant_without_overshoot() {
        // A step: a natural cubic spline would overshoot on both sides.
        let x: Vec<f64> = (0..10).map(|i| i as f64).collect();
        let y = [0.0, 0.0, 0.0, 0.1, 0.9, 1.0, 1.0, 1.0, 1.0, 1.0];
        let m = slopes(&x, &y);
        let mut prev = f64::NEG_INFINITY;
        for k in 0..=900 {
            let xv = k as f64 * 0.01;
            let (v, d) = eval(&x, &y, &m, xv);
            assert!((0.0..=1.0).contains(&v), "overshoot {v} at {xv}");
            assert!(v >= prev - 1e-15 && d >= -1e-12, "not monotone at {xv}");
            prev = v;
        }
    }

    #[test]
    fn derivative_matches_finite_difference_and_is_continuous() {
        let x: Vec<f64> = (0..20).map(|i| -2.0 + 0.25 * i as f64).collect();
        let y: Vec<f64> = x.iter().map(|v| (1.3 * v).sin() + 0.1 * v * v).collect();
        let m = slopes(&x, &y);
        for k in 1..400 {
            let xv = -2.0 + k as f64 * 4.7 / 400.0;
            let e = 1e-6;
            let fd = (eval(&x, &y, &m, xv + e).0 - eval(&x, &y, &m, xv - e).0) / (2.0 * e);
            let d = eval(&x, &y, &m, xv).1;
            assert!((fd - d).abs() < 1e-7 * (1.0 + d.abs()), "at {xv}: {d} vs {fd}");
        }
        // C1: the derivative from the left and right of each interior node agree.
        for i in 1..x.len() - 1 {
            let dl = cubic(&x, &y, &m, i - 1).eval(x[i]).1;
            let dr = cubic(&x, &y, &m, i).eval(x[i]).1;
            assert!((dl - m[i]).abs() < 1e-12 && (dr - m[i]).abs() < 1e-12);
        }
    }

    /// The weights against Steffen's formulas as published (his eqs. 11,
    /// 26-27, as MESA's `interp_pm` writes them, with Fortran's sign(1, 0) = 1):
    /// m = (sign s0 + sign s1) min(|s0|, |s1|, |p|/2), and the end rule.
    #[test]
    fn the_weights_are_steffens_formulas() {
        let sign = |v: f64| if v >= 0.0 { 1.0 } else { -1.0 };
        let mut rng = crate::TestRng(0x5EFF_E1A5_1990_0443);
        let mut values = vec![0.0, 1.0, -1.0, 0.5, -2.0];
        values.extend((0..400).map(|_| 4.0 * rng.next() - 2.0));
        let mut checked = 0;
        for (k, &s0) in values.iter().enumerate() {
            for &s1 in values.iter().skip(k % 7).step_by(7) {
                for w in [0.3, 0.5, 0.8] {
                    let p = w * s0 + (1.0 - w) * s1;
                    let want = (sign(s0) + sign(s1)) * s0.abs().min(s1.abs()).min(0.5 * p.abs());
                    let (a, b) = interior(s0, s1, w);
                    assert!((a * s0 + b * s1 - want).abs() <= 1e-15 * (1.0 + want.abs()), "{s0} {s1} {w}");
                    assert!((interior_slope(s0, s1, (0.5 * w, 0.5 * (1.0 - w))) - want).abs() <= 1e-15 * (1.0 + want.abs()), "{s0} {s1} {w}");
                    let pe = s0 * (1.0 + w) - s1 * w;
                    let want = if pe * s0 <= 0.0 { 0.0 } else if pe.abs() > 2.0 * s0.abs() { 2.0 * s0 } else { pe };
                    let (a, b) = end(s0, s1, w);
                    assert!((a * s0 + b * s1 - want).abs() <= 1e-15 * (1.0 + want.abs()), "end {s0} {s1} {w}");
                    assert!((end_slope(s0, s1, w) - want).abs() <= 1e-15 * (1.0 + want.abs()), "end {s0} {s1} {w}");
                    checked += 1;
                }
            }
        }
        assert!(checked > 20_000, "{checked}");
    }
}
