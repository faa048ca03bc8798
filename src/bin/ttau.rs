//! `ttau`: look at the grid before you link it.
//!
//!     ttau alpha TEFF LOGG              alpha and sigma_alpha
//!     ttau q TEFF LOGG TAU...           q(tau) and dq/dtau
//!     ttau t TEFF LOGG TAU...           T(tau) and dT/dtau
//!     ttau tau-eff TEFF LOGG            tau where T = Teff
//!     ttau grid                         the nodes, the triangles, the boundary
//!     ttau map [--quantity alpha|sigma_alpha|tau_eff] [--track FILE]... [--compare] --out FILE.svg|FILE.png
//!     ttau profile TEFF LOGG [TEFF LOGG]... --out FILE.svg|FILE.png
//!
//! Options: `--data PATH|table1` (else TRAMPEDACH_DATA, else the embedded
//! TtauFeH0.dat), `--triangulation routine|delaunay` (else
//! TRAMPEDACH_TRIANGULATION, else routine), `--relation NAME` (else
//! TRAMPEDACH_TTAU, else grid). Built with
//! `cargo build --release --features tool`; the library does not depend on it.
//! Text is drawn with the DejaVu Sans font compiled in (assets/fonts), so
//! the tool needs no font library of the system.

use std::process::ExitCode;

use plotters::coord::Shift;
use plotters::prelude::*;
use trampedach::{Error, Grid, Interp, Location, Relation, Topology};

const USAGE: &str = "usage:
  ttau alpha TEFF LOGG
  ttau q TEFF LOGG TAU...
  ttau t TEFF LOGG TAU...
  ttau tau-eff TEFF LOGG
  ttau grid
  ttau map [--quantity alpha|sigma_alpha|tau_eff] [--track FILE]... [--compare] --out FILE.svg|FILE.png
  ttau profile TEFF LOGG [TEFF LOGG]... --out FILE.svg|FILE.png
options: --data PATH|table1 (else TRAMPEDACH_DATA, else the embedded TtauFeH0.dat;
                             table1: Table 1 of the paper, alpha and sigma only)
         --triangulation routine|delaunay (else TRAMPEDACH_TRIANGULATION, else routine)
         --relation NAME (grid, grid_solar, trampedach_solar, eddington, krishna_swamy, val_c;
                          else TRAMPEDACH_TTAU, else grid)
         --track FILE: lines of Teff LOGG, drawn over the map (a blank line starts a new track)
         --compare: the map on the routine's triangles and on the Delaunay ones, side by side
         --help, --version
Teff in K, LOGG = log10 g in cgs, TAU the Rosseland optical depth.";

/// What `run` wants printed on the way out.
enum Exit {
    /// Usage and the like: to stdout, status 0.
    Print(String),
    /// A usage error: one line to stderr and a hint, status 2.
    Usage(String),
    /// Nothing to work with (the data file, say): its message, status 1.
    Fail(String),
}

impl From<String> for Exit {
    fn from(s: String) -> Exit {
        Exit::Usage(s)
    }
}

impl From<&str> for Exit {
    fn from(s: &str) -> Exit {
        Exit::Usage(s.to_string())
    }
}

struct Options {
    data: Option<String>,
    triangulation: Option<String>,
    relation: Option<String>,
    quantity: String,
    out: Option<String>,
    tracks: Vec<String>,
    compare: bool,
    words: Vec<String>,
}

fn parse_options(args: Vec<String>) -> Result<Options, Exit> {
    let mut o = Options { data: None, triangulation: None, relation: None, quantity: "alpha".into(), out: None, tracks: Vec::new(), compare: false, words: Vec::new() };
    let mut it = args.into_iter();
    while let Some(a) = it.next() {
        let mut value = |name: &str| it.next().ok_or_else(|| Exit::Usage(format!("{name} needs a value")));
        match a.as_str() {
            "--data" => o.data = Some(value("--data")?),
            "--triangulation" => o.triangulation = Some(value("--triangulation")?),
            "--relation" => o.relation = Some(value("--relation")?),
            "--quantity" => o.quantity = value("--quantity")?,
            "--out" => o.out = Some(value("--out")?),
            "--track" => o.tracks.push(value("--track")?),
            "--compare" => o.compare = true,
            "-h" | "--help" => return Err(Exit::Print(USAGE.to_string())),
            "-V" | "--version" => return Err(Exit::Print(format!("ttau {} (trampedach)", env!("CARGO_PKG_VERSION")))),
            s if s.starts_with('-') && s.parse::<f64>().is_err() => return Err(Exit::Usage(format!("unknown option '{s}'"))),
            _ => o.words.push(a),
        }
    }
    Ok(o)
}

fn number(word: Option<&String>, what: &str) -> Result<f64, String> {
    let w = word.ok_or_else(|| format!("missing {what}"))?;
    w.parse().map_err(|_| format!("{what}: '{w}' is not a number"))
}

