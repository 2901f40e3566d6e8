/*
   The s-species moment hierarchy (src/hcs/hierarchy.c, HierarchyGeneral) against
   independent routes: the binary closed-form path at s = 2, species splitting (s = 2 -> 3,
   3 -> 4), relabelling of species (s = 3, 4), the single gas (s = 1, lambda =
   -(1 - alpha^2)/(2d)), the elastic limit (Gaussian moments, equipartition).
   Unit-free per-particle moments: w_n^(i) = <(m_i V^2/T)^n>_i = W_n^(i) (2 m_i/mbar)^n.
*/
#include <immix/hierarchy.h>
#include <gsl/gsl_rng.h>
#include "check.h"

#define NMAX 4

static PetscErrorCode Hier(const ImmixMixture *m, PetscBool general, ImmixHierarchy *H)
{
  PetscFunctionBegin;
  if (general) PetscCall(ImmixHierarchyComputeGeneral(m, NMAX, H));
  else PetscCall(ImmixHierarchyCompute(m, NMAX, H));
  PetscFunctionReturn(0);
}

/* unit-free per-particle moment of species i (x_i > 0) */
static PetscReal UnitFree(const ImmixMixture *m, const ImmixHierarchy *H, PetscInt i, PetscInt n)
{
  return H->M[i][n] / m->x[i] * PetscPowRealInt(2.0 * m->m[i] / m->mbar, n);
}

static PetscErrorCode Species(ImmixMixture *mix, PetscInt d, PetscInt s, const PetscReal m[], const PetscReal x[], const PetscReal A[][IMMIX_MAXS])
{
  PetscReal up[IMMIX_MAXS * (IMMIX_MAXS + 1) / 2];
  PetscInt  k = 0;

  PetscFunctionBegin;
  for (PetscInt i = 0; i < s; i++)
    for (PetscInt j = i; j < s; j++) up[k++] = A[i][j];
  PetscCall(ImmixMixtureSetSpecies(mix, d, s, m, x, up));
  PetscFunctionReturn(0);
}

