"""make bench (mk/atmosphere.mk): the reference of the comparison with MESA's
atm module (docs/performance.md, "Atmosphere"), written independently of the
library: SciPy's DOP853 at rtol = atol = 1e-13 on the same problem (an ideal
gas of mean molecular weight 0.6 with radiation, kappa = 2.5e-31 rho^(1/2)
T^9, P(0) = a T(0)^4/3, T^4 = 3/4 Teff^4 (tau + q(tau)) with q of the
Eddington or the solar Hopf (VAL C) relation), and its partials by
Richardson-extrapolated differences of the reference's ln P.

    python atm_reference.py OUT_EDDINGTON OUT_VAL_C
    python atm_reference.py --mesa OUT_MESA
    python atm_reference.py --table OUT... [OUT_MESA_TABLE]

reads what bench/atm_mesa.c printed for each relation and prints the table;
with --mesa, what bench/mesa_atm.f90 printed (MESA's own integration); with
--table, what bench/atm_table.c printed (every tolerance, with and without
partials) and mesa_atm.f90's "table" lines, and prints the cost-accuracy
tables of docs/performance.md. The grid relation's q(tau) is the library's
own (HOPF_Q through ctypes, TRAMPEDACH_LIB or target/release): the
integration of the reference stays independent of the library's.
"""
import ctypes
import math
import os
import sys

from scipy.integrate import solve_ivp

A_RAD = 4.0 * 5.670374419e-5 / 2.99792458e10  # erg cm^-3 K^-4 (MESA's crad)
K_B, M_U, MU = 1.380649e-16, 1.66053906660e-24, 0.6

Q = {
    "eddington": lambda tau: 2.0 / 3.0,
    # MESA's solar_Hopf: the VAL C fit (Sonoi et al. 2019's coefficients, as the library's val_c).
    "val_c": lambda tau: 1.0361 - 0.3134 * math.exp(-2.44799995 * tau) - 0.29589999 * math.exp(-30.0 * tau),
}

# MESA 26.4.1's atm_eval_T_tau_varying on this problem at its default errtol
# 1e-7, as measured before this work (ranges over the same 12 cases; measured
# outside this repository, not by this script).
MESA = "560-1350 calls, 260-630 us (hot path, -O2), ln P off by 8.5e-6 to 3.7e-3, partials by finite differences (3x the calls), dlnP/dlnkap = 0"


_LIB = None

# ln tau of the grid's tabulated depths (data/TtauFeH0.dat: the first column of its depth rows).
with open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data", "TtauFeH0.dat")) as _f:
    GRID_DEPTHS = [float(line.split()[0]) * math.log(10) for line in _f.readlines()[6:] if line.strip()]


def grid_q(teff, logg):
    """q(tau) of the grid relation at (teff, logg), from the library's HOPF_Q."""
    global _LIB
    if _LIB is None:
        here = os.path.dirname(os.path.abspath(__file__))
        _LIB = ctypes.CDLL(os.environ.get("TRAMPEDACH_LIB", os.path.join(here, "..", "target", "release", "libtrampedach.so")))
    D = ctypes.c_double
    q, dq, ierr = D(), D(), ctypes.c_int()

    def f(tau):
        _LIB.hopf_q_(ctypes.byref(D(teff)), ctypes.byref(D(logg)), ctypes.byref(D(max(tau, 1e-100))),
                     ctypes.byref(q), ctypes.byref(dq), ctypes.byref(ierr))
        assert ierr.value >= 0, ierr.value
        return q.value
    return f


def kappa(lnp, lnt):
    p, t = math.exp(lnp), math.exp(lnt)
    pgas = p - A_RAD * t**4 / 3.0
    if not pgas > 0.0:
        raise ValueError("no gas: P <= a T^4/3")
    rho = pgas * MU * M_U / (K_B * t)
    return 2.5e-31 * math.sqrt(rho) * t**9


