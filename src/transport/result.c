/*
   The binary result ImmixTransport from the solutions of the three systems (docs/transport.md
   T.3-T.5): the coefficients in the binary unknowns, their totals, and the reduced forms with
   the reference values D0 (eq. 5.1), Dp0 (sect. 4) and eta_dis (eq. 4.16).  Units
   n = T = m2 = nu = 1 (p = 1).  Used by the status rules (assemble.c) and the pole flags
   (poles.c); uses neither.
*/
#include <immix/transport.h>

/*@
   ImmixTransportD0 - the reference diffusion coefficient D0 = d p/(2 mbar nu) (eq. 5.1), units n = T = m2 = nu = 1

   Not collective

   Input Parameter:
.  mix - the binary mixture

.seealso: ImmixTransportReduced(), ImmixTransportTracerDiffusion()
@*/
PetscReal ImmixTransportD0(const ImmixMixture *mix)
{
  return 0.5 * (PetscReal)mix->d / mix->mbar; /* eq. 5.1, p = nu = 1 */
}

/*@
   ImmixTransportDp0 - the reference pressure diffusion coefficient Dp0 = d (1 - mu^2) T/(2 m2 nu) (seed sect. 4)

   Not collective

   Input Parameter:
.  mix - the binary mixture

.seealso: ImmixTransportReduced()
@*/
PetscReal ImmixTransportDp0(const ImmixMixture *mix)
{
  return 0.5 * (PetscReal)mix->d * (1 - mix->mu * mix->mu); /* sect. 4: Dp0 = d (1 - mu^2) T/(2 m2 nu) */
}

/*@
   ImmixTransportEtaDis - the reference viscosity eta_dis of the gas species 2 (eq. 4.16), units p = nu = 1

   Not collective

   Input Parameter:
.  mix - the binary mixture (alpha_22 and d enter)

.seealso: ImmixTransportReduced()
@*/
PetscReal ImmixTransportEtaDis(const ImmixMixture *mix)
{
  PetscReal d = (PetscReal)mix->d, a = mix->alpha[1][1];
  return 4 * d * (d + 2) / (2 * (1 - a * a) + d * (1 + a) * (3 + a)); /* eq. 4.16, p = nu = 1 */
}

/*@
   ImmixTransportReduced - the reduced coefficients D/D0, Dp/Dp0 and eta/eta_dis of a binary result

   Not collective

   Input Parameters:
+  mix - the binary mixture
-  t - the result with D, Dp, eta

   Output Parameter:
.  t - D_D0, Dp_Dp0 (0 for Dp = 0; +-inf where Dp0 = 0), eta_etadis

.seealso: ImmixTransportD0(), ImmixTransportDp0(), ImmixTransportEtaDis(), ImmixTransportFinish()
@*/
PetscErrorCode ImmixTransportReduced(const ImmixMixture *mix, ImmixTransport *t)
{
  PetscReal Dp0 = ImmixTransportDp0(mix);

  PetscFunctionBegin;
  t->D_D0       = t->D / ImmixTransportD0(mix);
  t->Dp_Dp0     = t->Dp == 0 ? 0 : (Dp0 != 0 ? t->Dp / Dp0 : (t->Dp > 0 ? IMMIX_INF : -IMMIX_INF));
  t->eta_etadis = t->eta / ImmixTransportEtaDis(mix);
  PetscFunctionReturn(0);
}

/*@
   ImmixTransportFinish - fills a binary result from the solutions of the three systems: coefficients, totals and reduced forms

   Not collective

   Input Parameters:
+  mix - the binary mixture; NULL: the reduced forms only follow infinite totals (used by
         ImmixTransportSetStatus() after setting diverging coefficients to +inf)
.  Xm - (D, Dp, D')
.  Xv - (eta1, eta2)
-  Xh - (D''_1, D''_2, L_1, L_2, kappa_1, kappa_2)

   Output Parameter:
.  t - the coefficients, eta = eta1 + eta2, D'' = D''_1 + D''_2, L, kappa likewise, and the
       reduced forms (ImmixTransportReduced())

.seealso: ImmixTransportReduced(), ImmixTransportSetStatus()
@*/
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

