/* The flat interface for other languages (include/immix/flat.h). */
#include <immix.h>
#include <immix/flat.h>
#include <immix/enskog.h>
#include <immix/multi.h>
#include <immix/collision.h>
#include <immix/dsmc_multi.h>
#include <immix/spectrum.h>
#include <immix/spatial.h>
#include <string.h>
#include <math.h>

/* the flat layout has room for every hydrodynamic mode of the object */
typedef char FlatSpatialRoom[(IMMIX_FLAT_SPATIAL_MAXMODES >= IMMIX_SPATIAL_MAXHYDRO) ? 1 : -1];

/* the flat layer's state, kept in the context: the message of the last failure (the
   error handler's ctx argument) and one transport solver reused over all calls */
typedef struct {
  char                 message[512];
  ImmixTransportSolver tr;
  ImmixSpectrum        sp; /* created on the first spectrum call, reused */
} FlatErrors;

static PetscErrorCode FlatErrorsDestroy(void *p)
{
  FlatErrors *e = (FlatErrors *)p;

  PetscFunctionBegin;
  PetscCall(ImmixTransportSolverDestroy(&e->tr));
  PetscCall(ImmixSpectrumDestroy(&e->sp));
  PetscCall(PetscFree(p));
  PetscFunctionReturn(0);
}

static PetscErrorCode FlatErrorHandler(MPI_Comm comm, int line, const char *fun, const char *file, PetscErrorCode n, PetscErrorType p, const char *mess, void *hctx)
{
  FlatErrors *e = (FlatErrors *)hctx;
  if (p == PETSC_ERROR_INITIAL && e) PetscStrncpy(e->message, mess ? mess : "error", sizeof(e->message));
  return n;
}

/*@
   ImmixFlatInitialize - initialises PETSc/SLEPc (no command line) and creates a context for the flat interface

   Not collective

   Output Parameter:
.  ctx - an opaque handle; pass it to every ImmixFlat* call, free it with ImmixFlatFinalize()

   Notes:
   The context holds the message of the last failure (ImmixFlatLastError()) and the
   transport solver and spectrum object reused over the calls.  Returns a PETSc error code
   (0: ok), as every function of the flat interface.

.seealso: ImmixFlatFinalize(), ImmixFlatLastError(), ImmixInitialize()
@*/
int ImmixFlatInitialize(ImmixContext *ctx)
{
  FlatErrors *e;

  PetscFunctionBegin;
  PetscCall(ImmixInitialize(NULL, NULL, NULL, NULL));
  PetscCall(ImmixContextCreate(PETSC_COMM_SELF, ctx));
  PetscCall(PetscNew(&e));
  PetscCall(ImmixContextSetCache(*ctx, IMMIX_CACHE_ERRORS, e, FlatErrorsDestroy, NULL));
  PetscFunctionReturn(0);
}

/*@
   ImmixFlatFinalize - destroys a context of the flat interface and what it holds

   Not collective

   Input Parameter:
.  ctx - the context; set to NULL

.seealso: ImmixFlatInitialize()
@*/
int ImmixFlatFinalize(ImmixContext *ctx)
{
  PetscFunctionBegin;
  PetscCall(ImmixContextDestroy(ctx));
  PetscFunctionReturn(0);
}

/*@C
   ImmixFlatLastError - the one-line message of the last failed call on a context

   Not collective

   Input Parameter:
.  ctx - the context

   Notes:
   Returns "" if no call has failed since the last call began, or if the context was not
   created by ImmixFlatInitialize().  For the Many calls the message names the first
   failing point ("point i: ...").  The string is owned by the context.

.seealso: ImmixFlatInitialize(), ImmixFlatHCSMany()
@*/
const char *ImmixFlatLastError(ImmixContext ctx)
{
  void *e = NULL;
  if (ImmixContextGetCache(ctx, IMMIX_CACHE_ERRORS, &e) || !e) return "";
  return ((FlatErrors *)e)->message;
}

/* runs one computation with the context's error recorder as the PETSc error handler */
static PetscErrorCode FlatBegin(ImmixContext ctx)
{
  void *e;

  PetscFunctionBegin;
  PetscCall(ImmixContextGetCache(ctx, IMMIX_CACHE_ERRORS, &e));
  if (e) ((FlatErrors *)e)->message[0] = 0;
  PetscCall(PetscPushErrorHandler(FlatErrorHandler, e));
  PetscFunctionReturn(0);
}

