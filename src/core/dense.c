/* Small dense linear algebra shared by the layers (include/immix/dense.h). */
#include <immix/dense.h>
#include <immix/mixture.h> /* IMMIX_INF */
#include <gsl/gsl_eigen.h>
#include <gsl/gsl_errno.h>

/*@
   ImmixBinomial - the binomial coefficient C(n, k) as a real

   Not collective

   Input Parameters:
+  n - the upper index
-  k - the lower index

   Notes:
   Returns 0 unless 0 <= k <= n; computed as the product of the k ratios (n - k + i)/i.

.seealso: ImmixSpectrumCartesianSize(), ImmixHarmonicDimension()
@*/
PetscReal ImmixBinomial(PetscInt n, PetscInt k)
{
  PetscReal r = 1;
  if (k < 0 || n < 0 || k > n) return 0;
  for (PetscInt i = 1; i <= k; i++) r = r * (PetscReal)(n - k + i) / (PetscReal)i;
  return r;
}

/*@
   ImmixEig2 - the eigenvalues of a real 2x2 matrix, without cancellation

   Not collective

   Input Parameter:
.  A - the matrix

   Output Parameters:
+  re - the real parts, re[0] >= re[1]
-  im - |imaginary part| (0 for a real pair; a complex pair has re[0] = re[1])

   Notes:
   The real pair m +- sqrt(h^2 + a12 a21), h = (a11 - a22)/2, is computed without the
   cancellation of m + sqrt(...) when the off-diagonal product is small: with
   r = sqrt(h^2 + a12 a21), r - |h| = a12 a21/(r + |h|), so for h >= 0
     re[0] = a11 + a12 a21/(h + r),   re[1] = a22 - a12 a21/(h + r),
   and for h < 0 the same with a11 <-> a22.  This is the binary HCS formula (seed eq. 3.7):
   the dominant eigenvalue keeps full relative accuracy as x_i -> 0, where a12 a21 = O(x_i).

.seealso: ImmixEigenvalues(), ImmixTransportEig2()
@*/
PetscErrorCode ImmixEig2(const PetscReal A[2][2], PetscReal re[2], PetscReal *im)
{
  PetscReal h = 0.5 * (A[0][0] - A[1][1]), bc = A[0][1] * A[1][0], disc = h * h + bc;

  PetscFunctionBegin;
  if (disc >= 0) {
    PetscReal r = PetscSqrtReal(disc), c;
    if (h >= 0) {
      c     = h + r > 0 ? bc / (h + r) : 0;
      re[0] = A[0][0] + c;
      re[1] = A[1][1] - c;
    } else {
      c     = bc / (r - h);
      re[0] = A[1][1] + c;
      re[1] = A[0][0] - c;
    }
    *im = 0;
  } else {
    re[0] = re[1] = 0.5 * (A[0][0] + A[1][1]);
    *im           = PetscSqrtReal(-disc);
  }
  PetscFunctionReturn(0);
}

/*@
   ImmixEigenvalues - the eigenvalues of a real n x n matrix, sorted by decreasing real part

   Not collective

   Input Parameters:
+  n - the order
.  lda - the leading dimension (row-major, lda >= n)
-  A - the matrix

   Output Parameters:
+  re - the real parts, length n, decreasing
-  im - the imaginary parts, length n (a complex pair as +e, -e)

   Notes:
   n = 1 directly, n = 2 by ImmixEig2(), otherwise GSL's nonsymmetric eigensolver with
   balancing.

   Errors: PETSC_ERR_MEM if GSL cannot allocate; PETSC_ERR_LIB if the GSL eigensolver fails.

.seealso: ImmixEig2(), ImmixDenseEigenMax()
@*/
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

/* LU with partial pivoting in place (row-major, Doolittle): the first row of largest
   |a_rk| is the pivot, multipliers l_rk = a_rk/a_kk (a division, not a reciprocal
   product); FALSE on an exactly zero pivot */
static PetscBool LUFactor(PetscInt n, PetscReal a[], PetscInt piv[])
{
  for (PetscInt k = 0; k < n; k++) {
    PetscInt p = k;
    for (PetscInt r = k + 1; r < n; r++)
      if (PetscAbsReal(a[r * n + k]) > PetscAbsReal(a[p * n + k])) p = r;
    piv[k] = p;
    if (a[p * n + k] == 0) return PETSC_FALSE;
    if (p != k)
      for (PetscInt c = 0; c < n; c++) {
        PetscReal t  = a[k * n + c];
        a[k * n + c] = a[p * n + c];
        a[p * n + c] = t;
      }
    for (PetscInt r = k + 1; r < n; r++) {
      PetscReal f = a[r * n + k] / a[k * n + k];
      a[r * n + k] = f;
      for (PetscInt c = k + 1; c < n; c++) a[r * n + c] -= f * a[k * n + c];
    }
  }
  return PETSC_TRUE;
}

