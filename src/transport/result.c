/*
   The binary result ImmixTransport from the solutions of the three systems (docs/transport.md
   T.3-T.5): the coefficients in the binary unknowns, their totals, and the reduced forms with
   the reference values D0 (eq. 5.1), Dp0 (sect. 4) and eta_dis (eq. 4.16).  Units
   n = T = m2 = nu = 1 (p = 1).  Used by the status rules (assemble.c) and the pole flags
   (poles.c); uses neither.
*/
#include <immix/transport.h>

PetscReal ImmixTransportD0(const ImmixMixture *mix)
{
  return 0.5 * (PetscReal)mix->d / mix->mbar; /* eq. 5.1, p = nu = 1 */
}

PetscReal ImmixTransportDp0(const ImmixMixture *mix)
{
  return 0.5 * (PetscReal)mix->d * (1 - mix->mu * mix->mu); /* sect. 4: Dp0 = d (1 - mu^2) T/(2 m2 nu) */
}

PetscReal ImmixTransportEtaDis(const ImmixMixture *mix)
{
  PetscReal d = (PetscReal)mix->d, a = mix->alpha[1][1];
  return 4 * d * (d + 2) / (2 * (1 - a * a) + d * (1 + a) * (3 + a)); /* eq. 4.16, p = nu = 1 */
}

PetscErrorCode ImmixTransportReduced(const ImmixMixture *mix, ImmixTransport *t)
{
  PetscReal Dp0 = ImmixTransportDp0(mix);

  PetscFunctionBegin;
  t->D_D0       = t->D / ImmixTransportD0(mix);
  t->Dp_Dp0     = t->Dp == 0 ? 0 : (Dp0 != 0 ? t->Dp / Dp0 : (t->Dp > 0 ? IMMIX_INF : -IMMIX_INF));
  t->eta_etadis = t->eta / ImmixTransportEtaDis(mix);
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixTransportFinish(const ImmixMixture *mix, const PetscReal Xm[3], const PetscReal Xv[2], const PetscReal Xh[6], ImmixTransport *t)
{
  PetscFunctionBegin;
  t->D      = Xm[0];
  t->Dp     = Xm[1];
  t->Dprime = Xm[2];
  t->eta1   = Xv[0];
  t->eta2   = Xv[1];
  t->eta    = Xv[0] + Xv[1];
  t->Dpp1   = Xh[0];
  t->Dpp2   = Xh[1];
  t->L1     = Xh[2];
  t->L2     = Xh[3];
  t->kappa1 = Xh[4];
  t->kappa2 = Xh[5];
  t->Dpp    = Xh[0] + Xh[1];
  t->L      = Xh[2] + Xh[3];
  t->kappa  = Xh[4] + Xh[5];
  if (mix) PetscCall(ImmixTransportReduced(mix, t));
  else { /* only the totals were refreshed (SetStatus): reduced forms follow the totals */
    if (PetscIsInfReal(t->D)) t->D_D0 = IMMIX_INF;
    if (PetscIsInfReal(t->Dp)) t->Dp_Dp0 = IMMIX_INF;
    if (PetscIsInfReal(t->eta)) t->eta_etadis = IMMIX_INF;
  }
  PetscFunctionReturn(0);
}

