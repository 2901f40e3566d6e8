/*
   HCS moment hierarchy (src/hcs/hierarchy.c) against independent routes:
   - degree 2 and 4 equal the HCS module (src/hcs/hcs.c): lambda, p_i*, L (eq. 3.12), xi, Lambda4
   - the paper's closed forms: eqs. 3.5-3.7 (lambda), 3.4 (p1*), 3.26 (Lambda4^(2), tracer)
   - elastic limit: Gaussian moments of every degree, M_n^(i) = x_i (mbar/m_i)^n (d/2)_n
   - mechanically equivalent species: sum over species = single gas, each species x_i times it
   - the steady M_n is a fixed point of the full nonlinear isotropic hierarchy (residual)
   - degree at which steady moments stop existing, printed for the paper's systems
*/
#include <immix/hierarchy.h>
#include <immix/hcs.h>
#include <immix/moments.h>
#include "check.h"
#include "fixtures.h"

/* eqs. 3.5-3.7 and 3.4 (with p2* = 1 - p1*) */
static void PaperSecond(const ImmixMixture *m, double *lambda, double *p1)
{
  double d = m->d, x1 = m->x[0], x2 = m->x[1], b12 = m->beta[0][1], b21 = m->beta[1][0];
  double A11 = x1 / 2 * (1 - m->alpha[0][0] * m->alpha[0][0]) + x2 / 4 * (1 + b12) * (3 - b12);
  double A22 = x2 / 2 * (1 - m->alpha[1][1] * m->alpha[1][1]) + x1 / 4 * (1 + b21) * (3 - b21);
  double A12 = -x1 / 4 * m->mu * (1 + b12) * (1 + b12), A21 = -x2 / 4 / m->mu * (1 + b21) * (1 + b21);
  *lambda    = (-(A11 + A22) + sqrt((A11 - A22) * (A11 - A22) + 4 * A12 * A21)) / (2 * d);
  *p1        = A12 / (A12 - A11 - d * (*lambda));
}

static PetscErrorCode CompareHCS(const ImmixMixture *m, const char *label)
{
  ImmixHierarchy H;
  ImmixHCS       h;
  char           name[160];
  double         lam, p1;

  PetscFunctionBegin;
  PetscCall(ImmixHierarchyCompute(m, 4, &H));
  PetscCall(ImmixHCSCompute(m, &h));
  PaperSecond(m, &lam, &p1);
  PetscCall(PetscSNPrintf(name, sizeof(name), "%s: lambda = HCS module", label));
  CheckClose(name, H.lambda, h.lambda, 1e-12, 1e-15);
  PetscCall(PetscSNPrintf(name, sizeof(name), "%s: lambda = eq. 3.7", label));
  CheckClose(name, H.lambda, lam, 1e-10, 1e-14);
  PetscCall(PetscSNPrintf(name, sizeof(name), "%s: p1* = HCS module", label));
  CheckClose(name, H.p[0], h.p[0], 1e-10, 1e-15);
  PetscCall(PetscSNPrintf(name, sizeof(name), "%s: p2* = HCS module", label));
  CheckClose(name, H.p[1], h.p[1], 1e-10, 1e-15);
  if (m->x[0] > 1e-6) {
    PetscCall(PetscSNPrintf(name, sizeof(name), "%s: p1* = eq. 3.4", label));
    CheckClose(name, H.p[0], p1, 1e-9, 1e-14);
  }
  for (int i = 0; i < 2; i++)
    for (int j = 0; j < 2; j++) {
      PetscCall(PetscSNPrintf(name, sizeof(name), "%s: L_2[%d][%d] = HCS L (eq. 3.12)", label, i + 1, j + 1));
      CheckClose(name, H.L[2][i][j], h.L[i][j], 1e-11, 1e-14);
    }
  PetscCall(PetscSNPrintf(name, sizeof(name), "%s: xi_2 = HCS xi (eq. 3.20)", label));
  CheckClose(name, H.xi[2], h.xi, 1e-11, 1e-14);
  PetscCall(PetscSNPrintf(name, sizeof(name), "%s: fourth moments exist iff HCS module says so", label));
  CheckTrue(name, (H.nexist >= 2) == (h.fourth_exists ? 1 : 0));
  if (h.fourth_exists)
    for (int i = 0; i < 2; i++) {
      PetscCall(PetscSNPrintf(name, sizeof(name), "%s: M_2^(%d) = Lambda4^(%d) of the HCS module", label, i + 1, i + 1));
      CheckClose(name, H.M[i][2], h.Lambda4[i], 1e-10, 1e-14);
    }
  PetscFunctionReturn(0);
}

