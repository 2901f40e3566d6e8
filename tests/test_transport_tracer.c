/*
   Tracer limit: the finite-x1 transport systems (solved exactly at x1 = 1e-2 ... 1e-12)
   against the closed forms of seed sect. 4 (ImmixTransportTracer, misprints corrected),
   in both phases, away from mu_pm:
   - convergence: |X(x1) - X_tracer| = O(x1), order measured from x1 = 1e-6 and 1e-8
     (must be 1 +- 0.1; in the ordered phase the asymptotic regime starts only below
     x1 ~ 1e-5, e.g. D at mu = 30 is still 17% off at x1 = 1e-4), and agreement to 1e-8 relative at x1 = 1e-12;
   - disordered phase: Dp, D', eta1, L1, kappa1 vanish like x1;
   - ordered phase: x1^2 D''_i, x1 L_i, x1 kappa_i tend to finite non-zero limits
     (D'' diverges as 1/x1^2: Y_1 contains d/dx1 (p1*^2/x1) ~ -(p1^(0)/x1)^2), and the tracer forms report them as diverging;
   - every printed closed form that enters is checked against the engine/system limit:
     4.19, 4.23, 4.25.0, 4.26, 4.27, 4.28 (disordered), 4.7, 4.9 agree; the printed
     4.20 (tau22), 4.25 (D''_2), 4.29 (B21*) and b7 disagree (misprints, docs sect. 8);
   - fig. 9: the quoted critical points 0.041, 9.833 belong to d = 2, alpha11 = alpha12
     = 0.9, alpha22 = 0.6 (the system of fig. 3), not to the system of fig. 2;
   - tracer D/D0 = 1 in the elastic limit for every mass ratio.
*/
#include <immix/transport.h>
#include "check.h"
#include "fixtures.h"

#define NC 11
static const char *cname[NC] = {"D", "Dp", "D'", "eta1", "eta2", "D''_1", "D''_2", "L1", "L2", "kappa1", "kappa2"};

static void Vector(const ImmixTransport *t, double v[NC])
{
  double w[NC] = {t->D, t->Dp, t->Dprime, t->eta1, t->eta2, t->Dpp1, t->Dpp2, t->L1, t->L2, t->kappa1, t->kappa2};
  for (int k = 0; k < NC; k++) v[k] = w[k];
}

