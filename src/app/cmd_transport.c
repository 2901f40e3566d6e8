/*
   immix transport: the seven Navier-Stokes coefficients (D, Dp, D', eta, D'', L, kappa
   and the partial contributions) over a sweep of one parameter.  Finite x1: the three
   Chapman-Enskog moment systems of docs/transport.md solved with PETSc KSPs (prefixes
   mass_, visc_, heat_); -tracer: the closed forms of seed sect. 4 (corrected).
   Units n = T = m2 = nu = 1 (p = 1).
*/
#include "app.h"
#include <immix/options.h>
#include "sweep.h"
#include <immix/transport.h>
#include <immix/enskog.h>

typedef struct {
  PetscReal crit_tol, pole_tol;
  PetscBool elastic_ref;
} TransportOptions;

static PetscErrorCode TransportOptionsSetFromOptions(TransportOptions *o)
{
  PetscFunctionBegin;
  o->crit_tol    = 1e-6;
  o->pole_tol    = IMMIX_TRANSPORT_POLE_TOL;
  o->elastic_ref = PETSC_FALSE;
  PetscOptionsBegin(PETSC_COMM_WORLD, NULL, "immix transport: output options", NULL);
  PetscCall(ImmixOptionsRealMacro("-transport_critical_tol", "Tracer closed forms: |ln(mu/mu_pm)| below this is reported as the critical point (D, D'' = inf)", 0.0, PETSC_FALSE, PETSC_MAX_REAL, &o->crit_tol, NULL));
  PetscCall(ImmixOptionsRealMacro("-pole_tol", "Relative distance |a+b|/(|a|+|b|) to a zero of a denominator factor a+b (docs/transport.md sect. 11) below which the coefficients it makes diverge are printed inf with status pole:<system>; 0 disables", 0.0, PETSC_FALSE, PETSC_MAX_REAL, &o->pole_tol, NULL));
  PetscCall(PetscOptionsBool("-elastic_reference", "Add columns D_Del, Dp_Dpel, eta_etael: ratios to the same mixture with all alpha = 1 (figs. 5-7)", NULL, o->elastic_ref, &o->elastic_ref, NULL));
  PetscOptionsEnd();
  PetscFunctionReturn(0);
}

