/*
   The inelastic hard-sphere kernel of the s-species DSMC (src/dsmc/multi.c,
   docs/dsmc_hard_spheres.md).  Statistical checks use independent replicas (seeds printed,
   error bars = standard errors over replicas, "sigma" below):
     1. every collision: momentum conserved and the energy loss formula (HSD.6) to rounding,
        the majorant never exceeded and every speed within its bound (d = 2, 3, 4, both samplers);
     2. elastic equilibrium: a2_k = 0, T_k/T = 1 and the collision rate equal to the exact
        elastic rate (HSD.5) within 3 sigma (single gas d = 3, both samplers; binary with
        mass ratio 3 and size ratio 2 in d = 2 and d = 3);
     3. single gas IHS: zeta* and a2 against van Noije-Ernst (first Sonine) within 3 sigma
        plus the measured deviation of that approximation (docs, table HS-1);
     2b. the acceptance rate of the majorant against <|g|>/G for Maxwellians at the measured
        temperatures, G the expected sum of the largest speeds (elastic, single gas and binaries);
     4. binary IHS (seed fig. 1 system, d = 3, x1 = 0.5, mu = 4, alpha = 0.8, equal sizes):
        T_1/T_2 and zeta* against the Maxwellian approximation within 3 sigma plus its measured
        deviation;
     5. elastic self-diffusion from the MSD against the Maxwellian (first Chapman-Enskog)
        value times the measured ratio (docs).
*/
#include <immix/dsmc_multi.h>
#include "dsmc_hs_theory.h"
#include <gsl/gsl_integration.h>
#include <gsl/gsl_sf_gamma.h>
#include "check.h"

static PetscErrorCode Params(ImmixDSMCMultiParams *par, PetscInt N, PetscInt R, PetscReal teq, PetscReal tsam, unsigned long seed)
{
  PetscFunctionBegin;
  PetscCall(ImmixDSMCMultiParamsSetDefaults(par));
  par->kernel     = IMMIX_DSMC_KERNEL_HARD_SPHERES;
  par->N          = N;
  par->replicas   = R;
  par->tau_equil  = teq;
  par->tau_sample = tsam;
  par->seed       = seed;
  PetscFunctionReturn(0);
}

static void Counters(const char *label, const ImmixDSMCMultiStats *st)
{
  char name[256];
  snprintf(name, sizeof(name), "%s: majorant never exceeded (%.0f candidates, %.0f accepted = %.3f, %.0f bound raises)", label, st->candidates, st->accepted, st->accepted / st->candidates, st->majorant_raised);
  CheckTrue(name, st->exceeded == 0 && st->accepted > 0);
}

/* 1. per-collision conservation */
static PetscErrorCode Conservation(PetscInt d, ImmixDSMCHSSigma sampler)
{
  ImmixMixture         mix;
  ImmixDSMCMultiParams par;
  ImmixDSMCMultiStats  st;
  const PetscReal      m[3] = {1, 3, 0.5}, x[3] = {0.3, 0.3, 0.4}, a[6] = {0.7, 0.9, 0.5, 0.8, 0.6, 1.0}, sig[3] = {2, 1, 0.7};
  char                 label[128], name[256];

  PetscFunctionBegin;
  PetscCall(ImmixMixtureSetSpecies(&mix, d, 3, m, x, a));
  PetscCall(ImmixMixtureSetDiameters(&mix, sig));
  PetscCall(Params(&par, 3000, 2, 0, 3, 101));
  par.hs_sigma = sampler;
  par.check    = PETSC_TRUE;
  PetscCall(ImmixDSMCMultiRun(&mix, &par, &st));
  snprintf(label, sizeof(label), "conservation d = %d, %s sigma, ternary", (int)d, sampler == IMMIX_DSMC_HS_SIGMA_WEIGHTED ? "weighted" : "uniform");
  snprintf(name, sizeof(name), "%s: max |Delta P|/(m_i |v_p| + m_j |v_q|) over %.0f collisions", label, st.accepted);
  CheckClose(name, st.check_momentum, 0, 0, 1e-14);
  snprintf(name, sizeof(name), "%s: max |Delta E + (M/2)(1-alpha^2)(g.sigma)^2|/E_pair", label);
  CheckClose(name, st.check_energy, 0, 0, 1e-14);
  snprintf(name, sizeof(name), "%s: speeds within their bounds at every rescaling", label);
  CheckClose(name, st.check_bound, 0, 0, 0);
  Counters(label, &st);
  PetscFunctionReturn(0);
}

