//! The `ttau` command-line tool, run as a user runs it (`--features tool`).
#![cfg(feature = "tool")]

mod common;

use std::path::PathBuf;
use std::process::Command;

use common::synthetic::{self, Alpha, Form};

fn ttau(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_ttau"))
        .args(args)
        .env_remove("TRAMPEDACH_DATA")
        .env_remove("TRAMPEDACH_TTAU")
        .env_remove("TRAMPEDACH_TRIANGULATION")
        .output()
        .unwrap();
    (out.status.code().unwrap_or(-99), String::from_utf8_lossy(&out.stdout).into(), String::from_utf8_lossy(&out.stderr).into())
}

fn workdir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("trampedach-ttau-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn synthetic_file(dir: &std::path::Path) -> String {
    let p = dir.join("synthetic.dat");
    std::fs::write(&p, synthetic::grid_text(Form::Curved, Alpha::Table1)).unwrap();
    p.to_str().unwrap().to_string()
}

#[test]
fn values_with_ierr_in_words() {
    let (code, out, _) = ttau(&["alpha", "5774.501", "4.438"]);
    assert_eq!(code, 0);
    assert!(out.contains("alpha = 1.76738799") && out.contains("sigma_alpha = 0.03049900") && out.contains("IERR 0: inside the grid"), "{out}");
    let (code, out, _) = ttau(&["alpha", "5774", "4.438", "--data", "table1"]);
    assert!(code == 0 && out.contains("alpha = 1.76400000"), "{out}");
    let (code, out, _) = ttau(&["alpha", "8000", "4.4"]);
    assert_eq!(code, 0);
    assert!(out.contains("IERR 1: outside the grid, value of the nearest boundary point"), "{out}");
    // The embedded grid has q(tau); Table 1 has not.
    let (code, out, _) = ttau(&["q", "5774", "4.438", "0.5", "1", "2"]);
    assert_eq!(code, 0, "{out}");
    let q = trampedach::Grid::embedded().hopf_q(5774.0, 4.438, 1.0).unwrap().value.q;
    assert!(out.contains(&format!("q = {q:.10}")), "{out}");
    let (code, out, _) = ttau(&["q", "5774", "4.438", "0.5", "1", "2", "--data", "table1"]);
    assert_eq!(code, 1, "no q(tau) table in Table 1");
    assert!(out.contains("IERR -2") && out.contains("TtauFeH0.dat"), "{out}");
    assert_eq!(out.matches("IERR -2").count(), 1, "the missing table is said once, not per depth: {out}");
    let (code, out, _) = ttau(&["t", "5774", "4.438", "0.5", "-1", "--relation", "eddington"]);
    assert_eq!(code, 1, "one depth was invalid");
    let t = 5774.0 * (0.75f64 * (0.5 + 2.0 / 3.0)).powf(0.25);
    assert!(out.contains(&format!("T = {t:.4} K")) && out.contains("IERR -1: invalid argument: tau = -1"), "{out}");
    let (code, out, _) = ttau(&["tau-eff", "5774", "4.438", "--relation", "EDDINGTON"]);
    assert!(code == 0 && out.contains("tau_eff = 0.6666666667"), "{out}");
    let (code, _, err) = ttau(&["tau-eff", "5774", "4.438", "--relation", "milne"]);
    assert!(code == 2 && err.contains("unknown T(tau) relation 'milne'"), "{err}");
    // A usage error: one line and a hint, status 2.
    let (code, out, err) = ttau(&["frobnicate"]);
    assert!(code == 2 && out.is_empty() && err == "ttau: unknown command 'frobnicate'\nTry 'ttau --help'.\n", "{err}");
    let (code, _, err) = ttau(&["--frob"]);
    assert!(code == 2 && err.lines().count() == 2 && err.contains("unknown option '--frob'"), "{err}");
    // --help to stdout, status 0; --version.
    let (code, out, err) = ttau(&["--help"]);
    assert!(code == 0 && err.is_empty() && out.starts_with("usage:") && out.contains("ttau map"), "{out}");
    assert_eq!(ttau(&["help"]), (0, out.clone(), String::new()), "ttau help is ttau --help");
    // A command's usage: ttau help COMMAND, ttau COMMAND --help or -h.
    for command in ["alpha", "q", "t", "tau-eff", "grid", "map", "profile"] {
        let (code, usage, err) = ttau(&["help", command]);
        assert!(code == 0 && err.is_empty() && usage.starts_with(&format!("usage: ttau {command} ")), "{command}: {usage}{err}");
        assert_ne!(usage, out, "{command} has a usage of its own");
        for flag in ["--help", "-h"] {
            assert_eq!(ttau(&[command, flag]), (0, usage.clone(), String::new()), "ttau {command} {flag}");
        }
    }
    assert!(ttau(&["map", "--help"]).1.contains("--track FILE") && ttau(&["grid", "-h"]).1.contains("Table 1"));
    // Help on no such command is a usage error.
    for args in [&["help", "frobnicate"][..], &["frobnicate", "--help"]] {
        let (code, out, err) = ttau(args);
        assert!(code == 2 && out.is_empty() && err == "ttau: unknown command 'frobnicate'\nTry 'ttau --help'.\n", "{args:?}: {err}");
    }
    let (code, out, _) = ttau(&["--version"]);
    assert_eq!((code, out.trim()), (0, format!("ttau {} (trampedach)", env!("CARGO_PKG_VERSION")).as_str()));
    // A bad data file is not a usage error: its message, status 1.
    let (code, _, err) = ttau(&["alpha", "5774", "4.438", "--data", "/nonexistent.dat"]);
    assert!(code == 1 && err.contains("IERR -2") && !err.contains("usage"), "{err}");
    // The triangulation by option and by environment variable.
    let (code, out, _) = ttau(&["alpha", "5000", "3.97", "--triangulation", "delaunay"]);
    let delaunay = trampedach::Grid::embedded().with_topology(trampedach::Topology::Delaunay).unwrap().alpha(5000.0, 3.97).unwrap().value;
    assert!(code == 0 && out.contains(&format!("alpha = {delaunay:.8}")), "{out}");
    let (code, _, err) = ttau(&["alpha", "5000", "3.97", "--triangulation", "voronoi"]);
    assert!(code == 2 && err.contains("unknown triangulation 'voronoi'"), "{err}");
}

