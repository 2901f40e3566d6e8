/*
   Spectrum of the linearised operator (src/spectrum/spectrum.c) against independent routes:
   - elastic, mechanically equivalent species (one gas labelled twice): the eigenvalues on
     Y_ell V^(2n) are the Maxwell-molecule ones of this sigma-isotropic kernel, derived in
     docs/spectrum.md by Funk-Hecke (Gegenbauer), lambda_{n,ell} = c_par + c_perp - 1 -
     delta_{n0} delta_{ell0} (the gas) and c_perp - 1 (the labels), d = 2..5, n <= 3, ell <= 4
   - degree-2, ell = 0 block: {lambda/2, -sqrt((A11-A22)^2 + 4 A12 A21)/d} (eqs. 3.5-3.7)
   - degree-4, ell = 0 block: eigenvalues of the HCS module's L (eq. 3.12)
   - degree 1, ell = 1: {-lambda/2, -nu_D - lambda/2} with nu_D of seed eq. b4
   - degree 2, ell = 2: -eig(tau) - lambda with tau_ij of seed eqs. b7, b8
   - degree 1 and 3 (ell = 1), degree 2 (ell = 2) against the transport module's
     collision matrices (Lmass, chi, tau)
   - the sector and the unreduced Cartesian assemblies give the same spectrum as the
     2x2 blocks, with multiplicities dim H_ell (the block reduction loses nothing)
   - exact eigenvectors of the full sector matrices (off-diagonal blocks, nu term):
     temperature (HCS at another temperature, eigenvalue lambda/2) and Galilean boost
     (momentum, -lambda/2), up to degree 6
   - labels: 2 densities, 1 momentum, 1 temperature per state point
   - tracer limit: the degree-2 kinetic rate is -|lambda1^(0) - lambda2^(0)| and closes at mu_pm
*/
#include <immix/spectrum.h>
#include <immix/hcs.h>
#include <immix/transport.h>
#include <slepcsys.h>
#include "check.h"
#include "fixtures.h"

/* ---- closed form of the elastic single gas (docs/spectrum.md, "Elastic closed form") ---- */
static double Tmoment(int d, int m) /* <t^(2m)> over the sphere, t = sigma.e */
{
  double r = 1;
  for (int i = 0; i < m; i++) r *= (2.0 * i + 1) / (d + 2.0 * i);
  return r;
}

static double Choose(int n, int k)
{
  double r = 1;
  for (int i = 1; i <= k; i++) r = r * (n - k + i) / i;
  return r;
}

/* coefficients g[0..ell] of G_ell(s) = C_ell^((d-2)/2)(s)/C_ell^((d-2)/2)(1) (d = 2: T_ell) */
static void Gegenbauer(int d, int ell, double g[])
{
  double c[3][20] = {{0}}, b = 0.5 * (d - 2), norm = 0;
  c[0][0] = 1;
  if (ell >= 1) {
    if (d == 2) c[1][1] = 1;
    else c[1][1] = 2 * b;
  }
  for (int n = 2; n <= ell; n++) {
    double *cn = c[n % 3], *c1 = c[(n - 1) % 3], *c2 = c[(n - 2) % 3];
    for (int j = 0; j < 20; j++) cn[j] = 0;
    for (int j = 0; j <= n; j++) {
      if (d == 2) cn[j] = (j ? 2 * c1[j - 1] : 0) - c2[j]; /* T_n = 2 s T_{n-1} - T_{n-2} */
      else cn[j] = ((j ? 2 * (n + b - 1) * c1[j - 1] : 0) - (n + 2 * b - 2) * c2[j]) / n;
    }
  }
  for (int j = 0; j <= ell; j++) norm += c[ell % 3][j];
  for (int j = 0; j <= ell; j++) g[j] = c[ell % 3][j] / norm;
}

