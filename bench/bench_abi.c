/* make bench: every routine through the shared library, arguments by
 * reference, exactly as a Fortran code calls it, on the grid file GRID
 * (make bench: the real data/TtauFeH0.dat; `depths` mode: a SYNTHETIC grid
 * on a non-uniform depth grid, another layout).
 *
 *   bench_abi all GRID MESH COLD_START_EXE   every table (MESH: the routine's
 *                                           triangles, tests/data/routine_mesh.txt)
 *   bench_abi quick GRID MESH                alpha and q rows only
 *   bench_abi depths GRID                    the q(tau) rows only (another depth grid)
 *   BENCH_BASELINE=path/libtrampedach.so     also before/after against that build
 *
 * Workloads, 1e6 calls each, 7 repetitions: min, median, max ns per call.
 *   (a) points uniform inside the convex hull of the grid
 *   (b) an evolution-track-like path across the grid in small steps
 *   (c) tau log-uniform in 1e-5..1e4 (TAU_OF_T: at the T of those tau)
 *   (d) outside the hull, inside its bounding box; (e) far away
 *   mix: (a) and (d) in turn, two thirds outside (ALPHA_INTERP_VEC)
 *   chain: each call's input depends on the previous result, as in a Newton
 *   iteration, so calls cannot overlap in the processor
 *   floor: an exported function of another shared library that does nothing,
 *   timed again before every row; every row is printed as a multiple of the
 *   least of those times, with its target where one is set.
 *   routine's recipe: bench/recipe.c, the routine's walk and interpolation.
 * The grid is loaded once per process, hence one process per depth grid. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <dlfcn.h>
#include <pthread.h>
#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "recipe.h"
#include "trampedach.h"

extern char **environ;
void noop_(const double *teff, const double *logg, double *alpha, int *ierr);

/* The routines timed, called through pointers (the library linked, or
 * with BENCH_BASELINE=path an older build of it, dlopen'ed beside it, for
 * the before/after table): the same indirect call for every row, the
 * floor included. */
typedef void (*alpha_fn)(const double *, const double *, double *, int *);
typedef void (*vec_fn)(const int *, const double *, const double *, double *, int *);
typedef void (*depth_fn)(const double *, const double *, const double *, double *, double *, int *);
typedef void (*tau_fn)(const double *, const double *, const double *, double *, int *);
struct api {
    alpha_fn noop, alpha;
    vec_fn alpha_vec;
    depth_fn hopf, t_of_tau;
    tau_fn tau_of_t;
};
static struct api lib = {noop_, alpha_interp_, alpha_interp_vec_, hopf_q_, t_of_tau_, tau_of_t_};
static struct api cur; /* what the workloads call */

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

static double teff_m[N], logg_m[N], teff_a[N], logg_a[N], teff_b[N], logg_b[N], teff_d[N], logg_d[N], teff_e[N], logg_e[N];
static double tau_c[N], t_c[N], t_b[N];
static volatile double sink;

/* ---- the workloads: one loop each, sink keeps every result alive ---- */

typedef void (*workload)(const double *teff, const double *logg, const double *x);

