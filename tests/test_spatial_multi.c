/*
   Navier-Stokes hydrodynamic modes of s species (src/spectrum/spatial.c
   ImmixSpatialNavierStokesMatrixMulti, docs/spatial.md sect. 3, X.7) and the s-species
   first-order cooling rate (src/transport/multi_cooling.c, docs/multicomponent.md M.19-M.21):
   - s = 2: eigenvalues equal those of the binary NS matrix of commit 2f88d67 (stored below,
     printed with 17 digits before the s-species rewrite) at six (d, mu, x1, alphas) and three
     k, with the binary coefficients and with the s-species ones (ImmixTransportSolver)
   - splitting 1 -> 2, 2 -> 3, 3 -> 4 (one species into two mechanically identical ones): the
     eigenvalues of the original are unchanged and one extra eigenvalue appears, the
     interdiffusion of the two halves, -(mbar/2) k^2 D_self with D_self = m_q D_qq/rho the
     tracer (self-)diffusion of species q, obtained independently from a copy of q at x = 0;
     the Boltzmann hierarchy has the same extra k^2 coefficient
   - s = 1: elastic closed forms (d = 3: shear -eta/(4 rho), heat -kappa/(4 n c_p), sound
     speed sqrt(5/12) and attenuation) and the inelastic shear mode from eta = 1/(nu_eta - zeta/2)
   - small k, ternary: Boltzmann (ImmixSpatialHydroModes, N = 4) minus NS is O(k^4) for every
     mode except the temperature mode of a genuine mixture (O(k^2): the second-order cooling
     rate zeta^(2), docs/spatial.md sect. 4), which is O(k^4) too for mechanically identical species
   - permutations of the species labels (s = 3: all six; s = 4: three), at the same physical k
   - first-order cooling: the scalar system M.21 for s = 2 equals the binary T.10.4 with a
     nonzero source; zeta_U = delta_i = 0 for ternary mixtures, also elastic (lambda = 0)
*/
#include <immix/spatial.h>
#include <immix/hcs.h>
#include <slepcsys.h>
#include <string.h>
#include "multi_common.h"
#include "fixtures.h"

#define MAXN IMMIX_SPATIAL_MAXHYDRO

/* eigenvalues of the NS matrix, sorted by decreasing real part, then imaginary part */
static int CmpEv(const void *a, const void *b)
{
  const PetscReal *x = (const PetscReal *)a, *y = (const PetscReal *)b;
  if (x[0] != y[0]) return x[0] < y[0] ? 1 : -1;
  return x[1] < y[1] ? 1 : (x[1] > y[1] ? -1 : 0);
}

static PetscErrorCode SortedEig(PetscInt n, const PetscReal A[], PetscReal ev[][2])
{
  PetscReal re[MAXN], im[MAXN];

  PetscFunctionBegin;
  PetscCall(ImmixSpatialEig(n, A, re, im, NULL, NULL));
  for (PetscInt j = 0; j < n; j++) ev[j][0] = re[j], ev[j][1] = im[j];
  qsort(ev, n, sizeof ev[0], CmpEv);
  PetscFunctionReturn(0);
}

/* the NS input from the s-species library (exact cumulant, as ImmixSpatialSetState) */
static PetscErrorCode MultiNS(ImmixTransportSolver mt, const ImmixMixture *mix, ImmixSpatialNSCoefficients *ns, ImmixMultiCoefficients *c)
{
  ImmixMultiHCS       h;
  ImmixMultiHCSDerivs der;
  PetscReal           zetaU, delta[IMMIX_MAXS];

  PetscFunctionBegin;
  PetscCall(ImmixTransportSolverSolve(mt, mix));
  PetscCall(ImmixTransportSolverGetCoefficients(mt, c));
  PetscCall(ImmixTransportSolverGetHCS(mt, &h));
  PetscCall(ImmixMultiHCSDerivatives(mix, &h, IMMIX_CUMULANT_EXACT, &der));
  PetscCall(ImmixMultiFirstOrderCooling(mix, &h, &zetaU, delta));
  PetscCall(ImmixSpatialNSFromMulti(mix, c, &der, zetaU, ns));
  PetscFunctionReturn(0);
}

