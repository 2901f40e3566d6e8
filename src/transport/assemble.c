/*
   Navier-Stokes transport of the binary IMM mixture (docs/transport.md, labels T.n): the
   three first-order Chapman-Enskog moment systems are the s = 2 systems of the s-species
   assembly (src/transport/multi_assemble.c, docs/multicomponent.md M.6-M.14) in the
   binary unknowns (D, Dp, D'), (eta1, eta2), (D''_i, L_i, kappa_i); the status and the
   direct (GSL) solution path.  Units n = T = m2 = nu = 1 (p = 1).
*/
#include "transportimpl.h"
#include "../hcs/binary.h"

/*@
   ImmixTransportAssemble - the three Navier-Stokes moment systems of a binary mixture at one state point (docs/transport.md T.3-T.5)

   Not collective

   Input Parameters:
+  mix - the binary mixture, 0 < x1 < 1
-  cum - the cumulant of the heat-flux right-hand side (gaussian: seed b16-b18; exact)

   Output Parameter:
.  s - the HCS and its x1-derivatives, the collision matrices (Lmass, nu_D, tau, chi, Bmass,
       B) and the systems mass (3x3, X = (D, Dp, D')), visc (2x2, X = (eta1, eta2)), heat
       (6x6, X = (D''_i, L_i, kappa_i)) with their right-hand sides (heat: Y0); row-major,
       units n = T = m2 = nu = 1

   Notes:
   The s = 2 systems of the s-species assembly (ImmixMultiAssemble(), M.8-M.13) in the
   binary unknowns.  The mass system there is on the fluxes j1^b = -sigma_b X_b with
   sigma = (m1 m2/rho, rho, rho) (T.3), so A j = R becomes (A diag(sigma)) X = -R; the
   viscosity and heat systems are the same (heat unknowns X = -(q^A, q^B, q^C), index
   2 b + i).  With the
   exact cumulant where xi >= 0, Y0 is infinite and the heat system is not to be solved.

   Errors: PETSC_ERR_SUP for a mixture that is not binary; PETSC_ERR_USER_INPUT for x1 outside
   (0, 1) (the closed forms ImmixTransportTracer() are the x1 -> 0 limit) or a degenerate HCS
   eigenvalue (critical point).

.seealso: ImmixTransportHeatRHS(), ImmixTransportComputeDirect(), ImmixTransportSolverSolve()
@*/
PetscErrorCode ImmixTransportAssemble(const ImmixMixture *mix, ImmixCumulant cum, ImmixTransportSystems *s)
{
  PetscReal         buf[9 + 3 + 4 + 2 + 36 + 6];
  ImmixMultiSystems ms;
  PetscBool         exist;

  PetscFunctionBegin;
  PetscCall(ImmixTransportBinarySystemsExist(mix, NULL, PETSC_TRUE, &exist));
  /* ms (20 kB) is not cleared per point: ImmixMultiAssemble sets every field it leaves
     behind (hcs and der are cleared by their solvers) except chi and Bmass where no heat
     matrices exist (an ordered impurity or a degenerate lambda) */
  PetscCall(PetscMemzero(ms.chi, sizeof(ms.chi)));
  PetscCall(PetscMemzero(ms.Bmass, sizeof(ms.Bmass)));
  ms.mass   = buf; /* s = 2: nm = 3, nv = 2, nh = 6, no allocation */
  ms.massY  = buf + 9;
  ms.visc   = buf + 12;
  ms.viscY  = buf + 16;
  ms.heat   = buf + 18;
  ms.heatY0 = buf + 54;
  PetscCall(ImmixMultiAssemble(mix, cum, &ms));
  PetscCall(ImmixTransportBinarySystemsExist(mix, &ms, PETSC_TRUE, &exist));
  PetscCall(ImmixTransportSystemsFromMulti(mix, &ms, cum, s));
  PetscFunctionReturn(0);
}

/* the binary systems exist: s = 2, 0 < x1 < 1 and (ms given) a simple lambda (raise: the error of the first missing) */
PetscErrorCode ImmixTransportBinarySystemsExist(const ImmixMixture *mix, const ImmixMultiSystems *ms, PetscBool raise, PetscBool *exist)
{
  PetscFunctionBegin;
  *exist = (PetscBool)(mix->s == 2 && mix->x1 > 0 && mix->x1 < 1 && (!ms || ms->mass_defined));
  if (*exist || !raise) PetscFunctionReturn(0);
  PetscCall(ImmixMixtureCheckBinary(mix, "the binary transport systems"));
  PetscCheck(mix->x1 > 0 && mix->x1 < 1, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "the finite-concentration transport systems need 0 < x1 < 1 (got x1 = %g); use -tracer for the x1 -> 0 closed forms", (double)mix->x1);
  PetscCheck(!ms || ms->mass_defined, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "HCS eigenvalue lambda is degenerate (critical point at x1 = 0): its x1-derivative does not exist");
  PetscFunctionReturn(0);
}

