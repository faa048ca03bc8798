//! The grid of simulations: its nodes, the quantities tabulated per node
//! (alpha and sigma_alpha; q(tau) in `hopf.rs`), and the triangles they are
//! interpolated on. q(tau) and T(tau) at a point are in `ttau.rs`.

use std::f64::consts::LN_10;
use std::path::Path;
use std::sync::Arc;

use crate::data::{self, Node};
use crate::error::{self, Error};
use crate::hopf::HopfTable;
use crate::cells::Record;
use crate::locate::{Locator, Probe, Weights};
use crate::located::{Interp, Location};
use crate::triangulation::{Plane, Topology, Triangulation, TriangulationError};

/// Where a grid came from.
#[derive(Clone, Debug, PartialEq)]
pub enum Source {
    /// The grid file `TtauFeH0.dat` of Trampedach et al. (2014), compiled
    /// into the library: the default.
    Embedded,
    /// Table 1 of Paper II, compiled in: alpha and sigma_alpha only.
    Table1,
    /// A data file in the layout of `TtauFeH0.dat`, by the path it was given.
    File(Arc<str>),
    /// Text parsed from memory, by the name it was given.
    Text(Arc<str>),
}

impl std::fmt::Display for Source {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Source::Embedded => f.write_str("the embedded TtauFeH0.dat"),
            Source::Table1 => f.write_str("the compiled-in Table 1"),
            Source::File(p) => write!(f, "file {p}"),
            Source::Text(n) => write!(f, "text {n}"),
        }
    }
}

/// A quantity tabulated per node and interpolated linearly across the grid.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Quantity {
    /// The mixing-length parameter.
    Alpha,
    /// Its standard deviation.
    Sigma,
}

impl Quantity {
    fn of(self, n: &Node) -> f64 {
        match self {
            Quantity::Alpha => n.alpha,
            Quantity::Sigma => n.sigma_alpha,
        }
    }
}

/// A triangulated grid of simulations with alpha, sigma_alpha and, when
/// loaded from a grid file, q(tau).
pub struct Grid {
    nodes: Vec<Node>,
    hopf: Option<HopfTable>,
    locator: Locator,
    /// Per triangle, alpha and sigma_alpha as planes in (u, v): the fast path
    /// of a point clear inside a triangle.
    planes: Vec<[Plane; 2]>,
    /// Per boundary edge (from boundary vertex k to k + 1), alpha and
    /// sigma_alpha at its two ends: the values outside.
    edge_values: Vec<[[f64; 2]; 2]>,
    source: Source,
    /// `source` as text, for messages made without allocating.
    source_text: Arc<str>,
    /// Index of the solar simulation (30), for the grid_solar relation.
    sun: Option<usize>,
    /// The text after the counts on line 1 of the data file, if any.
    title: Option<String>,
}

impl std::fmt::Debug for Grid {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Grid")
            .field("source", &self.source)
            .field("nodes", &self.nodes.len())
            .field("topology", &self.topology())
            .field("has_hopf", &self.hopf.is_some())
            .finish()
    }
}

/// The source name of the compiled-in Table 1 (see [`Grid::load`]).
const TABLE1_SOURCE: &str = "table1";

impl Grid {
    /// The grid file of Trampedach et al. (2014), `TtauFeH0.dat`, compiled
    /// into the library: alpha, sigma_alpha and q(tau) of the 37
    /// simulations, on the routine's triangles.
    pub fn embedded() -> Grid {
        Grid::build(data::text_lines(data::TTAU_FEH0), Source::Embedded).expect("the embedded TtauFeH0.dat loads")
    }

