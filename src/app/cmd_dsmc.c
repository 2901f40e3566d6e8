/*
   bin/immix dsmc: DSMC of the homogeneous mixture with error bars from independent
   replicas, spread over the MPI ranks of PETSC_COMM_WORLD; checkpoint/restart; SIGINT,
   SIGTERM and SIGHUP write a last checkpoint and the statistics gathered so far.  docs/dsmc.md.

   Work units ("tasks"): task t = p R + r is replica r of sweep point p; rank t % size
   runs it, with the seed ImmixDSMCReplicaSeed(seed, t): the statistics do not depend on
   the number of ranks.  Result records are summed over ranks slot by slot (each slot has
   a single owner), so the reduction is exact.

   Checkpoint file (rank k of a parallel run: FILE.k), version 2:
     magic[32] "IMMIX-DSMC-CHECKPOINT-2", uint64 file length,
     payload: int64 {ranks, rank, tasks, record size, option-table signature},
              the options that change the results (opt_fields[], values, not a hash),
              per task of this rank: int64 status, double collisions, double seconds,
              the record of a finished task, the state of the running one (ImmixDSMCSave),
     uint64 checksum (ImmixDSMCStreamChecksum of the payload, then of magic and length).
   Written by the checkpoint engine (src/dsmc/checkpoint.c) to FILE.tmpXXXXXX (a new file,
   ImmixTempCreate) in the same folder, fsync'd, renamed over FILE, the folder fsync'd.
   A run with -checkpoint holds an fcntl lock on FILE.lock (the kernel drops it when the
   process dies, so a killed run never blocks its restart; the file records the pid for the
   message of a second run).  Set-up steps that can fail on some ranks only (memory, lock,
   restart file, first checkpoint) are collective: every rank fails with the message of the
   lowest failing rank, printed once.
*/
#include "app.h"
#include <immix/sys.h>
#include <immix/transport.h>
#include <immix/dsmc.h>
#include <immix/hcs.h>
#include <immix/options.h>
#include <immix/compare_dsmc.h>
#include <immix/dsmc_ensemble.h>
#include <immix/dsmc_estimators.h>
#include "sweep.h"
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <math.h>
#include <errno.h>
#include <stddef.h>
#include <fcntl.h>
#include <unistd.h>
#include <sys/stat.h>

#define CKPT_MAGIC "IMMIX-DSMC-CHECKPOINT-2"

/* the framing of immix dsmc's checkpoints (src/dsmc/checkpoint.c) and the texts of its messages */
static const ImmixCheckpointFormat ckpt_format = {CKPT_MAGIC, "", "option -restart: ", "", "an immix dsmc"};

/* every option that changes the results (stored in the checkpoint, compared on -restart) and
   the I/O and timing options (not stored) */
typedef struct {
  ImmixMixture    base;
  ImmixSweep      sweep;
  ImmixDSMCParams par;
  PetscInt        R, N1fixed, seed;
  /* I/O, progress and checkpoint timing: a restart may change them */
  char      out[PETSC_MAX_PATH_LEN], ckpt[PETSC_MAX_PATH_LEN], restart[PETSC_MAX_PATH_LEN];
  PetscBool progress, progress_set, help;
  PetscReal ckpt_interval, ckpt_tau, interrupt_tau, progress_dt;
} Options;

/* The stored options (the identity check of a restart, ImmixCheckpointFieldsCompare): one table
   for save and load.  n > 1: an array of n elements. */
#define OFIELD(opt, type, member, n) {opt, type, offsetof(Options, member), n}
static const ImmixCheckpointField opt_fields[] = {
  OFIELD("-d", IMMIX_CKPT_INT, base.d, 1),
  OFIELD("-species", IMMIX_CKPT_INT, base.s, 1),
  OFIELD("-mu", IMMIX_CKPT_REAL, base.mu, 1),
  OFIELD("-x1", IMMIX_CKPT_REAL, base.x1, 1),
  OFIELD("-alpha11 (or -alpha)", IMMIX_CKPT_REAL, base.alpha[0][0], 1),
  OFIELD("-alpha12 (or -alpha)", IMMIX_CKPT_REAL, base.alpha[0][1], 1),
  OFIELD("-alpha22 (or -alpha)", IMMIX_CKPT_REAL, base.alpha[1][1], 1),
  OFIELD("-tracer", IMMIX_CKPT_BOOL, base.tracer, 1),
  OFIELD("-sweep", IMMIX_CKPT_BOOL, sweep.active, 1),
  OFIELD("-sweep (parameter)", IMMIX_CKPT_STR32, sweep.param, 1),
  OFIELD("-sweep_min", IMMIX_CKPT_REAL, sweep.min, 1),
  OFIELD("-sweep_max", IMMIX_CKPT_REAL, sweep.max, 1),
  OFIELD("-sweep_n", IMMIX_CKPT_INT, sweep.n, 1),
  OFIELD("-sweep_log", IMMIX_CKPT_BOOL, sweep.log, 1),
  OFIELD("-series", IMMIX_CKPT_BOOL, sweep.series, 1),
  OFIELD("-series (parameter)", IMMIX_CKPT_STR32, sweep.series_param, 1),
  OFIELD("-series_values (count)", IMMIX_CKPT_INT, sweep.nseries, 1),
  OFIELD("-series_values", IMMIX_CKPT_REAL, sweep.series_values, 64),
  OFIELD("-N", IMMIX_CKPT_INT, par.N, 1),
  OFIELD("-dsmc_N1", IMMIX_CKPT_INT, N1fixed, 1),
  OFIELD("-seed", IMMIX_CKPT_INT, seed, 1),
  OFIELD("-dsmc_rng", IMMIX_CKPT_STR32, par.rng, 1),
  OFIELD("-replicas", IMMIX_CKPT_INT, R, 1),
  OFIELD("-tau_equil", IMMIX_CKPT_REAL, par.tau_equil, 1),
  OFIELD("-tau_sample", IMMIX_CKPT_REAL, par.tau_sample, 1),
  OFIELD("-dsmc_sample_dt", IMMIX_CKPT_REAL, par.sample_dt, 1),
  OFIELD("-dsmc_full_dt", IMMIX_CKPT_REAL, par.full_dt, 1),
  OFIELD("-dsmc_rescale_dt", IMMIX_CKPT_REAL, par.rescale_dt, 1),
  OFIELD("-dsmc_lag_max", IMMIX_CKPT_REAL, par.lag_max, 1),
  OFIELD("-dsmc_nlag", IMMIX_CKPT_INT, par.nlag, 1),
  OFIELD("-dsmc_track", IMMIX_CKPT_INT, par.ntrack, 1),
  OFIELD("-dsmc_blocks", IMMIX_CKPT_INT, par.nblocks, 1),
  OFIELD("-dsmc_ens_window", IMMIX_CKPT_REAL, par.ens_window, 1),
};
#undef OFIELD
#define NOPT ((PetscInt)(sizeof(opt_fields) / sizeof(opt_fields[0])))

typedef struct {
  ImmixMixture    mix; /* with x1 = N1/N */
  ImmixDSMCParams par;
  ImmixDSMCTheory th;  /* HCS, times, diffusion at this x1 (src/compare/dsmc_coefficients.c) */
} Point;

typedef struct {
  PetscInt status; /* 0 not started, 1 running (state in the checkpoint), 2 done */
  double   coll, seconds;
} TaskInfo;

/* everything the command owns; RunDestroy frees it on every path */
typedef struct {
  Options          o;
  PetscMPIInt      size, rank;
  PetscInt         npts, ntasks, rsize, cur;
  Point           *pts;
  TaskInfo        *info;
  double          *res, *coll, *secs, *pres, *fitD, *lx, *ly, *w, *ty;
  PetscInt        *status;
  ImmixDSMC        sim;
  ImmixCheckpointLock lock; /* fd -1: no lock held */
  ImmixCheckpointSignals sig; /* NULL: the handlers are not installed */
  PetscBool        interrupted;
  PetscInt         global_interrupted;
  double           t_start, work_total, work_done;
} Run;

/* -------------------------------------------------------------- collective error handling */
typedef struct {
  Run *r;
  PetscErrorCode (*step)(Run *);
} CollectiveStep;

static PetscErrorCode CallStep(void *ctx)
{
  CollectiveStep *c = (CollectiveStep *)ctx;
  return c->step(c->r);
}

/* runs step(r) on every rank; if it fails anywhere, every rank fails (ImmixAppCollective) */
static PetscErrorCode Collective(Run *r, PetscErrorCode (*step)(Run *))
{
  CollectiveStep c = {r, step};

  PetscFunctionBegin;
  PetscCall(ImmixAppCollective(PETSC_COMM_WORLD, "dsmc", CallStep, &c));
  PetscFunctionReturn(0);
}