/* the s = 2 systems in the binary unknowns (see ImmixTransportAssemble()) */
PetscErrorCode ImmixTransportSystemsFromMulti(const ImmixMixture *mix, const ImmixMultiSystems *ms, ImmixCumulant cum, ImmixTransportSystems *s)
{
  const PetscReal rho = mix->rho;

  PetscFunctionBegin;
  PetscCall(PetscMemzero(s, sizeof(*s)));
  s->cumulant = cum;
  ImmixHCSFromMulti(mix, &ms->hcs, &s->hcs);
  ImmixHCSDerivsFromMulti(&ms->hcs, &ms->der, &s->der);
  for (int i = 0; i < 2; i++) {
    s->T[i] = ms->hcs.T[i];
    for (int j = 0; j < 2; j++) {
      s->Lmass[i][j] = ms->Lmass[i][j];
      s->tau[i][j]   = ms->tau[i][j];
      s->chi[i][j]   = ms->chi[i][j];
      s->Bmass[i][j] = ms->Bmass[i][j];
      s->visc[i][j]  = ms->visc[2 * i + j];
    }
    s->viscY[i] = ms->viscY[i];
  }
  s->nuD  = s->Lmass[0][0] - s->Lmass[0][1]; /* j2 = -j1 (seed b4) */
  s->B[0] = s->Bmass[0][0] - s->Bmass[0][1]; /* seed b19 */
  s->B[1] = s->Bmass[1][1] - s->Bmass[1][0];
  for (int r = 0; r < 3; r++) {
    s->mass[r][0] = ms->mass[3 * r] * mix->m[0] / rho;
    s->mass[r][1] = ms->mass[3 * r + 1] * rho;
    s->mass[r][2] = ms->mass[3 * r + 2] * rho;
    s->massY[r]   = -ms->massY[r];
  }
  for (int r = 0; r < 6; r++) { /* W = inf (exact cumulant, xi >= 0): Y0 infinite, the heat system is not solved */
    for (int c = 0; c < 6; c++) s->heat[r][c] = ms->heat[6 * r + c];
    s->heatY0[r] = ms->heatY0[r];
  }
  PetscFunctionReturn(0);
}

/*@
   ImmixTransportHeatRHS - the right-hand side Y of the binary heat system from the mass-flux solution

   Not collective

   Input Parameters:
+  mix - the binary mixture
.  s - its systems (ImmixTransportAssemble())
-  Xm - the mass solution (D, Dp, D')

   Output Parameter:
.  Y - Y = Y0 - Bmass j with the fluxes j1 = -sigma X (M.13; seed b16-b18)

.seealso: ImmixTransportAssemble(), ImmixMultiHeatRHS()
@*/
PetscErrorCode ImmixTransportHeatRHS(const ImmixMixture *mix, const ImmixTransportSystems *s, const PetscReal Xm[3], PetscReal Y[6])
{
  ImmixMultiSystems ms;
  PetscReal         rho = mix->rho, j1[3], Y0[6];

  PetscFunctionBegin;
  /* ImmixMultiHeatRHS reads only Bmass[i][k] (i, k < s) and heatY0 of ms (20 kB: not cleared per point) */
  j1[0] = -(mix->m[0] / rho) * Xm[0];
  j1[1] = -rho * Xm[1];
  j1[2] = -rho * Xm[2];
  for (int i = 0; i < 2; i++)
    for (int j = 0; j < 2; j++) ms.Bmass[i][j] = s->Bmass[i][j];
  for (int r = 0; r < 6; r++) Y0[r] = s->heatY0[r];
  ms.heatY0 = Y0;
  PetscCall(ImmixMultiHeatRHS(mix, &ms, j1, Y));
  PetscFunctionReturn(0);
}

/* a finite (or zero) value: anything else in an ok system is a divergence */
static PetscBool AllFinite(PetscInt n, const PetscReal v[])
{
  for (PetscInt k = 0; k < n; k++)
    if (!PetscIsNormalReal(v[k]) && v[k] != 0) return PETSC_FALSE;
  return PETSC_TRUE;
}

