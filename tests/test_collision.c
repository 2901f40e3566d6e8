/*
   Collision-model registry (src/collision/registry.c) and its types (docs/collision_models.md):
   - registry: default type, unknown type (one error naming the registered types), SetType
     twice, options prefix, -sonine_order range, Has, a registered type without operations
     (every dispatcher fails with PETSC_ERR_SUP), no memory left after Destroy on every path
   - maxwell: HCS and transport identical (==) to ImmixMultiHCSCompute / ImmixTransportSolver
   - general rates: the temperature form of the x-derivatives (MR.4) with w = 1 equals the
     pressure form (M.4) of the plain IMM, at random mixtures
   - maxwell_improved: elastic limit, single gas (closed form), HCS equations MR.2 satisfied
     to 1e-12, partial cooling rates = the hard-sphere Maxwellian formula evaluated here at the
     solved temperatures (an independent route: the IHS bracket vs the engine's IMM moments),
     species splitting and permutation, x-derivatives vs central differences of the solved
     HCS, single-gas transport = plain IMM / w_11 (time unit), splitting of the transport
   - the IHS cross-check (hard_spheres type, other branch): skipped unless registered
*/
#include <immix/collision.h>
#include <immix/multi.h>
#include <immix/context.h>
#include "collision/collisionimpl.h"
#include "multi_common.h"

static PetscErrorCode Quiet(PetscErrorCode (*fn)(void *), void *arg, PetscErrorCode *err)
{
  PetscFunctionBegin;
  PetscCall(PetscPushErrorHandler(PetscReturnErrorHandler, NULL));
  *err = fn(arg);
  PetscCall(PetscPopErrorHandler());
  PetscFunctionReturn(0);
}

static PetscErrorCode SetUnknown(void *c) { return ImmixCollisionSetType((ImmixCollision)c, "no_such_model"); }
static PetscErrorCode SetFromOpts(void *c) { return ImmixCollisionSetFromOptions((ImmixCollision)c); }

static PetscErrorCode Create_EmptyTest(ImmixCollision coll)
{
  PetscFunctionBegin;
  coll->caps = 0;
  PetscFunctionReturn(0);
}

typedef struct {
  ImmixCollision coll;
  ImmixMixture  *mix;
} Call;
static PetscErrorCode CallHCS(void *a)
{
  ImmixMultiHCS h;
  return ImmixCollisionHCS(((Call *)a)->coll, ((Call *)a)->mix, &h);
}
static PetscErrorCode CallTransport(void *a)
{
  ImmixMultiCoefficients c;
  return ImmixCollisionTransport(((Call *)a)->coll, ((Call *)a)->mix, &c);
}
static PetscErrorCode CallFreq(void *a)
{
  PetscReal T[IMMIX_MAXS] = {1, 1}, w[IMMIX_MAXS][IMMIX_MAXS];
  return ImmixCollisionFrequencies(((Call *)a)->coll, ((Call *)a)->mix, T, w);
}

