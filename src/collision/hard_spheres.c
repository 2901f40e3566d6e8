/*
   Inelastic hard spheres: cooling rates and HCS (HS.8, HS.9), Navier-Stokes coefficients in
   the Sonine approximation of order M (HS.10-HS.14), and the collision-model type
   hard_spheres.  Every collision integral comes from ImmixHardSpheresBracket
   (hs_integrals.c).  Docs: docs/hard_spheres.md.
*/
#include <immix/hard_spheres.h>
#include "collisionimpl.h"
#include <gsl/gsl_errno.h>
#include <gsl/gsl_multiroots.h>
#include <gsl/gsl_sf_gamma.h>

#define NS IMMIX_MAXS

PetscReal ImmixHardSpheresEta0(PetscInt d)
{
  return (d + 2) * gsl_sf_gamma(0.5 * d) * PETSC_SQRT2 / (8 * PetscPowReal(PETSC_PI, 0.5 * (d - 1)));
}

/* G_p = Gamma(d/2 + p)/Gamma(d/2) = <xi^(2p)> of the Maxwellian */
static PetscReal Gp(PetscInt d, PetscInt p)
{
  PetscReal g = 1;
  for (PetscInt k = 0; k < p; k++) g *= 0.5 * d + k;
  return g;
}

static PetscErrorCode CheckMixture(const ImmixMixture *mix)
{
  PetscFunctionBegin;
  PetscCheck(mix->d >= 2 && mix->d <= IMMIX_MAXD, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "hard spheres: dimension d = %" PetscInt_FMT " not allowed (2 <= d <= %d)", mix->d, IMMIX_MAXD);
  for (PetscInt i = 0; i < mix->s; i++) {
    PetscCheck(mix->sigma[i] > 0 && PetscIsNormalReal(mix->sigma[i]), PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "hard spheres: diameter sigma_%" PetscInt_FMT " = %g must be positive", i + 1, (double)mix->sigma[i]);
    PetscCheck(mix->x[i] > 0, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "hard spheres: mole fraction x_%" PetscInt_FMT " = %g must be positive (no impurity limit for hard spheres)", i + 1, (double)mix->x[i]);
  }
  PetscFunctionReturn(0);
}

/* the a2 weight S_2 on particle 1 (onone = 1) or 2 */
static PetscErrorCode BracketS2(const ImmixMixture *mix, PetscInt i, PetscInt j, const PetscReal T[], PetscInt ell, PetscInt n, PetscInt side, PetscInt q, PetscInt onone, PetscReal *v)
{
  PetscFunctionBegin;
  PetscCall(ImmixHardSpheresBracketS2(mix, i, j, T, ell, n, side, q, onone ? 1 : 2, v));
  PetscFunctionReturn(0);
}

/* isotropic collisional moment per particle of species i, sum_j x_j int V^(2n) J_ij / n_i,
   f_k = F_k (1 + a2_k S_2): value0 + sum_k dv[k] a2_k (HS.8) */
static PetscErrorCode IsoMoment(const ImmixMixture *mix, PetscInt i, const PetscReal T[], PetscInt n, PetscReal *v0, PetscReal dv[])
{
  PetscFunctionBegin;
  *v0 = 0;
  for (PetscInt k = 0; k < mix->s; k++) dv[k] = 0;
  for (PetscInt j = 0; j < mix->s; j++) {
    PetscReal b, bi, bj;
    PetscCall(ImmixHardSpheresBracket(mix, i, j, T, 0, n, 1, 0, 0, 0, &b));
    PetscCall(BracketS2(mix, i, j, T, 0, n, 1, 0, 1, &bi));
    PetscCall(BracketS2(mix, i, j, T, 0, n, 1, 0, 0, &bj));
    *v0 += mix->x[j] * b;
    dv[i] += mix->x[j] * bi;
    dv[j] += mix->x[j] * bj;
  }
  PetscFunctionReturn(0);
}

/* the mixture with a context for the bracket cache: mix itself, or (mix->ctx NULL) a copy
   with a temporary context *tmp that the caller destroys (ImmixContextDestroy(tmp) is a
   no-op on NULL) */
static PetscErrorCode WithContext(const ImmixMixture *mix, ImmixMixture *local, const ImmixMixture **use, ImmixContext *tmp)
{
  PetscFunctionBegin;
  *tmp = NULL;
  *use = mix;
  if (mix->ctx) PetscFunctionReturn(0);
  PetscCall(ImmixContextCreate(PETSC_COMM_SELF, tmp));
  *local     = *mix;
  local->ctx = *tmp;
  *use       = local;
  PetscFunctionReturn(0);
}

