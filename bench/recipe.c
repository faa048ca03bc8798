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
 * against it is conservative. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "recipe.h"

#define MAXN 64
#define MAXT 128

static int nn, nt, nb;
static double pu[MAXN], pv[MAXN], pa[MAXN];
static int tri[MAXT][3], nbr[MAXT][3]; /* nbr[t][k]: across the edge from corner k to k+1, -1 on the boundary */
static int bedge[MAXT][2];             /* boundary edges, as node pairs */
static int last = 0;                    /* where the previous walk ended: carried from call to call */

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

/* INTRC0 outside: the value at the nearest point of the boundary. */
static double extrapolate(double u, double v, int *ierr) {
    double best = INFINITY, value = 0;
    for (int e = 0; e < nb; e++) {
        int a = bedge[e][0], b = bedge[e][1];
        double du = pu[b] - pu[a], dv = pv[b] - pv[a];
        double s = ((u - pu[a]) * du + (v - pv[a]) * dv) / (du * du + dv * dv);
        s = s < 0 ? 0 : s > 1 ? 1 : s;
        double x = pu[a] + s * du - u, y = pv[a] + s * dv - v, d2 = x * x + y * y;
        if (d2 < best) {
            best = d2;
            value = (1 - s) * pa[a] + s * pa[b];
        }
    }
    *ierr = 1;
    return value;
}

double recipe_alpha(double teff, double logg, int *ierr) {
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
            double wa = orient(b, c, u, v) / area, wb = orient(c, a, u, v) / area, wc = 1 - wa - wb;
            *ierr = 0;
            return wa * pa[a] + wb * pa[b] + wc * pa[c];
        }
        if (nbr[t][k] < 0) {
            last = t;
            return extrapolate(u, v, ierr);
        }
        t = nbr[t][k];
    }
    return extrapolate(u, v, ierr);
}