static PetscErrorCode Convergence(ImmixMixture base)
{
  ImmixTransport tr, t;
  double         vt[NC], v[NC], e6[NC], e8[NC], e12[NC], x1v[NC];
  char           nm[200], tag[96];
  ImmixMixture   m = base;

  PetscFunctionBegin;
  PetscCall(ImmixTransportTracer(&base, 1e-6, &tr));
  PetscCall(PetscSNPrintf(tag, sizeof(tag), "d=%d mu=%g a=(%g,%g,%g) %s", (int)base.d, (double)base.mu, (double)base.alpha[0][0], (double)base.alpha[1][1], (double)base.alpha[0][1], tr.ordered ? "ordered" : "disordered"));
  Vector(&tr, vt);
  for (int e = 2; e <= 12; e++) {
    m.x1 = PetscPowReal(10.0, -e);
    PetscCall(ImmixMixtureSetUp(&m));
    PetscCall(ImmixTransportComputeDirect(&m, IMMIX_CUMULANT_GAUSSIAN, &t));
    Vector(&t, v);
    for (int k = 0; k < NC; k++) {
      double err = PetscIsInfReal(vt[k]) ? 0 : PetscAbsReal(v[k] - vt[k]);
      if (e == 6) e6[k] = err;
      if (e == 8) e8[k] = err;
      if (e == 12) {
        e12[k] = err;
        x1v[k] = v[k] * m.x1 * (k == 5 || k == 6 ? m.x1 : 1);
      }
    }
    if (e == 12) {
      PetscCall(PetscSNPrintf(nm, sizeof(nm), "tracer exact derivative dp1/dx1 (x1=1e-12) = %s closed form %s", tr.ordered ? "p1^(1) eq 4.7" : "gamma", tag));
      CheckClose(nm, t.dp1_dx1, tr.dp1_dx1, 1e-9, 0);
      PetscCall(PetscSNPrintf(nm, sizeof(nm), "tracer exact derivative dlambda/dx1 (x1=1e-12) = %s %s", tr.ordered ? "lambda1^(1) eq 4.9" : "lambda2^(1) eq 4.27", tag));
      CheckClose(nm, t.dlambda_dx1, tr.dlambda_dx1, 1e-9, 0);
    }
  }
  for (int k = 0; k < NC; k++) {
    if (PetscIsInfReal(vt[k])) { /* ordered: D'', L, kappa ~ 1/x1 */
      ImmixMixture m10 = base;
      double       y10;
      m10.x1 = 1e-10;
      PetscCall(ImmixMixtureSetUp(&m10));
      PetscCall(ImmixTransportComputeDirect(&m10, IMMIX_CUMULANT_GAUSSIAN, &t));
      Vector(&t, v);
      y10 = v[k] * m10.x1 * (k == 5 || k == 6 ? m10.x1 : 1);
      PetscCall(PetscSNPrintf(nm, sizeof(nm), "ordered: x1^%d %s tends to a finite non-zero limit (divergence ~1/x1^%d; x1=1e-10 vs 1e-12) %s", k == 5 || k == 6 ? 2 : 1, cname[k], k == 5 || k == 6 ? 2 : 1, tag));
      CheckClose(nm, x1v[k], y10, 1e-6, 0);
      CheckTrue("  ... and the limit is non-zero, the tracer form reports inf with status DIVERGES", PetscAbsReal(y10) > 1e-8 && tr.heat_status == IMMIX_COEF_DIVERGES);
      continue;
    }
    if (vt[k] == 0) { /* vanishes like x1 */
      PetscCall(PetscSNPrintf(nm, sizeof(nm), "tracer %s -> 0 like x1: |X(1e-12)| <= 1e-9 (and order from 1e-6, 1e-8 = %.3f) %s", cname[k], (double)(PetscLog10Real(e6[k] / e8[k]) / 2), tag));
      CheckTrue(nm, e12[k] <= 1e-9 && PetscAbsReal(PetscLog10Real(e6[k] / e8[k]) / 2 - 1) < 0.1);
      continue;
    }
    PetscCall(PetscSNPrintf(nm, sizeof(nm), "x1 -> 0: %s(x1=1e-12) = tracer closed form %s", cname[k], tag));
    CheckClose(nm, vt[k] + e12[k], vt[k], 1e-8, 0);
    if (e8[k] > 1e-12 * PetscAbsReal(vt[k])) {
      double order = PetscLog10Real(e6[k] / e8[k]) / 2;
      PetscCall(PetscSNPrintf(nm, sizeof(nm), "convergence order of %s (x1 = 1e-6 -> 1e-8) is 1: %.4f %s", cname[k], order, tag));
      CheckClose(nm, order, 1, 0, 0.1);
    }
  }
  PetscFunctionReturn(0);
}

