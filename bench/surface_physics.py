"""The microphysics of bench/convective_onset.py and bench/photosphere_error.py
(docs/atmosphere.md, "Where the atmosphere must end" and "The simple
photosphere against the integrated atmosphere"): an equation of state, a
real low-temperature opacity and Boehm-Vitense's mixing-length theory, written
for these measurements and independent of the library.

Equation of state (EOS): an ideal gas of H, H2, H+, He, He+, He++, electrons
and neutral metals (one species of mean mass 17.2 u, the GS98 mixture's),
plus radiation P_rad = a T^4/3, u_rad = a T^4. Chemical equilibrium by the
Saha equations: H ionization (13.598 eV), He and He+ ionization (24.587 and
54.418 eV), H2 dissociation (D0 = 4.478 eV from the ground vibrational
level; rotation in the high-temperature limit with its first correction,
theta_rot = 85.3 K, ortho/para statistics by the symmetry number; harmonic
vibration, theta_vib = 5987 K). Ground states only (partition functions 2, 1;
1, 2, 1 for H and He). Left out: the metals' ionization (the electrons that
H- needs are inside the opacity tables, not here, where they change the
particle number by ~1e-4), H- and H2+ as species, molecules other than H2,
excited states and pressure ionization, Coulomb (non-ideal) corrections,
electron degeneracy, turbulent pressure. The internal energy is the one of
the same partition functions, so the EOS is thermodynamically consistent:
nabla_ad = P delta / (T rho c_P) with c_P = (dh/dT)_P and
delta = -(d ln rho/d ln T)_P, by centred differences of the exact solution.

Opacity: the Rosseland means of Ferguson et al. (2005, ApJ 623, 585; file
g98.X.Z.tron, GS98 mixture) below log T = 3.80 and OPAL (Iglesias & Rogers
1996; GS98hz, the table of the same X and Z) above 3.88, blended between as
MESA 26.4.1 does by default (kap_blend_logT_lower_bdy = 3.80,
kap_blend_logT_upper_bdy = 3.88, weight (1 - cos(pi s))/2), each table a
bicubic spline of log kappa in (log T, log R), R = rho / T6^3. Below the
tables' log R = -8 (the tenuous tops of the atmospheres, tau < 1e-4 and the
start's nodes) kappa is held at the edge's value; above their log R = 1 (the
coolest dwarf reaches 1.024 near tau = 0.5) it is continued linearly in log R
from the edge up to 1.25 and held beyond (only trial stages of an
integrator go there); `logR_max` records the highest log R met.

Mixing length: MESA 26.4.1's turb/private/mlt.f90 (calc_MLT) with ML1's form
factors f1 = 1/8, f2 = 1/2, f3 = 24, f4 = 0 (Ludwig, Freytag & Steffen 1999,
App. A; Paper II's Phi = 2, eta = sqrt(2)/9 in Gough's notation), the
mixing length Lambda = alpha H_p, H_p = P/(rho g): omega = Lambda rho kappa,
a0 = (3/16) f2 f3/(1 + f4/omega^2), A = 4 c_P sqrt(f1 P Q rho) alpha omega
(1 + f4/omega^2)/(f3 a c T^3), B^3 = (A^2/a0)(nabla_rad - nabla_ad), the
root Gamma of a0 Gamma^3 + Gamma^2 + Gamma = a0 B^3, Zeta = Gamma^3/B^3,
nabla = (1 - Zeta) nabla_rad + Zeta nabla_ad and F_conv/F = 1 -
nabla/nabla_rad. The optical-thickness correction of the radiative losses is
the factor 1 + f4/omega^2: with the paper's f4 = 0 it is 1 (ML1 has none);
f4 is a parameter here so that its effect can be shown (Henyey's and
Mihalas's flavours have f4 = 1/y and 2).
"""
import math

import numpy as np
from scipy.interpolate import RectBivariateSpline
from scipy.optimize import brentq

# CGS, CODATA 2018
K_B = 1.380649e-16
H_PL = 6.62607015e-27
M_E = 9.1093837015e-28
M_U = 1.66053906660e-24
EV = 1.602176634e-12
C_LIGHT = 2.99792458e10
SIGMA = 5.670374419e-5
A_RAD = 4.0 * SIGMA / C_LIGHT  # MESA's crad
LN10 = math.log(10.0)

