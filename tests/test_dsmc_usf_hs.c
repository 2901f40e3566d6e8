/*
   The Enskog DSMC of uniform shear flow (ESMC, hard-sphere kernel of ImmixDSMCMultiShearRun,
   docs/enskog.md part 3, ES.1-ES.5).  Fixed seeds; error bars are standard errors over the
   replicas.  What is checked, each by a route that does not use the quantity it checks:
   - every collision: momentum conserved, the energy change of the velocities equal to the loss
     formula with the work of the shifted impulse (ES.4), no candidate above the majorant (ES.2);
   - the energy balance of elastic USF (reduced protocol, a* constant): d ln T/d tau =
     -(2/d) a* P*_xy with P*_xy = kinetic + collisional; at phi = 0.3 the collisional part is 80%
     of the stress, so a wrong normalisation of the collisional stress (ES.3: the factor d, the
     1/(2E), the time) breaks it (the sign of the shift, ES.1, is what the Enskog check tests);
   - phi = 0: the collisional parts are exactly zero;
   - elastic phi = 0.25: eta and its collisional part against the Enskog theory (enskog.c, first
     Sonine) within 4 sigma (statistical error 1.5-2%, larger than the first-Sonine error of
     about 1% and the O(a*^2) shear thinning of about 0.5% at a* = 0.3, docs/enskog.md ES-1).
*/
#include <immix/dsmc_multi.h>
#include <immix/enskog.h>
#include <immix/context.h>
#include "check.h"

static ImmixContext ctx;

static PetscErrorCode Mix(PetscInt s, const PetscReal m[], const PetscReal x[], const PetscReal au[], const PetscReal sg[], PetscReal phi, ImmixMixture *mix)
{
  PetscFunctionBegin;
  PetscCall(ImmixMixtureSetDefaults(mix));
  PetscCall(ImmixMixtureSetSpecies(mix, 3, s, m, x, au));
  mix->ctx = ctx;
  mix->phi = phi;
  PetscCall(ImmixMixtureSetDiameters(mix, sg));
  PetscFunctionReturn(0);
}

static PetscErrorCode Params(PetscInt N, PetscInt R, PetscReal tau_equil, PetscReal sample_dt, unsigned long seed, ImmixDSMCMultiParams *par)
{
  PetscFunctionBegin;
  PetscCall(ImmixDSMCMultiParamsSetDefaults(par));
  par->kernel    = IMMIX_DSMC_KERNEL_HARD_SPHERES;
  par->N         = N;
  par->replicas  = R;
  par->tau_equil = tau_equil;
  par->sample_dt = sample_dt;
  par->seed      = seed;
  PetscFunctionReturn(0);
}

/* binary of unequal masses, sizes and alphas at phi = 0.3, strong shear, every collision checked */
static PetscErrorCode Bookkeeping(void)
{
  ImmixMixture              mix;
  ImmixDSMCMultiParams      par;
  ImmixDSMCMultiShear       sh = {0.8, IMMIX_USF_PHYSICAL, 0.05, 1, {0, 0}};
  ImmixDSMCMultiShearResult res;
  char                      name[200];

  PetscFunctionBegin;
  PetscCall(Mix(2, (PetscReal[]){3, 1}, (PetscReal[]){0.4, 0.6}, (PetscReal[]){0.7, 0.8, 0.9}, (PetscReal[]){1.5, 1}, 0.3, &mix));
  PetscCall(Params(2000, 2, 0.5, 0.5, 5, &par));
  par.check = PETSC_TRUE;
  PetscCall(ImmixDSMCMultiShearRun(&mix, &par, &sh, &res));
  PetscCall(PetscSNPrintf(name, sizeof name, "checked collisions (%.0f accepted of %.0f): momentum conserved, |dP|/P = %.1e < 1e-13", res.accepted, res.candidates, (double)res.check_momentum));
  CheckTrue(name, res.accepted > 1000 && res.check_momentum < 1e-13);
  PetscCall(PetscSNPrintf(name, sizeof name, "energy change of the velocities = loss formula + work of the shifted impulse (ES.4): %.1e < 1e-12", (double)res.check_energy));
  CheckTrue(name, res.check_energy < 1e-12);
  PetscCall(PetscSNPrintf(name, sizeof name, "no candidate above the majorant vmax_i + vmax_j + a sigma_ij/2 (%.0f), no speed above its bound at a rescaling (%.1e)", res.exceeded, (double)res.check_bound));
  CheckTrue(name, res.exceeded == 0 && res.check_bound == 0);
  PetscCall(ImmixDSMCMultiShearResultDestroy(&res));
  PetscFunctionReturn(0);
}

