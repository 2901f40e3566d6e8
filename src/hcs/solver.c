/*
   ImmixHCSSolver (include/immix/hcs_solver.h): the HCS of any collision model as an object.
   The state comes from the model's HCS operation (ImmixCollisionHCS); what the object adds
   is the life cycle, the options, the statuses of quantities that do not exist and the view.
*/
#include "../core/immiximpl.h"
#include <immix/hcs_solver.h>

const char *const ImmixHCSPhases[] = {"gas", "disordered", "ordered", "critical", "ImmixHCSPhase", "IMMIX_HCS_PHASE_", NULL};

struct _p_ImmixHCSSolver {
  PETSCHEADER(struct _ImmixNoOps);
  ImmixCollision coll;       /* referenced */
  PetscBool      coll_own;   /* created here: configured by SetFromOptions under the prefix */
  PetscBool      view;       /* -hcs_view */
  PetscBool      solved;     /* the last Solve succeeded */
  ImmixMixture   mix;        /* the mixture of the last Solve */
  ImmixMultiHCS  hcs;
};

/*@
   ImmixHCSSolverCreate - the homogeneous cooling state of a mixture as an object (class IMMIX_HCS_CLASSID)

   Collective

   Input Parameter:
.  comm - the communicator

   Output Parameter:
.  out - the solver; without ImmixHCSSolverSetCollision() it uses a maxwell model configured
         from the options under the solver's prefix

   Errors: PETSC_ERR_ARG_NULL for a NULL out.

.seealso: ImmixHCSSolverSetFromOptions(), ImmixHCSSolverSolve(), ImmixHCSSolverDestroy()
@*/
PetscErrorCode ImmixHCSSolverCreate(MPI_Comm comm, ImmixHCSSolver *out)
{
  ImmixHCSSolver h;

  PetscFunctionBegin;
  PetscCheck(out, PETSC_COMM_SELF, PETSC_ERR_ARG_NULL, "ImmixHCSSolverCreate: no place for the object (NULL)");
  *out = NULL;
  PetscCall(ImmixInitializePackage());
  PetscCall(PetscHeaderCreate(h, IMMIX_HCS_CLASSID, "ImmixHCSSolver", "Homogeneous cooling state (ImmixHCSSolver)", "ImmixHCSSolver", comm, ImmixHCSSolverDestroy, ImmixHCSSolverView));
  *out = h;
  PetscFunctionReturn(0);
}

/*@C
   ImmixHCSSolverSetOptionsPrefix - sets the prefix of the solver's options (-PREFIXhcs_view, ...)

   Logically collective

   Input Parameters:
+  h - the solver
-  prefix - the prefix (no leading hyphen); NULL or "" removes it

   Notes:
   A collision model the solver created itself (the default maxwell model) takes the same
   prefix; a model given by ImmixHCSSolverSetCollision() keeps its own.

.seealso: ImmixHCSSolverGetOptionsPrefix(), ImmixHCSSolverSetFromOptions(), ImmixCollisionSetOptionsPrefix()
@*/
PetscErrorCode ImmixHCSSolverSetOptionsPrefix(ImmixHCSSolver h, const char prefix[])
{
  PetscFunctionBegin;
  PetscValidHeaderSpecific(h, IMMIX_HCS_CLASSID, 1);
  PetscCall(PetscObjectSetOptionsPrefix((PetscObject)h, prefix && prefix[0] ? prefix : NULL));
  if (h->coll && h->coll_own) PetscCall(ImmixCollisionSetOptionsPrefix(h->coll, ((PetscObject)h)->prefix));
  PetscFunctionReturn(0);
}

/*@C
   ImmixHCSSolverGetOptionsPrefix - the prefix of the solver's options

   Not collective

   Input Parameter:
.  h - the solver

   Output Parameter:
.  prefix - the prefix (borrowed, NULL if none)

.seealso: ImmixHCSSolverSetOptionsPrefix()
@*/
PetscErrorCode ImmixHCSSolverGetOptionsPrefix(ImmixHCSSolver h, const char *prefix[])
{
  PetscFunctionBegin;
  PetscValidHeaderSpecific(h, IMMIX_HCS_CLASSID, 1);
  *prefix = ((PetscObject)h)->prefix;
  PetscFunctionReturn(0);
}

