//! The grid of simulations: nodes, triangulation, and every quantity
//! interpolated on it.

use std::path::Path;
use std::sync::Arc;

use crate::data::{self, Node};
use crate::error::{self, Error};
use std::f64::consts::LN_10;

use crate::hopf::{Hopf, HopfTable};
use crate::relation::Relation;
use crate::triangulation::{Triangulation, TriangulationError, WeightGradient, Weights};
use crate::ttau::{Temperature, Ttau};

/// Where a grid came from.
#[derive(Clone, Debug, PartialEq)]
pub enum Source {
    /// Table 1 of the paper, compiled into the library (alpha and sigma only).
    Embedded,
    /// A data file in the layout of `TtauFeH0.dat`, by the path it was given.
    File(Arc<str>),
    /// Text parsed from memory, by the name it was given.
    Text(Arc<str>),
}

impl std::fmt::Display for Source {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Source::Embedded => f.write_str("the embedded Table 1"),
            Source::File(p) => write!(f, "file {p}"),
            Source::Text(n) => write!(f, "text {n}"),
        }
    }
}

/// A point outside the convex hull, and the hull point its values come from.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Outside {
    /// Requested effective temperature, K.
    pub teff: f64,
    /// Requested log10 g (cgs).
    pub log_g: f64,
    /// Nearest point of the hull boundary in (log10 Teff, log10 g): its Teff, K.
    pub nearest_teff: f64,
    /// ... and its log10 g (cgs).
    pub nearest_log_g: f64,
}

impl Outside {
    /// The point (Teff in K, log g) and its nearest hull point `nearest` in
    /// (log10 Teff, log g).
    pub(crate) fn new(teff: f64, log_g: f64, nearest: (f64, f64)) -> Outside {
        Outside { teff, log_g, nearest_teff: (nearest.0 * std::f64::consts::LN_10).exp(), nearest_log_g: nearest.1 }
    }
}

/// Whether a value was interpolated inside the grid or taken at the hull.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Location {
    /// Inside the convex hull of the simulations (or on its boundary).
    Inside,
    /// Outside: the value is that of the nearest hull point.
    Outside(Outside),
}

/// A value and where it was found.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Interp<T> {
    /// The value.
    pub value: T,
    /// Inside the grid, or outside and taken at the nearest hull point.
    pub location: Location,
}

impl<T> Interp<T> {
    /// True if (Teff, log g) was inside the convex hull.
    pub fn is_inside(&self) -> bool {
        self.location == Location::Inside
    }

    /// The value transformed, at the same location.
    pub fn map<U>(self, f: impl FnOnce(T) -> U) -> Interp<U> {
        Interp { value: f(self.value), location: self.location }
    }

    /// The value if the point was inside, else [`Error::Outside`].
    pub fn inside_only(self) -> Result<T, Error> {
        match self.location {
            Location::Inside => Ok(self.value),
            Location::Outside(o) => Err(o.into()),
        }
    }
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
    fn at(&self, u: f64, v: f64) -> f64 {
        self.f0 + self.du * (u - self.origin.0) + self.dv * (v - self.origin.1)
    }
}

/// A triangulated grid of simulations with alpha, sigma_alpha and, when
/// loaded from a data file, q(tau).
pub struct Grid {
    nodes: Vec<Node>,
    pub(crate) hopf: Option<HopfTable>,
    pub(crate) tri: Triangulation,
    /// Per triangle, alpha and sigma_alpha as planes in (u, v): the fast path
    /// of a point in a single-triangle cell.
    planes: Vec<[Plane; 2]>,
    source: Source,
    /// `source` as text, for messages made without allocating.
    source_text: Arc<str>,
    /// Index of the solar simulation (30), for the grid_solar relation.
    sun: Option<usize>,
    /// First line of the data file.
    title: Option<String>,
}

