//! The atmosphere without partials, for callers that need P and T alone:
//! ln Q integrated by itself, from an opacity routine that gives kappa only.
//!
//! The problem is the parent module's, with two differences. The
//! integration carries ln Q alone (no sensitivity equations), so its steps
//! are chosen by the error of ln P alone (and at most [`H_MAX`] long in the
//! deep layers): with the grid relations, whose partials need shorter steps
//! than ln P, that saves a quarter of the opacity calls at the default
//! tolerance (docs/performance.md). And the start asks for no
//! derivative of kappa: the local power law kappa ~ Q^a of the first guess
//! takes its exponent from the secant of ln kappa through the guesses, and
//! the quadrature of the layer above is solved by secant steps, the first
//! with the slope the quadrature's own nodes give (their ln Q are spread
//! over several e-folds). Its fixed point is the parent's but for the
//! exponent the quadrature is built on; both starts are converged far
//! below what reaches the base (an error there decays like tau0/tau, 1e-5
//! by default), and the tests hold ln P to the parent's within the
//! tolerance.

use super::{Atmosphere, DEFAULT_TOLERANCE, LAGUERRE, OpacityError, Problem, RELAX, START_RETRIES, Stats, ln_add, stopped};
use crate::error::{self, Error};
use crate::located::Interp;
use crate::ode::{self, Control};

/// The longest step in ln tau below the layer where the tolerance is
/// relaxed (tau > min(tau_base, 0.1)), at the default tolerance, and as
/// (tol/default)^(1/5) at others (the step of a fifth-order method at a
/// given error). A step's error estimate from ln P alone can miss a
/// feature of kappa narrower than the step (an ionisation edge: the tests'
/// toy opacity switches electron scattering on over 800 K, a third of an
/// e-fold in tau at tau = 10-20 below the Sun's photosphere), which the
/// full routine's partials, with d ln kappa / d ln T in their equations,
/// see: without the cap ln P was 5e-8 off at tau = 100 there at the
/// default tolerance, with it the worst error over the tests' cases is the
/// full routine's (tests/atmosphere_p.rs). Above that layer steps are free.
const H_MAX: f64 = 0.5;

/// The first guess's iteration stops at a step below this in ln Q (the
/// quadrature's steps refine it), or, after GUESS_CYCLE iterations, below
/// GUESS_CLOSE: the secant of an opacity interpolated in a table, whose
/// derivative jumps from cell to cell, can cycle in steps of 1e-3 (measured
/// with YREC's opacity at Teff = 4467 K, log g = 3.41).
const GUESS_TOL: f64 = 1e-4;
const GUESS_CYCLE: usize = 8;
const GUESS_CLOSE: f64 = 1e-2;

/// The quadrature's iteration stops at a step below this in ln Q: what is
/// left is smaller by the error of the step's slope (1 % at the first step,
/// far less after), and it decays like tau0/tau by the base.
const START_TOL: f64 = 1e-7;

/// P and T at the base of the atmosphere, without partials.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AtmosphereBaseP {
    /// ln P at tau_base, P in dyn cm^-2: the column's weight plus P(0), as
    /// [`AtmosphereBase::lnp`](super::AtmosphereBase::lnp).
    pub lnp: f64,
    /// ln T at tau_base, T in K.
    pub lnt: f64,
    /// The work done, opacity evaluations included.
    pub stats: Stats,
}

impl<'a> Atmosphere<'a> {
    /// ln P and ln T at optical depth `tau_base`, without partials, for an
    /// opacity routine `kappa(ln P, ln T)` that returns kappa alone (cm^2
    /// g^-1), never asked for a derivative. With the same settings ln P is
    /// [`Atmosphere::base`]'s to within the tolerance (the tests: within
    /// 1e-10 of ln P at the default and tighter), from fewer opacity
    /// evaluations where the partials set base's steps (the grid
    /// relations). Errors as [`Atmosphere::base`].
    pub fn base_p(
        &self,
        teff: f64,
        log_g: f64,
        tau_base: f64,
        mut kappa: impl FnMut(f64, f64) -> Result<f64, OpacityError>,
    ) -> Result<Interp<AtmosphereBaseP>, Error> {
        self.check_settings()?;
        Self::check_point(teff, log_g)?;
        let tau_base = error::depth_in_range("tau_base", tau_base)?;
        let local = self.ttau.local(teff, log_g, false)?;
        let p = Problem::new(&local, log_g, self.prad_top);
        let mut evals = 0;
        let mut kap = |lnp: f64, lnt: f64| {
            evals += 1;
            call_kappa_only(&mut kappa, lnp, lnt)
        };
        let s0 = self.start_depth(tau_base, &local);
        let y0 = p.start_p(s0, &mut kap)?;
        let s1 = tau_base.ln();
        let control = self.control(s0, s1, RELAX);
        let control = Control { h_max: H_MAX * (self.tol / DEFAULT_TOLERANCE).powf(0.2), x_cap: control.x_relax, ..control };
        let (y, mut stats) = ode::integrate(|s, y: &[f64; 1]| p.rhs_p(s, y, &mut kap), s0, [y0], s1, control, |s| p.next_kink(s, control.tol_at(s)), |_| Ok(()))
            .map_err(|e| stopped(e, tau_base))?;
        stats.evaluations = evals;
        let value = AtmosphereBaseP { lnp: p.pressure(y[0]).lnp, lnt: p.lnt(tau_base), stats };
        if !value.lnp.is_finite() {
            return Err(Error::Integration { tau_reached: tau_base, tau_target: tau_base, reason: "ln P is not finite" });
        }
        Ok(Interp { value, location: local.location })
    }
}

