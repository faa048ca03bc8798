//! `ttau`: look at the grid before you link it.
//!
//!     ttau alpha TEFF LOGG              alpha and sigma_alpha
//!     ttau q TEFF LOGG TAU...           q(tau) and dq/dtau
//!     ttau t TEFF LOGG TAU...           T(tau) and dT/dtau
//!     ttau tau-eff TEFF LOGG            tau where T = Teff
//!     ttau grid                         the nodes and the triangles
//!     ttau map [--quantity alpha|sigma_alpha|tau_eff] --out FILE.svg|FILE.png
//!     ttau profile TEFF LOGG --out FILE.svg|FILE.png
//!
//! Options: `--data PATH` (else TRAMPEDACH_DATA, else the embedded Table 1),
//! `--relation NAME` (else TRAMPEDACH_TTAU, else grid). Built with
//! `cargo build --release --features tool`; the library does not depend on it.
//! Text is drawn with the DejaVu Sans font compiled in (assets/fonts), so
//! the tool needs no font library of the system.

use std::process::ExitCode;

use plotters::coord::Shift;
use plotters::prelude::*;
use trampedach::{Error, Grid, Interp, Location, Relation};

const USAGE: &str = "usage:
  ttau alpha TEFF LOGG
  ttau q TEFF LOGG TAU...
  ttau t TEFF LOGG TAU...
  ttau tau-eff TEFF LOGG
  ttau grid
  ttau map [--quantity alpha|sigma_alpha|tau_eff] --out FILE.svg|FILE.png
  ttau profile TEFF LOGG --out FILE.svg|FILE.png
options: --data PATH (else TRAMPEDACH_DATA, else the embedded Table 1)
         --relation NAME (grid, grid_solar, trampedach_solar, eddington, krishna_swamy, val_c;
                          else TRAMPEDACH_TTAU, else grid)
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
    relation: Option<String>,
    quantity: String,
    out: Option<String>,
    words: Vec<String>,
}

