//! Delaunay ("Thiessen") triangulation of the grid in (log10 Teff, log10 g),
//! point location, barycentric weights, and the nearest point of the hull.
//!
//! spade builds the triangulation with robust predicates. From it we keep a
//! flat triangle list with neighbours and a precomputed affine map to
//! barycentric coordinates per triangle, so that locating a point is a short
//! walk of a few multiply-adds per step. spade itself is kept to settle the
//! rare cases that floating-point barycentrics cannot: points within rounding
//! of the convex hull.

use std::cell::Cell;

use spade::handles::FixedFaceHandle;
use spade::{DelaunayTriangulation, HasPosition, Point2, PositionInTriangulation, Triangulation as _};

/// No neighbour across this edge: it is on the convex hull.
const HULL: u32 = u32::MAX;

/// A walk stops in the first triangle whose three barycentric coordinates are
/// all >= 0. Below this coordinate the point is "near" an edge and the choice
/// among the triangles that accept it is made canonical (see `canonical`).
/// Rounding in the coordinates is about 1e-16 times the triangle's condition
/// number (about 1e4 for the thinnest triangle of the real grid).
const NEAR_EDGE: f64 = 1e-9;

/// Why a set of points cannot be triangulated.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum TriangulationError {
    TooFewPoints(usize),
    Duplicate(usize, usize),
    Collinear,
    BadCoordinate(usize),
}

/// How a point relates to the grid, with the weights that interpolate on it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Weights {
    /// Node indices.
    pub nodes: [usize; 3],
    /// Barycentric weights (sum 1); for a point outside, two are the position
    /// along the nearest hull edge and the third is 0.
    pub w: [f64; 3],
    /// `None` inside the hull; for a point outside, the nearest hull point (u, v).
    pub outside: Option<(f64, f64)>,
    /// The triangle the weights belong to (for a node: the lowest-numbered
    /// triangle at it), or HULL for a point outside.
    pub tri: u32,
}

/// Derivatives of the weights of a point with respect to u and v: f(u, v) =
/// sum f(nodes[k]) w[k] has df/du = sum f(nodes[k]) du[k].
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct WeightGradient {
    pub nodes: [usize; 3],
    pub du: [f64; 3],
    pub dv: [f64; 3],
}

#[derive(Clone, Debug)]
struct Tri {
    v: [u32; 3],
    /// Neighbour across the edge opposite vertex k, or HULL.
    nb: [u32; 3],
    /// Vertex 0 and the rows of the inverse of [p1 - p0, p2 - p0]:
    /// (l1, l2) = inv * (p - p0), l0 = 1 - l1 - l2.
    origin: (f64, f64),
    inv: [f64; 4],
}

impl Tri {
    #[inline(always)]
    fn barycentric(&self, u: f64, v: f64) -> [f64; 3] {
        let du = u - self.origin.0;
        let dv = v - self.origin.1;
        let l1 = self.inv[0] * du + self.inv[1] * dv;
        let l2 = self.inv[2] * du + self.inv[3] * dv;
        [1.0 - l1 - l2, l1, l2]
    }
}

#[derive(Clone, Copy, Debug)]
struct Vertex {
    pos: Point2<f64>,
    idx: usize,
}

impl HasPosition for Vertex {
    type Scalar = f64;
    fn position(&self) -> Point2<f64> {
        self.pos
    }
}

thread_local! {
    /// (bucket, triangle) of this thread's last point inside the grid. Only
    /// a starting point for the next: the result never depends on it.
    static LAST: Cell<(u32, u32)> = const { Cell::new((u32::MAX, 0)) };
}

/// A triangulated grid of points (u, v) = (log10 Teff, log10 g).
pub(crate) struct Triangulation {
    points: Vec<(f64, f64)>,
    tris: Vec<Tri>,
    /// Triangles incident to each point.
    incident: Vec<Vec<u32>>,
    /// Hull vertices in counter-clockwise order.
    hull: Vec<usize>,
    /// spade face index -> our triangle index.
    face_to_tri: Vec<u32>,
    /// (u, v, index) of the points, sorted by u, for exact node lookup.
    by_u: Vec<(f64, f64, usize)>,
    buckets: Buckets,
    /// Bounding box of the points.
    lo: (f64, f64),
    hi: (f64, f64),
    delaunay: DelaunayTriangulation<Vertex>,
}

