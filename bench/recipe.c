/* The routine's recipe, for make bench only: what the interpolation routine
 * distributed with the paper does per call of alpha (Renka's ACM 624 as
 * MESA-contrib's hydro_Ttau runs it), re-implemented here from the
 * algorithm's description, not from its source:
 *
 *   u = log10(Teff) (libm); a walk through the triangles from the triangle
 *   where the previous call ended (Renka's TRFIND starts from the node it
 *   is given, the hook passes the last one), by orientation tests, stepping
 *   across the first edge the point is beyond; at a boundary edge the point
 *   is outside and takes the nearest point of the boundary (INTRC0's
 *   extrapolation), found by a scan of the boundary edges; inside, the
 *   barycentric weights of the three nodes (INTRC0's linear interpolation).
 *
 * The triangles are the routine's (tests/data/routine_mesh.txt) without
 * the one that folds over in (log10 Teff, log g); nodes and alpha are read
 * from the grid file. This walks a triangle adjacency table, which is
 * cheaper per step than TRFIND's node adjacency lists, so the times it
 * gives are a lower bound of the routine's own cost: the library's ratio
 * against it is conservative.
 *
 * q(tau), T(tau) and tau(T) as the routine's users compute them at a new
 * (Teff, log g): the weights as above; the whole row of q interpolated at
 * every tabulated depth; Steffen's (1990) monotone slopes at every depth
 * (MESA's interp_pm: a knot's slope from the parabola through it and its
 * neighbours, limited; at the ends the parabola through the three end
 * points, 0 when its sign is not the end interval's, at most twice that
 * interval's slope); a binary search for the interval of log10 tau and the
 * cubic there; q held beyond the table. tau(T): Newton's method in tau
 * on tau + q = 4/3 (T/Teff)^4 from log10 tau = -0.3, where hydro_Ttau's
 * root finder starts, kept in a bracket. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "recipe.h"

#define MAXN 64
#define MAXT 128
#define MAXD 256

static int nn, nt, nb;
static double pu[MAXN], pv[MAXN], pa[MAXN];
static int tri[MAXT][3], nbr[MAXT][3]; /* nbr[t][k]: across the edge from corner k to k+1, -1 on the boundary */
static int bedge[MAXT][2];             /* boundary edges, as node pairs */
static int last = 0;                    /* where the previous walk ended: carried from call to call */
static int nd;                          /* the tabulated depths */
static double xd[MAXD], qd[MAXD][MAXN]; /* log10 tau, and q of each simulation there */

static double orient(int a, int b, double u, double v) {
    return (pu[b] - pu[a]) * (v - pv[a]) - (pv[b] - pv[a]) * (u - pu[a]);
}

/* Reads the first rows of the grid file (Teff, log g, alpha per column)
 * and the mesh file; 0 on success. */
