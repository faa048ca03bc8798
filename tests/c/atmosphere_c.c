/* The outer boundary condition through the C ABI: TTAU_ATMOSPHERE and
 * TTAU_ATMOSPHERE_PROFILE with C opacity routines, on the SYNTHETIC curved
 * grid loaded through TRAMPEDACH_DATA (synthetic numbers, not the paper's).
 * Closed forms: constant kappa gives P = g tau / kappa + P(0), P(0) =
 * a T(0)^4/3 by default (TTAU_PHOTOSPHERE's formula), or 0 after
 * TTAU_SET_ATMOSPHERE(0, 0); kappa = k0 P^a gives
 * P^(1+a) - P(0)^(1+a) = (1+a) g tau / k0. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "trampedach.h"

#include "check.h"

/* What the opacity routines get through KDATA. */
struct kdata {
    long magic;  /* must arrive untouched */
    double k0, a;
    int calls;
    trampedach_int fail_ierr; /* set this ierr once ln P exceeds fail_lnp */
    double fail_lnp;
    double bad_kappa; /* return this kappa when not 0 */
};

static void power_law(const double *lnp, const double *lnt, void *kdata, double *kappa, double *dlnkap_dlnp,
                      double *dlnkap_dlnt, trampedach_int *ierr) {
    struct kdata *d = kdata;
    (void)lnt;
    d->calls++;
    *ierr = d->magic == 0x7e57 ? 0 : 99;
    *kappa = d->bad_kappa != 0.0 ? d->bad_kappa : d->k0 * exp(d->a * *lnp);
    *dlnkap_dlnp = d->a;
    *dlnkap_dlnt = 0.0;
    if (d->fail_ierr != 0 && *lnp > d->fail_lnp) *ierr = d->fail_ierr;
}

/* An opacity routine that calls the library itself (re-entrancy). */
static void reentrant(const double *lnp, const double *lnt, void *kdata, double *kappa, double *dlnkap_dlnp,
                      double *dlnkap_dlnt, trampedach_int *ierr) {
    double teff = 5774.0, logg = 4.438, alpha;
    trampedach_int e;
    alpha_interp_(&teff, &logg, &alpha, &e);
    power_law(lnp, lnt, kdata, kappa, dlnkap_dlnp, dlnkap_dlnt, ierr);
    if (e != 0 || alpha != 1.764) *ierr = 5;
}

static const char *message(void) {
    static char buf[512];
    trampedach_errmsg(buf, sizeof buf);
    return buf;
}

/* The H- form kappa = 2.5e-31 rho^(1/2) T^9 + 1e-4 of an ideal gas of mean
 * molecular weight 1.3 (P the gas pressure), with its derivatives, counting
 * its calls in KDATA. */
static double h_minus(const double *lnp, const double *lnt, double *dlnkap_dlnp, double *dlnkap_dlnt) {
    double t = exp(*lnt), rho = exp(*lnp) * 1.3 * 1.66054e-24 / (1.380649e-16 * t);
    double hm = 2.5e-31 * sqrt(rho) * pow(t, 9), kappa = hm + 1e-4;
    *dlnkap_dlnp = 0.5 * hm / kappa;
    *dlnkap_dlnt = 8.5 * hm / kappa;
    return kappa;
}

static void h_minus_full(const double *lnp, const double *lnt, void *kdata, double *kappa, double *dlnkap_dlnp,
                         double *dlnkap_dlnt, trampedach_int *ierr) {
    struct kdata *d = kdata;
    d->calls++;
    *kappa = h_minus(lnp, lnt, dlnkap_dlnp, dlnkap_dlnt);
    *ierr = d->magic == 0x7e57 ? 0 : 99;
}

/* The same kappa for TTAU_ATMOSPHERE_P: the derivative outputs are poisoned
 * with NaN, which TTAU_ATMOSPHERE would refuse (IERR -6) and TTAU_ATMOSPHERE_P
 * never reads. */
static void h_minus_only(const double *lnp, const double *lnt, void *kdata, double *kappa, double *dlnkap_dlnp,
                         double *dlnkap_dlnt, trampedach_int *ierr) {
    struct kdata *d = kdata;
    double dp, dt;
    d->calls++;
    *kappa = h_minus(lnp, lnt, &dp, &dt);
    *dlnkap_dlnp = NAN;
    *dlnkap_dlnt = NAN;
    *ierr = d->magic == 0x7e57 ? 0 : 99;
    if (d->fail_ierr != 0 && *lnp > d->fail_lnp) *ierr = d->fail_ierr;
    if (d->bad_kappa != 0.0) *kappa = d->bad_kappa;
}

