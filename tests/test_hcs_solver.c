/*
   ImmixHCSSolver (include/immix/hcs_solver.h, src/hcs/solver.c):
   - the object against the functions it wraps, s = 1..4, every model: maxwell =
     ImmixMultiHCSCompute, maxwell_improved = ImmixMultiHCSSolveRates with the hard-sphere
     pair rates, hard_spheres = ImmixHardSpheresHCS (Sonine order 0 and 1): T_i/T, p_i*,
     zeta*, a2_i, xi to 1e-14 relative; binary maxwell also against the binary closed
     solver ImmixHCSCompute (an independent implementation, 1e-12)
   - statuses: ordered and disordered impurities (phase, T_i/T and a2_i statuses), steady
     fourth moments absent (xi >= 0), no xi for hard spheres (PETSC_ERR_SUP)
   - options: two objects with prefixes a_ and b_ read their own -collision/-sonine_order;
     -help lists the object's options under its prefix
   - View prints the model, the mixture and the state (before a solve: "not solved")
   - memory: Destroy of an un-solved object, a referenced model outliving its creator's
     Destroy, and the error paths (unknown model, d = 1 hard spheres, getters before
     Solve) leave no PETSc-allocated byte (-malloc_debug counts)
*/
#include <immix/hcs_solver.h>
#include <immix/hcs.h>
#include <immix/hard_spheres.h>
#include <immix/context.h>
#include "multi_common.h"
#include <string.h>
#include <unistd.h>

static PetscErrorCode Quiet(PetscErrorCode (*fn)(void *), void *arg, PetscErrorCode *err)
{
  PetscFunctionBegin;
  PetscCall(PetscPushErrorHandler(PetscReturnErrorHandler, NULL));
  *err = fn(arg);
  PetscCall(PetscPopErrorHandler());
  PetscFunctionReturn(0);
}

static PetscErrorCode Rates(void *ctx, const ImmixMixture *mix, const PetscReal T[], ImmixMultiRates *r)
{
  PetscFunctionBegin;
  PetscCall(ImmixHardSpheresPairRates(mix, T, r));
  PetscFunctionReturn(0);
}

/* a random mixture of s species in d dimensions with random diameters */
static ImmixMixture RandomWithDiameters(PetscInt s, PetscInt d)
{
  ImmixMixture mix;
  PetscReal    sigma[IMMIX_MAXS];
  if (s == 1) {
    PetscReal m = 1, x = 1, a = Uniform(0.3, 1);
    mix = Species(d, 1, &m, &x, &a);
  } else mix = RandomMixture(s, d);
  for (PetscInt i = 0; i < s; i++) sigma[i] = exp(Uniform(log(0.5), log(2.0)));
  PetscCallAbort(PETSC_COMM_SELF, ImmixMixtureSetDiameters(&mix, sigma));
  return mix;
}

/* the solver with a model of this type and order */
static PetscErrorCode SolverOf(const char type[], PetscInt order, ImmixHCSSolver *hs)
{
  ImmixCollision coll;

  PetscFunctionBegin;
  PetscCall(ImmixCollisionCreate(PETSC_COMM_SELF, &coll));
  PetscCall(ImmixCollisionSetType(coll, type));
  PetscCall(ImmixCollisionSetSonineOrder(coll, order));
  PetscCall(ImmixHCSSolverCreate(PETSC_COMM_SELF, hs));
  PetscCall(ImmixHCSSolverSetCollision(*hs, coll));
  PetscCall(ImmixCollisionDestroy(&coll)); /* the solver keeps its reference */
  PetscFunctionReturn(0);
}

