/* make bench-instructions: one routine on one workload of bench_abi.c (200000
 * calls), for callgrind to count instructions per call: count_abi ROUTINE WORKLOAD,
 * ROUTINE alpha, hopf, t, tau, vec (the mix, two thirds outside) or none (the
 * set-up alone, subtracted), WORKLOAD a (inside the hull), b (track), d (outside). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "trampedach.h"
#define N 200000
static unsigned long long st = 0x9E3779B97F4A7C15ull;
static double uni(void) { st ^= st << 13; st ^= st >> 7; st ^= st << 17; return (st >> 11) * (1.0 / 9007199254740992.0); }
static double ta[N], ga[N], td[N], gd[N], tb[N], gb[N], tc[N], Tc[N];
volatile double sink;
int main(int argc, char **argv) {
    if (argc != 3) return 2;
    int ierr; double a, d;
    const double u0 = log10(4185.0), u1 = log10(6901.0);
    for (int i = 0, j = 0; i < N || j < N;) {
        double teff = pow(10.0, u0 + (u1 - u0) * uni()), logg = 2.2 + 2.54 * uni();
        alpha_interp_(&teff, &logg, &a, &ierr);
        if (ierr == 0 && i < N) { ta[i] = teff; ga[i++] = logg; }
        else if (ierr == 1 && j < N) { td[j] = teff; gd[j++] = logg; }
    }
    const double wp[][2] = {{5600, 4.55}, {5800, 4.30}, {5500, 3.90}, {5000, 3.50}, {4700, 2.80}, {4750, 2.40}, {5100, 3.20}, {6200, 4.20}, {6800, 4.25}};
    for (int i = 0; i < N; i++) {
        double s = (double)i / N * 8; int k = (int)s; double f = s - k;
        tb[i] = pow(10.0, log10(wp[k][0]) * (1 - f) + log10(wp[k + 1][0]) * f);
        gb[i] = wp[k][1] * (1 - f) + wp[k + 1][1] * f;
        tc[i] = pow(10.0, -5.0 + 9.0 * uni());
        t_of_tau_(&ta[i], &ga[i], &tc[i], &Tc[i], &d, &ierr);
    }
    const char *r = argv[1], *w = argv[2];
    double *T = w[0] == 'a' ? ta : w[0] == 'b' ? tb : td, *G = w[0] == 'a' ? ga : w[0] == 'b' ? gb : gd;
    double s = 0;
    if (!strcmp(r, "alpha")) for (int i = 0; i < N; i++) { alpha_interp_(&T[i], &G[i], &a, &ierr); s += a; }
    if (!strcmp(r, "hopf")) for (int i = 0; i < N; i++) { hopf_q_(&T[i], &G[i], &tc[i], &a, &d, &ierr); s += a; }
    if (!strcmp(r, "t")) for (int i = 0; i < N; i++) { t_of_tau_(&T[i], &G[i], &tc[i], &a, &d, &ierr); s += a; }
    if (!strcmp(r, "tau")) for (int i = 0; i < N; i++) { tau_of_t_(&T[i], &G[i], &Tc[i], &a, &ierr); s += a; }
    if (!strcmp(r, "vec")) { static double tm[N], gm[N], am[N]; static int im[N]; int n = 1000;
        for (int i = 0; i < N; i++) { tm[i] = i % 3 == 0 ? ta[i] : td[i]; gm[i] = i % 3 == 0 ? ga[i] : gd[i]; }
        for (int i = 0; i < N; i += n) alpha_interp_vec_(&n, &tm[i], &gm[i], &am[i], &im[i]);
        s = am[5];
    }
    sink = s;
    return 0;
}
