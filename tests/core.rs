//! The safe Rust core: grid nodes, triangulation, interpolation in the grid
//! and in tau, T(tau) and its inverse. Synthetic grids are labelled so; the
//! embedded TtauFeH0.dat and Table 1 are the paper's. The routine's numbers
//! on the real file are checked in routine.rs.

mod common;

use common::synthetic::{self, Alpha, Form};
use common::{Rng, points_inside};
use trampedach::{Error, Grid, Location, Topology, same_simulation};

fn table1() -> Vec<(u32, f64, f64, f64, f64)> {
    synthetic::table1()
}

#[test]
fn table1_alpha_and_sigma_at_the_37_nodes_equal_table1_exactly() {
    let grid = Grid::table1();
    assert_eq!(grid.nodes().len(), 37);
    for (sim, teff, log_g, alpha, sigma) in table1() {
        let a = grid.alpha(teff, log_g).unwrap();
        let s = grid.sigma_alpha(teff, log_g).unwrap();
        assert_eq!(a.value, alpha, "alpha of simulation {sim}");
        assert_eq!(s.value, sigma, "sigma_alpha of simulation {sim}");
        assert!(a.is_inside() && s.is_inside(), "simulation {sim} is a node, inside");
    }
    // The Sun (simulation 30) and the published range of alpha.
    assert_eq!(grid.alpha(5774.0, 4.438).unwrap().value, 1.764);
    let values: Vec<f64> = grid.nodes().iter().map(|n| n.alpha).collect();
    assert_eq!(values.iter().cloned().fold(f64::INFINITY, f64::min), 1.559);
    assert_eq!(values.iter().cloned().fold(0.0, f64::max), 2.050);
}

/// The embedded grid is the file: its header rows, read here from
/// data/TtauFeH0.dat by their fixed columns (Fortran `12x,37f12.3`), at
/// each node exactly; q at each tabulated depth is the file's row.
#[test]
fn the_embedded_grid_is_the_file_at_its_nodes() {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/data/TtauFeH0.dat")).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    let row = |k: usize| -> Vec<f64> { (0..37).map(|j| lines[k][12 + 12 * j..24 + 12 * j].trim().parse().unwrap()).collect() };
    let (teff, log_g, alpha, sigma) = (row(1), row(2), row(4), row(5));
    let grid = Grid::embedded();
    assert_eq!(grid.nodes().len(), 37);
    for j in 0..37 {
        let n = &grid.nodes()[j];
        assert_eq!((n.teff, n.log_g, n.alpha, n.sigma_alpha), (teff[j], log_g[j], alpha[j], sigma[j]), "column {}", j + 1);
        assert_eq!(grid.alpha(teff[j], log_g[j]).unwrap().value, alpha[j]);
        assert_eq!(grid.sigma_alpha(teff[j], log_g[j]).unwrap().value, sigma[j]);
        assert!(n.sim.is_some(), "column {} is a simulation of Table 1", j + 1);
    }
    assert_eq!(grid.nodes()[1].sim, Some(30), "the Sun is the second column");
    assert_eq!(grid.alpha(5774.501, 4.438).unwrap().value, 1.76738799);
    // q at the tabulated depths (82 rows of 38 numbers after the header).
    assert_eq!(lines.len(), 88);
    let x = grid.log_tau().unwrap();
    for i in 0..82 {
        let f: Vec<f64> = lines[6 + i].split_whitespace().map(|v| v.parse().unwrap()).collect();
        assert_eq!(x[i], f[0]);
        for j in 0..37 {
            assert_eq!(grid.q_column(j).unwrap()[i], f[1 + j]);
        }
    }
}

#[test]
fn file_alpha_takes_precedence_and_matches_table1_by_teff_and_log_g() {
    // Synthetic file whose header carries the real Table 1 values, columns
    // reordered (the Sun second): each column is matched by (Teff, log g).
    let grid = common::synthetic(Form::Curved, Alpha::Table1);
    assert_eq!(grid.nodes()[1].sim, Some(30), "second column is the Sun");
    let table = Grid::table1();
    for node in grid.nodes() {
        let t = table.nodes().iter().find(|t| same_simulation(t, node)).expect("every column is a Table 1 simulation");
        assert_eq!(node.sim, t.sim);
        assert_eq!((node.alpha * 1000.0).round(), (t.alpha * 1000.0).round(), "simulation {:?}", t.sim);
        assert_eq!(grid.alpha(node.teff, node.log_g).unwrap().value, node.alpha);
    }
    // And a file with other alphas: the file's values are used, not Table 1's.
    let linear = common::synthetic(Form::Linear, Alpha::Linear);
    let sun = linear.alpha(5774.0, 4.438).unwrap().value;
    assert_eq!(sun, synthetic::alpha_linear(5774f64.log10(), 4.438));
    assert_ne!(sun, 1.764);
}

