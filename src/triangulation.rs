//! Which triangles values are interpolated on, stored in the coordinates
//! they are interpolated in: (u, v) = (log10 Teff, log10 g), as they are.
//!
//! The triangles' topology (which nodes form a triangle) is chosen in a
//! plane of its own, and this builder is the only code that knows how:
//!
//! - [`Topology::Routine`] (the default), as the routine distributed with
//!   the paper and run by MESA-contrib's `hydro_Ttau` builds it: the
//!   Delaunay triangulation of (8 (log10 Teff - 3), log g), and, for the 37
//!   simulations of the paper, with 11 hand-made node shifts ([`SHIFTS`]).
//! - [`Topology::Delaunay`]: the Delaunay triangulation of (u, v) itself.
//!
//! In (u, v) a triangle of the routine's topology may fold over (its
//! corners turn clockwise): for the paper's grid one does, simulations 3,
//! 4 and 12 of Table 1. The others, the *upright* triangles, tile the
//! region that is interpolated; a folded triangle takes no part. The
//! boundary of the topology (its outer edges, as the routine walks them)
//! is where values are taken for points outside; for the paper's grid it
//! runs along the edge between simulations 3 and 12, inside the convex
//! hull of (u, v) (docs/method.md, Sect. 2).
//!
//! spade builds the Delaunay triangulations with robust predicates; the
//! orientation in (u, v) is decided exactly, with `robust::orient2d`.

use spade::{DelaunayTriangulation, HasPosition, Point2, Triangulation as _};

/// How the triangles' topology is chosen.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Topology {
    /// As the routine distributed with the paper (and MESA-contrib's
    /// `hydro_Ttau`): Delaunay in (8 (log10 Teff - 3), log g), with its
    /// node shifts for the paper's 37 simulations. Values are linear on
    /// these triangles in (log10 Teff, log g). The default.
    #[default]
    Routine,
    /// Delaunay in (log10 Teff, log g), the coordinates as they are.
    Delaunay,
}

impl Topology {
    /// Every topology, in the order of the documentation.
    pub const ALL: [Topology; 2] = [Topology::Routine, Topology::Delaunay];

    /// The names `TRAMPEDACH_TRIANGULATION` and `TTAU_SET_TRIANGULATION` take.
    pub const NAMES: [&'static str; 2] = ["routine", "delaunay"];

    /// Its name.
    pub fn name(self) -> &'static str {
        match self {
            Topology::Routine => Topology::NAMES[0],
            Topology::Delaunay => Topology::NAMES[1],
        }
    }

    /// The topology of a name, case-insensitive, surrounding blanks ignored.
    pub fn from_name(name: &str) -> Result<Topology, crate::error::Error> {
        let wanted = name.trim();
        Topology::ALL.into_iter().find(|t| t.name().eq_ignore_ascii_case(wanted)).ok_or_else(|| crate::error::Error::UnknownName {
            what: "triangulation",
            name: wanted.into(),
            valid: &Topology::NAMES,
        })
    }
}

/// The routine's node shifts in its topology plane, for the paper's 37
/// simulations: (simulation of Table 1, shift of 8 log10 Teff, shift of
/// log g). The routine's comment says to remove them for any other table;
/// they move simulation 4 across the edge between 3 and 12 (in (u, v) it
/// lies beyond it), so that the triangle (3, 4, 12) folds over.
pub(crate) const SHIFTS: [(u32, f64, f64); 10] = [
    (9, -0.15, 0.0),
    (1, 0.0, 0.08),
    (7, 0.0, 0.3),
    (16, 0.0, -0.2),
    (4, 0.0, 0.2),
    (13, 0.0, -0.07),
    (36, -0.02, -0.4),
    (12, -0.1, 0.0),
    (20, 0.03, 0.0),
    (27, 0.0, -0.15),
];

/// Why a set of points cannot be triangulated.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum TriangulationError {
    TooFewPoints(usize),
    Duplicate(usize, usize),
    Collinear,
    BadCoordinate(usize),
    /// The upright triangles of the chosen topology overlap in (u, v).
    Overlap,
}

/// A linear function on a triangle: f = f0 + du (u - u0) + dv (v - v0).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Plane {
    pub origin: (f64, f64),
    pub f0: f64,
    pub du: f64,
    pub dv: f64,
}

