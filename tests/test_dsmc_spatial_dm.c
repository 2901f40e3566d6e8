/*
   The decomposed spatial DSMC (include/immix/dsmc_spatial_dm.h, docs/dsmc_spatial.md sect. 9),
   on the ranks of PETSC_COMM_WORLD (tests/run.sh: one rank; tests/cli_dsmc_spatial_mpi.sh:
   two and three):
   - Philox4x32-10 against Random123's published known-answer vectors;
   - conservation across ranks per collision step and per streaming step (mass, momentum,
     energy + bookkept dissipation, the number of particles, every particle in a cell its
     rank owns), for an inelastic binary d = 3 and a ternary d = 2 mixture;
   - physics (skipped with -conservation_only): the cooling exponent of a single gas against
     lambda_N (3 sigma, as test_dsmc_spatial), and the decay rate of a shear wave against the
     single-rank code's on the same system (difference within 3 combined sigma).
*/
#include <immix/dsmc_spatial_dm.h>
#include <gsl/gsl_rng.h>
#include "dsmc/spatialimpl.h"
#include "check.h"

static void Philox(void)
{
  const uint32_t ctr[3][4] = {{0, 0, 0, 0}, {0xffffffffu, 0xffffffffu, 0xffffffffu, 0xffffffffu}, {0x243f6a88u, 0x85a308d3u, 0x13198a2eu, 0x03707344u}};
  const uint32_t key[3][2] = {{0, 0}, {0xffffffffu, 0xffffffffu}, {0xa4093822u, 0x299f31d0u}};
  const uint32_t want[3][4] = {{0x6627e8d5u, 0xe169c58du, 0xbc57ac4cu, 0x9b00dbd8u}, {0x408f276du, 0x41c83b0eu, 0xa20bc7c6u, 0x6d5451fdu}, {0xd16cfe09u, 0x94fdccebu, 0x5001e420u, 0x24126ea1u}};
  gsl_rng       *r;
  double         S = 0, S2 = 0;
  for (int t = 0; t < 3; t++) {
    uint32_t out[4];
    char     nm[128];
    ImmixDSMCSpatialPhiloxBlock(ctr[t], key[t], out);
    snprintf(nm, sizeof(nm), "Philox4x32-10 known-answer vector %d (Random123 kat_vectors)", t + 1);
    CheckTrue(nm, out[0] == want[t][0] && out[1] == want[t][1] && out[2] == want[t][2] && out[3] == want[t][3]);
  }
  /* as a GSL generator: mean and variance of 1e6 uniforms, 5 sigma */
  r = gsl_rng_alloc(ImmixDSMCSpatialPhilox);
  ImmixDSMCSpatialStreamSet(r, 7, IMMIX_DSMCS_STREAM_COLLIDE, 12345, 3);
  for (int i = 0; i < 1000000; i++) {
    const double x = gsl_rng_uniform(r);
    S += x;
    S2 += x * x;
  }
  CheckClose("Philox as a gsl_rng: mean of 1e6 uniforms = 1/2 (5 sigma)", S / 1e6, 0.5, 0, 5 * sqrt(1.0 / 12 / 1e6));
  CheckClose("Philox as a gsl_rng: <x^2> of 1e6 uniforms = 1/3 (5 sigma)", S2 / 1e6, 1.0 / 3, 0, 5 * sqrt(4.0 / 45 / 1e6));
  {
    uint32_t a, b;
    ImmixDSMCSpatialStreamSet(r, 7, IMMIX_DSMCS_STREAM_COLLIDE, 12345, 3);
    a = (uint32_t)gsl_rng_get(r);
    ImmixDSMCSpatialStreamSet(r, 7, IMMIX_DSMCS_STREAM_COLLIDE, 12346, 3);
    b = (uint32_t)gsl_rng_get(r);
    CheckTrue("Philox streams: resetting a stream repeats it, the neighbouring cell's differs", a != b && (ImmixDSMCSpatialStreamSet(r, 7, IMMIX_DSMCS_STREAM_COLLIDE, 12345, 3), (uint32_t)gsl_rng_get(r) == a));
  }
  gsl_rng_free(r);
}