/// An option's value, else the environment variable's, if not blank.
fn chosen(option: &Option<String>, variable: &str) -> Option<String> {
    option.clone().or_else(|| std::env::var(variable).ok().filter(|v| !v.trim().is_empty()))
}

fn load(o: &Options) -> Result<Grid, Exit> {
    let fail = |e: Error| Exit::Fail(format!("IERR {}: {e}", e.code()));
    let topology = match chosen(&o.triangulation, "TRAMPEDACH_TRIANGULATION") {
        Some(n) => Topology::from_name(&n).map_err(|e| Exit::Usage(format!("IERR {}: {e}", e.code())))?,
        None => Topology::Routine,
    };
    Grid::load(chosen(&o.data, "TRAMPEDACH_DATA").as_deref(), topology).map_err(fail)
}

fn relation(o: &Options) -> Result<Relation, String> {
    match chosen(&o.relation, "TRAMPEDACH_TTAU") {
        Some(n) => Relation::from_name(&n).map_err(|e| format!("IERR {}: {e}", e.code())),
        None => Ok(Relation::Grid),
    }
}

/// "IERR n: what it means" for a result.
fn meaning<T>(r: &Result<Interp<T>, Error>, uses_grid: bool) -> String {
    match r {
        Ok(Interp { location: Location::Inside, .. }) if uses_grid => "IERR 0: inside the grid".into(),
        Ok(Interp { location: Location::Inside, .. }) => "IERR 0: success".into(),
        Ok(Interp { location: Location::Outside(o), .. }) => format!(
            "IERR 1: outside the grid, value of the nearest boundary point (Teff = {:.1} K, log g = {:.4})",
            o.nearest_teff(),
            o.nearest_log_g()
        ),
        Err(e) => format!("IERR {}: {e}", e.code()),
    }
}

/// A line of output into the buffer (printed at the end: no panic on a closed pipe).
macro_rules! say {
    ($out:expr, $($arg:tt)*) => {{
        use std::fmt::Write as _;
        let _ = writeln!($out, $($arg)*);
    }};
}

/// What a command needs: the options, the grid, the relation.
struct Context<'a> {
    o: &'a Options,
    grid: &'a Grid,
    relation: Relation,
}

impl Context<'_> {
    fn point(&self) -> Result<(f64, f64), String> {
        Ok((number(self.o.words.get(1), "TEFF")?, number(self.o.words.get(2), "LOGG")?))
    }
    fn uses_grid(&self) -> bool {
        self.relation == Relation::Grid
    }
}

/// Runs the command; true if some value had a negative IERR.
fn run(args: Vec<String>, out: &mut String) -> Result<ExitCode, Exit> {
    let o = parse_options(args)?;
    let Some(command) = o.words.first().cloned() else { return Err("no command given".into()) };
    let grid = load(&o)?;
    let c = Context { o: &o, grid: &grid, relation: relation(&o)? };
    let failed = match command.as_str() {
        "alpha" => alpha(&c, out)?,
        "q" | "t" => depths(&c, command == "q", out)?,
        "tau-eff" => tau_eff(&c, out)?,
        "grid" => {
            print_grid(&grid, out);
            false
        }
        "map" => map(&c, out)?,
        "profile" => profile(&c, out)?,
        other => return Err(format!("unknown command '{other}'").into()),
    };
    Ok(if failed { ExitCode::from(1) } else { ExitCode::SUCCESS })
}

fn alpha(c: &Context, out: &mut String) -> Result<bool, Exit> {
    let (teff, log_g) = c.point()?;
    let (a, s) = (c.grid.alpha(teff, log_g), c.grid.sigma_alpha(teff, log_g));
    match (&a, &s) {
        (Ok(a), Ok(s)) => say!(out, "alpha = {:.8}  sigma_alpha = {:.8}  ({})", a.value, s.value, meaning(&Ok::<_, Error>(*a), true)),
        _ => say!(out, "{}", meaning(&a, true)),
    }
    Ok(a.is_err())
}

/// q or T at each TAU given.
fn depths(c: &Context, q: bool, out: &mut String) -> Result<bool, Exit> {
    let (teff, log_g) = c.point()?;
    if c.o.words.len() < 4 {
        return Err("give at least one TAU".into());
    }
    let ttau = c.grid.ttau(c.relation);
    say!(out, "# relation {}, Teff = {teff} K, log g = {log_g}", c.relation.name());
    let mut failed = false;
    for w in &c.o.words[3..] {
        let tau = number(Some(w), "TAU")?;
        let r = if q {
            ttau.hopf_q(teff, log_g, tau).map(|h| h.map(|v| format!("q = {:.10}  dq/dtau = {:.6e}", v.q, v.dq_dtau)))
        } else {
            ttau.t_of_tau(teff, log_g, tau).map(|h| h.map(|v| format!("T = {:.4} K  dT/dtau = {:.6e} K", v.t, v.dt_dtau)))
        };
        failed |= r.is_err();
        match &r {
            Ok(v) => say!(out, "tau = {tau:<12e} {}  ({})", v.value, meaning(&r, c.uses_grid())),
            Err(Error::InvalidArgument { name: "tau", .. }) => say!(out, "tau = {tau:<12e} {}", meaning(&r, c.uses_grid())),
            // Not about this depth (no data, a bad point): said once.
            Err(_) => {
                say!(out, "{}", meaning(&r, c.uses_grid()));
                break;
            }
        }
    }
    Ok(failed)
}

