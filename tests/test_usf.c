/*
   Exact uniform-shear-flow second moments (include/immix/usf.h, docs/dsmc_usf.md USF.1-USF.6):
   elastic Maxwell molecules (eta = (d+2)/2 and the exact steady rheology of the reduced
   protocol, USF.4), the inelastic steady state of the physical protocol (USF.5), the linear
   limit eta_usf -> immix's CE eta for a single gas, binary and ternary mixtures (and the
   trap p/(nu_eta - zeta) of the reduced protocol), species splitting, the energy balance,
   and the refusal of non-Maxwell models.
*/
#include <immix/usf.h>
#include <immix/multi.h>
#include <immix/collision.h>
#include <immix/context.h>
#include <gsl/gsl_poly.h>
#include "multi_common.h"

static ImmixTransportSolver tr;

static PetscErrorCode CEEta(const ImmixMixture *mix, PetscReal *eta)
{
  ImmixMultiCoefficients c;

  PetscFunctionBegin;
  PetscCall(ImmixTransportSolverSolve(tr, mix));
  PetscCall(ImmixTransportSolverGetCoefficients(tr, &c));
  *eta = c.eta;
  PetscFunctionReturn(0);
}

/* the largest real root g of (g - lambda)(nu + g)^2 = (2/d) a^2 (nu + lambda) (USF.4) */
static double GrowthRate(double nu, double lambda, double a, PetscInt d)
{
  double r[3];
  /* g^3 + (2 nu - lambda) g^2 + (nu^2 - 2 lambda nu) g - lambda nu^2 - (2/d) a^2 (nu + lambda) = 0 */
  int n = gsl_poly_solve_cubic(2 * nu - lambda, nu * nu - 2 * lambda * nu, -lambda * nu * nu - 2.0 / d * a * a * (nu + lambda), &r[0], &r[1], &r[2]);
  return r[n - 1]; /* the largest real root (the others are < -nu or complex) */
}

static PetscErrorCode SingleGas(PetscInt d, PetscReal alpha)
{
  const PetscReal m[1] = {1}, x[1] = {1}, al[1] = {alpha};
  ImmixMixture    mix  = Species(d, 1, m, x, al);
  ImmixUSF        u;
  ImmixUSFState   st[2];
  PetscReal       tt[2], eta, nu, lam, g, a = 0.7;
  char            name[160];

  PetscFunctionBegin;
  PetscCall(CEEta(&mix, &eta));
  PetscCall(ImmixUSFSetUp(&mix, NULL, a, IMMIX_USF_REDUCED, &u));
  nu  = u.tau[0][0];
  lam = u.Q[0][0];
  if (alpha == 1) {
    PetscCall(PetscSNPrintf(name, sizeof name, "d = %d elastic Maxwell: nu_eta = 2/(d+2), CE eta = (d+2)/2", (int)d));
    CheckClose(name, nu, 2.0 / (d + 2), 1e-14, 0);
    CheckClose(name, eta, 0.5 * (d + 2), 1e-13, 0);
    CheckClose("elastic: the trace is conserved (Q = 0)", lam, 0, 0, 1e-15);
  }
  /* USF.4: reduced protocol, the scaled tensor tends to the exponential solution */
  g     = GrowthRate(nu, lam, a, d);
  tt[0] = 300;
  tt[1] = 301;
  PetscCall(ImmixUSFEvolve(&u, NULL, 2, tt, st));
  PetscCall(PetscSNPrintf(name, sizeof name, "d = %d alpha = %g, reduced protocol a* = %g: eta_usf -> (nu+lambda)/(nu+g)^2 (USF.4)", (int)d, (double)alpha, (double)a));
  CheckClose(name, st[1].eta, (nu + lam) / ((nu + g) * (nu + g)), 1e-9, 0);
  PetscCall(PetscSNPrintf(name, sizeof name, "d = %d alpha = %g, reduced protocol: growth rate d ln T/dtau = g (USF.4)", (int)d, (double)alpha));
  CheckClose(name, log(st[1].T / st[0].T), g, 1e-8, 0);
  PetscCall(PetscSNPrintf(name, sizeof name, "d = %d alpha = %g: P_yy/p -> (nu+lambda)/(nu+g) (USF.4)", (int)d, (double)alpha));
  CheckClose(name, st[1].P[0].yy / st[1].T, (nu + lam) / (nu + g), 1e-9, 0); /* n = T(0) = 1: p = T/T(0) */
  if (alpha < 1) {
    /* USF.5: physical protocol reaches the steady USF (g = 0): a*_s^2 = -d lambda nu^2/(2 (nu + lambda)), eta = (nu + lambda)/nu^2 */
    PetscReal as = PetscSqrtReal(-0.5 * d * lam * nu * nu / (nu + lam)), t1[1] = {4000};
    ImmixUSFState s1;
    PetscCall(ImmixUSFSetUp(&mix, NULL, 0.01, IMMIX_USF_PHYSICAL, &u));
    PetscCall(ImmixUSFEvolve(&u, NULL, 1, t1, &s1));
    PetscCall(PetscSNPrintf(name, sizeof name, "d = %d alpha = %g, physical protocol: steady a*^2 = -d lambda nu^2/(2 (nu + lambda)) (USF.5)", (int)d, (double)alpha));
    CheckClose(name, s1.astar, as, 1e-8, 0);
    CheckClose("physical protocol, steady USF: eta_usf = (nu + lambda)/nu^2 (USF.5)", s1.eta, (nu + lam) / (nu * nu), 1e-8, 0);
  }
  PetscFunctionReturn(0);
}

