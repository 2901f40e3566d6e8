/*
   The linearised-Boltzmann initial-value response of the wave observables (src/compare/
   boltz_response.c; docs/dsmc_spatial.md, "Boltzmann initial-value response") against
   independent routes:
   (f) the initial moment vectors carry the initial state of the NS response (SD.4):
       heat pi = 0, rn = -1; concentration delta T/T = x1 x2 (T1 - T2) with T1 from the HCS
       module; shear momentum 1;
   (a) mechanically equivalent species: the concentration wave excites the tagged-particle
       sector only (total density stays 0), its late-time rate is the hierarchy's diffusion
       eigenvalue (ImmixSpatialHydroModes), and the amplitude of that mode is
       C = exp(-lambda tau_c) + O(k^4), tau_c the velocity correlation time of the transport
       module (the O(k^2) cumulant of a tagged particle with exponential velocity memory);
   (b) small k: the Boltzmann response converges to the NS response
       (ImmixDSMCSpatialTheoryResponse) as O(k^2), measured from two k;
   (c) the degree convergence at fixed k: the elastic gas (converged), the disordered control
       of the experiment (mu = 2, x1 = 1e-3, printed; one point asserted);
   (d) matrix exponential and GSL's rk8pd agree;
   (e) the ordered phase: no hierarchy of degree 4, ok FALSE, +inf;
   (g) the Hermite closure X.11: the truncated streaming matrix Sr = (A(k) - A(0))/k has the
       eigenvalues i sigma_i z, z the zeros of He_(N + 1 - e_2) (Gauss-Hermite nodes, GSL), for
       each species and transverse exponent e_2: free streaming in the Hermite basis.
*/
#include <immix.h>
#include <immix/compare.h>
#include <immix/spatial.h>
#include "check.h"
#include <gsl/gsl_sf_hermite.h>

#define NT 401

static PetscErrorCode Mix(ImmixContext ctx, PetscInt d, PetscReal mu, PetscReal x1, PetscReal a11, PetscReal a22, PetscReal a12, ImmixMixture *mix)
{
  PetscFunctionBegin;
  PetscCall(ImmixMixtureSetValues(mix, d, mu, x1, a11, a22, a12));
  PetscCall(ImmixMixtureSetContext(mix, ctx));
  PetscFunctionReturn(0);
}

static PetscErrorCode Hierarchy(const ImmixMixture *mix, PetscInt N, ImmixSpatialSector sec, ImmixSpatial *sp)
{
  PetscFunctionBegin;
  PetscCall(ImmixSpatialCreate(PETSC_COMM_SELF, sp));
  PetscCall(ImmixSpatialSetDegree(*sp, N));
  PetscCall(ImmixSpatialSetSector(*sp, sec));
  PetscCall(ImmixSpatialSetClosure(*sp, IMMIX_SPATIAL_CLOSURE_HERMITE));
  PetscCall(ImmixSpatialSetState(*sp, mix));
  PetscFunctionReturn(0);
}

/* the moment delta m_i[c^e] of y (e given as up to 3 exponents) */
static PetscReal Mom(ImmixSpatial sp, const PetscReal y[], PetscInt i, PetscInt e0, PetscInt e1, PetscInt e2)
{
  PetscInt e[IMMIX_MAXD] = {e0, e1, e2}, a;
  if (ImmixSpatialGetIndex(sp, i, e, &a) || a < 0) return IMMIX_INF;
  return y[a];
}

