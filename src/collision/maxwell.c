/*
   Collision type "maxwell": the plain inelastic Maxwell model of the seed (eq. 2.21),
   omega_ij = x_j nu with nu = A n sqrt(T), time unit 1/nu.  Its pair rates are w_ij = 1 (the
   rates operation returns no rate function); the HCS layer (ImmixCollisionHCS:
   ImmixMultiHCSCompute) and the transport layer (ImmixCollisionTransport: ImmixTransportSolver)
   solve it exactly.
*/
#include "collisionimpl.h"

static PetscErrorCode Frequencies_Maxwell(ImmixCollision coll, const ImmixMixture *mix, const PetscReal T[], PetscReal omega[][IMMIX_MAXS])
{
  PetscFunctionBegin;
  for (PetscInt i = 0; i < mix->s; i++)
    for (PetscInt j = 0; j < mix->s; j++) omega[i][j] = mix->x[j]; /* eq. 2.21 in units of nu */
  PetscFunctionReturn(0);
}

static PetscErrorCode Rates_Maxwell(ImmixCollision coll, ImmixMultiRatesFn *fn, void **ctx, PetscReal *tol)
{
  PetscFunctionBegin;
  *fn  = NULL; /* w_ij = 1: the plain IMM */
  *ctx = NULL;
  *tol = 0;
  PetscFunctionReturn(0);
}

static PetscErrorCode View_Maxwell(ImmixCollision coll, PetscViewer v)
{
  PetscFunctionBegin;
  PetscCall(PetscViewerASCIIPrintf(v, "plain inelastic Maxwell model: omega_ij = x_j nu, nu = A n sqrt(T); time unit 1/nu; exact moments\n"));
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixCollisionCreate_Maxwell(ImmixCollision coll)
{
  PetscFunctionBegin;
  coll->data             = NULL;
  coll->caps             = IMMIX_COLLISION_CAP_HCS | IMMIX_COLLISION_CAP_TRANSPORT | IMMIX_COLLISION_CAP_MOMENTS | IMMIX_COLLISION_CAP_SPECTRUM | IMMIX_COLLISION_CAP_DSMC | IMMIX_COLLISION_CAP_FOURTH;
  coll->dsmc_kernel      = IMMIX_DSMC_KERNEL_MAXWELL;
  coll->ops->frequencies = Frequencies_Maxwell;
  coll->ops->rates       = Rates_Maxwell;
  coll->ops->view        = View_Maxwell;
  PetscFunctionReturn(0);
}
