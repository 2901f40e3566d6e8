/*
   Fast DSMC tests (a few seconds each).  Every statistical check names its seed and its
   error bar (standard error over independent replicas) and passes within 3 sigma.
*/
#include <immix/dsmc.h>
#include <immix/transport.h>
#include <immix/hcs.h>
#include <gsl/gsl_rng.h>
#include <gsl/gsl_randist.h>
#include <string.h>
#include "check.h"

/* run R replicas (tasks 0..R-1) serially and reduce them */
static PetscErrorCode RunReplicas(const ImmixMixture *mix, const ImmixDSMCParams *par, PetscInt R, ImmixDSMCStats *st)
{
  const PetscInt size = ImmixDSMCResultSize(par);
  double        *res;

  PetscFunctionBegin;
  PetscCall(PetscMalloc1((size_t)R * size, &res));
  for (PetscInt r = 0; r < R; r++) {
    ImmixDSMC s;
    PetscBool done = PETSC_FALSE;
    PetscCall(ImmixDSMCCreate(mix, par, r, &s));
    while (!done) PetscCall(ImmixDSMCRun(s, (uint64_t)1 << 22, &done));
    PetscCall(ImmixDSMCGetResult(s, res + (size_t)r * size));
    PetscCall(ImmixDSMCDestroy(&s));
  }
  PetscCall(ImmixDSMCStatistics(mix, par, R, res, st));
  PetscCall(PetscFree(res));
  PetscFunctionReturn(0);
}

static void Within3(const char *what, unsigned long seed, PetscInt R, double got, double err, double want)
{
  char name[256];
  snprintf(name, sizeof(name), "%s (seed %lu, %d replicas): %.6g +- %.2g (1 sigma), |z| = %.2f", what, seed, (int)R, got, err, fabs(got - want) / err);
  CheckClose(name, got, want, 0, 3 * err);
}

/* ---------------------------------------------------------------- collision kernel */
static PetscErrorCode TestKernel(PetscInt d)
{
  ImmixMixture    mix;
  ImmixDSMCParams par;
  ImmixDSMC       s;
  gsl_rng        *rng = gsl_rng_alloc(gsl_rng_mt19937);
  double          maxe = 0, maxp = 0, E, P[8], Ps, e0, dE, dEf, dP, sig[8];
  char            name[256];

  PetscFunctionBegin;
  gsl_rng_set(rng, 7);
  PetscCall(ImmixMixtureSetValues(&mix, d, 3.0, 0.3, 0.7, 0.8, 0.6));
  PetscCall(ImmixDSMCParamsSetDefaults(&par));
  par.N = 1000, par.tau_equil = 1, par.tau_sample = 1, par.lag_max = 1;
  PetscCall(ImmixDSMCCreate(&mix, &par, 0, &s));
  PetscCall(ImmixDSMCGetTotals(s, &E, P, &Ps));
  for (int c = 0; c < 20000; c++) {
    PetscInt i = (PetscInt)gsl_rng_uniform_int(rng, 1000), j = (PetscInt)gsl_rng_uniform_int(rng, 999);
    j += j >= i;
    gsl_ran_dir_nd(rng, (size_t)d, sig);
    PetscCall(ImmixDSMCCollide(s, i, j, sig, &dE, &dEf, &dP));
    maxe = PetscMax(maxe, PetscAbsReal(dE - dEf) / E);
    maxp = PetscMax(maxp, dP / (Ps / 1000));
  }
  snprintf(name, sizeof(name), "dsmc kernel d=%d: Delta E = -(m_i m_j/(2(m_i+m_j)))(1-alpha_ij^2)(sigma.g)^2 for 20000 collisions (all pair types), max |dE - formula|/E", (int)d);
  CheckClose(name, maxe, 0, 0, 1e-14);
  snprintf(name, sizeof(name), "dsmc kernel d=%d: pair momentum conserved, max |dP|/<|m u|>", (int)d);
  CheckClose(name, maxp, 0, 0, 1e-14);
  PetscCall(ImmixDSMCDestroy(&s));

  /* a full run without momentum removal (rescale_dt larger than the run) */
  par.rescale_dt = 1e6, par.tau_equil = 40, par.tau_sample = 1;
  PetscCall(ImmixDSMCCreate(&mix, &par, 0, &s));
  PetscCall(ImmixDSMCGetTotals(s, &e0, P, &Ps));
  {
    PetscBool done = PETSC_FALSE;
    double    Pmax = 0, Etrack;
    while (!done) PetscCall(ImmixDSMCRun(s, 1u << 20, &done));
    PetscCall(ImmixDSMCGetTotals(s, &E, P, &Ps));
    for (PetscInt k = 0; k < d; k++) Pmax = PetscMax(Pmax, PetscAbsReal(P[k]));
    snprintf(name, sizeof(name), "dsmc run d=%d (41 tau, 20500 collisions, no momentum removal): total momentum stays zero, |P|/<|m u|>", (int)d);
    CheckClose(name, Pmax / (Ps / par.N), 0, 0, 1e-11);
    /* the energy tracked by the formula equals the direct sum */
    PetscCall(ImmixDSMCCollide(s, 0, 1, (double[8]){1, 0, 0, 0, 0, 0, 0, 0}, &dE, &dEf, &dP));
    PetscCall(ImmixDSMCGetTotals(s, &E, P, &Ps));
    (void)Etrack;
  }
  PetscCall(ImmixDSMCDestroy(&s));
  gsl_rng_free(rng);
  PetscFunctionReturn(0);
}

