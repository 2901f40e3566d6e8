static const char help[] = "Replica ensemble of the DSMC with unscaled energies: annealed vs typical E1/E and cooling rate, impurity-energy tail.\n"
                           "Options: the mixture (-d -mu -x1 -alpha...), -N particles, -R replicas, -tau length, -dt output interval,\n"
                           "-seed, -o table file (default: none), -hill_fraction (0.01). Replicas are spread over MPI ranks (same table for any rank count).\n\n";

/*
   Example 5 (docs/dsmc.md, "Two estimators"): R short replicas from the same start
   (Maxwellian, equal temperatures), each keeping its UNSCALED energy E_r(tau) (the product
   of its rescaling factors, ImmixDSMCGetEnergies).  At every output time tau_k:
     annealed  E1/E = sum_r E1_r / sum_r E_r      (ensemble-mean energies),
     typical   E1/E = mean_r (E1/E)_r             (what a time average in one run sees),
   against the exact ensemble-mean trajectory p(tau) = exp(Q tau) p(0) of the mean energies
   (ImmixHCSSecondDegreeMatrix, p(0) = (x1, x2)): with velocity-independent pair selection
   the mean energies obey it for any N1.  neff = (sum E_r)^2 / sum E_r^2 says how many
   replicas carry the annealed average.  At the end: the pooled impurity energies
   e = (m1 u^2/2)/((d/2) T), their Hill tail index against the predicted kappa, the root of
     g(s) = sum_j x_j (<(1 - b_j t^2)^s> - 1) - s lambda,  b_j = a_j (2 - a_j),
     a_j = mu_j1 (1 + alpha_1j),  t = sigma.n  (t^2 ~ Beta(1/2, (d-1)/2)),
   the growth rate of <e^s> for a fast impurity (partners at rest, frame inflation -lambda):
   P(e > E) ~ E^(-kappa).
     cc ex5_dsmc_ensemble.c $(pkg-config --cflags --libs immix) -o ex5
     ./ex5 -d 2 -alpha11 0.9 -alpha12 0.9 -alpha22 0.6 -mu 0.02 -x1 2e-3 -N 5000 -R 1000 -tau 600
*/
#include <immix.h>
#include <gsl/gsl_sf_hyperg.h>
#include <gsl/gsl_roots.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_sort.h>
#include <math.h>
#include <stdio.h>

typedef struct {
  const ImmixMixture *mix;
  double              lambda;
} TailCtx;

/* <(1 - b t^2)^s> over uniform directions = 2F1(-s, 1/2; d/2; b) */
static double DirMean(double s, double b, int d)
{
  return gsl_sf_hyperg_2F1(-s, 0.5, 0.5 * d, b);
}

static double TailGrowth(double s, void *p)
{
  const TailCtx *c = (const TailCtx *)p;
  double         g = -s * c->lambda;
  for (int j = 0; j < 2; j++) {
    const double a = c->mix->mred[j][0] * (1 + c->mix->alpha[0][j]), b = a * (2 - a);
    g += c->mix->x[j] * (DirMean(s, b, (int)c->mix->d) - 1);
  }
  return g;
}

/* the positive root of g (g(0) = 0, g convex): bracket on a grid, then Brent */
static double PredictedKappa(const ImmixMixture *mix, double lambda)
{
  TailCtx     c = {mix, lambda};
  gsl_function F = {TailGrowth, &c};
  double      lo = 0.05, hi = -1, r = NAN;
  for (double s = 0.1; s <= 20; s += 0.05)
    if (TailGrowth(s, &c) > 0 && TailGrowth(s - 0.05, &c) <= 0) {
      lo = s - 0.05, hi = s;
      break;
    }
  if (hi > 0) {
    gsl_root_fsolver *sv = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
    gsl_root_fsolver_set(sv, &F, lo, hi);
    for (int it = 0; it < 100; it++) {
      gsl_root_fsolver_iterate(sv);
      r = gsl_root_fsolver_root(sv);
      if (gsl_root_test_interval(gsl_root_fsolver_x_lower(sv), gsl_root_fsolver_x_upper(sv), 0, 1e-10) == GSL_SUCCESS) break;
    }
    gsl_root_fsolver_free(sv);
  }
  return r;
}