M_H = 1.00794 * M_U
M_HE = 4.002602 * M_U
A_METALS = 17.2  # mean atomic mass of the GS98 metals (by number), u
CHI_H = 13.598434 * EV
CHI_HE1 = 24.587389 * EV
CHI_HE2 = 54.417765 * EV
D0_H2 = 4.4781 * EV
THETA_ROT = 85.3  # K
THETA_VIB = 5987.0  # K, the fundamental (4161 cm^-1)


class SahaEOS:
    """Ideal gas with H, H2, He ionization and H2 dissociation, plus radiation."""

    def __init__(self, X, Z):
        self.X, self.Z, self.Y = X, Z, 1.0 - X - Z
        self._spline = None

    # --- the chemistry at (rho, T), vectorised -------------------------------
    def _species(self, rho, T):
        rho, T = np.broadcast_arrays(np.asarray(rho, float), np.asarray(T, float))
        kT = K_B * T
        nH = self.X * rho / M_H
        nHe = self.Y * rho / M_HE
        nZ = self.Z * rho / (A_METALS * M_U)
        trans_e = (2.0 * math.pi * M_E * kT / H_PL**2) ** 1.5
        S_H = trans_e * np.exp(-CHI_H / kT)
        S_He1 = 4.0 * trans_e * np.exp(-CHI_HE1 / kT)
        S_He2 = trans_e * np.exp(-CHI_HE2 / kT)
        x = THETA_ROT / T
        zrot = (1.0 / (2.0 * x)) * (1.0 + x / 3.0)  # T/(2 theta) (1 + theta/3T)
        zvib = 1.0 / (1.0 - np.exp(-THETA_VIB / T))
        # n_H^2/n_H2: the nuclear-spin (4 x 4 / 4) and electron-spin (2 x 2 / 1)
        # weights give 4/zrot/zvib, zrot carrying the symmetry number 2
        K_D = (4.0 / (zrot * zvib)) * (math.pi * M_H * kT / H_PL**2) ** 1.5 * np.exp(-D0_H2 / kT)
        # internal energy of an H2 molecule from its partition function, minus D0
        e_rot = kT - K_B * THETA_ROT / 3.0 / (1.0 + x / 3.0)
        e_vib = K_B * THETA_VIB / np.expm1(THETA_VIB / T)
        e_h2 = e_rot + e_vib - D0_H2

        def parts(ne):
            r = S_H / ne
            b = 1.0 + r
            n_h = 2.0 * nH / (b + np.sqrt(b * b + 8.0 * nH / K_D))
            n_h2 = n_h * n_h / K_D
            n_hp = r * n_h
            s1 = S_He1 / ne
            s12 = s1 * (S_He2 / ne)
            n_he = nHe / (1.0 + s1 + s12)
            return n_h, n_h2, n_hp, n_he, s1 * n_he, s12 * n_he

        # charge balance n_e = n_H+ + n_He+ + 2 n_He++, bisection in ln n_e
        lo = np.log(nH) - 120.0
        hi = np.log(nH + 2.0 * nHe)
        for _ in range(110):
            mid = 0.5 * (lo + hi)
            ne = np.exp(mid)
            _, _, n_hp, _, n_hep, n_hepp = parts(ne)
            pos = n_hp + n_hep + 2.0 * n_hepp > ne
            lo = np.where(pos, mid, lo)
            hi = np.where(pos, hi, mid)
        ne = np.exp(0.5 * (lo + hi))
        n_h, n_h2, n_hp, n_he, n_hep, n_hepp = parts(ne)
        N = n_h + n_h2 + n_hp + n_he + n_hep + n_hepp + ne + nZ
        pgas = N * kT
        egas = 1.5 * N * kT + n_h2 * e_h2 + n_hp * CHI_H + n_hep * CHI_HE1 + n_hepp * (CHI_HE1 + CHI_HE2)
        return dict(pgas=pgas, egas=egas, ne=ne, n_h=n_h, n_h2=n_h2, n_hp=n_hp, n_he=n_he,
                    n_hep=n_hep, n_hepp=n_hepp, nH=nH)

    def rho_of(self, pgas, T):
        """rho at gas pressure pgas and temperature T (vectorised Newton in ln rho)."""
        pgas, T = np.broadcast_arrays(np.asarray(pgas, float), np.asarray(T, float))
        lnrho = np.log(pgas * 1.3 * M_U / (K_B * T))
        target = np.log(pgas)
        for _ in range(40):
            f0 = np.log(self._species(np.exp(lnrho), T)["pgas"]) - target
            d = 1e-6
            f1 = np.log(self._species(np.exp(lnrho + d), T)["pgas"]) - target
            step = f0 * d / (f1 - f0)
            lnrho = lnrho - step
            if np.max(np.abs(step)) < 1e-13:
                break
        return np.exp(lnrho)

    def thermo(self, P, T, h=1e-4):
        """At total pressure P and T: rho, c_P, delta = Q = chi_T/chi_rho,
        nabla_ad, and the species (centred differences, step h in ln)."""
        P, T = np.broadcast_arrays(np.asarray(P, float), np.asarray(T, float))

        def rho_h(lnP, lnT):
            p, t = np.exp(lnP), np.exp(lnT)
            pgas = p - A_RAD * t**4 / 3.0
            rho = self.rho_of(pgas, t)
            e = self._species(rho, t)["egas"]
            return rho, (e + A_RAD * t**4) / rho + p / rho

        lnP, lnT = np.log(P), np.log(T)
        rho, _ = rho_h(lnP, lnT)
        rp, hp = rho_h(lnP, lnT + h)
        rm, hm = rho_h(lnP, lnT - h)
        cp = (hp - hm) / (np.exp(lnT + h) - np.exp(lnT - h))
        delta = -(np.log(rp) - np.log(rm)) / (2.0 * h)
        grad_ad = P * delta / (T * rho * cp)
        sp = self._species(rho, T)
        return dict(rho=rho, cp=cp, delta=delta, grad_ad=grad_ad, species=sp)

    # --- a spline of ln rho in (ln P_gas, ln T), for the opacity callback ---
    def build_spline(self, logT=(3.25, 4.65, 0.005), logPg=(-7.0, 8.0, 0.025)):
        lt = np.arange(logT[0], logT[1] + 1e-9, logT[2]) * LN10
        lp = np.arange(logPg[0], logPg[1] + 1e-9, logPg[2]) * LN10
        LP, LT = np.meshgrid(lp, lt, indexing="ij")
        rho = self.rho_of(np.exp(LP), np.exp(LT))
        # spline the smooth part ln(mu m_u / k) = ln rho - ln P_gas + ln T
        self._spline = RectBivariateSpline(lp, lt, np.log(rho) - LP + LT, kx=3, ky=3, s=0)
        self._lp_range = (lp[0], lp[-1])
        self._lt_range = (lt[0], lt[-1])

    def lnrho_spline(self, lnpg, lnT):
        """ln rho, d ln rho/d ln P_gas, d ln rho/d ln T (the spline)."""
        x = min(max(lnpg, self._lp_range[0]), self._lp_range[1])
        if not self._lt_range[0] <= lnT <= self._lt_range[1]:
            raise ValueError(f"T = {math.exp(lnT):.1f} K outside the EOS table")
        s = self._spline
        f = s.ev(x, lnT)
        fx = s.ev(x, lnT, dx=1) if x == lnpg else 0.0
        fy = s.ev(x, lnT, dy=1)
        return float(f + lnpg - lnT), float(1.0 + fx), float(fy - 1.0)


