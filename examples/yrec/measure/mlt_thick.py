"""examples/yrec/measure/mlt_thick.py FORT80: what YREC's optical-thickness
term is worth, from the envelopes yrec_mlt_thick wrote (mlt_thick.f): per
star, at log T = 4.5, 5.0 and 5.5 (in the adiabatic convection zone), the
change of log P with the term in its thick limit, d log P / d ln alpha (from
alpha x 1.01 and x 0.99), and their ratio: the change of ln alpha the term
is worth; and the largest superadiabatic excess del - del_ad with and
without it. The repeated first envelope must give the same log P."""
import math
import sys


def read(path):
    runs = {}
    for line in open(path):
        w = line.split()
        star, mass, teff, logg, thick, f, i = w[0], float(w[1]), float(w[2]), float(w[3]), int(w[4]), float(w[5]), int(w[6])
        if i == 1:
            key = (star, thick, f)
            key = key if key not in runs else key + ("again",)
            runs[key] = {"mass": mass, "teff": teff, "logg": logg, "pts": []}
        runs[key]["pts"].append([float(x) for x in w[7:]])
    return runs


def logp_at(pts, logt):
    """log P where log T = logt, linear between the envelope's points (from the surface down)."""
    for a, b in zip(pts, pts[1:]):
        if (a[1] - logt) * (b[1] - logt) <= 0 and a[1] != b[1]:
            return a[0] + (logt - a[1]) / (b[1] - a[1]) * (b[0] - a[0])
    return float("nan")


def excess(pts):
    """The largest |del - del_ad| and its log P."""
    k = max(range(len(pts)), key=lambda j: abs(pts[j][5] - pts[j][6]))
    return abs(pts[k][5] - pts[k][6]), pts[k][0]


def main(path):
    runs = read(path)
    levels = [4.5, 5.0, 5.5]
    print("star     M/Msun  Teff   log g | log T: d log P (thick - YREC), d log P/d ln alpha, equivalent d ln alpha | max(del - del_ad) YREC / thick (log P)")
    for star in dict.fromkeys(k[0] for k in runs):
        st, th, up, dn, again = (runs[(star, 0, 1.0)], runs[(star, 1, 1.0)], runs[(star, 0, 1.01)], runs[(star, 0, 0.99)],
                                 runs[(star, 0, 1.0, "again")])
        cells = []
        for lt in levels:
            ps, pt, pu, pd, pa = (logp_at(r["pts"], lt) for r in (st, th, up, dn, again))
            if math.isnan(ps):
                cells.append(f"{lt}: below the envelope's base")
                continue
            assert pa == ps, f"{star}: the repeated envelope differs"
            slope = (pu - pd) / (math.log(1.01) - math.log(0.99))
            cells.append(f"{lt}: {pt - ps:+.2e}, {slope:+.3f}, {(pt - ps) / slope:+.2e}")
        (es, eps), (et, _) = excess(st["pts"]), excess(th["pts"])
        print(f"{star:8} {st['mass']:5.2f} {st['teff']:7.1f} {st['logg']:5.2f} | " + " | ".join(cells) + f" | {es:.5f} / {et:.5f} ({eps:.2f})")


if __name__ == "__main__":
    main(sys.argv[1])