/* exact mean energies p(tau) = exp(Q tau) p0 of the 2x2 system (real eigenvalues) */
static void MeanEnergies(const PetscReal Q[2][2], const double p0[2], double tau, double p[2])
{
  const double tr = Q[0][0] + Q[1][1], det = Q[0][0] * Q[1][1] - Q[0][1] * Q[1][0], disc = sqrt(tr * tr / 4 - det);
  const double l1 = tr / 2 + disc, l2 = tr / 2 - disc;
  /* exp(Q t) = [(Q - l2) e^{l1 t} - (Q - l1) e^{l2 t}]/(l1 - l2) */
  const double e1 = exp(l1 * tau), e2 = exp(l2 * tau);
  for (int i = 0; i < 2; i++) {
    p[i] = 0;
    for (int j = 0; j < 2; j++) p[i] += (((Q[i][j] - (i == j ? l2 : 0)) * e1 - (Q[i][j] - (i == j ? l1 : 0)) * e2) / (l1 - l2)) * p0[j];
  }
}

/* ln sum_r exp(a_r) over r not in group skip (groups of size gs; -1: none) */
static double LogSum(const double *a, PetscInt R, PetscInt gs, PetscInt skip)
{
  double m = -INFINITY, s = 0;
  for (PetscInt r = 0; r < R; r++)
    if (r / gs != skip) m = PetscMax(m, a[r]);
  for (PetscInt r = 0; r < R; r++)
    if (r / gs != skip) s += exp(a[r] - m);
  return m + log(s);
}