impl std::fmt::Debug for Grid {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Grid")
            .field("source", &self.source)
            .field("nodes", &self.nodes.len())
            .field("has_hopf", &self.hopf.is_some())
            .finish()
    }
}

impl Grid {
    /// Table 1 of the paper, compiled into the library: alpha and sigma_alpha
    /// only (q(tau) needs the data file).
    pub fn embedded() -> Grid {
        let nodes = data::parse_table1(data::TABLE1);
        let tri = Triangulation::new(&coordinates(&nodes)).expect("Table 1 triangulates");
        Grid::assemble(nodes, None, tri, Source::Embedded)
    }

    /// Read a data file in the layout of `TtauFeH0.dat`.
    pub fn from_path(path: impl AsRef<Path>) -> Result<Grid, Error> {
        let path = path.as_ref();
        let name: Arc<str> = path.display().to_string().into();
        let io = |message: String| Error::Io { file: Arc::clone(&name), message: message.into() };
        if path.is_dir() {
            return Err(io("is a directory, expected a file".into()));
        }
        let file = std::fs::File::open(path).map_err(|e| io(e.to_string()))?;
        let lines = data::reader_lines(std::io::BufReader::new(file), Arc::clone(&name));
        Grid::build(lines, Source::File(name))
    }

    /// Parse text in the layout of `TtauFeH0.dat`; `name` appears in messages.
    pub fn parse(text: &str, name: &str) -> Result<Grid, Error> {
        Grid::build(data::text_lines(text), Source::Text(name.into()))
    }

    fn build(lines: impl Iterator<Item = data::Line>, source: Source) -> Result<Grid, Error> {
        let file: Arc<str> = match &source {
            Source::File(n) | Source::Text(n) => Arc::clone(n),
            Source::Embedded => "<embedded>".into(),
        };
        let (mut nodes, columns, lines) = data::parse_cds(lines, &file)?;
        name_simulations(&mut nodes);
        let tri = Triangulation::new(&coordinates(&nodes)).map_err(|e| triangulation_error(&file, lines.teff, e))?;
        let hopf = HopfTable::new(&columns).map_err(|(k, i, what)| {
            Error::parse(&file, columns.lines[i], format!("column {} (Teff = {}): {what}", k + 1, nodes[k].teff))
        })?;
        let mut grid = Grid::assemble(nodes, Some(hopf), tri, source);
        grid.title = Some(lines.title);
        Ok(grid)
    }

    fn assemble(nodes: Vec<Node>, hopf: Option<HopfTable>, tri: Triangulation, source: Source) -> Grid {
        let source_text = source.to_string().into();
        let sun = nodes.iter().position(|n| n.sim == Some(30));
        let planes = (0..tri.triangles().len() as u32)
            .map(|t| [tri.plane(t, |i| nodes[i].alpha), tri.plane(t, |i| nodes[i].sigma_alpha)])
            .collect();
        Grid { nodes, hopf, tri, planes, source, source_text, sun, title: None }
    }

    /// The title line of the data file (None for the embedded table): a
    /// synthetic test grid says so there.
    pub fn title(&self) -> Option<&str> {
        self.title.as_deref()
    }

    /// Where this grid came from.
    pub fn source(&self) -> &Source {
        &self.source
    }

    /// The simulations, in the order of the source.
    pub fn nodes(&self) -> &[Node] {
        &self.nodes
    }

    /// The Delaunay triangles of (log10 Teff, log10 g), as counter-clockwise
    /// triples of indices into [`Grid::nodes`].
    pub fn triangles(&self) -> Vec<[usize; 3]> {
        self.tri.triangles()
    }

    /// Indices of the nodes on the convex hull, counter-clockwise in
    /// (log10 Teff, log10 g).
    pub fn hull(&self) -> &[usize] {
        self.tri.hull()
    }

    /// True if q(tau) is available (loaded from a data file).
    pub fn has_hopf(&self) -> bool {
        self.hopf.is_some()
    }

