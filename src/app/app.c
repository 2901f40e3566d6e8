/* Pieces shared by the commands of bin/immix. */
#include "app.h"
#include <immix/options.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>

static ImmixContext app_ctx = NULL;
static char         app_command[32] = ""; /* the command (ImmixAppSetCommandName) */

ImmixContext ImmixAppContext(void)
{
  return app_ctx;
}

PetscErrorCode ImmixAppSetContext(ImmixContext ctx)
{
  PetscFunctionBegin;
  app_ctx = ctx;
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixAppCollision(const char command[], ImmixCollisionCap need, const char what[], ImmixCollision *coll, PetscBool *plain)
{
  ImmixCollision     c;
  ImmixCollisionType type;
  PetscBool          has;
  PetscErrorCode     ierr;
  char               allowed[256];

  PetscFunctionBegin;
  *coll  = NULL;
  *plain = PETSC_TRUE;
  PetscCall(ImmixCollisionCreate(PETSC_COMM_WORLD, &c));
  ierr = ImmixCollisionSetFromOptions(c);
  if (!ierr) ierr = ImmixCollisionHas(c, need, &has);
  if (ierr) { /* the object is destroyed on the error path too */
    PetscCall(ImmixCollisionDestroy(&c));
    PetscCall(ierr);
  }
  PetscCall(ImmixCollisionGetType(c, &type));
  PetscCall(PetscStrcmp(type, IMMIX_COLLISION_MAXWELL, plain));
  if (!has) {
    char name[64];
    PetscCall(PetscStrncpy(name, type, sizeof(name)));
    PetscCall(ImmixCollisionDestroy(&c));
    PetscCall(ImmixCollisionTypesWith(need, allowed, sizeof(allowed)));
    SETERRQ(PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "-collision %s: immix %s needs %s, which this model does not provide; allowed: %s", name, command, what, allowed);
  }
  if (*plain) PetscCall(ImmixCollisionDestroy(&c));
  *coll = c;
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixAppGetOutput(char file[], size_t len)
{
  PetscInt digits = IMMIX_TABLE_DIGITS;

  PetscFunctionBegin;
  file[0] = 0;
  PetscOptionsBegin(PETSC_COMM_WORLD, NULL, "Output", NULL);
  PetscCall(PetscOptionsString("-o", "Write the table to this file instead of stdout", NULL, file, file, len, NULL));
  PetscCall(ImmixOptionsIntMacro("-table_digits", "Significant digits of the real numbers in the table (17: every double round-trips)", 1, 17, &digits, NULL));
  PetscOptionsEnd();
  if (file[0] && strcmp(file, "-")) { /* fail before computing: the folder must exist, the name must not be a folder */
    struct stat st;
    char        dir[PETSC_MAX_PATH_LEN];
    const char *slash = strrchr(file, '/');
    PetscCheck(stat(file, &st) || !S_ISDIR(st.st_mode), PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "option -o: %s is a directory; give a file name", file);
    if (slash) {
      PetscCall(PetscSNPrintf(dir, sizeof(dir), "%.*s", (int)(slash == file ? 1 : slash - file), file));
      PetscCheck(!stat(dir, &st) && S_ISDIR(st.st_mode), PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "option -o: cannot write %s: there is no folder %s", file, dir);
    }
  }
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixAppTableHeader(ImmixTable t, const char command[], const ImmixMixture *mix)
{
  char *opts;

  PetscFunctionBegin;
  PetscCall(ImmixTableAddComment(t, "immix %s", command));
  PetscCall(PetscOptionsGetAll(NULL, &opts));
  PetscCall(ImmixTableAddComment(t, "options: %s", opts));
  PetscCall(PetscFree(opts));
  PetscCall(ImmixTableAddComment(t, "base state: d = %" PetscInt_FMT ", mu = m1/m2 = %.12g, x1 = %.12g, alpha11 = %.12g, alpha22 = %.12g, alpha12 = %.12g%s", mix->d, (double)mix->mu, (double)mix->x1, (double)mix->alpha[0][0], (double)mix->alpha[1][1], (double)mix->alpha[0][1], mix->tracer ? " (tracer limit x1 -> 0)" : ""));
  PetscCall(ImmixTableAddComment(t, "units: n = T = m2 = nu = 1 (so p = 1); nu = A n sqrt(T) (plain vanilla model, seed eq. 2.21); tau counts collisions per particle"));
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixAppAddStateColumns(ImmixTable t)
{
  PetscFunctionBegin;
  PetscCall(ImmixTableAddColumn(t, "mu", "mass ratio m1/m2"));
  PetscCall(ImmixTableAddColumn(t, "x1", "mole fraction of species 1 (0: tracer limit)"));
  PetscCall(ImmixTableAddColumn(t, "alpha11", "restitution coefficient 1-1"));
  PetscCall(ImmixTableAddColumn(t, "alpha22", "restitution coefficient 2-2"));
  PetscCall(ImmixTableAddColumn(t, "alpha12", "restitution coefficient 1-2"));
  PetscCall(ImmixTableAddColumn(t, "d", "dimension"));
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixAppSetStateValues(ImmixTable t, const ImmixMixture *mix)
{
  PetscFunctionBegin;
  PetscCall(ImmixTableSetReal(t, "mu", mix->mu));
  PetscCall(ImmixTableSetReal(t, "x1", mix->tracer ? 0.0 : mix->x1));
  PetscCall(ImmixTableSetReal(t, "alpha11", mix->alpha[0][0]));
  PetscCall(ImmixTableSetReal(t, "alpha22", mix->alpha[1][1]));
  PetscCall(ImmixTableSetReal(t, "alpha12", mix->alpha[0][1]));
  PetscCall(ImmixTableSetInt(t, "d", mix->d));
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixAppHelpOnly(PetscBool *help)
{
  PetscFunctionBegin;
  PetscCall(PetscOptionsHasHelp(NULL, help));
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixAppHelpPrintf(MPI_Comm comm, const char fmt[], ...)
{
  char    buf[8192];
  size_t  n;
  va_list ap;

  PetscFunctionBegin;
  va_start(ap, fmt);
  vsnprintf(buf, sizeof(buf), fmt, ap);
  va_end(ap);
  n = strlen(buf);
  if (n >= 8 && !strcmp(buf + n - 8, " (None)\n")) PetscCall(PetscStrcpy(buf + n - 8, "\n"));
  PetscCall(PetscPrintf(comm, "%s", buf));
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

/* options of one path of a command only: the binary plain-Maxwell path (2 species,
   -collision maxwell) or the s-species/collision-model path; given on the other path they
   are "not available with ...", not unknown */
typedef struct {
  const char *command, *name;
  PetscBool   binary; /* true: of the binary maxwell path; false: of the s-species/model path */
} PathOption;

static const PathOption path_options[] = {
  {"dsmc",      "checkpoint",             PETSC_TRUE },
  {"dsmc",      "checkpoint_interval",    PETSC_TRUE },
  {"dsmc",      "checkpoint_tau",         PETSC_TRUE },
  {"dsmc",      "restart",                PETSC_TRUE },
  {"dsmc",      "dsmc_interrupt_tau",     PETSC_TRUE },
  {"dsmc",      "dsmc_blocks",            PETSC_TRUE },
  {"dsmc",      "dsmc_ens_window",        PETSC_TRUE },
  {"dsmc",      "dsmc_full_dt",           PETSC_TRUE },
  {"dsmc",      "dsmc_lag_max",           PETSC_TRUE },
  {"dsmc",      "dsmc_nlag",              PETSC_TRUE },
  {"dsmc",      "dsmc_progress",          PETSC_TRUE },
  {"dsmc",      "dsmc_progress_interval", PETSC_TRUE },
  {"dsmc",      "dsmc_rescale_dt",        PETSC_TRUE },
  {"dsmc",      "dsmc_rng",               PETSC_TRUE },
  {"dsmc",      "dsmc_track",             PETSC_TRUE },
  {"transport", "elastic_reference",      PETSC_TRUE },
  {"transport", "pole_tol",               PETSC_TRUE },
  {"transport", "transport_critical_tol", PETSC_TRUE },
  {"transport", "hcs_cumulant",           PETSC_TRUE },
  {"transport", "transport_monitor",      PETSC_TRUE },
  {"hcs",       "near_critical",          PETSC_TRUE },
  {"hcs",       "relax",                  PETSC_TRUE },
  {"hcs",       "relax_n",                PETSC_TRUE },
  {"hcs",       "relax_tau_max",          PETSC_TRUE },
  {"hcs",       "relax_M0",               PETSC_TRUE },
  {"spectrum",  "spectrum_table",         PETSC_TRUE },
};

/* options renamed when the binary and s-species transport solvers got one vocabulary
   (2026-12-22): -multi_cumulant, -multi_monitor, -multi_mass_* ... */
static PetscBool RenamedOption(const char name[], char msg[], size_t len)
{
  if (strncasecmp(name, "multi_", 6)) return PETSC_FALSE;
  if (!strcasecmp(name, "multi_cumulant")) snprintf(msg, len, "option -%s was renamed -hcs_cumulant (one option vocabulary for every number of species)", name);
  else if (!strcasecmp(name, "multi_monitor")) snprintf(msg, len, "option -%s was renamed -transport_monitor (one option vocabulary for every number of species)", name);
  else if (!strcasecmp(name, "multi_transport_view")) snprintf(msg, len, "option -%s was renamed -transport_view", name);
  else snprintf(msg, len, "option -%s was renamed -%s (the KSP prefixes are mass_, visc_, heat_ for every number of species)", name, name + 6);
  return PETSC_TRUE;
}

/* the path-option entry of name for this command, or NULL */
static const PathOption *PathOptionOf(const char name[])
{
  for (size_t i = 0; i < sizeof(path_options) / sizeof(path_options[0]); i++)
    if (!strcmp(app_command, path_options[i].command) && !strcasecmp(name, path_options[i].name)) return &path_options[i];
  return NULL;
}

/* "-collision hard_spheres" / "-species 3" / "-collision maxwell and 2 species": what this run is */
static PetscErrorCode RunPath(char buf[], size_t len)
{
  char      coll[64] = "maxwell";
  PetscInt  s        = 2;
  PetscBool set, plain;

  PetscFunctionBegin;
  PetscCall(PetscOptionsGetString(NULL, NULL, "-collision", coll, sizeof(coll), &set));
  PetscCall(PetscOptionsGetInt(NULL, NULL, "-species", &s, &set));
  PetscCall(PetscStrcmp(coll, "maxwell", &plain));
  if (!plain) PetscCall(PetscSNPrintf(buf, len, "-collision %s", coll));
  else if (s != 2) PetscCall(PetscSNPrintf(buf, len, "-species %" PetscInt_FMT, s));
  else PetscCall(PetscSNPrintf(buf, len, "-collision maxwell and 2 species"));
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixOptionsCheckUnused(void)
{
  PetscInt N;
  char   **names, **values;
  char     list[1024] = "", other[1024] = "", path[96];
  PetscInt nbad       = 0;

  PetscFunctionBegin;
  PetscCall(PetscOptionsLeftGet(NULL, &N, &names, &values));
  for (PetscInt i = 0; i < N; i++) {
    const PathOption *po;
    if (OptionIsPetscInternal(names[i])) continue;
    if (!other[0] && RenamedOption(names[i], other, sizeof(other))) continue;
    if ((po = PathOptionOf(names[i])) && !other[0]) { /* the first such option, named with the path it needs */
      PetscErrorCode ierr = RunPath(path, sizeof(path));
      if (ierr) {
        PetscCall(PetscOptionsLeftRestore(NULL, &N, &names, &values));
        PetscCall(ierr);
      }
      snprintf(other, sizeof(other), "option -%s is not available with %s (immix %s reads it only %s)", names[i], path, app_command, po->binary ? "for two species with -collision maxwell" : "with -species s != 2 or another -collision");
      continue;
    }
    if (po) continue;
    if (strlen(list) + strlen(names[i]) + 4 < sizeof(list)) {
      PetscCall(PetscStrlcat(list, nbad ? ", -" : "-", sizeof(list)));
      PetscCall(PetscStrlcat(list, names[i], sizeof(list)));
    }
    nbad++;
  }
  PetscCall(PetscOptionsLeftRestore(NULL, &N, &names, &values));
  PetscCheck(!nbad, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "unknown option%s %s (see -help for the list of options)%s%s", nbad > 1 ? "s" : "", list, other[0] ? "; " : "", other);
  PetscCheck(!other[0], PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "%s", other);
  PetscFunctionReturn(0);
}

/* ------------------------------------------------------------ the state of a failure */
static char app_state[1024] = "";

void ImmixAppSetCommandName(const char name[])
{
  snprintf(app_command, sizeof(app_command), "%s", name ? name : "");
}

/* "mu = 2, x1 = 0.3, alpha11 = ..., d = 3" (s = 2) or "d = 3, m = (..), x = (..), alpha_ij = .." */
void ImmixAppSetState(const ImmixMixture *mix)
{
  char  *p = app_state;
  size_t left = sizeof(app_state);
  int    n;
#define ADD(...) \
  do { \
    n = snprintf(p, left, __VA_ARGS__); \
    if (n < 0 || (size_t)n >= left) return; \
    p += n, left -= (size_t)n; \
  } while (0)
  app_state[0] = 0;
  if (!mix) return;
  if (mix->s == 2) {
    ADD("mu = %.6g, x1 = %.6g, alpha11 = %.6g, alpha22 = %.6g, alpha12 = %.6g, d = %d", (double)mix->mu, (double)mix->x1, (double)mix->alpha[0][0], (double)mix->alpha[1][1], (double)mix->alpha[0][1], (int)mix->d);
    return;
  }
  ADD("d = %d, s = %d, m = (", (int)mix->d, (int)mix->s);
  for (PetscInt i = 0; i < mix->s; i++) ADD("%s%.6g", i ? ", " : "", (double)mix->m[i]);
  ADD("), x = (");
  for (PetscInt i = 0; i < mix->s; i++) ADD("%s%.6g", i ? ", " : "", (double)mix->x[i]);
  ADD("), alpha = (");
  for (PetscInt i = 0; i < mix->s; i++)
    for (PetscInt j = i; j < mix->s; j++) ADD("%s%.6g", i || j ? ", " : "", (double)mix->alpha[i][j]);
  ADD(")");
#undef ADD
}

PetscBool ImmixAppNumericalFailure(PetscErrorCode n)
{
  return n == PETSC_ERR_NOT_CONVERGED || n == PETSC_ERR_CONV_FAILED || n == PETSC_ERR_LIB || n == PETSC_ERR_PLIB || n == PETSC_ERR_MAT_LU_ZRPVT || n == PETSC_ERR_MAT_CH_ZRPVT || n == PETSC_ERR_FP ? PETSC_TRUE : PETSC_FALSE;
}

/* the one line of a failed computation: command, state, what failed */
static void FailureLine(char buf[], size_t len, const char mess[])
{
  snprintf(buf, len, "%s%s%s%s%s", app_command[0] ? app_command : "", app_state[0] ? " at " : "", app_state, app_command[0] || app_state[0] ? ": " : "", mess && mess[0] ? mess : "the computation failed");
}

typedef struct {
  PetscErrorCode code;
  char           msg[1024];
} PointCapture;

static PetscErrorCode PointHandler(MPI_Comm comm, int line, const char *fun, const char *file, PetscErrorCode n, PetscErrorType p, const char *mess, void *ctx)
{
  PointCapture *c = (PointCapture *)ctx;
  if (p == PETSC_ERROR_INITIAL && !c->code) {
    c->code = n;
    snprintf(c->msg, sizeof(c->msg), "%s", mess ? mess : "");
  }
  return n;
}

PetscErrorCode ImmixAppTryPoint(PetscBool sweep, PetscErrorCode (*fn)(void *), void *ctx, PetscBool *failed, char msg[], size_t len)
{
  PointCapture   c = {0, ""};
  PetscErrorCode ierr;

  PetscFunctionBegin;
  *failed = PETSC_FALSE;
  msg[0]  = 0;
  if (!sweep) { /* a single point: its failure is the run's (one line by ImmixErrorHandler) */
    PetscCall(fn(ctx));
    PetscFunctionReturn(0);
  }
  PetscCall(PetscPushErrorHandler(PointHandler, &c));
  ierr = fn(ctx);
  PetscCall(PetscPopErrorHandler());
  if (!ierr) PetscFunctionReturn(0);
  if (!c.code) c.code = ierr;
  if (!ImmixAppNumericalFailure(c.code)) SETERRQ(PETSC_COMM_SELF, c.code, "%s", c.msg[0] ? c.msg : "error");
  *failed = PETSC_TRUE;
  FailureLine(msg, len, c.msg);
  PetscCall(PetscFPrintf(PETSC_COMM_WORLD, stderr, "immix: warning: %s (row flagged failed, the sweep goes on)\n", msg));
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixErrorHandler(MPI_Comm comm, int line, const char *fun, const char *file, PetscErrorCode n, PetscErrorType p, const char *mess, void *ctx)
{
  if (ImmixAppNumericalFailure(n)) { /* a solver failure: one line naming the state, not PETSc's traceback */
    PetscMPIInt rank = 0;
    if (p == PETSC_ERROR_INITIAL) {
      char buf[2048];
      MPI_Comm_rank(comm, &rank);
      FailureLine(buf, sizeof(buf), mess);
      if (!rank) fprintf(stderr, "immix: error: %s\n", buf);
    }
    return n;
  }
  if (n == PETSC_ERR_USER_INPUT || n == PETSC_ERR_USER || n == PETSC_ERR_ARG_OUTOFRANGE || n == PETSC_ERR_FILE_OPEN || n == PETSC_ERR_FILE_READ || n == PETSC_ERR_FILE_WRITE || n == PETSC_ERR_FILE_UNEXPECTED || n == PETSC_ERR_SUP) {
    PetscMPIInt rank = 0;
    if (p == PETSC_ERROR_INITIAL) {
      MPI_Comm_rank(comm, &rank);
      if (!rank) fprintf(stderr, "immix: error: %s\n", mess ? mess : "invalid input");
    }
    return n;
  }
  return PetscTraceBackErrorHandler(comm, line, fun, file, n, p, mess, ctx);
}
