/*
   Enskog Navier-Stokes coefficients (GHD, M = 1, d = 3; src/collision/enskog.c, docs/enskog.md):
   - phi -> 0 equals the dilute first-Sonine code (ImmixHardSpheresTransportTriangular on the
     Maxwellian HCS): eta_i, D^T_i = Dp_i + DT_i, lambda = kappa + L;
   - one species: Garzo & Dufty 1999's closed forms (a2 = c = 0, the Maxwellian reference of
     this module), written out here;
   - elastic one species: Chapman & Cowling ch. 16 (first approximation), written out here;
   - splitting a species into identical halves and permuting species change nothing;
   - chi_ij of one species: Carnahan-Starling (d = 3), Henderson (d = 2).
*/
#include <immix.h>
#include "check.h"
#include <gsl/gsl_rng.h>
#include <gsl/gsl_randist.h>

static PetscErrorCode Mixture(ImmixMixture *mix, PetscInt s, const PetscReal m[], const PetscReal x[], const PetscReal au[], const PetscReal sg[], PetscReal phi)
{
  PetscFunctionBeginUser;
  PetscCall(ImmixMixtureSetSpecies(mix, 3, s, m, x, au));
  PetscCall(ImmixMixtureSetDiameters(mix, sg));
  mix->phi = phi;
  PetscCall(ImmixMixtureSetUp(mix));
  PetscFunctionReturn(0);
}

/* phi = 0 and phi = 1e-9 against the dilute code */
static PetscErrorCode DiluteLimit(void)
{
  const PetscReal m[3] = {2, 0.5, 1}, x[3] = {0.3, 0.2, 0.5}, sg[3] = {1.5, 0.7, 1}, au[6] = {0.8, 0.7, 0.9, 0.6, 0.85, 0.75};
  char            name[128];

  PetscFunctionBeginUser;
  for (PetscInt s = 2; s <= 3; s++)
    for (int k = 0; k < 2; k++) {
      ImmixMixture            mix;
      ImmixEnskogCoefficients e;
      ImmixMultiCoefficients  c;
      PetscReal               phi = k == 0 ? 0 : 1e-9, tol = k == 0 ? 1e-12 : 1e-8;
      const PetscReal         bu[3] = {0.8, 0.7, 0.9};
      PetscCall(Mixture(&mix, s, s == 3 ? m : (PetscReal[]){2, 1}, s == 3 ? x : (PetscReal[]){0.3, 0.7}, s == 3 ? au : bu, s == 3 ? sg : (PetscReal[]){1.5, 1}, phi));
      PetscCall(ImmixEnskogTransport(&mix, &e));
      { /* the dilute code on the same mixture at phi = 0 (it refuses phi > 0) */
        ImmixMixture dil = mix;
        dil.phi = 0;
        PetscCall(ImmixMixtureSetUp(&dil));
        PetscCall(ImmixHardSpheresTransportTriangular(&dil, 0, &c));
      }
      for (PetscInt i = 0; i < s; i++) {
        PetscCall(PetscSNPrintf(name, sizeof(name), "s = %d phi = %g: eta_%d = dilute eta_i", (int)s, (double)phi, (int)i + 1));
        CheckClose(name, e.eta_i[i], c.eta_i[i], tol, 0);
        PetscCall(PetscSNPrintf(name, sizeof(name), "s = %d phi = %g: D^T_%d = dilute Dp_i + DT_i", (int)s, (double)phi, (int)i + 1));
        CheckClose(name, e.DT[i], c.Dp[i] + c.DT[i], tol, 1e-14);
      }
      PetscCall(PetscSNPrintf(name, sizeof(name), "s = %d phi = %g: lambda = dilute kappa + L", (int)s, (double)phi));
      CheckClose(name, e.lambda, c.kappa + c.L, tol, 0);
      PetscCall(PetscSNPrintf(name, sizeof(name), "s = %d phi = %g: eta = dilute eta", (int)s, (double)phi));
      CheckClose(name, e.eta, c.eta, tol, 0);
      PetscCall(PetscSNPrintf(name, sizeof(name), "s = %d phi = %g: zeta0 = -lambda of the dilute code", (int)s, (double)phi));
      CheckClose(name, e.zeta0, -c.lambda, tol, 0);
      PetscCall(PetscSNPrintf(name, sizeof(name), "s = %d phi = %g: p = 1, bulk viscosity, zeta_U, collisional parts -> 0", (int)s, (double)phi));
      CheckTrue(name, PetscAbsReal(e.p - 1) < 1e-8 && PetscAbsReal(e.bulk) < 1e-15 && PetscAbsReal(e.zetaU) < 1e-8 && PetscAbsReal(e.eta_col) < 1e-8 && PetscAbsReal(e.lambda_col) < 1e-8);
    }
  PetscFunctionReturn(0);
}

