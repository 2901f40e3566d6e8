/*
   HCS tests: every number of the hcs module against an independent route.
   - critical mass ratios: the paper's quoted values and eq. 3.21 vs the engine's phase
     boundary found by bisection (GSL Brent root of lambda1^(0) - lambda2^(0))
   - paper closed forms at finite x1 (eqs. 3.4-3.7, 3.15-3.17) vs the engine assembly
   - finite x1 -> tracer (eqs. 3.20.1-3.26) in both phases: first-order convergence and
     no loss of accuracy down to x1 = 1e-12
   - tracer Lambda4^(2) (eq. 3.26) at mu = 0.5 and 2 against the formula written out here
   - mechanically equivalent species, elastic limit, relabelling symmetry
   - relaxation eq. 3.18 vs a GSL ODE integration of dM/dtau = L M + D
*/
#include <immix/hcs.h>
#include <immix/moments.h>
#include <gsl/gsl_roots.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include <gsl/gsl_fit.h>
#include "check.h"
#include "fixtures.h"

/* engine route at x1 = 0: lambda1^(0) - lambda2^(0) = Q11 - Q22 with Q from the engine's
   second-degree coefficients (see src/hcs/hcs.c): at x1 = 0 the impurity cools through
   collisions with the gas only, Q11 = C^{12}_1, and the gas by itself, Q22 = C^{22}_1 + C^{22}_0. */
typedef struct {
  ImmixMixture base;
} RootCtx;

static double PhaseFunction(double lnmu, void *ctx)
{
  RootCtx     *c = (RootCtx *)ctx;
  ImmixMixture m = c->base;
  PetscReal    C12[2], C22[2];
  m.mu = exp(lnmu);
  m.x1 = 0;
  PetscCallAbort(PETSC_COMM_SELF, ImmixMixtureSetUp(&m));
  PetscCallAbort(PETSC_COMM_SELF, ImmixCollisionMomentIsotropic(m.ctx, m.d, m.mred[1][0] * (1 + m.alpha[0][1]), 1, C12));
  PetscCallAbort(PETSC_COMM_SELF, ImmixCollisionMomentIsotropic(m.ctx, m.d, 0.5 * (1 + m.alpha[1][1]), 1, C22));
  return C12[1] - (C22[1] + C22[0]);
}

static double EngineCriticalMass(const ImmixMixture *base, double lo, double hi)
{
  RootCtx           c = {*base};
  gsl_function      F = {PhaseFunction, &c};
  gsl_root_fsolver *s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  double            r = 0;
  gsl_root_fsolver_set(s, &F, log(lo), log(hi));
  for (int it = 0; it < 200; it++) {
    gsl_root_fsolver_iterate(s);
    r = gsl_root_fsolver_root(s);
    if (gsl_root_test_interval(gsl_root_fsolver_x_lower(s), gsl_root_fsolver_x_upper(s), 0, 1e-15) == GSL_SUCCESS) break;
  }
  gsl_root_fsolver_free(s);
  return exp(r);
}

static void TestCritical(void)
{
  ImmixMixture m2 = Mix(2, 1, 0, 0.9, 0.6, 0.9), m3 = Mix(3, 1, 0, 0.8, 0.8, 0.8);
  ImmixHCS     h2, h3;
  PetscCallAbort(PETSC_COMM_SELF, ImmixHCSTracer(&m2, &h2));
  PetscCallAbort(PETSC_COMM_SELF, ImmixHCSTracer(&m3, &h3));
  CheckClose("mu_minus (alpha12=0.9, alpha22=0.6) vs paper 0.041", h2.mu_minus, 0.041, 1e-2, 0);
  CheckClose("mu_plus (alpha12=0.9, alpha22=0.6) vs paper 9.833", h2.mu_plus, 9.833, 1e-4, 0);
  CheckClose("mu_plus (alpha=0.8) vs paper 18.05", h3.mu_plus, 18.05, 1e-3, 0);
  CheckTrue("mu_minus (alpha=0.8) <= 0: no light-impurity ordered phase (paper)", h3.mu_minus <= 0);
  CheckClose("eq 3.21 mu_minus vs engine phase boundary", h2.mu_minus, EngineCriticalMass(&m2, 0.01, 0.2), 1e-12, 0);
  CheckClose("eq 3.21 mu_plus vs engine phase boundary", h2.mu_plus, EngineCriticalMass(&m2, 2, 50), 1e-12, 0);
  CheckClose("eq 3.21 mu_plus (alpha=0.8) vs engine phase boundary", h3.mu_plus, EngineCriticalMass(&m3, 2, 100), 1e-12, 0);
}