static PetscErrorCode Registry(void)
{
  ImmixCollision     coll;
  ImmixCollisionType type;
  PetscErrorCode     err;
  PetscBool          has, same;
  PetscInt           M;
  PetscLogDouble     mem0, mem1;
  ImmixMixture       mix = RandomBinary();

  PetscFunctionBegin;
  mix.ctx = NULL; /* no engine caches: the memory count sees the collision objects only */
  PetscCall(ImmixCollisionRegisterAll()); /* the list itself stays until PetscFinalize */
  PetscCall(ImmixCollisionRegister("empty_test", Create_EmptyTest));
  { /* warm-up: PETSc's packages (KSP, PC, Mat) and the options table allocate once, on first use */
    ImmixTransportSolver t;
    PetscCall(ImmixTransportSolverCreate(PETSC_COMM_SELF, &t));
    PetscCall(ImmixTransportSolverSolve(t, &mix));
    PetscCall(ImmixTransportSolverDestroy(&t));
    PetscCall(PetscOptionsSetValue(NULL, "-lhs_collision", "maxwell"));
    PetscCall(PetscOptionsSetValue(NULL, "-collision", "maxwell"));
    PetscCall(PetscOptionsSetValue(NULL, "-lhs_sonine_order", "1"));
    PetscCall(PetscOptionsClearValue(NULL, "-lhs_sonine_order"));
    PetscCall(PetscOptionsClearValue(NULL, "-lhs_collision"));
    PetscCall(PetscOptionsClearValue(NULL, "-collision"));
  }
  PetscCall(PetscMallocGetCurrentUsage(&mem0));
  PetscCall(ImmixCollisionCreate(PETSC_COMM_SELF, &coll));
  PetscCall(ImmixCollisionGetType(coll, &type));
  PetscCall(PetscStrcmp(type, IMMIX_COLLISION_MAXWELL, &same));
  PetscCall(ImmixCollisionGetSonineOrder(coll, &M));
  CheckTrue("registry: default type maxwell, Sonine order 1", same && M == 1);
  PetscCall(ImmixCollisionHas(coll, IMMIX_COLLISION_CAP_MOMENTS, &has));
  CheckTrue("registry: maxwell has exact moments", has);
  PetscCall(Quiet(SetUnknown, coll, &err));
  PetscCall(ImmixCollisionGetType(coll, &type));
  PetscCall(PetscStrcmp(type, IMMIX_COLLISION_MAXWELL, &same));
  CheckTrue("registry: unknown type is PETSC_ERR_USER_INPUT and leaves the type unchanged", err == PETSC_ERR_USER_INPUT && same);
  PetscCall(ImmixCollisionSetType(coll, IMMIX_COLLISION_MAXWELL_IMPROVED));
  PetscCall(ImmixCollisionSetType(coll, IMMIX_COLLISION_MAXWELL_IMPROVED));
  PetscCall(ImmixCollisionHas(coll, IMMIX_COLLISION_CAP_MOMENTS, &has));
  PetscCall(ImmixCollisionGetType(coll, &type));
  PetscCall(PetscStrcmp(type, IMMIX_COLLISION_MAXWELL_IMPROVED, &same));
  CheckTrue("registry: SetType maxwell_improved twice: type maxwell_improved, no exact moments", same && !has);
  PetscCall(ImmixCollisionHas(coll, (ImmixCollisionCap)(IMMIX_COLLISION_CAP_HCS | IMMIX_COLLISION_CAP_TRANSPORT), &has));
  CheckTrue("registry: maxwell_improved has HCS and transport", has);
  {
    Call c = {coll, &mix};
    PetscCall(Quiet(CallTransport, &c, &err)); /* creates the type's transport object */
    CheckTrue("registry: maxwell_improved transport at a random binary point runs", err == 0);
  }
  PetscCall(ImmixCollisionSetType(coll, IMMIX_COLLISION_MAXWELL)); /* destroys the improved type's data */
  PetscCall(ImmixCollisionSetType(coll, "empty_test"));
  {
    Call           c = {coll, &mix};
    PetscErrorCode e1, e2, e3;
    PetscCall(Quiet(CallHCS, &c, &e1));
    PetscCall(Quiet(CallTransport, &c, &e2));
    PetscCall(Quiet(CallFreq, &c, &e3));
    CheckTrue("registry: a type without operations: HCS, transport, frequencies fail with PETSC_ERR_SUP", e1 == PETSC_ERR_SUP && e2 == PETSC_ERR_SUP && e3 == PETSC_ERR_SUP);
  }
  /* options prefix */
  PetscCall(ImmixCollisionSetOptionsPrefix(coll, "lhs_"));
  PetscCall(PetscOptionsSetValue(NULL, "-lhs_collision", "maxwell_improved"));
  PetscCall(PetscOptionsSetValue(NULL, "-collision", "empty_test"));
  PetscCall(PetscOptionsSetValue(NULL, "-lhs_sonine_order", "3"));
  PetscCall(ImmixCollisionSetFromOptions(coll));
  PetscCall(ImmixCollisionGetType(coll, &type));
  PetscCall(PetscStrcmp(type, IMMIX_COLLISION_MAXWELL_IMPROVED, &same));
  PetscCall(ImmixCollisionGetSonineOrder(coll, &M));
  CheckTrue("registry: options prefix lhs_: -lhs_collision maxwell_improved -lhs_sonine_order 3 (unprefixed -collision ignored)", same && M == 3);
  PetscCall(PetscOptionsSetValue(NULL, "-lhs_sonine_order", "9"));
  PetscCall(Quiet(SetFromOpts, coll, &err));
  PetscCall(ImmixCollisionGetSonineOrder(coll, &M));
  CheckTrue("registry: -sonine_order 9 (above IMMIX_SONINE_MAX) is PETSC_ERR_USER_INPUT, order unchanged", err == PETSC_ERR_USER_INPUT && M == 3);
  PetscCall(PetscOptionsSetValue(NULL, "-lhs_sonine_order", "-1"));
  PetscCall(Quiet(SetFromOpts, coll, &err));
  CheckTrue("registry: -sonine_order -1 is PETSC_ERR_USER_INPUT", err == PETSC_ERR_USER_INPUT);
  PetscCall(PetscOptionsClearValue(NULL, "-lhs_sonine_order"));
  PetscCall(PetscOptionsClearValue(NULL, "-lhs_collision"));
  PetscCall(PetscOptionsClearValue(NULL, "-collision"));
  {
    Call c = {coll, &mix};
    PetscCall(Quiet(CallTransport, &c, &err));
  }
  PetscCall(ImmixCollisionDestroy(&coll));
  PetscCall(ImmixCollisionDestroy(&coll)); /* NULL: no-op */
  PetscCall(PetscMallocGetCurrentUsage(&mem1));
  CheckRecord(coll == NULL && mem1 == mem0, "registry: Destroy frees everything (types switched, transport objects created, errors raised)", "malloc'ed bytes after %g before %g%.0s", mem1, mem0, 0);
  PetscFunctionReturn(0);
}