/* 2. elastic equilibrium */
static PetscErrorCode Elastic(const char *label, PetscInt d, PetscInt s, const PetscReal m[], const PetscReal x[], const PetscReal sig[], ImmixDSMCHSSigma sampler, unsigned long seed)
{
  ImmixMixture         mix, real;
  ImmixDSMCMultiParams par;
  ImmixDSMCMultiStats  st;
  PetscReal            a[IMMIX_MAXS * (IMMIX_MAXS + 1) / 2], rate;
  char                 name[256];

  PetscFunctionBegin;
  for (PetscInt k = 0; k < s * (s + 1) / 2; k++) a[k] = 1;
  PetscCall(ImmixMixtureSetSpecies(&mix, d, s, m, x, a));
  PetscCall(ImmixMixtureSetDiameters(&mix, sig));
  PetscCall(Params(&par, 10000, 8, 2, 20, seed));
  par.hs_sigma = sampler;
  PetscCall(ImmixDSMCMultiRun(&mix, &par, &st));
  PetscCall(ImmixDSMCMultiRealisedMixture(&mix, par.N, &real));
  rate = HSTheoryElasticRate(&real);
  snprintf(name, sizeof(name), "%s (seeds %lu + r, 8 replicas): collision rate %.6f +- %.6f vs exact elastic (HSD.5) (3 sigma)", label, seed, (double)st.rate, (double)st.rate_err);
  CheckClose(name, st.rate, rate, 0, 3 * st.rate_err);
  for (PetscInt k = 0; k < s; k++) {
    snprintf(name, sizeof(name), "%s: a2_%d = %.5f +- %.5f vs 0 (3 sigma)", label, (int)k + 1, (double)st.a2[k], (double)st.a2_err[k]);
    CheckClose(name, st.a2[k], 0, 0, 3 * st.a2_err[k]);
    snprintf(name, sizeof(name), "%s: T_%d/T = %.5f +- %.5f vs 1 (3 sigma)", label, (int)k + 1, (double)st.T[k], (double)st.T_err[k]);
    CheckClose(name, st.T[k], 1, 0, 3 * st.T_err[k]);
  }
  snprintf(name, sizeof(name), "%s: lambda = %.3g (energy conserved)", label, (double)st.lambda);
  CheckClose(name, st.lambda, 0, 0, 1e-12);
  Counters(label, &st);
  PetscCall(PetscPrintf(PETSC_COMM_SELF, "%s: %.3g accepted collisions/s\n", label, (double)st.collisions_per_second));
  PetscFunctionReturn(0);
}

/* 2b. acceptance rate of the majorant (HSD.2/HSD.3, weighted sampler): a candidate of class
   c = (i, j) is accepted with probability |g|/G_c, G_c = vmax_i + vmax_j the sum of the exact
   largest speeds of the two species at the last rescaling (raised between rescalings only when
   a collision produces a faster particle).  Candidates of class c arrive at a rate
   proportional to P_c sigma_c^(d-1) G_c, so over a run
     accepted/candidates = sum_c P_c s_c <|g|>_c / sum_c P_c s_c E[G_c],
   P_c = N_i N_j (i != j), N_i^2/2 (i = j), s_c = sigma_ij^(d-1).  In elastic equilibrium the
   velocities are Maxwellian at the measured T_k: <|g|>_c = sqrt(2 (T_i/m_i + T_j/m_j))
   Gamma((d+1)/2)/Gamma(d/2), and vmax_k is the largest of N_k speeds |v| = sqrt(T_k/m_k) u,
   u ~ chi_d: E[vmax_k] = sqrt(T_k/m_k) int_0^inf (1 - P(d/2, u^2/2)^N_k) du (GSL quadrature).
   Rescaling every 0.02 tau keeps the raises between rescalings rare (printed); measured
   deviations 0.03% (single gas), 0.6% (binary d = 3), 0.3% (binary d = 2): bound 1%.  A weakened majorant
   (G smaller than vmax_i + vmax_j, e.g. sqrt(vmax_i^2 + vmax_j^2) or 0.9 (vmax_i + vmax_j)),
   which no physical observable resolves, raises the acceptance by 11% or more. */
typedef struct {
  double d, N;
} MaxCtx;
static double MaxIntegrand(double u, void *ctx)
{
  const MaxCtx *c = (const MaxCtx *)ctx;
  const double  Q = gsl_sf_gamma_inc_Q(0.5 * c->d, 0.5 * u * u);
  return 1 - exp(c->N * log1p(-Q));
}
static double ExpectedMaxChi(PetscInt d, PetscInt N)
{
  MaxCtx                     c = {(double)d, (double)N};
  gsl_function               F = {MaxIntegrand, &c};
  gsl_integration_workspace *w = gsl_integration_workspace_alloc(1000);
  double                     r, e;
  gsl_integration_qag(&F, 0, 14, 0, 1e-10, 1000, GSL_INTEG_GAUSS41, w, &r, &e);
  gsl_integration_workspace_free(w);
  return r;
}