    /// Table 1 of Paper II, compiled in: alpha (three decimals) and
    /// sigma_alpha only, on the routine's triangles.
    pub fn table1() -> Grid {
        let nodes = data::parse_table1(data::TABLE1);
        Grid::assemble(nodes, None, Source::Table1, None, Topology::Routine).expect("Table 1 triangulates")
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

    /// The grid of a data source by its name, on the triangles of
    /// `topology`: None for the embedded `TtauFeH0.dat`, `table1`
    /// (case-insensitive, blanks around it ignored) for Table 1 of Paper II,
    /// anything else a file's path (a file named `table1` is `./table1`).
    /// The one rule for TTAU_INIT, TRAMPEDACH_DATA, the tool and Python.
    pub fn load(source: Option<&str>, topology: Topology) -> Result<Grid, Error> {
        let grid = match source {
            None => Grid::embedded(),
            Some(s) if s.trim().eq_ignore_ascii_case(TABLE1_SOURCE) => Grid::table1(),
            Some(path) => Grid::from_path(path)?,
        };
        if grid.topology() == topology { Ok(grid) } else { grid.with_topology(topology) }
    }

    /// The same grid on the triangles of another topology.
    pub fn with_topology(&self, topology: Topology) -> Result<Grid, Error> {
        Grid::assemble(self.nodes.clone(), self.hopf.clone(), self.source.clone(), self.title.clone(), topology)
            .map_err(|e| triangulation_error(&self.source_text, 0, e))
    }

    fn build(lines: impl Iterator<Item = data::Line>, source: Source) -> Result<Grid, Error> {
        let file: Arc<str> = match &source {
            Source::File(n) | Source::Text(n) => Arc::clone(n),
            Source::Embedded => "<embedded TtauFeH0.dat>".into(),
            Source::Table1 => "<Table 1>".into(),
        };
        let (nodes, columns, header) = data::parse_cds(lines, &file)?;
        let hopf = HopfTable::new(&columns).map_err(|(k, i, what)| {
            Error::parse(&file, columns.lines[i], format!("column {} (Teff = {}): {what}", k + 1, nodes[k].teff))
        })?;
        Grid::assemble(nodes, Some(hopf), source, header.title, Topology::Routine).map_err(|e| triangulation_error(&file, header.teff, e))
    }

    fn assemble(mut nodes: Vec<Node>, hopf: Option<HopfTable>, source: Source, title: Option<String>, topology: Topology) -> Result<Grid, TriangulationError> {
        name_simulations(&mut nodes);
        let sims: Vec<Option<u32>> = nodes.iter().map(|n| n.sim).collect();
        let locator = Locator::new(Triangulation::new(&coordinates(&nodes), &sims, topology)?);
        let planes = locator
            .triangulation()
            .triangles()
            .iter()
            .map(|t| [t.plane(|i| Quantity::Alpha.of(&nodes[i])), t.plane(|i| Quantity::Sigma.of(&nodes[i]))])
            .collect();
        let ring = locator.triangulation().boundary();
        let edge_values = (0..ring.len())
            .map(|k| {
                let (a, b) = (&nodes[ring[k]], &nodes[ring[(k + 1) % ring.len()]]);
                [Quantity::Alpha, Quantity::Sigma].map(|q| [q.of(a), q.of(b)])
            })
            .collect();
        let source_text = source.to_string().into();
        let sun = nodes.iter().position(|n| n.sim == Some(30));
        Ok(Grid { nodes, hopf, locator, planes, edge_values, source, source_text, sun, title })
    }

    /// The text after the counts on line 1 of the data file, if any (a
    /// synthetic test grid says so there).
    pub fn title(&self) -> Option<&str> {
        self.title.as_deref()
    }

    /// Where this grid came from.
    pub fn source(&self) -> &Source {
        &self.source
    }

    /// The topology of the triangles.
    pub fn topology(&self) -> Topology {
        self.locator.triangulation().topology()
    }

    /// The simulations, in the order of the source.
    pub fn nodes(&self) -> &[Node] {
        &self.nodes
    }

    /// The triangles values are interpolated on, counter-clockwise in
    /// (log10 Teff, log10 g), as triples of indices into [`Grid::nodes`].
    pub fn triangles(&self) -> Vec<[usize; 3]> {
        self.locator.triangulation().triangles().iter().map(|t| t.nodes()).collect()
    }

    /// The boundary whose nearest point gives the values outside the
    /// triangles: indices of nodes, in order. For a Delaunay topology it is
    /// the convex hull; for the routine's on the paper's grid it has the
    /// edge between simulations 3 and 12 where the hull has simulation 4.
    pub fn boundary(&self) -> &[usize] {
        self.locator.triangulation().boundary()
    }

    /// Triangles of the topology that fold over in (log10 Teff, log g) and
    /// so take no part in the interpolation (the routine's triangle of
    /// simulations 3, 4 and 12 on the paper's grid; none otherwise).
    pub fn folded(&self) -> &[[usize; 3]] {
        self.locator.triangulation().folded()
    }

    /// True if the routine's node shifts for the paper's 37 simulations
    /// chose the triangles.
    pub fn shifted(&self) -> bool {
        self.locator.triangulation().shifted()
    }

    /// True if q(tau) is available (loaded from a grid file).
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

    /// Point location on this grid.
    #[inline(always)]
    pub(crate) fn locator(&self) -> &Locator {
        &self.locator
    }

    /// The q(tau) table, if any, without building an error.
    #[inline(always)]
    pub(crate) fn hopf_if_any(&self) -> Option<&HopfTable> {
        self.hopf.as_ref()
    }

    /// The q(tau) table, or the error of a grid without one.
    pub(crate) fn hopf_table(&self) -> Result<&HopfTable, Error> {
        self.hopf.as_ref().ok_or_else(|| Error::NoHopfTable { source: Arc::clone(&self.source_text) })
    }

    /// Interpolation weights at (Teff in K, log g in cgs dex).
    #[inline(always)]
    pub(crate) fn weights(&self, teff: f64, log_g: f64) -> Result<(Weights, Location), Error> {
        let (teff, log_g) = error::check_point(teff, log_g)?;
        let w = self.locator.locate(teff, crate::fastlog::log10(teff), log_g);
        Ok((w, Location::of(teff, log_g, w.outside)))
    }

    /// A quantity at a point its cell's record places clear inside a
    /// triangle, from the triangle's plane: the path of most calls, kept
    /// short. Otherwise what [`Grid::value_after`] goes on from: u =
    /// log10 Teff (when Teff is valid) and the point's record, if it is in
    /// the table.
    #[inline(always)]
    pub(crate) fn value_first(&self, teff: f64, log_g: f64, q: Quantity) -> First<'_> {
        // Computed before teff is checked (no exception on any input), so
        // that the logarithm runs beside the table lookups: a point in the
        // table has a teff in log10_fast's range (the cell table is built
        // only for such a box), and value_after checks every other.
        let u = crate::fastlog::log10_in_range(teff);
        let Some((record, _)) = self.locator.record(teff, log_g) else { return First::Rest(u, None) };
        let (l, [a, b], clear) = record.sides(u, log_g);
        // Both triangles' planes, loaded before l is known, and the test of
        // the record after them: the choice is a select, not a load that
        // waits for the logarithm (measured: the test first, with the planes
        // behind it, is 10-15 % slower at random points inside, though it
        // saves 12 instructions).
        let (Some(pa), Some(pb)) = (self.planes.get(a as usize), self.planes.get(b as usize)) else { return First::Rest(u, Some(record)) };
        let (va, vb) = (pa[q as usize].at(u, log_g), pb[q as usize].at(u, log_g));
        if clear { First::Inside(if l >= 0.0 { va } else { vb }) } else { First::Rest(u, Some(record)) }
    }