/*@
   ImmixTransportSetStatus - the statuses, +inf for diverging coefficients, the note and the pole flags of one binary state point

   Not collective

   Input Parameters:
+  mix - the binary mixture
.  s - its systems
.  failed - per system (mass, visc, heat): its solve failed
-  pole_tol - the relative pole tolerance (sect. 11; 0 disables the pole flags)

   Output Parameter:
.  t - the result, with t->cond and the coefficients of ImmixTransportFinish() on input;
       statuses, HCS inputs (lambda, p1, dp1/dx1, dlambda/dx1), poles, note on output

   Notes:
   A system whose solve fails or whose 1-norm condition exceeds IMMIX_TRANSPORT_COND_MAX is
   reported as diverging (its coefficients become +inf), since the physical coefficient then
   has a vanishing denominator; non-finite results likewise.  The heat system inherits a
   diverging mass system (Y contains D, Dp, D').  With the exact cumulant and xi >= 0 the
   heat coefficients do not exist (IMMIX_COEF_NOT_EXIST).  Then the poles: the analytic
   determinant factors (T.11.1-T.11.4) within pole_tol flag their coefficients as
   IMMIX_COEF_POLE (ImmixTransportFlagPoles()), which the condition number cannot see; a
   pole within pole_tol explains an ill-conditioned system and is reported as the pole.

.seealso: ImmixTransportFlagPoles(), ImmixTransportPolesCompute(), ImmixTransportComputeDirect()
@*/
PetscErrorCode ImmixTransportSetStatus(const ImmixMixture *mix, const ImmixTransportSystems *s, const PetscBool failed[3], PetscReal pole_tol, ImmixTransport *t)
{
  PetscBool bad[3], reach[IMMIX_POLESYS_N];
  PetscReal Xm[3] = {t->D, t->Dp, t->Dprime}, Xv[2] = {t->eta1, t->eta2}, Xh[6] = {t->Dpp1, t->Dpp2, t->L1, t->L2, t->kappa1, t->kappa2};

  PetscFunctionBegin;
  for (int k = 0; k < 3; k++) bad[k] = (failed[k] || !(t->cond[k] <= IMMIX_TRANSPORT_COND_MAX)) ? PETSC_TRUE : PETSC_FALSE;
  if (!AllFinite(3, Xm)) bad[0] = PETSC_TRUE;
  if (!AllFinite(2, Xv)) bad[1] = PETSC_TRUE;
  if (!AllFinite(6, Xh)) bad[2] = PETSC_TRUE;
  /* a pole within pole_tol explains a singular / ill-conditioned system: reported as the pole */
  PetscCall(ImmixTransportPolesCompute(mix, s, &t->poles));
  ImmixTransportPolesReach(&t->poles, pole_tol, reach);
  for (int k = 0; k < 3; k++)
    if (reach[k]) bad[k] = PETSC_FALSE;
  t->hcs         = s->hcs; /* = ImmixHCSCompute(mix): the same solver on the same mixture (ImmixTransportAssemble) */
  t->ordered     = s->hcs.ordered;
  t->lambda      = s->hcs.lambda;
  t->p1          = s->hcs.p[0];
  t->dp1_dx1     = s->der.dp1_dx1;
  t->dlambda_dx1 = s->der.dlambda_dx1;
  t->mass_status = bad[0] ? IMMIX_COEF_DIVERGES : IMMIX_COEF_OK;
  t->visc_status = bad[1] ? IMMIX_COEF_DIVERGES : IMMIX_COEF_OK;
  t->heat_status = (bad[0] || bad[2]) ? IMMIX_COEF_DIVERGES : IMMIX_COEF_OK;
  if (s->cumulant == IMMIX_CUMULANT_EXACT && !s->der.fourth_exists) t->heat_status = IMMIX_COEF_NOT_EXIST;
  t->cool2_status = t->mass_status ? t->mass_status : t->heat_status; /* zeta^(2) needs D, Dp, D', D'', L, kappa (T.10.7) */
  if (t->mass_status) t->D = t->Dp = t->Dprime = IMMIX_INF;
  if (t->visc_status) t->eta1 = t->eta2 = IMMIX_INF;
  if (t->heat_status) t->Dpp1 = t->Dpp2 = t->L1 = t->L2 = t->kappa1 = t->kappa2 = IMMIX_INF;
  if (t->mass_status || t->visc_status || t->heat_status) {
    PetscReal Ym[3] = {t->D, t->Dp, t->Dprime}, Yv[2] = {t->eta1, t->eta2}, Yh[6] = {t->Dpp1, t->Dpp2, t->L1, t->L2, t->kappa1, t->kappa2};
    PetscCall(ImmixTransportFinish(NULL, Ym, Yv, Yh, t));
  }
  t->note[0] = 0;
  if (t->heat_status == IMMIX_COEF_NOT_EXIST) PetscCall(PetscStrlcat(t->note, "heat: HCS fourth moments do not exist (xi >= 0), D'' L kappa undefined with -hcs_cumulant exact; ", sizeof(t->note)));
  if (bad[0]) PetscCall(PetscStrlcat(t->note, "mass: singular system, D Dp D' diverge; ", sizeof(t->note)));
  if (bad[1]) PetscCall(PetscStrlcat(t->note, "visc: singular system, eta diverges; ", sizeof(t->note)));
  if (bad[2] && t->heat_status != IMMIX_COEF_NOT_EXIST) PetscCall(PetscStrlcat(t->note, "heat: singular system, D'' L kappa diverge; ", sizeof(t->note)));
  PetscCall(ImmixTransportFlagPoles(pole_tol, t));
  PetscFunctionReturn(0);
}

