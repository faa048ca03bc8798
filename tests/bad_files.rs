//! Bad data files through the C ABI, by TTAU_INIT and by TRAMPEDACH_DATA.
//!
//! The grid is loaded once per process, so each case runs in a child process:
//! this test binary re-runs itself with the ignored test `child` selected and
//! the case in its environment. The child calls the exported functions as a
//! Fortran code would and prints one `RESULT <ierr> <message>` line per call.

mod common;

use common::{text, with_field, with_line};

use std::ffi::c_char;
use std::path::{Path, PathBuf};
use std::process::Command;

use trampedach::ffi::{self, FInt};

/// The real data file, which loads.
const REAL: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/data/TtauFeH0.dat");

/// One call's IERR and the thread's message after it.
fn report(ierr: FInt) {
    let mut buf = vec![b' '; 600];
    unsafe { ffi::ttau_errmsg_(buf.as_mut_ptr().cast::<c_char>(), buf.len()) };
    let msg = String::from_utf8_lossy(&buf).trim_end().to_string();
    println!("RESULT {ierr} {msg}");
}

fn init(path: &str) -> FInt {
    let mut ierr = 99;
    unsafe { ffi::ttau_init_(path.as_ptr().cast::<c_char>(), &mut ierr, path.len()) };
    ierr
}

fn alpha() -> FInt {
    let (mut a, mut ierr) = (0.0, 99);
    unsafe { ffi::alpha_interp_(&5774.0, &4.438, &mut a, &mut ierr) };
    assert!(if ierr < 0 { a.is_nan() } else { a.is_finite() }, "alpha {a} with IERR {ierr}");
    ierr
}

fn hopf() -> FInt {
    let (mut q, mut d, mut ierr) = (0.0, 0.0, 99);
    unsafe { ffi::hopf_q_(&5774.0, &4.438, &0.5, &mut q, &mut d, &mut ierr) };
    assert!(if ierr < 0 { q.is_nan() && d.is_nan() } else { q.is_finite() }, "q {q} with IERR {ierr}");
    ierr
}

/// Runs only in a child process started by `run`.
#[test]
#[ignore = "run in a child process by the bad-file tests"]
fn child() {
    let path = std::env::var("TRAMPEDACH_CHILD_PATH").expect("started by run()");
    let by_init = std::env::var("TRAMPEDACH_CHILD_MODE").unwrap() == "init";
    if by_init {
        report(init(&path));
    }
    report(alpha());
    report(alpha());
    report(hopf());
    report(init(&path));
    report(init("/another/TtauFeH0.dat"));
    // A load that failed loaded nothing: the real file loads now.
    report(init(REAL));
    report(alpha());
    let mut n = 0;
    unsafe { ffi::ttau_load_count_(&mut n) };
    println!("LOADS {n}");
}

/// (IERR, message) of each call in the child, and its load count.
fn run(path: &Path, by_init: bool) -> (Vec<(i32, String)>, i32) {
    let mut cmd = Command::new(std::env::current_exe().unwrap());
    cmd.args(["child", "--exact", "--ignored", "--nocapture", "--test-threads=1"])
        .env("TRAMPEDACH_CHILD_PATH", path)
        .env("TRAMPEDACH_CHILD_MODE", if by_init { "init" } else { "env" })
        .env_remove("TRAMPEDACH_VERBOSE");
    if by_init {
        cmd.env_remove("TRAMPEDACH_DATA");
    } else {
        cmd.env("TRAMPEDACH_DATA", path);
    }
    let out = cmd.output().unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "child failed for {}:\n{stdout}\n{}", path.display(), String::from_utf8_lossy(&out.stderr));
    // Silent: the library wrote nothing to stderr (the harness writes nothing there either).
    assert_eq!(String::from_utf8_lossy(&out.stderr), "", "stderr of the child");
    let results = stdout
        .lines()
        .filter_map(|l| l.strip_prefix("RESULT "))
        .map(|l| {
            let (code, msg) = l.split_once(' ').unwrap_or((l, ""));
            (code.parse().unwrap(), msg.to_string())
        })
        .collect();
    let loads = stdout.lines().find_map(|l| l.strip_prefix("LOADS ")).expect("load count").parse().unwrap();
    (results, loads)
}

