"""The named tuples that functions with several outputs return."""

from typing import NamedTuple

from ._base import Floats, _public

@_public
class Hopf(NamedTuple):
    """The Hopf function q(tau) and its first derivative, as ``hopf_q(..., derivatives=1)`` returns them.

    Attributes
    ----------
    q : float or numpy.ndarray
        The generalised Hopf function q(tau), dimensionless.
    dq_dtau : float or numpy.ndarray
        dq/dtau, dimensionless.

    Examples
    --------
    >>> import trampedach
    >>> h = trampedach.hopf_q(5772, 4.438, [0.1, 1.0], derivatives=1)
    >>> h.q.shape, type(h).__name__
    ((2,), 'Hopf')
    """

    q: Floats
    dq_dtau: Floats


@_public
class Hopf2(NamedTuple):
    """The Hopf function q(tau) and its first two derivatives, as ``hopf_q(..., derivatives=2)`` returns them.

    Attributes
    ----------
    q : float or numpy.ndarray
        The generalised Hopf function q(tau), dimensionless.
    dq_dtau : float or numpy.ndarray
        dq/dtau, dimensionless.
    d2q_dtau2 : float or numpy.ndarray
        d2q/dtau2, dimensionless.

    Examples
    --------
    >>> import trampedach
    >>> q, dq, d2q = trampedach.hopf_q(5772, 4.438, 1.0, derivatives=2)
    >>> isinstance(d2q, float)
    True
    """

    q: Floats
    dq_dtau: Floats
    d2q_dtau2: Floats


@_public
class TemperatureD(NamedTuple):
    """The temperature T(tau) and its partial derivatives, as ``T(..., derivatives=True)`` returns them.

    Attributes
    ----------
    T : float or numpy.ndarray
        The temperature, K.
    dT_dtau : float or numpy.ndarray
        dT/dtau at fixed Teff and log g, K.
    dT_dteff : float or numpy.ndarray
        dT/dTeff at fixed tau and log g, dimensionless (K per K).
    dT_dlogg : float or numpy.ndarray
        dT/d(log10 g) at fixed tau and Teff, K per dex.

    Examples
    --------
    >>> import trampedach
    >>> d = trampedach.T(5772, 4.438, 1.0, derivatives=True)
    >>> d.T == trampedach.T(5772, 4.438, 1.0)
    True
    """

    T: Floats
    dT_dtau: Floats
    dT_dteff: Floats
    dT_dlogg: Floats


@_public
class Boundary(NamedTuple):
    """The ln P and ln T at the base of the atmosphere and their partial derivatives.

    What photosphere and atmosphere return, in the order of the C routines
    TTAU_PHOTOSPHERE and TTAU_ATMOSPHERE.

    Attributes
    ----------
    lnP : float or numpy.ndarray
        ln of the total pressure P (dyn cm^-2) at tau.
    lnT : float or numpy.ndarray
        ln of the temperature T (K) at tau.
    dlnP_dlnTeff : float or numpy.ndarray
        d ln P / d ln Teff at fixed tau and g.
    dlnP_dlng : float or numpy.ndarray
        d ln P / d ln g at fixed tau and Teff.
    dlnP_dlnkap : float or numpy.ndarray
        d ln P / d ln kappa, kappa scaled by one factor everywhere.
    dlnT_dlnTeff : float or numpy.ndarray
        d ln T / d ln Teff at fixed tau and g.
    dlnT_dlng : float or numpy.ndarray
        d ln T / d ln g at fixed tau and Teff.

    Examples
    --------
    >>> import trampedach
    >>> b = trampedach.photosphere(5772, 4.438, [0.5, 2 / 3], 0.3)
    >>> b.lnP.shape, b._fields[:2]
    ((2,), ('lnP', 'lnT'))
    """

    lnP: Floats
    lnT: Floats
    dlnP_dlnTeff: Floats
    dlnP_dlng: Floats
    dlnP_dlnkap: Floats
    dlnT_dlnTeff: Floats
    dlnT_dlng: Floats


@_public
class BoundaryPT(NamedTuple):
    """The ln P and ln T at the base of the atmosphere, without partial derivatives.

    What ``atmosphere(..., partials=False)`` returns, as TTAU_ATMOSPHERE_P.

    Attributes
    ----------
    lnP : float or numpy.ndarray
        ln of the total pressure P (dyn cm^-2) at tau_base.
    lnT : float or numpy.ndarray
        ln of the temperature T (K) at tau_base.

    Examples
    --------
    >>> import trampedach
    >>> b = trampedach.atmosphere(5772, 4.438, [0.5, 2 / 3], lambda lnP, lnT: 0.3, partials=False)
    >>> b.lnP.shape, b._fields
    ((2,), ('lnP', 'lnT'))
    """

    lnP: Floats
    lnT: Floats
