/*
   The immix package (include/immix/sys.h): the PETSc class ids of immix's objects and the
   log events of their solves, registered once, as KSPInitializePackage does for KSP.  Every
   object's Create calls ImmixInitializePackage, so a host program need not; -log_view then
   lists the events (ImmixHCSSolve, ImmixTransportSolve, ...) and the objects per class.
*/
#include <immix/sys.h>
#include "immiximpl.h"

PetscClassId  IMMIX_COLLISION_CLASSID, IMMIX_HCS_CLASSID, IMMIX_TRANSPORT_CLASSID, IMMIX_SPECTRUM_CLASSID, IMMIX_SPATIAL_CLASSID, IMMIX_DSMC_CLASSID;
PetscLogEvent IMMIX_HCS_Solve, IMMIX_TRANSPORT_Solve, IMMIX_SPECTRUM_Solve, IMMIX_SPATIAL_Solve, IMMIX_DSMC_Run;

static PetscBool ImmixPackageInitialized = PETSC_FALSE;

static PetscErrorCode ImmixFinalizePackage(void)
{
  PetscFunctionBegin;
  ImmixPackageInitialized = PETSC_FALSE;
  PetscFunctionReturn(0);
}

/*@C
   ImmixInitializePackage - registers the class ids and log events of immix (idempotent)

   Not collective

   Notes:
   The classes Collision Model, HCS Solver, Transport Solver, Spectrum, Spatial Modes, DSMC
   and the events ImmixHCSSolve, ImmixTransportSolve, ImmixSpectrumSolve, ImmixSpatialSolve,
   ImmixDSMCRun (-log_view); a finalizer resets it at PetscFinalize().  Every Create calls
   it: a host need not.

   Errors: those of PetscClassIdRegister(), PetscLogEventRegister().

.seealso: ImmixInitialize(), ImmixFinalize()
@*/
PetscErrorCode ImmixInitializePackage(void)
{
  PetscFunctionBegin;
  if (ImmixPackageInitialized) PetscFunctionReturn(0);
  ImmixPackageInitialized = PETSC_TRUE;
  PetscCall(PetscClassIdRegister("Immix Collision Model", &IMMIX_COLLISION_CLASSID));
  PetscCall(PetscClassIdRegister("Immix HCS Solver", &IMMIX_HCS_CLASSID));
  PetscCall(PetscClassIdRegister("Immix Transport Solver", &IMMIX_TRANSPORT_CLASSID));
  PetscCall(PetscClassIdRegister("Immix Spectrum", &IMMIX_SPECTRUM_CLASSID));
  PetscCall(PetscClassIdRegister("Immix Spatial Modes", &IMMIX_SPATIAL_CLASSID));
  PetscCall(PetscClassIdRegister("Immix DSMC", &IMMIX_DSMC_CLASSID));
  PetscCall(PetscLogEventRegister("ImmixHCSSolve", IMMIX_HCS_CLASSID, &IMMIX_HCS_Solve));
  PetscCall(PetscLogEventRegister("ImmixTransportSolve", IMMIX_TRANSPORT_CLASSID, &IMMIX_TRANSPORT_Solve));
  PetscCall(PetscLogEventRegister("ImmixSpectrumSolve", IMMIX_SPECTRUM_CLASSID, &IMMIX_SPECTRUM_Solve));
  PetscCall(PetscLogEventRegister("ImmixSpatialSolve", IMMIX_SPATIAL_CLASSID, &IMMIX_SPATIAL_Solve));
  PetscCall(PetscLogEventRegister("ImmixDSMCRun", IMMIX_DSMC_CLASSID, &IMMIX_DSMC_Run));
  PetscCall(PetscRegisterFinalize(ImmixFinalizePackage));
  PetscFunctionReturn(0);
}

/* the names of a registry's list, for error messages (src/core/immiximpl.h) */
PetscErrorCode ImmixFunctionListNames(PetscFunctionList list, PetscErrorCode (*label)(const char name[], char buf[], size_t len), char names[], size_t len)
{
  const char **all = NULL;
  int          n   = 0;

  PetscFunctionBegin;
  names[0] = 0;
  PetscCall(PetscFunctionListGet(list, &all, &n));
  for (int k = 0; k < n; k++) {
    char one[96];
    if (!all[k] || !all[k][0]) continue; /* skip empty entries of the list */
    if (label) PetscCall((*label)(all[k], one, sizeof(one)));
    else PetscCall(PetscStrncpy(one, all[k], sizeof(one)));
    if (names[0]) PetscCall(PetscStrlcat(names, ", ", len));
    PetscCall(PetscStrlcat(names, one, len));
  }
  PetscCall(PetscFree(all));
  PetscFunctionReturn(0);
}
