//! The classic T(tau) relations under the same API, and the derivatives for
//! Newton solvers. The analytic relations are checked against numbers MESA
//! tabulates for them and against finite differences; grid-based values come
//! from the SYNTHETIC grid.

mod common;

use common::synthetic::{Alpha, Form};
use common::{Rng, points_inside};
use trampedach::{Error, Grid, Relation};

#[test]
fn analytic_relations_work_without_a_q_table() {
    let grid = Grid::table1();
    let (teff, log_g) = (5774.0, 4.438);
    // Eddington: q = 2/3, tau_eff = 2/3.
    let edd = grid.ttau(Relation::Eddington);
    assert_eq!(edd.hopf_q(teff, log_g, 0.1).unwrap().value.q, 2.0 / 3.0);
    let tau_eff = edd.tau_eff(teff, log_g).unwrap().value;
    assert!((tau_eff - 2.0 / 3.0).abs() <= f64::EPSILON, "Eddington tau_eff {tau_eff}");
    // Where T = Teff, against the values MESA tabulates for the same
    // relations (atm/private/atm_t_tau_relations.f90, get_T_tau_base):
    // numbers computed elsewhere, from the published fits. MESA's
    // Trampedach_solar uses Ball's short form, which the full form leaves by
    // about 1e-6 at tau ~ 0.5.
    for (r, mesa, tol) in [
        (Relation::ValC, 0.4116433502, 1e-10),
        (Relation::KrishnaSwamy, 0.3121563, 1e-7),
        (Relation::TrampedachSolar, 0.5147929058057147, 1e-5),
    ] {
        let tau_eff = grid.ttau(r).tau_eff(teff, log_g).unwrap().value;
        assert!((tau_eff - mesa).abs() < tol * mesa, "{}: tau_eff {tau_eff} vs MESA's {mesa}", r.name());
    }
    // The exponential fits tend to their first coefficient deep down
    // (q(inf) = 1.39 for Krishna Swamy 1966, 1.0361 for VAL-C).
    for (r, q_inf) in [(Relation::KrishnaSwamy, 1.39), (Relation::ValC, 1.0361)] {
        assert_eq!(grid.ttau(r).hopf_q(teff, log_g, 1e3).unwrap().value.q, q_inf, "{}", r.name());
    }
    // trampedach_solar: about 0.956 deep down (the full form).
    let ball = grid.ttau(Relation::TrampedachSolar);
    let deep = ball.hopf_q(teff, log_g, 1e6).unwrap().value;
    assert!((deep.q - 0.956).abs() < 1e-3 && deep.dq_dtau.abs() < 1e-12, "{deep:?}");
    // The same value for any (Teff, log g): no grid involved, no IERR = 1.
    let far = ball.hopf_q(9000.0, 1.0, 1e-3).unwrap();
    assert!(far.is_inside() && far.value.q == ball.hopf_q(teff, log_g, 1e-3).unwrap().value.q);
    // The grid-based ones need a q(tau) table, which Table 1 has not and
    // the embedded default has.
    for r in [Relation::Grid, Relation::GridSolar] {
        assert!(matches!(grid.ttau(r).hopf_q(teff, log_g, 1.0), Err(Error::NoHopfTable { .. })));
        assert!(Grid::embedded().ttau(r).hopf_q(teff, log_g, 1.0).is_ok());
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

#[test]
fn second_derivatives_match_differences_of_the_first() {
    let grid = common::synthetic(Form::Curved, Alpha::Table1);
    let (teff, log_g) = (5400.0, 4.1);
    // Eddington: q = 2/3, no derivatives.
    for tau in [1e-6, 0.3, 30.0] {
        let e = grid.ttau(Relation::Eddington).hopf_q2(teff, log_g, tau).unwrap().value;
        assert_eq!((e.q, e.dq_dtau, e.d2q_dtau2), (2.0 / 3.0, 0.0, 0.0));
    }
    // Every other relation: d2q/dtau2 is the derivative of dq/dtau (centred
    // difference inside the tabulated intervals: 0.037 dex from the depths),
    // and q, dq/dtau are HOPF_Q's.
    let mut worst = 0.0f64;
    for r in [Relation::Grid, Relation::GridSolar, Relation::TrampedachSolar, Relation::KrishnaSwamy, Relation::ValC] {
        let t = grid.ttau(r);
        for k in 0..80 {
            let tau = 10f64.powf(-4.9 + 0.1 * k as f64 + 0.037);
            let h2 = t.hopf_q2(teff, log_g, tau).unwrap().value;
            let h1 = t.hopf_q(teff, log_g, tau).unwrap().value;
            assert_eq!((h2.q, h2.dq_dtau), (h1.q, h1.dq_dtau));
            let e = 1e-5;
            let up = t.hopf_q(teff, log_g, tau * (1.0 + e)).unwrap().value.dq_dtau;
            let down = t.hopf_q(teff, log_g, tau * (1.0 - e)).unwrap().value.dq_dtau;
            let fd = (up - down) / (2.0 * e * tau);
            let err = (h2.d2q_dtau2 - fd).abs() / (fd.abs() + 1e-3 / (tau * tau));
            worst = worst.max(err);
            assert!(err < 1e-6, "{} tau {tau}: d2q {} vs {fd}", r.name(), h2.d2q_dtau2);
        }
        // Beyond the table (and deep for Ball) q is constant: both derivatives vanish.
        let deep = t.hopf_q2(teff, log_g, 1e8).unwrap().value;
        assert!(deep.dq_dtau.abs() < 1e-20 && deep.d2q_dtau2.abs() < 1e-20, "{}: {deep:?}", r.name());
    }
    eprintln!("d2q/dtau2 against centred differences of dq/dtau: worst {worst:.1e}");
}

#[test]
fn the_gradient_factor_is_one_plus_dq_dtau() {
    // d T^4/d tau = (3/4) Teff^4 (1 + dq/dtau): the factor on the diffusion
    // gradient, checked against a centred difference of T^4 from T_OF_TAU.
    let grid = common::synthetic(Form::Curved, Alpha::Table1);
    for r in Relation::ALL {
        let t = grid.ttau(r);
        for &(teff, log_g) in &[(5400.0, 4.1), (4600.0, 3.0)] {
            for k in 0..40 {
                let tau = 10f64.powf(-4.9 + 0.2 * k as f64 + 0.037);
                let f = t.gradr_factor(teff, log_g, tau).unwrap().value;
                let t4 = |ta: f64| t.t_of_tau(teff, log_g, ta).unwrap().value.t.powi(4);
                // Wide enough for T^4 to change well above rounding near the top.
                let e = 1e-4;
                let fd = (t4(tau * (1.0 + e)) - t4(tau * (1.0 - e))) / (2.0 * e * tau) / (0.75 * teff.powi(4));
                assert!((f - fd).abs() < 1e-6 * f, "{} tau {tau}: {f} vs {fd}", r.name());
            }
            // Deep down (q constant) the radiative gradient is the diffusion one.
            assert_eq!(t.gradr_factor(teff, log_g, 1e7).unwrap().value, 1.0, "{}", r.name());
        }
    }
}