/* the maxwell type is the exact engine, bit for bit */
static PetscErrorCode MaxwellIdentical(void)
{
  ImmixCollision      coll;
  ImmixTransportSolver t;
  int                 nbad = 0, n = 0;

  PetscFunctionBegin;
  PetscCall(ImmixCollisionCreate(PETSC_COMM_SELF, &coll));
  PetscCall(ImmixTransportSolverCreate(PETSC_COMM_SELF, &t));
  PetscCall(ImmixTransportSolverSetFromOptions(t));
  for (int k = 0; k < 40; k++) {
    ImmixMixture           mix = k % 2 ? RandomBinary() : RandomMixture(3 + k % 3, 2 + k % 3);
    ImmixMultiHCS          a, b;
    ImmixMultiCoefficients ca, cb;
    PetscCall(ImmixCollisionHCS(coll, &mix, &a));
    PetscCall(ImmixMultiHCSCompute(&mix, &b));
    PetscCall(ImmixCollisionTransport(coll, &mix, &ca));
    PetscCall(ImmixTransportSolverSolve(t, &mix));
    PetscCall(ImmixTransportSolverGetCoefficients(t, &cb));
    n++;
    if (memcmp(&a, &b, sizeof(a)) || memcmp(&ca, &cb, sizeof(ca))) nbad++;
  }
  CheckRecord(nbad == 0, "maxwell type: ImmixCollisionHCS/Transport == ImmixMultiHCSCompute/ImmixTransportSolver byte for byte", "%g of %g state points differ%.0s", nbad, n, 0);
  /* its frequencies (ImmixCollisionFrequencies) are the model's: used as the pair rates
     w_ij = omega_ij/x_j of the general IMM (ImmixMultiHCSComputeRates) they give its HCS */
  {
    Acc acc = {0};
    for (int k = 0; k < 20; k++) {
      ImmixMixture    mix = k % 2 ? RandomBinary() : RandomMixture(3 + k % 2, 2 + k % 3);
      PetscReal       T[IMMIX_MAXS], omega[IMMIX_MAXS][IMMIX_MAXS];
      ImmixMultiRates r;
      ImmixMultiHCS   a, b;
      PetscCall(PetscMemzero(&r, sizeof(r)));
      for (PetscInt i = 0; i < mix.s; i++) T[i] = 1;
      PetscCall(ImmixCollisionFrequencies(coll, &mix, T, omega));
      for (PetscInt i = 0; i < mix.s; i++)
        for (PetscInt j = 0; j < mix.s; j++) r.w[i][j] = mix.x[j] > 0 ? omega[i][j] / mix.x[j] : 1;
      PetscCall(ImmixMultiHCSComputeRates(&mix, &r, &a));
      PetscCall(ImmixMultiHCSCompute(&mix, &b));
      AccAdd(&acc, a.lambda, b.lambda, 1e-12, 1e-14);
      for (PetscInt i = 0; i < mix.s; i++) AccAdd(&acc, a.p[i], b.p[i], 1e-12, 1e-14);
    }
    AccCheck("maxwell type: its frequencies omega_ij as the pair rates of the general IMM give the plain HCS (lambda, p_i; 20 random mixtures)", &acc);
  }
  PetscCall(ImmixTransportSolverDestroy(&t));
  PetscCall(ImmixCollisionDestroy(&coll));
  PetscFunctionReturn(0);
}

static PetscErrorCode a2Check(void)
{
  Acc acc = {0};

  PetscFunctionBegin;
  for (int k = 0; k < 30; k++) {
    ImmixMixture  mix = RandomMixture(2 + k % 3, 2 + k % 3);
    ImmixMultiHCS h;
    PetscCall(ImmixMultiHCSCompute(&mix, &h));
    for (PetscInt i = 0; i < mix.s; i++) {
      /* a2 from Lambda4 (species moment, x_i <V^4>_i) and p_i (x_i T_i): independent of V4 */
      double v4 = h.Lambda4[i] / mix.x[i] * 4 / (mix.mbar * mix.mbar), v2 = mix.d * h.T[i] / mix.m[i];
      if (h.fourth_exists) AccAdd(&acc, h.a2[i], mix.d * v4 / ((mix.d + 2) * v2 * v2) - 1, 1e-12, 1e-13);
      else AccAdd(&acc, h.a2[i], IMMIX_INF, 0, 0);
    }
  }
  AccCheck("a2_i of the plain IMM = d <V^4>_i/((d+2) <V^2>_i^2) - 1 from Lambda4_i, p_i (+inf where xi >= 0), 30 random s = 2..4 mixtures", &acc);
  {
    ImmixMixture  mix;
    ImmixMultiHCS h;
    PetscCall(ImmixMixtureSetValues(&mix, 3, 2.0, 0.3, 1, 1, 1));
    mix.ctx = ctx;
    PetscCall(ImmixMultiHCSCompute(&mix, &h));
    CheckTrue("a2_i = 0 in the elastic limit (Maxwellian)", fabs(h.a2[0]) < 1e-13 && fabs(h.a2[1]) < 1e-13);
  }
  PetscFunctionReturn(0);
}