/// The smallest angle of the triangles, in degrees, checking on the way
/// that each is counter-clockwise in (log10 Teff, log g).
fn smallest_angle(grid: &Grid) -> f64 {
    let p: Vec<(f64, f64)> = grid.nodes().iter().map(|n| (n.teff.log10(), n.log_g)).collect();
    let mut smallest = 180.0f64;
    for t in &grid.triangles() {
        let [a, b, c] = t.map(|i| p[i]);
        let area = (b.0 - a.0) * (c.1 - a.1) - (b.1 - a.1) * (c.0 - a.0);
        assert!(area > 0.0, "triangle {t:?} not counter-clockwise");
        for (o, x, y) in [(a, b, c), (b, c, a), (c, a, b)] {
            let (ux, vx, uy, vy) = (x.0 - o.0, x.1 - o.1, y.0 - o.0, y.1 - o.1);
            let cos = (ux * uy + vx * vy) / ((ux * ux + vx * vx).sqrt() * (uy * uy + vy * vy).sqrt());
            smallest = smallest.min(cos.clamp(-1.0, 1.0).acos().to_degrees());
        }
    }
    smallest
}

#[test]
fn the_triangulations_have_the_documented_shape() {
    let routine = Grid::embedded();
    let delaunay = routine.with_topology(Topology::Delaunay).unwrap();
    // Delaunay in (log10 Teff, log g): 59 triangles, 13 hull vertices (Euler:
    // T = 2n - 2 - h), slivers down to 0.013 degrees.
    assert_eq!((delaunay.triangles().len(), delaunay.boundary().len()), (59, 13));
    assert_eq!(delaunay.triangles().len(), 2 * 37 - 2 - delaunay.boundary().len());
    // The routine's: 60 triangles around a boundary of 12 (Euler again), one
    // of them folded over in (log10 Teff, log g); the 59 upright ones.
    assert_eq!((routine.triangles().len(), routine.folded().len(), routine.boundary().len()), (59, 1, 12));
    assert_eq!(routine.triangles().len() + routine.folded().len(), 2 * 37 - 2 - routine.boundary().len());
    let (sd, sr) = (smallest_angle(&delaunay), smallest_angle(&routine));
    eprintln!("smallest triangle angle: Delaunay {sd:.4} deg, routine {sr:.4} deg");
    assert!(sd > 0.005 && sd < 0.02, "smallest angle {sd} deg");
    for grid in [&routine, &delaunay] {
        for k in 0..37 {
            assert!(grid.triangles().iter().any(|t| t.contains(&k)), "node {k} unused");
        }
    }
}

#[test]
fn linear_grid_is_reproduced_exactly_inside_the_hull() {
    let grid = common::synthetic(Form::Linear, Alpha::Linear);
    let log_tau = synthetic::log_tau_grid();
    let points = points_inside(&grid, 1000, 1e-9, 1);
    let mut worst_q = 0.0f64;
    let mut worst_alpha = 0.0f64;
    for (k, &(teff, log_g)) in points.iter().enumerate() {
        let u = teff.log10();
        let a = grid.alpha(teff, log_g).unwrap();
        assert!(a.is_inside(), "({teff}, {log_g}) is inside");
        worst_alpha = worst_alpha.max((a.value - synthetic::alpha_linear(u, log_g)).abs());
        let s = grid.sigma_alpha(teff, log_g).unwrap().value;
        assert!((s - synthetic::sigma_linear(u, log_g)).abs() < 1e-12);
        // Every tabulated depth for a tenth of the points, a few for the rest.
        let depths: Vec<f64> = if k % 10 == 0 { log_tau.clone() } else { vec![-5.0, -2.3, 0.0, 0.7, 3.0] };
        for x in depths {
            let h = grid.hopf_q(teff, log_g, 10f64.powf(x)).unwrap();
            assert!(h.is_inside());
            worst_q = worst_q.max((h.value.q - synthetic::q_linear(u, log_g, x).0).abs());
        }
    }
    assert!(worst_alpha < 1e-12, "alpha error {worst_alpha}");
    assert!(worst_q < 1e-12, "q error {worst_q}");
}

