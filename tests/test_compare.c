/*
   The comparison layer's NS initial-value response (src/compare/ns_response.c) against
   independent routes: the shear wave and, for mechanically equivalent species, the
   concentration wave are single NS modes (exp(rate tau), docs/spatial.md X.9); in the fig. 3
   gas at x1 = 0.2 the concentration and heat responses equal the same observable of
   exp(A tau) y0 with the matrix exponential computed here by scaling and squaring of a Taylor
   series (no ODE); the fitted rate of a pure exponential is its exponent; the critical shear
   wave number is the closed form of X.6; bad times refused.
*/
#include <immix.h>
#include <immix/compare.h>
#include <immix/spatial.h>
#include "check.h"

/* exp(A t) for an n x n matrix (n <= 4): scaling and squaring of the degree-20 Taylor series */
static void Expm(PetscInt n, const PetscReal A[], PetscReal t, PetscReal E[])
{
  PetscReal M[16], T[16], S[16], nrm = 0;
  PetscInt  sq = 0;
  for (PetscInt i = 0; i < n * n; i++) nrm = PetscMax(nrm, PetscAbsReal(A[i] * t));
  while (nrm * n > 0.5) nrm /= 2, sq++;
  for (PetscInt i = 0; i < n * n; i++) M[i] = A[i] * t / PetscPowRealInt(2, sq);
  for (PetscInt i = 0; i < n * n; i++) E[i] = T[i] = (i % (n + 1) == 0);
  for (PetscInt k = 1; k <= 20; k++) { /* T = T M / k, E += T */
    for (PetscInt r = 0; r < n; r++)
      for (PetscInt c = 0; c < n; c++) {
        S[r * n + c] = 0;
        for (PetscInt q = 0; q < n; q++) S[r * n + c] += T[r * n + q] * M[q * n + c];
      }
    for (PetscInt i = 0; i < n * n; i++) E[i] += (T[i] = S[i] / k);
  }
  for (PetscInt s = 0; s < sq; s++) {
    for (PetscInt r = 0; r < n; r++)
      for (PetscInt c = 0; c < n; c++) {
        S[r * n + c] = 0;
        for (PetscInt q = 0; q < n; q++) S[r * n + c] += E[r * n + q] * E[q * n + c];
      }
    for (PetscInt i = 0; i < n * n; i++) E[i] = S[i];
  }
}

static PetscErrorCode Setup(ImmixContext ctx, PetscInt d, PetscReal mu, PetscReal x1, PetscReal a11, PetscReal a22, PetscReal a12, ImmixMixture *mix, ImmixDSMCSpatialTheory *th)
{
  PetscFunctionBegin;
  PetscCall(ImmixMixtureSetValues(mix, d, mu, x1, a11, a22, a12));
  PetscCall(ImmixMixtureSetContext(mix, ctx));
  PetscCall(ImmixDSMCSpatialTheoryCompute(mix, th));
  PetscFunctionReturn(0);
}

static PetscErrorCode BadTimes(void *p)
{
  ImmixDSMCSpatialTheory *th = (ImmixDSMCSpatialTheory *)((void **)p)[1];
  const ImmixMixture     *mix = (const ImmixMixture *)((void **)p)[0];
  PetscReal               t[2] = {2, 1}, a[2];
  return ImmixDSMCSpatialTheoryResponse(mix, th, IMMIX_DSMCS_HEAT, 0.2, 2, t, a);
}

