//! Hopf functions q(tau) of the simulations, their interpolation in tau, and
//! the T(tau) relation T^4 = (3/4) Teff^4 [tau + q(tau)] with its inverse.
//!
//! Every simulation's q is tabulated on one log10 tau grid. At a point of the
//! (Teff, log g) plane q is the weighted sum of (at most) three simulations'
//! q at the same tau, each interpolated in x = log10 tau with Steffen's C1
//! monotone cubic. Beyond the table q is held at its end value.

use std::f64::consts::LN_10;

use crate::data::HopfColumns;
use crate::hermite::{self, Cubic};

/// q and its derivative at one depth.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hopf {
    /// Generalised Hopf function q(tau), dimensionless.
    pub q: f64,
    /// dq/dtau (tau the Rosseland optical depth, linear).
    pub dq_dtau: f64,
}

/// q and its first two derivatives at one depth.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hopf2 {
    /// Generalised Hopf function q(tau), dimensionless.
    pub q: f64,
    /// dq/dtau.
    pub dq_dtau: f64,
    /// d2q/dtau2.
    pub d2q_dtau2: f64,
}

impl Hopf2 {
    /// From q and its derivatives in x = log10 tau at depth tau:
    /// dq/dtau = q_x / (tau ln 10), d2q/dtau2 = (q_xx - ln 10 q_x) / (tau ln 10)^2.
    #[inline]
    pub(crate) fn from_log10(tau: f64, q: f64, q_x: f64, q_xx: f64) -> Hopf2 {
        let s = tau * LN_10;
        Hopf2 { q, dq_dtau: q_x / s, d2q_dtau2: (q_xx - LN_10 * q_x) / (s * s) }
    }

    /// q and dq/dtau alone.
    pub fn first(self) -> Hopf {
        Hopf { q: self.q, dq_dtau: self.dq_dtau }
    }
}

/// Tabulated q with Steffen slopes, node-major: `qm[k * n + i]` is
/// (q, dq/dx) of node k at depth i, x = log10 tau, so that one interval of
/// one node is 32 contiguous bytes.
#[derive(Clone, Debug)]
pub(crate) struct HopfTable {
    log_tau: Vec<f64>,
    tau: Vec<f64>,
    n: usize,
    qm: Vec<[f64; 2]>,
    /// Node-major q alone, for `column`.
    q: Vec<f64>,
    /// 1 / (x[i+1] - x[i]).
    inv_h: Vec<f64>,
    /// ln tau of the tabulated depths.
    ln_tau: Vec<f64>,
    /// Node-major |jump| of d2q/dx2 at each tabulated depth (where the
    /// cubic is only C1); at the two ends |dq/dx| (q is held constant beyond).
    kinks: Vec<f64>,
    /// The interval of x, found by arithmetic on a uniform grid or not:
    /// bins no wider than the smallest interval, each with the interval at
    /// its start (None for a table that would need too many bins).
    index: Option<IntervalIndex>,
    /// tau + q(tau) increases with tau for every node, so it does for any
    /// convex combination of nodes and tau_of_t has exactly one root.
    monotone: bool,
}

/// Bins over the log10 tau range, each the width of the smallest interval
/// or less, holding the interval at the bin's start: the interval of any x
/// is that or the next one.
#[derive(Clone, Debug)]
struct IntervalIndex {
    x0: f64,
    inv_width: f64,
    first: Vec<u16>,
}

/// At most this many bins (8 KB): a table whose smallest interval is finer
/// than its range / MAX_BINS is searched instead.
const MAX_BINS: usize = 4096;

impl IntervalIndex {
    fn new(x: &[f64]) -> Option<IntervalIndex> {
        let n = x.len();
        let smallest = x.windows(2).map(|p| p[1] - p[0]).fold(f64::INFINITY, f64::min);
        let range = x[n - 1] - x[0];
        let bins = (range / smallest).ceil() as usize + 1;
        if !(bins <= MAX_BINS && n <= u16::MAX as usize) {
            return None;
        }
        let inv_width = bins as f64 / range;
        let first = (0..=bins)
            .map(|b| {
                let start = x[0] + b as f64 / inv_width;
                (x.partition_point(|&v| v <= start).max(1) - 1).min(n - 2) as u16
            })
            .collect();
        Some(IntervalIndex { x0: x[0], inv_width, first })
    }

