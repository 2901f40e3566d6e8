/*
   Self-diffusion of tagged impurities (src/transport/self_diffusion.c):
   - the engine's relaxation rate r equals its closed form [x1 (1+a11)/2 + x2 mu21 (1+a12)]/d
   - disordered tracer limit: D_self/D0 -> eq. 4.4 (the transport module's tracer D/D0)
   - ordered phase: x1 D_self/D0 tends to a finite limit (D_self ~ 1/x1), while the
     Chapman-Enskog D (eq. 4.13) stays finite
   - elastic limit: D_self/D0 = 2 mu21/(x1 + 2 x2 mu21) (-> 1 as x1 -> 0, eq. 5.1)
*/
#include <immix/transport.h>
#include <immix/hcs.h>
#include "check.h"
#include "fixtures.h"

static PetscErrorCode SelfAt(ImmixMixture m, PetscReal x1, PetscReal *Ds)
{
  ImmixHCS h;

  PetscFunctionBegin;
  m.x1 = x1;
  PetscCall(ImmixMixtureSetUp(&m));
  PetscCall(ImmixHCSCompute(&m, &h));
  PetscCall(ImmixTransportSelfDiffusion(&m, h.lambda, h.p1_over_x1, Ds, NULL));
  PetscFunctionReturn(0);
}

int main(int argc, char **argv)
{
  PetscCall(PetscInitialize(&argc, &argv, NULL, NULL));
  {
    const ImmixMixture ms[] = {Mix(3, 4, 0.3, 0.7, 0.9, 0.6), Mix(2, 0.05, 1e-3, 0.9, 0.6, 0.9), Mix(5, 1.7, 0.8, 0.2, 0.5, 0.95)};
    for (int k = 0; k < 3; k++) {
      ImmixMixture m = ms[k];
      ImmixHCS     h;
      PetscReal    Ds, tc, r = (m.x[0] * (1 + m.alpha[0][0]) / 2 + m.x[1] * m.mred[1][0] * (1 + m.alpha[0][1])) / m.d;
      char         name[128];
      PetscCall(ImmixHCSCompute(&m, &h));
      PetscCall(ImmixTransportSelfDiffusion(&m, h.lambda, h.p1_over_x1, &Ds, &tc));
      PetscCall(PetscSNPrintf(name, sizeof(name), "self-diffusion rate from the engine = closed form r, d=%d mu=%g", (int)m.d, (double)m.mu));
      CheckClose(name, 1 / tc, r + h.lambda / 2, 1e-13, 1e-15);
      CheckClose("D_self/D0 = (2 mu21/d)(T1/T)/(r + lambda/2)", Ds, 2 * m.mred[1][0] / m.d * h.p1_over_x1 / (r + h.lambda / 2), 1e-12, 0);
    }
  }
  { /* disordered tracer limit: eq. 4.4 */
    ImmixMixture m = Mix(2, 1, 0, 0.9, 0.6, 0.9), t = m;
    PetscReal    D44, Ds;
    t.tracer = PETSC_TRUE;
    PetscCall(ImmixTransportTracerDiffusion(&t, &D44));
    PetscCall(SelfAt(m, 1e-12, &Ds));
    CheckClose("disordered (fig 3 system, mu = 1): D_self/D0 at x1 = 1e-12 -> eq. 4.4", Ds, D44, 1e-9, 0);
  }
  { /* ordered phase: D_self ~ 1/x1, D (4.13) finite */
    ImmixMixture m = Mix(2, 20, 0, 0.9, 0.6, 0.9), t = m;
    PetscReal    Da, Db, Dc, D413;
    t.tracer = PETSC_TRUE;
    PetscCall(ImmixTransportTracerDiffusion(&t, &D413));
    PetscCall(SelfAt(m, 1e-7, &Dc));
    PetscCall(SelfAt(m, 1e-8, &Da));
    PetscCall(SelfAt(m, 1e-9, &Db));
    /* x1 D_self = c0 + c1 x1 + ...: successive differences shrink tenfold (a finite limit) */
    CheckClose("ordered (mu = 20): x1 D_self/D0 converges linearly to a finite limit (difference ratio over x1 = 1e-7, 1e-8, 1e-9)", (1e-7 * Dc - 1e-8 * Da) / (1e-8 * Da - 1e-9 * Db), 10, 0.01, 0);
    CheckTrue("ordered (mu = 20): D_self/D0 at x1 = 1e-8 exceeds eq. 4.13 by > 1e6", Da > 1e6 * PetscAbsReal(D413));
  }
  { /* elastic */
    ImmixMixture m = Mix(3, 3, 0.01, 1, 1, 1);
    PetscReal    Ds, mu21 = m.mred[1][0];
    PetscCall(SelfAt(m, 0.01, &Ds));
    CheckClose("elastic d=3 mu=3 x1=0.01: D_self/D0 = 2 mu21/(x1 + 2 x2 mu21)", Ds, 2 * mu21 / (0.01 + 2 * 0.99 * mu21), 1e-12, 0);
  }
  PetscCall(PetscFinalize());
  return CheckSummary("test_transport_self");
}
