/*
   DSMC of the homogeneous binary inelastic Maxwell mixture (see include/immix/dsmc.h and
   docs/dsmc.md for the algorithm and the derivations).

   Time.  Collision number n (counting from 1) happens at tau_n = n h, h = 2/N: between
   collisions nothing moves in velocity space (N/2 collisions per unit tau; the rate does
   not depend on the velocities, seed eq. 2.21).

   Scaled frame.  Velocities u are kept in arbitrary units; v0_u = sqrt(2 T_u / mbar),
   T_u = 2E/(N d) with E = sum m u^2/2 (the total momentum is zero), and c = u/v0_u.  E is
   updated at every collision by the exact Delta E of the collision, and recomputed (with
   removal of the rounding-level total momentum and a rescaling to v0_u = 1) every
   rescale_dt.

   Displacements (units of the mean free path l = v0/nu, constant in the HCS): dr = c dtau.
   For a particle whose u is constant on [tau_a, tau_b], Delta r = u Phi(tau_a, tau_b) with
   Phi = int dtau / v0_u(tau).  E(tau) is treated as exponential between "events" (impurity
   collisions, samples, rescales), where it is known:
     Phi = (tau_b - tau_a) / v0_u(E_a) * expm1(y)/y,   y = ln(E_a/E_b)/2.
*/
#define _DEFAULT_SOURCE /* madvise */
#include "../core/immiximpl.h"
#include <immix/dsmc.h>
#include <immix/hcs.h>
#include <gsl/gsl_rng.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_statistics_double.h>
#include <gsl/gsl_fit.h>
#include <gsl/gsl_cdf.h>
#include <math.h>
#include <string.h>
#include <stddef.h>
#include <errno.h>
#include <unistd.h>
#include <stdlib.h>
#include <sys/mman.h>
#include "dsmcrng.h"

#if defined(__GNUC__)
  #define DSMC_INLINE static inline __attribute__((always_inline))
  #define DSMC_UNLIKELY(x) __builtin_expect(!!(x), 0)
#else
  #define DSMC_INLINE static inline
  #define DSMC_UNLIKELY(x) (x)
#endif

#define DSMC_MAGIC   "IMMIX-DSMC-STATE-2"
#define DSMC_NLAGREC(par) (IMMIX_DSMC_NMOM + 3 * ((par)->nlag + 1))

/* a PETSc object (PETSCHEADER: communicator PETSC_COMM_SELF -- one replica -- and references) */
struct _p_ImmixDSMC {
  PETSCHEADER(struct _ImmixNoOps);
  ImmixMixture    mix;      /* with x1 = N1/N                                  */
  ImmixDSMCParams par;
  PetscInt        replica;
  PetscInt        N, N1, N2, d, st, ntrack;
  double          h;        /* 2/N                                             */
  double          A[4], B[4], K[4]; /* pair p = 2 s_i + s_j (0 = impurity)     */
  double          m[2];
  double         *u, *uraw; /* N*st velocities, 64-byte aligned                */
  double         *r;        /* ntrack*d displacements                          */
  double         *phil;     /* Phi at the last update of each tracked impurity  */
  double         *hr, *hc;  /* ring buffers (nlag+1) x ntrack x d               */
  uint64_t        nhist;    /* lag samples taken                               */
  gsl_rng        *rng;
  uint64_t        ncoll, nequil, ntotal;
  uint64_t        every_imp, every_full, every_lag, every_resc;
  double          E;                   /* tracked kinetic energy (u units)       */
  double          Ea, phia;            /* Phi anchor                            */
  uint64_t        na;
  double          lnscale;             /* ln E_true = ln E - lnscale            */
  double          lnE0;                /* ln E_true(0) = ln(N d mbar/4)          */
  double          lambda_ref;          /* exact lambda at N1/N (eq. 3.7)         */
  uint64_t        win_L, nsamp;        /* window in impurity samples; samples so far */
  double         *lnring;              /* ln E_true of the last 2 win_L + 1 samples */
  double          lnE_prev;
  uint64_t        n_prev;
  int             have_prev;
  double         *res;                 /* result record                         */
};

/*@
   ImmixDSMCParamsSetDefaults - the default parameters of the binary homogeneous DSMC

   Not collective

   Output Parameter:
.  p - N = 1e5, tau_sample = 1000, sample_dt = 0.1, full_dt = 2, rescale_dt = 10, nlag = 200,
       ntrack = 100, nblocks = 10, seed 1, generator taus2; tau_equil, lag_max and
       ens_window -1 (auto: the caller sets them; ImmixDSMCCreate() refuses tau_equil < 0 and
       lag_max <= 0, ens_window <= 0 means the automatic window)

.seealso: ImmixDSMCCreate(), docs/dsmc.md
@*/
PetscErrorCode ImmixDSMCParamsSetDefaults(ImmixDSMCParams *p)
{
  PetscFunctionBegin;
  PetscCall(PetscMemzero(p, sizeof(*p)));
  p->N          = 100000;
  p->tau_equil  = -1; /* auto */
  p->tau_sample = 1000;
  p->sample_dt  = 0.1;
  p->full_dt    = 2.0;
  p->rescale_dt = 10.0;
  p->lag_max    = -1; /* auto */
  p->nlag       = 200;
  p->ntrack     = 100;
  p->nblocks    = 10;
  p->ens_window = -1; /* auto */
  p->seed       = 1;
  PetscCall(PetscStrncpy(p->rng, "taus2", sizeof(p->rng)));
  PetscFunctionReturn(0);
}

/*@
   ImmixDSMCImpurities - the number of impurities N1 = round(x1 N) of a run of N particles

   Not collective

   Input Parameters:
+  mix - the binary mixture
-  N - the number of particles

   Notes:
   The command refuses N1 < 1; the simulated mole fraction is N1/N.

.seealso: ImmixDSMCCreate()
@*/
PetscInt ImmixDSMCImpurities(const ImmixMixture *mix, PetscInt N)
{
  return (PetscInt)llround((double)mix->x1 * (double)N);
}

/*@
   ImmixDSMCResultSize - the number of doubles in the result record of one replica

   Not collective

   Input Parameter:
.  par - the parameters

   Notes:
   nblocks records, each of IMMIX_DSMC_NMOM moments and the MSD, VACF and count per lag.

.seealso: ImmixDSMCGetResult(), ImmixDSMCStatistics()
@*/
PetscInt ImmixDSMCResultSize(const ImmixDSMCParams *par)
{
  return par->nblocks * DSMC_NLAGREC(par);
}

/*@
   ImmixDSMCReplicaSeed - the seed given to gsl_rng_set() for replica r: a 64-bit mix of the base seed and r

   Not collective

   Input Parameters:
+  seed - the base seed
-  replica - the replica index

   Notes:
   The splitmix64 finaliser decorrelates neighbouring (seed, replica) pairs; the result is
   truncated to 32 bits (GSL generators use 32 bits of the seed) and never 0.

.seealso: ImmixDSMCCreate()
@*/
unsigned long ImmixDSMCReplicaSeed(unsigned long seed, PetscInt replica)
{
  uint64_t z = (uint64_t)seed * 0x9E3779B97F4A7C15ULL + (uint64_t)replica + 1;
  z          = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z          = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  z          = z ^ (z >> 31);
  z &= 0xffffffffUL; /* gsl generators use 32 bits of the seed */
  return (unsigned long)(z ? z : 1);
}

static const gsl_rng_type *RngType(const char name[])
{
  if (!strcmp(name, "taus2")) return gsl_rng_taus2;
  if (!strcmp(name, "taus113")) return gsl_rng_taus113;
  if (!strcmp(name, "mt19937")) return gsl_rng_mt19937;
  return NULL;
}

/* ---------------------------------------------------------------- random numbers */
/* the fast draws of dsmcrng.h (shared with the s-species DSMC, src/dsmc/multi.c) */
/* ---------------------------------------------------------------- Phi bookkeeping */
static inline double InvV0(const ImmixDSMC s, double E)
{
  return sqrt((double)s->N * s->d * s->mix.mbar / (4.0 * E));
}

/* Phi at collision count n with energy E there (from the anchor) */
static inline double PhiAt(const ImmixDSMC s, uint64_t n, double E)
{
  double dt = (double)(n - s->na) * s->h, y, f;
  if (n == s->na) return s->phia;
  y = 0.5 * log(s->Ea / E);
  f = fabs(y) < 1e-5 ? 1.0 + y / 2 + y * y / 6 : expm1(y) / y;
  return s->phia + dt * InvV0(s, s->Ea) * f;
}

static inline void Anchor(ImmixDSMC s, uint64_t n, double E, double phi)
{
  s->na   = n;
  s->Ea   = E;
  s->phia = phi;
}

static inline void Flush(ImmixDSMC s, PetscInt p, double phi)
{
  const double  dphi = phi - s->phil[p];
  const double *up   = s->u + (size_t)p * s->st;
  for (PetscInt k = 0; k < s->d; k++) s->r[p * s->d + k] += up[k] * dphi;
  s->phil[p] = phi;
}

/* ---------------------------------------------------------------- the collision loop */
/* advances s->ncoll by n (no sample/rescale event inside).  Software-pipelined in blocks of
   DSMC_BLOCK collisions (docs/dsmc.md, Performance): the pairs and directions of block b + 1
   are drawn (in the same order as without pipelining: i, j, sigma per collision), then block b
   is collided while the two velocities of each collision of block b + 1 are prefetched, so
   that at N = 1e7 (the velocities, 320 MB in d = 3, live in DRAM) up to 2 DSMC_BLOCK misses are
   in flight behind a collision loop free of random-number calls and their rejection branches.
   The draws do not depend on the velocities, so drawing ahead changes neither the random
   stream nor any arithmetic: the trajectory is bit for bit that of the unpipelined loop.
   Nothing is drawn beyond the n-th collision, so chunking never changes the sequence either. */