/* eqs. 3.4-3.7 and 3.15-3.17 as printed (with p2* = 1 - p1*), x1 finite */
static void TestPaperFiniteX1(PetscInt d, PetscReal mu, PetscReal x1, PetscReal a11, PetscReal a22, PetscReal a12)
{
  ImmixMixture m = Mix(d, mu, x1, a11, a22, a12);
  ImmixHCS     h;
  PetscReal    x2 = 1 - x1, b12 = m.beta[0][1], b21 = m.beta[1][0], D = (PetscReal)d;
  PetscReal    A11 = x1 / 2 * (1 - a11 * a11) + x2 / 4 * (1 + b12) * (3 - b12), A12 = -x1 / 4 * mu * (1 + b12) * (1 + b12);
  PetscReal    A22 = x2 / 2 * (1 - a22 * a22) + x1 / 4 * (1 + b21) * (3 - b21), A21 = -x2 / 4 / mu * (1 + b21) * (1 + b21);
  PetscReal    lam = (-(A11 + A22) + sqrt((A11 - A22) * (A11 - A22) + 4 * A12 * A21)) / (2 * D);
  PetscReal    p1 = A12 / (A12 - A11 - D * lam), p2 = 1 - p1;
  PetscReal    nu11, nu12, nu22, nu21, D1, D2;
  char         name[160];
  PetscCallAbort(PETSC_COMM_SELF, ImmixHCSCompute(&m, &h));
  PetscSNPrintf(name, sizeof(name), "eq 3.7 lambda d=%d mu=%g x1=%g", (int)d, (double)mu, (double)x1);
  CheckClose(name, h.lambda, lam, 1e-12, 1e-14);
  PetscSNPrintf(name, sizeof(name), "eq 3.4 p1* d=%d mu=%g x1=%g", (int)d, (double)mu, (double)x1);
  CheckClose(name, h.p[0], p1, 1e-10, 1e-14);
  nu11 = x1 * (1 + a11) / (8 * D * (D + 2)) * (9 - 4 * D * (a11 - 3) - 17 * a11 + 3 * a11 * a11 - 3 * a11 * a11 * a11) + x2 * (1 + b12) * (3 - b12) / (16 * D * (D + 2)) * (3 * b12 * b12 - 6 * b12 + 8 * D + 7);
  nu22 = x2 * (1 + a22) / (8 * D * (D + 2)) * (9 - 4 * D * (a22 - 3) - 17 * a22 + 3 * a22 * a22 - 3 * a22 * a22 * a22) + x1 * (1 + b21) * (3 - b21) / (16 * D * (D + 2)) * (3 * b21 * b21 - 6 * b21 + 8 * D + 7);
  nu12 = x1 * 3 * pow(1 + b12, 4) / (16 * D * (D + 2));
  nu21 = x2 * 3 * pow(1 + b21, 4) / (16 * D * (D + 2));
  D1   = pow(1 + a11, 2) / 32 * (3 * a11 * a11 - 6 * a11 + 4 * D - 1) * pow(m.mred[1][0], 2) * p1 * p1 + pow(1 + b12, 2) / 32 * (3 * b12 * b12 - 6 * b12 + 4 * D - 1) * m.mred[0][1] * m.mred[1][0] * p1 * p2;
  D2   = pow(1 + a22, 2) / 32 * (3 * a22 * a22 - 6 * a22 + 4 * D - 1) * pow(m.mred[0][1], 2) * p2 * p2 + pow(1 + b21, 2) / 32 * (3 * b21 * b21 - 6 * b21 + 4 * D - 1) * m.mred[1][0] * m.mred[0][1] * p2 * p1;
  PetscSNPrintf(name, sizeof(name), "eq 3.13/3.15 L11 d=%d mu=%g x1=%g", (int)d, (double)mu, (double)x1);
  CheckClose(name, h.L[0][0], -2 * lam - nu11, 1e-12, 1e-14);
  PetscSNPrintf(name, sizeof(name), "eq 3.13/3.15 L22 d=%d mu=%g x1=%g", (int)d, (double)mu, (double)x1);
  CheckClose(name, h.L[1][1], -2 * lam - nu22, 1e-12, 1e-14);
  PetscSNPrintf(name, sizeof(name), "eq 3.16 L12 d=%d mu=%g x1=%g", (int)d, (double)mu, (double)x1);
  CheckClose(name, h.L[0][1], nu12, 1e-12, 1e-14);
  PetscSNPrintf(name, sizeof(name), "eq 3.16 L21 d=%d mu=%g x1=%g", (int)d, (double)mu, (double)x1);
  CheckClose(name, h.L[1][0], nu21, 1e-12, 1e-14);
  PetscSNPrintf(name, sizeof(name), "eq 3.17 D1 d=%d mu=%g x1=%g", (int)d, (double)mu, (double)x1);
  CheckClose(name, h.D[0], D1, 1e-10, 1e-14);
  PetscSNPrintf(name, sizeof(name), "eq 3.17 D2 d=%d mu=%g x1=%g", (int)d, (double)mu, (double)x1);
  CheckClose(name, h.D[1], D2, 1e-10, 1e-14);
}