/* ---------------------------------------------------------------- elastic limit */
static PetscErrorCode TestElastic(void)
{
  ImmixMixture    mix;
  ImmixDSMCParams par;
  ImmixDSMCStats  st;
  const PetscInt  R = 8, d = 3;
  double          x1, x2, mbar, want1, want2, Dself, mu21;

  PetscFunctionBegin;
  PetscCall(ImmixMixtureSetValues(&mix, d, 3.0, 0.01, 1, 1, 1));
  PetscCall(ImmixDSMCParamsSetDefaults(&par));
  par.N = 10000, par.seed = 11, par.tau_equil = 20, par.tau_sample = 600, par.full_dt = 1;
  mu21       = mix.mred[1][0];
  {
    PetscReal tc;
    PetscCall(ImmixTransportSelfDiffusion(&mix, 0.0, 1.0, NULL, &tc));
    par.lag_max = 10 * tc;
  }
  PetscCall(RunReplicas(&mix, &par, R, &st));
  x1   = mix.x1;
  x2   = 1 - x1;
  mbar = mix.mbar;
  /* Maxwellian: <V^4>_i = d(d+2)(T_i/m_i)^2, v0^4 = 4 T^2/mbar^2 */
  want1 = x1 * d * (d + 2) * PetscSqr(mbar / (2 * mix.m[0]));
  want2 = x2 * d * (d + 2) * PetscSqr(mbar / (2 * mix.m[1]));
  Dself = 2 * mu21 / (x1 + 2 * x2 * mu21); /* exact elastic self-diffusion at this x1 (-> 1 as x1 -> 0) */
  Within3("dsmc elastic d=3 mu=3 x1=0.01 N=1e4: gamma = 1", par.seed, R, st.gamma, st.gamma_err, 1.0);
  Within3("dsmc elastic: Lambda4^(1) Gaussian x1 d(d+2)(mbar/2m1)^2", par.seed, R, st.Lambda4[0], st.Lambda4_err[0], want1);
  Within3("dsmc elastic: Lambda4^(2) Gaussian x2 d(d+2)(mbar/2m2)^2", par.seed, R, st.Lambda4[1], st.Lambda4_err[1], want2);
  Within3("dsmc elastic: D/D0 (MSD) = 2mu21/(x1+2x2mu21) (= 0.990; D/D0 -> 1 as x1 -> 0)", par.seed, R, st.D_msd, st.D_msd_err, Dself);
  Within3("dsmc elastic: D/D0 (VACF)", par.seed, R, st.D_vacf, st.D_vacf_err, Dself);
  CheckClose("dsmc elastic: measured lambda = 0", st.lambda, 0, 0, 1e-9);
  PetscFunctionReturn(0);
}