def ln_p(relation, lnteff, lng, lnf, tau_b):
    """ln P at tau_b: DOP853 in s = ln tau for z = ln(P - P(0)), from
    tau = 1e-14 tau_b, where the start's error decays 1e14-fold by tau_b."""
    teff, g = math.exp(lnteff), math.exp(lng)
    q = grid_q(teff, lng / math.log(10)) if relation == "grid" else Q[relation]
    p0 = 0.25 * A_RAD * teff**4 * q(0.0)

    def lnt(tau):
        return lnteff + 0.25 * math.log(0.75 * (tau + q(tau)))

    def rhs(s, z):
        tau = math.exp(s)
        k = math.exp(lnf) * kappa(math.log(p0 + math.exp(z[0])), lnt(tau))
        return [tau * g / (k * math.exp(z[0]))]

    tau0 = 1e-14 * tau_b
    z = math.log(g * tau0 / 1e-10)
    for _ in range(200):  # Q = (1 + a) g tau0 / kappa, a = 1/2 at the top
        z = math.log(1.5 * g * tau0 / (math.exp(lnf) * kappa(math.log(p0 + math.exp(z)), lnt(tau0))))
    # The grid's q is a C1 cubic between its tabulated depths: the
    # integration ends at each of them, as the library's steps do.
    edges = [math.log(tau0)] + [x for x in GRID_DEPTHS if relation == "grid" and math.log(tau0) < x < math.log(tau_b)] + [math.log(tau_b)]
    for a, b in zip(edges, edges[1:]):
        sol = solve_ivp(rhs, (a, b), [z], method="DOP853", rtol=1e-13, atol=1e-13)
        assert sol.success, sol.message
        z = sol.y[0, -1]
    return math.log(p0 + math.exp(z))


def richardson(f, h=2e-3):
    d = lambda h: (f(h) - f(-h)) / (2 * h)
    return (4 * d(h / 2) - d(h)) / 3


def main(paths):
    cases, tols = [], []
    for path in paths:
        for line in open(path):
            w = line.split()
            if w[0] == "case":
                cases.append(w[1:])
            elif w[0] == "tol":
                tols.append(w[1:])
    print("TTAU_ATMOSPHERE on MESA's problem (ideal gas + radiation, mu = 0.6, kappa = 2.5e-31 rho^0.5 T^9),")
    print("default tolerance, P(0) = a T(0)^4/3 in the library; errors against SciPy DOP853 at 1e-13")
    print("(partials: Richardson differences of the reference). Times: opacity routine included, min of 21 runs of 20 calls.\n")
    print(f"{'relation':10} {'star':8} {'tau_b':>6} {'calls':>6} {'us':>8} {'ln P error':>11} {'partial error':>14}")
    worst = [0.0, 0.0]
    ref_cache = {}
    for rel, star, teff, logg, taub, calls, us, lnp, dte, dg, dk in cases:
        lt, lg, tb = math.log(float(teff)), float(logg) * math.log(10), float(taub)
        ref = ln_p(rel, lt, lg, 0.0, tb)
        ref_cache[(rel, star, taub)] = ref
        parts = [
            (float(dte), richardson(lambda e: ln_p(rel, lt + e, lg, 0.0, tb))),
            (float(dg), richardson(lambda e: ln_p(rel, lt, lg + e, 0.0, tb))),
            (float(dk), richardson(lambda e: ln_p(rel, lt, lg, e, tb))),
        ]
        ep = max(abs(a - b) for a, b in parts)
        el = abs(float(lnp) - ref)
        worst = [max(worst[0], el), max(worst[1], ep)]
        print(f"{rel:10} {star:8} {tb:6.3g} {calls:>6} {float(us):8.1f} {el:11.1e} {ep:14.1e}")
    print(f"\nworst: ln P {worst[0]:.1e}, partials {worst[1]:.1e}")
    print(f"MESA 26.4.1 atm_eval_T_tau_varying, errtol 1e-7 (measured before, at -O2): {MESA}\n")
    print("What each tolerance costs (TTAU_SET_ATMOSPHERE(TOL, 1, IERR); tau_b = 2/3):\n")
    print(f"{'relation':10} {'star':8} {'TOL':>8} {'calls':>6} {'us':>8} {'ln P error':>11}")
    for rel, star, teff, logg, taub, tol, calls, us, lnp in tols:
        ref = ref_cache.get((rel, star, taub))
        if ref is None:
            ref = ln_p(rel, math.log(float(teff)), float(logg) * math.log(10), 0.0, float(taub))
        print(f"{rel:10} {star:8} {float(tol):8.0e} {calls:>6} {float(us):8.1f} {abs(float(lnp) - ref):11.1e}")


