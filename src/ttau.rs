//! One T(tau) relation on one grid: q(tau) and its derivatives, the
//! temperature T^4 = (3/4) Teff^4 [tau + q(tau)] and its inverse, and the
//! radiative-gradient factor that carries the relation through the envelope.

use std::f64::consts::LN_10;
use std::sync::Arc;

use crate::error::{self, Error};
use crate::grid::{Grid, Interp, Location};
use crate::hopf::{self, Hopf, Hopf2, HopfTable};
use crate::relation::{Analytic, Kind, Relation, Table};
use crate::triangulation::{WeightGradient, Weights};

/// T and dT/dtau at one depth.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Temperature {
    /// Temperature, K.
    pub t: f64,
    /// dT/dtau, K (tau Rosseland, linear).
    pub dt_dtau: f64,
}

/// T and its partial derivatives.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TemperatureD {
    /// Temperature, K.
    pub t: f64,
    /// dT/dtau at fixed (Teff, log g), K.
    pub dt_dtau: f64,
    /// dT/dTeff at fixed (tau, log g).
    pub dt_dteff: f64,
    /// dT/d log10 g at fixed (tau, Teff), K.
    pub dt_dlog_g: f64,
}

/// Where q comes from at one point (Teff, log g).
#[derive(Clone, Copy, Debug)]
enum Source<'a> {
    /// Weighted simulations of the table, and how the weights change across
    /// the grid (None where q does not depend on the point: grid_solar).
    Table(&'a HopfTable, Weights, Option<WeightGradient>),
    /// A closed-form relation.
    Analytic(Analytic),
}

/// One T(tau) relation on one grid (see [`Grid::ttau`]).
#[derive(Clone, Copy, Debug)]
pub struct Ttau<'a> {
    grid: &'a Grid,
    relation: Relation,
}

/// The relation at one point (Teff, log g): q(tau) for every tau without
/// locating the point again. Internal to the atmosphere integration.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Local<'a> {
    source: Source<'a>,
    pub teff: f64,
    pub location: Location,
}

/// q and its partial derivatives across the grid at one depth.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct QGrad {
    pub q: f64,
    /// dq / d log10 Teff at fixed tau and log g.
    pub dq_du: f64,
    /// dq / d log10 g at fixed tau and Teff.
    pub dq_dv: f64,
}

impl<'a> Local<'a> {
    /// q and its derivatives in log10 Teff and log10 g at fixed tau.
    #[inline]
    pub(crate) fn q_grad(&self, tau: f64) -> QGrad {
        match &self.source {
            Source::Table(table, w, Some(g)) => {
                let qk = table.node_values(&g.nodes, tau);
                let q = if w.nodes == g.nodes {
                    w.w[0] * qk[0] + w.w[1] * qk[1] + w.w[2] * qk[2]
                } else {
                    table.eval(&w.nodes, &w.w, tau).q
                };
                let dot = |d: &[f64; 3]| d[0] * qk[0] + d[1] * qk[1] + d[2] * qk[2];
                QGrad { q, dq_du: dot(&g.du), dq_dv: dot(&g.dv) }
            }
            Source::Table(table, w, None) => QGrad { q: table.eval(&w.nodes, &w.w, tau).q, dq_du: 0.0, dq_dv: 0.0 },
            Source::Analytic(a) => QGrad { q: a.hopf(tau).q, dq_du: 0.0, dq_dv: 0.0 },
        }
    }

    /// The first ln tau > s where q(tau) has a jump in a derivative that
    /// matters: dq/dtau at the ends of a table or the hold of the Ball fit,
    /// d2q/dtau2 where it jumps by more than `jump(tau, q)` (in log10 tau).
    pub(crate) fn next_kink(&self, s: f64, jump: impl Fn(f64, f64) -> f64) -> f64 {
        match &self.source {
            Source::Table(table, w, _) => table.next_kink(&w.nodes, &w.w, s, jump),
            Source::Analytic(a) => a.next_break(s),
        }
    }