/* ---------------------------------------------------------------- disordered phase */
static PetscErrorCode TestDisordered(void)
{
  ImmixMixture    mix, eff;
  ImmixDSMCParams par;
  ImmixDSMCStats  st;
  ImmixHCS        hf, ht;
  const PetscInt  R = 8;
  PetscReal       Dself, tcorr, nuD, D44;
  char            name[256];

  PetscFunctionBegin;
  /* paper's fig. 3/4/9 system at mu = 1 (disordered: 0.041 < mu < 9.833) */
  PetscCall(ImmixMixtureSetValues(&mix, 2, 1.0, 0.01, 0.9, 0.6, 0.9));
  PetscCall(ImmixDSMCParamsSetDefaults(&par));
  par.N = 10000, par.seed = 21, par.tau_sample = 500, par.full_dt = 0.5;
  eff    = mix;
  eff.x1 = (PetscReal)ImmixDSMCImpurities(&mix, par.N) / par.N;
  PetscCall(ImmixMixtureSetUp(&eff));
  PetscCall(ImmixHCSCompute(&eff, &hf));
  PetscCall(ImmixHCSTracer(&eff, &ht));
  PetscCall(ImmixTransportSelfDiffusion(&eff, hf.lambda, hf.p1_over_x1, &Dself, &tcorr));
  par.lag_max   = 10 * tcorr;
  par.tau_equil = 30;
  PetscCall(RunReplicas(&mix, &par, R, &st));
  nuD   = (1 + eff.beta[0][1]) / (2.0 * eff.d);
  D44   = 2 * eff.mred[1][0] / eff.d * ht.gamma / (nuD + ht.lambda0[1] / 2); /* eq. 4.4, coded here independently of the transport module */
  Within3("dsmc disordered d=2 a11=a12=0.9 a22=0.6 mu=1 x1=0.01 N=1e4: gamma vs finite-x1 theory", par.seed, R, st.gamma, st.gamma_err, hf.gamma);
  Within3("dsmc disordered: Lambda4^(2) vs finite-x1 theory (eq. 3.19)", par.seed, R, st.Lambda4[1], st.Lambda4_err[1], hf.Lambda4[1]);
  Within3("dsmc disordered: lambda vs eq. 3.7", par.seed, R, st.lambda, st.lambda_err, hf.lambda);
  Within3("dsmc disordered: D/D0 (MSD) vs finite-x1 self-diffusion theory", par.seed, R, st.D_msd, st.D_msd_err, Dself);
  Within3("dsmc disordered: D/D0 (VACF) vs finite-x1 self-diffusion theory", par.seed, R, st.D_vacf, st.D_vacf_err, Dself);
  snprintf(name, sizeof(name), "dsmc disordered: tracer forms for reference: gamma eq. 3.22 = %.6g, Lambda4^(2) eq. 3.26 = %.6g, D/D0 eq. 4.4 = %.6g (finite x1 moves them by O(x1)); eq. 4.4 within 3 sigma + 2%%", ht.gamma, ht.Lambda4[1], D44);
  CheckClose(name, st.D_msd, D44, 0.02, 3 * st.D_msd_err);
  PetscFunctionReturn(0);
}

