/*
   bin/immix COMMAND [PETSc options]

   The thin driver: picks the command and hands over to the library.  All physics lives
   in libimmix (src/), all parameters in the PETSc options database (-options_file works).
*/
#include "app.h"
#include <immix/sys.h>
#include <immix/options.h>
#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <signal.h>
#include <unistd.h>

static const char help[] = "immix: kinetic theory of granular mixtures of s species (exact for inelastic Maxwell particles; improved Maxwell model; inelastic hard spheres in the Sonine approximation) and its DSMC check\n"
                           "usage: immix COMMAND [options]   (immix COMMAND -help lists the options)\n"
                           "commands:\n"
                           "  hcs        homogeneous cooling state: lambda, p_i*, gamma, Lambda4, xi, phase\n"
                           "  transport  Navier-Stokes coefficients D, Dp, D', eta, D'', L, kappa\n"
                           "  dsmc       direct simulation Monte Carlo of the homogeneous mixture\n"
                           "  spectrum   spectrum of the linearised collision operator (SLEPc)\n"
                           "  spatial    k-dependent hydrodynamic modes about the HCS vs Navier-Stokes (SLEPc)\n"
                           "  dsmc-spatial  DSMC in a periodic box along z: decay of shear, concentration, heat waves\n"
                           "  dsmc-usf   DSMC of uniform shear flow against the exact second moments (eta at k = 0)\n"
                           "  enskog-table  dense (Enskog, GHD M = 1) coefficients on a (phi, T) grid in SI units, for CFD codes\n";

PetscErrorCode ImmixCommandDSMCSpatial(void); /* cmd_dsmc_spatial.c */
PetscErrorCode ImmixCommandDSMCUSF(void);     /* cmd_dsmc_usf.c */
PetscErrorCode ImmixCommandEnskogTable(void); /* cmd_enskog_table.c */

typedef struct {
  const char *name;
  PetscErrorCode (*run)(void);
} Command;

static const Command commands[] = {
  {"hcs",       ImmixCommandHCS      },
  {"transport", ImmixCommandTransport},
  {"dsmc",      ImmixCommandDSMC     },
  {"spectrum",  ImmixCommandSpectrum },
  {"spatial",   ImmixCommandSpatial  },
  {"dsmc-spatial", ImmixCommandDSMCSpatial}, /* src/app/cmd_dsmc_spatial.c */
  {"dsmc-usf",  ImmixCommandDSMCUSF  }, /* src/app/cmd_dsmc_usf.c */
  {"enskog-table", ImmixCommandEnskogTable}, /* src/app/cmd_enskog_table.c */
};

/* SIGINT, SIGTERM, SIGHUP outside the DSMC commands' own handling (which write a last
   checkpoint): the temporary files of the writes under way are removed (ImmixTempRemoveAll),
   one line says why the run stopped, and the signal's default action ends the process
   (exit status 128 + signal), never PETSc's signal traceback */
static void StopOnSignal(int sig)
{
  const char *m = sig == SIGHUP ? "immix: error: stopped by SIGHUP (nothing more written)\n" : sig == SIGINT ? "immix: error: stopped by SIGINT (nothing more written)\n" : "immix: error: stopped by SIGTERM (nothing more written)\n";
  ImmixTempRemoveAll();
  if (write(2, m, strlen(m)) < 0) { /* nothing to do */
  }
  signal(sig, SIG_DFL);
  raise(sig); /* delivered when this handler returns */
}

int main(int argc, char **argv)
{
  const Command *cmd = NULL;
  PetscErrorCode ierr;
  ImmixHelpMode  helpmode;
  int            rc;

  if (argc >= 2)
    for (size_t i = 0; i < sizeof(commands) / sizeof(commands[0]); i++)
      if (!strcmp(argv[1], commands[i].name)) cmd = &commands[i];
  if (!cmd) {
    int asked = argc >= 2 && (!strcmp(argv[1], "-help") || !strcmp(argv[1], "--help") || !strcmp(argv[1], "-h"));
    fprintf(asked ? stdout : stderr, "%s%s", asked ? "" : (argc >= 2 ? "immix: error: unknown command\n" : "immix: error: no command given\n"), help);
    if (asked && (fflush(stdout) || ferror(stdout))) {
      fprintf(stderr, "immix: error: writing to standard output failed: %s\n", strerror(errno ? errno : EIO));
      return 1;
    }
    return asked ? 0 : 2;
  }
  /* drop the command word so that PETSc sees only options */
  argv[1] = argv[0];
  argc--;
  argv++;
  /* bad words, bad option names, bad option files: one line here, not PETSc's traceback */
  if (ImmixArgsCheck(&argc, argv, &helpmode)) return 1;
  PetscCall(ImmixInitialize(&argc, &argv, NULL, help)); /* PETSc, SLEPc; GSL returns errors instead of aborting */
  signal(SIGPIPE, SIG_IGN); /* a closed pipe is a failed write (one line at exit), not PETSc's signal traceback */
  {
    struct sigaction sa;
    memset(&sa, 0, sizeof(sa));
    sa.sa_handler = StopOnSignal;
    sigemptyset(&sa.sa_mask);
    sigaddset(&sa.sa_mask, SIGINT);
    sigaddset(&sa.sa_mask, SIGTERM);
    sigaddset(&sa.sa_mask, SIGHUP);
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
    sigaction(SIGHUP, &sa, NULL);
  }
  PetscCall(PetscPushErrorHandler(ImmixErrorHandler, NULL));
  if (helpmode == IMMIX_HELP_IMMIX) {
    /* the command's options only (each block with default, allowed range, meaning), nothing computed */
    PetscCall(PetscOptionsSetValue(NULL, "-help", NULL));
    PetscHelpPrintf = ImmixAppHelpPrintf;
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "immix %s: options (-name <default>: meaning; allowed range); nothing is computed with -help.\nPETSc's generic options (debugger, malloc, logging, ...): immix %s -help petsc\n", cmd->name, cmd->name));
  } else if (helpmode == IMMIX_HELP_NONE) PETSC_STDOUT = stderr; /* stdout carries the table only: PETSc's and the library's messages (e.g. -transport_monitor) go to stderr */
  {
    ImmixContext ctx;
    PetscCall(ImmixContextCreate(PETSC_COMM_WORLD, &ctx));
    PetscCall(ImmixAppSetContext(ctx));
    ImmixAppSetCommandName(cmd->name);
    ierr = ImmixAppCheckDense(cmd->name); /* phi > 0: the homogeneous Enskog state only (src/app/dense.c) */
    if (!ierr) ierr = cmd->run();
    PetscCall(ImmixAppSetContext(NULL));
    PetscCall(ImmixContextDestroy(&ctx));
  }
  PetscCall(PetscPopErrorHandler());
  if (ierr) {
    ImmixTempRemoveAll(); /* no temporary file outlives an error, whatever path it took */
    ImmixFinalize();
    return 1;
  }
  PetscCall(ImmixFinalize());
  /* no silent loss of output: a failed write to stdout (a full disk, a closed pipe) is an error */
  errno = 0;
  rc    = fflush(stdout);
  if (rc || ferror(stdout)) {
    fprintf(stderr, "immix: error: writing to standard output failed: %s\n", strerror(errno ? errno : EIO));
    return 1;
  }
  return 0;
}
