//! Point location: where a point (u, v) = (log10 Teff, log10 g) is among
//! the grid's triangles, as the weights that interpolate there. One path,
//! one decision of what is outside:
//!
//! 1. The cell of the point (`cells.rs`) places most points at once: clear
//!    inside a triangle, or outside the triangles with the boundary edges
//!    that can hold its nearest boundary point. A point clear inside one of
//!    a cell's few candidate triangles is in that one.
//! 2. Every other point (near an edge or a node, beyond the table) is
//!    located exactly ([`Locator::exact`]): the lowest-numbered triangle
//!    that holds it by exact orientation tests, a node exactly at a node,
//!    and outside when none holds it.
//!
//! Outside, the weights are those of the nearest point of the boundary
//! ([`Locator::nearest_on_boundary`]), as the routine distributed with the
//! paper continues the grid beyond it (Renka's INTRC0). The cells' answers are this same
//! decision made in advance, with a margin.

use crate::cells::{Cells, Geometry, Lookup, NEAR_EDGE, Record};

/// What the first look at a point's cell found (see [`Locator::probe`]).
#[derive(Clone, Copy)]
pub(crate) enum Probe<'a> {
    /// Clear inside this triangle.
    Clear(u32),
    /// In the table, not clear inside a triangle by the record alone: the
    /// record and its index.
    Cell(&'a Record, u16),
    /// Not in the table (beyond its box, or NaN), or no table.
    Beyond,
}
use crate::triangulation::{Triangle, Triangulation};

/// The `tri` of weights outside every triangle.
const OUTSIDE: u32 = u32::MAX;

/// How a point relates to the grid, with the weights that interpolate on it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Weights {
    /// Node indices.
    pub nodes: [usize; 3],
    /// Barycentric weights (sum 1); for a point outside, two are the position
    /// along the nearest boundary edge and the third is 0.
    pub w: [f64; 3],
    /// `None` inside; for a point outside, its nearest boundary point (u, v).
    pub outside: Option<(f64, f64)>,
    /// The triangle the weights belong to (for a node: the lowest-numbered
    /// triangle at it), or OUTSIDE.
    pub tri: u32,
}

impl Weights {
    /// The triangle, when the point is inside it clear of its edges (by
    /// NEAR_EDGE in every barycentric coordinate): the points whose values
    /// come from the triangle's planes on every path.
    #[inline(always)]
    pub(crate) fn clear_triangle(&self) -> Option<u32> {
        (self.tri != OUTSIDE && self.w.iter().all(|&l| l >= NEAR_EDGE)).then_some(self.tri)
    }
}

/// Derivatives of the weights of a point with respect to u and v: f(u, v) =
/// sum f(nodes[k]) w[k] has df/du = sum f(nodes[k]) du[k].
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct WeightGradient {
    pub nodes: [usize; 3],
    pub du: [f64; 3],
    pub dv: [f64; 3],
}

/// Boundary edge k, from boundary vertex k to k + 1: its start, direction
/// and 1/|direction|^2, for the nearest point on it.
#[derive(Clone, Debug)]
struct BoundaryEdge {
    a: (f64, f64),
    d: (f64, f64),
    inv_len2: f64,
}

impl BoundaryEdge {
    /// The nearest point of the edge to (u, v): its position s along the
    /// edge (0 at its start, 1 at its end), the point, and the squared
    /// distance to it.
    #[inline(always)]
    fn nearest(&self, u: f64, v: f64) -> (f64, (f64, f64), f64) {
        let e = self;
        let s = ((u - e.a.0) * e.d.0 + (v - e.a.1) * e.d.1) * e.inv_len2;
        // Clamped to [0, 1] by selects (minsd, maxsd), not by branches: which
        // side of an end a point is on is not predictable. (u and v are
        // finite here, so NaN's order does not matter.)
        let s = if s < 1.0 { s } else { 1.0 };
        let s = if s > 0.0 { s } else { 0.0 };
        let (pu, pv) = (e.a.0 + s * e.d.0, e.a.1 + s * e.d.1);
        (s, (pu, pv), (u - pu) * (u - pu) + (v - pv) * (v - pv))
    }
}

