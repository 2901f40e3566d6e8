/*
   Navier-Stokes transport of a mixture of s species: assembly of the three first-order
   Chapman-Enskog moment systems from the collisional moment engine
   (docs/multicomponent.md, labels M.6-M.14; the binary version is assemble.c / T.2-T.9).
   Units n = T = m_s = nu = 1 (p = 1).

   Independent gradients: grad x_j (j = 1..s-1, derivative along e_j - e_s), grad p,
   grad T.  Unknowns are flux moments per gradient block b = A_1..A_{s-1}, B (grad p),
   C (grad T):
     mass: j_i^b for i = 1..s-1 (j_s = -sum_i j_i),   index b (s-1) + i,   nm = (s+1)(s-1)
     visc: eta_i, i = 1..s,                                                nv = s
     heat: X_i^b = -q_i^b for i = 1..s,              index b s + i,       nh = s (s+1)
*/
#include <immix/multi.h>
#include <immix/moments.h>

#define NS IMMIX_MAXS

PetscErrorCode ImmixMultiSystemsCreate(PetscInt smax, ImmixMultiSystems *sys)
{
  PetscInt nm = (smax + 1) * (smax - 1), nv = smax, nh = smax * (smax + 1);

  PetscFunctionBegin;
  PetscCall(PetscMemzero(sys, sizeof(*sys)));
  PetscCall(PetscCalloc3(nm * nm + 1, &sys->mass, nm + 1, &sys->massY, nv * nv, &sys->visc));
  PetscCall(PetscCalloc3(nv, &sys->viscY, nh * nh, &sys->heat, nh, &sys->heatY0));
  sys->s = smax; /* capacity until the first assembly */
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixMultiSystemsDestroy(ImmixMultiSystems *sys)
{
  PetscFunctionBegin;
  PetscCall(PetscFree3(sys->mass, sys->massY, sys->visc));
  PetscCall(PetscFree3(sys->viscY, sys->heat, sys->heatY0));
  PetscFunctionReturn(0);
}

/*
   M.6: linear collision matrices of one sector (ell, n): M[i][k][r] multiplies the flux
   moment F_{k,r} = c_r m_k n_k <Y V^(2r)>^(1)_k in the row of species i, with
   (P, Q)^{ik} = ImmixCollisionMomentLinear(d, a_ik, ell, n, iso_i, iso_k), ratio[r] = c_n/c_r:
     M[i][i][r] -= ratio[r] x_k w_ik P^{ik}[r],   M[i][k][r] -= ratio[r] x_i w_ik (m_i/m_k) Q^{ik}[r]
   (pair rates omega_ik = x_k w_ik, MR.1; w_ik = 1 for the plain IMM).
*/
static PetscErrorCode SectorMatrix(const ImmixMixture *mix, const ImmixMultiRates *rates, const PetscReal T[], PetscInt ell, PetscInt n, const PetscReal ratio[], PetscReal M[NS][NS][2])
{
  const PetscInt s = mix->s;
  PetscReal      iso[NS][2], P[2], Q[2];

  PetscFunctionBegin;
  for (PetscInt i = 0; i < s; i++) {
    iso[i][0] = 1;
    iso[i][1] = n > 0 ? (PetscReal)mix->d * T[i] / mix->m[i] : 0; /* <V^2>_i per particle */
  }
  for (PetscInt i = 0; i < s; i++)
    for (PetscInt k = 0; k < s; k++) M[i][k][0] = M[i][k][1] = 0;
  for (PetscInt i = 0; i < s; i++)
    for (PetscInt k = 0; k < s; k++) {
      PetscCall(ImmixCollisionMomentLinear(mix->ctx, mix->d, ImmixMomentumFactor(mix, i, k), ell, n, iso[i], iso[k], P, Q));
      for (PetscInt r = 0; r <= n; r++) {
        PetscReal w = rates ? rates->w[i][k] : 1; /* omega_ik = x_k w_ik (MR.1); w = 1 multiplies exactly */
        M[i][i][r] -= ratio[r] * mix->x[k] * w * P[r];
        M[i][k][r] -= ratio[r] * mix->x[i] * w * (mix->m[i] / mix->m[k]) * Q[r];
      }
    }
  PetscFunctionReturn(0);
}

/* R^B_i = -p_i^* + rho_i/rho = -x_i (T_i - m_i/rho) (M.8).  T_i - m_i/rho is O(1 - x_i) as
   x_i -> 1, so there the sum rule sum_k (p_k^* - rho_k/rho) = 0 gives it without
   cancellation from the other species: R^B_i = sum_{k != i} x_k (T_k - m_k/rho). */
static PetscReal PressureSource(const ImmixMixture *mix, const ImmixMultiHCS *h, PetscInt i)
{
  PetscReal r = 0;
  PetscBool finite = PETSC_TRUE;

  for (PetscInt k = 0; k < mix->s; k++) finite = (PetscBool)(finite && !PetscIsInfReal(h->T[k]));
  if (!finite) return -h->p[i] + mix->x[i] * mix->m[i] / mix->rho;
  if (mix->x[i] <= 0.5) return -mix->x[i] * (h->T[i] - mix->m[i] / mix->rho);
  for (PetscInt k = 0; k < mix->s; k++)
    if (k != i) r += mix->x[k] * (h->T[k] - mix->m[k] / mix->rho);
  return r;
}

/* M.8: mass-flux system on (j^{A_1}, ..., j^{A_{s-1}}, j^B, j^C), rows i < s-1 */
static void AssembleMass(const ImmixMixture *mix, ImmixMultiSystems *sys)
{
  const PetscInt s = mix->s, r = s - 1, nm = sys->nm;
  const PetscReal lam = sys->hcs.lambda, shift[2] = {1.5 * lam, 0};
  PetscReal      *A = sys->mass, Lred[NS][NS];

  for (PetscInt k = 0; k < nm * nm; k++) A[k] = 0;
  for (PetscInt i = 0; i < r; i++)
    for (PetscInt k = 0; k < r; k++) Lred[i][k] = sys->Lmass[i][k] - sys->Lmass[i][s - 1]; /* j_s = -sum_k j_k */
  for (PetscInt b = 0; b < r; b++) /* grad x_j blocks: shift lambda/2, lambda'_j (j^B + j^C) */
    for (PetscInt i = 0; i < r; i++) {
      PetscInt row = b * r + i;
      for (PetscInt k = 0; k < r; k++) A[row * nm + b * r + k] = Lred[i][k] + (i == k ? 0.5 * lam : 0);
      A[row * nm + r * r + i]       = sys->der.dlambda[b];
      A[row * nm + (r + 1) * r + i] = sys->der.dlambda[b];
      sys->massY[row]               = -sys->der.dp[b][i]; /* R^{A_j}_i = -p d p_i^* / d x_j */
    }
  for (PetscInt c = 0; c < 2; c++) /* grad p (c = 0) and grad T (c = 1) blocks */
    for (PetscInt i = 0; i < r; i++) {
      PetscInt row = (r + c) * r + i;
      for (PetscInt k = 0; k < r; k++) A[row * nm + (r + c) * r + k] = Lred[i][k] + (i == k ? shift[c] : 0);
      if (c == 0) A[row * nm + (r + 1) * r + i] = lam;      /* p row: lambda (T/p) j^C */
      else A[row * nm + r * r + i] = -0.5 * lam;            /* T row: -(lambda/2)(p/T) j^B */
    }
  for (PetscInt i = 0; i < r; i++) {
    sys->massY[r * r + i]       = PressureSource(mix, &sys->hcs, i);
    sys->massY[(r + 1) * r + i] = 0; /* R^C_i = 0 */
  }
}

/* M.12: heat system Sigma X = Y on X = -(q^{A_1}, ..., q^{A_{s-1}}, q^B, q^C), Sigma = -N */
static void AssembleHeat(const ImmixMixture *mix, ImmixMultiSystems *sys)
{
  const PetscInt  s = mix->s, r = s - 1, nh = sys->nh;
  const PetscReal lam = sys->hcs.lambda, d = (PetscReal)mix->d;
  PetscReal      *S = sys->heat;

  for (PetscInt k = 0; k < nh * nh; k++) S[k] = 0;
  for (PetscInt b = 0; b <= r + 1; b++) {
    PetscReal shift = b < r ? 1.5 * lam : (b == r ? 2.5 * lam : lam);
    for (PetscInt i = 0; i < s; i++) {
      PetscInt row = b * s + i;
      for (PetscInt k = 0; k < s; k++) S[row * nh + b * s + k] = -(sys->chi[i][k] + (i == k ? shift : 0));
      if (b < r) {
        S[row * nh + r * s + i]       = -sys->der.dlambda[b];
        S[row * nh + (r + 1) * s + i] = -sys->der.dlambda[b];
        sys->heatY0[row]              = -sys->der.dW[b][i]; /* R^{A_j}_i = -d W_i/d x_j */
      } else if (b == r) {
        S[row * nh + (r + 1) * s + i] = -lam;
        sys->heatY0[row]              = -sys->der.W[i] + 0.5 * (d + 2) * sys->hcs.p[i] / mix->rho;
      } else {
        S[row * nh + r * s + i] = 0.5 * lam;
        sys->heatY0[row]        = -sys->der.W[i];
      }
    }
  }
}

PetscErrorCode ImmixMultiAssemble(const ImmixMixture *mix, ImmixCumulant cum, ImmixMultiSystems *sys)
{
  PetscFunctionBegin;
  PetscCall(ImmixMultiAssembleRates(mix, NULL, NULL, cum, sys));
  PetscFunctionReturn(0);
}

/* MR.6: with pair rates the systems keep their form; the rates enter the collision
   matrices (SectorMatrix) and the HCS x-derivatives (dp, dlambda, dW include dw/dx) */
PetscErrorCode ImmixMultiAssembleRates(const ImmixMixture *mix, const ImmixMultiRates *rates, const ImmixMultiHCS *hcs, ImmixCumulant cum, ImmixMultiSystems *sys)
{
  const PetscInt  s = mix->s;
  const PetscReal one[1] = {1}, half[2] = {0.5, 1};
  PetscReal       M[NS][NS][2];
  PetscBool       ordered = PETSC_FALSE, heat_matrices;

  PetscFunctionBegin;
  sys->s        = s;
  sys->nm       = (s + 1) * (s - 1);
  sys->nv       = s;
  sys->nh       = s * (s + 1);
  sys->cumulant = cum;
  PetscCheck(!rates == !hcs, PETSC_COMM_SELF, PETSC_ERR_ARG_WRONG, "pair rates and their HCS are given together");
  if (rates) sys->hcs = *hcs;
  else PetscCall(ImmixMultiHCSCompute(mix, &sys->hcs));
  /* a degenerate lambda (an impurity exactly at its critical point) has no x-derivatives:
     the diffusion and heat coefficients diverge there */
  sys->mass_defined = (PetscBool)!sys->hcs.degenerate;
  if (sys->mass_defined) PetscCall(ImmixMultiHCSDerivativesRates(mix, rates, &sys->hcs, cum, &sys->der));
  else PetscCall(PetscMemzero(&sys->der, sizeof(sys->der)));
  for (PetscInt i = 0; i < s; i++) ordered = (PetscBool)(ordered || PetscIsInfReal(sys->hcs.T[i]));
  heat_matrices     = (PetscBool)(sys->mass_defined && !ordered); /* chi, Bmass: also for the poles when W does not exist */
  sys->heat_defined = (PetscBool)(heat_matrices && sys->der.fourth_exists);

  /* mass flux, ell = 1, n = 0 (M.8) */
  PetscCall(SectorMatrix(mix, rates, sys->hcs.T, 1, 0, one, M));
  for (PetscInt i = 0; i < s; i++)
    for (PetscInt k = 0; k < s; k++) sys->Lmass[i][k] = M[i][k][0];
  if (s > 1 && sys->mass_defined) AssembleMass(mix, sys);

  /* shear viscosity, ell = 2, n = 0 (M.10): sum_k (tau_ik + lambda/2 delta_ik) eta_k = p_i^* */
  PetscCall(SectorMatrix(mix, rates, sys->hcs.T, 2, 0, one, M));
  for (PetscInt i = 0; i < s; i++) {
    for (PetscInt k = 0; k < s; k++) {
      sys->tau[i][k]        = M[i][k][0];
      sys->visc[i * s + k] = M[i][k][0] + (i == k ? 0.5 * sys->hcs.lambda : 0);
    }
    sys->viscY[i] = sys->hcs.p[i];
  }

  /* heat flux, ell = 1, n = 1 (M.12) */
  if (heat_matrices) {
    PetscCall(SectorMatrix(mix, rates, sys->hcs.T, 1, 1, half, M));
    for (PetscInt i = 0; i < s; i++)
      for (PetscInt k = 0; k < s; k++) {
        sys->Bmass[i][k] = M[i][k][0];
        sys->chi[i][k]   = M[i][k][1];
      }
    AssembleHeat(mix, sys);
  }
  PetscFunctionReturn(0);
}

/* M.13: Y = Y0 - Bmass j, with j_s = -sum_{k<s} j_k: Y^b_i = Y0^b_i - sum_k (Bmass_ik - Bmass_is) j^b_k */
PetscErrorCode ImmixMultiHeatRHS(const ImmixMixture *mix, const ImmixMultiSystems *sys, const PetscReal Xm[], PetscReal Y[])
{
  const PetscInt s = mix->s, r = s - 1;

  PetscFunctionBegin;
  for (PetscInt b = 0; b <= r + 1; b++)
    for (PetscInt i = 0; i < s; i++) {
      PetscReal y = sys->heatY0[b * s + i];
      for (PetscInt k = 0; k < r; k++) y -= (sys->Bmass[i][k] - sys->Bmass[i][s - 1]) * Xm[b * r + k];
      Y[b * s + i] = y;
    }
  PetscFunctionReturn(0);
}

/* M.7, M.11, M.14: coefficients from the flux moments */
PetscErrorCode ImmixMultiFinish(const ImmixMixture *mix, const ImmixMultiSystems *sys, const PetscReal Xm[], const PetscReal Xv[], const PetscReal Xh[], ImmixMultiCoefficients *c)
{
  const PetscInt  s = mix->s, r = s - 1;
  const PetscReal rho = mix->rho;

  PetscFunctionBegin;
  c->s      = s;
  c->lambda = sys->hcs.lambda;
  for (PetscInt b = 0; b <= r + 1 && s > 1; b++) {
    PetscReal js = 0;
    for (PetscInt i = 0; i <= r; i++) {
      PetscReal ji;
      if (i < r) {
        ji = Xm[b * r + i];
        js -= ji;
      } else ji = js;
      if (b < r) c->D[i][b] = -rho * ji / (mix->m[i] * mix->m[b]); /* j_i = -(m_i m_j n/rho) D_ij grad x_j */
      else if (b == r) c->Dp[i] = -ji / rho;                        /* -(rho/p) Dp_i grad p */
      else c->DT[i] = -ji / rho;                                    /* -(rho/T) DT_i grad T */
    }
  }
  if (s == 1) c->Dp[0] = c->DT[0] = 0;
  c->eta = 0;
  for (PetscInt i = 0; i < s; i++) {
    c->eta_i[i] = Xv[i];
    c->eta += Xv[i];
  }
  c->L = c->kappa = 0;
  for (PetscInt j = 0; j < r; j++) c->Dpp[j] = 0;
  for (PetscInt i = 0; i < s; i++) {
    for (PetscInt j = 0; j < r; j++) {
      c->Dpp_i[i][j] = Xh[j * s + i];
      c->Dpp[j] += Xh[j * s + i];
    }
    c->L_i[i]     = Xh[r * s + i];
    c->kappa_i[i] = Xh[(r + 1) * s + i];
    c->L += c->L_i[i];
    c->kappa += c->kappa_i[i];
  }
  PetscFunctionReturn(0);
}
