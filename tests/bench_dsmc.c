/*
   DSMC speed: collisions per second per core, and the ratio to the bound loop (the same
   random draws and the same loads/stores of the two velocities, without the physics; see
   docs/dsmc.md).  Runs on one core (one MPI rank).  Options: -N (1e5), -d (3), -x1 (5e-5),
   -bench_tau (tau of each timed run, 200), -bench_repeat (3; the best run is reported),
   -dsmc_rng (taus2).  Prints "key value" lines.
*/
#include <immix/dsmc.h>
#include <immix/mixture.h>
#include <gsl/gsl_rng.h>
#include <time.h>

static double Now(void)
{
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

int main(int argc, char **argv)
{
  ImmixMixture    mix;
  ImmixDSMCParams par;
  ImmixDSMC       sim;
  PetscReal       tau = 200;
  PetscInt        repeat = 3, d = 3;
  double          best_phys = 0, best_bound = 0, chk = 0, x1 = 5e-5;
  char            rng[32] = "taus2";

  PetscCall(PetscInitialize(&argc, &argv, NULL, "DSMC benchmark"));
  PetscCall(ImmixDSMCParamsSetDefaults(&par));
  PetscCall(ImmixMixtureSetDefaults(&mix));
  PetscCall(PetscOptionsGetInt(NULL, NULL, "-N", &par.N, NULL));
  PetscCall(PetscOptionsGetInt(NULL, NULL, "-d", &d, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-x1", &x1, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-bench_tau", &tau, NULL));
  PetscCall(PetscOptionsGetInt(NULL, NULL, "-bench_repeat", &repeat, NULL));
  PetscCall(PetscOptionsGetString(NULL, NULL, "-dsmc_rng", rng, sizeof(rng), NULL));
  PetscCall(PetscStrncpy(par.rng, rng, sizeof(par.rng)));
  mix.d  = d;
  mix.mu = 2.0;
  mix.x1 = x1;
  mix.alpha[0][0] = mix.alpha[1][1] = mix.alpha[0][1] = mix.alpha[1][0] = 0.8;
  PetscCall(ImmixMixtureSetUp(&mix));
  /* the whole run is "equilibration": the pure collision loop with its rescalings every 10 tau */
  par.tau_equil  = 10 * tau * (repeat + 1);
  par.tau_sample = 1;
  par.lag_max    = 10;
  PetscCall(ImmixDSMCCreate(&mix, &par, 0, &sim));
  {
    const uint64_t n = (uint64_t)(tau * par.N / 2);
    PetscBool      done;
    PetscCall(ImmixDSMCRun(sim, n / 4, &done)); /* warm up caches */
    for (PetscInt k = 0; k < repeat; k++) {
      double t0 = Now(), t1;
      PetscCall(ImmixDSMCRun(sim, n, &done));
      t1        = Now();
      best_phys = PetscMax(best_phys, (double)n / (t1 - t0));
      t0        = Now();
      PetscCall(ImmixDSMCBoundLoop(sim, n, &chk));
      t1         = Now();
      best_bound = PetscMax(best_bound, (double)n / (t1 - t0));
    }
  }
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "dsmc_bench d %" PetscInt_FMT " N %" PetscInt_FMT " x1 %g generator gsl_rng_%s tau_per_run %g repeat %" PetscInt_FMT "\n", d, par.N, x1, rng, (double)tau, repeat));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "dsmc_collisions_per_second_per_core %.4g\n", best_phys));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "dsmc_bound_collisions_per_second %.4g\n", best_bound));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "dsmc_ratio_to_bound %.3f\n", best_phys / best_bound));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "dsmc_goal_5e7 %s goal_70pct %s (checksum %g)\n", best_phys >= 5e7 ? "met" : "not-met", best_phys >= 0.7 * best_bound ? "met" : "not-met", chk != chk ? 0.0 : 1.0));
  PetscCall(ImmixDSMCDestroy(&sim));
  PetscCall(PetscFinalize());
  return 0;
}
