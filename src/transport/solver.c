/*
   PETSc path for the three transport systems (docs/transport.md T.3-T.5): one dense Mat,
   two Vecs and one KSP per system, created once and reused over a sweep (the Mat is
   refilled in place; its state change makes the PC refactor).

   KSP configuration: KSPSetType(preonly) + PCSetType(lu) first (the defaults), then
   KSPSetFromOptions twice: without prefix (so plain -ksp_type gmres -pc_type none,
   -ksp_monitor, ... apply to all three systems) and with the system's prefix mass_,
   visc_ or heat_ (e.g. -heat_ksp_type gmres), which takes precedence.  -ksp_view
   (plain) views every system after each solve; -mass_ksp_view etc. are handled by
   PETSc itself.

   Per point only the solve itself: the Mats and Vecs are refilled in place (their
   leading dimensions read once, at creation), the KSPs are configured once.  Inside each
   KSPSolve PETSc 3.18 looks two viewer options up in the options database
   (-<prefix>ksp_converged_reason, -<prefix>mat_factor_view); when no option of the
   database names a viewer (contains "view" or "converged_reason", checked at
   SetFromOptions) these look-ups are switched off around the solves
   (PetscOptionsPushGetViewerOff): they could not find anything.
*/
#include "../core/immiximpl.h"
#include <immix/transport.h>
#include <ctype.h>
#include <string.h>

static const char *const prefixes[3] = {"mass_", "visc_", "heat_"};
static const PetscInt    sizes[3]    = {3, 2, 6};

/* a PETSc object (PETSCHEADER: communicator, options prefix, references) */
struct _p_ImmixTransportSolver {
  PETSCHEADER(struct _ImmixNoOps);
  Mat           A[3];
  Vec           b[3], x[3], r[3];
  KSP           ksp[3];
  PetscInt      lda[3]; /* of the dense Mats, fixed at creation */
  ImmixCumulant cum;
  PetscBool     monitor, plain_view;
  PetscBool     viewers; /* some option of the database names a viewer: keep PETSc's look-ups in KSPSolve */
  PetscReal     pole_tol;
  PetscInt      npoints;
};

