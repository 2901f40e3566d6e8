/*
   s-species Navier-Stokes coefficients (src/transport/multi_*.c, docs/multicomponent.md
   M.6-M.15) against independent routes:
   - binary unchanged: s = 2 vs ImmixTransportComputeDirect (both cumulants), 400 random
     state points, every coefficient and partial to 1e-12 relative or 1e-14 absolute
   - species splitting 2 -> 3 and 3 -> 4 (mixture-level coefficients unchanged, halves equal)
   - permutation of the labels, s = 3, 4 (flux responses to random gradients; mass unit)
   - s = 1: single gas (eq. 4.16 and the binary code with equivalent species)
   - elastic limit: D^T = 0, Onsager symmetry of the diffusion matrix (M.16), barodiffusion
     and Dufour/pressure-energy coefficients from the diffusion matrix
   - ternary with one impurity (x_1 -> 0), both phases: finite-x values converge linearly
   - PETSc options: -mass_ksp_type gmres gives the same values; object reused over s
   - one solver for every s: at s = 2 both forms of one Solve bit for bit independent of the
     order they are read in; GetBinary = direct path; GetBinary refuses s = 3, x1 = 0
*/
#include <immix/multi.h>
#include <immix/transport.h>
#include "check.h"
#include <stdlib.h>
#include <string.h>

#include "multi_common.h"
#include <gsl/gsl_linalg.h>

/* relabel by perm (new i = old perm[i]); masses rescale to the new last species */
static ImmixMixture Permute(const ImmixMixture *o, const PetscInt perm[])
{
  PetscReal m[IMMIX_MAXS], x[IMMIX_MAXS], a[IMMIX_MAXS * (IMMIX_MAXS + 1) / 2];
  PetscInt  c = 0;
  for (PetscInt i = 0; i < o->s; i++) {
    m[i] = o->m[perm[i]];
    x[i] = o->x[perm[i]];
  }
  for (PetscInt i = 0; i < o->s; i++)
    for (PetscInt j = i; j < o->s; j++) a[c++] = o->alpha[perm[i]][perm[j]];
  return Species(o->d, o->s, m, x, a);
}


static ImmixTransportSolver tr;

static PetscErrorCode Solve(const ImmixMixture *mix, ImmixCumulant cum, ImmixMultiCoefficients *c)
{
  PetscFunctionBegin;
  PetscCall(ImmixTransportSolverSetCumulant(tr, cum));
  PetscCall(ImmixTransportSolverSolve(tr, mix));
  PetscCall(ImmixTransportSolverGetCoefficients(tr, c));
  PetscFunctionReturn(0);
}

/* ||A||_1 ||A^-1||_1 from GSL's explicit inverse: an independent route to ImmixDenseSolve's condition */
static PetscErrorCode ExplicitCondition(PetscInt n, const PetscReal A[], PetscReal *cond, PetscBool *singular)
{
  gsl_matrix      *M = gsl_matrix_alloc((size_t)n, (size_t)n), *Inv = gsl_matrix_alloc((size_t)n, (size_t)n);
  gsl_permutation *P = gsl_permutation_alloc((size_t)n);
  int              sg;
  PetscReal        na = 0, ni = 0;

  PetscFunctionBegin;
  for (PetscInt r = 0; r < n; r++)
    for (PetscInt c = 0; c < n; c++) gsl_matrix_set(M, (size_t)r, (size_t)c, A[r * n + c]);
  gsl_linalg_LU_decomp(M, P, &sg);
  *singular = gsl_linalg_LU_det(M, sg) == 0 ? PETSC_TRUE : PETSC_FALSE;
  if (!*singular) {
    gsl_linalg_LU_invert(M, P, Inv);
    for (PetscInt c = 0; c < n; c++) {
      PetscReal sa = 0, si = 0;
      for (PetscInt r = 0; r < n; r++) {
        sa += PetscAbsReal(A[r * n + c]);
        si += PetscAbsReal(gsl_matrix_get(Inv, (size_t)r, (size_t)c));
      }
      na = PetscMax(na, sa);
      ni = PetscMax(ni, si);
    }
  }
  *cond = *singular ? IMMIX_INF : na * ni;
  gsl_permutation_free(P);
  gsl_matrix_free(Inv);
  gsl_matrix_free(M);
  PetscFunctionReturn(0);
}

