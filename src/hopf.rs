//! Hopf functions q(tau) of the simulations, and q at a located point.
//!
//! Every simulation's q is tabulated on one log10 tau grid x_0 < ... < x_n-1.
//! At a point of the (Teff, log g) plane the *row* of the point is q at
//! each tabulated depth, the weighted sum of (at most) three simulations'
//! q there; between depths q(x) is Steffen's monotone cubic of that row, as
//! the routine distributed with the paper builds it (MESA's `interp_pm`):
//! the slope at each depth from the row around it (`hermite.rs`). At x only
//! the row at the four depths around x is needed. Beyond the table q is
//! held at its end value, with zero derivatives.

use std::f64::consts::LN_10;

use crate::data::HopfColumns;
use crate::fastlog::log10_depth as log10;
use crate::hermite::{self, Cubic};
use crate::locate::{WeightGradient, Weights};
use crate::roots::{self, Brackets, first_at_least, root_in_s};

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
        Hopf2 { q, dq_dtau: q_x * per_tau(tau), d2q_dtau2: (q_xx - LN_10 * q_x) / (s * s) }
    }

    /// q and dq/dtau alone.
    pub fn first(self) -> Hopf {
        Hopf { q: self.q, dq_dtau: self.dq_dtau }
    }
}

/// dx/dtau = 1/(tau ln 10) for x = log10 tau: a derivative in x times it
/// is one in tau (every q of the library is converted so, on every path).
/// A product by a reciprocal computed beside the cubic, not a division
/// after it: the division is off the chain the caller waits for.
#[inline(always)]
pub(crate) fn per_tau(tau: f64) -> f64 {
    1.0 / (tau * LN_10)
}

/// q and its partial derivatives across the grid at one depth.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct QGrad {
    pub q: f64,
    /// dq / d log10 Teff at fixed tau and log g.
    pub dq_du: f64,
    /// dq / d log10 g at fixed tau and Teff.
    pub dq_dv: f64,
}

/// What Steffen's rule needs of interval i = [x_i, x_i+1], in one cache
/// line: its start, the inverse widths of it and of its neighbours (0 where
/// there is none: at the table's ends), and the parabolas' weights at its
/// two ends: inside the table (w/2, (1 - w)/2), w = h_after/(h_before +
/// h_after), for the slope's value (hermite::interior_slope); at the
/// table's first or last depth (r, 0), r = h_end/(h_end + h_next)
/// (hermite::end_slope).
#[derive(Clone, Copy, Debug)]
#[repr(align(64))]
struct Interval {
    x0: f64,
    inv_h: f64,
    inv_h_before: f64,
    inv_h_after: f64,
    at0: (f64, f64),
    at1: (f64, f64),
}

/// The end slopes of an interval's cubic as weights on the slopes of the
/// intervals before it, itself and after it: the picks of Steffen's rule,
/// which apply to anything that moves with the row.
#[derive(Clone, Copy, Debug)]
struct Picks {
    m0: [f64; 3],
    m1: [f64; 3],
}

impl Interval {
    /// Interval 0 (no interval before it).
    #[inline(always)]
    fn first(&self) -> bool {
        self.inv_h_before == 0.0
    }

    /// The last interval.
    #[inline(always)]
    fn last(&self) -> bool {
        self.inv_h_after == 0.0
    }

    /// The interval slopes of a row [q_i-1, q_i, q_i+1, q_i+2] (the ends
    /// repeated where the table ends).
    #[inline(always)]
    fn slopes(&self, r: &[f64; 4]) -> [f64; 3] {
        [(r[1] - r[0]) * self.inv_h_before, (r[2] - r[1]) * self.inv_h, (r[3] - r[2]) * self.inv_h_after]
    }

