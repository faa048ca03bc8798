//! The table that point location reads first (`locate.rs`): cells over the
//! bounding box of the grid, each knowing in advance what any point in it
//! will meet: a single triangle (most cells: a point is located by its cell
//! alone), two triangles and the edge between them (a split cell: the side
//! of the edge decides), a few triangles (tried in turn), or none (outside
//! the triangles, with the few boundary edges that can hold the nearest
//! boundary point). Each cell points to a [`Record`] that the fast path
//! reads without a branch on what it is. This module builds the table and
//! reads its entries; what they mean for a point is `locate.rs`'s.
//!
//! Rows are uniform in v = log g; columns are uniform in the bits of Teff
//! (see [`MAX_COLUMNS`]), so that a point's cell is known before its log10.
//! Every classification is made with a margin, on cells enlarged a little:
//! a point whose row is off by rounding, or whose computed log10 is off by
//! its last bit, is still in the enlarged cell, so the answer is the one an
//! exact test would give. The table is built row by row, from the triangles
//! that span each row (the cost is that of the cells they cover, not cells
//! times triangles).

use std::collections::HashMap;

mod columns;
mod geometry;
mod record;

use columns::Columns;
pub(crate) use record::Record;
use geometry::{outside_candidates, section, slopes};

/// Rows of cells, uniform in v (a power of two).
pub(crate) const ROWS: usize = 128;

/// At most this many columns. Columns are uniform in the bits of 10^u
/// (Teff): column c holds 10^u in [x_c, x_c+1) with x_c the double whose
/// bits are (base + c) << shift. A point's column is then a shift and a
/// subtraction of the bits of its Teff, which needs no log10 (the log10,
/// needed for the value, runs beside the table lookups, not before them),
/// and is exact. The columns are equal in Teff within each octave.
pub(crate) const MAX_COLUMNS: usize = 128;

/// A point whose barycentric coordinates are all at least this is *clear*
/// inside its triangle: floating-point coordinates place it there beyond
/// doubt. Nearer an edge, point location decides with exact predicates.
/// Rounding in the coordinates is about 1e-16 times the triangle's
/// condition number (about 1e4 for the thinnest triangle of the real grid).
pub(crate) const NEAR_EDGE: f64 = 1e-9;

/// Barycentric margin of a single-triangle cell: twice NEAR_EDGE, so that
/// every point of such a cell is clear inside its triangle.
const SINGLE_MARGIN: f64 = 2.0 * NEAR_EDGE;

/// Cells are enlarged by this fraction of their size (of the widest
/// column, for u) on every side.
const ENLARGE: f64 = 1e-6;

/// At most this many triangles are kept per cell (a point of a cell that
/// meets more, clear inside none of these, is located exactly: slower,
/// never wrong).
const KEEP: usize = 6;

/// What the cell of a point holds.
pub(crate) enum Lookup<'a> {
    /// Only this triangle, with a margin from its edges.
    Single(u32),
    /// Every triangle that meets the cell, in increasing order: a point
    /// clear inside one of them is in that one, and a point in none of them
    /// is outside the triangles.
    /// Outside them all (every barycentric coordinate in one of them below
    /// -NEAR_EDGE), the nearest boundary point is on one of these edges.
    Mixed(&'a [u16], &'a [u8]),
    /// The first few of the triangles that meet the cell (more do): a
    /// point clear inside one of them is in that one.
    Crowded(&'a [u16]),
    /// Outside the triangles: the nearest boundary point is on one of these
    /// boundary edges (edge k from boundary vertex k to k + 1), in order.
    Outside(&'a [u8]),
    /// Not in the table (beyond its box, or NaN).
    Beyond,
}

#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(u16)]
enum Kind {
    Single,
    Split,
    Mixed,
    Crowded,
    Outside,
}


#[derive(Clone, Debug)]
pub(crate) struct Cells {
    columns: Columns,
    /// v at the lower edge of row 0, and rows per unit of v.
    v0: f64,
    v_scale: f64,
    /// The rows' extent in v (ROWS / v_scale, less a part in 1e12, so that
    /// y = (v - v0) v_scale is below ROWS after rounding): a point is
    /// checked against it before any arithmetic that could overflow. (A
    /// point in the sliver left out is beyond the table: the general path
    /// answers it.)
    v_span: f64,
    /// Per cell, column by column (cell (c, j) at c ROWS + j: a shift, where
    /// rows of the columns' width would need a multiplication), the index of
    /// its record: 2 bytes a cell, 22 KB for the real grid.
    cell: Vec<u16>,
    /// Records 0..triangles are the single-triangle ones, by triangle.
    records: Vec<Record>,
    /// Per record, what it is, and the index into `triangles` (mixed,
    /// crowded) or `lists` (outside): read only off the fast path.
    kinds: Vec<(Kind, u16)>,
    /// Per record, for a mixed cell on the boundary, the index into `lists`
    /// of the edges its outside points are nearest to (u16::MAX: none).
    edges_of: Vec<u16>,
    /// Triangles that meet each mixed cell, deduplicated.
    triangles: Vec<Vec<u16>>,
    /// Candidate boundary edges of outside cells, deduplicated.
    lists: Vec<Vec<u8>>,
}

/// The geometry the table is built from.
pub(crate) struct Geometry<'a> {
    /// Triangles as their three corners, counter-clockwise.
    pub triangles: &'a [[(f64, f64); 3]],
    /// The boundary whose nearest point outside points take, in order.
    pub boundary: &'a [(f64, f64)],
    pub lo: (f64, f64),
    pub hi: (f64, f64),
}

