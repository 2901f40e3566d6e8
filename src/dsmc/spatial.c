/*
   Spatially resolved DSMC (include/immix/dsmc_spatial.h; docs/dsmc_spatial.md, "SD.n").

   The cell collision kernel is written here, once: the homogeneous kernels of dsmc.c and
   multi.c draw pairs among all N particles inside static loops and offer no per-cell entry
   point.  The collision rule itself (a_ij) comes from ImmixMomentumFactor.
*/
#include <immix/dsmc_spatial.h>
#include <immix/dsmc_multi.h>
#include <immix/dsmc.h>
#include <immix/dsmc_checkpoint.h>
#include <immix/sys.h>
#include "spatialimpl.h"
#include <immix/options.h>
#include "hsrate.h"
#include "dsmcrng.h"
#include <errno.h>
#include <stdint.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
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
  p->kernel     = IMMIX_DSMC_KERNEL_MAXWELL;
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
  int      *cell;         /* scratch: each particle's cell during the sort                */
  double    fpend;        /* SD.P1: the rescaling factor not yet applied to u (1: none)   */
  double   *theta;        /* smoothed cell temperatures T_c/T (SD.3)                 */
  double    Elost, theta_var; /* dissipated energy; running sum of (theta_c - 1)^2 weights */
  long      theta_nvar;
  ImmixDSMCSpatialHS hs;  /* hard-sphere cells (SD.12): their constants (spatialimpl.h) */
  double    lambda_step; /* cooling exponent of the previous step (the step's physical time, SD.12) */
  gsl_rng  *rng;
};

/* SD.12: the hard-sphere cell kernel's constants.  Units n = m_s = sigma_s = 1 at the mean
   density, T = 1 after each rescaling; tau = int nu_HS dt with nu_HS = n sigma_s^(d-1)
   sqrt(2 T/m_s) (docs/dsmc_hard_spheres.md HSD.1), so a step h of tau lasts h/sqrt(2) */
PetscErrorCode ImmixDSMCSpatialHSSet(const ImmixMixture *mix, ImmixDSMCSpatialHS *hs)
{
  double s1[IMMIX_MAXS][IMMIX_MAXS];

  PetscFunctionBegin;
  PetscCheck(mix->d >= 2, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "dsmc-spatial: the hard-sphere kernel needs dimension d >= 2, got d = %" PetscInt_FMT, mix->d);
  hs->s1max = 0;
  for (PetscInt i = 0; i < mix->s; i++)
    for (PetscInt j = 0; j < mix->s; j++) {
      s1[i][j]  = ImmixMixtureContactFactor(mix, i, j);
      hs->s1max = PetscMax(hs->s1max, s1[i][j]);
    }
  for (PetscInt i = 0; i < mix->s; i++)
    for (PetscInt j = 0; j < mix->s; j++) hs->q2[i][j] = PetscSqr(s1[i][j] / hs->s1max);
  hs->Chs        = ImmixDSMCHSCandidateConstant(mix->d, IMMIX_DSMC_HS_SIGMA_WEIGHTED);
  hs->dt_per_tau = 1 / PetscSqrtReal(2.0 / mix->m[mix->s - 1]);
  PetscFunctionReturn(0);
}

