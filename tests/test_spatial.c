/*
   Spatial modes of the linearised Boltzmann equation about the HCS (src/spectrum/spatial.c,
   docs/spatial.md):
   - k = 0: the spectrum of A(0) (all sectors) is the homogeneous Cartesian spectrum of
     src/spectrum/spectrum.c, and each sector holds its exact hydrodynamic values
   - k^2 coefficients (Richardson from k = 1e-3, 2e-3) of the hydrodynamic modes against
     the Navier-Stokes matrix X.7 with the transport module's coefficients: shear (eta),
     diffusion and density (D, Dp, D'), momentum, temperature (L + kappa); single gas
     (mechanically equivalent species) and mixtures of the disordered phase
   - shear coefficient of the single inelastic Maxwell gas from its closed form
     eta = p/(nu (nu_eta - zeta_s/2)), zeta_s = (1-alpha^2)/(2d), nu_eta = (1+alpha)(d+1-alpha)/(d(d+2))
   - elastic single gas (d = 3): shear = kinematic viscosity, diffusion = D0, heat mode
     kappa/(n c_p), sound speed sqrt(5T/3m) and attenuation, all from the Funk-Hecke rates
   - truncation independence of the k^2 coefficients (N = 3..6) and convergence in N at
     finite k
   - mixtures: the temperature mode differs from NS at O(k^2), by the same amount at every
     N >= 4, and agrees with NS + the second-order cooling rate zeta^(2) (docs/transport.md
     T.10.9, docs/spatial.md sect. 4) to ~1e-7 at three points; zeta^(1) = 0 (T.10.4)
*/
#include <immix/spatial.h>
#include <immix/spectrum.h>
#include <slepcsys.h>
#include <string.h>
#include "check.h"
#include "fixtures.h"

#define H1 1e-3

/* k^2 coefficients of the hydrodynamic modes (Boltzmann and NS), Richardson from h, 2h */
static PetscErrorCode C2(ImmixSpatial sp, PetscReal h, ImmixSpatialHydro *o, PetscReal cb[], PetscReal cn[])
{
  PetscReal         k[2] = {h, 2 * h};
  ImmixSpatialHydro out[2];

  PetscFunctionBegin;
  PetscCall(ImmixSpatialHydroModes(sp, 2, k, out));
  for (PetscInt j = 0; j < out[0].n; j++) {
    PetscReal b1 = (out[0].re[j] - out[0].s0[j]) / (h * h), b2 = (out[1].re[j] - out[1].s0[j]) / (4 * h * h);
    PetscReal n1 = (out[0].ns_re[j] - out[0].s0[j]) / (h * h), n2 = (out[1].ns_re[j] - out[1].s0[j]) / (4 * h * h);
    cb[j] = (4 * b1 - b2) / 3;
    cn[j] = (4 * n1 - n2) / 3;
  }
  *o = out[0];
  PetscFunctionReturn(0);
}

static PetscInt Find(const ImmixSpatialHydro *o, const char *name)
{
  for (PetscInt j = 0; j < o->n; j++)
    if (!strcmp(o->name[j], name)) return j;
  return -1;
}

static int CmpRe(const void *a, const void *b)
{
  const PetscReal *x = (const PetscReal *)a, *y = (const PetscReal *)b;
  if (x[0] != y[0]) return x[0] < y[0] ? 1 : -1;
  return x[1] < y[1] ? 1 : (x[1] > y[1] ? -1 : 0);
}

