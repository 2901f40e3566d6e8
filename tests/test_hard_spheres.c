/*
   Inelastic hard spheres: HCS and Navier-Stokes coefficients (src/collision/hard_spheres.c,
   docs/hard_spheres.md HS.8-HS.14) against independent routes:
   - single gas, first Sonine: a2 of van Noije & Ernst and zeta* = (d+2)(1-a^2)(1+3a2/16)/(4d)
     (converted: zeta/nu_HS = zeta* over eta_0, eta_0 in units p/nu_HS), d = 2..4
   - single gas, M = 1: the Brey-Dufty-Kim-Santos first-Sonine eta*, kappa* (d dimensions) and
     mu* with the a2 term of docs/hard_spheres.md sect. 8
   - elastic single gas, d = 3: the Sonine series of eta and kappa (M = 1..8) against
     Chapman & Cowling's converged ratios 1.016034 and 1.025218 (table printed)
   - mechanically equivalent species (binary, ternary) = single gas, every M; Dp = DT = 0,
     Dpp = 0, D = self-diffusion independent of the splitting
   - species splitting (binary -> ternary) and permutation of the first two labels
   - elastic mixtures: equipartition, a2 = 0, lambda = 0; Maxwellian HCS: equal HS.1 rates
   - HS.2 d w_ij/d T_i against a central finite difference of the HS.1 rates
   - the operations table filled by ImmixCollisionCreate_HardSpheres (struct filled by hand)
   - bad input: one-line errors for d = 1, orders out of range, order 0 transport, sigma <= 0
*/
#include <immix/hard_spheres.h>
#include "../src/collision/collisionimpl.h"
#include "check.h"

static PetscErrorCode Single(PetscInt d, PetscReal alpha, ImmixMixture *mix)
{
  PetscFunctionBegin;
  PetscCall(ImmixMixtureSetDefaults(mix));
  PetscCall(ImmixMixtureSetSpecies(mix, d, 1, (PetscReal[]){1}, (PetscReal[]){1}, (PetscReal[]){alpha}));
  PetscFunctionReturn(0);
}

static PetscReal A2VanNoijeErnst(PetscInt d, PetscReal a)
{
  return 16 * (1 - a) * (1 - 2 * a * a) / (9 + 24 * d - a * (41 - 8 * d) + 30 * a * a * (1 - a));
}

static PetscErrorCode SingleGasHCS(void)
{
  PetscFunctionBegin;
  for (PetscInt d = 2; d <= 4; d++)
    for (PetscReal a = 0.2; a < 1.0; a += 0.2) {
      ImmixMixture  mix;
      ImmixMultiHCS h;
      char          name[128];
      PetscReal     a2 = A2VanNoijeErnst(d, a), zs = (d + 2) * (1 - a * a) * (1 + 3 * a2 / 16) / (4.0 * d);
      PetscCall(Single(d, a, &mix));
      PetscCall(ImmixHardSpheresHCS(&mix, 1, &h));
      PetscCall(PetscSNPrintf(name, sizeof(name), "single gas d = %d alpha = %.1f: a2 = van Noije-Ernst", (int)d, (double)a));
      CheckClose(name, h.a2[0], a2, 1e-12, 1e-15);
      PetscCall(PetscSNPrintf(name, sizeof(name), "single gas d = %d alpha = %.1f: -lambda = zeta* (1 + 3 a2/16) / eta_0", (int)d, (double)a));
      CheckClose(name, -h.lambda, zs / ImmixHardSpheresEta0(d), 1e-12, 1e-15);
      PetscCall(ImmixHardSpheresHCS(&mix, 0, &h));
      PetscCall(PetscSNPrintf(name, sizeof(name), "single gas d = %d alpha = %.1f: Maxwellian HCS a2 = 0, zeta*(a2 = 0)", (int)d, (double)a));
      CheckTrue(name, h.a2[0] == 0 && PetscAbsReal(-h.lambda - (d + 2) * (1 - a * a) / (4.0 * d) / ImmixHardSpheresEta0(d)) < 1e-13);
    }
  PetscFunctionReturn(0);
}

/* BDKS first Sonine, d dimensions, reduced by eta_0, kappa_0 = d(d+2)/(2(d-1)) eta_0/m, mu* = n mu/(T kappa_0) */
static void BDKS(PetscInt d, PetscReal a, PetscReal *eta, PetscReal *kap, PetscReal *mu)
{
  PetscReal a2 = A2VanNoijeErnst(d, a), zs = (d + 2) * (1 - a * a) * (1 + 3 * a2 / 16) / (4.0 * d);
  PetscReal nue = 3.0 / (4 * d) * (1 - a + 2.0 * d / 3) * (1 + a) * (1 - a2 / 32);
  PetscReal nuk = (1 + a) / d * (0.5 * (d - 1) + 3.0 / 16 * (d + 8) * (1 - a) + (4 + 5 * d - 3 * (4 - d) * a) * a2 / 512);
  *eta = 1 / (nue - zs / 2);
  *kap = (d - 1.0) / d * (1 + 2 * a2) / (nuk - 2 * zs);
  /* mu* with the a2 source (d-1) a2/d of the grad-n equation (docs/hard_spheres.md sect. 8:
     the form 2 zeta*(kappa* + (d-1) a2/(2 d zeta*))/(2 nu_kappa* - 3 zeta*) differs by 2 on a2) */
  *mu = 2 * zs * (*kap + (d - 1.0) / (d * zs) * a2) / (2 * nuk - 3 * zs);
}

static PetscErrorCode SingleGasTransport(void)
{
  PetscFunctionBegin;
  for (PetscInt d = 2; d <= 3; d++)
    for (PetscReal a = 0.3; a < 1.01; a += 0.35) {
      ImmixMixture           mix;
      ImmixMultiCoefficients c;
      PetscReal              e, k, m, eta0 = ImmixHardSpheresEta0(d), kap0 = d * (d + 2) / (2.0 * (d - 1)) * eta0;
      char                   name[128];
      PetscCall(Single(d, a, &mix));
      PetscCall(ImmixHardSpheresTransport(&mix, 1, &c));
      BDKS(d, a, &e, &k, &m);
      /* q = -L grad p - kappa_p grad T = -kappa grad T - mu grad n: kappa = kappa_p + n L, mu = T L */
      PetscCall(PetscSNPrintf(name, sizeof(name), "single gas M = 1, d = %d, alpha = %.2f: eta/eta_0 = BDKS", (int)d, (double)a));
      CheckClose(name, c.eta / eta0, e, 1e-12, 0);
      PetscCall(PetscSNPrintf(name, sizeof(name), "single gas M = 1, d = %d, alpha = %.2f: kappa/kappa_0 = BDKS", (int)d, (double)a));
      CheckClose(name, (c.kappa + c.L) / kap0, k, 1e-12, 0);
      PetscCall(PetscSNPrintf(name, sizeof(name), "single gas M = 1, d = %d, alpha = %.2f: n mu/(T kappa_0) = BDKS", (int)d, (double)a));
      CheckClose(name, c.L / kap0, m, 1e-12, 1e-14);
    }
  PetscFunctionReturn(0);
}