static PetscErrorCode Acceptance(const char *label, PetscInt d, PetscInt s, const PetscReal m[], const PetscReal x[], const PetscReal sig[], unsigned long seed)
{
  ImmixMixture         mix, real;
  ImmixDSMCMultiParams par;
  ImmixDSMCMultiStats  st;
  PetscReal            a[IMMIX_MAXS * (IMMIX_MAXS + 1) / 2];
  PetscInt             Nk[IMMIX_MAXS];
  double               num = 0, den = 0, vmax[IMMIX_MAXS], acc, pred, sd;
  const double         cg = tgamma(0.5 * (d + 1)) / tgamma(0.5 * d);
  char                 name[400];

  PetscFunctionBegin;
  for (PetscInt k = 0; k < s * (s + 1) / 2; k++) a[k] = 1;
  PetscCall(ImmixMixtureSetSpecies(&mix, d, s, m, x, a));
  PetscCall(ImmixMixtureSetDiameters(&mix, sig));
  PetscCall(Params(&par, 10000, 4, 0.5, 4, seed));
  par.sample_dt = 0.02;
  PetscCall(ImmixDSMCMultiRun(&mix, &par, &st));
  PetscCall(ImmixDSMCMultiRealisedMixture(&mix, par.N, &real));
  PetscCall(ImmixDSMCMultiSpeciesCounts(&mix, par.N, Nk));
  for (PetscInt k = 0; k < s; k++) vmax[k] = PetscSqrtReal(st.T[k] / real.m[k]) * ExpectedMaxChi(d, Nk[k]);
  for (PetscInt i = 0; i < s; i++)
    for (PetscInt j = i; j < s; j++) {
      const double P = i == j ? 0.5 * Nk[i] * Nk[i] : (double)Nk[i] * Nk[j], sc = PetscPowRealInt(real.sigmaij[i][j], d - 1);
      num += P * sc * PetscSqrtReal(2 * (st.T[i] / real.m[i] + st.T[j] / real.m[j])) * cg;
      den += P * sc * (vmax[i] + vmax[j]);
    }
  acc  = st.accepted / st.candidates;
  pred = num / den;
  sd   = PetscSqrtReal(acc * (1 - acc) / st.candidates);
  snprintf(name, sizeof(name), "%s (seeds %lu + r, 4 replicas, rescaling every 0.02 tau): acceptance %.5f vs <|g|>/G of Maxwellians at the measured T_k with G = E[vmax_i + vmax_j] %.5f (%.0f candidates, %.0f raises; bound 1%%)", label, seed, acc, pred, st.candidates, st.majorant_raised);
  CheckClose(name, acc, pred, 0.01, 3 * sd);
  PetscFunctionReturn(0);
}

/* 3. single gas IHS against van Noije-Ernst; dev_* = measured deviation of that approximation */
static PetscErrorCode SingleGas(PetscInt d, PetscReal alpha, PetscReal dev_zeta, PetscReal dev_a2, unsigned long seed)
{
  ImmixMixture         mix;
  ImmixDSMCMultiParams par;
  ImmixDSMCMultiStats  st;
  const PetscReal      m[1] = {1}, x[1] = {1};
  char                 name[256];

  PetscFunctionBegin;
  PetscCall(ImmixMixtureSetSpecies(&mix, d, 1, m, x, &alpha));
  PetscCall(Params(&par, 10000, 8, 10, 40, seed));
  PetscCall(ImmixDSMCMultiRun(&mix, &par, &st));
  snprintf(name, sizeof(name), "single gas d = %d alpha = %g (seeds %lu + r): zeta* %.6f +- %.6f vs van Noije-Ernst (3 sigma + %.1e)", (int)d, (double)alpha, seed, (double)-st.lambda, (double)st.lambda_err, (double)dev_zeta);
  CheckClose(name, -st.lambda, HSTheoryZetaVNE(d, alpha), 0, 3 * st.lambda_err + dev_zeta);
  snprintf(name, sizeof(name), "single gas d = %d alpha = %g: a2 %.5f +- %.5f vs van Noije-Ernst (3 sigma + %.1e)", (int)d, (double)alpha, (double)st.a2[0], (double)st.a2_err[0], (double)dev_a2);
  CheckClose(name, st.a2[0], HSTheoryA2vNE(d, alpha), 0, 3 * st.a2_err[0] + dev_a2);
  Counters("single gas", &st);
  PetscFunctionReturn(0);
}

