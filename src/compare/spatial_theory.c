/*
   Predictions for the spatially resolved DSMC (include/immix/compare.h; the comparison layer, above the theory and the DSMC): the
   Navier-Stokes modes of docs/spatial.md (X.6-X.7, ImmixSpatialNavierStokesMatrix) at the
   simulated mixture, the self-diffusion coefficient of tagged particles and the critical
   wave numbers of the HCS instability (docs/dsmc_spatial.md SD.7).
*/
#include <immix/compare.h>
#include <immix/spatial.h>

/* largest real part of the NS eigenvalues of a sector at k l */
static PetscErrorCode MaxRe(const ImmixMixture *mix, const ImmixTransport *tr, ImmixSpatialSector sec, PetscReal k, PetscReal *mx)
{
  PetscReal A[16], re[4], im[4];
  PetscInt  n;

  PetscFunctionBegin;
  PetscCall(ImmixSpatialNavierStokesMatrix(mix, tr, sec, k, &n, A));
  PetscCall(ImmixSpatialEig(n, A, re, im, NULL, NULL));
  *mx = re[0];
  for (PetscInt i = 1; i < n; i++) *mx = PetscMax(*mx, re[i]);
  PetscFunctionReturn(0);
}

/* SD.7: the end of the unstable interval that starts at k -> 0 (scan from 0.002 in steps of
   0.002 up to 5, then bisection); 0 if the sector is stable at small k.  Growth that appears
   again at larger k (the NS heat mode of strongly inelastic mixtures, c2 > 0, which the
   Boltzmann modes turn into a damped sound pair: docs/spatial.md) is not an instability of the
   HCS and is reported separately (*kagain, 0 if none) */
static PetscErrorCode CriticalK(const ImmixMixture *mix, const ImmixTransport *tr, ImmixSpatialSector sec, PetscReal *kc, PetscReal *kagain)
{
  PetscReal mx, k = 0.002;

  PetscFunctionBegin;
  *kc = *kagain = 0;
  PetscCall(MaxRe(mix, tr, sec, k, &mx));
  if (mx > 1e-12) {
    PetscReal lo, hi;
    for (; k <= 5; k += 0.002) {
      PetscCall(MaxRe(mix, tr, sec, k, &mx));
      if (mx <= 1e-12) break;
    }
    lo = k - 0.002, hi = k;
    for (PetscInt it = 0; it < 40; it++) {
      PetscReal mid = 0.5 * (lo + hi);
      PetscCall(MaxRe(mix, tr, sec, mid, &mx));
      if (mx > 1e-12) lo = mid;
      else hi = mid;
    }
    *kc = k > 5 ? IMMIX_INF : 0.5 * (lo + hi);
  }
  for (; k <= 5; k += 0.002) {
    PetscCall(MaxRe(mix, tr, sec, k, &mx));
    if (mx > 1e-12) {
      *kagain = k;
      break;
    }
  }
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixDSMCSpatialTheoryCompute(const ImmixMixture *mix, ImmixDSMCSpatialTheory *th)
{
  PetscFunctionBegin;
  PetscCall(PetscMemzero(th, sizeof(*th)));
  th->kc_shear = th->kc_long = IMMIX_INF;
  th->D0 = th->Dself_D0 = th->tcorr = IMMIX_INF;
  if (mix->s != 2) PetscFunctionReturn(0);
  PetscCall(ImmixHCSCompute(mix, &th->hcs));
  th->cumulant = th->hcs.fourth_exists ? IMMIX_CUMULANT_EXACT : IMMIX_CUMULANT_GAUSSIAN;
  PetscCall(ImmixTransportComputeDirect(mix, th->cumulant, &th->tr));
  th->D0 = ImmixTransportD0(mix);
  PetscCall(ImmixTransportSelfDiffusion(mix, th->hcs.lambda, th->hcs.p1_over_x1, &th->Dself_D0, &th->tcorr));
  th->ok = (PetscBool)(th->tr.mass_status == IMMIX_COEF_OK && th->tr.visc_status == IMMIX_COEF_OK && th->tr.heat_status == IMMIX_COEF_OK);
  if (!th->ok) PetscFunctionReturn(0);
  PetscCall(CriticalK(mix, &th->tr, IMMIX_SPATIAL_TRANSVERSE, &th->kc_shear, &th->kgrow_shear));
  PetscCall(CriticalK(mix, &th->tr, IMMIX_SPATIAL_LONGITUDINAL, &th->kc_long, &th->kgrow_long));
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixDSMCSpatialTheoryGrowth(const ImmixMixture *mix, const ImmixDSMCSpatialTheory *th, PetscReal k, PetscReal *shear, PetscReal *longitudinal)
{
  PetscFunctionBegin;
  *shear = *longitudinal = IMMIX_INF;
  if (!th->ok) PetscFunctionReturn(0);
  PetscCall(MaxRe(mix, &th->tr, IMMIX_SPATIAL_TRANSVERSE, k, shear));
  PetscCall(MaxRe(mix, &th->tr, IMMIX_SPATIAL_LONGITUDINAL, k, longitudinal));
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixDSMCSpatialTheoryRate(const ImmixMixture *mix, const ImmixDSMCSpatialTheory *th, ImmixDSMCSpatialWave w, PetscReal k, PetscReal *rate)
{
  PetscReal A[16], re[4], im[4], vr[16], share[4], tshare[4];
  PetscInt  n, idiff = -1, best = -1;

  PetscFunctionBegin;
  *rate = IMMIX_INF;
  if (!th->ok || w == IMMIX_DSMCS_NONE) PetscFunctionReturn(0);
  if (w == IMMIX_DSMCS_SHEAR) {
    PetscCall(ImmixSpatialNavierStokesMatrix(mix, &th->tr, IMMIX_SPATIAL_TRANSVERSE, k, &n, A));
    *rate = A[0];
    PetscFunctionReturn(0);
  }
  PetscCall(ImmixSpatialNavierStokesMatrix(mix, &th->tr, IMMIX_SPATIAL_LONGITUDINAL, k, &n, A));
  PetscCall(ImmixSpatialEig(n, A, re, im, vr, NULL));
  for (PetscInt j = 0; j < n; j++) { /* delta x1 share of the (real) eigenvectors */
    PetscReal nv = 0;
    for (PetscInt i = 0; i < n; i++) nv += vr[i * n + j] * vr[i * n + j];
    share[j] = PetscAbsReal(im[j]) > 1e-12 ? -1 : PetscAbsReal(vr[0 * n + j]) / PetscSqrtReal(nv);
    if (share[j] >= 0 && (idiff < 0 || share[j] > share[idiff])) idiff = j;
  }
  if (w == IMMIX_DSMCS_CONCENTRATION) {
    if (idiff >= 0) *rate = re[idiff];
    PetscFunctionReturn(0);
  }
  for (PetscInt j = 0; j < n; j++) { /* temperature share theta = pi - rn */
    PetscReal nv = 0;
    if (j == idiff || PetscAbsReal(im[j]) > 1e-12) continue;
    for (PetscInt i = 0; i < n; i++) nv += vr[i * n + j] * vr[i * n + j];
    tshare[j] = PetscAbsReal(vr[2 * n + j] - vr[1 * n + j]) / PetscSqrtReal(nv);
    if (best < 0 || tshare[j] > tshare[best]) best = j;
  }
  if (best >= 0) *rate = re[best];
  PetscFunctionReturn(0);
}
