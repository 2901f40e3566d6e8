#ifndef IMMIX_APP_H
#define IMMIX_APP_H
/*
   Commands of bin/immix.  Each reads its options (SetFromOptions of every object it
   owns), rejects unknown options, computes, and writes one TSV table (-o FILE or stdout).
*/
#include <petscsys.h>
#include <immix/mixture.h>
#include <immix/spectrum.h>
#include "table.h"
#include <immix/collision.h>
#include <immix/dsmc_checkpoint.h>

PetscErrorCode ImmixCommandHCS(void);
PetscErrorCode ImmixCommandTransport(void);
PetscErrorCode ImmixCommandDSMC(void);
PetscErrorCode ImmixCommandSpectrum(void);
PetscErrorCode ImmixCommandSpatial(void);
/* hcs and transport for s != 2 species (cmd_species.c), called by the binary commands */
/* coll: the collision model (NULL: the plain IMM of the seed through src/hcs/multi.c, as before) */
PetscErrorCode ImmixCommandHCSSpecies(const ImmixMixture *, ImmixCollision coll);
PetscErrorCode ImmixCommandTransportSpecies(const ImmixMixture *, ImmixCollision coll);
PetscErrorCode ImmixCommandSpectrumSpecies(const ImmixMixture *, ImmixSpectrum);
PetscErrorCode ImmixCommandDSMCSpecies(ImmixCollision coll);

/* the program's ImmixContext (moment caches), created in main() before the command runs
   and destroyed after it: the one piece of state of the program, never of the library */
ImmixContext   ImmixAppContext(void);
PetscErrorCode ImmixAppSetContext(ImmixContext);
/* -collision, -sonine_order (listed by -help): the model of the command; need: the capabilities
   the command uses.  A model without them: one line naming -collision and the allowed types,
   PETSC_ERR_USER_INPUT.  *plain: the model is maxwell (the command's own, unchanged path);
   then *coll is NULL, else the caller destroys it. */
PetscErrorCode ImmixAppCollision(const char command[], ImmixCollisionCap need, const char what[], ImmixCollision *coll, PetscBool *plain);
/* at phi > 0 (-packing_fraction, -sweep/-series phi): only immix hcs and immix dsmc with a model
   that has a dense form; one-line error otherwise (src/app/dense.c) */
PetscErrorCode ImmixAppCheckDense(const char command[]);
/* shared by the commands: -o FILE */
PetscErrorCode ImmixAppGetOutput(char file[], size_t len);
#define IMMIX_TABLE_DIGITS 12 /* default significant digits of table cells */
#define IMMIX_APP_HUGE     1e8 /* a finite coefficient above this in an "ok" row carries a flag saying why */
PetscErrorCode ImmixAppTableDigits(int *digits);
/* the state columns every table starts with: mu x1 alpha11 alpha22 alpha12 d */
PetscErrorCode ImmixAppAddStateColumns(ImmixTable);
PetscErrorCode ImmixAppSetStateValues(ImmixTable, const ImmixMixture *);
/* the state columns of an s-species table (cmd_species.c): d, m_i, x_i, alpha_ij (upper
   triangle), with a collision model other than the plain IMM (coll != NULL) also sigma_i */
PetscErrorCode ImmixAppAddSpeciesColumns(ImmixTable, PetscInt s, ImmixCollision coll);
PetscErrorCode ImmixAppSetSpeciesValues(ImmixTable, const ImmixMixture *, ImmixCollision coll);
/* comment lines every table carries: command line, mixture, units */
PetscErrorCode ImmixAppTableHeader(ImmixTable, const char command[], const ImmixMixture *);

/* -help (immix's options of the command, nothing computed) or -help petsc (PETSc's list) */
typedef enum { IMMIX_HELP_NONE, IMMIX_HELP_IMMIX, IMMIX_HELP_PETSC } ImmixHelpMode;
/* Before PetscInitialize (src/app/args.c): every argument is an option -name or its value,
   every -options_file a readable text file of "-name value" lines; options given twice
   are warned about.  Prints one "immix: error:" line and returns 1 on bad input.  Removes
   -help from argv (the driver sets it after PetscInitialize, so that PETSc's generic list
   is printed only with -help petsc). */
int ImmixArgsCheck(int *argc, char **argv, ImmixHelpMode *help);

/* true with -help (or -help petsc): the command lists its options and computes nothing */
PetscErrorCode ImmixAppHelpOnly(PetscBool *);
/* PetscHelpPrintf without PETSc's " (None)" manual-page suffix */
PetscErrorCode ImmixAppHelpPrintf(MPI_Comm, const char[], ...);

/* Fails with a one-line message listing options that were given but never read (the
   program's policy; the library never rejects a host program's options). */
PetscErrorCode ImmixOptionsCheckUnused(void);
/* Error handler that prints user-input errors as one line, solver failures (not converged,
   LAPACK, singular matrices: ImmixAppNumericalFailure) as one line naming the command and
   the state (ImmixAppSetCommandName, ImmixAppSetState), others with PETSc's traceback. */
void      ImmixAppSetCommandName(const char name[]);
void      ImmixAppSetState(const ImmixMixture *); /* NULL: no state */
PetscBool ImmixAppNumericalFailure(PetscErrorCode);
/* fn(ctx) for one point: alone (sweep false) its failure is the run's; in a sweep a solver
   failure gives *failed and msg (one line, also printed as a warning) and the sweep goes on;
   other errors (input, memory) end the run */
PetscErrorCode ImmixAppTryPoint(PetscBool sweep, PetscErrorCode (*fn)(void *), void *ctx, PetscBool *failed, char msg[], size_t len);
PetscErrorCode ImmixErrorHandler(MPI_Comm, int, const char *, const char *, PetscErrorCode, PetscErrorType, const char *, void *);

/* the checkpoint lock, framing and signals: include/immix/dsmc_checkpoint.h */
/* runs step(ctx) on every rank of comm; if it fails anywhere, every rank fails with the
   message of the lowest failing rank (one line, printed once by ImmixErrorHandler on rank 0);
   who names the command in a message-less error */
/* immix dsmc's memory check for the other DSMC commands (src/app/cmd_dsmc.c): the estimate
   bytes of this rank, summed over the node's ranks, against the node's available memory;
   refused in one line naming the estimate (detail) and the options that lower it; a run of
   more than about 30 s (collisions at 1e7/s per rank) is announced on stderr in one line */
PetscErrorCode ImmixAppCheckResources(const char command[], double bytes, const char detail[], const char lower[], double collisions);
PetscErrorCode ImmixAppCollective(MPI_Comm comm, const char who[], PetscErrorCode (*step)(void *), void *ctx);

#endif
