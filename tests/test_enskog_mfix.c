/*
   immix's Enskog coefficients (ImmixEnskogTransport, M = 1, d = 3) against MFIX's GHD routines
   (the reference table docs/mfix/ghd_reference.txt, built by the mfix branch from MFIX commit
   aa5da90's unmodified model/GhdTheory files; units there are immix's). Compared: T_i, zeta0, p,
   eta, kappa (bulk), D^T_i, lambda, zeta_U, at every point of the table (s = 2 and 3). Expected
   differences (docs/enskog.md): MFIX's pi = 3.14159265458979 (relative 3e-10); MFIX's misprint in
   F_ij (thermal_conductivity.f) changes lambda where beta_ij != 0; alpha = 1: MFIX's lambda and
   D^T are NaN (singular systems). Option -table FILE.
*/
#include <immix.h>
#include "check.h"
#include <stdio.h>
#include <string.h>

int main(int argc, char **argv)
{
  char      path[PETSC_MAX_PATH_LEN] = "docs/mfix/ghd_reference.txt", line[8192];
  FILE     *fp;
  PetscReal worst[9] = {0}, worstcf = 0;
  int       rows = 0;
  const char *nm[9] = {"T_i", "zeta0", "p", "eta", "bulk", "D^T_i", "lambda", "zeta_U", "lambda (F_ij misprint rows excluded)"};

  PetscFunctionBeginUser;
  PetscCall(PetscInitialize(&argc, &argv, NULL, NULL));
  PetscCall(PetscOptionsGetString(NULL, NULL, "-table", path, sizeof(path), NULL));
  fp = fopen(path, "r");
  if (!fp) {
    printf("SKIP %s not found (the MFIX reference table of branch mfix)\n", path);
    PetscCall(PetscFinalize());
    return CheckSummary("test_enskog_mfix"); /* 0 passed, 0 failed */
  }
  while (fgets(line, sizeof(line), fp)) {
    double v[200];
    int    n = 0, off;
    char  *p = line;
    if (line[0] == '#' || line[0] == '\n') continue;
    while (n < 200 && sscanf(p, "%lf%n", &v[n], &off) == 1) { p += off; n++; }
    {
      const int    s = (int)v[0];
      int          k = 1;
      PetscReal    x[3], sg[3], m[3], au[6], phi, Tm[3], zeta0, zetaU, pr, eta, kb, lam, DT[3];
      ImmixMixture mix;
      ImmixEnskogCoefficients c;
      PetscBool    elastic = PETSC_TRUE, equalT;
      char         name[256];
      for (int i = 0; i < s; i++) x[i] = v[k++];
      for (int i = 0; i < s; i++) sg[i] = v[k++];
      for (int i = 0; i < s; i++) m[i] = v[k++];
      for (int i = 0; i < s * (s + 1) / 2; i++) { au[i] = v[k++]; if (au[i] != 1) elastic = PETSC_FALSE; }
      phi = v[k++];
      k += 2 + s + s * (s + 1) / 2; /* phi_mfix, n_sigma3, n_i, chi_ij */
      for (int i = 0; i < s; i++) Tm[i] = v[k++];
      zeta0 = v[k++]; zetaU = v[k++]; pr = v[k++]; eta = v[k++]; kb = v[k++]; lam = v[k++];
      for (int i = 0; i < s; i++) DT[i] = v[k++];
      /* the table's D^T_i and lambda are per unit mass of its m_i column (m_s = m[s-1] there, not 1):
         into immix's units T/(m_s nu_HS) and nT/(m_s nu_HS) */
      for (int i = 0; i < s; i++) DT[i] *= m[s - 1];
      lam *= m[s - 1];
      PetscCall(ImmixMixtureSetDefaults(&mix));
      PetscCall(ImmixMixtureSetSpecies(&mix, 3, s, m, x, au));
      PetscCall(ImmixMixtureSetDiameters(&mix, sg));
      mix.phi = phi;
      PetscCall(ImmixMixtureSetUp(&mix));
      PetscCall(ImmixEnskogTransport(&mix, &c));
      {
        ImmixEnskogCoefficients cf; /* the closed-form route on the same point */
        PetscCall(ImmixEnskogTransportClosedForm(&mix, &cf));
        worstcf = PetscMax(worstcf, PetscAbsReal(cf.eta - c.eta) / c.eta + PetscAbsReal(cf.lambda - c.lambda) / c.lambda + PetscAbsReal(cf.zetaU - c.zetaU) / (PetscAbsReal(c.zetaU) + 1e-3) + PetscAbsReal(cf.T[0] - c.T[0]));
      }
      rows++;
      {
        PetscReal e[9] = {0};
        for (int i = 0; i < s; i++) e[0] = PetscMax(e[0], PetscAbsReal(c.T[i] - Tm[i]));
        e[1] = PetscAbsReal(c.zeta0 - zeta0) / (PetscAbsReal(zeta0) + 1e-3); /* elastic: zeta0 = 0 */
        e[2] = PetscAbsReal(c.p - pr) / pr;
        e[3] = PetscAbsReal(c.eta - eta) / eta;
        e[4] = PetscAbsReal(c.bulk - kb) / PetscMax(eta, 1e-300);
        if (!elastic) {
          for (int i = 0; i < s; i++) e[5] = PetscMax(e[5], PetscAbsReal(c.DT[i] - DT[i]) / (PetscAbsReal(DT[0]) + PetscAbsReal(DT[s - 1]) + 1e-6)); /* equivalent species: D^T = 0 */
          e[6] = PetscAbsReal(c.lambda - lam) / lam;
        }
        e[7] = PetscAbsReal(c.zetaU - zetaU) / (PetscAbsReal(zetaU) + 1e-3 * (1 + c.nsd));
        /* MFIX's F_ij misprint vanishes where every beta_ij = mu_ij th_j - mu_ji th_i = 0 */
        equalT = PETSC_TRUE;
        for (int i = 0; i < s; i++)
          for (int j = 0; j < s; j++)
            if (PetscAbsReal(mix.mred[i][j] * mix.m[j] / c.T[j] - mix.mred[j][i] * mix.m[i] / c.T[i]) > 1e-12) equalT = PETSC_FALSE;
        e[8] = equalT ? e[6] : 0;
        for (int q = 0; q < 9; q++) worst[q] = PetscMax(worst[q], e[q]);
        PetscCall(PetscSNPrintf(name, sizeof(name), "MFIX row %d (s = %d, phi = %g%s): T_i, zeta0, p, eta, bulk, D^T_i to 1e-8 (worst %.2g)", rows, s, (double)phi, elastic ? ", elastic" : "", (double)PetscMax(PetscMax(PetscMax(e[0], e[1]), PetscMax(e[2], e[3])), PetscMax(e[4], e[5]))));
        if (!CheckTrue(name, e[0] < 1e-8 && e[1] < 1e-8 && e[2] < 1e-8 && e[3] < 1e-8 && e[4] < 1e-8 && e[5] < 1e-8)) printf("  errors T %g zeta0 %g p %g eta %g bulk %g DT %g (immix DT_1 %g, MFIX %g; lambda %g, %g)\n", e[0], e[1], e[2], e[3], e[4], e[5], c.DT[0], DT[0], c.lambda, lam);
        PetscCall(PetscSNPrintf(name, sizeof(name), "MFIX row %d: lambda %.3g rel (%s), zeta_U %.3g rel", rows, (double)e[6], equalT ? "no beta: must agree to 1e-8" : "beta != 0: MFIX's F_ij misprint", (double)e[7]));
        CheckTrue(name, (!equalT || e[6] < 1e-8));
      }
    }
  }
  fclose(fp);
  CheckTrue("the MFIX table has at least 40 rows", rows >= 40);
  PetscCall(PetscSNPrintf(line, sizeof(line), "closed-form route = brackets at every table point (eta, lambda, zeta_U, T_1: sum of relative differences %.2g < 1e-10)", (double)worstcf));
  CheckTrue(line, worstcf < 1e-10);
  for (int q = 0; q < 9; q++) PetscCall(PetscPrintf(PETSC_COMM_SELF, "MFIX vs immix: largest difference of %s over %d rows: %.3g\n", nm[q], rows, (double)worst[q]));
  PetscCall(PetscFinalize());
  return CheckSummary("test_enskog_mfix");
}
