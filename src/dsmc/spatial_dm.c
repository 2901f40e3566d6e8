/*
   The spatially resolved DSMC decomposed over MPI ranks (include/immix/dsmc_spatial_dm.h,
   docs/dsmc_spatial.md sect. 9): a periodic 1-D DMDA of the z-cells, a DMSwarm of the
   particles, the cell kernel of src/dsmc/spatial.c (spatialimpl.h).

   Layout independence.  Every random number comes from a stream named by what it is for
   (Philox4x32-10, counter = (draw, step, object, purpose), key = seed): the initial state of
   particle id p from (INIT, p), its wave from (WAVE, p), the collisions of global cell c in
   step t from (COLLIDE, c, t).  Within a cell the particles are sorted by id before the
   kernel draws pair indices.  Every global sum is formed per cell (particles in id order),
   the per-cell sums gathered on rank 0 and added in cell order, and broadcast.  So no
   number depends on which rank holds which cell.
*/
#include <immix/dsmc_spatial_dm.h>
#include <immix/dsmc_multi.h>
#include <petscdmda.h>
#include <petscdmswarm.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_statistics_double.h>
#include "spatialimpl.h"

/* ------------------------------------------------------------------ Philox4x32-10 */
/* Salmon, Moraes, Dror, Shaw, "Parallel random numbers: as easy as 1, 2, 3" (SC'11):
   10 rounds of two 32x32 -> 64 bit products, key schedule by the Weyl constants */
void ImmixDSMCSpatialPhiloxBlock(const uint32_t ctr[4], const uint32_t key[2], uint32_t out[4])
{
  uint32_t c0 = ctr[0], c1 = ctr[1], c2 = ctr[2], c3 = ctr[3], k0 = key[0], k1 = key[1];
  for (int r = 0; r < 10; r++) {
    const uint64_t p0 = (uint64_t)0xD2511F53u * c0, p1 = (uint64_t)0xCD9E8D57u * c2;
    const uint32_t n0 = (uint32_t)(p1 >> 32) ^ c1 ^ k0, n2 = (uint32_t)(p0 >> 32) ^ c3 ^ k1;
    c1 = (uint32_t)p1;
    c3 = (uint32_t)p0;
    c0 = n0;
    c2 = n2;
    k0 += 0x9E3779B9u;
    k1 += 0xBB67AE85u;
  }
  out[0] = c0, out[1] = c1, out[2] = c2, out[3] = c3;
}

typedef struct {
  uint32_t key[2], ctr[4], out[4];
  int      used;
} PhiloxState;

static unsigned long PhiloxGet(void *vs)
{
  PhiloxState *s = (PhiloxState *)vs;
  if (s->used == 4) {
    ImmixDSMCSpatialPhiloxBlock(s->ctr, s->key, s->out);
    s->ctr[0]++; /* a stream holds 2^34 words: far more than a cell's step draws */
    s->used = 0;
  }
  return s->out[s->used++];
}

static double PhiloxGetDouble(void *vs)
{
  return (double)PhiloxGet(vs) / 4294967296.0;
}

static void PhiloxSet(void *vs, unsigned long seed)
{
  PhiloxState *s = (PhiloxState *)vs;
  s->key[0]      = (uint32_t)seed;
  s->key[1]      = (uint32_t)((uint64_t)seed >> 32);
  s->ctr[0] = s->ctr[1] = s->ctr[2] = s->ctr[3] = 0;
  s->used                                       = 4;
}

static const gsl_rng_type PhiloxType = {"philox4x32-10", 0xffffffffUL, 0, sizeof(PhiloxState), &PhiloxSet, &PhiloxGet, &PhiloxGetDouble};
const gsl_rng_type       *ImmixDSMCSpatialPhilox = &PhiloxType;

void ImmixDSMCSpatialStreamSet(gsl_rng *r, unsigned long seed, ImmixDSMCSpatialStream purpose, uint64_t object, uint32_t step)
{
  PhiloxState *s = (PhiloxState *)r->state;
  PhiloxSet(s, seed);
  s->ctr[1] = step;
  s->ctr[2] = (uint32_t)object;
  s->ctr[3] = (uint32_t)((object >> 32) & 0x0fffffffu) | ((uint32_t)purpose << 28);
}

/* ------------------------------------------------------------------ the decomposed gas */
#define NFIELDS 6
static const char *const FieldName[NFIELDS] = {"z", "u", "dz", "cz", "species", "DMSwarm_pid"};

struct _p_ImmixDSMCSpatialSwarm {
  MPI_Comm               comm;
  PetscMPIInt            rank, size;
  ImmixDSMCSpatialParams par;
  ImmixDSMCSpatialRule   rule;
  ImmixDSMCSpatialHS     hs;          /* hard-sphere cells (SD.12), with par.kernel hard_spheres */
  double                 lambda_step; /* the last streaming's lambda: the hard-sphere cells' physical time */
  PetscInt               N, d, s, nc, Nk[IMMIX_MAXS];
  double                 v0, L;
  unsigned long          seed;
  DM                     da, sw;
  PetscInt               c0, nlc;     /* this rank's cells [c0, c0 + nlc) (DMDA ownership)   */
  PetscMPIInt           *owner;       /* rank owning each global cell                        */
  PetscMPIInt           *rcounts, *rdispls; /* the gather of per-cell sums (rank 0)          */
  PetscInt              *cstart, *ccnt; /* local cell c holds particles cstart[c] .. + ccnt[c] */
  Vec                    theta;       /* smoothed cell temperatures T_c/T (SD.3), on the DMDA  */
  double                *csum, *gsum; /* per-cell partial sums (local; all cells on rank 0)  */
  PetscInt               nq_step;     /* quantities of the step sums                          */
  double                 step_tot[IMMIX_MAXD + 5];  /* the last step's global sums            */
  uint64_t              *key;         /* sort keys (local cell, particle id)                   */
  PetscInt              *perm;        /* sort permutation                                       */
  char                  *scratch;     /* the radix sort's second buffers; a field's copy        */
  size_t                 nalloc;      /* particles the scratch holds                           */
  ImmixDSMCSpatialMigrate migrate;
  double                *sendbuf[2], *recvbuf; /* the neighbour exchange's packed particles  */
  size_t                 nsendalloc[2], nrecvalloc;
  gsl_rng               *rng;
  uint32_t               step;
  double                 Elost, theta_var, reduce_clock; /* reduce_clock: wall time in CellReduce */
  long                   theta_nvar;
  ImmixDSMCSpatialSwarmStats stats;
};

/* species of particle id p: the blocks of the homogeneous DSMC */
static int SpeciesOf(const ImmixDSMCSpatialSwarm g, PetscInt64 p)
{
  PetscInt64 c = 0;
  for (PetscInt k = 0; k < g->s; k++) {
    c += g->Nk[k];
    if (p < c) return (int)k;
  }
  return (int)(g->s - 1);
}

static PetscInt CellOf(const ImmixDSMCSpatialSwarm g, double z)
{
  PetscInt c = (PetscInt)(z * (g->nc / g->L));
  return c >= g->nc ? g->nc - 1 : (c < 0 ? 0 : c);
}

/* per-cell partial sums csum[nlc][nq] -> tot[nq]: gathered on rank 0, added in global cell
   order, broadcast; identical for any layout */
