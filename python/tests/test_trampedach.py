"""The Python package against the C ABI of the same library (equal to the
last bit: one core), and its NumPy behaviour, warnings and errors.

Environment (set by `make test`): TRAMPEDACH_LIB, the shared library
libtrampedach.so; TRAMPEDACH_SYNTHETIC, a SYNTHETIC test grid file;
TRAMPEDACH_REAL, the shipped data/TtauFeH0.dat.
"""

import ctypes
import errno
import math
import os
import pathlib
import pickle
import shutil
import subprocess
import sys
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


def test_atmosphere_without_partials_as_ttau_atmosphere_p():
    calls = {"c": 0, "py": 0}

    @KAPFN
    def c_kappa_only(lnp, lnt, kdata, kappa, dp, dt, ierr):
        # The derivative outputs are never read: NaN changes nothing.
        calls["c"] += 1
        kappa[0], dp[0], dt[0] = power_law(lnp[0], lnt[0])[0], math.nan, math.nan
        ierr[0] = 0

    def kappa_only(lnp, lnt):
        calls["py"] += 1
        return power_law(lnp, lnt)[0]

    for t, g, x in [(5772, 4.438, 2 / 3), (4700, 2.5, 1.0), (6300, 4.2, 10.0), (3600, 4.9, 0.5)]:
        outs = [D() for _ in range(2)]
        ierr = I()
        calls["c"] = calls["py"] = 0
        LIB.ttau_atmosphere_p_(ctypes.byref(D(t)), ctypes.byref(D(g)), ctypes.byref(D(x)), c_kappa_only, None,
                               *[ctypes.byref(o) for o in outs], ctypes.byref(ierr))
        assert ierr.value in (0, 1)
        b = quiet(tr.atmosphere, t, g, x, kappa_only, partials=False)
        assert isinstance(b, tr.BoundaryPT) and all(isinstance(v, float) for v in b)
        assert same(list(b), [o.value for o in outs]) and calls["py"] == calls["c"]
        # atmosphere's own kappa serves too: its derivatives are not read.
        assert same(list(quiet(tr.atmosphere, t, g, x, power_law, partials=False)), list(b))
        full = quiet(tr.atmosphere, t, g, x, power_law)
        assert abs(b.lnP - full.lnP) <= 5e-9 and b.lnT == full.lnT
    arrays = quiet(tr.atmosphere, [5772, 4700], 4.438, 2 / 3, kappa_only, partials=False)
    assert arrays.lnP.shape == (2,)
    with pytest.raises(TypeError, match="a number"):
        tr.atmosphere(5772, 4.438, 2 / 3, lambda lnp, lnt: "x", partials=False)
    with pytest.raises(ValueError, match="kappa must be finite and > 0"):
        tr.atmosphere(5772, 4.438, 2 / 3, lambda lnp, lnt: -1.0, partials=False)
    with pytest.raises(TypeError, match="partials must be True or False"):
        tr.atmosphere(5772, 4.438, 2 / 3, kappa_only, partials="no")
    with pytest.raises(Opaque) as e:
        tr.atmosphere(5772, 4.438, 2 / 3, lambda lnp, lnt: (_ for _ in ()).throw(Opaque("no table")), partials=False)
    assert math.isfinite(e.value.lnP) and math.isfinite(e.value.lnT)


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
        tr.Grid(triangulation=1)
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

HERE = os.path.abspath(__file__)


def test_invalid_points_are_nan_with_one_invalid_value_warning():
    with pytest.warns(tr.InvalidValueWarning, match="2 of 3 points invalid") as record:
        a = tr.alpha([5772.0, math.nan, -1.0], 4.438)
    assert len(record) == 1 and issubclass(tr.InvalidValueWarning, RuntimeWarning)
    assert not math.isnan(a[0]) and math.isnan(a[1]) and math.isnan(a[2])
    assert "at index 1: teff = NaN" in str(record[0].message)
    with pytest.warns(tr.InvalidValueWarning, match="1 of 2 points invalid.*at index 1: tau = 0.0, expected") as record:
        q = tr.hopf_q(5772, 4.438, [0.5, 0.0])
    assert math.isnan(q[1])
    with pytest.warns(tr.InvalidValueWarning, match="1 of 2 points invalid.*at index 1: no solution: T = 100 K"):
        tau = tr.tau_of_T(5772, 4.438, [6000.0, 100.0])
    assert math.isnan(tau[1]) and tau[0] > 0
    with pytest.warns(tr.InvalidValueWarning, match=r"1 of 6 points invalid.*at index \(1, 2\): logg = inf"):
        tr.alpha(np.full((2, 3), 5772.0), np.array([[4.4, 4.4, 4.4], [4.4, 4.4, math.inf]]))


