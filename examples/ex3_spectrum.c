static const char help[] = "Spectrum of the linearised collision operator about the homogeneous cooling state.\n"
                           "Options: the mixture (-d -mu -x1 -alpha...), -degree N, -spectrum_assembly block|sector|cartesian, -eps_*.\n\n";

/*
   Example 3: the modes of the linearised Boltzmann operator on moments of degree <= N,
   diagonalised with SLEPc; hydrodynamic modes are labelled, and the slowest kinetic mode
   is compared with them (hydrodynamics needs the kinetic modes to decay faster).
     cc ex3_spectrum.c $(pkg-config --cflags --libs immix) -o ex3
     ./ex3 -d 2 -alpha11 0.9 -alpha12 0.9 -alpha22 0.6 -x1 1e-4 -mu 15 -degree 6
*/
#include <immix.h>

int main(int argc, char **argv)
{
  ImmixContext     ctx;
  ImmixMixture     mix;
  ImmixSpectrum    sp;
  const ImmixMode *modes;
  PetscInt         n;
  PetscReal        slowest_kinetic = -PETSC_MAX_REAL, temperature = 0;

  PetscFunctionBeginUser;
  PetscCall(ImmixInitialize(&argc, &argv, NULL, help));
  PetscCall(ImmixContextCreate(PETSC_COMM_WORLD, &ctx));
  PetscCall(ImmixMixtureSetDefaults(&mix));
  PetscCall(ImmixMixtureSetContext(&mix, ctx));
  PetscCall(ImmixMixtureSetFromOptions(&mix));

  PetscCall(ImmixSpectrumCreate(PETSC_COMM_WORLD, &sp));
  PetscCall(ImmixSpectrumSetDegree(sp, 4));
  PetscCall(ImmixSpectrumSetFromOptions(sp));
  PetscCall(ImmixSpectrumCompute(sp, &mix));
  PetscCall(ImmixSpectrumGetModes(sp, &n, &modes));

  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "%" PetscInt_FMT " modes (rates in units of nu)\n", n));
  for (PetscInt k = 0; k < n; k++) {
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "mode %-18s degree %" PetscInt_FMT " ell %2" PetscInt_FMT "  %.10g %+.3gi\n", modes[k].name, modes[k].degree, modes[k].ell, (double)modes[k].re, (double)modes[k].im));
    if (modes[k].hydrodynamic && !strcmp(modes[k].name, "temperature")) temperature = modes[k].re;
    if (!modes[k].hydrodynamic) slowest_kinetic = PetscMax(slowest_kinetic, modes[k].re);
  }
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "temperature %.12g\nslowest_kinetic %.12g\nscale_separation %s\n", (double)temperature, (double)slowest_kinetic, slowest_kinetic < temperature ? "yes" : "no"));

  PetscCall(ImmixSpectrumDestroy(&sp));
  PetscCall(ImmixContextDestroy(&ctx));
  PetscCall(ImmixFinalize());
  return 0;
}
