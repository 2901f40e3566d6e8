#ifndef IMMIX_HIERARCHY_H
#define IMMIX_HIERARCHY_H
/*
   Isotropic moment hierarchy of the homogeneous cooling state, any degree, any number of
   species s, built only from the collisional moment engine (include/immix/moments.h).

   Scaled moments (per unit total density, velocities in units of v0 = sqrt(2T/mbar)):
     M_n^(i) = (1/n) int dv (V/v0)^(2n) f_i(V),   M_0^(i) = x_i,
   so M_1^(i) = d mbar p_i* / (2 m_i) and M_2^(i) = Lambda4^(i) of the HCS module.
   With C^{ij}[k] = ImmixCollisionMomentIsotropic(d, a_ij, n) the scaled Boltzmann
   equation gives, exactly (omega_ij = x_j nu, eq. 2.21):
     d M_n^(i)/d tau = sum_j sum_{k=0}^{n} C^{ij}[k] M_k^(i) M_{n-k}^(j) - n lambda M_n^(i)
                     = sum_j (L_n)_{ij} M_n^(j) + D_n^(i),
     (L_n)_ii = sum_j x_j C^{ij}[n] + x_i C^{ii}[0] - n lambda,  (L_n)_ij = x_i C^{ij}[0],
     D_n^(i)  = sum_j sum_{k=1}^{n-1} C^{ij}[k] M_k^(i) M_{n-k}^(j),
   (n = 1: lambda is the largest eigenvalue of L_1 + lambda, eq. 3.7, and M_1 its
   eigenvector normalised by sum_i m_i M_1^(i) = d mbar/2, i.e. T = 1; n = 2: eqs.
   3.10-3.17).  The steady value M_n = -L_n^{-1} D_n exists (is an attractor) iff every
   lower one does and the largest eigenvalue xi_n of L_n is negative (xi_2 = xi of
   eq. 3.20).  Otherwise M_n and all higher moments are set to +inf.
*/
#include <immix/mixture.h>
#include <immix/dense.h>

#define IMMIX_HIERARCHY_MAXN 7 /* degree 2n <= 14: the engine handles degree < 16 */

typedef struct {
  PetscInt  s;                                /* number of species                      */
  PetscInt  nmax;                             /* moments computed for n = 0..nmax     */
  PetscReal lambda;                           /* T ∝ exp(lambda tau), eq. 3.7          */
  PetscReal kappa2;                           /* next eigenvalue (largest real part) of the unscaled second-degree matrix L_1 + lambda */
  PetscReal M[IMMIX_MAXS][IMMIX_HIERARCHY_MAXN + 1];   /* M_n^(i); +inf where no steady value  */
  PetscReal L[IMMIX_HIERARCHY_MAXN + 1][IMMIX_MAXS][IMMIX_MAXS]; /* L_n (n >= 1), including -n lambda */
  PetscReal D[IMMIX_HIERARCHY_MAXN + 1][IMMIX_MAXS];  /* D_n (n >= 2; inf once M_{<n} diverge) */
  PetscReal xi[IMMIX_HIERARCHY_MAXN + 1];     /* largest real part of the eigenvalues of L_n (n >= 1) */
  PetscInt  nexist;                           /* M_n steady for n <= nexist (>= 1)      */
  PetscReal p[IMMIX_MAXS];                    /* p_i* = 2 m_i M_1^(i)/(d mbar)          */
} ImmixHierarchy;

/* Rotation-reduced collision coefficients (docs/spectrum.md sect. 7, eqs. Z.1-Z.4): the
   same numbers as the monomial engine (moments.h) but at polynomial cost in the degree and
   independent of d, from one-dimensional averages over t = sigma.e (the marginal of a
   uniform unit vector in d dimensions, density ∝ (1 - t^2)^((d-3)/2); d = 1: t = +-1).
   Gauss rule for that marginal: *m nodes (in: nodes wanted, >= 1; d = 1 always 2),
   weights summing to 1, exact for polynomials in t of degree <= 2 m - 1 (d >= 2). */
#define IMMIX_ZONAL_MAXNODES 128
PetscErrorCode ImmixSphereMarginalRule(PetscInt d, PetscInt *m, PetscReal t[], PetscReal w[]);
/* C[k], k = 0..n, of ImmixCollisionMomentIsotropic (eq. Z.2), any n <= IMMIX_ZONAL_MAXNODES - 1 */
PetscErrorCode ImmixIsotropicCoefficients(PetscInt d, PetscReal a, PetscInt n, PetscReal C[]);

/* a = mu_ji (1 + alpha_ij) of the collision rule (eq. 2.4) */
/* the general s-species route also for s = 2 (tests compare it with the binary one) */
PetscErrorCode ImmixHierarchyComputeGeneral(const ImmixMixture *, PetscInt nmax, ImmixHierarchy *);
/* the HCS moments for n = 0..nmax (nmax <= IMMIX_HIERARCHY_MAXN); x1 = 0 is allowed;
   coefficients from eq. Z.2 (ImmixIsotropicCoefficients) */
PetscErrorCode ImmixHierarchyCompute(const ImmixMixture *, PetscInt nmax, ImmixHierarchy *);
/* the same with the coefficients of the monomial engine (ImmixCollisionMomentIsotropic):
   the route before Z.2, kept as the independent check and for -spectrum_basis monomial */
PetscErrorCode ImmixHierarchyComputeMonomial(const ImmixMixture *, PetscInt nmax, ImmixHierarchy *);
/* the HCS moment of a Cartesian monomial, M_i[c^e] = w(e) M_{|e|/2}^(i) (ImmixIsotropicWeight;
   0 for any odd exponent); species i 0-based */
PetscErrorCode ImmixHierarchyCartesianMoment(const ImmixHierarchy *, PetscInt d, PetscInt i, const PetscInt e[], PetscReal *v);


#endif
