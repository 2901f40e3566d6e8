/* DSMC of the HCS of s species (include/immix/dsmc_multi.h). */
#include <immix/dsmc_multi.h>
#include <gsl/gsl_rng.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_statistics_double.h>
#include <gsl/gsl_sf_gamma.h>
#include <gsl/gsl_fit.h>
#include "dsmcrng.h"
#include "hsrate.h"


PetscErrorCode ImmixDSMCMultiParamsSetDefaults(ImmixDSMCMultiParams *p)
{
  PetscFunctionBegin;
  p->N          = 20000;
  p->replicas   = 8;
  p->tau_equil  = 50;
  p->tau_sample = 200;
  p->sample_dt  = 0.5;
  p->seed       = 1;
  p->kernel     = IMMIX_DSMC_KERNEL_MAXWELL;
  p->hs_sigma   = IMMIX_DSMC_HS_SIGMA_WEIGHTED;
  p->msd_window = 0;
  p->check      = PETSC_FALSE;
  p->comm       = PETSC_COMM_SELF;
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixDSMCMultiSpeciesCounts(const ImmixMixture *mix, PetscInt N, PetscInt Nk[])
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
  PetscCall(ImmixDSMCMultiSpeciesCounts(mix, N, Nk));
  *out = *mix;
  for (PetscInt k = 0; k < mix->s; k++) out->x[k] = (PetscReal)Nk[k] / N;
  if (mix->s == 2) out->x1 = out->x[0];
  PetscCall(ImmixMixtureSetUp(out));
  PetscFunctionReturn(0);
}

typedef struct {
  PetscInt  N, d, s;
  PetscInt *spc;  /* species of each particle              */
  uint8_t  *sp8;  /* the same as bytes, for the collision loop */
  PetscInt  start[IMMIX_MAXS], Nk[IMMIX_MAXS]; /* species k at [start_k, start_k + N_k) */
  double   *v;    /* N x d velocities (scaled, T = 1)       */
  double    m[IMMIX_MAXS], a[IMMIX_MAXS][IMMIX_MAXS]; /* masses; a_ij = mu_ji (1 + alpha_ij), eq. 2.4 */
  gsl_rng  *rng;
} Gas;

/* n collisions of uniformly drawn pairs (seed eq. 2.4), pipelined and prefetched as the binary
   loop (dsmcrng.h DrawN): draws i, j (j != i), sigma per collision in that order */
DSMCRNG_INLINE void CollideLoop(Gas *g, long n, const int D)
{
  DSMCRngGet     get = (DSMCRngGet)g->rng->type->get;
  void          *st  = g->rng->state;
  double        *v   = g->v;
  const uint8_t *sp  = g->sp8;
  const uint32_t N   = (uint32_t)g->N;
  DrawBlock      blk[2];
  unsigned       cur = 0, nb = (unsigned)PetscMin((long)DSMC_BLOCK, n);
  long           left = n - nb;

  DrawN(get, st, g->rng, N, D, nb, &blk[0]);
  for (unsigned c = 0; c < nb; c++) Prefetch(v, D, &blk[0], c);
  while (nb) {
    const DrawBlock *b  = &blk[cur];
    DrawBlock       *bn = &blk[cur ^ 1];
    const unsigned   nn = (unsigned)PetscMin((long)DSMC_BLOCK, left);
    DrawN(get, st, g->rng, N, D, nn, bn);
    left -= nn;
    for (unsigned c = 0; c < nb; c++) {
      const uint32_t i = b->i[c], j = b->j[c];
      const double  *sg = b->sg + c * D;
      double        *vi = v + (size_t)i * D, *vj = v + (size_t)j * D, gs = 0;
      if (c < nn) Prefetch(v, D, bn, c);
      for (int k = 0; k < D; k++) gs += sg[k] * (vi[k] - vj[k]);
      const double ai = g->a[sp[i]][sp[j]] * gs; /* mu_ji (1 + alpha_ij) (sigma.g) */
      const double aj = g->a[sp[j]][sp[i]] * gs;
      for (int k = 0; k < D; k++) {
        vi[k] -= ai * sg[k];
        vj[k] += aj * sg[k];
      }
    }
    nb = nn;
    cur ^= 1;
  }
}

static void CollideMany(Gas *g, long n)
{
  if (n <= 0) return;
  if (g->d == 3) CollideLoop(g, n, 3);
  else if (g->d == 2) CollideLoop(g, n, 2);
  else CollideLoop(g, n, (int)g->d);
}

/* the per-species sums of a sample: T_k += m_k v^2, V4_k += v^4; SampleFinish divides */
static inline void SampleAdd(const Gas *g, PetscInt sp, double v2, double T[], double V4[])
{
  T[sp] += g->m[sp] * v2;
  V4[sp] += v2 * v2;
}

static void SampleFinish(const Gas *g, const PetscInt Nk[], double T[], double V4[])
{
  for (PetscInt k = 0; k < g->s; k++)
    if (Nk[k]) {
      T[k] /= g->d * Nk[k];
      V4[k] /= Nk[k];
    }
}

/* per-species T_k/T and <V^4>_k (T = 1 after Rescale) */
static void Sample(const Gas *g, const PetscInt Nk[], double T[], double V4[])
{
  const PetscInt d = g->d;
  for (PetscInt k = 0; k < g->s; k++) T[k] = V4[k] = 0;
  for (PetscInt i = 0; i < g->N; i++) {
    double v2 = 0;
    for (PetscInt k = 0; k < d; k++) v2 += g->v[i * d + k] * g->v[i * d + k];
    SampleAdd(g, g->sp8[i], v2, T, V4);
  }
  SampleFinish(g, Nk, T, V4);
}

/* remove the total momentum and rescale to T = 1; returns the temperature before.  Two
   passes over the species' blocks of particles (GasCreate stores species k at
   [start_k, start_k + N_k); the Maxwell kernel never reorders them): the first sums P and
   sum m v^2 (the peculiar energy is sum m v^2 - P^2/M), the second shifts and scales and,
   with T != NULL, sums the per-species T_k/T and <V^4>_k of the rescaled velocities (the
   sample of Sample, in the same pass).  Accumulators are per block (no store per particle). */
static inline double RescaleSampleD(Gas *g, const PetscInt Nk[], double T[], double V4[], const int D)
{
  double P[IMMIX_MAXD] = {0}, M = 0, E2 = 0, P2 = 0, f, c, U[IMMIX_MAXD];
  for (PetscInt sp = 0; sp < g->s; sp++) {
    const double  m = g->m[sp];
    const double *v = g->v + (size_t)g->start[sp] * D;
    double        p[IMMIX_MAXD] = {0}, e2 = 0;
    for (PetscInt i = 0; i < g->Nk[sp]; i++, v += D)
      for (int k = 0; k < D; k++) {
        p[k] += v[k];
        e2 += v[k] * v[k];
      }
    M += m * g->Nk[sp];
    E2 += m * e2;
    for (int k = 0; k < D; k++) P[k] += m * p[k];
  }
  for (int k = 0; k < D; k++) {
    U[k] = P[k] / M;
    P2 += P[k] * U[k];
  }
  f = (E2 - P2) / (D * g->N); /* T = 2 E/(d N), E = (sum m v^2 - P^2/M)/2 */
  c = 1 / sqrt(f);
  for (PetscInt sp = 0; sp < g->s; sp++) {
    double *v = g->v + (size_t)g->start[sp] * D, t2 = 0, t4 = 0;
    for (PetscInt i = 0; i < g->Nk[sp]; i++, v += D) {
      double v2 = 0;
      for (int k = 0; k < D; k++) {
        v[k] = (v[k] - U[k]) * c;
        v2 += v[k] * v[k];
      }
      t2 += v2;
      t4 += v2 * v2;
    }
    if (T) {
      T[sp]  = Nk[sp] ? g->m[sp] * t2 / (D * Nk[sp]) : 0;
      V4[sp] = Nk[sp] ? t4 / Nk[sp] : 0;
    }
  }
  return f;
}

static double RescaleSample(Gas *g, const PetscInt Nk[], double T[], double V4[])
{
  if (g->d == 3) return RescaleSampleD(g, Nk, T, V4, 3);
  if (g->d == 2) return RescaleSampleD(g, Nk, T, V4, 2);
  return RescaleSampleD(g, Nk, T, V4, (int)g->d);
}

static double Rescale(Gas *g)
{
  return RescaleSample(g, NULL, NULL, NULL);
}

