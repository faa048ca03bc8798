//! A table of cells over the bounding box of the grid, each knowing in
//! advance what any point in it will meet: a single triangle (most cells: a
//! point is located by its cell alone), a few triangles (tried in turn), or
//! none (outside the hull, with the few hull edges that can hold the nearest
//! hull point).
//!
//! Every classification is made with a margin, on cells enlarged a little:
//! a point whose cell index is off by rounding is still in the enlarged
//! cell, so the answer is the one an exact test would give. The table is
//! built by scanning each triangle row by row (the cost is that of the cells
//! it covers, not cells times triangles).

use std::collections::HashMap;

/// Cells per side of the table (a power of two).
pub(crate) const CELLS: usize = 128;

/// Barycentric margin of a single-triangle cell: twice the walk's NEAR_EDGE,
/// so that a point in such a cell is located as the walk would locate it.
const SINGLE_MARGIN: f64 = 2e-9;

/// Cells are enlarged by this fraction of their size on every side.
const ENLARGE: f64 = 1e-6;

/// Blocks of BLOCK x BLOCK cells share their outside lists.
const BLOCK: usize = 8;

/// At most this many triangles are kept per cell (a cell that meets more
/// tries these, then walks: slower, never wrong).
const KEEP: usize = 6;

/// Entries: a triangle index, or one of two tags and a payload.
const MIXED: u16 = 0x8000;
const OUTSIDE: u16 = 0xC000;
const PAYLOAD: u16 = 0x3FFF;