static PetscErrorCode FlatMixture(ImmixContext ctx, int d, int s, const double m[], const double x[], const double a[], ImmixMixture *mix)
{
  PetscReal mm[IMMIX_MAXS], xx[IMMIX_MAXS], aa[IMMIX_MAXS * (IMMIX_MAXS + 1) / 2];

  PetscFunctionBegin;
  PetscCheck(s >= 1 && s <= IMMIX_MAXS, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "number of species s = %d must be in [1, %d]", s, IMMIX_MAXS);
  for (int i = 0; i < s; i++) {
    mm[i] = m[i];
    xx[i] = x[i];
  }
  for (int k = 0; k < s * (s + 1) / 2; k++) aa[k] = a[k];
  PetscCall(ImmixMixtureSetSpecies(mix, d, s, mm, xx, aa));
  PetscCall(ImmixMixtureSetContext(mix, ctx));
  PetscFunctionReturn(0);
}

/* a collision model by name (NULL: none, the plain IMM path) */
static PetscErrorCode FlatModel(const char model[], ImmixCollision *coll)
{
  PetscFunctionBegin;
  *coll = NULL;
  if (!model) PetscFunctionReturn(0);
  PetscCall(ImmixCollisionCreate(PETSC_COMM_SELF, coll));
  PetscCall(ImmixCollisionSetType(*coll, model));
  PetscFunctionReturn(0);
}

/* the diameters sigma[s] of the mixture */
static PetscErrorCode FlatDiameters(const double sigma[], ImmixMixture *mix)
{
  PetscReal sg[IMMIX_MAXS];

  PetscFunctionBegin;
  for (PetscInt i = 0; i < mix->s; i++) sg[i] = sigma[i];
  PetscCall(ImmixMixtureSetDiameters(mix, sg));
  PetscFunctionReturn(0);
}

/* one HCS point with the model coll (NULL: the plain IMM), diameters sigma (NULL: equal) */
static PetscErrorCode FlatHCSPoint(ImmixContext ctx, ImmixCollision coll, int d, int s, const double m[], const double x[], const double a[], const double sigma[], double out[])
{
  ImmixMixture  mix;
  ImmixMultiHCS h;

  PetscFunctionBegin;
  PetscCall(FlatMixture(ctx, d, s, m, x, a, &mix));
  if (sigma) PetscCall(FlatDiameters(sigma, &mix));
  if (coll) PetscCall(ImmixCollisionHCS(coll, &mix, &h));
  else PetscCall(ImmixMultiHCSCompute(&mix, &h));
  out[IMMIX_FLAT_HCS_LAMBDA] = h.lambda;
  out[IMMIX_FLAT_HCS_XI]     = h.xi;
  out[IMMIX_FLAT_HCS_FOURTH] = h.fourth_exists ? 1 : 0;
  for (int i = 0; i < s; i++) {
    out[IMMIX_FLAT_HCS_NSCALAR + i]         = h.p[i];
    out[IMMIX_FLAT_HCS_NSCALAR + s + i]     = h.T[i];
    out[IMMIX_FLAT_HCS_NSCALAR + 2 * s + i] = h.fourth_exists ? h.Lambda4[i] : IMMIX_INF;
  }
  PetscFunctionReturn(0);
}

static PetscErrorCode FlatHCS(ImmixContext ctx, const char model[], int d, int s, const double m[], const double x[], const double a[], const double sigma[], double out[])
{
  ImmixCollision coll;
  PetscErrorCode ierr;

  PetscFunctionBegin;
  PetscCall(FlatModel(model, &coll));
  ierr = FlatHCSPoint(ctx, coll, d, s, m, x, a, sigma, out);
  PetscCall(ImmixCollisionDestroy(&coll));
  PetscCall(ierr);
  PetscFunctionReturn(0);
}

/*@
   ImmixFlatHCS - the homogeneous cooling state of the plain IMM, with plain arrays

   Not collective

   Input Parameters:
+  ctx - the context (ImmixFlatInitialize())
.  d - the dimension
.  s - the number of species, 1..IMMIX_MAXS
.  m - masses, length s (any unit; rescaled to m_s = 1)
.  x - mole fractions, length s (sum 1)
-  alpha_upper - restitution coefficients a11, a12, ..., a1s, a22, ..., length s (s+1)/2

   Output Parameter:
.  out - IMMIX_FLAT_HCS_NSCALAR + 3 s doubles: lambda (T ∝ exp(lambda tau)), xi, 1 if the
         steady fourth moments exist (else 0), then p_i* (s), T_i/T (s), Lambda4_i (s; +inf
         where the fourth moments do not exist); units n = T = m_s = nu = 1

   Notes:
   The exact Perron state (ImmixMultiHCSCompute(), docs/multicomponent.md M.2-M.3).  Returns
   the error code (0: ok); the message is ImmixFlatLastError().

.seealso: ImmixFlatHCSModel(), ImmixFlatHCSMany(), ImmixHCSSolverSolve()
@*/
int ImmixFlatHCS(ImmixContext ctx, int d, int s, const double m[], const double x[], const double a[], double out[])
{
  PetscErrorCode ierr;

  PetscFunctionBegin;
  PetscCall(FlatBegin(ctx));
  ierr = FlatHCS(ctx, NULL, d, s, m, x, a, NULL, out);
  PetscCall(PetscPopErrorHandler());
  return (int)ierr;
}

