//! Root finding shared by every T(tau) relation: a bracketed Newton
//! iteration that cannot leave its bracket, and a binary search.

/// The root of g in [a, b], where g(a) < 0 < g(b): Newton steps from
/// `start`, bisection whenever a step would leave the shrinking bracket,
/// to the resolution of a double. `g` returns (g, dg/dtau), or both times
/// the same positive factor.
pub(crate) fn safeguarded_newton(mut a: f64, mut b: f64, start: f64, g: impl Fn(f64) -> (f64, f64)) -> f64 {
    let mut tau = start;
    let (mut previous, mut newton_before) = (f64::INFINITY, false);
    for _ in 0..200 {
        let (value, slope) = g(tau);
        if value == 0.0 {
            break;
        }
        if value < 0.0 {
            a = tau;
        } else {
            b = tau;
        }
        let newton = tau - value / slope;
        let next = if newton > a && newton < b { newton } else { a + 0.5 * (b - a) };
        let step = (next - tau).abs();
        tau = next;
        if step <= 1e-15 * tau || b - a <= 1e-15 * tau {
            break;
        }
        // Two Newton steps in a row, converging quadratically (each the
        // square of the last, in ratio), predict the error after this one,
        // step (step / previous)^2: when that is below the resolution of a
        // double, one evaluation of g is saved.
        if next == newton && newton_before && step * step * step <= 1e-17 * tau * previous * previous {
            break;
        }
        (previous, newton_before) = (step, next == newton);
    }
    tau
}

/// First i in 0..n for which `below(i)` is false, for `below` true then false.
pub(crate) fn partition(n: usize, below: impl Fn(usize) -> bool) -> usize {
    let (mut lo, mut hi) = (0, n);
    while lo < hi {
        let mid = lo + (hi - lo) / 2;
        if below(mid) {
            lo = mid + 1;
        } else {
            hi = mid;
        }
    }
    lo
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn newton_finds_closed_form_roots_to_rounding() {
        // tau^3 = 2 on [0, 4]; and a root where Newton from the start would
        // leave the bracket (atan is flat far out).
        let r = safeguarded_newton(0.0, 4.0, 3.9, |t| (t * t * t - 2.0, 3.0 * t * t));
        assert!((r - 2f64.cbrt()).abs() <= 2e-15 * r, "{r}");
        let r = safeguarded_newton(-1.0, 30.0, 29.0, |t| ((t - 1.0).atan(), 1.0 / (1.0 + (t - 1.0) * (t - 1.0))));
        assert!((r - 1.0).abs() <= 1e-15, "{r}");
    }

    #[test]
    fn partition_is_the_first_false() {
        for n in 0..20 {
            for k in 0..=n {
                assert_eq!(partition(n, |i| i < k), k);
            }
        }
    }
}