static PetscErrorCode CellReduce(ImmixDSMCSpatialSwarm g, PetscInt nq, double tot[])
{
  PetscLogDouble a, b;

  PetscFunctionBegin;
  PetscCall(PetscTime(&a));
  for (PetscMPIInt r = 0; r < g->size && g->rank == 0; r++) {
    g->rcounts[r] = 0;
    g->rdispls[r] = 0;
  }
  if (g->rank == 0) {
    PetscInt off = 0;
    for (PetscInt c = 0; c < g->nc; c++) g->rcounts[g->owner[c]] += (PetscMPIInt)nq;
    for (PetscMPIInt r = 0; r < g->size; r++) {
      g->rdispls[r] = (PetscMPIInt)off;
      off += g->rcounts[r];
    }
  }
  PetscCallMPI(MPI_Gatherv(g->csum, (PetscMPIInt)(g->nlc * nq), MPI_DOUBLE, g->gsum, g->rcounts, g->rdispls, MPI_DOUBLE, 0, g->comm));
  if (g->rank == 0) {
    for (PetscInt q = 0; q < nq; q++) tot[q] = 0;
    for (PetscInt c = 0; c < g->nc; c++)
      for (PetscInt q = 0; q < nq; q++) tot[q] += g->gsum[c * nq + q];
  }
  PetscCallMPI(MPI_Bcast(tot, (PetscMPIInt)nq, MPI_DOUBLE, 0, g->comm));
  PetscCall(PetscTime(&b));
  g->reduce_clock += b - a;
  g->stats.bytes_reduce += (double)(nq * g->nlc * sizeof(double));
  PetscFunctionReturn(0);
}

static PetscErrorCode GetFields(ImmixDSMCSpatialSwarm g, double **z, double **u, double **dz, double **cz, PetscInt **spc, PetscInt64 **pid)
{
  PetscFunctionBegin;
  PetscCall(DMSwarmGetField(g->sw, "z", NULL, NULL, (void **)z));
  PetscCall(DMSwarmGetField(g->sw, "u", NULL, NULL, (void **)u));
  PetscCall(DMSwarmGetField(g->sw, "dz", NULL, NULL, (void **)dz));
  PetscCall(DMSwarmGetField(g->sw, "cz", NULL, NULL, (void **)cz));
  PetscCall(DMSwarmGetField(g->sw, "species", NULL, NULL, (void **)spc));
  PetscCall(DMSwarmGetField(g->sw, DMSwarmField_pid, NULL, NULL, (void **)pid));
  PetscFunctionReturn(0);
}

static PetscErrorCode RestoreFields(ImmixDSMCSpatialSwarm g, double **z, double **u, double **dz, double **cz, PetscInt **spc, PetscInt64 **pid)
{
  PetscFunctionBegin;
  PetscCall(DMSwarmRestoreField(g->sw, "z", NULL, NULL, (void **)z));
  PetscCall(DMSwarmRestoreField(g->sw, "u", NULL, NULL, (void **)u));
  PetscCall(DMSwarmRestoreField(g->sw, "dz", NULL, NULL, (void **)dz));
  PetscCall(DMSwarmRestoreField(g->sw, "cz", NULL, NULL, (void **)cz));
  PetscCall(DMSwarmRestoreField(g->sw, "species", NULL, NULL, (void **)spc));
  PetscCall(DMSwarmRestoreField(g->sw, DMSwarmField_pid, NULL, NULL, (void **)pid));
  PetscFunctionReturn(0);
}

/* the species field is a PetscInt; the kernel reads int */
typedef char SpeciesFieldIsInt[sizeof(PetscInt) == sizeof(int) ? 1 : -1]; /* the cell kernel reads the species field as int */

static int Bits(PetscInt64 n)
{
  int b = 0;
  while (b < 62 && ((PetscInt64)1 << b) < n) b++;
  return b;
}

/* LSD radix sort of (key, val) by the low `bits` bits of key in the fewest digits of at most
   13 bits (24 bits, N = 1e5 and 100 cells: two passes of 12), stable; tk, tv scratch of n
   entries; the result in key, val (the keys are unique, so the order is the same for any
   digit width) */
static void RadixSort(PetscInt n, uint64_t *key, PetscInt *val, uint64_t *tk, PetscInt *tv, int bits)
{
  enum { RMAX = 13 };
  const int npass = (bits + RMAX - 1) / RMAX, R = npass ? (bits + npass - 1) / npass : 1;
  const uint64_t mask = ((uint64_t)1 << R) - 1;
  PetscInt  cnt[1 << RMAX];
  uint64_t *k0 = key;
  PetscInt *v0 = val;
  for (int sh = 0; sh < bits; sh += R) {
    PetscInt s = 0;
    uint64_t *kt;
    PetscInt *vt;
    for (uint64_t b = 0; b <= mask; b++) cnt[b] = 0;
    for (PetscInt p = 0; p < n; p++) cnt[(key[p] >> sh) & mask]++;
    for (uint64_t b = 0; b <= mask; b++) {
      const PetscInt c = cnt[b];
      cnt[b] = s;
      s += c;
    }
    for (PetscInt p = 0; p < n; p++) {
      const PetscInt q = cnt[(key[p] >> sh) & mask]++;
      tk[q]            = key[p];
      tv[q]            = val[p];
    }
    kt = key, key = tk, tk = kt;
    vt = val, val = tv, tv = vt;
  }
  if (key != k0)
    for (PetscInt p = 0; p < n; p++) k0[p] = key[p], v0[p] = val[p];
}

/* the particles whose cell a neighbour owns go there in one message per neighbour (packed
   z, u, dz, cz, species, id as 5 + d doubles); the rest are compacted in place and the swarm
   resized once.  *done = false (nothing moved) if any particle, on any rank, must go further
   than a neighbour: the caller then uses DMSwarmMigrate */
