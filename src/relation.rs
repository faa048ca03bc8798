//! The T(tau) relations a stellar code may choose, in the form q(tau): the
//! simulation grid, the solar simulation at every (Teff, log g), and the
//! classic analytic ones (docs/method.md gives their sources).

use std::f64::consts::{LN_10, PI};
use std::sync::Arc;

use crate::error::Error;
use crate::hopf::{Hopf, Hopf2, per_tau};

/// A T(tau) relation, written as its Hopf function q(tau).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Relation {
    /// q interpolated in the triangulated grid of simulations (needs the data file).
    Grid,
    /// The solar simulation's q (simulation 30) at every (Teff, log g): the
    /// paper's "scaled solar" relation (needs the data file).
    GridSolar,
    /// Ball (2021, RNAAS 5, 7) fit to the solar simulation, full form.
    TrampedachSolar,
    /// Grey (Eddington): q = 2/3.
    Eddington,
    /// Krishna Swamy (1966, ApJ 145, 174).
    KrishnaSwamy,
    /// VAL-C (Vernazza, Avrett & Loeser 1981), as fitted in MESA (`solar_Hopf`).
    ValC,
}

impl Relation {
    /// Every relation, in the order of the documentation.
    pub const ALL: [Relation; 6] = [
        Relation::Grid,
        Relation::GridSolar,
        Relation::TrampedachSolar,
        Relation::Eddington,
        Relation::KrishnaSwamy,
        Relation::ValC,
    ];

    /// The names `TRAMPEDACH_TTAU` and `TTAU_SET_RELATION` take, in the
    /// order of [`Relation::ALL`].
    pub const NAMES: [&'static str; 6] = ["grid", "grid_solar", "trampedach_solar", "eddington", "krishna_swamy", "val_c"];

    /// The name used by `TRAMPEDACH_TTAU` and `TTAU_SET_RELATION`.
    pub fn name(self) -> &'static str {
        Relation::NAMES[self as usize]
    }

    /// The relation of a name, case-insensitive, surrounding blanks ignored.
    pub fn from_name(name: &str) -> Result<Relation, Error> {
        let wanted = name.trim();
        Relation::ALL
            .into_iter()
            .find(|r| r.name().eq_ignore_ascii_case(wanted))
            .ok_or_else(|| Error::UnknownName { what: "T(tau) relation", name: Arc::from(wanted), valid: &Relation::NAMES })
    }

    /// True for the relations that need the grid's Hopf-function table.
    pub fn needs_table(self) -> bool {
        matches!(self.kind(), Kind::Table(_))
    }

    /// Where the relation's q comes from.
    pub(crate) fn kind(self) -> Kind {
        match self {
            Relation::Grid => Kind::Table(Table::Grid),
            Relation::GridSolar => Kind::Table(Table::SolarSimulation),
            Relation::TrampedachSolar => Kind::Analytic(Analytic::BallSolar),
            Relation::Eddington => Kind::Analytic(Analytic::Eddington),
            Relation::KrishnaSwamy => Kind::Analytic(Analytic::TwoExp(KRISHNA_SWAMY)),
            Relation::ValC => Kind::Analytic(Analytic::TwoExp(VAL_C)),
        }
    }
}

/// The two kinds of relation: interpolated in the grid's table, or a closed form.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Kind {
    Table(Table),
    Analytic(Analytic),
}

/// Which simulations of the table give q.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Table {
    /// Interpolated at (Teff, log g).
    Grid,
    /// The solar simulation at every (Teff, log g).
    SolarSimulation,
}

/// A relation with q(tau) in closed form, the same for every (Teff, log g).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Analytic {
    /// q = 2/3.
    Eddington,
    /// q = a - b exp(-k tau) - c exp(-m tau).
    TwoExp(TwoExp),
    /// Ball (2021) full form.
    BallSolar,
}

/// q = a - b exp(-k tau) - c exp(-m tau).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct TwoExp {
    a: f64,
    b: f64,
    k: f64,
    c: f64,
    m: f64,
}

/// Krishna Swamy (1966, ApJ 145, 174).
const KRISHNA_SWAMY: TwoExp = TwoExp { a: 1.39, b: 0.815, k: 2.54, c: 0.025, m: 30.0 };

/// VAL-C (Vernazza, Avrett & Loeser 1981) as fitted in MESA (`solar_Hopf`)
/// and ASTEC's default: these exact decimals, so that runs reproduce theirs.
const VAL_C: TwoExp = TwoExp { a: 1.0361, b: 0.3134, k: 2.44799995, c: 0.29589999, m: 30.0 };

