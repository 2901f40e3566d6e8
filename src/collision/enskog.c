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
#include <immix/collision.h>
#include "../core/rdfimpl.h" /* ImmixMixtureSetUpDense: chi_ij, n sigma_s^d of the -rdf type */

#define NS IMMIX_MAXS

static inline PetscReal P15(PetscReal x) { return x * PetscSqrtReal(x); }     /* x^(3/2) */
static inline PetscReal P25(PetscReal x) { return x * x * PetscSqrtReal(x); } /* x^(5/2) */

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
/*@C
   ImmixEnskogPairSources - the collisional-transfer source terms of species i from collisions
   with species j (EN.12), per unit x_i x_j n sigma_s^3 chi_ij sigma_ij^3

   Not collective

   Input Parameters:
+  mix - the mixture (d = 3)
.  T - the partial temperatures T_i/T
-  i, j - the pair (0-based)

   Output Parameter:
.  K - K[0] shear (test m_i V_x V_y), K[1] grad ln T (m_i V_x), K[2] grad ln T (the heat
       polynomial S_i), K[3] div u (S_2)

   Notes:
   Each collisional-transfer source exists here once; tests/test_enskog_transport.c checks all
   16 against a Monte Carlo quadrature of the Enskog gradient term.

.seealso: ImmixEnskogTransport()
@*/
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

/* sum_j x_i x_j nsd chi_ij sigma_ij^3 K_ij[k], k = 0..3 */
static PetscErrorCode SourceSums(const ImmixMixture *mix, const PetscReal T[], PetscInt i, PetscReal sum[4])
{
  PetscReal K[4];

  PetscFunctionBegin;
  for (int k = 0; k < 4; k++) sum[k] = 0;
  for (PetscInt j = 0; j < mix->s; j++) {
    PetscReal w = mix->x[i] * mix->x[j] * mix->nsd * mix->chi[i][j] * PetscPowRealInt(mix->sigmaij[i][j], 3);
    PetscCall(ImmixEnskogPairSources(mix, T, i, j, K));
    for (int k = 0; k < 4; k++) sum[k] += w * K[k];
  }
  PetscFunctionReturn(0);
}

static PetscErrorCode Solve(PetscInt n, const PetscReal *A, const PetscReal *b, PetscReal *x, PetscReal *cond)
{
  PetscBool sing;
  PetscReal c;

  PetscFunctionBegin;
  if (n == 1) { /* one species: no LU */
    PetscCheck(A[0] != 0, PETSC_COMM_SELF, PETSC_ERR_CONV_FAILED, "Enskog transport: singular 1 x 1 system");
    x[0]  = b[0] / A[0];
    *cond = PetscMax(*cond, 1);
    PetscFunctionReturn(0);
  }
  PetscCall(ImmixDenseSolve(n, A, 1, b, x, &c, &sing));
  PetscCheck(!sing, PETSC_COMM_SELF, PETSC_ERR_CONV_FAILED, "Enskog transport: singular linear system (size %" PetscInt_FMT ")", n);
  *cond = PetscMax(*cond, c);
  PetscFunctionReturn(0);
}

/* the kinetic collision frequencies of the M = 1 systems in immix units (nu_HS), on the moments
   j_k (mass flux), -eta_k (viscosity), Y_k = q_k - (5/2)(T_k/m_k) j_k (heat, projected on S_i) and
   the S_2 amplitudes a_k (scalar part); filled from the brackets (FreqBrackets) or from GHD's
   closed forms (FreqClosed); the time-derivative shifts are added by Assemble */
typedef struct {
  PetscReal Mv[NS * NS], Mm[NS * NS], Lh[NS * NS], Lhj[NS * NS], Ms[NS * NS], Zc[NS];
} Freq;