/* the direct function the model's operation is */
static PetscErrorCode Direct(const char type[], PetscInt order, const ImmixMixture *mix, ImmixMultiHCS *h)
{
  PetscBool is;

  PetscFunctionBegin;
  PetscCall(PetscStrcmp(type, IMMIX_COLLISION_MAXWELL, &is));
  if (is) PetscCall(ImmixMultiHCSCompute(mix, h));
  PetscCall(PetscStrcmp(type, IMMIX_COLLISION_MAXWELL_IMPROVED, &is));
  if (is) {
    ImmixMultiRates r;
    PetscCall(ImmixMultiHCSSolveRates(mix, Rates, NULL, 1e-13, &r, h)); /* the type's default tolerance */
  }
  PetscCall(PetscStrcmp(type, IMMIX_COLLISION_HARD_SPHERES, &is));
  if (is) PetscCall(ImmixHardSpheresHCS(mix, order, h));
  PetscFunctionReturn(0);
}

/* compare the object's getters with the direct state */
static PetscErrorCode Compare(ImmixHCSSolver hs, const ImmixMultiHCS *h, PetscBool fourth, Acc *acc)
{
  PetscReal       T[IMMIX_MAXS], p[IMMIX_MAXS], a2[IMMIX_MAXS], zeta, xi;
  ImmixCoefStatus st[IMMIX_MAXS], sx;
  PetscInt        s;

  PetscFunctionBegin;
  PetscCall(ImmixHCSSolverGetNumSpecies(hs, &s));
  PetscCall(ImmixHCSSolverGetTemperatures(hs, T, st));
  PetscCall(ImmixHCSSolverGetPressures(hs, p));
  PetscCall(ImmixHCSSolverGetCumulants(hs, a2, NULL));
  PetscCall(ImmixHCSSolverGetCoolingRate(hs, &zeta));
  AccAdd(acc, s, h->s, 0, 0);
  AccAdd(acc, zeta, -h->lambda, 1e-14, 1e-300);
  for (PetscInt i = 0; i < s; i++) {
    AccAdd(acc, T[i], h->T[i], 1e-14, 1e-300);
    AccAdd(acc, p[i], h->p[i], 1e-14, 1e-300);
    AccAdd(acc, a2[i], h->a2[i], 1e-14, 1e-14); /* a2 = 0 for hard spheres at order 0 */
    AccAdd(acc, st[i] == IMMIX_COEF_OK, 1, 0, 0);
  }
  if (fourth) {
    PetscCall(ImmixHCSSolverGetFourthEigenvalue(hs, &xi, &sx));
    AccAdd(acc, xi, h->xi, 1e-14, 1e-300);
    AccAdd(acc, sx == (h->fourth_exists ? IMMIX_COEF_OK : IMMIX_COEF_NOT_EXIST), 1, 0, 0);
  }
  PetscFunctionReturn(0);
}

