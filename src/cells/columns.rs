//! The columns of the cell table (`cells.rs`): uniform in the bits of Teff,
//! so that a point's column is known from its Teff before its log10.

use super::MAX_COLUMNS;

/// The columns of the table: see [`MAX_COLUMNS`].
#[derive(Clone, Debug)]
pub(super) struct Columns {
    pub(super) shift: u32,
    pub(super) base: u64,
    /// u at the column boundaries (count + 1 of them, increasing).
    pub(super) bounds: Vec<f64>,
    /// For the build: bins of u of width `bin` (no wider than the
    /// narrowest column) from bounds[0], each with the number of bounds
    /// below its start, so that counting the bounds below any u takes a
    /// step or two instead of a binary search.
    pub(super) inv_bin: f64,
    pub(super) below: Vec<usize>,
}

impl Columns {
    /// Columns over u in [lo, hi], as fine as MAX_COLUMNS allows, or None
    /// when 10^u is not a positive normal double there.
    pub(super) fn new(lo: f64, hi: f64) -> Option<Columns> {
        // A little beyond the box: the columns need not end on it.
        let (x_lo, x_hi) = (10f64.powf(lo) * (1.0 - 1e-9), 10f64.powf(hi) * (1.0 + 1e-9));
        // The fast path takes log10 of a Teff in the table unchecked
        // (fastlog::log10_in_range): the box must avoid [0.5, 2).
        if !(x_lo.is_normal() && x_hi.is_normal() && x_lo > 0.0 && x_hi > x_lo && (x_lo >= 2.0 || x_hi < 0.5)) {
            return None;
        }
        let (b_lo, b_hi) = (x_lo.to_bits(), x_hi.to_bits());
        let shift = (40..63).find(|&s| ((b_hi >> s) - (b_lo >> s) + 1) as usize <= MAX_COLUMNS)?;
        let base = b_lo >> shift;
        let count = ((b_hi >> shift) - base + 1) as usize;
        let bounds: Vec<f64> = (0..=count as u64).map(|c| f64::from_bits((base + c) << shift).log10()).collect();
        let narrowest = bounds.windows(2).map(|w| w[1] - w[0]).fold(f64::INFINITY, f64::min);
        let bins = ((bounds[count] - bounds[0]) / narrowest).ceil() as usize + 1;
        let below = (0..=bins).map(|k| bounds.partition_point(|&b| b < bounds[0] + k as f64 * narrowest)).collect();
        Some(Columns { shift, base, bounds, inv_bin: 1.0 / narrowest, below })
    }

    /// How many bounds b have b < y (or b <= y when `or_equal`).
    pub(super) fn count_below(&self, y: f64, or_equal: bool) -> usize {
        let b = &self.bounds;
        // `as` truncates (and takes NaN and negatives to 0): a floor here
        // without the libm call that f64::floor is on baseline x86-64. One
        // bin back: the bin's start is rounded.
        let k = ((y - b[0]) * self.inv_bin) as usize;
        let mut c = self.below[k.saturating_sub(1).min(self.below.len() - 1)];
        while c < b.len() && (b[c] < y || (or_equal && b[c] == y)) {
            c += 1;
        }
        c
    }

    pub(super) fn count(&self) -> usize {
        self.bounds.len() - 1
    }

    /// The column of a point with 10^u = x (may be past the last: checked
    /// by the caller). Exact: x's bits say it.
    #[inline(always)]
    pub(super) fn of_x(&self, x: f64) -> usize {
        ((x.to_bits() >> self.shift).wrapping_sub(self.base)) as usize
    }
}