struct Dir(PathBuf);
impl Drop for Dir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

/// Garbage: bytes from a generator, invalid as text.
fn garbage(bytes: usize) -> Vec<u8> {
    let mut rng = common::Rng(42);
    let mut v = Vec::with_capacity(bytes + 8);
    while v.len() < bytes {
        v.extend_from_slice(&rng.next_u64().to_le_bytes());
    }
    v.truncate(bytes);
    v
}

/// Every later call gets the same -2 and the same message, TTAU_INIT with the
/// same path tries again and fails the same way, another missing path fails
/// on its own, and the real file then loads: a failed load loaded nothing.
fn assert_refused(path: &Path, by_init: bool, line: Option<usize>, reason: &str) {
    let (results, loads) = run(path, by_init);
    // The failed load, the retry with the same path, the other path, the real file.
    assert_eq!(loads, 4, "{results:?}");
    let (first_code, first_msg) = &results[0];
    let name = path.display().to_string();
    assert_eq!(*first_code, -2, "{name}: {first_msg}");
    assert!(first_msg.contains(&name), "message names the file: {first_msg}");
    if let Some(n) = line {
        let named = first_msg.contains(&format!("{name}, line {n}: ")) || first_msg.contains(&format!("{name}, line {n}, column "));
        assert!(named, "message names line {n}: {first_msg}");
        // A column, when named, is where the offending token starts on that line.
        if let Some(at) = first_msg.strip_prefix(&format!("{name}, line {n}, column ")) {
            let column: usize = at.split(':').next().unwrap().parse().unwrap();
            let text = std::fs::read_to_string(path).unwrap();
            let row = text.lines().nth(n - 1).unwrap();
            let token = row[column - 1..].split_whitespace().next().unwrap();
            assert!(column == 1 || row.as_bytes()[column - 2].is_ascii_whitespace(), "column {column} starts a token: {row}");
            let (msg, tok) = (first_msg.to_lowercase(), token.to_lowercase());
            assert!(msg.contains(&tok) || msg.contains(tok.trim_start_matches('+')), "column {column} is the token named: {first_msg}");
        }
    }
    assert!(first_msg.contains(reason), "message says '{reason}': {first_msg}");
    assert!(first_msg.ends_with("; nothing was loaded: CALL TTAU_INIT may try again (a file, or 'table1')"), "{first_msg}");
    let n = results.len();
    let (failed, [another, real, alpha]) = results.split_at(n - 3) else { panic!("{results:?}") };
    // alpha, alpha, q (and, by TRAMPEDACH_DATA, the first TTAU_INIT of the
    // same path): the same -2 and message; the retry of the same path too.
    for (code, msg) in failed {
        assert_eq!((*code, msg), (-2, first_msg), "every later call: same -2, same message");
    }
    assert_eq!(another.0, -2, "{}", another.1);
    assert!(another.1.starts_with("cannot read data file /another/TtauFeH0.dat: "), "{}", another.1);
    assert_eq!((real.0, alpha.0), (0, 0), "the real file after the failed ones: {results:?}");
    // Beyond the file names they repeat, messages fit in TTAU_ERRMSG_MAX.
    for (_, msg) in &results {
        let names = msg.matches(name.as_str()).count() * name.len() + msg.matches("/another/TtauFeH0.dat").count() * 21;
        assert!(msg.len() - names <= ffi::ERRMSG_MAX as usize, "{} characters beyond file names: {msg}", msg.len() - names);
    }
}

