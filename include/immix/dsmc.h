#ifndef IMMIX_DSMC_H
#define IMMIX_DSMC_H
/*
   Direct simulation Monte Carlo of the spatially homogeneous Boltzmann equation of a
   binary inelastic Maxwell mixture (plain vanilla rates omega_ij = x_j nu, seed eq. 2.21).
   The algorithm, the MSD/VACF relations to D/D0 and the error bars: docs/dsmc.md.

   - N particles, N1 = round(x1 N) impurities (indices 0..N1-1 are species 1).
   - Each collision picks a pair uniformly among all N particles (this realises
     omega_ij = x_j nu) and advances tau by 2/N (N/2 pair collisions per unit tau).
   - Collision rule (seed eq. 2.4, direct form):
       v_i' = v_i - mu_ji (1+alpha_ij)(sigma.g) sigma,  v_j' = v_j + mu_ij (1+alpha_ij)(sigma.g) sigma
     with sigma uniform on the unit sphere; energy change
       Delta E = -(m_i m_j / (2 (m_i+m_j))) (1 - alpha_ij^2) (sigma.g)^2.
   - Velocities are stored in arbitrary units u; the scaled velocity is c = u / v0_u with
     v0 = sqrt(2T/mbar) measured from the total energy (zero total momentum).
   - Random numbers: one gsl_rng (default taus2), 32-bit draws converted here.
   One ImmixDSMC object is one replica; replicas, MPI and the table live in app_dsmc.c.
*/
#include <petscsys.h>
#include <stdint.h>
#include <stdio.h>
#include <immix/mixture.h>

/* moments accumulated per sampling block (index into a block's moment record) */
enum {
  IMMIX_DSMC_M_T1,     /* sum of T1/T over impurity samples                  */
  IMMIX_DSMC_M_T2,     /* sum of T2/T                                        */
  IMMIX_DSMC_M_E1E,    /* sum of E1/E = N1 T1 / (N T)                        */
  IMMIX_DSMC_M_L41,    /* sum of Lambda4^(1) = x1 <c^4>_1 (c = V/v0)         */
  IMMIX_DSMC_M_NIMP,   /* number of impurity samples                          */
  IMMIX_DSMC_M_L42,    /* sum of Lambda4^(2) = x2 <c^4>_2 over full samples   */
  IMMIX_DSMC_M_NFULL,  /* number of full samples                              */
  IMMIX_DSMC_M_LNE,    /* sum of ln(E(t+dt)/E(t)) between impurity samples    */
  IMMIX_DSMC_M_DTAU,   /* the matching sum of dt (so lambda = LNE / DTAU)     */
  /* windowed ensemble (annealed) estimators (docs/dsmc.md, "Two estimators"): for a window
     [t - s, t] ending at an impurity sample, w_s = E_true(t)/E_true(t - s) exp(-lambda_ref s)
     (E_true: the unscaled total energy, lambda_ref: eq. 3.7 at N1/N); sums of            */
  IMMIX_DSMC_M_WS,     /*   w_s                                               */
  IMMIX_DSMC_M_WSE1,   /*   w_s E1/E(t)                                       */
  IMMIX_DSMC_M_WSSQ,   /*   w_s^2 (the weights' spread)                       */
  IMMIX_DSMC_M_NWS,    /*   number of windows of length s                     */
  IMMIX_DSMC_M_W2S,    /*   w_2s (windows of length 2 s)                      */
  IMMIX_DSMC_M_NW2S,   /*   number of windows of length 2 s                   */
  IMMIX_DSMC_NMOM
};

