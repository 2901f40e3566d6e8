#ifndef IMMIX_DSMC_SPATIAL_H
#define IMMIX_DSMC_SPATIAL_H
/*
   Spatially resolved DSMC of the inelastic Maxwell mixture (s species) in a periodic box
   resolved along one axis z (velocity component 0), the instrument that measures
   Navier-Stokes coefficients from the decay of small waves (docs/dsmc_spatial.md,
   equations "SD.n").

   Variables: the HCS's scaled ones.  Velocities are stored with the global temperature
   T = sum m u^2/(d N) = 1 (rescaled every step, total momentum removed); positions z in
   units of l = v0/nu_ref (v0 = sqrt(2T/mbar), nu_ref = A n sqrt(T) with the mean density and
   the global T: l is constant in the HCS); time tau in collisions per particle of the
   mean density and global temperature.  Streaming over a step h: dz = (u_z/v0) h phi,
   phi = expm1(y)/y, y = -lambda h/2 with lambda from the previous step (SD.1); collisions
   in each cell at the local plain-vanilla rate nu_c = A n_c sqrt(T_c), i.e.
   N_c (N_c - 1)/(2 Nbar_c) sqrt(theta_c) h pair collisions per step (SD.2; Nbar_c = N/ncells,
   theta_c = T_c/T the cell temperature, estimated from the cell's peculiar velocities and
   smoothed over theta_tau, SD.3), pairs uniform in the cell, the direct collision rule of
   seed eq. 2.4 with a_ij = ImmixMomentumFactor.  Hard-sphere cells (kernel = hard_spheres, SD.12): tau = int
   nu_HS dt, l = v0/nu_HS; candidates with a per-cell majorant 2 max|u - U_c| at the
   weighted-sampler rate of docs/dsmc_hard_spheres.md HSD.2-HSD.3, accepted with sigma_ij^(d-1)|g|
   over the majorant; no cell temperature enters.
*/
#include <immix/mixture.h>
#include <immix/collision.h>

typedef enum { IMMIX_DSMCS_SHEAR, IMMIX_DSMCS_CONCENTRATION, IMMIX_DSMCS_HEAT, IMMIX_DSMCS_NONE } ImmixDSMCSpatialWave;
extern const char *const ImmixDSMCSpatialWaves[];

#define IMMIX_DSMCS_MAXMODES 8

typedef struct {
  PetscInt             N;          /* particles                                              */
  PetscInt             ncells;     /* cells along z                                          */
  PetscReal            L;          /* box length, units l                                    */
  PetscInt             replicas;   /* independent replicas (>= 2: error bars)               */
  PetscReal            dt;         /* time step h, tau                                       */
  PetscReal            dt_run;     /* time step after the wave (0: dt); resolves fast decays   */
  PetscReal            tau_equil;  /* homogeneous relaxation before the wave is imposed     */
  PetscReal            tau_run;    /* observation of the decay                              */
  PetscReal            sample_dt;  /* interval of the Fourier samples                       */
  ImmixDSMCSpatialWave wave;
  PetscInt             nmodes;     /* harmonics n = 1..nmodes, k_n = 2 pi n/L, superposed    */
  PetscReal            amp;        /* amplitude of each harmonic (SD.4)                     */
  PetscReal            theta_tau;  /* smoothing time of the cell temperature (0: this step) */
  PetscBool            fixed_rate; /* cells collide at the mean rate (no n_c, theta_c): a check */
  ImmixDSMCKernel      kernel;     /* cell kernel: maxwell (SD.2) or hard_spheres (SD.12; tau = int nu_HS dt) */
  PetscReal            T0[IMMIX_MAXS]; /* initial Maxwellian T_k/T (0: all 1); e.g. the HCS values */
  unsigned long        seed;
} ImmixDSMCSpatialParams;

