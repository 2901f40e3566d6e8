/*
   immix dsmc-spatial: the spatially resolved DSMC (include/immix/dsmc_spatial.h) measures
   the decay rate of small waves of k_n = 2 pi n/L and the Navier-Stokes coefficient each
   rate implies, against the exact coefficients (transport module), the Navier-Stokes mode
   (X.6/X.7) and, where the HCS moments exist, the Boltzmann mode (immix spatial); a k -> 0
   extrapolation row (linear in k^2) and the tagged-particle MSD row.  docs/dsmc_spatial.md.
*/
#include "app.h"
#include <immix/options.h>
#include <immix/dsmc_spatial.h>
#include <immix/compare.h>
#include <immix/compare_dsmc.h>
#include <immix/dsmc_estimators.h>
#include <immix/dsmc_spatial_dm.h>
#include <immix/spatial.h>
#include <errno.h>
#include <unistd.h>
#include <sys/stat.h>

typedef struct {
  PetscReal t0, decay, min_ppc, amp_max, amp2, boltz_degree;
  char      curves[PETSC_MAX_PATH_LEN];
} Opts;

/* the curves through the table's safe write (temporary file beside it, renamed; a read-only
   file refused): 0 or the errno of the first failed write.  ns holds the NS initial-value
   response a_n(tau)/a_n(0) of each harmonic at the sample times (NULL: no theory) */
typedef struct {
  const ImmixDSMCSpatialData *dat;
  const PetscReal            *ns, *bz; /* NS and Boltzmann responses, nmodes x nsamp (NULL: none) */
} CurvesCtx;

static int CurvesStream(FILE *f, void *ctx)
{
  const CurvesCtx            *c   = (const CurvesCtx *)ctx;
  const ImmixDSMCSpatialData *dat = c->dat;

  errno = 0;
#define PUT(...) \
  do { \
    if (fprintf(f, __VA_ARGS__) < 0) return errno ? errno : EIO; \
  } while (0)
  PUT("# replica-mean Fourier amplitudes a_n(tau) (SD.5), the species-1 MSD (units l^2), the ballistic reference ff_n = <cos(k_n c_z tau)> of the species-1 velocities at the wave (SD.11), the Navier-Stokes initial-value response ns_n = a_n(tau)/a_n(0) of the same observable from the same initial state, every coupled mode (ImmixDSMCSpatialTheoryResponse; inf: no theory), and bz_n the linearised-Boltzmann response at the degree of -dsmcs_boltz_degree (ImmixDSMCSpatialBoltzmannResponse; inf: the hierarchy does not exist); tau after the wave\n# tau");
  for (PetscInt n = 0; n < dat->nmodes; n++) PUT("\ta_%d", (int)n + 1);
  PUT("\tmsd1");
  for (PetscInt n = 0; n < dat->nmodes; n++) PUT("\tff_%d", (int)n + 1);
  for (PetscInt n = 0; n < dat->nmodes; n++) PUT("\tns_%d", (int)n + 1);
  for (PetscInt n = 0; n < dat->nmodes; n++) PUT("\tbz_%d", (int)n + 1);
  PUT("\n");
  for (PetscInt i = 0; i < dat->nsamp; i++) {
    double m = 0;
    PUT("%.6g", (double)(i * dat->sample_dt));
    for (PetscInt n = 0; n < dat->nmodes; n++) {
      double a = 0;
      for (PetscInt r = 0; r < dat->nrep; r++) a += dat->amp[(r * dat->nmodes + n) * dat->nsamp + i] / dat->nrep;
      PUT("\t%.8g", a);
    }
    for (PetscInt r = 0; r < dat->nrep; r++) m += dat->msd[r * dat->nsamp + i] / dat->nrep;
    PUT("\t%.8g", m);
    for (PetscInt n = 0; n < dat->nmodes; n++) {
      double a = 0;
      for (PetscInt r = 0; r < dat->nrep; r++) a += dat->ff[(r * dat->nmodes + n) * dat->nsamp + i] / dat->nrep;
      PUT("\t%.8g", a);
    }
    for (PetscInt n = 0; n < dat->nmodes; n++) {
      if (c->ns && !PetscIsInfOrNanReal(c->ns[n * dat->nsamp + i])) PUT("\t%.10g", (double)c->ns[n * dat->nsamp + i]);
      else PUT("\tinf");
    }
    for (PetscInt n = 0; n < dat->nmodes; n++) {
      if (c->bz && !PetscIsInfOrNanReal(c->bz[n * dat->nsamp + i])) PUT("\t%.10g", (double)c->bz[n * dat->nsamp + i]);
      else PUT("\tinf");
    }
    PUT("\n");
  }
#undef PUT
  if (fflush(f) || ferror(f)) return errno ? errno : EIO;
  return 0;
}

static PetscErrorCode WriteCurves(const char file[], const ImmixDSMCSpatialData *dat, const ImmixMixture *mix, const ImmixDSMCSpatialTheory *th, ImmixDSMCSpatialWave wave, PetscInt degree)
{
  PetscMPIInt rank;
  CurvesCtx   c = {dat, NULL, NULL};
  PetscReal  *ns = NULL, *bz = NULL, *t = NULL;

  PetscFunctionBegin;
  if (!file[0] || !dat->nrep) PetscFunctionReturn(0); /* no finished replica (interrupted): no curves */
  PetscCallMPI(MPI_Comm_rank(PETSC_COMM_WORLD, &rank));
  if (rank) PetscFunctionReturn(0);
  if (th && th->ok) {
    PetscCall(PetscMalloc3(dat->nmodes * dat->nsamp, &ns, dat->nmodes * dat->nsamp, &bz, dat->nsamp, &t));
    for (PetscInt i = 0; i < dat->nsamp; i++) t[i] = i * dat->sample_dt;
    for (PetscInt n = 0; n < dat->nmodes; n++) PetscCall(ImmixDSMCSpatialTheoryResponse(mix, th, wave, dat->k[n], dat->nsamp, t, ns + n * dat->nsamp));
    for (PetscInt n = 0; n < dat->nmodes; n++) PetscCall(ImmixDSMCSpatialBoltzmannResponse(mix, degree, wave, dat->k[n], dat->nsamp, t, bz + n * dat->nsamp));
    c.ns = ns;
    c.bz = bz;
  }
  PetscCall(ImmixWriteFileSafely(file, "-dsmcs_curves", "the curves", CurvesStream, (void *)&c));
  PetscCall(PetscFree3(ns, bz, t));
  PetscFunctionReturn(0);
}