    #[inline(always)]
    fn start(&self, x: f64) -> usize {
        // (0 for a bin past the end, which cannot happen: the callers' walk
        // from there is still right, and there is no panic on the fast path.)
        let b = ((x - self.x0) * self.inv_width) as usize;
        self.first.get(b).map_or(0, |&i| i as usize)
    }
}

/// Why a table was refused: (column, row) and what is wrong.
pub(crate) type TableProblem = (usize, usize, &'static str);

impl HopfTable {
    pub(crate) fn new(columns: &HopfColumns) -> Result<HopfTable, TableProblem> {
        let x = &columns.log_tau;
        let n = x.len();
        let tau: Vec<f64> = x.iter().map(|&v| 10f64.powf(v)).collect();
        let mut q = Vec::with_capacity(n * columns.q.len());
        let mut qm = Vec::with_capacity(q.capacity());
        let mut monotone = true;
        for (k, col) in columns.q.iter().enumerate() {
            let m = hermite::slopes(x, col);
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
                let c = Cubic::new(x[i], x[i + 1] - x[i], (col[i], m[i]), (col[i + 1], m[i + 1]));
                if tau[i] * LN_10 + c.min_slope() <= 0.0 {
                    monotone = false;
                }
            }
            q.extend_from_slice(col);
            qm.extend(col.iter().zip(&m).map(|(&a, &b)| [a, b]));
        }
        let index = IntervalIndex::new(x);
        let inv_h = x.windows(2).map(|p| 1.0 / (p[1] - p[0])).collect();
        let ln_tau = x.iter().map(|v| v * LN_10).collect();
        let mut kinks = Vec::with_capacity(qm.len());
        for col in qm.chunks(n) {
            let cubic = |i: usize| Cubic::new(x[i], x[i + 1] - x[i], (col[i][0], col[i][1]), (col[i + 1][0], col[i + 1][1]));
            for i in 0..n {
                kinks.push(if i == 0 || i == n - 1 {
                    col[i][1].abs()
                } else {
                    (cubic(i).eval2(x[i]).2 - cubic(i - 1).eval2(x[i]).2).abs()
                });
            }
        }
        Ok(HopfTable { log_tau: x.clone(), tau, n, qm, q, inv_h, ln_tau, kinks, index, monotone })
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
        match self.q_row_get(nodes, w, i) {
            Some(q) => q,
            None => panic!("depth {i} or a node is not in the q(tau) table"),
        }
    }

    /// [`HopfTable::q_row`] without a panic.
    #[inline(always)]
    fn q_row_get(&self, nodes: &[usize; 3], w: &[f64; 3], i: usize) -> Option<f64> {
        let q = |k: usize| self.qm.get(nodes[k] * self.n + i).map(|m| m[0]);
        Some(w[0] * q(0)? + w[1] * q(1)? + w[2] * q(2)?)
    }

    /// The weighted cubic on interval i: q is linear in the nodes' data, so
    /// the three nodes' end values and slopes are combined first.
    #[inline(always)]
    fn cubic(&self, nodes: &[usize; 3], w: &[f64; 3], i: usize) -> Cubic {
        match self.cubic_get(nodes, w, i) {
            Some(c) => c,
            None => panic!("interval {i} or a node is not in the q(tau) table"),
        }
    }

    /// [`HopfTable::cubic`], None for an interval or node not in the table
    /// (never, for the intervals and nodes the callers pass): the fast path
    /// has no panic to unwind from.
    #[inline(always)]
    fn cubic_get(&self, nodes: &[usize; 3], w: &[f64; 3], i: usize) -> Option<Cubic> {
        let mut c = [0.0; 4];
        for k in 0..3 {
            let j = nodes[k] * self.n + i;
            let ([q0, m0], [q1, m1]) = (*self.qm.get(j)?, *self.qm.get(j + 1)?);
            c[0] += w[k] * q0;
            c[1] += w[k] * m0;
            c[2] += w[k] * q1;
            c[3] += w[k] * m1;
        }
        let (x0, x1) = (*self.log_tau.get(i)?, *self.log_tau.get(i + 1)?);
        Some(Cubic { x0, h: x1 - x0, inv_h: *self.inv_h.get(i)?, y0: c[0], m0: c[1], y1: c[2], m1: c[3] })
    }

    /// The interval i with x[i] <= x < x[i+1] (the last, for x at the end),
    /// for x inside the table.
    #[inline(always)]
    fn interval(&self, x: f64) -> usize {
        let last = self.n - 2;
        let Some(index) = &self.index else {
            return (self.log_tau.partition_point(|&v| v <= x) - 1).min(last);
        };
        let mut i = index.start(x);
        // A bin holds at most one tabulated depth; rounding of the bin may
        // be off by one the other way. (get, not indexing, and no panic:
        // i + 1 <= last + 1 is always in the table.)
        while i < last && self.log_tau.get(i + 1).is_some_and(|&b| x >= b) {
            i += 1;
        }
        while i > 0 && self.log_tau.get(i).is_some_and(|&b| x < b) {
            i -= 1;
        }
        i
    }

    /// q and dq/dtau at tau > 0 for the weighted nodes.
    #[inline]
    pub(crate) fn eval(&self, nodes: &[usize; 3], w: &[f64; 3], tau: f64) -> Hopf {
        match self.eval_get(nodes, w, tau, log10(tau)) {
            Some(h) => h,
            None => panic!("a node is not in the q(tau) table"),
        }
    }

    /// [`HopfTable::eval`] at x = log10 tau, inline and without a panic,
    /// for the fast path (None for a node not in the table: never).
    #[inline(always)]
    pub(crate) fn eval_get(&self, nodes: &[usize; 3], w: &[f64; 3], tau: f64, x: f64) -> Option<Hopf> {
        let (first, last) = (*self.log_tau.first()?, *self.log_tau.last()?);
        if !(x >= first) || x > last {
            // Beyond the table q is held at its end value.
            let row = if x > last { self.n - 1 } else { 0 };
            return Some(Hopf { q: self.q_row_get(nodes, w, row)?, dq_dtau: 0.0 });
        }
        let (q, dq_dx) = self.cubic_get(nodes, w, self.interval(x))?.eval(x);
        Some(Hopf { q, dq_dtau: dq_dx / (tau * LN_10) })
    }

    /// q and its first two derivatives in tau, for the weighted nodes.
    /// Beyond the table both derivatives are 0; at a tabulated depth the
    /// second is that of the interval above it (q is only C1 there).
    pub(crate) fn eval2(&self, nodes: &[usize; 3], w: &[f64; 3], tau: f64) -> Hopf2 {
        let x = log10(tau);
        let last = self.n - 1;
        if !(x >= self.log_tau[0]) {
            return Hopf2 { q: self.q_row(nodes, w, 0), dq_dtau: 0.0, d2q_dtau2: 0.0 };
        }
        if x > self.log_tau[last] {
            return Hopf2 { q: self.q_row(nodes, w, last), dq_dtau: 0.0, d2q_dtau2: 0.0 };
        }
        let (q, q_x, q_xx) = self.cubic(nodes, w, self.interval(x)).eval2(x);
        Hopf2::from_log10(tau, q, q_x, q_xx)
    }

    /// q of each of three nodes at tau, unweighted (for gradients across the grid).
    #[inline]
    pub(crate) fn node_values(&self, nodes: &[usize; 3], tau: f64) -> [f64; 3] {
        let x = log10(tau);
        let last = self.n - 1;
        let row = if !(x >= self.log_tau[0]) {
            Some(0)
        } else if x > self.log_tau[last] {
            Some(last)
        } else {
            None
        };
        match row {
            Some(i) => nodes.map(|k| self.qm[k * self.n + i][0]),
            None => {
                // Each node's own cubic (not the weighted one with weights
                // (1, 0, 0): a third of the work, the same value).
                let i = self.interval(x);
                let (x0, h, inv_h) = (self.log_tau[i], self.log_tau[i + 1] - self.log_tau[i], self.inv_h[i]);
                nodes.map(|k| {
                    let ([y0, m0], [y1, m1]) = (self.qm[k * self.n + i], self.qm[k * self.n + i + 1]);
                    Cubic { x0, h, inv_h, y0, m0, y1, m1 }.value(x)
                })
            }
        }
    }

    /// The first tabulated depth with ln tau > s where q(tau) of the weighted
    /// nodes is not smooth enough for an integrator to step across: the two
    /// ends of the table (q is held beyond them: dq/dtau jumps), and the
    /// depths where d2q/dx2 jumps by more than `jump(tau, q)`.
    pub(crate) fn next_kink(&self, nodes: &[usize; 3], w: &[f64; 3], s: f64, jump: impl Fn(f64, f64) -> f64) -> f64 {
        let last = self.n - 1;
        let mut i = self.ln_tau.partition_point(|&v| v <= s);
        while i <= last {
            if i == 0 || i == last {
                return self.ln_tau[i];
            }
            let size: f64 = (0..3).map(|k| w[k].abs() * self.kinks[nodes[k] * self.n + i]).sum();
            if size > jump(self.tau[i], self.q_row(nodes, w, i)) {
                return self.ln_tau[i];
            }
            i += 1;
        }
        f64::INFINITY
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

    /// Bracketed Newton iteration for tau on interval i, where
    /// g(tau) = tau + q(tau) - r changes sign from - to +. In tau, g is
    /// nearly linear (deep, q constant) or concave (near the surface), so
    /// Newton from the secant converges in a few steps.
    fn newton(&self, nodes: &[usize; 3], w: &[f64; 3], i: usize, r: f64) -> f64 {
        let cubic = self.cubic(nodes, w, i);
        let (a, b) = (self.tau[i], self.tau[i + 1]);
        let (ga, gb) = (a + cubic.y0 - r, b + cubic.y1 - r);
        let start = a + (b - a) * (-ga / (gb - ga));
        safeguarded_newton(a, b, start, |tau| {
            // g and dg/dtau both times s = tau ln 10 > 0 (same sign, same
            // Newton step): one division per step instead of two.
            let (q, dq_dx) = cubic.eval(log10(tau));
            let s = tau * LN_10;
            ((tau + q - r) * s, s + dq_dx)
        })
    }
}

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

use crate::fastlog::log10;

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

#[cfg(test)]
mod tests {
    use super::*;

    fn table(x: Vec<f64>) -> HopfTable {
        let q = vec![x.iter().map(|v| 0.6 + 0.1 * v.tanh()).collect()];
        let lines = (0..x.len()).collect();
        HopfTable::new(&HopfColumns { log_tau: x, q, lines }).unwrap()
    }

    #[test]
    fn interval_by_arithmetic_equals_interval_by_search() {
        let uniform = table((-50..=30).map(|i| i as f64 / 10.0).collect());
        let irregular = table(vec![-5.0, -4.0, -2.5, -1.0, 0.0, 0.3, 2.0]);
        let mut too_fine: Vec<f64> = (-50..=30).map(|i| i as f64 / 10.0).collect();
        too_fine.insert(52, 0.1 + 1e-6);
        let too_fine = table(too_fine);
        assert!(uniform.index.is_some() && irregular.index.is_some() && too_fine.index.is_none());
        for t in [&uniform, &irregular, &too_fine] {
            let x = &t.log_tau;
            let mut probes: Vec<f64> = x.clone();
            probes.extend(x.iter().map(|v| v.next_up()).chain(x.iter().map(|v| v.next_down())));
            probes.extend((0..=8000).map(|k| -5.0 + k as f64 * 1e-3));
            for p in probes.into_iter().filter(|p| *p >= x[0] && *p <= x[x.len() - 1]) {
                let i = t.interval(p);
                let search = (x.partition_point(|&v| v <= p) - 1).min(x.len() - 2);
                assert_eq!(i, search, "x = {p}");
            }
        }
    }
}
