/*
   Transport systems at finite x1 against independent routes (docs/transport.md sect. 7):
   - engine-built collision matrices vs the appendix closed forms b4, b7 (corrected),
     b8, b19; momentum conservation; printed b7 is shown to be wrong
   - b1-b3 and b6 (closed-form solutions of the 3x3 and 2x2 systems)
   - exact x1-derivatives of the HCS vs finite differences of the HCS module (tests only)
   - mechanically equivalent species for every x1: eta (4.16), kappa (4.22), L (4.21),
     Dp = D' = 0, D''_1 + D''_2 = 0, D = self-diffusion; exact cumulant: kappa + n L =
     (d+2)/2 (1 + 2 a2)/(chi - 2 zeta) (single IMM gas, a2 from eq. 3.26)
   - elastic limit: D = D0 for every x1 (eq. 5.1), D' = 0, and the Onsager relations of
     an elastic Maxwell mixture (no Dufour and no pressure term in the reduced heat flux)
   - relabelling symmetry (species swap with the change of mass unit)
   - PETSc path (LU and GMRES) = direct path; -hcs_cumulant exact where xi >= 0
*/
#include <immix/transport.h>
#include "check.h"
#include "fixtures.h"

/* b7 (first term as printed; second term with the factor 2 removed: see docs) and b8 */
static void TauPaper(const ImmixMixture *m, int i, PetscBool printed, double *tii, double *tij)
{
  int    j = 1 - i;
  double d = m->d, xi = m->x[i], xj = m->x[j], aii = m->alpha[i][i], bij = m->beta[i][j];
  *tii = xi / (d * (d + 2)) * (1 + aii) * (d + 1 - aii) + (printed ? 2.0 : 1.0) * xj / d * (1 + bij) * (1 - (1 + bij) / (2 * (d + 2)));
  *tij = -xi * (m->m[i] / m->m[j]) / (2 * d * (d + 2)) * (1 + bij) * (1 + bij);
}

/* b19 for B_ij (units nu T/m2 with T_i partial temperatures) */
static double BPaper(const ImmixMixture *m, int i, const double T[2])
{
  int    j = 1 - i;
  double d = m->d, aii = m->alpha[i][i], A = m->mred[j][i] * (1 + m->alpha[i][j]);
  double wii = m->x[i], wij = m->x[j], mi = m->m[i], mj = m->m[j];
  return -wii / 8 * (1 + aii) / (d * (d + 2)) * (aii * (d * d - 2 * d - 8) + 3 * d * (d + 2)) * T[i] / mi - wij / 2 * A / d * (A * (d - 3 * A + 2) * T[j] / mj - m->x[i] / m->x[j] * (d + 3 * A * A - 6 * A + 2) * T[i] / mj);
}