static PetscErrorCode ChapmanCowling(void)
{
  ImmixMixture mix;
  PetscReal    e1 = 0, k1 = 0;

  PetscFunctionBegin;
  PetscCall(Single(3, 1.0, &mix));
  printf("elastic hard spheres d = 3, Sonine order M: eta_M/eta_1, kappa_M/kappa_1 (Chapman & Cowling: 1.016034, 1.025218)\n");
  printf("  M   eta_M/eta_1      kappa_M/kappa_1\n");
  for (PetscInt M = 1; M <= IMMIX_SONINE_MAX; M++) {
    ImmixMultiCoefficients c;
    PetscCall(ImmixHardSpheresTransport(&mix, M, &c));
    if (M == 1) { e1 = c.eta; k1 = c.kappa; }
    printf("  %d   %.9f      %.9f\n", (int)M, (double)(c.eta / e1), (double)(c.kappa / k1));
    if (M == IMMIX_SONINE_MAX) {
      CheckClose("elastic d = 3: eta_8/eta_1 = 1.016034 (Chapman & Cowling, 7 digits)", c.eta / e1, 1.016034, 0, 6e-7);
      CheckClose("elastic d = 3: kappa_8/kappa_1 = 1.025218 (Chapman & Cowling, 7 digits)", c.kappa / k1, 1.025218, 0, 6e-7);
    }
  }
  PetscFunctionReturn(0);
}

static PetscErrorCode Mix(PetscInt d, PetscInt s, const PetscReal m[], const PetscReal x[], const PetscReal au[], const PetscReal sg[], ImmixMixture *mix)
{
  PetscFunctionBegin;
  PetscCall(ImmixMixtureSetDefaults(mix));
  PetscCall(ImmixMixtureSetSpecies(mix, d, s, m, x, au));
  PetscCall(ImmixMixtureSetDiameters(mix, sg));
  PetscFunctionReturn(0);
}

/* HS.2: d w_ij/d T_i (T_j fixed) against a central finite difference of w_ij from HS.1, every
   pair of a ternary with unequal masses, diameters and temperatures, d = 2, 3, 5.  Step
   h = 1e-4 T_i: truncation ~ h^2 (second derivative)/6 ~ 1e-9 relative, rounding ~ 1e-12;
   tolerance 1e-7 relative. */
static PetscErrorCode PairRateDerivative(void)
{
  const PetscReal m[3] = {0.3, 2.5, 1}, x[3] = {0.2, 0.5, 0.3}, au[6] = {0.9, 0.8, 0.7, 0.6, 0.95, 0.85}, sg[3] = {0.7, 1.6, 1};
  const PetscReal T0[3] = {0.6, 1.7, 1.1};
  char            name[200];

  PetscFunctionBegin;
  for (PetscInt d = 2; d <= 5; d += (d == 3 ? 2 : 1)) {
    ImmixMixture    mix;
    ImmixMultiRates r, rp, rm;
    PetscCall(Mix(d, 3, m, x, au, sg, &mix));
    PetscCall(ImmixHardSpheresPairRates(&mix, T0, &r));
    for (PetscInt i = 0; i < 3; i++) {
      PetscReal       Tp[3] = {T0[0], T0[1], T0[2]}, Tm[3] = {T0[0], T0[1], T0[2]};
      const PetscReal h     = 1e-4 * T0[i];
      Tp[i] += h;
      Tm[i] -= h;
      PetscCall(ImmixHardSpheresPairRates(&mix, Tp, &rp));
      PetscCall(ImmixHardSpheresPairRates(&mix, Tm, &rm));
      for (PetscInt j = 0; j < 3; j++) {
        const PetscReal fd = (rp.w[i][j] - rm.w[i][j]) / (2 * h);
        PetscCall(PetscSNPrintf(name, sizeof(name), "HS.2 d w_%d%d/d T_%d (d = %d) = central finite difference of HS.1", (int)(i + 1), (int)(j + 1), (int)(i + 1), (int)d));
        CheckClose(name, r.dwdT[i][j], fd, 1e-7, 0);
      }
    }
  }
  PetscFunctionReturn(0);
}

static PetscErrorCode Equivalent(void)
{
  PetscFunctionBegin;
  for (PetscInt M = 1; M <= 3; M++) {
    const PetscReal a = 0.7;
    ImmixMixture    one, two, three;
    ImmixMultiCoefficients c1, c2, c3;
    ImmixMultiHCS   h1, h2;
    char            name[160];
    PetscCall(Single(3, a, &one));
    PetscCall(Mix(3, 2, (PetscReal[]){1, 1}, (PetscReal[]){0.3, 0.7}, (PetscReal[]){a, a, a}, (PetscReal[]){1, 1}, &two));
    PetscCall(Mix(3, 3, (PetscReal[]){1, 1, 1}, (PetscReal[]){0.2, 0.5, 0.3}, (PetscReal[]){a, a, a, a, a, a}, (PetscReal[]){1, 1, 1}, &three));
    PetscCall(ImmixHardSpheresHCS(&one, 1, &h1));
    PetscCall(ImmixHardSpheresHCS(&two, 1, &h2));
    if (M == 1) {
      CheckClose("equivalent binary: lambda = single gas", h2.lambda, h1.lambda, 1e-13, 0);
      CheckClose("equivalent binary: T_1/T = 1", h2.T[0], 1, 0, 1e-13);
      CheckClose("equivalent binary: a2_1 = single gas", h2.a2[0], h1.a2[0], 1e-12, 1e-15);
      CheckClose("equivalent binary: a2_2 = single gas", h2.a2[1], h1.a2[0], 1e-12, 1e-15);
    }
    PetscCall(ImmixHardSpheresTransport(&one, M, &c1));
    PetscCall(ImmixHardSpheresTransport(&two, M, &c2));
    PetscCall(ImmixHardSpheresTransport(&three, M, &c3));
    for (int k = 0; k < 2; k++) {
      ImmixMultiCoefficients *c = k ? &c3 : &c2;
      const char             *lab = k ? "ternary" : "binary";
      PetscCall(PetscSNPrintf(name, sizeof(name), "equivalent %s M = %d: eta = single gas", lab, (int)M));
      CheckClose(name, c->eta, c1.eta, 1e-10, 0);
      PetscCall(PetscSNPrintf(name, sizeof(name), "equivalent %s M = %d: kappa = single gas", lab, (int)M));
      CheckClose(name, c->kappa, c1.kappa, 1e-10, 0);
      PetscCall(PetscSNPrintf(name, sizeof(name), "equivalent %s M = %d: L = single gas", lab, (int)M));
      CheckClose(name, c->L, c1.L, 1e-9, 1e-13);
      PetscCall(PetscSNPrintf(name, sizeof(name), "equivalent %s M = %d: Dp_1 = DT_1 = 0, Dpp_1 = 0", lab, (int)M));
      CheckTrue(name, PetscAbsReal(c->Dp[0]) < 1e-12 && PetscAbsReal(c->DT[0]) < 1e-12 && PetscAbsReal(c->Dpp[0]) < 1e-9);
    }
    /* self-diffusion: m_i m_j n/rho D_ij with equal masses: the flux response to grad x_1 */
    PetscCall(PetscSNPrintf(name, sizeof(name), "equivalent M = %d: D_11 (binary) = D_11 (ternary, self-diffusion)", (int)M));
    CheckClose(name, c3.D[0][0], c2.D[0][0], 1e-9, 0);
  }
  PetscFunctionReturn(0);
}

