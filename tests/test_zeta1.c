/*
   Scalar Chapman-Enskog parts (src/transport_zeta1.c, docs/transport.md sect. 10):
   - first order: zeta_U and varpi_i vanish for the single gas (every x1), in the elastic
     limit and -- the result of the derivation, T.10.4 -- for every IMM mixture; the
     constraint x1 varpi_1 + x2 varpi_2 = 0; relabelling symmetry; finite as x1 -> 0 in
     both phases; the scalar operator (d/2)(lambda/2 - K) with K = tr Q - lambda (T.10.3)
     is positive (disordered phase)
   - second order (diagnostic of docs/spatial.md sect. 4): zeta^(2) = 0 for the single gas
     and the elastic mixture, nonzero for genuine mixtures, relabelling symmetry
     Z'[0] = -mu Z[0], Z'[1,2] = mu Z[1,2] (x1 -> x2 flips lap x1; the length unit
     sqrt(T/m2)/nu changes with the mass unit m2 -> m1 = mu)
*/
#include <immix/transport.h>
#include "check.h"
#include "fixtures.h"

static PetscErrorCode First(const ImmixMixture *m, PetscReal *zU, PetscReal v[2])
{
  ImmixHCS h;

  PetscFunctionBegin;
  PetscCall(ImmixHCSCompute(m, &h));
  PetscCall(ImmixTransportFirstOrderCooling(m, &h, zU, v));
  PetscFunctionReturn(0);
}

static PetscErrorCode CheckZeroFirst(const char *label, ImmixMixture m)
{
  PetscReal zU, v[2];
  char      name[200];

  PetscFunctionBegin;
  PetscCall(First(&m, &zU, v));
  PetscCall(PetscSNPrintf(name, sizeof(name), "%s d=%d mu=%g x1=%g: zeta_U = 0", label, (int)m.d, (double)m.mu, (double)m.x1));
  CheckClose(name, zU, 0, 0, 1e-14);
  PetscCall(PetscSNPrintf(name, sizeof(name), "%s d=%d mu=%g x1=%g: varpi_1 = varpi_2 = 0", label, (int)m.d, (double)m.mu, (double)m.x1));
  CheckClose(name, PetscAbsReal(v[0]) + PetscAbsReal(v[1]), 0, 0, 1e-13);
  PetscCall(PetscSNPrintf(name, sizeof(name), "%s d=%d mu=%g x1=%g: x1 varpi_1 + x2 varpi_2 = 0", label, (int)m.d, (double)m.mu, (double)m.x1));
  CheckClose(name, m.x[0] * v[0] + m.x[1] * v[1], 0, 0, 1e-14);
  PetscCall(PetscSNPrintf(name, sizeof(name), "%s d=%d mu=%g x1=%g: zeta_U, varpi_i finite", label, (int)m.d, (double)m.mu, (double)m.x1));
  CheckTrue(name, !PetscIsInfOrNanReal(zU) && !PetscIsInfOrNanReal(v[0]) && !PetscIsInfOrNanReal(v[1]));
  PetscFunctionReturn(0);
}

static PetscErrorCode CheckSwapFirst(ImmixMixture m)
{
  ImmixMixture s;
  PetscReal    zU, v[2], zs, vs[2];
  char         name[200];

  PetscFunctionBegin;
  PetscCall(ImmixMixtureSwapSpecies(&m, &s));
  PetscCall(First(&m, &zU, v));
  PetscCall(First(&s, &zs, vs));
  /* varpi ~ T/nu and zeta_U carry no mass unit (nu = A n sqrt(T)) */
  PetscCall(PetscSNPrintf(name, sizeof(name), "relabelling d=%d mu=%g x1=%g: varpi_1 = varpi_2', varpi_2 = varpi_1', zeta_U = zeta_U'", (int)m.d, (double)m.mu, (double)m.x1));
  CheckClose(name, PetscAbsReal(v[0] - vs[1]) + PetscAbsReal(v[1] - vs[0]) + PetscAbsReal(zU - zs), 0, 0, 1e-13);
  PetscFunctionReturn(0);
}

static PetscErrorCode Second(const ImmixMixture *m, PetscReal Z[3])
{
  ImmixTransport t;
  PetscReal      y[3];

  PetscFunctionBegin;
  PetscCall(ImmixTransportComputeDirect(m, IMMIX_CUMULANT_EXACT, &t));
  PetscCall(ImmixTransportSecondOrderCooling(m, &t, Z, y));
  PetscFunctionReturn(0);
}

