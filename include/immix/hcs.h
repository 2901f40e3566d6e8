#ifndef IMMIX_HCS_H
#define IMMIX_HCS_H
/*
   Homogeneous cooling state (seed sect. 3), units n = T = m2 = nu = 1.
   Scaled moments: p_i* = n_i T_i / p (p1* + p2* = 1; p1* = E1/E), gamma = T1/T2,
   Lambda4^(i) = <V^4>_i / (n v0^4), v0 = sqrt(2T/mbar); T(tau) ∝ exp(lambda tau).
*/
#include <immix/mixture.h>

typedef struct {
  PetscReal lambda;      /* -zeta/nu, eq. 3.7                                        */
  PetscReal p[2];        /* p_1*, p_2*                                                */
  PetscReal p1_over_x1;  /* p1_star / x1: finite as x1 -> 0 in the disordered phase     */
  PetscReal gamma;       /* T1/T2 (inf where it does not exist: ordered tracer limit) */
  PetscReal E1_E;        /* = p_1*                                                    */
  PetscReal L[2][2];     /* fourth-degree matrix, eq. 3.12                            */
  PetscReal D[2];        /* inhomogeneous term, eq. 3.14                              */
  PetscReal xi;          /* largest eigenvalue of L (eq. 3.20)                        */
  PetscBool fourth_exists; /* xi < 0: steady Lambda4 exist                           */
  PetscReal Lambda4[2];  /* steady Lambda4^(i) = -L^{-1} D; inf when !fourth_exists   */
  PetscBool Lambda4_gas_steady; /* tracer limit: the gas moment is steady (x1 -> 0 first) */
  /* tracer limit (also filled by ImmixHCSCompute from the closed forms) */
  PetscReal lambda0[2];  /* lambda_1^(0) (eq. 3.21.1), lambda_2^(0) (eq. 3.20.1)       */
  PetscReal mu_minus, mu_plus; /* critical mass ratios, eq. 3.21 (mu_minus may be <= 0) */
  PetscBool ordered;     /* tracer-limit phase of this mass ratio                     */
  PetscReal dist_critical; /* min |ln(mu/mu_pm)|: small means near a critical point     */
} ImmixHCS;

/* exact solution for any x1 in [0,1] (numerically stable down to x1 = 0) */
PetscErrorCode ImmixHCSCompute(const ImmixMixture *, ImmixHCS *);
/* tracer-limit closed forms of seed sect. 3.1 (eqs. 3.20.1-3.26) */
PetscErrorCode ImmixHCSTracer(const ImmixMixture *, ImmixHCS *);
/* d p_i/d tau = sum_j Q_ij p_j (docs/hcs.md), assembled from the engine */
PetscErrorCode ImmixHCSSecondDegreeMatrix(const ImmixMixture *, PetscReal Q[2][2]);
/* relaxation of eq. 3.18: Lambda4(tau) from Lambda4(0) */
PetscErrorCode ImmixHCSFourthRelax(const ImmixHCS *, const PetscReal M0[2], PetscReal tau, PetscReal M[2]);

#endif
