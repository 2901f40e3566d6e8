#ifndef IMMIX_DSMC_MULTI_H
#define IMMIX_DSMC_MULTI_H
/*
   DSMC of the homogeneous cooling state of a mixture of s species (the independent check
   of immix/multi.h).  N particles, species in contiguous blocks of N_k = round(x_k N)
   (the last species takes the rounding); pairs drawn uniformly (omega_ij = x_j nu, seed
   eq. 2.21), N/2 pair collisions per unit tau; the direct collision rule of seed eq. 2.4
   with sigma uniform on the sphere; velocities rescaled to T = 1 (scaled variables) and
   total momentum removed every rescale_dt.  Measured per replica as time averages over
   the sampling stage: T_k/T, Lambda4_k = x_k <V^4>_k/v0^4 (v0^2 = 2T/mbar), and the
   cooling exponent lambda = d ln T/d tau from the energy lost between rescalings.
   Error bars: standard errors over independent replicas (seeds seed + r).

   Two collision kernels (ImmixDSMCMultiParams.kernel):
     IMMIX_DSMC_KERNEL_MAXWELL       the inelastic Maxwell model above; time unit 1/nu
     IMMIX_DSMC_KERNEL_HARD_SPHERES  inelastic hard spheres / disks (d >= 2), diameters
       sigma_ij of the mixture: a pair collides at the rate sigma_ij^(d-1) |g.sigma|/V with
       sigma distributed over the sphere in proportion to |g.sigma| (the rule is even in
       sigma); pairs are drawn per species pair through a majorant that is a strict upper
       bound (sigma_ij^(d-1) (vmax_i + vmax_j), vmax_k >= every speed of species k) with
       acceptance-rejection; the same collision rule; time unit 1/nu_HS, nu_HS = n
       sigma_s^(d-1) sqrt(2 T/m_s) (immix/collision.h), so lambda = -zeta*.
       docs/dsmc_hard_spheres.md (labels HSD.n).
*/
#include <immix/mixture.h>
#include <immix/collision.h> /* ImmixDSMCKernel: the collision model supplies it (ImmixCollisionGetDSMCKernel) */
#include <immix/usf.h>       /* ImmixUSFProtocol, ImmixUSFTensor */


/* the direction sampler of the hard-sphere kernel */
typedef enum {
  IMMIX_DSMC_HS_SIGMA_WEIGHTED = 0, /* accept the pair with sigma_ij^(d-1)|g|/majorant, then
                                       draw sigma with density ∝ |g.sigma| (HSD.3; default) */
  IMMIX_DSMC_HS_SIGMA_UNIFORM  = 1  /* sigma uniform on the sphere, accept with
                                       sigma_ij^(d-1)|g.sigma|/majorant (HSD.2; reference)   */
} ImmixDSMCHSSigma;

typedef struct {
  PetscInt      N;          /* particles                                   */
  PetscInt      replicas;   /* independent replicas (>= 2 for error bars)  */
  PetscReal     tau_equil;  /* equilibration, collisions per particle      */
  PetscReal     tau_sample; /* sampling                                    */
  PetscReal     sample_dt;  /* interval of samples and rescalings (tau)    */
  unsigned long seed;
  ImmixDSMCKernel  kernel;    /* default maxwell                                         */
  ImmixDSMCHSSigma hs_sigma;  /* hard spheres: direction sampler (default weighted)       */
  PetscReal     msd_window;   /* hard spheres: > 0 measures the mean-square displacement
                                 over windows of this length (tau), origins restarted at
                                 each window; 0 = off                                    */
  PetscBool     check;        /* hard spheres: check every collision (momentum, energy
                                 loss formula, majorant); slow, for tests                */
  MPI_Comm      comm;         /* the replicas are spread over its ranks (replica r on rank
                                 r mod size, seed + r): the statistics do not depend on the
                                 number of ranks, bit for bit; every rank gets them.
                                 Default PETSC_COMM_SELF                                 */
} ImmixDSMCMultiParams;

