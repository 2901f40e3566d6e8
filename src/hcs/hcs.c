/*
   Homogeneous cooling state of the binary IMM mixture (seed sect. 3), assembled from
   the collisional moment engine (include/immix/moments.h); the paper's closed forms
   (eqs. 3.5-3.7, 3.15-3.17, 3.20-3.26) are independent checks in tests/test_hcs.c and
   are implemented separately in ImmixHCSTracer().

   Second degree.  With p_i = n_i T_i and <V^2>_i = d T_i/m_i, eq. (2.18) in engine form
   (C^{ij} = ImmixCollisionMomentIsotropic(d, a_ij, 1), a_ij = mu_ji (1 + alpha_ij)):
     d p_i/d tau = sum_j Q_ij p_j,
     Q_ii = sum_j x_j C^{ij}[1] + x_i C^{ii}[0],   Q_ij = x_i (m_i/m_j) C^{ij}[0]  (i != j),
   Q = -A/d of eqs. (3.5)-(3.6).  The HCS is the dominant eigenvector: p_i* = p_i/p and
   T ∝ exp(lambda tau) with lambda the largest eigenvalue (eq. 3.7).  The eigenproblem is
   solved without cancellation for every x1 in [0, 1] (see SolveSecondDegree).

   Fourth degree.  Lambda_i = x_i <V^4>_i / v0^4, v0^2 = 2T/mbar; with
   C^{ij} = ImmixCollisionMomentIsotropic(d, a_ij, 2):
     d Lambda_i/d tau = sum_j L_ij Lambda_j + D_i                               (eq. 3.10)
     L_ii = -2 lambda + sum_j x_j C^{ij}[2] + x_i C^{ii}[0],  L_ij = x_i C^{ij}[0] (i != j),
     D_i  = (d mbar/2)^2 sum_j C^{ij}[1] p_i* p_j* / (m_i m_j),
   and the steady state is M(inf) = -L^{-1} D (eq. 3.19 reads L^{-1} D: misprint), which
   is reached only when the largest eigenvalue xi of L is negative.
*/
#include <immix/hcs.h>
#include <immix/moments.h>

/* Q of the second-degree system; q12 = Q12/x1, q21 = Q21/x2 (finite as x_i -> 0) */
static PetscErrorCode SecondDegreeMatrix(const ImmixMixture *mix, PetscReal Q[2][2], PetscReal *q12, PetscReal *q21);

PetscErrorCode ImmixHCSSecondDegreeMatrix(const ImmixMixture *mix, PetscReal Q[2][2])
{
  PetscReal q12, q21;

  PetscFunctionBegin;
  PetscCall(SecondDegreeMatrix(mix, Q, &q12, &q21));
  PetscFunctionReturn(0);
}

static PetscErrorCode SecondDegreeMatrix(const ImmixMixture *mix, PetscReal Q[2][2], PetscReal *q12, PetscReal *q21)
{
  PetscReal C[2][2][2];

  PetscFunctionBegin;
  for (int i = 0; i < 2; i++)
    for (int j = 0; j < 2; j++) PetscCall(ImmixCollisionMomentIsotropic(mix->ctx, mix->d, ImmixMomentumFactor(mix, i, j), 1, C[i][j]));
  for (int i = 0; i < 2; i++) {
    Q[i][i] = mix->x[i] * C[i][i][0];
    for (int j = 0; j < 2; j++) Q[i][i] += mix->x[j] * C[i][j][1];
  }
  *q12    = (mix->m[0] / mix->m[1]) * C[0][1][0];
  *q21    = (mix->m[1] / mix->m[0]) * C[1][0][0];
  Q[0][1] = mix->x[0] * (*q12);
  Q[1][0] = mix->x[1] * (*q21);
  PetscFunctionReturn(0);
}

