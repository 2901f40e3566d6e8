/*
   bin/immix dsmc: DSMC of the homogeneous mixture with error bars from independent
   replicas, spread over the MPI ranks of PETSC_COMM_WORLD; checkpoint/restart; SIGINT and
   SIGTERM write a last checkpoint and the statistics gathered so far.  docs/dsmc.md.

   Work units ("tasks"): task t = p R + r is replica r of sweep point p; rank t % size
   runs it, with the seed ImmixDSMCReplicaSeed(seed, t): the statistics do not depend on
   the number of ranks.  Result records are summed over ranks slot by slot (each slot has
   a single owner), so the reduction is exact.
*/
#include "app.h"
#include <immix/transport.h>
#include <immix/dsmc.h>
#include <immix/hcs.h>
#include <immix/options.h>
#include "sweep.h"
#include <signal.h>
#include <stdio.h>
#include <string.h>
#include <math.h>
#include <gsl/gsl_fit.h>

#define CKPT_MAGIC "IMMIX-DSMC-CHECKPOINT-1"

static volatile sig_atomic_t dsmc_signal = 0;
static void                  DSMCOnSignal(int sig)
{
  dsmc_signal = sig;
}

typedef struct {
  ImmixMixture    mix;   /* with x1 = N1/N */
  ImmixDSMCParams par;
  ImmixHCS        hf, ht; /* finite-x1 and tracer-limit theory */
  PetscReal       t_relax, t_corr, t_equil_need, Dself;
} Point;

typedef struct {
  PetscInt  status; /* 0 not started, 1 running (state in the checkpoint), 2 done */
  double    coll, seconds;
} TaskInfo;

static PetscErrorCode SetUpPoint(const ImmixMixture *mix0, const ImmixDSMCParams *par_in, PetscInt N1fixed, Point *pt)
{
  ImmixDSMCParams par1 = *par_in, *par0 = &par1;
  PetscInt        N1;
  PetscReal       gap;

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
  PetscCall(ImmixHCSCompute(&pt->mix, &pt->hf));
  PetscCall(ImmixHCSTracer(&pt->mix, &pt->ht));
  gap         = PetscAbsReal(pt->ht.lambda0[0] - pt->ht.lambda0[1]);
  pt->t_relax = gap > 1e-12 ? 1.0 / gap : 1e12;
  PetscCall(ImmixTransportSelfDiffusion(&pt->mix, pt->hf.lambda, pt->hf.p1_over_x1, &pt->Dself, &pt->t_corr));
  if (!(pt->t_corr > 0) || !isfinite(pt->t_corr)) pt->t_corr = 10;
  if (pt->par.lag_max <= 0) pt->par.lag_max = 10 * pt->t_corr;
  /* the impurity energy relaxes at the rate |lambda1^(0) - lambda2^(0)|; in the ordered phase it
     must grow from x1 (equal temperatures at the start) to E1/E: ln(E1/E / x1) more e-foldings */
  pt->t_equil_need = 5 * pt->t_relax;
  if (pt->hf.E1_E > pt->mix.x1) pt->t_equil_need += PetscLogReal(pt->hf.E1_E / pt->mix.x1) * pt->t_relax;
  if (pt->par.tau_equil < 0) pt->par.tau_equil = PetscMin(2e4, PetscMax(20.0, PetscMax(2 * pt->t_equil_need, 5 * pt->t_corr)));
  PetscFunctionReturn(0);
}

/* -------------------------------------------------------------- checkpoint files */
static PetscErrorCode CheckpointName(const char base[], char name[], size_t len)
{
  PetscMPIInt size, rank;

  PetscFunctionBegin;
  PetscCallMPI(MPI_Comm_size(PETSC_COMM_WORLD, &size));
  PetscCallMPI(MPI_Comm_rank(PETSC_COMM_WORLD, &rank));
  if (size == 1) PetscCall(PetscStrncpy(name, base, len));
  else PetscCall(PetscSNPrintf(name, len, "%s.%d", base, (int)rank));
  PetscFunctionReturn(0);
}