fn tau_eff(c: &Context, out: &mut String) -> Result<bool, Exit> {
    let (teff, log_g) = c.point()?;
    let r = c.grid.ttau(c.relation).tau_eff(teff, log_g);
    match &r {
        Ok(t) => say!(out, "tau_eff = {:.10}  (relation {}; {})", t.value, c.relation.name(), meaning(&r, c.uses_grid())),
        Err(_) => say!(out, "{}", meaning(&r, c.uses_grid())),
    }
    Ok(r.is_err())
}

fn map(c: &Context, out: &mut String) -> Result<bool, Exit> {
    let file = c.o.out.as_deref().ok_or("map needs --out FILE.svg or FILE.png")?;
    let quantity = Quantity::parse(&c.o.quantity)?;
    if !(file.ends_with(".svg") || file.ends_with(".png")) {
        return Err(format!("{file}: the file name must end in .svg or .png").into());
    }
    let tracks = c.o.tracks.iter().map(|f| read_track(f)).collect::<Result<Vec<_>, Exit>>()?;
    let other;
    let grids: Vec<&Grid> = if c.o.compare {
        let flip = match c.grid.topology() {
            Topology::Routine => Topology::Delaunay,
            Topology::Delaunay => Topology::Routine,
        };
        other = c.grid.with_topology(flip).map_err(|e| Exit::Fail(format!("IERR {}: {e}", e.code())))?;
        let mut g = vec![c.grid, &other];
        g.sort_by_key(|g| g.topology() != Topology::Routine);
        g
    } else {
        vec![c.grid]
    };
    let size = if c.o.compare { (1500, 640) } else { (900, 640) };
    match render(file, size, Plot::Map(&grids, c.relation, quantity, &tracks)) {
        Ok(missing) => {
            say!(out, "wrote {file} ({} of {})", quantity.label(), describe(c.grid));
            Ok(missing)
        }
        Err(e) => {
            say!(out, "{e}");
            Ok(true)
        }
    }
}

fn profile(c: &Context, out: &mut String) -> Result<bool, Exit> {
    let file = c.o.out.as_deref().ok_or("profile needs --out FILE.svg or FILE.png")?;
    let words = &c.o.words[1..];
    if words.is_empty() || words.len() % 2 != 0 {
        return Err("give TEFF LOGG, or several pairs".into());
    }
    let stars: Vec<(f64, f64)> = words.chunks(2).map(|p| Ok((number(Some(&p[0]), "TEFF")?, number(Some(&p[1]), "LOGG")?))).collect::<Result<_, String>>()?;
    render(file, (900, 600), Plot::Profile(c.grid, &stars))?;
    let list: Vec<String> = stars.iter().map(|(t, g)| format!("Teff = {t} K, log g = {g}")).collect();
    say!(out, "wrote {file} (q(tau) at {})", list.join("; "));
    Ok(false)
}

/// A track: lines of `Teff log_g` (K, cgs), `#` comments; a blank line
/// starts a new segment. Its name is the file's stem.
struct Track {
    name: String,
    segments: Vec<Vec<(f64, f64)>>,
}

fn read_track(path: &str) -> Result<Track, Exit> {
    let text = std::fs::read_to_string(path).map_err(|e| Exit::Fail(format!("{path}: {e}")))?;
    let mut segments: Vec<Vec<(f64, f64)>> = vec![Vec::new()];
    for (k, line) in text.lines().enumerate() {
        let line = line.split('#').next().unwrap_or("").trim();
        if line.is_empty() {
            if segments.last().is_some_and(|s| !s.is_empty()) {
                segments.push(Vec::new());
            }
            continue;
        }
        let f: Vec<f64> = line.split_whitespace().take(2).map(str::parse).collect::<Result<_, _>>().map_err(|_| Exit::Fail(format!("{path}, line {}: expected Teff and log g", k + 1)))?;
        match f.as_slice() {
            [t, g] if *t > 0.0 && t.is_finite() && g.is_finite() => segments.last_mut().unwrap().push((*t, *g)),
            _ => return Err(Exit::Fail(format!("{path}, line {}: expected Teff (K, > 0) and log g", k + 1))),
        }
    }
    segments.retain(|s| !s.is_empty());
    if segments.is_empty() {
        return Err(Exit::Fail(format!("{path}: no points")));
    }
    let name = std::path::Path::new(path).file_stem().map_or(path.to_string(), |s| s.to_string_lossy().into_owned());
    Ok(Track { name, segments })
}

