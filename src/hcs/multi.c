/*
   Homogeneous cooling state of a mixture of s species (docs/multicomponent.md, M.1-M.5),
   assembled from the collisional moment engine exactly as the binary src/hcs/hcs.c.

   Second degree (M.2).  p_i = n_i T_i, C^{ij} = ImmixCollisionMomentIsotropic(d, a_ij, 1):
     d p_i/d tau = sum_j Q_ij p_j,
     Q_ii = sum_j x_j C^{ij}[1] + x_i C^{ii}[0],   Q_ij = x_i q_ij,  q_ij = (m_i/m_j) C^{ij}[0].
   Q is a Metzler matrix (q_ij = (m_i/m_j) a_ij^2/d >= 0); the HCS is its Perron pair:
   lambda = the largest (real) eigenvalue, p* >= 0 with sum 1.  For x_i = 0 the row i
   is diagonal (Q is reducible): the spectrum is that of the block G of species with
   x > 0 plus the impurities' own eigenvalues Q_ii (M.2.2); lambda is formed from this
   split exactly.  The eigenvector: one inverse-iteration step, then Newton on the
   bordered system  [Q - lambda I, -p; 1^T, 0]  (M.2.3, the matrix of the derivatives
   M.4).  Partial temperatures T_i = p_i/x_i (M.2.4): for a species whose own rate
   lambda - Q_ii is not small, from its row
     T_i = sum_{j != i} q_ij p_j / (lambda - Q_ii)        (no cancellation, any x_i >= 0),
   otherwise p_i/x_i (ordered impurities: p_i = O(1), T_i = +inf at x_i = 0).

   Fourth degree (M.3): Lambda_i = x_i <V^4>_i/v0^4, C^{ij} with n = 2,
     L_ii = -2 lambda + sum_j x_j C^{ij}[2] + x_i C^{ii}[0],  L_ij = x_i C^{ij}[0],
     D_i  = (d mbar/2)^2 sum_j C^{ij}[1] p_i p_j/(m_i m_j),  Lambda = -L^{-1} D iff xi < 0.
*/
#include <immix/multi.h>
#include <immix/moments.h>
#include <gsl/gsl_eigen.h>

#define NS IMMIX_MAXS


/* engine coefficients C[i][j][0..n] for all pairs */
static PetscErrorCode PairCoefficients(const ImmixMixture *mix, PetscInt n, PetscReal C[NS][NS][3])
{
  PetscFunctionBegin;
  for (PetscInt i = 0; i < mix->s; i++)
    for (PetscInt j = 0; j < mix->s; j++) PetscCall(ImmixCollisionMomentIsotropic(mix->ctx, mix->d, ImmixMomentumFactor(mix, i, j), n, C[i][j]));
  PetscFunctionReturn(0);
}

/* the reduced pair rates w_ij (omega_ij = x_j w_ij): those given, or w_ij = 1 (plain IMM, eq. 2.21) */
static void RateMatrix(PetscInt s, const ImmixMultiRates *rates, PetscReal w[NS][NS])
{
  for (PetscInt i = 0; i < s; i++)
    for (PetscInt j = 0; j < s; j++) w[i][j] = rates ? rates->w[i][j] : 1;
}

/* M.2 with pair rates (MR.1): Q and q_ij = Q_ij/x_i = w_ij (m_i/m_j) C^{ij}[0]; w_ij = 1 multiplies exactly */
static void SecondDegreeMatrix(const ImmixMixture *mix, const PetscReal w[NS][NS], PetscReal C[NS][NS][3], PetscReal Q[NS][NS], PetscReal q[NS][NS])
{
  const PetscInt s = mix->s;
  for (PetscInt i = 0; i < s; i++) {
    Q[i][i] = mix->x[i] * w[i][i] * C[i][i][0];
    for (PetscInt j = 0; j < s; j++) Q[i][i] += mix->x[j] * w[i][j] * C[i][j][1];
    for (PetscInt j = 0; j < s; j++) {
      q[i][j] = w[i][j] * (mix->m[i] / mix->m[j]) * C[i][j][0];
      if (j != i) Q[i][j] = mix->x[i] * q[i][j];
    }
  }
}

/*@
   ImmixMultiHCSSecondDegreeMatrix - the second-degree matrix Q of the plain IMM, d p_i/d tau = sum_j Q_ij p_j (M.2)

   Not collective

   Input Parameter:
.  mix - the mixture (s species)

   Output Parameter:
.  Q - Q_ii = sum_j x_j C^{ij}[1] + x_i C^{ii}[0], Q_ij = x_i (m_i/m_j) C^{ij}[0] (i != j),
       with C^{ij} = ImmixCollisionMomentIsotropic(d, a_ij, 1); units nu

   Notes:
   Q is a Metzler matrix; the HCS is its Perron pair (ImmixMultiHCSCompute()).

.seealso: ImmixMultiHCSCompute(), ImmixCollisionMomentIsotropic()
@*/
PetscErrorCode ImmixMultiHCSSecondDegreeMatrix(const ImmixMixture *mix, PetscReal Q[IMMIX_MAXS][IMMIX_MAXS])
{
  PetscReal C[NS][NS][3], q[NS][NS], w[NS][NS];

  PetscFunctionBegin;
  RateMatrix(mix->s, NULL, w);
  PetscCall(PairCoefficients(mix, 1, C));
  SecondDegreeMatrix(mix, w, C, Q, q);
  PetscFunctionReturn(0);
}

