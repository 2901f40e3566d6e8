#ifndef IMMIX_DSMC_HSRATE_H
#define IMMIX_DSMC_HSRATE_H
/*
   Private to src/dsmc: the hard-sphere candidate-rate constant shared by the homogeneous
   kernel (multi.c) and the cell kernel of the spatial DSMC (spatial.c), and the direction
   of the weighted sampler (ImmixDSMCHSWeightedDelta).
   docs/dsmc_hard_spheres.md HSD.2: the pair (p, q) of species (i, j) collides at
     (1/V) sigma_ij^(d-1) C |g| x (acceptance),
   C = B_d = pi^((d-1)/2)/Gamma((d+1)/2) for the weighted sampler (accept |g|/G, then sigma
   with density ∝ |g.sigma|), C = S_d/2 = pi^(d/2)/Gamma(d/2) for the uniform sampler (sigma
   uniform, accept |g.sigma|/G).
*/
#include <immix/dsmc_multi.h>
#include "dsmcrng.h"

double ImmixDSMCHSCandidateConstant(PetscInt d, ImmixDSMCHSSigma sampler);

/* the weighted sampler's direction (HSD.3) for the relative velocity g (|g|^2 = g2 > 0):
   del = (g.sigma) sigma for sigma with density ∝ |g.sigma| on the sphere; returns (g.sigma)^2 */
DSMCRNG_INLINE double ImmixDSMCHSWeightedDelta(DSMCRngGet get, void *st, gsl_rng *rng, const int D, const double g[], double g2, double del[])
{
  /* sigma with density ∝ |g.sigma| (HSD.3): del = (g.sigma) sigma = t^2 g + t sqrt(1-t^2) |g| e */
  if (D == 2) {
    const double s = DSMCRandSym(get, st), t2 = 1 - s * s, f = s * sqrt(t2); /* sin of the angle uniform */
    del[0]                                    = t2 * g[0] - f * g[1];
    del[1]                                    = t2 * g[1] + f * g[0];
    return t2 * g2;
  } else {
    const double t2 = D == 3 ? DSMCRandOpen(get, st) : 1 - pow(DSMCRandOpen(get, st), 2.0 / (D - 1)); /* t^2 ~ Beta(1, (d-1)/2) */
    double       w[IMMIX_MAXD], e[IMMIX_MAXD], wg, ge = 0, e2 = 0, f;
    do {
      wg = 0;
      DSMCRandSphere(get, st, rng, D, w);
      for (int l = 0; l < D; l++) wg += w[l] * g[l];
    } while (g2 - wg * wg <= 1e-12 * g2); /* w not parallel to g */
    /* e = part of g^2 w orthogonal to g, Gram-Schmidt twice (orthogonal to rounding also
       when w is nearly parallel to g), scaled from its computed norm */
    for (int l = 0; l < D; l++) {
      e[l] = g2 * w[l] - wg * g[l];
      ge += e[l] * g[l];
    }
    for (int l = 0; l < D; l++) {
      e[l] -= ge / g2 * g[l];
      e2 += e[l] * e[l];
    }
    f = sqrt(t2 * (1 - t2) * g2 / e2);
    for (int l = 0; l < D; l++) del[l] = t2 * g[l] + f * e[l];
    return t2 * g2;
  }
}

#endif
