//! The atmosphere integration (Ttau::atmosphere) against closed forms, an
//! independent quadrature, and finite differences of its own results. Grid
//! relations run on the embedded TtauFeH0.dat (the paper's q(tau)).

mod common;

use common::opacity::{A_RAD, h_minus_rad, power_law, toy};
use std::f64::consts::LN_10;

use trampedach::{Error, Grid, Opacity, Relation};

fn grid() -> Grid {
    Grid::embedded()
}

const SUN: (f64, f64) = (5774.0, 4.438);
const GIANT: (f64, f64) = (4750.0, 2.5);

/// Adaptive Simpson on [a, b] to absolute accuracy `eps`.
fn simpson(f: &dyn Fn(f64) -> f64, a: f64, b: f64, eps: f64) -> f64 {
    #[allow(clippy::too_many_arguments)]
    fn step(f: &dyn Fn(f64) -> f64, a: f64, b: f64, fa: f64, fm: f64, fb: f64, whole: f64, eps: f64, depth: u32) -> f64 {
        let m = 0.5 * (a + b);
        let (lm, rm) = (0.5 * (a + m), 0.5 * (m + b));
        let (flm, frm) = (f(lm), f(rm));
        let left = (m - a) / 6.0 * (fa + 4.0 * flm + fm);
        let right = (b - m) / 6.0 * (fm + 4.0 * frm + fb);
        let d = left + right - whole;
        if depth == 0 || d.abs() <= 15.0 * eps {
            return left + right + d / 15.0;
        }
        step(f, a, m, fa, flm, fm, left, eps / 2.0, depth - 1) + step(f, m, b, fm, frm, fb, right, eps / 2.0, depth - 1)
    }
    let (fa, fm, fb) = (f(a), f(0.5 * (a + b)), f(b));
    step(f, a, b, fa, fm, fb, (b - a) / 6.0 * (fa + 4.0 * fm + fb), eps, 40)
}

#[test]
fn constant_opacity_gives_g_tau_over_kappa_for_every_relation() {
    let grid = grid();
    let kappa0 = 0.37;
    for r in Relation::ALL {
        let t = grid.ttau(r);
        for &(teff, log_g) in &[SUN, GIANT] {
            let tau_eff = t.tau_eff(teff, log_g).unwrap().value;
            for tau_b in [2.0 / 3.0, tau_eff, 1.0, 10.0, 100.0] {
                // By default P(0) = a T(0)^4/3: the photosphere's closed form, partials and all.
                let on = t.atmosphere().base(teff, log_g, tau_b, power_law(kappa0, 0.0, 0.0)).unwrap().value;
                let ph = t.photosphere(teff, log_g, tau_b, kappa0).unwrap().value;
                for (x, y) in [(on.lnp, ph.lnp), (on.dlnp_dlnteff, ph.dlnp_dlnteff), (on.dlnp_dlng, ph.dlnp_dlng), (on.dlnp_dlnkap, ph.dlnp_dlnkap), (on.lnt, ph.lnt)] {
                    assert!((x - y).abs() < 1e-10, "{}: tau {tau_b}: {on:?} vs the photosphere {ph:?}", r.name());
                }
                assert!(on.dlnp_dlnteff > 1e-7, "P(0) moves with Teff");
                let b = t.atmosphere().radiation_at_top(false).base(teff, log_g, tau_b, power_law(kappa0, 0.0, 0.0)).unwrap().value;
                let exact = 10f64.powf(log_g) * tau_b / kappa0;
                assert!((b.lnp.exp() / exact - 1.0).abs() < 1e-10, "{}: tau {tau_b}: P = {} vs {exact}", r.name(), b.lnp.exp());
                // Exact partials: P does not see Teff, and ~ g / kappa.
                assert!(b.dlnp_dlnteff.abs() < 1e-10 && (b.dlnp_dlng - 1.0).abs() < 1e-10 && (b.dlnp_dlnkap + 1.0).abs() < 1e-10, "{b:?}");
                // ln T is the relation's.
                let tt = t.t_of_tau(teff, log_g, tau_b).unwrap().value.t;
                assert!((b.lnt - tt.ln()).abs() < 1e-14, "{}: ln T {} vs {}", r.name(), b.lnt, tt.ln());
            }
        }
    }
}

