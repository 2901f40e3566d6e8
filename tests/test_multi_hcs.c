/*
   s-species HCS (src/hcs/multi.c, docs/multicomponent.md M.1-M.5) against independent routes:
   - the binary adapter: s = 2 vs the binary module (ImmixHCSCompute, ImmixTransportHCSDerivs,
     now the s = 2 case of this solver: checks the field mapping) at 400 random state points,
     every quantity to 1e-12 relative or 1e-14 absolute; the s = 2 closed form (M.2.5)
     against the general route M.2.2-M.2.4: the splitting test 2 -> 3 below
   - impurities (x_i = 0): binary at x1 = 0 in both phases; ternary with an impurity: the
     finite-x values converge linearly to the x = 0 values (both phases)
   - species splitting 2 -> 3, 3 -> 4; permutation of the labels (s = 3, 4, with the
     change of mass unit); s = 1 (single gas, eq. 3.20.1 and the binary equivalent species)
   - elastic limit: lambda = 0, equipartition
   - exact x-derivatives vs central differences (tests only)
   - the hierarchy (any degree) vs the binary hierarchy and the fourth-degree solution
*/
#include <immix/multi.h>
#include <immix/hcs.h>
#include <immix/hierarchy.h>
#include "check.h"

#include "multi_common.h"

static PetscErrorCode BinaryUnchanged(void)
{
  Acc acc[12] = {{0}};
  const char *names[12] = {"lambda", "p_1*", "p_2*", "T_1/T", "T_2/T", "xi", "Lambda4_1", "Lambda4_2", "dp1/dx1", "dlambda/dx1", "W_i, dW_i/dx1 (Gaussian)", "W_i, dW_i/dx1 (exact cumulant)"};
  int nexist_mismatch = 0, nfourth = 0;

  PetscFunctionBegin;
  for (int k = 0; k < 400; k++) {
    ImmixMixture        mix = RandomBinary();
    ImmixHCS            b;
    ImmixMultiHCS       h;
    ImmixMultiHCSDerivs dm;
    ImmixHCSDerivs      db;
    double              T2b;
    PetscCall(ImmixHCSCompute(&mix, &b));
    PetscCall(ImmixMultiHCSCompute(&mix, &h));
    T2b = mix.x[1] > 1e-3 ? b.p[1] / mix.x[1] : b.p1_over_x1 / b.gamma;
    AccAdd(&acc[0], h.lambda, b.lambda, 1e-12, 1e-14);
    AccAdd(&acc[1], h.p[0], b.p[0], 1e-12, 1e-14);
    AccAdd(&acc[2], h.p[1], b.p[1], 1e-12, 1e-14);
    AccAdd(&acc[3], h.T[0], b.p1_over_x1, 1e-12, 1e-14);
    AccAdd(&acc[4], h.T[1], T2b, 1e-12, 1e-14);
    AccAdd(&acc[5], h.xi, b.xi, 1e-12, 1e-14);
    if (h.fourth_exists != b.fourth_exists) nexist_mismatch++;
    if (b.fourth_exists && h.fourth_exists) {
      nfourth++;
      AccAdd(&acc[6], h.Lambda4[0], b.Lambda4[0], 1e-12, 1e-14);
      AccAdd(&acc[7], h.Lambda4[1], b.Lambda4[1], 1e-12, 1e-14);
    }
    PetscCall(ImmixMultiHCSDerivatives(&mix, &h, IMMIX_CUMULANT_GAUSSIAN, &dm));
    PetscCall(ImmixTransportHCSDerivs(&mix, &b, IMMIX_CUMULANT_GAUSSIAN, &db));
    AccAdd(&acc[8], dm.dp[0][0], db.dp1_dx1, 1e-12, 1e-14);
    AccAdd(&acc[8], dm.dp[0][1], -db.dp1_dx1, 1e-12, 1e-14);
    AccAdd(&acc[9], dm.dlambda[0], db.dlambda_dx1, 1e-12, 1e-14);
    for (int i = 0; i < 2; i++) {
      AccAdd(&acc[10], dm.W[i], db.W[i], 1e-12, 1e-14);
      AccAdd(&acc[10], dm.dW[0][i], db.dW_dx1[i], 1e-12, 1e-14);
    }
    if (b.fourth_exists && h.fourth_exists) {
      PetscCall(ImmixMultiHCSDerivatives(&mix, &h, IMMIX_CUMULANT_EXACT, &dm));
      PetscCall(ImmixTransportHCSDerivs(&mix, &b, IMMIX_CUMULANT_EXACT, &db));
      for (int i = 0; i < 2; i++) {
        AccAdd(&acc[11], dm.W[i], db.W[i], 1e-12, 1e-14);
        AccAdd(&acc[11], dm.dW[0][i], db.dW_dx1[i], 1e-12, 1e-14);
      }
    }
  }
  for (int q = 0; q < 12; q++) {
    char nm[160];
    snprintf(nm, sizeof nm, "binary unchanged, 400 random points: %s", names[q]);
    AccCheck(nm, &acc[q]);
  }
  {
    char nm[160];
    snprintf(nm, sizeof nm, "binary unchanged: steady fourth moments exist at the same points (%d of 400 exist)", nfourth);
    CheckTrue(nm, nexist_mismatch == 0);
  }
  PetscFunctionReturn(0);
}