static PetscErrorCode SplitAndPermute(void)
{
  /* binary (m 2.5, 1; sigma 1.6, 1) and the ternary with species 1 split 40/60 */
  const PetscReal a11 = 0.75, a12 = 0.85, a22 = 0.65, x1 = 0.35;
  ImmixMixture    b, t, tp;
  ImmixMultiHCS   hb, ht;

  PetscFunctionBegin;
  PetscCall(Mix(3, 2, (PetscReal[]){2.5, 1}, (PetscReal[]){x1, 1 - x1}, (PetscReal[]){a11, a12, a22}, (PetscReal[]){1.6, 1}, &b));
  PetscCall(Mix(3, 3, (PetscReal[]){2.5, 2.5, 1}, (PetscReal[]){0.4 * x1, 0.6 * x1, 1 - x1}, (PetscReal[]){a11, a11, a12, a11, a12, a22}, (PetscReal[]){1.6, 1.6, 1}, &t));
  PetscCall(Mix(3, 3, (PetscReal[]){2.5, 2.5, 1}, (PetscReal[]){0.6 * x1, 0.4 * x1, 1 - x1}, (PetscReal[]){a11, a11, a12, a11, a12, a22}, (PetscReal[]){1.6, 1.6, 1}, &tp));
  for (PetscInt order = 0; order <= 1; order++) {
    char name[128];
    PetscCall(ImmixHardSpheresHCS(&b, order, &hb));
    PetscCall(ImmixHardSpheresHCS(&t, order, &ht));
    PetscCall(PetscSNPrintf(name, sizeof(name), "splitting (HCS order %d): lambda, T_i, a2_i unchanged", (int)order));
    CheckTrue(name, PetscAbsReal(ht.lambda - hb.lambda) < 1e-12 * PetscAbsReal(hb.lambda) && PetscAbsReal(ht.T[0] - hb.T[0]) < 1e-12 && PetscAbsReal(ht.T[1] - hb.T[0]) < 1e-12 && PetscAbsReal(ht.T[2] - hb.T[1]) < 1e-12 && PetscAbsReal(ht.a2[1] - hb.a2[0]) < 1e-12 && PetscAbsReal(ht.a2[2] - hb.a2[1]) < 1e-12);
    PetscCall(PetscSNPrintf(name, sizeof(name), "HCS order %d: zeta_i equal at the HCS (all three species)", (int)order));
    {
      PetscReal z[3];
      PetscCall(ImmixHardSpheresCoolingRates(&t, ht.T, ht.a2, z, NULL));
      CheckTrue(name, PetscAbsReal(z[0] - z[2]) < 1e-12 && PetscAbsReal(z[1] - z[2]) < 1e-12 && PetscAbsReal(z[2] + ht.lambda) < 1e-14);
    }
  }
  for (PetscInt M = 1; M <= 2; M++) {
    ImmixMultiCoefficients cb, ct, ctp;
    char                   name[128];
    PetscCall(ImmixHardSpheresTransport(&b, M, &cb));
    PetscCall(ImmixHardSpheresTransport(&t, M, &ct));
    PetscCall(ImmixHardSpheresTransport(&tp, M, &ctp));
    PetscCall(PetscSNPrintf(name, sizeof(name), "splitting M = %d: eta = binary", (int)M));
    CheckClose(name, ct.eta, cb.eta, 1e-10, 0);
    PetscCall(PetscSNPrintf(name, sizeof(name), "splitting M = %d: kappa = binary", (int)M));
    CheckClose(name, ct.kappa, cb.kappa, 1e-9, 0);
    PetscCall(PetscSNPrintf(name, sizeof(name), "splitting M = %d: L = binary", (int)M));
    CheckClose(name, ct.L, cb.L, 1e-8, 1e-12);
    PetscCall(PetscSNPrintf(name, sizeof(name), "splitting M = %d: Dp_1 + Dp_2 = Dp_1 (binary)", (int)M));
    CheckClose(name, ct.Dp[0] + ct.Dp[1], cb.Dp[0], 1e-9, 1e-13);
    PetscCall(PetscSNPrintf(name, sizeof(name), "splitting M = %d: DT_1 + DT_2 = DT_1 (binary)", (int)M));
    CheckClose(name, ct.DT[0] + ct.DT[1], cb.DT[0], 1e-9, 1e-13);
    PetscCall(PetscSNPrintf(name, sizeof(name), "splitting M = %d: eta_1 + eta_2 = eta_1 (binary)", (int)M));
    CheckClose(name, ct.eta_i[0] + ct.eta_i[1], cb.eta_i[0], 1e-10, 0);
    /* fraction gradient: grad x_1 of the binary = 0.4, 0.6 grad x_1 of the split halves (HS.13 enters here) */
    PetscCall(PetscSNPrintf(name, sizeof(name), "splitting M = %d: mass-flux response to grad x_1, D_11 = sum_(i,j halves) f_j D_ij", (int)M));
    CheckClose(name, 0.4 * (ct.D[0][0] + ct.D[1][0]) + 0.6 * (ct.D[0][1] + ct.D[1][1]), cb.D[0][0], 1e-8, 0);
    PetscCall(PetscSNPrintf(name, sizeof(name), "splitting M = %d: Dufour response to grad x_1, Dpp_1 = 0.4 Dpp_1a + 0.6 Dpp_1b", (int)M));
    CheckClose(name, 0.4 * ct.Dpp[0] + 0.6 * ct.Dpp[1], cb.Dpp[0], 1e-8, 0);
    PetscCall(PetscSNPrintf(name, sizeof(name), "permutation M = %d: eta_1, kappa_1, L_1, Dp_1, DT_1 <-> species 2", (int)M));
    CheckTrue(name, PetscAbsReal(ct.eta_i[0] - ctp.eta_i[1]) < 1e-10 * ct.eta && PetscAbsReal(ct.kappa_i[0] - ctp.kappa_i[1]) < 1e-9 * ct.kappa && PetscAbsReal(ct.L_i[0] - ctp.L_i[1]) < 1e-9 * PetscAbsReal(ct.L) + 1e-13 && PetscAbsReal(ct.Dp[0] - ctp.Dp[1]) < 1e-9 * PetscAbsReal(cb.Dp[0]) && PetscAbsReal(ct.DT[0] - ctp.DT[1]) < 1e-9 * PetscAbsReal(cb.DT[0]) + 1e-14);
  }
  PetscFunctionReturn(0);
}

static PetscErrorCode Elastic(void)
{
  ImmixMixture  t;
  ImmixMultiHCS h;

  PetscFunctionBegin;
  PetscCall(Mix(2, 3, (PetscReal[]){0.3, 4, 1}, (PetscReal[]){0.2, 0.3, 0.5}, (PetscReal[]){1, 1, 1, 1, 1, 1}, (PetscReal[]){0.5, 2, 1}, &t));
  PetscCall(ImmixHardSpheresHCS(&t, 1, &h));
  CheckTrue("elastic ternary d = 2: T_i = T, a2_i = 0, lambda = 0", PetscAbsReal(h.T[0] - 1) < 1e-12 && PetscAbsReal(h.T[1] - 1) < 1e-12 && PetscAbsReal(h.a2[0]) < 1e-12 && PetscAbsReal(h.a2[2]) < 1e-12 && PetscAbsReal(h.lambda) < 1e-14);
  PetscFunctionReturn(0);
}