#[test]
fn pressure_power_law_has_its_closed_form() {
    // kappa = k0 P^a: P^(1+a) = (1+a) g tau / k0.
    let grid = grid();
    for r in [Relation::Grid, Relation::Eddington, Relation::TrampedachSolar] {
        for a in [0.5, 1.0] {
            for tau_b in [0.1, 2.0 / 3.0, 5.0, 100.0f64] {
                let k0 = 1e-3;
                let (teff, log_g) = SUN;
                let b = grid.ttau(r).atmosphere().radiation_at_top(false).base(teff, log_g, tau_b, power_law(k0, a, 0.0)).unwrap().value;
                let g = 10f64.powf(log_g);
                let exact = ((1.0 + a) * g * tau_b / k0).ln() / (1.0 + a);
                assert!((b.lnp - exact).abs() < 1e-9, "a = {a}, tau {tau_b}: ln P {} vs {exact}", b.lnp);
                let k = 1.0 / (1.0 + a);
                assert!(b.dlnp_dlnteff.abs() < 1e-9 && (b.dlnp_dlng - k).abs() < 1e-9 && (b.dlnp_dlnkap + k).abs() < 1e-9, "{b:?}");
                // With P(0) = (a/4) Teff^4 q(0): P^c = P(0)^c + c g tau / k0, c = 1 + a.
                // The grid's q(0) moves with Teff and g: the closed form's partials are
                // those of the analytic relations (q(0) fixed).
                if r == Relation::Grid {
                    continue;
                }
                let c = 1.0 + a;
                let q0 = grid.ttau(r).hopf_q(teff, log_g, 1e-300).unwrap().value.q;
                let p0c = (0.25 * A_RAD * teff.powi(4) * q0).powf(c);
                let col = c * g * tau_b / k0;
                let exact = (p0c + col).ln() / c;
                let b = grid.ttau(r).atmosphere().base(teff, log_g, tau_b, power_law(k0, a, 0.0)).unwrap().value;
                let f = col / (p0c + col);
                assert!((b.lnp - exact).abs() < 1e-9, "P(0), a = {a}, tau {tau_b}: ln P {} vs {exact}", b.lnp);
                let near = |x: f64, y: f64| (x - y).abs() < 1e-8;
                assert!(near(b.dlnp_dlnteff, 4.0 * (1.0 - f)) && near(b.dlnp_dlng, f / c) && near(b.dlnp_dlnkap, -f / c), "P(0), {}, a = {a}, tau {tau_b}: {b:?} vs {} {} {}", r.name(), 4.0 * (1.0 - f), f / c, -f / c);
            }
        }
    }
}

#[test]
fn temperature_power_law_against_an_independent_quadrature() {
    // kappa = k0 T^b: P(tau) = (g/k0) integral_0^tau T(t)^-b dt. Above the
    // table (t < 1e-5) q is constant and the integral is closed; below it
    // adaptive Simpson in ln t, interval by interval of the tabulated depths.
    let grid = grid();
    let t = grid.ttau(Relation::Grid);
    let x = grid.log_tau().unwrap().to_vec();
    for &(teff, log_g) in &[SUN, GIANT, (6200.0, 4.2)] {
        let q0 = t.hopf_q(teff, log_g, 1e-9).unwrap().value.q;
        for b in [3.0, -4.0] {
            for tau_b in [2.0 / 3.0, 10.0f64] {
                let k0 = 1e-3 * 5000f64.powf(-b);
                // Above the table q = q0: integral_0^tau_top ((3/4)(t + q0))^(-b/4) Teff^-b dt,
                // a closed form.
                let (c, tau_top) = (1.0 - b / 4.0, 10f64.powf(x[0]));
                let top = teff.powf(-b) * 0.75f64.powf(-b / 4.0) * ((tau_top + q0).powf(c) - q0.powf(c)) / c;
                let tt = |s: f64| {
                    let tau = s.exp();
                    tau * t.t_of_tau(teff, log_g, tau).unwrap().value.t.powf(-b)
                };
                let mut edges: Vec<f64> = x.iter().map(|v| v * std::f64::consts::LN_10).filter(|&s| s < tau_b.ln()).collect();
                edges.push(tau_b.ln());
                let mut integral = top;
                for w in edges.windows(2) {
                    integral += simpson(&tt, w[0], w[1], 1e-15 * integral.abs().max(1e-300));
                }
                let exact = (10f64.powf(log_g) / k0 * integral).ln();
                let r = t.atmosphere().radiation_at_top(false).base(teff, log_g, tau_b, power_law(k0, 0.0, b)).unwrap().value;
                // P(0) adds to the column: P = P(0) + (g/k0) integral.
                let with = t.atmosphere().base(teff, log_g, tau_b, power_law(k0, 0.0, b)).unwrap().value;
                let p0 = 0.25 * A_RAD * teff.powi(4) * q0;
                assert!((with.lnp - (exact.exp() + p0).ln()).abs() < 1e-8, "b = {b}, with P(0): ln P {} vs {}", with.lnp, (exact.exp() + p0).ln());
                assert!((r.lnp - exact).abs() < 1e-8, "b = {b}, ({teff}, {log_g}), tau {tau_b}: ln P {} vs {exact}", r.lnp);
            }
        }
    }
}

type Kappa = fn(f64, f64) -> Result<Opacity, i64>;

/// The two opacities of the accuracy tests: the toy (gas pressure only,
/// here given the total P), and the H- law of an ideal gas with radiation
/// (the problem of the comparison with MESA), which needs P(0).
const OPACITIES: [(&str, Kappa); 2] = [("toy", toy), ("h_minus_rad", h_minus_rad)];