impl Triangulation {
    pub(crate) fn new(points: &[(f64, f64)]) -> Result<Triangulation, TriangulationError> {
        if points.len() < 3 {
            return Err(TriangulationError::TooFewPoints(points.len()));
        }
        for (i, p) in points.iter().enumerate() {
            if !(p.0.is_finite() && p.1.is_finite()) {
                return Err(TriangulationError::BadCoordinate(i));
            }
            if let Some(j) = points[..i].iter().position(|q| q == p) {
                return Err(TriangulationError::Duplicate(j, i));
            }
        }
        let mut delaunay = DelaunayTriangulation::<Vertex>::new();
        for (idx, &(u, v)) in points.iter().enumerate() {
            delaunay
                .insert(Vertex { pos: Point2::new(u, v), idx })
                .map_err(|_| TriangulationError::BadCoordinate(idx))?;
        }
        if delaunay.num_inner_faces() == 0 {
            return Err(TriangulationError::Collinear);
        }

        let mut face_to_tri = vec![HULL; delaunay.num_all_faces()];
        let mut vertex_lists = Vec::new();
        for (k, face) in delaunay.inner_faces().enumerate() {
            face_to_tri[face.fix().index()] = k as u32;
            vertex_lists.push(face.vertices().map(|v| v.data().idx as u32));
        }
        let mut tris = Vec::with_capacity(vertex_lists.len());
        for (face, v) in delaunay.inner_faces().zip(&vertex_lists) {
            let mut nb = [HULL; 3];
            for edge in face.adjacent_edges() {
                let ends = [edge.from().data().idx as u32, edge.to().data().idx as u32];
                let opposite = (0..3).find(|&k| !ends.contains(&v[k])).expect("edge of its face");
                if let Some(f) = edge.rev().face().as_inner() {
                    nb[opposite] = face_to_tri[f.fix().index()];
                }
            }
            let p = v.map(|i| points[i as usize]);
            let (a, b) = (p[1].0 - p[0].0, p[2].0 - p[0].0);
            let (c, d) = (p[1].1 - p[0].1, p[2].1 - p[0].1);
            let det = a * d - b * c;
            tris.push(Tri {
                v: *v,
                nb,
                origin: p[0],
                inv: [d / det, -b / det, -c / det, a / det],
            });
        }
        let mut incident = vec![Vec::new(); points.len()];
        for (k, t) in tris.iter().enumerate() {
            for &i in &t.v {
                incident[i as usize].push(k as u32);
            }
        }
        let mut hull: Vec<usize> = delaunay.convex_hull().map(|e| e.from().data().idx).collect();
        // spade walks the hull with the outer face on the left (clockwise);
        // keep it counter-clockwise, starting from the lowest index.
        if signed_area(points, &hull) < 0.0 {
            hull.reverse();
        }
        let start = (0..hull.len()).min_by_key(|&k| hull[k]).unwrap_or(0);
        hull.rotate_left(start);
        let mut by_u: Vec<(f64, f64, usize)> = points.iter().enumerate().map(|(i, p)| (p.0, p.1, i)).collect();
        by_u.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
        let lo = points.iter().fold((f64::INFINITY, f64::INFINITY), |a, p| (a.0.min(p.0), a.1.min(p.1)));
        let hi = points.iter().fold((f64::NEG_INFINITY, f64::NEG_INFINITY), |a, p| (a.0.max(p.0), a.1.max(p.1)));
        let mut tri = Triangulation {
            points: points.to_vec(),
            tris,
            incident,
            hull,
            face_to_tri,
            by_u,
            buckets: Buckets { origin: lo, scale: (0.0, 0.0), start: Vec::new() },
            lo,
            hi,
            delaunay,
        };
        tri.buckets = Buckets::new(&tri);
        Ok(tri)
    }

    /// Triangles as counter-clockwise triples of point indices.
    pub(crate) fn triangles(&self) -> Vec<[usize; 3]> {
        self.tris.iter().map(|t| t.v.map(|i| i as usize)).collect()
    }

    /// Hull vertices, counter-clockwise.
    pub(crate) fn hull(&self) -> &[usize] {
        &self.hull
    }