/* one replica's time averages */
typedef struct {
  double T[IMMIX_MAXS], L4[IMMIX_MAXS], a2[IMMIX_MAXS], D[IMMIX_MAXS];
  double lambda, rate;
  double pc; /* hard spheres at phi > 0: collisional pressure p_c/(nT) from the virial (docs/enskog.md E.5) */
} ReplicaResult;

/* a2 = d <V^4>/((d+2) <V^2>^2) - 1 from the time averages of T_k = m_k <V^2>_k/d and <V^4>_k */
static double FourthCumulant(PetscInt d, double m, double Tk, double V4)
{
  const double V2 = d * Tk / m;
  return d * V4 / ((d + 2) * V2 * V2) - 1;
}

/* N particles in species blocks, Maxwellian at T_k = 1, then zero momentum and T = 1 */
static PetscErrorCode GasCreate(const ImmixMixture *mix, PetscInt N, const PetscInt Nk[], unsigned long seed, Gas *g)
{
  const PetscInt s = mix->s, d = mix->d;
  PetscInt       c = 0;

  PetscFunctionBegin;
  g->N = N;
  g->d = d;
  g->s = s;
  for (PetscInt i = 0; i < s; i++) {
    g->m[i] = mix->m[i];
    for (PetscInt j = 0; j < s; j++) g->a[i][j] = ImmixMomentumFactor(mix, i, j);
  }
  PetscCall(PetscMalloc1(g->N, &g->spc));
  PetscCall(PetscMalloc1(g->N, &g->sp8));
  PetscCall(PetscMalloc1(g->N * d, &g->v));
  g->rng = gsl_rng_alloc(gsl_rng_taus2);
  PetscCheck(g->rng, PETSC_COMM_SELF, PETSC_ERR_MEM, "dsmc: no random number generator");
  gsl_rng_set(g->rng, seed);
  for (PetscInt k = 0; k < s; k++) {
    g->start[k] = c;
    g->Nk[k]    = Nk[k];
    for (PetscInt n = 0; n < Nk[k]; n++, c++) {
      g->spc[c] = k;
      g->sp8[c] = (uint8_t)k;
      for (PetscInt l = 0; l < d; l++) g->v[c * d + l] = gsl_ran_gaussian_ziggurat(g->rng, 1.0 / sqrt(g->m[k])); /* Maxwellian, T_k = 1 */
    }
  }
  (void)Rescale(g);
  PetscFunctionReturn(0);
}

static PetscErrorCode GasDestroy(Gas *g)
{
  PetscFunctionBegin;
  gsl_rng_free(g->rng);
  PetscCall(PetscFree(g->spc));
  PetscCall(PetscFree(g->sp8));
  PetscCall(PetscFree(g->v));
  PetscFunctionReturn(0);
}

/* Maxwell kernel, one replica: time averages of T_k, Lambda4_k, a2_k and lambda */
static PetscErrorCode ReplicaMaxwell(const ImmixMixture *mix, const ImmixDSMCMultiParams *par, const PetscInt Nk[], unsigned long seed, ReplicaResult *res)
{
  Gas            g;
  const PetscInt s = mix->s, d = mix->d;
  PetscInt       nsamp = 0;
  const long     per = (long)llround(par->sample_dt * par->N / 2), nequil = (long)llround(par->tau_equil / par->sample_dt), nsample = (long)llround(par->tau_sample / par->sample_dt);
  double         Tk[IMMIX_MAXS], V4[IMMIX_MAXS], V4avg[IMMIX_MAXS], lnT = 0, v02 = 2.0 / mix->mbar;

  PetscFunctionBegin;
  PetscCheck(per >= 1 && nsample >= 1, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "dsmc: sampling interval %g and length %g give no sample", (double)par->sample_dt, (double)par->tau_sample);
  PetscCall(GasCreate(mix, par->N, Nk, seed, &g));
  for (PetscInt k = 0; k < s; k++) res->T[k] = res->L4[k] = V4avg[k] = res->D[k] = 0;
  for (long b = 0; b < nequil + nsample; b++) {
    double Tb;
    CollideMany(&g, per);
    Tb = RescaleSample(&g, Nk, b < nequil ? NULL : Tk, V4); /* T after 2 per/N collisions per particle, from T = 1 */
    if (b < nequil) continue;
    lnT += log(Tb);
    for (PetscInt k = 0; k < s; k++) {
      res->T[k] += Tk[k];
      res->L4[k] += mix->x[k] * V4[k] / (v02 * v02);
      V4avg[k] += V4[k];
    }
    nsamp++;
  }
  for (PetscInt k = 0; k < s; k++) {
    res->T[k] /= nsamp;
    res->L4[k] /= nsamp;
    res->a2[k] = FourthCumulant(d, g.m[k], res->T[k], V4avg[k] / nsamp);
  }
  res->lambda = lnT / (nsamp * 2.0 * per / par->N);
  res->rate   = 2.0 * per / (par->N * par->sample_dt); /* collisions per particle per tau, fixed */
  PetscCall(GasDestroy(&g));
  PetscFunctionReturn(0);
}

/* ---------------------------------------------------------------------------------------
   Inelastic hard spheres (docs/dsmc_hard_spheres.md, labels HSD.n).

   Units: n = m_s = sigma_s = 1, V = N, velocities in units sqrt(T_r/m_s) with T_r the
   temperature at the last rescaling (so T = 1 there) and the time t in units of
   1/(n sigma_s^(d-1) sqrt(T_r/m_s)); lengths are then in units l = 1/(n sigma_s^(d-1)),
   the same after every rescaling.  The time of the theory is tau, d tau = nu_HS dt with
   nu_HS = sqrt(2 T(t)) in these units (HSD.1), T(t) = 2 E(t)/(d N) from the energy
   tracked collision by collision.

   Rate of an unordered pair (p, q) of species (i, j) (HSD.2):
     (1/V) sigma_ij^(d-1) int dsigma Theta(g.sigma) (g.sigma) = (1/V) sigma_ij^(d-1) B_d |g|,
     B_d = pi^((d-1)/2)/Gamma((d+1)/2),
   with sigma distributed in proportion to |g.sigma| over the sphere (the rule is even in
   sigma).  Same-species pairs carry the factor N_i/(N_i - 1) so that every particle sees
   the partner density n_j = N_j/V of the Boltzmann equation (HSD.4).
   Majorant of class (i, j): G_ij = vmax_i + vmax_j >= |g| for every pair of the class,
   vmax_k an upper bound of the speeds of species k (exact at each rescaling, raised after
   a collision that produces a faster particle).  Candidates arrive at the total rate
     Lambda = sum_c P_c C sigma_c^(d-1) G_c,  P_c = N_i N_j/V (i != j), N_i^2/(2V) (i = j),
   each advances t by 1/Lambda and tau by sqrt(2 T)/Lambda; its class is drawn with
   probability Lambda_c/Lambda, the pair uniformly in the class, and it is accepted with
     weighted sampler (HSD.3): probability |g|/G_c, C = B_d, then sigma from |g.sigma|;
     uniform sampler  (HSD.2): sigma uniform, probability |g.sigma|/G_c, C = S_d/2 =
                               pi^(d/2)/Gamma(d/2) (half the sphere's area).
   --------------------------------------------------------------------------------------- */
typedef struct {
  PetscInt i, j;     /* species, i <= j                                  */
  double   P;        /* pair density N_i N_j/V or N_i^2/(2V)              */
  double   s1;       /* sigma_ij^(d-1)                                   */
  double   ai, aj;   /* a_ij = mu_ji (1 + alpha_ij), a_ji (eq. 2.4)       */
  double   eloss;    /* (M/2)(1 - alpha_ij^2), M = m_i m_j/(m_i + m_j)    */
  double   M;
  double   G, G2;    /* majorant of |g|: vmax_i + vmax_j, and its square  */
  double   vir;      /* Enskog virial factor sigma_ij n sigma_s^d M (1 + alpha_ij) in units l (0 at phi = 0) */
  double   shift;    /* uniform shear flow (ESMC, docs/enskog.md ES.1): a sigma_ij, the partner's flow velocity at
                        the contact point minus the particle's per unit k_y (units of the velocities); 0 otherwise */
} HSClass;