static void run_noop(const double *teff, const double *logg, const double *x) {
    (void)x;
    double a, s = 0;
    int ierr;
    for (int i = 0; i < N; i++) {
        cur.noop(&teff[i], &logg[i], &a, &ierr);
        s += a;
    }
    sink = s;
}
static void run_alpha(const double *teff, const double *logg, const double *x) {
    (void)x;
    double a, s = 0;
    int ierr;
    for (int i = 0; i < N; i++) {
        cur.alpha(&teff[i], &logg[i], &a, &ierr);
        s += a;
    }
    sink = s;
}
static void chain_alpha(const double *teff, const double *logg, const double *x) {
    (void)x;
    double a = 0;
    int ierr;
    for (int i = 0; i < N; i++) {
        double t = teff[i] + 1e-300 * a; /* depends on the last result, changes nothing */
        cur.alpha(&t, &logg[i], &a, &ierr);
    }
    sink = a;
}
static void run_alpha_vec(const double *teff, const double *logg, const double *x) {
    (void)x;
    enum { BATCH = 1000 };
    static double a[BATCH];
    static int ierr[BATCH];
    int n = BATCH;
    double s = 0;
    for (int i = 0; i < N; i += BATCH) {
        cur.alpha_vec(&n, &teff[i], &logg[i], a, ierr);
        s += a[0];
    }
    sink = s;
}
static void run_hopf(const double *teff, const double *logg, const double *x) {
    double q, d, s = 0;
    int ierr;
    for (int i = 0; i < N; i++) {
        cur.hopf(&teff[i], &logg[i], &x[i], &q, &d, &ierr);
        s += q;
    }
    sink = s;
}
static void chain_hopf(const double *teff, const double *logg, const double *x) {
    double q = 0, d;
    int ierr;
    for (int i = 0; i < N; i++) {
        double tau = x[i] + 1e-300 * q;
        cur.hopf(&teff[i], &logg[i], &tau, &q, &d, &ierr);
    }
    sink = q;
}
static void run_t(const double *teff, const double *logg, const double *x) {
    double t, d, s = 0;
    int ierr;
    for (int i = 0; i < N; i++) {
        cur.t_of_tau(&teff[i], &logg[i], &x[i], &t, &d, &ierr);
        s += t;
    }
    sink = s;
}
static void chain_t(const double *teff, const double *logg, const double *x) {
    double t = 0, d;
    int ierr;
    for (int i = 0; i < N; i++) {
        double tau = x[i] + 1e-300 * t;
        cur.t_of_tau(&teff[i], &logg[i], &tau, &t, &d, &ierr);
    }
    sink = t;
}
static void run_tau(const double *teff, const double *logg, const double *x) {
    double tau, s = 0;
    int ierr;
    for (int i = 0; i < N; i++) {
        cur.tau_of_t(&teff[i], &logg[i], &x[i], &tau, &ierr);
        s += tau;
    }
    sink = s;
}
static void chain_tau(const double *teff, const double *logg, const double *x) {
    double tau = 0;
    int ierr;
    for (int i = 0; i < N; i++) {
        double t = x[i] + 1e-300 * tau;
        cur.tau_of_t(&teff[i], &logg[i], &t, &tau, &ierr);
    }
    sink = tau;
}

static void run_photosphere(const double *teff, const double *logg, const double *x) {
    double lnp, lnt, d[5], s = 0;
    const double kappa = 0.3;
    int ierr;
    for (int i = 0; i < N; i++) {
        ttau_photosphere_(&teff[i], &logg[i], &x[i], &kappa, &lnp, &lnt, &d[0], &d[1], &d[2], &d[3], &d[4], &ierr);
        s += lnp;
    }
    sink = s;
}

/* ---- timing ---- */

/* Every row is kept and printed at the end, as a multiple of the floor:
 * the least time of the no-op over the whole run (it is measured again
 * before every row, so that a quiet moment anywhere in the run counts). */
#define MAXROWS 64
struct result {
    const char *routine;
    char what[64];
    double ns[REPS];
    int recipe; /* the row of the routine's recipe on the same points, timed in turn with this one; -1: none */
};
static struct result results[MAXROWS];
static int nresults;
static double floor_min = INFINITY;

static void time_workload(workload w, const double *teff, const double *logg, const double *x, double *ns) {
    w(teff, logg, x); /* warm up */
    for (int r = 0; r < REPS; r++) {
        double t0 = now();
        w(teff, logg, x);
        ns[r] = (now() - t0) / N;
    }
    qsort(ns, REPS, sizeof ns[0], cmp);
}

static void measure_floor(void) {
    double ns[REPS];
    time_workload(run_noop, teff_a, logg_a, NULL, ns);
    if (ns[0] < floor_min) floor_min = ns[0];
}

static int keep(const char *routine, const char *what, const double *ns) {
    int k = nresults < MAXROWS - 1 ? nresults++ : nresults;
    struct result *r = &results[k];
    r->routine = routine;
    snprintf(r->what, sizeof r->what, "%s", what);
    memcpy(r->ns, ns, sizeof r->ns);
    r->recipe = -1;
    return k;
}

static double report(const char *routine, const char *what, workload w, const double *teff, const double *logg,
                     const double *x) {
    double ns[REPS];
    measure_floor();
    time_workload(w, teff, logg, x, ns);
    keep(routine, what, ns);
    return ns[0];
}

