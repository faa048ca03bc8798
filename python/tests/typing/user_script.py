"""A user's script, checked by `mypy --strict` in make test (and run there):
the types mypy infers are those trampedach returns."""

import math
import warnings
from typing import Optional

import numpy as np
from numpy.typing import NDArray
from typing_extensions import assert_type

import trampedach

warnings.simplefilter("ignore", trampedach.OutsideGridWarning)

a = trampedach.alpha(5772.0, 4.438)
assert_type(a, float)
teff = np.linspace(4000.0, 7000.0, 7)
alphas = trampedach.alpha(teff, 4.4)
assert_type(alphas, NDArray[np.float64])
assert_type(trampedach.sigma_alpha([5000, 6000], [4.0, 4.5]), NDArray[np.float64])
assert_type(trampedach.outside(5772, 4.438), bool)
assert_type(trampedach.outside(teff, 4.4), NDArray[np.bool_])

grid = trampedach.Grid("table1", triangulation="delaunay")
assert_type(grid.alpha(5774, 4.438), float)
assert_type(grid.path, "str | None")
real = trampedach.Grid(relation="eddington")
q = real.hopf_q(5772.0, 4.438, 0.5)
assert_type(q, float)
h = real.hopf_q(teff, 4.4, 0.5, derivatives=1)
assert_type(h, trampedach.Hopf)
h2 = trampedach.hopf_q(5772.0, 4.438, 0.5, derivatives=2)
assert_type(h2.d2q_dtau2, "float | NDArray[np.float64]")
t = trampedach.T(5772.0, 4.438, np.logspace(-3, 1, 5))
assert_type(t, NDArray[np.float64])
d = trampedach.T(5772.0, 4.438, 1.0, derivatives=True)
assert_type(d, trampedach.TemperatureD)
assert_type(trampedach.tau_of_T(5772.0, 4.438, 6000.0), float)
assert_type(trampedach.tau_eff(teff, 4.4), NDArray[np.float64])
assert_type(trampedach.gradr_factor(5772.0, 4.438, 0.5), float)


def kappa(lnp: float, lnt: float) -> tuple[float, float, float]:
    return 1e-3 * math.exp(0.5 * lnp), 0.5, 0.0


b = trampedach.atmosphere(5772.0, 4.438, 2 / 3, kappa, tolerance=1e-9)
assert_type(b, trampedach.Boundary)


def kappa_only(lnp: float, lnt: float) -> float:
    return 1e-3 * math.exp(0.5 * lnp)


bp = trampedach.atmosphere(5772.0, 4.438, 2 / 3, kappa_only, partials=False)
assert_type(bp, trampedach.BoundaryPT)
assert_type(trampedach.Grid().atmosphere(5772.0, 4.438, 2 / 3, kappa, partials=False), trampedach.BoundaryPT)
p = trampedach.photosphere(5772.0, 4.438, 2 / 3, 0.3)
nodes: dict[str, NDArray[np.float64]] = trampedach.Grid().nodes()
names: tuple[str, ...] = trampedach.RELATIONS
try:
    trampedach.Grid("/no/such/file.dat")
except FileNotFoundError as e:
    missing: str = str(e.filename)
except trampedach.DataError as e:
    line: Optional[int] = e.line
print(f"alpha = {a:.4f}, {len(alphas)} alphas, T(1) = {d.T:.1f} K, lnP = {b.lnP:.3f}")
