//! Hopf functions q(tau) of the simulations, their interpolation in tau, and
//! the T(tau) relation T^4 = (3/4) Teff^4 [tau + q(tau)] with its inverse.
//!
//! Every simulation's q is tabulated on one log10 tau grid. At a point of the
//! (Teff, log g) plane q is the weighted sum of (at most) three simulations'
//! q at the same tau, each interpolated in x = log10 tau with Steffen's C1
//! monotone cubic. Beyond the table q is held at its end value.

use std::f64::consts::LN_10;

use crate::data::HopfColumns;
use crate::steffen::{self, Hermite};

/// q and its derivative at one depth.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hopf {
    /// Generalised Hopf function q(tau), dimensionless.
    pub q: f64,
    /// dq/dtau (tau the Rosseland optical depth, linear).
    pub dq_dtau: f64,
}

/// Tabulated q with Steffen slopes, node-major (`q[k * n + i]`).
#[derive(Clone, Debug)]
pub(crate) struct HopfTable {
    log_tau: Vec<f64>,
    tau: Vec<f64>,
    n: usize,
    q: Vec<f64>,
    /// dq/dx at the tabulated depths, x = log10 tau.
    dq_dx: Vec<f64>,
    /// tau + q(tau) increases with tau for every node, so it does for any
    /// convex combination of nodes and tau_of_t has exactly one root.
    monotone: bool,
}

