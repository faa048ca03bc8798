#!/usr/bin/env python3
"""Check a TRAMPEDACH_YREC_LOG file against the library.

    python3 examples/yrec/check_log.py LOG [LAST]

Every line's alpha against f * ALPHA_INTERP(Teff, log g) called here through
the library's C ABI (f from the log's header; with YREC's CMIXL, against the
first line's alpha), every line's IERR, and, with YREC's .last file, the
CMIXL it stores against the last logged alpha. The library is
TRAMPEDACH_LIB, or target/release/libtrampedach.so of this repository.
Exit status 1 if a difference exceeds 1e-6 or an IERR is not 0.
"""
import ctypes
import os
import re
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
LIB = os.environ.get("TRAMPEDACH_LIB",
                     os.path.join(HERE, "..", "..", "target", "release", "libtrampedach.so"))


def main(argv):
    if len(argv) not in (2, 3):
        print(__doc__.strip())
        return 2
    lib = ctypes.CDLL(LIB)
    d = ctypes.c_double
    f, rows = None, []
    with open(argv[1]) as fh:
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
    if not rows:
        print(f"{argv[1]}: no envelope lines")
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
    print(f"{len(rows)} envelopes, models {rows[0][0]}-{rows[-1][0]}, age {rows[0][1]:.6g}-{rows[-1][1]:.6g} Gyr")
    print(f"Teff {min(r[2] for r in rows):.1f}-{max(r[2] for r in rows):.1f} K, "
          f"log g {min(r[3] for r in rows):.4f}-{max(r[3] for r in rows):.4f}, "
          f"alpha {min(r[4] for r in rows):.6f}-{max(r[4] for r in rows):.6f}, "
          f"tau_eff {min(r[5] for r in rows):.6f}-{max(r[5] for r in rows):.6f}")
    print(f"max |alpha - {what}| = {worst:.3e}")
    print("IERR: " + ", ".join(f"{k}: {v} envelopes" for k, v in sorted(ierrs.items())))
    ok = worst <= 1e-6 and set(ierrs) == {0}
    if len(argv) == 3:
        with open(argv[2]) as fh:
            fh.readline()
            cmixl = float(fh.readline().split()[2])
        diff = abs(cmixl - rows[-1][4])
        print(f"CMIXL in {os.path.basename(argv[2])}: {cmixl:.10f}; last logged alpha "
              f"{rows[-1][4]:.10f}; difference {diff:.1e}")
        ok = ok and diff <= 1e-9
    print("ok" if ok else "NOT ok")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