static PetscErrorCode MultiEig(ImmixTransportSolver mt, const ImmixMixture *mix, ImmixSpatialSector sec, PetscReal k, PetscInt *n, PetscReal ev[][2])
{
  ImmixSpatialNSCoefficients ns;
  ImmixMultiCoefficients     c;
  PetscReal                  A[MAXN * MAXN];

  PetscFunctionBegin;
  PetscCall(MultiNS(mt, mix, &ns, &c));
  PetscCall(ImmixSpatialNavierStokesMatrixMulti(mix, &ns, sec, k, n, A));
  PetscCall(SortedEig(*n, A, ev));
  PetscFunctionReturn(0);
}

/* ---- s = 2 against the stored binary eigenvalues ---- */
typedef struct {
  PetscReal d, mu, x1, a11, a22, a12, k, ev[8], shear;
} BinaryRef;
/* printed by the binary ImmixSpatialNavierStokesMatrix + ImmixSpatialEig of commit 2f88d67
   (sorted as CmpEv; transverse: the 1x1 matrix), coefficients ImmixTransportComputeDirect exact */
static const BinaryRef bref[] = {
  {2, 5, 0.3, 0.9, 0.6, 0.9, 0.01, {0.04518765288925948, 0, -7.7834590305698393e-05, 0, -0.00031664974819358262, 0, -0.045258802512192324, 0}, 0.045395683435931013},
  {2, 5, 0.3, 0.9, 0.6, 0.9, 0.05, {0.039157821452724943, 0, -0.0019687273482219244, 0, -0.0091264373787208232, 0, -0.039703505761585357, 0}, 0.044158489267173445},
  {2, 5, 0.3, 0.9, 0.6, 0.9, 0.2, {-0.022694990479655217, 0, -0.029639132099323028, 0.046176639923740166, -0.029639132099323028, -0.046176639923740166, -0.10428032989454822, 0}, 0.024827330380336399},
  {2, 1, 0.3, 0.9, 0.6, 0.9, 0.01, {0.049465552603138979, 0, -5.7888154332800207e-05, 0, -0.00051498277410568308, 0, -0.049450628323481592, 0}, 0.049715677467340805},
  {2, 1, 0.3, 0.9, 0.6, 0.9, 0.05, {0.042701395942185985, 0, -0.0014472402579289243, 0, -0.018304963855468873, 0, -0.036897858048315524, 0}, 0.048352267034982424},
  {2, 1, 0.3, 0.9, 0.6, 0.9, 0.2, {-0.018566165115821338, 0, -0.02323303007816999, 0, -0.090689732159223269, 0.05075393553654306, -0.090689732159223269, -0.05075393553654306}, 0.027048979029382698},
  {3, 2, 0.3, 0.8, 0.8, 0.8, 0.01, {0.029435521924818582, 0, -9.8451619028119044e-05, 0, -0.00087992405808857217, 0, -0.028930212222167042, 0}, 0.02974461490505631},
  {3, 2, 0.3, 0.8, 0.8, 0.8, 0.05, {0.0217771197651477, 0, -0.0024610729563569415, 0, -0.015571348085209633, 0.02218426985604658, -0.015571348085209633, -0.02218426985604658}, 0.02795344057413876},
  {3, 2, 0.3, 0.8, 0.8, 0.8, 0.2, {-0.028910276155361393, 0, -0.039258318073616558, 0, -0.060528897778538905, 0.10581055163239556, -0.060528897778538905, -0.10581055163239556}, -3.3658346448001142e-05},
  {2, 0.2, 0.7, 0.5, 0.95, 0.7, 0.01, {0.058053317671306795, 0, -0.00010723594614891631, 0, -0.00023179805430736743, 0, -0.058458408529683668, 0}, 0.0582150811851673},
  {2, 0.2, 0.7, 0.5, 0.95, 0.7, 0.05, {0.053167463916499021, 0, -0.0028011924569670346, 0, -0.005205552511553177, 0, -0.063763840418808296, 0}, 0.056805208883568929},
  {2, 0.2, 0.7, 0.5, 0.95, 0.7, 0.2, {-0.00459321278781946, 0, -0.016197650966090528, 0.012484832690787494, -0.016197650966090528, -0.012484832690787494, -0.2606614288132707, 0}, 0.034775954171094393},
  {3, 10, 0.05, 0.7, 0.9, 0.6, 0.01, {0.018693508176404076, 0, -0.00017468962041070779, 0, -0.0018338068157364546, 0, -0.01795540700851021, 0}, 0.019235736518276047},
  {3, 10, 0.05, 0.7, 0.9, 0.6, 0.05, {0.013070091958106524, 0, -0.0043613700640818308, 0, -0.020234301800178562, 0.027295666687314469, -0.020234301800178562, -0.027295666687314469}, 0.016805241009165091},
  {3, 10, 0.05, 0.7, 0.9, 0.6, 0.2, {0.0044011436237578533, 0, -0.069820658540114627, 0, -0.11039356375184768, 0, -0.3323450286331146, 0}, -0.021171251320693592},
  {2, 1, 0.5, 0.8, 0.8, 0.8, 0.01, {0.044667670904700092, 0, -6.1728395061728397e-05, 0, -0.00056346818247258838, 0, -0.044516492036578689, 0}, 0.044944444444444454},
  {2, 1, 0.5, 0.8, 0.8, 0.8, 0.05, {0.037329960127173205, 0, -0.00154320987654321, 0, -0.023818596492976209, 0.01046566223622962, -0.023818596492976209, -0.01046566223622962}, 0.043611111111111121},
  {2, 1, 0.5, 0.8, 0.8, 0.8, 0.2, {-0.022493947613504144, 0, -0.02469135802469136, 0, -0.071210889063482108, 0.086314195524880247, -0.071210889063482108, -0.086314195524880247}, 0.022777777777777786},
};

