//! The outer boundary condition: hydrostatic equilibrium through the
//! atmosphere on the optical-depth scale, dP/dtau = g / kappa(P, T(tau)),
//! integrated from tau -> 0 down to tau_base with the T(tau) relation and the
//! caller's opacity, with the partial derivatives a Newton (Henyey) solver
//! needs from the sensitivity equations integrated alongside.
//!
//! P starts from P(0) at tau -> 0: by default a T(0)^4/3 = (a/4) Teff^4
//! q(0), the radiation pressure an equation of state with P_rad = a T^4/3
//! gives the relation's own T(0), so that the gas pressure goes to zero at
//! the top (a convention: [`Atmosphere::radiation_at_top`]; MESA's `T_tau`
//! and hydro_Ttau put other values there, docs/atmosphere.md). The state is y = ln Q, Q = P - P(0)
//! the weight of the column above; in s = ln tau the equation is dy/ds = F
//! = tau g / (kappa Q), kappa at P = P(0) + Q. For a parameter theta of the
//! problem (ln Teff, ln g, or ln f with kappa multiplied everywhere by a
//! constant f) the sensitivity S = dy/dtheta obeys
//!
//!   dS/ds = dF/dy S + dF/dtheta,   dF/dy = -F (1 + a (1 - r)),
//!
//! a = dln kappa/dln P, r = P(0)/P, with dF/dln Teff = -F (b dln T/dln
//! Teff plus a r dln P(0)/dln Teff), dF/dln g = F (1 - b dln T/dln g - a r
//! dln P(0)/dln g), dF/dln f = -F, b = dln kappa/dln T, and dln T/d(ln
//! Teff, ln g) at fixed tau from the relation (including how q(tau) moves
//! across the grid). At the base ln P = ln(P(0) + Q) and dln P = (1 - r) S
//! plus r dln P(0).
//!
//! The start is at tau0 = min(1e-5 tau_base, 1e-5, tau_top) (by default;
//! [`Atmosphere::start_factor`] sets the 1e-5), tau_top the depth above
//! which q is constant (the top of a table, the hold of the Ball fit) or
//! linear in tau (1 for the exponential fits). Above tau0 the temperature
//! changes little, and hydrostatic equilibrium integrates to
//! integral_0^Q kappa(P(0) + Q', T(tau(Q'))) dQ' = g tau0: an 8-point
//! Gauss-Laguerre quadrature in ln Q (exact when kappa is a power law in Q,
//! each node at the depth that law gives it), solved for Q by Newton's
//! method; the sensitivities there are the exact derivatives of that
//! quadrature, each node with the temperature derivatives of its own depth.
//! A remaining error decays like tau0/tau on the way down, and the tests
//! check that moving tau0 changes nothing.
//!
//! The steps (Dormand-Prince 5(4), in ln tau) end at the depths where q(tau)
//! is not smooth: the ends of a table and, inside it, the tabulated depths
//! where d2q/dx2 jumps enough to matter (Steffen's cubic is C1 only).

use std::f64::consts::LN_10;

use crate::error::{self, Error};
use crate::located::{Interp, Location};
use crate::ode::{self, Control, Stop};
pub use crate::ode::Stats;
use crate::ttau::{self, Local, Ttau};

mod pressure;
pub use pressure::AtmosphereBaseP;

/// What an opacity routine returns at one (P, T).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Opacity {
    /// Rosseland mean opacity kappa, cm^2 g^-1.
    pub kappa: f64,
    /// d ln kappa / d ln P at constant T.
    pub dlnkap_dlnp: f64,
    /// d ln kappa / d ln T at constant P.
    pub dlnkap_dlnt: f64,
}

/// P and T at the base of the atmosphere, with their partial derivatives.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AtmosphereBase {
    /// ln P at tau_base, P in dyn cm^-2: the weight of the column above plus
    /// P(0), the pressure at tau -> 0 (a T(0)^4/3 by default, 0 with
    /// [`Atmosphere::radiation_at_top`]`(false)`).
    pub lnp: f64,
    /// ln T at tau_base, T in K.
    pub lnt: f64,
    /// d ln P / d ln Teff at fixed g and tau_base.
    pub dlnp_dlnteff: f64,
    /// d ln P / d ln g at fixed Teff and tau_base (g in cm s^-2).
    pub dlnp_dlng: f64,
    /// d ln P / d ln f for kappa multiplied everywhere by a constant f
    /// (-1 for a constant kappa).
    pub dlnp_dlnkap: f64,
    /// d ln T / d ln Teff at fixed g and tau_base.
    pub dlnt_dlnteff: f64,
    /// d ln T / d ln g at fixed Teff and tau_base.
    pub dlnt_dlng: f64,
    /// The work done, opacity evaluations included.
    pub stats: Stats,
}