def _read_ferguson(path):
    rows = []
    with open(path) as fh:
        lines = fh.read().splitlines()
    head = [ln for ln in lines if ln.strip().startswith("log T")][0]
    logR = np.array([float(w) for w in head.split()[2:]])
    for ln in lines[lines.index(head) + 1:]:
        w = ln.split()
        if len(w) == len(logR) + 1:
            rows.append([float(v) for v in w])
    a = np.array(sorted(rows))
    return a[:, 0], logR, a[:, 1:]


def _read_opal(path, X, Z, logT_max=6.0):
    with open(path) as fh:
        lines = fh.read().splitlines()
    tag = f"X={X:.4f} Y={1 - X - Z:.4f} Z={Z:.4f}"
    starts = [i for i, ln in enumerate(lines) if ln.startswith("TABLE #") and tag in " ".join(ln.split())]
    if not starts:
        raise ValueError(f"no OPAL table with {tag} in {path}")
    i = starts[-1]  # the table itself, after the summaries
    while not lines[i].split() or lines[i].split()[0] != "logT":
        i += 1
    logR = np.array([float(w) for w in lines[i].split()[1:]])
    rows = []
    for ln in lines[i + 1:]:
        w = ln.split()
        if not w:
            if rows:
                break
            continue
        if float(w[0]) > logT_max:
            break
        if len(w) != len(logR) + 1:
            raise ValueError(f"incomplete OPAL row at log T = {w[0]}")
        rows.append([float(v) for v in w])
    a = np.array(rows)
    return a[:, 0], logR, a[:, 1:]