typedef struct {
  Gas        g;
  PetscInt   start[IMMIX_MAXS], Nk[IMMIX_MAXS], nc;
  HSClass    c[IMMIX_MAXS * (IMMIX_MAXS + 1) / 2];
  double     cum[IMMIX_MAXS * (IMMIX_MAXS + 1) / 2]; /* cumulative Lambda_c/Lambda */
  double     C, Lambda, vmax2[IMMIX_MAXS];
  double     E, t, tau, dtau_per_sqrtE;                /* tau per candidate = sqrt(E) dtau_per_sqrtE */
  ImmixDSMCHSSigma sampler;
  PetscBool  check;
  double    *r, *tl;                                   /* MSD: displacement since the window origin, time of the last flight update (NULL: off) */
  double     cand, acc, exceeded, raised;
  double     vir;                                      /* sum over collisions of vir |g.sigma|/(2 E) (E.5) */
  PetscBool  shear;                                    /* ESMC of uniform shear flow (ES.1-ES.4): k uniform over the whole sphere */
  double     ashear;                                   /* shear rate a in the kernel's units (1/t) while shear is on */
  double     Pc[3];                                    /* sums over collisions of vir (g.k) k_a k_b/(2 E), ab = xx, xy, yy (ES.3) */
  double     err_P, err_E, err_bound;
} HSGas;

/* candidate rates from the current speed bounds (after a rescaling or a raise) */
static void HSRates(HSGas *h)
{
  double L = 0;
  for (PetscInt c = 0; c < h->nc; c++) {
    HSClass *k = &h->c[c];
    k->G       = sqrt(h->vmax2[k->i]) + sqrt(h->vmax2[k->j]);
    k->G += 0.5 * fabs(k->shift); /* ES.2: |k_x k_y| <= 1/2 (shift = 0 without shear) */
    k->G2      = k->G * k->G;
    L += k->P * h->C * k->s1 * k->G;
    h->cum[c] = L;
  }
  for (PetscInt c = 0; c < h->nc; c++) h->cum[c] /= L;
  h->cum[h->nc - 1]  = 1.0;
  h->Lambda          = L;
  h->dtau_per_sqrtE  = sqrt(4.0 / (h->g.d * h->g.N)) / L; /* sqrt(2 T)/Lambda, T = 2E/(dN) */
}

/* exact speed bounds and energy (after Rescale); the check flags a speed above its old bound */
static void HSBounds(HSGas *h, double scale)
{
  const PetscInt d = h->g.d;
  double         v2max[IMMIX_MAXS] = {0}, E = 0;
  for (PetscInt p = 0; p < h->g.N; p++) {
    const PetscInt k  = h->g.spc[p];
    double         v2 = 0;
    for (PetscInt l = 0; l < d; l++) v2 += h->g.v[p * d + l] * h->g.v[p * d + l];
    v2max[k] = PetscMax(v2max[k], v2);
    E += 0.5 * h->g.m[k] * v2;
  }
  for (PetscInt k = 0; k < h->g.s; k++) {
    /* the old bound in the new units is vmax/sqrt(T_b) (+ the momentum shift, rounding-level) */
    if (scale > 0 && h->vmax2[k] > 0) h->err_bound = PetscMax(h->err_bound, sqrt(v2max[k]) / (sqrt(h->vmax2[k]) * scale) - 1 - 1e-6);
    h->vmax2[k] = v2max[k];
  }
  h->E = E;
  HSRates(h);
}

/* free flights of particle p up to time t (MSD) */
static inline void HSFlight(HSGas *h, PetscInt p, const PetscInt d, double t)
{
  const double dt = t - h->tl[p];
  for (PetscInt l = 0; l < d; l++) h->r[p * d + l] += h->g.v[p * d + l] * dt;
  h->tl[p] = t;
}

static void HSFlightAll(HSGas *h)
{
  for (PetscInt p = 0; p < h->g.N; p++) HSFlight(h, p, h->g.d, h->t);
}

/* raise the speed bound of species k after a collision gave v2 > vmax2 */
static void HSRaise(HSGas *h, PetscInt k, double v2)
{
  h->vmax2[k] = v2;
  h->raised++;
  HSRates(h);
}

/* the check of one collision (HSD.6): |Delta P| relative to m_i |v_p| + m_j |v_q| and the error of the
   energy loss formula relative to the pair's kinetic energy (the scales of their rounding) */
static void HSCheck(HSGas *h, const HSClass *k, const double vp0[], const double vq0[], const double *vp, const double *vq, double loss)
{
  const PetscInt d = h->g.d;
  const double   mi = h->g.m[k->i], mj = h->g.m[k->j];
  double         dP2 = 0, p2 = 0, q2 = 0, dE = 0;
  for (PetscInt l = 0; l < d; l++) {
    const double dP = mi * (vp[l] - vp0[l]) + mj * (vq[l] - vq0[l]);
    dP2 += dP * dP;
    p2 += vp0[l] * vp0[l];
    q2 += vq0[l] * vq0[l];
    dE += 0.5 * mi * (vp[l] * vp[l] - vp0[l] * vp0[l]) + 0.5 * mj * (vq[l] * vq[l] - vq0[l] * vq0[l]);
  }
  h->err_P = PetscMax(h->err_P, sqrt(dP2) / (mi * sqrt(p2) + mj * sqrt(q2)));
  h->err_E = PetscMax(h->err_E, fabs(dE + loss) / (0.5 * mi * p2 + 0.5 * mj * q2));
}

/* a candidate: class with probability Lambda_c/Lambda, then a uniform pair of the class */
#define HS_AHEAD 8
typedef struct {
  uint32_t p, q, c;
} HSPending;

DSMCRNG_INLINE void HSDraw(HSGas *h, DSMCRngGet get, void *st, HSPending *e, const int D)
{
  uint32_t c = 0;
  HSClass *k;
  if (h->nc > 1) {
    const double u = DSMCRandOpen(get, st);
    while (u > h->cum[c]) c++;
  }
  k    = &h->c[c];
  e->c = c;
  e->p = (uint32_t)h->start[k->i] + DSMCRandBelow(get, st, (uint32_t)h->Nk[k->i]);
  if (k->i == k->j) {
    e->q = (uint32_t)h->start[k->i] + DSMCRandBelow(get, st, (uint32_t)h->Nk[k->i] - 1);
    if (e->q >= e->p) e->q++;
  } else e->q = (uint32_t)h->start[k->j] + DSMCRandBelow(get, st, (uint32_t)h->Nk[k->j]);
#if defined(__GNUC__)
  __builtin_prefetch(h->g.v + (size_t)e->p * D, 1);
  __builtin_prefetch(h->g.v + (size_t)e->p * D + D - 1, 1);
  __builtin_prefetch(h->g.v + (size_t)e->q * D, 1);
  __builtin_prefetch(h->g.v + (size_t)e->q * D + D - 1, 1);
#endif
}

