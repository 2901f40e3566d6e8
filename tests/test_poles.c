/*
   Poles of the Navier-Stokes coefficients and of zeta^(2) (docs/transport.md sect. 11).
   - factorisation: the determinants of T.3, T.4, T.5 (6x6 Sigma) and T.10.8, by GSL LU,
     equal the products of the analytic factors (T.11.1-T.11.4)
   - location: each pole is found by Brent root finding (gsl_root_fsolver_brent) on its
     analytic factor as a function of mu; at mu_pole (1 -+ 10^-k) the coefficient it
     reaches (pole_tol = 0, i.e. unflagged) has opposite signs and grows as 1/distance
   - flags: rows with relative factor distance < pole_tol carry status POLE and the
     coefficient is +inf; rows outside are ok and finite; a 1e-9-wide sweep around the
     fig. 3 pole at x1 = 1e-4 has no finite |D| > 1e6 marked ok
   - the tolerance is honoured by the PETSc and the direct path, and never changes a value
     outside it
   - single gas: the kappa pole at alpha = (4 - d)/(3d)
   - fuzz: random tracer and finite-x1 parameter sets: every non-finite value carries a
     non-ok status; d = 1 tracer: chi22 + 3 lambda2/2 = 0 identically (pole:heat)
   - x2 -> 0 (x1 = 1 - 1e-9, light species 2 in its ordered phase): the huge D'', L, kappa
     are the genuine 1/x2^2, 1/x2 divergences, with closed-form limits, not poles
*/
#include <immix/transport.h>
#include <immix/hcs.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>
#include <gsl/gsl_roots.h>
#include <string.h>
#include "check.h"
#include "fixtures.h"

typedef struct {
  PetscInt        d;
  PetscReal       x1, a11, a22, a12;
  ImmixPoleFactor f;
} Family;

static ImmixMixture FamilyMix(const Family *F, PetscReal mu)
{
  return Mix(F->d, mu, F->x1, F->a11, F->a22, F->a12);
}

/* the signed analytic factor F->f at mass ratio mu (the function Brent solves) */
static double FactorOfMu(double mu, void *ctx)
{
  const Family         *F = (const Family *)ctx;
  ImmixMixture          m = FamilyMix(F, mu);
  ImmixTransportSystems s;
  ImmixTransportPoles   P;

  PetscCallAbort(PETSC_COMM_SELF, ImmixTransportAssemble(&m, IMMIX_CUMULANT_GAUSSIAN, &s));
  PetscCallAbort(PETSC_COMM_SELF, ImmixTransportPolesCompute(&m, &s, &P));
  return P.value[F->f];
}

/* Brent on [lo, hi] to 1e-15 relative */
static PetscErrorCode Locate(Family *F, PetscReal lo, PetscReal hi, PetscReal *root)
{
  gsl_function       fn = {FactorOfMu, F};
  gsl_root_fsolver  *s  = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  int                status;

  PetscFunctionBegin;
  status = gsl_root_fsolver_set(s, &fn, lo, hi);
  PetscCheck(status == GSL_SUCCESS, PETSC_COMM_SELF, PETSC_ERR_PLIB, "factor %s does not change sign on [%g, %g]", ImmixTransportPoleName(F->f), (double)lo, (double)hi);
  for (int it = 0; it < 200; it++) {
    gsl_root_fsolver_iterate(s);
    *root = gsl_root_fsolver_root(s);
    if (gsl_root_test_interval(gsl_root_fsolver_x_lower(s), gsl_root_fsolver_x_upper(s), 0, 1e-15) == GSL_SUCCESS) break;
  }
  gsl_root_fsolver_free(s);
  PetscFunctionReturn(0);
}

/* ---- factorisation (T.11.1-T.11.4) ---- */
static double LUDet(int n, const PetscReal *A)
{
  double          a[36];
  size_t          perm[6];
  int             sg;
  gsl_permutation P = {(size_t)n, perm};
  gsl_matrix_view M = gsl_matrix_view_array(a, (size_t)n, (size_t)n);

  for (int k = 0; k < n * n; k++) a[k] = A[k];
  gsl_linalg_LU_decomp(&M.matrix, &P, &sg);
  return gsl_linalg_LU_det(&M.matrix, sg);
}