/// Points inside triangles of the grid (at a node or on an edge q(tau)
/// has a kink across the grid, and the partials are one side's): the Sun,
/// a giant, a K dwarf.
const POINTS: [(f64, f64); 3] = [(5700.0, 4.4), (4750.0, 2.5), (4400.0, 4.6)];

/// Richardson-extrapolated centred difference: (4 D(h/2) - D(h)) / 3, error O(h^4).
fn richardson(f: &dyn Fn(f64) -> f64, h: f64) -> f64 {
    let d = |h: f64| (f(h) - f(-h)) / (2.0 * h);
    (4.0 * d(h / 2.0) - d(h)) / 3.0
}

/// The partials at the default tolerance, with P(0) (the default) and
/// without, against Richardson-extrapolated differences of the library's own
/// ln P and ln T at tolerance 1e-13, for every relation: 1e-8.
#[test]
fn partials_match_richardson_differences_to_1e_8() {
    let grid = grid();
    let mut worst = 0.0f64;
    for r in Relation::ALL {
        let t = grid.ttau(r);
        for (name, kap) in OPACITIES {
            for prad in [true, false] {
                if name == "h_minus_rad" && !prad {
                    continue; // its P includes radiation: P(0) = 0 has no gas at the top
                }
                for &(teff, log_g) in &POINTS {
                    for tau_b in [2.0 / 3.0, 100.0f64] {
                        let at = |tol: f64, lt: f64, lg: f64, f: f64| {
                            let k = |lnp: f64, lnt: f64| kap(lnp, lnt).map(|o| Opacity { kappa: o.kappa * f, ..o });
                            t.atmosphere().radiation_at_top(prad).tolerance(tol).base(lt.exp(), lg / LN_10, tau_b, k).unwrap().value
                        };
                        let (lt, lg) = (teff.ln(), log_g * LN_10);
                        let b = at(trampedach::DEFAULT_TOLERANCE, lt, lg, 1.0);
                        let h = 2e-3;
                        for (what, exact, diff) in [
                            ("dlnp_dlnteff", b.dlnp_dlnteff, richardson(&|e| at(1e-13, lt + e, lg, 1.0).lnp, h)),
                            ("dlnp_dlng", b.dlnp_dlng, richardson(&|e| at(1e-13, lt, lg + e, 1.0).lnp, h)),
                            ("dlnp_dlnkap", b.dlnp_dlnkap, richardson(&|e| at(1e-13, lt, lg, e.exp()).lnp, h)),
                            ("dlnt_dlnteff", b.dlnt_dlnteff, richardson(&|e| at(1e-6, lt + e, lg, 1.0).lnt, h)),
                            ("dlnt_dlng", b.dlnt_dlng, richardson(&|e| at(1e-6, lt, lg + e, 1.0).lnt, h)),
                        ] {
                            let err = (exact - diff).abs();
                            worst = worst.max(err);
                            assert!(err < 1e-8, "{} {name} P(0) {prad} ({teff}, {log_g}) tau {tau_b}: {what} = {exact} vs Richardson {diff}", r.name());
                        }
                    }
                }
            }
        }
    }
    eprintln!("partials vs Richardson differences: worst {worst:.1e}");
}

/// An independent integrator: classical RK4 in s = ln tau for z = ln(P - P(0)),
/// P(0) = a T(0)^4/3 computed here from the relation's q at tau -> 0, from
/// tau = 1e-14 tau_base (a crude start whose error has decayed 1e14-fold by
/// the base), fixed steps of at most h, ending at every tabulated depth
/// (q is C1 there), then Richardson between h and h/2.
fn reference(t: &trampedach::Ttau, teff: f64, log_g: f64, tau_b: f64, prad: bool, kap: Kappa, breaks: &[f64]) -> f64 {
    let g = 10f64.powf(log_g);
    let p0 = if prad { 0.25 * A_RAD * teff.powi(4) * t.hopf_q(teff, log_g, 1e-300).unwrap().value.q } else { 0.0 };
    let lnt = |tau: f64| t.t_of_tau(teff, log_g, tau).unwrap().value.t.ln();
    let f = |s: f64, z: f64| {
        let o = kap((p0 + z.exp()).ln(), lnt(s.exp())).unwrap();
        s.exp() * g / (o.kappa * z.exp())
    };
    let tau0 = 1e-14 * tau_b;
    let run = |h: f64| {
        // The local power law kappa ~ Q^a at tau0, by fixed-point iteration.
        let mut z = (g * tau0 / 1e-4).ln();
        for _ in 0..60 {
            let o = kap((p0 + z.exp()).ln(), lnt(tau0)).unwrap();
            z = ((1.0 + o.dlnkap_dlnp * z.exp() / (p0 + z.exp())) * g * tau0 / o.kappa).ln();
        }
        let mut edges = vec![tau0.ln()];
        edges.extend(breaks.iter().copied().filter(|&b| b > tau0.ln() && b < tau_b.ln()));
        edges.push(tau_b.ln());
        for w in edges.windows(2) {
            let n = ((w[1] - w[0]) / h).ceil().max(1.0) as usize;
            let hh = (w[1] - w[0]) / n as f64;
            for i in 0..n {
                let s = w[0] + i as f64 * hh;
                let k1 = f(s, z);
                let k2 = f(s + hh / 2.0, z + hh / 2.0 * k1);
                let k3 = f(s + hh / 2.0, z + hh / 2.0 * k2);
                let k4 = f(s + hh, z + hh * k3);
                z += hh / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
            }
        }
        (p0 + z.exp()).ln()
    };
    let (coarse, fine) = (run(0.02), run(0.01));
    assert!((fine - coarse).abs() < 1e-9, "the reference itself: {:e} between steps 0.02 and 0.01", fine - coarse);
    fine + (fine - coarse) / 15.0
}

