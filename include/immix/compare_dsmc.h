#ifndef IMMIX_COMPARE_DSMC_H
#define IMMIX_COMPARE_DSMC_H
/*
   What the DSMC measurements mean in the theory's terms (src/compare/dsmc_coefficients.c,
   the comparison layer above the theory and the DSMC): the transport coefficient a measured
   decay rate implies (SD.8), the exact value to compare it with, the hard-sphere theory of
   the spatial run, the HCS start temperatures, the Boltzmann modes at the box's wave numbers,
   the self-diffusion an MSD slope implies, and eq. 5.2 of the homogeneous run.
   Units of immix/dsmc_spatial.h (l = v0/nu, 1/nu).
*/
#include <immix/compare.h>
#include <immix/collision.h>
#include <immix/dsmc.h>

/* the hard-sphere theory of a collision model (-collision hard_spheres, -sonine_order M) for
   the spatial DSMC: HCS (T_i/T, lambda), eta, and the NS shear instability k_c */
typedef struct {
  PetscBool on, ok; /* on: computed; ok: eta exists and is positive */
  PetscInt  M;
  PetscReal eta, lambda, T[IMMIX_MAXS], kc;
} ImmixDSMCSpatialHSTheory;
PetscErrorCode ImmixDSMCSpatialHSTheoryCompute(ImmixCollision, const ImmixMixture *, ImmixDSMCSpatialHSTheory *);
PetscReal      ImmixDSMCSpatialHSShearRate(const ImmixMixture *, const ImmixDSMCSpatialHSTheory *, PetscReal k);

PetscReal      ImmixDSMCSpatialCoefficient(const ImmixMixture *, ImmixDSMCSpatialWave, PetscReal k, PetscReal rate, PetscReal lambda);
PetscBool      ImmixDSMCSpatialHeatCoefficientDefined(const ImmixMixture *);
const char    *ImmixDSMCSpatialCoefficientName(ImmixDSMCSpatialWave);
PetscReal      ImmixDSMCSpatialExactCoefficient(const ImmixDSMCSpatialTheory *, const ImmixDSMCSpatialHSTheory *, ImmixDSMCSpatialWave);
PetscErrorCode ImmixDSMCSpatialBoltzmannRates(const ImmixMixture *, const ImmixDSMCSpatialTheory *, ImmixDSMCSpatialWave, PetscInt degree, PetscInt nk, const PetscReal k[], PetscReal rates[]);
PetscErrorCode ImmixDSMCSpatialStartTemperatures(const ImmixMixture *, const ImmixDSMCSpatialTheory *, const ImmixDSMCSpatialHSTheory *, PetscReal T0[]);
PetscReal      ImmixDSMCSpatialMSDDiffusion(const ImmixMixture *, const ImmixDSMCSpatialTheory *, const ImmixDSMCSpatialHSTheory *, PetscReal slope);
PetscReal      ImmixDSMCEq52Factor(const ImmixMixture *, const ImmixHCS *tracer);

/* the theory of a homogeneous binary DSMC run at its simulated mole fraction x1 = N1/N */
typedef struct {
  ImmixHCS  hf, ht;                      /* finite-x1 and tracer-limit HCS                                     */
  PetscReal t_relax;                     /* 1/|lambda1^(0) - lambda2^(0)|: relaxation time of the impurity energy */
  PetscReal t_corr, Dself;               /* velocity correlation time and self-diffusion D/D0 of tagged impurities */
  PetscReal t_equil_need;                /* (5 + ln(max(1, E1/E / x1))) t_relax                                 */
  PetscReal D_CE, D_CE_tracer;           /* Chapman-Enskog (mutual) D/D0: finite x1 (T.3), tracer (eqs. 4.4, 4.13); inf where it diverges */
} ImmixDSMCTheory;
PetscErrorCode ImmixDSMCTheoryCompute(const ImmixMixture *, ImmixDSMCTheory *);
PetscErrorCode ImmixDSMCTheoryAutoParams(const ImmixDSMCTheory *, ImmixDSMCParams *);

#endif
