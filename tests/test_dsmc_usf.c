/*
   DSMC of uniform shear flow (ImmixDSMCMultiShearRun, docs/dsmc_usf.md USF.7) against the
   exact second moments (ImmixUSFEvolve).  Fixed seeds; error bars are standard errors over the
   replicas (t with R - 1 degrees of freedom).  Criteria fixed beforehand: every sample within
   4 sigma, the mean of dev^2 over the samples below 2, window averages within 3 sigma; the
   splitting error (halved shear step, same random stream: the shear map draws no random
   numbers) below a quarter of the statistical error.
*/
#include <immix/dsmc_multi.h>
#include <immix/usf.h>
#include <immix/multi.h>
#include <immix/context.h>
#include "multi_common.h"

/* DSMC vs the exact ODE from the DSMC's measured start; returns the window result too */
static PetscErrorCode Compare(const char *what, const ImmixMixture *mix, const ImmixDSMCMultiParams *par, const ImmixDSMCMultiShear *sh, ImmixDSMCMultiShearResult *res, PetscReal *eta_last_ode)
{
  ImmixMixture   real;
  ImmixUSF       u;
  ImmixUSFTensor P0[IMMIX_MAXS];
  ImmixUSFState *ode;
  double         worst = 0, chi2 = 0, ew = 0;
  PetscInt       nd = 0;
  char           name[256];

  PetscFunctionBegin;
  PetscCall(ImmixDSMCMultiShearRun(mix, par, sh, res));
  PetscCall(ImmixDSMCMultiRealisedMixture(mix, par->N, &real));
  PetscCall(ImmixUSFSetUp(&real, NULL, sh->a0, sh->protocol, &u));
  for (PetscInt i = 0; i < mix->s; i++) {
    P0[i].xx = P0[i].yy = P0[i].zz = res->p[i];
    P0[i].xy                       = 0;
  }
  PetscCall(PetscMalloc1(res->n, &ode));
  PetscCall(ImmixUSFEvolve(&u, P0, res->n, res->tau, ode));
  for (PetscInt k = 1; k < res->n; k++) {
    const double de = (res->eta[k] - ode[k].eta) / res->eta_err[k], dT = (res->T[k] - ode[k].T) / res->T_err[k];
    worst = PetscMax(worst, PetscMax(fabs(de), fabs(dT)));
    chi2 += de * de + dT * dT;
    nd += 2;
    if (res->tau[k] >= sh->window[0] - 1e-9 && res->tau[k] <= sh->window[1] + 1e-9) ew += ode[k].eta / res->nwin;
  }
  PetscCall(PetscSNPrintf(name, sizeof name, "%s: eta_usf and T/T0 at %d samples within 4 sigma of the exact ODE (worst %.2f sigma)", what, (int)(res->n - 1), worst));
  CheckTrue(name, worst <= 4);
  PetscCall(PetscSNPrintf(name, sizeof name, "%s: mean dev^2 = %.2f < 2", what, chi2 / nd));
  CheckTrue(name, chi2 / nd < 2);
  if (res->nwin > 0) {
    PetscCall(PetscSNPrintf(name, sizeof name, "%s: window eta_usf %.4f +- %.4f vs ODE %.4f within 3 sigma", what, (double)res->eta_win, (double)res->eta_win_err, ew));
    CheckTrue(name, fabs(res->eta_win - ew) <= 3 * res->eta_win_err);
  }
  *eta_last_ode = ode[res->n - 1].eta;
  PetscCall(PetscFree(ode));
  PetscFunctionReturn(0);
}

/* elastic Maxwell molecules, reduced protocol: late eta_usf against the closed form USF.4 */
static PetscErrorCode Elastic(void)
{
  const PetscReal           m[1] = {1}, x[1] = {1}, al[1] = {1};
  ImmixMixture              mix = Species(3, 1, m, x, al);
  ImmixDSMCMultiParams      par;
  ImmixDSMCMultiShear       sh = {0.5, IMMIX_USF_REDUCED, 0.05, 20, {10, 20}};
  ImmixDSMCMultiShearResult res;
  PetscReal                 last, nu = 0.4, g, lo = 0, hi = 1;
  char                      name[200];

  PetscFunctionBegin;
  PetscCall(ImmixDSMCMultiParamsSetDefaults(&par));
  par.N         = 10000;
  par.replicas  = 16;
  par.tau_equil = 0;
  par.sample_dt = 1;
  par.seed      = 20261215;
  PetscCall(Compare("elastic d = 3, reduced a* = 0.5, N = 1e4, 16 replicas, seeds 20261215 + r", &mix, &par, &sh, &res, &last));
  /* g (nu + g)^2 = (2/d) a^2 nu by bisection (USF.4 with lambda = 0); eta = nu/(nu + g)^2 */
  for (int it = 0; it < 200; it++) {
    g = 0.5 * (lo + hi);
    if (g * (nu + g) * (nu + g) > 2.0 / 3 * 0.25 * nu) hi = g;
    else lo = g;
  }
  PetscCall(PetscSNPrintf(name, sizeof name, "elastic: DSMC eta_usf(tau = 20) = %.4f +- %.4f vs closed form nu/(nu+g)^2 = %.4f within 4 sigma", (double)res.eta[res.n - 1], (double)res.eta_err[res.n - 1], nu / ((nu + g) * (nu + g))));
  CheckTrue(name, fabs(res.eta[res.n - 1] - nu / ((nu + g) * (nu + g))) <= 4 * res.eta_err[res.n - 1]);
  PetscCall(ImmixDSMCMultiShearResultDestroy(&res));
  PetscFunctionReturn(0);
}

