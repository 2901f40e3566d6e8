/*
   DSMC of s species (src/dsmc/multi.c) against the exact HCS of immix/multi.h: a ternary
   and a quaternary mixture, partial temperatures, fourth moments and the cooling
   exponent within 3 standard errors over 32 independent replicas (seeds 20261215 + r,
   N = 20000, tau 50 + 100).  Elastic control: lambda = 0 and T_k = 1.
   32 replicas, not 8: the standard error of 8 replicas is itself uncertain by 25% (Student t
   with 7 degrees of freedom), so "3 sigma" over the 30 checks of this file failed about
   every second fresh random stream (one check at 4.5 sigma of 8 replicas was +0.38 sigma of
   32); with 32 the error estimate is good to 13% and the 3 sigma criterion is 2x tighter
   in absolute terms.
*/
#include <immix/dsmc_multi.h>
#include <immix/multi.h>
#include "check.h"

static PetscErrorCode Compare(const char *label, PetscInt d, PetscInt s, const PetscReal m[], const PetscReal x[], const PetscReal a[])
{
  ImmixMixture         mix, real;
  ImmixDSMCMultiParams par;
  ImmixDSMCMultiStats  st;
  ImmixMultiHCS        h;
  char                 name[200];

  PetscFunctionBegin;
  PetscCall(ImmixMixtureSetSpecies(&mix, d, s, m, x, a));
  PetscCall(ImmixDSMCMultiParamsSetDefaults(&par));
  par.seed       = 20261215;
  par.replicas   = 32;
  par.tau_sample = 100;
  PetscCall(ImmixDSMCMultiRun(&mix, &par, &st));
  PetscCall(ImmixDSMCMultiRealisedMixture(&mix, par.N, &real));
  PetscCall(ImmixMultiHCSCompute(&real, &h));
  for (PetscInt k = 0; k < s; k++) {
    PetscCall(PetscSNPrintf(name, sizeof(name), "%s: T_%" PetscInt_FMT "/T DSMC %.5f +- %.5f vs exact (3 sigma)", label, k + 1, (double)st.T[k], (double)st.T_err[k]));
    CheckClose(name, st.T[k], h.T[k], 0, 3 * st.T_err[k]);
    PetscCall(PetscSNPrintf(name, sizeof(name), "%s: Lambda4_%" PetscInt_FMT " DSMC %.5f +- %.5f vs exact (3 sigma)", label, k + 1, (double)st.Lambda4[k], (double)st.Lambda4_err[k]));
    if (h.fourth_exists) CheckClose(name, st.Lambda4[k], h.Lambda4[k], 0, 3 * st.Lambda4_err[k]);
  }
  PetscCall(PetscSNPrintf(name, sizeof(name), "%s: lambda DSMC %.6f +- %.6f vs exact (3 sigma)", label, (double)st.lambda, (double)st.lambda_err));
  CheckClose(name, st.lambda, h.lambda, 0, 3 * st.lambda_err + 1e-15);
  PetscCall(PetscPrintf(PETSC_COMM_SELF, "%s: %.3g collisions/s\n", label, (double)st.collisions_per_second));
  PetscFunctionReturn(0);
}

int main(int argc, char **argv)
{
  PetscFunctionBeginUser;
  PetscCall(PetscInitialize(&argc, &argv, NULL, NULL));
  {
    const PetscReal m[3] = {1, 2, 5}, x[3] = {0.2, 0.3, 0.5}, a[6] = {0.9, 0.8, 0.7, 0.85, 0.75, 0.6};
    PetscCall(Compare("ternary d = 3", 3, 3, m, x, a));
    PetscCall(Compare("ternary d = 2", 2, 3, m, x, a));
  }
  {
    const PetscReal m[4] = {0.5, 1, 3, 1}, x[4] = {0.1, 0.2, 0.3, 0.4}, a[10] = {0.9, 0.9, 0.8, 0.8, 0.7, 0.9, 0.8, 0.95, 0.85, 0.75};
    PetscCall(Compare("quaternary d = 3", 3, 4, m, x, a));
  }
  {
    const PetscReal m[3] = {1, 2, 5}, x[3] = {0.2, 0.3, 0.5}, a[6] = {1, 1, 1, 1, 1, 1};
    PetscCall(Compare("elastic ternary d = 3", 3, 3, m, x, a));
  }
  PetscCall(PetscFinalize());
  return CheckSummary("test_dsmc_multi");
}