/// Per cell while building: the triangles that meet it, and whether it lies
/// inside one of them with the margin.
#[derive(Clone, Copy)]
struct Scratch {
    meets: [u16; KEEP],
    count: u8,
    single: Option<u16>,
}

/// The table while it is being built: the geometry, the raster, the
/// triangles' precomputed rows, and the records made so far, deduplicated.
struct Builder<'a> {
    g: &'a Geometry<'a>,
    grid: Raster<'a>,
    spans: Vec<(usize, usize)>,
    rows: Vec<[Line; 3]>,
    edge_slopes: Vec<[f64; 3]>,
    cells: Cells,
    seen_mixed: HashMap<([u16; KEEP], u8, bool), u16, Cheap>,
    seen_split: HashMap<[u16; 2], u16, Cheap>,
    seen_outside: HashMap<Vec<u8>, u16, Cheap>,
    /// Blocks of BLOCK.0 x BLOCK.1 cells across, and the candidate edges of
    /// each block once found: a cell's are found among its block's.
    blocks: usize,
    block_edges: Vec<Option<Vec<u8>>>,
    block_record: Vec<Option<u16>>,
}

/// Blocks of cells for the outside candidates (see [`Builder::block_edges`]).
const BLOCK: (usize, usize) = (8, 16);

impl Builder<'_> {
    /// What meets each cell of row j.
    fn scan(&self, j: usize, scratch: &mut [Scratch]) {
        scratch.fill(Scratch { meets: [0; KEEP], count: 0, single: None });
        for (t, tri) in self.g.triangles.iter().enumerate() {
            if j < self.spans[t].0 || j > self.spans[t].1 {
                continue;
            }
            let Some((outer, inner)) = self.grid.scan_row(tri, &self.edge_slopes[t], &self.rows[t], j) else {
                continue;
            };
            for s in &mut scratch[outer.0..=outer.1] {
                if (s.count as usize) < KEEP {
                    s.meets[s.count as usize] = t as u16;
                }
                s.count = s.count.saturating_add(1);
            }
            if let Some((a, b)) = inner {
                for s in &mut scratch[a..=b] {
                    s.single = Some(t as u16);
                }
            }
        }
    }

    /// The record of cell (i, j), made or found.
    fn record(&mut self, (i, j): (usize, usize), s: &Scratch) -> Option<u16> {
        let count = (s.count as usize).min(KEEP);
        if let Some(t) = s.single {
            return Some(t);
        }
        if count == 0 {
            return self.outside_record((i, j));
        }
        if let Some(record) = split_of(self.g, &self.rows, &self.grid.rectangle((i, j), (1, 1)), &s.meets[..count]) {
            if let Some(&r) = self.seen_split.get(&record.pair) {
                return Some(r);
            }
            let r = self.cells.push(record, (Kind::Split, 0))?;
            self.seen_split.insert(record.pair, r);
            return Some(r);
        }
        // A list of every triangle that meets the cell, in increasing
        // order, or (crowded) the first KEEP of them.
        let complete = s.count as usize <= KEEP;
        let mut meets = s.meets;
        meets[..count].sort_unstable();
        if let Some(&r) = self.seen_mixed.get(&(meets, count as u8, complete)) {
            if complete {
                self.add_mixed_edges(r, (i, j))?;
            }
            return Some(r);
        }
        self.cells.triangles.push(meets[..count].to_vec());
        let kind = if complete { Kind::Mixed } else { Kind::Crowded };
        let r = self.cells.push(Record::never_clear(), (kind, u16::try_from(self.cells.triangles.len() - 1).ok()?))?;
        self.seen_mixed.insert((meets, count as u8, complete), r);
        if complete {
            self.add_mixed_edges(r, (i, j))?;
        }
        Some(r)
    }

    /// No triangle meets the enlarged cell: outside them all, with the
    /// boundary edges that can hold the nearest boundary point of a point
    /// of the cell (most often one edge, or the two at a boundary node).
    fn outside_record(&mut self, cell: (usize, usize)) -> Option<u16> {
        let k = self.block_of(cell)?;
        let block = self.block_edges[k].as_deref()?;
        // Two edges cost little at run time: only longer lists are cut per
        // cell, and a block of two or fewer has one record for all its cells.
        let whole = block.len() <= 2;
        if whole {
            if let Some(r) = self.block_record[k] {
                return Some(r);
            }
        }
        let list = if whole { block.to_vec() } else { outside_candidates(self.g.boundary, block, &self.grid.rectangle(cell, (1, 1))) };
        let r = self.outside_list_record(list)?;
        if whole {
            self.block_record[k] = Some(r);
        }
        Some(r)
    }

    /// The block of a cell, its candidate edges found.
    fn block_of(&mut self, cell: (usize, usize)) -> Option<usize> {
        let (bi, bj) = (cell.0 / BLOCK.0, cell.1 / BLOCK.1);
        let k = bj * self.blocks + bi;
        if self.block_edges.get(k)?.is_none() {
            let all: Vec<u8> = (0..self.g.boundary.len()).map(|e| e as u8).collect();
            self.block_edges[k] = Some(outside_candidates(self.g.boundary, &all, &self.grid.rectangle((bi * BLOCK.0, bj * BLOCK.1), BLOCK)));
        }
        Some(k)
    }

    /// Mixed record r, on cell `cell` too: its edges grow by the cell's
    /// (a record shared by cells holds the union, in increasing order).
    fn add_mixed_edges(&mut self, r: u16, cell: (usize, usize)) -> Option<()> {
        let k = self.block_of(cell)?;
        let mut list = outside_candidates(self.g.boundary, self.block_edges[k].as_deref()?, &self.grid.rectangle(cell, (1, 1)));
        let old = *self.cells.edges_of.get(r as usize)?;
        list.extend(self.cells.lists.get(old as usize).map_or(&[][..], |l| &l[..]));
        list.sort_unstable();
        list.dedup();
        if self.cells.lists.get(old as usize) == Some(&list) {
            return Some(());
        }
        self.cells.lists.push(list);
        self.cells.edges_of[r as usize] = u16::try_from(self.cells.lists.len() - 1).ok()?;
        Some(())
    }

    /// The outside record of a list of edges, made or found.
    fn outside_list_record(&mut self, list: Vec<u8>) -> Option<u16> {
        if let Some(&r) = self.seen_outside.get(&list) {
            return Some(r);
        }
        self.cells.lists.push(list.clone());
        let index = u16::try_from(self.cells.lists.len() - 1).ok().filter(|&i| i != u16::MAX)?;
        // One or two edges (nearly every outside cell) are named in the
        // record itself, the one edge twice: no list to walk.
        let pair = match list[..] {
            [k] => [k as u16; 2],
            [k, m] => [k as u16, m as u16],
            _ => [u16::MAX; 2],
        };
        let r = self.cells.push(Record { outside: index, pair, ..Record::never_clear() }, (Kind::Outside, index))?;
        self.seen_outside.insert(list, r);
        Some(r)
    }
}