/* M.2.2: lambda from the gas block and the impurities' own eigenvalues */
static PetscErrorCode PerronRoot(const ImmixMixture *mix, ImmixMultiHCS *h)
{
  const PetscInt s = mix->s;
  PetscInt       g[NS], ng = 0;
  PetscReal      G[NS * NS], im;

  PetscFunctionBegin;
  for (PetscInt i = 0; i < s; i++) {
    h->impurity[i]   = mix->x[i] == 0 ? PETSC_TRUE : PETSC_FALSE;
    h->lambda_own[i] = h->Q[i][i];
    if (!h->impurity[i]) g[ng++] = i;
  }
  PetscCheck(ng > 0, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "mole fractions are all zero");
  for (PetscInt a = 0; a < ng; a++)
    for (PetscInt b = 0; b < ng; b++) G[a * ng + b] = h->Q[g[a]][g[b]];
  PetscCall(ImmixDenseEigenMax(ng, G, &h->lambda_gas, &im));
  PetscCheck(im == 0, PETSC_COMM_SELF, PETSC_ERR_PLIB, "the second-degree HCS matrix has a complex dominant eigenvalue (not a Metzler matrix?)");
  h->lambda = h->lambda_gas;
  for (PetscInt i = 0; i < s; i++)
    if (h->impurity[i] && h->Q[i][i] > h->lambda) h->lambda = h->Q[i][i];
  h->degenerate = PETSC_FALSE;
  for (PetscInt i = 0; i < s; i++) {
    h->ordered[i] = (h->impurity[i] && h->Q[i][i] == h->lambda) ? PETSC_TRUE : PETSC_FALSE;
    if (h->impurity[i] && h->Q[i][i] == h->lambda && h->lambda == h->lambda_gas) h->degenerate = PETSC_TRUE;
  }
  {
    PetscInt nord = 0;
    for (PetscInt i = 0; i < s; i++) nord += h->ordered[i];
    if (nord > 1) h->degenerate = PETSC_TRUE;
  }
  PetscFunctionReturn(0);
}

/* bordered matrix of M.2.3 / M.4: [Q - lambda I, -p; 1^T, 0], row-major (s+1)^2 */
static void Bordered(PetscInt s, const PetscReal Q[NS][NS], PetscReal lambda, const PetscReal p[], PetscReal J[])
{
  PetscInt n = s + 1;
  for (PetscInt i = 0; i < s; i++) {
    for (PetscInt j = 0; j < s; j++) J[i * n + j] = Q[i][j] - (i == j ? lambda : 0);
    J[i * n + s] = -p[i];
  }
  for (PetscInt j = 0; j < s; j++) J[s * n + j] = 1;
  J[s * n + s] = 0;
}

/* M.2.3: Perron vector by inverse iteration and Newton on the bordered system */
static PetscErrorCode PerronVector(const ImmixMixture *mix, ImmixMultiHCS *h)
{
  const PetscInt s = mix->s;
  PetscReal      A[NS * NS], b[NS], v[NS], J[(NS + 1) * (NS + 1)], F[NS + 1], dx[NS + 1], scale = 0, sum = 0, lam = h->lambda;
  PetscBool      sing;

  PetscFunctionBegin;
  if (s == 1) {
    h->p[0] = 1;
    PetscFunctionReturn(0);
  }
  for (PetscInt i = 0; i < s; i++)
    for (PetscInt j = 0; j < s; j++) scale = PetscMax(scale, PetscAbsReal(h->Q[i][j]));
  /* ((lambda + delta) I - Q) v = 1: an M-matrix, v > 0 and dominated by the Perron vector */
  for (PetscInt i = 0; i < s; i++) {
    for (PetscInt j = 0; j < s; j++) A[i * s + j] = (i == j ? lam + 1e-7 * scale : 0) - h->Q[i][j];
    b[i] = 1;
  }
  PetscCall(ImmixDenseSolve(s, A, 1, b, v, NULL, &sing));
  PetscCheck(!sing, PETSC_COMM_SELF, PETSC_ERR_PLIB, "inverse iteration for the HCS eigenvector failed");
  for (PetscInt i = 0; i < s; i++) sum += v[i];
  for (PetscInt i = 0; i < s; i++) h->p[i] = v[i] / sum;
  for (PetscInt i = 0; i < s; i++)
    if (h->impurity[i] && !h->ordered[i]) h->p[i] = 0; /* exact: row i is diagonal */
  if (h->degenerate) PetscFunctionReturn(0);
  for (int it = 0; it < 3; it++) { /* quadratic convergence: two steps reach rounding */
    Bordered(s, h->Q, lam, h->p, J);
    for (PetscInt i = 0; i < s; i++) {
      F[i] = -(h->Q[i][i] - lam) * h->p[i];
      for (PetscInt j = 0; j < s; j++)
        if (j != i) F[i] -= h->Q[i][j] * h->p[j];
    }
    F[s] = 1;
    for (PetscInt i = 0; i < s; i++) F[s] -= h->p[i];
    PetscCall(ImmixDenseSolve(s + 1, J, 1, F, dx, NULL, &sing));
    if (sing) break;
    {
      PetscReal change = PetscAbsReal(dx[s]);
      for (PetscInt i = 0; i < s; i++) {
        h->p[i] += dx[i];
        change = PetscMax(change, PetscAbsReal(dx[i]));
      }
      lam += dx[s];
      if (change <= 1e-15 * (1 + scale)) break;
    }
  }
  /* keep the exactly known root of the reducible case (ordered impurity) */
  if (PetscAbsReal(lam - h->lambda) <= 1e-10 * (scale + PetscAbsReal(h->lambda))) {
    PetscBool exact = PETSC_FALSE;
    for (PetscInt i = 0; i < s; i++) exact = (PetscBool)(exact || h->ordered[i]);
    if (!exact) h->lambda = lam;
  }
  PetscFunctionReturn(0);
}

