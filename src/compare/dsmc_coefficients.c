/*
   What the DSMC measurements mean in the theory's terms (include/immix/compare_dsmc.h):
   rate -> coefficient conversions (SD.8), exact coefficients, the hard-sphere theory and the
   start temperatures of the spatial DSMC, the Boltzmann modes at the box's wave numbers, the
   MSD -> self-diffusion conversion and eq. 5.2.  Moved from the program (src/app) so that the
   Python module and the examples use the same formulas.
*/
#include <immix/compare_dsmc.h>
#include <immix/spatial.h>
#include <immix/multi.h>
#include <string.h>
#include <math.h>

/*@
   ImmixDSMCSpatialHSTheoryCompute - the hard-sphere theory of a collision model for the spatial DSMC: HCS, eta, shear instability

   Not collective

   Input Parameters:
+  coll - the collision model (hard spheres at its Sonine order)
-  mix - the simulated mixture

   Output Parameter:
.  hs - lambda, T_i/T, eta (ok when it exists and is positive), the Sonine order and
        k_c = sqrt(-lambda rho/(eta mbar)) of the NS shear rate s(k) = -eta mbar k^2/(2 rho) - lambda/2 (0: stable)

.seealso: ImmixDSMCSpatialHSShearRate(), ImmixCollisionHCS(), ImmixCollisionTransport()
@*/
PetscErrorCode ImmixDSMCSpatialHSTheoryCompute(ImmixCollision coll, const ImmixMixture *mix, ImmixDSMCSpatialHSTheory *hs)
{
  ImmixMultiHCS          hcs;
  ImmixMultiCoefficients coef;

  PetscFunctionBegin;
  PetscCall(PetscMemzero(hs, sizeof(*hs)));
  hs->on = PETSC_TRUE;
  PetscCall(ImmixCollisionGetSonineOrder(coll, &hs->M));
  PetscCall(ImmixCollisionHCS(coll, mix, &hcs));
  PetscCall(ImmixCollisionTransport(coll, mix, &coef));
  hs->lambda = hcs.lambda;
  for (PetscInt k = 0; k < mix->s; k++) hs->T[k] = hcs.T[k];
  hs->eta = coef.eta;
  hs->ok  = (PetscBool)(coef.visc_status == IMMIX_COEF_OK && coef.eta > 0);
  hs->kc  = hs->ok && hs->lambda < -1e-12 ? PetscSqrtReal(-hs->lambda * mix->rho / (hs->eta * mix->mbar)) : 0;
  PetscFunctionReturn(0);
}

/*@
   ImmixDSMCSpatialHSShearRate - the NS shear rate s(k) = -eta mbar k^2/(2 rho) - lambda/2 of the hard-sphere theory (SD.8 inverted)

   Not collective

   Input Parameters:
+  mix - the mixture
.  hs - the hard-sphere theory (ImmixDSMCSpatialHSTheoryCompute())
-  k - the wave number, units 1/l

   Notes:
   inf when the viscosity does not exist.

.seealso: ImmixDSMCSpatialHSTheoryCompute()
@*/
PetscReal ImmixDSMCSpatialHSShearRate(const ImmixMixture *mix, const ImmixDSMCSpatialHSTheory *hs, PetscReal k)
{
  return hs->ok ? -hs->eta * mix->mbar * k * k / (2 * mix->rho) - 0.5 * hs->lambda : IMMIX_INF;
}

/*@
   ImmixDSMCSpatialCoefficient - the transport coefficient a measured decay rate of a wave implies (SD.8)

   Not collective

   Input Parameters:
+  mix - the mixture
.  w - the wave
.  k - its wave number, units 1/l
.  rate - the decay rate s of its amplitude (scaled frame, units nu)
-  lambda - the cooling rate of the scaled frame

   Notes:
   shear eta = -(s + lambda/2) 2 rho/(mbar k^2); concentration D = -s/((mbar/2) k^2); heat
   kappa_elastic = -(s - lambda/2)(d + 2)/(mbar k^2), the single-gas form, exact for
   mechanically equivalent species (ImmixDSMCSpatialHeatCoefficientDefined()); inf for no wave.

.seealso: ImmixDSMCSpatialExactCoefficient(), ImmixDSMCSpatialCoefficientName()
@*/
PetscReal ImmixDSMCSpatialCoefficient(const ImmixMixture *mix, ImmixDSMCSpatialWave w, PetscReal k, PetscReal rate, PetscReal lambda)
{
  const PetscReal g = 0.5 * mix->mbar * k * k;
  switch (w) {
  case IMMIX_DSMCS_SHEAR: return -(rate + 0.5 * lambda) * mix->rho / g;
  case IMMIX_DSMCS_CONCENTRATION: return -rate / g;
  case IMMIX_DSMCS_HEAT: return -(rate - 0.5 * lambda) * (mix->d + 2) / (2 * g);
  default: return IMMIX_INF;
  }
}

