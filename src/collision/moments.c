/*
   Collisional moment engine (see include/immix/moments.h).

   psi(V1') with V1' = V1 - a s sigma, s = sigma.g, g = V1 - V2:
     prod_k (V1_k - a s sigma_k)^e_k
       = sum_{m <= e} prod_k C(e_k, m_k) V1_k^(e_k - m_k) (-a)^(m_k) sigma_k^(m_k)  s^M,
     s^M = sum_{|r| = M} M!/prod r_l!  prod_l sigma_l^(r_l) g_l^(r_l),
     g_l^(r_l) = sum_{q_l <= r_l} C(r_l, q_l) V1_l^(r_l - q_l) (-V2_l)^(q_l).
   The m = 0 term is psi(V1) itself and cancels the loss term exactly, so it is skipped.
*/
#include <immix/moments.h>
#include <immix/dense.h>
#include <stdint.h>
#include <stdlib.h>

static PetscReal DoubleFactorialOdd(PetscInt n) /* n!! for odd n >= -1 */
{
  PetscReal r = 1;
  for (PetscInt i = n; i > 1; i -= 2) r *= (PetscReal)i;
  return r;
}

/*@
   ImmixSphereAverage - the average over the unit sphere in d dimensions of prod_k sigma_k^k[k]

   Not collective

   Input Parameters:
+  d - the dimension
-  k - the exponents, d of them

   Output Parameter:
.  avg - prod_k (k_k - 1)!! / [d (d+2) ... (d + 2J - 2)], J = sum_k k_k/2; 0 unless every
         exponent is even

   Notes:
   The sphere averages of the moment engine.

.seealso: ImmixIsotropicWeight(), ImmixCollisionMomentMonomial()
@*/
PetscErrorCode ImmixSphereAverage(PetscInt d, const PetscInt k[], PetscReal *avg)
{
  PetscInt  J   = 0;
  PetscReal num = 1, den = 1;

  PetscFunctionBegin;
  *avg = 0;
  for (PetscInt i = 0; i < d; i++) {
    if (k[i] % 2) PetscFunctionReturn(0);
    num *= DoubleFactorialOdd(k[i] - 1);
    J += k[i] / 2;
  }
  for (PetscInt i = 0; i < J; i++) den *= (PetscReal)(d + 2 * i);
  *avg = num / den;
  PetscFunctionReturn(0);
}

/*@
   ImmixIsotropicWeight - the weight w with <V^e> = w <|V|^|e|> for an isotropic distribution

   Not collective

   Input Parameters:
+  d - the dimension
-  e - the exponents of the monomial V^e

   Output Parameter:
.  w - avg_sigma sigma^e (ImmixSphereAverage()); 0 unless every e_k is even

.seealso: ImmixSphereAverage()
@*/
PetscErrorCode ImmixIsotropicWeight(PetscInt d, const PetscInt e[], PetscReal *w)
{
  PetscFunctionBegin;
  PetscCall(ImmixSphereAverage(d, e, w)); /* <V^e> = <|V|^|e|> avg_sigma sigma^e */
  PetscFunctionReturn(0);
}

/*@
   ImmixBilinearDestroy - frees the terms of a bilinear form and empties it

   Not collective

   Input Parameter:
.  B - the form (ImmixCollisionMomentMonomial())

.seealso: ImmixCollisionMomentMonomial()
@*/
PetscErrorCode ImmixBilinearDestroy(ImmixBilinear *B)
{
  PetscFunctionBegin;
  PetscCall(PetscFree(B->coef));
  PetscCall(PetscFree(B->b));
  PetscCall(PetscFree(B->c));
  B->nterms = B->maxterms = 0;
  PetscFunctionReturn(0);
}

static PetscErrorCode BilinearAdd(ImmixBilinear *B, PetscReal coef, const PetscInt b[], const PetscInt c[])
{
  PetscInt d = B->d;

  PetscFunctionBegin;
  if (B->nterms == B->maxterms) {
    B->maxterms = PetscMax(64, 2 * B->maxterms);
    PetscCall(PetscRealloc(sizeof(PetscReal) * B->maxterms, &B->coef));
    PetscCall(PetscRealloc(sizeof(PetscInt) * B->maxterms * d, &B->b));
    PetscCall(PetscRealloc(sizeof(PetscInt) * B->maxterms * d, &B->c));
  }
  B->coef[B->nterms] = coef;
  for (PetscInt k = 0; k < d; k++) {
    B->b[B->nterms * d + k] = b[k];
    B->c[B->nterms * d + k] = c[k];
  }
  B->nterms++;
  PetscFunctionReturn(0);
}