/* candidates until tau reaches tau_end; D is a compile-time constant where inlined */
DSMCRNG_INLINE void HSRunD(HSGas *h, double tau_end, const int D)
{
  DSMCRngGet     get = (DSMCRngGet)h->g.rng->type->get;
  void          *st  = h->g.rng->state;
  double        *v   = h->g.v;
  double         dtau = sqrt(h->E) * h->dtau_per_sqrtE, dt = 1.0 / h->Lambda, t = h->t, tau = h->tau, E = h->E, vir = 0;
  uint64_t       ncand = 0, nacc = 0;
  HSPending      ring[HS_AHEAD];
  unsigned       head = 0;

  /* candidates are drawn HS_AHEAD ahead and their velocities prefetched (the draws do not
     depend on the velocities; after a raise of a bound the pending ones are drawn again) */
  for (unsigned a = 0; a < HS_AHEAD; a++) HSDraw(h, get, st, &ring[a], D);
  while (tau < tau_end) {
    uint32_t  p, q;
    double    g[IMMIX_MAXD], g2 = 0, del[IMMIX_MAXD], gs2, sig[IMMIX_MAXD] = {0};
    HSClass  *k;
    t += dt;
    tau += dtau;
    ncand++;
    k = &h->c[ring[head].c];
    p = ring[head].p;
    q = ring[head].q;
    HSDraw(h, get, st, &ring[head], D);
    head = (head + 1) % HS_AHEAD;
    for (int l = 0; l < D; l++) {
      g[l] = v[p * D + l] - v[q * D + l];
      g2 += g[l] * g[l];
    }
    if (DSMCRNG_UNLIKELY(g2 > k->G2)) h->exceeded++; /* cannot happen: G is a strict bound */
    if (h->sampler == IMMIX_DSMC_HS_SIGMA_WEIGHTED) {
      const double u = DSMCRandOpen(get, st);
      if (u * u * k->G2 >= g2) continue; /* reject: |g| <= u G */
      gs2 = ImmixDSMCHSWeightedDelta(get, st, h->g.rng, D, g, g2, del); /* HSD.3 */
    } else {
      double gs = 0;
      const double u = DSMCRandOpen(get, st);
      DSMCRandSphere(get, st, h->g.rng, D, sig);
      for (int l = 0; l < D; l++) gs += g[l] * sig[l];
      if (h->shear) { /* ES.1: partner at r + sigma_ij k, relative velocity g - a sigma_ij k_y x; k = sig */
        gs -= k->shift * sig[0] * sig[1];
        if (DSMCRNG_UNLIKELY(gs > k->G)) h->exceeded++; /* cannot happen: ES.2 */
        if (u * k->G >= gs) continue; /* reject: (g.k) <= u G, including g.k <= 0 */
      } else if (u * k->G >= fabs(gs)) continue; /* reject: |g.sigma| <= u G */
      for (int l = 0; l < D; l++) del[l] = gs * sig[l];
      gs2 = gs * gs;
    }
    /* accepted: v_p' = v_p - a_ij (g.sigma) sigma, v_q' = v_q + a_ji (g.sigma) sigma (eq. 2.4) */
    {
      double      *vp = v + p * D, *vq = v + q * D, vp0[IMMIX_MAXD], vq0[IMMIX_MAXD], p2 = 0, q2 = 0, eshear = 0;
      if (h->r) {
        HSFlight(h, (PetscInt)p, D, t);
        HSFlight(h, (PetscInt)q, D, t);
      }
      if (DSMCRNG_UNLIKELY(h->check))
        for (int l = 0; l < D; l++) {
          vp0[l] = vp[l];
          vq0[l] = vq[l];
        }
      for (int l = 0; l < D; l++) {
        vp[l] -= k->ai * del[l];
        vq[l] += k->aj * del[l];
        p2 += vp[l] * vp[l];
        q2 += vq[l] * vq[l];
      }
      if (h->shear) { /* ES.3: the collisional stress; ES.4: the work of the shifted impulse, a sigma_ij k_x k_y M (1+alpha) (g.k) */
        const double w = k->vir * sqrt(gs2) / (2 * E);
        h->Pc[0] += w * sig[0] * sig[0];
        h->Pc[1] += w * sig[0] * sig[1];
        h->Pc[2] += w * sig[1] * sig[1];
        eshear = h->ashear * k->vir * sqrt(gs2) * sig[0] * sig[1];
      }
      if (DSMCRNG_UNLIKELY(h->check)) HSCheck(h, k, vp0, vq0, vp, vq, k->eloss * gs2 + eshear);
      nacc++;
      if (k->vir > 0) vir += k->vir * sqrt(gs2) / (2 * E); /* E.5: r.Delta p/(2E) of the collision */
      if (k->eloss > 0 || h->shear) {
        E -= k->eloss * gs2 + eshear; /* HSD.6, ES.4 */
        dtau = sqrt(E) * h->dtau_per_sqrtE;
      }
      if (DSMCRNG_UNLIKELY(p2 > h->vmax2[k->i] || q2 > h->vmax2[k->j])) {
        if (p2 > h->vmax2[k->i]) HSRaise(h, k->i, p2);
        if (q2 > h->vmax2[k->j]) HSRaise(h, k->j, q2);
        dtau = sqrt(E) * h->dtau_per_sqrtE;
        dt   = 1.0 / h->Lambda;
        if (h->nc > 1)
          for (unsigned a = 0; a < HS_AHEAD; a++) HSDraw(h, get, st, &ring[a], D); /* class rates changed */
      }
    }
  }
  h->t = t;
  h->tau = tau;
  h->E = E;
  h->cand += (double)ncand;
  h->acc += (double)nacc;
  h->vir += vir;
}

static void HSRun(HSGas *h, double tau_end)
{
  switch (h->g.d) {
  case 2:
    HSRunD(h, tau_end, 2);
    break;
  case 3:
    HSRunD(h, tau_end, 3);
    break;
  default:
    HSRunD(h, tau_end, (int)h->g.d);
  }
}

double ImmixDSMCHSCandidateConstant(PetscInt d, ImmixDSMCHSSigma sampler)
{
  return sampler == IMMIX_DSMC_HS_SIGMA_WEIGHTED ? PetscPowReal(PETSC_PI, 0.5 * (d - 1)) / gsl_sf_gamma(0.5 * (d + 1)) /* B_d */
                                                 : PetscPowReal(PETSC_PI, 0.5 * d) / gsl_sf_gamma(0.5 * d);       /* S_d/2 */
}

static PetscErrorCode HSCreate(const ImmixMixture *mix, const ImmixDSMCMultiParams *par, const PetscInt Nk[], unsigned long seed, HSGas *h)
{
  const PetscInt s = mix->s, d = mix->d;
  const double   V = (double)par->N;
  PetscInt       off = 0;

  PetscFunctionBegin;
  PetscCheck(d >= 2, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "dsmc: the hard-sphere kernel needs dimension d >= 2, got d = %" PetscInt_FMT, d);
  PetscCall(PetscMemzero(h, sizeof(*h)));
  PetscCall(GasCreate(mix, par->N, Nk, seed, &h->g));
  for (PetscInt k = 0; k < s; k++) {
    h->Nk[k]    = Nk[k];
    h->start[k] = off;
    off += Nk[k];
  }
  for (PetscInt i = 0; i < s; i++)
    for (PetscInt j = i; j < s; j++) {
      HSClass *k = &h->c[h->nc];
      if (!Nk[i] || !Nk[j] || (i == j && Nk[i] < 2)) continue; /* no pair of this class */
      k->i     = i;
      k->j     = j;
      k->P     = i == j ? 0.5 * Nk[i] * (double)Nk[i] / V : Nk[i] * (double)Nk[j] / V;
      k->s1    = ImmixMixtureContactFactor(mix, i, j); /* chi_ij sigma_ij^(d-1): the homogeneous Enskog rate */
      k->ai    = ImmixMomentumFactor(mix, i, j);
      k->aj    = ImmixMomentumFactor(mix, j, i);
      k->M     = mix->m[i] * mix->m[j] / (mix->m[i] + mix->m[j]);
      k->eloss = 0.5 * k->M * (1 - mix->alpha[i][j] * mix->alpha[i][j]);
      k->vir   = mix->sigmaij[i][j] * mix->nsd * k->M * (1 + mix->alpha[i][j]); /* sigma_ij in units l = 1/(n sigma_s^(d-1)) times M (1 + alpha_ij) */
      h->nc++;
    }
  PetscCheck(h->nc > 0, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "dsmc: N = %" PetscInt_FMT " particles make no colliding pair", par->N);
  h->sampler = par->hs_sigma;
  h->check   = par->check;
  h->C       = ImmixDSMCHSCandidateConstant(d, par->hs_sigma);
  if (par->msd_window > 0) PetscCall(PetscCalloc2(par->N * d, &h->r, par->N, &h->tl));
  HSBounds(h, 0);
  PetscFunctionReturn(0);
}

static PetscErrorCode HSDestroy(HSGas *h)
{
  PetscFunctionBegin;
  PetscCall(PetscFree2(h->r, h->tl));
  PetscCall(GasDestroy(&h->g));
  PetscFunctionReturn(0);
}

/* MSD accumulators per lag of a window (HSD.8) */
typedef struct {
  PetscInt W;                                   /* samples per window                   */
  double  *msd, *lagtau, *count;                /* msd[k * W + l]: sum over windows      */
} MSD;

/* D_k = slope/(2 d) of the window-averaged MSD against the lag in tau, lags in [W/2, W] */
static PetscErrorCode MSDSlopes(const MSD *m, PetscInt s, PetscInt d, double D[])
{
  const PetscInt l0 = m->W / 2, n = m->W - l0;
  double         x[4096], y[4096], c0, c1, c00, c01, c11, ss;

  PetscFunctionBegin;
  PetscCheck(n >= 2 && n <= 4096, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "dsmc: msd_window / sample_dt = %" PetscInt_FMT " samples per window; allowed 4 to 8192", m->W);
  for (PetscInt k = 0; k < s; k++) {
    for (PetscInt l = 0; l < n; l++) {
      PetscCheck(m->count[l0 + l] > 0, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "dsmc: the sampling stage (tau_sample) is shorter than one MSD window (msd_window)");
      x[l] = m->lagtau[l0 + l] / m->count[l0 + l];
      y[l] = m->msd[k * m->W + l0 + l] / m->count[l0 + l];
    }
    gsl_fit_linear(x, 1, y, 1, (size_t)n, &c0, &c1, &c00, &c01, &c11, &ss);
    D[k] = c1 / (2.0 * d);
  }
  PetscFunctionReturn(0);
}