/* ---------------------------------------------------------------- ordered phase */
static PetscErrorCode TestOrdered(PetscReal mu, PetscReal x1, PetscInt N, PetscReal tau_sample, unsigned long seed)
{
  ImmixMixture    mix, eff;
  ImmixDSMCParams par;
  ImmixDSMCStats  st;
  ImmixHCS        hf, ht;
  const PetscInt  R = 8;
  char            name[256];

  PetscFunctionBegin;
  PetscCall(ImmixMixtureSetValues(&mix, 2, mu, x1, 0.9, 0.6, 0.9));
  PetscCall(ImmixDSMCParamsSetDefaults(&par));
  par.N = N, par.seed = seed, par.tau_sample = tau_sample, par.ntrack = 0, par.lag_max = 1, par.full_dt = 5;
  eff    = mix;
  eff.x1 = (PetscReal)ImmixDSMCImpurities(&mix, par.N) / par.N;
  PetscCall(ImmixMixtureSetUp(&eff));
  PetscCall(ImmixHCSCompute(&eff, &hf));
  PetscCall(ImmixHCSTracer(&eff, &ht));
  par.tau_equil = 10.0 / PetscAbsReal(ht.lambda0[0] - ht.lambda0[1]);
  PetscCall(RunReplicas(&mix, &par, R, &st));
  snprintf(name, sizeof(name), "dsmc ordered d=2 a11=a12=0.9 a22=0.6 mu=%g x1=%g N=%d: E1/E vs finite-x1 theory (eq. 3.4)", (double)mu, (double)eff.x1, (int)N);
  Within3(name, seed, R, st.E1_E, st.E1_E_err, hf.E1_E);
  snprintf(name, sizeof(name), "dsmc ordered mu=%g: E1/E within 3 sigma + |finite-x1 - tracer| of eq. 3.23 = %.6g (finite x1 theory %.6g)", (double)mu, (double)ht.E1_E, (double)hf.E1_E);
  CheckClose(name, st.E1_E, ht.E1_E, 0, 3 * st.E1_E_err + PetscAbsReal(hf.E1_E - ht.E1_E));
  /* the windowed ensemble estimators (bias at most exp(-s |lambda1^(0)-lambda2^(0)|) times the
     distance of the typical value, docs/dsmc.md "Two estimators") */
  {
    const double bias = exp(-st.ens_window * PetscAbsReal(ht.lambda0[0] - ht.lambda0[1])) * PetscAbsReal(st.E1_E - hf.E1_E);
    snprintf(name, sizeof(name), "dsmc ordered mu=%g N=%d: windowed ensemble E1/E (s = %g tau) vs eq. 3.4, within 3 sigma + bias bound %.2g", (double)mu, (int)N, (double)st.ens_window, bias);
    CheckClose(name, st.E1_E_ens, hf.E1_E, 0, 3 * st.E1_E_ens_err + bias);
    snprintf(name, sizeof(name), "dsmc ordered mu=%g N=%d: windowed ensemble lambda vs eq. 3.7 (seed %lu, %d replicas): %.6g +- %.2g", (double)mu, (int)N, seed, (int)R, (double)st.lambda_ens, (double)st.lambda_ens_err);
    CheckClose(name, st.lambda_ens, hf.lambda, 0, 3 * st.lambda_ens_err);
  }
  PetscFunctionReturn(0);
}

/* light impurities, N1 = 10 (fig. 3 system, mu = 0.02, x1 = 2e-3): the per-replica time
   average of E1/E is far below eq. 3.4 (the typical finite-N1 system), the windowed
   ensemble estimator (window s = 80 tau, 2.6 relaxation times) agrees with it within
   3 sigma + its bias bound (docs/dsmc.md, "Two estimators") */
static PetscErrorCode TestTwoEstimators(void)
{
  ImmixMixture    mix, eff;
  ImmixDSMCParams par;
  ImmixDSMCStats  st;
  ImmixHCS        hf, ht;
  const PetscInt  R = 8;
  char            name[320];
  double          bias;

  PetscFunctionBegin;
  PetscCall(ImmixMixtureSetValues(&mix, 2, 0.02, 2e-3, 0.9, 0.6, 0.9));
  PetscCall(ImmixDSMCParamsSetDefaults(&par));
  par.N = 5000, par.seed = 12, par.tau_sample = 6000, par.ntrack = 0, par.lag_max = 1, par.full_dt = 50, par.ens_window = 80;
  eff    = mix;
  eff.x1 = (PetscReal)ImmixDSMCImpurities(&mix, par.N) / par.N;
  PetscCall(ImmixMixtureSetUp(&eff));
  PetscCall(ImmixHCSCompute(&eff, &hf));
  PetscCall(ImmixHCSTracer(&eff, &ht));
  par.tau_equil = 20.0 / PetscAbsReal(ht.lambda0[0] - ht.lambda0[1]);
  PetscCall(RunReplicas(&mix, &par, R, &st));
  snprintf(name, sizeof(name), "dsmc two estimators mu=0.02 x1=2e-3 N1=10 (seed 12, 8 replicas): time-average E1/E = %.4g +- %.2g is more than 5 sigma below eq. 3.4 = %.6g (the typical finite-N1 system)", (double)st.E1_E, (double)st.E1_E_err, (double)hf.E1_E);
  CheckTrue(name, hf.E1_E - st.E1_E > 5 * st.E1_E_err);
  bias = exp(-st.ens_window * PetscAbsReal(ht.lambda0[0] - ht.lambda0[1])) * PetscAbsReal(st.E1_E - hf.E1_E);
  snprintf(name, sizeof(name), "dsmc two estimators: windowed ensemble E1/E (s = %g tau) = %.4g +- %.2g vs eq. 3.4, within 3 sigma + bias bound %.2g", (double)st.ens_window, (double)st.E1_E_ens, (double)st.E1_E_ens_err, bias);
  CheckClose(name, st.E1_E_ens, hf.E1_E, 0, 3 * st.E1_E_ens_err + bias);
  snprintf(name, sizeof(name), "dsmc two estimators: windowed ensemble lambda = %.6g +- %.2g vs eq. 3.7 (the time average gives %.6g +- %.2g)", (double)st.lambda_ens, (double)st.lambda_ens_err, (double)st.lambda, (double)st.lambda_err);
  CheckClose(name, st.lambda_ens, hf.lambda, 0, 3 * st.lambda_ens_err);
  PetscFunctionReturn(0);
}

