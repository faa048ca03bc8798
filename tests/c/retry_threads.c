/* A failed first load loads nothing, and 8 threads racing the retry load
 * once. Usage: retry_threads GOOD_FILE (a grid file that loads).
 * The process first asks for a file that does not exist (-2, and the
 * message says a retry is possible); then 8 threads, released together,
 * each call trampedach_init with GOOD_FILE and then alpha: every init
 * gives 0, every alpha the same value, and the load count is 2. */
#include <math.h>
#include <pthread.h>
#include <string.h>
#include "trampedach.h"
#include "check.h"

#define NTHREADS 8

static const char *good;
static pthread_barrier_t start;
static trampedach_int init_ierr[NTHREADS], alpha_ierr[NTHREADS];
static double alpha[NTHREADS];

static void *retry(void *arg) {
    int k = (int)(size_t)arg;
    double teff = 5772.0, logg = 4.438;
    pthread_barrier_wait(&start);
    trampedach_init(good, strlen(good), &init_ierr[k]);
    trampedach_alpha_interp(&teff, &logg, &alpha[k], &alpha_ierr[k]);
    return NULL;
}

int main(int argc, char **argv) {
    const char *wrong = "/nonexistent/TtauFeH0.dat";
    char msg[512];
    trampedach_int ierr, loads;
    double teff = 5772.0, logg = 4.438, a = 0.0;
    pthread_t threads[NTHREADS];
    int k, all_ok = 1;
    if (argc != 2) return 2;
    good = argv[1];

    trampedach_init(wrong, strlen(wrong), &ierr);
    check(ierr == TRAMPEDACH_IERR_NO_DATA, "a missing file: -2");
    trampedach_errmsg(msg, sizeof msg);
    check(strstr(msg, "cannot read data file /nonexistent/TtauFeH0.dat") == msg
          && strstr(msg, "nothing was loaded: CALL TTAU_INIT may try again") != NULL, "its message says a retry is possible");
    trampedach_alpha_interp(&teff, &logg, &a, &ierr);
    check(ierr == TRAMPEDACH_IERR_NO_DATA && isnan(a), "alpha before the retry: -2 and NaN");
    trampedach_set_triangulation("routine", 7, &ierr);
    check(ierr == TRAMPEDACH_IERR_OK, "the triangulation may still be chosen");

    pthread_barrier_init(&start, NULL, NTHREADS);
    for (k = 0; k < NTHREADS; k++) pthread_create(&threads[k], NULL, retry, (void *)(size_t)k);
    for (k = 0; k < NTHREADS; k++) pthread_join(threads[k], NULL);
    for (k = 0; k < NTHREADS; k++)
        all_ok = all_ok && init_ierr[k] == 0 && alpha_ierr[k] == 0 && alpha[k] == alpha[0];
    check(all_ok, "8 racing retries: every init 0, every alpha 0 and the same");
    check(fabs(alpha[0] - 1.7673188674477531) < 1e-12, "alpha of the Sun");
    trampedach_load_count(&loads);
    check(loads == 2, "the failed load and one retry: 2 loads");

    trampedach_init(wrong, strlen(wrong), &ierr);
    check(ierr == TRAMPEDACH_IERR_ALREADY_LOADED, "another source after the load: -4");
    trampedach_errmsg(msg, sizeof msg);
    check(strstr(msg, "a process loads one grid, at its first use") != NULL, "its message");
    return summary(9);
}
