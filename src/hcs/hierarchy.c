/*
   Isotropic moment hierarchy of the HCS, any degree (see include/immix/hierarchy.h).

   Everything comes from the collision coefficients C[k] of ImmixCollisionMomentIsotropic,
   evaluated here in their rotation-reduced form ImmixIsotropicCoefficients (eq. Z.2 of
   docs/spectrum.md; tests/test_spectrum_basis.c checks them against the monomial engine):
   no closed form of the paper is used, so tests/test_hierarchy.c can compare degree 2 and
   4 with the HCS module (src/hcs/hcs.c) and with the paper's eqs. 3.4-3.7, 3.12-3.17, 3.26.
*/
#include <immix/hierarchy.h>
#include <immix/moments.h>
#include <immix/dense.h>
#include <gsl/gsl_integration.h>

/*@
   ImmixSphereMarginalRule - the Gauss rule of t = sigma.e, the marginal of a uniform unit vector in d dimensions

   Not collective

   Input Parameters:
+  d - the dimension
-  m - in: the number of nodes wanted, 1..IMMIX_ZONAL_MAXNODES (ignored for d = 1)

   Output Parameters:
+  m - out: the number of nodes (d = 1: always 2, t = +-1)
.  t - the nodes
-  w - the weights, summing to 1

   Notes:
   Gauss-Gegenbauer for the density ∝ (1 - t^2)^((d-3)/2) (GSL); exact for polynomials of
   degree <= 2 m - 1 (d >= 2).

   Errors: PETSC_ERR_ARG_OUTOFRANGE for d < 1 or m out of range; PETSC_ERR_LIB if GSL fails.

.seealso: ImmixIsotropicCoefficients(), ImmixSpectrumTopCoefficients()
@*/
PetscErrorCode ImmixSphereMarginalRule(PetscInt d, PetscInt *m, PetscReal t[], PetscReal w[])
{
  gsl_integration_fixed_workspace *ws;
  const double                    *x, *wx;
  PetscReal                        sum = 0;

  PetscFunctionBegin;
  PetscCheck(d >= 1, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "sphere marginal rule: d = %" PetscInt_FMT " < 1", d);
  if (d == 1) { /* sigma = +-1 */
    *m   = 2;
    t[0] = -1;
    t[1] = 1;
    w[0] = w[1] = 0.5;
    PetscFunctionReturn(0);
  }
  PetscCheck(*m >= 1 && *m <= IMMIX_ZONAL_MAXNODES, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "sphere marginal rule: %" PetscInt_FMT " nodes outside [1, %d]", *m, IMMIX_ZONAL_MAXNODES);
  /* Gauss-Gegenbauer: weight ((1 - t)(1 + t))^alpha, alpha = (d - 3)/2 > -1 */
  ws = gsl_integration_fixed_alloc(gsl_integration_fixed_gegenbauer, (size_t)*m, -1.0, 1.0, 0.5 * (d - 3), 0.0);
  PetscCheck(ws, PETSC_COMM_SELF, PETSC_ERR_LIB, "gsl_integration_fixed_alloc failed (Gegenbauer rule, %" PetscInt_FMT " nodes, d = %" PetscInt_FMT ")", *m, d);
  x  = gsl_integration_fixed_nodes(ws);
  wx = gsl_integration_fixed_weights(ws);
  for (PetscInt k = 0; k < *m; k++) sum += wx[k];
  for (PetscInt k = 0; k < *m; k++) {
    t[k] = x[k];
    w[k] = wx[k] / sum;
  }
  gsl_integration_fixed_free(ws);
  PetscFunctionReturn(0);
}