#[test]
fn refused_files_give_minus_2_with_file_line_and_reason_and_load_nothing() {
    let dir = Dir(std::env::temp_dir().join(format!("trampedach-bad-files-{}", std::process::id())));
    std::fs::create_dir_all(&dir.0).unwrap();
    let t = text();
    let header_only = "Ntau, Nsims 2 3\nTeff 4000 5000 6000\nlog g 3.0 3.0 3.0\n[Fe/H] 0 0 0\nalpha MLT 1.7 1.7 1.7\nsigma alpha 0.02 0.02 0.02\n";
    let real = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/data/TtauFeH0.dat")).unwrap();
    // The real file with line n (1-based) deleted, or doubled.
    let deleted = |n: usize| -> String { real.lines().enumerate().filter(|&(i, _)| i + 1 != n).map(|(_, l)| format!("{l}\n")).collect() };
    let doubled = |n: usize| -> String { real.lines().enumerate().map(|(i, l)| if i + 1 == n { format!("{l}\n{l}\n") } else { format!("{l}\n") }).collect() };
    let relabelled = |from: &str, to: &str| real.replacen(from, to, 1);
    let cases: Vec<(&str, Vec<u8>, Option<usize>, &str)> = vec![
        ("empty", Vec::new(), Some(1), "empty file"),
        ("cut", t.as_bytes()[..t.len() - 200].to_vec(), Some(88), "expected 38"),
        ("token", with_line(12, |l| with_field(l, 5, "0.4x1")).into_bytes(), Some(12), "'0.4x1' (field 6) is not a number"),
        ("too_few", with_line(9, |l| with_field(l, 37, "")).into_bytes(), Some(9), "row has 37 numbers, expected 38"),
        ("too_many", with_line(9, |l| format!("{l} 0.5")).into_bytes(), Some(9), "row has 39 numbers, expected 38"),
        ("counts", with_line(4, |l| with_field(l, 38, "")).into_bytes(), Some(4), "log g row has 36 values, expected 37"),
        ("nan", with_line(20, |l| with_field(l, 3, "NaN")).into_bytes(), Some(20), "q of column 3 is NaN"),
        ("inf", with_line(21, |l| with_field(l, 4, "-Inf")).into_bytes(), Some(21), "q of column 4 is -inf"),
        ("tau_order", with_line(30, |l| with_field(l, 0, "-3.5")).into_bytes(), Some(30), "does not increase"),
        ("tau_repeat", with_line(30, |l| with_field(l, 0, "-2.9")).into_bytes(), Some(30), "repeats the row before: a row duplicated?"),
        (
            "duplicate",
            with_line(3, |l| with_field(l, 3, "5774")).lines().enumerate().map(|(i, l)| if i == 3 { with_field(l, 4, "4.438") } else { l.to_string() } + "\n").collect::<String>().into_bytes(),
            Some(3),
            "columns 2 and 3 are the same point",
        ),
        ("collinear", format!("{header_only}-1.0 0.5 0.5 0.5\n0.0 0.7 0.7 0.7\n").into_bytes(), Some(2), "on one line"),
        ("two_points", b"Ntau, Nsims 2 2\nTeff 5000 6000\n".to_vec(), Some(1), "at least three are needed"),
        ("no_counts", with_line(1, |_| "a title".into()).into_bytes(), Some(1), "no counts"),
        ("real_count_81", real.replacen("          82", "          81", 1).into_bytes(), Some(88), "more than the 81 rows"),
        // A q(tau) row missing: named where the depth grid breaks (line 40
        // deleted, the row now on line 40 steps twice as far).
        ("real_row_deleted", deleted(40).into_bytes(), Some(40), "steps from -1.93209887 to -1.77160501, 2.0 times the step before: a row missing?"),
        // The first row missing leaves a grid that merely starts later:
        // only the count tells.
        ("real_first_row_deleted", deleted(7).into_bytes(), Some(88), "file ends after 81 rows of q(tau); line 1 counts 82"),
        ("real_row_doubled", doubled(40).into_bytes(), Some(41), "repeats the row before: a row duplicated?"),
        // The header rows by their labels.
        ("real_alpha_deleted", deleted(5).into_bytes(), Some(6), "found a row without a label where a header row is due: missing alpha?"),
        ("real_sigma_doubled", doubled(6).into_bytes(), Some(7), "a second sigma_alpha row, after the header (which ends on line 6)"),
        ("real_logg_doubled", doubled(3).into_bytes(), Some(4), "a second log g row (the first is on line 3)"),
        ("real_teff_label", relabelled("Teff/[K]", "Temp").into_bytes(), Some(2), "found the label 'temp' where a header row is due"),
        ("real_count_label", relabelled("Ntau, Nsims", "Nsims, Ntau").into_bytes(), Some(1), "label 'nsims, ntau' is not 'Ntau, Nsims'"),
        ("mixed_feh", with_line(5, |l| with_field(l, 9, "-0.50")).into_bytes(), Some(5), "mixed [Fe/H]"),
        ("garbage_50MB", garbage(50 << 20), Some(1), "not text"),
    ];
    for (name, bytes, line, reason) in &cases {
        let path = dir.0.join(format!("{name}.dat"));
        std::fs::write(&path, bytes).unwrap();
        for by_init in [true, false] {
            assert_refused(&path, by_init, *line, reason);
        }
    }
    for by_init in [true, false] {
        assert_refused(&dir.0.join("missing.dat"), by_init, None, "No such file");
        assert_refused(&dir.0, by_init, None, "is a directory");
    }
}

