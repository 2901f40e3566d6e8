#ifndef IMMIX_DSMC_ESTIMATORS_H
#define IMMIX_DSMC_ESTIMATORS_H
/*
   Estimators over DSMC results (src/dsmc/estimators.c): the fits the commands report, in the
   library so that the Python module and the examples make the same ones.
*/
#include <petscsys.h>

/* y ~ x^(-a) by least squares of ln y on ln x: weighted by 1/(yerr/y)^2 (gsl_fit_wlinear; chi2
   per degree of freedom, 0 for two points), or unweighted when yerr is NULL (gsl_fit_linear) */
PetscErrorCode ImmixDSMCPowerLawFit(PetscInt n, const double x[], const double y[], const double yerr[], double *a, double *aerr, double *chi2dof);
/* v(k) = v0 + c k^2 from values v with errors verr at k^2 (weights 1/verr^2, SD.9) */
PetscErrorCode ImmixDSMCExtrapolateK0(PetscInt n, const double k2[], const double v[], const double verr[], double *v0, double *v0err, double *c, double *chi2);

#endif