static PetscErrorCode WriteCheckpoint(const char base[], PetscInt ntasks, PetscInt rsize, const TaskInfo *info, const double *res, PetscInt cur, ImmixDSMC sim)
{
  char        name[PETSC_MAX_PATH_LEN], tmp[PETSC_MAX_PATH_LEN + 8], magic[32] = CKPT_MAGIC;
  FILE       *fp;
  PetscMPIInt size, rank;
  int64_t     hdr[5];

  PetscFunctionBegin;
  PetscCallMPI(MPI_Comm_size(PETSC_COMM_WORLD, &size));
  PetscCallMPI(MPI_Comm_rank(PETSC_COMM_WORLD, &rank));
  hdr[0] = size;
  hdr[1] = rank;
  hdr[2] = ntasks;
  hdr[3] = rsize;
  hdr[4] = cur;
  PetscCall(CheckpointName(base, name, sizeof(name)));
  PetscCall(PetscSNPrintf(tmp, sizeof(tmp), "%s.tmp", name));
  fp = fopen(tmp, "wb");
  PetscCheck(fp, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "dsmc: cannot open the checkpoint file %s for writing", tmp);
  PetscCheck(fwrite(magic, 1, 32, fp) == 32 && fwrite(hdr, sizeof(hdr[0]), 5, fp) == 5, PETSC_COMM_SELF, PETSC_ERR_FILE_WRITE, "dsmc: cannot write %s", tmp);
  for (PetscInt t = rank; t < ntasks; t += size) {
    int64_t st = info[t].status;
    PetscCheck(fwrite(&st, sizeof(st), 1, fp) == 1 && fwrite(&info[t].coll, sizeof(double), 1, fp) == 1 && fwrite(&info[t].seconds, sizeof(double), 1, fp) == 1, PETSC_COMM_SELF, PETSC_ERR_FILE_WRITE, "dsmc: cannot write %s", tmp);
    if (st == 2) PetscCheck(fwrite(res + (size_t)t * rsize, sizeof(double), (size_t)rsize, fp) == (size_t)rsize, PETSC_COMM_SELF, PETSC_ERR_FILE_WRITE, "dsmc: cannot write %s", tmp);
    if (st == 1) {
      PetscCheck(t == cur && sim, PETSC_COMM_SELF, PETSC_ERR_PLIB, "dsmc: inconsistent task state");
      PetscCall(ImmixDSMCSave(sim, fp));
    }
  }
  PetscCheck(fclose(fp) == 0, PETSC_COMM_SELF, PETSC_ERR_FILE_WRITE, "dsmc: cannot write %s", tmp);
  PetscCheck(rename(tmp, name) == 0, PETSC_COMM_SELF, PETSC_ERR_FILE_WRITE, "dsmc: cannot rename %s to %s", tmp, name);
  PetscFunctionReturn(0);
}

/* reads this rank's file; fills info/res for done tasks and returns the running task's state */
static PetscErrorCode ReadCheckpoint(const char base[], PetscInt ntasks, PetscInt rsize, const Point *pts, PetscInt R, TaskInfo *info, double *res, PetscInt *cur, ImmixDSMC *sim)
{
  char        name[PETSC_MAX_PATH_LEN], magic[32];
  FILE       *fp;
  PetscMPIInt size, rank;
  int64_t     hdr[5];

  PetscFunctionBegin;
  *cur = -1;
  *sim = NULL;
  PetscCallMPI(MPI_Comm_size(PETSC_COMM_WORLD, &size));
  PetscCallMPI(MPI_Comm_rank(PETSC_COMM_WORLD, &rank));
  PetscCall(CheckpointName(base, name, sizeof(name)));
  fp = fopen(name, "rb");
  PetscCheck(fp, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "option -restart: cannot open %s", name);
  PetscCheck(fread(magic, 1, 32, fp) == 32 && !strncmp(magic, CKPT_MAGIC, 32) && fread(hdr, sizeof(hdr[0]), 5, fp) == 5, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "option -restart: %s is not an immix dsmc checkpoint", name);
  PetscCheck(hdr[0] == size && hdr[1] == rank, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "option -restart: %s was written by rank %d of %d ranks; restart with %d ranks", name, (int)hdr[1], (int)hdr[0], (int)hdr[0]);
  PetscCheck(hdr[2] == ntasks && hdr[3] == rsize, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "option -restart: %s was written with other options (sweep points x replicas or lag/block layout differ)", name);
  for (PetscInt t = rank; t < ntasks; t += size) {
    int64_t st;
    PetscCheck(fread(&st, sizeof(st), 1, fp) == 1 && fread(&info[t].coll, sizeof(double), 1, fp) == 1 && fread(&info[t].seconds, sizeof(double), 1, fp) == 1, PETSC_COMM_SELF, PETSC_ERR_FILE_READ, "option -restart: %s is truncated", name);
    info[t].status = (PetscInt)st;
    if (st == 2) PetscCheck(fread(res + (size_t)t * rsize, sizeof(double), (size_t)rsize, fp) == (size_t)rsize, PETSC_COMM_SELF, PETSC_ERR_FILE_READ, "option -restart: %s is truncated", name);
    if (st == 1) {
      PetscCall(ImmixDSMCLoad(&pts[t / R].mix, &pts[t / R].par, fp, sim));
      *cur = t;
    }
  }
  PetscCheck(fclose(fp) == 0, PETSC_COMM_SELF, PETSC_ERR_FILE_READ, "option -restart: cannot read %s", name);
  PetscFunctionReturn(0);
}

static void FormatSeconds(double s, char buf[], size_t len)
{
  if (!(s >= 0) || !isfinite(s)) snprintf(buf, len, "?");
  else if (s < 120) snprintf(buf, len, "%.0f s", s);
  else if (s < 7200) snprintf(buf, len, "%.0f min %02.0f s", floor(s / 60), fmod(s, 60));
  else snprintf(buf, len, "%.1f h", s / 3600);
}

