/*
   Spatially resolved DSMC (include/immix/dsmc_spatial.h, docs/dsmc_spatial.md):
   conservation per collision step and per streaming step, the collision rate of SD.2, the
   homogeneous cooling exponent at 1 and at 40 particles per cell (the cell-temperature
   estimator does not bias the local rate), the elastic shear viscosity eta = 5/2 (d = 3)
   and the elastic binary mutual diffusion D0 (seed eq. 5.1) from wave decays extrapolated
   to k -> 0, and the tagged-particle MSD against the self-diffusion coefficient.
   Statistical checks: 3 sigma, sigma from independent replicas (seeds printed).
*/
#include <immix/dsmc_spatial.h>
#include <immix/hcs.h>
#include <immix/transport.h>
#include <immix/collision.h>
#include <immix/dsmc_multi.h>
#include <gsl/gsl_fit.h>
#include <gsl/gsl_sf_gamma.h>
#include "check.h"

static PetscErrorCode Mixture(PetscInt d, PetscReal mu, PetscReal x1, PetscReal a11, PetscReal a22, PetscReal a12, ImmixMixture *mix)
{
  PetscFunctionBegin;
  PetscCall(ImmixMixtureSetValues(mix, d, mu, x1, a11, a22, a12));
  PetscFunctionReturn(0);
}

/* per collision step and per streaming step: mass, momentum exactly (rounding), energy
   conserved up to the bookkept dissipation (elastic: conserved) */
static PetscErrorCode Conservation(const ImmixMixture *mix, const char *name)
{
  ImmixDSMCSpatialParams par;
  ImmixDSMCSpatialGas    g;
  PetscReal              M0, P0[IMMIX_MAXD], E0, L0, M1, P1[IMMIX_MAXD], E1, L1, nc, dP = 0, scale;
  char                   nm[128];

  PetscFunctionBegin;
  PetscCall(ImmixDSMCSpatialParamsSetDefaults(&par));
  par.N      = 4000;
  par.ncells = 40;
  par.L      = 10;
  PetscCall(ImmixDSMCSpatialGasCreate(mix, &par, 7, &g));
  PetscCall(ImmixDSMCSpatialGasTotals(g, &M0, P0, &E0, &L0));
  PetscCall(ImmixDSMCSpatialGasCollide(g, 1.0, &nc)); /* one step of h = 1: about N/2 pairs */
  PetscCall(ImmixDSMCSpatialGasTotals(g, &M1, P1, &E1, &L1));
  scale = sqrt(M0 * 2 * E0);
  for (PetscInt l = 0; l < mix->d; l++) dP = PetscMax(dP, PetscAbsReal(P1[l] - P0[l]));
  PetscCall(PetscSNPrintf(nm, sizeof(nm), "%s: collisions of one step (%.0f pairs): momentum change / sqrt(M 2E)", name, (double)nc));
  CheckClose(nm, dP / scale, 0, 0, 1e-12);
  PetscCall(PetscSNPrintf(nm, sizeof(nm), "%s: collisions: E_after + dissipated = E_before", name));
  CheckClose(nm, E1 + (L1 - L0), E0, 1e-12, 0);
  PetscCall(PetscSNPrintf(nm, sizeof(nm), "%s: collisions: mass", name));
  CheckClose(nm, M1, M0, 1e-12, 0); /* the same particles summed in the new (cell) order */
  PetscCall(PetscSNPrintf(nm, sizeof(nm), "%s: about N/2 pair collisions per unit tau (N_c(N_c-1)/(2 Nbar_c) rule)", name));
  CheckClose(nm, nc / (0.5 * par.N), 1, 0.05, 0);
  if (mix->alpha[0][0] == 1 && mix->alpha[1][1] == 1 && mix->alpha[0][1] == 1) {
    PetscCall(PetscSNPrintf(nm, sizeof(nm), "%s: elastic: kinetic energy conserved by the collisions", name));
    CheckClose(nm, E1, E0, 1e-12, 0);
  }
  PetscCall(ImmixDSMCSpatialGasStream(g, 0.7, -0.1));
  {
    PetscReal M2, P2[IMMIX_MAXD], E2, L2, z, u[IMMIX_MAXD], zmin = 1e300, zmax = -1;
    PetscInt  sp, n1 = 0;
    PetscCall(ImmixDSMCSpatialGasTotals(g, &M2, P2, &E2, &L2));
    dP = 0;
    for (PetscInt l = 0; l < mix->d; l++) dP = PetscMax(dP, PetscAbsReal(P2[l] - P1[l]));
    PetscCall(PetscSNPrintf(nm, sizeof(nm), "%s: streaming: momentum and energy unchanged", name));
    CheckTrue(nm, dP == 0 && E2 == E1 && M2 == M1);
    for (PetscInt p = 0; p < par.N; p++) {
      PetscCall(ImmixDSMCSpatialGasGetParticle(g, p, &z, u, &sp));
      zmin = PetscMin(zmin, z);
      zmax = PetscMax(zmax, z);
      n1 += sp == 0;
    }
    PetscCall(PetscSNPrintf(nm, sizeof(nm), "%s: streaming: positions in [0, L), species counts kept (min %g, max %g)", name, (double)zmin, (double)zmax));
    CheckTrue(nm, zmin >= 0 && zmax < par.L && n1 == (PetscInt)llround(mix->x1 * par.N));
  }
  PetscCall(ImmixDSMCSpatialGasDestroy(&g));
  PetscFunctionReturn(0);
}

