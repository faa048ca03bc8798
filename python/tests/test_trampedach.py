"""The Python package against the C ABI of the same library (equal to the
last bit: one core), and its NumPy behaviour, warnings and errors.

Environment (set by `make test`): TRAMPEDACH_LIB, the shared library
libtrampedach.so; TRAMPEDACH_SYNTHETIC, a SYNTHETIC test grid file;
TRAMPEDACH_REAL, the shipped data/TtauFeH0.dat.
"""

import ctypes
import math
import os
import threading
import warnings
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest

import trampedach as tr

LIB = ctypes.CDLL(os.environ["TRAMPEDACH_LIB"])
D = ctypes.c_double
I = ctypes.c_int32
P = ctypes.POINTER


def c_call(name, inputs, n_out):
    """One C routine, Fortran style: inputs by reference, n_out doubles, IERR."""
    outs = [D() for _ in range(n_out)]
    ierr = I()
    getattr(LIB, name)(*[ctypes.byref(D(x)) for x in inputs], *[ctypes.byref(o) for o in outs], ctypes.byref(ierr))
    if ierr.value < 0:
        return [math.nan] * n_out, ierr.value
    return [o.value for o in outs], ierr.value


rng = np.random.default_rng(20261215)
N = 400
TEFF = rng.uniform(3900, 7200, N)
LOGG = rng.uniform(2.0, 5.0, N)
TAU = 10 ** rng.uniform(-5, 3, N)