static PetscErrorCode Columns(ImmixTable t)
{
  PetscFunctionBegin;
  PetscCall(ImmixAppAddStateColumns(t));
  PetscCall(ImmixTableAddColumn(t, "wave", "shear|concentration|heat|msd (tagged species-1 particles)"));
  PetscCall(ImmixTableAddColumn(t, "n", "harmonic (k = 2 pi n/L); 0: the k -> 0 extrapolation (linear in k^2)"));
  PetscCall(ImmixTableAddColumn(t, "k", "wave number k l (units 1/l, l = v0/nu)"));
  PetscCall(ImmixTableAddColumn(t, "rate", "measured decay rate s of the amplitude, scaled frame, units nu (a ∝ exp(s tau))"));
  PetscCall(ImmixTableAddColumn(t, "rate_err", "standard error of rate (jackknife over replicas)"));
  PetscCall(ImmixTableAddColumn(t, "fit_end", "end of the fit window, tau after the wave"));
  PetscCall(ImmixTableAddColumn(t, "ns_rate", "Navier-Stokes mode at k (X.6/X.7, exact coefficients at the simulated x1), units nu"));
  PetscCall(ImmixTableAddColumn(t, "boltz_rate", "Boltzmann hydrodynamic mode at k (immix spatial, moments to the stated degree); inf where the HCS moments do not exist"));
  PetscCall(ImmixTableAddColumn(t, "coef", "name of the coefficient the rate implies (SD.8)"));
  PetscCall(ImmixTableAddColumn(t, "value", "measured coefficient, units n = T = m2 = nu = 1"));
  PetscCall(ImmixTableAddColumn(t, "value_err", "standard error"));
  PetscCall(ImmixTableAddColumn(t, "exact", "Chapman-Enskog value at the simulated x1 (eta, D, kappa + L); for msd: D_self"));
  PetscCall(ImmixTableAddColumn(t, "ns_value", "the coefficient the NS mode rate implies through the same formula (couplings included)"));
  PetscCall(ImmixTableAddColumn(t, "D_self", "self-diffusion of tagged impurities (docs/dsmc.md), concentration rows only, units of D"));
  PetscCall(ImmixTableAddColumn(t, "z_exact", "(value - exact)/value_err"));
  PetscCall(ImmixTableAddColumn(t, "flags", "ok | unstable (box longer than the NS instability length) | Lunchecked (no NS theory here: the box is not checked against the instability length) | nonlinear (second amplitude differs > 3 sigma, or amplitude above -dsmcs_amp_max unchecked) | fewppc (N/cells below -dsmcs_min_ppc) | nofit | shortfit (fit window shorter than 2 tau) | nocoef (heat wave of a cooling gas or unequal species: no coefficient implied, SD.14); msd row: unstable, Lunchecked, fewppc as above, wave (positions redrawn by the wave), shortMSD (half the run < 10 velocity correlation times 1/(r + lambda/2): not yet diffusive)"));
  PetscCall(ImmixTableAddColumn(t, "ns_response", "Navier-Stokes initial-value response of the same observable from the same initial state (every coupled mode), fitted like rate over the same samples (ImmixDSMCSpatialTheoryResponseRate), units nu; inf where no NS theory or no fit"));
  PetscCall(ImmixTableAddColumn(t, "dev_ns", "(rate - ns_response)/rate_err: deviation from the NS response in jackknife errors (the fit window held fixed)"));
  PetscCall(ImmixTableAddColumn(t, "boltz_response", "linearised-Boltzmann initial-value response of the same observable from the same initial state (moment hierarchy of degree -dsmcs_boltz_degree, every mode, Hermite closure), fitted like rate over the same samples (ImmixDSMCSpatialBoltzmannResponseRate), units nu; inf where the HCS moments of that degree do not exist (ordered phase) or no fit"));
  PetscCall(ImmixTableAddColumn(t, "dev_boltz", "(rate - boltz_response)/rate_err: deviation from the Boltzmann response in jackknife errors (the fit window held fixed)"));
  PetscFunctionReturn(0);
}

/* the -dsmcs_amp2 run checkpoints to FILE.amp2 and restarts from RESTART.amp2 where that exists */
static PetscErrorCode SecondRunControl(const ImmixDSMCSpatialControl *c, ImmixDSMCSpatialControl *c2)
{
  PetscFunctionBegin;
  *c2 = *c;
  c2->interrupt_tau = 0; /* the testing interruption acts on the first run only */
  if (c->checkpoint[0]) PetscCall(PetscSNPrintf(c2->checkpoint, sizeof(c2->checkpoint), "%s.amp2", c->checkpoint));
  c2->restart[0] = 0;
  if (c->restart[0]) {
    char       probe[PETSC_MAX_PATH_LEN + 16];
    PetscMPIInt size;
    PetscCallMPI(MPI_Comm_size(PETSC_COMM_WORLD, &size));
    PetscCall(PetscSNPrintf(c2->restart, sizeof(c2->restart), "%s.amp2", c->restart));
    if (size == 1) PetscCall(PetscStrncpy(probe, c2->restart, sizeof(probe)));
    else PetscCall(PetscSNPrintf(probe, sizeof(probe), "%s.0", c2->restart));
    if (access(probe, R_OK) != 0) c2->restart[0] = 0; /* the first run was interrupted: the second starts fresh */
  }
  PetscFunctionReturn(0);
}

/* the checkpoint lock of this rank: FILE.lock (rank k of P > 1: FILE.k.lock, the name of its
   checkpoint plus .lock), one for the set with FILE.amp2 (src/dsmc/checkpoint.c, as immix dsmc) */
typedef struct {
  const char          *file;
  ImmixCheckpointLock *lock;
} LockStep;

static PetscErrorCode LockOne(void *ctx)
{
  LockStep   *l = (LockStep *)ctx;
  char        name[PETSC_MAX_PATH_LEN + 16];
  PetscMPIInt rank, size;

  PetscFunctionBegin;
  PetscCallMPI(MPI_Comm_rank(PETSC_COMM_WORLD, &rank));
  PetscCallMPI(MPI_Comm_size(PETSC_COMM_WORLD, &size));
  PetscCall(ImmixCheckpointName(l->file, size, rank, name, sizeof(name)));
  PetscCall(ImmixCheckpointLockAcquire(name, l->lock));
  PetscFunctionReturn(0);
}

/* everything one run of the command computes */
typedef struct {
  ImmixMixture               base, mix;
  ImmixDSMCSpatialParams     par;
  ImmixDSMCSpatialTheory     th;
  ImmixDSMCSpatialHSTheory   hs;
  ImmixDSMCSpatialData       dat, dat2;
  ImmixDSMCSpatialSwarmStats st;
  ImmixDSMCSpatialMigrate    migrate;
  ImmixDSMCSpatialControl    ctl;
  Opts                       o;
  PetscInt                   degree;
  char                       out[PETSC_MAX_PATH_LEN];
  PetscBool                  unstable, fewppc, have2, start_hcs, decompose, lchecked;
  PetscReal                  rate[IMMIX_DSMCS_MAXMODES], err[IMMIX_DSMCS_MAXMODES], t1[IMMIX_DSMCS_MAXMODES], boltz[IMMIX_DSMCS_MAXMODES];
  PetscBool                  okf[IMMIX_DSMCS_MAXMODES], nonlin[IMMIX_DSMCS_MAXMODES];
  PetscReal                  Lc, lam, grow_shear, grow_long, lam_exact;
} Ctx;

