#define _DEFAULT_SOURCE /* getloadavg, mkdtemp, popen */
/*
   Speed of the hard-sphere kernel of the s-species DSMC (docs/dsmc_hard_spheres.md):
   accepted collisions per second on one core for the single-cell elastic hard-sphere gas
   (d = 3, N = 1e5, 200 collisions per particle, rescaling every 10), the Maxwell kernel's
   rate on the same N and number of collisions in the same run, and their ratio.  When the
   environment variable SPARTA names a SPARTA binary, the same problem runs there
   (tests/sparta/in.hs_single_cell, in a temporary folder) and the ratio to SPARTA's
   collisions per second ("Collide occurs" / "Loop time") is printed.
   Options: -N (1e5), -d (3), -bench_collisions_per_particle (200).  Prints "key value" lines.
   -bench_table instead prints the tables of docs/dsmc_hard_spheres.md (theory minus DSMC;
   default N = 2e4, 8 replicas, tau 20 + 100, MSD windows of 8 and 20; about 15 CPU minutes;
   -bench_table_single/-bench_table_binary false skip a table, -bench_table_N,
   -bench_table_tau_equil, -bench_table_tau_sample change the runs).
*/
#include <immix/dsmc_multi.h>
#include "dsmc_hs_theory.h"
#include "bench_common.h"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <time.h>
#include <sys/resource.h>

/* SPARTA on the deck: collisions per wall-clock second of its loop ("Loop time") and per CPU
   second of the whole child process (set-up included); 0 if it could not run */
static double SpartaRate(const char *bin, double *per_cpu)
{
  double loop, occurs, cpu;
  *per_cpu = 0;
  if (SpartaRun(bin, "in.hs_single_cell", &occurs, &loop, &cpu)) return 0;
  *per_cpu = occurs / cpu;
  printf("sparta_collisions %.0f sparta_loop_seconds %.3f\n", occurs, loop);
  return loop > 0 ? occurs / loop : 0;
}

/* one run of the tables: N = 2e4, 8 replicas, tau 20 + 100, MSD over windows of `window` tau
   (at least 14 velocity correlation times 1/(nu_D - zeta* / 2) so that the fitted lags
   [window/2, window] are linear to 1e-3: 8 for one species, 20 for the heavy species of the
   binaries, whose correlation time reaches 1.5), samples every window/40 */
static PetscInt  table_N = 20000;
static PetscReal table_equil = 20, table_sample = 100;

static PetscErrorCode TableRun(const ImmixMixture *mix, unsigned long seed, PetscReal window, ImmixDSMCMultiStats *st, ImmixMixture *real)
{
  ImmixDSMCMultiParams par;

  PetscFunctionBegin;
  PetscCall(ImmixDSMCMultiParamsSetDefaults(&par));
  par.kernel     = IMMIX_DSMC_KERNEL_HARD_SPHERES;
  par.N          = table_N;
  par.replicas   = 8;
  par.tau_equil  = table_equil;
  par.tau_sample = table_sample;
  par.sample_dt  = window / 40;
  par.msd_window = window;
  par.seed       = seed;
  PetscCall(ImmixDSMCMultiRun(mix, &par, st));
  PetscCall(ImmixDSMCMultiRealisedMixture(mix, par.N, real));
  PetscFunctionReturn(0);
}

/* theory - DSMC in units of the DSMC's standard error */
static double Z(double theory, double dsmc, double err)
{
  return (theory - dsmc) / err;
}