#[test]
fn curved_grid_has_a_real_interpolation_error_so_the_linear_check_can_fail() {
    let grid = common::synthetic(Form::Curved, Alpha::Table1);
    let mut worst = 0.0f64;
    for &(teff, log_g) in &points_inside(&grid, 300, 1e-6, 2) {
        let q = grid.hopf_q(teff, log_g, 1e-4).unwrap().value.q;
        worst = worst.max((q - synthetic::q_curved(teff.log10(), log_g, -4.0).0).abs());
    }
    // Quadratic terms of size <= 0.1 over the grid: the error is visible but bounded.
    assert!(worst > 1e-4 && worst < 0.05, "curved-form error {worst}");
}

#[test]
fn q_at_the_tabulated_depths_of_each_node_is_the_column_value() {
    let grid = common::synthetic(Form::Curved, Alpha::Table1);
    let log_tau = grid.log_tau().unwrap().to_vec();
    assert_eq!(log_tau.len(), 81);
    for (k, node) in grid.nodes().iter().enumerate() {
        let column = grid.q_column(k).unwrap();
        for (i, &x) in log_tau.iter().enumerate() {
            let h = grid.hopf_q(node.teff, node.log_g, 10f64.powf(x)).unwrap();
            // 10^x then log10 returns x to an ulp or so, hence not bit-exact.
            assert!((h.value.q - column[i]).abs() <= 1e-14, "node {k}, log tau {x}: {} vs {}", h.value.q, column[i]);
        }
    }
}

/// d f / d tau by the centred four-point difference in x = log10 tau, step
/// 0.01 dex (so x must be 0.02 dex or more from a tabulated depth). Within one interval of the table q is a cubic in x, for which this
/// stencil has no truncation error: what is left is rounding.
fn centred_difference(f: impl Fn(f64) -> f64, tau: f64) -> f64 {
    let x = tau.log10();
    let d = 1e-2;
    let at = |k: f64| f(10f64.powf(x + k * d));
    let df_dx = (8.0 * (at(1.0) - at(-1.0)) - (at(2.0) - at(-2.0))) / (12.0 * d);
    df_dx / (tau * std::f64::consts::LN_10)
}

#[test]
fn dq_dtau_agrees_with_a_centred_difference() {
    let grid = common::synthetic(Form::Curved, Alpha::Table1);
    let mut rng = Rng(3);
    let mut points = points_inside(&grid, 40, 1e-6, 4);
    points.extend(grid.nodes().iter().map(|n| (n.teff, n.log_g)));
    let mut worst = 0.0f64;
    for &(teff, log_g) in &points {
        for _ in 0..20 {
            // Away from the tabulated depths: between 0.25 and 0.75 of an interval.
            let x = -5.0 + 0.1 * (rng.uniform(0.0, 80.0).floor() + rng.uniform(0.25, 0.75));
            let tau = 10f64.powf(x);
            let d = grid.hopf_q(teff, log_g, tau).unwrap().value.dq_dtau;
            let fd = centred_difference(|t| grid.hopf_q(teff, log_g, t).unwrap().value.q, tau);
            let rel = (d - fd).abs() / d.abs();
            worst = worst.max(rel);
            assert!(rel < 1e-6, "({teff}, {log_g}) tau {tau}: {d} vs {fd}");
        }
    }
    eprintln!("worst relative difference dq/dtau vs centred difference: {worst:e}");
}

#[test]
fn interpolation_in_tau_is_close_to_the_closed_form_between_depths() {
    // The Steffen cubic on 0.1 dex has its own small error between depths.
    let grid = common::synthetic(Form::Linear, Alpha::Table1);
    let (teff, log_g) = (5774.0, 4.438);
    let mut worst = (0.0f64, 0.0f64);
    for k in 0..=8000 {
        let x = -5.0 + k as f64 * 1e-3;
        let h = grid.hopf_q(teff, log_g, 10f64.powf(x)).unwrap().value;
        let (q, dq_dx) = synthetic::q_linear(teff.log10(), log_g, x);
        worst.0 = worst.0.max((h.q - q).abs());
        let dq_dtau = dq_dx / (10f64.powf(x) * std::f64::consts::LN_10);
        // dq/dx against its largest value (0.53 at the step's centre).
        worst.1 = worst.1.max((h.dq_dtau - dq_dtau).abs() * 10f64.powf(x) * std::f64::consts::LN_10 / 0.53);
    }
    eprintln!("closed form vs interpolant between depths: q {:e}, dq/dx {:e}", worst.0, worst.1);
    assert!(worst.0 < 2e-4, "q error between depths {}", worst.0);
    assert!(worst.1 < 2e-2, "dq/dx relative error {}", worst.1);
}