/// The opacity routine's own failure: its ierr.
pub type OpacityError = i64;

/// The error allowed per integration step in ln P and in each partial, by
/// default: gives ln P and its partials at the base to 1e-8 (measured,
/// README, Performance).
pub const DEFAULT_TOLERANCE: f64 = 5e-9;

/// Start depth tau0 = f min(shallowest depth wanted, 1, top of the relation / f)
/// with this f by default (module documentation): at 1e-4 the start's
/// error reached 1e-7 in the partials (VAL C, the tests' toy opacity).
pub const DEFAULT_START_FACTOR: f64 = 1e-5;

/// A tabulated depth is a step boundary where the jump of d2q/dx2 there,
/// times this, exceeds tol (tau + q): about the error of a step of a fifth
/// of an e-fold across it when ln kappa changes ten times as fast as ln T
/// (measured: smaller weights cost steps and gain no accuracy).
const KINK_WEIGHT: f64 = 0.0025;

/// Above tau = RELAX_TAU (or tau_base, if shallower) the tolerance per step
/// grows as exp(RELAX (ln RELAX_TAU - ln tau)): there T hardly changes, the
/// solution is near the local power law, and a perturbation of ln P decays
/// like tau^-((1+a)F), (1+a)F close to 1 (above 0.5 for opacities rising
/// with T as steeply as T^20), so an error made there is at least that much
/// smaller by the time it reaches the photosphere. The tests check the result.
const RELAX: f64 = 0.5;
const RELAX_TAU: f64 = 0.1;

/// How often the start moves its first guess up when the opacity routine
/// refuses it (see `Problem::start`).
const START_RETRIES: usize = 8;

/// Gauss-Laguerre nodes and weights, 8 points: integral_0^inf e^-w f(w) dw.
const LAGUERRE: [(f64, f64); 8] = [
    (0.170279632305101, 0.3691885893416332),
    (0.9037017767993801, 0.41878678081434334),
    (2.2510866298661307, 0.17579498663717236),
    (4.266700170287659, 0.03334349226121559),
    (7.0459054023934655, 0.0027945362352256734),
    (10.758516010180996, 9.076508773358205e-5),
    (15.740678641278004, 8.485746716272538e-7),
    (22.863131736889265, 1.0480011748715096e-9),
];

/// The atmosphere of one T(tau) relation, integrated with a caller's opacity
/// (see [`Ttau::atmosphere`]). Settings are builder methods.
#[derive(Clone, Copy, Debug)]
pub struct Atmosphere<'a> {
    ttau: Ttau<'a>,
    tol: f64,
    start_factor: f64,
    max_steps: usize,
    prad_top: bool,
}

/// The state: ln Q = ln(P - P(0)) and its sensitivities to ln Teff, ln g, ln kappa.
type State = [f64; 4];

impl<'a> Atmosphere<'a> {
    pub(crate) fn new(ttau: Ttau<'a>) -> Atmosphere<'a> {
        Atmosphere { ttau, tol: DEFAULT_TOLERANCE, start_factor: DEFAULT_START_FACTOR, max_steps: 5000, prad_top: true }
    }

    /// Whether P(0), the pressure at tau -> 0, is the radiation pressure
    /// a T(0)^4 / 3 (true, the default) or 0 (false: P is then the weight
    /// of the column alone, and a caller whose P counts radiation adds it
    /// itself). T(0) is the relation's own T at tau -> 0, so P(0) =
    /// (a/4) Teff^4 q(0) and the partials include its dependence on Teff
    /// and g (through q(0) on the grid).
    pub fn radiation_at_top(self, on: bool) -> Atmosphere<'a> {
        Atmosphere { prad_top: on, ..self }
    }

