static const char help[] = "Homogeneous cooling state of a ternary inelastic Maxwell mixture.\n"
                           "Options: -d, -masses m1,m2,m3, -x x1,x2,x3, -restitution a11,a12,a13,a22,a23,a33 (or -alpha),\n"
                           "-species s for another number of species.\n\n";

/*
   Example 1: a mixture of three species from the options database, its cooling rate,
   partial temperatures and fourth moments; a species with zero mole fraction is an
   impurity, reported with its phase.
     cc ex1_hcs.c $(pkg-config --cflags --libs immix) -o ex1
     ./ex1 -masses 1,2,5 -x 0.2,0.3,0.5 -alpha 0.9
     ./ex1 -masses 40,0.4,1 -x 0,0.5,0.5 -alpha 0.9      # an ordered impurity
*/
#include <immix.h>

int main(int argc, char **argv)
{
  ImmixContext  ctx;
  ImmixMixture  mix;
  ImmixMultiHCS hcs;
  PetscReal     m[3] = {1, 2, 5}, x[3] = {0.2, 0.3, 0.5}, a[6] = {0.9, 0.9, 0.9, 0.9, 0.9, 0.9}, sum = 0;

  PetscFunctionBeginUser;
  PetscCall(ImmixInitialize(&argc, &argv, NULL, help));
  PetscCall(ImmixContextCreate(PETSC_COMM_WORLD, &ctx));

  /* a ternary mixture by default, then the options database (-species, -masses, -x, ...) */
  PetscCall(ImmixMixtureSetSpecies(&mix, 3, 3, m, x, a));
  PetscCall(ImmixMixtureSetContext(&mix, ctx));
  PetscCall(ImmixMixtureSetFromOptions(&mix));
  PetscCall(ImmixMultiHCSCompute(&mix, &hcs));

  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "s = %" PetscInt_FMT " species in d = %" PetscInt_FMT " (units n = T = m_s = nu = 1)\n", mix.s, mix.d));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "lambda %.12g\n", (double)hcs.lambda));
  for (PetscInt i = 0; i < mix.s; i++) {
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "species %" PetscInt_FMT ": m %.6g x %.6g p %.12g T %.12g Lambda4 %.12g%s\n", i + 1, (double)mix.m[i], (double)mix.x[i], (double)hcs.p[i], (double)hcs.T[i], (double)hcs.Lambda4[i],
                          hcs.impurity[i] ? (hcs.ordered[i] ? " impurity ordered" : " impurity disordered") : ""));
    sum += mix.x[i] * (PetscIsInfReal(hcs.T[i]) ? 0 : hcs.T[i]);
  }
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "sum_x_T %.15g\nxi %.12g\nfourth %s\n", (double)sum, (double)hcs.xi, hcs.fourth_exists ? "steady" : "diverges"));

  PetscCall(ImmixContextDestroy(&ctx));
  PetscCall(ImmixFinalize());
  return 0;
}