static PetscErrorCode ExchangeNeighbours(ImmixDSMCSpatialSwarm g, PetscBool *done)
{
  const PetscInt    d = g->d, rec = 5 + d;
  const PetscMPIInt left = (g->rank + g->size - 1) % g->size, right = (g->rank + 1) % g->size, nn = g->size == 2 ? 1 : 2;
  PetscInt          n, nsend[2] = {0, 0}, nrecv[2] = {0, 0}, nkeep = 0, far = 0, anyfar;
  double           *z, *u, *dz, *cz;
  PetscInt         *spc, *rk;
  PetscInt64       *pid;

  PetscFunctionBegin;
  *done = PETSC_FALSE;
  PetscCall(DMSwarmGetLocalSize(g->sw, &n));
  PetscCall(DMSwarmGetField(g->sw, DMSwarmField_rank, NULL, NULL, (void **)&rk));
  for (PetscInt p = 0; p < n; p++) {
    const PetscMPIInt r = (PetscMPIInt)rk[p];
    if (r == g->rank) continue;
    if (r == right || (nn == 1 && r == left)) nsend[nn == 1 ? 0 : 1]++;
    else if (r == left) nsend[0]++;
    else far++;
  }
  PetscCall(DMSwarmRestoreField(g->sw, DMSwarmField_rank, NULL, NULL, (void **)&rk));
  PetscCallMPI(MPI_Allreduce(&far, &anyfar, 1, MPIU_INT, MPI_MAX, g->comm));
  if (anyfar) PetscFunctionReturn(0);
  for (PetscMPIInt k = 0; k < nn; k++)
    if ((size_t)(nsend[k] * rec) > g->nsendalloc[k]) {
      PetscCall(PetscFree(g->sendbuf[k]));
      g->nsendalloc[k] = (size_t)(1.5 * nsend[k] * rec) + 64;
      PetscCall(PetscMalloc1(g->nsendalloc[k], &g->sendbuf[k]));
    }
  PetscCall(GetFields(g, &z, &u, &dz, &cz, &spc, &pid));
  PetscCall(DMSwarmGetField(g->sw, DMSwarmField_rank, NULL, NULL, (void **)&rk));
  {
    PetscInt c[2] = {0, 0};
    for (PetscInt p = 0; p < n; p++) {
      const PetscMPIInt r = (PetscMPIInt)rk[p];
      if (r == g->rank) { /* keep: compact in place (q <= p) */
        const PetscInt q = nkeep++;
        z[q]             = z[p];
        dz[q]            = dz[p];
        cz[q]            = cz[p];
        spc[q]           = spc[p];
        pid[q]           = pid[p];
        for (PetscInt l = 0; l < d; l++) u[q * d + l] = u[p * d + l];
      } else {
        const PetscInt k = (nn == 1 || r == left) ? 0 : 1;
        double        *b = g->sendbuf[k] + rec * c[k]++;
        b[0]             = z[p];
        b[1]             = dz[p];
        b[2]             = cz[p];
        b[3]             = (double)spc[p];
        b[4]             = (double)pid[p]; /* ids < 2^31: exact */
        for (PetscInt l = 0; l < d; l++) b[5 + l] = u[p * d + l];
      }
    }
  }
  PetscCall(DMSwarmRestoreField(g->sw, DMSwarmField_rank, NULL, NULL, (void **)&rk));
  PetscCall(RestoreFields(g, &z, &u, &dz, &cz, &spc, &pid));
  /* counts, then the particles: to the left and from the right, to the right and from the left */
  if (nn == 1) PetscCallMPI(MPI_Sendrecv(&nsend[0], 1, MPIU_INT, left, 0, &nrecv[0], 1, MPIU_INT, left, 0, g->comm, MPI_STATUS_IGNORE));
  else {
    PetscCallMPI(MPI_Sendrecv(&nsend[0], 1, MPIU_INT, left, 0, &nrecv[1], 1, MPIU_INT, right, 0, g->comm, MPI_STATUS_IGNORE));
    PetscCallMPI(MPI_Sendrecv(&nsend[1], 1, MPIU_INT, right, 1, &nrecv[0], 1, MPIU_INT, left, 1, g->comm, MPI_STATUS_IGNORE));
  }
  if ((size_t)((nrecv[0] + nrecv[1]) * rec) > g->nrecvalloc) {
    PetscCall(PetscFree(g->recvbuf));
    g->nrecvalloc = (size_t)(1.5 * (nrecv[0] + nrecv[1]) * rec) + 64;
    PetscCall(PetscMalloc1(g->nrecvalloc, &g->recvbuf));
  }
  if (nn == 1) PetscCallMPI(MPI_Sendrecv(g->sendbuf[0], (PetscMPIInt)(nsend[0] * rec), MPI_DOUBLE, left, 2, g->recvbuf, (PetscMPIInt)(nrecv[0] * rec), MPI_DOUBLE, left, 2, g->comm, MPI_STATUS_IGNORE));
  else {
    PetscCallMPI(MPI_Sendrecv(g->sendbuf[0], (PetscMPIInt)(nsend[0] * rec), MPI_DOUBLE, left, 2, g->recvbuf + rec * nrecv[0], (PetscMPIInt)(nrecv[1] * rec), MPI_DOUBLE, right, 2, g->comm, MPI_STATUS_IGNORE));
    PetscCallMPI(MPI_Sendrecv(g->sendbuf[1], (PetscMPIInt)(nsend[1] * rec), MPI_DOUBLE, right, 3, g->recvbuf, (PetscMPIInt)(nrecv[0] * rec), MPI_DOUBLE, left, 3, g->comm, MPI_STATUS_IGNORE));
  }
  {
    const PetscInt nr = nrecv[0] + nrecv[1];
    PetscCall(DMSwarmSetLocalSizes(g->sw, nkeep + nr, 16));
    PetscCall(GetFields(g, &z, &u, &dz, &cz, &spc, &pid));
    PetscCall(DMSwarmGetField(g->sw, DMSwarmField_rank, NULL, NULL, (void **)&rk));
    for (PetscInt i = 0; i < nr; i++) {
      const double  *b = g->recvbuf + rec * i;
      const PetscInt q = nkeep + i;
      z[q]             = b[0];
      dz[q]            = b[1];
      cz[q]            = b[2];
      spc[q]           = (PetscInt)b[3];
      pid[q]           = (PetscInt64)b[4];
      rk[q]            = g->rank;
      for (PetscInt l = 0; l < d; l++) u[q * d + l] = b[5 + l];
    }
    PetscCall(DMSwarmRestoreField(g->sw, DMSwarmField_rank, NULL, NULL, (void **)&rk));
    PetscCall(RestoreFields(g, &z, &u, &dz, &cz, &spc, &pid));
  }
  *done = PETSC_TRUE;
  PetscFunctionReturn(0);
}

/* DMSwarm_rank of every particle := owner of its cell; migrate (neighbour exchange or
   DMSwarmMigrate); sort by (local cell, particle id) (radix), applied to every field */
static PetscErrorCode Relocate(ImmixDSMCSpatialSwarm g)
{
  PetscInt       n, *rk, sent = 0;
  PetscInt64    *pid;
  double        *z, *u, *dz, *cz, t0, t1;
  PetscInt      *spc;
  PetscLogDouble a, b;

  PetscFunctionBegin;
  PetscCall(DMSwarmGetLocalSize(g->sw, &n));
  PetscCall(DMSwarmGetField(g->sw, "z", NULL, NULL, (void **)&z));
  PetscCall(DMSwarmGetField(g->sw, DMSwarmField_rank, NULL, NULL, (void **)&rk));
  for (PetscInt p = 0; p < n; p++) {
    rk[p] = g->owner[CellOf(g, z[p])];
    sent += rk[p] != g->rank;
  }
  PetscCall(DMSwarmRestoreField(g->sw, DMSwarmField_rank, NULL, NULL, (void **)&rk));
  PetscCall(DMSwarmRestoreField(g->sw, "z", NULL, NULL, (void **)&z));
  PetscCall(PetscTime(&a));
  t0 = (double)sent;
  PetscCallMPI(MPI_Allreduce(&t0, &t1, 1, MPI_DOUBLE, MPI_SUM, g->comm)); /* an integer count: exact in any order */
  if (t1 > 0) { /* nothing to move (always on 1 rank): no migration; the sort below fixes the order either way */
    PetscBool done = PETSC_FALSE;
    if (g->migrate == IMMIX_DSMCS_MIGRATE_NEIGHBOUR && g->size > 1) PetscCall(ExchangeNeighbours(g, &done));
    if (!done) PetscCall(DMSwarmMigrate(g->sw, PETSC_TRUE));
  }
  PetscCall(PetscTime(&b));
  g->stats.sent += t1;
  g->stats.seconds_migrate += b - a;

  PetscCall(DMSwarmGetLocalSize(g->sw, &n));
  if ((size_t)n > g->nalloc) {
    PetscCall(PetscFree3(g->key, g->perm, g->scratch));
    g->nalloc = (size_t)(1.25 * n) + 16;
    PetscCall(PetscMalloc3(g->nalloc, &g->key, g->nalloc, &g->perm, g->nalloc * PetscMax(sizeof(double) * g->d, sizeof(uint64_t) + sizeof(PetscInt)), &g->scratch));
  }
  PetscCall(GetFields(g, &z, &u, &dz, &cz, &spc, &pid));
  for (PetscInt c = 0; c < g->nlc; c++) g->ccnt[c] = 0;
  {
    const int nbid = Bits(g->N);
    for (PetscInt p = 0; p < n; p++) { /* the local cell once per particle: counts and sort key */
      const PetscInt c = CellOf(g, z[p]) - g->c0;
      PetscCheck(c >= 0 && c < g->nlc, PETSC_COMM_SELF, PETSC_ERR_PLIB, "dsmc-spatial: a particle at z = %g is not in this rank's cells [%" PetscInt_FMT ", %" PetscInt_FMT ") after the migration", z[p], g->c0, g->c0 + g->nlc);
      g->ccnt[c]++;
      g->key[p]  = ((uint64_t)c << nbid) | (uint64_t)pid[p];
      g->perm[p] = p;
    }
    g->cstart[0] = 0;
    for (PetscInt c = 1; c < g->nlc; c++) g->cstart[c] = g->cstart[c - 1] + g->ccnt[c - 1];
    RadixSort(n, g->key, g->perm, (uint64_t *)g->scratch, (PetscInt *)(g->scratch + sizeof(uint64_t) * n), nbid + Bits(g->nlc));
    for (PetscInt p = 0; p < n; p++) g->key[p] &= ((uint64_t)1 << nbid) - 1; /* the id */
  }
  { /* apply perm: new[q] = old[perm[q]] */
    double *t = (double *)g->scratch;
    int    *ti = (int *)g->scratch;
#define PERMUTE(arr, bs, tmp) \
  do { \
    for (PetscInt q = 0; q < n; q++) \
      for (PetscInt l = 0; l < (bs); l++) tmp[q * (bs) + l] = arr[g->perm[q] * (bs) + l]; \
    PetscCall(PetscArraycpy(arr, tmp, n * (bs))); \
  } while (0)
    PERMUTE(z, 1, t);
    PERMUTE(u, g->d, t);
    PERMUTE(dz, 1, t);
    PERMUTE(cz, 1, t);
    PERMUTE(spc, 1, ti);
#undef PERMUTE
    for (PetscInt q = 0; q < n; q++) pid[q] = (PetscInt64)g->key[q];
  }
  PetscCall(RestoreFields(g, &z, &u, &dz, &cz, &spc, &pid));
  PetscFunctionReturn(0);
}

