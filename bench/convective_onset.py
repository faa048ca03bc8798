"""Where the atmosphere must end (docs/atmosphere.md).

Along the atmosphere the library integrates (TTAU_ATMOSPHERE_PROFILE through
the C ABI, at 301 depths from tau = 1e-4 to 100: P(tau) from hydrostatic
equilibrium with a real opacity, T(tau) of the grid relation), evaluate the Schwarzschild criterion and the local
mixing-length flux of Boehm-Vitense's MLT with Paper II's form factors (MESA's
ML1; bench/surface_physics.py says which EOS, opacity and MLT): nabla_rad =
kappa P (1 + dq/dtau) / (4 g (tau + q)), the gradient the radiative T(tau)
imposes; nabla_ad of the EOS; F_conv/F where nabla_rad > nabla_ad, alpha =
ALPHA_INTERP of the star.

    python bench/convective_onset.py FERGUSON_TRON OPAL_GS98HZ [--lib LIBTRAMPEDACH_SO]
                                     [--f4 F4] [--profile TEFF LOGG]

FERGUSON_TRON is Ferguson et al. (2005)'s g98.7.02.tron (X = 0.70, Z = 0.02)
and OPAL_GS98HZ the OPAL GS98hz file (the table of the same X, Z is read);
neither is in this repository (docs/atmosphere.md says where they are).
--lib is the library (default target/release/libtrampedach.so of this
repository: `make` or `cargo build --release --lib`); NumPy and SciPy are
needed, the Python package is not. --f4 sets the optical-thickness factor of
the radiative losses (0, ML1's and the paper's, by default); --profile prints
the column of one star (every fifth depth).

F_conv/F is local: MLT's answer at each (P, T) of the radiative atmosphere.
Where it is small the structure is the radiative one and the number is what a
self-consistent model gives; where it is large the real gradient is below
nabla_rad and the radiative T(tau) no longer describes the layer.
"""
import argparse
import math
import os
import platform
import sys
import time

import numpy as np
import scipy

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from surface_physics import ML1, Library, Microphysics, mlt  # noqa: E402

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# The two coolest dwarfs at their nodes in TtauFeH0.dat (Table 1 of Paper II
# rounds them to 4185 and 4531 K; 4185.0 K is just outside the grid).
STARS = [
    ("sim 36, coolest dwarf", 4185.499, 4.74),
    ("sim 37, next coolest dwarf", 4531.499, 4.74),
    ("Sun", 5772.0, 4.438),
    ("giant", 4700.0, 2.5),
    ("hot dwarf", 6400.0, 4.3),
]


def column(lib, micro, teff, logg, taus, f4):
    """P, T, kappa, nabla_rad, nabla_ad, nabla, F_conv/F, omega at taus."""
    g = 10.0**logg
    alpha = lib.alpha(teff, logg)
    lnp, lnt = lib.atmosphere_profile(teff, logg, taus, micro.kappa)
    P, T = np.exp(lnp), np.exp(lnt)
    qs = [lib.hopf_q(teff, logg, tau) for tau in taus]
    th = micro.eos.thermo(P, T)
    out = []
    for i, tau in enumerate(taus):
        kap, rho = micro.kappa_direct(P[i], T[i])
        q, dq = qs[i]
        grad_rad = kap * P[i] * (1.0 + dq) / (4.0 * g * (tau + q))
        grad_ad = float(th["grad_ad"][i])
        ff = dict(ML1, f4=f4)
        grad, fconv, gam, omega = mlt(alpha, float(th["cp"][i]), float(th["delta"][i]), g, rho, P[i], T[i],
                                      kap, grad_rad, grad_ad, **ff)
        sp = th["species"]
        logR = math.log10(rho) - 3.0 * (math.log10(T[i]) - 6.0)
        out.append(dict(tau=tau, P=P[i], T=T[i], rho=rho, kappa=kap, logR=logR, grad_rad=grad_rad, grad_ad=grad_ad,
                        grad=grad, fconv=fconv, omega=omega,
                        h2=float(2 * sp["n_h2"][i] / sp["nH"][i]), hp=float(sp["n_hp"][i] / sp["nH"][i])))
    return alpha, out


def crossing(rows, key, level):
    """The first tau (from the top) where rows[key] - level changes sign
    upwards, by linear interpolation in log tau; None if it never does."""
    for a, b in zip(rows, rows[1:]):
        fa, fb = a[key] - level, b[key] - level
        if fa <= 0.0 < fb:
            la, lb = math.log10(a["tau"]), math.log10(b["tau"])
            return 10.0 ** (la + (lb - la) * (-fa) / (fb - fa))
    return None


