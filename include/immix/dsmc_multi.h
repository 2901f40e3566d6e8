#ifndef IMMIX_DSMC_MULTI_H
#define IMMIX_DSMC_MULTI_H
/*
   DSMC of the homogeneous cooling state of a mixture of s species (the independent check
   of immix/multi.h).  N particles, species in contiguous blocks of N_k = round(x_k N)
   (the last species takes the rounding); pairs drawn uniformly (omega_ij = x_j nu, seed
   eq. 2.21), N/2 pair collisions per unit tau; the direct collision rule of seed eq. 2.4
   with sigma uniform on the sphere; velocities rescaled to T = 1 (scaled variables) and
   total momentum removed every rescale_dt.  Measured per replica as time averages over
   the sampling stage: T_k/T, Lambda4_k = x_k <V^4>_k/v0^4 (v0^2 = 2T/mbar), and the
   cooling exponent lambda = d ln T/d tau from the energy lost between rescalings.
   Error bars: standard errors over independent replicas (seeds seed + r).
*/
#include <immix/mixture.h>

typedef struct {
  PetscInt      N;          /* particles                                   */
  PetscInt      replicas;   /* independent replicas (>= 2 for error bars)  */
  PetscReal     tau_equil;  /* equilibration, collisions per particle      */
  PetscReal     tau_sample; /* sampling                                    */
  PetscReal     sample_dt;  /* interval of samples and rescalings (tau)    */
  unsigned long seed;
} ImmixDSMCMultiParams;

typedef struct {
  PetscInt  s, nrep, Nk[IMMIX_MAXS];
  PetscReal T[IMMIX_MAXS], T_err[IMMIX_MAXS];
  PetscReal Lambda4[IMMIX_MAXS], Lambda4_err[IMMIX_MAXS];
  PetscReal lambda, lambda_err;
  PetscReal collisions_per_second;
} ImmixDSMCMultiStats;

PetscErrorCode ImmixDSMCMultiParamsSetDefaults(ImmixDSMCMultiParams *);
/* the mixture the simulation realises: x_k = N_k/N */
PetscErrorCode ImmixDSMCMultiRealisedMixture(const ImmixMixture *, PetscInt N, ImmixMixture *);
PetscErrorCode ImmixDSMCMultiRun(const ImmixMixture *, const ImmixDSMCMultiParams *, ImmixDSMCMultiStats *);

#endif