/* TTAU_ATMOSPHERE_P: ln P alone, its callback asked for kappa only. */
static void without_partials(void) {
    double teff = 5400.0, logg = 4.1, lnp, lnt, part[5], p_lnp, p_lnt;
    double tol0 = 0.0;
    trampedach_int ierr, on = 1;
    struct kdata d = {0x7e57, 0.37, 0.0, 0, 0, 0.0, 0.0};
    ttau_set_atmosphere_(&tol0, &on, &ierr);
    /* A constant kappa: the photosphere's closed form, P(0) included. */
    double taus[3] = {2.0 / 3.0, 10.0, 100.0};
    int k;
    for (k = 0; k < 3; k++) {
        double ph[7];
        trampedach_int e;
        ttau_photosphere_(&teff, &logg, &taus[k], &d.k0, &ph[0], &ph[1], &ph[2], &ph[3], &ph[4], &ph[5], &ph[6], &e);
        ttau_atmosphere_p_(&teff, &logg, &taus[k], power_law, &d, &p_lnp, &p_lnt, &ierr);
        check(ierr == 0 && fabs(p_lnp - ph[0]) < 1e-10 && fabs(p_lnt - ph[1]) < 1e-14,
              "TTAU_ATMOSPHERE_P: constant kappa gives TTAU_PHOTOSPHERE's P and T");
    }
    /* The H- opacity: ln P as TTAU_ATMOSPHERE's within the default
     * tolerance, from fewer calls, and at TOL = 1e-10 to 1e-11 of ln P; the
     * NaN derivatives never read. */
    double tols[2] = {0.0, 1e-10}, bound[1] = {5e-9};
    for (k = 0; k < 2; k++) {
        trampedach_set_atmosphere(&tols[k], &on, &ierr);
        int t;
        for (t = 0; t < 3; t++) {
            d.calls = 0;
            ttau_atmosphere_(&teff, &logg, &taus[t], h_minus_full, &d, &lnp, &lnt, &part[0], &part[1], &part[2], &part[3], &part[4], &ierr);
            int calls_full = d.calls;
            check(ierr == 0, "TTAU_ATMOSPHERE with the H- opacity: 0");
            d.calls = 0;
            trampedach_atmosphere_p(&teff, &logg, &taus[t], h_minus_only, &d, &p_lnp, &p_lnt, &ierr);
            check(ierr == 0, "TTAU_ATMOSPHERE_P: NaN in the derivative outputs is never read");
            check(fabs(p_lnp - lnp) <= (k == 0 ? bound[0] : 1e-11 * fabs(lnp)), "TTAU_ATMOSPHERE_P: ln P as TTAU_ATMOSPHERE's at the same tolerance");
            check(p_lnt == lnt, "TTAU_ATMOSPHERE_P: ln T as TTAU_ATMOSPHERE's");
            if (k == 0) check(d.calls < calls_full, "TTAU_ATMOSPHERE_P: fewer opacity calls than TTAU_ATMOSPHERE (default tolerance)");
        }
        ttau_atmosphere_(&teff, &logg, &taus[0], h_minus_only, &d, &lnp, &lnt, &part[0], &part[1], &part[2], &part[3], &part[4], &ierr);
        check(ierr == TRAMPEDACH_IERR_OPACITY, "TTAU_ATMOSPHERE reads the derivatives (NaN: -6)");
    }
    ttau_set_atmosphere_(&tol0, &on, &ierr);
    ttau_atmosphere_p__(&teff, &logg, &taus[0], h_minus_only, &d, &p_lnp, &p_lnt, &ierr);
    check(ierr == 0 && isfinite(p_lnp) && d.magic == 0x7e57, "TTAU_ATMOSPHERE_P: the -fsecond-underscore name; KDATA untouched");
    /* Errors: KAP's ierr, a bad kappa, a null KAP, a bad TAUB: NaN. */
    d.fail_ierr = 7;
    d.fail_lnp = 5.0;
    ttau_atmosphere_p_(&teff, &logg, &taus[0], h_minus_only, &d, &p_lnp, &p_lnt, &ierr);
    check(ierr == TRAMPEDACH_IERR_OPACITY && isnan(p_lnp) && isnan(p_lnt) && strstr(message(), "ierr = 7") != NULL,
          "TTAU_ATMOSPHERE_P: KAP's ierr gives -6, NaN and the message");
    d.fail_ierr = 0;
    d.bad_kappa = -1.0;
    ttau_atmosphere_p_(&teff, &logg, &taus[0], h_minus_only, &d, &p_lnp, &p_lnt, &ierr);
    check(ierr == TRAMPEDACH_IERR_OPACITY && isnan(p_lnp) && strstr(message(), "kappa = -1") != NULL, "TTAU_ATMOSPHERE_P: bad kappa: -6");
    d.bad_kappa = 0.0;
    ttau_atmosphere_p_(&teff, &logg, &taus[0], NULL, &d, &p_lnp, &p_lnt, &ierr);
    check(ierr == -1 && isnan(p_lnp) && strstr(message(), "KAP is a null pointer") != NULL, "TTAU_ATMOSPHERE_P: null KAP: -1");
    double zero = 0.0, hot = 9000.0;
    ttau_atmosphere_p_(&teff, &logg, &zero, h_minus_only, &d, &p_lnp, &p_lnt, &ierr);
    check(ierr == -1 && isnan(p_lnt) && strstr(message(), "TAUB = 0") != NULL, "TTAU_ATMOSPHERE_P: tau_base = 0: -1");
    ttau_atmosphere_p_(&hot, &logg, &taus[0], h_minus_only, &d, &p_lnp, &p_lnt, &ierr);
    check(ierr == TRAMPEDACH_IERR_OUTSIDE && isfinite(p_lnp), "TTAU_ATMOSPHERE_P: outside: 1, finite");
    ttau_atmosphere_p_(&teff, &logg, &taus[0], h_minus_only, &d, NULL, &p_lnt, &ierr);
    check(ierr == -1, "TTAU_ATMOSPHERE_P: a null output: -1");
}