/*@
   ImmixIsotropicCoefficients - the collision coefficients C[k] of ImmixCollisionMomentIsotropic() in rotation-reduced form (eq. Z.2)

   Not collective

   Input Parameters:
+  d - the dimension
.  a - mu_ji (1 + alpha_ij) of the collision rule (eq. 2.4)
-  n - the isotropic index, 0 <= n < IMMIX_ZONAL_MAXNODES

   Output Parameter:
.  C - C[k], k = 0..n

   Notes:
   With V1 = r1 e1, V2 = r2 e2 and sigma fixed, u = sigma.e1 and w = sigma.e2 are independent
   with the marginal density, and
     |V1'|^2 = r1^2 (1 - b u^2) + 2 a (1 - a) r1 r2 u w + a^2 r2^2 w^2,   b = a (2 - a),
   so the multinomial expansion of |V1'|^(2n) gives, per power r1^(2k) r2^(2(n-k)),
     C[k] = sum_{j even} n!/(i! j! l!) (2a(1-a))^j a^(2l) <u^j (1 - b u^2)^i> <w^(j+2l)> - delta_kn,
   i = k - j/2, l = n - k - j/2.  Every term is >= 0 (b <= 1), so nothing cancels except the
   loss term -1 of C[n].  The averages by ImmixSphereMarginalRule() with n + 1 nodes (exact).
   Polynomial cost in n; docs/spectrum.md sect. 7.

.seealso: ImmixCollisionMomentIsotropic(), ImmixHierarchyCompute()
@*/
PetscErrorCode ImmixIsotropicCoefficients(PetscInt d, PetscReal a, PetscInt n, PetscReal C[])
{
  PetscReal t[IMMIX_ZONAL_MAXNODES], w[IMMIX_ZONAL_MAXNODES], b = a * (2 - a), c = 2 * a * (1 - a);
  PetscInt  m = n + 1;

  PetscFunctionBegin;
  PetscCheck(n >= 0 && n < IMMIX_ZONAL_MAXNODES, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "isotropic coefficients: n = %" PetscInt_FMT " outside [0, %d]", n, IMMIX_ZONAL_MAXNODES - 1);
  PetscCall(ImmixSphereMarginalRule(d, &m, t, w)); /* exact to degree 2n + 1 */
  for (PetscInt k = 0; k <= n; k++) {
    C[k] = 0;
    for (PetscInt j = 0; j <= 2 * k; j += 2) {
      PetscInt  i = k - j / 2, l = n - k - j / 2;
      PetscReal U = 0, W = 0;
      if (l < 0) break;
      for (PetscInt q = 0; q < m; q++) {
        U += w[q] * PetscPowRealInt(t[q], j) * PetscPowRealInt(1 - b * t[q] * t[q], i);
        W += w[q] * PetscPowRealInt(t[q], j + 2 * l);
      }
      C[k] += ImmixBinomial(n, i) * ImmixBinomial(n - i, j) * PetscPowRealInt(c, j) * PetscPowRealInt(a, 2 * l) * U * W;
    }
  }
  C[n] -= 1;
  PetscFunctionReturn(0);
}

/* where the coefficients C^{ij}[k] come from: eq. Z.2 (default) or the monomial engine */
typedef PetscErrorCode (*CoefficientsFn)(const ImmixMixture *, PetscInt i, PetscInt j, PetscInt n, PetscReal C[]);

static PetscErrorCode ZonalCoefficients(const ImmixMixture *mix, PetscInt i, PetscInt j, PetscInt n, PetscReal C[])
{
  PetscFunctionBegin;
  PetscCall(ImmixIsotropicCoefficients(mix->d, ImmixMomentumFactor(mix, i, j), n, C));
  PetscFunctionReturn(0);
}

static PetscErrorCode EngineCoefficients(const ImmixMixture *mix, PetscInt i, PetscInt j, PetscInt n, PetscReal C[])
{
  PetscFunctionBegin;
  PetscCall(ImmixCollisionMomentIsotropic(mix->ctx, mix->d, ImmixMomentumFactor(mix, i, j), n, C));
  PetscFunctionReturn(0);
}

/* dominant eigenpair of the second-degree matrix K (K01 = x1 q01 may vanish): the
   eigenvector is formed without cancellation (see docs/spectrum.md, "HCS moments") */
static PetscErrorCode DominantPair(const PetscReal K[2][2], PetscReal *lam, PetscReal *other, PetscReal v[2])
{
  PetscReal h = 0.5 * (K[0][0] - K[1][1]), s = PetscSqrtReal(h * h + K[0][1] * K[1][0]);

  PetscFunctionBegin;
  PetscCheck(h * h + K[0][1] * K[1][0] >= 0, PETSC_COMM_SELF, PETSC_ERR_PLIB, "second-degree HCS matrix has complex eigenvalues");
  *lam   = 0.5 * (K[0][0] + K[1][1]) + s;
  *other = 0.5 * (K[0][0] + K[1][1]) - s;
  if (h >= 0) { /* species 1 dominates K00: v = (1, K10/(h + s)) */
    v[0] = 1;
    v[1] = (h + s) > 0 ? K[1][0] / (h + s) : 0;
  } else { /* v = (K01/(s - h), 1) */
    v[0] = K[0][1] / (s - h);
    v[1] = 1;
  }
  PetscFunctionReturn(0);
}