/* elastic phi = 0.3, reduced protocol: ln T(tau) against the integral of -(2/3) a* P*_xy */
static PetscErrorCode EnergyBalance(void)
{
  ImmixMixture              mix;
  ImmixDSMCMultiParams      par;
  ImmixDSMCMultiShear       sh = {0.6, IMMIX_USF_REDUCED, 0.025, 4, {0, 0}};
  ImmixDSMCMultiShearResult res;
  PetscReal                 pred = 0, var = 0, lnT, lnT_err, fc = 0;
  char                      name[240];

  PetscFunctionBegin;
  PetscCall(Mix(1, (PetscReal[]){1}, (PetscReal[]){1}, (PetscReal[]){1}, (PetscReal[]){1}, 0.3, &mix));
  PetscCall(Params(4000, 8, 0.5, 0.25, 31, &par));
  PetscCall(ImmixDSMCMultiShearRun(&mix, &par, &sh, &res));
  /* interval k-1 -> k: collisional stress is the interval mean, kinetic the trapezoid of the samples */
  for (PetscInt k = 1; k < res.n; k++) {
    const PetscReal dt = res.tau[k] - res.tau[k - 1], pk = 0.5 * (res.Pxy_k[k] + res.Pxy_k[k - 1]);
    pred += -(2.0 / 3) * sh.a0 * (pk + res.Pxy_c[k]) * dt;
    var += PetscSqr((2.0 / 3) * sh.a0 * dt) * (PetscSqr(res.Pxy_c_err[k]) + 0.5 * (PetscSqr(res.Pxy_k_err[k]) + PetscSqr(res.Pxy_k_err[k - 1])));
    fc += res.Pxy_c[k] / (res.Pxy_k[k] + res.Pxy_c[k]) / (res.n - 1);
  }
  lnT     = PetscLogReal(res.T[res.n - 1]);
  lnT_err = res.T_err[res.n - 1] / res.T[res.n - 1];
  PetscCall(PetscSNPrintf(name, sizeof name, "elastic phi = 0.3, a* = 0.6: ln T(4) = %.5f +- %.5f = int -(2/3) a* (P^k_xy + P^c_xy) dtau = %.5f +- %.5f within 4 sigma (collisional share %.2f)", (double)lnT, (double)lnT_err, (double)pred, (double)PetscSqrtReal(var), (double)fc));
  CheckTrue(name, PetscAbsReal(lnT - pred) <= 4 * PetscSqrtReal(var + lnT_err * lnT_err));
  CheckTrue("the collisional share of the stress at phi = 0.3 is above 0.6 (the balance tests it)", fc > 0.6);
  PetscCall(ImmixDSMCMultiShearResultDestroy(&res));
  PetscFunctionReturn(0);
}