static PetscErrorCode AgainstFunctions(void)
{
  const char *types[]  = {IMMIX_COLLISION_MAXWELL, IMMIX_COLLISION_MAXWELL_IMPROVED, IMMIX_COLLISION_HARD_SPHERES, IMMIX_COLLISION_HARD_SPHERES};
  PetscInt    orders[] = {1, 1, 0, 1};

  PetscFunctionBegin;
  for (int t = 0; t < 4; t++) {
    ImmixHCSSolver hs;
    PetscBool      fourth;
    ImmixCollision coll;
    char           name[160];
    PetscCall(SolverOf(types[t], orders[t], &hs));
    PetscCall(ImmixHCSSolverGetCollision(hs, &coll));
    PetscCall(ImmixCollisionHas(coll, IMMIX_COLLISION_CAP_FOURTH, &fourth));
    for (PetscInt s = 1; s <= 4; s++) {
      Acc acc = {0};
      for (int k = 0; k < 6; k++) {
        ImmixMixture  mix = RandomWithDiameters(s, 2 + k % 2);
        ImmixMultiHCS h;
        PetscCall(ImmixHCSSolverSolve(hs, &mix));
        PetscCall(Direct(types[t], orders[t], &mix, &h));
        PetscCall(Compare(hs, &h, fourth, &acc));
      }
      PetscCall(PetscSNPrintf(name, sizeof(name), "object = direct function, %s (Sonine order %" PetscInt_FMT "), s = %" PetscInt_FMT ", 6 random mixtures, d = 2, 3: T_i/T, p_i*, zeta*, a2_i%s to 1e-14", types[t], orders[t], s, fourth ? ", xi" : ""));
      AccCheck(name, &acc);
    }
    PetscCall(ImmixHCSSolverDestroy(&hs));
  }
  { /* binary maxwell against the binary solver of src/hcs/hcs.c */
    ImmixHCSSolver hs;
    Acc            acc = {0};
    PetscCall(ImmixHCSSolverCreate(PETSC_COMM_SELF, &hs));
    for (int k = 0; k < 20; k++) {
      ImmixMixture mix = RandomBinary();
      ImmixHCS     b;
      PetscReal    T[2], p[2], zeta, xi;
      if (mix.x[0] < 1e-3) continue; /* T_1 = p_1/x_1 loses digits in the binary solver's p_1 */
      PetscCall(ImmixHCSSolverSolve(hs, &mix));
      PetscCall(ImmixHCSCompute(&mix, &b));
      PetscCall(ImmixHCSSolverGetTemperatures(hs, T, NULL));
      PetscCall(ImmixHCSSolverGetPressures(hs, p));
      PetscCall(ImmixHCSSolverGetCoolingRate(hs, &zeta));
      PetscCall(ImmixHCSSolverGetFourthEigenvalue(hs, &xi, NULL));
      AccAdd(&acc, zeta, -b.lambda, 1e-12, 1e-14);
      AccAdd(&acc, p[0], b.p[0], 1e-12, 1e-14);
      AccAdd(&acc, T[0] / T[1], b.gamma, 1e-12, 1e-14);
      AccAdd(&acc, xi, b.xi, 1e-12, 1e-14);
    }
    AccCheck("binary maxwell: object = ImmixHCSCompute (independent binary solver): zeta* = -lambda, p1*, T1/T2 = gamma, xi to 1e-12", &acc);
    PetscCall(ImmixHCSSolverDestroy(&hs));
  }
  PetscFunctionReturn(0);
}

static PetscErrorCode GetXi(void *a)
{
  PetscReal xi;
  return ImmixHCSSolverGetFourthEigenvalue((ImmixHCSSolver)a, &xi, NULL);
}

