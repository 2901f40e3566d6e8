/*
   The collision-model registry (include/immix/collision.h, docs/collision_models.md): a
   PetscFunctionList of create functions, the object's life cycle and options, and the
   dispatchers that hand each request to the type's operations table (collisionimpl.h).
*/
#include "collisionimpl.h"
#include <string.h>

static PetscFunctionList ImmixCollisionList       = NULL;
static PetscBool         ImmixCollisionRegistered = PETSC_FALSE;
/* what each registered type provides, recorded when a type is first set (registry state, as
   the list itself): ImmixCollisionTypesWith then needs no object per type */
#define IMMIX_COLLISION_MAXTYPES 32
static struct {
  char     name[64];
  unsigned caps;
} ImmixCollisionCaps[IMMIX_COLLISION_MAXTYPES];
static int ImmixCollisionNCaps = 0;

static void RecordCaps(const char name[], unsigned caps)
{
  for (int k = 0; k < ImmixCollisionNCaps; k++)
    if (!strcmp(ImmixCollisionCaps[k].name, name)) return;
  if (ImmixCollisionNCaps == IMMIX_COLLISION_MAXTYPES || strlen(name) >= sizeof(ImmixCollisionCaps[0].name)) return; /* not cached: TypesWith creates one */
  strcpy(ImmixCollisionCaps[ImmixCollisionNCaps].name, name);
  ImmixCollisionCaps[ImmixCollisionNCaps++].caps = caps;
}

static PetscBool KnownCaps(const char name[], unsigned *caps)
{
  for (int k = 0; k < ImmixCollisionNCaps; k++)
    if (!strcmp(ImmixCollisionCaps[k].name, name)) {
      *caps = ImmixCollisionCaps[k].caps;
      return PETSC_TRUE;
    }
  return PETSC_FALSE;
}

static PetscErrorCode ImmixCollisionFinalizePackage(void)
{
  PetscFunctionBegin;
  PetscCall(PetscFunctionListDestroy(&ImmixCollisionList));
  ImmixCollisionRegistered = PETSC_FALSE;
  ImmixCollisionNCaps      = 0;
  PetscFunctionReturn(0);
}

/*@C
   ImmixCollisionRegister - adds a collision model type to the registry, in the manner of KSPRegister()

   Not collective

   Input Parameters:
+  name - the type's name (as given to ImmixCollisionSetType() or -collision)
-  create - its create function, which fills the operations table and the capabilities
            (src/collision/collisionimpl.h)

   Notes:
   Registers the built-in types first (ImmixCollisionRegisterAll()); the list is freed at
   PetscFinalize().

.seealso: ImmixCollisionRegisterAll(), ImmixCollisionSetType(), ImmixCollisionTypesWith()
@*/
PetscErrorCode ImmixCollisionRegister(const char name[], PetscErrorCode (*create)(ImmixCollision))
{
  PetscFunctionBegin;
  PetscCall(ImmixCollisionRegisterAll()); /* the list is freed at PetscFinalize from the first registration on */
  PetscCall(PetscFunctionListAdd(&ImmixCollisionList, name, create));
  PetscFunctionReturn(0);
}

/*@
   ImmixCollisionRegisterAll - registers the built-in collision models maxwell, maxwell_improved and hard_spheres

   Not collective

   Notes:
   Called by ImmixCollisionCreate() and ImmixCollisionRegister(); a second call is a no-op.
   Registers a finalizer that frees the list at PetscFinalize().

.seealso: ImmixCollisionRegister(), docs/collision_models.md
@*/
PetscErrorCode ImmixCollisionRegisterAll(void)
{
  PetscFunctionBegin;
  if (ImmixCollisionRegistered) PetscFunctionReturn(0);
  ImmixCollisionRegistered = PETSC_TRUE;
  PetscCall(PetscRegisterFinalize(ImmixCollisionFinalizePackage));
  PetscCall(PetscFunctionListAdd(&ImmixCollisionList, IMMIX_COLLISION_MAXWELL, ImmixCollisionCreate_Maxwell));
  PetscCall(PetscFunctionListAdd(&ImmixCollisionList, IMMIX_COLLISION_MAXWELL_IMPROVED, ImmixCollisionCreate_MaxwellImproved));
  PetscCall(PetscFunctionListAdd(&ImmixCollisionList, IMMIX_COLLISION_HARD_SPHERES, ImmixCollisionCreate_HardSpheres));
  PetscFunctionReturn(0);
}