/* DSMC_BLOCK, Draw, DrawBlock, DrawN, Prefetch: src/dsmc/dsmcrng.h (shared with the s-species loop) */

DSMC_INLINE void CollideLoop(ImmixDSMC s, uint64_t n, const int D, const int ST)
{
  DSMCRngGet     get = (DSMCRngGet)s->rng->type->get;
  void          *st  = s->rng->state;
  double        *u   = s->u;
  const uint32_t N = (uint32_t)s->N, N1 = (uint32_t)s->N1, ntr = (uint32_t)s->ntrack;
  const double   A[4] = {s->A[0], s->A[1], s->A[2], s->A[3]}, B[4] = {s->B[0], s->B[1], s->B[2], s->B[3]}, K[4] = {s->K[0], s->K[1], s->K[2], s->K[3]};
  double         E    = s->E;
  uint64_t       nc   = s->ncoll; /* collisions done */
  const uint64_t stop = s->ncoll + n;
  DrawBlock      blk[2];
  unsigned       cur = 0, nb = (unsigned)PetscMin((uint64_t)DSMC_BLOCK, n);

  DrawN(get, st, s->rng, N, D, nb, &blk[0]);
  for (unsigned c = 0; c < nb; c++) Prefetch(u, ST, &blk[0], c);
  while (nb) {
    const DrawBlock *b  = &blk[cur];
    DrawBlock       *bn = &blk[cur ^ 1];
    const unsigned   nn = (unsigned)PetscMin((uint64_t)DSMC_BLOCK, stop - nc - nb);
    DrawN(get, st, s->rng, N, D, nn, bn);
    for (unsigned c = 0; c < nb; c++) {
      const uint32_t i = b->i[c], j = b->j[c];
      const double  *sg = b->sg + c * D;
      double         g  = 0;
      if (c < nn) Prefetch(u, ST, bn, c);
      const int p     = (int)(((i >= N1) << 1) | (j >= N1));
      double   *ui    = u + (size_t)i * ST, *uj = u + (size_t)j * ST;
      const int event = (i < ntr) | (j < ntr);
      double    phi   = 0;
      nc++;
      if (DSMC_UNLIKELY(event)) { /* a tracked impurity: bring its displacement up to tau_n */
        phi = PhiAt(s, nc, E);
        if (i < ntr) Flush(s, (PetscInt)i, phi);
        if (j < ntr) Flush(s, (PetscInt)j, phi);
      }
      for (int k = 0; k < D; k++) g += sg[k] * (ui[k] - uj[k]);
      const double ai = A[p] * g, aj = B[p] * g;
      for (int k = 0; k < D; k++) {
        ui[k] -= ai * sg[k]; /* eq. 2.4 (direct form) */
        uj[k] += aj * sg[k];
      }
      E += K[p] * g * g; /* Delta E = -(m_i m_j/(2(m_i+m_j)))(1-alpha_ij^2)(sigma.g)^2 */
      if (DSMC_UNLIKELY(event)) Anchor(s, nc, E, phi);
    }
    cur ^= 1;
    nb = nn;
  }
  s->E     = E;
  s->ncoll = stop;
}

static void CollideN(ImmixDSMC s, uint64_t n)
{
  if (s->d == 3 && s->st == 4) CollideLoop(s, n, 3, 4);
  else if (s->d == 2 && s->st == 2) CollideLoop(s, n, 2, 2);
  else CollideLoop(s, n, (int)s->d, (int)s->st);
}

/* the bound loop's draws: the pair, then pairs of coordinates until one falls in the unit
   disc (q stored in sg[c]); no direction transform */
DSMC_INLINE void BoundDrawN(DSMCRngGet get, void *st, uint32_t N, const int D, unsigned nb, DrawBlock *b)
{
  for (unsigned c = 0; c < nb; c++) {
    double x, y, q;
    b->i[c] = DSMCRandBelow(get, st, N);
    b->j[c] = DSMCRandBelow(get, st, N - 1);
    b->j[c] += (b->j[c] >= b->i[c]);
    do {
      x = DSMCRandSym(get, st);
      y = DSMCRandSym(get, st);
      q = x * x + y * y;
    } while (q >= 1.0 || (D == 2 && q == 0.0));
    b->sg[c] = q;
  }
}

/*@
   ImmixDSMCBoundLoop - the time-critical loop without the physics, the bound of the DSMC's speed

   Not collective

   Input Parameters:
+  s - the replica
-  ncoll - the number of collisions to imitate

   Output Parameter:
.  checksum - a sum of what was read, so the loop is not optimised away

   Notes:
   Draws the same random numbers and touches the same memory as ImmixDSMCRun() (docs/dsmc.md);
   it changes the generator's state.

.seealso: ImmixDSMCRun()
@*/
PetscErrorCode ImmixDSMCBoundLoop(ImmixDSMC s, uint64_t n, double *checksum)
{
  DSMCRngGet     get = (DSMCRngGet)s->rng->type->get;
  void          *st  = s->rng->state;
  double        *u   = s->u;
  const uint32_t N = (uint32_t)s->N;
  const int      ST = (int)s->st, D = (int)s->d;
  double         acc = 0;
  DrawBlock      blk[2];
  unsigned       cur = 0, nb = (unsigned)PetscMin((uint64_t)DSMC_BLOCK, n);
  uint64_t       left = n;

  PetscFunctionBegin;
  /* the same draws, the same block pipelining/prefetch, and the same loads/stores of u_i,
     u_j as CollideLoop; no direction transform (sqrt/division), no collision rule, no
     energy bookkeeping */
  *checksum = 0;
  if (!n) PetscFunctionReturn(0);
  PetscCheck(D == 2 || D == 3, PETSC_COMM_SELF, PETSC_ERR_SUP, "bound loop only for d = 2, 3");
  BoundDrawN(get, st, N, D, nb, &blk[0]);
  for (unsigned c = 0; c < nb; c++) Prefetch(u, ST, &blk[0], c);
  while (nb) {
    const DrawBlock *b  = &blk[cur];
    DrawBlock       *bn = &blk[cur ^ 1];
    const unsigned   nn = (unsigned)PetscMin((uint64_t)DSMC_BLOCK, left - nb);
    BoundDrawN(get, st, N, D, nn, bn);
    for (unsigned c = 0; c < nb; c++) {
      double      *ui = u + (size_t)b->i[c] * ST, *uj = u + (size_t)b->j[c] * ST;
      const double q  = b->sg[c];
      if (c < nn) Prefetch(u, ST, bn, c);
      for (int k = 0; k < D; k++) {
        const double t = ui[k] - uj[k];
        ui[k] += 1e-300 * q; /* the stores (values unchanged to rounding) */
        uj[k] -= 1e-300 * q;
        acc += t;
      }
    }
    left -= nb;
    cur ^= 1;
    nb = nn;
  }
  *checksum = acc;
  PetscFunctionReturn(0);
}

/* ---------------------------------------------------------------- events */
static void ExactTotals(const ImmixDSMC s, double *E, double P[])
{
  double e = 0;
  for (PetscInt k = 0; k < s->d; k++) P[k] = 0;
  for (PetscInt i = 0; i < s->N; i++) {
    const double  mi = s->m[i < s->N1 ? 0 : 1];
    const double *ui = s->u + (size_t)i * s->st;
    double        u2 = 0;
    for (PetscInt k = 0; k < s->d; k++) {
      u2 += ui[k] * ui[k];
      P[k] += mi * ui[k];
    }
    e += 0.5 * mi * u2;
  }
  *E = e;
}

/* flush all displacements, remove the total momentum, rescale to v0_u = 1, reset Phi */
static void Rescale(ImmixDSMC s)
{
  double       P[16], E, M = s->N1 * s->m[0] + s->N2 * s->m[1], Et, f;
  const double phi = PhiAt(s, s->ncoll, s->E);

  for (PetscInt p = 0; p < s->ntrack; p++) Flush(s, p, phi);
  ExactTotals(s, &E, P);
  for (PetscInt i = 0; i < s->N; i++)
    for (PetscInt k = 0; k < s->d; k++) s->u[(size_t)i * s->st + k] -= P[k] / M;
  ExactTotals(s, &E, P);
  Et = (double)s->N * s->d * s->mix.mbar / 4.0; /* v0_u = 1 */
  f  = sqrt(Et / E);
  for (size_t i = 0; i < (size_t)s->N * s->st; i++) s->u[i] *= f;
  s->lnscale += log(f * f * E / s->E); /* keeps ln E_true continuous */
  s->E = f * f * E;
  for (PetscInt p = 0; p < s->ntrack; p++) s->phil[p] = 0;
  Anchor(s, s->ncoll, s->E, 0.0);
}

static inline double *Block(ImmixDSMC s)
{
  const uint64_t ns = s->ntotal - s->nequil;
  uint64_t       b  = (s->ncoll - s->nequil - 1) * (uint64_t)s->par.nblocks / ns;
  if (b >= (uint64_t)s->par.nblocks) b = (uint64_t)s->par.nblocks - 1;
  return s->res + b * (size_t)DSMC_NLAGREC(&s->par);
}