#[test]
fn beyond_the_table_q_is_held_and_its_derivative_is_zero() {
    let grid = common::synthetic(Form::Curved, Alpha::Table1);
    let (teff, log_g) = (5000.0, 3.7);
    let top = grid.hopf_q(teff, log_g, 1e-5).unwrap().value;
    let bottom = grid.hopf_q(teff, log_g, 1e3).unwrap().value;
    for tau in [1e-100, 1e-50, 1e-6, 9.999e-6] {
        let h = grid.hopf_q(teff, log_g, tau).unwrap().value;
        assert_eq!((h.q, h.dq_dtau), (top.q, 0.0), "tau {tau}");
    }
    for tau in [1000.0001, 1e4, 1e50, 1e100] {
        let h = grid.hopf_q(teff, log_g, tau).unwrap().value;
        assert_eq!((h.q, h.dq_dtau), (bottom.q, 0.0), "tau {tau}");
        let t = grid.t_of_tau(teff, log_g, tau).unwrap().value;
        assert!(t.t.is_finite(), "T at tau {tau}: {}", t.t);
    }
    // Above 1e-100, as at 1e-100: the top's q, bit for bit, and the top's T.
    let t_top = grid.t_of_tau(teff, log_g, 1e-100).unwrap().value;
    for tau in [1e-101, 1e-300, f64::MIN_POSITIVE] {
        let h = grid.hopf_q(teff, log_g, tau).unwrap().value;
        assert_eq!((h.q, h.dq_dtau), (top.q, 0.0), "tau {tau}");
        assert_eq!(grid.t_of_tau(teff, log_g, tau).unwrap().value, t_top, "tau {tau}");
    }
    // A subnormal tau is no star's: a wrong argument (REAL*4 bytes read as a double).
    for tau in [5e-324, 2.2e-308] {
        let e = grid.hopf_q(teff, log_g, tau).unwrap_err();
        assert_eq!(e.code(), trampedach::error::IERR_INVALID, "tau {tau}");
        assert!(e.to_string().contains("is a subnormal number") && e.to_string().contains("looks like a wrong argument"), "{e}");
    }
    // Below 1e100: no star's optical depth, a wrong argument.
    for tau in [1.0001e100, 1e300, f64::MAX] {
        let e = grid.hopf_q(teff, log_g, tau).unwrap_err();
        assert_eq!(e.code(), trampedach::error::IERR_INVALID, "tau {tau}");
        assert!(grid.t_of_tau(teff, log_g, tau).is_err(), "tau {tau}");
    }
    assert!(bottom.q > top.q);
}

#[test]
fn t_of_tau_follows_the_relation_and_its_derivative() {
    let grid = common::synthetic(Form::Curved, Alpha::Table1);
    for &(teff, log_g) in &[(5774.0, 4.438), (4500.0, 2.6), (6400.0, 4.2)] {
        // log10 tau 0.025 dex or more from the tabulated depths, then the
        // table's ends and beyond.
        let between = [-4.35, -2.45, -0.95, -0.15, 0.35, 0.875, 2.93].map(|x| 10f64.powf(x));
        for &tau in between.iter().chain(&[1e-5, 1e3, 1e4]) {
            let h = grid.hopf_q(teff, log_g, tau).unwrap().value;
            let t = grid.t_of_tau(teff, log_g, tau).unwrap().value;
            let expected = (0.75 * teff.powi(4) * (tau + h.q)).powf(0.25);
            assert!((t.t - expected).abs() <= 1e-12 * expected);
            // Not at the table's ends, where dq/dtau drops to 0, nor beyond.
            if tau > 1e-5 && tau < 1e3 {
                let fd = centred_difference(|x| grid.t_of_tau(teff, log_g, x).unwrap().value.t, tau);
                assert!((t.dt_dtau - fd).abs() < 1e-6 * fd.abs(), "dT/dtau at {tau}: {} vs {fd}", t.dt_dtau);
            } else if tau > 1e3 {
                assert!((t.dt_dtau - 0.25 * t.t / (tau + h.q)).abs() <= 1e-15 * t.dt_dtau, "q constant at depth");
            }
        }
    }
}