static PetscErrorCode CheckClosedForms(const ImmixMixture *m)
{
  ImmixTransportSystems s;
  ImmixTransport        t;
  char                  nm[160], tag[96];
  double                d = m->d, tii, tij, tp, tq, lam;

  PetscFunctionBegin;
  PetscCall(PetscSNPrintf(tag, sizeof(tag), "d=%d mu=%g x1=%g a=(%g,%g,%g)", (int)m->d, (double)m->mu, (double)m->x1, (double)m->alpha[0][0], (double)m->alpha[1][1], (double)m->alpha[0][1]));
  PetscCall(ImmixTransportAssemble(m, IMMIX_CUMULANT_GAUSSIAN, &s));
  PetscCall(ImmixTransportComputeDirect(m, IMMIX_CUMULANT_GAUSSIAN, &t));
  lam = s.hcs.lambda;
  PetscCall(PetscSNPrintf(nm, sizeof(nm), "nu_D engine = b4 %s", tag));
  CheckClose(nm, s.nuD, m->rho * m->x[1] / (d * m->x[1] * m->m[1]) * m->mred[1][0] * (1 + m->alpha[0][1]), 1e-13, 0);
  PetscCall(PetscSNPrintf(nm, sizeof(nm), "momentum conservation: column sums of the mass matrix vanish %s", tag));
  CheckClose(nm, PetscAbsReal(s.Lmass[0][0] + s.Lmass[1][0]) + PetscAbsReal(s.Lmass[0][1] + s.Lmass[1][1]), 0, 0, 1e-14);
  for (int i = 0; i < 2; i++) {
    TauPaper(m, i, PETSC_FALSE, &tii, &tij);
    TauPaper(m, i, PETSC_TRUE, &tp, &tq);
    PetscCall(PetscSNPrintf(nm, sizeof(nm), "tau_%d%d engine = b7 (corrected: x_j/d, not 2 x_j/d) %s", i + 1, i + 1, tag));
    CheckClose(nm, s.tau[i][i], tii, 1e-13, 0);
    if (m->x[1 - i] >= 0.3) { /* the misprinted term is the x_j one */
      PetscCall(PetscSNPrintf(nm, sizeof(nm), "MISPRINT b7 (tau_%d%d) as printed differs from the engine by > 5%% %s", i + 1, i + 1, tag));
      CheckTrue(nm, PetscAbsReal(tp - s.tau[i][i]) > 0.05 * PetscAbsReal(s.tau[i][i]));
    }
    PetscCall(PetscSNPrintf(nm, sizeof(nm), "tau_%d%d engine = b8 %s", i + 1, 2 - i, tag));
    CheckClose(nm, s.tau[i][1 - i], tij, 1e-13, 1e-16);
    PetscCall(PetscSNPrintf(nm, sizeof(nm), "B_%d%d engine = b19 %s", i + 1, 2 - i, tag));
    CheckClose(nm, s.B[i], BPaper(m, i, s.T), 1e-12, 1e-15);
  }
  { /* b2, b3, b1 with the exact derivatives */
    double p1 = s.hcs.p[0], rho = m->rho, nuD = s.nuD, m1 = m->m[0];
    double Dp = m->x[0] * s.T[0] / rho * (1 - m1 / (rho * s.T[0])) / (nuD + 1.5 * lam + lam * lam / (2 * nuD));
    double Dpr = lam / (2 * nuD) * Dp;
    double D   = rho / m1 / (nuD + 0.5 * lam) * (s.der.dp1_dx1 - rho * s.der.dlambda_dx1 * (Dp + Dpr));
    PetscCall(PetscSNPrintf(nm, sizeof(nm), "Dp = b2 %s", tag));
    CheckClose(nm, t.Dp, Dp, 1e-12, 1e-15);
    PetscCall(PetscSNPrintf(nm, sizeof(nm), "D' = b3 %s", tag));
    CheckClose(nm, t.Dprime, Dpr, 1e-12, 1e-15);
    PetscCall(PetscSNPrintf(nm, sizeof(nm), "D = b1 %s", tag));
    CheckClose(nm, t.D, D, 1e-12, 0);
    (void)p1;
  }
  { /* b6 and its 1 <-> 2 partner with corrected b7 */
    double t11, t12, t21, t22, p1 = s.hcs.p[0], p2 = s.hcs.p[1], den;
    TauPaper(m, 0, PETSC_FALSE, &t11, &t12);
    TauPaper(m, 1, PETSC_FALSE, &t22, &t21);
    den = lam * lam + 2 * lam * (t11 + t22) + 4 * (t11 * t22 - t12 * t21);
    PetscCall(PetscSNPrintf(nm, sizeof(nm), "eta1 = b6 %s", tag));
    CheckClose(nm, t.eta1, (2 * p1 * (2 * t22 + lam) - 4 * p2 * t12) / den, 1e-12, 1e-15);
    PetscCall(PetscSNPrintf(nm, sizeof(nm), "eta2 = b6 (1<->2) %s", tag));
    CheckClose(nm, t.eta2, (2 * p2 * (2 * t11 + lam) - 4 * p1 * t21) / den, 1e-12, 1e-15);
  }
  { /* exact derivatives vs central differences of the HCS module (test-only route) */
    ImmixMixture mp = *m, mm = *m;
    ImmixHCS     hp, hm;
    double       h = 1e-5 * PetscMin(m->x1, 1 - m->x1);
    mp.x1 += h;
    mm.x1 -= h;
    PetscCall(ImmixMixtureSetUp(&mp));
    PetscCall(ImmixMixtureSetUp(&mm));
    PetscCall(ImmixHCSCompute(&mp, &hp));
    PetscCall(ImmixHCSCompute(&mm, &hm));
    PetscCall(PetscSNPrintf(nm, sizeof(nm), "dp1/dx1 exact = finite difference %s", tag));
    CheckClose(nm, s.der.dp1_dx1, (hp.p[0] - hm.p[0]) / (2 * h), 1e-6, 1e-9);
    PetscCall(PetscSNPrintf(nm, sizeof(nm), "dlambda/dx1 exact = finite difference %s", tag));
    CheckClose(nm, s.der.dlambda_dx1, (hp.lambda - hm.lambda) / (2 * h), 1e-6, 1e-9);
    if (s.hcs.fourth_exists) {
      ImmixHCSDerivs de;
      double         v04 = 4.0 / (m->mbar * m->mbar);
      PetscCall(ImmixTransportHCSDerivs(m, &s.hcs, IMMIX_CUMULANT_EXACT, &de));
      for (int i = 0; i < 2; i++) {
        PetscCall(PetscSNPrintf(nm, sizeof(nm), "dW_%d/dx1 exact (fourth moments) = finite difference %s", i + 1, tag));
        CheckClose(nm, de.dW_dx1[i], m->m[i] / (2 * d) * v04 * (hp.Lambda4[i] - hm.Lambda4[i]) / (2 * h), 1e-6, 1e-9);
      }
    }
  }
  PetscFunctionReturn(0);
}