/* the registered names, "a, b, c" (for error messages) */
static PetscErrorCode TypeNames(char names[], size_t len)
{
  PetscFunctionBegin;
  PetscCall(ImmixFunctionListNames(ImmixCollisionList, NULL, names, len));
  PetscFunctionReturn(0);
}

/* back to the untyped object: the type's destroy, empty operations, no data */
static PetscErrorCode ResetType(ImmixCollision coll)
{
  PetscFunctionBegin;
  if (coll->ops->destroy) PetscCall((*coll->ops->destroy)(coll));
  PetscCall(PetscMemzero(coll->ops, sizeof(coll->ops)));
  coll->data        = NULL;
  coll->caps        = 0;
  coll->dsmc_kernel = IMMIX_DSMC_KERNEL_MAXWELL;
  PetscCall(PetscFree(((PetscObject)coll)->type_name));
  PetscFunctionReturn(0);
}

/*@C
   ImmixCollisionCreate - a collision model (a PETSc object of class IMMIX_COLLISION_CLASSID), of type maxwell until ImmixCollisionSetType() or -collision changes it

   Collective

   Input Parameter:
.  comm - its communicator (PETSC_COMM_SELF for one mixture per rank)

   Output Parameter:
.  out - the model, Sonine order 1; destroy it with ImmixCollisionDestroy()

   Notes:
   Registers the package and the built-in types on first use.

.seealso: ImmixCollisionSetType(), ImmixCollisionSetFromOptions(), ImmixCollisionRegister()
@*/
PetscErrorCode ImmixCollisionCreate(MPI_Comm comm, ImmixCollision *out)
{
  ImmixCollision coll;

  PetscFunctionBegin;
  PetscValidPointer(out, 2);
  *out = NULL;
  PetscCall(ImmixInitializePackage());
  PetscCall(ImmixCollisionRegisterAll());
  PetscCall(PetscHeaderCreate(coll, IMMIX_COLLISION_CLASSID, "ImmixCollision", "Collision model (docs/collision_models.md)", "ImmixCollision", comm, ImmixCollisionDestroy, ImmixCollisionView));
  coll->sonine_order = 1;
  *out               = coll;
  PetscCall(ImmixCollisionSetType(coll, IMMIX_COLLISION_MAXWELL));
  PetscFunctionReturn(0);
}

/*@C
   ImmixCollisionSetType - sets the model's type by its registered name

   Logically collective

   Input Parameters:
+  coll - the model
-  type - maxwell, maxwell_improved, hard_spheres, or one added by ImmixCollisionRegister()

   Notes:
   Setting the current type is a no-op; otherwise the previous type's data is destroyed and
   the new type's create function fills the operations table and the capabilities.

   Errors: PETSC_ERR_USER_INPUT for a name not registered, naming the registered ones.

.seealso: ImmixCollisionGetType(), ImmixCollisionRegister(), ImmixCollisionSetFromOptions() (-collision)
@*/
PetscErrorCode ImmixCollisionSetType(ImmixCollision coll, ImmixCollisionType type)
{
  PetscErrorCode (*create)(ImmixCollision) = NULL;
  PetscBool same;

  PetscFunctionBegin;
  PetscValidHeaderSpecific(coll, IMMIX_COLLISION_CLASSID, 1);
  PetscCall(PetscObjectTypeCompare((PetscObject)coll, type, &same));
  if (same) PetscFunctionReturn(0);
  PetscCall(PetscFunctionListFind(ImmixCollisionList, type, &create));
  if (!create) {
    char names[256];
    PetscCall(TypeNames(names, sizeof(names)));
    SETERRQ(PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "-collision %s: unknown collision model; registered: %s", type, names);
  }
  PetscCall(ResetType(coll));
  PetscCall(PetscObjectChangeTypeName((PetscObject)coll, type));
  PetscCall((*create)(coll));
  RecordCaps(type, coll->caps);
  PetscFunctionReturn(0);
}

