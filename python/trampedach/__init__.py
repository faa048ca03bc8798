"""The mixing-length alpha and the T(tau) relations of stellar surface
convection calibrated on 3D simulations (Trampedach et al. 2014, MNRAS 442,
805 and 445, 4366), over NumPy arrays.

Units everywhere: Teff and T in K, logg = log10 of g in cm s^-2, tau the
Rosseland optical depth (linear), P in dyn cm^-2, kappa in cm^2 g^-1,
natural logarithms for lnP, lnT and the partials.

Arguments broadcast as NumPy's do: arrays in, arrays out; scalars in,
Python floats out. One rule for invalid points in every function: NaN
there (True for ``outside``), and one InvalidValueWarning that counts them
and says why the first is invalid. Points outside the grid of simulations
get the value of the nearest point of its boundary, and one
OutsideGridWarning counts them. Both warnings point at the caller's line.

The module-level functions use the default grid: the embedded TtauFeH0.dat,
the routine's triangles and the grid relation. Grid(...) holds any other
choice; any number of grids may live in one process, each safe to share by
threads.

Examples
--------
>>> import trampedach
>>> round(trampedach.alpha(5772, 4.438), 4)
1.7673
>>> trampedach.Grid("table1")
trampedach.Grid('table1')
"""

from ._base import RELATIONS, TRIANGULATIONS, DataError, InvalidValueWarning, OutsideGridWarning
from ._functions import T, alpha, atmosphere, gradr_factor, hopf_q, outside, photosphere, sigma_alpha, tau_eff, tau_of_T
from ._grid import Grid
from ._records import Boundary, BoundaryPT, Hopf, Hopf2, TemperatureD
from ._core import version as _version

__version__: str = _version()

__all__ = [
    "Grid", "DataError", "OutsideGridWarning", "InvalidValueWarning", "RELATIONS", "TRIANGULATIONS",
    "Hopf", "Hopf2", "TemperatureD", "Boundary", "BoundaryPT",
    "alpha", "sigma_alpha", "outside", "hopf_q", "T", "tau_of_T", "tau_eff",
    "gradr_factor", "photosphere", "atmosphere",
]
