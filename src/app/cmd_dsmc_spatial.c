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
#include <immix/dsmc_spatial_dm.h>
#include <immix/spatial.h>
#include <gsl/gsl_fit.h>
#include <errno.h>
#include <unistd.h>
#include <sys/stat.h>

typedef struct {
  PetscReal t0, decay, min_ppc, amp_max, amp2, boltz_degree;
  char      curves[PETSC_MAX_PATH_LEN];
} Opts;

/* the coefficient a rate implies (SD.8) and its name:
   shear eta = -(s + lambda/2) 2 rho/(mbar k^2); concentration D = -s/((mbar/2) k^2);
   heat kappa_elastic = -(s - lambda/2)(d + 2)/(mbar k^2) (the single-gas form, exact for
   mechanically equivalent species) */
static PetscReal Coefficient(const ImmixMixture *mix, ImmixDSMCSpatialWave w, PetscReal k, PetscReal s, PetscReal lambda)
{
  const PetscReal g = 0.5 * mix->mbar * k * k;
  switch (w) {
  case IMMIX_DSMCS_SHEAR: return -(s + 0.5 * lambda) * mix->rho / g;
  case IMMIX_DSMCS_CONCENTRATION: return -s / g;
  case IMMIX_DSMCS_HEAT: return -(s - 0.5 * lambda) * (mix->d + 2) / (2 * g);
  default: return IMMIX_INF;
  }
}

/* SD.14: the single-gas heat coefficient of Coefficient() describes the isobaric wave only for an
   elastic gas of mechanically equivalent species.  With cooling (any alpha < 1) or unequal
   species the isobaric state is not one NS eigenvector: at k -> 0 it is a combination of the
   density (clustering) mode and the temperature mode (docs/dsmc_spatial.md sect. 5, heat wave
   at x1 = 0.2), so no coefficient is implied by the rate alone; the measured rate is kept */
static PetscBool HeatCoefficientDefined(const ImmixMixture *mix)
{
  for (PetscInt i = 0; i < mix->s; i++) {
    if (mix->m[i] != mix->m[0]) return PETSC_FALSE;
    for (PetscInt j = 0; j < mix->s; j++)
      if (mix->alpha[i][j] != 1) return PETSC_FALSE;
  }
  return PETSC_TRUE;
}

static const char *CoefName(ImmixDSMCSpatialWave w)
{
  return w == IMMIX_DSMCS_SHEAR ? "eta" : (w == IMMIX_DSMCS_CONCENTRATION ? "D" : "kappa_eff");
}

/* the hard-sphere theory of the collision model (-collision hard_spheres, -sonine_order M):
   HCS (T_i/T, lambda) and eta; the shear instability from the NS shear rate
   s(k) = -eta mbar k^2/(2 rho) - lambda/2 (SD.8 inverted): k_c^2 = -lambda rho/(eta mbar) */
typedef struct {
  PetscBool on, ok;
  PetscInt  M;
  PetscReal eta, lambda, T[IMMIX_MAXS], kc;
} HSTheory;

static PetscErrorCode HSTheoryCompute(ImmixCollision coll, const ImmixMixture *mix, HSTheory *hs)
{
  ImmixMultiHCS          hcs;
  ImmixMultiCoefficients coef;

  PetscFunctionBegin;
  PetscCall(PetscMemzero(hs, sizeof(*hs)));
  hs->on = PETSC_TRUE;
  PetscCall(ImmixCollisionGetSonineOrder(coll, &hs->M));
  PetscCall(ImmixCollisionHCS(coll, mix, &hcs));
  PetscCall(ImmixCollisionTransport(coll, mix, &coef));
  hs->lambda = hcs.lambda;
  for (PetscInt k = 0; k < mix->s; k++) hs->T[k] = hcs.T[k];
  hs->eta = coef.eta;
  hs->ok  = (PetscBool)(coef.visc_status == IMMIX_COEF_OK && coef.eta > 0);
  hs->kc  = hs->ok && hs->lambda < -1e-12 ? PetscSqrtReal(-hs->lambda * mix->rho / (hs->eta * mix->mbar)) : 0;
  PetscFunctionReturn(0);
}

static PetscReal ExactCoefficient(const ImmixDSMCSpatialTheory *th, const HSTheory *hs, ImmixDSMCSpatialWave w)
{
  if (hs->on) return hs->ok && w == IMMIX_DSMCS_SHEAR ? hs->eta : IMMIX_INF;
  if (!th->ok) return IMMIX_INF;
  switch (w) {
  case IMMIX_DSMCS_SHEAR: return th->tr.eta;
  case IMMIX_DSMCS_CONCENTRATION: return th->tr.D;
  case IMMIX_DSMCS_HEAT: return th->tr.kappa + th->tr.L; /* conductivity at fixed density (single gas: kappa + n L) */
  default: return IMMIX_INF;
  }
}

/* Boltzmann hydrodynamic mode of the wave at the box's k (immix spatial), where the HCS
   moments to the degree exist; inf otherwise */