    /// The absolute error allowed per step in ln P and in each partial
    /// (default [`DEFAULT_TOLERANCE`]). The error at the base is of the same
    /// order or smaller (measured: README, Performance).
    pub fn tolerance(self, tol: f64) -> Atmosphere<'a> {
        Atmosphere { tol, ..self }
    }

    /// The start depth: tau0 = factor min(shallowest depth wanted, 1,
    /// tau_top / [`DEFAULT_START_FACTOR`]), tau_top the depth above which
    /// q(tau) is constant or linear in tau (default factor
    /// [`DEFAULT_START_FACTOR`]: tau0 = min(1e-5 tau, 1e-5, tau_top)).
    pub fn start_factor(self, factor: f64) -> Atmosphere<'a> {
        Atmosphere { start_factor: factor, ..self }
    }

    /// Most integration steps before giving up (default 5000).
    pub fn max_steps(self, n: usize) -> Atmosphere<'a> {
        Atmosphere { max_steps: n, ..self }
    }

    /// The point, with g = 10^log_g a finite number (the integration works
    /// with g itself).
    fn check_point(teff: f64, log_g: f64) -> Result<(), Error> {
        error::check_point(teff, log_g)?;
        if log_g.abs() > 300.0 {
            return Err(Error::InvalidArgument { name: "log_g", value: log_g, expected: "|log g| <= 300, so that g is a finite number" });
        }
        Ok(())
    }

    fn check_settings(&self) -> Result<(), Error> {
        let bad = |name, value: f64, expected| Err(Error::InvalidArgument { name, value, expected });
        if !(self.tol.is_finite() && self.tol > 0.0) {
            return bad("tolerance", self.tol, "a finite number > 0");
        }
        if !(self.start_factor > 0.0 && self.start_factor < 1.0) {
            return bad("start_factor", self.start_factor, "a number in (0, 1)");
        }
        Ok(())
    }

    /// ln P and ln T at optical depth `tau_base`, and their partials, for
    /// (Teff in K, log g = log10 g in cgs) and an opacity routine
    /// `kappa(ln P, ln T)`. Errors: [`Error::InvalidArgument`] for bad
    /// arguments, [`Error::Opacity`] when the routine fails or returns an
    /// unusable value, [`Error::Integration`] when tau_base is not reached.
    pub fn base(
        &self,
        teff: f64,
        log_g: f64,
        tau_base: f64,
        mut kappa: impl FnMut(f64, f64) -> Result<Opacity, OpacityError>,
    ) -> Result<Interp<AtmosphereBase>, Error> {
        self.check_settings()?;
        Self::check_point(teff, log_g)?;
        let tau_base = error::depth_in_range("tau_base", tau_base)?;
        let local = self.ttau.local(teff, log_g, true)?;
        let p = Problem::new(&local, log_g, self.prad_top);
        let mut evals = 0;
        let mut kap = |lnp: f64, lnt: f64| {
            evals += 1;
            call_kappa(&mut kappa, lnp, lnt)
        };
        let s0 = self.start_depth(tau_base, &local);
        let y0 = p.start(s0, tau_base, &mut kap)?;
        let s1 = tau_base.ln();
        let control = self.control(s0, s1, RELAX);
        let (y, mut stats) = ode::integrate(|s, y: &State| p.rhs(s, y, &mut kap), s0, y0, s1, control, |s| p.next_kink(s, control.tol_at(s)), |_| Ok(()))
            .map_err(|e| stopped(e, tau_base))?;
        stats.evaluations = evals;
        let (lnt, dlnt_dlnteff, dlnt_dlng) = p.temperature(tau_base);
        let [lnp, dlnp_dlnteff, dlnp_dlng, dlnp_dlnkap] = p.result(&y);
        let value = AtmosphereBase {
            lnp,
            lnt,
            dlnp_dlnteff,
            dlnp_dlng,
            dlnp_dlnkap,
            dlnt_dlnteff,
            dlnt_dlng,
            stats,
        };
        if !(value.lnp.is_finite() && value.dlnp_dlnteff.is_finite() && value.dlnp_dlng.is_finite() && value.dlnp_dlnkap.is_finite()) {
            return Err(Error::Integration { tau_reached: tau_base, tau_target: tau_base, reason: "ln P or a partial is not finite" });
        }
        Ok(Interp { value, location: local.location })
    }

    /// ln P and ln T at the ascending depths `tau` (all > 0), from one
    /// integration down to the last; dense output between the steps.
    /// Writes `lnp[k]`, `lnt[k]`; the slices must have equal lengths.
    pub fn profile(
        &self,
        teff: f64,
        log_g: f64,
        tau: &[f64],
        lnp: &mut [f64],
        lnt: &mut [f64],
        mut kappa: impl FnMut(f64, f64) -> Result<Opacity, OpacityError>,
    ) -> Result<(Location, Stats), Error> {
        self.check_settings()?;
        Self::check_point(teff, log_g)?;
        if lnp.len() != tau.len() || lnt.len() != tau.len() {
            return Err(Error::InvalidArgument { name: "n", value: tau.len() as f64, expected: "arrays of length n" });
        }
        if let Some(&bad) = tau.iter().find(|t| !(error::TAU_MIN..=error::TAU_MAX).contains(*t)) {
            error::not_subnormal("tau", bad)?;
            return Err(Error::InvalidArgument { name: "tau", value: bad, expected: "a depth in [1e-100, 1e100] at every depth" });
        }
        if let Some(k) = (1..tau.len()).find(|&k| !(tau[k] > tau[k - 1])) {
            return Err(Error::InvalidArgument { name: "tau", value: tau[k], expected: "depths in ascending order, tau(k) > tau(k-1)" });
        }
        let local = self.ttau.local(teff, log_g, false)?;
        let Some((&first, &last)) = tau.first().zip(tau.last()) else {
            return Ok((local.location, Stats::default()));
        };
        let p = Problem::new(&local, log_g, self.prad_top);
        let mut evals = 0;
        let mut kap = |lnp: f64, lnt: f64| {
            evals += 1;
            call_kappa(&mut kappa, lnp, lnt)
        };
        let s0 = self.start_depth(first, &local);
        let y0 = p.start(s0, last, &mut kap)?;
        let s1 = last.ln();
        let mut next = 0;
        let ((), mut stats) = {
            let mut out = |d: &ode::Dense<1>| {
                while next < tau.len() && tau[next].ln() <= d.x0 + d.h {
                    lnp[next] = p.pressure(d.at(tau[next].ln())[0]).lnp;
                    next += 1;
                }
                Ok(())
            };
            // Every depth is a result: relaxed only above the first.
            let control = Control { x_relax: first.min(RELAX_TAU).ln(), ..self.control(s0, s1, RELAX) };
            let (y, stats) =
                ode::integrate(|s, y: &[f64; 1]| p.rhs_p(s, y, &mut |lnp, lnt| kap(lnp, lnt).map(|o| o.kappa)), s0, [y0[0]], s1, control, |s| p.next_kink(s, control.tol_at(s)), &mut out)
                    .map_err(|e| stopped(e, last))?;
            // The last depth is the end point itself, not an interpolation.
            lnp[tau.len() - 1] = p.pressure(y[0]).lnp;
            ((), stats)
        };
        stats.evaluations = evals;
        for k in 0..tau.len() {
            lnt[k] = p.temperature(tau[k]).0;
        }
        if let Some(k) = lnp.iter().position(|v| !v.is_finite()) {
            return Err(Error::Integration { tau_reached: tau[k], tau_target: last, reason: "ln P is not finite" });
        }
        Ok((local.location, stats))
    }

    /// ln tau0, tau0 = f min(tau_first, 1, tau_top / f_default): by default
    /// the smallest of 1e-5 tau_first, 1e-5 and tau_top, above which T^4 is
    /// linear in tau. In logarithms, so that a subnormal tau_first works.
    fn start_depth(&self, tau_first: f64, local: &Local<'_>) -> f64 {
        self.start_factor.ln() + tau_first.ln().min(0.0).min(local.top().ln() - DEFAULT_START_FACTOR.ln())
    }

    fn control(&self, s0: f64, s1: f64, relax: f64) -> Control {
        Control { tol: self.tol, relax, x_relax: s1.min(RELAX_TAU.ln()), h0: (s1 - s0).min(1.0), h_max: f64::INFINITY, x_cap: f64::NEG_INFINITY, max_steps: self.max_steps }
    }
}