typedef struct {
  PetscInt  s, nrep, Nk[IMMIX_MAXS];
  PetscReal T[IMMIX_MAXS], T_err[IMMIX_MAXS];
  PetscReal Lambda4[IMMIX_MAXS], Lambda4_err[IMMIX_MAXS];
  PetscReal lambda, lambda_err;       /* d ln T/d tau (hard spheres: = -zeta*, tau in 1/nu_HS) */
  PetscReal collisions_per_second;    /* accepted collisions per wall-clock second (all stages) */
  /* fourth cumulants a2_k = d <V^4>_k/((d+2) <V^2>_k^2) - 1 (ratio of the time averages, per replica) */
  PetscReal a2[IMMIX_MAXS], a2_err[IMMIX_MAXS];
  /* accepted collisions per particle per unit tau during sampling */
  PetscReal rate, rate_err;
  /* hard spheres: the collisional pressure p_c/(nT) from the virial of the collisions, the
     sum over collisions of sigma_ij m_ij (1+alpha_ij) |g.sigma| per d V T and unit time
     (docs/enskog.md E.3: the Enskog collisional transfer of the homogeneous state, no positions
     needed); 0 at phi = 0 */
  PetscReal pc, pc_err;
  /* hard spheres with msd_window > 0: D_k = slope of <|Delta r|^2>_k in tau / (2 d), lengths in
     units l = 1/(n sigma_s^(d-1)), i.e. D_k/(n sigma_s^(d-1))^-2/nu_HS (HSD.8); else 0 */
  PetscReal D[IMMIX_MAXS], D_err[IMMIX_MAXS];
  /* hard-sphere majorant bookkeeping, summed over replicas and all stages */
  double    candidates, accepted;     /* pairs tried, collisions done                          */
  double    exceeded;                 /* candidates whose weight exceeded the majorant (0 by
                                         construction; counted, not assumed)                  */
  double    majorant_raised;          /* raises of a species' speed bound after a collision   */
  /* check = true: largest |Delta P|/(m_i |v_p| + m_j |v_q|) and |Delta E - formula|/E_pair over
     all collisions, and the largest relative excess of a speed over its bound at a rescaling (0 expected) */
  PetscReal check_momentum, check_energy, check_bound;
} ImmixDSMCMultiStats;

PetscErrorCode ImmixDSMCMultiParamsSetDefaults(ImmixDSMCMultiParams *);
/* the mixture the simulation realises: x_k = N_k/N */
/* particles per species: N_k = round(x_k N), the last species takes the rounding (an error
   when a species with x_k > 0 gets none) */
PetscErrorCode ImmixDSMCMultiSpeciesCounts(const ImmixMixture *, PetscInt N, PetscInt Nk[]);
PetscErrorCode ImmixDSMCMultiRealisedMixture(const ImmixMixture *, PetscInt N, ImmixMixture *);
PetscErrorCode ImmixDSMCMultiRun(const ImmixMixture *, const ImmixDSMCMultiParams *, ImmixDSMCMultiStats *);

/*
   Uniform shear flow (docs/dsmc_usf.md, USF.7): after tau_equil of the HCS (rescaled every
   sample_dt), the Maxwell kernel is run for shear.tau more with, every shear step h =
   shear.dt, the Strang split  collide h/2 | V_x -= a*(tau) h V_y for every particle | collide
   h/2,  where a* = a0 (T/T(0))^(-q) (q = 1/2 physical, 0 reduced protocol) from the true
   temperature of the replica (the scaled energy at the midpoint times the product of the
   rescaling factors: the rescalings change the velocity unit, not a*).  Every sample_dt the
   momentum is removed and T rescaled to 1 (both commute with the linear shear map, which
   conserves a zero total momentum), then P_i,ab/p are sampled.  Per sample k (tau = k
   sample_dt, k = 0..n-1): means and standard errors over the replicas of per-replica values.

   Hard-sphere kernel (ESMC, docs/enskog.md part 3, ES.1-ES.5), any packing fraction mix->phi:
   the same Strang split with the hard-sphere clock (tau in 1/nu_HS, nu_HS = n sigma_s^(d-1)
   sqrt(2T/m_s), no chi; a* = a/nu_HS(T)), HCS equilibration with the weighted sampler, then
   collisions with k uniform over the whole sphere accepted with (g.k)/G, where the relative
   velocity is shifted by the flow at the partner's contact point, g = V_p - V_q - a sigma_ij k_y x
   (partner at r + sigma_ij k; rate chi_ij sigma_ij^(d-1) (g.k) Theta(g.k); majorant
   vmax_i + vmax_j + a sigma_ij/2).  Pressures in units of the kinetic pressure nT: Pxy and eta
   are kinetic + collisional (P^c_xy from the impulses of the collisions, ES.3, time averaged over
   the interval before each sample); eta in units nT/nu_HS (immix transport's units).  The
   tensors P and shares p are the kinetic ones.  The step count checks of the Maxwell kernel
   (whole numbers of collisions per step) do not apply.
*/
typedef struct {
  PetscReal        a0;       /* a*(0) > 0                                  */
  ImmixUSFProtocol protocol; /* default physical                          */
  PetscReal        dt;       /* shear step h (tau), default 0.05           */
  PetscReal        tau;      /* length of the sheared stage                */
  PetscReal        window[2];/* [w0, w1]: per-replica average of eta_usf over the samples in it
                                (w1 <= w0: no window)                       */
} ImmixDSMCMultiShear;