static PetscErrorCode ParseOptions(Ctx *c, PetscBool *help)
{
  Opts *o = &c->o;

  PetscFunctionBegin;
  PetscCall(ImmixDSMCSpatialControlSetDefaults(&c->ctl));
  c->ctl.stop = ImmixCheckpointSignalFlag();
  PetscCall(ImmixMixtureSetDefaults(&c->base));
  PetscCall(ImmixMixtureSetContext(&c->base, ImmixAppContext()));
  PetscCall(ImmixMixtureSetFromOptions(&c->base));
  PetscCall(ImmixDSMCSpatialParamsSetDefaults(&c->par));
  PetscCall(ImmixDSMCSpatialParamsSetFromOptions(PETSC_COMM_WORLD, &c->par));
  PetscOptionsBegin(PETSC_COMM_WORLD, NULL, "immix dsmc-spatial: fits, flags, output", NULL);
  PetscCall(ImmixOptionsRealMacro("-dsmcs_fit_t0", "Start of the fit window, tau after the wave (kinetic transients)", 0, PETSC_FALSE, 1e9, &o->t0, NULL));
  PetscCall(ImmixOptionsRealMacro("-dsmcs_fit_decay", "The fit ends where the mean amplitude has decayed by exp(-decay) from the window start", 0, PETSC_TRUE, 20, &o->decay, NULL));
  PetscCall(ImmixOptionsRealMacro("-dsmcs_min_ppc", "Flag fewppc below this mean number of particles per cell", 0, PETSC_FALSE, 1e9, &o->min_ppc, NULL));
  PetscCall(ImmixOptionsRealMacro("-dsmcs_amp_max", "Flag nonlinear when A x modes exceeds this and no second amplitude is run", 0, PETSC_TRUE, 1, &o->amp_max, NULL));
  PetscCall(ImmixOptionsRealMacro("-dsmcs_amp2", "Second amplitude: the run is repeated with it (seeds shifted by replicas) and rates differing by > 3 sigma are flagged nonlinear (0: none)", 0, PETSC_FALSE, 1, &o->amp2, NULL));
  PetscCall(ImmixOptionsIntMacro("-dsmcs_boltz_degree", "Truncation degree of the Boltzmann modes (immix spatial)", 2, 8, &c->degree, NULL));
  PetscCall(PetscOptionsBool("-dsmcs_start_hcs", "Start from Maxwellians at the exact HCS partial temperatures T_i = p_i^* T/x_i (binary; else all T_i = T)", NULL, c->start_hcs, &c->start_hcs, NULL));
  PetscCall(PetscOptionsBool("-dsmcs_decompose", "Decompose the box over the MPI ranks (DMDA cells, DMSwarm particles; results identical for any number of ranks, other random streams than the default replica-per-rank run)", NULL, c->decompose, &c->decompose, NULL));
  PetscCall(PetscOptionsEnum("-dsmcs_migrate", "With -dsmcs_decompose: how particles change rank: neighbour (one message per neighbouring rank) or dmswarm (DMSwarmMigrate); the results are the same", NULL, ImmixDSMCSpatialMigrates, (PetscEnum)c->migrate, (PetscEnum *)&c->migrate, NULL));
  PetscCall(PetscOptionsString("-dsmcs_curves", "File for the replica-mean amplitudes vs tau", NULL, o->curves, o->curves, sizeof(o->curves), NULL));
  PetscCall(PetscOptionsString("-checkpoint", "Checkpoint file (rank k of a parallel run writes FILE.k; the -dsmcs_amp2 run FILE.amp2; FILE.lock, FILE.k.lock keep a second run off)", NULL, c->ctl.checkpoint, c->ctl.checkpoint, sizeof(c->ctl.checkpoint), NULL));
  PetscCall(ImmixOptionsRealMacro("-checkpoint_interval", "Seconds of wall time between checkpoints (also after each replica and on SIGINT/SIGTERM)", 0, PETSC_TRUE, 1e12, &c->ctl.interval, NULL));
  PetscCall(PetscOptionsString("-restart", "Continue from this checkpoint file (the simulation parameters must be those of the original run)", NULL, c->ctl.restart, c->ctl.restart, sizeof(c->ctl.restart), NULL));
  PetscCall(ImmixOptionsRealMacro("-dsmcs_interrupt_tau", "Testing: act as on SIGINT when the running replica reaches this tau (0: off)", 0, PETSC_FALSE, 1e12, &c->ctl.interrupt_tau, NULL));
  PetscOptionsEnd();
  { /* a folder given to -restart: named as -restart (it also becomes the -checkpoint file) */
    struct stat sb;
    PetscCheck(!(c->ctl.restart[0] && stat(c->ctl.restart, &sb) == 0 && S_ISDIR(sb.st_mode)), PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "option -restart: %s is a directory, not a checkpoint file", c->ctl.restart);
  }
  if (c->ctl.restart[0] && !c->ctl.checkpoint[0]) PetscCall(PetscStrncpy(c->ctl.checkpoint, c->ctl.restart, sizeof(c->ctl.checkpoint)));
  PetscCall(ImmixAppGetOutput(c->out, sizeof(c->out)));
  PetscCall(ImmixOptionsCheckUnused());
  PetscCall(ImmixAppHelpOnly(help));
  PetscFunctionReturn(0);
}