typedef struct {
  PetscInt      N;           /* number of particles                                       */
  PetscReal     tau_equil;   /* equilibration length (tau)                                */
  PetscReal     tau_sample;  /* sampling length (tau)                                     */
  PetscReal     sample_dt;   /* interval of impurity samples (T1, Lambda4^(1))            */
  PetscReal     full_dt;     /* interval of full samples (Lambda4^(2), O(N) each)         */
  PetscReal     rescale_dt;  /* interval of rescaling and momentum removal                */
  PetscReal     lag_max;     /* longest lag of MSD/VACF (tau)                             */
  PetscInt      nlag;        /* number of lag steps in [0, lag_max]                       */
  PetscInt      ntrack;      /* impurities whose displacement is followed (<= N1)          */
  PetscInt      nblocks;     /* sampling blocks (batch means and relaxation check)        */
  PetscReal     ens_window;  /* window s (tau) of the ensemble estimators; <= 0: auto =
                                min(5/|lambda1^(0) - lambda2^(0)|, tau_sample/4)            */
  unsigned long seed;        /* base seed; replica r uses a hash of (seed, r)             */
  char          rng[32];     /* GSL generator name: taus2 (default), taus113, mt19937     */
} ImmixDSMCParams;

typedef struct _p_ImmixDSMC *ImmixDSMC;

PetscErrorCode ImmixDSMCParamsSetDefaults(ImmixDSMCParams *);
/* number of impurities round(x1 N); the command refuses N1 < 1 */
PetscInt       ImmixDSMCImpurities(const ImmixMixture *, PetscInt N);
/* doubles in the result record of one replica (blocks x (moments + msd/vacf/count per lag)) */
PetscInt       ImmixDSMCResultSize(const ImmixDSMCParams *);
/* seed actually given to gsl_rng_set for replica r (a 64-bit mix of seed and r) */
unsigned long  ImmixDSMCReplicaSeed(unsigned long seed, PetscInt replica);

PetscErrorCode ImmixDSMCCreate(const ImmixMixture *, const ImmixDSMCParams *, PetscInt replica, ImmixDSMC *);
PetscErrorCode ImmixDSMCDestroy(ImmixDSMC *);
/* advance by at most maxcoll collisions (all events are placed by collision count, so how a run
   is chopped into calls never changes its trajectory); *done when equilibration and sampling
   are complete */
PetscErrorCode ImmixDSMCRun(ImmixDSMC, uint64_t maxcoll, PetscBool *done);
PetscErrorCode ImmixDSMCGetProgress(ImmixDSMC, uint64_t *ncoll, uint64_t *ntotal, PetscBool *sampling);
/* copy the accumulated result record (ImmixDSMCResultSize doubles) */
PetscErrorCode ImmixDSMCGetResult(ImmixDSMC, double res[]);
/* Checkpoint streams: sequential binary I/O on a FILE with a running 64-bit checksum
   (FNV-1a over 64-bit words, then the byte count).  Every fwrite/fread is checked; a failed
   write is a one-line PETSC_ERR_FILE_OPEN error naming the file and strerror(errno), a short
   read a one-line PETSC_ERR_USER_INPUT error. */
typedef struct {
  FILE         *fp;
  const char   *name;   /* for messages                                */
  uint64_t      hash;   /* FNV-1a state over the complete 64-bit words */
  uint64_t      nbytes; /* bytes through the stream                    */
  unsigned char tail[8];
  int           ntail;
} ImmixDSMCStream;
PetscErrorCode ImmixDSMCStreamInit(ImmixDSMCStream *, FILE *, const char name[]);
PetscErrorCode ImmixDSMCStreamWrite(ImmixDSMCStream *, const void *, size_t);
PetscErrorCode ImmixDSMCStreamRead(ImmixDSMCStream *, void *, size_t);
void           ImmixDSMCStreamHash(ImmixDSMCStream *, const void *, size_t); /* no I/O */
uint64_t       ImmixDSMCStreamChecksum(const ImmixDSMCStream *);
typedef PetscErrorCode (*ImmixDSMCStreamBodyFn)(void *ctx, ImmixDSMCStream *);
/* magic[32], length, body(ctx, stream), checksum; length patched last; fflush + fsync */
PetscErrorCode ImmixDSMCStreamWriteFramed(FILE *, const char name[], const char magic[32], ImmixDSMCStreamBodyFn body, void *ctx);

/* binary state (everything needed to continue bit for bit).  Load refuses, naming the
   quantity, a state written with other parameters (N, N1, d, seed, mu, x1, alphas, replica,
   tau lengths, sampling intervals, lag and block layout, generator) */