/* USF.6: the a* -> 0 plateau; a0 chosen so that a*(tau) = 1e-4 at tau = 40/(slowest stress rate) */
static PetscErrorCode Plateau(const char *what, const ImmixMixture *mix, PetscReal tol)
{
  ImmixUSF      u;
  ImmixUSFState st;
  PetscReal     eta, rate = PETSC_MAX_REAL, t1[1], Ms[IMMIX_MAXS * IMMIX_MAXS], re, im;
  char          name[200];
  const PetscInt s = mix->s;

  PetscFunctionBegin;
  PetscCall(CEEta(mix, &eta));
  PetscCall(ImmixUSFSetUp(mix, NULL, 1, IMMIX_USF_PHYSICAL, &u));
  /* slowest stress relaxation: the largest eigenvalue of -(tau + lambda/2 I) */
  for (PetscInt i = 0; i < s; i++)
    for (PetscInt j = 0; j < s; j++) Ms[i * s + j] = -u.tau[i][j] - (i == j ? 0.5 * u.lambda : 0);
  if (s == 1) re = Ms[0], im = 0;
  else PetscCall(ImmixDenseEigenMax(s, Ms, &re, &im));
  rate  = -re;
  t1[0] = 40 / rate;
  /* also the HCS temperature-ratio relaxation must be done: the start is the HCS itself */
  PetscCall(ImmixUSFSetUp(mix, NULL, 1e-4 * PetscExpReal(0.5 * u.lambda * t1[0]), IMMIX_USF_PHYSICAL, &u));
  PetscCall(ImmixUSFEvolve(&u, NULL, 1, t1, &st));
  PetscCall(PetscSNPrintf(name, sizeof name, "%s: eta_usf(tau = %.0f, a* = %.1e) = CE eta (USF.6)", what, (double)t1[0], (double)st.astar));
  CheckClose(name, st.eta, eta, tol, 0);
  if (s == 1) { /* the trap: a* constant in tau gives p/(nu_eta - zeta) = 1/(nu_eta + lambda) */
    PetscCall(ImmixUSFSetUp(mix, NULL, 1e-4, IMMIX_USF_REDUCED, &u));
    PetscCall(ImmixUSFEvolve(&u, NULL, 1, t1, &st));
    PetscCall(PetscSNPrintf(name, sizeof name, "%s, reduced protocol: eta_usf = 1/(nu_eta + lambda) != CE", what));
    CheckClose(name, st.eta, 1 / (u.tau[0][0] + u.lambda), tol, 0);
    CheckTrue("the reduced protocol's value differs from CE by more than 1%", fabs(st.eta / eta - 1) > 0.01);
  }
  PetscFunctionReturn(0);
}

