#define _DEFAULT_SOURCE /* getloadavg, mkdtemp, popen */
/*
   Speed of the spatially resolved DSMC (src/dsmc/spatial.c) against the homogeneous
   s-species kernel (src/dsmc/multi.c) in the same run: binary fig. 3 mixture (d = 2) and a
   d = 3 binary, N = 1e5, pure relaxation (no wave), step h = 0.1 and 0.05, 100 cells;
   collisions per second of CPU time of this process (clock(): robust against other jobs on a
   shared machine), and the ratio.  Option: -N.
   Hard-sphere cells (SD.12) on the 1-D-resolved periodic elastic box of
   tests/sparta/in.hs_periodic_1d (d = 3, 1e5 particles, 100 cells, 1000 steps of 0.2
   collisions per particle): collisions per CPU second against the homogeneous hard-sphere
   kernel (src/dsmc/multi.c, same N and number of collisions) and, when the environment
   variable SPARTA names a SPARTA binary, against SPARTA on the deck (CPU of the child
   process); the same for the Maxwell cells (elastic, 0.1 collisions per particle per step)
   against the homogeneous Maxwell kernel and SPARTA's VSS with omega = 1
   (tests/sparta/in.mm_periodic_1d); -bench_rounds (2) alternating rounds, the load average
   before and after.
*/
#include <immix/dsmc_spatial.h>
#include <immix/dsmc_multi.h>
#include "check.h"
#include "bench_common.h"
#include <time.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <unistd.h>

/* SPARTA on a deck of tests/sparta: collisions ("Collide occurs") per CPU second of the
   child (set-up included); 0 if it did not run */
static double SpartaPeriodic(const char *bin, const char *deck, double *coll)
{
  double loop, cpu;
  if (SpartaRun(bin, deck, coll, &loop, &cpu)) return 0;
  return *coll > 0 ? *coll / cpu : 0;
}

/* the decks' problem in immix (d = 3, one elastic species, 1e5 particles, 100 cells, 2
   replicas x 500 steps, no wave): hard spheres (in.hs_periodic_1d) L = 5 l (l = 2 pi mean free
   paths), h = 0.04 tau (0.2005 collisions per particle per step); Maxwell cells
   (in.mm_periodic_1d) h = 0.1 (0.1 collisions per particle per step, N h/2 pairs) and the
   deck's cell width in flights per step: SPARTA moves the mean speed sqrt(8kT/(pi m)) dt =
   0.318 cells per step, immix <|u|> h l/v0 = (2/sqrt(pi)) 0.1 l, so L = 100 x 0.1128/0.318 =
   35.5 l */
static PetscErrorCode Spatial(ImmixDSMCKernel kernel, double *rate, double *coll)
{
  ImmixMixture           mix;
  ImmixDSMCSpatialParams sp;
  ImmixDSMCSpatialData   dat;
  const PetscBool        hs = (PetscBool)(kernel == IMMIX_DSMC_KERNEL_HARD_SPHERES);
  double                 c0;

  PetscFunctionBegin;
  PetscCall(ImmixMixtureSetValues(&mix, 3, 1, 0.5, 1, 1, 1));
  PetscCall(ImmixDSMCSpatialParamsSetDefaults(&sp));
  sp.N = 100000, sp.ncells = 100, sp.L = hs ? 5 : 35.5, sp.replicas = 2, sp.tau_equil = 0, sp.dt = hs ? 0.04 : 0.1, sp.tau_run = 500 * sp.dt, sp.sample_dt = 10, sp.wave = IMMIX_DSMCS_NONE;
  sp.kernel = kernel;
  c0 = CPUNow();
  PetscCall(ImmixDSMCSpatialRun(PETSC_COMM_SELF, &mix, &sp, &dat));
  *coll = dat.collisions;
  *rate = dat.collisions / (CPUNow() - c0);
  PetscCall(ImmixDSMCSpatialDataFree(&dat));
  PetscFunctionReturn(0);
}

/* the homogeneous kernel of the same model, same N, 2 replicas of the same tau (the same
   collisions: hard spheres counted as accepted candidates, Maxwell N tau/2 per replica) */
static PetscErrorCode Homogeneous(ImmixDSMCKernel kernel, double *rate, double *coll)
{
  ImmixMixture         mix;
  ImmixDSMCMultiParams mp;
  ImmixDSMCMultiStats  st;
  const PetscBool      hs = (PetscBool)(kernel == IMMIX_DSMC_KERNEL_HARD_SPHERES);
  double               c0;

  PetscFunctionBegin;
  PetscCall(ImmixMixtureSetValues(&mix, 3, 1, 0.5, 1, 1, 1));
  PetscCall(ImmixDSMCMultiParamsSetDefaults(&mp));
  mp.N = 100000, mp.replicas = 2, mp.tau_equil = 0, mp.tau_sample = hs ? 20 : 50, mp.sample_dt = 1, mp.kernel = kernel;
  c0 = CPUNow();
  PetscCall(ImmixDSMCMultiRun(&mix, &mp, &st));
  *coll = hs ? st.accepted : mp.replicas * mp.tau_sample * mp.N / 2.0;
  *rate = *coll / (CPUNow() - c0);
  PetscFunctionReturn(0);
}

