/*
   The collisional moment engine against (i) the seed's closed forms (2.18), (2.19),
   (ii) a direct Monte Carlo quadrature over (V1, V2, sigma) with anisotropic,
   non-Gaussian test distributions (independent uniform components, exact moments),
   up to degree 6, in d = 2, 3, 4.  Seeds are fixed; tolerances are 5 standard errors.
*/
#include <immix/moments.h>
#include <gsl/gsl_rng.h>
#include <gsl/gsl_randist.h>
#include "check.h"

/* exact moment of a uniform variable on [lo, hi] */
static double UniformMoment(double lo, double hi, int n)
{
  return (pow(hi, n + 1) - pow(lo, n + 1)) / ((n + 1) * (hi - lo));
}

typedef struct {
  int    d;
  double lo[IMMIX_MAXD], hi[IMMIX_MAXD];
} Box;

static double BoxMoment(const Box *bx, const PetscInt e[])
{
  double r = 1;
  for (int k = 0; k < bx->d; k++) r *= UniformMoment(bx->lo[k], bx->hi[k], (int)e[k]);
  return r;
}

static double Monomial(int d, const double v[], const PetscInt e[])
{
  double r = 1;
  for (int k = 0; k < d; k++) r *= pow(v[k], (double)e[k]);
  return r;
}

static void RandomDirection(gsl_rng *rng, int d, double s[])
{
  if (d == 2) gsl_ran_dir_2d(rng, &s[0], &s[1]);
  else if (d == 3) gsl_ran_dir_3d(rng, &s[0], &s[1], &s[2]);
  else gsl_ran_dir_nd(rng, (size_t)d, s);
}

static PetscErrorCode CheckAgainstQuadrature(gsl_rng *rng, int d, double a, const PetscInt e[], const Box *bi, const Box *bj, long nsamp)
{
  ImmixBilinear B;
  double        exact = 0, sum = 0, sum2 = 0;
  char          name[128];

  PetscFunctionBegin;
  PetscCall(ImmixCollisionMomentMonomial(d, a, e, &B));
  for (PetscInt t = 0; t < B.nterms; t++) exact += B.coef[t] * BoxMoment(bi, &B.b[t * d]) * BoxMoment(bj, &B.c[t * d]);
  for (long s = 0; s < nsamp; s++) {
    double v1[IMMIX_MAXD], v2[IMMIX_MAXD], sg[IMMIX_MAXD], vp[IMMIX_MAXD], sdotg = 0, x;
    for (int k = 0; k < d; k++) {
      v1[k] = gsl_ran_flat(rng, bi->lo[k], bi->hi[k]);
      v2[k] = gsl_ran_flat(rng, bj->lo[k], bj->hi[k]);
    }
    RandomDirection(rng, d, sg);
    for (int k = 0; k < d; k++) sdotg += sg[k] * (v1[k] - v2[k]);
    for (int k = 0; k < d; k++) vp[k] = v1[k] - a * sdotg * sg[k];
    x = Monomial(d, vp, e) - Monomial(d, v1, e);
    sum += x;
    sum2 += x * x;
  }
  {
    double mean = sum / nsamp, err = sqrt((sum2 / nsamp - mean * mean) / nsamp);
    int    deg  = 0;
    for (int k = 0; k < d; k++) deg += (int)e[k];
    PetscCall(PetscSNPrintf(name, sizeof(name), "quadrature d=%d degree %d e=(%d,%d,%d) a=%.2f [%ld samples, 5 sigma = %.2e]", d, deg, (int)e[0], (int)e[1], d > 2 ? (int)e[2] : 0, a, nsamp, 5 * err));
    CheckClose(name, exact, mean, 0, 5 * err);
  }
  PetscCall(ImmixBilinearDestroy(&B));
  PetscFunctionReturn(0);
}