static void SampleImpurities(ImmixDSMC s)
{
  double      *blk = Block(s);
  double       S1 = 0, Q1 = 0, v02, T, lnE;
  const double m1  = s->m[0];
  for (PetscInt i = 0; i < s->N1; i++) {
    const double *ui = s->u + (size_t)i * s->st;
    double        u2 = 0;
    for (PetscInt k = 0; k < s->d; k++) u2 += ui[k] * ui[k];
    S1 += m1 * u2;
    Q1 += u2 * u2;
  }
  T   = 2.0 * s->E / ((double)s->N * s->d);
  v02 = 2.0 * T / s->mix.mbar;
  blk[IMMIX_DSMC_M_T1] += S1 / (s->N1 * s->d) / T;
  blk[IMMIX_DSMC_M_T2] += (2.0 * s->E - S1) / (s->N2 * s->d) / T;
  blk[IMMIX_DSMC_M_E1E] += S1 / (2.0 * s->E);
  blk[IMMIX_DSMC_M_L41] += s->mix.x[0] * (Q1 / s->N1) / (v02 * v02);
  blk[IMMIX_DSMC_M_NIMP] += 1;
  lnE = log(s->E) - s->lnscale;
  {
    /* windowed ensemble estimators: lnE of the last 2L+1 impurity samples in a ring */
    const uint64_t L = s->win_L, ring = 2 * L + 1;
    const double   sw = (double)(L * s->every_imp) * s->h;
    s->lnring[s->nsamp % ring] = lnE;
    if (s->nsamp >= L) {
      const double w = exp(lnE - s->lnring[(s->nsamp - L) % ring] - s->lambda_ref * sw);
      blk[IMMIX_DSMC_M_WS] += w;
      blk[IMMIX_DSMC_M_WSE1] += w * S1 / (2.0 * s->E);
      blk[IMMIX_DSMC_M_WSSQ] += w * w;
      blk[IMMIX_DSMC_M_NWS] += 1;
    }
    if (s->nsamp >= 2 * L) {
      blk[IMMIX_DSMC_M_W2S] += exp(lnE - s->lnring[(s->nsamp - 2 * L) % ring] - 2 * s->lambda_ref * sw);
      blk[IMMIX_DSMC_M_NW2S] += 1;
    }
    s->nsamp++;
  }
  if (s->have_prev) {
    blk[IMMIX_DSMC_M_LNE] += lnE - s->lnE_prev;
    blk[IMMIX_DSMC_M_DTAU] += (double)(s->ncoll - s->n_prev) * s->h;
  }
  s->have_prev = 1;
  s->lnE_prev  = lnE;
  s->n_prev    = s->ncoll;
}

static void SampleFull(ImmixDSMC s)
{
  double *blk = Block(s), Q2 = 0, T, v02;
  for (PetscInt i = s->N1; i < s->N; i++) {
    const double *ui = s->u + (size_t)i * s->st;
    double        u2 = 0;
    for (PetscInt k = 0; k < s->d; k++) u2 += ui[k] * ui[k];
    Q2 += u2 * u2;
  }
  T   = 2.0 * s->E / ((double)s->N * s->d);
  v02 = 2.0 * T / s->mix.mbar;
  blk[IMMIX_DSMC_M_L42] += s->mix.x[1] * (Q2 / s->N2) / (v02 * v02);
  blk[IMMIX_DSMC_M_NFULL] += 1;
}

static void SampleLag(ImmixDSMC s)
{
  const PetscInt d = s->d, nt = s->ntrack, L = s->par.nlag, ring = L + 1;
  const double   phi = PhiAt(s, s->ncoll, s->E), iv0 = InvV0(s, s->E);
  double        *blk = Block(s), *msd = blk + IMMIX_DSMC_NMOM, *vacf = msd + ring, *cnt = vacf + ring;
  const PetscInt slot = (PetscInt)(s->nhist % (uint64_t)ring);
  const PetscInt kmax = (PetscInt)PetscMin((uint64_t)L, s->nhist);

  Anchor(s, s->ncoll, s->E, phi);
  for (PetscInt p = 0; p < nt; p++) {
    double *rn = s->hr + ((size_t)slot * nt + p) * d, *cn = s->hc + ((size_t)slot * nt + p) * d;
    Flush(s, p, phi);
    for (PetscInt k = 0; k < d; k++) {
      rn[k] = s->r[p * d + k];
      cn[k] = s->u[(size_t)p * s->st + k] * iv0;
    }
  }
  for (PetscInt k = 0; k <= kmax; k++) {
    const PetscInt sl = (PetscInt)((s->nhist - (uint64_t)k) % (uint64_t)ring);
    double         a = 0, b = 0;
    for (PetscInt p = 0; p < nt; p++) {
      const double *rn = s->hr + ((size_t)slot * nt + p) * d, *cn = s->hc + ((size_t)slot * nt + p) * d;
      const double *ro = s->hr + ((size_t)sl * nt + p) * d, *co = s->hc + ((size_t)sl * nt + p) * d;
      for (PetscInt q = 0; q < d; q++) {
        const double dr = rn[q] - ro[q];
        a += dr * dr;
        b += cn[q] * co[q];
      }
    }
    msd[k] += a;
    vacf[k] += b;
    cnt[k] += nt;
  }
  s->nhist++;
}

static inline uint64_t NextMultiple(uint64_t n, uint64_t every)
{
  return (n / every + 1) * every;
}

/*@
   ImmixDSMCRun - advances the replica by at most maxcoll collisions (logged as ImmixDSMCRun)

   Not collective

   Input Parameters:
+  s - the replica
-  maxcoll - the most collisions in this call

   Output Parameter:
.  done - PETSC_TRUE when equilibration and sampling are complete

   Notes:
   Each collision picks a pair uniformly among all N particles (omega_ij = x_j nu) and
   advances tau by 2/N.  Rescaling, samples and lags are placed by collision count, so how a
   run is chopped into calls never changes its trajectory.

.seealso: ImmixDSMCCreate(), ImmixDSMCGetProgress(), ImmixDSMCGetResult(), ImmixDSMCSave()
@*/
PetscErrorCode ImmixDSMCRun(ImmixDSMC s, uint64_t maxcoll, PetscBool *done)
{
  uint64_t stop;

  PetscFunctionBegin;
  PetscValidHeaderSpecific(s, IMMIX_DSMC_CLASSID, 1);
  PetscCall(PetscLogEventBegin(IMMIX_DSMC_Run, s, 0, 0, 0));
  stop = s->ncoll + PetscMin(maxcoll, s->ntotal - s->ncoll);
  while (s->ncoll < stop) {
    uint64_t next = stop;
    next          = PetscMin(next, NextMultiple(s->ncoll, s->every_resc));
    if (s->ncoll + 1 >= s->nequil) {
      next = PetscMin(next, NextMultiple(s->ncoll, s->every_imp));
      next = PetscMin(next, NextMultiple(s->ncoll, s->every_full));
      if (s->ntrack > 0) next = PetscMin(next, NextMultiple(s->ncoll, s->every_lag));
    } else next = PetscMin(next, s->nequil);
    CollideN(s, next - s->ncoll);
    /* events at s->ncoll, in a fixed order */
    if (s->ncoll % s->every_resc == 0) Rescale(s);
    if (s->ncoll > s->nequil) {
      if (s->ncoll % s->every_imp == 0) SampleImpurities(s);
      if (s->ncoll % s->every_full == 0) SampleFull(s);
    }
    if (s->ntrack > 0 && s->ncoll >= s->nequil && s->ncoll < s->ntotal && s->ncoll % s->every_lag == 0) SampleLag(s);
  }
  PetscCall(PetscLogEventEnd(IMMIX_DSMC_Run, s, 0, 0, 0));
  *done = s->ncoll >= s->ntotal ? PETSC_TRUE : PETSC_FALSE;
  PetscFunctionReturn(0);
}

/*@
   ImmixDSMCGetProgress - how far the replica has run

   Not collective

   Input Parameter:
.  s - the replica

   Output Parameters:
+  ncoll - collisions so far (may be NULL)
.  ntotal - collisions of the whole run, equilibration and sampling (may be NULL)
-  sampling - PETSC_TRUE once equilibration is over (may be NULL)

.seealso: ImmixDSMCRun()
@*/
PetscErrorCode ImmixDSMCGetProgress(ImmixDSMC s, uint64_t *n, uint64_t *nt, PetscBool *sampling)
{
  PetscFunctionBegin;
  if (n) *n = s->ncoll;
  if (nt) *nt = s->ntotal;
  if (sampling) *sampling = s->ncoll >= s->nequil ? PETSC_TRUE : PETSC_FALSE;
  PetscFunctionReturn(0);
}

/*@
   ImmixDSMCGetResult - copies the replica's accumulated result record

   Not collective

   Input Parameter:
.  s - the replica

   Output Parameter:
.  res - ImmixDSMCResultSize() doubles

.seealso: ImmixDSMCStatistics(), ImmixDSMCResultSize()
@*/
PetscErrorCode ImmixDSMCGetResult(ImmixDSMC s, double res[])
{
  PetscFunctionBegin;
  PetscCall(PetscArraycpy(res, s->res, ImmixDSMCResultSize(&s->par)));
  PetscFunctionReturn(0);
}

/* ---------------------------------------------------------------- create / destroy */
static uint64_t Every(double dt, double h)
{
  double n = floor(dt / h + 0.5);
  return n < 1 ? 1 : (uint64_t)n;
}

/* the velocity array: 64-byte aligned; from 4 MB on, 2 MB aligned and marked for transparent
   huge pages (madvise; a hint, ignored where THP is off): the collision loop touches two random
   particles per collision, and with 4 kB pages at N = 1e7 nearly every access is also a TLB
   miss (docs/dsmc.md, Performance) */
static PetscErrorCode AllocateVelocities(ImmixDSMC s)
{
  const size_t bytes = sizeof(double) * ((size_t)s->N * s->st + 8);
  const size_t align = bytes >= ((size_t)4 << 20) ? ((size_t)2 << 20) : 64;
  const size_t len   = (bytes + align - 1) / align * align;
  void        *p     = NULL;

  PetscFunctionBegin;
  PetscCheck(posix_memalign(&p, align, len) == 0 && p, PETSC_COMM_SELF, PETSC_ERR_MEM, "dsmc: cannot allocate %.3g MB of velocities", (double)len / 1e6);
#if defined(MADV_HUGEPAGE)
  if (align > 64) (void)madvise(p, len, MADV_HUGEPAGE);
#endif
  s->uraw = (double *)p;
  s->u    = (double *)p;
  PetscFunctionReturn(0);
}

