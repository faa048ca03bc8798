"""trampedach: the mixing-length alpha and the T(tau) relations of stellar
surface convection calibrated on 3D simulations (Trampedach et al. 2014,
MNRAS 442, 805 and 445, 4366), over NumPy arrays.

Units everywhere: Teff and T in K, logg = log10 of g in cm s^-2, tau the
Rosseland optical depth (linear), P in dyn cm^-2, kappa in cm^2 g^-1,
natural logarithms for lnP, lnT and the partials.

Arguments broadcast as NumPy's do: arrays in, arrays out; scalars in, Python
floats out. Invalid elements (NaN, Teff <= 0, tau <= 0, ...) give NaN, and
one RuntimeWarning says how many. Points outside the grid of simulations
get the value of the nearest point of its boundary, and one
OutsideGridWarning says how many (silence it with the warnings module).

The module-level functions use the embedded TtauFeH0.dat, the routine's
triangles and the grid relation. Grid(...) holds any other choice; any
number of Grids may live in one process, each safe to share by threads.
"""

import threading
import warnings
from collections import namedtuple

import numpy as np

from ._core import Core as _Core, DataError, version as _version

__version__ = _version()

__all__ = [
    "Grid", "DataError", "OutsideGridWarning", "RELATIONS", "TRIANGULATIONS",
    "Hopf", "Hopf2", "Temperature", "TemperatureD", "Boundary",
    "alpha", "sigma_alpha", "outside", "hopf_q", "T", "tau_of_T", "tau_eff",
    "gradr_factor", "photosphere", "atmosphere",
]

RELATIONS = ("grid", "grid_solar", "trampedach_solar", "eddington", "krishna_swamy", "val_c")
TRIANGULATIONS = ("routine", "delaunay")


class OutsideGridWarning(UserWarning):
    """Some points were outside the grid of simulations: their values are
    those of the nearest point of the grid's boundary."""


Hopf = namedtuple("Hopf", "q dq_dtau")
Hopf.__doc__ = "q(tau) and dq/dtau."
Hopf2 = namedtuple("Hopf2", "q dq_dtau d2q_dtau2")
Hopf2.__doc__ = "q(tau), dq/dtau and d2q/dtau2."
Temperature = namedtuple("Temperature", "T dT_dtau")
Temperature.__doc__ = "T (K) and dT/dtau (K)."
TemperatureD = namedtuple("TemperatureD", "T dT_dtau dT_dteff dT_dlogg")
TemperatureD.__doc__ = "T (K), dT/dtau (K), dT/dTeff, dT/dlog10 g (K)."
Boundary = namedtuple("Boundary", "lnP lnT dlnP_dlnTeff dlnP_dlng dlnP_dlnkap dlnT_dlnTeff dlnT_dlng")
Boundary.__doc__ = ("ln P (dyn cm^-2) and ln T (K) at the boundary and their partials at fixed tau: "
                    "in ln Teff, ln g, ln kappa (kappa scaled everywhere), as TTAU_ATMOSPHERE's.")


def _floats(*args):
    """The arguments broadcast, as contiguous float64 vectors, and their shape."""
    arrays = []
    for a in args:
        x = np.asarray(a)
        if x.dtype.kind not in "biuf":
            raise TypeError(f"expected numbers (int or float), got an array of {x.dtype}")
        arrays.append(x)
    try:
        shaped = np.broadcast_arrays(*arrays)
    except ValueError as e:
        raise ValueError(f"arguments do not broadcast: {e}") from None
    shape = shaped[0].shape
    return [np.ascontiguousarray(x, dtype=np.float64).ravel() for x in shaped], shape


def _warn(invalid, outside, what):
    if invalid:
        warnings.warn(f"trampedach.{what}: {invalid} invalid point(s) (NaN, Teff <= 0, tau <= 0, "
                      f"or no depth with that T): NaN there", RuntimeWarning, stacklevel=3)
    if outside:
        warnings.warn(f"trampedach.{what}: {outside} point(s) outside the grid of simulations: "
                      f"values of the nearest point of its boundary", OutsideGridWarning, stacklevel=3)


def _shaped(x, shape):
    return float(x[0]) if shape == () else x.reshape(shape)


