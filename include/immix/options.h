#ifndef IMMIX_OPTIONS_H
#define IMMIX_OPTIONS_H
/*
   Checked access to the PETSc options database.

   PETSc's own report for a malformed value is a screenful; these helpers validate the
   string first and raise a one-line error (PETSC_ERR_USER_INPUT) that names the option
   and the allowed range.  The value is then registered with PetscOptionsReal/Int so that
   -help lists it with its default and allowed range.  The value is read in full (no
   fixed-size copy): one longer than IMMIX_OPTIONS_MAX_VALUE characters is refused, never
   cut.  Call them between PetscOptionsBegin/End.
*/
#include <petscsys.h>

#define IMMIX_OPTIONS_MAX_VALUE 255

/* closed interval [lo, hi]; use open = PETSC_TRUE for (lo, hi], lo exclusive */
PetscErrorCode ImmixOptionsReal(PetscOptionItems *PetscOptionsObject, const char name[], const char text[], PetscReal lo, PetscBool lo_open, PetscReal hi, PetscReal *value, PetscBool *set);
PetscErrorCode ImmixOptionsInt(PetscOptionItems *PetscOptionsObject, const char name[], const char text[], PetscInt lo, PetscInt hi, PetscInt *value, PetscBool *set);

#define ImmixOptionsRealMacro(name, text, lo, lo_open, hi, value, set) ImmixOptionsReal(PetscOptionsObject, name, text, lo, lo_open, hi, value, set)
#define ImmixOptionsIntMacro(name, text, lo, hi, value, set)           ImmixOptionsInt(PetscOptionsObject, name, text, lo, hi, value, set)

#endif
