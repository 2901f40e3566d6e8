#ifndef IMMIX_COLLISION_H
#define IMMIX_COLLISION_H
/*
   Collision models as registered types, in the manner of KSPRegister / KSPSetType.

     ImmixCollision coll;
     ImmixCollisionCreate(PETSC_COMM_SELF, &coll);
     ImmixCollisionSetType(coll, IMMIX_COLLISION_HARD_SPHERES);   or -collision hard_spheres
     ImmixCollisionSetFromOptions(coll);                           -collision, -sonine_order, ...
     ImmixCollisionHCS(coll, &mix, &hcs);
     ImmixCollisionTransport(coll, &mix, &coef);
     ImmixCollisionDestroy(&coll);

   A type supplies what the upper layers need through its operations table (src/collision/
   collisionimpl.h); the upper layers call the functions below and never ask which model
   they run.  An operation a type does not provide (exact moments of any degree for hard
   spheres, say) is an error naming the model and what it lacks (ImmixCollisionHas tells
   beforehand).

   Types:
     maxwell           the inelastic Maxwell model of the seed: omega_ij = x_j nu, exact
                       moments of any degree (immix/moments.h); time unit 1/nu
     maxwell_improved  inelastic Maxwell particles whose pair frequencies omega_ij are chosen
                       so that the partial cooling rates equal those of inelastic hard spheres
                       in the Maxwellian approximation (GA05); they depend on the partial
                       temperatures; time unit 1/nu_HS (below)
     hard_spheres      inelastic hard spheres / disks (d >= 2), diameters sigma_i of the
                       mixture; HCS in the Maxwellian or first Sonine approximation, Navier-
                       Stokes coefficients in the Sonine approximation of order M
                       (-sonine_order M); time unit 1/nu_HS

   Units of the hard-sphere-based types: n = T = m_s = sigma_s = 1 and the time unit 1/nu_HS,
   nu_HS = n sigma_s^(d-1) sqrt(2 T/m_s).  In these units the Maxwellian-approximation pair
   frequency of hard spheres (the factor that multiplies the IMM-like bracket in the partial
   cooling rate, see ImmixCollisionFrequencies) is
     omega_ij = (d/2) K_d x_j sigma_ij^(d-1) sqrt(T_i/m_i + T_j/m_j),
     K_d = 4 pi^((d-1)/2) / (d Gamma(d/2)),   sigma_ij = (sigma_i + sigma_j)/2.
*/
#include <immix/mixture.h>
#include <immix/multi.h>

typedef struct _p_ImmixCollision *ImmixCollision;
typedef const char               *ImmixCollisionType;

#define IMMIX_COLLISION_MAXWELL          "maxwell"
#define IMMIX_COLLISION_MAXWELL_IMPROVED "maxwell_improved"
#define IMMIX_COLLISION_HARD_SPHERES     "hard_spheres"

/* what a type provides (ImmixCollisionHas) */
typedef enum {
  IMMIX_COLLISION_CAP_HCS       = 1,  /* partial temperatures, cooling rate, a2_i            */
  IMMIX_COLLISION_CAP_TRANSPORT = 2,  /* Navier-Stokes coefficients (ImmixMultiCoefficients) */
  IMMIX_COLLISION_CAP_MOMENTS   = 4,  /* exact collisional moments of any degree             */
  IMMIX_COLLISION_CAP_SPECTRUM  = 8,  /* spectrum of the linearised homogeneous operator     */
  IMMIX_COLLISION_CAP_DSMC      = 16, /* a collision rule and rate for the DSMC              */
  IMMIX_COLLISION_CAP_FOURTH    = 32  /* the HCS's fourth-degree matrix L (M.3), its largest
                                         eigenvalue xi and the exact steady fourth moments    */
} ImmixCollisionCap;

PetscErrorCode ImmixCollisionRegister(const char name[], PetscErrorCode (*create)(ImmixCollision));
PetscErrorCode ImmixCollisionRegisterAll(void);
PetscErrorCode ImmixCollisionCreate(MPI_Comm, ImmixCollision *);
PetscErrorCode ImmixCollisionSetType(ImmixCollision, ImmixCollisionType);
PetscErrorCode ImmixCollisionGetType(ImmixCollision, ImmixCollisionType *);
PetscErrorCode ImmixCollisionSetOptionsPrefix(ImmixCollision, const char prefix[]);
PetscErrorCode ImmixCollisionSetFromOptions(ImmixCollision);
PetscErrorCode ImmixCollisionView(ImmixCollision, PetscViewer);
/* an object that keeps a collision model references it; Destroy frees it with the last reference */
PetscErrorCode ImmixCollisionReference(ImmixCollision);
PetscErrorCode ImmixCollisionDestroy(ImmixCollision *);
PetscErrorCode ImmixCollisionHas(ImmixCollision, ImmixCollisionCap, PetscBool *);
/* the registered types that provide cap, as "a, b" (for error messages) */
PetscErrorCode ImmixCollisionTypesWith(ImmixCollisionCap, char names[], size_t len);