static PetscErrorCode AddColumns(ImmixTable t, PetscBool monitor, PetscBool eref)
{
  PetscFunctionBegin;
  PetscCall(ImmixAppAddStateColumns(t));
  PetscCall(ImmixTableAddColumn(t, "lambda", "HCS: T ∝ exp(lambda tau), lambda = -zeta/nu (eq. 3.7)"));
  PetscCall(ImmixTableAddColumn(t, "p1", "HCS p1* = n1 T1/p"));
  PetscCall(ImmixTableAddColumn(t, "dp1_dx1", "(d p1*/d x1)_{p,T}, exact (implicit differentiation; tracer: gamma or p1^(1) of eq. 4.7)"));
  PetscCall(ImmixTableAddColumn(t, "dlambda_dx1", "(d lambda/d x1)_{p,T}, exact (tracer: lambda2^(1) eq. 4.27 or lambda1^(1) eq. 4.9)"));
  PetscCall(ImmixTableAddColumn(t, "D", "diffusion, j1 = -(m1 m2 n/rho) D grad x1 - ...; units T/(m2 nu) = 1"));
  PetscCall(ImmixTableAddColumn(t, "Dp", "pressure diffusion, j1 = ... -(rho/p) Dp grad p; units T/(m2 nu)"));
  PetscCall(ImmixTableAddColumn(t, "Dprime", "thermal diffusion D', j1 = ... -(rho/T) D' grad T; units T/(m2 nu)"));
  PetscCall(ImmixTableAddColumn(t, "eta", "shear viscosity eta1 + eta2; units p/nu"));
  PetscCall(ImmixTableAddColumn(t, "eta1", "partial shear viscosity of species 1; units p/nu"));
  PetscCall(ImmixTableAddColumn(t, "eta2", "partial shear viscosity of species 2; units p/nu"));
  PetscCall(ImmixTableAddColumn(t, "Dpp", "Dufour D'' = D''_1 + D''_2, q = -T^2 D'' grad x1 - ...; units n/(m2 nu)"));
  PetscCall(ImmixTableAddColumn(t, "Dpp1", "partial Dufour coefficient of species 1; units n/(m2 nu)"));
  PetscCall(ImmixTableAddColumn(t, "Dpp2", "partial Dufour coefficient of species 2; units n/(m2 nu)"));
  PetscCall(ImmixTableAddColumn(t, "L", "pressure energy coefficient L1 + L2, q = ... -L grad p; units T/(m2 nu)"));
  PetscCall(ImmixTableAddColumn(t, "L1", "partial L of species 1; units T/(m2 nu)"));
  PetscCall(ImmixTableAddColumn(t, "L2", "partial L of species 2; units T/(m2 nu)"));
  PetscCall(ImmixTableAddColumn(t, "kappa", "thermal conductivity kappa1 + kappa2, q = ... -kappa grad T; units p/(m2 nu)"));
  PetscCall(ImmixTableAddColumn(t, "kappa1", "partial thermal conductivity of species 1; units p/(m2 nu)"));
  PetscCall(ImmixTableAddColumn(t, "kappa2", "partial thermal conductivity of species 2; units p/(m2 nu)"));
  PetscCall(ImmixTableAddColumn(t, "D_D0", "D/D0, D0 = d p/(2 mbar nu) (eq. 5.1)"));
  PetscCall(ImmixTableAddColumn(t, "Dp_Dp0", "Dp/Dp0, Dp0 = d (1 - mu^2) T/(2 m2 nu) (sect. 4, fig. 8); +-inf where Dp0 = 0 and Dp != 0"));
  PetscCall(ImmixTableAddColumn(t, "eta_etadis", "eta/eta_dis, eta_dis of eq. 4.16 (gas species 2)"));
  if (eref) {
    PetscCall(ImmixTableAddColumn(t, "D_Del", "D(alpha)/D(alpha = 1): same mu, x1, all alpha = 1 (fig. 5)"));
    PetscCall(ImmixTableAddColumn(t, "Dp_Dpel", "Dp(alpha)/Dp(alpha = 1) (fig. 6)"));
    PetscCall(ImmixTableAddColumn(t, "eta_etael", "eta(alpha)/eta(alpha = 1) (fig. 7)"));
  }
  PetscCall(ImmixTableAddColumn(t, "Dself_D0", "self-diffusion of tagged impurities / D0 (src/transport/self_diffusion.c): what a mean-square displacement measures; = D_D0 in the disordered tracer limit, inf (~1/x1) in the ordered one"));
  PetscCall(ImmixTableAddColumn(t, "zeta_U", "first-order cooling rate zeta^(1) = zeta_U div u (docs/transport.md T.10.5; identically 0 for IMM); dimensionless (div u in units of nu)"));
  PetscCall(ImmixTableAddColumn(t, "varpi1", "first-order partial temperature T_1^(1) = varpi_1 div u (T.10.4; identically 0 for IMM); units T/nu"));
  PetscCall(ImmixTableAddColumn(t, "varpi2", "first-order partial temperature T_2^(1) = varpi_2 div u, x1 varpi_1 + x2 varpi_2 = 0; units T/nu"));
  PetscCall(ImmixTableAddColumn(t, "phase", "tracer-limit phase of this mass ratio (ordered iff lambda1^(0) > lambda2^(0))"));
  PetscCall(ImmixTableAddColumn(t, "status", "ok, or which coefficients diverge / do not exist / are at a pole (pole:mass, pole:visc, pole:heat, pole:cooling2; printed as inf); a finite coefficient above 1e8 is flagged: ordered_growth:x1^-2 (ordered phase at small x1: D'' ~ x1^-2, L, kappa, Dself ~ x1^-1), small_x:X (a species below 1e-6), mass_ratio:MU (mu >= 1e9 or <= 1e-9), large:near_pole (see pole_dist)"));
  PetscCall(ImmixTableAddColumn(t, "pole_dist", "relative distance |a+b|/(|a|+|b|) to the nearest zero of a denominator factor a+b (docs/transport.md sect. 11); flagged below -pole_tol"));
  PetscCall(ImmixTableAddColumn(t, "pole_factor", "the nearest factor: nu_D+lambda/2, nu_D+lambda (mass), tau_*+lambda/2 (visc), chi_*+3lambda/2, chi_*+2lambda (heat), lambda-K, 3lambda/2-K (zeta^(2))"));
  if (monitor) {
    PetscCall(ImmixTableAddColumn(t, "cond_mass", "1-norm condition number of the 3x3 mass-flux matrix"));
    PetscCall(ImmixTableAddColumn(t, "cond_visc", "1-norm condition number of the 2x2 viscosity matrix"));
    PetscCall(ImmixTableAddColumn(t, "cond_heat", "1-norm condition number of the 6x6 heat-flux matrix Sigma"));
    PetscCall(ImmixTableAddColumn(t, "res_mass", "relative residual ||b - A x||/||b|| of the mass-flux solve"));
    PetscCall(ImmixTableAddColumn(t, "res_visc", "relative residual of the viscosity solve"));
    PetscCall(ImmixTableAddColumn(t, "res_heat", "relative residual of the heat-flux solve"));
  }
  PetscFunctionReturn(0);
}

