/*
   Homogeneous cooling state of the binary IMM mixture (seed sect. 3): the s-species
   solver (src/hcs/multi.c, docs/multicomponent.md M.2-M.3) for s = 2, in the binary
   variables of immix/hcs.h.  The paper's closed forms (eqs. 3.5-3.7, 3.15-3.17,
   3.20-3.26) are independent checks in tests/test_hcs.c and are implemented separately
   in ImmixHCSTracer().

   Second degree: d p_i/d tau = sum_j Q_ij p_j (Q = -A/d of eqs. 3.5-3.6); the HCS is the
   Perron pair of Q, lambda its largest eigenvalue (eq. 3.7), formed without cancellation
   for every x1 in [0, 1] (ImmixEig2 and the row formula M.2.4 for T_i = p_i/x_i).
   Fourth degree: d Lambda_i/d tau = sum_j L_ij Lambda_j + D_i (eq. 3.10), steady state
   M(inf) = -L^{-1} D (eq. 3.19 reads L^{-1} D: misprint) when the largest eigenvalue xi
   of L is negative.
*/
#include <immix/hcs.h>
#include <immix/multi.h>
#include "binary.h"

/*@
   ImmixHCSSecondDegreeMatrix - the binary second-degree matrix Q, d p_i/d tau = sum_j Q_ij p_j (Q = -A/d of seed eqs. 3.5-3.6)

   Not collective

   Input Parameter:
.  mix - the binary mixture

   Output Parameter:
.  Q - the matrix, units nu (assembled from the engine by ImmixMultiHCSSecondDegreeMatrix())

   Errors: PETSC_ERR_SUP for a mixture that is not binary.

.seealso: ImmixMultiHCSSecondDegreeMatrix(), ImmixHCSCompute()
@*/
PetscErrorCode ImmixHCSSecondDegreeMatrix(const ImmixMixture *mix, PetscReal Q[2][2])
{
  PetscReal Qs[IMMIX_MAXS][IMMIX_MAXS];

  PetscFunctionBegin;
  PetscCall(ImmixMixtureCheckBinary(mix, "the binary second-degree HCS matrix"));
  PetscCall(ImmixMultiHCSSecondDegreeMatrix(mix, Qs));
  for (int i = 0; i < 2; i++)
    for (int j = 0; j < 2; j++) Q[i][j] = Qs[i][j];
  PetscFunctionReturn(0);
}

static void TracerPhase(const ImmixMixture *, ImmixHCS *);