/* binary mixtures: the closed-form 2x2 path (eigenvector without cancellation, Cramer's
   rule), which keeps full relative accuracy of the impurity moments down to x1 = 0 */
static PetscErrorCode HierarchyBinary(const ImmixMixture *mix, PetscInt nmax, CoefficientsFn coef, ImmixHierarchy *H)
{
  const PetscReal *x = mix->x;
  PetscReal        C[2][2][IMMIX_HIERARCHY_MAXN + 1], v[2], norm;
  PetscInt         d = mix->d;

  PetscFunctionBegin;
  for (int i = 0; i < 2; i++) H->M[i][0] = x[i];
  /* n = 1: d M_1/d tau = K M_1 (unscaled, eq. 2.18), M_1 = dominant eigenvector */
  for (int i = 0; i < 2; i++)
    for (int j = 0; j < 2; j++) PetscCall(coef(mix, i, j, 1, C[i][j]));
  {
    PetscReal K[2][2];
    for (int i = 0; i < 2; i++) {
      K[i][i] = x[i] * C[i][i][0];
      for (int j = 0; j < 2; j++) K[i][i] += x[j] * C[i][j][1];
      K[i][1 - i] = x[i] * C[i][1 - i][0];
    }
    PetscCall(DominantPair(K, &H->lambda, &H->kappa2, v));
    for (int i = 0; i < 2; i++)
      for (int j = 0; j < 2; j++) H->L[1][i][j] = K[i][j] - (i == j ? H->lambda : 0);
  }
  norm = (mix->m[0] * v[0] + mix->m[1] * v[1]) / (0.5 * d * mix->mbar); /* T = 1 */
  for (int i = 0; i < 2; i++) {
    H->M[i][1] = v[i] / norm;
    H->p[i]    = 2.0 * mix->m[i] * H->M[i][1] / (d * mix->mbar);
  }
  H->xi[1]  = 0; /* L_1 has the eigenvalue 0 (the HCS itself) and kappa2 - lambda < 0 */
  H->nexist = 1;
  /* n >= 2: linear systems (L_n) M_n = -D_n */
  for (PetscInt n = 2; n <= nmax; n++) {
    PetscReal im, ev[2], Ln[2][2];
    for (int i = 0; i < 2; i++)
      for (int j = 0; j < 2; j++) PetscCall(coef(mix, i, j, n, C[i][j]));
    for (int i = 0; i < 2; i++) {
      H->L[n][i][i] = x[i] * C[i][i][0] - n * H->lambda;
      for (int j = 0; j < 2; j++) H->L[n][i][i] += x[j] * C[i][j][n];
      H->L[n][i][1 - i] = x[i] * C[i][1 - i][0];
    }
    for (int i = 0; i < 2; i++)
      for (int j = 0; j < 2; j++) Ln[i][j] = H->L[n][i][j];
    PetscCall(ImmixEig2(Ln, ev, &im));
    H->xi[n] = ev[0];
    if (H->nexist == n - 1 && H->xi[n] < 0) {
      PetscReal det;
      for (int i = 0; i < 2; i++) {
        H->D[n][i] = 0;
        for (int j = 0; j < 2; j++)
          for (PetscInt k = 1; k < n; k++) H->D[n][i] += C[i][j][k] * H->M[i][k] * H->M[j][n - k];
      }
      det        = Ln[0][0] * Ln[1][1] - Ln[0][1] * Ln[1][0];
      H->M[0][n] = -(Ln[1][1] * H->D[n][0] - Ln[0][1] * H->D[n][1]) / det;
      H->M[1][n] = -(Ln[0][0] * H->D[n][1] - Ln[1][0] * H->D[n][0]) / det;
      H->nexist  = n;
    } else {
      for (int i = 0; i < 2; i++) {
        H->M[i][n] = PETSC_INFINITY;
        H->D[n][i] = H->nexist == n - 1 ? 0 : PETSC_INFINITY;
      }
      if (H->nexist == n - 1)
        for (int i = 0; i < 2; i++)
          for (int j = 0; j < 2; j++)
            for (PetscInt k = 1; k < n; k++) H->D[n][i] += C[i][j][k] * H->M[i][k] * H->M[j][n - k];
    }
  }
  PetscFunctionReturn(0);
}

/* Solve B w = b for per-particle unknowns w twice: the second time with the diagonal
   scaling w = T z, T = diag(|w_i| of the first solve), i.e. (T^-1 B T) z = T^-1 b, so that
   every component of w has the same relative accuracy whatever the spread of |w_i| (in the
   ordered phase an impurity's per-particle moment is O(1/x_i)).  bordered: the last row and
   column (index n - 1) are a normalisation border, scaled with the unknowns' columns only. */
