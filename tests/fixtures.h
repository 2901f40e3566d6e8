#ifndef IMMIX_TESTS_FIXTURES_H
#define IMMIX_TESTS_FIXTURES_H
/* Test fixtures shared by the test programs. */
#include <immix/mixture.h>

/* a mixture state point; aborts on invalid parameters (a test bug) */
static inline ImmixMixture Mix(PetscInt d, PetscReal mu, PetscReal x1, PetscReal a11, PetscReal a22, PetscReal a12)
{
  ImmixMixture m;
  PetscCallAbort(PETSC_COMM_SELF, ImmixMixtureSetValues(&m, d, mu, x1, a11, a22, a12));
  return m;
}

#endif
