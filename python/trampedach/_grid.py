"""Grid: one data source, its triangles and one T(tau) relation; the loops
over arrays in the compiled _core, arguments broadcast and checked here."""

from __future__ import annotations

import hashlib
import os
from typing import Any, Callable, Literal, Optional, Tuple, Union, overload

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _core
from ._base import Floats, _doc, _public, _warn
from ._records import Boundary, BoundaryPT, Hopf, Hopf2, TemperatureD

# --- arguments and results -----------------------------------------------------


def _floats(args: Tuple[ArrayLike, ...], names: Tuple[str, ...]) -> Tuple[list[NDArray[np.float64]], Tuple[int, ...]]:
    """The arguments broadcast, as contiguous float64 vectors, and their shape."""
    arrays = []
    for a, name in zip(args, names):
        x = np.asarray(a)
        if x.dtype.kind not in "biuf":
            raise TypeError(f"{name} must be numbers (int or float), not {type(a).__name__} of dtype {x.dtype}")
        arrays.append(x)
    try:
        shaped = np.broadcast_arrays(*arrays)
    except ValueError:
        shapes = ", ".join(f"{n} {np.shape(x)}" for n, x in zip(names, arrays))
        raise ValueError(f"arguments do not broadcast to one shape: {shapes}") from None
    shape = shaped[0].shape
    return [np.ascontiguousarray(x, dtype=np.float64).ravel() for x in shaped], shape


def _shaped(x: NDArray[np.float64], shape: Tuple[int, ...]) -> Union[float, NDArray[np.float64]]:
    return float(x[0]) if shape == () else x.reshape(shape)


def _run(method: Callable[..., Tuple[Any, ...]], what: str, names: Tuple[str, ...], args: Tuple[ArrayLike, ...],
         extra: Tuple[Any, ...] = ()) -> list[Floats]:
    flat, shape = _floats(args, names)
    *outs, invalid, outside, first, why = method(*flat, *extra)
    _warn(what, shape, invalid, outside, first, why)
    return [_shaped(o, shape) for o in outs]


def _digest(path: str) -> Optional[str]:
    """The file's SHA-256, or None if it cannot be read again."""
    try:
        with open(path, "rb") as f:
            return hashlib.sha256(f.read()).hexdigest()
    except OSError:
        return None


# --- the grid ------------------------------------------------------------------

_TEFF = """teff : array_like
        Effective temperature, K (100 to 1e6: outside that physical window a
        value is invalid, as what no star has).
    logg : array_like
        The base-10 logarithm of the surface gravity g in cm s^-2 (-3 to 10)."""
_TAU = """tau : array_like
        Rosseland optical depth, linear (> 0, at most 1e100; below 1e-100 it
        is taken as 1e-100, where q is constant)."""
_INVALID = """InvalidValueWarning
        Where an argument is invalid (NaN, infinite or out of its domain):
        the result is NaN there; the message counts those points and says
        why the first is invalid."""
_OUTSIDE = """OutsideGridWarning
        Where (teff, logg) is outside the grid's triangles: the value there
        is that of the nearest point of their boundary."""
_RANGE = """The grid of the 37 simulations spans Teff of about 4190 to 6900 K and
    log g of 2.2 to 4.74 (Table 1 of [2]_); values are interpolated linearly
    on its triangles in (log10 Teff, log g), and constant along the nearest
    boundary point outside them. Arguments broadcast as NumPy's do: scalars
    give a float, arrays an array of the broadcast shape (int, float32,
    lists and 0-d arrays are taken, as float64)."""