    /// Weights for interpolating at (u, v). The result depends on the point
    /// only, never on which triangle this thread used last.
    #[inline(always)]
    pub(crate) fn locate(&self, u: f64, v: f64) -> Weights {
        // Beyond the bounding box is beyond the hull; this also keeps the
        // barycentric arithmetic below free of overflow.
        if !(u >= self.lo.0 && u <= self.hi.0 && v >= self.lo.1 && v <= self.hi.1) {
            return self.outside(u, v);
        }
        // Start from the triangle at the centre of the point's bucket, or,
        // when the point is in the same bucket as this thread's last one,
        // from the triangle that held that point: consecutive calls of a
        // stellar code are close together.
        let bucket = self.buckets.index(u, v);
        let (last_bucket, last_tri) = LAST.with(Cell::get);
        // The hint may come from another grid of this thread: check its range.
        let start = if bucket == last_bucket && (last_tri as usize) < self.tris.len() {
            last_tri
        } else {
            self.buckets.start[bucket as usize]
        };
        let tri = &self.tris[start as usize];
        let l = tri.barycentric(u, v);
        if l[0] >= NEAR_EDGE && l[1] >= NEAR_EDGE && l[2] >= NEAR_EDGE {
            if bucket != last_bucket {
                LAST.with(|c| c.set((bucket, start)));
            }
            return Weights { nodes: tri.v.map(|i| i as usize), w: l, outside: None, tri: start };
        }
        self.locate_from(start, bucket, u, v)
    }

    #[inline(never)]
    fn locate_from(&self, start: u32, bucket: u32, u: f64, v: f64) -> Weights {
        match self.walk(start, u, v) {
            Walk::Inside(t, l) => {
                LAST.with(|c| c.set((bucket, t)));
                self.inside(t, l, u, v)
            }
            Walk::Outside(_, k, l) => {
                // Beyond hull edge k by more than rounding: outside.
                // Within rounding, let spade's exact predicates decide.
                if l[k] > -NEAR_EDGE { self.robust(u, v) } else { self.outside(u, v) }
            }
            Walk::Lost => self.robust(u, v),
        }
    }

    fn walk(&self, start: u32, u: f64, v: f64) -> Walk {
        let mut t = start;
        // A visibility walk terminates in exact arithmetic; the cap guards
        // against cycling on rounding near degenerate configurations.
        for _ in 0..(2 * self.tris.len() + 8) {
            let tri = &self.tris[t as usize];
            let l = tri.barycentric(u, v);
            let mut k = 0;
            for j in 1..3 {
                if l[j] < l[k] {
                    k = j;
                }
            }
            if l[k] >= 0.0 {
                return Walk::Inside(t, l);
            }
            if tri.nb[k] == HULL {
                return Walk::Outside(t, k, l);
            }
            t = tri.nb[k];
        }
        Walk::Lost
    }

    /// Inside triangle t with coordinates l.
    fn inside(&self, t: u32, l: [f64; 3], u: f64, v: f64) -> Weights {
        let (t, l) = if l.iter().any(|&x| x < NEAR_EDGE) {
            // Near an edge or a vertex. A node is reproduced exactly, not to
            // rounding, whichever triangle the walk ended in.
            if let Some(i) = self.node_at(u, v) {
                return self.node(i);
            }
            self.canonical(t, l, u, v)
        } else {
            (t, l)
        };
        let tri = &self.tris[t as usize];
        // Near the hull, the float coordinates cannot tell inside from outside.
        for (nb, lk) in tri.nb.iter().zip(l) {
            if *nb == HULL && lk < NEAR_EDGE {
                return self.robust(u, v);
            }
        }
        Weights { nodes: tri.v.map(|i| i as usize), w: l, outside: None, tri: t }
    }

    /// Among the triangles that accept (u, v) with all coordinates >= 0 and
    /// share a vertex with t, the lowest-numbered: a point on or near an edge
    /// gets the same weights whichever side the walk came from.
    fn canonical(&self, t: u32, l: [f64; 3], u: f64, v: f64) -> (u32, [f64; 3]) {
        let mut best = (t, l);
        for &i in &self.tris[t as usize].v {
            for &c in &self.incident[i as usize] {
                if c < best.0 {
                    let lc = self.tris[c as usize].barycentric(u, v);
                    if lc.iter().all(|&x| x >= 0.0) {
                        best = (c, lc);
                    }
                }
            }
        }
        best
    }

