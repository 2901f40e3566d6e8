#ifndef IMMIX_TRANSPORTIMPL_H
#define IMMIX_TRANSPORTIMPL_H
/* private to src/transport: the binary systems (immix/transport.h) from the s = 2 systems of
   the s-species assembly (immix/multi.h), shared by ImmixTransportAssemble() and the solver */
#include <immix/transport.h>
#include <immix/multi.h>

/* ms: ImmixMultiAssemble() at the binary mix (0 < x1 < 1, ms->mass_defined) with cum */
PetscErrorCode ImmixTransportSystemsFromMulti(const ImmixMixture *, const ImmixMultiSystems *ms, ImmixCumulant cum, ImmixTransportSystems *);
/* whether mix has binary systems: s = 2, 0 < x1 < 1 and (ms given) a simple lambda; with raise
   a missing one is the error that says which (PETSC_ERR_SUP or PETSC_ERR_USER_INPUT) */
PetscErrorCode ImmixTransportBinarySystemsExist(const ImmixMixture *, const ImmixMultiSystems *ms, PetscBool raise, PetscBool *exist);
#endif