#[test]
fn q_from_a_data_file() {
    let dir = workdir("q");
    let file = synthetic_file(&dir);
    let (code, out, _) = ttau(&["q", "5000", "4.0", "1e-3", "1", "1e6", "--data", &file]);
    assert_eq!(code, 0, "{out}");
    assert_eq!(out.lines().filter(|l| l.starts_with("tau = ")).count(), 3, "{out}");
    // The printed q is the library's.
    let grid = trampedach::Grid::from_path(&file).unwrap();
    let q = grid.hopf_q(5000.0, 4.0, 1.0).unwrap().value.q;
    assert!(out.contains(&format!("q = {q:.10}")), "{out}");
    std::fs::remove_dir_all(dir).unwrap();
}

/// Table 1 of Paper II as typed from the paper (data/): sim -> (Teff, log g).
fn table1() -> std::collections::BTreeMap<u32, (f64, f64)> {
    let text = std::fs::read_to_string(format!("{}/data/trampedach2014_table1.dat", env!("CARGO_MANIFEST_DIR"))).unwrap();
    text.lines()
        .filter(|l| !l.trim_start().starts_with('#') && !l.trim().is_empty())
        .map(|l| {
            let f: Vec<&str> = l.split_whitespace().collect();
            (f[0].parse().unwrap(), (f[2].parse().unwrap(), f[4].parse().unwrap()))
        })
        .collect()
}

