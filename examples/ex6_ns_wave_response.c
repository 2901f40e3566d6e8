static const char help[] = "Navier-Stokes initial-value response of the wave observables of immix dsmc-spatial (docs/dsmc_spatial.md sect. 5).\n"
                           "Options: the mixture (-d -mu -x1 -alpha...), -L box (l), -modes n, -wave concentration|heat,\n"
                           "-t0 fit start, -t1 a,b,c fit ends per harmonic (default: where the amplitude fell by exp(-decay)), -decay (1.5),\n"
                           "-tmax (60), -tprint interval of the printed curve (0: none).\n\n";

/*
   Example 6: the DSMC imposes a wave (SD.4) that is not an eigenvector of the Navier-Stokes
   matrix X.7, and fits ln a(tau) over a window (SD.6).  This program integrates the linear
   NS equations (ImmixSpatialNavierStokesMatrix, variables (x1, rn, pi, W)) from the same
   initial state and fits the same observable over the same window, so that a measured rate
   can be compared with what NS predicts for that fit, not only with one eigenvalue:
     concentration: positions redrawn at uniform n with delta x1 = x1 x2 A S and the HCS
       partial temperatures kept, so pi(0) = x1 x2 A (T1 - T2)/T; observable
       delta n1/n1 - delta n2/n2 = delta x1/(x1 x2);
     heat: isobaric, rn(0) = -A, theta(0) = A (pi = 0); observable the entropy wave
       (d/(d+2)) pi - rn (SD.5).
   The rate printed by immix dsmc-spatial (ns_rate) is the eigenvalue of the mode the wave
   is meant to excite (ImmixDSMCSpatialTheoryRate); the response itself is the library's
   ImmixDSMCSpatialTheoryResponse (include/immix/compare.h; ODE: GSL rk8pd), fitted here over
   the window where it has decayed by exp(-decay) (ImmixDSMCSpatialTheoryResponseRate).
     cc ex6_ns_wave_response.c $(pkg-config --cflags --libs immix) -o ex6
     ./ex6 -d 2 -alpha11 0.9 -alpha12 0.9 -alpha22 0.6 -mu 2 -x1 0.2 -L 50 -modes 3 -t0 1
*/
#include <immix.h>
#include <immix/dsmc_spatial.h>
#include <immix/compare.h>
#include <immix/spatial.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

