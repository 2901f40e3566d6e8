/*
   The flat interface (src/interface/flat.c, include/immix/flat.h) against the object interface
   it wraps, field by field in the documented layouts:
   - ImmixFlatHCS: lambda, xi, the fourth-moment flag (1 iff steady fourth moments exist),
     p_i*, T_i/T, Lambda4_i (inf where they diverge) = ImmixMultiHCSCompute; both values of
     the flag occur among the mixtures;
   - ImmixFlatTransport: D_ij, Dp_i, DT_i, eta, eta_i, Dpp_j, L, kappa, kappa_i and the three
     statuses = ImmixTransportSolver; ImmixFlatTransportSize(s) = the documented count;
   - ImmixFlatHCSModel with maxwell_improved and diameters = ImmixCollisionHCS;
   - errors: s = 0 returns nonzero with a one-line message naming the species count;
   - ImmixFlatHCSMany / ImmixFlatTransportMany (one call for many points, with and without a
     model) = the per-point calls, bit for bit; a failing point is flagged in err[], the call
     returns its code, the message names it, and the other points are still computed.
*/
#include <immix.h>
#include <immix/flat.h>
#include <immix/multi.h>
#include <immix/collision.h>
#include "check.h"

typedef struct {
  int    d, s;
  double m[4], x[4], a[10];
} Case;

static int Same(double a, double b) { return (isinf(a) && isinf(b) && (a > 0) == (b > 0)) || fabs(a - b) <= 1e-14 * fabs(b) + 1e-300; }

static PetscErrorCode Mixture(const Case *c, ImmixMixture *mix)
{
  PetscReal m[4], x[4], a[10];
  PetscFunctionBegin;
  for (int i = 0; i < c->s; i++) m[i] = c->m[i], x[i] = c->x[i];
  for (int k = 0; k < c->s * (c->s + 1) / 2; k++) a[k] = c->a[k];
  PetscCall(ImmixMixtureSetDefaults(mix));
  PetscCall(ImmixMixtureSetSpecies(mix, c->d, c->s, m, x, a));
  PetscFunctionReturn(0);
}