/*@
   ImmixDSMCSpatialHeatCoefficientDefined - whether the heat wave's rate implies a conductivity (SD.14)

   Not collective

   Input Parameter:
.  mix - the mixture

   Notes:
   The single-gas heat coefficient of ImmixDSMCSpatialCoefficient() describes the isobaric wave
   only for an elastic gas of mechanically equivalent species.  With cooling (any alpha < 1) or
   unequal species the isobaric state is not one NS eigenvector: at k -> 0 it is a combination
   of the density (clustering) mode and the temperature mode (docs/dsmc_spatial.md sect. 5), so
   no coefficient is implied by the rate alone.

.seealso: ImmixDSMCSpatialCoefficient()
@*/
PetscBool ImmixDSMCSpatialHeatCoefficientDefined(const ImmixMixture *mix)
{
  for (PetscInt i = 0; i < mix->s; i++) {
    if (mix->m[i] != mix->m[0]) return PETSC_FALSE;
    for (PetscInt j = 0; j < mix->s; j++)
      if (mix->alpha[i][j] != 1) return PETSC_FALSE;
  }
  return PETSC_TRUE;
}

/*@C
   ImmixDSMCSpatialCoefficientName - the name of the coefficient a wave's rate implies: eta, D or kappa_eff

   Not collective

   Input Parameter:
.  w - the wave

.seealso: ImmixDSMCSpatialCoefficient()
@*/
const char *ImmixDSMCSpatialCoefficientName(ImmixDSMCSpatialWave w)
{
  return w == IMMIX_DSMCS_SHEAR ? "eta" : (w == IMMIX_DSMCS_CONCENTRATION ? "D" : "kappa_eff");
}

/*@
   ImmixDSMCSpatialExactCoefficient - the Chapman-Enskog value of the coefficient a wave measures

   Not collective

   Input Parameters:
+  th - the Maxwell-model theory (ImmixDSMCSpatialTheoryCompute())
.  hs - the hard-sphere theory (on: it is used, eta only)
-  w - the wave

   Notes:
   eta, D, or kappa + L (the conductivity at fixed density; single gas: kappa + n L); inf where
   the theory is not available.

.seealso: ImmixDSMCSpatialCoefficient()
@*/
PetscReal ImmixDSMCSpatialExactCoefficient(const ImmixDSMCSpatialTheory *th, const ImmixDSMCSpatialHSTheory *hs, ImmixDSMCSpatialWave w)
{
  if (hs->on) return hs->ok && w == IMMIX_DSMCS_SHEAR ? hs->eta : IMMIX_INF;
  if (!th->ok) return IMMIX_INF;
  switch (w) {
  case IMMIX_DSMCS_SHEAR: return th->tr.eta;
  case IMMIX_DSMCS_CONCENTRATION: return th->tr.D;
  case IMMIX_DSMCS_HEAT: return th->tr.kappa + th->tr.L;
  default: return IMMIX_INF;
  }
}

