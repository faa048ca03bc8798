/* make demo without gfortran: the Fortran demo's table, from C. Mixing-length
 * alpha from the embedded TtauFeH0.dat of Trampedach et al. (2014), interpolated on
 * the triangles of the routine distributed with the paper. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "trampedach.h"

int main(void) {
    const char *names[5] = {"Sun (simulation 30)", "alpha Cen A", "alpha Cen B", "red-clump giant", "F0 dwarf (outside)"};
    const double stars[5][2] = {{5774.0, 4.438}, {5790.0, 4.30}, {5260.0, 4.54}, {4750.0, 2.50}, {7200.0, 4.30}};
    char msg[512];
    int i, j;
    printf("trampedach demo: alpha from the embedded TtauFeH0.dat (Trampedach et al. 2014)\n\n");
    printf("%24s%9s%9s%7s%7s%9s  %s\n", "star", "Teff", "log g", "alpha", "sigma", "tau_eff", "IERR");
    for (i = 0; i < 5; i++) {
        double alpha, sigma, tau_eff;
        trampedach_int ierr, ierr2;
        alpha_interp_(&stars[i][0], &stars[i][1], &alpha, &ierr);
        alpha_sigma_(&stars[i][0], &stars[i][1], &sigma, &ierr2);
        /* Where T = Teff: tau_eff + q(tau_eff) = 4/3. */
        tau_of_t_(&stars[i][0], &stars[i][1], &stars[i][0], &tau_eff, &ierr2);
        /* Fortran's A24 left-justifies text; F9.0 prints "5774.". */
        printf("%-24s%8.0f.%9.3f%7.3f%7.3f%9.4f  %d\n", names[i], stars[i][0], stars[i][1], alpha, sigma, tau_eff, (int)ierr);
        if (ierr != TRAMPEDACH_IERR_OK) {
            trampedach_errmsg(msg, sizeof msg);
            printf("    %s\n", msg);
        }
    }
    printf("\nalpha over the grid (* = outside the grid: value of the nearest boundary point, IERR = 1)\n");
    printf("%9s", "log g \\ T");
    for (j = 0; j <= 9; j++) printf("%7d", 4200 + 300 * j);
    printf("\n");
    for (i = 0; i <= 5; i++) {
        double logg = 2.2 + 0.5 * i;
        printf("%9.2f", logg);
        for (j = 0; j <= 9; j++) {
            double teff = 4200 + 300.0 * j, alpha;
            trampedach_int ierr;
            alpha_interp_(&teff, &logg, &alpha, &ierr);
            printf("%6.3f%c", alpha, ierr == TRAMPEDACH_IERR_OUTSIDE ? '*' : ' ');
        }
        printf("\n");
    }
    return 0;
}
