#ifndef IMMIX_SYS_H
#define IMMIX_SYS_H
/*
   Start and end of a program that uses libimmix.  ImmixInitialize calls SlepcInitialize
   (which initialises PETSc and MPI when they are not yet) and switches GSL's abort-on-error
   handler off, so that a library error is returned as an error code and never aborts the
   host program.  A host that initialises PETSc/SLEPc itself may call it afterwards: it
   then only does the GSL part.
*/
#include <petscsys.h>

PetscErrorCode ImmixInitialize(int *argc, char ***argv, const char file[], const char help[]);
PetscErrorCode ImmixFinalize(void);
/* version as "major.minor.patch" */
const char    *ImmixVersion(void);


/*
   immix's objects are PETSc objects (PetscHeaderCreate): each class has an id, so that
   PetscValidHeaderSpecific checks arguments, PetscObjectReference/Destroy share them,
   -log_view counts them and times their solves with the events below.  Every Create
   registers them (ImmixInitializePackage); a host need not call it.
*/
PETSC_EXTERN PetscClassId  IMMIX_COLLISION_CLASSID, IMMIX_HCS_CLASSID, IMMIX_TRANSPORT_CLASSID, IMMIX_SPECTRUM_CLASSID, IMMIX_SPATIAL_CLASSID, IMMIX_DSMC_CLASSID;
PETSC_EXTERN PetscLogEvent IMMIX_HCS_Solve, IMMIX_TRANSPORT_Solve, IMMIX_SPECTRUM_Solve, IMMIX_SPATIAL_Solve, IMMIX_DSMC_Run;
PETSC_EXTERN PetscErrorCode ImmixInitializePackage(void);

/* Temporary files written beside a target and then renamed over it (tables, checkpoints).
   ImmixTempCreate makes DIR/BASE.tmpXXXXXX in the target's folder, BASE cut so that the name
   stays within NAME_MAX (a target name of up to NAME_MAX bytes works), with mkstemp
   (O_CREAT|O_EXCL, then mode 0644 less the umask: never an existing file, never through a symbolic link).  The
   name stays registered until ImmixTempRelease, so that a host's signal handler can remove
   every temporary file with ImmixTempRemoveAll (async-signal-safe: unlink only).
   Returns the descriptor, or -1 with errno set (ENAMETOOLONG: tmp too short). */
int  ImmixTempCreate(const char target[], char tmp[], size_t len);
void ImmixTempRelease(const char tmp[]); /* after the rename, or after unlinking the file */
void ImmixTempRemoveAll(void);
/* writes target through body(fp, tmp, ctx) into a new temporary beside it, then renames it over
   target; on a failure the temporary is removed and target stays.  *stage says where it
   stopped (IMMIX_TEMP_DONE: written), *err the errno of that failure; an error of body is
   returned (after the clean-up).  The callers' checkpoint writers share it. */
#include <stdio.h>
typedef enum { IMMIX_TEMP_DONE = 0, IMMIX_TEMP_CREATE, IMMIX_TEMP_OPEN, IMMIX_TEMP_WRITE } ImmixTempStage;
PetscErrorCode ImmixTempWrite(const char target[], PetscErrorCode (*body)(FILE *, const char[], void *), void *ctx, char tmp[], size_t len, ImmixTempStage *stage, int *err);

#endif
