#ifndef IMMIX_DSMC_SPATIALIMPL_H
#define IMMIX_DSMC_SPATIALIMPL_H
/*
   Private: the pieces of the spatially resolved DSMC (src/dsmc/spatial.c) that act on one
   cell's particle list or on one particle, shared by the single-rank gas (spatial.c) and the
   gas decomposed over MPI ranks (spatial_dm.c, docs/dsmc_spatial.md sect. 9).  A cell's list
   is n particles with velocities u[n d] (row-major) and species spc[n]; the random numbers
   come from the gsl_rng passed in, in the order documented at each function, so that the
   single-rank results are those of the code before the factoring.
*/
#include <immix/dsmc_spatial.h>
#include <gsl/gsl_rng.h>
#include <stdint.h>

/* the collision rule of seed eq. 2.4 for the pair (i, j): a[i][j] = ImmixMomentumFactor
   (mu_ji (1 + alpha_ij)), loss[i][j] = (m_i m_j/(2(m_i + m_j)))(1 - alpha_ij^2), masses m */
typedef struct {
  PetscInt d, s;
  double   m[IMMIX_MAXS], a[IMMIX_MAXS][IMMIX_MAXS], loss[IMMIX_MAXS][IMMIX_MAXS];
} ImmixDSMCSpatialRule;
void ImmixDSMCSpatialRuleSet(const ImmixMixture *, ImmixDSMCSpatialRule *);

/* SD.3: theta_c = sum m (u - U_c)^2/(d (N_c - 1)) with the cell's mass-weighted mean U_c
   (unbiased for a Maxwellian at a common temperature), smoothed exponentially by the caller;
   the inline body of ImmixDSMCSpatialCellMoments, for callers that fix d at compile time */
static inline double ImmixDSMCSpatialCellMomentsD(const ImmixDSMCSpatialRule *r, PetscInt n, const double *u, const int *spc, double U[], const PetscInt d)
{
  double M = 0, S = 0;
  for (PetscInt l = 0; l < d; l++) U[l] = 0;
  if (n < 1) return -1;
  for (PetscInt q = 0; q < n; q++) {
    const double m = r->m[spc[q]];
    M += m;
    for (PetscInt l = 0; l < d; l++) {
      U[l] += m * u[q * d + l];
      S += m * u[q * d + l] * u[q * d + l];
    }
  }
  for (PetscInt l = 0; l < d; l++) {
    S -= U[l] * U[l] / M;
    U[l] /= M;
  }
  return n >= 2 ? S / (d * (n - 1.0)) : -1;
}

/* SD.3 this step's cell temperature estimate sum m (u - U_c)^2/(d (n - 1)); -1 if n < 2 */
double ImmixDSMCSpatialCellTheta(const ImmixDSMCSpatialRule *, PetscInt n, const double *u, const int *spc);
/* the same estimate (-1 if n < 2) and the cell's mass-weighted mean velocity U[d] (zero if n = 0) */
double ImmixDSMCSpatialCellMoments(const ImmixDSMCSpatialRule *, PetscInt n, const double *u, const int *spc, double U[]);
/* SD.2 the number of pair collisions of a cell of n particles in a step h: n (n - 1)/(2 nbar)
   sqrt(theta) h (fixed_rate: n h/2), randomly rounded with one uniform draw */
long ImmixDSMCSpatialCellPairs(gsl_rng *, PetscBool fixed_rate, PetscInt n, double nbar, double theta, double h);
/* npairs collisions of uniformly drawn pairs i != j of the cell (seed eq. 2.4): per pair two
   gsl_rng_uniform_int for i, j (j redrawn while j == i), then the direction; the dissipated
   energy is added to *Elost */
void ImmixDSMCSpatialCellCollide(const ImmixDSMCSpatialRule *, gsl_rng *, PetscInt n, double *u, const int *spc, long npairs, double *Elost);

