#ifndef IMMIX_SPECTRUM_H
#define IMMIX_SPECTRUM_H
/*
   Spectrum of the linearised, scaled, homogeneous Boltzmann equation of the binary IMM
   mixture about its homogeneous cooling state, on polynomial moments up to degree N
   (issue 5, items 3-5).  The operator is defined in docs/spectrum.md, "The operator":

     d(delta m)/d tau = A delta m,   delta m_i[psi] = (1/n) int dv psi(V/v0) delta f_i,
     A = (linearised collision moments, engine) - (q/2) lambda   on degree-q moments
         + (1/2)(delta T/T) x (HCS collision moment)             (nu = A n sqrt(T) is perturbed)

   with v0, tau and T of the reference HCS.  A is block lower-triangular in the degree q
   and block-diagonal in the rotational sector ell, so its eigenvalues are those of the
   2x2 diagonal blocks (q, ell), q = ell, ell+2, ...; three assemblies are offered:
     block      one 2x2 matrix per (q, ell)                   (default; cheapest)
     sector     one lower-triangular matrix per ell, all q <= N (eigenvectors complete)
     cartesian  every Cartesian monomial of degree <= N, both species, no reduction
   The diagonal blocks come from one of two bases (-spectrum_basis):
     sonine     Sonine polynomials times harmonic polynomials: the diagonal block of degree
                q is the top-degree coefficient, in closed form by Funk-Hecke (src/spectrum/
                zonal.c, docs/spectrum.md sect. 7), polynomial cost; any degree <= 60
     monomial   the monomial engine (ImmixCollisionMomentLinear), cost about x2 per degree,
                degree <= 15 (the engine handles degree < 16)
   The sector and cartesian assemblies always build their matrices with the engine.
   Each is a PETSc Mat diagonalised by a SLEPc EPS (nonsymmetric, default all eigenvalues
   with EPSLAPACK; -eps_* options apply).  Rates are in units of nu (tau counts collisions).
   Hydrodynamic modes (exact values): densities 0 (x2, q = 0), momentum -lambda/2
   (q = ell = 1), temperature lambda/2 (q = 2, ell = 0); every other mode is kinetic.
*/
#include <immix/mixture.h>
#include <immix/hierarchy.h>
#include <slepceps.h>

#define IMMIX_SPECTRUM_MAXDEGREE 60          /* block assembly, sonine basis (docs/spectrum.md sect. 7: accuracy) */
#define IMMIX_SPECTRUM_MONOMIAL_MAXDEGREE 15 /* every route through the monomial engine (degree < 16) */

typedef enum { IMMIX_ASSEMBLY_BLOCK, IMMIX_ASSEMBLY_SECTOR, IMMIX_ASSEMBLY_CARTESIAN } ImmixSpectrumAssembly;
extern const char *const ImmixSpectrumAssemblies[];
typedef enum { IMMIX_BASIS_SONINE, IMMIX_BASIS_MONOMIAL } ImmixSpectrumBasis;
extern const char *const ImmixSpectrumBases[];

typedef struct {
  PetscInt  degree, ell;  /* block of the mode; ell = -1: not resolved (cartesian)      */
  PetscReal re, im;       /* eigenvalue of A, units nu                                  */
  PetscBool hydrodynamic; /* density, momentum or temperature mode                     */
  char      name[24];     /* density|momentum|temperature|mass-flux|temperature-ratio|shear|heat-flux|kinetic */
  PetscInt  multiplicity; /* dimension of the harmonic space of degree ell in d dims (cartesian: 1) */
} ImmixMode;

typedef struct {
  PetscInt  degree, ell;
  PetscBool has_hydro, has_kinetic;
  PetscReal hydro;   /* the block's hydrodynamic rate (slowest one if several)       */
  PetscReal kinetic; /* slowest kinetic rate: largest real part                      */
} ImmixBlockSummary;

typedef struct _p_ImmixSpectrum *ImmixSpectrum;