typedef PetscReal (*Getter)(const ImmixHCS *);
static PetscReal GetLambda(const ImmixHCS *h) { return h->lambda; }
static PetscReal GetE1(const ImmixHCS *h) { return h->E1_E; }
static PetscReal GetGamma(const ImmixHCS *h) { return h->gamma; }
static PetscReal GetL42(const ImmixHCS *h) { return h->Lambda4[1]; }
static PetscReal GetXi(const ImmixHCS *h) { return h->xi; }

/* |q(x1) - q_tracer| ~ x1^order: fit over x1 = 1e-3..1e-7, and the value at 1e-12 */
static void TestTracerContinuity(const char *label, ImmixMixture m, Getter get, const char *qname)
{
  ImmixHCS  ht, h;
  double    lx[5], le[5], c0, c1, cov00, cov01, cov11, sumsq;
  char      name[200];
  PetscReal qt;
  PetscCallAbort(PETSC_COMM_SELF, ImmixHCSTracer(&m, &ht));
  qt = get(&ht);
  for (int k = 0; k < 5; k++) {
    m.x1 = pow(10.0, -3 - k);
    PetscCallAbort(PETSC_COMM_SELF, ImmixMixtureSetUp(&m));
    PetscCallAbort(PETSC_COMM_SELF, ImmixHCSCompute(&m, &h));
    lx[k] = log10(m.x1);
    le[k] = log10(fabs(get(&h) - qt));
  }
  gsl_fit_linear(lx, 1, le, 1, 5, &c0, &c1, &cov00, &cov01, &cov11, &sumsq);
  PetscSNPrintf(name, sizeof(name), "tracer continuity %s %s: convergence order (fit x1 = 1e-3..1e-7)", label, qname);
  CheckClose(name, c1, 1.0, 0.02, 0);
  m.x1 = 1e-12;
  PetscCallAbort(PETSC_COMM_SELF, ImmixMixtureSetUp(&m));
  PetscCallAbort(PETSC_COMM_SELF, ImmixHCSCompute(&m, &h));
  PetscSNPrintf(name, sizeof(name), "tracer continuity %s %s at x1 = 1e-12 (error ~ x1, no cancellation)", label, qname);
  CheckClose(name, get(&h), qt, 1e-10, 1e-13);
}