    /// Steffen's slopes at the interval's ends for interval slopes
    /// s = [before, this, after], as values; `(first, last)`: whether the
    /// interval is the table's first, its last (from its index: a test of
    /// an integer, cheaper than of inv_h_before or inv_h_after).
    #[inline(always)]
    fn end_slopes(&self, s: &[f64; 3], (first, last): (bool, bool)) -> (f64, f64) {
        let m0 = if !first {
            hermite::interior_slope(s[0], s[1], self.at0)
        } else if !last {
            hermite::end_slope(s[1], s[2], self.at0.0)
        } else {
            s[1]
        };
        let m1 = if !last {
            hermite::interior_slope(s[1], s[2], self.at1)
        } else if !first {
            hermite::end_slope(s[1], s[0], self.at1.0)
        } else {
            s[1]
        };
        (m0, m1)
    }

    /// The cubic of a row; x1 is the interval's end, `ends` as for
    /// [`Interval::end_slopes`].
    #[inline(always)]
    fn cubic(&self, r: &[f64; 4], x1: f64, ends: (bool, bool)) -> Cubic {
        let (m0, m1) = self.end_slopes(&self.slopes(r), ends);
        Cubic { x0: self.x0, h: x1 - self.x0, inv_h: self.inv_h, y0: r[1], m0, y1: r[2], m1 }
    }

    /// Steffen's picks for interval slopes s = [before, this, after].
    #[inline(always)]
    fn picks(&self, s: &[f64; 3]) -> Picks {
        // A table of two depths is one straight line.
        let line = [0.0, 1.0, 0.0];
        // Doubling is exact: w = 2 (w/2).
        let m0 = if !self.first() {
            let (a, b) = hermite::interior(s[0], s[1], 2.0 * self.at0.0);
            [a, b, 0.0]
        } else if !self.last() {
            let (a, b) = hermite::end(s[1], s[2], self.at0.0);
            [0.0, a, b]
        } else {
            line
        };
        let m1 = if !self.last() {
            let (a, b) = hermite::interior(s[1], s[2], 2.0 * self.at1.0);
            [0.0, a, b]
        } else if !self.first() {
            let (a, b) = hermite::end(s[1], s[0], self.at1.0);
            [b, a, 0.0]
        } else {
            line
        };
        Picks { m0, m1 }
    }

    /// The cubic of a row with given picks: how the cubic moves when the row
    /// moves by `r` and the picks stay.
    #[inline(always)]
    fn cubic_with(&self, r: &[f64; 4], x1: f64, p: &Picks) -> Cubic {
        let s = self.slopes(r);
        let dot = |c: &[f64; 3]| c[0] * s[0] + c[1] * s[1] + c[2] * s[2];
        Cubic { x0: self.x0, h: x1 - self.x0, inv_h: self.inv_h, y0: r[1], m0: dot(&p.m0), y1: r[2], m1: dot(&p.m1) }
    }
}

/// Tabulated q of every simulation, node-major with the end depths
/// repeated: `q[k * (n + 2) + 1 + i]` is node k at depth i, and the entries
/// before and after a column are its first and last depth again, so that
/// the four depths around any interval are four contiguous entries.
#[derive(Clone, Debug)]
pub(crate) struct HopfTable {
    log_tau: Vec<f64>,
    tau: Vec<f64>,
    /// ln tau of the tabulated depths.
    ln_tau: Vec<f64>,
    n: usize,
    q: Vec<f64>,
    intervals: Vec<Interval>,
    /// The interval of x, found by arithmetic on a uniform grid or not:
    /// bins no wider than the smallest interval, each with the interval at
    /// its start and that interval's ends (None for a table that would need too many bins).
    index: Option<IntervalIndex>,
    /// tau + q increases from depth to depth for every node, so it does for
    /// any row: a binary search finds the interval of a root.
    monotone: bool,
    /// Per depth, the least and the greatest tau + q over the nodes, a
    /// little widened: every row (a convex combination of nodes) lies
    /// between them, so they bracket a root's depth before the row is
    /// known (both increase with depth when `monotone`).
    envelope: (Vec<f64>, Vec<f64>),
    /// The envelope's brackets by the bits of r (None: not monotone, or a
    /// range of r too wide to bin).
    brackets: Option<Brackets>,
}