#[test]
fn ln_p_matches_an_independent_integrator_to_1e_8() {
    let grid = grid();
    let mut breaks: Vec<f64> = grid.log_tau().unwrap().iter().map(|x| x * LN_10).collect();
    breaks.push(-5.0 * LN_10); // the hold of the Ball fit
    breaks.sort_by(f64::total_cmp);
    let mut worst = 0.0f64;
    for r in Relation::ALL {
        let t = grid.ttau(r);
        for (name, kap) in OPACITIES {
            for prad in [true, false] {
                if name == "h_minus_rad" && !prad {
                    continue;
                }
                for &(teff, log_g) in &POINTS {
                    for tau_b in [2.0 / 3.0, 100.0] {
                        let b = t.atmosphere().radiation_at_top(prad).base(teff, log_g, tau_b, kap).unwrap().value;
                        let want = reference(&t, teff, log_g, tau_b, prad, kap, &breaks);
                        let err = (b.lnp - want).abs();
                        worst = worst.max(err);
                        assert!(err < 1e-8, "{} {name} P(0) {prad} ({teff}, {log_g}) tau {tau_b}: ln P {} vs the reference {want}", r.name(), b.lnp);
                    }
                }
            }
        }
    }
    eprintln!("ln P vs the RK4 reference at the default tolerance: worst {worst:.1e}");
}

#[test]
fn the_result_does_not_depend_on_where_the_integration_starts() {
    let grid = grid();
    for r in [Relation::Grid, Relation::Eddington] {
        let t = grid.ttau(r);
        for &(teff, log_g) in &[SUN, GIANT] {
            for tau_b in [2.0 / 3.0, 20.0] {
                let at = |factor: f64| t.atmosphere().tolerance(1e-13).start_factor(factor).base(teff, log_g, tau_b, toy).unwrap().value.lnp;
                let reference = at(trampedach::DEFAULT_START_FACTOR);
                for factor in [0.5, 0.1] {
                    let other = at(trampedach::DEFAULT_START_FACTOR * factor);
                    assert!((other - reference).abs() < 1e-9, "{} ({teff}, {log_g}), tau {tau_b}: start x{factor} moves ln P by {:e}", r.name(), other - reference);
                }
                // Ten times deeper than the default the start is inside the table, where q
                // (so T) already varies and the start's isothermal layer is no longer exact:
                // ln P moves by about 1e-5, so the default's independence above is no accident.
                let deeper = at(trampedach::DEFAULT_START_FACTOR * 10.0);
                assert!((deeper - reference).abs() < 1e-4, "start x10: {:e}", deeper - reference);
            }
        }
    }
}

#[test]
fn the_default_tolerance_gives_ln_p_to_1e_8() {
    let grid = grid();
    let mut worst = 0.0f64;
    let mut most = 0;
    for r in Relation::ALL {
        let t = grid.ttau(r);
        for &(teff, log_g) in &[SUN, GIANT, (6500.0, 4.3), (4300.0, 2.5), (4200.0, 4.7)] {
            for tau_b in [2.0 / 3.0, 1.0, 10.0, 100.0] {
                let fine = t.atmosphere().tolerance(1e-13).base(teff, log_g, tau_b, toy).unwrap().value;
                let b = t.atmosphere().base(teff, log_g, tau_b, toy).unwrap().value;
                let err = (b.lnp - fine.lnp).abs().max((b.dlnp_dlnteff - fine.dlnp_dlnteff).abs()).max((b.dlnp_dlng - fine.dlnp_dlng).abs());
                worst = worst.max(err);
                most = most.max(b.stats.evaluations);
                assert!(err < 1e-8, "{} ({teff}, {log_g}), tau {tau_b}: error {err:e}", r.name());
            }
        }
    }
    eprintln!("default tolerance: worst error in ln P and its partials {worst:.1e}, at most {most} opacity evaluations");
}