PetscErrorCode ImmixDSMCSave(ImmixDSMC, ImmixDSMCStream *);
PetscErrorCode ImmixDSMCLoad(const ImmixMixture *, const ImmixDSMCParams *, PetscInt replica, ImmixDSMCStream *, ImmixDSMC *);
/* memory one replica allocates (bytes), for the up-front estimate of the command */
PetscErrorCode ImmixDSMCMemory(const ImmixMixture *, const ImmixDSMCParams *, double *bytes);

/* the running replica's time tau, ln(E_true(tau)/E_true(0)) of its unscaled total energy (the
   product of all rescaling factors; E_true(0) is the same for every replica of this N) and
   E1/E now */
PetscErrorCode ImmixDSMCGetEnergies(ImmixDSMC, double *tau, double *lnE, double *E1_E);
/* impurity energies e_i = (m1 |u_i|^2/2)/((d/2) T), i < N1 (mean over impurities: T1/T;
   sum / N: E1/E) */
PetscErrorCode ImmixDSMCGetImpurityEnergies(ImmixDSMC, double e[]);

/* low level, for tests: one collision of particles i, j with direction sigma; returns the
   energy change computed from the stored velocities (before - after, direct sums) and
   the change of total momentum (max over components) */
PetscErrorCode ImmixDSMCCollide(ImmixDSMC, PetscInt i, PetscInt j, const double sigma[], double *dE_direct, double *dE_formula, double *dP);
PetscErrorCode ImmixDSMCGetTotals(ImmixDSMC, double *E, double P[], double *Pscale);
/* time-critical loop without physics: draws the same random numbers and touches the same
   memory (the bound of docs/dsmc.md); returns a checksum so it is not optimised away */
PetscErrorCode ImmixDSMCBoundLoop(ImmixDSMC, uint64_t ncoll, double *checksum);

/* statistics of a set of result records */
typedef struct {
  PetscInt  nunits;        /* replicas (R >= 2) or blocks of the single replica (R = 1)  */
  PetscBool by_replicas;
  PetscReal gamma, gamma_err, E1_E, E1_E_err, T1, T1_err, Lambda4[2], Lambda4_err[2];
  PetscReal lambda, lambda_err;        /* measured cooling exponent d ln T / d tau        */
  PetscReal D_msd, D_msd_err;          /* D/D0 from the mean-square displacement           */
  PetscReal D_vacf, D_vacf_err;        /* D/D0 from the velocity autocorrelation           */
  PetscReal drift_z;                   /* (second half - first half) of T1/T in sigma units */
  PetscReal drift_L4_z;                /* same for Lambda4^(1)                             */
  PetscReal drift_p, drift_L4_p;       /* two-sided p-values of these (Student t, n-1 dof)  */
  PetscBool have_D;                    /* MSD/VACF were sampled (ntrack >= 1)              */
  /* windowed ensemble (annealed) estimators (docs/dsmc.md, "Two estimators"), per unit, then
     mean and standard error over the units like the others */
  PetscBool have_ens;
  PetscReal E1_E_ens, E1_E_ens_err;     /* sum w_s E1/E / sum w_s                               */
  PetscReal lambda_ens, lambda_ens_err; /* lambda_ref + [ln <w_2s> - ln <w_s>]/s                 */
  PetscReal ens_eff;                    /* (sum w_s)^2/(n sum w_s^2) over all n windows: the fraction that carries the weight */
  PetscReal ens_window;                 /* s (tau)                                              */
} ImmixDSMCStats;

PetscErrorCode ImmixDSMCStatistics(const ImmixMixture *, const ImmixDSMCParams *, PetscInt nrep, const double *results, ImmixDSMCStats *);
/* per-unit D/D0 estimators from one record's (or one block's) lag arrays */
PetscErrorCode ImmixDSMCDiffusion(const ImmixMixture *, const ImmixDSMCParams *, const double msd[], const double vacf[], const double cnt[], double *D_msd, double *D_vacf);

/* the exact self-diffusion coefficient that the MSD measures, and the impurity velocity
   correlation time that sets the lags: ImmixTransportSelfDiffusion (transport.h) */

#endif