/* eq. 3.26 written out, at asymmetric mass ratios (mu = 1 cannot tell mu_12 from mu_21):
   Lambda4^(2) = <v^4>_2/(n v0^4), v0^2 = 2T/mbar, mbar = m1 m2/(m1+m2).  As x1 -> 0 the gas is a
   single IMM gas at T: <v^4>_2/n2 = d(d+2)(T/m2)^2 (1 + a2), so Lambda4^(2) = d(d+2)/4 (mbar/m2)^2
   (1 + a2), mbar/m2 = m1/(m1+m2) = mu/(1+mu) = mu_12, with a2 = 6(1-a)^2/(4d-7+3a(2-a)) of the
   single IMM gas.  Both forms are computed here from mu itself (not from the mixture's mred[][]):
   the seed's form and the (1 + a2) form, which agree identically (derivation check). */
static void TestTracerLambda42(PetscInt d, PetscReal mu, PetscReal a22)
{
  ImmixMixture m = Mix(d, mu, 0, 0.9, a22, 0.9);
  ImmixHCS     h;
  const double D = (double)d, a = (double)a22, mu12 = mu / (1.0 + mu);
  const double seed326 = D * (D + 2) / 4 * mu12 * mu12 * (3 * a * a - 6 * a + 4 * D - 1) / (6 * a - 3 * a * a + 4 * D - 7);
  const double a2 = 6 * (1 - a) * (1 - a) / (4 * D - 7 + 3 * a * (2 - a)), sonine = D * (D + 2) / 4 * mu12 * mu12 * (1 + a2);
  char         name[200];
  PetscCallAbort(PETSC_COMM_SELF, ImmixHCSTracer(&m, &h));
  PetscSNPrintf(name, sizeof(name), "eq 3.26 written out (mu_12 = mu/(1+mu)) = Gaussian (1 + a2) form, d=%d mu=%g alpha22=%g", (int)d, (double)mu, (double)a22);
  CheckClose(name, seed326, sonine, 1e-13, 0);
  PetscSNPrintf(name, sizeof(name), "tracer Lambda4_2 d=%d mu=%g alpha22=%g (disordered, steady: %s) vs eq 3.26 written out", (int)d, (double)mu, (double)a22, h.Lambda4_gas_steady ? "yes" : "no");
  CheckClose(name, h.Lambda4[1], seed326, 1e-13, 0);
}

/* second identity of eq. 3.25: in the ordered phase xi = 3 (1+b12)^2 (3-b12)^2 / (16 d (d+2)) */
static void TestXiOrdered(ImmixMixture m)
{
  ImmixHCS  h;
  PetscReal D = (PetscReal)m.d, b = m.beta[0][1];
  char      name[160];
  PetscCallAbort(PETSC_COMM_SELF, ImmixHCSTracer(&m, &h));
  PetscSNPrintf(name, sizeof(name), "eq 3.25 ordered xi closed form d=%d mu=%g (phase %s)", (int)m.d, (double)m.mu, h.ordered ? "ordered" : "disordered");
  CheckClose(name, h.xi, 3 * pow(1 + b, 2) * pow(3 - b, 2) / (16 * D * (D + 2)), 1e-12, 0);
}

/* Correction 3 of README: xi > 0 inside the disordered phase near mu_pm (fig. 3 system) */
static double TracerXi(double lnmu, void *ctx)
{
  ImmixMixture m = *(ImmixMixture *)ctx;
  ImmixHCS     h;
  m.mu = exp(lnmu);
  PetscCallAbort(PETSC_COMM_SELF, ImmixMixtureSetUp(&m));
  PetscCallAbort(PETSC_COMM_SELF, ImmixHCSTracer(&m, &h));
  return h.xi;
}

