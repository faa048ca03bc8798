//! The classic T(tau) relations under the same API, and the derivatives for
//! Newton solvers. The analytic relations are published formulas
//! (REFERENCE.md, section 3); grid-based values come from the SYNTHETIC grid.

mod common;

use common::synthetic::{Alpha, Form};
use common::{Rng, points_inside};
use trampedach::{Error, Grid, Relation};

#[test]
fn analytic_relations_work_without_a_data_file() {
    let grid = Grid::embedded();
    let (teff, log_g) = (5774.0, 4.438);
    // Eddington: q = 2/3, tau_eff = 2/3.
    let edd = grid.ttau(Relation::Eddington);
    assert_eq!(edd.hopf_q(teff, log_g, 0.1).unwrap().value.q, 2.0 / 3.0);
    let tau_eff = edd.tau_eff(teff, log_g).unwrap().value;
    assert!((tau_eff - 2.0 / 3.0).abs() <= f64::EPSILON, "Eddington tau_eff {tau_eff}");
    // Krishna Swamy and VAL-C, the published formulas.
    for tau in [1e-6, 0.01, 0.3, 1.0, 5.0, 100.0] {
        let ks = grid.ttau(Relation::KrishnaSwamy).hopf_q(teff, log_g, tau).unwrap().value.q;
        assert!((ks - (1.39 - 0.815 * (-2.54 * tau).exp() - 0.025 * (-30.0 * tau).exp())).abs() < 1e-15);
        let valc = grid.ttau(Relation::ValC).hopf_q(teff, log_g, tau).unwrap().value.q;
        assert!((valc - (1.0361 - 0.3134 * (-2.44799995 * tau).exp() - 0.29589999 * (-30.0 * tau).exp())).abs() < 1e-15);
    }
    // trampedach_solar: Ball's short form where it is valid, about 0.956 deep.
    let ball = grid.ttau(Relation::TrampedachSolar);
    let x: f64 = -3.0;
    let short = 0.6887302005929656 + 0.0668697860833449 * (x - 0.1148742902769433)
        + 0.7657856893402466 * ((x - 0.9262126497691250) / 0.7657856893402466).exp();
    assert!((ball.hopf_q(teff, log_g, 1e-3).unwrap().value.q - short).abs() < 1e-14);
    let deep = ball.hopf_q(teff, log_g, 1e6).unwrap().value;
    assert!((deep.q - 0.956).abs() < 1e-3 && deep.dq_dtau.abs() < 1e-12, "{deep:?}");
    // The same value for any (Teff, log g): no grid involved, no IERR = 1.
    let far = ball.hopf_q(9000.0, 1.0, 1e-3).unwrap();
    assert!(far.is_inside() && far.value.q == ball.hopf_q(teff, log_g, 1e-3).unwrap().value.q);
    // The grid-based ones need the file.
    for r in [Relation::Grid, Relation::GridSolar] {
        assert!(matches!(grid.ttau(r).hopf_q(teff, log_g, 1.0), Err(Error::NoHopfTable { .. })));
    }
}

#[test]
fn every_relation_round_trips_and_has_consistent_derivatives() {
    let grid = common::synthetic(Form::Curved, Alpha::Table1);
    for r in Relation::ALL {
        let rel = grid.ttau(r);
        for &(teff, log_g) in &[(5774.0, 4.438), (4600.0, 3.0), (6500.0, 4.3)] {
            let mut worst = 0.0f64;
            for k in 0..=90 {
                let tau = 10f64.powf(-5.0 + 0.1 * k as f64 + 0.037);
                let t = rel.t_of_tau(teff, log_g, tau).unwrap().value;
                let back = rel.tau_of_t(teff, log_g, t.t).unwrap().value;
                worst = worst.max((back - tau).abs() / tau);
                // dT/dtau against a centred difference (0.037 dex from the
                // tabulated depths, so both sides are in one interval).
                let h = 1e-4;
                let up = rel.t_of_tau(teff, log_g, tau * (1.0 + h)).unwrap().value.t;
                let down = rel.t_of_tau(teff, log_g, tau * (1.0 - h)).unwrap().value.t;
                let fd = (up - down) / (2.0 * h * tau);
                assert!((fd - t.dt_dtau).abs() < 1e-5 * t.dt_dtau.abs() + 1e-9, "{} tau {tau}: {} vs {fd}", r.name(), t.dt_dtau);
            }
            assert!(worst < 1e-10, "{}: round trip {worst:e}", r.name());
            let tau_eff = rel.tau_eff(teff, log_g).unwrap().value;
            let t = rel.t_of_tau(teff, log_g, tau_eff).unwrap().value.t;
            assert!((t - teff).abs() < 1e-11 * teff, "{}: T(tau_eff) = {t}", r.name());
        }
        // Below T(tau -> 0): no solution.
        assert!(matches!(rel.tau_of_t(5774.0, 4.438, 2000.0), Err(Error::NoSolution { .. })), "{}", r.name());
    }
}

#[test]
fn grid_solar_is_the_suns_column_everywhere() {
    let grid = common::synthetic(Form::Curved, Alpha::Table1);
    let solar = grid.ttau(Relation::GridSolar);
    let sun = grid.hopf_q(5774.0, 4.438, 0.3).unwrap().value;
    for (teff, log_g) in [(5774.0, 4.438), (4300.0, 2.5), (6800.0, 4.3), (9000.0, 1.0)] {
        let h = solar.hopf_q(teff, log_g, 0.3).unwrap();
        assert_eq!(h.value, sun);
        assert!(h.is_inside());
    }
    assert_ne!(grid.hopf_q(4300.0, 2.5, 0.3).unwrap().value, sun, "the grid relation differs away from the Sun");
}