#[test]
fn tau_of_t_inverts_t_of_tau() {
    let grid = common::synthetic(Form::Curved, Alpha::Table1);
    let mut points = vec![(5774.0, 4.438), (4300.0, 2.5), (6800.0, 4.3), (5000.0, 3.5), (4200.0, 4.7)];
    points.extend(points_inside(&grid, 10, 1e-6, 5));
    points.push((7500.0, 5.0)); // outside: the relation of the nearest hull point
    let mut worst = 0.0f64;
    for &(teff, log_g) in &points {
        for k in 0..=90 {
            let tau = 10f64.powf(-5.0 + k as f64 * 0.1 + 0.0123);
            let t = grid.t_of_tau(teff, log_g, tau).unwrap().value.t;
            let back = grid.tau_of_t(teff, log_g, t).unwrap();
            let rel = (back.value - tau).abs() / tau;
            worst = worst.max(rel);
            assert!(rel < 1e-10, "({teff}, {log_g}) tau {tau}: back {} (rel {rel:e})", back.value);
        }
        let tau_eff = grid.tau_eff(teff, log_g).unwrap().value;
        let t = grid.t_of_tau(teff, log_g, tau_eff).unwrap().value.t;
        assert!((t - teff).abs() <= 1e-12 * teff, "T(tau_eff) = {t} for Teff {teff}");
        let q = grid.hopf_q(teff, log_g, tau_eff).unwrap().value.q;
        assert!((tau_eff + q - 4.0 / 3.0).abs() < 1e-13);
    }
    eprintln!("worst round-trip relative error in tau: {worst:e}");
}

#[test]
fn tau_of_t_below_the_surface_temperature_has_no_solution() {
    let grid = common::synthetic(Form::Curved, Alpha::Table1);
    let (teff, log_g) = (5774.0, 4.438);
    let q0 = grid.hopf_q(teff, log_g, 1e-30).unwrap().value.q;
    let t0 = teff * (0.75 * q0).powf(0.25);
    // Just above T(tau -> 0): a tiny tau above the table.
    let tau = grid.tau_of_t(teff, log_g, t0 * (1.0 + 1e-9)).unwrap().value;
    assert!(tau > 0.0 && tau < 1e-5, "tau {tau}");
    for t in [t0, 0.99 * t0, 1.0] {
        match grid.tau_of_t(teff, log_g, t) {
            Err(e @ Error::NoSolution { .. }) => {
                assert_eq!(e.code(), -3);
                let m = e.to_string();
                assert!(m.contains("no solution") && m.contains("T(tau -> 0)"), "{m}");
            }
            other => panic!("T = {t}: expected NoSolution, got {other:?}"),
        }
    }
}

/// Beyond each boundary edge, the value of the nearest boundary point. On
/// the routine's triangles of the paper's points, the boundary edge between
/// simulations 3 and 12 lies inside the triangles (beyond it is the fold,
/// inside): points there are skipped, and counted.
#[test]
fn outside_points_are_flagged_and_take_the_nearest_boundary_value() {
    let routine = common::synthetic(Form::Curved, Alpha::Table1);
    let delaunay = routine.with_topology(Topology::Delaunay).unwrap();
    assert_eq!(outside_points_take_the_nearest_boundary_value(&delaunay), 0);
    assert!(outside_points_take_the_nearest_boundary_value(&routine) > 0, "beyond the edge 3-12 is the fold, inside");
}