static PetscErrorCode BinaryUnchanged(void)
{
  Acc         acc[2][13];
  const char *names[13] = {"D = mu D_11 = -D_21", "Dp = Dp_1 = -Dp_2", "D' = DT_1 = -DT_2", "eta_1, eta_2", "eta", "D'' = Dpp_1 and partials D''_i = Dpp_i1 (normwise)", "partial L_i (normwise over i)", "partial kappa_i (normwise over i)", "status (mass, visc, heat) identical", "L", "kappa", "1-norm condition of ImmixDenseSolve = ||A||_1 ||A^-1||_1 from the explicit inverse (GSL LU_invert)", "residual ||A x - b||_1 <= 1e-13 cond ||b||_1 on the assembled systems"};
  int         n[2] = {0, 0};
  ImmixMultiSystems sys;

  PetscFunctionBegin;
  PetscCall(PetscMemzero(acc, sizeof(acc)));
  PetscCall(ImmixMultiSystemsCreate(2, &sys));
  for (int k = 0; k < 400; k++) {
    ImmixMixture mix = RandomBinary();
    for (int c = 0; c < 2; c++) {
      ImmixCumulant          cum = c ? IMMIX_CUMULANT_EXACT : IMMIX_CUMULANT_GAUSSIAN;
      ImmixTransport         b;
      ImmixMultiCoefficients m;
      Acc                   *a = acc[c];
      PetscCall(ImmixTransportComputeDirect(&mix, cum, &b));
      PetscCall(Solve(&mix, cum, &m));
      n[c]++;
      if (b.mass_status != m.mass_status || b.visc_status != m.visc_status || b.heat_status != m.heat_status) a[8].nonfinite++;
      a[8].n++;
      if (c == 0) { /* the estimator against the binary module's exact 1-norm condition of the same matrices */
        PetscReal  *A[3] = {sys.mass, sys.visc, sys.heat}, *y[3] = {sys.massY, sys.viscY, sys.heatY0}, x1[6], ce, cx;
        PetscInt    nn[3];
        PetscBool   s1, s2;
        PetscCall(ImmixMultiAssemble(&mix, cum, &sys));
        nn[0] = sys.nm, nn[1] = sys.nv, nn[2] = sys.nh;
        for (int q = 0; q < 3; q++) {
          if (q == 2 && !sys.heat_defined) continue;
          PetscCall(ImmixDenseSolve(nn[q], A[q], 1, y[q], x1, &ce, &s1));
          PetscCall(ExplicitCondition(nn[q], A[q], &cx, &s2));
          a[11].n++;
          if (s1 != s2 || !(PetscAbsReal(ce - cx) <= 1e-10 * cx)) a[11].nonfinite++;
          {
            PetscReal res = 0, nb = 0;
            for (PetscInt r = 0; r < nn[q]; r++) {
              PetscReal ax = 0;
              for (PetscInt c = 0; c < nn[q]; c++) ax += A[q][r * nn[q] + c] * x1[c];
              res += PetscAbsReal(ax - y[q][r]);
              nb += PetscAbsReal(y[q][r]);
            }
            AccAdd(&a[12], res, 0, 0, 1e-13 * ce * nb);
          }
        }
      }
      if (!b.mass_status && !m.mass_status) {
        AccAdd(&a[0], mix.mu * m.D[0][0], b.D, 1e-12, 1e-14);
        AccAdd(&a[0], -m.D[1][0], b.D, 1e-12, 1e-14);
        AccAdd(&a[1], m.Dp[0], b.Dp, 1e-12, 1e-14);
        AccAdd(&a[1], -m.Dp[1], b.Dp, 1e-12, 1e-14);
        AccAdd(&a[2], m.DT[0], b.Dprime, 1e-12, 1e-14);
        AccAdd(&a[2], -m.DT[1], b.Dprime, 1e-12, 1e-14);
      }
      if (!b.visc_status && !m.visc_status) {
        AccAdd(&a[3], m.eta_i[0], b.eta1, 1e-12, 1e-14);
        AccAdd(&a[3], m.eta_i[1], b.eta2, 1e-12, 1e-14);
        AccAdd(&a[4], m.eta, b.eta, 1e-12, 1e-14);
      }
      if (!b.heat_status && !m.heat_status) {
        /* partials of a species with x_i -> 0 are O(x_i) and carry the absolute (normwise)
           accuracy of the coupled heat solve: tolerance 1e-12 of the block's largest entry */
        double sD = PetscMax(fabs(b.Dpp1), fabs(b.Dpp2)), sL = PetscMax(fabs(b.L1), fabs(b.L2)), sk = PetscMax(fabs(b.kappa1), fabs(b.kappa2));
        AccAdd(&a[5], m.Dpp_i[0][0], b.Dpp1, 1e-12, 1e-14 + 1e-12 * sD);
        AccAdd(&a[5], m.Dpp_i[1][0], b.Dpp2, 1e-12, 1e-14 + 1e-12 * sD);
        AccAdd(&a[5], m.Dpp[0], b.Dpp, 1e-12, 1e-14);
        AccAdd(&a[6], m.L_i[0], b.L1, 1e-12, 1e-14 + 1e-12 * sL);
        AccAdd(&a[6], m.L_i[1], b.L2, 1e-12, 1e-14 + 1e-12 * sL);
        AccAdd(&a[9], m.L, b.L, 1e-12, 1e-14);
        AccAdd(&a[7], m.kappa_i[0], b.kappa1, 1e-12, 1e-14 + 1e-12 * sk);
        AccAdd(&a[7], m.kappa_i[1], b.kappa2, 1e-12, 1e-14 + 1e-12 * sk);
        AccAdd(&a[10], m.kappa, b.kappa, 1e-12, 1e-14);
      }
    }
  }
  for (int c = 0; c < 2; c++)
    for (int q = 0; q < 13; q++) {
      if (c == 1 && q >= 11) continue;
      char nm[200];
      snprintf(nm, sizeof nm, "binary unchanged, 400 random points, %s cumulant: %s", c ? "exact" : "Gaussian", names[q]);
      AccCheck(nm, &acc[c][q]);
    }
  PetscCall(ImmixMultiSystemsDestroy(&sys));
  PetscFunctionReturn(0);
}


/* flux responses of the mass and heat fluxes to a fraction-gradient vector G (sum 0, all
   s species): J_i = -sum_{j<s} (m_i m_j n/rho) D_ij G_j, Q_i = -T^2 sum_{j<s} D''_ij G_j */
static void Responses(const ImmixMixture *mix, const ImmixMultiCoefficients *c, const PetscReal G[], PetscReal J[], PetscReal Q[])
{
  for (PetscInt i = 0; i < mix->s; i++) {
    J[i] = Q[i] = 0;
    for (PetscInt j = 0; j + 1 < mix->s; j++) {
      J[i] -= mix->m[i] * mix->m[j] / mix->rho * c->D[i][j] * G[j];
      Q[i] -= c->Dpp_i[i][j] * G[j];
    }
  }
}