static PetscErrorCode CheckFactorisation(ImmixMixture m)
{
  ImmixTransportSystems s;
  ImmixTransportPoles   P;
  ImmixHCS              h;
  PetscReal             sQ, K, lam, d = (PetscReal)m.d, C[9], Q[2][2], *v;
  char                  nm[200], tag[120];

  PetscFunctionBegin;
  PetscCall(PetscSNPrintf(tag, sizeof(tag), "d=%d mu=%g x1=%g a=(%g,%g,%g)", (int)m.d, (double)m.mu, (double)m.x1, (double)m.alpha[0][0], (double)m.alpha[1][1], (double)m.alpha[0][1]));
  PetscCall(ImmixTransportAssemble(&m, IMMIX_CUMULANT_GAUSSIAN, &s));
  PetscCall(ImmixTransportPolesCompute(&m, &s, &P));
  v   = P.value;
  lam = s.hcs.lambda;
  PetscCall(PetscSNPrintf(nm, sizeof(nm), "T.11.1 det(mass) = m1 rho (nu_D + lambda/2)^2 (nu_D + lambda) %s", tag));
  CheckClose(nm, LUDet(3, &s.mass[0][0]), m.m[0] * m.rho * PetscSqr(v[IMMIX_POLE_MASS_HALF]) * v[IMMIX_POLE_MASS_FULL], 1e-11, 0);
  PetscCall(PetscSNPrintf(nm, sizeof(nm), "T.11.2 det(visc) = (tau_min + lambda/2)(tau_max + lambda/2) %s", tag));
  CheckClose(nm, LUDet(2, &s.visc[0][0]), v[IMMIX_POLE_VISC_MIN] * v[IMMIX_POLE_VISC_MAX], 1e-11, 0);
  PetscCall(PetscSNPrintf(nm, sizeof(nm), "T.11.3 det(Sigma) = det(chi + 3lambda/2)^2 det(chi + 2lambda) %s", tag));
  CheckClose(nm, LUDet(6, &s.heat[0][0]), PetscSqr(v[IMMIX_POLE_HEAT32_MIN] * v[IMMIX_POLE_HEAT32_MAX]) * v[IMMIX_POLE_HEAT2_MIN] * v[IMMIX_POLE_HEAT2_MAX], 1e-10, 0);
  PetscCall(ImmixHCSCompute(&m, &h));
  PetscCall(ImmixHCSSecondDegreeMatrix(&m, Q));
  ImmixTransportScalarOperator(&m, Q, h.p, &sQ, &K);
  /* T.10.8 matrix (cooling.c) */
  C[0] = 0.5 * d * (lam - K), C[1] = 0.5 * d * s.der.dlambda_dx1, C[2] = C[1];
  C[3] = 0, C[4] = 0.5 * d * (2 * lam - K), C[5] = 0.5 * d * lam;
  C[6] = 0, C[7] = -0.25 * d * lam, C[8] = 0.5 * d * (0.5 * lam - K);
  PetscCall(PetscSNPrintf(nm, sizeof(nm), "T.11.4 det(T.10.8) = (d/2)^3 (lambda - K)^2 (3lambda/2 - K) %s", tag));
  CheckClose(nm, LUDet(3, C), PetscPowRealInt(0.5 * d, 3) * PetscSqr(v[IMMIX_POLE_COOL1]) * v[IMMIX_POLE_COOL32], 1e-11, 0);
  PetscFunctionReturn(0);
}

/* ---- the coefficient a pole reaches, unflagged (pole_tol = 0) ---- */
typedef enum { COEF_D, COEF_DP, COEF_KAPPA, COEF_ZETA2 } Coef;
static const char *const coef_names[] = {"D", "Dp", "kappa", "zeta2 Z0"};

static PetscErrorCode CoefAt(const Family *F, PetscReal mu, Coef c, PetscReal tol, PetscReal *val, ImmixTransport *t)
{
  ImmixMixture    m = FamilyMix(F, mu);
  PetscReal       Z[3], y[3];
  ImmixCoefStatus st;

  PetscFunctionBegin;
  PetscCall(ImmixTransportComputeDirectTol(&m, IMMIX_CUMULANT_GAUSSIAN, tol, t));
  switch (c) {
  case COEF_D: *val = t->D; break;
  case COEF_DP: *val = t->Dp; break;
  case COEF_KAPPA: *val = t->kappa; break;
  default:
    PetscCall(ImmixTransportSecondOrderCoolingTol(&m, t, tol, Z, y, &st));
    *val = Z[0];
  }
  PetscFunctionReturn(0);
}