impl Plane {
    #[inline(always)]
    pub(crate) fn at(&self, u: f64, v: f64) -> f64 {
        self.f0 + self.du * (u - self.origin.0) + self.dv * (v - self.origin.1)
    }
}

/// One triangle, counter-clockwise in (u, v).
#[derive(Clone, Debug)]
pub(crate) struct Triangle {
    pub v: [u32; 3],
    /// Vertex 0 and the rows of the inverse of [p1 - p0, p2 - p0]:
    /// (l1, l2) = inv * (p - p0), l0 = 1 - l1 - l2.
    origin: (f64, f64),
    inv: [f64; 4],
}

impl Triangle {
    fn new(v: [u32; 3], p: [(f64, f64); 3]) -> Triangle {
        let (a, b) = (p[1].0 - p[0].0, p[2].0 - p[0].0);
        let (c, d) = (p[1].1 - p[0].1, p[2].1 - p[0].1);
        let det = a * d - b * c;
        Triangle { v, origin: p[0], inv: [d / det, -b / det, -c / det, a / det] }
    }

    /// Barycentric coordinates of (u, v).
    #[inline(always)]
    pub(crate) fn barycentric(&self, u: f64, v: f64) -> [f64; 3] {
        let du = u - self.origin.0;
        let dv = v - self.origin.1;
        let l1 = self.inv[0] * du + self.inv[1] * dv;
        let l2 = self.inv[2] * du + self.inv[3] * dv;
        [1.0 - l1 - l2, l1, l2]
    }

    /// The vertices as indices.
    pub(crate) fn nodes(&self) -> [usize; 3] {
        self.v.map(|i| i as usize)
    }

    /// d(barycentric coordinate k)/du and /dv, constant on the triangle.
    pub(crate) fn gradient(&self) -> ([f64; 3], [f64; 3]) {
        let i = self.inv;
        ([-(i[0] + i[2]), i[0], i[2]], [-(i[1] + i[3]), i[1], i[3]])
    }

    /// The linear interpolant of the values f(node).
    pub(crate) fn plane(&self, f: impl Fn(usize) -> f64) -> Plane {
        let [f0, f1, f2] = self.v.map(|i| f(i as usize));
        let i = self.inv;
        Plane { origin: self.origin, f0, du: (f1 - f0) * i[0] + (f2 - f0) * i[2], dv: (f1 - f0) * i[1] + (f2 - f0) * i[3] }
    }
}

/// The triangles of a grid of points (u, v) = (log10 Teff, log10 g).
pub(crate) struct Triangulation {
    topology: Topology,
    points: Vec<(f64, f64)>,
    /// The upright triangles, which tile the region values are
    /// interpolated in.
    triangles: Vec<Triangle>,
    /// The topology's outer boundary, counter-clockwise (in the topology
    /// plane): values outside come from its nearest point.
    boundary: Vec<usize>,
    /// Triangles of the topology that fold over in (u, v) (none for a
    /// Delaunay topology), counter-clockwise in the topology plane.
    folded: Vec<[usize; 3]>,
    /// Whether the routine's node shifts were applied.
    shifted: bool,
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

impl Triangulation {
    /// Triangulate the points (u, v) with `topology`; `sims` names each
    /// point's simulation of Table 1, if any (the routine's node shifts
    /// apply when the points are exactly the paper's 37).
    pub(crate) fn new(points: &[(f64, f64)], sims: &[Option<u32>], topology: Topology) -> Result<Triangulation, TriangulationError> {
        check_points(points)?;
        let (plane, shifted) = match topology {
            Topology::Delaunay => (points.to_vec(), false),
            Topology::Routine => routine_plane(points, sims),
        };
        let (faces, boundary) = delaunay(&plane)?;
        let mut triangles = Vec::with_capacity(faces.len());
        let mut folded = Vec::new();
        for f in faces {
            let p = f.map(|i| points[i]);
            let o = robust::orient2d(coord(p[0]), coord(p[1]), coord(p[2]));
            if o > 0.0 {
                triangles.push(Triangle::new(f.map(|i| i as u32), p));
            } else if o < 0.0 {
                folded.push(f);
            }
        }
        check_tiling(points, &triangles)?;
        Ok(Triangulation { topology, points: points.to_vec(), triangles, boundary, folded, shifted })
    }

