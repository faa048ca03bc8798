/* make bench: every routine through the shared library, arguments by
 * reference, exactly as a Fortran code calls it. Runs on the grid given as
 * argv[1] (the SYNTHETIC curved grid: same size and layout as TtauFeH0.dat,
 * so the same cost; its values are not the paper's).
 *
 * Workloads, 1e6 calls each, median of 7 repetitions (min, max):
 *   (a) points uniform inside the convex hull of the grid
 *   (b) an evolution-track-like path across the grid in small steps
 *   (c) tau log-uniform in 1e-5..1e4 (HOPF_Q, T_OF_TAU; TAU_OF_T at the T of those tau)
 *   floor: an exported function of another shared library that does nothing. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "trampedach.h"

extern char **environ;
void noop_(const double *teff, const double *logg, double *alpha, int *ierr);

#define N 1000000
#define REPS 7

static double now(void) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec * 1e9 + t.tv_nsec;
}

static unsigned long long rng_state = 0x9E3779B97F4A7C15ull;
static double uniform(void) {
    rng_state ^= rng_state << 13;
    rng_state ^= rng_state >> 7;
    rng_state ^= rng_state << 17;
    return (rng_state >> 11) * (1.0 / 9007199254740992.0);
}

static int cmp(const void *a, const void *b) {
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

static double teff_a[N], logg_a[N], teff_b[N], logg_b[N], tau_c[N], t_c[N], t_b[N];
static double sink;

typedef void (*workload)(const double *teff, const double *logg, const double *x);

static void run_noop(const double *teff, const double *logg, const double *x) {
    (void)x;
    double a;
    int ierr;
    for (int i = 0; i < N; i++) {
        noop_(&teff[i], &logg[i], &a, &ierr);
        sink += a;
    }
}
static void run_alpha(const double *teff, const double *logg, const double *x) {
    (void)x;
    double a;
    int ierr;
    for (int i = 0; i < N; i++) {
        alpha_interp_(&teff[i], &logg[i], &a, &ierr);
        sink += a;
    }
}
static void run_hopf(const double *teff, const double *logg, const double *x) {
    double q, d;
    int ierr;
    for (int i = 0; i < N; i++) {
        hopf_q_(&teff[i], &logg[i], &x[i], &q, &d, &ierr);
        sink += q;
    }
}
static void run_t(const double *teff, const double *logg, const double *x) {
    double t, d;
    int ierr;
    for (int i = 0; i < N; i++) {
        t_of_tau_(&teff[i], &logg[i], &x[i], &t, &d, &ierr);
        sink += t;
    }
}
static void run_tau(const double *teff, const double *logg, const double *x) {
    double tau;
    int ierr;
    for (int i = 0; i < N; i++) {
        tau_of_t_(&teff[i], &logg[i], &x[i], &tau, &ierr);
        sink += tau;
    }
}

static double floor_ns;

static void report(const char *routine, const char *what, workload w, const double *teff, const double *logg,
                   const double *x) {
    double ns[REPS];
    w(teff, logg, x); /* warm up */
    for (int r = 0; r < REPS; r++) {
        double t0 = now();
        w(teff, logg, x);
        ns[r] = (now() - t0) / N;
    }
    qsort(ns, REPS, sizeof ns[0], cmp);
    if (floor_ns == 0) floor_ns = ns[REPS / 2];
    printf("| %-12s | %-38s | %8.1f | %6.1f | %6.1f | %6.1f |\n", routine, what, ns[REPS / 2], ns[0], ns[REPS - 1],
           ns[REPS / 2] / floor_ns);
}

static void report_vec(void) {
    enum { DEPTHS = 100, CALLS = 10000 };
    static double tau[DEPTHS], q[DEPTHS], d[DEPTHS];
    for (int k = 0; k < DEPTHS; k++) tau[k] = pow(10.0, -5.0 + 9.0 * k / (DEPTHS - 1));
    double ns[REPS];
    int n = DEPTHS, ierr;
    for (int r = 0; r < REPS; r++) {
        double t0 = now();
        for (int i = 0; i < CALLS; i++) {
            hopf_q_vec_(&teff_a[i], &logg_a[i], &n, tau, q, d, &ierr);
            sink += q[0];
        }
        ns[r] = (now() - t0) / ((double)CALLS * DEPTHS);
    }
    qsort(ns, REPS, sizeof ns[0], cmp);
    printf("| %-12s | %-38s | %8.1f | %6.1f | %6.1f | %6.1f |\n", "HOPF_Q_VEC", "(a), 100 depths per call: per depth",
           ns[REPS / 2], ns[0], ns[REPS - 1], ns[REPS / 2] / floor_ns);
}

/* Median wall time of a fresh process running cold_start ARG, and the median
 * of what it reports from main() to the first result. */