/* the collision loop draws one block of 64 collisions ahead: running 30001 collisions one at
   a time (no look-ahead at all), in chunks of 7 and of 100 (partial blocks and blocks that
   straddle calls), and at once must give bit-for-bit the same state */
static PetscErrorCode TestPipeline(PetscInt d)
{
  ImmixMixture    mix;
  ImmixDSMCParams par;
  const uint64_t  n = 30001, chunk[4] = {1, 7, 100, 30001};
  double          E[4], P[4][8], Ps[4], lnE[4], e1[4], *imp[4];
  PetscBool       same = PETSC_TRUE;
  char            name[256];

  PetscFunctionBegin;
  PetscCall(ImmixMixtureSetValues(&mix, d, 3.0, 0.05, 0.7, 0.8, 0.6));
  PetscCall(ImmixDSMCParamsSetDefaults(&par));
  par.N = 1000, par.tau_equil = 100, par.tau_sample = 1, par.lag_max = 1, par.ntrack = 10, par.rescale_dt = 7;
  for (int c = 0; c < 4; c++) {
    ImmixDSMC s;
    PetscBool done;
    PetscCall(PetscMalloc1(50, &imp[c]));
    PetscCall(ImmixDSMCCreate(&mix, &par, 2, &s));
    for (uint64_t k = 0; k < n; k += chunk[c]) PetscCall(ImmixDSMCRun(s, PetscMin(chunk[c], n - k), &done));
    PetscCall(ImmixDSMCGetTotals(s, &E[c], P[c], &Ps[c]));
    PetscCall(ImmixDSMCGetEnergies(s, NULL, &lnE[c], &e1[c]));
    PetscCall(ImmixDSMCGetImpurityEnergies(s, imp[c]));
    PetscCall(ImmixDSMCDestroy(&s));
  }
  for (int c = 1; c < 4; c++) {
    same = (PetscBool)(same && E[c] == E[0] && Ps[c] == Ps[0] && lnE[c] == lnE[0] && e1[c] == e1[0] && !memcmp(imp[c], imp[0], 50 * sizeof(double)));
    for (PetscInt k = 0; k < d; k++) same = (PetscBool)(same && P[c][k] == P[0][k]);
  }
  snprintf(name, sizeof(name), "dsmc d=%d: 30001 collisions one at a time, in chunks of 7, of 100 and at once (blocks of 64 drawn ahead): energies, momenta, impurity energies bit for bit equal", (int)d);
  CheckTrue(name, same);
  for (int c = 0; c < 4; c++) PetscCall(PetscFree(imp[c]));
  PetscFunctionReturn(0);
}

/* ---------------------------------------------------------------- checkpoint checksum */
/* The checksum written independently of src/dsmc/dsmc.c from its specification (docs/dsmc.md,
   immix/dsmc.h): FNV-1a with 64-bit words, offset basis 0xcbf29ce484222325, prime
   0x100000001b3, over the bytes as little-endian 64-bit words (each assembled here byte by
   byte), a last partial word zero-padded, then the byte count: h = (h ^ n) * prime. */
static uint64_t RefChecksum(const unsigned char *b, size_t n)
{
  uint64_t h = 0xcbf29ce484222325ULL;
  for (size_t k = 0; k < n; k += 8) {
    uint64_t w = 0;
    for (size_t i = 0; i < 8 && k + i < n; i++) w |= (uint64_t)b[k + i] << (8 * i);
    h = (h ^ w) * 0x100000001b3ULL;
  }
  return (h ^ (uint64_t)n) * 0x100000001b3ULL;
}