/* Hard-sphere kernel, one replica: time averages of T_k, Lambda4_k, a2_k, lambda = -zeta*,
   the collision rate and (msd_window > 0) D_k; counters added to st */
static PetscErrorCode ReplicaHardSpheres(const ImmixMixture *mix, const ImmixDSMCMultiParams *par, const PetscInt Nk[], unsigned long seed, ReplicaResult *res, ImmixDSMCMultiStats *st)
{
  HSGas          h;
  MSD            msd = {0};
  const PetscInt s = mix->s, d = mix->d;
  const long     nequil = (long)llround(par->tau_equil / par->sample_dt), nsample = (long)llround(par->tau_sample / par->sample_dt);
  double         Tk[IMMIX_MAXS], V4[IMMIX_MAXS], V4avg[IMMIX_MAXS], lnT = 0, tau_samp = 0, tau_win = 0, acc0 = 0, v02 = 2.0 / mix->mbar, t_samp = 0, vir0 = 0;
  PetscInt       nsamp = 0;

  PetscFunctionBegin;
  PetscCheck(nsample >= 1, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "dsmc: sampling interval %g and length %g give no sample", (double)par->sample_dt, (double)par->tau_sample);
  PetscCall(HSCreate(mix, par, Nk, seed, &h));
  if (h.r) {
    msd.W = (PetscInt)llround(par->msd_window / par->sample_dt);
    PetscCheck(msd.W >= 4 && msd.W <= 8192, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "dsmc: msd_window %g / sample_dt %g = %" PetscInt_FMT " samples per window; allowed 4 to 8192", (double)par->msd_window, (double)par->sample_dt, msd.W);
    PetscCall(PetscCalloc3(s * msd.W, &msd.msd, msd.W, &msd.lagtau, msd.W, &msd.count));
  }
  for (PetscInt k = 0; k < s; k++) res->T[k] = res->L4[k] = V4avg[k] = res->D[k] = 0;
  for (long b = 0; b < nequil + nsample; b++) {
    double Tb, tau_b, scale;
    h.tau = 0;
    if (b == nequil) acc0 = h.acc, vir0 = h.vir;
    HSRun(&h, par->sample_dt);
    tau_b = h.tau;
    if (b >= nequil) t_samp += h.t; /* simulation time of the interval, units l/sqrt(T_r/m_s) with T_r = 1 at its start */
    if (h.r) HSFlightAll(&h);
    Tb    = Rescale(&h.g); /* T at the end of the interval (T = 1 at its start) */
    scale = 1 / sqrt(Tb);
    HSBounds(&h, scale);
    h.t = 0;
    if (h.r) PetscCall(PetscArrayzero(h.tl, par->N));
    if (b >= nequil) {
      lnT += log(Tb);
      tau_samp += tau_b;
      Sample(&h.g, Nk, Tk, V4);
      for (PetscInt k = 0; k < s; k++) {
        res->T[k] += Tk[k];
        res->L4[k] += mix->x[k] * V4[k] / (v02 * v02);
        V4avg[k] += V4[k];
      }
      nsamp++;
      if (h.r) { /* lag (b - nequil) % W + 1 of the current window */
        const PetscInt l = (PetscInt)((b - nequil) % msd.W);
        double         sum[IMMIX_MAXS] = {0};
        for (PetscInt p = 0; p < par->N; p++)
          for (PetscInt a = 0; a < d; a++) sum[h.g.spc[p]] += h.r[p * d + a] * h.r[p * d + a];
        for (PetscInt k = 0; k < s; k++) msd.msd[k * msd.W + l] += Nk[k] ? sum[k] / Nk[k] : 0;
        tau_win += tau_b;
        msd.lagtau[l] += tau_win;
        msd.count[l] += 1;
      }
    }
    if (h.r && b + 1 >= nequil && (b + 1 - nequil) % msd.W == 0) { /* a new window origin */
      PetscCall(PetscArrayzero(h.r, par->N * d));
      tau_win = 0;
    }
  }
  for (PetscInt k = 0; k < s; k++) {
    res->T[k] /= nsamp;
    res->L4[k] /= nsamp;
    res->a2[k] = FourthCumulant(d, h.g.m[k], res->T[k], V4avg[k] / nsamp);
  }
  res->lambda = lnT / tau_samp;
  res->rate   = 2.0 * (h.acc - acc0) / (par->N * tau_samp);
  res->pc     = (h.vir - vir0) / t_samp; /* E.5 */
  if (h.r) PetscCall(MSDSlopes(&msd, s, d, res->D));
  st->candidates += h.cand;
  st->accepted += h.acc;
  st->exceeded += h.exceeded;
  st->majorant_raised += h.raised;
  st->check_momentum = PetscMax(st->check_momentum, h.err_P);
  st->check_energy   = PetscMax(st->check_energy, h.err_E);
  st->check_bound    = PetscMax(st->check_bound, PetscMax(h.err_bound, 0));
  if (h.r) PetscCall(PetscFree3(msd.msd, msd.lagtau, msd.count));
  PetscCall(HSDestroy(&h));
  PetscFunctionReturn(0);
}

/* mean and standard error over the replicas of x[0..R) */
static void MeanError(const double x[], PetscInt R, PetscReal *mean, PetscReal *err)
{
  *mean = gsl_stats_mean(x, 1, (size_t)R);
  *err  = gsl_stats_sd(x, 1, (size_t)R) / sqrt((double)R);
}

PetscErrorCode ImmixDSMCMultiRun(const ImmixMixture *mix0, const ImmixDSMCMultiParams *par, ImmixDSMCMultiStats *st)
{
  ImmixMixture   mix;
  const PetscInt R = par->replicas, s = mix0->s;
  ReplicaResult *res;
  double        *x;
  PetscLogDouble t0, t1;
  MPI_Comm       comm = par->comm;
  PetscMPIInt    rank, size;

  PetscFunctionBegin;
  PetscCheck(R >= 2, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "dsmc: error bars need at least 2 replicas, got %" PetscInt_FMT, R);
  PetscCheck(par->N >= 2 * s, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "dsmc: N = %" PetscInt_FMT " particles are too few for %" PetscInt_FMT " species", par->N, s);
  PetscCheck(par->kernel == IMMIX_DSMC_KERNEL_MAXWELL || par->kernel == IMMIX_DSMC_KERNEL_HARD_SPHERES, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "dsmc: unknown kernel %d; allowed maxwell, hard_spheres", (int)par->kernel);
  PetscCheck(par->msd_window <= 0 || par->kernel == IMMIX_DSMC_KERNEL_HARD_SPHERES, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "dsmc: the mean-square displacement (msd_window = %g) is measured by the hard_spheres kernel only", (double)par->msd_window);
  PetscCheck(par->N < 4294967295LL, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "dsmc: N = %" PetscInt_FMT " exceeds the 32-bit particle index", par->N);
  PetscCheck(mix0->phi == 0 || par->kernel == IMMIX_DSMC_KERNEL_HARD_SPHERES, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "dsmc: -packing_fraction %g applies to the hard_spheres kernel only (the Maxwell kernel has no pair correlation)", (double)mix0->phi);
  PetscCall(PetscMemzero(st, sizeof(*st)));
  PetscCall(ImmixDSMCMultiSpeciesCounts(mix0, par->N, st->Nk));
  PetscCall(ImmixDSMCMultiRealisedMixture(mix0, par->N, &mix));
  PetscCall(PetscCalloc2(R, &res, R, &x));
  PetscCall(MPI_Comm_rank(comm, &rank));
  PetscCall(MPI_Comm_size(comm, &size));
  PetscCall(PetscTime(&t0));
  for (PetscInt r = rank; r < R; r += size) { /* replica r on rank r mod size, always seed + r */
    if (par->kernel == IMMIX_DSMC_KERNEL_MAXWELL) PetscCall(ReplicaMaxwell(&mix, par, st->Nk, par->seed + (unsigned long)r, &res[r]));
    else PetscCall(ReplicaHardSpheres(&mix, par, st->Nk, par->seed + (unsigned long)r, &res[r], st));
  }
  PetscCall(PetscTime(&t1));
  if (size > 1) { /* every replica's record everywhere (the others' are zero: sums are exact); counts summed, checks maximal */
    double cnt[4] = {st->candidates, st->accepted, st->exceeded, st->majorant_raised}, chk[3] = {st->check_momentum, st->check_energy, st->check_bound}, wall = t1 - t0;
    PetscCall(MPIU_Allreduce(MPI_IN_PLACE, res, (PetscMPIInt)(R * (PetscInt)(sizeof(ReplicaResult) / sizeof(double))), MPI_DOUBLE, MPI_SUM, comm));
    PetscCall(MPIU_Allreduce(MPI_IN_PLACE, cnt, 4, MPI_DOUBLE, MPI_SUM, comm));
    PetscCall(MPIU_Allreduce(MPI_IN_PLACE, chk, 3, MPI_DOUBLE, MPI_MAX, comm));
    PetscCall(MPIU_Allreduce(MPI_IN_PLACE, &wall, 1, MPI_DOUBLE, MPI_MAX, comm));
    st->candidates = cnt[0], st->accepted = cnt[1], st->exceeded = cnt[2], st->majorant_raised = cnt[3];
    st->check_momentum = chk[0], st->check_energy = chk[1], st->check_bound = chk[2];
    t1 = t0 + wall;
  }
  st->s    = s;
  st->nrep = R;
#define STAT(field, k, mean, err) \
  do { \
    for (PetscInt r = 0; r < R; r++) x[r] = res[r].field; \
    MeanError(x, R, &(mean), &(err)); \
  } while (0)
  for (PetscInt k = 0; k < s; k++) {
    STAT(T[k], k, st->T[k], st->T_err[k]);
    STAT(L4[k], k, st->Lambda4[k], st->Lambda4_err[k]);
    STAT(a2[k], k, st->a2[k], st->a2_err[k]);
    STAT(D[k], k, st->D[k], st->D_err[k]);
  }
  STAT(lambda, 0, st->lambda, st->lambda_err);
  STAT(rate, 0, st->rate, st->rate_err);
  STAT(pc, 0, st->pc, st->pc_err);
#undef STAT
  if (par->kernel == IMMIX_DSMC_KERNEL_MAXWELL) st->collisions_per_second = R * (par->tau_equil + par->tau_sample) * par->N / 2 / (t1 - t0);
  else st->collisions_per_second = st->accepted / (t1 - t0);
  PetscCall(PetscFree2(res, x));
  PetscFunctionReturn(0);
}