static PetscErrorCode Splitting(void)
{
  Acc acc[8];

  PetscFunctionBegin;
  PetscCall(PetscMemzero(acc, sizeof(acc)));
  for (int t = 0; t < 48; t++) {
    PetscInt               so = 2 + t % 2, last = (t % 6 == 5), k = last ? so - 1 : (PetscInt)(Rand() * (so - 1));
    ImmixMixture           o = RandomMixture(so, 2 + t % 3), n;
    PetscReal              f = t % 4 < 2 ? 0.5 : Uniform(0.1, 0.9);
    ImmixMultiCoefficients co, cn;
    ImmixCumulant          cum = t % 3 == 2 ? IMMIX_CUMULANT_EXACT : IMMIX_CUMULANT_GAUSSIAN;
    n = Split(&o, k, f);
    PetscCall(Solve(&o, cum, &co));
    PetscCall(Solve(&n, cum, &cn));
    if (co.heat_status || cn.heat_status) continue; /* exact cumulant without steady fourth moments */
    AccAdd(&acc[0], cn.lambda, co.lambda, 1e-12, 1e-14);
    AccAdd(&acc[0], cn.eta, co.eta, 1e-12, 1e-14);
    AccAdd(&acc[0], cn.L, co.L, 1e-12, 1e-14);
    AccAdd(&acc[0], cn.kappa, co.kappa, 1e-12, 1e-14);
    for (PetscInt i = 0; i < so; i++) { /* gradient-convention-free partials */
      PetscInt  in = i <= k ? i : i + 1;
      PetscReal vo[5] = {co.eta_i[i], co.L_i[i], co.kappa_i[i], co.Dp[i], co.DT[i]};
      PetscReal vn[5] = {cn.eta_i[in], cn.L_i[in], cn.kappa_i[in], cn.Dp[in], cn.DT[in]};
      if (i == k) {
        PetscReal v2[5] = {cn.eta_i[k + 1], cn.L_i[k + 1], cn.kappa_i[k + 1], cn.Dp[k + 1], cn.DT[k + 1]};
        for (int q = 0; q < 5; q++) {
          AccAdd(&acc[1], vn[q] + v2[q], vo[q], 1e-12, 1e-14);
          if (f == 0.5) AccAdd(&acc[2], vn[q], v2[q], 1e-12, 1e-14);
        }
      } else
        for (int q = 0; q < 5; q++) AccAdd(&acc[1], vn[q], vo[q], 1e-12, 1e-14);
    }
    if (!last) { /* diffusion and Dufour: responses to each original gradient */
      for (PetscInt j = 0; j + 1 < so; j++) {
        PetscReal G[IMMIX_MAXS] = {0}, Gn[IMMIX_MAXS] = {0}, Jo[IMMIX_MAXS], Qo[IMMIX_MAXS], Jn[IMMIX_MAXS], Qn[IMMIX_MAXS], qo = 0, qn = 0;
        G[j] = 1;
        G[so - 1] = -1;
        for (PetscInt i = 0; i < so; i++) {
          PetscInt in = i <= k ? i : i + 1;
          if (i == k) {
            Gn[k]     = f * G[k];
            Gn[k + 1] = (1 - f) * G[k];
          } else Gn[in] = G[i];
        }
        Responses(&o, &co, G, Jo, Qo);
        Responses(&n, &cn, Gn, Jn, Qn);
        for (PetscInt i = 0; i < so; i++) {
          PetscInt in = i <= k ? i : i + 1;
          AccAdd(&acc[3], i == k ? Jn[k] + Jn[k + 1] : Jn[in], Jo[i], 1e-12, 1e-14);
          AccAdd(&acc[4], i == k ? Qn[k] + Qn[k + 1] : Qn[in], Qo[i], 1e-12, 1e-14);
          qo += Qo[i];
        }
        for (PetscInt i = 0; i <= so; i++) qn += Qn[i];
        AccAdd(&acc[5], qn, qo, 1e-12, 1e-14);
      }
      if (f == 0.5) { /* the halves diffuse alike: D_{k,j} = D_{k+1,j} (j != k, k+1), D_kk = D_{k+1,k+1}, D_{k,k+1} = D_{k+1,k} */
        for (PetscInt j = 0; j + 1 < n.s; j++)
          if (j != k && j != k + 1) {
            AccAdd(&acc[6], cn.D[k][j], cn.D[k + 1][j], 1e-12, 1e-14);
            AccAdd(&acc[6], cn.Dpp_i[k][j], cn.Dpp_i[k + 1][j], 1e-12, 1e-14);
          }
        if (k + 1 < n.s - 1) {
          AccAdd(&acc[6], cn.D[k][k], cn.D[k + 1][k + 1], 1e-12, 1e-14);
          AccAdd(&acc[6], cn.D[k][k + 1], cn.D[k + 1][k], 1e-12, 1e-14);
          AccAdd(&acc[6], cn.Dpp_i[k][k], cn.Dpp_i[k + 1][k + 1], 1e-12, 1e-14);
        }
      }
    }
  }
  AccCheck("splitting 2->3, 3->4 (48 mixtures, both cumulants, also the last species): lambda, eta, L, kappa unchanged", &acc[0]);
  AccCheck("splitting: eta_i, L_i, kappa_i, Dp_i, DT_i of the others unchanged, the halves sum to the original", &acc[1]);
  AccCheck("splitting into equal halves: eta_i, L_i, kappa_i, Dp_i, DT_i of the halves identical", &acc[2]);
  AccCheck("splitting: mass-flux response to every original grad x_j unchanged (halves sum)", &acc[3]);
  AccCheck("splitting: partial heat-flux response to every grad x_j unchanged (halves sum)", &acc[4]);
  AccCheck("splitting: Dufour (total heat-flux response) unchanged", &acc[5]);
  AccCheck("splitting into equal halves: D_ij, D''_ij of the halves identical", &acc[6]);
  PetscFunctionReturn(0);
}

/* the largest mixture, s = 16 (systems 255, 16, 272): species 1 of a 15-species mixture split in two */
static PetscErrorCode Largest(void)
{
  ImmixMixture           o = RandomMixture(IMMIX_MAXS - 1, 3), n = Split(&o, 0, 0.5);
  ImmixMultiCoefficients co, cn;
  Acc                    acc = {0};

  PetscFunctionBegin;
  PetscCall(Solve(&o, IMMIX_CUMULANT_GAUSSIAN, &co));
  PetscCall(Solve(&n, IMMIX_CUMULANT_GAUSSIAN, &cn));
  AccAdd(&acc, cn.lambda, co.lambda, 1e-11, 1e-14);
  AccAdd(&acc, cn.eta, co.eta, 1e-11, 1e-14);
  AccAdd(&acc, cn.L, co.L, 1e-11, 1e-14);
  AccAdd(&acc, cn.kappa, co.kappa, 1e-11, 1e-14);
  AccAdd(&acc, cn.Dp[0] + cn.Dp[1], co.Dp[0], 1e-11, 1e-14);
  AccAdd(&acc, cn.kappa_i[0], cn.kappa_i[1], 1e-11, 1e-14);
  for (PetscInt i = 1; i < o.s; i++) AccAdd(&acc, cn.eta_i[i + 1], co.eta_i[i], 1e-11, 1e-14);
  AccCheck("s = 15 -> 16 (the largest mixture: systems 255, 16, 272): lambda, eta, L, kappa, Dp, partials unchanged, halves identical (1e-11)", &acc);
  CheckTrue("s = 16: every status ok", !cn.mass_status && !cn.visc_status && !cn.heat_status);
  PetscFunctionReturn(0);
}

