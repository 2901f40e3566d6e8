/* One-parameter sweeps, linear or logarithmic. */
#include "sweep.h"
#include "app.h"
#include <immix/options.h>
#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* a parameter name (checked against the mixture by ImmixMixtureSetParameter at the first
   point, before any output); default mu */
static PetscErrorCode ParameterOption(PetscOptionItems *PetscOptionsObject, const char opt[], const char text[], const char names[], char value[], size_t len, PetscBool *set)
{
  char help[256];

  PetscFunctionBegin;
  PetscCall(PetscSNPrintf(help, sizeof(help), "%s: %s", text, names));
  PetscCall(PetscStrncpy(value, "mu", len));
  PetscCall(PetscOptionsString(opt, help, NULL, value, value, len, set));
  PetscCheck(!*set || value[0], PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "option %s needs a parameter name: %s", opt, names);
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixSweepSetFromOptions(ImmixSweep *s)
{
  PetscBool   set;
  const char *names = "mu, x1, alpha, alpha11, alpha22, alpha12, phi (packing fraction, hard spheres); per species m_i, x_i, sigma_i (i < s; in units of m_s, sigma_s), alpha_ij";

  PetscFunctionBegin;
  PetscCall(PetscMemzero(s, sizeof(*s)));
  s->min = 0.1;
  s->max = 10;
  s->n   = 50;
  PetscOptionsBegin(PETSC_COMM_WORLD, NULL, "Parameter sweep", NULL);
  PetscCall(ParameterOption(PetscOptionsObject, "-sweep", "Parameter to sweep", names, s->param, sizeof(s->param), &s->active));
  PetscCall(ImmixOptionsRealMacro("-sweep_min", "First value of the swept parameter", -PETSC_MAX_REAL, PETSC_FALSE, PETSC_MAX_REAL, &s->min, NULL));
  PetscCall(ImmixOptionsRealMacro("-sweep_max", "Last value of the swept parameter", -PETSC_MAX_REAL, PETSC_FALSE, PETSC_MAX_REAL, &s->max, NULL));
  PetscCall(ImmixOptionsIntMacro("-sweep_n", "Number of sweep points", 1, 10000000, &s->n, NULL));
  PetscCall(PetscOptionsBool("-sweep_log", "Logarithmic spacing", NULL, s->log, &s->log, &set));
  {
    PetscCall(ParameterOption(PetscOptionsObject, "-series", "Second parameter: repeat the sweep for each of -series_values", names, s->series_param, sizeof(s->series_param), &s->series));
  }
  { /* checked here for a one-line error naming the option (PETSc's names neither it nor the limit) */
    const char *raw = NULL;
    PetscBool   given;
    PetscCall(PetscOptionsFindPair(NULL, NULL, "-series_values", &raw, &given));
    if (given) {
      PetscInt    count = 0;
      const char *p     = raw ? raw : "";
      PetscCheck(raw && raw[0], PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "option -series_values needs comma-separated numbers v1,v2,... (at most 64)");
      while (1) {
        char  *end;
        double v;
        size_t len = strcspn(p, ",");
        errno      = 0;
        v          = strtod(p, &end);
        PetscCheck(!(len > 0 && end == p + len && errno == ERANGE && fabs(v) < DBL_MIN), PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "option -series_values: %.*s is below the smallest normal double (%g): give 0 or a value of at least %g", (int)PetscMin(len, 40), p, DBL_MIN, DBL_MIN);
        PetscCheck(len > 0 && len <= IMMIX_OPTIONS_MAX_VALUE && end == p + len && errno == 0 && isfinite(v), PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "option -series_values: '%.*s%s' is not a number (comma-separated numbers v1,v2,..., at most 64)", (int)PetscMin(len, 40), p, len > 40 ? "..." : "");
        count++;
        if (!p[len]) break;
        p += len + 1;
      }
      PetscCheck(count <= 64, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "option -series_values: %" PetscInt_FMT " values given, at most 64 are allowed", count);
    }
  }
  s->nseries = 64;
  PetscCall(PetscOptionsRealArray("-series_values", "Comma-separated values of the -series parameter", NULL, s->series_values, &s->nseries, &set));
  if (!set) s->nseries = 0;
  PetscOptionsEnd();
  PetscCheck(!s->series || s->nseries > 0, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "option -series needs -series_values v1,v2,...");
  PetscCheck(s->series || !s->nseries, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "option -series_values needs -series NAME");
  if (s->log) PetscCheck(s->min > 0 && s->max > 0, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "option -sweep_log needs -sweep_min > 0 and -sweep_max > 0 (got %g, %g)", (double)s->min, (double)s->max);
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixSweepGetSize(const ImmixSweep *s, PetscInt *n)
{
  PetscFunctionBegin;
  *n = (s->active ? s->n : 1) * (s->series ? s->nseries : 1);
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixSweepGetPoint(const ImmixSweep *s, const ImmixMixture *base, PetscInt k, ImmixMixture *out)
{
  PetscReal t, v;

  PetscFunctionBegin;
  *out = *base;
  if (s->series) {
    PetscInt per = s->active ? s->n : 1;
    PetscCall(ImmixMixtureSetParameter(out, s->series_param, s->series_values[k / per]));
    k = k % per;
  }
  ImmixAppSetState(out); /* named by a solver failure's one-line message */
  if (!s->active) PetscFunctionReturn(0);
  t = s->n > 1 ? (PetscReal)k / (PetscReal)(s->n - 1) : 0.0;
  v = s->log ? PetscExpReal(PetscLogReal(s->min) + t * (PetscLogReal(s->max) - PetscLogReal(s->min))) : s->min + t * (s->max - s->min);
  if (s->n > 1 && k == s->n - 1) v = s->max; /* exact end point (a single point is -sweep_min, the first value) */
  PetscCall(ImmixMixtureSetParameter(out, s->param, v));
  ImmixAppSetState(out);
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixSweepComment(const ImmixSweep *s, char buf[], size_t len)
{
  PetscFunctionBegin;
  if (!s->active) PetscCall(PetscSNPrintf(buf, len, "single state point (no -sweep)"));
  else PetscCall(PetscSNPrintf(buf, len, "sweep of %s from %.12g to %.12g, %" PetscInt_FMT " points, %s spacing", s->param, (double)s->min, (double)s->max, s->n, s->log ? "logarithmic" : "linear"));
  if (s->series) {
    size_t l;
    PetscCall(PetscStrlen(buf, &l));
    PetscCall(PetscSNPrintf(buf + l, len - l, "; repeated for %" PetscInt_FMT " values of %s", s->nseries, s->series_param));
  }
  PetscFunctionReturn(0);
}