int main(void) {
    double teff = 5400.0, logg = 4.1, g = pow(10.0, 4.1);
    double lnp, lnt, dp_dteff, dp_dg, dp_dkap, dt_dteff, dt_dg;
    trampedach_int ierr;
    struct kdata d = {0x7e57, 0.37, 0.0, 0, 0, 0.0, 0.0};

    /* By default P(0) = a T(0)^4/3: with a constant kappa the atmosphere is
     * TTAU_PHOTOSPHERE's closed form, partials included (q(0) moves with
     * Teff and g on the grid). */
    double taus[4] = {2.0 / 3.0, 1.0, 10.0, 100.0};
    int k, m;
    for (k = 0; k < 4; k++) {
        double ph[7], at[7];
        trampedach_int e;
        ttau_photosphere_(&teff, &logg, &taus[k], &d.k0, &ph[0], &ph[1], &ph[2], &ph[3], &ph[4], &ph[5], &ph[6], &e);
        ttau_atmosphere_(&teff, &logg, &taus[k], power_law, &d, &at[0], &at[1], &at[2], &at[3], &at[4], &at[5], &at[6], &ierr);
        int same = e == 0 && ierr == 0;
        for (m = 0; m < 7; m++) same = same && fabs(at[m] - ph[m]) < 1e-10;
        check(same, "P(0) = a T(0)^4/3 by default: constant kappa gives TTAU_PHOTOSPHERE's P and partials");
        check(at[2] > 1e-7, "P(0) gives ln P a Teff dependence");
    }
    /* kappa = k0 P^a with P(0): P^(1+a) = P(0)^(1+a) + (1+a) g tau / k0. */
    {
        double tb0 = 2.0 / 3.0, ph[7];
        trampedach_int e;
        ttau_photosphere_(&teff, &logg, &tb0, &d.k0, &ph[0], &ph[1], &ph[2], &ph[3], &ph[4], &ph[5], &ph[6], &e);
        double p0 = exp(ph[0]) - g * tb0 / d.k0;
        struct kdata d2 = {0x7e57, 1e-3, 0.5, 0, 0, 0.0, 0.0};
        ttau_atmosphere_(&teff, &logg, &tb0, power_law, &d2, &lnp, &lnt, &dp_dteff, &dp_dg, &dp_dkap, &dt_dteff, &dt_dg, &ierr);
        double want = log(pow(p0, 1.5) + 1.5 * g * tb0 / 1e-3) / 1.5;
        check(ierr == 0 && p0 > 0.0 && fabs(lnp - want) < 1e-9, "kappa ~ P^0.5 with P(0): closed form");
    }

    /* TTAU_SET_ATMOSPHERE: bad arguments give -1 and a message, and change nothing. */
    double tol = -1.0, nan_tol = NAN, big = 0.1, tol0 = 0.0, tol_fine = 1e-12;
    trampedach_int on = 1, off = 0, two = 2;
    ttau_set_atmosphere_(&tol, &off, &ierr);
    check(ierr == -1 && strstr(message(), "TOL = ") != NULL, "TTAU_SET_ATMOSPHERE: TOL < 0 gives -1 and a message");
    trampedach_set_atmosphere(&nan_tol, &off, &ierr);
    check(ierr == -1, "TTAU_SET_ATMOSPHERE: TOL = NaN gives -1");
    ttau_set_atmosphere_(&big, &off, &ierr);
    check(ierr == -1, "TTAU_SET_ATMOSPHERE: TOL > 1e-2 gives -1");
    ttau_set_atmosphere_(&tol0, &two, &ierr);
    check(ierr == -1 && strstr(message(), "PRAD_TOP = ") != NULL, "TTAU_SET_ATMOSPHERE: PRAD_TOP = 2 gives -1 and a message");
    ttau_set_atmosphere_(NULL, &off, &ierr);
    check(ierr == -1, "TTAU_SET_ATMOSPHERE: null TOL gives -1");
    ttau_set_atmosphere_(&tol0, NULL, &ierr);
    check(ierr == -1, "TTAU_SET_ATMOSPHERE: null PRAD_TOP gives -1");
    ttau_atmosphere_(&teff, &logg, &taus[0], power_law, &d, &lnp, &lnt, &dp_dteff, &dp_dg, &dp_dkap, &dt_dteff, &dt_dg, &ierr);
    check(ierr == 0 && exp(lnp) > g * taus[0] / 0.37 * (1 + 1e-9), "after bad settings P(0) is still in");
    /* A tighter tolerance costs more opacity calls. */
    int calls_default = d.calls;
    ttau_atmosphere_(&teff, &logg, &taus[3], power_law, &d, &lnp, &lnt, &dp_dteff, &dp_dg, &dp_dkap, &dt_dteff, &dt_dg, &ierr);
    calls_default = d.calls - calls_default;
    trampedach_set_atmosphere(&tol_fine, &on, &ierr);
    check(ierr == 0, "TTAU_SET_ATMOSPHERE(1e-12, 1): 0");
    int calls_fine = d.calls;
    ttau_atmosphere_(&teff, &logg, &taus[3], power_law, &d, &lnp, &lnt, &dp_dteff, &dp_dg, &dp_dkap, &dt_dteff, &dt_dg, &ierr);
    calls_fine = d.calls - calls_fine;
    check(ierr == 0 && calls_fine > calls_default, "TOL = 1e-12 takes more opacity calls than the default");

    /* Without P(0) (TTAU_SET_ATMOSPHERE(0, 0): the default tolerance, P(0) = 0),
     * P = g tau / kappa exactly, with exact partials. */
    ttau_set_atmosphere_(&tol0, &off, &ierr);
    check(ierr == 0, "TTAU_SET_ATMOSPHERE(0, 0): 0");
    for (k = 0; k < 4; k++) {
        ttau_atmosphere_(&teff, &logg, &taus[k], power_law, &d, &lnp, &lnt, &dp_dteff, &dp_dg, &dp_dkap, &dt_dteff, &dt_dg, &ierr);
        check(ierr == 0 && fabs(exp(lnp) / (g * taus[k] / 0.37) - 1.0) < 1e-10, "constant kappa: P = g tau / kappa");
        check(fabs(dp_dteff) < 1e-9 && fabs(dp_dg - 1.0) < 1e-9 && fabs(dp_dkap + 1.0) < 1e-9, "constant kappa: exact partials");
        double t, dtdtau;
        trampedach_int e;
        t_of_tau_(&teff, &logg, &taus[k], &t, &dtdtau, &e);
        check(e == 0 && fabs(lnt - log(t)) < 1e-14, "ln T at the base is T_OF_TAU's");
    }
    check(d.calls > 10 && d.magic == 0x7e57, "KDATA passed back untouched");

    /* kappa = k0 P^a. */
    d.k0 = 1e-3;
    d.a = 0.5;
    double tb = 2.0 / 3.0;
    trampedach_atmosphere(&teff, &logg, &tb, power_law, &d, &lnp, &lnt, &dp_dteff, &dp_dg, &dp_dkap, &dt_dteff, &dt_dg, &ierr);
    double exact = log(1.5 * g * tb / 1e-3) / 1.5;
    check(ierr == 0 && fabs(lnp - exact) < 1e-9, "kappa ~ P^0.5 closed form (prefixed name)");
    check(fabs(dp_dg - 1.0 / 1.5) < 1e-9 && fabs(dp_dkap + 1.0 / 1.5) < 1e-9, "kappa ~ P^0.5 partials");

    /* The opacity routine's ierr stops it: -6, NaN, and where it was. */
    d.fail_ierr = 7;
    d.fail_lnp = 5.0;
    ttau_atmosphere_(&teff, &logg, &tb, power_law, &d, &lnp, &lnt, &dp_dteff, &dp_dg, &dp_dkap, &dt_dteff, &dt_dg, &ierr);
    check(ierr == TRAMPEDACH_IERR_OPACITY && isnan(lnp) && isnan(lnt) && isnan(dp_dteff) && isnan(dt_dg), "KAP ierr: -6 and NaN");
    check(strstr(message(), "ierr = 7") != NULL && strstr(message(), "ln P = ") != NULL, "message names KAP's ierr and ln P");
    d.fail_ierr = 0;
    double bad[3] = {NAN, -1.0, INFINITY};
    for (k = 0; k < 3; k++) {
        d.bad_kappa = bad[k];
        ttau_atmosphere_(&teff, &logg, &tb, power_law, &d, &lnp, &lnt, &dp_dteff, &dp_dg, &dp_dkap, &dt_dteff, &dt_dg, &ierr);
        check(ierr == TRAMPEDACH_IERR_OPACITY && isnan(lnp) && strstr(message(), "kappa = ") != NULL, "bad kappa: -6");
    }
    d.bad_kappa = 0.0;

    /* Bad arguments: -1. */
    double zero = 0.0, nan_ = NAN;
    ttau_atmosphere_(&teff, &logg, &zero, power_law, &d, &lnp, &lnt, &dp_dteff, &dp_dg, &dp_dkap, &dt_dteff, &dt_dg, &ierr);
    check(ierr == -1 && isnan(lnp) && strstr(message(), "TAUB = ") != NULL, "tau_base = 0: -1");
    ttau_atmosphere_(&teff, &logg, &nan_, power_law, &d, &lnp, &lnt, &dp_dteff, &dp_dg, &dp_dkap, &dt_dteff, &dt_dg, &ierr);
    check(ierr == -1, "tau_base = NaN: -1");
    ttau_atmosphere_(&teff, &logg, &tb, NULL, &d, &lnp, &lnt, &dp_dteff, &dp_dg, &dp_dkap, &dt_dteff, &dt_dg, &ierr);
    check(ierr == -1 && isnan(lnp) && strstr(message(), "KAP is a null pointer") != NULL, "null KAP: -1");

    /* Outside the grid: 1 and finite values. */
    double hot = 9000.0;
    ttau_atmosphere_(&hot, &logg, &tb, power_law, &d, &lnp, &lnt, &dp_dteff, &dp_dg, &dp_dkap, &dt_dteff, &dt_dg, &ierr);
    check(ierr == TRAMPEDACH_IERR_OUTSIDE && isfinite(lnp) && isfinite(dt_dteff), "outside: 1, finite");

    /* An opacity routine may call the library. */
    d.calls = 0;
    ttau_atmosphere_(&teff, &logg, &tb, reentrant, &d, &lnp, &lnt, &dp_dteff, &dp_dg, &dp_dkap, &dt_dteff, &dt_dg, &ierr);
    check(ierr == 0 && fabs(lnp - exact) < 1e-9 && d.calls > 10, "re-entrant opacity routine");

    /* The profile: ascending depths, the base's values at each. */
    double tau[6] = {1e-3, 0.01, 0.1, 2.0 / 3.0, 3.0, 30.0}, plnp[6], plnt[6];
    trampedach_int n = 6;
    ttau_atmosphere_profile_(&teff, &logg, &n, tau, power_law, &d, plnp, plnt, &ierr);
    check(ierr == 0, "profile: IERR 0");
    for (k = 0; k < 6; k++) {
        check(fabs(plnp[k] - log(1.5 * g * tau[k] / 1e-3) / 1.5) < 1e-7, "profile: closed form at every depth");
        double t, dtdtau;
        trampedach_int e;
        t_of_tau_(&teff, &logg, &tau[k], &t, &dtdtau, &e);
        check(fabs(plnt[k] - log(t)) < 1e-14, "profile: ln T");
    }
    double back[3] = {1.0, 0.5, 2.0};
    n = 3;
    ttau_atmosphere_profile_(&teff, &logg, &n, back, power_law, &d, plnp, plnt, &ierr);
    check(ierr == -1 && isnan(plnp[0]) && isnan(plnt[2]), "profile: depths not ascending give -1 and NaN");
    n = -2;
    ttau_atmosphere_profile_(&teff, &logg, &n, tau, power_law, &d, plnp, plnt, &ierr);
    check(ierr == -1, "profile: N < 0 gives -1");
    n = 0;
    ttau_atmosphere_profile_(&teff, &logg, &n, NULL, power_law, &d, NULL, NULL, &ierr);
    check(ierr == 0, "profile: N = 0 is fine");

    without_partials();
    return summary(96);
}
