/*
   The linearised-Boltzmann initial-value response of the wave observables of the spatially
   resolved DSMC (docs/dsmc_spatial.md, "Boltzmann initial-value response"; include/immix/
   compare.h): the Boltzmann counterpart of ns_response.c.  The moment hierarchy of immix
   spatial (src/spectrum/spatial.c, docs/spatial.md X.1-X.3) at degree N is evolved from the
   moments of the state the DSMC imposes (SD.4) with every mode of the hierarchy, as a
   deformation of each species' HCS distribution (X.10, ImmixSpatialInitialVector):
     shear          u_2 = A v0 S for every particle: u[1] = A (transverse sector);
     concentration  positions redrawn at uniform n, each particle keeping its velocity:
                    dn_1 = A (1 - x_1), dn_i = -A x_1 (i > 1; s = 2: dn_2 = -A x_1), dT = 0;
     heat           n ∝ 1 - A S, velocities scaled by sqrt(1 + A S): dn_i = -A, dT_i = A;
   and the observable (SD.5) read from the moments (per unit total density):
     shear          sum_i m_i delta m_i[c_2] / rho                       (momentum, units v0)
     concentration  delta m_1[1]/x_1 - sum_{i>1} delta m_i[1]/(1 - x_1)
     heat           (d/(d+2)) pi - rn,  rn = sum_i delta m_i[1],
                    pi = (2/(d mbar)) sum_i m_i delta m_i[c^2]            (entropy wave)
   a(tau)/a(0), evolved by the matrix exponential (ImmixSpatialEvolve, IMMIX_SPATIAL_EXPM), with
   the Hermite closure of the streaming term (X.11, IMMIX_SPATIAL_CLOSURE_HERMITE).
*/
#include "compareimpl.h"
#include <immix/spatial.h>

/* the wave's initial moment vector y0 and the observable's weights wo (a = wo . y) */
static PetscErrorCode WaveVectors(ImmixSpatial sp, const ImmixMixture *mix, ImmixDSMCSpatialWave w, PetscReal y0[], PetscReal wo[])
{
  ImmixSpatialPerturbation p;
  PetscInt                 n, e[IMMIX_MAXD] = {0}, a;
  const PetscInt           d = mix->d, s = mix->s;
  const PetscReal          x1 = mix->x[0];

  PetscFunctionBegin;
  PetscCall(PetscMemzero(&p, sizeof(p)));
  PetscCall(ImmixSpatialGetSize(sp, &n));
  for (PetscInt b = 0; b < n; b++) wo[b] = 0;
  switch (w) {
  case IMMIX_DSMCS_SHEAR:
    p.u[1] = 1;
    e[1]   = 1;
    for (PetscInt i = 0; i < s; i++) {
      PetscCall(ImmixSpatialGetIndex(sp, i, e, &a));
      wo[a] += mix->m[i] / mix->rho;
    }
    break;
  case IMMIX_DSMCS_CONCENTRATION:
    for (PetscInt i = 0; i < s; i++) {
      p.dn[i] = i == 0 ? 1 - x1 : -x1;
      PetscCall(ImmixSpatialGetIndex(sp, i, e, &a));
      wo[a] += i == 0 ? 1 / x1 : -1 / (1 - x1);
    }
    break;
  case IMMIX_DSMCS_HEAT:
    for (PetscInt i = 0; i < s; i++) {
      p.dn[i] = -1;
      p.dT[i] = 1;
      PetscCall(ImmixSpatialGetIndex(sp, i, e, &a));
      wo[a] += -1; /* - rn */
      for (PetscInt j = 0; j < d; j++) { /* (d/(d+2)) pi */
        e[j] = 2;
        PetscCall(ImmixSpatialGetIndex(sp, i, e, &a));
        e[j] = 0;
        wo[a] += ((PetscReal)d / (d + 2)) * 2 * mix->m[i] / (d * mix->mbar);
      }
    }
    break;
  default: SETERRQ(PETSC_COMM_SELF, PETSC_ERR_ARG_WRONG, "Boltzmann response: no observable for wave %d", (int)w);
  }
  PetscCall(ImmixSpatialInitialVector(sp, &p, y0));
  PetscFunctionReturn(0);
}