static PetscErrorCode CheckSingleGas(PetscInt d, PetscReal a, PetscReal x1)
{
  ImmixMixture   m = Mix(d, 1, x1, a, a, a);
  ImmixTransport t, te;
  ImmixHCS       h;
  char           nm[160], tag[64];
  double         lam = -(1 - a * a) / (2.0 * d), chi = -(1 + a) / (4.0 * d * (d + 2)) * ((d + 8) * a - 5 * d - 4);
  double         den = (lam + chi) * (2.5 * lam + chi) + 0.5 * lam * lam;

  PetscFunctionBegin;
  PetscCall(PetscSNPrintf(tag, sizeof(tag), "d=%d alpha=%g x1=%g", (int)d, (double)a, (double)x1));
  PetscCall(ImmixTransportComputeDirect(&m, IMMIX_CUMULANT_GAUSSIAN, &t));
  PetscCall(PetscSNPrintf(nm, sizeof(nm), "single gas eta = eq 4.16 %s", tag));
  CheckClose(nm, t.eta, ImmixTransportEtaDis(&m), 1e-12, 0);
  PetscCall(PetscSNPrintf(nm, sizeof(nm), "single gas kappa = eq 4.22 (chi22 eq 4.23) %s", tag));
  CheckClose(nm, t.kappa, 0.5 * (d + 2) * (2.5 * lam + chi) / den, 1e-12, 0);
  PetscCall(PetscSNPrintf(nm, sizeof(nm), "single gas L = eq 4.21 %s", tag));
  CheckClose(nm, t.L, -0.5 * (d + 2) * lam / den, 1e-12, 1e-14);
  PetscCall(PetscSNPrintf(nm, sizeof(nm), "single gas Dp = D' = 0 %s", tag));
  CheckClose(nm, PetscAbsReal(t.Dp) + PetscAbsReal(t.Dprime), 0, 0, 1e-13);
  PetscCall(PetscSNPrintf(nm, sizeof(nm), "single gas D'' = D''_1 + D''_2 = 0 %s", tag));
  CheckClose(nm, t.Dpp, 0, 0, 1e-12 * (1 + PetscAbsReal(t.Dpp1)));
  PetscCall(PetscSNPrintf(nm, sizeof(nm), "single gas D = self-diffusion 4d/(1+alpha)^2 %s", tag));
  CheckClose(nm, t.D, 4.0 * d / ((1 + a) * (1 + a)), 1e-12, 0);
  PetscCall(PetscSNPrintf(nm, sizeof(nm), "single gas partial viscosities eta_i = x_i eta %s", tag));
  CheckClose(nm, t.eta1, x1 * t.eta, 1e-12, 1e-15);
  /* exact cumulant: kappa + n L = (d+2)/2 (p/m)(1 + 2 a2)/(chi - 2 zeta), a2 from eq. 3.26 */
  PetscCall(ImmixHCSCompute(&m, &h));
  if (h.fourth_exists) {
    double r = (3 * a * a - 6 * a + 4 * d - 1) / (6 * a - 3 * a * a + 4 * d - 7); /* 1 + a2 */
    PetscCall(ImmixTransportComputeDirect(&m, IMMIX_CUMULANT_EXACT, &te));
    PetscCall(PetscSNPrintf(nm, sizeof(nm), "single gas exact cumulant: kappa + nL = (d+2)/2 (1+2a2)/(chi-2zeta) %s", tag));
    CheckClose(nm, te.kappa + te.L, 0.5 * (d + 2) * (2 * r - 1) / (chi + 2 * lam), 1e-10, 0);
    PetscCall(PetscSNPrintf(nm, sizeof(nm), "single gas exact cumulant: D'' = 0 %s", tag));
    CheckClose(nm, te.Dpp, 0, 0, 1e-10 * (1 + PetscAbsReal(te.Dpp1)));
  }
  PetscFunctionReturn(0);
}