static PetscErrorCode ScaledSolve(PetscInt n, PetscInt lda, const PetscReal B[], const PetscReal b[], PetscBool bordered, PetscReal w[], PetscBool *singular)
{
  PetscReal      A[(IMMIX_MAXS + 1) * (IMMIX_MAXS + 1)], rhs[IMMIX_MAXS + 1], t[IMMIX_MAXS + 1];
  const PetscInt m = bordered ? n - 1 : n;

  PetscFunctionBegin;
  PetscCall(ImmixDenseLUSolve(n, lda, B, b, w, singular));
  if (*singular) PetscFunctionReturn(0);
  for (PetscInt i = 0; i < n; i++) t[i] = (i < m && w[i] != 0 && PetscIsNormalReal(w[i])) ? PetscAbsReal(w[i]) : 1;
  for (PetscInt i = 0; i < n; i++) {
    for (PetscInt j = 0; j < n; j++) A[i * n + j] = B[i * lda + j] * t[j] / t[i];
    rhs[i] = b[i] / t[i];
  }
  if (bordered) /* the border column u is arbitrary (not orthogonal to the left null vector) */
    for (PetscInt i = 0; i < m; i++) A[i * n + m] = 1;
  PetscCall(ImmixDenseLUSolve(n, n, A, rhs, w, singular));
  for (PetscInt i = 0; i < m; i++) w[i] *= t[i];
  PetscFunctionReturn(0);
}

/* any s.  Per-particle moments W_n^(i) = M_n^(i)/x_i are the unknowns: dividing row i of
   (L_n) M_n = -D_n by x_i gives B_n W_n = -D_n/x with B_ij = (L_n)_ij x_j/x_i, i.e.
   B_ii = (L_n)_ii, B_ij = C^{ij}[0] x_j (i != j) and (D_n/x)_i = sum_j sum_k C^{ij}[k]
   W_k^(i) M_{n-k}^(j): every entry stays O(1) as x_i -> 0, so a species of small (or zero)
   fraction keeps full relative accuracy.  n = 1: the dominant eigenpair of B_1 + lambda
   (same eigenvalues as L_1 + lambda), W_1 normalised by sum_i x_i m_i W_1^(i) = d mbar/2
   (T = 1), solved as a bordered system (H.1). */
