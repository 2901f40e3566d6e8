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
   The linear ODE is integrated with GSL's rk8pd (relative tolerance 1e-12).
*/
#include "compareimpl.h"
#include <immix/spatial.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include <gsl/gsl_fit.h>

typedef struct {
  PetscInt  n;
  PetscReal A[16];
} Lin;

static int Rhs(double t, const double y[], double f[], void *p)
{
  const Lin *l = (const Lin *)p;
  for (PetscInt i = 0; i < l->n; i++) {
    f[i] = 0;
    for (PetscInt j = 0; j < l->n; j++) f[i] += l->A[i * l->n + j] * y[j];
  }
  return GSL_SUCCESS;
}

/*@C
   ImmixDSMCSpatialTheoryResponse - the Navier-Stokes response a(tau)/a(0) of the observable of
   a wave imposed as immix dsmc-spatial imposes it, with every coupled NS mode

   Input: mix - the binary mixture; th - its theory (ImmixDSMCSpatialTheoryCompute, th->ok);
          w - the wave; k - wave number (units 1/l); nt, t[] - times after the wave (tau,
          increasing, >= 0)
   Output: a[] - the observable relative to its initial value; +inf where the theory does not
           exist (!th->ok, or w none)

   Errors: PETSC_ERR_ARG_OUTOFRANGE for decreasing or negative times; PETSC_ERR_LIB if the ODE
   integration fails

.seealso: ImmixDSMCSpatialTheoryResponseRate(), ImmixDSMCSpatialTheoryRate() (the eigenvalue only)
@*/
PetscErrorCode ImmixDSMCSpatialTheoryResponse(const ImmixMixture *mix, const ImmixDSMCSpatialTheory *th, ImmixDSMCSpatialWave w, PetscReal k, PetscInt nt, const PetscReal t[], PetscReal a[])
{
  Lin       lin;
  double    y[4] = {0, 0, 0, 0}, tc = 0, a0;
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
      gsl_odeiv2_system  sys = {Rhs, NULL, (size_t)lin.n, &lin};
      gsl_odeiv2_driver *drv = gsl_odeiv2_driver_alloc_y_new(&sys, gsl_odeiv2_step_rk8pd, 1e-3, 1e-12, 0);
      int                st  = GSL_SUCCESS;
      PetscCheck(drv, PETSC_COMM_SELF, PETSC_ERR_MEM, "NS response: no GSL ODE driver");
      for (PetscInt i = 0; i < nt && st == GSL_SUCCESS; i++) {
        if (t[i] > tc) st = gsl_odeiv2_driver_apply(drv, &tc, t[i], y);
        a[i] = OBS(y) / a0;
      }
      gsl_odeiv2_driver_free(drv);
      PetscCheck(st == GSL_SUCCESS, PETSC_COMM_SELF, PETSC_ERR_LIB, "NS response: GSL's ODE driver failed (%s) at k l = %g", gsl_strerror(st), (double)k);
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