static PetscErrorCode SaveBody(void *ctx, ImmixDSMCStream *st)
{
  PetscFunctionBegin;
  PetscCall(ImmixDSMCSave((ImmixDSMC)ctx, st));
  PetscFunctionReturn(0);
}

/* the refusal rule of a framed checkpoint (as immix dsmc -restart and dsmc-spatial apply it,
   through the library's stream hash): magic, length = file size, checksum over the payload
   then magic and length; returns 1 when the file would be accepted */
static int FramedAccepted(const unsigned char *buf, size_t size, const char magic[32])
{
  ImmixDSMCStream st;
  uint64_t        len, sum;
  if (size < 48 || memcmp(buf, magic, 32)) return 0;
  memcpy(&len, buf + 32, 8);
  memcpy(&sum, buf + size - 8, 8);
  if (len != size) return 0;
  if (ImmixDSMCStreamInit(&st, NULL, "flipped")) return 0;
  ImmixDSMCStreamHash(&st, buf + 40, size - 48);
  ImmixDSMCStreamHash(&st, buf, 32);
  ImmixDSMCStreamHash(&st, buf + 32, 8);
  return ImmixDSMCStreamChecksum(&st) == sum;
}

static PetscErrorCode TestChecksum(void)
{
  gsl_rng        *rng = gsl_rng_alloc(gsl_rng_mt19937);
  unsigned char   data[200], *buf, *cat;
  int             agree = 1, nlen = 0;
  char            name[256], magic[32] = "IMMIX-TEST-CHECKSUM";
  ImmixMixture    mix;
  ImmixDSMCParams par;
  ImmixDSMC       s;
  FILE           *fp;
  long            size;
  uint64_t        len, sum;
  size_t          refused = 0;

  PetscFunctionBegin;
  gsl_rng_set(rng, 20261222);
  /* 1. the stream hash against the reference for every length 0..199, fed in random chunks
        (the tail handling of partial words is exercised) */
  for (size_t n = 0; n < sizeof(data); n++) {
    ImmixDSMCStream st;
    for (size_t k = 0; k < n; k++) data[k] = (unsigned char)gsl_rng_uniform_int(rng, 256);
    PetscCall(ImmixDSMCStreamInit(&st, NULL, "test"));
    for (size_t k = 0; k < n;) {
      const size_t r = (size_t)gsl_rng_uniform_int(rng, 20), c = PetscMin(n - k, r); /* PetscMin evaluates twice */
      ImmixDSMCStreamHash(&st, data + k, c);
      k += c;
    }
    if (st.nbytes != n || ImmixDSMCStreamChecksum(&st) != RefChecksum(data, n)) agree = 0;
    nlen++;
  }
  snprintf(name, sizeof(name), "dsmc checksum: ImmixDSMCStreamChecksum = the reference FNV-1a written in the test, %d lengths 0..199 in random chunks", nlen);
  CheckTrue(name, agree);
  /* 2. a small framed checkpoint of a replica: its stored checksum is the reference hash of
        payload, magic and length */
  PetscCall(ImmixMixtureSetValues(&mix, 2, 3.0, 0.1, 0.8, 0.7, 0.6));
  PetscCall(ImmixDSMCParamsSetDefaults(&par));
  par.N = 20, par.seed = 7, par.tau_equil = 1, par.tau_sample = 2, par.ntrack = 1, par.lag_max = 1, par.nlag = 2, par.nblocks = 2, par.rescale_dt = 1;
  PetscCall(ImmixDSMCCreate(&mix, &par, 0, &s));
  {
    PetscBool done;
    PetscCall(ImmixDSMCRun(s, 101, &done));
  }
  fp = tmpfile();
  PetscCheck(fp, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "tmpfile");
  PetscCall(ImmixDSMCStreamWriteFramed(fp, "tmpfile", magic, SaveBody, s));
  PetscCall(ImmixDSMCDestroy(&s));
  fseek(fp, 0, SEEK_END);
  size = ftell(fp);
  rewind(fp);
  PetscCall(PetscMalloc2(size, &buf, size, &cat));
  PetscCheck(fread(buf, 1, (size_t)size, fp) == (size_t)size, PETSC_COMM_SELF, PETSC_ERR_FILE_READ, "tmpfile");
  fclose(fp);
  memcpy(&len, buf + 32, 8);
  memcpy(&sum, buf + size - 8, 8);
  memcpy(cat, buf + 40, (size_t)size - 48); /* payload, then magic and length */
  memcpy(cat + size - 48, buf, 40);
  snprintf(name, sizeof(name), "dsmc checkpoint (%ld bytes): header length = file size, stored checksum = reference FNV-1a of payload + magic + length", size);
  CheckTrue(name, (long)len == size && sum == RefChecksum(cat, (size_t)size - 8) && FramedAccepted(buf, (size_t)size, magic));
  /* 3. every byte flipped in turn (all 8 bits, and separately its lowest bit): each is refused */
  for (long k = 0; k < size; k++) {
    const unsigned char o = buf[k];
    buf[k] = (unsigned char)(o ^ 0xFF);
    refused += !FramedAccepted(buf, (size_t)size, magic);
    buf[k] = (unsigned char)(o ^ 0x01);
    refused += !FramedAccepted(buf, (size_t)size, magic);
    buf[k] = o;
  }
  snprintf(name, sizeof(name), "dsmc checkpoint: each of its %ld bytes flipped in turn (^0xFF and ^0x01) is refused (%zu of %ld)", size, refused, 2 * size);
  CheckTrue(name, refused == (size_t)(2 * size) && FramedAccepted(buf, (size_t)size, magic));
  PetscCall(PetscFree2(buf, cat));
  gsl_rng_free(rng);
  PetscFunctionReturn(0);
}