/*
   M.2.5: s = 2 in closed form, without cancellation for every x_1 in [0, 1] (seed eq. 3.7).
   a = the species whose diagonal entry is the larger (Q_aa >= Q_bb), b the other,
   sd = Q_aa - Q_bb >= 0, r = sqrt(sd^2 + 4 Q_ab Q_ba) >= sd:
     lambda = Q_aa + 2 Q_ab Q_ba/(sd + r),   p_b/p_a = 2 Q_ba/(sd + r),
     T_a = p_a/x_a,   T_b = p_b/x_b = 2 q_ba p_a/(sd + r)   (finite as x_b -> 0).
*/
static void PerronPair2(const ImmixMixture *mix, const PetscReal q[NS][NS], ImmixMultiHCS *h)
{
  const PetscInt a = h->Q[0][0] - h->Q[1][1] >= 0 ? 0 : 1, b = 1 - a;
  PetscReal      sd = h->Q[a][a] - h->Q[b][b], r = PetscSqrtReal(sd * sd + 4 * h->Q[a][b] * h->Q[b][a]), ratio;

  h->lambda = h->Q[a][a] + (sd + r > 0 ? 2 * h->Q[a][b] * h->Q[b][a] / (sd + r) : 0);
  ratio     = sd + r > 0 ? 2 * h->Q[b][a] / (sd + r) : 0; /* p_b/p_a */
  h->p[a]   = 1.0 / (1.0 + ratio);
  h->p[b]   = ratio / (1.0 + ratio);
  h->T[a]   = mix->x[a] > 0 ? h->p[a] / mix->x[a] : IMMIX_INF;
  h->T[b]   = sd + r > 0 ? 2 * q[b][a] / (sd + r) * h->p[a] : (mix->x[b] > 0 ? h->p[b] / mix->x[b] : IMMIX_INF);
}

/* M.2.4: partial temperatures; the row formula for species with a well-separated own rate */
static void PartialTemperatures(const ImmixMixture *mix, const PetscReal q[NS][NS], ImmixMultiHCS *h)
{
  const PetscInt s = mix->s;
  PetscReal      scale = 0;

  for (PetscInt i = 0; i < s; i++)
    for (PetscInt j = 0; j < s; j++) scale = PetscMax(scale, PetscAbsReal(h->Q[i][j]));
  for (int sweep = 0; sweep < 2; sweep++)
    for (PetscInt i = 0; i < s; i++) {
      PetscReal gap = h->lambda - h->Q[i][i], num = 0;
      if (h->ordered[i]) {
        h->T[i] = IMMIX_INF;
        continue;
      }
      if (gap > 0 && (h->impurity[i] || gap > h->p[i] * scale)) {
        for (PetscInt j = 0; j < s; j++)
          if (j != i) num += q[i][j] * h->p[j];
        h->T[i] = num / gap;
        h->p[i] = mix->x[i] * h->T[i];
      } else if (!h->impurity[i]) h->T[i] = h->p[i] / mix->x[i];
      else h->T[i] = IMMIX_INF; /* degenerate: critical point of an impurity */
    }
}

static PetscErrorCode FourthDegree(const ImmixMixture *mix, const PetscReal w[NS][NS], ImmixMultiHCS *h)
{
  const PetscInt s = mix->s;
  PetscReal      C[NS][NS][3], pre = 0.25 * mix->d * mix->d * mix->mbar * mix->mbar, A[NS * NS], b[NS], im;
  PetscBool      sing;

  PetscFunctionBegin;
  PetscCall(PairCoefficients(mix, 2, C));
  for (PetscInt i = 0; i < s; i++) {
    h->L[i][i] = -2 * h->lambda + mix->x[i] * w[i][i] * C[i][i][0];
    h->D[i]    = 0;
    for (PetscInt j = 0; j < s; j++) {
      h->L[i][i] += mix->x[j] * w[i][j] * C[i][j][2];
      if (j != i) h->L[i][j] = mix->x[i] * w[i][j] * C[i][j][0];
      h->D[i] += pre * w[i][j] * C[i][j][1] * h->p[i] * h->p[j] / (mix->m[i] * mix->m[j]);
    }
  }
  for (PetscInt i = 0; i < s; i++)
    for (PetscInt j = 0; j < s; j++) A[i * s + j] = h->L[i][j];
  PetscCall(ImmixDenseEigenMax(s, A, &h->xi, &im));
  h->fourth_exists = h->xi < 0 ? PETSC_TRUE : PETSC_FALSE;
  for (PetscInt i = 0; i < s; i++) b[i] = -h->D[i];
  sing = PETSC_TRUE;
  if (h->fourth_exists) PetscCall(ImmixDenseSolve(s, A, 1, b, h->Lambda4, NULL, &sing));
  if (sing) h->fourth_exists = PETSC_FALSE;
  for (PetscInt i = 0; i < s; i++) {
    if (!h->fourth_exists) {
      h->Lambda4[i] = h->V4[i] = IMMIX_INF;
      continue;
    }
    if (mix->x[i] > 0.01 || PetscIsInfReal(h->T[i])) h->V4[i] = h->Lambda4[i] / mix->x[i];
    else { /* row i divided by x_i (M.3.2); Lambda_i = x_i V4_i then keeps full relative
              accuracy (the LU solution has only absolute accuracy ~ eps max_j |Lambda_j|) */
      PetscReal num = 0;
      for (PetscInt j = 0; j < s; j++) {
        if (j != i) num += w[i][j] * C[i][j][0] * h->Lambda4[j];
        num += pre * w[i][j] * C[i][j][1] * h->T[i] * h->p[j] / (mix->m[i] * mix->m[j]);
      }
      h->V4[i]      = -num / h->L[i][i];
      h->Lambda4[i] = mix->x[i] * h->V4[i];
    }
  }
  PetscFunctionReturn(0);
}

/* M.3.3: a2_i = d <V^4>_i/((d+2) <V^2>_i^2) - 1 per particle, <V^2>_i = d T_i/m_i, <V^4>_i = V4_i v0^4,
   v0^4 = 4/mbar^2 (T = 1); +inf where the fourth moment does not exist or T_i = inf (ordered impurity) */
static void FourthCumulants(const ImmixMixture *mix, ImmixMultiHCS *h)
{
  const PetscReal d = (PetscReal)mix->d;
  for (PetscInt i = 0; i < mix->s; i++) {
    PetscReal v2 = d * h->T[i] / mix->m[i];
    h->a2[i]     = (!h->fourth_exists || PetscIsInfReal(h->T[i]) || PetscIsInfReal(h->V4[i])) ? IMMIX_INF : d * h->V4[i] * 4.0 / (mix->mbar * mix->mbar) / ((d + 2) * v2 * v2) - 1;
  }
}

