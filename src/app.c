/* Pieces shared by the commands of bin/immix. */
#include <immix/app.h>
#include <immix/options.h>

PetscErrorCode ImmixAppGetOutput(char file[], size_t len)
{
  PetscFunctionBegin;
  file[0] = 0;
  PetscOptionsBegin(PETSC_COMM_WORLD, NULL, "Output", NULL);
  PetscCall(PetscOptionsString("-o", "Write the table to this file instead of stdout", NULL, file, file, len, NULL));
  PetscOptionsEnd();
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
