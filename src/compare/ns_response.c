/*
   The Navier-Stokes initial-value response of the wave observables of the spatially resolved
   DSMC (docs/dsmc_spatial.md sect. 5; include/immix/compare.h).  The DSMC imposes a wave
   (SD.4) that is not an eigenvector of the Navier-Stokes matrix X.7 and fits ln a(tau) over a
   window (SD.6).  Compared like with like, the prediction is the linear NS evolution of the
   same observable from the same initial state, with every coupled mode, fitted the same way:
     shear: the transverse sector is one mode (X.6): a(tau)/a(0) = exp(A_00 tau);
     concentration: positions redrawn at uniform n with delta x1 = x1 x2 A S and the HCS
       partial temperatures kept, so pi(0) = x1 x2 A (T1 - T2)/T (variables (x1, rn, pi, W) of
       ImmixSpatialNavierStokesMatrix); observable delta n1/n1 - delta n2/n2 = delta x1/(x1 x2);
     heat: isobaric, rn(0) = -A, theta(0) = A (pi = 0); observable the entropy wave
       (d/(d+2)) pi - rn (SD.5).
   The linear ODE y' = A y is propagated exactly between samples, y(t + h) = exp(A h) y(t), with
   exp(A h) from ImmixDenseExpm (scaling and squaring of the (6,6) Pade approximant): in the ordered phase the NS matrix is stiff (|A_ij| ~ 1e5
   at k l ~ 1), where an explicit ODE method needs ~1e6 steps per tau.
*/
#include "compareimpl.h"
#include <immix/spatial.h>
#include <immix/dense.h>
#include <gsl/gsl_fit.h>

typedef struct {
  PetscInt  n;
  PetscReal A[16];
} Lin;

/*@C
   ImmixDSMCSpatialTheoryResponse - the Navier-Stokes response a(tau)/a(0) of the observable of
   a wave imposed as immix dsmc-spatial imposes it, with every coupled NS mode

   Input: mix - the binary mixture; th - its theory (ImmixDSMCSpatialTheoryCompute, th->ok);
          w - the wave; k - wave number (units 1/l); nt, t[] - times after the wave (tau,
          increasing, >= 0)
   Output: a[] - the observable relative to its initial value; +inf where the theory does not
           exist (!th->ok, or w none) and where the response overflows (it grows explosively in
           the ordered phase, e.g. Re lambda = +29 at k l = 0.45 for mu = 15, x1 = 1e-3)

   Errors: PETSC_ERR_ARG_OUTOFRANGE for decreasing or negative times; PETSC_ERR_LIB if the Pade
   denominator of ImmixDenseExpm is singular

.seealso: ImmixDSMCSpatialTheoryResponseRate(), ImmixDSMCSpatialTheoryRate() (the eigenvalue only)
@*/
PetscErrorCode ImmixDSMCSpatialTheoryResponse(const ImmixMixture *mix, const ImmixDSMCSpatialTheory *th, ImmixDSMCSpatialWave w, PetscReal k, PetscInt nt, const PetscReal t[], PetscReal a[])
{
  Lin       lin;
  PetscReal y[4] = {0, 0, 0, 0}, tc = 0, a0;
  PetscBool conc = (PetscBool)(w == IMMIX_DSMCS_CONCENTRATION);

  PetscFunctionBegin;
  for (PetscInt i = 0; i < nt; i++) PetscCheck(t[i] >= 0 && (i == 0 || t[i] >= t[i - 1]), PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "NS response: times must be >= 0 and increasing (t[%" PetscInt_FMT "] = %g)", i, (double)t[i]);
  for (PetscInt i = 0; i < nt; i++) a[i] = IMMIX_INF;
  if (!th->ok || w == IMMIX_DSMCS_NONE) PetscFunctionReturn(0);
  if (w == IMMIX_DSMCS_SHEAR) { /* X.6: one mode */
    PetscCall(ImmixSpatialNavierStokesMatrix(mix, &th->tr, IMMIX_SPATIAL_TRANSVERSE, k, &lin.n, lin.A));
    for (PetscInt i = 0; i < nt; i++) a[i] = PetscExpReal(lin.A[0] * t[i]);
    PetscFunctionReturn(0);
  }
  {
    const double x1 = mix->x1, x2 = 1 - x1, T1 = th->hcs.p1_over_x1, T2 = (1 - x1 * T1) / x2, d = (double)mix->d;
    PetscCall(ImmixSpatialNavierStokesMatrix(mix, &th->tr, IMMIX_SPATIAL_LONGITUDINAL, k, &lin.n, lin.A));
    if (conc) y[0] = x1 * x2, y[2] = x1 * x2 * (T1 - T2);
    else y[1] = -1;
#define OBS(v) (conc ? (v)[0] / (x1 * x2) : (d / (d + 2)) * (v)[2] - (v)[1])
    a0 = OBS(y);
    {
      PetscReal E[16], h = -1, z[4];
      for (PetscInt i = 0; i < nt; i++) {
        if (t[i] > tc) {
          if (PetscAbsReal((t[i] - tc) - h) > 1e-14 * (t[i] - tc)) { /* a new step: its exponential */
            h = t[i] - tc;
            PetscCall(ImmixDenseExpm(lin.n, lin.A, h, E));
          }
          for (PetscInt r = 0; r < lin.n; r++) {
            z[r] = 0;
            for (PetscInt c = 0; c < lin.n; c++) z[r] += E[r * lin.n + c] * y[c];
          }
          for (PetscInt r = 0; r < lin.n; r++) y[r] = z[r];
          tc = t[i];
        }
        a[i] = OBS(y) / a0;
        if (PetscIsInfOrNanReal(a[i])) a[i] = IMMIX_INF; /* overflow of a growing NS response (ordered phase: Re lambda ~ 30) */
      }
    }
#undef OBS
  }
  PetscFunctionReturn(0);
}