/* SD.P1: the fused step (ImmixDSMCSpatialGasStep, the run's) against GasStream, GasCollide,
   GasRescale called in turn (separate passes, the rescaling applied at once), same seed, 30
   steps, with a read of the totals after step 10 (it applies the pending factor early): every
   position, velocity and species, the pairs and lambda equal bit for bit */
static PetscErrorCode FusedStep(const ImmixMixture *mix, ImmixDSMCKernel kernel, const char *name)
{
  ImmixDSMCSpatialParams par;
  ImmixDSMCSpatialGas    a, b;
  PetscReal              la = 0, lb = 0, na = 0, nb = 0, M, P[IMMIX_MAXD], E, L, T;
  const PetscReal        h = kernel == IMMIX_DSMC_KERNEL_HARD_SPHERES ? 0.05 : 0.1;
  PetscInt               ndiff = 0;
  char                   nm[256];

  PetscFunctionBegin;
  PetscCall(ImmixDSMCSpatialParamsSetDefaults(&par));
  par.N      = 3000;
  par.ncells = 30;
  par.L      = 6;
  par.kernel = kernel;
  PetscCall(ImmixDSMCSpatialGasCreate(mix, &par, 11, &a));
  PetscCall(ImmixDSMCSpatialGasCreate(mix, &par, 11, &b));
  for (int t = 0; t < 30; t++) {
    PetscReal nc;
    PetscCall(ImmixDSMCSpatialGasStep(a, h, &la, &na));
    if (t == 10) PetscCall(ImmixDSMCSpatialGasTotals(a, &M, P, &E, &L));
    PetscCall(ImmixDSMCSpatialGasStream(b, h, lb));
    PetscCall(ImmixDSMCSpatialGasCollide(b, h, &nc));
    PetscCall(ImmixDSMCSpatialGasRescale(b, &T));
    lb = log(T) / h;
    nb += nc;
  }
  for (PetscInt p = 0; p < par.N; p++) {
    PetscReal za, zb, ua[IMMIX_MAXD], ub[IMMIX_MAXD];
    PetscInt  sa, sb;
    PetscCall(ImmixDSMCSpatialGasGetParticle(a, p, &za, ua, &sa));
    PetscCall(ImmixDSMCSpatialGasGetParticle(b, p, &zb, ub, &sb));
    ndiff += za != zb || sa != sb;
    for (PetscInt l = 0; l < mix->d; l++) ndiff += ua[l] != ub[l];
  }
  PetscCall(PetscSNPrintf(nm, sizeof(nm), "%s: fused step = stream, collide, rescale in turn, bit for bit (30 steps, %.0f pairs, lambda %.6g; %d differing values)", name, (double)na, (double)la, (int)ndiff));
  CheckTrue(nm, ndiff == 0 && na == nb && la == lb && na > 0);
  PetscCall(ImmixDSMCSpatialGasDestroy(&a));
  PetscCall(ImmixDSMCSpatialGasDestroy(&b));
  PetscFunctionReturn(0);
}