static PetscErrorCode Permutations(void)
{
  Acc acc[5];

  PetscFunctionBegin;
  PetscCall(PetscMemzero(acc, sizeof(acc)));
  for (int t = 0; t < 40; t++) {
    PetscInt               s = 3 + t % 2, perm[IMMIX_MAXS];
    ImmixMixture           o = RandomMixture(s, 2 + t % 3), n;
    ImmixMultiCoefficients co, cn;
    PetscReal              c, G[IMMIX_MAXS], Gn[IMMIX_MAXS], Jo[IMMIX_MAXS], Qo[IMMIX_MAXS], Jn[IMMIX_MAXS], Qn[IMMIX_MAXS], sum = 0;
    for (PetscInt i = 0; i < s; i++) perm[i] = i;
    for (PetscInt i = s - 1; i > 0; i--) {
      PetscInt j = (PetscInt)(Rand() * (i + 1)), tmp = perm[i];
      perm[i] = perm[j];
      perm[j] = tmp;
    }
    if (t % 5 == 4) { /* one impurity (x = 0, disordered phase for these masses), anywhere after relabelling */
      PetscInt  z  = (PetscInt)(Rand() * s);
      PetscReal xz = o.x[z];
      for (PetscInt i = 0; i < s; i++) o.x[i] = i == z ? 0 : o.x[i] / (1 - xz);
      o.m[z] = o.m[s - 1] * Uniform(0.5, 2);
      PetscCall(ImmixMixtureSetUp(&o));
    }
    n = Permute(&o, perm);
    c = o.m[perm[s - 1]]; /* new mass unit in old units: a quantity ~ 1/m is multiplied by c */
    PetscCall(Solve(&o, IMMIX_CUMULANT_GAUSSIAN, &co));
    PetscCall(Solve(&n, IMMIX_CUMULANT_GAUSSIAN, &cn));
    AccAdd(&acc[0], cn.lambda, co.lambda, 1e-12, 1e-14);
    AccAdd(&acc[0], cn.eta, co.eta, 1e-12, 1e-14);
    AccAdd(&acc[0], cn.L, c * co.L, 1e-12, 1e-14);
    AccAdd(&acc[0], cn.kappa, c * co.kappa, 1e-12, 1e-14);
    for (PetscInt i = 0; i < s; i++) {
      AccAdd(&acc[1], cn.eta_i[i], co.eta_i[perm[i]], 1e-12, 1e-14);
      AccAdd(&acc[1], cn.L_i[i], c * co.L_i[perm[i]], 1e-12, 1e-14);
      AccAdd(&acc[1], cn.kappa_i[i], c * co.kappa_i[perm[i]], 1e-12, 1e-14);
      AccAdd(&acc[2], n.rho * cn.Dp[i], o.rho * co.Dp[perm[i]], 1e-12, 1e-14); /* rho Dp_i: mass flux per grad p */
      AccAdd(&acc[2], n.rho * cn.DT[i], o.rho * co.DT[perm[i]], 1e-12, 1e-14);
    }
    for (PetscInt i = 0; i < s; i++) {
      G[i] = Uniform(-1, 1);
      sum += G[i];
    }
    for (PetscInt i = 0; i < s; i++) G[i] -= sum / s;
    for (PetscInt i = 0; i < s; i++) Gn[i] = G[perm[i]];
    Responses(&o, &co, G, Jo, Qo);
    Responses(&n, &cn, Gn, Jn, Qn);
    if (co.heat_status != cn.heat_status || co.mass_status != cn.mass_status) acc[0].nonfinite++;
    for (PetscInt i = 0; i < s; i++) {
      AccAdd(&acc[3], Jn[i], Jo[perm[i]], 1e-12, 1e-14);
      if (!co.heat_status) AccAdd(&acc[4], Qn[i], c * Qo[perm[i]], 1e-12, 1e-14); /* an ordered impurity: heat diverges in both */
    }
  }
  AccCheck("permutation of labels s = 3, 4 (40 mixtures, 8 with an impurity x_i = 0, mass unit rescaled): lambda, eta, L, kappa", &acc[0]);
  AccCheck("permutation: partial eta_i, L_i, kappa_i follow the labels", &acc[1]);
  AccCheck("permutation: pressure and thermal diffusion rho Dp_i, rho DT_i follow the labels", &acc[2]);
  AccCheck("permutation: mass-flux response to a random fraction gradient (all D_ij) follows the labels", &acc[3]);
  AccCheck("permutation: partial heat-flux response to a random fraction gradient (all D''_ij) follows the labels", &acc[4]);
  PetscFunctionReturn(0);
}

