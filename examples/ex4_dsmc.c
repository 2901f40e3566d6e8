static const char help[] = "Direct simulation Monte Carlo of the homogeneous cooling state of a binary mixture.\n"
                           "Options: the mixture (-d -mu -x1 -alpha...), -N particles, -tau total length, -seed.\n\n";

/*
   Example 4: one DSMC replica, run in chunks of collisions (how a run is chopped never
   changes its trajectory), its temperature ratio compared with the exact HCS value.
     cc ex4_dsmc.c $(pkg-config --cflags --libs immix) -o ex4
     ./ex4 -d 3 -mu 2 -x1 0.2 -alpha 0.8 -N 20000
*/
#include <immix.h>

int main(int argc, char **argv)
{
  ImmixContext    ctx;
  ImmixMixture    mix;
  ImmixHCS        hcs;
  ImmixDSMCParams par;
  ImmixDSMC       sim;
  ImmixDSMCStats  st;
  PetscBool       done = PETSC_FALSE;
  PetscInt        N = 20000;
  PetscReal       tau = 60;
  double         *res;

  PetscFunctionBeginUser;
  PetscCall(ImmixInitialize(&argc, &argv, NULL, help));
  PetscCall(ImmixContextCreate(PETSC_COMM_WORLD, &ctx));
  PetscCall(ImmixMixtureSetDefaults(&mix));
  PetscCall(ImmixMixtureSetContext(&mix, ctx));
  PetscCall(ImmixMixtureSetFromOptions(&mix));
  PetscCall(ImmixDSMCParamsSetDefaults(&par));
  PetscCall(PetscOptionsGetInt(NULL, NULL, "-N", &N, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-tau", &tau, NULL));
  PetscCall(PetscOptionsGetInt(NULL, NULL, "-nblocks", &par.nblocks, NULL));
  par.N          = N;
  par.tau_equil  = tau / 4;
  par.tau_sample = 3 * tau / 4;
  par.ntrack     = 0;   /* no mean-square displacement */
  par.lag_max    = 1.0; /* (unused without tracked impurities) */
  {
    PetscInt seed = (PetscInt)par.seed;
    PetscCall(PetscOptionsGetInt(NULL, NULL, "-seed", &seed, NULL));
    par.seed = (unsigned long)seed;
  }
  /* the mixture the DSMC realises: x1 = round(x1 N)/N */
  mix.x1 = (PetscReal)ImmixDSMCImpurities(&mix, N) / N;
  PetscCall(ImmixMixtureSetUp(&mix));
  PetscCall(ImmixHCSCompute(&mix, &hcs));

  PetscCall(ImmixDSMCCreate(&mix, &par, 0, &sim));
  while (!done) PetscCall(ImmixDSMCRun(sim, 1000000, &done));
  PetscCall(PetscMalloc1(ImmixDSMCResultSize(&par), &res));
  PetscCall(ImmixDSMCGetResult(sim, res));
  PetscCall(ImmixDSMCStatistics(&mix, &par, 1, res, &st));

  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "N %" PetscInt_FMT " x1 %g tau %g (%" PetscInt_FMT " blocks)\n", N, (double)mix.x1, (double)tau, st.nunits));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "gamma_dsmc %.6g\ngamma_err %.3g\ngamma_theory %.10g\n", (double)st.gamma, (double)st.gamma_err, (double)hcs.gamma));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "lambda_dsmc %.6g\nlambda_err %.3g\nlambda_theory %.10g\n", (double)st.lambda, (double)st.lambda_err, (double)hcs.lambda));

  PetscCall(PetscFree(res));
  PetscCall(ImmixDSMCDestroy(&sim));
  PetscCall(ImmixContextDestroy(&ctx));
  PetscCall(ImmixFinalize());
  return 0;
}