/*@
   ImmixDSMCSpatialSwarmCreate - the spatially resolved DSMC gas decomposed over the ranks of a communicator: a periodic 1-D DMDA of the z-cells and a DMSwarm of the particles

   Collective

   Input Parameters:
+  comm - the communicator (every rank needs at least one cell)
.  mix - the mixture
.  par - the parameters of the spatial DSMC (immix/dsmc_spatial.h)
.  migrate - IMMIX_DSMCS_MIGRATE_NEIGHBOUR (one message to each neighbouring rank) or
             IMMIX_DSMCS_MIGRATE_DMSWARM (DMSwarmMigrate)
-  seed - the key of the counter-based random streams

   Output Parameter:
.  gp - the gas: particles uniform in z, Maxwellian at the temperatures T0 of par, moved to
        the owners of their cells and rescaled to T = 1; free it with
        ImmixDSMCSpatialSwarmDestroy()

   Notes:
   The DMDA and DMSwarm read options under the prefix dsmcs_.  Every random number comes
   from a Philox4x32-10 stream named by what it is for (particle, cell and step), within a
   cell the particles are sorted by id, and every global sum is formed per cell and added on
   rank 0 in cell order, so results are identical to the last bit for any number of ranks
   (docs/dsmc_spatial.md sect. 9).

   Errors: PETSC_ERR_USER_INPUT for d outside [1, IMMIX_MAXD], fewer cells than ranks, or
   species counts that the checks of the single-rank gas refuse.

.seealso: ImmixDSMCSpatialSwarmStream(), ImmixDSMCSpatialSwarmCollide(), ImmixDSMCSpatialRunDecomposed()
@*/
PetscErrorCode ImmixDSMCSpatialSwarmCreate(MPI_Comm comm, const ImmixMixture *mix, const ImmixDSMCSpatialParams *par, ImmixDSMCSpatialMigrate migrate, unsigned long seed, ImmixDSMCSpatialSwarm *gp)
{
  ImmixDSMCSpatialSwarm g;
  const PetscInt       *lx;
  PetscInt              lo, hi, xs, xm, bs;
  PetscInt64           *pid;
  double               *z, *u, *dz, *cz;
  PetscInt             *spc;
  size_t                sz;
  PetscDataType         type;
  ImmixMixture          real;

  PetscFunctionBegin;
  PetscCheck(mix->d >= 1 && mix->d <= IMMIX_MAXD, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "dsmc-spatial: d = %" PetscInt_FMT " outside [1, %d]", mix->d, IMMIX_MAXD);
  PetscCall(ImmixMixtureCheckDilute(mix, "dsmc-spatial: the Enskog DSMC (partner displaced by sigma_ij)"));
  PetscCall(PetscNew(&g));
  g->comm = comm;
  PetscCallMPI(MPI_Comm_rank(comm, &g->rank));
  PetscCallMPI(MPI_Comm_size(comm, &g->size));
  PetscCheck(par->ncells >= g->size, comm, PETSC_ERR_USER_INPUT, "dsmc-spatial: %" PetscInt_FMT " cells for %d ranks: every rank needs a cell", par->ncells, g->size);
  g->par  = *par;
  g->N    = par->N;
  g->d    = mix->d;
  g->s    = mix->s;
  g->nc   = par->ncells;
  g->L    = par->L;
  g->v0   = sqrt(2.0 / mix->mbar);
  g->seed = seed;
  g->migrate = migrate;
  PetscCall(ImmixDSMCSpatialRealisedMixture(mix, g->N, &real)); /* the species counts, checked */
  PetscCall(ImmixDSMCMultiSpeciesCounts(mix, g->N, g->Nk));
  ImmixDSMCSpatialRuleSet(mix, &g->rule);
  if (par->kernel == IMMIX_DSMC_KERNEL_HARD_SPHERES) PetscCall(ImmixDSMCSpatialHSSet(mix, &g->hs));

  /* the cells: a periodic 1-D DMDA, one dof (the smoothed cell temperature) */
  PetscCall(DMDACreate1d(comm, DM_BOUNDARY_PERIODIC, g->nc, 1, 0, NULL, &g->da));
  PetscCall(DMSetOptionsPrefix(g->da, "dsmcs_"));
  PetscCall(DMSetFromOptions(g->da));
  PetscCall(DMSetUp(g->da));
  PetscCall(DMDAGetCorners(g->da, &xs, NULL, NULL, &xm, NULL, NULL));
  g->c0  = xs;
  g->nlc = xm;
  PetscCall(DMDAGetOwnershipRanges(g->da, &lx, NULL, NULL));
  PetscCall(PetscMalloc1(g->nc, &g->owner));
  for (PetscMPIInt r = 0, c = 0; r < g->size; r++)
    for (PetscInt k = 0; k < lx[r]; k++) g->owner[c++] = r;
  g->stats.size      = g->size;
  g->stats.cells_min = g->nc, g->stats.cells_max = 0;
  for (PetscMPIInt r = 0; r < g->size; r++) g->stats.cells_min = PetscMin(g->stats.cells_min, lx[r]), g->stats.cells_max = PetscMax(g->stats.cells_max, lx[r]);
  PetscCall(DMCreateGlobalVector(g->da, &g->theta));
  PetscCall(VecSet(g->theta, 1.0));
  g->nq_step = g->d + 5;
  PetscCall(PetscMalloc2(g->nlc + 1, &g->cstart, g->nlc + 1, &g->ccnt));
  PetscCall(PetscMalloc1(g->nlc * PetscMax(g->nq_step, IMMIX_DSMCS_NSUMS(IMMIX_DSMCS_MAXMODES) + IMMIX_DSMCS_MAXMODES + 1), &g->csum));
  PetscCall(PetscMalloc1(g->rank == 0 ? g->nc * PetscMax(g->nq_step, IMMIX_DSMCS_NSUMS(IMMIX_DSMCS_MAXMODES) + IMMIX_DSMCS_MAXMODES + 1) : 1, &g->gsum));
  PetscCall(PetscMalloc2(g->size, &g->rcounts, g->size, &g->rdispls));

  /* the particles: ids [lo, hi) are created here, then migrate to their cells' owners */
  PetscCall(DMCreate(comm, &g->sw));
  PetscCall(DMSetType(g->sw, DMSWARM));
  PetscCall(DMSetOptionsPrefix(g->sw, "dsmcs_"));
  PetscCall(DMSwarmSetType(g->sw, DMSWARM_BASIC));
  PetscCall(DMSwarmInitializeFieldRegister(g->sw));
  PetscCall(DMSwarmRegisterPetscDatatypeField(g->sw, "z", 1, PETSC_REAL));
  PetscCall(DMSwarmRegisterPetscDatatypeField(g->sw, "u", g->d, PETSC_REAL));
  PetscCall(DMSwarmRegisterPetscDatatypeField(g->sw, "dz", 1, PETSC_REAL));
  PetscCall(DMSwarmRegisterPetscDatatypeField(g->sw, "cz", 1, PETSC_REAL));
  PetscCall(DMSwarmRegisterPetscDatatypeField(g->sw, "species", 1, PETSC_INT));
  PetscCall(DMSwarmFinalizeFieldRegister(g->sw));
  lo = (PetscInt)((PetscInt64)g->N * g->rank / g->size);
  hi = (PetscInt)((PetscInt64)g->N * (g->rank + 1) / g->size);
  PetscCall(DMSwarmSetLocalSizes(g->sw, hi - lo, 16)); /* a small buffer: DMSwarm zeroes the buffer at every point it removes (sect. 9) */
  g->stats.bytes_fields = 0;
  for (PetscInt f = 0; f < NFIELDS; f++) {
    void *v;
    PetscCall(DMSwarmGetField(g->sw, FieldName[f], &bs, &type, &v));
    PetscCall(PetscDataTypeGetSize(type, &sz));
    g->stats.bytes_fields += (double)(bs * sz);
    PetscCall(DMSwarmRestoreField(g->sw, FieldName[f], &bs, &type, &v));
  }
  PetscCall(DMSwarmGetField(g->sw, DMSwarmField_rank, &bs, &type, (void **)&spc));
  PetscCall(PetscDataTypeGetSize(type, &sz));
  g->stats.bytes_fields += (double)(bs * sz);
  PetscCall(DMSwarmRestoreField(g->sw, DMSwarmField_rank, &bs, &type, (void **)&spc));
  g->rng = gsl_rng_alloc(ImmixDSMCSpatialPhilox);
  PetscCheck(g->rng, PETSC_COMM_SELF, PETSC_ERR_MEM, "dsmc-spatial: no random number generator");
  PetscCall(GetFields(g, &z, &u, &dz, &cz, &spc, &pid));
  for (PetscInt p = lo; p < hi; p++) {
    const PetscInt q = p - lo;
    const int      k = SpeciesOf(g, p);
    ImmixDSMCSpatialStreamSet(g->rng, seed, IMMIX_DSMCS_STREAM_INIT, (uint64_t)p, 0);
    pid[q] = p;
    spc[q] = k;
    z[q]   = g->L * gsl_rng_uniform(g->rng);
    dz[q] = cz[q] = 0;
    for (PetscInt l = 0; l < g->d; l++) u[q * g->d + l] = gsl_ran_gaussian_ziggurat(g->rng, sqrt((par->T0[k] > 0 ? par->T0[k] : 1.0) / g->rule.m[k]));
  }
  PetscCall(RestoreFields(g, &z, &u, &dz, &cz, &spc, &pid));
  PetscCall(Relocate(g));
  g->stats.sent = 0;
  g->stats.seconds_migrate = g->stats.seconds_reduce = g->stats.bytes_reduce = 0;
  {
    PetscReal T;
    PetscCall(ImmixDSMCSpatialSwarmRescale(g, &T));
  }
  *gp = g;
  PetscFunctionReturn(0);
}