fn print_grid(grid: &Grid, out: &mut String) {
    say!(out, "# {} simulations from {}", grid.nodes().len(), describe(grid));
    say!(out, "# node  sim    Teff[K]  log g       alpha  sigma_alpha");
    for (k, n) in grid.nodes().iter().enumerate() {
        let sim = n.sim.map_or("-".to_string(), |s| s.to_string());
        say!(out, "{k:6} {sim:>4} {:10.3} {:6.3} {:11.8} {:12.8}", n.teff, n.log_g, n.alpha, n.sigma_alpha);
    }
    let tris = grid.triangles();
    let how = match grid.topology() {
        Topology::Routine => "the routine's triangles (its topology, upright in (log10 Teff, log g))",
        Topology::Delaunay => "Delaunay triangles in (log10 Teff, log g)",
    };
    say!(out, "# {} {how}; vertices as (Teff, log g)", tris.len());
    say!(out, "# tri   i   j   k   vertices");
    for (t, v) in tris.iter().enumerate() {
        let p = v.map(|i| (grid.nodes()[i].teff, grid.nodes()[i].log_g));
        say!(out, "{t:5} {:3} {:3} {:3}   ({:.0}, {:.3}) ({:.0}, {:.3}) ({:.0}, {:.3})", v[0], v[1], v[2], p[0].0, p[0].1, p[1].0, p[1].1, p[2].0, p[2].1);
    }
    for f in grid.folded() {
        say!(out, "# folded over in (log10 Teff, log g), not used: {} {} {}", f[0], f[1], f[2]);
    }
    say!(out, "# boundary (outside: the value of its nearest point): {:?}", grid.boundary());
}

#[derive(Clone, Copy)]
enum Quantity {
    Alpha,
    SigmaAlpha,
    TauEff,
}

impl Quantity {
    fn parse(s: &str) -> Result<Quantity, String> {
        match s {
            "alpha" => Ok(Quantity::Alpha),
            "sigma_alpha" => Ok(Quantity::SigmaAlpha),
            "tau_eff" => Ok(Quantity::TauEff),
            _ => Err(format!("unknown quantity '{s}': alpha, sigma_alpha or tau_eff")),
        }
    }
    fn label(self) -> &'static str {
        match self {
            Quantity::Alpha => "mixing-length alpha",
            Quantity::SigmaAlpha => "sigma of alpha",
            Quantity::TauEff => "tau_eff",
        }
    }
    fn value(self, grid: &Grid, ttau: trampedach::Ttau<'_>, teff: f64, log_g: f64) -> Result<Interp<f64>, Error> {
        match self {
            Quantity::Alpha => grid.alpha(teff, log_g),
            Quantity::SigmaAlpha => grid.sigma_alpha(teff, log_g),
            Quantity::TauEff => ttau.tau_eff(teff, log_g),
        }
    }
}

type DrawResult<T> = Result<T, Box<dyn std::error::Error>>;

/// What to draw.
#[derive(Clone, Copy)]
enum Plot<'a> {
    /// One map per grid (the same grid on other triangles, to compare),
    /// side by side with one colour scale, and tracks over each.
    Map(&'a [&'a Grid], Relation, Quantity, &'a [Track]),
    /// q(tau) at one star (every relation) or at several (the grid's).
    Profile(&'a Grid, &'a [(f64, f64)]),
}

impl Plot<'_> {
    /// Draw; true if some value could not be computed (shown blank).
    fn draw<DB: DrawingBackend>(self, area: &DrawingArea<DB, Shift>) -> DrawResult<bool>
    where
        DB::ErrorType: 'static,
    {
        match self {
            Plot::Map(grids, relation, q, tracks) => draw_maps(area, grids, relation, q, tracks),
            Plot::Profile(grid, stars) => draw_profile(area, grid, stars).map(|()| false),
        }
    }
}

/// Draw into an SVG or PNG file, by the file's extension.
fn render(out: &str, size: (u32, u32), plot: Plot<'_>) -> Result<bool, String> {
    let fail = |e: Box<dyn std::error::Error>| format!("{out}: {e}");
    if out.ends_with(".svg") {
        let area = SVGBackend::new(out, size).into_drawing_area();
        let r = plot.draw(&area).map_err(fail)?;
        area.present().map_err(|e| format!("{out}: {e}"))?;
        Ok(r)
    } else if out.ends_with(".png") {
        let area = BitMapBackend::new(out, size).into_drawing_area();
        let r = plot.draw(&area).map_err(fail)?;
        area.present().map_err(|e| format!("{out}: {e}"))?;
        Ok(r)
    } else {
        Err(format!("{out}: the file name must end in .svg or .png"))
    }
}