/*@C
   ImmixFlatHCSModel - the homogeneous cooling state of a mixture under a collision model given by name

   Not collective

   Input Parameters:
+  ctx, d, s, m, x, alpha_upper - as in ImmixFlatHCS()
.  model - "maxwell", "maxwell_improved", "hard_spheres", ... (docs/collision_models.md);
           NULL: the plain IMM
-  sigma - diameters, length s (NULL: equal)

   Output Parameter:
.  out - as in ImmixFlatHCS(); the time unit of the hard-sphere-based models is 1/nu_HS

   Notes:
   ImmixCollisionHCS() of a model created for the call.  Returns the error code (0: ok).

.seealso: ImmixFlatHCS(), ImmixCollisionHCS()
@*/
int ImmixFlatHCSModel(ImmixContext ctx, const char model[], int d, int s, const double m[], const double x[], const double a[], const double sigma[], double out[])
{
  PetscErrorCode ierr;

  PetscFunctionBegin;
  PetscCall(FlatBegin(ctx));
  ierr = FlatHCS(ctx, model, d, s, m, x, a, sigma, out);
  PetscCall(PetscPopErrorHandler());
  return (int)ierr;
}

/*@
   ImmixFlatTransportSize - the number of doubles of one transport point of s species

   Not collective

   Input Parameter:
.  s - the number of species

   Notes:
   The layout: D_ij (s x (s-1), row-major), Dp_i (s), DT_i (s), eta, eta_i (s), Dpp_j (s-1),
   L, kappa, kappa_i (s) (immix/multi.h, docs/multicomponent.md).

.seealso: ImmixFlatTransport()
@*/
int ImmixFlatTransportSize(int s)
{
  return s * (s - 1) + 2 * s + 1 + s + (s - 1) + 2 + s;
}

/* one transport point with the model coll (NULL: the plain IMM with the context's solver) */
static PetscErrorCode FlatTransportPoint(ImmixContext ctx, ImmixCollision coll, int d, int s, const double m[], const double x[], const double a[], const double sigma[], double out[], int status[])
{
  ImmixMixture           mix;
  FlatErrors            *e;
  ImmixMultiCoefficients c;
  int                    k = 0;

  PetscFunctionBegin;
  PetscCall(FlatMixture(ctx, d, s, m, x, a, &mix));
  if (sigma) PetscCall(FlatDiameters(sigma, &mix));
  PetscCall(ImmixContextGetCache(ctx, IMMIX_CACHE_ERRORS, (void **)&e));
  PetscCheck(e, PETSC_COMM_SELF, PETSC_ERR_ARG_WRONGSTATE, "context not created by ImmixFlatInitialize");
  if (coll) PetscCall(ImmixCollisionTransport(coll, &mix, &c));
  else {
    if (!e->tr) PetscCall(ImmixTransportSolverCreate(PETSC_COMM_SELF, &e->tr));
    PetscCall(ImmixTransportSolverSolve(e->tr, &mix));
    PetscCall(ImmixTransportSolverGetCoefficients(e->tr, &c));
  }
  for (int i = 0; i < s; i++)
    for (int j = 0; j < s - 1; j++) out[k++] = c.D[i][j];
  for (int i = 0; i < s; i++) out[k++] = c.Dp[i];
  for (int i = 0; i < s; i++) out[k++] = c.DT[i];
  out[k++] = c.eta;
  for (int i = 0; i < s; i++) out[k++] = c.eta_i[i];
  for (int j = 0; j < s - 1; j++) out[k++] = c.Dpp[j];
  out[k++] = c.L;
  out[k++] = c.kappa;
  for (int i = 0; i < s; i++) out[k++] = c.kappa_i[i];
  status[0] = (int)c.mass_status;
  status[1] = (int)c.visc_status;
  status[2] = (int)c.heat_status;
  PetscFunctionReturn(0);
}

static PetscErrorCode FlatTransport(ImmixContext ctx, const char model[], int d, int s, const double m[], const double x[], const double a[], const double sigma[], double out[], int status[])
{
  ImmixCollision coll;
  PetscErrorCode ierr;

  PetscFunctionBegin;
  PetscCall(FlatModel(model, &coll));
  ierr = FlatTransportPoint(ctx, coll, d, s, m, x, a, sigma, out, status);
  PetscCall(ImmixCollisionDestroy(&coll));
  PetscCall(ierr);
  PetscFunctionReturn(0);
}