/* binary at x1 = 0 exactly, both phases: the impurity row (T_1 finite) or the ordered p_1* */
static PetscErrorCode BinaryImpurity(void)
{
  const double mus[] = {0.5, 2.0, 30.0}; /* d = 3, alpha = 0.8: mu_+ = 18.05 (ordered above) */

  PetscFunctionBegin;
  for (int k = 0; k < 3; k++) {
    PetscReal     m[2] = {mus[k], 1}, x[2] = {0, 1}, a[3] = {0.8, 0.8, 0.8};
    ImmixMixture  mix  = Species(3, 2, m, x, a);
    ImmixHCS      b, tr;
    ImmixMultiHCS h;
    char          nm[160];
    PetscCall(ImmixHCSCompute(&mix, &b));
    PetscCall(ImmixHCSTracer(&mix, &tr));
    PetscCall(ImmixMultiHCSCompute(&mix, &h));
    snprintf(nm, sizeof nm, "impurity x1 = 0, mu = %g: phase = tracer closed form (%s)", mus[k], tr.ordered ? "ordered" : "disordered");
    CheckTrue(nm, h.impurity[0] && h.ordered[0] == tr.ordered && !h.impurity[1]);
    snprintf(nm, sizeof nm, "impurity x1 = 0, mu = %g: lambda = eq. 3.20.1/3.21.1", mus[k]);
    CheckClose(nm, h.lambda, tr.lambda, 1e-13, 1e-15);
    snprintf(nm, sizeof nm, "impurity x1 = 0, mu = %g: p_1* = E1/E (0 or eq. 3.23)", mus[k]);
    CheckClose(nm, h.p[0], tr.E1_E, 1e-12, 1e-15);
    if (!tr.ordered) {
      snprintf(nm, sizeof nm, "impurity x1 = 0, mu = %g: T_1/T = gamma of eq. 3.22", mus[k]);
      CheckClose(nm, h.T[0], tr.gamma, 1e-12, 0);
      snprintf(nm, sizeof nm, "impurity x1 = 0, mu = %g: T_1/T = binary module at x1 = 0", mus[k]);
      CheckClose(nm, h.T[0], b.p1_over_x1, 1e-12, 0);
    } else {
      snprintf(nm, sizeof nm, "impurity x1 = 0, mu = %g: T_1/T = inf (ordered)", mus[k]);
      CheckTrue(nm, PetscIsInfReal(h.T[0]));
    }
  }
  PetscFunctionReturn(0);
}

