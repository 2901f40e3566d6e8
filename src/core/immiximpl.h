#ifndef IMMIX_IMMIXIMPL_H
#define IMMIX_IMMIXIMPL_H
/* Private: what every immix object's implementation includes.  immix's objects are PETSc
   objects (PETSCHEADER: communicator, options prefix, type name, references); a class with
   one implementation has no type-specific operations and uses the empty table below. */
#include <petsc/private/petscimpl.h>
#include <immix/sys.h>

struct _ImmixNoOps {
  PetscErrorCode (*reserved)(void); /* a class with a single implementation: no operations */
};

/* the reference-counted end of an object's Destroy: *obj = NULL and return while others hold it */
#define ImmixObjectDereference(pobj, classid) \
  do { \
    if (!(pobj) || !*(pobj)) PetscFunctionReturn(0); \
    PetscValidHeaderSpecific(*(pobj), classid, 1); \
    if (--((PetscObject)(*(pobj)))->refct > 0) { \
      *(pobj) = NULL; \
      PetscFunctionReturn(0); \
    } \
  } while (0)

/* "a, b, c" of the names registered in list (for one-line error messages); label(name, buf,
   len), when given, writes the text that stands for a name (e.g. "bmcsl (d = 3)") */
PetscErrorCode ImmixFunctionListNames(PetscFunctionList list, PetscErrorCode (*label)(const char name[], char buf[], size_t len), char names[], size_t len);

#endif