static PetscErrorCode Statuses(void)
{
  ImmixHCSSolver  hs;
  ImmixMixture    mix;
  PetscReal       T[3], a2[3], m[3] = {40, 0.4, 1}, x[3] = {0, 0.5, 0.5}, al[6] = {0.9, 0.9, 0.9, 0.9, 0.9, 0.9};
  ImmixCoefStatus sT[3], sa[3];
  ImmixHCSPhase   ph[3];
  ImmixMultiHCS   h;
  PetscErrorCode  err;

  PetscFunctionBegin;
  PetscCall(ImmixHCSSolverCreate(PETSC_COMM_SELF, &hs));
  /* heavy impurity (x_1 = 0, m_1 = 40): ordered; light impurity (m_1 = 0.01): disordered */
  mix = Species(3, 3, m, x, al);
  PetscCall(ImmixHCSSolverSolve(hs, &mix));
  PetscCall(ImmixHCSSolverGetTemperatures(hs, T, sT));
  PetscCall(ImmixHCSSolverGetCumulants(hs, a2, sa));
  PetscCall(ImmixHCSSolverGetPhases(hs, ph));
  PetscCall(ImmixHCSSolverGetMultiHCS(hs, &h));
  CheckTrue("heavy impurity m_1 = 40, x_1 = 0: phase ordered (= ImmixMultiHCS.ordered), T_1/T = inf DIVERGES, a2_1 = inf DIVERGES, gas species ok", ph[0] == IMMIX_HCS_PHASE_ORDERED && h.ordered[0] && PetscIsInfReal(T[0]) && sT[0] == IMMIX_COEF_DIVERGES && sa[0] == IMMIX_COEF_DIVERGES && ph[1] == IMMIX_HCS_PHASE_GAS && ph[2] == IMMIX_HCS_PHASE_GAS && sT[1] == IMMIX_COEF_OK && sT[2] == IMMIX_COEF_OK);
  m[0] = 0.01;
  mix  = Species(3, 3, m, x, al);
  PetscCall(ImmixHCSSolverSolve(hs, &mix));
  PetscCall(ImmixHCSSolverGetTemperatures(hs, T, sT));
  PetscCall(ImmixHCSSolverGetPhases(hs, ph));
  PetscCall(ImmixHCSSolverGetMultiHCS(hs, &h));
  CheckTrue("light impurity m_1 = 0.01, x_1 = 0: phase disordered, finite T_1/T, status ok", ph[0] == IMMIX_HCS_PHASE_DISORDERED && !h.ordered[0] && h.impurity[0] && PetscIsNormalReal(T[0]) && sT[0] == IMMIX_COEF_OK);
  { /* the first random binary mixture whose fourth moments diverge (xi >= 0) */
    PetscInt found = 0;
    for (int k = 0; k < 400 && !found; k++) {
      ImmixMixture    r = RandomBinary();
      ImmixCoefStatus sx;
      PetscReal       xi;
      PetscCall(ImmixMultiHCSCompute(&r, &h));
      if (h.fourth_exists) continue;
      found = 1;
      PetscCall(ImmixHCSSolverSolve(hs, &r));
      PetscCall(ImmixHCSSolverGetFourthEigenvalue(hs, &xi, &sx));
      PetscCall(ImmixHCSSolverGetCumulants(hs, a2, sa));
      CheckTrue("a random binary mixture with xi >= 0: xi status NOT_EXIST, a2_i = inf with status NOT_EXIST", xi >= 0 && sx == IMMIX_COEF_NOT_EXIST && PetscIsInfReal(a2[0]) && sa[0] == IMMIX_COEF_NOT_EXIST && sa[1] == IMMIX_COEF_NOT_EXIST);
    }
    CheckTrue("a random binary mixture with xi >= 0 found (400 draws, fixed seed)", found);
  }
  PetscCall(ImmixHCSSolverDestroy(&hs));
  PetscCall(SolverOf(IMMIX_COLLISION_HARD_SPHERES, 1, &hs));
  mix = RandomWithDiameters(3, 3);
  PetscCall(ImmixHCSSolverSolve(hs, &mix));
  PetscCall(Quiet(GetXi, hs, &err));
  CheckTrue("hard spheres: no fourth-degree matrix, GetFourthEigenvalue is PETSC_ERR_SUP", err == PETSC_ERR_SUP);
  PetscCall(ImmixHCSSolverDestroy(&hs));
  PetscFunctionReturn(0);
}