@_public
class Grid:
    """A grid of simulations with its triangles and one T(tau) relation.

    Any number of grids may live in one process; each is immutable and
    safe to share by threads (the loops over arrays release the GIL).

    Parameters
    ----------
    path : str or os.PathLike, optional
        A data file in the layout of TtauFeH0.dat (the CDS file of [1]_);
        ``"table1"`` (case and blanks aside) for Table 1 of [2]_, compiled
        in, which has alpha and sigma_alpha only; None (the default) for
        the embedded TtauFeH0.dat. A file named table1 is ``"./table1"``.
    triangulation : {"routine", "delaunay"}, optional
        "routine" (the default): the triangles of the routine distributed
        with the papers, as MESA-contrib's hydro_Ttau runs it; "delaunay":
        Delaunay triangles in (log10 Teff, log g).
    relation : str, optional
        The T(tau) relation of T, hopf_q, tau_of_T, tau_eff, gradr_factor,
        photosphere and atmosphere: one of RELATIONS ("grid", the default:
        q(tau) interpolated on the grid; "grid_solar", "trampedach_solar",
        "eddington", "krishna_swamy", "val_c").

    Raises
    ------
    FileNotFoundError, PermissionError, IsADirectoryError
        A file that cannot be read (subclasses of OSError).
    DataError
        A file that does not parse (a ValueError), with its file, line and
        column.
    ValueError
        An unknown triangulation or relation.
    TypeError
        A path that is not a str or os.PathLike.

    See Also
    --------
    RELATIONS, TRIANGULATIONS : The valid names.

    Notes
    -----
    Two grids are equal when they give the same numbers: the same source
    (for files, the same bytes), triangulation and relation. ``repr`` gives
    an expression that builds an equal grid; grids pickle by the same
    arguments.

    {references}

    Examples
    --------
    >>> import trampedach
    >>> grid = trampedach.Grid("table1", triangulation="delaunay")
    >>> grid
    trampedach.Grid('table1', triangulation='delaunay')
    >>> round(grid.alpha(5774, 4.438), 3)
    1.764
    >>> trampedach.Grid() == trampedach.Grid(relation="grid")
    True
    """

    __slots__ = ("_core", "_path", "_key")

    def __init__(self, path: Union[str, os.PathLike[str], None] = None, triangulation: str = "routine", relation: str = "grid") -> None:
        """Load a grid; see help(trampedach.Grid)."""
        if path is not None and not isinstance(path, (str, os.PathLike)):
            raise TypeError(f"path must be a str, an os.PathLike or None, not {type(path).__name__}")
        for name, value in (("triangulation", triangulation), ("relation", relation)):
            if not isinstance(value, str):
                raise TypeError(f"{name} must be a str, not {type(value).__name__}")
        fs = None if path is None else os.fspath(path)
        if fs is not None and not isinstance(fs, str):
            raise TypeError("path must be a str path, not bytes")
        core = _core.Core(fs, triangulation, relation)
        kind, file = core.origin
        self._core = core
        self._path: Optional[str] = {"embedded": None, "table1": "table1"}.get(kind, file)
        content = _digest(file) if kind == "file" and file is not None else None
        self._key = (kind, content if content is not None else file, core.triangulation, core.relation)

    def __repr__(self) -> str:
        args = [] if self._path is None else [repr(self._path)]
        if self._core.triangulation != "routine":
            args.append(f"triangulation={self._core.triangulation!r}")
        if self._core.relation != "grid":
            args.append(f"relation={self._core.relation!r}")
        return f"trampedach.Grid({', '.join(args)})"

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Grid):
            return NotImplemented
        return self._key == other._key

    def __hash__(self) -> int:
        return hash(self._key)

    def __reduce__(self) -> Any:
        return (Grid, (self._path, self._core.triangulation, self._core.relation))

    @property
    def path(self) -> Optional[str]:
        """The source as Grid takes it: None (embedded), "table1", or the file's path as given.

        Examples
        --------
        >>> import trampedach
        >>> trampedach.Grid(" Table1 ").path
        'table1'
        """
        return self._path

    @property
    def source(self) -> str:
        """The data source in words, as the library's messages name it.

        Examples
        --------
        >>> import trampedach
        >>> trampedach.Grid().source
        'the embedded TtauFeH0.dat'
        """
        return str(self._core.source)

    @property
    def relation(self) -> str:
        """The T(tau) relation's name, one of RELATIONS.

        Examples
        --------
        >>> import trampedach
        >>> trampedach.Grid(relation="Eddington").relation
        'eddington'
        """
        return str(self._core.relation)

    @property
    def triangulation(self) -> str:
        """The triangulation's name, one of TRIANGULATIONS.

        Examples
        --------
        >>> import trampedach
        >>> trampedach.Grid().triangulation
        'routine'
        """
        return str(self._core.triangulation)

    def nodes(self) -> dict[str, NDArray[np.float64]]:
        """The simulations of the grid, as arrays.

        Returns
        -------
        dict of str to numpy.ndarray
            The keys ``"teff"`` (K), ``"logg"`` (log10 of g in cm s^-2), ``"alpha"``
            and ``"sigma_alpha"``, one element per simulation in the order
            of the source.

        Examples
        --------
        >>> import trampedach
        >>> nodes = trampedach.Grid().nodes()
        >>> len(nodes["teff"]), sorted(nodes)
        (37, ['alpha', 'logg', 'sigma_alpha', 'teff'])
        """
        n = np.array(self._core.nodes(), dtype=np.float64).reshape(-1, 4)
        return {"teff": n[:, 0], "logg": n[:, 1], "alpha": n[:, 2], "sigma_alpha": n[:, 3]}

    @overload
    def alpha(self, teff: float, logg: float) -> float: ...  # type: ignore[overload-overlap, unused-ignore]
    @overload
    def alpha(self, teff: ArrayLike, logg: ArrayLike) -> NDArray[np.float64]: ...

    @_doc(f"""The calibrated mixing-length parameter alpha at (teff, logg).

    alpha of the 3D simulations (Table 1 of [2]_), interpolated linearly on
    the grid's triangles.

    Parameters
    ----------
    {_TEFF}

    Returns
    -------
    float or numpy.ndarray
        The mixing-length parameter, dimensionless (1.55 to 2.06 at the
        simulations); NaN where the arguments are invalid.

    Warns
    -----
    {_INVALID}
    {_OUTSIDE}

    See Also
    --------
    sigma_alpha : Its standard deviation.
    outside : Where the grid ends.

    Notes
    -----
    {_RANGE}

    {{references}}

    Examples
    --------
    >>> import numpy as np, trampedach
    >>> grid = trampedach.Grid()
    >>> round(grid.alpha(5772, 4.438), 4)
    1.7673
    >>> np.round(grid.alpha([4500, 5500, 6500], 4.0), 4)
    array([1.8448, 1.7564, 1.6612])
    """)
    def alpha(self, teff: ArrayLike, logg: ArrayLike) -> Union[float, NDArray[np.float64]]:
        return _run(self._core.alpha, "alpha", ("teff", "logg"), (teff, logg))[0]

    @overload
    def sigma_alpha(self, teff: float, logg: float) -> float: ...  # type: ignore[overload-overlap, unused-ignore]
    @overload
    def sigma_alpha(self, teff: ArrayLike, logg: ArrayLike) -> NDArray[np.float64]: ...

    @_doc(f"""The standard deviation of alpha at (teff, logg).

    The spread of alpha in time over each simulation (Table 1 of [2]_),
    interpolated linearly on the grid's triangles as alpha is.

    Parameters
    ----------
    {_TEFF}

    Returns
    -------
    float or numpy.ndarray
        The standard deviation, dimensionless; NaN where the arguments are invalid.

    Warns
    -----
    {_INVALID}
    {_OUTSIDE}

    See Also
    --------
    alpha : The calibrated value.

    Notes
    -----
    {_RANGE}

    {{references}}

    Examples
    --------
    >>> import trampedach
    >>> grid = trampedach.Grid()
    >>> round(grid.sigma_alpha(5772, 4.438), 4)
    0.0305
    """)
    def sigma_alpha(self, teff: ArrayLike, logg: ArrayLike) -> Union[float, NDArray[np.float64]]:
        return _run(self._core.sigma_alpha, "sigma_alpha", ("teff", "logg"), (teff, logg))[0]

    @overload
    def outside(self, teff: float, logg: float) -> bool: ...  # type: ignore[overload-overlap, unused-ignore]
    @overload
    def outside(self, teff: ArrayLike, logg: ArrayLike) -> NDArray[np.bool_]: ...

    @_doc(f"""Whether (teff, logg) is outside the grid's triangles.

    Outside, every function gives the value of the nearest point of their
    boundary, with an OutsideGridWarning; this function issues none for
    outside points.

    Parameters
    ----------
    {_TEFF}

    Returns
    -------
    bool or numpy.ndarray of bool
        The answer: True outside the triangles (and where the arguments are invalid,
        where no function interpolates), False inside.

    Warns
    -----
    InvalidValueWarning
        Where an argument is invalid: the result is True there; the
        message counts those points and says why the first is invalid.

    See Also
    --------
    OutsideGridWarning : What the other functions say outside.

    Notes
    -----
    {_RANGE}

    {{references}}

    Examples
    --------
    >>> import trampedach
    >>> grid = trampedach.Grid()
    >>> grid.outside([5772, 9000], 4.438)
    array([False,  True])
    """)
    def outside(self, teff: ArrayLike, logg: ArrayLike) -> Union[bool, NDArray[np.bool_]]:
        flat, shape = _floats((teff, logg), ("teff", "logg"))
        out, invalid, _, first, why = self._core.outside(*flat)
        _warn("outside", shape, invalid, 0, first, why, result="True there")
        out = out != 0  # NaN (invalid) is True: not inside
        return bool(out[0]) if shape == () else out.reshape(shape)

    @overload
    def hopf_q(self, teff: float, logg: float, tau: float, derivatives: Literal[0] = ...) -> float: ...  # type: ignore[overload-overlap, unused-ignore]
    @overload
    def hopf_q(self, teff: ArrayLike, logg: ArrayLike, tau: ArrayLike, derivatives: Literal[0] = ...) -> NDArray[np.float64]: ...
    @overload
    def hopf_q(self, teff: ArrayLike, logg: ArrayLike, tau: ArrayLike, derivatives: Literal[1]) -> Hopf: ...
    @overload
    def hopf_q(self, teff: ArrayLike, logg: ArrayLike, tau: ArrayLike, derivatives: Literal[2]) -> Hopf2: ...

    @_doc(f"""The generalised Hopf function q(tau) of the relation, and its derivatives.

    T^4 = 3/4 Teff^4 (tau + q(tau)) defines q; the grid relation
    interpolates the q(tau) of the simulations [1]_, the others are closed
    forms or a single table.

    Parameters
    ----------
    {_TEFF}
    {_TAU}
    derivatives : {{0, 1, 2}}, optional
        0 (the default): q alone; 1: q and dq/dtau; 2: also d2q/dtau2.

    Returns
    -------
    float, numpy.ndarray, Hopf or Hopf2
        The Hopf function q, dimensionless; with derivatives=1 a Hopf(q, dq_dtau), with 2 a
        Hopf2(q, dq_dtau, d2q_dtau2). NaN where the arguments are invalid.

    Raises
    ------
    ValueError
        derivatives not 0, 1 or 2.
    DataError
        A grid without q(tau) (Table 1) with a relation that needs it.

    Warns
    -----
    {_INVALID}
    {_OUTSIDE}

    See Also
    --------
    T : The temperature it gives.

    Notes
    -----
    {_RANGE} The depths of the q(tau) tables span tau from about 1e-5 to
    100; q is constant above and below them, as in the routine.

    {{references}}

    Examples
    --------
    >>> import trampedach
    >>> grid = trampedach.Grid()
    >>> round(grid.hopf_q(5772, 4.438, 0.5), 4)
    0.8095
    >>> h = grid.hopf_q(5772, 4.438, 0.5, derivatives=1)
    >>> round(h.q, 4), round(h.dq_dtau, 4)
    (0.8095, 0.2578)
    """)
    def hopf_q(self, teff: ArrayLike, logg: ArrayLike, tau: ArrayLike, derivatives: int = 0) -> Union[float, NDArray[np.float64], Hopf, Hopf2]:
        names = ("teff", "logg", "tau")
        if derivatives == 0:
            return _run(self._core.hopf_q, "hopf_q", names, (teff, logg, tau))[0]
        if derivatives == 1:
            return Hopf(*_run(self._core.hopf_q, "hopf_q", names, (teff, logg, tau)))
        if derivatives == 2:
            return Hopf2(*_run(self._core.hopf_q2, "hopf_q", names, (teff, logg, tau)))
        raise ValueError(f"derivatives must be 0, 1 or 2, not {derivatives!r}")

    @overload
    def T(self, teff: float, logg: float, tau: float, derivatives: Literal[False] = ...) -> float: ...  # type: ignore[overload-overlap, unused-ignore]
    @overload
    def T(self, teff: ArrayLike, logg: ArrayLike, tau: ArrayLike, derivatives: Literal[False] = ...) -> NDArray[np.float64]: ...
    @overload
    def T(self, teff: ArrayLike, logg: ArrayLike, tau: ArrayLike, derivatives: Literal[True]) -> TemperatureD: ...

    @_doc(f"""The temperature at optical depth tau: T^4 = 3/4 Teff^4 (tau + q(tau)).

    Parameters
    ----------
    {_TEFF}
    {_TAU}
    derivatives : bool, optional
        False (the default): T alone; True: T and its partial derivatives.

    Returns
    -------
    float, numpy.ndarray or TemperatureD
        The temperature T, K; with derivatives=True a TemperatureD(T, dT_dtau, dT_dteff,
        dT_dlogg). NaN where the arguments are invalid.

    Raises
    ------
    DataError
        A grid without q(tau) (Table 1) with a relation that needs it.

    Warns
    -----
    {_INVALID}
    {_OUTSIDE}

    See Also
    --------
    tau_of_T : Its inverse.
    hopf_q : The q(tau) of the relation.

    Notes
    -----
    {_RANGE}

    {{references}}

    Examples
    --------
    >>> import trampedach
    >>> grid = trampedach.Grid()
    >>> round(grid.T(5772, 4.438, 1.0), 2)
    6316.6
    >>> d = grid.T(5772, 4.438, 1.0, derivatives=True)
    >>> round(d.dT_dtau, 2)
    928.46
    """)
    def T(self, teff: ArrayLike, logg: ArrayLike, tau: ArrayLike, derivatives: bool = False) -> Union[float, NDArray[np.float64], TemperatureD]:
        names = ("teff", "logg", "tau")
        if derivatives:
            return TemperatureD(*_run(self._core.t_of_tau_d, "T", names, (teff, logg, tau)))
        return _run(self._core.t_of_tau, "T", names, (teff, logg, tau))[0]

    @overload
    def tau_of_T(self, teff: float, logg: float, T: float) -> float: ...  # type: ignore[overload-overlap, unused-ignore]
    @overload
    def tau_of_T(self, teff: ArrayLike, logg: ArrayLike, T: ArrayLike) -> NDArray[np.float64]: ...

    @_doc(f"""The optical depth where the temperature is T: the inverse of T(tau).

    Parameters
    ----------
    {_TEFF}
    T : array_like
        Temperature, K (finite, above T(tau -> 0) of the relation at
        (teff, logg), its lowest temperature).

    Returns
    -------
    float or numpy.ndarray
        The Rosseland optical depth tau; NaN where the arguments are
        invalid or T is not above T(tau -> 0).

    Raises
    ------
    DataError
        A grid without q(tau) (Table 1) with a relation that needs it.

    Warns
    -----
    {_INVALID}
    {_OUTSIDE}

    See Also
    --------
    T : The temperature at tau.
    tau_eff : Where T = Teff.

    Notes
    -----
    {_RANGE}

    {{references}}

    Examples
    --------
    >>> import trampedach
    >>> grid = trampedach.Grid()
    >>> round(grid.tau_of_T(5772, 4.438, 6316.6), 4)
    1.0
    >>> round(grid.tau_of_T(5772, 4.438, grid.T(5772, 4.438, 0.1)), 12)
    0.1
    """)
    def tau_of_T(self, teff: ArrayLike, logg: ArrayLike, T: ArrayLike) -> Union[float, NDArray[np.float64]]:
        return _run(self._core.tau_of_t, "tau_of_T", ("teff", "logg", "T"), (teff, logg, T))[0]

    @overload
    def tau_eff(self, teff: float, logg: float) -> float: ...  # type: ignore[overload-overlap, unused-ignore]
    @overload
    def tau_eff(self, teff: ArrayLike, logg: ArrayLike) -> NDArray[np.float64]: ...

    @_doc(f"""The optical depth of the photosphere, where T = Teff: tau + q(tau) = 4/3.

    Parameters
    ----------
    {_TEFF}

    Returns
    -------
    float or numpy.ndarray
        The Rosseland optical depth tau_eff (2/3 for the Eddington
        relation); NaN where the arguments are invalid.

    Raises
    ------
    DataError
        A grid without q(tau) (Table 1) with a relation that needs it.

    Warns
    -----
    {_INVALID}
    {_OUTSIDE}

    See Also
    --------
    tau_of_T : The depth of any temperature.

    Notes
    -----
    {_RANGE}

    {{references}}

    Examples
    --------
    >>> import trampedach
    >>> round(trampedach.Grid(relation="eddington").tau_eff(5772, 4.438), 12)
    0.666666666667
    """)
    def tau_eff(self, teff: ArrayLike, logg: ArrayLike) -> Union[float, NDArray[np.float64]]:
        return _run(self._core.tau_eff, "tau_eff", ("teff", "logg"), (teff, logg))[0]

    @overload
    def gradr_factor(self, teff: float, logg: float, tau: float) -> float: ...  # type: ignore[overload-overlap, unused-ignore]
    @overload
    def gradr_factor(self, teff: ArrayLike, logg: ArrayLike, tau: ArrayLike) -> NDArray[np.float64]: ...

    @_doc(f"""The factor 1 + dq/dtau of the radiative gradient at tau.

    The diffusion approximation gives d T^4/d tau = 3/4 Teff^4, the T(tau)
    relation 3/4 Teff^4 (1 + dq/dtau): for the structure to follow the
    relation, a code's radiative gradient is multiplied by this factor
    (MESA's gradr_factor, ASTEC's tgrfct). Deep down it tends to 1.

    Parameters
    ----------
    {_TEFF}
    {_TAU}

    Returns
    -------
    float or numpy.ndarray
        The factor 1 + dq/dtau, dimensionless; NaN where the arguments are invalid.

    Raises
    ------
    DataError
        A grid without q(tau) (Table 1) with a relation that needs it.

    Warns
    -----
    {_INVALID}
    {_OUTSIDE}

    See Also
    --------
    hopf_q : The q and dq/dtau of the relation.

    Notes
    -----
    {_RANGE}

    {{references}}

    Examples
    --------
    >>> import trampedach
    >>> grid = trampedach.Grid()
    >>> round(grid.gradr_factor(5772, 4.438, 0.5), 4)
    1.2578
    """)
    def gradr_factor(self, teff: ArrayLike, logg: ArrayLike, tau: ArrayLike) -> Union[float, NDArray[np.float64]]:
        return _run(self._core.gradr_factor, "gradr_factor", ("teff", "logg", "tau"), (teff, logg, tau))[0]

    @_doc(f"""The simple photosphere at tau with a constant opacity kappa.

    P = tau g / kappa + a T(0)^4 / 3 (hydrostatic equilibrium with a
    constant kappa, and the radiation pressure at the top) and T from the
    relation at tau, with their partial derivatives, as TTAU_PHOTOSPHERE.

    Parameters
    ----------
    {_TEFF}
    {_TAU}
    kappa : array_like
        The Rosseland opacity, cm^2 g^-1 (finite, > 0).

    Returns
    -------
    Boundary
        The ln P, ln T and their partials; each field a float or an array of
        the broadcast shape, NaN where the arguments are invalid.

    Raises
    ------
    DataError
        A grid without q(tau) (Table 1) with a relation that needs it.

    Warns
    -----
    {_INVALID}
    {_OUTSIDE}

    See Also
    --------
    atmosphere : The same boundary with kappa(P, T) integrated.

    Notes
    -----
    {_RANGE}

    {{references}}

    Examples
    --------
    >>> import math, trampedach
    >>> b = trampedach.Grid().photosphere(5772, 4.438, 2 / 3, 0.3)
    >>> round(math.exp(b.lnP), 1), round(math.exp(b.lnT), 1)
    (60924.7, 5962.3)
    """)
    def photosphere(self, teff: ArrayLike, logg: ArrayLike, tau: ArrayLike, kappa: ArrayLike) -> Boundary:
        return Boundary(*_run(self._core.photosphere, "photosphere", ("teff", "logg", "tau", "kappa"),
                              (teff, logg, tau, kappa)))

    @overload
    def atmosphere(self, teff: ArrayLike, logg: ArrayLike, tau_base: ArrayLike, kappa: Callable[[float, float], Tuple[float, float, float]],
                   tolerance: Optional[float] = ..., prad_top: bool = ..., partials: Literal[True] = ...) -> Boundary: ...
    @overload
    def atmosphere(self, teff: ArrayLike, logg: ArrayLike, tau_base: ArrayLike, kappa: Callable[[float, float], Union[float, Tuple[float, float, float]]],
                   tolerance: Optional[float] = ..., prad_top: bool = ..., *, partials: Literal[False]) -> BoundaryPT: ...
    @_doc(f"""The ln P and ln T at tau_base from hydrostatic equilibrium integrated from tau -> 0.

    dP/dtau = g / kappa(P, T(tau)) with this relation's T(tau) and the
    caller's opacity, from the top of the atmosphere down to tau_base, with
    the partial derivatives of the result, as TTAU_ATMOSPHERE; or, with
    ``partials=False``, ln P and ln T alone, as TTAU_ATMOSPHERE_P: ln P
    integrated by itself, kappa asked for kappa only, fewer calls of it.

    Parameters
    ----------
    {_TEFF}
    tau_base : array_like
        The Rosseland optical depth of the base of the atmosphere (finite,
        > 0).
    kappa : callable
        ``kappa(lnP, lnT) -> (kappa, dlnkap_dlnP, dlnkap_dlnT)``: the
        Rosseland opacity in cm^2 g^-1 (finite, > 0) and its logarithmic
        derivatives (finite), at ln P (P in dyn cm^-2) and ln T (T in K).
        With ``partials=False``, ``kappa(lnP, lnT) -> kappa`` (a number), or
        the same three numbers, of which only the first is read.
    tolerance : float, optional
        The error allowed per step (finite, > 0); default 5e-9, which gives
        ln P to about 5e-9.
    prad_top : bool, optional
        Whether P starts at the radiation pressure of the relation's T(0),
        P(0) = a T(0)^4 / 3, at tau -> 0 (True, the default, with its
        partials), or at 0 (for an opacity whose P is the column's weight
        alone).
    partials : bool, optional
        True (the default): ln P, ln T and their partials; False: ln P and
        ln T alone (the same ln P within the tolerance).

    Returns
    -------
    Boundary or BoundaryPT
        The ln P, ln T at tau_base and their partials (a BoundaryPT of ln P
        and ln T with ``partials=False``); each field a float or an array of
        the broadcast shape, NaN where the arguments are invalid.

    Raises
    ------
    TypeError
        kappa not callable, or returning other than three numbers (one
        number or three with ``partials=False``).
    ValueError
        tolerance not a finite number > 0; kappa returning a kappa that is
        not finite and > 0, or non-finite derivatives.
    Exception
        Whatever kappa raises, as itself, with attributes ``lnP`` and
        ``lnT`` where it was raised, when the integration cannot get past
        it. An exception refuses the state, as IERR /= 0 does in C: the
        start tries a higher guess, a trial stage a shorter step, and a
        point that then integrates raises nothing.
    RuntimeError
        An integration that cannot reach tau_base.

    Warns
    -----
    {_INVALID}
    {_OUTSIDE}

    See Also
    --------
    photosphere : The closed form for a constant kappa.

    Notes
    -----
    {_RANGE} The loop calls kappa, a Python callable, so it holds the GIL.

    {{references}}

    Examples
    --------
    A constant opacity gives P = g tau / kappa, and the radiation pressure
    at the top, as the photosphere's closed form:

    >>> import math, trampedach
    >>> b = trampedach.Grid().atmosphere(5772, 4.438, 2 / 3, lambda lnP, lnT: (0.3, 0.0, 0.0), prad_top=False)
    >>> round(math.exp(b.lnP) / (10 ** 4.438 * (2 / 3) / 0.3), 9)
    1.0
    >>> on = trampedach.Grid().atmosphere(5772, 4.438, 2 / 3, lambda lnP, lnT: (0.3, 0.0, 0.0))
    >>> abs(on.lnP - trampedach.photosphere(5772, 4.438, 2 / 3, 0.3).lnP) < 1e-9
    True

    Without partials, kappa may return kappa alone:

    >>> p = trampedach.Grid().atmosphere(5772, 4.438, 2 / 3, lambda lnP, lnT: 0.3, partials=False)
    >>> abs(p.lnP - on.lnP) < 1e-9
    True
    """)
    def atmosphere(self, teff: ArrayLike, logg: ArrayLike, tau_base: ArrayLike, kappa: Callable[[float, float], Any],
                   tolerance: Optional[float] = None, prad_top: bool = True, partials: bool = True) -> Union[Boundary, BoundaryPT]:
        if not callable(kappa):
            what = "kappa(lnP, lnT) -> (kappa, dlnkap_dlnP, dlnkap_dlnT)" if partials else "kappa(lnP, lnT) -> kappa"
            raise TypeError(f"kappa must be a callable {what}")
        if tolerance is not None:
            try:
                tol = float(tolerance)
            except (TypeError, ValueError):
                raise TypeError(f"tolerance must be a number, not {type(tolerance).__name__}") from None
            if not (np.isfinite(tol) and tol > 0):
                raise ValueError(f"tolerance must be a finite number > 0, not {tolerance!r}")
            tolerance = tol
        if not isinstance(partials, (bool, np.bool_)):
            raise TypeError(f"partials must be True or False, not {partials!r}")
        core = self._core.atmosphere if partials else self._core.atmosphere_p
        record = Boundary if partials else BoundaryPT
        return record(*_run(core, "atmosphere", ("teff", "logg", "tau_base"),
                            (teff, logg, tau_base), (kappa, tolerance, bool(prad_top))))


_doc(Grid.__doc__ or "")(Grid)