static PetscErrorCode SingleGas(void)
{
  PetscFunctionBegin;
  for (PetscInt d = 2; d <= 5; d++)
    for (int c = 0; c < 2; c++) {
      PetscReal              m[1] = {1}, x[1] = {1}, a[1] = {0.3 + 0.1 * d}, mb[2] = {1, 1}, xb[2] = {0.3, 0.7}, ab[3];
      ImmixMixture           one = Species(d, 1, m, x, a), two;
      ImmixMultiCoefficients m1;
      ImmixTransport         b;
      ImmixCumulant          cum = c ? IMMIX_CUMULANT_EXACT : IMMIX_CUMULANT_GAUSSIAN;
      char                   nm[200];
      ab[0] = ab[1] = ab[2] = a[0];
      two = Species(d, 2, mb, xb, ab);
      PetscCall(Solve(&one, cum, &m1));
      PetscCall(ImmixTransportComputeDirect(&two, cum, &b));
      snprintf(nm, sizeof nm, "s = 1, d = %d, %s: eta = eq. 4.16", (int)d, c ? "exact" : "Gaussian");
      CheckClose(nm, m1.eta, ImmixTransportEtaDis(&two), 1e-12, 0);
      snprintf(nm, sizeof nm, "s = 1, d = %d, %s: kappa = binary with equivalent species", (int)d, c ? "exact" : "Gaussian");
      CheckClose(nm, m1.kappa, b.kappa, 1e-12, 0);
      snprintf(nm, sizeof nm, "s = 1, d = %d, %s: L = binary with equivalent species", (int)d, c ? "exact" : "Gaussian");
      CheckClose(nm, m1.L, b.L, 1e-12, 1e-15);
      if (!c) { /* closed forms of the single gas (Gaussian cumulant): eqs. 4.21, 4.22 with chi22 of eq. 4.23 */
        double al = a[0], lam = -(1 - al * al) / (2.0 * d), chi = -(1 + al) / (4.0 * d * (d + 2)) * ((d + 8) * al - 5.0 * d - 4);
        double den = (lam + chi) * (2.5 * lam + chi) + 0.5 * lam * lam;
        snprintf(nm, sizeof nm, "s = 1, d = %d: L = eq. 4.21", (int)d);
        CheckClose(nm, m1.L, -0.5 * (d + 2) * lam / den, 1e-12, 1e-15);
        snprintf(nm, sizeof nm, "s = 1, d = %d: kappa = eq. 4.22", (int)d);
        CheckClose(nm, m1.kappa, 0.5 * (d + 2) * (2.5 * lam + chi) / den, 1e-12, 0);
      }
      snprintf(nm, sizeof nm, "s = 1, d = %d, %s: statuses ok, Dp = DT = 0", (int)d, c ? "exact" : "Gaussian");
      CheckTrue(nm, !m1.mass_status && !m1.visc_status && !m1.heat_status && m1.Dp[0] == 0 && m1.DT[0] == 0);
    }
  PetscFunctionReturn(0);
}

/* elastic: Onsager reciprocity (M.16), no thermal diffusion, barodiffusion and the
   reduced heat flux q - (d+2)/2 T sum_i j_i/m_i without grad x and grad p terms */
static PetscErrorCode Elastic(void)
{
  Acc acc[5];

  PetscFunctionBegin;
  PetscCall(PetscMemzero(acc, sizeof(acc)));
  for (int t = 0; t < 24; t++) {
    PetscInt               s = 2 + t % 4, r = s - 1;
    ImmixMixture           mix = RandomMixture(s, 2 + t % 3);
    ImmixMultiCoefficients c;
    PetscReal              G[IMMIX_MAXS][IMMIX_MAXS], A[IMMIX_MAXS][IMMIX_MAXS], GA[IMMIX_MAXS][IMMIX_MAXS], big = 0, d = (PetscReal)mix.d, Dscale = 0;
    for (PetscInt i = 0; i < s; i++)
      for (PetscInt j = 0; j < s; j++) mix.alpha[i][j] = 1;
    PetscCall(ImmixMixtureSetUp(&mix));
    PetscCall(Solve(&mix, t % 2 ? IMMIX_CUMULANT_EXACT : IMMIX_CUMULANT_GAUSSIAN, &c));
    AccAdd(&acc[0], c.lambda, 0, 0, 1e-14);
    for (PetscInt i = 0; i < s; i++)
      for (PetscInt j = 0; j < r; j++) Dscale = PetscMax(Dscale, PetscAbsReal(mix.m[i] * mix.m[j] * c.D[i][j]));
    for (PetscInt i = 0; i < s; i++) AccAdd(&acc[0], c.DT[i] * mix.rho, 0, 0, 1e-13 * Dscale);
    /* Onsager: G A symmetric, A_il = m_i m_l D_il, G_kl = delta_kl/(m_k x_k) + 1/(m_s x_s) (i, k, l < s) */
    for (PetscInt k = 0; k < r; k++)
      for (PetscInt l = 0; l < r; l++) {
        G[k][l] = (k == l ? 1 / (mix.m[k] * mix.x[k]) : 0) + 1 / (mix.m[s - 1] * mix.x[s - 1]);
        A[k][l] = mix.m[k] * mix.m[l] * c.D[k][l];
      }
    for (PetscInt k = 0; k < r; k++)
      for (PetscInt l = 0; l < r; l++) {
        GA[k][l] = 0;
        for (PetscInt q = 0; q < r; q++) GA[k][l] += G[k][q] * A[q][l];
        big = PetscMax(big, PetscAbsReal(GA[k][l]));
      }
    for (PetscInt k = 0; k < r; k++)
      for (PetscInt l = k + 1; l < r; l++) AccAdd(&acc[1], GA[k][l], GA[l][k], 0, 1e-12 * big);
    /* barodiffusion: (rho/p) Dp_i = sum_j (m_i m_j n/rho) D_ij x_j (1 - m_j/rho) */
    for (PetscInt i = 0; i < s; i++) {
      PetscReal want = 0;
      for (PetscInt j = 0; j < r; j++) want += mix.m[i] * mix.m[j] / mix.rho * c.D[i][j] * mix.x[j] * (1 - mix.m[j] / mix.rho);
      AccAdd(&acc[2], mix.rho * c.Dp[i], want, 1e-11, 1e-13 * Dscale);
    }
    /* Dufour: D''_j = (d+2)/2 (m_j/rho) sum_i D_ij;  L = (d+2)/2 sum_i (rho/m_i) Dp_i */
    for (PetscInt j = 0; j < r; j++) {
      PetscReal want = 0;
      for (PetscInt i = 0; i < s; i++) want += 0.5 * (d + 2) * mix.m[j] / mix.rho * c.D[i][j];
      AccAdd(&acc[3], c.Dpp[j], want, 1e-11, 1e-13 * Dscale);
    }
    {
      PetscReal want = 0;
      for (PetscInt i = 0; i < s; i++) want += 0.5 * (d + 2) * mix.rho / mix.m[i] * c.Dp[i];
      AccAdd(&acc[4], c.L, want, 1e-11, 1e-13 * Dscale);
    }
  }
  AccCheck("elastic s = 2..5 (24 mixtures): lambda = 0, no thermal diffusion DT_i = 0", &acc[0]);
  AccCheck("elastic: Onsager reciprocity, G A symmetric (A_il = m_i m_l D_il, G_kl = delta_kl/(m_k x_k) + 1/(m_s x_s))", &acc[1]);
  AccCheck("elastic: barodiffusion (rho/p) Dp_i = sum_j (m_i m_j n/rho) D_ij x_j (1 - m_j/rho)", &acc[2]);
  AccCheck("elastic: Dufour D''_j = (d+2)/2 (m_j/rho) sum_i D_ij (reduced heat flux has no grad x)", &acc[3]);
  AccCheck("elastic: L = (d+2)/2 sum_i (rho/m_i) Dp_i (reduced heat flux has no grad p)", &acc[4]);
  PetscFunctionReturn(0);
}