/* temperature form of the derivatives (used with rates) == pressure form (plain IMM) at w = 1 */
static PetscErrorCode TemperatureFormEqualsPressureForm(void)
{
  Acc             acc[3] = {{0}};
  ImmixMultiRates ones;

  PetscFunctionBegin;
  for (PetscInt i = 0; i < IMMIX_MAXS; i++)
    for (PetscInt j = 0; j < IMMIX_MAXS; j++) ones.w[i][j] = 1, ones.dwdT[i][j] = 0;
  for (int k = 0; k < 60; k++) {
    ImmixMixture        mix = k % 2 ? RandomBinary() : RandomMixture(3 + k % 3, 2 + k % 3);
    ImmixMultiHCS       h, hr;
    ImmixMultiHCSDerivs dp, dt;
    PetscCall(ImmixMultiHCSCompute(&mix, &h));
    PetscCall(ImmixMultiHCSComputeRates(&mix, &ones, &hr));
    AccAdd(&acc[0], hr.lambda, h.lambda, 0, 0);
    for (PetscInt i = 0; i < mix.s; i++) AccAdd(&acc[0], hr.T[i], h.T[i], 0, 0);
    if (h.degenerate) continue;
    for (int c = 0; c < 2; c++) {
      ImmixCumulant cum = c ? IMMIX_CUMULANT_EXACT : IMMIX_CUMULANT_GAUSSIAN;
      if (c && !h.fourth_exists) continue;
      PetscCall(ImmixMultiHCSDerivatives(&mix, &h, cum, &dp));
      PetscCall(ImmixMultiHCSDerivativesRates(&mix, &ones, &h, cum, &dt));
      for (PetscInt j = 0; j + 1 < mix.s; j++) {
        double sc = 0;
        for (PetscInt i = 0; i < mix.s; i++) sc = PetscMax(sc, fabs(dp.dp[j][i]));
        AccAdd(&acc[1], dt.dlambda[j], dp.dlambda[j], 1e-9, 1e-12);
        for (PetscInt i = 0; i < mix.s; i++) {
          AccAdd(&acc[1], dt.dp[j][i], dp.dp[j][i], 1e-9, 1e-12 * sc);
          if (c) AccAdd(&acc[2], dt.dW[j][i], dp.dW[j][i], 1e-8, 1e-11 * fabs(dp.W[i]));
        }
      }
    }
  }
  AccCheck("rates w = 1: ImmixMultiHCSComputeRates == ImmixMultiHCSCompute exactly (60 random points)", &acc[0]);
  AccCheck("rates w = 1: temperature-form x-derivatives dp*/dx, dlambda/dx (MR.4) = pressure form (M.4), rtol 1e-9", &acc[1]);
  AccCheck("rates w = 1: exact-cumulant dW/dx through the temperature form = pressure form, rtol 1e-8", &acc[2]);
  PetscFunctionReturn(0);
}

/* ---------------- improved Maxwell model ---------------- */
static ImmixMixture WithDiameters(ImmixMixture mix)
{
  PetscReal sg[IMMIX_MAXS];
  for (PetscInt i = 0; i < mix.s; i++) sg[i] = exp(Uniform(log(0.5), log(2.0)));
  PetscCallAbort(PETSC_COMM_SELF, ImmixMixtureSetDiameters(&mix, sg));
  return mix;
}

/* the IHS Maxwellian partial cooling rate, written out here (header of pair_frequency.c), units 1/nu_HS */
static double ZetaHS(const ImmixMixture *mix, const PetscReal T[], PetscInt i)
{
  const double Kd = 4 * pow(PETSC_PI, 0.5 * (mix->d - 1)) / (mix->d * tgamma(0.5 * mix->d));
  double       z  = 0;
  for (PetscInt j = 0; j < mix->s; j++) {
    double muji = mix->m[j] / (mix->m[i] + mix->m[j]), a = mix->alpha[i][j], sij = 0.5 * (mix->sigma[i] + mix->sigma[j]);
    z += Kd * mix->x[j] * muji * pow(sij, mix->d - 1) * (1 + a) * sqrt(T[i] / mix->m[i] + T[j] / mix->m[j]) * (1 - 0.5 * muji * (1 + a) * (1 + mix->m[i] * T[j] / (mix->m[j] * T[i])));
  }
  return z;
}