/// The triangles of a grid and the table that locates points among them.
pub(crate) struct Locator {
    tri: Triangulation,
    /// Where a point is, cell by cell (empty for a grid too large to
    /// encode: every point then takes the exact test).
    cells: Cells,
    edges: Vec<BoundaryEdge>,
    /// Bounding box of the points.
    lo: (f64, f64),
    hi: (f64, f64),
}

impl Locator {
    pub(crate) fn new(tri: Triangulation) -> Locator {
        let points = tri.points();
        let ring = tri.boundary();
        let edges = (0..ring.len())
            .map(|k| {
                let (a, b) = (points[ring[k]], points[ring[(k + 1) % ring.len()]]);
                let d = (b.0 - a.0, b.1 - a.1);
                BoundaryEdge { a, d, inv_len2: 1.0 / (d.0 * d.0 + d.1 * d.1) }
            })
            .collect();
        let lo = points.iter().fold((f64::INFINITY, f64::INFINITY), |a, p| (a.0.min(p.0), a.1.min(p.1)));
        let hi = points.iter().fold((f64::NEG_INFINITY, f64::NEG_INFINITY), |a, p| (a.0.max(p.0), a.1.max(p.1)));
        let corners: Vec<[(f64, f64); 3]> = tri.triangles().iter().map(|t| t.nodes().map(|i| points[i])).collect();
        let boundary: Vec<(f64, f64)> = ring.iter().map(|&i| points[i]).collect();
        let cells = Cells::new(&Geometry { triangles: &corners, boundary: &boundary, lo, hi }).unwrap_or_else(Cells::empty);
        Locator { tri, cells, edges, lo, hi }
    }

    /// The triangles.
    pub(crate) fn triangulation(&self) -> &Triangulation {
        &self.tri
    }

    /// Triangle t (an index from these weights or this locator).
    #[inline(always)]
    pub(crate) fn triangle(&self, t: u32) -> Option<&Triangle> {
        self.tri.triangles().get(t as usize)
    }

    fn weights_in(&self, t: u32, u: f64, v: f64) -> Weights {
        let tri = &self.tri.triangles()[t as usize];
        Weights { nodes: tri.nodes(), w: tri.barycentric(u, v), outside: None, tri: t }
    }

    // -----------------------------------------------------------------------
    // The general path.

    /// The weights at (u, v), u = log10 teff: the cell of the point (its
    /// column found from teff's bits) places it, or the exact test does.
    #[inline(always)]
    pub(crate) fn locate(&self, teff: f64, u: f64, v: f64) -> Weights {
        let cells = &self.cells;
        self.in_cell(cells.lookup(cells.column_of_x(teff), v), u, v)
    }

    /// [`Locator::locate`] with the column found from u (tests, which have
    /// no Teff).
    #[cfg(test)]
    pub(crate) fn locate_u(&self, u: f64, v: f64) -> Weights {
        let cells = &self.cells;
        self.in_cell(cells.lookup(crate::cells::tests::column_of_u(cells, u), v), u, v)
    }

    #[inline(always)]
    fn in_cell(&self, lookup: Lookup<'_>, u: f64, v: f64) -> Weights {
        match lookup {
            Lookup::Single(t) => self.weights_in(t, u, v),
            Lookup::Mixed(candidates, _) => match self.clear_among(candidates, u, v) {
                Some((t, w)) => Weights { nodes: self.tri.triangles()[t as usize].nodes(), w, outside: None, tri: t },
                // Every triangle that meets the cell is a candidate.
                None => self.exact_among(candidates.iter().map(|&t| t as u32), u, v),
            },
            Lookup::Crowded(candidates) => match self.clear_among(candidates, u, v) {
                Some((t, w)) => Weights { nodes: self.tri.triangles()[t as usize].nodes(), w, outside: None, tri: t },
                None => self.exact(u, v),
            },
            Lookup::Outside(edges) => self.nearest_on_boundary(u, v, edges.iter().map(|&k| k as usize)),
            Lookup::Beyond => self.exact(u, v),
        }
    }