PetscErrorCode ImmixSpectrumCreate(MPI_Comm, ImmixSpectrum *);
PetscErrorCode ImmixSpectrumDestroy(ImmixSpectrum *);
PetscErrorCode ImmixSpectrumSetDegree(ImmixSpectrum, PetscInt N);
PetscErrorCode ImmixSpectrumSetAssembly(ImmixSpectrum, ImmixSpectrumAssembly);
PetscErrorCode ImmixSpectrumSetBasis(ImmixSpectrum, ImmixSpectrumBasis);
PetscErrorCode ImmixSpectrumGetBasis(ImmixSpectrum, ImmixSpectrumBasis *);
/* -degree N, -spectrum_assembly block|sector|cartesian, -spectrum_basis sonine|monomial;
   the EPS objects read -eps_* */
PetscErrorCode ImmixSpectrumSetFromOptions(ImmixSpectrum);
/* ASCII: truncation and every mode (-spectrum_view after each Compute) */
PetscErrorCode ImmixSpectrumView(ImmixSpectrum, PetscViewer);
/* creates the Mat/EPS objects once (called by Compute when needed); d fixed afterwards */
PetscErrorCode ImmixSpectrumSetUp(ImmixSpectrum, PetscInt d);
/* assemble and diagonalise at this state point; objects are reused across calls */
PetscErrorCode ImmixSpectrumCompute(ImmixSpectrum, const ImmixMixture *);
PetscErrorCode ImmixSpectrumGetModes(ImmixSpectrum, PetscInt *n, const ImmixMode **);
PetscErrorCode ImmixSpectrumGetBlocks(ImmixSpectrum, PetscInt *n, const ImmixBlockSummary **);
PetscErrorCode ImmixSpectrumGetHierarchy(ImmixSpectrum, const ImmixHierarchy **);
PetscErrorCode ImmixSpectrumGetDegree(ImmixSpectrum, PetscInt *);
PetscErrorCode ImmixSpectrumGetAssembly(ImmixSpectrum, ImmixSpectrumAssembly *);

/* building blocks (also used by the tests) */
/* diagonal block (q, ell) of A in the basis delta m_i[Y_ell c^(q-ell)] (the same in the
   Sonine basis), i = species 1..s (s x s in A), its collision part from the given basis */
PetscErrorCode ImmixSpectrumDiagonalBlock(const ImmixMixture *, const ImmixHierarchy *, ImmixSpectrumBasis, PetscInt q, PetscInt ell, PetscReal A[IMMIX_MAXS][IMMIX_MAXS]);
/* top-degree coefficients of the linearised collision moment of Y_ell V^(2n) (eqs. Z.3,
   Z.4; = P[n], Q[n] of ImmixCollisionMomentLinear with iso[0] = 1): species i perturbed
   (P, includes the loss term) and species j perturbed (Q); a = mu_ji (1 + alpha_ij) */
PetscErrorCode ImmixSpectrumTopCoefficients(PetscInt d, PetscReal a, PetscInt ell, PetscInt n, PetscReal *P, PetscReal *Q);
/* full sector matrix (all q = ell + 2k <= N, all species; row/col index s k + i); needs
   the HCS moments up to degree N - ell */
PetscErrorCode ImmixSpectrumSectorMatrix(const ImmixMixture *, const ImmixHierarchy *, PetscInt ell, PetscInt N, Mat);
PetscInt       ImmixSpectrumSectorSize(PetscInt s, PetscInt ell, PetscInt N);
/* unreduced Cartesian matrix: all monomials c^e, |e| <= N, all species (row s r + i) */
PetscErrorCode ImmixSpectrumCartesianSize(PetscInt s, PetscInt d, PetscInt N, PetscInt *size);
PetscErrorCode ImmixSpectrumCartesianMatrix(const ImmixMixture *, const ImmixHierarchy *, PetscInt N, Mat, PetscInt degree_of_row[]);
/* the monomial of each Cartesian row pair: exps[r*d + k] = exponent of c_k of monomial r,
   r = 0 .. size/2 - 1 (rows s r + i, i = species); order of ImmixSpectrumCartesianMatrix */
PetscErrorCode ImmixSpectrumCartesianMonomials(PetscInt d, PetscInt N, PetscInt exps[]);
/* dimension of the space of harmonic polynomials of degree ell in d dimensions */
PetscInt       ImmixHarmonicDimension(PetscInt d, PetscInt ell);

#endif
