#ifndef IMMIX_DENSE_H
#define IMMIX_DENSE_H
/*
   Small dense linear algebra (LU with partial pivoting; GSL for the eigenvalues), the one implementation the layers share: systems and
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
/* the largest real part of the eigenvalues of a row-major n x n matrix (lda = n), im = |imag| of that eigenvalue */
PetscErrorCode ImmixDenseEigenMax(PetscInt n, const PetscReal A[], PetscReal *re, PetscReal *im);
/* LU solve (partial pivoting) of nrhs right-hand sides stored one after the other (B[r*n + k]) with a
   row-major n x n A (lda = n); the 1-norm condition cond = ||A||_1 ||A^-1||_1 (exact, n
   extra solves) when cond != NULL; *singular (X = inf, cond = inf) on an exactly zero pivot */
PetscErrorCode ImmixDenseSolve(PetscInt n, const PetscReal A[], PetscInt nrhs, const PetscReal B[], PetscReal X[], PetscReal *cond, PetscBool *singular);
/* x = A^{-1} b by LU with partial pivoting; *singular (x = inf) when a pivot vanishes */
PetscErrorCode ImmixDenseLUSolve(PetscInt n, PetscInt lda, const PetscReal A[], const PetscReal b[], PetscReal x[], PetscBool *singular);
/* E = exp(A h), n x n row-major: scaling and squaring of the (6,6) Pade approximant */
PetscErrorCode ImmixDenseExpm(PetscInt n, const PetscReal A[], PetscReal h, PetscReal E[]);

#endif
