//! The Dormand & Prince (1980) embedded Runge-Kutta pair of orders 5 and 4,
//! with error control and Shampine's continuous extension of order 4: the
//! integrator of the atmosphere. Coefficients from Hairer, Norsett & Wanner,
//! "Solving Ordinary Differential Equations I" (2nd ed.), Table 5.2 and the
//! dense output of Sect. II.6.
//!
//! Written for this crate rather than taken from an ODE crate because the
//! atmosphere needs four things together: no heap allocation per integration,
//! an early stop with the caller's error when the opacity routine fails,
//! dense output at arbitrary given depths, and fixed-size state vectors of 1
//! or 4 components.

/// Why an integration stopped early: the right-hand side's own error, or the
/// point reached and why.
#[derive(Debug)]
pub(crate) enum Stop<E> {
    Rhs(E),
    Failed { x: f64, reason: &'static str },
}

/// Step-size control.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Control {
    /// Absolute tolerance on every component, per step, for x >= x_relax.
    pub tol: f64,
    /// Above x_relax the tolerance is tol * exp(relax (x_relax - x)): for a
    /// contracting problem, where an error made there decays by at least
    /// that much on its way to x_relax. 0 for the usual control.
    pub relax: f64,
    pub x_relax: f64,
    /// First trial step.
    pub h0: f64,
    /// Largest step, past x_cap (a step reaching past it ends at most
    /// h_max beyond it); -inf for every step.
    pub h_max: f64,
    pub x_cap: f64,
    /// Most steps (accepted and rejected) before giving up.
    pub max_steps: usize,
}

impl Control {
    /// The tolerance per step at x.
    pub(crate) fn tol_at(&self, x: f64) -> f64 {
        self.tol * (self.relax * (self.x_relax - x).max(0.0)).exp()
    }
}

/// Work done by one integration.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Stats {
    /// Accepted steps.
    pub steps: usize,
    /// Rejected steps.
    pub rejected: usize,
    /// Evaluations of the right-hand side.
    pub evaluations: usize,
}

/// One accepted step from x0 to x0 + h, with its dense output.
pub(crate) struct Dense<const N: usize> {
    pub x0: f64,
    pub h: f64,
    r: [[f64; N]; 5],
}

impl<const N: usize> Dense<N> {
    /// Shampine's continuous extension of the step from (x0, y) to
    /// (x0 + h, y_new), from the stages k1, k3 .. k7.
    fn of_step(x0: f64, h: f64, y: &[f64; N], y_new: &[f64; N], k: [&[f64; N]; 6]) -> Dense<N> {
        let [k1, _, _, _, _, k7] = k;
        Dense {
            x0,
            h,
            r: [
                *y,
                std::array::from_fn(|i| y_new[i] - y[i]),
                std::array::from_fn(|i| h * k1[i] - (y_new[i] - y[i])),
                std::array::from_fn(|i| (y_new[i] - y[i]) - h * k7[i] - (h * k1[i] - (y_new[i] - y[i]))),
                combine(&[0.0; N], h, [D1, D3, D4, D5, D6, D7], k),
            ],
        }
    }

    /// The solution at x in [x0, x0 + h], to the order of the extension.
    pub(crate) fn at(&self, x: f64) -> [f64; N] {
        let t = (x - self.x0) / self.h;
        let s = 1.0 - t;
        let r = &self.r;
        std::array::from_fn(|i| r[0][i] + t * (r[1][i] + s * (r[2][i] + t * (r[3][i] + s * r[4][i]))))
    }
}

