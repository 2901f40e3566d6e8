/*
   Throughput of the Enskog closure (ImmixEnskogClosureEvaluate: GHD, M = 1, d = 3, SI units)
   on one core: the second pass over a field of cells (the first touches the memory) with volume fractions 0.01..0.5 and granular temperatures
   varying from cell to cell, one species and a binary (diameters 2 and 3 mm, material densities
   2500 and 1200 kg/m^3, restitution 0.8, 0.7, 0.9).  Goals (issue 18): >= 1e6 evaluations/s one
   species, >= 2e5 binary.  Option: -n N (cells, default 200000).
*/
#include <immix/enskog.h>
#include <time.h>

static double CPUSeconds(void)
{
  struct timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

static PetscErrorCode Run(PetscInt s, PetscInt n, const char *what, PetscReal goal)
{
  const PetscReal    sg[2] = {2e-3, 3e-3}, rh[2] = {2500, 1200}, au1[1] = {0.8}, au2[3] = {0.8, 0.7, 0.9};
  ImmixEnskogClosure cl;
  ImmixEnskogSI     *o;
  PetscReal         *phi, *T, sum = 0;
  PetscLogDouble     t0, t1, c0, c1;

  PetscFunctionBegin;
  PetscCall(PetscMalloc3(n * s, &phi, n, &T, n, &o));
  for (PetscInt k = 0; k < n; k++) {
    PetscReal f = 0.01 + 0.49 * (PetscReal)((k * 7919) % n) / n;
    for (PetscInt i = 0; i < s; i++) phi[k * s + i] = f * (i == 0 ? 0.4 : 0.6) * (s == 1 ? 2.5 : 1);
    T[k] = 1e-7 * (1 + 0.5 * PetscSinReal(0.001 * k));
  }
  PetscCall(ImmixEnskogClosureSetUp(&cl, s, s == 1 ? sg + 1 : sg, s == 1 ? rh + 1 : rh, s == 1 ? au1 : au2));
  PetscCall(ImmixEnskogClosureEvaluate(&cl, n, phi, T, o)); /* first pass: touches the output pages (as the first time step of a CFD run) */
  PetscCall(PetscTime(&t0));
  c0 = CPUSeconds();
  PetscCall(ImmixEnskogClosureEvaluate(&cl, n, phi, T, o));
  c1 = CPUSeconds();
  PetscCall(PetscTime(&t1));
  for (PetscInt k = 0; k < n; k++) sum += o[k].eta;
  PetscCall(PetscPrintf(PETSC_COMM_SELF, "enskog closure %s: %" PetscInt_FMT " cells, wall %.3f s, CPU %.3f s: %.3g evaluations per CPU second (goal %.0e; %.3g per wall second on this shared machine)  [checksum eta %.6g]\n", what, n, t1 - t0, c1 - c0, n / (c1 - c0), (double)goal, n / (t1 - t0), (double)sum));
  PetscCall(PetscFree3(phi, T, o));
  PetscFunctionReturn(0);
}

int main(int argc, char **argv)
{
  PetscInt n = 200000;

  PetscCall(PetscInitialize(&argc, &argv, NULL, NULL));
  PetscCall(PetscOptionsGetInt(NULL, NULL, "-n", &n, NULL));
  PetscCall(Run(1, n, "one species", 1e6));
  PetscCall(Run(2, n, "binary", 2e5));
  PetscCall(PetscFinalize());
  return 0;
}