/* refusals, the checkpoint lock of every rank and the memory/time estimate, before any allocation */
static PetscErrorCode Admit(Ctx *c, ImmixCheckpointLock *lock)
{
  const ImmixDSMCSpatialControl *ctl = &c->ctl;
  const ImmixDSMCSpatialParams  *par = &c->par;

  PetscFunctionBegin;
  if (c->decompose) { /* the decomposed gas (spatial_dm.c) has the Maxwell and hard-sphere cell kernels, no checkpoints */
    const char *other = ctl->checkpoint[0] ? (ctl->restart[0] ? "-restart" : "-checkpoint") : ctl->interrupt_tau > 0 ? "-dsmcs_interrupt_tau" : NULL;
    PetscCheck(!other, PETSC_COMM_WORLD, PETSC_ERR_USER_INPUT, "option -dsmcs_decompose: not with %s (the decomposed gas has no checkpoint/restart yet)", other);
  }
  PetscCheck(!c->base.tracer, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "option -tracer: the DSMC simulates a finite mole fraction; give -x1");
  if (ctl->checkpoint[0]) { /* every rank or none holds its lock; a refusal names the file and the holder */
    LockStep ls = {ctl->checkpoint, lock};
    PetscCall(ImmixAppCollective(PETSC_COMM_WORLD, "dsmc-spatial", LockOne, &ls));
  }
  { /* the gas (two copies of z, u[d], dz, species; the cell index) and the cells (spatial.c), as immix dsmc estimates: refused before any allocation */
    const double d = (double)c->base.d, per = 2 * (3 * sizeof(double) + d * sizeof(double) + sizeof(int)) + sizeof(PetscInt), cell = 3 * sizeof(double) + 2 * sizeof(PetscInt);
    char         detail[256];
    PetscCall(PetscSNPrintf(detail, sizeof(detail), "%.0f bytes per particle x N = %.4g + %.0f bytes per cell x %.4g cells", per, (double)par->N, cell, (double)par->ncells));
    PetscCall(ImmixAppCheckResources("dsmc-spatial", per * (double)par->N + cell * (double)par->ncells + 1e6, detail, "-N or -dsmcs_cells", ((0.5 * (double)par->N + 2.0 * par->ncells / par->dt) * (double)(par->tau_equil + par->tau_run)) * (double)par->replicas * (c->o.amp2 > 0 ? 2 : 1))); /* collisions, plus every cell visited per step at the cost of about 2 */
  }
  PetscFunctionReturn(0);
}

/* the theory at the simulated mixture: the instability length, the start temperatures */
static PetscErrorCode SetUpTheory(Ctx *c, ImmixCollision coll)
{
  ImmixDSMCSpatialParams *par = &c->par;

  PetscFunctionBegin;
  PetscCall(ImmixDSMCSpatialRealisedMixture(&c->base, par->N, &c->mix));
  if (coll) { /* hard spheres: the Maxwell-model predictions do not apply */
    PetscCall(PetscMemzero(&c->th, sizeof(c->th)));
    PetscCall(ImmixDSMCSpatialHSTheoryCompute(coll, &c->mix, &c->hs));
    par->kernel = IMMIX_DSMC_KERNEL_HARD_SPHERES;
    if (c->hs.ok) {
      c->Lc         = c->hs.kc > 0 ? 2 * PETSC_PI / c->hs.kc : IMMIX_INF;
      c->unstable   = (PetscBool)(par->L > c->Lc);
      c->grow_shear = ImmixDSMCSpatialHSShearRate(&c->mix, &c->hs, 2 * PETSC_PI / par->L);
    }
  } else PetscCall(ImmixDSMCSpatialTheoryCompute(&c->mix, &c->th));
  c->lchecked  = (PetscBool)(c->th.ok || c->hs.ok);
  c->lam_exact = c->hs.on ? c->hs.lambda : (c->th.ok ? c->th.hcs.lambda : IMMIX_INF);
  if (c->th.ok) { /* SD.7: the box's longest wave k_1 = 2 pi/L must not grow (shear: L < 2 pi/k_c) */
    c->Lc = c->th.kc_shear > 0 ? 2 * PETSC_PI / c->th.kc_shear : IMMIX_INF;
    PetscCall(ImmixDSMCSpatialTheoryGrowth(&c->mix, &c->th, 2 * PETSC_PI / par->L, &c->grow_shear, &c->grow_long));
    c->unstable = (PetscBool)(par->L > c->Lc); /* longitudinal growth: a warning only (SD.7) */
  }
  if (c->start_hcs) PetscCall(ImmixDSMCSpatialStartTemperatures(&c->mix, &c->th, &c->hs, par->T0)); /* the HCS partial temperatures */
  c->fewppc = (PetscBool)((PetscReal)par->N / par->ncells < c->o.min_ppc);
  PetscFunctionReturn(0);
}

/* the run, and the run at the second amplitude (-dsmcs_amp2) when the first was complete */
static PetscErrorCode Simulate(Ctx *c)
{
  PetscFunctionBegin;
  if (c->decompose) PetscCall(ImmixDSMCSpatialRunDecomposed(PETSC_COMM_WORLD, &c->mix, &c->par, c->migrate, &c->dat, &c->st));
  else PetscCall(ImmixDSMCSpatialRunControlled(PETSC_COMM_WORLD, &c->mix, &c->par, &c->ctl, &c->dat));
  c->have2 = (PetscBool)(c->o.amp2 > 0 && c->par.wave != IMMIX_DSMCS_NONE && c->dat.complete);
  if (c->have2) {
    ImmixDSMCSpatialParams  p2 = c->par;
    ImmixDSMCSpatialControl c2 = c->ctl;
    p2.amp                     = c->o.amp2;
    p2.seed                    = c->par.seed + (unsigned long)c->par.replicas;
    if (c->decompose) PetscCall(ImmixDSMCSpatialRunDecomposed(PETSC_COMM_WORLD, &c->mix, &p2, c->migrate, &c->dat2, NULL));
    else {
      PetscCall(SecondRunControl(&c->ctl, &c2));
      PetscCall(ImmixDSMCSpatialRunControlled(PETSC_COMM_WORLD, &c->mix, &p2, &c2, &c->dat2));
    }
    if (!c->dat2.complete) { /* interrupted in the second run: its rates are not compared */
      c->dat.complete = PETSC_FALSE;
      c->dat.stop_tau = c->dat2.stop_tau;
      PetscCall(ImmixDSMCSpatialDataFree(&c->dat2));
      c->have2 = PETSC_FALSE;
    }
  }
  PetscFunctionReturn(0);
}

/* the decay rate of every harmonic, its linearity against the second amplitude, the Boltzmann modes */
static PetscErrorCode FitRates(Ctx *c, ImmixTable t)
{
  const ImmixDSMCSpatialData *dat = &c->dat;
  const Opts                 *o   = &c->o;

  PetscFunctionBegin;
  c->lam = dat->lambda_mean;
  for (PetscInt n = 0; n < dat->nmodes; n++) {
    PetscCall(ImmixDSMCSpatialFitRate(dat, n, o->t0, o->decay, &c->rate[n], &c->err[n], &c->t1[n], &c->okf[n]));
    c->nonlin[n] = (PetscBool)(!c->have2 && c->par.amp * c->par.nmodes > o->amp_max);
    if (c->have2 && c->okf[n]) {
      PetscReal r2, e2, tt;
      PetscBool ok2;
      PetscCall(ImmixDSMCSpatialFitRate(&c->dat2, n, o->t0, o->decay, &r2, &e2, &tt, &ok2));
      c->nonlin[n] = (PetscBool)(!ok2 || PetscAbsReal(r2 - c->rate[n]) > 3 * PetscSqrtReal(c->err[n] * c->err[n] + e2 * e2));
      PetscCall(ImmixTableAddComment(t, "linearity: k = %.6g: rate %.6g +- %.2g at A = %g, %.6g +- %.2g at A = %g", (double)dat->k[n], (double)c->rate[n], (double)c->err[n], (double)c->par.amp, (double)r2, (double)e2, (double)o->amp2));
    }
  }
  PetscCall(ImmixDSMCSpatialBoltzmannRates(&c->mix, &c->th, c->par.wave, c->degree, dat->nmodes, dat->k, c->boltz));
  PetscFunctionReturn(0);
}

