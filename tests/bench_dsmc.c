/*
   DSMC speed: collisions per second per core, the ratio to the bound loop (the same random
   draws and the same loads/stores of the two velocities, without the physics; see
   docs/dsmc.md), and the ratio of the per-collision rate at a large N (velocities in DRAM)
   to that at a small N (velocities in cache), measured in the same run, interleaved: the
   ratio of the best rates and the median of the ratios of the interleaved pairs of runs.
   Runs on one core (one MPI rank).  Options: -N (1e5), -N_large (1e7; 0: skip), -d (3),
   -x1 (5e-5), -bench_tau (tau of each timed run at -N, 100), -bench_tau_large (2),
   -bench_repeat (5; the best run of each size is reported), -dsmc_rng (taus2).
   Rates are per second of CPU time of the process (CLOCK_PROCESS_CPUTIME_ID).
   When the environment variable SPARTA names a SPARTA binary (spa_serial), the single-cell
   elastic Maxwell deck tests/sparta/in.mm_single_cell (1e5 particles, one collision per
   particle per step, 200 steps) runs there, interleaved -bench_sparta_rounds (6) times with
   the same problem in immix (one elastic species: mu = 1, all alpha = 1, N = 1e5, 200
   collisions per particle), and the per-core ratio immix/SPARTA of collisions per CPU second
   is printed per round and as the median (issue 17 item 6 asks for 3.4x).
   Prints "key value" lines.
*/
#define _DEFAULT_SOURCE /* mkdtemp, popen (bench_common.h) */
#include <immix/dsmc.h>
#include <immix/mixture.h>
#include "bench_common.h"
#include <gsl/gsl_rng.h>
#include <gsl/gsl_sort.h>
#include <gsl/gsl_statistics_double.h>
#include <stdio.h>
#include <time.h>

/* CPU time of this process: on a shared machine the wall time also counts the time the
   scheduler gives to other jobs (shared caches and memory bandwidth still count) */
#define Now CPUNow

/* kB of transparent huge pages this process holds (Linux; -1 where unknown) */
static double HugePagesKB(void)
{
  FILE  *fp = fopen("/proc/self/smaps_rollup", "r");
  char   line[256];
  double kb = -1, v;
  if (!fp) return -1;
  while (fgets(line, sizeof(line), fp))
    if (sscanf(line, "AnonHugePages: %lf kB", &v) == 1) kb = v;
  fclose(fp);
  return kb;
}

typedef struct {
  ImmixDSMC sim;
  uint64_t  n;           /* collisions per timed run */
  double    phys, bound; /* best rates               */
  double    last;        /* rate of the last run     */
  double    huge_kb;
} Size;

static PetscErrorCode SizeCreate(const ImmixMixture *mix, const ImmixDSMCParams *par0, PetscInt N, PetscReal tau, PetscInt repeat, Size *z)
{
  ImmixDSMCParams par = *par0;
  PetscBool       done;

  PetscFunctionBegin;
  par.N = N;
  /* the whole run is "equilibration": the pure collision loop with its rescalings every 10 tau */
  par.tau_equil  = 10 * tau * (repeat + 1);
  par.tau_sample = 1;
  par.lag_max    = 10;
  z->n           = (uint64_t)(tau * N / 2);
  z->phys = z->bound = 0;
  PetscCall(ImmixDSMCCreate(mix, &par, 0, &z->sim));
  PetscCall(ImmixDSMCRun(z->sim, z->n / 4, &done)); /* warm up caches */
  z->huge_kb = HugePagesKB();
  PetscFunctionReturn(0);
}

static PetscErrorCode SizeTime(Size *z, double *chk)
{
  double    t0, t1;
  PetscBool done;

  PetscFunctionBegin;
  t0 = Now();
  PetscCall(ImmixDSMCRun(z->sim, z->n, &done));
  t1      = Now();
  z->last = (double)z->n / (t1 - t0);
  z->phys = PetscMax(z->phys, z->last);
  t0      = Now();
  PetscCall(ImmixDSMCBoundLoop(z->sim, z->n, chk));
  t1       = Now();
  z->bound = PetscMax(z->bound, (double)z->n / (t1 - t0));
  PetscFunctionReturn(0);
}

/* immix against SPARTA on the single-cell elastic Maxwell deck, rounds interleaved */
static PetscErrorCode AgainstSparta(const char *sparta, const ImmixDSMCParams *par0, PetscInt rounds)
{
  ImmixMixture mix;
  Size         z;
  double       ratio[64], chk = 0;

  PetscFunctionBegin;
  PetscCheck(rounds >= 1 && rounds <= 64, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "-bench_sparta_rounds %" PetscInt_FMT " must be in [1, 64]", rounds);
  PetscCall(ImmixMixtureSetDefaults(&mix));
  mix.d  = 3;
  mix.mu = 1;
  mix.x1 = 0.5;
  mix.alpha[0][0] = mix.alpha[1][1] = mix.alpha[0][1] = mix.alpha[1][0] = 1;
  PetscCall(ImmixMixtureSetUp(&mix));
  PetscCall(SizeCreate(&mix, par0, 100000, 200, rounds, &z)); /* 200 collisions per particle, as the deck */
  for (PetscInt k = 0; k < rounds; k++) {
    double occurs, loop, cpu;
    PetscCall(SizeTime(&z, &chk));
    PetscCheck(!SpartaRun(sparta, "in.mm_single_cell", &occurs, &loop, &cpu) && occurs > 0 && cpu > 0, PETSC_COMM_SELF, PETSC_ERR_SYS, "SPARTA %s did not run tests/sparta/in.mm_single_cell", sparta);
    ratio[k] = z.last / (occurs / cpu);
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "sparta_round %" PetscInt_FMT " immix %.4g sparta %.4g collisions per cpu second (sparta %.0f collisions) ratio %.2f\n", k, z.last, occurs / cpu, occurs, ratio[k]));
  }
  gsl_sort(ratio, 1, (size_t)rounds);
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "dsmc_ratio_to_sparta median %.2f min %.2f max %.2f (%" PetscInt_FMT " interleaved rounds, elastic single cell N 1e5) goal_3.4x %s\n", gsl_stats_median_from_sorted_data(ratio, 1, (size_t)rounds), ratio[0], ratio[rounds - 1], rounds, gsl_stats_median_from_sorted_data(ratio, 1, (size_t)rounds) >= 3.4 ? "met" : "not-met"));
  PetscCall(ImmixDSMCDestroy(&z.sim));
  PetscFunctionReturn(0);
}