/*@C
   ImmixCollisionGetType - the model's type name

   Not collective

   Input Parameter:
.  coll - the model

   Output Parameter:
.  type - the name (borrowed), e.g. IMMIX_COLLISION_MAXWELL

.seealso: ImmixCollisionSetType()
@*/
PetscErrorCode ImmixCollisionGetType(ImmixCollision coll, ImmixCollisionType *type)
{
  PetscFunctionBegin;
  PetscValidHeaderSpecific(coll, IMMIX_COLLISION_CLASSID, 1);
  *type = ((PetscObject)coll)->type_name;
  PetscFunctionReturn(0);
}

/*@C
   ImmixCollisionSetOptionsPrefix - the prefix of the model's options (-PREFIXcollision, -PREFIXsonine_order, ...)

   Logically collective

   Input Parameters:
+  coll - the model
-  prefix - the prefix (no leading hyphen), or NULL

.seealso: ImmixCollisionSetFromOptions(), ImmixHCSSolverSetOptionsPrefix()
@*/
PetscErrorCode ImmixCollisionSetOptionsPrefix(ImmixCollision coll, const char prefix[])
{
  PetscFunctionBegin;
  PetscValidHeaderSpecific(coll, IMMIX_COLLISION_CLASSID, 1);
  PetscCall(PetscObjectSetOptionsPrefix((PetscObject)coll, prefix));
  PetscFunctionReturn(0);
}

/*@
   ImmixCollisionSetSonineOrder - the Sonine order M of the hard-sphere approximations

   Not collective

   Input Parameters:
+  coll - the model
-  M - 0 (Maxwellian: HCS only), 1 (the first Sonine approximation of the literature), up
       to IMMIX_SONINE_MAX

   Notes:
   Stored for every type; the hard-sphere type uses it (HCS in the Maxwellian or first
   Sonine approximation, Navier-Stokes coefficients at order M).

   Errors: PETSC_ERR_USER_INPUT for M outside 0..IMMIX_SONINE_MAX.

.seealso: ImmixCollisionGetSonineOrder(), ImmixCollisionSetFromOptions() (-sonine_order)
@*/
PetscErrorCode ImmixCollisionSetSonineOrder(ImmixCollision coll, PetscInt M)
{
  PetscFunctionBegin;
  PetscCheck(M >= 0 && M <= IMMIX_SONINE_MAX, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "-sonine_order %" PetscInt_FMT ": allowed 0 (Maxwellian) to %d", M, IMMIX_SONINE_MAX);
  coll->sonine_order = M;
  PetscFunctionReturn(0);
}

/*@
   ImmixCollisionGetSonineOrder - the model's Sonine order M

   Not collective

   Input Parameter:
.  coll - the model

   Output Parameter:
.  M - the order (default 1)

.seealso: ImmixCollisionSetSonineOrder()
@*/
PetscErrorCode ImmixCollisionGetSonineOrder(ImmixCollision coll, PetscInt *M)
{
  PetscFunctionBegin;
  *M = coll->sonine_order;
  PetscFunctionReturn(0);
}