/* binary impurity x1 = 0 exactly against the tracer closed forms of sect. 4 */
static PetscErrorCode BinaryImpurity(void)
{
  const double mus[] = {0.5, 3.0, 30.0}; /* d = 3, alpha = 0.8: ordered above mu_+ = 18.05 */

  PetscFunctionBegin;
  for (int k = 0; k < 3; k++) {
    PetscReal              m[2] = {mus[k], 1}, x[2] = {0, 1}, a[3] = {0.8, 0.8, 0.8};
    ImmixMixture           mix  = Species(3, 2, m, x, a);
    ImmixTransport         t;
    ImmixMultiCoefficients c;
    char                   nm[200];
    PetscCall(ImmixTransportTracer(&mix, 1e-6, &t));
    PetscCall(Solve(&mix, IMMIX_CUMULANT_GAUSSIAN, &c));
    snprintf(nm, sizeof nm, "binary impurity x1 = 0, mu = %g (%s): D = mu D_11 = eq. 4.4/4.13", mus[k], t.ordered ? "ordered" : "disordered");
    CheckClose(nm, mix.mu * c.D[0][0], t.D, 1e-10, 0);
    snprintf(nm, sizeof nm, "binary impurity x1 = 0, mu = %g: Dp_1, DT_1 = 0 or eqs. 4.14-4.15", mus[k]);
    CheckClose(nm, PetscAbsReal(c.Dp[0] - t.Dp) + PetscAbsReal(c.DT[0] - t.Dprime), 0, 0, 1e-10 * (1 + PetscAbsReal(t.Dp)));
    snprintf(nm, sizeof nm, "binary impurity x1 = 0, mu = %g: eta_1, eta_2 = eqs. 4.16-4.18", mus[k]);
    CheckClose(nm, PetscAbsReal(c.eta_i[0] - t.eta1) + PetscAbsReal(c.eta_i[1] - t.eta2), 0, 0, 1e-10 * t.eta2);
    if (!t.ordered) {
      snprintf(nm, sizeof nm, "binary impurity x1 = 0, mu = %g: L, kappa = eqs. 4.21, 4.22", mus[k]);
      CheckClose(nm, PetscAbsReal(c.L - t.L) + PetscAbsReal(c.kappa - t.kappa), 0, 0, 1e-10 * t.kappa);
      snprintf(nm, sizeof nm, "binary impurity x1 = 0, mu = %g: D''_1, D''_2 = eq. 4.24, corrected 4.25", mus[k]);
      CheckClose(nm, PetscAbsReal(c.Dpp_i[0][0] - t.Dpp1) + PetscAbsReal(c.Dpp_i[1][0] - t.Dpp2), 0, 0, 1e-10 * (PetscAbsReal(t.Dpp1) + PetscAbsReal(t.Dpp2)));
    } else {
      snprintf(nm, sizeof nm, "binary impurity x1 = 0, mu = %g: heat coefficients diverge (status, inf)", mus[k]);
      CheckTrue(nm, c.heat_status == IMMIX_COEF_DIVERGES && PetscIsInfReal(c.kappa) && c.mass_status == IMMIX_COEF_OK);
    }
  }
  PetscFunctionReturn(0);
}