static void ElasticClosedForm(int d, int n, int ell, double *gas, double *label)
{
  double g[20], cpar = 0, cperp = 0;
  Gegenbauer(d, ell, g);
  for (int j = 0; j <= ell; j++) {
    if (g[j] == 0 || (ell + j) % 2) continue;
    /* parallel: < t^(2n+ell) t^j > */
    cpar += g[j] * Tmoment(d, (2 * n + ell + j) / 2);
    /* perpendicular: < (1-t^2)^(n + (ell+j)/2) > */
    {
      int p = n + (ell + j) / 2;
      for (int r = 0; r <= p; r++) cperp += g[j] * Choose(p, r) * ((r % 2) ? -1 : 1) * Tmoment(d, r);
    }
  }
  *gas   = cpar + cperp - 1 - (n == 0 && ell == 0 ? 1 : 0);
  *label = cperp - 1;
}

static ImmixSpectrumBasis basis_ = IMMIX_BASIS_MONOMIAL; /* the closed-form checks run in both bases */

static PetscErrorCode BlockEig(const ImmixMixture *m, const ImmixHierarchy *H, PetscInt q, PetscInt ell, PetscReal ev[2], PetscReal *im)
{
  PetscReal A[IMMIX_MAXS][IMMIX_MAXS], B[2][2];
  PetscFunctionBegin;
  PetscCall(ImmixSpectrumDiagonalBlock(m, H, basis_, q, ell, A));
  for (int i = 0; i < 2; i++)
    for (int j = 0; j < 2; j++) B[i][j] = A[i][j];
  PetscCall(ImmixEig2(B, ev, im));
  PetscFunctionReturn(0);
}

static void CheckPair(const char *name, const PetscReal got[2], double w0, double w1, double rtol, double atol)
{
  double hi = PetscMax(w0, w1), lo = PetscMin(w0, w1);
  char   nm[200];
  snprintf(nm, sizeof(nm), "%s [larger]", name);
  CheckClose(nm, got[0], hi, rtol, atol);
  snprintf(nm, sizeof(nm), "%s [smaller]", name);
  CheckClose(nm, got[1], lo, rtol, atol);
}

/* every eigenvalue of the modes list of a reference assembly appears in `other` with the
   expected multiplicity (ties: eigenvalues within tol are pooled) */
static PetscErrorCode CompareAssemblies(const ImmixMixture *m, PetscInt N, ImmixSpectrumAssembly other, const char *label)
{
  ImmixSpectrum    a, b;
  const ImmixMode *ma, *mb;
  PetscInt         na, nb, total = 0, bad = 0;
  char             name[200];

  PetscFunctionBegin;
  PetscCall(ImmixSpectrumCreate(PETSC_COMM_SELF, &a));
  PetscCall(ImmixSpectrumCreate(PETSC_COMM_SELF, &b));
  PetscCall(ImmixSpectrumSetDegree(a, N));
  PetscCall(ImmixSpectrumSetDegree(b, N));
  PetscCall(ImmixSpectrumSetAssembly(b, other));
  PetscCall(ImmixSpectrumCompute(a, m));
  PetscCall(ImmixSpectrumCompute(b, m));
  PetscCall(ImmixSpectrumGetModes(a, &na, &ma));
  PetscCall(ImmixSpectrumGetModes(b, &nb, &mb));
  for (PetscInt k = 0; k < na; k++) total += other == IMMIX_ASSEMBLY_CARTESIAN ? ma[k].multiplicity : 1;
  PetscCall(PetscSNPrintf(name, sizeof(name), "%s: %s assembly has %d eigenvalues = sum of block multiplicities", label, ImmixSpectrumAssemblies[other], (int)total));
  CheckTrue(name, nb == total);
  for (PetscInt k = 0; k < na; k++) {
    PetscInt want = 0, got = 0;
    for (PetscInt s = 0; s < na; s++)
      if (PetscAbsReal(ma[s].re - ma[k].re) < 1e-9) want += other == IMMIX_ASSEMBLY_CARTESIAN ? ma[s].multiplicity : 1;
    for (PetscInt s = 0; s < nb; s++)
      if (PetscAbsReal(mb[s].re - ma[k].re) < 1e-9 && PetscAbsReal(mb[s].im) < 1e-9) got++;
    if (got != want) {
      bad++;
      printf("  mismatch at %.12g: block count %d, %s count %d\n", (double)ma[k].re, (int)want, ImmixSpectrumAssemblies[other], (int)got);
    }
  }
  PetscCall(PetscSNPrintf(name, sizeof(name), "%s: every block eigenvalue found in the %s assembly with its multiplicity", label, ImmixSpectrumAssemblies[other]));
  CheckTrue(name, bad == 0);
  /* labels: same numbers of hydrodynamic modes (cartesian: d momentum copies) */
  {
    PetscInt ha = 0, hb = 0;
    for (PetscInt k = 0; k < na; k++) ha += ma[k].hydrodynamic ? (other == IMMIX_ASSEMBLY_CARTESIAN ? ma[k].multiplicity : 1) : 0;
    for (PetscInt k = 0; k < nb; k++) hb += mb[k].hydrodynamic;
    PetscCall(PetscSNPrintf(name, sizeof(name), "%s: %s assembly labels the same hydrodynamic modes (%d)", label, ImmixSpectrumAssemblies[other], (int)ha));
    CheckTrue(name, ha == hb);
  }
  PetscCall(ImmixSpectrumDestroy(&a));
  PetscCall(ImmixSpectrumDestroy(&b));
  PetscFunctionReturn(0);
}