static void FormatBytes(double b, char buf[], size_t len)
{
  if (b >= 1e9) snprintf(buf, len, "%.1f GB", b / 1e9);
  else if (b >= 1e6) snprintf(buf, len, "%.1f MB", b / 1e6);
  else snprintf(buf, len, "%.0f kB", b / 1e3);
}

static void FormatSeconds(double s, char buf[], size_t len)
{
  if (!(s >= 0) || !isfinite(s)) snprintf(buf, len, "?");
  else if (s < 120) snprintf(buf, len, "%.0f s", s);
  else if (s < 7200) snprintf(buf, len, "%.0f min %02.0f s", floor(s / 60), fmod(s, 60));
  else snprintf(buf, len, "%.1f h", s / 3600);
}

/* -------------------------------------------------------------- options */
static PetscErrorCode ParseOptions(Options *o)
{
  const char *rngs[] = {"taus2", "taus113", "mt19937"};
  PetscInt    rngi   = 0;

  PetscFunctionBegin;
  PetscCall(PetscMemzero(o, sizeof(*o)));
  o->R             = 4;
  o->seed          = 1;
  o->ckpt_interval = 600;
  o->progress_dt   = 10;
  PetscCall(ImmixMixtureSetDefaults(&o->base));
  PetscCall(ImmixMixtureSetContext(&o->base, ImmixAppContext()));
  o->base.x1 = 1e-3;
  PetscCall(ImmixMixtureSetUp(&o->base));
  PetscCall(ImmixMixtureSetFromOptions(&o->base));
  PetscCall(ImmixSweepSetFromOptions(&o->sweep));
  PetscCall(ImmixDSMCParamsSetDefaults(&o->par));
  PetscOptionsBegin(PETSC_COMM_WORLD, NULL, "DSMC of the homogeneous mixture (immix dsmc)", NULL);
  PetscCall(ImmixOptionsIntMacro("-N", "Number of particles", 2, 2147483647, &o->par.N, NULL));
  PetscCall(ImmixOptionsIntMacro("-dsmc_N1", "Fix the number of impurities instead: N = round(N1/x1) at every point (0: use -N)", 0, 2147483647, &o->N1fixed, NULL));
  PetscCall(ImmixOptionsIntMacro("-seed", "Base seed of the random numbers (replica seeds are hashed from it)", 0, 2147483647, &o->seed, NULL));
  PetscCall(ImmixOptionsRealMacro("-tau_equil", "Equilibration length in tau (-1: auto = max(20, 2 (5 + ln(max(1, E1/E / x1)))/|lambda1^(0)-lambda2^(0)|, 5 t_corr), at most 2e4)", -1, PETSC_FALSE, 1e12, &o->par.tau_equil, NULL));
  PetscCall(ImmixOptionsRealMacro("-tau_sample", "Sampling length in tau (per replica)", 0, PETSC_TRUE, 1e12, &o->par.tau_sample, NULL));
  PetscCall(ImmixOptionsIntMacro("-replicas", "Independent replicas per state point (error bars from their spread; 1: batch means over blocks)", 1, 1000000, &o->R, NULL));
  PetscCall(ImmixOptionsRealMacro("-dsmc_sample_dt", "Interval (tau) of the impurity samples (T1, E1/E, Lambda4^(1))", 0, PETSC_TRUE, 1e12, &o->par.sample_dt, NULL));
  PetscCall(ImmixOptionsRealMacro("-dsmc_full_dt", "Interval (tau) of the full samples (Lambda4^(2), O(N) each)", 0, PETSC_TRUE, 1e12, &o->par.full_dt, NULL));
  PetscCall(ImmixOptionsRealMacro("-dsmc_rescale_dt", "Interval (tau) of rescaling to v0 = 1 and removal of the total momentum", 0, PETSC_TRUE, 1e6, &o->par.rescale_dt, NULL));
  PetscCall(ImmixOptionsRealMacro("-dsmc_lag_max", "Longest lag (tau) of MSD and VACF (-1: auto = 10 t_corr, t_corr = 1/(r + lambda/2))", -1, PETSC_FALSE, 1e12, &o->par.lag_max, NULL));
  PetscCall(ImmixOptionsIntMacro("-dsmc_nlag", "Lag steps in [0, lag_max]", 2, 100000, &o->par.nlag, NULL));
  PetscCall(ImmixOptionsIntMacro("-dsmc_track", "Impurities whose displacement is followed (at most N1)", 0, 1000000000, &o->par.ntrack, NULL));
  PetscCall(ImmixOptionsRealMacro("-dsmc_ens_window", "Window s (tau) of the ensemble estimators E1_E_ens, lambda_ens (-1: auto = min(5/|lambda1^(0)-lambda2^(0)|, tau_sample/4))", -1, PETSC_FALSE, 1e12, &o->par.ens_window, NULL));
  PetscCall(ImmixOptionsIntMacro("-dsmc_blocks", "Sampling blocks per replica (relaxation check; batch means when -replicas 1)", 1, 10000, &o->par.nblocks, NULL));
  PetscCall(PetscOptionsEList("-dsmc_rng", "GSL generator (taus2: fastest of GSL's good generators; see docs/dsmc.md)", NULL, rngs, 3, rngs[0], &rngi, NULL));
  PetscCall(PetscOptionsBool("-dsmc_progress", "Progress lines on stderr (default: on when the run is estimated to take more than 30 s)", NULL, o->progress, &o->progress, &o->progress_set));
  PetscCall(ImmixOptionsRealMacro("-dsmc_progress_interval", "Seconds between progress lines", 0, PETSC_TRUE, 1e9, &o->progress_dt, NULL));
  PetscCall(PetscOptionsString("-checkpoint", "Checkpoint file (rank k of a parallel run writes FILE.k; FILE.lock keeps a second run off)", NULL, o->ckpt, o->ckpt, sizeof(o->ckpt), NULL));
  PetscCall(ImmixOptionsRealMacro("-checkpoint_interval", "Seconds of wall time between checkpoints", 0, PETSC_TRUE, 1e12, &o->ckpt_interval, NULL));
  PetscCall(ImmixOptionsRealMacro("-checkpoint_tau", "Also checkpoint every this many tau of the running replica (0: off)", 0, PETSC_FALSE, 1e12, &o->ckpt_tau, NULL));
  PetscCall(PetscOptionsString("-restart", "Continue from this checkpoint file (the options that change the results must be those of the original run)", NULL, o->restart, o->restart, sizeof(o->restart), NULL));
  PetscCall(ImmixOptionsRealMacro("-dsmc_interrupt_tau", "Testing: act as on SIGINT when the running replica reaches this tau (0: off)", 0, PETSC_FALSE, 1e12, &o->interrupt_tau, NULL));
  PetscOptionsEnd();
  o->par.seed = (unsigned long)o->seed;
  PetscCall(PetscStrncpy(o->par.rng, rngs[rngi], sizeof(o->par.rng)));
  PetscCall(ImmixAppGetOutput(o->out, sizeof(o->out)));
  PetscCall(PetscOptionsHasHelp(NULL, &o->help));
  if (o->help) PetscFunctionReturn(0); /* -help lists the options; no simulation */
  PetscCall(ImmixOptionsCheckUnused());
  { /* a folder given to -restart: named as -restart (it also becomes the -checkpoint file) */
    struct stat sb;
    PetscCheck(!(o->restart[0] && stat(o->restart, &sb) == 0 && S_ISDIR(sb.st_mode)), PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "option -restart: %s is a directory, not a checkpoint file", o->restart);
  }
  if (o->restart[0] && !o->ckpt[0]) PetscCall(PetscStrncpy(o->ckpt, o->restart, sizeof(o->ckpt)));
  PetscFunctionReturn(0);
}

