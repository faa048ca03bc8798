#!/usr/bin/env python3
"""A track file for `ttau map --track` from a YREC run:

    python3 examples/yrec/make_track.py TRACK [LOG] > track.txt

TRACK is YREC's .track file; LOG, optional, the run's TRAMPEDACH_YREC_LOG.
One line per model: Teff (K), log g (cgs), age (Gyr), log L/Lsun, log R/Rsun
(YREC's columns log_Teff, Log_g, Age_gyr, LogL_lsun, LogR_rsun) and, with
LOG, the alpha of the last envelope integrated for that model or before it.
"""
import sys


def main(argv):
    if len(argv) not in (2, 3):
        print(__doc__.strip(), file=sys.stderr)
        return 2
    alpha = []
    if len(argv) == 3:
        with open(argv[2]) as fh:
            for line in fh:
                w = line.split()
                if w and not line.startswith("#"):
                    alpha.append((int(w[0]), float(w[4])))
    cols = None
    print(f"# from {argv[1]}" + (f" and {argv[2]}" if alpha else ""))
    print("# Teff_K log_g age_Gyr logL_Lsun logR_Rsun" + (" alpha" if alpha else ""))
    k, a = 0, None
    with open(argv[1]) as fh:
        for line in fh:
            w = line.split()
            if line.startswith("#") or not w:
                continue
            if w[0] == "Step":
                cols = {name: i for i, name in enumerate(w)}
                continue
            if cols is None or len(w) < len(cols):
                continue
            model = int(w[cols["Step"]])
            while k < len(alpha) and alpha[k][0] <= model:
                a = alpha[k][1]
                k += 1
            teff = 10 ** float(w[cols["log_Teff"]])
            row = f"{teff:.3f} {float(w[cols['Log_g']]):.6f} {float(w[cols['Age_gyr']]):.6f} " \
                  f"{float(w[cols['LogL_lsun']]):.6f} {float(w[cols['LogR_rsun']]):.6f}"
            if alpha:
                row += f" {a:.6f}" if a is not None else " nan"
            print(row)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