static PetscErrorCode CheckElastic(PetscInt d, PetscReal mu, PetscReal x1)
{
  ImmixMixture   m = Mix(d, mu, x1, 1, 1, 1);
  ImmixTransport t;
  char           nm[160], tag[64];

  PetscFunctionBegin;
  PetscCall(PetscSNPrintf(tag, sizeof(tag), "d=%d mu=%g x1=%g", (int)d, (double)mu, (double)x1));
  PetscCall(ImmixTransportComputeDirect(&m, IMMIX_CUMULANT_GAUSSIAN, &t));
  PetscCall(PetscSNPrintf(nm, sizeof(nm), "elastic D = D0 = d p/(2 mbar nu) (eq 5.1) %s", tag));
  CheckClose(nm, t.D_D0, 1, 1e-13, 0);
  if (x1 <= 1e-6 && mu != 1) { /* seed sect. 4: Dp0 is the elastic value of Dp/x1 as x1 -> 0 (corrections O(x1)) */
    PetscCall(PetscSNPrintf(nm, sizeof(nm), "elastic Dp_Dp0/x1 -> 1 (Dp = x1 Dp0, Dp0 = d (1 - mu^2) T/(2 m2 nu), seed sect. 4) %s", tag));
    CheckClose(nm, t.Dp_Dp0 / x1, 1, 100 * x1, 0);
  }
  PetscCall(PetscSNPrintf(nm, sizeof(nm), "elastic Maxwell: no thermal diffusion D' = 0 %s", tag));
  CheckClose(nm, t.Dprime, 0, 0, 1e-14);
  PetscCall(PetscSNPrintf(nm, sizeof(nm), "elastic Dp = x1 x2 ... = (n1 T/(rho nu))(1 - m1 n/rho)/nu_D %s", tag));
  CheckClose(nm, t.Dp, m.x[0] / m.rho * (1 - m.m[0] / m.rho) * d * (m.m[0] + 1) / (2 * m.rho), 1e-12, 1e-13);
  /* Onsager: reduced heat flux q - (d+2)/2 T sum j_i/m_i has no grad x1 and no grad p term */
  PetscCall(PetscSNPrintf(nm, sizeof(nm), "elastic Onsager: D'' = (d+2)/2 (1-mu) D/rho %s", tag));
  CheckClose(nm, t.Dpp, 0.5 * (d + 2) * (1 - mu) * t.D / m.rho, 1e-11, 1e-13);
  PetscCall(PetscSNPrintf(nm, sizeof(nm), "elastic Onsager: L = (d+2)/2 (1/mu-1) rho Dp %s", tag));
  CheckClose(nm, t.L, 0.5 * (d + 2) * (1 / mu - 1) * m.rho * t.Dp, 1e-11, 1e-13);
  if (mu == 1) {
    PetscCall(PetscSNPrintf(nm, sizeof(nm), "elastic single gas Prandtl number kappa m/((d+2)/2 eta) = d/(d-1) %s", tag));
    CheckClose(nm, t.kappa / (0.5 * (d + 2) * t.eta), (double)d / (d - 1), 1e-12, 0);
  }
  PetscFunctionReturn(0);
}