static PetscErrorCode ImprovedHCS(void)
{
  ImmixCollision coll;
  Acc            acc[4] = {{0}};

  PetscFunctionBegin;
  PetscCall(ImmixCollisionCreate(PETSC_COMM_SELF, &coll));
  PetscCall(ImmixCollisionSetType(coll, IMMIX_COLLISION_MAXWELL_IMPROVED));
  for (int k = 0; k < 80; k++) {
    ImmixMixture    mix = WithDiameters(k % 2 ? RandomBinary() : RandomMixture(3 + k % 3, 2 + k % 3));
    ImmixMultiHCS   h;
    ImmixMultiRates r;
    PetscReal       res, sum = 0;
    if (mix.d < 2) continue;
    PetscCall(ImmixCollisionHCS(coll, &mix, &h));
    PetscCall(ImmixHardSpheresPairRates(&mix, h.T, &r));
    PetscCall(ImmixMultiHCSResidualRates(&mix, &r, &h, &res));
    AccAdd(&acc[0], res, 0, 0, 1e-12); /* relative to the largest term of each equation */
    for (PetscInt i = 0; i < mix.s; i++) {
      AccAdd(&acc[1], ZetaHS(&mix, h.T, i), -h.lambda, 1e-11, 1e-13);
      sum += mix.x[i] * h.T[i];
    }
    AccAdd(&acc[2], sum, 1, 1e-13, 0);
  }
  AccCheck("improved: HCS equations MR.2 at the solved T_i/T, rates w(T): max residual relative to the terms <= 1e-12 (80 random s = 2..5 mixtures, random diameters)", &acc[0]);
  AccCheck("improved: each partial cooling rate = the IHS Maxwellian formula at the solved T_i (written out in the test) = -lambda", &acc[1]);
  AccCheck("improved: sum_i x_i T_i/T = 1", &acc[2]);
  /* elastic limit */
  for (int k = 0; k < 10; k++) {
    ImmixMixture  mix = WithDiameters(RandomMixture(2 + k % 3, 2 + k % 3));
    ImmixMultiHCS h;
    for (PetscInt i = 0; i < mix.s; i++)
      for (PetscInt j = 0; j < mix.s; j++) mix.alpha[i][j] = 1;
    PetscCall(ImmixMixtureSetUp(&mix));
    PetscCall(ImmixCollisionHCS(coll, &mix, &h));
    AccAdd(&acc[3], h.lambda, 0, 0, 1e-14);
    for (PetscInt i = 0; i < mix.s; i++) AccAdd(&acc[3], h.T[i], 1, 1e-13, 0);
  }
  AccCheck("improved: elastic limit lambda = 0, T_i/T = 1 (10 random mixtures)", &acc[3]);
  /* single gas: zeta* = K_d sqrt(2) (1 - alpha^2)/4 (d = 3: 2 sqrt(2 pi)(1 - alpha^2)/3) */
  {
    Acc a = {0};
    for (PetscInt d = 2; d <= 5; d++)
      for (int k = 0; k < 5; k++) {
        ImmixMixture  mix;
        ImmixMultiHCS h;
        PetscReal     m[1] = {1}, x[1] = {1}, al[1] = {0.2 * k + 0.1};
        PetscCall(ImmixMixtureSetSpecies(&mix, d, 1, m, x, al));
        mix.ctx = ctx;
        PetscCall(ImmixCollisionHCS(coll, &mix, &h));
        AccAdd(&a, -h.lambda, ImmixHardSpheresKd(d) * sqrt(2.0) * (1 - al[0] * al[0]) / 4, 1e-13, 0);
      }
    AccCheck("improved: single gas -lambda = K_d sqrt(2)(1 - alpha^2)/4 (d = 2..5, alpha 0.1..0.9)", &a);
  }
  PetscCall(ImmixCollisionDestroy(&coll));
  PetscFunctionReturn(0);
}

static PetscErrorCode ImprovedSymmetries(void)
{
  ImmixCollision coll;
  Acc            acc[3] = {{0}};

  PetscFunctionBegin;
  PetscCall(ImmixCollisionCreate(PETSC_COMM_SELF, &coll));
  PetscCall(ImmixCollisionSetType(coll, IMMIX_COLLISION_MAXWELL_IMPROVED));
  for (int k = 0; k < 30; k++) {
    ImmixMixture           o = WithDiameters(RandomMixture(2 + k % 3, 2 + k % 3)), sp;
    ImmixMultiHCS          ho, hs;
    ImmixMultiCoefficients co, cs;
    PetscInt               kk = (PetscInt)(Rand() * o.s);
    PetscReal              sg[IMMIX_MAXS], f = Uniform(0.2, 0.8);
    if (kk >= o.s - 1) kk = o.s - 2; /* split a species with a successor in the label order */
    sp = Split(&o, kk, f);
    for (PetscInt i = 0; i < sp.s; i++) sg[i] = o.sigma[i <= kk ? i : i - 1];
    PetscCall(ImmixMixtureSetDiameters(&sp, sg));
    PetscCall(ImmixCollisionHCS(coll, &o, &ho));
    PetscCall(ImmixCollisionHCS(coll, &sp, &hs));
    AccAdd(&acc[0], hs.lambda, ho.lambda, 1e-12, 1e-14);
    for (PetscInt i = 0; i < sp.s; i++) AccAdd(&acc[0], hs.T[i], ho.T[i <= kk ? i : i - 1], 1e-12, 0);
    PetscCall(ImmixCollisionTransport(coll, &o, &co));
    PetscCall(ImmixCollisionTransport(coll, &sp, &cs));
    if (!co.visc_status) AccAdd(&acc[1], cs.eta, co.eta, 1e-10, 0);
    if (!co.heat_status && !cs.heat_status) {
      AccAdd(&acc[1], cs.kappa, co.kappa, 1e-9, 1e-12 * fabs(co.kappa));
      AccAdd(&acc[1], cs.L, co.L, 1e-9, 1e-12 * fabs(co.kappa));
    }
  }
  AccCheck("improved: splitting a species into two identical ones leaves lambda and every T_i/T unchanged (30 mixtures s = 2..4)", &acc[0]);
  AccCheck("improved: splitting leaves eta, kappa, L unchanged", &acc[1]);
  /* permutation of the first s-1 labels (the units, fixed by species s, stay) */
  for (int k = 0; k < 20; k++) {
    ImmixMixture  o = WithDiameters(RandomMixture(3 + k % 2, 2 + k % 3)), pm;
    ImmixMultiHCS ho, hp;
    PetscInt      s = o.s, perm[IMMIX_MAXS];
    PetscReal     m[IMMIX_MAXS], x[IMMIX_MAXS], a[IMMIX_MAXS * IMMIX_MAXS], sg[IMMIX_MAXS];
    for (PetscInt i = 0; i < s; i++) perm[i] = i;
    perm[0] = 1, perm[1] = 0; /* swap 1 <-> 2, species s fixed */
    for (PetscInt i = 0; i < s; i++) m[i] = o.m[perm[i]], x[i] = o.x[perm[i]], sg[i] = o.sigma[perm[i]];
    {
      PetscInt c = 0;
      for (PetscInt i = 0; i < s; i++)
        for (PetscInt j = i; j < s; j++) a[c++] = o.alpha[perm[i]][perm[j]];
    }
    pm = Species(o.d, s, m, x, a);
    PetscCall(ImmixMixtureSetDiameters(&pm, sg));
    PetscCall(ImmixCollisionHCS(coll, &o, &ho));
    PetscCall(ImmixCollisionHCS(coll, &pm, &hp));
    AccAdd(&acc[2], hp.lambda, ho.lambda, 1e-12, 1e-14);
    for (PetscInt i = 0; i < s; i++) AccAdd(&acc[2], hp.T[i], ho.T[perm[i]], 1e-12, 0);
  }
  AccCheck("improved: relabelling species 1 <-> 2 permutes T_i/T, keeps lambda (20 mixtures s = 3, 4)", &acc[2]);
  PetscCall(ImmixCollisionDestroy(&coll));
  PetscFunctionReturn(0);
}