impl Cells {
    /// The table, or None for a grid too large to encode (then every point
    /// takes the general path).
    pub(crate) fn new(g: &Geometry) -> Option<Cells> {
        if g.triangles.len() > u16::MAX as usize / 2 || g.boundary.len() > u8::MAX as usize + 1 {
            return None;
        }
        let size_v = (g.hi.1 - g.lo.1) / ROWS as f64;
        if !(size_v > 0.0) {
            return None;
        }
        // A table reaching log g = 0 would answer a subnormal log g (a wrong
        // argument) as 0: without it the general path refuses one.
        if g.lo.1 <= 0.0 && g.hi.1 >= 0.0 {
            return None;
        }
        let columns = Columns::new(g.lo.0, g.hi.0)?;
        let ncols = columns.count();
        let widest = columns.bounds.windows(2).map(|w| w[1] - w[0]).fold(0.0, f64::max);
        let singles = (0..g.triangles.len() as u16).map(|t| Record { me: t, ..Record::new((1.0, 0.0, 0.0), 0.0, [t, t]) });
        let cells = Cells {
            columns: columns.clone(),
            v0: g.lo.1,
            v_scale: 1.0 / size_v,
            v_span: ROWS as f64 * size_v * (1.0 - 1e-12),
            cell: vec![0; ncols * ROWS],
            records: singles.collect(),
            kinds: vec![(Kind::Single, 0); g.triangles.len()],
            edges_of: vec![u16::MAX; g.triangles.len()],
            triangles: Vec::new(),
            lists: Vec::new(),
        };
        let grid = Raster { columns: &columns, enlarge_u: ENLARGE * widest, lo_v: g.lo.1, size_v };
        let mut b = Builder {
            g,
            spans: g.triangles.iter().map(|t| grid.rows(t)).collect(),
            grid,
            rows: g.triangles.iter().map(barycentric_rows).collect(),
            edge_slopes: g.triangles.iter().map(slopes).collect(),
            cells,
            seen_mixed: HashMap::default(),
            seen_split: HashMap::default(),
            seen_outside: HashMap::default(),
            blocks: ncols.div_ceil(BLOCK.0),
            block_edges: vec![None; ncols.div_ceil(BLOCK.0) * ROWS.div_ceil(BLOCK.1)],
            block_record: vec![None; ncols.div_ceil(BLOCK.0) * ROWS.div_ceil(BLOCK.1)],
        };
        // Row by row: what meets each cell of the row, then what each holds.
        let mut scratch = vec![Scratch { meets: [0; KEEP], count: 0, single: None }; ncols];
        for j in 0..ROWS {
            b.scan(j, &mut scratch);
            for (i, s) in scratch.iter().enumerate() {
                b.cells.cell[i * ROWS + j] = b.record((i, j), s)?;
            }
        }
        Some(b.cells)
    }