fn parse_options(args: Vec<String>) -> Result<Options, Exit> {
    let mut o = Options { data: None, relation: None, quantity: "alpha".into(), out: None, words: Vec::new() };
    let mut it = args.into_iter();
    while let Some(a) = it.next() {
        let mut value = |name: &str| it.next().ok_or_else(|| Exit::Usage(format!("{name} needs a value")));
        match a.as_str() {
            "--data" => o.data = Some(value("--data")?),
            "--relation" => o.relation = Some(value("--relation")?),
            "--quantity" => o.quantity = value("--quantity")?,
            "--out" => o.out = Some(value("--out")?),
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

fn load(o: &Options) -> Result<Grid, Exit> {
    let path = o.data.clone().or_else(|| std::env::var("TRAMPEDACH_DATA").ok().filter(|p| !p.trim().is_empty()));
    match path {
        Some(p) => Grid::from_path(&p).map_err(|e| Exit::Fail(format!("IERR {}: {e}", e.code()))),
        None => Ok(Grid::embedded()),
    }
}

fn relation(o: &Options) -> Result<Relation, String> {
    let name = o.relation.clone().or_else(|| std::env::var("TRAMPEDACH_TTAU").ok().filter(|n| !n.trim().is_empty()));
    match name {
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
            "IERR 1: outside the grid, value of the nearest hull point (Teff = {:.1} K, log g = {:.4})",
            o.nearest_teff, o.nearest_log_g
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

fn run(args: Vec<String>, out: &mut String) -> Result<ExitCode, Exit> {
    let o = parse_options(args)?;
    let Some(command) = o.words.first().cloned() else { return Err("no command given".into()) };
    let grid = load(&o)?;
    let rel = relation(&o)?;
    let ttau = grid.ttau(rel);
    let uses_grid = rel == Relation::Grid;
    let mut failed = false;
    let mut note = |r: bool| failed |= r;
    match command.as_str() {
        "alpha" => {
            let (teff, log_g) = (number(o.words.get(1), "TEFF")?, number(o.words.get(2), "LOGG")?);
            let a = grid.alpha(teff, log_g);
            let s = grid.sigma_alpha(teff, log_g);
            match (&a, &s) {
                (Ok(a), Ok(s)) => say!(out, "alpha = {:.6}  sigma_alpha = {:.6}  ({})", a.value, s.value, meaning(&Ok::<_, Error>(*a), true)),
                _ => say!(out, "{}", meaning(&a, true)),
            }
            note(a.is_err());
        }
        "q" | "t" => {
            let (teff, log_g) = (number(o.words.get(1), "TEFF")?, number(o.words.get(2), "LOGG")?);
            if o.words.len() < 4 {
                return Err("give at least one TAU".into());
            }
            say!(out, "# relation {}, Teff = {teff} K, log g = {log_g}", rel.name());
            for w in &o.words[3..] {
                let tau = number(Some(w), "TAU")?;
                let r = if command == "q" {
                    ttau.hopf_q(teff, log_g, tau).map(|h| h.map(|v| format!("q = {:.10}  dq/dtau = {:.6e}", v.q, v.dq_dtau)))
                } else {
                    ttau.t_of_tau(teff, log_g, tau).map(|h| h.map(|v| format!("T = {:.4} K  dT/dtau = {:.6e} K", v.t, v.dt_dtau)))
                };
                note(r.is_err());
                match &r {
                    Ok(v) => say!(out, "tau = {tau:<12e} {}  ({})", v.value, meaning(&r, uses_grid)),
                    Err(Error::InvalidArgument { name: "tau", .. }) => say!(out, "tau = {tau:<12e} {}", meaning(&r, uses_grid)),
                    // Not about this depth (no data, a bad point): said once.
                    Err(_) => {
                        say!(out, "{}", meaning(&r, uses_grid));
                        break;
                    }
                }
            }
        }
        "tau-eff" => {
            let (teff, log_g) = (number(o.words.get(1), "TEFF")?, number(o.words.get(2), "LOGG")?);
            let r = ttau.tau_eff(teff, log_g);
            match &r {
                Ok(t) => say!(out, "tau_eff = {:.10}  (relation {}; {})", t.value, rel.name(), meaning(&r, uses_grid)),
                Err(_) => say!(out, "{}", meaning(&r, uses_grid)),
            }
            note(r.is_err());
        }
        "grid" => print_grid(&grid, out),
        "map" => {
            let file = o.out.as_deref().ok_or("map needs --out FILE.svg or FILE.png")?;
            let quantity = Quantity::parse(&o.quantity)?;
            if !(file.ends_with(".svg") || file.ends_with(".png")) {
                return Err(format!("{file}: the file name must end in .svg or .png").into());
            }
            match render(file, (900, 640), Plot::Map(&grid, ttau, quantity)) {
                Ok(missing) => {
                    say!(out, "wrote {file} ({} of {})", quantity.label(), describe(&grid));
                    note(missing);
                }
                Err(e) => {
                    say!(out, "{e}");
                    note(true);
                }
            }
        }
        "profile" => {
            let (teff, log_g) = (number(o.words.get(1), "TEFF")?, number(o.words.get(2), "LOGG")?);
            let file = o.out.as_deref().ok_or("profile needs --out FILE.svg or FILE.png")?;
            render(file, (900, 600), Plot::Profile(&grid, teff, log_g))?;
            say!(out, "wrote {file} (q(tau) at Teff = {teff} K, log g = {log_g})");
        }
        other => return Err(format!("unknown command '{other}'").into()),
    }
    Ok(if failed { ExitCode::from(1) } else { ExitCode::SUCCESS })
}

fn print_grid(grid: &Grid, out: &mut String) {
    say!(out, "# {} simulations from {}", grid.nodes().len(), describe(grid));
    say!(out, "# node  sim    Teff[K]  log g   alpha  sigma_alpha");
    for (k, n) in grid.nodes().iter().enumerate() {
        let sim = n.sim.map_or("-".to_string(), |s| s.to_string());
        say!(out, "{k:6} {sim:>4} {:10.1} {:6.3} {:7.3} {:12.3}", n.teff, n.log_g, n.alpha, n.sigma_alpha);
    }
    let tris = grid.triangles();
    say!(out, "# {} Delaunay triangles in (log10 Teff, log g); vertices as (Teff, log g)", tris.len());
    say!(out, "# tri   i   j   k   vertices");
    for (t, v) in tris.iter().enumerate() {
        let p = v.map(|i| (grid.nodes()[i].teff, grid.nodes()[i].log_g));
        say!(out, 
            "{t:5} {:3} {:3} {:3}   ({:.0}, {:.3}) ({:.0}, {:.3}) ({:.0}, {:.3})",
            v[0], v[1], v[2], p[0].0, p[0].1, p[1].0, p[1].1, p[2].0, p[2].1
        );
    }
    say!(out, "# hull (counter-clockwise): {:?}", grid.hull());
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
    Map(&'a Grid, trampedach::Ttau<'a>, Quantity),
    Profile(&'a Grid, f64, f64),
}

impl Plot<'_> {
    /// Draw; true if some value could not be computed (shown blank).
    fn draw<DB: DrawingBackend>(self, area: &DrawingArea<DB, Shift>) -> DrawResult<bool>
    where
        DB::ErrorType: 'static,
    {
        match self {
            Plot::Map(grid, ttau, q) => draw_map(area, grid, ttau, q),
            Plot::Profile(grid, teff, log_g) => draw_profile(area, grid, teff, log_g).map(|()| false),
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

fn draw_map<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, grid: &Grid, ttau: trampedach::Ttau<'_>, q: Quantity) -> DrawResult<bool>
where
    DB::ErrorType: 'static,
{
    area.fill(&WHITE)?;
    let (w, _) = area.dim_in_pixel();
    let (main, bar) = area.split_horizontally(w as i32 - 120);
    let ((x0, x1), (y0, y1)) = plane(grid);
    let mut chart = ChartBuilder::on(&main)
        .caption(format!("{}: {}", q.label(), describe(grid)), ("sans-serif", 16))
        .margin(12)
        .margin_bottom(30)
        .x_label_area_size(40)
        .y_label_area_size(50)
        .build_cartesian_2d(TeffAxis(x0..x1), y0..y1)?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc("Teff [K]")
        .y_desc("log g [cgs]")
        .y_label_formatter(&|y| format!("{:.1}", -y))
        .draw()?;

    // The field, cell by cell; outside the hull faded (extrapolated). Cells
    // the hull crosses are drawn in 6 x 6 parts, so that the fading follows
    // the hull's edge rather than a staircase of cells.
    let (nx, ny) = (150, 110);
    let (dx, dy) = ((x1 - x0) / nx as f64, (y1 - y0) / ny as f64);
    let mut cells = Vec::with_capacity(nx * ny);
    let mut missing = false;
    let inside_at = |x: f64, y: f64| matches!(grid.alpha(10f64.powf(-x), -y), Ok(a) if a.is_inside());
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
    let inside: Vec<f64> = cells.iter().filter(|c| c.5).map(|c| c.4).collect();
    if inside.is_empty() {
        let e = q.value(grid, ttau, 5774.0, 4.438).err().map_or("no values".to_string(), |e| format!("IERR {}: {e}", e.code()));
        return Err(format!("nothing to map: {e}").into());
    }
    let (lo, hi) = inside.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |a, &v| (a.0.min(v), a.1.max(v)));
    let (lo, hi) = if lo < hi { (lo, hi) } else { (lo - 0.5, lo + 0.5) };
    let colour = |v: f64| ViridisRGB::get_color_normalized(v.clamp(lo, hi), lo, hi);
    chart.draw_series(cells.iter().map(|&(x, y, dx, dy, v, inside)| {
        let c = colour(v);
        // Outside: faded towards white, opaque (overlapping translucent cells would streak).
        let fade = |v: u8| ((v as f64) * 0.35 + 255.0 * 0.65).round() as u8;
        let c = if inside { c } else { RGBColor(fade(c.0), fade(c.1), fade(c.2)) };
        Rectangle::new([(x + dx, y + dy), (x, y)], c.filled())
    }))?;

    // Triangle edges, the hull as a polygon, the simulations and their
    // numbers, the Sun.
    let at = |k: usize| (-grid.nodes()[k].teff.log10(), -grid.nodes()[k].log_g);
    for t in grid.triangles() {
        chart.draw_series(std::iter::once(PathElement::new(vec![at(t[0]), at(t[1]), at(t[2]), at(t[0])], BLACK.mix(0.45))))?;
    }
    let mut hull: Vec<(f64, f64)> = grid.hull().iter().map(|&k| at(k)).collect();
    hull.push(hull[0]);
    chart.draw_series(std::iter::once(PathElement::new(hull, BLACK.stroke_width(2))))?;
    let sun = (-5774f64.log10(), -4.438);
    chart.draw_series(std::iter::once(
        EmptyElement::at(sun) + Circle::new((0, 0), 8, RED.stroke_width(2)) + Circle::new((0, 0), 2, RED.filled()),
    ))?;
    chart.draw_series(grid.nodes().iter().enumerate().map(|(k, _)| Circle::new(at(k), 3, BLACK.filled())))?;
    // Labels placed where they overlap no other label and no simulation.
    let font = ("sans-serif", 12).into_font();
    let mut labels: Vec<((f64, f64), String, RGBColor)> = Vec::new();
    labels.push((sun, "Sun".to_string(), RED));
    for (k, n) in grid.nodes().iter().enumerate() {
        labels.push((at(k), n.sim.map_or(format!("c{}", k + 1), |s| s.to_string()), BLACK));
    }
    let dots: Vec<(i32, i32)> = (0..grid.nodes().len()).map(|k| chart.backend_coord(&at(k))).collect();
    let mut taken: Vec<(i32, i32, i32, i32)> = dots.iter().map(|&(x, y)| (x - 4, y - 4, x + 4, y + 4)).collect();
    for (pos, text, colour) in labels {
        let (w, h) = main.estimate_text_size(&text, &TextStyle::from(font.clone()))?;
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
        chart.draw_series(std::iter::once(EmptyElement::at(pos) + Text::new(text, (dx, dy), font.clone().color(&colour))))?;
    }
    main.draw(&Text::new(
        "faded: outside the convex hull of the simulations, the value of its nearest point (IERR = 1)",
        (70, main.dim_in_pixel().1 as i32 - 20),
        ("sans-serif", 12).into_font().color(&BLACK.mix(0.8)),
    ))?;

    // Colour bar, with ticks at round values and its quantity along it.
    let mut cb = ChartBuilder::on(&bar).margin_top(40).margin_bottom(52).margin_right(8).build_cartesian_2d(0.0..3.0, lo..hi)?;
    let steps = 100;
    cb.draw_series((0..steps).map(|k| {
        let (a, b) = (lo + (hi - lo) * k as f64 / steps as f64, lo + (hi - lo) * (k + 1) as f64 / steps as f64);
        Rectangle::new([(0.0, a), (1.0, b)], colour(0.5 * (a + b)).filled())
    }))?;
    cb.draw_series(std::iter::once(Rectangle::new([(0.0, lo), (1.0, hi)], BLACK.stroke_width(1))))?;
    let (ticks, decimals) = round_ticks(lo, hi);
    cb.draw_series(ticks.into_iter().map(|v| {
        EmptyElement::at((1.0, v))
            + PathElement::new(vec![(0, 0), (5, 0)], BLACK)
            + Text::new(format!("{v:.decimals$}"), (8, -6), ("sans-serif", 12).into_font())
    }))?;
    let (bw, bh) = bar.dim_in_pixel();
    bar.draw(&Text::new(
        q.label(),
        (bw as i32 - 22, bh as i32 / 2 + 60),
        ("sans-serif", 14).into_font().transform(FontTransform::Rotate270),
    ))?;
    Ok(missing)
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

fn draw_profile<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, grid: &Grid, teff: f64, log_g: f64) -> DrawResult<()>
where
    DB::ErrorType: 'static,
{
    area.fill(&WHITE)?;
    let xs: Vec<f64> = (0..=900).map(|k| -5.5 + 9.0 * k as f64 / 900.0).collect();
    let mut curves: Vec<(Relation, Vec<(f64, f64)>)> = Vec::new();
    for r in Relation::ALL {
        if r.needs_table() && !grid.has_hopf() {
            continue;
        }
        let ttau = grid.ttau(r);
        let pts: Vec<(f64, f64)> = xs.iter().filter_map(|&x| ttau.hopf_q(teff, log_g, 10f64.powf(x)).ok().map(|h| (x, h.value.q))).collect();
        curves.push((r, pts));
    }
    let (lo, hi) = curves.iter().flat_map(|c| c.1.iter().map(|p| p.1)).fold((f64::INFINITY, f64::NEG_INFINITY), |a, q| (a.0.min(q), a.1.max(q)));
    let pad = 0.05 * (hi - lo).max(0.1);
    let mut chart = ChartBuilder::on(area)
        .caption(format!("q(tau) at Teff = {teff} K, log g = {log_g}  ({})", describe(grid)), ("sans-serif", 16))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(55)
        .build_cartesian_2d(-5.5..3.5, (lo - pad)..(hi + pad))?;
    chart.configure_mesh().x_desc("log10 tau (Rosseland)").y_desc("q(tau)").draw()?;
    for (k, (r, pts)) in curves.into_iter().enumerate() {
        let colour = Palette99::pick(k).to_rgba();
        let width = if r == Relation::Grid { 3 } else { 2 };
        chart.draw_series(LineSeries::new(pts, colour.stroke_width(width)))?.label(r.name()).legend(move |(x, y)| {
            PathElement::new(vec![(x, y), (x + 20, y)], colour.stroke_width(width))
        });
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