/* residual of the full nonlinear scaled hierarchy at the steady moments */
static PetscErrorCode FixedPoint(const ImmixMixture *m, PetscInt nmax, const char *label)
{
  ImmixHierarchy H;
  char           name[160];

  PetscFunctionBegin;
  PetscCall(ImmixHierarchyCompute(m, nmax, &H));
  for (PetscInt n = 1; n <= H.nexist; n++) {
    for (int i = 0; i < 2; i++) {
      double r = -n * H.lambda * H.M[i][n], scale = fabs(n * H.lambda * H.M[i][n]);
      for (int j = 0; j < 2; j++) {
        PetscReal C[IMMIX_HIERARCHY_MAXN + 1];
        PetscCall(ImmixCollisionMomentIsotropic(m->ctx, m->d, ImmixMomentumFactor(m, i, j), n, C));
        for (PetscInt k = 0; k <= n; k++) {
          r += C[k] * H.M[i][k] * H.M[j][n - k];
          scale += fabs(C[k] * H.M[i][k] * H.M[j][n - k]);
        }
      }
      PetscCall(PetscSNPrintf(name, sizeof(name), "%s: steady M_%d^(%d) solves the nonlinear hierarchy (degree %d)", label, (int)n, i + 1, (int)(2 * n)));
      CheckClose(name, r, 0, 0, 1e-12 * scale + 1e-300);
    }
  }
  PetscFunctionReturn(0);
}

static void ReportExistence(const char *label, const ImmixMixture *m)
{
  ImmixHierarchy H;
  ImmixHierarchyCompute(m, IMMIX_HIERARCHY_MAXN, &H);
  printf("INFO %s: lambda = %.6g, steady scaled moments up to degree %d%s; xi_n =", label, (double)H.lambda, (int)(2 * H.nexist), H.nexist == IMMIX_HIERARCHY_MAXN ? " (at least: computed to degree 14)" : "");
  for (PetscInt n = 2; n <= IMMIX_HIERARCHY_MAXN; n++) printf(" %.3g", (double)H.xi[n]);
  printf("\n");
}

