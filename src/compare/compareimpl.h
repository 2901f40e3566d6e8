#ifndef IMMIX_COMPAREIMPL_H
#define IMMIX_COMPAREIMPL_H
/* Private to the comparison layer (src/compare/). */
#include <immix/compare.h>

/* the estimator of ImmixDSMCSpatialFitRate applied to a theory curve: the least-squares slope
   of ln a[i] against t[i], i < n (*ok FALSE and rate +inf for n < 3 or any a <= 0 or inf) */
PetscErrorCode ImmixCompareFitLogSlope(PetscInt n, const PetscReal t[], const PetscReal a[], PetscReal *rate, PetscBool *ok);

#endif