static PetscErrorCode TestBinary(ImmixTransportSolver mt)
{
  Acc wrap = {0}, multi = {0};

  PetscFunctionBegin;
  for (size_t p = 0; p < sizeof bref / sizeof bref[0]; p++) {
    const BinaryRef *r   = &bref[p];
    ImmixMixture     mix = Mix((PetscInt)r->d, r->mu, r->x1, r->a11, r->a22, r->a12);
    ImmixTransport   tr;
    PetscReal        A[MAXN * MAXN], ev[MAXN][2], scale = 0;
    PetscInt         n;
    mix.ctx = ctx;
    for (int j = 0; j < 4; j++) scale = PetscMax(scale, PetscSqrtReal(PetscSqr(r->ev[2 * j]) + PetscSqr(r->ev[2 * j + 1])));
    /* binary coefficients through the wrapper (the same X.7 formula) */
    PetscCall(ImmixTransportComputeDirect(&mix, IMMIX_CUMULANT_EXACT, &tr));
    PetscCall(ImmixSpatialNavierStokesMatrix(&mix, &tr, IMMIX_SPATIAL_LONGITUDINAL, r->k, &n, A));
    PetscCall(SortedEig(n, A, ev));
    for (int j = 0; j < 4; j++) AccAdd(&wrap, ev[j][0], r->ev[2 * j], 1e-12, 1e-12 * scale), AccAdd(&wrap, ev[j][1], r->ev[2 * j + 1], 1e-12, 1e-12 * scale);
    PetscCall(ImmixSpatialNavierStokesMatrix(&mix, &tr, IMMIX_SPATIAL_TRANSVERSE, r->k, &n, A));
    AccAdd(&wrap, A[0], r->shear, 1e-12, 0);
    /* the s-species coefficients */
    PetscCall(MultiEig(mt, &mix, IMMIX_SPATIAL_LONGITUDINAL, r->k, &n, ev));
    CheckTrue("s = 2: longitudinal NS size 4", n == 4);
    for (int j = 0; j < 4; j++) AccAdd(&multi, ev[j][0], r->ev[2 * j], 1e-12, 1e-12 * scale), AccAdd(&multi, ev[j][1], r->ev[2 * j + 1], 1e-12, 1e-12 * scale);
    PetscCall(MultiEig(mt, &mix, IMMIX_SPATIAL_TRANSVERSE, r->k, &n, ev));
    AccAdd(&multi, ev[0][0], r->shear, 1e-12, 0);
  }
  AccCheck("s = 2: binary coefficients, X.7 for s species = stored binary NS eigenvalues (rtol 1e-12, atol 1e-12 max|ev|)", &wrap);
  AccCheck("s = 2: ImmixTransportSolver coefficients = stored binary NS eigenvalues (rtol 1e-12, atol 1e-12 max|ev|)", &multi);
  PetscFunctionReturn(0);
}

/* ---- splitting ---- */
/* tracer (self-)diffusion of species q in mix: a copy of q at x = 0 (index q of Split(mix, q, 0)),
   D_self = m_q D_qq/rho, its flux response to its own fraction gradient (M.7, M.18) */