/* splitting the last species into two identical halves changes nothing */
static PetscErrorCode Splitting(void)
{
  const PetscReal m2[2] = {2.5, 1}, x2[2] = {0.3, 0.7}, a2[3] = {0.7, 0.8, 0.9};
  const PetscReal m3[3] = {2.5, 1, 1}, x3[3] = {0.3, 0.35, 0.35}, a3[6] = {0.7, 0.8, 0.8, 0.9, 0.9, 0.9};
  ImmixMixture    b = Species(3, 2, m2, x2, a2), t = Species(3, 3, m3, x3, a3);
  ImmixUSF        ub, ut;
  ImmixUSFState   sb[3], st[3];
  const PetscReal tt[3] = {5, 20, 60};
  Acc             acc = {0};

  PetscFunctionBegin;
  PetscCall(ImmixUSFSetUp(&b, NULL, 0.3, IMMIX_USF_PHYSICAL, &ub));
  PetscCall(ImmixUSFSetUp(&t, NULL, 0.3, IMMIX_USF_PHYSICAL, &ut));
  PetscCall(ImmixUSFEvolve(&ub, NULL, 3, tt, sb));
  PetscCall(ImmixUSFEvolve(&ut, NULL, 3, tt, st));
  for (PetscInt k = 0; k < 3; k++) {
    AccAdd(&acc, st[k].T, sb[k].T, 1e-8, 0);
    AccAdd(&acc, st[k].eta, sb[k].eta, 1e-8, 0);
    AccAdd(&acc, st[k].P[0].xy, sb[k].P[0].xy, 1e-8, 0);
    AccAdd(&acc, st[k].P[0].xx, sb[k].P[0].xx, 1e-8, 0);
    AccAdd(&acc, st[k].P[1].xy + st[k].P[2].xy, sb[k].P[1].xy, 1e-8, 0);
    AccAdd(&acc, st[k].P[1].yy + st[k].P[2].yy, sb[k].P[1].yy, 1e-8, 0);
    AccAdd(&acc, st[k].P[1].zz, st[k].P[2].zz, 1e-10, 0);
  }
  AccCheck("species splitting (binary = ternary with species 2 halved), a*_0 = 0.3, tau = 5, 20, 60", &acc);
  PetscFunctionReturn(0);
}

/* energy: d(sum tr P)/dtau = d sum_ij Q_ij p_j - 2 a* P_xy, by centred differences of the trajectory */
static PetscErrorCode Energy(void)
{
  const PetscReal m[3] = {0.4, 3, 1}, x[3] = {0.2, 0.3, 0.5}, a[6] = {0.6, 0.75, 0.8, 0.9, 0.7, 0.85};
  ImmixMixture    mix = Species(2, 3, m, x, a);
  ImmixUSF        u;
  const PetscReal h = 1e-3;
  PetscReal       tt[3] = {10 - h, 10, 10 + h}, tr3[3], loss = 0, Pxy = 0;
  ImmixUSFState   st[3];

  PetscFunctionBegin;
  PetscCall(ImmixUSFSetUp(&mix, NULL, 0.5, IMMIX_USF_PHYSICAL, &u));
  PetscCall(ImmixUSFEvolve(&u, NULL, 3, tt, st));
  for (PetscInt k = 0; k < 3; k++) {
    tr3[k] = 0;
    for (PetscInt i = 0; i < 3; i++) tr3[k] += st[k].P[i].xx + st[k].P[i].yy;
  }
  for (PetscInt i = 0; i < 3; i++) {
    for (PetscInt j = 0; j < 3; j++) loss += 2 * u.Q[i][j] * 0.5 * (st[1].P[j].xx + st[1].P[j].yy);
    Pxy += st[1].P[i].xy;
  }
  CheckClose("energy balance d tr P/dtau = d sum Q p - 2 a* P_xy (ternary, d = 2, a*_0 = 0.5)", (tr3[2] - tr3[0]) / (2 * h), loss - 2 * st[1].astar * Pxy, 1e-6, 0);
  CheckTrue("viscous heating is positive (P_xy < 0)", Pxy < 0);
  { /* ImmixUSFRHS at the state of tau = 10 (T(0) = 1 from the HCS start) against the centred differences */
    ImmixUSFTensor dP[3];
    Acc            acc = {0};
    PetscCall(ImmixUSFRHS(&u, st[1].P, dP));
    for (PetscInt i = 0; i < 3; i++) {
      AccAdd(&acc, dP[i].xx, (st[2].P[i].xx - st[0].P[i].xx) / (2 * h), 1e-5, 1e-9);
      AccAdd(&acc, dP[i].xy, (st[2].P[i].xy - st[0].P[i].xy) / (2 * h), 1e-5, 1e-9);
      AccAdd(&acc, dP[i].yy, (st[2].P[i].yy - st[0].P[i].yy) / (2 * h), 1e-5, 1e-9);
    }
    AccCheck("ImmixUSFRHS = centred differences of the trajectory (ternary, d = 2)", &acc);
  }
  PetscFunctionReturn(0);
}