/// The check above on one grid: how many points beyond an edge were inside.
fn outside_points_take_the_nearest_boundary_value(grid: &Grid) -> usize {
    let hull = grid.boundary().to_vec();
    let mut inside_beyond = 0;
    let p: Vec<(f64, f64)> = grid.nodes().iter().map(|n| (n.teff.log10(), n.log_g)).collect();
    for k in 0..hull.len() {
        let (a, b) = (p[hull[k]], p[hull[(k + 1) % hull.len()]]);
        for s in [0.1, 0.5, 0.9] {
            // A point on the edge, and one just outside along the outward normal.
            let on = (a.0 + s * (b.0 - a.0), a.1 + s * (b.1 - a.1));
            let (eu, ev) = (b.0 - a.0, b.1 - a.1);
            let len = (eu * eu + ev * ev).sqrt();
            for d in [1e-6, 1e-3, 0.05] {
                let out = (on.0 + d * ev / len, on.1 - d * eu / len);
                let a_out = grid.alpha(10f64.powf(out.0), out.1).unwrap();
                let Location::Outside(o) = a_out.location else {
                    inside_beyond += 1;
                    continue;
                };
                // The nearest point may be on a neighbouring edge for the farthest points at acute corners.
                let near = (o.nearest_teff().log10(), o.nearest_log_g());
                let dist = ((near.0 - out.0).powi(2) + (near.1 - out.1).powi(2)).sqrt();
                assert!(dist <= d * (1.0 + 1e-6), "nearest hull point farther than the edge point");
                // The value: linear along the boundary edge the nearest point
                // lies on, between its two nodes' values (alpha, and q at a
                // tabulated depth, log10 tau = x[40]).
                let (j, t) = on_boundary(&p, &hull, near);
                let (i0, i1) = (hull[j], hull[(j + 1) % hull.len()]);
                let along = |f0: f64, f1: f64| (1.0 - t) * f0 + t * f1;
                let alpha = along(grid.nodes()[i0].alpha, grid.nodes()[i1].alpha);
                assert!((a_out.value - alpha).abs() < 1e-12, "value is the boundary point's: {} vs {alpha}", a_out.value);
                let x = grid.log_tau().unwrap()[40];
                let q_out = grid.hopf_q(10f64.powf(out.0), out.1, 10f64.powf(x)).unwrap();
                let q = along(grid.q_column(i0).unwrap()[40], grid.q_column(i1).unwrap()[40]);
                assert!(!q_out.is_inside() && (q_out.value.q - q).abs() < 1e-12);
                assert!(a_out.inside_only().is_err());
            }
            // On the hull is inside; a computed point may miss the edge by rounding.
            let a_on = grid.alpha(10f64.powf(on.0), on.1).unwrap();
            if let Location::Outside(o) = a_on.location {
                let miss = ((o.nearest_teff().log10() - on.0).powi(2) + (o.nearest_log_g() - on.1).powi(2)).sqrt();
                assert!(miss < 1e-14, "point on edge {k} reported outside by {miss}");
            }
        }
    }
    // Far away, in every direction.
    // Far away, in every direction, to the physical window's edges.
    for (teff, log_g) in [(1e6, 4.4), (100.0, 4.4), (5000.0, -3.0), (5000.0, 10.0), (100.0, -3.0), (1e6, 10.0)] {
        let a = grid.alpha(teff, log_g).unwrap();
        assert!(!a.is_inside(), "({teff}, {log_g})");
        assert!(a.value.is_finite());
    }
    // Beyond the window: what no star has is a wrong argument.
    for (teff, log_g) in [(99.99, 4.4), (1.00001e6, 4.4), (5000.0, -3.0001), (5000.0, 10.0001), (5e-324, 0.0), (1.17e214, 6.3e27)] {
        let e = grid.alpha(teff, log_g).unwrap_err();
        assert_eq!(e.code(), trampedach::error::IERR_INVALID, "({teff}, {log_g})");
        assert!(e.to_string().contains("looks like a wrong argument"), "{e}");
    }
    inside_beyond
}

/// The boundary edge j (from boundary node j to j + 1) a point lies on, and
/// where along it (0 to 1): the edge nearest to it.
fn on_boundary(p: &[(f64, f64)], ring: &[usize], q: (f64, f64)) -> (usize, f64) {
    let mut best = (f64::INFINITY, 0, 0.0);
    for j in 0..ring.len() {
        let (a, b) = (p[ring[j]], p[ring[(j + 1) % ring.len()]]);
        let (eu, ev) = (b.0 - a.0, b.1 - a.1);
        let t = (((q.0 - a.0) * eu + (q.1 - a.1) * ev) / (eu * eu + ev * ev)).clamp(0.0, 1.0);
        let d = (q.0 - a.0 - t * eu).hypot(q.1 - a.1 - t * ev);
        if d < best.0 {
            best = (d, j, t);
        }
    }
    assert!(best.0 < 1e-12, "{q:?} is on no boundary edge");
    (best.1, best.2)
}

/// Gradient of the linear interpolant of `f` on triangle t in (log10 Teff, log g).
fn gradient(p: &[(f64, f64)], t: [usize; 3], f: impl Fn(usize) -> f64) -> f64 {
    let [a, b, c] = t.map(|i| p[i]);
    let (fa, fb, fc) = (f(t[0]), f(t[1]), f(t[2]));
    let det = (b.0 - a.0) * (c.1 - a.1) - (c.0 - a.0) * (b.1 - a.1);
    let gu = ((fb - fa) * (c.1 - a.1) - (fc - fa) * (b.1 - a.1)) / det;
    let gv = ((fc - fa) * (b.0 - a.0) - (fb - fa) * (c.0 - a.0)) / det;
    (gu * gu + gv * gv).sqrt()
}