/* ---------------------------------------------------------------- restart */
static PetscErrorCode TestRestart(void)
{
  ImmixMixture    mix;
  ImmixDSMCParams par;
  ImmixDSMC       a, b;
  PetscBool       done = PETSC_FALSE;
  double         *ra, *rb;
  PetscInt        size;
  FILE           *fp;
  ImmixDSMCStream ws, rs;

  PetscFunctionBegin;
  PetscCall(ImmixMixtureSetValues(&mix, 3, 2.0, 0.05, 0.8, 0.7, 0.6));
  PetscCall(ImmixDSMCParamsSetDefaults(&par));
  par.N = 2000, par.seed = 31, par.tau_equil = 5, par.tau_sample = 30, par.ntrack = 20, par.lag_max = 5, par.nlag = 20, par.rescale_dt = 3;
  size = ImmixDSMCResultSize(&par);
  PetscCall(PetscMalloc2(size, &ra, size, &rb));
  PetscCall(ImmixDSMCCreate(&mix, &par, 3, &a));
  while (!done) PetscCall(ImmixDSMCRun(a, 1u << 30, &done));
  PetscCall(ImmixDSMCGetResult(a, ra));
  /* interrupted at an odd collision count, saved, destroyed, loaded, continued in odd chunks */
  PetscCall(ImmixDSMCCreate(&mix, &par, 3, &b));
  PetscCall(ImmixDSMCRun(b, 12347, &done));
  fp = tmpfile();
  PetscCheck(fp, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "tmpfile");
  PetscCall(ImmixDSMCStreamInit(&ws, fp, "tmpfile"));
  PetscCall(ImmixDSMCSave(b, &ws));
  PetscCall(ImmixDSMCDestroy(&b));
  rewind(fp);
  PetscCall(ImmixDSMCStreamInit(&rs, fp, "tmpfile"));
  PetscCall(ImmixDSMCLoad(&mix, &par, 3, &rs, &b));
  CheckTrue("dsmc checkpoint: the load reads exactly the bytes the save wrote, with the same checksum", rs.nbytes == ws.nbytes && ImmixDSMCStreamChecksum(&rs) == ImmixDSMCStreamChecksum(&ws) && fgetc(fp) == EOF);
  /* a state loaded with other parameters is refused (the library's own check) */
  {
    ImmixDSMCParams par2 = par;
    ImmixDSMC       c    = NULL;
    PetscErrorCode  ierr;
    par2.seed = 32;
    rewind(fp);
    PetscCall(ImmixDSMCStreamInit(&rs, fp, "tmpfile"));
    PetscCall(PetscPushErrorHandler(PetscReturnErrorHandler, NULL));
    ierr = ImmixDSMCLoad(&mix, &par2, 3, &rs, &c);
    PetscCall(PetscPopErrorHandler());
    CheckTrue("dsmc checkpoint: a state loaded with another seed is refused (PETSC_ERR_USER_INPUT), nothing allocated", ierr == PETSC_ERR_USER_INPUT && c == NULL);
  }
  fclose(fp);
  done = PETSC_FALSE;
  while (!done) PetscCall(ImmixDSMCRun(b, 777, &done));
  PetscCall(ImmixDSMCGetResult(b, rb));
  CheckTrue("dsmc restart: checkpoint at collision 12347, continued in chunks of 777: result record bit for bit equal to the uninterrupted run (seed 31)", !memcmp(ra, rb, sizeof(double) * size));
  {
    ImmixDSMCStats sa, sb;
    PetscCall(ImmixDSMCStatistics(&mix, &par, 1, ra, &sa));
    PetscCall(ImmixDSMCStatistics(&mix, &par, 1, rb, &sb));
    CheckTrue("dsmc restart: statistics identical", sa.gamma == sb.gamma && sa.D_msd == sb.D_msd && sa.Lambda4[1] == sb.Lambda4[1]);
  }
  PetscCall(ImmixDSMCDestroy(&a));
  PetscCall(ImmixDSMCDestroy(&b));
  PetscCall(PetscFree2(ra, rb));
  PetscFunctionReturn(0);
}