/* x = A^{-1} x from the factors: row swaps, unit lower (column order), upper (row order) */
static void LUSubstitute(PetscInt n, const PetscReal lu[], const PetscInt piv[], PetscReal x[])
{
  for (PetscInt k = 0; k < n; k++)
    if (piv[k] != k) {
      PetscReal t = x[k];
      x[k]        = x[piv[k]];
      x[piv[k]]   = t;
    }
  for (PetscInt k = 0; k < n; k++)
    for (PetscInt r = k + 1; r < n; r++) x[r] -= lu[r * n + k] * x[k];
  for (PetscInt k = n - 1; k >= 0; k--) {
    PetscReal v = x[k];
    for (PetscInt c = k + 1; c < n; c++) v -= lu[k * n + c] * x[c];
    x[k] = v / lu[k * n + k];
  }
}

/*@
   ImmixDenseSolve - solves A X = B for several right-hand sides by LU with partial pivoting, with the exact 1-norm condition number

   Not collective

   Input Parameters:
+  n - the order
.  A - the matrix, row-major, lda = n
.  nrhs - the number of right-hand sides (0: only the factorisation and cond)
-  B - the right-hand sides one after the other, B[r n + k]

   Output Parameters:
+  X - the solutions, same layout as B (+inf when singular)
.  cond - ||A||_1 ||A^-1||_1, exact from n extra solves (+inf when singular); may be NULL
-  singular - PETSC_TRUE on an exactly zero pivot

   Notes:
   Doolittle LU in place on a copy, the first row of largest |a_rk| as the pivot, multipliers
   by division.  A singular matrix is a flag, not an error: the callers turn it into a
   status (ImmixCoefStatus).

.seealso: ImmixDenseLUSolve(), ImmixTransportSetStatus()
@*/
PetscErrorCode ImmixDenseSolve(PetscInt n, const PetscReal A[], PetscInt nrhs, const PetscReal B[], PetscReal X[], PetscReal *cond, PetscBool *singular)
{
  PetscReal lus[24 * 24], works[24], *lu = lus, *work = works;
  PetscInt  pivs[24], *piv = pivs;

  PetscFunctionBegin;
  if (n > 24) PetscCall(PetscMalloc3(n * n, &lu, n, &work, n, &piv));
  for (PetscInt k = 0; k < n * n; k++) lu[k] = A[k];
  *singular = LUFactor(n, lu, piv) ? PETSC_FALSE : PETSC_TRUE;
  if (*singular) {
    for (PetscInt k = 0; k < n * nrhs; k++) X[k] = IMMIX_INF;
    if (cond) *cond = IMMIX_INF;
  } else {
    for (PetscInt r = 0; r < nrhs; r++) {
      for (PetscInt k = 0; k < n; k++) X[r * n + k] = B[r * n + k];
      LUSubstitute(n, lu, piv, X + r * n);
    }
    if (cond) { /* 1-norm condition ||A||_1 ||A^-1||_1, exact: A^-1 column by column */
      PetscReal na = 0, ni = 0;
      for (PetscInt c = 0; c < n; c++) {
        PetscReal sa = 0, si = 0;
        for (PetscInt r = 0; r < n; r++) {
          sa += PetscAbsReal(A[r * n + c]);
          work[r] = (r == c);
        }
        LUSubstitute(n, lu, piv, work);
        for (PetscInt r = 0; r < n; r++) si += PetscAbsReal(work[r]);
        na = PetscMax(na, sa);
        ni = PetscMax(ni, si);
      }
      *cond = na * ni;
    }
  }
  if (lu != lus) PetscCall(PetscFree3(lu, work, piv));
  PetscFunctionReturn(0);
}

/*@
   ImmixDenseLUSolve - x = A^{-1} b by LU with partial pivoting, for a matrix with a leading dimension

   Not collective

   Input Parameters:
+  n - the order
.  lda - the leading dimension (row-major, lda >= n)
.  A - the matrix
-  b - the right-hand side

   Output Parameters:
+  x - the solution (+inf when singular)
-  singular - PETSC_TRUE when a pivot vanishes exactly

.seealso: ImmixDenseSolve()
@*/
PetscErrorCode ImmixDenseLUSolve(PetscInt n, PetscInt lda, const PetscReal A[], const PetscReal b[], PetscReal x[], PetscBool *singular)
{
  PetscReal as[24 * 24], *a = as;

  PetscFunctionBegin;
  if (n > 24) PetscCall(PetscMalloc1(n * n, &a));
  for (PetscInt i = 0; i < n; i++)
    for (PetscInt j = 0; j < n; j++) a[i * n + j] = A[i * lda + j];
  PetscCall(ImmixDenseSolve(n, a, 1, b, x, NULL, singular));
  if (a != as) PetscCall(PetscFree(a));
  PetscFunctionReturn(0);
}