/*@
   ImmixMultiHCSComputeRates - the HCS of an IMM at fixed pair rates omega_ij = x_j w_ij nu

   Not collective

   Input Parameters:
+  mix - the mixture
-  rates - the reduced rates w_ij (NULL: the plain IMM, w_ij = 1, bit for bit
           ImmixMultiHCSCompute())

   Output Parameter:
.  h - every field of ImmixMultiHCS: lambda, Q, p_i*, T_i/T, impurity phases, the fourth
       degree (L, D, xi, Lambda4, V4) and a2_i; units n = T = m_s = nu = 1

   Notes:
   The Perron pair of Q (M.2, with pair rates MR.1): lambda from the gas block and the
   impurities' own eigenvalues (M.2.2), the eigenvector by inverse iteration and Newton on the
   bordered system (M.2.3; s = 2 with a simple root: the 2x2 pair directly), T_i from the
   rows without cancellation (M.2.4); the fourth degree
   M.3 and the cumulants M.3.3.  Any s, any d, any x_i in [0, 1].

.seealso: ImmixMultiHCSCompute(), ImmixMultiHCSSolveRates()
@*/
PetscErrorCode ImmixMultiHCSComputeRates(const ImmixMixture *mix, const ImmixMultiRates *rates, ImmixMultiHCS *h)
{
  PetscReal C[NS][NS][3], q[NS][NS], w[NS][NS];

  PetscFunctionBegin;
  PetscCall(PetscMemzero(h, sizeof(*h)));
  h->s = mix->s;
  RateMatrix(mix->s, rates, w);
  PetscCall(PairCoefficients(mix, 1, C));
  SecondDegreeMatrix(mix, w, C, h->Q, q);
  PetscCall(PerronRoot(mix, h));
  if (mix->s == 2 && !h->degenerate) PerronPair2(mix, (const PetscReal(*)[NS])q, h);
  else {
    PetscCall(PerronVector(mix, h));
    PartialTemperatures(mix, q, h);
  }
  PetscCall(FourthDegree(mix, w, h));
  FourthCumulants(mix, h);
  PetscFunctionReturn(0);
}

/*@
   ImmixMultiHCSCompute - the exact homogeneous cooling state of the plain IMM of s species (docs/multicomponent.md M.2-M.3)

   Not collective

   Input Parameter:
.  mix - the mixture: any s, any d, any x_i in [0, 1] (zero fractions are impurities)

   Output Parameter:
.  h - lambda (T ∝ exp(lambda tau), the Perron root of Q), p_i* (sum 1), T_i/T (+inf for an
       ordered impurity), phases, the fourth degree (xi, Lambda4_i where xi < 0) and a2_i;
       units n = T = m_s = nu = 1

.seealso: ImmixMultiHCSComputeRates(), ImmixHCSSolverSolve(), ImmixMultiHCSView()
@*/
PetscErrorCode ImmixMultiHCSCompute(const ImmixMixture *mix, ImmixMultiHCS *h)
{
  PetscFunctionBegin;
  PetscCall(ImmixMultiHCSComputeRates(mix, NULL, h));
  PetscFunctionReturn(0);
}

/*
   M.4: derivatives along e_j - e_s at constant p, T.  Q is affine in x:
     dQ_ii = C^{ij}[1] - C^{is}[1] + (delta_ij - delta_is) C^{ii}[0],
     dQ_ik = (delta_ij - delta_is) q_ik  (k != i),
   and [Q - lambda I, -p; 1^T, 0] (p', lambda') = (-Q' p, 0) for each j.
*/
static void DerivQ(const ImmixMixture *mix, const PetscReal w[NS][NS], const PetscReal wp[NS][NS], PetscReal C[NS][NS][3], PetscInt j, PetscInt n, PetscReal dQ[NS][NS])
{
  const PetscInt s = mix->s;
  for (PetscInt i = 0; i < s; i++) {
    PetscReal e = (i == j) - (i == s - 1);
    for (PetscInt k = 0; k < s; k++) dQ[i][k] = k == i ? 0 : e * w[i][k] * (n == 1 ? (mix->m[i] / mix->m[k]) : 1) * C[i][k][0];
    /* grouped as (gain from x_j) - (gain from x_s), the x_i C^{ii}[0] term with its own fraction */
    dQ[i][i] = (w[i][j] * C[i][j][n] + (i == j ? w[i][i] * C[i][i][0] : 0)) - (w[i][s - 1] * C[i][s - 1][n] + (i == s - 1 ? w[i][i] * C[i][i][0] : 0));
    if (!wp) continue;
    /* MR.4: the rates' own x-derivative w'_ik = sum_a (d w_ik/d T_a) T'_a */
    for (PetscInt k = 0; k < s; k++) {
      if (k != i) dQ[i][k] += mix->x[i] * wp[i][k] * (n == 1 ? (mix->m[i] / mix->m[k]) : 1) * C[i][k][0];
      dQ[i][i] += mix->x[k] * wp[i][k] * C[i][k][n];
    }
    dQ[i][i] += mix->x[i] * wp[i][i] * C[i][i][0];
  }
}

/* w'_ik = d w_ik/d x_j along e_j - e_s from the temperature derivatives T' (MR.4); NULL for constant rates */
static const PetscReal (*RateDerivative(const ImmixMixture *mix, const ImmixMultiRates *rates, const PetscReal dT[], PetscReal wp[NS][NS]))[NS]
{
  if (!rates) return NULL;
  for (PetscInt i = 0; i < mix->s; i++)
    for (PetscInt k = 0; k < mix->s; k++) wp[i][k] = k == i ? rates->dwdT[i][i] * dT[i] : rates->dwdT[i][k] * dT[i] + rates->dwdT[k][i] * dT[k];
  return (const PetscReal (*)[NS])wp;
}