/// Why a table was refused: (column, row) and what is wrong.
pub(crate) type TableProblem = (usize, usize, &'static str);

impl HopfTable {
    pub(crate) fn new(columns: &HopfColumns) -> Result<HopfTable, TableProblem> {
        let x = &columns.log_tau;
        let n = x.len();
        let tau: Vec<f64> = x.iter().map(|&v| 10f64.powf(v)).collect();
        let mut q = Vec::with_capacity(n * columns.q.len());
        let mut dq_dx = Vec::with_capacity(q.capacity());
        let mut monotone = true;
        for (k, col) in columns.q.iter().enumerate() {
            let m = steffen::slopes(x, col);
            // T^4 must be positive at every depth: q(tau -> 0) > 0, and
            // tau + q > 0 over each interval (Steffen's cubic stays between
            // its end values, so the smaller end bounds it).
            if col[0] <= 0.0 {
                return Err((k, 0, "q at the smallest tau must be > 0 (T(tau -> 0) would not be positive)"));
            }
            for i in 0..n - 1 {
                if tau[i] + col[i].min(col[i + 1]) <= 0.0 {
                    return Err((k, i + 1, "tau + q(tau) must stay > 0 (T^4 would not be positive)"));
                }
                let h = x[i + 1] - x[i];
                if tau[i] * LN_10 + steffen::min_slope(col[i], m[i], col[i + 1], m[i + 1], h) <= 0.0 {
                    monotone = false;
                }
            }
            q.extend_from_slice(col);
            dq_dx.extend_from_slice(&m);
        }
        Ok(HopfTable { log_tau: x.clone(), tau, n, q, dq_dx, monotone })
    }

    /// The tabulated log10 tau.
    pub(crate) fn log_tau(&self) -> &[f64] {
        &self.log_tau
    }

    /// Tabulated q of node k.
    pub(crate) fn column(&self, k: usize) -> &[f64] {
        &self.q[k * self.n..(k + 1) * self.n]
    }

    /// Weighted q at table row i.
    #[inline]
    fn q_row(&self, nodes: &[usize; 3], w: &[f64; 3], i: usize) -> f64 {
        (0..3).map(|k| w[k] * self.q[nodes[k] * self.n + i]).sum()
    }

    /// q and dq/dx at x in interval i (x[i] <= x <= x[i+1]).
    #[inline]
    fn in_interval(&self, nodes: &[usize; 3], w: &[f64; 3], i: usize, x: f64) -> (f64, f64) {
        let h = self.log_tau[i + 1] - self.log_tau[i];
        let basis = Hermite::new((x - self.log_tau[i]) / h, h);
        let mut q = 0.0;
        let mut d = 0.0;
        for k in 0..3 {
            let j = nodes[k] * self.n + i;
            let (qk, dk) = basis.eval(self.q[j], self.dq_dx[j], self.q[j + 1], self.dq_dx[j + 1]);
            q += w[k] * qk;
            d += w[k] * dk;
        }
        (q, d)
    }

    /// q and dq/dtau at tau > 0 for the weighted nodes.
    pub(crate) fn eval(&self, nodes: &[usize; 3], w: &[f64; 3], tau: f64) -> Hopf {
        let x = tau.log10();
        let last = self.n - 1;
        if !(x >= self.log_tau[0]) {
            return Hopf { q: self.q_row(nodes, w, 0), dq_dtau: 0.0 };
        }
        if x > self.log_tau[last] {
            return Hopf { q: self.q_row(nodes, w, last), dq_dtau: 0.0 };
        }
        // First row with log_tau > x, minus one: x in [x[i], x[i+1]].
        let i = (self.log_tau.partition_point(|&v| v <= x) - 1).min(last - 1);
        let (q, dq_dx) = self.in_interval(nodes, w, i, x);
        Hopf { q, dq_dtau: dq_dx / (tau * LN_10) }
    }

    /// The smallest tau > 0 at which tau + q(tau) = r, with r = (4/3)(T/Teff)^4.
    /// `Err(q0)` when there is none; q0 = q(tau -> 0).
    pub(crate) fn solve(&self, nodes: &[usize; 3], w: &[f64; 3], r: f64) -> Result<f64, f64> {
        let last = self.n - 1;
        let q0 = self.q_row(nodes, w, 0);
        // Above the table's first depth q is constant: tau = r - q0.
        if r > q0 && r - q0 < self.tau[0] {
            return Ok(r - q0);
        }
        let f = |i: usize| self.tau[i] + self.q_row(nodes, w, i);
        // Row i with f(i-1) < r <= f(i), or none.
        let row = if self.monotone {
            let i = partition(self.n, |i| f(i) < r);
            (i <= last).then_some(i)
        } else {
            (0..self.n).find(|&i| f(i) >= r && (i == 0 || f(i - 1) < r))
        };
        match row {
            Some(0) if f(0) == r => Ok(self.tau[0]),
            Some(0) => Err(q0),
            Some(i) if f(i) == r => Ok(self.tau[i]),
            Some(i) => Ok(self.newton(nodes, w, i - 1, r)),
            None => {
                let q_end = self.q_row(nodes, w, last);
                if r - q_end > self.tau[last] { Ok(r - q_end) } else { Err(q0) }
            }
        }
    }

    /// Bracketed Newton iteration in x = log10 tau on interval i, where
    /// g(x) = 10^x + q(x) - r changes sign from - to +.
    fn newton(&self, nodes: &[usize; 3], w: &[f64; 3], i: usize, r: f64) -> f64 {
        let (mut a, mut b) = (self.log_tau[i], self.log_tau[i + 1]);
        let (ga, gb) = (self.tau[i] + self.q_row(nodes, w, i) - r, self.tau[i + 1] + self.q_row(nodes, w, i + 1) - r);
        // Start from the secant through the bracket ends.
        let mut x = a + (b - a) * (-ga / (gb - ga));
        for _ in 0..100 {
            let (q, dq_dx) = self.in_interval(nodes, w, i, x);
            let tau = 10f64.powf(x);
            let g = tau + q - r;
            if g == 0.0 {
                break;
            }
            if g < 0.0 {
                a = x;
            } else {
                b = x;
            }
            let dg = tau * LN_10 + dq_dx;
            let mut next = x - g / dg;
            if !(next > a && next < b) {
                next = 0.5 * (a + b);
            }
            let step = (next - x).abs();
            x = next;
            // 4e-16 in x is 1e-15 relative in tau: at the resolution of f64.
            if step <= 4e-16 * x.abs().max(1.0) || b - a <= 4e-16 * x.abs().max(1.0) {
                break;
            }
        }
        10f64.powf(x)
    }
}

/// First i in 0..n for which `below(i)` is false, for `below` true then false.
fn partition(n: usize, below: impl Fn(usize) -> bool) -> usize {
    let (mut lo, mut hi) = (0, n);
    while lo < hi {
        let mid = (lo + hi) / 2;
        if below(mid) {
            lo = mid + 1;
        } else {
            hi = mid;
        }
    }
    lo
}

/// T and dT/dtau from the T(tau) relation.
#[inline]
pub(crate) fn temperature(teff: f64, tau: f64, h: Hopf) -> (f64, f64) {
    let s = tau + h.q;
    let t = teff * (0.75 * s).sqrt().sqrt();
    (t, 0.25 * t * (1.0 + h.dq_dtau) / s)
}