#[test]
fn a_toy_physical_atmosphere_has_photospheric_pressures() {
    let grid = grid();
    for r in [Relation::Grid, Relation::Eddington, Relation::KrishnaSwamy] {
        let t = grid.ttau(r);
        let sun = t.atmosphere().base(SUN.0, SUN.1, 2.0 / 3.0, toy).unwrap();
        let p = sun.value.lnp.exp();
        assert!(sun.is_inside() && (1e4..1e6).contains(&p), "{}: the Sun's photospheric P = {p:e}", r.name());
        let giant = t.atmosphere().base(GIANT.0, GIANT.1, 2.0 / 3.0, toy).unwrap();
        let pg = giant.value.lnp.exp();
        // g is 85 times smaller: the giant's photosphere is thinner.
        assert!(pg < p / 5.0 && pg > p / 1000.0, "{}: giant P = {pg:e}, Sun {p:e}", r.name());
        eprintln!(
            "{:16} Sun: P(2/3) = {p:.4e} dyn/cm2, T = {:.1} K, {} opacity calls; giant: P = {pg:.4e}, {} calls",
            r.name(),
            sun.value.lnt.exp(),
            sun.value.stats.evaluations,
            giant.value.stats.evaluations
        );
    }
}

#[test]
fn a_profile_is_the_base_at_every_depth() {
    let grid = grid();
    let t = grid.ttau(Relation::Grid);
    let tau: Vec<f64> = (0..40).map(|k| 10f64.powf(-4.0 + 0.15 * k as f64)).collect();
    let (mut lnp, mut lnt) = (vec![0.0; 40], vec![0.0; 40]);
    let (location, stats) = t.atmosphere().profile(SUN.0, SUN.1, &tau, &mut lnp, &mut lnt, toy).unwrap();
    assert_eq!(location, trampedach::Location::Inside);
    for k in 0..tau.len() {
        let b = t.atmosphere().start_factor(1e-6 * tau[0] / tau[k]).tolerance(1e-12).base(SUN.0, SUN.1, tau[k], toy).unwrap().value;
        assert!((lnp[k] - b.lnp).abs() < 1e-7, "depth {k} (tau {}): {} vs {}", tau[k], lnp[k], b.lnp);
        assert_eq!(lnt[k], b.lnt);
    }
    eprintln!("profile of 40 depths: {} opacity calls in {} steps", stats.evaluations, stats.steps);
    // Depths must ascend.
    let mut back = tau.clone();
    back.swap(3, 4);
    let e = t.atmosphere().profile(SUN.0, SUN.1, &back, &mut lnp, &mut lnt, toy).unwrap_err();
    assert!(matches!(e, Error::InvalidArgument { name: "tau", .. }), "{e:?}");
}

#[test]
fn every_error_of_the_atmosphere() {
    let grid = grid();
    let t = grid.ttau(Relation::Grid);
    let (teff, log_g) = SUN;
    // The callback's own error, with where it was called.
    let e = t.atmosphere().base(teff, log_g, 1.0, |lnp, _| if lnp > 5.0 { Err(7) } else { toy(lnp, 8.0) }).unwrap_err();
    assert_eq!(e.code(), -6);
    let m = e.to_string();
    assert!(matches!(e, Error::Opacity { ierr: 7, lnp, .. } if lnp > 5.0) && m.contains("ierr = 7") && m.contains("ln P = "), "{m}");
    for (bad, what) in [(f64::NAN, "NaN"), (-1.0, "-1"), (0.0, "0"), (f64::INFINITY, "inf")] {
        let e = t.atmosphere().base(teff, log_g, 1.0, |_, _| Ok(Opacity { kappa: bad, dlnkap_dlnp: 0.0, dlnkap_dlnt: 0.0 })).unwrap_err();
        assert_eq!(e.code(), -6, "kappa = {bad}");
        assert!(e.to_string().contains(&format!("kappa = {what}")), "{e}");
    }
    let e = t.atmosphere().base(teff, log_g, 1.0, |_, _| Ok(Opacity { kappa: 1.0, dlnkap_dlnp: f64::NAN, dlnkap_dlnt: 0.0 })).unwrap_err();
    assert!(e.code() == -6 && e.to_string().contains("dlnkap_dlnp = NaN"), "{e}");
    // Bad arguments.
    for tau_b in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        let e = t.atmosphere().base(teff, log_g, tau_b, toy).unwrap_err();
        assert!(matches!(e, Error::InvalidArgument { name: "tau_base", .. }), "{e:?}");
    }
    assert_eq!(t.atmosphere().base(f64::NAN, log_g, 1.0, toy).unwrap_err().code(), -1);
    assert_eq!(t.atmosphere().tolerance(0.0).base(teff, log_g, 1.0, toy).unwrap_err().code(), -1);
    // Outside the grid: values from the boundary, flagged.
    let out = t.atmosphere().base(9000.0, 4.0, 1.0, toy).unwrap();
    assert!(!out.is_inside() && out.value.lnp.is_finite() && out.value.dlnp_dlng.is_finite());
    // No q(tau) table with the grid relation; the analytic ones need none.
    let table1 = Grid::table1();
    assert_eq!(table1.ttau(Relation::Grid).atmosphere().base(teff, log_g, 1.0, toy).unwrap_err().code(), -2);
    assert!(table1.ttau(Relation::Eddington).atmosphere().base(teff, log_g, 1.0, toy).is_ok());
    // An integration that cannot reach the base: too few steps.
    let e = t.atmosphere().max_steps(2).base(teff, log_g, 100.0, toy).unwrap_err();
    assert_eq!(e.code(), -3);
    assert!(matches!(e, Error::Integration { tau_reached, .. } if tau_reached < 100.0) && e.to_string().contains("stopped at tau = "), "{e}");
    // An opacity that grows faster than P: no atmosphere from P = 0.
    let e = t.atmosphere().base(teff, log_g, 1.0, power_law(1e-3, -1.5, 0.0)).unwrap_err();
    assert_eq!(e.code(), -3, "{e}");
    // The start's failure names the depth asked for, not the start's own.
    assert!(matches!(e, Error::Integration { tau_target, .. } if tau_target == 1.0) && e.to_string().contains("before tau_base = 1:"), "{e}");
    let mut lnp = [0.0; 2];
    let mut lnt = [0.0; 2];
    let e = t.atmosphere().profile(teff, log_g, &[0.1, 3.0], &mut lnp, &mut lnt, power_law(1e-3, -1.5, 0.0)).unwrap_err();
    assert!(matches!(e, Error::Integration { tau_target, .. } if tau_target == 3.0), "{e}");
}