int main(int argc, char **argv)
{
  PetscCall(PetscInitialize(&argc, &argv, NULL, NULL));
  {
    ImmixMixture m[] = {Mix(3, 2.0, 0.3, 0.8, 0.7, 0.9), Mix(2, 0.3, 0.6, 0.95, 0.5, 0.7), Mix(3, 5.0, 1e-4, 0.8, 0.8, 0.8), Mix(3, 30.0, 1e-3, 0.8, 0.8, 0.8), Mix(2, 20.0, 1e-4, 0.9, 0.6, 0.9), Mix(2, 0.02, 1e-4, 0.9, 0.6, 0.9), Mix(4, 1.0, 0.5, 0.6, 0.6, 0.6), Mix(3, 0.5, 0.0, 0.9, 0.8, 0.7), Mix(3, 3.0, 1.0, 0.9, 0.8, 0.7)};
    const char  *lab[] = {"d=3 mu=2 x1=0.3", "d=2 mu=0.3 x1=0.6", "fig2 mu=5 x1=1e-4", "fig2 mu=30 x1=1e-3 (ordered)", "fig3 mu=20 x1=1e-4 (ordered)", "fig3 mu=0.02 x1=1e-4 (ordered)", "d=4 equivalent", "d=3 x1=0", "d=3 x1=1"};
    for (size_t k = 0; k < sizeof(m) / sizeof(m[0]); k++) {
      PetscCall(CompareHCS(&m[k], lab[k]));
      PetscCall(FixedPoint(&m[k], IMMIX_HIERARCHY_MAXN, lab[k]));
    }
  }
  /* eq. 3.26: tracer disordered, gas fourth moment */
  {
    ImmixMixture   m = Mix(2, 2.0, 0.0, 0.9, 0.6, 0.9);
    ImmixHierarchy H;
    double         d = 2, a = 0.6, mu12 = m.mred[0][1];
    PetscCall(ImmixHierarchyCompute(&m, 2, &H));
    CheckClose("fig3 mu=2 x1=0: M_2^(2) = eq. 3.26", H.M[1][2], d * (d + 2) / 4 * mu12 * mu12 * (3 * a * a - 6 * a + 4 * d - 1) / (6 * a - 3 * a * a + 4 * d - 7), 1e-12, 0);
    CheckClose("fig3 mu=2 x1=0: M^(1) = 0 (disordered tracer)", H.M[0][2], 0, 0, 0);
  }
  /* elastic: Gaussian at equal temperatures, every degree */
  for (PetscInt d = 2; d <= 4; d++) {
    ImmixMixture   m = Mix(d, 0.37 + d, 0.4, 1, 1, 1);
    ImmixHierarchy H;
    PetscCall(ImmixHierarchyCompute(&m, IMMIX_HIERARCHY_MAXN, &H));
    CheckClose("elastic: lambda = 0", H.lambda, 0, 0, 1e-14);
    CheckTrue("elastic: steady moments to degree 14", H.nexist == IMMIX_HIERARCHY_MAXN);
    for (int i = 0; i < 2; i++)
      for (PetscInt n = 1; n <= IMMIX_HIERARCHY_MAXN; n++) {
        double g = m.x[i], r = m.mbar / m.m[i];
        char   name[128];
        for (PetscInt k = 0; k < n; k++) g *= r * (0.5 * d + k);
        PetscCall(PetscSNPrintf(name, sizeof(name), "elastic d=%d: M_%d^(%d) Gaussian", (int)d, (int)n, i + 1));
        CheckClose(name, H.M[i][n], g, 1e-10, 0);
      }
  }
  /* mechanically equivalent species: each species carries x_i of the single-gas moment */
  {
    ImmixMixture   a = Mix(3, 1.0, 0.3, 0.7, 0.7, 0.7), b = Mix(3, 1.0, 0.8, 0.7, 0.7, 0.7);
    ImmixHierarchy Ha, Hb;
    PetscCall(ImmixHierarchyCompute(&a, IMMIX_HIERARCHY_MAXN, &Ha));
    PetscCall(ImmixHierarchyCompute(&b, IMMIX_HIERARCHY_MAXN, &Hb));
    CheckClose("equivalent: lambda = -(1-alpha^2)/(2d)", Ha.lambda, -(1 - 0.49) / 6, 1e-13, 0);
    CheckTrue("equivalent: same existence degree for every x1", Ha.nexist == Hb.nexist);
    for (PetscInt n = 1; n <= Ha.nexist; n++) {
      char name[128];
      PetscCall(PetscSNPrintf(name, sizeof(name), "equivalent: M_%d total independent of x1", (int)n));
      CheckClose(name, Ha.M[0][n] + Ha.M[1][n], Hb.M[0][n] + Hb.M[1][n], 1e-11, 0);
      PetscCall(PetscSNPrintf(name, sizeof(name), "equivalent: M_%d^(1) = x1 x total", (int)n));
      CheckClose(name, Ha.M[0][n], 0.3 * (Ha.M[0][n] + Ha.M[1][n]), 1e-11, 0);
    }
  }
  /* the degree at which steady scaled moments stop existing (issue 5, item 2) */
  {
    const double mus2[] = {1, 5, 10, 15, 17, 18, 19, 25, 50};
    const double mus3[] = {0.01, 0.03, 0.05, 0.1, 1, 5, 9, 9.5, 10, 12, 50};
    for (size_t k = 0; k < sizeof(mus2) / sizeof(mus2[0]); k++) {
      char         lab[64];
      ImmixMixture m = Mix(3, mus2[k], 5e-5, 0.8, 0.8, 0.8);
      snprintf(lab, sizeof(lab), "fig2 d=3 alpha=0.8 x1=5e-5 mu=%g", mus2[k]);
      ReportExistence(lab, &m);
    }
    for (size_t k = 0; k < sizeof(mus3) / sizeof(mus3[0]); k++) {
      char         lab[80];
      ImmixMixture m = Mix(2, mus3[k], 1e-4, 0.9, 0.6, 0.9);
      snprintf(lab, sizeof(lab), "fig3 d=2 a11=a12=0.9 a22=0.6 x1=1e-4 mu=%g", mus3[k]);
      ReportExistence(lab, &m);
    }
  }
  PetscCall(PetscFinalize());
  return CheckSummary("test_hierarchy");
}
