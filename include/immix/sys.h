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

#endif