impl TwoExp {
    fn at(&self, tau: f64) -> Hopf2 {
        let (e1, e2) = ((-self.k * tau).exp(), (-self.m * tau).exp());
        let (b1, c2) = (self.b * e1, self.c * e2);
        Hopf2 {
            q: self.a - b1 - c2,
            dq_dtau: self.k * b1 + self.m * c2,
            d2q_dtau2: -(self.k * self.k * b1 + self.m * self.m * c2),
        }
    }
}

impl Analytic {
    /// q and dq/dtau at tau > 0.
    #[inline]
    pub(crate) fn hopf(self, tau: f64) -> Hopf {
        match self {
            Analytic::Eddington => Hopf { q: 2.0 / 3.0, dq_dtau: 0.0 },
            Analytic::TwoExp(f) => f.at(tau).first(),
            Analytic::BallSolar => {
                let x = crate::fastlog::log10(tau);
                if x < BALL_X_MIN { Hopf { q: ball_q(BALL_X_MIN), dq_dtau: 0.0 } } else { Hopf { q: ball_q(x), dq_dtau: ball_dq_dx(x) * per_tau(tau) } }
            }
        }
    }

    /// q and its first two derivatives at tau > 0.
    pub(crate) fn hopf2(self, tau: f64) -> Hopf2 {
        match self {
            Analytic::Eddington => Hopf2 { q: 2.0 / 3.0, dq_dtau: 0.0, d2q_dtau2: 0.0 },
            Analytic::TwoExp(f) => f.at(tau),
            Analytic::BallSolar => {
                let x = crate::fastlog::log10(tau);
                if x < BALL_X_MIN {
                    Hopf2 { q: ball_q(BALL_X_MIN), dq_dtau: 0.0, d2q_dtau2: 0.0 }
                } else {
                    Hopf2::from_log10(tau, ball_q(x), ball_dq_dx(x), ball_d2q_dx2(x))
                }
            }
        }
    }

    /// ln tau where dq/dtau jumps, if anywhere: the Ball fit is held below
    /// log10 tau = -5.
    pub(crate) fn kink(self) -> Option<f64> {
        match self {
            Analytic::BallSolar => Some(BALL_X_MIN * LN_10),
            Analytic::Eddington | Analytic::TwoExp(_) => None,
        }
    }

    /// The first ln tau > s at which an integrator should end a step: the
    /// hold of the Ball fit, and its knee at log10 tau = b, where q turns
    /// flat within a few w = 0.05 dex (an error estimate straddling it can
    /// be too small): its centre and two widths either side.
    pub(crate) fn next_break(self, s: f64) -> f64 {
        match self {
            Analytic::BallSolar => [BALL_X_MIN, B - 2.0 * W, B, B + 2.0 * W]
                .into_iter()
                .map(|x| x * LN_10)
                .find(|&b| b > s)
                .unwrap_or(f64::INFINITY),
            Analytic::Eddington | Analytic::TwoExp(_) => f64::INFINITY,
        }
    }

    /// q(tau -> 0) and q(tau -> infinity).
    pub(crate) fn limits(self) -> (f64, f64) {
        match self {
            Analytic::Eddington => (2.0 / 3.0, 2.0 / 3.0),
            Analytic::TwoExp(f) => (f.a - f.b - f.c, f.a),
            Analytic::BallSolar => (ball_q(BALL_X_MIN), ball_q(300.0)),
        }
    }
}

// Ball (2021) coefficients of the fit to the solar simulation.
const C0: f64 = 0.6887302005929656;
const C1: f64 = 0.0668697860833449;
const A: f64 = 0.926212649769125;
const V: f64 = 0.7657856893402466;
const B: f64 = 0.1148742902769433;
const W: f64 = 0.0514999047169869;

/// Above log10 tau = -5 (the top of the simulations) the fit's linear term
/// would take q below zero by log10 tau ~ -10: q is held there instead, as
/// for the grid beyond its table.
pub(crate) const BALL_X_MIN: f64 = -5.0;

/// dq/dx of the fit, x = log10 tau (Ball 2021).
pub(crate) fn ball_dq_dx(x: f64) -> f64 {
    // (c1 + e^((x-a)/v)) / (1 + e^((x-b)/w)), arranged not to overflow.
    let s = (x - B) / W;
    if s > 0.0 {
        let e = (-s).exp();
        (C1 * e + ((x - A) / V - s).exp()) / (1.0 + e)
    } else {
        (C1 + ((x - A) / V).exp()) / (1.0 + s.exp())
    }
}