static PetscErrorCode Ops(void)
{
  struct _p_ImmixCollision c;
  ImmixMixture             mix;
  ImmixMultiHCS            h1, h2;
  ImmixMultiCoefficients   c1, c2;

  PetscFunctionBegin;
  PetscCall(PetscMemzero(&c, sizeof(c)));
  c.sonine_order = 2;
  PetscCall(ImmixCollisionCreate_HardSpheres(&c));
  CheckTrue("ops: caps = HCS | TRANSPORT | DSMC (no MOMENTS, no SPECTRUM), DSMC kernel hard_spheres", c.caps == (IMMIX_COLLISION_CAP_HCS | IMMIX_COLLISION_CAP_TRANSPORT | IMMIX_COLLISION_CAP_DSMC) && c.dsmc_kernel == IMMIX_DSMC_KERNEL_HARD_SPHERES);
  PetscCall(Mix(3, 2, (PetscReal[]){2, 1}, (PetscReal[]){0.4, 0.6}, (PetscReal[]){0.8, 0.9, 0.7}, (PetscReal[]){1.2, 1}, &mix));
  PetscCall(c.ops->hcs(&c, &mix, &h1));
  PetscCall(ImmixHardSpheresHCS(&mix, 2, &h2));
  PetscCall(c.ops->transport(&c, &mix, &c1));
  PetscCall(ImmixHardSpheresTransport(&mix, 2, &c2));
  CheckTrue("ops: hcs and transport = the direct API at the order set", h1.lambda == h2.lambda && c1.eta == c2.eta && c1.kappa == c2.kappa && c1.D[0][0] == c2.D[0][0]);
  {
    PetscReal o1[IMMIX_MAXS][IMMIX_MAXS], o2[IMMIX_MAXS][IMMIX_MAXS];
    PetscCall(c.ops->frequencies(&c, &mix, h1.T, o1));
    PetscCall(ImmixHardSpheresPairFrequencies(&mix, h1.T, o2));
    CheckTrue("ops: frequencies = HS.1 at the HCS temperatures", o1[0][1] == o2[0][1] && o1[1][0] == o2[1][0] && o1[0][0] == o2[0][0]);
    CheckTrue("ops: setfromoptions, view, destroy provided", c.ops->setfromoptions && c.ops->view && c.ops->destroy);
  }
  PetscCall(PetscViewerASCIIPrintf(PETSC_VIEWER_STDOUT_SELF, "view: "));
  PetscCall(c.ops->view(&c, PETSC_VIEWER_STDOUT_SELF));
  PetscCall(c.ops->destroy(&c));
  PetscFunctionReturn(0);
}

/* one-line errors: run with the error handler silenced, check the error code */
static PetscErrorCode BadInput(void)
{
  ImmixMixture           mix;
  ImmixMultiHCS          h;
  ImmixMultiCoefficients c;
  PetscErrorCode         ierr;

  PetscFunctionBegin;
  PetscCall(PetscPushErrorHandler(PetscReturnErrorHandler, NULL));
  PetscCall(Single(3, 0.8, &mix));
  mix.d = 1;
  ierr  = ImmixHardSpheresHCS(&mix, 1, &h);
  CheckTrue("bad input: d = 1 is a user-input error", ierr == PETSC_ERR_USER_INPUT);
  mix.d = 3;
  ierr  = ImmixHardSpheresHCS(&mix, IMMIX_SONINE_MAX + 1, &h);
  CheckTrue("bad input: HCS order 9 is a user-input error", ierr == PETSC_ERR_USER_INPUT);
  ierr = ImmixHardSpheresHCS(&mix, -1, &h);
  CheckTrue("bad input: HCS order -1 is a user-input error", ierr == PETSC_ERR_USER_INPUT);
  ierr = ImmixHardSpheresTransport(&mix, 0, &c);
  CheckTrue("bad input: transport order 0 is a user-input error", ierr == PETSC_ERR_USER_INPUT);
  ierr = ImmixHardSpheresTransport(&mix, IMMIX_SONINE_MAX + 1, &c);
  CheckTrue("bad input: transport order 9 is a user-input error", ierr == PETSC_ERR_USER_INPUT);
  mix.sigma[0] = -1;
  ierr         = ImmixHardSpheresTransport(&mix, 1, &c);
  CheckTrue("bad input: diameter -1 is a user-input error", ierr == PETSC_ERR_USER_INPUT);
  mix.sigma[0] = 0;
  ierr         = ImmixHardSpheresHCS(&mix, 1, &h);
  CheckTrue("bad input: diameter 0 is a user-input error", ierr == PETSC_ERR_USER_INPUT);
  PetscCall(PetscPopErrorHandler());
  PetscFunctionReturn(0);
}

/*
   The first-Sonine mixture theory of Garzo & Dufty 2002 / Garzo, Hrenya & Dufty 2007 as
   implemented in MFIX's GhdTheory (model/GhdTheory/shear_viscosity.f, thermal_diffusivity.f),
   read and re-derived here in its dilute limit (chi_ij = 1, the sigma^3 collisional-transfer
   terms dropped), d = 3, with the Maxwellian HCS (their c_i = 0): the viscosity collision
   frequencies tau_ij and the mass-flux frequencies nu_ij in closed form, solved for the kinetic
   eta_i ((tau - zeta/2) eta = n_i T_i) and the thermal diffusion D^T_i at constant densities
   ((nu - zeta) D^T = -(p n_i m_i/rho^2)(1 - rho T_i/(m_i p))).  MFIX's units: mbar = sum m_i/s,
   v0 = sqrt(2T/mbar), theta_i = m_i T/(mbar T_i); physical time: eta_phys sqrt 2 = eta (ours),
   D^T_phys sqrt 2 = Dp_i + DT_i (ours, grad T at constant n_j means grad p = n grad T).
*/
static PetscErrorCode GDClosedForms(const ImmixMixture *mix, const ImmixMultiHCS *h, PetscReal eta[], PetscReal DTg[])
{
  const PetscInt s = mix->s;
  PetscReal      mb = 0, v0, th[IMMIX_MAXS], tau[IMMIX_MAXS * IMMIX_MAXS], nu[IMMIX_MAXS * IMMIX_MAXS], b1[IMMIX_MAXS], b2[IMMIX_MAXS], zeta = -h->lambda * PETSC_SQRT2, sp = PetscSqrtReal(PETSC_PI);
  PetscBool      sing;

  PetscFunctionBegin;
  for (PetscInt i = 0; i < s; i++) mb += mix->m[i] / s;
  v0 = PetscSqrtReal(2 / mb);
  for (PetscInt i = 0; i < s; i++) th[i] = mix->m[i] / (mb * h->T[i]);
  for (PetscInt i = 0; i < s; i++) {
    PetscReal sum1 = 0, sumn = 0;
    for (PetscInt j = 0; j < s; j++) {
      PetscReal muij = mix->mred[i][j], muji = mix->mred[j][i], a = mix->alpha[i][j], sg2 = PetscSqr(mix->sigmaij[i][j]), ts = th[i] + th[j], bij = muij * th[j] - muji * th[i];
      if (i == j) continue;
      sum1 += mix->x[j] * sg2 * muji * (1 + a) * PetscPowReal(th[i], 1.5) / PetscSqrtReal(th[j]) * (6 * bij / (th[i] * th[i] * PetscSqrtReal(ts)) + (9 - 3 * a) / 2 * muji / (th[i] * th[i]) * PetscSqrtReal(ts) + 5 / (th[i] * PetscSqrtReal(ts)));
      sumn += mix->x[j] * sg2 * muji * v0 * (1 + a) * PetscSqrtReal(ts / (th[i] * th[j]));
      tau[i * s + j] = 8 * sp / 15 * v0 * mix->x[i] * sg2 * muij * PetscPowReal(th[j], 1.5) / PetscSqrtReal(th[i]) * (1 + a) * (6 * bij / (th[j] * th[j] * PetscSqrtReal(ts)) + (9 - 3 * a) / 2 * muji / (th[j] * th[j]) * PetscSqrtReal(ts) - 5 / (th[j] * PetscSqrtReal(ts)));
      nu[i * s + j]  = -4 * sp / 3 * mix->x[i] * sg2 * muij * v0 * (1 + a) * PetscSqrtReal(ts / (th[i] * th[j]));
    }
    tau[i * s + i] = 4 * sp / 15 * v0 * (mix->x[i] * PetscSqr(mix->sigma[i]) / PetscSqrtReal(2 * th[i]) * (9 - 3 * mix->alpha[i][i]) * (1 + mix->alpha[i][i]) + 2 * sum1) - zeta / 2;
    nu[i * s + i]  = 4 * sp / 3 * sumn - zeta;
    b1[i]          = mix->x[i] * h->T[i];
    b2[i]          = -mix->x[i] * mix->m[i] / PetscSqr(mix->rho) * (1 - mix->rho * h->T[i] / mix->m[i]);
  }
  PetscCall(ImmixDenseSolve(s, tau, 1, b1, eta, NULL, &sing));
  PetscCall(ImmixDenseSolve(s, nu, 1, b2, DTg, NULL, &sing));
  for (PetscInt i = 0; i < s; i++) { eta[i] *= PETSC_SQRT2; DTg[i] *= PETSC_SQRT2; }
  PetscFunctionReturn(0);
}

