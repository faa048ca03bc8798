//! The atmosphere without partials (Atmosphere::base_p, TTAU_ATMOSPHERE_P)
//! against the one with them (Atmosphere::base) at the same settings, against
//! closed forms, and on its errors. Grid relations run on the embedded
//! TtauFeH0.dat.

mod common;

use common::opacity::{A_RAD, h_minus_rad, power_law, toy};

use trampedach::{DEFAULT_TOLERANCE, Error, Grid, Opacity, Relation};

const SUN: (f64, f64) = (5774.0, 4.438);
const GIANT: (f64, f64) = (4750.0, 2.5);
const K_DWARF: (f64, f64) = (4400.0, 4.6);
const F_STAR: (f64, f64) = (6200.0, 4.2);

type Kappa = fn(f64, f64) -> Result<Opacity, i64>;

/// kappa alone, from an opacity of the full routine's kind.
fn only(k: impl Fn(f64, f64) -> Result<Opacity, i64>) -> impl Fn(f64, f64) -> Result<f64, i64> {
    move |lnp, lnt| k(lnp, lnt).map(|o| o.kappa)
}

/// At the same tolerance the two agree within the error each has: at 1e-10
/// and tighter to 1e-11 of ln P; at the default to the tolerance, both
/// being about a tolerance from the truth there (at looser ones a
/// tolerance per step adds up to tens of tolerances in both); at every
/// tolerance from 1e-4 to
/// 1e-12 the worst error without partials against a reference (the full
/// routine at 1e-14) is at most 1.25 times the full routine's worst over the
/// same cases; ln T is the same. It costs fewer opacity evaluations in total
/// at every tolerance, and in every case of the grid relation at the
/// default and tighter, where the partials set the full routine's steps.
#[test]
fn ln_p_is_the_full_routines_at_the_same_tolerance() {
    let grid = Grid::embedded();
    for tol in [1e-4, 1e-6, 1e-8, DEFAULT_TOLERANCE, 1e-10, 1e-12] {
        let (mut rel, mut err_full, mut err_p, mut calls_full, mut calls_p) = (0.0f64, 0.0f64, 0.0f64, 0usize, 0usize);
        let mut worst_abs = 0.0f64;
        for r in Relation::ALL {
            let t = grid.ttau(r);
            for &(teff, log_g) in &[SUN, GIANT, K_DWARF, F_STAR] {
                let tau_eff = t.tau_eff(teff, log_g).unwrap().value;
                for tau_b in [2.0 / 3.0, tau_eff, 10.0, 100.0] {
                    for (name, k, prad) in [("toy", toy as Kappa, true), ("toy", toy, false), ("h_minus_rad", h_minus_rad, true)] {
                        let atm = t.atmosphere().tolerance(tol).radiation_at_top(prad);
                        let full = atm.base(teff, log_g, tau_b, k).unwrap().value;
                        let p = atm.base_p(teff, log_g, tau_b, only(k)).unwrap().value;
                        let reference = t.atmosphere().tolerance(1e-14).radiation_at_top(prad).base(teff, log_g, tau_b, k).unwrap().value.lnp;
                        let case = format!("{} ({teff}, {log_g}), tau {tau_b}, {name}, P(0) {prad}, tol {tol:e}", r.name());
                        let d = (p.lnp - full.lnp).abs() / full.lnp.abs();
                        worst_abs = worst_abs.max(d * full.lnp.abs() / tol);
                        // Looser than the default, only the errors below are compared.
                        let ok = if tol <= 1e-10 { d <= 1e-11 } else { tol > DEFAULT_TOLERANCE || d * full.lnp.abs() <= tol };
                        assert!(ok, "{case}: ln P {} vs {}, relative {d:e}", p.lnp, full.lnp);
                        assert!((p.lnt - full.lnt).abs() <= 1e-14, "{case}: ln T {} vs {}", p.lnt, full.lnt);
                        if r == Relation::Grid && tol <= DEFAULT_TOLERANCE {
                            assert!(p.stats.evaluations < full.stats.evaluations, "{case}: {} calls vs {}", p.stats.evaluations, full.stats.evaluations);
                        }
                        rel = rel.max(d);
                        err_full = err_full.max((full.lnp - reference).abs());
                        err_p = err_p.max((p.lnp - reference).abs());
                        calls_full += full.stats.evaluations;
                        calls_p += p.stats.evaluations;
                    }
                }
            }
        }
        assert!(err_p <= 1.25 * err_full, "tol {tol:e}: worst ln P error {err_p:e} without partials, {err_full:e} with");
        assert!(calls_p < calls_full, "tol {tol:e}: {calls_p} opacity calls without partials, {calls_full} with");
        eprintln!(
            "tol {tol:e}: |d ln P| <= {rel:.1e} |ln P| = {worst_abs:.2} TOL; worst ln P error {err_p:.1e} without partials, {err_full:.1e} with; opacity calls {calls_p} against {calls_full} ({:.1} %)",
            100.0 * calls_p as f64 / calls_full as f64
        );
    }
}

