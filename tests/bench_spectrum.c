/*
   Cost of the spectrum against the truncation degree N for the three assemblies
   (block: 2x2 diagonal blocks; sector: one lower-triangular matrix per ell; cartesian:
   every monomial, no reduction), d = 2 and 3, one state point (fig. 3 / fig. 2 systems at
   x1 = 0.3 so that the HCS moments exist to high degree).  Prints the matrix sizes, the
   wall time of ImmixSpectrumCompute (engine + assembly + SLEPc) and checks that the three
   assemblies find the same slowest kinetic rate.
   Options: -nmax N (default 8), -cartesian_nmax N (default 6).
*/
#include <immix/spectrum.h>
#include <slepcsys.h>
#include "check.h"

static PetscErrorCode TimeOne(const ImmixMixture *m, PetscInt N, ImmixSpectrumAssembly a, double *sec, PetscReal *kmax, PetscInt *size)
{
  ImmixSpectrum    sp;
  const ImmixMode *md;
  PetscInt         n;
  PetscLogDouble   t0, t1;

  PetscFunctionBegin;
  PetscCall(ImmixSpectrumCreate(PETSC_COMM_SELF, &sp));
  PetscCall(ImmixSpectrumSetDegree(sp, N));
  PetscCall(ImmixSpectrumSetAssembly(sp, a));
  PetscCall(ImmixSpectrumSetUp(sp, m->d));
  PetscCall(PetscTime(&t0));
  PetscCall(ImmixSpectrumCompute(sp, m));
  PetscCall(PetscTime(&t1));
  PetscCall(ImmixSpectrumGetModes(sp, &n, &md));
  *kmax = -PETSC_MAX_REAL;
  for (PetscInt k = 0; k < n; k++)
    if (!md[k].hydrodynamic) *kmax = PetscMax(*kmax, md[k].re);
  if (a == IMMIX_ASSEMBLY_BLOCK) *size = 2;
  else if (a == IMMIX_ASSEMBLY_SECTOR) *size = ImmixSpectrumSectorSize(m->s, N % 2, N);
  else PetscCall(ImmixSpectrumCartesianSize(m->s, m->d, N, size));
  *sec = t1 - t0;
  PetscCall(ImmixSpectrumDestroy(&sp));
  PetscFunctionReturn(0);
}

int main(int argc, char **argv)
{
  PetscInt     nmax = 8, cmax = 6;
  ImmixContext ctx;

  PetscCall(SlepcInitialize(&argc, &argv, NULL, NULL));
  PetscCall(PetscOptionsGetInt(NULL, NULL, "-nmax", &nmax, NULL));
  PetscCall(PetscOptionsGetInt(NULL, NULL, "-cartesian_nmax", &cmax, NULL));
  PetscCall(ImmixContextCreate(PETSC_COMM_SELF, &ctx));
  printf("d\tN\tassembly\tlargest_matrix\tseconds\tslowest_kinetic\n");
  for (PetscInt d = 2; d <= 3; d++) {
    ImmixMixture m;
    PetscCall(ImmixMixtureSetDefaults(&m));
    PetscCall(ImmixMixtureSetContext(&m, ctx));
    m.d  = d;
    m.mu = 2.0;
    m.x1 = 0.3;
    m.alpha[0][0] = m.alpha[0][1] = m.alpha[1][0] = 0.9;
    m.alpha[1][1] = d == 2 ? 0.6 : 0.8;
    PetscCall(ImmixMixtureSetUp(&m));
    for (PetscInt N = 2; N <= nmax; N++) {
      PetscReal kb, ks, kc;
      double    tb, ts, tc;
      PetscInt  sb, ss, sc;
      char      name[128];
      PetscCall(TimeOne(&m, N, IMMIX_ASSEMBLY_BLOCK, &tb, &kb, &sb));
      PetscCall(TimeOne(&m, N, IMMIX_ASSEMBLY_SECTOR, &ts, &ks, &ss));
      printf("%d\t%d\tblock\t%d\t%.4f\t%.10f\n", (int)d, (int)N, (int)sb, tb, (double)kb);
      printf("%d\t%d\tsector\t%d\t%.4f\t%.10f\n", (int)d, (int)N, (int)ss, ts, (double)ks);
      PetscCall(PetscSNPrintf(name, sizeof(name), "d=%d N=%d: sector = block slowest kinetic rate", (int)d, (int)N));
      CheckClose(name, ks, kb, 1e-9, 1e-12);
      if (N <= cmax) {
        PetscCall(TimeOne(&m, N, IMMIX_ASSEMBLY_CARTESIAN, &tc, &kc, &sc));
        printf("%d\t%d\tcartesian\t%d\t%.4f\t%.10f\n", (int)d, (int)N, (int)sc, tc, (double)kc);
        PetscCall(PetscSNPrintf(name, sizeof(name), "d=%d N=%d: cartesian = block slowest kinetic rate", (int)d, (int)N));
        CheckClose(name, kc, kb, 1e-8, 1e-11);
      }
      fflush(stdout);
    }
  }
  PetscCall(ImmixContextDestroy(&ctx));
  PetscCall(SlepcFinalize());
  return CheckSummary("bench_spectrum");
}
