/*
   The one transport solver of immix (class IMMIX_TRANSPORT_CLASSID): the Navier-Stokes
   coefficients of a mixture of any number s of species (docs/multicomponent.md M.8-M.15,
   with pair rates MR.4-MR.6) and, for s = 2, the binary result ImmixTransport (D, D', D'',
   L, kappa, the pole factors of docs/transport.md sect. 11) as a named special case.  One
   dense Mat, three Vecs and one KSP per system (mass, visc, heat), created when the number
   of species changes and reused over a sweep (the Mat is refilled in place; its state change
   makes the PC refactor).

   Options (one vocabulary, after the object's prefix): -hcs_cumulant, -transport_monitor,
   -transport_view, -ksp_view; KSPSetType(preonly) + PCSetType(lu) first (the defaults), then
   KSPSetFromOptions twice: with the plain options (-ksp_type gmres ... apply to all three
   systems) and with the system's prefix mass_, visc_ or heat_, which takes precedence.

   One Solve assembles the s-species systems once (ImmixMultiAssemble(Rates)) and solves
   them in one of two sets of unknowns: the flux moments of the s-species form (statuses of
   ImmixTransportSolverGetCoefficients()), or at s = 2 (plain IMM, 0 < x1 < 1) the binary
   unknowns (D, Dp, D'), (eta1, eta2), (D''_i, L_i, kappa_i) with the binary statuses and
   poles (ImmixTransportSetStatus()).  Both forms are the same coefficients; they differ in
   the last bits, and each printed table keeps its own.  Solve completes the form the caller
   read at the previous point (at first: the binary one where it exists) inside the
   ImmixTransportSolve event; the other is completed from the same assembly when it is first
   read.  The -transport_monitor line of a form is printed when that form is completed (the
   binary one when it is first read), so each caller sees the lines of the form it reads.

   Inside each KSPSolve PETSc 3.18 looks two viewer options up in the options database
   (-<prefix>ksp_converged_reason, -<prefix>mat_factor_view); when no option of the
   database names a viewer (contains "view" or "converged_reason", checked at
   SetFromOptions) these look-ups are switched off around the solves
   (PetscOptionsPushGetViewerOff): they could not find anything.

   Status of the s-species form: a system that is singular, has a 1-norm condition above
   IMMIX_TRANSPORT_COND_MAX or a non-finite solution diverges; the heat system inherits a
   diverging mass system; an ordered impurity (x_i = 0, T_i = inf) makes the heat
   coefficients diverge (D'' ~ 1/x_i^2, L, kappa ~ 1/x_i); with the exact cumulant and no
   steady HCS fourth moments (xi >= 0) the heat coefficients do not exist.
*/
#include "../core/immiximpl.h"
#include "transportimpl.h"
#include <ctype.h>
#include <string.h>

static const char *const prefixes[3] = {"mass_", "visc_", "heat_"};

/* a PETSc object (PETSCHEADER: communicator, options prefix, references) */
struct _p_ImmixTransportSolver {
  PETSCHEADER(struct _ImmixNoOps);
  PetscInt               s, n[3], lda[3]; /* species of the Mats, system sizes, leading dimensions */
  Mat                    A[3];
  Vec                    b[3], x[3], r[3];
  KSP                    ksp[3];
  ImmixCumulant          cum;
  PetscBool              monitor, plain_view, view; /* -transport_monitor, -ksp_view, -transport_view */
  PetscBool              viewers;                   /* some option names a viewer: keep PETSc's look-ups in KSPSolve */
  PetscReal              pole_tol;
  PetscInt               npoints;
  ImmixMixture           mix; /* of the last Solve: the other form is completed from it */
  ImmixMultiSystems      sys;
  PetscReal             *Y, *X[3];
  ImmixMultiCoefficients coef;
  ImmixTransport         bin;
  PetscBool              multi_done, bin_done, bin_exists, bin_monitored, want_bin;
  ImmixMultiRatesFn      ratesfn; /* NULL: the plain IMM */
  void                  *ratesctx;
  PetscReal              ratestol;
  ImmixMultiRates        rates;
  ImmixMultiHCS          rateshcs;
};

static PetscErrorCode SetSize(ImmixTransportSolver, PetscInt);