int main(int argc, char **argv)
{
  ImmixContext    ctx;
  ImmixMixture    mix;
  ImmixHCS        hcs, ht;
  ImmixDSMCParams par;
  PetscInt        N = 5000, R = 1000, K, N1, G = 20;
  PetscReal       tau = 600, dt = 5, hill = 0.01;
  double         *lnE, *lnE1, *e, *a, *b, Q0[2], ev[2];
  PetscReal       Q[2][2];
  char            out[PETSC_MAX_PATH_LEN] = "";
  FILE           *fp = NULL;
  PetscMPIInt     rank, size;

  PetscFunctionBeginUser;
  PetscCall(ImmixInitialize(&argc, &argv, NULL, help));
  PetscCall(ImmixContextCreate(PETSC_COMM_WORLD, &ctx));
  PetscCall(ImmixMixtureSetDefaults(&mix));
  PetscCall(ImmixMixtureSetContext(&mix, ctx));
  PetscCall(ImmixMixtureSetFromOptions(&mix));
  PetscCall(ImmixDSMCParamsSetDefaults(&par));
  PetscCall(PetscOptionsGetInt(NULL, NULL, "-N", &N, NULL));
  PetscCall(PetscOptionsGetInt(NULL, NULL, "-R", &R, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-tau", &tau, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-dt", &dt, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-hill_fraction", &hill, NULL));
  PetscCall(PetscOptionsGetString(NULL, NULL, "-o", out, sizeof(out), NULL));
  {
    PetscInt seed = (PetscInt)par.seed;
    PetscCall(PetscOptionsGetInt(NULL, NULL, "-seed", &seed, NULL));
    par.seed = (unsigned long)seed;
  }
  PetscCheck(R >= 2 * G, PETSC_COMM_WORLD, PETSC_ERR_USER_INPUT, "-R %" PetscInt_FMT ": need at least %" PetscInt_FMT " replicas (jackknife over %" PetscInt_FMT " groups)", R, 2 * G, G);
  par.N          = N;
  par.tau_equil  = tau + 1; /* the pure collision loop with its rescalings; we read the energies */
  par.tau_sample = 1;
  par.ntrack     = 0;
  par.lag_max    = 1.0;
  mix.x1         = (PetscReal)ImmixDSMCImpurities(&mix, N) / N;
  PetscCall(ImmixMixtureSetUp(&mix));
  PetscCall(ImmixHCSCompute(&mix, &hcs));
  PetscCall(ImmixHCSTracer(&mix, &ht));
  PetscCall(ImmixHCSSecondDegreeMatrix(&mix, Q));
  N1 = ImmixDSMCImpurities(&mix, N);
  K  = (PetscInt)floor(tau / dt + 1e-9);
  PetscCall(PetscCalloc5((size_t)R * (K + 1), &lnE, (size_t)R * (K + 1), &lnE1, (size_t)R * N1, &e, R, &a, R, &b));
  PetscCallMPI(MPI_Comm_rank(PETSC_COMM_WORLD, &rank));
  PetscCallMPI(MPI_Comm_size(PETSC_COMM_WORLD, &size));
  /* replica r (seeded by r alone) runs on rank r mod size; its rows are zero elsewhere, so a
     sum over the ranks assembles them: the same table for any number of ranks */
  for (PetscInt r = rank; r < R; r += size) {
    ImmixDSMC sim;
    PetscBool done;
    PetscCall(ImmixDSMCCreate(&mix, &par, r, &sim));
    for (PetscInt k = 0; k <= K; k++) {
      double t, l, f;
      if (k) PetscCall(ImmixDSMCRun(sim, (uint64_t)llround(dt * N / 2), &done));
      PetscCall(ImmixDSMCGetEnergies(sim, &t, &l, &f));
      lnE[(size_t)r * (K + 1) + k]  = l;
      lnE1[(size_t)r * (K + 1) + k] = l + log(f);
    }
    PetscCall(ImmixDSMCGetImpurityEnergies(sim, e + (size_t)r * N1));
    PetscCall(ImmixDSMCDestroy(&sim));
  }
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, lnE, (int)(R * (K + 1)), MPI_DOUBLE, MPI_SUM, PETSC_COMM_WORLD));
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, lnE1, (int)(R * (K + 1)), MPI_DOUBLE, MPI_SUM, PETSC_COMM_WORLD));
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, e, (int)(R * N1), MPI_DOUBLE, MPI_SUM, PETSC_COMM_WORLD));
  if (out[0] && rank == 0) {
    fp = fopen(out, "w");
    PetscCheck(fp, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "-o %s: cannot open", out);
    fprintf(fp, "# ex5_dsmc_ensemble: N %d N1 %d R %d seed %lu, mu %g x1 %g d %d alpha11 %g alpha12 %g alpha22 %g; errors: jackknife over %d groups of replicas\n", (int)N, (int)N1, (int)R, par.seed, (double)mix.mu, (double)mix.x1, (int)mix.d, (double)mix.alpha[0][0], (double)mix.alpha[0][1], (double)mix.alpha[1][1], (int)G);
    fprintf(fp, "tau\tE1_E_annealed\tE1_E_annealed_err\tE1_E_typical\tE1_E_typical_err\tE1_E_exact_mean\tlambda_annealed\tlambda_annealed_err\tlambda_typical\tlambda_typical_err\tneff_replicas\n");
  }
  Q0[0] = mix.x1, Q0[1] = 1 - mix.x1;
  for (PetscInt k = 0; k <= K; k++) {
    double A, Ae = 0, Am = 0, T = 0, Te = 0, Lan = NAN, Lane = 0, Lm = 0, Lt = 0, Lte = 0, s1 = 0, s2 = 0, mx = -INFINITY, th[64], tl[64];
    const PetscInt gs = R / G;
    for (PetscInt r = 0; r < R; r++) a[r] = lnE1[(size_t)r * (K + 1) + k], b[r] = lnE[(size_t)r * (K + 1) + k], mx = PetscMax(mx, b[r]);
    for (PetscInt r = 0; r < R; r++) {
      const double w = exp(b[r] - mx);
      s1 += w, s2 += w * w;
      T += exp(a[r] - b[r]) / R;
      if (k) Lt += (b[r] - lnE[(size_t)r * (K + 1) + k - 1]) / dt / R;
    }
    A = exp(LogSum(a, R, R + 1, -1) - LogSum(b, R, R + 1, -1));
    if (k) {
      double *bp = a; /* reuse: previous energies */
      double  cur = LogSum(b, R, R + 1, -1), prev;
      for (PetscInt r = 0; r < R; r++) bp[r] = lnE[(size_t)r * (K + 1) + k - 1];
      prev = LogSum(bp, R, R + 1, -1);
      Lan  = (cur - prev) / dt;
      for (PetscInt gi = 0; gi < G; gi++) tl[gi] = (LogSum(b, R, gs, gi) - LogSum(bp, R, gs, gi)) / dt, Lm += tl[gi] / G;
      for (PetscInt gi = 0; gi < G; gi++) Lane += (tl[gi] - Lm) * (tl[gi] - Lm);
      Lane = sqrt((G - 1.0) / G * Lane);
      for (PetscInt r = 0; r < R; r++) a[r] = lnE1[(size_t)r * (K + 1) + k];
    }
    for (PetscInt gi = 0; gi < G; gi++) th[gi] = exp(LogSum(a, R, gs, gi) - LogSum(b, R, gs, gi)), Am += th[gi] / G;
    for (PetscInt gi = 0; gi < G; gi++) Ae += (th[gi] - Am) * (th[gi] - Am);
    Ae = sqrt((G - 1.0) / G * Ae);
    for (PetscInt r = 0; r < R; r++) Te += PetscSqr(exp(a[r] - b[r]) - T);
    Te = sqrt(Te / (R - 1) / R);
    if (k) {
      for (PetscInt r = 0; r < R; r++) Lte += PetscSqr((b[r] - lnE[(size_t)r * (K + 1) + k - 1]) / dt - Lt);
      Lte = sqrt(Lte / (R - 1) / R);
    }
    MeanEnergies(Q, Q0, k * dt, ev);
    if (fp) fprintf(fp, "%g\t%.6g\t%.3g\t%.6g\t%.3g\t%.6g\t%.6g\t%.3g\t%.6g\t%.3g\t%.4g\n", k * dt, A, Ae, T, Te, ev[0] / (ev[0] + ev[1]), Lan, Lane, k ? Lt : NAN, Lte, s1 * s1 / s2);
    if (k == K) {
      PetscCall(PetscPrintf(PETSC_COMM_WORLD, "tau %g N %d N1 %d R %d\n", (double)(k * dt), (int)N, (int)N1, (int)R));
      PetscCall(PetscPrintf(PETSC_COMM_WORLD, "E1_E_annealed %.6g +- %.2g\nE1_E_typical %.6g +- %.2g\nE1_E_exact_mean %.6g\nE1_E_theory_steady %.6g\n", A, Ae, T, Te, ev[0] / (ev[0] + ev[1]), (double)hcs.E1_E));
      PetscCall(PetscPrintf(PETSC_COMM_WORLD, "lambda_annealed_last_interval %.6g +- %.2g\nlambda_typical_last_interval %.6g +- %.2g\nlambda_theory %.6g\nneff_replicas %.4g\n", Lan, Lane, Lt, Lte, (double)hcs.lambda, s1 * s1 / s2));
    }
  }
  {
    /* whole-run annealed cooling rate from the second half: ln(sum E(K)/sum E(K/2))/(tau/2) */
    const PetscInt k0 = K / 2, gs = R / G;
    double         m = 0, se = 0, t[64], full;
    for (PetscInt r = 0; r < R; r++) a[r] = lnE[(size_t)r * (K + 1) + K], b[r] = lnE[(size_t)r * (K + 1) + k0];
    full = (LogSum(a, R, R + 1, -1) - LogSum(b, R, R + 1, -1)) / ((K - k0) * dt);
    for (PetscInt gi = 0; gi < G; gi++) t[gi] = (LogSum(a, R, gs, gi) - LogSum(b, R, gs, gi)) / ((K - k0) * dt), m += t[gi] / G;
    for (PetscInt gi = 0; gi < G; gi++) se += (t[gi] - m) * (t[gi] - m);
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "lambda_annealed_second_half %.6g +- %.2g\n", full, sqrt((G - 1.0) / G * se)));
    m = se = 0;
    for (PetscInt r = 0; r < R; r++) t[0] = (a[r] - b[r]) / ((K - k0) * dt), m += t[0] / R, se += t[0] * t[0];
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "lambda_typical_second_half %.6g +- %.2g\n", m, sqrt((se / R - m * m) / (R - 1))));
  }
  {
    /* impurity-energy tail: Hill estimator over the top fraction, predicted kappa */
    const size_t n = (size_t)R * N1, kk = (size_t)PetscMax(10, (PetscInt)(hill * n));
    double       hs = 0;
    gsl_sort(e, 1, n);
    for (size_t i = n - kk; i < n; i++) hs += log(e[i] / e[n - kk - 1]);
    PetscCall(PetscPrintf(PETSC_COMM_WORLD, "impurity_energies %zu (pooled over replicas at tau %g)\nhill_kappa %.4g +- %.2g (top %zu)\nkappa_predicted %.4g (g(kappa) = 0 with lambda = %.6g)\n", n, (double)tau, kk / hs, (kk / hs) / sqrt((double)kk), kk, PredictedKappa(&mix, hcs.lambda), (double)hcs.lambda));
    if (fp) {
      fprintf(fp, "\n\n# complementary distribution of the pooled impurity energies e = (m1 u^2/2)/((d/2) T) at tau %g; predicted tail P ~ e^-kappa, kappa = %.4g\ne\tP_greater\n", (double)tau, PredictedKappa(&mix, hcs.lambda));
      for (double q = 0; q < 1; q += 0.02) fprintf(fp, "%.6g\t%.6g\n", e[(size_t)(q * n)], 1 - q);
      for (size_t i = (size_t)(0.98 * n); i < n; i++) fprintf(fp, "%.6g\t%.6g\n", e[i], (double)(n - i) / n);
      fclose(fp);
    }
  }
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "Q_eigen_gap %.6g (relaxation of the mean energies), lambda1^(0)-lambda2^(0) %.6g, xi %.6g\n", (double)sqrt(PetscSqr(Q[0][0] - Q[1][1]) + 4 * Q[0][1] * Q[1][0]), (double)(ht.lambda0[0] - ht.lambda0[1]), (double)hcs.xi));
  PetscCall(PetscFree5(lnE, lnE1, e, a, b));
  PetscCall(ImmixContextDestroy(&ctx));
  PetscCall(ImmixFinalize());
  return 0;
}
