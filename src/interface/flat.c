/* The flat interface for other languages (include/immix/flat.h). */
#include <immix.h>
#include <immix/flat.h>
#include <string.h>

/* the error message of the last failure, per context (the handler's ctx argument) */
typedef struct {
  char message[512];
} FlatErrors;

static PetscErrorCode FlatErrorsDestroy(void *p)
{
  PetscFunctionBegin;
  PetscCall(PetscFree(p));
  PetscFunctionReturn(0);
}

static PetscErrorCode FlatErrorHandler(MPI_Comm comm, int line, const char *fun, const char *file, PetscErrorCode n, PetscErrorType p, const char *mess, void *hctx)
{
  FlatErrors *e = (FlatErrors *)hctx;
  if (p == PETSC_ERROR_INITIAL && e) PetscStrncpy(e->message, mess ? mess : "error", sizeof(e->message));
  return n;
}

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

int ImmixFlatFinalize(ImmixContext *ctx)
{
  PetscFunctionBegin;
  PetscCall(ImmixContextDestroy(ctx));
  PetscFunctionReturn(0);
}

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

static PetscErrorCode FlatHCS(ImmixContext ctx, int d, int s, const double m[], const double x[], const double a[], double out[])
{
  ImmixMixture mix;
  ImmixHCS     h;

  PetscFunctionBegin;
  PetscCall(FlatMixture(ctx, d, s, m, x, a, &mix));
  PetscCall(ImmixHCSCompute(&mix, &h));
  out[IMMIX_FLAT_HCS_LAMBDA] = h.lambda;
  out[IMMIX_FLAT_HCS_XI]     = h.xi;
  out[IMMIX_FLAT_HCS_FOURTH] = h.fourth_exists ? 1 : 0;
  for (int i = 0; i < s; i++) {
    out[IMMIX_FLAT_HCS_NSCALAR + i]         = h.p[i];
    out[IMMIX_FLAT_HCS_NSCALAR + s + i]     = mix.x[i] > 0 ? h.p[i] / mix.x[i] : (i == 0 ? h.p1_over_x1 : IMMIX_INF);
    out[IMMIX_FLAT_HCS_NSCALAR + 2 * s + i] = h.Lambda4[i];
  }
  PetscFunctionReturn(0);
}

int ImmixFlatHCS(ImmixContext ctx, int d, int s, const double m[], const double x[], const double a[], double out[])
{
  PetscErrorCode ierr;

  PetscFunctionBegin;
  PetscCall(FlatBegin(ctx));
  ierr = FlatHCS(ctx, d, s, m, x, a, out);
  PetscCall(PetscPopErrorHandler());
  return (int)ierr;
}

static PetscErrorCode FlatTransport(ImmixContext ctx, int d, int s, const double m[], const double x[], const double a[], double out[], int status[])
{
  ImmixMixture   mix;
  ImmixTransport t;

  PetscFunctionBegin;
  PetscCall(FlatMixture(ctx, d, s, m, x, a, &mix));
  PetscCall(ImmixMixtureCheckBinary(&mix, "ImmixFlatTransport"));
  PetscCall(ImmixTransportComputeDirect(&mix, IMMIX_CUMULANT_GAUSSIAN, &t));
  out[IMMIX_FLAT_TR_D]      = t.D;
  out[IMMIX_FLAT_TR_DP]     = t.Dp;
  out[IMMIX_FLAT_TR_DPRIME] = t.Dprime;
  out[IMMIX_FLAT_TR_ETA]    = t.eta;
  out[IMMIX_FLAT_TR_DPP]    = t.Dpp;
  out[IMMIX_FLAT_TR_L]      = t.L;
  out[IMMIX_FLAT_TR_KAPPA]  = t.kappa;
  status[0]                 = (int)t.mass_status;
  status[1]                 = (int)t.visc_status;
  status[2]                 = (int)t.heat_status;
  PetscFunctionReturn(0);
}

int ImmixFlatTransport(ImmixContext ctx, int d, int s, const double m[], const double x[], const double a[], double out[], int status[])
{
  PetscErrorCode ierr;

  PetscFunctionBegin;
  PetscCall(FlatBegin(ctx));
  ierr = FlatTransport(ctx, d, s, m, x, a, out, status);
  PetscCall(PetscPopErrorHandler());
  return (int)ierr;
}