/* the window s of the ensemble estimators in impurity samples (*L) and in tau (*sw), and
   lambda_ref (eq. 3.7); mix at the simulated x1 = N1/N.  Auto (ens_window <= 0): 5
   relaxation times 1/|lambda1^(0) - lambda2^(0)| of the impurity energy, at most tau_sample/4 */
static PetscErrorCode EnsWindow(const ImmixMixture *mix, const ImmixDSMCParams *par, uint64_t *L, double *sw, double *lambda_ref)
{
  ImmixHCS     hcs, ht;
  const double hs = (double)Every(par->sample_dt, 2.0 / par->N) * 2.0 / par->N; /* tau between impurity samples */
  double       w  = par->ens_window;

  PetscFunctionBegin;
  PetscCall(ImmixHCSCompute(mix, &hcs));
  *lambda_ref = hcs.lambda;
  if (!(w > 0)) {
    PetscCall(ImmixHCSTracer(mix, &ht));
    const double gap = fabs(ht.lambda0[0] - ht.lambda0[1]);
    w                = gap > 0 ? PetscMin(5.0 / gap, par->tau_sample / 4) : par->tau_sample / 4;
  }
  *L  = Every(w, hs);
  *sw = (double)*L * hs;
  PetscFunctionReturn(0);
}

/* fills a zeroed object; on error the caller destroys it (everything allocated is in s) */
static PetscErrorCode SetUp(ImmixDSMC s, const ImmixMixture *mix0, const ImmixDSMCParams *par, PetscInt replica)
{
  const gsl_rng_type *T = RngType(par->rng);

  PetscFunctionBegin;
  PetscCheck(T, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "option -dsmc_rng = %s: allowed generators are taus2, taus113, mt19937", par->rng);
  s->par     = *par;
  s->replica = replica;
  s->mix     = *mix0;
  s->N       = par->N;
  s->N1      = ImmixDSMCImpurities(mix0, par->N);
  s->N2      = s->N - s->N1;
  PetscCheck(s->N1 >= 1, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "round(x1 N) = round(%g * %" PetscInt_FMT ") = %" PetscInt_FMT ": no impurity to simulate; raise -N or -x1", (double)mix0->x1, par->N, s->N1);
  PetscCheck(s->N2 >= 1, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "round((1 - x1) N) = 0: no gas particle to simulate; lower -x1 or raise -N");
  PetscCheck(s->N >= 2 && s->N <= 2147483647, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "option -N = %" PetscInt_FMT " must be in [2, 2^31-1]", s->N);
  s->mix.x1 = (PetscReal)s->N1 / (PetscReal)s->N;
  PetscCall(ImmixMixtureSetUp(&s->mix));
  s->d      = s->mix.d;
  PetscCheck(s->d <= 8, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "dsmc: option -d = %" PetscInt_FMT " is larger than 8", s->d);
  s->st     = s->d == 3 ? 4 : s->d;
  s->ntrack = PetscMin(par->ntrack, s->N1);
  s->h      = 2.0 / (double)s->N;
  PetscCheck(par->lag_max > 0 && par->nlag >= 2 && par->nblocks >= 1 && par->tau_equil >= 0 && par->tau_sample > 0, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "dsmc parameters not set up (lag_max, nlag, nblocks, tau_equil, tau_sample)");
  s->nequil     = (uint64_t)floor(par->tau_equil / s->h + 0.5);
  s->ntotal     = s->nequil + Every(par->tau_sample, s->h);
  s->every_imp  = Every(par->sample_dt, s->h);
  s->every_full = Every(par->full_dt, s->h);
  s->every_resc = Every(par->rescale_dt, s->h);
  s->every_lag  = Every(par->lag_max / par->nlag, s->h);
  PetscCall(EnsWindow(&s->mix, par, &s->win_L, &s->par.ens_window, &s->lambda_ref));
  s->lnE0       = log((double)s->N * s->d * s->mix.mbar / 4.0); /* v0_u = 1 */
  s->m[0]       = s->mix.m[0];
  s->m[1]       = s->mix.m[1];
  for (int a = 0; a < 2; a++)
    for (int b = 0; b < 2; b++) {
      const int    p  = 2 * a + b;
      const double al = s->mix.alpha[a][b];
      s->A[p]         = s->mix.mred[b][a] * (1 + al); /* mu_ji (1 + alpha_ij) */
      s->B[p]         = s->mix.mred[a][b] * (1 + al); /* mu_ij (1 + alpha_ij) */
      s->K[p]         = -0.5 * s->m[a] * s->m[b] / (s->m[a] + s->m[b]) * (1 - al * al);
    }
  PetscCall(AllocateVelocities(s));
  PetscCall(PetscCalloc1((size_t)PetscMax(1, s->ntrack) * s->d, &s->r));
  PetscCall(PetscCalloc1((size_t)PetscMax(1, s->ntrack), &s->phil));
  PetscCall(PetscCalloc1((size_t)(par->nlag + 1) * PetscMax(1, s->ntrack) * s->d, &s->hr));
  PetscCall(PetscCalloc1((size_t)(par->nlag + 1) * PetscMax(1, s->ntrack) * s->d, &s->hc));
  PetscCall(PetscCalloc1((size_t)ImmixDSMCResultSize(par), &s->res));
  PetscCall(PetscCalloc1((size_t)(2 * s->win_L + 1), &s->lnring));
  s->rng = gsl_rng_alloc(T);
  PetscCheck(s->rng, PETSC_COMM_SELF, PETSC_ERR_MEM, "gsl_rng_alloc failed");
  PetscCheck(gsl_rng_min(s->rng) == 0 && gsl_rng_max(s->rng) == 0xffffffffUL, PETSC_COMM_SELF, PETSC_ERR_SUP, "generator %s does not give full 32-bit output", par->rng);
  gsl_rng_set(s->rng, ImmixDSMCReplicaSeed(par->seed, replica));
  PetscFunctionReturn(0);
}

static PetscErrorCode Allocate(ImmixDSMC *out, const ImmixMixture *mix0, const ImmixDSMCParams *par, PetscInt replica)
{
  ImmixDSMC      s;
  PetscErrorCode ierr;

  PetscFunctionBegin;
  *out = NULL;
  PetscCall(ImmixInitializePackage());
  PetscCall(PetscHeaderCreate(s, IMMIX_DSMC_CLASSID, "ImmixDSMC", "homogeneous DSMC replica (docs/dsmc.md)", "ImmixDSMC", PETSC_COMM_SELF, ImmixDSMCDestroy, NULL));
  ierr = SetUp(s, mix0, par, replica);
  if (ierr) {
    PetscCall(ImmixDSMCDestroy(&s));
    PetscCall(ierr);
  }
  *out = s;
  PetscFunctionReturn(0);
}

/*@
   ImmixDSMCCreate - one replica of the homogeneous DSMC of a binary inelastic Maxwell mixture (class IMMIX_DSMC_CLASSID)

   Not collective

   Input Parameters:
+  mix - the binary mixture
.  par - the parameters (every auto value resolved)
-  replica - the replica index (its seed: ImmixDSMCReplicaSeed())

   Output Parameter:
.  out - the replica: Maxwellian start at equal temperatures, zero total momentum; destroy
         it with ImmixDSMCDestroy()

   Notes:
   The simulated mole fraction is N1/N (ImmixDSMCImpurities()).  The collision rule is seed
   eq. 2.4 with sigma uniform on the unit sphere (docs/dsmc.md).

   Errors: PETSC_ERR_SUP for a mixture that is not binary or a generator without full
   32-bit output; PETSC_ERR_USER_INPUT for an unknown generator, no impurity or no gas
   particle (N1 = 0 or N1 = N), N outside [2, 2^31-1] or d > 8; PETSC_ERR_ARG_OUTOFRANGE for
   parameters not set up (lag_max, nlag, nblocks, tau_equil, tau_sample).

.seealso: ImmixDSMCParamsSetDefaults(), ImmixDSMCRun(), ImmixDSMCLoad()
@*/
PetscErrorCode ImmixDSMCCreate(const ImmixMixture *mix, const ImmixDSMCParams *par, PetscInt replica, ImmixDSMC *out)
{
  ImmixDSMC s;

  PetscFunctionBegin;
  PetscCall(ImmixMixtureCheckBinary(mix, "the DSMC"));
  PetscCall(ImmixMixtureCheckDilute(mix, "the binary Maxwell DSMC"));
  PetscCall(Allocate(&s, mix, par, replica));
  /* Maxwellian start at equal temperatures, zero total momentum, v0_u = 1 */
  for (PetscInt i = 0; i < s->N; i++) {
    const double sd = 1.0 / sqrt(s->m[i < s->N1 ? 0 : 1]);
    for (PetscInt k = 0; k < s->st; k++) s->u[(size_t)i * s->st + k] = k < s->d ? gsl_ran_gaussian_ziggurat(s->rng, sd) : 0.0;
  }
  {
    double P[16];
    ExactTotals(s, &s->E, P);
  }
  Anchor(s, 0, s->E, 0.0);
  Rescale(s);
  s->lnscale = 0;
  *out       = s;
  PetscFunctionReturn(0);
}

/*@
   ImmixDSMCDestroy - drops one reference; the last frees the replica

   Not collective

   Input Parameter:
.  ps - the replica; set to NULL (NULL is a no-op)

.seealso: ImmixDSMCCreate()
@*/
PetscErrorCode ImmixDSMCDestroy(ImmixDSMC *ps)
{
  ImmixDSMC s;

  PetscFunctionBegin;
  ImmixObjectDereference(ps, IMMIX_DSMC_CLASSID);
  s = *ps;
  if (s->rng) gsl_rng_free(s->rng);
  free(s->uraw);
  s->uraw = NULL;
  PetscCall(PetscFree(s->r));
  PetscCall(PetscFree(s->phil));
  PetscCall(PetscFree(s->hr));
  PetscCall(PetscFree(s->hc));
  PetscCall(PetscFree(s->res));
  PetscCall(PetscFree(s->lnring));
  PetscCall(PetscHeaderDestroy(ps));
  PetscFunctionReturn(0);
}