int recipe_load(const char *grid, const char *mesh) {
    FILE *f = fopen(grid, "r");
    if (!f) return 1;
    static char line[1 << 16];
    double *rows[5] = {NULL, pu, pv, NULL, pa};
    for (int r = 0; r < 5; r++) {
        if (!fgets(line, sizeof line, f)) return fclose(f), 1;
        if (!rows[r]) continue;
        char *p = line;
        while (*p && !(*p == '-' || *p == '.' || (*p >= '0' && *p <= '9'))) p++;
        if (r == 4) p = strstr(line, "alpha") + 5;
        int k = 0;
        for (char *end; k < MAXN; p = end, k++) {
            double x = strtod(p, &end);
            if (end == p) break;
            rows[r][k] = x;
        }
        nn = k;
    }
    /* The sigma row, then a row per depth: log10 tau and the nn q values. */
    if (!fgets(line, sizeof line, f)) return fclose(f), 1;
    nd = 0;
    while (nd < MAXD && fgets(line, sizeof line, f)) {
        char *p = line, *end;
        xd[nd] = strtod(p, &end);
        if (end == p) break;
        int k = 0;
        for (p = end; k < nn; p = end, k++) {
            qd[nd][k] = strtod(p, &end);
            if (end == p) break;
        }
        if (k < nn) break;
        nd++;
    }
    fclose(f);
    for (int i = 0; i < nn; i++) pu[i] = log10(pu[i]);
    f = fopen(mesh, "r");
    if (!f) return 1;
    while (fgets(line, sizeof line, f)) {
        int a, b, c;
        if (line[0] == 'T' && sscanf(line + 1, "%d %d %d", &a, &b, &c) == 3 && nt < MAXT) {
            int t[3] = {a - 1, b - 1, c - 1};
            /* Keep the triangles upright in (log10 Teff, log g). */
            double area = orient(t[0], t[1], pu[t[2]], pv[t[2]]);
            if (area > 0) memcpy(tri[nt++], t, sizeof t);
        }
    }
    fclose(f);
    nb = 0;
    for (int t = 0; t < nt; t++)
        for (int k = 0; k < 3; k++) {
            int a = tri[t][k], b = tri[t][(k + 1) % 3];
            nbr[t][k] = -1;
            for (int s = 0; s < nt; s++)
                for (int j = 0; j < 3; j++)
                    if (tri[s][j] == b && tri[s][(j + 1) % 3] == a) nbr[t][k] = s;
            if (nbr[t][k] < 0) {
                bedge[nb][0] = a;
                bedge[nb++][1] = b;
            }
        }
    return nt > 0 ? 0 : 1;
}

/* INTRC0 outside: the weights of the nearest point of the boundary. */
static void extrapolate(double u, double v, int node[3], double w[3], int *ierr) {
    double best = INFINITY;
    for (int e = 0; e < nb; e++) {
        int a = bedge[e][0], b = bedge[e][1];
        double du = pu[b] - pu[a], dv = pv[b] - pv[a];
        double s = ((u - pu[a]) * du + (v - pv[a]) * dv) / (du * du + dv * dv);
        s = s < 0 ? 0 : s > 1 ? 1 : s;
        double x = pu[a] + s * du - u, y = pv[a] + s * dv - v, d2 = x * x + y * y;
        if (d2 < best) {
            best = d2;
            node[0] = a, node[1] = b, node[2] = b;
            w[0] = 1 - s, w[1] = s, w[2] = 0;
        }
    }
    *ierr = 1;
}

/* The nodes and weights of (Teff, log g): the walk from the last triangle. */
static void weights(double teff, double logg, int node[3], double w[3], int *ierr) {
    double u = log10(teff), v = logg;
    int t = last;
    for (int steps = 0; steps < 4 * MAXT; steps++) {
        int k = 0;
        for (; k < 3; k++)
            if (orient(tri[t][k], tri[t][(k + 1) % 3], u, v) < 0) break;
        if (k == 3) {
            last = t;
            int a = tri[t][0], b = tri[t][1], c = tri[t][2];
            double area = orient(a, b, pu[c], pv[c]);
            node[0] = a, node[1] = b, node[2] = c;
            w[0] = orient(b, c, u, v) / area, w[1] = orient(c, a, u, v) / area, w[2] = 1 - w[0] - w[1];
            *ierr = 0;
            return;
        }
        if (nbr[t][k] < 0) {
            last = t;
            extrapolate(u, v, node, w, ierr);
            return;
        }
        t = nbr[t][k];
    }
    extrapolate(u, v, node, w, ierr);
}

double recipe_alpha(double teff, double logg, int *ierr) {
    int node[3];
    double w[3];
    weights(teff, logg, node, w, ierr);
    return w[0] * pa[node[0]] + w[1] * pa[node[1]] + w[2] * pa[node[2]];
}

