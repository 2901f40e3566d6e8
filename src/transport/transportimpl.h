#ifndef IMMIX_TRANSPORTIMPL_H
#define IMMIX_TRANSPORTIMPL_H
/* private to src/transport: the binary systems (immix/transport.h) from the s = 2 systems of
   the s-species assembly (immix/multi.h), shared by ImmixTransportAssemble() and the solver */
#include <immix/transport.h>
#include <immix/multi.h>

/* ms: ImmixMultiAssemble() at the binary mix (0 < x1 < 1, ms->mass_defined) with cum */
PetscErrorCode ImmixTransportSystemsFromMulti(const ImmixMixture *, const ImmixMultiSystems *ms, ImmixCumulant cum, ImmixTransportSystems *);
/* the errors of a mixture that has no binary systems (s != 2, x1 outside (0, 1), degenerate lambda) */
PetscErrorCode ImmixTransportCheckBinarySystems(const ImmixMixture *, const ImmixMultiSystems *ms);
#endif