static PetscErrorCode CoolingRates(const ImmixMixture *mix, const PetscReal T[], const PetscReal a2[], PetscReal zeta[], PetscReal dz[][IMMIX_MAXS])
{
  const PetscInt s = mix->s, d = mix->d;

  PetscFunctionBegin;
  PetscCall(CheckMixture(mix));
  for (PetscInt i = 0; i < s; i++) {
    PetscReal v0, dv[NS], f = -mix->m[i] / (d * T[i]); /* zeta_i = -(m_i/(d T_i)) <V^2 J>_i (HS.8) */
    PetscCall(IsoMoment(mix, i, T, 1, &v0, dv));
    zeta[i] = f * v0;
    for (PetscInt k = 0; k < s; k++) {
      if (a2) zeta[i] += f * dv[k] * a2[k];
      if (dz) dz[i][k] = f * dv[k];
    }
  }
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixHardSpheresCoolingRates(const ImmixMixture *mix, const PetscReal T[], const PetscReal a2[], PetscReal zeta[], PetscReal dz[][IMMIX_MAXS])
{
  ImmixMixture        local;
  const ImmixMixture *use;
  ImmixContext        tmp;
  PetscErrorCode      ierr;

  PetscFunctionBegin;
  PetscCall(WithContext(mix, &local, &use, &tmp));
  ierr = CoolingRates(use, T, a2, zeta, dz); /* the temporary context is freed on the error path too */
  PetscCall(ImmixContextDestroy(&tmp));
  PetscCall(ierr);
  PetscFunctionReturn(0);
}

/* HS.9: the fourth-degree balance linearised in the a2_k, solved for a2 at the temperatures T */
static PetscErrorCode SolveA2(const ImmixMixture *mix, const PetscReal T[], PetscReal a2[], PetscReal z0[], PetscReal dz[][IMMIX_MAXS])
{
  const PetscInt s = mix->s, d = mix->d;
  PetscReal      A[NS * NS], rhs[NS];
  PetscBool      sing;

  PetscFunctionBegin;
  PetscCall(CoolingRates(mix, T, NULL, z0, dz));
  for (PetscInt i = 0; i < s; i++) {
    PetscReal p0, dp[NS], th = 0.5 * mix->m[i] / T[i], W = 2 * mix->m[i] * Gp(d, 2) / (th * th); /* 2 m_i <V^4>_i^M */
    PetscCall(IsoMoment(mix, i, T, 2, &p0, dp));
    rhs[i] = -(mix->m[i] * p0 + W * z0[i]);
    for (PetscInt k = 0; k < s; k++) A[i * s + k] = mix->m[i] * dp[k] + W * (dz[i][k] + (i == k ? z0[i] : 0));
  }
  PetscCall(ImmixDenseSolve(s, A, 1, rhs, a2, NULL, &sing));
  PetscCheck(!sing, PETSC_COMM_SELF, PETSC_ERR_CONV_FAILED, "hard-sphere HCS: the linear system for a2 is singular");
  PetscFunctionReturn(0);
}

typedef struct {
  const ImmixMixture *mix;
  PetscInt            order;
  PetscErrorCode      err;
} HCSCtx;

/* unknowns y_i = ln(T_i/T_s), i < s; T from y with sum x_i T_i = 1 */
static void TemperaturesFromY(const ImmixMixture *mix, const double *y, PetscReal T[])
{
  const PetscInt s = mix->s;
  PetscReal      sum = mix->x[s - 1];
  for (PetscInt i = 0; i < s - 1; i++) sum += mix->x[i] * PetscExpReal(y[i]);
  T[s - 1] = 1.0 / sum;
  for (PetscInt i = 0; i < s - 1; i++) T[i] = T[s - 1] * PetscExpReal(y[i]);
}

static PetscErrorCode HCSResidual(const ImmixMixture *mix, PetscInt order, const PetscReal T[], PetscReal a2[], PetscReal zeta[])
{
  PetscReal z0[NS], dz[NS][NS];

  PetscFunctionBegin;
  if (order >= 1) {
    PetscCall(SolveA2(mix, T, a2, z0, dz));
    for (PetscInt i = 0; i < mix->s; i++) {
      zeta[i] = z0[i];
      for (PetscInt k = 0; k < mix->s; k++) zeta[i] += dz[i][k] * a2[k];
    }
  } else {
    for (PetscInt i = 0; i < mix->s; i++) a2[i] = 0;
    PetscCall(CoolingRates(mix, T, NULL, zeta, NULL));
  }
  PetscFunctionReturn(0);
}

static int HCSFunction(const gsl_vector *y, void *ctx, gsl_vector *f)
{
  HCSCtx   *c = (HCSCtx *)ctx;
  PetscReal T[NS], a2[NS], zeta[NS];
  TemperaturesFromY(c->mix, y->data, T);
  c->err = HCSResidual(c->mix, c->order, T, a2, zeta);
  if (c->err) return GSL_EFAILED;
  for (PetscInt i = 0; i < c->mix->s - 1; i++) gsl_vector_set(f, i, zeta[i] - zeta[c->mix->s - 1]);
  return GSL_SUCCESS;
}

/* the HCS from the initial temperatures Tguess (NULL: equipartition) */
static PetscErrorCode HCSSolve(const ImmixMixture *mix, PetscInt order, const PetscReal Tguess[], ImmixMultiHCS *h)
{
  const PetscInt s = mix->s, d = mix->d;
  PetscReal      T[NS], a2[NS], zeta[NS];

  PetscFunctionBegin;
  PetscCheck(order >= 0 && order <= IMMIX_SONINE_MAX, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "hard spheres: Sonine order %" PetscInt_FMT " not allowed (0 = Maxwellian HCS, 1..%d)", order, IMMIX_SONINE_MAX);
  PetscCall(CheckMixture(mix));
  PetscCall(PetscMemzero(h, sizeof(*h)));
  if (s == 1) T[0] = 1;
  else {
    const gsl_multiroot_fsolver_type *type = gsl_multiroot_fsolver_hybrids;
    gsl_multiroot_fsolver            *sol  = gsl_multiroot_fsolver_alloc(type, (size_t)(s - 1));
    gsl_vector                       *y0   = gsl_vector_calloc((size_t)(s - 1));
    HCSCtx                            c    = {mix, order, 0};
    gsl_multiroot_function            F    = {HCSFunction, (size_t)(s - 1), &c};
    int                               st = GSL_CONTINUE, it = 0;
    PetscReal                         res = 0;
    gsl_error_handler_t              *old = gsl_set_error_handler_off(); /* GSL errors become return codes here */
    if (Tguess) /* warm start (HS.13) */
      for (PetscInt i = 0; i < s - 1; i++) gsl_vector_set(y0, i, PetscLogReal(Tguess[i] / Tguess[s - 1]));
    gsl_multiroot_fsolver_set(sol, &F, y0);
    for (it = 0; !c.err && it < 200 && st == GSL_CONTINUE; it++) {
      if (gsl_multiroot_fsolver_iterate(sol)) break;
      st = gsl_multiroot_test_delta(sol->dx, sol->x, 0, 1e-15);
      if (st == GSL_CONTINUE) st = gsl_multiroot_test_residual(sol->f, 1e-16);
    }
    gsl_set_error_handler(old);
    TemperaturesFromY(mix, sol->x->data, T);
    for (PetscInt i = 0; i < s - 1; i++) res = PetscMax(res, PetscAbsReal(gsl_vector_get(sol->f, i)));
    gsl_multiroot_fsolver_free(sol);
    gsl_vector_free(y0);
    PetscCall(c.err);
    PetscCheck(res < 1e-10, PETSC_COMM_SELF, PETSC_ERR_CONV_FAILED, "hard-sphere HCS: equal cooling rates not reached (residual %g after %d iterations)", (double)res, it);
  }
  PetscCall(HCSResidual(mix, order, T, a2, zeta));
  h->s = s;
  h->lambda = h->lambda_gas = -zeta[s - 1];
  h->fourth_exists = PETSC_TRUE;
  for (PetscInt i = 0; i < s; i++) {
    PetscReal V4 = PetscSqr(2 * T[i] / mix->m[i]) * Gp(d, 2) * (1 + a2[i]) / PetscSqr(2.0 / mix->mbar); /* <V^4>_i / v0^4 */
    h->T[i]       = T[i];
    h->p[i]       = mix->x[i] * T[i];
    h->a2[i]      = a2[i];
    h->V4[i]      = V4;
    h->Lambda4[i] = mix->x[i] * V4;
  }
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixHardSpheresHCS(const ImmixMixture *mix, PetscInt order, ImmixMultiHCS *h)
{
  ImmixMixture        local;
  const ImmixMixture *use;
  ImmixContext        tmp;
  PetscErrorCode      ierr;

  PetscFunctionBegin;
  PetscCall(WithContext(mix, &local, &use, &tmp));
  ierr = HCSSolve(use, order, NULL, h); /* the temporary context is freed on the error path too */
  PetscCall(ImmixContextDestroy(&tmp));
  PetscCall(ierr);
  PetscFunctionReturn(0);
}

/* ---------------- Navier-Stokes coefficients ---------------- */

/* HCS quantities and their x-derivatives along e_j - e_s (HS.13: central differences with
   one Richardson step) */
typedef struct {
  PetscReal T[NS], a2[NS], lambda;
  PetscReal dT[NS][NS], da2[NS][NS], dlambda[NS]; /* [j][i] */
} HSRef;

static PetscErrorCode RefAt(const ImmixMixture *mix, PetscInt order, PetscInt j, PetscReal h, const PetscReal T0[], PetscReal T[], PetscReal a2[], PetscReal *lambda)
{
  ImmixMixture  m = *mix;
  ImmixMultiHCS hc;
  PetscFunctionBegin;
  m.x[j] += h;
  m.x[mix->s - 1] -= h;
  m.rho = 0;
  for (PetscInt i = 0; i < m.s; i++) m.rho += m.x[i] * m.m[i];
  PetscCall(HCSSolve(&m, order, T0, &hc));
  for (PetscInt i = 0; i < m.s; i++) { T[i] = hc.T[i]; a2[i] = hc.a2[i]; }
  *lambda = hc.lambda;
  PetscFunctionReturn(0);
}

static PetscErrorCode Reference(const ImmixMixture *mix, PetscInt order, HSRef *r)
{
  const PetscInt s = mix->s;
  ImmixMultiHCS  hc;

  PetscFunctionBegin;
  PetscCall(HCSSolve(mix, order, NULL, &hc));
  r->lambda = hc.lambda;
  for (PetscInt i = 0; i < s; i++) { r->T[i] = hc.T[i]; r->a2[i] = hc.a2[i]; }
  for (PetscInt j = 0; j < s - 1; j++) {
    PetscReal h = 2e-3 * PetscMin(mix->x[j], mix->x[s - 1]), T[4][NS], A[4][NS], L[4], steps[4] = {h, -h, 0.5 * h, -0.5 * h};
    for (int k = 0; k < 4; k++) PetscCall(RefAt(mix, order, j, steps[k], hc.T, T[k], A[k], &L[k]));
#define RICH(f) ((4 * ((f)[2] - (f)[3]) / h - ((f)[0] - (f)[1]) / (2 * h)) / 3)
    for (PetscInt i = 0; i < s; i++) {
      PetscReal t[4] = {T[0][i], T[1][i], T[2][i], T[3][i]}, a[4] = {A[0][i], A[1][i], A[2][i], A[3][i]};
      r->dT[j][i]  = RICH(t);
      r->da2[j][i] = RICH(a);
    }
    r->dlambda[j] = RICH(L);
#undef RICH
  }
  PetscFunctionReturn(0);
}

/* HS.10: collision matrix of sector ell on the moments mu_(k,q) = w_q m_k n_k <Y V^(2q)>^(1)_k,
   n, q = 0..nb-1, all species: Lmom = Lc Gram^-1 (row-major, size s nb) */
static PetscErrorCode SectorMatrix(const ImmixMixture *mix, const HSRef *r, PetscInt ell, PetscInt nb, PetscReal *Lmom)
{
  const PetscInt s = mix->s, d = mix->d, N = s * nb;
  PetscReal     *Lc, G[IMMIX_HS_NMAX * IMMIX_HS_NMAX], Gi[IMMIX_HS_NMAX * IMMIX_HS_NMAX], Id[IMMIX_HS_NMAX * IMMIX_HS_NMAX];
  PetscReal      Nc = ell == 1 ? d : d * (d + 2.0);
  PetscBool      sing;

  PetscFunctionBegin;
  PetscCall(PetscCalloc1(N * N, &Lc));
  for (PetscInt i = 0; i < s; i++)
    for (PetscInt j = 0; j < s; j++)
      for (PetscInt n = 0; n < nb; n++)
        for (PetscInt q = 0; q < nb; q++) {
          PetscReal b1, b1a, b2, b2a, f = PetscPowRealInt(0.5, n) * mix->m[i] * mix->x[i] * mix->x[j];
          PetscCall(ImmixHardSpheresBracket(mix, i, j, r->T, ell, n, 1, q, 0, 0, &b1));
          PetscCall(BracketS2(mix, i, j, r->T, ell, n, 1, q, 0, &b1a));
          PetscCall(ImmixHardSpheresBracket(mix, i, j, r->T, ell, n, 2, q, 0, 0, &b2));
          PetscCall(BracketS2(mix, i, j, r->T, ell, n, 2, q, 1, &b2a));
          Lc[(i * nb + n) * N + i * nb + q] -= f * (b1 + r->a2[j] * b1a); /* perturbation of f_i */
          Lc[(i * nb + n) * N + j * nb + q] -= f * (b2 + r->a2[i] * b2a); /* perturbation of f_j */
        }
  for (PetscInt k = 0; k < s; k++) {
    PetscReal th = 0.5 * mix->m[k] / r->T[k];
    for (PetscInt n = 0; n < nb; n++)
      for (PetscInt q = 0; q < nb; q++) {
        G[n * nb + q] = PetscPowRealInt(0.5, n) * mix->m[k] * mix->x[k] * PetscPowReal(th, -(PetscReal)(n + q + ell)) * Gp(d, n + q + ell) / Nc;
        Id[n * nb + q] = (n == q);
      }
    PetscCall(ImmixDenseSolve(nb, G, nb, Id, Gi, NULL, &sing)); /* columns of G^-1 stored as rows: Gi[c*nb + r] = (G^-1)_rc */
    PetscCheck(!sing, PETSC_COMM_SELF, PETSC_ERR_PLIB, "hard spheres: singular Gram matrix");
    for (PetscInt row = 0; row < N; row++)
      for (PetscInt c = 0; c < nb; c++) {
        PetscReal sum = 0;
        for (PetscInt q = 0; q < nb; q++) sum += Lc[row * N + k * nb + q] * Gi[c * nb + q];
        Lmom[row * N + k * nb + c] = sum;
      }
  }
  PetscCall(PetscFree(Lc));
  PetscFunctionReturn(0);
}

/* the sector matrix of HS.10 at given temperatures and a2 (internal: the Enskog module, enskog.c) */
PetscErrorCode ImmixHardSpheresSectorMatrixInternal(const ImmixMixture *mix, const PetscReal T[], const PetscReal a2[], PetscInt ell, PetscInt nb, PetscReal *Lmom)
{
  HSRef r;

  PetscFunctionBegin;
  PetscCall(PetscMemzero(&r, sizeof(r)));
  for (PetscInt i = 0; i < mix->s; i++) { r.T[i] = T[i]; r.a2[i] = a2 ? a2[i] : 0; }
  PetscCall(SectorMatrix(mix, &r, ell, nb, Lmom));
  PetscFunctionReturn(0);
}

/* Phi_(i,k) = int V^(2k) f_i^(0) = x_i th_i^-k G_k (1 + a2_i k(k-1)/2) and its derivative along e_j - e_s */
static PetscReal Phi(const ImmixMixture *mix, const HSRef *r, PetscInt i, PetscInt k)
{
  return mix->x[i] * PetscPowRealInt(2 * r->T[i] / mix->m[i], k) * Gp(mix->d, k) * (1 + r->a2[i] * 0.5 * k * (k - 1));
}

static PetscReal DPhi(const ImmixMixture *mix, const HSRef *r, PetscInt j, PetscInt i, PetscInt k)
{
  PetscReal e = (i == j) - (i == mix->s - 1), ck = 0.5 * k * (k - 1), Ti = r->T[i];
  PetscReal g = PetscPowRealInt(2 / mix->m[i], k) * Gp(mix->d, k);
  return g * (e * PetscPowRealInt(Ti, k) * (1 + ck * r->a2[i]) + mix->x[i] * k * PetscPowRealInt(Ti, k - 1) * r->dT[j][i] * (1 + ck * r->a2[i]) + mix->x[i] * PetscPowRealInt(Ti, k) * ck * r->da2[j][i]);
}

static void SetStatus(ImmixCoefStatus *st, PetscBool sing, PetscReal cond)
{
  *st = (sing || !(cond < IMMIX_TRANSPORT_COND_MAX)) ? IMMIX_COEF_DIVERGES : IMMIX_COEF_OK;
}

/* HS.11-HS.12: the full ell = 1 system on n = 0..nb-1, all s nb moments per block
   b = A_1..A_(s-1), B, C (row-major, size (s+1) s nb), before the elimination of j_s */
static PetscErrorCode VectorAssemble(const ImmixMixture *mix, const HSRef *r, PetscInt nb, PetscReal *A, PetscReal *B)
{
  const PetscInt s = mix->s, d = mix->d, N = s * nb, nbk = s + 1, Nt = nbk * N;
  PetscReal     *L, lam = r->lambda;

  PetscFunctionBegin;
  PetscCall(PetscMalloc1(N * N, &L));
  PetscCall(SectorMatrix(mix, r, 1, nb, L));
  PetscCall(PetscArrayzero(A, Nt * Nt));
  for (PetscInt b = 0; b < nbk; b++)
    for (PetscInt fr = 0; fr < N; fr++) {
      PetscInt  i = fr / nb, n = fr % nb, row = b * N + fr;
      PetscReal k = 1 + 2 * n, diag = b < s - 1 ? 0.5 * k : (b == s - 1 ? 0.5 * k + 1 : 0.5 * (k - 1));
      PetscReal wm = PetscPowRealInt(0.5, n) * mix->m[i];
      for (PetscInt fc = 0; fc < N; fc++) A[row * Nt + b * N + fc] = L[fr * N + fc];
      A[row * Nt + row] += lam * diag;
      if (b < s - 1) { /* A_j rows: + lambda'_j (M^B + M^C) */
        A[row * Nt + (s - 1) * N + fr] += r->dlambda[b];
        A[row * Nt + s * N + fr] += r->dlambda[b];
        B[row] = -wm / d * DPhi(mix, r, b, i, n + 1);
      } else if (b == s - 1) { /* p rows: + lambda M^C */
        A[row * Nt + s * N + fr] += lam;
        B[row] = wm * (-Phi(mix, r, i, n + 1) / d + (1 + 2.0 * n / d) * Phi(mix, r, i, n) / mix->rho);
      } else { /* T rows: - (lambda/2) M^B */
        A[row * Nt + (s - 1) * N + fr] -= 0.5 * lam;
        B[row] = -wm * n / d * Phi(mix, r, i, n + 1);
      }
    }
  PetscCall(PetscFree(L));
  PetscFunctionReturn(0);
}

/* the coupled solve: j_s = -sum j_i substituted, row (s, 0) of every block dropped; the
   solution back in the full layout Xf[b][i nb + n] */
static PetscErrorCode VectorSystem(const ImmixMixture *mix, const HSRef *r, PetscInt nb, PetscReal Xf[][NS * IMMIX_HS_NMAX], PetscBool *sing, PetscReal *cond)
{
  const PetscInt s = mix->s, N = s * nb, nr = N - 1, nbk = s + 1, Nf = nbk * N, Nt = nbk * nr, drop = (s - 1) * nb;
  PetscReal     *Af, *Bf, *A, *B, *X;
  PetscInt       map[NS * IMMIX_HS_NMAX];

  PetscFunctionBegin;
  PetscCall(PetscMalloc5(Nf * Nf, &Af, Nf, &Bf, Nt * Nt, &A, Nt, &B, Nt, &X));
  PetscCall(VectorAssemble(mix, r, nb, Af, Bf));
  for (PetscInt f = 0, c = 0; f < N; f++)
    if (f != drop) map[c++] = f;
  for (PetscInt b = 0; b < nbk; b++)
    for (PetscInt ro = 0; ro < nr; ro++) {
      PetscInt fr = b * N + map[ro];
      B[b * nr + ro] = Bf[fr];
      for (PetscInt bc = 0; bc < nbk; bc++)
        for (PetscInt co = 0; co < nr; co++) {
          PetscInt fc = map[co];
          A[(b * nr + ro) * Nt + bc * nr + co] = Af[fr * Nf + bc * N + fc] - (fc % nb == 0 ? Af[fr * Nf + bc * N + drop] : 0);
        }
    }
  PetscCall(ImmixDenseSolve(Nt, A, 1, B, X, cond, sing));
  for (PetscInt b = 0; b < nbk; b++) {
    for (PetscInt ro = 0; ro < nr; ro++) Xf[b][map[ro]] = X[b * nr + ro];
    Xf[b][drop] = 0;
    for (PetscInt i = 0; i < s - 1; i++) Xf[b][drop] -= Xf[b][i * nb];
  }
  PetscCall(PetscFree5(Af, Bf, A, B, X));
  PetscFunctionReturn(0);
}

/* HS.15: the triangular first-Sonine heat flux (GMD06): on the basis n = 0, 1 the mass fluxes
   j^b are those of the M = 1 mass system (jm, full layout, nb = 1), and the heat moments solve
   the rows projected on S_i = (m_i/2) V^2 V_x - ((d+2)/2) T_i V_x = row (i,1) - ((d+2)/2)(T_i/m_i) row (i,0) */
static PetscErrorCode HeatTriangular(const ImmixMixture *mix, const HSRef *r, PetscReal jm[][NS * IMMIX_HS_NMAX], PetscReal Xq[][NS * IMMIX_HS_NMAX], PetscBool *sing, PetscReal *cond)
{
  const PetscInt s = mix->s, d = mix->d, nb = 2, N = s * nb, nbk = s + 1, Nf = nbk * N, Nt = nbk * s;
  PetscReal     *Af, *Bf, *A, *B, *X;

  PetscFunctionBegin;
  PetscCall(PetscMalloc5(Nf * Nf, &Af, Nf, &Bf, Nt * Nt, &A, Nt, &B, Nt, &X));
  PetscCall(VectorAssemble(mix, r, nb, Af, Bf));
  for (PetscInt b = 0; b < nbk; b++)
    for (PetscInt i = 0; i < s; i++) {
      PetscInt  r1 = b * N + i * nb + 1, r0 = b * N + i * nb, ro = b * s + i;
      PetscReal c = 0.5 * (d + 2) * r->T[i] / mix->m[i];
      B[ro] = Bf[r1] - c * Bf[r0];
      for (PetscInt bc = 0; bc < nbk; bc++)
        for (PetscInt k = 0; k < s; k++) {
          PetscInt c1 = bc * N + k * nb + 1, c0 = bc * N + k * nb;
          A[ro * Nt + bc * s + k] = Af[r1 * Nf + c1] - c * Af[r0 * Nf + c1];
          B[ro] -= (Af[r1 * Nf + c0] - c * Af[r0 * Nf + c0]) * jm[bc][k];
        }
    }
  PetscCall(ImmixDenseSolve(Nt, A, 1, B, X, cond, sing));
  for (PetscInt b = 0; b < nbk; b++)
    for (PetscInt i = 0; i < s; i++) Xq[b][i] = X[b * s + i];
  PetscCall(PetscFree5(Af, Bf, A, B, X));
  PetscFunctionReturn(0);
}

static PetscErrorCode Viscosity(const ImmixMixture *mix, const HSRef *r, PetscInt nb, ImmixMultiCoefficients *c)
{
  const PetscInt s = mix->s, d = mix->d, N = s * nb;
  PetscReal     *L, *B, *X;
  PetscBool      sing;

  PetscFunctionBegin;
  PetscCall(PetscMalloc3(N * N, &L, N, &B, N, &X));
  PetscCall(SectorMatrix(mix, r, 2, nb, L));
  for (PetscInt i = 0; i < s; i++)
    for (PetscInt n = 0; n < nb; n++) { /* HS.14: (lambda (k-1)/2 + L) mu = R, k = 2 + 2n */
      L[(i * nb + n) * N + i * nb + n] += r->lambda * 0.5 * (1 + 2 * n);
      B[i * nb + n] = -PetscPowRealInt(0.5, n) * mix->m[i] * (2.0 * n + d + 2) / (d * (d + 2.0)) * Phi(mix, r, i, n + 1);
    }
  PetscCall(ImmixDenseSolve(N, L, 1, B, X, &c->cond[1], &sing));
  SetStatus(&c->visc_status, sing, c->cond[1]);
  c->eta = 0;
  for (PetscInt i = 0; i < s; i++) {
    c->eta_i[i] = c->visc_status == IMMIX_COEF_OK ? -X[i * nb] : IMMIX_INF;
    c->eta += c->eta_i[i];
  }
  PetscCall(PetscFree3(L, B, X));
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixHardSpheresTransport(const ImmixMixture *mix, PetscInt M, ImmixMultiCoefficients *c)
{
  PetscFunctionBegin;
  PetscCall(ImmixHardSpheresTransportReference(mix, M, 1, c));
  PetscFunctionReturn(0);
}

static PetscErrorCode TransportImpl(const ImmixMixture *mix, PetscInt M, PetscInt hcs_order, PetscBool triangular, ImmixMultiCoefficients *c);

PetscErrorCode ImmixHardSpheresTransportReference(const ImmixMixture *mix, PetscInt M, PetscInt hcs_order, ImmixMultiCoefficients *c)
{
  PetscFunctionBegin;
  PetscCall(TransportImpl(mix, M, hcs_order, PETSC_FALSE, c));
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixHardSpheresTransportTriangular(const ImmixMixture *mix, PetscInt hcs_order, ImmixMultiCoefficients *c)
{
  PetscFunctionBegin;
  PetscCall(TransportImpl(mix, 1, hcs_order, PETSC_TRUE, c));
  PetscFunctionReturn(0);
}

static PetscErrorCode TransportSolve(const ImmixMixture *, PetscInt, PetscInt, PetscBool, ImmixMultiCoefficients *);

static PetscErrorCode TransportImpl(const ImmixMixture *mix, PetscInt M, PetscInt hcs_order, PetscBool triangular, ImmixMultiCoefficients *c)
{
  ImmixMixture        local;
  const ImmixMixture *use;
  ImmixContext        tmp;
  PetscErrorCode      ierr;

  PetscFunctionBegin;
  PetscCall(WithContext(mix, &local, &use, &tmp));
  ierr = TransportSolve(use, M, hcs_order, triangular, c); /* the temporary context is freed on the error path too */
  PetscCall(ImmixContextDestroy(&tmp));
  PetscCall(ierr);
  PetscFunctionReturn(0);
}

static PetscErrorCode TransportSolve(const ImmixMixture *mix, PetscInt M, PetscInt hcs_order, PetscBool triangular, ImmixMultiCoefficients *c)
{
  const PetscInt s = mix->s;
  HSRef          r;
  PetscReal      Xf[NS + 1][NS * IMMIX_HS_NMAX], Xq[NS + 1][NS * IMMIX_HS_NMAX];
  PetscBool      sing;

  PetscFunctionBegin;
  PetscCheck(M >= 1 && M <= IMMIX_SONINE_MAX, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "hard-sphere transport: Sonine order M = %" PetscInt_FMT " not allowed (1 <= M <= %d; 0 is the Maxwellian HCS only)", M, IMMIX_SONINE_MAX);
  PetscCheck(hcs_order == 0 || hcs_order == 1, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "hard-sphere transport: reference HCS order %" PetscInt_FMT " not allowed (0 = Maxwellian, 1 = first Sonine)", hcs_order);
  PetscCall(CheckMixture(mix));
  PetscCheck(mix->phi == 0, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "hard-sphere transport: packing fraction phi = %g > 0 needs the Enskog coefficients (ImmixEnskogTransport, M = 1); the dilute Sonine solution has no collisional transfer", (double)mix->phi);
  PetscCall(PetscMemzero(c, sizeof(*c)));
  c->s = s;
  PetscCall(Reference(mix, hcs_order, &r));
  c->lambda = r.lambda;
  /* mass fluxes: n = 0..M-1 */
  if (s > 1) {
    PetscCall(VectorSystem(mix, &r, M, Xf, &sing, &c->cond[0]));
    SetStatus(&c->mass_status, sing, c->cond[0]);
    for (PetscInt i = 0; i < s; i++) {
      for (PetscInt j = 0; j < s - 1; j++) c->D[i][j] = c->mass_status ? IMMIX_INF : -mix->rho * Xf[j][i * M] / (mix->m[i] * mix->m[j]);
      c->Dp[i] = c->mass_status ? IMMIX_INF : -Xf[s - 1][i * M] / mix->rho;
      c->DT[i] = c->mass_status ? IMMIX_INF : -Xf[s][i * M] / mix->rho;
    }
  }
  /* heat flux: n = 0..M coupled, or the triangular M = 1 form (HS.15) */
  if (triangular) {
    if (s == 1) { /* no mass flux */
      for (PetscInt b = 0; b < 2; b++) Xf[b][0] = 0;
    }
    PetscCall(HeatTriangular(mix, &r, Xf, Xq, &sing, &c->cond[2]));
    if (c->mass_status) sing = PETSC_TRUE;
    for (PetscInt b = 0; b <= s; b++)
      for (PetscInt i = 0; i < s; i++) Xf[b][i * (M + 1) + 1] = Xq[b][i];
  } else PetscCall(VectorSystem(mix, &r, M + 1, Xf, &sing, &c->cond[2]));
  SetStatus(&c->heat_status, sing, c->cond[2]);
  c->L = c->kappa = 0;
  for (PetscInt j = 0; j < s - 1; j++) c->Dpp[j] = 0;
  for (PetscInt i = 0; i < s; i++) {
    for (PetscInt j = 0; j < s - 1; j++) {
      c->Dpp_i[i][j] = c->heat_status ? IMMIX_INF : -Xf[j][i * (M + 1) + 1];
      c->Dpp[j] += c->Dpp_i[i][j];
    }
    c->L_i[i]     = c->heat_status ? IMMIX_INF : -Xf[s - 1][i * (M + 1) + 1];
    c->kappa_i[i] = c->heat_status ? IMMIX_INF : -Xf[s][i * (M + 1) + 1];
    c->L += c->L_i[i];
    c->kappa += c->kappa_i[i];
  }
  PetscCall(Viscosity(mix, &r, M, c));
  PetscCall(PetscSNPrintf(c->note, sizeof(c->note), "inelastic hard spheres, Sonine order %d%s (%s HCS reference); units n = T = m_s = sigma_s = 1, time 1/nu_HS", (int)M, triangular ? ", triangular heat flux" : "", hcs_order ? "first-Sonine" : "Maxwellian"));
  PetscFunctionReturn(0);
}

/* ---------------- the collision-model type hard_spheres ---------------- */
static PetscErrorCode HSFrequencies(ImmixCollision coll, const ImmixMixture *mix, const PetscReal T[], PetscReal om[][IMMIX_MAXS])
{
  PetscFunctionBegin;
  PetscCall(ImmixHardSpheresPairFrequencies(mix, T, om));
  PetscFunctionReturn(0);
}

static PetscErrorCode HSHCS(ImmixCollision coll, const ImmixMixture *mix, ImmixMultiHCS *h)
{
  PetscFunctionBegin;
  PetscCall(ImmixHardSpheresHCS(mix, coll->sonine_order, h));
  PetscFunctionReturn(0);
}

static PetscErrorCode HSTransport(ImmixCollision coll, const ImmixMixture *mix, ImmixMultiCoefficients *c)
{
  PetscFunctionBegin;
  PetscCall(ImmixHardSpheresTransport(mix, coll->sonine_order, c));
  PetscFunctionReturn(0);
}

static PetscErrorCode HSSetFromOptions(ImmixCollision coll, PetscOptionItems *PetscOptionsObject)
{
  PetscFunctionBegin;
  PetscOptionsHeadBegin(PetscOptionsObject, "Inelastic hard spheres (no options of their own; -sonine_order M: 0 = Maxwellian HCS, 1 = first Sonine, up to 8)");
  PetscOptionsHeadEnd();
  PetscCheck(coll->sonine_order >= 0 && coll->sonine_order <= IMMIX_SONINE_MAX, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "-sonine_order %" PetscInt_FMT " not allowed for hard spheres (0 = Maxwellian HCS, 1..%d)", coll->sonine_order, IMMIX_SONINE_MAX);
  PetscFunctionReturn(0);
}

static PetscErrorCode HSView(ImmixCollision coll, PetscViewer v)
{
  PetscFunctionBegin;
  PetscCall(PetscViewerASCIIPrintf(v, "inelastic hard spheres (d >= 2, diameters sigma_i), Sonine order %" PetscInt_FMT ": HCS %s; transport %s\n", coll->sonine_order, coll->sonine_order == 0 ? "Maxwellian approximation" : "first Sonine (a2_i linear)", coll->sonine_order == 0 ? "needs order >= 1" : "Sonine approximation of that order on the first-Sonine HCS"));
  PetscCall(PetscViewerASCIIPrintf(v, "units n = T = m_s = sigma_s = 1, time 1/nu_HS, nu_HS = n sigma_s^(d-1) sqrt(2T/m_s)\n"));
  PetscFunctionReturn(0);
}

static PetscErrorCode HSDestroy(ImmixCollision coll)
{
  PetscFunctionBegin;
  coll->data = NULL;
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixCollisionCreate_HardSpheres(ImmixCollision coll)
{
  PetscFunctionBegin;
  coll->caps                = IMMIX_COLLISION_CAP_HCS | IMMIX_COLLISION_CAP_TRANSPORT | IMMIX_COLLISION_CAP_DSMC;
  coll->dsmc_kernel         = IMMIX_DSMC_KERNEL_HARD_SPHERES;
  coll->ops->frequencies    = HSFrequencies;
  coll->ops->hcs            = HSHCS;
  coll->ops->transport      = HSTransport;
  coll->ops->setfromoptions = HSSetFromOptions;
  coll->ops->view           = HSView;
  coll->ops->destroy        = HSDestroy;
  coll->data                = NULL;
  PetscFunctionReturn(0);
}