/* printed closed forms, literally as in the seed, checked against the engine-built systems */
static PetscErrorCode Misprints(ImmixMixture base)
{
  ImmixMixture          m = base;
  ImmixTransportSystems s;
  ImmixTransport        t;
  ImmixHCS              h;
  char                  nm[200], tag[96];
  double d = base.d, mu = base.mu, a11 = base.alpha[0][0], a22 = base.alpha[1][1], a12 = base.alpha[0][1], b12 = base.beta[0][1], b21 = base.beta[1][0];

  PetscFunctionBegin;
  m.x1 = 1e-12;
  PetscCall(ImmixMixtureSetUp(&m));
  PetscCall(ImmixTransportAssemble(&m, IMMIX_CUMULANT_GAUSSIAN, &s));
  PetscCall(ImmixTransportComputeDirect(&m, IMMIX_CUMULANT_GAUSSIAN, &t));
  PetscCall(ImmixHCSTracer(&base, &h));
  PetscCall(PetscSNPrintf(tag, sizeof(tag), "d=%d mu=%g a=(%g,%g,%g) %s", (int)d, (double)mu, (double)a11, (double)a22, (double)a12, h.ordered ? "ordered" : "disordered"));
  {
    double t11 = (1 + b12) * (2 * d + 3 - b12) / (2 * d * (d + 2));
    double t22p = (1 + a12) * (d + 1 - a22) / (d * (d + 2)), t22c = (1 + a22) * (d + 1 - a22) / (d * (d + 2));
    double t21 = -(1 + b12) * (1 + b21) / (2 * d * (d + 2));
    double b7 = 2 / d * (1 + b12) * (1 - (1 + b12) / (2 * (d + 2)));
    PetscCall(PetscSNPrintf(nm, sizeof(nm), "eq 4.19 tau11 = engine limit %s", tag));
    CheckClose(nm, s.tau[0][0], t11, 1e-10, 0);
    PetscCall(PetscSNPrintf(nm, sizeof(nm), "MISPRINT b7 at x1 -> 0 (= 2 x eq 4.19) != engine limit %s", tag));
    CheckTrue(nm, PetscAbsReal(b7 - s.tau[0][0]) > 0.1 * s.tau[0][0]);
    PetscCall(PetscSNPrintf(nm, sizeof(nm), "eq 4.20 tau21 = engine limit %s", tag));
    CheckClose(nm, s.tau[1][0], t21, 1e-10, 0);
    PetscCall(PetscSNPrintf(nm, sizeof(nm), "eq 4.20 tau22 corrected (1+alpha22) = engine limit %s", tag));
    CheckClose(nm, s.tau[1][1], t22c, 1e-10, 0);
    if (a12 != a22) {
      PetscCall(PetscSNPrintf(nm, sizeof(nm), "MISPRINT eq 4.20 tau22 as printed (1+alpha12) != engine limit %s", tag));
      CheckTrue(nm, PetscAbsReal(t22p - s.tau[1][1]) > 1e-3 * t22c);
      if (h.ordered) {
        double E = h.E1_E, l = h.lambda, den = l * l + 2 * l * (t11 + t22p) + 4 * t11 * t22p;
        double eta2p = 2 * (l + 2 * t11 - E * (l + 2 * t11 + 2 * t21)) / den;
        PetscCall(PetscSNPrintf(nm, sizeof(nm), "MISPRINT eq 4.18 with printed tau22 != eta2 of the system at x1=1e-12 %s", tag));
        CheckTrue(nm, PetscAbsReal(eta2p - t.eta2) > 1e-3 * PetscAbsReal(t.eta2));
      }
    }
  }
  PetscCall(PetscSNPrintf(nm, sizeof(nm), "eq 4.23 chi22 = engine limit %s", tag));
  CheckClose(nm, s.chi[1][1], -(1 + a22) / (4 * d * (d + 2)) * ((d + 8) * a22 - 5 * d - 4), 1e-10, 0);
  PetscCall(PetscSNPrintf(nm, sizeof(nm), "eq 4.25.0 chi11 = engine limit %s", tag));
  CheckClose(nm, s.chi[0][0], -(1 + b12) * (1 + b12) / (8 * d * (d + 2)) * (2 * d + 16 - 3 * (1 + b12) - 12 * (d + 2) / (1 + b12)), 1e-10, 0);
  PetscCall(PetscSNPrintf(nm, sizeof(nm), "eq 4.26 chi21 = engine limit %s", tag));
  CheckClose(nm, s.chi[1][0], -3 / (8 * d * (d + 2)) * (1 + b12) * (1 + b21) * (1 + b21), 1e-10, 0);
  if (!h.ordered) {
    double g = h.gamma, l1 = h.lambda0[0], l2 = h.lambda0[1], nuD = (1 + b12) / (2 * d);
    double B12 = -(1 + b12) * (1 + b12) / (16 * d) * (2 * d + 1 - 3 * b12);
    double B21p = -(1 + a12) / (8 * d * (d + 2)) * (a22 * (d * d - 2 * d - 8) + 3 * d * (d + 2)) + (1 + b21) / (16 * mu * d) * (4 * d - 1 - 6 * b21 + 3 * b21 * b21);
    double B21c = -(1 + a22) / (8 * d * (d + 2)) * (a22 * (d * d - 2 * d - 8) + 3 * d * (d + 2)) + (1 + b21) / (16 * mu * d) * (4 * d - 1 - 6 * b21 + 3 * b21 * b21);
    double Y = d * l2 + 0.25 * (1 + b21) * (3 - b21), Z = PetscSqr(base.mred[0][1] * base.mred[1][0]) * PetscPowRealInt(1 + a12, 4);
    double l21 = Z / (d * d * (l2 - l1)) - Y / d, chi11 = s.chi[0][0], chi21 = s.chi[1][0], chi22 = s.chi[1][1];
    double lam = l2, den = (lam + chi22) * (2.5 * lam + chi22) + 0.5 * lam * lam, L2 = -0.5 * (d + 2) * lam / den, k2 = 0.5 * (d + 2) * (2.5 * lam + chi22) / den;
    double Ds = mu * g / (mu * (nuD + 0.5 * lam)), D1 = 0.5 * (d + 2) / mu * (g * g - 2 * mu / (d + 2) * B12 * Ds) / (1.5 * lam + chi11);
    double D2p = -((d + 2) / 2.0 + chi21 * D1 + (L2 + k2) * l21 - B21p * Ds) / (1.5 * lam + chi22);
    double D2a = -((d + 2) / 2.0 + chi21 * D1 + (L2 + k2) * l21 - B21c * Ds) / (1.5 * lam + chi22);
    PetscCall(PetscSNPrintf(nm, sizeof(nm), "eq 4.28 B12* = engine limit (disordered) %s", tag));
    CheckClose(nm, s.B[0], B12, 1e-9, 0);
    PetscCall(PetscSNPrintf(nm, sizeof(nm), "eq 4.29 B21* corrected (1+alpha22) = engine limit %s", tag));
    CheckClose(nm, s.B[1], B21c, 1e-9, 0);
    if (a12 != a22) {
      PetscCall(PetscSNPrintf(nm, sizeof(nm), "MISPRINT eq 4.29 B21* as printed (1+alpha12) != engine limit %s", tag));
      CheckTrue(nm, PetscAbsReal(B21p - s.B[1]) > 1e-3 * PetscAbsReal(B21c));
    }
    PetscCall(PetscSNPrintf(nm, sizeof(nm), "eq 4.27 lambda2^(1) = exact dlambda/dx1 at x1=1e-12 %s", tag));
    CheckClose(nm, s.der.dlambda_dx1, l21, 1e-9, 0);
    PetscCall(PetscSNPrintf(nm, sizeof(nm), "eq 4.24 D''_1 = system at x1=1e-12 %s", tag));
    CheckClose(nm, t.Dpp1, D1, 1e-8, 0);
    PetscCall(PetscSNPrintf(nm, sizeof(nm), "MISPRINT eq 4.25 as printed (with printed 4.29) != D''_2 of the system %s", tag));
    CheckTrue(nm, PetscAbsReal(D2p - t.Dpp2) > 1e-3 * PetscAbsReal(t.Dpp2));
    PetscCall(PetscSNPrintf(nm, sizeof(nm), "MISPRINT eq 4.25 even with corrected 4.29: (d+2)/2 must read (d+2)/2 (2 gamma - 1) %s", tag));
    CheckTrue(nm, PetscAbsReal(D2a - t.Dpp2) > 1e-3 * PetscAbsReal(t.Dpp2));
    PetscCall(PetscSNPrintf(nm, sizeof(nm), "  ... and the printed/corrected difference is exactly (d+2)(gamma-1)/(3lambda/2+chi22) %s", tag));
    CheckClose(nm, D2a - t.Dpp2, (d + 2) * (g - 1) / (1.5 * lam + chi22), 1e-7, 1e-12);
  }
  PetscFunctionReturn(0);
}

