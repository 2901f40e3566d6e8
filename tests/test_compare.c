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
  /* the ordered phase (mu = 15, x1 = 1e-2): a stiff NS matrix (kappa + L ~ -1e3); the response at
     the samples of a run (dt 0.1, tau 0-20) against exp(A 0.1)^i y0 of the Taylor series above
     (an explicit ODE method needed ~1e6 steps per tau here); the NS modes grow there as
     exp(5.8 tau) while oscillating at 82/tau, so the deviation is relative to max(1, |a|) */
  {
    ImmixMixture           mo;
    ImmixDSMCSpatialTheory to;
    PetscReal              A[16], E[16], y0[4] = {0, 0, 0, 0}, ts[201], as[201], wmax = 0, big = 0;
    PetscInt               n;
    PetscCall(Setup(ctx, 2, 15, 1e-2, 0.9, 0.6, 0.9, &mo, &to));
    {
      const PetscReal x1 = mo.x1, x2 = 1 - x1, T1 = to.hcs.p1_over_x1, T2 = (1 - x1 * T1) / x2, k = 0.9;
      PetscCall(ImmixSpatialNavierStokesMatrix(&mo, &to.tr, IMMIX_SPATIAL_LONGITUDINAL, k, &n, A));
      for (PetscInt i = 0; i < n * n; i++) big = PetscMax(big, PetscAbsReal(A[i]));
      y0[0] = x1 * x2, y0[2] = x1 * x2 * (T1 - T2);
      for (PetscInt i = 0; i <= 200; i++) ts[i] = 0.1 * i;
      PetscCall(ImmixDSMCSpatialTheoryResponse(&mo, &to, IMMIX_DSMCS_CONCENTRATION, k, 201, ts, as));
      { /* the reference propagates sample to sample with the Taylor exponential of A 0.1 */
        PetscReal y[4], z[4];
        for (PetscInt r = 0; r < n; r++) y[r] = y0[r];
        Expm(n, A, 0.1, E);
        for (PetscInt i = 1; i <= 200; i++) {
          for (PetscInt r = 0; r < n; r++) {
            z[r] = 0;
            for (PetscInt c = 0; c < n; c++) z[r] += E[r * n + c] * y[c];
          }
          for (PetscInt r = 0; r < n; r++) y[r] = z[r];
          wmax = PetscMax(wmax, PetscAbsReal(as[i] - y[0] / y0[0]) / PetscMax(1, PetscAbsReal(y[0] / y0[0])));
        }
      }
    }
    PetscCall(PetscSNPrintf(name, sizeof(name), "ordered phase mu = 15, x1 = 1e-2, k l = 0.9 (max |A_ij| = %.3g): concentration response = observable of exp(A tau) y0 (max deviation relative to max(1, |a|) %.1e over tau 0-20)", (double)big, (double)wmax));
    /* tolerance: the two exponentials of A 0.1 (||A 0.1|| ~ 8e3: 2^14 scaling, 14 squarings of a
       non-normal matrix) differ by 2.3e-8 relative (measured); 1e-6 still catches any wrong term of
       either approximant, which the squarings amplify far beyond it */
    CheckTrue(name, big > 100 && wmax < 1e-6);
  }
  /* mu = 15, x1 = 1e-3 at k l = 0.4475 (the box of 0.8 L_c): the NS response grows as exp(29 tau)
     and overflows; it is +inf from there on, never NaN, and its fitted rate is "no rate" */
  {
    ImmixMixture           mo;
    ImmixDSMCSpatialTheory to;
    PetscReal              ts[401], as[401], r;
    PetscInt               nnan = 0, ninf = 0;
    PetscBool              okr;
    PetscCall(Setup(ctx, 2, 15, 1e-3, 0.9, 0.6, 0.9, &mo, &to));
    for (PetscInt i = 0; i <= 400; i++) ts[i] = 0.1 * i;
    PetscCall(ImmixDSMCSpatialTheoryResponse(&mo, &to, IMMIX_DSMCS_CONCENTRATION, 0.4475, 401, ts, as));
    for (PetscInt i = 0; i <= 400; i++) nnan += PetscIsNanReal(as[i]) ? 1 : 0, ninf += PetscIsInfReal(as[i]) ? 1 : 0;
    PetscCall(ImmixDSMCSpatialTheoryResponseRate(&mo, &to, IMMIX_DSMCS_CONCENTRATION, 0.4475, 0.1, 10, 400, &r, &okr));
    PetscCall(PetscSNPrintf(name, sizeof(name), "ordered phase mu = 15, x1 = 1e-3, k l = 0.4475, tau 0-40: the overflowing NS response is +inf at %d samples, NaN at %d; its fit over tau 1-40 gives no rate", (int)ninf, (int)nnan));
    CheckTrue(name, nnan == 0 && ninf > 0 && !okr && PetscIsInfReal(r));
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
