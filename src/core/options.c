/* Checked access to the options database: one-line errors that name the option. */
#include <immix/options.h>
#include <errno.h>
#include <float.h>
#include <stdlib.h>
#include <string.h>
#include <math.h>
#include <stdio.h>

/* The value as given (no copy, so no silent truncation): NULL with *set when the option has
   no value.  Values longer than IMMIX_OPTIONS_MAX_VALUE characters are refused. */
static PetscErrorCode OptionsGetRaw(PetscOptionItems *obj, const char name[], const char **value, PetscBool *set)
{
  PetscFunctionBegin;
  *value = NULL;
  PetscCall(PetscOptionsFindPair(NULL, obj->prefix, name, value, set));
  if (*set && *value) {
    size_t len;
    PetscCall(PetscStrlen(*value, &len));
    PetscCheck(len <= IMMIX_OPTIONS_MAX_VALUE, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "option %s: the value '%.20s...' has %zu characters; at most %d are allowed", name, *value, len, IMMIX_OPTIONS_MAX_VALUE);
  }
  PetscFunctionReturn(0);
}

/* text of the -help line: the meaning, then the allowed range */
static void HelpText(char buf[], size_t len, const char text[], const char range[])
{
  snprintf(buf, len, "%s; allowed %s", text, range);
}

/*@C
   ImmixOptionsReal - reads a real option with a checked value and a one-line error naming the option and its range

   Collective

   Input Parameters:
+  PetscOptionsObject - the options block (use ImmixOptionsRealMacro() between PetscOptionsBegin/End)
.  name - the option, e.g. "-alpha"
.  text - its meaning, for -help
.  lo, lo_open - the lower bound, exclusive if lo_open
.  hi - the upper bound (inclusive; PETSC_MAX_REAL: none)
-  value - the default

   Output Parameters:
+  value - the value
-  set - whether it was given (may be NULL)

   Notes:
   The string is validated before PetscOptionsReal() registers it (so -help lists the
   default and the range): a value that is not a number, not finite, below the smallest
   normal double (other than 0), beyond the largest double, outside the range or longer than
   IMMIX_OPTIONS_MAX_VALUE characters is refused, never cut.

   Errors: PETSC_ERR_USER_INPUT, one line.

.seealso: ImmixOptionsInt()
@*/
PetscErrorCode ImmixOptionsReal(PetscOptionItems *PetscOptionsObject, const char name[], const char text[], PetscReal lo, PetscBool lo_open, PetscReal hi, PetscReal *value, PetscBool *set)
{
  const char *raw;
  PetscBool   given;
  char        range[128], help[512];

  PetscFunctionBegin;
  if (hi >= PETSC_MAX_REAL && lo <= -PETSC_MAX_REAL) PetscCall(PetscSNPrintf(range, sizeof(range), "(-inf, inf), finite"));
  else if (hi >= PETSC_MAX_REAL) snprintf(range, sizeof(range), "%s%g, inf)", lo_open ? "(" : "[", (double)lo);
  else snprintf(range, sizeof(range), "%s%g, %g]", lo_open ? "(" : "[", (double)lo, (double)hi);
  PetscCall(OptionsGetRaw(PetscOptionsObject, name, &raw, &given));
  if (given) {
    char  *end = NULL;
    double v   = 0;
    if (raw) {
      errno = 0;
      v     = strtod(raw, &end);
    }
    /* a number too small or too large for a double: named as such, not "not a number" */
    PetscCheck(!(raw && raw[0] && end != raw && *end == '\0' && errno == ERANGE && fabs(v) < DBL_MIN), PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "option %s = %s is below the smallest normal double (%g): give 0 or a value of at least %g in magnitude (allowed range %s)", name, raw, DBL_MIN, DBL_MIN, range);
    PetscCheck(!(raw && raw[0] && end != raw && *end == '\0' && errno == ERANGE), PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "option %s = %s is beyond the largest double (%g) (allowed range %s)", name, raw, DBL_MAX, range);
    PetscCheck(raw && raw[0] && *end == '\0' && errno == 0 && isfinite(v), PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "option %s: '%s' is not a number (allowed range %s)", name, raw ? raw : "", range);
    PetscCheck((lo_open ? v > lo : v >= lo) && v <= hi, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "option %s = %s is outside the allowed range %s", name, raw, range);
  }
  HelpText(help, sizeof(help), text, range);
  PetscCall(PetscOptionsReal(name, help, NULL, *value, value, set));
  PetscFunctionReturn(0);
}

/*@C
   ImmixOptionsInt - reads an integer option with a checked value and a one-line error naming the option and its range

   Collective

   Input Parameters:
+  PetscOptionsObject - the options block (ImmixOptionsIntMacro())
.  name - the option
.  text - its meaning, for -help
.  lo, hi - the closed range
-  value - the default

   Output Parameters:
+  value - the value
-  set - whether it was given (may be NULL)

   Errors: PETSC_ERR_USER_INPUT, one line, for a value that is not an integer (base 10, in
   full), outside [lo, hi] or longer than IMMIX_OPTIONS_MAX_VALUE characters.

.seealso: ImmixOptionsReal()
@*/
PetscErrorCode ImmixOptionsInt(PetscOptionItems *PetscOptionsObject, const char name[], const char text[], PetscInt lo, PetscInt hi, PetscInt *value, PetscBool *set)
{
  const char *raw;
  PetscBool   given;
  char        range[128], help[512];

  PetscFunctionBegin;
  PetscCall(PetscSNPrintf(range, sizeof(range), "[%" PetscInt_FMT ", %" PetscInt_FMT "]", lo, hi));
  PetscCall(OptionsGetRaw(PetscOptionsObject, name, &raw, &given));
  if (given) {
    char *end = NULL;
    long  v   = 0;
    if (raw) {
      errno = 0;
      v     = strtol(raw, &end, 10);
    }
    PetscCheck(raw && raw[0] && *end == '\0' && errno == 0, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "option %s: '%s' is not an integer (allowed range %s)", name, raw ? raw : "", range);
    PetscCheck(v >= lo && v <= hi, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "option %s = %s is outside the allowed range %s", name, raw, range);
  }
  HelpText(help, sizeof(help), text, range);
  PetscCall(PetscOptionsInt(name, help, NULL, *value, value, set));
  PetscFunctionReturn(0);
}