/* ---------------------------------------------------------------------------------------
   Uniform shear flow (USF.7, include/immix/dsmc_multi.h).
   --------------------------------------------------------------------------------------- */

/* scaled temperature 2E/(d N) (total momentum ~ 0) */
static double GasTemperature(const Gas *g)
{
  const PetscInt d = g->d;
  double         E = 0;
  for (PetscInt i = 0; i < g->N; i++) {
    double v2 = 0;
    for (PetscInt k = 0; k < d; k++) v2 += g->v[i * d + k] * g->v[i * d + k];
    E += 0.5 * g->m[g->spc[i]] * v2;
  }
  return 2 * E / (d * g->N);
}

/* the shear map of one step: V_x -= s V_y (exact for a constant a* over the step) */
static void GasShear(Gas *g, double s)
{
  const PetscInt d = g->d;
  for (PetscInt i = 0; i < g->N; i++) g->v[i * d] -= s * g->v[i * d + 1];
}

/* P_i,ab/p per species (p = total trace/d) */
static void GasPressureTensors(const Gas *g, ImmixUSFTensor P[])
{
  const PetscInt d = g->d;
  double         p = 0;
  for (PetscInt k = 0; k < g->s; k++) P[k].xx = P[k].xy = P[k].yy = P[k].zz = 0;
  for (PetscInt i = 0; i < g->N; i++) {
    const double *v = g->v + i * d, m = g->m[g->spc[i]];
    double        zz = 0;
    for (PetscInt k = 2; k < d; k++) zz += v[k] * v[k];
    P[g->spc[i]].xx += m * v[0] * v[0];
    P[g->spc[i]].xy += m * v[0] * v[1];
    P[g->spc[i]].yy += m * v[1] * v[1];
    P[g->spc[i]].zz += d > 2 ? m * zz / (d - 2) : 0;
  }
  for (PetscInt k = 0; k < g->s; k++) p += (P[k].xx + P[k].yy + (d - 2) * P[k].zz) / d;
  for (PetscInt k = 0; k < g->s; k++) {
    P[k].xx /= p;
    P[k].xy /= p;
    P[k].yy /= p;
    P[k].zz /= p;
  }
}

/* one replica; per sample k: T/T0, a*, P*_xy, eta and the tensors, into row r of the buffers */
static PetscErrorCode ReplicaShear(const ImmixMixture *mix, const ImmixDSMCMultiParams *par, const ImmixDSMCMultiShear *sh, const PetscInt Nk[], unsigned long seed, PetscInt n, double *rec, PetscInt nrec)
{
  Gas          g;
  const long   per = (long)llround(par->sample_dt * par->N / 2), nequil = (long)llround(par->tau_equil / par->sample_dt);
  const long   nstep = (long)llround(par->sample_dt / sh->dt), ncoll = (long)llround(sh->dt * par->N / 2), c1 = ncoll / 2, c2 = ncoll - c1;
  const double h = 2.0 * ncoll / par->N, q = sh->protocol == IMMIX_USF_PHYSICAL ? 0.5 : 0;
  double       lnT = 0;

  PetscFunctionBegin;
  PetscCall(GasCreate(mix, par->N, Nk, seed, &g));
  for (long b = 0; b < nequil; b++) {
    CollideMany(&g, per);
    (void)Rescale(&g);
  }
  for (PetscInt k = 0; k < n; k++) {
    double        *r = rec + k * nrec, Pxy = 0;
    ImmixUSFTensor P[IMMIX_MAXS];
    if (k > 0) {
      for (long st = 0; st < nstep; st++) {
        double Tt, as;
        CollideMany(&g, c1);
        Tt = GasTemperature(&g) * exp(lnT); /* T/T(0) at the midpoint of the step */
        as = sh->a0 * pow(Tt, -q);
        GasShear(&g, as * h);
        CollideMany(&g, c2);
      }
      lnT += log(Rescale(&g));
    }
    GasPressureTensors(&g, P);
    for (PetscInt i = 0; i < g.s; i++) Pxy += P[i].xy;
    r[0] = exp(lnT);
    r[1] = sh->a0 * pow(r[0], -q);
    r[2] = Pxy;
    r[3] = -Pxy / r[1];
    for (PetscInt i = 0; i < g.s; i++) {
      r[4 + 4 * i]     = P[i].xx;
      r[4 + 4 * i + 1] = P[i].xy;
      r[4 + 4 * i + 2] = P[i].yy;
      r[4 + 4 * i + 3] = P[i].zz;
      r[4 + 4 * g.s + i] = (P[i].xx + P[i].yy + (g.d - 2) * P[i].zz) / g.d;
    }
  }
  PetscCall(GasDestroy(&g));
  PetscFunctionReturn(0);
}

/* ---------------------------------------------------------------------------------------
   ESMC of uniform shear flow of dense hard spheres (docs/enskog.md part 3, labels ES.n):
   the HSGas above with the shear shift of ES.1 and the stress sums of ES.3.
   --------------------------------------------------------------------------------------- */

/* the shear rate a (units 1/t of the kernel) of the next collision stage: shifts a sigma_ij
   (sigma_ij in units l), the majorants (ES.2) and the candidate rates */
static void HSSetShear(HSGas *h, const ImmixMixture *mix, double a)
{
  h->ashear = a;
  for (PetscInt c = 0; c < h->nc; c++) h->c[c].shift = a * mix->sigmaij[h->c[c].i][h->c[c].j] * mix->nsd;
  HSRates(h);
}

/* the streaming of the peculiar velocities, V_x -= s V_y (USF.7), and in the same pass the exact
   energy and speed bounds (as HSBounds) and the candidate rates */
static void HSShearMap(HSGas *h, double sh)
{
  const PetscInt d = h->g.d;
  double         v2max[IMMIX_MAXS] = {0}, E = 0;
  for (PetscInt p = 0; p < h->g.N; p++) {
    const PetscInt k  = h->g.spc[p];
    double        *v  = h->g.v + p * d, v2 = 0;
    v[0] -= sh * v[1];
    for (PetscInt l = 0; l < d; l++) v2 += v[l] * v[l];
    v2max[k] = PetscMax(v2max[k], v2);
    E += 0.5 * h->g.m[k] * v2;
  }
  for (PetscInt k = 0; k < h->g.s; k++) h->vmax2[k] = v2max[k];
  h->E = E;
  HSRates(h);
}