static PetscErrorCode ExactFourth(const ImmixMixture *mix, const ImmixMultiRates *rates, const ImmixMultiHCS *h, ImmixMultiHCSDerivs *der)
{
  const PetscInt s = mix->s;
  PetscReal      C[NS][NS][3], dL[NS][NS], A[NS * NS], rhs[NS * NS], dLam[NS * NS], d = (PetscReal)mix->d, w[NS][NS], wpb[NS][NS];
  PetscReal      pre = 0.25 * d * d * mix->mbar * mix->mbar, v04 = 4.0 / (mix->mbar * mix->mbar);
  PetscBool      sing;

  PetscFunctionBegin;
  der->fourth_exists = h->fourth_exists;
  if (!h->fourth_exists) {
    for (PetscInt i = 0; i < s; i++) {
      der->W[i] = IMMIX_INF;
      for (PetscInt j = 0; j + 1 < s; j++) der->dW[j][i] = IMMIX_INF;
    }
    PetscFunctionReturn(0);
  }
  RateMatrix(s, rates, w);
  PetscCall(PairCoefficients(mix, 2, C));
  for (PetscInt i = 0; i < s; i++)
    for (PetscInt k = 0; k < s; k++) A[i * s + k] = h->L[i][k];
  for (PetscInt j = 0; j + 1 < s; j++) {
    const PetscReal (*wp)[NS] = RateDerivative(mix, rates, der->dT[j], wpb);
    DerivQ(mix, w, wp, C, j, 2, dL); /* same affine structure with C[.][.][2] on the diagonal */
    for (PetscInt i = 0; i < s; i++) {
      PetscReal r = 0;
      dL[i][i] -= 2 * der->dlambda[j];
      for (PetscInt k = 0; k < s; k++) {
        r += dL[i][k] * h->Lambda4[k];
        r += pre * w[i][k] * C[i][k][1] * (der->dp[j][i] * h->p[k] + h->p[i] * der->dp[j][k]) / (mix->m[i] * mix->m[k]);
        if (wp) r += pre * wp[i][k] * C[i][k][1] * h->p[i] * h->p[k] / (mix->m[i] * mix->m[k]);
      }
      rhs[j * s + i] = -r; /* M.4.2: Lambda' = -L^{-1} (L' Lambda + D') */
    }
  }
  PetscCall(ImmixDenseSolve(s, A, s - 1, rhs, dLam, NULL, &sing));
  PetscCheck(!sing, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "the fourth-degree HCS matrix is singular: no x-derivative of the fourth moments");
  for (PetscInt i = 0; i < s; i++) {
    der->W[i] = mix->m[i] / (2 * d) * v04 * h->Lambda4[i];
    for (PetscInt j = 0; j + 1 < s; j++) der->dW[j][i] = mix->m[i] / (2 * d) * v04 * dLam[j * s + i];
  }
  PetscFunctionReturn(0);
}

/*
   MR.2: the HCS as equations in the temperature ratios, valid for impurities (row i of
   Q p = lambda p divided by x_i):
     F_i(T, lambda) = sum_k x_k w_ik(T) B_ik - lambda T_i = 0,  B_ik = C^{ik}[1] T_i + (m_i/m_k) C^{ik}[0] T_k,
     G(T) = sum_i x_i T_i - 1 = 0.
   The returned residual: max(|G|, max_i |F_i|/(|lambda T_i| + sum_k |x_k w_ik| (|C^{ik}[1] T_i| + |(m_i/m_k) C^{ik}[0] T_k|))); F needs 2s+1 entries.
   Jacobian (MR.3), row-major (s+1)^2, columns T_1..T_s, lambda:
     dF_i/dT_a = delta_ia [sum_k x_k (w_ik C^{ik}[1] + dw_ik/dT_i B_ik) - lambda]
                 + x_a [w_ia (m_i/m_a) C^{ia}[0] + (a != i) dw_ia/dT_a B_ia],
     dF_i/dlambda = -T_i,  dG/dT_a = x_a.
*/
static PetscReal TemperatureSystem(const ImmixMixture *mix, const PetscReal w[NS][NS], const PetscReal dwdT[NS][NS], PetscReal C[NS][NS][3], const PetscReal T[], PetscReal lambda, PetscReal F[], PetscReal J[], PetscReal B[NS][NS])
{
  const PetscInt s = mix->s, n = s + 1;
  PetscReal      res;
  for (PetscInt i = 0; i < s; i++)
    for (PetscInt k = 0; k < s; k++) B[i][k] = C[i][k][1] * T[i] + (mix->m[i] / mix->m[k]) * C[i][k][0] * T[k];
  F[s] = -1;
  for (PetscInt i = 0; i < s; i++) {
    PetscReal diag = -lambda, mag = PetscAbsReal(lambda * T[i]);
    F[i] = -lambda * T[i];
    F[s] += mix->x[i] * T[i];
    for (PetscInt k = 0; k < s; k++) {
      F[i] += mix->x[k] * w[i][k] * B[i][k];
      mag += PetscAbsReal(mix->x[k] * w[i][k]) * (PetscAbsReal(C[i][k][1] * T[i]) + PetscAbsReal((mix->m[i] / mix->m[k]) * C[i][k][0] * T[k]));
      diag += mix->x[k] * (w[i][k] * C[i][k][1] + dwdT[i][k] * B[i][k]);
    }
    for (PetscInt a = 0; a < s; a++) J[i * n + a] = mix->x[a] * (w[i][a] * (mix->m[i] / mix->m[a]) * C[i][a][0] + (a != i ? dwdT[a][i] * B[i][a] : 0));
    J[i * n + i] += diag;
    J[i * n + s] = -T[i];
    J[s * n + i] = mix->x[i];
    F[n + i]     = mag; /* scratch: the size of the terms of equation i */
  }
  J[s * n + s] = 0;
  res          = PetscAbsReal(F[s]);
  for (PetscInt i = 0; i < s; i++) res = PetscMax(res, PetscAbsReal(F[i]) / (F[n + i] > 0 ? F[n + i] : 1));
  return res; /* max residual relative to the terms (MR.2) */
}

/* x-derivatives in the temperature form (MR.4): J (T', lambda') = -(dF/dx_j, dG/dx_j), then
   p'_i = (delta_ij - delta_is) T_i + x_i T'_i; needs finite T_i (no ordered impurity) */
