/*
   First-order cooling rate of a mixture of s species: zeta^(1) = zeta_U div u and the
   first-order partial pressures delta_i^(1) = n_i T_i^(1) = x_i varpi_i div u
   (docs/multicomponent.md sect. 14, eqs. M.19-M.21; the binary form is cooling.c,
   docs/transport.md T.10.1-T.10.5).  Units n = T = m_s = nu = 1.

   The partial energy balance (T.10.1) holds for every species with the s x s HCS matrix Q
   (M.2).  With p_i = p p_i*(x) + delta_i, sum_i delta_i = 0, its div u part at first
   order is

     (d/2) [ (lambda/2) I - (I - p* 1^T) Q ] delta = S,
     S_i = -((d+2)/2) [ n_i T_i - p_i* p ]                                        (M.19)

   (d_t^(0) delta^(1) = (lambda/2) delta^(1), as T.10.4).  zeta^(1) = -(nu/p) 1^T Q delta:

     zeta_U = -sum_j c_j delta_j,   c_j = sum_k Q_kj                              (M.20)

   (I - p* 1^T) Q maps into the sum-free vectors and Q p* = lambda p*, so the matrix of
   (M.19) has the eigenvector p* with eigenvalue (d/2) lambda/2 (zero in the elastic
   limit) and leaves the sum-free subspace invariant.  Adding (d/2) p* 1^T changes
   neither the sum-free solution nor the sum-free block and moves that eigenvalue to
   (d/2)(lambda/2 + 1):

     M = (d/2) [ (lambda/2) I - (I - p* 1^T) Q + p* 1^T ],   M delta = S          (M.21)

   is nonsingular wherever the sum-free block (lambda/2 - K of T.10.3 for s = 2) is, and
   1^T S = 0 gives 1^T delta = 0.  As for s = 2, S = 0 identically for the IMM (f_i^(0)
   depends on n and T through the scaling only), so zeta_U = 0 and delta = 0; the code
   forms n_i T_i = x_i T_i (M.2.4) and p_i* (Perron vector) independently.
*/
#include <immix/multi.h>

PetscErrorCode ImmixMultiFirstOrderScalarSolve(const ImmixMixture *mix, const ImmixMultiHCS *h, const PetscReal S[], PetscReal delta[], PetscReal *zetaU)
{
  const PetscInt s = mix->s;
  PetscReal      M[IMMIX_MAXS * IMMIX_MAXS], c[IMMIX_MAXS], d = (PetscReal)mix->d, cond;
  PetscBool      singular;

  PetscFunctionBegin;
  PetscCheck(h->s == s, PETSC_COMM_SELF, PETSC_ERR_ARG_INCOMP, "first-order cooling: HCS of %" PetscInt_FMT " species for a mixture of %" PetscInt_FMT, h->s, s);
  for (PetscInt j = 0; j < s; j++) {
    c[j] = 0;
    for (PetscInt k = 0; k < s; k++) c[j] += h->Q[k][j]; /* column sums: 1^T Q */
  }
  for (PetscInt i = 0; i < s; i++)
    for (PetscInt j = 0; j < s; j++) /* (M.21) */
      M[i * s + j] = 0.5 * d * ((i == j ? 0.5 * h->lambda : 0) - h->Q[i][j] + h->p[i] * c[j] + h->p[i]);
  PetscCall(ImmixDenseSolve(s, M, 1, S, delta, &cond, &singular));
  PetscCheck(!singular && cond <= IMMIX_TRANSPORT_COND_MAX, PETSC_COMM_SELF, PETSC_ERR_FP, "first-order cooling: the scalar system (M.21) is singular (condition %g): lambda/2 is an eigenvalue of the kinetic block", (double)cond);
  *zetaU = 0;
  for (PetscInt j = 0; j < s; j++) *zetaU -= c[j] * delta[j]; /* (M.20) */
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixMultiFirstOrderCooling(const ImmixMixture *mix, const ImmixMultiHCS *h, PetscReal *zetaU, PetscReal delta[])
{
  PetscReal S[IMMIX_MAXS], d = (PetscReal)mix->d;

  PetscFunctionBegin;
  for (PetscInt i = 0; i < mix->s; i++) {
    if (h->ordered[i] && mix->x[i] == 0) { /* n_i T_i = 0 * inf: the heat coefficients diverge there too (M.15) */
      *zetaU = IMMIX_INF;
      for (PetscInt j = 0; j < mix->s; j++) delta[j] = IMMIX_INF;
      PetscFunctionReturn(0);
    }
    S[i] = -0.5 * (d + 2) * (mix->x[i] * h->T[i] - h->p[i]); /* (M.19): compression work minus the HCS change */
  }
  PetscCall(ImmixMultiFirstOrderScalarSolve(mix, h, S, delta, zetaU));
  PetscFunctionReturn(0);
}
