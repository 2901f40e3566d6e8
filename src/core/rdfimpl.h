#ifndef IMMIX_RDFIMPL_H
#define IMMIX_RDFIMPL_H
/* Private to the core layer: the dense part of ImmixMixtureSetUp (src/core/rdf.c). */
#include <immix/mixture.h>

/* chi_ij and n sigma_s^d of the mixture from phi and -rdf (diameters in units of sigma_s) */
PetscErrorCode ImmixMixtureSetUpDense(ImmixMixture *);

#endif