static PetscErrorCode TemperatureDerivatives(const ImmixMixture *mix, const ImmixMultiRates *rates, const ImmixMultiHCS *h, ImmixMultiHCSDerivs *der)
{
  const PetscInt s = mix->s, n = s + 1;
  PetscReal      C[NS][NS][3], w[NS][NS], zero[NS][NS], B[NS][NS], F[2 * NS + 1], J[(NS + 1) * (NS + 1)], rhs[(NS + 1) * NS], sol[(NS + 1) * NS];
  PetscBool      sing;

  PetscFunctionBegin;
  for (PetscInt i = 0; i < s; i++) PetscCheck(PetscIsNormalReal(h->T[i]), PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "the HCS temperature T_%" PetscInt_FMT "/T is not finite: no x-derivatives with temperature-dependent rates", i + 1);
  RateMatrix(s, rates, w);
  for (PetscInt i = 0; i < s; i++)
    for (PetscInt k = 0; k < s; k++) zero[i][k] = 0;
  PetscCall(PairCoefficients(mix, 1, C));
  TemperatureSystem(mix, w, rates ? rates->dwdT : zero, C, h->T, h->lambda, F, J, B);
  for (PetscInt j = 0; j + 1 < s; j++) {
    for (PetscInt i = 0; i < s; i++) rhs[j * n + i] = -(w[i][j] * B[i][j] - w[i][s - 1] * B[i][s - 1]);
    rhs[j * n + s] = -(h->T[j] - h->T[s - 1]);
  }
  PetscCall(ImmixDenseSolve(n, J, s - 1, rhs, sol, NULL, &sing));
  PetscCheck(!sing && !h->degenerate, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "the HCS eigenvalue lambda is degenerate (critical point of an impurity): its x-derivatives do not exist");
  for (PetscInt j = 0; j + 1 < s; j++) {
    for (PetscInt i = 0; i < s; i++) {
      der->dT[j][i] = sol[j * n + i];
      der->dp[j][i] = ((i == j) - (i == s - 1)) * h->T[i] + mix->x[i] * der->dT[j][i];
    }
    der->dlambda[j] = sol[j * n + s];
  }
  PetscFunctionReturn(0);
}

/* M.4 in the pressure form (the plain IMM): [Q - lambda I, -p; 1^T, 0] (p', lambda') = (-Q' p, 0) */
static PetscErrorCode PressureDerivatives(const ImmixMixture *mix, const ImmixMultiHCS *h, ImmixMultiHCSDerivs *der)
{
  const PetscInt s = mix->s, n = s + 1;
  PetscReal      C[NS][NS][3], dQ[NS][NS], J[(NS + 1) * (NS + 1)], rhs[(NS + 1) * NS], sol[(NS + 1) * NS], w[NS][NS];
  PetscBool      sing = PETSC_FALSE;

  PetscFunctionBegin;
  RateMatrix(s, NULL, w);
  PetscCall(PairCoefficients(mix, 1, C));
  Bordered(s, h->Q, h->lambda, h->p, J);
  for (PetscInt j = 0; j + 1 < s; j++) {
    DerivQ(mix, w, NULL, C, j, 1, dQ);
    for (PetscInt i = 0; i < s; i++) {
      rhs[j * n + i] = 0;
      for (PetscInt k = 0; k < s; k++) rhs[j * n + i] -= dQ[i][k] * h->p[k];
    }
    rhs[j * n + s] = 0;
  }
  PetscCall(ImmixDenseSolve(n, J, s - 1, rhs, sol, NULL, &sing));
  PetscCheck(!sing && !h->degenerate, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "the HCS eigenvalue lambda is degenerate (critical point of an impurity): its x-derivatives do not exist");
  for (PetscInt j = 0; j + 1 < s; j++) {
    for (PetscInt i = 0; i < s; i++) der->dp[j][i] = sol[j * n + i];
    der->dlambda[j] = sol[j * n + s];
  }
  PetscFunctionReturn(0);
}

/*@
   ImmixMultiHCSDerivativesRates - exact x_j-derivatives of the HCS at constant p, T along e_j - e_s, with pair rates

   Not collective

   Input Parameters:
+  mix - the mixture
.  rates - the pair rates w(T) at the HCS (NULL: the plain IMM, pressure form of M.4)
.  h - the HCS of mix at those rates
-  cum - IMMIX_CUMULANT_GAUSSIAN (W_i = (d+2)/2 p_i T_i/m_i) or IMMIX_CUMULANT_EXACT (the exact
         fourth moments and their derivatives, M.4.2)

   Output Parameter:
.  der - d(p_i*)/dx_j, dlambda/dx_j, W_i, dW_i/dx_j, and with rates d(T_i/T)/dx_j

   Notes:
   With rates, the temperature form MR.4 (dw/dx through T'), which needs finite T_i.

   Errors: PETSC_ERR_USER_INPUT when lambda is degenerate (critical point of an impurity),
   when a T_i/T is not finite (with rates), or when the fourth-degree matrix is singular
   (exact cumulant).

.seealso: ImmixMultiHCSDerivatives(), ImmixMultiAssembleRates()
@*/
PetscErrorCode ImmixMultiHCSDerivativesRates(const ImmixMixture *mix, const ImmixMultiRates *rates, const ImmixMultiHCS *h, ImmixCumulant cum, ImmixMultiHCSDerivs *der)
{
  const PetscInt s = mix->s;
  PetscReal      d = (PetscReal)mix->d;

  PetscFunctionBegin;
  PetscCall(PetscMemzero(der, sizeof(*der)));
  der->s = s;
  if (s > 1) {
    if (rates) PetscCall(TemperatureDerivatives(mix, rates, h, der));
    else PetscCall(PressureDerivatives(mix, h, der));
  }
  if (cum == IMMIX_CUMULANT_GAUSSIAN) {
    /* W_i = (d+2)/2 p_i T_i/m_i;  dW_i/dx_j = (d+2)/(2 m_i) (2 T_i p_i' - T_i^2 (delta_ij - delta_is)) */
    der->fourth_exists = PETSC_TRUE;
    for (PetscInt i = 0; i < s; i++) {
      PetscReal Ti = h->T[i];
      der->W[i] = PetscIsInfReal(Ti) ? IMMIX_INF : 0.5 * (d + 2) * h->p[i] * Ti / mix->m[i];
      for (PetscInt j = 0; j + 1 < s; j++) der->dW[j][i] = PetscIsInfReal(Ti) ? IMMIX_INF : 0.5 * (d + 2) * (2 * Ti * der->dp[j][i] - Ti * Ti * ((i == j) - (i == s - 1))) / mix->m[i];
    }
  } else PetscCall(ExactFourth(mix, rates, h, der));
  PetscFunctionReturn(0);
}