typedef struct {
  PetscInt   nsamp;      /* samples per replica (tau = j sample_dt after the wave, j = 0..nsamp-1) */
  PetscInt   nmodes, nrep;
  PetscReal  sample_dt;
  PetscReal  k[IMMIX_DSMCS_MAXMODES];
  PetscReal *amp;        /* [rep][mode][samp] Fourier amplitude of the observable (SD.5)     */
  PetscReal *msd;        /* [rep][samp] <dz^2> of species-1 particles since the wave (units l^2) */
  PetscReal *ff;         /* [rep][mode][samp] ballistic reference <cos(k_n c_z tau)>_1 (SD.11) */
  PetscReal  lambda[64]; /* per replica: cooling exponent over the run (first 64 replicas)   */
  PetscReal  lambda_mean, lambda_err;
  PetscReal  collisions;   /* total pair collisions (all replicas, all ranks)              */
  PetscReal  seconds;      /* wall time                                                     */
  PetscReal  collisions_per_second; /* per rank                                            */
  PetscReal  min_cell_mean; /* mean particles per cell, N/ncells                           */
  PetscReal  theta_sd;     /* rms of theta_c - 1 over cells (time averaged): estimator noise  */
  PetscInt   Nk[IMMIX_MAXS];
  PetscBool  complete;     /* every replica finished (false: interrupted; amp, msd, ff then hold the
                              nrep finished replicas of nrep_total)                             */
  PetscInt   nrep_total;   /* replicas asked for                                             */
  PetscReal  stop_tau;     /* interrupted: tau (since the start of its replica) of the latest replica running */
} ImmixDSMCSpatialData;

PetscErrorCode ImmixDSMCSpatialParamsSetDefaults(ImmixDSMCSpatialParams *);
/* -dsmcs_* options (PetscOptionsBegin/End, -help lists each) */
PetscErrorCode ImmixDSMCSpatialParamsSetFromOptions(MPI_Comm, ImmixDSMCSpatialParams *);
/* the mixture the simulation realises: x_k = N_k/N */
PetscErrorCode ImmixDSMCSpatialRealisedMixture(const ImmixMixture *, PetscInt N, ImmixMixture *);
/* all replicas, spread round-robin over the ranks of comm (results identical for any number
   of ranks: each replica has its own seed seed + r and its own slot); data->amp, ->msd
   allocated here, free with ImmixDSMCSpatialDataFree */
PetscErrorCode ImmixDSMCSpatialRun(MPI_Comm, const ImmixMixture *, const ImmixDSMCSpatialParams *, ImmixDSMCSpatialData *);
PetscErrorCode ImmixDSMCSpatialDataFree(ImmixDSMCSpatialData *);

/* ---- interrupted runs (docs/dsmc_spatial.md, "Checkpoints") ----
   A run with a checkpoint file writes the state of every replica slot of this rank (finished:
   its samples; running: its samples so far and the whole gas, generator included) to FILE
   (a run on P > 1 ranks: FILE.rank) at the start, every `interval` seconds, after each replica
   and when *stop becomes nonzero (a signal handler sets it); it then returns with
   data->complete = false.  A restart from such a file continues bit for bit: the results equal
   those of the uninterrupted run.  It refuses, in one line naming the quantity, a file written
   with other parameters (mixture, every ImmixDSMCSpatialParams field, replicas), another number of
   ranks, a truncated or corrupted file (length and FNV-1a checksum, ImmixDSMCStream). */
#include <signal.h>
typedef struct {
  char                   checkpoint[PETSC_MAX_PATH_LEN]; /* "" none                                   */
  char                   restart[PETSC_MAX_PATH_LEN];    /* "" none                                   */
  PetscReal              interval;      /* wall seconds between checkpoints                          */
  PetscReal              interrupt_tau; /* testing: stop as on a signal when a replica reaches this tau (0: off) */
  volatile sig_atomic_t *stop;          /* NULL or a flag set by a signal handler                     */
} ImmixDSMCSpatialControl;
PetscErrorCode ImmixDSMCSpatialControlSetDefaults(ImmixDSMCSpatialControl *);
PetscErrorCode ImmixDSMCSpatialRunControlled(MPI_Comm, const ImmixMixture *, const ImmixDSMCSpatialParams *, const ImmixDSMCSpatialControl *, ImmixDSMCSpatialData *);