static void cold(const char *exe, const char *arg, double *process_ns, double *inproc_ns) {
    enum { RUNS = 21 };
    double wall[RUNS], inproc[RUNS];
    for (int r = 0; r < RUNS; r++) {
        char out[64] = "";
        int fd[2];
        if (pipe(fd) != 0) exit(1);
        posix_spawn_file_actions_t fa;
        posix_spawn_file_actions_init(&fa);
        posix_spawn_file_actions_adddup2(&fa, fd[1], 1);
        posix_spawn_file_actions_addclose(&fa, fd[0]);
        char *argv[] = {(char *)exe, (char *)arg, NULL};
        pid_t pid;
        double t0 = now();
        if (posix_spawn(&pid, exe, &fa, NULL, argv, environ) != 0) exit(1);
        close(fd[1]);
        int status;
        waitpid(pid, &status, 0);
        wall[r] = now() - t0;
        ssize_t got = read(fd[0], out, sizeof out - 1);
        close(fd[0]);
        posix_spawn_file_actions_destroy(&fa);
        if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
            printf("cold_start %s failed\n", arg);
            exit(1);
        }
        inproc[r] = got > 0 ? atof(out) : 0.0;
    }
    qsort(wall, RUNS, sizeof wall[0], cmp);
    qsort(inproc, RUNS, sizeof inproc[0], cmp);
    *process_ns = wall[RUNS / 2];
    *inproc_ns = inproc[RUNS / 2];
}

int main(int argc, char **argv) {
    if (argc < 3) {
        printf("usage: bench_abi GRID COLD_START_EXE\n");
        return 2;
    }
    int ierr;
    ttau_init_c(argv[1], strlen(argv[1]), &ierr);
    if (ierr != 0) {
        printf("cannot load %s\n", argv[1]);
        return 1;
    }
    /* (a) uniform inside the hull: rejection from the bounding box, by IERR. */
    for (int i = 0; i < N;) {
        double teff = pow(10.0, log10(4185.0) + (log10(6901.0) - log10(4185.0)) * uniform());
        double logg = 2.2 + (4.74 - 2.2) * uniform(), a;
        alpha_interp_(&teff, &logg, &a, &ierr);
        if (ierr == 0) {
            teff_a[i] = teff;
            logg_a[i] = logg;
            i++;
        }
    }
    /* (b) a track: a solar-like star from the main sequence up the giant
     * branch and back, in 1e6 small steps between waypoints. */
    const double wp[][2] = {{5600, 4.55}, {5800, 4.30}, {5500, 3.90}, {5000, 3.50}, {4700, 2.80}, {4750, 2.40},
                            {5100, 3.20}, {6200, 4.20}, {6800, 4.25}};
    int nwp = sizeof wp / sizeof wp[0];
    for (int i = 0; i < N; i++) {
        double s = (double)i / N * (nwp - 1);
        int k = (int)s;
        double f = s - k;
        teff_b[i] = pow(10.0, log10(wp[k][0]) * (1 - f) + log10(wp[k + 1][0]) * f);
        logg_b[i] = wp[k][1] * (1 - f) + wp[k + 1][1] * f;
    }
    /* (c) tau log-uniform, and the T of each (for TAU_OF_T). */
    for (int i = 0; i < N; i++) {
        double d;
        tau_c[i] = pow(10.0, -5.0 + 9.0 * uniform());
        t_of_tau_(&teff_a[i], &logg_a[i], &tau_c[i], &t_c[i], &d, &ierr);
        t_of_tau_(&teff_b[i], &logg_b[i], &tau_c[i], &t_b[i], &d, &ierr);
    }

    printf("| routine      | workload                               | median ns |  min   |  max   | x floor |\n");
    printf("| ------------ | -------------------------------------- | --------: | -----: | -----: | ------: |\n");
    report("(noop)", "exported no-op in a .so: the floor", run_noop, teff_a, logg_a, NULL);
    report("ALPHA_INTERP", "(a) uniform inside the hull", run_alpha, teff_a, logg_a, NULL);
    report("ALPHA_INTERP", "(b) track", run_alpha, teff_b, logg_b, NULL);
    report("HOPF_Q", "(a) + (c)", run_hopf, teff_a, logg_a, tau_c);
    report("HOPF_Q", "(b) + (c)", run_hopf, teff_b, logg_b, tau_c);
    report("T_OF_TAU", "(a) + (c)", run_t, teff_a, logg_a, tau_c);
    report("T_OF_TAU", "(b) + (c)", run_t, teff_b, logg_b, tau_c);
    report("TAU_OF_T", "(a) + T of (c)", run_tau, teff_a, logg_a, t_c);
    report("TAU_OF_T", "(b) + T of (c)", run_tau, teff_b, logg_b, t_b);
    report_vec();

    double base_p, base_i, emb_p, emb_i, file_p, file_i;
    cold(argv[2], "none", &base_p, &base_i);
    cold(argv[2], "embedded", &emb_p, &emb_i);
    cold(argv[2], argv[1], &file_p, &file_i);
    printf("\n| cold start (median of 21 fresh processes) | main() to first ALPHA_INTERP | whole process minus an empty one |\n");
    printf("| ----------------------------------------- | ---------------------------: | -------------------------------: |\n");
    printf("| embedded Table 1                          | %25.3f ms | %29.3f ms |\n", emb_i / 1e6, (emb_p - base_p) / 1e6);
    printf("| from the grid file (TTAU_INIT)            | %25.3f ms | %29.3f ms |\n", file_i / 1e6, (file_p - base_p) / 1e6);
    if (sink == 12345.678) printf(" ");
    return 0;
}
