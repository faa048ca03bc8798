//! SYNTHETIC grids in the layout of `TtauFeH0.dat`, for tests only.
//!
//! The header holds the 37 real (Teff, log g, [Fe/H], alpha, sigma_alpha) of
//! Table 1 (or, on request, alpha and sigma from a linear function), but the
//! q(tau) columns come from closed forms defined here. Nothing in these files
//! is the paper's q(tau). The first line of every file says so.
//!
//! Coordinates: u = log10 Teff, v = log10 g, x = log10 tau, with the Sun
//! (u0, v0) = (log10 5774, 4.438) as origin. The Fortran test
//! tests/fortran/synthetic_f90.f90 repeats `q_linear` and must match it.
#![allow(dead_code)]

/// log10 Teff and log g of the solar simulation: the forms' origin.
pub const LOG_G0: f64 = 4.438;
pub fn u0() -> f64 {
    5774f64.log10()
}

/// Which closed form fills the q columns.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Form {
    /// Linear in (u, v) at fixed tau: triangle interpolation reproduces it.
    Linear,
    /// Quadratic in (u, v): interpolation has a real error.
    Curved,
}

/// Where the alpha and sigma rows come from.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Alpha {
    /// The published Table 1 values (real).
    Table1,
    /// `alpha_linear` and `sigma_linear` (for the exactness test).
    Linear,
}

/// Smooth step from 0 (surface) to 1 (deep), centred at log10 tau = -0.3.
pub fn step(x: f64) -> f64 {
    0.5 * (1.0 + ((x + 0.3) / 0.5).tanh())
}
pub fn dstep_dx(x: f64) -> f64 {
    let c = ((x + 0.3) / 0.5).cosh();
    0.5 / (0.5 * c * c)
}

/// q and dq/dx of the linear form.
pub fn q_linear(u: f64, v: f64, x: f64) -> (f64, f64) {
    let (du, dv) = (u - u0(), v - LOG_G0);
    let s = step(x);
    let q = 0.42 + 0.53 * s + du * (0.6 + 0.4 * s) + dv * (-0.02 + 0.03 * s);
    let d = (0.53 + 0.4 * du + 0.03 * dv) * dstep_dx(x);
    (q, d)
}

/// q and dq/dx of the curved form.
pub fn q_curved(u: f64, v: f64, x: f64) -> (f64, f64) {
    let (du, dv) = (u - u0(), v - LOG_G0);
    let (q, d) = q_linear(u, v, x);
    let s = step(x);
    (q + 3.0 * du * du * (1.0 - 0.5 * s) + 0.01 * dv * dv, d - 1.5 * du * du * dstep_dx(x))
}

pub fn q_form(form: Form, u: f64, v: f64, x: f64) -> (f64, f64) {
    match form {
        Form::Linear => q_linear(u, v, x),
        Form::Curved => q_curved(u, v, x),
    }
}

pub fn alpha_linear(u: f64, v: f64) -> f64 {
    1.76 + 1.5 * (u - u0()) - 0.04 * (v - LOG_G0)
}
pub fn sigma_linear(u: f64, v: f64) -> f64 {
    0.03 + 0.1 * (u - u0()) + 0.002 * (v - LOG_G0)
}

/// The log10 tau grid: -5 to +3 in steps of 0.1 dex (81 depths).
pub fn log_tau_grid() -> Vec<f64> {
    (-50..=30).map(|i| i as f64 / 10.0).collect()
}

/// A NON-UNIFORM log10 tau grid, -5 to +3 in 81 depths, densest near
/// log10 tau = -1 (steps from 0.03 to 0.17 dex), its values not round: a
/// layout other than the real file's (uniform to 1e-8), for the parser and
/// the interval search. x = -1 + 4 (0.3 y + 0.7 y |y|) for
/// y uniform in [-1, 1], rounded to 8 decimals.
pub fn log_tau_grid_nonuniform() -> Vec<f64> {
    (0..=80)
        .map(|i| {
            let y = i as f64 / 40.0 - 1.0;
            let x = -1.0 + 4.0 * (0.3 * y + 0.7 * y * y.abs());
            (x * 1e8).round() / 1e8
        })
        .collect()
}