/* pack (b, c) into a key; exponents < 16 each, d <= 8 */
static uint64_t TermKey(PetscInt d, const PetscInt b[], const PetscInt c[])
{
  uint64_t key = 0;
  for (PetscInt k = 0; k < d; k++) key = (key << 4) | (uint64_t)b[k];
  for (PetscInt k = 0; k < d; k++) key = (key << 4) | (uint64_t)c[k];
  return key;
}

typedef struct {
  uint64_t key;
  PetscInt pow; /* power of a (ExpandMonomial), or 0 */
  PetscInt index;
} KeyIndex;

static int CompareKey(const void *x, const void *y)
{
  const KeyIndex *p = (const KeyIndex *)x, *q = (const KeyIndex *)y;
  if (p->key != q->key) return p->key < q->key ? -1 : 1;
  if (p->pow != q->pow) return p->pow < q->pow ? -1 : 1;
  return p->index < q->index ? -1 : 1;
}

/* merge equal monomials (and, with apow, equal powers of a), drop exact zeros */
static PetscErrorCode BilinearCompress(ImmixBilinear *B, PetscInt **apow)
{
  PetscInt      d = B->d, n = B->nterms, *pw = NULL;
  KeyIndex     *ki;
  ImmixBilinear C = {0};

  PetscFunctionBegin;
  C.d = d;
  PetscCall(PetscMalloc1(n, &ki));
  if (apow) PetscCall(PetscMalloc1(PetscMax(n, 1), &pw));
  for (PetscInt t = 0; t < n; t++) {
    ki[t].key   = TermKey(d, &B->b[t * d], &B->c[t * d]);
    ki[t].pow   = apow ? (*apow)[t] : 0;
    ki[t].index = t;
  }
  if (n > 1) qsort(ki, (size_t)n, sizeof(KeyIndex), CompareKey); /* qsort(NULL, 0) is undefined */
  for (PetscInt s = 0; s < n;) {
    PetscInt  t   = s;
    PetscReal sum = 0;
    while (t < n && ki[t].key == ki[s].key && ki[t].pow == ki[s].pow) sum += B->coef[ki[t++].index];
    if (sum != 0) {
      if (apow) pw[C.nterms] = ki[s].pow;
      PetscCall(BilinearAdd(&C, sum, &B->b[ki[s].index * d], &B->c[ki[s].index * d]));
    }
    s = t;
  }
  PetscCall(PetscFree(ki));
  PetscCall(ImmixBilinearDestroy(B));
  *B = C;
  if (apow) {
    PetscCall(PetscFree(*apow));
    *apow = pw;
  }
  PetscFunctionReturn(0);
}

/* odometer over 0 <= v[k] <= hi[k]; returns PETSC_FALSE after the last vector */
static PetscBool NextBounded(PetscInt d, const PetscInt hi[], PetscInt v[])
{
  for (PetscInt k = 0; k < d; k++) {
    if (v[k] < hi[k]) {
      v[k]++;
      return PETSC_TRUE;
    }
    v[k] = 0;
  }
  return PETSC_FALSE;
}

/* odometer over compositions r of M into d nonnegative parts */
static PetscBool NextComposition(PetscInt d, PetscInt M, PetscInt r[])
{
  PetscInt hi[IMMIX_MAXD];
  for (PetscInt k = 0; k < d; k++) hi[k] = M;
  for (;;) {
    PetscInt s = 0;
    if (!NextBounded(d, hi, r)) return PETSC_FALSE;
    for (PetscInt k = 0; k < d; k++) s += r[k];
    if (s == M) return PETSC_TRUE;
  }
}

/* The expansion of the header, with the factor a^M of each term kept apart: the term t
   is coef[t] a^apow[t] <V^b>_i <V^c>_j (the sign (-1)^M is in coef).  Every collisional
   moment is therefore a polynomial in a, which the tables below exploit. */