/* Garzo & Dufty 1999 (d = 3, one species, c = 0), reduced by eta_0, kappa_0 = (15/4) eta_0/m, nu_0 = p/eta_0 */
static PetscErrorCode GD99(void)
{
  const PetscReal eta0 = 5.0 / 16 * PetscSqrtReal(2 / PETSC_PI); /* (5/(16 sigma^2)) sqrt(m T/pi) in units sqrt(m T)/(sqrt2 sigma^2) */
  const PetscReal kap0 = 15.0 / 4 * eta0;
  char            name[160];

  PetscFunctionBeginUser;
  for (int ia = 0; ia < 4; ia++)
    for (int ip = 0; ip < 3; ip++) {
      PetscReal               al = (PetscReal[]){0.5, 0.7, 0.9, 1.0}[ia], phi = (PetscReal[]){0.05, 0.2, 0.4}[ip];
      PetscReal               chi = (1 - 0.5 * phi) / PetscPowRealInt(1 - phi, 3), xi = phi * chi;
      PetscReal               zs = 5.0 / 12 * chi * (1 - al * al), nue = chi * (3 - al) * (1 + al) / 4;
      PetscReal               nuk = chi * (1 + al) / 3 * (1 + 33.0 / 16 * (1 - al));
      PetscReal               etak = (1 - 0.4 * (1 + al) * (1 - 3 * al) * xi) / (nue - 0.5 * zs);
      PetscReal               kb = 128 / (5 * PETSC_PI) * phi * xi * (1 + al);
      PetscReal               eta = etak * (1 + 0.8 * xi * (1 + al)) + 0.6 * kb;
      PetscReal               lk = 2.0 / 3 * (1 + 0.6 * xi * (1 + al) * (1 + al) * (2 * al - 1)) / (nuk - 2 * zs);
      PetscReal               lam = lk * (1 + 1.2 * xi * (1 + al)) + 256 / (25 * PETSC_PI) * phi * xi * (1 + al);
      ImmixMixture            mix;
      ImmixEnskogCoefficients e;
      PetscCall(Mixture(&mix, 1, (PetscReal[]){1}, (PetscReal[]){1}, (PetscReal[]){al}, (PetscReal[]){1}, phi));
      PetscCall(ImmixEnskogTransport(&mix, &e));
#define GDCHECK(what, got, want) do { PetscCall(PetscSNPrintf(name, sizeof(name), "GD99 alpha = %g phi = %g: %s", (double)al, (double)phi, what)); CheckClose(name, got, want, 1e-12, 1e-15); } while (0)
      GDCHECK("chi = Carnahan-Starling", mix.chi[0][0], chi);
      GDCHECK("n sigma^3 = 6 phi/pi", mix.nsd, 6 * phi / PETSC_PI);
      GDCHECK("p* = 1 + 2 (1+alpha) phi chi", e.p, 1 + 2 * (1 + al) * xi);
      GDCHECK("zeta0 = zeta* nu_0, zeta* = (5/12) chi (1-alpha^2)", e.zeta0 * eta0, zs);
      GDCHECK("eta_k* = (1 - (2/5)(1+alpha)(1-3alpha) phi chi)/(nu_eta* - zeta*/2)", e.eta_kin / eta0, etak);
      GDCHECK("bulk viscosity kappa* = (128/(5 pi)) phi^2 chi (1+alpha)", e.bulk / eta0, kb);
      GDCHECK("eta* = eta_k* (1 + (4/5) phi chi (1+alpha)) + (3/5) kappa*", e.eta / eta0, eta);
      GDCHECK("lambda_k* = (2/3)(1 + (3/5) phi chi (1+alpha)^2 (2alpha-1))/(nu_kappa* - 2 zeta*)", e.lambda_kin / kap0, lk);
      GDCHECK("lambda* = lambda_k* (1 + (6/5) phi chi (1+alpha)) + (256/(25 pi)) phi^2 chi (1+alpha)", e.lambda / kap0, lam);
      GDCHECK("zeta_10 = -2 phi chi (1 - alpha^2)", e.zeta10, -2 * xi * (1 - al * al));
      { /* kinetic part: zeta_11 = (3/16) zeta0 a with a = src/(N2 (psi - (3/2) zeta0)): the cooling-rate
           response of an S_2 perturbation (zeta = zeta_M (1 + 3 a/16)), the collisional source
           (3/8) phi chi (1+alpha)^2 (1-alpha)(5 alpha - 1), N2 = 15/8, and MFIX's psi_11 reduced to one
           species, (sqrt(pi)/60)(1+alpha) chi (241 - 177 alpha + 30 alpha^2 - 30 alpha^3) (units n sigma^2 sqrt(T/m)) */
        PetscReal z0 = zs / eta0, psi = PetscSqrtReal(PETSC_PI) / 60 * (1 + al) * chi * (241 - 177 * al + 30 * al * al - 30 * al * al * al) / PETSC_SQRT2;
        PetscReal src = 3.0 / 8 * xi * PetscSqr(1 + al) * (1 - al) * (5 * al - 1);
        GDCHECK("zeta_11 = (3/16) zeta0 src/(N2 (psi_11 - 3 zeta0/2))", e.zeta11, 3.0 / 16 * z0 * src / (15.0 / 8 * (psi - 1.5 * z0)));
      }
#undef GDCHECK
    }
  PetscFunctionReturn(0);
}