/*@
   ImmixDSMCSpatialBoltzmannRates - the Boltzmann hydrodynamic mode of a wave at the box's wave numbers (immix spatial)

   Not collective

   Input Parameters:
+  mix - the mixture
.  th - the theory (ok FALSE: every rate inf)
.  w - the wave (shear: transverse sector; concentration, heat: longitudinal)
.  degree - the truncation degree of the moment hierarchy
.  nk - the number of wave numbers
-  k - the wave numbers, units 1/l

   Output Parameter:
.  rates - the real rate of the mode named like the wave (diffusion, temperature), inf where the
           HCS moments of this degree do not exist or the mode is not real

.seealso: ImmixSpatialHydroModes(), ImmixDSMCSpatialBoltzmannResponse()
@*/
PetscErrorCode ImmixDSMCSpatialBoltzmannRates(const ImmixMixture *mix, const ImmixDSMCSpatialTheory *th, ImmixDSMCSpatialWave w, PetscInt degree, PetscInt nk, const PetscReal k[], PetscReal rates[])
{
  ImmixSpatial       sp;
  ImmixSpatialHydro *hm;
  const char        *want = w == IMMIX_DSMCS_SHEAR ? "shear" : (w == IMMIX_DSMCS_CONCENTRATION ? "diffusion" : "temperature");
  PetscBool          exists;

  PetscFunctionBegin;
  for (PetscInt j = 0; j < nk; j++) rates[j] = IMMIX_INF;
  if (!th->ok || w == IMMIX_DSMCS_NONE) PetscFunctionReturn(0);
  PetscCall(ImmixSpatialExists(mix, degree, &exists, NULL)); /* HCS moments of this degree (not only the fourth: near mu+- they stop at 4 or 6) */
  if (!exists) PetscFunctionReturn(0);
  PetscCall(ImmixSpatialCreate(PETSC_COMM_SELF, &sp));
  PetscCall(ImmixSpatialSetDegree(sp, degree));
  PetscCall(ImmixSpatialSetSector(sp, w == IMMIX_DSMCS_SHEAR ? IMMIX_SPATIAL_TRANSVERSE : IMMIX_SPATIAL_LONGITUDINAL));
  PetscCall(ImmixSpatialSetState(sp, mix));
  PetscCall(PetscMalloc1(nk, &hm));
  PetscCall(ImmixSpatialHydroModes(sp, nk, k, hm));
  for (PetscInt j = 0; j < nk; j++)
    for (PetscInt h = 0; h < hm[j].n; h++)
      if (!strcmp(hm[j].name[h], want) && PetscAbsReal(hm[j].im[h]) < 1e-12) rates[j] = hm[j].re[h];
  PetscCall(PetscFree(hm));
  PetscCall(ImmixSpatialDestroy(&sp));
  PetscFunctionReturn(0);
}

/*@
   ImmixDSMCSpatialStartTemperatures - the HCS partial temperatures T_i/T the spatial DSMC starts from

   Not collective

   Input Parameters:
+  mix - the simulated mixture
.  th - the Maxwell-model theory (ok: T_i/T = p_i^* over x_i of the binary HCS)
-  hs - the hard-sphere theory (on: its T_i/T)

   Output Parameter:
.  T0 - the start temperatures, unchanged where neither theory is available

.seealso: ImmixDSMCSpatialParams, ImmixDSMCSpatialHSTheoryCompute()
@*/
PetscErrorCode ImmixDSMCSpatialStartTemperatures(const ImmixMixture *mix, const ImmixDSMCSpatialTheory *th, const ImmixDSMCSpatialHSTheory *hs, PetscReal T0[])
{
  PetscFunctionBegin;
  if (hs->on)
    for (PetscInt k = 0; k < mix->s; k++) T0[k] = hs->T[k];
  else if (th->ok) {
    T0[0] = th->hcs.p[0] / mix->x[0];
    T0[1] = th->hcs.p[1] / mix->x[1];
  }
  PetscFunctionReturn(0);
}

/*@
   ImmixDSMCSpatialMSDDiffusion - the self-diffusion coefficient an MSD slope implies: D = 2 slope D0/d

   Not collective

   Input Parameters:
+  mix - the mixture
.  th - the Maxwell-model theory (ok: its D0)
.  hs - the hard-sphere theory (on: D0 = d/(2 mbar))
-  slope - the slope of <dz^2> in tau, units l^2

   Notes:
   <dz^2> = 2 (D_self/(nu l^2)) tau and nu l^2 = 2 T/(mbar nu) of any model (the IMM's D0
   equals it; docs/dsmc.md).

.seealso: ImmixDSMCSpatialMSDSlope()
@*/
PetscReal ImmixDSMCSpatialMSDDiffusion(const ImmixMixture *mix, const ImmixDSMCSpatialTheory *th, const ImmixDSMCSpatialHSTheory *hs, PetscReal slope)
{
  const PetscReal D0 = th->ok ? th->D0 : (hs->on ? mix->d / (2 * mix->mbar) : ImmixTransportD0(mix));
  return 2 * slope / mix->d * D0;
}