int main(int argc, char **argv)
{
  gsl_rng *r;
  char     name[128];

  PetscFunctionBeginUser;
  PetscCall(PetscInitialize(&argc, &argv, NULL, NULL));
  r = gsl_rng_alloc(gsl_rng_taus2);
  gsl_rng_set(r, 20261215);

  /* 1. s = 2: general route = binary closed forms, 200 random points */
  {
    PetscReal worst[4] = {0};
    for (int t = 0; t < 200; t++) {
      ImmixMixture   m;
      ImmixHierarchy Hb, Hg;
      PetscInt       d   = 2 + (PetscInt)gsl_rng_uniform_int(r, 4);
      PetscReal      mu  = PetscPowReal(10.0, -2 + 4 * gsl_rng_uniform(r));
      PetscReal      x1  = PetscPowReal(10.0, -6 * gsl_rng_uniform(r));
      PetscCall(ImmixMixtureSetValues(&m, d, mu, PetscMin(x1, 1 - 1e-6), gsl_rng_uniform(r), gsl_rng_uniform(r), gsl_rng_uniform(r)));
      PetscCall(Hier(&m, PETSC_FALSE, &Hb));
      PetscCall(Hier(&m, PETSC_TRUE, &Hg));
      worst[0] = PetscMax(worst[0], PetscAbsReal(Hg.lambda - Hb.lambda) / PetscAbsReal(Hb.lambda));
      for (int i = 0; i < 2; i++) {
        worst[1] = PetscMax(worst[1], PetscAbsReal(Hg.p[i] - Hb.p[i]) / Hb.p[i]);
        for (PetscInt n = 2; n <= PetscMin(Hb.nexist, NMAX); n++) worst[2] = PetscMax(worst[2], PetscAbsReal(Hg.M[i][n] - Hb.M[i][n]) / Hb.M[i][n]);
      }
      for (PetscInt n = 2; n <= NMAX; n++) worst[3] = PetscMax(worst[3], PetscAbsReal(Hg.xi[n] - Hb.xi[n]) / PetscAbsReal(Hb.xi[n]));
    }
    CheckClose("s = 2 general vs binary: lambda (max rel diff, 200 points)", worst[0], 0, 0, 1e-12);
    CheckClose("s = 2 general vs binary: p_i* down to x1 = 1e-6", worst[1], 0, 0, 1e-12);
    CheckClose("s = 2 general vs binary: M_n, n = 2..4", worst[2], 0, 0, 1e-12);
    CheckClose("s = 2 general vs binary: xi_n", worst[3], 0, 0, 1e-12);
  }
  /* 2. splitting: species k of an s-mixture into two identical halves */
  for (PetscInt s = 2; s <= 3; s++)
    for (int t = 0; t < 20; t++) {
      ImmixMixture   a, b;
      ImmixHierarchy Ha, Hb;
      PetscReal      m[IMMIX_MAXS], x[IMMIX_MAXS], A[IMMIX_MAXS][IMMIX_MAXS], m2[IMMIX_MAXS], x2[IMMIX_MAXS], A2[IMMIX_MAXS][IMMIX_MAXS], sum = 0, f = 0.2 + 0.6 * gsl_rng_uniform(r);
      PetscInt       d = 2 + (PetscInt)gsl_rng_uniform_int(r, 3), k = (PetscInt)gsl_rng_uniform_int(r, s - 1); /* not the last (mass unit) */
      PetscReal      err = 0;
      for (PetscInt i = 0; i < s; i++) {
        m[i] = PetscPowReal(10.0, -1 + 2 * gsl_rng_uniform(r));
        x[i] = 0.1 + gsl_rng_uniform(r);
        sum += x[i];
        for (PetscInt j = 0; j <= i; j++) A[i][j] = A[j][i] = gsl_rng_uniform(r);
      }
      m[s - 1] = 1;
      for (PetscInt i = 0; i < s; i++) x[i] /= sum;
      /* b: species k -> k (fraction f x_k) and s (new, fraction (1-f) x_k), gas moved to s+1 */
      for (PetscInt i = 0; i <= s; i++) {
        PetscInt src = i < s - 1 ? i : (i == s - 1 ? k : s - 1);
        m2[i]        = m[src];
        x2[i]        = i == k ? f * x[k] : (i == s - 1 ? (1 - f) * x[k] : x[src]);
        for (PetscInt j = 0; j <= s; j++) {
          PetscInt srcj = j < s - 1 ? j : (j == s - 1 ? k : s - 1);
          A2[i][j]      = A[src][srcj];
        }
      }
      PetscCall(Species(&a, d, s, m, x, A));
      PetscCall(Species(&b, d, s + 1, m2, x2, A2));
      PetscCall(Hier(&a, PETSC_TRUE, &Ha));
      PetscCall(Hier(&b, PETSC_TRUE, &Hb));
      err = PetscAbsReal(Hb.lambda - Ha.lambda) / PetscAbsReal(Ha.lambda);
      err = PetscMax(err, PetscAbsReal(Hb.p[k] + Hb.p[s - 1] - Ha.p[k]) / Ha.p[k]);
      err = PetscMax(err, PetscAbsReal(Hb.p[s] - Ha.p[s - 1]) / Ha.p[s - 1]);
      for (PetscInt n = 1; n <= PetscMin(Ha.nexist, NMAX); n++) {
        err = PetscMax(err, PetscAbsReal(UnitFree(&b, &Hb, k, n) - UnitFree(&b, &Hb, s - 1, n)) / UnitFree(&b, &Hb, k, n));
        err = PetscMax(err, PetscAbsReal(UnitFree(&b, &Hb, k, n) - UnitFree(&a, &Ha, k, n)) / UnitFree(&a, &Ha, k, n));
        err = PetscMax(err, PetscAbsReal(UnitFree(&b, &Hb, s, n) - UnitFree(&a, &Ha, s - 1, n)) / UnitFree(&a, &Ha, s - 1, n));
      }
      PetscCall(PetscSNPrintf(name, sizeof(name), "splitting s = %" PetscInt_FMT " -> %" PetscInt_FMT " (point %d, species %" PetscInt_FMT "): lambda, p*, moments", s, s + 1, t, k + 1));
      if (t < 2 || err > 1e-12) CheckClose(name, err, 0, 0, 1e-12);
      else check_npass++;
    }
  /* 3. relabelling of the species (all of them, the mass unit included: unit-free moments) */
  for (PetscInt s = 3; s <= 4; s++)
    for (int t = 0; t < 20; t++) {
      ImmixMixture   a, b;
      ImmixHierarchy Ha, Hb;
      PetscReal      m[IMMIX_MAXS], x[IMMIX_MAXS], A[IMMIX_MAXS][IMMIX_MAXS], m2[IMMIX_MAXS], x2[IMMIX_MAXS], A2[IMMIX_MAXS][IMMIX_MAXS], sum = 0, err;
      PetscInt       perm[IMMIX_MAXS], d = 2 + (PetscInt)gsl_rng_uniform_int(r, 3);
      for (PetscInt i = 0; i < s; i++) {
        perm[i] = i;
        m[i]    = PetscPowReal(10.0, -1 + 2 * gsl_rng_uniform(r));
        x[i]    = 0.05 + gsl_rng_uniform(r);
        sum += x[i];
        for (PetscInt j = 0; j <= i; j++) A[i][j] = A[j][i] = gsl_rng_uniform(r);
      }
      for (PetscInt i = 0; i < s; i++) x[i] /= sum;
      for (PetscInt i = s - 1; i > 0; i--) { /* Fisher-Yates */
        PetscInt j = (PetscInt)gsl_rng_uniform_int(r, i + 1), tmp = perm[i];
        perm[i]    = perm[j];
        perm[j]    = tmp;
      }
      for (PetscInt i = 0; i < s; i++) {
        m2[i] = m[perm[i]];
        x2[i] = x[perm[i]];
        for (PetscInt j = 0; j < s; j++) A2[i][j] = A[perm[i]][perm[j]];
      }
      PetscCall(Species(&a, d, s, m, x, A));
      PetscCall(Species(&b, d, s, m2, x2, A2));
      PetscCall(Hier(&a, PETSC_FALSE, &Ha));
      PetscCall(Hier(&b, PETSC_FALSE, &Hb));
      err = PetscAbsReal(Hb.lambda - Ha.lambda) / PetscAbsReal(Ha.lambda);
      for (PetscInt i = 0; i < s; i++) {
        err = PetscMax(err, PetscAbsReal(Hb.p[i] - Ha.p[perm[i]]) / Ha.p[perm[i]]);
        for (PetscInt n = 1; n <= PetscMin(Ha.nexist, NMAX); n++) err = PetscMax(err, PetscAbsReal(UnitFree(&b, &Hb, i, n) - UnitFree(&a, &Ha, perm[i], n)) / UnitFree(&a, &Ha, perm[i], n));
      }
      PetscCall(PetscSNPrintf(name, sizeof(name), "relabelling s = %" PetscInt_FMT " (point %d): lambda, p*, unit-free moments", s, t));
      if (t < 2 || err > 1e-12) CheckClose(name, err, 0, 0, 1e-12);
      else check_npass++;
    }
  /* 4. single gas: lambda = -(1 - alpha^2)/(2d); 5. elastic: w_n = d (d+2) ... (d + 2n - 2) */
  for (PetscInt d = 2; d <= 4; d++) {
    ImmixMixture   m;
    ImmixHierarchy H;
    PetscReal      one = 1, half = 1, al = 0.7, gauss = 1;
    PetscCall(ImmixMixtureSetSpecies(&m, d, 1, &one, &half, &al));
    PetscCall(Hier(&m, PETSC_FALSE, &H));
    PetscCall(PetscSNPrintf(name, sizeof(name), "s = 1, d = %" PetscInt_FMT ": lambda = -(1 - alpha^2)/(2d)", d));
    CheckClose(name, H.lambda, -(1 - al * al) / (2.0 * d), 1e-13, 0);
    {
      PetscReal mm[3] = {0.3, 2.5, 1}, xx[3] = {0.2, 0.3, 0.5}, A[IMMIX_MAXS][IMMIX_MAXS];
      for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) A[i][j] = 1;
      PetscCall(Species(&m, d, 3, mm, xx, A));
      PetscCall(Hier(&m, PETSC_FALSE, &H));
      PetscCall(PetscSNPrintf(name, sizeof(name), "elastic s = 3, d = %" PetscInt_FMT ": lambda = 0", d));
      CheckClose(name, H.lambda, 0, 0, 1e-14);
      for (PetscInt n = 1; n <= NMAX; n++) {
        gauss *= (PetscReal)(d + 2 * n - 2);
        for (int i = 0; i < 3; i++) {
          PetscCall(PetscSNPrintf(name, sizeof(name), "elastic s = 3, d = %" PetscInt_FMT ": Gaussian <(m V^2/T)^%" PetscInt_FMT "> of species %d", d, n, i + 1));
          CheckClose(name, UnitFree(&m, &H, i, n), gauss, 1e-12, 0);
        }
      }
    }
  }
  gsl_rng_free(r);
  PetscCall(PetscFinalize());
  return CheckSummary("test_hierarchy_multi");
}