/* k = 0: A(0) over all sectors = homogeneous Cartesian spectrum */
static PetscErrorCode TestKZero(ImmixMixture m, PetscInt N)
{
  ImmixSpatial     sp;
  ImmixSpectrum    hs;
  const ImmixMode *md;
  PetscInt         n, nm;
  const PetscReal *re, *im;
  PetscReal       *a, *b, err = 0;
  char             name[128];

  PetscFunctionBegin;
  PetscCall(ImmixSpatialCreate(PETSC_COMM_SELF, &sp));
  PetscCall(ImmixSpatialSetDegree(sp, N));
  PetscCall(ImmixSpatialSetSector(sp, IMMIX_SPATIAL_FULL));
  PetscCall(ImmixSpatialSetState(sp, &m));
  PetscCall(ImmixSpatialSolve(sp, 0.0, &n, &re, &im));
  PetscCall(ImmixSpectrumCreate(PETSC_COMM_SELF, &hs));
  PetscCall(ImmixSpectrumSetDegree(hs, N));
  PetscCall(ImmixSpectrumSetAssembly(hs, IMMIX_ASSEMBLY_CARTESIAN));
  PetscCall(ImmixSpectrumCompute(hs, &m));
  PetscCall(ImmixSpectrumGetModes(hs, &nm, &md));
  PetscCall(PetscSNPrintf(name, sizeof(name), "k=0 d=%d mu=%g N=%d: spatial size = cartesian size", (int)m.d, (double)m.mu, (int)N));
  CheckTrue(name, n == nm);
  PetscCall(PetscMalloc2(2 * n, &a, 2 * nm, &b));
  for (PetscInt t = 0; t < n; t++) a[2 * t] = re[t], a[2 * t + 1] = PetscAbsReal(im[t]);
  for (PetscInt t = 0; t < nm; t++) b[2 * t] = md[t].re, b[2 * t + 1] = PetscAbsReal(md[t].im);
  qsort(a, n, 2 * sizeof(PetscReal), CmpRe);
  qsort(b, nm, 2 * sizeof(PetscReal), CmpRe);
  for (PetscInt t = 0; t < PetscMin(n, nm); t++) err = PetscMax(err, PetscAbsReal(a[2 * t] - b[2 * t]) + PetscAbsReal(a[2 * t + 1] - b[2 * t + 1]));
  PetscCall(PetscSNPrintf(name, sizeof(name), "k=0 d=%d mu=%g N=%d: eigenvalues = homogeneous spectrum (max deviation)", (int)m.d, (double)m.mu, (int)N));
  CheckClose(name, err, 0, 0, 1e-9);
  PetscCall(PetscFree2(a, b));
  PetscCall(ImmixSpectrumDestroy(&hs));
  PetscCall(ImmixSpatialDestroy(&sp));
  PetscFunctionReturn(0);
}

/* k^2 coefficient of the temperature mode of NS + the second-order cooling rate
   zeta^(2) = Z[0] lap x1 + Z[1] lap p/p + Z[2] lap T/T (docs/transport.md T.10.9): the
   energy row of X.7 gets d pi/d tau += -zeta^(2)/nu = g (Z[0] x + Z[1] pi + Z[2] theta),
   theta = pi - rn, g = (mbar/2) k^2; the eigenvalue is the one nearest to s0 + cn k^2 */
static PetscErrorCode TemperatureZeta2(const ImmixMixture *m, const ImmixTransport *tr, PetscReal h, PetscReal s0, PetscReal cn, PetscReal *c2)
{
  PetscReal Z[3], y[3], c[2];

  PetscFunctionBegin;
  PetscCall(ImmixTransportSecondOrderCooling(m, tr, Z, y));
  for (int t = 0; t < 2; t++) {
    PetscReal k = (t + 1) * h, g = 0.5 * m->mbar * k * k, A[64], re[8], im[8], vr[64], vi[64], best = PETSC_MAX_REAL, v = 0;
    PetscInt  n;
    PetscCall(ImmixSpatialNavierStokesMatrix(m, tr, IMMIX_SPATIAL_LONGITUDINAL, k, &n, A));
    A[2 * n + 0] += g * Z[0];
    A[2 * n + 1] -= g * Z[2];
    A[2 * n + 2] += g * (Z[1] + Z[2]);
    PetscCall(ImmixSpatialEig(n, A, re, im, vr, vi));
    for (PetscInt q = 0; q < n; q++) {
      PetscReal dd = PetscAbsReal(re[q] - (s0 + cn * k * k)) + PetscAbsReal(im[q]);
      if (dd < best) best = dd, v = re[q];
    }
    c[t] = (v - s0) / (k * k);
  }
  *c2 = (4 * c[0] - c[1]) / 3;
  PetscFunctionReturn(0);
}

/* all hydrodynamic k^2 coefficients against NS; the temperature mode only where
   temp_exact (mechanically equivalent species); returns the temperature deviation from NS
   and (tdev2) from NS + zeta^(2); density_pair: assert the two density-origin modes */