/* Chapman & Cowling ch. 16, elastic one species, first approximation: y = b rho chi = (2 pi/3) n sigma^3 chi,
   eta = (eta_0/chi)(1 + (2/5) y)^2 + (3/5) kappa, lambda = (lambda_0/chi)(1 + (3/5) y)^2 + (3/(2m)) kappa,
   kappa = (4/9) sqrt(pi) n^2 sigma^4 chi sqrt(m T) (bulk viscosity); units sqrt(mT)/(sqrt2 sigma^2) */
static PetscErrorCode ChapmanCowling(void)
{
  const PetscReal eta0 = 5.0 / 16 * PetscSqrtReal(2 / PETSC_PI), lam0 = 15.0 / 4 * eta0;
  char            name[128];

  PetscFunctionBeginUser;
  for (int ip = 0; ip < 4; ip++) {
    PetscReal               phi = (PetscReal[]){0.01, 0.1, 0.3, 0.45}[ip], n = 6 * phi / PETSC_PI, chi = (1 - 0.5 * phi) / PetscPowRealInt(1 - phi, 3);
    PetscReal               y = 2 * PETSC_PI / 3 * n * chi, kb = PETSC_SQRT2 * 4.0 / 9 * PetscSqrtReal(PETSC_PI) * n * n * chi;
    ImmixMixture            mix;
    ImmixEnskogCoefficients e;
    PetscCall(Mixture(&mix, 1, (PetscReal[]){1}, (PetscReal[]){1}, (PetscReal[]){1}, (PetscReal[]){1}, phi));
    PetscCall(ImmixEnskogTransport(&mix, &e));
    PetscCall(PetscSNPrintf(name, sizeof(name), "Chapman-Cowling phi = %g: bulk viscosity (4/9) sqrt(pi) n^2 sigma^4 chi sqrt(mT)", (double)phi));
    CheckClose(name, e.bulk, kb, 1e-12, 0);
    PetscCall(PetscSNPrintf(name, sizeof(name), "Chapman-Cowling phi = %g: eta = (eta_0/chi)(1 + 2y/5)^2 + 3 kappa/5", (double)phi));
    CheckClose(name, e.eta, eta0 / chi * PetscSqr(1 + 0.4 * y) + 0.6 * kb, 1e-12, 0);
    PetscCall(PetscSNPrintf(name, sizeof(name), "Chapman-Cowling phi = %g: lambda = (lambda_0/chi)(1 + 3y/5)^2 + 3 kappa/(2m)", (double)phi));
    CheckClose(name, e.lambda, lam0 / chi * PetscSqr(1 + 0.6 * y) + 1.5 * kb, 1e-12, 0);
    PetscCall(PetscSNPrintf(name, sizeof(name), "Chapman-Cowling phi = %g: p = nT(1 + y), zeta0 = zeta_U = 0", (double)phi));
    CheckTrue(name, PetscAbsReal(e.p - 1 - y) < 1e-12 * (1 + y) && PetscAbsReal(e.zeta0) < 1e-14 && e.zetaU == 0);
  }
  PetscFunctionReturn(0);
}