static PetscErrorCode Splitting(void)
{
  Acc acc[5] = {{0}};

  PetscFunctionBegin;
  for (int t = 0; t < 40; t++) {
    PetscInt      s = 2 + t % 2, k = (PetscInt)(Rand() * (s - 1)); /* never the last species */
    ImmixMixture  o = RandomMixture(s, 2 + t % 3), n;
    PetscReal     f = t % 4 < 2 ? 0.5 : Uniform(0.1, 0.9);
    ImmixMultiHCS ho, hn;
    n = Split(&o, k, f);
    PetscCall(ImmixMultiHCSCompute(&o, &ho));
    PetscCall(ImmixMultiHCSCompute(&n, &hn));
    AccAdd(&acc[0], hn.lambda, ho.lambda, 1e-12, 1e-14);
    AccAdd(&acc[3], hn.xi, ho.xi, 1e-12, 1e-14);
    for (PetscInt i = 0; i < s; i++) {
      PetscInt inew = i <= k ? i : i + 1;
      if (i == k) {
        AccAdd(&acc[1], hn.p[k] + hn.p[k + 1], ho.p[k], 1e-12, 1e-14);
        AccAdd(&acc[2], hn.T[k], ho.T[k], 1e-12, 1e-14);
        AccAdd(&acc[2], hn.T[k + 1], ho.T[k], 1e-12, 1e-14);
        if (ho.fourth_exists) AccAdd(&acc[4], hn.Lambda4[k] + hn.Lambda4[k + 1], ho.Lambda4[k], 1e-12, 1e-14);
      } else {
        AccAdd(&acc[1], hn.p[inew], ho.p[i], 1e-12, 1e-14);
        AccAdd(&acc[2], hn.T[inew], ho.T[i], 1e-12, 1e-14);
        if (ho.fourth_exists) AccAdd(&acc[4], hn.Lambda4[inew], ho.Lambda4[i], 1e-12, 1e-14);
      }
    }
  }
  AccCheck("splitting 2->3, 3->4 (40 mixtures): lambda unchanged", &acc[0]);
  AccCheck("splitting: p_i* of the other species unchanged, halves sum to the original", &acc[1]);
  AccCheck("splitting: T_i/T unchanged, both halves equal", &acc[2]);
  AccCheck("splitting: xi unchanged", &acc[3]);
  AccCheck("splitting: Lambda4 of the others unchanged, halves sum to the original", &acc[4]);
  PetscFunctionReturn(0);
}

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

static PetscErrorCode Permutations(void)
{
  Acc acc[4] = {{0}};

  PetscFunctionBegin;
  for (int t = 0; t < 40; t++) {
    PetscInt      s = 3 + t % 2, perm[IMMIX_MAXS];
    ImmixMixture  o = RandomMixture(s, 2 + t % 3), n;
    ImmixMultiHCS ho, hn;
    PetscReal     c;
    for (PetscInt i = 0; i < s; i++) perm[i] = i;
    for (PetscInt i = s - 1; i > 0; i--) { /* Fisher-Yates */
      PetscInt j = (PetscInt)(Rand() * (i + 1)), tmp = perm[i];
      perm[i] = perm[j];
      perm[j] = tmp;
    }
    n = Permute(&o, perm);
    c = o.m[perm[s - 1]]; /* the new mass unit in old units */
    PetscCall(ImmixMultiHCSCompute(&o, &ho));
    PetscCall(ImmixMultiHCSCompute(&n, &hn));
    AccAdd(&acc[0], hn.lambda, ho.lambda, 1e-12, 1e-14);
    AccAdd(&acc[3], hn.xi, ho.xi, 1e-12, 1e-14);
    for (PetscInt i = 0; i < s; i++) {
      AccAdd(&acc[1], hn.p[i], ho.p[perm[i]], 1e-12, 1e-14);
      AccAdd(&acc[1], hn.T[i], ho.T[perm[i]], 1e-12, 1e-14);
      /* W_i = (m_i/2d) v0^4 Lambda4_i ~ T^2/m: new value = old value * c */
      if (ho.fourth_exists) AccAdd(&acc[2], n.m[i] * hn.Lambda4[i] / (n.mbar * n.mbar), c * o.m[perm[i]] * ho.Lambda4[perm[i]] / (o.mbar * o.mbar), 1e-12, 1e-14);
    }
  }
  AccCheck("permutation of labels s = 3, 4 (40 mixtures): lambda", &acc[0]);
  AccCheck("permutation: p_i*, T_i/T follow the labels", &acc[1]);
  AccCheck("permutation: fourth moments m_i <V^4>_i follow the labels (mass unit rescaled)", &acc[2]);
  AccCheck("permutation: xi", &acc[3]);
  PetscFunctionReturn(0);
}