const C2: f64 = 1.0 / 5.0;
const C3: f64 = 3.0 / 10.0;
const C4: f64 = 4.0 / 5.0;
const C5: f64 = 8.0 / 9.0;
const A21: f64 = 1.0 / 5.0;
const A31: f64 = 3.0 / 40.0;
const A32: f64 = 9.0 / 40.0;
const A41: f64 = 44.0 / 45.0;
const A42: f64 = -56.0 / 15.0;
const A43: f64 = 32.0 / 9.0;
const A51: f64 = 19372.0 / 6561.0;
const A52: f64 = -25360.0 / 2187.0;
const A53: f64 = 64448.0 / 6561.0;
const A54: f64 = -212.0 / 729.0;
const A61: f64 = 9017.0 / 3168.0;
const A62: f64 = -355.0 / 33.0;
const A63: f64 = 46732.0 / 5247.0;
const A64: f64 = 49.0 / 176.0;
const A65: f64 = -5103.0 / 18656.0;
const A71: f64 = 35.0 / 384.0;
const A73: f64 = 500.0 / 1113.0;
const A74: f64 = 125.0 / 192.0;
const A75: f64 = -2187.0 / 6784.0;
const A76: f64 = 11.0 / 84.0;
// Fifth- minus fourth-order weights: the local error estimate.
const E1: f64 = 71.0 / 57600.0;
const E3: f64 = -71.0 / 16695.0;
const E4: f64 = 71.0 / 1920.0;
const E5: f64 = -17253.0 / 339200.0;
const E6: f64 = 22.0 / 525.0;
const E7: f64 = -1.0 / 40.0;
// Continuous extension.
const D1: f64 = -12715105075.0 / 11282082432.0;
const D3: f64 = 87487479700.0 / 32700410799.0;
const D4: f64 = -10690763975.0 / 1880347072.0;
const D5: f64 = 701980252875.0 / 199316789632.0;
const D6: f64 = -1453857185.0 / 822651844.0;
const D7: f64 = 69997945.0 / 29380423.0;

/// y + h * sum_j a_j k_j, componentwise.
#[inline(always)]
fn combine<const N: usize, const M: usize>(y: &[f64; N], h: f64, a: [f64; M], k: [&[f64; N]; M]) -> [f64; N] {
    std::array::from_fn(|i| {
        let mut s = 0.0;
        for j in 0..M {
            s += a[j] * k[j][i];
        }
        y[i] + h * s
    })
}