    /// The tabulated log10 tau of the Hopf functions, if loaded.
    pub fn log_tau(&self) -> Option<&[f64]> {
        self.hopf.as_ref().map(|h| h.log_tau())
    }

    /// Tabulated q of node `k` at [`Grid::log_tau`], if loaded.
    pub fn q_column(&self, k: usize) -> Option<&[f64]> {
        self.hopf.as_ref().map(|h| h.column(k))
    }

    /// Interpolation weights at (Teff in K, log g in cgs dex).
    #[inline(always)]
    pub(crate) fn weights(&self, teff: f64, log_g: f64) -> Result<(Weights, Location), Error> {
        let (teff, log_g) = error::check_point(teff, log_g)?;
        let w = self.tri.locate_teff(teff, crate::fastlog::log10(teff), log_g);
        let location = match w.outside {
            None => Location::Inside,
            Some(nearest) => Location::Outside(Outside::new(teff, log_g, nearest)),
        };
        Ok((w, location))
    }

    /// alpha (plane 0) or sigma (plane 1) at a point clear inside a
    /// triangle by its cell's record alone: the path of most calls, kept
    /// short. None for any other point, NaN, Inf and Teff <= 0 included.
    #[inline(always)]
    pub(crate) fn plane_value(&self, teff: f64, log_g: f64, plane: usize) -> Option<f64> {
        let u = crate::fastlog::log10_fast(teff)?;
        let t = self.tri.clear_triangle(teff, u, log_g)?;
        Some(self.planes.get(t as usize)?.get(plane)?.at(u, log_g))
    }

    /// alpha (plane 0) or sigma (plane 1) where the cell table answers
    /// alone: clear inside a triangle (from its plane), or outside the hull
    /// (at the nearest hull point, which is returned as (log10 Teff, log g)).
    /// The values are those of [`Grid::node_value_located`], bit for bit.
    /// None for every other point, NaN, Inf and Teff <= 0 included.
    #[inline(always)]
    pub(crate) fn value_fast(&self, teff: f64, log_g: f64, plane: usize) -> Option<(f64, Option<(f64, f64)>)> {
        let u = crate::fastlog::log10_fast(teff)?;
        match self.tri.locate_fast(teff, u, log_g)? {
            Ok(t) => Some((self.planes.get(t as usize)?.get(plane)?.at(u, log_g), None)),
            // Outside (never clear inside a triangle): value_at's sum.
            Err(w) => Some((self.weighted(&w, plane)?, w.outside)),
        }
    }

    /// alpha (plane 0) or sigma (plane 1): [`Grid::value_fast`], else the
    /// general path.
    #[inline(always)]
    pub(crate) fn node_value(&self, teff: f64, log_g: f64, plane: usize) -> Result<Interp<f64>, Error> {
        match self.value_fast(teff, log_g, plane) {
            Some((value, None)) => Ok(Interp { value, location: Location::Inside }),
            Some((value, Some(nearest))) => Ok(Interp { value, location: Location::Outside(Outside::new(teff, log_g, nearest)) }),
            None => self.node_value_located(teff, log_g, plane),
        }
    }

    /// alpha (plane 0) or sigma (plane 1) by the general path, for a point
    /// [`Grid::value_fast`] did not answer (the C boundary calls this after
    /// its own fast path, so that the cell is not looked up twice more).
    #[inline(never)]
    pub(crate) fn node_value_located(&self, teff: f64, log_g: f64, plane: usize) -> Result<Interp<f64>, Error> {
        let (w, location) = self.weights(teff, log_g)?;
        Ok(Interp { value: self.value_at(&w, teff, log_g, plane), location })
    }

    /// The plane of triangle t at (Teff, log g), off the general path's way.
    #[cold]
    #[inline(never)]
    fn plane_at(&self, t: u32, teff: f64, log_g: f64, plane: usize) -> f64 {
        self.planes[t as usize][plane].at(crate::fastlog::log10(teff), log_g)
    }