/*@
   ImmixDSMCSpatialSwarmDestroy - frees the decomposed gas (its DMDA, DMSwarm, buffers and generator)

   Collective

   Input Parameter:
.  gp - the gas; NULL is a no-op

.seealso: ImmixDSMCSpatialSwarmCreate()
@*/
PetscErrorCode ImmixDSMCSpatialSwarmDestroy(ImmixDSMCSpatialSwarm *gp)
{
  ImmixDSMCSpatialSwarm g = *gp;

  PetscFunctionBegin;
  if (!g) PetscFunctionReturn(0);
  if (g->rng) gsl_rng_free(g->rng);
  PetscCall(DMDestroy(&g->sw));
  PetscCall(VecDestroy(&g->theta));
  PetscCall(DMDestroy(&g->da));
  PetscCall(PetscFree(g->owner));
  PetscCall(PetscFree2(g->cstart, g->ccnt));
  PetscCall(PetscFree(g->csum));
  PetscCall(PetscFree(g->gsum));
  PetscCall(PetscFree2(g->rcounts, g->rdispls));
  PetscCall(PetscFree3(g->key, g->perm, g->scratch));
  PetscCall(PetscFree(g->sendbuf[0]));
  PetscCall(PetscFree(g->sendbuf[1]));
  PetscCall(PetscFree(g->recvbuf));
  PetscCall(PetscFree(*gp));
  PetscFunctionReturn(0);
}

/*@
   ImmixDSMCSpatialSwarmStream - free streaming over a step, then migration to the owners of the new cells and the sort into cells by particle id

   Collective

   Input Parameters:
+  g - the gas
.  h - the step, in tau
-  lambda - the cooling rate that sets the flight time of the step (SD.1)

.seealso: ImmixDSMCSpatialSwarmCollide(), ImmixDSMCSpatialSwarmGetStats()
@*/
PetscErrorCode ImmixDSMCSpatialSwarmStream(ImmixDSMCSpatialSwarm g, PetscReal h, PetscReal lambda)
{
  const double f = ImmixDSMCSpatialFlightTime(h, lambda) / g->v0, L = g->L;
  PetscInt     n;
  double      *z, *u, *dz;

  PetscFunctionBegin;
  PetscCall(DMSwarmGetLocalSize(g->sw, &n));
  PetscCall(DMSwarmGetField(g->sw, "z", NULL, NULL, (void **)&z));
  PetscCall(DMSwarmGetField(g->sw, "u", NULL, NULL, (void **)&u));
  PetscCall(DMSwarmGetField(g->sw, "dz", NULL, NULL, (void **)&dz));
  ImmixDSMCSpatialStreamParticles(n, g->d, f, L, u, z, dz);
  g->lambda_step = lambda;
  PetscCall(DMSwarmRestoreField(g->sw, "dz", NULL, NULL, (void **)&dz));
  PetscCall(DMSwarmRestoreField(g->sw, "u", NULL, NULL, (void **)&u));
  PetscCall(DMSwarmRestoreField(g->sw, "z", NULL, NULL, (void **)&z));
  PetscCall(Relocate(g));
  g->stats.steps += 1;
  PetscFunctionReturn(0);
}

/* per-cell sums of the cell [b, b + n): M, P[d], sum m u^2 into s[0 .. d + 2) (accumulated in
   registers, then stored: the same additions in the same order) */
static inline void CellMomentsD(const ImmixDSMCSpatialSwarm g, PetscInt n, const double *u, const int *spc, double s[], const PetscInt d)
{
  const double *mass = g->rule.m;
  double        M = 0, P[IMMIX_MAXD], E = 0;
  for (PetscInt l = 0; l < d; l++) P[l] = 0;
  for (PetscInt p = 0; p < n; p++) {
    const double m = mass[spc[p]];
    M += m;
    for (PetscInt l = 0; l < d; l++) {
      P[l] += m * u[p * d + l];
      E += m * u[p * d + l] * u[p * d + l];
    }
  }
  s[0] = M;
  for (PetscInt l = 0; l < d; l++) s[1 + l] = P[l];
  s[1 + d] = E;
}

static void CellMoments(const ImmixDSMCSpatialSwarm g, PetscInt n, const double *u, const int *spc, double s[])
{
  if (g->d == 3) CellMomentsD(g, n, u, spc, s, 3);
  else if (g->d == 2) CellMomentsD(g, n, u, spc, s, 2);
  else CellMomentsD(g, n, u, spc, s, g->d);
}