/*@
   ImmixFlatTransport - the Navier-Stokes coefficients of the plain IMM, with plain arrays

   Not collective

   Input Parameters:
.  ctx, d, s, m, x, alpha_upper - as in ImmixFlatHCS()

   Output Parameters:
+  out - ImmixFlatTransportSize(s) doubles in its layout; +inf where a coefficient diverges;
         units n = T = m_s = nu = 1
-  status - 3 ints: mass, viscosity, heat system (0 ok, 1 diverges, 2 does not exist, as
            ImmixCoefStatus)

   Notes:
   Solved by the ImmixTransportSolver kept in the context (created on the first call).
   Returns the error code (0: ok).

.seealso: ImmixFlatTransportModel(), ImmixFlatTransportMany(), ImmixTransportSolverSolve()
@*/
int ImmixFlatTransport(ImmixContext ctx, int d, int s, const double m[], const double x[], const double a[], double out[], int status[])
{
  PetscErrorCode ierr;

  PetscFunctionBegin;
  PetscCall(FlatBegin(ctx));
  ierr = FlatTransport(ctx, NULL, d, s, m, x, a, NULL, out, status);
  PetscCall(PetscPopErrorHandler());
  return (int)ierr;
}

/*@C
   ImmixFlatTransportModel - the Navier-Stokes coefficients under a collision model given by name

   Not collective

   Input Parameters:
+  ctx, d, s, m, x, alpha_upper - as in ImmixFlatHCS()
.  model - the model's name (NULL: the plain IMM with the context's solver)
-  sigma - diameters, length s (NULL: equal)

   Output Parameters:
.  out, status - as in ImmixFlatTransport(); time unit 1/nu_HS for the hard-sphere-based models

   Notes:
   ImmixCollisionTransport() of a model created for the call.  Returns the error code.

.seealso: ImmixFlatTransport(), ImmixCollisionTransport()
@*/
int ImmixFlatTransportModel(ImmixContext ctx, const char model[], int d, int s, const double m[], const double x[], const double a[], const double sigma[], double out[], int status[])
{
  PetscErrorCode ierr;

  PetscFunctionBegin;
  PetscCall(FlatBegin(ctx));
  ierr = FlatTransport(ctx, model, d, s, m, x, a, sigma, out, status);
  PetscCall(PetscPopErrorHandler());
  return (int)ierr;
}

/* ---- many state points in one call (the bindings' vectorised path): one model object and
   one transport solver for all of them; point i reads m + i s, x + i s, a + i s(s+1)/2,
   sigma + i s and writes out + i (size of one point); err[i] its error code (0: ok); the
   call returns the first point's error (0 if none), the message naming that point ---- */
/* the context's message buffer (NULL if the context has none) */
static char *FlatMessage(ImmixContext ctx)
{
  void *e = NULL;
  if (ImmixContextGetCache(ctx, IMMIX_CACHE_ERRORS, &e) || !e) return NULL;
  return ((FlatErrors *)e)->message;
}

/* after point i failed: the first failure's message, "point i: ...", kept in first[] */
static void FlatFirstFailure(ImmixContext ctx, int i, char first[], size_t len)
{
  const char *msg = FlatMessage(ctx);
  if (!first[0]) PetscSNPrintf(first, len, "point %d: %s", i, msg ? msg : "error");
}

#define FLAT_MANY(POINT_CALL) \
  do { \
    ImmixCollision coll = NULL; \
    PetscErrorCode ierr, firsterr = 0; \
    char           first[512] = ""; \
    PetscCall(FlatBegin(ctx)); \
    ierr = FlatModel(model, &coll); \
    for (int i = 0; i < n && !ierr; i++) { \
      err[i] = (int)(POINT_CALL); \
      if (err[i] && !firsterr) { \
        firsterr = err[i]; \
        FlatFirstFailure(ctx, i, first, sizeof(first)); \
      } \
    } \
    if (coll) ImmixCollisionDestroy(&coll); \
    PetscCall(PetscPopErrorHandler()); \
    if (first[0] && FlatMessage(ctx)) PetscStrncpy(FlatMessage(ctx), first, 512); \
    return (int)(ierr ? ierr : firsterr); \
  } while (0)

/*@C
   ImmixFlatHCSMany - the HCS of n state points in one call, one model object for all

   Not collective

   Input Parameters:
+  ctx, d, s - as in ImmixFlatHCS(); s and the model are common to all points
.  model - the model's name (NULL: the plain IMM)
.  n - the number of points
.  m, x - point i at m + i s, x + i s
.  alpha_upper - point i at alpha_upper + i s(s+1)/2
-  sigma - point i at sigma + i s (NULL: equal diameters)

   Output Parameters:
+  out - point i at out + i (IMMIX_FLAT_HCS_NSCALAR + 3 s), layout of ImmixFlatHCS()
-  err - the error code of each point (0: ok; a failed point's outputs are not defined)

   Notes:
   Returns the first failing point's code (0: every point ok); ImmixFlatLastError() names
   that point ("point i: ...").  A model name that does not exist fails the call before any
   point.

.seealso: ImmixFlatHCS(), ImmixFlatTransportMany()
@*/
int ImmixFlatHCSMany(ImmixContext ctx, const char model[], int d, int s, int n, const double m[], const double x[], const double a[], const double sigma[], double out[], int err[])
{
  const int na = s * (s + 1) / 2, no = IMMIX_FLAT_HCS_NSCALAR + 3 * s;

  PetscFunctionBegin;
  FLAT_MANY(FlatHCSPoint(ctx, coll, d, s, m + (size_t)i * s, x + (size_t)i * s, a + (size_t)i * na, sigma ? sigma + (size_t)i * s : NULL, out + (size_t)i * no));
}