/// The envelope's widening, relative: far above the rounding of a row.
const ENVELOPE_MARGIN: f64 = 1e-12;

/// Bins over the log10 tau range, each the width of the smallest interval
/// or less, holding the interval i at the bin's start and its ends: the
/// interval of any x of the bin is i, or i + 1 (a bin holds at most one
/// tabulated depth), or, for an x rounded into the next bin, i - 1.
#[derive(Clone, Debug)]
struct IntervalIndex {
    x0: f64,
    inv_width: f64,
    bins: Vec<Bin>,
}

/// One bin: its interval i and the ends x_i and x_i+1 (-inf for the first
/// interval, +inf for the last: no interval before or after them), so that
/// the interval of x is found from this one record, without a branch.
#[derive(Clone, Copy, Debug)]
#[repr(align(32))]
struct Bin {
    lo: f64,
    hi: f64,
    i: usize,
}

/// At most this many bins (128 KB): a table whose smallest interval is finer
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
        // One more bin than needed: a y rounded up at the end of the range.
        let bins = (0..=bins + 1)
            .map(|b| {
                let start = x[0] + b as f64 / inv_width;
                let i = (x.partition_point(|&v| v <= start).max(1) - 1).min(n - 2);
                let lo = if i == 0 { f64::NEG_INFINITY } else { x[i] };
                let hi = if i == n - 2 { f64::INFINITY } else { x[i + 1] };
                Bin { lo, hi, i }
            })
            .collect();
        Some(IntervalIndex { x0: x[0], inv_width, bins })
    }

    /// The interval of x inside the table (x[0] <= x <= x[n-1]); None for a
    /// bin past the end, which cannot happen (and no panic on the fast path).
    #[inline(always)]
    fn interval(&self, x: f64) -> Option<usize> {
        // The nearest bin start (the bits of y + 2^52 for 0 <= y < 2^32,
        // a rounding to the nearest integer): for an x in the upper half of
        // a bin, the next bin, whose interval is x's or the one after it.
        let y = (x - self.x0) * self.inv_width;
        let b = ((y + 4503599627370496.0).to_bits() & 0xFFFF_FFFF) as usize;
        let bin = self.bins.get(b)?;
        // Both comparisons, no branch: they are not predictable from call
        // to call. (x >= hi and x < lo cannot both hold: lo < hi.)
        Some(bin.i + (x >= bin.hi) as usize - (x < bin.lo) as usize)
    }
}