int main(int argc, char **argv)
{
  PetscCall(PetscInitialize(&argc, &argv, NULL, NULL));
  {
    ImmixMixture dis[] = {Mix(3, 2, 0, 0.7, 0.8, 0.6), Mix(2, 0.5, 0, 0.9, 0.6, 0.9), Mix(3, 5, 0, 0.8, 0.8, 0.8), Mix(2, 3, 0, 0.9, 0.6, 0.9)};
    ImmixMixture ord[] = {Mix(3, 30, 0, 0.8, 0.8, 0.8), Mix(2, 20, 0, 0.9, 0.6, 0.9), Mix(2, 0.02, 0, 0.9, 0.6, 0.9), Mix(3, 40, 0, 0.7, 0.5, 0.9)};
    for (int k = 0; k < 4; k++) {
      PetscCall(Convergence(dis[k]));
      PetscCall(Misprints(dis[k]));
      PetscCall(Convergence(ord[k]));
      PetscCall(Misprints(ord[k]));
    }
  }
  { /* fig. 9: which system has mu_HCS^(-) = 0.041, mu_HCS^(+) = 9.833 ? */
    ImmixHCS     h3, h2;
    ImmixMixture f3 = Mix(2, 1, 0, 0.9, 0.6, 0.9), f2 = Mix(3, 1, 0, 0.8, 0.8, 0.8);
    PetscCall(ImmixHCSTracer(&f3, &h3));
    PetscCall(ImmixHCSTracer(&f2, &h2));
    CheckClose("fig 9: d=2, alpha11=alpha12=0.9, alpha22=0.6 gives mu_HCS^(-) = 0.041 (quoted)", h3.mu_minus, 0.041, 0, 5e-4);
    CheckClose("fig 9: d=2, alpha11=alpha12=0.9, alpha22=0.6 gives mu_HCS^(+) = 9.833 (quoted)", h3.mu_plus, 9.833, 0, 1e-3);
    CheckTrue("fig 9 caption 'same system as fig 2' is a misprint: fig 2 system (alpha = 0.8) has mu- < 0, mu+ = 18.05", h2.mu_minus < 0 && PetscAbsReal(h2.mu_plus - 18.05) < 0.01);
  }
  { /* elastic tracer: D/D0 = 1 for every mass ratio (eq. 4.4 with gamma = 1, lambda = 0) */
    PetscReal mus[] = {0.01, 0.3, 1, 4, 50};
    for (int k = 0; k < 5; k++) {
      ImmixMixture m = Mix(3, mus[k], 0, 1, 1, 1);
      PetscReal    r;
      char         nm[96];
      PetscCall(ImmixTransportTracerDiffusion(&m, &r));
      PetscCall(PetscSNPrintf(nm, sizeof(nm), "elastic tracer D/D0 = 1 at mu = %g", (double)mus[k]));
      CheckClose(nm, r, 1, 1e-13, 0);
    }
  }
  { /* at the critical point the tracer D is reported as diverging, not as a number */
    ImmixMixture   m = Mix(2, 1, 0, 0.9, 0.6, 0.9);
    ImmixHCS       h;
    ImmixTransport t;
    PetscCall(ImmixHCSTracer(&m, &h));
    m.mu = h.mu_plus;
    PetscCall(ImmixMixtureSetUp(&m));
    PetscCall(ImmixTransportTracer(&m, 1e-6, &t));
    CheckTrue("tracer D at mu = mu_HCS^(+) is reported as +inf with status DIVERGES", PetscIsInfReal(t.D) && t.mass_status == IMMIX_COEF_DIVERGES);
  }
  PetscCall(PetscFinalize());
  return CheckSummary("test_transport_tracer");
}