/// `ttau grid` names simulations as Table 1 and the README do: by `sim`.
#[test]
fn grid_lists_simulations_by_table1_number() {
    let (code, out, _) = ttau(&["grid"]);
    assert_eq!(code, 0);
    assert!(out.contains("# 37 simulations") && out.contains("# 59 the routine's triangles"), "{out}");
    // The fold as the README and docs/method.md name it.
    assert!(out.contains("# folded over in (log10 Teff, log g), not used: the triangle of simulations 3 4 12\n"), "{out}");
    let rows: Vec<Vec<&str>> = out.lines().filter(|l| !l.starts_with('#')).map(|l| l.split_whitespace().collect()).collect();
    assert_eq!(rows.len(), 37 + 59);
    // Nodes in Table 1's order, each at Table 1's Teff (whole K) and log g.
    let table = table1();
    for (k, r) in rows[..37].iter().enumerate() {
        let sim: u32 = r[0].parse().unwrap();
        assert_eq!(sim as usize, k + 1, "{r:?}");
        let (teff, log_g): (f64, f64) = (r[2].parse().unwrap(), r[3].parse().unwrap());
        assert!((teff - table[&sim].0).abs() < 1.0 && (log_g - table[&sim].1).abs() < 1e-3, "sim {sim}: {r:?} against Table 1 {:?}", table[&sim]);
    }
    // The Sun is simulation 30, the file's second column.
    assert_eq!(rows[29], ["30", "2", "5774.501", "4.438", "1.76738799", "0.03049900"]);
    // Triangles by sim: the vertices' (Teff, log g) are those sims' rows.
    let at: std::collections::BTreeMap<&str, (&str, &str)> = rows[..37].iter().map(|r| (r[0], (r[2], r[3]))).collect();
    for r in &rows[37..] {
        for (v, p) in r[1..4].iter().zip(r[4..].chunks(2)) {
            let (teff, log_g) = at[v];
            let (pt, pg) = (p[0].trim_start_matches('(').trim_end_matches(','), p[1].trim_end_matches(')'));
            assert!((pt.parse::<f64>().unwrap() - teff.parse::<f64>().unwrap()).abs() <= 0.5 && pg == &log_g[..pg.len()], "{r:?}");
        }
    }
    let boundary = out.lines().find(|l| l.starts_with("# boundary")).unwrap();
    assert!(boundary.ends_with("simulations in order: 18 19 26 32 31 35 37 36 12 3 1 2"), "{boundary}");
    let (_, out, _) = ttau(&["grid", "--triangulation", "delaunay"]);
    assert!(out.contains("# 59 Delaunay triangles") && !out.contains("folded"), "{out}");
    assert!(out.contains("simulations in order: 18 19 26 32 31 35 37 36 12 4 3 1 2"), "the hull has simulation 4: {out}");
}

/// A file whose nodes are not in Table 1: named by column.
#[test]
fn grid_names_other_nodes_by_column() {
    let dir = workdir("columns");
    let text = synthetic::grid_text(Form::Curved, Alpha::Table1);
    // Move every simulation by 50 K: none is Table 1's any more.
    let mut lines: Vec<String> = text.lines().map(String::from).collect();
    let k = lines.iter().position(|l| l.starts_with("Teff")).unwrap();
    let f: Vec<&str> = lines[k].split_whitespace().collect();
    let labels = f.iter().take_while(|w| w.parse::<f64>().is_err()).count();
    let moved: Vec<String> = f[labels..].iter().map(|v| format!("{:.3}", v.parse::<f64>().unwrap() + 50.0)).collect();
    lines[k] = format!("{} {}", f[..labels].join(" "), moved.join(" "));
    let path = dir.join("moved.dat");
    std::fs::write(&path, lines.join("\n") + "\n").unwrap();
    let (code, out, err) = ttau(&["grid", "--data", path.to_str().unwrap(), "--triangulation", "delaunay"]);
    assert_eq!(code, 0, "{err}");
    let rows: Vec<Vec<&str>> = out.lines().filter(|l| !l.starts_with('#')).map(|l| l.split_whitespace().collect()).collect();
    assert_eq!(rows[0][..2], ["c1", "1"], "{out}");
    assert!(rows[36][0] == "c37" && rows[37][1].starts_with('c'), "{out}");
    std::fs::remove_dir_all(dir).unwrap();
}

/// Structural checks of an SVG file: closed, with text, small; a map's
/// field is one embedded PNG image (not a rectangle per cell).
fn assert_svg(path: &std::path::Path, images: usize) {
    let s = std::fs::read_to_string(path).unwrap();
    assert!(s.trim_start().starts_with("<svg") || s.trim_start().starts_with("<?xml"), "not SVG");
    assert!(s.trim_end().ends_with("</svg>"), "SVG not closed");
    assert!(s.contains("<text"), "no text");
    assert_eq!(s.matches("<image ").count(), images, "raster images");
    assert_eq!(s.matches("href=\"data:image/png;base64,").count(), images, "images as data:image/png");
    assert!(s.len() < 300_000, "{}: {} bytes, over 300 KB", path.display(), s.len());
    assert!(s.matches("<rect").count() < 500, "{} rects", s.matches("<rect").count());
}