/*@C
   ImmixFlatTransportMany - the Navier-Stokes coefficients of n state points in one call

   Not collective

   Input Parameters:
.  ctx, model, d, s, n, m, x, alpha_upper, sigma - as in ImmixFlatHCSMany()

   Output Parameters:
+  out - point i at out + i ImmixFlatTransportSize(s), layout of ImmixFlatTransport()
.  status - point i at status + 3 i
-  err - the error code of each point

   Notes:
   One model object (or, for model NULL, the context's transport solver) for all points.
   Returns the first failing point's code; ImmixFlatLastError() names that point.

.seealso: ImmixFlatTransport(), ImmixFlatHCSMany()
@*/
int ImmixFlatTransportMany(ImmixContext ctx, const char model[], int d, int s, int n, const double m[], const double x[], const double a[], const double sigma[], double out[], int status[], int err[])
{
  const int na = s * (s + 1) / 2, no = ImmixFlatTransportSize(s);

  PetscFunctionBegin;
  FLAT_MANY(FlatTransportPoint(ctx, coll, d, s, m + (size_t)i * s, x + (size_t)i * s, a + (size_t)i * na, sigma ? sigma + (size_t)i * s : NULL, out + (size_t)i * no, status + (size_t)i * 3));
}

/* ---- the homogeneous DSMC of s species (immix/dsmc_multi.h ImmixDSMCMultiRun) ---- */
static PetscErrorCode FlatDSMC(ImmixContext ctx, const char model[], int d, int s, const double m[], const double x[], const double a[], const double sigma[], int N, int replicas, double tau_equil, double tau_sample, unsigned long seed, double out[])
{
  ImmixMixture         mix;
  ImmixCollision       coll;
  ImmixDSMCMultiParams par;
  ImmixDSMCMultiStats  st;
  PetscErrorCode       ierr = 0;

  PetscFunctionBegin;
  PetscCall(FlatMixture(ctx, d, s, m, x, a, &mix));
  if (sigma) PetscCall(FlatDiameters(sigma, &mix));
  PetscCall(ImmixDSMCMultiParamsSetDefaults(&par));
  par.N = N, par.replicas = replicas, par.tau_equil = tau_equil, par.tau_sample = tau_sample, par.seed = seed;
  PetscCall(FlatModel(model, &coll));
  if (coll) ierr = ImmixCollisionGetDSMCKernel(coll, &par.kernel);
  PetscCall(ImmixCollisionDestroy(&coll));
  PetscCall(ierr);
  PetscCall(ImmixDSMCMultiRun(&mix, &par, &st));
  out[IMMIX_FLAT_DSMC_LAMBDA]     = st.lambda;
  out[IMMIX_FLAT_DSMC_LAMBDA_ERR] = st.lambda_err;
  out[IMMIX_FLAT_DSMC_RATE]       = st.rate;
  out[IMMIX_FLAT_DSMC_RATE_ERR]   = st.rate_err;
  out[IMMIX_FLAT_DSMC_SPEED]      = st.collisions_per_second;
  for (int k = 0; k < s; k++) {
    double *o = out + IMMIX_FLAT_DSMC_NSCALAR + 7 * k;
    o[0] = (double)st.Nk[k], o[1] = st.T[k], o[2] = st.T_err[k], o[3] = st.Lambda4[k], o[4] = st.Lambda4_err[k], o[5] = st.a2[k], o[6] = st.a2_err[k];
  }
  PetscFunctionReturn(0);
}