/* SD.2-SD.3 per cell, the cell's stream (COLLIDE, global cell, step); then the per-cell sums
   M, P, sum m u^2, the dissipated energy, (theta_c - 1)^2 and the pairs (step_tot) */
/*@
   ImmixDSMCSpatialSwarmCollide - the cell temperatures and the collisions of one step (SD.2-SD.3)

   Collective

   Input Parameters:
+  g - the gas
-  h - the step, in tau

   Output Parameter:
.  ncoll - the number of pairs that collided, summed over all ranks

   Notes:
   The cell kernel of the single-rank gas (Maxwell or hard spheres, par->kernel) with the
   cell's stream (COLLIDE, global cell, step); then the per-cell sums are reduced in cell order.

.seealso: ImmixDSMCSpatialSwarmStream(), ImmixDSMCSpatialSwarmRescale()
@*/
PetscErrorCode ImmixDSMCSpatialSwarmCollide(ImmixDSMCSpatialSwarm g, PetscReal h, PetscReal *ncoll)
{
  const PetscInt d = g->d, nq = g->nq_step;
  const double   nbar = (double)g->N / g->nc, w = g->par.theta_tau > 0 ? PetscMin(1.0, h / g->par.theta_tau) : 1.0;
  const double   hsdt = g->par.kernel == IMMIX_DSMC_KERNEL_HARD_SPHERES ? ImmixDSMCSpatialFlightTime(h, g->lambda_step) * g->hs.dt_per_tau : 0;
  double        *u, *th;
  PetscInt      *spc;

  PetscFunctionBegin;
  PetscCall(DMSwarmGetField(g->sw, "u", NULL, NULL, (void **)&u));
  PetscCall(DMSwarmGetField(g->sw, "species", NULL, NULL, (void **)&spc));
  PetscCall(VecGetArray(g->theta, &th));
  for (PetscInt c = 0; c < g->nlc; c++) {
    const PetscInt n = g->ccnt[c], b = g->cstart[c];
    double        *uc = u + b * d, *s = g->csum + c * nq, loss = 0, t;
    const int     *sc = (const int *)spc + b;
    long           k  = 0;
    ImmixDSMCSpatialStreamSet(g->rng, g->seed, IMMIX_DSMCS_STREAM_COLLIDE, (uint64_t)(g->c0 + c), g->step);
    if (g->par.kernel == IMMIX_DSMC_KERNEL_HARD_SPHERES) { /* SD.12: the rate from |g| itself; theta is a diagnostic */
      k = (long)ImmixDSMCSpatialCellCollideHS(&g->rule, &g->hs, g->rng, n, uc, sc, nbar, hsdt, &t, &loss);
      if (t >= 0) th[c] += w * (t - th[c]);
    } else {
      t = ImmixDSMCSpatialCellTheta(&g->rule, n, uc, sc);
      if (t >= 0) th[c] += w * (t - th[c]);
      if (n >= 2) {
        k = ImmixDSMCSpatialCellPairs(g->rng, g->par.fixed_rate, n, nbar, th[c], h);
        ImmixDSMCSpatialCellCollide(&g->rule, g->rng, n, uc, sc, k, &loss);
      }
    }
    CellMoments(g, n, uc, sc, s);
    s[d + 2] = loss;
    s[d + 3] = (th[c] - 1) * (th[c] - 1);
    s[d + 4] = (double)k;
  }
  PetscCall(VecRestoreArray(g->theta, &th));
  PetscCall(DMSwarmRestoreField(g->sw, "species", NULL, NULL, (void **)&spc));
  PetscCall(DMSwarmRestoreField(g->sw, "u", NULL, NULL, (void **)&u));
  PetscCall(CellReduce(g, nq, g->step_tot));
  g->Elost += g->step_tot[d + 2];
  g->theta_var += g->step_tot[d + 3];
  g->theta_nvar += g->nc;
  *ncoll = g->step_tot[d + 4];
  g->step++;
  PetscFunctionReturn(0);
}

/* rescale with the sums M, P, sum m u^2 in tot (total momentum removed, T = 1) */
static PetscErrorCode RescaleWith(ImmixDSMCSpatialSwarm g, const double tot[], PetscReal *Tout)
{
  const PetscInt d = g->d;
  double         U[IMMIX_MAXD], E = tot[1 + d], T, f, *u;
  PetscInt       n;

  PetscFunctionBegin;
  for (PetscInt l = 0; l < d; l++) {
    U[l] = tot[1 + l] / tot[0];
    E -= tot[1 + l] * U[l]; /* sum m (u - U)^2 = sum m u^2 - P.U */
  }
  T = E / (d * g->N);
  f = 1 / sqrt(T);
  PetscCall(DMSwarmGetLocalSize(g->sw, &n));
  PetscCall(DMSwarmGetField(g->sw, "u", NULL, NULL, (void **)&u));
  for (PetscInt p = 0; p < n; p++)
    for (PetscInt l = 0; l < d; l++) u[p * d + l] = (u[p * d + l] - U[l]) * f;
  PetscCall(DMSwarmRestoreField(g->sw, "u", NULL, NULL, (void **)&u));
  g->Elost *= f * f;
  *Tout = T;
  PetscFunctionReturn(0);
}

static PetscErrorCode MomentSums(ImmixDSMCSpatialSwarm g, double tot[])
{
  double   *u;
  PetscInt *spc;

  PetscFunctionBegin;
  PetscCall(DMSwarmGetField(g->sw, "u", NULL, NULL, (void **)&u));
  PetscCall(DMSwarmGetField(g->sw, "species", NULL, NULL, (void **)&spc));
  for (PetscInt c = 0; c < g->nlc; c++) CellMoments(g, g->ccnt[c], u + g->cstart[c] * g->d, (const int *)spc + g->cstart[c], g->csum + c * (g->d + 2));
  PetscCall(DMSwarmRestoreField(g->sw, "species", NULL, NULL, (void **)&spc));
  PetscCall(DMSwarmRestoreField(g->sw, "u", NULL, NULL, (void **)&u));
  PetscCall(CellReduce(g, g->d + 2, tot));
  PetscFunctionReturn(0);
}

/*@
   ImmixDSMCSpatialSwarmRescale - removes the total momentum and rescales the velocities to T = 1

   Collective

   Input Parameter:
.  g - the gas

   Output Parameter:
.  T - the temperature before the rescaling

.seealso: ImmixDSMCSpatialSwarmTotals()
@*/
PetscErrorCode ImmixDSMCSpatialSwarmRescale(ImmixDSMCSpatialSwarm g, PetscReal *T)
{
  double tot[IMMIX_MAXD + 2];

  PetscFunctionBegin;
  PetscCall(MomentSums(g, tot));
  PetscCall(RescaleWith(g, tot, T));
  PetscFunctionReturn(0);
}

/*@
   ImmixDSMCSpatialSwarmTotals - the global totals of the decomposed gas, the same on every rank and for any layout

   Collective

   Input Parameter:
.  g - the gas

   Output Parameters:
+  M - the total mass
.  P - the total momentum, d components
.  E - the kinetic energy sum m u^2/2
-  Elost - the energy dissipated in collisions so far

.seealso: ImmixDSMCSpatialGasTotals(), ImmixDSMCSpatialSwarmRescale()
@*/
PetscErrorCode ImmixDSMCSpatialSwarmTotals(ImmixDSMCSpatialSwarm g, PetscReal *M, PetscReal P[], PetscReal *E, PetscReal *Elost)
{
  double tot[IMMIX_MAXD + 2];

  PetscFunctionBegin;
  PetscCall(MomentSums(g, tot));
  *M = tot[0];
  for (PetscInt l = 0; l < g->d; l++) P[l] = tot[1 + l];
  *E     = 0.5 * tot[1 + g->d];
  *Elost = g->Elost;
  PetscFunctionReturn(0);
}