/// The text of every <text> element of an SVG file, trimmed.
fn svg_texts(path: &std::path::Path) -> Vec<String> {
    let s = std::fs::read_to_string(path).unwrap();
    let unescape = |t: &str| t.replace("&apos;", "'").replace("&quot;", "\"").replace("&lt;", "<").replace("&gt;", ">").replace("&amp;", "&");
    s.split("<text").skip(1).filter_map(|t| Some(unescape(t[t.find('>')? + 1..t.find("</text>")?].trim()))).collect()
}

fn assert_png(path: &std::path::Path, size: (u32, u32)) {
    let b = std::fs::read(path).unwrap();
    assert_eq!(&b[..8], b"\x89PNG\r\n\x1a\n", "PNG signature");
    assert_eq!(&b[12..16], b"IHDR");
    let w = u32::from_be_bytes(b[16..20].try_into().unwrap());
    let h = u32::from_be_bytes(b[20..24].try_into().unwrap());
    assert_eq!((w, h), size);
    assert_eq!(&b[b.len() - 8..b.len() - 4], b"IEND", "PNG not complete");
    assert!(b.len() > 10_000, "PNG suspiciously small");
}

/// What `ttau map` says of its labels: placed, and none overlapping.
fn assert_labels_clear(stdout: &str, labels: usize) {
    let line = format!("{labels} labels placed, none overlapping another label, a marker, the boundary, the fold or a track");
    assert!(stdout.lines().any(|l| l == line), "expected '{line}' in:\n{stdout}");
}

#[test]
fn maps_and_profiles_are_valid_pictures() {
    let dir = workdir("pictures");
    let file = synthetic_file(&dir);
    for q in ["alpha", "sigma_alpha"] {
        let svg = dir.join(format!("{q}.svg"));
        let png = dir.join(format!("{q}.png"));
        for (out, check) in [(&svg, true), (&png, false)] {
            let (code, stdout, err) = ttau(&["map", "--quantity", q, "--out", out.to_str().unwrap()]);
            assert_eq!(code, 0, "{stdout}{err}");
            // 37 simulations, the Sun, the fold; 3, 4 and 12 in the fold's inset.
            assert_labels_clear(&stdout, 42);
            if check {
                assert_svg(out, 1);
                let texts = svg_texts(out);
                // The colour bar names its quantity, the caption the faded
                // area and the fold; alpha's ticks are round numbers.
                let label = if q == "alpha" { "mixing-length alpha" } else { "sigma of alpha" };
                assert!(texts.iter().any(|t| t == label), "{q}: no bar label in {texts:?}");
                assert!(texts.iter().any(|t| t.contains("Faded: outside the triangles, the value of the nearest point of their boundary (IERR = 1)")), "{q}: {texts:?}");
                assert!(texts.iter().any(|t| t.contains("the fold, the routine's triangle of simulations 3, 4 and 12, which folds over and is not used")), "{q}: {texts:?}");
                // The fold magnified, in an inset that says by how much.
                assert!(texts.iter().any(|t| t == "the fold (3, 4, 12)") && texts.iter().any(|t| t.starts_with("Teff stretched x")), "{q}: {texts:?}");
                if q == "alpha" {
                    for tick in ["1.6", "1.8", "2.0"] {
                        assert!(texts.iter().any(|t| t == tick), "tick {tick} in {texts:?}");
                    }
                }
            } else {
                assert_png(out, (900, 660));
            }
        }
    }
    // tau_eff needs q: from the files it works, from Table 1 not.
    let tau_eff = dir.join("tau_eff.png");
    for data in [&file[..], "data/TtauFeH0.dat"] {
        let data = if data.starts_with('/') { data.to_string() } else { format!("{}/{data}", env!("CARGO_MANIFEST_DIR")) };
        let (code, out, err) = ttau(&["map", "--quantity", "tau_eff", "--data", &data, "--out", tau_eff.to_str().unwrap()]);
        assert_eq!(code, 0, "{err}");
        assert_labels_clear(&out, 42);
        assert_png(&tau_eff, (900, 660));
    }
    let (code, _, _) = ttau(&["map", "--quantity", "tau_eff", "--data", "table1", "--out", tau_eff.to_str().unwrap()]);
    assert_eq!(code, 1, "tau_eff without q cannot be mapped");
    // Two triangulations side by side, one colour bar; each field embedded once.
    let compare = dir.join("compare.svg");
    let (code, out, err) = ttau(&["map", "--compare", "--out", compare.to_str().unwrap()]);
    assert_eq!(code, 0, "{out}{err}");
    // The Delaunay panel has no fold: 37 simulations and the Sun.
    assert_labels_clear(&out, 42 + 38);
    let texts = svg_texts(&compare);
    for caption in ["mixing-length alpha: the routine's triangles", "mixing-length alpha: Delaunay triangles of (log10 Teff, log g)"] {
        assert!(texts.iter().any(|t| t == caption), "{caption} in {texts:?}");
    }
    assert_svg(&compare, 2);
    let profile = dir.join("q.svg");
    let (code, out, err) = ttau(&["profile", "5000", "3.5", "--data", &file, "--out", profile.to_str().unwrap()]);
    assert_eq!(code, 0, "{out}{err}");
    assert_svg(&profile, 0);
    let svg = std::fs::read_to_string(&profile).unwrap();
    for name in ["grid", "grid_solar", "trampedach_solar", "eddington", "krishna_swamy", "val_c", "SYNTHETIC"] {
        assert!(svg.contains(name), "profile legend or caption lacks {name}");
    }
    // Several stars: the grid's q(tau) at each, the legend spaced as written.
    let stars = dir.join("stars.svg");
    let (code, out, err) = ttau(&["profile", "5774", "4.438", "4500", "4.5", "--out", stars.to_str().unwrap()]);
    assert_eq!(code, 0, "{out}{err}");
    let texts = svg_texts(&stars);
    assert!(texts.iter().any(|t| t == "Teff = 5774 K, log g = 4.438") && texts.iter().any(|t| t == "Teff = 4500 K, log g = 4.5") && !texts.iter().any(|t| t == "krishna_swamy"), "{texts:?}");
    let (code, _, err) = ttau(&["profile", "5774", "4.438", "4500", "--out", stars.to_str().unwrap()]);
    assert!(code == 2 && err.contains("TEFF LOGG"), "{err}");
    let (code, _, err) = ttau(&["map", "--out", dir.join("x.jpg").to_str().unwrap()]);
    assert!(code == 2 && err.contains(".svg or .png"), "{err}");
    std::fs::remove_dir_all(dir).unwrap();
}