    /// A table of no cells: every point is beyond it (a grid too large to
    /// encode).
    pub(crate) fn empty() -> Cells {
        let columns = Columns { shift: 63, base: 0, bounds: vec![0.0], inv_bin: 0.0, below: Vec::new() };
        Cells {
            columns,
            v0: 0.0,
            v_scale: 0.0,
            v_span: 0.0,
            cell: Vec::new(),
            records: Vec::new(),
            kinds: Vec::new(),
            edges_of: Vec::new(),
            triangles: Vec::new(),
            lists: Vec::new(),
        }
    }

    /// Whether the table has no cells.
    #[cfg(test)]
    pub(crate) fn is_empty(&self) -> bool {
        self.cell.is_empty()
    }

    /// Add a record; its index, or None past what a cell can hold.
    fn push(&mut self, record: Record, kind: (Kind, u16)) -> Option<u16> {
        let r = u16::try_from(self.records.len()).ok()?;
        self.records.push(Record { me: r, ..record });
        self.kinds.push(kind);
        self.edges_of.push(u16::MAX);
        Some(r)
    }

    /// The column of a point whose u is log10 x: from the bits of x.
    #[inline(always)]
    pub(crate) fn column_of_x(&self, x: f64) -> usize {
        self.columns.of_x(x)
    }

