#ifndef IMMIX_MIXTURE_H
#define IMMIX_MIXTURE_H
/*
   Binary mixture of inelastic Maxwell particles (seed sect. 2).

   Species index 0 is species 1 of the paper (impurity / tracer), index 1 is species 2
   (the gas).  Units: m2 = 1, n = 1, T = 1, nu = 1 (so p = 1); the collision rate of a
   particle of species i with particles of species j is omega_ij = x_j nu (eq. 2.21).
*/
#include <petscsys.h>
#include <math.h>

/* IEEE infinity: marks a quantity that diverges (PETSC_INFINITY is only a large finite number) */
#define IMMIX_INF ((PetscReal)INFINITY)

typedef struct {
  /* parameters */
  PetscInt  d;           /* spatial dimension, d >= 1                                  */
  PetscReal mu;          /* mass ratio m1/m2 > 0                                       */
  PetscReal x1;          /* mole fraction of species 1, in [0,1]                       */
  PetscReal alpha[2][2]; /* restitution coefficients, alpha[0][1] = alpha[1][0] = alpha12 */
  PetscBool tracer;      /* use the x1 -> 0 closed forms where a module offers them    */
  /* derived by ImmixMixtureSetUp() */
  PetscReal m[2];        /* masses in units of m2: m[0] = mu, m[1] = 1                 */
  PetscReal x[2];        /* mole fractions x1, x2 = 1 - x1                             */
  PetscReal mred[2][2];  /* mu_ij = m_i/(m_i+m_j)                                      */
  PetscReal beta[2][2];  /* beta_ij = 2 mu_ji (1 + alpha_ij) - 1          (eq. 2.20)   */
  PetscReal mbar;        /* reduced mass m1 m2/(m1+m2)                                 */
  PetscReal rho;         /* mass density x1 m1 + x2 m2 (n = 1)                          */
} ImmixMixture;

PetscErrorCode ImmixMixtureSetDefaults(ImmixMixture *);
PetscErrorCode ImmixMixtureSetFromOptions(ImmixMixture *);
PetscErrorCode ImmixMixtureSetUp(ImmixMixture *);
/* defaults, then the given parameters (alpha12 = alpha21), then ImmixMixtureSetUp() */
PetscErrorCode ImmixMixtureSetValues(ImmixMixture *, PetscInt d, PetscReal mu, PetscReal x1, PetscReal alpha11, PetscReal alpha22, PetscReal alpha12);
/* momentum-transfer factor a = mu_ji (1 + alpha_ij) of the collision rule (eq. 2.4): the
   engine's parameter for collisions of species i with j (mu_ii = 1/2) */
PetscReal      ImmixMomentumFactor(const ImmixMixture *, PetscInt i, PetscInt j);
PetscErrorCode ImmixMixtureSwapSpecies(const ImmixMixture *, ImmixMixture *);
PetscErrorCode ImmixMixtureSetParameter(ImmixMixture *, const char name[], PetscReal value);
PetscErrorCode ImmixMixtureGetParameter(const ImmixMixture *, const char name[], PetscReal *value);
PetscErrorCode ImmixMixtureView(const ImmixMixture *, FILE *, const char prefix[]);

#endif