/// `--track FILE`: polylines over the map, named in the legend by `--label`
/// or by the file's name made readable; a bad line is refused with its number.
#[test]
fn tracks_are_drawn_over_the_map() {
    let dir = workdir("tracks");
    let track = dir.join("track_0.7Msun.txt");
    std::fs::write(&track, "# Teff logg\n5650 4.55\n5700 4.5\n5772 4.44\n\n4800 3.2 # a second segment\n4700 3.0\n").unwrap();
    let other = dir.join("my_star.txt");
    std::fs::write(&other, "5000 4.5\n5050 4.45\n").unwrap();
    let svg = dir.join("track.svg");
    let (t, o) = (track.to_str().unwrap(), other.to_str().unwrap());
    let (code, out, err) = ttau(&["map", "--track", t, "--track", o, "--label", "1.0 Msun, Z = 0.02", "--out", svg.to_str().unwrap()]);
    assert_eq!(code, 0, "{out}{err}");
    assert_labels_clear(&out, 42);
    let texts = svg_texts(&svg);
    assert!(texts.iter().any(|t| t == "0.7 Msun") && texts.iter().any(|t| t == "1.0 Msun, Z = 0.02"), "the tracks are named: {texts:?}");
    assert!(!texts.iter().any(|t| t.contains("track_") || t.contains("my_star")), "no file names: {texts:?}");
    let plain = dir.join("plain.svg");
    ttau(&["map", "--out", plain.to_str().unwrap()]);
    let lines = |p: &std::path::Path| std::fs::read_to_string(p).unwrap().matches("<polyline").count();
    // Three segments, each a halo and a core, and the legend's two samples of each.
    assert_eq!(lines(&svg), lines(&plain) + 3 * 2 + 2 * 2, "segments drawn");
    let (code, _, err) = ttau(&["map", "--label", "x", "--out", svg.to_str().unwrap()]);
    assert!(code == 2 && err.contains("--label names the --track given before it"), "{err}");
    let bad = dir.join("bad.txt");
    std::fs::write(&bad, "5650 4.55\n5700 x\n").unwrap();
    let (code, _, err) = ttau(&["map", "--track", bad.to_str().unwrap(), "--out", svg.to_str().unwrap()]);
    assert!(code == 1 && err.contains("bad.txt, line 2: expected Teff"), "{err}");
    std::fs::remove_dir_all(dir).unwrap();
}

