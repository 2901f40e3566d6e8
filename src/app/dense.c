/*
   The dense (Enskog) mixture in bin/immix (docs/enskog.md): at a packing fraction phi > 0
   (-packing_fraction, or a sweep or series over phi) immix computes the homogeneous state
   (immix hcs: partial temperatures, cooling rate, a2_i, pressure; immix dsmc) and the Enskog
   Navier-Stokes coefficients (immix transport: first Sonine, d = 3, src/collision/enskog.c) and the Enskog DSMC of uniform
   shear flow (immix dsmc-usf -collision hard_spheres, docs/enskog.md part 3),
   with a collision model that has a dense form (-collision hard_spheres).  Every other command, and
   the Maxwell models, are refused here with one line before anything is computed; the library
   refuses the same inputs on its own (ImmixCollisionCheckPackingFraction, ImmixMixtureCheckDilute).
*/
#include "app.h"
#include <stdlib.h>
#include <string.h>

/* the dense part of each command that has one, or NULL */
static const struct {
  const char *command, *what;
} Unsupported[] = {
  {"spectrum",     "the Enskog spectrum"                                    },
  {"spatial",      "the Enskog hydrodynamic modes"                          },
  {"dsmc-spatial", "the Enskog DSMC (partner displaced by sigma_ij)"        },
};

static PetscErrorCode NamesPhi(const char option[], PetscBool *phi)
{
  char      name[64] = "";
  PetscBool set;

  PetscFunctionBegin;
  PetscCall(PetscOptionsGetString(NULL, NULL, option, name, sizeof(name), &set));
  *phi = set && !strcmp(name, "phi") ? PETSC_TRUE : PETSC_FALSE;
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixAppCheckDense(const char command[])
{
  char      raw[64] = "", coll[64] = IMMIX_COLLISION_MAXWELL, given[128];
  PetscBool set, dense = PETSC_FALSE, sw, se, ok = PETSC_FALSE;

  PetscFunctionBegin;
  PetscCall(PetscOptionsGetString(NULL, NULL, "-packing_fraction", raw, sizeof(raw), &set));
  if (set) { /* a bad value is the mixture's to refuse (ImmixMixtureSetFromOptions) */
    char  *end;
    double v = strtod(raw, &end);
    dense    = end != raw && *end == 0 && v > 0 ? PETSC_TRUE : PETSC_FALSE;
  }
  PetscCall(NamesPhi("-sweep", &sw));
  PetscCall(NamesPhi("-series", &se));
  if (!dense && !sw && !se) PetscFunctionReturn(0);
  PetscCall(PetscOptionsGetString(NULL, NULL, "-collision", coll, sizeof(coll), NULL));
  { /* the model's own answer; an unknown -collision is refused here as the commands refuse it */
    ImmixCollision c;
    PetscErrorCode ierr;
    PetscCall(ImmixCollisionCreate(PETSC_COMM_SELF, &c));
    ierr = ImmixCollisionSetType(c, coll);
    if (!ierr) ierr = ImmixCollisionHasDenseForm(c, &ok);
    PetscCall(ImmixCollisionDestroy(&c));
    PetscCall(ierr);
  }
  PetscCall(PetscSNPrintf(given, sizeof(given), "%s%s%s%s", dense ? "-packing_fraction " : "", dense ? raw : "", dense && (sw || se) ? ", " : "", sw || se ? "-sweep/-series phi" : ""));
  PetscCheck(ok, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "-packing_fraction applies to -collision %s only, not -collision %s (%s)", IMMIX_COLLISION_HARD_SPHERES, coll, given);
  for (size_t k = 0; k < sizeof(Unsupported) / sizeof(Unsupported[0]); k++)
    PetscCheck(strcmp(command, Unsupported[k].command), PETSC_COMM_SELF, PETSC_ERR_SUP, "immix %s: %s not implemented at phi > 0 (%s); at phi > 0 use immix hcs, immix transport, immix dsmc or immix dsmc-usf", command, Unsupported[k].what, given);
  PetscFunctionReturn(0);
}