/// Integrate y' = f(x, y) from (x0, y0) to x_end > x0. `f` may fail with its
/// own error: at (x0, y0) that stops the integration; at a step's stages it
/// rejects the step, tried again four times shorter, with the next steps
/// kept below half the failed one until they have grown back (doubling the
/// limit at every accepted step). The stages of a step too long for the
/// problem can leave the solution's range (the pair has negative weights),
/// and an opacity routine may refuse a state no accepted step reaches. The
/// error stands only when the step can get no shorter or the steps run out.
/// `next_break(x)` gives the first point after x where the right-hand side
/// is not smooth (a jump in a derivative): steps end there rather than
/// cross it, which would cost the method its order. `on_step` sees every accepted step (for dense output)
/// and may stop it too. Returns y(x_end).
pub(crate) fn integrate<const N: usize, E>(
    mut f: impl FnMut(f64, &[f64; N]) -> Result<[f64; N], E>,
    x0: f64,
    y0: [f64; N],
    x_end: f64,
    control: Control,
    mut next_break: impl FnMut(f64) -> f64,
    mut on_step: impl FnMut(&Dense<N>) -> Result<(), E>,
) -> Result<([f64; N], Stats), Stop<E>> {
    let mut stats = Stats::default();
    let (mut x, mut y) = (x0, y0);
    let mut k1 = f(x, &y).map_err(Stop::Rhs)?;
    stats.evaluations += 1;
    let mut brk = next_break(x);
    let mut h = control.h0.min(x_end - x);
    let mut last_rejected = false;
    // A refusal at a stage since the last accepted step (the error if the steps cannot get past it), and the limit it puts on the steps.
    let (mut refused, mut h_stage): (Option<E>, f64) = (None, f64::INFINITY);
    while x < x_end {
        if stats.steps + stats.rejected >= control.max_steps {
            return Err(refused.map_or(Stop::Failed { x, reason: "too many steps" }, Stop::Rhs));
        }
        // End at the next break or the end; stretch the step to it rather
        // than leave a sliver (Hairer's 1.01). A break within rounding of
        // the end is the end.
        let stop = if brk < x_end - 1e-12 * x_end.abs().max(1.0) { brk } else { x_end };
        h = h.min((control.x_cap - x).max(0.0) + control.h_max).min(h_stage);
        let last = x + 1.01 * h >= stop;
        if last {
            h = stop - x;
        }
        if !(h > 1e-14 * x.abs().max(1.0)) {
            return Err(refused.map_or(Stop::Failed { x, reason: "step size underflow" }, Stop::Rhs));
        }
        let x_new = if last { stop } else { x + h };
        let (k3, k4, k5, k6, k7, y_new) = match stages(&mut f, x, &y, h, &k1, x_new) {
            Ok(k) => k,
            Err(e) => {
                (refused, h_stage, h, last_rejected) = (Some(e), h_stage.min(0.5 * h), 0.25 * h, true);
                stats.rejected += 1;
                continue;
            }
        };
        stats.evaluations += 6;
        let err_vec = combine(&[0.0; N], h, [E1, E3, E4, E5, E6, E7], [&k1, &k3, &k4, &k5, &k6, &k7]);
        let local = err_vec.iter().fold(0.0f64, |m, e| m.max(e.abs()));
        let err = local / control.tol_at(x_new);
        if !err.is_finite() {
            // A step so long that the state left the doubles: try shorter.
            stats.rejected += 1;
            h *= 0.1;
            last_rejected = true;
            continue;
        }
        if err <= 1.0 {
            on_step(&Dense::of_step(x, h, &y, &y_new, [&k1, &k3, &k4, &k5, &k6, &k7])).map_err(Stop::Rhs)?;
            refused = None;
            h_stage *= 2.0;
            stats.steps += 1;
            x = x_new;
            y = y_new;
            k1 = k7;
            if x >= brk {
                brk = next_break(x);
            }
            // Grow by at most 5, not at all just after a rejection; err = 0
            // is floored (pow(0, -0.2) would divide by zero, a trap in debug).
            h *= (0.9 * err.max(1e-30).powf(-0.2)).clamp(0.2, if last_rejected { 1.0 } else { 5.0 });
            last_rejected = false;
        } else {
            stats.rejected += 1;
            h *= (0.9 * err.powf(-0.2)).max(0.2);
            last_rejected = true;
        }
    }
    Ok((y, stats))
}