/*@
   ImmixCollisionSetFromOptions - configures the model from the options database, under its options prefix

   Collective

   Input Parameter:
.  coll - the model

   Options Database Keys:
+  -collision <maxwell,maxwell_improved,hard_spheres> - the type
.  -sonine_order <M> - the Sonine order of the hard-sphere approximations (0..IMMIX_SONINE_MAX)
.  -collision_view - view the model (ImmixCollisionView())
-  the type's own options

   Errors: PETSC_ERR_USER_INPUT for an unknown type or an order outside 0..IMMIX_SONINE_MAX,
   raised after the options block (nothing of it is left allocated on the error path).

.seealso: ImmixCollisionSetOptionsPrefix(), ImmixCollisionView(), ImmixCollisionSetType()
@*/
PetscErrorCode ImmixCollisionSetFromOptions(ImmixCollision coll)
{
  char      type[64];
  PetscBool settype, setM;
  PetscInt  M = coll->sonine_order;
  PetscErrorCode (*create)(ImmixCollision) = NULL;

  PetscFunctionBegin;
  PetscValidHeaderSpecific(coll, IMMIX_COLLISION_CLASSID, 1);
  PetscCall(ImmixCollisionRegisterAll());
  PetscObjectOptionsBegin((PetscObject)coll);
  PetscCall(PetscOptionsFList("-collision", "Collision model: maxwell (plain IMM, exact), maxwell_improved (IMM with the hard-sphere cooling rates, GA05), hard_spheres", "ImmixCollisionSetType", ImmixCollisionList, ((PetscObject)coll)->type_name, type, sizeof(type), &settype));
  if (settype) PetscCall(PetscFunctionListFind(ImmixCollisionList, type, &create));
  if (create) PetscCall(ImmixCollisionSetType(coll, type));
  PetscCall(PetscOptionsInt("-sonine_order", "Sonine order M of the hard-sphere approximations: 0 = Maxwellian, 1 = first Sonine; allowed 0..8", "ImmixCollisionSetSonineOrder", M, &M, &setM));
  if (coll->ops->setfromoptions) PetscCall((*coll->ops->setfromoptions)(coll, PetscOptionsObject));
  PetscOptionsEnd();
  if (settype && !create) PetscCall(ImmixCollisionSetType(coll, type)); /* the one-line error naming the registered types */
  if (setM) PetscCall(ImmixCollisionSetSonineOrder(coll, M));
  PetscCall(PetscObjectViewFromOptions((PetscObject)coll, NULL, "-collision_view"));
  PetscFunctionReturn(0);
}

/*@
   ImmixCollisionView - prints the model's type, Sonine order and capabilities, then the type's own view

   Collective

   Input Parameters:
+  coll - the model
-  v - an ASCII viewer (NULL: PETSC_VIEWER_STDOUT_SELF)

.seealso: ImmixCollisionSetFromOptions() (-collision_view), ImmixCollisionHas()
@*/
PetscErrorCode ImmixCollisionView(ImmixCollision coll, PetscViewer v)
{
  const char *capname[6] = {"HCS", "transport", "moments", "spectrum", "DSMC", "fourth-degree HCS"};

  PetscFunctionBegin;
  if (!v) v = PETSC_VIEWER_STDOUT_SELF;
  PetscCall(PetscViewerASCIIPrintf(v, "ImmixCollision: type %s, Sonine order %" PetscInt_FMT ", provides", ((PetscObject)coll)->type_name, coll->sonine_order));
  PetscCall(PetscViewerASCIIUseTabs(v, PETSC_FALSE)); /* the rest of the line: no indentation */
  for (int k = 0; k < 6; k++)
    if (coll->caps & (1u << k)) PetscCall(PetscViewerASCIIPrintf(v, " %s", capname[k]));
  PetscCall(PetscViewerASCIIPrintf(v, "\n"));
  PetscCall(PetscViewerASCIIUseTabs(v, PETSC_TRUE));
  if (coll->ops->view) {
    PetscCall(PetscViewerASCIIPushTab(v));
    PetscCall((*coll->ops->view)(coll, v));
    PetscCall(PetscViewerASCIIPopTab(v));
  }
  PetscFunctionReturn(0);
}

/*@
   ImmixCollisionReference - adds a reference to the model (an object that keeps a model references it)

   Not collective

   Input Parameter:
.  coll - the model

   Notes:
   ImmixCollisionDestroy() frees the model with the last reference.

   Errors: PETSC_ERR_ARG_NULL for a NULL model.

.seealso: ImmixCollisionDestroy(), ImmixHCSSolverSetCollision()
@*/
PetscErrorCode ImmixCollisionReference(ImmixCollision coll)
{
  PetscFunctionBegin;
  PetscCheck(coll, PETSC_COMM_SELF, PETSC_ERR_ARG_NULL, "ImmixCollisionReference: no collision model (NULL)");
  PetscValidHeaderSpecific(coll, IMMIX_COLLISION_CLASSID, 1);
  PetscCall(PetscObjectReference((PetscObject)coll));
  PetscFunctionReturn(0);
}