static PetscErrorCode TestNS(const char *label, ImmixMixture m, PetscInt N, PetscBool temp_exact, PetscBool density_pair, PetscReal *tdev, PetscReal *tdev2)
{
  ImmixSpatial      sp;
  ImmixSpatialHydro o;
  PetscReal         cb[IMMIX_SPATIAL_MAXHYDRO], cn[IMMIX_SPATIAL_MAXHYDRO];
  char              name[160];
  PetscBool         ok;
  const ImmixTransport *tr;

  PetscFunctionBegin;
  PetscCall(ImmixSpatialCreate(PETSC_COMM_SELF, &sp));
  PetscCall(ImmixSpatialSetDegree(sp, N));
  PetscCall(ImmixSpatialSetSector(sp, IMMIX_SPATIAL_TRANSVERSE));
  PetscCall(ImmixSpatialSetState(sp, &m));
  PetscCall(ImmixSpatialGetTransport(sp, &tr, &ok));
  PetscCall(PetscSNPrintf(name, sizeof(name), "%s N=%d: transport coefficients finite", label, (int)N));
  CheckTrue(name, ok);
  PetscCall(C2(sp, H1, &o, cb, cn));
  PetscCall(PetscSNPrintf(name, sizeof(name), "%s N=%d: shear k^2 coefficient = -eta mbar/(2 rho) (X.6)", label, (int)N));
  CheckClose(name, cb[0], -tr->eta * 0.5 * m.mbar / m.rho, 1e-7, 0);
  PetscCall(ImmixSpatialSetSector(sp, IMMIX_SPATIAL_LONGITUDINAL));
  PetscCall(ImmixSpatialSetState(sp, &m));
  PetscCall(C2(sp, H1, &o, cb, cn));
  for (PetscInt j = 0; j < o.n; j++) {
    PetscBool temp = (PetscBool)!strcmp(o.name[j], "temperature");
    PetscBool dens = (PetscBool)(!strcmp(o.name[j], "density") || !strcmp(o.name[j], "diffusion"));
    if (temp) {
      PetscReal cz = 0;
      PetscCall(TemperatureZeta2(&m, tr, H1, o.s0[j], cn[j], &cz));
      *tdev  = cb[j] - cn[j];
      *tdev2 = cb[j] - cz;
      printf("# %s N=%d: temperature-mode c2 Boltzmann %.9f, NS %.9f, NS + zeta^(2) %.9f\n", label, (int)N, cb[j], cn[j], cz);
      PetscCall(PetscSNPrintf(name, sizeof(name), "%s N=%d: temperature mode k^2 coefficient = NS + zeta^(2) (T.10.9)", label, (int)N));
      if (N >= 4) CheckClose(name, cb[j], cz, 1e-6, 1e-7); /* exact for N >= q_l + 2 = 4 (sect. 2) */
    }
    if (dens && !density_pair) {
      printf("# %s N=%d: %s mode c2 Boltzmann %.9f, NS %.9f (not asserted)\n", label, (int)N, o.name[j], cb[j], cn[j]);
      continue;
    }
    if (temp && !temp_exact) continue;
    PetscCall(PetscSNPrintf(name, sizeof(name), "%s N=%d: %s mode k^2 coefficient = NS (X.7)", label, (int)N, o.name[j]));
    CheckClose(name, cb[j], cn[j], 1e-6, 1e-7);
  }
  CheckTrue("longitudinal sector has a diffusion mode", Find(&o, "diffusion") >= 0);
  PetscCall(ImmixSpatialDestroy(&sp));
  PetscFunctionReturn(0);
}