static PetscErrorCode FreqBrackets(const ImmixMixture *mix, const PetscReal T[], Freq *F)
{
  const PetscInt s = mix->s, d = mix->d, N = 2 * s;
  PetscReal      L2[4 * NS * NS], dz[NS][NS], zt[NS], N2 = d * (d + 2) / 8.0;

  PetscFunctionBegin;
  PetscCall(ImmixHardSpheresSectorMatrixInternal(mix, T, NULL, 2, 1, F->Mv));
  PetscCall(ImmixHardSpheresSectorMatrixInternal(mix, T, NULL, 1, 1, F->Mm));
  PetscCall(ImmixHardSpheresSectorMatrixInternal(mix, T, NULL, 1, 2, L2));
  for (PetscInt i = 0; i < s; i++) {
    PetscReal ci = 0.5 * (d + 2) * T[i] / mix->m[i];
    for (PetscInt k = 0; k < s; k++) F->Lh[i * s + k] = L2[(2 * i + 1) * N + 2 * k + 1] - ci * L2[(2 * i) * N + 2 * k + 1];
    for (PetscInt k = 0; k < s; k++) F->Lhj[i * s + k] = L2[(2 * i + 1) * N + 2 * k] - ci * L2[(2 * i) * N + 2 * k] + F->Lh[i * s + k] * 0.5 * (d + 2) * T[k] / mix->m[k];
  }
  /* S_2 rows: Ms_ik = -x_i d<S_2(X_i) J>_i/d a_k, <S_2 J> = (th^2/2)<V^4 J> - ((d+2)/2) th <V^2 J> */
  for (PetscInt i = 0; i < s; i++) {
    PetscReal thi = 0.5 * mix->m[i] / T[i], dv1[NS], dv2[NS];
    for (PetscInt k = 0; k < s; k++) dv1[k] = dv2[k] = 0;
    for (PetscInt j = 0; j < s; j++)
      for (PetscInt on = 1; on <= 2; on++) {
        PetscInt  kk = on == 1 ? i : j;
        PetscReal b;
        PetscCall(ImmixHardSpheresBracketS2(mix, i, j, T, 0, 1, 1, 0, on, &b));
        dv1[kk] += mix->x[j] * b;
        PetscCall(ImmixHardSpheresBracketS2(mix, i, j, T, 0, 2, 1, 0, on, &b));
        dv2[kk] += mix->x[j] * b;
      }
    for (PetscInt k = 0; k < s; k++) F->Ms[i * s + k] = -mix->x[i] * (0.5 * thi * thi * dv2[k] - 0.5 * (d + 2) * thi * dv1[k]);
  }
  (void)N2;
  PetscCall(ImmixHardSpheresCoolingRates(mix, T, NULL, zt, dz));
  for (PetscInt k = 0; k < s; k++) {
    F->Zc[k] = 0;
    for (PetscInt i = 0; i < s; i++) F->Zc[k] += mix->x[i] * T[i] * dz[i][k];
  }
  PetscFunctionReturn(0);
}

/* EN.13: GHD's closed forms of the same frequencies (d = 3; MFIX shear_viscosity.f tau_ij,
   thermal_diffusivity.f nu_ij, thermal_conductivity.f gamma_ij, omega_ij with E, A, C, F (F's
   misprint corrected, docs/hard_spheres.md sect. 8), cooling_rate_tc.f psi_ij and zeta11), written
   with n = 1, sigma_s = 1, m_s = 1, T = 1 and the velocity-unit mass 1 (th_i = m_i/T_i, v0 = sqrt 2);
   divided by sqrt 2 = nu_HS in these units */