static ImmixCoefStatus StatusOf(const ImmixTransport *t, Coef c)
{
  return c == COEF_KAPPA ? t->heat_status : (c == COEF_ZETA2 ? t->cool2_status : t->mass_status);
}

/* (a): opposite signs at mu0 (1 -+ 10^-k) and |value| x 10^-k constant (1/distance) */
static PetscErrorCode CheckBlowUp(const Family *F, PetscReal mu0, Coef c, const char tag[])
{
  PetscReal      vm[3], vp[3];
  ImmixTransport t;
  char           nm[256];
  PetscBool      signs = PETSC_TRUE;

  PetscFunctionBegin;
  for (int k = 0; k < 3; k++) {
    PetscReal delta = PetscPowReal(10, -(6 + k));
    PetscCall(CoefAt(F, mu0 * (1 - delta), c, 0, &vm[k], &t));
    PetscCall(CoefAt(F, mu0 * (1 + delta), c, 0, &vp[k], &t));
    signs = (PetscBool)(signs && vm[k] * vp[k] < 0);
  }
  printf("# %s: %s at mu0(1 -+ 1e-6) = %.6g, %.6g; (1 -+ 1e-8) = %.6g, %.6g\n", tag, coef_names[c], vm[0], vp[0], vm[2], vp[2]);
  PetscCall(PetscSNPrintf(nm, sizeof(nm), "%s: %s changes sign across mu0 (1 -+ 1e-6, 1e-7, 1e-8)", tag, coef_names[c]));
  CheckTrue(nm, signs);
  PetscCall(PetscSNPrintf(nm, sizeof(nm), "%s: |%s| grows as 1/distance: |v(1e-8)|/|v(1e-7)| = 10", tag, coef_names[c]));
  CheckClose(nm, PetscAbsReal(vm[2] / vm[1]), 10, 0.01, 0);
  PetscCall(PetscSNPrintf(nm, sizeof(nm), "%s: |%s| grows as 1/distance on the other side", tag, coef_names[c]));
  CheckClose(nm, PetscAbsReal(vp[2] / vp[1]), 10, 0.01, 0);
  PetscFunctionReturn(0);
}

/* (b): dist < tol <=> status POLE and value inf; else ok and finite (delta ladder on both sides) */
static PetscErrorCode CheckFlags(const Family *F, PetscReal mu0, Coef c, const char tag[])
{
  const PetscReal tol = IMMIX_TRANSPORT_POLE_TOL;
  PetscInt        nin = 0, nout = 0, nbad = 0;
  char            nm[256];
  PetscBool       reported = PETSC_FALSE;

  PetscFunctionBegin;
  for (int k = 2; k <= 13; k++)
    for (int side = -1; side <= 1; side += 2) {
      ImmixTransport  t;
      PetscReal       v, mu = mu0 * (1 + side * PetscPowReal(10, -k));
      PetscBool       in;
      ImmixCoefStatus st;
      PetscCall(CoefAt(F, mu, c, tol, &v, &t));
      in = (PetscBool)(t.poles.dist[F->f] < tol);
      st = StatusOf(&t, c);
      if (in) {
        nin++;
        if (!(st == IMMIX_COEF_POLE && PetscIsInfReal(v) && strncmp(t.note, "pole:", 5) == 0)) nbad++;
      } else {
        nout++;
        if (!(st == IMMIX_COEF_OK && PetscIsNormalReal(v))) nbad++;
      }
      if (nbad && !reported) {
        reported = PETSC_TRUE;
        printf("# first bad row: mu = %.15g dist %.3e status %d value %g note '%s'\n", (double)mu, (double)t.poles.dist[F->f], (int)st, (double)v, t.note);
      }
    }
  printf("# %s: %d rows within pole_tol = %.0e, %d outside\n", tag, (int)nin, (double)tol, (int)nout);
  PetscCall(PetscSNPrintf(nm, sizeof(nm), "%s: rows within pole_tol are POLE with %s = inf, rows outside ok and finite (%d in, %d out)", tag, coef_names[c], (int)nin, (int)nout));
  CheckTrue(nm, nbad == 0 && nin > 0 && nout > 0);
  PetscFunctionReturn(0);
}

