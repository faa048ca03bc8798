//! Delaunay ("Thiessen") triangulation of the grid in (log10 Teff, log10 g),
//! point location, barycentric weights, and the nearest point of the hull.
//!
//! spade builds the triangulation with robust predicates. From it we keep a
//! flat triangle list with neighbours and a precomputed affine map to
//! barycentric coordinates per triangle, so that locating a point is a short
//! walk of a few multiply-adds per step. spade itself is kept to settle the
//! rare cases that floating-point barycentrics cannot: points within rounding
//! of the convex hull.

use crate::cells::{Cells, Geometry, Lookup};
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

impl Weights {
    /// The triangle, when the point is inside it clear of its edges (by
    /// NEAR_EDGE in every barycentric coordinate): the points whose values
    /// come from the triangle's planes on every path.
    #[inline(always)]
    pub(crate) fn clear_triangle(&self) -> Option<u32> {
        (self.outside.is_none() && self.tri != HULL && self.w.iter().all(|&l| l >= NEAR_EDGE)).then_some(self.tri)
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

/// Hull edge k, from hull vertex k to k + 1: its start, direction and
/// 1/|direction|^2, for the nearest point on it.
#[derive(Clone, Debug)]
struct HullEdge {
    a: (f64, f64),
    d: (f64, f64),
    inv_len2: f64,
}

/// A triangulated grid of points (u, v) = (log10 Teff, log10 g).
pub(crate) struct Triangulation {
    points: Vec<(f64, f64)>,
    tris: Vec<Tri>,
    /// Triangles incident to each point.
    incident: Vec<Vec<u32>>,
    /// Hull vertices in counter-clockwise order.
    hull: Vec<usize>,
    hull_edges: Vec<HullEdge>,
    /// spade face index -> our triangle index.
    face_to_tri: Vec<u32>,
    /// (u, v, index) of the points, sorted by u, for exact node lookup.
    by_u: Vec<(f64, f64, usize)>,
    /// Where a point is, cell by cell (None for a grid too large to encode).
    cells: Option<Cells>,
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
        let hull_edges = (0..hull.len())
            .map(|k| {
                let (a, b) = (points[hull[k]], points[hull[(k + 1) % hull.len()]]);
                let d = (b.0 - a.0, b.1 - a.1);
                HullEdge { a, d, inv_len2: 1.0 / (d.0 * d.0 + d.1 * d.1) }
            })
            .collect();
        let mut tri = Triangulation {
            points: points.to_vec(),
            tris,
            incident,
            hull,
            hull_edges,
            face_to_tri,
            by_u,
            cells: None,
            lo,
            hi,
            delaunay,
        };
        let corners: Vec<[(f64, f64); 3]> = tri.tris.iter().map(|t| t.v.map(|i| points[i as usize])).collect();
        let hull: Vec<(f64, f64)> = tri.hull.iter().map(|&i| points[i]).collect();
        let geometry = Geometry { triangles: &corners, hull: &hull, lo, hi };
        tri.cells = Cells::new(&geometry);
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

    /// Weights for interpolating at (u, v): the cell of the point says where
    /// it is, or where to start looking. (The library's callers have Teff
    /// and use [`Triangulation::locate_teff`].)
    #[cfg(test)]
    pub(crate) fn locate(&self, u: f64, v: f64) -> Weights {
        match &self.cells {
            Some(cells) => self.locate_in(cells, cells.column_of_u(u), u, v),
            None => self.beyond(u, v),
        }
    }

    /// [`Triangulation::locate`] for a point whose u is log10 teff, its
    /// cell column found from the bits of teff.
    #[inline(always)]
    pub(crate) fn locate_teff(&self, teff: f64, u: f64, v: f64) -> Weights {
        match &self.cells {
            Some(cells) => self.locate_in(cells, cells.column_of_x(teff), u, v),
            None => self.beyond(u, v),
        }
    }

    #[inline(always)]
    fn locate_in(&self, cells: &Cells, column: usize, u: f64, v: f64) -> Weights {
        match cells.lookup(column, v) {
            Lookup::Single(t) => {
                let tri = &self.tris[t as usize];
                Weights { nodes: tri.v.map(|i| i as usize), w: tri.barycentric(u, v), outside: None, tri: t }
            }
            Lookup::Mixed(candidates) => match self.clear_among(candidates, u, v) {
                // A point clear of the edges is in exactly one triangle;
                // others take the careful path.
                Some((t, l)) => Weights { nodes: self.tris[t as usize].v.map(|i| i as usize), w: l, outside: None, tri: t },
                None => self.locate_from(candidates[0] as u32, u, v),
            },
            Lookup::Outside(edges) => self.nearest_on_hull(u, v, edges.iter().map(|&k| k as usize)),
            Lookup::Beyond => self.beyond(u, v),
        }
    }

    /// The triangle of a point that is inside one with a margin from its
    /// edges (else None: near an edge or a node, outside, or in no cell),
    /// for the callers that interpolate by planes: from its cell's record
    /// without a branch on what the cell holds, or in a cell of several
    /// triangles from their list, one call away. u is log10 teff, and the
    /// cell is found from teff's bits, not from u, so that the lookup does
    /// not wait for the logarithm.
    #[inline(always)]
    pub(crate) fn clear_triangle(&self, teff: f64, u: f64, v: f64) -> Option<u32> {
        let cells = self.cells.as_ref()?;
        let record = cells.record(cells.column_of_x(teff), v)?;
        match record.clear(u, v) {
            Some(t) => Some(t),
            None => self.clear_in_mixed(cells, record, u, v),
        }
    }

    /// What the cell table alone says of a point (u = log10 teff): the
    /// triangle it is clear inside (`Ok`), or, outside the hull, the
    /// weights of its nearest hull point (`Err`), exactly as
    /// [`Triangulation::locate_teff`] would give them. None for every other
    /// point (near an edge or a node, NaN v): the general path's.
    #[inline(always)]
    pub(crate) fn locate_fast(&self, teff: f64, u: f64, v: f64) -> Option<Result<u32, Weights>> {
        let cells = self.cells.as_ref()?;
        let Some(record) = cells.record(cells.column_of_x(teff), v) else {
            return self.far(u, v).map(Err);
        };
        match record.clear(u, v) {
            Some(t) => Some(Ok(t)),
            None => self.not_clear(cells, record, u, v),
        }
    }

    /// [`Triangulation::locate_fast`] beyond the table: outside the
    /// bounding box (so outside the hull), unless v is NaN.
    #[inline(never)]
    fn far(&self, u: f64, v: f64) -> Option<Weights> {
        let in_box = u >= self.lo.0 && u <= self.hi.0 && v >= self.lo.1 && v <= self.hi.1;
        (!in_box && v.is_finite() && u.is_finite()).then(|| self.outside(u, v))
    }

    /// [`Triangulation::locate_fast`] in a cell that is not one clear triangle.
    #[inline(never)]
    fn not_clear(&self, cells: &Cells, record: &crate::cells::Record, u: f64, v: f64) -> Option<Result<u32, Weights>> {
        match cells.kind(record) {
            Lookup::Mixed(candidates) => self.clear_among(candidates, u, v).map(|(t, _)| Ok(t)),
            Lookup::Outside(edges) => Some(Err(self.nearest_on_hull(u, v, edges.iter().map(|&k| k as usize)))),
            _ => None,
        }
    }

    /// The weights of a point clear inside a triangle, by its cell's record
    /// or, in a mixed cell, its candidates (else None).
    #[inline(always)]
    pub(crate) fn clear_weights(&self, teff: f64, u: f64, v: f64) -> Option<([usize; 3], [f64; 3])> {
        let tri = self.tris.get(self.clear_triangle(teff, u, v)? as usize)?;
        Some((tri.v.map(|i| i as usize), tri.barycentric(u, v)))
    }

    /// The triangle of a mixed cell's candidates that (u, v) is clear inside.
    #[inline(never)]
    fn clear_in_mixed(&self, cells: &Cells, record: &crate::cells::Record, u: f64, v: f64) -> Option<u32> {
        match cells.kind(record) {
            Lookup::Mixed(candidates) => self.clear_among(candidates, u, v).map(|(t, _)| t),
            _ => None,
        }
    }

    /// The weights of a point where the cell table answers alone (see
    /// [`Triangulation::locate_fast`]): clear inside a triangle, or outside
    /// the hull; the general path's weights, bit for bit.
    #[inline(always)]
    pub(crate) fn weights_fast(&self, teff: f64, u: f64, v: f64) -> Option<Weights> {
        match self.locate_fast(teff, u, v)? {
            Ok(t) => {
                let tri = self.tris.get(t as usize)?;
                Some(Weights { nodes: tri.v.map(|i| i as usize), w: tri.barycentric(u, v), outside: None, tri: t })
            }
            Err(w) => Some(w),
        }
    }

    /// The first of `candidates` that holds (u, v) clear of its edges: a
    /// walk would end there too.
    #[inline(always)]
    fn clear_among(&self, candidates: &[u16], u: f64, v: f64) -> Option<(u32, [f64; 3])> {
        for &t in candidates {
            let l = self.tris.get(t as usize)?.barycentric(u, v);
            if l[0] >= NEAR_EDGE && l[1] >= NEAR_EDGE && l[2] >= NEAR_EDGE {
                return Some((t as u32, l));
            }
        }
        None
    }

    /// The linear interpolant on triangle t of the values f(node).
    pub(crate) fn plane(&self, t: u32, f: impl Fn(usize) -> f64) -> crate::grid::Plane {
        let tri = &self.tris[t as usize];
        let [f0, f1, f2] = tri.v.map(|i| f(i as usize));
        let i = tri.inv;
        crate::grid::Plane { origin: tri.origin, f0, du: (f1 - f0) * i[0] + (f2 - f0) * i[2], dv: (f1 - f0) * i[1] + (f2 - f0) * i[3] }
    }

    /// Not in a cell: beyond the bounding box (outside the hull), on its
    /// upper edges, NaN, or a grid without cells.
    #[cold]
    fn beyond(&self, u: f64, v: f64) -> Weights {
        if u >= self.lo.0 && u <= self.hi.0 && v >= self.lo.1 && v <= self.hi.1 {
            self.locate_from(0, u, v)
        } else {
            self.outside(u, v)
        }
    }

    #[inline(never)]
    fn locate_from(&self, start: u32, u: f64, v: f64) -> Weights {
        match self.walk(start, u, v) {
            Walk::Inside(t, l) => self.inside(t, l, u, v),
            Walk::Outside(k, l) => {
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
                return Walk::Outside(k, l);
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
        self.nearest_on_hull(u, v, 0..self.hull.len())
    }

    /// The nearest point to (u, v) on the hull edges `edges` (edge k from
    /// hull vertex k to k + 1, in hull order): the first of equals wins.
    #[inline]
    fn nearest_on_hull(&self, u: f64, v: f64, edges: impl Iterator<Item = usize>) -> Weights {
        // get, not indexing (every k is a hull edge): no panic, as on the
        // fast paths that call this.
        let mut best = (f64::INFINITY, 0, 0.0);
        for k in edges {
            let Some(e) = self.hull_edges.get(k) else { continue };
            let s = (((u - e.a.0) * e.d.0 + (v - e.a.1) * e.d.1) * e.inv_len2).clamp(0.0, 1.0);
            let (pu, pv) = (e.a.0 + s * e.d.0, e.a.1 + s * e.d.1);
            let d2 = (u - pu) * (u - pu) + (v - pv) * (v - pv);
            // A select, not a branch: which edge is nearest is not predictable.
            let nearer = d2 < best.0;
            best = (if nearer { d2 } else { best.0 }, if nearer { k } else { best.1 }, if nearer { s } else { best.2 });
        }
        let (_, k, s) = best;
        // Hull vertices k and k + 1 (0 after the last; no integer division).
        let at = |k: usize| self.hull.get(k).or(self.hull.first()).copied().unwrap_or(0);
        let (i, j) = (at(k), at(k + 1));
        let nearest = match self.hull_edges.get(k) {
            Some(e) => (e.a.0 + s * e.d.0, e.a.1 + s * e.d.1),
            None => (f64::NAN, f64::NAN),
        };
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

enum Walk {
    Inside(u32, [f64; 3]),
    /// Crossing edge k of the triangle would leave the hull.
    Outside(usize, [f64; 3]),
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
    fn far_points_are_outside() {
        // Found by the fuzzer: a walk with coordinates like 1e307 overflowed
        // its barycentric arithmetic. Far points never reach the walk.
        let t = square();
        for &(u, v) in &[(5.86, 4.27e307), (-1e300, 0.5), (0.5, f64::MAX), (f64::MIN, f64::MIN)] {
            let w = t.locate(u, v);
            let (pu, pv) = w.outside.expect("far points are outside");
            assert!(pu.is_finite() && pv.is_finite() && w.w.iter().all(|x| x.is_finite()), "({u}, {v}): {w:?}");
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
            }
        }
    }
}

#[cfg(test)]
mod cell_tests {
    use super::*;

    use crate::TestRng as Rng;

    /// The answer without the cell table: spade's exact location inside
    /// (then the canonical triangle), the scan of every hull edge outside.
    fn reference(t: &Triangulation, u: f64, v: f64) -> Weights {
        t.robust(u, v)
    }

    /// What the fast path says of a point, against the reference: a
    /// triangle the point is clear inside, or outside, the general path's
    /// weights (its nearest hull point). Whether it answered.
    fn fast_path_agrees(t: &Triangulation, teff: f64, u: f64, v: f64, want: &Weights) -> bool {
        if let Some(k) = t.clear_triangle(teff, u, v) {
            assert_eq!(want.outside, None, "({u}, {v})");
            let w = t.tris[k as usize].barycentric(u, v);
            assert!(w.iter().all(|&l| l >= NEAR_EDGE), "({u}, {v}) in {k}: {w:?}");
        }
        match t.locate_fast(teff, u, v) {
            Some(Ok(k)) => {
                assert_eq!(want.outside, None, "({u}, {v})");
                assert!(t.tris[k as usize].barycentric(u, v).iter().all(|&l| l >= NEAR_EDGE), "({u}, {v}) in {k}");
                true
            }
            Some(Err(w)) => {
                assert_eq!(w.outside, want.outside, "({u}, {v})");
                assert_eq!(w, t.locate_teff(teff, u, v), "({u}, {v})");
                true
            }
            None => false,
        }
    }

    #[test]
    fn the_cell_table_gives_the_exact_answer_everywhere() {
        let grid = crate::Grid::embedded();
        let t = &grid.tri;
        let cells = t.cells.as_ref().expect("the real grid has a cell table");
        let [single, split, mixed, outside] = cells.census();
        eprintln!(
            "cells: {:.1} % single, {:.1} % split, {:.1} % mixed, {:.1} % outside; {} bytes",
            100.0 * single,
            100.0 * split,
            100.0 * mixed,
            100.0 * outside,
            cells.memory()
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
            let u = teff.log10();
            let got = t.locate_teff(teff, u, v);
            assert_eq!(got, t.locate(u, v), "({u}, {v})");
            let want = reference(t, u, v);
            answered += fast_path_agrees(t, teff, u, v, &want) as usize;
            assert_eq!(got.outside.is_some(), want.outside.is_some(), "inside or outside at ({u}, {v})");
            let value = |x: &Weights| (0..3).map(|k| x.w[k] * t.points[x.nodes[k]].0 + 7.0 * x.w[k] * t.points[x.nodes[k]].1).sum::<f64>();
            assert!((value(&got) - value(&want)).abs() < 1e-13, "({u}, {v}): {got:?} vs {want:?}");
            if got.outside.is_some() {
                out += 1;
                assert_eq!(got.outside, want.outside, "nearest hull point of ({u}, {v})");
            } else {
                inside += 1;
            }
        }
        eprintln!("fast path answered {answered} of 200000");
        assert!(inside > 50_000 && out > 50_000 && answered > 180_000, "{inside} {out} {answered}");
    }

    #[test]
    fn points_on_cell_borders_and_at_nodes() {
        let grid = crate::Grid::embedded();
        let t = &grid.tri;
        // Nodes are exact; cell borders (where the cell index may round
        // either way) give the exact answer too.
        for (i, &(u, v)) in t.points.iter().enumerate() {
            assert_eq!(t.locate(u, v), t.node(i), "node {i}");
        }
        // Column borders: the Teff where a column starts and the double
        // below it (the column before), whose log10 may round to the same
        // u; row borders at every column border, and between.
        let (starts, rows) = t.cells.as_ref().expect("cells").borders();
        let teffs: Vec<f64> = starts.iter().flat_map(|&x| [x, f64::from_bits(x.to_bits() - 1)]).collect();
        let mut checked = 0;
        for &teff in &teffs {
            for &v in rows.iter().step_by(7).chain([rows[0], rows[rows.len() - 1]].iter()) {
                let u = teff.log10();
                let want = reference(t, u, v);
                // On an edge two triangles may hold the point: compare what
                // they interpolate (a linear function), not their weights.
                let value = |x: &Weights| (0..3).map(|k| x.w[k] * (t.points[x.nodes[k]].0 + 7.0 * t.points[x.nodes[k]].1)).sum::<f64>();
                for got in [t.locate(u, v), t.locate_teff(teff, u, v)] {
                    assert_eq!(got.outside.is_some(), want.outside.is_some(), "({u}, {v})");
                    assert!((value(&got) - value(&want)).abs() < 1e-12, "({u}, {v}): {got:?} vs {want:?}");
                }
                fast_path_agrees(t, teff, u, v, &want);
                checked += 1;
            }
        }
        assert!(checked > 2000, "{checked}");
    }
}