static PetscErrorCode Rates_HS(void *c, const ImmixMixture *mix, const PetscReal T[], ImmixMultiRates *r) { return ImmixHardSpheresPairRates(mix, T, r); }

/* MR.4 against central differences of the solved HCS (tests only) */
static PetscErrorCode ImprovedDerivativesFD(void)
{
  Acc acc[2] = {{0}};

  PetscFunctionBegin;
  for (int k = 0; k < 24; k++) {
    ImmixMixture        mix = WithDiameters(k % 2 ? RandomMixture(2, 2 + k % 3) : RandomMixture(3 + k % 2, 2 + k % 3));
    ImmixMultiHCS       h, hp, hm;
    ImmixMultiRates     r;
    ImmixMultiHCSDerivs der, dp, dm;
    const PetscReal     eps = 1e-5;
    PetscCall(ImmixMultiHCSSolveRates(&mix, Rates_HS, NULL, 1e-14, &r, &h));
    PetscCall(ImmixMultiHCSDerivativesRates(&mix, &r, &h, h.fourth_exists ? IMMIX_CUMULANT_EXACT : IMMIX_CUMULANT_GAUSSIAN, &der));
    for (PetscInt j = 0; j + 1 < mix.s; j++) {
      ImmixMixture mp = mix, mm = mix;
      mp.x[j] += eps, mp.x[mix.s - 1] -= eps, mp.x1 = mp.x[0];
      mm.x[j] -= eps, mm.x[mix.s - 1] += eps, mm.x1 = mm.x[0]; /* s = 2: x1 is the parameter */
      PetscCall(ImmixMixtureSetUp(&mp));
      PetscCall(ImmixMixtureSetUp(&mm));
      PetscCall(ImmixMultiHCSSolveRates(&mp, Rates_HS, NULL, 1e-14, &r, &hp));
      PetscCall(ImmixMultiHCSDerivativesRates(&mp, &r, &hp, h.fourth_exists ? IMMIX_CUMULANT_EXACT : IMMIX_CUMULANT_GAUSSIAN, &dp));
      PetscCall(ImmixMultiHCSSolveRates(&mm, Rates_HS, NULL, 1e-14, &r, &hm));
      PetscCall(ImmixMultiHCSDerivativesRates(&mm, &r, &hm, h.fourth_exists ? IMMIX_CUMULANT_EXACT : IMMIX_CUMULANT_GAUSSIAN, &dm));
      AccAdd(&acc[0], der.dlambda[j], (hp.lambda - hm.lambda) / (2 * eps), 1e-6, 1e-8);
      for (PetscInt i = 0; i < mix.s; i++) {
        AccAdd(&acc[0], der.dp[j][i], (hp.p[i] - hm.p[i]) / (2 * eps), 1e-6, 1e-8);
        AccAdd(&acc[0], der.dT[j][i], (hp.T[i] - hm.T[i]) / (2 * eps), 1e-6, 1e-8);
        if (h.fourth_exists && hp.fourth_exists && hm.fourth_exists) AccAdd(&acc[1], der.dW[j][i], (dp.W[i] - dm.W[i]) / (2 * eps), 1e-5, 1e-7 * fabs(der.W[i]));
      }
    }
  }
  AccCheck("improved: x-derivatives dp*/dx, dT/dx, dlambda/dx (MR.4, with dw/dx) = central differences of the solved HCS (eps 1e-5, rtol 1e-6)", &acc[0]);
  AccCheck("improved: exact fourth moments W_i: dW/dx (with dw/dx) = central differences (rtol 1e-5)", &acc[1]);
  PetscFunctionReturn(0);
}