static PetscErrorCode BoltzmannRates(const ImmixMixture *mix, const ImmixDSMCSpatialTheory *th, ImmixDSMCSpatialWave w, PetscInt degree, PetscInt nk, const PetscReal k[], PetscReal out[])
{
  ImmixSpatial       sp;
  ImmixSpatialHydro *hm;
  const char        *want = w == IMMIX_DSMCS_SHEAR ? "shear" : (w == IMMIX_DSMCS_CONCENTRATION ? "diffusion" : "temperature");
  PetscBool          exists;

  PetscFunctionBegin;
  for (PetscInt j = 0; j < nk; j++) out[j] = IMMIX_INF;
  if (!th->ok || w == IMMIX_DSMCS_NONE) PetscFunctionReturn(0);
  PetscCall(ImmixSpatialExists(mix, degree, &exists, NULL)); /* HCS moments of this degree (not only the fourth: near mu+- they stop at 4 or 6) */
  if (!exists) PetscFunctionReturn(0);
  PetscCall(ImmixSpatialCreate(PETSC_COMM_SELF, &sp));
  PetscCall(ImmixSpatialSetDegree(sp, degree));
  PetscCall(ImmixSpatialSetSector(sp, w == IMMIX_DSMCS_SHEAR ? IMMIX_SPATIAL_TRANSVERSE : IMMIX_SPATIAL_LONGITUDINAL));
  PetscCall(ImmixSpatialSetState(sp, mix));
  PetscCall(PetscMalloc1(nk, &hm));
  PetscCall(ImmixSpatialHydroModes(sp, nk, k, hm));
  for (PetscInt j = 0; j < nk; j++)
    for (PetscInt h = 0; h < hm[j].n; h++)
      if (!strcmp(hm[j].name[h], want) && PetscAbsReal(hm[j].im[h]) < 1e-12) out[j] = hm[j].re[h];
  PetscCall(PetscFree(hm));
  PetscCall(ImmixSpatialDestroy(&sp));
  PetscFunctionReturn(0);
}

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