/* ---------------------------------------------------------------- checkpoint streams */
#define FNV_OFFSET 0xcbf29ce484222325ULL
#define FNV_PRIME  0x100000001b3ULL

/*@C
   ImmixDSMCStreamInit - starts a checkpoint stream on a FILE, with an empty running checksum

   Not collective

   Input Parameters:
+  fp - the file, open for reading or writing
-  name - its name for messages (NULL: "(checkpoint)"; borrowed)

   Output Parameter:
.  st - the stream

.seealso: ImmixDSMCStreamWrite(), ImmixDSMCStreamRead(), ImmixDSMCStreamChecksum()
@*/
PetscErrorCode ImmixDSMCStreamInit(ImmixDSMCStream *st, FILE *fp, const char name[])
{
  PetscFunctionBegin;
  PetscCall(PetscMemzero(st, sizeof(*st)));
  st->fp   = fp;
  st->name = name ? name : "(checkpoint)";
  st->hash = FNV_OFFSET;
  PetscFunctionReturn(0);
}

/* FNV-1a over 64-bit little-endian words (a flipped bit changes every later state: each step
   is a bijection of the 64-bit state); bytes that do not fill a word wait in tail[] */
/*@
   ImmixDSMCStreamHash - adds bytes to the stream's checksum without I/O

   Not collective

   Input Parameters:
+  st - the stream
.  buf - the bytes
-  n - their number

   Notes:
   FNV-1a over 64-bit little-endian words (each step is a bijection of the 64-bit state, so
   a flipped bit changes every later state); bytes that do not fill a word wait for the next.

.seealso: ImmixDSMCStreamChecksum()
@*/
void ImmixDSMCStreamHash(ImmixDSMCStream *st, const void *buf, size_t n)
{
  const unsigned char *p = (const unsigned char *)buf;
  uint64_t             w;

  st->nbytes += n;
  while (n && st->ntail) {
    st->tail[st->ntail++] = *p++;
    n--;
    if (st->ntail == 8) {
      memcpy(&w, st->tail, 8);
      st->hash  = (st->hash ^ w) * FNV_PRIME;
      st->ntail = 0;
    }
  }
  for (; n >= 8; n -= 8, p += 8) {
    memcpy(&w, p, 8);
    st->hash = (st->hash ^ w) * FNV_PRIME;
  }
  while (n--) st->tail[st->ntail++] = *p++;
}

/*@
   ImmixDSMCStreamChecksum - the checksum of everything through the stream so far, byte count included

   Not collective

   Input Parameter:
.  st - the stream (unchanged)

.seealso: ImmixDSMCStreamHash(), ImmixDSMCStreamWriteFramed()
@*/
uint64_t ImmixDSMCStreamChecksum(const ImmixDSMCStream *st)
{
  uint64_t h = st->hash, w = 0;
  if (st->ntail) {
    memcpy(&w, st->tail, (size_t)st->ntail);
    h = (h ^ w) * FNV_PRIME;
  }
  return (h ^ st->nbytes) * FNV_PRIME; /* the length too */
}

/*@
   ImmixDSMCStreamWrite - writes bytes to the stream and adds them to its checksum

   Not collective

   Input Parameters:
+  st - the stream
.  buf - the bytes
-  n - their number

   Errors: PETSC_ERR_FILE_OPEN naming the file and strerror(errno) on a failed write.

.seealso: ImmixDSMCStreamRead()
@*/
PetscErrorCode ImmixDSMCStreamWrite(ImmixDSMCStream *st, const void *buf, size_t n)
{
  PetscFunctionBegin;
  if (!n) PetscFunctionReturn(0);
  errno = 0;
  PetscCheck(fwrite(buf, 1, n, st->fp) == n, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "cannot write the checkpoint %s: %s", st->name, errno ? strerror(errno) : "write error");
  ImmixDSMCStreamHash(st, buf, n);
  PetscFunctionReturn(0);
}

/*@
   ImmixDSMCStreamRead - reads bytes from the stream and adds them to its checksum

   Not collective

   Input Parameters:
+  st - the stream
-  n - the number of bytes

   Output Parameter:
.  buf - the bytes

   Errors: PETSC_ERR_USER_INPUT ("truncated or unreadable") on a short read.

.seealso: ImmixDSMCStreamWrite()
@*/
PetscErrorCode ImmixDSMCStreamRead(ImmixDSMCStream *st, void *buf, size_t n)
{
  PetscFunctionBegin;
  if (!n) PetscFunctionReturn(0);
  PetscCheck(fread(buf, 1, n, st->fp) == n, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "checkpoint %s is truncated or unreadable", st->name);
  ImmixDSMCStreamHash(st, buf, n);
  PetscFunctionReturn(0);
}

/*@C
   ImmixDSMCStreamWriteFramed - writes a framed checkpoint file: magic, length, payload, checksum

   Not collective

   Input Parameters:
+  fp - the file, open for writing at its start
.  name - its name for messages
.  magic - 32 bytes naming the format
.  body - writes the payload to the stream it is given
-  ctx - body's context

   Notes:
   The layout is magic[32], the total length, the payload written by body, and the checksum
   over payload, magic and length.  The length is written last (it is 0 until the
   checkpoint is complete), then fflush and fsync.  Shared by immix dsmc and dsmc-spatial.

   Errors: PETSC_ERR_FILE_OPEN on a failed write, seek, flush or sync; body's errors.

.seealso: ImmixDSMCStreamInit(), ImmixDSMCSave()
@*/
PetscErrorCode ImmixDSMCStreamWriteFramed(FILE *fp, const char name[], const char magic_in[32], ImmixDSMCStreamBodyFn body, void *ctx)
{
  char            magic[32];
  uint64_t        len = 0, sum;
  ImmixDSMCStream head, st;

  PetscFunctionBegin;
  memcpy(magic, magic_in, sizeof(magic));
  PetscCall(ImmixDSMCStreamInit(&head, fp, name));
  PetscCall(ImmixDSMCStreamWrite(&head, magic, sizeof(magic)));
  PetscCall(ImmixDSMCStreamWrite(&head, &len, sizeof(len)));
  PetscCall(ImmixDSMCStreamInit(&st, fp, name));
  PetscCall(body(ctx, &st));
  len = sizeof(magic) + sizeof(len) + st.nbytes + sizeof(sum);
  ImmixDSMCStreamHash(&st, magic, sizeof(magic));
  ImmixDSMCStreamHash(&st, &len, sizeof(len));
  sum = ImmixDSMCStreamChecksum(&st);
  PetscCall(ImmixDSMCStreamWrite(&head, &sum, sizeof(sum)));
  errno = 0;
  PetscCheck(fseek(fp, (long)sizeof(magic), SEEK_SET) == 0, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "cannot write the checkpoint %s: %s", name, strerror(errno));
  PetscCall(ImmixDSMCStreamWrite(&head, &len, sizeof(len)));
  PetscCheck(fflush(fp) == 0 && fsync(fileno(fp)) == 0, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "cannot write the checkpoint %s: %s", name, strerror(errno));
  PetscFunctionReturn(0);
}

/* ---------------------------------------------------------------- checkpoint of one replica */
/* One table of the saved scalars, used by both save and load.  check: the value follows from
   the mixture and parameters (Allocate computes it) and a loaded value must equal it; the
   others are the state.  Every scalar is stored as 8 bytes (int64, uint64 or double). */
typedef enum {
  SF_PINT,
  SF_U64,
  SF_INT,
  SF_REAL,
  SF_DBL
} StateType;
typedef struct {
  const char *name;
  StateType   type;
  size_t      off;
  PetscBool   check;
} StateField;
#define SFIELD(member, type, check) {#member, type, offsetof(struct _p_ImmixDSMC, member), check}
static const StateField state_fields[] = {
  SFIELD(N, SF_PINT, PETSC_TRUE),
  SFIELD(N1, SF_PINT, PETSC_TRUE),
  SFIELD(d, SF_PINT, PETSC_TRUE),
  SFIELD(ntrack, SF_PINT, PETSC_TRUE),
  SFIELD(replica, SF_PINT, PETSC_TRUE),
  SFIELD(par.nlag, SF_PINT, PETSC_TRUE),
  SFIELD(par.nblocks, SF_PINT, PETSC_TRUE),
  SFIELD(par.seed, SF_U64, PETSC_TRUE),
  SFIELD(mix.mu, SF_REAL, PETSC_TRUE),
  SFIELD(mix.x1, SF_REAL, PETSC_TRUE),
  SFIELD(mix.alpha[0][0], SF_REAL, PETSC_TRUE),
  SFIELD(mix.alpha[0][1], SF_REAL, PETSC_TRUE),
  SFIELD(mix.alpha[1][1], SF_REAL, PETSC_TRUE),
  SFIELD(nequil, SF_U64, PETSC_TRUE),
  SFIELD(ntotal, SF_U64, PETSC_TRUE),
  SFIELD(every_imp, SF_U64, PETSC_TRUE),
  SFIELD(every_full, SF_U64, PETSC_TRUE),
  SFIELD(every_lag, SF_U64, PETSC_TRUE),
  SFIELD(every_resc, SF_U64, PETSC_TRUE),
  SFIELD(lambda_ref, SF_DBL, PETSC_TRUE),
  SFIELD(win_L, SF_U64, PETSC_TRUE),
  SFIELD(ncoll, SF_U64, PETSC_FALSE),
  SFIELD(nhist, SF_U64, PETSC_FALSE),
  SFIELD(nsamp, SF_U64, PETSC_FALSE),
  SFIELD(na, SF_U64, PETSC_FALSE),
  SFIELD(n_prev, SF_U64, PETSC_FALSE),
  SFIELD(have_prev, SF_INT, PETSC_FALSE),
  SFIELD(E, SF_DBL, PETSC_FALSE),
  SFIELD(Ea, SF_DBL, PETSC_FALSE),
  SFIELD(phia, SF_DBL, PETSC_FALSE),
  SFIELD(lnscale, SF_DBL, PETSC_FALSE),
  SFIELD(lnE_prev, SF_DBL, PETSC_FALSE),
};
#undef SFIELD

