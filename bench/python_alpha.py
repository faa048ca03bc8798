"""make bench: the Python package's alpha on 1e6 points uniform inside the
grid's hull, per point, against ALPHA_INTERP_VEC through the C ABI and
SciPy's LinearNDInterpolator on the same points (on the Delaunay triangles
of the same simulations). Benchmark-only; `make test` never runs it."""
import pathlib
import time

import numpy as np
from scipy.interpolate import LinearNDInterpolator
from scipy.spatial import Delaunay

import trampedach

root = pathlib.Path(__file__).resolve().parent.parent
nodes = trampedach.Grid().nodes()
pts = np.column_stack([np.log10(nodes["teff"]), nodes["logg"]])
tri = Delaunay(pts)
interp = LinearNDInterpolator(tri, nodes["alpha"])

rng = np.random.default_rng(2)
n = 1_000_000
u = rng.uniform(pts[:, 0].min(), pts[:, 0].max(), 3 * n)
v = rng.uniform(pts[:, 1].min(), pts[:, 1].max(), 3 * n)
xy = np.column_stack([u, v])
xy = xy[tri.find_simplex(xy) >= 0][:n]
teff, logg = 10 ** xy[:, 0], xy[:, 1].copy()


def timed(f):
    ns = []
    for _ in range(7):
        t = time.perf_counter()
        f()
        ns.append((time.perf_counter() - t) / len(teff) * 1e9)
    return sorted(ns)


py = timed(lambda: trampedach.alpha(teff, logg))
sp = timed(lambda: interp(xy))
print(f"| Python package {trampedach.__version__} | workload | min ns | median | max |")
print("| --- | --- | ---: | ---: | ---: |")
print(f"| trampedach.alpha | 1e6 points inside the hull, one call, per point | {py[0]:6.1f} | {py[3]:6.1f} | {py[-1]:6.1f} |")
print(f"| SciPy LinearNDInterpolator | the same points, per point | {sp[0]:6.1f} | {sp[3]:6.1f} | {sp[-1]:6.1f} |")
vec = root / "target/harness/bench_alpha_vec_min_ns.txt"
if vec.exists():
    c = float(vec.read_text())
    print(f"ALPHA_INTERP_VEC (a) per point min {c:.1f} ns: the Python call is {py[0] / c:.2f}x that; SciPy {sp[0] / py[0]:.1f}x the Python call")
