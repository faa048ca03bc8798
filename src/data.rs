//! Readers for the data sources, both compiled in: the grid file
//! `TtauFeH0.dat` (CDS catalogue J/MNRAS/442/805) and Table 1 of Paper II.
//!
//! Layout of the grid file (docs/method.md): line 1 the counts (`Ntau, Nsims
//! 82 37`: depths, then simulations); a Teff row, a log g row, an [Fe/H]
//! row, an alpha row and a sigma-alpha row, each its label (`Teff/[K]`,
//! `log g`, `[Fe/H]`, `MLT alpha`, `sig alpha` in the real file; [`HEADER`]
//! lists the spellings accepted), by which it is found, followed by Nsims
//! numbers; then Ntau rows, one per optical depth: log10 tau
//! followed by Nsims values of q. Columns are identified by their own
//! (Teff, log g), never by position. Blank lines and lines starting with `#`
//! or `!` after line 1 are comments. Fortran `D` exponents are accepted.

use std::io::{BufRead, Read};
use std::sync::Arc;

use crate::error::{Clip, Error, Number};

/// Table 1 of Trampedach et al. (2014, MNRAS 445, 4366), compiled in.
pub(crate) const TABLE1: &str = include_str!("../data/trampedach2014_table1.dat");

/// The grid file of Trampedach et al. (2014, MNRAS 442, 805), CDS
/// J/MNRAS/442/805 `TtauFeH0.dat`, byte for byte (data/README.md), compiled
/// in: the default source.
pub(crate) const TTAU_FEH0: &str = include_str!("../data/TtauFeH0.dat");

/// One simulation of the grid.
#[derive(Clone, Debug, PartialEq)]
pub struct Node {
    /// Simulation number in Table 1 of the paper, when the node is one of them.
    pub sim: Option<u32>,
    /// Effective temperature, K.
    pub teff: f64,
    /// log10 of the surface gravity in cm s^-2.
    pub log_g: f64,
    /// Metallicity [Fe/H], dex.
    pub feh: f64,
    /// Calibrated mixing-length parameter.
    pub alpha: f64,
    /// Standard deviation of alpha (fluctuations in time).
    pub sigma_alpha: f64,
}

/// q(log10 tau) for each node, on a common log10 tau grid.
#[derive(Clone, Debug)]
pub(crate) struct HopfColumns {
    pub log_tau: Vec<f64>,
    /// `q[k]` is node k's column.
    pub q: Vec<Vec<f64>>,
    /// Line of each log10 tau row, for messages about the table.
    pub lines: Vec<usize>,
}

/// What the header says beyond the nodes.
#[derive(Clone, Debug, Default)]
pub(crate) struct HeaderLines {
    /// The text after the counts on line 1, if any (a synthetic test grid
    /// says so there).
    pub title: Option<String>,
    /// The line of the Teff row, for messages about the nodes.
    pub teff: usize,
}

pub(crate) fn parse_table1(text: &str) -> Vec<Node> {
    text.lines()
        .filter(|l| !l.trim_start().starts_with('#') && !l.trim().is_empty())
        .map(|l| {
            let f: Vec<&str> = l.split_whitespace().collect();
            let num = |k: usize| f[k].parse::<f64>().expect("Table 1 is well formed");
            Node {
                sim: Some(f[0].parse().expect("Table 1 simulation number")),
                teff: num(2),
                log_g: num(4),
                feh: 0.0,
                alpha: num(6),
                sigma_alpha: num(7),
            }
        })
        .collect()
}

/// A number as Fortran writes it: `1.5D-03` as well as `1.5E-03`.
fn number(token: &str) -> Option<f64> {
    if token.contains(['D', 'd']) {
        token.replace(['D', 'd'], "E").parse().ok()
    } else {
        token.parse().ok()
    }
}

fn is_comment(line: &str) -> bool {
    let t = line.trim_start();
    t.is_empty() || t.starts_with('#') || t.starts_with('!')
}