static void FreqClosed(const ImmixMixture *mix, const PetscReal T[], Freq *F)
{
  const PetscInt  s = mix->s;
  const PetscReal sq2 = PETSC_SQRT2, spi = PetscSqrtReal(PETSC_PI), v0 = PETSC_SQRT2, N2 = 15.0 / 8;
  PetscReal       th[NS], om[NS][NS], s1[NS], s2[NS], sh1[NS], sh2[NS], sp[NS];

  for (PetscInt i = 0; i < s; i++) th[i] = mix->m[i] / T[i];
  for (PetscInt i = 0; i < s; i++) {
    s1[i] = s2[i] = sh1[i] = sh2[i] = sp[i] = 0;
    for (PetscInt j = 0; j < s; j++) {
      PetscReal mij = mix->mred[i][j], mji = mix->mred[j][i], a = mix->alpha[i][j], ti = th[i], tj = th[j], tt = ti + tj;
      PetscReal b = mij * tj - mji * ti, g2 = mix->chi[i][j] * PetscSqr(mix->sigmaij[i][j]), q = 2 * a * a - 3 * a + 4, w = mji * (1 + a);
      PetscReal E = 2 * mji * mji / (ti * ti) * tt * tt * q * (5 * ti + 8 * tj) - mji * tt * (b / (ti * ti) * (5 * ti + 8 * tj) * (14 * a - 22) - tj / ti * (20 + 3 * (15 - 7 * a) + 9 * (1 - a) - 28 * a) - 25 * (1 - a)) + 18 * PetscSqr(b / ti) * (5 * ti + 8 * tj) + 2 * b / ti * (25 * ti + 66 * tj) + 5 * tj / ti * (11 * ti + 6 * tj) - 5 * tt * tj / (ti * ti) * (5 * ti + 6 * tj);
      PetscReal A = 5 * (2 * b + tj) + mji * tt * (5 * (1 - a) - (14 * a - 22) * b / ti) + 18 * b * b / ti + 2 * mji * mji * q * tt * tt / ti - 5 * tj / ti * tt;
      PetscReal C = 5 * (2 * b - ti) + mji * tt * (5 * (1 - a) + (14 * a - 22) * b / tj) - 18 * b * b / tj - 2 * mji * mji * q * tt * tt / tj + 5 * tt;
      PetscReal Fm = 2 * PetscSqr(mji * tt / tj) * q * (8 * ti + 5 * tj) - mji * tt * (b / (tj * tj) * (8 * ti + 5 * tj) * (14 * a - 22) + ti / tj * (20 + 3 * (15 - 7 * a) + 9 * (1 - a) - 28 * a) + 25 * (1 - a)) + 18 * PetscSqr(b / tj) * (8 * ti + 5 * tj) - 2 * b / tj * (66 * ti + 25 * tj) + 5 * ti / tj * (6 * ti + 11 * tj) - 5 * tt / tj * (6 * ti + 5 * tj);
      if (i != j) {
        s1[i] += mix->x[j] * g2 * mji * (1 + a) * P15(ti) / PetscSqrtReal(tj) * (6 * b / (ti * ti * PetscSqrtReal(tt)) + 0.5 * (9 - 3 * a) * mji / (ti * ti) * PetscSqrtReal(tt) + 5 / (ti * PetscSqrtReal(tt)));
        s2[i] += mix->x[j] * g2 * mji * v0 * (1 + a) * PetscSqrtReal(tt / (ti * tj));
        sh1[i] += mix->x[j] * g2 * v0 * mji * (1 + a) * P15(ti / (tj * tt)) * (E - 5 * tt / ti * A);
        sh2[i] += mix->x[j] * g2 * v0 * mji * (1 + a) * PetscSqrtReal(ti / (tt * tj * tj * tj)) * A;
        sp[i] += 0.5 * spi * mix->x[j] * g2 * v0 * w / PetscSqrtReal(ti * tj) / P25(tt) * (-2 * (90 * tj * tj * tj + 231 * ti * tj * tj + 184 * ti * ti * tj + 40 * ti * ti * ti) + 3 * w * tt * (70 * tj * tj + 117 * ti * tj + 44 * ti * ti) - 24 * w * w * tt * tt * (5 * tj + 4 * ti) + 30 * w * w * w * tt * tt * tt + 5 * tj * tt * (2 * (4 * ti + 3 * tj) - 3 * w * tt));
        F->Mv[i * s + j] = 8 * spi / 15 * v0 * mix->x[i] * g2 * mij * P15(tj) / PetscSqrtReal(ti) * (1 + a) * (6 * b / (tj * tj * PetscSqrtReal(tt)) + 0.5 * (9 - 3 * a) * mji / (tj * tj) * PetscSqrtReal(tt) - 5 / (tj * PetscSqrtReal(tt)));
        F->Mm[i * s + j] = -4 * spi / 3 * mix->x[i] * g2 * mij * v0 * (1 + a) * PetscSqrtReal(tt / (ti * tj));
        F->Lh[i * s + j] = -2.0 / 15 * spi * mix->x[i] * g2 * v0 * mij * (1 + a) * P15(tj / (ti * tt)) * (Fm + 5 * tt / tj * C);
        om[i][j] = 4 * spi / 15 * mix->x[j] * g2 * v0 * mji * (1 + a) * PetscSqrtReal(ti / (tt * tj * tj * tj)) * C;
        F->Ms[i * s + j] = -2.0 / 15 * 0.5 * spi * mix->x[j] * g2 * v0 * w * P15(ti / tj) / P25(tt) * ((2 * tj + 5 * ti) * (2 * tj + 3 * w * tt) - 24 * w * w * tt * tt + 30 * w * w * w * tt * tt * tt / tj - 5 * tt * (2 * tj + 3 * w * tt));
      }
    }
  }
  for (PetscInt i = 0; i < s; i++) {
    PetscReal a = mix->alpha[i][i], g2 = mix->chi[i][i] * PetscSqr(mix->sigmaij[i][i]), ti = th[i];
    F->Mv[i * s + i] = 4 * spi / 15 * v0 * (mix->x[i] * g2 / PetscSqrtReal(2 * ti) * (9 - 3 * a) * (1 + a) + 2 * s1[i]);
    F->Mm[i * s + i] = 4 * spi / 3 * s2[i];
    F->Lh[i * s + i] = 16.0 / 15 * spi * mix->x[i] * g2 * v0 / PetscSqrtReal(2 * ti) * (1 + a) * (1 + 33.0 / 16 * (1 - a)) + 2.0 / 15 * spi * sh1[i];
    om[i][i] = 4.0 / 3 * PetscSqrtReal(PETSC_PI / 2) * mix->x[i] * g2 * v0 * (1 - a * a) / PetscSqrtReal(ti) + 4 * spi / 15 * sh2[i];
    F->Ms[i * s + i] = -2.0 / 15 * (sp[i] + PetscSqrtReal(2 * PETSC_PI) / 32 * mix->x[i] * g2 * (1 + a) / PetscSqrtReal(ti) * v0 * (30 * a * a * a - 126 * a * a + 177 * a + 48 * (3 * a - 7) - 137) + 3.0 / 32 * PetscSqrtReal(2 * PETSC_PI) * mix->x[i] * g2 * (1 + a) / PetscSqrtReal(ti) * v0 * (10 * a * a * a + 22 * a * a + 11 * a - 3));
  }
  for (PetscInt i = 0; i < s; i++) {
    F->Zc[i] = 0;
    for (PetscInt j = 0; j < s; j++) {
      PetscReal ti = th[i], tj = th[j];
      F->Mv[i * s + j] /= sq2;
      F->Mm[i * s + j] /= sq2;
      F->Lh[i * s + j] /= sq2;
      F->Lhj[i * s + j] = 2.5 * mix->x[i] * T[i] * T[i] / mix->m[i] * om[i][j] / sq2 / (mix->x[j] * T[j]);
      F->Ms[i * s + j] *= N2 * mix->x[i] / sq2;
      F->Zc[i] += 0.5 * spi * mix->x[i] * mix->x[j] * PetscSqr(mix->sigmaij[i][j]) * mix->chi[i][j] * mix->m[j] * mix->mred[i][j] * (1 - PetscSqr(mix->alpha[i][j])) * PetscSqrtReal(tj / (ti * ti * ti * (ti + tj)));
    }
  }
}