/*@
   ImmixDSMCEq52Factor - the factor f of eq. 5.2, D/D0 = f gamma, of the tracer diffusion with a measured gamma

   Not collective

   Input Parameters:
+  mix - the binary mixture
-  tracer - its tracer-limit HCS (ImmixHCSTracer(): lambda_1^(0) in the ordered, lambda_2^(0) in the disordered phase)

   Notes:
   f = 2 mu_21/(d (nu_D + lambda^(0)/2)), nu_D = (1 + beta_12)/(2 d).

.seealso: ImmixHCSTracer()
@*/
PetscReal ImmixDSMCEq52Factor(const ImmixMixture *mix, const ImmixHCS *tracer)
{
  const PetscReal nuD = (1 + mix->beta[0][1]) / (2.0 * mix->d), lam0 = tracer->ordered ? tracer->lambda0[0] : tracer->lambda0[1];
  return 2.0 * mix->mred[1][0] / mix->d / (nuD + lam0 / 2);
}

/*@
   ImmixDSMCTheoryCompute - the theory of a homogeneous binary DSMC run: HCS, relaxation and correlation times, self- and mutual diffusion

   Not collective

   Input Parameter:
.  mix - the simulated mixture (x1 = N1/N, set up)

   Output Parameter:
.  th - the finite-x1 (ImmixHCSCompute()) and tracer-limit (ImmixHCSTracer()) HCS; t_relax =
        1/|lambda1^(0) - lambda2^(0)| (1e12 when they coincide); the self-diffusion of tagged
        impurities and its velocity correlation time (10 when not positive and finite); the
        equilibration the impurity energy needs, 5 t_relax plus ln(E1/E / x1) t_relax in the
        ordered phase (it grows from x1 at equal start temperatures); the Chapman-Enskog D/D0
        at x1 (system T.3; inf unless it exists) and in the tracer limit (eqs. 4.4, 4.13)

.seealso: ImmixDSMCTheoryAutoParams(), ImmixTransportSelfDiffusion()
@*/
PetscErrorCode ImmixDSMCTheoryCompute(const ImmixMixture *mix, ImmixDSMCTheory *th)
{
  PetscReal      gap;
  ImmixTransport tr; /* the mutual D of eq. b1 at the simulated x1 (mass system T.3) */

  PetscFunctionBegin;
  PetscCall(ImmixHCSCompute(mix, &th->hf));
  PetscCall(ImmixHCSTracer(mix, &th->ht));
  gap         = PetscAbsReal(th->ht.lambda0[0] - th->ht.lambda0[1]);
  th->t_relax = gap > 1e-12 ? 1.0 / gap : 1e12;
  PetscCall(ImmixTransportSelfDiffusion(mix, th->hf.lambda, th->hf.p1_over_x1, &th->Dself, &th->t_corr));
  if (!(th->t_corr > 0) || !isfinite(th->t_corr)) th->t_corr = 10;
  PetscCall(ImmixTransportComputeDirect(mix, IMMIX_CUMULANT_GAUSSIAN, &tr));
  th->D_CE = tr.mass_status == IMMIX_COEF_OK ? tr.D_D0 : (PetscReal)INFINITY;
  PetscCall(ImmixTransportTracerDiffusion(mix, &th->D_CE_tracer)); /* eqs. 4.4, 4.13 */
  /* the impurity energy relaxes at the rate |lambda1^(0) - lambda2^(0)|; in the ordered phase it
     must grow from x1 (equal temperatures at the start) to E1/E: ln(E1/E / x1) more e-foldings */
  th->t_equil_need = 5 * th->t_relax;
  if (th->hf.E1_E > mix->x1) th->t_equil_need += PetscLogReal(th->hf.E1_E / mix->x1) * th->t_relax;
  PetscFunctionReturn(0);
}

/*@
   ImmixDSMCTheoryAutoParams - the automatic run lengths of a homogeneous DSMC run from its theory

   Not collective

   Input Parameter:
.  th - the theory (ImmixDSMCTheoryCompute())

   Input/Output Parameter:
.  par - lag_max <= 0 becomes 10 t_corr; tau_equil < 0 becomes max(20, 2 t_equil_need, 5 t_corr), at most 2e4

.seealso: ImmixDSMCTheoryCompute(), ImmixDSMCParamsSetDefaults()
@*/
PetscErrorCode ImmixDSMCTheoryAutoParams(const ImmixDSMCTheory *th, ImmixDSMCParams *par)
{
  PetscFunctionBegin;
  if (par->lag_max <= 0) par->lag_max = 10 * th->t_corr;
  if (par->tau_equil < 0) par->tau_equil = PetscMin(2e4, PetscMax(20.0, PetscMax(2 * th->t_equil_need, 5 * th->t_corr)));
  PetscFunctionReturn(0);
}
