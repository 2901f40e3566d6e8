/*
   Exact hard-sphere collision brackets (docs/hard_spheres.md, HS.2-HS.6).

   In the variables xi_1 = sqrt(th_i) V1, xi_2 = sqrt(th_j) V2 the two Maxwellians are
   exp(-xi_1^2 - xi_2^2); the rotation G = C xi_1 + S xi_2, g = S xi_1 - C xi_2,
   C = sqrt(th_i/(th_i+th_j)), S = sqrt(th_j/(th_i+th_j)), keeps that form (HS.2), and
   g = sqrt(th_g) (V1 - V2), th_g = th_i th_j/(th_i+th_j).  The collision rule becomes
   xi_1' = xi_1 - kappa (sigma.g) sigma, kappa = mu_ji (1+alpha_ij)/S (HS.3).  Every integrand
   is a polynomial in the five invariants u = G^2, v = g^2, w = G.g, y = sigma.G, z = sigma.g
   with coefficients polynomial in (C, S, kappa); the master integrals (HS.4)
     K(a,b,c,l,k) = pi^-d int dG dg dsigma e^(-G^2-g^2) u^a v^b w^c y^l z^k Theta(z)
   are products of one-dimensional Gaussian moments after sigma = e_1 (HS.5).  Each bracket is
   contracted once per (d, ell, side, n, e1, e2) into a polynomial in (C, S, kappa), cached,
   and evaluated per pair and state point (HS.6).
*/
#include <immix/hard_spheres.h>
#include <gsl/gsl_sf_gamma.h>
#include <stdint.h>
#include <string.h>

enum { XU, XV, XW, XY, XZ, XC, XS, XK, NX };
#define NE (IMMIX_HS_NMAX + 3) /* exponents of X1 = xi_1^2, X2 = xi_2^2: q + 2 */

static inline unsigned Ex(uint64_t key, int v) { return (unsigned)((key >> (8 * v)) & 0xffu); }
static inline uint64_t Unit(int v, unsigned e) { return (uint64_t)e << (8 * v); }

/* ---------------- sparse polynomials and a hash map uint64 -> index ---------------- */
typedef struct {
  PetscInt   n, cap;
  uint64_t  *key;
  PetscReal *c;
} Poly;

typedef struct {
  size_t    cap;
  uint64_t *key; /* stored as key + 1, 0 = empty */
  PetscInt *idx;
} Map;

