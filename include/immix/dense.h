#ifndef IMMIX_DENSE_H
#define IMMIX_DENSE_H
/*
   Small dense linear algebra (GSL), the one implementation the layers share: systems and
   eigenvalues of the s x s (or few-s x few-s) matrices of the moment hierarchy.
   Matrices are row-major with leading dimension lda >= n.
*/
#include <petscsys.h>

/* binomial coefficient C(n, k) as a real; 0 unless 0 <= k <= n */
PetscReal      ImmixBinomial(PetscInt n, PetscInt k);
/* eigenvalues of a real 2x2 matrix, re[0] >= re[1] in real part; im = |imag| (0 if real) */
PetscErrorCode ImmixEig2(const PetscReal A[2][2], PetscReal re[2], PetscReal *im);
/* eigenvalues of a real n x n matrix, sorted by decreasing real part (n = 2: ImmixEig2) */
PetscErrorCode ImmixEigenvalues(PetscInt n, PetscInt lda, const PetscReal A[], PetscReal re[], PetscReal im[]);
/* x = A^{-1} b by LU with partial pivoting; *singular (x = inf) when a pivot vanishes */
PetscErrorCode ImmixDenseLUSolve(PetscInt n, PetscInt lda, const PetscReal A[], const PetscReal b[], PetscReal x[], PetscBool *singular);

#endif
