//! Every error path of the core, with its code and message.

mod common;

use common::{text, with_field, with_line};

use common::synthetic::{Alpha, Form};
use trampedach::{Error, Grid};

/// Parse `text` and return the error, its line and its message.
fn refused(text: &str) -> (usize, String) {
    match Grid::parse(text, "bad.dat") {
        Err(e @ Error::Parse { line, column, .. }) => {
            assert_eq!(e.code(), -2);
            let m = e.to_string();
            let at = match column {
                None => format!("bad.dat, line {line}: "),
                Some(c) => {
                    // The column is where a field starts on that line.
                    let row = text.lines().nth(line - 1).unwrap();
                    assert!(c >= 1 && c <= row.len(), "column {c} on line {line}: {row}");
                    assert!(!row.as_bytes()[c - 1].is_ascii_whitespace(), "column {c} starts a field: {row}");
                    assert!(c == 1 || row.as_bytes()[c - 2].is_ascii_whitespace(), "column {c} starts a field: {row}");
                    format!("bad.dat, line {line}, column {c}: ")
                }
            };
            assert!(m.starts_with(&at), "message names file and line: {m}");
            (line, m)
        }
        Err(e) => panic!("expected a parse error, got {e:?}"),
        Ok(_) => panic!("expected a parse error, the text loaded"),
    }
}

#[test]
fn invalid_arguments() {
    let grid = Grid::embedded();
    let cases: [(f64, f64, &str); 7] = [
        (f64::NAN, 4.4, "teff"),
        (f64::INFINITY, 4.4, "teff"),
        (0.0, 4.4, "teff"),
        (-0.0, 4.4, "teff"),
        (-5000.0, 4.4, "teff"),
        (5000.0, f64::NAN, "log_g"),
        (5000.0, f64::NEG_INFINITY, "log_g"),
    ];
    for (teff, log_g, name) in cases {
        let e = grid.alpha(teff, log_g).unwrap_err();
        assert_eq!(e.code(), -1);
        assert!(matches!(e, Error::InvalidArgument { name: n, .. } if n == name), "{e:?}");
        assert!(e.to_string().starts_with(&format!("invalid argument: {name} = ")), "{e}");
        assert_eq!(grid.sigma_alpha(teff, log_g).unwrap_err().to_string(), e.to_string());
    }
    let file = common::synthetic(Form::Linear, Alpha::Table1);
    for tau in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        let e = file.hopf_q(5000.0, 4.0, tau).unwrap_err();
        assert!(matches!(e, Error::InvalidArgument { name: "tau", .. }), "{e:?}");
        assert!(matches!(file.t_of_tau(5000.0, 4.0, tau).unwrap_err(), Error::InvalidArgument { name: "tau", .. }));
    }
    for t in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        assert!(matches!(file.tau_of_t(5000.0, 4.0, t).unwrap_err(), Error::InvalidArgument { name: "t", .. }));
    }
    // T so large that (T/Teff)^4 overflows: not a number we can solve with.
    assert!(matches!(file.tau_of_t(100.0, 4.0, 1e300).unwrap_err(), Error::InvalidArgument { name: "t", .. }));
    // Teff outside the physical window: refused before anything is computed.
    assert!(matches!(file.tau_of_t(1e-300, 4.0, 1e300).unwrap_err(), Error::Unphysical { name: "teff", .. }));
}

#[test]
fn outside_as_an_error_when_asked_for_strict_interpolation() {
    let grid = Grid::embedded();
    let a = grid.alpha(8000.0, 4.4).unwrap();
    assert!(!a.is_inside());
    let e = a.inside_only().unwrap_err();
    assert_eq!(e.code(), 1);
    let m = e.to_string();
    assert!(m.contains("outside the grid") && m.contains("Teff = 8000 K") && m.contains("nearest point of their boundary"), "{m}");
    assert_eq!(grid.alpha(5774.501, 4.438).unwrap().inside_only(), Ok(1.76738799));
}

#[test]
fn no_hopf_table_in_table1() {
    assert!(Grid::embedded().has_hopf());
    let grid = Grid::table1();
    assert!(!grid.has_hopf() && grid.log_tau().is_none());
    for e in [
        grid.hopf_q(5774.0, 4.438, 1.0).unwrap_err(),
        grid.t_of_tau(5774.0, 4.438, 1.0).unwrap_err(),
        grid.tau_of_t(5774.0, 4.438, 5774.0).unwrap_err(),
        grid.tau_eff(5774.0, 4.438).unwrap_err(),
    ] {
        assert_eq!(e.code(), -2);
        let m = e.to_string();
        assert!(m.contains("no q(tau) table") && m.contains("Table 1") && m.contains("TtauFeH0.dat"), "{m}");
        // Words true for every caller: no Rust names (Python reads them too),
        // no Fortran routine.
        assert!(!m.contains("Grid::") && !m.contains("TTAU_INIT") && !m.contains("TRAMPEDACH_DATA"), "{m}");
    }
}