/*@
   ImmixCollisionDestroy - drops one reference; the last one frees the type's data and the objects composed with the model (its transport solver)

   Collective

   Input Parameter:
.  pcoll - the model; set to NULL (NULL is a no-op)

.seealso: ImmixCollisionCreate(), ImmixCollisionReference()
@*/
PetscErrorCode ImmixCollisionDestroy(ImmixCollision *pcoll)
{
  PetscFunctionBegin;
  ImmixObjectDereference(pcoll, IMMIX_COLLISION_CLASSID);
  PetscCall(ResetType(*pcoll));
  PetscCall(PetscHeaderDestroy(pcoll));
  PetscFunctionReturn(0);
}

/*@
   ImmixCollisionHas - whether the model provides a capability

   Not collective

   Input Parameters:
+  coll - the model
-  cap - an ImmixCollisionCap (IMMIX_COLLISION_CAP_HCS, _TRANSPORT, _MOMENTS, _SPECTRUM,
         _DSMC, _FOURTH), or several or-ed together

   Output Parameter:
.  has - PETSC_TRUE when the model provides all of them

   Notes:
   The upper layers ask this, never which model they run.

.seealso: ImmixCollisionTypesWith(), ImmixCollisionView()
@*/
PetscErrorCode ImmixCollisionHas(ImmixCollision coll, ImmixCollisionCap cap, PetscBool *has)
{
  PetscFunctionBegin;
  *has = (coll->caps & (unsigned)cap) == (unsigned)cap ? PETSC_TRUE : PETSC_FALSE;
  PetscFunctionReturn(0);
}

/*@
   ImmixCollisionGetDSMCKernel - the DSMC collision rule and rate of the model

   Not collective

   Input Parameter:
.  coll - the model

   Output Parameter:
.  kernel - IMMIX_DSMC_KERNEL_MAXWELL (velocity-independent pair selection) or
            IMMIX_DSMC_KERNEL_HARD_SPHERES (|g.sigma|-weighted through a majorant)

   Errors: PETSC_ERR_SUP, naming the models that have one, when the model has no DSMC kernel
   (IMMIX_COLLISION_CAP_DSMC).

.seealso: ImmixCollisionHas(), ImmixDSMCMultiRun()
@*/
PetscErrorCode ImmixCollisionGetDSMCKernel(ImmixCollision coll, ImmixDSMCKernel *kernel)
{
  char names[256];

  PetscFunctionBegin;
  if (!(coll->caps & IMMIX_COLLISION_CAP_DSMC)) {
    PetscCall(ImmixCollisionTypesWith(IMMIX_COLLISION_CAP_DSMC, names, sizeof(names)));
    SETERRQ(PETSC_COMM_SELF, PETSC_ERR_SUP, "collision model %s has no DSMC kernel (models with one: %s)", ((PetscObject)coll)->type_name, names);
  }
  *kernel = coll->dsmc_kernel;
  PetscFunctionReturn(0);
}

/*@C
   ImmixCollisionTypesWith - the registered types that provide a capability, as "a, b" (for error messages)

   Not collective

   Input Parameters:
+  cap - the capability (or several or-ed together)
-  len - the size of names

   Output Parameter:
.  names - the names, comma separated ("" if none); truncated to len

   Notes:
   The capabilities of a type are recorded when it is first set; a type never set yet is
   created once to learn them.

.seealso: ImmixCollisionHas(), ImmixCollisionRegister()
@*/
PetscErrorCode ImmixCollisionTypesWith(ImmixCollisionCap cap, char names[], size_t len)
{
  const char **list = NULL;
  int          n    = 0;

  PetscFunctionBegin;
  PetscCall(ImmixCollisionRegisterAll());
  names[0] = 0;
  PetscCall(PetscFunctionListGet(ImmixCollisionList, &list, &n));
  for (int k = 0; k < n; k++) {
    unsigned caps;
    if (!list[k] || !list[k][0]) continue;
    if (!KnownCaps(list[k], &caps)) { /* a type never set yet: one object, once */
      ImmixCollision c;
      PetscCall(ImmixCollisionCreate(PETSC_COMM_SELF, &c));
      PetscCall(ImmixCollisionSetType(c, list[k]));
      caps = c->caps;
      PetscCall(ImmixCollisionDestroy(&c));
    }
    if ((caps & (unsigned)cap) != (unsigned)cap) continue;
    if (names[0]) PetscCall(PetscStrlcat(names, ", ", len));
    PetscCall(PetscStrlcat(names, list[k], len));
  }
  PetscCall(PetscFree(list));
  PetscFunctionReturn(0);
}

