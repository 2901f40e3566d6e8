/* Small dense linear algebra shared by the layers (include/immix/dense.h). */
#include <immix/dense.h>
#include <immix/mixture.h> /* IMMIX_INF */
#include <gsl/gsl_eigen.h>
#include <gsl/gsl_linalg.h>
#include <gsl/gsl_errno.h>

PetscReal ImmixBinomial(PetscInt n, PetscInt k)
{
  PetscReal r = 1;
  if (k < 0 || n < 0 || k > n) return 0;
  for (PetscInt i = 1; i <= k; i++) r = r * (PetscReal)(n - k + i) / (PetscReal)i;
  return r;
}

PetscErrorCode ImmixEig2(const PetscReal A[2][2], PetscReal re[2], PetscReal *im)
{
  PetscReal h = 0.5 * (A[0][0] - A[1][1]), disc = h * h + A[0][1] * A[1][0], m = 0.5 * (A[0][0] + A[1][1]);

  PetscFunctionBegin;
  if (disc >= 0) {
    PetscReal s = PetscSqrtReal(disc);
    re[0] = m + s;
    re[1] = m - s;
    *im   = 0;
  } else {
    re[0] = re[1] = m;
    *im           = PetscSqrtReal(-disc);
  }
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixEigenvalues(PetscInt n, PetscInt lda, const PetscReal A[], PetscReal re[], PetscReal im[])
{
  gsl_matrix                  *M;
  gsl_vector_complex          *ev;
  gsl_eigen_nonsymm_workspace *w;
  int                          st;

  PetscFunctionBegin;
  if (n == 1) {
    re[0] = A[0];
    im[0] = 0;
    PetscFunctionReturn(0);
  }
  if (n == 2) {
    PetscReal B[2][2] = {{A[0], A[1]}, {A[lda], A[lda + 1]}}, e;
    PetscCall(ImmixEig2(B, re, &e));
    im[0] = e;
    im[1] = -e;
    PetscFunctionReturn(0);
  }
  M  = gsl_matrix_alloc((size_t)n, (size_t)n);
  ev = gsl_vector_complex_alloc((size_t)n);
  w  = gsl_eigen_nonsymm_alloc((size_t)n);
  PetscCheck(M && ev && w, PETSC_COMM_SELF, PETSC_ERR_MEM, "cannot allocate a %" PetscInt_FMT "x%" PetscInt_FMT " eigenproblem", n, n);
  for (PetscInt i = 0; i < n; i++)
    for (PetscInt j = 0; j < n; j++) gsl_matrix_set(M, (size_t)i, (size_t)j, A[i * lda + j]);
  gsl_eigen_nonsymm_params(0, 1, w); /* balance */
  st = gsl_eigen_nonsymm(M, ev, w);
  for (PetscInt k = 0; k < n; k++) {
    re[k] = GSL_REAL(gsl_vector_complex_get(ev, (size_t)k));
    im[k] = GSL_IMAG(gsl_vector_complex_get(ev, (size_t)k));
  }
  gsl_eigen_nonsymm_free(w);
  gsl_vector_complex_free(ev);
  gsl_matrix_free(M);
  PetscCheck(!st, PETSC_COMM_SELF, PETSC_ERR_LIB, "GSL eigensolver failed on a %" PetscInt_FMT "x%" PetscInt_FMT " matrix: %s", n, n, gsl_strerror(st));
  /* sort by decreasing real part (insertion sort: n is small) */
  for (PetscInt k = 1; k < n; k++)
    for (PetscInt l = k; l > 0 && re[l] > re[l - 1]; l--) {
      PetscReal t = re[l];
      re[l]       = re[l - 1];
      re[l - 1]   = t;
      t           = im[l];
      im[l]       = im[l - 1];
      im[l - 1]   = t;
    }
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixDenseLUSolve(PetscInt n, PetscInt lda, const PetscReal A[], const PetscReal b[], PetscReal x[], PetscBool *singular)
{
  gsl_matrix      *M;
  gsl_permutation *P;
  gsl_vector      *bv, *xv;
  int              signum;

  PetscFunctionBegin;
  M  = gsl_matrix_alloc((size_t)n, (size_t)n);
  P  = gsl_permutation_alloc((size_t)n);
  bv = gsl_vector_alloc((size_t)n);
  xv = gsl_vector_alloc((size_t)n);
  PetscCheck(M && P && bv && xv, PETSC_COMM_SELF, PETSC_ERR_MEM, "cannot allocate a %" PetscInt_FMT "x%" PetscInt_FMT " system", n, n);
  for (PetscInt i = 0; i < n; i++) {
    for (PetscInt j = 0; j < n; j++) gsl_matrix_set(M, (size_t)i, (size_t)j, A[i * lda + j]);
    gsl_vector_set(bv, (size_t)i, b[i]);
  }
  gsl_linalg_LU_decomp(M, P, &signum);
  *singular = PETSC_FALSE;
  for (PetscInt k = 0; k < n; k++)
    if (gsl_matrix_get(M, (size_t)k, (size_t)k) == 0) *singular = PETSC_TRUE;
  if (!*singular) gsl_linalg_LU_solve(M, P, bv, xv);
  for (PetscInt k = 0; k < n; k++) x[k] = *singular ? IMMIX_INF : gsl_vector_get(xv, (size_t)k);
  gsl_vector_free(xv);
  gsl_vector_free(bv);
  gsl_permutation_free(P);
  gsl_matrix_free(M);
  PetscFunctionReturn(0);
}