/*@
   ImmixTransportSolverCreate - the Navier-Stokes coefficients of a mixture of any number of species as an object: one dense Mat, three Vecs and one KSP per system (class IMMIX_TRANSPORT_CLASSID)

   Collective

   Input Parameter:
.  comm - the communicator of the object (the Mats, Vecs and KSPs are sequential)

   Output Parameter:
.  out - the solver (plain IMM until ImmixTransportSolverSetRates()); destroy it with ImmixTransportSolverDestroy()

   Notes:
   The three systems (mass, visc, heat) are created when the number of species changes and
   refilled in place at every ImmixTransportSolverSolve(), so a sweep reuses them.
   Defaults: -ksp_type preonly -pc_type lu, cumulant gaussian, pole tolerance
   IMMIX_TRANSPORT_POLE_TOL, no monitor.

.seealso: ImmixTransportSolverSetFromOptions(), ImmixTransportSolverSolve(), ImmixTransportSolverGetBinary(), ImmixTransportSolverGetCoefficients()
@*/
PetscErrorCode ImmixTransportSolverCreate(MPI_Comm comm, ImmixTransportSolver *out)
{
  ImmixTransportSolver s;
  PetscInt             nmax = IMMIX_MAXS * (IMMIX_MAXS + 1);

  PetscFunctionBegin;
  PetscValidPointer(out, 2);
  *out = NULL;
  PetscCall(ImmixInitializePackage());
  PetscCall(PetscHeaderCreate(s, IMMIX_TRANSPORT_CLASSID, "ImmixTransportSolver", "Navier-Stokes coefficients of s species (docs/transport.md, docs/multicomponent.md)", "ImmixTransportSolver", comm, ImmixTransportSolverDestroy, ImmixTransportSolverView));
  s->viewers  = PETSC_TRUE; /* until SetFromOptions has looked */
  s->cum      = IMMIX_CUMULANT_GAUSSIAN;
  s->pole_tol = IMMIX_TRANSPORT_POLE_TOL;
  s->want_bin = PETSC_TRUE;
  for (int k = 0; k < 3; k++) {
    PC pc;
    PetscCall(KSPCreate(PETSC_COMM_SELF, &s->ksp[k]));
    PetscCall(KSPSetType(s->ksp[k], KSPPREONLY));
    PetscCall(KSPGetPC(s->ksp[k], &pc));
    PetscCall(PCSetType(pc, PCLU));
    PetscCall(KSPSetOptionsPrefix(s->ksp[k], prefixes[k]));
  }
  PetscCall(SetSize(s, 2)); /* the binary systems exist before SetFromOptions: the KSPs see their Mats (as -help lists) */
  PetscCall(ImmixMultiSystemsCreate(IMMIX_MAXS, &s->sys));
  PetscCall(PetscMalloc4(nmax, &s->Y, nmax, &s->X[0], nmax, &s->X[1], nmax, &s->X[2]));
  *out = s;
  PetscFunctionReturn(0);
}

/*@
   ImmixTransportSolverSetOptionsPrefix - the prefix of the solver's options and of its three KSPs (<prefix>mass_ ...)

   Logically collective

   Input Parameters:
+  s - the solver
-  prefix - the prefix (NULL: none)

.seealso: ImmixTransportSolverSetFromOptions()
@*/
PetscErrorCode ImmixTransportSolverSetOptionsPrefix(ImmixTransportSolver s, const char prefix[])
{
  PetscFunctionBegin;
  PetscValidHeaderSpecific(s, IMMIX_TRANSPORT_CLASSID, 1);
  PetscCall(PetscObjectSetOptionsPrefix((PetscObject)s, prefix));
  for (int k = 0; k < 3; k++) {
    PetscCall(KSPSetOptionsPrefix(s->ksp[k], prefix));
    PetscCall(KSPAppendOptionsPrefix(s->ksp[k], prefixes[k]));
  }
  PetscFunctionReturn(0);
}

/*@C
   ImmixTransportSolverSetRates - temperature-dependent pair rates (the improved Maxwell model): each Solve gets the HCS and its rates from ImmixMultiHCSSolveRates(fn, ctx, tol)

   Logically collective

   Input Parameters:
+  s - the solver
.  fn - the rates w_ij(T) (NULL: the plain IMM)
.  ctx - its context
-  tol - the relative residual of the Newton iteration on the temperature ratios

   Notes:
   With rates there is no binary form: ImmixTransportSolverGetBinary() refuses.

.seealso: ImmixCollisionTransport(), ImmixCollisionGetRates()
@*/
PetscErrorCode ImmixTransportSolverSetRates(ImmixTransportSolver s, ImmixMultiRatesFn fn, void *ctx, PetscReal tol)
{
  PetscFunctionBegin;
  PetscValidHeaderSpecific(s, IMMIX_TRANSPORT_CLASSID, 1);
  s->ratesfn  = fn;
  s->ratesctx = ctx;
  s->ratestol = tol;
  PetscFunctionReturn(0);
}

/*@
   ImmixTransportSolverSetCumulant - the HCS fourth moments used in the heat-flux right-hand side Y

   Not collective

   Input Parameters:
+  s - the solver
-  c - IMMIX_CUMULANT_GAUSSIAN (without the fourth cumulant, the paper's b16-b18) or
       IMMIX_CUMULANT_EXACT (the exact HCS fourth moments; the heat coefficients are +inf
       where they do not exist, xi >= 0)

.seealso: ImmixTransportSolverGetCumulant(), ImmixTransportSolverSetFromOptions() (-hcs_cumulant)
@*/
PetscErrorCode ImmixTransportSolverSetCumulant(ImmixTransportSolver s, ImmixCumulant c)
{
  PetscFunctionBegin;
  PetscValidHeaderSpecific(s, IMMIX_TRANSPORT_CLASSID, 1);
  s->cum = c;
  PetscFunctionReturn(0);
}