/* GMD06 / GHD triangular thermal conductivity at constant densities (MFIX thermal_conductivity.f,
   dilute: chi = 1, the sigma^3 terms dropped), from DTg (= D^T_i, physical units) of GDClosedForms.
   One correction: in F_ij the term 18 (beta_ij/theta_j)^2 (6 theta_i + 5 theta_j) of MFIX reads
   (8 theta_i + 5 theta_j), the mirror of 18 (beta_ij/theta_i)^2 (5 theta_i + 8 theta_j) in E_ij;
   with it gamma_ij agrees with the brackets to 1e-15, without it to 1e-4..4e-3 (beta_ij != 0) */
static PetscReal gmd_om[IMMIX_MAXS][IMMIX_MAXS], gmd_gam[IMMIX_MAXS * IMMIX_MAXS], gmd_li[IMMIX_MAXS], gd_dz[IMMIX_MAXS], gd_dT[IMMIX_MAXS][IMMIX_MAXS];

static PetscErrorCode GMDConductivity(const ImmixMixture *mix, const ImmixMultiHCS *h, const PetscReal DTs[], PetscReal *lam)
{
  const PetscInt s = mix->s;
  PetscReal      mb = 0, v0, th[IMMIX_MAXS], zeta = -h->lambda * PETSC_SQRT2, sp = PetscSqrtReal(PETSC_PI), DT[IMMIX_MAXS];
  PetscReal      E[IMMIX_MAXS][IMMIX_MAXS], A[IMMIX_MAXS][IMMIX_MAXS], C[IMMIX_MAXS][IMMIX_MAXS], F[IMMIX_MAXS][IMMIX_MAXS], om[IMMIX_MAXS][IMMIX_MAXS];
  PetscReal      G[IMMIX_MAXS * IMMIX_MAXS] = {0}, b[IMMIX_MAXS] = {0}, li[IMMIX_MAXS];
  PetscBool      sing;

  PetscFunctionBegin;
  for (PetscInt i = 0; i < s; i++) mb += mix->m[i] / s;
  v0 = PetscSqrtReal(2 / mb);
  for (PetscInt i = 0; i < s; i++) { th[i] = mix->m[i] / (mb * h->T[i]); DT[i] = DTs[i] / PETSC_SQRT2; }
  for (PetscInt i = 0; i < s; i++)
    for (PetscInt j = 0; j < s; j++) {
      PetscReal a = mix->alpha[i][j], mj = mix->mred[j][i], ti = th[i], tj = th[j], ts = ti + tj, be = mix->mred[i][j] * tj - mj * ti, q = 2 * a * a - 3 * a + 4;
      E[i][j] = 2 * mj * mj / (ti * ti) * ts * ts * q * (5 * ti + 8 * tj) - mj * ts * (be / (ti * ti) * (5 * ti + 8 * tj) * (14 * a - 22) - tj / ti * (20 + 3 * (15 - 7 * a) + 9 * (1 - a) - 28 * a) - 25 * (1 - a)) + 18 * PetscSqr(be / ti) * (5 * ti + 8 * tj) + 2 * be / ti * (25 * ti + 66 * tj) + 5 * tj / ti * (11 * ti + 6 * tj) - 5 * ts * tj / (ti * ti) * (5 * ti + 6 * tj);
      A[i][j] = 5 * (2 * be + tj) + mj * ts * (5 * (1 - a) - (14 * a - 22) * be / ti) + 18 * be * be / ti + 2 * mj * mj * q * ts * ts / ti - 5 * tj / ti * ts;
      C[i][j] = 5 * (2 * be - ti) + mj * ts * (5 * (1 - a) + (14 * a - 22) * be / tj) - 18 * be * be / tj - 2 * mj * mj * q * ts * ts / tj + 5 * ts;
      F[i][j] = 2 * PetscSqr(mj * ts / tj) * q * (8 * ti + 5 * tj) - mj * ts * (be / (tj * tj) * (8 * ti + 5 * tj) * (14 * a - 22) + ti / tj * (20 + 3 * (15 - 7 * a) + 9 * (1 - a) - 28 * a) + 25 * (1 - a)) + 18 * PetscSqr(be / tj) * (8 * ti + 5 * tj) /* MFIX: (6 ti + 5 tj), a misprint (docs sect. 8) */ - 2 * be / tj * (66 * ti + 25 * tj) + 5 * ti / tj * (6 * ti + 11 * tj) - 5 * ts / tj * (6 * ti + 5 * tj);
    }
  for (PetscInt i = 0; i < s; i++) {
    PetscReal sum1 = 0, sum2 = 0, sum3 = 0;
    for (PetscInt j = 0; j < s; j++) {
      PetscReal a = mix->alpha[i][j], mj = mix->mred[j][i], ti = th[i], tj = th[j], ts = ti + tj, sg2 = PetscSqr(mix->sigmaij[i][j]);
      if (j == i) continue;
      sum1 += mix->x[j] * sg2 * v0 * mj * (1 + a) * PetscPowReal(ti / (tj * ts), 1.5) * (E[i][j] - 5 * ts / ti * A[i][j]);
      sum2 += mix->x[j] * sg2 * v0 * mj * (1 + a) * PetscSqrtReal(ti / (ts * tj * tj * tj)) * A[i][j];
      om[i][j] = 4 * sp / 15 * mix->x[j] * sg2 * v0 * mj * (1 + a) * PetscSqrtReal(ti / (ts * tj * tj * tj)) * C[i][j];
      G[i * s + j] = -2.0 / 15 * sp * mix->x[i] * sg2 * v0 * mix->mred[i][j] * (1 + a) * PetscPowReal(tj / (ti * ts), 1.5) * (F[i][j] + 5 * ts / tj * C[i][j]);
    }
    om[i][i]     = 4.0 / 3 * PetscSqrtReal(PETSC_PI / 2) * PetscSqr(mix->sigma[i]) * mix->x[i] * v0 * (1 - PetscSqr(mix->alpha[i][i])) / PetscSqrtReal(th[i]) + 4 * sp / 15 * sum2;
    G[i * s + i] = 16.0 / 15 * sp * PetscSqr(mix->sigma[i]) * mix->x[i] * v0 / PetscSqrtReal(2 * th[i]) * (1 + mix->alpha[i][i]) * (1 + 33.0 / 16 * (1 - mix->alpha[i][i])) + 2.0 / 15 * sp * sum1 - 2 * zeta;
    for (PetscInt j = 0; j < s; j++) sum3 += (om[i][j] - (i == j ? zeta : 0)) / (mix->x[j] * h->T[j]) * DT[j];
    b[i] = -2.5 * mix->rho * mix->x[i] * PetscSqr(h->T[i]) / mix->m[i] * sum3 + 2.5 * mix->x[i] * PetscSqr(h->T[i]) / mix->m[i];
  }
  PetscCall(ImmixDenseSolve(s, G, 1, b, li, NULL, &sing));
  for (PetscInt i = 0; i < s; i++) {
    gmd_li[i] = li[i];
    for (PetscInt j = 0; j < s; j++) { gmd_om[i][j] = om[i][j]; gmd_gam[i * s + j] = G[i * s + j] + (i == j ? 2 * zeta : 0); }
  }
  *lam = 0;
  for (PetscInt i = 0; i < s; i++) *lam += li[i] + 2.5 * mix->rho * h->T[i] * DT[i] / mix->m[i];
  *lam *= PETSC_SQRT2;
  PetscFunctionReturn(0);
}