/* -------------------------------------------------------------- state points */
static PetscErrorCode SetUpPoint(const ImmixMixture *mix0, const ImmixDSMCParams *par_in, PetscInt N1fixed, Point *pt)
{
  ImmixDSMCParams par1 = *par_in, *par0 = &par1;
  PetscInt        N1;

  PetscFunctionBegin;
  if (N1fixed > 0) { /* -dsmc_N1: N = round(N1/x1) at every point */
    PetscCheck(mix0->x1 > 0 && N1fixed / mix0->x1 < 2147483647.0, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "option -dsmc_N1 = %" PetscInt_FMT " with x1 = %g needs N = N1/x1 in [2, 2^31-1]", N1fixed, (double)mix0->x1);
    par0->N = (PetscInt)llround(N1fixed / mix0->x1);
  }
  N1 = ImmixDSMCImpurities(mix0, par0->N);
  PetscCheck(N1 >= 1, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "round(x1 N) = round(%g * %" PetscInt_FMT ") = 0: no impurity to simulate; raise -N or -x1", (double)mix0->x1, par0->N);
  PetscCheck(par0->N - N1 >= 1, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "round((1 - x1) N) = 0: no gas particle to simulate; lower -x1");
  pt->mix    = *mix0;
  pt->mix.x1 = (PetscReal)N1 / (PetscReal)par0->N;
  PetscCall(ImmixMixtureSetUp(&pt->mix));
  pt->par = *par0;
  PetscCall(ImmixDSMCTheoryCompute(&pt->mix, &pt->th));
  PetscCall(ImmixDSMCTheoryAutoParams(&pt->th, &pt->par));
  PetscFunctionReturn(0);
}

/* sizes in PetscInt/PetscMPIInt range, the points, the result records */
static PetscErrorCode SetUpPoints(Run *r)
{
  const Options *o  = &r->o;
  const double   rs = (double)o->par.nblocks * (IMMIX_DSMC_NMOM + 3.0 * ((double)o->par.nlag + 1));

  PetscFunctionBegin;
  PetscCall(ImmixSweepGetSize(&o->sweep, &r->npts));
  PetscCheck(rs * o->R * r->npts <= 2147483647.0, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "dsmc: the result records would hold %.3g doubles (-replicas %" PetscInt_FMT " x %" PetscInt_FMT " points x -dsmc_blocks %" PetscInt_FMT " x (-dsmc_nlag %" PetscInt_FMT " + 1) x 3), more than the 32-bit index range 2^31-1; lower -dsmc_nlag, -dsmc_blocks or -replicas",
             rs * o->R * r->npts, o->R, r->npts, o->par.nblocks, o->par.nlag);
  r->ntasks = r->npts * o->R;
  r->rsize  = ImmixDSMCResultSize(&o->par);
  PetscCall(PetscCalloc1(r->npts, &r->pts));
  for (PetscInt p = 0; p < r->npts; p++) {
    ImmixMixture m;
    PetscCall(ImmixSweepGetPoint(&o->sweep, &o->base, p, &m));
    PetscCall(SetUpPoint(&m, &o->par, o->N1fixed, &r->pts[p]));
  }
  for (PetscInt t = r->rank; t < r->ntasks; t += r->size) {
    const Point *pt = &r->pts[t / o->R];
    r->work_total += (pt->par.tau_equil + pt->par.tau_sample) * pt->par.N / 2;
  }
  PetscFunctionReturn(0);
}

/* -------------------------------------------------------------- memory estimate */
/* bytes this machine can give: MemAvailable (else sysconf _SC_AVPHYS_PAGES), at most the
   physical memory and the cgroup limit */
static void MachineMemory(double *avail, double *phys)
{
  const double pg = (double)sysconf(_SC_PAGESIZE), np = (double)sysconf(_SC_PHYS_PAGES), av = (double)sysconf(_SC_AVPHYS_PAGES);
  FILE        *fp;
  char         line[256];
  double       kb, lim, cur;

  *phys  = np > 0 && pg > 0 ? np * pg : INFINITY;
  *avail = av > 0 && pg > 0 ? av * pg : *phys;
  if ((fp = fopen("/proc/meminfo", "r"))) {
    while (fgets(line, sizeof(line), fp))
      if (sscanf(line, "MemAvailable: %lf kB", &kb) == 1) *avail = kb * 1024;
    fclose(fp);
  }
  if ((fp = fopen("/sys/fs/cgroup/memory.max", "r"))) { /* cgroup v2 limit ("max": none) */
    if (fscanf(fp, "%lf", &lim) == 1) {
      FILE *fc = fopen("/sys/fs/cgroup/memory.current", "r");
      cur      = 0;
      if (fc) {
        if (fscanf(fc, "%lf", &cur) != 1) cur = 0;
        fclose(fc);
      }
      *avail = PetscMin(*avail, lim - cur);
    }
    fclose(fp);
  }
  *avail = PetscMin(*avail, *phys);
}

/* the estimate of this rank (its largest replica + the result records), summed over the ranks
   of this node, against the node's memory */
static PetscErrorCode CheckMemory(Run *r)
{
  double   sim = 0, records, mine, node_total, avail, phys, per_particle = 0, Nmax = 0;
  MPI_Comm node;
  int      nranks;
  char     a[32], b[32], c[32], d[32];

  PetscFunctionBegin;
  for (PetscInt t = r->rank; t < r->ntasks; t += r->size) {
    const Point *pt = &r->pts[t / r->o.R];
    double       m;
    PetscCall(ImmixDSMCMemory(&pt->mix, &pt->par, &m));
    if (m > sim) sim = m, Nmax = (double)pt->par.N, per_particle = sizeof(double) * (pt->mix.d == 3 ? 4 : pt->mix.d);
  }
  /* res (all tasks), the per-point copy for the statistics, the per-task counters */
  records = sizeof(double) * ((double)r->ntasks + r->o.R) * r->rsize + (sizeof(TaskInfo) + 3 * sizeof(double)) * r->ntasks;
  mine    = sim + records;
  PetscCallMPI(MPI_Comm_split_type(PETSC_COMM_WORLD, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &node));
  PetscCallMPI(MPI_Allreduce(&mine, &node_total, 1, MPI_DOUBLE, MPI_SUM, node));
  PetscCallMPI(MPI_Comm_size(node, &nranks));
  PetscCallMPI(MPI_Comm_free(&node));
  MachineMemory(&avail, &phys);
  FormatBytes(node_total, a, sizeof(a));
  FormatBytes(records, b, sizeof(b));
  FormatBytes(avail, c, sizeof(c));
  FormatBytes(phys, d, sizeof(d));
  PetscCheck(node_total <= avail, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "dsmc: the run needs about %s of memory (%.0f bytes per particle x N = %.4g, + %s of result records, %d rank%s on this node), more than the %s available (%s physical); lower -N or -dsmc_N1", a, per_particle, Nmax, b, nranks, nranks > 1 ? "s" : "", c, d);
  PetscFunctionReturn(0);
}

/* the check of immix dsmc for the other DSMC commands (dsmc-spatial, dsmc-usf): bytes on this
   rank, summed over the ranks of this node, against the node's memory; detail says what
   the estimate is made of, lower which options reduce it; a run of more than about 30 s
   (collisions at 1e7/s per rank) is announced in one line with both estimates */
PetscErrorCode ImmixAppCheckResources(const char command[], double bytes, const char detail[], const char lower[], double collisions)
{
  double      node_total, avail, phys, secs;
  MPI_Comm    node;
  int         nranks;
  PetscMPIInt size;
  char        a[32], c[32], d[32], e[32];

  PetscFunctionBegin;
  PetscCallMPI(MPI_Comm_split_type(PETSC_COMM_WORLD, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &node));
  PetscCallMPI(MPI_Allreduce(&bytes, &node_total, 1, MPI_DOUBLE, MPI_SUM, node));
  PetscCallMPI(MPI_Comm_size(node, &nranks));
  PetscCallMPI(MPI_Comm_free(&node));
  MachineMemory(&avail, &phys);
  FormatBytes(node_total, a, sizeof(a));
  FormatBytes(avail, c, sizeof(c));
  FormatBytes(phys, d, sizeof(d));
  PetscCheck(node_total <= avail, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "%s: the run needs about %s of memory (%s, %d rank%s on this node), more than the %s available (%s physical); lower %s", command, a, detail, nranks, nranks > 1 ? "s" : "", c, d, lower);
  /* a long run says so before it starts: the time at about 1e7 collisions per second and rank */
  PetscCallMPI(MPI_Comm_size(PETSC_COMM_WORLD, &size));
  secs = collisions / (1e7 * size);
  FormatSeconds(secs, e, sizeof(e));
  if (secs > 30) PetscCall(PetscFPrintf(PETSC_COMM_WORLD, stderr, "immix %s: estimate: about %s of memory (%s), about %.3g collisions (and cell visits), roughly %s at 1e7 per second and rank; lower %s for a shorter run\n", command, a, detail, collisions, e, lower));
  PetscFunctionReturn(0);
}

/* -------------------------------------------------------------- checkpoint files */
static PetscErrorCode CheckpointName(const Run *r, const char base[], PetscMPIInt rank, char name[], size_t len)
{
  PetscFunctionBegin;
  PetscCall(ImmixCheckpointName(base, r->size, rank, name, len));
  PetscFunctionReturn(0);
}