/// What the cell of a point holds.
pub(crate) enum Lookup<'a> {
    /// Only this triangle, with a margin from its edges.
    Single(u32),
    /// Triangles that meet the cell (a point clear inside one of them is in
    /// that one; the first is where a walk starts).
    Mixed(&'a [u16]),
    /// Outside the hull: the nearest hull point is on one of these hull
    /// edges (edge k from hull vertex k to k + 1), listed in hull order.
    Outside(&'a [u8]),
    /// Not in the table (beyond its box, or NaN).
    Beyond,
}

#[derive(Clone, Debug)]
pub(crate) struct Cells {
    origin: (f64, f64),
    /// Cells per unit of u and of v.
    scale: (f64, f64),
    cell: Vec<u16>,
    /// Triangles that meet each mixed cell, deduplicated.
    triangles: Vec<Vec<u16>>,
    /// Candidate hull edges of outside cells, deduplicated.
    lists: Vec<Vec<u8>>,
}

/// The geometry the table is built from.
pub(crate) struct Geometry<'a> {
    /// Triangles as their three corners, counter-clockwise.
    pub triangles: &'a [[(f64, f64); 3]],
    /// Hull vertices, counter-clockwise.
    pub hull: &'a [(f64, f64)],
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

impl Cells {
    /// The table, or None for a grid too large to encode (then every point
    /// takes the general path).
    pub(crate) fn new(g: &Geometry) -> Option<Cells> {
        if g.triangles.len() > PAYLOAD as usize || g.hull.len() > u8::MAX as usize + 1 {
            return None;
        }
        let n = CELLS as f64;
        let size = ((g.hi.0 - g.lo.0) / n, (g.hi.1 - g.lo.1) / n);
        if !(size.0 > 0.0 && size.1 > 0.0) {
            return None;
        }
        let grid = Raster { lo: g.lo, size };
        let mut scratch = vec![Scratch { meets: [0; KEEP], count: 0, single: None }; CELLS * CELLS];
        for (t, tri) in g.triangles.iter().enumerate() {
            grid.scan(tri, |j, outer, inner| {
                let row = &mut scratch[j * CELLS..(j + 1) * CELLS];
                for s in &mut row[outer.0..=outer.1] {
                    if (s.count as usize) < KEEP {
                        s.meets[s.count as usize] = t as u16;
                    }
                    s.count = s.count.saturating_add(1);
                }
                if let Some((a, b)) = inner {
                    for s in &mut row[a..=b] {
                        s.single = Some(t as u16);
                    }
                }
            });
        }
        let mut cells = Cells { origin: g.lo, scale: (1.0 / size.0, 1.0 / size.1), cell: Vec::with_capacity(CELLS * CELLS), triangles: Vec::new(), lists: Vec::new() };
        let mut seen_triangles: HashMap<([u16; KEEP], u8), u16> = HashMap::new();
        let mut seen_lists: HashMap<Vec<u8>, usize> = HashMap::new();
        let blocks = CELLS / BLOCK;
        let mut block_list: Vec<Option<u16>> = vec![None; blocks * blocks];
        for (k, s) in scratch.iter().enumerate() {
            let (i, j) = (k % CELLS, k / CELLS);
            let entry = match (s.single, s.count) {
                (Some(t), _) => t,
                (None, 0) => {
                    // No triangle meets the enlarged cell: outside the hull.
                    let b = (i / BLOCK, j / BLOCK);
                    match block_list[b.1 * blocks + b.0] {
                        Some(tag) => tag,
                        None => {
                            let list = outside_candidates(g.hull, &grid.rectangle((b.0 * BLOCK, b.1 * BLOCK), BLOCK));
                            let tag = OUTSIDE | intern(&mut cells.lists, &mut seen_lists, list)?;
                            block_list[b.1 * blocks + b.0] = Some(tag);
                            tag
                        }
                    }
                }
                (None, c) => {
                    let count = (c as usize).min(KEEP);
                    let key = (s.meets, count as u8);
                    let k = match seen_triangles.get(&key) {
                        Some(&k) => k,
                        None => {
                            let k = u16::try_from(cells.triangles.len()).ok().filter(|&k| k <= PAYLOAD)?;
                            cells.triangles.push(s.meets[..count].to_vec());
                            seen_triangles.insert(key, k);
                            k
                        }
                    };
                    MIXED | k
                }
            };
            cells.cell.push(entry);
        }
        Some(cells)
    }

    /// The cell of (u, v).
    #[inline(always)]
    pub(crate) fn lookup(&self, u: f64, v: f64) -> Lookup<'_> {
        let x = (u - self.origin.0) * self.scale.0;
        let y = (v - self.origin.1) * self.scale.1;
        let n = CELLS as f64;
        if !((x >= 0.0) & (x < n) & (y >= 0.0) & (y < n)) {
            return Lookup::Beyond;
        }
        // floor by rounding z - 1/2 to an integer, adding 1.5 2^52 (whose
        // last place is 1, so the low bits are the integer): ties go to
        // even, so a point on a cell border may go to either cell, and both
        // hold it with their margin.
        let floor = |z: f64| (((z - 0.5) + 6755399441055744.0).to_bits() as usize) & (CELLS - 1);
        let e = self.cell[(floor(y) << CELLS.trailing_zeros()) | floor(x)];
        match e & OUTSIDE {
            0 | 0x4000 => Lookup::Single(e as u32),
            MIXED => Lookup::Mixed(&self.triangles[(e & PAYLOAD) as usize]),
            _ => Lookup::Outside(&self.lists[(e & PAYLOAD) as usize]),
        }
    }

    /// Bytes the table takes.
    #[cfg(test)]
    pub(crate) fn memory(&self) -> usize {
        let vec = std::mem::size_of::<Vec<u8>>();
        self.cell.len() * 2
            + self.triangles.iter().map(|l| 2 * l.len() + vec).sum::<usize>()
            + self.lists.iter().map(|l| l.len() + vec).sum::<usize>()
    }

    /// Fractions of single-triangle, mixed and outside cells.
    #[cfg(test)]
    pub(crate) fn census(&self) -> (f64, f64, f64) {
        let n = self.cell.len() as f64;
        let count = |tag: u16| self.cell.iter().filter(|&&e| e & OUTSIDE == tag).count() as f64 / n;
        (1.0 - count(MIXED) - count(OUTSIDE), count(MIXED), count(OUTSIDE))
    }
}