/// A constant kappa: P = g tau / kappa + P(0), P(0) = a T(0)^4/3 (the
/// photosphere's closed form) or 0; kappa = k0 P^a: P^(1+a) = P(0)^(1+a) +
/// (1+a) g tau / k0 (analytic relations, whose q(0) is a number) to 2e-9,
/// within the default tolerance (the steps follow ln P alone, so they are
/// longer than the full routine's, which meets 1e-9).
#[test]
fn closed_forms() {
    let grid = Grid::embedded();
    let mut worst = 0.0f64;
    for r in Relation::ALL {
        let t = grid.ttau(r);
        for &(teff, log_g) in &[SUN, GIANT] {
            let g = 10f64.powf(log_g);
            for tau_b in [2.0 / 3.0, 1.0, 10.0, 100.0] {
                let on = t.atmosphere().base_p(teff, log_g, tau_b, only(power_law(0.37, 0.0, 0.0))).unwrap().value;
                let ph = t.photosphere(teff, log_g, tau_b, 0.37).unwrap().value;
                assert!((on.lnp - ph.lnp).abs() < 1e-10 && (on.lnt - ph.lnt).abs() < 1e-14, "{}: {on:?} vs {ph:?}", r.name());
                let off = t.atmosphere().radiation_at_top(false).base_p(teff, log_g, tau_b, only(power_law(0.37, 0.0, 0.0))).unwrap().value;
                assert!((off.lnp.exp() / (g * tau_b / 0.37) - 1.0).abs() < 1e-10, "{}: P = {}", r.name(), off.lnp.exp());
                if r == Relation::Grid || r == Relation::GridSolar {
                    continue;
                }
                for a in [0.5, 1.0] {
                    let c = 1.0 + a;
                    let q0 = t.hopf_q(teff, log_g, 1e-300).unwrap().value.q;
                    let p0c = (0.25 * A_RAD * teff.powi(4) * q0).powf(c);
                    let exact = (p0c + c * g * tau_b / 1e-3).ln() / c;
                    let b = t.atmosphere().base_p(teff, log_g, tau_b, only(power_law(1e-3, a, 0.0))).unwrap().value;
                    worst = worst.max((b.lnp - exact).abs());
                    assert!((b.lnp - exact).abs() < 2e-9, "{}: a = {a}, tau {tau_b}: ln P {} vs {exact}", r.name(), b.lnp);
                }
            }
        }
    }
    eprintln!("without partials, kappa = k0 P^a: worst {worst:.1e} in ln P");
}

/// Moving the start up changes nothing: the derivative-free start lands on
/// the same atmosphere.
#[test]
fn the_result_does_not_depend_on_where_the_integration_starts() {
    let grid = Grid::embedded();
    for r in [Relation::Grid, Relation::Eddington, Relation::ValC] {
        let t = grid.ttau(r);
        for &(teff, log_g) in &[SUN, GIANT, K_DWARF] {
            for tau_b in [2.0 / 3.0, 20.0] {
                for k in [toy as Kappa, h_minus_rad] {
                    let at = |factor: f64| t.atmosphere().tolerance(1e-13).start_factor(factor).base_p(teff, log_g, tau_b, only(k)).unwrap().value.lnp;
                    let reference = t.atmosphere().tolerance(1e-13).base(teff, log_g, tau_b, k).unwrap().value.lnp;
                    for factor in [1.0, 0.5, 0.1] {
                        let other = at(trampedach::DEFAULT_START_FACTOR * factor);
                        assert!((other - reference).abs() < 1e-9, "{} ({teff}, {log_g}), tau {tau_b}: start x{factor}: {:e}", r.name(), other - reference);
                    }
                }
            }
        }
    }
}