    /// The topology the triangles were chosen with.
    pub(crate) fn topology(&self) -> Topology {
        self.topology
    }

    /// True if the routine's node shifts for the paper's grid were applied.
    pub(crate) fn shifted(&self) -> bool {
        self.shifted
    }

    /// The points (u, v).
    pub(crate) fn points(&self) -> &[(f64, f64)] {
        &self.points
    }

    /// The upright triangles.
    pub(crate) fn triangles(&self) -> &[Triangle] {
        &self.triangles
    }

    /// The boundary, counter-clockwise.
    pub(crate) fn boundary(&self) -> &[usize] {
        &self.boundary
    }

    /// The folded triangles.
    pub(crate) fn folded(&self) -> &[[usize; 3]] {
        &self.folded
    }
}

fn coord(p: (f64, f64)) -> robust::Coord<f64> {
    robust::Coord { x: p.0, y: p.1 }
}

fn check_points(points: &[(f64, f64)]) -> Result<(), TriangulationError> {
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
    Ok(())
}

/// The routine's topology plane: (8 (u - 3), v), with its shifts when the
/// points are the paper's 37 simulations.
fn routine_plane(points: &[(f64, f64)], sims: &[Option<u32>]) -> (Vec<(f64, f64)>, bool) {
    let mut plane: Vec<(f64, f64)> = points.iter().map(|&(u, v)| (8.0 * (u - 3.0), v)).collect();
    let mut seen = [false; 37];
    let paper = points.len() == 37
        && sims.iter().all(|s| match s {
            Some(k @ 1..=37) if !seen[*k as usize - 1] => {
                seen[*k as usize - 1] = true;
                true
            }
            _ => false,
        });
    if paper {
        for &(sim, dx, dy) in &SHIFTS {
            if let Some(i) = sims.iter().position(|&s| s == Some(sim)) {
                plane[i].0 += dx;
                plane[i].1 += dy;
            }
        }
    }
    (plane, paper)
}

/// The Delaunay triangles of the plane (counter-clockwise there), and its
/// convex hull, counter-clockwise from its lowest index.
type Faces = (Vec<[usize; 3]>, Vec<usize>);

fn delaunay(plane: &[(f64, f64)]) -> Result<Faces, TriangulationError> {
    let mut dt = DelaunayTriangulation::<Vertex>::new();
    for (idx, &(u, v)) in plane.iter().enumerate() {
        dt.insert(Vertex { pos: Point2::new(u, v), idx }).map_err(|_| TriangulationError::BadCoordinate(idx))?;
    }
    if dt.num_inner_faces() == 0 {
        return Err(TriangulationError::Collinear);
    }
    let faces = dt.inner_faces().map(|f| f.vertices().map(|v| v.data().idx)).collect();
    let mut hull: Vec<usize> = dt.convex_hull().map(|e| e.from().data().idx).collect();
    // spade walks the hull with the outer face on the left (clockwise);
    // keep it counter-clockwise, starting from the lowest index.
    if signed_area(plane, &hull) < 0.0 {
        hull.reverse();
    }
    let start = (0..hull.len()).min_by_key(|&k| hull[k]).unwrap_or(0);
    hull.rotate_left(start);
    Ok((faces, hull))
}

/// The upright triangles must not overlap: their areas add up to that of
/// the convex hull of the points (which holds them all), to rounding.
fn check_tiling(points: &[(f64, f64)], triangles: &[Triangle]) -> Result<(), TriangulationError> {
    let area = |p: [(f64, f64); 3]| 0.5 * ((p[1].0 - p[0].0) * (p[2].1 - p[0].1) - (p[2].0 - p[0].0) * (p[1].1 - p[0].1));
    let total: f64 = triangles.iter().map(|t| area(t.v.map(|i| points[i as usize]))).sum();
    let hull = convex_hull(points);
    let expected = signed_area(points, &hull);
    if (total - expected).abs() <= 1e-9 * expected { Ok(()) } else { Err(TriangulationError::Overlap) }
}

/// The convex hull, counter-clockwise (Andrew's monotone chain, exact turns).
fn convex_hull(points: &[(f64, f64)]) -> Vec<usize> {
    let mut order: Vec<usize> = (0..points.len()).collect();
    order.sort_by(|&a, &b| points[a].0.total_cmp(&points[b].0).then(points[a].1.total_cmp(&points[b].1)));
    let turn = |a: usize, b: usize, c: usize| robust::orient2d(coord(points[a]), coord(points[b]), coord(points[c]));
    let chain = |it: &mut dyn Iterator<Item = usize>| {
        let mut h: Vec<usize> = Vec::new();
        for k in it {
            while h.len() >= 2 && turn(h[h.len() - 2], h[h.len() - 1], k) <= 0.0 {
                h.pop();
            }
            h.push(k);
        }
        h.pop();
        h
    };
    let mut hull = chain(&mut order.iter().copied());
    hull.extend(chain(&mut order.iter().rev().copied()));
    hull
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

    fn square() -> Vec<(f64, f64)> {
        vec![(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0), (0.4, 0.6)]
    }

    #[test]
    fn refuses_degenerate_sets() {
        let new = |p: &[(f64, f64)]| Triangulation::new(p, &vec![None; p.len()], Topology::Delaunay).err();
        assert_eq!(new(&[(0.0, 0.0), (1.0, 1.0)]), Some(TriangulationError::TooFewPoints(2)));
        assert_eq!(new(&[(0.0, 0.0), (1.0, 1.0), (2.0, 2.0), (3.0, 3.0)]), Some(TriangulationError::Collinear));
        assert_eq!(new(&[(0.0, 0.0), (1.0, 0.0), (0.0, 1.0), (1.0, 0.0)]), Some(TriangulationError::Duplicate(1, 3)));
        assert_eq!(new(&[(0.0, 0.0), (f64::NAN, 0.0), (0.0, 1.0)]), Some(TriangulationError::BadCoordinate(1)));
    }

    /// Four triangles around the inner point, each counter-clockwise, with
    /// barycentric coordinates that reproduce the point; the boundary is
    /// the square, counter-clockwise from node 0.
    #[test]
    fn a_square_with_a_point_inside() {
        for topology in Topology::ALL {
            let p = square();
            let t = Triangulation::new(&p, &[None; 5], topology).unwrap();
            assert_eq!(t.triangles().len(), 4);
            assert_eq!(t.boundary(), &[0, 1, 2, 3]);
            assert!(t.folded().is_empty());
            for tri in t.triangles() {
                let c = tri.nodes().map(|i| p[i]);
                assert!((c[1].0 - c[0].0) * (c[2].1 - c[0].1) - (c[2].0 - c[0].0) * (c[1].1 - c[0].1) > 0.0);
                let centre = ((c[0].0 + c[1].0 + c[2].0) / 3.0, (c[0].1 + c[1].1 + c[2].1) / 3.0);
                for l in tri.barycentric(centre.0, centre.1) {
                    assert!((l - 1.0 / 3.0).abs() < 1e-15);
                }
            }
        }
    }

    /// The routine's plane stretches u by 8 before the Delaunay test: for a
    /// rhombus tall in v and narrow in u, that makes the diagonal the other
    /// one. An affine stretch folds nothing: both stay upright.
    #[test]
    fn the_routine_plane_chooses_other_diagonals_and_folds_nothing() {
        let p = vec![(3.0, 0.0), (3.1, 0.5), (3.2, 0.0), (3.1, -0.5)];
        let raw = Triangulation::new(&p, &[None; 4], Topology::Delaunay).unwrap();
        let routine = Triangulation::new(&p, &[None; 4], Topology::Routine).unwrap();
        assert!(routine.folded().is_empty() && !routine.shifted() && routine.triangles().len() == 2);
        let edges = |t: &Triangulation| {
            let mut e: Vec<(usize, usize)> = t
                .triangles()
                .iter()
                .flat_map(|x| {
                    let n = x.nodes();
                    [0, 1, 2].map(|k| (n[k].min(n[(k + 1) % 3]), n[k].max(n[(k + 1) % 3])))
                })
                .collect();
            e.sort();
            e.dedup();
            e
        };
        assert!(edges(&raw).contains(&(0, 2)) && edges(&routine).contains(&(1, 3)), "{:?} {:?}", edges(&raw), edges(&routine));
    }
}
