/*
   PETSc object for the s-species Navier-Stokes coefficients (docs/multicomponent.md
   M.15): one MATSEQDENSE Mat, two Vecs and one KSP per system (mass, visc, heat),
   created once and reused over many state points; the Mats are recreated only when the
   number of species changes (the KSP is reset then).  Default KSP preonly + PC lu.
   Options: one vocabulary with the binary ImmixTransportSolver: -hcs_cumulant,
   -transport_monitor, -transport_view; the KSPs read the plain options (<prefix>-ksp_type ...,
   for all three systems) and then those with the system's prefix <prefix>mass_,
   <prefix>visc_, <prefix>heat_, which take precedence.

   Status (as the binary module): a system that is singular, has a 1-norm condition above
   IMMIX_TRANSPORT_COND_MAX or a non-finite solution diverges; the heat system inherits a
   diverging mass system; an ordered impurity (x_i = 0, T_i = inf) makes the heat
   coefficients diverge (D'' ~ 1/x_i^2, L, kappa ~ 1/x_i); with the exact cumulant and no
   steady HCS fourth moments (xi >= 0) the heat coefficients do not exist.
*/
#include "../core/immiximpl.h"
#include <immix/multi.h>

static const char *const sysname[3] = {"mass_", "visc_", "heat_"};

/* a PETSc object (PETSCHEADER: communicator, options prefix, references) */
struct _p_ImmixMultiTransport {
  PETSCHEADER(struct _ImmixNoOps);
  PetscInt               s, n[3];
  Mat                    A[3];
  Vec                    b[3], x[3];
  KSP                    ksp[3];
  ImmixCumulant          cum;
  PetscBool              monitor, view; /* -transport_monitor, -transport_view */
  PetscInt               npoints;
  ImmixMultiSystems      sys;
  PetscReal             *Y, *X[3], *work;
  ImmixMultiCoefficients coef;
  ImmixMultiRatesFn      ratesfn; /* NULL: the plain IMM */
  void                  *ratesctx;
  PetscReal              ratestol;
  ImmixMultiRates        rates;
  ImmixMultiHCS          rateshcs;
};

