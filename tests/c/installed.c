/* Built against an installed copy of trampedach (make install), through
 * pkg-config or CMake's find_package: the header and the library found
 * there agree, and a call works. Usage: installed HOW */
#include <stdio.h>
#include <string.h>

#include <trampedach.h>

int main(int argc, char **argv) {
    double teff = 5774.501, logg = 4.438, alpha = 0.0;
    trampedach_int ierr = -99, major = -1, minor = -1, patch = -1;
    trampedach_alpha_interp(&teff, &logg, &alpha, &ierr);
    ttau_version_(&major, &minor, &patch);
    int ok = ierr == 0 && alpha == 1.76738799 && major == TRAMPEDACH_VERSION_MAJOR && minor == TRAMPEDACH_VERSION_MINOR &&
             patch == TRAMPEDACH_VERSION_PATCH && strcmp(trampedach_version_string(), TRAMPEDACH_VERSION_STRING) == 0;
    printf("installed copy via %s: alpha(Sun) = %.8f, version %s: %d passed, %d failed\n", argc > 1 ? argv[1] : "?", alpha,
           trampedach_version_string(), ok, !ok);
    return !ok;
}
