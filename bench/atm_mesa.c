/* make bench (mk/atmosphere.mk): TTAU_ATMOSPHERE on the problem of the
 * comparison with MESA 26.4.1's atm_eval_T_tau_varying (docs/performance.md,
 * "Atmosphere"): an ideal gas of mean molecular weight 0.6 with radiation,
 * kappa = 2.5e-31 rho^(1/2) T^9 (cgs), the library's P(0) = a T(0)^4/3 on
 * (the default), Sun / K dwarf / giant, tau_base 2/3 and 100.
 *
 *   atm_mesa RELATION     (eddington or val_c: MESA's Eddington and solar_Hopf)
 *
 * Prints one line per case, read by bench/atm_reference.py:
 *   case RELATION STAR TEFF LOGG TAUB CALLS US LNP DLNP_DLNTEFF DLNP_DLNG DLNP_DLNKAP
 *   tol RELATION STAR TEFF LOGG TAUB TOL CALLS US LNP
 * US: microseconds per call with exact partials, opacity routine included,
 * min of 21 runs of 20 calls. The relation is fixed once per process. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

#include "atm_problem.h"

#define REPS 21
#define CALLS 20

/* One atmosphere: its opacity calls, the min time per call, its outputs. */
static int run(double teff, double logg, double taub, long *ncalls, double *us, double out[7]) {
    trampedach_int ierr;
    calls = 0;
    ttau_atmosphere_(&teff, &logg, &taub, kap, NULL, &out[0], &out[1], &out[2], &out[3], &out[4], &out[5], &out[6], &ierr);
    if (ierr < 0) {
        char msg[TRAMPEDACH_ERRMSG_MAX + 1];
        trampedach_errmsg(msg, sizeof msg);
        fprintf(stderr, "atm_mesa: TTAU_ATMOSPHERE at (%g, %g, %g): IERR %d: %s\n", teff, logg, taub, (int)ierr, msg);
        return 1;
    }
    *ncalls = calls;
    double best = 1e300, o[7];
    for (int r = 0; r < REPS; r++) {
        double t0 = now_us();
        for (int k = 0; k < CALLS; k++)
            ttau_atmosphere_(&teff, &logg, &taub, kap, NULL, &o[0], &o[1], &o[2], &o[3], &o[4], &o[5], &o[6], &ierr);
        double dt = (now_us() - t0) / CALLS;
        if (dt < best) best = dt;
    }
    *us = best;
    return 0;
}

int main(int argc, char **argv) {
    if (argc != 2) {
        fprintf(stderr, "usage: atm_mesa eddington|val_c\n");
        return 2;
    }
    const char *rel = argv[1];
    trampedach_int ierr;
    trampedach_set_relation(rel, strlen(rel), &ierr);
    if (ierr != 0) {
        fprintf(stderr, "atm_mesa: unknown relation %s\n", rel);
        return 2;
    }
    static const struct { const char *name; double teff, logg; } stars[3] = {
        {"Sun", 5772.0, 4.438}, {"K_dwarf", 4400.0, 4.6}, {"giant", 4800.0, 2.5}};
    static const double taubs[2] = {2.0 / 3.0, 100.0};
    long n;
    double us, out[7];
    for (int s = 0; s < 3; s++)
        for (int b = 0; b < 2; b++) {
            if (run(stars[s].teff, stars[s].logg, taubs[b], &n, &us, out)) return 1;
            printf("case %s %s %.17g %.17g %.17g %ld %.2f %.17g %.17g %.17g %.17g\n", rel, stars[s].name, stars[s].teff,
                   stars[s].logg, taubs[b], n, us, out[0], out[2], out[3], out[4]);
        }
    /* What each tolerance costs: the Sun and the giant at tau_base = 2/3. */
    static const double tols[6] = {1e-6, 1e-7, 1e-8, 0.0, 1e-10, 1e-12};
    trampedach_int on = 1;
    for (int s = 0; s < 3; s += 2)
        for (int k = 0; k < 6; k++) {
            ttau_set_atmosphere_(&tols[k], &on, &ierr);
            if (ierr != 0) return 1;
            if (run(stars[s].teff, stars[s].logg, taubs[0], &n, &us, out)) return 1;
            printf("tol %s %s %.17g %.17g %.17g %.3g %ld %.2f %.17g\n", rel, stars[s].name, stars[s].teff, stars[s].logg,
                   taubs[0], tols[k] == 0.0 ? 5e-9 : tols[k], n, us, out[0]);
        }
    double zero = 0.0;
    ttau_set_atmosphere_(&zero, &on, &ierr);
    return 0;
}
