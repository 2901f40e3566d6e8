/*
   Poles of the Navier-Stokes coefficients (docs/transport.md sect. 11).  A condition
   number cannot tell a pole from a well-posed point: near nu_D + lambda = 0 the 3x3 mass
   matrix has condition ~1/|nu_D + lambda| only relative to its O(1) entries, which is
   1e8 at D = -2.6e8 -- far below any cutoff that does not also reject good points.  The
   determinants are known in closed form instead.  Each system is block triangular
   (T.1.3: the x1 row couples to the p, T rows only through lambda'; the p, T rows form a
   2x2 block in the shifts) and its diagonal blocks are polynomials in one collision
   matrix (the scalar nu_D, the 2x2 tau or chi), so with c the eigenvalues of that matrix

     T.3   det = (m1/rho)(nu_D + lambda/2) rho^2 [(nu_D + 3lambda/2) nu_D + lambda^2/2]
               = m1 rho (nu_D + lambda/2)^2 (nu_D + lambda)                      (T.11.1)
     T.4   det(tau + lambda/2 I) = (tau_min + lambda/2)(tau_max + lambda/2)       (T.11.2)
     T.5   det N = det(chi + 3lambda/2) det[(chi + 5lambda/2)(chi + lambda) + lambda^2/2]
               = det(chi + 3lambda/2)^2 det(chi + 2lambda)                      (T.11.3)
     T.10.8 det = (d/2)^3 (lambda - K) [(2lambda - K)(lambda/2 - K) + lambda^2/2]
               = (d/2)^3 (lambda - K)^2 (3lambda/2 - K)                        (T.11.4)

   (the p, T block [[a + (k/2+1) l, l], [-l/2, a + (k/2 - 1/2) l]] has determinant
   (a + k l/2)(a + (k+1) l/2) for every shift a that commutes with it).  The relative
   distance of a factor a + b is |a + b|/(|a| + |b|): the fraction of its two terms that
   survives the cancellation, of order |mu - mu_pole|/mu near a simple root.
*/
#include <immix/transport.h>
#include <immix/hcs.h>

static const char *const factor_names[IMMIX_POLE_NFACTORS] = {"nu_D+lambda/2", "nu_D+lambda", "tau_min+lambda/2", "tau_max+lambda/2", "chi_min+3lambda/2", "chi_max+3lambda/2", "chi_min+2lambda", "chi_max+2lambda", "lambda-K", "3lambda/2-K"};
static const ImmixPoleSystem factor_sys[IMMIX_POLE_NFACTORS] = {IMMIX_POLESYS_MASS, IMMIX_POLESYS_MASS, IMMIX_POLESYS_VISC, IMMIX_POLESYS_VISC, IMMIX_POLESYS_HEAT, IMMIX_POLESYS_HEAT, IMMIX_POLESYS_HEAT, IMMIX_POLESYS_HEAT, IMMIX_POLESYS_COOLING2, IMMIX_POLESYS_COOLING2};
static const char *const sys_names[IMMIX_POLESYS_N] = {"mass", "visc", "heat", "cooling2"};

/*@C
   ImmixTransportPoleName - the name of a determinant factor, e.g. "nu_D+lambda"

   Not collective

   Input Parameter:
.  f - the factor (ImmixPoleFactor)

   Notes:
   Returns "none" for a value outside the factors (IMMIX_POLE_NFACTORS: no nearest pole).

.seealso: ImmixTransportPoleSystem(), ImmixTransportFlagPoles()
@*/
const char *ImmixTransportPoleName(ImmixPoleFactor f)
{
  return (f >= 0 && f < IMMIX_POLE_NFACTORS) ? factor_names[f] : "none";
}

/*@
   ImmixTransportPoleSystem - the system whose determinant has a given factor

   Not collective

   Input Parameter:
.  f - the factor, 0 <= f < IMMIX_POLE_NFACTORS (not checked)

   Notes:
   IMMIX_POLESYS_MASS (T.11.1), _VISC (T.11.2), _HEAT (T.11.3) or _COOLING2 (T.11.4).

.seealso: ImmixTransportPoleSystemName(), ImmixTransportPoleName()
@*/
ImmixPoleSystem ImmixTransportPoleSystem(ImmixPoleFactor f)
{
  return factor_sys[f];
}