/*@C
   ImmixDSMCSpatialBoltzmannResponse - the linearised-Boltzmann response a(tau)/a(0) of the
   observable of a wave imposed as immix dsmc-spatial imposes it (SD.4), with every mode of
   the moment hierarchy of degree N (immix spatial) at k l

   Input: mix - the mixture (any s); degree - N of the hierarchy; w - the wave; k - wave
          number (units 1/l); nt, t[] - times after the wave (tau, increasing, >= 0)
   Output: a[] - the observable relative to its initial value; +inf where the hierarchy does
           not exist (HCS moments of degree N not steady: ordered phase, near mu+-; or the
           shear wave in d = 1, or w none)

   Errors: PETSC_ERR_ARG_OUTOFRANGE for decreasing or negative times

.seealso: ImmixDSMCSpatialBoltzmannResponseRate(), ImmixDSMCSpatialTheoryResponse() (Navier-Stokes),
          ImmixSpatialInitialVector(), ImmixSpatialEvolve()
@*/
PetscErrorCode ImmixDSMCSpatialBoltzmannResponse(const ImmixMixture *mix, PetscInt degree, ImmixDSMCSpatialWave w, PetscReal k, PetscInt nt, const PetscReal t[], PetscReal a[])
{
  ImmixSpatial sp;
  PetscBool    exists;
  PetscInt     n;
  PetscReal   *y0, *wo, *Y, a0 = 0;

  PetscFunctionBegin;
  for (PetscInt i = 0; i < nt; i++) PetscCheck(t[i] >= 0 && (i == 0 || t[i] >= t[i - 1]), PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "Boltzmann response: times must be >= 0 and increasing (t[%" PetscInt_FMT "] = %g)", i, (double)t[i]);
  for (PetscInt i = 0; i < nt; i++) a[i] = IMMIX_INF;
  if (w == IMMIX_DSMCS_NONE || (w == IMMIX_DSMCS_SHEAR && mix->d < 2)) PetscFunctionReturn(0);
  PetscCall(ImmixSpatialExists(mix, degree, &exists, NULL));
  if (!exists) PetscFunctionReturn(0);
  PetscCall(ImmixSpatialCreate(PETSC_COMM_SELF, &sp));
  PetscCall(ImmixSpatialSetDegree(sp, degree));
  PetscCall(ImmixSpatialSetSector(sp, w == IMMIX_DSMCS_SHEAR ? IMMIX_SPATIAL_TRANSVERSE : IMMIX_SPATIAL_LONGITUDINAL));
  PetscCall(ImmixSpatialSetClosure(sp, IMMIX_SPATIAL_CLOSURE_HERMITE)); /* X.11: converges where the zero closure does not (docs/dsmc_spatial.md) */
  PetscCall(ImmixSpatialSetState(sp, mix));
  PetscCall(ImmixSpatialGetSize(sp, &n));
  PetscCall(PetscMalloc3(n, &y0, n, &wo, n * PetscMax(nt, 1), &Y));
  PetscCall(WaveVectors(sp, mix, w, y0, wo));
  PetscCall(ImmixSpatialEvolve(sp, k, IMMIX_SPATIAL_EXPM, y0, nt, t, Y));
  for (PetscInt b = 0; b < n; b++) a0 += wo[b] * y0[b];
  for (PetscInt i = 0; i < nt; i++) {
    PetscReal v = 0;
    for (PetscInt b = 0; b < n; b++) v += wo[b] * Y[i * n + b];
    a[i] = v / a0;
  }
  PetscCall(PetscFree3(y0, wo, Y));
  PetscCall(ImmixSpatialDestroy(&sp));
  PetscFunctionReturn(0);
}

/*@C
   ImmixDSMCSpatialBoltzmannResponseRate - the rate the DSMC's fit would give for the Boltzmann
   response: the least-squares slope of ln a over the samples i = i0..i1 at tau = i dt (the
   estimator of ImmixDSMCSpatialTheoryResponseRate)

   Output: rate (units nu); *ok FALSE (rate +inf) where the hierarchy does not exist at this
           degree, the window has fewer than 3 samples or the response is not positive in it

.seealso: ImmixDSMCSpatialBoltzmannResponse(), ImmixDSMCSpatialTheoryResponseRate()
@*/
PetscErrorCode ImmixDSMCSpatialBoltzmannResponseRate(const ImmixMixture *mix, PetscInt degree, ImmixDSMCSpatialWave w, PetscReal k, PetscReal dt, PetscInt i0, PetscInt i1, PetscReal *rate, PetscBool *ok)
{
  const PetscInt n = i1 - i0 + 1;
  PetscReal     *t, *a;

  PetscFunctionBegin;
  *rate = IMMIX_INF;
  *ok   = PETSC_FALSE;
  if (n < 3 || i0 < 0 || !(dt > 0)) PetscFunctionReturn(0);
  PetscCall(PetscMalloc2(n, &t, n, &a));
  for (PetscInt i = 0; i < n; i++) t[i] = (i0 + i) * dt;
  PetscCall(ImmixDSMCSpatialBoltzmannResponse(mix, degree, w, k, n, t, a));
  PetscCall(ImmixCompareFitLogSlope(n, t, a, rate, ok));
  PetscCall(PetscFree2(t, a));
  PetscFunctionReturn(0);
}