/*@C
   ImmixFlatDSMC - the homogeneous DSMC of s species, with plain arrays

   Not collective

   Input Parameters:
+  ctx, d, s, m, x, alpha_upper - as in ImmixFlatHCS()
.  model - NULL or "maxwell" (pair rate independent of the velocities) or "hard_spheres"
.  sigma - diameters, length s (NULL: equal)
.  N - the number of particles
.  replicas - the number of replicas (>= 2), seeds seed + r
.  tau_equil - collisions per particle before sampling
.  tau_sample - collisions per particle sampled
-  seed - the base seed

   Output Parameter:
.  out - IMMIX_FLAT_DSMC_NSCALAR + 7 s doubles: lambda = d ln T/d tau and its error,
         collisions per particle per tau and its error, collisions per wall-clock second,
         then per species N_k, T_k/T, its error, Lambda4_k, its error, a2_k, its error
         (errors over the replicas)

   Notes:
   ImmixDSMCMultiRun() with the model's DSMC kernel (ImmixCollisionGetDSMCKernel()).
   Returns the error code (0: ok); a model without a DSMC kernel is an error.

.seealso: ImmixDSMCMultiRun(), ImmixFlatHCSModel()
@*/
int ImmixFlatDSMC(ImmixContext ctx, const char model[], int d, int s, const double m[], const double x[], const double a[], const double sigma[], int N, int replicas, double tau_equil, double tau_sample, unsigned long seed, double out[])
{
  PetscErrorCode ierr;

  PetscFunctionBegin;
  PetscCall(FlatBegin(ctx));
  ierr = FlatDSMC(ctx, model, d, s, m, x, a, sigma, N, replicas, tau_equil, tau_sample, seed, out);
  PetscCall(PetscPopErrorHandler());
  return (int)ierr;
}

/* ---- the spectrum of the linearised homogeneous operator (immix/spectrum.h) ---- */
static PetscErrorCode FlatSpectrum(ImmixContext ctx, int d, int s, const double m[], const double x[], const double a[], int degree, int maxmodes, int *nmodes, double re[], double im[], int info[])
{
  ImmixMixture     mix;
  FlatErrors      *e;
  const ImmixMode *md;
  PetscInt         nm;

  PetscFunctionBegin;
  PetscCall(FlatMixture(ctx, d, s, m, x, a, &mix));
  PetscCall(ImmixContextGetCache(ctx, IMMIX_CACHE_ERRORS, (void **)&e));
  PetscCheck(e, PETSC_COMM_SELF, PETSC_ERR_ARG_WRONGSTATE, "context not created by ImmixFlatInitialize");
  if (!e->sp) PetscCall(ImmixSpectrumCreate(PETSC_COMM_SELF, &e->sp));
  PetscCall(ImmixSpectrumSetDegree(e->sp, degree));
  PetscCall(ImmixSpectrumCompute(e->sp, &mix));
  PetscCall(ImmixSpectrumGetModes(e->sp, &nm, &md));
  PetscCheck(nm <= maxmodes, PETSC_COMM_SELF, PETSC_ERR_ARG_SIZ, "spectrum: %" PetscInt_FMT " modes, room for %d (ImmixFlatSpectrumSize)", nm, maxmodes);
  *nmodes = (int)nm;
  for (PetscInt r = 0; r < nm; r++) {
    re[r]           = md[r].re;
    im[r]           = md[r].im;
    info[4 * r]     = (int)md[r].degree;
    info[4 * r + 1] = (int)md[r].ell;
    info[4 * r + 2] = md[r].hydrodynamic ? 1 : 0;
    info[4 * r + 3] = (int)md[r].multiplicity;
  }
  PetscFunctionReturn(0);
}

/*@
   ImmixFlatSpectrumSize - room for the modes of ImmixFlatSpectrum(): s (q/2 + 1) per degree q <= degree

   Not collective

   Input Parameters:
+  s - the number of species
-  degree - the truncation degree

   Notes:
   The count of the block assembly in d >= 2 (s modes per block (q, ell)); an upper bound
   for d = 1.

.seealso: ImmixFlatSpectrum()
@*/
int ImmixFlatSpectrumSize(int s, int degree)
{
  /* the block assembly: s modes per (q, ell) block, q = 0..N, ell = q mod 2 .. q in steps of 2 */
  int n = 0;
  for (int q = 0; q <= degree; q++) n += s * (q / 2 + 1);
  return n;
}

/*@
   ImmixFlatSpectrum - the spectrum of the linearised homogeneous operator of the plain IMM, with plain arrays

   Not collective

   Input Parameters:
+  ctx, d, s, m, x, alpha_upper - as in ImmixFlatHCS()
.  degree - moments of degree <= degree
-  maxmodes - the room of re, im and info/4 (>= ImmixFlatSpectrumSize(s, degree))

   Output Parameters:
+  nmodes - the number of modes
.  re, im - the eigenvalues, units nu
-  info - per mode r: info[4 r] the degree q, info[4 r + 1] the sector ell, info[4 r + 2] 1 if
          hydrodynamic (0 kinetic), info[4 r + 3] the multiplicity

   Notes:
   The ImmixSpectrum kept in the context (block assembly, Sonine basis).  Returns the error
   code; PETSC_ERR_ARG_SIZ if there are more modes than maxmodes.

.seealso: ImmixSpectrumCompute(), ImmixFlatSpectrumSize()
@*/
int ImmixFlatSpectrum(ImmixContext ctx, int d, int s, const double m[], const double x[], const double a[], int degree, int maxmodes, int *nmodes, double re[], double im[], int info[])
{
  PetscErrorCode ierr;

  PetscFunctionBegin;
  PetscCall(FlatBegin(ctx));
  ierr = FlatSpectrum(ctx, d, s, m, x, a, degree, maxmodes, nmodes, re, im, info);
  PetscCall(PetscPopErrorHandler());
  return (int)ierr;
}