/* the comments on the simulation, its measurement and the theory */
static PetscErrorCode RunComments(const Ctx *c, ImmixTable t)
{
  const ImmixDSMCSpatialParams *par = &c->par;
  const ImmixDSMCSpatialData   *dat = &c->dat;
  const ImmixDSMCSpatialTheory *th  = &c->th;

  PetscFunctionBegin;
  PetscCall(ImmixAppTableHeader(t, "dsmc-spatial", &c->mix));
  PetscCall(ImmixTableAddComment(t, "simulation: N = %" PetscInt_FMT " (N1 = %" PetscInt_FMT "), %" PetscInt_FMT " cells, L = %g l, %" PetscInt_FMT " replicas (seeds %lu + r), h = %g, tau_equil %g, tau_run %g, wave %s, A = %g x %" PetscInt_FMT " harmonics, theta_tau %g%s", par->N, dat->Nk[0], par->ncells, (double)par->L, par->replicas, par->seed, (double)par->dt, (double)par->tau_equil, (double)par->tau_run, ImmixDSMCSpatialWaves[par->wave], (double)par->amp, par->nmodes, (double)par->theta_tau, par->fixed_rate ? ", FIXED RATE (check mode)" : ""));
  PetscCall(ImmixTableAddComment(t, "measured: lambda = %.8g +- %.2g (exact %.8g), %.4g collisions, rms(theta_c - 1) = %.3g", (double)dat->lambda_mean, (double)dat->lambda_err, (double)c->lam_exact, (double)dat->collisions, (double)dat->theta_sd));
  PetscCall(ImmixTableAddComment(t, "timing: %.3g s of wall time for this process's part, %.3g collisions/s per rank", (double)dat->seconds, (double)dat->collisions_per_second));
  if (c->decompose) { /* the last replica's layout and traffic (docs/dsmc_spatial.md sect. 9) */
    const ImmixDSMCSpatialSwarmStats *st  = &c->st;
    const double                      per = st->size > 1 && st->steps > 0 ? st->sent / st->steps / st->size : 0;
    PetscCall(ImmixTableAddComment(t, "decomposition: %d ranks, %" PetscInt_FMT "-%" PetscInt_FMT " cells per rank (DMDA), DMSwarm particles of %g bytes (fields), %.4g particles = %.4g bytes migrated per step per rank boundary (%s), %.3g of the step time in the migration and %.3g in the per-cell reductions (rank 0)", (int)st->size, st->cells_min, st->cells_max, st->bytes_fields, per, per * st->bytes_per_point, ImmixDSMCSpatialMigrates[c->migrate], st->seconds > 0 ? st->seconds_migrate / st->seconds : 0.0, st->seconds > 0 ? st->seconds_reduce / st->seconds : 0.0));
  }
  if (!dat->complete) PetscCall(ImmixTableAddComment(t, "INCOMPLETE: interrupted (tau %.6g of the running replica); the rows use the %" PetscInt_FMT " finished of %" PetscInt_FMT " replicas (flag incomplete)%s", (double)dat->stop_tau, dat->nrep, dat->nrep_total, c->ctl.checkpoint[0] ? "; continue with -restart" : "; no -checkpoint was given"));
  if (th->ok) {
    PetscCall(ImmixTableAddComment(t, "theory at the simulated x1 (%s HCS fourth moments): eta = %.8g, D = %.8g, D_self = %.8g (velocity correlation time %.4g), kappa + L = %.8g, D0 = %.8g; NS instability: k_c l = %.6g (shear), %.6g (longitudinal), critical box length L_c = %.6g l", th->cumulant == IMMIX_CUMULANT_EXACT ? "exact" : "Gaussian", (double)th->tr.eta, (double)th->tr.D, (double)(th->Dself_D0 * th->D0), (double)th->tcorr, (double)(th->tr.kappa + th->tr.L), (double)th->D0, (double)th->kc_shear, (double)th->kc_long, (double)c->Lc));
    if (th->kgrow_long > 0 || th->kgrow_shear > 0) PetscCall(ImmixTableAddComment(t, "note: the NS modes grow again for k l > %.4g (longitudinal) / %.4g (shear; 0: never): the NS heat mode with a positive k^2 coefficient, not an HCS instability (docs/dsmc_spatial.md SD.7)", (double)th->kgrow_long, (double)th->kgrow_shear));
  } else if (c->hs.on) {
    PetscCall(ImmixTableAddComment(t, "hard-sphere cell kernel (SD.12; tau = int nu_HS dt, nu_HS = n sigma_s^(d-1) sqrt(2T/m_s), l = v0/nu_HS); theory of -collision hard_spheres at Sonine order %" PetscInt_FMT ": lambda = %.8g, eta = %.8g (the exact column: eta only); NS shear instability k_c l = %.6g, critical box length L_c = %.6g l", c->hs.M, (double)c->hs.lambda, (double)c->hs.eta, (double)c->hs.kc, (double)c->Lc));
    if (!c->hs.ok) PetscCall(ImmixTableAddComment(t, "WARNING: the hard-sphere viscosity is not available at this state: the box L = %g l is not checked against the instability length (flag Lunchecked)", (double)par->L));
  } else {
    PetscCall(ImmixTableAddComment(t, "theory: not available here (s != 2 or a coefficient does not exist): exact columns inf"));
    PetscCall(ImmixTableAddComment(t, "WARNING: without the NS coefficients the instability length is unknown: the box L = %g l is not checked against it (flag Lunchecked)", (double)par->L));
  }
  PetscFunctionReturn(0);
}

