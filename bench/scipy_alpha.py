"""make bench: SciPy's LinearNDInterpolator on the Delaunay triangles of the same points
(log10 Teff, log g of Table 1) for alpha, vectorised, per point: what a
modeller might otherwise reach for; and, when it is installed in the venv,
the Python package's trampedach.alpha on the same points against
ALPHA_INTERP_VEC through the C ABI (ctypes, one call for all points), timed in
turns in this process. Benchmark-only; never needed by make test."""
import pathlib
import sys
import time

import numpy as np
from scipy.interpolate import LinearNDInterpolator
from scipy.spatial import Delaunay

root = pathlib.Path(__file__).resolve().parent.parent
rows = [l.split() for l in (root / "data/trampedach2014_table1.dat").read_text().splitlines() if l and not l.startswith("#")]
pts = np.array([[np.log10(float(r[2])), float(r[4])] for r in rows])
alpha = np.array([float(r[6]) for r in rows])

t0 = time.perf_counter()
tri = Delaunay(pts)
interp = LinearNDInterpolator(tri, alpha)
build = time.perf_counter() - t0

rng = np.random.default_rng(1)
n = 1_000_000
u = rng.uniform(pts[:, 0].min(), pts[:, 0].max(), 3 * n)
v = rng.uniform(pts[:, 1].min(), pts[:, 1].max(), 3 * n)
xy = np.column_stack([u, v])
xy = xy[tri.find_simplex(xy) >= 0][:n]

def one(points):
    t = time.perf_counter()
    interp(points)
    return (time.perf_counter() - t) / len(points) * 1e9

vec = sorted(one(xy) for _ in range(7))
single = sorted(one(xy[i : i + 1]) for i in range(2000))
print(f"| SciPy {sys.modules['scipy'].__version__:<6} | workload | min ns | median | max |")
print("| --- | --- | ---: | ---: | ---: |")
print(f"| | LinearNDInterpolator, (a), 1e6 points at once | {vec[0]:6.1f} | {vec[3]:6.1f} | {vec[-1]:6.1f} |")
print(f"| | LinearNDInterpolator, one point per call     | {single[0]:6.1f} | {single[len(single) // 2]:6.1f} | {single[-1]:6.1f} |")
print(f"(SciPy triangulation and interpolator built in {build * 1e3:.2f} ms)")
ours = root / "target/harness/bench_alpha_min_ns.txt"
if ours.exists():
    a = float(ours.read_text())
    print(f"ALPHA_INTERP (a) min {a:.1f} ns: SciPy is {vec[0] / a:.1f}x slower vectorised, {single[0] / a:.0f}x one point per call")

try:
    import trampedach
except ImportError:
    print("(the Python package is not installed in this venv: its row is skipped)")
    sys.exit(0)
import warnings

# Table 1's Teff are whole kelvin: a few hull points fall just outside the file's grid.
warnings.simplefilter("ignore", trampedach.OutsideGridWarning)
teff, logg = 10 ** xy[:, 0], xy[:, 1].copy()

# ALPHA_INTERP_VEC through the C ABI on the same points in one call, timed
# in turns with trampedach.alpha in this process (the same load on the machine).
import ctypes

lib_path = root / "target/release/libtrampedach.so"
vec_c = None
if lib_path.exists():
    lib = ctypes.CDLL(str(lib_path))
    n_c = ctypes.c_int32(len(teff))
    out = np.empty_like(teff)
    ierr = np.empty(len(teff), dtype=np.int32)
    dp = ctypes.POINTER(ctypes.c_double)

    def c_vec():
        t = time.perf_counter()
        lib.alpha_interp_vec_(ctypes.byref(n_c), teff.ctypes.data_as(dp), logg.ctypes.data_as(dp),
                              out.ctypes.data_as(dp), ierr.ctypes.data_as(ctypes.POINTER(ctypes.c_int32)))
        return (time.perf_counter() - t) / len(teff) * 1e9

    vec_c = []
py = []
for _ in range(7):
    if vec_c is not None:
        vec_c.append(c_vec())
    t = time.perf_counter()
    trampedach.alpha(teff, logg)
    py.append((time.perf_counter() - t) / len(teff) * 1e9)
py.sort()
print()
print(f"| Python package {trampedach.__version__} | workload | min ns | median | max |")
print("| --- | --- | ---: | ---: | ---: |")
print(f"| | trampedach.alpha, the same 1e6 points in one call, per point | {py[0]:6.1f} | {py[3]:6.1f} | {py[-1]:6.1f} |")
if vec_c is not None:
    vec_c.sort()
    c = vec_c[0]
    print(f"| | ALPHA_INTERP_VEC (ctypes), the same 1e6 points in one call, per point | {c:6.1f} | {vec_c[3]:6.1f} | {vec_c[-1]:6.1f} |")
    verdict = "within" if py[0] <= 1.5 * c else "NOT within"
    print(f"trampedach.alpha is {py[0] / c:.2f}x ALPHA_INTERP_VEC per point (minima; {verdict} the 1.5x target); "
          f"SciPy vectorised {vec[0] / py[0]:.1f}x trampedach.alpha")
else:
    print(f"({lib_path} not built: no ALPHA_INTERP_VEC row)")