    /// The record of the cell in `column` at v, and its index, or None
    /// beyond the table (or NaN). v is compared before any arithmetic on
    /// it (log g = 1e308 times the rows' scale would overflow: a trap for
    /// codes that run with floating-point exceptions enabled).
    #[inline(always)]
    pub(crate) fn record(&self, column: usize, v: f64) -> Option<(&Record, u16)> {
        // v - v0 cannot overflow (v0 is a grid's log g). One comparison of
        // bits for 0 <= d < v_span: non-negative doubles order as their
        // bits, and a negative d or a NaN has bits above every such one.
        let d = v - self.v0;
        if d.to_bits() >= self.v_span.to_bits() {
            return None;
        }
        let y = d * self.v_scale;
        // floor by rounding y - 1/2 to an integer, adding 1.5 2^52 (whose
        // last place is 1, so the low bits are the integer): ties go to
        // even, so a point on a row border may go to either row, and both
        // hold it with their margin. 0 <= y < ROWS, so the low bits are
        // the row (y - 1/2 >= -1/2 rounds to 0; y - 1/2 < ROWS - 1/2 to at
        // most ROWS - 1).
        let row = (((y - 0.5) + 6755399441055744.0).to_bits() as usize) & (ROWS - 1);
        // One check for the column and the cell: row < ROWS, so the index
        // is within the table exactly when the column is (a column below
        // the first wraps to an index far beyond it).
        let r = *self.cell.get(column.wrapping_mul(ROWS).wrapping_add(row))?;
        Some((self.records.get(r as usize)?, r))
    }

    /// The boundary edges of an outside cell's record (None for any other).
    #[inline(always)]
    pub(crate) fn outside_edges(&self, r: &Record) -> Option<&[u8]> {
        self.lists.get(r.outside as usize).map(|l| &l[..])
    }

    /// The cell of (u, v).
    #[inline(always)]
    pub(crate) fn lookup(&self, column: usize, v: f64) -> Lookup<'_> {
        match self.record(column, v) {
            Some((r, me)) => self.kind(r, me),
            None => Lookup::Beyond,
        }
    }

    /// What record `me` (`r`) holds.
    #[inline(always)]
    pub(crate) fn kind<'a>(&'a self, r: &'a Record, me: u16) -> Lookup<'a> {
        // get, not indexing (a list is always there): the fast paths have
        // no panic to unwind from, so their catch_unwind costs nothing.
        let Some(&(kind, list)) = self.kinds.get(me as usize) else { return Lookup::Beyond };
        match kind {
            Kind::Single => Lookup::Single(r.pair[0] as u32),
            Kind::Split => Lookup::Mixed(&r.pair, &[]),
            Kind::Mixed => {
                let edges = self.edges_of.get(me as usize).and_then(|&e| self.lists.get(e as usize)).map_or(&[][..], |e| &e[..]);
                self.triangles.get(list as usize).map_or(Lookup::Beyond, |l| Lookup::Mixed(l, edges))
            }
            Kind::Crowded => self.triangles.get(list as usize).map_or(Lookup::Beyond, |l| Lookup::Crowded(l)),
            Kind::Outside => self.lists.get(list as usize).map_or(Lookup::Beyond, |l| Lookup::Outside(l)),
        }
    }

}

/// A multiplicative hash for the build's small integer keys (SipHash, the
/// default, costs more than the rest of a lookup).
#[derive(Default)]
struct Cheap;

impl std::hash::BuildHasher for Cheap {
    type Hasher = CheapHasher;
    fn build_hasher(&self) -> CheapHasher {
        CheapHasher(0)
    }
}

struct CheapHasher(u64);

impl std::hash::Hasher for CheapHasher {
    fn finish(&self) -> u64 {
        self.0
    }
    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.0 = (self.0.rotate_left(5) ^ b as u64).wrapping_mul(0x51_7c_c1_b7_27_22_0a_95);
        }
    }
}

/// l = a + b u + c v.
type Line = (f64, f64, f64);

/// Columns first..=last of a row.
type Run = (usize, usize);

fn at(l: &Line, p: (f64, f64)) -> f64 {
    l.0 + l.1 * p.0 + l.2 * p.1
}

/// The barycentric coordinates of a counter-clockwise triangle as affine
/// functions of (u, v): l_k = cross(t[k+1], t[k+2], p) / area.
fn barycentric_rows(t: &[(f64, f64); 3]) -> [Line; 3] {
    let area = (t[1].0 - t[0].0) * (t[2].1 - t[0].1) - (t[1].1 - t[0].1) * (t[2].0 - t[0].0);
    std::array::from_fn(|k| {
        let (a, b) = (t[(k + 1) % 3], t[(k + 2) % 3]);
        (((b.1 - a.1) * a.0 - (b.0 - a.0) * a.1) / area, -(b.1 - a.1) / area, (b.0 - a.0) / area)
    })
}