/// d2q/dx2 of the fit: the derivative of Ball's dq/dx = N/D, with
/// N = c1 + e^((x-a)/v) and D = 1 + e^((x-b)/w):
/// (e^((x-a)/v)/v) / D - N e^((x-b)/w) / (w D^2), arranged not to overflow.
pub(crate) fn ball_d2q_dx2(x: f64) -> f64 {
    let s = (x - B) / W;
    let p = (x - A) / V;
    if s > 0.0 {
        // Divided through by e^s, so that nothing overflows deep down.
        let e = (-s).exp();
        let ep = (p - s).exp();
        ep / (V * (1.0 + e)) - (C1 * e + ep) / (W * (1.0 + e) * (1.0 + e))
    } else {
        let (ea, eb) = (p.exp(), s.exp());
        let d = 1.0 + eb;
        ea / (V * d) - (C1 + ea) * eb / (W * d * d)
    }
}

/// The full form of the fit, valid at every depth:
/// q = c0 + c1 (x - w ln(e^(b/w) + e^(x/w))) + v e^((x-a)/v) 2F1(1, w/v; 1 + w/v; -e^((x-b)/w)).
pub(crate) fn ball_q(x: f64) -> f64 {
    let s = (x - B) / W; // ln z
    // w ln(e^(b/w) + e^(x/w)) = max(x, b) + w ln(1 + e^(-|x - b|/w))
    let softplus = x.max(B) + W * (-s.abs()).exp().ln_1p();
    C0 + C1 * (x - softplus) + V * exp_times_2f1((x - A) / V, s)
}

/// The short form, valid only for x < 0.0741 (as MESA uses it).
#[cfg(test)]
fn ball_q_short(x: f64) -> f64 {
    C0 + C1 * (x - B) + V * ((x - A) / V).exp()
}

/// e^p * 2F1(1, c; 1 + c; -z) with c = w/v and z = e^s, without overflow
/// for large s (deep in the star, where the product tends to a constant).
fn exp_times_2f1(p: f64, s: f64) -> f64 {
    let c = W / V;
    if s <= 2f64.ln() {
        p.exp() * hyp2f1_1c(c, s.exp())
    } else {
        // 2F1(1,c;1+c;-z) = c pi / sin(pi c) z^-c - c / ((1-c)(1+z)) S(1-c, 1/(1+z)),
        // and e^p z^-c = e^(p - c s); e^p / (1+z) = e^(p - ln(1+z)).
        let ln_1pz = s + (-s).exp().ln_1p();
        let first = c * PI / (PI * c).sin() * (p - c * s).exp();
        let second = c / (1.0 - c) * (p - ln_1pz).exp() * pfaff_series(1.0 - c, (-ln_1pz).exp());
        first - second
    }
}

/// Gauss's 2F1(1, c; 1 + c; -z) for z >= 0 and 0 < c < 1.
///
/// z <= 2: the Pfaff transformation (1 + z)^-1 2F1(1, 1; 1 + c; z/(1+z)),
/// a series of positive terms in y = z/(1+z) <= 2/3. z > 2: the transformation
/// to 1/z, 2F1 = c pi / sin(pi c) z^-c - c/((1-c)(1+z)) 2F1(1, 1; 2 - c; 1/(1+z)).
///
/// # Panics
/// If c is not in (0, 1) or z is negative or NaN.
pub fn hyp2f1_1c(c: f64, z: f64) -> f64 {
    assert!(c > 0.0 && c < 1.0 && z >= 0.0, "hyp2f1_1c: 0 < c < 1 and z >= 0");
    if z <= 2.0 {
        pfaff_series(c, z / (1.0 + z)) / (1.0 + z)
    } else {
        c * PI / (PI * c).sin() * z.powf(-c) - c / ((1.0 - c) * (1.0 + z)) * pfaff_series(1.0 - c, 1.0 / (1.0 + z))
    }
}

/// 2F1(1, 1; 1 + c; y) = sum n! / (1+c)_n y^n for 0 <= y <= 2/3.
fn pfaff_series(c: f64, y: f64) -> f64 {
    let (mut term, mut sum) = (1.0, 1.0);
    for n in 0..400 {
        term *= (n as f64 + 1.0) / (n as f64 + 1.0 + c) * y;
        sum += term;
        if term < 1e-17 * sum {
            break;
        }
    }
    sum
}

#[cfg(test)]
mod tests {
    use super::*;