static void TestDisorderedFourthDivergence(void)
{
  ImmixMixture      m = Mix(2, 9.0, 1e-9, 0.9, 0.6, 0.9), t = Mix(2, 1, 0, 0.9, 0.6, 0.9);
  ImmixHCS          h, ht;
  gsl_function      F = {TracerXi, &t};
  gsl_root_fsolver *s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  double            lo[2] = {0.045, 7.5}, hi[2] = {0.08, 9.8};
  PetscCallAbort(PETSC_COMM_SELF, ImmixHCSCompute(&m, &h));
  PetscCallAbort(PETSC_COMM_SELF, ImmixHCSTracer(&m, &ht));
  CheckTrue("mu = 9 (fig 3 system) is disordered in the tracer limit", !ht.ordered);
  CheckTrue("mu = 9, x1 = 1e-9: xi > 0 (finite x1) although disordered", h.xi > 0);
  CheckClose("mu = 9: finite-x1 xi -> tracer xi = omega_4|0^(11)", h.xi, ht.xi, 1e-5, 0);
  for (int k = 0; k < 2; k++) {
    char   name[128];
    double r = 0;
    gsl_root_fsolver_set(s, &F, log(lo[k]), log(hi[k]));
    for (int it = 0; it < 100; it++) {
      gsl_root_fsolver_iterate(s);
      r = gsl_root_fsolver_root(s);
      if (gsl_root_test_interval(gsl_root_fsolver_x_lower(s), gsl_root_fsolver_x_upper(s), 0, 1e-12) == GSL_SUCCESS) break;
    }
    PetscSNPrintf(name, sizeof(name), "fourth moments stop existing inside the disordered phase at mu = %.6f (between mu_- and mu_+)", exp(r));
    CheckTrue(name, exp(r) > ht.mu_minus && exp(r) < ht.mu_plus);
  }
  gsl_root_fsolver_free(s);
}

static void TestEquivalentSpecies(PetscInt d, PetscReal alpha)
{
  const PetscReal xs[] = {1e-9, 0.1, 0.5, 0.9, 1 - 1e-9};
  for (int k = 0; k < 5; k++) {
    ImmixMixture m = Mix(d, 1, xs[k], alpha, alpha, alpha);
    ImmixHCS     h;
    PetscReal    D = (PetscReal)d, a2 = 6 * pow(1 - alpha, 2) / (4 * D - 7 + 6 * alpha - 3 * alpha * alpha);
    PetscReal    gauss = D * (D + 2) / 16; /* d(d+2)/4 mu12^2, mu12 = 1/2: Gaussian Lambda4 of the whole gas */
    char         name[160];
    PetscCallAbort(PETSC_COMM_SELF, ImmixHCSCompute(&m, &h));
    PetscSNPrintf(name, sizeof(name), "equivalent species d=%d alpha=%g x1=%g: gamma = 1", (int)d, (double)alpha, (double)xs[k]);
    CheckClose(name, h.gamma, 1, 1e-12, 0);
    PetscSNPrintf(name, sizeof(name), "equivalent species d=%d alpha=%g x1=%g: lambda = -(1-alpha^2)/(2d)", (int)d, (double)alpha, (double)xs[k]);
    CheckClose(name, h.lambda, -(1 - alpha * alpha) / (2 * D), 1e-12, 1e-15);
    PetscSNPrintf(name, sizeof(name), "equivalent species d=%d alpha=%g x1=%g: Lambda4 total = Gaussian (1 + a2), a2 of a single IMM gas", (int)d, (double)alpha, (double)xs[k]);
    CheckClose(name, h.Lambda4[0] + h.Lambda4[1], gauss * (1 + a2), 1e-11, 0);
  }
}

static void TestElastic(PetscInt d, PetscReal mu, PetscReal x1)
{
  ImmixMixture m = Mix(d, mu, x1, 1, 1, 1);
  ImmixHCS     h;
  char         name[160];
  PetscCallAbort(PETSC_COMM_SELF, ImmixHCSCompute(&m, &h));
  PetscSNPrintf(name, sizeof(name), "elastic d=%d mu=%g x1=%g: lambda = 0", (int)d, (double)mu, (double)x1);
  CheckClose(name, h.lambda, 0, 0, 1e-14);
  PetscSNPrintf(name, sizeof(name), "elastic d=%d mu=%g x1=%g: gamma = 1", (int)d, (double)mu, (double)x1);
  CheckClose(name, h.gamma, 1, 1e-12, 0);
  for (int i = 0; i < 2; i++) {
    PetscReal gauss = m.x[i] * d * (d + 2) * pow(m.mbar / (2 * m.m[i]), 2);
    PetscSNPrintf(name, sizeof(name), "elastic d=%d mu=%g x1=%g: Lambda4_%d Gaussian", (int)d, (double)mu, (double)x1, i + 1);
    CheckClose(name, h.Lambda4[i], gauss, 1e-11, 1e-15);
  }
}