    /// The depth above which q is constant or linear in tau: the top of a
    /// table (q is held above it), the hold of the Ball fit, or 1 for the
    /// exponential fits (linear in tau for tau << 1).
    pub(crate) fn top(&self) -> f64 {
        match &self.source {
            Source::Table(table, _, _) => 10f64.powf(table.log_tau()[0]),
            Source::Analytic(a) => a.kink().map_or(1.0, f64::exp),
        }
    }

    /// q and dq/dtau at tau.
    #[inline(always)]
    pub(crate) fn hopf(&self, tau: f64) -> Hopf {
        match &self.source {
            Source::Table(table, w, _) => table.eval(&w.nodes, &w.w, tau),
            Source::Analytic(a) => a.hopf(tau),
        }
    }

    /// q and its first two derivatives at tau.
    pub(crate) fn hopf2(&self, tau: f64) -> Hopf2 {
        match &self.source {
            Source::Table(table, w, _) => table.eval2(&w.nodes, &w.w, tau),
            Source::Analytic(a) => a.hopf2(tau),
        }
    }
}

impl<'a> Ttau<'a> {
    pub(crate) fn new(grid: &'a Grid, relation: Relation) -> Ttau<'a> {
        Ttau { grid, relation }
    }

    /// The relation.
    pub fn relation(&self) -> Relation {
        self.relation
    }

    /// The grid the relation is evaluated on.
    pub fn grid(&self) -> &'a Grid {
        self.grid
    }