/* the saved arrays (same table for save and load): member holding the pointer, length */
typedef struct {
  const char *name;
  size_t      off;
} StateArray;
static const StateArray state_arrays[] = {
  {"u",    offsetof(struct _p_ImmixDSMC, u)   },
  {"r",    offsetof(struct _p_ImmixDSMC, r)   },
  {"phil", offsetof(struct _p_ImmixDSMC, phil)},
  {"hr",   offsetof(struct _p_ImmixDSMC, hr)  },
  {"hc",   offsetof(struct _p_ImmixDSMC, hc)  },
  {"res",  offsetof(struct _p_ImmixDSMC, res) },
  {"lnring", offsetof(struct _p_ImmixDSMC, lnring)},
};

static size_t ArrayLength(const ImmixDSMC s, const char name[])
{
  const size_t nt = (size_t)PetscMax(1, s->ntrack), ring = (size_t)(s->par.nlag + 1) * nt * (size_t)s->d;
  if (!strcmp(name, "u")) return (size_t)s->N * (size_t)s->st;
  if (!strcmp(name, "r")) return nt * (size_t)s->d;
  if (!strcmp(name, "phil")) return nt;
  if (!strcmp(name, "hr") || !strcmp(name, "hc")) return ring;
  if (!strcmp(name, "lnring")) return (size_t)(2 * s->win_L + 1);
  return (size_t)ImmixDSMCResultSize(&s->par); /* res */
}

static void FieldGet(const ImmixDSMC s, const StateField *f, unsigned char v[8])
{
  const char *p = (const char *)s + f->off;
  int64_t     i;
  uint64_t    u;
  double      x;
  switch (f->type) {
  case SF_PINT: i = *(const PetscInt *)p, memcpy(v, &i, 8); break;
  case SF_INT: i = *(const int *)p, memcpy(v, &i, 8); break;
  case SF_U64: u = *(const uint64_t *)p, memcpy(v, &u, 8); break;
  case SF_REAL: x = (double)*(const PetscReal *)p, memcpy(v, &x, 8); break;
  case SF_DBL: memcpy(v, p, 8); break;
  }
}

static void FieldSet(ImmixDSMC s, const StateField *f, const unsigned char v[8])
{
  char    *p = (char *)s + f->off;
  int64_t  i;
  uint64_t u;
  double   x;
  switch (f->type) {
  case SF_PINT: memcpy(&i, v, 8), *(PetscInt *)p = (PetscInt)i; break;
  case SF_INT: memcpy(&i, v, 8), *(int *)p = (int)i; break;
  case SF_U64: memcpy(&u, v, 8), *(uint64_t *)p = u; break;
  case SF_REAL: memcpy(&x, v, 8), *(PetscReal *)p = (PetscReal)x; break;
  case SF_DBL: memcpy(p, v, 8); break;
  }
}

static void FieldFormat(const StateField *f, const unsigned char v[8], char buf[], size_t len)
{
  int64_t  i;
  uint64_t u;
  double   x;
  if (f->type == SF_PINT || f->type == SF_INT) memcpy(&i, v, 8), snprintf(buf, len, "%lld", (long long)i);
  else if (f->type == SF_U64) memcpy(&u, v, 8), snprintf(buf, len, "%llu", (unsigned long long)u);
  else memcpy(&x, v, 8), snprintf(buf, len, "%.17g", x);
}

/* one walk over the tables for both directions: save writes every item; load reads them,
   compares the check fields (and the generator) with this object's and sets the others */
static PetscErrorCode StateIO(ImmixDSMC s, ImmixDSMCStream *st, PetscBool save)
{
  char          magic[32] = DSMC_MAGIC, rname[32] = {0}, mine[32] = {0};
  int64_t       rsize = (int64_t)gsl_rng_size(s->rng), rs;
  unsigned char v[8], w[8];

  PetscFunctionBegin;
  PetscCall(PetscStrncpy(mine, gsl_rng_name(s->rng), sizeof(mine)));
  if (save) PetscCall(ImmixDSMCStreamWrite(st, magic, sizeof(magic)));
  else {
    PetscCall(ImmixDSMCStreamRead(st, magic, sizeof(magic)));
    PetscCheck(!strncmp(magic, DSMC_MAGIC, sizeof(magic)), PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "checkpoint %s: no DSMC state where one is expected (another version?)", st->name);
  }
  for (size_t k = 0; k < sizeof(state_fields) / sizeof(state_fields[0]); k++) {
    const StateField *f = &state_fields[k];
    FieldGet(s, f, w);
    if (save) {
      PetscCall(ImmixDSMCStreamWrite(st, w, 8));
      continue;
    }
    PetscCall(ImmixDSMCStreamRead(st, v, 8));
    if (!f->check) FieldSet(s, f, v);
    else if (memcmp(v, w, 8)) {
      char a[64], b[64];
      FieldFormat(f, v, a, sizeof(a));
      FieldFormat(f, w, b, sizeof(b));
      SETERRQ(PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "checkpoint %s: the replica was written with %s = %s, this run has %s = %s; restart with the options of the original run", st->name, f->name, a, f->name, b);
    }
  }
  if (save) {
    PetscCall(ImmixDSMCStreamWrite(st, mine, sizeof(mine)));
    PetscCall(ImmixDSMCStreamWrite(st, &rsize, sizeof(rsize)));
    PetscCall(ImmixDSMCStreamWrite(st, gsl_rng_state(s->rng), gsl_rng_size(s->rng)));
  } else {
    PetscCall(ImmixDSMCStreamRead(st, rname, sizeof(rname)));
    PetscCall(ImmixDSMCStreamRead(st, &rs, sizeof(rs)));
    rname[sizeof(rname) - 1] = 0;
    PetscCheck(!strcmp(rname, mine) && rs == rsize, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "checkpoint %s: the replica was written with generator %s, this run uses %s (option -dsmc_rng)", st->name, rname, mine);
    PetscCall(ImmixDSMCStreamRead(st, gsl_rng_state(s->rng), gsl_rng_size(s->rng)));
  }
  for (size_t k = 0; k < sizeof(state_arrays) / sizeof(state_arrays[0]); k++) {
    double      *arr = *(double **)((char *)s + state_arrays[k].off);
    const size_t n   = sizeof(double) * ArrayLength(s, state_arrays[k].name);
    if (save) PetscCall(ImmixDSMCStreamWrite(st, arr, n));
    else PetscCall(ImmixDSMCStreamRead(st, arr, n));
  }
  PetscFunctionReturn(0);
}

/*@
   ImmixDSMCSave - writes the replica's binary state, everything needed to continue bit for bit

   Not collective

   Input Parameters:
+  s - the replica
-  st - the stream (ImmixDSMCStreamInit())

   Notes:
   A magic string, the scalars of the state (with those that follow from the mixture and
   parameters, checked on load), the generator's name and state, and the arrays.

   Errors: those of ImmixDSMCStreamWrite().

.seealso: ImmixDSMCLoad(), ImmixDSMCStreamWriteFramed()
@*/
PetscErrorCode ImmixDSMCSave(ImmixDSMC s, ImmixDSMCStream *st)
{
  PetscFunctionBegin;
  PetscCall(StateIO(s, st, PETSC_TRUE));
  PetscFunctionReturn(0);
}

/*@
   ImmixDSMCLoad - creates a replica from a state written by ImmixDSMCSave()

   Not collective

   Input Parameters:
+  mix - the binary mixture of this run
.  par - its parameters
.  replica - the replica index
-  st - the stream

   Output Parameter:
.  out - the replica, continuing bit for bit

   Errors: PETSC_ERR_USER_INPUT, naming the quantity, for a state written with other
   parameters (N, N1, d, seed, mu, x1, alphas, replica, tau lengths, sampling intervals, lag
   and block layout, generator), for no DSMC state where one is expected, or a short read;
   the errors of ImmixDSMCCreate().

.seealso: ImmixDSMCSave(), ImmixDSMCCreate()
@*/
PetscErrorCode ImmixDSMCLoad(const ImmixMixture *mix, const ImmixDSMCParams *par, PetscInt replica, ImmixDSMCStream *st, ImmixDSMC *out)
{
  ImmixDSMC      s;
  PetscErrorCode ierr;

  PetscFunctionBegin;
  *out = NULL;
  PetscCall(ImmixMixtureCheckBinary(mix, "the DSMC"));
  PetscCall(ImmixMixtureCheckDilute(mix, "the binary Maxwell DSMC"));
  PetscCall(Allocate(&s, mix, par, replica));
  ierr = StateIO(s, st, PETSC_FALSE);
  if (ierr) {
    PetscCall(ImmixDSMCDestroy(&s));
    PetscCall(ierr);
  }
  *out = s;
  PetscFunctionReturn(0);
}