def _run(method, what, args, record=None, extra=()):
    flat, shape = _floats(*args)
    *outs, invalid, outside = method(*flat, *extra)
    _warn(invalid, outside, what)
    outs = [_shaped(o, shape) for o in outs]
    if record is None:
        return outs[0]
    return record(*outs)


class Grid:
    """A grid of simulations with its triangles and one T(tau) relation.

    path: a grid file in the layout of TtauFeH0.dat, "table1" for Table 1 of
    Paper II (alpha and sigma only), or None for the embedded TtauFeH0.dat.
    triangulation: "routine" (the routine distributed with the paper, as
    MESA-contrib's hydro_Ttau runs it) or "delaunay" (Delaunay in
    (log10 Teff, log g)). relation: one of RELATIONS.

    Raises DataError for a file that cannot be read or parsed (with file,
    line and column), ValueError for an unknown name.
    """

    def __init__(self, path=None, triangulation="routine", relation="grid"):
        self._core = _Core(None if path is None else str(path), triangulation, relation)

    def __repr__(self):
        return (f"trampedach.Grid({self._core.source!r}, triangulation={self._core.triangulation!r}, "
                f"relation={self._core.relation!r})")

    @property
    def source(self):
        """The data source, in words."""
        return self._core.source

    @property
    def relation(self):
        """The T(tau) relation's name."""
        return self._core.relation

    @property
    def triangulation(self):
        """The triangulation's name."""
        return self._core.triangulation

    def nodes(self):
        """The simulations as arrays: teff (K), logg, alpha, sigma_alpha."""
        n = np.array(self._core.nodes(), dtype=np.float64).reshape(-1, 4)
        return {"teff": n[:, 0], "logg": n[:, 1], "alpha": n[:, 2], "sigma_alpha": n[:, 3]}

    def alpha(self, teff, logg):
        """The calibrated mixing-length parameter alpha at (Teff [K], log10 g [cgs]),
        interpolated linearly on the grid's triangles."""
        return _run(self._core.alpha, "alpha", (teff, logg))

    def sigma_alpha(self, teff, logg):
        """The standard deviation of alpha (in time, over the simulation) at (Teff [K], log g)."""
        return _run(self._core.sigma_alpha, "sigma_alpha", (teff, logg))

    def outside(self, teff, logg):
        """True where (Teff [K], log g) is outside the grid's triangles (no warning);
        invalid points raise ValueError."""
        flat, shape = _floats(teff, logg)
        out, invalid, _ = self._core.outside(*flat)
        if invalid:
            raise ValueError(f"trampedach.outside: {invalid} invalid point(s) (NaN, Inf or Teff <= 0)")
        out = out.astype(bool)
        return bool(out[0]) if shape == () else out.reshape(shape)

    def hopf_q(self, teff, logg, tau, derivatives=0):
        """The generalised Hopf function q(tau) at (Teff [K], log g, tau).
        derivatives=0: q; 1: Hopf(q, dq_dtau); 2: Hopf2(q, dq_dtau, d2q_dtau2)."""
        if derivatives == 0:
            return _run(self._core.hopf_q, "hopf_q", (teff, logg, tau))
        if derivatives == 1:
            return _run(self._core.hopf_q, "hopf_q", (teff, logg, tau), Hopf)
        if derivatives == 2:
            return _run(self._core.hopf_q2, "hopf_q", (teff, logg, tau), Hopf2)
        raise ValueError(f"derivatives must be 0, 1 or 2, not {derivatives!r}")

    def T(self, teff, logg, tau, derivatives=False):
        """Temperature [K] at optical depth tau: T^4 = 3/4 Teff^4 (tau + q(tau)).
        derivatives=True: TemperatureD(T, dT_dtau, dT_dteff, dT_dlogg)."""
        if derivatives:
            return _run(self._core.t_of_tau_d, "T", (teff, logg, tau), TemperatureD)
        return _run(self._core.t_of_tau, "T", (teff, logg, tau))

    def tau_of_T(self, teff, logg, T):
        """The optical depth where the temperature is T [K] (NaN, counted as invalid,
        where T is at or below T(tau -> 0))."""
        return _run(self._core.tau_of_t, "tau_of_T", (teff, logg, T))

    def tau_eff(self, teff, logg):
        """The optical depth of the photosphere, where T = Teff: tau + q(tau) = 4/3."""
        return _run(self._core.tau_eff, "tau_eff", (teff, logg))

    def gradr_factor(self, teff, logg, tau):
        """The radiative-gradient factor 1 + dq/dtau at tau."""
        return _run(self._core.gradr_factor, "gradr_factor", (teff, logg, tau))

    def photosphere(self, teff, logg, tau, kappa):
        """The simple photosphere at tau with a constant opacity kappa [cm^2/g]:
        P = tau g / kappa + a T(0)^4 / 3 and T from the relation, as a Boundary."""
        return _run(self._core.photosphere, "photosphere", (teff, logg, tau, kappa), Boundary)

    def atmosphere(self, teff, logg, tau_base, kappa, tolerance=None, prad_top=True):
        """ln P and ln T at tau_base from hydrostatic equilibrium integrated from
        tau -> 0 with this relation and the opacity kappa(lnP, lnT) -> (kappa,
        dlnkap_dlnP, dlnkap_dlnT), a callable; returns a Boundary. An exception
        raised by kappa propagates as itself, with attributes lnP and lnT where
        it was raised. tolerance: the error allowed per step (default 5e-9).
        prad_top: P(0) = a T(0)^4/3 at tau -> 0, the radiation pressure of the
        relation's T(0) (True, the default, with its partials), or 0 (False:
        for a kappa whose P is the column's weight alone)."""
        if not callable(kappa):
            raise TypeError("kappa must be a callable kappa(lnP, lnT) -> (kappa, dlnkap_dlnP, dlnkap_dlnT)")
        flat, shape = _floats(teff, logg, tau_base)
        *outs, invalid, outside = self._core.atmosphere(*flat, kappa, tolerance, bool(prad_top))
        _warn(invalid, outside, "atmosphere")
        return Boundary(*[_shaped(o, shape) for o in outs])