static PetscErrorCode SelfDiffusion(ImmixTransportSolver mt, const ImmixMixture *mix, PetscInt q, PetscReal *Dself)
{
  ImmixMixture           imp = Split(mix, q, 0.0);
  ImmixMultiCoefficients c;

  PetscFunctionBegin;
  PetscCall(ImmixTransportSolverSolve(mt, &imp));
  PetscCall(ImmixTransportSolverGetCoefficients(mt, &c));
  *Dself = imp.m[q] * c.D[q][q] / imp.rho;
  PetscFunctionReturn(0);
}

static PetscErrorCode TestSplit(ImmixTransportSolver mt, const char *label, const ImmixMixture *o, PetscInt q, PetscReal f)
{
  ImmixMixture sp = Split(o, q, f);
  PetscReal    k[3] = {0.01, 0.05, 0.2}, Dself;
  Acc          same = {0}, extra = {0};
  char         name[256];

  PetscFunctionBegin;
  PetscCall(SelfDiffusion(mt, o, q, &Dself));
  for (int t = 0; t < 3; t++) {
    PetscReal a[MAXN][2], b[MAXN][2], want = -0.5 * o->mbar * k[t] * k[t] * Dself, scale = 0, best = PETSC_MAX_REAL;
    PetscInt  na, nb, jx = -1, c = 0;
    PetscCall(MultiEig(mt, o, IMMIX_SPATIAL_LONGITUDINAL, k[t], &na, a));
    PetscCall(MultiEig(mt, &sp, IMMIX_SPATIAL_LONGITUDINAL, k[t], &nb, b));
    CheckTrue("split: one more longitudinal NS eigenvalue", nb == na + 1);
    for (PetscInt j = 0; j < nb; j++) /* the extra one: nearest to the self-diffusion prediction */
      if (PetscAbsReal(b[j][0] - want) + PetscAbsReal(b[j][1]) < best) best = PetscAbsReal(b[j][0] - want) + PetscAbsReal(b[j][1]), jx = j;
    AccAdd(&extra, b[jx][0], want, 1e-10, 0);
    AccAdd(&extra, b[jx][1], 0, 0, 1e-14);
    for (PetscInt j = 0; j < na; j++) scale = PetscMax(scale, PetscSqrtReal(PetscSqr(a[j][0]) + PetscSqr(a[j][1])));
    for (PetscInt j = 0; j < nb; j++) {
      if (j == jx) continue;
      AccAdd(&same, b[j][0], a[c][0], 1e-12, 1e-12 * scale);
      AccAdd(&same, b[j][1], a[c][1], 1e-12, 1e-12 * scale);
      c++;
    }
    PetscCall(MultiEig(mt, o, IMMIX_SPATIAL_TRANSVERSE, k[t], &na, a));
    PetscCall(MultiEig(mt, &sp, IMMIX_SPATIAL_TRANSVERSE, k[t], &nb, b));
    AccAdd(&same, b[0][0], a[0][0], 1e-12, 0);
  }
  PetscCall(PetscSNPrintf(name, sizeof name, "split %s (species %d, f = %g): original NS eigenvalues unchanged (longitudinal and shear, k = 0.01, 0.05, 0.2; rtol 1e-12, atol 1e-12 max|ev|)", label, (int)q + 1, (double)f));
  AccCheck(name, &same);
  PetscCall(PetscSNPrintf(name, sizeof name, "split %s: extra eigenvalue = -(mbar/2) k^2 D_self, D_self = %.10g from a copy at x = 0 (rtol 1e-10)", label, (double)Dself));
  AccCheck(name, &extra);
  PetscFunctionReturn(0);
}

/* k^2 coefficients (Richardson from h, 2h) of the Boltzmann hydrodynamic modes */
static PetscErrorCode KineticC2(const ImmixMixture *mix, PetscInt N, PetscInt *n, PetscReal cb[], PetscReal cn[], char names[][16])
{
  ImmixSpatial      sp;
  PetscReal         h = 1e-3, k[2] = {1e-3, 2e-3};
  ImmixSpatialHydro out[2];

  PetscFunctionBegin;
  PetscCall(ImmixSpatialCreate(PETSC_COMM_SELF, &sp));
  PetscCall(ImmixSpatialSetDegree(sp, N));
  PetscCall(ImmixSpatialSetState(sp, mix));
  PetscCall(ImmixSpatialHydroModes(sp, 2, k, out));
  *n = out[0].n;
  for (PetscInt j = 0; j < out[0].n; j++) {
    cb[j] = (4 * (out[0].re[j] - out[0].s0[j]) / (h * h) - (out[1].re[j] - out[1].s0[j]) / (4 * h * h)) / 3;
    cn[j] = (4 * (out[0].ns_re[j] - out[0].s0[j]) / (h * h) - (out[1].ns_re[j] - out[1].s0[j]) / (4 * h * h)) / 3;
    PetscCall(PetscStrcpy(names[j], out[0].name[j]));
  }
  PetscCall(ImmixSpatialDestroy(&sp));
  PetscFunctionReturn(0);
}

