//! Steffen (1990, A&A 239, 443) monotonic piecewise-cubic Hermite interpolation.
//!
//! The interpolant is C1, passes through every node, and has no extrema other
//! than at nodes (so it never overshoots the data). Here the abscissa is
//! x = log10 tau, common to every simulation of the grid.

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

/// Cubic Hermite basis on one interval, at fraction `t` of its width `h`:
/// weights for (y0, m0, y1, m1) in the value, and in the derivative d/dx.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Hermite {
    pub value: [f64; 4],
    pub slope: [f64; 4],
}

impl Hermite {
    #[inline]
    pub(crate) fn new(t: f64, h: f64) -> Hermite {
        let t2 = t * t;
        let t3 = t2 * t;
        Hermite {
            value: [
                2.0 * t3 - 3.0 * t2 + 1.0,
                (t3 - 2.0 * t2 + t) * h,
                -2.0 * t3 + 3.0 * t2,
                (t3 - t2) * h,
            ],
            slope: [
                (6.0 * t2 - 6.0 * t) / h,
                3.0 * t2 - 4.0 * t + 1.0,
                (-6.0 * t2 + 6.0 * t) / h,
                3.0 * t2 - 2.0 * t,
            ],
        }
    }

    /// (y, dy/dx) of the cubic through (y0, m0) and (y1, m1).
    #[inline]
    pub(crate) fn eval(&self, y0: f64, m0: f64, y1: f64, m1: f64) -> (f64, f64) {
        let v = self.value;
        let s = self.slope;
        (
            v[0] * y0 + v[1] * m0 + v[2] * y1 + v[3] * m1,
            s[0] * y0 + s[1] * m0 + s[2] * y1 + s[3] * m1,
        )
    }
}

/// Smallest value of dy/dx of the Hermite cubic over one interval (the
/// derivative is a quadratic in t; its minimum is at an end or its vertex).
pub(crate) fn min_slope(y0: f64, m0: f64, y1: f64, m1: f64, h: f64) -> f64 {
    let d = |t: f64| Hermite::new(t, h).eval(y0, m0, y1, m1).1;
    // d(t) = a t^2 + b t + c; vertex at -b / (2a).
    let c = m0;
    let s = (y1 - y0) / h;
    let a = 3.0 * (m0 + m1 - 2.0 * s);
    let b = 6.0 * s - 4.0 * m0 - 2.0 * m1;
    let mut m = d(0.0).min(d(1.0));
    if a != 0.0 {
        let tv = -b / (2.0 * a);
        if tv > 0.0 && tv < 1.0 {
            m = m.min(a * tv * tv + b * tv + c);
        }
    }
    m
}

#[cfg(test)]
mod tests {
    use super::*;

    fn eval(x: &[f64], y: &[f64], m: &[f64], xv: f64) -> (f64, f64) {
        let i = x.windows(2).position(|w| xv <= w[1]).unwrap();
        let h = x[i + 1] - x[i];
        Hermite::new((xv - x[i]) / h, h).eval(y[i], m[i], y[i + 1], m[i + 1])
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
            let h = x[i + 1] - x[i];
            let (v0, _) = Hermite::new(0.0, h).eval(y[i], m[i], y[i + 1], m[i + 1]);
            let (v1, _) = Hermite::new(1.0, h).eval(y[i], m[i], y[i + 1], m[i + 1]);
            assert_eq!(v0, y[i]);
            assert!((v1 - y[i + 1]).abs() <= 1e-15);
            let xm = 0.5 * (x[i] + x[i + 1]);
            assert!((eval(&x, &y, &m, xm).0 - (2.0 - 0.5 * xm)).abs() < 1e-14);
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
            assert!(min_slope(y[i], m[i], y[i + 1], m[i + 1], 1.0) >= -1e-15);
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
            let hl = x[i] - x[i - 1];
            let hr = x[i + 1] - x[i];
            let dl = Hermite::new(1.0, hl).eval(y[i - 1], m[i - 1], y[i], m[i]).1;
            let dr = Hermite::new(0.0, hr).eval(y[i], m[i], y[i + 1], m[i + 1]).1;
            assert!((dl - m[i]).abs() < 1e-12 && (dr - m[i]).abs() < 1e-12);
        }
    }

    #[test]
    fn min_slope_finds_interior_minimum() {
        // y = x^3 - x on [-1, 1] has slope 3x^2 - 1, minimum -1 at x = 0.
        let (y0, m0, y1, m1) = (0.0, 2.0, 0.0, 2.0);
        assert!((min_slope(y0, m0, y1, m1, 2.0) + 1.0).abs() < 1e-14);
    }
}
