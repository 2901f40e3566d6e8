/*
   Spectrum of the linearised operator for s species (src/spectrum/spectrum.c) against
   independent routes: the exact hydrodynamic rates (s densities 0, momentum -lambda/2,
   temperature lambda/2), the unreduced Cartesian assembly (no use of the rotational
   reduction), species splitting (every eigenvalue of the original mixture is one of the
   split mixture) and relabelling (same eigenvalue set).
*/
#include <immix/spectrum.h>
#include <gsl/gsl_rng.h>
#include "check.h"

static PetscErrorCode Modes(const ImmixMixture *m, ImmixSpectrumAssembly a, PetscInt N, PetscInt *n, PetscReal re[], PetscReal im[], char names[][24])
{
  ImmixSpectrum    sp;
  const ImmixMode *modes;

  PetscFunctionBegin;
  PetscCall(ImmixSpectrumCreate(PETSC_COMM_SELF, &sp));
  PetscCall(ImmixSpectrumSetDegree(sp, N));
  PetscCall(ImmixSpectrumSetAssembly(sp, a));
  PetscCall(ImmixSpectrumCompute(sp, m));
  PetscCall(ImmixSpectrumGetModes(sp, n, &modes));
  for (PetscInt k = 0; k < *n; k++) {
    re[k] = modes[k].re;
    im[k] = PetscAbsReal(modes[k].im);
    if (names) PetscCall(PetscStrncpy(names[k], modes[k].name, 24));
  }
  PetscCall(ImmixSpectrumDestroy(&sp));
  PetscFunctionReturn(0);
}

/* largest distance from an eigenvalue of (re1, im1) to the nearest one of (re2, im2) */
static PetscReal Contained(PetscInt n1, const PetscReal re1[], const PetscReal im1[], PetscInt n2, const PetscReal re2[], const PetscReal im2[])
{
  PetscReal worst = 0;
  for (PetscInt a = 0; a < n1; a++) {
    PetscReal best = PETSC_MAX_REAL;
    for (PetscInt b = 0; b < n2; b++) best = PetscMin(best, PetscAbsReal(re1[a] - re2[b]) + PetscAbsReal(im1[a] - im2[b]));
    worst = PetscMax(worst, best / (1 + PetscAbsReal(re1[a])));
  }
  return worst;
}

static PetscErrorCode Ternary(ImmixMixture *m, PetscInt d, const PetscReal mass[3], const PetscReal x[3], const PetscReal a[6])
{
  PetscFunctionBegin;
  PetscCall(ImmixMixtureSetSpecies(m, d, 3, mass, x, a));
  PetscFunctionReturn(0);
}

#define NM 4096