/* the checkpoint lock on FILE.lock (src/dsmc/checkpoint.c), held until RunDestroy */
static PetscErrorCode LockAcquire(Run *r)
{
  char name[PETSC_MAX_PATH_LEN];

  PetscFunctionBegin;
  if (!r->o.ckpt[0]) PetscFunctionReturn(0);
  PetscCall(CheckpointName(r, r->o.ckpt, r->rank, name, sizeof(name)));
  PetscCall(ImmixCheckpointLockAcquire(name, &r->lock));
  PetscFunctionReturn(0);
}

static void LockRelease(Run *r)
{
  ImmixCheckpointLockRelease(&r->lock);
}

/* the per-task fields, the same list for save and load */
static PetscErrorCode TaskIO(ImmixDSMCStream *st, PetscBool save, int64_t *status, TaskInfo *ti)
{
  void        *item[3] = {status, &ti->coll, &ti->seconds};
  const size_t size[3] = {sizeof(*status), sizeof(ti->coll), sizeof(ti->seconds)};

  PetscFunctionBegin;
  for (int k = 0; k < 3; k++) {
    if (save) PetscCall(ImmixDSMCStreamWrite(st, item[k], size[k]));
    else PetscCall(ImmixDSMCStreamRead(st, item[k], size[k]));
  }
  PetscFunctionReturn(0);
}

static PetscErrorCode WriteBody(const Run *r, ImmixDSMCStream *st, PetscInt cur, ImmixDSMC sim)
{
  int64_t hdr[5] = {r->size, r->rank, r->ntasks, r->rsize, 0};

  PetscFunctionBegin;
  PetscCall(ImmixCheckpointFieldsSignature(NOPT, opt_fields, &hdr[4]));
  PetscCall(ImmixDSMCStreamWrite(st, hdr, sizeof(hdr)));
  PetscCall(ImmixCheckpointFieldsWrite(NOPT, opt_fields, &r->o, st));
  for (PetscInt t = r->rank; t < r->ntasks; t += r->size) {
    int64_t status = r->info[t].status;
    PetscCall(TaskIO(st, PETSC_TRUE, &status, &r->info[t]));
    if (status == 2) PetscCall(ImmixDSMCStreamWrite(st, r->res + (size_t)t * r->rsize, sizeof(double) * (size_t)r->rsize));
    if (status == 1) {
      PetscCheck(t == cur && sim, PETSC_COMM_SELF, PETSC_ERR_PLIB, "dsmc: inconsistent task state");
      PetscCall(ImmixDSMCSave(sim, st));
    }
  }
  PetscFunctionReturn(0);
}

typedef struct {
  const Run *r;
  PetscInt   cur;
  ImmixDSMC  sim;
} BodyCtx;

static PetscErrorCode BodyOf(void *ctx, ImmixDSMCStream *st)
{
  BodyCtx *b = (BodyCtx *)ctx;

  PetscFunctionBegin;
  PetscCall(WriteBody(b->r, st, b->cur, b->sim));
  PetscFunctionReturn(0);
}

/* the file of this rank: written to a new FILE.tmpXXXXXX in the same folder, fsync'd, renamed */
static PetscErrorCode WriteCheckpoint(const Run *r, PetscInt cur, ImmixDSMC sim)
{
  char    name[PETSC_MAX_PATH_LEN];
  BodyCtx b = {r, cur, sim};

  PetscFunctionBegin;
  PetscCall(CheckpointName(r, r->o.ckpt, r->rank, name, sizeof(name)));
  PetscCall(ImmixCheckpointWrite(&ckpt_format, name, BodyOf, &b));
  PetscFunctionReturn(0);
}

/* FILE cannot be opened: say what the checkpoints that are there need */
static PetscErrorCode MissingFile(const Run *r, const char name[], int err)
{
  char other[PETSC_MAX_PATH_LEN + 16];
  int  n;

  PetscFunctionBegin;
  PetscCall(PetscSNPrintf(other, sizeof(other), "%s.0", r->o.restart));
  n = ImmixCheckpointProbeRanks(&ckpt_format, other);
  if (n < 0 && r->size > 1) n = ImmixCheckpointProbeRanks(&ckpt_format, r->o.restart) == 1 ? 1 : -1;
  if (n >= 1 && n != r->size) {
    if (n == 1) SETERRQ(PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "option -restart: %s was written by 1 rank: restart without mpiexec (or with mpiexec -n 1)", r->o.restart);
    SETERRQ(PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "option -restart: %s was written by %d ranks (%s.0 ... %s.%d): restart with mpiexec -n %d", r->o.restart, n, r->o.restart, r->o.restart, n - 1, n);
  }
  SETERRQ(PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "option -restart: cannot open %s: %s", name, strerror(err));
}

/* the payload (after its verification, ImmixCheckpointRead): header, options, tasks */
static PetscErrorCode ParseFile(void *ctx, ImmixDSMCStream *st)
{
  Run            *r = (Run *)ctx;
  const char     *name = st->name;
  int64_t         hdr[5], sig;
  PetscInt        nrun = 0;

  PetscFunctionBegin;
  PetscCall(ImmixDSMCStreamRead(st, hdr, sizeof(hdr)));
  if (hdr[0] != r->size) {
    if (hdr[0] == 1) SETERRQ(PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "option -restart: %s was written by 1 rank: restart without mpiexec (or with mpiexec -n 1)", name);
    SETERRQ(PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "option -restart: %s was written by %d ranks: restart with mpiexec -n %d", name, (int)hdr[0], (int)hdr[0]);
  }
  PetscCheck(hdr[1] == r->rank, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "option -restart: %s was written by rank %d, not %d (renamed files?)", name, (int)hdr[1], (int)r->rank);
  PetscCall(ImmixCheckpointFieldsSignature(NOPT, opt_fields, &sig));
  PetscCheck(hdr[4] == sig, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "option -restart: %s was written by another version of immix (other stored options)", name);
  PetscCall(ImmixCheckpointFieldsCompare(&ckpt_format, NOPT, opt_fields, &r->o, st));
  PetscCheck(hdr[2] == r->ntasks && hdr[3] == r->rsize, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "option -restart: %s holds %d tasks of %d doubles, this run has %d of %d", name, (int)hdr[2], (int)hdr[3], (int)r->ntasks, (int)r->rsize);
  for (PetscInt t = r->rank; t < r->ntasks; t += r->size) {
    int64_t status;
    PetscCall(TaskIO(st, PETSC_FALSE, &status, &r->info[t]));
    PetscCheck(status >= 0 && status <= 2 && (status != 1 || nrun == 0), PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "option -restart: %s is inconsistent (task %d has status %d)", name, (int)t, (int)status);
    r->info[t].status = (PetscInt)status;
    if (status == 2) PetscCall(ImmixDSMCStreamRead(st, r->res + (size_t)t * r->rsize, sizeof(double) * (size_t)r->rsize));
    if (status == 1) {
      const Point *pt = &r->pts[t / r->o.R];
      PetscCall(ImmixDSMCLoad(&pt->mix, &pt->par, t, st, &r->sim));
      r->cur = t;
      nrun++;
    }
  }
  PetscFunctionReturn(0);
}

static PetscErrorCode ReadCheckpoint(Run *r)
{
  char           name[PETSC_MAX_PATH_LEN];
  FILE          *fp;
  PetscErrorCode ierr;

  PetscFunctionBegin;
  if (!r->o.restart[0]) PetscFunctionReturn(0);
  PetscCall(CheckpointName(r, r->o.restart, r->rank, name, sizeof(name)));
  fp = fopen(name, "rb");
  if (!fp) PetscCall(MissingFile(r, name, errno));
  ierr = ImmixCheckpointRead(&ckpt_format, fp, name, ParseFile, r);
  fclose(fp);
  PetscCall(ierr);
  PetscFunctionReturn(0);
}

/* the first checkpoint, before any work: a checkpoint that cannot be written fails now, on
   every rank, not after hours (skipped when it would rewrite the file just read) */
static PetscErrorCode FirstCheckpoint(Run *r)
{
  PetscFunctionBegin;
  if (!r->o.ckpt[0] || (r->o.restart[0] && !strcmp(r->o.restart, r->o.ckpt))) PetscFunctionReturn(0);
  PetscCall(WriteCheckpoint(r, r->cur, r->sim));
  PetscFunctionReturn(0);
}

/* a checkpoint during the run: on one rank of several a failure cannot be agreed on without
   waiting for the others, so that rank prints its one-line error and aborts the job */