/*@
   ImmixMultiHCSDerivatives - exact x_j-derivatives of the plain-IMM HCS at constant p, T along e_j - e_s (M.4)

   Not collective

   Input Parameters:
+  mix - the mixture
.  h - its HCS (ImmixMultiHCSCompute())
-  cum - the cumulant of W_i (gaussian or exact)

   Output Parameter:
.  der - dp[j][i] = d(p_i*)/dx_j, dlambda[j], W_i, dW[j][i], j = 0..s-2

   Notes:
   The bordered system [Q - lambda I, -p; 1^T, 0] (p', lambda') = (-Q' p, 0).

   Errors: those of ImmixMultiHCSDerivativesRates().

.seealso: ImmixMultiHCSDerivativesRates(), ImmixMultiAssemble()
@*/
PetscErrorCode ImmixMultiHCSDerivatives(const ImmixMixture *mix, const ImmixMultiHCS *h, ImmixCumulant cum, ImmixMultiHCSDerivs *der)
{
  PetscFunctionBegin;
  PetscCall(ImmixMultiHCSDerivativesRates(mix, NULL, h, cum, der));
  PetscFunctionReturn(0);
}

/*@
   ImmixMultiHCSSolveRates - the HCS of an IMM whose pair rates depend on the temperature ratios (the improved Maxwell model, MR.5)

   Not collective

   Input Parameters:
+  mix - the mixture
.  fn - the rates w(T) at the temperature ratios T_i/T
.  ctx - fn's context
-  tol - the relative residual at which Newton stops

   Output Parameters:
+  rates - w(T*) at the solution
-  h - the HCS: every field, the T_i/T and lambda of the Newton solution

   Notes:
   Newton on (ln T_i, lambda) for the equations F_i/T_i = 0 (differences of cooling rates:
   F_i itself is not monotone in T_i and Newton on it can run to the wrong side) with the
   Jacobian MR.3 (rescaled); each step is limited to a factor e^2 in any T_i and halved until
   the relative residual decreases (T_i spans many decades in the tracer limit: T_1/T ~ mu^3
   for heavy impurities).  Start: the HCS at the rates of equal temperatures (T_i = 1 where
   that state is ordered).  Then the Perron HCS at the converged rates w(T*) fills every
   field (M.2-M.3) and must give the same lambda with no ordered species (checked).

   Errors: PETSC_ERR_NOT_CONVERGED after 100 Newton steps, on a singular Jacobian, when Newton
   stalls above 100 tol, or when the Perron check fails; fn's errors.

.seealso: ImmixMultiHCSComputeRates(), ImmixMultiHCSResidualRates(), ImmixCollisionHCS()
@*/
PetscErrorCode ImmixMultiHCSSolveRates(const ImmixMixture *mix, ImmixMultiRatesFn fn, void *ctx, PetscReal tol, ImmixMultiRates *rates, ImmixMultiHCS *h)
{
  const PetscInt s = mix->s, n = s + 1, maxit = 100;
  PetscReal      C[NS][NS][3], B[NS][NS], T[NS], F[2 * NS + 1], J[(NS + 1) * (NS + 1)], dy[NS + 1], lam, res = IMMIX_INF;
  PetscBool      sing;
  PetscInt       it;

  PetscFunctionBegin;
  for (PetscInt i = 0; i < s; i++) T[i] = 1;
  PetscCall(fn(ctx, mix, T, rates));
  PetscCall(ImmixMultiHCSComputeRates(mix, rates, h));
  {
    PetscBool ordered = PETSC_FALSE;
    PetscReal sum     = 0;
    for (PetscInt i = 0; i < s; i++) {
      if (PetscIsNormalReal(h->T[i]) && h->T[i] > 0 && !h->ordered[i]) T[i] = h->T[i];
      ordered = (PetscBool)(ordered || h->ordered[i] || PetscIsInfReal(h->T[i]));
    }
    if (ordered) /* the ordered Perron vector starves the gas: start from equal gas temperatures */
      for (PetscInt i = 0; i < s; i++) T[i] = 1;
    for (PetscInt i = 0; i < s; i++) sum += mix->x[i] * T[i];
    for (PetscInt i = 0; i < s; i++) T[i] /= sum;
    lam = ordered ? h->lambda_gas : h->lambda;
  }
  PetscCall(PairCoefficients(mix, 1, C));
  for (it = 0;; it++) {
    PetscReal step = 1, resn = IMMIX_INF, Tn[NS], Fn[2 * NS + 1], Jn[(NS + 1) * (NS + 1)];
    PetscCall(fn(ctx, mix, T, rates));
    res = TemperatureSystem(mix, rates->w, rates->dwdT, C, T, lam, F, J, B);
    if (res <= tol) break;
    PetscCheck(it < maxit, PETSC_COMM_SELF, PETSC_ERR_NOT_CONVERGED, "HCS with temperature-dependent rates: the temperature ratios did not converge (relative residual %g after %" PetscInt_FMT " Newton steps, tolerance %g)", (double)res, it, (double)tol);
    /* the equations divided by T_i: zeta-differences, monotone in ln T_i where F_i is not */
    for (PetscInt r = 0; r < n; r++) {
      PetscReal sc = r < s ? 1 / T[r] : 1;
      for (PetscInt a = 0; a < s; a++) J[r * n + a] = (J[r * n + a] * T[a] - (a == r ? F[r] : 0)) * sc; /* d/d ln T_a */
      J[r * n + s] *= sc;
      F[r] *= -sc;
    }
    PetscCall(ImmixDenseSolve(n, J, 1, F, dy, NULL, &sing));
    PetscCheck(!sing, PETSC_COMM_SELF, PETSC_ERR_NOT_CONVERGED, "HCS with temperature-dependent rates: singular Jacobian at Newton step %" PetscInt_FMT, it);
    for (PetscInt k = 0; k < s; k++) step = PetscMin(step, 2.0 / PetscMax(PetscAbsReal(dy[k]), 1e-300));
    for (int half = 0; half < 60; half++, step *= 0.5) { /* backtracking: a smaller relative residual */
      for (PetscInt k = 0; k < s; k++) Tn[k] = T[k] * PetscExpReal(step * dy[k]);
      PetscCall(fn(ctx, mix, Tn, rates));
      resn = TemperatureSystem(mix, rates->w, rates->dwdT, C, Tn, lam + step * dy[s], Fn, Jn, B);
      if (resn < res) break;
    }
    /* no descent: at rounding level if the residual is near the tolerance, else stalled */
    PetscCheck(resn < res || res <= 100 * tol, PETSC_COMM_SELF, PETSC_ERR_NOT_CONVERGED, "HCS with temperature-dependent rates: Newton stalled at relative residual %g (step %" PetscInt_FMT ", tolerance %g)", (double)res, it, (double)tol);
    if (!(resn < res)) break;
    for (PetscInt k = 0; k < s; k++) T[k] = Tn[k];
    lam += step * dy[s];
  }
  PetscCall(fn(ctx, mix, T, rates));
  PetscCall(ImmixMultiHCSComputeRates(mix, rates, h));
  /* the Perron state at w(T*) is the same state: same lambda, no ordered impurity (a
     consistency check; its T_i, from the row formula M.2.4, lose digits as 1/gap when
     T_i >> 1, so the root itself is kept and the fourth degree is redone with it) */
  PetscCheck(PetscAbsReal(h->lambda - lam) <= 1e-10 * PetscAbsReal(lam) + 1e-14, PETSC_COMM_SELF, PETSC_ERR_NOT_CONVERGED, "HCS with temperature-dependent rates: the Perron root at the converged rates is %.15g, the Newton root %.15g", (double)h->lambda, (double)lam);
  for (PetscInt i = 0; i < s; i++) PetscCheck(!h->ordered[i], PETSC_COMM_SELF, PETSC_ERR_NOT_CONVERGED, "HCS with temperature-dependent rates: species %" PetscInt_FMT " is ordered at the converged rates", i + 1);
  h->lambda = lam;
  for (PetscInt i = 0; i < s; i++) {
    h->T[i] = T[i];
    h->p[i] = mix->x[i] * T[i];
  }
  {
    PetscReal w[NS][NS];
    RateMatrix(s, rates, w);
    PetscCall(FourthDegree(mix, w, h));
    FourthCumulants(mix, h);
  }
  PetscFunctionReturn(0);
}

