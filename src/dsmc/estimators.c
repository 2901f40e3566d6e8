/*
   Estimators over DSMC results (include/immix/dsmc_estimators.h): the x1-scaling fit of the
   homogeneous DSMC's D and the k -> 0 extrapolation of the spatial DSMC's coefficients (SD.9).
   Moved from the program (src/app) with their gsl_fit calls unchanged.
*/
#include <immix/dsmc_estimators.h>
#include <math.h>
#include <gsl/gsl_fit.h>

/*@
   ImmixDSMCPowerLawFit - fits y ~ x^(-a) by least squares of ln y on ln x

   Not collective

   Input Parameters:
+  n - the number of points (at least 2)
.  x - the abscissae (> 0)
.  y - the values (> 0)
-  yerr - their standard errors (weights 1/(yerr/y)^2 on ln y), or NULL: unweighted

   Output Parameters:
+  a - the exponent
.  aerr - its standard error (weighted fit; the unweighted one: from the residuals)
-  chi2dof - chi^2/(n - 2) of the weighted fit (0 for n = 2); the residual sum of squares
             over n - 2 for the unweighted one

   Notes:
   gsl_fit_wlinear, gsl_fit_linear.  Used by immix dsmc for D_D0 ~ x1^(-a) over an x1 sweep.

.seealso: ImmixDSMCExtrapolateK0()
@*/
PetscErrorCode ImmixDSMCPowerLawFit(PetscInt n, const double x[], const double y[], const double yerr[], double *a, double *aerr, double *chi2dof)
{
  double *lx, *ly, *w = NULL, c0, c1, c00, c01, c11, chi2;

  PetscFunctionBegin;
  PetscCheck(n >= 2, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "power-law fit: %" PetscInt_FMT " points, at least 2 needed", n);
  PetscCall(PetscMalloc3(n, &lx, n, &ly, n, &w));
  for (PetscInt i = 0; i < n; i++) {
    lx[i] = log(x[i]);
    ly[i] = log(y[i]);
    if (yerr) w[i] = 1.0 / PetscSqr(yerr[i] / y[i]);
  }
  if (yerr) gsl_fit_wlinear(lx, 1, w, 1, ly, 1, (size_t)n, &c0, &c1, &c00, &c01, &c11, &chi2);
  else gsl_fit_linear(lx, 1, ly, 1, (size_t)n, &c0, &c1, &c00, &c01, &c11, &chi2);
  *a       = -c1;
  *aerr    = sqrt(c11);
  *chi2dof = n > 2 ? chi2 / (n - 2) : 0.0;
  PetscCall(PetscFree3(lx, ly, w));
  PetscFunctionReturn(0);
}

/*@
   ImmixDSMCExtrapolateK0 - extrapolates a coefficient measured at several wave numbers to k = 0: v(k) = v0 + c k^2

   Not collective

   Input Parameters:
+  n - the number of wave numbers (at least 2)
.  k2 - their squares k^2
.  v - the measured coefficients
-  verr - their standard errors (weights 1/verr^2)

   Output Parameters:
+  v0 - the value at k = 0
.  v0err - its standard error
.  c - the k^2 coefficient
-  chi2 - the weighted sum of squared residuals

   Notes:
   Weighted least squares, gsl_fit_wlinear (docs/dsmc_spatial.md SD.9).

.seealso: ImmixDSMCPowerLawFit(), ImmixDSMCSpatialCoefficient()
@*/
PetscErrorCode ImmixDSMCExtrapolateK0(PetscInt n, const double k2[], const double v[], const double verr[], double *v0, double *v0err, double *c, double *chi2)
{
  double *w, c00, c01, c11;

  PetscFunctionBegin;
  PetscCheck(n >= 2, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "k -> 0 extrapolation: %" PetscInt_FMT " wave numbers, at least 2 needed", n);
  PetscCall(PetscMalloc1(n, &w));
  for (PetscInt i = 0; i < n; i++) w[i] = 1 / (verr[i] * verr[i]);
  gsl_fit_wlinear(k2, 1, w, 1, v, 1, (size_t)n, v0, c, &c00, &c01, &c11, chi2);
  *v0err = sqrt(c00);
  PetscCall(PetscFree(w));
  PetscFunctionReturn(0);
}
