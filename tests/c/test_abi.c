/* C harness: include the generated header, load the SYNTHETIC linear grid
 * through the TRAMPEDACH_DATA environment variable (set by the Makefile), and
 * check every symbol and alias. Synthetic numbers, not the paper's. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "trampedach.h"

#include "check.h"

/* Message of the last error, as a C string. */
static const char *message(void) {
    static char buf[512];
    trampedach_errmsg(buf, sizeof buf);
    return buf;
}

int main(void) {
    double teff = 5400.0, logg = 4.1, tau = 0.5, t = 6000.0;
    double a1, a2, s1, s2, q1, q2, d1, d2, t1, t2, u1, u2, x1, x2, x3;
    trampedach_int e1, e2, e3;

    /* The header's version is the library's. */
    trampedach_int major = -1, minor = -1, patch = -1;
    ttau_version_(&major, &minor, &patch);
    check(major == TRAMPEDACH_VERSION_MAJOR && minor == TRAMPEDACH_VERSION_MINOR && patch == TRAMPEDACH_VERSION_PATCH,
          "ttau_version_ equals the header's version macros");
    check(strcmp(trampedach_version_string(), TRAMPEDACH_VERSION_STRING) == 0, "version string");
    char expect[32];
    snprintf(expect, sizeof expect, "%d.%d.%d", TRAMPEDACH_VERSION_MAJOR, TRAMPEDACH_VERSION_MINOR, TRAMPEDACH_VERSION_PATCH);
    check(strcmp(expect, TRAMPEDACH_VERSION_STRING) == 0, "version macros agree with each other");

    alpha_interp_(&teff, &logg, &a1, &e1);
    alpha_interp__(&teff, &logg, &a2, &e2);
    check(e1 == TRAMPEDACH_IERR_OK && e2 == 0 && a1 == a2 && a1 > 1.5 && a1 < 2.1, "alpha_interp_ and alias");
    trampedach_alpha_interp(&teff, &logg, &a2, &e2);
    check(e2 == 0 && a1 == a2, "trampedach_alpha_interp, the prefixed C name");
    alpha_sigma_(&teff, &logg, &s1, &e1);
    alpha_sigma__(&teff, &logg, &s2, &e2);
    check(e1 == 0 && e2 == 0 && s1 == s2 && s1 > 0.0, "alpha_sigma_ and alias");
    hopf_q_(&teff, &logg, &tau, &q1, &d1, &e1);
    hopf_q__(&teff, &logg, &tau, &q2, &d2, &e2);
    check(e1 == 0 && e2 == 0 && q1 == q2 && d1 == d2 && q1 > 0.3 && d1 > 0.0, "hopf_q_ and alias (file loaded)");
    t_of_tau_(&teff, &logg, &tau, &t1, &u1, &e1);
    t_of_tau__(&teff, &logg, &tau, &t2, &u2, &e2);
    check(e1 == 0 && e2 == 0 && t1 == t2 && u1 == u2, "t_of_tau_ and alias");
    check(fabs(t1 - teff * pow(0.75 * (tau + q1), 0.25)) < 1e-12 * t1, "T(tau) relation");
    tau_of_t_(&teff, &logg, &t1, &x1, &e1);
    tau_of_T_(&teff, &logg, &t1, &x2, &e2);
    tau_of_t__(&teff, &logg, &t1, &x3, &e3);
    check(e1 == 0 && e2 == 0 && e3 == 0 && x1 == x2 && x2 == x3, "tau_of_t_, tau_of_T_, tau_of_t__");
    check(fabs(x1 - tau) < 1e-12 * tau, "tau_of_t inverts t_of_tau");
    tau_of_t_(&teff, &logg, &t, &x1, &e1);
    check(e1 == 0 && x1 > 0.0, "tau at T = 6000 K");
    trampedach_tau_of_t(&teff, &logg, &t, &x2, &e2);
    check(e2 == 0 && x1 == x2, "trampedach_tau_of_t");

    /* HOPF_Q2 and the gradient factor agree with HOPF_Q. */
    double qq2, dq2, d2q, f;
    hopf_q2_(&teff, &logg, &tau, &qq2, &dq2, &d2q, &e1);
    check(e1 == 0 && qq2 == q1 && dq2 == d1 && isfinite(d2q), "hopf_q2_ gives hopf_q_'s q and dq/dtau");
    ttau_gradr_factor_(&teff, &logg, &tau, &f, &e1);
    check(e1 == 0 && f == 1.0 + d1, "ttau_gradr_factor_ = 1 + dq/dtau");

    /* ALPHA_INTERP_VEC: one IERR per point. */
    trampedach_int n = 3, ev[3] = {99, 99, 99};
    double tv[3] = {5400.0, 9000.0, -1.0}, gv[3] = {4.1, 4.1, 4.1}, av[3];
    alpha_interp_vec_(&n, tv, gv, av, ev);
    check(ev[0] == 0 && av[0] == a1 && ev[1] == 1 && isfinite(av[1]) && ev[2] == -1 && isnan(av[2]), "alpha_interp_vec_ per point");
    check(strstr(message(), "outside the grid") != NULL, "vec: message of the first point with IERR != 0");
    n = -1;
    ev[0] = 99;
    alpha_interp_vec_(&n, tv, gv, av, ev);
    check(ev[0] == -1, "alpha_interp_vec_ with N < 0: IERR(1) = -1");

    /* Loaded from TRAMPEDACH_DATA: another path is refused. */
    const char *other = "/elsewhere/TtauFeH0.dat";
    ttau_init_c(other, strlen(other), &e1);
    check(e1 == TRAMPEDACH_IERR_ALREADY_LOADED, "ttau_init_c after load gives -4");
    check(strstr(message(), "/elsewhere/TtauFeH0.dat") != NULL, "message names the path");
    ttau_init_(other, &e2, strlen(other));
    ttau_init__(other, &e3, strlen(other));
    check(e2 == -4 && e3 == -4, "ttau_init_ and alias");

    /* Null pointers and bad numbers: -1, NaN. */
    a1 = 0.0;
    alpha_interp_(NULL, &logg, &a1, &e1);
    check(e1 == TRAMPEDACH_IERR_INVALID && isnan(a1), "null input");
    q1 = d1 = 0.0;
    hopf_q_(&teff, &logg, &tau, NULL, &d1, &e1);
    check(e1 == TRAMPEDACH_IERR_INVALID && isnan(d1), "null output");
    alpha_interp_(&teff, &logg, &a1, NULL); /* no IERR to write: must not crash */
    double zero = 0.0, big = 1e300;
    hopf_q_(&teff, &logg, &zero, &q1, &d1, &e1);
    check(e1 == -1 && isnan(q1) && isnan(d1), "tau = 0");
    check(strstr(message(), "invalid argument: TAU") != NULL, "message names TAU");
    double hotter = 1e30;
    tau_of_t_(&teff, &logg, &hotter, &x1, &e1);
    check(e1 == 0 && x1 > 1e100, "T = 1e30 K is deep: tau = (4/3)(T/Teff)^4 - q");
    tau_of_t_(&teff, &logg, &big, &x1, &e1);
    check(e1 == -1 && isnan(x1), "T = 1e300 K: tau would overflow");

    /* Messages: blank-padded into the caller's buffer, cut when short. */
    char small[8];
    memset(small, 'x', sizeof small);
    ttau_errmsg_(small, sizeof small);
    check(memcmp(small, "invalid ", 8) == 0, "errmsg cut to 8 characters");
    char wide[300];
    ttau_errmsg__(wide, sizeof wide);
    check(wide[sizeof wide - 1] == ' ', "errmsg blank-padded");
    /* The C string variant: NUL-terminated within the size, full length returned. */
    trampedach_int len = -1;
    ttau_errmsg_len_(&len);
    char cstr[9];
    size_t full = trampedach_errmsg(cstr, sizeof cstr);
    check(len > 8 && full == (size_t)len && strlen(cstr) == 8 && memcmp(cstr, "invalid ", 8) == 0,
          "trampedach_errmsg cuts at size - 1, NUL-terminates, returns the full length");
    check(trampedach_errmsg(NULL, 0) == (size_t)len, "trampedach_errmsg(NULL, 0) is a length query");
    /* The meaning of a code, stateless. */
    check(strcmp(trampedach_ierr_string(TRAMPEDACH_IERR_NO_SOLUTION), "no solution: T below T(tau -> 0), or the atmosphere integration could not reach tau_base") == 0,
          "trampedach_ierr_string(-3)");
    check(strstr(trampedach_ierr_string(42), "not an IERR code") != NULL, "trampedach_ierr_string of a non-code");
    char meaning[40];
    trampedach_int code = TRAMPEDACH_IERR_OPACITY;
    ttau_ierr_string_(&code, meaning, sizeof meaning);
    check(memcmp(meaning, "the opacity routine failed or returned", 38) == 0, "ttau_ierr_string_ blank-padded");

    /* Outside and no solution. */
    double hot = 9000.0, cold = 100.0;
    alpha_interp_(&hot, &logg, &a1, &e1);
    check(e1 == TRAMPEDACH_IERR_OUTSIDE && isfinite(a1) && a1 > 1.5 && a1 < 2.1, "outside gives 1 and a value");
    tau_of_t_(&teff, &logg, &cold, &x1, &e1);
    check(e1 == TRAMPEDACH_IERR_NO_SOLUTION && isnan(x1), "T below T(0) gives -3");
    check(strstr(message(), "no solution") != NULL, "no-solution message");

    return summary(37);
}