static PetscErrorCode RunCheckpoint(Run *r, PetscInt cur)
{
  PetscErrorCode ierr;

  PetscFunctionBegin;
  if (!r->o.ckpt[0]) PetscFunctionReturn(0);
  ierr = WriteCheckpoint(r, cur, cur >= 0 ? r->sim : NULL);
  if (ierr && r->size > 1) {
    LockRelease(r);
    MPI_Abort(PETSC_COMM_WORLD, 1);
  }
  PetscCall(ierr);
  PetscFunctionReturn(0);
}

/* -------------------------------------------------------------- the run */
/* the state of the task loop of this rank: timers of checkpoints and progress lines */
typedef struct {
  double    t_last_ckpt, t_last_prog, rate_est;
  PetscReal interrupt_tau; /* testing: 0 once it acted */
  PetscBool progress;
} Loop;

/* the replica being run and its counters since the last bookkeeping */
typedef struct {
  PetscInt     t;
  const Point *pt;
  double       h, t0;
  uint64_t     n0, nlast_ckpt;
  PetscBool    done;
} Task;

/* collisions and seconds since the last bookkeeping go to the task's record */
static void TaskAccount(Run *r, Task *k, uint64_t n, double now)
{
  r->info[k->t].coll += (double)(n - k->n0);
  r->info[k->t].seconds += now - k->t0;
  k->n0 = n;
  k->t0 = now;
}

/* a progress line on rank 0 (on by -dsmc_progress, or when the run is estimated to take more than 30 s) */
static PetscErrorCode Progress(Run *r, Loop *L, const Task *k, uint64_t n, double now)
{
  const Options *o = &r->o;
  const PetscInt R = o->R, t = k->t;
  const Point   *pt = k->pt;
  const double   h  = k->h;

  PetscFunctionBegin;
  if (!o->progress_set && !L->progress && now - r->t_start > 2) {
    double rate = (r->work_done + (double)(n - k->n0)) / (now - r->t_start);
    if (rate > 0 && (r->work_total - r->work_done) / rate > 30) L->progress = PETSC_TRUE;
  }
  if (L->progress && r->rank == 0 && now - L->t_last_prog >= o->progress_dt) {
    char   left[64];
    double rate = (double)(n - k->n0) / (now - k->t0);
    double wd   = r->work_done + (double)n;
    if (rate > 0) L->rate_est = rate;
    FormatSeconds((r->work_total - wd) / L->rate_est, left, sizeof(left));
    PetscCall(PetscFPrintf(PETSC_COMM_SELF, stderr, "immix dsmc: rank 0: replica %" PetscInt_FMT "/%" PetscInt_FMT " of point %" PetscInt_FMT "/%" PetscInt_FMT ", %s tau %.0f of %.0f, %.1f%% of this rank's work, %.3g collisions/s, about %s left\n", t % R + 1, R, t / R + 1, r->npts, n * h < pt->par.tau_equil ? "equilibration" : "sampling", n * h < pt->par.tau_equil ? (double)n * h : (double)n * h - pt->par.tau_equil, n * h < pt->par.tau_equil ? (double)pt->par.tau_equil : (double)pt->par.tau_sample, 100.0 * wd / r->work_total, rate, left));
    L->t_last_prog = now;
  }
  PetscFunctionReturn(0);
}

/* one chunk of collisions of the task, then the testing interruption, progress, a signal
   (last checkpoint, stop) and the checkpoint interval */
static PetscErrorCode TaskChunk(Run *r, Loop *L, Task *k)
{
  const Options *o     = &r->o;
  uint64_t       n, chunk = (uint64_t)1 << 20;
  double         now;
  const double   h = k->h;

  PetscFunctionBegin;
  if (L->interrupt_tau > 0) {
    uint64_t nint = (uint64_t)(L->interrupt_tau / h);
    PetscCall(ImmixDSMCGetProgress(r->sim, &n, NULL, NULL));
    if (n < nint) chunk = PetscMin(chunk, nint - n);
  }
  PetscCall(ImmixDSMCRun(r->sim, chunk, &k->done));
  PetscCall(ImmixDSMCGetProgress(r->sim, &n, NULL, NULL));
  now = MPI_Wtime();
  if (L->interrupt_tau > 0 && n >= (uint64_t)(L->interrupt_tau / h) && !k->done) {
    *ImmixCheckpointSignalFlag() = SIGINT;
    L->interrupt_tau             = 0;
  }
  PetscCall(Progress(r, L, k, n, now));
  if (*ImmixCheckpointSignalFlag()) {
    TaskAccount(r, k, n, now);
    PetscCall(RunCheckpoint(r, k->t));
    PetscCall(PetscFPrintf(PETSC_COMM_SELF, stderr, "immix dsmc: rank %d: %s received at tau %.6g of replica %" PetscInt_FMT " of point %" PetscInt_FMT "%s%s; writing the statistics so far\n", (int)r->rank, ImmixCheckpointSignalName(*ImmixCheckpointSignalFlag()), (double)n * h, k->t % o->R + 1, k->t / o->R + 1, o->ckpt[0] ? ", checkpoint written to " : " (no -checkpoint given)", o->ckpt[0] ? o->ckpt : ""));
    r->interrupted = PETSC_TRUE;
    PetscFunctionReturn(0);
  }
  if (o->ckpt[0] && !k->done && (now - L->t_last_ckpt >= o->ckpt_interval || (o->ckpt_tau > 0 && (double)(n - k->nlast_ckpt) * h >= o->ckpt_tau))) {
    TaskAccount(r, k, n, now);
    PetscCall(RunCheckpoint(r, k->t));
    L->t_last_ckpt = now;
    k->nlast_ckpt  = n;
  }
  PetscFunctionReturn(0);
}

/* task t: resumed (from the checkpoint) or created, run to its end or an interruption; its
   record (complete, or partial when interrupted) */
static PetscErrorCode RunTask(Run *r, Loop *L, PetscInt t)
{
  Task k = {t, &r->pts[t / r->o.R], 0, 0, 0, 0, PETSC_FALSE};

  PetscFunctionBegin;
  k.h = 2.0 / k.pt->par.N;
  if (!(r->info[t].status == 1 && r->cur == t && r->sim)) {
    PetscCall(ImmixDSMCCreate(&k.pt->mix, &k.pt->par, t, &r->sim));
    r->info[t].status = 1;
    r->info[t].coll = r->info[t].seconds = 0;
    r->cur                               = t;
  }
  PetscCall(ImmixDSMCGetProgress(r->sim, &k.n0, NULL, NULL));
  k.nlast_ckpt = k.n0;
  k.t0         = MPI_Wtime();
  while (!k.done && !r->interrupted) PetscCall(TaskChunk(r, L, &k));
  PetscCall(ImmixDSMCGetResult(r->sim, r->res + (size_t)t * r->rsize));
  if (k.done) {
    uint64_t n;
    PetscCall(ImmixDSMCGetProgress(r->sim, &n, NULL, NULL));
    r->info[t].coll += (double)(n - k.n0);
    r->info[t].seconds += MPI_Wtime() - k.t0;
    r->info[t].status = 2;
    r->work_done += (double)n;
    PetscCall(ImmixDSMCDestroy(&r->sim));
    r->cur = -1;
    PetscCall(RunCheckpoint(r, -1));
  }
  PetscFunctionReturn(0);
}

/* the tasks of this rank (t = rank, rank + size, ..., include/immix/dsmc_ensemble.h) */
static PetscErrorCode RunTasks(Run *r)
{
  Loop L = {r->t_start, r->t_start, 3e7, r->o.interrupt_tau, r->o.progress};

  PetscFunctionBegin;
  for (PetscInt t = r->rank; t < r->ntasks && !r->interrupted; t += r->size) {
    const Point *pt = &r->pts[t / r->o.R];
    if (r->info[t].status == 2) {
      r->work_done += (pt->par.tau_equil + pt->par.tau_sample) * pt->par.N / 2;
      continue;
    }
    PetscCall(RunTask(r, &L, t));
  }
  PetscCall(ImmixDSMCDestroy(&r->sim));
  r->cur = -1;
  PetscFunctionReturn(0);
}

/* every slot has one owner: the sums are exact (ImmixDSMCEnsembleReduce) */
static PetscErrorCode Reduce(Run *r)
{
  const PetscInt n = r->ntasks;

  PetscFunctionBegin;
  PetscCall(PetscCalloc3(n, &r->coll, n, &r->secs, n, &r->status));
  for (PetscInt t = r->rank; t < n; t += r->size) {
    r->coll[t]   = r->info[t].coll;
    r->secs[t]   = r->info[t].seconds;
    r->status[t] = r->info[t].status;
  }
  PetscCall(ImmixDSMCEnsembleReduce(PETSC_COMM_WORLD, n, r->rsize, r->res, r->coll, r->secs, r->status, r->interrupted, &r->global_interrupted));
  PetscFunctionReturn(0);
}