    /// alpha (plane 0) or sigma (plane 1) with the weights of a point: from
    /// the plane of its triangle when it is clear inside one, as on the fast
    /// path (so that every path gives the same bits), else barycentric (at a
    /// node the weights are exactly (1, 0, 0): the tabulated value).
    #[inline(always)]
    fn value_at(&self, w: &Weights, teff: f64, log_g: f64, plane: usize) -> f64 {
        if let Some(t) = w.clear_triangle() {
            return self.plane_at(t, teff, log_g, plane);
        }
        match self.weighted(w, plane) {
            Some(value) => value,
            None => panic!("a node of the weights is not in the grid"),
        }
    }

    /// The weighted sum of the nodes' alpha (plane 0) or sigma (plane 1),
    /// without a panic (None for a node not in the grid: never).
    #[inline(always)]
    fn weighted(&self, w: &Weights, plane: usize) -> Option<f64> {
        let f = |n: &Node| if plane == 0 { n.alpha } else { n.sigma_alpha };
        let mut terms = [0.0; 3];
        for (term, (&weight, &node)) in terms.iter_mut().zip(w.w.iter().zip(&w.nodes)) {
            *term = weight * f(self.nodes.get(node)?);
        }
        Some(terms.into_iter().sum())
    }

    /// Mixing-length parameter alpha at (Teff in K, log g in cgs dex).
    #[inline(always)]
    pub fn alpha(&self, teff: f64, log_g: f64) -> Result<Interp<f64>, Error> {
        self.node_value(teff, log_g, 0)
    }

    /// Standard deviation of alpha at (Teff in K, log g in cgs dex).
    pub fn sigma_alpha(&self, teff: f64, log_g: f64) -> Result<Interp<f64>, Error> {
        self.node_value(teff, log_g, 1)
    }

    pub(crate) fn hopf_table(&self) -> Result<&HopfTable, Error> {
        self.hopf.as_ref().ok_or_else(|| Error::NoHopfTable { source: Arc::clone(&self.source_text) })
    }

    /// How the weights of a point change across the grid.
    pub(crate) fn weight_gradient(&self, w: &Weights) -> WeightGradient {
        self.tri.gradient(w)
    }

    /// The weights that give node `i` exactly.
    pub(crate) fn node_weights(&self, i: usize) -> Weights {
        self.tri.node_weights(i)
    }

    /// Index of the solar simulation (30), if the grid has it.
    pub(crate) fn solar_node(&self) -> Option<usize> {
        self.sun
    }

    /// The source, as text for messages.
    pub(crate) fn source_text(&self) -> &Arc<str> {
        &self.source_text
    }

    /// q(tau) and dq/dtau at (Teff in K, log g in cgs dex) and Rosseland
    /// optical depth tau > 0, interpolated in the grid. Beyond the table q
    /// is held at its end value and dq/dtau = 0.
    #[inline]
    pub fn hopf_q(&self, teff: f64, log_g: f64, tau: f64) -> Result<Interp<Hopf>, Error> {
        self.ttau(Relation::Grid).hopf_q(teff, log_g, tau)
    }

    /// [`Grid::hopf_q`] at many depths `tau` for one (Teff, log g), located once.
    pub fn hopf_q_many(&self, teff: f64, log_g: f64, tau: &[f64], q: &mut [f64], dq_dtau: &mut [f64]) -> Result<Location, Error> {
        self.ttau(Relation::Grid).hopf_q_many(teff, log_g, tau, q, dq_dtau)
    }

    /// T (K) and dT/dtau from T^4 = (3/4) Teff^4 [tau + q(tau)], q from the grid.
    #[inline]
    pub fn t_of_tau(&self, teff: f64, log_g: f64, tau: f64) -> Result<Interp<Temperature>, Error> {
        self.ttau(Relation::Grid).t_of_tau(teff, log_g, tau)
    }