/* ternary gas (2, 3) with impurity 1: finite-x values converge linearly to the x_1 = 0 values */
static PetscErrorCode TracerContinuity(void)
{
  const double m1s[] = {2.0, 60.0};

  PetscFunctionBegin;
  for (int k = 0; k < 2; k++) {
    PetscReal              m[3] = {m1s[k], 2.0, 1.0}, x0[3] = {0, 0.4, 0.6}, a[6] = {0.9, 0.8, 0.8, 0.7, 0.75, 0.8};
    ImmixMixture           mix0 = Species(3, 3, m, x0, a);
    ImmixMultiCoefficients c0, ce[3];
    ImmixMultiHCS          h0;
    double                 eps[3] = {1e-6, 1e-7, 1e-8};
    PetscBool              ordered;
    PetscCall(Solve(&mix0, IMMIX_CUMULANT_GAUSSIAN, &c0));
    PetscCall(ImmixTransportSolverGetHCS(tr, &h0));
    ordered = h0.ordered[0];
    for (int e = 0; e < 3; e++) {
      PetscReal    x[3] = {eps[e], 0.4 * (1 - eps[e]), 0.6 * (1 - eps[e])};
      ImmixMixture mix  = Species(3, 3, m, x, a);
      PetscCall(Solve(&mix, IMMIX_CUMULANT_GAUSSIAN, &ce[e]));
    }
    {
      char        nm[240];
      const int   nq = ordered ? 7 : 14;
      const char *qn[14] = {"D_11", "D_21", "D_22", "Dp_1", "DT_2", "eta", "eta_1", "D_32", "Dp_2", "L", "kappa", "D''_1", "D''_2", "kappa_2"};
#define QV(c) {(c).D[0][0], (c).D[1][0], (c).D[1][1], (c).Dp[0], (c).DT[1], (c).eta, (c).eta_i[0], (c).D[2][1], (c).Dp[1], (c).L, (c).kappa, (c).Dpp[0], (c).Dpp[1], (c).kappa_i[1]}
      double v0[14] = QV(c0), v[3][14] = {QV(ce[0]), QV(ce[1]), QV(ce[2])};
#undef QV
      for (int q = 0; q < nq; q++) {
        double err[3], order, scale = PetscMax(1e-300, fabs(v0[q]));
        for (int e = 0; e < 3; e++) err[e] = fabs(v[e][q] - v0[q]);
        order = log10(err[1] / err[2]);
        snprintf(nm, sizeof nm, "ternary impurity (%s, m1 = %g): %s(x1) -> %s(0) linearly, order %.4f, %.4f (%s err at 1e-8: %.2e)", ordered ? "ordered" : "disordered", m1s[k], qn[q], qn[q], log10(err[0] / err[1]), order, v0[q] == 0 ? "abs." : "rel.", v0[q] == 0 ? err[2] : err[2] / scale);
        if (err[1] <= 1e-13 * scale) CheckTrue(nm, err[2] <= 1e-13 * scale); /* independent of x1 */
        else CheckTrue(nm, isfinite(v0[q]) && fabs(order - 1) < 0.02 && fabs(log10(err[0] / err[1]) - 1) < 0.1);
      }
      snprintf(nm, sizeof nm, "ternary impurity m1 = %g: phase %s, statuses at x1 = 0 (heat %s)", m1s[k], k ? "ordered" : "disordered", ordered ? "diverges" : "ok");
      CheckTrue(nm, ordered == (k == 1) && !c0.mass_status && !c0.visc_status && c0.heat_status == (ordered ? IMMIX_COEF_DIVERGES : IMMIX_COEF_OK) && !ce[2].heat_status);
      if (ordered) { /* D''_j ~ 1/x1^2, L, kappa ~ 1/x1 */
        snprintf(nm, sizeof nm, "ternary ordered impurity: x1^2 D''_1 and x1 L_1, x1 kappa_1 approach finite limits (ratios %.4f %.4f %.4f)", eps[1] * eps[1] * ce[1].Dpp[0] / (eps[2] * eps[2] * ce[2].Dpp[0]), eps[1] * ce[1].L_i[0] / (eps[2] * ce[2].L_i[0]), eps[1] * ce[1].kappa_i[0] / (eps[2] * ce[2].kappa_i[0]));
        CheckTrue(nm, fabs(eps[1] * eps[1] * ce[1].Dpp[0] / (eps[2] * eps[2] * ce[2].Dpp[0]) - 1) < 1e-3 && fabs(eps[1] * ce[1].L_i[0] / (eps[2] * ce[2].L_i[0]) - 1) < 1e-3 && fabs(eps[1] * ce[1].kappa_i[0] / (eps[2] * ce[2].kappa_i[0]) - 1) < 1e-3);
      }
    }
  }
  PetscFunctionReturn(0);
}

/* KSP options through the prefixes; the object reused over changing s */
static PetscErrorCode Options(void)
{
  ImmixTransportSolver    alt;
  ImmixMultiCoefficients a, b, c;
  ImmixMixture           mix = RandomMixture(3, 3), m4 = RandomMixture(4, 2);
  double                 dev = 0;

  PetscFunctionBegin;
  PetscCall(PetscOptionsSetValue(NULL, "-alt_mass_ksp_type", "gmres"));
  PetscCall(PetscOptionsSetValue(NULL, "-alt_mass_pc_type", "jacobi"));
  PetscCall(PetscOptionsSetValue(NULL, "-alt_mass_ksp_rtol", "1e-14"));
  PetscCall(PetscOptionsSetValue(NULL, "-alt_heat_ksp_type", "gmres"));
  PetscCall(PetscOptionsSetValue(NULL, "-alt_heat_pc_type", "none"));
  PetscCall(PetscOptionsSetValue(NULL, "-alt_heat_ksp_rtol", "1e-14"));
  PetscCall(PetscOptionsSetValue(NULL, "-alt_hcs_cumulant", "exact"));
  PetscCall(ImmixTransportSolverCreate(PETSC_COMM_SELF, &alt));
  PetscCall(ImmixTransportSolverSetOptionsPrefix(alt, "alt_"));
  PetscCall(ImmixTransportSolverSetFromOptions(alt));
  PetscCall(ImmixTransportSolverSolve(alt, &mix));
  PetscCall(ImmixTransportSolverGetCoefficients(alt, &a));
  PetscCall(ImmixTransportSolverView(alt, PETSC_VIEWER_STDOUT_SELF));
  PetscCall(Solve(&mix, IMMIX_CUMULANT_EXACT, &b));
  {
    double va[] = {a.D[0][0], a.D[0][1], a.D[2][1], a.Dp[0], a.DT[1], a.eta, a.Dpp[0], a.Dpp[1], a.L, a.kappa};
    double vb[] = {b.D[0][0], b.D[0][1], b.D[2][1], b.Dp[0], b.DT[1], b.eta, b.Dpp[0], b.Dpp[1], b.L, b.kappa};
    for (int q = 0; q < 10; q++) dev = PetscMax(dev, fabs(va[q] - vb[q]) / fabs(vb[q]));
  }
  PetscCall(ImmixTransportSolverDestroy(&alt));
  {
    char nm[200];
    snprintf(nm, sizeof nm, "-alt_mass_ksp_type gmres -alt_heat_ksp_type gmres (prefix alt_), -alt_hcs_cumulant exact = LU values (max rel. dev. %.1e)", dev);
    CheckTrue(nm, a.heat_status == b.heat_status && (a.heat_status || dev < 1e-10));
  }
  /* reuse over s: s = 3, then s = 4, then s = 3 again gives identical values */
  PetscCall(Solve(&mix, IMMIX_CUMULANT_GAUSSIAN, &a));
  PetscCall(Solve(&m4, IMMIX_CUMULANT_GAUSSIAN, &c));
  PetscCall(Solve(&mix, IMMIX_CUMULANT_GAUSSIAN, &b));
  CheckTrue("one ImmixTransportSolver reused over s = 3, 4, 3: identical coefficients", a.eta == b.eta && a.kappa == b.kappa && a.L == b.L && a.D[0][0] == b.D[0][0] && a.D[2][1] == b.D[2][1] && a.Dpp[1] == b.Dpp[1] && c.s == 4);
  PetscFunctionReturn(0);
}

/* one solver object for every s: at s = 2 the binary result (GetBinary) and the s-species
   form (GetCoefficients) of one Solve, in either order and whichever the solver completed at
   Solve, are bit for bit those of a solver that was asked for that form only; the binary one
   equals the direct path (ImmixTransportComputeDirect, as test_transport; the map between the
   two forms is BinaryUnchanged's); GetBinary refuses s != 2, x1 = 0 and reading before a solve */