/*@C
   ImmixDSMCSpatialTheoryResponseRate - the rate the DSMC's fit would give for the NS response:
   the least-squares slope of ln a over the samples i = i0..i1 at tau = i dt (the estimator of
   ImmixDSMCSpatialFitRate applied to ImmixDSMCSpatialTheoryResponse)

   Output: rate (units nu); *ok FALSE (rate +inf) where the theory does not exist, the window
           has fewer than 3 samples or the response is not positive in it

.seealso: ImmixDSMCSpatialTheoryResponse(), ImmixDSMCSpatialFitRate()
@*/
PetscErrorCode ImmixDSMCSpatialTheoryResponseRate(const ImmixMixture *mix, const ImmixDSMCSpatialTheory *th, ImmixDSMCSpatialWave w, PetscReal k, PetscReal dt, PetscInt i0, PetscInt i1, PetscReal *rate, PetscBool *ok)
{
  const PetscInt n = i1 - i0 + 1;
  PetscReal     *t, *a;

  PetscFunctionBegin;
  *rate = IMMIX_INF;
  *ok   = PETSC_FALSE;
  if (n < 3 || i0 < 0 || !(dt > 0) || !th->ok) PetscFunctionReturn(0);
  PetscCall(PetscMalloc2(n, &t, n, &a));
  for (PetscInt i = 0; i < n; i++) t[i] = (i0 + i) * dt;
  PetscCall(ImmixDSMCSpatialTheoryResponse(mix, th, w, k, n, t, a));
  PetscCall(ImmixCompareFitLogSlope(n, t, a, rate, ok));
  PetscCall(PetscFree2(t, a));
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixCompareFitLogSlope(PetscInt n, const PetscReal t[], const PetscReal a[], PetscReal *rate, PetscBool *ok)
{
  double *x, *y, c0, c1, c00, c01, c11, ss;

  PetscFunctionBegin;
  *rate = IMMIX_INF;
  *ok   = (PetscBool)(n >= 3);
  if (!*ok) PetscFunctionReturn(0);
  PetscCall(PetscMalloc2(n, &x, n, &y));
  for (PetscInt i = 0; i < n; i++) {
    if (!(a[i] > 0) || PetscIsInfReal(a[i])) *ok = PETSC_FALSE;
    x[i] = (double)t[i];
    y[i] = *ok ? log((double)a[i]) : 0;
  }
  if (*ok) {
    gsl_fit_linear(x, 1, y, 1, (size_t)n, &c0, &c1, &c00, &c01, &c11, &ss);
    *rate = c1;
  }
  PetscCall(PetscFree2(x, y));
  PetscFunctionReturn(0);
}