/// Why a table was refused: (column, row) and what is wrong.
pub(crate) type TableProblem = (usize, usize, &'static str);

impl HopfTable {
    pub(crate) fn new(columns: &HopfColumns) -> Result<HopfTable, TableProblem> {
        let x = &columns.log_tau;
        let n = x.len();
        let tau: Vec<f64> = x.iter().map(|&v| 10f64.powf(v)).collect();
        let mut monotone = true;
        for (k, col) in columns.q.iter().enumerate() {
            // T^4 must be positive at every depth: q(tau -> 0) > 0, and
            // tau + q > 0 over each interval (Steffen's cubic stays between
            // its end values, so the smaller end bounds it; a row is a
            // convex combination of columns, so this holds for every row).
            if col[0] <= 0.0 {
                return Err((k, 0, "q at the smallest tau must be > 0 (T(tau -> 0) would not be positive)"));
            }
            for i in 0..n - 1 {
                if tau[i] + col[i].min(col[i + 1]) <= 0.0 {
                    return Err((k, i + 1, "tau + q(tau) must stay > 0 (T^4 would not be positive)"));
                }
                monotone &= tau[i] + col[i] < tau[i + 1] + col[i + 1];
            }
        }
        let h: Vec<f64> = x.windows(2).map(|p| p[1] - p[0]).collect();
        let inv = |i: Option<usize>| i.and_then(|i| h.get(i)).map_or(0.0, |&h| 1.0 / h);
        let intervals = (0..n - 1)
            .map(|i| {
                let (first, last) = (i == 0, i == n - 1 - 1);
                // The rule at depth j: interior (w/2, (1 - w)/2) with
                // w = h_j/(h_j-1 + h_j); at depth 0 (r, 0) with
                // r = h_0/(h_0 + h_1), at depth n-1 r = h_n-2/(h_n-2 + h_n-3).
                let half = |w: f64| (0.5 * w, 0.5 * (1.0 - w));
                let at0 = if !first { half(h[i] / (h[i - 1] + h[i])) } else if !last { (h[0] / (h[0] + h[1]), 0.0) } else { (0.0, 0.0) };
                let at1 = if !last { half(h[i + 1] / (h[i] + h[i + 1])) } else if !first { (h[n - 2] / (h[n - 2] + h[n - 3]), 0.0) } else { (0.0, 0.0) };
                Interval { x0: x[i], inv_h: 1.0 / h[i], inv_h_before: inv(i.checked_sub(1)), inv_h_after: inv((i + 1 < n - 1).then_some(i + 1)), at0, at1 }
            })
            .collect();
        let padded = columns.q.iter().flat_map(|c| std::iter::once(c[0]).chain(c.iter().copied()).chain(std::iter::once(c[n - 1]))).collect();
        let tau_at = &tau;
        let f = |i: usize| columns.q.iter().map(move |c| tau_at[i] + c[i]);
        let envelope: (Vec<f64>, Vec<f64>) = (
            (0..n).map(|i| f(i).fold(f64::INFINITY, f64::min) * (1.0 - ENVELOPE_MARGIN)).collect(),
            (0..n).map(|i| f(i).fold(f64::NEG_INFINITY, f64::max) * (1.0 + ENVELOPE_MARGIN)).collect(),
        );
        Ok(HopfTable {
            log_tau: x.clone(),
            ln_tau: x.iter().map(|v| v * LN_10).collect(),
            tau,
            n,
            q: padded,
            intervals,
            index: IntervalIndex::new(x),
            brackets: if monotone { Brackets::new(&envelope.0, &envelope.1) } else { None },
            monotone,
            envelope,
        })
    }

    /// The tabulated log10 tau.
    pub(crate) fn log_tau(&self) -> &[f64] {
        &self.log_tau
    }

    /// Tabulated q of node k.
    pub(crate) fn column(&self, k: usize) -> &[f64] {
        &self.q[k * (self.n + 2) + 1..][..self.n]
    }

    /// The interval i with x[i] <= x < x[i+1] (the last, for x at the end),
    /// for x inside the table.
    #[inline(always)]
    fn interval(&self, x: f64) -> usize {
        let last = self.n - 2;
        match self.index.as_ref().and_then(|index| index.interval(x)) {
            Some(i) => i,
            None => (self.log_tau.partition_point(|&v| v <= x).max(1) - 1).min(last),
        }
    }

    /// `weights` of `nodes` summed at the depths i-1..=i+2 (clamped to the
    /// table: the ends repeated), or None for a node or depth not in the
    /// table (never, for what the callers pass: the fast path has no panic).
    #[inline(always)]
    fn rows(&self, nodes: &[usize; 3], weights: &[f64; 3], i: usize) -> Option<[f64; 4]> {
        let mut r = [0.0; 4];
        for k in 0..3 {
            // Padded depth i is depth i - 1: the four from there.
            let c: &[f64; 4] = self.q.get(nodes[k] * (self.n + 2) + i..)?.first_chunk()?;
            for j in 0..4 {
                r[j] += weights[k] * c[j];
            }
        }
        Some(r)
    }

    /// One depth of a row.
    #[inline(always)]
    fn row(&self, nodes: &[usize; 3], weights: &[f64; 3], i: usize) -> Option<f64> {
        let q = |k: usize| self.q.get(nodes[k] * (self.n + 2) + 1 + i).copied();
        Some(weights[0] * q(0)? + weights[1] * q(1)? + weights[2] * q(2)?)
    }

    /// The cubic of interval i of a row.
    #[inline(always)]
    fn cubic(&self, nodes: &[usize; 3], weights: &[f64; 3], i: usize) -> Option<Cubic> {
        Some(self.intervals.get(i)?.cubic(&self.rows(nodes, weights, i)?, *self.log_tau.get(i + 1)?, self.ends(i)))
    }

    /// Whether interval i is the first, the last.
    #[inline(always)]
    fn ends(&self, i: usize) -> (bool, bool) {
        (i == 0, i + 2 >= self.n)
    }
}

/// Which end of the table x is beyond, if any: q is held there.
enum Beyond {
    Top,
    Bottom,
}

/// q(tau) at one located point: the table and the point's weights.
#[derive(Clone, Copy, Debug)]
pub(crate) struct HopfAt<'a> {
    table: &'a HopfTable,
    nodes: [usize; 3],
    w: [f64; 3],
}