static PetscErrorCode HierarchyGeneral(const ImmixMixture *mix, PetscInt nmax, CoefficientsFn coef, ImmixHierarchy *H)
{
  const PetscInt   s = mix->s, d = mix->d, nb = s + 1;
  const PetscReal *x = mix->x;
  PetscReal       *C, W[IMMIX_MAXS][IMMIX_HIERARCHY_MAXN + 1], B[(IMMIX_MAXS + 1) * (IMMIX_MAXS + 1)], re[IMMIX_MAXS + 1], im[IMMIX_MAXS + 1], rhs[IMMIX_MAXS + 1], sol[IMMIX_MAXS + 1];
  PetscBool        singular;
#define CC(i, j, k) C[((i) * s + (j)) * (IMMIX_HIERARCHY_MAXN + 1) + (k)]

  PetscFunctionBegin;
  PetscCall(PetscMalloc1(s * s * (IMMIX_HIERARCHY_MAXN + 1), &C));
  for (PetscInt i = 0; i < s; i++) {
    H->M[i][0] = x[i];
    W[i][0]    = 1;
  }
  for (PetscInt n = 1; n <= nmax; n++) {
    for (PetscInt i = 0; i < s; i++)
      for (PetscInt j = 0; j < s; j++) PetscCall(coef(mix, i, j, n, &CC(i, j, 0)));
    /* B_n without the -n lambda shift */
    for (PetscInt i = 0; i < s; i++)
      for (PetscInt j = 0; j < s; j++) {
        B[i * nb + j] = i == j ? x[i] * CC(i, i, 0) : CC(i, j, 0) * x[j];
        if (i == j)
          for (PetscInt l = 0; l < s; l++) B[i * nb + j] += x[l] * CC(i, l, n);
      }
    if (n == 1) {
      PetscCall(ImmixEigenvalues(s, nb, B, re, im));
      H->lambda = re[0];
      H->kappa2 = s > 1 ? re[1] : -PETSC_INFINITY;
      PetscCheck(PetscAbsReal(im[0]) <= 1e-12 * PetscAbsReal(re[0]) && (s == 1 || re[1] < re[0]), PETSC_COMM_SELF, PETSC_ERR_PLIB, "the second-degree HCS matrix has no simple dominant real eigenvalue");
      /* bordered system (H.1): (B_1 - lambda) W + t u = 0, sum_i x_i m_i W_i = d mbar/2 */
      for (PetscInt i = 0; i < s; i++) {
        B[i * nb + i] -= H->lambda;
        B[i * nb + s] = 1; /* u: not orthogonal to the positive left null vector */
        B[s * nb + i] = x[i] * mix->m[i];
        rhs[i]        = 0;
      }
      B[s * nb + s] = 0;
      rhs[s]        = 0.5 * d * mix->mbar;
      PetscCall(ScaledSolve(nb, nb, B, rhs, PETSC_TRUE, sol, &singular));
      for (PetscInt i = 0; i < s && singular; i++) /* x_i = 0 and the impurity carries the cooling mode */
        PetscCheck(x[i] > 0, PETSC_COMM_SELF, PETSC_ERR_SUP, "species %" PetscInt_FMT " has zero mole fraction and is in the ordered phase: its per-particle moments diverge (give it a finite fraction)", i + 1);
      PetscCheck(!singular, PETSC_COMM_SELF, PETSC_ERR_PLIB, "the HCS second-degree eigenvector system is singular");
      for (PetscInt i = 0; i < s; i++) {
        W[i][1]    = sol[i];
        H->M[i][1] = x[i] * sol[i];
        H->p[i]    = 2.0 * mix->m[i] * H->M[i][1] / (d * mix->mbar);
        for (PetscInt j = 0; j < s; j++) H->L[1][i][j] = (i == j ? B[i * nb + i] : x[i] * CC(i, j, 0));
      }
      H->xi[1]  = 0;
      H->nexist = 1;
      continue;
    }
    for (PetscInt i = 0; i < s; i++) {
      B[i * nb + i] -= n * H->lambda;
      for (PetscInt j = 0; j < s; j++) H->L[n][i][j] = i == j ? B[i * nb + i] : x[i] * CC(i, j, 0);
    }
    PetscCall(ImmixEigenvalues(s, nb, B, re, im));
    H->xi[n] = re[0];
    for (PetscInt i = 0; i < s; i++) { /* D_n/x (per particle) */
      rhs[i] = 0;
      if (H->nexist == n - 1)
        for (PetscInt j = 0; j < s; j++)
          for (PetscInt k = 1; k < n; k++) rhs[i] += CC(i, j, k) * W[i][k] * H->M[j][n - k];
      H->D[n][i] = H->nexist == n - 1 ? x[i] * rhs[i] : PETSC_INFINITY;
      rhs[i]     = -rhs[i];
    }
    if (H->nexist == n - 1 && H->xi[n] < 0) {
      PetscCall(ScaledSolve(s, nb, B, rhs, PETSC_FALSE, sol, &singular));
      PetscCheck(!singular, PETSC_COMM_SELF, PETSC_ERR_PLIB, "singular degree-%" PetscInt_FMT " HCS system", 2 * n);
      for (PetscInt i = 0; i < s; i++) {
        W[i][n]    = sol[i];
        H->M[i][n] = x[i] * sol[i];
      }
      H->nexist = n;
    } else
      for (PetscInt i = 0; i < s; i++) H->M[i][n] = W[i][n] = PETSC_INFINITY;
  }
  PetscCall(PetscFree(C));
#undef CC
  PetscFunctionReturn(0);
}

static PetscErrorCode HierarchyCompute(const ImmixMixture *mix, PetscInt nmax, PetscBool general, CoefficientsFn coef, ImmixHierarchy *H)
{
  PetscFunctionBegin;
  PetscCheck(nmax >= 1 && nmax <= IMMIX_HIERARCHY_MAXN, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "HCS hierarchy: isotropic index n = %" PetscInt_FMT " outside [1, %d] (degree 2n <= 14)", nmax, IMMIX_HIERARCHY_MAXN);
  PetscCall(PetscMemzero(H, sizeof(*H)));
  H->s    = mix->s;
  H->nmax = nmax;
  if (mix->s == 2 && !general) PetscCall(HierarchyBinary(mix, nmax, coef, H));
  else PetscCall(HierarchyGeneral(mix, nmax, coef, H));
  PetscFunctionReturn(0);
}