/* -------------------------------------------------------------- the table */
static PetscErrorCode TableHeader(Run *r, ImmixTable tab)
{
  const Options         *o     = &r->o;
  const ImmixMixture    *basep = &o->base;
  const ImmixSweep       sweep = o->sweep;
  const ImmixDSMCParams  par   = o->par;
  const PetscInt         R = o->R, seed = o->seed, global_interrupted = r->global_interrupted;
  const PetscMPIInt      size = r->size;
  char                   sweepc[256];

  PetscFunctionBegin;
  PetscCall(ImmixAppTableHeader(tab, "dsmc", basep));
  PetscCall(ImmixSweepComment(&sweep, sweepc, sizeof(sweepc)));
  PetscCall(ImmixTableAddComment(tab, "%s", sweepc));
  PetscCall(ImmixTableAddComment(tab, "DSMC: N = %" PetscInt_FMT " particles (column N when -dsmc_N1 fixes the impurity count), %" PetscInt_FMT " replicas per point on %d MPI ranks, generator gsl_rng_%s, base seed %" PetscInt_FMT " (replica seeds: splitmix64 hash of (seed, task))", par.N, R, (int)size, par.rng, seed));
  PetscCall(ImmixTableAddComment(tab, "error bars (*_err): %s", R >= 2 ? "standard error of the mean over the independent replicas (sd/sqrt(R)); each replica contributes its time average" : "batch means over the sampling blocks of the single replica (sd/sqrt(B)); blocks may be correlated: use -replicas >= 2 for reliable errors"));
  PetscCall(ImmixTableAddComment(tab, "two estimators (docs/dsmc.md, Two estimators): E1_E, lambda, gamma, T1: time averages of each replica in its own rescaled frame (the typical finite-N1 system; converge to the Boltzmann values only as N1 -> inf in the ordered phase); E1_E_ens, lambda_ens: windowed ensemble estimators, every window [t-s, t] weighted by its unscaled energy gain w = E(t)/E(t-s) exp(-lambda_theory s): E1_E_ens = sum w E1/E(t)/sum w, lambda_ens = lambda_theory + ln(<w_2s>/<w_s>)/s; they estimate the ensemble-mean energies, which obey eqs. 3.4-3.7 at any N1, up to a bias exp(-s |lambda1^(0)-lambda2^(0)|)"));
  PetscCall(ImmixTableAddComment(tab, "x1 is the simulated round(x1 N)/N; theory columns: *_theory = finite-x1 exact HCS (ImmixHCSCompute) at that x1, *_tracer = tracer-limit closed forms (eqs. 3.22, 3.23, 3.26)"));
  PetscCall(ImmixTableAddComment(tab, "D_D0: MSD slope s in units l = v0/nu, D/D0 = 2 s/d^2; D_D0_vacf = (4/d^2) int <c(0).c(s)> ds (docs/dsmc.md); D_D0_self_theory: exact finite-x1 self-diffusion of the impurities"));
  PetscCall(ImmixTableAddComment(tab, "D_D0_CE_theory: Chapman-Enskog (mutual) diffusion coefficient D/D0 of eq. b1 at the simulated x1 (mass system T.3, docs/transport.md; inf where it diverges or sits on a pole); D_D0_CE_tracer: the same in the tracer limit, eq. 4.4 (disordered) / 4.13 (ordered); neither is what the MSD measures; D_D0_self_theory: exact self-diffusion of a tagged impurity at this x1 (docs/dsmc.md), what the mean-square displacement measures; D_D0_eq52: eq. 5.2 with the simulated gamma (lambda_1^(0) in the ordered, lambda_2^(0) in the disordered phase)"));
  PetscCall(ImmixTableAddComment(tab, "flags: ok; L4grow = xi > 0 at this x1: Lambda4 has no steady value, the numbers are the average over the run, not a result; T1drift / L4drift = T1/T (Lambda4^(1)) in the second half of the sampling differs from the first half (two-sided Student-t p < 0.0027 over the replicas, i.e. 3 sigma): not relaxed; slowL4 = xi < 0 but tau_sample < 20/|xi|: the impurity energy distribution is heavy tailed, sample means of T1, E1/E, D converge slowly and their error bars are underestimated; shortEq = tau_equil < (5 + ln(max(1, E1_E_theory/x1)))/|lambda1^(0)-lambda2^(0)| (impurity energy not relaxed from the equal-temperature start); shortD = tau_sample < 10 lag_max (D unreliable); fewEns = ens_eff < 0.05: few windows carry the weight of the ensemble estimators (their error bars are unreliable; use a shorter -dsmc_ens_window or more impurities); shortWin = ens_window < 5/|lambda1^(0)-lambda2^(0)|: the ensemble estimators keep a relative bias up to exp(-s |lambda1^(0)-lambda2^(0)|); noD = no displacement sampled; partial = interrupted, fewer replicas or shorter sampling"));
  if (global_interrupted) PetscCall(ImmixTableAddComment(tab, "INTERRUPTED: statistics of the replicas gathered so far (partial replicas included); continue with -restart"));
  PetscCall(ImmixTableAddColumn(tab, "mu", "m1/m2"));
  PetscCall(ImmixTableAddColumn(tab, "x1", "simulated N1/N"));
  PetscCall(ImmixTableAddColumn(tab, "N", "particles"));
  PetscCall(ImmixTableAddColumn(tab, "N1", "impurities"));
  PetscCall(ImmixTableAddColumn(tab, "replicas", "replicas with data"));
  PetscCall(ImmixTableAddColumn(tab, "phase", "tracer-limit phase (eq. 3.21)"));
  PetscCall(ImmixTableAddColumn(tab, "gamma", "T1/T2"));
  PetscCall(ImmixTableAddColumn(tab, "gamma_err", ""));
  PetscCall(ImmixTableAddColumn(tab, "gamma_theory", "finite x1, eq. 3.4"));
  PetscCall(ImmixTableAddColumn(tab, "gamma_tracer", "eq. 3.22 (inf: ordered)"));
  PetscCall(ImmixTableAddColumn(tab, "E1_E", "energy ratio p1*, time average per replica (scaled frame)"));
  PetscCall(ImmixTableAddColumn(tab, "E1_E_err", ""));
  PetscCall(ImmixTableAddColumn(tab, "E1_E_theory", "finite x1, eq. 3.4"));
  PetscCall(ImmixTableAddColumn(tab, "E1_E_tracer", "eq. 3.23 (0: disordered)"));
  PetscCall(ImmixTableAddColumn(tab, "E1_E_ens", "p1*, windowed ensemble estimator (converges to eq. 3.4)"));
  PetscCall(ImmixTableAddColumn(tab, "E1_E_ens_err", ""));
  PetscCall(ImmixTableAddColumn(tab, "Lambda4_1", "x1 <V^4>_1/v0^4"));
  PetscCall(ImmixTableAddColumn(tab, "Lambda4_1_err", ""));
  PetscCall(ImmixTableAddColumn(tab, "Lambda4_1_theory", "finite x1, eq. 3.19 (- if xi > 0)"));
  PetscCall(ImmixTableAddColumn(tab, "Lambda4_2", "x2 <V^4>_2/v0^4"));
  PetscCall(ImmixTableAddColumn(tab, "Lambda4_2_err", ""));
  PetscCall(ImmixTableAddColumn(tab, "Lambda4_2_theory", "finite x1, eq. 3.19 (- if xi > 0)"));
  PetscCall(ImmixTableAddColumn(tab, "Lambda4_2_tracer", "eq. 3.26 (disordered)"));
  PetscCall(ImmixTableAddColumn(tab, "xi", "finite x1, eq. 3.20"));
  PetscCall(ImmixTableAddColumn(tab, "lambda", "d ln T/d tau, time average per replica"));
  PetscCall(ImmixTableAddColumn(tab, "lambda_err", ""));
  PetscCall(ImmixTableAddColumn(tab, "lambda_theory", "finite x1, eq. 3.7"));
  PetscCall(ImmixTableAddColumn(tab, "lambda_ens", "d ln <E>/d tau, windowed ensemble estimator"));
  PetscCall(ImmixTableAddColumn(tab, "lambda_ens_err", ""));
  PetscCall(ImmixTableAddColumn(tab, "ens_eff", "fraction of windows carrying the weight, (sum w)^2/(n sum w^2)"));
  PetscCall(ImmixTableAddColumn(tab, "ens_window", "window s, tau"));
  PetscCall(ImmixTableAddColumn(tab, "D_D0", "MSD"));
  PetscCall(ImmixTableAddColumn(tab, "D_D0_err", ""));
  PetscCall(ImmixTableAddColumn(tab, "D_D0_vacf", "Green-Kubo"));
  PetscCall(ImmixTableAddColumn(tab, "D_D0_vacf_err", ""));
  PetscCall(ImmixTableAddColumn(tab, "D_D0_self_theory", "finite x1 self-diffusion"));
  PetscCall(ImmixTableAddColumn(tab, "D_D0_CE_theory", "finite-x1 Chapman-Enskog (mutual) D/D0, system T.3 (inf: diverges)"));
  PetscCall(ImmixTableAddColumn(tab, "D_D0_CE_tracer", "tracer-limit Chapman-Enskog D/D0, eqs. 4.4, 4.13 (inf at mu_pm)"));
  PetscCall(ImmixTableAddColumn(tab, "D_D0_eq52", "eq. 5.2 with simulated gamma"));
  PetscCall(ImmixTableAddColumn(tab, "D_D0_eq52_err", ""));
  PetscCall(ImmixTableAddColumn(tab, "tau_equil", "tau"));
  PetscCall(ImmixTableAddColumn(tab, "tau_sample", "tau per replica"));
  PetscCall(ImmixTableAddColumn(tab, "lag_max", "tau"));
  PetscCall(ImmixTableAddColumn(tab, "collisions_per_second", "per core"));
  PetscCall(ImmixTableAddColumn(tab, "flags", ""));
  PetscFunctionReturn(0);
}

