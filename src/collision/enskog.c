/*
   Enskog Navier-Stokes coefficients of a dense mixture of inelastic hard spheres in the first
   Sonine approximation (GHD: Garzo, Hrenya & Dufty, PRE 76, 031303/031304, 2007), d = 3.
   Labels EN.n: docs/enskog.md.  The kinetic collision frequencies are immix's own hard-sphere
   brackets with chi_ij-scaled pair rates (hs_integrals.c; the sector matrices of HS.10), so
   that phi = 0 is the dilute first-Sonine code exactly; the density adds
     - the dense pressure in the (grad p/rho) source terms,
     - the collisional-transfer source terms K_i[...] of GHD projected on the M = 1 trial
       polynomials (EN.3, EN.5, EN.7),
     - the collisional-transfer parts of the fluxes (EN.4, EN.6, EN.8) and of the cooling rate (EN.10).
*/
#include <immix/enskog.h>
#include <immix/hard_spheres.h>
#include <immix/dense.h>
#include "collisionimpl.h"

#define NS IMMIX_MAXS

/* EN.2: p/(nT) = sum_i x_i T_i + nsd (2 pi/3) sum_ij mu_ji (1 + alpha_ij) sigma_ij^3 chi_ij x_i x_j T_i */
static void Pressure(const ImmixMixture *mix, const PetscReal T[], PetscReal *pk, PetscReal *pc)
{
  *pk = *pc = 0;
  for (PetscInt i = 0; i < mix->s; i++) {
    *pk += mix->x[i] * T[i];
    for (PetscInt j = 0; j < mix->s; j++) *pc += mix->mred[j][i] * (1 + mix->alpha[i][j]) * PetscPowRealInt(mix->sigmaij[i][j], 3) * mix->chi[i][j] * mix->x[i] * mix->x[j] * T[i];
  }
  *pc *= mix->nsd * 2 * PETSC_PI / 3;
}

/* EN.12: the collisional-transfer source terms per pair, K_ij[...] of the Enskog gradient expansion
   projected on the M = 1 trial polynomials of species i, per unit x_i x_j nsd chi_ij sigma_ij^3 */
PetscErrorCode ImmixEnskogPairSources(const ImmixMixture *mix, const PetscReal T[], PetscInt i, PetscInt j, PetscReal K[4])
{
  const PetscReal mij = mix->mred[i][j], mji = mix->mred[j][i], a = mix->alpha[i][j], mi = mix->m[i], mj = mix->m[j];
  const PetscReal thi = mi / T[i], thj = mj / T[j], r = (thi + thj) / thj;

  PetscFunctionBegin;
  PetscCheck(i >= 0 && i < mix->s && j >= 0 && j < mix->s, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "Enskog pair sources: species pair (%" PetscInt_FMT ", %" PetscInt_FMT ") outside 1..%" PetscInt_FMT, i + 1, j + 1, mix->s);
  /* shear, m_i V_x V_y per unit (d_x u_y + d_y u_x) (EN.3) */
  K[0] = -2 * PETSC_PI / 15 * mi * mji * (1 + a) * (mji * (3 * a - 1) * (T[i] / mi + T[j] / mj) - 4 * (T[i] - T[j]) / (mi + mj));
  /* grad ln T at constant n: m_i V_x (EN.5) and S_i = (m_i V^2/2 - (5/2) T_i) V_x (EN.7) */
  K[1] = -2 * PETSC_PI / 3 * mij * T[j] * (1 + a);
  K[2] = -PETSC_PI / 3 * mij * T[j] * (1 + a) * (T[i] / mi * (5 * (mij * mij - 1) + (1 - 9 * a) * mij * mji + (2 + 3 * a + 6 * a * a) * mji * mji) + 6 * T[j] / mj * mji * mji * (1 + a) * (1 + a));
  /* div u: S_2(X_i), X_i = m_i V^2/(2 T_i) (EN.11) */
  K[3] = -PETSC_PI / 12 * mji * (1 + a) * (40 * (mij - 1) + 4 * (19 + 9 * a) * mji - 48 * mji * mji * r * (1 + a) * (1 + a) + 15 * mji * mji * mji * r * r * PetscPowRealInt(1 + a, 3));
  PetscFunctionReturn(0);
}

/* sum_j x_i x_j nsd chi_ij sigma_ij^3 K_ij[k] */
static PetscErrorCode SourceSum(const ImmixMixture *mix, const PetscReal T[], PetscInt i, PetscInt k, PetscReal *sum)
{
  PetscReal K[4];

  PetscFunctionBegin;
  *sum = 0;
  for (PetscInt j = 0; j < mix->s; j++) {
    PetscCall(ImmixEnskogPairSources(mix, T, i, j, K));
    *sum += mix->x[i] * mix->x[j] * mix->nsd * mix->chi[i][j] * PetscPowRealInt(mix->sigmaij[i][j], 3) * K[k];
  }
  PetscFunctionReturn(0);
}

