/* ALPHA_INTERP, HOPF_Q and TAU_OF_T through the C ABI against the numbers
 * of the routine distributed with the paper (tests/data/routine_reference.txt,
 * which says how they were made), to 1e-12: on the embedded TtauFeH0.dat with
 * no file and no environment variable, or after TTAU_INIT of a file.
 * Usage: routine_ref TABLE [FILE] */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "trampedach.h"

/* |a - b| relative to 1 or to their size, whichever is larger. */
static double diff(double a, double b) {
    double m = fabs(a) > fabs(b) ? fabs(a) : fabs(b);
    return fabs(a - b) / (m > 1.0 ? m : 1.0);
}

int main(int argc, char **argv) {
    static const double taus[6] = {1e-4, 1e-2, 0.3, 2.0 / 3.0, 3.0, 50.0};
    FILE *f = argc > 1 ? fopen(argv[1], "r") : NULL;
    if (!f) {
        printf("usage: routine_ref TABLE [FILE]\n0 passed, 1 failed\n");
        return 1;
    }
    trampedach_int ierr;
    if (argc > 2) {
        trampedach_init(argv[2], strlen(argv[2]), &ierr);
        check(ierr == 0, "TTAU_INIT of the file");
    }
    char line[1024], kind[16];
    int rows = 0, boundary_flags = 0, fold = 0;
    double worst = 0.0;
    while (fgets(line, sizeof line, f)) {
        if (line[0] == '#') continue;
        double teff, logg, alpha, v[12], tau_eff, tau_base;
        int walk, ref_ierr, qierr;
        int n = sscanf(line, "%lf %lf %15s %d %lf %d %d %lf %lf %lf %lf %lf %lf %lf %lf %lf %lf %lf %lf %lf %lf", &teff, &logg,
                       kind, &walk, &alpha, &ref_ierr, &qierr, &v[0], &v[1], &v[2], &v[3], &v[4], &v[5], &v[6], &v[7], &v[8],
                       &v[9], &v[10], &v[11], &tau_eff, &tau_base);
        if (n != 21) {
            check(0, "a row of the table reads as 21 fields");
            continue;
        }
        rows++;
        double a, q, dq, tau;
        alpha_interp_(&teff, &logg, &a, &ierr);
        worst = fmax(worst, diff(a, alpha));
        check(diff(a, alpha) <= 1e-12, "ALPHA_INTERP equals the routine's");
        /* The routine may call a node on its boundary outside (its search
         * treats a point on a boundary edge as exterior); the library keeps
         * IERR 0 there. */
        if (ierr != ref_ierr) {
            check(strcmp(kind, "node") == 0 && ref_ierr == 1 && ierr == 0, "IERR equals the routine's");
            boundary_flags++;
        }
        /* In the fold the routine's rows of q are found partly outside,
         * partly inside: q there is not compared (tests/routine.rs). */
        if (qierr != ref_ierr && strcmp(kind, "node") != 0) {
            fold++;
            continue;
        }
        for (int k = 0; k < 6; k++) {
            hopf_q_(&teff, &logg, &taus[k], &q, &dq, &ierr);
            worst = fmax(worst, fmax(diff(q, v[2 * k]), diff(dq, v[2 * k + 1])));
            check(ierr >= 0 && diff(q, v[2 * k]) <= 1e-12 && diff(dq, v[2 * k + 1]) <= 1e-12, "HOPF_Q equals the routine's");
        }
        tau_of_t_(&teff, &logg, &teff, &tau, &ierr);
        worst = fmax(worst, diff(tau, tau_eff));
        check(ierr >= 0 && diff(tau, tau_eff) <= 1e-12, "TAU_OF_T(T = Teff) equals the routine's tau_eff");
    }
    fclose(f);
    check(rows == 2139, "every row of the table was read");
    check(boundary_flags <= 12 && fold < 200, "IERR differs only at boundary nodes; q skipped only in the fold");
    fprintf(stdout, "%s: %d points, worst difference %.1e (relative above 1); IERR 0 where the routine says 1 at %d boundary nodes\n",
            argc > 2 ? argv[2] : "embedded", rows, worst, boundary_flags);
    return summary(16000);
}