    /// [`Grid::value_by_cells`] after [`Grid::value_first`] did not answer,
    /// from what it found: in an outside cell, the value at the nearest
    /// boundary point on the cell's few edges; the cell table's other
    /// answers (a cell of several triangles, beyond the table within the
    /// physical window); else None.
    #[inline(never)]
    pub(crate) fn value_after(&self, teff: f64, u: f64, record: Option<&Record>, log_g: f64, q: Quantity) -> Option<(f64, Option<(f64, f64)>)> {
        match record {
            Some(r) if r.outside_pair().is_some() => self.value_in_outside_cell(r, u, log_g, q).map(|(v, n)| (v, Some(n))),
            Some(r) => match self.locator.outside_by_record(r, u, log_g) {
                Some(w) => Some((self.weighted(&w, q)?, w.outside)),
                None => self.value_rest(u, Probe::Cell(r, r.me()), log_g, q),
            },
            // u was computed unchecked: teff is checked here.
            None => self.value_rest(crate::fastlog::log10_fast(teff)?, Probe::Beyond, log_g, q),
        }
    }

    /// The plane of triangle t at (u, v), without a panic.
    #[inline(always)]
    fn plane_value(&self, t: u32, u: f64, v: f64, q: Quantity) -> Option<f64> {
        Some(self.planes.get(t as usize)?.get(q as usize)?.at(u, v))
    }

    /// The value and the nearest boundary point of a point in an outside
    /// cell of one or two boundary edges (`record`, u = log10 Teff), as
    /// [`Grid::value_after`] gives them; None for any other record. Short
    /// enough to inline in a loop over points.
    #[inline(always)]
    pub(crate) fn value_in_outside_cell(&self, record: &Record, u: f64, log_g: f64, q: Quantity) -> Option<(f64, (f64, f64))> {
        let (k, s, nearest) = self.locator.outside_edge_by_record(record, u, log_g)?;
        Some((self.on_edge(k, s, q)?, nearest))
    }

    /// [`Grid::value_after`] beyond an outside cell.
    #[inline(always)]
    fn value_rest(&self, u: f64, p: Probe<'_>, log_g: f64, q: Quantity) -> Option<(f64, Option<(f64, f64)>)> {
        match self.locator.rest(p, u, log_g)? {
            Ok(t) => Some((self.plane_value(t, u, log_g, q)?, None)),
            // Outside (never clear inside a triangle): value_at's sum.
            Err(w) => Some((self.weighted(&w, q)?, w.outside)),
        }
    }