static PetscErrorCode Compare(const char *what, const ImmixEnskogCoefficients *a, const ImmixEnskogCoefficients *b, const PetscInt map[], PetscInt sa)
{
  char      name[160];
  PetscReal sa_eta[IMMIX_MAXS] = {0}, sa_DT[IMMIX_MAXS] = {0}, sa_l[IMMIX_MAXS] = {0};

  PetscFunctionBeginUser;
  const PetscReal ga[] = {a->p, a->zeta0, a->eta, a->eta_kin, a->eta_col, a->bulk, a->lambda, a->lambda_kin, a->lambda_col, a->zetaU};
  const PetscReal gb[] = {b->p, b->zeta0, b->eta, b->eta_kin, b->eta_col, b->bulk, b->lambda, b->lambda_kin, b->lambda_col, b->zetaU};
  const char     *nm[] = {"p", "zeta0", "eta", "eta_kin", "eta_col", "bulk", "lambda", "lambda_kin", "lambda_col", "zeta_U"};
  for (int k = 0; k < 10; k++) {
    PetscCall(PetscSNPrintf(name, sizeof(name), "%s: %s unchanged", what, nm[k]));
    CheckClose(name, ga[k], gb[k], 1e-11, 1e-15);
  }
  /* b's species k is a's species map[k]: sum b's per-species quantities onto a's species */
  for (PetscInt k = 0; k < b->s; k++) {
    sa_eta[map[k]] += b->eta_i[k];
    sa_DT[map[k]] += b->DT[k];
    sa_l[map[k]] += b->lambda_i[k];
  }
  for (PetscInt i = 0; i < sa; i++) {
    PetscCall(PetscSNPrintf(name, sizeof(name), "%s: species %d eta_i, D^T_i, lambda_i, T_i unchanged", what, (int)i + 1));
    PetscReal Ti = 0;
    for (PetscInt k = 0; k < b->s; k++)
      if (map[k] == i) Ti = b->T[k];
    CheckTrue(name, PetscAbsReal(sa_eta[i] - a->eta_i[i]) < 1e-11 * PetscAbsReal(a->eta) && PetscAbsReal(sa_DT[i] - a->DT[i]) < 1e-11 * (PetscAbsReal(a->DT[i]) + 1e-3) && PetscAbsReal(sa_l[i] - a->lambda_i[i]) < 1e-11 * PetscAbsReal(a->lambda) && PetscAbsReal(Ti - a->T[i]) < 1e-11);
  }
  PetscFunctionReturn(0);
}

/* splitting species 1 of a binary into two identical halves; permuting species 1 and 2 of a ternary */
static PetscErrorCode SplitPermute(void)
{
  ImmixMixture            m2, m3, p3;
  ImmixEnskogCoefficients a, b, c;
  const PetscInt          split[3] = {0, 0, 1}, perm[3] = {1, 0, 2};

  PetscFunctionBeginUser;
  for (int ip = 0; ip < 2; ip++) {
    PetscReal phi = ip ? 0.35 : 0.1;
    PetscCall(Mixture(&m2, 2, (PetscReal[]){3, 1}, (PetscReal[]){0.4, 0.6}, (PetscReal[]){0.7, 0.8, 0.9}, (PetscReal[]){2, 1}, phi));
    PetscCall(Mixture(&m3, 3, (PetscReal[]){3, 3, 1}, (PetscReal[]){0.25, 0.15, 0.6}, (PetscReal[]){0.7, 0.7, 0.8, 0.7, 0.8, 0.9}, (PetscReal[]){2, 2, 1}, phi));
    PetscCall(ImmixEnskogTransport(&m2, &a));
    PetscCall(ImmixEnskogTransport(&m3, &b));
    PetscCall(Compare(phi > 0.2 ? "split binary phi = 0.35" : "split binary phi = 0.1", &a, &b, split, 2));
  }
  PetscCall(Mixture(&m3, 3, (PetscReal[]){2, 0.5, 1}, (PetscReal[]){0.3, 0.2, 0.5}, (PetscReal[]){0.8, 0.7, 0.9, 0.6, 0.85, 0.75}, (PetscReal[]){1.5, 0.7, 1}, 0.3));
  PetscCall(Mixture(&p3, 3, (PetscReal[]){0.5, 2, 1}, (PetscReal[]){0.2, 0.3, 0.5}, (PetscReal[]){0.6, 0.7, 0.85, 0.8, 0.9, 0.75}, (PetscReal[]){0.7, 1.5, 1}, 0.3));
  PetscCall(ImmixEnskogTransport(&m3, &a));
  PetscCall(ImmixEnskogTransport(&p3, &c));
  PetscCall(Compare("ternary phi = 0.3, species 1 <-> 2", &a, &c, perm, 3));
  /* the density changes something: a check that the dense terms are not inert */
  CheckTrue("ternary phi = 0.3: eta_col/eta > 0.2 and bulk > 0", a.eta_col > 0.2 * a.eta && a.bulk > 0);
  PetscFunctionReturn(0);
}

static PetscErrorCode RDF2D(void)
{
  ImmixMixture mix;

  PetscFunctionBeginUser;
  PetscCall(ImmixMixtureSetSpecies(&mix, 2, 1, (PetscReal[]){1}, (PetscReal[]){1}, (PetscReal[]){0.9}));
  mix.phi = 0.3;
  PetscCall(ImmixMixtureSetUp(&mix));
  CheckClose("d = 2, one species: chi = Henderson (1 - 7 phi/16)/(1 - phi)^2", mix.chi[0][0], (1 - 7 * 0.3 / 16) / PetscSqr(1 - 0.3), 1e-14, 0);
  CheckClose("d = 2: n sigma^2 = 4 phi/pi", mix.nsd, 4 * 0.3 / PETSC_PI, 1e-14, 0);
  PetscFunctionReturn(0);
}