/* SD.4 per particle, the particle's stream (WAVE, id); then relocation (positions change) and
   the rescaling to T = 1; the unwrapped displacements restart and cz := u_z/v0 (SD.11) */
/*@
   ImmixDSMCSpatialSwarmImposeWave - imposes the wave of the parameters on every particle (SD.4)

   Collective

   Input Parameter:
.  g - the gas

   Notes:
   Each particle's displacement uses its own stream (WAVE, id); then the particles move to
   their new cells' owners, the gas is rescaled to T = 1, the unwrapped displacements restart
   and cz = u_z/v0 (SD.11).  The traffic statistics are left as they were.

   Errors: PETSC_ERR_USER_INPUT when the amplitude times the number of modes exceeds 1, or for
   the shear wave in d = 1.

.seealso: ImmixDSMCSpatialSwarmCreate(), ImmixDSMCSpatialRunDecomposed()
@*/
PetscErrorCode ImmixDSMCSpatialSwarmImposeWave(ImmixDSMCSpatialSwarm g)
{
  const double x1 = (double)g->Nk[0] / g->N;
  PetscInt     n;
  double      *z, *u, *dz, *cz;
  PetscInt    *spc;
  PetscInt64  *pid;
  PetscReal    T;

  PetscFunctionBegin;
  PetscCheck(g->par.amp * g->par.nmodes <= 1, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "dsmc-spatial: -dsmcs_amp %g times %" PetscInt_FMT " modes exceeds 1 (densities would become negative)", (double)g->par.amp, g->par.nmodes);
  PetscCheck(g->par.wave != IMMIX_DSMCS_SHEAR || g->d >= 2, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "dsmc-spatial: the shear wave needs d >= 2");
  PetscCall(DMSwarmGetLocalSize(g->sw, &n));
  PetscCall(GetFields(g, &z, &u, &dz, &cz, &spc, &pid));
  for (PetscInt p = 0; p < n; p++) {
    ImmixDSMCSpatialStreamSet(g->rng, g->seed, IMMIX_DSMCS_STREAM_WAVE, (uint64_t)pid[p], 0);
    ImmixDSMCSpatialWaveParticle(&g->par, g->d, g->v0, x1, g->rng, (int)spc[p], &z[p], &u[p * g->d]);
    dz[p] = 0;
  }
  PetscCall(RestoreFields(g, &z, &u, &dz, &cz, &spc, &pid));
  {
    const ImmixDSMCSpatialSwarmStats keep = g->stats; /* the traffic statistics are of the streaming steps */
    PetscCall(Relocate(g));
    g->stats = keep;
  }
  PetscCall(ImmixDSMCSpatialSwarmRescale(g, &T));
  PetscCall(DMSwarmGetLocalSize(g->sw, &n));
  PetscCall(GetFields(g, &z, &u, &dz, &cz, &spc, &pid));
  for (PetscInt p = 0; p < n; p++) cz[p] = u[p * g->d] / g->v0;
  PetscCall(RestoreFields(g, &z, &u, &dz, &cz, &spc, &pid));
  PetscFunctionReturn(0);
}

/*@
   ImmixDSMCSpatialSwarmLocalCheck - the particles on this rank and whether each lies in a cell this rank owns (for tests)

   Not collective

   Input Parameter:
.  g - the gas

   Output Parameters:
+  nlocal - the number of particles on this rank
-  owned - PETSC_TRUE when every one is inside the box and in a cell of this rank

.seealso: ImmixDSMCSpatialSwarmStream()
@*/
PetscErrorCode ImmixDSMCSpatialSwarmLocalCheck(ImmixDSMCSpatialSwarm g, PetscInt *nlocal, PetscBool *owned)
{
  double *z;

  PetscFunctionBegin;
  PetscCall(DMSwarmGetLocalSize(g->sw, nlocal));
  PetscCall(DMSwarmGetField(g->sw, "z", NULL, NULL, (void **)&z));
  *owned = PETSC_TRUE;
  for (PetscInt p = 0; p < *nlocal; p++) {
    const PetscInt c = CellOf(g, z[p]);
    if (c < g->c0 || c >= g->c0 + g->nlc || z[p] < 0 || z[p] >= g->L) *owned = PETSC_FALSE;
  }
  PetscCall(DMSwarmRestoreField(g->sw, "z", NULL, NULL, (void **)&z));
  PetscFunctionReturn(0);
}

/*@
   ImmixDSMCSpatialSwarmGetStats - the decomposition and traffic statistics of the gas

   Not collective

   Input Parameter:
.  g - the gas

   Output Parameter:
.  st - ranks, cells per rank, steps, particles sent, bytes per particle, wall times of the
        migration, the reductions and the steps (rank 0)

.seealso: ImmixDSMCSpatialRunDecomposed()
@*/
PetscErrorCode ImmixDSMCSpatialSwarmGetStats(ImmixDSMCSpatialSwarm g, ImmixDSMCSpatialSwarmStats *st)
{
  PetscFunctionBegin;
  *st = g->stats;
  /* the packed point of DMSwarm's migration buffer: every registered field */
  st->bytes_per_point = g->stats.bytes_fields;
  PetscFunctionReturn(0);
}

/* the sample sums per cell: amplitude sums (SD.5), the ballistic reference sums (SD.11) and
   the species-1 sum of dz^2 -> a[nm], ff[nm], msd */
static PetscErrorCode Sample(ImmixDSMCSpatialSwarm g, double Phi, double a[], double ff[], double *msd)
{
  const PetscInt nm = g->par.nmodes, ns = IMMIX_DSMCS_NSUMS(nm), nq = ns + nm + 1;
  const double   k1 = 2 * PETSC_PI / g->L;
  double        *z, *u, *dz, *cz, tot[IMMIX_DSMCS_NSUMS(IMMIX_DSMCS_MAXMODES) + IMMIX_DSMCS_MAXMODES + 1];
  PetscInt      *spc;
  PetscInt64    *pid;

  PetscFunctionBegin;
  PetscCall(GetFields(g, &z, &u, &dz, &cz, &spc, &pid));
  for (PetscInt c = 0; c < g->nlc; c++) {
    const PetscInt b = g->cstart[c], n = g->ccnt[c];
    double        *s = g->csum + c * nq;
    for (PetscInt q = 0; q < nq; q++) s[q] = 0;
    ImmixDSMCSpatialAmplitudeSums(&g->par, &g->rule, g->v0, n, z + b, u + b * g->d, (const int *)spc + b, s);
    for (PetscInt p = b; p < b + n; p++)
      if (spc[p] == 0) {
        for (PetscInt j = 0; j < nm; j++) s[ns + j] += cos((j + 1) * k1 * cz[p] * Phi);
        s[ns + nm] += dz[p] * dz[p];
      }
  }
  PetscCall(RestoreFields(g, &z, &u, &dz, &cz, &spc, &pid));
  PetscCall(CellReduce(g, nq, tot));
  ImmixDSMCSpatialAmplitudeFinish(&g->par, g->d, g->N, g->Nk[0], tot, a);
  for (PetscInt j = 0; j < nm; j++) ff[j] = tot[ns + j] / g->Nk[0];
  *msd = tot[ns + nm] / g->Nk[0];
  PetscFunctionReturn(0);
}

static PetscErrorCode Step(ImmixDSMCSpatialSwarm g, PetscReal h, PetscReal *lambda, double *ncoll)
{
  PetscReal      T, nc;
  PetscLogDouble a, b;
  const double   r0 = g->reduce_clock;

  PetscFunctionBegin;
  PetscCall(PetscTime(&a));
  PetscCall(ImmixDSMCSpatialSwarmStream(g, h, *lambda));
  PetscCall(ImmixDSMCSpatialSwarmCollide(g, h, &nc));
  PetscCall(RescaleWith(g, g->step_tot, &T)); /* the sums after the collisions */
  PetscCall(PetscTime(&b));
  g->stats.seconds += b - a;
  g->stats.seconds_reduce += g->reduce_clock - r0;
  *lambda = log(T) / h;
  *ncoll += nc;
  PetscFunctionReturn(0);
}