/*@
   ImmixTransportSolverGetCumulant - the cumulant choice of the heat-flux right-hand side

   Not collective

   Input Parameter:
.  s - the solver

   Output Parameter:
.  c - IMMIX_CUMULANT_GAUSSIAN or IMMIX_CUMULANT_EXACT

.seealso: ImmixTransportSolverSetCumulant()
@*/
PetscErrorCode ImmixTransportSolverGetCumulant(ImmixTransportSolver s, ImmixCumulant *c)
{
  PetscFunctionBegin;
  PetscValidHeaderSpecific(s, IMMIX_TRANSPORT_CLASSID, 1);
  *c = s->cum;
  PetscFunctionReturn(0);
}

/*@
   ImmixTransportSolverSetMonitor - prints, after each solve, the condition estimate and relative residual of each system

   Not collective

   Input Parameters:
+  s - the solver
-  flg - PETSC_TRUE to print one '#' line per point (-transport_monitor)

.seealso: ImmixTransportSolverGetMonitor(), ImmixTransportSolverSetFromOptions()
@*/
PetscErrorCode ImmixTransportSolverSetMonitor(ImmixTransportSolver s, PetscBool flg)
{
  PetscFunctionBegin;
  PetscValidHeaderSpecific(s, IMMIX_TRANSPORT_CLASSID, 1);
  s->monitor = flg;
  PetscFunctionReturn(0);
}

/*@
   ImmixTransportSolverGetMonitor - whether the solver prints its per-point monitor line

   Not collective

   Input Parameter:
.  s - the solver

   Output Parameter:
.  flg - the monitor flag

.seealso: ImmixTransportSolverSetMonitor()
@*/
PetscErrorCode ImmixTransportSolverGetMonitor(ImmixTransportSolver s, PetscBool *flg)
{
  PetscFunctionBegin;
  PetscValidHeaderSpecific(s, IMMIX_TRANSPORT_CLASSID, 1);
  *flg = s->monitor;
  PetscFunctionReturn(0);
}

/*@
   ImmixTransportSolverSetPoleTolerance - the relative distance to a zero of a determinant factor within which a coefficient is reported as a pole

   Not collective

   Input Parameters:
+  s - the solver
-  tol - the relative pole tolerance (docs/transport.md sect. 11); 0 disables the pole
         flags; default IMMIX_TRANSPORT_POLE_TOL

   Errors: PETSC_ERR_ARG_OUTOFRANGE for tol < 0.

.seealso: ImmixTransportSolverGetPoleTolerance(), ImmixTransportSetStatus(), ImmixTransportFlagPoles()
@*/
PetscErrorCode ImmixTransportSolverSetPoleTolerance(ImmixTransportSolver s, PetscReal tol)
{
  PetscFunctionBegin;
  PetscValidHeaderSpecific(s, IMMIX_TRANSPORT_CLASSID, 1);
  PetscCheck(tol >= 0, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "pole tolerance must be >= 0 (got %g)", (double)tol);
  s->pole_tol = tol;
  PetscFunctionReturn(0);
}

/*@
   ImmixTransportSolverGetPoleTolerance - the solver's relative pole tolerance

   Not collective

   Input Parameter:
.  s - the solver

   Output Parameter:
.  tol - the tolerance

.seealso: ImmixTransportSolverSetPoleTolerance()
@*/
PetscErrorCode ImmixTransportSolverGetPoleTolerance(ImmixTransportSolver s, PetscReal *tol)
{
  PetscFunctionBegin;
  PetscValidHeaderSpecific(s, IMMIX_TRANSPORT_CLASSID, 1);
  *tol = s->pole_tol;
  PetscFunctionReturn(0);
}

/* does some option name of the database name a viewer?  (PETSc's viewer options contain
   "view", e.g. -ksp_view, -mat_factor_view, -log_view, or are -ksp_converged_reason.)
   PetscOptionsGetAll lists "-name value -name value ..."; names are the words starting
   with '-' and a letter or '_' (a negative number value starts with '-' and a digit or '.') */
static PetscErrorCode AnyViewerOption(PetscBool *any)
{
  char *all;

  PetscFunctionBegin;
  *any = PETSC_FALSE;
  PetscCall(PetscOptionsGetAll(NULL, &all));
  for (char *save = NULL, *w = strtok_r(all, " ", &save); w && !*any; w = strtok_r(NULL, " ", &save)) {
    if (w[0] != '-' || !(isalpha((unsigned char)w[1]) || w[1] == '_')) continue; /* a value */
    if (strstr(w, "view") || strstr(w, "converged_reason")) *any = PETSC_TRUE;
  }
  PetscCall(PetscFree(all));
  PetscFunctionReturn(0);
}

