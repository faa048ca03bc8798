/* The call floor: an exported function in a shared library that does
 * nothing, with ALPHA_INTERP's signature, called the same way. */
void noop_(const double *teff, const double *logg, double *alpha, int *ierr) {
    (void)teff;
    (void)logg;
    *alpha = 0.0;
    *ierr = 0;
}