/* one replica: the protocol of the single-rank Replica (src/dsmc/spatial.c) */
static PetscErrorCode Replica(MPI_Comm comm, const ImmixMixture *mix, const ImmixDSMCSpatialParams *par, ImmixDSMCSpatialMigrate migrate, unsigned long seed, PetscInt nsamp, double amp[], double ffl[], double msd[], double *lam, double *ncoll, double *thsd, ImmixDSMCSpatialSwarmStats *st)
{
  ImmixDSMCSpatialSwarm g;
  const PetscReal       h = par->dt, hr = par->dt_run > 0 ? par->dt_run : par->dt;
  const long            nequil = (long)llround(par->tau_equil / h), per = (long)llround(par->sample_dt / hr);
  PetscReal             lambda = 0;
  double                a[IMMIX_DSMCS_MAXMODES], ff[IMMIX_DSMCS_MAXMODES], lnT = 0, Phi = 0;

  PetscFunctionBegin;
  PetscCheck(per >= 1, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "dsmc-spatial: -dsmcs_sample_dt %g is shorter than the step -dsmcs_dt %g", (double)par->sample_dt, (double)hr);
  PetscCall(ImmixDSMCSpatialSwarmCreate(comm, mix, par, migrate, seed, &g));
  *ncoll = 0;
  for (long t = 0; t < nequil; t++) PetscCall(Step(g, h, &lambda, ncoll));
  g->theta_var  = 0;
  g->theta_nvar = 0;
  PetscCall(ImmixDSMCSpatialSwarmImposeWave(g));
  for (PetscInt j = 0; j < nsamp; j++) {
    if (j > 0)
      for (long t = 0; t < per; t++) {
        Phi += hr;
        PetscCall(Step(g, hr, &lambda, ncoll));
        lnT += lambda * hr;
      }
    PetscCall(Sample(g, Phi, a, ff, &msd[j]));
    for (PetscInt n = 0; n < par->nmodes; n++) {
      amp[n * nsamp + j] = a[n];
      ffl[n * nsamp + j] = ff[n];
    }
  }
  *lam  = nsamp > 1 ? lnT / ((nsamp - 1) * per * hr) : 0;
  *thsd = g->theta_nvar ? sqrt(g->theta_var / g->theta_nvar) : 0;
  if (st) PetscCall(ImmixDSMCSpatialSwarmGetStats(g, st));
  PetscCall(ImmixDSMCSpatialSwarmDestroy(&g));
  PetscFunctionReturn(0);
}

const char *const ImmixDSMCSpatialMigrates[] = {"neighbour", "dmswarm", "ImmixDSMCSpatialMigrate", "IMMIX_DSMCS_MIGRATE_", NULL};

/*@
   ImmixDSMCSpatialRunDecomposed - the spatial DSMC run of ImmixDSMCSpatialRun() with the box decomposed over the ranks

   Collective

   Input Parameters:
+  comm - the communicator; every replica runs on all of it, one after the other
.  mix - the mixture
.  par - the parameters (replicas >= 2, 1..IMMIX_DSMCS_MAXMODES modes)
-  migrate - how particles change rank

   Output Parameters:
+  dat - the amplitudes, form factors and MSD per replica and sample, the cooling rates and
         their mean and error, the collision count and speed (collisions per second per rank)
-  st - the decomposition statistics of the last replica (may be NULL)

   Notes:
   Replica r uses seed par->seed + r.  No checkpoints: dat->complete is always true.  The
   results do not depend on the number of ranks; they differ from ImmixDSMCSpatialRun()'s
   (other random streams, the same algorithm).

   Errors: PETSC_ERR_USER_INPUT for fewer than 2 replicas, a number of modes out of range, or
   the shear wave in d = 1; those of ImmixDSMCSpatialSwarmCreate().

.seealso: ImmixDSMCSpatialRun(), ImmixDSMCSpatialSwarmCreate()
@*/
PetscErrorCode ImmixDSMCSpatialRunDecomposed(MPI_Comm comm, const ImmixMixture *mix0, const ImmixDSMCSpatialParams *par, ImmixDSMCSpatialMigrate migrate, ImmixDSMCSpatialData *dat, ImmixDSMCSpatialSwarmStats *st)
{
  ImmixMixture   mix;
  const PetscInt R = par->replicas, nm = par->nmodes;
  PetscInt       nsamp;
  double        *amp, *ffl, *msd, *lam, ncoll = 0, thsd = 0;
  PetscLogDouble t0, t1;
  PetscMPIInt    size;

  PetscFunctionBegin;
  PetscCheck(R >= 2, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "dsmc-spatial: error bars need at least 2 replicas, got %" PetscInt_FMT, R);
  PetscCheck(nm >= 1 && nm <= IMMIX_DSMCS_MAXMODES, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "dsmc-spatial: -dsmcs_modes %" PetscInt_FMT " outside [1, %d]", nm, IMMIX_DSMCS_MAXMODES);
  PetscCheck(par->wave != IMMIX_DSMCS_SHEAR || mix0->d >= 2, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "dsmc-spatial: -dsmcs_wave shear needs d >= 2");
  PetscCallMPI(MPI_Comm_size(comm, &size));
  PetscCall(PetscMemzero(dat, sizeof(*dat)));
  PetscCall(ImmixDSMCSpatialRealisedMixture(mix0, par->N, &mix));
  PetscCall(ImmixDSMCMultiSpeciesCounts(mix0, par->N, dat->Nk));
  nsamp = (PetscInt)llround(par->tau_run / par->sample_dt) + 1;
  PetscCall(PetscCalloc1(R * nm * nsamp, &amp));
  PetscCall(PetscCalloc1(R * nm * nsamp, &ffl));
  PetscCall(PetscCalloc1(R * nsamp, &msd));
  PetscCall(PetscCalloc1(R, &lam));
  PetscCall(PetscTime(&t0));
  for (PetscInt r = 0; r < R; r++) {
    double nc = 0, th = 0;
    PetscCall(Replica(comm, &mix, par, migrate, par->seed + (unsigned long)r, nsamp, &amp[r * nm * nsamp], &ffl[r * nm * nsamp], &msd[r * nsamp], &lam[r], &nc, &th, st));
    ncoll += nc;
    thsd += th / R;
  }
  PetscCall(PetscTime(&t1));
  dat->nsamp     = nsamp;
  dat->nmodes    = nm;
  dat->nrep      = R;
  dat->nrep_total = R;
  dat->complete  = PETSC_TRUE; /* no checkpoints, no interruption here */
  dat->sample_dt = par->sample_dt;
  for (PetscInt n = 0; n < nm; n++) dat->k[n] = 2 * PETSC_PI * (n + 1) / par->L;
  dat->amp = amp;
  dat->msd = msd;
  dat->ff  = ffl;
  for (PetscInt r = 0; r < PetscMin(R, 64); r++) dat->lambda[r] = lam[r];
  dat->lambda_mean           = gsl_stats_mean(lam, 1, (size_t)R);
  dat->lambda_err            = gsl_stats_sd(lam, 1, (size_t)R) / sqrt((double)R);
  dat->collisions            = ncoll;
  dat->seconds               = t1 - t0;
  dat->collisions_per_second = ncoll / size / PetscMax(t1 - t0, 1e-9);
  dat->min_cell_mean         = (double)par->N / par->ncells;
  dat->theta_sd              = thsd;
  PetscCall(PetscFree(lam));
  PetscFunctionReturn(0);
}