/* GD02 / GHD mass diffusion at constant T in the basis grad n_j (MFIX ordinary_diff.f, dilute:
   the chi and sigma^3 terms dropped), in physical time (nu_HS = n sqrt 2):
     sum_j (nu_ij - zeta0/2 delta_ij)(m_j/m_i) D^G_jk = rho^2/(m_i m_k) dzeta0/dn_k D^T_i
                                                  + rho/(m_i m_k) d(n_i T_i)/dn_k - (n_i/m_k) dp/dn_k,
   the n_k-derivatives at constant T and other densities by central differences of our HCS
   (step 1e-5: error ~1e-10, an independent route to the x-derivative rows of HS.12) */
static PetscErrorCode GDDiffusion(const ImmixMixture *mix, const ImmixMultiHCS *h, const PetscReal DTs[], PetscReal DG[][IMMIX_MAXS])
{
  const PetscInt s = mix->s;
  PetscReal      mb = 0, v0, th[IMMIX_MAXS], zeta = -h->lambda * PETSC_SQRT2, sp = PetscSqrtReal(PETSC_PI);
  PetscReal      A[IMMIX_MAXS * IMMIX_MAXS], B[IMMIX_MAXS * IMMIX_MAXS], X[IMMIX_MAXS * IMMIX_MAXS], dz[IMMIX_MAXS], dnT[IMMIX_MAXS][IMMIX_MAXS], dp[IMMIX_MAXS];
  PetscBool      sing;

  PetscFunctionBegin;
  for (PetscInt i = 0; i < s; i++) mb += mix->m[i] / s;
  v0 = PetscSqrtReal(2 / mb);
  for (PetscInt i = 0; i < s; i++) th[i] = mix->m[i] / (mb * h->T[i]);
  for (PetscInt i = 0; i < s; i++) {
    PetscReal sumn = 0;
    for (PetscInt j = 0; j < s; j++) {
      PetscReal f = 4 * sp / 3 * PetscSqr(mix->sigmaij[i][j]) * v0 * (1 + mix->alpha[i][j]) * PetscSqrtReal((th[i] + th[j]) / (th[i] * th[j]));
      if (j == i) continue;
      sumn += mix->x[j] * mix->mred[j][i] * f;
      A[i * s + j] = -mix->x[i] * mix->mred[i][j] * f * mix->m[j] / mix->m[i];
    }
    A[i * s + i] = sumn - zeta / 2;
  }
  for (PetscInt k = 0; k < s; k++) { /* densities n_l = x_l (n = 1); perturb n_k */
    PetscReal z[2], nT[2][IMMIX_MAXS], pp[2], hstep = 1e-5;
    for (int sgn = 0; sgn < 2; sgn++) {
      ImmixMixture  m2 = *mix;
      ImmixMultiHCS h2;
      PetscReal     nl[IMMIX_MAXS], n = 0;
      for (PetscInt l = 0; l < s; l++) nl[l] = mix->x[l] + (l == k ? (sgn ? -hstep : hstep) : 0);
      for (PetscInt l = 0; l < s; l++) n += nl[l];
      for (PetscInt l = 0; l < s; l++) m2.x[l] = nl[l] / n;
      PetscCall(ImmixHardSpheresHCS(&m2, 0, &h2));
      z[sgn]  = -h2.lambda * PETSC_SQRT2 * n; /* zeta0 = nu_HS zeta*, nu_HS = n sqrt 2 */
      pp[sgn] = 0;
      for (PetscInt l = 0; l < s; l++) { nT[sgn][l] = nl[l] * h2.T[l]; pp[sgn] += nT[sgn][l]; }
    }
    dz[k] = gd_dz[k] = (z[0] - z[1]) / (2 * hstep);
    dp[k] = (pp[0] - pp[1]) / (2 * hstep);
    for (PetscInt l = 0; l < s; l++) {
      dnT[l][k]  = (nT[0][l] - nT[1][l]) / (2 * hstep);
      gd_dT[l][k] = (dnT[l][k] - (l == k ? h->T[l] : 0)) / mix->x[l]; /* dT_l/dn_k */
    }
  }
  for (PetscInt k = 0; k < s; k++)
    for (PetscInt i = 0; i < s; i++) B[k * s + i] = PetscSqr(mix->rho) / (mix->m[i] * mix->m[k]) * dz[k] * DTs[i] / PETSC_SQRT2 + mix->rho / (mix->m[i] * mix->m[k]) * dnT[i][k] - mix->x[i] / mix->m[k] * dp[k];
  PetscCall(ImmixDenseSolve(s, A, s, B, X, NULL, &sing));
  for (PetscInt k = 0; k < s; k++)
    for (PetscInt i = 0; i < s; i++) DG[i][k] = X[k * s + i] * PETSC_SQRT2;
  PetscFunctionReturn(0);
}

/* GMD06 / GHD Dufour coefficient D_(q,j) of the grad ln n_j basis (MFIX dufour_coeff.f, dilute:
   the sigma^3 integrals dropped), triangular: from D^G, lambda_i, omega, gamma and the density
   derivatives of the oracles above (call GDDiffusion and GMDConductivity first).  One correction:
   MFIX's term -dT_i/dn_j n_i/(3 T_i^2) in dq_bar reads -dT_i/dn_j n_i/T_i^2: the source
   int S_i V_x d f_i/d n_j = (5/2)(n_i T_i/m_i) dT_i/dn_j (d = 3) has no 1/3 (docs sect. 8) */