/*@
   ImmixHCSSolverSetCollision - sets the collision model whose HCS the solver computes

   Logically collective

   Input Parameters:
+  h - the solver
-  coll - the model (ImmixCollisionCreate()), used as configured

   Notes:
   The model is referenced (ImmixCollisionReference()), so the caller may destroy its own
   reference at once; setting the model the solver already has is safe.  The solver's
   previous model is released and a solved state is forgotten.  Without a model,
   ImmixHCSSolverGetCollision(), ImmixHCSSolverSetFromOptions() or ImmixHCSSolverSolve()
   creates a maxwell model under the solver's prefix.

   Errors: PETSC_ERR_ARG_NULL for a NULL model.

.seealso: ImmixHCSSolverGetCollision(), ImmixCollisionCreate(), ImmixCollisionSetType()
@*/
PetscErrorCode ImmixHCSSolverSetCollision(ImmixHCSSolver h, ImmixCollision coll)
{
  PetscFunctionBegin;
  PetscValidHeaderSpecific(h, IMMIX_HCS_CLASSID, 1);
  PetscCheck(coll, PETSC_COMM_SELF, PETSC_ERR_ARG_NULL, "ImmixHCSSolverSetCollision: no collision model (NULL)");
  PetscValidHeaderSpecific(coll, IMMIX_COLLISION_CLASSID, 2);
  PetscCall(ImmixCollisionReference(coll)); /* first: setting the model it already has is safe */
  PetscCall(ImmixCollisionDestroy(&h->coll));
  h->coll     = coll;
  h->coll_own = PETSC_FALSE;
  h->solved   = PETSC_FALSE;
  PetscFunctionReturn(0);
}

/* the default model: maxwell, under the solver's prefix */
static PetscErrorCode DefaultCollision(ImmixHCSSolver h)
{
  PetscFunctionBegin;
  if (h->coll) PetscFunctionReturn(0);
  PetscCall(ImmixCollisionCreate(PetscObjectComm((PetscObject)h), &h->coll));
  h->coll_own = PETSC_TRUE;
  PetscCall(ImmixCollisionSetOptionsPrefix(h->coll, ((PetscObject)h)->prefix));
  PetscFunctionReturn(0);
}

/*@
   ImmixHCSSolverGetCollision - the solver's collision model

   Not collective

   Input Parameter:
.  h - the solver

   Output Parameter:
.  coll - the model (borrowed: do not destroy it)

   Notes:
   If the solver has no model yet, a maxwell model is created under the solver's prefix,
   not yet configured from the options (ImmixHCSSolverSetFromOptions() does that).

.seealso: ImmixHCSSolverSetCollision(), ImmixHCSSolverSetFromOptions()
@*/
PetscErrorCode ImmixHCSSolverGetCollision(ImmixHCSSolver h, ImmixCollision *coll)
{
  PetscFunctionBegin;
  PetscCall(DefaultCollision(h));
  *coll = h->coll;
  PetscFunctionReturn(0);
}

/*@
   ImmixHCSSolverSetFromOptions - configures the solver (and a model it created) from the options database

   Collective

   Input Parameter:
.  h - the solver

   Options Database Keys:
+  -hcs_view - view the state (ImmixHCSSolverView()) after each solve
.  -collision <maxwell,maxwell_improved,hard_spheres> - the model (only a model the solver created)
-  -sonine_order <M> - the Sonine order of the model (likewise)

   Notes:
   A model given by ImmixHCSSolverSetCollision() is used as configured and not read from the
   options.  A solved state is forgotten.

.seealso: ImmixHCSSolverSetOptionsPrefix(), ImmixCollisionSetFromOptions()
@*/
PetscErrorCode ImmixHCSSolverSetFromOptions(ImmixHCSSolver h)
{
  PetscFunctionBegin;
  PetscValidHeaderSpecific(h, IMMIX_HCS_CLASSID, 1);
  PetscCall(DefaultCollision(h));
  PetscObjectOptionsBegin((PetscObject)h);
  PetscCall(PetscOptionsBool("-hcs_view", "View the HCS (ImmixHCSSolverView) after each solve", "ImmixHCSSolverView", h->view, &h->view, NULL));
  PetscOptionsEnd();
  if (h->coll_own) PetscCall(ImmixCollisionSetFromOptions(h->coll)); /* a model given by SetCollision is used as configured */
  h->solved = PETSC_FALSE;
  PetscFunctionReturn(0);
}