/* A row of the library and the routine's recipe on the same points, their
 * runs in turn (so that both see the machine at the same moments): two
 * rows, the library's pointing at the recipe's. Returns the library's min. */
static double report_with_recipe(const char *routine, const char *what, workload w, workload recipe, int recipe_calls,
                                 const double *teff, const double *logg, const double *x) {
    double ns[2][REPS];
    workload which[2] = {w, recipe};
    measure_floor();
    for (int k = 0; k < 2; k++) which[k](teff, logg, x);
    for (int r = 0; r < REPS; r++)
        for (int k = 0; k < 2; k++) {
            double t0 = now();
            which[k](teff, logg, x);
            ns[k][r] = (now() - t0) / (k == 0 ? N : recipe_calls);
        }
    for (int k = 0; k < 2; k++) qsort(ns[k], REPS, sizeof ns[k][0], cmp);
    int lib_row = keep(routine, what, ns[0]);
    char recipe_what[64];
    snprintf(recipe_what, sizeof recipe_what, "  the routine's recipe, same points");
    results[lib_row].recipe = keep("", recipe_what, ns[1]);
    return ns[0][0];
}

static void print_results(void) {
    printf("| routine           | workload                                       |  min   | median |  max   | x floor | x recipe |\n");
    printf("| ----------------- | ---------------------------------------------- | -----: | -----: | -----: | ------: | -------: |\n");
    for (int k = 0; k < nresults; k++) {
        const struct result *r = &results[k];
        char recipe[16] = "";
        if (r->recipe >= 0) snprintf(recipe, sizeof recipe, "%8.2f", r->ns[0] / results[r->recipe].ns[0]);
        printf("| %-17s | %-46s | %6.1f | %6.1f | %6.1f | %7.2f | %8s |\n", r->routine, r->what, r->ns[0],
               r->ns[REPS / 2], r->ns[REPS - 1], r->ns[0] / floor_min, recipe);
    }
    printf("\nx floor: the minimum over the floor, the least of %d runs of the no-op over this run (%.2f ns).\n"
           "x recipe: over the routine's recipe (bench/recipe.c) on the same points, their runs in turn.\n",
           REPS * (nresults + 1), floor_min);
    nresults = 0;
}

/* The minimum of a workload's runs, in ns per call, into a file for the Python benches. */
static void write_min(const char *path, workload w, const double *teff, const double *logg) {
    double ns[REPS];
    time_workload(w, teff, logg, NULL, ns);
    FILE *f = fopen(path, "w");
    if (f) {
        fprintf(f, "%.3f\n", ns[0]);
        fclose(f);
    }
}

/* Two threads at once, each its own 1e6 calls: ns per call per thread. */
struct job {
    workload w;
    const double *teff, *logg, *x;
};
static void *thread_main(void *p) {
    struct job *j = p;
    j->w(j->teff, j->logg, j->x);
    return NULL;
}
static void report_threads(const char *routine, const char *what, workload w, const double *teff,
                           const double *logg, const double *x) {
    double ns[REPS];
    struct job jobs[2] = {{w, teff, logg, x}, {w, teff, logg, x}};
    w(teff, logg, x);
    for (int r = 0; r < REPS; r++) {
        pthread_t th[2];
        double t0 = now();
        for (int k = 0; k < 2; k++) pthread_create(&th[k], NULL, thread_main, &jobs[k]);
        for (int k = 0; k < 2; k++) pthread_join(th[k], NULL);
        ns[r] = (now() - t0) / N;
    }
    qsort(ns, REPS, sizeof ns[0], cmp);
    keep(routine, what, ns);
}

static void report_hopf_vec(void) {
    enum { DEPTHS = 100, CALLS = 10000 };
    static double tau[DEPTHS], q[DEPTHS], d[DEPTHS];
    for (int k = 0; k < DEPTHS; k++) tau[k] = pow(10.0, -5.0 + 9.0 * k / (DEPTHS - 1));
    double ns[REPS];
    int n = DEPTHS, ierr;
    for (int r = 0; r < REPS; r++) {
        double t0 = now();
        for (int i = 0; i < CALLS; i++) {
            hopf_q_vec_(&teff_a[i], &logg_a[i], &n, tau, q, d, &ierr);
            sink = q[0];
        }
        ns[r] = (now() - t0) / ((double)CALLS * DEPTHS);
    }
    qsort(ns, REPS, sizeof ns[0], cmp);
    keep("HOPF_Q_VEC", "(a), 100 depths per call: per depth", ns);
}

