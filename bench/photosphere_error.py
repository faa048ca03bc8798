"""The simple photosphere against the integrated atmosphere (docs/atmosphere.md).

TTAU_PHOTOSPHERE, P = TAUB g/kappa + a T(0)^4/3 with one kappa, taken at its
own base as MESA's mode 0 takes cell 1's (the converged model: kappa =
kappa(P, T(TAUB)) with P the photosphere's own), against TTAU_ATMOSPHERE
with the same opacity integrated from tau -> 0 (bench/surface_physics.py:
a Saha EOS, Ferguson et al. 2005 and OPAL opacities), through the C ABI.

    python bench/photosphere_error.py FERGUSON_TRON OPAL_GS98HZ [--lib LIBTRAMPEDACH_SO]

Columns: ln P_phot - ln P_atm at TAUB; what kappa ~ Q^a (Q = P - P(0), a
the base's) predicts, Q_phot/Q_atm = (1 + a)^(-1/(1 + a)) (the photosphere's
kappa is taken at its own, lower, P: a factor 1.34 rather than 1 + a = 1.6
for a = 0.6);
and, with the boundary at TAUB, the error that remains at tau_eff when the
layers below TAUB are integrated with the right opacity (as a code's own
cells below its outer one do): hydrostatic equilibrium from (TAUB,
P_phot) down to tau_eff by SciPy's DOP853 at rtol 1e-12 (stopping at the
q table's depths), against the library's
P(tau_eff). Two checks are printed: the same integration from the library's
own P_atm(TAUB) (reproduces P_atm(tau_eff)), and an independent integration of
the whole atmosphere from tau = 1e-16 (SciPy, the same way, in ln(P - P(0)), P_gas = P -
P(0) - a (T^4 - T(0)^4)/3 computed from the column, so without the roundoff
that bench/surface_physics.py floors; a trial stage without gas gets a slope
that makes the step rejected) against the library's ln P.
"""
import argparse
import math
import os
import platform
import sys
import time

import numpy as np
import scipy
from scipy.integrate import solve_ivp

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from surface_physics import A_RAD, Library, Microphysics  # noqa: E402

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
STARS = [
    ("sim 36, coolest dwarf", 4185.499, 4.74),
    ("sim 37", 4531.499, 4.74),
    ("Sun", 5772.0, 4.438),
    ("giant", 4700.0, 2.5),
    ("hot dwarf", 6400.0, 4.3),
]


# The depths of TtauFeH0.dat's q(tau) table: q is a C1 cubic between them,
# its curvature jumps there, and an integration steps to each (as the
# library's does).
TABLE_LOGTAU = -4.5 + np.arange(82) * 6.5 / 81


def piecewise(rhs, s_a, s_b, y_a, keep=()):
    """DOP853 from s_a to s_b (s = ln tau) stopping at each tabulated depth
    and at the s of keep; returns y at s_b and at each of keep."""
    stops = sorted({s_b, *keep, *[x * math.log(10.0) for x in TABLE_LOGTAU if s_a < x * math.log(10.0) < s_b]})
    y, out = [y_a], {}
    s = s_a
    for e in stops:
        if e <= s:
            out[e] = y[0]
            continue
        sol = solve_ivp(rhs, (s, e), y, method="DOP853", rtol=1e-12, atol=1e-12)
        assert sol.success, sol.message
        y, s = [sol.y[0, -1]], e
        out[e] = y[0]
    return out[s_b], [out[k] for k in keep]


def photosphere_at_base(lib, micro, teff, logg, taub, lnp):
    """The simple photosphere with kappa at its own base: Newton on ln P,
    from the guess lnp."""
    lnT = math.log(lib.t_of_tau(teff, logg, taub))
    p0 = A_RAD * lib.t_of_tau(teff, logg, 1e-30) ** 4 / 3.0
    for _ in range(100):
        k, a, _ = micro.kappa(lnp, lnT)
        new = lib.photosphere(teff, logg, taub, k)[0]
        r = math.exp(-new) * p0  # P(0)/P
        step = (lnp - new) / (1.0 + a * (1.0 - r))
        lnp -= step
        if abs(step) < 1e-13:
            break
    k, a, _ = micro.kappa(lnp, lnT)
    return lnp, k, a


def integrate_down(lib, micro, teff, logg, tau_a, lnp_a, tau_b):
    """ln P at tau_b from ln P at tau_a: dP/dtau = g/kappa(P, T(tau))."""
    g = 10.0**logg

    def rhs(s, y):
        tau = math.exp(s)
        lnT = math.log(lib.t_of_tau(teff, logg, tau))
        k = micro.kappa(y[0], lnT)[0]
        return [tau * g / (k * math.exp(y[0]))]

    return piecewise(rhs, math.log(tau_a), math.log(tau_b), lnp_a)[0]


