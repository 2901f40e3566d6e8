/*
   The assembled collisional coefficients of the transport systems against a direct Monte
   Carlo quadrature over (V1, V2, sigma) of the linearised collision integrals:
     heat flux  (degree 3, ell = 1, n = 1): chi_ij, Bmass_ij   (psi = m_i V^2 V_x / 2)
     mass flux  (degree 1):                 Lmass_ij            (psi = m_i V_x)
     viscosity  (degree 2, ell = 2):        tau_ij              (psi = m_i V_x V_y)
   Reference distributions: Gaussians with the HCS partial temperatures (the degree-3
   linearised moments depend on the reference only through <V^2>_i); perturbations
   df_i = f_i phi_i with phi_i = a_i V_x + b_i V_x V^2 (vector) or c_i V_x V_y (tensor), so
     int psi_i sum_j (J_ij[df_i, f_j] + J_ij[f_i, df_j]) = sum_j x_j n_i << (psi_i(V1') - psi_i(V1)) (phi_i(V1) + phi_j(V2)) >>
   (units nu = n = 1), to be compared with -(chi q + Bmass j), -(Lmass j), -(tau P).
   Tolerance: 5 standard errors.  Fixed seed.
*/
#include <immix/transport.h>
#include <gsl/gsl_rng.h>
#include <gsl/gsl_randist.h>
#include "check.h"

typedef struct {
  double a[2], b[2], c[2];
} Perturbation;

static void Direction(gsl_rng *r, int d, double s[])
{
  if (d == 2) gsl_ran_dir_2d(r, &s[0], &s[1]);
  else gsl_ran_dir_3d(r, &s[0], &s[1], &s[2]);
}