/// A Newton step, halved when it turns back by more than half the last one
/// (`last` keeps the step taken): no cycle about a kink of the function.
fn damped(step: f64, last: &mut f64) -> f64 {
    // On the bits (step may be a NaN: no signalling comparison).
    let turns_back = (step.to_bits() ^ last.to_bits()) >> 63 == 1 && *last != 0.0;
    let step = if turns_back && error::within(0.5 * last.abs(), 0.0, step.abs()) && error::is_finite(step) { 0.5 * step.signum() * last.abs() } else { step };
    *last = step;
    step
}

/// The start's iterates y = ln Q stay within +-Y_RANGE: beyond, exp(y)
/// leaves the doubles.
const Y_RANGE: f64 = 700.0;

/// The radiation density constant a = 4 sigma / c, erg cm^-3 K^-4 (sigma
/// = 5.670374419e-5 erg cm^-2 s^-1 K^-4, c = 2.99792458e10 cm/s, CODATA 2018).
pub const RADIATION_A: f64 = 4.0 * 5.670374419e-5 / 2.99792458e10;

impl<'a> Ttau<'a> {
    /// The atmosphere of this relation: P(tau) and T(tau) from hydrostatic
    /// equilibrium with an opacity routine of the caller's.
    pub fn atmosphere(&self) -> Atmosphere<'a> {
        Atmosphere::new(*self)
    }

    /// The simple photosphere at optical depth `tau` with a constant opacity
    /// `kappa` (cm^2 g^-1): hydrostatic equilibrium with constant kappa
    /// from the library's P(0) at the top, P = tau g / kappa + a T(0)^4 / 3,
    /// T(0) the relation's own T at tau -> 0 (a T(0)^4/3 = q(0) L / (4 pi c
    /// R^2)); T from the relation at tau. This P(0) is a convention (the gas
    /// pressure of an equation of state with P_rad = a T^4/3 goes to zero at
    /// the top): MESA's `T_tau` puts (2/3) L / (4 pi c R^2) there for every
    /// relation, MESA-contrib's hydro_Ttau q(tau) L / (4 pi c R^2)
    /// (docs/atmosphere.md compares the three). The partials are at fixed tau and kappa, with q's dependence on
    /// Teff and g (`stats` is zero: nothing is integrated).
    pub fn photosphere(&self, teff: f64, log_g: f64, tau: f64, kappa: f64) -> Result<Interp<AtmosphereBase>, Error> {
        Atmosphere::check_point(teff, log_g)?;
        let tau = error::depth("tau", tau)?;
        let kappa = error::positive("kappa", kappa)?;
        let local = self.local(teff, log_g, true)?;
        // q(0): q at the smallest positive tau (q is held or flat there).
        let (at, top) = (local.q_grad(tau), local.q_grad(f64::MIN_POSITIVE));
        // P0 = tau g / kappa; Prad0 = (a/4) Teff^4 q(0) = a T(0)^4 / 3.
        let ln_p0 = tau.ln() + log_g * LN_10 - kappa.ln();
        let ln_prad = (0.25 * RADIATION_A).ln() + 4.0 * teff.ln() + top.q.ln();
        // ln(P0 + Prad), without overflow when either dwarfs the other.
        let (big, small) = if ln_p0 > ln_prad { (ln_p0, ln_prad) } else { (ln_prad, ln_p0) };
        let lnp = big + (small - big).exp().ln_1p();
        let (f0, fr) = ((ln_p0 - lnp).exp(), (ln_prad - lnp).exp());
        // d ln q / d ln Teff = (dq/du) / (q ln 10), and likewise for g.
        let (dlnq0_dlnteff, dlnq0_dlng) = (top.dq_du / (top.q * LN_10), top.dq_dv / (top.q * LN_10));
        let c = 0.25 / ((tau + at.q) * LN_10);
        let value = AtmosphereBase {
            lnp,
            lnt: ttau::ln_temperature(teff.ln(), tau, at.q),
            dlnp_dlnteff: fr * (4.0 + dlnq0_dlnteff),
            dlnp_dlng: f0 + fr * dlnq0_dlng,
            dlnp_dlnkap: -f0,
            dlnt_dlnteff: 1.0 + c * at.dq_du,
            dlnt_dlng: c * at.dq_dv,
            stats: Stats::default(),
        };
        let finite = [value.lnp, value.lnt, value.dlnp_dlnteff, value.dlnp_dlng, value.dlnt_dlnteff, value.dlnt_dlng].iter().all(|v| v.is_finite());
        if !finite {
            return Err(Error::InvalidArgument { name: "tau", value: tau, expected: "Teff, g, tau and kappa for which P and T are within the range of a double" });
        }
        Ok(Interp { value, location: local.location })
    }
}