/// Split a header row into its label words and its numbers. Labels are the
/// leading tokens that are not numbers; after the first number every token
/// must be one.
fn header_numbers(file: &Arc<str>, line_no: usize, line: &str, what: &str) -> Result<Vec<f64>, Error> {
    let tokens: Vec<&str> = line.split_whitespace().collect();
    let first = tokens.iter().position(|t| number(t).is_some()).unwrap_or(tokens.len());
    let mut values = Vec::with_capacity(tokens.len() - first);
    for (k, t) in tokens[first..].iter().enumerate() {
        match number(t) {
            Some(v) => values.push(v),
            None => {
                return Err(Error::parse_at(
                    file,
                    line_no,
                    field_column(line, first + k),
                    format!("{what} row: token '{}' after value {k} is not a number", Clip(t)),
                ));
            }
        }
    }
    Ok(values)
}

/// One line of input with its 1-based number, or why it could not be read.
pub(crate) type Line = Result<(usize, String), Error>;

/// The lines of in-memory text.
pub(crate) fn text_lines(text: &str) -> impl Iterator<Item = Line> + '_ {
    text.lines().enumerate().map(|(i, l)| Ok((i + 1, l.to_string())))
}

/// Longest line accepted: a real row is under 1 kB.
const MAX_LINE: u64 = 1 << 20;

/// The lines of a file, read as they are needed: a file of garbage is refused
/// at its first bad line, however large it is.
pub(crate) fn reader_lines<R: BufRead>(mut reader: R, file: Arc<str>) -> impl Iterator<Item = Line> {
    let mut n = 0;
    let mut done = false;
    std::iter::from_fn(move || {
        if done {
            return None;
        }
        n += 1;
        let mut buf = Vec::new();
        let fail = |done: &mut bool, e: Error| {
            *done = true;
            Some(Err(e))
        };
        match reader.by_ref().take(MAX_LINE).read_until(b'\n', &mut buf) {
            Ok(0) => {
                done = true;
                None
            }
            Ok(len) if len as u64 == MAX_LINE && buf.last() != Some(&b'\n') => {
                fail(&mut done, Error::parse(&file, n, format!("line longer than {MAX_LINE} bytes: not a grid file")))
            }
            Ok(_) => {
                while matches!(buf.last(), Some(b'\n' | b'\r')) {
                    buf.pop();
                }
                match String::from_utf8(buf) {
                    Ok(line) => Some(Ok((n, line))),
                    Err(_) => fail(&mut done, Error::parse(&file, n, "not text (invalid UTF-8): not a grid file")),
                }
            }
            Err(e) => fail(&mut done, Error::Io { file: Arc::clone(&file), message: e.to_string().into() }),
        }
    })
}

/// One header row of the CDS file: what it holds, the labels it may carry,
/// and which values it takes.
struct HeaderRow {
    what: &'static str,
    /// Its label in the real file, for messages.
    label: &'static str,
    /// The accepted labels, lower case, words joined by one blank.
    labels: &'static [&'static str],
    ok: fn(f64) -> bool,
    expected: &'static str,
}

/// The header rows, in the real file's order (each is found by its label,
/// in any order). Teff and log g are also the triangulation's
/// coordinates: a stellar range keeps them of comparable size.
const HEADER: [HeaderRow; 5] = [
    HeaderRow {
        what: "Teff",
        label: "Teff/[K]",
        labels: &["teff/[k]", "teff", "teff/k", "teff [k]", "teff[k]"],
        ok: |v| (100.0..=1e6).contains(&v),
        expected: "a stellar Teff, 100 K to 1e6 K",
    },
    HeaderRow { what: "log g", label: "log g", labels: &["log g", "logg", "log_g", "log10 g"], ok: |v| (-5.0..=15.0).contains(&v), expected: "a stellar log g, -5 to 15" },
    HeaderRow { what: "[Fe/H]", label: "[Fe/H]", labels: &["[fe/h]", "fe/h", "feh"], ok: |_| true, expected: "a finite number" },
    HeaderRow { what: "alpha", label: "MLT alpha", labels: &["mlt alpha", "alpha mlt", "alpha", "alpha_mlt"], ok: |v| v > 0.0, expected: "a finite number > 0" },
    HeaderRow {
        what: "sigma_alpha",
        label: "sig alpha",
        labels: &["sig alpha", "sigma alpha", "sigma_alpha", "sig_alpha", "sigma"],
        ok: |v| v >= 0.0,
        expected: "a finite number >= 0",
    },
];