/*@
   ImmixMultiHCSResidualRates - the largest residual of the HCS equations MR.2 at a state

   Not collective

   Input Parameters:
+  mix - the mixture
.  rates - the pair rates (NULL: the plain IMM)
-  h - the state (its T_i/T and lambda are used)

   Output Parameter:
.  res - the maximum over the equations, each relative to the size of its terms

.seealso: ImmixMultiHCSSolveRates()
@*/
PetscErrorCode ImmixMultiHCSResidualRates(const ImmixMixture *mix, const ImmixMultiRates *rates, const ImmixMultiHCS *h, PetscReal *res)
{
  const PetscInt s = mix->s;
  PetscReal      C[NS][NS][3], w[NS][NS], zero[NS][NS], B[NS][NS], F[2 * NS + 1], J[(NS + 1) * (NS + 1)];

  PetscFunctionBegin;
  RateMatrix(s, rates, w);
  for (PetscInt i = 0; i < s; i++)
    for (PetscInt k = 0; k < s; k++) zero[i][k] = 0;
  PetscCall(PairCoefficients(mix, 1, C));
  *res = TemperatureSystem(mix, w, rates ? rates->dwdT : zero, C, h->T, h->lambda, F, J, B);
  PetscFunctionReturn(0);
}

/*@
   ImmixMultiHCSView - prints an HCS of s species: lambda (and of the gas block), xi, and per species x, m, p*, T_i/T, Lambda4 and phase

   Collective

   Input Parameters:
+  mix - the mixture
.  h - its HCS
-  v - an ASCII viewer

.seealso: ImmixMultiHCSCompute(), ImmixHCSSolverView()
@*/
PetscErrorCode ImmixMultiHCSView(const ImmixMixture *mix, const ImmixMultiHCS *h, PetscViewer v)
{
  PetscFunctionBegin;
  PetscCall(PetscViewerASCIIPrintf(v, "HCS of %" PetscInt_FMT " species: lambda = %.15g (gas block %.15g)%s, xi = %.15g (fourth moments %s)\n", h->s, (double)h->lambda, (double)h->lambda_gas, h->degenerate ? " DEGENERATE" : "", (double)h->xi, h->fourth_exists ? "steady" : "diverge"));
  for (PetscInt i = 0; i < h->s; i++)
    PetscCall(PetscViewerASCIIPrintf(v, "  species %" PetscInt_FMT ": x = %.6g m = %.6g p* = %.15g T_i/T = %.15g Lambda4 = %.10g%s\n", i + 1, (double)mix->x[i], (double)mix->m[i], (double)h->p[i], (double)h->T[i], (double)h->Lambda4[i], h->impurity[i] ? (h->ordered[i] ? " impurity, ordered phase" : " impurity, disordered phase") : ""));
  PetscFunctionReturn(0);
}