/* SD.10 the cooling exponent of a single inelastic gas.  With the total momentum removed
   (sum of the N velocities zero), <(v_i - v_j)^2> = 2 <v^2> N/(N - 1) for a pair i != j, so
   the N-particle exponent is lambda_N = -(1 - alpha^2)/(2d) N/(N - 1).  Local rate: the
   energy a cell loses per tau is ∝ N_c (N_c - 1) sqrt(theta_est) theta_true; with this step's
   estimate theta_est = theta_true = chi^2_{d(N_c - 1)}/(d (N_c - 1)) the mean of theta^(3/2) is
   1 + 3/(4 d (N_c - 1)) (second order in the fluctuation), a bias of +0.64% at 40 particles
   per cell in d = 3 that the test predicts; the smoothed estimate (theta_tau = 1) decorrelates
   the rate from the cell's instantaneous content and must show no bias */
static PetscErrorCode Cooling(PetscInt ncells, PetscReal theta_tau, PetscReal bias)
{
  ImmixMixture           mix;
  ImmixDSMCSpatialParams par;
  ImmixDSMCSpatialData   dat;
  const PetscReal        alpha = 0.7;
  PetscReal              want;
  char                   nm[256];

  PetscFunctionBegin;
  PetscCall(Mixture(3, 1, 0.5, alpha, alpha, alpha, &mix));
  PetscCall(ImmixDSMCSpatialParamsSetDefaults(&par));
  par.N         = 8000;
  par.ncells    = ncells;
  par.L         = 10;
  par.replicas  = 6;
  par.tau_equil = 5;
  par.tau_run   = 40;
  par.wave      = IMMIX_DSMCS_NONE;
  par.theta_tau = theta_tau;
  par.seed      = 2026;
  want          = -(1 - alpha * alpha) / (2 * 3) * par.N / (par.N - 1.0) * (1 + bias);
  PetscCall(ImmixDSMCSpatialRun(PETSC_COMM_SELF, &mix, &par, &dat));
  PetscCall(PetscSNPrintf(nm, sizeof(nm), "single gas d = 3 alpha = 0.7, N = 8000, %" PetscInt_FMT " cells (%g per cell), theta_tau %g, 6 replicas seeds 2026+r: lambda = %.6f +- %.6f vs lambda_N (1 + %.5f), 3 sigma", ncells, (double)par.N / ncells, (double)theta_tau, (double)dat.lambda_mean, (double)dat.lambda_err, (double)bias));
  CheckClose(nm, dat.lambda_mean, want, 0, 3 * dat.lambda_err);
  PetscCall(ImmixDSMCSpatialDataFree(&dat));
  PetscFunctionReturn(0);
}

/* coefficient from rates (scaled frame): shear eta = -(s + lambda/2) rho/((mbar/2) k^2),
   concentration D = -s/((mbar/2) k^2); value(k) = value(0) + c k^2 by weighted least squares */