static PetscErrorCode CheckSecond(ImmixMixture m, PetscBool zero)
{
  ImmixMixture s;
  PetscReal    Z[3], Zs[3];
  char         name[200];

  PetscFunctionBegin;
  PetscCall(Second(&m, Z));
  printf("# zeta^(2) d=%d mu=%g x1=%g alpha=(%g,%g,%g): Z = (%.9g, %.9g, %.9g) [lap x1, lap p/p, lap T/T]\n", (int)m.d, (double)m.mu, (double)m.x1, (double)m.alpha[0][0], (double)m.alpha[1][1], (double)m.alpha[0][1], Z[0], Z[1], Z[2]);
  if (zero) {
    PetscCall(PetscSNPrintf(name, sizeof(name), "zeta^(2) d=%d mu=%g x1=%g: vanishes (single gas / elastic)", (int)m.d, (double)m.mu, (double)m.x1));
    CheckClose(name, PetscAbsReal(Z[0]) + PetscAbsReal(Z[1]) + PetscAbsReal(Z[2]), 0, 0, 1e-12);
  } else {
    PetscCall(PetscSNPrintf(name, sizeof(name), "zeta^(2) d=%d mu=%g x1=%g: nonzero for a genuine inelastic mixture", (int)m.d, (double)m.mu, (double)m.x1));
    CheckTrue(name, PetscAbsReal(Z[1]) + PetscAbsReal(Z[2]) > 1e-3);
  }
  PetscCall(ImmixMixtureSwapSpecies(&m, &s));
  PetscCall(Second(&s, Zs));
  PetscCall(PetscSNPrintf(name, sizeof(name), "zeta^(2) relabelling d=%d mu=%g x1=%g: Z'[0] = -mu Z[0]", (int)m.d, (double)m.mu, (double)m.x1));
  CheckClose(name, Zs[0], -m.mu * Z[0], 1e-9, 1e-13);
  PetscCall(PetscSNPrintf(name, sizeof(name), "zeta^(2) relabelling d=%d mu=%g x1=%g: Z'[1] = mu Z[1]", (int)m.d, (double)m.mu, (double)m.x1));
  CheckClose(name, Zs[1], m.mu * Z[1], 1e-9, 1e-13);
  PetscCall(PetscSNPrintf(name, sizeof(name), "zeta^(2) relabelling d=%d mu=%g x1=%g: Z'[2] = mu Z[2]", (int)m.d, (double)m.mu, (double)m.x1));
  CheckClose(name, Zs[2], m.mu * Z[2], 1e-9, 1e-13);
  PetscFunctionReturn(0);
}

int main(int argc, char **argv)
{
  const PetscReal xs[] = {1e-12, 1e-6, 0.1, 0.3, 0.5, 0.9, 1 - 1e-9};

  PetscCall(PetscInitialize(&argc, &argv, NULL, NULL));
  for (size_t k = 0; k < sizeof(xs) / sizeof(xs[0]); k++) {
    PetscCall(CheckZeroFirst("single gas", Mix(3, 1.0, xs[k], 0.8, 0.8, 0.8)));
    PetscCall(CheckZeroFirst("single gas", Mix(2, 1.0, xs[k], 0.6, 0.6, 0.6)));
    PetscCall(CheckZeroFirst("elastic", Mix(3, 2.0, xs[k], 1, 1, 1)));
    PetscCall(CheckZeroFirst("mixture (T.10.4)", Mix(2, 1.0, xs[k], 0.9, 0.6, 0.9)));
    PetscCall(CheckZeroFirst("mixture (T.10.4)", Mix(3, 2.0, xs[k], 0.8, 0.8, 0.8)));
    PetscCall(CheckZeroFirst("mixture (T.10.4)", Mix(2, 5.0, xs[k], 0.9, 0.6, 0.9)));
  }
  /* x1 -> 0 in the ordered phase (d = 3, alpha = 0.8: mu+ = 18.05) */
  PetscCall(CheckZeroFirst("ordered tracer phase", Mix(3, 30.0, 1e-12, 0.8, 0.8, 0.8)));
  PetscCall(CheckSwapFirst(Mix(2, 5.0, 0.3, 0.9, 0.6, 0.9)));
  PetscCall(CheckSwapFirst(Mix(3, 2.0, 1e-8, 0.8, 0.7, 0.9)));
  PetscCall(CheckSecond(Mix(3, 1.0, 0.5, 0.8, 0.8, 0.8), PETSC_TRUE));
  PetscCall(CheckSecond(Mix(2, 1.0, 0.2, 0.6, 0.6, 0.6), PETSC_TRUE));
  PetscCall(CheckSecond(Mix(3, 2.0, 0.3, 1, 1, 1), PETSC_TRUE));
  PetscCall(CheckSecond(Mix(2, 1.0, 0.3, 0.9, 0.6, 0.9), PETSC_FALSE));
  PetscCall(CheckSecond(Mix(3, 2.0, 0.3, 0.8, 0.8, 0.8), PETSC_FALSE));
  PetscCall(CheckSecond(Mix(2, 5.0, 0.3, 0.9, 0.6, 0.9), PETSC_FALSE));
  PetscCall(PetscFinalize());
  return CheckSummary("test_zeta1");
}