/*@
   ImmixDenseEigenMax - the eigenvalue of largest real part of a row-major n x n matrix

   Not collective

   Input Parameters:
+  n - the order
-  A - the matrix (lda = n)

   Output Parameters:
+  re - the largest real part
-  im - |imaginary part| of that eigenvalue

   Errors: those of ImmixEigenvalues().

.seealso: ImmixEigenvalues()
@*/
PetscErrorCode ImmixDenseEigenMax(PetscInt n, const PetscReal A[], PetscReal *re, PetscReal *im)
{
  PetscReal ws[2 * 24], *w = ws;

  PetscFunctionBegin;
  if (n > 24) PetscCall(PetscMalloc1(2 * n, &w));
  PetscCall(ImmixEigenvalues(n, n, A, w, w + n));
  *re = w[0];
  *im = PetscAbsReal(w[n]);
  if (w != ws) PetscCall(PetscFree(w));
  PetscFunctionReturn(0);
}

/*@C
   ImmixDenseExpm - the matrix exponential E = exp(A h) of a dense n x n matrix

   Not collective

   Input Parameters:
+  n - the order
.  A - the matrix, row-major
-  h - the time step (any sign)

   Output Parameter:
.  E - exp(A h), row-major (may not alias A)

   Notes:
   Scaling and squaring of the diagonal (6,6) Pade approximant (Golub & Van Loan, Matrix
   Computations, alg. 11.3.1): A h / 2^s has infinity norm <= 1/2, N(X)/D(X) with
   c_j = c_{j-1} (q - j + 1)/(j (2q - j + 1)), q = 6, then s squarings.  Stable for the stiff,
   decaying NS and moment-hierarchy matrices of the spatial comparisons (|A_ij h| ~ 1e4), where
   an explicit ODE method needs ~1e6 steps per unit time.

   Errors: PETSC_ERR_LIB if the Pade denominator is singular (not for a finite A)

.seealso: ImmixDenseSolve()
@*/
PetscErrorCode ImmixDenseExpm(PetscInt n, const PetscReal A[], PetscReal h, PetscReal E[])
{
  PetscReal     *X, *P, *Nm, *Dm, *T, c = 1, nrm = 0;
  PetscInt       sq = 0;
  PetscBool      singular;
  const PetscInt q = 6;

  PetscFunctionBegin;
  PetscCall(PetscMalloc5(n * n, &X, n * n, &P, n * n, &Nm, n * n, &Dm, n * n, &T));
  for (PetscInt i = 0; i < n; i++) { /* infinity norm of A h */
    PetscReal r = 0;
    for (PetscInt j = 0; j < n; j++) r += PetscAbsReal(A[i * n + j] * h);
    nrm = PetscMax(nrm, r);
  }
  while (nrm > 0.5 && sq < 1000) nrm /= 2, sq++;
  for (PetscInt i = 0; i < n * n; i++) X[i] = A[i] * h / PetscPowReal(2.0, (PetscReal)sq);
  for (PetscInt i = 0; i < n * n; i++) P[i] = Nm[i] = Dm[i] = (i % (n + 1) == 0) ? 1 : 0; /* X^0 */
  for (PetscInt j = 1; j <= q; j++) {
    c *= (PetscReal)(q - j + 1) / (PetscReal)(j * (2 * q - j + 1));
    for (PetscInt r = 0; r < n; r++) /* T = X P */
      for (PetscInt s = 0; s < n; s++) {
        PetscReal v = 0;
        for (PetscInt m = 0; m < n; m++) v += X[r * n + m] * P[m * n + s];
        T[r * n + s] = v;
      }
    for (PetscInt i = 0; i < n * n; i++) P[i] = T[i], Nm[i] += c * P[i], Dm[i] += ((j % 2) ? -c : c) * P[i];
  }
  for (PetscInt r = 0; r < n; r++) /* right-hand sides: the columns of N (rows of its transpose) */
    for (PetscInt s = 0; s < n; s++) T[s * n + r] = Nm[r * n + s];
  PetscCall(ImmixDenseSolve(n, Dm, n, T, X, NULL, &singular));
  PetscCheck(!singular, PETSC_COMM_SELF, PETSC_ERR_LIB, "matrix exponential: singular Pade denominator");
  for (PetscInt r = 0; r < n; r++) /* X's row s is column s of E */
    for (PetscInt s = 0; s < n; s++) E[r * n + s] = X[s * n + r];
  for (PetscInt k = 0; k < sq; k++) {
    for (PetscInt r = 0; r < n; r++)
      for (PetscInt s = 0; s < n; s++) {
        PetscReal v = 0;
        for (PetscInt m = 0; m < n; m++) v += E[r * n + m] * E[m * n + s];
        T[r * n + s] = v;
      }
    for (PetscInt i = 0; i < n * n; i++) E[i] = T[i];
  }
  PetscCall(PetscFree5(X, P, Nm, Dm, T));
  PetscFunctionReturn(0);
}
