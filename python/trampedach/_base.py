"""What every part of the package uses: the types of its signatures, the
names of the core, the warnings and the exception, and the docstrings'
references."""

from __future__ import annotations

import os
import sys
import warnings
from typing import Any, Callable, Optional, Tuple, TypeVar, Union

import numpy as np
from numpy.typing import NDArray

from . import _core

#: An output: a float for scalar arguments, an array of their broadcast shape.
Floats = Union[float, NDArray[np.float64]]

RELATIONS: Tuple[str, ...] = tuple(_core.RELATIONS)
TRIANGULATIONS: Tuple[str, ...] = tuple(_core.TRIANGULATIONS)

_PACKAGE_DIR = os.path.dirname(os.path.abspath(__file__))
_F = TypeVar("_F")


def _public(obj: _F) -> _F:
    """Shown as trampedach.NAME (help, repr, pickle)."""
    setattr(obj, "__module__", "trampedach")
    return obj


_REFERENCES = """
    References
    ----------
    .. [1] Trampedach, R., Stein, R. F., Christensen-Dalsgaard, J., Nordlund, Å.,
       Asplund, M. 2014, "Improvements to stellar structure models, based on a
       grid of 3D convection simulations. I. T(tau) relations", MNRAS 442, 805.
    .. [2] Trampedach, R., Stein, R. F., Christensen-Dalsgaard, J., Nordlund, Å.,
       Asplund, M. 2014, "Improvements to stellar structure models, based on a
       grid of 3D convection simulations. II. Calibrating the mixing-length
       formulation", MNRAS 445, 4366."""


def _doc(text: str) -> Callable[[_F], _F]:
    """The docstring `text`, with the references put in at {references}."""

    def set_doc(obj: _F) -> _F:
        obj.__doc__ = text.replace("{references}", _REFERENCES.strip())
        return obj

    return set_doc


# --- warnings and exceptions ---------------------------------------------------


@_public
class OutsideGridWarning(UserWarning):
    """Some points were outside the grid of simulations.

    Their values are those of the nearest point of the boundary of the
    grid's triangles, as the routine distributed with the papers gives
    them: a constant continuation of the grid, not a calibration of those
    points (Paper II attempts no extrapolation beyond its grid). The
    message says how many points, of how many.

    See Also
    --------
    outside : Which points are outside.

    Notes
    -----
    A subclass of UserWarning, issued once per call at the caller's line.
    Silence it with ``warnings.simplefilter("ignore",
    trampedach.OutsideGridWarning)``, or make it an error with ``"error"``.

    Examples
    --------
    >>> import warnings, trampedach
    >>> with warnings.catch_warnings(record=True) as caught:
    ...     warnings.simplefilter("always")
    ...     a = trampedach.alpha([5772.0, 9000.0], 4.438)
    >>> print(caught[0].category.__name__, caught[0].message)
    OutsideGridWarning trampedach.alpha: 1 of 2 points outside the grid of simulations: values of the nearest point of its boundary
    """


@_public
class InvalidValueWarning(RuntimeWarning):
    """Some points had invalid arguments: their results are NaN.

    An argument is invalid when it is NaN or infinite, or outside its
    physical domain (Teff <= 0 K, tau <= 0, kappa <= 0, a temperature at or
    below T(tau -> 0), a point outside the core's physical window of
    Teff and log g). The message says how many points, of how many, and
    why the first one is invalid, in the function's own argument names.

    See Also
    --------
    OutsideGridWarning : The other warning of the package.

    Notes
    -----
    A subclass of RuntimeWarning (as NumPy's "invalid value encountered"),
    issued once per call at the caller's line; every function of the
    package follows this one rule for invalid points (``outside`` answers
    True there, its result being boolean).

    Examples
    --------
    >>> import math, warnings, trampedach
    >>> with warnings.catch_warnings(record=True) as caught:
    ...     warnings.simplefilter("always")
    ...     a = trampedach.alpha([5772.0, math.nan], 4.438)
    >>> print(caught[0].message)
    trampedach.alpha: 1 of 2 points invalid, NaN there; the first, at index 1: teff = NaN, expected ...
    """


@_public
class DataError(ValueError):
    """A data file that does not parse, or a grid without the data asked for.

    A subclass of ValueError. A file that cannot be read at all raises the
    OSError that open() would raise (FileNotFoundError, PermissionError,
    IsADirectoryError), not this.

    Parameters
    ----------
    message : str
        What is wrong, with the file and the line.
    file : str, optional
        The file, as given to Grid.
    line : int, optional
        The 1-based line of the file where the problem is.
    column : int, optional
        The 1-based character column where the offending field starts.

    Attributes
    ----------
    file : str or None
        The file, as given to Grid (None for a grid without the data asked
        for, such as q(tau) from Table 1).
    line : int or None
        The 1-based line, None when not known.
    column : int or None
        The 1-based column, None when not known or not about one field.

    See Also
    --------
    Grid : What raises it.

    Examples
    --------
    >>> import trampedach
    >>> try:
    ...     trampedach.Grid("table1").hopf_q(5772, 4.438, 0.5)
    ... except trampedach.DataError as e:
    ...     print(e.file, "|", e)
    None | no q(tau) table: the compiled-in Table 1 has alpha only; q(tau) needs a grid file such as TtauFeH0.dat; use trampedach.Grid() (the embedded TtauFeH0.dat) or trampedach.Grid(path) of such a file
    """

    def __init__(self, message: str, file: Optional[str] = None, line: Optional[int] = None,
                 column: Optional[int] = None) -> None:
        super().__init__(message)
        self.file = file
        self.line = line
        self.column = column

    def __reduce__(self) -> Any:
        return (type(self), (str(self), self.file, self.line, self.column))


def _stacklevel() -> int:
    """The stacklevel of the first frame outside the package, for a
    warnings.warn called by the caller of this function."""
    frame: Optional[Any] = sys._getframe(1)
    level = 1
    while frame is not None and os.path.dirname(os.path.abspath(frame.f_code.co_filename)) == _PACKAGE_DIR:
        frame = frame.f_back
        level += 1
    return level


def _points(n: int, size: int) -> str:
    return f"{n} of {size} point{'' if size == 1 else 's'}"


def _warn(what: str, shape: Tuple[int, ...], invalid: int, outside: int, first: Optional[int],
          why: Optional[str], result: str = "NaN there") -> None:
    size = int(np.prod(shape, dtype=np.int64))
    if invalid:
        where = ""
        if shape != ():
            index = np.unravel_index(first, shape) if first is not None else ()
            where = f"; the first, at index {index[0] if len(index) == 1 else tuple(int(i) for i in index)}"
        warnings.warn(f"trampedach.{what}: {_points(invalid, size)} invalid, {result}{where}: {why}",
                      InvalidValueWarning, stacklevel=_stacklevel())
    if outside:
        warnings.warn(f"trampedach.{what}: {_points(outside, size)} outside the grid of simulations: "
                      f"values of the nearest point of its boundary", OutsideGridWarning, stacklevel=_stacklevel())