/*@
   ImmixMultiTransportCreate - the Navier-Stokes coefficients of s species as an object (class
   IMMIX_TRANSPORT_CLASSID): one dense Mat and KSP per system, reused over state points

   Output: out - the solver (plain IMM until ImmixMultiTransportSetRates)

.seealso: ImmixMultiTransportSetFromOptions(), ImmixMultiTransportSolve(), ImmixCollisionTransport()
@*/
PetscErrorCode ImmixMultiTransportCreate(MPI_Comm comm, ImmixMultiTransport *out)
{
  ImmixMultiTransport t;

  PetscFunctionBegin;
  PetscValidPointer(out, 2);
  *out = NULL;
  PetscCall(ImmixInitializePackage());
  PetscCall(PetscHeaderCreate(t, IMMIX_TRANSPORT_CLASSID, "ImmixMultiTransport", "s-species Navier-Stokes coefficients (docs/multicomponent.md)", "ImmixMultiTransport", comm, ImmixMultiTransportDestroy, ImmixMultiTransportView));
  t->cum = IMMIX_CUMULANT_GAUSSIAN;
  for (int k = 0; k < 3; k++) {
    PC pc;
    PetscCall(KSPCreate(PETSC_COMM_SELF, &t->ksp[k]));
    PetscCall(KSPSetType(t->ksp[k], KSPPREONLY));
    PetscCall(KSPGetPC(t->ksp[k], &pc));
    PetscCall(PCSetType(pc, PCLU));
    PetscCall(KSPSetOptionsPrefix(t->ksp[k], sysname[k]));
  }
  PetscCall(ImmixMultiSystemsCreate(IMMIX_MAXS, &t->sys));
  {
    PetscInt nmax = IMMIX_MAXS * (IMMIX_MAXS + 1);
    PetscCall(PetscMalloc5(nmax, &t->Y, nmax, &t->X[0], nmax, &t->X[1], nmax, &t->X[2], nmax, &t->work));
  }
  *out = t;
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixMultiTransportSetOptionsPrefix(ImmixMultiTransport t, const char prefix[])
{
  PetscFunctionBegin;
  PetscValidHeaderSpecific(t, IMMIX_TRANSPORT_CLASSID, 1);
  PetscCall(PetscObjectSetOptionsPrefix((PetscObject)t, prefix));
  for (int k = 0; k < 3; k++) {
    PetscCall(KSPSetOptionsPrefix(t->ksp[k], prefix));
    PetscCall(KSPAppendOptionsPrefix(t->ksp[k], sysname[k]));
  }
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixMultiTransportSetRates(ImmixMultiTransport t, ImmixMultiRatesFn fn, void *ctx, PetscReal tol)
{
  PetscFunctionBegin;
  t->ratesfn  = fn;
  t->ratesctx = ctx;
  t->ratestol = tol;
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixMultiTransportSetCumulant(ImmixMultiTransport t, ImmixCumulant c)
{
  PetscFunctionBegin;
  t->cum = c;
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixMultiTransportSetFromOptions(ImmixMultiTransport t)
{
  const char *cums[] = {"gaussian", "exact"};
  PetscInt    which  = (PetscInt)t->cum;

  PetscFunctionBegin;
  PetscValidHeaderSpecific(t, IMMIX_TRANSPORT_CLASSID, 1);
  PetscOptionsBegin(PetscObjectComm((PetscObject)t), ((PetscObject)t)->prefix, "s-species Navier-Stokes coefficients (docs/multicomponent.md); KSP/PC options: plain -ksp_* -pc_* apply to all three systems, prefixes -mass_ -visc_ -heat_ override (default -ksp_type preonly -pc_type lu)", NULL);
  PetscCall(PetscOptionsEList("-hcs_cumulant", "HCS fourth moments in the heat-flux source: gaussian (paper, b16-b18) or exact (needs xi < 0)", NULL, cums, 2, cums[which], &which, NULL));
  PetscCall(PetscOptionsBool("-transport_monitor", "Print the condition estimate of each system at each point (as '#' lines)", NULL, t->monitor, &t->monitor, NULL));
  PetscCall(PetscOptionsName("-transport_view", "View the solver (ImmixMultiTransportView: coefficients and KSPs) after each solve", "ImmixMultiTransportView", &t->view));
  PetscOptionsEnd();
  t->cum = (ImmixCumulant)which;
  for (int k = 0; k < 3; k++) { /* the plain options first, then the system's own prefix */
    const char *prefix = ((PetscObject)t)->prefix;
    PetscCall(KSPSetOptionsPrefix(t->ksp[k], prefix));
    PetscCall(KSPSetFromOptions(t->ksp[k]));
    PetscCall(KSPAppendOptionsPrefix(t->ksp[k], sysname[k]));
    PetscCall(KSPSetFromOptions(t->ksp[k]));
  }
  PetscFunctionReturn(0);
}

/* (re)create the Mats and Vecs for s species; KSPs are kept (reset on a size change) */
static PetscErrorCode SetSize(ImmixMultiTransport t, PetscInt s)
{
  PetscInt n[3] = {(s + 1) * (s - 1), s, s * (s + 1)};

  PetscFunctionBegin;
  if (s == t->s) PetscFunctionReturn(0);
  for (int k = 0; k < 3; k++) {
    if (t->A[k]) PetscCall(KSPReset(t->ksp[k]));
    PetscCall(MatDestroy(&t->A[k]));
    PetscCall(VecDestroy(&t->b[k]));
    PetscCall(VecDestroy(&t->x[k]));
    t->n[k] = n[k];
    if (!n[k]) continue;
    PetscCall(MatCreateSeqDense(PETSC_COMM_SELF, n[k], n[k], NULL, &t->A[k]));
    PetscCall(MatAssemblyBegin(t->A[k], MAT_FINAL_ASSEMBLY));
    PetscCall(MatAssemblyEnd(t->A[k], MAT_FINAL_ASSEMBLY));
    PetscCall(MatCreateVecs(t->A[k], &t->x[k], &t->b[k]));
    PetscCall(KSPSetOperators(t->ksp[k], t->A[k], t->A[k]));
  }
  t->s = s;
  PetscFunctionReturn(0);
}

static void SetInf(PetscInt cnt, PetscReal *v)
{
  for (PetscInt k = 0; k < cnt; k++) v[k] = IMMIX_INF;
}

/* fill Mat k (column-major) and its rhs from row-major arrays, solve, condition estimate */
static PetscErrorCode SolveOne(ImmixMultiTransport t, int k, const PetscReal A[], const PetscReal b[], PetscReal x[], PetscReal *cond, PetscBool *failed)
{
  PetscInt           n = t->n[k], lda;
  PetscScalar       *a, *v;
  const PetscScalar *xv;
  KSPConvergedReason reason;
  PetscBool          sing;

  PetscFunctionBegin;
  PetscCall(MatDenseGetLDA(t->A[k], &lda));
  PetscCall(MatDenseGetArrayWrite(t->A[k], &a));
  for (PetscInt r = 0; r < n; r++)
    for (PetscInt c = 0; c < n; c++) a[c * lda + r] = A[r * n + c];
  PetscCall(MatDenseRestoreArrayWrite(t->A[k], &a));
  PetscCall(VecGetArrayWrite(t->b[k], &v));
  for (PetscInt r = 0; r < n; r++) v[r] = b[r];
  PetscCall(VecRestoreArrayWrite(t->b[k], &v));
  /* condition first: a singular matrix would make PETSc's LU raise an error */
  PetscCall(ImmixDenseSolve(n, A, 1, b, t->work, cond, &sing));
  *failed = sing;
  if (sing) {
    for (PetscInt r = 0; r < n; r++) x[r] = IMMIX_INF;
    PetscFunctionReturn(0);
  }
  PetscCall(KSPSolve(t->ksp[k], t->b[k], t->x[k]));
  PetscCall(KSPGetConvergedReason(t->ksp[k], &reason));
  if (reason < 0) *failed = PETSC_TRUE;
  PetscCall(VecGetArrayRead(t->x[k], &xv));
  for (PetscInt r = 0; r < n; r++) x[r] = PetscRealPart(xv[r]);
  PetscCall(VecRestoreArrayRead(t->x[k], &xv));
  for (PetscInt r = 0; r < n; r++)
    if (!PetscIsNormalReal(x[r]) && x[r] != 0) *failed = PETSC_TRUE;
  PetscFunctionReturn(0);
}


/* statuses, +inf for what diverges or does not exist, note */
static PetscErrorCode SetStatus(ImmixMultiTransport t, const PetscBool failed[3])
{
  ImmixMultiCoefficients *c = &t->coef;
  const PetscInt          s = t->s, r = s - 1;
  PetscBool               bad[3];

  PetscFunctionBegin;
  for (int k = 0; k < 3; k++) bad[k] = (failed[k] || !(c->cond[k] <= IMMIX_TRANSPORT_COND_MAX)) ? PETSC_TRUE : PETSC_FALSE;
  c->mass_status = bad[0] ? IMMIX_COEF_DIVERGES : IMMIX_COEF_OK;
  c->visc_status = bad[1] ? IMMIX_COEF_DIVERGES : IMMIX_COEF_OK;
  c->heat_status = (bad[0] || bad[2]) ? IMMIX_COEF_DIVERGES : IMMIX_COEF_OK;
  if (t->cum == IMMIX_CUMULANT_EXACT && !t->sys.der.fourth_exists) c->heat_status = IMMIX_COEF_NOT_EXIST;
  c->note[0] = 0;
  if (c->mass_status) {
    for (PetscInt i = 0; i < s; i++) SetInf(r, c->D[i]);
    SetInf(s, c->Dp);
    SetInf(s, c->DT);
    PetscCall(PetscStrlcat(c->note, "mass: singular system, D_ij Dp_i DT_i diverge; ", sizeof(c->note)));
  }
  if (c->visc_status) {
    SetInf(s, c->eta_i);
    c->eta = IMMIX_INF;
    PetscCall(PetscStrlcat(c->note, "visc: singular system, eta diverges; ", sizeof(c->note)));
  }
  if (c->heat_status) {
    for (PetscInt i = 0; i < s; i++) SetInf(r, c->Dpp_i[i]);
    SetInf(r, c->Dpp);
    SetInf(s, c->L_i);
    SetInf(s, c->kappa_i);
    c->L = c->kappa = IMMIX_INF;
    if (c->heat_status == IMMIX_COEF_NOT_EXIST) PetscCall(PetscStrlcat(c->note, "heat: HCS fourth moments do not exist (xi >= 0), D'' L kappa undefined with the exact cumulant; ", sizeof(c->note)));
    else if (!t->sys.mass_defined) PetscCall(PetscStrlcat(c->note, "HCS eigenvalue lambda degenerate (impurity at its critical point): D'' L kappa diverge; ", sizeof(c->note)));
    else if (!t->sys.heat_defined) PetscCall(PetscStrlcat(c->note, "heat: ordered impurity (x_i = 0, T_i infinite), D'' L kappa diverge; ", sizeof(c->note)));
    else PetscCall(PetscStrlcat(c->note, "heat: singular system, D'' L kappa diverge; ", sizeof(c->note)));
  }
  PetscFunctionReturn(0);
}

/*@
   ImmixMultiTransportSolve - assembles and solves the mass, viscosity and heat systems at mix
   (logged as ImmixTransportSolve); statuses mark the systems that diverge or do not exist

   Errors: the HCS solver's (with rates: a Newton that does not converge); a singular system is
   a status, not an error

.seealso: ImmixMultiTransportGetCoefficients(), ImmixMultiTransportView(), -transport_view
@*/
PetscErrorCode ImmixMultiTransportSolve(ImmixMultiTransport t, const ImmixMixture *mix)
{
  ImmixMultiSystems *sys = &t->sys;
  PetscBool          failed[3] = {PETSC_FALSE, PETSC_FALSE, PETSC_FALSE};

  PetscFunctionBegin;
  PetscValidHeaderSpecific(t, IMMIX_TRANSPORT_CLASSID, 1);
  PetscCall(PetscLogEventBegin(IMMIX_TRANSPORT_Solve, t, 0, 0, 0));
  PetscCall(SetSize(t, mix->s));
  PetscCall(PetscMemzero(&t->coef, sizeof(t->coef)));
  if (t->ratesfn) {
    PetscCall(ImmixMultiHCSSolveRates(mix, t->ratesfn, t->ratesctx, t->ratestol, &t->rates, &t->rateshcs));
    PetscCall(ImmixMultiAssembleRates(mix, &t->rates, &t->rateshcs, t->cum, sys));
  } else PetscCall(ImmixMultiAssemble(mix, t->cum, sys));
  t->coef.cond[0] = 1;
  if (!sys->mass_defined) {
    SetInf(t->n[0], t->X[0]);
    failed[0] = PETSC_TRUE;
  } else if (t->n[0]) PetscCall(SolveOne(t, 0, sys->mass, sys->massY, t->X[0], &t->coef.cond[0], &failed[0]));
  PetscCall(SolveOne(t, 1, sys->visc, sys->viscY, t->X[1], &t->coef.cond[1], &failed[1]));
  if (sys->heat_defined) {
    PetscCall(ImmixMultiHeatRHS(mix, sys, t->X[0], t->Y));
    PetscCall(SolveOne(t, 2, sys->heat, t->Y, t->X[2], &t->coef.cond[2], &failed[2]));
  } else {
    SetInf(t->n[2], t->X[2]);
    t->coef.cond[2] = 1;
    failed[2]       = PETSC_TRUE;
  }
  PetscCall(ImmixMultiFinish(mix, sys, t->X[0], t->X[1], t->X[2], &t->coef));
  PetscCall(SetStatus(t, failed));
  PetscCall(PetscLogEventEnd(IMMIX_TRANSPORT_Solve, t, 0, 0, 0));
  if (t->monitor) PetscCall(PetscPrintf(PetscObjectComm((PetscObject)t), "# transport_monitor point %" PetscInt_FMT ": cond mass %.3e visc %.3e heat %.3e%s%s\n", t->npoints, (double)t->coef.cond[0], (double)t->coef.cond[1], (double)t->coef.cond[2], t->coef.note[0] ? " | " : "", t->coef.note));
  t->npoints++;
  if (t->view) PetscCall(PetscObjectViewFromOptions((PetscObject)t, NULL, "-transport_view"));
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixMultiTransportGetCoefficients(ImmixMultiTransport t, ImmixMultiCoefficients *c)
{
  PetscFunctionBegin;
  PetscCheck(t->s > 0, PETSC_COMM_SELF, PETSC_ERR_ORDER, "no state point solved yet: call ImmixMultiTransportSolve first");
  *c = t->coef;
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixMultiTransportGetHCS(ImmixMultiTransport t, ImmixMultiHCS *h)
{
  PetscFunctionBegin;
  PetscCheck(t->s > 0, PETSC_COMM_SELF, PETSC_ERR_ORDER, "no state point solved yet: call ImmixMultiTransportSolve first");
  *h = t->sys.hcs;
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixMultiTransportGetDiffusion(ImmixMultiTransport t, PetscReal D[], PetscReal Dp[], PetscReal DT[], ImmixCoefStatus *st)
{
  const PetscInt s = t->s;

  PetscFunctionBegin;
  PetscCheck(s > 0, PETSC_COMM_SELF, PETSC_ERR_ORDER, "no state point solved yet: call ImmixMultiTransportSolve first");
  for (PetscInt i = 0; i < s; i++) {
    if (D)
      for (PetscInt j = 0; j < s - 1; j++) D[i * (s - 1) + j] = t->coef.D[i][j];
    if (Dp) Dp[i] = t->coef.Dp[i];
    if (DT) DT[i] = t->coef.DT[i];
  }
  if (st) *st = t->coef.mass_status;
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixMultiTransportGetViscosity(ImmixMultiTransport t, PetscReal *eta, PetscReal eta_i[], ImmixCoefStatus *st)
{
  PetscFunctionBegin;
  PetscCheck(t->s > 0, PETSC_COMM_SELF, PETSC_ERR_ORDER, "no state point solved yet: call ImmixMultiTransportSolve first");
  if (eta) *eta = t->coef.eta;
  if (eta_i)
    for (PetscInt i = 0; i < t->s; i++) eta_i[i] = t->coef.eta_i[i];
  if (st) *st = t->coef.visc_status;
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixMultiTransportGetHeat(ImmixMultiTransport t, PetscReal Dpp[], PetscReal *L, PetscReal *kappa, PetscReal Dpp_i[], PetscReal L_i[], PetscReal kappa_i[], ImmixCoefStatus *st)
{
  const PetscInt s = t->s;

  PetscFunctionBegin;
  PetscCheck(s > 0, PETSC_COMM_SELF, PETSC_ERR_ORDER, "no state point solved yet: call ImmixMultiTransportSolve first");
  if (L) *L = t->coef.L;
  if (kappa) *kappa = t->coef.kappa;
  for (PetscInt j = 0; j < s - 1; j++)
    if (Dpp) Dpp[j] = t->coef.Dpp[j];
  for (PetscInt i = 0; i < s; i++) {
    if (Dpp_i)
      for (PetscInt j = 0; j < s - 1; j++) Dpp_i[i * (s - 1) + j] = t->coef.Dpp_i[i][j];
    if (L_i) L_i[i] = t->coef.L_i[i];
    if (kappa_i) kappa_i[i] = t->coef.kappa_i[i];
  }
  if (st) *st = t->coef.heat_status;
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixMultiTransportView(ImmixMultiTransport t, PetscViewer v)
{
  const ImmixMultiCoefficients *c = &t->coef;
  const char                   *stname[3] = {"ok", "diverges", "does not exist"};

  PetscFunctionBegin;
  PetscValidHeaderSpecific(t, IMMIX_TRANSPORT_CLASSID, 1);
  if (!v) v = PETSC_VIEWER_STDOUT_(PetscObjectComm((PetscObject)t));
  PetscCall(PetscViewerASCIIPrintf(v, "ImmixMultiTransport: %s cumulant, %" PetscInt_FMT " points solved\n", t->cum == IMMIX_CUMULANT_EXACT ? "exact" : "Gaussian", t->npoints));
  if (!t->s) PetscFunctionReturn(0);
  PetscCall(PetscViewerASCIIPrintf(v, "  s = %" PetscInt_FMT ", lambda = %.12g; status mass %s, visc %s, heat %s %s\n", t->s, (double)c->lambda, stname[c->mass_status], stname[c->visc_status], stname[c->heat_status], c->note));
  for (PetscInt i = 0; i < t->s; i++) {
    PetscCall(PetscViewerASCIIPrintf(v, "  species %" PetscInt_FMT ": D_ij", i + 1));
    for (PetscInt j = 0; j + 1 < t->s; j++) PetscCall(PetscViewerASCIIPrintf(v, " %.10g", (double)c->D[i][j]));
    PetscCall(PetscViewerASCIIPrintf(v, "  Dp %.10g DT %.10g eta_i %.10g L_i %.10g kappa_i %.10g D''_ij", (double)c->Dp[i], (double)c->DT[i], (double)c->eta_i[i], (double)c->L_i[i], (double)c->kappa_i[i]));
    for (PetscInt j = 0; j + 1 < t->s; j++) PetscCall(PetscViewerASCIIPrintf(v, " %.10g", (double)c->Dpp_i[i][j]));
    PetscCall(PetscViewerASCIIPrintf(v, "\n"));
  }
  PetscCall(PetscViewerASCIIPrintf(v, "  eta = %.12g, L = %.12g, kappa = %.12g\n", (double)c->eta, (double)c->L, (double)c->kappa));
  for (int k = 0; k < 3; k++)
    if (t->A[k]) PetscCall(KSPView(t->ksp[k], v));
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixMultiTransportDestroy(ImmixMultiTransport *pt)
{
  ImmixMultiTransport t;

  PetscFunctionBegin;
  ImmixObjectDereference(pt, IMMIX_TRANSPORT_CLASSID);
  t = *pt;
  for (int k = 0; k < 3; k++) {
    PetscCall(KSPDestroy(&t->ksp[k]));
    PetscCall(MatDestroy(&t->A[k]));
    PetscCall(VecDestroy(&t->b[k]));
    PetscCall(VecDestroy(&t->x[k]));
  }
  PetscCall(ImmixMultiSystemsDestroy(&t->sys));
  PetscCall(PetscFree5(t->Y, t->X[0], t->X[1], t->X[2], t->work));
  PetscCall(PetscHeaderDestroy(pt));
  PetscFunctionReturn(0);
}