typedef struct {
  PetscInt   n, s, d, nrep, Nk[IMMIX_MAXS];
  PetscReal *tau;                        /* n: times since the shear started                    */
  PetscReal *T, *T_err;                  /* T/T(0)                                               */
  PetscReal *astar, *astar_err;          /* a*(tau) of the replica                               */
  PetscReal *Pxy, *Pxy_err;              /* sum_i P_i,xy/p                                       */
  PetscReal *eta, *eta_err;              /* eta_usf = -P*_xy/a* (units p/nu(T)), USF.3           */
  ImmixUSFTensor *P, *P_err;             /* n x s: P_i,ab/p                                      */
  PetscReal *p, *p_err;                  /* n x s: trace shares tr P_i/(d p)                      */
  PetscInt   nwin;                       /* samples in the window (0: none)                        */
  PetscReal  eta_win, eta_win_err;       /* mean and standard error over the replicas of the
                                            per-replica window average of eta_usf               */
  PetscReal  collisions_per_second;
  /* hard spheres (zero for the Maxwell kernel): per sample, the collisional shear stress
     P^c_xy/(nT) and eta_c = -P^c_xy/(nT a*) (ES.3, ES.5: averages over the interval before the
     sample; 0 at tau = 0), the collisional pressure p_c/(nT) (E.5 over the same interval; at
     tau = 0 the last HCS interval), the kinetic eta_k = -P^k_xy/(nT a*) (eta = eta_k + eta_c) and
     P^k_xy/(nT) (Pxy = P^k_xy + P^c_xy) */
  PetscReal *Pxy_c, *Pxy_c_err, *eta_c, *eta_c_err, *pc, *pc_err, *eta_k, *eta_k_err, *Pxy_k, *Pxy_k_err;
  /* hard spheres: window averages of eta_k, eta_c, a*, p_c (as eta_win) */
  PetscReal  eta_k_win, eta_k_win_err, eta_c_win, eta_c_win_err, astar_win, astar_win_err, pc_win, pc_win_err;
  /* hard spheres: the bookkeeping of ImmixDSMCMultiStats over all replicas (exceeded: candidates
     with g.k above the majorant, ES.2; the checks with par->check, the energy one against the
     loss formula with the work of the shifted impulse, ES.4) */
  double     candidates, accepted, exceeded;
  PetscReal  check_momentum, check_energy, check_bound;
} ImmixDSMCMultiShearResult;

PetscErrorCode ImmixDSMCMultiShearRun(const ImmixMixture *, const ImmixDSMCMultiParams *, const ImmixDSMCMultiShear *, ImmixDSMCMultiShearResult *);
PetscErrorCode ImmixDSMCMultiShearResultDestroy(ImmixDSMCMultiShearResult *);
/* whether tau lies in the window of sh (the samples eta_win averages) */
PetscBool      ImmixDSMCMultiShearInWindow(const ImmixDSMCMultiShear *, PetscReal tau);
/* the mean of v[0..res->n) over the window's samples (e.g. an exact evolution or a theory column) */
PetscErrorCode ImmixDSMCMultiShearWindowMean(const ImmixDSMCMultiShear *, const ImmixDSMCMultiShearResult *, const PetscReal v[], PetscReal *mean);

#endif