static PetscErrorCode ExpandMonomial(PetscInt d, const PetscInt e[], ImmixBilinear *B, PetscInt **apow)
{
  PetscInt m[IMMIX_MAXD] = {0}, r[IMMIX_MAXD], q[IMMIX_MAXD], sig[IMMIX_MAXD], b[IMMIX_MAXD], deg = 0, maxp = 0;

  PetscFunctionBegin;
  PetscCheck(d >= 1 && d <= IMMIX_MAXD, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "moment engine supports 1 <= d <= %d", IMMIX_MAXD);
  for (PetscInt k = 0; k < d; k++) deg += e[k];
  PetscCheck(deg < 16, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "moment engine supports degree < 16");
  PetscCall(PetscMemzero(B, sizeof(*B)));
  B->d  = d;
  *apow = NULL;
  while (NextBounded(d, e, m)) { /* skips m = 0 */
    PetscInt  M  = 0;
    PetscReal c1 = 1;
    for (PetscInt k = 0; k < d; k++) {
      M += m[k];
      c1 *= ImmixBinomial(e[k], m[k]);
    }
    if (M % 2) c1 = -c1; /* (-a)^M = (-1)^M a^M */
    for (PetscInt k = 0; k < d; k++) r[k] = 0;
    r[0] = M; /* first composition: then iterate (NextComposition visits all others) */
    do {
      PetscReal multinom = 1, avg;
      PetscInt  rest     = M;
      for (PetscInt k = 0; k < d; k++) {
        multinom *= ImmixBinomial(rest, r[k]);
        rest -= r[k];
        sig[k] = m[k] + r[k];
      }
      PetscCall(ImmixSphereAverage(d, sig, &avg));
      if (avg == 0) continue;
      for (PetscInt k = 0; k < d; k++) q[k] = 0;
      do {
        PetscReal c3 = 1;
        for (PetscInt k = 0; k < d; k++) {
          c3 *= ImmixBinomial(r[k], q[k]) * ((q[k] % 2) ? -1.0 : 1.0);
          b[k] = e[k] - m[k] + r[k] - q[k];
        }
        if (B->nterms >= maxp) {
          maxp = PetscMax(64, 2 * maxp);
          PetscCall(PetscRealloc(sizeof(PetscInt) * maxp, apow));
        }
        (*apow)[B->nterms] = M;
        PetscCall(BilinearAdd(B, c1 * multinom * avg * c3, b, q));
      } while (NextBounded(d, r, q));
    } while (NextComposition(d, M, r));
  }
  PetscCall(BilinearCompress(B, apow));
  PetscFunctionReturn(0);
}

/*@
   ImmixCollisionMomentMonomial - the collisional moment of the monomial V^e as exact bilinear terms coef <V^b>_i <V^c>_j

   Not collective

   Input Parameters:
+  d - the dimension, 1..IMMIX_MAXD
.  a - mu_ji (1 + alpha_ij) of the collision rule (seed eq. 2.4)
-  e - the exponents, degree |e| < 16

   Output Parameter:
.  B - the terms, without the common factor omega_ij n_i: int dv V^e J_ij =
       omega_ij n_i sum_t coef[t] <V^b_t>_i <V^c_t>_j; free it with ImmixBilinearDestroy()

   Notes:
   psi(V1') with V1' = V1 - a (sigma.g) sigma expanded by the binomial and multinomial
   theorems and averaged over sigma (ImmixSphereAverage()); the m = 0 term cancels the loss
   term exactly and is skipped; equal monomials are merged, exact zeros dropped.  No
   truncation, no quadrature (include/immix/moments.h).

   Errors: PETSC_ERR_ARG_OUTOFRANGE for d outside [1, IMMIX_MAXD] or degree >= 16.

.seealso: ImmixCollisionMomentIsotropic(), ImmixCollisionMomentLinear(), ImmixBilinearDestroy()
@*/
PetscErrorCode ImmixCollisionMomentMonomial(PetscInt d, PetscReal a, const PetscInt e[], ImmixBilinear *B)
{
  PetscInt *apow;

  PetscFunctionBegin;
  PetscCall(ExpandMonomial(d, e, B, &apow));
  for (PetscInt t = 0; t < B->nterms; t++) B->coef[t] *= PetscPowRealInt(a, apow[t]);
  PetscCall(PetscFree(apow));
  PetscCall(BilinearCompress(B, NULL));
  PetscFunctionReturn(0);
}