/* disordered binary (fig. 3 alphas, mu = 2, x1 = 0.2), physical protocol; and the halved step */
static PetscErrorCode Binary(void)
{
  const PetscReal           m[2] = {2, 1}, x[2] = {0.2, 0.8}, al[3] = {0.9, 0.9, 0.6};
  ImmixMixture              mix = Species(2, 2, m, x, al);
  ImmixDSMCMultiParams      par;
  ImmixDSMCMultiShear       sh = {0.05, IMMIX_USF_PHYSICAL, 0.1, 16, {6, 16}};
  ImmixDSMCMultiShearResult a, b;
  PetscReal                 last;
  char                      name[200];

  PetscFunctionBegin;
  PetscCall(ImmixDSMCMultiParamsSetDefaults(&par));
  par.N         = 10000;
  par.replicas  = 16;
  par.tau_equil = 20;
  par.sample_dt = 1;
  par.seed      = 7;
  PetscCall(Compare("binary mu = 2, x1 = 0.2, physical a*_0 = 0.05, N = 1e4, 16 replicas, seeds 7 + r", &mix, &par, &sh, &a, &last));
  sh.dt = 0.05;
  PetscCall(ImmixDSMCMultiShearRun(&mix, &par, &sh, &b));
  PetscCall(PetscSNPrintf(name, sizeof name, "shear step 0.1 vs 0.05 (same random stream): window eta %.5f vs %.5f, difference below 0.25 sigma_stat = %.4f", (double)a.eta_win, (double)b.eta_win, 0.25 * (double)a.eta_win_err));
  CheckTrue(name, fabs(a.eta_win - b.eta_win) <= 0.25 * a.eta_win_err);
  PetscCall(ImmixDSMCMultiShearResultDestroy(&a));
  PetscCall(ImmixDSMCMultiShearResultDestroy(&b));
  PetscFunctionReturn(0);
}

static PetscErrorCode Refuse(void)
{
  const PetscReal           m[1] = {1}, x[1] = {1}, al[1] = {0.8};
  ImmixMixture              mix = Species(3, 1, m, x, al);
  ImmixDSMCMultiParams      par;
  ImmixDSMCMultiShear       sh = {0.1, IMMIX_USF_PHYSICAL, 0.03, 1, {0, 0}};
  ImmixDSMCMultiShearResult res;
  PetscErrorCode            err;

  PetscFunctionBegin;
  PetscCall(ImmixDSMCMultiParamsSetDefaults(&par));
  par.N         = 1000;
  par.sample_dt = 0.5;
  PetscCall(PetscPushErrorHandler(PetscReturnErrorHandler, NULL));
  err = ImmixDSMCMultiShearRun(&mix, &par, &sh, &res); /* 0.5 is not a multiple of 0.03 */
  PetscCall(PetscPopErrorHandler());
  CheckTrue("refuses a sampling interval that is not a multiple of the shear step", err == PETSC_ERR_USER_INPUT);
  /* the hard-sphere kernel is the Enskog DSMC (tests/test_dsmc_usf_hs.c); the Maxwell kernel has no dense form */
  sh.dt   = 0.05;
  mix.phi = 0.2;
  PetscCall(ImmixMixtureSetUp(&mix));
  PetscCall(PetscPushErrorHandler(PetscReturnErrorHandler, NULL));
  err = ImmixDSMCMultiShearRun(&mix, &par, &sh, &res);
  PetscCall(PetscPopErrorHandler());
  CheckTrue("refuses the Maxwell kernel at phi > 0", err != 0);
  PetscFunctionReturn(0);
}

int main(int argc, char **argv)
{
  PetscCall(PetscInitialize(&argc, &argv, NULL, NULL));
  PetscCall(ImmixContextCreate(PETSC_COMM_SELF, &ctx));
  PetscCall(Elastic());
  PetscCall(Binary());
  PetscCall(Refuse());
  PetscCall(ImmixContextDestroy(&ctx));
  {
    int rc = CheckSummary("test_dsmc_usf");
    PetscCall(PetscFinalize());
    return rc;
  }
}
