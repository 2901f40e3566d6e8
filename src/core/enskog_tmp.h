#ifndef IMMIX_ENSKOG_TMP_H
#define IMMIX_ENSKOG_TMP_H
/* TEMPORARY (branch enskog-ns; replaced by branch enskog-hcs's -rdf types at the merge):
   chi_ij and n sigma_s^d of mix->phi, called by ImmixMixtureSetUp (src/core/enskog_tmp.c) */
#include <immix/mixture.h>
PetscErrorCode ImmixEnskogTmpSetChi(ImmixMixture *);
#endif