/* ---------------------------------------------------------------- cached a-polynomials */
/* Tables of the isotropic and linearised moments as polynomials in a, built once per
   (d, n) and (d, ell, n) from ExpandMonomial and kept until PetscFinalize(): a sweep
   evaluates them by Horner's rule instead of re-expanding. */
#define MAXPOW 16

typedef struct {
  PetscInt   kind, d, ell, n; /* kind 0: isotropic, 1: linear */
  PetscReal *tab;             /* isotropic: C[k][p]; linear: P[k][l][p] then Q[k][l][p] */
} PolyTable;

/* the engine's cache, kept in an ImmixContext (slot IMMIX_CACHE_MOMENTS) */
typedef struct {
  PolyTable *tables;
  PetscInt   ntables, maxtables;
} PolyCache;

static PetscErrorCode PolyCacheDestroy(void *p)
{
  PolyCache *cache = (PolyCache *)p;

  PetscFunctionBegin;
  for (PetscInt t = 0; t < cache->ntables; t++) PetscCall(PetscFree(cache->tables[t].tab));
  PetscCall(PetscFree(cache->tables));
  PetscCall(PetscFree(cache));
  PetscFunctionReturn(0);
}

static PetscErrorCode PolyCacheView(void *p, PetscViewer v)
{
  PolyCache *cache = (PolyCache *)p;
  size_t     bytes = 0;

  PetscFunctionBegin;
  for (PetscInt t = 0; t < cache->ntables; t++) {
    const PolyTable *T  = &cache->tables[t];
    const PetscInt   np = T->n + 1;
    bytes += sizeof(PetscReal) * MAXPOW * (T->kind ? 2 * np * np : np);
  }
  PetscCall(PetscViewerASCIIPrintf(v, "collisional moment engine: %" PetscInt_FMT " polynomial tables, %.3g kB\n", cache->ntables, bytes / 1024.0));
  PetscFunctionReturn(0);
}

static PetscErrorCode FindTable(ImmixContext ctx, PetscInt kind, PetscInt d, PetscInt ell, PetscInt n, PolyTable **found)
{
  PolyCache *cache;

  PetscFunctionBegin;
  *found = NULL;
  PetscCall(ImmixContextGetCache(ctx, IMMIX_CACHE_MOMENTS, (void **)&cache));
  if (!cache) PetscFunctionReturn(0);
  for (PetscInt t = 0; t < cache->ntables; t++)
    if (cache->tables[t].kind == kind && cache->tables[t].d == d && cache->tables[t].ell == ell && cache->tables[t].n == n) *found = &cache->tables[t];
  PetscFunctionReturn(0);
}

/* stores tab in the context's cache (which owns it from then on); without a context the
   table is returned in *scratch and the caller frees it with ReleaseTable */
static PetscErrorCode AddTable(ImmixContext ctx, PetscInt kind, PetscInt d, PetscInt ell, PetscInt n, PetscReal *tab, PolyTable *scratch, PolyTable **added)
{
  PolyCache *cache;
  PolyTable *T;

  PetscFunctionBegin;
  if (!ctx) {
    T = scratch;
  } else {
    PetscCall(ImmixContextGetCache(ctx, IMMIX_CACHE_MOMENTS, (void **)&cache));
    if (!cache) {
      PetscCall(PetscNew(&cache));
      PetscCall(ImmixContextSetCache(ctx, IMMIX_CACHE_MOMENTS, cache, PolyCacheDestroy, PolyCacheView));
    }
    if (cache->ntables == cache->maxtables) {
      cache->maxtables = PetscMax(16, 2 * cache->maxtables);
      PetscCall(PetscRealloc(sizeof(PolyTable) * cache->maxtables, &cache->tables));
    }
    T = &cache->tables[cache->ntables++];
  }
  T->kind = kind;
  T->d    = d;
  T->ell  = ell;
  T->n    = n;
  T->tab  = tab;
  *added  = T;
  PetscFunctionReturn(0);
}

static PetscErrorCode ReleaseTable(ImmixContext ctx, PolyTable *T)
{
  PetscFunctionBegin;
  if (!ctx) PetscCall(PetscFree(T->tab));
  PetscFunctionReturn(0);
}