/*@
   ImmixHierarchyCompute - the isotropic HCS moments M_n^(i), n = 0..nmax, of s species

   Not collective

   Input Parameters:
+  mix - the mixture (x_i = 0 allowed)
-  nmax - the highest index, 1..IMMIX_HIERARCHY_MAXN (degree 2 nmax <= 14)

   Output Parameter:
.  H - lambda, M_n^(i) (+inf where no steady value), L_n, D_n, xi_n, nexist, p_i*

   Notes:
   M_n = -L_n^{-1} D_n where every lower moment is steady and xi_n < 0 (include/immix/
   hierarchy.h); coefficients from eq. Z.2 (ImmixIsotropicCoefficients()).  No closed form
   of the paper is used, so degree 2 and 4 check the HCS module (eqs. 3.4-3.7, 3.12-3.17,
   3.26).

   Errors: PETSC_ERR_ARG_OUTOFRANGE for nmax out of range.

.seealso: ImmixHierarchyComputeMonomial(), ImmixHierarchyComputeGeneral(), ImmixSpectrumCompute()
@*/
PetscErrorCode ImmixHierarchyCompute(const ImmixMixture *mix, PetscInt nmax, ImmixHierarchy *H)
{
  PetscFunctionBegin;
  PetscCall(HierarchyCompute(mix, nmax, PETSC_FALSE, ZonalCoefficients, H));
  PetscFunctionReturn(0);
}

/*@
   ImmixHierarchyComputeMonomial - the HCS moment hierarchy with the coefficients of the monomial engine

   Not collective

   Input Parameters:
+  mix - the mixture
-  nmax - the highest index, 1..IMMIX_HIERARCHY_MAXN

   Output Parameter:
.  H - as ImmixHierarchyCompute()

   Notes:
   ImmixCollisionMomentIsotropic() instead of eq. Z.2: the route before Z.2, kept as the
   independent check and for -spectrum_basis monomial.

.seealso: ImmixHierarchyCompute()
@*/
PetscErrorCode ImmixHierarchyComputeMonomial(const ImmixMixture *mix, PetscInt nmax, ImmixHierarchy *H)
{
  PetscFunctionBegin;
  PetscCall(HierarchyCompute(mix, nmax, PETSC_FALSE, EngineCoefficients, H));
  PetscFunctionReturn(0);
}

/*@
   ImmixHierarchyComputeGeneral - the HCS moment hierarchy by the general s-species route also for s = 2 (for tests)

   Not collective

   Input Parameters:
+  mix - the mixture
-  nmax - the highest index, 1..IMMIX_HIERARCHY_MAXN

   Output Parameter:
.  H - as ImmixHierarchyCompute()

   Notes:
   The tests compare it with the binary route of ImmixHierarchyCompute().

.seealso: ImmixHierarchyCompute()
@*/
PetscErrorCode ImmixHierarchyComputeGeneral(const ImmixMixture *mix, PetscInt nmax, ImmixHierarchy *H)
{
  PetscFunctionBegin;
  PetscCall(HierarchyCompute(mix, nmax, PETSC_TRUE, ZonalCoefficients, H));
  PetscFunctionReturn(0);
}

/*@C
   ImmixHierarchyCartesianMoment - the HCS moment of one Cartesian monomial of species i,
   M_i[c^e] = (1/n) int dv c^e f_i = w(e) M_{|e|/2}^(i) (w: ImmixIsotropicWeight, zero unless
   every exponent is even)

   Input: H - the hierarchy; d - dimension; i - species (0-based); e[d] - the exponents
   Output: v - the moment (+inf where M_{|e|/2} has no steady value; 0 for any odd exponent)

   Errors: PETSC_ERR_ARG_OUTOFRANGE if |e|/2 > H->nmax
@*/
PetscErrorCode ImmixHierarchyCartesianMoment(const ImmixHierarchy *H, PetscInt d, PetscInt i, const PetscInt e[], PetscReal *v)
{
  PetscReal w;
  PetscInt  q = 0;

  PetscFunctionBegin;
  for (PetscInt k = 0; k < d; k++) q += e[k];
  PetscCall(ImmixIsotropicWeight(d, e, &w));
  PetscCheck(w == 0 || q / 2 <= H->nmax, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "HCS hierarchy: the moment of degree %" PetscInt_FMT " was not computed (up to %" PetscInt_FMT ")", q, 2 * H->nmax);
  *v = w == 0 ? 0 : w * H->M[i][q / 2];
  PetscFunctionReturn(0);
}