static PetscReal Ratio(PetscReal a, PetscReal b)
{
  if (b != 0) return a / b;
  return a == 0 ? 1 : (a > 0 ? IMMIX_INF : -IMMIX_INF); /* 0/0: both vanish identically (e.g. Dp at mu = 1 single gas) */
}

static PetscErrorCode AddRow(ImmixTable tab, const ImmixMixture *mix, const ImmixTransport *t, PetscBool monitor, const ImmixTransport *el)
{
  PetscReal   dself = 0;
  const char *names[]  = {"D", "Dp", "Dprime", "eta", "eta1", "eta2", "Dpp", "Dpp1", "Dpp2", "L", "L1", "L2", "kappa", "kappa1", "kappa2", "D_D0", "Dp_Dp0", "eta_etadis"};
  PetscReal   values[] = {t->D, t->Dp, t->Dprime, t->eta, t->eta1, t->eta2, t->Dpp, t->Dpp1, t->Dpp2, t->L, t->L1, t->L2, t->kappa, t->kappa1, t->kappa2, t->D_D0, t->Dp_Dp0, t->eta_etadis};

  PetscFunctionBegin;
  PetscCall(ImmixTableBeginRow(tab));
  PetscCall(ImmixAppSetStateValues(tab, mix));
  PetscCall(ImmixTableSetReal(tab, "lambda", t->lambda));
  PetscCall(ImmixTableSetReal(tab, "p1", t->p1));
  PetscCall(ImmixTableSetReal(tab, "dp1_dx1", t->dp1_dx1));
  PetscCall(ImmixTableSetReal(tab, "dlambda_dx1", t->dlambda_dx1));
  for (size_t k = 0; k < sizeof(values) / sizeof(values[0]); k++) {
    PetscReal v = values[k];
    if (PetscIsNanReal(v)) v = IMMIX_INF; /* inf - inf of two diverging partial coefficients */
    PetscCall(ImmixTableSetReal(tab, names[k], v));
  }
  if (el) {
    PetscCall(ImmixTableSetReal(tab, "D_Del", Ratio(t->D, el->D)));
    PetscCall(ImmixTableSetReal(tab, "Dp_Dpel", Ratio(t->Dp, el->Dp)));
    PetscCall(ImmixTableSetReal(tab, "eta_etael", Ratio(t->eta, el->eta)));
  }
  {
    ImmixMixture        hx; /* tracer limit: the exact HCS solver at x1 = 0 exactly */
    const ImmixMixture *hm = mix;
    const ImmixHCS     *h  = &t->hcs; /* finite x1: the HCS of the transport solve, = ImmixHCSCompute(mix) */
    ImmixHCS            h0;
    PetscReal           zetaU, varpi[2], Dself;
    if (mix->tracer) { /* a copy only here: a mixture is 8 kB */
      hx    = *mix;
      hx.x1 = 0;
      PetscCall(ImmixMixtureSetUp(&hx));
      hm = &hx;
      PetscCall(ImmixHCSCompute(hm, &h0)); /* not t->hcs: that is the closed forms (ImmixHCSTracer) */
      h = &h0;
    }
    PetscCall(ImmixTransportSelfDiffusion(hm, h->lambda, h->p1_over_x1, &Dself, NULL));
    PetscCall(ImmixTableSetReal(tab, "Dself_D0", Dself));
    dself = Dself;
    if (mix->tracer) zetaU = varpi[0] = varpi[1] = 0; /* identically 0 at every x1 > 0 (T.10.4): the limit */
    else PetscCall(ImmixTransportFirstOrderCooling(hm, h, &zetaU, varpi)); /* T.10.4-T.10.5 */
    PetscCall(ImmixTableSetReal(tab, "zeta_U", zetaU));
    PetscCall(ImmixTableSetReal(tab, "varpi1", varpi[0]));
    PetscCall(ImmixTableSetReal(tab, "varpi2", varpi[1]));
  }
  PetscCall(ImmixTableSetString(tab, "phase", t->ordered ? "ordered" : "disordered"));
  { /* an "ok" row with a coefficient above IMMIX_APP_HUGE says why (issue 19): the ordered
       phase's growth at small x1 (D'' ~ x1^-2; L, kappa, Dself ~ x1^-1), a minority species
       below 1e-6, an extreme mass ratio, or else a large value near a pole (pole_dist) */
    PetscReal big = 0;
    char      flag[64];
    for (size_t k = 0; k < sizeof(values) / sizeof(values[0]); k++)
      if (!PetscIsNanReal(values[k])) big = PetscMax(big, PetscAbsReal(values[k]));
    big = PetscMax(big, PetscMax(PetscAbsReal(t->dp1_dx1), PetscAbsReal(t->dlambda_dx1)));
    if (PetscIsNormalReal(dself)) big = PetscMax(big, PetscAbsReal(dself)); /* inf: the documented ordered tracer value */
    if (!t->note[0] && big > IMMIX_APP_HUGE) {
      const PetscReal xmin = mix->tracer ? 0 : PetscMin(mix->x1, 1 - mix->x1);
      if (t->ordered && (mix->tracer || mix->x1 < 0.5)) PetscCall(PetscSNPrintf(flag, sizeof(flag), "ordered_growth:x1^-2"));
      else if (xmin <= 1.000001e-6) PetscCall(PetscSNPrintf(flag, sizeof(flag), "small_x:%.3g", (double)xmin));
      else if (mix->mu >= 1e9 || mix->mu <= 1e-9) PetscCall(PetscSNPrintf(flag, sizeof(flag), "mass_ratio:%.3g", (double)mix->mu));
      else PetscCall(PetscSNPrintf(flag, sizeof(flag), "large:near_pole"));
      PetscCall(ImmixTableSetString(tab, "status", flag));
    } else PetscCall(ImmixTableSetString(tab, "status", t->note[0] ? t->note : "ok"));
  }
  PetscCall(ImmixTableSetReal(tab, "pole_dist", t->pole_dist));
  PetscCall(ImmixTableSetString(tab, "pole_factor", ImmixTransportPoleName(t->pole_nearest)));
  if (monitor) {
    PetscCall(ImmixTableSetReal(tab, "cond_mass", t->cond[0]));
    PetscCall(ImmixTableSetReal(tab, "cond_visc", t->cond[1]));
    PetscCall(ImmixTableSetReal(tab, "cond_heat", t->cond[2]));
    PetscCall(ImmixTableSetReal(tab, "res_mass", t->resid[0]));
    PetscCall(ImmixTableSetReal(tab, "res_visc", t->resid[1]));
    PetscCall(ImmixTableSetReal(tab, "res_heat", t->resid[2]));
  }
  PetscCall(ImmixTableEndRow(tab));
  PetscFunctionReturn(0);
}