/// The tool's room: every file of src/bin under 400 lines.
#[test]
fn no_file_of_the_tool_over_400_lines() {
    let mut stack = vec![std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("src/bin")];
    let mut files = 0;
    while let Some(dir) = stack.pop() {
        for e in std::fs::read_dir(&dir).unwrap().map(Result::unwrap) {
            let p = e.path();
            if p.is_dir() {
                stack.push(p);
            } else if p.extension().is_some_and(|x| x == "rs") {
                let n = std::fs::read_to_string(&p).unwrap().lines().count();
                assert!(n < 400, "{}: {n} lines, 400 or more", p.display());
                files += 1;
            }
        }
    }
    assert!(files >= 8, "the tool is split: {files} files");
}

/// An attribute of an SVG tag, as a number.
fn attr(tag: &str, name: &str) -> Option<f64> {
    let i = tag.find(&format!(" {name}=\""))? + name.len() + 3;
    tag[i..i + tag[i..].find('"')?].parse().ok()
}

/// Whether the segment a-b meets the box (x0, y0, x1, y1): by sampling it
/// every quarter pixel (independent of the tool's clipping).
fn segment_meets(r: (f64, f64, f64, f64), a: (f64, f64), b: (f64, f64)) -> bool {
    let n = ((b.0 - a.0).hypot(b.1 - a.1) * 4.0).ceil().max(1.0) as usize;
    (0..=n).any(|k| {
        let t = k as f64 / n as f64;
        let (x, y) = (a.0 + t * (b.0 - a.0), a.1 + t * (b.1 - a.1));
        x > r.0 && x < r.2 && y > r.1 && y < r.3
    })
}

/// The overlaps an SVG map shows, read from the file alone: the numbers of
/// the simulations (ink of DejaVu Sans digits: 0.636 em wide, 0.729 em
/// tall on the baseline, `dy = 0.76em` below y) against each other, the
/// markers (`r = 3` dots, the Sun's `r = 8` ring) and the boundary (the
/// 2 px black polyline).
fn svg_overlaps(path: &std::path::Path) -> Vec<String> {
    let s = std::fs::read_to_string(path).unwrap();
    let mut labels = Vec::new();
    for t in s.split("<text").skip(1) {
        let (tag, body) = (&t[..t.find('>').unwrap()], t[t.find('>').unwrap() + 1..t.find("</text>").unwrap()].trim());
        if tag.contains("transform") || !tag.contains("opacity=\"1\"") || !body.parse::<u32>().is_ok_and(|n| (1..=37).contains(&n)) {
            continue;
        }
        let (x, y, em) = (attr(tag, "x").unwrap(), attr(tag, "y").unwrap(), attr(tag, "font-size").unwrap());
        let base = y + 0.76 * em;
        labels.push((body.to_string(), (x + 0.3, base - 0.729 * em + 0.3, x + 0.636 * em * body.len() as f64 - 0.3, base - 0.3)));
    }
    let tags = |name: &str| s.split(&format!("<{name} ")).skip(1).map(|t| format!(" {}", &t[..t.find('>').unwrap()])).collect::<Vec<_>>();
    let markers: Vec<(f64, f64, f64)> = tags("circle").iter().filter(|t| attr(t, "r") == Some(3.0) || (attr(t, "r") == Some(8.0) && t.contains("stroke=\"#FF0000\""))).map(|t| (attr(t, "cx").unwrap(), attr(t, "cy").unwrap(), attr(t, "r").unwrap())).collect();
    let boundaries: Vec<Vec<(f64, f64)>> = tags("polyline")
        .iter()
        .filter(|t| t.contains("stroke=\"#000000\" stroke-width=\"2\""))
        .map(|t| {
            let i = t.find("points=\"").unwrap() + 8;
            t[i..i + t[i..].find('"').unwrap()].split_whitespace().map(|p| p.split_once(',').map(|(a, b)| (a.parse().unwrap(), b.parse().unwrap())).unwrap()).collect()
        })
        .collect();
    assert!(labels.len() >= 37 && markers.len() >= 38 && !boundaries.is_empty(), "{}: {} labels, {} markers", path.display(), labels.len(), markers.len());
    let mut out = Vec::new();
    for (k, (name, r)) in labels.iter().enumerate() {
        for (other, q) in &labels[..k] {
            if r.0 < q.2 && q.0 < r.2 && r.1 < q.3 && q.1 < r.3 {
                out.push(format!("{name} and {other}"));
            }
        }
        for &(cx, cy, rad) in &markers {
            let (nx, ny) = (cx.clamp(r.0, r.2), cy.clamp(r.1, r.3));
            if (nx - cx).hypot(ny - cy) < rad {
                out.push(format!("{name} and the marker at ({cx}, {cy})"));
            }
        }
        for b in &boundaries {
            if b.windows(2).any(|w| segment_meets(*r, w[0], w[1])) {
                out.push(format!("{name} and the boundary"));
            }
        }
    }
    out
}