static void TestRelabel(ImmixMixture m)
{
  ImmixMixture s;
  ImmixHCS     h, hs;
  char         name[160];
  PetscCallAbort(PETSC_COMM_SELF, ImmixMixtureSwapSpecies(&m, &s));
  PetscCallAbort(PETSC_COMM_SELF, ImmixHCSCompute(&m, &h));
  PetscCallAbort(PETSC_COMM_SELF, ImmixHCSCompute(&s, &hs));
  PetscSNPrintf(name, sizeof(name), "relabelling mu=%g x1=%g: lambda", (double)m.mu, (double)m.x1);
  CheckClose(name, hs.lambda, h.lambda, 1e-12, 1e-15);
  PetscSNPrintf(name, sizeof(name), "relabelling mu=%g x1=%g: p1* <-> p2*", (double)m.mu, (double)m.x1);
  CheckClose(name, hs.p[1], h.p[0], 1e-11, 1e-15);
  PetscSNPrintf(name, sizeof(name), "relabelling mu=%g x1=%g: gamma -> 1/gamma", (double)m.mu, (double)m.x1);
  CheckClose(name, hs.gamma * h.gamma, 1, 1e-11, 0);
  PetscSNPrintf(name, sizeof(name), "relabelling mu=%g x1=%g: Lambda4_1 <-> Lambda4_2 (%s)", (double)m.mu, (double)m.x1, h.fourth_exists ? "steady" : "both diverge");
  if (h.fourth_exists) CheckClose(name, hs.Lambda4[1], h.Lambda4[0], 1e-11, 1e-15);
  else CheckTrue(name, !hs.fourth_exists && isinf(hs.Lambda4[1]) && isinf(h.Lambda4[0]));
  PetscSNPrintf(name, sizeof(name), "relabelling mu=%g x1=%g: xi", (double)m.mu, (double)m.x1);
  CheckClose(name, hs.xi, h.xi, 1e-11, 1e-15);
}

static int RelaxRHS(double t, const double y[], double f[], void *ctx)
{
  const ImmixHCS *h = (const ImmixHCS *)ctx;
  (void)t;
  for (int i = 0; i < 2; i++) f[i] = h->L[i][0] * y[0] + h->L[i][1] * y[1] + h->D[i];
  return GSL_SUCCESS;
}

static void TestRelaxation(ImmixMixture m)
{
  ImmixHCS          h;
  gsl_odeiv2_system sys = {RelaxRHS, NULL, 2, &h};
  gsl_odeiv2_driver *drv;
  double            y[2] = {0.3, 1.7}, t = 0;
  PetscReal         M0[2] = {0.3, 1.7}, M[2];
  PetscCallAbort(PETSC_COMM_SELF, ImmixHCSCompute(&m, &h));
  drv = gsl_odeiv2_driver_alloc_y_new(&sys, gsl_odeiv2_step_rk8pd, 1e-3, 1e-13, 1e-13);
  gsl_odeiv2_driver_apply(drv, &t, 7.5, y);
  gsl_odeiv2_driver_free(drv);
  PetscCallAbort(PETSC_COMM_SELF, ImmixHCSFourthRelax(&h, M0, 7.5, M));
  CheckClose("eq 3.18 relaxation vs GSL rk8pd integration: Lambda4_1(7.5)", M[0], y[0], 1e-9, 1e-12);
  CheckClose("eq 3.18 relaxation vs GSL rk8pd integration: Lambda4_2(7.5)", M[1], y[1], 1e-9, 1e-12);
  if (h.fourth_exists) {
    PetscCallAbort(PETSC_COMM_SELF, ImmixHCSFourthRelax(&h, M0, 2000, M));
    CheckClose("eq 3.18 relaxation tends to the steady Lambda4_2", M[1], h.Lambda4[1], 1e-10, 0);
  }
}

