//! Piecewise-cubic Hermite interpolation: Steffen's (1990, A&A 239, 443)
//! monotone node slopes, and the one cubic every interpolant here uses.
//!
//! Steffen's interpolant is C1, passes through every node, and has no extrema
//! other than at nodes (so it never overshoots the data). Here the abscissa
//! is x = log10 tau, common to every simulation of the grid.

/// Node slopes of Steffen's interpolant through (x[i], y[i]); `x` strictly increasing.
pub(crate) fn slopes(x: &[f64], y: &[f64]) -> Vec<f64> {
    let n = x.len();
    debug_assert_eq!(n, y.len());
    match n {
        0 => return Vec::new(),
        1 => return vec![0.0],
        2 => {
            let s = (y[1] - y[0]) / (x[1] - x[0]);
            return vec![s, s];
        }
        _ => {}
    }
    let h: Vec<f64> = x.windows(2).map(|w| w[1] - w[0]).collect();
    let s: Vec<f64> = (0..n - 1).map(|i| (y[i + 1] - y[i]) / h[i]).collect();
    let mut m = vec![0.0; n];
    for i in 1..n - 1 {
        let p = (s[i - 1] * h[i] + s[i] * h[i - 1]) / (h[i - 1] + h[i]);
        m[i] = (sign(s[i - 1]) + sign(s[i])) * s[i - 1].abs().min(s[i].abs()).min(0.5 * p.abs());
    }
    m[0] = end_slope(s[0], s[1], h[0], h[1]);
    m[n - 1] = end_slope(s[n - 2], s[n - 3], h[n - 2], h[n - 3]);
    m
}

/// Steffen's one-sided end slope (his eqs. 26-27), from the two end intervals:
/// `s0`, `h0` the outermost, `s1`, `h1` the next.
fn end_slope(s0: f64, s1: f64, h0: f64, h1: f64) -> f64 {
    let p = s0 * (1.0 + h0 / (h0 + h1)) - s1 * h0 / (h0 + h1);
    if p * s0 <= 0.0 {
        0.0
    } else if p.abs() > 2.0 * s0.abs() {
        2.0 * s0
    } else {
        p
    }
}

/// `sign` with sign(0) = 0, as Steffen's formula needs.
fn sign(v: f64) -> f64 {
    if v > 0.0 {
        1.0
    } else if v < 0.0 {
        -1.0
    } else {
        0.0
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

    /// Smallest value of dy/dx over the interval: dy/dx is a quadratic in
    /// t, so its minimum is at an end or at its vertex.
    pub(crate) fn min_slope(&self) -> f64 {
        let (c1, c2, c3) = self.coefficients();
        // h dy/dx = c1 + 2 c2 t + 3 c3 t^2
        let d = |t: f64| (c1 + t * (2.0 * c2 + 3.0 * t * c3)) * self.inv_h;
        let mut m = d(0.0).min(d(1.0));
        if c3 != 0.0 {
            let tv = -c2 / (3.0 * c3);
            if tv > 0.0 && tv < 1.0 {
                m = m.min(d(tv));
            }
        }
        m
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
        for i in 0..x.len() - 1 {
            assert!(cubic(&x, &y, &m, i).min_slope() >= -1e-15);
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

    #[test]
    fn min_slope_finds_interior_minimum() {
        // y = x^3 - x on [-1, 1] has slope 3x^2 - 1, minimum -1 at x = 0.
        let c = Cubic::new(-1.0, 2.0, (0.0, 2.0), (0.0, 2.0));
        assert!((c.min_slope() + 1.0).abs() < 1e-14);
    }
}