/*
   Largest eigenvalue and eigenvector of the 2x2 matrix with nonnegative off-diagonal
   entries, without cancellation.  s = Q11 - Q22, r = sqrt(s^2 + 4 Q12 Q21) >= |s|.
   s >= 0 (species-1 mode dominant): Q11 - lambda = -2 Q12 Q21/(s + r),
       p2/p1 = 2 Q21/(s + r);
   s < 0: Q22 - lambda = -2 Q12 Q21/(r - s), p1/p2 = 2 Q12/(r - s).
*/
static void DominantEigen(const PetscReal Q[2][2], PetscReal *lambda, PetscReal *ratio, PetscBool *first)
{
  PetscReal s = Q[0][0] - Q[1][1], r = PetscSqrtReal(s * s + 4 * Q[0][1] * Q[1][0]);
  if (s >= 0) {
    *lambda = Q[0][0] + (s + r > 0 ? 2 * Q[0][1] * Q[1][0] / (s + r) : 0);
    *ratio  = s + r > 0 ? 2 * Q[1][0] / (s + r) : 0; /* p2/p1 */
    *first  = PETSC_TRUE;
  } else {
    *lambda = Q[1][1] + 2 * Q[0][1] * Q[1][0] / (r - s);
    *ratio  = 2 * Q[0][1] / (r - s); /* p1/p2 */
    *first  = PETSC_FALSE;
  }
}

static PetscErrorCode SolveSecondDegree(const ImmixMixture *mix, ImmixHCS *h)
{
  PetscReal Q[2][2] = {{0}}, q12 = 0, q21 = 0, ratio, p2_over_x2;
  PetscBool first;

  PetscFunctionBegin;
  PetscCall(SecondDegreeMatrix(mix, Q, &q12, &q21));
  DominantEigen(Q, &h->lambda, &ratio, &first);
  {
    PetscReal s = Q[0][0] - Q[1][1], r = PetscSqrtReal(s * s + 4 * Q[0][1] * Q[1][0]);
    if (first) { /* p2/p1 = ratio */
      h->p[0]       = 1.0 / (1.0 + ratio);
      h->p[1]       = ratio / (1.0 + ratio);
      h->p1_over_x1 = mix->x[0] > 0 ? h->p[0] / mix->x[0] : IMMIX_INF;
      p2_over_x2    = s + r > 0 ? 2 * q21 / (s + r) * h->p[0] : (mix->x[1] > 0 ? h->p[1] / mix->x[1] : IMMIX_INF);
    } else { /* p1/p2 = ratio */
      h->p[1]       = 1.0 / (1.0 + ratio);
      h->p[0]       = ratio / (1.0 + ratio);
      h->p1_over_x1 = 2 * q12 / (r - s) * h->p[1];
      p2_over_x2    = mix->x[1] > 0 ? h->p[1] / mix->x[1] : IMMIX_INF;
    }
  }
  h->E1_E = h->p[0];
  /* gamma = T1/T2 = (p1/x1)/(p2/x2) */
  if (PetscIsInfReal(h->p1_over_x1)) h->gamma = IMMIX_INF;
  else if (PetscIsInfReal(p2_over_x2)) h->gamma = 0;
  else h->gamma = h->p1_over_x1 / p2_over_x2;
  PetscFunctionReturn(0);
}

static PetscErrorCode SolveFourthDegree(const ImmixMixture *mix, ImmixHCS *h)
{
  PetscReal C[2][2][3], pre = 0.25 * mix->d * mix->d * mix->mbar * mix->mbar, det, ratio;
  PetscBool first;

  PetscFunctionBegin;
  for (int i = 0; i < 2; i++)
    for (int j = 0; j < 2; j++) PetscCall(ImmixCollisionMomentIsotropic(mix->ctx, mix->d, ImmixMomentumFactor(mix, i, j), 2, C[i][j]));
  for (int i = 0; i < 2; i++) {
    h->L[i][i] = -2 * h->lambda + mix->x[i] * C[i][i][0];
    h->D[i]    = 0;
    for (int j = 0; j < 2; j++) {
      h->L[i][i] += mix->x[j] * C[i][j][2];
      h->D[i] += pre * C[i][j][1] * h->p[i] * h->p[j] / (mix->m[i] * mix->m[j]);
    }
  }
  h->L[0][1] = mix->x[0] * C[0][1][0];
  h->L[1][0] = mix->x[1] * C[1][0][0];
  DominantEigen((const PetscReal(*)[2])h->L, &h->xi, &ratio, &first);
  h->fourth_exists      = h->xi < 0 ? PETSC_TRUE : PETSC_FALSE;
  h->Lambda4_gas_steady = h->fourth_exists;
  det              = h->L[0][0] * h->L[1][1] - h->L[0][1] * h->L[1][0];
  if (h->fourth_exists && det != 0) { /* M(inf) = -L^{-1} D */
    h->Lambda4[0] = -(h->L[1][1] * h->D[0] - h->L[0][1] * h->D[1]) / det;
    h->Lambda4[1] = -(-h->L[1][0] * h->D[0] + h->L[0][0] * h->D[1]) / det;
  } else h->Lambda4[0] = h->Lambda4[1] = IMMIX_INF;
  PetscFunctionReturn(0);
}