/// The split record of a cell (enlarged, corners `corners`) that lies in
/// two of the triangles that meet it, p and q, sharing an edge, clear by
/// the margin of every other edge of both: l is p's coordinate across the
/// shared edge, and the margin on |l| is such that a point with l <= -margin
/// has q's coordinate across it >= the margin (the two are proportional,
/// by the ratio of the areas).
fn split_of(g: &Geometry, rows: &[[Line; 3]], corners: &[(f64, f64); 4], meets: &[u16]) -> Option<Record> {
    if meets.len() > 3 {
        return None;
    }
    for (x, &p) in meets.iter().enumerate() {
        for &q in &meets[x + 1..] {
            let (tp, tq) = (&g.triangles[p as usize], &g.triangles[q as usize]);
            // The corner of each triangle across the shared edge.
            let (Some(kp), Some(kq)) = ((0..3).find(|&k| !tq.contains(&tp[k])), (0..3).find(|&k| !tp.contains(&tq[k]))) else {
                continue;
            };
            if (0..3).filter(|&k| tq.contains(&tp[k])).count() != 2 {
                continue;
            }
            let (rp, rq) = (&rows[p as usize], &rows[q as usize]);
            let inside = corners.iter().all(|&c| (0..3).all(|k| (k == kp || at(&rp[k], c) >= SINGLE_MARGIN) && (k == kq || at(&rq[k], c) >= SINGLE_MARGIN)));
            if !inside {
                continue;
            }
            let area = |t: &[(f64, f64); 3]| (t[1].0 - t[0].0) * (t[2].1 - t[0].1) - (t[1].1 - t[0].1) * (t[2].0 - t[0].0);
            return Some(Record::new(rp[kp], SINGLE_MARGIN * (area(tq) / area(tp)).max(1.0), [p, q]));
        }
    }
    None
}

/// The cell grid's geometry.
struct Raster<'a> {
    columns: &'a Columns,
    /// Cells are enlarged by this in u.
    enlarge_u: f64,
    lo_v: f64,
    size_v: f64,
}