/*@
   ImmixHCSSolverSolve - the homogeneous cooling state of a mixture under the solver's model (logged as ImmixHCSSolve)

   Collective

   Input Parameters:
+  h - the solver
-  mix - the mixture (copied: it may change after the call)

   Notes:
   The model's HCS operation (ImmixCollisionHCS()): the exact Perron state of the plain IMM
   (M.2-M.3), the fixed point in the temperature ratios of maxwell_improved (MR.5), or hard
   spheres in the Maxwellian or first Sonine approximation (HS.8-HS.9).  The getters then
   return T_i/T, p_i*, zeta*, a2_i and the phases; -hcs_view views the state.

   Errors: PETSC_ERR_ARG_NULL for a NULL mixture; PETSC_ERR_SUP when the model provides no
   HCS (naming the models that do); the model's solver errors (a Newton that does not
   converge) otherwise.  After an error the getters refuse (PETSC_ERR_ORDER).

.seealso: ImmixHCSSolverGetTemperatures(), ImmixHCSSolverGetCoolingRate(), ImmixCollisionHCS()
@*/
PetscErrorCode ImmixHCSSolverSolve(ImmixHCSSolver h, const ImmixMixture *mix)
{
  ImmixCollisionType type;
  PetscBool          has;

  PetscFunctionBegin;
  PetscValidHeaderSpecific(h, IMMIX_HCS_CLASSID, 1);
  PetscCheck(mix, PETSC_COMM_SELF, PETSC_ERR_ARG_NULL, "ImmixHCSSolverSolve: no mixture (NULL)");
  PetscCall(DefaultCollision(h));
  h->solved = PETSC_FALSE;
  PetscCall(ImmixCollisionHas(h->coll, IMMIX_COLLISION_CAP_HCS, &has));
  if (!has) {
    char names[256];
    PetscCall(ImmixCollisionGetType(h->coll, &type));
    PetscCall(ImmixCollisionTypesWith(IMMIX_COLLISION_CAP_HCS, names, sizeof(names)));
    SETERRQ(PETSC_COMM_SELF, PETSC_ERR_SUP, "collision model %s has no homogeneous cooling state (models with one: %s)", type, names);
  }
  PetscCall(ImmixCollisionHCS(h->coll, mix, &h->hcs)); /* logged as ImmixHCSSolve */
  h->mix    = *mix;
  h->solved = PETSC_TRUE;
  if (h->view) PetscCall(ImmixHCSSolverView(h, PETSC_VIEWER_STDOUT_(PetscObjectComm((PetscObject)h))));
  PetscFunctionReturn(0);
}

static PetscErrorCode CheckSolved(ImmixHCSSolver h, const char what[])
{
  PetscFunctionBegin;
  PetscValidHeaderSpecific(h, IMMIX_HCS_CLASSID, 1);
  PetscCheck(h->solved, PETSC_COMM_SELF, PETSC_ERR_ORDER, "HCS %s: no solved state (call ImmixHCSSolverSolve first, and check its error code)", what);
  PetscFunctionReturn(0);
}

/*@
   ImmixHCSSolverGetNumSpecies - the number of species s of the solved mixture

   Not collective

   Input Parameter:
.  h - the solver

   Output Parameter:
.  s - the number of species (the length of the arrays of the other getters)

   Errors: PETSC_ERR_ORDER before the first successful ImmixHCSSolverSolve().

.seealso: ImmixHCSSolverSolve(), ImmixHCSSolverGetTemperatures()
@*/
PetscErrorCode ImmixHCSSolverGetNumSpecies(ImmixHCSSolver h, PetscInt *s)
{
  PetscFunctionBegin;
  PetscCall(CheckSolved(h, "number of species"));
  *s = h->hcs.s;
  PetscFunctionReturn(0);
}

/* the phase of species i from the state alone (any model): x_i = 0 and T_i/T finite or not */
static ImmixHCSPhase Phase(const ImmixHCSSolver h, PetscInt i)
{
  if (h->mix.x[i] > 0) return IMMIX_HCS_PHASE_GAS;
  if (!PetscIsInfReal(h->hcs.T[i])) return IMMIX_HCS_PHASE_DISORDERED;
  return h->hcs.degenerate ? IMMIX_HCS_PHASE_CRITICAL : IMMIX_HCS_PHASE_ORDERED;
}

