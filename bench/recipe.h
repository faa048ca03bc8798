/* The routine's recipe for make bench (bench/recipe.c). */
int recipe_load(const char *grid, const char *mesh);
double recipe_alpha(double teff, double logg, int *ierr);
void recipe_hopf(double teff, double logg, double tau, double *q, double *dq);
void recipe_t(double teff, double logg, double tau, double *t, double *dt);
double recipe_tau(double teff, double logg, double t);