#[test]
fn windows_line_endings_load() {
    let dir = Dir(std::env::temp_dir().join(format!("trampedach-crlf-{}", std::process::id())));
    std::fs::create_dir_all(&dir.0).unwrap();
    let path = dir.0.join("crlf.dat");
    std::fs::write(&path, text().replace('\n', "\r\n")).unwrap();
    for by_init in [true, false] {
        let (results, loads) = run(&path, by_init);
        assert_eq!(loads, 1);
        // init (when by TTAU_INIT), alpha, alpha, q, init with the same path: all 0;
        // another path, and the real file: -4; alpha: 0.
        let n = results.len();
        assert!(results[..n - 3].iter().all(|(c, _)| *c == 0), "{results:?}");
        for (code, msg) in &results[n - 3..n - 1] {
            assert_eq!(*code, -4);
            assert!(msg.contains("already loaded from file") && msg.contains("crlf.dat"), "{msg}");
            assert!(msg.ends_with("a process loads one grid, at its first use: CALL TTAU_INIT before any other routine"), "{msg}");
        }
        assert_eq!(results[n - 1].0, 0);
    }
}

#[test]
fn blank_path_is_an_invalid_argument() {
    // In this process nothing is loaded by a blank path: TTAU_INIT refuses it first.
    assert_eq!(init("        "), -1);
    // Its message says what is wrong, in words, with no number for a path.
    let mut buf = vec![b' '; 600];
    unsafe { ffi::ttau_errmsg_(buf.as_mut_ptr().cast::<c_char>(), buf.len()) };
    let msg = String::from_utf8_lossy(&buf).trim_end().to_string();
    assert_eq!(msg, "invalid argument: PATH is blank, expected a data file's name, or 'table1'");
    let mut n = -1;
    unsafe { ffi::ttau_load_count_(&mut n) };
    assert_eq!(n, 0, "a refused TTAU_INIT loads nothing");
}

#[test]
fn null_arguments_are_named_in_words() {
    let (mut a, mut ierr) = (0.0, 99);
    unsafe { ffi::alpha_interp_(std::ptr::null(), &4.438, &mut a, &mut ierr) };
    assert_eq!(ierr, -1);
    let mut buf = vec![b' '; 600];
    unsafe { ffi::ttau_errmsg_(buf.as_mut_ptr().cast::<c_char>(), buf.len()) };
    let msg = String::from_utf8_lossy(&buf).trim_end().to_string();
    assert_eq!(msg, "invalid argument: TEFF is a null pointer, expected a variable holding the value");
}