/// The start's first guess is P(0) plus the column of kappa = 1, and a guess
/// the opacity routine refuses is moved up: a low-gravity star with an
/// equation of state with radiation (which sees no gas below P(0) plus a
/// little) starts, and an opacity routine that refuses its first call gives
/// the same atmosphere.
#[test]
fn the_start_survives_an_opacity_routine_that_refuses_its_first_guess() {
    let grid = grid();
    for r in [Relation::ValC, Relation::KrishnaSwamy, Relation::Eddington] {
        for &(teff, log_g) in &[(5000.0, 1.0), (4000.0, 0.0), (6000.0, 1.5)] {
            let b = grid.ttau(r).atmosphere().base(teff, log_g, 2.0 / 3.0, h_minus_rad).unwrap().value;
            assert!(b.lnp.is_finite(), "{} ({teff}, {log_g})", r.name());
            // The toy opacity, refusing its first call.
            let calls = std::cell::Cell::new(0);
            let picky = |lnp: f64, lnt: f64| {
                calls.set(calls.get() + 1);
                if calls.get() == 1 { Err(3) } else { toy(lnp, lnt) }
            };
            let want = grid.ttau(r).atmosphere().base(teff, log_g, 2.0 / 3.0, toy).unwrap().value.lnp;
            let got = grid.ttau(r).atmosphere().base(teff, log_g, 2.0 / 3.0, picky).unwrap().value.lnp;
            assert!((got - want).abs() < 1e-9, "{} ({teff}, {log_g}): {got} vs {want}", r.name());
        }
    }
}

/// The simple photosphere against its closed form for the analytic
/// relations, q(0) and q(tau) written out here: P = tau g/kappa +
/// (a/4) Teff^4 q(0), T^4 = 3/4 Teff^4 (tau + q(tau)), and the partials of
/// those formulas.
#[test]
fn the_photosphere_has_its_closed_form() {
    let grid = grid();
    type Q = fn(f64) -> f64;
    let cases: [(Relation, Q); 3] = [
        (Relation::Eddington, |_| 2.0 / 3.0),
        (Relation::ValC, |t| 1.0361 - 0.3134 * (-2.44799995 * t).exp() - 0.29589999 * (-30.0 * t).exp()),
        (Relation::KrishnaSwamy, |t| 1.39 - 0.815 * (-2.54 * t).exp() - 0.025 * (-30.0 * t).exp()),
    ];
    for (r, q) in cases {
        for &(teff, log_g) in &[SUN, GIANT, (6500.0, 4.0)] {
            for (tau, kappa) in [(2.0 / 3.0, 0.3), (0.1, 1e-3), (5.0, 2.0)] {
                let b = grid.ttau(r).photosphere(teff, log_g, tau, kappa).unwrap();
                assert!(b.is_inside());
                let b = b.value;
                let (p0, pr) = (tau * 10f64.powf(log_g) / kappa, 0.25 * A_RAD * teff.powi(4) * q(0.0));
                let p = p0 + pr;
                let t = (0.75 * teff.powi(4) * (tau + q(tau))).powf(0.25);
                assert!((b.lnp - p.ln()).abs() < 1e-14 && (b.lnt - t.ln()).abs() < 1e-14, "{}: {b:?}", r.name());
                let close = |x: f64, y: f64| (x - y).abs() < 1e-14;
                assert!(close(b.dlnp_dlnteff, 4.0 * pr / p) && close(b.dlnp_dlng, p0 / p) && close(b.dlnp_dlnkap, -p0 / p), "{}: {b:?}", r.name());
                assert!(close(b.dlnt_dlnteff, 1.0) && b.dlnt_dlng == 0.0 && b.stats == trampedach::Stats::default(), "{b:?}");
            }
        }
    }
}