/* The row of q at (Teff, log g) and Steffen's slopes dq/dx at every depth. */
static void row(double teff, double logg, double *q, double *slope) {
    int node[3], ierr;
    double w[3];
    weights(teff, logg, node, w, &ierr);
    for (int k = 0; k < nd; k++) q[k] = w[0] * qd[k][node[0]] + w[1] * qd[k][node[1]] + w[2] * qd[k][node[2]];
    double h[MAXD], s[MAXD];
    for (int k = 0; k + 1 < nd; k++) h[k] = xd[k + 1] - xd[k], s[k] = (q[k + 1] - q[k]) / h[k];
    for (int k = 1; k + 1 < nd; k++) {
        double p = (s[k - 1] * h[k] + s[k] * h[k - 1]) / (h[k - 1] + h[k]);
        double sign = (s[k - 1] > 0) - (s[k - 1] < 0) + (s[k] > 0) - (s[k] < 0);
        double m = fmin(fabs(s[k - 1]), fabs(s[k]));
        slope[k] = sign * fmin(m, 0.5 * fabs(p));
    }
    /* The ends: the parabola through the three end points. */
    for (int end = 0; end < 2; end++) {
        int k = end ? nd - 1 : 0, i = end ? nd - 2 : 0, j = end ? nd - 3 : 1;
        double p = s[i] * (1 + h[i] / (h[i] + h[j])) - s[j] * h[i] / (h[i] + h[j]);
        if (p * s[i] <= 0) p = 0;
        else if (fabs(p) > 2 * fabs(s[i])) p = 2 * s[i];
        slope[k] = p;
    }
}

/* q and dq/dtau at log10 tau = x from a row and its slopes. */
static void at(const double *q, const double *slope, double tau, double *qv, double *dq) {
    double x = log10(tau);
    if (x <= xd[0] || x >= xd[nd - 1]) {
        *qv = x <= xd[0] ? q[0] : q[nd - 1];
        *dq = 0;
        return;
    }
    int lo = 0, hi = nd - 1;
    while (hi - lo > 1) {
        int mid = (lo + hi) / 2;
        if (xd[mid] <= x) lo = mid;
        else hi = mid;
    }
    double h = xd[hi] - xd[lo], t = (x - xd[lo]) / h, t2 = t * t, t3 = t2 * t;
    double dy = q[hi] - q[lo];
    *qv = q[lo] + h * slope[lo] * (t - 2 * t2 + t3) + dy * (3 * t2 - 2 * t3) + h * slope[hi] * (t3 - t2);
    double dqdx = slope[lo] * (1 - 4 * t + 3 * t2) + dy / h * (6 * t - 6 * t2) + slope[hi] * (3 * t2 - 2 * t);
    *dq = dqdx / (tau * log(10.0));
}

void recipe_hopf(double teff, double logg, double tau, double *q, double *dq) {
    double r[MAXD], sl[MAXD];
    row(teff, logg, r, sl);
    at(r, sl, tau, q, dq);
}

void recipe_t(double teff, double logg, double tau, double *t, double *dt) {
    double q, dq;
    recipe_hopf(teff, logg, tau, &q, &dq);
    *t = teff * pow(0.75 * (tau + q), 0.25);
    *dt = *t * (1 + dq) / (4 * (tau + q));
}

double recipe_tau(double teff, double logg, double t) {
    double r[MAXD], sl[MAXD], q, dq;
    row(teff, logg, r, sl);
    double target = 4.0 / 3.0 * pow(t / teff, 4), tau = pow(10.0, -0.3), lo = 0, hi = INFINITY;
    for (int it = 0; it < 200; it++) {
        at(r, sl, tau, &q, &dq);
        double f = tau + q - target;
        if (f > 0) hi = tau;
        else lo = tau;
        double next = tau - f / (1 + dq);
        if (!(next > lo && next < hi)) next = isinf(hi) ? 2 * tau + 1 : 0.5 * (lo + hi);
        if (fabs(next - tau) <= 1e-15 * tau) return next;
        tau = next;
    }
    return tau;
}