/* the Boltzmann hierarchy of the split mixture has the extra mode with the same k^2 coefficient */
static PetscErrorCode TestSplitKinetic(ImmixTransportSolver mt, const ImmixMixture *o, PetscInt q)
{
  ImmixMixture sp = Split(o, q, 0.5);
  PetscReal    cb[MAXN], cn[MAXN], Dself, want, best = PETSC_MAX_REAL;
  PetscInt     n = 0, jb = 0;
  char         names[MAXN][16], name[256];

  PetscFunctionBegin;
  PetscCall(SelfDiffusion(mt, o, q, &Dself));
  want = -0.5 * o->mbar * Dself;
  PetscCall(KineticC2(&sp, 4, &n, cb, cn, names));
  for (PetscInt j = 0; j < n; j++)
    if (PetscAbsReal(cb[j] - want) < best) best = PetscAbsReal(cb[j] - want), jb = j;
  PetscCall(PetscSNPrintf(name, sizeof name, "split 2 -> 3 (species %d), Boltzmann N = 4: extra mode (%s) k^2 coefficient = -(mbar/2) D_self", (int)q + 1, names[jb]));
  CheckClose(name, cb[jb], want, 1e-6, 0);
  PetscFunctionReturn(0);
}

/* ---- s = 1 ---- */
static PetscErrorCode TestSingle(ImmixTransportSolver mt)
{
  PetscReal m[1] = {1}, x[1] = {1}, a1[1] = {1}, a8[1] = {0.8};
  PetscReal h = 1e-3, ev1[MAXN][2], ev2[MAXN][2];
  PetscInt  n = 0;

  PetscFunctionBegin;
  {
    /* elastic, d = 3: eta = 5/2, kappa = 75/8, rho = 1, mbar = 1/2 (docs/spatial.md sect. 4) */
    ImmixMixture mix = Species(3, 1, m, x, a1);
    PetscReal    cs, att, heat;
    PetscCall(MultiEig(mt, &mix, IMMIX_SPATIAL_LONGITUDINAL, h, &n, ev1));
    PetscCall(MultiEig(mt, &mix, IMMIX_SPATIAL_LONGITUDINAL, 2 * h, &n, ev2));
    CheckTrue("s = 1: longitudinal NS size 3 (density, pressure, velocity)", n == 3);
    cs   = ev1[0][1] / h;
    att  = (4 * ev1[0][0] / (h * h) - ev2[0][0] / (4 * h * h)) / 3;
    heat = (4 * ev1[2][0] / (h * h) - ev2[2][0] / (4 * h * h)) / 3;
    CheckClose("s = 1 elastic d = 3: sound speed Im s/k = sqrt(5/12)", cs, PetscSqrtReal(5.0 / 12), 1e-6, 0);
    CheckClose("s = 1 elastic d = 3: sound attenuation -[(4/3) eta/rho + (gamma-1) kappa/(n c_p)]/8 = -35/48", att, -35.0 / 48, 1e-6, 0);
    CheckClose("s = 1 elastic d = 3: heat mode -kappa/(4 n c_p) = -0.9375", heat, -0.9375, 1e-6, 0);
    PetscCall(MultiEig(mt, &mix, IMMIX_SPATIAL_TRANSVERSE, 0.1, &n, ev1));
    CheckClose("s = 1 elastic d = 3: shear -eta/(4 rho) k^2 = -0.625 k^2 (k = 0.1)", ev1[0][0] / 0.01, -0.625, 1e-12, 0);
  }
  for (PetscInt d = 2; d <= 3; d++) {
    /* inelastic: shear = -lambda/2 - eta mbar/(2 rho) k^2, eta = 1/(nu_eta - zeta/2), lambda = -zeta */
    ImmixMixture mix = Species(d, 1, m, x, a8);
    PetscReal    al = 0.8, zeta = (1 - al * al) / (2 * d), nueta = (1 + al) * (d + 1 - al) / (d * (d + 2)), eta = 1 / (nueta - 0.5 * zeta), k = 0.1;
    char         name[160];
    PetscCall(MultiEig(mt, &mix, IMMIX_SPATIAL_TRANSVERSE, k, &n, ev1));
    PetscCall(PetscSNPrintf(name, sizeof name, "s = 1 d = %d alpha = 0.8: shear = zeta/2 - eta (mbar/(2 rho)) k^2, eta = 1/(nu_eta - zeta/2) = %.10g", (int)d, (double)eta));
    CheckClose(name, ev1[0][0], 0.5 * zeta - eta * 0.25 * k * k, 1e-12, 0);
  }
  PetscFunctionReturn(0);
}

