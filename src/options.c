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

/* options PETSc reads itself outside of any object's SetFromOptions */
static PetscBool OptionIsPetscInternal(const char name[])
{
  static const char *internal[] = {"options_left", "log_view", "malloc_debug", "malloc_dump", "malloc_test", "help", "options_file", "on_error_abort", "check_pointer_intensity", "no_signal_handler", "info", "history", "version", "log_view_memory", NULL};
  for (int i = 0; internal[i]; i++)
    if (!strcmp(name, internal[i])) return PETSC_TRUE;
  return PETSC_FALSE;
}

PetscErrorCode ImmixOptionsCheckUnused(void)
{
  PetscInt N;
  char   **names, **values;
  char     list[1024] = "";
  PetscInt nbad       = 0;

  PetscFunctionBegin;
  PetscCall(PetscOptionsLeftGet(NULL, &N, &names, &values));
  for (PetscInt i = 0; i < N; i++) {
    if (OptionIsPetscInternal(names[i])) continue;
    if (strlen(list) + strlen(names[i]) + 4 < sizeof(list)) {
      PetscCall(PetscStrlcat(list, nbad ? ", -" : "-", sizeof(list)));
      PetscCall(PetscStrlcat(list, names[i], sizeof(list)));
    }
    nbad++;
  }
  PetscCall(PetscOptionsLeftRestore(NULL, &N, &names, &values));
  PetscCheck(!nbad, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "unknown option%s %s (see -help for the list of options)", nbad > 1 ? "s" : "", list);
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixErrorHandler(MPI_Comm comm, int line, const char *fun, const char *file, PetscErrorCode n, PetscErrorType p, const char *mess, void *ctx)
{
  if (n == PETSC_ERR_USER_INPUT || n == PETSC_ERR_USER || n == PETSC_ERR_ARG_OUTOFRANGE || n == PETSC_ERR_FILE_OPEN) {
    PetscMPIInt rank = 0;
    if (p == PETSC_ERROR_INITIAL) {
      MPI_Comm_rank(comm, &rank);
      if (!rank) fprintf(stderr, "immix: error: %s\n", mess ? mess : "invalid input");
    }
    return n;
  }
  return PetscTraceBackErrorHandler(comm, line, fun, file, n, p, mess, ctx);
}