static PetscErrorCode Run(ImmixTransportSolver solver, ImmixTable tab, const ImmixMixture *base, const ImmixSweep *sweep, const TransportOptions *o, const char out[])
{
  ImmixMixture  mix;
  ImmixCumulant cum;
  char          sw[256];
  PetscInt      n;
  PetscBool     monitor;

  PetscFunctionBegin;
  PetscCall(ImmixTransportSolverGetCumulant(solver, &cum));
  PetscCall(ImmixTransportSolverGetMonitor(solver, &monitor));
  PetscCheck(!(base->tracer && cum == IMMIX_CUMULANT_EXACT), PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "-hcs_cumulant exact has no tracer closed form (the paper's sect. 4 forms are Gaussian): use a small finite -x1 instead of -tracer");
  PetscCall(ImmixAppTableHeader(tab, "transport", base));
  PetscCall(ImmixSweepComment(sweep, sw, sizeof(sw)));
  PetscCall(ImmixTableAddComment(tab, "%s", sw));
  if (base->tracer) PetscCall(ImmixTableAddComment(tab, "tracer limit x1 -> 0: closed forms of seed sect. 4 (eqs. 4.4-4.29) with the misprints of eqs. 4.20, 4.25, 4.29 corrected (docs/transport.md)"));
  else PetscCall(ImmixTableAddComment(tab, "finite x1: first-order Chapman-Enskog moment systems (docs/transport.md): mass 3x3, viscosity 2x2, heat 6x6 (Sigma X = Y, Y of eqs. b16-b18), solved with PETSc KSP (prefixes mass_, visc_, heat_)"));
  PetscCall(ImmixTableAddComment(tab, "HCS fourth moments in the heat-flux inhomogeneity: %s", cum == IMMIX_CUMULANT_GAUSSIAN ? "gaussian (as the paper's b16-b18)" : "exact (steady HCS fourth moments; undefined where xi >= 0)"));
  PetscCall(ImmixTableAddComment(tab, "inf marks a coefficient that diverges or does not exist (see column status)"));
  PetscCall(AddColumns(tab, monitor, o->elastic_ref));
  PetscCall(ImmixTableStream(tab, out)); /* a long sweep streams its rows: memory independent of -sweep_n */
  PetscCall(ImmixSweepGetSize(sweep, &n));
  for (PetscInt k = 0; k < n; k++) {
    ImmixTransport t, el, *pel = NULL;
    PetscCall(ImmixSweepGetPoint(sweep, base, k, &mix));
    if (mix.tracer) PetscCall(ImmixTransportTracerTol(&mix, o->crit_tol, o->pole_tol, &t));
    else {
      PetscCall(ImmixTransportSolverSolve(solver, &mix));
      PetscCall(ImmixTransportSolverGetBinary(solver, &t));
    }
    if (o->elastic_ref) {
      ImmixMixture e = mix;
      e.alpha[0][0] = e.alpha[1][1] = e.alpha[0][1] = e.alpha[1][0] = 1;
      PetscCall(ImmixMixtureSetUp(&e));
      if (e.tracer) PetscCall(ImmixTransportTracerTol(&e, o->crit_tol, o->pole_tol, &el));
      else PetscCall(ImmixTransportComputeDirectTol(&e, cum, o->pole_tol, &el));
      pel = &el;
    }
    PetscCall(AddRow(tab, &mix, &t, monitor, pel));
  }
  PetscCall(ImmixTableWrite(tab, out));
  PetscFunctionReturn(0);
}

