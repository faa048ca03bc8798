/* make bench-atm-table (mk/atmosphere.mk): what each tolerance of
 * TTAU_SET_ATMOSPHERE costs and gives, with and without partials
 * (TTAU_ATMOSPHERE, TTAU_ATMOSPHERE_P), on the problem of the comparison with
 * MESA (bench/atm_problem.h: an ideal gas of mean molecular weight 0.6 with
 * radiation, kappa = 2.5e-31 rho^(1/2) T^9, P(0) = a T(0)^4/3), for the Sun,
 * a K dwarf and a giant at tau_base = 2/3.
 *
 *   atm_table RELATION     (eddington, val_c or grid: fixed once per process)
 *
 * Prints one line per case, read by bench/atm_reference.py --table:
 *   table RELATION STAR TEFF LOGG TAUB ROUTINE TOL CALLS US LNP
 * ROUTINE is full (TTAU_ATMOSPHERE) or p (TTAU_ATMOSPHERE_P); CALLS the
 * opacity calls of one boundary; US microseconds per boundary, opacity
 * included, min of 7 runs of 10 calls. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

#include "atm_problem.h"

#define REPS 7
#define CALLS 10

/* One boundary, with partials or without: ln P and IERR. */
static trampedach_int one(int partials, double teff, double logg, double taub, double *lnp) {
    double lnt, d[5];
    trampedach_int ierr;
    if (partials)
        ttau_atmosphere_(&teff, &logg, &taub, kap, NULL, lnp, &lnt, &d[0], &d[1], &d[2], &d[3], &d[4], &ierr);
    else
        ttau_atmosphere_p_(&teff, &logg, &taub, kap, NULL, lnp, &lnt, &ierr);
    return ierr;
}

int main(int argc, char **argv) {
    if (argc != 2) {
        fprintf(stderr, "usage: atm_table eddington|val_c|grid\n");
        return 2;
    }
    const char *rel = argv[1];
    trampedach_int ierr;
    trampedach_set_relation(rel, strlen(rel), &ierr);
    if (ierr != 0) {
        fprintf(stderr, "atm_table: unknown relation %s\n", rel);
        return 2;
    }
    static const struct { const char *name; double teff, logg; } stars[3] = {
        {"Sun", 5772.0, 4.438}, {"K_dwarf", 4400.0, 4.6}, {"giant", 4800.0, 2.5}};
    static const double tols[10] = {1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 5e-9, 1e-9, 1e-10, 1e-11, 1e-12};
    static const char *routine[2] = {"p", "full"};
    double taub = 2.0 / 3.0, lnp;
    trampedach_int on = 1;
    for (int s = 0; s < 3; s++)
        for (int k = 0; k < 10; k++) {
            ttau_set_atmosphere_(&tols[k], &on, &ierr);
            if (ierr != 0) return 1;
            for (int partials = 0; partials < 2; partials++) {
                calls = 0;
                if (one(partials, stars[s].teff, stars[s].logg, taub, &lnp) < 0) {
                    char msg[TRAMPEDACH_ERRMSG_MAX + 1];
                    trampedach_errmsg(msg, sizeof msg);
                    fprintf(stderr, "atm_table: %s at (%g, %g): %s\n", routine[partials], stars[s].teff, stars[s].logg, msg);
                    return 1;
                }
                long n = calls;
                double best = 1e300, x;
                for (int r = 0; r < REPS; r++) {
                    double t0 = now_us();
                    for (int c = 0; c < CALLS; c++) one(partials, stars[s].teff, stars[s].logg, taub, &x);
                    double dt = (now_us() - t0) / CALLS;
                    if (dt < best) best = dt;
                }
                printf("table %s %s %.17g %.17g %.17g %s %.3g %ld %.2f %.17g\n", rel, stars[s].name, stars[s].teff,
                       stars[s].logg, taub, routine[partials], tols[k], n, best, lnp);
            }
        }
    double zero = 0.0;
    ttau_set_atmosphere_(&zero, &on, &ierr);
    return 0;
}