/* elastic single gas d = 3 (m1 = m2 = 1: mbar = 1/2, rho = n = 1): closed forms */
static PetscErrorCode TestElastic(void)
{
  ImmixSpatial      sp;
  ImmixMixture      m = Mix(3, 1.0, 0.4, 1, 1, 1);
  PetscReal         h = 3e-3, k[2] = {h, 2 * h}, cr[2][2], ci[2], c2r[2], cs[2];
  ImmixSpatialHydro o[2];
  PetscInt          nr;
  /* Funk-Hecke (docs/spectrum.md sect. 3), d = 3: shear rate 2/(d+2) = 2/5, heat-flux rate
     4/15, tagged-particle rate 1/d: eta = 5/2, kappa = (5/2)/(4/15) = 75/8, D = 3 (units
     n = T = m = nu = 1), k_phys^2/nu^2 = (mbar/2) k^2 = k^2/4 (X.2) */
  const PetscReal eta = 2.5, kappa = 75.0 / 8, D = 3, cp = 2.5, gam = 5.0 / 3;

  PetscFunctionBegin;
  PetscCall(ImmixSpatialCreate(PETSC_COMM_SELF, &sp));
  PetscCall(ImmixSpatialSetDegree(sp, 4));
  PetscCall(ImmixSpatialSetSector(sp, IMMIX_SPATIAL_TRANSVERSE));
  PetscCall(ImmixSpatialSetState(sp, &m));
  PetscCall(ImmixSpatialHydroModes(sp, 2, k, o));
  CheckClose("elastic d=3: shear k^2 coefficient = -(eta/rho)/4 (kinematic viscosity)", (4 * o[0].re[0] / (h * h) - o[1].re[0] / (4 * h * h)) / 3, -eta / 4, 1e-6, 0);
  PetscCall(ImmixSpatialSetSector(sp, IMMIX_SPATIAL_LONGITUDINAL));
  PetscCall(ImmixSpatialSetState(sp, &m));
  PetscCall(ImmixSpatialHydroModes(sp, 2, k, o));
  /* two real modes (diffusion, heat) and one sound pair */
  for (PetscInt t = 0; t < 2; t++) {
    nr = 0;
    for (PetscInt j = 0; j < o[t].n; j++) {
      if (PetscAbsReal(o[t].im[j]) < 1e-12) {
        if (nr < 2) cr[t][nr] = o[t].re[j];
        nr++;
      } else if (o[t].im[j] > 0) {
        cs[t] = o[t].re[j];
        ci[t] = o[t].im[j];
      }
    }
    CheckTrue("elastic d=3: two real longitudinal hydrodynamic modes + one sound pair", nr == 2);
    if (cr[t][0] < cr[t][1]) {
      PetscReal s = cr[t][0];
      cr[t][0]    = cr[t][1];
      cr[t][1]    = s;
    }
  }
  for (int s = 0; s < 2; s++) c2r[s] = (4 * cr[0][s] / (h * h) - cr[1][s] / (4 * h * h)) / 3;
  CheckClose("elastic d=3: diffusion k^2 coefficient = -D/4 (D = D0)", c2r[0], -D / 4, 1e-6, 0);
  CheckClose("elastic d=3: heat mode k^2 coefficient = -kappa/(n c_p)/4", c2r[1], -kappa / cp / 4, 1e-6, 0);
  CheckClose("elastic d=3: sound speed Im s/k = sqrt(gamma T/m)/2", (4 * ci[0] / h - ci[1] / (2 * h)) / 3, PetscSqrtReal(gam) / 2, 1e-6, 0);
  CheckClose("elastic d=3: sound attenuation = -[(4/3) eta/rho + (gamma-1) kappa/(n c_p)]/8", (4 * cs[0] / (h * h) - cs[1] / (4 * h * h)) / 3, -(4.0 / 3 * eta + (gam - 1) * kappa / cp) / 8, 1e-5, 0);
  PetscCall(ImmixSpatialDestroy(&sp));
  PetscFunctionReturn(0);
}