static PetscReal Horner(const PetscReal c[], PetscReal a)
{
  PetscReal v = 0;
  for (PetscInt p = MAXPOW - 1; p >= 0; p--) v = v * a + c[p];
  return v;
}

static PetscErrorCode IsotropicTable(ImmixContext ctx, PetscInt d, PetscInt n, PolyTable *scratch, PolyTable **T)
{
  PetscInt      e[IMMIX_MAXD] = {0}, *apow;
  PetscReal     we, *tab;
  ImmixBilinear B;

  PetscFunctionBegin;
  PetscCall(FindTable(ctx, 0, d, 0, n, T));
  if (*T) PetscFunctionReturn(0);
  e[0] = 2 * n;
  PetscCall(ImmixIsotropicWeight(d, e, &we));
  PetscCall(ExpandMonomial(d, e, &B, &apow));
  PetscCall(PetscCalloc1((n + 1) * MAXPOW, &tab));
  for (PetscInt t = 0; t < B.nterms; t++) {
    PetscReal wb, wc;
    PetscInt  nb = 0;
    PetscCall(ImmixIsotropicWeight(d, &B.b[t * d], &wb));
    PetscCall(ImmixIsotropicWeight(d, &B.c[t * d], &wc));
    for (PetscInt k = 0; k < d; k++) nb += B.b[t * d + k];
    if (wb * wc != 0) tab[(nb / 2) * MAXPOW + apow[t]] += B.coef[t] * wb * wc / we;
  }
  PetscCall(PetscFree(apow));
  PetscCall(ImmixBilinearDestroy(&B));
  PetscCall(AddTable(ctx, 0, d, 0, n, tab, scratch, T));
  PetscFunctionReturn(0);
}

/*@
   ImmixCollisionMomentIsotropic - the isotropic collisional moment of V^(2n): int dv V^(2n) J_ij = omega_ij n_i sum_k C[k] <V^(2k)>_i <V^(2(n-k))>_j

   Not collective

   Input Parameters:
+  ctx - the context whose cache keeps the polynomial table (NULL: expanded anew)
.  d - the dimension
.  a - mu_ji (1 + alpha_ij)
-  n - the index (degree 2n < 16)

   Output Parameter:
.  C - C[k], k = 0..n

   Notes:
   Each C[k] is a polynomial in a, expanded once per (d, n) from
   ImmixCollisionMomentMonomial() and evaluated by Horner's rule, so a sweep in a costs no
   re-expansion.  The second- and fourth-degree HCS matrices (M.2-M.3) are built from it.

   Errors: those of ImmixCollisionMomentMonomial().

.seealso: ImmixIsotropicCoefficients() (the same numbers, eq. Z.2), ImmixMultiHCSSecondDegreeMatrix()
@*/
PetscErrorCode ImmixCollisionMomentIsotropic(ImmixContext ctx, PetscInt d, PetscReal a, PetscInt n, PetscReal C[])
{
  PolyTable *T, scratch;

  PetscFunctionBegin;
  PetscCall(IsotropicTable(ctx, d, n, &scratch, &T));
  for (PetscInt k = 0; k <= n; k++) C[k] = Horner(&T->tab[k * MAXPOW], a);
  PetscCall(ReleaseTable(ctx, T));
  PetscFunctionReturn(0);
}