    /// The Rosseland optical depth at which the grid's T(tau) relation gives
    /// T (K). [`Error::NoSolution`] for T at or below T(tau -> 0).
    pub fn tau_of_t(&self, teff: f64, log_g: f64, t: f64) -> Result<Interp<f64>, Error> {
        self.ttau(Relation::Grid).tau_of_t(teff, log_g, t)
    }

    /// tau_eff, where T = Teff: tau_eff + q(tau_eff) = 4/3.
    pub fn tau_eff(&self, teff: f64, log_g: f64) -> Result<Interp<f64>, Error> {
        self.tau_of_t(teff, log_g, teff)
    }

    /// alpha and its partial derivatives with respect to ln Teff and log g.
    /// They are constant inside a triangle; on an edge they are those of the
    /// lowest-numbered triangle that holds the point, at a node those of the
    /// lowest-numbered triangle at the node; outside, those of the hull value
    /// along the nearest hull edge (zero where that is a hull vertex).
    pub fn alpha_d(&self, teff: f64, log_g: f64) -> Result<Interp<AlphaD>, Error> {
        let (w, location) = self.weights(teff, log_g)?;
        let g = self.tri.gradient(&w);
        // The value ALPHA_INTERP gives, to the last bit.
        let alpha = self.value_at(&w, teff, log_g, 0);
        let du: f64 = (0..3).map(|k| g.du[k] * self.nodes[g.nodes[k]].alpha).sum();
        let dv: f64 = (0..3).map(|k| g.dv[k] * self.nodes[g.nodes[k]].alpha).sum();
        Ok(Interp { value: AlphaD { alpha, dalpha_dln_teff: du / LN_10, dalpha_dlog_g: dv }, location })
    }

    /// The T(tau) relation `relation` on this grid: q(tau), T(tau) and
    /// tau(T) as that relation gives them.
    pub fn ttau(&self, relation: Relation) -> Ttau<'_> {
        Ttau::new(self, relation)
    }
}

/// alpha and its partial derivatives.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AlphaD {
    /// Mixing-length parameter.
    pub alpha: f64,
    /// d alpha / d ln Teff.
    pub dalpha_dln_teff: f64,
    /// d alpha / d log10 g.
    pub dalpha_dlog_g: f64,
}

/// (log10 Teff, log10 g) of each node: the paper's triangulation coordinates, unscaled.
fn coordinates(nodes: &[Node]) -> Vec<(f64, f64)> {
    // The same log10 as every query, so that a node is found exactly.
    nodes.iter().map(|n| (crate::fastlog::log10(n.teff), n.log_g)).collect()
}

/// Attach Table 1 simulation numbers to file nodes at the same (Teff, log g).
fn name_simulations(nodes: &mut [Node]) {
    let table = data::parse_table1(data::TABLE1);
    for n in nodes.iter_mut() {
        n.sim = table.iter().find(|t| same_simulation(t, n)).and_then(|t| t.sim);
    }
}

/// Two descriptions of the same simulation: Teff within 0.5 K, log g within 5e-4.
pub fn same_simulation(a: &Node, b: &Node) -> bool {
    (a.teff - b.teff).abs() <= 0.5 && (a.log_g - b.log_g).abs() <= 5e-4
}

