/*
   The HCS of any collision model (include/immix/collision.h ImmixCollisionHCS): the HCS layer
   solves what the model supplies.  An inelastic Maxwell model gives its pair rates: the plain
   IMM is the exact Perron state (ImmixMultiHCSCompute, M.2-M.3), temperature-dependent rates
   the fixed point in the temperature ratios (ImmixMultiHCSSolveRates, MR.5).  A model with an
   HCS of its own (hard spheres, Sonine approximation) computes it.
*/
#include <immix/collision.h>
#include <immix/sys.h>

/*@C
   ImmixCollisionHCS - the homogeneous cooling state of a mixture under a collision model (logged as ImmixHCSSolve)

   Not collective

   Input Parameters:
+  coll - the model
-  mix - the mixture (set up)

   Output Parameter:
.  hcs - T_i/T, p_i*, lambda, a2_i, phases (immix/multi.h ImmixMultiHCS)

   Notes:
   The HCS layer solves what the model supplies (ImmixCollisionGetRates()): the plain IMM by
   the exact Perron state (ImmixMultiHCSCompute(), M.2-M.3), temperature-dependent rates by
   the fixed point in the temperature ratios (ImmixMultiHCSSolveRates(), MR.5); a model with
   an HCS of its own computes it (ImmixCollisionModelHCS()).

   Errors: PETSC_ERR_SUP when the model provides no HCS; the solver's (a Newton that does
   not converge, a singular system) otherwise.

.seealso: ImmixHCSSolverSolve(), ImmixCollisionGetRates(), ImmixCollisionTransport()
@*/
PetscErrorCode ImmixCollisionHCS(ImmixCollision coll, const ImmixMixture *mix, ImmixMultiHCS *hcs)
{
  ImmixMultiRatesFn fn;
  void             *ctx;
  PetscReal         tol;
  PetscBool         imm, done;

  PetscFunctionBegin;
  PetscCall(ImmixInitializePackage());
  PetscCall(ImmixCollisionCheckPackingFraction(coll, mix)); /* phi > 0: hard spheres only (chi_ij-scaled rates) */
  PetscCall(PetscLogEventBegin(IMMIX_HCS_Solve, coll, 0, 0, 0));
  PetscCall(ImmixCollisionGetRates(coll, &fn, &ctx, &tol, &imm));
  if (imm && !fn) PetscCall(ImmixMultiHCSCompute(mix, hcs));
  else if (imm) {
    ImmixMultiRates rates;
    PetscCall(ImmixMultiHCSSolveRates(mix, fn, ctx, tol, &rates, hcs));
  } else {
    PetscCall(ImmixCollisionModelHCS(coll, mix, hcs, &done));
    if (!done) PetscCall(ImmixCollisionNotProvided(coll, "the homogeneous cooling state"));
  }
  PetscCall(PetscLogEventEnd(IMMIX_HCS_Solve, coll, 0, 0, 0));
  PetscFunctionReturn(0);
}