/* -packing_fraction phi > 0: the Enskog Navier-Stokes coefficients (hard spheres, M = 1) */
static PetscErrorCode EnskogRun(const ImmixMixture *mix, ImmixCollision coll)
{
  ImmixCollisionType      type;
  PetscInt                M;
  PetscBool               hs, help = PETSC_FALSE;
  ImmixEnskogCoefficients e;

  PetscFunctionBegin;
  PetscCheck(coll, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "-packing_fraction %g: the Enskog transport needs -collision hard_spheres (not %s)", (double)mix->phi, IMMIX_COLLISION_MAXWELL);
  PetscCall(ImmixCollisionGetType(coll, &type));
  PetscCall(PetscStrcmp(type, IMMIX_COLLISION_HARD_SPHERES, &hs));
  PetscCheck(hs, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "-packing_fraction %g: the Enskog transport needs -collision hard_spheres (not %s)", (double)mix->phi, type);
  PetscCall(ImmixCollisionGetSonineOrder(coll, &M));
  PetscCheck(M == 1, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "-packing_fraction %g: the Enskog transport is available at Sonine order 1 only (-sonine_order %" PetscInt_FMT ")", (double)mix->phi, M);
  PetscCall(ImmixOptionsCheckUnused());
  PetscCall(ImmixAppHelpOnly(&help));
  if (help) PetscFunctionReturn(0);
  PetscCall(ImmixEnskogTransport(mix, &e));
  { /* stdout carries the result (PETSC_STDOUT is stderr in the program) */
    PetscViewer v;
    PetscCall(PetscViewerASCIIOpenWithFILE(PETSC_COMM_SELF, stdout, &v));
    PetscCall(PetscFPrintf(PETSC_COMM_SELF, stdout, "# immix transport, dense (Enskog): -packing_fraction %g, docs/enskog.md\n", (double)mix->phi));
    PetscCall(ImmixEnskogView(&e, v));
    PetscCall(PetscViewerDestroy(&v));
  }
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixCommandTransport(void)
{
  ImmixMixture         base;
  ImmixSweep           sweep;
  ImmixTransportSolver solver = NULL;
  TransportOptions     o;
  ImmixTable           tab = NULL;
  char                 out[PETSC_MAX_PATH_LEN];
  PetscErrorCode       ierr;
  PetscBool            help = PETSC_FALSE;

  PetscFunctionBegin;
  PetscCall(ImmixMixtureSetDefaults(&base));
  PetscCall(ImmixMixtureSetContext(&base, ImmixAppContext()));
  PetscCall(ImmixMixtureSetFromOptions(&base));
  {
    ImmixCollision coll;
    PetscBool      plain;
    PetscCall(ImmixAppCollision("transport", IMMIX_COLLISION_CAP_TRANSPORT, "Navier-Stokes transport coefficients", &coll, &plain));
    if (base.phi > 0) { /* dense: the Enskog coefficients of GHD (M = 1, d = 3), docs/enskog.md */
      ierr = EnskogRun(&base, coll);
      PetscCall(ImmixCollisionDestroy(&coll));
      PetscCall(ierr);
      PetscFunctionReturn(0);
    }
    if (base.s != 2 || !plain) { /* s species or another collision model: the general command */
      ierr = ImmixCommandTransportSpecies(&base, coll);
      PetscCall(ImmixCollisionDestroy(&coll));
      PetscCall(ierr);
      PetscFunctionReturn(0);
    }
  }
  PetscCall(ImmixSweepSetFromOptions(&sweep));
  PetscCall(TransportOptionsSetFromOptions(&o));
  PetscCall(ImmixTransportSolverCreate(PETSC_COMM_WORLD, &solver));
  PetscCall(ImmixTransportSolverSetPoleTolerance(solver, o.pole_tol));
  ierr = ImmixTransportSolverSetFromOptions(solver);
  if (!ierr) ierr = ImmixAppGetOutput(out, sizeof(out));
  if (!ierr) ierr = ImmixOptionsCheckUnused();
  if (!ierr) ierr = ImmixAppHelpOnly(&help); /* -help: the options are listed, nothing is computed */
  if (!ierr && !help) ierr = ImmixTableCreate(&tab);
  if (!ierr && !help) ierr = Run(solver, tab, &base, &sweep, &o, out);
  /* objects are destroyed on every path, then the first error is returned */
  if (tab) PetscCall(ImmixTableDestroy(&tab));
  PetscCall(ImmixTransportSolverDestroy(&solver));
  PetscCall(ierr);
  PetscFunctionReturn(0);
}