static PetscErrorCode GMDDufour(const ImmixMixture *mix, const ImmixMultiHCS *h, PetscReal DG[][IMMIX_MAXS], PetscReal Dq[])
{
  const PetscInt s = mix->s;
  PetscReal      zeta = -h->lambda * PETSC_SQRT2, A[IMMIX_MAXS * IMMIX_MAXS], B[IMMIX_MAXS * IMMIX_MAXS], X[IMMIX_MAXS * IMMIX_MAXS];
  PetscBool      sing;

  PetscFunctionBegin;
  for (PetscInt i = 0; i < s; i++)
    for (PetscInt l = 0; l < s; l++) A[i * s + l] = gmd_gam[i * s + l] - (i == l ? 1.5 * zeta : 0);
  for (PetscInt j = 0; j < s; j++)
    for (PetscInt i = 0; i < s; i++) {
      PetscReal sum1 = 0, Ti = h->T[i], ni = mix->x[i];
      for (PetscInt l = 0; l < s; l++) sum1 += mix->m[l] * (gmd_om[i][l] - (i == l ? zeta : 0)) / (mix->x[l] * h->T[l]) * DG[l][j] / PETSC_SQRT2;
      B[j * s + i] = -2.5 * mix->x[j] * Ti * Ti * Ti / mix->m[i] * (mix->m[j] / (mix->rho * Ti) * sum1 * ni - 0.4 * mix->m[i] / (Ti * Ti * Ti) * gd_dz[j] * gmd_li[i] - gd_dT[i][j] / (Ti * Ti) * ni); /* MFIX: dT/dn /(3 T_i^2): a misprint (docs sect. 8) */
    }
  PetscCall(ImmixDenseSolve(s, A, s, B, X, NULL, &sing));
  for (PetscInt j = 0; j < s; j++) {
    Dq[j] = 0;
    for (PetscInt l = 0; l < s; l++) Dq[j] += X[j * s + l] + 2.5 * mix->m[j] * mix->x[j] * h->T[l] / mix->rho * DG[l][j] / PETSC_SQRT2;
    Dq[j] *= PETSC_SQRT2;
  }
  PetscFunctionReturn(0);
}

static PetscErrorCode GarzoDuftyMixtures(void)
{
  const PetscReal pts[4][6] = {/* m1, x1, sigma1, a11, a12, a22 (m2 = sigma2 = 1) */
                               {2.0, 0.3, 1.5, 0.8, 0.8, 0.8}, {0.25, 0.6, 0.7, 0.9, 0.7, 0.6}, {5.0, 0.1, 2.0, 0.5, 0.75, 0.95}, {1.0, 0.5, 1.0, 0.9, 0.9, 0.9}};
  PetscFunctionBegin;
  for (int k = 0; k < 4; k++) {
    ImmixMixture           mix;
    ImmixMultiHCS          h;
    ImmixMultiCoefficients c;
    PetscReal              eta[2], DTg[2];
    char                   name[160];
    PetscCall(Mix(3, 2, (PetscReal[]){pts[k][0], 1}, (PetscReal[]){pts[k][1], 1 - pts[k][1]}, (PetscReal[]){pts[k][3], pts[k][4], pts[k][5]}, (PetscReal[]){pts[k][2], 1}, &mix));
    PetscCall(ImmixHardSpheresHCS(&mix, 0, &h));
    PetscCall(GDClosedForms(&mix, &h, eta, DTg));
    PetscCall(ImmixHardSpheresTransportReference(&mix, 1, 0, &c));
    {
      ImmixMultiCoefficients ct;
      PetscReal              lam;
      PetscCall(GMDConductivity(&mix, &h, DTg, &lam));
      PetscCall(ImmixHardSpheresTransportTriangular(&mix, 0, &ct));
      PetscCall(PetscSNPrintf(name, sizeof(name), "GMD06/MFIX dilute, point %d: lambda (grad T, const n_j) = kappa + L (triangular, Maxwellian HCS)", k));
      CheckClose(name, ct.kappa + ct.L, lam, 1e-10, 0);
      {
        ImmixMultiCoefficients c4;
        PetscCall(ImmixHardSpheresTransportReference(&mix, 4, 0, &c4));
        printf("  point %d: kappa + L: triangular M = 1 %.9f, coupled M = 1 %.9f, coupled M = 4 %.9f (Maxwellian HCS)\n", k, (double)(ct.kappa + ct.L), (double)(c.kappa + c.L), (double)(c4.kappa + c4.L));
      }
    }
    {
      PetscReal DG[IMMIX_MAXS][IMMIX_MAXS];
      PetscCall(GDDiffusion(&mix, &h, DTg, DG));
      for (PetscInt i = 0; i < 2; i++)
        for (PetscInt j = 0; j < 2; j++) {
          /* ours in the grad n_j basis: (m_i m_j/rho) D^G_ij = sum_(k<s) (m_i m_k/rho) D_ik (delta_kj - x_k) + rho Dp_i */
          PetscReal ours = mix.rho / (mix.m[i] * mix.m[j]) * (mix.m[i] * mix.m[0] / mix.rho * c.D[i][0] * ((j == 0) - mix.x[0]) + mix.rho * c.Dp[i]);
          PetscCall(PetscSNPrintf(name, sizeof(name), "GD02/MFIX dilute, point %d: D_%d%d in the grad n_j basis (x-derivatives of T_i, zeta)", k, (int)i + 1, (int)j + 1));
          CheckClose(name, ours, DG[i][j], 1e-8, 1e-12);
        }
      {
        ImmixMultiCoefficients ct;
        PetscReal              lam, Dq[IMMIX_MAXS];
        PetscCall(GMDConductivity(&mix, &h, DTg, &lam));
        PetscCall(GMDDufour(&mix, &h, DG, Dq));
        PetscCall(ImmixHardSpheresTransportTriangular(&mix, 0, &ct));
        for (PetscInt j = 0; j < 2; j++) {
          /* ours in the grad ln n_j basis: D_(q,j) = n_j (sum_(k<s) Dpp_k (delta_kj - x_k) + L) */
          PetscReal ours = mix.x[j] * (ct.Dpp[0] * ((j == 0) - mix.x[0]) + ct.L);
          PetscCall(PetscSNPrintf(name, sizeof(name), "GMD06/MFIX dilute, point %d: Dufour D_(q,%d) (triangular, grad ln n_j basis)", k, (int)j + 1));
          CheckClose(name, ours, Dq[j], 1e-7, 1e-11);
        }
      }
    }
    for (PetscInt i = 0; i < 2; i++) {
      PetscCall(PetscSNPrintf(name, sizeof(name), "GD02/MFIX dilute, point %d: eta_%d (M = 1, Maxwellian HCS)", k, (int)i + 1));
      CheckClose(name, c.eta_i[i], eta[i], 1e-11, 0);
      PetscCall(PetscSNPrintf(name, sizeof(name), "GD02/MFIX dilute, point %d: D^T_%d = Dp_%d + DT_%d", k, (int)i + 1, (int)i + 1, (int)i + 1));
      CheckClose(name, c.Dp[i] + c.DT[i], DTg[i], 1e-10, 1e-14);
    }
  }
  PetscFunctionReturn(0);
}