impl Raster<'_> {
    /// The enlarged rectangle of count.0 columns x count.1 rows of cells
    /// from cell (i, j) (fewer columns at the last), as its corners counter-clockwise from
    /// the lower left.
    fn rectangle(&self, (i, j): (usize, usize), count: (usize, usize)) -> [(f64, f64); 4] {
        let b = &self.columns.bounds;
        let (eu, ev) = (self.enlarge_u, ENLARGE * self.size_v);
        let (u0, v0) = (b[i] - eu, self.lo_v + j as f64 * self.size_v - ev);
        let (u1, v1) = (b[(i + count.0).min(b.len() - 1)] + eu, self.lo_v + (j + count.1) as f64 * self.size_v + ev);
        [(u0, v0), (u1, v0), (u1, v1), (u0, v1)]
    }

    /// The rows of cells the triangle can meet.
    fn rows(&self, t: &[(f64, f64); 3]) -> (usize, usize) {
        let (vmin, vmax) = (t[0].1.min(t[1].1).min(t[2].1), t[0].1.max(t[1].1).max(t[2].1));
        // `as` truncates toward zero and saturates: a floor for z >= lo_v, 0 below.
        let row_of = |z: f64| (((z - self.lo_v) / self.size_v) as usize).min(ROWS - 1);
        let ev = ENLARGE * self.size_v;
        (row_of(vmin - ev), row_of(vmax + ev))
    }

    /// In row j, if the triangle meets it: the cells the triangle meets
    /// (enlarged cells, so a superset), and the cells inside it with the
    /// margin, if any (a run, checked at its two ends: the barycentric
    /// coordinates are affine, so their least value over the run is at its
    /// corners).
    fn scan_row(&self, t: &[(f64, f64); 3], slopes: &[f64; 3], l: &[Line; 3], j: usize) -> Option<(Run, Option<Run>)> {
        let ncols = self.columns.count();
        let column_of = |u: f64| self.columns.count_below(u, true).saturating_sub(1).min(ncols - 1);
        let r = self.rectangle((0, j), (1, 1));
        let (vb, vt) = (r[0].1, r[3].1);
        // u-range of the triangle within the strip [vb, vt].
        let mut umin = f64::INFINITY;
        let mut umax = f64::NEG_INFINITY;
        for p in t {
            if p.1 >= vb && p.1 <= vt {
                umin = umin.min(p.0);
                umax = umax.max(p.0);
            }
        }
        let bottom = section(t, slopes, vb);
        let top = section(t, slopes, vt);
        for (a, b) in [bottom, top].into_iter().flatten() {
            umin = umin.min(a);
            umax = umax.max(b);
        }
        if umin > umax {
            return None;
        }
        let eu = self.enlarge_u;
        let outer = (column_of(umin - eu), column_of(umax + eu));
        // Cells whose enlarged extent lies within both sections.
        let inner = match (bottom, top) {
            (Some(bs), Some(ts)) => {
                let (a, z) = (bs.0.max(ts.0), bs.1.min(ts.1));
                // The first column whose left side is past a, and the
                // last whose right side is before z.
                let first = self.columns.count_below(a + eu, false);
                let ends = self.columns.count_below(z - eu, true);
                (ends >= 2 && first + 2 <= ends && ends - 2 < ncols).then(|| (first, ends - 2))
            }
            _ => None,
        };
        let inner = inner.and_then(|(mut a, mut b)| {
            // Shrink from either end until the run's corners pass.
            while a <= b {
                let ok_a = self.clear(l, (a, j));
                let ok_b = self.clear(l, (b, j));
                if ok_a && ok_b {
                    return Some((a, b));
                }
                if !ok_a {
                    a += 1;
                }
                if !ok_b && b > 0 {
                    b -= 1;
                } else if !ok_b {
                    return None;
                }
            }
            None
        });
        Some((outer, inner))
    }

    /// Whether the enlarged cell (i, j) lies inside the triangle with the
    /// barycentric margin at all four corners.
    fn clear(&self, l: &[Line; 3], cell: (usize, usize)) -> bool {
        self.rectangle(cell, (1, 1)).iter().all(|&p| l.iter().all(|l| at(l, p) >= SINGLE_MARGIN))
    }
}

#[cfg(test)]
pub(crate) mod tests {
    //! What the tests of point location read of the table.
    use super::*;

    /// The column of u, from the boundaries (for callers without 10^u; a
    /// point within rounding of a boundary may get either column, and both
    /// hold it: cells are enlarged).
    pub(crate) fn column_of_u(cells: &Cells, u: f64) -> usize {
        match cells.columns.bounds.partition_point(|&b| b <= u) {
            0 => usize::MAX,
            k => k - 1,
        }
    }

    /// 10^u where each column starts (and where the last ends), and v at
    /// the row borders.
    pub(crate) fn borders(cells: &Cells) -> (Vec<f64>, Vec<f64>) {
        let c = &cells.columns;
        let starts = (0..=c.count() as u64).map(|k| f64::from_bits((c.base + k) << c.shift)).collect();
        let rows = (0..=ROWS).map(|j| cells.v0 + j as f64 / cells.v_scale).collect();
        (starts, rows)
    }

    /// Bytes the table takes.
    pub(crate) fn memory(cells: &Cells) -> usize {
        let vec = std::mem::size_of::<Vec<u8>>();
        cells.cell.len() * 2
            + cells.records.len() * (std::mem::size_of::<Record>() + std::mem::size_of::<(Kind, u16)>())
            + cells.triangles.iter().map(|l| 2 * l.len() + vec).sum::<usize>()
            + cells.lists.iter().map(|l| l.len() + vec).sum::<usize>()
    }

    /// Fractions of single-triangle, split, mixed (crowded included) and outside cells.
    pub(crate) fn census(cells: &Cells) -> [f64; 4] {
        let n = cells.cell.len() as f64;
        let count = |kind: Kind| (0..cells.cell.len()).filter(|&k| cells.kinds[cells.cell[k] as usize].0 == kind).count() as f64 / n;
        let [single, split, mixed, crowded, outside] = [Kind::Single, Kind::Split, Kind::Mixed, Kind::Crowded, Kind::Outside].map(count);
        [single, split, mixed + crowded, outside]
    }
}