/* the hydrodynamic modes of ImmixSpatialHydroModes() in the flat layout */
static PetscErrorCode FlatSpatial(ImmixContext ctx, int d, int s, const double m[], const double x[], const double a[], int degree, int sector, int nk, const double k[], int nmodes[], int code[], double out[])
{
  static const char *const names[] = {"diffusion", "density", "momentum", "temperature", "shear"};
  ImmixMixture       mix;
  ImmixSpatial       sp = NULL;
  ImmixSpatialHydro *hm = NULL;
  PetscReal         *kk = NULL;
  PetscErrorCode     ierr;

  PetscFunctionBegin;
  PetscCheck(sector == IMMIX_SPATIAL_LONGITUDINAL || sector == IMMIX_SPATIAL_TRANSVERSE, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "spatial modes: sector %d must be 0 (longitudinal) or 1 (transverse); the full sector has no labelled modes", sector);
  PetscCheck(nk >= 1, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "spatial modes: number of wave numbers %d must be >= 1", nk);
  for (int j = 0; j < nk; j++) PetscCheck(k[j] >= 0 && PetscIsNormalReal(k[j] + 1) && (j == 0 || k[j] > k[j - 1]), PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "spatial modes: wave numbers must be finite, >= 0 and increasing (k[%d] = %g)", j, k[j]);
  PetscCall(FlatMixture(ctx, d, s, m, x, a, &mix));
  PetscCall(PetscMalloc2(nk, &hm, nk, &kk));
  for (int j = 0; j < nk; j++) kk[j] = k[j];
  ierr = ImmixSpatialCreate(PETSC_COMM_SELF, &sp);
  if (!ierr) ierr = ImmixSpatialSetDegree(sp, degree);
  if (!ierr) ierr = ImmixSpatialSetSector(sp, (ImmixSpatialSector)sector);
  if (!ierr) ierr = ImmixSpatialSetState(sp, &mix);
  if (!ierr) ierr = ImmixSpatialHydroModes(sp, nk, kk, hm);
  for (int j = 0; !ierr && j < nk; j++) {
    nmodes[j] = (int)hm[j].n;
    for (PetscInt h = 0; h < hm[j].n; h++) {
      double *v = out + ((size_t)j * IMMIX_FLAT_SPATIAL_MAXMODES + (size_t)h) * IMMIX_FLAT_SPATIAL_NVALUES;
      int     c = -1;
      for (int q = 0; q < 5; q++)
        if (!strcmp(hm[j].name[h], names[q])) c = q;
      code[j * IMMIX_FLAT_SPATIAL_MAXMODES + h] = c;
      v[IMMIX_FLAT_SPATIAL_RE]    = hm[j].re[h];
      v[IMMIX_FLAT_SPATIAL_IM]    = hm[j].im[h];
      v[IMMIX_FLAT_SPATIAL_S0]    = hm[j].s0[h];
      v[IMMIX_FLAT_SPATIAL_NS_RE] = hm[j].has_ns ? hm[j].ns_re[h] : NAN;
      v[IMMIX_FLAT_SPATIAL_NS_IM] = hm[j].has_ns ? hm[j].ns_im[h] : NAN;
    }
  }
  PetscCall(ImmixSpatialDestroy(&sp)); /* also on the error path */
  PetscCall(PetscFree2(hm, kk));
  PetscCall(ierr);
  PetscFunctionReturn(0);
}

