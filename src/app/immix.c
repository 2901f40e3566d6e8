/*
   bin/immix COMMAND [PETSc options]

   The thin driver: picks the command and hands over to the library.  All physics lives
   in libimmix (src/), all parameters in the PETSc options database (-options_file works).
*/
#include "app.h"
#include <immix/options.h>
#include <string.h>

static const char help[] = "immix: exact transport of binary inelastic Maxwell mixtures\n"
                           "usage: immix COMMAND [options]   (immix COMMAND -help lists the options)\n"
                           "commands:\n"
                           "  hcs        homogeneous cooling state: lambda, p_i*, gamma, Lambda4, xi, phase\n"
                           "  transport  Navier-Stokes coefficients D, Dp, D', eta, D'', L, kappa\n"
                           "  dsmc       direct simulation Monte Carlo of the homogeneous mixture\n"
                           "  spectrum   spectrum of the linearised collision operator (SLEPc)\n"
                           "  spatial    k-dependent hydrodynamic modes about the HCS vs Navier-Stokes (SLEPc)\n";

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
};

int main(int argc, char **argv)
{
  const Command *cmd = NULL;
  PetscErrorCode ierr;

  if (argc >= 2)
    for (size_t i = 0; i < sizeof(commands) / sizeof(commands[0]); i++)
      if (!strcmp(argv[1], commands[i].name)) cmd = &commands[i];
  if (!cmd) {
    int asked = argc >= 2 && (!strcmp(argv[1], "-help") || !strcmp(argv[1], "--help") || !strcmp(argv[1], "-h"));
    fprintf(asked ? stdout : stderr, "%s%s", asked ? "" : (argc >= 2 ? "immix: error: unknown command\n" : "immix: error: no command given\n"), help);
    return asked ? 0 : 2;
  }
  /* drop the command word so that PETSc sees only options */
  argv[1] = argv[0];
  argc--;
  argv++;
  PetscCall(PetscInitialize(&argc, &argv, NULL, help));
  PetscCall(PetscPushErrorHandler(ImmixErrorHandler, NULL));
  {
    ImmixContext ctx;
    PetscCall(ImmixContextCreate(PETSC_COMM_WORLD, &ctx));
    PetscCall(ImmixAppSetContext(ctx));
    ierr = cmd->run();
    PetscCall(ImmixAppSetContext(NULL));
    PetscCall(ImmixContextDestroy(&ctx));
  }
  PetscCall(PetscPopErrorHandler());
  if (ierr) {
    PetscFinalize();
    return 1;
  }
  PetscCall(PetscFinalize());
  return 0;
}