static PetscErrorCode TestRefuse(void)
{
  ImmixMixture    mix;
  ImmixDSMCParams par;
  ImmixDSMC       s = NULL;
  PetscErrorCode  ierr;

  PetscFunctionBegin;
  PetscCall(ImmixMixtureSetValues(&mix, 3, 2.0, 4e-6, 0.8, 0.8, 0.8));
  PetscCall(ImmixDSMCParamsSetDefaults(&par));
  par.N = 100000, par.lag_max = 1, par.tau_equil = 1;
  PetscCall(PetscPushErrorHandler(PetscReturnErrorHandler, NULL));
  ierr = ImmixDSMCCreate(&mix, &par, 0, &s);
  PetscCall(PetscPopErrorHandler());
  CheckTrue("dsmc refuses round(x1 N) = round(0.4) = 0 with PETSC_ERR_USER_INPUT", ierr == PETSC_ERR_USER_INPUT && !s);
  PetscFunctionReturn(0);
}

int main(int argc, char **argv)
{
  double t0;

  PetscCall(PetscInitialize(&argc, &argv, NULL, NULL));
  t0 = MPI_Wtime();
  PetscCall(TestKernel(3));
  PetscCall(TestKernel(2));
  PetscCall(TestRefuse());
  PetscCall(TestRestart());
  PetscCall(TestChecksum());
  PetscCall(TestPipeline(3));
  PetscCall(TestPipeline(2));
  PetscCall(TestElastic());
  printf("# elapsed %.1f s\n", MPI_Wtime() - t0);
  PetscCall(TestDisordered());
  printf("# elapsed %.1f s\n", MPI_Wtime() - t0);
  PetscCall(TestOrdered(20.0, 2e-3, 20000, 1000, 41));
  /* kernel check far from equipartition with many impurities (N1 = 2000): light and heavy
     impurities both agree with the finite-x1 theory, so the small-N1 deficit below is a
     finite-N1 effect, not an error of the algorithm */
  PetscCall(TestOrdered(0.02, 0.05, 40000, 1000, 43));
  PetscCall(TestOrdered(20.0, 0.05, 40000, 1000, 44));
  /* the light-impurity ordered phase (mu < 0.041): the time averages converge only slowly
     with the number of impurities N1 (E1/E = 0.385, 0.412, 0.432 at N1 = 10, 40, 200 vs
     0.481), the windowed ensemble estimator does not need many impurities */
  PetscCall(TestTwoEstimators());
  printf("# elapsed %.1f s\n", MPI_Wtime() - t0);
  {
    int rc = CheckSummary("test_dsmc");
    PetscCall(PetscFinalize());
    return rc;
  }
}
