//! One T(tau) relation on one grid: q(tau) and its derivatives, the
//! temperature T^4 = (3/4) Teff^4 [tau + q(tau)] and its inverse (the one
//! place these formulas are written), and the radiative-gradient factor
//! that carries the relation through the envelope.
//!
//! Each routine has up to three paths, each answering what the one before
//! could not: `*_if_clear` for a point clear inside a triangle (the short
//! path of the C boundary), `*_by_cells` wherever the cell table answers
//! alone (clear inside, or outside), and `*_general` for every call. They
//! give the same bits wherever more than one answers.

use std::f64::consts::LN_10;
use std::sync::Arc;

use crate::error::{self, Error};
use crate::grid::Grid;
use crate::hopf::{Hopf, Hopf2, HopfAt, QGrad};
use crate::locate::WeightGradient;
use crate::located::{Interp, Location};
use crate::relation::{Analytic, Kind, Relation, Table};
use crate::roots;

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

/// T and dT/dtau from T^4 = (3/4) Teff^4 [tau + q].
#[inline(always)]
pub(crate) fn temperature(teff: f64, tau: f64, h: Hopf) -> Temperature {
    let s = tau + h.q;
    let t = teff * (0.75 * s).sqrt().sqrt();
    // (The division beside the square roots, not after them.)
    Temperature { t, dt_dtau: t * (0.25 * (1.0 + h.dq_dtau) / s) }
}

/// ln T from the relation, ln Teff given: ln T = ln Teff + ln(3/4 (tau + q))/4.
/// d ln T/dq = 1/(4 (tau + q)).
#[inline(always)]
pub(crate) fn ln_temperature(ln_teff: f64, tau: f64, q: f64) -> f64 {
    ln_teff + 0.25 * (0.75 * (tau + q)).ln()
}

/// tau + q(tau) where the relation gives T: (4/3) (T/Teff)^4, or None
/// where that is not a finite double with room to spare (T/Teff >= 1e76).
/// Nothing overflows on the way (codes trap overflow: -ffpe-trap): the
/// callers hold Teff in the physical window (>= 100 K), so T/Teff is
/// finite, and the power is taken of the clamped ratio, since the compiler
/// may compute both sides of a branch.
#[inline(always)]
fn tau_plus_q(teff: f64, t: f64) -> Option<f64> {
    let ratio = t / teff;
    let clamped = ratio.min(1e76);
    let r2 = clamped * clamped;
    let r = 4.0 / 3.0 * r2 * r2;
    (ratio < 1e76).then_some(r)
}