/// The grid's source for a caption; a synthetic test grid is called so.
fn describe(grid: &Grid) -> String {
    match grid.title() {
        Some(t) if t.to_ascii_uppercase().contains("SYNTHETIC") => format!("SYNTHETIC test grid, {}", grid.source()),
        _ => grid.source().to_string(),
    }
}

/// The triangles, for a caption.
fn triangles_name(grid: &Grid) -> &'static str {
    match grid.topology() {
        Topology::Routine => "the routine's triangles",
        Topology::Delaunay => "Delaunay triangles of (log10 Teff, log g)",
    }
}

/// Round Teff values for the (logarithmic) Teff axis, in K.
const TEFF_TICKS: [f64; 7] = [4000.0, 4500.0, 5000.0, 5500.0, 6000.0, 6500.0, 7000.0];

/// The Teff axis: x = -log10 Teff, ticks at round Teff, labelled in K.
#[derive(Clone)]
struct TeffAxis(std::ops::Range<f64>);

impl Ranged for TeffAxis {
    type FormatOption = plotters::coord::ranged1d::NoDefaultFormatting;
    type ValueType = f64;

    fn map(&self, value: &f64, limit: (i32, i32)) -> i32 {
        let f = (value - self.0.start) / (self.0.end - self.0.start);
        limit.0 + (f * (limit.1 - limit.0) as f64).round() as i32
    }

    fn key_points<Hint: plotters::coord::ranged1d::KeyPointHint>(&self, _hint: Hint) -> Vec<f64> {
        TEFF_TICKS.iter().map(|t| -t.log10()).filter(|x| self.0.contains(x)).collect()
    }

    fn range(&self) -> std::ops::Range<f64> {
        self.0.clone()
    }
}

impl plotters::coord::ranged1d::ValueFormatter<f64> for TeffAxis {
    fn format(value: &f64) -> String {
        format!("{:.0}", 10f64.powf(-value))
    }
}

/// The plane is drawn in x = -log10 Teff and y = -log g, so that Teff
/// increases to the left and log g downwards, as in an HR diagram.
fn plane(grid: &Grid) -> ((f64, f64), (f64, f64)) {
    let u = grid.nodes().iter().map(|n| n.teff.log10());
    let v = grid.nodes().iter().map(|n| n.log_g);
    let (umin, umax) = u.fold((f64::INFINITY, f64::NEG_INFINITY), |a, x| (a.0.min(x), a.1.max(x)));
    let (vmin, vmax) = v.fold((f64::INFINITY, f64::NEG_INFINITY), |a, x| (a.0.min(x), a.1.max(x)));
    let (mu, mv) = (0.06 * (umax - umin), 0.06 * (vmax - vmin));
    ((-umax - mu, -umin + mu), (-vmax - mv, -vmin + mv))
}

/// One cell of a map: its corner, size, value, and whether inside.
type Cell = (f64, f64, f64, f64, f64, bool);

/// The field of a map, cell by cell; cells that the boundary crosses in
/// 6 x 6 parts, so that the fading follows the boundary rather than a
/// staircase of cells. True when some value could not be computed.
fn field(grid: &Grid, relation: Relation, q: Quantity) -> (Vec<Cell>, bool) {
    let ((x0, x1), (y0, y1)) = plane(grid);
    let (nx, ny) = (150, 110);
    let (dx, dy) = ((x1 - x0) / nx as f64, (y1 - y0) / ny as f64);
    let mut cells = Vec::with_capacity(nx * ny);
    let mut missing = false;
    let inside_at = |x: f64, y: f64| matches!(grid.alpha(10f64.powf(-x), -y), Ok(a) if a.is_inside());
    let ttau = grid.ttau(relation);
    for j in 0..ny {
        for i in 0..nx {
            let (x, y) = (x0 + dx * i as f64, y0 + dy * j as f64);
            let corners = [(x, y), (x + dx, y), (x, y + dy), (x + dx, y + dy)].map(|(a, b)| inside_at(a, b));
            let parts = if corners.iter().all(|&c| c == corners[0]) { 1 } else { 6 };
            let (sx, sy) = (dx / parts as f64, dy / parts as f64);
            for b in 0..parts {
                for a in 0..parts {
                    let (xa, yb) = (x + sx * a as f64, y + sy * b as f64);
                    match q.value(grid, ttau, 10f64.powf(-(xa + 0.5 * sx)), -(yb + 0.5 * sy)) {
                        Ok(v) => cells.push((xa, yb, sx, sy, v.value, v.is_inside())),
                        Err(_) => missing = true,
                    }
                }
            }
        }
    }
    (cells, missing)
}