/// The index of `list` in `lists`, added if new; None past the payload.
fn intern<T: Clone + Eq + std::hash::Hash>(lists: &mut Vec<Vec<T>>, seen: &mut HashMap<Vec<T>, usize>, list: Vec<T>) -> Option<u16> {
    let k = *seen.entry(list).or_insert_with_key(|l| {
        lists.push(l.clone());
        lists.len() - 1
    });
    (k <= PAYLOAD as usize).then_some(k as u16)
}

/// The cell grid's geometry.
struct Raster {
    lo: (f64, f64),
    size: (f64, f64),
}

impl Raster {
    /// The enlarged rectangle of `count` x `count` cells from cell (i, j),
    /// as its corners counter-clockwise from the lower left.
    fn rectangle(&self, (i, j): (usize, usize), count: usize) -> [(f64, f64); 4] {
        let (eu, ev) = (ENLARGE * self.size.0, ENLARGE * self.size.1);
        let (u0, v0) = (self.lo.0 + i as f64 * self.size.0 - eu, self.lo.1 + j as f64 * self.size.1 - ev);
        let (u1, v1) = (self.lo.0 + (i + count) as f64 * self.size.0 + eu, self.lo.1 + (j + count) as f64 * self.size.1 + ev);
        [(u0, v0), (u1, v0), (u1, v1), (u0, v1)]
    }