/* single inelastic gas, closed-form eta (independent of the transport module) */
static PetscErrorCode TestSingleGasShear(PetscInt d, PetscReal alpha)
{
  ImmixSpatial      sp;
  ImmixMixture      m = Mix(d, 1.0, 0.5, alpha, alpha, alpha);
  ImmixSpatialHydro o;
  PetscReal         cb[IMMIX_SPATIAL_MAXHYDRO], cn[IMMIX_SPATIAL_MAXHYDRO];
  PetscReal         nueta = (1 + alpha) * (d + 1 - alpha) / (d * (d + 2.0)), zeta = (1 - alpha * alpha) / (2.0 * d), eta = 1 / (nueta - zeta / 2);
  char              name[128];

  PetscFunctionBegin;
  PetscCall(ImmixSpatialCreate(PETSC_COMM_SELF, &sp));
  PetscCall(ImmixSpatialSetDegree(sp, 3));
  PetscCall(ImmixSpatialSetSector(sp, IMMIX_SPATIAL_TRANSVERSE));
  PetscCall(ImmixSpatialSetState(sp, &m));
  PetscCall(C2(sp, H1, &o, cb, cn));
  PetscCall(PetscSNPrintf(name, sizeof(name), "single IMM gas d=%d alpha=%g: shear s0 = -lambda/2 = zeta*/2", (int)d, (double)alpha));
  CheckClose(name, o.s0[0], zeta / 2, 1e-12, 1e-14);
  PetscCall(PetscSNPrintf(name, sizeof(name), "single IMM gas d=%d alpha=%g: shear k^2 coefficient = -(eta/rho)/4, eta = 1/(nu_eta* - zeta*/2)", (int)d, (double)alpha));
  CheckClose(name, cb[0], -eta / 4, 1e-7, 0);
  PetscCall(ImmixSpatialDestroy(&sp));
  PetscFunctionReturn(0);
}

/* convergence in N at finite k: the hydrodynamic eigenvalues at k = 0.1 */
static PetscErrorCode TestConvergence(ImmixMixture m, PetscInt N0, PetscInt N1, PetscReal kk)
{
  ImmixSpatial      sp;
  ImmixSpatialHydro o[IMMIX_SPECTRUM_MAXDEGREE];
  PetscReal         dev[IMMIX_SPECTRUM_MAXDEGREE], k[1] = {kk};
  char              name[160];

  PetscFunctionBegin;
  PetscCall(ImmixSpatialCreate(PETSC_COMM_SELF, &sp));
  for (PetscInt N = N0; N <= N1; N++) {
    PetscCall(ImmixSpatialSetDegree(sp, N));
    PetscCall(ImmixSpatialSetState(sp, &m));
    PetscCall(ImmixSpatialHydroModes(sp, 1, k, &o[N]));
  }
  for (PetscInt N = N0; N < N1; N++) {
    dev[N] = 0;
    for (PetscInt j = 0; j < o[N].n; j++) dev[N] = PetscMax(dev[N], PetscAbsReal(o[N].re[j] - o[N1].re[j]) + PetscAbsReal(o[N].im[j] - o[N1].im[j]));
    printf("# convergence d=%d mu=%g k=%g: max |s_N - s_%d| over the longitudinal hydrodynamic modes, N = %d: %.3e\n", (int)m.d, (double)m.mu, (double)kk, (int)N1, (int)N, dev[N]);
  }
  PetscCall(PetscSNPrintf(name, sizeof(name), "convergence d=%d mu=%g k=%g: |s_%d - s_%d| < |s_%d - s_%d|/100", (int)m.d, (double)m.mu, (double)kk, (int)(N1 - 1), (int)N1, (int)N0, (int)N1));
  CheckTrue(name, dev[N1 - 1] < 1e-2 * dev[N0]);
  PetscCall(PetscSNPrintf(name, sizeof(name), "convergence d=%d mu=%g k=%g: |s_%d - s_%d| < 1e-5", (int)m.d, (double)m.mu, (double)kk, (int)(N1 - 1), (int)N1));
  CheckClose(name, dev[N1 - 1], 0, 0, 1e-5);
  PetscCall(ImmixSpatialDestroy(&sp));
  PetscFunctionReturn(0);
}