/* robustness: 40 random mixtures (seeded): s = 2..4, d = 2..4, masses log-uniform in [0.05, 20],
   fractions >= 0.05, alphas in [0.2, 1], diameters in [0.5, 2]; HCS residual, finite statuses,
   eta_i > 0, sum Dp_i = sum DT_i = 0, sum_i m_i D_ij = 0 (momentum) at M = 1 and 3 */
static PetscErrorCode Random(void)
{
  unsigned long st = 20261215;
  int           nbad = 0, nmom = 0;

  PetscFunctionBegin;
  for (int k = 0; k < 40; k++) {
    PetscInt               s = 2 + k % 3, d = 2 + (k / 3) % 3, c = 0;
    PetscReal              m[4], x[4], sg[4], au[10], sum = 0;
    ImmixMixture           mix;
    ImmixMultiHCS          h;
    PetscReal              z[4];
#define U01() ((st = st * 6364136223846793005ul + 1442695040888963407ul), (double)(st >> 11) / 9007199254740992.0)
    for (PetscInt i = 0; i < s; i++) { m[i] = PetscExpReal(PetscLogReal(0.05) + U01() * PetscLogReal(400.0)); x[i] = 0.05 + U01(); sum += x[i]; sg[i] = 0.5 + 1.5 * U01(); }
    for (PetscInt i = 0; i < s; i++) x[i] /= sum;
    for (PetscInt i = 0; i < s; i++)
      for (PetscInt j = i; j < s; j++) au[c++] = 0.2 + 0.8 * U01();
#undef U01
    PetscCall(Mix(d, s, m, x, au, sg, &mix));
    PetscCall(ImmixHardSpheresHCS(&mix, 1, &h));
    PetscCall(ImmixHardSpheresCoolingRates(&mix, h.T, h.a2, z, NULL));
    for (PetscInt i = 0; i < s; i++) if (!(PetscAbsReal(z[i] + h.lambda) < 1e-10 * PetscAbsReal(h.lambda))) nbad++;
    for (PetscInt M = 1; M <= 3; M += 2) {
      ImmixMultiCoefficients cf;
      PetscReal              sdp = 0, sdt = 0, smax = 0;
      PetscCall(ImmixHardSpheresTransport(&mix, M, &cf));
      if (cf.mass_status || cf.visc_status || cf.heat_status) nbad++;
      for (PetscInt i = 0; i < s; i++) { if (!(cf.eta_i[i] > 0)) nbad++; sdp += cf.Dp[i]; sdt += cf.DT[i]; smax = PetscMax(smax, PetscAbsReal(cf.Dp[i]) + PetscAbsReal(cf.DT[i])); }
      if (PetscAbsReal(sdp) > 1e-12 * smax + 1e-15 || PetscAbsReal(sdt) > 1e-12 * smax + 1e-15) nmom++;
      for (PetscInt j = 0; j < s - 1; j++) {
        PetscReal sm = 0, mx = 0;
        for (PetscInt i = 0; i < s; i++) { sm += mix.m[i] * cf.D[i][j]; mx = PetscMax(mx, PetscAbsReal(mix.m[i] * cf.D[i][j])); }
        if (PetscAbsReal(sm) > 1e-12 * mx) nmom++;
      }
    }
  }
  CheckTrue("random mixtures (40, seed 20261215): HCS zeta_i = -lambda to 1e-10, statuses OK, eta_i > 0", nbad == 0);
  CheckTrue("random mixtures: sum Dp_i = sum DT_i = 0 and sum_i m_i D_ij = 0 to 1e-12", nmom == 0);
  PetscFunctionReturn(0);
}

/* convergence with M of every coefficient of one binary and one single gas (table in docs) */
static PetscErrorCode ConvergenceTable(void)
{
  ImmixMixture           b;
  ImmixMultiCoefficients c[IMMIX_SONINE_MAX + 1];

  PetscFunctionBegin;
  PetscCall(Mix(3, 2, (PetscReal[]){2, 1}, (PetscReal[]){0.3, 0.7}, (PetscReal[]){0.8, 0.8, 0.8}, (PetscReal[]){1.5, 1}, &b));
  printf("binary d = 3, m1/m2 = 2, x1 = 0.3, sigma1/sigma2 = 1.5, all alpha = 0.8 (units n = T = m_2 = sigma_2 = 1, time 1/nu_HS)\n");
  printf("  M   D_11          Dp_1          DT_1          eta           Dpp_1         L             kappa\n");
  for (PetscInt M = 1; M <= IMMIX_SONINE_MAX; M++) {
    PetscCall(ImmixHardSpheresTransport(&b, M, &c[M]));
    printf("  %d   %.9f   %.9f   %.9f   %.9f   %.9f   %.9f   %.9f\n", (int)M, (double)c[M].D[0][0], (double)c[M].Dp[0], (double)c[M].DT[0], (double)c[M].eta, (double)c[M].Dpp[0], (double)c[M].L, (double)c[M].kappa);
  }
  printf("  the same on the Maxwellian HCS (a2_i = 0 everywhere), M = 1 and M = 4:\n");
  for (PetscInt M = 1; M <= 4; M += 3) {
    ImmixMultiCoefficients c0;
    PetscCall(ImmixHardSpheresTransportReference(&b, M, 0, &c0));
    printf("  %d   %.9f   %.9f   %.9f   %.9f   %.9f   %.9f   %.9f\n", (int)M, (double)c0.D[0][0], (double)c0.Dp[0], (double)c0.DT[0], (double)c0.eta, (double)c0.Dpp[0], (double)c0.L, (double)c0.kappa);
  }
  {
    const PetscInt K = IMMIX_SONINE_MAX;
    PetscReal      v[7][2] = {{c[K].D[0][0], c[K - 1].D[0][0]}, {c[K].Dp[0], c[K - 1].Dp[0]}, {c[K].DT[0], c[K - 1].DT[0]}, {c[K].eta, c[K - 1].eta}, {c[K].Dpp[0], c[K - 1].Dpp[0]}, {c[K].L, c[K - 1].L}, {c[K].kappa, c[K - 1].kappa}};
    PetscReal      worst = 0;
    for (int k = 0; k < 7; k++) worst = PetscMax(worst, PetscAbsReal(v[k][0] - v[k][1]) / PetscAbsReal(v[k][0]));
    printf("  largest relative change M = 7 -> 8: %.2e\n", (double)worst);
    CheckTrue("binary: every coefficient changes by < 1e-4 (relative) from M = 7 to 8", worst < 1e-4);
    CheckTrue("binary: every status OK at M = 1..8", c[K].mass_status == IMMIX_COEF_OK && c[K].heat_status == IMMIX_COEF_OK && c[K].visc_status == IMMIX_COEF_OK);
  }
  PetscFunctionReturn(0);
}

int main(int argc, char **argv)
{
  PetscFunctionBeginUser;
  PetscCall(PetscInitialize(&argc, &argv, NULL, NULL));
  PetscCall(SingleGasHCS());
  PetscCall(SingleGasTransport());
  PetscCall(Equivalent());
  PetscCall(SplitAndPermute());
  PetscCall(Elastic());
  PetscCall(PairRateDerivative());
  PetscCall(Ops());
  PetscCall(BadInput());
  PetscCall(ChapmanCowling());
  PetscCall(ConvergenceTable());
  PetscCall(GarzoDuftyMixtures());
  PetscCall(Random());
  PetscCall(PetscFinalize());
  return CheckSummary("test_hard_spheres");
}
