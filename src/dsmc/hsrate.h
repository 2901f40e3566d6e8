#ifndef IMMIX_DSMC_HSRATE_H
#define IMMIX_DSMC_HSRATE_H
/*
   Private to src/dsmc: the hard-sphere candidate-rate constant shared by the homogeneous
   kernel (multi.c) and the cell kernel of the spatial DSMC (spatial.c).
   docs/dsmc_hard_spheres.md HSD.2: the pair (p, q) of species (i, j) collides at
     (1/V) sigma_ij^(d-1) C |g| x (acceptance),
   C = B_d = pi^((d-1)/2)/Gamma((d+1)/2) for the weighted sampler (accept |g|/G, then sigma
   with density ∝ |g.sigma|), C = S_d/2 = pi^(d/2)/Gamma(d/2) for the uniform sampler (sigma
   uniform, accept |g.sigma|/G).
*/
#include <immix/dsmc_multi.h>

double ImmixDSMCHSCandidateConstant(PetscInt d, ImmixDSMCHSSigma sampler);

#endif
