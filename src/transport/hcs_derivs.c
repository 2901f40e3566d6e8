/*
   Exact x1-derivatives of the homogeneous cooling state (docs/transport.md, sect. T.6),
   at constant p and T, by implicit differentiation -- never finite differences.

   Second degree.  d p_i/d tau = sum_j Q_ij p_j with (engine, C^{ij} =
   ImmixCollisionMomentIsotropic(d, mu_ji (1+alpha_ij), 1))
     Q_ii = sum_j x_j C^{ij}[1] + x_i C^{ii}[0],   Q_ij = x_i (m_i/m_j) C^{ij}[0]   (i != j).
   The HCS is Q p = lambda p, p1 + p2 = 1 (lambda the largest eigenvalue).  Q is affine in
   x1 (x2 = 1 - x1), so differentiating gives the bordered 3x3 system (T.6.2)
     [ Q - lambda I   -p ] [ p'      ]   [ -Q' p ]
     [ 1    1          0 ] [ lambda' ] = [   0   ],
   nonsingular whenever lambda is a simple eigenvalue (away from the tracer critical
   points at x1 = 0).  All entries are O(1) (Q12 = O(x1), p1 = O(x1) in the disordered
   phase), so p' and lambda' keep full absolute accuracy down to x1 = 0.

   Fourth degree (only for -hcs_cumulant exact).  Lambda_i = x_i <V^4>_i/v0^4 solves
   L Lambda + D = 0 (hcs.c, seed eq. 3.10 with M(inf) = -L^{-1} D); L and D depend on x1
   explicitly and through lambda, p_i, so  Lambda' = -L^{-1} (L' Lambda + D')  (T.6.3).
   W_i = (m_i/2d) int V^4 f_i^(0) = (m_i/2d) v0^4 Lambda_i is the fourth moment entering
   the heat-flux inhomogeneity (T.9); Gaussian: W_i = (d+2)/2 n_i T_i^2/m_i.
*/
#include <immix/transport.h>
#include <immix/moments.h>