    /// A quantity where the cell table answers alone: clear inside a
    /// triangle (from its plane), or outside (at the nearest boundary point,
    /// which is returned as (log10 Teff, log g)). The values are those of
    /// [`Grid::value_general`], bit for bit. None for every other
    /// point, NaN, Inf and Teff <= 0 included.
    #[inline(always)]
    pub(crate) fn value_by_cells(&self, teff: f64, log_g: f64, q: Quantity) -> Option<(f64, Option<(f64, f64)>)> {
        match self.value_first(teff, log_g, q) {
            First::Inside(v) => Some((v, None)),
            First::Rest(u, record) => self.value_after(teff, u, record, log_g, q),
        }
    }

    /// A quantity: [`Grid::value_by_cells`], else the general path.
    #[inline(always)]
    pub(crate) fn value(&self, teff: f64, log_g: f64, q: Quantity) -> Result<Interp<f64>, Error> {
        match self.value_by_cells(teff, log_g, q) {
            Some((value, nearest)) => Ok(Interp { value, location: Location::of(teff, log_g, nearest) }),
            None => self.value_general(teff, log_g, q),
        }
    }

    /// A quantity by the general path, for a point [`Grid::value_by_cells`] did
    /// not answer (the C boundary calls this after its own fast path, so
    /// that the cell is not looked up twice more).
    #[inline(never)]
    pub(crate) fn value_general(&self, teff: f64, log_g: f64, q: Quantity) -> Result<Interp<f64>, Error> {
        let (w, location) = self.weights(teff, log_g)?;
        Ok(Interp { value: self.value_at(&w, teff, log_g, q), location })
    }

    /// The plane of triangle t at (Teff, log g), off the general path's way.
    #[cold]
    #[inline(never)]
    fn plane_at(&self, t: u32, teff: f64, log_g: f64, q: Quantity) -> f64 {
        self.planes[t as usize][q as usize].at(crate::fastlog::log10(teff), log_g)
    }

    /// A quantity with the weights of a point: from the plane of its
    /// triangle when it is clear inside one, as on the fast path (so that
    /// every path gives the same bits), else barycentric (at a node the
    /// weights are exactly (1, 0, 0): the tabulated value).
    #[inline(always)]
    fn value_at(&self, w: &Weights, teff: f64, log_g: f64, q: Quantity) -> f64 {
        if let Some(t) = w.clear_triangle() {
            return self.plane_at(t, teff, log_g, q);
        }
        match self.weighted(w, q) {
            Some(value) => value,
            None => panic!("a node of the weights is not in the grid"),
        }
    }

    /// The weighted sum of the nodes' quantity, without a panic (None for a
    /// node not in the grid: never).
    #[inline(always)]
    fn weighted(&self, w: &Weights, q: Quantity) -> Option<f64> {
        let mut values = [0.0; 3];
        for (value, &node) in values.iter_mut().zip(&w.nodes) {
            *value = q.of(self.nodes.get(node)?);
        }
        Some(weighted_sum(w.w, values))
    }

    /// The quantity at the point s along boundary edge k (its nodes' values
    /// kept per edge): what [`Grid::weighted`] gives for the weights of that
    /// boundary point, bit for bit.
    #[inline(always)]
    fn on_edge(&self, k: usize, s: f64, q: Quantity) -> Option<f64> {
        let [a, b] = *self.edge_values.get(k)?.get(q as usize)?;
        Some(weighted_sum([1.0 - s, s, 0.0], [a, b, b]))
    }

    /// Mixing-length parameter alpha at (Teff in K, log g in cgs dex).
    #[inline(always)]
    pub fn alpha(&self, teff: f64, log_g: f64) -> Result<Interp<f64>, Error> {
        self.value(teff, log_g, Quantity::Alpha)
    }

    /// Standard deviation of alpha at (Teff in K, log g in cgs dex).
    pub fn sigma_alpha(&self, teff: f64, log_g: f64) -> Result<Interp<f64>, Error> {
        self.value(teff, log_g, Quantity::Sigma)
    }

    /// Index of the solar simulation (30), if the grid has it.
    pub(crate) fn solar_node(&self) -> Option<usize> {
        self.sun
    }

    /// The source, as text for messages.
    pub(crate) fn source_text(&self) -> &Arc<str> {
        &self.source_text
    }