/* ---- small k: Boltzmann vs NS ---- */
static PetscErrorCode TestSmallK(const char *label, const ImmixMixture *mix, PetscBool temperature_k4)
{
  ImmixSpatial      sp;
  PetscReal         k[3] = {0.005, 0.01, 0.02};
  ImmixSpatialHydro out[3];

  PetscFunctionBegin;
  PetscCall(ImmixSpatialCreate(PETSC_COMM_SELF, &sp));
  PetscCall(ImmixSpatialSetDegree(sp, 4));
  PetscCall(ImmixSpatialSetState(sp, mix));
  PetscCall(ImmixSpatialHydroModes(sp, 3, k, out));
  CheckTrue("small k: NS prediction available", out[0].has_ns);
  for (PetscInt j = 0; j < out[0].n; j++) {
    PetscReal e[3], r1, r2;
    char      name[256];
    for (int t = 0; t < 3; t++) e[t] = PetscSqrtReal(PetscSqr(out[t].re[j] - out[t].ns_re[j]) + PetscSqr(out[t].im[j] - out[t].ns_im[j]));
    r1 = e[2] / e[1];
    r2 = e[1] / e[0];
    if (!strcmp(out[0].name[j], "temperature") && !temperature_k4) {
      /* e = A k^2 + B k^4: A k0^2 = (16 e0 - e1)/12 (k1 = 2 k0) */
      PetscReal A = (16 * e[0] - e[1]) / (12 * k[0] * k[0]);
      PetscCall(PetscSNPrintf(name, sizeof name, "%s: temperature mode |B - NS| = %.2e, %.2e, %.2e is O(k^2) (zeta^(2), not in NS): ratio(0.01/0.005) %.3f in [3.5, 5.5], k^2 gap %.6g", label, (double)e[0], (double)e[1], (double)e[2], (double)r2, (double)A));
      CheckTrue(name, r2 > 3.5 && r2 < 5.5);
    } else {
      PetscCall(PetscSNPrintf(name, sizeof name, "%s: mode %" PetscInt_FMT " (%s) |B - NS| = %.2e, %.2e, %.2e at k = 0.005, 0.01, 0.02: O(k^3) or higher (ratios %.2f, %.2f > 7)", label, j, out[0].name[j], (double)e[0], (double)e[1], (double)e[2], (double)r1, (double)r2));
      CheckTrue(name, r1 > 7 && r2 > 7);
    }
  }
  PetscCall(ImmixSpatialDestroy(&sp));
  PetscFunctionReturn(0);
}