static inline uint64_t Mix64(uint64_t x)
{
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

static PetscErrorCode MapCreate(size_t want, Map *m)
{
  PetscFunctionBegin;
  m->cap = 16;
  while (m->cap < 2 * want) m->cap *= 2;
  PetscCall(PetscCalloc2(m->cap, &m->key, m->cap, &m->idx));
  PetscFunctionReturn(0);
}

static PetscErrorCode MapDestroy(Map *m)
{
  PetscFunctionBegin;
  PetscCall(PetscFree2(m->key, m->idx));
  PetscFunctionReturn(0);
}

/* slot of key: found (idx >= 0) or the empty slot where it goes */
static inline size_t MapSlot(const Map *m, uint64_t key)
{
  size_t h = (size_t)Mix64(key) & (m->cap - 1);
  while (m->key[h] && m->key[h] != key + 1) h = (h + 1) & (m->cap - 1);
  return h;
}

static PetscErrorCode PolyReserve(Poly *p, PetscInt cap)
{
  PetscFunctionBegin;
  if (cap <= p->cap) PetscFunctionReturn(0);
  PetscCall(PetscRealloc(sizeof(uint64_t) * cap, &p->key));
  PetscCall(PetscRealloc(sizeof(PetscReal) * cap, &p->c));
  p->cap = cap;
  PetscFunctionReturn(0);
}

static PetscErrorCode PolyDestroy(Poly *p)
{
  PetscFunctionBegin;
  PetscCall(PetscFree(p->key));
  PetscCall(PetscFree(p->c));
  p->n = p->cap = 0;
  PetscFunctionReturn(0);
}

static PetscErrorCode PolyTerm(Poly *p, PetscReal c, uint64_t key)
{
  PetscFunctionBegin;
  if (p->n == p->cap) PetscCall(PolyReserve(p, PetscMax(16, 2 * p->cap)));
  p->key[p->n] = key;
  p->c[p->n++] = c;
  PetscFunctionReturn(0);
}

/* out = sum_k ca[k] A_k with merged terms (A_k given as a list of nA polys) */
static PetscErrorCode PolyMerge(PetscInt nA, const Poly *A[], const PetscReal ca[], Poly *out)
{
  PetscInt tot = 0;
  Map      m;

  PetscFunctionBegin;
  for (PetscInt k = 0; k < nA; k++) tot += A[k]->n;
  PetscCall(MapCreate((size_t)tot, &m));
  out->n = 0;
  PetscCall(PolyReserve(out, PetscMax(tot, 1)));
  for (PetscInt k = 0; k < nA; k++)
    for (PetscInt t = 0; t < A[k]->n; t++) {
      size_t h = MapSlot(&m, A[k]->key[t]);
      if (!m.key[h]) {
        m.key[h]           = A[k]->key[t] + 1;
        m.idx[h]           = out->n;
        out->key[out->n]   = A[k]->key[t];
        out->c[out->n++]   = ca[k] * A[k]->c[t];
      } else out->c[m.idx[h]] += ca[k] * A[k]->c[t];
    }
  PetscCall(MapDestroy(&m));
  PetscFunctionReturn(0);
}

/* out = a * b (out distinct from a, b) */
static PetscErrorCode PolyMul(const Poly *a, const Poly *b, Poly *out)
{
  Map m;

  PetscFunctionBegin;
  PetscCall(MapCreate((size_t)a->n * (size_t)b->n, &m));
  out->n = 0;
  PetscCall(PolyReserve(out, PetscMax(1, a->n * b->n)));
  for (PetscInt s = 0; s < a->n; s++)
    for (PetscInt t = 0; t < b->n; t++) {
      uint64_t key = a->key[s] + b->key[t];
      size_t   h   = MapSlot(&m, key);
      if (!m.key[h]) {
        m.key[h]         = key + 1;
        m.idx[h]         = out->n;
        out->key[out->n] = key;
        out->c[out->n++] = a->c[s] * b->c[t];
      } else out->c[m.idx[h]] += a->c[s] * b->c[t];
    }
  PetscCall(MapDestroy(&m));
  PetscFunctionReturn(0);
}

static PetscErrorCode PolyCopy(const Poly *a, Poly *out)
{
  PetscFunctionBegin;
  PetscCall(PolyReserve(out, PetscMax(1, a->n)));
  out->n = a->n;
  PetscCall(PetscArraycpy(out->key, a->key, a->n));
  PetscCall(PetscArraycpy(out->c, a->c, a->n));
  PetscFunctionReturn(0);
}

static PetscErrorCode PolyPow(const Poly *a, PetscInt e, Poly *out)
{
  Poly t = {0};

  PetscFunctionBegin;
  out->n = 0;
  PetscCall(PolyTerm(out, 1.0, 0));
  for (PetscInt k = 0; k < e; k++) {
    PetscCall(PolyMul(out, a, &t));
    PetscCall(PolyCopy(&t, out));
  }
  PetscCall(PolyDestroy(&t));
  PetscFunctionReturn(0);
}

/* a term c * C^ec S^es kappa^ek * u^eu v^ev w^ew y^ey z^ez */
static PetscErrorCode T8(Poly *p, PetscReal c, unsigned eu, unsigned ev, unsigned ew, unsigned ey, unsigned ez, unsigned ec, unsigned es, unsigned ek)
{
  return PolyTerm(p, c, Unit(XU, eu) | Unit(XV, ev) | Unit(XW, ew) | Unit(XY, ey) | Unit(XZ, ez) | Unit(XC, ec) | Unit(XS, es) | Unit(XK, ek));
}

/* the scalar products of HS.3 in the invariants */
typedef enum { P_X1, P_X2, P_X1P, P_D11P, P_D21P } Prim;
static PetscErrorCode Primitive(Prim which, Poly *p)
{
  PetscFunctionBegin;
  p->n = 0;
  switch (which) {
  case P_X1: /* xi_1^2 = C^2 u + 2CS w + S^2 v */
    PetscCall(T8(p, 1, 1, 0, 0, 0, 0, 2, 0, 0)); PetscCall(T8(p, 2, 0, 0, 1, 0, 0, 1, 1, 0)); PetscCall(T8(p, 1, 0, 1, 0, 0, 0, 0, 2, 0));
    break;
  case P_X2: /* xi_2^2 = S^2 u - 2CS w + C^2 v */
    PetscCall(T8(p, 1, 1, 0, 0, 0, 0, 0, 2, 0)); PetscCall(T8(p, -2, 0, 0, 1, 0, 0, 1, 1, 0)); PetscCall(T8(p, 1, 0, 1, 0, 0, 0, 2, 0, 0));
    break;
  case P_X1P: /* xi_1'^2 = xi_1^2 - 2 kappa z (C y + S z) + kappa^2 z^2 */
    PetscCall(Primitive(P_X1, p));
    PetscCall(T8(p, -2, 0, 0, 0, 1, 1, 1, 0, 1)); PetscCall(T8(p, -2, 0, 0, 0, 0, 2, 0, 1, 1)); PetscCall(T8(p, 1, 0, 0, 0, 0, 2, 0, 0, 2));
    break;
  case P_D11P: /* xi_1.xi_1' = xi_1^2 - kappa z (C y + S z) */
    PetscCall(Primitive(P_X1, p));
    PetscCall(T8(p, -1, 0, 0, 0, 1, 1, 1, 0, 1)); PetscCall(T8(p, -1, 0, 0, 0, 0, 2, 0, 1, 1));
    break;
  case P_D21P: /* xi_2.xi_1' = xi_1.xi_2 - kappa z (S y - C z), xi_1.xi_2 = CS u + (S^2 - C^2) w - CS v */
    PetscCall(T8(p, 1, 1, 0, 0, 0, 0, 1, 1, 0)); PetscCall(T8(p, 1, 0, 0, 1, 0, 0, 0, 2, 0)); PetscCall(T8(p, -1, 0, 0, 1, 0, 0, 2, 0, 0)); PetscCall(T8(p, -1, 0, 1, 0, 0, 0, 1, 1, 0));
    PetscCall(T8(p, -1, 0, 0, 0, 1, 1, 0, 1, 1)); PetscCall(T8(p, 1, 0, 0, 0, 0, 2, 1, 0, 1));
    break;
  }
  PetscFunctionReturn(0);
}

/* ---------------- master integrals (HS.4, HS.5) ---------------- */
#define NG 160
typedef struct {
  PetscInt  d;
  PetscReal pref;                 /* Omega_d / pi */
  PetscReal Ifull[NG], Ihalf[NG]; /* int_R x^n e^-x^2, int_0^inf x^n e^-x^2 */
  PetscReal Arad[NG], Bang[NG];   /* E|A|^m in D = d-1 dims, E cos^r */
  Map       K;                    /* memo of K(a,b,c,l,k) */
  PetscReal *Kval;
  PetscInt   nK, capK;
} Master;

static PetscErrorCode MasterInit(PetscInt d, Master *M)
{
  const PetscReal D = d - 1;

  PetscFunctionBegin;
  M->d    = d;
  M->pref = 2 * PetscPowReal(PETSC_PI, 0.5 * d) / gsl_sf_gamma(0.5 * d) / PETSC_PI;
  for (PetscInt n = 0; n < NG; n++) {
    M->Ifull[n] = (n % 2) ? 0 : gsl_sf_gamma(0.5 * (n + 1));
    M->Ihalf[n] = 0.5 * gsl_sf_gamma(0.5 * (n + 1));
    M->Arad[n]  = PetscExpReal(gsl_sf_lngamma(0.5 * (D + n)) - gsl_sf_lngamma(0.5 * D));
    M->Bang[n]  = (n % 2) ? 0 : PetscExpReal(gsl_sf_lngamma(0.5 * D) + gsl_sf_lngamma(0.5 * (n + 1)) - gsl_sf_lngamma(0.5) - gsl_sf_lngamma(0.5 * (D + n)));
  }
  PetscCall(MapCreate(1 << 16, &M->K));
  M->nK = 0; M->capK = 0; M->Kval = NULL;
  PetscFunctionReturn(0);
}

static PetscReal Binom(PetscInt n, PetscInt k) { return gsl_sf_choose((unsigned)n, (unsigned)k); }

/* HS.5: sigma = e_1, y = G_1, z = g_1 > 0, u = y^2 + P, v = z^2 + Q, w = y z + R, with P, Q, R
   the invariants of the (d-1)-dimensional parts of G and g */
static PetscReal MasterCompute(const Master *M, PetscInt a, PetscInt b, PetscInt c, PetscInt l, PetscInt k)
{
  PetscReal sum = 0;
  for (PetscInt c1 = 0; c1 <= c; c1++) {
    PetscInt r = c - c1;
    if (r % 2 || (c1 + l) % 2) continue;
    for (PetscInt a1 = 0; a1 <= a; a1++)
      for (PetscInt b1 = 0; b1 <= b; b1++) {
        PetscInt  ny = 2 * a1 + c1 + l, nz = 2 * b1 + c1 + k, p = a - a1, q = b - b1;
        PetscReal pair = M->Arad[2 * p + r] * M->Arad[2 * q + r] * M->Bang[r];
        sum += Binom(a, a1) * Binom(b, b1) * Binom(c, c1) * M->Ifull[ny] * M->Ihalf[nz] * pair;
      }
  }
  return M->pref * sum;
}

static PetscErrorCode MasterGet(Master *M, uint64_t key, PetscReal *val)
{
  size_t h = MapSlot(&M->K, key);

  PetscFunctionBegin;
  if (M->K.key[h]) {
    *val = M->Kval[M->K.idx[h]];
    PetscFunctionReturn(0);
  }
  PetscCheck(2 * Ex(key, XU) + Ex(key, XW) + Ex(key, XY) < NG && 2 * Ex(key, XV) + Ex(key, XW) + Ex(key, XZ) < NG, PETSC_COMM_SELF, PETSC_ERR_SUP, "hard-sphere master integral of degree too high");
  *val = MasterCompute(M, Ex(key, XU), Ex(key, XV), Ex(key, XW), Ex(key, XY), Ex(key, XZ));
  if (M->nK == M->capK) {
    M->capK = PetscMax(1024, 2 * M->capK);
    PetscCall(PetscRealloc(sizeof(PetscReal) * M->capK, &M->Kval));
  }
  if (2 * (size_t)(M->nK + 1) > M->K.cap) { /* grow the map, rehash */
    Map big;
    PetscCall(MapCreate(4 * (size_t)M->nK + 16, &big));
    for (size_t s = 0; s < M->K.cap; s++)
      if (M->K.key[s]) {
        size_t t     = MapSlot(&big, M->K.key[s] - 1);
        big.key[t]   = M->K.key[s];
        big.idx[t]   = M->K.idx[s];
      }
    PetscCall(MapDestroy(&M->K));
    M->K = big;
    h    = MapSlot(&M->K, key);
  }
  M->K.key[h]        = key + 1;
  M->K.idx[h]        = M->nK;
  M->Kval[M->nK++]   = *val;
  PetscFunctionReturn(0);
}

/* ---------------- contracted brackets in (C, S, kappa), cached per d ---------------- */
typedef struct {
  PetscInt   nt, maxe;
  unsigned char (*e)[3];
  PetscReal *c;
} ParamPoly;

typedef struct {
  Master     M;
  Poly      *base[3][2][IMMIX_HS_NMAX]; /* T_ell(xi_1', xi_p) xi_1'^(2n) minus its kappa^0 part */
  Poly      *xpow[NE][NE];               /* X1^e1 X2^e2 */
  ParamPoly *tup[3][2][IMMIX_HS_NMAX][NE][NE];
  ParamPoly *tupS2[3][2][IMMIX_HS_NMAX][IMMIX_HS_NMAX][2]; /* S_2 weight on particle 1 or 2 (HS.8) */
} Cache;

/* the caches of every dimension, kept in the ImmixContext (slot IMMIX_CACHE_HARD_SPHERES) */
typedef struct {
  Cache *dim[IMMIX_MAXD + 1];
} HSCache;

static PetscErrorCode CacheDestroy(Cache *C)
{
  PetscFunctionBegin;
  for (int l = 0; l < 3; l++)
    for (int s = 0; s < 2; s++)
      for (int n = 0; n < IMMIX_HS_NMAX; n++) {
        if (C->base[l][s][n]) {
          PetscCall(PolyDestroy(C->base[l][s][n]));
          PetscCall(PetscFree(C->base[l][s][n]));
        }
        for (int a = 0; a < NE; a++)
          for (int b = 0; b < NE; b++) {
            ParamPoly *t = C->tup[l][s][n][a][b];
            if (!t) continue;
            PetscCall(PetscFree2(t->e, t->c));
            PetscCall(PetscFree(t));
          }
        for (int q = 0; q < IMMIX_HS_NMAX; q++)
          for (int w = 0; w < 2; w++) {
            ParamPoly *t = C->tupS2[l][s][n][q][w];
            if (!t) continue;
            PetscCall(PetscFree2(t->e, t->c));
            PetscCall(PetscFree(t));
          }
      }
  for (int a = 0; a < NE; a++)
    for (int b = 0; b < NE; b++)
      if (C->xpow[a][b]) {
        PetscCall(PolyDestroy(C->xpow[a][b]));
        PetscCall(PetscFree(C->xpow[a][b]));
      }
  PetscCall(MapDestroy(&C->M.K));
  PetscCall(PetscFree(C->M.Kval));
  PetscCall(PetscFree(C));
  PetscFunctionReturn(0);
}

static PetscErrorCode HSCacheDestroy(void *p)
{
  HSCache *hc = (HSCache *)p;

  PetscFunctionBegin;
  for (PetscInt d = 0; d <= IMMIX_MAXD; d++)
    if (hc->dim[d]) PetscCall(CacheDestroy(hc->dim[d]));
  PetscCall(PetscFree(hc));
  PetscFunctionReturn(0);
}

static PetscErrorCode HSCacheView(void *p, PetscViewer v)
{
  HSCache *hc = (HSCache *)p;
  PetscInt n  = 0;

  PetscFunctionBegin;
  for (PetscInt d = 0; d <= IMMIX_MAXD; d++) n += hc->dim[d] ? 1 : 0;
  PetscCall(PetscViewerASCIIPrintf(v, "hard-sphere collision brackets: cached for %" PetscInt_FMT " dimension(s)\n", n));
  PetscFunctionReturn(0);
}

/* the bracket cache of dimension d: the mixture's context's, or (no context) a new one the
   caller frees with CacheDestroy when *owned */
static PetscErrorCode GetCache(const ImmixMixture *mix, Cache **C, PetscBool *owned)
{
  const PetscInt d = mix->d;
  HSCache       *hc;

  PetscFunctionBegin;
  PetscCheck(d >= 2 && d <= IMMIX_MAXD, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "hard spheres: dimension d = %" PetscInt_FMT " not allowed (2 <= d <= %d)", d, IMMIX_MAXD);
  *owned = mix->ctx ? PETSC_FALSE : PETSC_TRUE;
  if (*owned) {
    PetscCall(PetscNew(C));
    PetscCall(MasterInit(d, &(*C)->M));
    PetscFunctionReturn(0);
  }
  PetscCall(ImmixContextGetCache(mix->ctx, IMMIX_CACHE_HARD_SPHERES, (void **)&hc));
  if (!hc) {
    PetscCall(PetscNew(&hc));
    PetscCall(ImmixContextSetCache(mix->ctx, IMMIX_CACHE_HARD_SPHERES, hc, HSCacheDestroy, HSCacheView));
  }
  if (!hc->dim[d]) {
    PetscCall(PetscNew(&hc->dim[d]));
    PetscCall(MasterInit(d, &hc->dim[d]->M));
  }
  *C = hc->dim[d];
  PetscFunctionReturn(0);
}

/* T_ell(xi_1', xi_p) xi_1'^(2n), kappa^0 part removed (the loss term, HS.3) */
static PetscErrorCode BuildBase(PetscInt d, PetscInt ell, PetscInt side, PetscInt n, Poly *out)
{
  Poly x1p = {0}, pw = {0}, dot = {0}, T = {0}, tmp = {0}, xp = {0};

  PetscFunctionBegin;
  PetscCall(Primitive(P_X1P, &x1p));
  PetscCall(PolyPow(&x1p, n, &pw));
  if (ell == 0) PetscCall(PolyCopy(&pw, &T));
  else {
    PetscCall(Primitive(side == 1 ? P_D11P : P_D21P, &dot));
    if (ell == 1) PetscCall(PolyCopy(&dot, &T));
    else { /* (xi_p.xi_1')^2 - xi_1'^2 xi_p^2/d */
      const Poly *list[2];
      PetscReal   cf[2] = {1.0, -1.0 / d};
      Poly        sq = {0}, pr = {0};
      PetscCall(Primitive(side == 1 ? P_X1 : P_X2, &xp));
      PetscCall(PolyMul(&dot, &dot, &sq));
      PetscCall(PolyMul(&x1p, &xp, &pr));
      list[0] = &sq; list[1] = &pr;
      PetscCall(PolyMerge(2, list, cf, &T));
      PetscCall(PolyDestroy(&sq));
      PetscCall(PolyDestroy(&pr));
    }
    PetscCall(PolyMul(&T, &pw, &tmp));
    PetscCall(PolyCopy(&tmp, &T));
  }
  out->n = 0;
  for (PetscInt t = 0; t < T.n; t++)
    if (Ex(T.key[t], XK) > 0 && T.c[t] != 0) PetscCall(PolyTerm(out, T.c[t], T.key[t]));
  PetscCall(PolyDestroy(&x1p)); PetscCall(PolyDestroy(&pw)); PetscCall(PolyDestroy(&dot));
  PetscCall(PolyDestroy(&T)); PetscCall(PolyDestroy(&tmp)); PetscCall(PolyDestroy(&xp));
  PetscFunctionReturn(0);
}

static PetscErrorCode GetBase(Cache *C, PetscInt ell, PetscInt side, PetscInt n, Poly **b)
{
  PetscFunctionBegin;
  if (!C->base[ell][side - 1][n]) {
    PetscCall(PetscNew(&C->base[ell][side - 1][n]));
    PetscCall(BuildBase(C->M.d, ell, side, n, C->base[ell][side - 1][n]));
  }
  *b = C->base[ell][side - 1][n];
  PetscFunctionReturn(0);
}

static PetscErrorCode GetXpow(Cache *C, PetscInt e1, PetscInt e2, Poly **x)
{
  PetscFunctionBegin;
  if (!C->xpow[e1][e2]) {
    Poly x1 = {0}, x2 = {0}, p1 = {0}, p2 = {0};
    PetscCall(PetscNew(&C->xpow[e1][e2]));
    PetscCall(Primitive(P_X1, &x1));
    PetscCall(Primitive(P_X2, &x2));
    PetscCall(PolyPow(&x1, e1, &p1));
    PetscCall(PolyPow(&x2, e2, &p2));
    PetscCall(PolyMul(&p1, &p2, C->xpow[e1][e2]));
    PetscCall(PolyDestroy(&x1)); PetscCall(PolyDestroy(&x2)); PetscCall(PolyDestroy(&p1)); PetscCall(PolyDestroy(&p2));
  }
  *x = C->xpow[e1][e2];
  PetscFunctionReturn(0);
}

/* HS.6: E(ell, side, n, e1, e2) = sum over the product base * X1^e1 X2^e2 * z of K, kept as a
   polynomial in (C, S, kappa) */
static PetscErrorCode BuildTuple(Cache *C, PetscInt ell, PetscInt side, PetscInt n, PetscInt e1, PetscInt e2, ParamPoly **out)
{
  Poly      *B = NULL, *X = NULL;
  unsigned   mc = 0, ms = 0, mk = 0;
  PetscReal *acc;
  size_t     na;
  PetscInt   nt = 0;
  ParamPoly *P;

  PetscFunctionBegin;
  PetscCall(GetBase(C, ell, side, n, &B));
  PetscCall(GetXpow(C, e1, e2, &X));
  {
    unsigned bc = 0, bs = 0, bk = 0, xc = 0, xs = 0;
    for (PetscInt t = 0; t < B->n; t++) { bc = PetscMax(bc, Ex(B->key[t], XC)); bs = PetscMax(bs, Ex(B->key[t], XS)); bk = PetscMax(bk, Ex(B->key[t], XK)); }
    for (PetscInt t = 0; t < X->n; t++) { xc = PetscMax(xc, Ex(X->key[t], XC)); xs = PetscMax(xs, Ex(X->key[t], XS)); }
    mc = bc + xc; ms = bs + xs; mk = bk;
  }
  na = (size_t)(mc + 1) * (ms + 1) * (mk + 1);
  PetscCall(PetscCalloc1(na, &acc));
  for (PetscInt s = 0; s < X->n; s++)
    for (PetscInt t = 0; t < B->n; t++) {
      uint64_t  key = X->key[s] + B->key[t] + Unit(XZ, 1); /* the weight sigma.g */
      PetscReal K;
      PetscCall(MasterGet(&C->M, key & 0xffffffffffull, &K));
      if (K == 0) continue;
      acc[((size_t)Ex(key, XC) * (ms + 1) + Ex(key, XS)) * (mk + 1) + Ex(key, XK)] += X->c[s] * B->c[t] * K;
    }
  for (size_t k = 0; k < na; k++) nt += (acc[k] != 0);
  PetscCall(PetscNew(&P));
  PetscCall(PetscMalloc2(PetscMax(nt, 1), &P->e, PetscMax(nt, 1), &P->c));
  P->nt = 0; P->maxe = (PetscInt)PetscMax(mc, PetscMax(ms, mk));
  for (unsigned ec = 0; ec <= mc; ec++)
    for (unsigned es = 0; es <= ms; es++)
      for (unsigned ek = 0; ek <= mk; ek++) {
        PetscReal v = acc[((size_t)ec * (ms + 1) + es) * (mk + 1) + ek];
        if (v == 0) continue;
        P->e[P->nt][0] = (unsigned char)ec; P->e[P->nt][1] = (unsigned char)es; P->e[P->nt][2] = (unsigned char)ek;
        P->c[P->nt++]  = v;
      }
  PetscCall(PetscFree(acc));
  *out = P;
  PetscFunctionReturn(0);
}

static PetscReal EvalParam(const ParamPoly *P, PetscReal Cv, PetscReal Sv, PetscReal kv)
{
  PetscReal pc[256], ps[256], pk[256], sum = 0;
  pc[0] = ps[0] = pk[0] = 1;
  for (PetscInt k = 1; k <= P->maxe; k++) { pc[k] = pc[k - 1] * Cv; ps[k] = ps[k - 1] * Sv; pk[k] = pk[k - 1] * kv; }
  for (PetscInt t = 0; t < P->nt; t++) sum += P->c[t] * pc[P->e[t][0]] * ps[P->e[t][1]] * pk[P->e[t][2]];
  return sum;
}

/* the tuple of (ell, side, n, q, a, b) (HS.6): canonical side and X exponents */
static PetscErrorCode GetTuple(Cache *C, PetscInt ell, PetscInt side, PetscInt n, PetscInt q, PetscInt a, PetscInt b, ParamPoly **P)
{
  PetscInt e1, e2;
  PetscFunctionBegin;
  if (ell == 0) { e1 = a + (side == 1 ? q : 0); e2 = b + (side == 2 ? q : 0); side = 1; } /* T_0 = 1: the side only places V_p^(2q) */
  else { e1 = a + (side == 1 ? q : 0); e2 = b + (side == 2 ? q : 0); }
  if (!C->tup[ell][side - 1][n][e1][e2]) PetscCall(BuildTuple(C, ell, side, n, e1, e2, &C->tup[ell][side - 1][n][e1][e2]));
  *P = C->tup[ell][side - 1][n][e1][e2];
  PetscFunctionReturn(0);
}

/* sum_k c_k P_k (dense merge over the exponents) */
static PetscErrorCode ParamCombine(PetscInt np, ParamPoly *const Ps[], const PetscReal cf[], ParamPoly **out)
{
  PetscInt   me = 0, nt = 0;
  PetscReal *acc;
  ParamPoly *P;
  size_t     w;

  PetscFunctionBegin;
  for (PetscInt k = 0; k < np; k++) me = PetscMax(me, Ps[k]->maxe);
  w = (size_t)me + 1;
  PetscCall(PetscCalloc1(w * w * w, &acc));
  for (PetscInt k = 0; k < np; k++)
    for (PetscInt t = 0; t < Ps[k]->nt; t++) acc[(Ps[k]->e[t][0] * w + Ps[k]->e[t][1]) * w + Ps[k]->e[t][2]] += cf[k] * Ps[k]->c[t];
  for (size_t k = 0; k < w * w * w; k++) nt += (acc[k] != 0);
  PetscCall(PetscNew(&P));
  PetscCall(PetscMalloc2(PetscMax(nt, 1), &P->e, PetscMax(nt, 1), &P->c));
  P->maxe = me;
  for (size_t k = 0; k < w * w * w; k++)
    if (acc[k] != 0) {
      P->e[P->nt][0] = (unsigned char)(k / (w * w)); P->e[P->nt][1] = (unsigned char)((k / w) % w); P->e[P->nt][2] = (unsigned char)(k % w);
      P->c[P->nt++]  = acc[k];
    }
  PetscCall(PetscFree(acc));
  *out = P;
  PetscFunctionReturn(0);
}

/* physical prefactor of HS.6 and the evaluation point (C, S, kappa) */
static PetscReal Evaluate(const ImmixMixture *mix, PetscInt i, PetscInt j, const PetscReal T[], PetscInt ell, PetscInt n, PetscInt side, PetscInt q, const ParamPoly *P)
{
  const PetscInt d   = mix->d;
  PetscReal      thi = 0.5 * mix->m[i] / T[i], thj = 0.5 * mix->m[j] / T[j], thp = side == 1 ? thi : thj;
  PetscReal      thg = thi * thj / (thi + thj), Cv = PetscSqrtReal(thi / (thi + thj)), Sv = PetscSqrtReal(thj / (thi + thj));
  PetscReal      kv = mix->mred[j][i] * (1 + mix->alpha[i][j]) / Sv;
  PetscReal      Nl = ell == 0 ? 1.0 : (ell == 1 ? (PetscReal)d : (PetscReal)((d - 1) * (d + 2)));
  return mix->chi[i][j] * PetscPowRealInt(mix->sigmaij[i][j], d - 1) / PETSC_SQRT2 / PetscSqrtReal(thg) * PetscPowReal(thi, -0.5 * (ell + 2 * n)) * PetscPowReal(thp, -0.5 * (ell + 2 * q)) * EvalParam(P, Cv, Sv, kv) / Nl;
}

static PetscErrorCode CheckArgs(PetscInt ell, PetscInt n, PetscInt side, PetscInt q, PetscInt a, PetscInt b)
{
  PetscFunctionBegin;
  PetscCheck(ell >= 0 && ell <= 2, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "hard-sphere bracket: sector ell = %" PetscInt_FMT " not allowed (0, 1, 2)", ell);
  PetscCheck(n >= 0 && n < IMMIX_HS_NMAX && q >= 0 && q < IMMIX_HS_NMAX && a >= 0 && a <= 2 && b >= 0 && b <= 2, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "hard-sphere bracket: degrees n = %" PetscInt_FMT ", q = %" PetscInt_FMT " (0..%d), a = %" PetscInt_FMT ", b = %" PetscInt_FMT " (0..2) out of range", n, q, IMMIX_HS_NMAX - 1, a, b);
  PetscCheck(side == 1 || side == 2, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "hard-sphere bracket: side = %" PetscInt_FMT " must be 1 or 2", side);
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixHardSpheresBracket(const ImmixMixture *mix, PetscInt i, PetscInt j, const PetscReal T[], PetscInt ell, PetscInt n, PetscInt side, PetscInt q, PetscInt a, PetscInt b, PetscReal *value)
{
  Cache     *C;
  ParamPoly *P;
  PetscBool  owned;

  PetscFunctionBegin;
  PetscCall(CheckArgs(ell, n, side, q, a, b));
  PetscCall(GetCache(mix, &C, &owned));
  PetscCall(GetTuple(C, ell, side, n, q, a, b, &P));
  *value = Evaluate(mix, i, j, T, ell, n, side, q, P);
  if (owned) PetscCall(CacheDestroy(C));
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixHardSpheresBracketS2(const ImmixMixture *mix, PetscInt i, PetscInt j, const PetscReal T[], PetscInt ell, PetscInt n, PetscInt side, PetscInt q, PetscInt on, PetscReal *value)
{
  Cache      *C;
  ParamPoly **slot;
  const PetscInt d = mix->d;
  PetscBool      owned;

  PetscFunctionBegin;
  PetscCall(CheckArgs(ell, n, side, q, 0, 0));
  PetscCheck(on == 1 || on == 2, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "hard-sphere bracket: the S_2 weight is on particle 1 or 2, not %" PetscInt_FMT, on);
  PetscCall(GetCache(mix, &C, &owned));
  slot = &C->tupS2[ell][side - 1][n][q][on - 1];
  if (!*slot) {
    ParamPoly *Ps[3];
    PetscReal  cf[3] = {d * (d + 2) / 8.0, -0.5 * (d + 2), 0.5}; /* S_2(X) = X^2/2 - (d+2) X/2 + d(d+2)/8 */
    for (PetscInt k = 0; k < 3; k++) PetscCall(GetTuple(C, ell, side, n, q, on == 1 ? k : 0, on == 2 ? k : 0, &Ps[k]));
    PetscCall(ParamCombine(3, Ps, cf, slot));
  }
  *value = Evaluate(mix, i, j, T, ell, n, side, q, *slot);
  if (owned) PetscCall(CacheDestroy(C));
  PetscFunctionReturn(0);
}