/*@
   ImmixTransportSolverCreate - the PETSc path of the binary Navier-Stokes coefficients: one dense Mat, two Vecs and one KSP per system (class IMMIX_TRANSPORT_CLASSID)

   Collective

   Input Parameter:
.  comm - the communicator of the object (the Mats, Vecs and KSPs are sequential)

   Output Parameter:
.  out - the solver; destroy it with ImmixTransportSolverDestroy()

   Notes:
   The three systems (docs/transport.md T.3-T.5: mass 3x3, visc 2x2, heat 6x6) are created
   once and refilled in place at every ImmixTransportSolverSolve(), so a sweep reuses them.
   Defaults: -ksp_type preonly -pc_type lu, cumulant gaussian, pole tolerance
   IMMIX_TRANSPORT_POLE_TOL, no monitor.

.seealso: ImmixTransportSolverSetFromOptions(), ImmixTransportSolverSolve(), ImmixTransportComputeDirect()
@*/
PetscErrorCode ImmixTransportSolverCreate(MPI_Comm comm, ImmixTransportSolver *out)
{
  ImmixTransportSolver s;

  PetscFunctionBegin;
  PetscValidPointer(out, 2);
  *out = NULL;
  PetscCall(ImmixInitializePackage());
  PetscCall(PetscHeaderCreate(s, IMMIX_TRANSPORT_CLASSID, "ImmixTransportSolver", "binary Navier-Stokes coefficients (docs/transport.md)", "ImmixTransportSolver", comm, ImmixTransportSolverDestroy, NULL));
  s->viewers  = PETSC_TRUE; /* until SetFromOptions has looked */
  s->cum      = IMMIX_CUMULANT_GAUSSIAN;
  s->pole_tol = IMMIX_TRANSPORT_POLE_TOL;
  for (int k = 0; k < 3; k++) {
    PC pc;
    PetscCall(MatCreateSeqDense(PETSC_COMM_SELF, sizes[k], sizes[k], NULL, &s->A[k]));
    PetscCall(MatAssemblyBegin(s->A[k], MAT_FINAL_ASSEMBLY));
    PetscCall(MatAssemblyEnd(s->A[k], MAT_FINAL_ASSEMBLY));
    PetscCall(MatDenseGetLDA(s->A[k], &s->lda[k]));
    PetscCall(MatCreateVecs(s->A[k], &s->x[k], &s->b[k]));
    PetscCall(VecDuplicate(s->b[k], &s->r[k]));
    PetscCall(KSPCreate(PETSC_COMM_SELF, &s->ksp[k]));
    PetscCall(KSPSetOperators(s->ksp[k], s->A[k], s->A[k]));
    PetscCall(KSPSetType(s->ksp[k], KSPPREONLY));
    PetscCall(KSPGetPC(s->ksp[k], &pc));
    PetscCall(PCSetType(pc, PCLU));
    PetscCall(KSPSetOptionsPrefix(s->ksp[k], prefixes[k]));
  }
  *out = s;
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
.  -transport_monitor - print condition estimate and relative residual of each system
.  -ksp_view - view the three KSPs after each solve
.  -ksp_type, -pc_type, ... - (plain) apply to all three systems
-  -mass_ksp_type, -visc_ksp_type, -heat_ksp_type, ... - per system; take precedence

   Notes:
   Each KSP is configured twice, first without prefix, then with its system's prefix
   (mass_, visc_, heat_).  When no option of the database names a viewer, PETSc's viewer
   look-ups inside KSPSolve are switched off around the solves (they could find nothing).

.seealso: ImmixTransportSolverCreate(), ImmixTransportSolverSetCumulant(), ImmixTransportSolverSetMonitor()
@*/
PetscErrorCode ImmixTransportSolverSetFromOptions(ImmixTransportSolver s)
{
  const char *cums[] = {"gaussian", "exact"};
  PetscInt    which  = (PetscInt)s->cum;

  PetscFunctionBegin;
  PetscValidHeaderSpecific(s, IMMIX_TRANSPORT_CLASSID, 1);
  PetscOptionsBegin(PetscObjectComm((PetscObject)s), NULL, "immix transport: Navier-Stokes coefficients (docs/transport.md); KSP/PC options: plain -ksp_* -pc_* apply to all three systems, prefixes -mass_ -visc_ -heat_ override (default -ksp_type preonly -pc_type lu)", NULL);
  PetscCall(PetscOptionsEList("-hcs_cumulant", "HCS fourth moments in the heat-flux Y: gaussian (paper, b16-b18) or exact (needs xi < 0)", NULL, cums, 2, cums[which], &which, NULL));
  PetscCall(PetscOptionsBool("-transport_monitor", "Print condition estimate and relative residual of each system at each point (as '#' lines)", NULL, s->monitor, &s->monitor, NULL));
  PetscCall(PetscOptionsName("-ksp_view", "View the three KSPs (ASCII, stdout) after each solve; per system: -mass_ksp_view, -visc_ksp_view, -heat_ksp_view", NULL, &s->plain_view));
  PetscOptionsEnd();
  s->cum = (ImmixCumulant)which;
  for (int k = 0; k < 3; k++) {
    PetscCall(KSPSetOptionsPrefix(s->ksp[k], NULL));
    PetscCall(KSPSetFromOptions(s->ksp[k]));
    PetscCall(KSPSetOptionsPrefix(s->ksp[k], prefixes[k]));
    PetscCall(KSPSetFromOptions(s->ksp[k]));
  }
  PetscCall(AnyViewerOption(&s->viewers));
  PetscFunctionReturn(0);
}

/* fill the dense Mat (column-major storage) and the rhs from row-major arrays */
static PetscErrorCode Load(ImmixTransportSolver s, int k, const PetscReal A[], const PetscReal b[])
{
  PetscScalar *a, *v;
  PetscInt     n = sizes[k], lda = s->lda[k];

  PetscFunctionBegin;
  PetscCall(MatDenseGetArrayWrite(s->A[k], &a));
  for (PetscInt r = 0; r < n; r++)
    for (PetscInt c = 0; c < n; c++) a[c * lda + r] = A[r * n + c];
  PetscCall(MatDenseRestoreArrayWrite(s->A[k], &a));
  PetscCall(VecGetArrayWrite(s->b[k], &v));
  for (PetscInt r = 0; r < n; r++) v[r] = b[r];
  PetscCall(VecRestoreArrayWrite(s->b[k], &v));
  PetscFunctionReturn(0);
}

static PetscErrorCode SolveOne(ImmixTransportSolver s, int k, const PetscReal A[], const PetscReal b[], PetscReal x[], PetscReal *cond, PetscReal *resid, PetscBool *failed)
{
  KSPConvergedReason reason;
  const PetscScalar *xv;
  PetscBool          sing;

  PetscFunctionBegin;
  PetscCall(Load(s, k, A, b));
  if (s->viewers) PetscCall(KSPSolve(s->ksp[k], s->b[k], s->x[k]));
  else { /* no viewer option in the database: PETSc's look-ups in KSPSolve could find nothing (file comment) */
    PetscErrorCode ierr;
    PetscCall(PetscOptionsPushGetViewerOff(PETSC_TRUE));
    ierr = KSPSolve(s->ksp[k], s->b[k], s->x[k]);
    PetscCall(PetscOptionsPopGetViewerOff()); /* popped on the error path too */
    PetscCall(ierr);
  }
  PetscCall(KSPGetConvergedReason(s->ksp[k], &reason));
  *failed = reason < 0 ? PETSC_TRUE : PETSC_FALSE;
  PetscCall(VecGetArrayRead(s->x[k], &xv));
  for (PetscInt r = 0; r < sizes[k]; r++) x[r] = PetscRealPart(xv[r]);
  PetscCall(VecRestoreArrayRead(s->x[k], &xv));
  /* condition of the assembled matrix (cheap for n <= 6; no right-hand side: the solution is PETSc's) */
  PetscCall(ImmixDenseSolve(sizes[k], A, 0, NULL, NULL, cond, &sing));
  if (sing) *failed = PETSC_TRUE;
  *resid = 0;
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

/*@
   ImmixTransportSolverSolve - the Navier-Stokes coefficients of a binary mixture by the three KSP solves (logged as ImmixTransportSolve)

   Not collective

   Input Parameters:
+  s - the solver
-  mix - the binary mixture

   Output Parameter:
.  t - every coefficient (D, Dp, D', eta_i, D''_i, L_i, kappa_i, reduced forms), the HCS
       they come from, the statuses, the poles and cond/resid of each system; units
       n = T = m2 = nu = 1

   Notes:
   Assembles the systems (ImmixTransportAssemble(), docs/transport.md T.3-T.5), solves mass
   and viscosity, builds the heat right-hand side from the mass solution
   (ImmixTransportHeatRHS()) and solves the heat system, then ImmixTransportFinish() and
   ImmixTransportSetStatus().  With the exact cumulant where the HCS fourth moments do not
   exist the heat system is not solved and its coefficients are +inf.  A failed KSP or an LU
   singular by ImmixDenseSolve()'s condition estimate marks its system as failed (a status,
   not an error).

.seealso: ImmixTransportSolverCreate(), ImmixTransportComputeDirect(), ImmixTransportSetStatus()
@*/
PetscErrorCode ImmixTransportSolverSolve(ImmixTransportSolver s, const ImmixMixture *mix, ImmixTransport *t)
{
  ImmixTransportSystems sys;
  PetscReal             Xm[3], Xv[2], Xh[6], Y[6];
  PetscBool             failed[3] = {PETSC_FALSE, PETSC_FALSE, PETSC_FALSE};

  PetscFunctionBegin;
  PetscCall(PetscMemzero(t, sizeof(*t)));
  PetscValidHeaderSpecific(s, IMMIX_TRANSPORT_CLASSID, 1);
  PetscCall(PetscLogEventBegin(IMMIX_TRANSPORT_Solve, s, 0, 0, 0));
  PetscCall(ImmixTransportAssemble(mix, s->cum, &sys));
  PetscCall(SolveOne(s, 0, &sys.mass[0][0], sys.massY, Xm, &t->cond[0], &t->resid[0], &failed[0]));
  PetscCall(SolveOne(s, 1, &sys.visc[0][0], sys.viscY, Xv, &t->cond[1], &t->resid[1], &failed[1]));
  if (s->cum == IMMIX_CUMULANT_EXACT && !sys.der.fourth_exists) {
    for (int k = 0; k < 6; k++) Xh[k] = IMMIX_INF;
    t->cond[2] = 1;
  } else {
    PetscCall(ImmixTransportHeatRHS(mix, &sys, Xm, Y));
    PetscCall(SolveOne(s, 2, &sys.heat[0][0], Y, Xh, &t->cond[2], &t->resid[2], &failed[2]));
  }
  PetscCall(ImmixTransportFinish(mix, Xm, Xv, Xh, t));
  PetscCall(ImmixTransportSetStatus(mix, &sys, failed, s->pole_tol, t));
  PetscCall(PetscLogEventEnd(IMMIX_TRANSPORT_Solve, s, 0, 0, 0));
  if (s->monitor)
    PetscCall(PetscPrintf(PetscObjectComm((PetscObject)s), "# transport_monitor point %" PetscInt_FMT ": mass cond %.3e resid %.3e | visc cond %.3e resid %.3e | heat cond %.3e resid %.3e%s%s\n", s->npoints, (double)t->cond[0], (double)t->resid[0], (double)t->cond[1], (double)t->resid[1], (double)t->cond[2], (double)t->resid[2], t->note[0] ? " | " : "", t->note));
  s->npoints++;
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
  PetscCall(PetscHeaderDestroy(ps));
  PetscFunctionReturn(0);
}
