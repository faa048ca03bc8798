#!/usr/bin/env python3
"""A track file for `ttau map --track` from a MESA run with the drop-in:

    python3 examples/mesa/make_track.py LOGS/history.data [TITLE] > track.txt

One line per model: Teff (K, MESA's `log_Teff`, the photosphere's), log g (cgs, the
drop-in's `logg_used`: the photosphere's, at which alpha was made), age (Gyr), log L/Lsun,
log R/Rsun (MESA's `log_L`, `log_R`) and alpha (the drop-in's column). A model written
twice (a run restarted from a photo appends) counts once, as its last row.
"""
import sys

NEEDED = ("model_number", "star_age", "log_Teff", "log_L", "log_R", "alpha", "logg_used")


def read(path):
    """The history's rows as dicts of floats, one per model number (the last)."""
    with open(path) as fh:
        lines = fh.read().split("\n")
    names = lines[5].split()
    missing = [n for n in NEEDED if n not in names]
    if missing:
        raise SystemExit(f"make_track.py: {path} has no column {', '.join(missing)} "
                         "(a history of a run with the drop-in's history columns)")
    rows = {}
    for line in lines[6:]:
        w = line.split()
        if len(w) >= len(names):
            r = {n: float(v) for n, v in zip(names, w)}
            rows[int(r["model_number"])] = r
    return [rows[k] for k in sorted(rows)]


def main(argv):
    if len(argv) not in (2, 3):
        print(__doc__.strip(), file=sys.stderr)
        return 2
    print(f"# MESA 26.4.1 track{': ' + argv[2] if len(argv) == 3 else ''}")
    print("# Teff_K log_g age_Gyr logL_Lsun logR_Rsun alpha")
    for r in read(argv[1]):
        print(f"{10 ** r['log_Teff']:.3f} {r['logg_used']:.6f} {r['star_age'] / 1e9:.6g} "
              f"{r['log_L']:.6f} {r['log_R']:.6f} {r['alpha']:.6f}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
