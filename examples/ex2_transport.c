static const char help[] = "Navier-Stokes transport coefficients of a binary inelastic Maxwell mixture.\n"
                           "Options: -d -mu -x1 -alpha -alpha11 -alpha22 -alpha12 (the mixture), -ksp_* (all systems),\n"
                           "-mass_ksp_* -visc_ksp_* -heat_ksp_* (one system), -hcs_cumulant gaussian|exact.\n\n";

/*
   Example 2: one transport solver, created once, configured from the options database,
   applied at a state point; the coefficients come back with a status per system.
     cc ex2_transport.c $(pkg-config --cflags --libs immix) -o ex2
     ./ex2 -d 3 -mu 4 -x1 0.2 -alpha 0.8
*/
#include <immix.h>

int main(int argc, char **argv)
{
  ImmixContext         ctx;
  ImmixMixture         mix;
  ImmixTransportSolver solver;
  ImmixTransport       tr;

  PetscFunctionBeginUser;
  PetscCall(ImmixInitialize(&argc, &argv, NULL, help));
  PetscCall(ImmixContextCreate(PETSC_COMM_WORLD, &ctx));

  /* the mixture: defaults, then the options database (-d, -mu, -x1, -alpha...) */
  PetscCall(ImmixMixtureSetDefaults(&mix));
  PetscCall(ImmixMixtureSetContext(&mix, ctx));
  PetscCall(ImmixMixtureSetFromOptions(&mix));

  /* the solver: three KSPs (mass, viscosity, heat), reused over any number of points */
  PetscCall(ImmixTransportSolverCreate(PETSC_COMM_WORLD, &solver));
  PetscCall(ImmixTransportSolverSetFromOptions(solver));
  PetscCall(ImmixTransportSolverSolve(solver, &mix));
  PetscCall(ImmixTransportSolverGetBinary(solver, &tr));

  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "state: d = %" PetscInt_FMT " mu = %g x1 = %g alpha11 = %g alpha22 = %g alpha12 = %g (units n = T = m2 = nu = 1)\n", mix.d, (double)mix.mu, (double)mix.x1, (double)mix.alpha[0][0], (double)mix.alpha[1][1], (double)mix.alpha[0][1]));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "lambda %.12g\n", (double)tr.lambda));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "D %.12g\nDp %.12g\nDprime %.12g\nD_D0 %.12g\n", (double)tr.D, (double)tr.Dp, (double)tr.Dprime, (double)tr.D_D0));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "eta %.12g\nDpp %.12g\nL %.12g\nkappa %.12g\n", (double)tr.eta, (double)tr.Dpp, (double)tr.L, (double)tr.kappa));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "status mass %d visc %d heat %d%s%s\n", (int)tr.mass_status, (int)tr.visc_status, (int)tr.heat_status, tr.note[0] ? " " : "", tr.note));

  PetscCall(ImmixTransportSolverDestroy(&solver));
  PetscCall(ImmixContextDestroy(&ctx));
  PetscCall(ImmixFinalize());
  return 0;
}