/*@
   ImmixTransportSolverSetFromOptions - configures the solver and its three KSPs from the options database

   Collective

   Input Parameter:
.  s - the solver

   Options Database Keys:
+  -hcs_cumulant <gaussian,exact> - the HCS fourth moments in the heat-flux Y
.  -transport_monitor - print condition estimates (binary form: and relative residuals) of each system
.  -transport_view - view the solver (ImmixTransportSolverView()) after each solve
.  -ksp_view - view the three KSPs after each solve
.  -ksp_type, -pc_type, ... - (plain) apply to all three systems
-  -mass_ksp_type, -visc_ksp_type, -heat_ksp_type, ... - per system; take precedence

   Notes:
   Each KSP is configured twice, first with the object's prefix, then with its system's
   prefix appended (mass_, visc_, heat_).  When no option of the database names a viewer,
   PETSc's viewer look-ups inside KSPSolve are switched off around the solves.

.seealso: ImmixTransportSolverCreate(), ImmixTransportSolverSetCumulant(), ImmixTransportSolverSetMonitor()
@*/
PetscErrorCode ImmixTransportSolverSetFromOptions(ImmixTransportSolver s)
{
  const char *cums[] = {"gaussian", "exact"}, *prefix;
  PetscInt    which  = (PetscInt)s->cum;

  PetscFunctionBegin;
  PetscValidHeaderSpecific(s, IMMIX_TRANSPORT_CLASSID, 1);
  prefix = ((PetscObject)s)->prefix;
  PetscOptionsBegin(PetscObjectComm((PetscObject)s), prefix, "immix transport: Navier-Stokes coefficients (docs/transport.md, docs/multicomponent.md); KSP/PC options: plain -ksp_* -pc_* apply to all three systems, prefixes -mass_ -visc_ -heat_ override (default -ksp_type preonly -pc_type lu)", NULL);
  PetscCall(PetscOptionsEList("-hcs_cumulant", "HCS fourth moments in the heat-flux Y: gaussian (paper, b16-b18) or exact (needs xi < 0)", NULL, cums, 2, cums[which], &which, NULL));
  PetscCall(PetscOptionsBool("-transport_monitor", "Print condition estimate and relative residual of each system at each point (as '#' lines)", NULL, s->monitor, &s->monitor, NULL));
  PetscCall(PetscOptionsName("-transport_view", "View the solver (ImmixTransportSolverView: coefficients and KSPs) after each solve", "ImmixTransportSolverView", &s->view));
  PetscCall(PetscOptionsName("-ksp_view", "View the three KSPs (ASCII, stdout) after each solve; per system: -mass_ksp_view, -visc_ksp_view, -heat_ksp_view", NULL, &s->plain_view));
  PetscOptionsEnd();
  s->cum = (ImmixCumulant)which;
  for (int k = 0; k < 3; k++) { /* the plain options first, then the system's own prefix */
    PetscCall(KSPSetOptionsPrefix(s->ksp[k], prefix));
    PetscCall(KSPSetFromOptions(s->ksp[k]));
    PetscCall(KSPAppendOptionsPrefix(s->ksp[k], prefixes[k]));
    PetscCall(KSPSetFromOptions(s->ksp[k]));
  }
  PetscCall(AnyViewerOption(&s->viewers));
  PetscFunctionReturn(0);
}

/* (re)create the Mats and Vecs for s species; KSPs are kept (reset on a size change) */
static PetscErrorCode SetSize(ImmixTransportSolver t, PetscInt s)
{
  PetscInt n[3] = {(s + 1) * (s - 1), s, s * (s + 1)};

  PetscFunctionBegin;
  if (s == t->s) PetscFunctionReturn(0);
  for (int k = 0; k < 3; k++) {
    if (t->A[k]) PetscCall(KSPReset(t->ksp[k]));
    PetscCall(MatDestroy(&t->A[k]));
    PetscCall(VecDestroy(&t->b[k]));
    PetscCall(VecDestroy(&t->x[k]));
    PetscCall(VecDestroy(&t->r[k]));
    t->n[k] = n[k];
    if (!n[k]) continue;
    PetscCall(MatCreateSeqDense(PETSC_COMM_SELF, n[k], n[k], NULL, &t->A[k]));
    PetscCall(MatAssemblyBegin(t->A[k], MAT_FINAL_ASSEMBLY));
    PetscCall(MatAssemblyEnd(t->A[k], MAT_FINAL_ASSEMBLY));
    PetscCall(MatDenseGetLDA(t->A[k], &t->lda[k]));
    PetscCall(MatCreateVecs(t->A[k], &t->x[k], &t->b[k]));
    PetscCall(VecDuplicate(t->b[k], &t->r[k]));
    PetscCall(KSPSetOperators(t->ksp[k], t->A[k], t->A[k]));
  }
  t->s = s;
  PetscFunctionReturn(0);
}

static void SetInf(PetscInt cnt, PetscReal *v)
{
  for (PetscInt k = 0; k < cnt; k++) v[k] = IMMIX_INF;
}

/* fill Mat k (column-major) and its rhs from row-major arrays, solve, condition estimate;
   skip_singular: a singular matrix gives x = inf without a KSP solve (the s-species form; the
   binary form solves anyway: a pole may explain the singularity, ImmixTransportSetStatus()) */