    /// The weights that give node `i` exactly, with the lowest-numbered
    /// triangle at it (what the exact test gives at a node).
    #[cfg(test)]
    pub(crate) fn node_weights(&self, i: usize) -> Weights {
        let tri = self.tri.triangles().iter().position(|t| t.nodes().contains(&i)).map_or(OUTSIDE, |t| t as u32);
        Weights { nodes: [i, i, i], w: [1.0, 0.0, 0.0], outside: None, tri }
    }

    // -----------------------------------------------------------------------
    // The fast path: what the cell table says alone, without a panic.

    /// The first look of the fast paths at a point (u = log10 teff): its
    /// cell, found from teff's bits (not from u, so that the lookup does not
    /// wait for the logarithm) and v, and whether the cell's record places
    /// it clear inside a triangle, without a branch on what the cell holds.
    #[inline(always)]
    pub(crate) fn probe(&self, teff: f64, u: f64, v: f64) -> Probe<'_> {
        let cells = &self.cells;
        let Some((record, me)) = cells.record(cells.column_of_x(teff), v) else { return Probe::Beyond };
        match record.clear(u, v) {
            Some(t) => Probe::Clear(t),
            None => Probe::Cell(record, me),
        }
    }

    /// The record of a point's cell (u = log10 teff) and its index, for the
    /// fast path that reads both of a record's triangles (see
    /// [`Record::sides`]); None beyond the table (as [`Probe::Beyond`]).
    #[inline(always)]
    pub(crate) fn record(&self, teff: f64, v: f64) -> Option<(&Record, u16)> {
        self.cells.record(self.cells.column_of_x(teff), v)
    }

    /// The weights of a point in an outside cell (`record`, from
    /// [`Locator::record`]): those of its nearest boundary point, from the
    /// cell's few boundary edges, as [`Locator::locate`] gives them. None
    /// for any other cell.
    #[inline(always)]
    pub(crate) fn outside_by_record(&self, record: &Record, u: f64, v: f64) -> Option<Weights> {
        let edges = self.cells.outside_edges(record)?;
        Some(self.nearest_on_boundary(u, v, edges.iter().map(|&k| k as usize)))
    }

    /// [`Locator::outside_by_record`] for an outside cell of one or two
    /// boundary edges, named in its record: the edge k of the nearest
    /// boundary point, the position s along it and the point, exactly as
    /// [`Locator::nearest_on_boundary`] finds them (the same arithmetic; of
    /// equals the first edge wins). None for any other cell.
    #[inline(always)]
    pub(crate) fn outside_edge_by_record(&self, record: &Record, u: f64, v: f64) -> Option<(usize, f64, (f64, f64))> {
        let [k0, k1] = record.outside_pair()?;
        let (e0, e1) = (self.edges.get(k0 as usize)?, self.edges.get(k1 as usize)?);
        let (s0, p0, d0) = e0.nearest(u, v);
        let (s1, p1, d1) = e1.nearest(u, v);
        // The nearer edge by a mask the compiler cannot see through (it
        // would make a branch of the select, and which edge is nearer is
        // not predictable from point to point): the same bits, no branch.
        let m = std::hint::black_box(((d1 < d0) as u64).wrapping_neg());
        let pick = |a: f64, b: f64| f64::from_bits((a.to_bits() & !m) | (b.to_bits() & m));
        let k = (k0 as u64 & !m) | (k1 as u64 & m);
        Some((k as usize, pick(s0, s1), (pick(p0.0, p1.0), pick(p0.1, p1.1))))
    }

    /// The triangle of a point clear inside one (else None: near an edge or
    /// a node, outside, or in no cell), for the callers that interpolate by
    /// planes: [`Locator::probe`], then in a cell of several triangles
    /// their list, one call away (for the tests: the short paths take the
    /// probe's answer alone).
    #[cfg(test)]
    pub(crate) fn clear_triangle(&self, teff: f64, u: f64, v: f64) -> Option<u32> {
        match self.probe(teff, u, v) {
            Probe::Clear(t) => Some(t),
            p => self.rest(p, u, v)?.ok(),
        }
    }

    /// What the cell table alone says of a point (u = log10 teff): the
    /// triangle it is clear inside (`Ok`), or, outside the triangles, the
    /// weights of its nearest boundary point (`Err`), exactly as
    /// [`Locator::locate`] gives them. None for every other point (near an
    /// edge or a node, NaN v, beyond the table and the physical window):
    /// the general path's.
    #[inline(always)]
    pub(crate) fn locate_by_cells(&self, teff: f64, u: f64, v: f64) -> Option<Result<u32, Weights>> {
        match self.probe(teff, u, v) {
            Probe::Clear(t) => Some(Ok(t)),
            p => self.rest(p, u, v),
        }
    }

    /// [`Locator::locate_by_cells`] after a probe that did not place the
    /// point clear inside a triangle: the cell's candidates (a cell of
    /// several triangles), its boundary edges (outside), or, beyond the
    /// table, outside the bounding box within the physical window.
    #[inline(never)]
    pub(crate) fn rest(&self, p: Probe<'_>, u: f64, v: f64) -> Option<Result<u32, Weights>> {
        let cells = &self.cells;
        match p {
            Probe::Clear(t) => Some(Ok(t)),
            Probe::Cell(record, me) => match cells.kind(record, me) {
                Lookup::Single(t) => Some(Ok(t)),
                Lookup::Mixed(candidates, edges) => match self.clear_among(candidates, u, v) {
                    Some((t, _)) => Some(Ok(t)),
                    // Clearly outside every triangle that meets the cell:
                    // outside them all, nearest to one of the cell's edges.
                    None if !edges.is_empty() && self.clear_of_all(candidates, u, v) => {
                        Some(Err(self.nearest_on_boundary(u, v, edges.iter().map(|&k| k as usize))))
                    }
                    None => None,
                },
                Lookup::Crowded(candidates) => self.clear_among(candidates, u, v).map(|(t, _)| Ok(t)),
                Lookup::Outside(edges) => Some(Err(self.nearest_on_boundary(u, v, edges.iter().map(|&k| k as usize)))),
                Lookup::Beyond => None,
            },
            Probe::Beyond => self.far(u, v).map(Err),
        }
    }

    /// The weights of [`Locator::locate_by_cells`]'s answer.
    #[inline(always)]
    pub(crate) fn weights_by_cells(&self, teff: f64, u: f64, v: f64) -> Option<Weights> {
        match self.locate_by_cells(teff, u, v)? {
            Ok(t) => self.weights_if_in(t, u, v),
            Err(w) => Some(w),
        }
    }

    /// The weights of a point its cell's record places clear inside a
    /// triangle ([`Locator::probe`] alone: no call), else None.
    #[inline(always)]
    pub(crate) fn weights_if_clear(&self, teff: f64, u: f64, v: f64) -> Option<Weights> {
        match self.probe(teff, u, v) {
            Probe::Clear(t) => self.weights_if_in(t, u, v),
            _ => None,
        }
    }

    /// The weights of (u, v) in triangle t, without a panic.
    #[inline(always)]
    pub(crate) fn weights_if_in(&self, t: u32, u: f64, v: f64) -> Option<Weights> {
        let tri = self.triangle(t)?;
        Some(Weights { nodes: tri.nodes(), w: tri.barycentric(u, v), outside: None, tri: t })
    }

    /// [`Locator::locate_by_cells`] beyond the table: outside the bounding
    /// box (so outside the triangles), within the physical window and not
    /// subnormal (the
    /// general path answers every other point, NaN included: ordered
    /// comparisons fail on it, and nothing is computed before them).
    fn far(&self, u: f64, v: f64) -> Option<Weights> {
        use crate::error::{LOG_G_MAX, LOG_G_MIN};
        // log10 of the Teff window's ends, with a margin (the general path
        // decides at the ends).
        const U_MIN: f64 = 2.000001;
        const U_MAX: f64 = 5.999999;
        // By the bits (v may be a NaN: see error::within). A subnormal log g
        // is a wrong argument, for the general path to refuse.
        let window = crate::error::within(u, U_MIN, U_MAX) & crate::error::within(v, LOG_G_MIN, LOG_G_MAX) & !crate::error::is_subnormal(v);
        (window && !self.in_box(u, v)).then(|| self.outside(u, v))
    }

    #[inline(always)]
    fn in_box(&self, u: f64, v: f64) -> bool {
        u >= self.lo.0 && u <= self.hi.0 && v >= self.lo.1 && v <= self.hi.1
    }

    /// Whether (u, v) is beyond an edge of each of `candidates` by more than
    /// NEAR_EDGE in barycentric coordinates: clearly outside them all.
    fn clear_of_all(&self, candidates: &[u16], u: f64, v: f64) -> bool {
        candidates.iter().all(|&t| self.triangle(t as u32).is_some_and(|tri| tri.barycentric(u, v).iter().any(|&l| l < -NEAR_EDGE)))
    }

    /// The first of `candidates` that holds (u, v) clear of its edges: the
    /// only triangle that holds it.
    #[inline(always)]
    fn clear_among(&self, candidates: &[u16], u: f64, v: f64) -> Option<(u32, [f64; 3])> {
        for &t in candidates {
            let l = self.triangle(t as u32)?.barycentric(u, v);
            if l[0] >= NEAR_EDGE && l[1] >= NEAR_EDGE && l[2] >= NEAR_EDGE {
                return Some((t as u32, l));
            }
        }
        None
    }

    // -----------------------------------------------------------------------
    // The exact test, and outside.

    /// Where (u, v) is, exactly: the lowest-numbered triangle that holds it
    /// (on an edge, the same whichever side the point came from), its node
    /// when it is one, and outside when no triangle holds it.
    #[cold]
    #[inline(never)]
    pub(crate) fn exact(&self, u: f64, v: f64) -> Weights {
        if !self.in_box(u, v) {
            // No triangle reaches beyond the box of the points.
            return self.outside(u, v);
        }
        self.exact_among(0..self.tri.triangles().len() as u32, u, v)
    }

    /// [`Locator::exact`] among `candidates`, which hold every triangle
    /// that can hold (u, v): the lowest-numbered that does, by exact
    /// orientation tests.
    #[inline(never)]
    fn exact_among(&self, candidates: impl Iterator<Item = u32>, u: f64, v: f64) -> Weights {
        let p = robust::Coord { x: u, y: v };
        let points = self.tri.points();
        let corner = |i: usize| robust::Coord { x: points[i].0, y: points[i].1 };
        let holds = |t: &Triangle| {
            let [a, b, c] = t.nodes().map(corner);
            robust::orient2d(a, b, p) >= 0.0 && robust::orient2d(b, c, p) >= 0.0 && robust::orient2d(c, a, p) >= 0.0
        };
        let Some(t) = candidates.filter(|&t| self.triangle(t).is_some_and(holds)).min() else {
            return self.outside(u, v);
        };
        let tri = &self.tri.triangles()[t as usize];
        // A node is reproduced exactly, not to rounding.
        match tri.nodes().into_iter().find(|&i| points[i] == (u, v)) {
            Some(i) => Weights { nodes: [i, i, i], w: [1.0, 0.0, 0.0], outside: None, tri: t },
            None => self.weights_in(t, u, v),
        }
    }

    /// Outside: the nearest point of the boundary, and linear weights along
    /// the edge it lies on.
    #[cold]
    fn outside(&self, u: f64, v: f64) -> Weights {
        // Far away (log g = 1e300, say), bring the point in along the line
        // to the grid's centre, so that squared distances cannot overflow:
        // at 1e6 grid sizes the nearest boundary point is already the one
        // in that direction.
        let centre = (0.5 * (self.lo.0 + self.hi.0), 0.5 * (self.lo.1 + self.hi.1));
        let (du, dv) = (u - centre.0, v - centre.1);
        let far = du.abs().max(dv.abs());
        let (u, v) = if far > 1e6 { (centre.0 + du * (1e6 / far), centre.1 + dv * (1e6 / far)) } else { (u, v) };
        self.nearest_on_boundary(u, v, 0..self.edges.len())
    }

    /// The nearest point to (u, v) on the boundary edges `edges` (edge k
    /// from boundary vertex k to k + 1, in order): the first of equals
    /// wins, so the answer depends on the point only.
    #[inline]
    fn nearest_on_boundary(&self, u: f64, v: f64, edges: impl Iterator<Item = usize>) -> Weights {
        // get, not indexing (every k is a boundary edge): no panic, as on
        // the fast paths that call this.
        let mut best = (f64::INFINITY, 0, 0.0);
        for k in edges {
            let Some(e) = self.edges.get(k) else { continue };
            let (s, _, d2) = e.nearest(u, v);
            // A select, not a branch: which edge is nearest is not predictable.
            let nearer = d2 < best.0;
            best = (if nearer { d2 } else { best.0 }, if nearer { k } else { best.1 }, if nearer { s } else { best.2 });
        }
        let (_, k, s) = best;
        // Boundary vertices k and k + 1 (0 after the last; no integer division).
        let ring = self.tri.boundary();
        let at = |k: usize| ring.get(k).or(ring.first()).copied().unwrap_or(0);
        let (i, j) = (at(k), at(k + 1));
        let nearest = match self.edges.get(k) {
            Some(e) => (e.a.0 + s * e.d.0, e.a.1 + s * e.d.1),
            None => (f64::NAN, f64::NAN),
        };
        Weights { nodes: [i, j, j], w: [1.0 - s, s, 0.0], outside: Some(nearest), tri: OUTSIDE }
    }

    /// How the weights change with (u, v). Inside: those of the triangle of
    /// `w` (on an edge, the lowest-numbered triangle that holds the point; at
    /// a node, the lowest-numbered triangle at the node). Outside: those of
    /// the nearest boundary point as it slides along its edge, and zero
    /// where it is a boundary vertex.
    pub(crate) fn gradient(&self, w: &Weights) -> WeightGradient {
        if let Some(t) = self.triangle(w.tri) {
            let (du, dv) = t.gradient();
            return WeightGradient { nodes: t.nodes(), du, dv };
        }
        let points = self.tri.points();
        let (a, b) = (points[w.nodes[0]], points[w.nodes[1]]);
        let (eu, ev) = (b.0 - a.0, b.1 - a.1);
        let s = w.w[1];
        let (ds_du, ds_dv) = if s > 0.0 && s < 1.0 { (eu / (eu * eu + ev * ev), ev / (eu * eu + ev * ev)) } else { (0.0, 0.0) };
        WeightGradient { nodes: w.nodes, du: [-ds_du, ds_du, 0.0], dv: [-ds_dv, ds_dv, 0.0] }
    }

    /// The cell table, for its tests.
    #[cfg(test)]
    pub(crate) fn cells(&self) -> Option<&Cells> {
        (!self.cells.is_empty()).then_some(&self.cells)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::TestRng as Rng;
    use crate::triangulation::Topology;

    fn square() -> Locator {
        let p = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0), (0.4, 0.6)];
        Locator::new(Triangulation::new(&p, &[None; 5], Topology::Delaunay).unwrap())
    }

    #[test]
    fn weights_reproduce_the_point_inside() {
        let t = square();
        for &(u, v) in &[(0.1, 0.2), (0.9, 0.5), (0.5, 0.99), (0.4, 0.6), (0.7, 0.3)] {
            let w = t.locate_u(u, v);
            assert!(w.outside.is_none());
            let p = t.tri.points();
            let pu: f64 = (0..3).map(|k| w.w[k] * p[w.nodes[k]].0).sum();
            let pv: f64 = (0..3).map(|k| w.w[k] * p[w.nodes[k]].1).sum();
            assert!((pu - u).abs() < 1e-15 && (pv - v).abs() < 1e-15);
            assert!(w.w.iter().all(|&x| x >= 0.0));
        }
    }

    #[test]
    fn outside_goes_to_the_nearest_boundary_point() {
        let t = square();
        assert_eq!(t.locate_u(1.5, 0.25).outside, Some((1.0, 0.25)));
        assert_eq!(t.locate_u(-1.0, -2.0).outside, Some((0.0, 0.0)));
        // Exactly on the boundary is inside.
        assert!(t.locate_u(1.0, 0.3).outside.is_none());
        assert!(t.locate_u(0.5, 0.0).outside.is_none());
    }

    #[test]
    fn far_points_are_outside() {
        // Found by the fuzzer: coordinates like 1e307 overflowed barycentric
        // arithmetic. Far points never reach it.
        let t = square();
        for &(u, v) in &[(5.86, 4.27e307), (-1e300, 0.5), (0.5, f64::MAX), (f64::MIN, f64::MIN)] {
            let w = t.locate_u(u, v);
            let (pu, pv) = w.outside.expect("far points are outside");
            assert!(pu.is_finite() && pv.is_finite() && w.w.iter().all(|x| x.is_finite()), "({u}, {v}): {w:?}");
        }
    }

    /// On an edge shared by two triangles, the lowest-numbered one; at a
    /// node, the node itself.
    #[test]
    fn the_exact_test_is_canonical_on_edges_and_exact_at_nodes() {
        let t = square();
        for (i, &(u, v)) in t.tri.points().iter().enumerate() {
            let w = t.locate_u(u, v);
            assert_eq!((w.nodes, w.w), ([i, i, i], [1.0, 0.0, 0.0]), "node {i}");
            assert_eq!(w, t.node_weights(i));
        }
        // The midpoint of the inner node and a corner: on an edge of two triangles.
        let (u, v) = (0.2, 0.3);
        let holders: Vec<u32> = (0..t.tri.triangles().len() as u32)
            .filter(|&k| t.tri.triangles()[k as usize].barycentric(u, v).iter().all(|&l| l >= -1e-15))
            .collect();
        assert_eq!(holders.len(), 2, "{holders:?}");
        assert_eq!(t.locate_u(u, v).tri, holders[0]);
    }

    /// The answer without the cell table: the exact test.
    fn reference(t: &Locator, u: f64, v: f64) -> Weights {
        t.exact(u, v)
    }

    /// What the fast path says of a point, against the reference: a
    /// triangle the point is clear inside, or outside, the general path's
    /// weights (its nearest boundary point). Whether it answered.
    fn fast_path_agrees(t: &Locator, teff: f64, u: f64, v: f64, want: &Weights) -> bool {
        if let Some(k) = t.clear_triangle(teff, u, v) {
            assert_eq!(want.outside, None, "({u}, {v})");
            let w = t.tri.triangles()[k as usize].barycentric(u, v);
            assert!(w.iter().all(|&l| l >= NEAR_EDGE), "({u}, {v}) in {k}: {w:?}");
        }
        match t.locate_by_cells(teff, u, v) {
            Some(Ok(k)) => {
                assert_eq!(want.outside, None, "({u}, {v})");
                assert!(t.tri.triangles()[k as usize].barycentric(u, v).iter().all(|&l| l >= NEAR_EDGE), "({u}, {v}) in {k}");
                true
            }
            Some(Err(w)) => {
                assert_eq!(w.outside, want.outside, "({u}, {v})");
                assert_eq!(w, t.locate(teff, u, v), "({u}, {v})");
                true
            }
            None => false,
        }
    }

    /// A linear function of the point, as its weights interpolate it: two
    /// sets of weights of the same point give the same value, whichever
    /// triangle of an edge they belong to.
    fn value(t: &Locator, x: &Weights) -> f64 {
        let p = t.tri.points();
        (0..3).map(|k| x.w[k] * (p[x.nodes[k]].0 + 7.0 * p[x.nodes[k]].1)).sum()
    }

    #[test]
    fn the_cell_table_gives_the_exact_answer_everywhere() {
        for topology in Topology::ALL {
            let grid = crate::Grid::embedded().with_topology(topology).unwrap();
            let t = grid.locator();
            let cells = t.cells().expect("the real grid has a cell table");
            let [single, split, mixed, outside] = crate::cells::tests::census(cells);
            eprintln!(
                "{}: cells {:.1} % single, {:.1} % split, {:.1} % mixed, {:.1} % outside; {} bytes",
                topology.name(),
                100.0 * single,
                100.0 * split,
                100.0 * mixed,
                100.0 * outside,
                crate::cells::tests::memory(cells)
            );
            assert!(single > 0.4 && outside > 0.2, "{single} {outside}");
            let mut rng = Rng(0x1234_5678_9ABC_DEF1);
            let (w, h) = (t.hi.0 - t.lo.0, t.hi.1 - t.lo.1);
            let (mut inside, mut out, mut answered) = (0, 0, 0);
            for _ in 0..200_000 {
                // The bounding box and a margin around it.
                let (u, v) = (t.lo.0 - 0.1 * w + 1.2 * w * rng.next(), t.lo.1 - 0.1 * h + 1.2 * h * rng.next());
                // The point as a caller with Teff has it.
                let teff = 10f64.powf(u);
                let u = crate::fastlog::log10(teff);
                let got = t.locate(teff, u, v);
                assert_eq!(got, t.locate_u(u, v), "({u}, {v})");
                let want = reference(t, u, v);
                answered += fast_path_agrees(t, teff, u, v, &want) as usize;
                assert_eq!(got.outside, want.outside, "inside or outside, and the nearest point, at ({u}, {v})");
                assert!((value(t, &got) - value(t, &want)).abs() < 1e-13, "({u}, {v}): {got:?} vs {want:?}");
                if got.outside.is_some() {
                    out += 1;
                } else {
                    inside += 1;
                }
            }
            eprintln!("fast path answered {answered} of 200000");
            assert!(inside > 50_000 && out > 50_000 && answered > 180_000, "{inside} {out} {answered}");
        }
    }

    #[test]
    fn points_on_cell_borders_and_at_nodes() {
        let grid = crate::Grid::embedded();
        let t = grid.locator();
        for (i, &(u, v)) in t.tri.points().iter().enumerate() {
            let teff = grid.nodes()[i].teff;
            assert_eq!(t.locate(teff, u, v), t.node_weights(i), "node {i}");
        }
        // Column borders: the Teff where a column starts and the double
        // below it (the column before), whose log10 may round to the same
        // u; row borders at every column border, and between.
        let (starts, rows) = crate::cells::tests::borders(t.cells().expect("cells"));
        let teffs: Vec<f64> = starts.iter().flat_map(|&x| [x, f64::from_bits(x.to_bits() - 1)]).collect();
        let mut checked = 0;
        for &teff in &teffs {
            for &v in rows.iter().step_by(7).chain([rows[0], rows[rows.len() - 1]].iter()) {
                let u = crate::fastlog::log10(teff);
                let want = reference(t, u, v);
                for got in [t.locate_u(u, v), t.locate(teff, u, v)] {
                    assert_eq!(got.outside, want.outside, "({u}, {v})");
                    assert!((value(t, &got) - value(t, &want)).abs() < 1e-12, "({u}, {v}): {got:?} vs {want:?}");
                }
                fast_path_agrees(t, teff, u, v, &want);
                checked += 1;
            }
        }
        assert!(checked > 2000, "{checked}");
    }

    /// The exact test against brute force in floating point away from the
    /// edges: a point whose barycentric coordinates in a triangle are all
    /// clearly positive is in it, and outside all of them is outside.
    #[test]
    fn the_exact_test_agrees_with_barycentric_coordinates_away_from_edges() {
        let grid = crate::Grid::embedded();
        let t = grid.locator();
        let mut rng = Rng(0x0BAD_C0DE_1234_5678);
        let (w, h) = (t.hi.0 - t.lo.0, t.hi.1 - t.lo.1);
        let mut checked = 0;
        for _ in 0..20_000 {
            let (u, v) = (t.lo.0 + w * rng.next(), t.lo.1 + h * rng.next());
            let holders: Vec<usize> = (0..t.tri.triangles().len()).filter(|&k| t.tri.triangles()[k].barycentric(u, v).iter().all(|&l| l > 1e-9)).collect();
            let near = (0..t.tri.triangles().len()).any(|k| t.tri.triangles()[k].barycentric(u, v).iter().all(|&l| l > -1e-9));
            let got = t.exact(u, v);
            match holders.as_slice() {
                [k] => assert_eq!(got.tri, *k as u32, "({u}, {v})"),
                [] if !near => assert!(got.outside.is_some(), "({u}, {v})"),
                [] => continue,
                _ => panic!("({u}, {v}) clear inside {holders:?}: triangles overlap"),
            }
            checked += 1;
        }
        assert!(checked > 19_000, "{checked}");
    }
}