/* the kinetic temperature 2E/(dN) of the scaled velocities (E tracked collision by collision) */
static double HSTemperature(const HSGas *h)
{
  return 2 * h->E / (h->g.d * h->g.N);
}

/* one Strang step of length dt (tau): collide dt/2 | V_x -= a* dt V_y | collide dt/2 (USF.7 with the
   HS clock); a* = a0 (T/T0)^(-q) at the start of each stage, T = Tscaled exp(lnT); returns in *etac
   the sum over the stage's collisions of -d (ES.3 xy weight)/a* (ES.5) */
static void HSShearStep(HSGas *h, const ImmixMixture *mix, const ImmixDSMCMultiShear *sh, double q, double lnT, double tau0, double *etac)
{
  for (int half = 0; half < 2; half++) {
    const double T  = HSTemperature(h), as = sh->a0 * pow(T * exp(lnT), -q), pc0 = h->Pc[1];
    HSSetShear(h, mix, as * sqrt(2 * T)); /* a = a* nu_HS, nu_HS = sqrt(2T) in the kernel's units (HSD.1) */
    HSRun(h, tau0 + 0.5 * (half + 1) * sh->dt);
    *etac -= h->g.d * (h->Pc[1] - pc0) / as;
    if (half == 0) HSShearMap(h, sh->a0 * pow(HSTemperature(h) * exp(lnT), -q) * sh->dt); /* the whole step at the midpoint a* */
  }
}

/* one sample's record (layout of ReplicaShear, plus [4 + 5s ..]: P^c_xy/(nT), eta_c, p_c/(nT), eta_k, P^k_xy/(nT)) */
static void HSShearRecord(const HSGas *h, double lnT, double astar, double tint, double pcxy, double etac, double pc, double *r)
{
  const PetscInt s = h->g.s, d = h->g.d;
  ImmixUSFTensor P[IMMIX_MAXS];
  double         Pxy = 0;
  GasPressureTensors(&h->g, P); /* kinetic, in units of the kinetic pressure nT */
  for (PetscInt i = 0; i < s; i++) Pxy += P[i].xy;
  r[0] = exp(lnT);
  r[1] = astar;
  r[2] = Pxy + (tint > 0 ? pcxy / tint : 0);
  r[3] = -Pxy / astar + (tint > 0 ? etac / tint : 0);
  for (PetscInt i = 0; i < s; i++) {
    r[4 + 4 * i]     = P[i].xx;
    r[4 + 4 * i + 1] = P[i].xy;
    r[4 + 4 * i + 2] = P[i].yy;
    r[4 + 4 * i + 3] = P[i].zz;
    r[4 + 4 * s + i] = (P[i].xx + P[i].yy + (d - 2) * P[i].zz) / d;
  }
  r[4 + 5 * s]     = tint > 0 ? pcxy / tint : 0;
  r[4 + 5 * s + 1] = tint > 0 ? etac / tint : 0;
  r[4 + 5 * s + 2] = pc;
  r[4 + 5 * s + 3] = -Pxy / astar;
  r[4 + 5 * s + 4] = Pxy;
}

/* hard spheres, one replica: HCS (weighted sampler) for tau_equil, then the ESMC of USF (ES.1-ES.5) */
static PetscErrorCode ReplicaShearHS(const ImmixMixture *mix, const ImmixDSMCMultiParams *par, const ImmixDSMCMultiShear *sh, const PetscInt Nk[], unsigned long seed, PetscInt n, double *rec, PetscInt nrec, ImmixDSMCMultiShearResult *res)
{
  HSGas        h;
  const long   nequil = (long)llround(par->tau_equil / par->sample_dt), nstep = (long)llround(par->sample_dt / sh->dt);
  const double q = sh->protocol == IMMIX_USF_PHYSICAL ? 0.5 : 0;
  double       lnT = 0, pc = 0;

  PetscFunctionBegin;
  PetscCall(HSCreate(mix, par, Nk, seed, &h));
  for (long b = 0; b < nequil; b++) {
    const double vir0 = h.vir;
    double       Tb;
    h.tau = 0;
    HSRun(&h, par->sample_dt);
    pc    = (h.vir - vir0) / h.t; /* E.5 over the last interval: p_c/(nT) at tau = 0 */
    Tb    = Rescale(&h.g);
    HSBounds(&h, 1 / sqrt(Tb));
    h.t = 0;
  }
  h.shear   = PETSC_TRUE; /* ES.1: k uniform over the whole sphere, accepted with (g.k)/G, C = S_d */
  h.sampler = IMMIX_DSMC_HS_SIGMA_UNIFORM;
  h.C       = 2 * ImmixDSMCHSCandidateConstant(mix->d, IMMIX_DSMC_HS_SIGMA_UNIFORM);
  HSRates(&h);
  for (PetscInt k = 0; k < n; k++) {
    double tint = 0, pcxy = 0, etac = 0;
    if (k > 0) {
      const double vir0 = h.vir, pcxy0 = h.Pc[1];
      double       Tb;
      h.tau = h.t = 0;
      for (long st = 0; st < nstep; st++) HSShearStep(&h, mix, sh, q, lnT, st * sh->dt, &etac);
      tint = h.t;
      pcxy = mix->d * (h.Pc[1] - pcxy0); /* ES.3: P^c_xy/(nT) times the interval */
      pc   = (h.vir - vir0) / tint;
      Tb   = Rescale(&h.g);
      lnT += log(Tb);
      HSBounds(&h, 1 / sqrt(Tb));
    }
    HSShearRecord(&h, lnT, sh->a0 * pow(exp(lnT), -q), tint, pcxy, etac, pc, rec + k * nrec);
  }
  res->candidates += h.cand;
  res->accepted += h.acc;
  res->exceeded += h.exceeded;
  res->check_momentum = PetscMax(res->check_momentum, h.err_P);
  res->check_energy   = PetscMax(res->check_energy, h.err_E);
  res->check_bound    = PetscMax(res->check_bound, PetscMax(h.err_bound, 0));
  PetscCall(HSDestroy(&h));
  PetscFunctionReturn(0);
}