static PetscErrorCode SetUpHS(void *c)
{
  ImmixUSF           u;
  const PetscReal    m[1] = {1}, x[1] = {1}, al[1] = {0.9};
  ImmixMixture       mix = Species(3, 1, m, x, al);
  return ImmixUSFSetUp(&mix, (ImmixCollision)c, 0.1, IMMIX_USF_PHYSICAL, &u);
}

static PetscErrorCode Refuse(void)
{
  const char *types[2] = {IMMIX_COLLISION_HARD_SPHERES, IMMIX_COLLISION_MAXWELL_IMPROVED};

  PetscFunctionBegin;
  for (int k = 0; k < 2; k++) {
    ImmixCollision coll;
    PetscErrorCode err;
    char           name[128];
    PetscCall(ImmixCollisionCreate(PETSC_COMM_SELF, &coll));
    PetscCall(ImmixCollisionSetType(coll, types[k]));
    PetscCall(PetscPushErrorHandler(PetscReturnErrorHandler, NULL));
    err = SetUpHS(coll);
    PetscCall(PetscPopErrorHandler());
    PetscCall(PetscSNPrintf(name, sizeof name, "usf refuses -collision %s", types[k]));
    CheckTrue(name, err == PETSC_ERR_SUP);
    PetscCall(ImmixCollisionDestroy(&coll));
  }
  PetscFunctionReturn(0);
}

int main(int argc, char **argv)
{
  PetscCall(PetscInitialize(&argc, &argv, NULL, NULL));
  PetscCall(ImmixContextCreate(PETSC_COMM_SELF, &ctx));
  PetscCall(ImmixTransportSolverCreate(PETSC_COMM_SELF, &tr));
  PetscCall(ImmixTransportSolverSetFromOptions(tr));
  PetscCall(SingleGas(3, 1));
  PetscCall(SingleGas(2, 1));
  PetscCall(SingleGas(3, 0.8));
  PetscCall(SingleGas(2, 0.6));
  {
    const PetscReal m[1] = {1}, x[1] = {1}, a1[1] = {0.8};
    const PetscReal mb[2] = {2, 1}, xb[2] = {0.2, 0.8}, ab[3] = {0.9, 0.9, 0.6};
    const PetscReal mt[3] = {0.5, 4, 1}, xt[3] = {0.25, 0.15, 0.6}, at[6] = {0.7, 0.8, 0.9, 0.85, 0.75, 0.95};
    ImmixMixture    one = Species(3, 1, m, x, a1), bin = Species(2, 2, mb, xb, ab), ter = Species(3, 3, mt, xt, at);
    PetscCall(Plateau("single gas d = 3 alpha = 0.8", &one, 1e-6));
    PetscCall(Plateau("binary d = 2 mu = 2 x1 = 0.2 (fig. 3 alphas)", &bin, 1e-6));
    PetscCall(Plateau("ternary d = 3", &ter, 1e-6));
  }
  PetscCall(Splitting());
  PetscCall(Energy());
  PetscCall(Refuse());
  PetscCall(ImmixTransportSolverDestroy(&tr));
  PetscCall(ImmixContextDestroy(&ctx));
  {
    int rc = CheckSummary("test_usf");
    PetscCall(PetscFinalize());
    return rc;
  }
}