int main(int argc, char **argv)
{
  PetscReal tdev[8], tdev2[8], t, t2;

  PetscCall(SlepcInitialize(&argc, &argv, NULL, NULL));
  PetscCall(TestKZero(Mix(3, 2.0, 0.3, 0.8, 0.8, 0.8), 4));
  PetscCall(TestKZero(Mix(2, 1.0, 0.3, 0.9, 0.6, 0.9), 6));
  PetscCall(TestElastic());
  PetscCall(TestSingleGasShear(3, 0.8));
  PetscCall(TestSingleGasShear(2, 0.6));
  /* single gas (mechanically equivalent species): every mode, also the temperature mode */
  PetscCall(TestNS("single gas d=3 alpha=0.8 x1=0.5", Mix(3, 1.0, 0.5, 0.8, 0.8, 0.8), 4, PETSC_TRUE, PETSC_TRUE, &t, &t2));
  PetscCall(TestNS("single gas d=2 alpha=0.8 x1=0.2", Mix(2, 1.0, 0.2, 0.8, 0.8, 0.8), 4, PETSC_TRUE, PETSC_TRUE, &t, &t2));
  /* mixtures in the disordered phase: fig. 3 system at mu = 1, x1 = 0.3; fig. 2-type mu = 2;
     fig. 3 system at mu = 5 (N = 6: docs/spatial.md sect. 6).  The temperature mode agrees
     with NS + zeta^(2), not with NS (zeta^(1) = 0, T.10.4) */
  PetscCall(TestNS("fig3 mixture d=2 mu=1 x1=0.3", Mix(2, 1.0, 0.3, 0.9, 0.6, 0.9), 4, PETSC_FALSE, PETSC_TRUE, &tdev[4], &tdev2[4]));
  PetscCall(TestNS("fig3 mixture d=2 mu=1 x1=0.3", Mix(2, 1.0, 0.3, 0.9, 0.6, 0.9), 6, PETSC_FALSE, PETSC_TRUE, &tdev[6], &tdev2[6]));
  PetscCall(TestNS("mixture d=3 mu=2 x1=0.3 alpha=0.8", Mix(3, 2.0, 0.3, 0.8, 0.8, 0.8), 4, PETSC_FALSE, PETSC_TRUE, &tdev[0], &tdev2[0]));
  PetscCall(TestNS("fig3 mixture d=2 mu=5 x1=0.3", Mix(2, 5.0, 0.3, 0.9, 0.6, 0.9), 6, PETSC_FALSE, PETSC_FALSE, &tdev[1], &tdev2[1]));
  printf("# temperature mode k^2 coefficient, Boltzmann - NS: fig3 mixture N=4 %.6e, N=6 %.6e; d=3 mu=2 alpha=0.8 %.6e; fig3 mu=5 %.6e\n", tdev[4], tdev[6], tdev[0], tdev[1]);
  printf("# temperature mode k^2 coefficient, Boltzmann - (NS + zeta^(2)): fig3 mixture N=4 %.3e, N=6 %.3e; d=3 mu=2 alpha=0.8 %.3e; fig3 mu=5 %.3e\n", tdev2[4], tdev2[6], tdev2[0], tdev2[1]);
  CheckClose("fig3 mixture: temperature-mode deviation from NS independent of N (4 vs 6)", tdev[6], tdev[4], 1e-5, 1e-8);
  CheckClose("fig3 mixture: temperature-mode deviation from NS (measured, = zeta^(2) effect)", tdev[4], -2.456414e-2, 1e-4, 0);
  CheckClose("d=3 mu=2 mixture: temperature-mode deviation from NS (measured, = zeta^(2) effect)", tdev[0], 3.139173e-2, 1e-4, 0);
  CheckClose("fig3 mu=5 mixture: temperature-mode deviation from NS (measured, = zeta^(2) effect)", tdev[1], 3.752380e-1, 1e-4, 0);
  /* N = 3 misses the temperature k^2 coefficient (left eigenvector degree 2 + 2) */
  PetscCall(TestNS("fig3 mixture d=2 mu=1 x1=0.3", Mix(2, 1.0, 0.3, 0.9, 0.6, 0.9), 3, PETSC_FALSE, PETSC_TRUE, &tdev[3], &tdev2[3]));
  CheckTrue("fig3 mixture: N = 3 is not enough for the temperature k^2 coefficient (left eigenvector degree 2 + 2)", PetscAbsReal(tdev[3] - tdev[4]) > 1e-2);
  PetscCall(TestConvergence(Mix(2, 1.0, 0.3, 0.9, 0.6, 0.9), 3, 7, 0.02));
  PetscCall(TestConvergence(Mix(3, 1.0, 0.5, 0.8, 0.8, 0.8), 3, 7, 0.02));
  PetscCall(SlepcFinalize());
  return CheckSummary("test_spatial");
}
