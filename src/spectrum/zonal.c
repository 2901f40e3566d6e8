/*
   Diagonal blocks of the linearised collision operator in the Sonine-harmonic basis
   (include/immix/spectrum.h; derivation: docs/spectrum.md sect. 7, eqs. Z.3-Z.5).

   In sector ell the basis functions Y_ell(c) S_k(c^2) (S_k a Sonine polynomial of degree k,
   leading term c^(2k)) and the monomials Y_ell c^(2k) differ by a triangular change of
   basis, and the operator is lower triangular in the degree, so the diagonal block of
   degree q = ell + 2n is the same in both: it is the top-degree coefficient of the
   collisional moment of Y_ell V^(2n).  By rotational invariance (Schur) the two
   rotation-invariant maps
     psi -> avg_sigma psi((I - a sigma sigma) V)       (species i perturbed, j at V2 -> 0)
     psi -> avg_sigma psi(a sigma (sigma.V))           (species j perturbed, i at V1 -> 0)
   send Y_ell |V|^(2n) to a multiple of itself; the multiples are read off the zonal
   harmonic Z_ell(V) = |V|^ell G_ell(V.e/|V|) at V = e (Funk-Hecke):
     P = < (1 - b t^2)^(n + ell/2) G_ell((1 - a t^2)/sqrt(1 - b t^2)) > - 1,  b = a (2 - a)   (Z.3)
     Q = a^q < |t|^q G_ell(|t|) > = a^q ell!/(2^ell (d/2)_ell) C(q, ell) (1/2)_n/(ell + d/2)_n   (Z.4)
   with t = sigma.e distributed as the marginal of a unit vector (ImmixSphereMarginalRule).
   The integrand of Z.3 is a polynomial in t of degree <= 2q, so the Gauss rule with q + 1
   nodes is exact, and G_ell is evaluated by its stable three-term recurrence (GSL), so no
   large alternating sums occur (|G_ell| <= 1 on [-1, 1]).  The average in Z.4 is small
   (t^q against an oscillating G_ell) and multiplied by a^q (a <= 2), so it is taken in its
   closed form (Rodrigues' formula and ell integrations by parts: a product of positive
   factors, exact to rounding); the quadrature would lose a^q times its absolute error.
*/
#include <immix/spectrum.h>
#include <gsl/gsl_sf_gegenbauer.h>

/* G_ell(x) = C_ell^((d-2)/2)(x) / C_ell^((d-2)/2)(1): Legendre for d = 3, Chebyshev T_ell for d = 2 */
static PetscReal ZonalProfile(PetscInt d, PetscInt ell, PetscReal x)
{
  x = PetscMin(1.0, PetscMax(-1.0, x));
  if (ell == 0) return 1;
  if (d == 1 || ell == 1) return x;
  if (d == 2) return PetscCosReal(ell * PetscAcosReal(x));
  return gsl_sf_gegenpoly_n((int)ell, 0.5 * (d - 2), x) / gsl_sf_gegenpoly_n((int)ell, 0.5 * (d - 2), 1.0);
}

/* Z.4 without a^q: <t^(ell + 2n) G_ell(t)> */
static PetscReal ParallelAverage(PetscInt d, PetscInt ell, PetscInt n)
{
  PetscReal v = 1, h = 0.5 * d;

  if (d == 1) return 1; /* t = +-1, G_ell(1) = 1 */
  for (PetscInt i = 0; i < ell; i++) v *= (i + 1) / (2 * (h + i)); /* ell!/(2^ell (d/2)_ell) */
  for (PetscInt i = 0; i < n; i++) v *= (ell + 2 * i + 1) * (ell + 2 * i + 2) / ((2.0 * i + 1) * (2.0 * i + 2)) * (0.5 + i) / (ell + h + i); /* C(q, ell) (1/2)_n/(ell + d/2)_n */
  return v;
}

/*@
   ImmixSpectrumTopCoefficients - the top-degree coefficients P, Q of the linearised collision moment of Y_ell V^(2n)

   Not collective

   Input Parameters:
+  d - the dimension
.  a - mu_ji (1 + alpha_ij)
.  ell - the sector (ell <= 1 for d = 1)
-  n - the Sonine index: degree q = ell + 2n < IMMIX_ZONAL_MAXNODES

   Output Parameters:
+  P - species i perturbed (includes the loss term -1), eq. Z.3
-  Q - species j perturbed, eq. Z.4

   Notes:
   By Funk-Hecke (docs/spectrum.md sect. 7): Z.3 by the Gauss rule of the sphere marginal
   with q + 1 nodes (exact for its polynomial integrand), Z.4 in closed form.  Equal to
   P[n], Q[n] of ImmixCollisionMomentLinear() with iso[0] = 1.  Both are 0 for q = 0.

   Errors: PETSC_ERR_ARG_OUTOFRANGE for a degree out of range or ell >= 2 in d = 1.

.seealso: ImmixSpectrumDiagonalBlock(), ImmixSphereMarginalRule()
@*/
PetscErrorCode ImmixSpectrumTopCoefficients(PetscInt d, PetscReal a, PetscInt ell, PetscInt n, PetscReal *P, PetscReal *Q)
{
  PetscReal      t[IMMIX_ZONAL_MAXNODES], w[IMMIX_ZONAL_MAXNODES], b = a * (2 - a);
  const PetscInt q = ell + 2 * n;
  PetscInt       m = q + 1;

  PetscFunctionBegin;
  PetscCheck(ell >= 0 && n >= 0 && q < IMMIX_ZONAL_MAXNODES, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "top coefficients: degree %" PetscInt_FMT " outside [0, %d]", q, IMMIX_ZONAL_MAXNODES - 1);
  PetscCheck(d >= 2 || ell <= 1, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "sector ell = %" PetscInt_FMT " needs d >= 2", ell);
  *P = *Q = 0;
  if (q == 0) PetscFunctionReturn(0); /* psi = 1: the collision moment vanishes */
  PetscCall(ImmixSphereMarginalRule(d, &m, t, w));
  for (PetscInt k = 0; k < m; k++) {
    PetscReal t2 = t[k] * t[k], alpha = 1 - b * t2;
    /* Z.3; alpha = 0 only for d = 1, a = 1 (V1' = 0), where Z_ell |V|^(2n) vanishes (q >= 1) */
    if (alpha > 0) *P += w[k] * PetscPowReal(alpha, 0.5 * q) * ZonalProfile(d, ell, (1 - a * t2) / PetscSqrtReal(alpha));
  }
  *P -= 1;
  *Q = PetscPowRealInt(a, q) * ParallelAverage(d, ell, n); /* Z.4 */
  PetscFunctionReturn(0);
}