static PetscErrorCode Prefixes(void)
{
  ImmixHCSSolver     a, b;
  ImmixCollision     ca, cb;
  ImmixCollisionType ta, tb;
  PetscInt           Ma;
  PetscBool          sa, sb;
  ImmixMixture       mix = RandomWithDiameters(3, 3);
  ImmixMultiHCS      ha, hb;
  Acc                acc = {0};

  PetscFunctionBegin;
  PetscCall(PetscOptionsSetValue(NULL, "-a_collision", "hard_spheres"));
  PetscCall(PetscOptionsSetValue(NULL, "-a_sonine_order", "0"));
  PetscCall(PetscOptionsSetValue(NULL, "-b_collision", "maxwell_improved"));
  PetscCall(PetscOptionsSetValue(NULL, "-collision", "hard_spheres")); /* unprefixed: read by neither */
  PetscCall(ImmixHCSSolverCreate(PETSC_COMM_SELF, &a));
  PetscCall(ImmixHCSSolverCreate(PETSC_COMM_SELF, &b));
  PetscCall(ImmixHCSSolverSetOptionsPrefix(a, "a_"));
  PetscCall(ImmixHCSSolverSetOptionsPrefix(b, "b_"));
  PetscCall(ImmixHCSSolverSetFromOptions(a));
  PetscCall(ImmixHCSSolverSetFromOptions(b));
  PetscCall(ImmixHCSSolverGetCollision(a, &ca));
  PetscCall(ImmixHCSSolverGetCollision(b, &cb));
  PetscCall(ImmixCollisionGetType(ca, &ta));
  PetscCall(ImmixCollisionGetType(cb, &tb));
  PetscCall(ImmixCollisionGetSonineOrder(ca, &Ma));
  PetscCall(PetscStrcmp(ta, IMMIX_COLLISION_HARD_SPHERES, &sa));
  PetscCall(PetscStrcmp(tb, IMMIX_COLLISION_MAXWELL_IMPROVED, &sb));
  CheckTrue("prefixes: a_ reads -a_collision hard_spheres -a_sonine_order 0, b_ reads -b_collision maxwell_improved (unprefixed -collision ignored)", sa && sb && Ma == 0);
  PetscCall(ImmixHCSSolverSolve(a, &mix));
  PetscCall(ImmixHCSSolverSolve(b, &mix));
  PetscCall(Direct(IMMIX_COLLISION_HARD_SPHERES, 0, &mix, &ha));
  PetscCall(Direct(IMMIX_COLLISION_MAXWELL_IMPROVED, 1, &mix, &hb));
  PetscCall(Compare(a, &ha, PETSC_FALSE, &acc));
  PetscCall(Compare(b, &hb, PETSC_TRUE, &acc));
  AccCheck("prefixes: each object solves with its own model (= ImmixHardSpheresHCS order 0, = ImmixMultiHCSSolveRates)", &acc);
  PetscCall(ImmixHCSSolverDestroy(&a));
  PetscCall(ImmixHCSSolverDestroy(&b));
  PetscCall(PetscOptionsClearValue(NULL, "-a_collision"));
  PetscCall(PetscOptionsClearValue(NULL, "-a_sonine_order"));
  PetscCall(PetscOptionsClearValue(NULL, "-b_collision"));
  PetscCall(PetscOptionsClearValue(NULL, "-collision"));
  PetscFunctionReturn(0);
}

/* -help: the options listing (PETSc prints it to stdout, partly through PetscHelpPrintf)
   captured by redirecting stdout to a file */
static PetscErrorCode Help(void)
{
  ImmixHCSSolver hs;
  char           name[] = "/tmp/immix_hcs_helpXXXXXX", text[16384];
  int            fd = mkstemp(name), saved;
  FILE          *fp;
  size_t         n;

  PetscFunctionBegin;
  PetscCheck(fd >= 0, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "cannot create a temporary file");
  PetscCall(PetscOptionsSetValue(NULL, "-help", NULL));
  fflush(stdout);
  saved = dup(1);
  dup2(fd, 1);
  PetscCall(ImmixHCSSolverCreate(PETSC_COMM_SELF, &hs));
  PetscCall(ImmixHCSSolverSetOptionsPrefix(hs, "hlp_"));
  PetscCall(ImmixHCSSolverSetFromOptions(hs));
  PetscCall(ImmixHCSSolverDestroy(&hs));
  fflush(stdout);
  dup2(saved, 1);
  close(saved);
  close(fd);
  PetscCall(PetscOptionsClearValue(NULL, "-help"));
  fp = fopen(name, "r");
  PetscCheck(fp, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "cannot read %s", name);
  n       = fread(text, 1, sizeof(text) - 1, fp);
  text[n] = 0;
  fclose(fp);
  unlink(name);
  CheckTrue("-help lists -hlp_hcs_view, -hlp_collision, -hlp_sonine_order", strstr(text, "-hlp_hcs_view") && strstr(text, "-hlp_collision") && strstr(text, "-hlp_sonine_order"));
  PetscFunctionReturn(0);
}