/* Monte Carlo quadrature of the Enskog gradient term: the source of species i from j per unit
   x_i x_j nsd chi_ij sigma_ij^3 is E[4 pi Theta(s.g)(s.g)(s.W)(psi(V1') + psi(V1))] over V1 ~ F_i,
   V2 ~ F_j, s uniform on the sphere, W = (grad f_j)/f_j per unit gradient (first-order expansion of
   f_j(r -+ sigma_ij s) in the gain and loss terms; the gain term moved to direct collisions). This
   is the definition of EN.12, evaluated independently of its closed forms. */
static PetscReal Psi(int k, PetscReal mi, PetscReal Ti, const double V[3])
{
  PetscReal V2 = V[0] * V[0] + V[1] * V[1] + V[2] * V[2], X = 0.5 * mi * V2 / Ti;
  switch (k) {
  case 0: return mi * V[0] * V[1];
  case 1: return mi * V[0];
  case 2: return (0.5 * mi * V2 - 2.5 * Ti) * V[0];
  default: return 0.5 * X * X - 2.5 * X + 15.0 / 8;
  }
}

static PetscErrorCode SourcesMC(void)
{
  ImmixMixture mix;
  PetscReal    T[2] = {1.1, 0.9};
  gsl_rng     *r = gsl_rng_alloc(gsl_rng_mt19937);
  const long   N = 4000000;
  const char  *what[4] = {"shear (m V_x V_y)", "grad ln T (m V_x)", "grad ln T (S_i)", "div u (S_2)"};
  char         name[160];

  PetscFunctionBeginUser;
  PetscCall(Mixture(&mix, 2, (PetscReal[]){2, 1}, (PetscReal[]){0.4, 0.6}, (PetscReal[]){0.6, 0.7, 0.8}, (PetscReal[]){1.5, 1}, 0.2));
  for (PetscInt i = 0; i < 2; i++)
    for (PetscInt j = 0; j < 2; j++) {
      PetscReal K[4], mi = mix.m[i], mj = mix.m[j], mji = mix.mred[j][i], a = mix.alpha[i][j];
      double    sum[4] = {0, 0, 0, 0}, sum2[4] = {0, 0, 0, 0};
      PetscCall(ImmixEnskogPairSources(&mix, T, i, j, K));
      gsl_rng_set(r, 777 + 10 * i + j);
      for (long n = 0; n < N; n++) {
        double V1[3], V2[3], e[3], g[3], V1p[3], sg = 0, W[4][3];
        for (int c = 0; c < 3; c++) { V1[c] = gsl_ran_gaussian(r, PetscSqrtReal(T[i] / mi)); V2[c] = gsl_ran_gaussian(r, PetscSqrtReal(T[j] / mj)); }
        gsl_ran_dir_3d(r, &e[0], &e[1], &e[2]);
        for (int c = 0; c < 3; c++) { g[c] = V1[c] - V2[c]; sg += e[c] * g[c]; }
        if (sg <= 0) continue;
        for (int c = 0; c < 3; c++) V1p[c] = V1[c] - mji * (1 + a) * sg * e[c];
        {
          double v2 = V2[0] * V2[0] + V2[1] * V2[1] + V2[2] * V2[2], f = mj / T[j];
          W[0][0] = 0.5 * f * V2[1]; W[0][1] = 0.5 * f * V2[0]; W[0][2] = 0;           /* d_x u_y = d_y u_x = 1/2 */
          W[1][0] = W[2][0] = -1.5 + 0.5 * mj * v2 / T[j]; W[1][1] = W[1][2] = W[2][1] = W[2][2] = 0; /* d_x ln T = 1, T d f_j/dT */
          for (int c = 0; c < 3; c++) W[3][c] = f * V2[c] / 3;                          /* d_a u_b = delta_ab/3 */
        }
        for (int k = 0; k < 4; k++) {
          double h = 4 * PETSC_PI * sg * (e[0] * W[k][0] + e[1] * W[k][1] + e[2] * W[k][2]) * (Psi(k, mi, T[i], V1p) + Psi(k, mi, T[i], V1));
          sum[k] += h; sum2[k] += h * h;
        }
      }
      for (int k = 0; k < 4; k++) {
        double mean = sum[k] / N, err = PetscSqrtReal((sum2[k] / N - mean * mean) / N);
        PetscCall(PetscSNPrintf(name, sizeof(name), "EN.12 pair (%d,%d) %s: closed form = Monte Carlo (%.3g +- %.2g) within 5 sigma", (int)i + 1, (int)j + 1, what[k], mean, err));
        CheckClose(name, K[k], mean, 0, 5 * err);
      }
    }
  gsl_rng_free(r);
  PetscFunctionReturn(0);
}

