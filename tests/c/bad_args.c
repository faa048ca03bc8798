/* Bad and extreme arguments through the C ABI, from the table
 * tests/bad_args.txt (expected IERR per case), on the SYNTHETIC linear grid
 * loaded through TRAMPEDACH_DATA. Usage: bad_args tests/bad_args.txt */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "trampedach.h"

/* kappa = 0.3 cm^2/g for TTAU_ATMOSPHERE. */
static void constant_kap(const double *lnp, const double *lnt, void *kdata, double *kappa, double *dlnkap_dlnp,
                         double *dlnkap_dlnt, trampedach_int *ierr) {
    (void)lnp, (void)lnt, (void)kdata;
    *kappa = 0.3;
    *dlnkap_dlnp = *dlnkap_dlnt = 0.0;
    *ierr = 0;
}

int main(int argc, char **argv) {
    FILE *f = argc > 1 ? fopen(argv[1], "r") : NULL;
    if (!f) {
        printf("usage: bad_args TABLE\n0 passed, 1 failed\n");
        return 1;
    }
    char line[256], routine[32], arg[16], token[64];
    int expected, npass = 0, nfail = 0, lineno = 0;
    while (fgets(line, sizeof line, f)) {
        lineno++;
        if (line[0] == '#' || sscanf(line, "%31s %15s %63s %d", routine, arg, token, &expected) != 4) continue;
        double value = strtod(token, NULL);
        double in[4] = {5774.0, 4.438, strcmp(routine, "TAU_OF_T") == 0 ? 6000.0 : 0.5, 0.3};
        int k = strcmp(arg, "TEFF") == 0 ? 0 : strcmp(arg, "LOGG") == 0 ? 1 : strcmp(arg, "KAPPA") == 0 ? 3 : 2;
        in[k] = value;
        double out[7] = {12345.0, 12345.0, 12345.0, 12345.0, 12345.0, 12345.0, 12345.0};
        int nout = 1;
        trampedach_int ierr = 99;
        if (strcmp(routine, "ALPHA_INTERP") == 0) {
            alpha_interp_(&in[0], &in[1], &out[0], &ierr);
        } else if (strcmp(routine, "ALPHA_SIGMA") == 0) {
            alpha_sigma_(&in[0], &in[1], &out[0], &ierr);
        } else if (strcmp(routine, "HOPF_Q") == 0) {
            hopf_q_(&in[0], &in[1], &in[2], &out[0], &out[1], &ierr);
            nout = 2;
        } else if (strcmp(routine, "T_OF_TAU") == 0) {
            t_of_tau_(&in[0], &in[1], &in[2], &out[0], &out[1], &ierr);
            nout = 2;
        } else if (strcmp(routine, "ALPHA_INTERP_D") == 0) {
            alpha_interp_d_(&in[0], &in[1], &out[0], &out[1], &out[2], &ierr);
            nout = 3;
        } else if (strcmp(routine, "T_OF_TAU_D") == 0) {
            t_of_tau_d_(&in[0], &in[1], &in[2], &out[0], &out[1], &out[2], &out[3], &ierr);
            nout = 4;
        } else if (strcmp(routine, "TAU_OF_T") == 0) {
            tau_of_t_(&in[0], &in[1], &in[2], &out[0], &ierr);
        } else if (strcmp(routine, "HOPF_Q2") == 0) {
            hopf_q2_(&in[0], &in[1], &in[2], &out[0], &out[1], &out[2], &ierr);
            nout = 3;
        } else if (strcmp(routine, "TTAU_GRADR_FACTOR") == 0) {
            ttau_gradr_factor_(&in[0], &in[1], &in[2], &out[0], &ierr);
        } else if (strcmp(routine, "TTAU_ATMOSPHERE") == 0) {
            ttau_atmosphere_(&in[0], &in[1], &in[2], constant_kap, NULL, &out[0], &out[1], &out[2], &out[3], &out[4],
                             &out[5], &out[6], &ierr);
            nout = 7;
        } else if (strcmp(routine, "TTAU_ATMOSPHERE_P") == 0) {
            ttau_atmosphere_p_(&in[0], &in[1], &in[2], constant_kap, NULL, &out[0], &out[1], &ierr);
            nout = 2;
        } else if (strcmp(routine, "TTAU_PHOTOSPHERE") == 0) {
            ttau_photosphere_(&in[0], &in[1], &in[2], &in[3], &out[0], &out[1], &out[2], &out[3], &out[4], &out[5],
                              &out[6], &ierr);
            nout = 7;
        } else {
            printf("FAIL: line %d: unknown routine %s\n", lineno, routine);
            nfail++;
            continue;
        }
        int ok = ierr == expected;
        for (int j = 0; j < nout; j++) ok = ok && (expected < 0 ? isnan(out[j]) : isfinite(out[j]));
        if (ok) {
            npass++;
        } else {
            nfail++;
            printf("FAIL: line %d: %s %s = %s: IERR %d (expected %d), outputs %g %g\n", lineno, routine, arg, token,
                   (int)ierr, expected, out[0], nout > 1 ? out[1] : 0.0);
        }
    }
    fclose(f);
    printf("%d passed, %d failed\n", npass, nfail);
    return nfail != 0 || npass < 280;
}