/* the text View writes */
static PetscErrorCode ViewText(ImmixHCSSolver hs, char buf[], size_t len)
{
  PetscViewer v;
  char        name[] = "/tmp/immix_hcs_viewXXXXXX";
  int         fd     = mkstemp(name);
  FILE       *fp;
  size_t      n;

  PetscFunctionBegin;
  PetscCheck(fd >= 0, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "cannot create a temporary file");
  close(fd);
  PetscCall(PetscViewerASCIIOpen(PETSC_COMM_SELF, name, &v));
  PetscCall(ImmixHCSSolverView(hs, v));
  PetscCall(PetscViewerDestroy(&v));
  fp = fopen(name, "r");
  PetscCheck(fp, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "cannot read %s", name);
  n      = fread(buf, 1, len - 1, fp);
  buf[n] = 0;
  fclose(fp);
  unlink(name);
  PetscFunctionReturn(0);
}

static PetscErrorCode View(void)
{
  ImmixHCSSolver hs;
  ImmixMixture   mix = RandomWithDiameters(3, 3);
  char           text[8192], zeta[64];
  PetscReal      z;

  PetscFunctionBegin;
  PetscCall(ImmixHCSSolverCreate(PETSC_COMM_SELF, &hs));
  PetscCall(ViewText(hs, text, sizeof(text)));
  CheckTrue("View before Solve: 'ImmixHCSSolver' and 'not solved'", strstr(text, "ImmixHCSSolver") && strstr(text, "not solved"));
  PetscCall(ImmixHCSSolverSolve(hs, &mix));
  PetscCall(ImmixHCSSolverGetCoolingRate(hs, &z));
  PetscCall(ViewText(hs, text, sizeof(text)));
  PetscCall(PetscSNPrintf(zeta, sizeof(zeta), "zeta* = %.15g", (double)z));
  printf("%s", text);
  CheckTrue("View after Solve: model (ImmixCollision: type maxwell), mixture (ImmixMixture, masses, restitution), the cooling rate's value, units, xi, 3 species rows", strstr(text, "ImmixCollision: type maxwell") && strstr(text, "ImmixMixture: 3 species in d = 3") && strstr(text, "masses m_i/m_s") && strstr(text, "restitution alpha_ij") && strstr(text, zeta) && strstr(text, "units n = T = m_s = 1") && strstr(text, "xi = ") && strstr(text, "  3  "));
  PetscCall(ImmixHCSSolverDestroy(&hs));
  PetscFunctionReturn(0);
}

/* error paths */
static PetscErrorCode GetT(void *a)
{
  PetscReal T[IMMIX_MAXS];
  return ImmixHCSSolverGetTemperatures((ImmixHCSSolver)a, T, NULL);
}
static PetscErrorCode SetFromOpts(void *a) { return ImmixHCSSolverSetFromOptions((ImmixHCSSolver)a); }
typedef struct {
  ImmixHCSSolver hs;
  ImmixMixture  *mix;
} SolveArgs;
static PetscErrorCode SolveIt(void *a) { return ImmixHCSSolverSolve(((SolveArgs *)a)->hs, ((SolveArgs *)a)->mix); }

