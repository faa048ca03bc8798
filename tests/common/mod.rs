//! Helpers shared by the integration tests.
#![allow(dead_code)]

pub mod opacity;
pub mod synthetic;

use trampedach::Grid;

/// A small deterministic generator (SplitMix64), so tests need no crate.
pub struct Rng(pub u64);

impl Rng {
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in [a, b).
    pub fn uniform(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * ((self.next_u64() >> 11) as f64 / (1u64 << 53) as f64)
    }
}

pub fn synthetic(form: synthetic::Form, alpha: synthetic::Alpha) -> Grid {
    Grid::parse(&synthetic::grid_text(form, alpha), "synthetic").expect("synthetic grid parses")
}

/// Convex hull of points (monotone chain), counter-clockwise, computed here
/// independently of the library.
pub fn convex_hull(points: &[(f64, f64)]) -> Vec<(f64, f64)> {
    let mut p = points.to_vec();
    p.sort_by(|a, b| a.partial_cmp(b).unwrap());
    let cross = |o: (f64, f64), a: (f64, f64), b: (f64, f64)| (a.0 - o.0) * (b.1 - o.1) - (a.1 - o.1) * (b.0 - o.0);
    let mut lower: Vec<(f64, f64)> = Vec::new();
    for &q in &p {
        while lower.len() >= 2 && cross(lower[lower.len() - 2], lower[lower.len() - 1], q) <= 0.0 {
            lower.pop();
        }
        lower.push(q);
    }
    let mut upper: Vec<(f64, f64)> = Vec::new();
    for &q in p.iter().rev() {
        while upper.len() >= 2 && cross(upper[upper.len() - 2], upper[upper.len() - 1], q) <= 0.0 {
            upper.pop();
        }
        upper.push(q);
    }
    lower.pop();
    upper.pop();
    lower.extend(upper);
    lower
}

/// Signed distance of (u, v) inside a counter-clockwise convex polygon
/// (positive inside): the smallest distance to an edge line.
pub fn depth_inside(hull: &[(f64, f64)], u: f64, v: f64) -> f64 {
    let n = hull.len();
    (0..n)
        .map(|k| {
            let (a, b) = (hull[k], hull[(k + 1) % n]);
            let (eu, ev) = (b.0 - a.0, b.1 - a.1);
            (-(u - a.0) * ev + (v - a.1) * eu) / (eu * eu + ev * ev).sqrt()
        })
        .fold(f64::INFINITY, f64::min)
}

/// Random (Teff, log g) inside the hull of the grid by at least `margin`
/// in (log10 Teff, log g).
pub fn points_inside(grid: &Grid, n: usize, margin: f64, seed: u64) -> Vec<(f64, f64)> {
    let pts: Vec<(f64, f64)> = grid.nodes().iter().map(|n| (n.teff.log10(), n.log_g)).collect();
    let hull = convex_hull(&pts);
    let (umin, umax) = pts.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |a, p| (a.0.min(p.0), a.1.max(p.0)));
    let (vmin, vmax) = pts.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |a, p| (a.0.min(p.1), a.1.max(p.1)));
    let mut rng = Rng(seed);
    let mut out = Vec::with_capacity(n);
    while out.len() < n {
        let (u, v) = (rng.uniform(umin, umax), rng.uniform(vmin, vmax));
        if depth_inside(&hull, u, v) > margin {
            out.push((10f64.powf(u), v));
        }
    }
    out
}

/// The text of the SYNTHETIC linear grid with Table 1's alpha: the base of the bad-file tests.
pub fn text() -> String {
    synthetic::grid_text(synthetic::Form::Linear, synthetic::Alpha::Table1)
}

/// `text()` with line `n` (1-based) replaced by `f` of it.
pub fn with_line(n: usize, f: impl Fn(&str) -> String) -> String {
    text().lines().enumerate().map(|(i, l)| if i + 1 == n { f(l) } else { l.to_string() } + "\n").collect()
}

/// A row with its whitespace-separated field `k` (0-based) replaced.
pub fn with_field(line: &str, k: usize, value: &str) -> String {
    let mut f: Vec<&str> = line.split_whitespace().collect();
    f[k] = value;
    f.join(" ")
}