/// Where q comes from at one point (Teff, log g).
#[derive(Clone, Copy, Debug)]
enum Source<'a> {
    /// A row of the table, and how the weights change across the grid
    /// (None where q does not depend on the point: grid_solar).
    Table(HopfAt<'a>, Option<WeightGradient>),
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

impl<'a> Local<'a> {
    /// q and its derivatives in log10 Teff and log10 g at fixed tau.
    #[inline]
    pub(crate) fn q_grad(&self, tau: f64) -> QGrad {
        match &self.source {
            Source::Table(at, Some(g)) => at.with_gradient(tau, g),
            Source::Table(at, None) => QGrad { q: at.eval(tau).q, dq_du: 0.0, dq_dv: 0.0 },
            Source::Analytic(a) => QGrad { q: a.hopf(tau).q, dq_du: 0.0, dq_dv: 0.0 },
        }
    }

    /// The first ln tau > s where q(tau) has a jump in a derivative that
    /// matters: dq/dtau at the ends of a table or the hold of the Ball fit,
    /// d2q/dtau2 where it jumps by more than `jump(tau, q)` (in log10 tau).
    pub(crate) fn next_kink(&self, s: f64, jump: impl Fn(f64, f64) -> f64) -> f64 {
        match &self.source {
            Source::Table(at, _) => at.next_kink(s, jump),
            Source::Analytic(a) => a.next_break(s),
        }
    }

    /// The depth above which q is constant or linear in tau: the top of a
    /// table (q is held above it), the hold of the Ball fit, or 1 for the
    /// exponential fits (linear in tau for tau << 1).
    pub(crate) fn top(&self) -> f64 {
        match &self.source {
            Source::Table(at, _) => at.top(),
            Source::Analytic(a) => a.kink().map_or(1.0, f64::exp),
        }
    }

    /// q and dq/dtau at tau.
    #[inline(always)]
    pub(crate) fn hopf(&self, tau: f64) -> Hopf {
        match &self.source {
            Source::Table(at, _) => at.eval(tau),
            Source::Analytic(a) => a.hopf(tau),
        }
    }

    /// q and its first two derivatives at tau.
    pub(crate) fn hopf2(&self, tau: f64) -> Hopf2 {
        match &self.source {
            Source::Table(at, _) => at.eval2(tau),
            Source::Analytic(a) => a.hopf2(tau),
        }
    }

    /// The tau > 0 with tau + q(tau) = r; `Err(q0)` when there is none.
    fn solve(&self, r: f64) -> Result<f64, f64> {
        match &self.source {
            Source::Table(at, _) => at.solve(r),
            Source::Analytic(a) => solve_analytic(*a, r),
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
                let grad = gradient.then(|| g.locator().gradient(&w));
                (Source::Table(HopfAt::new(g.hopf_table()?, &w), grad), location)
            }
            Kind::Table(Table::SolarSimulation) => {
                error::check_point(teff, log_g)?;
                let table = g.hopf_table()?;
                let sun = g.solar_node().ok_or_else(|| Error::NoSolarSimulation { source: Arc::clone(g.source_text()) })?;
                (Source::Table(HopfAt::node(table, sun), None), Location::Inside)
            }
            Kind::Analytic(a) => {
                error::check_point(teff, log_g)?;
                (Source::Analytic(a), Location::Inside)
            }
        };
        Ok(Local { source, teff, location })
    }

    /// q(tau) and dq/dtau at (Teff in K, log g in cgs dex) and tau > 0;
    /// outside the grid those of the nearest boundary point (`Location::Outside`).
    #[inline]
    pub fn hopf_q(&self, teff: f64, log_g: f64, tau: f64) -> Result<Interp<Hopf>, Error> {
        match self.hopf_q_by_cells(teff, log_g, tau) {
            Some((value, nearest)) => Ok(Interp { value, location: Location::of(teff, log_g, nearest) }),
            None => self.hopf_q_general(teff, log_g, tau),
        }
    }

    /// [`Ttau::hopf_q`] by the general path.
    #[inline(never)]
    pub(crate) fn hopf_q_general(&self, teff: f64, log_g: f64, tau: f64) -> Result<Interp<Hopf>, Error> {
        let tau = error::depth("tau", tau)?;
        let l = self.local(teff, log_g, false)?;
        Ok(Interp { value: l.hopf(tau), location: l.location })
    }

    /// The grid's q at a point clear inside a triangle, found from its
    /// cell: the shortest path (None for any other call).
    #[inline(always)]
    pub(crate) fn hopf_q_if_clear(&self, teff: f64, log_g: f64, tau: f64) -> Option<Hopf> {
        if self.relation != Relation::Grid || !error::within(tau, error::TAU_MIN, error::TAU_MAX) {
            return None;
        }
        let table = self.grid.hopf_if_any()?;
        let u = crate::fastlog::log10_fast(teff)?;
        // The cell's record alone: no call on this path (a cell of several
        // triangles is the next path's).
        let w = self.grid.locator().weights_if_clear(teff, u, log_g)?;
        HopfAt::new(table, &w).eval_x(tau, crate::fastlog::log10_depth(tau))
    }

    /// The grid's q where the cell table answers alone (clear inside a
    /// triangle, or outside, when the nearest boundary point in
    /// (log10 Teff, log g) comes with it), at any tau > 0: the general
    /// path's values bit for bit (None for any other call, bad arguments
    /// included, which take the general path).
    #[inline(always)]
    pub(crate) fn hopf_q_by_cells(&self, teff: f64, log_g: f64, tau: f64) -> Option<(Hopf, Option<(f64, f64)>)> {
        if self.relation != Relation::Grid || !error::within(tau, error::TAU_MIN, error::TAU_MAX) {
            return None;
        }
        let table = self.grid.hopf_if_any()?;
        let w = self.grid.locator().weights_by_cells(teff, crate::fastlog::log10_fast(teff)?, log_g)?;
        Some((HopfAt::new(table, &w).eval_x(tau, crate::fastlog::log10_depth(tau))?, w.outside))
    }

    /// q(tau), dq/dtau and d2q/dtau2 at (Teff in K, log g in cgs dex) and
    /// tau > 0. For the grid, the second derivative is that of the cubic in
    /// log10 tau, converted to tau (at a tabulated depth, that of the interval
    /// above it: q is C1, not C2, there); beyond the table it is 0.
    pub fn hopf_q2(&self, teff: f64, log_g: f64, tau: f64) -> Result<Interp<Hopf2>, Error> {
        let tau = error::depth("tau", tau)?;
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
        for &t in tau {
            error::depth("tau", t)?;
        }
        let l = self.local(teff, log_g, false)?;
        for k in 0..tau.len() {
            let h = l.hopf(tau[k].max(error::TAU_MIN));
            q[k] = h.q;
            dq_dtau[k] = h.dq_dtau;
        }
        Ok(l.location)
    }

    /// [`Ttau::t_of_tau`] on the path of [`Ttau::hopf_q_if_clear`].
    #[inline(always)]
    pub(crate) fn t_of_tau_if_clear(&self, teff: f64, log_g: f64, tau: f64) -> Option<Temperature> {
        let t = temperature(teff, tau, self.hopf_q_if_clear(teff, log_g, tau)?);
        (t.t.is_finite() && t.dt_dtau.is_finite()).then_some(t)
    }

    /// [`Ttau::t_of_tau`] on the path of [`Ttau::hopf_q_by_cells`].
    #[inline(always)]
    pub(crate) fn t_of_tau_by_cells(&self, teff: f64, log_g: f64, tau: f64) -> Option<(Temperature, Option<(f64, f64)>)> {
        let (h, nearest) = self.hopf_q_by_cells(teff, log_g, tau)?;
        let t = temperature(teff, tau, h);
        (t.t.is_finite() && t.dt_dtau.is_finite()).then_some((t, nearest))
    }

    /// T (K) and dT/dtau from T^4 = (3/4) Teff^4 [tau + q(tau)].
    #[inline]
    pub fn t_of_tau(&self, teff: f64, log_g: f64, tau: f64) -> Result<Interp<Temperature>, Error> {
        match self.t_of_tau_by_cells(teff, log_g, tau) {
            Some((value, nearest)) => Ok(Interp { value, location: Location::of(teff, log_g, nearest) }),
            None => self.t_of_tau_general(teff, log_g, tau),
        }
    }

    /// [`Ttau::t_of_tau`] by the general path.
    pub(crate) fn t_of_tau_general(&self, teff: f64, log_g: f64, tau: f64) -> Result<Interp<Temperature>, Error> {
        let h = self.hopf_q_general(teff, log_g, tau)?;
        let t = temperature(teff, tau, h.value);
        check_temperature(tau, &t)?;
        Ok(Interp { value: t, location: h.location })
    }

    /// T and its partial derivatives with respect to tau, Teff and log g, as
    /// the T(tau) laws of CESAM-style codes give them. The derivatives in
    /// Teff and log g include how q changes across the grid (see
    /// [`Grid::alpha_d`] for which triangle is used on an edge); they are
    /// zero for the relations that do not depend on (Teff, log g).
    pub fn t_of_tau_d(&self, teff: f64, log_g: f64, tau: f64) -> Result<Interp<TemperatureD>, Error> {
        let tau = error::depth("tau", tau)?;
        let l = self.local(teff, log_g, true)?;
        let h = l.hopf(tau);
        let t = temperature(teff, tau, h);
        check_temperature(tau, &t)?;
        let g = l.q_grad(tau);
        let dt_dq = 0.25 * t.t / (tau + h.q);
        let value = TemperatureD { t: t.t, dt_dtau: t.dt_dtau, dt_dteff: t.t / teff + dt_dq * g.dq_du / (teff * LN_10), dt_dlog_g: dt_dq * g.dq_dv };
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
        match self.tau_of_t_by_cells(teff, log_g, t) {
            Some((tau, nearest)) => Ok(Interp { value: tau, location: Location::of(teff, log_g, nearest) }),
            None => self.tau_of_t_general(teff, log_g, t),
        }
    }

    /// [`Ttau::tau_of_t`] on the path of [`Ttau::hopf_q_if_clear`], where
    /// the table is usual and there is a root ([`HopfAt::solve_if_usual`]):
    /// the general path's tau bit for bit; None for any other call.
    #[inline(always)]
    pub(crate) fn tau_of_t_if_clear(&self, teff: f64, log_g: f64, t: f64) -> Option<f64> {
        if self.relation != Relation::Grid || !error::positive_finite(t) {
            return None;
        }
        let table = self.grid.hopf_if_any()?;
        let u = crate::fastlog::log10_fast(teff)?;
        let w = self.grid.locator().weights_if_clear(teff, u, log_g)?;
        let r = tau_plus_q(teff, t)?;
        HopfAt::new(table, &w).solve_if_usual(r)?.ok()
    }

    /// [`Ttau::tau_of_t`] for the grid where the cell table answers alone
    /// (see [`Ttau::hopf_q_by_cells`]) and there is a root: the general
    /// path's tau bit for bit; None for any other call.
    #[inline]
    pub(crate) fn tau_of_t_by_cells(&self, teff: f64, log_g: f64, t: f64) -> Option<(f64, Option<(f64, f64)>)> {
        if self.relation != Relation::Grid || !error::positive_finite(t) {
            return None;
        }
        let table = self.grid.hopf_if_any()?;
        let w = self.grid.locator().weights_by_cells(teff, crate::fastlog::log10_fast(teff)?, log_g)?;
        let r = tau_plus_q(teff, t)?;
        Some((HopfAt::new(table, &w).solve(r).ok()?, w.outside))
    }

    /// [`Ttau::tau_of_t`] by the general path.
    pub(crate) fn tau_of_t_general(&self, teff: f64, log_g: f64, t: f64) -> Result<Interp<f64>, Error> {
        let t = error::positive("t", t)?;
        let l = self.local(teff, log_g, false)?;
        let Some(r) = tau_plus_q(teff, t) else {
            // tau would be about r: beyond the range of a double.
            return Err(Error::InvalidArgument { name: "t", value: t, expected: "T/Teff < 1e76, so that tau is finite" });
        };
        match l.solve(r) {
            Ok(tau) => Ok(Interp { value: tau, location: l.location }),
            Err(q0) => Err(Error::NoSolution { t, t_min: teff * (0.75 * q0).sqrt().sqrt() }),
        }
    }

    /// tau_eff, where T = Teff: tau_eff + q(tau_eff) = 4/3.
    pub fn tau_eff(&self, teff: f64, log_g: f64) -> Result<Interp<f64>, Error> {
        self.tau_of_t(teff, log_g, teff)
    }
}