    /// Exact location by spade, for points within rounding of the hull or a
    /// walk that did not settle.
    fn robust(&self, u: f64, v: f64) -> Weights {
        let face = match self.delaunay.locate(Point2::new(u, v)) {
            PositionInTriangulation::OnVertex(h) => {
                return self.node(self.delaunay.vertex(h).data().idx);
            }
            PositionInTriangulation::OnFace(f) => Some(f),
            PositionInTriangulation::OnEdge(e) => {
                let e = self.delaunay.directed_edge(e);
                e.face().as_inner().or_else(|| e.rev().face().as_inner()).map(|f| f.fix())
            }
            PositionInTriangulation::OutsideOfConvexHull(_) | PositionInTriangulation::NoTriangulation => None,
        };
        match face {
            Some(f) => {
                let t = self.tri_of(f);
                let l = self.tris[t as usize].barycentric(u, v);
                let (t, l) = self.canonical(t, l, u, v);
                Weights { nodes: self.tris[t as usize].v.map(|i| i as usize), w: l, outside: None, tri: t }
            }
            None => self.outside(u, v),
        }
    }

    /// The node exactly at (u, v), if any: binary search on u.
    fn node_at(&self, u: f64, v: f64) -> Option<usize> {
        let start = self.by_u.partition_point(|p| p.0 < u);
        self.by_u[start..].iter().take_while(|p| p.0 == u).find(|p| p.1 == v).map(|p| p.2)
    }

    fn tri_of(&self, f: FixedFaceHandle<spade::handles::InnerTag>) -> u32 {
        self.face_to_tri[f.index()]
    }

    /// Outside the hull: the nearest point of the hull boundary, and linear
    /// weights along the edge it lies on. Ties go to the first edge in hull
    /// order, so the answer depends on the point only.
    #[cold]
    fn outside(&self, u: f64, v: f64) -> Weights {
        // Far away (log g = 1e300, say), bring the point in along the line
        // to the grid's centre, so that squared distances cannot overflow:
        // at 1e6 grid sizes the nearest hull point is already the one in that
        // direction.
        let centre = (0.5 * (self.lo.0 + self.hi.0), 0.5 * (self.lo.1 + self.hi.1));
        let (du, dv) = (u - centre.0, v - centre.1);
        let far = du.abs().max(dv.abs());
        let (u, v) = if far > 1e6 { (centre.0 + du * (1e6 / far), centre.1 + dv * (1e6 / far)) } else { (u, v) };
        let n = self.hull.len();
        let mut best = (f64::INFINITY, 0, 0.0);
        for k in 0..n {
            let (a, b) = (self.points[self.hull[k]], self.points[self.hull[(k + 1) % n]]);
            let (eu, ev) = (b.0 - a.0, b.1 - a.1);
            let s = (((u - a.0) * eu + (v - a.1) * ev) / (eu * eu + ev * ev)).clamp(0.0, 1.0);
            let (pu, pv) = (a.0 + s * eu, a.1 + s * ev);
            let d2 = (u - pu) * (u - pu) + (v - pv) * (v - pv);
            if d2 < best.0 {
                best = (d2, k, s);
            }
        }
        let (_, k, s) = best;
        let (i, j) = (self.hull[k], self.hull[(k + 1) % n]);
        let (a, b) = (self.points[i], self.points[j]);
        let nearest = (a.0 + s * (b.0 - a.0), a.1 + s * (b.1 - a.1));
        Weights { nodes: [i, j, j], w: [1.0 - s, s, 0.0], outside: Some(nearest), tri: HULL }
    }

    /// Exactly at node i.
    pub(crate) fn node_weights(&self, i: usize) -> Weights {
        self.node(i)
    }

    fn node(&self, i: usize) -> Weights {
        Weights { nodes: [i, i, i], w: [1.0, 0.0, 0.0], outside: None, tri: self.incident[i][0] }
    }