/// The labels line 1 may carry before its counts.
const COUNT_LABELS: [&str; 3] = ["ntau, nsims", "ntau nsims", "ntau,nsims"];

/// The label words of a row (the tokens before its first number), lower
/// case, joined by one blank.
fn label_of(line: &str) -> String {
    let words: Vec<&str> = line.split_whitespace().take_while(|t| number(t).is_none()).collect();
    words.join(" ").to_lowercase()
}


/// The counts of line 1, `Ntau, Nsims  82  37`: label words, then the
/// number of depths and of simulations, then (optionally) a title.
struct Counts {
    depths: usize,
    columns: usize,
    title: Option<String>,
}

fn parse_counts(file: &Arc<str>, line: &str) -> Result<Counts, Error> {
    let fail = |what: String| {
        Error::parse(file, 1, format!("{what}; line 1 holds the counts, as in TtauFeH0.dat: 'Ntau, Nsims  82  37' (depths, then simulations)"))
    };
    let tokens: Vec<&str> = line.split_whitespace().collect();
    let Some(first) = tokens.iter().position(|t| number(t).is_some()) else {
        return Err(fail("no counts".into()));
    };
    let label = label_of(line);
    if !COUNT_LABELS.contains(&label.as_str()) {
        return Err(fail(format!("label '{}' is not 'Ntau, Nsims'", Clip(&label))));
    }
    let count = |k: usize, what: &str| -> Result<usize, Error> {
        let t = tokens.get(first + k).copied().unwrap_or("");
        match t.parse::<usize>() {
            Ok(n) if n > 0 => Ok(n),
            _ => Err(fail(format!("{what} '{}' is not a whole number > 0", Clip(t)))),
        }
    };
    let (depths, columns) = (count(0, "the number of depths")?, count(1, "the number of simulations")?);
    if depths < 2 {
        return Err(fail(format!("{depths} depth: at least 2 are needed")));
    }
    if columns < 3 {
        return Err(fail(format!("{columns} simulations: at least three are needed to triangulate")));
    }
    let rest = tokens[first + 2..].join(" ");
    Ok(Counts { depths, columns, title: (!rest.is_empty()).then_some(rest) })
}

/// Parse a grid file in the layout of `TtauFeH0.dat`. Returns the nodes
/// (with alpha and sigma from the file) and their q columns.
pub(crate) fn parse_cds(lines: impl Iterator<Item = Line>, file: &Arc<str>) -> Result<(Vec<Node>, HopfColumns, HeaderLines), Error> {
    let mut lines = lines;
    let Some((_, first)) = lines.next().transpose()? else {
        return Err(Error::parse(file, 1, "empty file: expected the counts 'Ntau, Nsims', then the Teff row"));
    };
    let counts = parse_counts(file, &first)?;
    let mut content = lines.filter(|l| !matches!(l, Ok((_, text)) if is_comment(text)));
    let (nodes, header_lines) = parse_header(&mut content, file, counts.columns)?;
    let last_header = header_lines[HEADER.len() - 1];
    let columns = parse_rows(content, file, nodes.len(), counts.depths, last_header)?;
    Ok((nodes, columns, HeaderLines { title: counts.title, teff: header_lines[0] }))
}

/// The 1-based character column where whitespace-separated field `k`
/// (0-based) of `line` starts.
fn field_column(line: &str, k: usize) -> usize {
    let mut fields = 0;
    let mut in_field = false;
    for (column, c) in line.chars().enumerate() {
        if c.is_whitespace() {
            in_field = false;
        } else if !in_field {
            if fields == k {
                return column + 1;
            }
            fields += 1;
            in_field = true;
        }
    }
    line.chars().count() + 1
}