static PetscErrorCode Check(gsl_rng *rng, const ImmixMixture *m, const Perturbation *ph, long N)
{
  ImmixTransportSystems s;
  char                  nm[200], tag[96];
  int                   d = (int)m->d;
  double                sig[2], j[2], q[2], P[2];

  PetscFunctionBegin;
  PetscCall(ImmixTransportAssemble(m, IMMIX_CUMULANT_GAUSSIAN, &s));
  PetscCall(PetscSNPrintf(tag, sizeof(tag), "d=%d mu=%g x1=%g a=(%g,%g,%g) [%ld samples/pair]", d, (double)m->mu, (double)m->x1, (double)m->alpha[0][0], (double)m->alpha[1][1], (double)m->alpha[0][1], N));
  for (int i = 0; i < 2; i++) {
    double v = s.T[i] / m->m[i], ni = m->x[i];
    sig[i] = v;
    j[i]   = m->m[i] * ni * (ph->a[i] * v + ph->b[i] * (d + 2) * v * v);
    q[i]   = 0.5 * m->m[i] * ni * (ph->a[i] * (d + 2) * v * v + ph->b[i] * (d + 2) * (d + 4) * v * v * v);
    P[i]   = m->m[i] * ni * ph->c[i] * v * v;
  }
  for (int i = 0; i < 2; i++) {
    double mc[3] = {0, 0, 0}, var[3] = {0, 0, 0}, want[3];
    for (int jj = 0; jj < 2; jj++) {
      double a = m->mred[jj][i] * (1 + m->alpha[i][jj]), w = m->x[jj] * m->x[i]; /* omega_ij n_i = x_j x_i */
      double sum[3] = {0, 0, 0}, sum2[3] = {0, 0, 0};
      for (long k = 0; k < N; k++) {
        double V1[3] = {0, 0, 0}, V2[3] = {0, 0, 0}, sg[3] = {0, 0, 0}, Vp[3], sdg = 0, x[3];
        double v1s = 0, v2s = 0, vps = 0;
        for (int c = 0; c < d; c++) {
          V1[c] = gsl_ran_gaussian_ziggurat(rng, sqrt(sig[i]));
          V2[c] = gsl_ran_gaussian_ziggurat(rng, sqrt(sig[jj]));
        }
        Direction(rng, d, sg);
        for (int c = 0; c < d; c++) sdg += sg[c] * (V1[c] - V2[c]);
        for (int c = 0; c < d; c++) {
          Vp[c] = V1[c] - a * sdg * sg[c];
          v1s += V1[c] * V1[c];
          v2s += V2[c] * V2[c];
          vps += Vp[c] * Vp[c];
        }
        {
          double phv = ph->a[i] * V1[0] + ph->b[i] * V1[0] * v1s + ph->a[jj] * V2[0] + ph->b[jj] * V2[0] * v2s;
          double pht = ph->c[i] * V1[0] * V1[1] + ph->c[jj] * V2[0] * V2[1];
          x[0]       = 0.5 * m->m[i] * (vps * Vp[0] - v1s * V1[0]) * phv; /* heat */
          x[1]       = m->m[i] * (Vp[0] - V1[0]) * phv;                   /* mass */
          x[2]       = m->m[i] * (Vp[0] * Vp[1] - V1[0] * V1[1]) * pht;   /* viscosity */
        }
        for (int t = 0; t < 3; t++) {
          sum[t] += x[t];
          sum2[t] += x[t] * x[t];
        }
      }
      for (int t = 0; t < 3; t++) {
        double mean = sum[t] / N;
        mc[t] += w * mean;
        var[t] += w * w * (sum2[t] / N - mean * mean) / N;
      }
    }
    want[0] = -(s.chi[i][0] * q[0] + s.chi[i][1] * q[1] + s.Bmass[i][0] * j[0] + s.Bmass[i][1] * j[1]);
    want[1] = -(s.Lmass[i][0] * j[0] + s.Lmass[i][1] * j[1]);
    want[2] = -(s.tau[i][0] * P[0] + s.tau[i][1] * P[1]);
    PetscCall(PetscSNPrintf(nm, sizeof(nm), "MC quadrature degree 3 (heat flux) species %d: -(chi q + B j) %s", i + 1, tag));
    CheckClose(nm, want[0], mc[0], 0, 5 * sqrt(var[0]));
    PetscCall(PetscSNPrintf(nm, sizeof(nm), "MC quadrature degree 1 (mass flux) species %d: -(Lmass j) %s", i + 1, tag));
    CheckClose(nm, want[1], mc[1], 0, 5 * sqrt(var[1]));
    PetscCall(PetscSNPrintf(nm, sizeof(nm), "MC quadrature degree 2 (shear) species %d: -(tau P) %s", i + 1, tag));
    CheckClose(nm, want[2], mc[2], 0, 5 * sqrt(var[2]));
    PetscCall(PetscSNPrintf(nm, sizeof(nm), "MC heat-flux test is sensitive: |signal| > 40 standard errors, species %d %s", i + 1, tag));
    CheckTrue(nm, PetscAbsReal(want[0]) > 40 * sqrt(var[0]));
  }
  PetscFunctionReturn(0);
}

int main(int argc, char **argv)
{
  gsl_rng *rng;

  PetscCall(PetscInitialize(&argc, &argv, NULL, NULL));
  rng = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(rng, 20260512);
  {
    ImmixMixture m;
    Perturbation p1 = {{0.7, -0.4}, {0.3, 0.5}, {0.8, -0.6}}, p2 = {{-0.2, 0.9}, {0.6, -0.1}, {0.4, 1.1}};
    PetscCall(ImmixMixtureSetDefaults(&m));
    m.d = 3; m.mu = 2.5; m.x1 = 0.3; m.alpha[0][0] = 0.7; m.alpha[1][1] = 0.8; m.alpha[0][1] = m.alpha[1][0] = 0.6;
    PetscCall(ImmixMixtureSetUp(&m));
    PetscCall(Check(rng, &m, &p1, 4000000));
    m.d = 2; m.mu = 0.2; m.x1 = 0.6; m.alpha[0][0] = 0.9; m.alpha[1][1] = 0.5; m.alpha[0][1] = m.alpha[1][0] = 0.75;
    PetscCall(ImmixMixtureSetUp(&m));
    PetscCall(Check(rng, &m, &p2, 4000000));
  }
  gsl_rng_free(rng);
  PetscCall(PetscFinalize());
  return CheckSummary("test_transport_quadrature");
}
