/*
   Scalar (ell = 0, degree 2) part of the Chapman-Enskog solution: the first-order cooling
   rate zeta^(1) = zeta_U div u and first-order partial temperatures T_i^(1) = varpi_i div u
   (docs/transport.md sect. 10, eqs. T.10.1-T.10.5), and -- as the diagnostic of what the
   Navier-Stokes energy balance of a mixture misses at O(k^2) -- the linear part of the
   second-order cooling rate zeta^(2) (eqs. T.10.6-T.10.9).  Units n = T = m2 = nu = 1.

   Both follow from the exact (linearised) partial energy balance of species i, which for
   IMM is closed in the partial pressures p_i = n_i T_i (engine, n = 1; docs/hcs.md):

     (d/2) d_t p_i + ((d+2)/2) p_i div u + div q_i = (d/2) nu sum_j Q_ij p_j      (T.10.1)

   with Q the second-degree HCS matrix (Q_ii = sum_j x_j C^{ij}[1] + x_i C^{ii}[0],
   Q_ij = x_i (m_i/m_j) C^{ij}[0], C^{ij} = ImmixCollisionMomentIsotropic(d, a_ij, 1)).
   Write p_i = p p_i*(x1) + delta_i, sum_i delta_i = 0 (T is fixed by f^(0)); the cooling
   rate is zeta = -(nu/p) sum_ij Q_ij p_j, so zeta^(r) = -(nu/p) 1^T Q delta^(r) and
   (d/2) d_t p = ... - (d/2) p zeta.  On the sum-free vectors delta = delta_1 (1, -1)
   the operator (I - p* 1^T) Q is the scalar
     K = Q11 - Q12 - p1* s = Q22 - Q21 + p2* s,   s = Q11 + Q21 - Q12 - Q22    (T.10.3)
   (K = tr Q - lambda, the kinetic eigenvalue of the HCS second-degree block).
*/
#include <immix/transport.h>
#include <immix/hcs.h>
#include <immix/moments.h>

/*@
   ImmixTransportScalarOperator - the scalar operator of the sum-free partial pressures: s = 1^T Q (1, -1) and K = tr Q - lambda (T.10.3)

   Not collective

   Input Parameters:
+  mix - the binary mixture
.  Q - the HCS second-degree matrix
-  p - the HCS p_i*

   Output Parameters:
+  s - Q11 + Q21 - Q12 - Q22
-  K - Q11 - Q12 - p1* s = Q22 - Q21 + p2* s, the kinetic eigenvalue of the second-degree block

   Notes:
   K is formed from the row of the majority species (both rows are equal in exact
   arithmetic; the majority row has no small differences).

.seealso: ImmixTransportFirstOrderCooling(), ImmixTransportSecondOrderCoolingTol(), ImmixTransportPolesCompute()
@*/
void ImmixTransportScalarOperator(const ImmixMixture *mix, const PetscReal Q[2][2], const PetscReal p[2], PetscReal *s, PetscReal *K)
{
  *s = Q[0][0] + Q[1][0] - Q[0][1] - Q[1][1];
  if (mix->x[0] <= 0.5) *K = Q[1][1] - Q[1][0] + p[1] * (*s);
  else *K = Q[0][0] - Q[0][1] - p[0] * (*s);
}