/*@
   ImmixHCSSolverGetTemperatures - the partial temperatures T_i/T of the solved HCS

   Not collective

   Input Parameter:
.  h - the solver

   Output Parameters:
+  T - T_i/T, length s (units T = 1); +inf for an ordered or critical impurity
-  status - per species IMMIX_COEF_OK, or IMMIX_COEF_DIVERGES where T_i/T = inf (may be NULL)

   Notes:
   The exact Perron state for the Maxwell models (docs/multicomponent.md M.2), the Sonine
   approximation of the model otherwise (HS.8-HS.9).

   Errors: PETSC_ERR_ORDER before the first successful ImmixHCSSolverSolve().

.seealso: ImmixHCSSolverGetPressures(), ImmixHCSSolverGetPhases(), ImmixHCSSolverGetCoolingRate()
@*/
PetscErrorCode ImmixHCSSolverGetTemperatures(ImmixHCSSolver h, PetscReal T[], ImmixCoefStatus status[])
{
  PetscFunctionBegin;
  PetscCall(CheckSolved(h, "partial temperatures"));
  for (PetscInt i = 0; i < h->hcs.s; i++) {
    T[i] = h->hcs.T[i];
    if (status) status[i] = PetscIsInfReal(T[i]) ? IMMIX_COEF_DIVERGES : IMMIX_COEF_OK;
  }
  PetscFunctionReturn(0);
}

/*@
   ImmixHCSSolverGetPressures - the partial pressures p_i* = n_i T_i/p of the solved HCS

   Not collective

   Input Parameter:
.  h - the solver

   Output Parameter:
.  p - p_i*, length s (sum 1); an ordered impurity carries a finite share

   Notes:
   In an ordered phase (seed sect. 3.1) the impurity has x_i = 0 but T_i/T = inf, and its
   pressure share p_i* > 0 is the finite quantity.

   Errors: PETSC_ERR_ORDER before the first successful ImmixHCSSolverSolve().

.seealso: ImmixHCSSolverGetTemperatures(), ImmixHCSSolverGetPhases()
@*/
PetscErrorCode ImmixHCSSolverGetPressures(ImmixHCSSolver h, PetscReal p[])
{
  PetscFunctionBegin;
  PetscCall(CheckSolved(h, "partial pressures"));
  for (PetscInt i = 0; i < h->hcs.s; i++) p[i] = h->hcs.p[i];
  PetscFunctionReturn(0);
}

/*@
   ImmixHCSSolverGetCoolingRate - the cooling rate zeta* of the solved HCS

   Not collective

   Input Parameter:
.  h - the solver

   Output Parameter:
.  zeta - zeta* = zeta/nu = -lambda, in the model's time unit (1/nu for maxwell, 1/nu_HS for
          maxwell_improved and hard_spheres): T ∝ exp(-zeta* tau)

   Errors: PETSC_ERR_ORDER before the first successful ImmixHCSSolverSolve().

.seealso: ImmixHCSSolverGetTemperatures(), ImmixHCSSolverGetFourthEigenvalue()
@*/
PetscErrorCode ImmixHCSSolverGetCoolingRate(ImmixHCSSolver h, PetscReal *zeta)
{
  PetscFunctionBegin;
  PetscCall(CheckSolved(h, "cooling rate"));
  *zeta = -h->hcs.lambda;
  PetscFunctionReturn(0);
}

/*@
   ImmixHCSSolverGetPhases - the phase of each species in the solved HCS

   Not collective

   Input Parameter:
.  h - the solver

   Output Parameter:
.  phase - length s: IMMIX_HCS_PHASE_GAS (x_i > 0), _DISORDERED (impurity with finite T_i/T),
           _ORDERED (impurity with T_i/T = inf) or _CRITICAL (T_i/T = inf at a degenerate
           cooling rate)

   Notes:
   The phase is read from the state alone (x_i, T_i/T and the degeneracy flag), so it means
   the same for every model (seed sect. 3.1; docs/multicomponent.md M.2.2).

   Errors: PETSC_ERR_ORDER before the first successful ImmixHCSSolverSolve().

.seealso: ImmixHCSSolverGetTemperatures(), ImmixHCSPhases
@*/
PetscErrorCode ImmixHCSSolverGetPhases(ImmixHCSSolver h, ImmixHCSPhase phase[])
{
  PetscFunctionBegin;
  PetscCall(CheckSolved(h, "phases"));
  for (PetscInt i = 0; i < h->hcs.s; i++) phase[i] = Phase(h, i);
  PetscFunctionReturn(0);
}

