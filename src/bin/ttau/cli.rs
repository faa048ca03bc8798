//! The command line: options, numbers, the grid and the relation they
//! choose, and what a result's IERR means in words.

use trampedach::{Error, Grid, Interp, Location, Relation, Topology};

/// What `run` wants printed on the way out.
pub enum Exit {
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

/// A track file and the label to show for it (`--label`, else from its name).
pub struct TrackArg {
    pub file: String,
    pub label: Option<String>,
}

pub struct Options {
    pub data: Option<String>,
    pub triangulation: Option<String>,
    pub relation: Option<String>,
    pub quantity: String,
    pub out: Option<String>,
    pub tracks: Vec<TrackArg>,
    pub compare: bool,
    pub help: bool,
    pub version: bool,
    /// The command and its arguments.
    pub words: Vec<String>,
}

pub fn parse_options(args: Vec<String>) -> Result<Options, Exit> {
    let mut o = Options {
        data: None,
        triangulation: None,
        relation: None,
        quantity: "alpha".into(),
        out: None,
        tracks: Vec::new(),
        compare: false,
        help: false,
        version: false,
        words: Vec::new(),
    };
    let mut it = args.into_iter();
    while let Some(a) = it.next() {
        let mut value = |name: &str| it.next().ok_or_else(|| Exit::Usage(format!("{name} needs a value")));
        match a.as_str() {
            "--data" => o.data = Some(value("--data")?),
            "--triangulation" => o.triangulation = Some(value("--triangulation")?),
            "--relation" => o.relation = Some(value("--relation")?),
            "--quantity" => o.quantity = value("--quantity")?,
            "--out" => o.out = Some(value("--out")?),
            "--track" => o.tracks.push(TrackArg { file: value("--track")?, label: None }),
            "--label" => {
                let label = value("--label")?;
                let last = o.tracks.last_mut().ok_or("--label names the --track given before it")?;
                last.label = Some(label);
            }
            "--compare" => o.compare = true,
            "-h" | "--help" => o.help = true,
            "-V" | "--version" => o.version = true,
            s if s.starts_with('-') && s.parse::<f64>().is_err() => return Err(Exit::Usage(format!("unknown option '{s}'"))),
            _ => o.words.push(a),
        }
    }
    Ok(o)
}

pub fn number(word: Option<&String>, what: &str) -> Result<f64, String> {
    let w = word.ok_or_else(|| format!("missing {what}"))?;
    w.parse().map_err(|_| format!("{what}: '{w}' is not a number"))
}

/// An option's value, else the environment variable's, if not blank.
fn chosen(option: &Option<String>, variable: &str) -> Option<String> {
    option.clone().or_else(|| std::env::var(variable).ok().filter(|v| !v.trim().is_empty()))
}

pub fn load(o: &Options) -> Result<Grid, Exit> {
    let fail = |e: Error| Exit::Fail(format!("IERR {}: {e}", e.code()));
    let topology = match chosen(&o.triangulation, "TRAMPEDACH_TRIANGULATION") {
        Some(n) => Topology::from_name(&n).map_err(|e| Exit::Usage(format!("IERR {}: {e}", e.code())))?,
        None => Topology::Routine,
    };
    Grid::load(chosen(&o.data, "TRAMPEDACH_DATA").as_deref(), topology).map_err(fail)
}

pub fn relation(o: &Options) -> Result<Relation, String> {
    match chosen(&o.relation, "TRAMPEDACH_TTAU") {
        Some(n) => Relation::from_name(&n).map_err(|e| format!("IERR {}: {e}", e.code())),
        None => Ok(Relation::Grid),
    }
}

/// "IERR n: what it means" for a result.
pub fn meaning<T>(r: &Result<Interp<T>, Error>, uses_grid: bool) -> String {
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

/// What a command needs: the options, the grid, the relation.
pub struct Context<'a> {
    pub o: &'a Options,
    pub grid: &'a Grid,
    pub relation: Relation,
}

impl Context<'_> {
    pub fn point(&self) -> Result<(f64, f64), String> {
        Ok((number(self.o.words.get(1), "TEFF")?, number(self.o.words.get(2), "LOGG")?))
    }
    pub fn uses_grid(&self) -> bool {
        self.relation == Relation::Grid
    }
}

/// A node's name: its simulation number in Table 1 of Paper II (`sim`),
/// else its column in the data file as `c7`.
pub fn node_name(grid: &Grid, k: usize) -> String {
    grid.nodes()[k].sim.map_or(format!("c{}", k + 1), |s| s.to_string())
}