/* -------------------------------------------------------------- the command */
PetscErrorCode ImmixCommandDSMC(void)
{
  ImmixMixture     base;
  ImmixSweep       sweep;
  ImmixDSMCParams  par;
  Point           *pts  = NULL;
  TaskInfo        *info = NULL;
  double          *res = NULL, *coll = NULL, *secs = NULL, *fitD = NULL;
  PetscInt        *status = NULL, npts, R = 4, ntasks, rsize, cur = -1;
  PetscMPIInt      size, rank;
  char             out[PETSC_MAX_PATH_LEN], ckpt[PETSC_MAX_PATH_LEN] = "", restart[PETSC_MAX_PATH_LEN] = "", sweepc[256];
  PetscBool        progress = PETSC_FALSE, progress_set, interrupted = PETSC_FALSE;
  PetscReal        ckpt_interval = 600, ckpt_tau = 0, interrupt_tau = 0, progress_dt = 10;
  PetscInt         seed = 1, N1fixed = 0;
  ImmixDSMC        sim = NULL;
  ImmixTable       tab;
  struct sigaction sa, old_int, old_term;
  double           t_start, t_last_ckpt, t_last_prog, work_total = 0, work_done = 0, rate_est = 3e7;
  const char      *rngs[] = {"taus2", "taus113", "mt19937"};
  PetscInt         rngi   = 0;
  PetscInt         global_interrupted;

  PetscFunctionBegin;
  PetscCallMPI(MPI_Comm_size(PETSC_COMM_WORLD, &size));
  PetscCallMPI(MPI_Comm_rank(PETSC_COMM_WORLD, &rank));
  PetscCall(ImmixMixtureSetDefaults(&base));
  PetscCall(ImmixMixtureSetContext(&base, ImmixAppContext()));
  base.x1 = 1e-3;
  PetscCall(ImmixMixtureSetUp(&base));
  PetscCall(ImmixMixtureSetFromOptions(&base));
  PetscCall(ImmixSweepSetFromOptions(&sweep));
  PetscCall(ImmixDSMCParamsSetDefaults(&par));
  PetscOptionsBegin(PETSC_COMM_WORLD, NULL, "DSMC of the homogeneous mixture (immix dsmc)", NULL);
  PetscCall(ImmixOptionsIntMacro("-N", "Number of particles", 2, 2147483647, &par.N, NULL));
  PetscCall(ImmixOptionsIntMacro("-dsmc_N1", "Fix the number of impurities instead: N = round(N1/x1) at every point (0: use -N)", 0, 2147483647, &N1fixed, NULL));
  PetscCall(ImmixOptionsIntMacro("-seed", "Base seed of the random numbers (replica seeds are hashed from it)", 0, 2147483647, &seed, NULL));
  PetscCall(ImmixOptionsRealMacro("-tau_equil", "Equilibration length in tau (-1: auto = max(20, 2 (5 + ln(max(1, E1/E / x1)))/|lambda1^(0)-lambda2^(0)|, 5 t_corr), at most 2e4)", -1, PETSC_FALSE, 1e12, &par.tau_equil, NULL));
  PetscCall(ImmixOptionsRealMacro("-tau_sample", "Sampling length in tau (per replica)", 0, PETSC_TRUE, 1e12, &par.tau_sample, NULL));
  PetscCall(ImmixOptionsIntMacro("-replicas", "Independent replicas per state point (error bars from their spread; 1: batch means over blocks)", 1, 1000000, &R, NULL));
  PetscCall(ImmixOptionsRealMacro("-dsmc_sample_dt", "Interval (tau) of the impurity samples (T1, E1/E, Lambda4^(1))", 0, PETSC_TRUE, 1e12, &par.sample_dt, NULL));
  PetscCall(ImmixOptionsRealMacro("-dsmc_full_dt", "Interval (tau) of the full samples (Lambda4^(2), O(N) each)", 0, PETSC_TRUE, 1e12, &par.full_dt, NULL));
  PetscCall(ImmixOptionsRealMacro("-dsmc_rescale_dt", "Interval (tau) of rescaling to v0 = 1 and removal of the total momentum", 0, PETSC_TRUE, 1e6, &par.rescale_dt, NULL));
  PetscCall(ImmixOptionsRealMacro("-dsmc_lag_max", "Longest lag (tau) of MSD and VACF (-1: auto = 10 t_corr, t_corr = 1/(r + lambda/2))", -1, PETSC_FALSE, 1e12, &par.lag_max, NULL));
  PetscCall(ImmixOptionsIntMacro("-dsmc_nlag", "Lag steps in [0, lag_max]", 2, 100000, &par.nlag, NULL));
  PetscCall(ImmixOptionsIntMacro("-dsmc_track", "Impurities whose displacement is followed (at most N1)", 0, 1000000000, &par.ntrack, NULL));
  PetscCall(ImmixOptionsIntMacro("-dsmc_blocks", "Sampling blocks per replica (relaxation check; batch means when -replicas 1)", 1, 10000, &par.nblocks, NULL));
  PetscCall(PetscOptionsEList("-dsmc_rng", "GSL generator (taus2: fastest of GSL's good generators; see docs/dsmc.md)", NULL, rngs, 3, rngs[0], &rngi, NULL));
  PetscCall(PetscOptionsBool("-dsmc_progress", "Progress lines on stderr (default: on when the run is estimated to take more than 30 s)", NULL, progress, &progress, &progress_set));
  PetscCall(ImmixOptionsRealMacro("-dsmc_progress_interval", "Seconds between progress lines", 0, PETSC_TRUE, 1e9, &progress_dt, NULL));
  PetscCall(PetscOptionsString("-checkpoint", "Checkpoint file (rank k of a parallel run writes FILE.k)", NULL, ckpt, ckpt, sizeof(ckpt), NULL));
  PetscCall(ImmixOptionsRealMacro("-checkpoint_interval", "Seconds of wall time between checkpoints", 0, PETSC_TRUE, 1e12, &ckpt_interval, NULL));
  PetscCall(ImmixOptionsRealMacro("-checkpoint_tau", "Also checkpoint every this many tau of the running replica (0: off)", 0, PETSC_FALSE, 1e12, &ckpt_tau, NULL));
  PetscCall(PetscOptionsString("-restart", "Continue from this checkpoint file (same options as the original run)", NULL, restart, restart, sizeof(restart), NULL));
  PetscCall(ImmixOptionsRealMacro("-dsmc_interrupt_tau", "Testing: act as on SIGINT when the running replica reaches this tau (0: off)", 0, PETSC_FALSE, 1e12, &interrupt_tau, NULL));
  PetscOptionsEnd();
  par.seed = (unsigned long)seed;
  PetscCall(PetscStrncpy(par.rng, rngs[rngi], sizeof(par.rng)));
  PetscCall(ImmixAppGetOutput(out, sizeof(out)));
  {
    PetscBool help;
    PetscCall(PetscOptionsHasHelp(NULL, &help));
    if (help) PetscFunctionReturn(0); /* -help lists the options; no simulation */
  }
  PetscCall(ImmixOptionsCheckUnused());
  if (restart[0] && !ckpt[0]) PetscCall(PetscStrncpy(ckpt, restart, sizeof(ckpt)));

  /* state points */
  PetscCall(ImmixSweepGetSize(&sweep, &npts));
  PetscCall(PetscCalloc1(npts, &pts));
  for (PetscInt p = 0; p < npts; p++) {
    ImmixMixture m;
    PetscCall(ImmixSweepGetPoint(&sweep, &base, p, &m));
    PetscCall(SetUpPoint(&m, &par, N1fixed, &pts[p]));
  }
  ntasks = npts * R;
  rsize  = ImmixDSMCResultSize(&par);
  PetscCall(PetscCalloc1((size_t)ntasks * rsize, &res));
  PetscCall(PetscCalloc1(ntasks, &info));
  for (PetscInt t = rank; t < ntasks; t += size) {
    const Point *pt = &pts[t / R];
    work_total += (pt->par.tau_equil + pt->par.tau_sample) * pt->par.N / 2;
  }
  if (restart[0]) PetscCall(ReadCheckpoint(restart, ntasks, rsize, pts, R, info, res, &cur, &sim));

  /* signals: a last checkpoint and the statistics so far */
  dsmc_signal = 0;
  memset(&sa, 0, sizeof(sa));
  sa.sa_handler = DSMCOnSignal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, &old_int);
  sigaction(SIGTERM, &sa, &old_term);

  t_start = t_last_ckpt = t_last_prog = MPI_Wtime();
  for (PetscInt t = rank; t < ntasks && !interrupted; t += size) {
    const Point *pt = &pts[t / R];
    PetscBool    done = PETSC_FALSE;
    uint64_t     n0, ntot, nlast_ckpt;
    double       t0;
    const double h = 2.0 / pt->par.N;

    if (info[t].status == 2) {
      work_done += (pt->par.tau_equil + pt->par.tau_sample) * pt->par.N / 2;
      continue;
    }
    if (!(info[t].status == 1 && cur == t && sim)) {
      PetscCall(ImmixDSMCCreate(&pt->mix, &pt->par, t, &sim));
      info[t].status = 1;
      info[t].coll = info[t].seconds = 0;
      cur                            = t;
    }
    PetscCall(ImmixDSMCGetProgress(sim, &n0, &ntot, NULL));
    nlast_ckpt = n0;
    t0         = MPI_Wtime();
    while (!done) {
      uint64_t n, chunk = (uint64_t)1 << 20;
      double   now;
      if (interrupt_tau > 0) {
        uint64_t nint = (uint64_t)(interrupt_tau / h);
        PetscCall(ImmixDSMCGetProgress(sim, &n, NULL, NULL));
        if (n < nint) chunk = PetscMin(chunk, nint - n);
      }
      PetscCall(ImmixDSMCRun(sim, chunk, &done));
      PetscCall(ImmixDSMCGetProgress(sim, &n, NULL, NULL));
      now = MPI_Wtime();
      if (interrupt_tau > 0 && n >= (uint64_t)(interrupt_tau / h) && !done) {
        dsmc_signal = SIGINT;
        interrupt_tau = 0;
      }
      if (!progress_set && !progress && now - t_start > 2) {
        double rate = (work_done + (double)(n - n0)) / (now - t_start);
        if (rate > 0 && (work_total - work_done) / rate > 30) progress = PETSC_TRUE;
      }
      if (progress && rank == 0 && now - t_last_prog >= progress_dt) {
        char   left[64];
        double rate = (double)(n - n0) / (now - t0);
        double wd   = work_done + (double)n;
        if (rate > 0) rate_est = rate;
        FormatSeconds((work_total - wd) / rate_est, left, sizeof(left));
        PetscCall(PetscFPrintf(PETSC_COMM_SELF, stderr, "immix dsmc: rank 0: replica %" PetscInt_FMT "/%" PetscInt_FMT " of point %" PetscInt_FMT "/%" PetscInt_FMT ", %s tau %.0f of %.0f, %.1f%% of this rank's work, %.3g collisions/s, about %s left\n", t % R + 1, R, t / R + 1, npts, n * h < pt->par.tau_equil ? "equilibration" : "sampling", n * h < pt->par.tau_equil ? (double)n * h : (double)n * h - pt->par.tau_equil, n * h < pt->par.tau_equil ? (double)pt->par.tau_equil : (double)pt->par.tau_sample, 100.0 * wd / work_total, rate, left));
        t_last_prog = now;
      }
      if (dsmc_signal) {
        info[t].coll += (double)(n - n0);
        info[t].seconds += now - t0;
        n0 = n;
        t0 = now;
        if (ckpt[0]) PetscCall(WriteCheckpoint(ckpt, ntasks, rsize, info, res, t, sim));
        PetscCall(PetscFPrintf(PETSC_COMM_SELF, stderr, "immix dsmc: rank %d: %s received at tau %.6g of replica %" PetscInt_FMT " of point %" PetscInt_FMT "%s%s; writing the statistics so far\n", (int)rank, dsmc_signal == SIGTERM ? "SIGTERM" : "SIGINT", (double)n * h, t % R + 1, t / R + 1, ckpt[0] ? ", checkpoint written to " : " (no -checkpoint given)", ckpt[0] ? ckpt : ""));
        interrupted = PETSC_TRUE;
        break;
      }
      if (ckpt[0] && !done && (now - t_last_ckpt >= ckpt_interval || (ckpt_tau > 0 && (double)(n - nlast_ckpt) * h >= ckpt_tau))) {
        info[t].coll += (double)(n - n0);
        info[t].seconds += now - t0;
        n0 = n;
        t0 = now;
        PetscCall(WriteCheckpoint(ckpt, ntasks, rsize, info, res, t, sim));
        t_last_ckpt = now;
        nlast_ckpt  = n;
      }
    }
    /* this replica's record (complete, or partial when interrupted) */
    PetscCall(ImmixDSMCGetResult(sim, res + (size_t)t * rsize));
    if (done) {
      uint64_t n;
      PetscCall(ImmixDSMCGetProgress(sim, &n, NULL, NULL));
      info[t].coll += (double)(n - n0);
      info[t].seconds += MPI_Wtime() - t0;
      info[t].status = 2;
      work_done += (double)n;
      PetscCall(ImmixDSMCDestroy(&sim));
      cur = -1;
      if (ckpt[0]) PetscCall(WriteCheckpoint(ckpt, ntasks, rsize, info, res, -1, NULL));
    }
  }
  PetscCall(ImmixDSMCDestroy(&sim));
  sigaction(SIGINT, &old_int, NULL);
  sigaction(SIGTERM, &old_term, NULL);

  /* reduce: every slot has one owner */
  PetscCall(PetscCalloc3(ntasks, &coll, ntasks, &secs, ntasks, &status));
  for (PetscInt t = rank; t < ntasks; t += size) {
    coll[t]   = info[t].coll;
    secs[t]   = info[t].seconds;
    status[t] = info[t].status;
  }
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, res, (PetscMPIInt)((size_t)ntasks * rsize), MPI_DOUBLE, MPI_SUM, PETSC_COMM_WORLD));
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, coll, (PetscMPIInt)ntasks, MPI_DOUBLE, MPI_SUM, PETSC_COMM_WORLD));
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, secs, (PetscMPIInt)ntasks, MPI_DOUBLE, MPI_SUM, PETSC_COMM_WORLD));
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, status, (PetscMPIInt)ntasks, MPIU_INT, MPI_SUM, PETSC_COMM_WORLD));
  global_interrupted = interrupted ? 1 : 0;
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, &global_interrupted, 1, MPIU_INT, MPI_MAX, PETSC_COMM_WORLD));

  /* table */
  PetscCall(PetscCalloc1(2 * npts, &fitD));
  PetscCall(ImmixTableCreate(&tab));
  PetscCall(ImmixAppTableHeader(tab, "dsmc", &base));
  PetscCall(ImmixSweepComment(&sweep, sweepc, sizeof(sweepc)));
  PetscCall(ImmixTableAddComment(tab, "%s", sweepc));
  PetscCall(ImmixTableAddComment(tab, "DSMC: N = %" PetscInt_FMT " particles (column N when -dsmc_N1 fixes the impurity count), %" PetscInt_FMT " replicas per point on %d MPI ranks, generator gsl_rng_%s, base seed %" PetscInt_FMT " (replica seeds: splitmix64 hash of (seed, task))", par.N, R, (int)size, par.rng, seed));
  PetscCall(ImmixTableAddComment(tab, "error bars (*_err): %s", R >= 2 ? "standard error of the mean over the independent replicas (sd/sqrt(R)); each replica contributes its time average" : "batch means over the sampling blocks of the single replica (sd/sqrt(B)); blocks may be correlated: use -replicas >= 2 for reliable errors"));
  PetscCall(ImmixTableAddComment(tab, "x1 is the simulated round(x1 N)/N; theory columns: *_theory = finite-x1 exact HCS (ImmixHCSCompute) at that x1, *_tracer = tracer-limit closed forms (eqs. 3.22, 3.23, 3.26)"));
  PetscCall(ImmixTableAddComment(tab, "D_D0: MSD slope s in units l = v0/nu, D/D0 = 2 s/d^2; D_D0_vacf = (4/d^2) int <c(0).c(s)> ds (docs/dsmc.md); D_D0_self_theory: exact finite-x1 self-diffusion of the impurities"));
  PetscCall(ImmixTableAddComment(tab, "D_D0_theory: Chapman-Enskog (mutual) diffusion coefficient in the tracer limit, eq. 4.4 (disordered) / 4.13 (ordered); D_D0_self_theory: exact self-diffusion of a tagged impurity at this x1 (docs/dsmc.md), what the mean-square displacement measures; D_D0_eq52: eq. 5.2 with the simulated gamma (lambda_1^(0) in the ordered, lambda_2^(0) in the disordered phase)"));
  PetscCall(ImmixTableAddComment(tab, "flags: ok; L4grow = xi > 0 at this x1: Lambda4 has no steady value, the numbers are the average over the run, not a result; T1drift / L4drift = T1/T (Lambda4^(1)) in the second half of the sampling differs from the first half (two-sided Student-t p < 0.0027 over the replicas, i.e. 3 sigma): not relaxed; slowL4 = xi < 0 but tau_sample < 20/|xi|: the impurity energy distribution is heavy tailed, sample means of T1, E1/E, D converge slowly and their error bars are underestimated; shortEq = tau_equil < (5 + ln(max(1, E1_E_theory/x1)))/|lambda1^(0)-lambda2^(0)| (impurity energy not relaxed from the equal-temperature start); shortD = tau_sample < 10 lag_max (D unreliable); noD = no displacement sampled; partial = interrupted, fewer replicas or shorter sampling"));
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
  PetscCall(ImmixTableAddColumn(tab, "E1_E", "energy ratio p1*"));
  PetscCall(ImmixTableAddColumn(tab, "E1_E_err", ""));
  PetscCall(ImmixTableAddColumn(tab, "E1_E_theory", "finite x1, eq. 3.4"));
  PetscCall(ImmixTableAddColumn(tab, "E1_E_tracer", "eq. 3.23 (0: disordered)"));
  PetscCall(ImmixTableAddColumn(tab, "Lambda4_1", "x1 <V^4>_1/v0^4"));
  PetscCall(ImmixTableAddColumn(tab, "Lambda4_1_err", ""));
  PetscCall(ImmixTableAddColumn(tab, "Lambda4_1_theory", "finite x1, eq. 3.19 (- if xi > 0)"));
  PetscCall(ImmixTableAddColumn(tab, "Lambda4_2", "x2 <V^4>_2/v0^4"));
  PetscCall(ImmixTableAddColumn(tab, "Lambda4_2_err", ""));
  PetscCall(ImmixTableAddColumn(tab, "Lambda4_2_theory", "finite x1, eq. 3.19 (- if xi > 0)"));
  PetscCall(ImmixTableAddColumn(tab, "Lambda4_2_tracer", "eq. 3.26 (disordered)"));
  PetscCall(ImmixTableAddColumn(tab, "xi", "finite x1, eq. 3.20"));
  PetscCall(ImmixTableAddColumn(tab, "lambda", "d ln T/d tau measured"));
  PetscCall(ImmixTableAddColumn(tab, "lambda_err", ""));
  PetscCall(ImmixTableAddColumn(tab, "lambda_theory", "finite x1, eq. 3.7"));
  PetscCall(ImmixTableAddColumn(tab, "D_D0", "MSD"));
  PetscCall(ImmixTableAddColumn(tab, "D_D0_err", ""));
  PetscCall(ImmixTableAddColumn(tab, "D_D0_vacf", "Green-Kubo"));
  PetscCall(ImmixTableAddColumn(tab, "D_D0_vacf_err", ""));
  PetscCall(ImmixTableAddColumn(tab, "D_D0_self_theory", "finite x1 self-diffusion"));
  PetscCall(ImmixTableAddColumn(tab, "D_D0_theory", "tracer-limit Chapman-Enskog D/D0, eqs. 4.4, 4.13 (inf at mu_pm)"));
  PetscCall(ImmixTableAddColumn(tab, "D_D0_eq52", "eq. 5.2 with simulated gamma"));
  PetscCall(ImmixTableAddColumn(tab, "D_D0_eq52_err", ""));
  PetscCall(ImmixTableAddColumn(tab, "tau_equil", "tau"));
  PetscCall(ImmixTableAddColumn(tab, "tau_sample", "tau per replica"));
  PetscCall(ImmixTableAddColumn(tab, "lag_max", "tau"));
  PetscCall(ImmixTableAddColumn(tab, "collisions_per_second", "per core"));
  PetscCall(ImmixTableAddColumn(tab, "flags", ""));
  for (PetscInt p = 0; p < npts; p++) {
    const Point   *pt = &pts[p];
    ImmixDSMCStats st;
    double        *pres;
    PetscInt       nr = 0, npart = 0;
    double         c = 0, sec = 0;
    char           flags[64] = "";
    PetscReal      nuD = (1 + pt->mix.beta[0][1]) / (2.0 * pt->mix.d), lam0 = pt->ht.ordered ? pt->ht.lambda0[0] : pt->ht.lambda0[1], f52;

    PetscCall(PetscMalloc1((size_t)R * rsize, &pres));
    for (PetscInt r = 0; r < R; r++) {
      const PetscInt t = p * R + r;
      c += coll[t];
      sec += secs[t];
      if (status[t] >= 1) {
        /* a replica has data when any block has impurity samples */
        double nimp = 0;
        for (PetscInt b = 0; b < par.nblocks; b++) nimp += res[(size_t)t * rsize + (size_t)b * (rsize / par.nblocks) + IMMIX_DSMC_M_NIMP];
        if (nimp > 0) {
          PetscCall(PetscArraycpy(pres + (size_t)nr * rsize, res + (size_t)t * rsize, rsize));
          nr++;
          if (status[t] != 2) npart++;
        }
      }
    }
    PetscCall(ImmixTableBeginRow(tab));
    PetscCall(ImmixTableSetReal(tab, "mu", pt->mix.mu));
    PetscCall(ImmixTableSetReal(tab, "x1", pt->mix.x1));
    PetscCall(ImmixTableSetInt(tab, "N", pt->par.N));
    PetscCall(ImmixTableSetInt(tab, "N1", ImmixDSMCImpurities(&pt->mix, pt->par.N)));
    PetscCall(ImmixTableSetInt(tab, "replicas", nr));
    PetscCall(ImmixTableSetString(tab, "phase", pt->ht.ordered ? "ordered" : "disordered"));
    PetscCall(ImmixTableSetReal(tab, "gamma_theory", pt->hf.gamma));
    PetscCall(ImmixTableSetReal(tab, "gamma_tracer", pt->ht.ordered ? (PetscReal)INFINITY : pt->ht.gamma));
    PetscCall(ImmixTableSetReal(tab, "E1_E_theory", pt->hf.E1_E));
    PetscCall(ImmixTableSetReal(tab, "E1_E_tracer", pt->ht.ordered ? pt->ht.E1_E : 0.0));
    if (pt->hf.fourth_exists) {
      PetscCall(ImmixTableSetReal(tab, "Lambda4_1_theory", pt->hf.Lambda4[0]));
      PetscCall(ImmixTableSetReal(tab, "Lambda4_2_theory", pt->hf.Lambda4[1]));
    }
    if (!pt->ht.ordered && pt->ht.fourth_exists) PetscCall(ImmixTableSetReal(tab, "Lambda4_2_tracer", pt->ht.Lambda4[1]));
    PetscCall(ImmixTableSetReal(tab, "xi", pt->hf.xi));
    PetscCall(ImmixTableSetReal(tab, "lambda_theory", pt->hf.lambda));
    PetscCall(ImmixTableSetReal(tab, "D_D0_self_theory", pt->Dself));
    {
      PetscReal DD0;
      PetscCall(ImmixTransportTracerDiffusion(&pt->mix, &DD0)); /* eqs. 4.4, 4.13 */
      PetscCall(ImmixTableSetReal(tab, "D_D0_theory", DD0));
    }
    PetscCall(ImmixTableSetReal(tab, "tau_equil", pt->par.tau_equil));
    PetscCall(ImmixTableSetReal(tab, "tau_sample", pt->par.tau_sample));
    PetscCall(ImmixTableSetReal(tab, "lag_max", pt->par.lag_max));
    if (sec > 0) PetscCall(ImmixTableSetReal(tab, "collisions_per_second", c / sec));
    if (nr > 0) {
      PetscCall(ImmixDSMCStatistics(&pt->mix, &pt->par, nr, pres, &st));
    }
    if (nr > 0 && st.nunits > 0) {
      PetscCall(ImmixTableSetReal(tab, "gamma", st.gamma));
      PetscCall(ImmixTableSetReal(tab, "gamma_err", st.gamma_err));
      PetscCall(ImmixTableSetReal(tab, "E1_E", st.E1_E));
      PetscCall(ImmixTableSetReal(tab, "E1_E_err", st.E1_E_err));
      PetscCall(ImmixTableSetReal(tab, "Lambda4_1", st.Lambda4[0]));
      PetscCall(ImmixTableSetReal(tab, "Lambda4_1_err", st.Lambda4_err[0]));
      PetscCall(ImmixTableSetReal(tab, "Lambda4_2", st.Lambda4[1]));
      PetscCall(ImmixTableSetReal(tab, "Lambda4_2_err", st.Lambda4_err[1]));
      PetscCall(ImmixTableSetReal(tab, "lambda", st.lambda));
      PetscCall(ImmixTableSetReal(tab, "lambda_err", st.lambda_err));
      if (st.have_D) {
        fitD[2 * p]     = st.D_msd;
        fitD[2 * p + 1] = st.D_msd_err;
        PetscCall(ImmixTableSetReal(tab, "D_D0", st.D_msd));
        PetscCall(ImmixTableSetReal(tab, "D_D0_err", st.D_msd_err));
        PetscCall(ImmixTableSetReal(tab, "D_D0_vacf", st.D_vacf));
        PetscCall(ImmixTableSetReal(tab, "D_D0_vacf_err", st.D_vacf_err));
      }
      f52 = 2.0 * pt->mix.mred[1][0] / pt->mix.d / (nuD + lam0 / 2); /* eq. 5.2 */
      PetscCall(ImmixTableSetReal(tab, "D_D0_eq52", f52 * st.gamma));
      PetscCall(ImmixTableSetReal(tab, "D_D0_eq52_err", f52 * st.gamma_err));
      if (!pt->hf.fourth_exists) PetscCall(PetscStrlcat(flags, "L4grow,", sizeof(flags)));
      if (st.drift_p < 0.0027) PetscCall(PetscStrlcat(flags, "T1drift,", sizeof(flags)));
      if (st.drift_L4_p < 0.0027) PetscCall(PetscStrlcat(flags, "L4drift,", sizeof(flags)));
      if (!st.have_D && par.ntrack > 0) PetscCall(PetscStrlcat(flags, "noD,", sizeof(flags)));
    }
    if (pt->hf.fourth_exists && pt->hf.xi < 0 && pt->par.tau_sample < 20 / PetscAbsReal(pt->hf.xi)) PetscCall(PetscStrlcat(flags, "slowL4,", sizeof(flags)));
    if (pt->par.tau_equil < pt->t_equil_need) PetscCall(PetscStrlcat(flags, "shortEq,", sizeof(flags)));
    if (par.ntrack > 0 && pt->par.tau_sample < 10 * pt->par.lag_max) PetscCall(PetscStrlcat(flags, "shortD,", sizeof(flags)));
    if (npart > 0 || nr < R) PetscCall(PetscStrlcat(flags, "partial,", sizeof(flags)));
    if (!flags[0]) PetscCall(PetscStrncpy(flags, "ok", sizeof(flags)));
    else flags[strlen(flags) - 1] = 0;
    flags[39] = 0;
    PetscCall(ImmixTableSetString(tab, "flags", flags));
    PetscCall(ImmixTableEndRow(tab));
    PetscCall(PetscFree(pres));
  }
  /* scaling study (issue item 7): D ~ x1^(-a) fitted over a sweep of x1 */
  if (sweep.active && !strcmp(sweep.param, "x1") && npts >= 2) {
    double  *lx, *ly, *w, *ty;
    PetscInt n = 0;
    PetscCall(PetscMalloc4(npts, &lx, npts, &ly, npts, &w, npts, &ty));
    for (PetscInt p = 0; p < npts; p++) {
      const Point   *pt = &pts[p];
      if (!(fitD[2 * p] > 0 && fitD[2 * p + 1] > 0)) continue;
      lx[n] = log(pt->mix.x1);
      ly[n] = log(fitD[2 * p]);
      w[n]  = 1.0 / PetscSqr(fitD[2 * p + 1] / fitD[2 * p]);
      ty[n] = log(pt->Dself);
      n++;
    }
    if (n >= 2) {
      double c0, c1, c00, c01, c11, chi2, t0, t1, t00, t01, t11, tss;
      gsl_fit_wlinear(lx, 1, w, 1, ly, 1, (size_t)n, &c0, &c1, &c00, &c01, &c11, &chi2);
      gsl_fit_linear(lx, 1, ty, 1, (size_t)n, &t0, &t1, &t00, &t01, &t11, &tss);
      PetscCall(ImmixTableAddComment(tab, "scaling fit (gsl_fit_wlinear, weights 1/sigma_lnD^2, %" PetscInt_FMT " points): D_D0 ~ x1^(-a), a = %.4f +- %.4f (chi2/dof = %.3g); exact finite-x1 self-diffusion theory over the same x1: a = %.4f", n, -c1, sqrt(c11), n > 2 ? chi2 / (n - 2) : 0.0, -t1));
    } else PetscCall(ImmixTableAddComment(tab, "scaling fit: fewer than 2 points with D_D0 and its error"));
    PetscCall(PetscFree4(lx, ly, w, ty));
  }
  {
    double wall = MPI_Wtime() - t_start;
    PetscCall(ImmixTableAddComment(tab, "wall time of this run: %.3f s", wall));
  }
  PetscCall(ImmixTableWrite(tab, out));
  PetscCall(ImmixTableDestroy(&tab));
  PetscCall(PetscFree(fitD));
  PetscCall(PetscFree3(coll, secs, status));
  PetscCall(PetscFree(res));
  PetscCall(PetscFree(info));
  PetscCall(PetscFree(pts));
  if (global_interrupted) SETERRQ(PETSC_COMM_WORLD, PETSC_ERR_USER_INPUT, "dsmc: interrupted; the statistics so far were written%s", ckpt[0] ? ", continue with -restart" : "");
  PetscFunctionReturn(0);
}