impl<'a> HopfAt<'a> {
    /// q at the point of `w`.
    #[inline(always)]
    pub(crate) fn new(table: &'a HopfTable, w: &Weights) -> HopfAt<'a> {
        HopfAt { table, nodes: w.nodes, w: w.w }
    }

    /// q of node k alone.
    pub(crate) fn node(table: &'a HopfTable, k: usize) -> HopfAt<'a> {
        HopfAt { table, nodes: [k; 3], w: [1.0, 0.0, 0.0] }
    }

    #[inline(always)]
    fn beyond(&self, x: f64) -> Option<Beyond> {
        let t = self.table;
        if !(x >= t.log_tau[0]) {
            Some(Beyond::Top)
        } else if x > t.log_tau[t.n - 1] {
            Some(Beyond::Bottom)
        } else {
            None
        }
    }

    fn end_row(&self, b: Beyond) -> usize {
        match b {
            Beyond::Top => 0,
            Beyond::Bottom => self.table.n - 1,
        }
    }

    /// q and dq/dtau at tau > 0.
    #[inline]
    pub(crate) fn eval(&self, tau: f64) -> Hopf {
        match self.eval_x(tau, log10(tau)) {
            Some(h) => h,
            None => panic!("a node is not in the q(tau) table"),
        }
    }

    /// [`HopfAt::eval`] at x = log10 tau, inline and without a panic, for
    /// the fast path (None for a node not in the table: never).
    #[inline(always)]
    pub(crate) fn eval_x(&self, tau: f64, x: f64) -> Option<Hopf> {
        let t = self.table;
        let (first, last) = (*t.log_tau.first()?, *t.log_tau.last()?);
        // Beyond the table q is held at the end depth's row, taken from the
        // rows of an interval next to the end (1 above the top, whose
        // depths are 0..=3; n-3 below the bottom, depths n-4..=n-1: the ends
        // repeated where the table is shorter), whose cubic is evaluated
        // too and its value thrown away: no branch on where x is (it is not
        // predictable from call to call), and the end intervals' rules are
        // taken only for an x inside them.
        let (top, bottom) = (!(x >= first), x > last);
        // (Two selects each, not a chain: a chain becomes a branch.)
        let xc = if x < first { first } else { x };
        let xc = if xc > last { last } else { xc };
        // interval(first) = 0 and interval(last) = n - 2, moved by one
        // inwards where there is an interval there (n > 2); by arithmetic.
        let inwards = t.n > 2;
        let i = t.interval(xc) + (top & inwards) as usize - (bottom & inwards) as usize;
        let r = t.rows(&self.nodes, &self.w, i)?;
        let (q, dq_dx) = t.intervals.get(i)?.cubic(&r, *t.log_tau.get(i + 1)?, t.ends(i)).eval(xc);
        // Blended by factors 0 and 1 read from a table, not selected: the
        // compiler makes a select of doubles on a bool (or a lookup in a
        // table it can see through) a branch; the index is opaque to it.
        // Exact: q, the rows and dq/dx are finite (x was clamped), a + 0 =
        // a, and + 0.0 makes a -0 of dq/dx times 0 a +0.
        const FACTORS: [[f64; 3]; 4] = [[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 0.0]];
        let [k_top, k_bottom, k_cubic] = *FACTORS.get(std::hint::black_box(top as usize | (bottom as usize) << 1))?;
        let q = (r[0] * k_top + r[3] * k_bottom) + q * k_cubic;
        let dq_dx = dq_dx * k_cubic + 0.0;
        Some(Hopf { q, dq_dtau: dq_dx * per_tau(tau) })
    }

    /// q and its first two derivatives in tau. Beyond the table both
    /// derivatives are 0; at a tabulated depth the second is that of the
    /// interval above it (q is only C1 there).
    pub(crate) fn eval2(&self, tau: f64) -> Hopf2 {
        let x = log10(tau);
        let t = self.table;
        if let Some(b) = self.beyond(x) {
            return Hopf2 { q: self.at_row(self.end_row(b)), dq_dtau: 0.0, d2q_dtau2: 0.0 };
        }
        let (q, q_x, q_xx) = self.interval_cubic(t.interval(x)).eval2(x);
        Hopf2::from_log10(tau, q, q_x, q_xx)
    }

    /// q and its derivatives in log10 Teff and log10 g at fixed tau, with
    /// `g` the weights' gradient: the same cubic applied to the row's
    /// gradient, with the picks of the row itself (Steffen's slopes are
    /// linear in the row wherever they are smooth).
    pub(crate) fn with_gradient(&self, tau: f64, g: &WeightGradient) -> QGrad {
        let x = log10(tau);
        let t = self.table;
        const NOT_IN_TABLE: &str = "a node is not in the q(tau) table";
        if let Some(b) = self.beyond(x) {
            let i = self.end_row(b);
            let at = |w: &[f64; 3], nodes: &[usize; 3]| t.row(nodes, w, i).expect(NOT_IN_TABLE);
            return QGrad { q: at(&self.w, &self.nodes), dq_du: at(&g.du, &g.nodes), dq_dv: at(&g.dv, &g.nodes) };
        }
        let i = t.interval(x);
        let (int, x1) = (&t.intervals[i], t.log_tau[i + 1]);
        let r = t.rows(&self.nodes, &self.w, i).expect(NOT_IN_TABLE);
        let picks = int.picks(&int.slopes(&r));
        let along = |d: &[f64; 3]| int.cubic_with(&t.rows(&g.nodes, d, i).expect(NOT_IN_TABLE), x1, &picks).value(x);
        QGrad { q: int.cubic(&r, x1, t.ends(i)).value(x), dq_du: along(&g.du), dq_dv: along(&g.dv) }
    }

    /// The row at depth i.
    fn at_row(&self, i: usize) -> f64 {
        self.table.row(&self.nodes, &self.w, i).unwrap_or_else(|| panic!("depth {i} or a node is not in the q(tau) table"))
    }

    /// The cubic of interval i.
    fn interval_cubic(&self, i: usize) -> Cubic {
        match self.table.cubic(&self.nodes, &self.w, i) {
            Some(c) => c,
            None => panic!("interval {i} or a node is not in the q(tau) table"),
        }
    }

    /// tau of the first tabulated depth: above it q is constant.
    pub(crate) fn top(&self) -> f64 {
        self.table.tau[0]
    }

    /// The first tabulated depth with ln tau > s where q(tau) is not smooth
    /// enough for an integrator to step across: the two ends of the table
    /// (q is held beyond them: dq/dtau jumps), and the depths where d2q/dx2
    /// jumps by more than `jump(tau, q)`.
    pub(crate) fn next_kink(&self, s: f64, jump: impl Fn(f64, f64) -> f64) -> f64 {
        let t = self.table;
        let last = t.n - 1;
        let mut i = t.ln_tau.partition_point(|&v| v <= s);
        while i <= last {
            if i == 0 || i == last {
                return t.ln_tau[i];
            }
            let x = t.log_tau[i];
            let size = (self.interval_cubic(i).eval2(x).2 - self.interval_cubic(i - 1).eval2(x).2).abs();
            if size > jump(t.tau[i], self.at_row(i)) {
                return t.ln_tau[i];
            }
            i += 1;
        }
        f64::INFINITY
    }

    /// The smallest tau > 0 at which tau + q(tau) = r, with r = (4/3)(T/Teff)^4
    /// (in the first interval where tau + q reaches r). `Err(q0)` when there
    /// is none; q0 = q(tau -> 0).
    pub(crate) fn solve(&self, r: f64) -> Result<f64, f64> {
        match self.solve_if_usual(r) {
            Some(answer) => answer,
            None => self.solve_any(r),
        }
    }

    /// [`HopfAt::solve`] where the table is usual (monotone, the root in
    /// an interval narrow enough for [`root_in_s`], or beyond the table):
    /// inline, without a panic, for the short path; None for every other
    /// case, which [`HopfAt::solve_any`] answers. Where it answers, solve
    /// gives its bits (it is solve's first step).
    #[inline(always)]
    pub(crate) fn solve_if_usual(&self, r: f64) -> Option<Result<f64, f64>> {
        let t = self.table;
        if !t.monotone {
            return None;
        }
        let last = t.n - 1;
        let q0 = t.row(&self.nodes, &self.w, 0)?;
        let (tau_top, tau_end) = (*t.tau.first()?, *t.tau.last()?);
        // Above the table's first depth q is constant: tau = r - q0.
        if r > q0 && r - q0 < tau_top {
            return Some(Ok(r - q0));
        }
        // tau + q at depth i (NaN for a depth or node not in the table:
        // never, and no panic).
        let f = |i: usize| match (t.tau.get(i), t.row(&self.nodes, &self.w, i)) {
            (Some(&tau), Some(q)) => tau + q,
            _ => f64::NAN,
        };
        // Row i with f(i-1) < r <= f(i), or none (i = n).
        let i = self.first_row_at_least(r, &f);
        if i > last {
            let q_end = t.row(&self.nodes, &self.w, last)?;
            return Some(if r - q_end > tau_end { Ok(r - q_end) } else { Err(q0) });
        }
        let fi = f(i);
        if fi == r {
            return Some(Ok(*t.tau.get(i)?));
        }
        if i == 0 {
            return Some(Err(q0));
        }
        let cubic = t.cubic(&self.nodes, &self.w, i - 1)?;
        Some(Ok(root_in_s(&cubic, *t.tau.get(i - 1)?, *t.tau.get(i)?, r)?))
    }

    /// [`HopfAt::solve`] for any table.
    fn solve_any(&self, r: f64) -> Result<f64, f64> {
        let t = self.table;
        let last = t.n - 1;
        let q0 = self.at_row(0);
        // Above the table's first depth q is constant: tau = r - q0.
        if r > q0 && r - q0 < t.tau[0] {
            return Ok(r - q0);
        }
        let f = |i: usize| t.tau[i] + self.at_row(i);
        // Row i with f(i-1) < r <= f(i), or none.
        let row = if t.monotone {
            let i = self.first_row_at_least(r, &f);
            (i <= last).then_some(i)
        } else {
            (0..t.n).find(|&i| f(i) >= r && (i == 0 || f(i - 1) < r))
        };
        match row {
            Some(0) if f(0) == r => Ok(t.tau[0]),
            Some(0) => Err(q0),
            Some(i) if f(i) == r => Ok(t.tau[i]),
            Some(i) => Ok(self.newton(i - 1, r)),
            None => {
                let q_end = self.at_row(last);
                if r - q_end > t.tau[last] { Ok(r - q_end) } else { Err(q0) }
            }
        }
    }

    /// The first depth i with f(i) = tau_i + q_i >= r (n if none), for a
    /// monotone table: the envelope brackets it (from the bin of r, or a
    /// search of two short arrays; neither waits for the row), then the row
    /// itself decides within the bracket, most often a depth or two wide. The bracket is
    /// checked against the row where a weight is negative (a point located
    /// exactly near an edge may have one of -1e-17): there the row may
    /// leave the envelope by that much, which its margin covers, but the
    /// check costs two rows only where it is needed.
    #[inline]
    fn first_row_at_least(&self, r: f64, f: &impl Fn(usize) -> f64) -> usize {
        let t = self.table;
        let (lo, hi) = (&t.envelope.0, &t.envelope.1);
        // f(i) <= hi[i] < r below a; f(i) >= lo[i] >= r from b.
        let (a, b) = match t.brackets.as_ref().and_then(|b| b.of(r, t.n)) {
            Some(ab) => ab,
            None => (first_at_least(hi, r), first_at_least(lo, r)),
        };
        let trusted = self.w.iter().all(|&w| w >= 0.0)
            || ((a == 0 || f(a - 1) < r) && (b >= t.n || f(b) >= r));
        if trusted && a <= b && b - a <= 4 {
            // A narrow bracket: count the depths below r (tau + q increases),
            // without a branch on each comparison (they are not predictable).
            a + (0..b - a).map(|k| (f(a + k) < r) as usize).sum::<usize>()
        } else if trusted && a <= b {
            a + roots::partition(b - a, |k| f(a + k) < r)
        } else {
            roots::partition(t.n, |i| f(i) < r)
        }
    }

    /// The root tau of g(tau) = tau + q(tau) - r on interval i, where g
    /// changes sign from - to +: [`root_in_s`] where the interval is narrow
    /// enough for its series (every interval of the real table), else a
    /// bracketed Newton iteration in tau with a logarithm per step.
    fn newton(&self, i: usize, r: f64) -> f64 {
        let cubic = self.interval_cubic(i);
        let t = self.table;
        let (a, b) = (t.tau[i], t.tau[i + 1]);
        if let Some(tau) = root_in_s(&cubic, a, b, r) {
            return tau;
        }
        let (ga, gb) = (a + cubic.y0 - r, b + cubic.y1 - r);
        let start = a + (b - a) * (-ga / (gb - ga));
        roots::safeguarded_newton(a, b, start, |tau| {
            // g and dg/dtau both times s = tau ln 10 > 0 (same sign, same
            // Newton step): one division per step instead of two.
            let (q, dq_dx) = cubic.eval(log10(tau));
            let s = tau * LN_10;
            ((tau + q - r) * s, s + dq_dx)
        })
    }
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

    /// The row's cubic against the Steffen interpolant of the whole row
    /// built independently (`hermite::slopes` over every depth): the same
    /// curve, at every x, for tables of 2, 3, 4 and many depths.
    #[test]
    fn four_depths_give_the_cubic_of_the_whole_row() {
        for n in [2usize, 3, 4, 5, 12] {
            let x: Vec<f64> = (0..n).map(|i| -2.0 + 0.7 * i as f64 + 0.05 * (i * i) as f64).collect();
            let cols: Vec<Vec<f64>> = (0..3).map(|k| x.iter().map(|v| 0.5 + 0.2 * (v * (1.0 + k as f64)).sin() + 0.1 * k as f64).collect()).collect();
            let t = HopfTable::new(&HopfColumns { log_tau: x.clone(), q: cols.clone(), lines: (0..n).collect() }).unwrap();
            let w = [0.2, 0.5, 0.3];
            let row: Vec<f64> = (0..n).map(|i| (0..3).map(|k| w[k] * cols[k][i]).sum()).collect();
            let m = hermite::slopes(&x, &row);
            let at = HopfAt { table: &t, nodes: [0, 1, 2], w };
            for k in 0..=200 {
                let xv = x[0] + (x[n - 1] - x[0]) * k as f64 / 200.0;
                let i = x.windows(2).position(|p| xv < p[1]).unwrap_or(n - 2);
                let want = Cubic::new(x[i], x[i + 1] - x[i], (row[i], m[i]), (row[i + 1], m[i + 1])).eval(xv);
                let got = at.interval_cubic(t.interval(xv)).eval(xv);
                assert!((got.0 - want.0).abs() < 1e-14 && (got.1 - want.1).abs() < 1e-12, "n = {n}, x = {xv}: {got:?} {want:?}");
            }
        }
    }
}