/* exact eigenvectors of the full sector matrices */
static PetscErrorCode ExactEigenvectors(const ImmixMixture *m, PetscInt N, const char *label)
{
  ImmixHierarchy H;
  char           name[200];

  PetscFunctionBegin;
  PetscCall(ImmixHierarchyCompute(m, N / 2, &H));
  for (PetscInt ell = 0; ell <= 1; ell++) {
    PetscInt  n = ImmixSpectrumSectorSize(2, ell, N);
    Mat       A;
    Vec       r, Ar;
    PetscReal ev = ell == 0 ? 0.5 * H.lambda : -0.5 * H.lambda, nr, nres;
    PetscCall(MatCreateSeqDense(PETSC_COMM_SELF, n, n, NULL, &A));
    PetscCall(ImmixSpectrumSectorMatrix(m, &H, ell, N, A));
    PetscCall(MatCreateVecs(A, &r, &Ar));
    for (PetscInt k = 0; 2 * k + ell <= N; k++)
      for (PetscInt i = 0; i < 2; i++) /* temperature: k M_k; boost: (1 + 2k/d) M_k */
        PetscCall(VecSetValue(r, 2 * k + i, ell == 0 ? k * H.M[i][k] : (1 + 2.0 * k / m->d) * H.M[i][k], INSERT_VALUES));
    PetscCall(VecAssemblyBegin(r));
    PetscCall(VecAssemblyEnd(r));
    PetscCall(MatMult(A, r, Ar));
    PetscCall(VecAXPY(Ar, -ev, r));
    PetscCall(VecNorm(r, NORM_INFINITY, &nr));
    PetscCall(VecNorm(Ar, NORM_INFINITY, &nres));
    PetscCall(PetscSNPrintf(name, sizeof(name), "%s: %s is an exact eigenvector of the ell = %d sector to degree %d (|A r - ev r|/|r|)", label, ell == 0 ? "HCS at another temperature" : "Galilean boost", (int)ell, (int)N));
    CheckClose(name, nres / nr, 0, 0, 1e-12);
    PetscCall(VecDestroy(&r));
    PetscCall(VecDestroy(&Ar));
    PetscCall(MatDestroy(&A));
  }
  PetscFunctionReturn(0);
}