#[test]
fn alpha_derivatives_match_finite_differences_inside_triangles() {
    let grid = common::synthetic(Form::Linear, Alpha::Table1);
    let mut checked = 0;
    for &(teff, log_g) in &points_inside(&grid, 400, 1e-4, 11) {
        let d = grid.alpha_d(teff, log_g).unwrap().value;
        assert_eq!(d.alpha, grid.alpha(teff, log_g).unwrap().value);
        let h = 1e-7;
        let a = |lt: f64, lg: f64| grid.alpha(lt.exp(), lg).unwrap().value;
        let lt = teff.ln();
        // Forward and backward differences agree only if both stay in one triangle.
        let (fwd, bwd) = ((a(lt + h, log_g) - a(lt, log_g)) / h, (a(lt, log_g) - a(lt - h, log_g)) / h);
        let (up, down) = ((a(lt, log_g + h) - a(lt, log_g)) / h, (a(lt, log_g) - a(lt, log_g - h)) / h);
        if (fwd - bwd).abs() > 1e-5 * (1.0 + fwd.abs()) || (up - down).abs() > 1e-5 * (1.0 + up.abs()) {
            continue;
        }
        assert!((d.dalpha_dln_teff - fwd).abs() < 1e-5 * (1.0 + fwd.abs()), "({teff}, {log_g}): {} vs {fwd}", d.dalpha_dln_teff);
        assert!((d.dalpha_dlog_g - up).abs() < 1e-5 * (1.0 + up.abs()), "({teff}, {log_g}): {} vs {up}", d.dalpha_dlog_g);
        checked += 1;
    }
    assert!(checked > 350, "only {checked} points away from edges");
    // At a node and outside the derivatives are finite and documented; at a
    // hull vertex outside they are zero (the value is that vertex's).
    assert!(grid.alpha_d(5774.0, 4.438).unwrap().value.dalpha_dln_teff.is_finite());
    let corner = grid.alpha_d(20000.0, 6.0).unwrap();
    assert!(!corner.is_inside() && corner.value.dalpha_dln_teff == 0.0 && corner.value.dalpha_dlog_g == 0.0);
}

#[test]
fn temperature_derivatives_match_finite_differences_inside_triangles() {
    let grid = common::synthetic(Form::Curved, Alpha::Table1);
    let mut rng = Rng(5);
    let mut checked = 0;
    for r in [Relation::Grid, Relation::KrishnaSwamy, Relation::GridSolar] {
        let rel = grid.ttau(r);
        for &(teff, log_g) in &points_inside(&grid, 150, 1e-4, 12) {
            let tau = 10f64.powf(rng.uniform(-4.5, 2.5));
            let d = rel.t_of_tau_d(teff, log_g, tau).unwrap().value;
            let t = |te: f64, lg: f64, ta: f64| rel.t_of_tau(te, lg, ta).unwrap().value.t;
            assert_eq!(d.t, t(teff, log_g, tau));
            assert_eq!(d.dt_dtau, rel.t_of_tau(teff, log_g, tau).unwrap().value.dt_dtau);
            let (ht, hg) = (1e-7 * teff, 1e-7);
            let (fwd, bwd) = ((t(teff + ht, log_g, tau) - d.t) / ht, (d.t - t(teff - ht, log_g, tau)) / ht);
            let (up, down) = ((t(teff, log_g + hg, tau) - d.t) / hg, (d.t - t(teff, log_g - hg, tau)) / hg);
            if (fwd - bwd).abs() > 1e-4 * fwd.abs() || (up - down).abs() > 1e-4 * (1.0 + up.abs()) {
                continue; // the differences straddle an edge
            }
            assert!((d.dt_dteff - fwd).abs() < 1e-4 * fwd.abs(), "{}: dT/dTeff {} vs {fwd}", r.name(), d.dt_dteff);
            assert!((d.dt_dlog_g - up).abs() < 1e-4 * (1.0 + up.abs()), "{}: dT/dlog g {} vs {up}", r.name(), d.dt_dlog_g);
            if r != Relation::Grid {
                assert_eq!(d.dt_dlog_g, 0.0);
                assert!((d.dt_dteff - d.t / teff).abs() < 1e-15 * d.t / teff);
            }
            checked += 1;
        }
    }
    assert!(checked > 400, "only {checked} points checked");
}

#[test]
fn huge_t_over_teff_is_solved_or_refused_never_infinite() {
    // Found by the fuzzer: (T/Teff)^4 just below the largest double made the
    // bracket's midpoint overflow.
    let grid = common::synthetic(Form::Curved, Alpha::Table1);
    for r in Relation::ALL {
        for (teff, t) in [(1.4313272524633536e-124, 1.519790396867279e-47), (1.0, 8.5e76), (1.0, 1.1e77)] {
            match grid.ttau(r).tau_of_t(teff, 4.0, t) {
                Ok(tau) => assert!(tau.value.is_finite() && tau.value > 1e300, "{}: tau {}", r.name(), tau.value),
                Err(e) => assert_eq!(e.code(), -1, "{}: {e}", r.name()),
            }
        }
    }
}