/*@
   ImmixHarmonic - the harmonic polynomial Y_ell of the rotational sector ell as monomials

   Not collective

   Input Parameters:
+  d - the dimension (ell >= 2 needs d >= 2)
-  ell - the degree, 0 <= ell < 16

   Output Parameters:
+  nmono - the number of monomials
.  coef - their coefficients
-  exps - their exponents, nmono x d

   Notes:
   Y_0 = 1, Y_1 = V_1, Y_2 = V_1 V_2, and Re (V_1 + i V_2)^ell for ell >= 3 (harmonic in any
   d >= 2).

   Errors: PETSC_ERR_ARG_OUTOFRANGE for ell out of range or ell >= 2 in d = 1.

.seealso: ImmixCollisionMomentLinear()
@*/
PetscErrorCode ImmixHarmonic(PetscInt d, PetscInt ell, PetscInt *nmono, PetscReal coef[], PetscInt exps[])
{
  PetscFunctionBegin;
  PetscCheck(ell >= 0 && ell < 16, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "harmonic degree %" PetscInt_FMT " out of range", ell);
  PetscCheck(ell <= 1 || d >= 2, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "harmonic degree %" PetscInt_FMT " needs d >= 2", ell);
  *nmono = 0;
  if (ell == 2) { /* V_1 V_2 */
    for (PetscInt k = 0; k < d; k++) exps[k] = 0;
    exps[0] = exps[1] = 1;
    coef[0]           = 1;
    *nmono            = 1;
    PetscFunctionReturn(0);
  }
  /* Re (V_1 + i V_2)^ell = sum_{j even} C(ell, j) (-1)^(j/2) V_1^(ell-j) V_2^j; ell = 0, 1 give 1, V_1 */
  for (PetscInt j = 0; j <= ell; j += 2) {
    PetscInt *x = &exps[(*nmono) * d];
    for (PetscInt k = 0; k < d; k++) x[k] = 0;
    x[0]            = ell - j;
    if (d > 1) x[1] = j;
    coef[*nmono]    = ImmixBinomial(ell, j) * ((j / 2) % 2 ? -1.0 : 1.0);
    (*nmono)++;
  }
  PetscFunctionReturn(0);
}

/* <V^b>^(1) for a perturbation Y(V) phi(|V|), divided by <Y V^(2k)>^(1) with |b| = ell + 2k */
static PetscErrorCode PerturbationWeight(PetscInt d, PetscInt ny, const PetscReal yc[], const PetscInt ye[], PetscReal norm, const PetscInt b[], PetscReal *w)
{
  PetscInt s[IMMIX_MAXD];

  PetscFunctionBegin;
  *w = 0;
  for (PetscInt t = 0; t < ny; t++) {
    PetscReal wt;
    for (PetscInt k = 0; k < d; k++) s[k] = b[k] + ye[t * d + k];
    PetscCall(ImmixSphereAverage(d, s, &wt));
    *w += yc[t] * wt;
  }
  *w /= norm;
  PetscFunctionReturn(0);
}

/* tab[(k (n+1) + l) MAXPOW + p]: coefficient of a^p iso_j[l] in P[k]; the same block
   after (n+1)^2 MAXPOW entries: of a^p iso_i[l] in Q[k] */
static PetscErrorCode LinearTable(ImmixContext ctx, PetscInt d, PetscInt ell, PetscInt n, PolyTable *scratch, PolyTable **T)
{
  PetscInt   ny, ye[16 * IMMIX_MAXD], t[IMMIX_MAXD] = {0}, hi[IMMIX_MAXD], e[IMMIX_MAXD], s[IMMIX_MAXD];
  PetscReal  yc[16], norm = 0, *tab, *Ptab, *Qtab;
  const PetscInt np = n + 1;

  PetscFunctionBegin;
  PetscCall(FindTable(ctx, 1, d, ell, n, T));
  if (*T) PetscFunctionReturn(0);
  PetscCall(ImmixHarmonic(d, ell, &ny, yc, ye));
  for (PetscInt u = 0; u < ny; u++) /* norm = avg_sigma Y^2 */
    for (PetscInt v = 0; v < ny; v++) {
      PetscReal w;
      for (PetscInt k = 0; k < d; k++) s[k] = ye[u * d + k] + ye[v * d + k];
      PetscCall(ImmixSphereAverage(d, s, &w));
      norm += yc[u] * yc[v] * w;
    }
  PetscCall(PetscCalloc1(2 * np * np * MAXPOW, &tab));
  Ptab = tab;
  Qtab = tab + np * np * MAXPOW;
  for (PetscInt k = 0; k < d; k++) hi[k] = n;
  /* target Y V^(2n) = sum_u y_u V^(ye_u) sum_{|t| = n} n!/prod t_k! V^(2t) */
  do {
    PetscInt  tn = 0;
    PetscReal multinom = 1;
    for (PetscInt k = 0; k < d; k++) tn += t[k];
    if (tn != n) continue;
    {
      PetscInt rest = n;
      for (PetscInt k = 0; k < d; k++) {
        multinom *= ImmixBinomial(rest, t[k]);
        rest -= t[k];
      }
    }
    for (PetscInt u = 0; u < ny; u++) {
      ImmixBilinear B;
      PetscInt     *apow;
      for (PetscInt k = 0; k < d; k++) e[k] = ye[u * d + k] + 2 * t[k];
      PetscCall(ExpandMonomial(d, e, &B, &apow));
      for (PetscInt term = 0; term < B.nterms; term++) {
        const PetscInt *b = &B.b[term * d], *c = &B.c[term * d];
        PetscInt        nb = 0, nc = 0;
        PetscReal       w1, w0, cf = multinom * yc[u] * B.coef[term];
        for (PetscInt k = 0; k < d; k++) {
          nb += b[k];
          nc += c[k];
        }
        /* species i perturbed, species j isotropic */
        if (nb >= ell && (nb - ell) % 2 == 0 && nc % 2 == 0) {
          PetscCall(PerturbationWeight(d, ny, yc, ye, norm, b, &w1));
          PetscCall(ImmixIsotropicWeight(d, c, &w0));
          Ptab[(((nb - ell) / 2) * np + nc / 2) * MAXPOW + apow[term]] += cf * w1 * w0;
        }
        /* species j perturbed, species i isotropic */
        if (nc >= ell && (nc - ell) % 2 == 0 && nb % 2 == 0) {
          PetscCall(PerturbationWeight(d, ny, yc, ye, norm, c, &w1));
          PetscCall(ImmixIsotropicWeight(d, b, &w0));
          Qtab[(((nc - ell) / 2) * np + nb / 2) * MAXPOW + apow[term]] += cf * w1 * w0;
        }
      }
      PetscCall(PetscFree(apow));
      PetscCall(ImmixBilinearDestroy(&B));
    }
  } while (NextBounded(d, hi, t));
  PetscCall(AddTable(ctx, 1, d, ell, n, tab, scratch, T));
  PetscFunctionReturn(0);
}

