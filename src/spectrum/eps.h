#ifndef IMMIX_SPECTRUM_EPS_H
#define IMMIX_SPECTRUM_EPS_H
/* private to the spectrum layer: the one SLEPc set-up of its dense nonsymmetric problems */
#include <slepceps.h>

/* EPS on the n x n operator A: NHEP, all n eigenvalues with EPSLAPACK, largest real part
   first, then EPSSetFromOptions (-eps_* apply) */
PetscErrorCode ImmixEPSCreateDense(Mat A, PetscInt n, EPS *eps);

#endif
