#ifndef IMMIX_SPATIAL_H
#define IMMIX_SPATIAL_H
/*
   Spatial (wave-number dependent) modes of the linearised Boltzmann equation of the
   binary IMM mixture about its homogeneous cooling state (issue 5, item 6; derivation,
   frame and Navier-Stokes comparison in docs/spatial.md, equations "X.n").

   A perturbation delta f_i(r, v, tau) = exp(i k.r) delta f_i(v, tau) with k along axis 1
   obeys, in the scaled frame of docs/spectrum.md (moments delta m_i[psi] of c = V/v0 with
   v0, nu, tau of the reference HCS),

     d delta m/d tau = A(k) delta m,   A(k) = A0 - i k S,                          (X.1)

   A0 the homogeneous operator of spectrum.h (ImmixSpectrumCartesianMatrix: collision
   part, scaling by v0^q, perturbation of nu) and (S delta m)_i[c^e] = delta m_i[c_1 c^e]
   the free streaming, which couples degree q to q + 1.  k is the wave number in units of
   the inverse mean free path 1/l, l = v0/nu (constant in the HCS, X.2).  The hierarchy
   is truncated at degree N (moments of degree N + 1 set to zero).  Multiplying the
   moments odd in c_1 by i makes A(k) real: A(k) = A0 + k Sr,
   Sr[c^e, c^(e+e_1)] = (e_1 odd ? +1 : -1)  (X.3).

   Reflections c_j -> -c_j (j >= 2) commute with A(k), so the basis splits by the parity
   of the transverse exponents (-spatial_sector):
     longitudinal  e_2, ..., e_d all even: densities (2), longitudinal momentum, temperature
     transverse    e_2 odd, e_3, ..., e_d even: the shear mode (one transverse direction)
     full          every monomial (all sectors at once)
   Each A(k) is a PETSc MATSEQDENSE matrix diagonalised by a SLEPc EPS (default EPSLAPACK,
   all eigenvalues, EPS_LARGEST_REAL; EPSSetFromOptions, so -eps_* apply).  Rates in
   units of nu.
*/
#include <immix/mixture.h>
#include <immix/hierarchy.h>
#include <immix/transport.h>
#include <immix/moments.h>
#include <slepceps.h>

typedef enum { IMMIX_SPATIAL_LONGITUDINAL, IMMIX_SPATIAL_TRANSVERSE, IMMIX_SPATIAL_FULL } ImmixSpatialSector;
extern const char *const ImmixSpatialSectors[];

#define IMMIX_SPATIAL_MAXHYDRO (IMMIX_MAXS + IMMIX_MAXD + 1) /* s densities, d momenta, temperature */

/* the hydrodynamic modes of one sector at one wave number, followed by continuity in k
   from their exact k = 0 values (docs/spatial.md, "Labels") */
typedef struct {
  PetscInt  n;
  char      name[IMMIX_SPATIAL_MAXHYDRO][16]; /* diffusion|density|momentum|temperature|shear */
  PetscReal s0[IMMIX_SPATIAL_MAXHYDRO];       /* k = 0 value: 0, -lambda/2, lambda/2 (exact) */
  PetscReal re[IMMIX_SPATIAL_MAXHYDRO], im[IMMIX_SPATIAL_MAXHYDRO]; /* Boltzmann, truncated at N */
  PetscBool has_ns;                            /* Navier-Stokes prediction available         */
  PetscReal ns_re[IMMIX_SPATIAL_MAXHYDRO], ns_im[IMMIX_SPATIAL_MAXHYDRO]; /* eigenvalues of X.7 */
} ImmixSpatialHydro;

typedef struct _p_ImmixSpatial *ImmixSpatial;

PetscErrorCode ImmixSpatialCreate(MPI_Comm, ImmixSpatial *);
PetscErrorCode ImmixSpatialDestroy(ImmixSpatial *);
PetscErrorCode ImmixSpatialSetDegree(ImmixSpatial, PetscInt N);
PetscErrorCode ImmixSpatialGetDegree(ImmixSpatial, PetscInt *N);
PetscErrorCode ImmixSpatialSetSector(ImmixSpatial, ImmixSpatialSector);
PetscErrorCode ImmixSpatialGetSector(ImmixSpatial, ImmixSpatialSector *);
/* largest k step of the continuation that follows the hydrodynamic modes (default 0.01) */
PetscErrorCode ImmixSpatialSetTrackStep(ImmixSpatial, PetscReal dk);
/* -spatial_degree N, -spatial_sector longitudinal|transverse|full, -spatial_track_dk;
   the EPS reads -eps_* when it is created (ImmixSpatialSetState) */
PetscErrorCode ImmixSpatialSetFromOptions(ImmixSpatial);
/* the state point: HCS hierarchy, A0 (Cartesian, spectrum.c), streaming, transport
   coefficients (exact cumulant) for the Navier-Stokes prediction; Mat/EPS are created
   once and reused while d, N and the sector do not change */
PetscErrorCode ImmixSpatialSetState(ImmixSpatial, const ImmixMixture *);
PetscErrorCode ImmixSpatialGetSize(ImmixSpatial, PetscInt *);
PetscErrorCode ImmixSpatialGetHierarchy(ImmixSpatial, const ImmixHierarchy **);
PetscErrorCode ImmixSpatialGetTransport(ImmixSpatial, const ImmixTransport **, PetscBool *ns_ok);
/* every eigenvalue of A(k) (largest real part first); arrays owned by the object, valid
   until the next call */
PetscErrorCode ImmixSpatialSolve(ImmixSpatial, PetscReal k, PetscInt *n, const PetscReal **re, const PetscReal **im);
/* hydrodynamic modes at the nk increasing wave numbers k[] (continuation from k = 0) */
PetscErrorCode ImmixSpatialHydroModes(ImmixSpatial, PetscInt nk, const PetscReal k[], ImmixSpatialHydro out[]);

/* building blocks (also used by the tests) */
/* the linearised Navier-Stokes equations about the HCS in the scaled frame (X.7) on
   (delta x1, delta n/n, delta p/p, i u_1/v0) [longitudinal, n = 4] or u_2/v0 [transverse,
   n = 1]; A is row-major n x n.  tr: transport coefficients in units n = T = m2 = nu = 1 */
PetscErrorCode ImmixSpatialNavierStokesMatrix(const ImmixMixture *, const ImmixTransport *, ImmixSpatialSector, PetscReal k, PetscInt *n, PetscReal A[]);
/* eigenvalues (re, im) and right eigenvectors (vr, vi, column j = eigenvalue j, row-major
   n x n; may be NULL) of a real n x n row-major matrix, n <= 16 (GSL) */
PetscErrorCode ImmixSpatialEig(PetscInt n, const PetscReal A[], PetscReal re[], PetscReal im[], PetscReal vr[], PetscReal vi[]);

/* bin/immix spatial (src/app/cmd_spatial.c) */

#endif