/* ---- permutations ---- */
static PetscErrorCode TestPermutations(ImmixTransportSolver mt, PetscInt d, PetscInt s, const PetscReal M[], const PetscReal x[], const PetscReal a[][IMMIX_MAXS], PetscInt np, const PetscInt perms[][IMMIX_MAXS])
{
  ImmixMixture ref;
  PetscReal    up[IMMIX_MAXS * (IMMIX_MAXS + 1) / 2], k = 0.05, mref, evr[MAXN][2], evs[MAXN][2];
  PetscInt     nr, ns, c = 0;
  Acc          acc = {0};
  char         name[160];

  PetscFunctionBegin;
  for (PetscInt i = 0; i < s; i++)
    for (PetscInt j = i; j < s; j++) up[c++] = a[i][j];
  ref  = Species(d, s, M, x, up);
  mref = ref.mbar * M[s - 1]; /* physical mbar (masses M in one unit) */
  PetscCall(MultiEig(mt, &ref, IMMIX_SPATIAL_LONGITUDINAL, k, &nr, evr));
  for (PetscInt p = 0; p < np; p++) {
    PetscReal    Mp[IMMIX_MAXS], xp[IMMIX_MAXS], kp;
    ImmixMixture mix;
    c = 0;
    for (PetscInt i = 0; i < s; i++) Mp[i] = M[perms[p][i]], xp[i] = x[perms[p][i]];
    for (PetscInt i = 0; i < s; i++)
      for (PetscInt j = i; j < s; j++) up[c++] = a[perms[p][i]][perms[p][j]];
    mix = Species(d, s, Mp, xp, up);
    /* the same physical k: k l with l = v0/nu, v0 = sqrt(2T/mbar) (X.2) */
    kp = k * PetscSqrtReal(mref / (mix.mbar * Mp[s - 1]));
    PetscCall(MultiEig(mt, &mix, IMMIX_SPATIAL_LONGITUDINAL, kp, &ns, evs));
    for (PetscInt j = 0; j < nr; j++) AccAdd(&acc, evs[j][0], evr[j][0], 1e-11, 1e-13), AccAdd(&acc, evs[j][1], evr[j][1], 1e-11, 1e-13);
    PetscCall(MultiEig(mt, &ref, IMMIX_SPATIAL_TRANSVERSE, k, &nr, evr));
    PetscCall(MultiEig(mt, &mix, IMMIX_SPATIAL_TRANSVERSE, kp, &ns, evs));
    AccAdd(&acc, evs[0][0], evr[0][0], 1e-11, 1e-13);
    PetscCall(MultiEig(mt, &ref, IMMIX_SPATIAL_LONGITUDINAL, k, &nr, evr));
  }
  PetscCall(PetscSNPrintf(name, sizeof name, "permutations s = %d (%d relabellings, same physical k): NS eigenvalues unchanged (rtol 1e-11)", (int)s, (int)np));
  AccCheck(name, &acc);
  PetscFunctionReturn(0);
}

/* ---- first-order cooling ---- */
static PetscErrorCode TestCooling(void)
{
  PetscFunctionBegin;
  {
    /* s = 2 with a nonzero source S = (1, -1): delta_1 = 1/((d/2)(lambda/2 - K)), zeta_U = -s delta_1 (T.10.3-T.10.5) */
    ImmixMixture  mix = Mix(2, 5, 0.3, 0.9, 0.6, 0.9);
    ImmixMultiHCS h;
    ImmixHCS      hb;
    PetscReal     Q[2][2], sq, K, S[2] = {1, -1}, delta[2], zetaU, want;
    mix.ctx = ctx;
    PetscCall(ImmixMultiHCSCompute(&mix, &h));
    PetscCall(ImmixHCSCompute(&mix, &hb));
    PetscCall(ImmixHCSSecondDegreeMatrix(&mix, Q));
    ImmixTransportScalarOperator(&mix, Q, hb.p, &sq, &K);
    want = 1 / (0.5 * mix.d * (0.5 * hb.lambda - K));
    PetscCall(ImmixMultiFirstOrderScalarSolve(&mix, &h, S, delta, &zetaU));
    CheckClose("first-order cooling s = 2, S = (1,-1): delta_1 (M.21) = 1/((d/2)(lambda/2 - K)) (T.10.4)", delta[0], want, 1e-12, 0);
    CheckClose("first-order cooling s = 2: delta_2 = -delta_1 (sum free)", delta[1], -want, 1e-12, 0);
    CheckClose("first-order cooling s = 2: zeta_U (M.20) = -s delta_1 (T.10.5)", zetaU, -sq * want, 1e-12, 1e-15);
  }
  for (int e = 0; e < 2; e++) {
    Acc  acc = {0};
    char name[160];
    for (int p = 0; p < 20; p++) {
      ImmixMixture  mix = RandomMixture(3 + p % 2, 2 + p % 2);
      ImmixMultiHCS h;
      PetscReal     delta[IMMIX_MAXS], zetaU;
      if (e) {
        PetscReal m[IMMIX_MAXS], x[IMMIX_MAXS], up[IMMIX_MAXS * (IMMIX_MAXS + 1) / 2];
        for (PetscInt i = 0; i < mix.s; i++) m[i] = mix.m[i], x[i] = mix.x[i];
        for (PetscInt i = 0; i < mix.s * (mix.s + 1) / 2; i++) up[i] = 1;
        mix = Species(mix.d, mix.s, m, x, up);
      }
      PetscCall(ImmixMultiHCSCompute(&mix, &h));
      PetscCall(ImmixMultiFirstOrderCooling(&mix, &h, &zetaU, delta));
      AccAdd(&acc, zetaU, 0, 0, 1e-13);
      for (PetscInt i = 0; i < mix.s; i++) AccAdd(&acc, delta[i], 0, 0, 1e-13);
    }
    PetscCall(PetscSNPrintf(name, sizeof name, "first-order cooling, 20 random %s mixtures s = 3, 4: zeta_U = delta_i = 0 (M.19; atol 1e-13)", e ? "elastic" : "inelastic"));
    AccCheck(name, &acc);
  }
  PetscFunctionReturn(0);
}