/// On the grid relation the partials include how q moves with Teff and g:
/// against centred differences of the photosphere itself, inside a
/// triangle (where q is linear in log10 Teff and log g at fixed tau).
#[test]
fn the_photospheres_partials_match_finite_differences() {
    let grids = [grid(), Grid::embedded()];
    for grid in &grids {
        let t = grid.ttau(Relation::Grid);
        for &(teff, log_g) in &[(5777.0, 4.41), (4620.0, 2.71), (6280.0, 3.92)] {
            for (tau, kappa) in [(0.52, 0.4), (1e-3, 1e-3), (3.0, 5.0)] {
                let b = t.photosphere(teff, log_g, tau, kappa).unwrap().value;
                let h = 1e-6;
                let d = |f: &dyn Fn(f64) -> trampedach::AtmosphereBase| {
                    let (up, down) = (f(h), f(-h));
                    ((up.lnp - down.lnp) / (2.0 * h), (up.lnt - down.lnt) / (2.0 * h))
                };
                let (dp_te, dt_te) = d(&|e| t.photosphere(teff * e.exp(), log_g, tau, kappa).unwrap().value);
                let (dp_g, dt_g) = d(&|e| t.photosphere(teff, log_g + e / std::f64::consts::LN_10, tau, kappa).unwrap().value);
                let (dp_k, _) = d(&|e| t.photosphere(teff, log_g, tau, kappa * e.exp()).unwrap().value);
                let near = |x: f64, y: f64| (x - y).abs() < 1e-7 * (1.0 + y.abs());
                assert!(near(b.dlnp_dlnteff, dp_te) && near(b.dlnt_dlnteff, dt_te), "{}: {b:?} vs {dp_te} {dt_te}", grid.source());
                assert!(near(b.dlnp_dlng, dp_g) && near(b.dlnt_dlng, dt_g), "{b:?} vs {dp_g} {dt_g}");
                assert!(near(b.dlnp_dlnkap, dp_k), "{b:?} vs {dp_k}");
                assert!(b.dlnt_dlng != 0.0, "q moves with g on the grid");
            }
        }
    }
}

#[test]
fn the_photospheres_errors() {
    let grid = grid();
    let t = grid.ttau(Relation::Grid);
    for (tau, kappa, name) in [(0.0, 0.3, "tau"), (-1.0, 0.3, "tau"), (f64::NAN, 0.3, "tau"), (0.5, 0.0, "kappa"), (0.5, -1.0, "kappa"), (0.5, f64::NAN, "kappa"), (0.5, f64::INFINITY, "kappa")] {
        let e = t.photosphere(5774.0, 4.438, tau, kappa).unwrap_err();
        assert!(matches!(e, Error::InvalidArgument { name: n, .. } if n == name), "{e:?}");
    }
    assert_eq!(t.photosphere(f64::NAN, 4.438, 0.5, 0.3).unwrap_err().code(), -1);
    let out = t.photosphere(9000.0, 4.0, 0.5, 0.3).unwrap();
    assert!(!out.is_inside() && out.value.lnp.is_finite());
    assert_eq!(Grid::table1().ttau(Relation::Grid).photosphere(5774.0, 4.438, 0.5, 0.3).unwrap_err().code(), -2);
}

/// An equation of state with radiation sees no gas below P = a T^4/3, and
/// an opacity routine behind it refuses such a state. The trial states of a
/// long step high up may fall there although no accepted state does: the
/// step is then tried shorter, and the atmosphere reaches even a TAUB far
/// above the photosphere, for every relation, dwarfs and giants alike.
#[test]
fn a_refused_trial_state_shortens_the_step_instead_of_failing() {
    let grid = grid();
    for r in [Relation::Grid, Relation::ValC, Relation::Eddington] {
        for &(teff, log_g) in &[(5772.0, 4.438), (4700.0, 2.5), (6400.0, 4.3), (4500.0, 4.6)] {
            for tau_b in [1e-7, 1e-6, 1e-5, 1e-4, 2.0 / 3.0] {
                let b = grid.ttau(r).atmosphere().base(teff, log_g, tau_b, h_minus_rad);
                assert!(b.is_ok(), "{} ({teff}, {log_g}) at {tau_b}: {:?}", r.name(), b.err());
            }
            // Refusals in the integration, after the start (which has its
            // own retries): the same atmosphere, to the tolerance.
            let want = grid.ttau(r).atmosphere().base(teff, log_g, 1.0, toy).unwrap().value;
            let calls = std::cell::Cell::new(0);
            let picky = |lnp: f64, lnt: f64| {
                calls.set(calls.get() + 1);
                if [60, 61, 62, 95, 140].contains(&calls.get()) { Err(5) } else { toy(lnp, lnt) }
            };
            let got = grid.ttau(r).atmosphere().base(teff, log_g, 1.0, picky).unwrap().value;
            assert!(calls.get() > 140, "{} ({teff}, {log_g}): {} calls", r.name(), calls.get());
            assert!((got.lnp - want.lnp).abs() < 1e-8 && (got.dlnp_dlnteff - want.dlnp_dlnteff).abs() < 1e-7, "{} ({teff}, {log_g})", r.name());
        }
    }
    // A routine that refuses everywhere below some depth: its own error, at last.
    let t = grid.ttau(Relation::Grid);
    let e = t.atmosphere().base(5772.0, 4.438, 1.0, |lnp, lnt| if lnt > 8.55 { Err(9) } else { toy(lnp, lnt) }).unwrap_err();
    assert!(matches!(e, Error::Opacity { ierr: 9, .. }), "{e}");
}