static PetscErrorCode WaveCheck(const char *name, const ImmixMixture *mix, ImmixDSMCSpatialParams *par, PetscReal want)
{
  ImmixDSMCSpatialData dat;
  ImmixMixture         real;
  double               x[IMMIX_DSMCS_MAXMODES], y[IMMIX_DSMCS_MAXMODES], w[IMMIX_DSMCS_MAXMODES], c0, c1, c00, c01, c11, chi2;
  PetscInt             nf = 0;
  char                 nm[256];

  PetscFunctionBegin;
  PetscCall(ImmixDSMCSpatialRealisedMixture(mix, par->N, &real));
  PetscCall(ImmixDSMCSpatialRun(PETSC_COMM_SELF, &real, par, &dat));
  for (PetscInt n = 0; n < dat.nmodes; n++) {
    PetscReal s, e, t1, g = 0.5 * real.mbar * dat.k[n] * dat.k[n], v, ve;
    PetscBool ok;
    PetscCall(ImmixDSMCSpatialFitRate(&dat, n, 2.0, 1.5, &s, &e, &t1, &ok));
    if (!ok) continue;
    if (par->wave == IMMIX_DSMCS_SHEAR) v = -(s + 0.5 * dat.lambda_mean) * real.rho / g, ve = e * real.rho / g;
    else v = -s / g, ve = e / g;
    printf("  %s: k l = %.4f: rate %.6f +- %.6f (fit to tau %.1f), coefficient %.4f +- %.4f\n", name, (double)dat.k[n], (double)s, (double)e, (double)t1, (double)v, (double)ve);
    x[nf] = dat.k[n] * dat.k[n], y[nf] = v, w[nf] = 1 / (ve * ve), nf++;
  }
  PetscCheck(nf >= 2, PETSC_COMM_SELF, PETSC_ERR_PLIB, "fewer than 2 fitted wave numbers");
  gsl_fit_wlinear(x, 1, w, 1, y, 1, (size_t)nf, &c0, &c1, &c00, &c01, &c11, &chi2);
  PetscCall(PetscSNPrintf(nm, sizeof(nm), "%s (N = %" PetscInt_FMT ", L = %g, %" PetscInt_FMT " cells, %" PetscInt_FMT " replicas, seeds %lu+r): k -> 0 value %.4f +- %.4f (slope in k^2 %.3f), 3 sigma", name, par->N, (double)par->L, par->ncells, par->replicas, par->seed, c0, sqrt(c00), c1));
  CheckClose(nm, c0, want, 0, 3 * sqrt(c00));
  PetscCall(ImmixDSMCSpatialDataFree(&dat));
  PetscFunctionReturn(0);
}

/* ---- the hard-sphere cell kernel (SD.12) ---- */
/* one step of h = 1: momentum exact, energy up to the bookkept dissipation, elastic: conserved */
static PetscErrorCode HSConservation(const ImmixMixture *mix, const char *name, PetscBool elastic)
{
  ImmixDSMCSpatialParams par;
  ImmixDSMCSpatialGas    g;
  PetscReal              M0, P0[IMMIX_MAXD], E0, L0, M1, P1[IMMIX_MAXD], E1, L1, nc, dP = 0;
  char                   nm[256];

  PetscFunctionBegin;
  PetscCall(ImmixDSMCSpatialParamsSetDefaults(&par));
  par.N = 4000, par.ncells = 40, par.L = 10, par.kernel = IMMIX_DSMC_KERNEL_HARD_SPHERES;
  PetscCall(ImmixDSMCSpatialGasCreate(mix, &par, 17, &g));
  PetscCall(ImmixDSMCSpatialGasTotals(g, &M0, P0, &E0, &L0));
  PetscCall(ImmixDSMCSpatialGasCollide(g, 1.0, &nc));
  PetscCall(ImmixDSMCSpatialGasTotals(g, &M1, P1, &E1, &L1));
  for (PetscInt l = 0; l < mix->d; l++) dP = PetscMax(dP, PetscAbsReal(P1[l] - P0[l]));
  PetscCall(PetscSNPrintf(nm, sizeof(nm), "hard spheres, %s: one step (%.0f pair collisions): momentum change / sqrt(M 2E)", name, (double)nc));
  CheckClose(nm, dP / sqrt(M0 * 2 * E0), 0, 0, 1e-12);
  PetscCall(PetscSNPrintf(nm, sizeof(nm), "hard spheres, %s: E_after + dissipated = E_before", name));
  CheckClose(nm, E1 + (L1 - L0), E0, 1e-12, 0);
  if (elastic) {
    PetscCall(PetscSNPrintf(nm, sizeof(nm), "hard spheres, %s: elastic: kinetic energy conserved", name));
    CheckClose(nm, E1, E0, 1e-12, 0);
  }
  PetscCall(ImmixDSMCSpatialGasDestroy(&g));
  PetscFunctionReturn(0);
}

/* elastic single gas at equilibrium: pair collisions per particle per unit tau
   = (1/2) B_d <|g|>/sqrt(2) (HSD.1-HSD.2: n = m = sigma = T = 1, nu_HS = sqrt(2)),
   <|g|> = 2 Gamma((d+1)/2)/Gamma(d/2); times 1 - 1/N (multinomial cell occupations, SD.12) */