static PetscErrorCode ClosedFormBlocks(const ImmixMixture *m, const char *label)
{
  ImmixHierarchy H;
  ImmixHCS       h;
  PetscReal      ev[2], im;
  char           name[200];
  double         d = m->d, x1 = m->x[0], x2 = m->x[1], b12 = m->beta[0][1], b21 = m->beta[1][0], mu = m->mu;
  double         a11 = m->alpha[0][0], a22 = m->alpha[1][1];

  PetscFunctionBegin;
  PetscCall(ImmixHierarchyCompute(m, 2, &H));
  PetscCall(ImmixHCSCompute(m, &h));
  {
    /* degree 2, ell = 0: eqs. 3.5-3.7 */
    double A11 = x1 / 2 * (1 - a11 * a11) + x2 / 4 * (1 + b12) * (3 - b12), A22 = x2 / 2 * (1 - a22 * a22) + x1 / 4 * (1 + b21) * (3 - b21);
    double A12 = -x1 / 4 * mu * (1 + b12) * (1 + b12), A21 = -x2 / 4 / mu * (1 + b21) * (1 + b21);
    double gap = sqrt((A11 - A22) * (A11 - A22) + 4 * A12 * A21) / d;
    PetscCall(BlockEig(m, &H, 2, 0, ev, &im));
    PetscCall(PetscSNPrintf(name, sizeof(name), "%s: (2,0) block = {lambda/2, -sqrt((A11-A22)^2+4A12A21)/d} (eqs. 3.5-3.7)", label));
    CheckPair(name, ev, 0.5 * h.lambda, -gap, 1e-10, 1e-13);
  }
  {
    /* degree 4, ell = 0: the HCS module's L */
    PetscReal hv[2], him;
    PetscCall(ImmixEig2(h.L, hv, &him));
    PetscCall(BlockEig(m, &H, 4, 0, ev, &im));
    PetscCall(PetscSNPrintf(name, sizeof(name), "%s: (4,0) block = eig(L) of the HCS module (eq. 3.12)", label));
    CheckPair(name, ev, hv[0], hv[1], 1e-10, 1e-13);
  }
  {
    /* degree 1, ell = 1: nu_D of eq. b4 */
    double nuD = m->rho * x2 / (d * x2 * m->m[1]) * m->mred[1][0] * (1 + m->alpha[0][1]);
    PetscCall(BlockEig(m, &H, 1, 1, ev, &im));
    PetscCall(PetscSNPrintf(name, sizeof(name), "%s: (1,1) block = {-lambda/2, -nu_D - lambda/2} (eq. b4)", label));
    CheckPair(name, ev, -0.5 * h.lambda, -nuD - 0.5 * h.lambda, 1e-10, 1e-13);
  }
  {
    /* degree 2, ell = 2: tau_ij of eqs. b7, b8 (tau_22, tau_21 by 1 <-> 2).  Eq. b7 as
       printed has 2 x2/d in the cross term: a misprint, the factor is x2/d (with 2 x2/d
       the mechanically equivalent mixture would not reproduce the single-gas shear rate,
       and the elastic tagged-particle rate 2(d+1)/(d(d+2)) of the Funk-Hecke closed form
       fails; docs/spectrum.md, "Checks against the paper") */
    PetscReal T[2][2], tv[2], tim;
    T[0][0] = x1 / (d * (d + 2)) * (1 + a11) * (d + 1 - a11) + x2 / d * (1 + b12) * (1 - (1 + b12) / (2 * (d + 2)));
    T[1][1] = x2 / (d * (d + 2)) * (1 + a22) * (d + 1 - a22) + x1 / d * (1 + b21) * (1 - (1 + b21) / (2 * (d + 2)));
    T[0][1] = -x1 * mu / (2 * d * (d + 2)) * (1 + b12) * (1 + b12);
    T[1][0] = -x2 / mu / (2 * d * (d + 2)) * (1 + b21) * (1 + b21);
    PetscCall(ImmixEig2(T, tv, &tim));
    PetscCall(BlockEig(m, &H, 2, 2, ev, &im));
    PetscCall(PetscSNPrintf(name, sizeof(name), "%s: (2,2) block = -eig(tau) - lambda (eqs. b7 corrected, b8)", label));
    CheckPair(name, ev, -tv[0] - h.lambda, -tv[1] - h.lambda, 1e-10, 1e-13);
  }
  if (m->x1 > 0 && m->x1 < 1) { /* transport module's collision matrices */
    ImmixTransportSystems s;
    PetscReal             Mm[2][2], tv[2], tim;
    PetscCall(ImmixTransportAssemble(m, IMMIX_CUMULANT_GAUSSIAN, &s));
    for (int i = 0; i < 2; i++)
      for (int j = 0; j < 2; j++) Mm[i][j] = -s.Lmass[i][j];
    PetscCall(ImmixEig2(Mm, tv, &tim));
    PetscCall(BlockEig(m, &H, 1, 1, ev, &im));
    PetscCall(PetscSNPrintf(name, sizeof(name), "%s: (1,1) block = eig(-Lmass) - lambda/2 (transport module)", label));
    CheckPair(name, ev, tv[0] - 0.5 * h.lambda, tv[1] - 0.5 * h.lambda, 1e-10, 1e-13);
    for (int i = 0; i < 2; i++)
      for (int j = 0; j < 2; j++) Mm[i][j] = -s.tau[i][j];
    PetscCall(ImmixEig2(Mm, tv, &tim));
    PetscCall(BlockEig(m, &H, 2, 2, ev, &im));
    PetscCall(PetscSNPrintf(name, sizeof(name), "%s: (2,2) block = eig(-tau) - lambda (transport module)", label));
    CheckPair(name, ev, tv[0] - h.lambda, tv[1] - h.lambda, 1e-10, 1e-13);
    for (int i = 0; i < 2; i++)
      for (int j = 0; j < 2; j++) Mm[i][j] = -s.chi[i][j];
    PetscCall(ImmixEig2(Mm, tv, &tim));
    PetscCall(BlockEig(m, &H, 3, 1, ev, &im));
    PetscCall(PetscSNPrintf(name, sizeof(name), "%s: (3,1) block = eig(-chi) - 3 lambda/2 (transport module, heat flux)", label));
    CheckPair(name, ev, tv[0] - 1.5 * h.lambda, tv[1] - 1.5 * h.lambda, 1e-10, 1e-13);
  }
  PetscFunctionReturn(0);
}