/*
   First order (T.10.2, T.10.4, T.10.5).  The div u part of (T.10.1) at first order, with
   d_t^(1) x1 = 0, (d/2) d_t^(1) p = -((d+2)/2) p div u - (d/2) p zeta^(1) (Euler + zeta^(1)),
   delta^(1) = (x1 varpi_1, x2 varpi_2) div u, and d_t^(0) delta^(1) = (lambda/2) delta^(1)
   (delta^(1) ∝ p/nu ∝ p^0 T^(1/2), docs/transport.md sect. 1):

     (d/2) (lambda/2 - K) x_i varpi_i = S_i,
     S_i = -((d+2)/2) [ n_i T_i  -  p_i* p ]                                   (T.10.4)

   The first term of S_i is the compression work on species i (kinetic part of P_i : grad u
   plus the convected energy), the second the change of the HCS partial pressure p p_i*
   along the Euler flow.  Because f_i^(0) depends on n and T only through n_i v0^-d
   Phi_i(V/v0; x1) (nu ∝ n sqrt(T): Phi_i depends on x1 alone), n_i T_i = p p_i* holds at
   every instant and S_i = 0 identically: varpi_i = 0, zeta_U = -s x1 varpi_1 = 0 (T.10.5)
   for every IMM mixture, not only for the single gas and elastic collisions.  The code
   forms both terms independently (n_i T_i from the HCS per-particle moment
   <V^2>_i = d T_i/m_i, p_i* from the eigenvector), divided by x_i (stable as x_i -> 0).
*/
/*@
   ImmixTransportFirstOrderCooling - the first-order cooling rate zeta^(1) = zeta_U div u and partial temperatures T_i^(1) = varpi_i div u (T.10.2-T.10.5)

   Not collective

   Input Parameters:
+  mix - the binary mixture
-  h - its HCS (ImmixHCSCompute())

   Output Parameters:
+  zetaU - zeta_U (dimensionless)
-  varpi - varpi_i, units T/nu (x1 varpi_1 + x2 varpi_2 = 0)

   Notes:
   (d/2)(lambda/2 - K) x_i varpi_i = S_i with S_i = -((d+2)/2)[n_i T_i - p_i* p] (T.10.4).
   Both terms of S_i are formed independently (n_i T_i from the per-particle HCS moment, p_i*
   from the eigenvector), divided by x_i (stable as x_i -> 0); they agree, so varpi_i = 0 and
   zeta_U = 0 for every IMM mixture (T.10.5), to rounding.

   Errors: PETSC_ERR_FP when lambda/2 = K (singular scalar system).

.seealso: ImmixTransportScalarOperator(), ImmixMultiFirstOrderCooling()
@*/
PetscErrorCode ImmixTransportFirstOrderCooling(const ImmixMixture *mix, const ImmixHCS *h, PetscReal *zetaU, PetscReal varpi[2])
{
  PetscReal Q[2][2], s, K, d = (PetscReal)mix->d, pox[2], Ti[2], den;

  PetscFunctionBegin;
  PetscCall(ImmixHCSSecondDegreeMatrix(mix, Q));
  ImmixTransportScalarOperator(mix, Q, h->p, &s, &K);
  pox[0] = h->p1_over_x1;                                   /* p1* over x1, finite as x1 -> 0 */
  pox[1] = mix->x[1] > 0 ? h->p[1] / mix->x[1] : 0;          /* p2* over x2 */
  for (int i = 0; i < 2; i++) {
    /* partial temperature of the zeroth-order distribution: T_i = m_i <V^2>_i / d, with
       <V^2>_i = d T p_i* / x_i/m_i the per-particle HCS moment (units T = 1) */
    PetscReal v2 = d * pox[i] / mix->m[i];
    Ti[i] = mix->m[i] * v2 / d;
  }
  den = 0.5 * d * (0.5 * h->lambda - K); /* (d/2)(lambda/2 - K) > 0 in the disordered phase */
  PetscCheck(den != 0, PETSC_COMM_SELF, PETSC_ERR_FP, "first-order cooling: lambda/2 = K (singular scalar system)");
  for (int i = 0; i < 2; i++) {
    PetscReal Si_over_xi = -0.5 * (d + 2) * (Ti[i] - pox[i]); /* (T.10.4)/x_i */
    varpi[i] = Si_over_xi / den;
  }
  *zetaU = -s * mix->x[0] * varpi[0]; /* (T.10.5): zeta^(1) = -(nu/p) 1^T Q delta^(1) */
  PetscFunctionReturn(0);
}

/*
   Second order, linear part (T.10.6-T.10.9): zeta^(2) = Z[0] lap x1 + Z[1] lap p/p + Z[2] lap T/T
   (units p = T = nu = 1), delta_1^(2) = y[0] lap x1 + y[1] lap p + y[2] lap T.  The k^2 part of
   (T.10.1), with d_t^(2) x1 = -(rho/(n^2 m1 m2)) div j1 and the linearised NS fluxes of the
   transport module (partial q_i, j1):

     (d/2)[(lambda - K) y0 + lambda' (y1 + y2)] = R0
     (d/2)[(2 lambda - K) y1 + lambda y2]       = R1                             (T.10.8)
     (d/2)[(lambda/2 - K) y2 - (lambda/2) y1]   = R2
     R0 = D''_1 - p1* D'' - (d/2) p1*' D
     R1 = L_1 - p1* L - (d/2) p1*' (rho^2/(m1 m2)) Dp                            (T.10.7)
     R2 = kappa_1 - p1* kappa - (d/2) p1*' (rho^2/(m1 m2)) D'

   (the shifts lambda, 2 lambda, lambda/2 and the lambda' , lambda, -lambda/2 couplings are
   d_t^(0) acting on y ∝ p^-1 T^2, p^-2 T^2, p^-1 T and on lap x1, lap p, lap T, exactly as in
   T.1.3 with k = 2), and Z = -s y (T.10.9).  Needs the partial coefficients of tr.
*/
/*@
   ImmixTransportSecondOrderCooling - the linear part of the second-order cooling rate zeta^(2) (T.10.6-T.10.9), pole tolerance IMMIX_TRANSPORT_POLE_TOL

   Not collective

   Input Parameters:
+  mix - the binary mixture
-  tr - its Navier-Stokes coefficients (the partial D''_1, L_1, kappa_1 and D, Dp, D')

   Output Parameters:
+  Z - zeta^(2) = Z[0] lap x1 + Z[1] lap p/p + Z[2] lap T/T (units p = T = nu = 1)
-  y - delta p_1^(2) = y[0] lap x1 + y[1] lap p + y[2] lap T

.seealso: ImmixTransportSecondOrderCoolingTol()
@*/
PetscErrorCode ImmixTransportSecondOrderCooling(const ImmixMixture *mix, const ImmixTransport *tr, PetscReal Z[3], PetscReal y[3])
{
  ImmixCoefStatus st;

  PetscFunctionBegin;
  PetscCall(ImmixTransportSecondOrderCoolingTol(mix, tr, IMMIX_TRANSPORT_POLE_TOL, Z, y, &st));
  PetscFunctionReturn(0);
}