/* exponential decay rate of the replica-mean amplitude of mode j: least-squares line through
   ln <a>(tau) over [t0, t1], t1 the first sample after t0 where <a> < <a>(t0) exp(-decay)
   (or the end); error by jackknife over the replicas (SD.6).  *ok = false when fewer than 3
   samples are usable (rate = inf). */
PetscErrorCode ImmixDSMCSpatialFitRate(const ImmixDSMCSpatialData *, PetscInt j, PetscReal t0, PetscReal decay, PetscReal *rate, PetscReal *err, PetscReal *t1, PetscBool *ok);
/* slope of the species-1 mean-square displacement over the second half of the run, mean and
   standard error over replicas, units l^2 per tau */
PetscErrorCode ImmixDSMCSpatialMSDSlope(const ImmixDSMCSpatialData *, PetscReal sample_dt, PetscReal *slope, PetscReal *err);

/* ---- the gas itself (one replica; used by the run and by the conservation tests) ---- */
typedef struct _p_ImmixDSMCSpatialGas *ImmixDSMCSpatialGas;
PetscErrorCode ImmixDSMCSpatialGasCreate(const ImmixMixture *, const ImmixDSMCSpatialParams *, unsigned long seed, ImmixDSMCSpatialGas *);
PetscErrorCode ImmixDSMCSpatialGasDestroy(ImmixDSMCSpatialGas *);
/* free streaming over h with the factor phi of SD.1 (lambda given; the hard-sphere cells of the
   next GasCollide last the physical time of this flight, SD.12) */
PetscErrorCode ImmixDSMCSpatialGasStream(ImmixDSMCSpatialGas, PetscReal h, PetscReal lambda);
/* sort into cells, cell temperatures, collisions of one step h (SD.2-SD.3); *ncoll: pairs */
PetscErrorCode ImmixDSMCSpatialGasCollide(ImmixDSMCSpatialGas, PetscReal h, PetscReal *ncoll);
/* remove the total momentum and rescale to T = 1; returns T before */
PetscErrorCode ImmixDSMCSpatialGasRescale(ImmixDSMCSpatialGas, PetscReal *T);
/* one step of the run: stream with *lambda (the previous step's), collide, rescale; *lambda =
   log(T)/h of this step, *ncoll += its pairs.  The passes are fused (docs/dsmc_spatial.md
   SD.P1); the numbers are those of GasStream, GasCollide, GasRescale called in turn */
PetscErrorCode ImmixDSMCSpatialGasStep(ImmixDSMCSpatialGas, PetscReal h, PetscReal *lambda, PetscReal *ncoll);
/* total mass, momentum (d components), kinetic energy sum m u^2/2, and the energy the
   collisions dissipated so far (sum of -(m_i m_j/(2(m_i+m_j)))(1-alpha^2)(sigma.g)^2) */
PetscErrorCode ImmixDSMCSpatialGasTotals(ImmixDSMCSpatialGas, PetscReal *M, PetscReal P[], PetscReal *E, PetscReal *Elost);
/* impose the wave of the parameters (SD.4) */
PetscErrorCode ImmixDSMCSpatialGasImposeWave(ImmixDSMCSpatialGas);
/* positions of particle p (z in [0, L)), for the tests */
PetscErrorCode ImmixDSMCSpatialGasGetParticle(ImmixDSMCSpatialGas, PetscInt p, PetscReal *z, PetscReal u[], PetscInt *species);


/* the theory's predictions for these runs: immix/compare.h (ImmixDSMCSpatialTheory) */

#endif