static PetscErrorCode CheckPole(Family F, PetscReal lo, PetscReal hi, Coef c, PetscReal expect, PetscReal *root)
{
  char tag[200], nm[256];

  PetscFunctionBegin;
  PetscCall(Locate(&F, lo, hi, root));
  PetscCall(PetscSNPrintf(tag, sizeof(tag), "%s = 0, d=%d x1=%g a=(%g,%g,%g), mu0=%.12g", ImmixTransportPoleName(F.f), (int)F.d, (double)F.x1, (double)F.a11, (double)F.a22, (double)F.a12, (double)*root));
  printf("# pole %s\n", tag);
  if (expect > 0) {
    PetscCall(PetscSNPrintf(nm, sizeof(nm), "%s: Brent root at the measured location", tag));
    CheckClose(nm, *root, expect, 1e-10, 0);
  }
  PetscCall(CheckBlowUp(&F, *root, c, tag));
  PetscCall(CheckFlags(&F, *root, c, tag));
  PetscFunctionReturn(0);
}

/* fig. 3 system, x1 = 1e-4: a sweep 1e-9 wide around the issue's point has no ok row with |D| > 1e6 */
static PetscErrorCode CheckIssueSweep(void)
{
  PetscInt nflag = 0, nbad = 0, nbig = 0, n = 301;

  PetscFunctionBegin;
  for (PetscInt k = 0; k < n; k++) {
    ImmixMixture   m = Mix(2, 4.94138384834 - 0.5e-9 + 1e-9 * k / (n - 1), 1e-4, 0.9, 0.6, 0.9);
    ImmixTransport t;
    PetscCall(ImmixTransportComputeDirect(&m, IMMIX_CUMULANT_GAUSSIAN, &t));
    if (t.mass_status == IMMIX_COEF_POLE) nflag++;
    if (t.mass_status == IMMIX_COEF_OK && PetscAbsReal(t.D) > 1e6) nbad++;
    if (PetscIsNormalReal(t.D) && PetscAbsReal(t.D) > 1e6) nbig++;
  }
  printf("# fig. 3, x1 = 1e-4, mu in 4.94138384834 -+ 5e-10: %d of %d rows pole:mass\n", (int)nflag, (int)n);
  CheckTrue("fig. 3 x1 = 1e-4, 301 rows 1e-9 wide around mu = 4.94138384834: all pole:mass, none ok with finite |D| > 1e6", nflag == n && nbad == 0 && nbig == 0);
  PetscFunctionReturn(0);
}

/* the tolerance is honoured by both paths: PETSc solver (SetPoleTolerance) = direct path */
static PetscErrorCode CheckTolerance(PetscReal mu0)
{
  ImmixTransportSolver solver;
  ImmixMixture         m = Mix(2, mu0 * (1 + 1e-5), 1e-4, 0.9, 0.6, 0.9);
  ImmixTransport       a, b, c, e;
  char                 nm[200];

  PetscFunctionBegin;
  PetscCall(ImmixTransportSolverCreate(PETSC_COMM_SELF, &solver));
  PetscCall(ImmixTransportSolverSolve(solver, &m)); /* default 1e-6 */
  PetscCall(ImmixTransportSolverGetBinary(solver, &a));
  PetscCall(ImmixTransportSolverSetPoleTolerance(solver, 1e-3));
  PetscCall(ImmixTransportSolverSolve(solver, &m));
  PetscCall(ImmixTransportSolverGetBinary(solver, &b));
  PetscCall(ImmixTransportSolverDestroy(&solver));
  PetscCall(ImmixTransportComputeDirectTol(&m, IMMIX_CUMULANT_GAUSSIAN, 1e-3, &c));
  PetscCall(ImmixTransportComputeDirectTol(&m, IMMIX_CUMULANT_GAUSSIAN, 0, &e));
  PetscCall(PetscSNPrintf(nm, sizeof(nm), "fig. 3 x1 = 1e-4, mu = mu0(1 + 1e-5) (pole_dist %.2e): ok at pole_tol 1e-6, pole:mass at 1e-3 (PETSc and direct paths)", (double)a.pole_dist));
  CheckTrue(nm, a.pole_dist > 1e-6 && a.pole_dist < 1e-3 && a.mass_status == IMMIX_COEF_OK && PetscIsNormalReal(a.D) && b.mass_status == IMMIX_COEF_POLE && PetscIsInfReal(b.D) && c.mass_status == IMMIX_COEF_POLE && PetscIsInfReal(c.Dp) && b.visc_status == IMMIX_COEF_OK);
  CheckClose("  ... the unflagged value is the same at pole_tol 1e-6 and 0 (flags never change a value outside the tolerance)", a.D, e.D, 1e-12, 0);
  PetscFunctionReturn(0);
}