/// Maps of one quantity on each grid, side by side with one colour bar.
fn draw_maps<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, grids: &[&Grid], relation: Relation, q: Quantity, tracks: &[Track]) -> DrawResult<bool>
where
    DB::ErrorType: 'static,
{
    area.fill(&WHITE)?;
    let fields: Vec<(Vec<Cell>, bool)> = grids.iter().map(|g| field(g, relation, q)).collect();
    let inside: Vec<f64> = fields.iter().flat_map(|f| f.0.iter().filter(|c| c.5).map(|c| c.4)).collect();
    if inside.is_empty() {
        let e = q.value(grids[0], grids[0].ttau(relation), 5774.0, 4.438).err().map_or("no values".to_string(), |e| format!("IERR {}: {e}", e.code()));
        return Err(format!("nothing to map: {e}").into());
    }
    let (lo, hi) = inside.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |a, &v| (a.0.min(v), a.1.max(v)));
    let (lo, hi) = if lo < hi { (lo, hi) } else { (lo - 0.5, lo + 0.5) };
    let (w, _) = area.dim_in_pixel();
    let (maps, bar) = area.split_horizontally(w as i32 - 120);
    let panels = maps.split_evenly((1, grids.len()));
    for ((panel, grid), (cells, _)) in panels.iter().zip(grids).zip(&fields) {
        let caption = if grids.len() > 1 { format!("{}: {}", q.label(), triangles_name(grid)) } else { format!("{}: {}", q.label(), describe(grid)) };
        draw_map(panel, grid, cells, (lo, hi), &caption, tracks)?;
    }
    let note = match grids {
        [g] if g.topology() == Topology::Routine => format!("{}. Faded: outside them, the value of the nearest point of their boundary (IERR = 1)", triangles_name(g)),
        _ => "faded: outside the triangles, the value of the nearest point of their boundary (IERR = 1)".to_string(),
    };
    maps.draw(&Text::new(note, (70, maps.dim_in_pixel().1 as i32 - 20), ("sans-serif", 12).into_font().color(&BLACK.mix(0.8))))?;
    draw_colour_bar(&bar, lo, hi, q.label())?;
    Ok(fields.iter().any(|f| f.1))
}

/// The colour of a value on the map's scale.
fn colour(v: f64, (lo, hi): (f64, f64)) -> RGBColor {
    ViridisRGB::get_color_normalized(v.clamp(lo, hi), lo, hi)
}

/// One map: the field, the triangles, the boundary, the fold, the
/// simulations and their numbers, the Sun, the tracks.
fn draw_map<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, grid: &Grid, cells: &[Cell], range: (f64, f64), caption: &str, tracks: &[Track]) -> DrawResult<()>
where
    DB::ErrorType: 'static,
{
    let ((x0, x1), (y0, y1)) = plane(grid);
    let mut chart = ChartBuilder::on(area)
        .caption(caption, ("sans-serif", 16))
        .margin(12)
        .margin_bottom(30)
        .x_label_area_size(40)
        .y_label_area_size(50)
        .build_cartesian_2d(TeffAxis(x0..x1), y0..y1)?;
    chart.configure_mesh().disable_mesh().x_desc("Teff [K]").y_desc("log g [cgs]").y_label_formatter(&|y| format!("{:.1}", -y)).draw()?;
    chart.draw_series(cells.iter().map(|&(x, y, dx, dy, v, inside)| {
        let c = colour(v, range);
        // Outside: faded towards white, opaque (overlapping translucent cells would streak).
        let fade = |v: u8| ((v as f64) * 0.35 + 255.0 * 0.65).round() as u8;
        let c = if inside { c } else { RGBColor(fade(c.0), fade(c.1), fade(c.2)) };
        Rectangle::new([(x + dx, y + dy), (x, y)], c.filled())
    }))?;
    let at = |k: usize| (-grid.nodes()[k].teff.log10(), -grid.nodes()[k].log_g);
    for t in grid.triangles() {
        chart.draw_series(std::iter::once(PathElement::new(vec![at(t[0]), at(t[1]), at(t[2]), at(t[0])], BLACK.mix(0.45))))?;
    }
    // A folded triangle takes no part: drawn dashed in red.
    for f in grid.folded() {
        let ring = [at(f[0]), at(f[1]), at(f[2]), at(f[0])];
        for w in ring.windows(2) {
            chart.draw_series(DashedLineSeries::new(w.to_vec(), 4, 3, RED.mix(0.8).stroke_width(1)))?;
        }
    }
    let mut boundary: Vec<(f64, f64)> = grid.boundary().iter().map(|&k| at(k)).collect();
    boundary.push(boundary[0]);
    chart.draw_series(std::iter::once(PathElement::new(boundary, BLACK.stroke_width(2))))?;
    for (k, track) in tracks.iter().enumerate() {
        let c = Palette99::pick(k + 1).to_rgba();
        for seg in &track.segments {
            let pts: Vec<(f64, f64)> = seg.iter().map(|&(t, g)| (-t.log10(), -g)).collect();
            chart.draw_series(std::iter::once(PathElement::new(pts.clone(), c.stroke_width(3))))?;
            chart.draw_series(pts.first().map(|&p| Circle::new(p, 4, c.filled())))?;
        }
    }
    let sun = (-5774f64.log10(), -4.438);
    chart.draw_series(std::iter::once(EmptyElement::at(sun) + Circle::new((0, 0), 8, RED.stroke_width(2)) + Circle::new((0, 0), 2, RED.filled())))?;
    chart.draw_series(grid.nodes().iter().enumerate().map(|(k, _)| Circle::new(at(k), 3, BLACK.filled())))?;
    let mut labels: Vec<((f64, f64), String, RGBColor)> = vec![(sun, "Sun".to_string(), RED)];
    for (k, n) in grid.nodes().iter().enumerate() {
        labels.push((at(k), n.sim.map_or(format!("c{}", k + 1), |s| s.to_string()), BLACK));
    }
    for (k, track) in tracks.iter().enumerate() {
        if let Some(&(t, g)) = track.segments.first().and_then(|s| s.first()) {
            let c = Palette99::pick(k + 1).to_rgba();
            labels.push(((-t.log10(), -g), track.name.clone(), RGBColor(c.0, c.1, c.2)));
        }
    }
    draw_labels(area, &chart, grid, labels)
}