/* ---- the atmosphere, with the toy opacity of tests/README.md ---- */

struct toy {
    double factor; /* kappa multiplied by this (finite-difference partials) */
    long calls;
};

static void toy_kap(const double *lnp, const double *lnt, void *kdata, double *kappa, double *dlnkap_dlnp,
                    double *dlnkap_dlnt, int *ierr) {
    struct toy *k = kdata;
    const double k_b = 1.380649e-16, m_u = 1.66053906660e-24, mu = 1.3, x = 0.7, z = 0.02;
    double p = exp(*lnp), t = exp(*lnt);
    double rho = p * mu * m_u / (k_b * t);
    double t3 = t * t * t;
    double h_minus = 2.5e-31 * (z / 0.02) * sqrt(rho) * t3 * t3 * t3;
    double ion = 1.0 / (1.0 + exp((1e4 - t) / 800.0));
    double es = 0.2 * (1.0 + x) * ion;
    double kap = h_minus + es + 1e-4;
    *kappa = k->factor * kap;
    *dlnkap_dlnp = 0.5 * h_minus / kap;
    *dlnkap_dlnt = (8.5 * h_minus + es * (1.0 - ion) * t / 800.0) / kap;
    *ierr = 0;
    k->calls++;
}

/* ln P at tau_base without partials: TTAU_ATMOSPHERE_PROFILE at one depth. */
static double lnp_only(double teff, double logg, double tau_base, struct toy *k) {
    int n = 1, ierr;
    double lnp, lnt;
    ttau_atmosphere_profile_(&teff, &logg, &n, &tau_base, toy_kap, k, &lnp, &lnt, &ierr);
    return lnp;
}

static void report_atmosphere(const char *star, double teff, double logg) {
    enum { CALLS = 2000 };
    const double tau_base = 2.0 / 3.0;
    double lnp, lnt, d[5];
    int ierr;
    struct toy k = {1.0, 0};
    ttau_atmosphere_(&teff, &logg, &tau_base, toy_kap, &k, &lnp, &lnt, &d[0], &d[1], &d[2], &d[3], &d[4], &ierr);
    if (ierr < 0) {
        printf("TTAU_ATMOSPHERE failed at %s: IERR %d\n", star, ierr);
        exit(1);
    }
    long evals = k.calls;
    /* The callback alone, at the same number of calls and similar arguments. */
    double cb[REPS], full[REPS], fd[REPS];
    for (int r = 0; r < REPS; r++) {
        double kk, a, b, t0 = now();
        for (int i = 0; i < CALLS; i++)
            for (long e = 0; e < evals; e++) {
                double lp = 9.0 + 1e-3 * e, lt = 8.6 + 1e-4 * e;
                toy_kap(&lp, &lt, &k, &kk, &a, &b, &ierr);
                sink = kk;
            }
        cb[r] = (now() - t0) / CALLS;
        t0 = now();
        for (int i = 0; i < CALLS; i++) {
            ttau_atmosphere_(&teff, &logg, &tau_base, toy_kap, &k, &lnp, &lnt, &d[0], &d[1], &d[2], &d[3], &d[4],
                             &ierr);
            sink = lnp;
        }
        full[r] = (now() - t0) / CALLS;
        /* Finite-difference partials in ln Teff, ln g and ln kappa: one
         * integration plus two per parameter, without sensitivity equations. */
        t0 = now();
        for (int i = 0; i < CALLS / 10; i++) {
            const double h = 1e-4;
            double s = lnp_only(teff, logg, tau_base, &k);
            s += lnp_only(teff * exp(h), logg, tau_base, &k) - lnp_only(teff * exp(-h), logg, tau_base, &k);
            s += lnp_only(teff, logg + h / log(10.0), tau_base, &k) - lnp_only(teff, logg - h / log(10.0), tau_base, &k);
            k.factor = exp(h);
            s += lnp_only(teff, logg, tau_base, &k);
            k.factor = exp(-h);
            s -= lnp_only(teff, logg, tau_base, &k);
            k.factor = 1.0;
            sink = s;
        }
        fd[r] = (now() - t0) / (CALLS / 10);
    }
    qsort(cb, REPS, sizeof cb[0], cmp);
    qsort(full, REPS, sizeof full[0], cmp);
    qsort(fd, REPS, sizeof fd[0], cmp);
    k.calls = 0;
    lnp_only(teff, logg, tau_base, &k);
    long evals_fd = 7 * k.calls;
    printf("| %-28s | %5ld | %8.2f | %8.2f | %8.2f | %5ld | %8.2f | %8.2f |\n", star, evals, full[0] / 1e3,
           cb[0] / 1e3, (full[0] - cb[0]) / 1e3, evals_fd, fd[0] / 1e3, (double)exp(lnp));
}