/// Every picture shipped in docs/ and examples/ (each PNG there is in this
/// list) is what its command, as the guides name it, draws now, byte for
/// byte, and places every label clear of the others, the markers, the
/// boundary, the fold and the tracks (in the PNG's report and, independently,
/// in its SVG twin). A picture whose tracks or tool changed fails here until
/// it is drawn again.
const SHIPPED_PICTURES: &[(&str, &str, &[&str], usize)] = &[
    // (picture, folder its command runs in, the command's arguments, labels)
    ("docs/alpha_map.png", ".", &["map", "--quantity", "alpha"], 42),
    ("docs/triangles.png", ".", &["map", "--compare"], 80),
    ("docs/q_tau.png", ".", &["profile", "5772", "4.438", "4500", "4.6", "4700", "2.5"], 0),
    (
        "examples/astec/tracks.png",
        "examples/astec",
        &["map", "--quantity", "alpha", "--track", "track_0.7Msun.txt", "--track", "track_0.8Msun.txt", "--track", "track_0.9Msun.txt", "--track", "track_1.0Msun.txt", "--track", "track_1.1Msun.txt"],
        42,
    ),
    ("examples/yrec/tracks.png", "examples/yrec", &["map", "--quantity", "alpha", "--track", "track_0.8Msun.txt", "--track", "track_1.0Msun.txt", "--track", "track_1.2Msun.txt"], 42),
    ("examples/cesam/tracks.png", "examples/cesam", &["map", "--quantity", "alpha", "--track", "track_0.8Msun.txt", "--track", "track_1.0Msun.txt", "--track", "track_1.2Msun.txt"], 42),
    ("examples/mesa/tracks.png", "examples/mesa", &["map", "--quantity", "alpha", "--track", "track_0.8Msun.txt", "--track", "track_1.0Msun.txt", "--track", "track_1.2Msun.txt"], 42),
];

fn ttau_in(dir: &std::path::Path, args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_ttau"))
        .args(args)
        .current_dir(dir)
        .env_remove("TRAMPEDACH_DATA")
        .env_remove("TRAMPEDACH_TTAU")
        .env_remove("TRAMPEDACH_TRIANGULATION")
        .output()
        .unwrap();
    (out.status.code().unwrap_or(-99), String::from_utf8_lossy(&out.stdout).into(), String::from_utf8_lossy(&out.stderr).into())
}

/// Every PNG under `dir`, as a path from the repository's root.
fn pngs_under(root: &std::path::Path, dir: &str, found: &mut Vec<String>) {
    for entry in std::fs::read_dir(root.join(dir)).unwrap() {
        let path = entry.unwrap().path();
        let rel = path.strip_prefix(root).unwrap().to_str().unwrap().to_string();
        if path.is_dir() {
            pngs_under(root, &rel, found);
        } else if rel.ends_with(".png") {
            found.push(rel);
        }
    }
}

