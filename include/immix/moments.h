#ifndef IMMIX_MOMENTS_H
#define IMMIX_MOMENTS_H
/*
   The collisional moment engine: the single source of every collisional coefficient.

   For inelastic Maxwell particles the collision rate does not depend on the velocities
   and the collision direction sigma is uniform on the unit sphere, so for a polynomial
   psi(V) the collisional moment is an average of polynomials over sigma (seed eq. 2.2,
   written in the direct form):

     int dv psi(V) J_ij[f_i,f_j] = omega_ij n_i << avg_sigma [psi(V1') - psi(V1)] >>,
     V1' = V1 - a (sigma.g) sigma,   g = V1 - V2,   a = mu_ji (1 + alpha_ij),

   where <<.>> averages over the normalised distributions f_i(V1)/n_i, f_j(V2)/n_j and
   V = v - u is the peculiar velocity.  Expanding psi(V1') gives an exact bilinear
   combination of moments <V^b>_i <V^c>_j (per-particle averages), with
   avg_sigma prod_k sigma_k^(2 j_k) = prod_k (2 j_k - 1)!! / [d (d+2) ... (d + 2J - 2)].

   Everything is exact: no truncation and no quadrature.  Each moment is a polynomial in
   a: the isotropic and linearised coefficients are expanded once per (d, n) and
   (d, ell, n), cached in the ImmixContext given (immix/context.h; NULL: no cache), and
   evaluated for each a (a sweep costs no re-expansion).
*/
#include <petscsys.h>
#include <immix/context.h>

#include <immix/mixture.h> /* IMMIX_MAXD */

/* one term coef * <V^b>_i <V^c>_j; the exponent vectors have d entries */
typedef struct {
  PetscInt   d, nterms, maxterms;
  PetscReal *coef;
  PetscInt  *b, *c; /* nterms x d */
} ImmixBilinear;

PetscErrorCode ImmixBilinearDestroy(ImmixBilinear *);

/* avg over the unit sphere in d dimensions of prod_k sigma_k^k[k] */
PetscErrorCode ImmixSphereAverage(PetscInt d, const PetscInt k[], PetscReal *avg);
/* for an isotropic distribution <V^e> = w <|V|^|e|>; w = 0 unless every e_k is even */
PetscErrorCode ImmixIsotropicWeight(PetscInt d, const PetscInt e[], PetscReal *w);

/* The collisional moment of the monomial V^e = prod_k V_k^e_k, as bilinear terms
   (result excludes the common factor omega_ij n_i). */
PetscErrorCode ImmixCollisionMomentMonomial(PetscInt d, PetscReal a, const PetscInt e[], ImmixBilinear *B);

/* Isotropic f_i, f_j: int dv V^(2n) J_ij = omega_ij n_i sum_{k=0}^{n} C[k] <V^(2k)>_i <V^(2(n-k))>_j */
PetscErrorCode ImmixCollisionMomentIsotropic(ImmixContext ctx, PetscInt d, PetscReal a, PetscInt n, PetscReal C[]);

/* Rotational sector ell: the harmonic polynomial Y_ell(V) = 1, V_1, V_1 V_2, and
   Re (V_1 + i V_2)^ell for ell >= 3 (harmonic in any d >= 2). */
PetscErrorCode ImmixHarmonic(PetscInt d, PetscInt ell, PetscInt *nmono, PetscReal coef[], PetscInt exps[]);

/* Linearisation about isotropic f_i^(0), f_j^(0) with moments iso_i[k] = <V^(2k)>_i,
   iso_j[k] = <V^(2k)>_j (k = 0..n; iso[0] = 1; the result is linear in
   each iso array, so moments normalised to another density, iso[0] = x_i, also work), for perturbations delta f of the form
   Y_ell(V) phi(|V|):
     int dv Y_ell V^(2n) (J_ij[df_i, f_j] + J_ij[f_i, df_j])
        = omega_ij n_i sum_{k=0}^{n} ( P[k] <Y_ell V^(2k)>^(1)_i + Q[k] <Y_ell V^(2k)>^(1)_j ),
   with <psi>^(1)_i = (1/n_i) int psi df_i.  For i = j (same species, a = (1+alpha_ii)/2)
   the caller adds P and Q. */
PetscErrorCode ImmixCollisionMomentLinear(ImmixContext ctx, PetscInt d, PetscReal a, PetscInt ell, PetscInt n, const PetscReal iso_i[], const PetscReal iso_j[], PetscReal P[], PetscReal Q[]);

#endif