/* single gas: the improved model is the plain IMM with nu = w_11 = (d/2) K_d sqrt(2/m) */
static PetscErrorCode ImprovedSingleGasTransport(void)
{
  ImmixCollision mx, mi;
  Acc            acc = {0};

  PetscFunctionBegin;
  PetscCall(ImmixCollisionCreate(PETSC_COMM_SELF, &mx));
  PetscCall(ImmixCollisionCreate(PETSC_COMM_SELF, &mi));
  PetscCall(ImmixCollisionSetType(mi, IMMIX_COLLISION_MAXWELL_IMPROVED));
  for (PetscInt d = 2; d <= 4; d++)
    for (int k = 0; k < 4; k++) {
      ImmixMixture           mix;
      ImmixMultiCoefficients a, b;
      PetscReal              m[1] = {1}, x[1] = {1}, al[1] = {0.25 * k + 0.2}, w11 = 0.5 * d * ImmixHardSpheresKd(d) * sqrt(2.0);
      PetscCall(ImmixMixtureSetSpecies(&mix, d, 1, m, x, al));
      mix.ctx = ctx;
      PetscCall(ImmixCollisionTransport(mx, &mix, &a));
      PetscCall(ImmixCollisionTransport(mi, &mix, &b));
      AccAdd(&acc, b.lambda, w11 * a.lambda, 1e-13, 1e-15);
      AccAdd(&acc, b.eta, a.eta / w11, 1e-12, 0);
      if (!a.heat_status) {
        AccAdd(&acc, b.kappa, a.kappa / w11, 1e-12, 0);
        AccAdd(&acc, b.L, a.L / w11, 1e-12, 1e-15);
      }
    }
  AccCheck("improved: single gas lambda = w_11 lambda_IMM, eta, kappa, L = IMM / w_11 (d = 2..4, alpha 0.2..0.95)", &acc);
  PetscCall(ImmixCollisionDestroy(&mx));
  PetscCall(ImmixCollisionDestroy(&mi));
  PetscFunctionReturn(0);
}

/* elastic binary: T_i = T at every x, so the improved model is an IMM with constant rates and
   the mutual diffusion only feels the 1-2 rate: D_ij, Dp_i of the improved model = plain IMM
   divided by w_12 = (d/2) K_d sigma_12^(d-1) sqrt(1/m_1 + 1/m_2) (time units nu_HS vs nu) */
static PetscErrorCode ImprovedElasticDiffusion(void)
{
  ImmixCollision mx, mi;
  Acc            acc = {0};

  PetscFunctionBegin;
  PetscCall(ImmixCollisionCreate(PETSC_COMM_SELF, &mx));
  PetscCall(ImmixCollisionCreate(PETSC_COMM_SELF, &mi));
  PetscCall(ImmixCollisionSetType(mi, IMMIX_COLLISION_MAXWELL_IMPROVED));
  for (int k = 0; k < 20; k++) {
    ImmixMixture           mix = WithDiameters(RandomMixture(2, 2 + k % 3));
    ImmixMultiCoefficients a, b;
    PetscReal              w12;
    mix.alpha[0][0] = mix.alpha[1][1] = mix.alpha[0][1] = mix.alpha[1][0] = 1;
    mix.x1 = mix.x[0], mix.mu = mix.m[0] / mix.m[1];
    PetscCall(ImmixMixtureSetUp(&mix));
    w12 = 0.5 * mix.d * ImmixHardSpheresKd(mix.d) * PetscPowRealInt(mix.sigmaij[0][1], mix.d - 1) * sqrt(1 / mix.m[0] + 1 / mix.m[1]);
    PetscCall(ImmixCollisionTransport(mx, &mix, &a));
    PetscCall(ImmixCollisionTransport(mi, &mix, &b));
    for (int i = 0; i < 2; i++) {
      AccAdd(&acc, b.D[i][0], a.D[i][0] / w12, 1e-11, 0);
      AccAdd(&acc, b.Dp[i], a.Dp[i] / w12, 1e-9, 1e-13 * fabs(a.D[0][0] / w12));
    }
  }
  AccCheck("improved, elastic binary: D_i1, Dp_i = plain IMM / w_12 (20 random mixtures, d = 2..4, random diameters)", &acc);
  PetscCall(ImmixCollisionDestroy(&mx));
  PetscCall(ImmixCollisionDestroy(&mi));
  PetscFunctionReturn(0);
}

/* tracer limit x1 = 0 of the improved model, systems of seed figs. 2 and 3: T_1/T finite at every
   mass ratio, the impurity's own eigenvalue lambda_own_1 below lambda (no crossing), and the
   heavy-impurity asymptote T_1/T -> t mu^3, t = (1 - alpha22^2)^2/(8 (1 + alpha12)^2) (sigma = 1;
   derivation in docs/collision_models.md), checked at mu = 1e4 (corrections O(1/mu)) */