static PetscErrorCode SingleGas(void)
{
  PetscFunctionBegin;
  for (PetscInt d = 1; d <= 5; d++) {
    PetscReal     m[1] = {1}, x[1] = {1}, a[1] = {0.37 + 0.1 * d}, mb[2] = {1, 1}, xb[2] = {0.3, 0.7}, ab[3];
    ImmixMixture  one = Species(d, 1, m, x, a), two;
    ImmixMultiHCS h;
    ImmixHCS      b;
    char          nm[160];
    ab[0] = ab[1] = ab[2] = a[0];
    two = Species(d, 2, mb, xb, ab);
    PetscCall(ImmixMultiHCSCompute(&one, &h));
    PetscCall(ImmixHCSCompute(&two, &b));
    snprintf(nm, sizeof nm, "s = 1, d = %d: lambda = -(1 - alpha^2)/(2d) (eq. 3.20.1)", (int)d);
    CheckClose(nm, h.lambda, -(1 - a[0] * a[0]) / (2 * d), 1e-14, 1e-15);
    snprintf(nm, sizeof nm, "s = 1, d = %d: p* = T_1/T = 1", (int)d);
    CheckTrue(nm, h.p[0] == 1 && fabs(h.T[0] - 1) < 1e-14);
    snprintf(nm, sizeof nm, "s = 1, d = %d: xi = binary with equivalent species", (int)d);
    CheckClose(nm, h.xi, b.xi, 1e-12, 1e-14);
    if (b.fourth_exists) {
      snprintf(nm, sizeof nm, "s = 1, d = %d: Lambda4 = sum of the binary equivalent species", (int)d);
      CheckClose(nm, h.Lambda4[0], b.Lambda4[0] + b.Lambda4[1], 1e-12, 0);
    }
  }
  PetscFunctionReturn(0);
}

static PetscErrorCode Elastic(void)
{
  PetscFunctionBegin;
  for (int t = 0; t < 4; t++) {
    PetscInt      s = 2 + t;
    ImmixMixture  mix = RandomMixture(s, 3);
    ImmixMultiHCS h;
    double        dev = 0;
    char          nm[160];
    for (PetscInt i = 0; i < s; i++)
      for (PetscInt j = 0; j < s; j++) mix.alpha[i][j] = 1;
    PetscCall(ImmixMixtureSetUp(&mix));
    PetscCall(ImmixMultiHCSCompute(&mix, &h));
    for (PetscInt i = 0; i < s; i++) dev = PetscMax(dev, fabs(h.T[i] - 1) + fabs(h.p[i] - mix.x[i]));
    snprintf(nm, sizeof nm, "elastic s = %d: lambda = 0", (int)s);
    CheckClose(nm, h.lambda, 0, 0, 1e-14);
    snprintf(nm, sizeof nm, "elastic s = %d: equipartition T_i = T, p_i* = x_i", (int)s);
    CheckClose(nm, dev, 0, 0, 1e-13);
  }
  PetscFunctionReturn(0);
}

/* ternary gas (2, 3) with impurity 1: at x_1 = eps the values converge linearly to x_1 = 0 */
static PetscErrorCode TracerContinuity(void)
{
  const double m1s[] = {2.0, 60.0};

  PetscFunctionBegin;
  for (int k = 0; k < 2; k++) {
    PetscReal     m[3] = {m1s[k], 2.0, 1.0}, x0[3] = {0, 0.4, 0.6}, a[6] = {0.9, 0.8, 0.8, 0.7, 0.75, 0.8};
    ImmixMixture  mix0 = Species(3, 3, m, x0, a);
    ImmixMultiHCS h0, he[3];
    double        eps[3] = {1e-5, 1e-6, 1e-7};
    char          nm[200];
    PetscCall(ImmixMultiHCSCompute(&mix0, &h0));
    for (int e = 0; e < 3; e++) {
      PetscReal    x[3] = {eps[e], 0.4 * (1 - eps[e]), 0.6 * (1 - eps[e])};
      ImmixMixture mix  = Species(3, 3, m, x, a);
      PetscCall(ImmixMultiHCSCompute(&mix, &he[e]));
    }
    {
      /* quantities finite at x_1 = 0 in this phase */
      const char *qn[4] = {"lambda", "p_1*", "p_2*", h0.ordered[0] ? "T_2/T" : "T_1/T"};
      double      v0[4] = {h0.lambda, h0.p[0], h0.p[1], h0.ordered[0] ? h0.T[1] : h0.T[0]};
      for (int q = 0; q < 4; q++) {
        double v[3], err[3], order;
        for (int e = 0; e < 3; e++) {
          double vv[4] = {he[e].lambda, he[e].p[0], he[e].p[1], h0.ordered[0] ? he[e].T[1] : he[e].T[0]};
          v[e]   = vv[q];
          err[e] = fabs(v[e] - v0[q]);
        }
        order = log10(err[1] / err[2]);
        snprintf(nm, sizeof nm, "ternary impurity (%s, m1 = %g): %s(x1) -> %s(0) linearly, order %.4f (|err| at 1e-7: %.2e)", h0.ordered[0] ? "ordered" : "disordered", m1s[k], qn[q], qn[q], order, err[2]);
        if (err[1] < 1e-13) CheckTrue(nm, err[2] < 1e-13); /* exactly independent of x1 */
        else CheckTrue(nm, fabs(order - 1) < 0.01 && fabs(log10(err[0] / err[1]) - 1) < 0.05);
      }
    }
    snprintf(nm, sizeof nm, "ternary impurity m1 = %g: phase %s expected", m1s[k], k ? "ordered" : "disordered");
    CheckTrue(nm, h0.ordered[0] == (k == 1) && h0.impurity[0]);
  }
  PetscFunctionReturn(0);
}

