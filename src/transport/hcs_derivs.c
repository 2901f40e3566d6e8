/*
   Exact x1-derivatives of the binary homogeneous cooling state (docs/transport.md, sect.
   T.6), at constant p and T, by implicit differentiation: the s-species derivatives
   (src/hcs/multi.c, docs/multicomponent.md M.4) along e_1 - e_2 for s = 2.  Second degree:
   the bordered system [Q - lambda I, -p; 1^T, 0] (p', lambda') = (-Q' p, 0) (T.6.2);
   fourth degree (exact cumulant): Lambda' = -L^{-1} (L' Lambda + D') (T.6.3);
   W_i = (m_i/2d) v0^4 Lambda_i (T.9), Gaussian W_i = (d+2)/2 n_i T_i^2/m_i.
*/
#include <immix/transport.h>
#include <immix/multi.h>
#include "../hcs/binary.h"

void ImmixHCSDerivsFromMulti(const ImmixMultiHCS *m, const ImmixMultiHCSDerivs *dm, ImmixHCSDerivs *der)
{
  der->dp1_dx1       = dm->dp[0][0];
  der->dlambda_dx1   = dm->dlambda[0];
  der->fourth_exists = dm->fourth_exists;
  for (int i = 0; i < 2; i++) {
    der->W[i]      = dm->W[i];
    der->dW_dx1[i] = dm->dW[0][i];
    for (int j = 0; j < 2; j++) der->Q[i][j] = m->Q[i][j];
  }
}

/*@
   ImmixTransportHCSDerivs - exact x1-derivatives of the binary HCS at constant p, T (docs/transport.md T.6)

   Not collective

   Input Parameters:
+  mix - the binary mixture
.  h - its HCS; must be ImmixHCSCompute(mix) (the s-species state is recomputed from mix)
-  cum - the cumulant of W_i (gaussian or exact)

   Output Parameter:
.  der - d(p1*)/dx1, dlambda/dx1, W_i, dW_i/dx1, the fourth-moment flag and Q

   Notes:
   The s-species derivatives (ImmixMultiHCSDerivatives(), M.4) along e_1 - e_2: the bordered
   system (T.6.2) and, for the exact cumulant, Lambda' = -L^{-1}(L' Lambda + D') (T.6.3).

   Errors: PETSC_ERR_SUP for a mixture that is not binary; PETSC_ERR_USER_INPUT where lambda is
   degenerate (critical point at x1 = 0); those of ImmixMultiHCSDerivatives().

.seealso: ImmixMultiHCSDerivatives(), ImmixTransportAssemble()
@*/
PetscErrorCode ImmixTransportHCSDerivs(const ImmixMixture *mix, const ImmixHCS *h, ImmixCumulant cum, ImmixHCSDerivs *der)
{
  ImmixMultiHCS       m;
  ImmixMultiHCSDerivs dm;

  PetscFunctionBegin;
  PetscCall(ImmixMixtureCheckBinary(mix, "the binary HCS x1-derivatives"));
  PetscCall(PetscMemzero(der, sizeof(*der)));
  PetscCall(ImmixMultiHCSCompute(mix, &m));
  PetscCheck(!m.degenerate, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "HCS eigenvalue lambda is degenerate (critical point at x1 = 0): its x1-derivative does not exist");
  PetscCall(ImmixMultiHCSDerivatives(mix, &m, cum, &dm));
  ImmixHCSDerivsFromMulti(&m, &dm, der);
  (void)h;
  PetscFunctionReturn(0);
}