static PetscErrorCode Conservation(const ImmixMixture *mix, ImmixDSMCSpatialMigrate migrate, const char *name0)
{
  ImmixDSMCSpatialParams par;
  ImmixDSMCSpatialSwarm  g;
  PetscReal              M0, P0[IMMIX_MAXD], E0, L0, M1, P1[IMMIX_MAXD], E1, L1, M2, P2[IMMIX_MAXD], E2, L2, nc, dP = 0, scale;
  PetscInt               nl, ntot;
  PetscBool              own, allown;
  PetscMPIInt            size;
  char                   nm[256], name[160];

  PetscFunctionBegin;
  PetscCall(PetscSNPrintf(name, sizeof(name), "%s, migration %s", name0, ImmixDSMCSpatialMigrates[migrate]));
  PetscCallMPI(MPI_Comm_size(PETSC_COMM_WORLD, &size));
  PetscCall(ImmixDSMCSpatialParamsSetDefaults(&par));
  par.N      = 4000;
  par.ncells = 40;
  par.L      = 10;
  PetscCall(ImmixDSMCSpatialSwarmCreate(PETSC_COMM_WORLD, mix, &par, migrate, 7, &g));
  PetscCall(ImmixDSMCSpatialSwarmTotals(g, &M0, P0, &E0, &L0));
  PetscCall(ImmixDSMCSpatialSwarmCollide(g, 1.0, &nc));
  PetscCall(ImmixDSMCSpatialSwarmTotals(g, &M1, P1, &E1, &L1));
  scale = sqrt(M0 * 2 * E0);
  for (PetscInt l = 0; l < mix->d; l++) dP = PetscMax(dP, PetscAbsReal(P1[l] - P0[l]));
  PetscCall(PetscSNPrintf(nm, sizeof(nm), "%s, %d ranks: one collision step (%.0f pairs): momentum change / sqrt(M 2E)", name, size, (double)nc));
  CheckClose(nm, dP / scale, 0, 0, 1e-12);
  PetscCall(PetscSNPrintf(nm, sizeof(nm), "%s, %d ranks: collisions: E_after + dissipated = E_before", name, size));
  CheckClose(nm, E1 + (L1 - L0), E0, 1e-12, 0);
  PetscCall(PetscSNPrintf(nm, sizeof(nm), "%s, %d ranks: collisions: mass", name, size));
  CheckClose(nm, M1, M0, 1e-12, 0);
  PetscCall(PetscSNPrintf(nm, sizeof(nm), "%s, %d ranks: about N/2 pair collisions per unit tau", name, size));
  CheckClose(nm, nc / (0.5 * par.N), 1, 0.05, 0);
  for (int t = 0; t < 5; t++) PetscCall(ImmixDSMCSpatialSwarmStream(g, 0.7, -0.1)); /* 5 flights of about 0.5 l: many particles change rank */
  PetscCall(ImmixDSMCSpatialSwarmTotals(g, &M2, P2, &E2, &L2));
  dP = 0;
  for (PetscInt l = 0; l < mix->d; l++) dP = PetscMax(dP, PetscAbsReal(P2[l] - P1[l]));
  PetscCall(PetscSNPrintf(nm, sizeof(nm), "%s, %d ranks: 5 streaming steps with migration: momentum, energy, mass unchanged (to the rounding of the changed sum order)", name, size));
  CheckClose(nm, dP / scale + PetscAbsReal(E2 - E1) / E1 + PetscAbsReal(M2 - M1) / M1, 0, 0, 1e-13);
  PetscCall(ImmixDSMCSpatialSwarmLocalCheck(g, &nl, &own));
  PetscCallMPI(MPI_Allreduce(&nl, &ntot, 1, MPIU_INT, MPI_SUM, PETSC_COMM_WORLD));
  PetscCallMPI(MPI_Allreduce(&own, &allown, 1, MPIU_BOOL, MPI_LAND, PETSC_COMM_WORLD));
  PetscCall(PetscSNPrintf(nm, sizeof(nm), "%s, %d ranks: after migration all %" PetscInt_FMT " particles present, each in a cell of its rank", name, size, ntot));
  CheckTrue(nm, ntot == par.N && allown);
  {
    ImmixDSMCSpatialSwarmStats st;
    PetscCall(ImmixDSMCSpatialSwarmGetStats(g, &st));
    PetscCall(PetscSNPrintf(nm, sizeof(nm), "%s, %d ranks: particles sent to other ranks in 5 steps: %.0f (> 0 on several ranks)", name, size, st.sent));
    CheckTrue(nm, size == 1 ? st.sent == 0 : st.sent > 0);
  }
  PetscCall(ImmixDSMCSpatialSwarmDestroy(&g));
  PetscFunctionReturn(0);
}