/* seed eq. 2.18 and 2.19 for given masses, alpha, partial temperatures and fourth moments */
static PetscErrorCode CheckClosedForms(int d, double mi, double mj, double alpha, double Ti, double Tj, double V4i, double V4j)
{
  double    muji = mj / (mi + mj), muij = mi / (mi + mj), a = muji * (1 + alpha);
  double    bij = 2 * muji * (1 + alpha) - 1, bji = 2 * muij * (1 + alpha) - 1;
  double    ni = 0.3, nj = 0.7, omega = 1.3, pi = ni * Ti, pj = nj * Tj;
  PetscReal C1[2], C2[3];
  char      name[128];

  PetscFunctionBegin;
  PetscCall(ImmixCollisionMomentIsotropic(NULL, d, a, 1, C1));
  PetscCall(ImmixCollisionMomentIsotropic(NULL, d, a, 2, C2));
  {
    /* engine: int m_i V^2 J = m_i omega n_i (C1[1] <V^2>_i + C1[0] <V^2>_j), <V^2>_k = d T_k/m_k */
    double engine = mi * omega * ni * (C1[1] * d * Ti / mi + C1[0] * d * Tj / mj);
    double paper  = -0.25 * omega / nj * (1 + bij) * ((3 - bij) * nj * pi - (1 + bji) * ni * pj);
    PetscCall(PetscSNPrintf(name, sizeof(name), "eq 2.18 d=%d mu=%.3g alpha=%.2f", d, mi / mj, alpha));
    CheckClose(name, engine, paper, 1e-13, 1e-15);
  }
  {
    /* eq. 2.19 uses <V^4>_k = int V^4 f_k (not per particle) */
    double engine = omega * ni * (C2[2] * V4i / ni + C2[1] * (d * Ti / mi) * (d * Tj / mj) + C2[0] * V4j / nj);
    double paper  = omega / nj * (1 + bij) *
                   (3.0 / 16 * pow(1 + bij, 3) / (d * (d + 2.0)) * ni * V4j - (3 - bij) * (3 * bij * bij - 6 * bij + 8 * d + 7) / (16.0 * d * (d + 2)) * nj * V4i + (1 + bij) / 8 * (3 * bij * bij - 6 * bij + 4 * d - 1) * pi * pj / (mi * mj));
    PetscCall(PetscSNPrintf(name, sizeof(name), "eq 2.19 d=%d mu=%.3g alpha=%.2f", d, mi / mj, alpha));
    CheckClose(name, engine, paper, 1e-12, 1e-15);
  }
  PetscFunctionReturn(0);
}