#[test]
fn io_errors_name_the_file() {
    let e = Grid::from_path("/nonexistent/TtauFeH0.dat").unwrap_err();
    assert_eq!(e.code(), -2);
    assert!(matches!(e, Error::Io { .. }));
    assert!(e.to_string().contains("/nonexistent/TtauFeH0.dat"), "{e}");
    let e = Grid::from_path(env!("CARGO_MANIFEST_DIR")).unwrap_err();
    assert!(e.to_string().contains("is a directory"), "{e}");
}

#[test]
fn a_good_file_loads_from_disk_also_with_windows_line_endings() {
    let dir = std::env::temp_dir().join(format!("trampedach-errors-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let unix = dir.join("unix.dat");
    let dos = dir.join("dos.dat");
    std::fs::write(&unix, text()).unwrap();
    std::fs::write(&dos, text().replace('\n', "\r\n")).unwrap();
    let a = Grid::from_path(&unix).unwrap();
    let b = Grid::from_path(&dos).unwrap();
    assert_eq!(a.nodes(), b.nodes());
    assert_eq!(a.hopf_q(5000.0, 4.0, 0.5).unwrap(), b.hopf_q(5000.0, 4.0, 0.5).unwrap());
    assert!(matches!(a.source(), trampedach::Source::File(p) if p.ends_with("unix.dat")));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn header_errors() {
    assert_eq!(refused("").0, 1);
    let (line, m) = refused("title only\n");
    assert!(line == 1 && m.contains("no counts") && m.contains("Ntau, Nsims"), "{m}");
    let (line, m) = refused("Ntau, Nsims  81  x\n");
    assert!(line == 1 && m.contains("'x' is not a whole number"), "{m}");
    let (line, m) = refused("Ntau, Nsims  81  37\n");
    assert!(line == 2 && m.contains("before the header rows Teff, log g"), "{m}");
    // Lines: 1 counts, 2 comment, 3 Teff, 4 log g, 5 [Fe/H], 6 alpha, 7 sigma, 8.. q rows.
    let (line, m) = refused(&with_line(4, |l| l.rsplit_once(' ').unwrap().0.to_string()));
    assert!(line == 4 && m.contains("log g row has 36 values, expected 37"), "{m}");
    let (line, m) = refused(&with_line(6, |l| format!("{l} 1.7")));
    assert!(line == 6 && m.contains("alpha row has 38 values"), "{m}");
    let (line, m) = refused(&with_line(3, |l| l.replacen(" 5774 ", " 5774 oops ", 1)));
    assert!(line == 3 && m.contains("'oops'") && m.contains("not a number"), "{m}");
    let (line, m) = refused(&with_line(3, |l| l.replacen(" 5774 ", " -5774 ", 1)));
    assert!(line == 3 && m.contains("Teff of column 2: -5774") && m.contains("100 K to 1e6 K"), "{m}");
    let (line, m) = refused(&with_line(4, |l| l.replacen(" 4.438 ", " 7.8e46 ", 1)));
    assert!(line == 4 && m.contains("log g of column 2: 7.8e46, expected a stellar log g"), "{m}");
    let (line, m) = refused(&with_line(7, |l| l.replacen(" 0.030 ", " NaN ", 1)));
    assert!(line == 7 && m.contains("sigma_alpha of column 2: NaN"), "{m}");
    let (line, m) = refused(&with_line(5, |l| l.replacen("0.00", "0.50", 1)));
    assert!(line == 5 && m.contains("mixed [Fe/H]"), "{m}");
    let (line, m) = refused("Ntau, Nsims 2 2\nTeff 5000 6000\n");
    assert!(line == 1 && m.contains("at least three are needed"), "{m}");
}

#[test]
fn duplicate_and_collinear_simulations() {
    // Column 3 given the Sun's (Teff, log g).
    let dup = with_line(3, |l| l.replacen(" 4962 ", " 5774 ", 1));
    let dup: String = dup
        .lines()
        .enumerate()
        .map(|(i, l)| if i + 1 == 4 { l.replacen("4.438 2.200", "4.438 4.438", 1) } else { l.to_string() } + "\n")
        .collect();
    let (line, m) = refused(&dup);
    assert!(line == 3 && m.contains("columns 2 and 3 are the same point"), "{m}");
    let collinear = "Ntau, Nsims 2 3\nTeff 4000 5000 6000\nlog g 3.0 3.0 3.0\nFeH 0 0 0\nalpha 1.7 1.7 1.7\nsigma 0.02 0.02 0.02\n-1.0 0.5 0.5 0.5\n0.0 0.7 0.7 0.7\n";
    let (line, m) = refused(collinear);
    assert!(line == 2 && m.contains("on one line"), "{m}");
}

#[test]
fn table_errors() {
    // Line 8 is the first q row (log10 tau = -5.0).
    let (line, m) = refused(&with_line(9, |l| l.rsplit_once(' ').unwrap().0.to_string()));
    assert!(line == 9 && m.contains("row has 37 numbers, expected 38"), "{m}");
    let (line, m) = refused(&with_line(9, |l| format!("{l} 0.5")));
    assert!(line == 9 && m.contains("row has 39 numbers"), "{m}");
    let (line, m) = refused(&with_line(10, |l| l.replacen("-4.8", "-4.95", 1)));
    assert!(line == 10 && m.contains("does not increase"), "{m}");
    let (line, m) = refused(&with_line(10, |l| l.replacen("-4.8", "-4.9", 1)));
    assert!(line == 10 && m.contains("repeats the row before: a row duplicated?"), "{m}");
    let (line, m) = refused(&with_line(88, |l| with_field(l, 0, "1.0D50")));
    assert!(line == 88 && m.contains("log10 tau = 1e50 is out of range"), "{m}");
    let (line, m) = refused(&with_line(12, |l| with_field(l, 1, "inf")));
    assert!(line == 12 && m.contains("q of column 1 is inf"), "{m}");
    let (line, m) = refused(&with_line(12, |l| l.replacen('D', "Q", 1)));
    assert!(line == 12 && m.contains("is not a number"), "{m}");
    // Cut in the middle of the last row.
    let t = text();
    let cut = &t[..t.len() - 200];
    let (line, m) = refused(cut);
    assert!(line == 88 && m.contains("expected 38"), "line {line}: {m}");
    // Header only, no q rows.
    let header: String = t.lines().take(7).map(|l| format!("{l}\n")).collect();
    let (line, m) = refused(&header);
    assert!(line == 8 && m.contains("ends after 0 rows of q(tau); line 1 counts 81"), "line {line}: {m}");
    // Negative q at the surface: T(tau -> 0) would not be positive.
    let (line, m) = refused(&with_line(8, |l| with_field(l, 1, "-0.1")));
    assert!(line == 8 && m.contains("column 1") && m.contains("must be > 0"), "{m}");
}

/// Line 1's counts against the file: a depth row deleted, an extra row,
/// the counts edited, a column too few.
#[test]
fn the_counts_of_line_1_are_checked() {
    let t = text();
    let lines: Vec<&str> = t.lines().collect();
    let without = |k: usize| -> String { lines.iter().enumerate().filter(|&(i, _)| i + 1 != k).map(|(_, l)| format!("{l}\n")).collect() };
    // A row deleted is named where the depth grid breaks.
    let (line, m) = refused(&without(50));
    assert!(line == 50 && m.contains("steps from -0.9 to -0.7, 2.0 times the step before: a row missing?"), "line {line}: {m}");
    assert!(m.contains("ends after 80 rows of q(tau); line 1 counts 81"), "line {line}: {m}");
    let (line, m) = refused(&format!("{t}{}\n", lines[87].replacen(" 3.00000000", " 3.10000000", 1)));
    assert!(line == 89 && m.contains("more than the 81 rows"), "line {line}: {m}");
    let (line, m) = refused(&with_line(1, |l| l.replacen("81", "80", 1)));
    assert!(line == 88 && m.contains("more than the 80 rows"), "line {line}: {m}");
    let (line, m) = refused(&with_line(1, |l| l.replacen("37", "36", 1)));
    assert!(line == 3 && m.contains("Teff row has 37 values, expected 36 (line 1 counts)"), "line {line}: {m}");
    // The real file, with its count edited and with a depth row deleted.
    let real = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/data/TtauFeH0.dat")).unwrap();
    assert!(Grid::parse(&real, "TtauFeH0.dat").is_ok());
    let (line, m) = refused(&real.replacen("          82", "          81", 1));
    assert!(line == 88 && m.contains("more than the 81 rows"), "line {line}: {m}");
    let cut: String = real.lines().enumerate().filter(|&(i, _)| i != 40).map(|(_, l)| format!("{l}\n")).collect();
    let (line, m) = refused(&cut);
    assert!(line == 41 && m.contains("steps from -1.85185194 to -1.69135785, 2.0 times the step before: a row missing?"), "line {line}: {m}");
}

#[test]
fn every_code_is_distinct_and_has_a_meaning() {
    use trampedach::error::*;
    let mut sorted = IERR_CODES.to_vec();
    sorted.sort();
    sorted.dedup();
    assert_eq!(sorted.len(), IERR_CODES.len());
    let meanings: Vec<&str> = IERR_CODES.iter().map(|&c| ierr_meaning(c)).collect();
    assert!(meanings.iter().all(|m| !m.is_empty() && !m.ends_with('\0')));
    assert_eq!(ierr_meaning(12345), "not an IERR code of trampedach");
    let e = Error::AlreadyLoaded { requested: "b.dat".into(), loaded: "file a.dat".into() };
    assert!(e.to_string().contains("b.dat") && e.to_string().contains("a.dat"));
    let e = Error::Internal { message: "boom".into() };
    assert!(e.to_string().contains("boom") && e.to_string().contains("please report"));
}