/* SD.10 with the smoothed estimate: lambda_N = -(1 - alpha^2)/(2d) N/(N - 1) */
static PetscErrorCode Cooling(void)
{
  ImmixMixture           mix;
  ImmixDSMCSpatialParams par;
  ImmixDSMCSpatialData   dat;
  const PetscReal        alpha = 0.7;
  PetscReal              want;
  char                   nm[256];

  PetscFunctionBegin;
  PetscCall(ImmixMixtureSetValues(&mix, 3, 1, 0.5, alpha, alpha, alpha));
  PetscCall(ImmixDSMCSpatialParamsSetDefaults(&par));
  par.N = 8000, par.ncells = 200, par.L = 10, par.replicas = 6, par.tau_equil = 5, par.tau_run = 40, par.wave = IMMIX_DSMCS_NONE, par.seed = 2026;
  want = -(1 - alpha * alpha) / (2 * 3) * par.N / (par.N - 1.0);
  PetscCall(ImmixDSMCSpatialRunDecomposed(PETSC_COMM_WORLD, &mix, &par, IMMIX_DSMCS_MIGRATE_NEIGHBOUR, &dat, NULL));
  PetscCall(PetscSNPrintf(nm, sizeof(nm), "decomposed: single gas d = 3 alpha = 0.7, N = 8000, 200 cells, theta_tau 1, 6 replicas seeds 2026+r: lambda = %.6f +- %.6f vs lambda_N, 3 sigma", (double)dat.lambda_mean, (double)dat.lambda_err));
  CheckClose(nm, dat.lambda_mean, want, 0, 3 * dat.lambda_err);
  PetscCall(ImmixDSMCSpatialDataFree(&dat));
  PetscFunctionReturn(0);
}

/* the decay rate of the k_1 shear wave, decomposed vs single-rank code (independent streams) */
static PetscErrorCode ShearAgainstSingle(void)
{
  ImmixMixture           mix;
  ImmixDSMCSpatialParams par;
  ImmixDSMCSpatialData   d1, d2;
  PetscReal              s1, e1, s2, e2, t1;
  PetscBool              ok1, ok2;
  char                   nm[256];

  PetscFunctionBegin;
  PetscCall(ImmixMixtureSetValues(&mix, 3, 1, 0.5, 1, 1, 1));
  PetscCall(ImmixDSMCSpatialParamsSetDefaults(&par));
  par.N = 10000, par.ncells = 100, par.L = 50, par.replicas = 8, par.tau_equil = 2, par.tau_run = 40, par.amp = 0.1, par.nmodes = 1, par.seed = 31;
  par.wave = IMMIX_DSMCS_SHEAR;
  PetscCall(ImmixDSMCSpatialRun(PETSC_COMM_SELF, &mix, &par, &d1));
  PetscCall(ImmixDSMCSpatialRunDecomposed(PETSC_COMM_WORLD, &mix, &par, IMMIX_DSMCS_MIGRATE_NEIGHBOUR, &d2, NULL));
  PetscCall(ImmixDSMCSpatialFitRate(&d1, 0, 2.0, 1.5, &s1, &e1, &t1, &ok1));
  PetscCall(ImmixDSMCSpatialFitRate(&d2, 0, 2.0, 1.5, &s2, &e2, &t1, &ok2));
  PetscCall(PetscSNPrintf(nm, sizeof(nm), "elastic d = 3 shear wave k l = %.4f, N = 1e4, 100 cells, 8 replicas seeds 31+r: decomposed rate %.5f +- %.5f vs single-rank %.5f +- %.5f, 3 combined sigma", (double)d1.k[0], (double)s2, (double)e2, (double)s1, (double)e1));
  CheckTrue(nm, ok1 && ok2);
  CheckClose(nm, s2, s1, 0, 3 * sqrt(e1 * e1 + e2 * e2));
  PetscCall(ImmixDSMCSpatialDataFree(&d1));
  PetscCall(ImmixDSMCSpatialDataFree(&d2));
  PetscFunctionReturn(0);
}

int main(int argc, char **argv)
{
  ImmixMixture mix;
  PetscBool    conly = PETSC_FALSE;

  PetscCall(PetscInitialize(&argc, &argv, NULL, NULL));
  PetscCall(PetscOptionsGetBool(NULL, NULL, "-conservation_only", &conly, NULL));
  Philox();
  PetscCall(ImmixMixtureSetValues(&mix, 3, 3, 0.3, 0.8, 0.7, 0.6));
  PetscCall(Conservation(&mix, IMMIX_DSMCS_MIGRATE_NEIGHBOUR, "d = 3 binary mu = 3 inelastic"));
  PetscCall(Conservation(&mix, IMMIX_DSMCS_MIGRATE_DMSWARM, "d = 3 binary mu = 3 inelastic"));
  {
    PetscReal m[3] = {1, 2, 5}, x[3] = {0.2, 0.3, 0.5}, a[6] = {0.9, 0.8, 0.7, 0.85, 0.75, 0.6};
    PetscCall(ImmixMixtureSetDefaults(&mix));
    PetscCall(ImmixMixtureSetSpecies(&mix, 2, 3, m, x, a));
    PetscCall(Conservation(&mix, IMMIX_DSMCS_MIGRATE_NEIGHBOUR, "d = 2 ternary inelastic"));
  }
  if (!conly) {
    PetscCall(Cooling());
    PetscCall(ShearAgainstSingle());
  }
  PetscCall(PetscFinalize());
  return CheckSummary("test_dsmc_spatial_dm");
}