/* the warnings of the box, the cells and the linearity, and the Boltzmann notes */
static PetscErrorCode WarningComments(const Ctx *c, ImmixTable t)
{
  const ImmixDSMCSpatialParams *par = &c->par;

  PetscFunctionBegin;
  if (c->unstable) PetscCall(ImmixTableAddComment(t, "WARNING: the box L = %g l is longer than the shear instability length %g l (NS growth rate at k_1 = 2 pi/L: %.4g): the HCS shears and clusters (flag unstable)", (double)par->L, (double)c->Lc, (double)c->grow_shear));
  if (c->th.ok && c->grow_long > 1e-12) PetscCall(ImmixTableAddComment(t, "WARNING: the longitudinal NS modes grow at k_1 = 2 pi/L (rate %.4g): a longitudinal instability if NS holds there; where the heat coefficients are large or negative (ordered phase, kappa + L = %.4g) this NS sector is not a reliable criterion (docs/dsmc_spatial.md SD.7)", (double)c->grow_long, (double)(c->th.tr.kappa + c->th.tr.L)));
  if (c->fewppc) { /* SD.10: E[theta^(3/2)] - 1 = 3/(4 d (N_c - 1)) for this step's estimate */
    const PetscReal ppc = (PetscReal)par->N / par->ncells, bias = ppc > 1 ? 3 / (4 * c->mix.d * (ppc - 1)) : IMMIX_INF;
    PetscCall(ImmixTableAddComment(t, "WARNING: %g particles per cell, below %g: the cell temperature estimate is noisy; this step's estimate would raise the local cooling rate by 3/(4 d (N_c - 1)) = %.3g%% (SD.10; -dsmcs_theta_tau %g smooths it) (flag fewppc)", (double)ppc, (double)c->o.min_ppc, (double)(100 * bias), (double)par->theta_tau));
  }
  if (c->have2) {
    PetscInt nnl = 0;
    for (PetscInt n = 0; n < c->dat.nmodes; n++) nnl += c->nonlin[n] ? 1 : 0;
    if (nnl) PetscCall(ImmixTableAddComment(t, "WARNING: the rates at A = %g and A = %g differ by more than 3 sigma (or the second has no fit) at %" PetscInt_FMT " of %" PetscInt_FMT " wave numbers: outside the linear regime (flag nonlinear)", (double)par->amp, (double)c->o.amp2, nnl, c->dat.nmodes));
  }
  if (!c->have2 && par->amp * par->nmodes > c->o.amp_max) PetscCall(ImmixTableAddComment(t, "WARNING: amplitude %g x %" PetscInt_FMT " above %g and not checked by -dsmcs_amp2 (flag nonlinear)", (double)par->amp, par->nmodes, (double)c->o.amp_max));
  PetscCall(ImmixTableAddComment(t, "Boltzmann modes: moments of degree <= %" PetscInt_FMT " (immix spatial; k l > 0.1 is not converged in the degree, docs/spatial.md sect. 5); boltz_response: the same hierarchy with the Hermite closure (X.11), evolved from the wave's initial moments (docs/dsmc_spatial.md, \"Boltzmann initial-value response\": its convergence in the degree)", c->degree));
  if (!c->hs.on) {
    PetscBool bex;
    PetscInt  steady;
    PetscCall(ImmixSpatialExists(&c->mix, c->degree, &bex, &steady));
    if (!bex) PetscCall(ImmixTableAddComment(t, "note: no Boltzmann hierarchy of degree %" PetscInt_FMT " here: the HCS moments are steady only up to degree %" PetscInt_FMT " (ordered phase or near mu+-): boltz_rate and boltz_response inf (-dsmcs_boltz_degree %" PetscInt_FMT " or less would exist)", c->degree, steady, steady + 1));
  }
  PetscFunctionReturn(0);
}

/* one row of the table (Columns); RowInit: every number inf */
typedef struct {
  const char *wave, *coef;
  char        flags[128];
  PetscInt    n;
  PetscReal   k, rate, rate_err, fit_end, ns_rate, boltz_rate, value, value_err, exact, ns_value, D_self, z_exact, ns_response, dev_ns, boltz_response, dev_boltz;
} Row;

static void RowInit(Row *w, const char wave[], const char coef[])
{
  w->wave = wave, w->coef = coef, w->flags[0] = 0, w->n = 0, w->k = 0;
  w->rate = w->rate_err = w->fit_end = w->ns_rate = w->boltz_rate = w->value = w->value_err = w->exact = IMMIX_INF;
  w->ns_value = w->D_self = w->z_exact = w->ns_response = w->dev_ns = w->boltz_response = w->dev_boltz = IMMIX_INF;
}

static PetscErrorCode WriteRow(ImmixTable t, const ImmixMixture *mix, const Row *w)
{
  PetscFunctionBegin;
  PetscCall(ImmixTableBeginRow(t));
  PetscCall(ImmixAppSetStateValues(t, mix));
  PetscCall(ImmixTableSetString(t, "wave", w->wave));
  PetscCall(ImmixTableSetInt(t, "n", w->n));
  PetscCall(ImmixTableSetReal(t, "k", w->k));
  PetscCall(ImmixTableSetReal(t, "rate", w->rate));
  PetscCall(ImmixTableSetReal(t, "rate_err", w->rate_err));
  PetscCall(ImmixTableSetReal(t, "fit_end", w->fit_end));
  PetscCall(ImmixTableSetReal(t, "ns_rate", w->ns_rate));
  PetscCall(ImmixTableSetReal(t, "boltz_rate", w->boltz_rate));
  PetscCall(ImmixTableSetString(t, "coef", w->coef));
  PetscCall(ImmixTableSetReal(t, "value", w->value));
  PetscCall(ImmixTableSetReal(t, "value_err", w->value_err));
  PetscCall(ImmixTableSetReal(t, "exact", w->exact));
  PetscCall(ImmixTableSetReal(t, "ns_value", w->ns_value));
  PetscCall(ImmixTableSetReal(t, "D_self", w->D_self));
  PetscCall(ImmixTableSetReal(t, "z_exact", w->z_exact));
  PetscCall(ImmixTableSetString(t, "flags", w->flags[0] ? w->flags : "ok"));
  PetscCall(ImmixTableSetReal(t, "ns_response", w->ns_response));
  PetscCall(ImmixTableSetReal(t, "dev_ns", w->dev_ns));
  PetscCall(ImmixTableSetReal(t, "boltz_response", w->boltz_response));
  PetscCall(ImmixTableSetReal(t, "dev_boltz", w->dev_boltz));
  PetscCall(ImmixTableEndRow(t));
  PetscFunctionReturn(0);
}

/* appends "flag," when on; FlagsEnd drops the last comma */
static PetscErrorCode Flag(Row *w, PetscBool on, const char flag[])
{
  PetscFunctionBegin;
  if (on) {
    PetscCall(PetscStrlcat(w->flags, flag, sizeof(w->flags)));
    PetscCall(PetscStrlcat(w->flags, ",", sizeof(w->flags)));
  }
  PetscFunctionReturn(0);
}

static void FlagsEnd(Row *w)
{
  size_t n = strlen(w->flags);
  if (n) w->flags[n - 1] = 0;
}

/* the flags of the box and the cells every row carries */
static PetscErrorCode BoxFlags(const Ctx *c, Row *w, PetscBool nonlinear)
{
  PetscFunctionBegin;
  PetscCall(Flag(w, c->unstable, "unstable"));
  PetscCall(Flag(w, !c->lchecked, "Lunchecked"));
  PetscCall(Flag(w, nonlinear, "nonlinear"));
  PetscCall(Flag(w, c->fewppc, "fewppc"));
  PetscFunctionReturn(0);
}