/* zeta11 = sum_i x_i T_i sum_k (d zeta_i/d a_k) a_k (brackets) against MFIX cooling_rate_tc.f's closed form
   (sqrt(pi) v0^3/(2 n T)) sum_ij e_i n_i n_j sigma_ij^2 chi_ij m_j mu_ij (1 - alpha_ij^2) sqrt(th_j/(th_i^3 (th_i + th_j)))
   with its amplitude e_i = a_i/2 (GHD's polynomial 2 S_2), in units nu_HS: (sqrt(pi)/2) sum_ij a_i x_i x_j ... */
static PetscErrorCode Zeta11Normalisation(void)
{
  ImmixMixture mix;
  PetscReal    T[3] = {1.2, 0.7, 1.05}, zt[3], dz[IMMIX_MAXS][IMMIX_MAXS], a[3] = {0.3, -0.5, 0.8};

  PetscFunctionBeginUser;
  PetscCall(Mixture(&mix, 3, (PetscReal[]){2, 0.5, 1}, (PetscReal[]){0.3, 0.2, 0.5}, (PetscReal[]){0.8, 0.7, 0.9, 0.6, 0.85, 0.75}, (PetscReal[]){1.5, 0.7, 1}, 0.25));
  PetscCall(ImmixHardSpheresCoolingRates(&mix, T, NULL, zt, dz));
  for (int k = 0; k < 3; k++) {
    PetscReal got = 0, want = 0;
    for (PetscInt i = 0; i < 3; i++) {
      got += mix.x[i] * T[i] * dz[i][k] * a[k];
      PetscInt  ii = k;
      PetscReal thi = mix.m[ii] / T[ii], thj = mix.m[i] / T[i];
      want += 0.5 * PetscSqrtReal(PETSC_PI) * a[k] * mix.x[ii] * mix.x[i] * PetscSqr(mix.sigmaij[ii][i]) * mix.chi[ii][i] * mix.m[i] * mix.mred[ii][i] * (1 - PetscSqr(mix.alpha[ii][i])) * PetscSqrtReal(thj / (thi * thi * thi * (thi + thj)));
    }
    CheckClose(k == 0 ? "zeta11 coefficient of a_1: brackets = MFIX closed form with e = a/2" : (k == 1 ? "zeta11 coefficient of a_2: brackets = MFIX closed form" : "zeta11 coefficient of a_3: brackets = MFIX closed form"), got, want, 1e-12, 0);
  }
  PetscFunctionReturn(0);
}

/* EN.13: GHD's closed-form frequencies (ImmixEnskogTransportClosedForm) against immix's brackets
   (ImmixEnskogTransport): every output, binaries and a ternary, phi = 0 .. 0.45 */
static PetscErrorCode ClosedVsBrackets(void)
{
  const PetscReal phis[4] = {0, 0.1, 0.3, 0.45};
  PetscReal       worst = 0;
  char            name[160];

  PetscFunctionBeginUser;
  for (int ic = 0; ic < 4; ic++)
    for (int ip = 0; ip < 4; ip++) {
      ImmixMixture            mix;
      ImmixEnskogCoefficients a, b;
      if (ic == 0) PetscCall(Mixture(&mix, 2, (PetscReal[]){2, 1}, (PetscReal[]){0.3, 0.7}, (PetscReal[]){0.8, 0.7, 0.9}, (PetscReal[]){1.5, 1}, phis[ip]));
      else if (ic == 1) PetscCall(Mixture(&mix, 2, (PetscReal[]){0.1, 1}, (PetscReal[]){0.6, 0.4}, (PetscReal[]){0.5, 0.95, 0.6}, (PetscReal[]){0.5, 1}, phis[ip]));
      else if (ic == 2) PetscCall(Mixture(&mix, 3, (PetscReal[]){2, 0.5, 1}, (PetscReal[]){0.3, 0.2, 0.5}, (PetscReal[]){0.8, 0.7, 0.9, 0.6, 0.85, 0.75}, (PetscReal[]){1.5, 0.7, 1}, phis[ip]));
      else PetscCall(Mixture(&mix, 1, (PetscReal[]){1}, (PetscReal[]){1}, (PetscReal[]){0.6}, (PetscReal[]){1}, phis[ip]));
      PetscCall(ImmixEnskogTransport(&mix, &a));
      PetscCall(ImmixEnskogTransportClosedForm(&mix, &b));
      {
        PetscReal ga[64], gb[64], sc[64];
        int       n = 0;
#define ADD(x, y, scale) do { ga[n] = (x); gb[n] = (y); sc[n++] = (scale); } while (0)
        ADD(a.zeta0, b.zeta0, a.zeta0 + 1e-300); ADD(a.p, b.p, a.p); ADD(a.eta, b.eta, a.eta); ADD(a.bulk, b.bulk, a.eta);
        ADD(a.lambda, b.lambda, a.lambda); ADD(a.lambda_col, b.lambda_col, a.lambda); ADD(a.eta_col, b.eta_col, a.eta);
        ADD(a.zeta11, b.zeta11, PetscAbsReal(a.zetaU) + PetscAbsReal(a.zeta11) + 1e-300); ADD(a.zetaU, b.zetaU, PetscAbsReal(a.zetaU) + PetscAbsReal(a.zeta11) + 1e-300);
        for (PetscInt i = 0; i < mix.s; i++) {
          ADD(a.T[i], b.T[i], 1); ADD(a.eta_i[i], b.eta_i[i], a.eta); ADD(a.lambda_i[i], b.lambda_i[i], a.lambda);
          ADD(a.DT[i], b.DT[i], PetscAbsReal(a.DT[0]) + 1e-300); ADD(a.a2U[i], b.a2U[i], PetscAbsReal(a.a2U[0]) + PetscAbsReal(a.a2U[mix.s - 1]) + 1e-300);
        }
#undef ADD
        PetscReal w = 0;
        int       bad = -1;
        for (int k = 0; k < n; k++) {
          PetscReal e = PetscAbsReal(ga[k] - gb[k]) / sc[k];
          if (!(e <= w)) { w = e; bad = k; }
        }
        worst = PetscMax(worst, w);
        PetscCall(PetscSNPrintf(name, sizeof(name), "closed forms = brackets (case %d, s = %d, phi = %g): every output to 1e-10 (worst %.2g at item %d)", ic, (int)mix.s, (double)phis[ip], (double)w, bad));
        CheckTrue(name, w < 1e-10);
      }
    }
  PetscCall(PetscPrintf(PETSC_COMM_SELF, "closed forms vs brackets: largest relative difference %.3g\n", (double)worst));
  PetscFunctionReturn(0);
}