    /// How the weights change with (u, v). Inside: those of the triangle of
    /// `w` (on an edge, the lowest-numbered triangle that holds the point; at
    /// a node, the lowest-numbered triangle at the node). Outside: those of
    /// the nearest hull point as it slides along its hull edge, and zero
    /// where it is a hull vertex.
    pub(crate) fn gradient(&self, w: &Weights) -> WeightGradient {
        if w.tri != HULL {
            let t = &self.tris[w.tri as usize];
            let i = t.inv;
            return WeightGradient {
                nodes: t.v.map(|k| k as usize),
                du: [-(i[0] + i[2]), i[0], i[2]],
                dv: [-(i[1] + i[3]), i[1], i[3]],
            };
        }
        let (a, b) = (self.points[w.nodes[0]], self.points[w.nodes[1]]);
        let (eu, ev) = (b.0 - a.0, b.1 - a.1);
        let s = w.w[1];
        let (ds_du, ds_dv) = if s > 0.0 && s < 1.0 { (eu / (eu * eu + ev * ev), ev / (eu * eu + ev * ev)) } else { (0.0, 0.0) };
        WeightGradient { nodes: w.nodes, du: [-ds_du, ds_du, 0.0], dv: [-ds_dv, ds_dv, 0.0] }
    }
}

/// A uniform grid of buckets over the points' bounding box, each with the
/// triangle nearest its centre: a walk from there takes a step or two.
#[derive(Clone, Debug)]
struct Buckets {
    origin: (f64, f64),
    /// Buckets per unit of u and of v.
    scale: (f64, f64),
    start: Vec<u32>,
}

const BUCKETS: usize = 128;

impl Buckets {
    /// Buckets for `tri` (whose own buckets are not used): each centre is
    /// found by a walk from its neighbour's triangle, a step or two each.
    fn new(tri: &Triangulation) -> Buckets {
        let (lo, hi) = (tri.lo, tri.hi);
        let n = BUCKETS as f64;
        // A zero extent cannot occur for a triangulated set, but keep it finite.
        let scale = (n / (hi.0 - lo.0).max(f64::MIN_POSITIVE), n / (hi.1 - lo.1).max(f64::MIN_POSITIVE));
        let mut start = Vec::with_capacity(BUCKETS * BUCKETS);
        let mut prev = 0;
        for j in 0..BUCKETS {
            for i in 0..BUCKETS {
                let c = (lo.0 + (i as f64 + 0.5) / scale.0, lo.1 + (j as f64 + 0.5) / scale.1);
                // The containing triangle, or for a centre outside the hull
                // the one at the hull edge where the walk stopped.
                prev = match tri.walk(prev, c.0, c.1) {
                    Walk::Inside(t, _) | Walk::Outside(t, _, _) => t,
                    Walk::Lost => prev,
                };
                start.push(prev);
            }
            prev = start[j * BUCKETS];
        }
        Buckets { origin: lo, scale, start }
    }

    #[inline(always)]
    fn index(&self, u: f64, v: f64) -> u32 {
        // `as usize` saturates (NaN -> 0), and min() clamps: any point maps to a bucket.
        let i = (((u - self.origin.0) * self.scale.0).max(0.0) as usize).min(BUCKETS - 1);
        let j = (((v - self.origin.1) * self.scale.1).max(0.0) as usize).min(BUCKETS - 1);
        (j * BUCKETS + i) as u32
    }
}

enum Walk {
    Inside(u32, [f64; 3]),
    /// Crossing edge k of the triangle would leave the hull.
    Outside(u32, usize, [f64; 3]),
    Lost,
}