    /// The relation at (Teff in K, log g in cgs dex), checked and located once.
    #[inline(always)]
    pub(crate) fn local(&self, teff: f64, log_g: f64, gradient: bool) -> Result<Local<'a>, Error> {
        let g = self.grid;
        let (source, location) = match self.relation.kind() {
            Kind::Table(Table::Grid) => {
                let (w, location) = g.weights(teff, log_g)?;
                let grad = gradient.then(|| g.weight_gradient(&w));
                (Source::Table(g.hopf_table()?, w, grad), location)
            }
            Kind::Table(Table::SolarSimulation) => {
                error::check_point(teff, log_g)?;
                let table = g.hopf_table()?;
                let sun = g.solar_node().ok_or_else(|| Error::NoSolarSimulation { source: Arc::clone(g.source_text()) })?;
                (Source::Table(table, g.node_weights(sun), None), Location::Inside)
            }
            Kind::Analytic(a) => {
                error::check_point(teff, log_g)?;
                (Source::Analytic(a), Location::Inside)
            }
        };
        Ok(Local { source, teff, location })
    }

    /// q(tau) and dq/dtau at (Teff in K, log g in cgs dex) and tau > 0;
    /// outside the grid those of the nearest hull point (`Location::Outside`).
    #[inline]
    pub fn hopf_q(&self, teff: f64, log_g: f64, tau: f64) -> Result<Interp<Hopf>, Error> {
        match self.hopf_q_fast(teff, log_g, tau) {
            Some((value, outside)) => Ok(Interp { value, location: located(teff, log_g, outside) }),
            None => self.hopf_q_located(teff, log_g, tau),
        }
    }

    /// [`Ttau::hopf_q`] by the general path (the C boundary calls this after
    /// its own fast path).
    #[inline(never)]
    pub(crate) fn hopf_q_located(&self, teff: f64, log_g: f64, tau: f64) -> Result<Interp<Hopf>, Error> {
        let tau = error::positive("tau", tau)?;
        let l = self.local(teff, log_g, false)?;
        Ok(Interp { value: l.hopf(tau), location: l.location })
    }

    /// [`Ttau::hopf_q_fast`] for a point clear inside a triangle, found
    /// from its cell: the shortest path (None for any other call).
    #[inline(always)]
    pub(crate) fn hopf_q_clear(&self, teff: f64, log_g: f64, tau: f64) -> Option<Hopf> {
        if self.relation != Relation::Grid || !(tau > 0.0 && tau < f64::INFINITY) {
            return None;
        }
        let table = self.grid.hopf.as_ref()?;
        let (nodes, w) = self.grid.tri.clear_weights(teff, crate::fastlog::log10_fast(teff)?, log_g)?;
        table.eval_get(&nodes, &w, tau, crate::fastlog::log10(tau))
    }

    /// The grid's q where the cell table answers alone (clear inside a
    /// triangle, or outside the hull, when the nearest hull point in
    /// (log10 Teff, log g) comes with it), at any tau > 0: the general
    /// path's values bit for bit (None for any other call, bad arguments
    /// included, which take the full path).
    #[inline(always)]
    pub(crate) fn hopf_q_fast(&self, teff: f64, log_g: f64, tau: f64) -> Option<(Hopf, Option<(f64, f64)>)> {
        if self.relation != Relation::Grid || !(tau > 0.0 && tau < f64::INFINITY) {
            return None;
        }
        let table = self.grid.hopf.as_ref()?;
        let w = self.grid.tri.weights_fast(teff, crate::fastlog::log10_fast(teff)?, log_g)?;
        Some((table.eval_get(&w.nodes, &w.w, tau, crate::fastlog::log10(tau))?, w.outside))
    }

    /// q(tau), dq/dtau and d2q/dtau2 at (Teff in K, log g in cgs dex) and
    /// tau > 0. For the grid, the second derivative is that of the cubic in
    /// log10 tau, converted to tau (at a tabulated depth, that of the interval
    /// above it: q is C1, not C2, there); beyond the table it is 0.
    pub fn hopf_q2(&self, teff: f64, log_g: f64, tau: f64) -> Result<Interp<Hopf2>, Error> {
        let tau = error::positive("tau", tau)?;
        let l = self.local(teff, log_g, false)?;
        Ok(Interp { value: l.hopf2(tau), location: l.location })
    }

    /// q and dq/dtau at many depths `tau` for one (Teff, log g): the point
    /// is located once. Writes `q[k]`, `dq_dtau[k]` for each `tau[k]`; all
    /// three slices must have the same length. On an error nothing is written.
    pub fn hopf_q_many(&self, teff: f64, log_g: f64, tau: &[f64], q: &mut [f64], dq_dtau: &mut [f64]) -> Result<Location, Error> {
        if q.len() != tau.len() || dq_dtau.len() != tau.len() {
            return Err(Error::InvalidArgument { name: "n", value: tau.len() as f64, expected: "arrays of length n" });
        }
        if let Some(&bad) = tau.iter().find(|t| !(t.is_finite() && **t > 0.0)) {
            return Err(Error::InvalidArgument { name: "tau", value: bad, expected: "a finite number > 0 at every depth" });
        }
        let l = self.local(teff, log_g, false)?;
        for k in 0..tau.len() {
            let h = l.hopf(tau[k]);
            q[k] = h.q;
            dq_dtau[k] = h.dq_dtau;
        }
        Ok(l.location)
    }

    /// [`Ttau::t_of_tau`] on the fast path of [`Ttau::hopf_q`] (None for
    /// any call that needs the full path).
    #[inline(always)]
    pub(crate) fn t_of_tau_clear(&self, teff: f64, log_g: f64, tau: f64) -> Option<Temperature> {
        let h = self.hopf_q_clear(teff, log_g, tau)?;
        let (t, dt_dtau) = hopf::temperature(teff, tau, h);
        (t.is_finite() && dt_dtau.is_finite()).then_some(Temperature { t, dt_dtau })
    }

    /// [`Ttau::t_of_tau`] on [`Ttau::hopf_q_fast`] (None for any call that
    /// needs the full path).
    #[inline(always)]
    pub(crate) fn t_of_tau_fast(&self, teff: f64, log_g: f64, tau: f64) -> Option<(Temperature, Option<(f64, f64)>)> {
        let (h, outside) = self.hopf_q_fast(teff, log_g, tau)?;
        let (t, dt_dtau) = hopf::temperature(teff, tau, h);
        (t.is_finite() && dt_dtau.is_finite()).then_some((Temperature { t, dt_dtau }, outside))
    }

    /// T (K) and dT/dtau from T^4 = (3/4) Teff^4 [tau + q(tau)].
    #[inline]
    pub fn t_of_tau(&self, teff: f64, log_g: f64, tau: f64) -> Result<Interp<Temperature>, Error> {
        match self.t_of_tau_fast(teff, log_g, tau) {
            Some((value, outside)) => Ok(Interp { value, location: located(teff, log_g, outside) }),
            None => self.t_of_tau_located(teff, log_g, tau),
        }
    }

    /// [`Ttau::t_of_tau`] by the general path (the C boundary calls this
    /// after its own fast path).
    pub(crate) fn t_of_tau_located(&self, teff: f64, log_g: f64, tau: f64) -> Result<Interp<Temperature>, Error> {
        let h = self.hopf_q_located(teff, log_g, tau)?;
        let (t, dt_dtau) = hopf::temperature(teff, tau, h.value);
        check_temperature(tau, t, dt_dtau)?;
        Ok(Interp { value: Temperature { t, dt_dtau }, location: h.location })
    }

    /// T and its partial derivatives with respect to tau, Teff and log g, as
    /// the T(tau) laws of CESAM-style codes give them. The derivatives in
    /// Teff and log g include how q changes across the grid (see
    /// [`Grid::alpha_d`] for which triangle is used on an edge); they are
    /// zero for the relations that do not depend on (Teff, log g).
    pub fn t_of_tau_d(&self, teff: f64, log_g: f64, tau: f64) -> Result<Interp<TemperatureD>, Error> {
        let tau = error::positive("tau", tau)?;
        let l = self.local(teff, log_g, true)?;
        let h = l.hopf(tau);
        let (t, dt_dtau) = hopf::temperature(teff, tau, h);
        check_temperature(tau, t, dt_dtau)?;
        let g = l.q_grad(tau);
        let dt_dq = 0.25 * t / (tau + h.q);
        let value = TemperatureD {
            t,
            dt_dtau,
            dt_dteff: t / teff + dt_dq * g.dq_du / (teff * LN_10),
            dt_dlog_g: dt_dq * g.dq_dv,
        };
        if !(value.dt_dteff.is_finite() && value.dt_dlog_g.is_finite()) {
            // A Teff so small (or large) that dT/dTeff leaves the doubles.
            return Err(Error::InvalidArgument { name: "teff", value: teff, expected: "a Teff for which dT/dTeff is within the range of a double" });
        }
        Ok(Interp { value, location: l.location })
    }

    /// The factor on the diffusion-approximation radiative gradient that
    /// makes the structure follow the relation, 1 + dq/dtau: from
    /// d T^4 / d tau = (3/4) Teff^4 (1 + dq/dtau) (docs/method.md).
    #[inline]
    pub fn gradr_factor(&self, teff: f64, log_g: f64, tau: f64) -> Result<Interp<f64>, Error> {
        let h = self.hopf_q(teff, log_g, tau)?;
        Ok(Interp { value: 1.0 + h.value.dq_dtau, location: h.location })
    }

    /// The Rosseland optical depth at which the relation gives T (K).
    /// [`Error::NoSolution`] for T at or below T(tau -> 0).
    pub fn tau_of_t(&self, teff: f64, log_g: f64, t: f64) -> Result<Interp<f64>, Error> {
        match self.tau_of_t_fast(teff, log_g, t) {
            Some((tau, outside)) => Ok(Interp { value: tau, location: located(teff, log_g, outside) }),
            None => self.tau_of_t_located(teff, log_g, t),
        }
    }

    /// (4/3) (T/Teff)^4: tau + q(tau) at the root.
    #[inline(always)]
    fn tau_plus_q(teff: f64, t: f64) -> f64 {
        let ratio = t / teff;
        4.0 / 3.0 * (ratio * ratio) * (ratio * ratio)
    }

    /// [`Ttau::tau_of_t`] for the grid where the cell table answers alone
    /// (see [`Ttau::hopf_q_fast`]) and there is a root: the general path's
    /// tau bit for bit; None for any other call.
    #[inline]
    pub(crate) fn tau_of_t_fast(&self, teff: f64, log_g: f64, t: f64) -> Option<(f64, Option<(f64, f64)>)> {
        if self.relation != Relation::Grid || !(t > 0.0 && t < f64::INFINITY) {
            return None;
        }
        let table = self.grid.hopf.as_ref()?;
        let w = self.grid.tri.weights_fast(teff, crate::fastlog::log10_fast(teff)?, log_g)?;
        let r = Self::tau_plus_q(teff, t);
        if !r.is_finite() {
            return None;
        }
        Some((table.solve(&w.nodes, &w.w, r).ok()?, w.outside))
    }

    /// [`Ttau::tau_of_t`] by the general path.
    pub(crate) fn tau_of_t_located(&self, teff: f64, log_g: f64, t: f64) -> Result<Interp<f64>, Error> {
        let t = error::positive("t", t)?;
        let l = self.local(teff, log_g, false)?;
        let r = Self::tau_plus_q(teff, t);
        if !r.is_finite() {
            // tau would be about r: beyond the range of a double.
            return Err(Error::InvalidArgument { name: "t", value: t, expected: "T/Teff < 1e77, so that tau is finite" });
        }
        let solved = match &l.source {
            Source::Table(table, w, _) => table.solve(&w.nodes, &w.w, r),
            Source::Analytic(a) => solve_analytic(*a, r),
        };
        match solved {
            Ok(tau) => Ok(Interp { value: tau, location: l.location }),
            Err(q0) => Err(Error::NoSolution { t, t_min: teff * (0.75 * q0).sqrt().sqrt() }),
        }
    }

    /// tau_eff, where T = Teff: tau_eff + q(tau_eff) = 4/3.
    pub fn tau_eff(&self, teff: f64, log_g: f64) -> Result<Interp<f64>, Error> {
        self.tau_of_t(teff, log_g, teff)
    }
}