def test_each_function_speaks_of_its_own_arguments():
    """The first invalid point's reason names the function's own argument
    (logg, T: the Python names), and alpha's says nothing of tau."""
    cases = [
        (tr.alpha, (5772.0, math.nan), "logg = NaN"),
        (tr.sigma_alpha, (-5.0, 4.4), "teff = -5.0"),
        (tr.hopf_q, (5772.0, 4.4, -1.0), "tau = -1.0"),
        (tr.T, (5772.0, 4.4, math.inf), "tau = inf"),
        (tr.tau_of_T, (5772.0, 4.4, math.nan), "T = NaN"),
        (tr.tau_eff, (5772.0, math.nan), "logg = NaN"),
        (tr.gradr_factor, (5772.0, 4.4, 0.0), "tau = 0.0"),
        (tr.photosphere, (5772.0, 4.4, 0.5, -1.0), "kappa = -1.0"),
        (tr.atmosphere, (5772.0, 4.4, -1.0, power_law), "tau_base = -1.0"),
    ]
    for f, args, reason in cases:
        with warnings.catch_warnings(record=True) as record:
            warnings.simplefilter("always")
            f(*args)
        messages = [str(w.message) for w in record if w.category is tr.InvalidValueWarning]
        assert len(messages) == 1, (f.__name__, messages)
        assert messages[0].startswith(f"trampedach.{f.__name__}: 1 of 1 point invalid") and reason in messages[0], messages
    with warnings.catch_warnings(record=True) as record:
        warnings.simplefilter("always")
        tr.alpha([5772.0, math.nan, 1e300], [math.nan, 4.4, 4.4])
    assert "tau" not in str(record[0].message) and "log_g" not in str(record[0].message)
    with warnings.catch_warnings(record=True) as record:
        warnings.simplefilter("always")
        tr.hopf_q(5772.0, 4.4, -1e300)
    assert str(record[0].message).endswith("tau = -1e300, expected a finite number > 0"), "a number as Python reads it"


def test_outside_points_warn_once_and_can_be_silenced():
    with pytest.warns(tr.OutsideGridWarning, match="2 of 3 points outside") as record:
        a = tr.alpha([5772.0, 3000.0, 9000.0], 4.438)
    assert len(record) == 1 and issubclass(tr.OutsideGridWarning, UserWarning)
    assert not issubclass(tr.OutsideGridWarning, RuntimeWarning)
    assert np.all(np.isfinite(a))
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        warnings.simplefilter("ignore", tr.OutsideGridWarning)
        tr.alpha(3000.0, 4.438)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        tr.alpha(5772.0, 4.438)  # inside: no warning at all


def test_outside_follows_the_one_rule_for_invalid_points():
    """NaN in: a warning, not an exception, and True (not inside) there."""
    with pytest.warns(tr.InvalidValueWarning, match="trampedach.outside: 1 of 3 points invalid, True there") as record:
        o = tr.outside([5772.0, math.nan, 9000.0], 4.438)
    assert o.dtype == bool and list(o) == [False, True, True]
    assert len(record) == 1, "no OutsideGridWarning from outside()"
    with pytest.warns(tr.InvalidValueWarning):
        assert tr.outside(math.nan, 4.438) is True


GRID = tr.Grid()
CALLS = {
    "alpha": lambda m: m.alpha(math.nan, 4.4),
    "sigma_alpha": lambda m: m.sigma_alpha(math.nan, 4.4),
    "outside": lambda m: m.outside(math.nan, 4.4),
    "hopf_q": lambda m: m.hopf_q(math.nan, 4.4, 1.0),
    "hopf_q 1": lambda m: m.hopf_q(math.nan, 4.4, 1.0, derivatives=1),
    "hopf_q 2": lambda m: m.hopf_q(math.nan, 4.4, 1.0, derivatives=2),
    "T": lambda m: m.T(math.nan, 4.4, 1.0),
    "T d": lambda m: m.T(math.nan, 4.4, 1.0, derivatives=True),
    "tau_of_T": lambda m: m.tau_of_T(math.nan, 4.4, 6000.0),
    "tau_eff": lambda m: m.tau_eff(math.nan, 4.4),
    "gradr_factor": lambda m: m.gradr_factor(math.nan, 4.4, 1.0),
    "photosphere": lambda m: m.photosphere(math.nan, 4.4, 1.0, 0.3),
    "atmosphere": lambda m: m.atmosphere(math.nan, 4.4, 1.0, power_law),
    "alpha outside": lambda m: m.alpha(9000.0, 4.4),
    "T outside": lambda m: m.T(9000.0, 4.4, 1.0),
}


