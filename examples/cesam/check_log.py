#!/usr/bin/env python3
"""Check a TRAMPEDACH_CESAM_LOG file against the library, and against the run's .HR file.

    python3 examples/cesam/check_log.py LOG [HR [B_DAT]]

Every line's alpha against f * ALPHA_INTERP(Teff, log g) called here through the library's
C ABI (f from the log's header; with the namelist's alpha, against the first line's alpha),
and every line's IERR. With CESAM's .HR file: the log's models are the file's (numbers and
ages), and the largest differences of the log's Teff and log g from the model's own (from
log L and log R* of the .HR file), and of alpha from f * ALPHA_INTERP there, are printed.
With the run's final model (NAME_B.dat, unformatted), the alpha CESAM stored in it is
printed beside the last logged alpha. The library is TRAMPEDACH_LIB, or
target/release/libtrampedach.so of this repository. Exit status 1 if a logged alpha differs
from f * ALPHA_INTERP at the logged Teff and log g by more than 1e-6, an IERR is not 0, or
the models differ.
"""
import ctypes
import math
import os
import re
import struct
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import cesam_hr  # noqa: E402

LIB = os.environ.get("TRAMPEDACH_LIB",
                     os.path.join(HERE, "..", "..", "target", "release", "libtrampedach.so"))


def read_log(path):
    f, rows = None, []
    with open(path) as fh:
        for line in fh:
            if line.startswith("#"):
                m = re.match(r"# alpha = *([0-9.eE+-]+) x ALPHA_INTERP", line)
                if m:
                    f = float(m.group(1))
                continue
            w = line.split()
            if len(w) == 7:
                rows.append((int(w[0]), float(w[1]), float(w[2]), float(w[3]),
                             float(w[4]), float(w[5]), int(w[6])))
    return f, rows


def alpha_in_dat(path):
    """mod_donnees' alpha in CESAM's unformatted model file: 15 INTEGERs, mtot, alpha."""
    with open(path, "rb") as fh:
        head = fh.read(4 + 15 * 4 + 16)
    return struct.unpack("<d", head[4 + 60 + 8:4 + 60 + 16])[0]


def main(argv):
    if len(argv) not in (2, 3, 4):
        print(__doc__.strip())
        return 2
    lib = ctypes.CDLL(LIB)
    d = ctypes.c_double
    f, rows = read_log(argv[1])
    if not rows:
        print(f"{argv[1]}: no model lines")
        return 1
    worst, ierrs = 0.0, {}
    for (_, _, teff, logg, alpha, _, ierr) in rows:
        ierrs[ierr] = ierrs.get(ierr, 0) + 1
        if f is None:
            ref = rows[0][4]
        else:
            a, e = d(), ctypes.c_int()
            lib.trampedach_alpha_interp(ctypes.byref(d(teff)), ctypes.byref(d(logg)),
                                        ctypes.byref(a), ctypes.byref(e))
            ref = f * a.value
        worst = max(worst, abs(alpha - ref))
    what = f"{f} x ALPHA_INTERP(Teff, log g)" if f is not None else "the first line's alpha"
    print(f"{len(rows)} models, {rows[0][0]}-{rows[-1][0]}, age {rows[0][1]:.6g}-{rows[-1][1]:.6g} Myr")
    print(f"Teff {min(r[2] for r in rows):.1f}-{max(r[2] for r in rows):.1f} K, "
          f"log g {min(r[3] for r in rows):.4f}-{max(r[3] for r in rows):.4f}, "
          f"alpha {min(r[4] for r in rows):.6f}-{max(r[4] for r in rows):.6f}, "
          f"tau_eff {min(r[5] for r in rows):.6f}-{max(r[5] for r in rows):.6f}")
    print(f"max |alpha - {what}| = {worst:.3e}")
    print("IERR: " + ", ".join(f"{k}: {v} models" for k, v in sorted(ierrs.items())))
    spans, start, prev = [], None, None
    for r in rows:
        if r[6] != 0 and start is None:
            start = r
        if r[6] == 0 and start is not None:
            spans.append((start, prev))
            start = None
        prev = r
    if start is not None:
        spans.append((start, prev))
    for a, b in spans:
        print(f"  IERR != 0: models {a[0]}-{b[0]}, age {a[1]:.4g}-{b[1]:.4g} Myr, "
              f"Teff {min(a[2], b[2]):.0f}-{max(a[2], b[2]):.0f} K, log g {a[3]:.3f}-{b[3]:.3f}")
    ok = worst <= 1e-6 and set(ierrs) == {0}
    if len(argv) >= 3:
        hr = {r["model"]: r for r in cesam_hr.read(argv[2])}
        same = sorted(hr) == [r[0] for r in rows] and all(
            abs(hr[r[0]]["age_myr"] - r[1]) <= 1e-8 * max(1.0, r[1]) for r in rows)
        dlt = max(abs(math.log10(r[2] / cesam_hr.teff_lr(hr[r[0]]))) for r in rows if r[0] in hr)
        dlg = max(abs(r[3] - cesam_hr.logg(hr[r[0]])) for r in rows if r[0] in hr)
        print(f"{os.path.basename(argv[2])}: {len(hr)} models, "
              f"{'the same numbers and ages' if same else 'NOT the same models'}; the log's Teff and "
              f"log g against the models' (log L, log R*): max |d log Teff| = {dlt:.1e}, "
              f"max |d log g| = {dlg:.1e}")
        if f is not None:
            dev = []
            for r in rows:
                m = hr.get(r[0])
                if m is None:
                    continue
                a, e = d(), ctypes.c_int()
                lib.trampedach_alpha_interp(ctypes.byref(d(cesam_hr.teff_lr(m))),
                                            ctypes.byref(d(cesam_hr.logg(m))), ctypes.byref(a),
                                            ctypes.byref(e))
                dev.append((abs(r[4] - f * a.value), r[0], r[1]))
            w = max(dev)
            late = [x[0] for x in dev if x[2] >= 100]
            print(f"alpha against {f} x ALPHA_INTERP at the models' own Teff and log g: max "
                  f"{w[0]:.1e} (model {w[1]}, {w[2]:.4g} Myr)"
                  + (f"; {max(late):.1e} from 100 Myr on" if late else ""))
        ok = ok and same
    if len(argv) == 4:
        a = alpha_in_dat(argv[3])
        print(f"alpha in {os.path.basename(argv[3])}: {a:.10f}; last logged alpha "
              f"{rows[-1][4]:.10f}; difference {abs(a - rows[-1][4]):.1e}")
    print("ok" if ok else "NOT ok")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