int main(int argc, char **argv)
{
  gsl_rng *rng;

  PetscCall(PetscInitialize(&argc, &argv, NULL, NULL));
  /* exact sphere averages: <sigma_1^2> = 1/d, <sigma_1^4> = 3/(d(d+2)), <s1^2 s2^2> = 1/(d(d+2)) */
  for (int d = 2; d <= 4; d++) {
    PetscInt  k2[IMMIX_MAXD] = {2}, k4[IMMIX_MAXD] = {4}, k22[IMMIX_MAXD] = {2, 2};
    PetscReal a2, a4, a22;
    PetscCall(ImmixSphereAverage(d, k2, &a2));
    PetscCall(ImmixSphereAverage(d, k4, &a4));
    PetscCall(ImmixSphereAverage(d, k22, &a22));
    CheckClose("sphere average sigma_1^2", a2, 1.0 / d, 1e-15, 0);
    CheckClose("sphere average sigma_1^4", a4, 3.0 / (d * (d + 2.0)), 1e-15, 0);
    CheckClose("sphere average sigma_1^2 sigma_2^2", a22, 1.0 / (d * (d + 2.0)), 1e-15, 0);
  }
  /* closed forms: several masses, alphas, dimensions, non-Gaussian fourth moments */
  PetscCall(CheckClosedForms(3, 0.5, 1.0, 0.8, 1.3, 0.9, 7.0, 2.5));
  PetscCall(CheckClosedForms(2, 10.0, 1.0, 0.6, 0.4, 1.7, 1.1, 9.0));
  PetscCall(CheckClosedForms(3, 1.0, 1.0, 0.3, 1.0, 1.0, 3.2, 3.2));
  PetscCall(CheckClosedForms(5, 0.05, 1.0, 0.95, 2.0, 0.5, 4.0, 6.0));
  /* quadrature with anisotropic uniform boxes (nonzero means: all odd moments enter) */
  rng = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(rng, 20261213);
  {
    Box      bi = {3, {-1.0, -0.5, -2.0}, {1.5, 2.0, 0.5}}, bj = {3, {-0.3, -1.5, -1.0}, {0.7, 0.5, 1.0}};
    PetscInt e1[] = {1, 0, 0}, e2[] = {1, 1, 0}, e3[] = {2, 1, 0}, e4[] = {2, 0, 2}, e5[] = {2, 2, 1}, e6[] = {3, 2, 1}, e6b[] = {0, 0, 6};
    PetscCall(CheckAgainstQuadrature(rng, 3, 0.9, e1, &bi, &bj, 400000));
    PetscCall(CheckAgainstQuadrature(rng, 3, 0.9, e2, &bi, &bj, 400000));
    PetscCall(CheckAgainstQuadrature(rng, 3, 1.3, e3, &bi, &bj, 400000));
    PetscCall(CheckAgainstQuadrature(rng, 3, 0.7, e4, &bi, &bj, 400000));
    PetscCall(CheckAgainstQuadrature(rng, 3, 1.6, e5, &bi, &bj, 400000));
    PetscCall(CheckAgainstQuadrature(rng, 3, 0.45, e6, &bi, &bj, 400000));
    PetscCall(CheckAgainstQuadrature(rng, 3, 1.1, e6b, &bi, &bj, 400000));
  }
  {
    Box      bi = {2, {-1.0, -0.2}, {1.8, 1.0}}, bj = {2, {-2.0, -1.0}, {0.0, 1.5}};
    PetscInt e3[] = {3, 0}, e4[] = {1, 3}, e5[] = {4, 1};
    PetscCall(CheckAgainstQuadrature(rng, 2, 0.8, e3, &bi, &bj, 400000));
    PetscCall(CheckAgainstQuadrature(rng, 2, 1.2, e4, &bi, &bj, 400000));
    PetscCall(CheckAgainstQuadrature(rng, 2, 0.6, e5, &bi, &bj, 400000));
  }
  {
    Box      bi = {4, {-1, -1, 0, -0.5}, {1, 2, 1, 0.5}}, bj = {4, {-0.5, -1, -1, 0}, {1.5, 0, 1, 2}};
    PetscInt e4[] = {1, 1, 1, 1};
    PetscCall(CheckAgainstQuadrature(rng, 4, 1.0, e4, &bi, &bj, 300000));
  }
  gsl_rng_free(rng);
  /* linearised moments: the ell = 0 sector must add up to the isotropic coefficients
     (a perturbation of f_i with moments iso shifts int V^2n J by sum_k C[k] ...) */
  {
    PetscReal iso_i[3] = {1, 3.0 * 0.8, 15.0 * 0.64 * 1.2}, iso_j[3] = {1, 3.0 * 1.1, 15.0 * 1.21 * 0.9};
    PetscReal P[3], Q[3], C[3];
    PetscCall(ImmixCollisionMomentLinear(NULL, 3, 0.85, 0, 2, iso_i, iso_j, P, Q));
    PetscCall(ImmixCollisionMomentIsotropic(NULL, 3, 0.85, 2, C));
    /* bilinear: d/deps of sum_k C[k] (iso_i + eps di)[k] (iso_j)[2-k] with di = delta_k */
    CheckClose("linear ell=0: P[2] = C[2]", P[2], C[2], 1e-13, 1e-15);
    CheckClose("linear ell=0: P[1] = C[1] <V^2>_j", P[1], C[1] * iso_j[1], 1e-13, 1e-15);
    CheckClose("linear ell=0: Q[1] = C[1] <V^2>_i", Q[1], C[1] * iso_i[1], 1e-13, 1e-15);
    CheckClose("linear ell=0: Q[2] = C[0]", Q[2], C[0], 1e-13, 1e-15);
  }
  PetscCall(PetscFinalize());
  return CheckSummary("test_moments");
}