@pytest.mark.parametrize("where", ["module", "Grid"])
@pytest.mark.parametrize("call", sorted(CALLS))
def test_warnings_point_at_the_callers_line(where, call):
    with warnings.catch_warnings(record=True) as record:
        warnings.simplefilter("always")
        CALLS[call](tr if where == "module" else GRID)
    # The caller is the lambda: its file and its line.
    line = CALLS[call].__code__.co_firstlineno
    assert len(record) == 1, [str(w.message) for w in record]
    assert (record[0].filename, record[0].lineno) == (HERE, line), (record[0].filename, record[0].lineno)


# --- errors ------------------------------------------------------------------

def test_a_file_that_does_not_parse_raises_data_error_with_file_line_column(tmp_path):
    with open(os.environ["TRAMPEDACH_REAL"]) as f:
        lines = f.read().split("\n")
    row = lines[9].split()
    bad = lines[9].replace(row[4], "0.4x1", 1)
    lines[9] = bad
    path = tmp_path / "bad.dat"
    path.write_text("\n".join(lines))
    with pytest.raises(ValueError) as e:
        tr.Grid(path)
    assert type(e.value) is tr.DataError and not isinstance(e.value, OSError)
    assert e.value.file == str(path) and e.value.line == 10
    assert e.value.column == bad.index("0.4x1") + 1
    assert str(e.value).startswith(f"{path}, line 10, column {e.value.column}: ")
    assert repr(tr.DataError).startswith("<class 'trampedach.DataError'")
    again = pickle.loads(pickle.dumps(e.value))
    assert (str(again), again.file, again.line, again.column) == (str(e.value), e.value.file, 10, e.value.column)


def test_a_file_that_cannot_be_read_raises_the_oserror_open_raises(tmp_path):
    missing = tmp_path / "missing.dat"
    with pytest.raises(FileNotFoundError) as e:
        tr.Grid(missing)
    assert e.value.filename == str(missing) and e.value.errno == errno.ENOENT
    assert str(e.value) == f"[Errno 2] No such file or directory: '{missing}'"
    with pytest.raises(IsADirectoryError) as e:
        tr.Grid(tmp_path)
    assert e.value.filename == str(tmp_path)
    with pytest.raises(NotADirectoryError):
        tr.Grid(os.path.join(os.environ["TRAMPEDACH_REAL"], "x.dat"))
    locked = tmp_path / "locked.dat"
    locked.write_bytes(pathlib.Path(os.environ["TRAMPEDACH_REAL"]).read_bytes())
    locked.chmod(0)
    try:
        if os.geteuid() != 0:
            with pytest.raises(PermissionError):
                tr.Grid(locked)
        else:
            # Root reads any file: the check runs in a child without the
            # capabilities that let root ignore a file's mode bits.
            setpriv = shutil.which("setpriv") or "/usr/bin/setpriv"
            code = (
                "import sys, trampedach\n"
                "try:\n    trampedach.Grid(sys.argv[1])\nexcept PermissionError as e:\n"
                "    sys.exit(0 if e.errno == 13 and e.filename == sys.argv[1] else repr(e))\n"
                "sys.exit('no PermissionError')\n"
            )
            if os.path.exists(setpriv):
                r = subprocess.run([setpriv, "--bounding-set=-dac_override,-dac_read_search", sys.executable, "-c", code, str(locked)],
                                   capture_output=True, text=True)
                assert r.returncode == 0, r.stdout + r.stderr
            elif os.environ.get("TRAMPEDACH_SKIPPED"):
                note = "python: PermissionError from an unreadable file: run as root, and no setpriv to drop root's capabilities\n"
                with open(os.environ["TRAMPEDACH_SKIPPED"], "a") as f:
                    f.write(note)
    finally:
        locked.chmod(0o600)
    with pytest.raises(OSError) as e:  # ENAMETOOLONG: an errno without a subclass of its own
        tr.Grid(tmp_path / ("x" * 300))
    assert e.value.errno == errno.ENAMETOOLONG and type(e.value) is OSError
    with pytest.raises(TypeError, match="path must be a str"):
        tr.Grid(42)


def test_exceptions_say_what_to_do_in_python():
    with pytest.raises(tr.DataError) as e:
        tr.Grid("table1").hopf_q(5772, 4.438, 0.5)
    assert "trampedach.Grid()" in str(e.value) and "Grid::" not in str(e.value)
    with pytest.raises(ValueError, match="tolerance must be a finite number > 0"):
        tr.atmosphere(5772, 4.438, 1.0, power_law, tolerance=-1.0)
    with pytest.raises(ValueError, match=r"teff \(3,\), logg \(2,\)"):
        tr.alpha([5000.0, 5500.0, 6000.0], [4.0, 4.4])
    with pytest.raises(TypeError, match="^logg must be numbers"):
        tr.alpha(5772, "4.4")


# --- the namespace, repr, equality --------------------------------------------