def mesa(path):
    """MESA's atm_eval_T_tau_varying (bench/mesa_atm.f90) against the reference."""
    print("MESA 26.4.1 atm_eval_T_tau_varying on the same problem, errtol 1e-7 (its default), measured")
    print("here; errors against the same reference. Its partials: d ln P/d ln Teff by centred")
    print("differences in Teff; d ln P/d ln g and d ln P/d ln kappa as it returns them.\n")
    print(f"{'relation':10} {'star':8} {'tau_b':>6} {'calls':>6} {'us':>8} {'ln P error':>11} {'dlnP/dlnTeff err':>17} {'dlnP/dlng':>18} {'dlnP/dlnkap':>19}")
    for line in open(path):
        w = line.split()
        if w[0] != "case":
            continue
        rel, star, teff, logg, taub, calls, us, lnp, dte, dg, dk = w[1:]
        lt, lg, tb = math.log(float(teff)), float(logg) * math.log(10), float(taub)
        ref = ln_p(rel, lt, lg, 0.0, tb)
        dte_ref = richardson(lambda e: ln_p(rel, lt + e, lg, 0.0, tb))
        dg_ref = richardson(lambda e: ln_p(rel, lt, lg + e, 0.0, tb))
        dk_ref = richardson(lambda e: ln_p(rel, lt, lg, e, tb))
        print(f"{rel:10} {star:8} {tb:6.3g} {calls:>6} {float(us):8.1f} {abs(float(lnp) - ref):11.1e} "
              f"{abs(float(dte) - dte_ref):17.1e} {float(dg):8.3g} (is {dg_ref:6.4f}) {float(dk):8.3g} (is {dk_ref:7.4f})")


TABLE_STARS = [("Sun", "Sun (5772 K, 4.438)"), ("K_dwarf", "K dwarf (4400 K, 4.6)"), ("giant", "giant (4800 K, 2.5)")]


def table(paths):
    """The cost-accuracy tables: per relation, per TOL, per star, opacity
    calls and ln P error with partials (TTAU_ATMOSPHERE) and without
    (TTAU_ATMOSPHERE_P); MESA's rows where its output is given."""
    ours, theirs = {}, {}
    for path in paths:
        for line in open(path):
            w = line.split()
            if w[0] == "table":
                rel, star, teff, logg, taub, routine, tol, calls, us, lnp = w[1:]
                ours[(rel, float(tol), star, routine)] = (int(calls), float(us), float(lnp), float(teff), float(logg), float(taub))
            elif w[0] == "mtable":
                rel, star, teff, logg, taub, routine, errtol, calls, us, lnp = w[1:]
                theirs[(rel, float(errtol), star, routine)] = (int(calls), float(us), float(lnp), float(teff), float(logg), float(taub))
    refs = {}

    def ref(rel, star, teff, logg, taub):
        if (rel, star) not in refs:
            refs[(rel, star)] = ln_p(rel, math.log(teff), logg * math.log(10), 0.0, taub)
        return refs[(rel, star)]

    rels = sorted({k[0] for k in ours}, key=["grid", "eddington", "val_c"].index)
    print("Cost and accuracy of the atmosphere (make bench-atm-table): ideal gas of mu = 0.6 with radiation,")
    print("kappa = 2.5e-31 rho^(1/2) T^9, P(0) = a T(0)^4/3, tau_base = 2/3; opacity calls per boundary and the")
    print("error of ln P against SciPy DOP853 at rtol = atol = 1e-13; 'with' TTAU_ATMOSPHERE (partials),")
    print("'without' TTAU_ATMOSPHERE_P; MESA: atm_eval_T_tau_varying at its errtol, with and without its partials.\n")
    for rel in rels:
        print(f"#### {rel}\n")
        head = " | ".join(f"{label}: calls with / without | ln P error with / without" for _, label in TABLE_STARS)
        print(f"| TOL | {head} |")
        print("| ---: |" + " ---: | ---: |" * len(TABLE_STARS))
        # The library's rows (TOL), then MESA's (errtol): calls and ln P error
        # with / without partials, star by star.
        for rows, name, default in ((ours, "", 5e-9), (theirs, "MESA errtol ", 1e-7)):
            for tol in sorted({k[1] for k in rows if k[0] == rel}, reverse=True):
                cells = []
                for star, _ in TABLE_STARS:
                    f, p = rows[(rel, tol, star, "full")], rows[(rel, tol, star, "p")]
                    r = ref(rel, star, *f[3:])
                    cells.append(f"{f[0]} / {p[0]} | {abs(f[2] - r):.1e} / {abs(p[2] - r):.1e}")
                label = f"{name}{tol:.0e}" + (" (default)" if tol == default else "")
                print(f"| {label} | " + " | ".join(cells) + " |")
        print()


if __name__ == "__main__":
    if sys.argv[1] == "--mesa":
        mesa(sys.argv[2])
    elif sys.argv[1] == "--table":
        table(sys.argv[2:])
    else:
        main(sys.argv[1:])
