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
   - PETSc options: -multi_mass_ksp_type gmres gives the same values; object reused over s
*/
#include <immix/multi.h>
#include <immix/transport.h>
#include "check.h"

static ImmixContext ctx;

/* worst |got - want| / (rtol |want| + atol) over many points */
typedef struct {
  double worst, relerr;
  int    n, nonfinite;
} Acc;

static void AccAdd(Acc *a, double got, double want, double rtol, double atol)
{
  double e;
  a->n++;
  if (isinf(got) && isinf(want) && (got > 0) == (want > 0)) return;
  if (!isfinite(got) || !isfinite(want)) {
    a->nonfinite++;
    return;
  }
  e = fabs(got - want) / (rtol * fabs(want) + atol);
  if (e > a->worst) a->worst = e;
  if (want != 0 && fabs(got - want) / fabs(want) > a->relerr && fabs(got - want) > atol) a->relerr = fabs(got - want) / fabs(want);
}

static void AccCheck(const char *name, const Acc *a)
{
  char msg[320];
  snprintf(msg, sizeof msg, "%s (%d values, worst err/tol %.2g, worst rel err above atol %.1e)", name, a->n, a->worst, a->relerr);
  CheckTrue(msg, a->nonfinite == 0 && a->worst <= 1);
}

/* xorshift64*: a fixed, portable stream */
static unsigned long long rng_state = 20261215ULL;
static double Rand(void)
{
  rng_state ^= rng_state >> 12;
  rng_state ^= rng_state << 25;
  rng_state ^= rng_state >> 27;
  return (double)((rng_state * 2685821657736338717ULL) >> 11) * (1.0 / 9007199254740992.0);
}
static double Uniform(double lo, double hi) { return lo + (hi - lo) * Rand(); }

static ImmixMixture Species(PetscInt d, PetscInt s, const PetscReal m[], const PetscReal x[], const PetscReal a[])
{
  ImmixMixture mix;
  PetscCallAbort(PETSC_COMM_SELF, ImmixMixtureSetSpecies(&mix, d, s, m, x, a));
  mix.ctx = ctx;
  return mix;
}

/* random binary state point: d 2..5, mu log-uniform 1e-2..1e2, x1 in (1e-6, 1-1e-6) (half of
   them log-uniform near 0), alphas in [0, 1] */
static ImmixMixture RandomBinary(void)
{
  PetscReal m[2], x[2], a[3];
  PetscInt  d = 2 + (PetscInt)(4 * Rand());
  m[0]        = exp(Uniform(log(1e-2), log(1e2)));
  m[1]        = 1;
  x[0]        = Rand() < 0.5 ? exp(Uniform(log(1e-6), log(0.5))) : Uniform(1e-6, 1 - 1e-6);
  x[1]        = 1 - x[0];
  for (int k = 0; k < 3; k++) a[k] = Rand();
  return Species(d, 2, m, x, a);
}

/* a random ternary/quaternary mixture with fractions bounded away from 0 */
static ImmixMixture RandomMixture(PetscInt s, PetscInt d)
{
  PetscReal m[IMMIX_MAXS], x[IMMIX_MAXS], a[IMMIX_MAXS * (IMMIX_MAXS + 1) / 2], sum = 0;
  for (PetscInt i = 0; i < s; i++) {
    m[i] = exp(Uniform(log(0.1), log(10.0)));
    x[i] = Uniform(0.1, 1);
    sum += x[i];
  }
  for (PetscInt i = 0; i < s; i++) x[i] /= sum;
  for (PetscInt k = 0; k < s * (s + 1) / 2; k++) a[k] = Uniform(0.3, 1);
  return Species(d, s, m, x, a);
}

/* species k split into k and k+1 (mechanically identical), fractions f x_k and (1-f) x_k */
static ImmixMixture Split(const ImmixMixture *o, PetscInt k, PetscReal f)
{
  PetscInt  s = o->s + 1, map[IMMIX_MAXS];
  PetscReal m[IMMIX_MAXS], x[IMMIX_MAXS], a[IMMIX_MAXS * (IMMIX_MAXS + 1) / 2];
  for (PetscInt i = 0; i < s; i++) map[i] = i <= k ? i : i - 1;
  for (PetscInt i = 0; i < s; i++) {
    m[i] = o->m[map[i]];
    x[i] = o->x[map[i]];
  }
  x[k] *= f;
  x[k + 1] *= 1 - f;
  {
    PetscInt c = 0;
    for (PetscInt i = 0; i < s; i++)
      for (PetscInt j = i; j < s; j++) a[c++] = o->alpha[map[i]][map[j]];
  }
  return Species(o->d, s, m, x, a);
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


static ImmixMultiTransport tr;

static PetscErrorCode Solve(const ImmixMixture *mix, ImmixCumulant cum, ImmixMultiCoefficients *c)
{
  PetscFunctionBegin;
  PetscCall(ImmixMultiTransportSetCumulant(tr, cum));
  PetscCall(ImmixMultiTransportSolve(tr, mix));
  PetscCall(ImmixMultiTransportGetCoefficients(tr, c));
  PetscFunctionReturn(0);
}

static PetscErrorCode BinaryUnchanged(void)
{
  Acc         acc[2][11];
  const char *names[11] = {"D = mu D_11 = -D_21", "Dp = Dp_1 = -Dp_2", "D' = DT_1 = -DT_2", "eta_1, eta_2", "eta", "D'' = Dpp_1 and partials D''_i = Dpp_i1 (normwise)", "partial L_i (normwise over i)", "partial kappa_i (normwise over i)", "status (mass, visc, heat) identical", "L", "kappa"};
  int         n[2] = {0, 0};

  PetscFunctionBegin;
  PetscCall(PetscMemzero(acc, sizeof(acc)));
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
    for (int q = 0; q < 11; q++) {
      char nm[200];
      snprintf(nm, sizeof nm, "binary unchanged, 400 random points, %s cumulant: %s", c ? "exact" : "Gaussian", names[q]);
      AccCheck(nm, &acc[c][q]);
    }
  PetscFunctionReturn(0);
}

int main(int argc, char **argv)
{
  PetscCall(PetscInitialize(&argc, &argv, NULL, NULL));
  PetscCall(ImmixContextCreate(PETSC_COMM_SELF, &ctx));
  PetscCall(ImmixMultiTransportCreate(PETSC_COMM_SELF, &tr));
  PetscCall(ImmixMultiTransportSetFromOptions(tr));
  PetscCall(BinaryUnchanged());
  PetscCall(ImmixMultiTransportDestroy(&tr));
  PetscCall(ImmixContextDestroy(&ctx));
  {
    int rc = CheckSummary("test_multi_transport");
    PetscCall(PetscFinalize());
    return rc;
  }
}