/* exact x-derivatives vs central differences of the HCS (tests only) */
/* two impurities in one gas: species 1 heavy (ordered), species 2 light (disordered, its
   temperature set by collisions with the gas and with the ordered impurity) */
static PetscErrorCode TwoImpurities(void)
{
  PetscReal     m[3] = {60.0, 2.0, 1.0}, x0[3] = {0, 0, 1}, a[6] = {0.9, 0.8, 0.8, 0.7, 0.75, 0.8};
  ImmixMixture  mix0 = Species(3, 3, m, x0, a);
  ImmixMultiHCS h0, he[3];
  double        eps[3] = {1e-5, 1e-6, 1e-7};
  char          nm[200];

  PetscFunctionBegin;
  PetscCall(ImmixMultiHCSCompute(&mix0, &h0));
  CheckTrue("two impurities x_1 = x_2 = 0: species 1 ordered (p_1* > 0, T_1 = inf), species 2 disordered (p_2* = 0, T_2 finite)", h0.ordered[0] && !h0.ordered[1] && h0.impurity[1] && h0.p[0] > 0 && h0.p[1] == 0 && PetscIsInfReal(h0.T[0]) && isfinite(h0.T[1]) && !h0.degenerate);
  for (int e = 0; e < 3; e++) {
    PetscReal    x[3] = {eps[e], eps[e], 1 - 2 * eps[e]};
    ImmixMixture mix  = Species(3, 3, m, x, a);
    PetscCall(ImmixMultiHCSCompute(&mix, &he[e]));
  }
  {
    const char *qn[3] = {"lambda", "p_1*", "T_2/T"};
    double      v0[3] = {h0.lambda, h0.p[0], h0.T[1]};
    for (int q = 0; q < 3; q++) {
      double err[3];
      for (int e = 0; e < 3; e++) {
        double vv[3] = {he[e].lambda, he[e].p[0], he[e].T[1]};
        err[e]       = fabs(vv[q] - v0[q]);
      }
      snprintf(nm, sizeof nm, "two impurities: %s(x1 = x2 = eps) -> %s(0) linearly, order %.4f, %.4f", qn[q], qn[q], log10(err[0] / err[1]), log10(err[1] / err[2]));
      CheckTrue(nm, fabs(log10(err[1] / err[2]) - 1) < 0.01 && fabs(log10(err[0] / err[1]) - 1) < 0.05);
    }
  }
  PetscFunctionReturn(0);
}