/* critical mass ratios (eq. 3.21) and tracer-phase labels, shared by both routes */
static void TracerPhase(const ImmixMixture *mix, ImmixHCS *h)
{
  PetscReal d = (PetscReal)mix->d, a12 = mix->alpha[0][1], a22 = mix->alpha[1][1], b12 = mix->beta[0][1];
  PetscReal w = PetscSqrtReal(0.5 * (1 + a22 * a22));
  h->lambda0[0]    = -(1 + b12) * (3 - b12) / (4 * d); /* eq. 3.21.1 */
  h->lambda0[1]    = -(1 - a22 * a22) / (2 * d);       /* eq. 3.20.1 */
  h->mu_minus      = (a12 - w) / (1 + w);              /* eq. 3.21 */
  h->mu_plus       = w < 1 ? (a12 + w) / (1 - w) : IMMIX_INF;
  h->ordered       = h->lambda0[0] > h->lambda0[1] ? PETSC_TRUE : PETSC_FALSE;
  h->dist_critical = IMMIX_INF;
  if (h->mu_minus > 0) h->dist_critical = PetscAbsReal(PetscLogReal(mix->mu / h->mu_minus));
  if (!PetscIsInfReal(h->mu_plus)) h->dist_critical = PetscMin(h->dist_critical, PetscAbsReal(PetscLogReal(mix->mu / h->mu_plus)));
}

PetscErrorCode ImmixHCSCompute(const ImmixMixture *mix, ImmixHCS *h)
{
  PetscFunctionBegin;
  PetscCall(ImmixMixtureCheckBinary(mix, "the binary HCS solver"));
  PetscCall(PetscMemzero(h, sizeof(*h)));
  PetscCall(SolveSecondDegree(mix, h));
  PetscCall(SolveFourthDegree(mix, h));
  TracerPhase(mix, h);
  PetscFunctionReturn(0);
}