def same(a, b):
    """Equal to the last bit (NaN equal to NaN)."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    return a.shape == b.shape and np.array_equal(a, b, equal_nan=True)


def quiet(f, *args, **kw):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return f(*args, **kw)


# --- every function against the C ABI --------------------------------------

def test_alpha_and_sigma_as_the_c_routines():
    c_alpha = [c_call("alpha_interp_", (t, g), 1) for t, g in zip(TEFF, LOGG)]
    c_sigma = [c_call("alpha_sigma_", (t, g), 1) for t, g in zip(TEFF, LOGG)]
    assert same(quiet(tr.alpha, TEFF, LOGG), [v[0][0] for v in c_alpha])
    assert same(quiet(tr.sigma_alpha, TEFF, LOGG), [v[0][0] for v in c_sigma])
    assert same(tr.outside(TEFF, LOGG), [v[1] == 1 for v in c_alpha])
    assert 0 < sum(v[1] == 1 for v in c_alpha) < N, "both inside and outside points"


def test_q_and_its_derivatives_as_hopf_q2():
    c = [c_call("hopf_q2_", (t, g, x), 3) for t, g, x in zip(TEFF, LOGG, TAU)]
    h = quiet(tr.hopf_q, TEFF, LOGG, TAU, derivatives=2)
    assert isinstance(h, tr.Hopf2)
    for k, field in enumerate(h):
        assert same(field, [v[0][k] for v in c])
    c1 = [c_call("hopf_q_", (t, g, x), 2) for t, g, x in zip(TEFF, LOGG, TAU)]
    h1 = quiet(tr.hopf_q, TEFF, LOGG, TAU, derivatives=1)
    assert same(h1.q, [v[0][0] for v in c1]) and same(h1.dq_dtau, [v[0][1] for v in c1])
    assert same(quiet(tr.hopf_q, TEFF, LOGG, TAU), h1.q)


def test_temperature_and_its_inverse_as_the_c_routines():
    c = [c_call("t_of_tau_d_", (t, g, x), 4) for t, g, x in zip(TEFF, LOGG, TAU)]
    d = quiet(tr.T, TEFF, LOGG, TAU, derivatives=True)
    for k, field in enumerate(d):
        assert same(field, [v[0][k] for v in c])
    assert same(quiet(tr.T, TEFF, LOGG, TAU), d.T)
    temps = TEFF * rng.uniform(0.6, 1.6, N)
    c_tau = [c_call("tau_of_t_", (t, g, x), 1) for t, g, x in zip(TEFF, LOGG, temps)]
    assert same(quiet(tr.tau_of_T, TEFF, LOGG, temps), [v[0][0] for v in c_tau])
    assert any(v[1] == -3 for v in c_tau), "some T below T(0): NaN in both"
    c_eff = [c_call("tau_of_t_", (t, g, t), 1) for t, g in zip(TEFF, LOGG)]
    assert same(quiet(tr.tau_eff, TEFF, LOGG), [v[0][0] for v in c_eff])


def test_gradr_factor_and_photosphere_as_the_c_routines():
    c = [c_call("ttau_gradr_factor_", (t, g, x), 1) for t, g, x in zip(TEFF, LOGG, TAU)]
    assert same(quiet(tr.gradr_factor, TEFF, LOGG, TAU), [v[0][0] for v in c])
    kap = 10 ** rng.uniform(-4, 0, N)
    c = [c_call("ttau_photosphere_", (t, g, x, k), 7) for t, g, x, k in zip(TEFF, LOGG, TAU, kap)]
    b = quiet(tr.photosphere, TEFF, LOGG, TAU, kap)
    assert isinstance(b, tr.Boundary)
    for k, field in enumerate(b):
        assert same(field, [v[0][k] for v in c])


KAPFN = ctypes.CFUNCTYPE(None, P(D), P(D), ctypes.c_void_p, P(D), P(D), P(D), P(I))


def power_law(lnp, lnt):
    """kappa = 1e-3 P^0.5 T^2 (no physics: a smooth test opacity)."""
    return 1e-3 * math.exp(0.5 * lnp + 2 * (lnt - math.log(5000))), 0.5, 2.0


@KAPFN
def c_power_law(lnp, lnt, kdata, kappa, dp, dt, ierr):
    kappa[0], dp[0], dt[0] = power_law(lnp[0], lnt[0])
    ierr[0] = 0


def test_atmosphere_as_ttau_atmosphere():
    for t, g, x in [(5772, 4.438, 2 / 3), (4700, 2.5, 1.0), (6300, 4.2, 10.0), (3600, 4.9, 0.5)]:
        outs = [D() for _ in range(7)]
        ierr = I()
        LIB.ttau_atmosphere_(ctypes.byref(D(t)), ctypes.byref(D(g)), ctypes.byref(D(x)), c_power_law, None,
                             *[ctypes.byref(o) for o in outs], ctypes.byref(ierr))
        assert ierr.value in (0, 1)
        b = quiet(tr.atmosphere, t, g, x, power_law)
        assert all(isinstance(v, float) for v in b)
        assert same(list(b), [o.value for o in outs])


# --- NumPy behaviour ---------------------------------------------------------

@pytest.mark.filterwarnings("ignore::trampedach.OutsideGridWarning")
def test_scalars_give_floats_and_arrays_broadcast():
    a = tr.alpha(5772, 4.438)
    assert type(a) is float
    assert a == c_call("alpha_interp_", (5772.0, 4.438), 1)[0][0]
    assert type(tr.hopf_q(5772, 4.438, 0.5)) is float
    t = np.array([5000.0, 5500.0, 6000.0])[:, None]
    g = np.array([4.0, 4.2, 4.4, 4.6])
    grid = tr.alpha(t, g)
    assert grid.shape == (3, 4)
    assert grid[1, 2] == tr.alpha(5500.0, 4.4)
    q = tr.hopf_q(5772, 4.438, np.logspace(-3, 1, 5))
    assert q.shape == (5,) and q[2] == tr.hopf_q(5772, 4.438, 0.1)


@pytest.mark.filterwarnings("ignore::trampedach.OutsideGridWarning")
def test_ints_float32_lists_and_0d_arrays():
    ref = tr.alpha([5000.0, 5772.0], [4.0, 4.438])
    assert same(tr.alpha([5000, 5772], [4, 4.438]), ref)
    assert same(tr.alpha(np.array([5000, 5772], dtype=np.int64), np.array([4.0, 4.438])), ref)
    f32 = tr.alpha(np.array([5000.0, 5772.0], dtype=np.float32), np.array([4.0, 4.438], dtype=np.float32))
    assert same(f32, tr.alpha(np.array([5000.0, 5772.0], dtype=np.float32).astype(float),
                              np.array([4.0, 4.438], dtype=np.float32).astype(float)))
    assert type(tr.alpha(np.array(5772.0), np.array(4.438))) is float
    strided = np.linspace(4000, 7000, 20)[::3]
    assert same(tr.alpha(strided, 4.4), tr.alpha(np.ascontiguousarray(strided), 4.4))


def test_bad_shapes_and_types_raise():
    with pytest.raises(ValueError, match="broadcast"):
        tr.alpha([5000.0, 5500.0, 6000.0], [4.0, 4.4])
    with pytest.raises(TypeError):
        tr.alpha("5772", 4.438)
    with pytest.raises(TypeError):
        tr.alpha([1 + 2j], [4.4])
    with pytest.raises(ValueError, match="T\\(tau\\) relation"):
        tr.Grid(relation="gray")
    with pytest.raises(ValueError, match="triangulation"):
        tr.Grid(triangulation="voronoi")
    with pytest.raises(ValueError, match="derivatives"):
        tr.hopf_q(5772, 4.438, 0.5, derivatives=3)
    with pytest.raises(TypeError, match="callable"):
        tr.atmosphere(5772, 4.438, 2 / 3, 0.3)


# --- warnings ----------------------------------------------------------------

def test_invalid_points_are_nan_with_one_runtime_warning():
    with pytest.warns(RuntimeWarning, match="2 invalid") as record:
        a = tr.alpha([5772.0, math.nan, -1.0], 4.438)
    assert len([w for w in record if w.category is RuntimeWarning]) == 1
    assert not math.isnan(a[0]) and math.isnan(a[1]) and math.isnan(a[2])
    with pytest.warns(RuntimeWarning, match="1 invalid"):
        q = tr.hopf_q(5772, 4.438, [0.5, 0.0])
    assert math.isnan(q[1])
    with pytest.warns(RuntimeWarning, match="1 invalid"):
        tau = tr.tau_of_T(5772, 4.438, [6000.0, 100.0])
    assert math.isnan(tau[1]) and tau[0] > 0


def test_outside_points_warn_once_and_can_be_silenced():
    with pytest.warns(tr.OutsideGridWarning, match="2 point") as record:
        a = tr.alpha([5772.0, 3000.0, 9000.0], 4.438)
    assert len(record) == 1 and issubclass(tr.OutsideGridWarning, UserWarning)
    assert np.all(np.isfinite(a))
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        warnings.simplefilter("ignore", tr.OutsideGridWarning)
        tr.alpha(3000.0, 4.438)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        tr.alpha(5772.0, 4.438)  # inside: no warning at all


# --- errors ------------------------------------------------------------------

def test_a_file_that_does_not_parse_raises_data_error_with_file_line_column(tmp_path):
    with open(os.environ["TRAMPEDACH_REAL"]) as f:
        lines = f.read().split("\n")
    row = lines[9].split()
    bad = lines[9].replace(row[4], "0.4x1", 1)
    lines[9] = bad
    path = tmp_path / "bad.dat"
    path.write_text("\n".join(lines))
    with pytest.raises(tr.DataError) as e:
        tr.Grid(path)
    assert e.value.file == str(path) and e.value.line == 10
    assert e.value.column == bad.index("0.4x1") + 1
    assert str(path) in str(e.value) and "line 10" in str(e.value)
    with pytest.raises(tr.DataError) as e:
        tr.Grid(tmp_path / "missing.dat")
    assert e.value.file == str(tmp_path / "missing.dat") and e.value.line is None


def test_table1_has_alpha_only():
    t1 = tr.Grid("table1")
    assert t1.alpha(5774, 4.438) == 1.764  # the Sun's row of Table 1
    # The same rule as TTAU_INIT and TRAMPEDACH_DATA: case and blanks aside.
    assert tr.Grid(" Table1 ").alpha(5774, 4.438) == 1.764
    assert c_call("alpha_interp_", (5774.0, 4.438), 1)[0][0] != 1.764, "the C ABI's grid is the file's"

    with pytest.raises(tr.DataError, match="q\\(tau\\)|TtauFeH0"):
        t1.hopf_q(5772, 4.438, 0.5)


# --- several grids, threads ----------------------------------------------------

def test_two_grids_and_two_relations_in_one_process():
    real = tr.Grid(os.environ["TRAMPEDACH_REAL"])
    synthetic = tr.Grid(os.environ["TRAMPEDACH_SYNTHETIC"])
    delaunay = tr.Grid(triangulation="delaunay")
    eddington = tr.Grid(relation="eddington")
    assert same(quiet(real.alpha, TEFF, LOGG), quiet(tr.alpha, TEFF, LOGG))
    assert not same(quiet(synthetic.hopf_q, TEFF, LOGG, TAU), quiet(real.hopf_q, TEFF, LOGG, TAU))
    assert not same(quiet(delaunay.alpha, TEFF, LOGG), quiet(real.alpha, TEFF, LOGG))
    assert np.all(quiet(eddington.hopf_q, TEFF, LOGG, TAU) == 2 / 3)
    # T = Teff (3/4 (tau + 2/3))^(1/4), the Eddington closed form.
    assert np.allclose(quiet(eddington.T, TEFF, LOGG, TAU), TEFF * (0.75 * (TAU + 2 / 3)) ** 0.25, rtol=1e-15, atol=0)


@pytest.mark.filterwarnings("ignore::trampedach.OutsideGridWarning")
def test_threads_share_one_grid():
    grid = tr.Grid()
    t = rng.uniform(4000, 7000, 200_000)
    g = rng.uniform(2.0, 5.0, 200_000)
    serial = quiet(grid.alpha, t, g)
    chunks = np.array_split(np.arange(t.size), 16)
    with ThreadPoolExecutor(8) as pool:
        parts = list(pool.map(lambda idx: grid.alpha(t[idx], g[idx]), chunks))
    assert same(np.concatenate(parts), serial)


# --- the callable opacity -----------------------------------------------------

class Opaque(Exception):
    pass


def test_an_exception_inside_kappa_propagates_as_itself():
    calls = []

    def kappa(lnp, lnt):
        calls.append((lnp, lnt))
        if len(calls) == 5:
            raise Opaque("no table here")
        return power_law(lnp, lnt)

    with pytest.raises(Opaque, match="no table here") as e:
        tr.atmosphere(5772, 4.438, 2 / 3, kappa)
    assert (e.value.lnP, e.value.lnT) == calls[-1]
    assert len(calls) == 5, "the integration stops at the exception"


def test_kappa_returning_nonsense_raises():
    with pytest.raises(TypeError, match="three numbers"):
        tr.atmosphere(5772, 4.438, 2 / 3, lambda lnp, lnt: 0.3)
    with pytest.raises(ValueError, match="kappa must be finite and > 0"):
        tr.atmosphere(5772, 4.438, 2 / 3, lambda lnp, lnt: (-1.0, 0.0, 0.0))


def test_constant_kappa_atmosphere_is_g_tau_over_kappa():
    # Hydrostatic equilibrium with a constant kappa: P = g tau / kappa without
    # P(0); with it (the default) the photosphere's P = g tau / kappa + a T(0)^4/3.
    b = tr.atmosphere(5772, 4.438, 2 / 3, lambda lnp, lnt: (0.3, 0.0, 0.0), prad_top=False)
    assert abs(b.lnP - math.log(10 ** 4.438 * (2 / 3) / 0.3)) < 1e-9
    assert abs(b.dlnP_dlnkap + 1) < 1e-9
    on = tr.atmosphere(5772, 4.438, 2 / 3, lambda lnp, lnt: (0.3, 0.0, 0.0))
    ph = tr.photosphere(5772, 4.438, 2 / 3, 0.3)
    assert abs(on.lnP - ph.lnP) < 1e-10 and abs(on.dlnP_dlnTeff - ph.dlnP_dlnTeff) < 1e-10
    assert on.dlnP_dlnTeff > 1e-7


def test_docstrings_on_every_function():
    for name in tr.__all__:
        obj = getattr(tr, name)
        if callable(obj) and not isinstance(obj, type):
            assert obj.__doc__ and len(obj.__doc__) > 20, name
    for name in ["alpha", "sigma_alpha", "outside", "hopf_q", "T", "tau_of_T", "tau_eff", "gradr_factor",
                 "photosphere", "atmosphere"]:
        assert getattr(tr.Grid, name).__doc__, name