#[test]
fn shipped_pictures_are_their_commands_output_with_no_overlapping_labels() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut shipped = Vec::new();
    pngs_under(root, "docs", &mut shipped);
    pngs_under(root, "examples", &mut shipped);
    shipped.sort();
    let mut listed: Vec<String> = SHIPPED_PICTURES.iter().map(|p| p.0.to_string()).collect();
    listed.sort();
    assert_eq!(shipped, listed, "every shipped picture has its command here");
    let dir = workdir("shipped");
    for &(picture, folder, args, labels) in SHIPPED_PICTURES {
        let name = picture.replace('/', "_").replace(".png", "");
        for ext in ["png", "svg"] {
            let file = dir.join(format!("{name}.{ext}"));
            let mut a = args.to_vec();
            a.extend(["--out", file.to_str().unwrap()]);
            let (code, out, err) = ttau_in(&root.join(folder), &a);
            assert_eq!(code, 0, "{picture}: {out}{err}");
            if args[0] == "map" {
                assert_labels_clear(&out, labels);
            }
            if ext == "png" {
                let drawn = std::fs::read(&file).unwrap();
                assert!(drawn == std::fs::read(root.join(picture)).unwrap(), "{picture} is not what `ttau {}` draws now (in {folder}): draw it again", args.join(" "));
            } else if args[0] == "map" {
                assert_svg(&file, if args.contains(&"--compare") { 2 } else { 1 });
                let o = svg_overlaps(&file);
                assert!(o.is_empty(), "{picture} (SVG twin): {o:?}");
            }
        }
    }
    // A map not shipped: tau_eff's.
    let file = dir.join("tau_eff_map.svg");
    let (code, out, err) = ttau(&["map", "--quantity", "tau_eff", "--out", file.to_str().unwrap()]);
    assert_eq!(code, 0, "{out}{err}");
    assert_labels_clear(&out, 42);
    assert!(svg_overlaps(&file).is_empty());
    std::fs::remove_dir_all(dir).unwrap();
}

/// The independent check finds an overlap where there is one.
#[test]
fn the_overlap_check_sees_an_overlap() {
    let dir = workdir("overlap-check");
    let file = dir.join("alpha.svg");
    ttau(&["map", "--out", file.to_str().unwrap()]);
    let s = std::fs::read_to_string(&file).unwrap();
    // Move the label "30" onto its own marker.
    let dot = s.split("<circle").skip(1).map(|t| &t[..t.find('>').unwrap()]).find(|t| t.contains(" r=\"3\"")).unwrap();
    let (cx, cy) = (attr(dot, "cx").unwrap(), attr(dot, "cy").unwrap());
    let i = s.match_indices("<text").map(|(i, _)| i).find(|&i| {
        let t = &s[i..];
        t[t.find('>').unwrap() + 1..t.find("</text>").unwrap()].trim() == "30" && t[..t.find('>').unwrap()].contains("opacity=\"1\"")
    });
    let start = i.expect("the label 30");
    let moved = format!("<text x=\"{}\" y=\"{}\" dy=\"0.76em\" font-size=\"10.3\" opacity=\"1\" fill=\"#000000\"", cx - 3.0, cy - 6.0);
    let tag_end = start + s[start..].find('>').unwrap();
    let bad = format!("{}{}{}", &s[..start], moved, &s[tag_end..]);
    std::fs::write(&file, bad).unwrap();
    let o = svg_overlaps(&file);
    assert!(o.iter().any(|o| o.starts_with("30 and the marker")), "{o:?}");
    std::fs::remove_dir_all(dir).unwrap();
}

/// A picture that cannot be written: one line on stderr, `ttau: cannot write
/// FILE: why`, status 1 (not the usage status 2), for every drawing command
/// and format, and nothing on stdout.
#[test]
fn an_unwritable_picture_is_one_clean_line_and_status_1() {
    let dir = workdir("unwritable");
    let a_directory = dir.join("picture.png");
    std::fs::create_dir_all(&a_directory).unwrap();
    let a_directory = a_directory.to_str().unwrap().to_string();
    let mut checked = 0;
    for command in [vec!["map"], vec!["map", "--compare"], vec!["profile", "5772", "4.438"]] {
        for (file, why) in [
            ("/nonexistent/dir/a.png".to_string(), "No such file or directory"),
            ("/nonexistent/dir/a.svg".to_string(), "No such file or directory"),
            (a_directory.clone(), "Is a directory"),
        ] {
            let mut args = command.clone();
            args.extend(["--out", file.as_str()]);
            let (code, out, err) = ttau(&args);
            assert_eq!(code, 1, "{args:?}: {err}");
            assert_eq!(err, format!("ttau: cannot write {file}: {why}\n"), "{args:?}");
            assert_eq!(out, "", "{args:?}");
            checked += 1;
        }
    }
    assert_eq!(checked, 9);
    // A name without .svg or .png stays a usage error.
    let (code, _, err) = ttau(&["map", "--out", "/nonexistent/a.jpg"]);
    assert_eq!(code, 2, "{err}");
    let _ = std::fs::remove_dir_all(&dir);
}