/*@
   ImmixDSMCMemory - the memory one replica allocates, for the up-front estimate of the command

   Not collective

   Input Parameters:
+  mix - the mixture
-  par - the parameters

   Output Parameter:
.  bytes - velocities, displacements, lag buffers, result record, energy ring and object
           (an estimate, in bytes)

.seealso: ImmixDSMCCreate()
@*/
PetscErrorCode ImmixDSMCMemory(const ImmixMixture *mix, const ImmixDSMCParams *par, double *bytes)
{
  const double N = (double)par->N, N1 = (double)ImmixDSMCImpurities(mix, par->N), d = (double)mix->d, st = mix->d == 3 ? 4 : d;
  const double nt = PetscMax(1.0, PetscMin((double)par->ntrack, N1));

  PetscFunctionBegin;
  *bytes = sizeof(double) * (N * st + 8)                    /* velocities               */
         + sizeof(double) * nt * (d + 1)                    /* displacements, Phi       */
         + 2 * sizeof(double) * ((double)par->nlag + 1) * nt * d /* lag ring buffers   */
         + sizeof(double) * (double)par->nblocks * (IMMIX_DSMC_NMOM + 3 * ((double)par->nlag + 1)) /* result record */
         + sizeof(double) * (2 * (par->ens_window > 0 ? par->ens_window : par->tau_sample / 4) / par->sample_dt + 3) /* lnE ring */
         + sizeof(struct _p_ImmixDSMC) + 8192;               /* object, generator state  */
  PetscFunctionReturn(0);
}

/* ---------------------------------------------------------------- kernel access for tests */
/*@
   ImmixDSMCGetTotals - the replica's total energy and momentum from the stored velocities (for tests)

   Not collective

   Input Parameter:
.  s - the replica

   Output Parameters:
+  E - the total kinetic energy, in the stored velocity units (may be NULL)
.  P - the total momentum, d components
-  Pscale - the sum of |m u| over particles and components, the scale of P (may be NULL)

.seealso: ImmixDSMCCollide()
@*/
PetscErrorCode ImmixDSMCGetTotals(ImmixDSMC s, double *E, double P[], double *Pscale)
{
  double e;

  PetscFunctionBegin;
  ExactTotals(s, &e, P);
  if (E) *E = e;
  /* momentum scale: sum of |m u| */
  if (Pscale) {
    double a = 0;
    for (PetscInt i = 0; i < s->N; i++)
      for (PetscInt k = 0; k < s->d; k++) a += s->m[i < s->N1 ? 0 : 1] * fabs(s->u[(size_t)i * s->st + k]);
    *Pscale = a;
  }
  PetscFunctionReturn(0);
}

static double ImpuritySum(const ImmixDSMC s) /* S1 = sum m1 u^2 over the impurities */
{
  double S1 = 0;
  for (PetscInt i = 0; i < s->N1; i++) {
    const double *ui = s->u + (size_t)i * s->st;
    for (PetscInt k = 0; k < s->d; k++) S1 += s->m[0] * ui[k] * ui[k];
  }
  return S1;
}

/*@
   ImmixDSMCGetEnergies - the replica's time, unscaled energy and impurity energy fraction now

   Not collective

   Input Parameter:
.  s - the replica

   Output Parameters:
+  tau - the time (collisions times 2/N); may be NULL
.  lnE - ln(E_true(tau)/E_true(0)) of the unscaled total energy (the product of all
         rescaling factors; E_true(0) is the same for every replica of this N); may be NULL
-  E1_E - E1/E; may be NULL

.seealso: ImmixDSMCGetImpurityEnergies()
@*/
PetscErrorCode ImmixDSMCGetEnergies(ImmixDSMC s, double *tau, double *lnE, double *E1_E)
{
  PetscFunctionBegin;
  if (tau) *tau = (double)s->ncoll * s->h;
  if (lnE) *lnE = log(s->E) - s->lnscale - s->lnE0;
  if (E1_E) *E1_E = ImpuritySum(s) / (2.0 * s->E);
  PetscFunctionReturn(0);
}

/*@
   ImmixDSMCGetImpurityEnergies - the energy of each impurity in units of (d/2) T

   Not collective

   Input Parameter:
.  s - the replica

   Output Parameter:
.  e - e_i = (m1 |u_i|^2/2)/((d/2) T), i < N1 (their mean is T1/T, their sum over N is E1/E)

.seealso: ImmixDSMCGetEnergies()
@*/
PetscErrorCode ImmixDSMCGetImpurityEnergies(ImmixDSMC s, double e[])
{
  const double T = 2.0 * s->E / ((double)s->N * s->d);

  PetscFunctionBegin;
  for (PetscInt i = 0; i < s->N1; i++) {
    const double *ui = s->u + (size_t)i * s->st;
    double        u2 = 0;
    for (PetscInt k = 0; k < s->d; k++) u2 += ui[k] * ui[k];
    e[i] = s->m[0] * u2 / (s->d * T);
  }
  PetscFunctionReturn(0);
}

/*@
   ImmixDSMCCollide - one collision of particles i and j with a given direction (for tests)

   Not collective

   Input Parameters:
+  s - the replica
.  i, j - the particles, i != j
-  sigma - the unit vector

   Output Parameters:
+  dE_direct - the energy change from the stored velocities, after minus before (direct sums)
.  dE_formula - the energy change of the formula -(m_i m_j/(2(m_i+m_j)))(1 - alpha_ij^2)(sigma.g)^2
-  dP - the change of total momentum (max over components)

   Notes:
   The collision rule of seed eq. 2.4; the replica's running energy is updated by the
   formula, as in ImmixDSMCRun().

   Errors: PETSC_ERR_ARG_OUTOFRANGE for a bad pair.

.seealso: ImmixDSMCGetTotals()
@*/
PetscErrorCode ImmixDSMCCollide(ImmixDSMC s, PetscInt i, PetscInt j, const double sigma[], double *dE_direct, double *dE_formula, double *dP)
{
  const int p  = ((i >= s->N1) << 1) | (j >= s->N1);
  double   *ui = s->u + (size_t)i * s->st, *uj = s->u + (size_t)j * s->st, g = 0, mi = s->m[i >= s->N1], mj = s->m[j >= s->N1];
  double    e0 = 0, e1 = 0, P0[8], P1[8], dmax = 0;

  PetscFunctionBegin;
  PetscCheck(i != j && i >= 0 && j >= 0 && i < s->N && j < s->N, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "bad pair");
  for (PetscInt k = 0; k < s->d; k++) {
    e0 += 0.5 * (mi * ui[k] * ui[k] + mj * uj[k] * uj[k]);
    P0[k] = mi * ui[k] + mj * uj[k];
    g += sigma[k] * (ui[k] - uj[k]);
  }
  for (PetscInt k = 0; k < s->d; k++) {
    ui[k] -= s->A[p] * g * sigma[k];
    uj[k] += s->B[p] * g * sigma[k];
  }
  for (PetscInt k = 0; k < s->d; k++) {
    e1 += 0.5 * (mi * ui[k] * ui[k] + mj * uj[k] * uj[k]);
    P1[k] = mi * ui[k] + mj * uj[k];
    dmax  = PetscMax(dmax, fabs(P1[k] - P0[k]));
  }
  s->E += s->K[p] * g * g;
  *dE_direct  = e1 - e0;
  *dE_formula = s->K[p] * g * g;
  *dP         = dmax;
  PetscFunctionReturn(0);
}

/* ---------------------------------------------------------------- statistics */
/*@
   ImmixDSMCDiffusion - the D/D0 estimators of one record's (or one block's) lag arrays

   Not collective

   Input Parameters:
+  mix - the mixture
.  par - the parameters of the run
.  msd - summed mean-square displacements per lag, nlag + 1
.  vacf - summed velocity autocorrelations per lag
-  cnt - the counts per lag

   Output Parameters:
+  D_msd - D/D0 = (4/d) slope/(2d), the slope of the MSD fitted (gsl_fit_linear) over the
           second half of the lags
-  D_vacf - D/D0 = (4/d^2) int <c(0).c(s)> ds by the trapezoidal rule

   Notes:
   Both 0 when a lag has no count (docs/dsmc.md).

.seealso: ImmixDSMCStatistics(), ImmixTransportSelfDiffusion()
@*/
PetscErrorCode ImmixDSMCDiffusion(const ImmixMixture *mix, const ImmixDSMCParams *par, const double msd[], const double vacf[], const double cnt[], double *D_msd, double *D_vacf)
{
  const PetscInt L  = par->nlag, k0 = L / 2, n = L - k0 + 1;
  const double   dt = (double)Every(par->lag_max / par->nlag, 2.0 / par->N) * 2.0 / par->N, d = mix->d;
  double        *x, *y, c0, c1, cov00, cov01, cov11, sumsq, integral = 0;

  PetscFunctionBegin;
  *D_msd = *D_vacf = 0;
  for (PetscInt k = 0; k <= L; k++)
    if (!(cnt[k] > 0)) PetscFunctionReturn(0);
  PetscCall(PetscMalloc2(n, &x, n, &y));
  for (PetscInt k = k0; k <= L; k++) {
    x[k - k0] = k * dt;
    y[k - k0] = msd[k] / cnt[k];
  }
  gsl_fit_linear(x, 1, y, 1, (size_t)n, &c0, &c1, &cov00, &cov01, &cov11, &sumsq);
  *D_msd = 2.0 * c1 / (d * d); /* D/D0 = (4/d) slope/(2d) */
  for (PetscInt k = 0; k < L; k++) integral += 0.5 * dt * (vacf[k] / cnt[k] + vacf[k + 1] / cnt[k + 1]);
  *D_vacf = 4.0 * integral / (d * d); /* D/D0 = (4/d)(1/d) int <c(0).c(s)> ds */
  PetscCall(PetscFree2(x, y));
  PetscFunctionReturn(0);
}

static void MeanErr(const double *v, size_t n, PetscReal *mean, PetscReal *err)
{
  *mean = gsl_stats_mean(v, 1, n);
  *err  = n >= 2 ? gsl_stats_sd_m(v, 1, n, *mean) / sqrt((double)n) : (PetscReal)INFINITY;
}