/* species of each particle in blocks, Maxwellian velocities at T_k = 1, uniform z */
PetscErrorCode ImmixDSMCSpatialGasCreate(const ImmixMixture *mix, const ImmixDSMCSpatialParams *par, unsigned long seed, ImmixDSMCSpatialGas *gp)
{
  ImmixDSMCSpatialGas g;
  PetscInt            c = 0;

  PetscFunctionBegin;
  PetscCheck(mix->d >= 1 && mix->d <= IMMIX_MAXD, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "dsmc-spatial: d = %" PetscInt_FMT " outside [1, %d]", mix->d, IMMIX_MAXD);
  PetscCheck(par->ncells >= 1 && par->N >= 2, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "dsmc-spatial: need N >= 2 and at least one cell");
  PetscCall(ImmixMixtureCheckDilute(mix, "dsmc-spatial: the Enskog DSMC (partner displaced by sigma_ij)"));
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
  if (par->kernel == IMMIX_DSMC_KERNEL_HARD_SPHERES) PetscCall(ImmixDSMCSpatialHSSet(mix, &g->hs));
  PetscCall(PetscMalloc4(g->N, &g->z, g->N * g->d, &g->u, g->N, &g->dz, g->N, &g->spc));
  PetscCall(PetscMalloc4(g->N, &g->z2, g->N * g->d, &g->u2, g->N, &g->dz2, g->N, &g->spc2));
  PetscCall(PetscCalloc3(g->nc, &g->start, g->nc, &g->cnt, g->nc, &g->theta));
  PetscCall(PetscMalloc1(g->N, &g->cell));
  g->fpend = 1;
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
  PetscCall(PetscFree(g->cell));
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

/* SD.P1 (docs/dsmc_spatial.md sect. 7): the step's O(N) passes fused without changing a
   rounding.  The rescaling of the previous step leaves u - P/M in u and its factor in
   g->fpend; the next pass that reads u multiplies by it (u * 1 = u exactly, so an applied
   factor is 1).  Every reader of u outside the step calls Flush first. */
static void Flush(ImmixDSMCSpatialGas g)
{
  const double f = g->fpend;
  if (f == 1) return;
  for (PetscInt p = 0; p < g->N * g->d; p++) g->u[p] *= f;
  g->fpend = 1;
}

PetscErrorCode ImmixDSMCSpatialGasStream(ImmixDSMCSpatialGas g, PetscReal h, PetscReal lambda)
{
  PetscFunctionBegin;
  Flush(g);
  ImmixDSMCSpatialStreamParticles(g->N, g->d, ImmixDSMCSpatialFlightTime(h, lambda) / g->v0, g->L, g->u, g->z, g->dz);
  g->lambda_step = lambda; /* as in the step (SD.12) */
  PetscFunctionReturn(0);
}

DSMCRNG_INLINE PetscInt CellOfZ(double z, double fc, PetscInt nc)
{
  PetscInt c = (PetscInt)(z * fc);
  return c >= nc ? nc - 1 : c;
}

/* the counting sort's scatter into the scratch arrays (cell of each particle in g->cell,
   g->start set), then swap; with ff > 0 the streaming of SD.1 by the flight ff (units of v0)
   is finished here: dz += (u_z fpend) ff, and u is scaled by fpend on its way (SD.P1) */
DSMCRNG_INLINE void Scatter(ImmixDSMCSpatialGas g, double f, double ff, const PetscInt d)
{
  const PetscInt N = g->N, nc = g->nc;
  const int     *cell = g->cell, *spc = g->spc;
  const double  *z = g->z, *dz = g->dz, *u = g->u;
  double        *z2 = g->z2, *dz2 = g->dz2, *u2 = g->u2, *t;
  int           *spc2 = g->spc2, *ti;
  PetscInt      *next = g->cnt;

  for (PetscInt c = 0; c < nc; c++) next[c] = g->start[c];
  for (PetscInt p = 0; p < N; p++) {
    const PetscInt q  = next[cell[p]]++;
    const double   uz = u[p * d] * f;
    z2[q]         = z[p];
    dz2[q]        = ff > 0 ? dz[p] + uz * ff : dz[p];
    spc2[q]       = spc[p];
    u2[q * d]     = uz;
    for (PetscInt l = 1; l < d; l++) u2[q * d + l] = u[p * d + l] * f; /* no temporary: a 16-byte reload of two 8-byte stores stalls */
  }
  for (PetscInt c = 0; c < nc; c++) next[c] -= g->start[c]; /* the counts again */
  t = g->z, g->z = g->z2, g->z2 = t;
  t = g->u, g->u = g->u2, g->u2 = t;
  t = g->dz, g->dz = g->dz2, g->dz2 = t;
  ti = g->spc, g->spc = g->spc2, g->spc2 = ti;
}

static void Starts(ImmixDSMCSpatialGas g)
{
  g->start[0] = 0;
  for (PetscInt c = 1; c < g->nc; c++) g->start[c] = g->start[c - 1] + g->cnt[c - 1];
}

/* counting sort by cell of the current positions */
static void Sort(ImmixDSMCSpatialGas g)
{
  const double fc = g->nc / g->L;

  Flush(g);
  for (PetscInt c = 0; c < g->nc; c++) g->cnt[c] = 0;
  for (PetscInt p = 0; p < g->N; p++) g->cnt[g->cell[p] = (int)CellOfZ(g->z[p], fc, g->nc)]++;
  Starts(g);
  if (g->d == 3) Scatter(g, 1, 0, 3);
  else if (g->d == 2) Scatter(g, 1, 0, 2);
  else Scatter(g, 1, 0, g->d);
}

/* SD.1 streaming by the flight ff (units of v0) fused with the sort (SD.P1): the first pass
   moves z (with the velocity u_z fpend of ImmixDSMCSpatialStreamParticles, the same
   operations) and counts the cells; the scatter adds the displacement and scales u */
DSMCRNG_INLINE void StreamSortD(ImmixDSMCSpatialGas g, double ff, const PetscInt d)
{
  const double   f = g->fpend, L = g->L, fc = g->nc / g->L, *u = g->u;
  const PetscInt nc = g->nc, N = g->N;
  double        *zs = g->z;
  int           *cell = g->cell;
  PetscInt      *cnt = g->cnt;

  for (PetscInt c = 0; c < nc; c++) cnt[c] = 0;
  for (PetscInt p = 0; p < N; p++) {
    const double uz = u[p * d] * f;
    double       z  = zs[p] + uz * ff;
    /* periodic: z - L floor(z/L) is z itself on [0, L) (there z/L < 1 after rounding) */
    if (!(z >= 0 && z < L)) {
      z -= L * floor(z / L);
      if (z >= L) z = 0; /* rounding of a tiny negative z */
    }
    zs[p] = z;
    cnt[cell[p] = (int)CellOfZ(z, fc, nc)]++;
  }
  Starts(g);
  Scatter(g, f, ff, d);
  g->fpend = 1;
}

static void StreamSort(ImmixDSMCSpatialGas g, double ff)
{
  if (g->d == 3) StreamSortD(g, ff, 3);
  else if (g->d == 2) StreamSortD(g, ff, 2);
  else StreamSortD(g, ff, g->d);
}

/* the first sums of the rescaling (SD.3) over the cell [b, b + n), in particle order: the
   cells are contiguous and in order, so the sums are those of a pass over the whole gas */
DSMCRNG_INLINE void MomentumAdd(const ImmixDSMCSpatialGas g, PetscInt b, PetscInt n, double Pout[], double *Mout, const PetscInt d)
{
  const double *u = g->u, *m = g->rule.m;
  const int    *spc = g->spc;
  double        P[IMMIX_MAXD], M = *Mout;
  for (PetscInt l = 0; l < d; l++) P[l] = Pout[l];
  for (PetscInt p = b; p < b + n; p++) {
    const double mp = m[spc[p]];
    M += mp;
    for (PetscInt l = 0; l < d; l++) P[l] += mp * u[p * d + l];
  }
  for (PetscInt l = 0; l < d; l++) Pout[l] = P[l];
  *Mout = M;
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

/* SD.3 (the body: ImmixDSMCSpatialCellMomentsD, spatialimpl.h) */
double ImmixDSMCSpatialCellMoments(const ImmixDSMCSpatialRule *r, PetscInt n, const double *u, const int *spc, double U[])
{
  return ImmixDSMCSpatialCellMomentsD(r, n, u, spc, U, r->d);
}

double ImmixDSMCSpatialCellTheta(const ImmixDSMCSpatialRule *r, PetscInt n, const double *u, const int *spc)
{
  double U[IMMIX_MAXD];
  if (n < 2) return -1;
  return ImmixDSMCSpatialCellMoments(r, n, u, spc, U);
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

/* SD.12 hard-sphere cell of n particles: the mass-weighted mean velocity U, the temperature
   estimate of SD.3 (for the rms(theta_c - 1) diagnostic only) and the square of the largest
   speed relative to U; |g| <= 2 max |u - U| for every pair of the cell */
DSMCRNG_INLINE double CellBound2(const ImmixDSMCSpatialRule *r, PetscInt n, const double *u, const int *spc, double U[], double *theta, const PetscInt d)
{
  double v2max = 0;
  *theta = ImmixDSMCSpatialCellMomentsD(r, n, u, spc, U, d);
  for (PetscInt q = 0; q < n; q++) {
    double v2 = 0;
    for (PetscInt l = 0; l < d; l++) v2 += (u[q * d + l] - U[l]) * (u[q * d + l] - U[l]);
    v2max = PetscMax(v2max, v2);
  }
  return v2max;
}

DSMCRNG_INLINE double Speed2From(const double *u, PetscInt p, const double U[], const PetscInt d)
{
  double v2 = 0;
  for (PetscInt l = 0; l < d; l++) v2 += (u[p * d + l] - U[l]) * (u[p * d + l] - U[l]);
  return v2;
}

/* SD.12: hard spheres in one cell over the physical time dt of the step (the caller's
   dt = h phi/sqrt(2) with phi = expm1(y)/y, y = -lambda h/2 of the streaming, SD.1; nu_HS ∝
   exp(lambda tau/2), lambda of the previous step), in the homogeneous kernel's scheme
   (docs/dsmc_hard_spheres.md HSD.2-HSD.4).  Candidates arrive at
   Lambda_c = [N_c (N_c - 1)/(2 V_c)] C s1max G_c, V_c = Nbar_c (n = 1), G_c = 2 vmax_c, each
   consuming 1/Lambda_c of the cell's time (the last one with the probability of the remaining
   fraction); a candidate is a uniform pair, accepted with s1_ij |g|/(s1max G_c), and then
   collides with sigma drawn with density ∝ |g.sigma| (the weighted sampler, C = B_d, HSD.3:
   ImmixDSMCHSWeightedDelta, shared with multi.c).  A collision that makes a particle faster
   than vmax_c raises the bound and the rate.  The rate is ∝ n_c sqrt(T_c) through |g| itself:
   no cell-temperature estimate enters.  Draws: dsmcrng.h on rng. */
DSMCRNG_INLINE double CellCollideHSD(const ImmixDSMCSpatialRule *r, const ImmixDSMCSpatialHS *hs, gsl_rng *rng, PetscInt n, double *u, const int *spc, double nbar, double dt, double *theta, double *Elost, const PetscInt d)
{
  const DSMCRngGet get = (DSMCRngGet)rng->type->get;
  void            *rs  = rng->state;
  double           U[IMMIX_MAXD], v2max, G2, G, pref, rate, trem = dt, total = 0;

  *theta = -1;
  if (n < 1) return 0;
  v2max = CellBound2(r, n, u, spc, U, theta, d);
  if (n < 2) return 0;
  G2   = 4 * v2max;
  G    = sqrt(G2);
  pref = n * (n - 1.0) / (2 * nbar) * hs->Chs * hs->s1max;
  rate = pref * G;
  while (rate > 0) {
    const double need = 1 / rate;
    double       gv[IMMIX_MAXD], g2 = 0, u1;
    PetscInt     i, j;
    int          si, sj;
    if (trem < need) {
      if (DSMCRandOpen(get, rs) >= trem * rate) break;
      trem = 0;
    } else trem -= need;
    i = (PetscInt)DSMCRandBelow(get, rs, (uint32_t)n);
    do j = (PetscInt)DSMCRandBelow(get, rs, (uint32_t)n);
    while (j == i);
    for (PetscInt l = 0; l < d; l++) {
      gv[l] = u[i * d + l] - u[j * d + l];
      g2 += gv[l] * gv[l];
    }
    si = spc[i], sj = spc[j];
    u1 = DSMCRandOpen(get, rs);
    if (u1 * u1 * G2 >= hs->q2[si][sj] * g2) goto next; /* accept with s1_ij |g|/(s1max G) */
    {
      double del[IMMIX_MAXD], gs2, vi2, vj2;
      const double ai = r->a[si][sj], aj = r->a[sj][si];
      gs2 = ImmixDSMCHSWeightedDelta(get, rs, rng, (int)d, gv, g2, del); /* HSD.3 */
      for (PetscInt l = 0; l < d; l++) { /* eq. 2.4 with del = (g.sigma) sigma, as in multi.c */
        u[i * d + l] -= ai * del[l];
        u[j * d + l] += aj * del[l];
      }
      *Elost += r->loss[si][sj] * gs2;
      total++;
      vi2 = Speed2From(u, i, U, d);
      vj2 = Speed2From(u, j, U, d);
      if (DSMCRNG_UNLIKELY(vi2 > v2max || vj2 > v2max)) {
        v2max = PetscMax(v2max, PetscMax(vi2, vj2));
        G2    = 4 * v2max;
        G     = sqrt(G2);
        rate  = pref * G;
      }
    }
  next:
    if (trem <= 0) break;
  }
  return total;
}

double ImmixDSMCSpatialCellCollideHS(const ImmixDSMCSpatialRule *r, const ImmixDSMCSpatialHS *hs, gsl_rng *rng, PetscInt n, double *u, const int *spc, double nbar, double dt, double *theta, double *Elost)
{
  if (r->d == 3) return CellCollideHSD(r, hs, rng, n, u, spc, nbar, dt, theta, Elost, 3);
  if (r->d == 2) return CellCollideHSD(r, hs, rng, n, u, spc, nbar, dt, theta, Elost, 2);
  return CellCollideHSD(r, hs, rng, n, u, spc, nbar, dt, theta, Elost, r->d);
}

/* SD.12 over the cells of the sorted gas; with P the rescaling's sums are added cell by cell */
DSMCRNG_INLINE double HardSpheresCellsD(ImmixDSMCSpatialGas g, PetscReal h, double P[], double *M, const PetscInt d)
{
  const double nbar = (double)g->N / g->nc, dt = ImmixDSMCSpatialFlightTime(h, g->lambda_step) * g->hs.dt_per_tau, w = g->par.theta_tau > 0 ? PetscMin(1.0, h / g->par.theta_tau) : 1.0;
  double       total = 0;

  for (PetscInt c = 0; c < g->nc; c++) {
    const PetscInt n = g->cnt[c], b = g->start[c];
    double         th;
    total += CellCollideHSD(&g->rule, &g->hs, g->rng, n, g->u + b * d, g->spc + b, nbar, dt, &th, &g->Elost, d);
    if (th >= 0) g->theta[c] += w * (th - g->theta[c]); /* diagnostics only */
    g->theta_var += (g->theta[c] - 1) * (g->theta[c] - 1);
    g->theta_nvar++;
    if (P && n >= 1) MomentumAdd(g, b, n, P, M, d);
  }
  return total;
}

static PetscErrorCode CollideHardSpheres(ImmixDSMCSpatialGas g, PetscReal h, PetscReal *ncoll, double P[], double *M)
{
  PetscFunctionBegin;
  if (g->d == 3) *ncoll = HardSpheresCellsD(g, h, P, M, 3);
  else if (g->d == 2) *ncoll = HardSpheresCellsD(g, h, P, M, 2);
  else *ncoll = HardSpheresCellsD(g, h, P, M, g->d);
  PetscFunctionReturn(0);
}

/* SD.2: N_c (N_c - 1)/(2 Nbar_c) sqrt(theta_c) h pairs per cell and step, randomly rounded */
long ImmixDSMCSpatialCellPairs(gsl_rng *rng, PetscBool fixed_rate, PetscInt n, double nbar, double theta, double h)
{
  const double want = fixed_rate ? 0.5 * n * h : n * (n - 1.0) / (2 * nbar) * sqrt(theta) * h;
  long         k    = (long)floor(want);
  if (gsl_rng_uniform(rng) < want - k) k++;
  return k;
}

/* the Maxwell cells of the sorted gas (SD.2, SD.3); with P the rescaling's sums are added
   cell by cell (SD.P1) */
DSMCRNG_INLINE double MaxwellCellsD(ImmixDSMCSpatialGas g, PetscReal h, double P[], double *M, const PetscInt d)
{
  const double nbar = (double)g->N / g->nc, w = g->par.theta_tau > 0 ? PetscMin(1.0, h / g->par.theta_tau) : 1.0;
  double       total = 0;

  for (PetscInt c = 0; c < g->nc; c++) {
    const PetscInt n = g->cnt[c], b = g->start[c];
    double         U[IMMIX_MAXD], th = n < 2 ? -1 : ImmixDSMCSpatialCellMomentsD(&g->rule, n, g->u + b * d, g->spc + b, U, d);
    long           k;
    if (th >= 0) g->theta[c] += w * (th - g->theta[c]);
    g->theta_var += (g->theta[c] - 1) * (g->theta[c] - 1);
    g->theta_nvar++;
    if (n >= 2) {
      k = ImmixDSMCSpatialCellPairs(g->rng, g->par.fixed_rate, n, nbar, g->theta[c], h);
      ImmixDSMCSpatialCellCollide(&g->rule, g->rng, n, g->u + b * d, g->spc + b, k, &g->Elost);
      total += k;
    }
    if (P) MomentumAdd(g, b, n, P, M, d);
  }
  return total;
}

static PetscErrorCode CollideCells(ImmixDSMCSpatialGas g, PetscReal h, PetscReal *ncoll, double P[], double *M)
{
  PetscFunctionBegin;
  if (g->par.kernel == IMMIX_DSMC_KERNEL_HARD_SPHERES) PetscCall(CollideHardSpheres(g, h, ncoll, P, M));
  else if (g->d == 3) *ncoll = MaxwellCellsD(g, h, P, M, 3);
  else if (g->d == 2) *ncoll = MaxwellCellsD(g, h, P, M, 2);
  else *ncoll = MaxwellCellsD(g, h, P, M, g->d);
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixDSMCSpatialGasCollide(ImmixDSMCSpatialGas g, PetscReal h, PetscReal *ncoll)
{
  PetscFunctionBegin;
  Sort(g);
  PetscCall(CollideCells(g, h, ncoll, NULL, NULL));
  PetscFunctionReturn(0);
}

/* SD.3 the global rescaling from the sums P, M: u -= P/M, T = sum m u^2/(d N); the factor
   1/sqrt(T) is left in g->fpend (SD.P1) */
DSMCRNG_INLINE void RescaleFinishD(ImmixDSMCSpatialGas g, const double P[], double M, PetscReal *Tout, const PetscInt d)
{
  const PetscInt N = g->N;
  const double  *m = g->rule.m;
  const int     *spc = g->spc;
  double        *u = g->u, E = 0, T, f, U[IMMIX_MAXD];

  for (PetscInt l = 0; l < d; l++) U[l] = P[l] / M;
  for (PetscInt p = 0; p < N; p++) {
    const double mp = m[spc[p]];
    for (PetscInt l = 0; l < d; l++) {
      const double v = u[p * d + l] - U[l];
      u[p * d + l]   = v;
      E += mp * v * v;
    }
  }
  T = E / (d * N);
  f = 1 / sqrt(T);
  g->fpend = f;
  g->Elost *= f * f;
  *Tout = T;
}

static void RescaleFinish(ImmixDSMCSpatialGas g, const double P[], double M, PetscReal *Tout)
{
  if (g->d == 3) RescaleFinishD(g, P, M, Tout, 3);
  else if (g->d == 2) RescaleFinishD(g, P, M, Tout, 2);
  else RescaleFinishD(g, P, M, Tout, g->d);
}

PetscErrorCode ImmixDSMCSpatialGasRescale(ImmixDSMCSpatialGas g, PetscReal *Tout)
{
  double P[IMMIX_MAXD] = {0}, M = 0;

  PetscFunctionBegin;
  Flush(g);
  MomentumAdd(g, 0, g->N, P, &M, g->d);
  RescaleFinish(g, P, M, Tout);
  Flush(g);
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixDSMCSpatialGasTotals(ImmixDSMCSpatialGas g, PetscReal *M, PetscReal P[], PetscReal *E, PetscReal *Elost)
{
  const PetscInt d = g->d;

  PetscFunctionBegin;
  Flush(g);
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
  Flush(g);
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
  Flush(g);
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

static void Amplitudes(ImmixDSMCSpatialGas g, double a[])
{
  double sums[IMMIX_DSMCS_NSUMS(IMMIX_DSMCS_MAXMODES)] = {0};
  Flush(g);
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
  double    P[IMMIX_MAXD] = {0}, M = 0;

  PetscFunctionBegin;
  StreamSort(g, ImmixDSMCSpatialFlightTime(h, *lambda) / g->v0); /* SD.1 + the sort, SD.P1 */
  g->lambda_step = *lambda; /* the hard-sphere cells' physical time (SD.12) */
  PetscCall(CollideCells(g, h, &nc, P, &M));
  RescaleFinish(g, P, M, &T); /* SD.3, its factor applied by the next pass over u */
  *lambda = log(T) / h;
  *ncoll += nc;
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixDSMCSpatialGasStep(ImmixDSMCSpatialGas g, PetscReal h, PetscReal *lambda, PetscReal *ncoll)
{
  double nc = *ncoll;

  PetscFunctionBegin;
  PetscCall(Step(g, h, lambda, &nc));
  *ncoll = nc;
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

/* the state of one replica between two steps (the gas apart): what a restart needs */
typedef struct {
  ImmixDSMCSpatialGas g;
  int64_t             istep, waved, irun, jnext, n1; /* relaxation steps done, wave imposed, steps and samples since */
  double              lambda, ncoll, Phi, lnT, tau;  /* tau: since the start of the replica */
  double             *cz;                            /* species-1 c_z at the wave (SD.11)   */
} RepState;

static PetscErrorCode RepStateFree(RepState *st)
{
  PetscFunctionBegin;
  PetscCall(ImmixDSMCSpatialGasDestroy(&st->g));
  PetscCall(PetscFree(st->cz));
  PetscCall(PetscMemzero(st, sizeof(*st)));
  PetscFunctionReturn(0);
}

/* the run's slots and checkpoint bookkeeping of this rank */
typedef struct {
  const ImmixDSMCSpatialControl *ctl;
  const ImmixMixture            *mix;
  const ImmixDSMCSpatialParams  *par;
  PetscMPIInt                    rank, size;
  PetscInt                       R, nm, nsamp;
  double                        *status; /* per slot: 0 not started, 1 running, 2 finished */
  double                        *amp, *ffl, *msd, *lam, *nc, *th;
  PetscInt                       cur; /* running slot (-1: none) */
  RepState                      *st;
  PetscLogDouble                 last;
  PetscBool                      fired;
} Slots;

static PetscErrorCode CheckpointWrite(Slots *);
static PetscErrorCode CheckpointRead(Slots *, RepState *);

/* after a step: the testing interruption, a signal, the checkpoint interval */
static PetscErrorCode Poll(Slots *sl, PetscBool *stopped)
{
  const ImmixDSMCSpatialControl *c = sl->ctl;
  PetscLogDouble                 now;

  PetscFunctionBegin;
  *stopped = PETSC_FALSE;
  if (!c) PetscFunctionReturn(0);
  if (c->interrupt_tau > 0 && !sl->fired && sl->st->tau >= c->interrupt_tau * (1 - 1e-12)) {
    sl->fired = PETSC_TRUE;
    *stopped  = PETSC_TRUE;
  }
  if (c->stop && *c->stop) *stopped = PETSC_TRUE;
  if (!c->checkpoint[0]) PetscFunctionReturn(0);
  PetscCall(PetscTime(&now));
  if (*stopped || now - sl->last >= c->interval) PetscCall(CheckpointWrite(sl));
  PetscFunctionReturn(0);
}

/* one replica from its state to the end (or to an interruption): relaxation, the wave,
   samples of the amplitudes and the MSD every `per` steps */
static PetscErrorCode ReplicaAdvance(Slots *sl, PetscInt r, PetscBool *stopped)
{
  const ImmixDSMCSpatialParams *par = sl->par;
  RepState                     *st  = sl->st;
  const PetscInt                nsamp = sl->nsamp, nm = sl->nm;
  const PetscReal               h = par->dt, hr = par->dt_run > 0 ? par->dt_run : par->dt;
  const long                    nequil = (long)llround(par->tau_equil / h), per = (long)llround(par->sample_dt / hr);
  double                       *amp = &sl->amp[r * nm * nsamp], *ffl = &sl->ffl[r * nm * nsamp], *msd = &sl->msd[r * nsamp];
  double                        a[IMMIX_DSMCS_MAXMODES], ff[IMMIX_DSMCS_MAXMODES];
  ImmixDSMCSpatialGas           g = st->g;

  PetscFunctionBegin;
  *stopped = PETSC_FALSE;
  for (;;) {
    PetscBool stepped = PETSC_FALSE;
    if (!st->waved) {
      if (st->istep < nequil) {
        PetscCall(Step(g, h, &st->lambda, &st->ncoll));
        st->istep++;
        st->tau += h;
        stepped = PETSC_TRUE;
      } else {
        g->theta_var  = 0;
        g->theta_nvar = 0;
        PetscCall(ImmixDSMCSpatialGasImposeWave(g));
        PetscCall(PetscMalloc1(g->Nk[0], &st->cz));
        st->n1 = 0;
        for (PetscInt p = 0; p < g->N; p++)
          if (g->spc[p] == 0) st->cz[st->n1++] = g->u[p * g->d] / g->v0;
        st->waved = 1;
      }
    } else if (st->jnext >= nsamp) break;
    else if (st->irun == st->jnext * per) {
      const PetscInt j = (PetscInt)st->jnext;
      Amplitudes(g, a);
      FreeFlight(g, st->cz, (PetscInt)st->n1, st->Phi, ff);
      for (PetscInt n = 0; n < nm; n++) {
        amp[n * nsamp + j] = a[n];
        ffl[n * nsamp + j] = ff[n];
      }
      msd[j] = MSD1(g);
      st->jnext++;
    } else {
      st->Phi += hr;
      PetscCall(Step(g, hr, &st->lambda, &st->ncoll));
      st->lnT += st->lambda * hr;
      st->irun++;
      st->tau += hr;
      stepped = PETSC_TRUE;
    }
    if (stepped) {
      PetscCall(Poll(sl, stopped));
      if (*stopped) PetscFunctionReturn(0);
    }
  }
  sl->lam[r] = nsamp > 1 ? st->lnT / ((nsamp - 1) * per * hr) : 0;
  sl->nc[r]  = st->ncoll;
  sl->th[r]  = g->theta_nvar ? sqrt(g->theta_var / g->theta_nvar) : 0;
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixDSMCSpatialControlSetDefaults(ImmixDSMCSpatialControl *c)
{
  PetscFunctionBegin;
  PetscCall(PetscMemzero(c, sizeof(*c)));
  c->interval = 600;
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixDSMCSpatialRun(MPI_Comm comm, const ImmixMixture *mix0, const ImmixDSMCSpatialParams *par, ImmixDSMCSpatialData *dat)
{
  PetscFunctionBegin;
  PetscCall(ImmixDSMCSpatialRunControlled(comm, mix0, par, NULL, dat));
  PetscFunctionReturn(0);
}

/* the finished replicas to the front of the slot arrays (an interrupted run); returns their number */
static PetscInt CompactFinished(Slots *sl)
{
  const PetscInt ns = sl->nsamp, nm = sl->nm;
  PetscInt       q = 0;
  for (PetscInt r = 0; r < sl->R; r++) {
    if (sl->status[r] != 2) continue;
    if (q != r) {
      memmove(&sl->amp[q * nm * ns], &sl->amp[r * nm * ns], sizeof(double) * nm * ns);
      memmove(&sl->ffl[q * nm * ns], &sl->ffl[r * nm * ns], sizeof(double) * nm * ns);
      memmove(&sl->msd[q * ns], &sl->msd[r * ns], sizeof(double) * ns);
      sl->lam[q] = sl->lam[r];
      sl->th[q]  = sl->th[r];
    }
    q++;
  }
  return q;
}

PetscErrorCode ImmixDSMCSpatialRunControlled(MPI_Comm comm, const ImmixMixture *mix0, const ImmixDSMCSpatialParams *par, const ImmixDSMCSpatialControl *ctl, ImmixDSMCSpatialData *dat)
{
  ImmixMixture   mix;
  const PetscInt R = par->replicas, nm = par->nmodes;
  PetscInt       nsamp, nfin;
  PetscMPIInt    rank, size;
  double        *work, ncoll = 0, thsd = 0, stop_tau = 0, flag[2];
  PetscBool      stopped = PETSC_FALSE;
  PetscLogDouble t0, t1;
  Slots          sl;
  RepState       st;
  const PetscReal hr = par->dt_run > 0 ? par->dt_run : par->dt;

  PetscFunctionBegin;
  PetscCheck(R >= 2, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "dsmc-spatial: error bars need at least 2 replicas, got %" PetscInt_FMT, R);
  PetscCheck(nm >= 1 && nm <= IMMIX_DSMCS_MAXMODES, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "dsmc-spatial: -dsmcs_modes %" PetscInt_FMT " outside [1, %d]", nm, IMMIX_DSMCS_MAXMODES);
  PetscCheck(par->wave != IMMIX_DSMCS_SHEAR || mix0->d >= 2, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "dsmc-spatial: -dsmcs_wave shear needs d >= 2");
  PetscCheck(llround(par->sample_dt / hr) >= 1, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "dsmc-spatial: -dsmcs_sample_dt %g is shorter than the step -dsmcs_dt %g", (double)par->sample_dt, (double)hr);
  PetscCall(MPI_Comm_rank(comm, &rank));
  PetscCall(MPI_Comm_size(comm, &size));
  PetscCall(PetscMemzero(dat, sizeof(*dat)));
  PetscCall(PetscMemzero(&sl, sizeof(sl)));
  PetscCall(PetscMemzero(&st, sizeof(st)));
  PetscCall(Blocks(mix0, par->N, dat->Nk));
  PetscCall(ImmixDSMCSpatialRealisedMixture(mix0, par->N, &mix));
  nsamp = (PetscInt)llround(par->tau_run / par->sample_dt) + 1;
  sl.ctl = ctl, sl.mix = &mix, sl.par = par, sl.rank = rank, sl.size = size, sl.R = R, sl.nm = nm, sl.nsamp = nsamp, sl.cur = -1, sl.st = &st;
  PetscCall(PetscCalloc1(R * nm * nsamp, &sl.amp));
  PetscCall(PetscCalloc1(R * nm * nsamp, &sl.ffl));
  PetscCall(PetscCalloc1(R * nsamp, &sl.msd));
  PetscCall(PetscCalloc5(R, &sl.lam, R, &sl.nc, R, &sl.th, R, &sl.status, R * nm * nsamp, &work));
  PetscCall(PetscTime(&t0));
  sl.last = t0;
  if (ctl && ctl->restart[0]) PetscCall(CheckpointRead(&sl, &st));
  if (ctl && ctl->checkpoint[0]) PetscCall(CheckpointWrite(&sl)); /* an unwritable file fails now, before any work */
  for (PetscInt r = rank; r < R && !stopped; r += size) {
    if (sl.status[r] == 2) continue;
    if (sl.status[r] == 0) {
      PetscCall(ImmixDSMCSpatialGasCreate(&mix, par, par->seed + (unsigned long)r, &st.g));
      sl.status[r] = 1;
    }
    sl.cur = r;
    PetscCall(ReplicaAdvance(&sl, r, &stopped));
    if (stopped) {
      stop_tau = st.tau;
      break;
    }
    sl.status[r] = 2;
    sl.cur       = -1;
    PetscCall(RepStateFree(&st));
    if (ctl && ctl->checkpoint[0]) PetscCall(CheckpointWrite(&sl));
  }
  PetscCall(RepStateFree(&st));
  PetscCall(PetscTime(&t1));
  /* every slot has one owner: the sums are the values, identical for any number of ranks */
  PetscCallMPI(MPI_Allreduce(sl.amp, work, (int)(R * nm * nsamp), MPI_DOUBLE, MPI_SUM, comm));
  PetscCall(PetscArraycpy(sl.amp, work, R * nm * nsamp));
  PetscCallMPI(MPI_Allreduce(sl.ffl, work, (int)(R * nm * nsamp), MPI_DOUBLE, MPI_SUM, comm));
  PetscCall(PetscArraycpy(sl.ffl, work, R * nm * nsamp));
  PetscCallMPI(MPI_Allreduce(sl.msd, work, (int)(R * nsamp), MPI_DOUBLE, MPI_SUM, comm));
  PetscCall(PetscArraycpy(sl.msd, work, R * nsamp));
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, sl.lam, (int)R, MPI_DOUBLE, MPI_SUM, comm));
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, sl.nc, (int)R, MPI_DOUBLE, MPI_SUM, comm));
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, sl.th, (int)R, MPI_DOUBLE, MPI_SUM, comm));
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, sl.status, (int)R, MPI_DOUBLE, MPI_SUM, comm));
  flag[0] = stopped ? 1 : 0, flag[1] = stop_tau;
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, flag, 2, MPI_DOUBLE, MPI_MAX, comm));
  for (PetscInt r = 0; r < R; r++) {
    ncoll += sl.nc[r];
    if (sl.status[r] == 2) thsd += sl.th[r] / R;
  }
  nfin = CompactFinished(&sl);
  dat->complete   = (PetscBool)(nfin == R);
  dat->nrep_total = R;
  dat->stop_tau   = flag[1];
  dat->nsamp      = nsamp;
  dat->nmodes     = nm;
  dat->nrep       = nfin;
  dat->sample_dt  = par->sample_dt;
  for (PetscInt n = 0; n < nm; n++) dat->k[n] = 2 * PETSC_PI * (n + 1) / par->L;
  dat->amp = sl.amp;
  dat->msd = sl.msd;
  dat->ff  = sl.ffl;
  for (PetscInt r = 0; r < PetscMin(nfin, 64); r++) dat->lambda[r] = sl.lam[r];
  dat->lambda_mean           = nfin >= 1 ? gsl_stats_mean(sl.lam, 1, (size_t)nfin) : IMMIX_INF;
  dat->lambda_err            = nfin >= 2 ? gsl_stats_sd(sl.lam, 1, (size_t)nfin) / sqrt((double)nfin) : IMMIX_INF;
  dat->collisions            = ncoll;
  dat->seconds               = t1 - t0;
  dat->collisions_per_second = ncoll / size / PetscMax(t1 - t0, 1e-9);
  dat->min_cell_mean         = (double)par->N / par->ncells;
  dat->theta_sd              = nfin == R ? thsd : (nfin ? thsd * R / nfin : 0);
  PetscCall(PetscFree5(sl.lam, sl.nc, sl.th, sl.status, work));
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
  if (R < 2) PetscFunctionReturn(0); /* an interrupted run with fewer than 2 finished replicas */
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
  *slope = *err = IMMIX_INF;
  if (R < 2) PetscFunctionReturn(0); /* an interrupted run with fewer than 2 finished replicas */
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


/* ---------------------------------------------------------------- checkpoints
   File (one per rank): magic (32 bytes), total length (uint64), body, FNV-1a checksum of body,
   magic and length (ImmixDSMCStream, include/immix/dsmc.h; the scheme of the homogeneous
   DSMC's checkpoints).  Body: ranks, rank, replicas, samples, modes (int64); the parameter
   text (ParamsText, compared line by line on restart); per slot of this rank its status
   and, if started, its samples, results or replica state and the gas (GasSave). */
#define DSMCS_MAGIC "IMMIX-DSMCS-CHECKPOINT-1"
/* the framing, lock and verified read of src/dsmc/checkpoint.c with this format's messages */
static const ImmixCheckpointFormat dsmcs_format = {DSMCS_MAGIC, "dsmc-spatial: ", "dsmc-spatial: ", "checkpoint ", "a dsmc-spatial"};

/* every quantity that changes the results, one "name = value" per line */
static PetscErrorCode ParamsText(const ImmixMixture *mix, const ImmixDSMCSpatialParams *p, char *buf, size_t n)
{
  size_t len = 0;

#define PT(...) \
  do { \
    PetscCall(PetscSNPrintf(buf + len, n - len, __VA_ARGS__)); \
    PetscCall(PetscStrlen(buf, &len)); \
    PetscCheck(len + 1 < n, PETSC_COMM_SELF, PETSC_ERR_PLIB, "dsmc-spatial: parameter text too long"); \
  } while (0)
  PetscFunctionBegin;
  buf[0] = 0;
  PT("kernel = %s\nd = %" PetscInt_FMT "\ns = %" PetscInt_FMT "\n", p->kernel == IMMIX_DSMC_KERNEL_HARD_SPHERES ? "hard_spheres" : "maxwell", mix->d, mix->s);
  for (PetscInt k = 0; k < mix->s; k++) PT("m_%d = %.17g\nx_%d = %.17g\nsigma_%d = %.17g\n", (int)k + 1, (double)mix->m[k], (int)k + 1, (double)mix->x[k], (int)k + 1, (double)mix->sigma[k]);
  for (PetscInt i = 0; i < mix->s; i++)
    for (PetscInt j = i; j < mix->s; j++) PT("alpha_%d%d = %.17g\n", (int)i + 1, (int)j + 1, (double)mix->alpha[i][j]);
  PT("N = %" PetscInt_FMT "\ncells = %" PetscInt_FMT "\nL = %.17g\nreplicas = %" PetscInt_FMT "\n", p->N, p->ncells, (double)p->L, p->replicas);
  PT("dt = %.17g\ndt_run = %.17g\ntau_equil = %.17g\ntau_run = %.17g\nsample_dt = %.17g\n", (double)p->dt, (double)p->dt_run, (double)p->tau_equil, (double)p->tau_run, (double)p->sample_dt);
  PT("wave = %s\nmodes = %" PetscInt_FMT "\namp = %.17g\ntheta_tau = %.17g\nfixed_rate = %d\n", ImmixDSMCSpatialWaves[p->wave], p->nmodes, (double)p->amp, (double)p->theta_tau, (int)p->fixed_rate);
  for (PetscInt k = 0; k < mix->s; k++) PT("T0_%d = %.17g\n", (int)k + 1, (double)p->T0[k]);
  PT("seed = %lu\n", p->seed);
#undef PT
  PetscFunctionReturn(0);
}

static PetscErrorCode GasSave(ImmixDSMCSpatialGas g, ImmixDSMCStream *st)
{
  int64_t v[2] = {g->theta_nvar, (int64_t)gsl_rng_size(g->rng)};

  PetscFunctionBegin;
  Flush(g); /* the saved gas is the rescaled one (SD.P1) */
  PetscCall(ImmixDSMCStreamWrite(st, g->z, sizeof(double) * g->N));
  PetscCall(ImmixDSMCStreamWrite(st, g->u, sizeof(double) * g->N * g->d));
  PetscCall(ImmixDSMCStreamWrite(st, g->dz, sizeof(double) * g->N));
  PetscCall(ImmixDSMCStreamWrite(st, g->spc, sizeof(int) * g->N));
  PetscCall(ImmixDSMCStreamWrite(st, g->theta, sizeof(double) * g->nc));
  PetscCall(ImmixDSMCStreamWrite(st, &g->Elost, sizeof(double)));
  PetscCall(ImmixDSMCStreamWrite(st, &g->theta_var, sizeof(double)));
  PetscCall(ImmixDSMCStreamWrite(st, v, sizeof(v)));
  PetscCall(ImmixDSMCStreamWrite(st, gsl_rng_state(g->rng), gsl_rng_size(g->rng)));
  PetscFunctionReturn(0);
}

static PetscErrorCode GasLoad(ImmixDSMCSpatialGas g, ImmixDSMCStream *st)
{
  int64_t v[2];

  PetscFunctionBegin;
  PetscCall(ImmixDSMCStreamRead(st, g->z, sizeof(double) * g->N));
  PetscCall(ImmixDSMCStreamRead(st, g->u, sizeof(double) * g->N * g->d));
  PetscCall(ImmixDSMCStreamRead(st, g->dz, sizeof(double) * g->N));
  PetscCall(ImmixDSMCStreamRead(st, g->spc, sizeof(int) * g->N));
  PetscCall(ImmixDSMCStreamRead(st, g->theta, sizeof(double) * g->nc));
  PetscCall(ImmixDSMCStreamRead(st, &g->Elost, sizeof(double)));
  PetscCall(ImmixDSMCStreamRead(st, &g->theta_var, sizeof(double)));
  PetscCall(ImmixDSMCStreamRead(st, v, sizeof(v)));
  PetscCheck(v[1] == (int64_t)gsl_rng_size(g->rng), PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "dsmc-spatial: checkpoint %s: generator state of %lld bytes, this build's has %lld", st->name, (long long)v[1], (long long)gsl_rng_size(g->rng));
  g->theta_nvar = (long)v[0];
  g->fpend      = 1;
  PetscCall(ImmixDSMCStreamRead(st, gsl_rng_state(g->rng), gsl_rng_size(g->rng)));
  PetscFunctionReturn(0);
}

static PetscErrorCode CheckpointName(const Slots *sl, const char base[], char name[], size_t n)
{
  PetscFunctionBegin;
  PetscCall(ImmixCheckpointName(base, sl->size, sl->rank, name, n));
  PetscFunctionReturn(0);
}

/* the scalars of a running replica, in one order for save and load */
static PetscErrorCode RepStateIO(ImmixDSMCStream *st, PetscBool w, RepState *s)
{
  int64_t i[5] = {s->istep, s->waved, s->irun, s->jnext, s->n1};
  double  x[5] = {s->lambda, s->ncoll, s->Phi, s->lnT, s->tau};

  PetscFunctionBegin;
  if (w) {
    PetscCall(ImmixDSMCStreamWrite(st, i, sizeof(i)));
    PetscCall(ImmixDSMCStreamWrite(st, x, sizeof(x)));
    if (s->waved) PetscCall(ImmixDSMCStreamWrite(st, s->cz, sizeof(double) * s->n1));
    PetscFunctionReturn(0);
  }
  PetscCall(ImmixDSMCStreamRead(st, i, sizeof(i)));
  PetscCall(ImmixDSMCStreamRead(st, x, sizeof(x)));
  s->istep = i[0], s->waved = i[1], s->irun = i[2], s->jnext = i[3], s->n1 = i[4];
  s->lambda = x[0], s->ncoll = x[1], s->Phi = x[2], s->lnT = x[3], s->tau = x[4];
  if (s->waved) {
    PetscCheck(s->n1 >= 0 && s->n1 <= s->g->Nk[0], PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "dsmc-spatial: checkpoint %s is inconsistent (%lld species-1 velocities)", st->name, (long long)s->n1);
    PetscCall(PetscMalloc1(s->n1 + 1, &s->cz));
    PetscCall(ImmixDSMCStreamRead(st, s->cz, sizeof(double) * s->n1));
  }
  PetscFunctionReturn(0);
}

static PetscErrorCode SlotsIO(Slots *sl, ImmixDSMCStream *st, PetscBool w)
{
  const PetscInt ns = sl->nsamp, nm = sl->nm;

  PetscFunctionBegin;
  for (PetscInt r = sl->rank; r < sl->R; r += sl->size) {
    int64_t status = (int64_t)sl->status[r];
    if (w) PetscCall(ImmixDSMCStreamWrite(st, &status, sizeof(status)));
    else {
      PetscCall(ImmixDSMCStreamRead(st, &status, sizeof(status)));
      PetscCheck(status >= 0 && status <= 2, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "dsmc-spatial: checkpoint %s is inconsistent (replica %d has status %d)", st->name, (int)r, (int)status);
      sl->status[r] = (double)status;
    }
    if (status == 0) continue;
    if (w) {
      PetscCall(ImmixDSMCStreamWrite(st, &sl->amp[r * nm * ns], sizeof(double) * nm * ns));
      PetscCall(ImmixDSMCStreamWrite(st, &sl->ffl[r * nm * ns], sizeof(double) * nm * ns));
      PetscCall(ImmixDSMCStreamWrite(st, &sl->msd[r * ns], sizeof(double) * ns));
    } else {
      PetscCall(ImmixDSMCStreamRead(st, &sl->amp[r * nm * ns], sizeof(double) * nm * ns));
      PetscCall(ImmixDSMCStreamRead(st, &sl->ffl[r * nm * ns], sizeof(double) * nm * ns));
      PetscCall(ImmixDSMCStreamRead(st, &sl->msd[r * ns], sizeof(double) * ns));
    }
    if (status == 2) {
      double v[3] = {sl->lam[r], sl->nc[r], sl->th[r]};
      if (w) PetscCall(ImmixDSMCStreamWrite(st, v, sizeof(v)));
      else {
        PetscCall(ImmixDSMCStreamRead(st, v, sizeof(v)));
        sl->lam[r] = v[0], sl->nc[r] = v[1], sl->th[r] = v[2];
      }
      continue;
    }
    if (w) {
      PetscCheck(r == sl->cur && sl->st->g, PETSC_COMM_SELF, PETSC_ERR_PLIB, "dsmc-spatial: inconsistent replica state");
      PetscCall(RepStateIO(st, PETSC_TRUE, sl->st));
      PetscCall(GasSave(sl->st->g, st));
    } else {
      PetscCheck(sl->cur < 0, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "dsmc-spatial: checkpoint %s is inconsistent (two running replicas)", st->name);
      PetscCall(ImmixDSMCSpatialGasCreate(sl->mix, sl->par, sl->par->seed + (unsigned long)r, &sl->st->g));
      sl->cur = r;
      PetscCall(RepStateIO(st, PETSC_FALSE, sl->st));
      PetscCall(GasLoad(sl->st->g, st));
    }
  }
  PetscFunctionReturn(0);
}

static PetscErrorCode Body(Slots *sl, ImmixDSMCStream *st)
{
  int64_t hdr[5] = {sl->size, sl->rank, sl->R, sl->nsamp, sl->nm}, tl;
  char    text[4096];
  size_t  n;

  PetscFunctionBegin;
  PetscCall(ParamsText(sl->mix, sl->par, text, sizeof(text)));
  PetscCall(PetscStrlen(text, &n));
  tl = (int64_t)n;
  PetscCall(ImmixDSMCStreamWrite(st, hdr, sizeof(hdr)));
  PetscCall(ImmixDSMCStreamWrite(st, &tl, sizeof(tl)));
  PetscCall(ImmixDSMCStreamWrite(st, text, n));
  PetscCall(SlotsIO(sl, st, PETSC_TRUE));
  PetscFunctionReturn(0);
}

static PetscErrorCode BodyOf(void *sl, ImmixDSMCStream *st)
{
  PetscFunctionBegin;
  PetscCall(Body((Slots *)sl, st));
  PetscFunctionReturn(0);
}

/* a new FILE.tmpXXXXXX, fsync'd, renamed over FILE: a failure leaves the last good checkpoint */
static PetscErrorCode CheckpointWrite(Slots *sl)
{
  char name[PETSC_MAX_PATH_LEN];

  PetscFunctionBegin;
  PetscCall(CheckpointName(sl, sl->ctl->checkpoint, name, sizeof(name)));
  PetscCall(ImmixCheckpointWrite(&dsmcs_format, name, BodyOf, sl));
  PetscCall(PetscTime(&sl->last));
  PetscFunctionReturn(0);
}

static PetscErrorCode ParseBody(void *ctx, ImmixDSMCStream *st)
{
  Slots      *sl   = (Slots *)ctx;
  const char *name = st->name;
  int64_t     hdr[5], tl;
  char        text[4096], mine[4096], la[256], lb[256];

  PetscFunctionBegin;
  PetscCall(ImmixDSMCStreamRead(st, hdr, sizeof(hdr)));
  if (hdr[0] != sl->size) {
    if (hdr[0] == 1) SETERRQ(PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "dsmc-spatial: checkpoint %s was written by 1 rank, this run has %d: restart on 1 rank", name, (int)sl->size);
    SETERRQ(PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "dsmc-spatial: checkpoint %s was written by %d ranks, this run has %d: restart on %d ranks", name, (int)hdr[0], (int)sl->size, (int)hdr[0]);
  }
  PetscCheck(hdr[1] == sl->rank, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "dsmc-spatial: checkpoint %s was written by rank %d, not %d (renamed files?)", name, (int)hdr[1], (int)sl->rank);
  PetscCall(ImmixDSMCStreamRead(st, &tl, sizeof(tl)));
  PetscCheck(tl >= 0 && tl < (int64_t)sizeof(text), PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "dsmc-spatial: checkpoint %s has an unexpected layout", name);
  PetscCall(ImmixDSMCStreamRead(st, text, (size_t)tl));
  text[tl] = 0;
  PetscCall(ParamsText(sl->mix, sl->par, mine, sizeof(mine)));
  ImmixCheckpointTextDiff(text, mine, la, lb, sizeof(la));
  PetscCheck(!la[0] && !lb[0], PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "dsmc-spatial: checkpoint %s was written with %s, this run has %s; restart with the parameters of the original run", name, la[0] ? la : "(nothing)", lb[0] ? lb : "(nothing)");
  PetscCheck(hdr[2] == sl->R && hdr[3] == sl->nsamp && hdr[4] == sl->nm, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "dsmc-spatial: checkpoint %s holds %d replicas of %d samples of %d modes, this run %d of %d of %d", name, (int)hdr[2], (int)hdr[3], (int)hdr[4], (int)sl->R, (int)sl->nsamp, (int)sl->nm);
  PetscCall(SlotsIO(sl, st, PETSC_FALSE));
  PetscFunctionReturn(0);
}

/* the whole file's length and checksum are verified before anything is parsed (ImmixCheckpointRead) */
static PetscErrorCode CheckpointRead(Slots *sl, RepState *rs)
{
  char           name[PETSC_MAX_PATH_LEN];
  FILE          *fp;
  PetscErrorCode ierr;

  PetscFunctionBegin;
  (void)rs;
  PetscCall(CheckpointName(sl, sl->ctl->restart, name, sizeof(name)));
  fp = fopen(name, "rb");
  if (!fp) {
    const int err = errno;
    PetscCheck(!(sl->size > 1 && access(sl->ctl->restart, R_OK) == 0), PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "dsmc-spatial: checkpoint %s was written by 1 rank, this run has %d: restart on 1 rank", sl->ctl->restart, (int)sl->size);
    SETERRQ(PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "dsmc-spatial: cannot open the checkpoint %s: %s", name, strerror(err));
  }
  ierr = ImmixCheckpointRead(&dsmcs_format, fp, name, ParseBody, sl);
  fclose(fp);
  PetscCall(ierr);
  PetscFunctionReturn(0);
}