/*@C
   ImmixTransportPoleSystemName - the name of a pole system: "mass", "visc", "heat", "cooling2" ("none" out of range)

   Not collective

   Input Parameter:
.  s - the system

.seealso: ImmixTransportPoleSystem()
@*/
const char *ImmixTransportPoleSystemName(ImmixPoleSystem s)
{
  return (s >= 0 && s < IMMIX_POLESYS_N) ? sys_names[s] : "none";
}

/*@
   ImmixTransportEig2 - the eigenvalues of a real 2x2 matrix in the order c_min, c_max (the collision matrices tau and chi)

   Not collective

   Input Parameter:
.  A - the matrix

   Output Parameters:
+  c - c[0] <= c[1] when real; a complex pair as real part c[0], |imaginary part| c[1]
-  complex_pair - PETSC_TRUE for a complex pair

   Notes:
   By ImmixEig2() (without cancellation).

.seealso: ImmixEig2(), ImmixTransportPolesCompute()
@*/
void ImmixTransportEig2(const PetscReal A[2][2], PetscReal c[2], PetscBool *complex_pair)
{
  PetscReal re[2], im;

  (void)ImmixEig2(A, re, &im); /* cannot fail */
  *complex_pair = im != 0 ? PETSC_TRUE : PETSC_FALSE;
  c[0]          = *complex_pair ? re[0] : re[1];
  c[1]          = *complex_pair ? im : re[0];
}

/* factor a + b: signed value and relative distance |a + b|/(|a| + |b|) */
static void SetScalar(ImmixTransportPoles *P, ImmixPoleFactor f, PetscReal a, PetscReal b)
{
  PetscReal scale = PetscAbsReal(a) + PetscAbsReal(b);

  P->value[f] = a + b;
  P->dist[f]  = scale > 0 ? PetscAbsReal(a + b) / scale : 0;
}

/* factors c_min + shift, c_max + shift of a 2x2 matrix C (complex pair: moduli, value = real part) */
static void SetShifted(ImmixTransportPoles *P, ImmixPoleFactor fmin, ImmixPoleFactor fmax, const PetscReal C[2][2], PetscReal shift)
{
  PetscReal c[2];
  PetscBool cplx;

  ImmixTransportEig2(C, c, &cplx);
  if (!cplx) {
    SetScalar(P, fmin, c[0], shift);
    SetScalar(P, fmax, c[1], shift);
  } else {
    PetscReal num = PetscSqrtReal(PetscSqr(c[0] + shift) + PetscSqr(c[1])), scale = PetscSqrtReal(PetscSqr(c[0]) + PetscSqr(c[1])) + PetscAbsReal(shift);
    P->value[fmin] = P->value[fmax] = c[0] + shift;
    P->dist[fmin] = P->dist[fmax] = scale > 0 ? num / scale : 0;
  }
}

static void SetAbsent(ImmixTransportPoles *P)
{
  for (int f = 0; f < IMMIX_POLE_NFACTORS; f++) {
    P->value[f] = IMMIX_INF;
    P->dist[f]  = IMMIX_INF;
  }
}

