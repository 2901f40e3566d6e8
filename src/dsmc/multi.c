/* DSMC of the HCS of s species (include/immix/dsmc_multi.h). */
#include <immix/dsmc_multi.h>
#include <gsl/gsl_rng.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_statistics_double.h>

PetscErrorCode ImmixDSMCMultiParamsSetDefaults(ImmixDSMCMultiParams *p)
{
  PetscFunctionBegin;
  p->N          = 20000;
  p->replicas   = 8;
  p->tau_equil  = 50;
  p->tau_sample = 200;
  p->sample_dt  = 0.5;
  p->seed       = 1;
  PetscFunctionReturn(0);
}

static PetscErrorCode Blocks(const ImmixMixture *mix, PetscInt N, PetscInt Nk[])
{
  PetscInt used = 0;

  PetscFunctionBegin;
  for (PetscInt k = 0; k < mix->s - 1; k++) {
    Nk[k] = (PetscInt)llround(mix->x[k] * N);
    used += Nk[k];
  }
  Nk[mix->s - 1] = N - used;
  for (PetscInt k = 0; k < mix->s; k++) PetscCheck(Nk[k] >= (mix->x[k] > 0 ? 1 : 0) && Nk[k] >= 0, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "species %" PetscInt_FMT ": round(x N) = %" PetscInt_FMT " particles with x = %g, N = %" PetscInt_FMT "; raise N", k + 1, Nk[k], (double)mix->x[k], N);
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixDSMCMultiRealisedMixture(const ImmixMixture *mix, PetscInt N, ImmixMixture *out)
{
  PetscInt Nk[IMMIX_MAXS];

  PetscFunctionBegin;
  PetscCall(Blocks(mix, N, Nk));
  *out = *mix;
  for (PetscInt k = 0; k < mix->s; k++) out->x[k] = (PetscReal)Nk[k] / N;
  if (mix->s == 2) out->x1 = out->x[0];
  PetscCall(ImmixMixtureSetUp(out));
  PetscFunctionReturn(0);
}

typedef struct {
  PetscInt  N, d, s;
  PetscInt *spc;  /* species of each particle              */
  double   *v;    /* N x d velocities (scaled, T = 1)       */
  double    m[IMMIX_MAXS], a[IMMIX_MAXS][IMMIX_MAXS]; /* masses; a_ij = mu_ji (1 + alpha_ij), eq. 2.4 */
  gsl_rng  *rng;
} Gas;

/* one collision of a uniformly drawn pair (seed eq. 2.4) */
static inline void Collide(Gas *g)
{
  const PetscInt d = g->d;
  PetscInt       i = (PetscInt)gsl_rng_uniform_int(g->rng, (unsigned long)g->N), j;
  double         sig[IMMIX_MAXD], sg = 0, *vi, *vj, ai, aj;
  do j = (PetscInt)gsl_rng_uniform_int(g->rng, (unsigned long)g->N);
  while (j == i);
  if (d == 2) gsl_ran_dir_2d(g->rng, &sig[0], &sig[1]);
  else if (d == 3) gsl_ran_dir_3d(g->rng, &sig[0], &sig[1], &sig[2]);
  else gsl_ran_dir_nd(g->rng, (size_t)d, sig);
  vi = g->v + i * d;
  vj = g->v + j * d;
  for (PetscInt k = 0; k < d; k++) sg += sig[k] * (vi[k] - vj[k]);
  ai = g->a[g->spc[i]][g->spc[j]] * sg; /* mu_ji (1 + alpha_ij) (sigma.g) */
  aj = g->a[g->spc[j]][g->spc[i]] * sg;
  for (PetscInt k = 0; k < d; k++) {
    vi[k] -= ai * sig[k];
    vj[k] += aj * sig[k];
  }
}

/* remove the total momentum and rescale to T = 1; returns the temperature before */
static double Rescale(Gas *g)
{
  const PetscInt d = g->d;
  double         P[IMMIX_MAXD] = {0}, M = 0, E = 0, f;
  for (PetscInt i = 0; i < g->N; i++) {
    M += g->m[g->spc[i]];
    for (PetscInt k = 0; k < d; k++) P[k] += g->m[g->spc[i]] * g->v[i * d + k];
  }
  for (PetscInt i = 0; i < g->N; i++)
    for (PetscInt k = 0; k < d; k++) {
      g->v[i * d + k] -= P[k] / M;
      E += 0.5 * g->m[g->spc[i]] * g->v[i * d + k] * g->v[i * d + k];
    }
  f = 2 * E / (d * g->N); /* T */
  for (PetscInt i = 0; i < g->N * d; i++) g->v[i] /= sqrt(f);
  return f;
}

/* per-species T_k/T and <V^4>_k (T = 1 after Rescale) */
static void Sample(const Gas *g, const PetscInt Nk[], double T[], double V4[])
{
  const PetscInt d = g->d;
  for (PetscInt k = 0; k < g->s; k++) T[k] = V4[k] = 0;
  for (PetscInt i = 0; i < g->N; i++) {
    double v2 = 0;
    for (PetscInt k = 0; k < d; k++) v2 += g->v[i * d + k] * g->v[i * d + k];
    T[g->spc[i]] += g->m[g->spc[i]] * v2;
    V4[g->spc[i]] += v2 * v2;
  }
  for (PetscInt k = 0; k < g->s; k++)
    if (Nk[k]) {
      T[k] /= d * Nk[k];
      V4[k] /= Nk[k];
    }
}

/* one replica: time averages of T_k, Lambda4_k and lambda */
static PetscErrorCode Replica(const ImmixMixture *mix, const ImmixDSMCMultiParams *par, const PetscInt Nk[], unsigned long seed, double T[], double L4[], double *lambda)
{
  Gas            g;
  const PetscInt s = mix->s, d = mix->d;
  PetscInt       c = 0, nsamp = 0;
  const long     per = (long)llround(par->sample_dt * par->N / 2), nequil = (long)llround(par->tau_equil / par->sample_dt), nsample = (long)llround(par->tau_sample / par->sample_dt);
  double         Tk[IMMIX_MAXS], V4[IMMIX_MAXS], lnT = 0, v02 = 2.0 / mix->mbar;

  PetscFunctionBegin;
  PetscCheck(per >= 1 && nsample >= 1, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "dsmc: sampling interval %g and length %g give no sample", (double)par->sample_dt, (double)par->tau_sample);
  g.N = par->N;
  g.d = d;
  g.s = s;
  for (PetscInt i = 0; i < s; i++) {
    g.m[i] = mix->m[i];
    for (PetscInt j = 0; j < s; j++) g.a[i][j] = ImmixMomentumFactor(mix, i, j);
  }
  PetscCall(PetscMalloc1(g.N, &g.spc));
  PetscCall(PetscMalloc1(g.N * d, &g.v));
  g.rng = gsl_rng_alloc(gsl_rng_taus2);
  PetscCheck(g.rng, PETSC_COMM_SELF, PETSC_ERR_MEM, "dsmc: no random number generator");
  gsl_rng_set(g.rng, seed);
  for (PetscInt k = 0; k < s; k++)
    for (PetscInt n = 0; n < Nk[k]; n++, c++) {
      g.spc[c] = k;
      for (PetscInt l = 0; l < d; l++) g.v[c * d + l] = gsl_ran_gaussian_ziggurat(g.rng, 1.0 / sqrt(g.m[k])); /* Maxwellian, T_k = 1 */
    }
  for (PetscInt k = 0; k < s; k++) T[k] = L4[k] = 0;
  (void)Rescale(&g);
  for (long b = 0; b < nequil + nsample; b++) {
    double Tb;
    for (long n = 0; n < per; n++) Collide(&g);
    Tb = Rescale(&g); /* T after 2 per/N collisions per particle, from T = 1 */
    if (b < nequil) continue;
    lnT += log(Tb);
    Sample(&g, Nk, Tk, V4);
    for (PetscInt k = 0; k < s; k++) {
      T[k] += Tk[k];
      L4[k] += mix->x[k] * V4[k] / (v02 * v02);
    }
    nsamp++;
  }
  for (PetscInt k = 0; k < s; k++) {
    T[k] /= nsamp;
    L4[k] /= nsamp;
  }
  *lambda = lnT / (nsamp * 2.0 * per / par->N);
  gsl_rng_free(g.rng);
  PetscCall(PetscFree(g.spc));
  PetscCall(PetscFree(g.v));
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixDSMCMultiRun(const ImmixMixture *mix0, const ImmixDSMCMultiParams *par, ImmixDSMCMultiStats *st)
{
  ImmixMixture   mix;
  const PetscInt R = par->replicas, s = mix0->s;
  double        *T, *L4, *lam;
  PetscLogDouble t0, t1;

  PetscFunctionBegin;
  PetscCheck(R >= 2, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "dsmc: error bars need at least 2 replicas, got %" PetscInt_FMT, R);
  PetscCheck(par->N >= 2 * s, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "dsmc: N = %" PetscInt_FMT " particles are too few for %" PetscInt_FMT " species", par->N, s);
  PetscCall(PetscMemzero(st, sizeof(*st)));
  PetscCall(Blocks(mix0, par->N, st->Nk));
  PetscCall(ImmixDSMCMultiRealisedMixture(mix0, par->N, &mix));
  PetscCall(PetscMalloc3(R * s, &T, R * s, &L4, R, &lam));
  PetscCall(PetscTime(&t0));
  for (PetscInt r = 0; r < R; r++) {
    double Tr[IMMIX_MAXS], Lr[IMMIX_MAXS];
    PetscCall(Replica(&mix, par, st->Nk, par->seed + (unsigned long)r, Tr, Lr, &lam[r]));
    for (PetscInt k = 0; k < s; k++) {
      T[k * R + r]  = Tr[k];
      L4[k * R + r] = Lr[k];
    }
  }
  PetscCall(PetscTime(&t1));
  st->s    = s;
  st->nrep = R;
  for (PetscInt k = 0; k < s; k++) {
    st->T[k]           = gsl_stats_mean(&T[k * R], 1, (size_t)R);
    st->T_err[k]       = gsl_stats_sd(&T[k * R], 1, (size_t)R) / sqrt((double)R);
    st->Lambda4[k]     = gsl_stats_mean(&L4[k * R], 1, (size_t)R);
    st->Lambda4_err[k] = gsl_stats_sd(&L4[k * R], 1, (size_t)R) / sqrt((double)R);
  }
  st->lambda                = gsl_stats_mean(lam, 1, (size_t)R);
  st->lambda_err            = gsl_stats_sd(lam, 1, (size_t)R) / sqrt((double)R);
  st->collisions_per_second = R * (par->tau_equil + par->tau_sample) * par->N / 2 / (t1 - t0);
  PetscCall(PetscFree3(T, L4, lam));
  PetscFunctionReturn(0);
}