/* solve a 3x3 system by Gaussian elimination with partial pivoting (row-major) */
static PetscErrorCode Solve3(PetscReal A[3][3], PetscReal b[3], PetscReal x[3])
{
  PetscFunctionBegin;
  for (int k = 0; k < 3; k++) {
    int p = k;
    for (int r = k + 1; r < 3; r++)
      if (PetscAbsReal(A[r][k]) > PetscAbsReal(A[p][k])) p = r;
    PetscCheck(A[p][k] != 0, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "HCS eigenvalue lambda is degenerate (critical point at x1 = 0): its x1-derivative does not exist");
    if (p != k) {
      for (int c = 0; c < 3; c++) {
        PetscReal t = A[k][c];
        A[k][c]     = A[p][c];
        A[p][c]     = t;
      }
      {
        PetscReal t = b[k];
        b[k]        = b[p];
        b[p]        = t;
      }
    }
    for (int r = k + 1; r < 3; r++) {
      PetscReal f = A[r][k] / A[k][k];
      for (int c = k; c < 3; c++) A[r][c] -= f * A[k][c];
      b[r] -= f * b[k];
    }
  }
  for (int k = 2; k >= 0; k--) {
    PetscReal s = b[k];
    for (int c = k + 1; c < 3; c++) s -= A[k][c] * x[c];
    x[k] = s / A[k][k];
  }
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixTransportHCSDerivs(const ImmixMixture *mix, const ImmixHCS *h, ImmixCumulant cum, ImmixHCSDerivs *der)
{
  PetscReal C[2][2][2], Q[2][2], dQ[2][2], A[3][3], b[3], sol[3];
  PetscReal d = (PetscReal)mix->d, p1 = h->p[0], p2 = h->p[1], p1x1 = h->p1_over_x1, p2x2;
  const PetscReal *m = mix->m, *x = mix->x;

  PetscFunctionBegin;
  PetscCall(PetscMemzero(der, sizeof(*der)));
  for (int i = 0; i < 2; i++)
    for (int j = 0; j < 2; j++) PetscCall(ImmixCollisionMomentIsotropic(mix->ctx, mix->d, ImmixMomentumFactor(mix, i, j), 1, C[i][j]));
  /* Q and dQ/dx1 (x2 = 1 - x1) */
  Q[0][0]  = x[0] * (C[0][0][1] + C[0][0][0]) + x[1] * C[0][1][1];
  Q[1][1]  = x[1] * (C[1][1][1] + C[1][1][0]) + x[0] * C[1][0][1];
  Q[0][1]  = x[0] * (m[0] / m[1]) * C[0][1][0];
  Q[1][0]  = x[1] * (m[1] / m[0]) * C[1][0][0];
  for (int i = 0; i < 2; i++)
    for (int j = 0; j < 2; j++) der->Q[i][j] = Q[i][j];
  dQ[0][0] = C[0][0][1] + C[0][0][0] - C[0][1][1];
  dQ[1][1] = -(C[1][1][1] + C[1][1][0]) + C[1][0][1];
  dQ[0][1] = (m[0] / m[1]) * C[0][1][0];
  dQ[1][0] = -(m[1] / m[0]) * C[1][0][0];
  /* bordered system T.6.2 */
  A[0][0] = Q[0][0] - h->lambda;
  A[0][1] = Q[0][1];
  A[0][2] = -p1;
  A[1][0] = Q[1][0];
  A[1][1] = Q[1][1] - h->lambda;
  A[1][2] = -p2;
  A[2][0] = 1;
  A[2][1] = 1;
  A[2][2] = 0;
  b[0]    = -(dQ[0][0] * p1 + dQ[0][1] * p2);
  b[1]    = -(dQ[1][0] * p1 + dQ[1][1] * p2);
  b[2]    = 0;
  PetscCall(Solve3(A, b, sol));
  der->dp1_dx1     = sol[0];
  der->dlambda_dx1 = sol[2];

  /* p2/x2 without cancellation near x1 = 1: gamma = (p1/x1)/(p2/x2) */
  p2x2 = x[1] > 1e-3 ? p2 / x[1] : p1x1 / h->gamma;
  if (cum == IMMIX_CUMULANT_GAUSSIAN) {
    /* W_i = (d+2)/2 p_i^2/(x_i m_i);  d/dx1 (p1^2/x1) = 2 (p1/x1) p1' - (p1/x1)^2,
       d/dx1 (p2^2/x2) = -2 (p2/x2) p1' + (p2/x2)^2 */
    der->fourth_exists = PETSC_TRUE;
    der->W[0]          = 0.5 * (d + 2) * p1 * p1x1 / m[0];
    der->W[1]          = 0.5 * (d + 2) * p2 * p2x2 / m[1];
    der->dW_dx1[0]     = 0.5 * (d + 2) * (2 * p1x1 * der->dp1_dx1 - p1x1 * p1x1) / m[0];
    der->dW_dx1[1]     = 0.5 * (d + 2) * (-2 * p2x2 * der->dp1_dx1 + p2x2 * p2x2) / m[1];
  } else {
    PetscReal C4[2][2][3], dL[2][2], dD[2], rhs[2], det, dLam[2], pre = 0.25 * d * d * mix->mbar * mix->mbar;
    PetscReal v04 = 4.0 / (mix->mbar * mix->mbar), dp[2] = {der->dp1_dx1, -der->dp1_dx1}, pp[2] = {p1, p2};
    der->fourth_exists = h->fourth_exists;
    if (!h->fourth_exists) {
      der->W[0] = der->W[1] = der->dW_dx1[0] = der->dW_dx1[1] = IMMIX_INF;
      PetscFunctionReturn(0);
    }
    for (int i = 0; i < 2; i++)
      for (int j = 0; j < 2; j++) PetscCall(ImmixCollisionMomentIsotropic(mix->ctx, mix->d, ImmixMomentumFactor(mix, i, j), 2, C4[i][j]));
    /* L_ii = -2 lambda + x_i C^{ii}[0] + sum_j x_j C^{ij}[2],  L_ij = x_i C^{ij}[0] */
    dL[0][0] = -2 * der->dlambda_dx1 + C4[0][0][0] + C4[0][0][2] - C4[0][1][2];
    dL[1][1] = -2 * der->dlambda_dx1 - C4[1][1][0] - C4[1][1][2] + C4[1][0][2];
    dL[0][1] = C4[0][1][0];
    dL[1][0] = -C4[1][0][0];
    for (int i = 0; i < 2; i++) {
      dD[i] = 0;
      for (int j = 0; j < 2; j++) dD[i] += pre * C4[i][j][1] * (dp[i] * pp[j] + pp[i] * dp[j]) / (m[i] * m[j]);
      rhs[i] = -(dL[i][0] * h->Lambda4[0] + dL[i][1] * h->Lambda4[1] + dD[i]);
    }
    det = h->L[0][0] * h->L[1][1] - h->L[0][1] * h->L[1][0];
    PetscCheck(det != 0, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "fourth-degree HCS matrix is singular");
    dLam[0] = (h->L[1][1] * rhs[0] - h->L[0][1] * rhs[1]) / det;
    dLam[1] = (-h->L[1][0] * rhs[0] + h->L[0][0] * rhs[1]) / det;
    for (int i = 0; i < 2; i++) {
      der->W[i]      = m[i] / (2 * d) * v04 * h->Lambda4[i];
      der->dW_dx1[i] = m[i] / (2 * d) * v04 * dLam[i];
    }
  }
  PetscFunctionReturn(0);
}