/*@
   ImmixTransportPolesCompute - every analytic determinant factor of the finite-x1 binary systems (T.11.1-T.11.4)

   Not collective

   Input Parameters:
+  mix - the binary mixture
-  s - its systems (ImmixTransportAssemble(); Q kept by the HCS derivatives gives K)

   Output Parameter:
.  P - per factor its signed value (the real part for a complex pair) and relative distance
       |a + b|/(|a| + |b|) (for a complex pair the moduli)

   Notes:
   A condition number cannot tell a pole from a well-posed point (near nu_D + lambda = 0 the
   mass matrix has condition ~1/|nu_D + lambda| only relative to its O(1) entries).  Each
   system is block triangular with blocks that are polynomials in one collision matrix, so
   its determinant factorises: det T.3 = m1 rho (nu_D + lambda/2)^2 (nu_D + lambda), det T.4 =
   (tau_min + lambda/2)(tau_max + lambda/2), det T.5 = det(chi + 3 lambda/2)^2
   det(chi + 2 lambda), det T.10.8 = (d/2)^3 (lambda - K)^2 (3 lambda/2 - K)
   (docs/transport.md sect. 11).

.seealso: ImmixTransportFlagPoles(), ImmixTransportTracerPolesCompute(), ImmixTransportSetStatus()
@*/
PetscErrorCode ImmixTransportPolesCompute(const ImmixMixture *mix, const ImmixTransportSystems *s, ImmixTransportPoles *P)
{
  PetscReal lam = s->hcs.lambda, sQ, K;

  PetscFunctionBegin;
  SetAbsent(P);
  SetScalar(P, IMMIX_POLE_MASS_HALF, s->nuD, 0.5 * lam);                          /* (T.11.1) */
  SetScalar(P, IMMIX_POLE_MASS_FULL, s->nuD, lam);
  SetShifted(P, IMMIX_POLE_VISC_MIN, IMMIX_POLE_VISC_MAX, s->tau, 0.5 * lam);      /* (T.11.2) */
  SetShifted(P, IMMIX_POLE_HEAT32_MIN, IMMIX_POLE_HEAT32_MAX, s->chi, 1.5 * lam);  /* (T.11.3) */
  SetShifted(P, IMMIX_POLE_HEAT2_MIN, IMMIX_POLE_HEAT2_MAX, s->chi, 2 * lam);
  ImmixTransportScalarOperator(mix, s->der.Q, s->hcs.p, &sQ, &K); /* Q kept by ImmixTransportHCSDerivs */
  SetScalar(P, IMMIX_POLE_COOL1, lam, -K);                                         /* (T.11.4) */
  SetScalar(P, IMMIX_POLE_COOL32, 1.5 * lam, -K);
  PetscFunctionReturn(0);
}

/*@
   ImmixTransportTracerPolesCompute - the determinant factors of the tracer closed forms

   Not collective

   Input Parameters:
+  mix - the binary mixture
-  h - its tracer HCS (ImmixHCSTracer())

   Output Parameter:
.  P - the factors present (absent ones: value and distance +inf)

   Notes:
   Disordered phase: D eq. 4.4 ~ 1/(nu_D + lambda/2); L2, kappa2 eqs. 4.21-4.22 ~
   1/[(chi22 + 3 lambda/2)(chi22 + 2 lambda)]; D''_1 eq. 4.24 ~ 1/(chi11 + 3 lambda/2), D''_2
   eq. 4.25 ~ 1/(chi22 + 3 lambda/2).  Ordered phase: D eq. 4.13 ~ 1/(nu_D + lambda/2); Dp, D'
   eqs. 4.14-4.15 ~ 1/[(nu_D + lambda/2)(nu_D + lambda)]; eta_i eqs. 4.17-4.18 ~
   1/[(lambda + 2 tau11)(lambda + 2 tau22)] (tau22 of eq. 4.20 corrected).  At x1 -> 0 the
   eigenvalues of tau and chi are their diagonal entries.  The critical points are flagged
   by ImmixTransportTracerTol().

.seealso: ImmixTransportPolesCompute(), ImmixTransportTracerTol()
@*/
PetscErrorCode ImmixTransportTracerPolesCompute(const ImmixMixture *mix, const ImmixHCS *h, ImmixTransportPoles *P)
{
  PetscReal d = (PetscReal)mix->d, a22 = mix->alpha[1][1], b12 = mix->beta[0][1];
  PetscReal nuD = (1 + b12) / (2 * d), lam = h->ordered ? h->lambda0[0] : h->lambda0[1];

  PetscFunctionBegin;
  SetAbsent(P);
  SetScalar(P, IMMIX_POLE_MASS_HALF, nuD, 0.5 * lam);
  if (h->ordered) {
    PetscReal tau[2][2] = {{(1 + b12) * (2 * d + 3 - b12) / (2 * d * (d + 2)), 0}, {0, (1 + a22) * (d + 1 - a22) / (d * (d + 2))}}; /* eqs. 4.19, 4.20 corrected */
    SetScalar(P, IMMIX_POLE_MASS_FULL, nuD, lam);
    SetShifted(P, IMMIX_POLE_VISC_MIN, IMMIX_POLE_VISC_MAX, tau, 0.5 * lam);
  } else {
    PetscReal chi11 = -PetscSqr(1 + b12) / (8 * d * (d + 2)) * (2 * d + 16 - 3 * (1 + b12) - 12 * (d + 2) / (1 + b12)); /* eq. 4.25.0 */
    PetscReal chi22 = -(1 + a22) / (4 * d * (d + 2)) * ((d + 8) * a22 - 5 * d - 4);                                     /* eq. 4.23 */
    PetscReal chi[2][2] = {{chi11, 0}, {0, chi22}};
    SetShifted(P, IMMIX_POLE_HEAT32_MIN, IMMIX_POLE_HEAT32_MAX, chi, 1.5 * lam);
    /* chi22 + 2 lambda only (L1 = kappa1 = 0): into the slot of chi22's rank */
    SetScalar(P, chi22 <= chi11 ? IMMIX_POLE_HEAT2_MIN : IMMIX_POLE_HEAT2_MAX, chi22, 2 * lam);
  }
  PetscFunctionReturn(0);
}

