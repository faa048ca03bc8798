//! Usage: of the tool, and of each command (`ttau help map`, `ttau map --help`).

pub const COMMANDS: [&str; 8] = ["alpha", "q", "t", "tau-eff", "grid", "map", "profile", "help"];

const OPTIONS: &str = "options: --data PATH|table1 (else TRAMPEDACH_DATA, else the embedded TtauFeH0.dat;
                             table1: Table 1 of the paper, alpha and sigma only)
         --triangulation routine|delaunay (else TRAMPEDACH_TRIANGULATION, else routine)
         --relation NAME (grid, grid_solar, trampedach_solar, eddington, krishna_swamy, val_c;
                          else TRAMPEDACH_TTAU, else grid)
         -h, --help; -V, --version";

const UNITS: &str = "Teff in K, LOGG = log10 g in cgs, TAU the Rosseland optical depth.";

pub fn general() -> String {
    format!(
        "usage:
  ttau alpha TEFF LOGG              alpha and sigma_alpha
  ttau q TEFF LOGG TAU...           q(tau) and dq/dtau
  ttau t TEFF LOGG TAU...           T(tau) and dT/dtau
  ttau tau-eff TEFF LOGG            tau where T = Teff
  ttau grid                         the simulations, the triangles, the fold, the boundary
  ttau map [--quantity alpha|sigma_alpha|tau_eff] [--track FILE [--label TEXT]]... [--compare] --out FILE.svg|FILE.png
  ttau profile TEFF LOGG [TEFF LOGG]... --out FILE.svg|FILE.png
  ttau help [COMMAND]               this, or a command's usage (also ttau COMMAND --help)
{OPTIONS}
{UNITS}"
    )
}

/// A command's usage, None if there is no such command.
pub fn command(name: &str) -> Option<String> {
    let text = match name {
        "alpha" => "usage: ttau alpha TEFF LOGG [--data PATH|table1] [--triangulation routine|delaunay]
The mixing-length alpha and its sigma at (Teff, log g), and IERR in words:
0 inside the grid, 1 outside it (the value of the nearest point of its boundary).",
        "q" => "usage: ttau q TEFF LOGG TAU... [--relation NAME] [--data PATH] [--triangulation routine|delaunay]
The Hopf function q(tau) and dq/dtau at each TAU, with IERR in words.",
        "t" => "usage: ttau t TEFF LOGG TAU... [--relation NAME] [--data PATH] [--triangulation routine|delaunay]
T(tau) = Teff (3/4 (tau + q(tau)))^(1/4) and dT/dtau at each TAU, with IERR in words.",
        "tau-eff" => "usage: ttau tau-eff TEFF LOGG [--relation NAME] [--data PATH] [--triangulation routine|delaunay]
The optical depth where T = Teff, tau + q(tau) = 4/3.",
        "grid" => "usage: ttau grid [--data PATH|table1] [--triangulation routine|delaunay]
The simulations (by their number in Table 1 of Paper II, `sim`, and their column in the data
file), the triangles and the triangle that folds over (by simulation numbers), and the boundary
whose nearest point gives the values outside the triangles. A node that is not in Table 1 is
named by its column, as c7.",
        "map" => "usage: ttau map [--quantity alpha|sigma_alpha|tau_eff] [--track FILE [--label TEXT]]... [--compare] --out FILE.svg|FILE.png
A map of the quantity (default alpha) over (Teff, log g): the triangles, the boundary, the
simulations by number, the fold, the Sun, a colour bar; faded outside the triangles.
  --track FILE   lines of Teff LOGG drawn over the map (a blank line starts a new segment),
                 named in the legend by --label TEXT after it, else by the file's name
                 (track_0.7Msun.txt is \"0.7 Msun\")
  --compare      the routine's triangles and the Delaunay ones, side by side
Prints the labels placed and says if one overlaps another, a marker or the boundary.",
        "profile" => "usage: ttau profile TEFF LOGG [TEFF LOGG]... --out FILE.svg|FILE.png [--data PATH]
q(tau): at one star for every relation, or the grid's at several stars.",
        "help" => "usage: ttau help [COMMAND]
The tool's usage, or a command's (the same as ttau COMMAND --help).",
        _ => return None,
    };
    Some(format!("{text}\n{OPTIONS}\n{UNITS}"))
}