/*@
   ImmixTransportComputeDirect - the binary Navier-Stokes coefficients by the direct path (dense LU), pole tolerance IMMIX_TRANSPORT_POLE_TOL

   Not collective

   Input Parameters:
+  mix - the binary mixture, 0 < x1 < 1
-  cum - the cumulant of the heat-flux right-hand side

   Output Parameter:
.  t - the coefficients, statuses and poles (as ImmixTransportSolverSolve())

.seealso: ImmixTransportComputeDirectTol(), ImmixTransportSolverSolve()
@*/
PetscErrorCode ImmixTransportComputeDirect(const ImmixMixture *mix, ImmixCumulant cum, ImmixTransport *t)
{
  PetscFunctionBegin;
  PetscCall(ImmixTransportComputeDirectTol(mix, cum, IMMIX_TRANSPORT_POLE_TOL, t));
  PetscFunctionReturn(0);
}

/*@
   ImmixTransportComputeDirectTol - the binary Navier-Stokes coefficients by the direct path with a given pole tolerance

   Not collective

   Input Parameters:
+  mix - the binary mixture, 0 < x1 < 1
.  cum - the cumulant of the heat-flux right-hand side
-  pole_tol - the relative pole tolerance (0 disables the pole flags)

   Output Parameter:
.  t - the coefficients (units n = T = m2 = nu = 1), statuses, poles, condition numbers

   Notes:
   The same assembly as the PETSc path (ImmixTransportAssemble()), solved with
   ImmixDenseSolve(); with the exact cumulant where xi >= 0 the heat system is not solved
   (its coefficients are +inf, status IMMIX_COEF_NOT_EXIST).

   Errors: those of ImmixTransportAssemble().

.seealso: ImmixTransportComputeDirect(), ImmixTransportSetStatus()
@*/
PetscErrorCode ImmixTransportComputeDirectTol(const ImmixMixture *mix, ImmixCumulant cum, PetscReal pole_tol, ImmixTransport *t)
{
  ImmixTransportSystems s;
  PetscReal             Xm[3], Xv[2], Xh[6], Y[6];
  PetscBool             sing[3] = {PETSC_FALSE, PETSC_FALSE, PETSC_FALSE};

  PetscFunctionBegin;
  PetscCall(PetscMemzero(t, sizeof(*t)));
  PetscCall(ImmixTransportAssemble(mix, cum, &s));
  PetscCall(ImmixDenseSolve(3, &s.mass[0][0], 1, s.massY, Xm, &t->cond[0], &sing[0]));
  PetscCall(ImmixDenseSolve(2, &s.visc[0][0], 1, s.viscY, Xv, &t->cond[1], &sing[1]));
  if (cum == IMMIX_CUMULANT_EXACT && !s.der.fourth_exists) {
    for (int k = 0; k < 6; k++) Xh[k] = IMMIX_INF; /* no steady HCS fourth moments: no NS heat flux */
    t->cond[2] = 1;
  } else {
    PetscCall(ImmixTransportHeatRHS(mix, &s, Xm, Y));
    PetscCall(ImmixDenseSolve(6, &s.heat[0][0], 1, Y, Xh, &t->cond[2], &sing[2]));
  }
  PetscCall(ImmixTransportFinish(mix, Xm, Xv, Xh, t));
  PetscCall(ImmixTransportSetStatus(mix, &s, sing, pole_tol, t));
  PetscFunctionReturn(0);
}