static PetscErrorCode SpartaBench(ImmixDSMCKernel kernel, PetscInt rounds)
{
  const char     *sparta = getenv("SPARTA");
  const PetscBool hs     = (PetscBool)(kernel == IMMIX_DSMC_KERNEL_HARD_SPHERES);
  const char     *name = hs ? "hs" : "maxwell", *deck = hs ? "in.hs_periodic_1d" : "in.mm_periodic_1d";
  double          l0[3] = {0}, l1[3] = {0}, sum_sp = 0, sum_h = 0, sum_b = 0;
  PetscInt        nsp = 0;

  PetscFunctionBegin;
  if (getloadavg(l0, 3) < 0) l0[0] = -1;
  if (hs) printf("hard-sphere cells: d = 3 elastic, N = 1e5, 100 cells, 1000 steps of 0.2 collisions per particle (tests/sparta/%s); load average %.2f at the start\n", deck, l0[0]);
  else printf("Maxwell cells: d = 3 elastic, N = 1e5, 100 cells, 1000 steps of 0.1 collisions per particle (tests/sparta/%s: VSS omega = 1); load average %.2f at the start\n", deck, l0[0]);
  for (PetscInt r = 0; r < rounds; r++) {
    double rs, cs, rh, ch, rp = 0, cp = 0;
    PetscCall(Spatial(kernel, &rs, &cs));
    if (sparta && *sparta) rp = SpartaPeriodic(sparta, deck, &cp);
    PetscCall(Homogeneous(kernel, &rh, &ch));
    printf("  round %d: spatial %s %.4g collisions per CPU second (%.4g collisions), homogeneous %s kernel %.4g (%.4g), ratio %.3f", (int)r + 1, name, rs, cs, name, rh, ch, rs / rh);
    sum_h += rs / rh;
    if (rp > 0) {
      printf("; SPARTA %.4g (%.4g collisions), ratio immix/SPARTA %.2f", rp, cp, rs / rp);
      sum_sp += rs / rp;
      sum_b += rh / rp;
      nsp++;
    }
    printf("\n");
  }
  if (getloadavg(l1, 3) < 0) l1[0] = -1;
  printf("spatial_%s_ratio_to_homogeneous_%s %.3f (mean of %d rounds)\n", name, name, sum_h / rounds, (int)rounds);
  if (nsp) printf("spatial_%s_ratio_to_sparta %.2f per core (mean of %d alternating rounds) goal_5x %s; the bound homogeneous/SPARTA %.2f; load average %.2f -> %.2f on %ld cores\n", name, sum_sp / nsp, (int)nsp, sum_sp / nsp >= 5 ? "met" : "not-met", sum_b / nsp, l0[0], l1[0], sysconf(_SC_NPROCESSORS_ONLN));
  else if (sparta && *sparta) printf("sparta: %s did not run the deck tests/sparta/%s\n", sparta, deck);
  else printf("sparta: set SPARTA to a SPARTA binary (spa_serial) for the ratio\n");
  PetscFunctionReturn(0);
}

static PetscErrorCode One(PetscInt d, PetscInt N, PetscReal h)
{
  ImmixMixture           mix;
  ImmixDSMCSpatialParams sp;
  ImmixDSMCSpatialData   dat;
  ImmixDSMCMultiParams   mp;
  ImmixDSMCMultiStats    st;
  clock_t                c0, c1, c2;
  double                 rs, rh;

  PetscFunctionBegin;
  PetscCall(ImmixMixtureSetValues(&mix, d, 2, 0.2, 0.9, 0.6, 0.9));
  PetscCall(ImmixDSMCSpatialParamsSetDefaults(&sp));
  sp.N = N, sp.ncells = 100, sp.L = 20, sp.replicas = 2, sp.tau_equil = 5, sp.tau_run = 20, sp.dt = h, sp.sample_dt = 1, sp.wave = IMMIX_DSMCS_NONE;
  c0 = clock();
  PetscCall(ImmixDSMCSpatialRun(PETSC_COMM_SELF, &mix, &sp, &dat));
  c1 = clock();
  PetscCall(ImmixDSMCMultiParamsSetDefaults(&mp));
  mp.N = N, mp.replicas = 2, mp.tau_equil = 5, mp.tau_sample = 20, mp.sample_dt = 1;
  PetscCall(ImmixDSMCMultiRun(&mix, &mp, &st));
  c2 = clock();
  rs = dat.collisions / ((double)(c1 - c0) / CLOCKS_PER_SEC);
  rh = mp.replicas * (mp.tau_equil + mp.tau_sample) * N / 2.0 / ((double)(c2 - c1) / CLOCKS_PER_SEC);
  printf("  d = %" PetscInt_FMT ", N = %" PetscInt_FMT ", %g per cell, h = %.2f: spatial %.3g collisions per CPU second, homogeneous multi kernel %.3g, ratio %.2f\n", d, N, (double)N / sp.ncells, (double)h, rs, rh, rs / rh);
  PetscCall(ImmixDSMCSpatialDataFree(&dat));
  PetscFunctionReturn(0);
}

int main(int argc, char **argv)
{
  PetscInt N = 100000, rounds = 2;

  PetscCall(PetscInitialize(&argc, &argv, NULL, NULL));
  PetscCall(PetscOptionsGetInt(NULL, NULL, "-N", &N, NULL));
  PetscCall(PetscOptionsGetInt(NULL, NULL, "-bench_rounds", &rounds, NULL));
  {
    double l[3] = {-1, -1, -1};
    if (getloadavg(l, 3) < 0) l[0] = -1;
    printf("bench_dsmc_spatial: one process, collisions per CPU second (clock()); load average %.2f\n", l[0]);
  }
  PetscCall(One(2, N, 0.1));
  PetscCall(One(2, N, 0.05));
  PetscCall(One(3, N, 0.1));
  PetscCall(SpartaBench(IMMIX_DSMC_KERNEL_MAXWELL, PetscMax(rounds, 1)));
  PetscCall(SpartaBench(IMMIX_DSMC_KERNEL_HARD_SPHERES, PetscMax(rounds, 1)));
  PetscCall(PetscFinalize());
  return 0;
}
