/*
   The Navier-Stokes coefficients of any collision model (include/immix/collision.h
   ImmixCollisionTransport): the transport layer solves what the model supplies.  An inelastic
   Maxwell model gives its pair rates and is solved by an ImmixTransportSolver (M.8-M.15, with
   the rates of MR.4-MR.6), which is composed with the model (PetscObjectCompose) on first use,
   under the model's options prefix, and reused for every later point; it goes with the model.
   A model with its own NS systems (hard spheres, Sonine order M) solves them.
*/
#include <immix/collision.h>
#include <immix/sys.h>

/*@C
   ImmixCollisionTransport - the Navier-Stokes coefficients of a mixture under a collision model

   Not collective

   Input Parameters:
+  coll - the model
-  mix - the mixture (set up)

   Output Parameter:
.  coef - coefficients and statuses (immix/multi.h ImmixMultiCoefficients)

   Notes:
   An inelastic Maxwell model is solved by an ImmixTransportSolver (M.8-M.15, with the rates
   of MR.4-MR.6), composed with the model on first use under the model's options prefix and
   reused for every later point; it goes with the model.  A model with its own NS systems
   (hard spheres, Sonine order M) solves them (ImmixCollisionModelTransport(), logged as
   ImmixTransportSolve).

   Errors: PETSC_ERR_SUP when the model provides no transport coefficients; the HCS
   solver's.

.seealso: ImmixTransportSolverSolve(), ImmixCollisionGetRates(), ImmixCollisionHCS()
@*/
PetscErrorCode ImmixCollisionTransport(ImmixCollision coll, const ImmixMixture *mix, ImmixMultiCoefficients *coef)
{
  ImmixMultiRatesFn fn;
  void             *ctx;
  PetscReal         tol;
  PetscBool         imm, done;

  PetscFunctionBegin;
  PetscCall(ImmixCollisionCheckPackingFraction(coll, mix));
  PetscCall(ImmixMixtureCheckDilute(mix, "Enskog transport")); /* issue 18: the dense NS coefficients are another module */
  PetscCall(ImmixCollisionGetRates(coll, &fn, &ctx, &tol, &imm));
  if (imm) {
    PetscObject         obj;
    ImmixTransportSolver t;
    PetscCall(PetscObjectQuery((PetscObject)coll, "ImmixTransportSolver", &obj));
    if (!obj) {
      const char *prefix;
      PetscCall(ImmixTransportSolverCreate(PetscObjectComm((PetscObject)coll), &t));
      PetscCall(PetscObjectGetOptionsPrefix((PetscObject)coll, &prefix));
      if (prefix) PetscCall(ImmixTransportSolverSetOptionsPrefix(t, prefix));
      PetscCall(ImmixTransportSolverSetFromOptions(t));
      PetscCall(PetscObjectCompose((PetscObject)coll, "ImmixTransportSolver", (PetscObject)t));
      PetscCall(ImmixTransportSolverDestroy(&t)); /* the model holds the reference */
      PetscCall(PetscObjectQuery((PetscObject)coll, "ImmixTransportSolver", &obj));
    }
    t = (ImmixTransportSolver)obj;
    PetscCall(ImmixTransportSolverSetRates(t, fn, ctx, tol));
    PetscCall(ImmixTransportSolverSolve(t, mix));
    PetscCall(ImmixTransportSolverGetCoefficients(t, coef));
  } else { /* the model's own systems (the IMM branch is logged inside ImmixTransportSolverSolve) */
    PetscCall(PetscLogEventBegin(IMMIX_TRANSPORT_Solve, coll, 0, 0, 0));
    PetscCall(ImmixCollisionModelTransport(coll, mix, coef, &done));
    if (!done) PetscCall(ImmixCollisionNotProvided(coll, "Navier-Stokes transport coefficients"));
    PetscCall(PetscLogEventEnd(IMMIX_TRANSPORT_Solve, coll, 0, 0, 0));
  }
  PetscFunctionReturn(0);
}