/*
   Tracer limit x1 -> 0: the paper's closed forms, coded independently of the engine.
   Disordered (lambda2^(0) > lambda1^(0)): lambda = lambda2^(0), E1/E = 0, gamma eq. 3.22,
   xi = max(omega11, omega22) (eq. 3.24), Lambda4^(1) = 0, Lambda4^(2) eq. 3.26.
   Ordered: lambda = lambda1^(0), E1/E eq. 3.23, gamma = inf, xi eq. 3.25 (> 0): the
   fourth moments grow without bound.
*/
PetscErrorCode ImmixHCSTracer(const ImmixMixture *mix, ImmixHCS *h)
{
  PetscReal d = (PetscReal)mix->d, a11 = mix->alpha[0][0], a22 = mix->alpha[1][1], a12 = mix->alpha[0][1];
  PetscReal b12 = mix->beta[0][1], b21 = mix->beta[1][0], mu12 = mix->mred[0][1];
  PetscReal nu11, nu22, om11, om22;

  PetscFunctionBegin;
  PetscCall(ImmixMixtureCheckBinary(mix, "the tracer-limit closed forms"));
  PetscCall(PetscMemzero(h, sizeof(*h)));
  TracerPhase(mix, h);
  h->lambda = h->ordered ? h->lambda0[0] : h->lambda0[1];
  if (h->ordered) {
    h->E1_E       = (a22 * a22 - 1 + 0.5 * (1 + b12) * (3 - b12)) / (a22 * a22 - 1 + (1 + b12) * (1 - a12)); /* eq. 3.23 */
    h->gamma      = IMMIX_INF;
    h->p1_over_x1 = IMMIX_INF;
  } else {
    h->E1_E       = 0;
    h->gamma      = (1 + b12) * (1 + b21) / ((1 + b12) * (3 - b12) + 2 * (a22 * a22 - 1)); /* eq. 3.22 */
    h->p1_over_x1 = h->gamma;                                                              /* T2 = T as x1 -> 0 */
  }
  h->p[0] = h->E1_E;
  h->p[1] = 1 - h->E1_E;
  /* eq. 3.15 at x1 = 0 (x2 = 1) and its 1 <-> 2 partner at x2 = 1 */
  nu11 = (1 + b12) * (3 - b12) / (16 * d * (d + 2)) * (3 * b12 * b12 - 6 * b12 + 8 * d + 7);
  nu22 = (1 + a22) / (8 * d * (d + 2)) * (9 - 4 * d * (a22 - 3) - 17 * a22 + 3 * a22 * a22 - 3 * a22 * a22 * a22);
  om11 = -2 * h->lambda - nu11; /* eq. 3.13 with zeta* = -lambda */
  om22 = -2 * h->lambda - nu22;
  h->xi = 0.5 * (om11 + om22 + PetscAbsReal(om11 - om22)); /* eq. 3.24 */
  h->fourth_exists = h->xi < 0 ? PETSC_TRUE : PETSC_FALSE;
  /* At x1 = 0 the limits x1 -> 0 and tau -> inf do not commute: the impurities feed the
     gas's fourth moment through L21 Lambda4^(1), with Lambda4^(1) = O(x1 exp(omega11 tau))
     in the disordered phase.  Taking x1 -> 0 first, the gas moment is steady whenever
     omega22 < 0 (eq. 3.26), and the impurity moment Lambda4^(1) -> 0 if omega11 < 0 while
     <V^4>_1 grows without bound if omega11 > 0 (reported as inf).  In the ordered phase
     Lambda4^(1) = O(1/x1) and both diverge (sect. 3.1, fig. 4). */
  h->Lambda4_gas_steady = (!h->ordered && om22 < 0) ? PETSC_TRUE : PETSC_FALSE;
  h->Lambda4[1]         = h->Lambda4_gas_steady ? 0.25 * d * (d + 2) * mu12 * mu12 * (3 * a22 * a22 - 6 * a22 + 4 * d - 1) / (6 * a22 - 3 * a22 * a22 + 4 * d - 7) : IMMIX_INF; /* eq. 3.26 */
  h->Lambda4[0]         = (h->Lambda4_gas_steady && om11 < 0) ? 0 : IMMIX_INF;
  (void)a11;
  PetscFunctionReturn(0);
}

/* eq. 3.18: M(tau) = exp(L tau) [M(0) - M(inf)] + M(inf), 2x2 exponential in closed form */
PetscErrorCode ImmixHCSFourthRelax(const ImmixHCS *h, const PetscReal M0[2], PetscReal tau, PetscReal M[2])
{
  PetscReal t = 0.5 * (h->L[0][0] + h->L[1][1]), det = h->L[0][0] * h->L[1][1] - h->L[0][1] * h->L[1][0];
  PetscReal q = PetscSqrtReal(PetscMax(t * t - det, 0)), Minf[2], dM[2], ch, sh;

  PetscFunctionBegin;
  PetscCheck(det != 0, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "the fourth-degree matrix L is singular: no particular solution M(inf)");
  Minf[0] = -(h->L[1][1] * h->D[0] - h->L[0][1] * h->D[1]) / det;
  Minf[1] = -(-h->L[1][0] * h->D[0] + h->L[0][0] * h->D[1]) / det;
  dM[0]   = M0[0] - Minf[0];
  dM[1]   = M0[1] - Minf[1];
  ch      = PetscCoshReal(q * tau);
  sh      = q > 0 ? PetscSinhReal(q * tau) / q : tau;
  /* exp(L tau) = exp(t tau) [cosh(q tau) I + sinh(q tau)/q (L - t I)] */
  for (int i = 0; i < 2; i++) M[i] = Minf[i] + PetscExpReal(t * tau) * (ch * dM[i] + sh * ((h->L[i][0] - (i == 0 ? t : 0)) * dM[0] + (h->L[i][1] - (i == 1 ? t : 0)) * dM[1]));
  PetscFunctionReturn(0);
}
