#ifndef IMMIX_COMPARE_H
#define IMMIX_COMPARE_H
/*
   Comparisons between the theory and the DSMC, made above both (src/compare/): the
   predictions of the Chapman-Enskog theory, the NS modes and the self-diffusion for the
   observables the spatially resolved DSMC measures (immix/dsmc_spatial.h).  The DSMC itself
   uses none of this; the program and the examples put the two side by side.
   Binary mixtures (plain IMM); units of immix/dsmc_spatial.h (l = v0/nu, 1/nu).
*/
#include <immix/dsmc_spatial.h>
#include <immix/hcs.h>
#include <immix/transport.h>

typedef struct {
  PetscBool      ok;        /* binary and the transport coefficients exist                 */
  ImmixHCS       hcs;
  ImmixTransport tr;        /* exact HCS fourth moments where they exist, else Gaussian    */
  ImmixCumulant  cumulant;  /* the one used for tr                                          */
  PetscReal      D0, Dself_D0, tcorr; /* tcorr: velocity correlation time 1/(r + lambda/2) of tagged impurities */
  PetscReal      kc_shear, kc_long; /* the HCS is unstable for k l < kc (NS, X.6/X.7); 0: stable */
  PetscReal      kgrow_shear, kgrow_long; /* NS growth again from this k l on (0: none; SD.7)    */
} ImmixDSMCSpatialTheory;
PetscErrorCode ImmixDSMCSpatialTheoryCompute(const ImmixMixture *, ImmixDSMCSpatialTheory *);
/* the Navier-Stokes rate (scaled frame, units nu) of the mode the wave excites at k l:
   shear X.6; concentration: the X.7 eigenvalue with the largest delta x1 share; heat: the
   real X.7 eigenvalue (other than diffusion) with the largest temperature share */
/* largest growth rate of the NS modes at k l in the shear and longitudinal sectors (inf if
   the theory is not available) */
PetscErrorCode ImmixDSMCSpatialTheoryGrowth(const ImmixMixture *, const ImmixDSMCSpatialTheory *, PetscReal k, PetscReal *shear, PetscReal *longitudinal);
PetscErrorCode ImmixDSMCSpatialTheoryRate(const ImmixMixture *, const ImmixDSMCSpatialTheory *, ImmixDSMCSpatialWave, PetscReal k, PetscReal *rate);

/* the NS initial-value response a(tau)/a(0) of the wave's observable (every coupled mode,
   the initial state of SD.4; src/compare/ns_response.c), and the rate the DSMC's fit gives for
   it over the samples i0..i1 at tau = i dt (ok FALSE: no theory, < 3 samples, a <= 0) */
PetscErrorCode ImmixDSMCSpatialTheoryResponse(const ImmixMixture *, const ImmixDSMCSpatialTheory *, ImmixDSMCSpatialWave, PetscReal k, PetscInt nt, const PetscReal t[], PetscReal a[]);
PetscErrorCode ImmixDSMCSpatialTheoryResponseRate(const ImmixMixture *, const ImmixDSMCSpatialTheory *, ImmixDSMCSpatialWave, PetscReal k, PetscReal dt, PetscInt i0, PetscInt i1, PetscReal *rate, PetscBool *ok);

/* the linearised-Boltzmann counterpart (src/compare/boltz_response.c): the moment hierarchy of
   degree N (immix spatial) evolved from the moments of the same initial state (SD.4, X.10),
   every mode, the same observable a(tau)/a(0), and its rate fitted over the same samples;
   +inf / ok FALSE where the hierarchy does not exist (HCS moments of degree N not steady) */
PetscErrorCode ImmixDSMCSpatialBoltzmannResponse(const ImmixMixture *, PetscInt degree, ImmixDSMCSpatialWave, PetscReal k, PetscInt nt, const PetscReal t[], PetscReal a[]);
PetscErrorCode ImmixDSMCSpatialBoltzmannResponseRate(const ImmixMixture *, PetscInt degree, ImmixDSMCSpatialWave, PetscReal k, PetscReal dt, PetscInt i0, PetscInt i1, PetscReal *rate, PetscBool *ok);

#endif