static PetscErrorCode OneSolver(void)
{
  ImmixTransportSolver bin, multi;
  PetscBool            same_bin = PETSC_TRUE, same_multi = PETSC_TRUE;
  PetscReal            edirect = 0;

  PetscFunctionBegin;
  PetscCall(ImmixTransportSolverCreate(PETSC_COMM_SELF, &bin));
  PetscCall(ImmixTransportSolverCreate(PETSC_COMM_SELF, &multi));
  {
    ImmixTransport t;
    PetscErrorCode ierr;
    PetscCall(PetscPushErrorHandler(PetscReturnErrorHandler, NULL));
    ierr = ImmixTransportSolverGetBinary(bin, &t);
    PetscCall(PetscPopErrorHandler());
    CheckTrue("GetBinary before any Solve is an error (PETSC_ERR_ORDER)", ierr == PETSC_ERR_ORDER);
  }
  for (int k = 0; k < 40; k++) {
    ImmixMixture           mix = RandomBinary();
    ImmixTransport         a1, a2, d;
    ImmixMultiCoefficients c1, c2;
    /* bin reads the binary form first (completed at Solve), then the s-species one (lazily);
       multi reads the s-species form first (after point 0 completed at Solve), then the binary one */
    PetscCall(ImmixTransportSolverSolve(bin, &mix));
    PetscCall(ImmixTransportSolverGetBinary(bin, &a1));
    PetscCall(ImmixTransportSolverGetCoefficients(bin, &c1));
    PetscCall(ImmixTransportSolverSolve(multi, &mix));
    PetscCall(ImmixTransportSolverGetCoefficients(multi, &c2));
    PetscCall(ImmixTransportSolverGetBinary(multi, &a2));
    PetscCall(ImmixTransportComputeDirect(&mix, IMMIX_CUMULANT_GAUSSIAN, &d));
    {
      PetscReal va[] = {a1.D, a1.Dp, a1.Dprime, a1.eta1, a1.eta2, a1.Dpp1, a1.Dpp2, a1.L1, a1.L2, a1.kappa1, a1.kappa2, a1.pole_dist};
      PetscReal vb[] = {a2.D, a2.Dp, a2.Dprime, a2.eta1, a2.eta2, a2.Dpp1, a2.Dpp2, a2.L1, a2.L2, a2.kappa1, a2.kappa2, a2.pole_dist};
      PetscReal vd[] = {d.D, d.Dp, d.Dprime, d.eta1, d.eta2, d.Dpp1, d.Dpp2, d.L1, d.L2, d.kappa1, d.kappa2};
      for (int q = 0; q < 12; q++) same_bin = (PetscBool)(same_bin && va[q] == vb[q]);
      same_bin = (PetscBool)(same_bin && a1.mass_status == a2.mass_status && a1.heat_status == a2.heat_status && a1.pole_nearest == a2.pole_nearest && !strcmp(a1.note, a2.note));
      for (int q = 0; q < 11; q++) edirect = PetscMax(edirect, PetscAbsReal(va[q] - vd[q]) / (1 + PetscAbsReal(vd[q])));
    }
    same_multi = (PetscBool)(same_multi && !memcmp(&c1, &c2, sizeof(c1)));
  }
  CheckTrue("s = 2: the binary result of one Solve is bit for bit the same whether it was completed at Solve or on request", same_bin);
  CheckTrue("s = 2: the s-species coefficients of one Solve are bit for bit the same whether completed at Solve or on request", same_multi);
  CheckClose("s = 2: GetBinary = ImmixTransportComputeDirect (max relative difference over 40 points)", edirect, 0, 0, 1e-12);
  {
    const PetscReal m[2] = {2, 1}, x[2] = {0, 1}, al[3] = {0.8, 0.9, 0.7};
    ImmixMixture    m3 = RandomMixture(3, 3), m0 = Species(3, 2, m, x, al);
    ImmixTransport  t;
    PetscErrorCode  ierr;
    PetscCall(ImmixTransportSolverSolve(bin, &m3));
    PetscCall(PetscPushErrorHandler(PetscReturnErrorHandler, NULL));
    ierr = ImmixTransportSolverGetBinary(bin, &t);
    PetscCall(PetscPopErrorHandler());
    CheckTrue("GetBinary at s = 3 is an error (PETSC_ERR_SUP)", ierr == PETSC_ERR_SUP);
    PetscCall(ImmixTransportSolverSolve(bin, &m0));
    PetscCall(PetscPushErrorHandler(PetscReturnErrorHandler, NULL));
    ierr = ImmixTransportSolverGetBinary(bin, &t);
    PetscCall(PetscPopErrorHandler());
    CheckTrue("GetBinary at x1 = 0 (an impurity: s-species form only) is an error (PETSC_ERR_USER_INPUT)", ierr == PETSC_ERR_USER_INPUT);
  }
  PetscCall(ImmixTransportSolverDestroy(&bin));
  PetscCall(ImmixTransportSolverDestroy(&multi));
  PetscFunctionReturn(0);
}

int main(int argc, char **argv)
{
  PetscCall(PetscInitialize(&argc, &argv, NULL, NULL));
  PetscCall(ImmixContextCreate(PETSC_COMM_SELF, &ctx));
  PetscCall(ImmixTransportSolverCreate(PETSC_COMM_SELF, &tr));
  PetscCall(ImmixTransportSolverSetFromOptions(tr));
  PetscCall(BinaryUnchanged());
  PetscCall(BinaryImpurity());
  PetscCall(Splitting());
  PetscCall(Permutations());
  PetscCall(Largest());
  PetscCall(SingleGas());
  PetscCall(Elastic());
  PetscCall(TracerContinuity());
  PetscCall(Options());
  PetscCall(OneSolver());
  PetscCall(ImmixTransportSolverDestroy(&tr));
  PetscCall(ImmixContextDestroy(&ctx));
  {
    int rc = CheckSummary("test_multi_transport");
    PetscCall(PetscFinalize());
    return rc;
  }
}
