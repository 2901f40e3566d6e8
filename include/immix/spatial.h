#ifndef IMMIX_SPATIAL_H
#define IMMIX_SPATIAL_H
/*
   Spatial (wave-number dependent) modes of the linearised Boltzmann equation of the
   IMM mixture of s species about its homogeneous cooling state (issue 5, item 6; derivation,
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
     longitudinal  e_2, ..., e_d all even: densities (s), longitudinal momentum, temperature
     transverse    e_2 odd, e_3, ..., e_d even: the shear mode (one transverse direction)
     full          every monomial (all sectors at once)
   Each A(k) is a PETSc MATSEQDENSE matrix diagonalised by a SLEPc EPS (default EPSLAPACK,
   all eigenvalues, EPS_LARGEST_REAL; EPSSetFromOptions, so -eps_* apply).  Rates in
   units of nu.
*/
#include <immix/mixture.h>
#include <immix/hierarchy.h>
#include <immix/transport.h>
#include <immix/multi.h>
#include <immix/moments.h>
#include <slepceps.h>

typedef enum { IMMIX_SPATIAL_LONGITUDINAL, IMMIX_SPATIAL_TRANSVERSE, IMMIX_SPATIAL_FULL } ImmixSpatialSector;
extern const char *const ImmixSpatialSectors[];
/* closure of the streaming term at degree N (X.11): zero (moments of degree N + 1 set to
   zero, the default) or hermite (their Hermite part about each species' Maxwellian set to
   zero: Grad's closure, which keeps the truncated streaming symmetric for a Maxwellian) */
typedef enum { IMMIX_SPATIAL_CLOSURE_ZERO, IMMIX_SPATIAL_CLOSURE_HERMITE } ImmixSpatialClosure;
extern const char *const ImmixSpatialClosures[];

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

/* the Navier-Stokes input of X.7 for s species (docs/spatial.md sect. 3; units
   n = T = m_s = nu = 1, the conventions of immix/multi.h: j < s-1 indexes the independent
   fractions x_1 .. x_{s-1}) */
typedef struct {
  PetscInt  s;
  PetscReal lambda;                       /* HCS eigenvalue, zeta = -lambda nu                 */
  PetscReal dlambda[IMMIX_MAXS];          /* d lambda/d x_j at constant p, T (M.4)             */
  PetscReal zetaU;                        /* first-order cooling rate zeta^(1) = zeta_U div u  */
  PetscReal D[IMMIX_MAXS][IMMIX_MAXS];    /* D_ij, i < s, j < s-1 (M.7)                         */
  PetscReal Dp[IMMIX_MAXS], DT[IMMIX_MAXS]; /* pressure and thermal diffusion, i < s            */
  PetscReal eta;                          /* shear viscosity                                   */
  PetscReal Dpp[IMMIX_MAXS], L, kappa;    /* Dufour D''_j (j < s-1), L, kappa (M.14)          */
} ImmixSpatialNSCoefficients;

/* from the s-species transport (coefficients, HCS derivatives, M.20 zeta_U) */
PetscErrorCode ImmixSpatialNSFromMulti(const ImmixMixture *, const ImmixMultiCoefficients *, const ImmixMultiHCSDerivs *, PetscReal zetaU, ImmixSpatialNSCoefficients *);
/* from the binary transport module (s = 2: D_11 = D/mu, D_21 = -D, Dp_1 = -Dp_2 = Dp,
   DT_1 = -DT_2 = D', D''_1 = D''; multi.h) and the binary zeta_U (T.10.5) */
PetscErrorCode ImmixSpatialNSFromBinary(const ImmixMixture *, const ImmixTransport *, PetscReal zetaU, ImmixSpatialNSCoefficients *);

typedef struct _p_ImmixSpatial *ImmixSpatial;

PetscErrorCode ImmixSpatialCreate(MPI_Comm, ImmixSpatial *);
PetscErrorCode ImmixSpatialDestroy(ImmixSpatial *);
PetscErrorCode ImmixSpatialSetDegree(ImmixSpatial, PetscInt N);
PetscErrorCode ImmixSpatialGetDegree(ImmixSpatial, PetscInt *N);
PetscErrorCode ImmixSpatialSetSector(ImmixSpatial, ImmixSpatialSector);
PetscErrorCode ImmixSpatialGetSector(ImmixSpatial, ImmixSpatialSector *);
/* the closure (X.11; takes effect at the next ImmixSpatialSetState) */
PetscErrorCode ImmixSpatialSetClosure(ImmixSpatial, ImmixSpatialClosure);
PetscErrorCode ImmixSpatialGetClosure(ImmixSpatial, ImmixSpatialClosure *);
/* largest k step of the continuation that follows the hydrodynamic modes (default 0.01) */
PetscErrorCode ImmixSpatialSetTrackStep(ImmixSpatial, PetscReal dk);
/* -spatial_degree N, -spatial_sector longitudinal|transverse|full, -spatial_closure zero|hermite,
   -spatial_track_dk;
   the EPS reads -eps_* when it is created (ImmixSpatialSetState) */
PetscErrorCode ImmixSpatialSetFromOptions(ImmixSpatial);
/* the state point: HCS hierarchy, A0 (Cartesian, spectrum.c), streaming, transport
   coefficients (exact cumulant) for the Navier-Stokes prediction -- s = 2 from the binary
   module (its statuses and pole flags), s != 2 from ImmixTransportSolver; Mat/EPS are
   created once and reused while d, s, N and the sector do not change */