#define IMMIX_COLLISION_PROVIDES(coll, op, what) \
  PetscCheck((coll)->ops->op, PETSC_COMM_SELF, PETSC_ERR_SUP, "collision model %s does not provide %s (-collision)", ((PetscObject)(coll))->type_name, what)

/*@C
   ImmixCollisionCheckPackingFraction - refuses a dense mixture (mix->phi > 0) for a model
   without an Enskog form (the Maxwell models: their rates have no pair correlation)

   Errors: PETSC_ERR_USER_INPUT, one line naming -packing_fraction and the models that take it
@*/
PetscErrorCode ImmixCollisionCheckPackingFraction(ImmixCollision coll, const ImmixMixture *mix)
{
  PetscBool dense;

  PetscFunctionBegin;
  if (!(mix->phi > 0)) PetscFunctionReturn(0);
  PetscCall(ImmixCollisionHasDenseForm(coll, &dense));
  PetscCheck(dense, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "-packing_fraction %g applies to -collision %s only, not -collision %s", (double)mix->phi, IMMIX_COLLISION_HARD_SPHERES, ((PetscObject)coll)->type_name);
  PetscFunctionReturn(0);
}

/*@
   ImmixCollisionHasDenseForm - whether the model's pair rates carry the pair correlation
   chi_ij (hard spheres: every rate goes through ImmixMixtureContactFactor(); the Maxwell
   models' rates have none)

   Not collective

   Input Parameter:
.  coll - the model

   Output Parameter:
.  dense - PETSC_TRUE for -collision hard_spheres

.seealso: ImmixCollisionCheckPackingFraction()
@*/
PetscErrorCode ImmixCollisionHasDenseForm(ImmixCollision coll, PetscBool *dense)
{
  PetscFunctionBegin;
  PetscValidHeaderSpecific(coll, IMMIX_COLLISION_CLASSID, 1);
  PetscCall(PetscObjectTypeCompare((PetscObject)coll, IMMIX_COLLISION_HARD_SPHERES, dense));
  PetscFunctionReturn(0);
}

/*@
   ImmixCollisionFrequencies - the model's pair frequencies omega_ij at given partial temperatures

   Not collective

   Input Parameters:
+  coll - the model
.  mix - the mixture
-  T - T_i/T, length s

   Output Parameter:
.  omega - omega_ij (row i, column j), in the model's time unit

   Notes:
   The IMM-like rate (int dv psi J_ij = omega_ij n_i <<...>>) for the Maxwell types; for
   hard spheres the Maxwellian-approximation factor of immix/collision.h (HS.1).

   Errors: PETSC_ERR_SUP when the model provides no pair frequencies.

.seealso: ImmixHardSpheresPairFrequencies(), ImmixCollisionGetRates()
@*/
PetscErrorCode ImmixCollisionFrequencies(ImmixCollision coll, const ImmixMixture *mix, const PetscReal T[], PetscReal omega[][IMMIX_MAXS])
{
  PetscFunctionBegin;
  PetscCall(ImmixCollisionCheckPackingFraction(coll, mix));
  IMMIX_COLLISION_PROVIDES(coll, frequencies, "pair frequencies");
  PetscCall((*coll->ops->frequencies)(coll, mix, T, omega));
  PetscFunctionReturn(0);
}

