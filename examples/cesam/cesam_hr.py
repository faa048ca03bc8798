"""Reading CESAM2k's .HR file (one record per model, written by cesam.f):

    age (Myr), nchim, Krot, lim, model number, lconv(1:lim)   (es22.15, 3i3, i4, l2...)
    log Teff, log L/Lsun, log R/Rsun, M/Msun, then per zone ...  (6es13.6, wrapped)
    one line per chemical element ...

read(path) gives a list of dicts (model, age_myr, log_teff, log_l, log_r, mass). log R is
CESAM's R* (the radius where T = Teff in its atmosphere), log L the luminosity at its base.
The log Teff column is cesam.f's teff variable: from R* after a listed model, else from the
radius of the atmosphere's base; teff_lr() gives Teff from log L and log R* with CESAM's
ctes_94 constants instead.
"""
import math
import re

# ctes_94 (CESAM's ini_ctes.f): Lsun, Rsun, Stefan's sigma = a c/4, G Msun.
LSOL, RSOL = 3.846e33, 6.9599e10
SIGMA = 7.565912199839849e-15 * 2.99792458e10 / 4
GMSOL = 1.32712438e26
TEFF_SUN = (LSOL / (4 * math.pi * RSOL**2 * SIGMA)) ** 0.25
LOGG_SUN = math.log10(GMSOL / RSOL**2)

_HEAD = re.compile(r'^\s*[-+0-9.]+E[-+]\d+\s+\d+\s+\d+\s+\d+\s+-?\d+(\s+[TF])*\s*$')


def read(path):
    recs = []
    with open(path, encoding='latin-1') as fh:
        lines = fh.read().split('\n')
    i = 0
    while i < len(lines) - 1:
        if _HEAD.match(lines[i]):
            w = lines[i].split()
            line = lines[i + 1]
            v = [float(line[13 * k:13 * k + 13]) for k in range(4)]
            recs.append({'age_myr': float(w[0]), 'model': int(w[4]), 'log_teff': v[0],
                         'log_l': v[1], 'log_r': v[2], 'mass': v[3]})
            i += 2
        else:
            i += 1
    return recs


def teff_lr(rec):
    """Teff from log L and log R* (CESAM's constants)."""
    return TEFF_SUN * 10 ** (0.25 * rec['log_l'] - 0.5 * rec['log_r'])


def logg(rec):
    """log10 g at R* (cgs)."""
    return LOGG_SUN + math.log10(rec['mass']) - 2 * rec['log_r']
