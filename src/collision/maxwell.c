/*
   Collision type "maxwell": the plain inelastic Maxwell model of the seed (eq. 2.21),
   omega_ij = x_j nu with nu = A n sqrt(T), time unit 1/nu.  A wrapper of the exact engine:
   the HCS is ImmixMultiHCSCompute (src/hcs/multi.c), the Navier-Stokes coefficients an
   ImmixMultiTransport created on first use and kept (src/transport/multi_*.c).
*/
#include "collisionimpl.h"

typedef struct {
  ImmixMultiTransport transport; /* created once, on the first transport request */
} Collision_Maxwell;

static PetscErrorCode Frequencies_Maxwell(ImmixCollision coll, const ImmixMixture *mix, const PetscReal T[], PetscReal omega[][IMMIX_MAXS])
{
  PetscFunctionBegin;
  for (PetscInt i = 0; i < mix->s; i++)
    for (PetscInt j = 0; j < mix->s; j++) omega[i][j] = mix->x[j]; /* eq. 2.21 in units of nu */
  PetscFunctionReturn(0);
}

static PetscErrorCode HCS_Maxwell(ImmixCollision coll, const ImmixMixture *mix, ImmixMultiHCS *h)
{
  PetscFunctionBegin;
  PetscCall(ImmixMultiHCSCompute(mix, h));
  PetscFunctionReturn(0);
}

static PetscErrorCode Transport_Maxwell(ImmixCollision coll, const ImmixMixture *mix, ImmixMultiCoefficients *c)
{
  Collision_Maxwell *mx = (Collision_Maxwell *)coll->data;

  PetscFunctionBegin;
  if (!mx->transport) {
    PetscCall(ImmixMultiTransportCreate(PetscObjectComm((PetscObject)coll), &mx->transport));
    if (((PetscObject)coll)->prefix) PetscCall(ImmixMultiTransportSetOptionsPrefix(mx->transport, ((PetscObject)coll)->prefix));
    PetscCall(ImmixMultiTransportSetFromOptions(mx->transport));
  }
  PetscCall(ImmixMultiTransportSolve(mx->transport, mix));
  PetscCall(ImmixMultiTransportGetCoefficients(mx->transport, c));
  PetscFunctionReturn(0);
}

static PetscErrorCode View_Maxwell(ImmixCollision coll, PetscViewer v)
{
  PetscFunctionBegin;
  PetscCall(PetscViewerASCIIPrintf(v, "plain inelastic Maxwell model: omega_ij = x_j nu, nu = A n sqrt(T); time unit 1/nu; exact moments\n"));
  PetscFunctionReturn(0);
}

static PetscErrorCode Destroy_Maxwell(ImmixCollision coll)
{
  Collision_Maxwell *mx = (Collision_Maxwell *)coll->data;

  PetscFunctionBegin;
  PetscCall(ImmixMultiTransportDestroy(&mx->transport));
  PetscCall(PetscFree(coll->data));
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixCollisionCreate_Maxwell(ImmixCollision coll)
{
  Collision_Maxwell *mx;

  PetscFunctionBegin;
  PetscCall(PetscNew(&mx));
  coll->data             = mx;
  coll->caps             = IMMIX_COLLISION_CAP_HCS | IMMIX_COLLISION_CAP_TRANSPORT | IMMIX_COLLISION_CAP_MOMENTS | IMMIX_COLLISION_CAP_SPECTRUM | IMMIX_COLLISION_CAP_DSMC | IMMIX_COLLISION_CAP_FOURTH;
  coll->dsmc_kernel      = IMMIX_DSMC_KERNEL_MAXWELL;
  coll->ops->frequencies = Frequencies_Maxwell;
  coll->ops->hcs         = HCS_Maxwell;
  coll->ops->transport   = Transport_Maxwell;
  coll->ops->view        = View_Maxwell;
  coll->ops->destroy     = Destroy_Maxwell;
  PetscFunctionReturn(0);
}