static PetscErrorCode SolveOne(ImmixTransportSolver s, int k, const PetscReal A[], const PetscReal b[], PetscBool skip_singular, PetscReal x[], PetscReal *cond, PetscReal *resid, PetscBool *failed)
{
  PetscInt           n = s->n[k], lda = s->lda[k];
  PetscScalar       *a, *v;
  const PetscScalar *xv;
  KSPConvergedReason reason;
  PetscBool          sing;

  PetscFunctionBegin;
  PetscCall(MatDenseGetArrayWrite(s->A[k], &a));
  for (PetscInt r = 0; r < n; r++)
    for (PetscInt c = 0; c < n; c++) a[c * lda + r] = A[r * n + c];
  PetscCall(MatDenseRestoreArrayWrite(s->A[k], &a));
  PetscCall(VecGetArrayWrite(s->b[k], &v));
  for (PetscInt r = 0; r < n; r++) v[r] = b[r];
  PetscCall(VecRestoreArrayWrite(s->b[k], &v));
  /* condition of the assembled matrix (cheap for small n; no right-hand side: the solution is PETSc's) */
  PetscCall(ImmixDenseSolve(n, A, 0, NULL, NULL, cond, &sing));
  *failed = sing;
  *resid  = 0;
  if (sing && skip_singular) { /* PETSc's LU would raise an error */
    SetInf(n, x);
    PetscFunctionReturn(0);
  }
  if (s->viewers) PetscCall(KSPSolve(s->ksp[k], s->b[k], s->x[k]));
  else { /* no viewer option in the database: PETSc's look-ups in KSPSolve could find nothing (file comment) */
    PetscErrorCode ierr;
    PetscCall(PetscOptionsPushGetViewerOff(PETSC_TRUE));
    ierr = KSPSolve(s->ksp[k], s->b[k], s->x[k]);
    PetscCall(PetscOptionsPopGetViewerOff()); /* popped on the error path too */
    PetscCall(ierr);
  }
  PetscCall(KSPGetConvergedReason(s->ksp[k], &reason));
  if (reason < 0) *failed = PETSC_TRUE;
  PetscCall(VecGetArrayRead(s->x[k], &xv));
  for (PetscInt r = 0; r < n; r++) x[r] = PetscRealPart(xv[r]);
  PetscCall(VecRestoreArrayRead(s->x[k], &xv));
  for (PetscInt r = 0; r < n; r++)
    if (!PetscIsNormalReal(x[r]) && x[r] != 0) *failed = PETSC_TRUE;
  if (s->monitor) { /* relative residual ||b - A x|| / ||b|| with PETSc's Mat */
    PetscReal nb, nr;
    PetscCall(MatMult(s->A[k], s->x[k], s->r[k]));
    PetscCall(VecAYPX(s->r[k], -1.0, s->b[k]));
    PetscCall(VecNorm(s->r[k], NORM_2, &nr));
    PetscCall(VecNorm(s->b[k], NORM_2, &nb));
    *resid = nb > 0 ? nr / nb : nr;
  }
  if (s->plain_view) PetscCall(KSPView(s->ksp[k], PETSC_VIEWER_STDOUT_SELF));
  PetscFunctionReturn(0);
}

/* statuses of the s-species form, +inf for what diverges or does not exist, note */
static PetscErrorCode SetStatus(ImmixTransportSolver t, const PetscBool failed[3])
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

/* the s-species form from the assembled systems (M.15) */
static PetscErrorCode CompleteMulti(ImmixTransportSolver t)
{
  ImmixMultiSystems *sys       = &t->sys;
  PetscBool          failed[3] = {PETSC_FALSE, PETSC_FALSE, PETSC_FALSE};
  PetscReal          resid;

  PetscFunctionBegin;
  if (t->multi_done) PetscFunctionReturn(0);
  PetscCall(PetscMemzero(&t->coef, sizeof(t->coef)));
  t->coef.cond[0] = 1;
  if (!sys->mass_defined) {
    SetInf(t->n[0], t->X[0]);
    failed[0] = PETSC_TRUE;
  } else if (t->n[0]) PetscCall(SolveOne(t, 0, sys->mass, sys->massY, PETSC_TRUE, t->X[0], &t->coef.cond[0], &resid, &failed[0]));
  PetscCall(SolveOne(t, 1, sys->visc, sys->viscY, PETSC_TRUE, t->X[1], &t->coef.cond[1], &resid, &failed[1]));
  if (sys->heat_defined) {
    PetscCall(ImmixMultiHeatRHS(&t->mix, sys, t->X[0], t->Y));
    PetscCall(SolveOne(t, 2, sys->heat, t->Y, PETSC_TRUE, t->X[2], &t->coef.cond[2], &resid, &failed[2]));
  } else {
    SetInf(t->n[2], t->X[2]);
    t->coef.cond[2] = 1;
    failed[2]       = PETSC_TRUE;
  }
  PetscCall(ImmixMultiFinish(&t->mix, sys, t->X[0], t->X[1], t->X[2], &t->coef));
  PetscCall(SetStatus(t, failed));
  t->multi_done = PETSC_TRUE;
  if (t->monitor) PetscCall(PetscPrintf(PetscObjectComm((PetscObject)t), "# transport_monitor point %" PetscInt_FMT ": cond mass %.3e visc %.3e heat %.3e%s%s\n", t->npoints - 1, (double)t->coef.cond[0], (double)t->coef.cond[1], (double)t->coef.cond[2], t->coef.note[0] ? " | " : "", t->coef.note));
  PetscFunctionReturn(0);
}

/* the binary form (s = 2, plain IMM, 0 < x1 < 1): the same systems in the binary unknowns,
   the binary statuses and poles (docs/transport.md T.3-T.5, sect. 11) */