/// kappa at (ln P, ln T), checked: finite and > 0.
fn call_kappa_only(kappa: &mut impl FnMut(f64, f64) -> Result<f64, OpacityError>, lnp: f64, lnt: f64) -> Result<f64, Error> {
    let fail = |ierr, kappa| Error::Opacity { ierr, lnp, lnt, kappa, dlnkap: (f64::NAN, f64::NAN) };
    match kappa(lnp, lnt) {
        Err(ierr) => Err(fail(ierr, f64::NAN)),
        Ok(k) if k.is_finite() && k > 0.0 => Ok(k),
        Ok(k) => Err(fail(0, k)),
    }
}

impl Problem<'_, '_> {
    /// y(tau0) = ln Q(tau0), s0 = ln tau0, from kappa alone (module
    /// documentation): the first guess as [`Problem::start`]'s, the
    /// power law's exponent from secants; then the quadrature's equation.
    fn start_p(&self, s0: f64, kap: &mut impl FnMut(f64, f64) -> Result<f64, Error>) -> Result<f64, Error> {
        let tau0 = s0.exp();
        let lnt0 = self.lnt(tau0);
        let ln_gt = self.ln_g + s0;
        let fail = |reason| Err(Error::Integration { tau_reached: tau0, tau_target: tau0, reason });
        // y = ln((1 + a) g tau0 / kappa(y)), a = d ln kappa / d ln Q from
        // the last two guesses (0 at the first); the first guess, and its
        // retries when the opacity routine refuses it, as in `start`.
        let mut y = ln_add(ln_gt, self.ln_p0);
        let (mut a, mut retries, mut last): (f64, usize, Option<(f64, f64)>) = (0.0, 0, None);
        for k in 0.. {
            let lnk = match kap(self.pressure(y).lnp, lnt0) {
                Ok(kappa) => kappa.ln(),
                Err(_) if k == retries && retries < START_RETRIES => {
                    (y, retries) = (y + 3.0, retries + 1);
                    continue;
                }
                Err(e) => return Err(e),
            };
            if let Some((y1, lnk1)) = last.filter(|&(y1, _)| y1 != y) {
                a = (lnk - lnk1) / (y - y1);
            }
            last = Some((y, lnk));
            if !(a > -1.0) {
                return fail("d ln kappa / d ln P <= -1 at the top: no atmosphere starts from P = P(0)");
            }
            let step = (y - ((1.0 + a).ln() + ln_gt - lnk)) / (1.0 + a);
            y -= step;
            // The secant of a tabulated opacity can cycle within a table
            // cell: a guess that close is good enough for the quadrature.
            if step.abs() <= GUESS_TOL || (k >= GUESS_CYCLE && step.abs() <= GUESS_CLOSE) {
                break;
            }
            if k == 60 {
                return fail("the starting pressure did not converge");
            }
        }
        let c = 1.0 + a;
        let nodes = LAGUERRE.map(|(w, _)| self.lnt(tau0 * (-w).exp()));
        // ln I(y) = ln g tau0: the first step with the nodes' slope, then secants.
        let mut last: Option<(f64, f64)> = None;
        let mut slope = c;
        for k in 0.. {
            let (ln_i, nodes_slope) = self.quadrature_p(y, c, &nodes, kap)?;
            let r = ln_i - ln_gt;
            slope = match last {
                None => nodes_slope,
                Some((y1, r1)) => Some((r - r1) / (y - y1)).filter(|s| *s > 0.0 && s.is_finite()).unwrap_or(slope),
            };
            last = Some((y, r));
            let step = r / slope;
            y -= step;
            if step.abs() <= START_TOL {
                return Ok(y);
            }
            if k == 20 {
                return fail("the starting pressure did not converge");
            }
        }
        unreachable!()
    }

    /// ln of [`Problem::quadrature`]'s integral from kappa alone (`nodes`
    /// the ln T of its nodes), and its slope d ln I / dy estimated from the
    /// same kappas: 1 + the mean of d ln kappa / d ln Q over the nodes,
    /// weighted as the integral, each node's from the secant between its
    /// neighbours (their ln Q are y - w_j / c; their T hardly differs
    /// above tau0).
    fn quadrature_p(&self, y: f64, c: f64, nodes: &[f64; 8], kap: &mut impl FnMut(f64, f64) -> Result<f64, Error>) -> Result<(f64, f64), Error> {
        let (mut lnk, mut term) = ([0.0; 8], [0.0; 8]);
        for (j, ((w, weight), &lnt)) in LAGUERRE.iter().zip(nodes).enumerate() {
            let kappa = kap(self.pressure(y - w / c).lnp, lnt)?;
            (lnk[j], term[j]) = (kappa.ln(), weight * (w * (c - 1.0) / c).exp() * kappa);
        }
        let sum: f64 = term.iter().sum();
        let mut sum_a = 0.0;
        for (j, t) in term.iter().enumerate() {
            let (lo, hi) = (j.saturating_sub(1), (j + 1).min(7));
            sum_a += t * (lnk[hi] - lnk[lo]) * c / (LAGUERRE[lo].0 - LAGUERRE[hi].0);
        }
        // d ln I / dy > 0 for any kappa with a > -1; a slope below 1/2 is not trusted.
        Ok((y - c.ln() + sum.ln(), 1.0 + (sum_a / sum).max(-0.5)))
    }
}