/// Labels placed where they overlap no other label and no simulation.
fn draw_labels<DB: DrawingBackend, X: Ranged<ValueType = f64>, Y: Ranged<ValueType = f64>>(
    area: &DrawingArea<DB, Shift>,
    chart: &ChartContext<DB, Cartesian2d<X, Y>>,
    grid: &Grid,
    labels: Vec<((f64, f64), String, RGBColor)>,
) -> DrawResult<()>
where
    DB::ErrorType: 'static,
{
    let font = ("sans-serif", 12).into_font();
    let at = |k: usize| (-grid.nodes()[k].teff.log10(), -grid.nodes()[k].log_g);
    let dots: Vec<(i32, i32)> = (0..grid.nodes().len()).map(|k| chart.backend_coord(&at(k))).collect();
    let mut taken: Vec<(i32, i32, i32, i32)> = dots.iter().map(|&(x, y)| (x - 4, y - 4, x + 4, y + 4)).collect();
    for (pos, text, colour) in labels {
        let (w, h) = area.estimate_text_size(&text, &TextStyle::from(font.clone()))?;
        let (w, h) = (w as i32, h as i32);
        let (px, py) = chart.backend_coord(&pos);
        let r = if text == "Sun" { 10 } else { 4 };
        let candidates = [(r, -h - 2), (r, 2), (-w - r, -h - 2), (-w - r, 2), (-w / 2, -h - r - 2), (-w / 2, r + 2), (r + 6, -h / 2), (-w - r - 6, -h / 2)];
        let free = |(dx, dy): (i32, i32)| {
            let b = (px + dx, py + dy, px + dx + w, py + dy + h);
            taken.iter().all(|t| b.2 <= t.0 || b.0 >= t.2 || b.3 <= t.1 || b.1 >= t.3)
        };
        let (dx, dy) = candidates.iter().copied().find(|&c| free(c)).unwrap_or(candidates[0]);
        taken.push((px + dx, py + dy, px + dx + w, py + dy + h));
        let drawing = area.clone();
        let (ox, oy) = drawing.get_base_pixel();
        drawing.draw(&Text::new(text, (px - ox + dx, py - oy + dy), font.clone().color(&colour)))?;
    }
    Ok(())
}

/// The colour bar, with ticks at round values and its quantity along it.
fn draw_colour_bar<DB: DrawingBackend>(bar: &DrawingArea<DB, Shift>, lo: f64, hi: f64, label: &str) -> DrawResult<()>
where
    DB::ErrorType: 'static,
{
    let mut cb = ChartBuilder::on(bar).margin_top(40).margin_bottom(52).margin_right(8).build_cartesian_2d(0.0..3.0, lo..hi)?;
    let steps = 100;
    cb.draw_series((0..steps).map(|k| {
        let (a, b) = (lo + (hi - lo) * k as f64 / steps as f64, lo + (hi - lo) * (k + 1) as f64 / steps as f64);
        Rectangle::new([(0.0, a), (1.0, b)], colour(0.5 * (a + b), (lo, hi)).filled())
    }))?;
    cb.draw_series(std::iter::once(Rectangle::new([(0.0, lo), (1.0, hi)], BLACK.stroke_width(1))))?;
    let (ticks, decimals) = round_ticks(lo, hi);
    cb.draw_series(ticks.into_iter().map(|v| {
        EmptyElement::at((1.0, v)) + PathElement::new(vec![(0, 0), (5, 0)], BLACK) + Text::new(format!("{v:.decimals$}"), (8, -6), ("sans-serif", 12).into_font())
    }))?;
    let (bw, bh) = bar.dim_in_pixel();
    bar.draw(&Text::new(label, (bw as i32 - 22, bh as i32 / 2 + 60), ("sans-serif", 14).into_font().transform(FontTransform::Rotate270)))?;
    Ok(())
}