    /// For each row j of cells that the triangle meets: the cells the
    /// triangle meets (enlarged cells, so a superset), and the cells inside
    /// it with the margin, if any (a run, checked at its two ends: the
    /// barycentric coordinates are affine, so their least value over the
    /// run is at its corners).
    fn scan(&self, t: &[(f64, f64); 3], mut row: impl FnMut(usize, (usize, usize), Option<(usize, usize)>)) {
        let last = CELLS - 1;
        let (vmin, vmax) = (t[0].1.min(t[1].1).min(t[2].1), t[0].1.max(t[1].1).max(t[2].1));
        let cell_of = |z: f64, lo: f64, size: f64| ((z - lo) / size).floor().clamp(0.0, last as f64) as usize;
        let (j0, j1) = (cell_of(vmin - ENLARGE * self.size.1, self.lo.1, self.size.1), cell_of(vmax + ENLARGE * self.size.1, self.lo.1, self.size.1));
        for j in j0..=j1 {
            let r = self.rectangle((0, j), 1);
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
            let bottom = section(t, vb);
            let top = section(t, vt);
            for (a, b) in [bottom, top].into_iter().flatten() {
                umin = umin.min(a);
                umax = umax.max(b);
            }
            if umin > umax {
                continue;
            }
            let eu = ENLARGE * self.size.0;
            let outer = (cell_of(umin - eu, self.lo.0, self.size.0), cell_of(umax + eu, self.lo.0, self.size.0));
            // Cells whose enlarged extent lies within both sections.
            let inner = match (bottom, top) {
                (Some(b), Some(t)) => {
                    let (a, z) = (b.0.max(t.0), b.1.min(t.1));
                    let first = ((a + eu - self.lo.0) / self.size.0).ceil();
                    let end = ((z - eu - self.lo.0) / self.size.0).floor();
                    (first >= 0.0 && end - 1.0 >= first && end <= CELLS as f64).then(|| (first as usize, end as usize - 1))
                }
                _ => None,
            };
            let inner = inner.and_then(|(mut a, mut b)| {
                // Shrink from either end until the run's corners pass.
                while a <= b {
                    let ok_a = self.clear(t, (a, j));
                    let ok_b = self.clear(t, (b, j));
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
            row(j, outer, inner);
        }
    }

    /// Whether the enlarged cell (i, j) lies inside the triangle with the
    /// barycentric margin at all four corners.
    fn clear(&self, t: &[(f64, f64); 3], cell: (usize, usize)) -> bool {
        self.rectangle(cell, 1).iter().all(|&p| barycentric(t, p).iter().all(|&l| l >= SINGLE_MARGIN))
    }
}

/// The u-interval where the horizontal line v = c cuts the triangle, if it does.
fn section(t: &[(f64, f64); 3], c: f64) -> Option<(f64, f64)> {
    let mut lo = f64::INFINITY;
    let mut hi = f64::NEG_INFINITY;
    for k in 0..3 {
        let (a, b) = (t[k], t[(k + 1) % 3]);
        if (a.1 - c) * (b.1 - c) <= 0.0 {
            let u = if a.1 == b.1 { a.0.min(b.0) } else { a.0 + (c - a.1) * (b.0 - a.0) / (b.1 - a.1) };
            let w = if a.1 == b.1 { a.0.max(b.0) } else { u };
            lo = lo.min(u);
            hi = hi.max(w);
        }
    }
    (lo <= hi).then_some((lo, hi))
}

/// Barycentric coordinates of p in a counter-clockwise triangle.
fn barycentric(t: &[(f64, f64); 3], p: (f64, f64)) -> [f64; 3] {
    let cross = |a: (f64, f64), b: (f64, f64), c: (f64, f64)| (b.0 - a.0) * (c.1 - a.1) - (b.1 - a.1) * (c.0 - a.0);
    let area = cross(t[0], t[1], t[2]);
    [cross(t[1], t[2], p) / area, cross(t[2], t[0], p) / area, cross(t[0], t[1], p) / area]
}

/// The hull edges that can hold the nearest hull point of any point of the
/// rectangle (corners counter-clockwise from the lower left): those whose
/// least distance to the rectangle is within the least of the edges'
/// greatest distances (distance to an edge is convex, so its greatest value
/// over the rectangle is at a corner). Squared distances throughout.
fn outside_candidates(hull: &[(f64, f64)], corners: &[(f64, f64); 4]) -> Vec<u8> {
    let n = hull.len();
    let edge = |k: usize| (hull[k], hull[(k + 1) % n]);
    let bound = (0..n)
        .map(|k| corners.iter().map(|&p| point_segment2(p, edge(k))).fold(0.0, f64::max))
        .fold(f64::INFINITY, f64::min)
        * (1.0 + 1e-9);
    (0..n)
        .filter(|&k| {
            let (a, b) = edge(k);
            let near = if segment_meets_rectangle(a, b, corners) {
                0.0
            } else {
                corners
                    .iter()
                    .map(|&p| point_segment2(p, (a, b)))
                    .chain([a, b].iter().map(|&q| point_rectangle2(q, corners)))
                    .fold(f64::INFINITY, f64::min)
            };
            near <= bound
        })
        .map(|k| k as u8)
        .collect()
}

/// Whether the segment from a to b meets the rectangle (Liang-Barsky clip).
fn segment_meets_rectangle(a: (f64, f64), b: (f64, f64), corners: &[(f64, f64); 4]) -> bool {
    let (lo, hi) = (corners[0], corners[2]);
    let (du, dv) = (b.0 - a.0, b.1 - a.1);
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    for (p, q) in [(-du, a.0 - lo.0), (du, hi.0 - a.0), (-dv, a.1 - lo.1), (dv, hi.1 - a.1)] {
        if p == 0.0 {
            if q < 0.0 {
                return false;
            }
        } else {
            let r = q / p;
            if p < 0.0 {
                t0 = t0.max(r);
            } else {
                t1 = t1.min(r);
            }
        }
    }
    t0 <= t1
}

fn point_segment2(p: (f64, f64), (a, b): ((f64, f64), (f64, f64))) -> f64 {
    let (eu, ev) = (b.0 - a.0, b.1 - a.1);
    let s = (((p.0 - a.0) * eu + (p.1 - a.1) * ev) / (eu * eu + ev * ev)).clamp(0.0, 1.0);
    let (du, dv) = (p.0 - a.0 - s * eu, p.1 - a.1 - s * ev);
    du * du + dv * dv
}

/// Squared distance from q to the rectangle (zero inside it).
fn point_rectangle2(q: (f64, f64), corners: &[(f64, f64); 4]) -> f64 {
    let (lo, hi) = (corners[0], corners[2]);
    let du = (lo.0 - q.0).max(q.0 - hi.0).max(0.0);
    let dv = (lo.1 - q.1).max(q.1 - hi.1).max(0.0);
    du * du + dv * dv
}