class Opacity:
    """Ferguson et al. (2005) below log T 3.80, OPAL above 3.88, blended between."""

    LO, HI = 3.80, 3.88

    def __init__(self, ferguson_path, opal_path, X, Z):
        t, r, k = _read_ferguson(ferguson_path)
        self.ferg = RectBivariateSpline(t, r, k, kx=3, ky=3, s=0)
        self.ferg_T = (t[0], t[-1])
        t, r, k = _read_opal(opal_path, X, Z)
        self.opal = RectBivariateSpline(t, r, k, kx=3, ky=3, s=0)
        self.opal_T = (t[0], t[-1])
        self.logR_range = (-8.0, 1.0)
        self.logR_max = -math.inf

    def _one(self, s, logT, logR):
        return float(s.ev(logT, logR)), float(s.ev(logT, logR, dx=1)), float(s.ev(logT, logR, dy=1))

    def log_kappa(self, logT, logR):
        """log10 kappa and its partials in log T (at fixed log R) and log R."""
        self.logR_max = max(self.logR_max, logR)
        r = min(max(logR, self.logR_range[0]), self.logR_range[1])
        ext = min(logR, self.logR_range[1] + 0.25) - r  # > 0: above the tables' log R = 1
        if logT <= self.LO:
            k, kt, kr = self._one(self.ferg, logT, r)
        elif logT >= self.HI:
            if logT > self.opal_T[1]:
                raise ValueError(f"log T = {logT} above the OPAL table read")
            k, kt, kr = self._one(self.opal, logT, r)
        else:
            s = (logT - self.LO) / (self.HI - self.LO)
            w = 0.5 * (1.0 - math.cos(math.pi * s))
            dw = 0.5 * math.pi * math.sin(math.pi * s) / (self.HI - self.LO)
            k1, kt1, kr1 = self._one(self.ferg, logT, r)
            k2, kt2, kr2 = self._one(self.opal, logT, r)
            k = (1 - w) * k1 + w * k2
            kt = (1 - w) * kt1 + w * kt2 + dw * (k2 - k1)
            kr = (1 - w) * kr1 + w * kr2
        if logR < r:  # below log R = -8: held
            kr = 0.0
        elif logR > r:  # above 1: linear in log R from the edge up to 1.25, held beyond
            k += kr * ext
            if logR > r + 0.25:
                kr = 0.0
        return k, kt, kr


FLOOR = 1e-12


