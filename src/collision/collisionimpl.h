#ifndef IMMIX_COLLISIONIMPL_H
#define IMMIX_COLLISIONIMPL_H
/* Private: the operations table and data of a collision model (the content + operations
   pattern of SUNDIALS' N_Vector).  A type's create function (registered with
   ImmixCollisionRegister) fills ops and data; NULL operations are not provided. */
#include "../core/immiximpl.h"
#include <immix/collision.h>

typedef struct _ImmixCollisionOps *ImmixCollisionOps;
struct _ImmixCollisionOps {
  PetscErrorCode (*setfromoptions)(ImmixCollision, PetscOptionItems *);
  PetscErrorCode (*view)(ImmixCollision, PetscViewer);
  PetscErrorCode (*destroy)(ImmixCollision);
  PetscErrorCode (*frequencies)(ImmixCollision, const ImmixMixture *, const PetscReal T[], PetscReal omega[][IMMIX_MAXS]);
  /* an inelastic Maxwell model is defined by its pair rates: omega_ij = x_j w_ij(T) (fn NULL:
     the plain IMM, w_ij = 1); the HCS and transport layers solve it exactly (MR.1-MR.6) */
  PetscErrorCode (*rates)(ImmixCollision, ImmixMultiRatesFn *fn, void **ctx, PetscReal *tol);
  /* a model that solves its own HCS / Navier-Stokes systems (hard spheres in the Sonine approximation) */
  PetscErrorCode (*hcs)(ImmixCollision, const ImmixMixture *, ImmixMultiHCS *);
  PetscErrorCode (*transport)(ImmixCollision, const ImmixMixture *, ImmixMultiCoefficients *);
};

/* a PETSc object (PETSCHEADER: communicator, options prefix, type name, references) */
struct _p_ImmixCollision {
  PETSCHEADER(struct _ImmixCollisionOps);
  unsigned                  caps;         /* ImmixCollisionCap bits the type provides */
  PetscInt                  sonine_order; /* hard-sphere approximations (default 1)   */
  ImmixDSMCKernel           dsmc_kernel;  /* with IMMIX_COLLISION_CAP_DSMC: its DSMC kernel */
  void                     *data;         /* the type's own state (freed by ops->destroy) */
};

/* HS.10 collision matrix of sector ell on n = 0..nb-1 at temperatures T[] and a2[] (NULL: 0),
   row-major s nb x s nb (hard_spheres.c; used by the Enskog module enskog.c) */
PetscErrorCode ImmixHardSpheresSectorMatrixInternal(const ImmixMixture *, const PetscReal T[], const PetscReal a2[], PetscInt ell, PetscInt nb, PetscReal *Lmom);

/* the registered types' create functions */
PETSC_EXTERN PetscErrorCode ImmixCollisionCreate_Maxwell(ImmixCollision);
PETSC_EXTERN PetscErrorCode ImmixCollisionCreate_MaxwellImproved(ImmixCollision);
PETSC_EXTERN PetscErrorCode ImmixCollisionCreate_HardSpheres(ImmixCollision);

#endif