/*
   Single IMM gas (mechanically equivalent species, any x1): chi + 2 lambda = 0 with
   chi22 (4.23) and lambda = -(1 - a^2)/(2d) at a = (4 - d)/(3d) -- the known divergence of
   the single-gas thermal conductivity (kappa* ~ 1/(nu_kappa - 2 zeta*)): d = 2: 1/3, d = 3: 1/9.
*/
static PetscErrorCode CheckSingleGasHeatPole(void)
{
  char nm[200];

  PetscFunctionBegin;
  for (PetscInt d = 2; d <= 3; d++) {
    PetscReal      a = (4.0 - d) / (3.0 * d);
    ImmixMixture   m = Mix(d, 1, 0.3, a, a, a), lo = Mix(d, 1, 0.3, a * (1 - 1e-4), a * (1 - 1e-4), a * (1 - 1e-4)), hi = Mix(d, 1, 0.3, a * (1 + 1e-4), a * (1 + 1e-4), a * (1 + 1e-4));
    ImmixTransport t, tl, th;
    PetscCall(ImmixTransportComputeDirect(&m, IMMIX_CUMULANT_GAUSSIAN, &t));
    PetscCall(ImmixTransportComputeDirect(&lo, IMMIX_CUMULANT_GAUSSIAN, &tl));
    PetscCall(ImmixTransportComputeDirect(&hi, IMMIX_CUMULANT_GAUSSIAN, &th));
    PetscCall(PetscSNPrintf(nm, sizeof(nm), "single gas d=%d alpha = (4-d)/(3d) = %.6g: chi + 2lambda = 0 (pole:heat, kappa inf); at alpha (1 -+ 1e-4) ok, kappa changes sign", (int)d, (double)a));
    CheckTrue(nm, t.pole_dist < 1e-14 && (t.pole_nearest == IMMIX_POLE_HEAT2_MIN || t.pole_nearest == IMMIX_POLE_HEAT2_MAX) && t.heat_status == IMMIX_COEF_POLE && PetscIsInfReal(t.kappa) && strncmp(t.note, "pole:heat", 9) == 0 && tl.heat_status == IMMIX_COEF_OK && th.heat_status == IMMIX_COEF_OK && tl.kappa * th.kappa < 0);
  }
  PetscFunctionReturn(0);
}

/* ---- fuzz: every non-finite value carries a non-ok status ---- */
static unsigned long long rng = 20261215ULL;
static double             Uniform(void)
{
  rng = rng * 6364136223846793005ULL + 1442695040888963407ULL;
  return (double)(rng >> 11) * (1.0 / 9007199254740992.0);
}

static PetscBool Finite(int n, const PetscReal v[])
{
  for (int k = 0; k < n; k++)
    if (!PetscIsNormalReal(v[k]) && v[k] != 0) return PETSC_FALSE;
  return PETSC_TRUE;
}

/* mass (D, Dp, D', D_D0, Dp_Dp0), visc (eta's), heat (D'', L, kappa, partials) */
static PetscBool Unexplained(const ImmixTransport *t)
{
  const PetscReal m[] = {t->D, t->Dp, t->Dprime, t->D_D0}, v[] = {t->eta, t->eta1, t->eta2, t->eta_etadis}, h[] = {t->Dpp, t->Dpp1, t->Dpp2, t->L, t->L1, t->L2, t->kappa, t->kappa1, t->kappa2};
  return (PetscBool)((!Finite(4, m) && t->mass_status == IMMIX_COEF_OK) || (!Finite(4, v) && t->visc_status == IMMIX_COEF_OK) || (!Finite(9, h) && t->heat_status == IMMIX_COEF_OK) || (t->note[0] == 0 && (t->mass_status || t->visc_status || t->heat_status)));
}