static PetscErrorCode HSRate(PetscInt d)
{
  ImmixMixture           mix;
  ImmixDSMCSpatialParams par;
  ImmixDSMCSpatialData   dat;
  PetscReal              want, got, Bd = PetscPowReal(PETSC_PI, 0.5 * (d - 1)) / gsl_sf_gamma(0.5 * (d + 1)), g = 2 * gsl_sf_gamma(0.5 * (d + 1)) / gsl_sf_gamma(0.5 * d), sig;
  char                   nm[256];

  PetscFunctionBegin;
  PetscCall(Mixture(d, 1, 0.5, 1, 1, 1, &mix));
  PetscCall(ImmixDSMCSpatialParamsSetDefaults(&par));
  par.N = 8000, par.ncells = 80, par.L = 4, par.replicas = 2, par.dt = 0.05, par.tau_equil = 1, par.tau_run = 9, par.sample_dt = 1, par.wave = IMMIX_DSMCS_NONE, par.seed = 31;
  par.kernel = IMMIX_DSMC_KERNEL_HARD_SPHERES;
  PetscCall(ImmixDSMCSpatialRun(PETSC_COMM_SELF, &mix, &par, &dat));
  want = 0.5 * Bd * g / PETSC_SQRT2 * (1 - 1.0 / par.N);
  got  = dat.collisions / (par.replicas * par.N * (par.tau_equil + par.tau_run));
  sig  = got / sqrt(dat.collisions); /* Poisson */
  PetscCall(PetscSNPrintf(nm, sizeof(nm), "hard spheres d = %" PetscInt_FMT " elastic, 100 per cell, 2 replicas seeds 31+r: %.6f pair collisions per particle per tau vs (1/2) B_d <|g|>/sqrt 2 = %.6f, 3 sigma (Poisson %.2g)", d, (double)got, (double)want, (double)sig));
  CheckClose(nm, got, want, 0, 3 * sig);
  PetscCall(ImmixDSMCSpatialDataFree(&dat));
  PetscFunctionReturn(0);
}

/* inelastic hard spheres, one cell per 100 particles, against the homogeneous hard-sphere kernel
   (src/dsmc/multi.c) on the same mixture: the cooling exponents agree within 3 combined sigma */
static PetscErrorCode HSCooling(void)
{
  ImmixMixture           mix;
  ImmixDSMCSpatialParams par;
  ImmixDSMCSpatialData   dat;
  ImmixDSMCMultiParams   mp;
  ImmixDSMCMultiStats    st;
  char                   nm[320];

  PetscFunctionBegin;
  PetscCall(Mixture(3, 1, 0.5, 0.8, 0.8, 0.8, &mix));
  PetscCall(ImmixDSMCSpatialParamsSetDefaults(&par));
  par.N = 10000, par.ncells = 100, par.L = 2.5, par.replicas = 4, par.dt = 0.02, par.tau_equil = 2, par.tau_run = 8, par.sample_dt = 0.5, par.wave = IMMIX_DSMCS_NONE, par.seed = 41;
  par.kernel = IMMIX_DSMC_KERNEL_HARD_SPHERES;
  PetscCall(ImmixDSMCSpatialRun(PETSC_COMM_SELF, &mix, &par, &dat));
  PetscCall(ImmixDSMCMultiParamsSetDefaults(&mp));
  mp.N = 10000, mp.replicas = 4, mp.tau_equil = 2, mp.tau_sample = 8, mp.seed = 41, mp.kernel = IMMIX_DSMC_KERNEL_HARD_SPHERES;
  PetscCall(ImmixDSMCMultiRun(&mix, &mp, &st));
  PetscCall(PetscSNPrintf(nm, sizeof(nm), "hard spheres d = 3 alpha = 0.8 (box 2.5 l < L_c = 3.0 l, 100 per cell, h = 0.02, 4 replicas seeds 41+r): lambda = %.5f +- %.5f vs the homogeneous kernel %.5f +- %.5f, 3 combined sigma", (double)dat.lambda_mean, (double)dat.lambda_err, (double)st.lambda, (double)st.lambda_err));
  CheckClose(nm, dat.lambda_mean, st.lambda, 0, 3 * sqrt(dat.lambda_err * dat.lambda_err + st.lambda_err * st.lambda_err));
  PetscCall(ImmixDSMCSpatialDataFree(&dat));
  PetscFunctionReturn(0);
}