int main(int argc, char **argv)
{
  PetscCall(PetscInitialize(&argc, &argv, NULL, NULL));
  TestCritical();
  TestPaperFiniteX1(3, 0.5, 0.5, 0.8, 0.8, 0.8);
  TestPaperFiniteX1(3, 4, 0.3, 0.7, 0.9, 0.6);
  TestPaperFiniteX1(2, 10, 1e-4, 0.9, 0.6, 0.9);
  TestPaperFiniteX1(2, 0.02, 0.2, 0.5, 0.95, 0.75);
  /* both phases of the fig. 3 system and the heavy ordered phase of fig. 2 */
  {
    ImmixMixture dis = Mix(2, 1.0, 0, 0.9, 0.6, 0.9), light = Mix(2, 0.02, 0, 0.9, 0.6, 0.9), heavy = Mix(2, 20, 0, 0.9, 0.6, 0.9), h3 = Mix(3, 30, 0, 0.8, 0.8, 0.8);
    TestTracerContinuity("disordered d=2 mu=1", dis, GetLambda, "lambda");
    TestTracerContinuity("disordered d=2 mu=1", dis, GetGamma, "gamma (eq 3.22)");
    TestTracerContinuity("disordered d=2 mu=1", dis, GetL42, "Lambda4_2 (eq 3.26)");
    TestTracerContinuity("disordered d=2 mu=1", dis, GetXi, "xi (eq 3.24)");
    TestTracerContinuity("disordered d=2 mu=0.5", Mix(2, 0.5, 0, 0.9, 0.6, 0.9), GetL42, "Lambda4_2 (eq 3.26)");
    TestTracerContinuity("disordered d=2 mu=2", Mix(2, 2.0, 0, 0.9, 0.6, 0.9), GetL42, "Lambda4_2 (eq 3.26)");
    TestTracerContinuity("ordered light d=2 mu=0.02", light, GetE1, "E1/E (eq 3.23)");
    TestTracerContinuity("ordered light d=2 mu=0.02", light, GetLambda, "lambda");
    TestTracerContinuity("ordered light d=2 mu=0.02", light, GetXi, "xi (eq 3.25)");
    TestTracerContinuity("ordered heavy d=2 mu=20", heavy, GetE1, "E1/E (eq 3.23)");
    TestTracerContinuity("ordered heavy d=3 alpha=0.8 mu=30", h3, GetE1, "E1/E (eq 3.23)");
    TestTracerContinuity("ordered heavy d=3 alpha=0.8 mu=30", h3, GetXi, "xi (eq 3.25)");
  }
  TestTracerLambda42(2, 0.5, 0.6);
  TestTracerLambda42(2, 2.0, 0.6);
  TestTracerLambda42(3, 0.5, 0.8);
  TestTracerLambda42(3, 2.0, 0.8);
  TestXiOrdered(Mix(2, 0.02, 0, 0.9, 0.6, 0.9));
  TestXiOrdered(Mix(2, 20, 0, 0.9, 0.6, 0.9));
  TestXiOrdered(Mix(3, 30, 0, 0.8, 0.8, 0.8));
  TestDisorderedFourthDivergence();
  TestEquivalentSpecies(3, 0.8);
  TestEquivalentSpecies(2, 0.5);
  TestElastic(3, 4, 0.3);
  TestElastic(2, 0.1, 1e-6);
  TestRelabel(Mix(3, 4, 0.3, 0.7, 0.9, 0.6));
  TestRelabel(Mix(2, 0.05, 1e-6, 0.9, 0.6, 0.9));
  TestRelabel(Mix(2, 0.3, 1e-6, 0.9, 0.6, 0.9));
  TestRelaxation(Mix(3, 2, 0.4, 0.8, 0.7, 0.9));
  TestRelaxation(Mix(2, 20, 1e-4, 0.9, 0.6, 0.9));
  PetscCall(PetscFinalize());
  return CheckSummary("test_hcs");
}