fn check_temperature(tau: f64, t: &Temperature) -> Result<(), Error> {
    if t.t.is_finite() && t.dt_dtau.is_finite() {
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
    let tau = roots::safeguarded_newton(a, b, a + 0.5 * (b - a), |tau| {
        let h = relation.hopf(tau);
        (tau + h.q - r, 1.0 + h.dq_dtau)
    });
    Ok(tau)
}

/// The grid's own relation, and any other on it.
impl Grid {
    /// The T(tau) relation `relation` on this grid: q(tau), T(tau) and
    /// tau(T) as that relation gives them.
    pub fn ttau(&self, relation: Relation) -> Ttau<'_> {
        Ttau::new(self, relation)
    }

    /// q(tau) and dq/dtau at (Teff in K, log g in cgs dex) and Rosseland
    /// optical depth tau > 0, interpolated in the grid. Beyond the table q
    /// is held at its end value and dq/dtau = 0.
    #[inline]
    pub fn hopf_q(&self, teff: f64, log_g: f64, tau: f64) -> Result<Interp<Hopf>, Error> {
        self.ttau(Relation::Grid).hopf_q(teff, log_g, tau)
    }

    /// [`Grid::hopf_q`] at many depths `tau` for one (Teff, log g), located once.
    pub fn hopf_q_many(&self, teff: f64, log_g: f64, tau: &[f64], q: &mut [f64], dq_dtau: &mut [f64]) -> Result<Location, Error> {
        self.ttau(Relation::Grid).hopf_q_many(teff, log_g, tau, q, dq_dtau)
    }

    /// T (K) and dT/dtau from T^4 = (3/4) Teff^4 [tau + q(tau)], q from the grid.
    #[inline]
    pub fn t_of_tau(&self, teff: f64, log_g: f64, tau: f64) -> Result<Interp<Temperature>, Error> {
        self.ttau(Relation::Grid).t_of_tau(teff, log_g, tau)
    }

    /// The Rosseland optical depth at which the grid's T(tau) relation gives
    /// T (K). [`Error::NoSolution`] for T at or below T(tau -> 0).
    pub fn tau_of_t(&self, teff: f64, log_g: f64, t: f64) -> Result<Interp<f64>, Error> {
        self.ttau(Relation::Grid).tau_of_t(teff, log_g, t)
    }

    /// tau_eff, where T = Teff: tau_eff + q(tau_eff) = 4/3.
    pub fn tau_eff(&self, teff: f64, log_g: f64) -> Result<Interp<f64>, Error> {
        self.tau_of_t(teff, log_g, teff)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The short paths of HOPF_Q, T_OF_TAU and TAU_OF_T (`*_if_clear`, and
    /// `*_by_cells` inside and outside the hull) give the general path's
    /// values bit for bit wherever they answer, at random points and depths
    /// (above, inside and below the table, its tabulated depths and their
    /// neighbours included), and they do answer most calls.
    #[test]
    fn the_short_paths_give_the_general_paths_bits() {
        let grid = Grid::embedded();
        let r = grid.ttau(Relation::Grid);
        let x = grid.hopf_table().unwrap().log_tau().to_vec();
        let mut depths: Vec<f64> = x
            .iter()
            .flat_map(|&v| {
                let tau = 10f64.powf(v);
                [tau, tau.next_up(), tau.next_down()]
            })
            .collect();
        let mut rng = crate::TestRng(0x5EED_0FDE_9745_0001);
        depths.extend((0..400).map(|_| 10f64.powf(-7.0 + 12.0 * rng.next())));
        let (mut clear, mut cells, mut roots) = (0usize, 0usize, 0usize);
        let same = |a: [f64; 2], b: [f64; 2]| a[0].to_bits() == b[0].to_bits() && a[1].to_bits() == b[1].to_bits();
        for _ in 0..400 {
            let teff = 10f64.powf(3.55 + 0.32 * rng.next());
            let log_g = 1.8 + 3.2 * rng.next();
            for &tau in &depths {
                let general = r.hopf_q_general(teff, log_g, tau).unwrap().value;
                let g = [general.q, general.dq_dtau];
                if let Some(h) = r.hopf_q_if_clear(teff, log_g, tau) {
                    assert!(same([h.q, h.dq_dtau], g), "HOPF_Q ({teff}, {log_g}, {tau}): {h:?} {general:?}");
                    clear += 1;
                }
                if let Some((h, _)) = r.hopf_q_by_cells(teff, log_g, tau) {
                    assert!(same([h.q, h.dq_dtau], g), "HOPF_Q by cells ({teff}, {log_g}, {tau})");
                    cells += 1;
                }
                let t = r.t_of_tau_general(teff, log_g, tau).unwrap().value;
                for fast in [r.t_of_tau_if_clear(teff, log_g, tau), r.t_of_tau_by_cells(teff, log_g, tau).map(|v| v.0)].into_iter().flatten() {
                    assert!(same([fast.t, fast.dt_dtau], [t.t, t.dt_dtau]), "T_OF_TAU ({teff}, {log_g}, {tau})");
                }
                // TAU_OF_T at that T, and at a T a little off it.
                for temperature in [t.t, t.t * (1.0 + 1e-3 * (rng.next() - 0.5))] {
                    let Ok(back) = r.tau_of_t_general(teff, log_g, temperature) else { continue };
                    for fast in [r.tau_of_t_if_clear(teff, log_g, temperature), r.tau_of_t_by_cells(teff, log_g, temperature).map(|v| v.0)].into_iter().flatten() {
                        assert_eq!(fast.to_bits(), back.value.to_bits(), "TAU_OF_T ({teff}, {log_g}, {temperature})");
                        roots += 1;
                    }
                }
            }
        }
        let calls = 400 * depths.len();
        assert!(clear > calls / 4 && cells > calls / 2 && roots > calls, "{clear} {cells} {roots} of {calls}");
    }
}