static PetscErrorCode ImprovedTracer(void)
{
  ImmixCollision coll;
  const double   sys[2][4] = {{3, 0.8, 0.8, 0.8}, {2, 0.9, 0.6, 0.9}}; /* d, alpha11, alpha22, alpha12 */

  PetscFunctionBegin;
  PetscCall(ImmixCollisionCreate(PETSC_COMM_SELF, &coll));
  PetscCall(ImmixCollisionSetType(coll, IMMIX_COLLISION_MAXWELL_IMPROVED));
  for (int f = 0; f < 2; f++) {
    int    nbad = 0, nplain_ordered = 0, n = 0;
    double mingap = 1e300, tinf = pow(1 - sys[f][2] * sys[f][2], 2) / (8 * pow(1 + sys[f][3], 2));
    char   name[256];
    for (double lmu = -3; lmu <= 3.0001; lmu += 0.25) {
      ImmixMixture  mix;
      ImmixMultiHCS h, hp;
      PetscCall(ImmixMixtureSetValues(&mix, (PetscInt)sys[f][0], pow(10, lmu), 0, sys[f][1], sys[f][2], sys[f][3]));
      mix.ctx = ctx;
      PetscCall(ImmixCollisionHCS(coll, &mix, &h));
      PetscCall(ImmixMultiHCSCompute(&mix, &hp));
      n++;
      nplain_ordered += hp.ordered[0];
      if (!(PetscIsNormalReal(h.T[0]) && h.T[0] > 0) || h.ordered[0] || !(h.lambda_own[0] < h.lambda)) nbad++;
      mingap = PetscMin(mingap, (h.lambda - h.lambda_own[0]) / PetscAbsReal(h.lambda));
    }
    PetscCall(PetscSNPrintf(name, sizeof(name), "improved tracer (fig. %d system, d = %d): T_1/T finite, disordered, lambda_own_1 < lambda at 25 mass ratios 1e-3..1e3 (plain IMM: %d of them ordered; min (lambda - lambda_own_1)/|lambda| = %.2e)", f + 2, (int)sys[f][0], nplain_ordered, mingap));
    CheckTrue(name, nbad == 0 && nplain_ordered > 0);
    {
      ImmixMixture  mix;
      ImmixMultiHCS h;
      PetscCall(ImmixMixtureSetValues(&mix, (PetscInt)sys[f][0], 1e4, 0, sys[f][1], sys[f][2], sys[f][3]));
      mix.ctx = ctx;
      PetscCall(ImmixCollisionHCS(coll, &mix, &h));
      PetscCall(PetscSNPrintf(name, sizeof(name), "improved tracer (fig. %d system): heavy-impurity asymptote T_1/(T mu^3) at mu = 1e4", f + 2));
      CheckClose(name, h.T[0] / 1e12, tinf, 1e-3, 0);
    }
  }
  PetscCall(ImmixCollisionDestroy(&coll));
  PetscFunctionReturn(0);
}

static PetscErrorCode SetHS(void *c) { return ImmixCollisionSetType((ImmixCollision)c, IMMIX_COLLISION_HARD_SPHERES); }

/* improved Maxwellian T-ratio == IHS Maxwellian T-ratio (needs the hard_spheres type) */
static PetscErrorCode CrossHardSpheres(void)
{
  ImmixCollision hs, mi;
  PetscErrorCode err;
  Acc            acc = {0};

  PetscFunctionBegin;
  PetscCall(ImmixCollisionCreate(PETSC_COMM_SELF, &hs));
  PetscCall(Quiet(SetHS, hs, &err));
  if (err) {
    printf("SKIP improved Maxwell T_i/T == hard spheres (Maxwellian, -sonine_order 0): type hard_spheres not registered\n");
    PetscCall(ImmixCollisionDestroy(&hs));
    PetscFunctionReturn(0);
  }
  PetscCall(ImmixCollisionSetSonineOrder(hs, 0));
  PetscCall(ImmixCollisionCreate(PETSC_COMM_SELF, &mi));
  PetscCall(ImmixCollisionSetType(mi, IMMIX_COLLISION_MAXWELL_IMPROVED));
  for (int k = 0; k < 30; k++) {
    ImmixMixture  mix = WithDiameters(k % 2 ? RandomBinary() : RandomMixture(3 + k % 2, 2 + k % 3));
    ImmixMultiHCS a, b;
    PetscCall(ImmixCollisionHCS(mi, &mix, &a));
    PetscCall(ImmixCollisionHCS(hs, &mix, &b));
    AccAdd(&acc, a.lambda, b.lambda, 1e-10, 1e-13);
    for (PetscInt i = 0; i < mix.s; i++) AccAdd(&acc, a.T[i], b.T[i], 1e-10, 0);
  }
  AccCheck("improved Maxwell HCS (lambda, T_i/T) == hard spheres in the Maxwellian approximation (30 random mixtures)", &acc);
  PetscCall(ImmixCollisionDestroy(&mi));
  PetscCall(ImmixCollisionDestroy(&hs));
  PetscFunctionReturn(0);
}

int main(int argc, char **argv)
{
  setenv("PETSC_OPTIONS", "-malloc_debug", 0); /* PetscMallocGetCurrentUsage counts only with PETSc's tracing malloc */
  PetscCall(PetscInitialize(&argc, &argv, NULL, NULL));
  PetscCall(ImmixContextCreate(PETSC_COMM_SELF, &ctx));
  PetscCall(Registry());
  PetscCall(MaxwellIdentical());
  PetscCall(a2Check());
  PetscCall(TemperatureFormEqualsPressureForm());
  PetscCall(ImprovedHCS());
  PetscCall(ImprovedSymmetries());
  PetscCall(ImprovedDerivativesFD());
  PetscCall(ImprovedSingleGasTransport());
  PetscCall(ImprovedTracer());
  PetscCall(ImprovedElasticDiffusion());
  PetscCall(CrossHardSpheres());
  PetscCall(ImmixContextDestroy(&ctx));
  {
    int rc = CheckSummary("test_collision");
    PetscCall(PetscFinalize());
    return rc;
  }
}
