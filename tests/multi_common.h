#ifndef IMMIX_TESTS_MULTI_COMMON_H
#define IMMIX_TESTS_MULTI_COMMON_H
/* shared by tests/test_multi_*.c: accumulated tolerance checks, a portable random stream,
   random mixtures in the test's context ctx */
#include <immix/mixture.h>
#include "check.h"
#include <stdlib.h>

static ImmixContext ctx;

/* worst |got - want| / (rtol |want| + atol) over many points */
typedef struct {
  double worst, relerr;
  int    n, nonfinite;
} Acc;

static inline void AccAdd(Acc *a, double got, double want, double rtol, double atol)
{
  double e;
  a->n++;
  if (isinf(got) && isinf(want) && (got > 0) == (want > 0)) return;
  if (!isfinite(got) || !isfinite(want)) {
    a->nonfinite++;
    return;
  }
  e = fabs(got - want) / (rtol * fabs(want) + atol);
  if (e > a->worst) a->worst = e;
  if (want != 0 && fabs(got - want) / fabs(want) > a->relerr && fabs(got - want) > atol) a->relerr = fabs(got - want) / fabs(want);
}

static inline void AccCheck(const char *name, const Acc *a)
{
  char msg[320];
  snprintf(msg, sizeof msg, "%s (%d values, worst err/tol %.2g, worst rel err above atol %.1e)", name, a->n, a->worst, a->relerr);
  CheckTrue(msg, a->nonfinite == 0 && a->worst <= 1);
}

/* xorshift64*: a fixed, portable stream */
static unsigned long long rng_state = 20261215ULL;
static inline double Rand(void)
{
  rng_state ^= rng_state >> 12;
  rng_state ^= rng_state << 25;
  rng_state ^= rng_state >> 27;
  return (double)((rng_state * 2685821657736338717ULL) >> 11) * (1.0 / 9007199254740992.0);
}
static inline double Uniform(double lo, double hi) { return lo + (hi - lo) * Rand(); }

static inline ImmixMixture Species(PetscInt d, PetscInt s, const PetscReal m[], const PetscReal x[], const PetscReal a[])
{
  ImmixMixture mix;
  PetscCallAbort(PETSC_COMM_SELF, ImmixMixtureSetSpecies(&mix, d, s, m, x, a));
  mix.ctx = ctx;
  return mix;
}

/* random binary state point: d 2..5, mu log-uniform 1e-2..1e2, x1 in (1e-6, 1-1e-6) (half of
   them log-uniform near 0), alphas in [0, 1] */
static inline ImmixMixture RandomBinary(void)
{
  PetscReal m[2], x[2], a[3];
  PetscInt  d = 2 + (PetscInt)(4 * Rand());
  m[0]        = exp(Uniform(log(1e-2), log(1e2)));
  m[1]        = 1;
  x[0]        = Rand() < 0.5 ? exp(Uniform(log(1e-6), log(0.5))) : Uniform(1e-6, 1 - 1e-6);
  x[1]        = 1 - x[0];
  for (int k = 0; k < 3; k++) a[k] = Rand();
  return Species(d, 2, m, x, a);
}

/* a random ternary/quaternary mixture with fractions bounded away from 0 */
static inline ImmixMixture RandomMixture(PetscInt s, PetscInt d)
{
  PetscReal m[IMMIX_MAXS], x[IMMIX_MAXS], a[IMMIX_MAXS * (IMMIX_MAXS + 1) / 2], sum = 0;
  for (PetscInt i = 0; i < s; i++) {
    m[i] = exp(Uniform(log(0.1), log(10.0)));
    x[i] = Uniform(0.1, 1);
    sum += x[i];
  }
  for (PetscInt i = 0; i < s; i++) x[i] /= sum;
  for (PetscInt k = 0; k < s * (s + 1) / 2; k++) a[k] = Uniform(0.3, 1);
  return Species(d, s, m, x, a);
}

/* species k split into k and k+1 (mechanically identical), fractions f x_k and (1-f) x_k */
static inline ImmixMixture Split(const ImmixMixture *o, PetscInt k, PetscReal f)
{
  PetscInt  s = o->s + 1, map[IMMIX_MAXS];
  PetscReal m[IMMIX_MAXS] = {0}, x[IMMIX_MAXS] = {0}, a[IMMIX_MAXS * (IMMIX_MAXS + 1) / 2];
  if (s > IMMIX_MAXS || k + 1 >= s) abort(); /* a test bug */
  for (PetscInt i = 0; i < s; i++) map[i] = i <= k ? i : i - 1;
  for (PetscInt i = 0; i < s; i++) {
    m[i] = o->m[map[i]];
    x[i] = o->x[map[i]];
  }
  x[k] *= f;
  x[k + 1] *= 1 - f;
  {
    PetscInt c = 0;
    for (PetscInt i = 0; i < s; i++)
      for (PetscInt j = i; j < s; j++) a[c++] = o->alpha[map[i]][map[j]];
  }
  return Species(o->d, s, m, x, a);
}

#endif