fn triangulation_error(file: &Arc<str>, teff_line: usize, e: TriangulationError) -> Error {
    let message = match e {
        TriangulationError::TooFewPoints(n) => format!("{n} simulations: at least three are needed to triangulate"),
        TriangulationError::Duplicate(i, j) => format!("columns {} and {} are the same point (log10 Teff, log g)", i + 1, j + 1),
        TriangulationError::Collinear => "all simulations lie on one line in (log10 Teff, log g): no triangle can be formed".into(),
        TriangulationError::BadCoordinate(i) => format!("column {}: Teff or log g is not usable as a coordinate", i + 1),
    };
    Error::parse(file, teff_line, message)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The planes of the fast path give the barycentric interpolant's values
    /// (the general path's) to rounding, and only for points clear inside;
    /// outside, the fast path gives the general path's value and location.
    #[test]
    fn planes_equal_the_barycentric_interpolant() {
        let grid = Grid::embedded();
        let mut rng = crate::TestRng(0x0DDB_1A5E_5BAD_5EED);
        let mut next = || rng.next();
        let (mut worst, mut fast, mut outside) = (0.0f64, 0, 0);
        for _ in 0..200_000 {
            let teff = 10f64.powf(3.6 + 0.26 * next());
            let log_g = 2.1 + 2.8 * next();
            let (w, location) = grid.weights(teff, log_g).unwrap();
            for (plane, f) in [(0, (|n: &Node| n.alpha) as fn(&Node) -> f64), (1, |n: &Node| n.sigma_alpha)] {
                let general: f64 = (0..3).map(|k| w.w[k] * f(&grid.nodes[w.nodes[k]])).sum();
                match grid.value_fast(teff, log_g, plane) {
                    Some((v, None)) => {
                        assert_eq!(location, Location::Inside);
                        worst = worst.max((v - general).abs());
                        fast += 1;
                    }
                    // Outside: the same weights, the same sum.
                    Some((v, Some(nearest))) => {
                        assert_eq!(location, Location::Outside(Outside::new(teff, log_g, nearest)));
                        assert_eq!(v.to_bits(), general.to_bits(), "({teff}, {log_g})");
                        outside += 1;
                    }
                    None => {}
                }
            }
        }
        eprintln!("planes vs barycentric: worst {worst:e} over {fast} values");
        assert!(worst < 1e-14 && fast > 100_000 && outside > 10_000, "{worst} {fast} {outside}");
    }

    /// The paper triangulates log10 Teff and log10 g as they are. Rescaling
    /// the axes first gives other triangles and other interpolated alphas:
    /// this measures by how much (README, Method).
    #[test]
    fn triangulating_rescaled_coordinates_changes_alpha() {
        let grid = Grid::embedded();
        let p = coordinates(&grid.nodes);
        let range = |k: usize| {
            let v = p.iter().map(|q| if k == 0 { q.0 } else { q.1 });
            let (lo, hi) = v.fold((f64::INFINITY, f64::NEG_INFINITY), |a, x| (a.0.min(x), a.1.max(x)));
            (lo, hi)
        };
        let ((u0, u1), (v0, v1)) = (range(0), range(1));
        let scale = (v1 - v0) / (u1 - u0);
        let scaled: Vec<(f64, f64)> = p.iter().map(|q| (q.0 * scale, q.1)).collect();
        let other = Triangulation::new(&scaled).unwrap();
        assert_ne!(other.triangles().len(), 0);
        let (mut worst, mut sum2, mut n) = (0.0f64, 0.0, 0);
        for i in 0..=200 {
            for j in 0..=200 {
                let (u, v) = (u0 + (u1 - u0) * i as f64 / 200.0, v0 + (v1 - v0) * j as f64 / 200.0);
                let a = grid.tri.locate(u, v);
                if a.outside.is_some() {
                    continue;
                }
                let b = other.locate(u * scale, v);
                let f = |w: &Weights| (0..3).map(|k| w.w[k] * grid.nodes[w.nodes[k]].alpha).sum::<f64>();
                let d = (f(&a) - f(&b)).abs();
                worst = worst.max(d);
                sum2 += d * d;
                n += 1;
            }
        }
        let rms = (sum2 / n as f64).sqrt();
        eprintln!("log10 Teff scaled by {scale:.2}: alpha changes by up to {worst:.3}, rms {rms:.4}, over {n} points");
        assert!(worst > 0.05, "the choice of coordinates matters: {worst}");
    }
}
