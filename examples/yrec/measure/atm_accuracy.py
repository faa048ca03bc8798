"""examples/yrec/measure/atm_accuracy.py FILE: the file yrec_atm_accuracy
wrote (atm_accuracy.f), one line per envelope of a YREC run: how far YREC's
own atmosphere's ln P at its photosphere is from the library's at TOL =
1e-13 (same EOS, opacity, T(tau), depth), and the error and opacity calls of
TTAU_ATMOSPHERE_P at each tolerance (and TTAU_ATMOSPHERE's at two):
percentiles 50, 90, 99 and 100 over the envelopes."""
import sys

TOLS = [1e-5, 1e-6, 1e-7, 3e-8, 1e-8, 5e-9, 1e-9, 1e-10, 1e-13]


def pct(xs, p):
    xs = sorted(xs)
    return xs[min(len(xs) - 1, int(round(p / 100 * (len(xs) - 1))))]


def main(path):
    rows = []
    for line in open(path):
        f = [float(line[24 * i:24 * (i + 1)]) for i in range(13)]
        n = [int(line[312 + 6 * i:318 + 6 * i]) for i in range(9)]
        fl = [float(line[366:390]), float(line[390:414])]
        nf = [int(line[414:420]), int(line[420:426])]
        rows.append((f, n, fl, nf))
    teff = [r[0][0] for r in rows]
    logg = [r[0][1] for r in rows]
    print(f"{len(rows)} envelopes, Teff {min(teff):.0f}-{max(teff):.0f} K, log g {min(logg):.3f}-{max(logg):.3f}")
    ref = [r[0][12] for r in rows]
    d = [abs(r[0][3] - x) for r, x in zip(rows, ref)]
    signed = sorted(r[0][3] - x for r, x in zip(rows, ref))
    print(f"YREC's own atmosphere: |ln P - ln P(TOL 1e-13)| 50/90/99/100 %: {pct(d, 50):.1e} {pct(d, 90):.1e} {pct(d, 99):.1e} {pct(d, 100):.1e}"
          f" (median signed {signed[len(signed) // 2]:+.1e})")
    print("TOL      | without partials: |ln P error| 50/90/99/100 %, calls median (range), failed | with partials (evaluations)")
    for k, tol in enumerate(TOLS[:-1]):
        e = [abs(r[0][4 + k] - x) for r, x in zip(rows, ref) if r[0][4 + k] != 0.0]
        c = [r[1][k] for r in rows]
        line = (f"{tol:8.0e} | {pct(e, 50):.1e} {pct(e, 90):.1e} {pct(e, 99):.1e} {pct(e, 100):.1e}, "
                f"{pct(c, 50)} ({min(c)}-{max(c)}), {len(rows) - len(e)}")
        if tol in (1e-8, 5e-9):
            j = 0 if tol == 1e-8 else 1
            ef = [abs(r[2][j] - x) for r, x in zip(rows, ref)]
            cf = [r[3][j] for r in rows]
            line += f" | {pct(ef, 50):.1e} {pct(ef, 90):.1e} {pct(ef, 99):.1e} {pct(ef, 100):.1e}, {pct(cf, 50)} ({min(cf)}-{max(cf)})"
        print(line)


if __name__ == "__main__":
    main(sys.argv[1])