static PetscErrorCode Memory(void)
{
  PetscLogDouble mem0, mem1;
  ImmixHCSSolver hs;
  ImmixCollision coll;
  PetscErrorCode e1, e2, e3, e4;
  ImmixMixture   mix = RandomWithDiameters(2, 1), mix3 = RandomWithDiameters(3, 3);

  PetscFunctionBegin;
  mix.ctx = mix3.ctx = NULL; /* no engine caches: the count sees the objects only */
  { /* warm-up: the options table and the registry allocate once */
    PetscCall(PetscOptionsSetValue(NULL, "-mem_collision", "maxwell"));
    PetscCall(PetscOptionsClearValue(NULL, "-mem_collision"));
    PetscCall(SolverOf(IMMIX_COLLISION_HARD_SPHERES, 1, &hs));
    PetscCall(ImmixHCSSolverDestroy(&hs));
  }
  PetscCall(PetscMallocGetCurrentUsage(&mem0));
  PetscCall(ImmixHCSSolverCreate(PETSC_COMM_SELF, &hs));
  PetscCall(ImmixHCSSolverDestroy(&hs));
  PetscCall(ImmixHCSSolverDestroy(&hs)); /* NULL: no-op */
  PetscCall(PetscMallocGetCurrentUsage(&mem1));
  CheckRecord(hs == NULL && mem1 == mem0, "Create + Destroy of an un-solved object frees everything", "malloc'ed bytes after %g before %g%.0s", mem1, mem0, 0);

  PetscCall(ImmixHCSSolverCreate(PETSC_COMM_SELF, &hs));
  PetscCall(ImmixHCSSolverSetOptionsPrefix(hs, "mem_"));
  PetscCall(Quiet(GetT, hs, &e1));
  PetscCall(PetscOptionsSetValue(NULL, "-mem_collision", "no_such_model"));
  PetscCall(Quiet(SetFromOpts, hs, &e2));
  PetscCall(PetscOptionsClearValue(NULL, "-mem_collision"));
  {
    SolveArgs a = {hs, &mix3};
    PetscCall(Quiet(SolveIt, &a, &e3)); /* still maxwell after the failed SetFromOptions: solves */
  }
  PetscCall(ImmixCollisionCreate(PETSC_COMM_SELF, &coll));
  PetscCall(ImmixCollisionSetType(coll, IMMIX_COLLISION_HARD_SPHERES));
  PetscCall(ImmixHCSSolverSetCollision(hs, coll));
  PetscCall(ImmixHCSSolverSetCollision(hs, coll)); /* the same model again */
  PetscCall(ImmixCollisionDestroy(&coll));
  {
    SolveArgs a = {hs, &mix}; /* d = 1: hard spheres need d >= 2 */
    PetscCall(Quiet(SolveIt, &a, &e4));
  }
  PetscCall(Quiet(GetT, hs, &e1)); /* the failed solve leaves no state */
  CheckTrue("errors: getter before Solve PETSC_ERR_ORDER, unknown -mem_collision PETSC_ERR_USER_INPUT, hard spheres in d = 1 fails, getter after it PETSC_ERR_ORDER", e1 == PETSC_ERR_ORDER && e2 == PETSC_ERR_USER_INPUT && e3 == 0 && e4 != 0);
  PetscCall(ImmixHCSSolverDestroy(&hs));
  PetscCall(PetscMallocGetCurrentUsage(&mem1));
  CheckRecord(mem1 == mem0, "errors raised, a model set twice and referenced past its creator's Destroy: Destroy frees everything", "malloc'ed bytes after %g before %g%.0s", mem1, mem0, 0);
  PetscFunctionReturn(0);
}

int main(int argc, char **argv)
{
  setenv("PETSC_OPTIONS", "-malloc_debug", 0); /* PetscMallocGetCurrentUsage counts only with PETSc's tracing malloc */
  PetscCall(PetscInitialize(&argc, &argv, NULL, NULL));
  PetscCall(ImmixContextCreate(PETSC_COMM_SELF, &ctx));
  PetscCall(AgainstFunctions());
  PetscCall(Statuses());
  PetscCall(Prefixes());
  PetscCall(Help());
  PetscCall(View());
  PetscCall(Memory());
  PetscCall(ImmixContextDestroy(&ctx));
  {
    int rc = CheckSummary("test_hcs_solver");
    PetscCall(PetscFinalize());
    return rc;
  }
}