/* the NS and Boltzmann responses over the samples of the DSMC's fit of harmonic n */
static PetscErrorCode Responses(const Ctx *c, PetscInt n, Row *w)
{
  const ImmixDSMCSpatialData *dat = &c->dat;
  const PetscInt              i0 = (PetscInt)llround(c->o.t0 / dat->sample_dt), i1 = (PetscInt)llround(c->t1[n] / dat->sample_dt);
  PetscBool                   okr;

  PetscFunctionBegin;
  if (!c->okf[n] || c->hs.on) PetscFunctionReturn(0);
  if (c->th.ok) {
    PetscCall(ImmixDSMCSpatialTheoryResponseRate(&c->mix, &c->th, c->par.wave, dat->k[n], dat->sample_dt, i0, i1, &w->ns_response, &okr));
    if (!okr) w->ns_response = IMMIX_INF;
  }
  PetscCall(ImmixDSMCSpatialBoltzmannResponseRate(&c->mix, c->degree, c->par.wave, dat->k[n], dat->sample_dt, i0, i1, &w->boltz_response, &okr)); /* any s; inf where the hierarchy does not exist */
  if (!okr) w->boltz_response = IMMIX_INF;
  if (!PetscIsInfReal(w->ns_response) && c->err[n] > 0) w->dev_ns = (c->rate[n] - w->ns_response) / c->err[n];
  if (!PetscIsInfReal(w->boltz_response) && c->err[n] > 0) w->dev_boltz = (c->rate[n] - w->boltz_response) / c->err[n];
  PetscFunctionReturn(0);
}

/* the row of harmonic n: measured rate, the coefficient it implies (SD.8), NS and Boltzmann */
static PetscErrorCode WaveRow(const Ctx *c, ImmixTable t, PetscInt n, PetscBool coefok, Row *w)
{
  const ImmixMixture        *mix  = &c->mix;
  const ImmixDSMCSpatialWave wave = c->par.wave;
  const PetscReal            k    = c->dat.k[n];

  PetscFunctionBegin;
  RowInit(w, ImmixDSMCSpatialWaves[wave], ImmixDSMCSpatialCoefficientName(wave));
  w->n = n + 1, w->k = k, w->rate = c->rate[n], w->rate_err = c->err[n], w->fit_end = c->t1[n], w->boltz_rate = c->boltz[n];
  if (c->hs.on) w->ns_rate = wave == IMMIX_DSMCS_SHEAR ? ImmixDSMCSpatialHSShearRate(mix, &c->hs, k) : IMMIX_INF;
  else PetscCall(ImmixDSMCSpatialTheoryRate(mix, &c->th, wave, k, &w->ns_rate));
  if (c->okf[n] && coefok) {
    w->value     = ImmixDSMCSpatialCoefficient(mix, wave, k, c->rate[n], c->lam);
    w->value_err = PetscAbsReal(ImmixDSMCSpatialCoefficient(mix, wave, k, c->err[n], 0) - ImmixDSMCSpatialCoefficient(mix, wave, k, 0, 0));
  }
  w->exact = coefok ? ImmixDSMCSpatialExactCoefficient(&c->th, &c->hs, wave) : IMMIX_INF;
  PetscCall(BoxFlags(c, w, c->nonlin[n]));
  PetscCall(Flag(w, !c->okf[n], "nofit"));
  PetscCall(Flag(w, c->okf[n] && c->t1[n] - c->o.t0 < 2, "shortfit"));
  PetscCall(Responses(c, n, w));
  PetscCall(Flag(w, !coefok, "nocoef"));
  PetscCall(Flag(w, !c->dat.complete, "incomplete"));
  FlagsEnd(w);
  if (!PetscIsInfReal(w->ns_rate) && coefok) w->ns_value = ImmixDSMCSpatialCoefficient(mix, wave, k, w->ns_rate, c->lam_exact);
  if (wave == IMMIX_DSMCS_CONCENTRATION && c->th.ok) w->D_self = c->th.Dself_D0 * c->th.D0;
  if (c->okf[n] && !PetscIsInfReal(w->exact) && w->value_err > 0) w->z_exact = (w->value - w->exact) / w->value_err;
  PetscCall(WriteRow(t, mix, w));
  PetscFunctionReturn(0);
}

/* the rows of the harmonics and the k -> 0 extrapolation row (SD.9) */
static PetscErrorCode WaveRows(const Ctx *c, ImmixTable t)
{
  const ImmixDSMCSpatialWave wave = c->par.wave;
  const PetscBool            coefok = (PetscBool)(wave != IMMIX_DSMCS_HEAT || ImmixDSMCSpatialHeatCoefficientDefined(&c->mix));
  PetscReal                  x[IMMIX_DSMCS_MAXMODES], y[IMMIX_DSMCS_MAXMODES], ye[IMMIX_DSMCS_MAXMODES];
  PetscInt                   nfit  = 0;
  PetscBool                  anynl = PETSC_FALSE;
  Row                        w;

  PetscFunctionBegin;
  if (!coefok) PetscCall(ImmixTableAddComment(t, "WARNING: heat wave in a cooling gas or a mixture of unequal species: the isobaric state is not one NS mode (it excites the density mode too, docs/dsmc_spatial.md sect. 5 and SD.14), so no kappa_eff is implied by the rate alone (value, exact, ns_value inf; flag nocoef); compare the measured rate with the NS response of the same observable, examples/ex6_ns_wave_response.c"));
  for (PetscInt n = 0; n < c->dat.nmodes; n++) {
    PetscCall(WaveRow(c, t, n, coefok, &w));
    anynl = (PetscBool)(anynl || c->nonlin[n]);
    if (c->okf[n] && coefok && w.value_err > 0) {
      x[nfit]  = w.k * w.k;
      y[nfit]  = w.value;
      ye[nfit] = w.value_err;
      nfit++;
    }
  }
  if (nfit < 2) PetscFunctionReturn(0);
  RowInit(&w, ImmixDSMCSpatialWaves[wave], ImmixDSMCSpatialCoefficientName(wave));
  { /* SD.9: value(k) = value(0) + c k^2, weighted least squares */
    double c0, c1, e0, chi2;
    PetscCall(ImmixDSMCExtrapolateK0(nfit, x, y, ye, &c0, &e0, &c1, &chi2));
    PetscCall(ImmixTableAddComment(t, "k -> 0: %s(k) = %.6g + (%.6g) k^2 from %" PetscInt_FMT " wave numbers, chi2 = %.3g", ImmixDSMCSpatialCoefficientName(wave), c0, c1, nfit, chi2));
    w.value = c0, w.value_err = e0;
  }
  w.exact = ImmixDSMCSpatialExactCoefficient(&c->th, &c->hs, wave);
  if (wave == IMMIX_DSMCS_CONCENTRATION && c->th.ok) w.D_self = c->th.Dself_D0 * c->th.D0;
  if (!PetscIsInfReal(w.exact) && w.value_err > 0) w.z_exact = (w.value - w.exact) / w.value_err;
  PetscCall(BoxFlags(c, &w, anynl));
  PetscCall(Flag(&w, !c->dat.complete, "incomplete"));
  FlagsEnd(&w);
  PetscCall(WriteRow(t, &c->mix, &w));
  PetscFunctionReturn(0);
}