static PetscErrorCode Tables(PetscBool single, PetscBool binary)
{
  const PetscReal alphas[4] = {0.5, 0.7, 0.8, 0.9}, mus[5] = {0.5, 2, 4, 5, 10};
  unsigned long   seed      = 7000;

  PetscFunctionBegin;
  printf("N = %d, 8 replicas, tau %g + %g\n\n", (int)table_N, (double)table_equil, (double)table_sample);
  if (single) {
  printf("Table HS-1: single gas. zeta* and D in units nu_HS and l^2 nu_HS; z = (theory - DSMC)/sigma\n\n");
  printf("| d | alpha | zeta* DSMC | zeta* vNE (z) | zeta* Maxw. (z) | a2 DSMC | a2 vNE (z) | D DSMC | D Maxw. (z) | D DSMC/D Maxw. | acc. | seeds |\n");
  printf("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (PetscInt d = 3; d >= 2; d--)
    for (int a = 0; a < 4; a++) {
      ImmixMixture        mix, real;
      ImmixDSMCMultiStats st;
      const PetscReal     m[1] = {1}, x[1] = {1};
      PetscReal           T[1] = {0}, zM = 0, D[1], zv = HSTheoryZetaVNE(d, alphas[a]), a2v = HSTheoryA2vNE(d, alphas[a]);
      PetscCall(ImmixMixtureSetSpecies(&mix, d, 1, m, x, &alphas[a]));
      PetscCall(TableRun(&mix, seed, 8, &st, &real));
      PetscCall(HSTheoryMaxwellianHCS(&real, T, &zM));
      PetscCall(HSTheorySelfDiffusion(&real, T, zM, D));
      printf("| %d | %.1f | %.5f ± %.5f | %.5f (%+.1f) | %.5f (%+.1f) | %.5f ± %.5f | %.5f (%+.1f) | %.4f ± %.4f | %.4f (%+.1f) | %.4f ± %.4f | %.3f | %lu+r |\n", (int)d, (double)alphas[a], (double)-st.lambda, (double)st.lambda_err, (double)zv, Z(zv, -st.lambda, st.lambda_err), (double)zM, Z(zM, -st.lambda, st.lambda_err), (double)st.a2[0], (double)st.a2_err[0], (double)a2v, Z(a2v, st.a2[0], st.a2_err[0]), (double)st.D[0], (double)st.D_err[0], (double)D[0], Z(D[0], st.D[0], st.D_err[0]), (double)(st.D[0] / D[0]), (double)(st.D_err[0] / D[0]), st.accepted / st.candidates, seed);
      fflush(stdout);
      seed += 100;
    }
  }
  seed = 7800;
  if (!binary) PetscFunctionReturn(0);
  printf("\nTable HS-2: binary, d = 3, x1 = 0.5, sigma1 = sigma2, common alpha. gamma = T1/T2; Maxw. = Maxwellian approximation (zeta_1 = zeta_2 with HS.1); z = (theory - DSMC)/sigma\n\n");
  printf("| mu | alpha | gamma DSMC | gamma Maxw. (z) | gamma 1st Sonine (GD99) | zeta* DSMC | zeta* Maxw. (z) | a2_1 | a2_2 | D_1 DSMC | D_1 Maxw. (z) | D_2 DSMC | D_2 Maxw. (z) | seeds |\n");
  printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (int u = 0; u < 5; u++)
    for (int a = 0; a < 4; a++) {
      ImmixMixture        mix, real;
      ImmixDSMCMultiStats st;
      PetscReal           T[2], zM = 0, D[2], gam, gerr;
      if (alphas[a] == 0.8 && mus[u] != 4) continue;
      PetscCall(ImmixMixtureSetValues(&mix, 3, mus[u], 0.5, alphas[a], alphas[a], alphas[a]));
      PetscCall(TableRun(&mix, seed, 20, &st, &real));
      PetscCall(HSTheoryMaxwellianHCS(&real, T, &zM));
      PetscCall(HSTheorySelfDiffusion(&real, T, zM, D));
      gam  = st.T[0] / st.T[1];
      gerr = st.T_err[0] / (real.x[1] * st.T[1] * st.T[1]); /* x1 T1 + x2 T2 = 1 in every sample */
      printf("| %g | %.1f | %.5f ± %.5f | %.5f (%+.1f) | (pending) | %.5f ± %.5f | %.5f (%+.1f) | %.4f ± %.4f | %.4f ± %.4f | %.4f ± %.4f | %.4f (%+.1f) | %.4f ± %.4f | %.4f (%+.1f) | %lu+r |\n", (double)mus[u], (double)alphas[a], (double)gam, (double)gerr, (double)(T[0] / T[1]), Z(T[0] / T[1], gam, gerr), (double)-st.lambda, (double)st.lambda_err, (double)zM, Z(zM, -st.lambda, st.lambda_err), (double)st.a2[0], (double)st.a2_err[0], (double)st.a2[1], (double)st.a2_err[1], (double)st.D[0], (double)st.D_err[0], (double)D[0], Z(D[0], st.D[0], st.D_err[0]), (double)st.D[1], (double)st.D_err[1], (double)D[1], Z(D[1], st.D[1], st.D_err[1]), seed);
      fflush(stdout);
      seed += 100;
    }
  PetscFunctionReturn(0);
}

int main(int argc, char **argv)
{
  ImmixMixture         mix;
  ImmixDSMCMultiParams par;
  ImmixDSMCMultiStats  hs, mx;
  PetscInt             N = 100000, d = 3;
  PetscReal            cpp = 200, rate;
  const PetscReal      m[1] = {1}, x[1] = {1}, a[1] = {1};
  const char          *sparta = getenv("SPARTA");
  double               load[3] = {0, 0, 0}, c0, hs_cpu, mx_cpu;

  PetscCall(PetscInitialize(&argc, &argv, NULL, "hard-sphere DSMC benchmark"));
  PetscCall(PetscOptionsGetInt(NULL, NULL, "-N", &N, NULL));
  PetscCall(PetscOptionsGetInt(NULL, NULL, "-d", &d, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-bench_collisions_per_particle", &cpp, NULL));
  {
    PetscBool table = PETSC_FALSE, single = PETSC_TRUE, binary = PETSC_TRUE;
    PetscCall(PetscOptionsGetBool(NULL, NULL, "-bench_table", &table, NULL));
    PetscCall(PetscOptionsGetBool(NULL, NULL, "-bench_table_single", &single, NULL));
    PetscCall(PetscOptionsGetBool(NULL, NULL, "-bench_table_binary", &binary, NULL));
    PetscCall(PetscOptionsGetInt(NULL, NULL, "-bench_table_N", &table_N, NULL));
    PetscCall(PetscOptionsGetReal(NULL, NULL, "-bench_table_tau_equil", &table_equil, NULL));
    PetscCall(PetscOptionsGetReal(NULL, NULL, "-bench_table_tau_sample", &table_sample, NULL));
    if (table) {
      PetscCall(Tables(single, binary));
      PetscCall(PetscFinalize());
      return 0;
    }
  }
  PetscCall(ImmixMixtureSetSpecies(&mix, d, 1, m, x, a));
  /* hard spheres: rate per particle per tau = exact elastic rate; tau = cpp / rate */
  PetscCall(ImmixDSMCMultiParamsSetDefaults(&par));
  par.kernel     = IMMIX_DSMC_KERNEL_HARD_SPHERES;
  par.N          = N;
  par.replicas   = 2;
  par.tau_equil  = 0;
  rate           = HSTheoryElasticRate(&mix); /* HSD.5 */
  par.tau_sample = cpp / rate;
  par.sample_dt  = par.tau_sample / 20;
  c0 = CPUNow();
  PetscCall(ImmixDSMCMultiRun(&mix, &par, &hs));
  hs_cpu = hs.accepted / (CPUNow() - c0);
  /* Maxwell: one collision per particle per tau */
  par.kernel     = IMMIX_DSMC_KERNEL_MAXWELL;
  par.tau_sample = cpp;
  par.sample_dt  = cpp / 20;
  c0 = CPUNow();
  PetscCall(ImmixDSMCMultiRun(&mix, &par, &mx));
  mx_cpu = par.replicas * par.tau_sample * par.N / 2 / (CPUNow() - c0);
  if (getloadavg(load, 3) < 0) load[0] = -1; /* glibc, needs _DEFAULT_SOURCE */
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "dsmc_hs_bench d %" PetscInt_FMT " N %" PetscInt_FMT " collisions_per_particle %g replicas 2 load_average_1min %.2f\n", d, N, (double)cpp, load[0]));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "dsmc_hs_accepted_collisions_per_second %.4g per_cpu_second %.4g (acceptance %.3f, majorant exceeded %.0f)\n", hs.collisions_per_second, hs_cpu, hs.accepted / hs.candidates, hs.exceeded));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "dsmc_multi_maxwell_collisions_per_second %.4g per_cpu_second %.4g\n", mx.collisions_per_second, mx_cpu));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "dsmc_hs_ratio_to_maxwell %.3f (cpu %.3f)\n", hs.collisions_per_second / mx.collisions_per_second, hs_cpu / mx_cpu));
  if (sparta && *sparta) {
    double       sc = 0;
    const double sr = SpartaRate(sparta, &sc);
    if (sr > 0) {
      PetscCall(PetscPrintf(PETSC_COMM_WORLD, "sparta_collisions_per_second %.4g per_cpu_second %.4g\n", sr, sc));
      PetscCall(PetscPrintf(PETSC_COMM_WORLD, "dsmc_hs_ratio_to_sparta %.2f (cpu %.2f) goal_5x %s\n", hs.collisions_per_second / sr, hs_cpu / sc, hs_cpu >= 5 * sc ? "met" : "not-met"));
    } else PetscCall(PetscPrintf(PETSC_COMM_WORLD, "sparta: %s did not run the deck tests/sparta/in.hs_single_cell\n", sparta));
  } else PetscCall(PetscPrintf(PETSC_COMM_WORLD, "sparta: set SPARTA to a SPARTA binary (spa_serial) for the ratio\n"));
  PetscCall(PetscFinalize());
  return 0;
}