/* the binary fields of an s = 2 HCS (gamma = T1/T2: inf for an ordered species 1, 0 for an ordered species 2) */
void ImmixHCSFromMulti(const ImmixMixture *mix, const ImmixMultiHCS *m, ImmixHCS *h)
{
  h->lambda     = m->lambda;
  h->p1_over_x1 = m->T[0];
  if (PetscIsInfReal(m->T[0])) h->gamma = IMMIX_INF;
  else if (PetscIsInfReal(m->T[1])) h->gamma = 0;
  else h->gamma = m->T[0] / m->T[1];
  for (int i = 0; i < 2; i++) {
    h->p[i]       = m->p[i];
    h->D[i]       = m->D[i];
    h->Lambda4[i] = m->Lambda4[i];
    for (int j = 0; j < 2; j++) h->L[i][j] = m->L[i][j];
  }
  h->E1_E               = m->p[0];
  h->xi                 = m->xi;
  h->fourth_exists      = m->fourth_exists;
  h->Lambda4_gas_steady = m->fourth_exists;
  TracerPhase(mix, h);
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

/*@
   ImmixHCSCompute - the exact homogeneous cooling state of the binary IMM, for any x1 in [0, 1] (seed sect. 3)

   Not collective

   Input Parameter:
.  mix - the binary mixture

   Output Parameter:
.  h - lambda (eq. 3.7), p_i*, gamma = T1/T2, E1/E, the fourth degree L, D, xi, Lambda4
       (eqs. 3.10-3.20; -L^{-1} D where xi < 0, eq. 3.19 has a misprint), and the tracer-phase
       labels (lambda_i^(0), mu_minus, mu_plus, ordered, dist_critical); units
       n = T = m2 = nu = 1

   Notes:
   The s-species solver (ImmixMultiHCSCompute(), M.2-M.3) for s = 2, stable down to x1 = 0.
   The paper's closed forms are ImmixHCSTracer(), an independent check.

   Errors: PETSC_ERR_SUP for a mixture that is not binary.

.seealso: ImmixHCSTracer(), ImmixMultiHCSCompute(), ImmixHCSSolverSolve()
@*/
PetscErrorCode ImmixHCSCompute(const ImmixMixture *mix, ImmixHCS *h)
{
  ImmixMultiHCS m;

  PetscFunctionBegin;
  PetscCall(ImmixMixtureCheckBinary(mix, "the binary HCS solver"));
  PetscCall(PetscMemzero(h, sizeof(*h)));
  PetscCall(ImmixMultiHCSCompute(mix, &m));
  ImmixHCSFromMulti(mix, &m, h);
  PetscFunctionReturn(0);
}

/*
   Tracer limit x1 -> 0: the paper's closed forms, coded independently of the engine.
   Disordered (lambda2^(0) > lambda1^(0)): lambda = lambda2^(0), E1/E = 0, gamma eq. 3.22,
   xi = max(omega11, omega22) (eq. 3.24), Lambda4^(1) = 0, Lambda4^(2) eq. 3.26.
   Ordered: lambda = lambda1^(0), E1/E eq. 3.23, gamma = inf, xi eq. 3.25 (> 0): the
   fourth moments grow without bound.
*/
/*@
   ImmixHCSTracer - the tracer-limit (x1 -> 0) closed forms of the binary HCS (seed sect. 3.1, eqs. 3.20.1-3.26)

   Not collective

   Input Parameter:
.  mix - the binary mixture (x1 is not used)

   Output Parameter:
.  h - the HCS at x1 -> 0: disordered (lambda2^(0) > lambda1^(0)): lambda = lambda2^(0), E1/E = 0,
       gamma eq. 3.22, xi eq. 3.24, Lambda4^(2) eq. 3.26; ordered: lambda = lambda1^(0), E1/E
       eq. 3.23, gamma = inf, xi eq. 3.25 (> 0)

   Notes:
   Coded independently of the engine.  At x1 = 0 the limits x1 -> 0 and tau -> inf do not
   commute: taking x1 -> 0 first, the gas moment is steady when omega22 < 0 (eq. 3.26), the
   impurity moment Lambda4^(1) is 0 if omega11 < 0 and +inf otherwise; in the ordered phase
   both are +inf (Lambda4_gas_steady tells which).

   Errors: PETSC_ERR_SUP for a mixture that is not binary.

.seealso: ImmixHCSCompute(), ImmixTransportTracer()
@*/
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

/*@
   ImmixHCSFourthRelax - the relaxation of the fourth moments, eq. 3.18: Lambda4(tau) from Lambda4(0)

   Not collective

   Input Parameters:
+  h - the HCS (its L and D)
.  M0 - Lambda4^(i) at tau = 0
-  tau - the time, units 1/nu

   Output Parameter:
.  M - Lambda4^(i)(tau) = exp(L tau) [M(0) - M(inf)] + M(inf)

   Notes:
   The 2x2 exponential in closed form, exp(L tau) = exp(t tau) [cosh(q tau) I +
   sinh(q tau)/q (L - t I)], t = tr L/2, q = sqrt(max(t^2 - det L, 0)).

   Errors: PETSC_ERR_USER_INPUT when L is singular (no particular solution M(inf)).

.seealso: ImmixHCSCompute()
@*/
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
