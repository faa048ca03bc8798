#!/usr/bin/env python3
"""A track file for `ttau map --track` from a CESAM2k run:

    python3 examples/cesam/make_track.py HR [LOG] > track.txt

HR is CESAM's NAME.HR file; LOG, optional, the run's TRAMPEDACH_CESAM_LOG. One line per
model: Teff (K, from log L and log R* with CESAM's constants), log g (cgs, at R*), age
(Gyr), log L/Lsun, log R/Rsun (CESAM's columns) and, with LOG, the model's logged alpha.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cesam_hr  # noqa: E402


def main(argv):
    if len(argv) not in (2, 3):
        print(__doc__.strip(), file=sys.stderr)
        return 2
    alpha = {}
    if len(argv) == 3:
        with open(argv[2]) as fh:
            for line in fh:
                w = line.split()
                if w and not line.startswith("#"):
                    alpha[int(w[0])] = float(w[4])
    print(f"# from {os.path.basename(argv[1])}" + (f" and {os.path.basename(argv[2])}" if alpha else ""))
    print("# Teff_K log_g age_Gyr logL_Lsun logR_Rsun" + (" alpha" if alpha else ""))
    for r in cesam_hr.read(argv[1]):
        row = (f"{cesam_hr.teff_lr(r):.3f} {cesam_hr.logg(r):.6f} {r['age_myr'] / 1e3:.6g} "
               f"{r['log_l']:.6f} {r['log_r']:.6f}")
        if alpha:
            a = alpha.get(r["model"])
            row += f" {a:.6f}" if a is not None else " nan"
        print(row)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