/*@C
   ImmixFlatSpatialModes - the hydrodynamic modes of the linearised Boltzmann hierarchy at wave
   numbers k (docs/spatial.md) with their Navier-Stokes prediction, for the bindings
   (python/immix: immix.spatial)

   Not collective

   Input Parameters:
+  ctx, d, s, m, x, alpha_upper - as in ImmixFlatHCS() (the plain IMM)
.  degree - truncation: moments of degree <= degree (1..14)
.  sector - 0 longitudinal (diffusion, density, temperature, momentum), 1 transverse (shear)
.  nk - number of wave numbers
-  k - the wave numbers k l, increasing, >= 0 (units of the inverse mean free path, as
       `immix spatial`)

   Output Parameters:
+  nmodes - per wave number, the number of modes (<= IMMIX_FLAT_SPATIAL_MAXMODES)
.  code - code[j IMMIX_FLAT_SPATIAL_MAXMODES + h]: 0 diffusion, 1 density, 2 momentum,
          3 temperature, 4 shear (the label followed from k = 0)
-  out - out[(j IMMIX_FLAT_SPATIAL_MAXMODES + h) IMMIX_FLAT_SPATIAL_NVALUES + q], q one of
         IMMIX_FLAT_SPATIAL_RE ... NS_IM (units nu; NS_RE and NS_IM are NaN where the
         Navier-Stokes prediction is not available, e.g. a diverging coefficient)

   Notes:
   The rows of `immix spatial -spatial_table hydro`: the same object (ImmixSpatial) and the same
   continuation from k = 0.

   Errors: PETSC_ERR_USER_INPUT for a bad sector, degree, or wave numbers not increasing

.seealso: ImmixSpatialHydroModes(), ImmixFlatSpectrum()
@*/
int ImmixFlatSpatialModes(ImmixContext ctx, int d, int s, const double m[], const double x[], const double a[], int degree, int sector, int nk, const double k[], int nmodes[], int code[], double out[])
{
  PetscErrorCode ierr;

  PetscFunctionBegin;
  PetscCall(FlatBegin(ctx));
  ierr = FlatSpatial(ctx, d, s, m, x, a, degree, sector, nk, k, nmodes, code, out);
  PetscCall(PetscPopErrorHandler());
  return (int)ierr;
}

static PetscErrorCode FlatEnskog(int s, const double sigma[], const double rho_s[], const double a[], int ncell, const double phi[], const double T[], double out[])
{
  ImmixEnskogClosure cl;
  ImmixEnskogSI      o[64];
  const int          w = IMMIX_FLAT_ENSKOG_NSCALAR + 2 * s;

  PetscFunctionBegin;
  PetscCheck(s >= 1 && s <= IMMIX_MAXS, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "number of species s = %d must be in [1, %d]", s, IMMIX_MAXS);
  PetscCheck(ncell >= 0, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "number of cells %d must be >= 0", ncell);
  PetscCall(ImmixEnskogClosureSetUp(&cl, s, sigma, rho_s, a));
  for (int c0 = 0; c0 < ncell; c0 += 64) { /* blocks of 64 cells: no allocation */
    const int nb = ncell - c0 < 64 ? ncell - c0 : 64;
    PetscCall(ImmixEnskogClosureEvaluate(&cl, nb, phi + (size_t)c0 * s, T + c0, o));
    for (int c = 0; c < nb; c++) {
      double *v = out + (size_t)(c0 + c) * w;
      v[IMMIX_FLAT_ENSKOG_P]      = o[c].p;
      v[IMMIX_FLAT_ENSKOG_ETA]    = o[c].eta;
      v[IMMIX_FLAT_ENSKOG_BULK]   = o[c].bulk;
      v[IMMIX_FLAT_ENSKOG_LAMBDA] = o[c].lambda;
      v[IMMIX_FLAT_ENSKOG_ZETA0]  = o[c].zeta0;
      v[IMMIX_FLAT_ENSKOG_ZETAU]  = o[c].zetaU;
      for (int i = 0; i < s; i++) v[IMMIX_FLAT_ENSKOG_NSCALAR + i] = o[c].DT[i], v[IMMIX_FLAT_ENSKOG_NSCALAR + s + i] = o[c].T[i];
    }
  }
  PetscFunctionReturn(0);
}

/*@C
   ImmixFlatEnskogClosure - the Enskog (GHD, first Sonine, d = 3) closure of ncell cells in SI
   units, for the bindings (python/immix: immix.enskog_closure)

   Not collective

   Input Parameters:
+  ctx - the context of ImmixFlatInitialize()
.  s - number of solid species
.  sigma, rho_s - diameters [m] and material densities [kg/m^3] (s each)
.  alpha_upper - restitution coefficients, upper triangle row by row
.  ncell - number of cells
.  phi - volume fractions, cell-major phi[cell s + i]
-  T - granular temperature per cell [J]

   Output Parameter:
.  out - ncell (IMMIX_FLAT_ENSKOG_NSCALAR + 2 s) doubles: p, eta, bulk, lambda, zeta0, zeta_U,
         then D^T_i and T_i per cell (immix/flat.h)

   Notes:
   Calls ImmixEnskogClosureEvaluate() on blocks of 64 cells (no allocation); returns the PETSc
   error code of the first bad input, with the message in ImmixFlatLastError().

.seealso: ImmixEnskogClosureEvaluate(), ImmixEnskogClosureSetUp()
@*/
int ImmixFlatEnskogClosure(ImmixContext ctx, int s, const double sigma[], const double rho_s[], const double alpha_upper[], int ncell, const double phi[], const double T[], double out[])
{
  PetscErrorCode ierr;

  PetscFunctionBegin;
  PetscCall(FlatBegin(ctx));
  ierr = FlatEnskog(s, sigma, rho_s, alpha_upper, ncell, phi, T, out);
  PetscCall(PetscPopErrorHandler());
  return (int)ierr;
}