static PetscErrorCode CompleteBinary(ImmixTransportSolver s)
{
  ImmixTransportSystems bs;
  ImmixTransport       *t = &s->bin;
  PetscReal             Xm[3], Xv[2], Xh[6], Y[6];
  PetscBool             failed[3] = {PETSC_FALSE, PETSC_FALSE, PETSC_FALSE};

  PetscFunctionBegin;
  if (s->bin_done) PetscFunctionReturn(0);
  PetscCall(PetscMemzero(t, sizeof(*t)));
  PetscCall(ImmixTransportSystemsFromMulti(&s->mix, &s->sys, s->cum, &bs));
  PetscCall(SolveOne(s, 0, &bs.mass[0][0], bs.massY, PETSC_FALSE, Xm, &t->cond[0], &t->resid[0], &failed[0]));
  PetscCall(SolveOne(s, 1, &bs.visc[0][0], bs.viscY, PETSC_FALSE, Xv, &t->cond[1], &t->resid[1], &failed[1]));
  if (s->cum == IMMIX_CUMULANT_EXACT && !bs.der.fourth_exists) {
    for (int k = 0; k < 6; k++) Xh[k] = IMMIX_INF;
    t->cond[2] = 1;
  } else {
    PetscCall(ImmixTransportHeatRHS(&s->mix, &bs, Xm, Y));
    PetscCall(SolveOne(s, 2, &bs.heat[0][0], Y, PETSC_FALSE, Xh, &t->cond[2], &t->resid[2], &failed[2]));
  }
  PetscCall(ImmixTransportFinish(&s->mix, Xm, Xv, Xh, t));
  PetscCall(ImmixTransportSetStatus(&s->mix, &bs, failed, s->pole_tol, t));
  s->bin_done = PETSC_TRUE;
  PetscFunctionReturn(0);
}

/*@
   ImmixTransportSolverSolve - the Navier-Stokes coefficients of a mixture of s species (logged as ImmixTransportSolve)

   Not collective

   Input Parameters:
+  s - the solver
-  mix - the mixture (set up; any s, any x_i in [0, 1])

   Notes:
   Assembles the mass, viscosity and heat systems once (the HCS, with rates by
   ImmixMultiHCSSolveRates()) and solves them; read the coefficients with
   ImmixTransportSolverGetCoefficients() (or GetDiffusion/GetViscosity/GetHeat) and, for a
   binary mixture of the plain IMM with 0 < x1 < 1, the binary result with
   ImmixTransportSolverGetBinary().  A singular system is a status, not an error.

   Errors: the HCS solver's (with rates: a Newton that does not converge).

.seealso: ImmixTransportSolverGetBinary(), ImmixTransportSolverGetCoefficients(), ImmixTransportSolverView()
@*/
PetscErrorCode ImmixTransportSolverSolve(ImmixTransportSolver s, const ImmixMixture *mix)
{
  ImmixMultiSystems *sys = &s->sys;

  PetscFunctionBegin;
  PetscValidHeaderSpecific(s, IMMIX_TRANSPORT_CLASSID, 1);
  PetscCall(PetscLogEventBegin(IMMIX_TRANSPORT_Solve, s, 0, 0, 0));
  PetscCall(SetSize(s, mix->s));
  s->mix        = *mix;
  s->multi_done = s->bin_done = s->bin_monitored = PETSC_FALSE;
  /* chi and Bmass are not set where no heat matrices exist (ImmixTransportAssemble()) */
  PetscCall(PetscMemzero(sys->chi, sizeof(sys->chi)));
  PetscCall(PetscMemzero(sys->Bmass, sizeof(sys->Bmass)));
  if (s->ratesfn) {
    PetscCall(ImmixMultiHCSSolveRates(mix, s->ratesfn, s->ratesctx, s->ratestol, &s->rates, &s->rateshcs));
    PetscCall(ImmixMultiAssembleRates(mix, &s->rates, &s->rateshcs, s->cum, sys));
  } else PetscCall(ImmixMultiAssemble(mix, s->cum, sys));
  PetscCall(ImmixTransportBinarySystemsExist(mix, sys, PETSC_FALSE, &s->bin_exists));
  if (s->ratesfn) s->bin_exists = PETSC_FALSE; /* the binary systems are the plain IMM's */
  s->npoints++;
  if (s->bin_exists && s->want_bin) PetscCall(CompleteBinary(s));
  else PetscCall(CompleteMulti(s));
  PetscCall(PetscLogEventEnd(IMMIX_TRANSPORT_Solve, s, 0, 0, 0));
  if (s->view) PetscCall(PetscObjectViewFromOptions((PetscObject)s, NULL, "-transport_view"));
  PetscFunctionReturn(0);
}