static PetscErrorCode DerivativesFD(void)
{
  Acc acc[3] = {{0}};

  PetscFunctionBegin;
  for (int t = 0; t < 12; t++) {
    PetscInt            s = 3 + t % 2;
    ImmixMixture        mix = RandomMixture(s, 2 + t % 3);
    ImmixMultiHCS       h;
    ImmixMultiHCSDerivs der[2];
    PetscCall(ImmixMultiHCSCompute(&mix, &h));
    PetscCall(ImmixMultiHCSDerivatives(&mix, &h, IMMIX_CUMULANT_GAUSSIAN, &der[0]));
    if (h.fourth_exists) PetscCall(ImmixMultiHCSDerivatives(&mix, &h, IMMIX_CUMULANT_EXACT, &der[1]));
    for (PetscInt j = 0; j + 1 < s; j++) {
      ImmixMixture        mp = mix, mm = mix;
      ImmixMultiHCS       hp, hm;
      ImmixMultiHCSDerivs dp, dmm;
      double              e = 1e-5;
      mp.x[j] += e;
      mp.x[s - 1] -= e;
      mm.x[j] -= e;
      mm.x[s - 1] += e;
      PetscCall(ImmixMixtureSetUp(&mp));
      PetscCall(ImmixMixtureSetUp(&mm));
      PetscCall(ImmixMultiHCSCompute(&mp, &hp));
      PetscCall(ImmixMultiHCSCompute(&mm, &hm));
      AccAdd(&acc[0], der[0].dlambda[j], (hp.lambda - hm.lambda) / (2 * e), 1e-6, 1e-9);
      for (PetscInt i = 0; i < s; i++) AccAdd(&acc[0], der[0].dp[j][i], (hp.p[i] - hm.p[i]) / (2 * e), 1e-6, 1e-9);
      PetscCall(ImmixMultiHCSDerivatives(&mp, &hp, IMMIX_CUMULANT_GAUSSIAN, &dp));
      PetscCall(ImmixMultiHCSDerivatives(&mm, &hm, IMMIX_CUMULANT_GAUSSIAN, &dmm));
      for (PetscInt i = 0; i < s; i++) AccAdd(&acc[1], der[0].dW[j][i], (dp.W[i] - dmm.W[i]) / (2 * e), 1e-6, 1e-9);
      if (h.fourth_exists && hp.fourth_exists && hm.fourth_exists) {
        PetscCall(ImmixMultiHCSDerivatives(&mp, &hp, IMMIX_CUMULANT_EXACT, &dp));
        PetscCall(ImmixMultiHCSDerivatives(&mm, &hm, IMMIX_CUMULANT_EXACT, &dmm));
        for (PetscInt i = 0; i < s; i++) AccAdd(&acc[2], der[1].dW[j][i], (dp.W[i] - dmm.W[i]) / (2 * e), 1e-6, 1e-9);
      }
    }
  }
  AccCheck("exact d p_i*/dx_j, d lambda/dx_j (M.4) = central differences, s = 3, 4", &acc[0]);
  AccCheck("exact d W_i/dx_j Gaussian = central differences", &acc[1]);
  AccCheck("exact d W_i/dx_j exact cumulant (M.4.2) = central differences", &acc[2]);
  PetscFunctionReturn(0);
}

static PetscErrorCode Hierarchy(void)
{
  Acc acc[2] = {{0}};

  PetscFunctionBegin;
  for (int t = 0; t < 30; t++) {
    ImmixMixture        mix = RandomBinary();
    ImmixHierarchy H, B;
    ImmixMultiHCS  h;
    PetscCall(ImmixHierarchyComputeGeneral(&mix, 5, &H));
    PetscCall(ImmixHierarchyCompute(&mix, 5, &B));
    for (PetscInt n = 1; n <= 5; n++)
      for (int i = 0; i < 2; i++)
        if (n <= B.nexist && n <= H.nexist && H.xi[n] < -0.02) AccAdd(&acc[0], H.M[i][n], B.M[i][n], 1e-10, 1e-13 * PetscMax(fabs(B.M[0][n]), fabs(B.M[1][n]))); /* well-conditioned L_n */
    if (H.nexist != B.nexist) acc[0].nonfinite++;
    mix = RandomMixture(3 + t % 3, 2 + t % 3);
    PetscCall(ImmixHierarchyCompute(&mix, 2, &H));
    PetscCall(ImmixMultiHCSCompute(&mix, &h));
    if (h.fourth_exists)
      for (PetscInt i = 0; i < mix.s; i++) AccAdd(&acc[1], H.M[i][2], h.Lambda4[i], 1e-12, 1e-14);
  }
  AccCheck("general hierarchy route at s = 2 = binary closed forms, degrees 2..10 where xi_n < -0.02 (30 random points; atol 1e-13 max_i M_n)", &acc[0]);
  AccCheck("hierarchy (hierarchy.c) s = 3..5: M_2 = Lambda4 of the fourth-degree solution (multi.c), two implementations", &acc[1]);
  PetscFunctionReturn(0);
}

int main(int argc, char **argv)
{
  PetscCall(PetscInitialize(&argc, &argv, NULL, NULL));
  PetscCall(ImmixContextCreate(PETSC_COMM_SELF, &ctx));
  PetscCall(BinaryUnchanged());
  PetscCall(BinaryImpurity());
  PetscCall(Splitting());
  PetscCall(Permutations());
  PetscCall(SingleGas());
  PetscCall(Elastic());
  PetscCall(TracerContinuity());
  PetscCall(TwoImpurities());
  PetscCall(DerivativesFD());
  PetscCall(Hierarchy());
  PetscCall(ImmixContextDestroy(&ctx));
  {
    int rc = CheckSummary("test_multi_hcs");
    PetscCall(PetscFinalize());
    return rc;
  }
}
