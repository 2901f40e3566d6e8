/*
   Tracer limit x1 -> 0 of the Navier-Stokes coefficients: the closed forms of seed
   sect. 4, coded independently of the moment engine, with the misprints corrected
   (docs/transport.md sect. 8 lists them with the evidence; tests/test_transport_tracer.c
   shows that the finite-x1 systems converge to these forms and not to the printed ones).
   Units n = T = m2 = nu = 1 (p = 1, rho -> m2 n = 1).

   Disordered phase (lambda = lambda2^(0), gamma finite, E1/E = 0):
     D    eq. 4.4;  Dp = D' = 0;  eta = eta_dis eq. 4.16 (eta1 = 0);
     L = L2 eq. 4.21, kappa = kappa2 eq. 4.22 (chi22 eq. 4.23), L1 = kappa1 = 0;
     D''_1 eq. 4.24 (chi11 eq. 4.25.0, B12* eq. 4.28);
     D''_2 eq. 4.25 CORRECTED: the first term of the bracket is (d+2)/2 (2 gamma - 1),
           not (d+2)/2  (limit of b16.1: d/dx1 (p2*^2/x2) -> 1 - 2 gamma), and B21*
           eq. 4.29 CORRECTED: its first term carries (1 + alpha22), not (1 + alpha12).
   Ordered phase (lambda = lambda1^(0), E1/E eq. 3.23, gamma = inf):
     D eq. 4.13 with p1^(1) eq. 4.7, lambda1^(1) eq. 4.9 (4.8, 4.10-4.12);
     Dp eq. 4.14, D' eq. 4.15;
     eta1 eq. 4.17 (= 2 E1/E/(lambda1^(0) + 2 tau11): the denominator factorises),
     eta2 eq. 4.18 with tau22 of eq. 4.20 CORRECTED to (1+alpha22)(d+1-alpha22)/(d(d+2));
     D'', L, kappa diverge (Y_3..Y_6 ∝ p1^(0)2/x1, Y_1 ∝ (p1^(0)/x1)^2, so D'' ~ 1/x1^2):
     reported as +inf with status DIVERGES.
   At the critical mass ratios (|ln(mu/mu_pm)| < crit_tol) gamma diverges and with it D
   (and D''): reported as +inf.
*/
#include <immix/transport.h>

/*@
   ImmixTransportTracer - the tracer-limit (x1 -> 0) Navier-Stokes coefficients of seed sect. 4, corrected (docs/transport.md sect. 8), pole tolerance IMMIX_TRANSPORT_POLE_TOL

   Not collective

   Input Parameters:
+  mix - the binary mixture (x1 is not used)
-  crit_tol - points with |ln(mu/mu_pm)| < crit_tol are reported as diverging (gamma, D, D'')

   Output Parameter:
.  t - the coefficients, statuses, poles and note; units n = T = m2 = nu = 1

.seealso: ImmixTransportTracerTol(), ImmixTransportComputeDirect()
@*/
PetscErrorCode ImmixTransportTracer(const ImmixMixture *mix, PetscReal crit_tol, ImmixTransport *t)
{
  PetscFunctionBegin;
  PetscCall(ImmixTransportTracerTol(mix, crit_tol, IMMIX_TRANSPORT_POLE_TOL, t));
  PetscFunctionReturn(0);
}

static PetscBool Finite(int n, const PetscReal v[])
{
  for (int k = 0; k < n; k++)
    if (!PetscIsNormalReal(v[k]) && v[k] != 0) return PETSC_FALSE;
  return PETSC_TRUE;
}

static PetscErrorCode AppendNote(ImmixTransport *t, const char text[])
{
  PetscFunctionBegin;
  if (t->note[0]) PetscCall(PetscStrlcat(t->note, "; ", sizeof(t->note)));
  PetscCall(PetscStrlcat(t->note, text, sizeof(t->note)));
  PetscFunctionReturn(0);
}

/* a system whose closed form produced a non-finite value without a status: DIVERGES */
static PetscErrorCode GuardNonFinite(ImmixTransport *t)
{
  const PetscReal m[] = {t->D, t->Dp, t->Dprime}, v[] = {t->eta1, t->eta2}, h[] = {t->Dpp1, t->Dpp2, t->L1, t->L2, t->kappa1, t->kappa2};
  PetscBool       fm = Finite(3, m), fv = Finite(2, v), fh = Finite(6, h);

  PetscFunctionBegin;
  if (!fm && t->mass_status == IMMIX_COEF_OK) {
    t->mass_status = IMMIX_COEF_DIVERGES;
    PetscCall(AppendNote(t, "mass: vanishing denominator, D Dp D' diverge"));
  }
  if (!fv && t->visc_status == IMMIX_COEF_OK) {
    t->visc_status = IMMIX_COEF_DIVERGES;
    PetscCall(AppendNote(t, "visc: vanishing denominator, eta diverges"));
  }
  if (!fh && t->heat_status == IMMIX_COEF_OK) {
    t->heat_status = IMMIX_COEF_DIVERGES;
    PetscCall(AppendNote(t, "heat: vanishing denominator, D'' L kappa diverge"));
  }
  PetscFunctionReturn(0);
}