fn signed_area(points: &[(f64, f64)], ring: &[usize]) -> f64 {
    let n = ring.len();
    (0..n)
        .map(|k| {
            let (a, b) = (points[ring[k]], points[ring[(k + 1) % n]]);
            a.0 * b.1 - b.0 * a.1
        })
        .sum::<f64>()
        / 2.0
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square() -> Triangulation {
        Triangulation::new(&[(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0), (0.4, 0.6)]).unwrap()
    }

    #[test]
    fn refuses_degenerate_sets() {
        assert_eq!(Triangulation::new(&[(0.0, 0.0), (1.0, 1.0)]).err(), Some(TriangulationError::TooFewPoints(2)));
        assert_eq!(
            Triangulation::new(&[(0.0, 0.0), (1.0, 1.0), (2.0, 2.0), (3.0, 3.0)]).err(),
            Some(TriangulationError::Collinear)
        );
        assert_eq!(
            Triangulation::new(&[(0.0, 0.0), (1.0, 0.0), (0.0, 1.0), (1.0, 0.0)]).err(),
            Some(TriangulationError::Duplicate(1, 3))
        );
        assert_eq!(
            Triangulation::new(&[(0.0, 0.0), (f64::NAN, 0.0), (0.0, 1.0)]).err(),
            Some(TriangulationError::BadCoordinate(1))
        );
    }

    #[test]
    fn weights_reproduce_the_point_inside() {
        let t = square();
        assert_eq!(t.triangles().len(), 4);
        assert_eq!(t.hull(), &[0, 1, 2, 3]);
        for &(u, v) in &[(0.1, 0.2), (0.9, 0.5), (0.5, 0.99), (0.4, 0.6), (0.7, 0.3)] {
            let w = t.locate(u, v);
            assert!(w.outside.is_none());
            let pu: f64 = (0..3).map(|k| w.w[k] * t.points[w.nodes[k]].0).sum();
            let pv: f64 = (0..3).map(|k| w.w[k] * t.points[w.nodes[k]].1).sum();
            assert!((pu - u).abs() < 1e-15 && (pv - v).abs() < 1e-15);
            assert!(w.w.iter().all(|&x| x >= 0.0));
        }
    }

    #[test]
    fn outside_goes_to_nearest_hull_point() {
        let t = square();
        let w = t.locate(1.5, 0.25);
        assert_eq!(w.outside, Some((1.0, 0.25)));
        let w = t.locate(-1.0, -2.0);
        assert_eq!(w.outside, Some((0.0, 0.0)));
        // Exactly on the hull is inside.
        assert!(t.locate(1.0, 0.3).outside.is_none());
        assert!(t.locate(0.5, 0.0).outside.is_none());
    }

    #[test]
    fn a_hint_from_a_larger_grid_is_not_an_index_here() {
        // Found by the fuzzer: one thread, two grids; the last triangle of the
        // first was used as an index into the second.
        let mut pts: Vec<(f64, f64)> = (0..40).map(|k| ((k % 7) as f64 + 0.01 * k as f64, (k / 7) as f64)).collect();
        pts.push((3.3, 2.7));
        let big = Triangulation::new(&pts).unwrap();
        let small = Triangulation::new(&[(0.0, 0.0), (6.5, 0.0), (0.0, 5.7), (6.5, 5.7)]).unwrap();
        assert!(big.tris.len() > 40 && small.tris.len() == 2);
        for k in 0..big.tris.len() as u32 {
            LAST.with(|c| c.set((small.buckets.index(3.0, 2.0), k)));
            assert!(small.locate(3.0, 2.0).outside.is_none());
        }
    }

    #[test]
    fn far_points_are_outside_whatever_the_last_triangle() {
        // Found by the fuzzer: a walk with coordinates like 1e307 overflowed
        // its barycentric arithmetic. Far points never reach the walk now.
        let t = square();
        for start in 0..t.tris.len() as u32 {
            for &(u, v) in &[(5.86, 4.27e307), (-1e300, 0.5), (0.5, f64::MAX), (f64::MIN, f64::MIN)] {
                LAST.with(|c| c.set((t.buckets.index(0.5, 0.5), start)));
                let w = t.locate(u, v);
                let (pu, pv) = w.outside.expect("far points are outside");
                assert!(pu.is_finite() && pv.is_finite() && w.w.iter().all(|x| x.is_finite()), "({u}, {v}): {w:?}");
            }
        }
    }

    #[test]
    fn result_does_not_depend_on_the_starting_triangle() {
        let t = square();
        for &(u, v) in &[(0.4, 0.3), (0.2, 0.3), (0.5, 0.5), (0.0, 0.5), (0.7, 0.8)] {
            let reference = t.locate(u, v);
            for start in 0..t.tris.len() as u32 {
                let w = match t.walk(start, u, v) {
                    Walk::Inside(tt, l) => t.inside(tt, l, u, v),
                    _ => t.robust(u, v),
                };
                assert_eq!(w, reference, "point ({u}, {v}) from triangle {start}");
                LAST.with(|c| c.set((t.buckets.index(u, v), start)));
                assert_eq!(t.locate(u, v), reference, "point ({u}, {v}) after triangle {start}");
            }
        }
    }
}
