/*
   Binary transport as x1 -> 1 against the relabelled mixture (docs/multicomponent.md sect. 7):
   ImmixMixtureSwapSpecies gives the same mixture with x1' = 1 - x1 the SMALL fraction, where
   the pressure source R^B_1 = -x1 (T1 - m1/rho) of the mass system has no cancellation.  At
   x1 = 1 - 1e-3, 1 - 1e-6, 1 - 1e-9 (d = 2, 3; mu = 0.1 .. 10; two alpha sets):
   - D -> mu D, Dp -> -mu Dp, D' -> -mu D', eta1 <-> eta2, D''_i -> -mu D''_j, and the
     majority's L_2' -> mu L_1, kappa_2' -> mu kappa_1 (tests/test_transport.c CheckSwap) on
     the library path, to 1e-12.
     Before R^B was formed from the sum rule, Dp and D' lost log10(1/x2) digits
     (swap error 1.1e-12, 2.1e-9, 2.4e-6 at x2 = 1e-3, 1e-6, 1e-9); now <= 1.8e-14.
   - the minority's L_2, kappa_2 with the assembled heat system solved in long double
     (the test's own Gaussian elimination), to 1e-8: the double LU of the 6x6 heat system
     loses log10(1/x2) digits of these O(x2) components by itself (swap error up to 8e-7 at
     x2 = 1e-9 on the library path, with or without the R^B fix), so the library values of
     L_2, kappa_2 are not asserted here; with long double solves the R^B fix brings the
     error from 8.3e-7 (L_2) and 2.9e-7 (kappa_2) to 8.6e-10 and 2.4e-11 at x2 = 1e-9.
*/
#include <immix/transport.h>
#include "check.h"
#include "fixtures.h"

/* x = A^{-1} b in long double, partial pivoting (n <= 6): a reference solve for the test */
static void SolveLongDouble(int n, const PetscReal *A, const PetscReal *b, long double *x)
{
  long double M[6][7];

  for (int i = 0; i < n; i++) {
    for (int j = 0; j < n; j++) M[i][j] = A[i * n + j];
    M[i][n] = b[i];
  }
  for (int k = 0; k < n; k++) {
    int p = k;
    for (int i = k + 1; i < n; i++)
      if (fabsl(M[i][k]) > fabsl(M[p][k])) p = i;
    for (int j = 0; j <= n; j++) {
      long double t = M[k][j];
      M[k][j]       = M[p][j];
      M[p][j]       = t;
    }
    for (int i = k + 1; i < n; i++) {
      long double f = M[i][k] / M[k][k];
      for (int j = k; j <= n; j++) M[i][j] -= f * M[k][j];
    }
  }
  for (int i = n - 1; i >= 0; i--) {
    long double s = M[i][n];
    for (int j = i + 1; j < n; j++) s -= M[i][j] * x[j];
    x[i] = s / M[i][i];
  }
}

/* heat unknowns (D''_1, D''_2, L_1, L_2, kappa_1, kappa_2) from long double solves of the
   library's assembled mass and heat systems */
static PetscErrorCode HeatLongDouble(const ImmixMixture *m, long double Xh[6])
{
  ImmixTransportSystems s;
  long double           xm[3];
  PetscReal             Xm[3], Y[6];

  PetscFunctionBegin;
  PetscCall(ImmixTransportAssemble(m, IMMIX_CUMULANT_GAUSSIAN, &s));
  SolveLongDouble(3, &s.mass[0][0], s.massY, xm);
  for (int k = 0; k < 3; k++) Xm[k] = (PetscReal)xm[k];
  PetscCall(ImmixTransportHeatRHS(m, &s, Xm, Y));
  SolveLongDouble(6, &s.heat[0][0], Y, Xh);
  PetscFunctionReturn(0);
}

static PetscErrorCode CheckSwapNearOne(const ImmixMixture *m)
{
  ImmixMixture   sw;
  ImmixTransport a, b;
  long double    ha[6], hb[6];
  const double   mu = m->mu;
  char           nm[192], tag[112];

  PetscFunctionBegin;
  PetscCall(PetscSNPrintf(tag, sizeof(tag), "d=%d mu=%g x2=%.0e a=(%g,%g,%g)", (int)m->d, (double)mu, (double)m->x[1], (double)m->alpha[0][0], (double)m->alpha[1][1], (double)m->alpha[0][1]));
  PetscCall(ImmixMixtureSwapSpecies(m, &sw));
  PetscCall(ImmixTransportComputeDirect(m, IMMIX_CUMULANT_GAUSSIAN, &a));
  PetscCall(ImmixTransportComputeDirect(&sw, IMMIX_CUMULANT_GAUSSIAN, &b));
  {
    const char *names[] = {"D -> mu D", "Dp -> -mu Dp", "D' -> -mu D'", "eta1 <-> eta2", "eta2 <-> eta1", "D''_1 -> -mu D''_2", "D''_2 -> -mu D''_1", "L_2 -> mu L_1", "kappa_2 -> mu kappa_1"};
    PetscReal   got[]   = {b.D, b.Dp, b.Dprime, b.eta1, b.eta2, b.Dpp1, b.Dpp2, b.L2, b.kappa2};
    PetscReal   want[]  = {mu * a.D, -mu * a.Dp, -mu * a.Dprime, a.eta2, a.eta1, -mu * a.Dpp2, -mu * a.Dpp1, mu * a.L1, mu * a.kappa1};
    for (int c = 0; c < 9; c++) {
      PetscCall(PetscSNPrintf(nm, sizeof(nm), "swap near x1 = 1: %s %s", names[c], tag));
      CheckClose(nm, got[c], want[c], 1e-12, 0);
    }
  }
  PetscCall(HeatLongDouble(m, ha));
  PetscCall(HeatLongDouble(&sw, hb));
  PetscCall(PetscSNPrintf(nm, sizeof(nm), "swap near x1 = 1, long double solves: L_1 -> mu L_2 %s", tag));
  CheckClose(nm, (double)hb[2], (double)(mu * ha[3]), 1e-8, 0);
  PetscCall(PetscSNPrintf(nm, sizeof(nm), "swap near x1 = 1, long double solves: kappa_1 -> mu kappa_2 %s", tag));
  CheckClose(nm, (double)hb[4], (double)(mu * ha[5]), 1e-8, 0);
  PetscFunctionReturn(0);
}

int main(int argc, char **argv)
{
  const PetscInt  ds[]    = {2, 3};
  const PetscReal mus[]   = {0.1, 0.5, 2.0, 10.0};
  const PetscReal al[][3] = {{0.7, 0.8, 0.6}, {0.5, 0.9, 0.3}};
  const PetscReal x2[]    = {1e-3, 1e-6, 1e-9};

  PetscCall(PetscInitialize(&argc, &argv, NULL, NULL));
  for (int id = 0; id < 2; id++)
    for (int im = 0; im < 4; im++)
      for (int ia = 0; ia < 2; ia++)
        for (int ie = 0; ie < 3; ie++) {
          ImmixMixture m = Mix(ds[id], mus[im], 1 - x2[ie], al[ia][0], al[ia][1], al[ia][2]);
          PetscCall(CheckSwapNearOne(&m));
        }
  PetscCall(PetscFinalize());
  return CheckSummary("test_transport_swap");
}