/// The opacity at (ln P, ln T), checked.
fn call_kappa(kappa: &mut impl FnMut(f64, f64) -> Result<Opacity, OpacityError>, lnp: f64, lnt: f64) -> Result<Opacity, Error> {
    let fail = |ierr, o: Option<Opacity>| {
        let o = o.unwrap_or(Opacity { kappa: f64::NAN, dlnkap_dlnp: f64::NAN, dlnkap_dlnt: f64::NAN });
        Error::Opacity { ierr, lnp, lnt, kappa: o.kappa, dlnkap: (o.dlnkap_dlnp, o.dlnkap_dlnt) }
    };
    match kappa(lnp, lnt) {
        Err(ierr) => Err(fail(ierr, None)),
        Ok(o) if o.kappa.is_finite() && o.kappa > 0.0 && o.dlnkap_dlnp.is_finite() && o.dlnkap_dlnt.is_finite() => Ok(o),
        Ok(o) => Err(fail(0, Some(o))),
    }
}

fn stopped(e: Stop<Error>, tau_target: f64) -> Error {
    match e {
        Stop::Rhs(e) => e,
        Stop::Failed { x, reason } => Error::Integration { tau_reached: x.exp(), tau_target, reason },
    }
}

/// ln(e^x + e^y), without overflow when either dwarfs the other.
#[inline]
fn ln_add(x: f64, y: f64) -> f64 {
    let (big, small) = if x > y { (x, y) } else { (y, x) };
    if small == f64::NEG_INFINITY { big } else { big + (small - big).exp().ln_1p() }
}