/* Sonine order M of the hard-sphere approximations: 0 = Maxwellian (HCS only), 1 = first
   Sonine (the standard one of the literature), up to IMMIX_SONINE_MAX */
#define IMMIX_SONINE_MAX 8
PetscErrorCode ImmixCollisionSetSonineOrder(ImmixCollision, PetscInt M);
PetscErrorCode ImmixCollisionGetSonineOrder(ImmixCollision, PetscInt *M);

/* pair frequencies omega_ij (row i, column j) of the model at the partial temperatures
   T_i/T given (the IMM-like rate: int dv psi J_ij = omega_ij n_i <<avg_sigma ...>> for the
   Maxwell types; for hard spheres the Maxwellian-approximation factor of the header) */
PetscErrorCode ImmixCollisionFrequencies(ImmixCollision, const ImmixMixture *, const PetscReal T[], PetscReal omega[][IMMIX_MAXS]);
/* the DSMC collision rule and rate of a model (src/dsmc/multi.c implements both):
   velocity-independent pair selection (Maxwell), or |g.sigma|-weighted through a majorant
   (hard spheres); an error naming the types that have one when the model has none */
typedef enum {
  IMMIX_DSMC_KERNEL_MAXWELL      = 0,
  IMMIX_DSMC_KERNEL_HARD_SPHERES = 1
} ImmixDSMCKernel;
PetscErrorCode ImmixCollisionGetDSMCKernel(ImmixCollision, ImmixDSMCKernel *kernel);
/* homogeneous cooling state: T_i/T, p_i*, lambda = -zeta* (T ∝ exp(lambda tau)), a2_i, phases.
   Solved by the HCS layer (src/hcs/collision_hcs.c) from what the model supplies: its pair
   rates (an inelastic Maxwell model, ImmixCollisionGetRates) or its own solution */
PetscErrorCode ImmixCollisionHCS(ImmixCollision, const ImmixMixture *, ImmixMultiHCS *);
/* the Navier-Stokes coefficients of the mixture (conventions of immix/multi.h), solved by the
   transport layer (src/transport/collision_transport.c; an ImmixTransportSolver composed with
   the model, created on first use under the model's options prefix and reused) */
PetscErrorCode ImmixCollisionTransport(ImmixCollision, const ImmixMixture *, ImmixMultiCoefficients *);

/* what a model supplies to the layers that solve it:
   - an inelastic Maxwell model (*imm = TRUE) is defined by its pair rates omega_ij = x_j w_ij(T)
     (immix/multi.h ImmixMultiRates): *fn = NULL for the plain IMM (w_ij = 1), else the rate
     function with its context and the tolerance of the HCS fixed point (MR.5);
   - a model that solves its own HCS or NS systems (hard spheres in the Sonine approximation):
     ImmixCollisionModelHCS/Transport do so and set *done (FALSE: the model has no own solution) */
PetscErrorCode ImmixCollisionGetRates(ImmixCollision, ImmixMultiRatesFn *fn, void **ctx, PetscReal *tol, PetscBool *imm);
PetscErrorCode ImmixCollisionModelHCS(ImmixCollision, const ImmixMixture *, ImmixMultiHCS *, PetscBool *done);
PetscErrorCode ImmixCollisionModelTransport(ImmixCollision, const ImmixMixture *, ImmixMultiCoefficients *, PetscBool *done);
/* whether the model has a dense (Enskog) form at packing fraction phi > 0, its pair rates
   times chi_ij (docs/enskog.md): hard_spheres */
PetscErrorCode ImmixCollisionHasDenseForm(ImmixCollision, PetscBool *);
/* the error "-packing_fraction applies to -collision hard_spheres only" unless mix->phi = 0 or
   the model has a dense form */
PetscErrorCode ImmixCollisionCheckPackingFraction(ImmixCollision, const ImmixMixture *);
/* the error "collision model X does not provide WHAT (-collision)" */
PetscErrorCode ImmixCollisionNotProvided(ImmixCollision, const char what[]);

/* the Maxwellian-approximation hard-sphere pair frequency (HS.1, src/collision/pair_frequency.c),
   at the partial temperatures T_i/T; K_d of the header.  Needs d >= 2. */
PetscErrorCode ImmixHardSpheresPairFrequencies(const ImmixMixture *, const PetscReal T[], PetscReal omega[][IMMIX_MAXS]);
PetscReal      ImmixHardSpheresKd(PetscInt d);
/* the same as reduced rates w_ij = omega_ij/x_j with d w_ij/d T (HS.2; immix/multi.h ImmixMultiRates) */
PetscErrorCode ImmixHardSpheresPairRates(const ImmixMixture *, const PetscReal T[], ImmixMultiRates *);

#endif