/* dim H_ell (ImmixHarmonicDimension): harmonic homogeneous polynomials of degree ell in d
   variables = (monomials of degree ell) - (monomials of degree ell - 2), the Laplacian mapping
   the first onto the second; monomials counted here by enumeration (d = 1: 1, 1, 0, 0, ...) */
static int CountMonomials(int d, int q)
{
  int n = 0, e[8] = {0};
  if (q < 0) return 0;
  if (d == 1) return 1;
  for (;;) { /* exponents e[0..d-2] >= 0 with sum <= q, the last takes the rest */
    int sum = 0, k;
    for (k = 0; k < d - 1; k++) sum += e[k];
    if (sum <= q) n++;
    for (k = 0; k < d - 1; k++) {
      if (++e[k] <= q) break;
      e[k] = 0;
    }
    if (k == d - 1) return n;
  }
}

static void TestHarmonicDimension(void)
{
  int bad = 0, n = 0;
  for (int d = 1; d <= 5; d++)
    for (int ell = 0; ell <= 8; ell++, n++)
      if (ImmixHarmonicDimension(d, ell) != CountMonomials(d, ell) - CountMonomials(d, ell - 2)) bad++;
  CheckRecord(bad == 0, "dim H_ell = #monomials(ell) - #monomials(ell - 2), counted, d = 1..5, ell = 0..8", "%g of %g differ%.0s", bad, n, 0);
}

