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

#[test]
fn grid_lists_nodes_and_triangles() {
    let (code, out, _) = ttau(&["grid"]);
    assert_eq!(code, 0);
    assert!(out.contains("# 37 simulations") && out.contains("# 59 the routine's triangles"), "{out}");
    assert!(out.contains("# folded over in (log10 Teff, log g), not used: ") && out.contains("# boundary"), "{out}");
    let rows: Vec<&str> = out.lines().filter(|l| !l.starts_with('#')).collect();
    assert_eq!(rows.len(), 37 + 59);
    assert!(rows[1].split_whitespace().collect::<Vec<_>>() == ["1", "30", "5774.501", "4.438", "1.76738799", "0.03049900"], "{}", rows[1]);
    let (_, out, _) = ttau(&["grid", "--triangulation", "delaunay"]);
    assert!(out.contains("# 59 Delaunay triangles") && !out.contains("folded"), "{out}");
    let grid = trampedach::Grid::embedded();
    let first = grid.triangles()[0];
    let t0: Vec<usize> = rows[37].split_whitespace().skip(1).take(3).map(|v| v.parse().unwrap()).collect();
    assert_eq!(t0, first.to_vec());
}

/// Minimal structural checks of an SVG and a PNG file.
fn assert_svg(path: &std::path::Path, min_rects: usize) {
    let s = std::fs::read_to_string(path).unwrap();
    assert!(s.trim_start().starts_with("<svg") || s.trim_start().starts_with("<?xml"), "not SVG");
    assert!(s.trim_end().ends_with("</svg>"), "SVG not closed");
    assert!(s.matches("<rect").count() >= min_rects, "{} rects", s.matches("<rect").count());
    assert!(s.contains("<text"), "no text");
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
            if check {
                assert_svg(out, 150 * 110);
                let texts = svg_texts(out);
                // The colour bar names its quantity, the caption the faded area;
                // alpha's ticks are round numbers.
                let label = if q == "alpha" { "mixing-length alpha" } else { "sigma of alpha" };
                assert!(texts.iter().any(|t| t == label), "{q}: no bar label in {texts:?}");
                assert!(texts.iter().any(|t| t.contains("Faded: outside them, the value of the nearest point of their boundary")), "{q}: {texts:?}");
                if q == "alpha" {
                    for tick in ["1.6", "1.8", "2.0"] {
                        assert!(texts.iter().any(|t| t == tick), "tick {tick} in {texts:?}");
                    }
                }
            } else {
                assert_png(out, (900, 640));
            }
        }
    }
    // tau_eff needs q: from the files it works, from Table 1 not.
    let tau_eff = dir.join("tau_eff.png");
    for data in [&file[..], "data/TtauFeH0.dat"] {
        let data = if data.starts_with('/') { data.to_string() } else { format!("{}/{data}", env!("CARGO_MANIFEST_DIR")) };
        let (code, _, err) = ttau(&["map", "--quantity", "tau_eff", "--data", &data, "--out", tau_eff.to_str().unwrap()]);
        assert_eq!(code, 0, "{err}");
        assert_png(&tau_eff, (900, 640));
    }
    let (code, _, _) = ttau(&["map", "--quantity", "tau_eff", "--data", "table1", "--out", tau_eff.to_str().unwrap()]);
    assert_eq!(code, 1, "tau_eff without q cannot be mapped");
    // Two triangulations side by side, one colour bar.
    let compare = dir.join("compare.svg");
    let (code, out, err) = ttau(&["map", "--compare", "--out", compare.to_str().unwrap()]);
    assert_eq!(code, 0, "{out}{err}");
    let texts = svg_texts(&compare);
    for caption in ["mixing-length alpha: the routine's triangles", "mixing-length alpha: Delaunay triangles of (log10 Teff, log g)"] {
        assert!(texts.iter().any(|t| t == caption), "{caption} in {texts:?}");
    }
    assert_svg(&compare, 2 * 150 * 110);
    let profile = dir.join("q.svg");
    let (code, out, err) = ttau(&["profile", "5000", "3.5", "--data", &file, "--out", profile.to_str().unwrap()]);
    assert_eq!(code, 0, "{out}{err}");
    assert_svg(&profile, 1);
    let svg = std::fs::read_to_string(&profile).unwrap();
    for name in ["grid", "grid_solar", "trampedach_solar", "eddington", "krishna_swamy", "val_c", "SYNTHETIC"] {
        assert!(svg.contains(name), "profile legend or caption lacks {name}");
    }
    // Several stars: the grid's q(tau) at each.
    let stars = dir.join("stars.svg");
    let (code, out, err) = ttau(&["profile", "5774", "4.438", "4500", "4.5", "--out", stars.to_str().unwrap()]);
    assert_eq!(code, 0, "{out}{err}");
    let svg = std::fs::read_to_string(&stars).unwrap();
    assert!(svg.contains("Teff = 5774 K, log g = 4.438") && svg.contains("Teff = 4500 K, log g = 4.5") && !svg.contains("krishna_swamy"));
    let (code, _, err) = ttau(&["profile", "5774", "4.438", "4500", "--out", stars.to_str().unwrap()]);
    assert!(code == 2 && err.contains("TEFF LOGG"), "{err}");
    let (code, _, err) = ttau(&["map", "--out", dir.join("x.jpg").to_str().unwrap()]);
    assert!(code == 2 && err.contains(".svg or .png"), "{err}");
    std::fs::remove_dir_all(dir).unwrap();
}

/// `--track FILE`: a polyline over the map, labelled by the file's name;
/// a blank line starts a new segment; a bad line is refused with its number.
#[test]
fn tracks_are_drawn_over_the_map() {
    let dir = workdir("tracks");
    let track = dir.join("one_msun.txt");
    std::fs::write(&track, "# Teff logg\n5650 4.55\n5700 4.5\n5772 4.44\n\n4800 3.2 # a second segment\n4700 3.0\n").unwrap();
    let svg = dir.join("track.svg");
    let (code, out, err) = ttau(&["map", "--track", track.to_str().unwrap(), "--out", svg.to_str().unwrap()]);
    assert_eq!(code, 0, "{out}{err}");
    let texts = svg_texts(&svg);
    assert!(texts.iter().any(|t| t == "one_msun"), "the track is named: {texts:?}");
    let plain = dir.join("plain.svg");
    ttau(&["map", "--out", plain.to_str().unwrap()]);
    let lines = |p: &std::path::Path| std::fs::read_to_string(p).unwrap().matches("<polyline").count();
    assert_eq!(lines(&svg), lines(&plain) + 2, "two segments drawn");
    let bad = dir.join("bad.txt");
    std::fs::write(&bad, "5650 4.55\n5700 x\n").unwrap();
    let (code, _, err) = ttau(&["map", "--track", bad.to_str().unwrap(), "--out", svg.to_str().unwrap()]);
    assert!(code == 1 && err.contains("bad.txt, line 2: expected Teff"), "{err}");
    std::fs::remove_dir_all(dir).unwrap();
}
