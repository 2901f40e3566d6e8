#ifndef IMMIX_HCS_BINARY_H
#define IMMIX_HCS_BINARY_H
/* private: the binary structs of immix/hcs.h and immix/transport.h filled from the
   s-species solver at s = 2 (src/hcs/hcs.c, src/transport/hcs_derivs.c) */
#include <immix/hcs.h>
#include <immix/transport.h>
#include <immix/multi.h>

/* ImmixHCS from an s = 2 ImmixMultiHCS (plus the tracer-phase labels of eq. 3.21) */
void ImmixHCSFromMulti(const ImmixMixture *, const ImmixMultiHCS *, ImmixHCS *);
/* ImmixHCSDerivs from the s = 2 derivatives along e_1 - e_2 (= d/dx1 at fixed p, T) */
void ImmixHCSDerivsFromMulti(const ImmixMultiHCS *, const ImmixMultiHCSDerivs *, ImmixHCSDerivs *);

#endif