/// A first guess the opacity routine refuses is moved up, as in the full
/// routine; a star with so low a gravity that the radiation's P(0) is most
/// of P starts.
#[test]
fn the_start_survives_an_opacity_routine_that_refuses_its_first_guess() {
    let grid = Grid::embedded();
    for r in [Relation::ValC, Relation::KrishnaSwamy, Relation::Eddington, Relation::Grid] {
        for &(teff, log_g) in &[(5000.0, 1.0), (4000.0, 0.0), (6000.0, 1.5)] {
            let b = grid.ttau(r).atmosphere().base_p(teff, log_g, 2.0 / 3.0, only(h_minus_rad)).unwrap().value;
            let full = grid.ttau(r).atmosphere().base(teff, log_g, 2.0 / 3.0, h_minus_rad).unwrap().value;
            assert!((b.lnp - full.lnp).abs() < DEFAULT_TOLERANCE, "{} ({teff}, {log_g}): {} vs {}", r.name(), b.lnp, full.lnp);
            let calls = std::cell::Cell::new(0);
            let picky = |lnp: f64, lnt: f64| {
                calls.set(calls.get() + 1);
                if calls.get() == 1 { Err(3) } else { toy(lnp, lnt).map(|o| o.kappa) }
            };
            let want = grid.ttau(r).atmosphere().base_p(teff, log_g, 2.0 / 3.0, only(toy)).unwrap().value.lnp;
            let got = grid.ttau(r).atmosphere().base_p(teff, log_g, 2.0 / 3.0, picky).unwrap().value.lnp;
            assert!((got - want).abs() < 1e-9, "{} ({teff}, {log_g}): {got} vs {want}", r.name());
        }
    }
}

#[test]
fn every_error_of_the_atmosphere_without_partials() {
    let grid = Grid::embedded();
    let t = grid.ttau(Relation::Grid);
    let (teff, log_g) = SUN;
    let e = t.atmosphere().base_p(teff, log_g, 1.0, |lnp, _| if lnp > 5.0 { Err(7) } else { Ok(0.3) }).unwrap_err();
    let m = e.to_string();
    assert!(matches!(e, Error::Opacity { ierr: 7, lnp, .. } if lnp > 5.0) && m.contains("ierr = 7") && m.contains("ln P = "), "{m}");
    for (bad, what) in [(f64::NAN, "NaN"), (-1.0, "-1"), (0.0, "0"), (f64::INFINITY, "inf")] {
        let e = t.atmosphere().base_p(teff, log_g, 1.0, |_, _| Ok(bad)).unwrap_err();
        assert!(e.code() == -6 && e.to_string().contains(&format!("kappa = {what}")), "kappa = {bad}: {e}");
    }
    for tau_b in [0.0, -1.0, f64::NAN, f64::INFINITY, 1e101] {
        let e = t.atmosphere().base_p(teff, log_g, tau_b, only(toy)).unwrap_err();
        assert!(matches!(e, Error::InvalidArgument { name: "tau_base", .. }), "{e:?}");
    }
    assert_eq!(t.atmosphere().base_p(f64::NAN, log_g, 1.0, only(toy)).unwrap_err().code(), -1);
    assert_eq!(t.atmosphere().tolerance(0.0).base_p(teff, log_g, 1.0, only(toy)).unwrap_err().code(), -1);
    let out = t.atmosphere().base_p(9000.0, 4.0, 1.0, only(toy)).unwrap();
    assert!(!out.is_inside() && out.value.lnp.is_finite());
    let table1 = Grid::table1();
    assert_eq!(table1.ttau(Relation::Grid).atmosphere().base_p(teff, log_g, 1.0, only(toy)).unwrap_err().code(), -2);
    let e = t.atmosphere().max_steps(2).base_p(teff, log_g, 100.0, only(toy)).unwrap_err();
    assert!(e.code() == -3 && e.to_string().contains("stopped at tau = "), "{e}");
    let e = t.atmosphere().base_p(teff, log_g, 1.0, only(power_law(1e-3, -1.5, 0.0))).unwrap_err();
    assert_eq!(e.code(), -3, "{e}");
}