int main(int argc, char **argv)
{
  ImmixContext           ctx;
  ImmixMixture           mix;
  ImmixDSMCSpatialTheory th;
  PetscReal              L = 50, t0 = 0, decay = 1.5, tmax = 60, tprint = 0, dts = 0.1, t1[16];
  PetscInt               nm = 3, nt1 = 16;
  PetscBool              has_t1 = PETSC_FALSE, conc;
  char                   wave[32] = "concentration";

  PetscFunctionBeginUser;
  PetscCall(ImmixInitialize(&argc, &argv, NULL, help));
  PetscCall(ImmixContextCreate(PETSC_COMM_WORLD, &ctx));
  PetscCall(ImmixMixtureSetDefaults(&mix));
  PetscCall(ImmixMixtureSetContext(&mix, ctx));
  PetscCall(ImmixMixtureSetFromOptions(&mix));
  PetscCall(ImmixMixtureSetUp(&mix));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-L", &L, NULL));
  PetscCall(PetscOptionsGetInt(NULL, NULL, "-modes", &nm, NULL));
  PetscCall(PetscOptionsGetString(NULL, NULL, "-wave", wave, sizeof(wave), NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-t0", &t0, NULL));
  PetscCall(PetscOptionsGetRealArray(NULL, NULL, "-t1", t1, &nt1, &has_t1));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-decay", &decay, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-tmax", &tmax, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-tprint", &tprint, NULL));
  conc = (PetscBool)!strcmp(wave, "concentration");
  PetscCheck(conc || !strcmp(wave, "heat"), PETSC_COMM_WORLD, PETSC_ERR_USER_INPUT, "-wave %s: concentration or heat", wave);
  PetscCheck(nm >= 1 && nm <= 16 && L > 0 && tmax > t0 && t0 >= 0, PETSC_COMM_WORLD, PETSC_ERR_USER_INPUT, "need 1 <= -modes <= 16, -L > 0, 0 <= -t0 < -tmax");
  PetscCall(ImmixDSMCSpatialTheoryCompute(&mix, &th));
  PetscCheck(th.ok, PETSC_COMM_WORLD, PETSC_ERR_USER_INPUT, "no NS theory for this mixture (binary with existing coefficients only)");
  {
    const double x1 = mix.x1, x2 = 1 - x1, T1 = th.hcs.p1_over_x1, T2 = (1 - x1 * T1) / x2;
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "# wave %s, L = %g l, T1/T = %.6f, T2/T = %.6f, lambda = %.8g; units nu, tau after the wave\n", wave, (double)L, T1, T2, (double)th.hcs.lambda));
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "# n\tk\tns_rate (eigenvalue)\tfit_t0\tfit_t1\tfitted_rate (NS response)\tratio\n"));
    for (PetscInt m = 1; m <= nm; m++) {
      const PetscReal k = 2 * PETSC_PI * m / L;
      const PetscInt  K = (PetscInt)llround(tmax / dts), i0 = (PetscInt)llround(t0 / dts);
      PetscReal       rate, fit, tend = has_t1 && m <= nt1 ? t1[m - 1] : tmax, tt[4096], an[4096];
      PetscInt        i1;
      PetscBool       ended = has_t1 && m <= nt1, ok;

      PetscCheck(K < 4096, PETSC_COMM_WORLD, PETSC_ERR_USER_INPUT, "-tmax %g: at most 4095 samples of %g", (double)tmax, (double)dts);
      PetscCall(ImmixDSMCSpatialTheoryRate(&mix, &th, conc ? IMMIX_DSMCS_CONCENTRATION : IMMIX_DSMCS_HEAT, k, &rate));
      for (PetscInt i = 0; i <= K; i++) tt[i] = i * dts;
      PetscCall(ImmixDSMCSpatialTheoryResponse(&mix, &th, conc ? IMMIX_DSMCS_CONCENTRATION : IMMIX_DSMCS_HEAT, k, K + 1, tt, an));
      for (PetscInt i = 0; i <= K; i++) {
        if (tprint > 0 && fmod(tt[i] + 1e-9, tprint) < 1e-6) PetscCall(PetscPrintf(PETSC_COMM_WORLD, "#   curve n %" PetscInt_FMT " tau %g a/a0 %.6f\n", m, (double)tt[i], (double)an[i]));
        if (!ended && i >= i0 && an[i0] > 0 && an[i] < an[i0] * exp(-decay)) ended = PETSC_TRUE, tend = tt[i];
      }
      i1 = PetscMin(K, (PetscInt)llround(tend / dts));
      PetscCall(ImmixDSMCSpatialTheoryResponseRate(&mix, &th, conc ? IMMIX_DSMCS_CONCENTRATION : IMMIX_DSMCS_HEAT, k, dts, i0, i1, &fit, &ok));
      if (ok) PetscCall(PetscPrintf(PETSC_COMM_WORLD, "%" PetscInt_FMT "\t%.6g\t%.6g\t%g\t%g\t%.6g\t%.7f\n", m, (double)k, (double)rate, (double)t0, (double)tend, (double)fit, (double)(fit / rate)));
      else PetscCall(PetscPrintf(PETSC_COMM_WORLD, "%" PetscInt_FMT "\t%.6g\t%.6g\t%g\t%g\tnone (fewer than 3 samples in the window, or a response <= 0)\tnone\n", m, (double)k, (double)rate, (double)t0, (double)tend));
    }
  }
  PetscCall(ImmixContextDestroy(&ctx));
  PetscCall(ImmixFinalize());
  return 0;
}
