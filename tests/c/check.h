/* The pass/fail bookkeeping the C test programs share (the Fortran ones
 * link tests/fortran/check.f): each prints "N passed, M failed" and fails
 * on a failed check or on fewer checks than it expects. */
#ifndef TRAMPEDACH_TEST_CHECK_H
#define TRAMPEDACH_TEST_CHECK_H
#include <stdio.h>

static int npass, nfail;

static void check(int ok, const char *name) {
    if (ok) {
        npass++;
    } else {
        nfail++;
        printf("FAIL: %s\n", name);
    }
}

/* The exit status: 0 when nothing failed and at least `expected` checks ran. */
static int summary(int expected) {
    printf("%d passed, %d failed\n", npass, nfail);
    return nfail != 0 || npass < expected;
}
#endif