/* the theory and run-length columns of point p */
static PetscErrorCode TheoryValues(ImmixTable tab, const Point *pt)
{
  PetscFunctionBegin;
  PetscCall(ImmixTableSetReal(tab, "mu", pt->mix.mu));
  PetscCall(ImmixTableSetReal(tab, "x1", pt->mix.x1));
  PetscCall(ImmixTableSetInt(tab, "N", pt->par.N));
  PetscCall(ImmixTableSetInt(tab, "N1", ImmixDSMCImpurities(&pt->mix, pt->par.N)));
  PetscCall(ImmixTableSetString(tab, "phase", pt->th.ht.ordered ? "ordered" : "disordered"));
  PetscCall(ImmixTableSetReal(tab, "gamma_theory", pt->th.hf.gamma));
  PetscCall(ImmixTableSetReal(tab, "gamma_tracer", pt->th.ht.ordered ? (PetscReal)INFINITY : pt->th.ht.gamma));
  PetscCall(ImmixTableSetReal(tab, "E1_E_theory", pt->th.hf.E1_E));
  PetscCall(ImmixTableSetReal(tab, "E1_E_tracer", pt->th.ht.ordered ? pt->th.ht.E1_E : 0.0));
  if (pt->th.hf.fourth_exists) {
    PetscCall(ImmixTableSetReal(tab, "Lambda4_1_theory", pt->th.hf.Lambda4[0]));
    PetscCall(ImmixTableSetReal(tab, "Lambda4_2_theory", pt->th.hf.Lambda4[1]));
  }
  if (!pt->th.ht.ordered && pt->th.ht.fourth_exists) PetscCall(ImmixTableSetReal(tab, "Lambda4_2_tracer", pt->th.ht.Lambda4[1]));
  PetscCall(ImmixTableSetReal(tab, "xi", pt->th.hf.xi));
  PetscCall(ImmixTableSetReal(tab, "lambda_theory", pt->th.hf.lambda));
  PetscCall(ImmixTableSetReal(tab, "D_D0_self_theory", pt->th.Dself));
  PetscCall(ImmixTableSetReal(tab, "D_D0_CE_theory", pt->th.D_CE));
  PetscCall(ImmixTableSetReal(tab, "D_D0_CE_tracer", pt->th.D_CE_tracer));
  PetscCall(ImmixTableSetReal(tab, "tau_equil", pt->par.tau_equil));
  PetscCall(ImmixTableSetReal(tab, "tau_sample", pt->par.tau_sample));
  PetscCall(ImmixTableSetReal(tab, "lag_max", pt->par.lag_max));
  PetscFunctionReturn(0);
}

/* the measured columns of point p and their flags; fitD: D_D0 and its error for the scaling fit */
static PetscErrorCode StatValues(ImmixTable tab, const Point *pt, const ImmixDSMCStats *st, PetscInt ntrack, double fitD[2], char flags[], size_t len)
{
  const PetscReal f52 = ImmixDSMCEq52Factor(&pt->mix, &pt->th.ht); /* eq. 5.2 */

  PetscFunctionBegin;
  PetscCall(ImmixTableSetReal(tab, "gamma", st->gamma));
  PetscCall(ImmixTableSetReal(tab, "gamma_err", st->gamma_err));
  PetscCall(ImmixTableSetReal(tab, "E1_E", st->E1_E));
  PetscCall(ImmixTableSetReal(tab, "E1_E_err", st->E1_E_err));
  PetscCall(ImmixTableSetReal(tab, "Lambda4_1", st->Lambda4[0]));
  PetscCall(ImmixTableSetReal(tab, "Lambda4_1_err", st->Lambda4_err[0]));
  PetscCall(ImmixTableSetReal(tab, "Lambda4_2", st->Lambda4[1]));
  PetscCall(ImmixTableSetReal(tab, "Lambda4_2_err", st->Lambda4_err[1]));
  PetscCall(ImmixTableSetReal(tab, "lambda", st->lambda));
  PetscCall(ImmixTableSetReal(tab, "lambda_err", st->lambda_err));
  if (st->have_ens) {
    PetscCall(ImmixTableSetReal(tab, "E1_E_ens", st->E1_E_ens));
    PetscCall(ImmixTableSetReal(tab, "E1_E_ens_err", st->E1_E_ens_err));
    PetscCall(ImmixTableSetReal(tab, "lambda_ens", st->lambda_ens));
    PetscCall(ImmixTableSetReal(tab, "lambda_ens_err", st->lambda_ens_err));
    PetscCall(ImmixTableSetReal(tab, "ens_eff", st->ens_eff));
    if (st->ens_eff < 0.05) PetscCall(PetscStrlcat(flags, "fewEns,", len));
  }
  PetscCall(ImmixTableSetReal(tab, "ens_window", st->ens_window));
  if (st->ens_window < 4.99 * pt->th.t_relax) PetscCall(PetscStrlcat(flags, "shortWin,", len));
  if (st->have_D) {
    fitD[0] = st->D_msd;
    fitD[1] = st->D_msd_err;
    PetscCall(ImmixTableSetReal(tab, "D_D0", st->D_msd));
    PetscCall(ImmixTableSetReal(tab, "D_D0_err", st->D_msd_err));
    PetscCall(ImmixTableSetReal(tab, "D_D0_vacf", st->D_vacf));
    PetscCall(ImmixTableSetReal(tab, "D_D0_vacf_err", st->D_vacf_err));
  }
  PetscCall(ImmixTableSetReal(tab, "D_D0_eq52", f52 * st->gamma));
  PetscCall(ImmixTableSetReal(tab, "D_D0_eq52_err", f52 * st->gamma_err));
  if (!pt->th.hf.fourth_exists) PetscCall(PetscStrlcat(flags, "L4grow,", len));
  if (st->drift_p < 0.0027) PetscCall(PetscStrlcat(flags, "T1drift,", len));
  if (st->drift_L4_p < 0.0027) PetscCall(PetscStrlcat(flags, "L4drift,", len));
  if (!st->have_D && ntrack > 0) PetscCall(PetscStrlcat(flags, "noD,", len));
  PetscFunctionReturn(0);
}

/* the flags of the run lengths and of a partial point; "ok" when none */
static PetscErrorCode RunFlags(const Point *pt, PetscInt ntrack, PetscBool partial, char flags[], size_t len)
{
  PetscFunctionBegin;
  if (pt->th.hf.fourth_exists && pt->th.hf.xi < 0 && pt->par.tau_sample < 20 / PetscAbsReal(pt->th.hf.xi)) PetscCall(PetscStrlcat(flags, "slowL4,", len));
  if (pt->par.tau_equil < pt->th.t_equil_need) PetscCall(PetscStrlcat(flags, "shortEq,", len));
  if (ntrack > 0 && pt->par.tau_sample < 10 * pt->par.lag_max) PetscCall(PetscStrlcat(flags, "shortD,", len));
  if (partial) PetscCall(PetscStrlcat(flags, "partial,", len));
  if (!flags[0]) PetscCall(PetscStrncpy(flags, "ok", len));
  else flags[strlen(flags) - 1] = 0;
  flags[len - 1] = 0;
  PetscFunctionReturn(0);
}

