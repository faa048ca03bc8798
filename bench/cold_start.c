/* Cold start: time from main() to the first ALPHA_INTERP result, in a fresh
 * process. Usage: cold_start none|embedded|PATH  (prints nanoseconds): the
 * embedded TtauFeH0.dat, or a source by TTAU_INIT (a file, or table1). With
 * "none" it returns at once: the baseline for whole-process timings. */
#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <string.h>
#include <time.h>

#include "trampedach.h"

int main(int argc, char **argv) {
    struct timespec t0, t1;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    const char *mode = argc > 1 ? argv[1] : "embedded";
    if (strcmp(mode, "none") == 0) return 0;
    int ierr = 0;
    if (strcmp(mode, "embedded") != 0) ttau_init_c(mode, strlen(mode), &ierr);
    double teff = 5774.0, logg = 4.438, alpha;
    alpha_interp_(&teff, &logg, &alpha, &ierr);
    clock_gettime(CLOCK_MONOTONIC, &t1);
    if (ierr != 0 || !(alpha > 1.5 && alpha < 2.1)) return 1;
    printf("%.0f\n", (t1.tv_sec - t0.tv_sec) * 1e9 + (t1.tv_nsec - t0.tv_nsec));
    return 0;
}
