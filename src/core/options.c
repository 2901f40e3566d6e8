/* Checked access to the options database: one-line errors that name the option. */
#include <immix/options.h>
#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <math.h>

static PetscErrorCode OptionsGetRawString(PetscOptionItems *obj, const char name[], char buf[], size_t len, PetscBool *set)
{
  PetscFunctionBegin;
  PetscCall(PetscOptionsGetString(NULL, obj->prefix, name, buf, len, set));
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixOptionsReal(PetscOptionItems *PetscOptionsObject, const char name[], const char text[], PetscReal lo, PetscBool lo_open, PetscReal hi, PetscReal *value, PetscBool *set)
{
  char      buf[256];
  PetscBool given;
  char      range[128];

  PetscFunctionBegin;
  if (hi >= PETSC_MAX_REAL) PetscCall(PetscSNPrintf(range, sizeof(range), "%s%g, inf)", lo_open ? "(" : "[", (double)lo));
  else PetscCall(PetscSNPrintf(range, sizeof(range), "%s%g, %g]", lo_open ? "(" : "[", (double)lo, (double)hi));
  PetscCall(OptionsGetRawString(PetscOptionsObject, name, buf, sizeof(buf), &given));
  if (given) {
    char  *end;
    double v;
    errno = 0;
    v     = strtod(buf, &end);
    PetscCheck(buf[0] && *end == '\0' && errno == 0 && isfinite(v), PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "option %s: '%s' is not a number (allowed range %s)", name, buf, range);
    PetscCheck((lo_open ? v > lo : v >= lo) && v <= hi, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "option %s = %s is outside the allowed range %s", name, buf, range);
  }
  PetscCall(PetscOptionsReal(name, text, NULL, *value, value, set));
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixOptionsInt(PetscOptionItems *PetscOptionsObject, const char name[], const char text[], PetscInt lo, PetscInt hi, PetscInt *value, PetscBool *set)
{
  char      buf[256];
  PetscBool given;

  PetscFunctionBegin;
  PetscCall(OptionsGetRawString(PetscOptionsObject, name, buf, sizeof(buf), &given));
  if (given) {
    char *end;
    long  v;
    errno = 0;
    v     = strtol(buf, &end, 10);
    PetscCheck(buf[0] && *end == '\0' && errno == 0, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "option %s: '%s' is not an integer (allowed range [%" PetscInt_FMT ", %" PetscInt_FMT "])", name, buf, lo, hi);
    PetscCheck(v >= lo && v <= hi, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "option %s = %s is outside the allowed range [%" PetscInt_FMT ", %" PetscInt_FMT "]", name, buf, lo, hi);
  }
  PetscCall(PetscOptionsInt(name, text, NULL, *value, value, set));
  PetscFunctionReturn(0);
}