def independent(lib, micro, teff, logg, taus):
    """ln P at taus from tau = 1e-16 by SciPy, carrying y = ln(P - P(0))."""
    g = 10.0**logg
    q0 = lib.hopf_q(teff, logg, 1e-30)[0]
    p0 = 0.25 * A_RAD * teff**4 * q0

    def pgas(tau, Q):
        q = lib.hopf_q(teff, logg, tau)[0]
        return Q - 0.25 * A_RAD * teff**4 * (tau + q - q0)

    def rhs(s, y):
        tau = math.exp(s)
        if y[0] > 700.0:
            nogas[0] += 1
            return [1e3]
        Q = math.exp(y[0])
        pg = pgas(tau, Q)
        if not pg > 0:
            # a trial stage with no gas (the top of a hot star, where kappa
            # rises as rho falls): a slope far off, so that the error control
            # rejects the step and shrinks it
            nogas[0] += 1
            return [1e3]
        try:
            k = micro.kappa_of_pgas(pg, lib.t_of_tau(teff, logg, tau))
        except ValueError:  # a trial stage far off the tables: rejected the same way
            nogas[0] += 1
            return [1e3]
        return [tau * g / (k * Q)]

    nogas = [0]
    tau0 = 1e-16
    T0 = lib.t_of_tau(teff, logg, tau0)
    Q = g * tau0 / 1e-3
    for _ in range(100):
        Q = g * tau0 / micro.kappa_of_pgas(pgas(tau0, Q), T0)
    _, ys = piecewise(rhs, math.log(tau0), math.log(taus[-1]), math.log(Q), keep=list(np.log(taus)))
    return np.log(p0 + np.exp(np.array(ys))), nogas[0]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("ferguson")
    ap.add_argument("opal")
    ap.add_argument("--lib", default=os.path.join(REPO, "target", "release", "libtrampedach.so"))
    args = ap.parse_args()
    t0 = time.time()
    lib = Library(args.lib)
    micro = Microphysics(args.ferguson, args.opal, X=0.70, Z=0.02)
    print(f"# {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}, {platform.node()}, {platform.machine()}, "
          f"Python {platform.python_version()}, NumPy {np.__version__}, SciPy {scipy.__version__}")
    print(f"# {args.lib}")
    print("# X = 0.70, Z = 0.02; grid relation; P(0) = a T(0)^4/3 in both")
    print("| star | TAUB | T [K] | kappa at base | a = dlnkap/dlnP | P_atm [dyn/cm2] | ln P_phot - ln P_atm "
          "| power-law estimate | ln P error left at tau_eff | dlnP/dlnkap (atm) |")
    print("| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
    checks, indep, rejected = [], [], 0
    for name, teff, logg in STARS:
        te = lib.tau_eff(teff, logg)
        lnp_eff = lib.atmosphere(teff, logg, te, micro.kappa)[0]
        for label, taub in (("1e-4", 1e-4), ("3.2e-4 tau_eff", 3.2e-4 * te), ("1e-2", 1e-2), ("tau_eff", te)):
            lnp_atm, lnT, dk = lib.atmosphere(teff, logg, taub, micro.kappa)
            lnp_ph, k, a = photosphere_at_base(lib, micro, teff, logg, taub, lnp_atm)
            p0 = A_RAD * lib.t_of_tau(teff, logg, 1e-30) ** 4 / 3.0
            # kappa ~ Q^aq (Q = P - P(0)): Q_atm = (1 + aq) g tau / kappa(Q_atm),
            # Q_phot = g tau / kappa(Q_phot), so Q_phot/Q_atm = (1 + aq)^(-1/(1 + aq))
            q_atm = math.exp(lnp_atm) - p0
            aq = a * q_atm / math.exp(lnp_ph)
            est = math.log(p0 + q_atm * (1.0 + aq) ** (-1.0 / (1.0 + aq))) - lnp_atm
            if taub < te:
                left = integrate_down(lib, micro, teff, logg, taub, lnp_ph, te) - lnp_eff
                ctrl = integrate_down(lib, micro, teff, logg, taub, lnp_atm, te) - lnp_eff
                checks.append(abs(ctrl))
                left_s = f"{left:+.2e}"
            else:
                left_s = f"{lnp_ph - lnp_atm:+.4f} (the boundary itself)"
            print(f"| {name} | {label} = {taub:.3g} | {math.exp(lnT):.0f} | {k:.3e} | {a:.3f} | {math.exp(lnp_atm):.4e} | "
                  f"{lnp_ph - lnp_atm:+.4f} | {est:+.4f} | {left_s} | {dk:.3f} |")
            sys.stdout.flush()
        taus = np.array(sorted({1e-4, 3.2e-4 * te, 1e-2, te, 1.0}))
        ind, n = independent(lib, micro, teff, logg, taus)
        rejected += n
        for tau, li in zip(taus, ind):
            indep.append(abs(li - lib.atmosphere(teff, logg, tau, micro.kappa)[0]))
    print(f"# check: integrating down from the library's own P_atm(TAUB) gives its P_atm(tau_eff) to {max(checks):.1e} in ln P")
    print(f"# check: an independent integration from tau = 1e-16 (SciPy DOP853, P_gas from the column) gives the "
          f"library's ln P at 1e-4, 3.2e-4 tau_eff, 1e-2, tau_eff and 1 to {max(indep):.1e} "
          f"({rejected} trial stages there without gas or off the tables, rejected)")
    print(f"# {micro.calls} opacity calls, {micro.floored} with P_gas floored (worst P_gas/P {micro.worst:.2g}), "
          f"{lib.refused} refused; {time.time() - t0:.0f} s")


if __name__ == "__main__":
    main()