static PetscErrorCode FuzzTracer(PetscInt n)
{
  PetscInt ninf = 0, nbad = 0, npole = 0;
  char     nm[200];

  PetscFunctionBegin;
  for (PetscInt r = 0; r < n; r++) {
    PetscInt       d  = 1 + (PetscInt)(5 * Uniform());
    PetscReal      mu = PetscPowReal(10, -3 + 6 * Uniform()), a11 = Uniform(), a22 = Uniform(), a12 = Uniform();
    ImmixMixture   m  = Mix(d, mu, 0, a11, a22, a12);
    ImmixTransport t;
    PetscReal      Dself;
    ImmixHCS       h;
    m.tracer = PETSC_TRUE;
    PetscCall(ImmixTransportTracer(&m, 1e-6, &t));
    PetscCall(ImmixHCSCompute(&m, &h));
    PetscCall(ImmixTransportSelfDiffusion(&m, h.lambda, h.p1_over_x1, &Dself, NULL));
    if (t.note[0]) ninf++;
    if (strncmp(t.note, "pole:", 5) == 0) npole++;
    if (Unexplained(&t) || (!PetscIsNormalReal(Dself) && t.note[0] == 0)) {
      nbad++;
      if (nbad <= 5) printf("# unexplained inf: tracer d=%d mu=%g a=(%g,%g,%g) status '%s'\n", (int)d, (double)mu, (double)a11, (double)a22, (double)a12, t.note);
    }
  }
  printf("# tracer fuzz: %d sets, %d with a non-ok status (%d start with pole:)\n", (int)n, (int)ninf, (int)npole);
  PetscCall(PetscSNPrintf(nm, sizeof(nm), "tracer fuzz (%d random sets, d = 1..5, mu in [1e-3, 1e3]): every inf (incl. Dself_D0) carries a non-ok status", (int)n));
  CheckTrue(nm, nbad == 0);
  PetscFunctionReturn(0);
}

static PetscErrorCode FuzzFinite(PetscInt n)
{
  PetscInt nbad = 0, nflag = 0, nmiss = 0;
  char     nm[200];

  PetscFunctionBegin;
  for (PetscInt r = 0; r < n; r++) {
    PetscInt       d  = 2 + (PetscInt)(4 * Uniform());
    PetscReal      mu = PetscPowReal(10, -3 + 6 * Uniform()), x1 = PetscPowReal(10, -9 * Uniform()) * (1 - 1e-9), a11 = Uniform(), a22 = Uniform(), a12 = Uniform();
    ImmixMixture   m  = Mix(d, mu, x1, a11, a22, a12);
    ImmixTransport t;
    PetscCall(ImmixTransportComputeDirect(&m, IMMIX_CUMULANT_GAUSSIAN, &t));
    if (Unexplained(&t)) nbad++;
    if (t.pole_dist < IMMIX_TRANSPORT_POLE_TOL) nflag++;
    /* ok rows are outside the tolerance of every factor that reaches them */
    for (int f = 0; f < IMMIX_POLE_NFACTORS; f++) {
      ImmixPoleSystem sys = ImmixTransportPoleSystem((ImmixPoleFactor)f);
      ImmixCoefStatus st  = sys == IMMIX_POLESYS_MASS ? t.mass_status : sys == IMMIX_POLESYS_VISC ? t.visc_status : sys == IMMIX_POLESYS_HEAT ? t.heat_status : t.cool2_status;
      if (t.poles.dist[f] < IMMIX_TRANSPORT_POLE_TOL && st == IMMIX_COEF_OK) nmiss++;
    }
  }
  printf("# finite-x1 fuzz: %d sets, %d within the pole tolerance\n", (int)n, (int)nflag);
  PetscCall(PetscSNPrintf(nm, sizeof(nm), "finite-x1 fuzz (%d random sets): every inf carries a status, no factor within pole_tol leaves its system ok", (int)n));
  CheckTrue(nm, nbad == 0 && nmiss == 0);
  PetscFunctionReturn(0);
}