int main(int argc, char **argv)
{
  PetscCall(SlepcInitialize(&argc, &argv, NULL, NULL));
  TestHarmonicDimension();
  /* elastic closed form, block by block */
  for (int d = 2; d <= 5; d++) {
    ImmixMixture   m = Mix(d, 1.0, 0.35, 1, 1, 1);
    ImmixHierarchy H;
    PetscCall(ImmixHierarchyCompute(&m, 1, &H));
    for (int n = 0; n <= 3; n++)
      for (int ell = 0; ell <= 4 && 2 * n + ell <= 9; ell++) {
        PetscReal ev[2], im;
        double    gas, lab;
        char      name[160];
        ElasticClosedForm(d, n, ell, &gas, &lab);
        PetscCall(BlockEig(&m, &H, 2 * n + ell, ell, ev, &im));
        PetscCall(PetscSNPrintf(name, sizeof(name), "elastic d=%d n=%d ell=%d: Maxwell-molecule eigenvalues (gas %.6f, label %.6f)", d, n, ell, gas, lab));
        CheckPair(name, ev, gas, lab, 1e-11, 1e-13);
      }
  }
  /* the classical special values: momentum and energy conserved, self-diffusion 1/d,
     viscosity 2/(d+2) (elastic Maxwell molecules with isotropic scattering) */
  for (int d = 2; d <= 4; d++) {
    double gas, lab;
    ElasticClosedForm(d, 0, 1, &gas, &lab);
    CheckClose("closed form: momentum conserved", gas, 0, 0, 1e-15);
    CheckClose("closed form: self-diffusion rate 1/d", lab, -1.0 / d, 1e-14, 0);
    ElasticClosedForm(d, 1, 0, &gas, &lab);
    CheckClose("closed form: energy conserved", gas, 0, 0, 1e-15);
    ElasticClosedForm(d, 0, 2, &gas, &lab);
    CheckClose("closed form: shear rate 2/(d+2)", gas, -2.0 / (d + 2), 1e-14, 0);
  }
  /* closed-form blocks and transport module */
  {
    ImmixMixture m[] = {Mix(3, 2.0, 0.3, 0.8, 0.7, 0.9), Mix(2, 0.3, 0.6, 0.95, 0.5, 0.7), Mix(3, 5.0, 1e-4, 0.8, 0.8, 0.8), Mix(2, 20.0, 1e-4, 0.9, 0.6, 0.9), Mix(2, 3.0, 0.0, 0.9, 0.6, 0.9), Mix(4, 0.6, 0.5, 0.5, 0.9, 0.7)};
    const char  *lab[] = {"d=3 mu=2 x1=0.3", "d=2 mu=0.3 x1=0.6", "fig2 mu=5 x1=1e-4", "fig3 mu=20 x1=1e-4 (ordered)", "fig3 mu=3 x1=0", "d=4 mu=0.6 x1=0.5"};
    for (basis_ = IMMIX_BASIS_SONINE; basis_ <= IMMIX_BASIS_MONOMIAL; basis_++) {
      printf("INFO closed-form blocks in the %s basis\n", ImmixSpectrumBases[basis_]);
      for (size_t k = 0; k < sizeof(m) / sizeof(m[0]); k++) PetscCall(ClosedFormBlocks(&m[k], lab[k]));
    }
    basis_ = IMMIX_BASIS_MONOMIAL;
  }
  /* assemblies agree; exact eigenvectors of the full sector matrices */
  {
    ImmixMixture a = Mix(3, 2.0, 0.3, 0.8, 0.7, 0.9), b = Mix(2, 0.4, 0.6, 0.95, 0.9, 0.8), c = Mix(4, 1.5, 0.2, 0.9, 0.9, 0.9);
    PetscCall(CompareAssemblies(&a, 4, IMMIX_ASSEMBLY_SECTOR, "d=3 N=4"));
    PetscCall(CompareAssemblies(&a, 4, IMMIX_ASSEMBLY_CARTESIAN, "d=3 N=4"));
    PetscCall(CompareAssemblies(&b, 6, IMMIX_ASSEMBLY_SECTOR, "d=2 N=6"));
    PetscCall(CompareAssemblies(&b, 6, IMMIX_ASSEMBLY_CARTESIAN, "d=2 N=6"));
    PetscCall(CompareAssemblies(&c, 3, IMMIX_ASSEMBLY_CARTESIAN, "d=4 N=3"));
    PetscCall(ExactEigenvectors(&a, 6, "d=3 mu=2 x1=0.3"));
    PetscCall(ExactEigenvectors(&b, 6, "d=2 mu=0.4 x1=0.6"));
    PetscCall(ExactEigenvectors(&c, 4, "d=4 mu=1.5 x1=0.2"));
  }
  /* labels and object reuse across a sweep */
  {
    ImmixSpectrum sp;
    PetscInt      bad = 0;
    PetscCall(ImmixSpectrumCreate(PETSC_COMM_SELF, &sp));
    PetscCall(ImmixSpectrumSetDegree(sp, 5));
    for (int k = 0; k < 40; k++) {
      ImmixMixture     m = Mix(2, exp(-4 + 8.0 * k / 39), 1e-3, 0.9, 0.6, 0.9);
      const ImmixMode *md;
      PetscInt         n, nd = 0, nm = 0, nt = 0;
      PetscCall(ImmixSpectrumCompute(sp, &m));
      PetscCall(ImmixSpectrumGetModes(sp, &n, &md));
      for (PetscInt s = 0; s < n; s++) {
        if (!md[s].hydrodynamic) continue;
        nd += !strcmp(md[s].name, "density");
        nm += !strcmp(md[s].name, "momentum");
        nt += !strcmp(md[s].name, "temperature");
      }
      bad += !(nd == 2 && nm == 1 && nt == 1);
    }
    CheckTrue("fig3 sweep x1=1e-3: 2 density, 1 momentum, 1 temperature mode at each of 40 points", bad == 0);
    PetscCall(ImmixSpectrumDestroy(&sp));
  }
  /* tracer limit: the impurity/gas temperature-ratio mode closes its gap at mu_pm */
  {
    ImmixMixture m = Mix(2, 1.0, 0.0, 0.9, 0.6, 0.9);
    ImmixHCS     h;
    PetscCall(ImmixHCSTracer(&m, &h));
    const double mus[] = {0.01, 0.03, 0.2, 1, 5, 9, 11, 30};
    for (size_t k = 0; k < sizeof(mus) / sizeof(mus[0]); k++) {
      ImmixMixture   t = Mix(2, mus[k], 0.0, 0.9, 0.6, 0.9);
      ImmixHierarchy H;
      ImmixHCS       ht;
      PetscReal      ev[2], im;
      char           name[160];
      PetscCall(ImmixHierarchyCompute(&t, 1, &H));
      PetscCall(ImmixHCSTracer(&t, &ht));
      PetscCall(BlockEig(&t, &H, 2, 0, ev, &im));
      PetscCall(PetscSNPrintf(name, sizeof(name), "tracer fig3 mu=%g: (2,0) = {lambda/2, -|lambda1^(0) - lambda2^(0)|} (eqs. 3.20.1, 3.21.1)", mus[k]));
      CheckPair(name, ev, 0.5 * ht.lambda, -PetscAbsReal(ht.lambda0[0] - ht.lambda0[1]), 1e-10, 1e-13);
    }
    for (int s = 0; s < 2; s++) {
      PetscReal      muc = s ? h.mu_plus : h.mu_minus, ev[2], im;
      ImmixMixture   t   = Mix(2, muc, 0.0, 0.9, 0.6, 0.9);
      ImmixHierarchy H;
      PetscCall(ImmixHierarchyCompute(&t, 1, &H));
      PetscCall(BlockEig(&t, &H, 2, 0, ev, &im));
      CheckClose(s ? "tracer fig3: the kinetic (2,0) rate vanishes at mu_+ = 9.833" : "tracer fig3: the kinetic (2,0) rate vanishes at mu_- = 0.041", ev[0], 0, 0, 1e-12);
    }
  }
  PetscCall(SlepcFinalize());
  return CheckSummary("test_spectrum");
}