/// Ticks at round values (1, 2 or 5 times a power of ten apart) within
/// [lo, hi], and the decimals that show them.
fn round_ticks(lo: f64, hi: f64) -> (Vec<f64>, usize) {
    let raw = (hi - lo) / 5.0;
    let p = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 5.0, 10.0].into_iter().map(|m| m * p).find(|s| *s >= raw).unwrap_or(10.0 * p);
    let first = (lo / step).ceil() as i64;
    let last = (hi / step).floor() as i64;
    let ticks = (first..=last).map(|k| k as f64 * step).collect();
    (ticks, (-step.log10().floor()).max(0.0) as usize)
}

/// q(tau) at one star for every relation, or the grid's at several stars.
fn draw_profile<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, grid: &Grid, stars: &[(f64, f64)]) -> DrawResult<()>
where
    DB::ErrorType: 'static,
{
    area.fill(&WHITE)?;
    let xs: Vec<f64> = (0..=900).map(|k| -5.5 + 9.0 * k as f64 / 900.0).collect();
    let curve = |r: Relation, (teff, log_g): (f64, f64)| -> Vec<(f64, f64)> {
        let ttau = grid.ttau(r);
        xs.iter().filter_map(|&x| ttau.hopf_q(teff, log_g, 10f64.powf(x)).ok().map(|h| (x, h.value.q))).collect()
    };
    // (legend, drawn thick, points)
    type Curve = (String, bool, Vec<(f64, f64)>);
    let curves: Vec<Curve> = match stars {
        [star] => Relation::ALL.iter().filter(|r| !r.needs_table() || grid.has_hopf()).map(|&r| (r.name().to_string(), r == Relation::Grid, curve(r, *star))).collect(),
        _ => stars.iter().map(|&(t, g)| (format!("Teff = {t} K, log g = {g}"), true, curve(Relation::Grid, (t, g)))).collect(),
    };
    let (lo, hi) = curves.iter().flat_map(|c| c.2.iter().map(|p| p.1)).fold((f64::INFINITY, f64::NEG_INFINITY), |a, q| (a.0.min(q), a.1.max(q)));
    let pad = 0.05 * (hi - lo).max(0.1);
    let caption = match stars {
        [(t, g)] => format!("q(tau) at Teff = {t} K, log g = {g}  ({})", describe(grid)),
        _ => format!("q(tau) of the grid relation ({})", describe(grid)),
    };
    let mut chart = ChartBuilder::on(area).caption(caption, ("sans-serif", 16)).margin(12).x_label_area_size(40).y_label_area_size(55).build_cartesian_2d(-5.5..3.5, (lo - pad)..(hi + pad))?;
    chart.configure_mesh().x_desc("log10 tau (Rosseland)").y_desc("q(tau)").draw()?;
    for (k, (name, thick, pts)) in curves.into_iter().enumerate() {
        let colour = Palette99::pick(k).to_rgba();
        let width = if thick { 3 } else { 2 };
        chart.draw_series(LineSeries::new(pts, colour.stroke_width(width)))?.label(name).legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], colour.stroke_width(width)));
    }
    chart.configure_series_labels().position(SeriesLabelPosition::LowerRight).background_style(WHITE.mix(0.85)).border_style(BLACK).draw()?;
    Ok(())
}

fn main() -> ExitCode {
    // The font of every picture, compiled in: no font library is needed.
    if plotters::style::register_font("sans-serif", FontStyle::Normal, include_bytes!("../../assets/fonts/DejaVuSans.ttf")).is_err() {
        eprintln!("ttau: the compiled-in font could not be read");
        return ExitCode::from(1);
    }
    let mut out = String::new();
    let result = run(std::env::args().skip(1).collect(), &mut out);
    let code = match result {
        Ok(code) => code,
        Err(Exit::Print(text)) => {
            out.push_str(&text);
            out.push('\n');
            ExitCode::SUCCESS
        }
        Err(Exit::Usage(message)) => {
            eprintln!("ttau: {message}\nTry 'ttau --help'.");
            ExitCode::from(2)
        }
        Err(Exit::Fail(message)) => {
            eprintln!("ttau: {message}");
            ExitCode::from(1)
        }
    };
    // A reader that went away (`ttau grid | head`) is not an error.
    let _ = std::io::Write::write_all(&mut std::io::stdout().lock(), out.as_bytes());
    code
}