/* phi = 0: no collisional transfer */
static PetscErrorCode Dilute(void)
{
  ImmixMixture              mix;
  ImmixDSMCMultiParams      par;
  ImmixDSMCMultiShear       sh = {0.4, IMMIX_USF_PHYSICAL, 0.05, 2, {1, 2}};
  ImmixDSMCMultiShearResult res;
  PetscReal                 cmax = 0;

  PetscFunctionBegin;
  PetscCall(Mix(1, (PetscReal[]){1}, (PetscReal[]){1}, (PetscReal[]){0.9}, (PetscReal[]){1}, 0, &mix));
  PetscCall(Params(2000, 2, 0.5, 0.5, 3, &par));
  PetscCall(ImmixDSMCMultiShearRun(&mix, &par, &sh, &res));
  for (PetscInt k = 0; k < res.n; k++) cmax = PetscMax(cmax, PetscMax(PetscAbsReal(res.Pxy_c[k]), PetscMax(PetscAbsReal(res.eta_c[k]), PetscAbsReal(res.pc[k]))));
  CheckTrue("phi = 0: P^c_xy, eta_c and p_c are exactly 0 at every sample", cmax == 0);
  CheckTrue("phi = 0: eta = eta_k in the window (same value)", res.eta_win == res.eta_k_win && res.eta_win > 0);
  PetscCall(ImmixDSMCMultiShearResultDestroy(&res));
  PetscFunctionReturn(0);
}

/* elastic phi = 0.25, physical protocol a* = 0.3: eta, eta_c against Enskog */
static PetscErrorCode Elastic(void)
{
  ImmixMixture              mix;
  ImmixDSMCMultiParams      par;
  ImmixDSMCMultiShear       sh = {0.3, IMMIX_USF_PHYSICAL, 0.025, 5, {1.5, 5}};
  ImmixDSMCMultiShearResult res;
  ImmixEnskogCoefficients   e;
  char                      name[240];

  PetscFunctionBegin;
  PetscCall(Mix(1, (PetscReal[]){1}, (PetscReal[]){1}, (PetscReal[]){1}, (PetscReal[]){1}, 0.25, &mix));
  PetscCall(ImmixEnskogTransport(&mix, &e));
  PetscCall(Params(8000, 8, 0.5, 0.5, 20261222, &par));
  PetscCall(ImmixDSMCMultiShearRun(&mix, &par, &sh, &res));
  PetscCall(PetscSNPrintf(name, sizeof name, "elastic phi = 0.25, a* = %.3f, N = 8000, 8 replicas: eta %.4f +- %.4f vs Enskog %.4f within 4 sigma", (double)res.astar_win, (double)res.eta_win, (double)res.eta_win_err, (double)e.eta));
  CheckTrue(name, PetscAbsReal(res.eta_win - e.eta) <= 4 * res.eta_win_err);
  PetscCall(PetscSNPrintf(name, sizeof name, "collisional part eta_c %.4f +- %.4f vs Enskog %.4f within 4 sigma", (double)res.eta_c_win, (double)res.eta_c_win_err, (double)e.eta_col));
  CheckTrue(name, PetscAbsReal(res.eta_c_win - e.eta_col) <= 4 * res.eta_c_win_err);
  PetscCall(PetscSNPrintf(name, sizeof name, "kinetic part eta_k %.4f +- %.4f vs Enskog %.4f within 4 sigma", (double)res.eta_k_win, (double)res.eta_k_win_err, (double)e.eta_kin));
  CheckTrue(name, PetscAbsReal(res.eta_k_win - e.eta_kin) <= 4 * res.eta_k_win_err);
  PetscCall(ImmixDSMCMultiShearResultDestroy(&res));
  PetscFunctionReturn(0);
}

int main(int argc, char **argv)
{
  PetscCall(PetscInitialize(&argc, &argv, NULL, NULL));
  PetscCall(ImmixContextCreate(PETSC_COMM_SELF, &ctx));
  PetscCall(Bookkeeping());
  PetscCall(EnergyBalance());
  PetscCall(Dilute());
  PetscCall(Elastic());
  PetscCall(ImmixContextDestroy(&ctx));
  {
    int rc = CheckSummary("test_dsmc_usf_hs");
    PetscCall(PetscFinalize());
    return rc;
  }
}