/* the SI closure against the reduced coefficients: binary (unit conversion), a cell without species 1
   (= the one-species mixture), an empty cell (zeros), warm start irrelevant to the result */
static PetscErrorCode ClosureSI(void)
{
  const PetscReal         sg[2] = {3e-3, 2e-3}, rh[2] = {2500, 1200}, au[3] = {0.8, 0.7, 0.9};
  const PetscReal         phi[8] = {0.1, 0.15, 0, 0.3, 0, 0, 0.2, 0.05}, T[4] = {1e-6, 2e-6, 3e-6, 5e-7};
  ImmixEnskogClosure      cl;
  ImmixEnskogSI           o[4], o2;
  PetscReal               m[2];
  char                    name[160];

  PetscFunctionBeginUser;
  PetscCall(ImmixEnskogClosureSetUp(&cl, 2, sg, rh, au));
  PetscCall(ImmixEnskogClosureEvaluate(&cl, 4, phi, T, o));
  for (int i = 0; i < 2; i++) m[i] = rh[i] * PETSC_PI / 6 * PetscPowRealInt(sg[i], 3);
  for (int k = 0; k < 4; k++) {
    if (k == 2) {
      CheckTrue("closure: a cell without solids gives zeros", o[k].p == 0 && o[k].eta == 0 && o[k].lambda == 0 && o[k].zeta0 == 0);
      continue;
    }
    {
      PetscInt                s = phi[2 * k] > 0 ? 2 : 1, off = 2 - s;
      PetscReal               n[2], nt = 0, nu, ms = m[1], ss = sg[1], phit = 0;
      ImmixMixture            mix;
      ImmixEnskogCoefficients c;
      for (int i = 0; i < 2; i++) { n[i] = 6 * phi[2 * k + i] / (PETSC_PI * PetscPowRealInt(sg[i], 3)); nt += n[i]; phit += phi[2 * k + i]; }
      if (s == 2) PetscCall(Mixture(&mix, 2, m, (PetscReal[]){n[0] / nt, n[1] / nt}, au, sg, phit));
      else PetscCall(Mixture(&mix, 1, (PetscReal[]){m[1]}, (PetscReal[]){1}, (PetscReal[]){au[2]}, (PetscReal[]){sg[1]}, phit));
      PetscCall(ImmixEnskogTransport(&mix, &c));
      nu = nt * ss * ss * PetscSqrtReal(2 * T[k] / ms);
      PetscCall(PetscSNPrintf(name, sizeof(name), "closure cell %d (s = %d): p, eta, bulk, lambda, zeta0, zeta_U, D^T, T_i in SI = reduced x units (1e-10)", k, (int)s));
      PetscBool ok = PETSC_TRUE;
      ok = ok && PetscAbsReal(o[k].p - c.p * nt * T[k]) < 1e-10 * o[k].p;
      ok = ok && PetscAbsReal(o[k].eta - c.eta * nt * T[k] / nu) < 1e-10 * o[k].eta;
      ok = ok && PetscAbsReal(o[k].bulk - c.bulk * nt * T[k] / nu) < 1e-10 * o[k].eta;
      ok = ok && PetscAbsReal(o[k].lambda - c.lambda * nt * T[k] / (ms * nu)) < 1e-10 * o[k].lambda;
      ok = ok && PetscAbsReal(o[k].zeta0 - c.zeta0 * nu) < 1e-10 * o[k].zeta0;
      ok = ok && PetscAbsReal(o[k].zetaU - c.zetaU) < 1e-10 * PetscAbsReal(c.zetaU);
      for (PetscInt i = 0; i < s; i++) {
        ok = ok && PetscAbsReal(o[k].T[i + off] - c.T[i] * T[k]) < 1e-10 * T[k];
        if (s == 2) ok = ok && PetscAbsReal(o[k].DT[i] - c.DT[i] * T[k] / (ms * nu)) < 1e-10 * PetscAbsReal(o[k].DT[0]);
      }
      CheckTrue(name, ok);
    }
  }
  /* cold start gives the same as the warm-started evaluation */
  {
    ImmixEnskogClosure cold;
    PetscCall(ImmixEnskogClosureSetUp(&cold, 2, sg, rh, au));
    PetscCall(ImmixEnskogClosureEvaluate(&cold, 1, phi + 6, T + 3, &o2));
    CheckClose("closure: cold start = warm start (eta, cell 3)", o2.eta, o[3].eta, 1e-12, 0);
  }
  /* one species in SI: GD99 eta with eta_0 = (5/(16 sigma^2)) sqrt(m T/pi) */
  {
    const PetscReal    al = 0.7, ph = 0.25, sgm = 1e-3, rho = 2600, Tj = 4e-7;
    PetscReal          mm = rho * PETSC_PI / 6 * sgm * sgm * sgm, chi = (1 - 0.5 * ph) / PetscPowRealInt(1 - ph, 3), xi = ph * chi;
    PetscReal          eta0 = 5 / (16 * sgm * sgm) * PetscSqrtReal(mm * Tj / PETSC_PI), zs = 5.0 / 12 * chi * (1 - al * al), nue = chi * (3 - al) * (1 + al) / 4;
    PetscReal          ek = (1 - 0.4 * (1 + al) * (1 - 3 * al) * xi) / (nue - 0.5 * zs), kb = 128 / (5 * PETSC_PI) * ph * xi * (1 + al);
    ImmixEnskogClosure one;
    PetscCall(ImmixEnskogClosureSetUp(&one, 1, &sgm, &rho, &al));
    PetscCall(ImmixEnskogClosureEvaluate(&one, 1, &ph, &Tj, &o2));
    CheckClose("closure, one species SI: eta = GD99 eta* eta_0", o2.eta, (ek * (1 + 0.8 * xi * (1 + al)) + 0.6 * kb) * eta0, 1e-12, 0);
    CheckClose("closure, one species SI: bulk = GD99 kappa* eta_0", o2.bulk, kb * eta0, 1e-12, 0);
    CheckClose("closure, one species SI: p = n T (1 + 2(1+alpha) phi chi)", o2.p, 6 * ph / (PETSC_PI * sgm * sgm * sgm) * Tj * (1 + 2 * (1 + al) * xi), 1e-12, 0);
  }
  PetscFunctionReturn(0);
}

