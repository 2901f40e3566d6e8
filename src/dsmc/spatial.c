/*
   Spatially resolved DSMC (include/immix/dsmc_spatial.h; docs/dsmc_spatial.md, "SD.n").

   The cell collision kernel is written here, once: the homogeneous kernels of dsmc.c and
   multi.c draw pairs among all N particles inside static loops and offer no per-cell entry
   point.  The collision rule itself (a_ij) comes from ImmixMomentumFactor.
*/
#include <immix/dsmc_spatial.h>
#include <immix/dsmc_multi.h>
#include "spatialimpl.h"
#include <immix/options.h>
#include <gsl/gsl_rng.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_fit.h>
#include <gsl/gsl_statistics_double.h>

const char *const ImmixDSMCSpatialWaves[] = {"shear", "concentration", "heat", "none", "ImmixDSMCSpatialWave", "IMMIX_DSMCS_", NULL};

PetscErrorCode ImmixDSMCSpatialParamsSetDefaults(ImmixDSMCSpatialParams *p)
{
  PetscFunctionBegin;
  p->N          = 100000;
  p->ncells     = 100;
  p->L          = 25;
  p->replicas   = 8;
  p->dt         = 0.1;
  p->dt_run     = 0;
  p->tau_equil  = 10;
  p->tau_run    = 40;
  p->sample_dt  = 0.5;
  p->wave       = IMMIX_DSMCS_SHEAR;
  p->nmodes     = 2;
  p->amp        = 0.1;
  p->theta_tau  = 1;
  p->fixed_rate = PETSC_FALSE;
  p->seed       = 1;
  for (PetscInt k = 0; k < IMMIX_MAXS; k++) p->T0[k] = 0;
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixDSMCSpatialParamsSetFromOptions(MPI_Comm comm, ImmixDSMCSpatialParams *p)
{
  PetscInt seed = (PetscInt)p->seed;

  PetscFunctionBegin;
  PetscOptionsBegin(comm, NULL, "immix dsmc-spatial: periodic box resolved along z (docs/dsmc_spatial.md)", NULL);
  PetscCall(ImmixOptionsIntMacro("-N", "Number of particles", 2, 2000000000, &p->N, NULL));
  PetscCall(ImmixOptionsIntMacro("-dsmcs_cells", "Number of cells along z", 1, 100000000, &p->ncells, NULL));
  PetscCall(ImmixOptionsRealMacro("-dsmcs_L", "Box length along z in units of l = v0/nu (v0 = sqrt(2T/mbar))", 0, PETSC_TRUE, 1e9, &p->L, NULL));
  PetscCall(ImmixOptionsIntMacro("-replicas", "Independent replicas (seeds seed + r), >= 2 for error bars", 2, 1000000, &p->replicas, NULL));
  PetscCall(ImmixOptionsRealMacro("-dsmcs_dt", "Time step h in collisions per particle (streaming, cell collisions, rescaling)", 0, PETSC_TRUE, 10, &p->dt, NULL));
  PetscCall(ImmixOptionsRealMacro("-dsmcs_dt_run", "Time step after the wave is imposed (0: -dsmcs_dt)", 0, PETSC_FALSE, 10, &p->dt_run, NULL));
  PetscCall(ImmixOptionsRealMacro("-tau_equil", "Homogeneous relaxation before the wave is imposed (collisions per particle)", 0, PETSC_FALSE, 1e9, &p->tau_equil, NULL));
  PetscCall(ImmixOptionsRealMacro("-tau_run", "Observation of the decay after the wave (collisions per particle)", 0, PETSC_TRUE, 1e9, &p->tau_run, NULL));
  PetscCall(ImmixOptionsRealMacro("-dsmcs_sample_dt", "Interval of the Fourier samples (collisions per particle)", 0, PETSC_TRUE, 1e6, &p->sample_dt, NULL));
  PetscCall(PetscOptionsEnum("-dsmcs_wave", "Imposed wave: shear (u_x = A v0 sin kz), concentration (delta x1 = x1 x2 A sin kz at uniform n), heat (isobaric: delta T/T = -delta n/n = A sin kz), none (MSD only)", NULL, ImmixDSMCSpatialWaves, (PetscEnum)p->wave, (PetscEnum *)&p->wave, NULL));
  PetscCall(ImmixOptionsIntMacro("-dsmcs_modes", "Harmonics n = 1..modes superposed, k_n = 2 pi n/L", 1, IMMIX_DSMCS_MAXMODES, &p->nmodes, NULL));
  PetscCall(ImmixOptionsRealMacro("-dsmcs_amp", "Amplitude A of each harmonic", 0, PETSC_FALSE, 1, &p->amp, NULL));
  PetscCall(ImmixOptionsRealMacro("-dsmcs_theta_tau", "Smoothing time of the cell temperature estimate (0: the current step's value)", 0, PETSC_FALSE, 1e6, &p->theta_tau, NULL));
  PetscCall(PetscOptionsBool("-dsmcs_fixed_rate", "Every cell collides at the mean rate (ignores n_c, T_c; a check, not the model)", NULL, p->fixed_rate, &p->fixed_rate, NULL));
  PetscCall(ImmixOptionsIntMacro("-seed", "Seed of replica 0 (replica r: seed + r)", 0, PETSC_MAX_INT, &seed, NULL));
  PetscOptionsEnd();
  p->seed = (unsigned long)seed;
  PetscFunctionReturn(0);
}

/* the species blocks of the homogeneous DSMC (ImmixDSMCMultiSpeciesCounts); every species
   needs a particle here (a wave of a species that is absent has no meaning) */
static PetscErrorCode Blocks(const ImmixMixture *mix, PetscInt N, PetscInt Nk[])
{
  PetscFunctionBegin;
  PetscCall(ImmixDSMCMultiSpeciesCounts(mix, N, Nk));
  for (PetscInt k = 0; k < mix->s; k++) PetscCheck(Nk[k] >= 1, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "dsmc-spatial: species %" PetscInt_FMT ": round(x N) = %" PetscInt_FMT " particles with x = %g, N = %" PetscInt_FMT "; raise -N", k + 1, Nk[k], (double)mix->x[k], N);
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixDSMCSpatialRealisedMixture(const ImmixMixture *mix, PetscInt N, ImmixMixture *out)
{
  PetscInt Nk[IMMIX_MAXS];

  PetscFunctionBegin;
  PetscCall(Blocks(mix, N, Nk)); /* the same counts as the homogeneous DSMC, checked */
  PetscCall(ImmixDSMCMultiRealisedMixture(mix, N, out));
  PetscFunctionReturn(0);
}

struct _p_ImmixDSMCSpatialGas {
  ImmixDSMCSpatialParams par;
  PetscInt  N, d, s, nc;
  PetscInt  Nk[IMMIX_MAXS];
  ImmixDSMCSpatialRule rule; /* masses, a_ij, loss_ij */
  double    v0, L;
  /* particles (sorted by cell after each Collide), and scratch copies for the sort */
  double   *z, *u, *dz;    /* position, velocity (N x d), unwrapped displacement since the wave */
  int      *spc;
  double   *z2, *u2, *dz2;
  int      *spc2;
  PetscInt *start, *cnt;  /* cell c holds particles start[c] .. start[c] + cnt[c] - 1 */
  double   *theta;        /* smoothed cell temperatures T_c/T (SD.3)                 */
  double    Elost, theta_var; /* dissipated energy; running sum of (theta_c - 1)^2 weights */
  long      theta_nvar;
  gsl_rng  *rng;
};

/* species of each particle in blocks, Maxwellian velocities at T_k = 1, uniform z */
PetscErrorCode ImmixDSMCSpatialGasCreate(const ImmixMixture *mix, const ImmixDSMCSpatialParams *par, unsigned long seed, ImmixDSMCSpatialGas *gp)
{
  ImmixDSMCSpatialGas g;
  PetscInt            c = 0;

  PetscFunctionBegin;
  PetscCheck(mix->d >= 1 && mix->d <= IMMIX_MAXD, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "dsmc-spatial: d = %" PetscInt_FMT " outside [1, %d]", mix->d, IMMIX_MAXD);
  PetscCheck(par->ncells >= 1 && par->N >= 2, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "dsmc-spatial: need N >= 2 and at least one cell");
  PetscCall(PetscNew(&g));
  g->par = *par;
  g->N   = par->N;
  g->d   = mix->d;
  g->s   = mix->s;
  g->nc  = par->ncells;
  g->L   = par->L;
  g->v0  = sqrt(2.0 / mix->mbar);
  PetscCall(Blocks(mix, g->N, g->Nk));
  ImmixDSMCSpatialRuleSet(mix, &g->rule);
  PetscCall(PetscMalloc4(g->N, &g->z, g->N * g->d, &g->u, g->N, &g->dz, g->N, &g->spc));
  PetscCall(PetscMalloc4(g->N, &g->z2, g->N * g->d, &g->u2, g->N, &g->dz2, g->N, &g->spc2));
  PetscCall(PetscCalloc3(g->nc, &g->start, g->nc, &g->cnt, g->nc, &g->theta));
  for (PetscInt k = 0; k < g->nc; k++) g->theta[k] = 1;
  g->rng = gsl_rng_alloc(gsl_rng_taus2);
  PetscCheck(g->rng, PETSC_COMM_SELF, PETSC_ERR_MEM, "dsmc-spatial: no random number generator");
  gsl_rng_set(g->rng, seed);
  for (PetscInt k = 0; k < g->s; k++)
    for (PetscInt n = 0; n < g->Nk[k]; n++, c++) {
      g->spc[c] = (int)k;
      g->z[c]   = g->L * gsl_rng_uniform(g->rng);
      g->dz[c]  = 0;
      for (PetscInt l = 0; l < g->d; l++) g->u[c * g->d + l] = gsl_ran_gaussian_ziggurat(g->rng, sqrt((par->T0[k] > 0 ? par->T0[k] : 1.0) / g->rule.m[k]));
    }
  {
    PetscReal T;
    PetscCall(ImmixDSMCSpatialGasRescale(g, &T));
  }
  *gp = g;
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixDSMCSpatialGasDestroy(ImmixDSMCSpatialGas *gp)
{
  ImmixDSMCSpatialGas g = *gp;

  PetscFunctionBegin;
  if (!g) PetscFunctionReturn(0);
  if (g->rng) gsl_rng_free(g->rng);
  PetscCall(PetscFree4(g->z, g->u, g->dz, g->spc));
  PetscCall(PetscFree4(g->z2, g->u2, g->dz2, g->spc2));
  PetscCall(PetscFree3(g->start, g->cnt, g->theta));
  PetscCall(PetscFree(*gp));
  PetscFunctionReturn(0);
}

/* SD.1: with u fixed between collisions and v0 ∝ exp(lambda tau/2), the distance in units
   of l = v0/nu is int u/v0 dtau = (u/v0(start)) h expm1(y)/y, y = -lambda h/2 */
double ImmixDSMCSpatialFlightTime(PetscReal h, PetscReal lambda)
{
  const double y = -0.5 * lambda * h;
  return h * (fabs(y) > 1e-12 ? expm1(y) / y : 1.0);
}

void ImmixDSMCSpatialStreamParticles(PetscInt n, PetscInt d, double f, double L, const double *u, double *zs, double *dzs)
{
  for (PetscInt p = 0; p < n; p++) {
    double dz = u[p * d] * f, z = zs[p] + dz;
    z -= L * floor(z / L); /* periodic */
    if (z >= L) z = 0;     /* rounding of a tiny negative z */
    zs[p] = z;
    dzs[p] += dz;
  }
}

PetscErrorCode ImmixDSMCSpatialGasStream(ImmixDSMCSpatialGas g, PetscReal h, PetscReal lambda)
{
  PetscFunctionBegin;
  ImmixDSMCSpatialStreamParticles(g->N, g->d, ImmixDSMCSpatialFlightTime(h, lambda) / g->v0, g->L, g->u, g->z, g->dz);
  PetscFunctionReturn(0);
}

/* counting sort by cell into the scratch arrays, then swap */
static void Sort(ImmixDSMCSpatialGas g)
{
  const PetscInt d = g->d, nc = g->nc;
  const double   fc = nc / g->L;
  double        *t;
  int           *ti;

  for (PetscInt c = 0; c < nc; c++) g->cnt[c] = 0;
  for (PetscInt p = 0; p < g->N; p++) {
    PetscInt c = (PetscInt)(g->z[p] * fc);
    if (c >= nc) c = nc - 1;
    g->cnt[c]++;
  }
  g->start[0] = 0;
  for (PetscInt c = 1; c < nc; c++) g->start[c] = g->start[c - 1] + g->cnt[c - 1];
  for (PetscInt c = 0; c < nc; c++) g->cnt[c] = 0;
  for (PetscInt p = 0; p < g->N; p++) {
    PetscInt c = (PetscInt)(g->z[p] * fc), q;
    if (c >= nc) c = nc - 1;
    q          = g->start[c] + g->cnt[c]++;
    g->z2[q]   = g->z[p];
    g->dz2[q]  = g->dz[p];
    g->spc2[q] = g->spc[p];
    for (PetscInt l = 0; l < d; l++) g->u2[q * d + l] = g->u[p * d + l];
  }
  t = g->z, g->z = g->z2, g->z2 = t;
  t = g->u, g->u = g->u2, g->u2 = t;
  t = g->dz, g->dz = g->dz2, g->dz2 = t;
  ti = g->spc, g->spc = g->spc2, g->spc2 = ti;
}

void ImmixDSMCSpatialRuleSet(const ImmixMixture *mix, ImmixDSMCSpatialRule *r)
{
  r->d = mix->d;
  r->s = mix->s;
  for (PetscInt i = 0; i < mix->s; i++) {
    r->m[i] = mix->m[i];
    for (PetscInt j = 0; j < mix->s; j++) {
      r->a[i][j]    = ImmixMomentumFactor(mix, i, j);
      r->loss[i][j] = 0.5 * mix->m[i] * mix->m[j] / (mix->m[i] + mix->m[j]) * (1 - mix->alpha[i][j] * mix->alpha[i][j]);
    }
  }
}

/* SD.3: theta_c = sum m (u - U_c)^2/(d (N_c - 1)) with the cell's mass-weighted mean U_c
   (unbiased for a Maxwellian at a common temperature), smoothed exponentially by the caller */
double ImmixDSMCSpatialCellTheta(const ImmixDSMCSpatialRule *r, PetscInt n, const double *u, const int *spc)
{
  const PetscInt d = r->d;
  double         M = 0, P[IMMIX_MAXD] = {0}, S = 0;
  if (n < 2) return -1;
  for (PetscInt q = 0; q < n; q++) {
    const double m = r->m[spc[q]];
    M += m;
    for (PetscInt l = 0; l < d; l++) {
      P[l] += m * u[q * d + l];
      S += m * u[q * d + l] * u[q * d + l];
    }
  }
  for (PetscInt l = 0; l < d; l++) S -= P[l] * P[l] / M;
  return S / (d * (n - 1.0));
}

/* one collision of a uniformly drawn pair i != j of a cell of n particles (seed eq. 2.4) */
static inline void CollidePair(const ImmixDSMCSpatialRule *r, gsl_rng *rng, PetscInt n, double *u, const int *spc, double *Elost)
{
  const PetscInt d = r->d;
  PetscInt       i = (PetscInt)gsl_rng_uniform_int(rng, (unsigned long)n), j;
  double         sig[IMMIX_MAXD], sg = 0, *ui, *uj, ai, aj;
  int            si, sj;
  do j = (PetscInt)gsl_rng_uniform_int(rng, (unsigned long)n);
  while (j == i);
  if (d == 2) gsl_ran_dir_2d(rng, &sig[0], &sig[1]);
  else if (d == 3) gsl_ran_dir_3d(rng, &sig[0], &sig[1], &sig[2]);
  else if (d == 1) sig[0] = gsl_rng_uniform(rng) < 0.5 ? -1.0 : 1.0;
  else gsl_ran_dir_nd(rng, (size_t)d, sig);
  ui = u + i * d;
  uj = u + j * d;
  for (PetscInt k = 0; k < d; k++) sg += sig[k] * (ui[k] - uj[k]);
  si = spc[i];
  sj = spc[j];
  ai = r->a[si][sj] * sg; /* mu_ji (1 + alpha_ij) (sigma.g) */
  aj = r->a[sj][si] * sg;
  for (PetscInt k = 0; k < d; k++) {
    ui[k] -= ai * sig[k];
    uj[k] += aj * sig[k];
  }
  *Elost += r->loss[si][sj] * sg * sg;
}

void ImmixDSMCSpatialCellCollide(const ImmixDSMCSpatialRule *r, gsl_rng *rng, PetscInt n, double *u, const int *spc, long npairs, double *Elost)
{
  for (long t = 0; t < npairs; t++) CollidePair(r, rng, n, u, spc, Elost);
}

/* SD.2: N_c (N_c - 1)/(2 Nbar_c) sqrt(theta_c) h pairs per cell and step, randomly rounded */
long ImmixDSMCSpatialCellPairs(gsl_rng *rng, PetscBool fixed_rate, PetscInt n, double nbar, double theta, double h)
{
  const double want = fixed_rate ? 0.5 * n * h : n * (n - 1.0) / (2 * nbar) * sqrt(theta) * h;
  long         k    = (long)floor(want);
  if (gsl_rng_uniform(rng) < want - k) k++;
  return k;
}

PetscErrorCode ImmixDSMCSpatialGasCollide(ImmixDSMCSpatialGas g, PetscReal h, PetscReal *ncoll)
{
  const double nbar = (double)g->N / g->nc, w = g->par.theta_tau > 0 ? PetscMin(1.0, h / g->par.theta_tau) : 1.0;
  double       total = 0;

  PetscFunctionBegin;
  Sort(g);
  for (PetscInt c = 0; c < g->nc; c++) {
    const PetscInt n  = g->cnt[c], b = g->start[c];
    double         th = ImmixDSMCSpatialCellTheta(&g->rule, n, g->u + b * g->d, g->spc + b);
    long           k;
    if (th >= 0) g->theta[c] += w * (th - g->theta[c]);
    g->theta_var += (g->theta[c] - 1) * (g->theta[c] - 1);
    g->theta_nvar++;
    if (n < 2) continue;
    k = ImmixDSMCSpatialCellPairs(g->rng, g->par.fixed_rate, n, nbar, g->theta[c], h);
    ImmixDSMCSpatialCellCollide(&g->rule, g->rng, n, g->u + b * g->d, g->spc + b, k, &g->Elost);
    total += k;
  }
  *ncoll = total;
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixDSMCSpatialGasRescale(ImmixDSMCSpatialGas g, PetscReal *Tout)
{
  const PetscInt d = g->d;
  double         P[IMMIX_MAXD] = {0}, M = 0, E = 0, T, f;

  PetscFunctionBegin;
  for (PetscInt p = 0; p < g->N; p++) {
    M += g->rule.m[g->spc[p]];
    for (PetscInt l = 0; l < d; l++) P[l] += g->rule.m[g->spc[p]] * g->u[p * d + l];
  }
  for (PetscInt p = 0; p < g->N; p++)
    for (PetscInt l = 0; l < d; l++) {
      g->u[p * d + l] -= P[l] / M;
      E += g->rule.m[g->spc[p]] * g->u[p * d + l] * g->u[p * d + l];
    }
  T = E / (d * g->N);
  f = 1 / sqrt(T);
  for (PetscInt p = 0; p < g->N * d; p++) g->u[p] *= f;
  g->Elost *= f * f;
  *Tout = T;
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixDSMCSpatialGasTotals(ImmixDSMCSpatialGas g, PetscReal *M, PetscReal P[], PetscReal *E, PetscReal *Elost)
{
  const PetscInt d = g->d;

  PetscFunctionBegin;
  *M = *E = 0;
  for (PetscInt l = 0; l < d; l++) P[l] = 0;
  for (PetscInt p = 0; p < g->N; p++) {
    const double m = g->rule.m[g->spc[p]];
    *M += m;
    for (PetscInt l = 0; l < d; l++) {
      P[l] += m * g->u[p * d + l];
      *E += 0.5 * m * g->u[p * d + l] * g->u[p * d + l];
    }
  }
  *Elost = g->Elost;
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixDSMCSpatialGasGetParticle(ImmixDSMCSpatialGas g, PetscInt p, PetscReal *z, PetscReal u[], PetscInt *species)
{
  PetscFunctionBegin;
  PetscCheck(p >= 0 && p < g->N, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "particle index");
  *z = g->z[p];
  for (PetscInt l = 0; l < g->d; l++) u[l] = g->u[p * g->d + l];
  *species = g->spc[p];
  PetscFunctionReturn(0);
}

/* z from the density (1 + b S(z))/L, S = sum_n sin(k_n z), by rejection (|b| nmodes <= 1) */
static double DrawZ(const ImmixDSMCSpatialParams *par, gsl_rng *rng, double b)
{
  const double k1 = 2 * PETSC_PI / par->L, bound = 1 + fabs(b) * par->nmodes;
  for (;;) {
    double z = par->L * gsl_rng_uniform(rng), S = 0;
    for (PetscInt n = 1; n <= par->nmodes; n++) S += sin(n * k1 * z);
    if (bound * gsl_rng_uniform(rng) < 1 + b * S) return z;
  }
}

/* SD.4 the waves (A = amp, S(z) = sum_n sin(k_n z)):
   shear          u_1 += A v0 S(z)                         (transverse velocity, units v0)
   concentration  n_1 ∝ 1 + A x2 S, n_2 ∝ 1 - A x1 S for s = 2 (uniform n, delta x1 = x1 x2 A S);
                  for s != 2 species 1 against the rest
   heat           n ∝ 1 - A S, peculiar velocities scaled by sqrt(1 + A S) (delta p = 0)      */
void ImmixDSMCSpatialWaveParticle(const ImmixDSMCSpatialParams *par, PetscInt d, double v0, double x1, gsl_rng *rng, int spc, double *z, double *u)
{
  const double A = par->amp, k1 = 2 * PETSC_PI / par->L;
  double       S = 0;
  switch (par->wave) {
  case IMMIX_DSMCS_SHEAR:
    for (PetscInt n = 1; n <= par->nmodes; n++) S += sin(n * k1 * *z);
    u[1] += A * v0 * S;
    break;
  case IMMIX_DSMCS_CONCENTRATION:
    *z = DrawZ(par, rng, spc == 0 ? A * (1 - x1) : -A * x1);
    break;
  case IMMIX_DSMCS_HEAT: {
    double f;
    *z = DrawZ(par, rng, -A);
    for (PetscInt n = 1; n <= par->nmodes; n++) S += sin(n * k1 * *z);
    f = sqrt(1 + A * S);
    for (PetscInt l = 0; l < d; l++) u[l] *= f;
  } break;
  case IMMIX_DSMCS_NONE:
    break;
  }
}

PetscErrorCode ImmixDSMCSpatialGasImposeWave(ImmixDSMCSpatialGas g)
{
  const PetscInt d = g->d;
  const double   A = g->par.amp, x1 = (double)g->Nk[0] / g->N;
  PetscReal      T;

  PetscFunctionBegin;
  PetscCheck(A * g->par.nmodes <= 1, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "dsmc-spatial: -dsmcs_amp %g times %" PetscInt_FMT " modes exceeds 1 (densities would become negative)", (double)A, g->par.nmodes);
  PetscCheck(g->par.wave != IMMIX_DSMCS_SHEAR || d >= 2, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "dsmc-spatial: the shear wave needs d >= 2");
  for (PetscInt p = 0; p < g->N; p++) {
    ImmixDSMCSpatialWaveParticle(&g->par, d, g->v0, x1, g->rng, g->spc[p], &g->z[p], &g->u[p * d]);
    g->dz[p] = 0;
  }
  PetscCall(ImmixDSMCSpatialGasRescale(g, &T)); /* T back to 1 (the wave's flow or heat energy is not counted as cooling) */
  PetscFunctionReturn(0);
}

/* SD.5 Fourier amplitudes a_n = (2/X) sum_p w_p sin(k_n z_p) of the observable of the wave:
   shear: w = m u_1/v0, X = sum m (transverse velocity, units v0); concentration: (2/N_1) sum_1 -
   (2/N_rest) sum_rest (= A at the start); heat: the entropy wave -(a_n - d/(d+2) a_p) with the
   density a_n = (2/N) sum sin and the pressure a_p = (2/N) sum (m u^2/d) sin (T = 1): sound
   carries no entropy (delta s ∝ (d/2) delta T/T - delta n/n), so the fit sees the heat mode
   alone; = A at the start */
void ImmixDSMCSpatialAmplitudeSums(const ImmixDSMCSpatialParams *par, const ImmixDSMCSpatialRule *r, double v0, PetscInt np, const double *z, const double *u, const int *spc, double sums[])
{
  const PetscInt d = r->d, nm = par->nmodes;
  const double   k1 = 2 * PETSC_PI / par->L;
  double        *s1 = sums, *s2 = sums + nm, *M = sums + 2 * nm;
  for (PetscInt p = 0; p < np; p++) {
    const double m = r->m[spc[p]];
    double       w1 = 0, w2 = 0;
    switch (par->wave) {
    case IMMIX_DSMCS_SHEAR:
      w1 = m * u[p * d + 1] / v0;
      *M += m;
      break;
    case IMMIX_DSMCS_CONCENTRATION:
    case IMMIX_DSMCS_NONE:
      if (spc[p] == 0) w1 = 1;
      else w2 = 1;
      break;
    case IMMIX_DSMCS_HEAT: {
      double u2 = 0;
      for (PetscInt l = 0; l < d; l++) u2 += u[p * d + l] * u[p * d + l];
      w1 = 1;
      w2 = m * u2 / d; /* pressure (T = 1 units) */
    } break;
    }
    if (w1 == 0 && w2 == 0) continue;
    { /* sin(n k1 z) by the recurrence sin((n+1)x) = 2 cos x sin(nx) - sin((n-1)x) */
      const double x = k1 * z[p], c = cos(x);
      double       sp = 0, sn = sin(x);
      for (PetscInt n = 0; n < nm; n++) {
        const double nx = 2 * c * sn - sp;
        s1[n] += w1 * sn;
        s2[n] += w2 * sn;
        sp = sn;
        sn = nx;
      }
    }
  }
}

void ImmixDSMCSpatialAmplitudeFinish(const ImmixDSMCSpatialParams *par, PetscInt d, PetscInt N, PetscInt N1, const double sums[], double a[])
{
  const PetscInt nm = par->nmodes;
  const double  *s1 = sums, *s2 = sums + nm, M = sums[2 * nm];
  for (PetscInt n = 0; n < nm; n++) {
    switch (par->wave) {
    case IMMIX_DSMCS_SHEAR: a[n] = 2 * s1[n] / M; break;
    case IMMIX_DSMCS_CONCENTRATION:
    case IMMIX_DSMCS_NONE: a[n] = 2 * s1[n] / N1 - 2 * s2[n] / (N - N1); break;
    case IMMIX_DSMCS_HEAT: a[n] = -(2 * s1[n] / N - (double)d / (d + 2) * 2 * s2[n] / N); break; /* entropy, SD.5 */
    }
  }
}

static void Amplitudes(const ImmixDSMCSpatialGas g, double a[])
{
  double sums[IMMIX_DSMCS_NSUMS(IMMIX_DSMCS_MAXMODES)] = {0};
  ImmixDSMCSpatialAmplitudeSums(&g->par, &g->rule, g->v0, g->N, g->z, g->u, g->spc, sums);
  ImmixDSMCSpatialAmplitudeFinish(&g->par, g->d, g->N, g->Nk[0], sums, a);
}

static double MSD1(const ImmixDSMCSpatialGas g)
{
  double S = 0;
  for (PetscInt p = 0; p < g->N; p++)
    if (g->spc[p] == 0) S += g->dz[p] * g->dz[p];
  return S / g->Nk[0];
}

/* one step of h: stream (lambda of the previous step), collide, rescale (SD.1-SD.3) */
static PetscErrorCode Step(ImmixDSMCSpatialGas g, PetscReal h, PetscReal *lambda, double *ncoll)
{
  PetscReal T, nc;

  PetscFunctionBegin;
  PetscCall(ImmixDSMCSpatialGasStream(g, h, *lambda));
  PetscCall(ImmixDSMCSpatialGasCollide(g, h, &nc));
  PetscCall(ImmixDSMCSpatialGasRescale(g, &T));
  *lambda = log(T) / h;
  *ncoll += nc;
  PetscFunctionReturn(0);
}

/* one replica: relaxation, the wave, samples of the amplitudes and the MSD */
/* SD.11 the ballistic reference of a concentration wave: if every species-1 particle kept the
   scaled velocity c_z it had when the wave was imposed, a_n(tau)/A = <cos(k_n c_z tau)>_1 (the
   density wave is sin(k z) at any velocity).  In the scaled frame the friction with the gas
   cancels the frame's acceleration up to the rate 1/tau_c = r + lambda/2 (docs/dsmc.md), so this
   holds for tau << tau_c; it uses the true, in the ordered phase heavy-tailed, distribution */
static void FreeFlight(const ImmixDSMCSpatialGas g, const double cz[], PetscInt n1, double Phi, double ff[])
{
  const double k1 = 2 * PETSC_PI / g->L;
  for (PetscInt n = 0; n < g->par.nmodes; n++) {
    double S = 0;
    for (PetscInt p = 0; p < n1; p++) S += cos((n + 1) * k1 * cz[p] * Phi);
    ff[n] = S / n1;
  }
}

static PetscErrorCode Replica(const ImmixMixture *mix, const ImmixDSMCSpatialParams *par, unsigned long seed, PetscInt nsamp, double amp[], double ffl[], double msd[], double *lam, double *ncoll, double *thsd)
{
  ImmixDSMCSpatialGas g;
  const PetscReal     h = par->dt, hr = par->dt_run > 0 ? par->dt_run : par->dt;
  const long          nequil = (long)llround(par->tau_equil / h), per = (long)llround(par->sample_dt / hr);
  PetscReal           lambda = 0;
  double              a[IMMIX_DSMCS_MAXMODES], ff[IMMIX_DSMCS_MAXMODES], lnT = 0, Phi = 0, *cz;
  PetscInt            n1 = 0;

  PetscFunctionBegin;
  PetscCheck(per >= 1, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "dsmc-spatial: -dsmcs_sample_dt %g is shorter than the step -dsmcs_dt %g", (double)par->sample_dt, (double)hr);
  PetscCall(ImmixDSMCSpatialGasCreate(mix, par, seed, &g));
  *ncoll = 0;
  for (long t = 0; t < nequil; t++) PetscCall(Step(g, h, &lambda, ncoll));
  g->theta_var  = 0;
  g->theta_nvar = 0;
  PetscCall(ImmixDSMCSpatialGasImposeWave(g));
  PetscCall(PetscMalloc1(g->Nk[0], &cz));
  for (PetscInt p = 0; p < g->N; p++)
    if (g->spc[p] == 0) cz[n1++] = g->u[p * g->d] / g->v0;
  for (PetscInt j = 0; j < nsamp; j++) {
    if (j > 0)
      for (long t = 0; t < per; t++) {
        Phi += hr;
        PetscCall(Step(g, hr, &lambda, ncoll));
        lnT += lambda * hr;
      }
    Amplitudes(g, a);
    FreeFlight(g, cz, n1, Phi, ff);
    for (PetscInt n = 0; n < par->nmodes; n++) {
      amp[n * nsamp + j] = a[n];
      ffl[n * nsamp + j] = ff[n];
    }
    msd[j] = MSD1(g);
  }
  PetscCall(PetscFree(cz));
  *lam  = nsamp > 1 ? lnT / ((nsamp - 1) * per * hr) : 0;
  *thsd = g->theta_nvar ? sqrt(g->theta_var / g->theta_nvar) : 0;
  PetscCall(ImmixDSMCSpatialGasDestroy(&g));
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixDSMCSpatialRun(MPI_Comm comm, const ImmixMixture *mix0, const ImmixDSMCSpatialParams *par, ImmixDSMCSpatialData *dat)
{
  ImmixMixture   mix;
  const PetscInt R = par->replicas, nm = par->nmodes;
  PetscInt       nsamp;
  PetscMPIInt    rank, size;
  double        *amp, *ffl, *msd, *lam, *work, ncoll = 0, thsd = 0, tot[2];
  PetscLogDouble t0, t1;

  PetscFunctionBegin;
  PetscCheck(R >= 2, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "dsmc-spatial: error bars need at least 2 replicas, got %" PetscInt_FMT, R);
  PetscCheck(nm >= 1 && nm <= IMMIX_DSMCS_MAXMODES, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "dsmc-spatial: -dsmcs_modes %" PetscInt_FMT " outside [1, %d]", nm, IMMIX_DSMCS_MAXMODES);
  PetscCheck(par->wave != IMMIX_DSMCS_SHEAR || mix0->d >= 2, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "dsmc-spatial: -dsmcs_wave shear needs d >= 2");
  PetscCall(MPI_Comm_rank(comm, &rank));
  PetscCall(MPI_Comm_size(comm, &size));
  PetscCall(PetscMemzero(dat, sizeof(*dat)));
  PetscCall(Blocks(mix0, par->N, dat->Nk));
  PetscCall(ImmixDSMCSpatialRealisedMixture(mix0, par->N, &mix));
  nsamp = (PetscInt)llround(par->tau_run / par->sample_dt) + 1;
  PetscCall(PetscCalloc1(R * nm * nsamp, &amp));
  PetscCall(PetscCalloc1(R * nm * nsamp, &ffl));
  PetscCall(PetscCalloc1(R * nsamp, &msd));
  PetscCall(PetscCalloc1(R, &lam));
  PetscCall(PetscCalloc1(R * nm * nsamp + R * nsamp + R, &work));
  PetscCall(PetscTime(&t0));
  for (PetscInt r = rank; r < R; r += size) {
    double nc = 0, th = 0;
    PetscCall(Replica(&mix, par, par->seed + (unsigned long)r, nsamp, &amp[r * nm * nsamp], &ffl[r * nm * nsamp], &msd[r * nsamp], &lam[r], &nc, &th));
    ncoll += nc;
    thsd += th / R;
  }
  PetscCall(PetscTime(&t1));
  /* every slot has one owner: the sums are the values, identical for any number of ranks */
  PetscCallMPI(MPI_Allreduce(amp, work, (int)(R * nm * nsamp), MPI_DOUBLE, MPI_SUM, comm));
  PetscCall(PetscArraycpy(amp, work, R * nm * nsamp));
  PetscCallMPI(MPI_Allreduce(ffl, work, (int)(R * nm * nsamp), MPI_DOUBLE, MPI_SUM, comm));
  PetscCall(PetscArraycpy(ffl, work, R * nm * nsamp));
  PetscCallMPI(MPI_Allreduce(msd, work, (int)(R * nsamp), MPI_DOUBLE, MPI_SUM, comm));
  PetscCall(PetscArraycpy(msd, work, R * nsamp));
  PetscCallMPI(MPI_Allreduce(lam, work, (int)R, MPI_DOUBLE, MPI_SUM, comm));
  PetscCall(PetscArraycpy(lam, work, R));
  tot[0] = ncoll, tot[1] = thsd;
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, tot, 2, MPI_DOUBLE, MPI_SUM, comm));
  dat->nsamp  = nsamp;
  dat->nmodes = nm;
  dat->nrep   = R;
  dat->sample_dt = par->sample_dt;
  for (PetscInt n = 0; n < nm; n++) dat->k[n] = 2 * PETSC_PI * (n + 1) / par->L;
  dat->amp = amp;
  dat->msd = msd;
  dat->ff  = ffl;
  for (PetscInt r = 0; r < PetscMin(R, 64); r++) dat->lambda[r] = lam[r];
  dat->lambda_mean           = gsl_stats_mean(lam, 1, (size_t)R);
  dat->lambda_err            = gsl_stats_sd(lam, 1, (size_t)R) / sqrt((double)R);
  dat->collisions            = tot[0];
  dat->seconds               = t1 - t0;
  dat->collisions_per_second = ncoll / PetscMax(t1 - t0, 1e-9);
  dat->min_cell_mean         = (double)par->N / par->ncells;
  dat->theta_sd              = tot[1];
  PetscCall(PetscFree(lam));
  PetscCall(PetscFree(work));
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixDSMCSpatialDataFree(ImmixDSMCSpatialData *dat)
{
  PetscFunctionBegin;
  PetscCall(PetscFree(dat->amp));
  PetscCall(PetscFree(dat->msd));
  PetscCall(PetscFree(dat->ff));
  PetscFunctionReturn(0);
}

/* least-squares slope of ln a over samples [i0, i1] of the replica mean without replica
   `skip` (skip = -1: all); *ok false if a sample is <= 0 */
static double MeanLogSlope(const ImmixDSMCSpatialData *dat, PetscInt j, PetscInt i0, PetscInt i1, PetscInt skip, PetscReal dt, PetscBool *ok)
{
  const PetscInt R = dat->nrep, ns = dat->nsamp, nm = dat->nmodes, n = i1 - i0 + 1;
  double         x[4096], y[4096], c0, c1, c00, c01, c11, ss;
  *ok = PETSC_TRUE;
  for (PetscInt i = 0; i < n; i++) {
    double S = 0;
    for (PetscInt r = 0; r < R; r++)
      if (r != skip) S += dat->amp[(r * nm + j) * ns + i0 + i];
    x[i] = (i0 + i) * dt;
    if (S <= 0) {
      *ok = PETSC_FALSE;
      return 0;
    }
    y[i] = log(S / (R - (skip >= 0)));
  }
  gsl_fit_linear(x, 1, y, 1, (size_t)n, &c0, &c1, &c00, &c01, &c11, &ss);
  return c1;
}

/* SD.6 */
PetscErrorCode ImmixDSMCSpatialFitRate(const ImmixDSMCSpatialData *dat, PetscInt j, PetscReal t0, PetscReal decay, PetscReal *rate, PetscReal *err, PetscReal *t1, PetscBool *ok)
{
  const PetscInt R = dat->nrep, ns = dat->nsamp, nm = dat->nmodes;
  PetscInt       i0, i1;
  double         a0, jk[1024], sd, mean = 0, sdt;

  PetscFunctionBegin;
  PetscCheck(j >= 0 && j < nm, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "mode index");
  PetscCheck(R <= 1024, PETSC_COMM_SELF, PETSC_ERR_SUP, "dsmc-spatial: the jackknife handles at most 1024 replicas");
  sdt = dat->sample_dt;
  *ok   = PETSC_FALSE;
  *rate = *err = IMMIX_INF;
  i0    = (PetscInt)llround(t0 / sdt);
  *t1   = i0 * sdt;
  if (i0 >= ns - 2) PetscFunctionReturn(0);
  a0 = 0;
  for (PetscInt r = 0; r < R; r++) a0 += dat->amp[(r * nm + j) * ns + i0] / R;
  if (a0 <= 0) PetscFunctionReturn(0);
  for (i1 = i0 + 1; i1 < ns - 1 && i1 - i0 < 4095; i1++) {
    double a = 0;
    for (PetscInt r = 0; r < R; r++) a += dat->amp[(r * nm + j) * ns + i1] / R;
    if (a < a0 * exp(-decay)) break;
  }
  if (i1 - i0 < 2) PetscFunctionReturn(0);
  *t1   = i1 * sdt;
  *rate = MeanLogSlope(dat, j, i0, i1, -1, sdt, ok);
  if (!*ok) {
    *rate = IMMIX_INF;
    PetscFunctionReturn(0);
  }
  for (PetscInt r = 0; r < R; r++) {
    PetscBool okr;
    jk[r] = MeanLogSlope(dat, j, i0, i1, r, sdt, &okr);
    if (!okr) {
      *ok   = PETSC_FALSE;
      *rate = IMMIX_INF;
      PetscFunctionReturn(0);
    }
    mean += jk[r] / R;
  }
  sd = 0;
  for (PetscInt r = 0; r < R; r++) sd += (jk[r] - mean) * (jk[r] - mean);
  *err = sqrt((R - 1.0) / R * sd);
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixDSMCSpatialMSDSlope(const ImmixDSMCSpatialData *dat, PetscReal sample_dt, PetscReal *slope, PetscReal *err)
{
  const PetscInt R = dat->nrep, ns = dat->nsamp, i0 = ns / 2, n = ns - i0;
  double        *x, *sl;

  PetscFunctionBegin;
  PetscCheck(n >= 2, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "dsmc-spatial: too few samples for the MSD slope");
  PetscCall(PetscMalloc2(n, &x, R, &sl));
  for (PetscInt i = 0; i < n; i++) x[i] = (i0 + i) * sample_dt;
  for (PetscInt r = 0; r < R; r++) {
    double c0, c1, c00, c01, c11, ss;
    gsl_fit_linear(x, 1, &dat->msd[r * ns + i0], 1, (size_t)n, &c0, &c1, &c00, &c01, &c11, &ss);
    sl[r] = c1;
  }
  *slope = gsl_stats_mean(sl, 1, (size_t)R);
  *err   = gsl_stats_sd(sl, 1, (size_t)R) / sqrt((double)R);
  PetscCall(PetscFree2(x, sl));
  PetscFunctionReturn(0);
}