/*@
   ImmixHCSSolverGetCumulants - the fourth cumulants a2_i of the solved HCS

   Not collective

   Input Parameter:
.  h - the solver

   Output Parameters:
+  a2 - a2_i = d <V^4>_i/((d+2) <V^2>_i^2) - 1, length s; +inf where it does not exist
-  status - per species IMMIX_COEF_OK, IMMIX_COEF_DIVERGES where T_i/T = inf, or
            IMMIX_COEF_NOT_EXIST where the steady fourth moments do not exist (xi >= 0);
            may be NULL

   Notes:
   Exact for the Maxwell types (M.3); the Sonine approximation of the model otherwise, 0 at
   Sonine order 0.

   Errors: PETSC_ERR_ORDER before the first successful ImmixHCSSolverSolve().

.seealso: ImmixHCSSolverGetFourthEigenvalue(), ImmixCollisionSetSonineOrder()
@*/
PetscErrorCode ImmixHCSSolverGetCumulants(ImmixHCSSolver h, PetscReal a2[], ImmixCoefStatus status[])
{
  PetscFunctionBegin;
  PetscCall(CheckSolved(h, "fourth cumulants"));
  for (PetscInt i = 0; i < h->hcs.s; i++) {
    a2[i] = h->hcs.a2[i];
    if (status) status[i] = !PetscIsInfReal(a2[i]) ? IMMIX_COEF_OK : (PetscIsInfReal(h->hcs.T[i]) ? IMMIX_COEF_DIVERGES : IMMIX_COEF_NOT_EXIST);
  }
  PetscFunctionReturn(0);
}

/*@
   ImmixHCSSolverGetFourthEigenvalue - the largest real part xi of the eigenvalues of the fourth-degree HCS matrix

   Not collective

   Input Parameter:
.  h - the solver

   Output Parameters:
+  xi - the eigenvalue, in the model's time unit (docs/multicomponent.md M.3)
-  status - IMMIX_COEF_OK (xi < 0: the steady fourth moments exist) or IMMIX_COEF_NOT_EXIST
            (xi >= 0); may be NULL

   Errors: PETSC_ERR_ORDER before the first successful ImmixHCSSolverSolve(); PETSC_ERR_SUP,
   naming the models that have one, when the model provides no fourth-degree matrix
   (IMMIX_COLLISION_CAP_FOURTH).

.seealso: ImmixHCSSolverGetCumulants(), ImmixCollisionHas()
@*/
PetscErrorCode ImmixHCSSolverGetFourthEigenvalue(ImmixHCSSolver h, PetscReal *xi, ImmixCoefStatus *status)
{
  PetscBool has;

  PetscFunctionBegin;
  PetscCall(CheckSolved(h, "fourth-degree eigenvalue"));
  PetscCall(ImmixCollisionHas(h->coll, IMMIX_COLLISION_CAP_FOURTH, &has));
  if (!has) {
    ImmixCollisionType type;
    char               names[256];
    PetscCall(ImmixCollisionGetType(h->coll, &type));
    PetscCall(ImmixCollisionTypesWith(IMMIX_COLLISION_CAP_FOURTH, names, sizeof(names)));
    SETERRQ(PETSC_COMM_SELF, PETSC_ERR_SUP, "collision model %s has no fourth-degree HCS matrix, so no eigenvalue xi (models with one: %s)", type, names);
  }
  *xi = h->hcs.xi;
  if (status) *status = h->hcs.fourth_exists ? IMMIX_COEF_OK : IMMIX_COEF_NOT_EXIST;
  PetscFunctionReturn(0);
}

/*@
   ImmixHCSSolverGetMultiHCS - every field of the solved state

   Not collective

   Input Parameter:
.  h - the solver

   Output Parameter:
.  hcs - a copy of the state (immix/multi.h)

   Errors: PETSC_ERR_ORDER before the first successful ImmixHCSSolverSolve().

.seealso: ImmixHCSSolverGetTemperatures(), ImmixMultiHCSCompute()
@*/
PetscErrorCode ImmixHCSSolverGetMultiHCS(ImmixHCSSolver h, ImmixMultiHCS *hcs)
{
  PetscFunctionBegin;
  PetscCall(CheckSolved(h, "state"));
  *hcs = h->hcs;
  PetscFunctionReturn(0);
}