/* EN.2-EN.11 from the frequencies F and the HCS (T_i/T, zeta0) */
static PetscErrorCode Assemble(const ImmixMixture *mix, const PetscReal Tin[], PetscReal zeta0, const Freq *F, ImmixEnskogCoefficients *c)
{
  const PetscInt  s = mix->s, d = mix->d;
  const PetscReal nsd = mix->nsd, rho = mix->rho, sq2 = PETSC_SQRT2, spi = PetscSqrtReal(PETSC_PI), lam = -zeta0, N2 = d * (d + 2) / 8.0;
  PetscReal      *T = c->T, th[NS], X0[NS], Y[NS], A[NS * NS], B[NS], pk, pc, Ks[NS][4];

  PetscFunctionBegin;
  PetscCheck(d == 3, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "Enskog transport: dimension d = %" PetscInt_FMT " not available (d = 3 only, as GHD's first Sonine forms here)", d);
  PetscCheck(s >= 1 && s <= NS, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "Enskog transport: number of species %" PetscInt_FMT " outside 1..%d", s, NS);
  A[0] = B[0] = 0;
  PetscCall(PetscMemzero(c, sizeof(*c)));
  c->s     = s;
  c->phi   = mix->phi;
  c->nsd   = nsd;
  c->zeta0 = zeta0;
  for (PetscInt i = 0; i < s; i++) { T[i] = Tin[i]; th[i] = mix->m[i] / T[i]; } /* theta_i with the velocity-unit mass 1 */
  Pressure(mix, T, &pk, &pc);
  c->p_kin = pk; c->p_col = pc; c->p = pk + pc;
  for (PetscInt i = 0; i < s; i++) PetscCall(SourceSums(mix, T, i, Ks[i]));

  /* EN.3/EN.4: shear viscosity. (Mv - zeta0/2) eta^k = x_i T_i - sum_j (source K0) */
  for (PetscInt i = 0; i < s; i++) {
    PetscReal S2 = Ks[i][0];
    for (PetscInt k = 0; k < s; k++) A[i * s + k] = F->Mv[i * s + k] + (i == k ? 0.5 * lam : 0);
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

  /* EN.5: thermal diffusion, (Mm - zeta0) j = B, j_i = -rho D^T_i; last row: sum_i j_i = 0 */
  for (PetscInt i = 0; i < s; i++) X0[i] = 0;
  if (s > 1) {
    for (PetscInt i = 0; i < s; i++) {
      PetscReal K = Ks[i][1];
      B[i] = c->p * mix->x[i] * mix->m[i] / rho - mix->x[i] * T[i] + K;
      for (PetscInt k = 0; k < s; k++) A[i * s + k] = F->Mm[i * s + k] + (i == k ? lam : 0);
    }
    for (PetscInt k = 0; k < s; k++) A[(s - 1) * s + k] = 1;
    B[s - 1] = 0;
    PetscCall(Solve(s, A, B, X0, &c->cond));
  }
  for (PetscInt i = 0; i < s; i++) c->DT[i] = s > 1 ? -X0[i] / rho : 0;

  /* EN.7: heat flux on Y_k = q_k - c_k j_k (rows projected on S_i, mass fluxes fixed: triangular),
     (Lh + 2 lambda) Y + (Lhj + lambda c_i delta) j = source, c_i = (5/2) T_i/m_i */
  for (PetscInt i = 0; i < s; i++) {
    PetscReal ci = 2.5 * T[i] / mix->m[i], S4 = Ks[i][2];
    B[i] = -2.5 * mix->x[i] * T[i] * T[i] / mix->m[i] + S4 - lam * ci * X0[i];
    for (PetscInt k = 0; k < s; k++) {
      A[i * s + k] = F->Lh[i * s + k] + (i == k ? 2 * lam : 0);
      B[i] -= F->Lhj[i * s + k] * X0[k];
    }
  }
  PetscCall(Solve(s, A, B, Y, &c->cond));
  c->lambda_kin = 0;
  for (PetscInt i = 0; i < s; i++) { c->lambda_i[i] = -(Y[i] + 2.5 * T[i] / mix->m[i] * X0[i]); c->lambda_kin += c->lambda_i[i]; }
  /* EN.8: collisional transfer of heat */
  c->lambda_col = 0;
  for (PetscInt i = 0; i < s; i++)
    for (PetscInt j = 0; j < s; j++) {
      PetscReal mij = mix->mred[i][j], mji = mix->mred[j][i], a = mix->alpha[i][j], mi = mix->m[i], mj = mix->m[j];
      PetscReal rDj = -X0[j], lk = c->lambda_i[j], pre = (1 + a) / 8 * mj * mij * PetscPowRealInt(mix->sigmaij[i][j], 3) * mix->chi[i][j];
      PetscReal tt = th[i] + th[j], b = mij * th[j] - mji * th[i], v3 = 2 * sq2;
      PetscReal CT = -4.0 / 3 * spi * mix->x[i] * mix->x[j] * v3 / PetscSqrtReal(tt * PetscPowRealInt(th[i] * th[j], 3)) * (2 * b * b + th[i] * th[j] + tt * (tt * mij * mji + b * (1 + mji))) - spi * mix->x[i] * mix->x[j] * v3 * (1 - a) * (mji - mij) * P15(tt / (th[i] * th[j])) * (mji + b / tt);
      c->lambda_col += nsd * pre * mix->x[i] * (4 * PETSC_PI / 5 * (1 - a) * (mij - mji) * (2 / mj * lk + 5 * T[i] / (mi * mj) * rDj) + 48 * PETSC_PI / 15 * (2 * mij / mj * lk - 5 * T[i] / (mi * mj) * (2 * mij - mji) * rDj));
      c->lambda_col += sq2 * nsd * nsd * pre * mix->sigmaij[i][j] * (-CT);
    }
  c->lambda = c->lambda_kin + c->lambda_col;

  /* EN.10: first-order cooling rate, the f^(0) collisional part */
  c->zeta10 = 0;
  for (PetscInt i = 0; i < s; i++)
    for (PetscInt j = 0; j < s; j++) c->zeta10 -= mix->x[i] * mix->x[j] * mix->mred[j][i] * PetscPowRealInt(mix->sigmaij[i][j], 3) * mix->chi[i][j] * (1 - mix->alpha[i][j] * mix->alpha[i][j]) * T[i];
  c->zeta10 *= nsd * 2 * PETSC_PI / 3;
  /* EN.11: kinetic part, f_k^(1) = n_k a_k F_k S_2(X_k) div u; rows projected on S_2(X_i):
     (Ms - (3/2) zeta0 N2 x_i delta) a = src_i (EN.12), zeta11 = sum_k Zc_k a_k */
  for (PetscInt i = 0; i < s; i++) {
    for (PetscInt k = 0; k < s; k++) A[i * s + k] = F->Ms[i * s + k] - (i == k ? 1.5 * zeta0 * N2 * mix->x[i] : 0);
    B[i] = Ks[i][3];
  }
  PetscCall(Solve(s, A, B, c->a2U, &c->cond));
  c->zeta11 = 0;
  for (PetscInt k = 0; k < s; k++) c->zeta11 += F->Zc[k] * c->a2U[k];
  c->zetaU = c->zeta10 + c->zeta11;
  PetscFunctionReturn(0);
}

static PetscErrorCode EnskogSolve(const ImmixMixture *mix, ImmixEnskogCoefficients *c)
{
  ImmixMultiHCS h;
  Freq          F;

  PetscFunctionBegin;
  PetscCheck(mix->d == 3, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "Enskog transport: dimension d = %" PetscInt_FMT " not available (d = 3 only, as GHD's first Sonine forms here)", mix->d);
  PetscCall(ImmixHardSpheresHCS(mix, 0, &h)); /* EN.1: the Maxwellian HCS with chi-scaled rates */
  PetscCall(FreqBrackets(mix, h.T, &F));
  PetscCall(Assemble(mix, h.T, -h.lambda, &F, c));
  PetscCall(PetscSNPrintf(c->note, sizeof(c->note), "Enskog (GHD) first Sonine, Maxwellian HCS, phi = %g; units n = T = m_s = sigma_s = 1, time 1/nu_HS", (double)mix->phi));
  PetscFunctionReturn(0);
}

/*@C
   ImmixEnskogTransport - the Enskog Navier-Stokes coefficients of an s-species mixture of
   inelastic hard spheres at packing fraction mix->phi, first Sonine (GHD), d = 3

   Not collective

   Input Parameter:
.  mix - the mixture after ImmixMixtureSetUp() (phi, chi_ij, n sigma_s^3)

   Output Parameter:
.  c - pressure, shear viscosity (kinetic, collisional), bulk viscosity, thermal conductivity
       (kinetic, collisional), thermal diffusion D^T_i, zeta0 and zeta_U, the Maxwellian HCS
       temperatures; units of immix/enskog.h

   Notes:
   The kinetic part from the hard-sphere bracket integrals with chi_ij-scaled rates, the
   collisional-transfer sources from ImmixEnskogPairSources() (docs/enskog.md EN.1-EN.12); at
   phi = 0 the dilute triangular first-Sonine values to rounding.

   Errors: PETSC_ERR_USER_INPUT for d != 3

.seealso: ImmixEnskogTransportClosedForm(), ImmixEnskogView(), ImmixEnskogClosureEvaluate()
@*/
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

/*@C
   ImmixEnskogView - prints the Enskog coefficients as a table with units

   Collective on the viewer

   Input Parameters:
+  c - the coefficients (ImmixEnskogTransport())
-  v - the viewer (NULL: stdout)

.seealso: ImmixEnskogTransport()
@*/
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

/* ---------------- the closed-form route and the vectorised closure (item 5) ---------------- */

/* Maxwellian cooling rates zeta_i (units nu_HS), HS.1: zeta_i = (2/d) sum_j omega_ij mu_ji (1+alpha_ij)
   [1 - (mu_ji/2)(1+alpha_ij)(1 + m_i T_j/(m_j T_i))] */
static PetscErrorCode MaxwellZeta(const ImmixMixture *mix, const PetscReal T[], PetscReal zeta[], PetscReal *scale)
{
  PetscReal om[NS][NS];

  PetscFunctionBegin;
  PetscCall(ImmixHardSpheresPairFrequencies(mix, T, om));
  *scale = 0; /* a collision frequency: the residual scale (zeta = 0 in the elastic limit) */
  for (PetscInt i = 0; i < mix->s; i++) {
    *scale += om[mix->s - 1][i];
    zeta[i] = 0;
    for (PetscInt j = 0; j < mix->s; j++) {
      PetscReal a = mix->mred[j][i] * (1 + mix->alpha[i][j]);
      zeta[i] += 2.0 / mix->d * om[i][j] * a * (1 - 0.5 * a * (1 + mix->m[i] * T[j] / (mix->m[j] * T[i])));
    }
  }
  PetscFunctionReturn(0);
}

static void TemperaturesFromLog(const ImmixMixture *mix, const PetscReal y[], PetscReal T[])
{
  const PetscInt s = mix->s;
  PetscReal      sum = mix->x[s - 1];
  for (PetscInt i = 0; i < s - 1; i++) sum += mix->x[i] * PetscExpReal(y[i]);
  T[s - 1] = 1 / sum;
  for (PetscInt i = 0; i < s - 1; i++) T[i] = T[s - 1] * PetscExpReal(y[i]);
}

/* the Maxwellian HCS by Newton on y_i = ln(T_i/T_s) (finite-difference Jacobian), from y (warm start,
   updated); no allocation */
static PetscErrorCode MaxwellHCS(const ImmixMixture *mix, PetscReal y[], PetscReal T[], PetscReal *zeta0)
{
  const PetscInt s = mix->s, n = s - 1;
  PetscReal      z[NS], f[NS], J[NS * NS], dy[NS], Tp[NS], zp[NS], yp[NS], res = 0, sc = 1;
  PetscBool      sing;
  PetscInt       it;

  PetscFunctionBegin;
  for (it = 0; it < 60; it++) {
    TemperaturesFromLog(mix, y, T);
    PetscCall(MaxwellZeta(mix, T, z, &sc));
    res = 0;
    for (PetscInt i = 0; i < n; i++) { f[i] = z[i] - z[s - 1]; res = PetscMax(res, PetscAbsReal(f[i]) / sc); }
    if (n == 0 || res < 1e-14) break;
    for (PetscInt k = 0; k < n; k++) {
      PetscReal h = 1e-7 * (1 + PetscAbsReal(y[k]));
      for (PetscInt i = 0; i < n; i++) yp[i] = y[i];
      yp[k] += h;
      TemperaturesFromLog(mix, yp, Tp);
      PetscCall(MaxwellZeta(mix, Tp, zp, &sc));
      for (PetscInt i = 0; i < n; i++) J[i * n + k] = ((zp[i] - zp[s - 1]) - f[i]) / h;
    }
    PetscCall(ImmixDenseSolve(n, J, 1, f, dy, NULL, &sing));
    PetscCheck(!sing, PETSC_COMM_SELF, PETSC_ERR_CONV_FAILED, "Enskog closure: singular Jacobian of the HCS temperature ratios");
    for (PetscInt i = 0; i < n; i++) y[i] -= PetscMax(-2.0, PetscMin(2.0, dy[i]));
  }
  PetscCheck(n == 0 || res < 1e-12, PETSC_COMM_SELF, PETSC_ERR_CONV_FAILED, "Enskog closure: HCS equal cooling rates not reached (residual %g of the collision frequency)", (double)res);
  *zeta0 = z[s - 1];
  PetscFunctionReturn(0);
}

/*@C
   ImmixEnskogTransportClosedForm - the coefficients of ImmixEnskogTransport() from GHD's closed
   forms of the collision frequencies and a Newton solve of the Maxwellian HCS (EN.13)

   Not collective

   Input Parameter:
.  mix - the mixture after ImmixMixtureSetUp()

   Output Parameter:
.  c - the coefficients (agree with ImmixEnskogTransport() to rounding, tested)

   Notes:
   No bracket polynomials and no allocation: the route of the CFD closure.

.seealso: ImmixEnskogTransport(), ImmixEnskogClosureEvaluate()
@*/
PetscErrorCode ImmixEnskogTransportClosedForm(const ImmixMixture *mix, ImmixEnskogCoefficients *c)
{
  PetscReal y[NS] = {0}, T[NS], zeta0;
  Freq      F;

  PetscFunctionBegin;
  PetscCheck(mix->d == 3, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "Enskog transport: dimension d = %" PetscInt_FMT " not available (d = 3 only, as GHD's first Sonine forms here)", mix->d);
  for (PetscInt i = 0; i < mix->s; i++) PetscCheck(mix->x[i] > 0, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "Enskog transport: mole fraction x_%" PetscInt_FMT " = %g must be positive", i + 1, (double)mix->x[i]);
  PetscCall(MaxwellHCS(mix, y, T, &zeta0));
  FreqClosed(mix, T, &F);
  PetscCall(Assemble(mix, T, zeta0, &F, c));
  PetscCall(PetscSNPrintf(c->note, sizeof(c->note), "Enskog (GHD) first Sonine, closed forms, Maxwellian HCS, phi = %g; units n = T = m_s = sigma_s = 1, time 1/nu_HS", (double)mix->phi));
  PetscFunctionReturn(0);
}

/*@C
   ImmixEnskogClosureSetUp - the species of the CFD closure, in SI units

   Not collective

   Input Parameters:
+  s - number of solid species
.  sigma - diameters sigma_i [m]
.  rho_s - material densities rho_i [kg/m^3] (m_i = rho_i pi sigma_i^3/6)
-  alpha_upper - restitution coefficients alpha_ij, upper triangle row by row

   Output Parameter:
.  cl - the closure (one per thread)

.seealso: ImmixEnskogClosureEvaluate()
@*/
PetscErrorCode ImmixEnskogClosureSetUp(ImmixEnskogClosure *cl, PetscInt s, const PetscReal sigma[], const PetscReal rho_s[], const PetscReal alpha_upper[])
{
  PetscFunctionBegin;
  PetscCheck(s >= 1 && s <= IMMIX_MAXS, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "Enskog closure: number of species s = %" PetscInt_FMT " not allowed (1..%d)", s, IMMIX_MAXS);
  PetscCall(PetscMemzero(cl, sizeof(*cl)));
  cl->s = s;
  for (PetscInt i = 0, k = 0; i < s; i++) {
    PetscCheck(sigma[i] > 0 && PetscIsNormalReal(sigma[i]), PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "Enskog closure: diameter sigma_%" PetscInt_FMT " = %g m must be positive", i + 1, (double)sigma[i]);
    PetscCheck(rho_s[i] > 0 && PetscIsNormalReal(rho_s[i]), PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "Enskog closure: material density rho_%" PetscInt_FMT " = %g kg/m^3 must be positive", i + 1, (double)rho_s[i]);
    cl->sigma[i] = sigma[i];
    cl->mass[i]  = rho_s[i] * PETSC_PI / 6 * sigma[i] * sigma[i] * sigma[i];
    for (PetscInt j = i; j < s; j++, k++) {
      PetscCheck(alpha_upper[k] >= 0 && alpha_upper[k] <= 1, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "Enskog closure: restitution alpha_%" PetscInt_FMT "%" PetscInt_FMT " = %g outside [0, 1]", i + 1, j + 1, (double)alpha_upper[k]);
      cl->alpha[i][j] = cl->alpha[j][i] = alpha_upper[k];
    }
  }
  PetscFunctionReturn(0);
}

/* one cell: the reduced mixture of the species present (volume fraction > 0), the closed-form
   coefficients, SI units */
static PetscErrorCode ClosureCell(ImmixEnskogClosure *cl, const PetscReal phi[], PetscReal Tg, ImmixEnskogSI *o)
{
  ImmixMixture            mix;
  ImmixEnskogCoefficients c;
  PetscInt                idx[NS], s = 0;
  PetscReal               n = 0, ni[NS], phit = 0, T[NS], zeta0, y[NS], nu, ms, ss;
  Freq                    F;

  PetscFunctionBegin;
  PetscCall(PetscMemzero(o, sizeof(*o)));
  for (PetscInt i = 0; i < cl->s; i++) {
    PetscCheck(phi[i] >= 0 && PetscIsNormalReal(phi[i] + 1), PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "Enskog closure: volume fraction phi_%" PetscInt_FMT " = %g must be >= 0", i + 1, (double)phi[i]);
    if (phi[i] > 0) {
      idx[s] = i;
      ni[s]  = 6 * phi[i] / (PETSC_PI * PetscPowRealInt(cl->sigma[i], 3));
      n += ni[s];
      phit += phi[i];
      s++;
    }
  }
  if (s == 0) PetscFunctionReturn(0); /* no solids: everything zero */
  PetscCheck(Tg > 0 && PetscIsNormalReal(Tg), PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "Enskog closure: granular temperature T = %g J must be positive", (double)Tg);
  ms = cl->mass[idx[s - 1]];
  ss = cl->sigma[idx[s - 1]];
  mix.d = 3;
  mix.s = s;
  mix.rho = 0;
  for (PetscInt a = 0; a < s; a++) {
    mix.x[a]     = ni[a] / n;
    mix.m[a]     = cl->mass[idx[a]] / ms;
    mix.sigma[a] = cl->sigma[idx[a]] / ss;
    mix.rho += mix.x[a] * mix.m[a];
  }
  for (PetscInt a = 0; a < s; a++)
    for (PetscInt b = 0; b < s; b++) {
      mix.alpha[a][b]   = cl->alpha[idx[a]][idx[b]];
      mix.sigmaij[a][b] = 0.5 * (mix.sigma[a] + mix.sigma[b]);
      mix.mred[a][b]    = mix.m[a] / (mix.m[a] + mix.m[b]);
    }
  mix.phi = phit;
  mix.rdf[0] = 0; /* the default pair correlation of d = 3 (bmcsl, the chi_ij of GHD) */
  PetscCall(ImmixMixtureSetUpDense(&mix)); /* chi_ij and n sigma_s^3 */
  for (PetscInt a = 0; a < s - 1; a++) y[a] = (s == cl->s && cl->ywarm[a] != 0) ? cl->ywarm[a] : 0;
  PetscCall(MaxwellHCS(&mix, y, T, &zeta0));
  if (s == cl->s)
    for (PetscInt a = 0; a < s - 1; a++) cl->ywarm[a] = y[a];
  FreqClosed(&mix, T, &F);
  PetscCall(Assemble(&mix, T, zeta0, &F, &c));
  /* SI: p_unit = n T, nu_HS = n sigma_s^2 sqrt(2T/m_s) */
  nu       = n * ss * ss * PetscSqrtReal(2 * Tg / ms);
  o->p     = c.p * n * Tg;
  o->eta   = c.eta * n * Tg / nu;
  o->bulk  = c.bulk * n * Tg / nu;
  o->lambda = c.lambda * n * Tg / (ms * nu);
  o->zeta0 = c.zeta0 * nu;
  o->zetaU = c.zetaU;
  for (PetscInt a = 0; a < s; a++) {
    o->DT[idx[a]] = c.DT[a] * Tg / (ms * nu);
    o->T[idx[a]]  = c.T[a] * Tg;
  }
  PetscFunctionReturn(0);
}

/*@C
   ImmixEnskogClosureEvaluate - the Enskog (GHD, first Sonine) closure of ncell cells, SI units

   Not collective; thread-safe with one closure per thread

   Input Parameters:
+  cl - the closure (ImmixEnskogClosureSetUp()); keeps the last HCS as the next cell's warm start
.  ncell - number of cells
.  phi - volume fractions, cell-major phi[cell*s + i]
-  T - granular temperature per cell [J] (energy per particle)

   Output Parameter:
.  out - per cell: pressure [Pa], shear and bulk viscosity [Pa s], conductivity [1/(m s)],
         thermal diffusion D^T_i [m^2/s], partial temperatures [J], zeta0 [1/s], zeta_U

   Notes:
   No allocation per cell; species with phi_i = 0 in a cell are left out of that cell's
   mixture; a cell without solids gives zeros.

   Errors: PETSC_ERR_USER_INPUT for a negative phi_i or a non-positive T

.seealso: ImmixEnskogClosureSetUp(), ImmixEnskogTransportClosedForm()
@*/
PetscErrorCode ImmixEnskogClosureEvaluate(ImmixEnskogClosure *cl, PetscInt ncell, const PetscReal phi[], const PetscReal T[], ImmixEnskogSI out[])
{
  PetscFunctionBegin;
  for (PetscInt k = 0; k < ncell; k++) PetscCall(ClosureCell(cl, phi + k * cl->s, T[k], &out[k]));
  PetscFunctionReturn(0);
}
