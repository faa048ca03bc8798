//! `ttau`: look at the grid before you link it.
//!
//!     ttau alpha TEFF LOGG              alpha and sigma_alpha
//!     ttau q TEFF LOGG TAU...           q(tau) and dq/dtau
//!     ttau t TEFF LOGG TAU...           T(tau) and dT/dtau
//!     ttau tau-eff TEFF LOGG            tau where T = Teff
//!     ttau grid                         the simulations, the triangles, the boundary
//!     ttau map [--quantity alpha|sigma_alpha|tau_eff] [--track FILE [--label TEXT]]... [--compare] --out FILE.svg|FILE.png
//!     ttau profile TEFF LOGG [TEFF LOGG]... --out FILE.svg|FILE.png
//!     ttau help [COMMAND]
//!
//! This file parses and dispatches; each command has its file (values, grid,
//! map, profile), the pictures theirs under draw/. Built with `make tool`
//! (`cargo build --release --features tool --bin ttau`); the library does not
//! depend on it. Text is set with the DejaVu Sans font compiled in
//! (assets/fonts), so the tool needs no font library of the system.

use std::process::ExitCode;

/// A line of output into the buffer (printed at the end: no panic on a closed pipe).
macro_rules! say {
    ($out:expr, $($arg:tt)*) => {{
        use std::fmt::Write as _;
        let _ = writeln!($out, $($arg)*);
    }};
}

mod cli;
mod draw;
mod grid;
mod help;
mod map;
mod profile;
mod track;
mod values;

use cli::{Context, Exit};

/// Runs the command; status 1 if some value had a negative IERR.
fn run(args: Vec<String>, out: &mut String) -> Result<ExitCode, Exit> {
    let o = cli::parse_options(args)?;
    let command = o.words.first().cloned();
    if o.version {
        return Err(Exit::Print(format!("ttau {} (trampedach)", env!("CARGO_PKG_VERSION"))));
    }
    // `ttau help [COMMAND]`, `ttau COMMAND --help`, `ttau --help`.
    let asked = match command.as_deref() {
        Some("help") => Some(o.words.get(1).cloned()),
        _ if o.help => Some(command.clone()),
        _ => None,
    };
    if let Some(topic) = asked {
        return Err(match topic {
            None => Exit::Print(help::general()),
            Some(c) => Exit::Print(help::command(&c).ok_or_else(|| Exit::Usage(format!("unknown command '{c}'")))?),
        });
    }
    let Some(command) = command else { return Err("no command given".into()) };
    if !help::COMMANDS.contains(&command.as_str()) {
        return Err(format!("unknown command '{command}'").into());
    }
    let grid = cli::load(&o)?;
    let c = Context { o: &o, grid: &grid, relation: cli::relation(&o)? };
    let failed = match command.as_str() {
        "alpha" => values::alpha(&c, out)?,
        "q" | "t" => values::depths(&c, command == "q", out)?,
        "tau-eff" => values::tau_eff(&c, out)?,
        "grid" => {
            grid::print(&grid, out);
            false
        }
        "map" => map::map(&c, out)?,
        "profile" => profile::profile(&c, out)?,
        other => return Err(format!("unknown command '{other}'").into()),
    };
    Ok(if failed { ExitCode::from(1) } else { ExitCode::SUCCESS })
}

fn main() -> ExitCode {
    // The font of every picture, compiled in: no font library is needed.
    if plotters::style::register_font("sans-serif", plotters::style::FontStyle::Normal, draw::text::FONT_BYTES).is_err() {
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