/* d = 1: chi22 (4.23) + 3 lambda2^(0)/2 = 3(1 - a^2)/4 - 3(1 - a^2)/4 = 0 for every alpha22 */
static PetscErrorCode CheckTracerD1(void)
{
  const PetscReal a22[] = {0.2, 0.5, 0.9};
  char            nm[200];

  PetscFunctionBegin;
  for (int k = 0; k < 3; k++) {
    ImmixMixture   m = Mix(1, 0.44, 0, 0.85, a22[k], 0.38);
    ImmixTransport t;
    m.tracer = PETSC_TRUE;
    PetscCall(ImmixTransportTracer(&m, 1e-6, &t));
    PetscCall(PetscSNPrintf(nm, sizeof(nm), "tracer d=1 mu=0.44 a=(0.85,%g,0.38): chi22 + 3lambda/2 = 0 identically, status pole:heat, L kappa inf, D eta finite ok", (double)a22[k]));
    CheckTrue(nm, t.poles.dist[IMMIX_POLE_HEAT32_MIN] + t.poles.dist[IMMIX_POLE_HEAT32_MAX] < IMMIX_INF && PetscMin(t.poles.dist[IMMIX_POLE_HEAT32_MIN], t.poles.dist[IMMIX_POLE_HEAT32_MAX]) < 1e-14 && t.heat_status == IMMIX_COEF_POLE && PetscIsInfReal(t.kappa) && PetscIsInfReal(t.L) && strncmp(t.note, "pole:heat", 9) == 0 && t.mass_status == IMMIX_COEF_OK && PetscIsNormalReal(t.D) && t.visc_status == IMMIX_COEF_OK);
  }
  PetscFunctionReturn(0);
}

/*
   x2 = 1 - x1 -> 0 with species 2 a light tracer in its ordered phase (d = 4, mu = 1388,
   alpha = (0.05, 0.71, 1)): the species-2 rows of T.5 decouple (chi21 = O(x2)), and with
   Gaussian W_2 = (d+2)/2 p2s^2/x2 (m2 = 1), dW_2/dx1 = (d+2)/2 [(p2s/x2)^2 + 2 (p2s/x2) p2s'],
     x2^2 D''_2 -> (d+2)/2 p2s^2/(c + 3l/2),
     x2 L_2     -> (d+2)/2 p2s^2 c/((c + 3l/2)(c + 2l)),
     x2 kappa_2 -> (d+2)/2 p2s^2 (c + 3l)/((c + 3l/2)(c + 2l)),   c = chi22, l = lambda
   (docs/transport.md sect. 11); relative corrections O(x2).
*/
static PetscErrorCode CheckLightTracerLimit(void)
{
  const PetscReal x2s[] = {1e-7, 1e-9};
  char            nm[256];

  PetscFunctionBegin;
  for (int k = 0; k < 2; k++) {
    ImmixMixture          m = Mix(4, 1388, 1 - x2s[k], 0.05, 0.71, 1);
    ImmixTransportSystems s;
    ImmixTransport        t;
    PetscReal             x2 = m.x[1], d = 4, p2, c, l, W;
    PetscCall(ImmixTransportAssemble(&m, IMMIX_CUMULANT_GAUSSIAN, &s));
    PetscCall(ImmixTransportComputeDirect(&m, IMMIX_CUMULANT_GAUSSIAN, &t));
    p2 = s.hcs.p[1];
    c  = s.chi[1][1];
    l  = s.hcs.lambda;
    W  = 0.5 * (d + 2) * p2 * p2;
    printf("# x2 = %.3g: D'' = %.6g, L = %.6g, kappa = %.6g, pole_dist %.3g (%s), status '%s'\n", (double)x2, (double)t.Dpp, (double)t.L, (double)t.kappa, (double)t.pole_dist, ImmixTransportPoleName(t.pole_nearest), t.note);
    PetscCall(PetscSNPrintf(nm, sizeof(nm), "x2 = %g, light ordered species 2: x2^2 D''_2 -> (d+2)/2 p2s^2/(chi22 + 3lambda/2)", (double)x2s[k]));
    CheckClose(nm, x2 * x2 * t.Dpp2, W / (c + 1.5 * l), 2 * x2s[k], 0);
    PetscCall(PetscSNPrintf(nm, sizeof(nm), "x2 = %g: x2 L_2 -> (d+2)/2 p2s^2 chi22/((chi22 + 3lambda/2)(chi22 + 2lambda))", (double)x2s[k]));
    CheckClose(nm, x2 * t.L2, W * c / ((c + 1.5 * l) * (c + 2 * l)), 2 * x2s[k], 0);
    PetscCall(PetscSNPrintf(nm, sizeof(nm), "x2 = %g: x2 kappa_2 -> (d+2)/2 p2s^2 (chi22 + 3lambda)/((chi22 + 3lambda/2)(chi22 + 2lambda))", (double)x2s[k]));
    CheckClose(nm, x2 * t.kappa2, W * (c + 3 * l) / ((c + 1.5 * l) * (c + 2 * l)), 2 * x2s[k], 0);
    PetscCall(PetscSNPrintf(nm, sizeof(nm), "x2 = %g: not a pole (nearest factor at relative distance > 1e-2), status ok", (double)x2s[k]));
    CheckTrue(nm, t.pole_dist > 1e-2 && t.heat_status == IMMIX_COEF_OK && t.note[0] == 0);
  }
  PetscFunctionReturn(0);
}

