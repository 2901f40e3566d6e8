static const char help[] = "Homogeneous cooling state of a ternary granular mixture.\n"
                           "Options: -d, -masses m1,m2,m3, -x x1,x2,x3, -restitution a11,a12,a13,a22,a23,a33 (or -alpha),\n"
                           "-species s for another number of species, -collision maxwell|maxwell_improved|hard_spheres,\n"
                           "-sonine_order M (hard spheres), -hcs_view (the whole state).\n\n";

/*
   Example 1: a mixture of three species from the options database and its homogeneous
   cooling state from an ImmixHCSSolver: cooling rate, partial temperatures, fourth
   cumulants; a species with zero mole fraction is an impurity, reported with its phase.
     cc ex1_hcs.c $(pkg-config --cflags --libs immix) -o ex1
     ./ex1 -masses 1,2,5 -x 0.2,0.3,0.5 -alpha 0.9
     ./ex1 -masses 40,0.4,1 -x 0,0.5,0.5 -alpha 0.9      # an ordered impurity
     ./ex1 -collision hard_spheres -hcs_view
*/
#include <immix.h>

int main(int argc, char **argv)
{
  ImmixContext    ctx;
  ImmixMixture    mix;
  ImmixHCSSolver  hcs;
  ImmixCollision  coll;
  ImmixHCSPhase   phase[IMMIX_MAXS];
  ImmixCoefStatus fourth;
  PetscReal       m[3] = {1, 2, 5}, x[3] = {0.2, 0.3, 0.5}, a[6] = {0.9, 0.9, 0.9, 0.9, 0.9, 0.9};
  PetscReal       T[IMMIX_MAXS], a2[IMMIX_MAXS], zeta, xi, sum = 0;
  PetscBool       has_xi;

  PetscFunctionBeginUser;
  PetscCall(ImmixInitialize(&argc, &argv, NULL, help));
  PetscCall(ImmixContextCreate(PETSC_COMM_WORLD, &ctx));

  /* a ternary mixture by default, then the options database (-species, -masses, -x, ...) */
  PetscCall(ImmixMixtureSetSpecies(&mix, 3, 3, m, x, a));
  PetscCall(ImmixMixtureSetContext(&mix, ctx));
  PetscCall(ImmixMixtureSetFromOptions(&mix));

  /* the solver; its collision model comes from -collision (default maxwell) */
  PetscCall(ImmixHCSSolverCreate(PETSC_COMM_WORLD, &hcs));
  PetscCall(ImmixHCSSolverSetFromOptions(hcs));
  PetscCall(ImmixHCSSolverSolve(hcs, &mix));
  PetscCall(ImmixHCSSolverGetCoolingRate(hcs, &zeta));
  PetscCall(ImmixHCSSolverGetTemperatures(hcs, T, NULL));
  PetscCall(ImmixHCSSolverGetCumulants(hcs, a2, NULL));
  PetscCall(ImmixHCSSolverGetPhases(hcs, phase));

  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "s = %" PetscInt_FMT " species in d = %" PetscInt_FMT " (units n = T = m_s = 1, time unit of the collision model)\n", mix.s, mix.d));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "zeta %.12g\n", (double)zeta)); /* T ∝ exp(-zeta tau) */
  for (PetscInt i = 0; i < mix.s; i++) {
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "species %" PetscInt_FMT ": m %.6g x %.6g T %.12g a2 %.12g phase %s\n", i + 1, (double)mix.m[i], (double)mix.x[i], (double)T[i], (double)a2[i], ImmixHCSPhases[phase[i]]));
    sum += mix.x[i] * (PetscIsInfReal(T[i]) ? 0 : T[i]);
  }
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "sum_x_T %.15g\n", (double)sum));
  PetscCall(ImmixHCSSolverGetCollision(hcs, &coll));
  PetscCall(ImmixCollisionHas(coll, IMMIX_COLLISION_CAP_FOURTH, &has_xi)); /* hard spheres: no xi */
  if (has_xi) {
    PetscCall(ImmixHCSSolverGetFourthEigenvalue(hcs, &xi, &fourth));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "xi %.12g\nfourth %s\n", (double)xi, fourth == IMMIX_COEF_OK ? "steady" : "diverges"));
  }

  PetscCall(ImmixHCSSolverDestroy(&hcs));
  PetscCall(ImmixContextDestroy(&ctx));
  PetscCall(ImmixFinalize());
  return 0;
}