def test_the_namespace_is_all():
    public = sorted(n for n in dir(tr) if not n.startswith("_"))
    assert public == sorted(tr.__all__)
    star = {}
    exec("from trampedach import *", star)
    assert sorted(n for n in star if n != "__builtins__") == sorted(tr.__all__)
    for name in tr.__all__:
        o = getattr(tr, name)
        if hasattr(o, "__module__") and not isinstance(o, tuple):
            assert o.__module__ == "trampedach", name


def test_repr_evaluates_to_an_equal_grid(tmp_path):
    real = os.environ["TRAMPEDACH_REAL"]
    for g, text in [
        (tr.Grid(), "trampedach.Grid()"),
        (tr.Grid("table1", triangulation="delaunay"), "trampedach.Grid('table1', triangulation='delaunay')"),
        (tr.Grid(" TABLE1 "), "trampedach.Grid('table1')"),
        (tr.Grid(real, relation="eddington"), f"trampedach.Grid({real!r}, relation='eddington')"),
    ]:
        assert repr(g) == text
        assert eval(repr(g), {"trampedach": tr}) == g
        assert pickle.loads(pickle.dumps(g)) == g and hash(pickle.loads(pickle.dumps(g))) == hash(g)
    assert tr.Grid() != tr.Grid(triangulation="delaunay") and tr.Grid() != tr.Grid(relation="eddington")
    assert tr.Grid() != tr.Grid("table1") and tr.Grid() != "trampedach.Grid()"
    # The same bytes at another path: the same numbers, an equal grid.
    copy = tmp_path / "copy.dat"
    copy.write_bytes(pathlib.Path(real).read_bytes())
    assert tr.Grid(copy) == tr.Grid(real) and tr.Grid(copy) != tr.Grid(os.environ["TRAMPEDACH_SYNTHETIC"])
    assert len({tr.Grid(), tr.Grid(), tr.Grid("table1")}) == 2


def test_the_names_are_the_cores():
    assert tr.RELATIONS == ("grid", "grid_solar", "trampedach_solar", "eddington", "krishna_swamy", "val_c")
    assert tr.TRIANGULATIONS == ("routine", "delaunay")
    for r in tr.RELATIONS:
        assert tr.Grid(relation=r).relation == r
    for t in tr.TRIANGULATIONS:
        assert tr.Grid(triangulation=t).triangulation == t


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
    """kappa raises from its fifth call on (a table that ends): the library
    cannot get past it, and the exception is raised as itself, with where
    its last call was; the refusals retried are few."""
    calls = []

    def kappa(lnp, lnt):
        calls.append((lnp, lnt))
        if len(calls) >= 5:
            raise Opaque("no table here")
        return power_law(lnp, lnt)

    with pytest.raises(Opaque, match="no table here") as e:
        tr.atmosphere(5772, 4.438, 2 / 3, kappa)
    assert (e.value.lnP, e.value.lnT) == calls[-1]
    assert 5 <= len(calls) < 100, len(calls)


def test_one_exception_the_library_gets_past_fails_nothing():
    """One refused state (an exception at one call, a trial state or an
    iterate): the library moves on, and the atmosphere is that of a kappa
    that never refuses, to the tolerance."""
    want = tr.atmosphere(5772, 4.438, 2 / 3, power_law)
    for n in (5, 40):
        calls = []

        def once(lnp, lnt):
            calls.append((lnp, lnt))
            if len(calls) == n:
                raise Opaque("not here")
            return power_law(lnp, lnt)

        got = tr.atmosphere(5772, 4.438, 2 / 3, once)
        assert len(calls) > n
        assert abs(got.lnP - want.lnP) < 1e-7, (n, got.lnP - want.lnP)


def test_a_first_guess_kappa_refuses_is_no_failure():
    """The start moves a first guess the opacity refuses: an exception of
    kappa on that first call does not fail a point that then integrates,
    and the atmosphere is the same as with a kappa that never refuses."""
    calls = []

    def picky(lnp, lnt):
        calls.append((lnp, lnt))
        if len(calls) == 1:
            raise Opaque("not at this pressure")
        return power_law(lnp, lnt)

    want = tr.atmosphere(5772, 4.438, 2 / 3, power_law)
    got = tr.atmosphere(5772, 4.438, 2 / 3, picky)
    assert len(calls) > 1
    assert abs(got.lnP - want.lnP) < 1e-9 and abs(got.dlnP_dlnTeff - want.dlnP_dlnTeff) < 1e-8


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


def test_the_physical_window_makes_points_invalid():
    for teff, logg in [(50.0, 4.4), (2e6, 4.4), (5772.0, -4.0), (5772.0, 11.0)]:
        with warnings.catch_warnings(record=True) as record:
            warnings.simplefilter("always")
            a = tr.alpha(teff, logg)
        assert math.isnan(a) and [w.category for w in record] == [tr.InvalidValueWarning], (teff, logg)
