/*
   Throughput of the s-species Navier-Stokes coefficients (ImmixTransportSolver: engine
   assembly, HCS, exact x-derivatives, three KSP solves with condition estimates) for
   s = 2 and s = 3 (and 4, 8 for scale), against the binary code (ImmixTransportSolver and
   ImmixTransportComputeDirect) in the same run, over a sweep in the mass of species 1
   (d = 3, alpha = 0.8, one ImmixContext shared by all).  Goal: >= 1e4 ternary points/s.
   Option: -n N (points per measurement, default 20000).
*/
#include <immix/multi.h>
#include <immix/transport.h>
#include "check.h"

static PetscErrorCode Mixture(PetscInt s, PetscInt k, PetscInt n, ImmixContext ctx, ImmixMixture *mix)
{
  PetscReal m[IMMIX_MAXS], x[IMMIX_MAXS], a[IMMIX_MAXS * (IMMIX_MAXS + 1) / 2];

  PetscFunctionBegin;
  for (PetscInt i = 0; i < s; i++) {
    m[i] = 1.0 + 0.5 * i;
    x[i] = (i == 0 ? 0.2 : 0.8 / (s - 1));
  }
  if (s == 1) x[0] = 1;
  m[0] = PetscExpReal(PetscLogReal(0.1) + (PetscLogReal(10.0) - PetscLogReal(0.1)) * k / (n - 1));
  for (PetscInt c = 0; c < s * (s + 1) / 2; c++) a[c] = 0.8;
  PetscCall(ImmixMixtureSetSpecies(mix, 3, s, m, x, a));
  mix->ctx = ctx;
  PetscFunctionReturn(0);
}

int main(int argc, char **argv)
{
  ImmixContext         ctx;
  ImmixTransportSolver  tr;
  ImmixTransportSolver bin;
  PetscInt             n = 20000, sizes[4] = {2, 3, 4, 8};
  PetscLogDouble       t0, t1;

  PetscCall(PetscInitialize(&argc, &argv, NULL, NULL));
  PetscCall(PetscOptionsGetInt(NULL, NULL, "-n", &n, NULL));
  n = PetscMax(n, 2);
  PetscCall(ImmixContextCreate(PETSC_COMM_SELF, &ctx));
  PetscCall(ImmixTransportSolverCreate(PETSC_COMM_SELF, &tr));
  PetscCall(ImmixTransportSolverSetFromOptions(tr));
  PetscCall(ImmixTransportSolverCreate(PETSC_COMM_SELF, &bin));
  PetscCall(ImmixTransportSolverSetFromOptions(bin));
  printf("bench_multi: %" PetscInt_FMT " state points per line (m_1 sweep 0.1..10, d = 3, alpha = 0.8, x_1 = 0.2), all coefficients + partials\n", n);
  for (int rep = 0; rep < 2; rep++) { /* rep 0 warms the engine cache up */
    for (int w = 0; w < 2; w++) {
      ImmixMixture   mix;
      ImmixTransport t;
      PetscCall(PetscTime(&t0));
      for (PetscInt k = 0; k < n; k++) {
        PetscCall(Mixture(2, k, n, ctx, &mix));
        if (w == 0) {
          PetscCall(ImmixTransportSolverSolve(bin, &mix));
          PetscCall(ImmixTransportSolverGetBinary(bin, &t));
        } else PetscCall(ImmixTransportComputeDirect(&mix, IMMIX_CUMULANT_GAUSSIAN, &t));
      }
      PetscCall(PetscTime(&t1));
      if (rep) printf("  binary code, %-28s %8.2f us/point  %8.0f points/s\n", w ? "direct (dense LU):" : "PETSc (ImmixTransportSolver):", 1e6 * (t1 - t0) / n, n / (t1 - t0));
    }
    for (int q = 0; q < 4; q++) {
      ImmixMixture mix;
      PetscInt     s = sizes[q], nn = s > 4 ? n / 10 : n;
      PetscCall(PetscTime(&t0));
      for (PetscInt k = 0; k < nn; k++) {
        PetscCall(Mixture(s, k, nn, ctx, &mix));
        PetscCall(ImmixTransportSolverSolve(tr, &mix));
      }
      PetscCall(PetscTime(&t1));
      if (rep) printf("  ImmixTransportSolver, s = %-2d (systems %3d, %2d, %3d): %8.2f us/point  %8.0f points/s%s\n", (int)s, (int)((s + 1) * (s - 1)), (int)s, (int)(s * (s + 1)), 1e6 * (t1 - t0) / nn, nn / (t1 - t0), s == 3 ? (nn / (t1 - t0) >= 1e4 ? "  (goal >= 1e4: met)" : "  (goal >= 1e4: NOT met)") : "");
    }
  }
  PetscCall(ImmixTransportSolverDestroy(&bin));
  PetscCall(ImmixTransportSolverDestroy(&tr));
  PetscCall(ImmixContextDestroy(&ctx));
  PetscCall(PetscFinalize());
  return 0;
}