/*@
   ImmixCollisionMomentLinear - the linearised collisional moments of Y_ell V^(2n) about isotropic distributions

   Not collective

   Input Parameters:
+  ctx - the context whose cache keeps the table (NULL: expanded anew)
.  d - the dimension
.  a - mu_ji (1 + alpha_ij)
.  ell - the rotational sector (ImmixHarmonic())
.  n - the index, degree ell + 2n < 16
.  iso_i - <V^(2k)>_i, k = 0..n, of f_i^(0) (iso[0] = 1; the result is linear in each array,
           so moments normalised to another density also work)
-  iso_j - the same for f_j^(0)

   Output Parameters:
+  P - P[k], k = 0..n: the coefficient of <Y_ell V^(2k)>^(1)_i (species i perturbed, loss term included)
-  Q - Q[k]: the coefficient of <Y_ell V^(2k)>^(1)_j (species j perturbed)

   Notes:
   int dv Y_ell V^(2n) (J_ij[df_i, f_j] + J_ij[f_i, df_j]) = omega_ij n_i sum_k (P[k] <Y_ell
   V^(2k)>^(1)_i + Q[k] <Y_ell V^(2k)>^(1)_j) for perturbations of the form Y_ell(V)
   phi(|V|).  For i = j (a = (1 + alpha_ii)/2) the caller adds P and Q.  Polynomials in a,
   cached per (d, ell, n).

   Errors: those of ImmixCollisionMomentMonomial() and ImmixHarmonic().

.seealso: ImmixSpectrumTopCoefficients(), ImmixTransportSelfDiffusion(), ImmixCollisionMomentIsotropic()
@*/
PetscErrorCode ImmixCollisionMomentLinear(ImmixContext ctx, PetscInt d, PetscReal a, PetscInt ell, PetscInt n, const PetscReal iso_i[], const PetscReal iso_j[], PetscReal P[], PetscReal Q[])
{
  PolyTable     *T, scratch;
  const PetscInt np = n + 1;

  PetscFunctionBegin;
  PetscCall(LinearTable(ctx, d, ell, n, &scratch, &T));
  for (PetscInt k = 0; k <= n; k++) {
    P[k] = Q[k] = 0;
    for (PetscInt l = 0; l <= n; l++) {
      P[k] += Horner(&T->tab[(k * np + l) * MAXPOW], a) * iso_j[l];
      Q[k] += Horner(&T->tab[np * np * MAXPOW + (k * np + l) * MAXPOW], a) * iso_i[l];
    }
  }
  PetscCall(ReleaseTable(ctx, T));
  PetscFunctionReturn(0);
}