int main(int argc, char **argv)
{
  static PetscReal re[NM], im[NM], re2[NM], im2[NM];
  static char      names[NM][24];
  char             name[160];
  PetscInt         n, n2;

  PetscFunctionBeginUser;
  PetscCall(SlepcInitialize(&argc, &argv, NULL, NULL));
  for (PetscInt d = 2; d <= 3; d++) {
    ImmixMixture   m, p, b2, b3;
    const PetscReal mass[3] = {0.4, 3.0, 1.0}, x[3] = {0.15, 0.35, 0.5}, a[6] = {0.9, 0.8, 0.7, 0.6, 0.85, 0.75};
    ImmixHierarchy H;
    PetscCall(Ternary(&m, d, mass, x, a));
    PetscCall(ImmixHierarchyCompute(&m, 2, &H));
    /* exact hydrodynamic rates in the block assembly */
    PetscCall(Modes(&m, IMMIX_ASSEMBLY_BLOCK, 4, &n, re, im, names));
    {
      PetscInt  nd = 0, nm = 0, nt = 0;
      PetscReal err = 0;
      for (PetscInt k = 0; k < n; k++) {
        if (!strcmp(names[k], "density")) nd++, err = PetscMax(err, PetscAbsReal(re[k]));
        if (!strcmp(names[k], "momentum")) nm++, err = PetscMax(err, PetscAbsReal(re[k] + 0.5 * H.lambda));
        if (!strcmp(names[k], "temperature")) nt++, err = PetscMax(err, PetscAbsReal(re[k] - 0.5 * H.lambda));
      }
      PetscCall(PetscSNPrintf(name, sizeof(name), "s = 3, d = %" PetscInt_FMT ": 3 density, 1 momentum, 1 temperature mode", d));
      CheckTrue(name, nd == 3 && nm == 1 && nt == 1);
      PetscCall(PetscSNPrintf(name, sizeof(name), "s = 3, d = %" PetscInt_FMT ": hydrodynamic rates exact (0, -lambda/2, lambda/2)", d));
      CheckClose(name, err, 0, 0, 1e-12);
    }
    /* Cartesian assembly: the same eigenvalues (up to multiplicity) */
    PetscCall(Modes(&m, IMMIX_ASSEMBLY_CARTESIAN, 3, &n2, re2, im2, NULL));
    PetscCall(Modes(&m, IMMIX_ASSEMBLY_BLOCK, 3, &n, re, im, NULL));
    PetscCall(PetscSNPrintf(name, sizeof(name), "s = 3, d = %" PetscInt_FMT ", N = 3: cartesian eigenvalues are block eigenvalues (%" PetscInt_FMT " modes)", d, n2));
    CheckClose(name, Contained(n2, re2, im2, n, re, im), 0, 0, 1e-12);
    PetscCall(PetscSNPrintf(name, sizeof(name), "s = 3, d = %" PetscInt_FMT ", N = 3: block eigenvalues are cartesian eigenvalues", d));
    CheckClose(name, Contained(n, re, im, n2, re2, im2), 0, 0, 1e-12);
    /* relabelling species 1 <-> 2 (the last species, the mass unit, stays) */
    {
      const PetscReal mp[3] = {3.0, 0.4, 1.0}, xp[3] = {0.35, 0.15, 0.5}, ap[6] = {0.6, 0.8, 0.85, 0.9, 0.7, 0.75};
      PetscCall(Ternary(&p, d, mp, xp, ap));
      PetscCall(Modes(&p, IMMIX_ASSEMBLY_BLOCK, 4, &n2, re2, im2, NULL));
      PetscCall(Modes(&m, IMMIX_ASSEMBLY_BLOCK, 4, &n, re, im, NULL));
      PetscCall(PetscSNPrintf(name, sizeof(name), "s = 3, d = %" PetscInt_FMT ": relabelling 1 <-> 2 keeps the spectrum", d));
      CheckClose(name, PetscMax(Contained(n, re, im, n2, re2, im2), Contained(n2, re2, im2, n, re, im)), 0, 0, 1e-11);
    }
    /* splitting species 1 of a binary mixture into two identical halves */
    {
      const PetscReal ms[3] = {2.5, 2.5, 1.0}, xs[3] = {0.1, 0.2, 0.7}, as[6] = {0.7, 0.7, 0.8, 0.7, 0.8, 0.9};
      PetscCall(ImmixMixtureSetValues(&b2, d, 2.5, 0.3, 0.7, 0.9, 0.8));
      PetscCall(Ternary(&b3, d, ms, xs, as));
      PetscCall(Modes(&b2, IMMIX_ASSEMBLY_BLOCK, 4, &n, re, im, NULL));
      PetscCall(Modes(&b3, IMMIX_ASSEMBLY_BLOCK, 4, &n2, re2, im2, NULL));
      PetscCall(PetscSNPrintf(name, sizeof(name), "split 2 -> 3, d = %" PetscInt_FMT ": every binary eigenvalue is a ternary one (%" PetscInt_FMT " of %" PetscInt_FMT ")", d, n, n2));
      CheckClose(name, Contained(n, re, im, n2, re2, im2), 0, 0, 1e-11);
    }
  }
  PetscCall(SlepcFinalize());
  return CheckSummary("test_spectrum_multi");
}