/* tagged particles: <dz^2> = 2 (D_self/(nu l^2)) tau (ImmixDSMCSpatialMSDDiffusion) */
static PetscErrorCode MSDRow(const Ctx *c, ImmixTable t)
{
  const ImmixDSMCSpatialParams *par = &c->par;
  PetscReal                     sl, se;
  Row                           w;

  PetscFunctionBegin;
  RowInit(&w, "msd", "D_self");
  PetscCall(ImmixDSMCSpatialMSDSlope(&c->dat, par->sample_dt, &sl, &se));
  w.value     = ImmixDSMCSpatialMSDDiffusion(&c->mix, &c->th, &c->hs, sl);
  w.value_err = ImmixDSMCSpatialMSDDiffusion(&c->mix, &c->th, &c->hs, se);
  w.exact = w.D_self = c->th.ok ? c->th.Dself_D0 * c->th.D0 : IMMIX_INF;
  if (!PetscIsInfReal(w.exact) && !PetscIsInfReal(w.value) && w.value_err > 0) w.z_exact = (w.value - w.exact) / w.value_err;
  /* the slope is diffusive only over lags >> the velocity correlation time */
  PetscCall(Flag(&w, par->wave == IMMIX_DSMCS_CONCENTRATION || par->wave == IMMIX_DSMCS_HEAT, "wave"));
  PetscCall(Flag(&w, c->th.ok && 0.5 * par->tau_run < 10 * c->th.tcorr, "shortMSD"));
  PetscCall(BoxFlags(c, &w, PETSC_FALSE));
  PetscCall(Flag(&w, !c->dat.complete, "incomplete"));
  FlagsEnd(&w);
  PetscCall(WriteRow(t, &c->mix, &w));
  PetscFunctionReturn(0);
}

static PetscErrorCode RunSteps(Ctx *c, ImmixTable t, ImmixCollision coll, ImmixCheckpointLock *lock, PetscBool *interrupted)
{
  PetscBool help;

  PetscFunctionBegin;
  PetscCall(ParseOptions(c, &help));
  if (help) PetscFunctionReturn(0);
  PetscCall(Admit(c, lock));
  PetscCall(SetUpTheory(c, coll));
  PetscCall(Simulate(c));
  *interrupted = (PetscBool)!c->dat.complete;
  PetscCall(FitRates(c, t));
  PetscCall(WriteCurves(c->o.curves, &c->dat, &c->mix, c->hs.on ? NULL : &c->th, c->par.wave, c->degree));
  PetscCall(RunComments(c, t));
  PetscCall(WarningComments(c, t));
  PetscCall(Columns(t));
  if (c->par.wave != IMMIX_DSMCS_NONE) PetscCall(WaveRows(c, t));
  PetscCall(MSDRow(c, t));
  PetscCall(ImmixTableWrite(t, c->out));
  PetscFunctionReturn(0);
}

/* lock: released by the caller on every path; the data of the runs are freed here on every path */
static PetscErrorCode Run(ImmixTable t, ImmixCollision coll, ImmixCheckpointLock *lock, PetscBool *interrupted)
{
  Ctx           *c;
  PetscErrorCode ierr;

  PetscFunctionBegin;
  PetscCall(PetscCalloc1(1, &c));
  c->o         = (Opts){2.0, 1.5, 20, 0.15, 0, 4, ""};
  c->degree    = 4;
  c->start_hcs = PETSC_TRUE;
  c->migrate   = IMMIX_DSMCS_MIGRATE_NEIGHBOUR;
  c->Lc        = IMMIX_INF;
  ierr         = RunSteps(c, t, coll, lock, interrupted);
  PetscCall(ImmixDSMCSpatialDataFree(&c->dat));
  PetscCall(ImmixDSMCSpatialDataFree(&c->dat2));
  PetscCall(PetscFree(c));
  PetscCall(ierr);
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixCommandDSMCSpatial(void)
{
  ImmixTable     t = NULL;
  PetscErrorCode ierr;
  ImmixCollision coll;
  PetscBool      plain;

  PetscFunctionBegin;
  /* -collision is read like in every command; the cell kernel is the Maxwell one only */
  PetscCall(ImmixAppCollision("dsmc-spatial", IMMIX_COLLISION_CAP_HCS, "a collision model", &coll, &plain));
  if (!plain) { /* the collision model names the cell kernel (ImmixCollisionGetDSMCKernel) */
    ImmixCollisionType type;
    char               name[64];
    PetscBool          has;
    ImmixDSMCKernel    kernel = IMMIX_DSMC_KERNEL_MAXWELL;
    PetscCall(ImmixCollisionGetType(coll, &type));
    PetscCall(PetscStrncpy(name, type, sizeof(name)));
    PetscCall(ImmixCollisionHas(coll, IMMIX_COLLISION_CAP_DSMC, &has));
    if (has) PetscCall(ImmixCollisionGetDSMCKernel(coll, &kernel));
    if (!has || kernel != IMMIX_DSMC_KERNEL_HARD_SPHERES) {
      PetscCall(ImmixCollisionDestroy(&coll));
      SETERRQ(PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "-collision %s: immix dsmc-spatial has the cell kernels of maxwell and hard_spheres only (this model has no DSMC kernel)", name);
    }
  }
  {
    ImmixCheckpointSignals sig         = NULL;
    PetscBool              interrupted = PETSC_FALSE, decompose = PETSC_FALSE;
    ImmixCheckpointLock    lock        = {-1, ""};
    PetscCall(PetscOptionsGetBool(NULL, NULL, "-dsmcs_decompose", &decompose, NULL)); /* no checkpoints there: signals keep their default action */
    if (!decompose) PetscCall(ImmixCheckpointSignalsInstall(&sig)); /* SIGINT, SIGTERM, SIGHUP (a closed terminal: as SIGTERM) */
    ierr = ImmixTableCreate(&t);
    if (!ierr) ierr = Run(t, plain ? NULL : coll, &lock, &interrupted);
    ImmixCheckpointLockRelease(&lock); /* normal exit, error, SIGINT/SIGTERM (the run stops and returns) */
    ImmixCheckpointSignalsRestore(&sig);
    PetscCall(ImmixTableDestroy(&t));
    PetscCall(ImmixCollisionDestroy(&coll));
    PetscCall(ierr);
    PetscCheck(!interrupted, PETSC_COMM_WORLD, PETSC_ERR_USER_INPUT, "dsmc-spatial: interrupted; the measurements of the finished replicas were written (marked INCOMPLETE), continue with -restart");
  }
  PetscFunctionReturn(0);
}