#[test]
fn values_are_continuous_across_interior_edges() {
    let grid = common::synthetic(Form::Curved, Alpha::Table1);
    let p: Vec<(f64, f64)> = grid.nodes().iter().map(|n| (n.teff.log10(), n.log_g)).collect();
    let tris = grid.triangles();
    let q_at = |k: usize| grid.q_column(k).unwrap()[40]; // log10 tau = -1.0
    let alpha_at = |k: usize| grid.nodes()[k].alpha;
    let mut checked = 0;
    for (n, t) in tris.iter().enumerate() {
        for e in 0..3 {
            let (i, j) = (t[e], t[(e + 1) % 3]);
            // The triangle on the other side of edge (i, j), if any.
            let Some(other) = tris.iter().position(|o| o.contains(&i) && o.contains(&j) && o != t) else { continue };
            if other < n {
                continue;
            }
            let (a, b) = (p[i], p[j]);
            let m = (0.5 * (a.0 + b.0), 0.5 * (a.1 + b.1));
            let (eu, ev) = (b.0 - a.0, b.1 - a.1);
            let len = (eu * eu + ev * ev).sqrt();
            let d = 1e-9;
            let side = |s: f64| (10f64.powf(m.0 + s * d * ev / len), m.1 - s * d * eu / len);
            let (l, r) = (side(1.0), side(-1.0));
            // Each side is at most d from the edge: the jump is bounded by the
            // two triangles' gradients times d, plus rounding.
            let bound = |f: &dyn Fn(usize) -> f64| (gradient(&p, *t, f) + gradient(&p, tris[other], f)) * d * 1.01 + 1e-14;
            let da = (grid.alpha(l.0, l.1).unwrap().value - grid.alpha(r.0, r.1).unwrap().value).abs();
            assert!(da <= bound(&alpha_at), "alpha jumps by {da} across edge ({i}, {j})");
            let dq = (grid.hopf_q(l.0, l.1, 0.1).unwrap().value.q - grid.hopf_q(r.0, r.1, 0.1).unwrap().value.q).abs();
            assert!(dq <= bound(&q_at), "q jumps by {dq} across edge ({i}, {j})");
            checked += 1;
        }
    }
    // 59 triangles, 13 hull edges: (3 * 59 - 13) / 2 = 82 interior edges.
    assert_eq!(checked, 82);
}

#[test]
fn every_tau_of_t_solution_is_consistent_across_random_points() {
    let grid = common::synthetic(Form::Linear, Alpha::Table1);
    let mut rng = Rng(9);
    for &(teff, log_g) in &points_inside(&grid, 200, 0.0, 6) {
        let t = teff * rng.uniform(0.75, 3.0);
        match grid.tau_of_t(teff, log_g, t) {
            Ok(tau) => {
                let back = grid.t_of_tau(teff, log_g, tau.value).unwrap().value.t;
                assert!((back - t).abs() < 1e-12 * t, "T {t} -> tau {} -> T {back}", tau.value);
            }
            Err(Error::NoSolution { t_min, .. }) => assert!(t <= t_min),
            Err(e) => panic!("{e}"),
        }
    }
}

#[test]
fn tau_of_t_is_bracketed_to_1e_12_where_the_relation_resolves_it() {
    // Accuracy of the solver itself, not of the round trip: the root of
    // tau + q(tau) = (4/3)(T/Teff)^4 lies within tau (1 +- tol). The
    // relation can resolve tau only to about eps (tau + q) / (tau (1 + dq/dtau)),
    // which exceeds 1e-12 above the photosphere (at tau = 1e-5, about 1e-11).
    let grid = common::synthetic(Form::Curved, Alpha::Table1);
    let mut tightest = 1.0f64;
    for &(teff, log_g) in &[(5774.0, 4.438), (4300.0, 2.5), (6800.0, 4.3)] {
        for k in 0..=180 {
            let t = teff * (0.8 + 0.02 * k as f64);
            let Ok(tau) = grid.tau_of_t(teff, log_g, t) else { continue };
            let tau = tau.value;
            let g = |x: f64| {
                let h = grid.hopf_q(teff, log_g, x).unwrap().value;
                let ratio = t / teff;
                (x + h.q) - 4.0 / 3.0 * (ratio * ratio) * (ratio * ratio)
            };
            let h = grid.hopf_q(teff, log_g, tau).unwrap().value;
            let resolution = 8.0 * f64::EPSILON * (tau + h.q) / (tau * (1.0 + h.dq_dtau));
            let tol = resolution.max(1e-12);
            tightest = tightest.min(tol);
            assert!(g(tau * (1.0 - tol)) <= 0.0 && g(tau * (1.0 + tol)) >= 0.0, "T {t}: tau {tau} not within {tol:e}");
        }
    }
    assert_eq!(tightest, 1e-12, "some depths are checked at 1e-12");
}