/* lock: released by the caller on every path */
static PetscErrorCode Run(ImmixTable t, ImmixCollision coll, ImmixCheckpointLock *lock, PetscBool *interrupted)
{
  ImmixMixture           base, mix;
  ImmixDSMCSpatialParams par;
  ImmixDSMCSpatialTheory th;
  ImmixDSMCSpatialData   dat, dat2;
  Opts                   o = {2.0, 1.5, 20, 0.15, 0, 4, ""};
  PetscInt               degree = 4;
  char                   out[PETSC_MAX_PATH_LEN];
  PetscBool              help, unstable = PETSC_FALSE, fewppc, have2;
  PetscReal              rate[IMMIX_DSMCS_MAXMODES], err[IMMIX_DSMCS_MAXMODES], t1[IMMIX_DSMCS_MAXMODES], boltz[IMMIX_DSMCS_MAXMODES];
  PetscBool              okf[IMMIX_DSMCS_MAXMODES], nonlin[IMMIX_DSMCS_MAXMODES];
  PetscReal              Lc = IMMIX_INF, lam, grow_shear = 0, grow_long = 0;
  PetscBool              start_hcs = PETSC_TRUE, decompose = PETSC_FALSE;
  ImmixDSMCSpatialSwarmStats st;
  ImmixDSMCSpatialMigrate    migrate = IMMIX_DSMCS_MIGRATE_NEIGHBOUR;
  ImmixDSMCSpatialControl    ctl;
  HSTheory                   hs;
  PetscBool                  lchecked;
  PetscReal                  lam_exact;

  PetscFunctionBegin;
  PetscCall(PetscMemzero(&hs, sizeof(hs)));
  PetscCall(ImmixDSMCSpatialControlSetDefaults(&ctl));
  ctl.stop = ImmixCheckpointSignalFlag();
  PetscCall(ImmixMixtureSetDefaults(&base));
  PetscCall(ImmixMixtureSetContext(&base, ImmixAppContext()));
  PetscCall(ImmixMixtureSetFromOptions(&base));
  PetscCall(ImmixDSMCSpatialParamsSetDefaults(&par));
  PetscCall(ImmixDSMCSpatialParamsSetFromOptions(PETSC_COMM_WORLD, &par));
  PetscOptionsBegin(PETSC_COMM_WORLD, NULL, "immix dsmc-spatial: fits, flags, output", NULL);
  PetscCall(ImmixOptionsRealMacro("-dsmcs_fit_t0", "Start of the fit window, tau after the wave (kinetic transients)", 0, PETSC_FALSE, 1e9, &o.t0, NULL));
  PetscCall(ImmixOptionsRealMacro("-dsmcs_fit_decay", "The fit ends where the mean amplitude has decayed by exp(-decay) from the window start", 0, PETSC_TRUE, 20, &o.decay, NULL));
  PetscCall(ImmixOptionsRealMacro("-dsmcs_min_ppc", "Flag fewppc below this mean number of particles per cell", 0, PETSC_FALSE, 1e9, &o.min_ppc, NULL));
  PetscCall(ImmixOptionsRealMacro("-dsmcs_amp_max", "Flag nonlinear when A x modes exceeds this and no second amplitude is run", 0, PETSC_TRUE, 1, &o.amp_max, NULL));
  PetscCall(ImmixOptionsRealMacro("-dsmcs_amp2", "Second amplitude: the run is repeated with it (seeds shifted by replicas) and rates differing by > 3 sigma are flagged nonlinear (0: none)", 0, PETSC_FALSE, 1, &o.amp2, NULL));
  PetscCall(ImmixOptionsIntMacro("-dsmcs_boltz_degree", "Truncation degree of the Boltzmann modes (immix spatial)", 2, 8, &degree, NULL));
  PetscCall(PetscOptionsBool("-dsmcs_start_hcs", "Start from Maxwellians at the exact HCS partial temperatures T_i = p_i^* T/x_i (binary; else all T_i = T)", NULL, start_hcs, &start_hcs, NULL));
  PetscCall(PetscOptionsBool("-dsmcs_decompose", "Decompose the box over the MPI ranks (DMDA cells, DMSwarm particles; results identical for any number of ranks, other random streams than the default replica-per-rank run)", NULL, decompose, &decompose, NULL));
  PetscCall(PetscOptionsEnum("-dsmcs_migrate", "With -dsmcs_decompose: how particles change rank: neighbour (one message per neighbouring rank) or dmswarm (DMSwarmMigrate); the results are the same", NULL, ImmixDSMCSpatialMigrates, (PetscEnum)migrate, (PetscEnum *)&migrate, NULL));
  PetscCall(PetscOptionsString("-dsmcs_curves", "File for the replica-mean amplitudes vs tau", NULL, o.curves, o.curves, sizeof(o.curves), NULL));
  PetscCall(PetscOptionsString("-checkpoint", "Checkpoint file (rank k of a parallel run writes FILE.k; the -dsmcs_amp2 run FILE.amp2; FILE.lock, FILE.k.lock keep a second run off)", NULL, ctl.checkpoint, ctl.checkpoint, sizeof(ctl.checkpoint), NULL));
  PetscCall(ImmixOptionsRealMacro("-checkpoint_interval", "Seconds of wall time between checkpoints (also after each replica and on SIGINT/SIGTERM)", 0, PETSC_TRUE, 1e12, &ctl.interval, NULL));
  PetscCall(PetscOptionsString("-restart", "Continue from this checkpoint file (the simulation parameters must be those of the original run)", NULL, ctl.restart, ctl.restart, sizeof(ctl.restart), NULL));
  PetscCall(ImmixOptionsRealMacro("-dsmcs_interrupt_tau", "Testing: act as on SIGINT when the running replica reaches this tau (0: off)", 0, PETSC_FALSE, 1e12, &ctl.interrupt_tau, NULL));
  PetscOptionsEnd();
  { /* a folder given to -restart: named as -restart (it also becomes the -checkpoint file) */
    struct stat sb;
    PetscCheck(!(ctl.restart[0] && stat(ctl.restart, &sb) == 0 && S_ISDIR(sb.st_mode)), PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "option -restart: %s is a directory, not a checkpoint file", ctl.restart);
  }
  if (ctl.restart[0] && !ctl.checkpoint[0]) PetscCall(PetscStrncpy(ctl.checkpoint, ctl.restart, sizeof(ctl.checkpoint)));
  PetscCall(ImmixAppGetOutput(out, sizeof(out)));
  PetscCall(ImmixOptionsCheckUnused());
  PetscCall(ImmixAppHelpOnly(&help));
  if (help) PetscFunctionReturn(0);
  if (decompose) { /* the decomposed gas (spatial_dm.c) has the Maxwell and hard-sphere cell kernels, no checkpoints */
    const char *other = ctl.checkpoint[0] ? (ctl.restart[0] ? "-restart" : "-checkpoint") : ctl.interrupt_tau > 0 ? "-dsmcs_interrupt_tau" : NULL;
    PetscCheck(!other, PETSC_COMM_WORLD, PETSC_ERR_USER_INPUT, "option -dsmcs_decompose: not with %s (the decomposed gas has no checkpoint/restart yet)", other);
  }
  PetscCheck(!base.tracer, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "option -tracer: the DSMC simulates a finite mole fraction; give -x1");
  if (ctl.checkpoint[0]) { /* every rank or none holds its lock; a refusal names the file and the holder */
    LockStep ls = {ctl.checkpoint, lock};
    PetscCall(ImmixAppCollective(PETSC_COMM_WORLD, "dsmc-spatial", LockOne, &ls));
  }

  { /* the gas (two copies of z, u[d], dz, species; the cell index) and the cells (spatial.c), as immix dsmc estimates: refused before any allocation */
    const double d = (double)base.d, per = 2 * (3 * sizeof(double) + d * sizeof(double) + sizeof(int)) + sizeof(PetscInt), cell = 3 * sizeof(double) + 2 * sizeof(PetscInt);
    char         detail[256];
    PetscCall(PetscSNPrintf(detail, sizeof(detail), "%.0f bytes per particle x N = %.4g + %.0f bytes per cell x %.4g cells", per, (double)par.N, cell, (double)par.ncells));
    PetscCall(ImmixAppCheckResources("dsmc-spatial", per * (double)par.N + cell * (double)par.ncells + 1e6, detail, "-N or -dsmcs_cells", ((0.5 * (double)par.N + 2.0 * par.ncells / par.dt) * (double)(par.tau_equil + par.tau_run)) * (double)par.replicas * (o.amp2 > 0 ? 2 : 1))); /* collisions, plus every cell visited per step at the cost of about 2 */
  }
  PetscCall(ImmixDSMCSpatialRealisedMixture(&base, par.N, &mix));
  if (coll) { /* hard spheres: the Maxwell-model predictions do not apply */
    PetscCall(PetscMemzero(&th, sizeof(th)));
    PetscCall(HSTheoryCompute(coll, &mix, &hs));
    par.kernel = IMMIX_DSMC_KERNEL_HARD_SPHERES;
    if (hs.ok) {
      Lc       = hs.kc > 0 ? 2 * PETSC_PI / hs.kc : IMMIX_INF;
      unstable = (PetscBool)(par.L > Lc);
      grow_shear = -hs.eta * mix.mbar * PetscSqr(2 * PETSC_PI / par.L) / (2 * mix.rho) - 0.5 * hs.lambda;
    }
    if (start_hcs)
      for (PetscInt k = 0; k < mix.s; k++) par.T0[k] = hs.T[k];
  } else PetscCall(ImmixDSMCSpatialTheoryCompute(&mix, &th));
  lchecked  = (PetscBool)(th.ok || hs.ok);
  lam_exact = hs.on ? hs.lambda : (th.ok ? th.hcs.lambda : IMMIX_INF);
  if (th.ok) { /* SD.7: the box's longest wave k_1 = 2 pi/L must not grow (shear: L < 2 pi/k_c) */
    Lc = th.kc_shear > 0 ? 2 * PETSC_PI / th.kc_shear : IMMIX_INF;
    PetscCall(ImmixDSMCSpatialTheoryGrowth(&mix, &th, 2 * PETSC_PI / par.L, &grow_shear, &grow_long));
    unstable = (PetscBool)(par.L > Lc); /* longitudinal growth: a warning only (SD.7) */
  }
  if (th.ok && start_hcs) { /* start at the HCS partial temperatures T_i/T = p_i^* over x_i */
    par.T0[0] = th.hcs.p[0] / mix.x[0];
    par.T0[1] = th.hcs.p[1] / mix.x[1];
  }
  fewppc = (PetscBool)((PetscReal)par.N / par.ncells < o.min_ppc);

  if (decompose) PetscCall(ImmixDSMCSpatialRunDecomposed(PETSC_COMM_WORLD, &mix, &par, migrate, &dat, &st));
  else PetscCall(ImmixDSMCSpatialRunControlled(PETSC_COMM_WORLD, &mix, &par, &ctl, &dat));
  have2 = (PetscBool)(o.amp2 > 0 && par.wave != IMMIX_DSMCS_NONE && dat.complete);
  if (have2) {
    ImmixDSMCSpatialParams  p2 = par;
    ImmixDSMCSpatialControl c2 = ctl;
    p2.amp                     = o.amp2;
    p2.seed                    = par.seed + (unsigned long)par.replicas;
    if (decompose) PetscCall(ImmixDSMCSpatialRunDecomposed(PETSC_COMM_WORLD, &mix, &p2, migrate, &dat2, NULL));
    else {
      PetscCall(SecondRunControl(&ctl, &c2));
      PetscCall(ImmixDSMCSpatialRunControlled(PETSC_COMM_WORLD, &mix, &p2, &c2, &dat2));
    }
    if (!dat2.complete) { /* interrupted in the second run: its rates are not compared */
      dat.complete = PETSC_FALSE;
      dat.stop_tau = dat2.stop_tau;
      PetscCall(ImmixDSMCSpatialDataFree(&dat2));
      have2 = PETSC_FALSE;
    }
  }
  *interrupted = (PetscBool)!dat.complete;
  lam = dat.lambda_mean;
  for (PetscInt n = 0; n < dat.nmodes; n++) {
    PetscCall(ImmixDSMCSpatialFitRate(&dat, n, o.t0, o.decay, &rate[n], &err[n], &t1[n], &okf[n]));
    nonlin[n] = (PetscBool)(!have2 && par.amp * par.nmodes > o.amp_max);
    if (have2 && okf[n]) {
      PetscReal r2, e2, tt;
      PetscBool ok2;
      PetscCall(ImmixDSMCSpatialFitRate(&dat2, n, o.t0, o.decay, &r2, &e2, &tt, &ok2));
      nonlin[n] = (PetscBool)(!ok2 || PetscAbsReal(r2 - rate[n]) > 3 * PetscSqrtReal(err[n] * err[n] + e2 * e2));
      PetscCall(ImmixTableAddComment(t, "linearity: k = %.6g: rate %.6g +- %.2g at A = %g, %.6g +- %.2g at A = %g", (double)dat.k[n], (double)rate[n], (double)err[n], (double)par.amp, (double)r2, (double)e2, (double)o.amp2));
    }
  }
  PetscCall(BoltzmannRates(&mix, &th, par.wave, degree, dat.nmodes, dat.k, boltz));
  PetscCall(WriteCurves(o.curves, &dat, &mix, hs.on ? NULL : &th, par.wave, degree));

  PetscCall(ImmixAppTableHeader(t, "dsmc-spatial", &mix));
  PetscCall(ImmixTableAddComment(t, "simulation: N = %" PetscInt_FMT " (N1 = %" PetscInt_FMT "), %" PetscInt_FMT " cells, L = %g l, %" PetscInt_FMT " replicas (seeds %lu + r), h = %g, tau_equil %g, tau_run %g, wave %s, A = %g x %" PetscInt_FMT " harmonics, theta_tau %g%s", par.N, dat.Nk[0], par.ncells, (double)par.L, par.replicas, par.seed, (double)par.dt, (double)par.tau_equil, (double)par.tau_run, ImmixDSMCSpatialWaves[par.wave], (double)par.amp, par.nmodes, (double)par.theta_tau, par.fixed_rate ? ", FIXED RATE (check mode)" : ""));
  PetscCall(ImmixTableAddComment(t, "measured: lambda = %.8g +- %.2g (exact %.8g), %.4g collisions, rms(theta_c - 1) = %.3g", (double)dat.lambda_mean, (double)dat.lambda_err, (double)lam_exact, (double)dat.collisions, (double)dat.theta_sd));
  PetscCall(ImmixTableAddComment(t, "timing: %.3g s of wall time for this process's part, %.3g collisions/s per rank", (double)dat.seconds, (double)dat.collisions_per_second));
  if (decompose) { /* the last replica's layout and traffic (docs/dsmc_spatial.md sect. 9) */
    const double per = st.size > 1 && st.steps > 0 ? st.sent / st.steps / st.size : 0;
    PetscCall(ImmixTableAddComment(t, "decomposition: %d ranks, %" PetscInt_FMT "-%" PetscInt_FMT " cells per rank (DMDA), DMSwarm particles of %g bytes (fields), %.4g particles = %.4g bytes migrated per step per rank boundary (%s), %.3g of the step time in the migration and %.3g in the per-cell reductions (rank 0)", (int)st.size, st.cells_min, st.cells_max, st.bytes_fields, per, per * st.bytes_per_point, ImmixDSMCSpatialMigrates[migrate], st.seconds > 0 ? st.seconds_migrate / st.seconds : 0.0, st.seconds > 0 ? st.seconds_reduce / st.seconds : 0.0));
  }
  if (!dat.complete) PetscCall(ImmixTableAddComment(t, "INCOMPLETE: interrupted (tau %.6g of the running replica); the rows use the %" PetscInt_FMT " finished of %" PetscInt_FMT " replicas (flag incomplete)%s", (double)dat.stop_tau, dat.nrep, dat.nrep_total, ctl.checkpoint[0] ? "; continue with -restart" : "; no -checkpoint was given"));
  if (th.ok) {
    PetscCall(ImmixTableAddComment(t, "theory at the simulated x1 (%s HCS fourth moments): eta = %.8g, D = %.8g, D_self = %.8g (velocity correlation time %.4g), kappa + L = %.8g, D0 = %.8g; NS instability: k_c l = %.6g (shear), %.6g (longitudinal), critical box length L_c = %.6g l", th.cumulant == IMMIX_CUMULANT_EXACT ? "exact" : "Gaussian", (double)th.tr.eta, (double)th.tr.D, (double)(th.Dself_D0 * th.D0), (double)th.tcorr, (double)(th.tr.kappa + th.tr.L), (double)th.D0, (double)th.kc_shear, (double)th.kc_long, (double)Lc));
    if (th.kgrow_long > 0 || th.kgrow_shear > 0) PetscCall(ImmixTableAddComment(t, "note: the NS modes grow again for k l > %.4g (longitudinal) / %.4g (shear; 0: never): the NS heat mode with a positive k^2 coefficient, not an HCS instability (docs/dsmc_spatial.md SD.7)", (double)th.kgrow_long, (double)th.kgrow_shear));
  } else if (hs.on) {
    PetscCall(ImmixTableAddComment(t, "hard-sphere cell kernel (SD.12; tau = int nu_HS dt, nu_HS = n sigma_s^(d-1) sqrt(2T/m_s), l = v0/nu_HS); theory of -collision hard_spheres at Sonine order %" PetscInt_FMT ": lambda = %.8g, eta = %.8g (the exact column: eta only); NS shear instability k_c l = %.6g, critical box length L_c = %.6g l", hs.M, (double)hs.lambda, (double)hs.eta, (double)hs.kc, (double)Lc));
    if (!hs.ok) PetscCall(ImmixTableAddComment(t, "WARNING: the hard-sphere viscosity is not available at this state: the box L = %g l is not checked against the instability length (flag Lunchecked)", (double)par.L));
  } else {
    PetscCall(ImmixTableAddComment(t, "theory: not available here (s != 2 or a coefficient does not exist): exact columns inf"));
    PetscCall(ImmixTableAddComment(t, "WARNING: without the NS coefficients the instability length is unknown: the box L = %g l is not checked against it (flag Lunchecked)", (double)par.L));
  }
  if (unstable) PetscCall(ImmixTableAddComment(t, "WARNING: the box L = %g l is longer than the shear instability length %g l (NS growth rate at k_1 = 2 pi/L: %.4g): the HCS shears and clusters (flag unstable)", (double)par.L, (double)Lc, (double)grow_shear));
  if (th.ok && grow_long > 1e-12) PetscCall(ImmixTableAddComment(t, "WARNING: the longitudinal NS modes grow at k_1 = 2 pi/L (rate %.4g): a longitudinal instability if NS holds there; where the heat coefficients are large or negative (ordered phase, kappa + L = %.4g) this NS sector is not a reliable criterion (docs/dsmc_spatial.md SD.7)", (double)grow_long, (double)(th.tr.kappa + th.tr.L)));
  if (fewppc) { /* SD.10: E[theta^(3/2)] - 1 = 3/(4 d (N_c - 1)) for this step's estimate */
    const PetscReal ppc = (PetscReal)par.N / par.ncells, bias = ppc > 1 ? 3 / (4 * mix.d * (ppc - 1)) : IMMIX_INF;
    PetscCall(ImmixTableAddComment(t, "WARNING: %g particles per cell, below %g: the cell temperature estimate is noisy; this step's estimate would raise the local cooling rate by 3/(4 d (N_c - 1)) = %.3g%% (SD.10; -dsmcs_theta_tau %g smooths it) (flag fewppc)", (double)ppc, (double)o.min_ppc, (double)(100 * bias), (double)par.theta_tau));
  }
  if (have2) {
    PetscInt nnl = 0;
    for (PetscInt n = 0; n < dat.nmodes; n++) nnl += nonlin[n] ? 1 : 0;
    if (nnl) PetscCall(ImmixTableAddComment(t, "WARNING: the rates at A = %g and A = %g differ by more than 3 sigma (or the second has no fit) at %" PetscInt_FMT " of %" PetscInt_FMT " wave numbers: outside the linear regime (flag nonlinear)", (double)par.amp, (double)o.amp2, nnl, dat.nmodes));
  }
  if (!have2 && par.amp * par.nmodes > o.amp_max) PetscCall(ImmixTableAddComment(t, "WARNING: amplitude %g x %" PetscInt_FMT " above %g and not checked by -dsmcs_amp2 (flag nonlinear)", (double)par.amp, par.nmodes, (double)o.amp_max));
  PetscCall(ImmixTableAddComment(t, "Boltzmann modes: moments of degree <= %" PetscInt_FMT " (immix spatial; k l > 0.1 is not converged in the degree, docs/spatial.md sect. 5); boltz_response: the same hierarchy with the Hermite closure (X.11), evolved from the wave's initial moments (docs/dsmc_spatial.md, \"Boltzmann initial-value response\": its convergence in the degree)", degree));
  if (!hs.on) {
    PetscBool bex;
    PetscInt  steady;
    PetscCall(ImmixSpatialExists(&mix, degree, &bex, &steady));
    if (!bex) PetscCall(ImmixTableAddComment(t, "note: no Boltzmann hierarchy of degree %" PetscInt_FMT " here: the HCS moments are steady only up to degree %" PetscInt_FMT " (ordered phase or near mu+-): boltz_rate and boltz_response inf (-dsmcs_boltz_degree %" PetscInt_FMT " or less would exist)", degree, steady, steady + 1));
  }
  PetscCall(Columns(t));

  if (par.wave != IMMIX_DSMCS_NONE) {
    PetscReal x[IMMIX_DSMCS_MAXMODES], y[IMMIX_DSMCS_MAXMODES], wgt[IMMIX_DSMCS_MAXMODES];
    PetscInt        nfit = 0;
    PetscBool       anynl = PETSC_FALSE;
    const PetscBool coefok = (PetscBool)(par.wave != IMMIX_DSMCS_HEAT || HeatCoefficientDefined(&mix));
    if (!coefok) PetscCall(ImmixTableAddComment(t, "WARNING: heat wave in a cooling gas or a mixture of unequal species: the isobaric state is not one NS mode (it excites the density mode too, docs/dsmc_spatial.md sect. 5 and SD.14), so no kappa_eff is implied by the rate alone (value, exact, ns_value inf; flag nocoef); compare the measured rate with the NS response of the same observable, examples/ex6_ns_wave_response.c"));
    for (PetscInt n = 0; n < dat.nmodes; n++) {
      const PetscReal k = dat.k[n];
      PetscReal       ns, v, ve, nsr, bzr, ex = ExactCoefficient(&th, &hs, par.wave);
      char            flags[128] = "";
      if (hs.on) ns = hs.ok && par.wave == IMMIX_DSMCS_SHEAR ? -hs.eta * mix.mbar * k * k / (2 * mix.rho) - 0.5 * hs.lambda : IMMIX_INF; /* SD.8 inverted */
      else PetscCall(ImmixDSMCSpatialTheoryRate(&mix, &th, par.wave, k, &ns));
      v  = okf[n] && coefok ? Coefficient(&mix, par.wave, k, rate[n], lam) : IMMIX_INF;
      ve = okf[n] && coefok ? PetscAbsReal(Coefficient(&mix, par.wave, k, err[n], 0) - Coefficient(&mix, par.wave, k, 0, 0)) : IMMIX_INF;
      if (!coefok) ex = IMMIX_INF;
      if (unstable) PetscCall(PetscStrlcat(flags, "unstable,", sizeof(flags)));
      if (!lchecked) PetscCall(PetscStrlcat(flags, "Lunchecked,", sizeof(flags)));
      if (nonlin[n]) PetscCall(PetscStrlcat(flags, "nonlinear,", sizeof(flags)));
      if (fewppc) PetscCall(PetscStrlcat(flags, "fewppc,", sizeof(flags)));
      if (!okf[n]) PetscCall(PetscStrlcat(flags, "nofit,", sizeof(flags)));
      else if (t1[n] - o.t0 < 2) PetscCall(PetscStrlcat(flags, "shortfit,", sizeof(flags)));
      nsr = bzr = IMMIX_INF;
      if (okf[n] && !hs.on && th.ok) { /* the NS response over the samples of the DSMC's fit */
        PetscBool okr;
        PetscCall(ImmixDSMCSpatialTheoryResponseRate(&mix, &th, par.wave, k, dat.sample_dt, (PetscInt)llround(o.t0 / dat.sample_dt), (PetscInt)llround(t1[n] / dat.sample_dt), &nsr, &okr));
        if (!okr) nsr = IMMIX_INF;
      }
      if (okf[n] && !hs.on) { /* the Boltzmann response over the same samples (any s; inf where the hierarchy does not exist) */
        PetscBool okr;
        PetscCall(ImmixDSMCSpatialBoltzmannResponseRate(&mix, degree, par.wave, k, dat.sample_dt, (PetscInt)llround(o.t0 / dat.sample_dt), (PetscInt)llround(t1[n] / dat.sample_dt), &bzr, &okr));
        if (!okr) bzr = IMMIX_INF;
      }
      if (!coefok) PetscCall(PetscStrlcat(flags, "nocoef,", sizeof(flags)));
      if (!dat.complete) PetscCall(PetscStrlcat(flags, "incomplete,", sizeof(flags)));
      if (!flags[0]) PetscCall(PetscStrcpy(flags, "ok"));
      else flags[strlen(flags) - 1] = 0;
      anynl = (PetscBool)(anynl || nonlin[n]);
      PetscCall(ImmixTableBeginRow(t));
      PetscCall(ImmixAppSetStateValues(t, &mix));
      PetscCall(ImmixTableSetString(t, "wave", ImmixDSMCSpatialWaves[par.wave]));
      PetscCall(ImmixTableSetInt(t, "n", n + 1));
      PetscCall(ImmixTableSetReal(t, "k", k));
      PetscCall(ImmixTableSetReal(t, "rate", rate[n]));
      PetscCall(ImmixTableSetReal(t, "rate_err", err[n]));
      PetscCall(ImmixTableSetReal(t, "fit_end", t1[n]));
      PetscCall(ImmixTableSetReal(t, "ns_rate", ns));
      PetscCall(ImmixTableSetReal(t, "boltz_rate", boltz[n]));
      PetscCall(ImmixTableSetString(t, "coef", CoefName(par.wave)));
      PetscCall(ImmixTableSetReal(t, "value", v));
      PetscCall(ImmixTableSetReal(t, "value_err", ve));
      PetscCall(ImmixTableSetReal(t, "exact", ex));
      PetscCall(ImmixTableSetReal(t, "ns_value", PetscIsInfReal(ns) || !coefok ? IMMIX_INF : Coefficient(&mix, par.wave, k, ns, lam_exact)));
      PetscCall(ImmixTableSetReal(t, "D_self", par.wave == IMMIX_DSMCS_CONCENTRATION && th.ok ? th.Dself_D0 * th.D0 : IMMIX_INF));
      PetscCall(ImmixTableSetReal(t, "z_exact", okf[n] && !PetscIsInfReal(ex) && ve > 0 ? (v - ex) / ve : IMMIX_INF));
      PetscCall(ImmixTableSetString(t, "flags", flags));
      PetscCall(ImmixTableSetReal(t, "ns_response", nsr));
      PetscCall(ImmixTableSetReal(t, "dev_ns", !PetscIsInfReal(nsr) && err[n] > 0 ? (rate[n] - nsr) / err[n] : IMMIX_INF));
      PetscCall(ImmixTableSetReal(t, "boltz_response", bzr));
      PetscCall(ImmixTableSetReal(t, "dev_boltz", !PetscIsInfReal(bzr) && err[n] > 0 ? (rate[n] - bzr) / err[n] : IMMIX_INF));
      PetscCall(ImmixTableEndRow(t));
      if (okf[n] && coefok && ve > 0) {
        x[nfit]   = k * k;
        y[nfit]   = v;
        wgt[nfit] = 1 / (ve * ve);
        nfit++;
      }
    }
    if (nfit >= 2) { /* SD.9: value(k) = value(0) + c k^2, weighted least squares */
      double    c0, c1, c00, c01, c11, chi2, ex = ExactCoefficient(&th, &hs, par.wave);
      char      flags[128] = "";
      gsl_fit_wlinear(x, 1, wgt, 1, y, 1, (size_t)nfit, &c0, &c1, &c00, &c01, &c11, &chi2);
      if (unstable) PetscCall(PetscStrlcat(flags, "unstable,", sizeof(flags)));
      if (!lchecked) PetscCall(PetscStrlcat(flags, "Lunchecked,", sizeof(flags)));
      if (anynl) PetscCall(PetscStrlcat(flags, "nonlinear,", sizeof(flags)));
      if (fewppc) PetscCall(PetscStrlcat(flags, "fewppc,", sizeof(flags)));
      if (!dat.complete) PetscCall(PetscStrlcat(flags, "incomplete,", sizeof(flags)));
      if (!flags[0]) PetscCall(PetscStrcpy(flags, "ok"));
      else flags[strlen(flags) - 1] = 0;
      PetscCall(ImmixTableAddComment(t, "k -> 0: %s(k) = %.6g + (%.6g) k^2 from %" PetscInt_FMT " wave numbers, chi2 = %.3g", CoefName(par.wave), c0, c1, nfit, chi2));
      PetscCall(ImmixTableBeginRow(t));
      PetscCall(ImmixAppSetStateValues(t, &mix));
      PetscCall(ImmixTableSetString(t, "wave", ImmixDSMCSpatialWaves[par.wave]));
      PetscCall(ImmixTableSetInt(t, "n", 0));
      PetscCall(ImmixTableSetReal(t, "k", 0));
      PetscCall(ImmixTableSetReal(t, "rate", IMMIX_INF));
      PetscCall(ImmixTableSetReal(t, "rate_err", IMMIX_INF));
      PetscCall(ImmixTableSetReal(t, "fit_end", IMMIX_INF));
      PetscCall(ImmixTableSetReal(t, "ns_rate", IMMIX_INF));
      PetscCall(ImmixTableSetReal(t, "boltz_rate", IMMIX_INF));
      PetscCall(ImmixTableSetString(t, "coef", CoefName(par.wave)));
      PetscCall(ImmixTableSetReal(t, "value", c0));
      PetscCall(ImmixTableSetReal(t, "value_err", sqrt(c00)));
      PetscCall(ImmixTableSetReal(t, "exact", ex));
      PetscCall(ImmixTableSetReal(t, "ns_value", IMMIX_INF));
      PetscCall(ImmixTableSetReal(t, "D_self", par.wave == IMMIX_DSMCS_CONCENTRATION && th.ok ? th.Dself_D0 * th.D0 : IMMIX_INF));
      PetscCall(ImmixTableSetReal(t, "z_exact", !PetscIsInfReal(ex) && c00 > 0 ? (c0 - ex) / sqrt(c00) : IMMIX_INF));
      PetscCall(ImmixTableSetString(t, "flags", flags));
      PetscCall(ImmixTableSetReal(t, "ns_response", IMMIX_INF));
      PetscCall(ImmixTableSetReal(t, "dev_ns", IMMIX_INF));
      PetscCall(ImmixTableSetReal(t, "boltz_response", IMMIX_INF));
      PetscCall(ImmixTableSetReal(t, "dev_boltz", IMMIX_INF));
      PetscCall(ImmixTableEndRow(t));
    }
  }
  { /* tagged particles: <dz^2> = 2 (D_self/(nu l^2)) tau, nu l^2/D0 = 4/d (docs/dsmc.md) */
    /* hard spheres: D0 = d/(2 mbar) is the conversion nu l^2 = 2 T/(mbar nu) of any model (the IMM's D0 equals it) */
    PetscReal sl, se, D0 = th.ok ? th.D0 : (hs.on ? mix.d / (2 * mix.mbar) : ImmixTransportD0(&mix)), v, ve, ex = th.ok ? th.Dself_D0 * th.D0 : IMMIX_INF;
    PetscCall(ImmixDSMCSpatialMSDSlope(&dat, par.sample_dt, &sl, &se));
    v  = 2 * sl / mix.d * D0;
    ve = 2 * se / mix.d * D0;
    PetscCall(ImmixTableBeginRow(t));
    PetscCall(ImmixAppSetStateValues(t, &mix));
    PetscCall(ImmixTableSetString(t, "wave", "msd"));
    PetscCall(ImmixTableSetInt(t, "n", 0));
    PetscCall(ImmixTableSetReal(t, "k", 0));
    PetscCall(ImmixTableSetReal(t, "rate", IMMIX_INF));
    PetscCall(ImmixTableSetReal(t, "rate_err", IMMIX_INF));
    PetscCall(ImmixTableSetReal(t, "fit_end", IMMIX_INF));
    PetscCall(ImmixTableSetReal(t, "ns_rate", IMMIX_INF));
    PetscCall(ImmixTableSetReal(t, "boltz_rate", IMMIX_INF));
    PetscCall(ImmixTableSetString(t, "coef", "D_self"));
    PetscCall(ImmixTableSetReal(t, "value", v));
    PetscCall(ImmixTableSetReal(t, "value_err", ve));
    PetscCall(ImmixTableSetReal(t, "exact", ex));
    PetscCall(ImmixTableSetReal(t, "ns_value", IMMIX_INF));
    PetscCall(ImmixTableSetReal(t, "D_self", ex));
    PetscCall(ImmixTableSetReal(t, "z_exact", !PetscIsInfReal(ex) && !PetscIsInfReal(v) && ve > 0 ? (v - ex) / ve : IMMIX_INF));
    { /* the slope is diffusive only over lags >> the velocity correlation time */
      char fl[128] = "";
      if (par.wave == IMMIX_DSMCS_CONCENTRATION || par.wave == IMMIX_DSMCS_HEAT) PetscCall(PetscStrlcat(fl, "wave,", sizeof(fl)));
      if (th.ok && 0.5 * par.tau_run < 10 * th.tcorr) PetscCall(PetscStrlcat(fl, "shortMSD,", sizeof(fl)));
      if (unstable) PetscCall(PetscStrlcat(fl, "unstable,", sizeof(fl)));
      if (!lchecked) PetscCall(PetscStrlcat(fl, "Lunchecked,", sizeof(fl)));
      if (fewppc) PetscCall(PetscStrlcat(fl, "fewppc,", sizeof(fl)));
      if (!dat.complete) PetscCall(PetscStrlcat(fl, "incomplete,", sizeof(fl)));
      if (!fl[0]) PetscCall(PetscStrcpy(fl, "ok"));
      else fl[strlen(fl) - 1] = 0;
      PetscCall(ImmixTableSetString(t, "flags", fl));
    }
    PetscCall(ImmixTableSetReal(t, "ns_response", IMMIX_INF));
    PetscCall(ImmixTableSetReal(t, "dev_ns", IMMIX_INF));
    PetscCall(ImmixTableSetReal(t, "boltz_response", IMMIX_INF));
    PetscCall(ImmixTableSetReal(t, "dev_boltz", IMMIX_INF));
    PetscCall(ImmixTableEndRow(t));
  }
  PetscCall(ImmixDSMCSpatialDataFree(&dat));
  if (have2) PetscCall(ImmixDSMCSpatialDataFree(&dat2));
  PetscCall(ImmixTableWrite(t, out));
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