/* fitted rate over the e-fold window [0, 1/|s|] of the NS response (200 samples) */
static PetscErrorCode EfoldRates(const ImmixMixture *mix, const ImmixDSMCSpatialTheory *th, ImmixDSMCSpatialWave w, PetscReal k, PetscReal *rb, PetscReal *rn)
{
  PetscReal s, dt;
  PetscBool ok1, ok2;

  PetscFunctionBegin;
  PetscCall(ImmixDSMCSpatialTheoryResponseRate(mix, th, w, k, 0.1, 0, 50, &s, &ok1));
  dt = 1 / (200 * PetscAbsReal(s));
  PetscCall(ImmixDSMCSpatialTheoryResponseRate(mix, th, w, k, dt, 0, 200, rn, &ok1));
  PetscCall(ImmixDSMCSpatialBoltzmannResponseRate(mix, 6, w, k, dt, 0, 200, rb, &ok2));
  if (!ok1 || !ok2) *rb = *rn = IMMIX_INF;
  PetscFunctionReturn(0);
}

int main(int argc, char **argv)
{
  ImmixContext           ctx;
  ImmixMixture           mix;
  ImmixDSMCSpatialTheory th;
  static PetscReal       t[NT], aB[NT], aN[NT];
  char                   name[512];

  PetscFunctionBeginUser;
  PetscCall(SlepcInitialize(&argc, &argv, NULL, NULL));
  PetscCall(ImmixContextCreate(PETSC_COMM_SELF, &ctx));
  for (PetscInt i = 0; i < NT; i++) t[i] = 0.25 * i; /* tau 0 .. 100 */

  /* (f) initial vectors against the NS initial state (fig. 3 gas, x1 = 0.2, mu = 2) */
  PetscCall(Mix(ctx, 2, 2, 0.2, 0.9, 0.6, 0.9, &mix));
  PetscCall(ImmixDSMCSpatialTheoryCompute(&mix, &th));
  {
    ImmixSpatial             sp;
    ImmixSpatialPerturbation p;
    PetscReal                y[512], x1 = mix.x1, x2 = 1 - x1, T1 = th.hcs.p1_over_x1, T2 = (1 - x1 * T1) / x2, pi, rn;
    PetscInt                 n;
    PetscCall(Hierarchy(&mix, 6, IMMIX_SPATIAL_LONGITUDINAL, &sp));
    PetscCall(ImmixSpatialGetSize(sp, &n));
    CheckTrue("fig. 3 gas: longitudinal sector of degree 6 fits the test's storage", n <= 512);
    PetscCall(PetscMemzero(&p, sizeof(p)));
    p.dn[0] = p.dn[1] = -1, p.dT[0] = p.dT[1] = 1; /* heat */
    PetscCall(ImmixSpatialInitialVector(sp, &p, y));
    rn = Mom(sp, y, 0, 0, 0, 0) + Mom(sp, y, 1, 0, 0, 0);
    pi = 0;
    for (PetscInt i = 0; i < 2; i++) pi += 2 * mix.m[i] / (mix.d * mix.mbar) * (Mom(sp, y, i, 2, 0, 0) + Mom(sp, y, i, 0, 2, 0));
    CheckClose("heat wave (isobaric): rn(0) = -1", rn, -1, 1e-14, 1e-14);
    CheckClose("heat wave (isobaric): pi(0) = delta p/p = 0", pi, 0, 0, 1e-14);
    PetscCall(PetscMemzero(&p, sizeof(p)));
    p.dn[0] = x2, p.dn[1] = -x1; /* concentration */
    PetscCall(ImmixSpatialInitialVector(sp, &p, y));
    pi = 0;
    for (PetscInt i = 0; i < 2; i++) pi += 2 * mix.m[i] / (mix.d * mix.mbar) * (Mom(sp, y, i, 2, 0, 0) + Mom(sp, y, i, 0, 2, 0));
    PetscCall(PetscSNPrintf(name, sizeof(name), "concentration wave: delta x1 = x1 x2, rn = 0, pi = x1 x2 (T1 - T2) = %.10g (HCS module)", (double)(x1 * x2 * (T1 - T2))));
    CheckClose(name, pi, x1 * x2 * (T1 - T2), 1e-12, 1e-14);
    CheckClose("concentration wave: delta n/n = 0", Mom(sp, y, 0, 0, 0, 0) + Mom(sp, y, 1, 0, 0, 0), 0, 0, 1e-15);
    CheckClose("concentration wave: delta n1/n1 - delta n2/n2 = 1", Mom(sp, y, 0, 0, 0, 0) / x1 - Mom(sp, y, 1, 0, 0, 0) / x2, 1, 1e-14, 0);
    p.u[1] = 1;
    {
      PetscErrorCode err;
      PetscCall(PetscPushErrorHandler(PetscReturnErrorHandler, NULL));
      err = ImmixSpatialInitialVector(sp, &p, y);
      PetscCall(PetscPopErrorHandler());
      CheckTrue("a transverse flow in the longitudinal sector is refused (PETSC_ERR_ARG_WRONG)", err == PETSC_ERR_ARG_WRONG);
    }
    PetscCall(ImmixSpatialDestroy(&sp));
    PetscCall(Hierarchy(&mix, 6, IMMIX_SPATIAL_TRANSVERSE, &sp));
    PetscCall(PetscMemzero(&p, sizeof(p)));
    p.u[1] = 1;
    PetscCall(ImmixSpatialInitialVector(sp, &p, y));
    CheckClose("shear wave: momentum sum m_i delta m_i[c_2]/rho = 1", (mix.m[0] * Mom(sp, y, 0, 0, 1, 0) + mix.m[1] * Mom(sp, y, 1, 0, 1, 0)) / mix.rho, 1, 1e-14, 0);
    PetscCall(PetscSNPrintf(name, sizeof(name), "shear wave: delta m_1[c_1^2 c_2] = M_1[c_1^2] = mbar x1 T1/(2 m1) = %.10g (HCS module)", (double)(mix.mbar * x1 * T1 / (2 * mix.m[0]))));
    CheckClose(name, Mom(sp, y, 0, 2, 1, 0), mix.mbar * x1 * T1 / (2 * mix.m[0]), 1e-12, 0);
    PetscCall(ImmixSpatialDestroy(&sp));
  }

  /* (a) mechanically equivalent species: the tagged-particle (self-diffusion) sector */
  PetscCall(Mix(ctx, 3, 1, 0.5, 0.9, 0.9, 0.9, &mix));
  PetscCall(ImmixDSMCSpatialTheoryCompute(&mix, &th));
  {
    PetscReal dlnC[2];
    for (PetscInt m = 0; m < 2; m++) {
      const PetscReal   k = 0.1 / (1 << m);
      ImmixSpatial      sp;
      ImmixSpatialHydro h;
      ImmixSpatialPerturbation p;
      PetscReal         lam = IMMIX_INF, late, *y0, *Y, worst = 0, C, lnC0;
      PetscInt          n;
      PetscBool         ok;
      PetscCall(Hierarchy(&mix, 6, IMMIX_SPATIAL_LONGITUDINAL, &sp));
      PetscCall(ImmixSpatialHydroModes(sp, 1, &k, &h));
      for (PetscInt j = 0; j < h.n; j++)
        if (!strcmp(h.name[j], "diffusion")) lam = h.re[j];
      PetscCall(ImmixSpatialGetSize(sp, &n));
      PetscCall(PetscMalloc2(n, &y0, n * NT, &Y));
      PetscCall(PetscMemzero(&p, sizeof(p)));
      p.dn[0] = 0.5, p.dn[1] = -0.5;
      PetscCall(ImmixSpatialInitialVector(sp, &p, y0));
      PetscCall(ImmixSpatialEvolve(sp, k, IMMIX_SPATIAL_EXPM, y0, NT, t, Y));
      for (PetscInt i = 0; i < NT; i++) worst = PetscMax(worst, PetscAbsReal(Mom(sp, &Y[i * n], 0, 0, 0, 0) + Mom(sp, &Y[i * n], 1, 0, 0, 0)));
      PetscCall(PetscSNPrintf(name, sizeof(name), "equivalent species, k l = %g: the total density stays zero (max %.1e over tau 0-100)", (double)k, (double)worst));
      CheckTrue(name, worst < 1e-13);
      PetscCall(PetscFree2(y0, Y));
      PetscCall(ImmixSpatialDestroy(&sp));
      PetscCall(ImmixDSMCSpatialBoltzmannResponseRate(&mix, 6, IMMIX_DSMCS_CONCENTRATION, k, 0.25, 240, 400, &late, &ok));
      PetscCall(PetscSNPrintf(name, sizeof(name), "equivalent species, k l = %g: late-time rate (tau 60-100) %.12g = diffusion eigenvalue %.12g", (double)k, (double)late, (double)lam));
      CheckTrue(name, ok && PetscAbsReal(late / lam - 1) < 1e-7);
      PetscCall(ImmixDSMCSpatialBoltzmannResponse(&mix, 6, IMMIX_DSMCS_CONCENTRATION, k, NT, t, aB));
      C       = aB[NT - 1] * PetscExpReal(-lam * t[NT - 1]);
      lnC0    = -lam * th.tcorr;
      dlnC[m] = PetscLogReal(C) - lnC0;
      PetscCall(PetscSNPrintf(name, sizeof(name), "equivalent species, k l = %g: mode amplitude ln C = %.8g vs -lambda tau_c = %.8g (tau_c = %.6g, transport module): difference %.3e", (double)k, (double)PetscLogReal(C), (double)lnC0, (double)th.tcorr, (double)dlnC[m]));
      CheckTrue(name, PetscAbsReal(dlnC[m]) < 0.05 * PetscAbsReal(lnC0));
    }
    PetscCall(PetscSNPrintf(name, sizeof(name), "equivalent species: ln C + lambda tau_c is O(k^4): ratio %.3f for k halved (16 for k^4, 4 for k^2)", (double)(dlnC[0] / dlnC[1])));
    CheckTrue(name, dlnC[0] / dlnC[1] > 10 && dlnC[0] / dlnC[1] < 22);
  }

  /* (b) small k: Boltzmann -> NS (fig. 3 gas, x1 = 0.2, mu = 2, N = 6) */
  PetscCall(Mix(ctx, 2, 2, 0.2, 0.9, 0.6, 0.9, &mix));
  PetscCall(ImmixDSMCSpatialTheoryCompute(&mix, &th));
  for (PetscInt w = 0; w < 3; w++) {
    PetscReal md[2], dr[2];
    for (PetscInt m = 0; m < 2; m++) {
      const PetscReal k = (w == IMMIX_DSMCS_HEAT ? 0.00625 : 0.05) / (1 << m); /* heat: O(k^4) terms of opposite sign still matter at k l = 0.05 (ratios 6.2, 7.3, 5.4, 4.4, 4.1 from k l = 0.1 down) */
      PetscReal       rb, rn;
      PetscBool       ok1, ok2;
      md[m] = 0;
      PetscCall(ImmixDSMCSpatialBoltzmannResponse(&mix, 6, (ImmixDSMCSpatialWave)w, k, 81, t, aB));
      PetscCall(ImmixDSMCSpatialTheoryResponse(&mix, &th, (ImmixDSMCSpatialWave)w, k, 81, t, aN));
      for (PetscInt i = 0; i <= 80; i++) md[m] = PetscMax(md[m], PetscAbsReal(aB[i] - aN[i]));
      if (w != IMMIX_DSMCS_SHEAR) { /* the DSMC's kind of window, tau 2-20 */
        PetscCall(ImmixDSMCSpatialBoltzmannResponseRate(&mix, 6, (ImmixDSMCSpatialWave)w, k, 0.25, 8, 80, &rb, &ok1));
        PetscCall(ImmixDSMCSpatialTheoryResponseRate(&mix, &th, (ImmixDSMCSpatialWave)w, k, 0.25, 8, 80, &rn, &ok2));
        if (!ok1 || !ok2) rb = rn = IMMIX_INF;
      } else PetscCall(EfoldRates(&mix, &th, (ImmixDSMCSpatialWave)w, k, &rb, &rn));
      dr[m] = PetscAbsReal(rb / rn - 1);
      PetscCall(PetscPrintf(PETSC_COMM_SELF, "# (b) %s k l = %g: max |a_B - a_NS| over tau 0-20 = %.4e; rate over %s: Boltzmann %.10g NS %.10g (rel. %.3e)\n", ImmixDSMCSpatialWaves[w], (double)k, (double)md[m], w != IMMIX_DSMCS_SHEAR ? "tau 2-20" : "one NS e-fold", (double)rb, (double)rn, (double)dr[m]));
    }
    PetscCall(PetscSNPrintf(name, sizeof(name), "%s wave: |a_B - a_NS| (tau 0-20) falls by %.3f when k halves (O(k^2): 4)", ImmixDSMCSpatialWaves[w], (double)(md[0] / md[1])));
    CheckTrue(name, md[0] / md[1] > 3.5 && md[0] / md[1] < 4.5);
    if (w == IMMIX_DSMCS_CONCENTRATION) { /* a - 1 is O(k^2) too: in a window of fixed length the relative rate difference has a k -> 0 limit, the missing velocity memory of NS */
      PetscCall(PetscSNPrintf(name, sizeof(name), "concentration wave, window tau 2-20: relative rate difference %.4f (k l = 0.05), %.4f (0.025): k-independent (NS has no velocity memory: ln a_B ~ lambda (tau - tau_c (1 - exp(-tau/tau_c))))", (double)dr[0], (double)dr[1]));
      CheckTrue(name, dr[1] > 0.01 && PetscAbsReal(dr[0] / dr[1] - 1) < 0.1);
    } else {
      PetscCall(PetscSNPrintf(name, sizeof(name), "%s wave: relative rate difference over %s %.2e -> %.2e, falls by %.3f when k halves (O(k^2): 4)", ImmixDSMCSpatialWaves[w], w == IMMIX_DSMCS_SHEAR ? "one NS e-fold" : "tau 2-20", (double)dr[0], (double)dr[1], (double)(dr[0] / dr[1])));
      CheckTrue(name, dr[0] / dr[1] > 3.5 && dr[0] / dr[1] < 4.7);
    }
  }

  /* (g) the Hermite closure: spectrum of the streaming matrix = sigma_i x Gauss-Hermite nodes
     (fig. 3 gas x1 = 0.2, mu = 2, d = 2, longitudinal sector, N = 6: species temperatures differ) */
  {
    ImmixSpatial sp;
    PetscInt     n, N = 6, cnt = 0;
    PetscReal   *A0, *A1, *re, *im, *want, worst = 0, reworst = 0;
    PetscCall(Hierarchy(&mix, N, IMMIX_SPATIAL_LONGITUDINAL, &sp));
    PetscCall(ImmixSpatialGetSize(sp, &n));
    PetscCall(PetscMalloc5(n * n, &A0, n * n, &A1, n, &re, n, &im, n, &want));
    PetscCall(ImmixSpatialGetMatrix(sp, 0, A0));
    PetscCall(ImmixSpatialGetMatrix(sp, 1, A1));
    for (PetscInt t = 0; t < n * n; t++) A1[t] -= A0[t];
    PetscCall(ImmixSpatialEig(n, A1, re, im, NULL, NULL));
    for (PetscInt i = 0; i < 2; i++) {
      const PetscReal sig = PetscSqrtReal(mix.mbar * (i ? (1 - mix.x1 * th.hcs.p1_over_x1) / (1 - mix.x1) : th.hcs.p1_over_x1) / (2 * mix.m[i])); /* <c_1^2>_i = mbar T_i/(2 m_i) */
      for (PetscInt r = 0; r <= N; r += 2) {
        const PetscInt q = N + 1 - r;
        for (PetscInt z = 1; z <= q / 2; z++) want[cnt++] = sig * gsl_sf_hermite_prob_zero((int)q, (int)z), want[cnt++] = -sig * gsl_sf_hermite_prob_zero((int)q, (int)z);
        if (q % 2) want[cnt++] = 0;
      }
    }
    CheckTrue("Hermite closure: as many Gauss-Hermite nodes as moments", cnt == n);
    PetscCall(PetscSortReal(n, im));
    PetscCall(PetscSortReal(cnt, want));
    for (PetscInt a = 0; a < PetscMin(n, cnt); a++) worst = PetscMax(worst, PetscAbsReal(im[a] - want[a])), reworst = PetscMax(reworst, PetscAbsReal(re[a]));
    PetscCall(PetscSNPrintf(name, sizeof(name), "Hermite closure, N = 6, %" PetscInt_FMT " moments: eigenvalues of Sr = i sigma_i x zeros of He_(7 - e_2) (max dev. %.1e in Im, %.1e in Re)", n, (double)worst, (double)reworst));
    CheckTrue(name, worst < 1e-10 && reworst < 1e-10);
    PetscCall(ImmixSpatialSetClosure(sp, IMMIX_SPATIAL_CLOSURE_ZERO));
    PetscCall(ImmixSpatialSetState(sp, &mix));
    PetscCall(ImmixSpatialGetMatrix(sp, 0, A0));
    PetscCall(ImmixSpatialGetMatrix(sp, 1, A1));
    for (PetscInt t = 0; t < n * n; t++) A1[t] -= A0[t];
    PetscCall(ImmixSpatialEig(n, A1, re, im, NULL, NULL));
    reworst = 0;
    for (PetscInt a = 0; a < n; a++) reworst = PetscMax(reworst, PetscAbsReal(re[a]) + PetscAbsReal(im[a]));
    PetscCall(PetscPrintf(PETSC_COMM_SELF, "# (g) zero closure (default of immix spatial): Sr is nilpotent (raises the degree; max |eigenvalue| %.1e), so the truncated free streaming has no oscillation of its own\n", (double)reworst));
    PetscCall(PetscFree5(A0, A1, re, im, want));
    PetscCall(ImmixSpatialDestroy(&sp));
  }

  /* (d) matrix exponential against GSL's rk8pd (fig. 3 gas x1 = 0.2, N = 6, k l = 0.3) */
  for (PetscInt w = 0; w < 3; w++) {
    ImmixSpatial             sp;
    ImmixSpatialPerturbation p;
    PetscReal               *y0, *Ye, *Yo, tt[40], dev = 0, mx = 0;
    PetscInt                 n;
    for (PetscInt i = 0; i < 40; i++) tt[i] = i < 20 ? 0.5 * i : 10 + 0.25 * (i - 20) * (i - 19); /* equal, then growing steps */
    PetscCall(Hierarchy(&mix, 6, w == IMMIX_DSMCS_SHEAR ? IMMIX_SPATIAL_TRANSVERSE : IMMIX_SPATIAL_LONGITUDINAL, &sp));
    PetscCall(ImmixSpatialGetSize(sp, &n));
    PetscCall(PetscMalloc3(n, &y0, 40 * n, &Ye, 40 * n, &Yo));
    PetscCall(PetscMemzero(&p, sizeof(p)));
    if (w == IMMIX_DSMCS_SHEAR) p.u[1] = 1;
    else if (w == IMMIX_DSMCS_CONCENTRATION) p.dn[0] = 1 - mix.x1, p.dn[1] = -mix.x1;
    else p.dn[0] = p.dn[1] = -1, p.dT[0] = p.dT[1] = 1;
    PetscCall(ImmixSpatialInitialVector(sp, &p, y0));
    PetscCall(ImmixSpatialEvolve(sp, 0.3, IMMIX_SPATIAL_EXPM, y0, 40, tt, Ye));
    PetscCall(ImmixSpatialEvolve(sp, 0.3, IMMIX_SPATIAL_ODE, y0, 40, tt, Yo));
    for (PetscInt i = 0; i < 40; i++) {
      PetscReal ri = 0;
      for (PetscInt b = 0; b < n; b++) ri = PetscMax(ri, PetscAbsReal(Ye[i * n + b]));
      for (PetscInt b = 0; b < n; b++) dev = PetscMax(dev, PetscAbsReal(Ye[i * n + b] - Yo[i * n + b]) / ri);
      mx = PetscMax(mx, ri);
    }
    PetscCall(PetscSNPrintf(name, sizeof(name), "%s wave, k l = 0.3, N = 6 (%" PetscInt_FMT " moments): matrix exponential = rk8pd over tau 0-105 to %.1e of max|y(tau)| (max|y| = %.3g)", ImmixDSMCSpatialWaves[w], n, (double)dev, (double)mx));
    CheckTrue(name, dev < 1e-9);
    PetscCall(PetscFree3(y0, Ye, Yo));
    PetscCall(ImmixSpatialDestroy(&sp));
  }

  /* (c) degree convergence.  The elastic gas (d = 2): converged by N = 10 at k l = 0.3 */
  PetscCall(Mix(ctx, 2, 1, 0.5, 1, 1, 1, &mix));
  for (PetscInt w = 0; w < 3; w++) {
    PetscReal v[3];
    for (PetscInt q = 0; q < 3; q++) {
      PetscCall(ImmixDSMCSpatialBoltzmannResponse(&mix, 8 + 2 * q, (ImmixDSMCSpatialWave)w, 0.3, 81, t, aB));
      v[q] = aB[80];
    }
    PetscCall(PetscSNPrintf(name, sizeof(name), "elastic gas, %s wave, k l = 0.3: a(20) = %.7f, %.7f, %.7f at N = 8, 10, 12 (converged: |a_10 - a_12| < 1e-4, below |a_8 - a_10|)", ImmixDSMCSpatialWaves[w], (double)v[0], (double)v[1], (double)v[2]));
    CheckTrue(name, PetscAbsReal(v[1] - v[2]) < 1e-4 && PetscAbsReal(v[1] - v[2]) <= PetscAbsReal(v[0] - v[1]) + 1e-12);
  }
  /* the disordered control of the experiment: mu = 2, x1 = 1e-3, fig. 3 alphas, the k of the
     L = 16 l and 40 l boxes, windows as the DSMC's (from t0 to a decay by exp(-1.5) of the NS
     response, at most tau_run); printed, one point asserted */
  PetscCall(Mix(ctx, 2, 2, 1e-3, 0.9, 0.6, 0.9, &mix));
  PetscCall(ImmixDSMCSpatialTheoryCompute(&mix, &th));
  {
    const struct {
      ImmixDSMCSpatialWave w;
      PetscReal            L, t0, trun;
      PetscInt             nm;
    } ex[] = {
      {IMMIX_DSMCS_CONCENTRATION, 40, 0, 40, 3},
      {IMMIX_DSMCS_CONCENTRATION, 16, 0, 20, 3},
      {IMMIX_DSMCS_SHEAR,         40, 2, 40, 2},
      {IMMIX_DSMCS_SHEAR,         16, 2, 40, 2},
      {IMMIX_DSMCS_HEAT,          16, 2, 20, 1}
    };
    PetscReal g[NT], r0[5] = {0}, dt = 0.1;
    PetscCall(PetscPrintf(PETSC_COMM_SELF, "# (c) mu = 2, x1 = 1e-3: fitted rate of the Boltzmann response at N = 4..8 (Hermite closure); ! = response not positive in the window (no rate)\n#   wave  L  k l  window  NS  N=4 N=5 N=6 N=7 N=8\n"));
    for (PetscInt i = 0; i < NT; i++) g[i] = i * dt;
    for (PetscInt e = 0; e < 5; e++)
      for (PetscInt nn = 1; nn <= ex[e].nm; nn++) {
        const PetscReal k = 2 * PETSC_PI * nn / ex[e].L;
        PetscInt        i0 = (PetscInt)(ex[e].t0 / dt + 0.5), i1 = (PetscInt)(ex[e].trun / dt + 0.5), j;
        PetscReal       r;
        PetscBool       ok;
        PetscCall(ImmixDSMCSpatialTheoryResponse(&mix, &th, ex[e].w, k, i1 + 1, g, aN));
        for (j = i0; j <= i1; j++)
          if (aN[j] < aN[i0] * PetscExpReal(-1.5)) break;
        if (j > i1) j = i1;
        PetscCall(ImmixDSMCSpatialTheoryResponseRate(&mix, &th, ex[e].w, k, dt, i0, j, &r, &ok));
        PetscCall(PetscPrintf(PETSC_COMM_SELF, "#   %s %g %.4f [%g, %g] %.5f", ImmixDSMCSpatialWaves[ex[e].w], (double)ex[e].L, (double)k, (double)(i0 * dt), (double)(j * dt), (double)r));
        for (PetscInt N = 4; N <= 8; N++) {
          PetscCall(ImmixDSMCSpatialBoltzmannResponseRate(&mix, N, ex[e].w, k, dt, i0, j, &r, &ok));
          PetscCall(PetscPrintf(PETSC_COMM_SELF, ok ? " %.5f" : " !", (double)r));
          if (e == 0 && nn == 1 && N % 2 == 0) r0[N / 2 - 2] = r;
        }
        PetscCall(PetscPrintf(PETSC_COMM_SELF, "\n"));
      }
    PetscCall(PetscSNPrintf(name, sizeof(name), "mu = 2, x1 = 1e-3, concentration, k l = 0.157 (L = 40 l), tau 0-40: rates %.5f, %.5f, %.5f at N = 4, 6, 8 agree within 5%%", (double)r0[0], (double)r0[1], (double)r0[2]));
    CheckTrue(name, PetscAbsReal(r0[1] / r0[0] - 1) < 0.05 && PetscAbsReal(r0[2] / r0[1] - 1) < 0.05);
  }

  /* (e) the ordered phase (mu = 15): the hierarchy of degree 4 does not exist */
  PetscCall(Mix(ctx, 2, 15, 1e-3, 0.9, 0.6, 0.9, &mix));
  {
    PetscBool ex4, ex3, ok;
    PetscInt  steady;
    PetscReal r;
    PetscCall(ImmixSpatialExists(&mix, 4, &ex4, &steady));
    PetscCall(ImmixSpatialExists(&mix, 3, &ex3, NULL));
    PetscCall(PetscSNPrintf(name, sizeof(name), "ordered phase mu = 15: no hierarchy of degree 4 (HCS moments steady up to degree %" PetscInt_FMT "), degree 3 exists", steady));
    CheckTrue(name, !ex4 && ex3 && steady == 2);
    PetscCall(ImmixDSMCSpatialBoltzmannResponseRate(&mix, 4, IMMIX_DSMCS_CONCENTRATION, 0.39, 0.1, 0, 100, &r, &ok));
    CheckTrue("ordered phase mu = 15, degree 4: response rate ok FALSE, +inf (not an error)", !ok && PetscIsInfReal(r));
    PetscCall(ImmixDSMCSpatialBoltzmannResponse(&mix, 4, IMMIX_DSMCS_SHEAR, 0.39, 3, t, aB));
    CheckTrue("ordered phase mu = 15, degree 4: response +inf", PetscIsInfReal(aB[0]) && PetscIsInfReal(aB[2]));
  }

  PetscCall(ImmixContextDestroy(&ctx));
  PetscCall(SlepcFinalize());
  return CheckSummary("test_boltz_response");
}
