#ifndef IMMIX_USF_H
#define IMMIX_USF_H
/*
   Homogeneous uniform shear flow (USF) of an s-species inelastic Maxwell mixture: the exact
   evolution of the partial pressure tensors (docs/dsmc_usf.md, labels USF.n).

   Flow u_x = a y (a = du_x/dy > 0).  In the Lagrangian frame every peculiar velocity obeys
   dV_x/dt = -a V_y between collisions.  Time tau, d tau = nu(T) dt, nu = A n sqrt(T) with the
   global T (the plain IMM, seed eq. 2.21); the reduced shear rate is a*(tau) = a/nu(T(tau)).
   For Maxwell particles the collisional moments of degree 2 are linear in the pressure
   tensors, so P_i,ab(tau) obey the closed system (USF.1), p_i = tr P_i/d, Pi_i = P_i - p_i I:

     dP_i,ab/dtau = delta_ab sum_j Q_ij p_j - sum_j tau_ij Pi_j,ab - a*(tau) (delta_ax P_i,yb + delta_bx P_i,ya)

   Q: the second-degree HCS matrix (ImmixMultiHCSSecondDegreeMatrix, M.2); tau_ij: the
   viscosity collision matrix (ImmixMultiSystems.tau, M.10).  Protocol (USF.2):
     a*(tau) = a*_0 (T(tau)/T(0))^(-q),  T = sum_i p_i (n = 1),
   q = 1/2: constant physical shear rate a (nu ∝ sqrt(T)); q = 0: a* constant in tau.
   Units n = T(0) = m_s = nu(T(0)) = 1.  The USF viscosity (USF.3)
     eta_usf(tau) = -P_xy/(a*(tau) p),   units p/nu(T(tau)),
   is the units of immix transport's eta; it tends to the Chapman-Enskog eta for q = 1/2
   as a*_0 -> 0 after the stress transient.
*/
#include <immix/mixture.h>
#include <immix/collision.h>

typedef enum {
  IMMIX_USF_PHYSICAL = 0, /* a constant in physical time: q = 1/2 */
  IMMIX_USF_REDUCED  = 1  /* a* constant in tau:           q = 0   */
} ImmixUSFProtocol;

/* second moments of one species in the shear frame (x: flow, y: gradient, z: each of the
   d - 2 other directions, all equal by symmetry; zz unused in d = 2).  Units n T(0). */
typedef struct {
  PetscReal xx, xy, yy, zz;
} ImmixUSFTensor;

/* the partial pressure p_i = tr P_i/d of one species' tensor */
static inline PetscReal ImmixUSFPressure(PetscInt d, const ImmixUSFTensor *P)
{
  return (P->xx + P->yy + (d - 2) * P->zz) / d;
}

typedef struct {
  PetscInt         s, d;
  PetscReal        Q[IMMIX_MAXS][IMMIX_MAXS];   /* M.2                                   */
  PetscReal        tau[IMMIX_MAXS][IMMIX_MAXS]; /* M.10                                  */
  PetscReal        p0[IMMIX_MAXS];              /* HCS partial pressures p_i* (sum 1)    */
  PetscReal        lambda;                      /* HCS cooling exponent                  */
  PetscReal        a0;                          /* a*(0)                                 */
  ImmixUSFProtocol protocol;
  PetscReal        rtol;                        /* ODE tolerance (default 1e-11)         */
} ImmixUSF;

/* one sampled time: the tensors, T/T(0), a*, P*_xy = sum_i P_i,xy/p, eta_usf (USF.3) */
typedef struct {
  PetscReal      tau, T, astar, Pxy, eta;
  ImmixUSFTensor P[IMMIX_MAXS];
} ImmixUSFState;

/* coefficients of a mixture; coll = NULL or a "maxwell" model (other models: an error) */
PetscErrorCode ImmixUSFSetUp(const ImmixMixture *, ImmixCollision coll, PetscReal a0, ImmixUSFProtocol, ImmixUSF *);
/* the right-hand side of USF.1-USF.2 at the state P (y layout: 4 per species, xx xy yy zz) */
PetscErrorCode ImmixUSFRHS(const ImmixUSF *, const ImmixUSFTensor P[], ImmixUSFTensor dP[]);
/* integrates from P0 (NULL: the HCS, P_i = p_i* I) to the n increasing times tau[] (GSL
   odeiv2 rk8pd, tolerance u->rtol); out[k] at tau[k] */
PetscErrorCode ImmixUSFEvolve(const ImmixUSF *, const ImmixUSFTensor P0[], PetscInt n, const PetscReal tau[], ImmixUSFState out[]);
/* a*, P*_xy and eta_usf of st from its tensors and st->T = T/T(0) */
PetscErrorCode ImmixUSFStateFinish(const ImmixUSF *, ImmixUSFState *);

#endif