int main(int argc, char **argv)
{
  PetscFunctionBeginUser;
  PetscCall(PetscInitialize(&argc, &argv, NULL, NULL));
  PetscCall(DiluteLimit());
  PetscCall(GD99());
  PetscCall(ChapmanCowling());
  PetscCall(SplitPermute());
  PetscCall(RDF2D());
  PetscCall(SourcesMC());
  PetscCall(Zeta11Normalisation());
  PetscCall(ClosedVsBrackets());
  PetscCall(ClosureSI());
  { /* the dilute Sonine code refuses phi > 0 */
    ImmixMixture           mix;
    ImmixMultiCoefficients c;
    PetscErrorCode         ierr;
    PetscCall(Mixture(&mix, 2, (PetscReal[]){2, 1}, (PetscReal[]){0.3, 0.7}, (PetscReal[]){0.8, 0.7, 0.9}, (PetscReal[]){1.5, 1}, 0.2));
    PetscCall(PetscPushErrorHandler(PetscReturnErrorHandler, NULL));
    ierr = ImmixHardSpheresTransport(&mix, 1, &c);
    PetscCall(PetscPopErrorHandler());
    CheckTrue("ImmixHardSpheresTransport refuses phi = 0.2 (PETSC_ERR_USER_INPUT)", ierr == PETSC_ERR_USER_INPUT);
  }
  PetscCall(PetscFinalize());
  return CheckSummary("test_enskog_transport");
}