/*@C
   ImmixCollisionGetRates - what an inelastic Maxwell model supplies to the layers that solve it: its pair rates

   Not collective

   Input Parameter:
.  coll - the model

   Output Parameters:
+  fn - the rate function w_ij(T) (NULL: the plain IMM, w_ij = 1)
.  ctx - fn's context
.  tol - the tolerance of the HCS fixed point in the temperature ratios (MR.5)
-  imm - PETSC_TRUE for a model defined by its pair rates omega_ij = x_j w_ij(T)

   Notes:
   A model that is not an inelastic Maxwell model (imm FALSE) solves its own HCS and NS
   systems (ImmixCollisionModelHCS(), ImmixCollisionModelTransport()).

.seealso: ImmixCollisionHCS(), ImmixCollisionTransport(), ImmixCollisionModelHCS()
@*/
PetscErrorCode ImmixCollisionGetRates(ImmixCollision coll, ImmixMultiRatesFn *fn, void **ctx, PetscReal *tol, PetscBool *imm)
{
  PetscFunctionBegin;
  PetscValidHeaderSpecific(coll, IMMIX_COLLISION_CLASSID, 1);
  *fn  = NULL;
  *ctx = NULL;
  *tol = 0;
  *imm = coll->ops->rates ? PETSC_TRUE : PETSC_FALSE;
  if (coll->ops->rates) PetscCall((*coll->ops->rates)(coll, fn, ctx, tol));
  PetscFunctionReturn(0);
}

/*@
   ImmixCollisionModelHCS - the model's own HCS solution, for a model that is not an inelastic Maxwell model

   Not collective

   Input Parameters:
+  coll - the model
-  mix - the mixture

   Output Parameters:
+  hcs - the state (filled only when done)
-  done - PETSC_FALSE when the model has no HCS operation of its own (nothing is computed)

   Notes:
   Hard spheres solve their HCS in the Maxwellian or first Sonine approximation (HS.8-HS.9).
   Callers use ImmixCollisionHCS(), which chooses between the pair rates and this.

.seealso: ImmixCollisionHCS(), ImmixCollisionGetRates(), ImmixCollisionModelTransport()
@*/
PetscErrorCode ImmixCollisionModelHCS(ImmixCollision coll, const ImmixMixture *mix, ImmixMultiHCS *hcs, PetscBool *done)
{
  PetscFunctionBegin;
  PetscValidHeaderSpecific(coll, IMMIX_COLLISION_CLASSID, 1);
  *done = coll->ops->hcs ? PETSC_TRUE : PETSC_FALSE;
  if (coll->ops->hcs) PetscCall((*coll->ops->hcs)(coll, mix, hcs));
  PetscFunctionReturn(0);
}

/*@
   ImmixCollisionModelTransport - the model's own Navier-Stokes solution, for a model that is not an inelastic Maxwell model

   Not collective

   Input Parameters:
+  coll - the model
-  mix - the mixture

   Output Parameters:
+  coef - the coefficients (filled only when done)
-  done - PETSC_FALSE when the model has no transport operation of its own

   Notes:
   Hard spheres solve their Sonine systems of order M.  Callers use ImmixCollisionTransport().

.seealso: ImmixCollisionTransport(), ImmixCollisionModelHCS()
@*/
PetscErrorCode ImmixCollisionModelTransport(ImmixCollision coll, const ImmixMixture *mix, ImmixMultiCoefficients *coef, PetscBool *done)
{
  PetscFunctionBegin;
  PetscValidHeaderSpecific(coll, IMMIX_COLLISION_CLASSID, 1);
  *done = coll->ops->transport ? PETSC_TRUE : PETSC_FALSE;
  if (coll->ops->transport) PetscCall((*coll->ops->transport)(coll, mix, coef));
  PetscFunctionReturn(0);
}

/* the one-line error of a model that provides neither an IMM form nor its own solution */
/*@C
   ImmixCollisionNotProvided - raises the error "collision model X does not provide WHAT (-collision)"

   Not collective

   Input Parameters:
+  coll - the model
-  what - what it lacks, e.g. "the homogeneous cooling state"

   Notes:
   Always returns PETSC_ERR_SUP; for a model with neither an IMM form nor its own solution.

.seealso: ImmixCollisionHas(), ImmixCollisionHCS()
@*/
PetscErrorCode ImmixCollisionNotProvided(ImmixCollision coll, const char what[])
{
  PetscFunctionBegin;
  SETERRQ(PETSC_COMM_SELF, PETSC_ERR_SUP, "collision model %s does not provide %s (-collision)", ((PetscObject)coll)->type_name, what);
}