/* 3b. the two direction samplers (HSD.2 uniform + acceptance, HSD.3 weighted) on an inelastic gas:
   the same zeta* and a2 within 3 combined sigma (the elastic tests cannot tell sigma distributions apart) */
static PetscErrorCode Samplers(PetscInt d, PetscReal alpha, unsigned long seed)
{
  ImmixMixture         mix;
  ImmixDSMCMultiParams par;
  ImmixDSMCMultiStats  w, u;
  const PetscReal      m[1] = {1}, x[1] = {1};
  char                 name[256];

  PetscFunctionBegin;
  PetscCall(ImmixMixtureSetSpecies(&mix, d, 1, m, x, &alpha));
  PetscCall(Params(&par, 5000, 8, 5, 30, seed));
  PetscCall(ImmixDSMCMultiRun(&mix, &par, &w));
  par.hs_sigma = IMMIX_DSMC_HS_SIGMA_UNIFORM;
  par.seed     = seed + 50;
  PetscCall(ImmixDSMCMultiRun(&mix, &par, &u));
  snprintf(name, sizeof(name), "samplers d = %d alpha = %g (seeds %lu + r, %lu + r): zeta* weighted %.5f +- %.5f vs uniform %.5f +- %.5f (3 sigma)", (int)d, (double)alpha, seed, seed + 50, (double)-w.lambda, (double)w.lambda_err, (double)-u.lambda, (double)u.lambda_err);
  CheckClose(name, w.lambda, u.lambda, 0, 3 * PetscSqrtReal(PetscSqr(w.lambda_err) + PetscSqr(u.lambda_err)));
  snprintf(name, sizeof(name), "samplers d = %d alpha = %g: a2 weighted %.5f +- %.5f vs uniform %.5f +- %.5f (3 sigma)", (int)d, (double)alpha, (double)w.a2[0], (double)w.a2_err[0], (double)u.a2[0], (double)u.a2_err[0]);
  CheckClose(name, w.a2[0], u.a2[0], 0, 3 * PetscSqrtReal(PetscSqr(w.a2_err[0]) + PetscSqr(u.a2_err[0])));
  PetscFunctionReturn(0);
}

/* 4. binary IHS temperature ratio against the Maxwellian approximation */
static PetscErrorCode Binary(PetscReal mu, PetscReal alpha, PetscReal dev_gamma, PetscReal dev_zeta, unsigned long seed)
{
  ImmixMixture         mix, real;
  ImmixDSMCMultiParams par;
  ImmixDSMCMultiStats  st;
  PetscReal            T[IMMIX_MAXS], zeta = 0, gam, gam_err;
  char                 name[256];

  PetscFunctionBegin;
  PetscCall(ImmixMixtureSetValues(&mix, 3, mu, 0.5, alpha, alpha, alpha));
  PetscCall(Params(&par, 10000, 8, 10, 40, seed));
  PetscCall(ImmixDSMCMultiRun(&mix, &par, &st));
  PetscCall(ImmixDSMCMultiRealisedMixture(&mix, par.N, &real));
  PetscCall(HSTheoryMaxwellianHCS(&real, T, &zeta));
  gam     = st.T[0] / st.T[1];
  gam_err = st.T_err[0] / (real.x[1] * st.T[1] * st.T[1]); /* x1 T1 + x2 T2 = 1 in every sample: gamma is a function of T1 */
  snprintf(name, sizeof(name), "binary d = 3 x1 = 0.5 mu = %g alpha = %g (seeds %lu + r): T1/T2 %.5f +- %.5f vs Maxwellian approximation (3 sigma + %.1e)", (double)mu, (double)alpha, seed, (double)gam, (double)gam_err, (double)dev_gamma);
  CheckClose(name, gam, T[0] / T[1], 0, 3 * gam_err + dev_gamma);
  snprintf(name, sizeof(name), "binary mu = %g alpha = %g: zeta* %.5f +- %.5f vs Maxwellian approximation %.5f (3 sigma + %.1e)", (double)mu, (double)alpha, (double)-st.lambda, (double)st.lambda_err, (double)zeta, (double)dev_zeta);
  CheckClose(name, -st.lambda, zeta, 0, 3 * st.lambda_err + dev_zeta);
  Counters("binary", &st);
  PetscFunctionReturn(0);
}

