/*
   Self-diffusion of tagged impurities (docs/dsmc.md, "D/D0 from the mean-square
   displacement"): for inelastic Maxwell particles the mean velocity of a set of tagged
   species-1 particles obeys, in the scaled frame (c = V/v0, time tau),

     d<c>/dtau = -(r + lambda/2) <c>,   r = -sum_j x_j P^{1j}_0,

   exactly, with P^{1j}_0 the engine's ell = 1, n = 0 coefficient for the tagged particle
   alone (its partners are not tagged: no Q term).  The Green-Kubo integral then gives

     D_self/D0 = (2 mu21/d) (T1/T) / (r + lambda/2),   D0 = d p/(2 mbar nu) (eq. 5.1),

   which is eq. 4.4 in the disordered tracer limit (r -> nu_D, T1/T -> gamma) but grows as
   1/x1 in the ordered phase (T1/T ~ (E1/E)/x1): the tagged-particle (self) coefficient that
   a mean-square displacement measures is not the mutual-diffusion coefficient D of
   eq. b1/4.13.  r = [x1 (1+alpha11)/2 + x2 mu21 (1+alpha12)]/d (test_transport checks it).
*/
#include <immix/transport.h>
#include <immix/moments.h>

/*@
   ImmixTransportSelfDiffusion - the exact self-diffusion coefficient of tagged impurities, D_self/D0, and their velocity correlation time

   Not collective

   Input Parameters:
+  mix - the binary mixture
.  lambda - the HCS cooling exponent (T ∝ exp(lambda tau))
-  T1_T - T1/T of the impurities

   Output Parameters:
+  Dself_D0 - (2 mu21/d)(T1/T)/(r + lambda/2), D0 of eq. 5.1; +inf where r + lambda/2 <= 0 (may be NULL)
-  tcorr - 1/(r + lambda/2), units 1/nu; +inf where r + lambda/2 <= 0 (may be NULL)

   Notes:
   d<c>/dtau = -(r + lambda/2) <c> exactly for the tagged particles, r = -sum_j x_j P^{1j}_0
   with the engine's ell = 1, n = 0 coefficient (ImmixCollisionMomentLinear()).  This is what
   the DSMC's mean-square displacement measures (docs/dsmc.md): eq. 4.4 in the disordered
   tracer limit, but growing as 1/x1 in the ordered phase, unlike the mutual D.

.seealso: ImmixDSMCDiffusion(), ImmixTransportTracerDiffusion()
@*/
PetscErrorCode ImmixTransportSelfDiffusion(const ImmixMixture *mix, PetscReal lambda, PetscReal T1_T, PetscReal *Dself_D0, PetscReal *tcorr)
{
  const PetscReal one[1] = {1};
  PetscReal       r = 0, rate;

  PetscFunctionBegin;
  for (PetscInt j = 0; j < 2; j++) {
    PetscReal P[1], Q[1];
    PetscCall(ImmixCollisionMomentLinear(mix->ctx, mix->d, ImmixMomentumFactor(mix, 0, j), 1, 0, one, one, P, Q));
    r -= mix->x[j] * P[0];
  }
  rate = r + lambda / 2;
  if (tcorr) *tcorr = rate > 0 ? 1 / rate : IMMIX_INF;
  if (Dself_D0) *Dself_D0 = rate > 0 ? 2 * mix->mred[1][0] / mix->d * T1_T / rate : IMMIX_INF;
  PetscFunctionReturn(0);
}