#[test]
fn hopf_q_many_equals_hopf_q_at_each_depth() {
    let grid = common::synthetic(Form::Curved, Alpha::Table1);
    let tau: Vec<f64> = (0..120).map(|k| 10f64.powf(-6.0 + 0.09 * k as f64)).collect();
    let (mut q, mut d) = (vec![0.0; tau.len()], vec![0.0; tau.len()]);
    for &(teff, log_g) in &[(5400.0, 4.1), (9000.0, 4.0)] {
        let location = grid.hopf_q_many(teff, log_g, &tau, &mut q, &mut d).unwrap();
        for k in 0..tau.len() {
            let h = grid.hopf_q(teff, log_g, tau[k]).unwrap();
            assert_eq!((q[k], d[k]), (h.value.q, h.value.dq_dtau));
            assert_eq!(location, h.location);
        }
    }
    let mut bad = tau.clone();
    bad[7] = f64::NAN;
    assert!(matches!(grid.hopf_q_many(5400.0, 4.1, &bad, &mut q, &mut d), Err(Error::InvalidArgument { name: "tau", .. })));
    assert!(grid.hopf_q_many(5400.0, 4.1, &tau, &mut q[..3], &mut d).is_err());
    assert!(matches!(Grid::table1().hopf_q_many(5400.0, 4.1, &tau, &mut q, &mut d), Err(Error::NoHopfTable { .. })));
}

#[test]
fn a_non_uniform_depth_grid_is_read_and_interpolated_like_a_uniform_one() {
    // Another layout than the real file's (uniform to 1e-8): the parser and
    // the per-depth search must not assume a uniform grid.
    let text = synthetic::grid_text_on(Form::Curved, Alpha::Table1, synthetic::Depths::NonUniform);
    let grid = Grid::parse(&text, "synthetic non-uniform").unwrap();
    let x = synthetic::log_tau_grid_nonuniform();
    assert_eq!(grid.log_tau().unwrap(), &x[..]);
    let steps: Vec<f64> = x.windows(2).map(|w| w[1] - w[0]).collect();
    let (hmin, hmax) = steps.iter().fold((f64::INFINITY, 0.0f64), |(a, b), &h| (a.min(h), b.max(h)));
    assert!(hmin < 0.035 && hmax > 0.16, "the grid is really irregular: steps {hmin}..{hmax}");
    let mut rng = Rng(11);
    let mut worst = 0.0f64;
    for (k, node) in grid.nodes().iter().enumerate() {
        let column = grid.q_column(k).unwrap();
        for (i, &xi) in x.iter().enumerate() {
            let q = grid.hopf_q(node.teff, node.log_g, 10f64.powf(xi)).unwrap().value.q;
            assert!((q - column[i]).abs() <= 1e-14, "node {k}, depth {i}");
        }
        // dq/dtau against a centred difference within one interval (the
        // stencil spans 0.4 of it, so it never crosses a tabulated depth).
        for _ in 0..10 {
            let i = rng.uniform(0.0, 80.0).floor() as usize;
            let h = steps[i];
            let xm = x[i] + h * rng.uniform(0.45, 0.55);
            let d = 0.1 * h;
            let f = |xx: f64| grid.hopf_q(node.teff, node.log_g, 10f64.powf(xx)).unwrap().value.q;
            let dq_dx = (8.0 * (f(xm + d) - f(xm - d)) - (f(xm + 2.0 * d) - f(xm - 2.0 * d))) / (12.0 * d);
            let got = grid.hopf_q(node.teff, node.log_g, 10f64.powf(xm)).unwrap().value.dq_dtau * 10f64.powf(xm) * std::f64::consts::LN_10;
            if got.abs() > 1e-6 {
                worst = worst.max((got - dq_dx).abs() / got.abs());
            }
        }
    }
    eprintln!("non-uniform depths: worst relative dq/dx vs centred difference {worst:e}");
    assert!(worst < 1e-6, "{worst}");
    // Between depths the interpolant stays close to the closed form, as on the uniform grid.
    let linear = Grid::parse(&synthetic::grid_text_on(Form::Linear, Alpha::Table1, synthetic::Depths::NonUniform), "s").unwrap();
    let mut err = 0.0f64;
    for k in 0..=8000 {
        let xx = -5.0 + k as f64 * 1e-3;
        let q = linear.hopf_q(5774.0, 4.438, 10f64.powf(xx)).unwrap().value.q;
        err = err.max((q - synthetic::q_linear(5774f64.log10(), 4.438, xx).0).abs());
    }
    assert!(err < 5e-4, "{err}");
}
