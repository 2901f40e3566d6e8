/*
   Collision type "maxwell_improved": the improved inelastic Maxwell model of Garzó &
   Astillero, J. Stat. Phys. 118, 935 (2005) (GA05; also Garzó, J. Stat. Phys. 112, 657
   (2003)).  The pair frequencies are chosen so that the IMM partial cooling rates equal
   those of inelastic hard spheres with Maxwellian distributions at the same partial
   temperatures: omega_ij = x_j w_ij, w_ij = (d/2) K_d sigma_ij^(d-1) sqrt(T_i/m_i + T_j/m_j)
   (HS.1, src/collision/pair_frequency.c), time unit 1/nu_HS (immix/collision.h).
   Given the omegas the model is an IMM, so its moments are exact; but the omegas depend
   on the partial temperatures, so the HCS is a fixed point in the temperature ratios
   (ImmixMultiHCSSolveRates, MR.5) and the Navier-Stokes systems carry the x-dependence of
   the omegas through the HCS derivatives (MR.4, MR.6; docs/collision_models.md).  The type
   supplies the rates (its rates operation); the HCS and transport layers solve.
*/
#include "collisionimpl.h"

typedef struct {
  PetscReal tol; /* max residual of the HCS equations (MR.2) */
} Collision_MaxwellImproved;

/* checked where used (not inside the options block, whose error path would leak) */
static PetscErrorCode CheckTolerance(const Collision_MaxwellImproved *mi)
{
  PetscFunctionBegin;
  PetscCheck(mi->tol > 0 && mi->tol <= 1e-6, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "-improved_hcs_tol %g: allowed (0, 1e-6]", (double)mi->tol);
  PetscFunctionReturn(0);
}

static PetscErrorCode Rates_MaxwellImproved(void *ctx, const ImmixMixture *mix, const PetscReal T[], ImmixMultiRates *r)
{
  PetscFunctionBegin;
  PetscCall(ImmixHardSpheresPairRates(mix, T, r));
  PetscFunctionReturn(0);
}

static PetscErrorCode Frequencies_MaxwellImproved(ImmixCollision coll, const ImmixMixture *mix, const PetscReal T[], PetscReal omega[][IMMIX_MAXS])
{
  PetscFunctionBegin;
  PetscCall(ImmixHardSpheresPairFrequencies(mix, T, omega));
  PetscFunctionReturn(0);
}

static PetscErrorCode GetRates_MaxwellImproved(ImmixCollision coll, ImmixMultiRatesFn *fn, void **ctx, PetscReal *tol)
{
  Collision_MaxwellImproved *mi = (Collision_MaxwellImproved *)coll->data;

  PetscFunctionBegin;
  PetscCall(CheckTolerance(mi));
  *fn  = Rates_MaxwellImproved;
  *ctx = NULL;
  *tol = mi->tol;
  PetscFunctionReturn(0);
}

static PetscErrorCode SetFromOptions_MaxwellImproved(ImmixCollision coll, PetscOptionItems *PetscOptionsObject)
{
  Collision_MaxwellImproved *mi = (Collision_MaxwellImproved *)coll->data;

  PetscFunctionBegin;
  PetscOptionsHeadBegin(PetscOptionsObject, "Improved Maxwell model (GA05)");
  PetscCall(PetscOptionsReal("-improved_hcs_tol", "Newton tolerance of the HCS temperature ratios (residual of each equation relative to its terms); allowed (0, 1e-6]", "", mi->tol, &mi->tol, NULL));
  PetscOptionsHeadEnd();
  PetscFunctionReturn(0);
}

static PetscErrorCode View_MaxwellImproved(ImmixCollision coll, PetscViewer v)
{
  Collision_MaxwellImproved *mi = (Collision_MaxwellImproved *)coll->data;

  PetscFunctionBegin;
  PetscCall(PetscViewerASCIIPrintf(v, "improved inelastic Maxwell model (GA05): omega_ij = (d/2) K_d x_j sigma_ij^(d-1) sqrt(T_i/m_i + T_j/m_j); time unit 1/nu_HS; HCS tolerance %g\n", (double)mi->tol));
  PetscFunctionReturn(0);
}

static PetscErrorCode Destroy_MaxwellImproved(ImmixCollision coll)
{
  PetscFunctionBegin;
  PetscCall(PetscFree(coll->data));
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixCollisionCreate_MaxwellImproved(ImmixCollision coll)
{
  Collision_MaxwellImproved *mi;

  PetscFunctionBegin;
  PetscCall(PetscNew(&mi));
  mi->tol                   = 1e-13;
  coll->data                = mi;
  coll->caps                = IMMIX_COLLISION_CAP_HCS | IMMIX_COLLISION_CAP_TRANSPORT | IMMIX_COLLISION_CAP_FOURTH;
  coll->ops->setfromoptions = SetFromOptions_MaxwellImproved;
  coll->ops->frequencies    = Frequencies_MaxwellImproved;
  coll->ops->rates          = GetRates_MaxwellImproved;
  coll->ops->view           = View_MaxwellImproved;
  coll->ops->destroy        = Destroy_MaxwellImproved;
  PetscFunctionReturn(0);
}