class Microphysics:
    """The EOS and the opacity together: the callback the library calls."""

    def __init__(self, ferguson_path, opal_path, X=0.70, Z=0.02):
        self.eos = SahaEOS(X, Z)
        self.eos.build_spline()
        self.opac = Opacity(ferguson_path, opal_path, X, Z)
        self.calls = 0
        self.floored = 0
        self.worst = 0.0

    def kappa(self, lnP, lnT):
        """(kappa, d ln kappa/d ln P at T, d ln kappa/d ln T at P) at total P."""
        self.calls += 1
        P, T = math.exp(lnP), math.exp(lnT)
        prad = A_RAD * T**4 / 3.0
        pg = P - prad
        if pg < FLOOR * P:
            # ln P and ln T carry P_gas = P - a T^4/3 only to ~1e-14 of P (T^4
            # from ln T ~ 8.4 is good to 4e-15). At the top of the atmosphere,
            # where P(0) = a T(0)^4/3 dominates P, the start's deepest
            # quadrature nodes (weights ~1e-10) sit at columns below that:
            # there P_gas is floored to FLOOR P, whose log R is far below the
            # tables' -8, where kappa is held, so the floor changes no kappa.
            # Counted in `floored` (and `worst`, the lowest P_gas/P seen). A
            # P_gas below -FLOOR P is no roundoff: no gas, an error.
            if pg < -FLOOR * P:
                raise ValueError(f"no gas: P = {P:.6e} < a T^4/3 = {prad:.6e}")
            self.floored += 1
            self.worst = min(self.worst, pg / P)
            pg = FLOOR * P
        lnpg = math.log(pg)
        lnrho, drho_dpg, drho_dt = self.eos.lnrho_spline(lnpg, lnT)
        dpg_dp = P / pg  # d ln P_gas / d ln P at T
        dpg_dt = -4.0 * prad / pg  # d ln P_gas / d ln T at P
        logT = lnT / LN10
        logR = lnrho / LN10 - 3.0 * (logT - 6.0)
        k, kt, kr = self.opac.log_kappa(logT, logR)
        dlnrho_dlnP = drho_dpg * dpg_dp
        dlnrho_dlnT = drho_dt + drho_dpg * dpg_dt
        dk_dlnP = kr * dlnrho_dlnP
        dk_dlnT = kt - 3.0 * kr + kr * dlnrho_dlnT
        return 10.0**k, dk_dlnP, dk_dlnT

    def kappa_of_pgas(self, pg, T):
        """kappa at gas pressure pg and T, as the callback computes it (the
        EOS spline), for an integration that carries P_gas itself."""
        lnrho = self.eos.lnrho_spline(math.log(pg), math.log(T))[0]
        logT = math.log10(T)
        return 10.0 ** self.opac.log_kappa(logT, lnrho / LN10 - 3.0 * (logT - 6.0))[0]

    def kappa_direct(self, P, T):
        """kappa at (total P, T) with the EOS solved directly (no spline)."""
        pg = P - A_RAD * T**4 / 3.0
        rho = float(self.eos.rho_of(pg, T))
        logT = math.log10(T)
        return 10.0 ** self.opac.log_kappa(logT, math.log10(rho) - 3.0 * (logT - 6.0))[0], rho


# ML1 form factors (Ludwig, Freytag & Steffen 1999, App. A); MESA's 'ML1'
ML1 = dict(f1=0.125, f2=0.5, f3=24.0, f4=0.0)


def mlt(alpha, cp, Q, grav, rho, P, T, kappa, grad_rad, grad_ad, f1, f2, f3, f4):
    """MESA 26.4.1 calc_MLT, Schwarzschild (gradL = grad_ad), one point.
    Returns (nabla, F_conv/F, Gamma, omega)."""
    Hp = P / (rho * grav)
    Lambda = alpha * Hp
    omega = Lambda * rho * kappa
    if grad_rad <= grad_ad:
        return grad_rad, 0.0, 0.0, omega
    corr = f4 / omega**2 + 1.0
    a0 = (3.0 / 16.0) * f2 * f3 / corr
    A = 4.0 * cp * math.sqrt(f1 * P * Q * rho) * alpha * omega * corr / (f3 * A_RAD * C_LIGHT * T**3)
    B3 = A * A / a0 * (grad_rad - grad_ad)
    if B3 <= 0.0:
        return grad_rad, 0.0, 0.0, omega
    hi = min(B3 ** (1.0 / 3.0), a0 * B3)
    g = brentq(lambda x: ((a0 * x + 1.0) * x + 1.0) * x - a0 * B3, 0.0, hi, xtol=1e-300, rtol=1e-15, maxiter=500)
    zeta = min(math.exp(3.0 * math.log(g) - math.log(B3)), 1.0)
    grad = (1.0 - zeta) * grad_rad + zeta * grad_ad
    return grad, 1.0 - grad / grad_rad, g, omega