/// The start's two Newton iterations (module docs of src/atmosphere.rs)
/// against an opacity routine that refuses the first node of the layer's
/// quadrature (as an equation of state with radiation refuses a node with
/// no gas), and against an opacity with a jump (a table's edge) just where
/// the first iteration's root would be, about which an undamped Newton's
/// method cycles: the atmosphere still starts, to the atmosphere of the
/// same opacity without those traps.
#[test]
fn the_start_survives_a_refused_node_and_a_jump_in_kappa() {
    let grid = grid();
    for &(teff, log_g) in &[(5772.0, 4.438), (4700.0, 2.5), (6400.0, 4.3)] {
        let t = grid.ttau(Relation::Eddington).atmosphere();
        let want = t.base(teff, log_g, 1e-5, toy).unwrap().value.lnp;
        // The first call with another ln T than the first call's: the first
        // node of the quadrature (the first iteration calls at one ln T).
        let first_lnt = std::cell::Cell::new(f64::NAN);
        let refused = std::cell::Cell::new(false);
        let picky = |lnp: f64, lnt: f64| {
            if first_lnt.get().is_nan() {
                first_lnt.set(lnt);
            }
            if lnt != first_lnt.get() && !refused.get() {
                refused.set(true);
                return Err(1);
            }
            toy(lnp, lnt)
        };
        let got = t.base(teff, log_g, 1e-5, picky).unwrap().value.lnp;
        // The start converged all the same (its ln Q to 1e-12): the same ln P.
        assert!(refused.get() && (got - want).abs() < 1e-11, "({teff}, {log_g}): {got} vs {want}");
    }
    // kappa constant, 2 % higher above P_c: with P_c at the first
    // iteration's root, that iteration has no root and cycles about P_c.
    let (teff, log_g, tau_b): (f64, f64, f64) = (5772.0, 4.438, 1e-5);
    let t = grid.ttau(Relation::Eddington).atmosphere();
    let tau0 = 1e-5 * tau_b;
    let p0 = A_RAD * teff.powi(4) / 4.0 * (2.0 / 3.0);
    let p_c = p0 + 10f64.powf(log_g) * tau0 / 1e-3;
    let jump = move |lnp: f64, _: f64| Ok::<_, i64>(Opacity { kappa: if lnp.exp() < p_c { 1e-3 } else { 1.02e-3 }, dlnkap_dlnp: 0.0, dlnkap_dlnt: 0.0 });
    let b = t.base(teff, log_g, tau_b, jump);
    assert!(b.is_ok(), "{:?}", b.err());
    // Below the jump's column the pressure is that of kappa = 1e-3 and 1.02e-3 in turn: P - P0 = g (tau_c / 1e-3 + (tau - tau_c) / 1.02e-3).
    let g = 10f64.powf(log_g);
    let tau_c = (p_c - p0) * 1e-3 / g;
    let exact = p0 + g * (tau_c / 1e-3 + (tau_b - tau_c) / 1.02e-3);
    let lnp = b.unwrap().value.lnp;
    assert!((lnp - exact.ln()).abs() < 1e-6, "{lnp} vs {}", exact.ln());
}

/// On a smooth opacity the start's iterations converge in a few Newton
/// steps (the bracketed second one takes no bisection): at TOL = 1e-4 the
/// whole boundary, start and integration, takes about 90 calls of the
/// opacity for these stars, the count `make bench-atm-table` reports.
#[test]
fn the_start_takes_a_few_calls_on_a_smooth_opacity() {
    let grid = grid();
    for &(teff, log_g) in &[(5772.0, 4.438), (4400.0, 4.6), (4800.0, 2.5)] {
        let b = grid.ttau(Relation::Grid).atmosphere().tolerance(1e-4).base(teff, log_g, 2.0 / 3.0, h_minus_rad).unwrap().value;
        assert!(b.stats.evaluations < 120, "({teff}, {log_g}): {} calls", b.stats.evaluations);
    }
}