int main(int argc, char **argv)
{
  ImmixTransportSolver mt;

  PetscCall(SlepcInitialize(&argc, &argv, NULL, NULL));
  PetscCall(ImmixContextCreate(PETSC_COMM_SELF, &ctx));
  (void)RandomBinary; /* shared helper (multi_common.h) not used here */
  PetscCall(ImmixTransportSolverCreate(PETSC_COMM_SELF, &mt));
  PetscCall(ImmixTransportSolverSetCumulant(mt, IMMIX_CUMULANT_EXACT));
  PetscCall(TestBinary(mt));
  PetscCall(TestCooling());
  PetscCall(TestSingle(mt));
  {
    PetscReal    m1[1] = {1}, x1[1] = {1}, a1[1] = {0.8};
    ImmixMixture one = Species(3, 1, m1, x1, a1);
    ImmixMixture fig3 = Mix(2, 5, 0.3, 0.9, 0.6, 0.9);
    PetscReal    m3[3] = {0.5, 2, 1}, x3[3] = {0.2, 0.3, 0.5}, a3[6] = {0.9, 0.8, 0.85, 0.7, 0.75, 0.95};
    ImmixMixture tern;
    fig3.ctx = ctx;
    tern     = Species(2, 3, m3, x3, a3);
    PetscCall(TestSplit(mt, "1 -> 2", &one, 0, 0.5));
    PetscCall(TestSplit(mt, "2 -> 3", &fig3, 0, 0.5));
    PetscCall(TestSplit(mt, "2 -> 3", &fig3, 1, 0.5));
    PetscCall(TestSplit(mt, "3 -> 4", &tern, 1, 0.3));
    PetscCall(TestSplit(mt, "3 -> 4", &tern, 2, 0.5));
    PetscCall(TestSplitKinetic(mt, &fig3, 0));
    PetscCall(TestSmallK("ternary d = 2 (m = 0.5, 2, 1), N = 4", &tern, PETSC_FALSE));
    {
      PetscReal    m[3] = {1, 1, 1}, x[3] = {0.2, 0.3, 0.5}, a[6] = {0.8, 0.8, 0.8, 0.8, 0.8, 0.8};
      ImmixMixture same = Species(2, 3, m, x, a);
      PetscCall(TestSmallK("ternary of identical species d = 2, N = 4", &same, PETSC_TRUE));
    }
  }
  {
    PetscReal      M[4] = {3, 0.7, 1.6, 2.2}, x[4] = {0.15, 0.35, 0.3, 0.2}, a[IMMIX_MAXS][IMMIX_MAXS] = {{0}};
    PetscReal      up[10] = {0.9, 0.8, 0.85, 0.7, 0.75, 0.95, 0.6, 0.88, 0.72, 0.8};
    const PetscInt p3[6][IMMIX_MAXS] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
    const PetscInt p4[3][IMMIX_MAXS] = {{3, 2, 1, 0}, {1, 3, 0, 2}, {2, 0, 3, 1}};
    PetscInt       c = 0;
    PetscReal      x3[3] = {0.2, 0.5, 0.3};
    for (PetscInt i = 0; i < 4; i++)
      for (PetscInt j = i; j < 4; j++) a[i][j] = a[j][i] = up[c++];
    PetscCall(TestPermutations(mt, 2, 3, M, x3, a, 6, p3));
    PetscCall(TestPermutations(mt, 3, 4, M, x, a, 3, p4));
  }
  PetscCall(ImmixTransportSolverDestroy(&mt));
  PetscCall(ImmixContextDestroy(&ctx));
  {
    int rc = CheckSummary("test_spatial_multi");
    PetscCall(SlepcFinalize());
    return rc;
  }
}