class Library:
    """The library's C ABI through ctypes (libtrampedach.so of `make`, or
    `cargo build --release --lib`): the routines these measurements call.
    An opacity routine that raises is reported to the library as IERR 1
    (so that the atmosphere's start may retry a refused first guess, as
    the C ABI documents); `refused` counts those calls, and an error that
    stands is re-raised."""

    def __init__(self, path):
        import ctypes as C

        self.C = C
        self.lib = C.CDLL(path)
        D, I = C.POINTER(C.c_double), C.POINTER(C.c_int)
        self.KAP = C.CFUNCTYPE(None, D, D, C.c_void_p, D, D, D, I)
        self.lib.trampedach_atmosphere_profile.argtypes = [D, D, I, D, self.KAP, C.c_void_p, D, D, I]
        self.lib.trampedach_atmosphere.argtypes = [D, D, D, self.KAP, C.c_void_p] + [D] * 7 + [I]
        self.lib.trampedach_photosphere.argtypes = [D] * 11 + [I]
        self.lib.trampedach_errmsg.argtypes = [C.c_char_p, C.c_size_t]
        self.refused = 0

    def _d(self, x):
        return self.C.byref(self.C.c_double(x))

    def _check(self, ierr, what):
        if ierr.value < 0:
            buf = self.C.create_string_buffer(241)
            self.lib.trampedach_errmsg(buf, 241)
            raise RuntimeError(f"{what}: IERR {ierr.value}: {buf.value.decode().strip()}")
        if ierr.value == 1:
            raise RuntimeError(f"{what}: IERR 1, outside the grid of simulations")

    def _scalar(self, name, teff, logg, *args, nout=1):
        C = self.C
        outs = [C.c_double() for _ in range(nout)]
        ierr = C.c_int()
        getattr(self.lib, name)(self._d(teff), self._d(logg), *[self._d(a) for a in args],
                                *[C.byref(o) for o in outs], C.byref(ierr))
        self._check(ierr, name)
        return [o.value for o in outs] if nout > 1 else outs[0].value

    def alpha(self, teff, logg):
        return self._scalar("trampedach_alpha_interp", teff, logg)

    def hopf_q(self, teff, logg, tau):
        return self._scalar("trampedach_hopf_q", teff, logg, tau, nout=2)

    def t_of_tau(self, teff, logg, tau):
        return self._scalar("trampedach_t_of_tau", teff, logg, tau, nout=2)[0]

    def tau_eff(self, teff, logg):
        return self._scalar("trampedach_tau_of_t", teff, logg, teff)

    def _callback(self, kappa):
        C = self.C
        err = []

        def kap(lnp, lnt, _kdata, k, dp, dt, ierr):
            try:
                k[0], dp[0], dt[0] = kappa(lnp[0], lnt[0])
                ierr[0] = 0
            except Exception as e:  # noqa: BLE001 - handed to the library as IERR 1
                self.refused += 1
                err.append(e)
                ierr[0] = 1

        return self.KAP(kap), err

    def atmosphere_profile(self, teff, logg, taus, kappa):
        C = self.C
        taus = np.ascontiguousarray(taus, float)
        n = len(taus)
        lnp, lnt = (C.c_double * n)(), (C.c_double * n)()
        ierr = C.c_int()
        cb, err = self._callback(kappa)
        self.lib.trampedach_atmosphere_profile(self._d(teff), self._d(logg), C.byref(C.c_int(n)),
                                               taus.ctypes.data_as(C.POINTER(C.c_double)), cb, None,
                                               lnp, lnt, C.byref(ierr))
        if ierr.value < 0 and err:
            raise err[-1]
        self._check(ierr, "trampedach_atmosphere_profile")
        return np.array(lnp[:]), np.array(lnt[:])

    def atmosphere(self, teff, logg, tau, kappa):
        """(ln P, ln T, d ln P/d ln kappa) at tau."""
        C = self.C
        outs = [C.c_double() for _ in range(7)]
        ierr = C.c_int()
        cb, err = self._callback(kappa)
        self.lib.trampedach_atmosphere(self._d(teff), self._d(logg), self._d(tau), cb, None,
                                       *[C.byref(o) for o in outs], C.byref(ierr))
        if ierr.value < 0 and err:
            raise err[-1]
        self._check(ierr, "trampedach_atmosphere")
        return outs[0].value, outs[1].value, outs[4].value

    def photosphere(self, teff, logg, tau, kappa):
        """(ln P, ln T) of the simple photosphere with a constant kappa."""
        out = self._scalar("trampedach_photosphere", teff, logg, tau, kappa, nout=7)
        return out[0], out[1]