/* species swap: eta_i <-> eta_j; D, Dp, D' and D'', L, kappa pick up the mass-unit factor mu
   (units T/(m2 nu) and n/(m2 nu)); Dp, D', D'' change sign (grad x2 = -grad x1, j2 = -j1) */
static PetscErrorCode CheckSwap(const ImmixMixture *m)
{
  ImmixMixture   s;
  ImmixTransport a, b;
  char           nm[160], tag[96];
  double         mu = m->mu;

  PetscFunctionBegin;
  PetscCall(PetscSNPrintf(tag, sizeof(tag), "d=%d mu=%g x1=%g", (int)m->d, (double)m->mu, (double)m->x1));
  PetscCall(ImmixMixtureSwapSpecies(m, &s));
  PetscCall(ImmixTransportComputeDirect(m, IMMIX_CUMULANT_GAUSSIAN, &a));
  PetscCall(ImmixTransportComputeDirect(&s, IMMIX_CUMULANT_GAUSSIAN, &b));
  PetscCall(PetscSNPrintf(nm, sizeof(nm), "swap: D -> mu D %s", tag));
  CheckClose(nm, b.D, mu * a.D, 1e-11, 0);
  PetscCall(PetscSNPrintf(nm, sizeof(nm), "swap: Dp -> -mu Dp %s", tag));
  CheckClose(nm, b.Dp, -mu * a.Dp, 1e-11, 1e-14);
  PetscCall(PetscSNPrintf(nm, sizeof(nm), "swap: D' -> -mu D' %s", tag));
  CheckClose(nm, b.Dprime, -mu * a.Dprime, 1e-11, 1e-14);
  PetscCall(PetscSNPrintf(nm, sizeof(nm), "swap: eta1 <-> eta2 %s", tag));
  CheckClose(nm, b.eta1, a.eta2, 1e-12, 0);
  PetscCall(PetscSNPrintf(nm, sizeof(nm), "swap: D''_1 -> -mu D''_2 %s", tag));
  CheckClose(nm, b.Dpp1, -mu * a.Dpp2, 1e-10, 1e-13);
  PetscCall(PetscSNPrintf(nm, sizeof(nm), "swap: D''_2 -> -mu D''_1 %s", tag));
  CheckClose(nm, b.Dpp2, -mu * a.Dpp1, 1e-10, 1e-13);
  PetscCall(PetscSNPrintf(nm, sizeof(nm), "swap: L_1 -> mu L_2 %s", tag));
  CheckClose(nm, b.L1, mu * a.L2, 1e-10, 1e-13);
  PetscCall(PetscSNPrintf(nm, sizeof(nm), "swap: kappa_1 -> mu kappa_2 %s", tag));
  CheckClose(nm, b.kappa1, mu * a.kappa2, 1e-10, 1e-13);
  PetscCall(PetscSNPrintf(nm, sizeof(nm), "swap: kappa_2 -> mu kappa_1 %s", tag));
  CheckClose(nm, b.kappa2, mu * a.kappa1, 1e-10, 1e-13);
  PetscFunctionReturn(0);
}

