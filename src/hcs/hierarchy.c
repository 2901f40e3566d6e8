/*
   Isotropic moment hierarchy of the HCS, any degree (see include/immix/hierarchy.h).

   Everything comes from ImmixCollisionMomentIsotropic: no closed form of the paper is
   used here, so tests/test_hierarchy.c can compare degree 2 and 4 with the HCS module
   (src/hcs/hcs.c) and with the paper's eqs. 3.4-3.7, 3.12-3.17, 3.26.
*/
#include <immix/hierarchy.h>
#include <immix/moments.h>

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

/* dominant eigenpair of the second-degree matrix K (K01 = x1 q01 may vanish): the
   eigenvector is formed without cancellation (see docs/spectrum.md, "HCS moments") */
static PetscErrorCode DominantPair(const PetscReal K[2][2], PetscReal *lam, PetscReal *other, PetscReal v[2])
{
  PetscReal h = 0.5 * (K[0][0] - K[1][1]), s = PetscSqrtReal(h * h + K[0][1] * K[1][0]);

  PetscFunctionBegin;
  PetscCheck(h * h + K[0][1] * K[1][0] >= 0, PETSC_COMM_SELF, PETSC_ERR_PLIB, "second-degree HCS matrix has complex eigenvalues");
  *lam   = 0.5 * (K[0][0] + K[1][1]) + s;
  *other = 0.5 * (K[0][0] + K[1][1]) - s;
  if (h >= 0) { /* species 1 dominates K00: v = (1, K10/(h + s)) */
    v[0] = 1;
    v[1] = (h + s) > 0 ? K[1][0] / (h + s) : 0;
  } else { /* v = (K01/(s - h), 1) */
    v[0] = K[0][1] / (s - h);
    v[1] = 1;
  }
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixHierarchyCompute(const ImmixMixture *mix, PetscInt nmax, ImmixHierarchy *H)
{
  const PetscReal *x = mix->x;
  PetscReal        C[2][2][IMMIX_HIERARCHY_MAXN + 1], v[2], norm;
  PetscInt         d = mix->d;

  PetscFunctionBegin;
  PetscCall(ImmixMixtureCheckBinary(mix, "the moment hierarchy (spectrum, spatial modes)"));
  PetscCheck(nmax >= 1 && nmax <= IMMIX_HIERARCHY_MAXN, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "HCS hierarchy: isotropic index n = %" PetscInt_FMT " outside [1, %d] (degree 2n < 16)", nmax, IMMIX_HIERARCHY_MAXN);
  PetscCall(PetscMemzero(H, sizeof(*H)));
  H->nmax = nmax;
  for (int i = 0; i < 2; i++) H->M[i][0] = x[i];
  /* n = 1: d M_1/d tau = K M_1 (unscaled, eq. 2.18), M_1 = dominant eigenvector */
  for (int i = 0; i < 2; i++)
    for (int j = 0; j < 2; j++) PetscCall(ImmixCollisionMomentIsotropic(mix->ctx, d, ImmixMomentumFactor(mix, i, j), 1, C[i][j]));
  {
    PetscReal K[2][2];
    for (int i = 0; i < 2; i++) {
      K[i][i] = x[i] * C[i][i][0];
      for (int j = 0; j < 2; j++) K[i][i] += x[j] * C[i][j][1];
      K[i][1 - i] = x[i] * C[i][1 - i][0];
    }
    PetscCall(DominantPair(K, &H->lambda, &H->kappa2, v));
    for (int i = 0; i < 2; i++)
      for (int j = 0; j < 2; j++) H->L[1][i][j] = K[i][j] - (i == j ? H->lambda : 0);
  }
  norm = (mix->m[0] * v[0] + mix->m[1] * v[1]) / (0.5 * d * mix->mbar); /* T = 1 */
  for (int i = 0; i < 2; i++) {
    H->M[i][1] = v[i] / norm;
    H->p[i]    = 2.0 * mix->m[i] * H->M[i][1] / (d * mix->mbar);
  }
  H->xi[1]  = 0; /* L_1 has the eigenvalue 0 (the HCS itself) and kappa2 - lambda < 0 */
  H->nexist = 1;
  /* n >= 2: linear systems (L_n) M_n = -D_n */
  for (PetscInt n = 2; n <= nmax; n++) {
    PetscReal im, ev[2];
    for (int i = 0; i < 2; i++)
      for (int j = 0; j < 2; j++) PetscCall(ImmixCollisionMomentIsotropic(mix->ctx, d, ImmixMomentumFactor(mix, i, j), n, C[i][j]));
    for (int i = 0; i < 2; i++) {
      H->L[n][i][i] = x[i] * C[i][i][0] - n * H->lambda;
      for (int j = 0; j < 2; j++) H->L[n][i][i] += x[j] * C[i][j][n];
      H->L[n][i][1 - i] = x[i] * C[i][1 - i][0];
    }
    PetscCall(ImmixEig2(H->L[n], ev, &im));
    H->xi[n] = ev[0];
    if (H->nexist == n - 1 && H->xi[n] < 0) {
      PetscReal det;
      for (int i = 0; i < 2; i++) {
        H->D[n][i] = 0;
        for (int j = 0; j < 2; j++)
          for (PetscInt k = 1; k < n; k++) H->D[n][i] += C[i][j][k] * H->M[i][k] * H->M[j][n - k];
      }
      det        = H->L[n][0][0] * H->L[n][1][1] - H->L[n][0][1] * H->L[n][1][0];
      H->M[0][n] = -(H->L[n][1][1] * H->D[n][0] - H->L[n][0][1] * H->D[n][1]) / det;
      H->M[1][n] = -(H->L[n][0][0] * H->D[n][1] - H->L[n][1][0] * H->D[n][0]) / det;
      H->nexist  = n;
    } else {
      for (int i = 0; i < 2; i++) {
        H->M[i][n] = PETSC_INFINITY;
        H->D[n][i] = H->nexist == n - 1 ? 0 : PETSC_INFINITY;
      }
      if (H->nexist == n - 1)
        for (int i = 0; i < 2; i++)
          for (int j = 0; j < 2; j++)
            for (PetscInt k = 1; k < n; k++) H->D[n][i] += C[i][j][k] * H->M[i][k] * H->M[j][n - k];
    }
  }
  PetscFunctionReturn(0);
}
