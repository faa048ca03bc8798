//! The records of the cell table (`cells.rs`): what a cell holds, in the
//! form the fast path reads.

use super::Line;

/// What a cell holds, read by the fast path without a branch on its kind:
/// l = a + b u + c v picks `pair[0]` (l >= 0) or `pair[1]`, and the
/// triangle is clear of every edge when |l| >= 1 (the line is divided by
/// its margin, so that the test needs no margin of its own). A
/// single-triangle cell has l = 1; a split cell (two triangles and the edge
/// between them, clear of their other edges) has l the first triangle's
/// barycentric coordinate across that edge over its margin; a mixed or
/// outside cell has l = 0 (never clear: the rest of the path reads its
/// `Kind` from `Cells::kinds`, by the record's index `me`; an outside
/// cell's boundary edges are named in the record itself). 32 bytes,
/// aligned: a record is one load of one cache line, and the records of the
/// real grid take 10 KB.
#[derive(Clone, Copy, Debug)]
#[repr(C, align(32))]
pub(crate) struct Record {
    pub(super) a: f64,
    pub(super) b: f64,
    pub(super) c: f64,
    pub(super) pair: [u16; 2],
    /// An outside cell's index into `Cells::lists` (its boundary edges;
    /// `pair` then holds them when there are one (twice) or two, else
    /// u16::MAX twice); u16::MAX for every other cell.
    pub(super) outside: u16,
    /// The record's own index (for `Cells::kinds`).
    pub(super) me: u16,
}

impl Record {
    /// The triangle of (u, v) when the record places it clear inside one.
    #[inline(always)]
    pub(crate) fn clear(&self, u: f64, v: f64) -> Option<u32> {
        let (l, pair, clear) = self.sides(u, v);
        let t = if l >= 0.0 { pair[0] } else { pair[1] };
        clear.then_some(t as u32)
    }

    /// The record's line at (u, v), its two triangles, and whether |l|
    /// places the point clear inside the one l's sign picks (l >= 0: the
    /// first): for a caller that reads both triangles' data before it
    /// knows l, so that the choice waits for no load.
    #[inline(always)]
    pub(crate) fn sides(&self, u: f64, v: f64) -> (f64, [u16; 2], bool) {
        let l = self.a + self.b * u + self.c * v;
        (l, self.pair, l.abs() >= 1.0)
    }

    /// An outside cell's one or two boundary edges (one is given twice),
    /// in increasing order; None for any other cell, or an outside cell of
    /// more edges.
    #[inline(always)]
    pub(crate) fn outside_pair(&self) -> Option<[u16; 2]> {
        (self.outside != u16::MAX && self.pair[0] != u16::MAX).then_some(self.pair)
    }

    /// The record's index.
    #[inline(always)]
    pub(crate) fn me(&self) -> u16 {
        self.me
    }

    /// A record never clear (mixed, crowded, outside).
    pub(super) fn never_clear() -> Record {
        Record { a: 0.0, b: 0.0, c: 0.0, pair: [0; 2], outside: u16::MAX, me: 0 }
    }

    /// The record of line l with a margin (a single triangle: margin 0 and
    /// l = 1).
    pub(super) fn new(l: Line, margin: f64, pair: [u16; 2]) -> Record {
        if margin > 0.0 {
            // A margin a little larger (1e-6 relative) than asked covers the
            // rounding of the division: it only sends more points the longer way.
            let m = margin * (1.0 + 1e-6);
            Record { a: l.0 / m, b: l.1 / m, c: l.2 / m, pair, outside: u16::MAX, me: 0 }
        } else {
            Record { a: l.0, b: l.1, c: l.2, pair, outside: u16::MAX, me: 0 }
        }
    }
}