static PetscErrorCode CheckPETScPath(void)
{
  ImmixTransportSolver sol;
  ImmixMixture         m[3] = {Mix(3, 2.5, 0.3, 0.7, 0.8, 0.6), Mix(2, 0.02, 0.01, 0.9, 0.6, 0.9), Mix(3, 30, 1e-6, 0.8, 0.8, 0.8)};
  const char          *names[] = {"D", "Dp", "D'", "eta1", "eta2", "D''1", "D''2", "L1", "L2", "kappa1", "kappa2"};

  PetscFunctionBegin;
  for (int pass = 0; pass < 2; pass++) {
    if (pass == 1) { /* plain KSP options apply to all three systems */
      PetscCall(PetscOptionsSetValue(NULL, "-ksp_type", "gmres"));
      PetscCall(PetscOptionsSetValue(NULL, "-pc_type", "none"));
      PetscCall(PetscOptionsSetValue(NULL, "-ksp_rtol", "1e-15"));
      PetscCall(PetscOptionsSetValue(NULL, "-ksp_atol", "1e-300"));
    }
    PetscCall(ImmixTransportSolverCreate(PETSC_COMM_SELF, &sol));
    PetscCall(ImmixTransportSolverSetFromOptions(sol));
    for (int k = 0; k < 3; k++) { /* the same objects over a "sweep" */
      ImmixTransport a, b;
      char           nm[160];
      PetscCall(ImmixTransportSolverSolve(sol, &m[k]));
      PetscCall(ImmixTransportSolverGetBinary(sol, &a));
      PetscCall(ImmixTransportComputeDirect(&m[k], IMMIX_CUMULANT_GAUSSIAN, &b));
      {
        PetscReal va[] = {a.D, a.Dp, a.Dprime, a.eta1, a.eta2, a.Dpp1, a.Dpp2, a.L1, a.L2, a.kappa1, a.kappa2};
        PetscReal vb[] = {b.D, b.Dp, b.Dprime, b.eta1, b.eta2, b.Dpp1, b.Dpp2, b.L1, b.L2, b.kappa1, b.kappa2};
        for (int c = 0; c < 11; c++) {
          PetscCall(PetscSNPrintf(nm, sizeof(nm), "PETSc %s path = direct path: %s at point %d", pass ? "GMRES (-ksp_type gmres -pc_type none)" : "LU", names[c], k));
          CheckClose(nm, va[c], vb[c], pass ? 1e-9 : 1e-12, 1e-12 * (1 + PetscAbsReal(vb[c])));
        }
      }
      { /* the result's HCS is ImmixHCSCompute's, bit for bit (the CLI rows use it instead of a second solve) */
        ImmixHCS h;
        PetscBool same = PETSC_TRUE;
        PetscCall(ImmixHCSCompute(&m[k], &h));
        for (int i = 0; i < 2; i++) {
          const ImmixHCS *r[2] = {&a.hcs, &b.hcs};
          for (int j = 0; j < 2; j++) same = (PetscBool)(same && r[j]->lambda == h.lambda && r[j]->p[i] == h.p[i] && r[j]->p1_over_x1 == h.p1_over_x1 && r[j]->gamma == h.gamma && r[j]->xi == h.xi && r[j]->Lambda4[i] == h.Lambda4[i] && r[j]->D[i] == h.D[i] && r[j]->L[i][0] == h.L[i][0] && r[j]->L[i][1] == h.L[i][1] && r[j]->fourth_exists == h.fourth_exists && r[j]->ordered == h.ordered);
        }
        PetscCall(PetscSNPrintf(nm, sizeof(nm), "ImmixTransport.hcs of the PETSc %s and the direct path = ImmixHCSCompute bit for bit, point %d", pass ? "GMRES" : "LU", k));
        CheckTrue(nm, same && a.lambda == h.lambda && a.p1 == h.p[0]);
      }
    }
    PetscCall(ImmixTransportSolverDestroy(&sol));
  }
  PetscCall(PetscOptionsClearValue(NULL, "-ksp_type"));
  PetscCall(PetscOptionsClearValue(NULL, "-pc_type"));
  PetscCall(PetscOptionsClearValue(NULL, "-ksp_rtol"));
  PetscCall(PetscOptionsClearValue(NULL, "-ksp_atol"));
  PetscFunctionReturn(0);
}