_default = None
_default_lock = threading.Lock()


def _grid():
    global _default
    if _default is None:
        with _default_lock:
            if _default is None:
                _default = Grid()
    return _default


def alpha(teff, logg):
    """The calibrated mixing-length alpha at (Teff [K], log10 g [cgs]): Grid.alpha on the embedded grid."""
    return _grid().alpha(teff, logg)


def sigma_alpha(teff, logg):
    """The standard deviation of alpha at (Teff [K], log g): Grid.sigma_alpha on the embedded grid."""
    return _grid().sigma_alpha(teff, logg)


def outside(teff, logg):
    """True where (Teff [K], log g) is outside the grid of simulations."""
    return _grid().outside(teff, logg)


def hopf_q(teff, logg, tau, derivatives=0):
    """q(tau) at (Teff [K], log g, tau), with derivatives=0, 1 or 2: Grid.hopf_q."""
    return _grid().hopf_q(teff, logg, tau, derivatives)


def T(teff, logg, tau, derivatives=False):
    """T [K] at tau: Grid.T."""
    return _grid().T(teff, logg, tau, derivatives)


def tau_of_T(teff, logg, T):
    """tau where the temperature is T [K]: Grid.tau_of_T."""
    return _grid().tau_of_T(teff, logg, T)


def tau_eff(teff, logg):
    """tau where T = Teff: Grid.tau_eff."""
    return _grid().tau_eff(teff, logg)


def gradr_factor(teff, logg, tau):
    """1 + dq/dtau at tau: Grid.gradr_factor."""
    return _grid().gradr_factor(teff, logg, tau)


def photosphere(teff, logg, tau, kappa):
    """The simple photosphere with constant kappa [cm^2/g]: Grid.photosphere."""
    return _grid().photosphere(teff, logg, tau, kappa)


def atmosphere(teff, logg, tau_base, kappa, tolerance=None, prad_top=True):
    """The integrated atmosphere with the opacity callable kappa(lnP, lnT): Grid.atmosphere."""
    return _grid().atmosphere(teff, logg, tau_base, kappa, tolerance, prad_top)