int main(int argc, char **argv)
{
  ImmixContext           ctx;
  ImmixMixture           mix;
  ImmixDSMCSpatialTheory th;
  PetscReal              t[61], a[61], rate, fit, worst;
  PetscBool              ok;
  char                   name[256];

  PetscFunctionBeginUser;
  PetscCall(PetscInitialize(&argc, &argv, NULL, NULL));
  PetscCall(ImmixContextCreate(PETSC_COMM_SELF, &ctx));
  for (PetscInt i = 0; i <= 60; i++) t[i] = 0.5 * i;
  /* mechanically equivalent species: the concentration wave is the decoupled diffusion mode */
  PetscCall(Setup(ctx, 3, 1, 0.5, 0.9, 0.9, 0.9, &mix, &th));
  for (PetscInt m = 1; m <= 2; m++) {
    const PetscReal k = 2 * PETSC_PI * m / 50;
    PetscCall(ImmixDSMCSpatialTheoryRate(&mix, &th, IMMIX_DSMCS_CONCENTRATION, k, &rate));
    PetscCall(ImmixDSMCSpatialTheoryResponse(&mix, &th, IMMIX_DSMCS_CONCENTRATION, k, 61, t, a));
    worst = 0;
    for (PetscInt i = 0; i <= 60; i++) worst = PetscMax(worst, PetscAbsReal(a[i] / PetscExpReal(rate * t[i]) - 1));
    PetscCall(PetscSNPrintf(name, sizeof(name), "equivalent species, k l = %.4f: concentration response = exp(rate tau), rate %.6g (max rel. dev. %.1e over tau 0-30)", (double)k, (double)rate, (double)worst));
    CheckTrue(name, worst < 1e-9);
    PetscCall(ImmixDSMCSpatialTheoryResponseRate(&mix, &th, IMMIX_DSMCS_CONCENTRATION, k, 0.5, 2, 40, &fit, &ok));
    PetscCall(PetscSNPrintf(name, sizeof(name), "equivalent species, k l = %.4f: the fitted rate of the response is the eigenvalue (%.10g vs %.10g)", (double)k, (double)fit, (double)rate));
    CheckTrue(name, ok && PetscAbsReal(fit / rate - 1) < 1e-8);
  }
  /* the fig. 3 gas at x1 = 0.2: coupled modes, against exp(A tau) y0 */
  PetscCall(Setup(ctx, 2, 2, 0.2, 0.9, 0.6, 0.9, &mix, &th));
  CheckTrue("fig. 3 gas x1 = 0.2: the theory exists", th.ok);
  for (PetscInt w = 0; w < 2; w++) {
    const ImmixDSMCSpatialWave wave = w ? IMMIX_DSMCS_HEAT : IMMIX_DSMCS_CONCENTRATION;
    const PetscReal            k    = 0.25, x1 = mix.x1, x2 = 1 - x1, T1 = th.hcs.p1_over_x1, T2 = (1 - x1 * T1) / x2, d = mix.d;
    PetscReal                  A[16], E[16], y0[4] = {0, 0, 0, 0};
    PetscInt                   n;
    PetscCall(ImmixSpatialNavierStokesMatrix(&mix, &th.tr, IMMIX_SPATIAL_LONGITUDINAL, k, &n, A));
    if (!w) y0[0] = x1 * x2, y0[2] = x1 * x2 * (T1 - T2); /* SD.4 concentration: delta x1, pi */
    else y0[1] = -1;                                     /* SD.4 heat: rn = -A, theta = A */
    PetscCall(ImmixDSMCSpatialTheoryResponse(&mix, &th, wave, k, 61, t, a));
    worst = 0;
    for (PetscInt i = 0; i <= 60; i++) {
      PetscReal y[4] = {0, 0, 0, 0}, obs, obs0;
      Expm(n, A, t[i], E);
      for (PetscInt r = 0; r < n; r++)
        for (PetscInt c = 0; c < n; c++) y[r] += E[r * n + c] * y0[c];
      obs  = w ? (d / (d + 2)) * y[2] - y[1] : y[0] / (x1 * x2);
      obs0 = w ? (d / (d + 2)) * y0[2] - y0[1] : y0[0] / (x1 * x2);
      worst = PetscMax(worst, PetscAbsReal(a[i] - obs / obs0));
    }
    PetscCall(PetscSNPrintf(name, sizeof(name), "fig. 3 gas x1 = 0.2, %s wave, k l = 0.25: response = observable of exp(A tau) y0 (max abs. dev. %.1e over tau 0-30)", w ? "heat" : "concentration", (double)worst));
    CheckTrue(name, worst < 1e-8);
  }
  /* the shear wave is one mode; the fit of an exponential is its exponent */
  {
    PetscReal A[16];
    PetscInt  n;
    PetscCall(ImmixSpatialNavierStokesMatrix(&mix, &th.tr, IMMIX_SPATIAL_TRANSVERSE, 0.3, &n, A));
    PetscCall(ImmixDSMCSpatialTheoryResponseRate(&mix, &th, IMMIX_DSMCS_SHEAR, 0.3, 0.5, 1, 30, &fit, &ok));
    PetscCall(PetscSNPrintf(name, sizeof(name), "shear wave: fitted response rate %.12g = A_00 %.12g (X.6)", (double)fit, (double)A[0]));
    CheckTrue(name, ok && PetscAbsReal(fit - A[0]) <= 1e-12 * PetscAbsReal(A[0]));
    PetscCall(ImmixDSMCSpatialTheoryResponseRate(&mix, &th, IMMIX_DSMCS_SHEAR, 0.3, 0.5, 1, 2, &fit, &ok));
    CheckTrue("a window of 2 samples gives no rate (ok FALSE, +inf)", !ok && PetscIsInfReal(fit));
  }
  { /* the shear instability: s(k) = -eta mbar k^2/(2 rho) - lambda/2 (X.6, SD.8) vanishes at
       k_c = sqrt(-lambda rho/(eta mbar)); the longitudinal k_c comes from another sector */
    const PetscReal kc = PetscSqrtReal(-th.hcs.lambda * mix.rho / (th.tr.eta * mix.mbar));
    PetscCall(PetscSNPrintf(name, sizeof(name), "fig. 3 gas x1 = 0.2: critical shear wave number %.10g = sqrt(-lambda rho/(eta mbar)) = %.10g", (double)th.kc_shear, (double)kc));
    CheckTrue(name, PetscAbsReal(th.kc_shear / kc - 1) < 1e-9 && th.kc_long != th.kc_shear);
  }
  {
    void          *p[2] = {&mix, &th};
    PetscErrorCode err;
    PetscCall(PetscPushErrorHandler(PetscReturnErrorHandler, NULL));
    err = BadTimes(p);
    PetscCall(PetscPopErrorHandler());
    CheckTrue("decreasing times: PETSC_ERR_ARG_OUTOFRANGE", err == PETSC_ERR_ARG_OUTOFRANGE);
  }
  PetscCall(ImmixContextDestroy(&ctx));
  PetscCall(PetscFinalize());
  return CheckSummary("test_compare");
}