/* 5. elastic self-diffusion (MSD) against the Maxwellian (first Chapman-Enskog) value x ratio */
static PetscErrorCode Diffusion(PetscReal ratio, PetscReal dev, unsigned long seed)
{
  ImmixMixture         mix;
  ImmixDSMCMultiParams par;
  ImmixDSMCMultiStats  st;
  const PetscReal      m[1] = {1}, x[1] = {1}, a[1] = {1}, T[1] = {1};
  PetscReal            D[1];
  char                 name[256];

  PetscFunctionBegin;
  PetscCall(ImmixMixtureSetSpecies(&mix, 3, 1, m, x, a));
  PetscCall(Params(&par, 10000, 8, 2, 40, seed));
  par.msd_window = 8; /* >= 14 correlation times 1/nu_D = 0.3 (docs HSD.8) */
  par.sample_dt  = 0.25;
  PetscCall(ImmixDSMCMultiRun(&mix, &par, &st));
  PetscCall(HSTheorySelfDiffusion(&mix, T, 0, D));
  snprintf(name, sizeof(name), "elastic d = 3 self-diffusion (seeds %lu + r): D %.5f +- %.5f vs %.4f x first Chapman-Enskog %.5f (3 sigma + %.1e)", seed, (double)st.D[0], (double)st.D_err[0], (double)ratio, (double)D[0], (double)dev);
  CheckClose(name, st.D[0], ratio * D[0], 0, 3 * st.D_err[0] + dev);
  PetscFunctionReturn(0);
}

int main(int argc, char **argv)
{
  PetscFunctionBeginUser;
  PetscCall(PetscInitialize(&argc, &argv, NULL, NULL));
  for (PetscInt d = 2; d <= 4; d++) PetscCall(Conservation(d, IMMIX_DSMC_HS_SIGMA_WEIGHTED));
  PetscCall(Conservation(3, IMMIX_DSMC_HS_SIGMA_UNIFORM));
  PetscCall(Conservation(2, IMMIX_DSMC_HS_SIGMA_UNIFORM));
  {
    const PetscReal m[2] = {1, 1}, x[2] = {1, 0}, sig[2] = {1, 1};
    PetscCall(Elastic("elastic single gas d = 3, weighted sigma", 3, 1, m, x, sig, IMMIX_DSMC_HS_SIGMA_WEIGHTED, 2001));
    PetscCall(Elastic("elastic single gas d = 3, uniform sigma", 3, 1, m, x, sig, IMMIX_DSMC_HS_SIGMA_UNIFORM, 2011));
    PetscCall(Acceptance("acceptance elastic single gas d = 3", 3, 1, m, x, sig, 2061));
  }
  {
    const PetscReal m[2] = {3, 1}, x[2] = {0.3, 0.7}, sig[2] = {2, 1};
    PetscCall(Elastic("elastic binary d = 3, m1/m2 = 3, sigma1/sigma2 = 2", 3, 2, m, x, sig, IMMIX_DSMC_HS_SIGMA_WEIGHTED, 2021));
    PetscCall(Elastic("elastic binary d = 2, m1/m2 = 3, sigma1/sigma2 = 2", 2, 2, m, x, sig, IMMIX_DSMC_HS_SIGMA_WEIGHTED, 2031));
    PetscCall(Acceptance("acceptance elastic binary d = 3, m1/m2 = 3, sigma1/sigma2 = 2", 3, 2, m, x, sig, 2041));
    PetscCall(Acceptance("acceptance elastic binary d = 2, m1/m2 = 3, sigma1/sigma2 = 2", 2, 2, m, x, sig, 2051));
  }
  /* deviations of van Noije-Ernst measured in docs table HS-1 (N = 1e4, 8 replicas, tau 10 + 80):
     |theory - DSMC| + 3 sigma of that run */
  PetscCall(SingleGas(3, 0.8, 0.00022 + 3 * 0.00021, 0.00186 + 3 * 0.00014, 3001));
  PetscCall(SingleGas(2, 0.8, 0.00047 + 3 * 0.00031, 0.00469 + 3 * 0.00047, 3011));
  PetscCall(Samplers(3, 0.6, 3101));
  PetscCall(Samplers(2, 0.6, 3111));
  /* Maxwellian approximation minus DSMC for this system, docs table HS-2: gamma 0.01086, sigma
     0.00133; zeta* 0.00000, sigma 0.00026 */
  PetscCall(Binary(4, 0.8, 0.01086 + 3 * 0.00133, 0.00000 + 3 * 0.00026, 4001));
  /* 1.01896: the converged Chapman-Enskog self-diffusion of elastic hard spheres over its first
     approximation (Pekeris & Alterman 1957, as quoted in the literature; docs HSD.9) */
  PetscCall(Diffusion(1.01896, 0, 5001));
  PetscCall(PetscFinalize());
  return CheckSummary("test_dsmc_hs");
}