def intervals(rows):
    """The tau intervals where nabla_rad > nabla_ad: (first convective depth,
    last convective depth, or None if it reaches the last depth)."""
    out, start = [], None
    for i, r in enumerate(rows):
        conv = r["grad_rad"] > r["grad_ad"]
        if conv and start is None:
            start = r["tau"]
        if not conv and start is not None:
            out.append((start, rows[i - 1]["tau"]))
            start = None
    if start is not None:
        out.append((start, None))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("ferguson")
    ap.add_argument("opal")
    ap.add_argument("--lib", default=os.path.join(REPO, "target", "release", "libtrampedach.so"))
    ap.add_argument("--f4", type=float, default=0.0)
    ap.add_argument("--profile", nargs=2, type=float, metavar=("TEFF", "LOGG"))
    args = ap.parse_args()
    t0 = time.time()
    lib = Library(args.lib)
    micro = Microphysics(args.ferguson, args.opal, X=0.70, Z=0.02)
    print(f"# {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}, {platform.node()}, {platform.processor() or platform.machine()}, "
          f"Python {platform.python_version()}, NumPy {np.__version__}, SciPy {scipy.__version__}")
    print(f"# {args.lib}")
    print(f"# X = 0.70, Z = 0.02; ML1 form factors, f4 = {args.f4:g}; grid relation; P(0) = a T(0)^4/3")
    grid = 10.0 ** np.arange(-4.0, 2.0 + 1e-9, 0.02)
    if args.profile:
        teff, logg = args.profile
        alpha, rows = column(lib, micro, teff, logg, grid, args.f4)
        print(f"# Teff {teff:g} K, log g {logg:g}, alpha {alpha:.4f}, tau_eff {lib.tau_eff(teff, logg):.4f}")
        print("# log tau      T         P          rho      log R   kappa   nabla_rad nabla_ad   nabla  Fconv/F   omega   x(H2)    x(H+)")
        for r in rows[::5]:
            print(f"{math.log10(r['tau']):7.2f} {r['T']:8.1f} {r['P']:10.4e} {r['rho']:10.3e} {r['logR']:6.2f} {r['kappa']:9.3e} "
                  f"{r['grad_rad']:8.4f} {r['grad_ad']:8.4f} {r['grad']:8.4f} {r['fconv']:8.4f} {r['omega']:8.3e} "
                  f"{r['h2']:8.2e} {r['hp']:8.2e}")
        return
    print("| star | Teff, log g | alpha | tau_eff | nabla_rad > nabla_ad at tau | F_conv/F = 1 % at tau | "
          "F_conv/F at tau_eff | at 2/3 | at 1 | at 2 | nabla_ad, nabla_rad at tau = 1 |")
    print("| --- | --- | ---: | ---: | --- | ---: | ---: | ---: | ---: | ---: | --- |")

    def pct(f):
        return "0" if f == 0.0 else f"{100 * f:.2g} %"

    lr = []
    for name, teff, logg in STARS:
        alpha, rows = column(lib, micro, teff, logg, grid, args.f4)
        lr += [(r["logR"], name, r["tau"]) for r in rows]
        te = float(lib.tau_eff(teff, logg))
        _, at = column(lib, micro, teff, logg, np.array([te, 2.0 / 3.0, 1.0, 2.0]), args.f4)
        iv = intervals(rows)
        ivs = ", ".join(f"{a:.3g}-{b:.3g}" if b else f"from {a:.3g}" for a, b in iv) or "none above 100"
        one = crossing(rows, "fconv", 0.01)
        one_s = f"{one:.3g}" if one else "> 100"
        print(f"| {name} | {teff:g}, {logg:g} | {alpha:.3f} | {te:.3f} | {ivs} | {one_s} | "
              + " | ".join(pct(r["fconv"]) for r in at)
              + f" | {at[2]['grad_ad']:.3f}, {at[2]['grad_rad']:.3f} |")
        sys.stdout.flush()
    lo, hi = min(lr), max(lr)
    print(f"# log R from {lo[0]:.2f} ({lo[1]}, tau {lo[2]:.2g}) to {hi[0]:.3f} ({hi[1]}, tau {hi[2]:.2g}) "
          f"at the 301 depths; the tables span -8 to 1")
    print(f"# {micro.calls} opacity calls, {micro.floored} with P_gas floored (worst P_gas/P {micro.worst:.2g}), "
          f"{lib.refused} refused; {time.time() - t0:.0f} s")


if __name__ == "__main__":
    main()