/*@
   ImmixDSMCStatistics - means and standard errors of a set of result records

   Not collective

   Input Parameters:
+  mix - the mixture
.  par - the parameters of the run
.  nrep - the number of records (replicas)
-  results - nrep records of ImmixDSMCResultSize() doubles, one after the other

   Output Parameter:
.  st - T1/T2, T1/T, E1/E, Lambda4, lambda, D/D0 (MSD and VACF), the windowed ensemble
        estimators and the relaxation check, each with its standard error

   Notes:
   The units are the replicas (nrep >= 2) or the blocks of the single replica; units
   without samples (an interrupted replica's empty blocks) are left out.  The relaxation
   check compares T1/T and Lambda4^(1) of the second half of the sampling with the first
   (z and two-sided Student-t p-values).  docs/dsmc.md, "Two estimators".

.seealso: ImmixDSMCGetResult(), ImmixDSMCDiffusion()
@*/
PetscErrorCode ImmixDSMCStatistics(const ImmixMixture *mix0, const ImmixDSMCParams *par, PetscInt nrep, const double *res, ImmixDSMCStats *st)
{
  const PetscInt B = par->nblocks, rec = DSMC_NLAGREC(par), L = par->nlag, size = ImmixDSMCResultSize(par);
  PetscInt       nu, N1 = ImmixDSMCImpurities(mix0, par->N);
  double        *unit, *g, *e1, *t1, *l41, *l42, *lam, *dm, *dv, *drift, *driftL, *e1w, *lamw, sw = 0, sww = 0, nw = 0;
  ImmixHCS       hcs;
  ImmixMixture   mix = *mix0;

  PetscFunctionBegin;
  PetscCall(PetscMemzero(st, sizeof(*st)));
  st->drift_p = st->drift_L4_p = 1;
  mix.x1 = (PetscReal)N1 / par->N;
  PetscCall(ImmixMixtureSetUp(&mix));
  st->by_replicas = nrep >= 2 ? PETSC_TRUE : PETSC_FALSE;
  nu              = st->by_replicas ? nrep : B;
  st->nunits      = nu;
  PetscCall(PetscCalloc1((size_t)nu * rec, &unit));
  PetscCall(PetscMalloc5(nu, &g, nu, &e1, nu, &t1, nu, &l41, nu, &l42));
  PetscCall(PetscMalloc5(nu, &lam, nu, &dm, nu, &dv, PetscMax(nrep, 1), &drift, PetscMax(nrep, 1), &driftL));
  PetscCall(PetscMalloc2(nu, &e1w, nu, &lamw));
  {
    uint64_t L; /* the window and lambda_ref the records were written with */
    double   sw;
    PetscCall(EnsWindow(&mix, par, &L, &sw, &hcs.lambda));
    st->ens_window = sw;
  }
  if (st->by_replicas) {
    for (PetscInt r = 0; r < nrep; r++)
      for (PetscInt b = 0; b < B; b++)
        for (PetscInt k = 0; k < rec; k++) unit[r * rec + k] += res[(size_t)r * size + b * rec + k];
  } else PetscCall(PetscArraycpy(unit, res, (size_t)B * rec));
  {
    /* units without samples (an interrupted replica's empty blocks) are left out; the
       same for the lag statistics (a unit counts for D only when its longest lag has data) */
    PetscInt nv = 0, nl = 0, n4 = 0, ne = 0, nlw = 0;
    for (PetscInt u = 0; u < nu; u++) {
      const double *m = unit + (size_t)u * rec;
      if (!(m[IMMIX_DSMC_M_NIMP] > 0)) continue;
      g[nv]   = m[IMMIX_DSMC_M_T1] / m[IMMIX_DSMC_M_T2];
      t1[nv]  = m[IMMIX_DSMC_M_T1] / m[IMMIX_DSMC_M_NIMP];
      e1[nv]  = m[IMMIX_DSMC_M_E1E] / m[IMMIX_DSMC_M_NIMP];
      l41[nv] = m[IMMIX_DSMC_M_L41] / m[IMMIX_DSMC_M_NIMP];
      lam[nv] = m[IMMIX_DSMC_M_DTAU] > 0 ? m[IMMIX_DSMC_M_LNE] / m[IMMIX_DSMC_M_DTAU] : 0;
      nv++;
      if (m[IMMIX_DSMC_M_NFULL] > 0) l42[n4++] = m[IMMIX_DSMC_M_L42] / m[IMMIX_DSMC_M_NFULL];
      if (m[IMMIX_DSMC_M_NWS] > 0 && m[IMMIX_DSMC_M_WS] > 0) {
        e1w[ne++] = m[IMMIX_DSMC_M_WSE1] / m[IMMIX_DSMC_M_WS];
        sw += m[IMMIX_DSMC_M_WS], sww += m[IMMIX_DSMC_M_WSSQ], nw += m[IMMIX_DSMC_M_NWS];
        if (m[IMMIX_DSMC_M_NW2S] > 0 && m[IMMIX_DSMC_M_W2S] > 0) lamw[nlw++] = hcs.lambda + (log(m[IMMIX_DSMC_M_W2S] / m[IMMIX_DSMC_M_NW2S]) - log(m[IMMIX_DSMC_M_WS] / m[IMMIX_DSMC_M_NWS])) / st->ens_window;
      }
      if (m[IMMIX_DSMC_NMOM + 2 * (L + 1) + L] > 0) {
        PetscCall(ImmixDSMCDiffusion(&mix, par, m + IMMIX_DSMC_NMOM, m + IMMIX_DSMC_NMOM + L + 1, m + IMMIX_DSMC_NMOM + 2 * (L + 1), &dm[nl], &dv[nl]));
        nl++;
      }
    }
    st->nunits = nv;
    st->have_D = nl >= 1 ? PETSC_TRUE : PETSC_FALSE;
    if (nv >= 1) {
      MeanErr(g, nv, &st->gamma, &st->gamma_err);
      MeanErr(t1, nv, &st->T1, &st->T1_err);
      MeanErr(e1, nv, &st->E1_E, &st->E1_E_err);
      MeanErr(l41, nv, &st->Lambda4[0], &st->Lambda4_err[0]);
      MeanErr(lam, nv, &st->lambda, &st->lambda_err);
    }
    if (n4 >= 1) MeanErr(l42, n4, &st->Lambda4[1], &st->Lambda4_err[1]);
    if (ne >= 1) {
      st->have_ens = PETSC_TRUE;
      MeanErr(e1w, ne, &st->E1_E_ens, &st->E1_E_ens_err);
      st->ens_eff = sw * sw / (nw * sww);
      if (nlw >= 1) MeanErr(lamw, nlw, &st->lambda_ens, &st->lambda_ens_err);
      else st->lambda_ens = st->lambda_ens_err = (PetscReal)INFINITY;
    }
    if (nl >= 1) {
      MeanErr(dm, nl, &st->D_msd, &st->D_msd_err);
      MeanErr(dv, nl, &st->D_vacf, &st->D_vacf_err);
    }
  }
  /* relaxation check: T1/T (and Lambda4^(1)) in the second half of the sampling minus the first */
  if (B >= 2) {
    const PetscInt h = B / 2;
    if (st->by_replicas) {
      PetscInt nd = 0;
      for (PetscInt r = 0; r < nrep; r++) {
        double a[2] = {0, 0}, na[2] = {0, 0}, l[2] = {0, 0};
        for (PetscInt b = 0; b < B; b++) {
          const double *m = res + (size_t)r * size + b * rec;
          a[b >= h] += m[IMMIX_DSMC_M_T1];
          l[b >= h] += m[IMMIX_DSMC_M_L41];
          na[b >= h] += m[IMMIX_DSMC_M_NIMP];
        }
        if (na[0] > 0 && na[1] > 0) {
          drift[nd]  = a[1] / na[1] - a[0] / na[0];
          driftL[nd] = l[1] / na[1] - l[0] / na[0];
          nd++;
        }
      }
      if (nd >= 2) {
        PetscReal mm, ee;
        MeanErr(drift, nd, &mm, &ee);
        st->drift_z = ee > 0 ? mm / ee : 0;
        MeanErr(driftL, nd, &mm, &ee);
        st->drift_L4_z = ee > 0 ? mm / ee : 0;
        st->drift_p    = 2 * gsl_cdf_tdist_Q(fabs(st->drift_z), (double)(nd - 1));
        st->drift_L4_p = 2 * gsl_cdf_tdist_Q(fabs(st->drift_L4_z), (double)(nd - 1));
      }
    } else if (B >= 4 && st->nunits == B) {
      PetscReal m0, e0, m1, e1v;
      MeanErr(t1, h, &m0, &e0);
      MeanErr(t1 + h, B - h, &m1, &e1v);
      st->drift_z = (m1 - m0) / sqrt(e0 * e0 + e1v * e1v);
      MeanErr(l41, h, &m0, &e0);
      MeanErr(l41 + h, B - h, &m1, &e1v);
      st->drift_L4_z = (m1 - m0) / sqrt(e0 * e0 + e1v * e1v);
      st->drift_p    = 2 * gsl_cdf_tdist_Q(fabs(st->drift_z), (double)(B - 2));
      st->drift_L4_p = 2 * gsl_cdf_tdist_Q(fabs(st->drift_L4_z), (double)(B - 2));
    }
    if (!isfinite(st->drift_z)) st->drift_z = 0, st->drift_p = 1;
    if (!isfinite(st->drift_L4_z)) st->drift_L4_z = 0, st->drift_L4_p = 1;
  }
  PetscCall(PetscFree(unit));
  PetscCall(PetscFree5(g, e1, t1, l41, l42));
  PetscCall(PetscFree5(lam, dm, dv, drift, driftL));
  PetscCall(PetscFree2(e1w, lamw));
  PetscFunctionReturn(0);
}