static PetscErrorCode Solve(PetscInt n, const PetscReal *A, const PetscReal *b, PetscReal *x, PetscReal *cond)
{
  PetscBool sing;
  PetscReal c;

  PetscFunctionBegin;
  PetscCall(ImmixDenseSolve(n, A, 1, b, x, &c, &sing));
  PetscCheck(!sing, PETSC_COMM_SELF, PETSC_ERR_CONV_FAILED, "Enskog transport: singular linear system (size %" PetscInt_FMT ")", n);
  *cond = PetscMax(*cond, c);
  PetscFunctionReturn(0);
}

static PetscErrorCode EnskogSolve(const ImmixMixture *mix, ImmixEnskogCoefficients *c)
{
  const PetscInt  s = mix->s, d = mix->d;
  const PetscReal nsd = mix->nsd, rho = mix->rho, sq2 = PETSC_SQRT2, spi = PetscSqrtReal(PETSC_PI);
  ImmixMultiHCS   h;
  PetscReal       lam, *T = c->T, th[NS], X0[NS], X1[NS], L1[NS * NS], L2[4 * NS * NS], A[NS * NS], B[NS];
  PetscReal       pk, pc;

  PetscFunctionBegin;
  PetscCheck(d == 3, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "Enskog transport: dimension d = %" PetscInt_FMT " not available (d = 3 only, as GHD's first Sonine forms here)", d);
  PetscCall(PetscMemzero(c, sizeof(*c)));
  c->s   = s;
  c->phi = mix->phi;
  c->nsd = nsd;
  /* EN.1: the Maxwellian HCS with chi-scaled rates */
  PetscCall(ImmixHardSpheresHCS(mix, 0, &h));
  lam = h.lambda;
  c->zeta0 = -lam;
  for (PetscInt i = 0; i < s; i++) { T[i] = h.T[i]; th[i] = mix->m[i] / T[i]; } /* theta_i with the velocity-unit mass 1 */
  Pressure(mix, T, &pk, &pc);
  c->p_kin = pk; c->p_col = pc; c->p = pk + pc;

  /* EN.3/EN.4: shear viscosity. (L_2 - zeta0/2) eta^k = x_i T_i + nsd S2_i */
  PetscCall(ImmixHardSpheresSectorMatrixInternal(mix, T, NULL, 2, 1, L1));
  for (PetscInt i = 0; i < s; i++) {
    PetscReal S2;
    PetscCall(SourceSum(mix, T, i, 0, &S2));
    for (PetscInt k = 0; k < s; k++) A[i * s + k] = L1[i * s + k] + (i == k ? 0.5 * lam : 0);
    B[i] = mix->x[i] * T[i] - S2;
  }
  PetscCall(Solve(s, A, B, c->eta_i, &c->cond));
  /* EN.6: bulk viscosity from f^(0) */
  c->bulk = 0;
  for (PetscInt i = 0; i < s; i++)
    for (PetscInt j = 0; j < s; j++) c->bulk += mix->mred[i][j] * mix->m[j] * mix->x[i] * mix->x[j] * PetscPowRealInt(mix->sigmaij[i][j], 4) * mix->chi[i][j] * (1 + mix->alpha[i][j]) * sq2 * PetscSqrtReal(1 / th[i] + 1 / th[j]);
  c->bulk *= sq2 * nsd * nsd * 2 * spi / 9;
  c->eta_kin = c->eta_col = 0;
  for (PetscInt i = 0; i < s; i++) {
    c->eta_kin += c->eta_i[i];
    for (PetscInt j = 0; j < s; j++) c->eta_col += mix->x[j] * PetscPowRealInt(mix->sigmaij[i][j], 3) * mix->chi[i][j] * mix->mred[j][i] * (1 + mix->alpha[i][j]) * c->eta_i[i];
  }
  c->eta_col = nsd * 4 * PETSC_PI / 15 * c->eta_col + 0.6 * c->bulk; /* EN.4 */
  c->eta     = c->eta_kin + c->eta_col;

  /* EN.5: thermal diffusion, (L_1 - zeta0) j = B^T, j_i = -rho D^T_i; last row: sum_i j_i = 0 */
  for (PetscInt i = 0; i < s; i++) X0[i] = 0;
  if (s > 1) {
    PetscCall(ImmixHardSpheresSectorMatrixInternal(mix, T, NULL, 1, 1, L1));
    for (PetscInt i = 0; i < s; i++) {
      PetscReal K;
      PetscCall(SourceSum(mix, T, i, 1, &K));
      B[i] = c->p * mix->x[i] * mix->m[i] / rho - mix->x[i] * T[i] + K;
      for (PetscInt k = 0; k < s; k++) A[i * s + k] = L1[i * s + k] + (i == k ? lam : 0);
    }
    for (PetscInt k = 0; k < s; k++) A[(s - 1) * s + k] = 1;
    B[s - 1] = 0;
    PetscCall(Solve(s, A, B, X0, &c->cond));
  }
  for (PetscInt i = 0; i < s; i++) c->DT[i] = -X0[i] / rho;

  /* EN.7: heat flux, rows projected on S_i = (m_i V^2/2 - (5/2) T_i) V, mass fluxes fixed (triangular) */
  PetscCall(ImmixHardSpheresSectorMatrixInternal(mix, T, NULL, 1, 2, L2));
  {
    const PetscInt N = 2 * s;
    for (PetscInt i = 0; i < s; i++) {
      PetscInt  r0 = i * 2, r1 = i * 2 + 1;
      PetscReal ci = 2.5 * T[i] / mix->m[i], S4;
      PetscCall(SourceSum(mix, T, i, 2, &S4));
      B[i] = -2.5 * mix->x[i] * T[i] * T[i] / mix->m[i] + S4;
      for (PetscInt k = 0; k < s; k++) {
        PetscInt  c0 = k * 2, c1 = k * 2 + 1;
        PetscReal a11 = L2[r1 * N + c1] + (r1 == c1 ? 2 * lam : 0), a01 = L2[r0 * N + c1];
        PetscReal a10 = L2[r1 * N + c0], a00 = L2[r0 * N + c0] + (r0 == c0 ? lam : 0);
        A[i * s + k] = a11 - ci * a01;
        B[i] -= (a10 - ci * a00) * X0[k];
      }
    }
    PetscCall(Solve(s, A, B, X1, &c->cond));
  }
  c->lambda_kin = 0;
  for (PetscInt i = 0; i < s; i++) { c->lambda_i[i] = -X1[i]; c->lambda_kin += c->lambda_i[i]; }
  /* EN.8: collisional transfer of heat */
  c->lambda_col = 0;
  for (PetscInt i = 0; i < s; i++)
    for (PetscInt j = 0; j < s; j++) {
      PetscReal mij = mix->mred[i][j], mji = mix->mred[j][i], a = mix->alpha[i][j], mi = mix->m[i], mj = mix->m[j];
      PetscReal rDj = -X0[j], lk = c->lambda_i[j], pre = (1 + a) / 8 * mj * mij * PetscPowRealInt(mix->sigmaij[i][j], 3) * mix->chi[i][j];
      PetscReal tt = th[i] + th[j], b = mij * th[j] - mji * th[i], v3 = 2 * sq2;
      PetscReal CT = -4.0 / 3 * spi * mix->x[i] * mix->x[j] * v3 / PetscSqrtReal(tt * PetscPowRealInt(th[i] * th[j], 3)) * (2 * b * b + th[i] * th[j] + tt * (tt * mij * mji + b * (1 + mji))) - spi * mix->x[i] * mix->x[j] * v3 * (1 - a) * (mji - mij) * PetscPowReal(tt / (th[i] * th[j]), 1.5) * (mji + b / tt);
      c->lambda_col += nsd * pre * mix->x[i] * (4 * PETSC_PI / 5 * (1 - a) * (mij - mji) * (2 / mj * lk + 5 * T[i] / (mi * mj) * rDj) + 48 * PETSC_PI / 15 * (2 * mij / mj * lk - 5 * T[i] / (mi * mj) * (2 * mij - mji) * rDj));
      c->lambda_col += sq2 * nsd * nsd * pre * mix->sigmaij[i][j] * (-CT);
    }
  c->lambda = c->lambda_kin + c->lambda_col;

  /* EN.10: first-order cooling rate, the f^(0) collisional part */
  c->zeta10 = 0;
  for (PetscInt i = 0; i < s; i++)
    for (PetscInt j = 0; j < s; j++) c->zeta10 -= mix->x[i] * mix->x[j] * mix->mred[j][i] * PetscPowRealInt(mix->sigmaij[i][j], 3) * mix->chi[i][j] * (1 - mix->alpha[i][j] * mix->alpha[i][j]) * T[i];
  c->zeta10 *= nsd * 2 * PETSC_PI / 3;
  /* EN.11: kinetic part, f_k^(1) = n_k a_k F_k S_2(X_k) div u (S_2 = X^2/2 - 5X/2 + 15/8), the rows
     projected on S_2(X_i): -(3/2) zeta0 N2 x_i a_i - sum_k C_ik a_k = src_i, N2 = <S_2^2> = 15/8,
     C_ik = x_i d<S_2(X_i) J>_i/d a_k (brackets), src_i = int S_2(X_i) J^(1)_i = x_i ebar_i/2 */
  {
    PetscReal dz[NS][NS], zt[NS], av[NS], N2 = d * (d + 2) / 8.0;
    for (PetscInt i = 0; i < s; i++) {
      PetscReal thi = 0.5 * mix->m[i] / T[i], dv1[NS], dv2[NS];
      for (PetscInt k = 0; k < s; k++) dv1[k] = dv2[k] = 0;
      for (PetscInt j = 0; j < s; j++) {
        PetscReal b;
        for (PetscInt on = 1; on <= 2; on++) {
          PetscInt kk = on == 1 ? i : j;
          PetscCall(ImmixHardSpheresBracketS2(mix, i, j, T, 0, 1, 1, 0, on, &b));
          dv1[kk] += mix->x[j] * b;
          PetscCall(ImmixHardSpheresBracketS2(mix, i, j, T, 0, 2, 1, 0, on, &b));
          dv2[kk] += mix->x[j] * b;
        }
      }
      for (PetscInt k = 0; k < s; k++) A[i * s + k] = -mix->x[i] * (0.5 * thi * thi * dv2[k] - 2.5 * thi * dv1[k]) - (i == k ? 1.5 * c->zeta0 * N2 * mix->x[i] : 0);
      PetscCall(SourceSum(mix, T, i, 3, &B[i]));
    }
    PetscCall(Solve(s, A, B, av, &c->cond));
    PetscCall(ImmixHardSpheresCoolingRates(mix, T, NULL, zt, dz));
    c->zeta11 = 0;
    for (PetscInt i = 0; i < s; i++) {
      c->a2U[i] = av[i];
      for (PetscInt k = 0; k < s; k++) c->zeta11 += mix->x[i] * T[i] * dz[i][k] * av[k];
    }
  }
  c->zetaU  = c->zeta10 + c->zeta11;
  PetscCall(PetscSNPrintf(c->note, sizeof(c->note), "Enskog (GHD) first Sonine, Maxwellian HCS, phi = %g; units n = T = m_s = sigma_s = 1, time 1/nu_HS", (double)mix->phi));
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixEnskogTransport(const ImmixMixture *mix, ImmixEnskogCoefficients *c)
{
  ImmixMixture   local = *mix;
  ImmixContext   tmp   = NULL;
  PetscErrorCode ierr;

  PetscFunctionBegin;
  if (!mix->ctx) {
    PetscCall(ImmixContextCreate(PETSC_COMM_SELF, &tmp));
    local.ctx = tmp;
  }
  ierr = EnskogSolve(&local, c); /* the temporary context is freed on the error path too */
  PetscCall(ImmixContextDestroy(&tmp));
  PetscCall(ierr);
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixEnskogView(const ImmixEnskogCoefficients *c, PetscViewer v)
{
  PetscFunctionBegin;
  if (!v) v = PETSC_VIEWER_STDOUT_WORLD;
  PetscCall(PetscViewerASCIIPrintf(v, "# %s\n", c->note));
  PetscCall(PetscViewerASCIIPrintf(v, "# phi = %.10g  n sigma_s^3 = %.10g  zeta0 = %.10g [nu_HS]\n", (double)c->phi, (double)c->nsd, (double)c->zeta0));
  PetscCall(PetscViewerASCIIPrintf(v, "# pressure p/(nT): total %.10g  kinetic %.10g  collisional %.10g\n", (double)c->p, (double)c->p_kin, (double)c->p_col));
  PetscCall(PetscViewerASCIIPrintf(v, "# shear viscosity [nT/nu_HS]: total %.10g  kinetic %.10g  collisional %.10g\n", (double)c->eta, (double)c->eta_kin, (double)c->eta_col));
  PetscCall(PetscViewerASCIIPrintf(v, "# bulk viscosity [nT/nu_HS]: %.10g\n", (double)c->bulk));
  PetscCall(PetscViewerASCIIPrintf(v, "# conductivity lambda [nT/(nu_HS m_s T)]: total %.10g  kinetic %.10g  collisional %.10g\n", (double)c->lambda, (double)c->lambda_kin, (double)c->lambda_col));
  PetscCall(PetscViewerASCIIPrintf(v, "# zeta_U (zeta = zeta0 + zeta_U div u): %.10g  (zeta10 %.10g, zeta11 %.10g)\n", (double)c->zetaU, (double)c->zeta10, (double)c->zeta11));
  PetscCall(PetscViewerASCIIPrintf(v, "# species  T_i/T  eta_i  D^T_i  lambda_i\n"));
  for (PetscInt i = 0; i < c->s; i++) PetscCall(PetscViewerASCIIPrintf(v, "%" PetscInt_FMT " %.10g %.10g %.10g %.10g\n", i + 1, (double)c->T[i], (double)c->eta_i[i], (double)c->DT[i], (double)c->lambda_i[i]));
  PetscFunctionReturn(0);
}