/// The five header rows (Teff, log g, [Fe/H], alpha, sigma_alpha), each
/// found by its label and of `ncol` values; the nodes and the line of each row.
fn parse_header(content: &mut impl Iterator<Item = Line>, file: &Arc<str>, ncol: usize) -> Result<(Vec<Node>, [usize; 5]), Error> {
    let mut header: [Vec<f64>; 5] = Default::default();
    let mut header_lines = [0usize; 5];
    let mut last_line = 1;
    for _ in 0..HEADER.len() {
        let missing = || HEADER.iter().zip(header_lines).filter(|(_, n)| *n == 0).map(|(r, _)| r.what).collect::<Vec<_>>().join(", ");
        let Some((n, line)) = content.next().transpose()? else {
            return Err(Error::parse(file, last_line + 1, format!("file ends before the header rows {}", missing())));
        };
        last_line = n;
        let label = label_of(&line);
        let Some(r) = HEADER.iter().position(|row| row.labels.contains(&label.as_str())) else {
            let found = if label.is_empty() { "a row without a label".to_string() } else { format!("the label '{}'", Clip(&label)) };
            let due = HEADER.iter().zip(header_lines).find(|(_, n)| *n == 0).map_or(&HEADER[0], |(r, _)| r);
            let message = format!("found {found} where a header row is due: missing {}? (the {} row is labelled '{}' in TtauFeH0.dat)", missing(), due.what, due.label);
            return Err(Error::parse(file, n, message));
        };
        let row = &HEADER[r];
        if header_lines[r] != 0 {
            return Err(Error::parse(file, n, format!("a second {} row (the first is on line {})", row.what, header_lines[r])));
        }
        let values = header_numbers(file, n, &line, row.what)?;
        if values.len() != ncol {
            return Err(Error::parse(file, n, format!("{} row has {} values, expected {ncol} (line 1 counts)", row.what, values.len())));
        }
        if let Some((k, v)) = values.iter().enumerate().find(|(_, v)| !(v.is_finite() && (row.ok)(**v))) {
            // The labels come first: value k is field (labels + k) of the line.
            let labels = line.split_whitespace().count() - values.len();
            let at = field_column(&line, labels + k);
            return Err(Error::parse_at(file, n, at, format!("{} of column {}: {}, expected {}", row.what, k + 1, Number(*v), row.expected)));
        }
        header_lines[r] = n;
        header[r] = values;
    }
    let nodes: Vec<Node> = (0..ncol)
        .map(|k| Node { sim: None, teff: header[0][k], log_g: header[1][k], feh: header[2][k], alpha: header[3][k], sigma_alpha: header[4][k] })
        .collect();
    for k in 1..ncol {
        if (nodes[k].feh - nodes[0].feh).abs() > 1e-6 {
            let message = format!("mixed [Fe/H]: column {} has {}, column 1 has {}; a grid file holds one metallicity", k + 1, nodes[k].feh, nodes[0].feh);
            return Err(Error::parse(file, header_lines[2], message));
        }
        if let Some(j) = (0..k).find(|&j| nodes[j].teff == nodes[k].teff && nodes[j].log_g == nodes[k].log_g) {
            let message = format!("columns {} and {} are the same point (Teff = {}, log g = {})", j + 1, k + 1, nodes[k].teff, nodes[k].log_g);
            return Err(Error::parse(file, header_lines[0], message));
        }
    }
    Ok((nodes, header_lines))
}