/* ---- cold start: a fresh process per run ---- */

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
    *process_ns = wall[0];
    *inproc_ns = inproc[0];
}

/* ---- the points ---- */

static void make_points(void) {
    int ierr;
    const double u0 = log10(4185.0), u1 = log10(6901.0);
    /* (a) inside and (d) outside the hull, from the bounding box, by IERR. */
    for (int i = 0, j = 0; i < N || j < N;) {
        double teff = pow(10.0, u0 + (u1 - u0) * uniform());
        double logg = 2.2 + (4.74 - 2.2) * uniform(), a;
        alpha_interp_(&teff, &logg, &a, &ierr);
        if (ierr == 0 && i < N) {
            teff_a[i] = teff;
            logg_a[i++] = logg;
        } else if (ierr == 1 && j < N) {
            teff_d[j] = teff;
            logg_d[j++] = logg;
        }
    }
    /* mix: one point of (a) and two of (d) in turn (two thirds outside). */
    for (int i = 0; i < N; i++) {
        teff_m[i] = i % 3 == 0 ? teff_a[i] : teff_d[i];
        logg_m[i] = i % 3 == 0 ? logg_a[i] : logg_d[i];
    }
    /* (e) far away: Teff 2000-50000 K, log g -1..8, outside the box. */
    for (int i = 0; i < N;) {
        double teff = pow(10.0, log10(2000.0) + (log10(50000.0) - log10(2000.0)) * uniform());
        double logg = -1.0 + 9.0 * uniform();
        if (teff < 4185.0 || teff > 6901.0 || logg < 2.2 || logg > 4.74) {
            teff_e[i] = teff;
            logg_e[i++] = logg;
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
}

/* ---- the routine's recipe (bench/recipe.c) ---- */

static void run_recipe(const double *teff, const double *logg, const double *x) {
    (void)x;
    double s = 0;
    int ierr;
    for (int i = 0; i < N; i++) s += recipe_alpha(teff[i], logg[i], &ierr);
    sink = s;
}

/* The recipe of q interpolates the whole row at every call: RECIPE_Q_CALLS
 * calls (the first points of the workload), not N, keep its rows short. */
#define RECIPE_Q_CALLS (N / 16)
static void run_recipe_hopf(const double *teff, const double *logg, const double *x) {
    double q, d, s = 0;
    for (int i = 0; i < RECIPE_Q_CALLS; i++) {
        recipe_hopf(teff[i], logg[i], x[i], &q, &d);
        s += q;
    }
    sink = s;
}
static void run_recipe_t(const double *teff, const double *logg, const double *x) {
    double t, d, s = 0;
    for (int i = 0; i < RECIPE_Q_CALLS; i++) {
        recipe_t(teff[i], logg[i], x[i], &t, &d);
        s += t;
    }
    sink = s;
}
static void run_recipe_tau(const double *teff, const double *logg, const double *x) {
    double s = 0;
    for (int i = 0; i < RECIPE_Q_CALLS; i++) s += recipe_tau(teff[i], logg[i], x[i]);
    sink = s;
}

/* The recipe against the library, inside the triangles (points of (a) and
 * (b)): the largest differences in alpha, q (relative), dq/dtau (relative
 * above 1e-3) and tau (relative), printed: the recipe computes the same
 * numbers, so its times are of the same work. */
static void recipe_agreement_print(void) {
    double worst[4] = {0, 0, 0, 0};
    const double *sets[2][4] = {{teff_a, logg_a, tau_c, t_c}, {teff_b, logg_b, tau_c, t_b}};
    for (int k = 0; k < 2; k++)
        for (int i = 0; i < N; i += 97) {
            int e1, e2;
            double teff = sets[k][0][i], logg = sets[k][1][i], tau = sets[k][2][i], t = sets[k][3][i];
            double a, q, d, rq, rd, tt;
            alpha_interp_(&teff, &logg, &a, &e1);
            double ra = recipe_alpha(teff, logg, &e2);
            hopf_q_(&teff, &logg, &tau, &q, &d, &e1);
            recipe_hopf(teff, logg, tau, &rq, &rd);
            tau_of_t_(&teff, &logg, &t, &tt, &e1);
            double rt = recipe_tau(teff, logg, t);
            double dd = fabs(d) > 1e-3 ? fabs(rd - d) / fabs(d) : fabs(rd - d);
            double diff[4] = {fabs(a - ra), fabs(rq - q) / fabs(q), dd, fabs(rt - tt) / tt};
            for (int j = 0; j < 4; j++)
                if (diff[j] > worst[j]) worst[j] = diff[j];
        }
    printf("\nThe routine's recipe (bench/recipe.c) against the library inside the grid: alpha to %.1e, q to %.1e,\n"
           "dq/dtau to %.1e, tau(T) to %.1e (relative).\n", worst[0], worst[1], worst[2], worst[3]);
}

/* ---- before and after: an older build of the library in the same process ---- */

static int load_baseline(const char *path, const char *grid, struct api *old) {
    void *h = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!h) {
        printf("BENCH_BASELINE: cannot load %s: %s\n", path, dlerror());
        return 1;
    }
    *old = (struct api){noop_, (alpha_fn)dlsym(h, "alpha_interp_"), (vec_fn)dlsym(h, "alpha_interp_vec_"),
                        (depth_fn)dlsym(h, "hopf_q_"), (depth_fn)dlsym(h, "t_of_tau_"), (tau_fn)dlsym(h, "tau_of_t_")};
    void (*init)(const char *, size_t, int *) = (void (*)(const char *, size_t, int *))dlsym(h, "ttau_init_c");
    int ierr = 1;
    if (init) init(grid, strlen(grid), &ierr);
    if (ierr != 0 || !old->alpha || !old->alpha_vec || !old->hopf || !old->t_of_tau || !old->tau_of_t) {
        printf("BENCH_BASELINE: %s lacks a routine or cannot load %s\n", path, grid);
        return 1;
    }
    return 0;
}

static int regressions; /* rows of the before/after table more than 15 % slower after */

/* One workload, the two libraries in turn, run by run: min ns of each. */
static void compare_row(const struct api *old, const char *routine, const char *what, workload w,
                        const double *teff, const double *logg, const double *x) {
    double ns[2][REPS];
    const struct api *which[2] = {old, &lib};
    for (int k = 0; k < 2; k++) {
        cur = *which[k];
        w(teff, logg, x);
    }
    for (int r = 0; r < REPS; r++)
        for (int k = 0; k < 2; k++) {
            cur = *which[k];
            double t0 = now();
            w(teff, logg, x);
            ns[k][r] = (now() - t0) / N;
        }
    cur = lib;
    for (int k = 0; k < 2; k++) qsort(ns[k], REPS, sizeof ns[k][0], cmp);
    /* More than 15 % slower than the baseline (the previous release) is a bug. */
    int slower = ns[1][0] > 1.15 * ns[0][0];
    regressions += slower;
    printf("| %-12s | %-34s | %7.1f | %7.1f | %6.2f | %7.2f | %7.2f | %s |\n", routine, what, ns[0][0], ns[1][0],
           ns[0][0] / ns[1][0], ns[0][0] / floor_min, ns[1][0] / floor_min, slower ? "REGRESSION" : "");
}

static void compare(const char *path, const char *grid) {
    struct api old;
    if (load_baseline(path, grid, &old)) return;
    printf("\nBefore and after: BENCH_BASELINE=%s against the library linked, alternating run by run in this\n"
           "process (min of %d runs each; the floor as above):\n\n", path, REPS);
    printf("| routine      | workload                           |  before |   after | before/after | before/floor | after/floor | |\n");
    printf("| ------------ | ---------------------------------- | ------: | ------: | -----: | ------: | ------: | --- |\n");
    compare_row(&old, "ALPHA_INTERP", "(a) uniform inside the hull", run_alpha, teff_a, logg_a, NULL);
    compare_row(&old, "ALPHA_INTERP", "(b) track", run_alpha, teff_b, logg_b, NULL);
    compare_row(&old, "ALPHA_INTERP", "(d) outside the hull, inside its box", run_alpha, teff_d, logg_d, NULL);
    compare_row(&old, "ALPHA_INTERP", "(e) far outside", run_alpha, teff_e, logg_e, NULL);
    compare_row(&old, "ALPHA_..._VEC", "mix, 2/3 outside: per point", run_alpha_vec, teff_m, logg_m, NULL);
    compare_row(&old, "HOPF_Q", "(a) + (c)", run_hopf, teff_a, logg_a, tau_c);
    compare_row(&old, "HOPF_Q", "(b) + (c)", run_hopf, teff_b, logg_b, tau_c);
    compare_row(&old, "T_OF_TAU", "(a) + (c)", run_t, teff_a, logg_a, tau_c);
    compare_row(&old, "TAU_OF_T", "(a) + T of (c)", run_tau, teff_a, logg_a, t_c);
    compare_row(&old, "TAU_OF_T", "(b) + T of (c)", run_tau, teff_b, logg_b, t_b);
    if (regressions)
        printf("\n%d row(s) more than 15 %% slower than BENCH_BASELINE: a regression, if that build is the previous release.\n",
               regressions);
}

/* ---- the tables ---- */

static int with_recipe; /* the routine's recipe is loaded (not in `depths` mode) */

/* A library row, with its recipe's beside it when there is one. */
static void row(const char *routine, const char *what, workload w, workload recipe, const double *teff,
                const double *logg, const double *x) {
    if (with_recipe && recipe) report_with_recipe(routine, what, w, recipe, RECIPE_Q_CALLS, teff, logg, x);
    else report(routine, what, w, teff, logg, x);
}

static void q_rows(const char *grid) {
    char what[96];
    snprintf(what, sizeof what, "(a) + (c), %s", grid);
    row("HOPF_Q", what, run_hopf, run_recipe_hopf, teff_a, logg_a, tau_c);
    row("HOPF_Q", "(b) + (c)", run_hopf, run_recipe_hopf, teff_b, logg_b, tau_c);
    report("HOPF_Q", "(a) + (c), chain", chain_hopf, teff_a, logg_a, tau_c);
    row("T_OF_TAU", "(a) + (c)", run_t, run_recipe_t, teff_a, logg_a, tau_c);
    row("T_OF_TAU", "(b) + (c)", run_t, run_recipe_t, teff_b, logg_b, tau_c);
    report("T_OF_TAU", "(a) + (c), chain", chain_t, teff_a, logg_a, tau_c);
    row("TAU_OF_T", "(a) + T of (c)", run_tau, run_recipe_tau, teff_a, logg_a, t_c);
    row("TAU_OF_T", "(b) + T of (c)", run_tau, run_recipe_tau, teff_b, logg_b, t_b);
    report("TAU_OF_T", "(a) + T of (c), chain", chain_tau, teff_a, logg_a, t_c);
}

int main(int argc, char **argv) {
    int quick = argc == 4 && strcmp(argv[1], "quick") == 0;
    int all = (argc == 5 && strcmp(argv[1], "all") == 0) || quick, depths = argc == 3 && strcmp(argv[1], "depths") == 0;
    if (!all && !depths) {
        printf("usage: bench_abi all GRID MESH COLD_START_EXE | bench_abi quick GRID MESH | bench_abi depths GRID\n"
               "  BENCH_BASELINE=path/libtrampedach.so: also the before/after table against that build\n");
        return 2;
    }
    int ierr;
    ttau_init_c(argv[2], strlen(argv[2]), &ierr);
    if (ierr != 0) {
        printf("cannot load %s\n", argv[2]);
        return 1;
    }
    cur = lib;
    make_points();
    const char *name = strrchr(argv[2], '/') ? strrchr(argv[2], '/') + 1 : argv[2];
    if (depths) {
        q_rows(name);
        print_results();
        return 0;
    }
    if (recipe_load(argv[2], argv[3])) {
        printf("cannot read the routine's triangles from %s and %s\n", argv[2], argv[3]);
        return 1;
    }
    with_recipe = 1;
    report_with_recipe("ALPHA_INTERP", "(a) uniform inside the hull", run_alpha, run_recipe, N, teff_a, logg_a, NULL);
    report_with_recipe("ALPHA_INTERP", "(b) track", run_alpha, run_recipe, N, teff_b, logg_b, NULL);
    report("ALPHA_INTERP", "(a), chain", chain_alpha, teff_a, logg_a, NULL);
    report_with_recipe("ALPHA_INTERP", "(d) outside the hull, inside its box", run_alpha, run_recipe, N, teff_d, logg_d, NULL);
    report("ALPHA_INTERP", "(e) far outside", run_alpha, teff_e, logg_e, NULL);
    report_threads("ALPHA_INTERP", "(a), two threads at once, per thread", run_alpha, teff_a, logg_a, NULL);
    report("ALPHA_INTERP_VEC", "(a), batches of 1000: per point", run_alpha_vec, teff_a, logg_a, NULL);
    report("ALPHA_INTERP_VEC", "mix, 2/3 outside, batches of 1000: per point", run_alpha_vec, teff_m, logg_m, NULL);
    q_rows(name);
    if (quick) {
        measure_floor();
        print_results();
        recipe_agreement_print();
        const char *baseline = getenv("BENCH_BASELINE");
        if (baseline && *baseline) compare(baseline, argv[2]);
        return 0;
    }
    report_threads("HOPF_Q", "(a) + (c), two threads at once, per thread", run_hopf, teff_a, logg_a, tau_c);
    report_hopf_vec();
    report("TTAU_PHOTOSPHERE", "(a) + (c), kappa = 0.3, with partials", run_photosphere, teff_a, logg_a, tau_c);
    measure_floor();
    print_results();
    recipe_agreement_print();
    const char *baseline = getenv("BENCH_BASELINE");
    if (baseline && *baseline) compare(baseline, argv[2]);

    /* The alpha costs for bench/scipy_alpha.py. */
    write_min("target/harness/bench_alpha_min_ns.txt", run_alpha, teff_a, logg_a);
    write_min("target/harness/bench_alpha_vec_min_ns.txt", run_alpha_vec, teff_a, logg_a);
    printf("\nTTAU_ATMOSPHERE with partials, default tolerance, tau_base = 2/3, toy opacity (min of %d runs):\n\n",
           REPS);
    printf("| star                         | evals | us/call  | callback | library  | FD evals | FD us/call | P (dyn/cm2) |\n");
    printf("| ---------------------------- | ----: | -------: | -------: | -------: | -------: | ---------: | ----------: |\n");
    report_atmosphere("Sun (5774 K, 4.438)", 5774.0, 4.438);
    report_atmosphere("giant (4800 K, 2.5)", 4800.0, 2.5);
    report_atmosphere("F dwarf (6500 K, 4.3)", 6500.0, 4.3);

    double base_p, base_i, emb_p, emb_i, file_p, file_i, tab_p, tab_i;
    cold(argv[4], "none", &base_p, &base_i);
    cold(argv[4], "embedded", &emb_p, &emb_i);
    cold(argv[4], argv[2], &file_p, &file_i);
    cold(argv[4], "table1", &tab_p, &tab_i);
    printf("\n| cold start (min of 21 fresh processes) | main() to first ALPHA_INTERP | whole process minus an empty one |\n");
    printf("| -------------------------------------- | ---------------------------: | -------------------------------: |\n");
    printf("| embedded TtauFeH0.dat (the default)    | %25.3f ms | %29.3f ms |\n", emb_i / 1e6, (emb_p - base_p) / 1e6);
    printf("| the grid file GRID (TTAU_INIT)         | %25.3f ms | %29.3f ms |\n", file_i / 1e6, (file_p - base_p) / 1e6);
    printf("| table1 (TTAU_INIT, alpha only)         | %25.3f ms | %29.3f ms |\n", tab_i / 1e6, (tab_p - base_p) / 1e6);
    return 0;
}