/* the elastic hard-sphere viscosity of -collision hard_spheres (Sonine order M) */
static PetscErrorCode HSViscosity(const ImmixMixture *mix, PetscInt M, PetscReal *eta)
{
  ImmixCollision         c;
  ImmixMultiCoefficients coef;

  PetscFunctionBegin;
  PetscCall(ImmixCollisionCreate(PETSC_COMM_SELF, &c));
  PetscCall(ImmixCollisionSetType(c, IMMIX_COLLISION_HARD_SPHERES));
  PetscCall(ImmixCollisionSetSonineOrder(c, M));
  PetscCall(ImmixCollisionTransport(c, mix, &coef));
  *eta = coef.eta;
  PetscCall(ImmixCollisionDestroy(&c));
  PetscFunctionReturn(0);
}

static PetscErrorCode SelfDiffusion(void)
{
  ImmixMixture           mix, real;
  ImmixDSMCSpatialParams par;
  ImmixDSMCSpatialData   dat;
  ImmixHCS               h;
  PetscReal              sl, se, Dself_D0, tc;
  char                   nm[256];

  PetscFunctionBegin;
  /* fig. 3 system, disordered (mu = 2), x1 = 0.2 */
  PetscCall(Mixture(2, 2, 0.2, 0.9, 0.6, 0.9, &mix));
  PetscCall(ImmixDSMCSpatialParamsSetDefaults(&par));
  par.N         = 10000;
  par.ncells    = 50;
  par.L         = 10;
  par.replicas  = 6;
  par.tau_equil = 20;
  par.tau_run   = 60;
  par.wave      = IMMIX_DSMCS_NONE;
  par.seed      = 515;
  PetscCall(ImmixDSMCSpatialRealisedMixture(&mix, par.N, &real));
  PetscCall(ImmixHCSCompute(&real, &h));
  PetscCall(ImmixTransportSelfDiffusion(&real, h.lambda, h.p1_over_x1, &Dself_D0, &tc));
  PetscCall(ImmixDSMCSpatialRun(PETSC_COMM_SELF, &real, &par, &dat));
  PetscCall(ImmixDSMCSpatialMSDSlope(&dat, par.sample_dt, &sl, &se));
  /* <dz^2> = 2 (D/(nu l^2)) tau, nu l^2/D0 = 4/d: D/D0 = 2 slope/d */
  PetscCall(PetscSNPrintf(nm, sizeof(nm), "fig. 3 system mu = 2, x1 = 0.2, N = 1e4, 50 cells, 6 replicas seeds 515+r: MSD D_self/D0 = %.4f +- %.4f vs the self-diffusion formula (docs/dsmc.md), 3 sigma", 2 * sl / 2, 2 * se / 2));
  CheckClose(nm, 2 * sl / 2, Dself_D0, 0, 3 * 2 * se / 2);
  PetscCall(ImmixDSMCSpatialDataFree(&dat));
  PetscFunctionReturn(0);
}