/*@
   ImmixTransportSolverGetBinary - the binary result of the last solve: the s = 2 special case (D, Dp, D', eta_i, D''_i, L_i, kappa_i, reduced forms, the HCS, statuses, pole factors)

   Not collective

   Input Parameter:
.  s - the solver, after ImmixTransportSolverSolve() at a binary mixture of the plain IMM

   Output Parameter:
.  t - the binary coefficients (units n = T = m2 = nu = 1), cond/resid of each system and
       the binary statuses and poles (docs/transport.md sect. 11)

   Notes:
   The binary unknowns (D, Dp, D'), (eta1, eta2), (D''_i, L_i, kappa_i) of the same
   assembled systems (ImmixTransportAssemble()); the tracer limit is ImmixTransportTracer().
   With -transport_monitor the binary monitor line of the point is printed on the first call.

   Errors: PETSC_ERR_SUP for s != 2 or pair rates; PETSC_ERR_USER_INPUT for x1 outside
   (0, 1) or a degenerate HCS eigenvalue (those of ImmixTransportAssemble()).

.seealso: ImmixTransportSolverSolve(), ImmixTransportComputeDirect(), ImmixTransportSetStatus()
@*/
PetscErrorCode ImmixTransportSolverGetBinary(ImmixTransportSolver s, ImmixTransport *t)
{
  const ImmixTransport *b = &s->bin;

  PetscFunctionBegin;
  PetscValidHeaderSpecific(s, IMMIX_TRANSPORT_CLASSID, 1);
  PetscCheck(s->npoints > 0, PETSC_COMM_SELF, PETSC_ERR_ORDER, "no state point solved yet: call ImmixTransportSolverSolve first");
  PetscCheck(!s->ratesfn, PETSC_COMM_SELF, PETSC_ERR_SUP, "the binary transport result is the plain IMM's: this solver has pair rates (ImmixTransportSolverSetRates)");
  PetscCall(ImmixTransportBinarySystemsExist(&s->mix, &s->sys, PETSC_TRUE, &s->bin_exists));
  s->want_bin = PETSC_TRUE;
  PetscCall(CompleteBinary(s));
  if (s->monitor && !s->bin_monitored)
    PetscCall(PetscPrintf(PetscObjectComm((PetscObject)s), "# transport_monitor point %" PetscInt_FMT ": mass cond %.3e resid %.3e | visc cond %.3e resid %.3e | heat cond %.3e resid %.3e%s%s\n", s->npoints - 1, (double)b->cond[0], (double)b->resid[0], (double)b->cond[1], (double)b->resid[1], (double)b->cond[2], (double)b->resid[2], b->note[0] ? " | " : "", b->note));
  s->bin_monitored = PETSC_TRUE;
  *t               = *b;
  PetscFunctionReturn(0);
}

/* the s-species form of the last solve, completed if the solve made the binary one */
static PetscErrorCode GetMulti(ImmixTransportSolver t)
{
  PetscFunctionBegin;
  PetscValidHeaderSpecific(t, IMMIX_TRANSPORT_CLASSID, 1);
  PetscCheck(t->npoints > 0, PETSC_COMM_SELF, PETSC_ERR_ORDER, "no state point solved yet: call ImmixTransportSolverSolve first");
  t->want_bin = PETSC_FALSE;
  PetscCall(CompleteMulti(t));
  PetscFunctionReturn(0);
}

/*@
   ImmixTransportSolverGetCoefficients - every coefficient of the last solve in the s-species form, with statuses and condition estimates

   Not collective

   Input Parameter:
.  t - the solver, after ImmixTransportSolverSolve()

   Output Parameter:
.  c - the coefficients (immix/multi.h; units n = T = m_s = nu = 1)

   Errors: PETSC_ERR_ORDER before the first solve.

.seealso: ImmixTransportSolverGetDiffusion(), ImmixTransportSolverGetBinary()
@*/
PetscErrorCode ImmixTransportSolverGetCoefficients(ImmixTransportSolver t, ImmixMultiCoefficients *c)
{
  PetscFunctionBegin;
  PetscCall(GetMulti(t));
  *c = t->coef;
  PetscFunctionReturn(0);
}

/*@
   ImmixTransportSolverGetHCS - the homogeneous cooling state of the last solve (with rates: at the converged rates)

   Not collective

   Input Parameter:
.  t - the solver, after ImmixTransportSolverSolve()

   Output Parameter:
.  h - the HCS of s species

   Errors: PETSC_ERR_ORDER before the first solve.

.seealso: ImmixTransportSolverGetCoefficients()
@*/
PetscErrorCode ImmixTransportSolverGetHCS(ImmixTransportSolver t, ImmixMultiHCS *h)
{
  PetscFunctionBegin;
  PetscValidHeaderSpecific(t, IMMIX_TRANSPORT_CLASSID, 1);
  PetscCheck(t->npoints > 0, PETSC_COMM_SELF, PETSC_ERR_ORDER, "no state point solved yet: call ImmixTransportSolverSolve first");
  *h = t->sys.hcs;
  PetscFunctionReturn(0);
}