/* the window means over the replicas of the per-replica window averages (eta; with hs also eta_k, eta_c, a*, p_c) */
static PetscErrorCode ShearWindow(const ImmixDSMCMultiShear *sh, const double *rec, double *x, PetscInt R, PetscInt nrec, PetscBool hs, ImmixDSMCMultiShearResult *res)
{
  const PetscInt n = res->n, s = res->s;

  PetscFunctionBegin;
  res->nwin = 0;
  for (PetscInt k = 0; k < n; k++) res->nwin += ImmixDSMCMultiShearInWindow(sh, res->tau[k]);
  if (res->nwin > 0) {
    const PetscInt col[5] = {3, 7 + 5 * s, 5 + 5 * s, 1, 6 + 5 * s}; /* eta, eta_k, eta_c, a*, p_c */
    PetscReal     *mean[5] = {&res->eta_win, &res->eta_k_win, &res->eta_c_win, &res->astar_win, &res->pc_win}, *err[5] = {&res->eta_win_err, &res->eta_k_win_err, &res->eta_c_win_err, &res->astar_win_err, &res->pc_win_err};
    for (PetscInt c = 0; c < (hs ? 5 : 1); c++) {
      for (PetscInt r = 0; r < R; r++) {
        x[r] = 0;
        for (PetscInt k = 0; k < n; k++)
          if (ImmixDSMCMultiShearInWindow(sh, res->tau[k])) x[r] += rec[((size_t)r * n + k) * nrec + col[c]] / res->nwin;
      }
      MeanError(x, R, mean[c], err[c]);
    }
  }
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixDSMCMultiShearRun(const ImmixMixture *mix0, const ImmixDSMCMultiParams *par, const ImmixDSMCMultiShear *sh, ImmixDSMCMultiShearResult *res)
{
  ImmixMixture   mix;
  const PetscInt R = par->replicas, s = mix0->s, nrec = 4 + 5 * s + 5;
  const PetscBool hs = par->kernel == IMMIX_DSMC_KERNEL_HARD_SPHERES ? PETSC_TRUE : PETSC_FALSE;
  PetscInt       n;
  double        *rec, *x;
  long           nstep;
  PetscLogDouble t0, t1;

  PetscFunctionBegin;
  PetscCheck(R >= 2, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "dsmc: error bars need at least 2 replicas, got %" PetscInt_FMT, R);
  PetscCheck(par->kernel == IMMIX_DSMC_KERNEL_MAXWELL || hs, PETSC_COMM_SELF, PETSC_ERR_SUP, "dsmc: uniform shear flow: unknown kernel %d; allowed maxwell, hard_spheres", (int)par->kernel);
  if (!hs) PetscCall(ImmixMixtureCheckDilute(mix0, "dsmc: uniform shear flow of the Maxwell kernel (the Enskog form is the hard_spheres kernel)"));
  PetscCheck(mix0->d >= 2, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "dsmc: shear flow needs d >= 2, got d = %" PetscInt_FMT, mix0->d);
  PetscCheck(sh->a0 > 0 && sh->dt > 0 && sh->tau > 0, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "dsmc: shear rate %g, step %g and length %g must be positive", (double)sh->a0, (double)sh->dt, (double)sh->tau);
  nstep = (long)llround(par->sample_dt / sh->dt);
  PetscCheck(nstep >= 1 && fabs(nstep * sh->dt - par->sample_dt) <= 1e-9 * par->sample_dt, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "dsmc: the sampling interval %g must be a multiple of the shear step %g", (double)par->sample_dt, (double)sh->dt);
  PetscCheck(hs || (long)llround(sh->dt * par->N / 2) >= 2, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "dsmc: the shear step %g holds fewer than 2 collisions at N = %" PetscInt_FMT, (double)sh->dt, par->N);
  PetscCheck(hs || fabs(2.0 * llround(sh->dt * par->N / 2) / par->N - sh->dt) <= 1e-9 * sh->dt, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "dsmc: the shear step %g is not a whole number of collisions (dt N/2) at N = %" PetscInt_FMT, (double)sh->dt, par->N);
  n = (PetscInt)llround(sh->tau / par->sample_dt) + 1;
  PetscCall(PetscMemzero(res, sizeof(*res)));
  PetscCall(ImmixDSMCMultiSpeciesCounts(mix0, par->N, res->Nk));
  PetscCall(ImmixDSMCMultiRealisedMixture(mix0, par->N, &mix));
  res->n    = n;
  res->s    = s;
  res->d    = mix0->d;
  res->nrep = R;
  PetscCall(PetscCalloc2((size_t)R * n * nrec, &rec, R, &x));
  PetscCall(PetscTime(&t0));
  for (PetscInt r = 0; r < R; r++) {
    if (hs) PetscCall(ReplicaShearHS(&mix, par, sh, res->Nk, par->seed + (unsigned long)r, n, rec + (size_t)r * n * nrec, nrec, res));
    else PetscCall(ReplicaShear(&mix, par, sh, res->Nk, par->seed + (unsigned long)r, n, rec + (size_t)r * n * nrec, nrec));
  }
  PetscCall(PetscTime(&t1));
  PetscCall(PetscMalloc5(n, &res->tau, n, &res->T, n, &res->T_err, n, &res->astar, n, &res->astar_err));
  PetscCall(PetscMalloc4(n, &res->Pxy, n, &res->Pxy_err, n, &res->eta, n, &res->eta_err));
  PetscCall(PetscMalloc4((size_t)n * s, &res->P, (size_t)n * s, &res->P_err, (size_t)n * s, &res->p, (size_t)n * s, &res->p_err));
  PetscCall(PetscMalloc4(n, &res->Pxy_c, n, &res->Pxy_c_err, n, &res->eta_c, n, &res->eta_c_err));
  PetscCall(PetscMalloc6(n, &res->pc, n, &res->pc_err, n, &res->eta_k, n, &res->eta_k_err, n, &res->Pxy_k, n, &res->Pxy_k_err));
  for (PetscInt k = 0; k < n; k++) {
    PetscReal m[9 + 5 * IMMIX_MAXS], e[9 + 5 * IMMIX_MAXS];
    for (PetscInt c = 0; c < nrec; c++) {
      for (PetscInt r = 0; r < R; r++) x[r] = rec[((size_t)r * n + k) * nrec + c];
      MeanError(x, R, &m[c], &e[c]);
    }
    res->tau[k] = k * par->sample_dt;
    res->T[k]   = m[0], res->T_err[k] = e[0];
    res->astar[k] = m[1], res->astar_err[k] = e[1];
    res->Pxy[k] = m[2], res->Pxy_err[k] = e[2];
    res->eta[k] = m[3], res->eta_err[k] = e[3];
    for (PetscInt i = 0; i < s; i++) {
      ImmixUSFTensor *P = &res->P[k * s + i], *E = &res->P_err[k * s + i];
      P->xx = m[4 + 4 * i], P->xy = m[5 + 4 * i], P->yy = m[6 + 4 * i], P->zz = m[7 + 4 * i];
      E->xx = e[4 + 4 * i], E->xy = e[5 + 4 * i], E->yy = e[6 + 4 * i], E->zz = e[7 + 4 * i];
      res->p[k * s + i] = m[4 + 4 * s + i], res->p_err[k * s + i] = e[4 + 4 * s + i];
    }
    res->Pxy_c[k] = m[4 + 5 * s], res->Pxy_c_err[k] = e[4 + 5 * s];
    res->eta_c[k] = m[5 + 5 * s], res->eta_c_err[k] = e[5 + 5 * s];
    res->pc[k] = m[6 + 5 * s], res->pc_err[k] = e[6 + 5 * s];
    res->eta_k[k] = m[7 + 5 * s], res->eta_k_err[k] = e[7 + 5 * s];
    res->Pxy_k[k] = m[8 + 5 * s], res->Pxy_k_err[k] = e[8 + 5 * s];
  }
  PetscCall(ShearWindow(sh, rec, x, R, nrec, hs, res));
  res->collisions_per_second = hs ? res->accepted / (t1 - t0) : R * (par->tau_equil + sh->tau) * par->N / 2 / (t1 - t0);
  PetscCall(PetscFree2(rec, x));
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixDSMCMultiShearResultDestroy(ImmixDSMCMultiShearResult *res)
{
  PetscFunctionBegin;
  PetscCall(PetscFree5(res->tau, res->T, res->T_err, res->astar, res->astar_err));
  PetscCall(PetscFree4(res->Pxy, res->Pxy_err, res->eta, res->eta_err));
  PetscCall(PetscFree4(res->P, res->P_err, res->p, res->p_err));
  PetscCall(PetscFree4(res->Pxy_c, res->Pxy_c_err, res->eta_c, res->eta_c_err));
  PetscCall(PetscFree6(res->pc, res->pc_err, res->eta_k, res->eta_k_err, res->Pxy_k, res->Pxy_k_err));
  PetscFunctionReturn(0);
}

/*@
   ImmixDSMCMultiShearInWindow - whether the sample time tau lies in the averaging window of the shear run

   Input Parameters:
+  sh  - the shear parameters (window [w0, w1]; none when w1 <= w0)
-  tau - a sample time

   Level: intermediate

.seealso: ImmixDSMCMultiShearRun(), ImmixDSMCMultiShearWindowMean()
@*/
PetscBool ImmixDSMCMultiShearInWindow(const ImmixDSMCMultiShear *sh, PetscReal tau)
{
  return sh->window[1] > sh->window[0] && tau >= sh->window[0] - 1e-9 && tau <= sh->window[1] + 1e-9 ? PETSC_TRUE : PETSC_FALSE;
}

/*@
   ImmixDSMCMultiShearWindowMean - the mean over the window's samples of a series given on the sample grid of a shear result

   Input Parameters:
+  sh  - the shear parameters (the window)
.  res - the result (its sample times and window count)
-  v   - res->n values on the sample grid (e.g. an exact evolution or a theory)

   Output Parameter:
.  mean - the mean over the res->nwin samples in the window (0 when there are none)

   Level: intermediate

.seealso: ImmixDSMCMultiShearRun(), ImmixDSMCMultiShearInWindow()
@*/
PetscErrorCode ImmixDSMCMultiShearWindowMean(const ImmixDSMCMultiShear *sh, const ImmixDSMCMultiShearResult *res, const PetscReal v[], PetscReal *mean)
{
  PetscFunctionBegin;
  *mean = 0;
  for (PetscInt k = 0; k < res->n; k++)
    if (ImmixDSMCMultiShearInWindow(sh, res->tau[k])) *mean += v[k] / res->nwin;
  PetscFunctionReturn(0);
}