int main(int argc, char **argv)
{
  ImmixContext        ctx;
  ImmixTransportSolver tr;
  const Case          cases[] = {
    {3, 2, {2, 1}, {0.3, 0.7}, {0.8, 0.7, 0.9}},
    {2, 2, {20, 1}, {1e-3, 1 - 1e-3}, {0.9, 0.9, 0.6}}, /* ordered heavy impurity: fourth moments diverge */
    {3, 3, {1, 2.5, 1}, {0.2, 0.3, 0.5}, {0.9, 0.8, 0.7, 0.85, 0.75, 0.95}},
    {2, 4, {0.5, 1, 3, 1}, {0.1, 0.2, 0.3, 0.4}, {0.9, 0.8, 0.7, 0.6, 0.95, 0.85, 0.75, 0.9, 0.8, 0.7}},
  };
  int  nflag[2] = {0, 0};
  char name[256];

  (void)argc, (void)argv;
  if (ImmixFlatInitialize(&ctx)) return 1;
  PetscCall(ImmixTransportSolverCreate(PETSC_COMM_SELF, &tr));
  for (size_t k = 0; k < sizeof(cases) / sizeof(cases[0]); k++) {
    const Case            *c = &cases[k];
    const int              s = c->s;
    double                 out[64], tout[256];
    int                    st[3], bad = 0, n = 0, kk = 0, rc;
    ImmixMixture           mix;
    ImmixMultiHCS          h;
    ImmixMultiCoefficients co;

    PetscCall(Mixture(c, &mix));
    PetscCall(ImmixMultiHCSCompute(&mix, &h));
    rc = ImmixFlatHCS(ctx, c->d, s, c->m, c->x, c->a, out);
    nflag[h.fourth_exists ? 1 : 0]++;
    {
      const double want[3] = {h.lambda, h.xi, h.fourth_exists ? 1 : 0};
      for (int i = 0; i < 3; i++, n++) bad += !Same(out[i], want[i]);
      for (int i = 0; i < s; i++, n += 3) {
        bad += !Same(out[IMMIX_FLAT_HCS_NSCALAR + i], h.p[i]);
        bad += !Same(out[IMMIX_FLAT_HCS_NSCALAR + s + i], h.T[i]);
        bad += !Same(out[IMMIX_FLAT_HCS_NSCALAR + 2 * s + i], h.fourth_exists ? h.Lambda4[i] : IMMIX_INF);
      }
    }
    snprintf(name, sizeof(name), "flat HCS d = %d s = %d (case %d, fourth moments %s): lambda, xi, flag, p_i, T_i, Lambda4_i = ImmixMultiHCSCompute (%d values)", c->d, s, (int)k, h.fourth_exists ? "steady" : "diverge", n);
    CheckTrue(name, rc == 0 && bad == 0);

    PetscCall(ImmixTransportSolverSolve(tr, &mix));
    PetscCall(ImmixTransportSolverGetCoefficients(tr, &co));
    rc  = ImmixFlatTransport(ctx, c->d, s, c->m, c->x, c->a, tout, st);
    bad = 0;
    for (int i = 0; i < s; i++)
      for (int j = 0; j < s - 1; j++) bad += !Same(tout[kk++], co.D[i][j]);
    for (int i = 0; i < s; i++) bad += !Same(tout[kk++], co.Dp[i]);
    for (int i = 0; i < s; i++) bad += !Same(tout[kk++], co.DT[i]);
    bad += !Same(tout[kk++], co.eta);
    for (int i = 0; i < s; i++) bad += !Same(tout[kk++], co.eta_i[i]);
    for (int j = 0; j < s - 1; j++) bad += !Same(tout[kk++], co.Dpp[j]);
    bad += !Same(tout[kk++], co.L);
    bad += !Same(tout[kk++], co.kappa);
    for (int i = 0; i < s; i++) bad += !Same(tout[kk++], co.kappa_i[i]);
    bad += st[0] != (int)co.mass_status || st[1] != (int)co.visc_status || st[2] != (int)co.heat_status;
    snprintf(name, sizeof(name), "flat transport d = %d s = %d (case %d): D_ij, Dp_i, DT_i, eta, eta_i, Dpp_j, L, kappa, kappa_i, statuses = ImmixTransportSolver; %d values = ImmixFlatTransportSize(s) = s(s-1) + 4s + s - 1 + 3 = %d", c->d, s, (int)k, kk, ImmixFlatTransportSize(s));
    CheckTrue(name, rc == 0 && bad == 0 && kk == ImmixFlatTransportSize(s) && kk == s * (s - 1) + 4 * s + (s - 1) + 3);
  }
  snprintf(name, sizeof(name), "flat HCS: both values of the fourth-moment flag tested (%d steady, %d diverging)", nflag[1], nflag[0]);
  CheckTrue(name, nflag[0] > 0 && nflag[1] > 0);
  { /* a collision model with diameters */
    const Case     *c        = &cases[2];
    const double    sigma[3] = {0.8, 1.3, 1};
    PetscReal       sg[3]    = {0.8, 1.3, 1};
    double          out[64];
    ImmixMixture    mix;
    ImmixCollision  coll;
    ImmixMultiHCS   h;
    int             rc, bad = 0;
    PetscCall(Mixture(c, &mix));
    PetscCall(ImmixMixtureSetDiameters(&mix, sg));
    PetscCall(ImmixCollisionCreate(PETSC_COMM_SELF, &coll));
    PetscCall(ImmixCollisionSetType(coll, "maxwell_improved"));
    PetscCall(ImmixCollisionHCS(coll, &mix, &h));
    PetscCall(ImmixCollisionDestroy(&coll));
    rc = ImmixFlatHCSModel(ctx, "maxwell_improved", c->d, c->s, c->m, c->x, c->a, sigma, out);
    bad += !Same(out[IMMIX_FLAT_HCS_LAMBDA], h.lambda);
    for (int i = 0; i < c->s; i++) bad += !Same(out[IMMIX_FLAT_HCS_NSCALAR + c->s + i], h.T[i]) + !Same(out[IMMIX_FLAT_HCS_NSCALAR + i], h.p[i]);
    CheckTrue("flat HCS model maxwell_improved with diameters 0.8, 1.3, 1: lambda, p_i, T_i = ImmixCollisionHCS", rc == 0 && bad == 0);
  }
  {
    double       out[64];
    const double m[1] = {1}, x[1] = {1}, a[1] = {0.9};
    int          rc   = ImmixFlatHCS(ctx, 3, 0, m, x, a, out);
    const char  *msg  = ImmixFlatLastError(ctx);
    snprintf(name, sizeof(name), "flat HCS s = 0: error %d, message '%s'", rc, msg);
    CheckTrue(name, rc != 0 && strstr(msg, "species") && !strchr(msg, '\n'));
  }
  { /* many points in one call */
    enum { NP = 6, S = 3 };
    double m[NP * S], x[NP * S], a[NP * 6], sg[NP * S], ho[NP * (IMMIX_FLAT_HCS_NSCALAR + 3 * S)], to[NP * 64], one[64];
    int    err[NP], st[NP * 3], st1[3], rc, bad = 0, nt = ImmixFlatTransportSize(S), nh = IMMIX_FLAT_HCS_NSCALAR + 3 * S;
    for (int i = 0; i < NP; i++) {
      m[i * S] = 0.5 + 0.4 * i, m[i * S + 1] = 2, m[i * S + 2] = 1;
      x[i * S] = 0.1 + 0.05 * i, x[i * S + 1] = 0.3, x[i * S + 2] = 0.6 - 0.05 * i;
      sg[i * S] = 1 + 0.1 * i, sg[i * S + 1] = 1.5, sg[i * S + 2] = 1;
      for (int k = 0; k < 6; k++) a[i * 6 + k] = 0.7 + 0.03 * k + 0.01 * i;
    }
    for (int w = 0; w < 2; w++) { /* w = 0: plain IMM; 1: maxwell_improved with diameters */
      const char *model = w ? "maxwell_improved" : NULL;
      bad = 0;
      rc  = ImmixFlatHCSMany(ctx, model, 3, S, NP, m, x, a, w ? sg : NULL, ho, err);
      for (int i = 0; i < NP; i++) {
        int r1 = w ? ImmixFlatHCSModel(ctx, model, 3, S, m + i * S, x + i * S, a + i * 6, sg + i * S, one) : ImmixFlatHCS(ctx, 3, S, m + i * S, x + i * S, a + i * 6, one);
        bad += r1 != 0 || err[i] != 0;
        for (int k = 0; k < nh; k++) bad += !(one[k] == ho[i * nh + k] || (isinf(one[k]) && isinf(ho[i * nh + k])));
      }
      snprintf(name, sizeof(name), "ImmixFlatHCSMany (%s): %d points in one call = the per-point calls, bit for bit", w ? "maxwell_improved, diameters" : "plain IMM", NP);
      CheckTrue(name, rc == 0 && bad == 0);
      bad = 0;
      rc  = ImmixFlatTransportMany(ctx, model, 3, S, NP, m, x, a, w ? sg : NULL, to, st, err);
      for (int i = 0; i < NP; i++) {
        int r1 = w ? ImmixFlatTransportModel(ctx, model, 3, S, m + i * S, x + i * S, a + i * 6, sg + i * S, one, st1) : ImmixFlatTransport(ctx, 3, S, m + i * S, x + i * S, a + i * 6, one, st1);
        bad += r1 != 0 || err[i] != 0 || st1[0] != st[3 * i] || st1[1] != st[3 * i + 1] || st1[2] != st[3 * i + 2];
        for (int k = 0; k < nt; k++) bad += !(one[k] == to[i * nt + k] || (isinf(one[k]) && isinf(to[i * nt + k])));
      }
      snprintf(name, sizeof(name), "ImmixFlatTransportMany (%s): %d points in one call = the per-point calls, bit for bit", w ? "maxwell_improved, diameters" : "plain IMM", NP);
      CheckTrue(name, rc == 0 && bad == 0);
    }
    x[2 * S] = 0.9; /* point 2: fractions that do not sum to 1 */
    rc = ImmixFlatHCSMany(ctx, NULL, 3, S, NP, m, x, a, NULL, ho, err);
    {
      const char *msg = ImmixFlatLastError(ctx);
      int         others = 0;
      for (int i = 0; i < NP; i++) others += i != 2 && err[i] != 0;
      snprintf(name, sizeof(name), "ImmixFlatHCSMany, a bad point 2: returns %d, err[2] = %d, other points ok, message '%s'", rc, err[2], msg);
      CheckTrue(name, rc != 0 && err[2] == rc && others == 0 && !strncmp(msg, "point 2: ", 9) && !strchr(msg, '\n'));
    }
  }
  PetscCall(ImmixTransportSolverDestroy(&tr));
  {
    int r = CheckSummary("test_flat");
    if (ImmixFlatFinalize(&ctx)) r = 1;
    PetscCall(PetscFinalize());
    return r;
  }
}
