/* The atmosphere benchmarks' test problem (bench/atm_mesa.c, bench/atm_table.c):
 * an ideal gas of mean molecular weight 0.6 with radiation, and
 * kappa = 2.5e-31 rho^(1/2) T^9, rho = (P - a T^4/3) mu m_u / (k T), as a
 * KAP routine of TTAU_ATMOSPHERE that counts its calls; and a clock. */
#ifndef ATM_PROBLEM_H
#define ATM_PROBLEM_H
#include <math.h>
#include <time.h>

#include "trampedach.h"

static const double A_RAD = 4.0 * 5.670374419e-5 / 2.99792458e10; /* MESA's crad */
static const double K_B = 1.380649e-16, M_U = 1.66053906660e-24, MU = 0.6;

/* Opacity calls since the caller last set it to 0. */
static long calls;

/* kappa and its derivatives (TTAU_ATMOSPHERE_P does not read them); a state
 * with no gas (P <= a T^4/3) is refused with IERR = 1. */
static void kap(const double *lnp, const double *lnt, void *kdata, double *kappa, double *dlnkap_dlnp,
                double *dlnkap_dlnt, trampedach_int *ierr) {
    double p = exp(*lnp), t = exp(*lnt), prad = A_RAD * t * t * t * t / 3.0, pgas = p - prad;
    (void)kdata;
    calls++;
    if (!(pgas > 0.0)) {
        *ierr = 1;
        return;
    }
    double rho = pgas * MU * M_U / (K_B * t), t3 = t * t * t;
    *kappa = 2.5e-31 * sqrt(rho) * t3 * t3 * t3;
    *dlnkap_dlnp = 0.5 * p / pgas;
    *dlnkap_dlnt = 9.0 - 0.5 * (1.0 + 4.0 * prad / pgas);
    *ierr = 0;
}

/* Microseconds on the monotonic clock. */
static double now_us(void) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec * 1e6 + t.tv_nsec * 1e-3;
}
#endif