/// One atmosphere: the relation at its point, ln g, and P(0).
///
/// The state is y = ln Q, Q = P - P(0) the weight of the column above
/// (Q ~ tau^(1/(1+a)) at the top, where P itself tends to P(0)), and its
/// sensitivities; kappa is the caller's at P = P(0) + Q.
struct Problem<'l, 'a> {
    local: &'l Local<'a>,
    ln_g: f64,
    ln_teff: f64,
    /// ln P(0) (-inf without it), and d ln P(0) / d ln Teff, d ln g.
    ln_p0: f64,
    dlnp0: (f64, f64),
}

/// ln P at one depth: from y = ln Q, with r = P(0)/P.
#[derive(Clone, Copy)]
struct Pressure {
    lnp: f64,
    r: f64,
}

impl<'l, 'a> Problem<'l, 'a> {
    fn new(local: &'l Local<'a>, log_g: f64, prad_top: bool) -> Self {
        let ln_teff = local.teff.ln();
        let (ln_p0, dlnp0) = if prad_top {
            // q(0): q at the smallest positive tau (q is held or linear there).
            let top = local.q_grad(f64::MIN_POSITIVE);
            ((0.25 * RADIATION_A).ln() + 4.0 * ln_teff + top.q.ln(), (4.0 + top.dq_du / (top.q * LN_10), top.dq_dv / (top.q * LN_10)))
        } else {
            (f64::NEG_INFINITY, (0.0, 0.0))
        };
        Problem { local, ln_g: log_g * LN_10, ln_teff, ln_p0, dlnp0 }
    }

    #[inline]
    fn pressure(&self, y: f64) -> Pressure {
        let lnp = ln_add(self.ln_p0, y);
        Pressure { lnp, r: (self.ln_p0 - lnp).exp() }
    }

    /// ln P and its partials at the base from the state.
    fn result(&self, y: &State) -> [f64; 4] {
        let p = self.pressure(y[0]);
        let (q, r) = (1.0 - p.r, p.r);
        [p.lnp, q * y[1] + r * self.dlnp0.0, q * y[2] + r * self.dlnp0.1, q * y[3]]
    }

    /// ln T at tau and its partials in ln Teff and ln g at fixed tau.
    #[inline]
    fn temperature(&self, tau: f64) -> (f64, f64, f64) {
        let g = self.local.q_grad(tau);
        let s = tau + g.q;
        let lnt = ttau::ln_temperature(self.ln_teff, tau, g.q);
        // T^4 ~ Teff^4 (tau + q): dln T = dln Teff + dq / (4 s); q moves with
        // u = log10 Teff and v = log10 g, so dq/dln Teff = dq_du / ln 10.
        let c = 0.25 / (s * LN_10);
        (lnt, 1.0 + c * g.dq_du, c * g.dq_dv)
    }

    /// ln T at tau alone.
    #[inline]
    fn lnt(&self, tau: f64) -> f64 {
        ttau::ln_temperature(self.ln_teff, tau, self.local.hopf(tau).q)
    }

    /// The next step boundary after s: where q(tau) is not smooth enough.
    fn next_kink(&self, s: f64, tol: f64) -> f64 {
        self.local.next_kink(s, |tau, q| tol * (tau + q) / KINK_WEIGHT)
    }