/* which outputs a vanishing factor makes diverge (sect. 11; block structure of T.3, T.5, T.10.8) */
typedef struct {
  PetscBool D, DpDprime, eta, Dpp, Lkappa, cool2;
} PoleReach;

static PoleReach Reach(ImmixPoleFactor f)
{
  PoleReach r = {PETSC_FALSE, PETSC_FALSE, PETSC_FALSE, PETSC_FALSE, PETSC_FALSE, PETSC_FALSE};

  switch (ImmixTransportPoleSystem(f)) {
  case IMMIX_POLESYS_MASS: /* nu_D + lambda/2 only in D's own row; D enters Y_1,2 (D'') */
    r.D = r.Dpp = r.cool2 = PETSC_TRUE;
    if (f == IMMIX_POLE_MASS_FULL) r.DpDprime = r.Lkappa = PETSC_TRUE;
    break;
  case IMMIX_POLESYS_VISC:
    r.eta = PETSC_TRUE;
    break;
  case IMMIX_POLESYS_HEAT: /* both factors reach the p, T block and, through lambda', D'' */
    r.Dpp = r.Lkappa = r.cool2 = PETSC_TRUE;
    break;
  default:
    r.cool2 = PETSC_TRUE;
  }
  return r;
}

/*@
   ImmixTransportPolesReach - which systems have a coefficient reached by a factor within a tolerance

   Not collective

   Input Parameters:
+  P - the factors
-  tol - the relative pole tolerance

   Output Parameter:
.  reach - reach[IMMIX_POLESYS_MASS, _VISC, _HEAT, _COOLING2]: some factor with distance < tol
           makes a coefficient of that system diverge (block structure of T.3, T.5, T.10.8:
           nu_D + lambda/2 reaches D, D'' and zeta^(2); nu_D + lambda also Dp, D', L, kappa)

.seealso: ImmixTransportFlagPoles(), ImmixTransportSetStatus()
@*/
void ImmixTransportPolesReach(const ImmixTransportPoles *P, PetscReal tol, PetscBool reach[IMMIX_POLESYS_N])
{
  for (int k = 0; k < IMMIX_POLESYS_N; k++) reach[k] = PETSC_FALSE;
  for (int f = 0; f < IMMIX_POLE_NFACTORS; f++) {
    PoleReach r;
    if (!(P->dist[f] < tol)) continue;
    r = Reach((ImmixPoleFactor)f);
    reach[IMMIX_POLESYS_MASS] |= (PetscBool)(r.D || r.DpDprime);
    reach[IMMIX_POLESYS_VISC] |= r.eta;
    reach[IMMIX_POLESYS_HEAT] |= (PetscBool)(r.Dpp || r.Lkappa);
    reach[IMMIX_POLESYS_COOLING2] |= r.cool2;
  }
}

static void Raise(ImmixCoefStatus *st)
{
  if (*st == IMMIX_COEF_OK) *st = IMMIX_COEF_POLE;
}