/* SD.12 the hard-sphere cells: q2[i][j] = (sigma_ij^(d-1)/s1max)^2 (the acceptance factor),
   s1max = max sigma_ij^(d-1), the candidate constant C of the weighted sampler (hsrate.h) and
   the physical time per unit tau at T = 1 (units n = m_s = sigma_s = 1) */
typedef struct {
  double q2[IMMIX_MAXS][IMMIX_MAXS], s1max, Chs, dt_per_tau;
} ImmixDSMCSpatialHS;
PetscErrorCode ImmixDSMCSpatialHSSet(const ImmixMixture *, ImmixDSMCSpatialHS *);
/* SD.12 hard-sphere collisions of a cell of n particles over the physical time dt (nbar: the
   mean cell population); *theta the SD.3 estimate before the collisions (-1 if n < 2), the
   dissipated energy added to *Elost; returns the collisions.  Draws (dsmcrng.h on rng): per
   candidate the time, i, j (j redrawn while j == i), the acceptance, then the direction */
double ImmixDSMCSpatialCellCollideHS(const ImmixDSMCSpatialRule *, const ImmixDSMCSpatialHS *, gsl_rng *, PetscInt n, double *u, const int *spc, double nbar, double dt, double *theta, double *Elost);

/* SD.1 flight time factor h expm1(y)/y, y = -lambda h/2 */
double ImmixDSMCSpatialFlightTime(PetscReal h, PetscReal lambda);
/* SD.1 streaming of n particles: z += u_z f (f = flight time/v0), periodic in [0, L), dz += u_z f */
void ImmixDSMCSpatialStreamParticles(PetscInt n, PetscInt d, double f, double L, const double *u, double *z, double *dz);

/* SD.4 the wave imposed on one particle (z, velocity u[d], species spc); x1 = N_1/N;
   random draws (concentration, heat: the position by rejection) from rng */
void ImmixDSMCSpatialWaveParticle(const ImmixDSMCSpatialParams *, PetscInt d, double v0, double x1, gsl_rng *, int spc, double *z, double *u);

/* SD.5 the partial sums of the Fourier amplitudes over n particles: sums[0..nm) and
   sums[nm..2nm) the two weighted sine sums, sums[2 nm] the mass (shear); ADDED to sums */
#define IMMIX_DSMCS_NSUMS(nm) (2 * (nm) + 1)
void ImmixDSMCSpatialAmplitudeSums(const ImmixDSMCSpatialParams *, const ImmixDSMCSpatialRule *, double v0, PetscInt n, const double *z, const double *u, const int *spc, double sums[]);
/* the amplitudes a[nm] from the total sums, N particles of which N1 of species 1 */
void ImmixDSMCSpatialAmplitudeFinish(const ImmixDSMCSpatialParams *, PetscInt d, PetscInt N, PetscInt N1, const double sums[], double a[]);

/* ---- counter-based random numbers (spatial_dm.c): Philox4x32-10 (Salmon et al., SC'11)
   as a GSL generator type, so that gsl_rng_uniform_int, gsl_ran_dir_* and the cell kernel
   above draw from it.  A stream is (seed, purpose, object, step): the 128-bit counter holds
   the draw index, the step, the object (cell or particle id) and the purpose; the key is the
   seed.  Streams never overlap (Philox is a bijection of the counter for each key). */
typedef enum { IMMIX_DSMCS_STREAM_INIT = 1, IMMIX_DSMCS_STREAM_COLLIDE = 2, IMMIX_DSMCS_STREAM_WAVE = 3 } ImmixDSMCSpatialStream;
extern const gsl_rng_type *ImmixDSMCSpatialPhilox;
void ImmixDSMCSpatialPhiloxBlock(const uint32_t ctr[4], const uint32_t key[2], uint32_t out[4]);
void ImmixDSMCSpatialStreamSet(gsl_rng *, unsigned long seed, ImmixDSMCSpatialStream, uint64_t object, uint32_t step);

#endif