    /// y(tau0) and its sensitivities (module documentation), s0 = ln tau0,
    /// for an integration to `tau_target` (named by its error): a first
    /// estimate on the local power law kappa ~ Q^a ([`Problem::start_estimate`]),
    /// then Newton's method on the quadrature of the layer above, whose
    /// exact derivatives give the sensitivities.
    ///
    /// An iterate the opacity routine refuses, in either iteration (the
    /// quadrature's nodes lie at lower columns and higher temperatures than
    /// the iterate: where an equation of state with radiation may see no
    /// gas), is moved up by e^3, START_RETRIES times in all, before the
    /// routine's error stands.
    fn start(&self, s0: f64, tau_target: f64, kap: &mut impl FnMut(f64, f64) -> Result<Opacity, Error>) -> Result<State, Error> {
        let tau0 = s0.exp();
        let ln_gt = self.ln_g + s0;
        let fail = |reason| Err(Error::Integration { tau_reached: tau0, tau_target, reason });
        let (mut y, a, mut retries) = match self.start_estimate(tau0, ln_gt, kap)? {
            Ok(e) => e,
            Err(reason) => return fail(reason),
        };
        let c = 1.0 + a;
        let nodes = LAGUERRE.map(|(w, _)| self.temperature(tau0 * (-w).exp()));
        // Newton's method on ln I(y) = ln g tau0, kept in a bracket: ln I
        // increases with y (d ln I/dy = 1 + a (1 - r) > 0), so a step that
        // would leave the bracket is a bisection, or a move by e^3 while a
        // side is open; no cycle, whatever kinks the opacity has. A refused
        // iterate is moved up (an equation of state with radiation sees no
        // gas below some column), within the bracket.
        // An open side of the bracket is +-OPEN, beyond every iterate: no
        // infinity, so that no arithmetic the compiler computes ahead of a
        // test (inf - inf) raises a flag, a trap in a debug build. The tests
        // are decided on the bits, as every test here that may meet a NaN;
        // a step beyond Y_RANGE counts as leaving the bracket.
        const OPEN: f64 = 2.0 * Y_RANGE;
        let (mut lo, mut hi) = (-OPEN, OPEN);
        let inside = |next: f64, y: f64, lo: f64, hi: f64| {
            if error::within(next, lo, hi) && error::within(next, -Y_RANGE, Y_RANGE) && next != lo && next != hi {
                next
            } else if lo != -OPEN && hi != OPEN {
                0.5 * (lo + hi)
            } else if hi != OPEN {
                y - 3.0
            } else {
                y + 3.0
            }
        };
        let first_retry = retries;
        for k in 0.. {
            let q = match self.quadrature(y, c, &nodes, kap) {
                Ok(q) => q,
                Err(_) if retries < START_RETRIES => {
                    (y, retries) = (inside(y + 3.0, y, lo, hi), retries + 1);
                    continue;
                }
                Err(e) => return Err(e),
            };
            let f = q.ln_i - ln_gt;
            if !error::is_finite(f) || !error::within(y, -Y_RANGE, Y_RANGE) {
                return fail("the starting pressure did not converge");
            }
            let newton = y - f / q.dy;
            if (newton - y).abs() <= 1e-12 {
                // ln I(y, theta) = ln g + ln tau0: d ln I/dy S + d ln I/dtheta = d ln g/dtheta.
                let k = 1.0 / q.dy;
                return Ok([newton, -q.dteff * k, (1.0 - q.dg) * k, -k]);
            }
            if f > 0.0 {
                hi = y;
            } else {
                lo = y;
            }
            y = inside(newton, y, lo, hi);
            if k == 100 + retries - first_retry {
                return fail("the starting pressure did not converge");
            }
        }
        unreachable!()
    }