/// The stages k3 .. k7 of one Dormand-Prince step from (x, y) of length h
/// (k7 at (x_new, y_new)), and y_new; k2 is needed only for them.
#[allow(clippy::type_complexity)]
#[inline(always)]
fn stages<const N: usize, E>(
    f: &mut impl FnMut(f64, &[f64; N]) -> Result<[f64; N], E>,
    x: f64,
    y: &[f64; N],
    h: f64,
    k1: &[f64; N],
    x_new: f64,
) -> Result<([f64; N], [f64; N], [f64; N], [f64; N], [f64; N], [f64; N]), E> {
    let k2 = f(x + C2 * h, &combine(y, h, [A21], [k1]))?;
    let k3 = f(x + C3 * h, &combine(y, h, [A31, A32], [k1, &k2]))?;
    let k4 = f(x + C4 * h, &combine(y, h, [A41, A42, A43], [k1, &k2, &k3]))?;
    let k5 = f(x + C5 * h, &combine(y, h, [A51, A52, A53, A54], [k1, &k2, &k3, &k4]))?;
    let k6 = f(x + h, &combine(y, h, [A61, A62, A63, A64, A65], [k1, &k2, &k3, &k4, &k5]))?;
    let y_new = combine(y, h, [A71, A73, A74, A75, A76], [k1, &k3, &k4, &k5, &k6]);
    let k7 = f(x_new, &y_new)?;
    Ok((k3, k4, k5, k6, k7, y_new))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn control(tol: f64) -> Control {
        Control { tol, relax: 0.0, x_relax: 0.0, h0: 0.1, h_max: f64::INFINITY, x_cap: f64::NEG_INFINITY, max_steps: 100_000 }
    }

    fn solve<const N: usize>(f: impl Fn(f64, &[f64; N]) -> [f64; N], y0: [f64; N], x1: f64, tol: f64) -> ([f64; N], Stats) {
        integrate(|x, y| Ok::<_, ()>(f(x, y)), 0.0, y0, x1, control(tol), |_| f64::INFINITY, |_| Ok(())).unwrap()
    }

    #[test]
    fn meets_its_tolerance_on_problems_with_closed_forms() {
        // y' = y: e^x. y'' = -y as a system: (cos, -sin). y' = -2 x y^2: 1/(1 + x^2).
        for tol in [1e-6, 1e-9, 1e-12] {
            let (y, _) = solve(|_, y: &[f64; 1]| [y[0]], [1.0], 2.0, tol);
            assert!((y[0] - 2f64.exp()).abs() < 50.0 * tol * 2f64.exp(), "exp: {} at tol {tol}", y[0] - 2f64.exp());
            let (y, _) = solve(|_, y: &[f64; 2]| [y[1], -y[0]], [1.0, 0.0], 10.0, tol);
            assert!((y[0] - 10f64.cos()).abs() < 100.0 * tol && (y[1] + 10f64.sin()).abs() < 100.0 * tol, "oscillator at tol {tol}");
            let (y, _) = solve(|x, y: &[f64; 1]| [-2.0 * x * y[0] * y[0]], [1.0], 5.0, tol);
            assert!((y[0] - 1.0 / 26.0).abs() < 50.0 * tol, "rational at tol {tol}");
        }
    }

    #[test]
    fn is_of_fifth_order() {
        // With fixed steps (huge tolerance, h0 = h_max = h) the error of
        // y' = cos(x) y shrinks by 2^5 per halving of h.
        let exact = (3f64.sin()).exp();
        let err = |h: f64| {
            let c = Control { tol: 1e300, relax: 0.0, x_relax: 0.0, h0: h, h_max: h, x_cap: f64::NEG_INFINITY, max_steps: 1_000_000 };
            let (y, _) = integrate(|x, y: &[f64; 1]| Ok::<_, ()>([x.cos() * y[0]]), 0.0, [1.0], 3.0, c, |_| f64::INFINITY, |_| Ok(())).unwrap();
            (y[0] - exact).abs()
        };
        let (e1, e2) = (err(0.1), err(0.05));
        let order = (e1 / e2).log2();
        assert!((4.6..5.6).contains(&order), "observed order {order} ({e1:e}, {e2:e})");
    }

    #[test]
    fn steps_end_at_breaks_and_keep_the_order_there() {
        // y' = |x - 1| y: a kink in the right-hand side at x = 1.
        // y = exp(x - x^2/2) below 1, exp(1/2 + (x-1)^2/2) above.
        let f = |x: f64, y: &[f64; 1]| Ok::<_, ()>([(x - 1.0).abs() * y[0]]);
        let exact = (0.5f64 + 0.5).exp();
        let run = |brk: f64| {
            let mut ends = Vec::new();
            let (y, _) = integrate(f, 0.0, [1.0], 2.0, control(1e-11), |x| if x < brk { brk } else { f64::INFINITY }, |d| {
                ends.push(d.x0 + d.h);
                Ok(())
            })
            .unwrap();
            (y[0], ends)
        };
        let (y, ends) = run(1.0);
        assert!(ends.contains(&1.0), "a step ends at the break");
        assert!((y - exact).abs() < 1e-10, "with the break: error {:e}", y - exact);
        // Without it the error control still copes, but only by many short steps.
        let (y, without) = run(f64::INFINITY);
        assert!((y - exact).abs() < 1e-8, "without: error {:e}", y - exact);
        assert!(without.len() >= ends.len(), "{} vs {} steps", without.len(), ends.len());
    }

    #[test]
    fn dense_output_is_of_fourth_order_between_steps() {
        let mut worst = 0.0f64;
        let c = Control { tol: 1e300, relax: 0.0, x_relax: 0.0, h0: 0.05, h_max: 0.05, x_cap: f64::NEG_INFINITY, max_steps: 1_000_000 };
        integrate(
            |_, y: &[f64; 2]| Ok::<_, ()>([y[1], -y[0]]),
            0.0,
            [0.0, 1.0],
            6.0,
            c,
            |_| f64::INFINITY,
            |d| {
                for k in 1..10 {
                    let x = d.x0 + d.h * k as f64 / 10.0;
                    let y = d.at(x);
                    worst = worst.max((y[0] - x.sin()).abs()).max((y[1] - x.cos()).abs());
                }
                Ok(())
            },
        )
        .unwrap();
        // h^5 = 3e-7 per step: the continuous extension's error is of that order.
        assert!(worst < 3e-8, "dense output error {worst:e}");
        assert!(worst > 0.0);
    }

    #[test]
    fn a_trial_state_the_right_hand_side_refuses_rejects_the_step() {
        // y' = y from 1; the right-hand side refuses any y above the exact
        // solution by more than 1e-6 relative, which only the trial states
        // of long steps reach: shorter steps get past, to the same answer.
        let f = |x: f64, y: &[f64; 1]| if y[0] > x.exp() * (1.0 + 1e-6) { Err("refused") } else { Ok([y[0]]) };
        let c = Control { h0: 1.0, ..control(1e-10) };
        let (y, stats) = integrate(f, 0.0, [1.0], 2.0, c, |_| f64::INFINITY, |_| Ok(())).unwrap();
        assert!((y[0] - 2f64.exp()).abs() < 1e-8 * 2f64.exp(), "{}", y[0]);
        assert!(stats.rejected > 0, "{stats:?}");
        // A refusal at the start point stops it at once.
        let r = integrate(|_, _: &[f64; 1]| Err::<[f64; 1], _>("at once"), 0.0, [1.0], 2.0, control(1e-8), |_| f64::INFINITY, |_| Ok(()));
        assert!(matches!(r, Err(Stop::Rhs("at once"))));
    }

    #[test]
    fn a_stage_outside_the_solutions_range_is_retried_shorter() {
        // y' = -y, y > 0 always, but a long step's second stage y (1 - h/5)
        // is negative once h > 5, where this right-hand side fails.
        let f = |_: f64, y: &[f64; 1]| if y[0] < 0.0 { Err("negative") } else { Ok([-y[0]]) };
        let (y, stats) = integrate(f, 0.0, [1.0], 60.0, control(1e-3), |_| f64::INFINITY, |_| Ok(())).unwrap();
        assert!(y[0] >= 0.0 && y[0] < 1e-3 && stats.rejected > 0, "{y:?} {stats:?}");
    }

    #[test]
    fn stops_on_the_right_hand_sides_error_and_on_too_many_steps() {
        let r = integrate(|x, y: &[f64; 1]| if x > 1.0 { Err("boom") } else { Ok([y[0]]) }, 0.0, [1.0], 2.0, control(1e-8), |_| f64::INFINITY, |_| Ok(()));
        assert!(matches!(r, Err(Stop::Rhs("boom"))));
        let c = Control { max_steps: 3, ..control(1e-12) };
        let r = integrate(|_, y: &[f64; 1]| Ok::<_, ()>([y[0]]), 0.0, [1.0], 20.0, c, |_| f64::INFINITY, |_| Ok(()));
        assert!(matches!(r, Err(Stop::Failed { reason: "too many steps", x }) if x > 0.0 && x < 20.0));
    }
}
