"""The module-level functions: the methods of Grid on the default grid."""

from __future__ import annotations

import threading
from typing import Any, Callable, Literal, Optional, Tuple, Union, overload

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ._base import _F, _public
from ._grid import Grid
from ._records import Boundary, BoundaryPT, Hopf, Hopf2, TemperatureD

# --- the module-level functions: the default grid --------------------------------

_default: Optional[Grid] = None
_default_lock = threading.Lock()


def _grid() -> Grid:
    global _default
    if _default is None:
        with _default_lock:
            if _default is None:
                _default = Grid()
    return _default


def _for_module(method: Any) -> Callable[[_F], _F]:
    """The method's docstring for the module-level function of the same name:
    on the default grid, trampedach.NAME in the examples."""
    summary, rest = method.__doc__.split("\n", 1)
    lines = []
    for line in rest.split("\n"):
        code = line.lstrip()
        if code == ">>> grid = trampedach.Grid()":
            continue
        if code.startswith((">>> ", "... ")):
            line = line.replace("trampedach.Grid().", "trampedach.").replace("grid.", "trampedach.")
        lines.append(line)
    doc = (f"{summary}\n\n    On the default grid: the embedded TtauFeH0.dat, the routine's triangles and\n"
           f"    the grid relation; the same as trampedach.Grid().{method.__name__}.\n" + "\n".join(lines))

    def set_doc(f: _F) -> _F:
        f.__doc__ = doc
        return _public(f)

    return set_doc


@overload
def alpha(teff: float, logg: float) -> float: ...  # type: ignore[overload-overlap, unused-ignore]
@overload
def alpha(teff: ArrayLike, logg: ArrayLike) -> NDArray[np.float64]: ...
@_for_module(Grid.alpha)
def alpha(teff: ArrayLike, logg: ArrayLike) -> Union[float, NDArray[np.float64]]:
    return _grid().alpha(teff, logg)


@overload
def sigma_alpha(teff: float, logg: float) -> float: ...  # type: ignore[overload-overlap, unused-ignore]
@overload
def sigma_alpha(teff: ArrayLike, logg: ArrayLike) -> NDArray[np.float64]: ...
@_for_module(Grid.sigma_alpha)
def sigma_alpha(teff: ArrayLike, logg: ArrayLike) -> Union[float, NDArray[np.float64]]:
    return _grid().sigma_alpha(teff, logg)


@overload
def outside(teff: float, logg: float) -> bool: ...  # type: ignore[overload-overlap, unused-ignore]
@overload
def outside(teff: ArrayLike, logg: ArrayLike) -> NDArray[np.bool_]: ...
@_for_module(Grid.outside)
def outside(teff: ArrayLike, logg: ArrayLike) -> Union[bool, NDArray[np.bool_]]:
    return _grid().outside(teff, logg)


@overload
def hopf_q(teff: float, logg: float, tau: float, derivatives: Literal[0] = ...) -> float: ...  # type: ignore[overload-overlap, unused-ignore]
@overload
def hopf_q(teff: ArrayLike, logg: ArrayLike, tau: ArrayLike, derivatives: Literal[0] = ...) -> NDArray[np.float64]: ...
@overload
def hopf_q(teff: ArrayLike, logg: ArrayLike, tau: ArrayLike, derivatives: Literal[1]) -> Hopf: ...
@overload
def hopf_q(teff: ArrayLike, logg: ArrayLike, tau: ArrayLike, derivatives: Literal[2]) -> Hopf2: ...
@_for_module(Grid.hopf_q)
def hopf_q(teff: ArrayLike, logg: ArrayLike, tau: ArrayLike, derivatives: int = 0) -> Union[float, NDArray[np.float64], Hopf, Hopf2]:
    return _grid().hopf_q(teff, logg, tau, derivatives)  # type: ignore[call-overload, no-any-return]


@overload
def T(teff: float, logg: float, tau: float, derivatives: Literal[False] = ...) -> float: ...  # type: ignore[overload-overlap, unused-ignore]
@overload
def T(teff: ArrayLike, logg: ArrayLike, tau: ArrayLike, derivatives: Literal[False] = ...) -> NDArray[np.float64]: ...
@overload
def T(teff: ArrayLike, logg: ArrayLike, tau: ArrayLike, derivatives: Literal[True]) -> TemperatureD: ...
@_for_module(Grid.T)
def T(teff: ArrayLike, logg: ArrayLike, tau: ArrayLike, derivatives: bool = False) -> Union[float, NDArray[np.float64], TemperatureD]:
    return _grid().T(teff, logg, tau, derivatives)  # type: ignore[call-overload, no-any-return]


@overload
def tau_of_T(teff: float, logg: float, T: float) -> float: ...  # type: ignore[overload-overlap, unused-ignore]
@overload
def tau_of_T(teff: ArrayLike, logg: ArrayLike, T: ArrayLike) -> NDArray[np.float64]: ...
@_for_module(Grid.tau_of_T)
def tau_of_T(teff: ArrayLike, logg: ArrayLike, T: ArrayLike) -> Union[float, NDArray[np.float64]]:
    return _grid().tau_of_T(teff, logg, T)


@overload
def tau_eff(teff: float, logg: float) -> float: ...  # type: ignore[overload-overlap, unused-ignore]
@overload
def tau_eff(teff: ArrayLike, logg: ArrayLike) -> NDArray[np.float64]: ...
@_for_module(Grid.tau_eff)
def tau_eff(teff: ArrayLike, logg: ArrayLike) -> Union[float, NDArray[np.float64]]:
    return _grid().tau_eff(teff, logg)


@overload
def gradr_factor(teff: float, logg: float, tau: float) -> float: ...  # type: ignore[overload-overlap, unused-ignore]
@overload
def gradr_factor(teff: ArrayLike, logg: ArrayLike, tau: ArrayLike) -> NDArray[np.float64]: ...
@_for_module(Grid.gradr_factor)
def gradr_factor(teff: ArrayLike, logg: ArrayLike, tau: ArrayLike) -> Union[float, NDArray[np.float64]]:
    return _grid().gradr_factor(teff, logg, tau)


@_for_module(Grid.photosphere)
def photosphere(teff: ArrayLike, logg: ArrayLike, tau: ArrayLike, kappa: ArrayLike) -> Boundary:
    return _grid().photosphere(teff, logg, tau, kappa)


@overload
def atmosphere(teff: ArrayLike, logg: ArrayLike, tau_base: ArrayLike, kappa: Callable[[float, float], Tuple[float, float, float]],
               tolerance: Optional[float] = ..., prad_top: bool = ..., partials: Literal[True] = ...) -> Boundary: ...
@overload
def atmosphere(teff: ArrayLike, logg: ArrayLike, tau_base: ArrayLike, kappa: Callable[[float, float], Union[float, Tuple[float, float, float]]],
               tolerance: Optional[float] = ..., prad_top: bool = ..., *, partials: Literal[False]) -> BoundaryPT: ...
@_for_module(Grid.atmosphere)
def atmosphere(teff: ArrayLike, logg: ArrayLike, tau_base: ArrayLike, kappa: Callable[[float, float], Any],
               tolerance: Optional[float] = None, prad_top: bool = True, partials: bool = True) -> Union[Boundary, BoundaryPT]:
    return _grid().atmosphere(teff, logg, tau_base, kappa, tolerance, prad_top, partials)  # type: ignore[call-overload, no-any-return]
