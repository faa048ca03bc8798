/* The routine's recipe for make bench (bench/recipe.c). */
int recipe_load(const char *grid, const char *mesh);
double recipe_alpha(double teff, double logg, int *ierr);
