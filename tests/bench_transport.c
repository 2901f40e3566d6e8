/*
   Cost per state point of all seven Navier-Stokes coefficients (plus partials), over a
   sweep in mu (d = 3, x1 = 0.2, alpha = 0.8): PETSc path (ImmixTransportSolver: dense
   Mats + KSP preonly/LU, objects reused across the sweep) against the direct path (same
   engine assembly, the dense LU of src/core/dense.c on stack arrays).  Also the assembly alone (engine + HCS +
   exact derivatives), so that the solver overhead is visible.  Both paths must agree.
   Goals (issue 3): PETSc within 5x of direct, >= 1e4 points/s.
   Option: -n N (points, default 20000).
*/
#include <immix/transport.h>
#include "check.h"

int main(int argc, char **argv)
{
  ImmixTransportSolver sol;
  ImmixContext         ctx;
  ImmixMixture         m;
  PetscInt             n = 20000;
  PetscLogDouble       t0, t1, tp = 0, td = 0, ta = 0;
  double               maxdiff = 0;

  PetscCall(PetscInitialize(&argc, &argv, NULL, NULL));
  PetscCall(PetscOptionsGetInt(NULL, NULL, "-n", &n, NULL));
  PetscCall(ImmixContextCreate(PETSC_COMM_SELF, &ctx)); /* the engine's cache */
  PetscCall(ImmixMixtureSetDefaults(&m));
  PetscCall(ImmixMixtureSetContext(&m, ctx));
  m.d = 3;
  m.x1 = 0.2;
  m.alpha[0][0] = m.alpha[1][1] = m.alpha[0][1] = m.alpha[1][0] = 0.8;
  PetscCall(ImmixTransportSolverCreate(PETSC_COMM_SELF, &sol));
  PetscCall(ImmixTransportSolverSetFromOptions(sol));
  for (int rep = 0; rep < 2; rep++) { /* rep 0 warms up */
    tp = td = ta = 0;
    for (PetscInt k = 0; k < n; k++) {
      ImmixTransport        a, b;
      ImmixTransportSystems s;
      m.mu = PetscExpReal(PetscLogReal(0.1) + (PetscLogReal(10.0) - PetscLogReal(0.1)) * k / (n - 1));
      PetscCall(ImmixMixtureSetUp(&m));
      PetscCall(PetscTime(&t0));
      PetscCall(ImmixTransportSolverSolve(sol, &m));
      PetscCall(ImmixTransportSolverGetBinary(sol, &a));
      PetscCall(PetscTime(&t1));
      tp += t1 - t0;
      PetscCall(PetscTime(&t0));
      PetscCall(ImmixTransportComputeDirect(&m, IMMIX_CUMULANT_GAUSSIAN, &b));
      PetscCall(PetscTime(&t1));
      td += t1 - t0;
      PetscCall(PetscTime(&t0));
      PetscCall(ImmixTransportAssemble(&m, IMMIX_CUMULANT_GAUSSIAN, &s));
      PetscCall(PetscTime(&t1));
      ta += t1 - t0;
      {
        double va[] = {a.D, a.Dp, a.Dprime, a.eta, a.Dpp, a.L, a.kappa}, vb[] = {b.D, b.Dp, b.Dprime, b.eta, b.Dpp, b.L, b.kappa};
        for (int c = 0; c < 7; c++) maxdiff = PetscMax(maxdiff, PetscAbsReal(va[c] - vb[c]) / (1 + PetscAbsReal(vb[c])));
      }
    }
    if (!rep) n = PetscMax(n, 2);
  }
  printf("bench_transport: %" PetscInt_FMT " state points (mu sweep, d=3, x1=0.2, alpha=0.8), all seven coefficients + partials\n", n);
  printf("  assembly only (engine + HCS + exact derivatives): %8.2f us/point\n", 1e6 * ta / n);
  printf("  direct path  (assembly + dense LU 3x3, 2x2, 6x6):  %8.2f us/point  (%.0f points/s)\n", 1e6 * td / n, n / td);
  printf("  PETSc path   (assembly + KSP preonly/LU, reused):  %8.2f us/point  (%.0f points/s)\n", 1e6 * tp / n, n / tp);
  printf("  solver overhead per point: PETSc %.2f us, direct %.2f us\n", 1e6 * (tp - ta) / n, 1e6 * (td - ta) / n);
  printf("  ratio PETSc/direct = %.2f (goal <= 5); PETSc points/s = %.0f (goal >= 1e4); max rel. difference %.1e\n", tp / td, n / tp, maxdiff);
  CheckTrue("PETSc and direct paths agree to 1e-12", maxdiff < 1e-12);
  CheckTrue("PETSc path within 5x of the direct path", tp / td <= 5);
  CheckTrue("PETSc path >= 1e4 state points per second", n / tp >= 1e4);
  PetscCall(ImmixTransportSolverDestroy(&sol));
  PetscCall(ImmixContextDestroy(&ctx));
  PetscCall(PetscFinalize());
  return CheckSummary("bench_transport");
}