/*@
   ImmixTransportTracerTol - the tracer-limit Navier-Stokes coefficients with a given pole tolerance

   Not collective

   Input Parameters:
+  mix - the binary mixture (x1 is not used)
.  crit_tol - the distance |ln(mu/mu_pm)| to a critical mass ratio within which gamma, D and D'' are +inf
-  pole_tol - the relative distance to a zero of a denominator of the closed forms (sect. 11)

   Output Parameter:
.  t - the coefficients, statuses, poles, note and the HCS (ImmixHCSTracer())

   Notes:
   The closed forms of seed sect. 4, coded independently of the moment engine, with the
   misprints corrected (eqs. 4.25, 4.29, 4.20; docs/transport.md sect. 8).  Disordered
   phase: D eq. 4.4, Dp = D' = 0, eta = eta_dis eq. 4.16, L, kappa eqs. 4.21-4.22, D''_i eqs.
   4.24-4.25.  Ordered phase: D eq. 4.13, Dp eq. 4.14, D' eq. 4.15, eta_i eqs. 4.17-4.18;
   D'', L, kappa diverge as 1/x1^2, 1/x1 (+inf with status IMMIX_COEF_DIVERGES).  Any other
   non-finite value is flagged as a vanishing denominator.

   Errors: PETSC_ERR_SUP for a mixture that is not binary.

.seealso: ImmixTransportTracer(), ImmixTransportTracerPolesCompute(), ImmixHCSTracer()
@*/
PetscErrorCode ImmixTransportTracerTol(const ImmixMixture *mix, PetscReal crit_tol, PetscReal pole_tol, ImmixTransport *t)
{
  ImmixHCS  h;
  PetscReal d = (PetscReal)mix->d, mu = mix->mu, a11 = mix->alpha[0][0], a22 = mix->alpha[1][1], a12 = mix->alpha[0][1];
  PetscReal b12 = mix->beta[0][1], b21 = mix->beta[1][0], m1 = mix->m[0];
  PetscReal l1, l2, nuD, X, Y, Z, tau11, tau22, tau21, chi22, lam;
  PetscBool critical;

  PetscFunctionBegin;
  PetscCall(ImmixMixtureCheckBinary(mix, "the tracer-limit transport closed forms"));
  PetscCall(PetscMemzero(t, sizeof(*t)));
  PetscCall(ImmixHCSTracer(mix, &h));
  l1       = h.lambda0[0];
  l2       = h.lambda0[1];
  nuD      = (1 + b12) / (2 * d);                                                       /* after b4 */
  X        = d * l1 + 0.5 * (1 - a11 * a11);                                            /* eq. 4.10 */
  Y        = d * l2 + 0.25 * (1 + b21) * (3 - b21);                                     /* eq. 4.11 */
  Z        = PetscSqr(mix->mred[0][1] * mix->mred[1][0]) * PetscPowRealInt(1 + a12, 4); /* eq. 4.12 */
  tau11    = (1 + b12) * (2 * d + 3 - b12) / (2 * d * (d + 2));                         /* eq. 4.19 */
  tau22    = (1 + a22) * (d + 1 - a22) / (d * (d + 2));                                 /* eq. 4.20, corrected */
  tau21    = -(1 + b12) * (1 + b21) / (2 * d * (d + 2));                                /* eq. 4.20 */
  chi22    = -(1 + a22) / (4 * d * (d + 2)) * ((d + 8) * a22 - 5 * d - 4);              /* eq. 4.23 */
  critical = (h.dist_critical < crit_tol || l1 == l2) ? PETSC_TRUE : PETSC_FALSE;
  t->hcs     = h;
  t->ordered = h.ordered;
  t->lambda  = h.lambda;
  t->p1      = h.E1_E;
  if (!h.ordered) {
    PetscReal g = h.gamma, Ds, D1, D2, B12s, B21s, chi11, chi21, l21, den, L2, k2;
    lam = l2;
    t->D = critical ? IMMIX_INF : g / (m1 * (nuD + 0.5 * lam)); /* eq. 4.4 */
    t->Dp = t->Dprime = 0;
    t->eta1 = 0;
    t->eta2 = ImmixTransportEtaDis(mix); /* eq. 4.16 */
    den  = (lam + chi22) * (2.5 * lam + chi22) + 0.5 * lam * lam;
    L2   = -0.5 * (d + 2) * lam / den;                    /* eq. 4.21 */
    k2   = 0.5 * (d + 2) * (2.5 * lam + chi22) / den;     /* eq. 4.22 */
    B12s = -PetscSqr(1 + b12) / (16 * d) * (2 * d + 1 - 3 * b12); /* eq. 4.28 */
    B21s = -(1 + a22) / (8 * d * (d + 2)) * (a22 * (d * d - 2 * d - 8) + 3 * d * (d + 2)) + (1 + b21) / (16 * mu * d) * (4 * d - 1 - 6 * b21 + 3 * b21 * b21); /* eq. 4.29, corrected */
    chi11 = -PetscSqr(1 + b12) / (8 * d * (d + 2)) * (2 * d + 16 - 3 * (1 + b12) - 12 * (d + 2) / (1 + b12)); /* eq. 4.25.0 */
    chi21 = -3 / (8 * d * (d + 2)) * (1 + b12) * PetscSqr(1 + b21); /* eq. 4.26 */
    l21   = Z / (d * d * (l2 - l1)) - Y / d;                         /* eq. 4.27 */
    Ds    = m1 * t->D;                                               /* D*_dis = (m1 nu/p) D_dis */
    D1    = 0.5 * (d + 2) / m1 * (g * g - 2 * mu / (d + 2) * B12s * Ds) / (1.5 * lam + chi11);             /* eq. 4.24 */
    D2    = -(0.5 * (d + 2) * (2 * g - 1) + chi21 * D1 + (L2 + k2) * l21 - B21s * Ds) / (1.5 * lam + chi22); /* eq. 4.25, corrected */
    t->L1 = t->kappa1 = 0;
    t->L2     = L2;
    t->kappa2 = k2;
    t->Dpp1   = critical ? IMMIX_INF : D1;
    t->Dpp2   = critical ? IMMIX_INF : D2;
    t->dp1_dx1     = g;   /* p1* = gamma x1 + O(x1^2) (T2 -> T) */
    t->dlambda_dx1 = l21;
    t->heat_status = critical ? IMMIX_COEF_DIVERGES : IMMIX_COEF_OK;
    t->mass_status = critical ? IMMIX_COEF_DIVERGES : IMMIX_COEF_OK;
  } else {
    PetscReal E = h.E1_E, l11, l12, p11;
    lam       = l1;
    l11       = Z / (d * d * (l1 - l2)) - X / d;                                                  /* eq. 4.9 */
    l12       = -(d * d * l11 * l11 + d * l11 * (X + Y) + X * Y + Z) / (d * d * (l1 - l2));        /* eq. 4.8 */
    p11       = -4 * d * E * E * l12 / ((1 + b12) * (1 + b21));                                  /* eq. 4.7 */
    t->Dp     = E / (nuD + 1.5 * lam + lam * lam / (2 * nuD));                                    /* eq. 4.14, rho -> 1 */
    t->Dprime = lam / (2 * nuD) * t->Dp;                                                          /* eq. 4.15 */
    t->D      = critical ? IMMIX_INF : (p11 - l11 * (t->Dp + t->Dprime)) / (m1 * (nuD + 0.5 * lam)); /* eq. 4.13 */
    t->eta1   = 2 * E / (lam + 2 * tau11);                                                        /* eq. 4.17 */
    t->eta2   = 2 * (lam + 2 * tau11 - E * (lam + 2 * tau11 + 2 * tau21)) / ((lam + 2 * tau11) * (lam + 2 * tau22)); /* eq. 4.18 */
    t->Dpp1 = t->Dpp2 = t->L1 = t->L2 = t->kappa1 = t->kappa2 = IMMIX_INF;
    t->dp1_dx1     = p11;
    t->dlambda_dx1 = l11;
    t->heat_status = IMMIX_COEF_DIVERGES;
    t->mass_status = critical ? IMMIX_COEF_DIVERGES : IMMIX_COEF_OK;
  }
  t->visc_status = IMMIX_COEF_OK;
  t->eta         = t->eta1 + t->eta2;
  t->Dpp         = t->Dpp1 + t->Dpp2;
  t->L           = t->L1 + t->L2;
  t->kappa       = t->kappa1 + t->kappa2;
  PetscCall(ImmixTransportReduced(mix, t));
  if (critical) PetscCall(PetscSNPrintf(t->note, sizeof(t->note), "critical mass ratio mu_HCS^(%s): gamma, D and D'' diverge", PetscAbsReal(PetscLogReal(mu / h.mu_plus)) < crit_tol ? "+" : "-"));
  else if (h.ordered) PetscCall(PetscSNPrintf(t->note, sizeof(t->note), "ordered phase: D'' diverges as 1/x1^2, L and kappa as 1/x1 in the tracer limit"));
  PetscCall(ImmixTransportTracerPolesCompute(mix, &h, &t->poles)); /* sect. 11 */
  PetscCall(ImmixTransportFlagPoles(pole_tol, t));
  PetscCall(GuardNonFinite(t)); /* any other inf: a vanishing denominator not at a known factor */
  PetscFunctionReturn(0);
}

/*@
   ImmixTransportTracerDiffusion - the tracer-limit D/D0: eq. 4.4 (disordered), eq. 4.13 (ordered)

   Not collective

   Input Parameter:
.  mix - the binary mixture

   Output Parameter:
.  D_D0 - D/D0, D0 = d p/(2 mbar nu) (eq. 5.1); +inf at the critical mass ratios

.seealso: ImmixTransportTracer(), ImmixTransportD0()
@*/
PetscErrorCode ImmixTransportTracerDiffusion(const ImmixMixture *mix, PetscReal *D_D0)
{
  ImmixTransport t;

  PetscFunctionBegin;
  PetscCall(ImmixTransportTracer(mix, 0, &t));
  *D_D0 = t.D_D0;
  PetscFunctionReturn(0);
}