static PetscErrorCode ViewState(ImmixHCSSolver h, PetscViewer v)
{
  PetscBool has;

  PetscFunctionBegin;
  PetscCall(ImmixCollisionHas(h->coll, IMMIX_COLLISION_CAP_FOURTH, &has));
  PetscCall(PetscViewerASCIIPrintf(v, "cooling rate zeta* = %.15g (in the model's time unit; T ∝ exp(-zeta* tau))%s\n", (double)-h->hcs.lambda, h->hcs.degenerate ? "; degenerate (critical point)" : ""));
  if (has) PetscCall(PetscViewerASCIIPrintf(v, "fourth degree: largest eigenvalue xi = %.15g (same unit): steady fourth moments %s\n", (double)h->hcs.xi, h->hcs.fourth_exists ? "exist" : "do not exist (xi >= 0)"));
  else PetscCall(PetscViewerASCIIPrintf(v, "fourth degree: a2_i of the model's Sonine approximation (no fourth-degree matrix)\n"));
  PetscCall(PetscViewerASCIIPrintf(v, "species  x_i  T_i/T  p_i* = n_i T_i/p  a2_i  phase\n"));
  for (PetscInt i = 0; i < h->hcs.s; i++) PetscCall(PetscViewerASCIIPrintf(v, "  %" PetscInt_FMT "  %.15g  %.15g  %.15g  %.15g  %s\n", i + 1, (double)h->mix.x[i], (double)h->hcs.T[i], (double)h->hcs.p[i], (double)h->hcs.a2[i], ImmixHCSPhases[Phase(h, i)]));
  PetscFunctionReturn(0);
}

/*@
   ImmixHCSSolverView - prints the solver: its model, and once solved the mixture and the state with units

   Collective

   Input Parameters:
+  h - the solver
-  v - an ASCII viewer (NULL: PETSC_VIEWER_STDOUT_ of the solver's communicator)

   Notes:
   Prints zeta*, xi (or a note where the model has no fourth-degree matrix) and per species
   x_i, T_i/T, p_i*, a2_i and the phase; other viewer types print nothing.  -hcs_view calls
   it after each solve.

.seealso: ImmixHCSSolverSetFromOptions(), ImmixCollisionView(), ImmixMixtureView()
@*/
PetscErrorCode ImmixHCSSolverView(ImmixHCSSolver h, PetscViewer v)
{
  PetscBool ascii;

  PetscFunctionBegin;
  PetscValidHeaderSpecific(h, IMMIX_HCS_CLASSID, 1);
  if (!v) v = PETSC_VIEWER_STDOUT_(PetscObjectComm((PetscObject)h));
  PetscCall(PetscObjectTypeCompare((PetscObject)v, PETSCVIEWERASCII, &ascii));
  if (!ascii) PetscFunctionReturn(0);
  PetscCall(PetscViewerASCIIPrintf(v, "ImmixHCSSolver: homogeneous cooling state, units n = T = m_s = 1 and the collision model's time unit%s\n", h->solved ? "" : "; not solved"));
  PetscCall(PetscViewerASCIIPushTab(v));
  if (h->coll) PetscCall(ImmixCollisionView(h->coll, v));
  else PetscCall(PetscViewerASCIIPrintf(v, "collision model: not set yet (default maxwell)\n"));
  if (h->solved) {
    PetscCall(ImmixMixtureView(&h->mix, v));
    PetscCall(ViewState(h, v));
  }
  PetscCall(PetscViewerASCIIPopTab(v));
  PetscFunctionReturn(0);
}

/*@
   ImmixHCSSolverDestroy - drops one reference; the last frees the solver and its reference to the model

   Collective

   Input Parameter:
.  ph - the solver; set to NULL (NULL is a no-op)

.seealso: ImmixHCSSolverCreate()
@*/
PetscErrorCode ImmixHCSSolverDestroy(ImmixHCSSolver *ph)
{
  PetscFunctionBegin;
  ImmixObjectDereference(ph, IMMIX_HCS_CLASSID);
  PetscCall(ImmixCollisionDestroy(&(*ph)->coll));
  PetscCall(PetscHeaderDestroy(ph));
  PetscFunctionReturn(0);
}