    /// 2F1(1, c; 1 + c; -z) = c * integral_0^1 t^(c-1) / (1 + z t) dt
    ///                      = integral_0^1 ds / (1 + z s^(1/c)),
    /// by composite Simpson on many points: slow, independent, accurate.
    fn by_quadrature(c: f64, z: f64) -> f64 {
        let n = 200_000;
        let h = 1.0 / n as f64;
        let f = |s: f64| 1.0 / (1.0 + z * s.powf(1.0 / c));
        let mut sum = f(0.0) + f(1.0);
        for k in 1..n {
            sum += f(k as f64 * h) * if k % 2 == 1 { 4.0 } else { 2.0 };
        }
        sum * h / 3.0
    }

    #[test]
    fn hypergeometric_function_against_quadrature_and_known_values() {
        let c = W / V;
        for z in [0.0, 1e-8, 0.1, 0.5, 0.99, 1.0, 1.01, 1.9, 2.0, 2.01, 5.0, 30.0, 1e3, 1e6] {
            let f = hyp2f1_1c(c, z);
            let q = by_quadrature(c, z);
            assert!((f - q).abs() < 1e-9 * q, "z = {z}: {f} vs quadrature {q}");
        }
        assert_eq!(hyp2f1_1c(c, 0.0), 1.0);
        // c = 1/2: 2F1(1, 1/2; 3/2; -z) = atan(sqrt z) / sqrt z.
        for z in [0.3f64, 1.0, 2.0, 3.0, 100.0, 1e10] {
            let exact = z.sqrt().atan() / z.sqrt();
            assert!((hyp2f1_1c(0.5, z) - exact).abs() < 2e-15 * exact, "c = 1/2, z = {z}");
        }
        // Continuous where the two methods meet.
        let (below, above) = (hyp2f1_1c(c, 2.0), hyp2f1_1c(c, 2f64.next_up()));
        assert!((below - above).abs() < 1e-15, "{below} vs {above}");
    }

    #[test]
    fn ball_full_form_equals_short_form_where_they_coincide() {
        for k in 0..=300 {
            let x = -5.0 + 3.0 * k as f64 / 300.0; // -5 .. -2
            let (full, short) = (ball_q(x), ball_q_short(x));
            assert!((full - short).abs() < 1e-15, "x = {x}: {full} vs {short}");
        }
    }

    #[test]
    fn ball_full_form_has_the_published_derivative_and_a_deep_limit() {
        // d/dx of the full form (centred difference) is Ball's dq/dx.
        for k in 0..=400 {
            let x = -5.0 + 25.0 * k as f64 / 400.0;
            let h = 1e-5;
            let fd = (ball_q(x + h) - ball_q(x - h)) / (2.0 * h);
            let d = ball_dq_dx(x);
            assert!((fd - d).abs() < 1e-8 * (1.0 + d.abs()), "x = {x}: {d} vs {fd}");
        }
        // Deep in the star q tends to a constant, about 0.956 (docs/method.md).
        let deep = ball_q(300.0);
        assert!((deep - 0.956).abs() < 0.001, "q(deep) = {deep}");
        assert!((ball_q(50.0) - deep).abs() < 1e-12 && ball_dq_dx(300.0) == 0.0);
        assert!(ball_q(1e6).is_finite() && ball_dq_dx(1e6).is_finite());
    }

    #[test]
    fn ball_second_derivative_is_the_derivative_of_the_first() {
        for k in 0..=500 {
            let x = -5.0 + 25.0 * k as f64 / 500.0;
            let h = 1e-5;
            let fd = (ball_dq_dx(x + h) - ball_dq_dx(x - h)) / (2.0 * h);
            let d2 = ball_d2q_dx2(x);
            assert!((fd - d2).abs() < 1e-7 * (1.0 + d2.abs()), "x = {x}: {d2} vs {fd}");
        }
        assert!(ball_d2q_dx2(1e6) == 0.0 && ball_d2q_dx2(-300.0).is_finite());
    }

    #[test]
    fn names_are_case_insensitive_and_unknown_names_list_the_valid_ones() {
        for r in Relation::ALL {
            assert_eq!(Relation::from_name(&r.name().to_uppercase()), Ok(r));
            assert_eq!(Relation::from_name(&format!("  {}  ", r.name())), Ok(r));
        }
        let e = Relation::from_name("milne").unwrap_err();
        assert_eq!(e.code(), -1);
        let m = e.to_string();
        for r in Relation::ALL {
            assert!(m.contains(r.name()), "{m}");
        }
    }
}
