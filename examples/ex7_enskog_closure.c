static const char help[] = "Enskog (GHD, M = 1) closure over a field of cells, SI units.\n"
                           "Options: -n cells (default 1000000), -alpha restitution (default 0.9).\n\n";

/*
   Example 7: the dense-granular closure a CFD code calls once per time step: a binary bed of
   1 mm and 2 mm glass beads (2500 kg/m^3), volume fractions and granular temperature varying
   over a field of cells; pressure, viscosities, conductivity, thermal diffusion and cooling rate
   come back per cell, in SI units.  Cells where only one species is present use the one-species
   theory; the last cell holds species 2 alone, and its shear viscosity is printed reduced by
   eta_0 = (5/(16 sigma^2)) sqrt(m T/pi) (Garzo-Dufty 1999: eta/eta_0 is a function of phi and alpha).
     cc ex7_enskog_closure.c $(pkg-config --cflags --libs immix) -o ex7
     ./ex7 -n 1000000
*/
#include <immix.h>

int main(int argc, char **argv)
{
  PetscInt           n = 1000000;
  PetscReal          alpha = 0.9, sigma[2] = {1e-3, 2e-3}, rho[2] = {2500, 2500}, au[3], *phi, *T, m2;
  ImmixEnskogClosure cl;
  ImmixEnskogSI     *out;
  PetscLogDouble     t0, t1;

  PetscFunctionBeginUser;
  PetscCall(ImmixInitialize(&argc, &argv, NULL, help));
  PetscCall(PetscOptionsGetInt(NULL, NULL, "-n", &n, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-alpha", &alpha, NULL));
  PetscCheck(n >= 2, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "-n %" PetscInt_FMT ": at least 2 cells", n);
  au[0] = au[1] = au[2] = alpha;
  PetscCall(PetscMalloc3(2 * n, &phi, n, &T, n, &out));
  m2 = rho[1] * PETSC_PI / 6 * sigma[1] * sigma[1] * sigma[1];
  for (PetscInt k = 0; k < n; k++) { /* a bed: solids fraction 0.05 .. 0.55 along the field, fines fraction 0.3, T ~ 1e-3 m^2/s^2 * m2 */
    PetscReal f = 0.05 + 0.5 * (PetscReal)k / (n - 1);
    phi[2 * k]     = 0.3 * f;
    phi[2 * k + 1] = 0.7 * f;
    T[k]           = m2 * 1e-3 * (1 + 0.5 * PetscSinReal(1e-4 * k));
  }
  phi[2 * (n - 1)] = 0; phi[2 * (n - 1) + 1] = 0.3; /* the last cell: species 2 alone at phi = 0.3 */
  PetscCall(ImmixEnskogClosureSetUp(&cl, 2, sigma, rho, au));
  PetscCall(ImmixEnskogClosureEvaluate(&cl, n, phi, T, out)); /* the first time step (touches the memory) */
  PetscCall(PetscTime(&t0));
  PetscCall(ImmixEnskogClosureEvaluate(&cl, n, phi, T, out));
  PetscCall(PetscTime(&t1));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "cells %" PetscInt_FMT "\nevaluations_per_s %.3g\n", n, n / (t1 - t0)));
  {
    PetscInt k = n / 2;
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "mid_cell_phi %.6g\nmid_p_Pa %.6g\nmid_eta_Pa_s %.6g\nmid_bulk_Pa_s %.6g\nmid_lambda %.6g\nmid_zeta0_per_s %.6g\nmid_zetaU %.6g\nmid_T1_T2 %.10g\n", (double)(phi[2 * k] + phi[2 * k + 1]), (double)out[k].p, (double)out[k].eta, (double)out[k].bulk, (double)out[k].lambda, (double)out[k].zeta0, (double)out[k].zetaU, (double)(out[k].T[0] / out[k].T[1])));
  }
  {
    PetscInt  k    = n - 1;
    PetscReal eta0 = 5 / (16 * sigma[1] * sigma[1]) * PetscSqrtReal(m2 * T[k] / PETSC_PI);
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "single_phi %.10g\nsingle_alpha %.10g\nsingle_eta_over_eta0 %.15g\nsingle_bulk_over_eta0 %.15g\n", (double)phi[2 * k + 1], (double)alpha, (double)(out[k].eta / eta0), (double)(out[k].bulk / eta0)));
  }
  PetscCall(PetscFree3(phi, T, out));
  PetscCall(ImmixFinalize());
  return 0;
}