    /// alpha and its partial derivatives with respect to ln Teff and log g.
    /// They are constant inside a triangle; on an edge they are those of the
    /// lowest-numbered triangle that holds the point, at a node those of the
    /// lowest-numbered triangle at the node; outside, those of the boundary
    /// value along the nearest boundary edge (zero where that is a vertex).
    pub fn alpha_d(&self, teff: f64, log_g: f64) -> Result<Interp<AlphaD>, Error> {
        let (w, location) = self.weights(teff, log_g)?;
        let g = self.locator.gradient(&w);
        // The value ALPHA_INTERP gives, to the last bit.
        let alpha = self.value_at(&w, teff, log_g, Quantity::Alpha);
        let du: f64 = (0..3).map(|k| g.du[k] * self.nodes[g.nodes[k]].alpha).sum();
        let dv: f64 = (0..3).map(|k| g.dv[k] * self.nodes[g.nodes[k]].alpha).sum();
        Ok(Interp { value: AlphaD { alpha, dalpha_dln_teff: du / LN_10, dalpha_dlog_g: dv }, location })
    }
}

/// What [`Grid::value_first`] found.
pub(crate) enum First<'a> {
    /// Clear inside a triangle: the value.
    Inside(f64),
    /// Not: log10 Teff, computed unchecked (see [`Grid::value_after`]), and
    /// the point's record if it is in the cell table.
    Rest(f64, Option<&'a Record>),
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

/// The sum of weights times values, in one order for every path.
#[inline(always)]
fn weighted_sum(w: [f64; 3], values: [f64; 3]) -> f64 {
    (w[0] * values[0] + w[1] * values[1]) + w[2] * values[2]
}

/// (log10 Teff, log10 g) of each node: the coordinates values are
/// interpolated in, unscaled.
fn coordinates(nodes: &[Node]) -> Vec<(f64, f64)> {
    // The same log10 as every query, so that a node is found exactly.
    nodes.iter().map(|n| (crate::fastlog::log10(n.teff), n.log_g)).collect()
}

/// Attach Table 1 simulation numbers to nodes at the same (Teff, log g).
fn name_simulations(nodes: &mut [Node]) {
    let table = data::parse_table1(data::TABLE1);
    for n in nodes.iter_mut() {
        n.sim = table.iter().find(|t| same_simulation(t, n)).and_then(|t| t.sim);
    }
}

/// Two descriptions of the same simulation: Teff within 1 K (Table 1 cuts
/// the file's Teff to whole kelvin), log g within 0.001.
pub fn same_simulation(a: &Node, b: &Node) -> bool {
    (a.teff - b.teff).abs() <= 1.0 && (a.log_g - b.log_g).abs() <= 1e-3
}

fn triangulation_error(file: &Arc<str>, teff_line: usize, e: TriangulationError) -> Error {
    let message = match e {
        TriangulationError::TooFewPoints(n) => format!("{n} simulations: at least three are needed to triangulate"),
        TriangulationError::Duplicate(i, j) => format!("columns {} and {} are the same point (log10 Teff, log g)", i + 1, j + 1),
        TriangulationError::Collinear => "all simulations lie on one line in (log10 Teff, log g): no triangle can be formed".into(),
        TriangulationError::BadCoordinate(i) => format!("column {}: Teff or log g is not usable as a coordinate", i + 1),
        TriangulationError::Overlap => "the routine's triangles overlap in (log10 Teff, log g); use the delaunay triangulation".into(),
    };
    Error::parse(file, teff_line, message)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The planes of the fast path give the barycentric interpolant's values
    /// (computed here from the weights and the nodes' alphas) to rounding,
    /// and only for points clear inside; outside, the fast path gives the
    /// general path's value and location bit for bit.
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
            for q in [Quantity::Alpha, Quantity::Sigma] {
                let barycentric: f64 = (0..3).map(|k| w.w[k] * q.of(&grid.nodes[w.nodes[k]])).sum();
                match grid.value_by_cells(teff, log_g, q) {
                    Some((v, None)) => {
                        assert_eq!(location, Location::Inside);
                        worst = worst.max((v - barycentric).abs());
                        fast += 1;
                    }
                    Some((v, Some(nearest))) => {
                        assert_eq!(location, Location::of(teff, log_g, Some(nearest)));
                        assert_eq!(v.to_bits(), barycentric.to_bits(), "({teff}, {log_g})");
                        outside += 1;
                    }
                    None => {}
                }
            }
        }
        eprintln!("planes vs barycentric: worst {worst:e} over {fast} values");
        assert!(worst < 1e-14 && fast > 100_000 && outside > 10_000, "{worst} {fast} {outside}");
    }
}