/* the row of point p: statistics of its replicas with data, theory, flags */
static PetscErrorCode TableRow(Run *r, ImmixTable tab, PetscInt p)
{
  const PetscInt R = r->o.R;
  const Point   *pt = &r->pts[p];
  ImmixDSMCStats st;
  PetscInt       nr, npart;
  double         c = 0, sec = 0;
  char           flags[96] = "";

  PetscFunctionBegin;
  for (PetscInt k = 0; k < R; k++) {
    c += r->coll[p * R + k];
    sec += r->secs[p * R + k];
  }
  PetscCall(ImmixDSMCEnsembleGather(&r->o.par, R, r->rsize, p, r->res, r->status, r->pres, &nr, &npart));
  PetscCall(ImmixTableBeginRow(tab));
  PetscCall(TheoryValues(tab, pt));
  PetscCall(ImmixTableSetInt(tab, "replicas", nr));
  if (sec > 0) PetscCall(ImmixTableSetReal(tab, "collisions_per_second", c / sec));
  if (nr > 0) PetscCall(ImmixDSMCStatistics(&pt->mix, &pt->par, nr, r->pres, &st));
  if (nr > 0 && st.nunits > 0) PetscCall(StatValues(tab, pt, &st, r->o.par.ntrack, &r->fitD[2 * p], flags, sizeof(flags)));
  PetscCall(RunFlags(pt, r->o.par.ntrack, (PetscBool)(npart > 0 || nr < R), flags, sizeof(flags)));
  PetscCall(ImmixTableSetString(tab, "flags", flags));
  PetscCall(ImmixTableEndRow(tab));
  PetscFunctionReturn(0);
}

/* scaling study (issue item 7): D ~ x1^(-a) fitted over a sweep of x1 (ImmixDSMCPowerLawFit) */
static PetscErrorCode TableFit(Run *r, ImmixTable tab)
{
  const double *fitD = r->fitD;
  double       *lx = r->lx, *ly = r->ly, *w = r->w, *ty = r->ty;
  PetscInt      n  = 0;

  PetscFunctionBegin;
  if (!(r->o.sweep.active && !strcmp(r->o.sweep.param, "x1") && r->npts >= 2)) PetscFunctionReturn(0);
  for (PetscInt p = 0; p < r->npts; p++) {
    if (!(fitD[2 * p] > 0 && fitD[2 * p + 1] > 0)) continue;
    lx[n] = r->pts[p].mix.x1; /* x1, D, its error and the theory's D of the fitted points */
    ly[n] = fitD[2 * p];
    w[n]  = fitD[2 * p + 1];
    ty[n] = r->pts[p].th.Dself;
    n++;
  }
  if (n >= 2) {
    double a, aerr, chi2dof, at, aterr, tss;
    PetscCall(ImmixDSMCPowerLawFit(n, lx, ly, w, &a, &aerr, &chi2dof));
    PetscCall(ImmixDSMCPowerLawFit(n, lx, ty, NULL, &at, &aterr, &tss));
    PetscCall(ImmixTableAddComment(tab, "scaling fit (gsl_fit_wlinear, weights 1/sigma_lnD^2, %" PetscInt_FMT " points): D_D0 ~ x1^(-a), a = %.4f +- %.4f (chi2/dof = %.3g); exact finite-x1 self-diffusion theory over the same x1: a = %.4f", n, a, aerr, chi2dof, at));
  } else PetscCall(ImmixTableAddComment(tab, "scaling fit: fewer than 2 points with D_D0 and its error"));
  PetscFunctionReturn(0);
}

static PetscErrorCode FillTable(Run *r, ImmixTable tab)
{
  PetscFunctionBegin;
  PetscCall(PetscCalloc1(2 * r->npts, &r->fitD));
  PetscCall(PetscMalloc1((size_t)r->o.R * r->rsize, &r->pres));
  PetscCall(PetscMalloc4(r->npts, &r->lx, r->npts, &r->ly, r->npts, &r->w, r->npts, &r->ty));
  PetscCall(TableHeader(r, tab));
  for (PetscInt p = 0; p < r->npts; p++) PetscCall(TableRow(r, tab, p));
  PetscCall(TableFit(r, tab));
  {
    double wall = MPI_Wtime() - r->t_start;
    PetscCall(ImmixTableAddComment(tab, "wall time of this run: %.3f s", wall));
  }

  PetscFunctionReturn(0);
}

static PetscErrorCode WriteTable(Run *r)
{
  ImmixTable     tab;
  PetscErrorCode ierr;

  PetscFunctionBegin;
  PetscCall(ImmixTableCreate(&tab));
  ierr = FillTable(r, tab);
  if (!ierr) ierr = ImmixTableWrite(tab, r->o.out);
  PetscCall(ImmixTableDestroy(&tab));
  PetscCall(ierr);
  PetscFunctionReturn(0);
}

/* -------------------------------------------------------------- the command */
static PetscErrorCode RunDestroy(Run *r)
{
  PetscFunctionBegin;
  ImmixCheckpointSignalsRestore(&r->sig);
  LockRelease(r);
  PetscCall(ImmixDSMCDestroy(&r->sim));
  PetscCall(PetscFree(r->pts));
  PetscCall(PetscFree(r->info));
  PetscCall(PetscFree(r->res));
  PetscCall(PetscFree3(r->coll, r->secs, r->status));
  PetscCall(PetscFree(r->fitD));
  PetscCall(PetscFree(r->pres));
  PetscCall(PetscFree4(r->lx, r->ly, r->w, r->ty));
  PetscFunctionReturn(0);
}

static PetscErrorCode AllocateRecords(Run *r)
{
  PetscFunctionBegin;
  PetscCall(PetscCalloc1((size_t)r->ntasks * r->rsize, &r->res));
  PetscCall(PetscCalloc1(r->ntasks, &r->info));
  PetscFunctionReturn(0);
}

static PetscErrorCode DSMCMain(Run *r)
{
  PetscFunctionBegin;
  PetscCallMPI(MPI_Comm_size(PETSC_COMM_WORLD, &r->size));
  PetscCallMPI(MPI_Comm_rank(PETSC_COMM_WORLD, &r->rank));
  PetscCall(ParseOptions(&r->o));
  if (r->o.help) PetscFunctionReturn(0);
  PetscCall(Collective(r, SetUpPoints));
  PetscCall(Collective(r, CheckMemory));
  PetscCall(Collective(r, AllocateRecords));
  PetscCall(Collective(r, LockAcquire));
  PetscCall(Collective(r, ReadCheckpoint));
  PetscCall(Collective(r, FirstCheckpoint));
  PetscCall(ImmixCheckpointSignalsInstall(&r->sig));
  r->t_start = MPI_Wtime();
  PetscCall(RunTasks(r));
  ImmixCheckpointSignalsRestore(&r->sig);
  PetscCall(Reduce(r));
  PetscCall(WriteTable(r));
  if (r->global_interrupted) SETERRQ(PETSC_COMM_WORLD, PETSC_ERR_USER_INPUT, "dsmc: interrupted; the statistics so far were written%s", r->o.ckpt[0] ? ", continue with -restart" : "");
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixCommandDSMC(void)
{
  Run           *r;
  PetscErrorCode ierr;

  PetscInt       s   = 2;
  PetscBool      set = PETSC_FALSE, plain;
  ImmixCollision coll;

  PetscFunctionBegin;
  PetscCall(PetscOptionsGetInt(NULL, NULL, "-species", &s, &set)); /* validated by the mixture */
  PetscCall(ImmixAppCollision("dsmc", IMMIX_COLLISION_CAP_DSMC, "a DSMC collision kernel", &coll, &plain));
  if ((set && s != 2) || !plain) { /* s species or another collision model: the s-species DSMC (cmd_species.c) */
    ierr = ImmixCommandDSMCSpecies(coll);
    PetscCall(ImmixCollisionDestroy(&coll));
    PetscCall(ierr);
    PetscFunctionReturn(0);
  }
  PetscCall(PetscNew(&r));
  r->lock.fd = -1;
  r->cur     = -1;
  ierr       = DSMCMain(r);
  PetscCall(RunDestroy(r)); /* signal handlers, lock, objects: on every path */
  PetscCall(PetscFree(r));
  PetscCall(ierr);
  PetscFunctionReturn(0);
}