/* factor a + b within tol (relative distance |a + b|/(|a| + |b|), docs sect. 11) or exactly zero */
static PetscBool AtPole(PetscReal a, PetscReal b, PetscReal tol)
{
  return (PetscBool)(a + b == 0 || PetscAbsReal(a + b) < tol * (PetscAbsReal(a) + PetscAbsReal(b)));
}

/*@
   ImmixTransportSecondOrderCoolingTol - the linear part of zeta^(2) with a pole tolerance and a status

   Not collective

   Input Parameters:
+  mix - the binary mixture
.  tr - its Navier-Stokes coefficients
-  pole_tol - the relative pole tolerance

   Output Parameters:
+  Z - as in ImmixTransportSecondOrderCooling()
.  y - likewise
-  status - IMMIX_COEF_OK; the status of tr where its mass or heat coefficients are not ok;
            IMMIX_COEF_POLE within pole_tol of lambda = K or 3 lambda/2 = K; Z = y = +inf
            unless ok

   Notes:
   The system T.10.8 is block triangular like T.3: det = (d/2)^3 (lambda - K)^2 (3 lambda/2 - K)
   (T.11.4).  lambda - K vanishes only where lambda is degenerate (the tracer critical
   points); 3 lambda/2 = K is a genuine pole of zeta^(2) (sect. 11).  The right-hand sides are
   T.10.7 from the partial coefficients of tr; Z = -s y (T.10.9).  The x1 row divides by
   lambda - K.

.seealso: ImmixTransportSecondOrderCooling(), ImmixTransportScalarOperator()
@*/
PetscErrorCode ImmixTransportSecondOrderCoolingTol(const ImmixMixture *mix, const ImmixTransport *tr, PetscReal pole_tol, PetscReal Z[3], PetscReal y[3], ImmixCoefStatus *status)
{
  ImmixHCS  h;
  PetscReal Q[2][2], s, K, d = (PetscReal)mix->d, lam, lamp, p1, dp1, c, R[3];

  PetscFunctionBegin;
  PetscCall(ImmixHCSCompute(mix, &h));
  PetscCall(ImmixHCSSecondDegreeMatrix(mix, Q));
  ImmixTransportScalarOperator(mix, Q, h.p, &s, &K);
  lam = h.lambda;
  *status = tr->mass_status ? tr->mass_status : tr->heat_status;
  if (*status == IMMIX_COEF_OK && (AtPole(lam, -K, pole_tol) || AtPole(1.5 * lam, -K, pole_tol))) *status = IMMIX_COEF_POLE; /* (T.11.4) */
  if (*status != IMMIX_COEF_OK) {
    for (int k = 0; k < 3; k++) Z[k] = y[k] = IMMIX_INF;
    PetscFunctionReturn(0);
  }
  lamp = tr->dlambda_dx1;
  p1   = h.p[0];
  dp1  = tr->dp1_dx1;
  c    = mix->rho * mix->rho / (mix->m[0] * mix->m[1]);
  R[0] = tr->Dpp1 - p1 * tr->Dpp - 0.5 * d * dp1 * tr->D; /* (T.10.7) */
  R[1] = tr->L1 - p1 * tr->L - 0.5 * d * dp1 * c * tr->Dp;
  R[2] = tr->kappa1 - p1 * tr->kappa - 0.5 * d * dp1 * c * tr->Dprime;
  {
    /* (T.10.8): p and T rows (2x2, det = (lambda - K)(3 lambda/2 - K)), then the x1 row */
    PetscReal a11 = 2 * lam - K, a12 = lam, a21 = -0.5 * lam, a22 = 0.5 * lam - K, det = a11 * a22 - a12 * a21;
    PetscReal r1 = R[1] / (0.5 * d), r2 = R[2] / (0.5 * d);
    y[1] = (r1 * a22 - a12 * r2) / det;
    y[2] = (a11 * r2 - a21 * r1) / det;
    y[0] = (R[0] / (0.5 * d) - lamp * (y[1] + y[2])) / (lam - K);
  }
  for (int k = 0; k < 3; k++) Z[k] = -s * y[k]; /* (T.10.9) */
  PetscFunctionReturn(0);
}