    /// The start's first estimate: Newton's method on r(y) = y - ln((1 + a)
    /// g tau0 / kappa(y)), r' = 1 + a, a = d ln kappa / d ln Q, at the
    /// temperature of tau0. From the column of a kappa of 1 cm^2/g, or P(0)
    /// if larger (below P(0) an equation of state with radiation may see no
    /// gas at all). Its steps are damped where they turn back by more than
    /// half the last: an opacity with a kink (a table's edge) makes the
    /// undamped iteration cycle about it; and it stops where it is after a
    /// hundred steps, the quadrature's bracketed iteration taking it from
    /// there. Returns (y, a, refusals so far), or why no start exists.
    fn start_estimate(&self, tau0: f64, ln_gt: f64, kap: &mut impl FnMut(f64, f64) -> Result<Opacity, Error>) -> Result<Result<(f64, f64, usize), &'static str>, Error> {
        let lnt0 = self.lnt(tau0);
        let mut y = ln_add(ln_gt, self.ln_p0);
        let (mut a, mut retries, mut last_step) = (0.0, 0, 0.0);
        for k in 0.. {
            let p = self.pressure(y);
            let o = match kap(p.lnp, lnt0) {
                Ok(o) => o,
                Err(_) if retries < START_RETRIES => {
                    (y, retries) = (y + 3.0, retries + 1);
                    continue;
                }
                Err(e) => return Err(e),
            };
            a = o.dlnkap_dlnp * (1.0 - p.r);
            if !(a > -1.0) {
                return Ok(Err("d ln kappa / d ln P <= -1 at the top: no atmosphere starts from P = P(0)"));
            }
            let step = damped((y - ((1.0 + a).ln() + ln_gt - o.kappa.ln())) / (1.0 + a), &mut last_step);
            y -= step;
            if step.abs() <= 1e-6 || k == 100 + retries || !error::within(y, -Y_RANGE, Y_RANGE) {
                break;
            }
        }
        Ok(Ok((y, a, retries)))
    }

    /// integral_0^Q kappa(P(0) + Q', T(tau(Q'))) dQ' as
    /// (Q/c) sum_j W_j e^(w_j (c-1)/c) kappa(P(0) + Q_j, T(tau_j)),
    /// Q_j = Q e^(-w_j/c) at tau_j = tau0 e^(-w_j) (exact for kappa ~ Q^(c-1)
    /// at constant T), with its derivatives in y = ln Q, ln Teff and ln g.
    fn quadrature(&self, y: f64, c: f64, nodes: &[(f64, f64, f64); 8], kap: &mut impl FnMut(f64, f64) -> Result<Opacity, Error>) -> Result<Quadrature, Error> {
        let (mut sum, mut sum_a, mut sum_t, mut sum_g) = (0.0, 0.0, 0.0, 0.0);
        for ((w, weight), &(lnt, dt_dteff, dt_dg)) in LAGUERRE.iter().zip(nodes) {
            let p = self.pressure(y - w / c);
            let o = kap(p.lnp, lnt)?;
            let term = weight * (w * (c - 1.0) / c).exp() * o.kappa;
            let ar = o.dlnkap_dlnp * p.r;
            sum += term;
            sum_a += term * o.dlnkap_dlnp * (1.0 - p.r);
            sum_t += term * (o.dlnkap_dlnt * dt_dteff + ar * self.dlnp0.0);
            sum_g += term * (o.dlnkap_dlnt * dt_dg + ar * self.dlnp0.1);
        }
        Ok(Quadrature { ln_i: y - c.ln() + sum.ln(), dy: 1.0 + sum_a / sum, dteff: sum_t / sum, dg: sum_g / sum })
    }

    /// dy/ds and the sensitivity equations.
    #[inline]
    fn rhs(&self, s: f64, y: &State, kap: &mut impl FnMut(f64, f64) -> Result<Opacity, Error>) -> Result<State, Error> {
        let tau = s.exp();
        let (lnt, dlnt_dlnteff, dlnt_dlng) = self.temperature(tau);
        let p = self.pressure(y[0]);
        let o = kap(p.lnp, lnt)?;
        let f = (s + self.ln_g - o.kappa.ln() - y[0]).exp();
        let (a, b) = (o.dlnkap_dlnp, o.dlnkap_dlnt);
        // kappa moves with ln Q as a (1 - r), with ln P(0) as a r.
        let (aq, ar) = (a * (1.0 - p.r), a * p.r);
        let dfdy = -f * (1.0 + aq);
        Ok([
            f,
            dfdy * y[1] - f * (b * dlnt_dlnteff + ar * self.dlnp0.0),
            dfdy * y[2] + f * (1.0 - b * dlnt_dlng - ar * self.dlnp0.1),
            dfdy * y[3] - f,
        ])
    }

    /// dy/ds alone, from kappa alone (profiles, and the base without partials).
    #[inline]
    fn rhs_p(&self, s: f64, y: &[f64; 1], kap: &mut impl FnMut(f64, f64) -> Result<f64, Error>) -> Result<[f64; 1], Error> {
        let kappa = kap(self.pressure(y[0]).lnp, self.lnt(s.exp()))?;
        Ok([(s + self.ln_g - kappa.ln() - y[0]).exp()])
    }
}

/// The layer above the start: ln I and its derivatives.
struct Quadrature {
    ln_i: f64,
    dy: f64,
    dteff: f64,
    dg: f64,
}