fn check_temperature(tau: f64, t: f64, dt_dtau: f64) -> Result<(), Error> {
    if t.is_finite() && dt_dtau.is_finite() {
        Ok(())
    } else {
        Err(Error::InvalidArgument { name: "tau", value: tau, expected: "Teff and tau for which T is within the range of a double" })
    }
}

/// The tau > 0 with tau + q(tau) = r for an analytic relation (whose q
/// increases with tau, so there is at most one); `Err(q0)` below T(tau -> 0).
fn solve_analytic(relation: Analytic, r: f64) -> Result<f64, f64> {
    let (q0, q_inf) = relation.limits();
    if !(r > q0) {
        return Err(q0);
    }
    // q0 <= q <= q_inf brackets the root.
    let (a, b) = ((r - q_inf).max(0.0), r - q0);
    if q0 == q_inf {
        return Ok(b);
    }
    let tau = hopf::safeguarded_newton(a, b, a + 0.5 * (b - a), |tau| {
        let h = relation.hopf(tau);
        (tau + h.q - r, 1.0 + h.dq_dtau)
    });
    Ok(tau)
}

/// Where a fast-path answer was found: inside, or outside with its nearest
/// hull point in (log10 Teff, log g).
fn located(teff: f64, log_g: f64, outside: Option<(f64, f64)>) -> Location {
    match outside {
        None => Location::Inside,
        Some(nearest) => Location::Outside(crate::grid::Outside::new(teff, log_g, nearest)),
    }
}