/* the names of the coefficients a factor makes infinite, for the note */
static const char *ReachText(ImmixPoleFactor f)
{
  switch (ImmixTransportPoleSystem(f)) {
  case IMMIX_POLESYS_MASS:
    return f == IMMIX_POLE_MASS_FULL ? "D Dp D' D'' L kappa zeta2 inf" : "D D'' zeta2 inf";
  case IMMIX_POLESYS_VISC:
    return "eta inf";
  case IMMIX_POLESYS_HEAT:
    return "D'' L kappa zeta2 inf";
  default:
    return "zeta2 (not printed) inf";
  }
}

/*@
   ImmixTransportFlagPoles - flags the factors of t->poles within the pole tolerance

   Not collective

   Input Parameters:
+  pole_tol - the relative pole tolerance (0 flags nothing)
-  t - a result with its poles

   Output Parameter:
.  t - statuses, coefficients, note, pole_dist and pole_nearest

   Notes:
   Every factor with relative distance < pole_tol sets the status of the systems it reaches
   to IMMIX_COEF_POLE (an existing DIVERGES or NOT_EXIST is kept), makes the coefficients
   whose denominators contain it +inf (totals and reduced forms follow), and prepends
   "pole:<system> <factor>=0 (dist ...): ... inf; " to the note.  pole_dist and pole_nearest
   are over all factors, flagged or not.

.seealso: ImmixTransportPolesCompute(), ImmixTransportPolesReach(), ImmixTransportPoleName()
@*/
PetscErrorCode ImmixTransportFlagPoles(PetscReal pole_tol, ImmixTransport *t)
{
  char      note[sizeof(t->note)] = "";
  PoleReach any                   = {PETSC_FALSE, PETSC_FALSE, PETSC_FALSE, PETSC_FALSE, PETSC_FALSE, PETSC_FALSE};

  PetscFunctionBegin;
  t->pole_dist    = IMMIX_INF;
  t->pole_nearest = IMMIX_POLE_NFACTORS;
  for (int f = 0; f < IMMIX_POLE_NFACTORS; f++) {
    PoleReach r;
    char      item[128];
    if (t->poles.dist[f] < t->pole_dist) {
      t->pole_dist    = t->poles.dist[f];
      t->pole_nearest = (ImmixPoleFactor)f;
    }
    if (!(t->poles.dist[f] < pole_tol)) continue;
    r = Reach((ImmixPoleFactor)f);
    any.D |= r.D;
    any.DpDprime |= r.DpDprime;
    any.eta |= r.eta;
    any.Dpp |= r.Dpp;
    any.Lkappa |= r.Lkappa;
    any.cool2 |= r.cool2;
    PetscCall(PetscSNPrintf(item, sizeof(item), "pole:%s %s=0 (dist %.1e < %.1e): %s; ", ImmixTransportPoleSystemName(ImmixTransportPoleSystem((ImmixPoleFactor)f)), ImmixTransportPoleName((ImmixPoleFactor)f), (double)t->poles.dist[f], (double)pole_tol, ReachText((ImmixPoleFactor)f)));
    PetscCall(PetscStrlcat(note, item, sizeof(note)));
  }
  if (any.D || any.DpDprime) Raise(&t->mass_status);
  if (any.eta) Raise(&t->visc_status);
  if (any.Dpp || any.Lkappa) Raise(&t->heat_status);
  if (any.cool2) Raise(&t->cool2_status);
  if (any.D) t->D = IMMIX_INF;
  if (any.DpDprime) t->Dp = t->Dprime = IMMIX_INF;
  if (any.eta) t->eta1 = t->eta2 = IMMIX_INF;
  if (any.Dpp) t->Dpp1 = t->Dpp2 = IMMIX_INF;
  if (any.Lkappa) t->L1 = t->L2 = t->kappa1 = t->kappa2 = IMMIX_INF;
  if (note[0]) {
    PetscReal Xm[3] = {t->D, t->Dp, t->Dprime}, Xv[2] = {t->eta1, t->eta2}, Xh[6] = {t->Dpp1, t->Dpp2, t->L1, t->L2, t->kappa1, t->kappa2};
    PetscCall(ImmixTransportFinish(NULL, Xm, Xv, Xh, t)); /* totals and reduced forms follow */
    PetscCall(PetscStrlcat(note, t->note, sizeof(note)));
    PetscCall(PetscStrncpy(t->note, note, sizeof(t->note)));
  }
  PetscFunctionReturn(0);
}