int main(int argc, char **argv)
{
  PetscReal r;

  PetscCall(PetscInitialize(&argc, &argv, NULL, NULL));
  gsl_set_error_handler_off();
  {
    const ImmixMixture pts[] = {Mix(2, 3, 0.3, 0.9, 0.6, 0.9), Mix(3, 0.5, 0.2, 0.8, 0.7, 0.6), Mix(4, 10, 1e-3, 0.5, 0.95, 0.7), Mix(2, 0.02, 0.01, 0.9, 0.6, 0.9), Mix(5, 1.7, 0.8, 0.2, 0.5, 0.95), Mix(3, 30, 0.5, 0.8, 0.8, 0.8)};
    for (size_t k = 0; k < sizeof(pts) / sizeof(pts[0]); k++) PetscCall(CheckFactorisation(pts[k]));
  }
  /* mass: nu_D + lambda (fig. 3 system, the issue's point; fig. 2 system) */
  PetscCall(CheckPole((Family){2, 1e-4, 0.9, 0.6, 0.9, IMMIX_POLE_MASS_FULL}, 4.5, 5.5, COEF_D, 4.94138384834, &r));
  PetscCall(CheckTolerance(r));
  PetscCall(CheckPole((Family){2, 1e-4, 0.9, 0.6, 0.9, IMMIX_POLE_MASS_FULL}, 4.5, 5.5, COEF_DP, 0, &r));
  PetscCall(CheckPole((Family){2, 1e-3, 0.9, 0.6, 0.9, IMMIX_POLE_MASS_FULL}, 4.5, 5.5, COEF_D, 0, &r));
  PetscCall(CheckPole((Family){3, 1e-3, 0.8, 0.8, 0.8, IMMIX_POLE_MASS_FULL}, 8.5, 9.5, COEF_D, 0, &r));
  /* heat: chi_min + 2 lambda (fig. 3, x1 = 1e-3: the kappa jump near mu = 6.095), chi_min + 3lambda/2, chi_max + 2 lambda */
  PetscCall(CheckPole((Family){2, 1e-3, 0.9, 0.6, 0.9, IMMIX_POLE_HEAT2_MIN}, 5.8, 6.4, COEF_KAPPA, 0, &r));
  PetscCall(CheckPole((Family){2, 0.1, 0.9, 0.6, 0.9, IMMIX_POLE_HEAT2_MIN}, 10, 12, COEF_KAPPA, 0, &r));
  PetscCall(CheckPole((Family){2, 1e-4, 0.9, 0.6, 0.9, IMMIX_POLE_HEAT32_MIN}, 8.8, 9.5, COEF_KAPPA, 0, &r));
  PetscCall(CheckPole((Family){2, 0.2, 0.526309, 0.0295824, 0.0270926, IMMIX_POLE_HEAT2_MAX}, 0.8, 1.0, COEF_KAPPA, 0, &r));
  /* second-order cooling: 3 lambda/2 = K */
  PetscCall(CheckPole((Family){2, 1e-3, 0.9, 0.6, 0.9, IMMIX_POLE_COOL32}, 5.5, 6.2, COEF_ZETA2, 0, &r));
  PetscCall(CheckPole((Family){3, 1e-3, 0.8, 0.8, 0.8, IMMIX_POLE_COOL32}, 11, 12, COEF_ZETA2, 0, &r));
  PetscCall(CheckPole((Family){4, 0.2, 0.213605, 0.18437, 0.0690133, IMMIX_POLE_COOL32}, 1.2, 1.6, COEF_ZETA2, 0, &r));
  PetscCall(CheckIssueSweep());
  PetscCall(CheckSingleGasHeatPole());
  PetscCall(CheckTracerD1());
  PetscCall(FuzzTracer(3000));
  PetscCall(FuzzFinite(3000));
  PetscCall(CheckLightTracerLimit());
  PetscCall(PetscFinalize());
  return CheckSummary("test_poles");
}