/// Which log10 tau grid a file is written on.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Depths {
    /// `log_tau_grid`: 0.1 dex steps.
    Uniform,
    /// `log_tau_grid_nonuniform`.
    NonUniform,
}

impl Depths {
    pub fn log_tau(self) -> Vec<f64> {
        match self {
            Depths::Uniform => log_tau_grid(),
            Depths::NonUniform => log_tau_grid_nonuniform(),
        }
    }
}

/// A Table 1 row: (sim, Teff, log g, alpha, sigma).
pub type Row = (u32, f64, f64, f64, f64);

/// Table 1 rows.
pub fn table1() -> Vec<Row> {
    include_str!("../../data/trampedach2014_table1.dat")
        .lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
        .map(|l| {
            let f: Vec<&str> = l.split_whitespace().collect();
            (f[0].parse().unwrap(), f[2].parse().unwrap(), f[4].parse().unwrap(), f[6].parse().unwrap(), f[7].parse().unwrap())
        })
        .collect()
}

/// Column order of the file: not Table 1's. As in the CDS file, the solar
/// simulation (30) is the second column.
pub fn column_order() -> Vec<usize> {
    let mut order: Vec<usize> = (0..37).filter(|&k| k != 29).collect();
    order.insert(1, 29);
    order
}

/// Fortran-style D exponent, shortest representation that reads back exactly.
fn fortran(v: f64) -> String {
    format!("{v:E}").replace('E', "D")
}

/// The text of a synthetic grid file on the uniform depth grid.
pub fn grid_text(form: Form, alpha: Alpha) -> String {
    grid_text_on(form, alpha, Depths::Uniform)
}

/// The text of a synthetic grid file on the given depth grid.
pub fn grid_text_on(form: Form, alpha: Alpha, depths: Depths) -> String {
    let rows = table1();
    let cols: Vec<_> = column_order().into_iter().map(|k| rows[k]).collect();
    // Line 1 holds the counts, as in TtauFeH0.dat (a Fortran reader of
    // `12x,2I12` reads them too), then says what the file is.
    let mut s = format!(
        "Ntau, Nsims {:>12}{:>12}  SYNTHETIC test grid, form {form:?}, alpha {alpha:?}, depths {depths:?}: written by \
         tests/common/synthetic.rs; q(tau) is a closed form, NOT the data of Trampedach et al. (2014)\n",
        depths.log_tau().len(),
        cols.len()
    );
    s.push_str("# Layout of TtauFeH0.dat (CDS J/MNRAS/442/805): header rows, then log10(tau) and q per column\n");
    let row = |s: &mut String, label: &str, f: &dyn Fn(&Row) -> String| {
        s.push_str(label);
        for c in &cols {
            s.push(' ');
            s.push_str(&f(c));
        }
        s.push('\n');
    };
    row(&mut s, "Teff", &|c| format!("{}", c.1));
    row(&mut s, "log g", &|c| format!("{:.3}", c.2));
    row(&mut s, "[Fe/H]", &|_| "0.00".into());
    match alpha {
        Alpha::Table1 => {
            row(&mut s, "alpha MLT", &|c| format!("{:.3}", c.3));
            row(&mut s, "sigma alpha", &|c| format!("{:.3}", c.4));
        }
        Alpha::Linear => {
            row(&mut s, "alpha MLT", &|c| fortran(alpha_linear(c.1.log10(), c.2)));
            row(&mut s, "sigma alpha", &|c| fortran(sigma_linear(c.1.log10(), c.2)));
        }
    }
    for x in depths.log_tau() {
        s.push_str(&format!("{x:11.8}"));
        for c in &cols {
            s.push(' ');
            s.push_str(&fortran(q_form(form, c.1.log10(), c.2, x).0));
        }
        s.push('\n');
    }
    s
}