int main(int argc, char **argv)
{
  PetscCall(PetscInitialize(&argc, &argv, NULL, NULL));
  {
    ImmixMixture pts[] = {Mix(3, 2.5, 0.3, 0.7, 0.8, 0.6), Mix(3, 0.5, 0.2, 0.8, 0.8, 0.8), Mix(2, 10, 0.6, 0.9, 0.6, 0.9), Mix(4, 0.1, 0.05, 0.5, 0.95, 0.7), Mix(3, 30, 0.01, 0.8, 0.8, 0.8)};
    for (size_t k = 0; k < sizeof(pts) / sizeof(pts[0]); k++) {
      PetscCall(CheckClosedForms(&pts[k]));
      PetscCall(CheckSwap(&pts[k]));
    }
  }
  {
    PetscReal xs[] = {1e-9, 0.1, 0.5, 0.9, 1 - 1e-9};
    for (int k = 0; k < 5; k++) {
      PetscCall(CheckSingleGas(3, 0.7, xs[k]));
      PetscCall(CheckSingleGas(2, 0.4, xs[k]));
      PetscCall(CheckElastic(3, 3.0, xs[k]));
      PetscCall(CheckElastic(2, 0.2, xs[k]));
    }
    PetscCall(CheckSingleGas(4, 0.95, 0.3));
    PetscCall(CheckElastic(3, 1.0, 0.3));
  }
  { /* -hcs_cumulant exact where the fourth moments do not exist: reported, not printed */
    ImmixMixture   m = Mix(2, 30, 1e-3, 0.9, 0.6, 0.9);
    ImmixHCS       h;
    ImmixTransport t;
    PetscCall(ImmixHCSCompute(&m, &h));
    PetscCall(ImmixTransportComputeDirect(&m, IMMIX_CUMULANT_EXACT, &t));
    CheckTrue("exact cumulant, ordered x1 = 1e-3 (xi >= 0): heat coefficients flagged NOT_EXIST and printed as inf", !h.fourth_exists && t.heat_status == IMMIX_COEF_NOT_EXIST && PetscIsInfReal(t.kappa) && t.mass_status == IMMIX_COEF_OK);
  }
  { /* tracer result: its HCS is the closed forms */
    ImmixMixture   m = Mix(3, 2.5, 0, 0.7, 0.8, 0.6);
    ImmixHCS       h;
    ImmixTransport t;
    PetscCall(ImmixHCSTracer(&m, &h));
    PetscCall(ImmixTransportTracer(&m, 1e-6, &t));
    CheckTrue("ImmixTransport.hcs of the tracer closed forms = ImmixHCSTracer (lambda, gamma, E1/E)", t.hcs.lambda == h.lambda && t.hcs.gamma == h.gamma && t.hcs.E1_E == h.E1_E && t.lambda == h.lambda);
  }
  PetscCall(CheckPETScPath());
  PetscCall(PetscFinalize());
  return CheckSummary("test_transport");
}