int main(int argc, char **argv)
{
  ImmixMixture mix;

  PetscCall(PetscInitialize(&argc, &argv, NULL, NULL));
  PetscCall(Mixture(3, 3, 0.3, 0.8, 0.7, 0.6, &mix));
  PetscCall(Conservation(&mix, "d = 3 binary mu = 3 inelastic"));
  PetscCall(Mixture(2, 0.5, 0.4, 1, 1, 1, &mix));
  PetscCall(Conservation(&mix, "d = 2 binary mu = 0.5 elastic"));
  {
    PetscReal m[3] = {1, 2, 5}, x[3] = {0.2, 0.3, 0.5}, a[6] = {0.9, 0.8, 0.7, 0.85, 0.75, 0.6};
    PetscCall(ImmixMixtureSetDefaults(&mix));
    PetscCall(ImmixMixtureSetSpecies(&mix, 3, 3, m, x, a));
    PetscCall(Conservation(&mix, "d = 3 ternary inelastic"));
    PetscCall(FusedStep(&mix, IMMIX_DSMC_KERNEL_MAXWELL, "d = 3 ternary inelastic, Maxwell cells"));
  }
  PetscCall(Mixture(2, 2, 0.2, 0.9, 0.6, 0.9, &mix));
  PetscCall(FusedStep(&mix, IMMIX_DSMC_KERNEL_MAXWELL, "d = 2 fig. 3 binary, Maxwell cells"));
  PetscCall(FusedStep(&mix, IMMIX_DSMC_KERNEL_HARD_SPHERES, "d = 2 fig. 3 binary, hard-sphere cells"));
  PetscCall(Mixture(3, 3, 0.3, 0.8, 0.7, 0.6, &mix));
  PetscCall(FusedStep(&mix, IMMIX_DSMC_KERNEL_HARD_SPHERES, "d = 3 binary mu = 3 inelastic, hard-sphere cells"));
  PetscCall(Cooling(1, 0, 0));
  PetscCall(Cooling(200, 1, 0));                      /* 40 per cell, smoothed estimate     */
  PetscCall(Cooling(200, 0, 3.0 / (4 * 3 * 39.0)));   /* 40 per cell, this step's estimate  */
  {
    ImmixDSMCSpatialParams par;
    PetscCall(ImmixDSMCSpatialParamsSetDefaults(&par));
    par.N = 30000, par.ncells = 200, par.L = 50, par.replicas = 8, par.tau_equil = 2, par.tau_run = 60, par.amp = 0.05, par.nmodes = 2, par.seed = 11;
    par.wave = IMMIX_DSMCS_SHEAR;
    PetscCall(Mixture(3, 1, 0.5, 1, 1, 1, &mix));
    PetscCall(WaveCheck("elastic single gas d = 3, shear wave: eta = 5/2", &mix, &par, 2.5));
    par.wave = IMMIX_DSMCS_CONCENTRATION, par.amp = 0.3, par.seed = 12;
    PetscCall(Mixture(2, 2, 0.2, 1, 1, 1, &mix));
    PetscCall(WaveCheck("elastic binary d = 2 mu = 2 x1 = 0.2, concentration wave: D = D0 = d/(2 mbar)", &mix, &par, 2.0 / (2 * mix.mbar)));
  }
  PetscCall(SelfDiffusion());
  PetscCall(Mixture(3, 3, 0.3, 0.8, 0.7, 0.6, &mix));
  {
    PetscReal sg[2] = {1.5, 1};
    PetscCall(ImmixMixtureSetDiameters(&mix, sg));
  }
  PetscCall(HSConservation(&mix, "d = 3 binary mu = 3, sigma1/sigma2 = 1.5, inelastic", PETSC_FALSE));
  PetscCall(Mixture(2, 0.5, 0.4, 1, 1, 1, &mix));
  PetscCall(HSConservation(&mix, "d = 2 binary mu = 0.5 elastic", PETSC_TRUE));
  PetscCall(HSRate(3));
  PetscCall(HSRate(2));
  PetscCall(HSCooling());
  { /* elastic hard-sphere shear wave: cells of 0.05 l = 0.31 mean free paths, h = 0.05 */
    ImmixDSMCSpatialParams par;
    PetscReal              eta1, eta4;
    char                   nm[200];
    PetscCall(Mixture(3, 1, 0.5, 1, 1, 1, &mix));
    PetscCall(HSViscosity(&mix, 1, &eta1));
    PetscCall(HSViscosity(&mix, 4, &eta4));
    printf("  hard spheres d = 3 elastic: eta = %.6f (first Sonine), %.6f (order 4), ratio %.5f\n", (double)eta1, (double)eta4, (double)(eta4 / eta1));
    PetscCall(ImmixDSMCSpatialParamsSetDefaults(&par));
    par.N = 20000, par.ncells = 160, par.L = 8, par.replicas = 6, par.dt = 0.05, par.tau_equil = 1, par.tau_run = 15, par.sample_dt = 0.25, par.amp = 0.1, par.nmodes = 2, par.seed = 51;
    par.wave = IMMIX_DSMCS_SHEAR, par.kernel = IMMIX_DSMC_KERNEL_HARD_SPHERES;
    PetscCall(PetscSNPrintf(nm, sizeof(nm), "hard spheres elastic d = 3, shear wave: eta = %.5f (order 4)", (double)eta4));
    PetscCall(WaveCheck(nm, &mix, &par, eta4));
  }
  PetscCall(PetscFinalize());
  return CheckSummary("test_dsmc_spatial");
}