PetscErrorCode ImmixSpatialSetState(ImmixSpatial, const ImmixMixture *);
PetscErrorCode ImmixSpatialGetSize(ImmixSpatial, PetscInt *);
PetscErrorCode ImmixSpatialGetHierarchy(ImmixSpatial, const ImmixHierarchy **);
/* binary mixtures only (s = 2): the binary transport result (statuses, poles, note) */
PetscErrorCode ImmixSpatialGetTransport(ImmixSpatial, const ImmixTransport **, PetscBool *ns_ok);
/* any s: the Navier-Stokes input of X.7, whether it is available, and why not (note) */
PetscErrorCode ImmixSpatialGetNavierStokes(ImmixSpatial, const ImmixSpatialNSCoefficients **, PetscBool *ns_ok, const char **note);
/* every eigenvalue of A(k) (largest real part first); arrays owned by the object, valid
   until the next call */
PetscErrorCode ImmixSpatialSolve(ImmixSpatial, PetscReal k, PetscInt *n, const PetscReal **re, const PetscReal **im);
/* hydrodynamic modes at the nk increasing wave numbers k[] (continuation from k = 0) */
PetscErrorCode ImmixSpatialHydroModes(ImmixSpatial, PetscInt nk, const PetscReal k[], ImmixSpatialHydro out[]);

/* the hierarchy as a linear system d y/d tau = A(k) y (docs/dsmc_spatial.md, "Boltzmann
   initial-value response").  Basis: index a = 0..n-1 is the moment of species species[a]
   (0-based) of the monomial c^e, e = exps[a*d .. a*d+d-1] (c_1 along k), in the order of the
   Cartesian rows (ImmixSpectrumCartesianMonomials) restricted to the sector, real form X.3:
   y_a = delta m_i[c^e] (e_1 even) or i delta m_i[c^e] (e_1 odd), delta m_i[psi] =
   (1/n) int dv psi(V/v0) delta f_i (per unit total density) */
PetscErrorCode ImmixSpatialGetBasis(ImmixSpatial, PetscInt *n, const PetscInt **species, const PetscInt **exps);
/* index of delta m_i[c^e] in that basis, -1 if not in the sector or above the degree */
PetscErrorCode ImmixSpatialGetIndex(ImmixSpatial, PetscInt species, const PetscInt e[], PetscInt *a);
/* A(k) = A0 + k Sr (X.3), row-major n x n, caller's storage (the matrix of ImmixSpatialSolve) */
PetscErrorCode ImmixSpatialGetMatrix(ImmixSpatial, PetscReal k, PetscReal A[]);
/* a deformation of the HCS (X.10): delta f_i = [dn_i + dT_i (-(d/2) - (1/2) c.grad_c)
   - u.grad_c] f_i^HCS, i.e. species i at density n_i (1 + dn_i), velocities scaled by
   sqrt(1 + dT_i) and shifted by u (units v0; u[0] along k enters as W = i u_1/v0 of X.7) */
typedef struct {
  PetscReal dn[IMMIX_MAXS], dT[IMMIX_MAXS], u[IMMIX_MAXD];
} ImmixSpatialPerturbation;
/* its moment vector: delta m_i[c^e] = (dn_i + (|e|/2) dT_i) M_i[c^e] + sum_j u_j e_j M_i[c^(e-e_j)] */
PetscErrorCode ImmixSpatialInitialVector(ImmixSpatial, const ImmixSpatialPerturbation *, PetscReal y[]);
/* y(t[i]) = exp(A(k) t[i]) y0 (rows of Y, nt x n): matrix exponential (scaling and squaring)
   or GSL's rk8pd; the two agree (tests/test_boltz_response.c) */
typedef enum { IMMIX_SPATIAL_EXPM, IMMIX_SPATIAL_ODE } ImmixSpatialPropagator;
extern const char *const ImmixSpatialPropagators[];
PetscErrorCode ImmixSpatialEvolve(ImmixSpatial, PetscReal k, ImmixSpatialPropagator, const PetscReal y0[], PetscInt nt, const PetscReal t[], PetscReal Y[]);
/* whether the hierarchy of degree N exists for the mixture (steady HCS moments up to degree
   N; not in the ordered phase beyond N = 3), and the highest steady degree */
PetscErrorCode ImmixSpatialExists(const ImmixMixture *, PetscInt N, PetscBool *exists, PetscInt *steady);

/* building blocks (also used by the tests) */
/* the linearised Navier-Stokes equations of s species about the HCS in the scaled frame
   (X.7) on (delta x_1, ..., delta x_{s-1}, delta n/n, delta p/p, i u_1/v0) [longitudinal,
   n = s + 2], u_2/v0 [transverse, n = 1] or both with d - 1 shear rows [full]; A is
   row-major n x n (n <= IMMIX_SPATIAL_MAXHYDRO) */
PetscErrorCode ImmixSpatialNavierStokesMatrixMulti(const ImmixMixture *, const ImmixSpatialNSCoefficients *, ImmixSpatialSector, PetscReal k, PetscInt *n, PetscReal A[]);
/* binary wrapper: ImmixSpatialNSFromBinary (zeta_U of T.10.5) + ImmixSpatialNavierStokesMatrixMulti */
PetscErrorCode ImmixSpatialNavierStokesMatrix(const ImmixMixture *, const ImmixTransport *, ImmixSpatialSector, PetscReal k, PetscInt *n, PetscReal A[]);
/* eigenvalues (re, im) and right eigenvectors (vr, vi, column j = eigenvalue j, row-major
   n x n; may be NULL) of a real n x n row-major matrix (GSL) */
PetscErrorCode ImmixSpatialEig(PetscInt n, const PetscReal A[], PetscReal re[], PetscReal im[], PetscReal vr[], PetscReal vi[]);

/* bin/immix spatial (src/app/cmd_spatial.c) */

#endif