int main(int argc, char **argv)
{
  ImmixMixture    mix;
  ImmixDSMCParams par;
  PetscReal       tau = 100, tau_large = 2;
  PetscInt        repeat = 5, d = 3, Nl = 10000000;
  double          chk = 0, x1 = 5e-5, pair[64];
  char            rng[32] = "taus2";
  Size            small, large;

  PetscCall(PetscInitialize(&argc, &argv, NULL, "DSMC benchmark"));
  PetscCall(ImmixDSMCParamsSetDefaults(&par));
  PetscCall(ImmixMixtureSetDefaults(&mix));
  PetscCall(PetscOptionsGetInt(NULL, NULL, "-N", &par.N, NULL));
  PetscCall(PetscOptionsGetInt(NULL, NULL, "-N_large", &Nl, NULL));
  PetscCall(PetscOptionsGetInt(NULL, NULL, "-d", &d, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-x1", &x1, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-bench_tau", &tau, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-bench_tau_large", &tau_large, NULL));
  PetscCall(PetscOptionsGetInt(NULL, NULL, "-bench_repeat", &repeat, NULL));
  PetscCall(PetscOptionsGetString(NULL, NULL, "-dsmc_rng", rng, sizeof(rng), NULL));
  PetscCall(PetscStrncpy(par.rng, rng, sizeof(par.rng)));
  PetscCheck(repeat >= 1 && repeat <= 64, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "-bench_repeat %" PetscInt_FMT " must be in [1, 64]", repeat);
  mix.d  = d;
  mix.mu = 2.0;
  mix.x1 = x1;
  mix.alpha[0][0] = mix.alpha[1][1] = mix.alpha[0][1] = mix.alpha[1][0] = 0.8;
  PetscCall(ImmixMixtureSetUp(&mix));
  PetscCall(SizeCreate(&mix, &par, par.N, tau, repeat, &small));
  if (Nl > 0) PetscCall(SizeCreate(&mix, &par, Nl, tau_large, repeat, &large));
  for (PetscInt k = 0; k < repeat; k++) { /* interleaved: both sizes see the same machine load */
    PetscCall(SizeTime(&small, &chk));
    if (Nl > 0) PetscCall(SizeTime(&large, &chk));
    if (Nl > 0) pair[k] = large.last / small.last;
  }
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "dsmc_bench d %" PetscInt_FMT " N %" PetscInt_FMT " x1 %g generator gsl_rng_%s tau_per_run %g repeat %" PetscInt_FMT "\n", d, par.N, x1, rng, (double)tau, repeat));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "dsmc_collisions_per_second_per_core %.4g\n", small.phys));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "dsmc_bound_collisions_per_second %.4g\n", small.bound));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "dsmc_ratio_to_bound %.3f\n", small.phys / small.bound));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "dsmc_goal_5e7 %s goal_70pct %s (checksum %g)\n", small.phys >= 5e7 ? "met" : "not-met", small.phys >= 0.7 * small.bound ? "met" : "not-met", chk != chk ? 0.0 : 1.0));
  if (Nl > 0) {
    const double ratio = large.phys / small.phys;
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "dsmc_large N %" PetscInt_FMT " tau_per_run %g huge_pages_kB %.0f\n", Nl, (double)tau_large, large.huge_kb));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "dsmc_large_collisions_per_second_per_core %.4g\n", large.phys));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "dsmc_large_bound_collisions_per_second %.4g\n", large.bound));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "dsmc_ratio_large_to_small %.3f goal_0.5 %s\n", ratio, ratio >= 0.5 ? "met" : "not-met"));
    gsl_sort(pair, 1, (size_t)repeat);
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "dsmc_ratio_large_to_small_pairs median %.3f min %.3f max %.3f (%" PetscInt_FMT " interleaved pairs of runs)\n", gsl_stats_median_from_sorted_data(pair, 1, (size_t)repeat), pair[0], pair[repeat - 1], repeat));
    PetscCall(ImmixDSMCDestroy(&large.sim));
  }
  PetscCall(ImmixDSMCDestroy(&small.sim));
  {
    const char *sparta = getenv("SPARTA");
    PetscInt    rounds = 6;
    PetscCall(PetscOptionsGetInt(NULL, NULL, "-bench_sparta_rounds", &rounds, NULL));
    if (sparta && *sparta) PetscCall(AgainstSparta(sparta, &par, rounds));
    else PetscCall(PetscPrintf(PETSC_COMM_WORLD, "sparta: set SPARTA to a SPARTA binary (spa_serial) for the ratio on tests/sparta/in.mm_single_cell\n"));
  }
  PetscCall(PetscFinalize());
  return 0;
}