/*@
   ImmixTransportSolverGetDiffusion - the mass-flux coefficients of the last solve (s-species form)

   Not collective

   Input Parameter:
.  t - the solver, after ImmixTransportSolverSolve()

   Output Parameters (NULL: skip):
+  D - D_ij row-major s x (s-1)
.  Dp - pressure diffusion, length s
.  DT - thermal diffusion, length s
-  st - the status of the mass system

.seealso: ImmixTransportSolverGetCoefficients()
@*/
PetscErrorCode ImmixTransportSolverGetDiffusion(ImmixTransportSolver t, PetscReal D[], PetscReal Dp[], PetscReal DT[], ImmixCoefStatus *st)
{
  PetscFunctionBegin;
  PetscCall(GetMulti(t));
  for (PetscInt i = 0; i < t->s; i++) {
    if (D)
      for (PetscInt j = 0; j < t->s - 1; j++) D[i * (t->s - 1) + j] = t->coef.D[i][j];
    if (Dp) Dp[i] = t->coef.Dp[i];
    if (DT) DT[i] = t->coef.DT[i];
  }
  if (st) *st = t->coef.mass_status;
  PetscFunctionReturn(0);
}

/*@
   ImmixTransportSolverGetViscosity - the shear viscosity of the last solve (s-species form)

   Not collective

   Input Parameter:
.  t - the solver, after ImmixTransportSolverSolve()

   Output Parameters (NULL: skip):
+  eta - the shear viscosity
.  eta_i - the partial viscosities, length s
-  st - the status of the viscosity system

.seealso: ImmixTransportSolverGetCoefficients()
@*/
PetscErrorCode ImmixTransportSolverGetViscosity(ImmixTransportSolver t, PetscReal *eta, PetscReal eta_i[], ImmixCoefStatus *st)
{
  PetscFunctionBegin;
  PetscCall(GetMulti(t));
  if (eta) *eta = t->coef.eta;
  if (eta_i)
    for (PetscInt i = 0; i < t->s; i++) eta_i[i] = t->coef.eta_i[i];
  if (st) *st = t->coef.visc_status;
  PetscFunctionReturn(0);
}

/*@
   ImmixTransportSolverGetHeat - the heat-flux coefficients of the last solve (s-species form)

   Not collective

   Input Parameter:
.  t - the solver, after ImmixTransportSolverSolve()

   Output Parameters (NULL: skip):
+  Dpp - Dufour coefficients D''_j, length s-1
.  L - the pressure-energy coefficient
.  kappa - the thermal conductivity
.  Dpp_i - partial D''_ij row-major s x (s-1)
.  L_i - partial L_i, length s
.  kappa_i - partial kappa_i, length s
-  st - the status of the heat system

.seealso: ImmixTransportSolverGetCoefficients()
@*/
PetscErrorCode ImmixTransportSolverGetHeat(ImmixTransportSolver t, PetscReal Dpp[], PetscReal *L, PetscReal *kappa, PetscReal Dpp_i[], PetscReal L_i[], PetscReal kappa_i[], ImmixCoefStatus *st)
{
  const PetscInt s = t->s;

  PetscFunctionBegin;
  PetscCall(GetMulti(t));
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

/*@
   ImmixTransportSolverView - the cumulant, the number of points solved, the coefficients of the last solve (s-species form) and the KSPs

   Collective

   Input Parameters:
+  t - the solver
-  v - an ASCII viewer (NULL: stdout of the solver's communicator)

.seealso: ImmixTransportSolverSetFromOptions() (-transport_view)
@*/
PetscErrorCode ImmixTransportSolverView(ImmixTransportSolver t, PetscViewer v)
{
  const ImmixMultiCoefficients *c         = &t->coef;
  const char                   *stname[3] = {"ok", "diverges", "does not exist"};

  PetscFunctionBegin;
  PetscValidHeaderSpecific(t, IMMIX_TRANSPORT_CLASSID, 1);
  if (!v) v = PETSC_VIEWER_STDOUT_(PetscObjectComm((PetscObject)t));
  /* the header keeps the words of the former s-species object: scripts grep for it */
  PetscCall(PetscViewerASCIIPrintf(v, "ImmixTransportSolver: %s cumulant, %" PetscInt_FMT " points solved\n", t->cum == IMMIX_CUMULANT_EXACT ? "exact" : "Gaussian", t->npoints));
  if (!t->npoints) PetscFunctionReturn(0);
  PetscCall(CompleteMulti(t));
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

/*@
   ImmixTransportSolverDestroy - drops one reference; the last frees the Mats, Vecs and KSPs

   Collective

   Input Parameter:
.  ps - the solver; set to NULL (NULL is a no-op)

.seealso: ImmixTransportSolverCreate()
@*/
PetscErrorCode ImmixTransportSolverDestroy(ImmixTransportSolver *ps)
{
  ImmixTransportSolver s;

  PetscFunctionBegin;
  ImmixObjectDereference(ps, IMMIX_TRANSPORT_CLASSID);
  s = *ps;
  for (int k = 0; k < 3; k++) {
    PetscCall(KSPDestroy(&s->ksp[k]));
    PetscCall(MatDestroy(&s->A[k]));
    PetscCall(VecDestroy(&s->b[k]));
    PetscCall(VecDestroy(&s->x[k]));
    PetscCall(VecDestroy(&s->r[k]));
  }
  PetscCall(ImmixMultiSystemsDestroy(&s->sys));
  PetscCall(PetscFree4(s->Y, s->X[0], s->X[1], s->X[2]));
  PetscCall(PetscHeaderDestroy(ps));
  PetscFunctionReturn(0);
}