/// The `depths` rows of q(tau) after the header (which ends on line
/// `last_header`): log10 tau increasing, then `ncol` values of q.
fn parse_rows(content: impl Iterator<Item = Line>, file: &Arc<str>, ncol: usize, depths: usize, last_header: usize) -> Result<HopfColumns, Error> {
    let mut log_tau = Vec::with_capacity(depths);
    let mut q: Vec<Vec<f64>> = vec![Vec::with_capacity(depths); ncol];
    let mut row_lines = Vec::with_capacity(depths);
    let mut last_line = last_header;
    for item in content {
        let (n, line) = item?;
        if log_tau.len() == depths {
            return Err(Error::parse(file, n, format!("more than the {depths} rows of q(tau) that line 1 counts")));
        }
        let label = label_of(&line);
        if let Some(row) = HEADER.iter().find(|row| row.labels.contains(&label.as_str())) {
            return Err(Error::parse(file, n, format!("a second {} row, after the header (which ends on line {last_header})", row.what)));
        }
        let mut count = 0;
        for (k, t) in line.split_whitespace().enumerate() {
            let Some(v) = number(t) else {
                return Err(Error::parse_at(file, n, field_column(&line, k), format!("token '{}' (field {}) is not a number", Clip(t), k + 1)));
            };
            if !v.is_finite() {
                let what = if k == 0 { "log10 tau".to_string() } else { format!("q of column {k}") };
                return Err(Error::parse_at(file, n, field_column(&line, k), format!("{what} is {v}, expected a finite number")));
            }
            if k == 0 {
                check_log_tau(file, n, v, log_tau.last().copied())?;
                log_tau.push(v);
            } else if k <= ncol {
                q[k - 1].push(v);
            }
            count += 1;
        }
        if count != ncol + 1 {
            return Err(Error::parse(file, n, format!("row has {count} numbers, expected {} (log10 tau and {ncol} values of q)", ncol + 1)));
        }
        row_lines.push(n);
        last_line = n;
    }
    if log_tau.len() < depths {
        let short = format!("file ends after {} rows of q(tau); line 1 counts {depths}", log_tau.len());
        return Err(match gap(&log_tau) {
            Some(k) => {
                let (a, b) = (log_tau[k - 1], log_tau[k]);
                let times = (b - a) / step_before(&log_tau, k);
                Error::parse(file, row_lines[k], format!("log10 tau steps from {a} to {b}, {times:.1} times the step before: a row missing? ({short})"))
            }
            None => Error::parse(file, last_line + 1, short),
        });
    }
    Ok(HopfColumns { log_tau, q, lines: row_lines })
}

/// The step into row k from its neighbours' side: the step before it, or
/// for the second row the step after.
fn step_before(x: &[f64], k: usize) -> f64 {
    if k >= 2 { x[k - 1] - x[k - 2] } else { x[2] - x[1] }
}

/// The row after which a depth is missing: the one step of the depth grid
/// at least 1.5 times both its neighbours (None where no step stands out,
/// as on a grid that widens smoothly).
fn gap(x: &[f64]) -> Option<usize> {
    if x.len() < 3 {
        return None;
    }
    let steps: Vec<f64> = x.windows(2).map(|w| w[1] - w[0]).collect();
    let outstanding: Vec<usize> = (0..steps.len())
        .filter(|&i| {
            let before = if i > 0 { steps[i - 1] } else { f64::INFINITY };
            let after = steps.get(i + 1).copied().unwrap_or(f64::INFINITY);
            let wide = |other: f64| other.is_infinite() || steps[i] >= 1.5 * other;
            wide(before) && wide(after) && (i > 0 || i + 1 < steps.len())
        })
        .collect();
    // Row i + 1 is the one after the gap.
    if let [i] = outstanding[..] { Some(i + 1) } else { None }
}

/// log10 tau of a row: tau = 10^x a positive, finite double with room to
/// spare, and increasing from the row before.
fn check_log_tau(file: &Arc<str>, line: usize, x: f64, previous: Option<f64>) -> Result<(), Error> {
    if x.abs() >= 300.0 {
        return Err(Error::parse(file, line, format!("log10 tau = {} is out of range, expected -300 < log10 tau < 300", Number(x))));
    }
    match previous {
        Some(prev) if x == prev => Err(Error::parse(file, line, format!("log10 tau = {x} repeats the row before: a row duplicated?"))),
        Some(prev) if x < prev => Err(Error::parse(file, line, format!("log10 tau = {x} does not increase (previous row has {prev})"))),
        _ => Ok(()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table1_has_37_simulations_with_the_sun_at_30() {
        let t = parse_table1(TABLE1);
        assert_eq!(t.len(), 37);
        let sun = &t[29];
        assert_eq!((sun.sim, sun.teff, sun.log_g, sun.alpha, sun.sigma_alpha), (Some(30), 5774.0, 4.438, 1.764, 0.030));
    }

    #[test]
    fn fortran_exponents() {
        assert_eq!(number("1.5D-03"), Some(1.5e-3));
        assert_eq!(number("-2.0d+1"), Some(-20.0));
        assert_eq!(number("Teff"), None);
    }
}
