/*
   Throughput of the Enskog closure (ImmixEnskogClosureEvaluate: GHD, M = 1, d = 3, SI units)
   on one core: the second pass over a field of cells (the first touches the memory) with volume fractions 0.01..0.5 and granular temperatures
   varying from cell to cell, one species and a binary (diameters 2 and 3 mm, material densities
   2500 and 1200 kg/m^3, restitution 0.8, 0.7, 0.9).  Goals (issue 18): >= 1e6 evaluations/s one
   species, >= 2e5 binary.  Option: -n N (cells, default 200000).

   MFIX side by side (issue 18 item 5): when the environment variable MFIX names the timing
   driver (our docs/mfix/ghd_bench.f90 linked with MFIX's unmodified GHD routines; built by the
   user outside this repository, which keeps no code of MFIX and no recipe that builds it), it
   runs on the same cells (written to a temporary file from the arrays immix evaluates).  Timed on MFIX's side, per cell:
     same: the routines for the coefficients immix's closure gives (p, eta, bulk viscosity, lambda,
           D^T_i, zeta0, zeta_U, T_i): chi_ij_GHD, cooling_rate (HCS Newton), cooling_rate_tc,
           pressure, bulk_viscosity, shear_viscosity, thermal_diffusivity, thermal_conductivity,
           with GHD_MODEL's set-up lines (the like-with-like comparison; the goal's verdict);
     full: GHD_MODEL itself (also D^F, D_ij, L_ij, D^q; one species as two identical halves,
           MFIX's GHD needs s >= 2), i.e. what an MFIX run pays per cell.
   On immix's side: ImmixEnskogClosureEvaluate (everything in ImmixEnskogSI: p, eta, bulk, lambda,
   D^T_i, T_i, zeta0, zeta_U), the same second-pass timing.  -bench_mfix_rounds R (default 4)
   interleaved rounds immix, MFIX same, MFIX full; medians and ranges of the evaluations per CPU
   second and of the ratios.  In the first round the outputs of 3 cells (the smallest phi, the
   one nearest 0.25, the largest) of both sides are compared (p, eta, bulk, zeta0, T_i, D^T_i to 1e-8: docs/mfix/README.md; lambda only for one
   species, since MFIX's F_ij misprint changes the binary's: docs/enskog.md), and the sums of eta
   over all cells (1e-8; MFIX's pi differs from pi by 3e-10 relative); a failed comparison
   makes the program fail.  Without MFIX one line says how to set it.
*/
#include <immix/enskog.h>
#include <gsl/gsl_sort.h>
#include <gsl/gsl_statistics_double.h>
#include "bench_common.h"

#define NCHECK 3

typedef struct {
  PetscInt           s, n;
  ImmixEnskogClosure cl;
  PetscReal         *phi, *T;
  ImmixEnskogSI     *o;
} Cells;

/* the field of cells of one case (s = 1 or 2) */
static PetscErrorCode CellsCreate(PetscInt s, PetscInt n, Cells *c)
{
  const PetscReal sg[2] = {2e-3, 3e-3}, rh[2] = {2500, 1200}, au1[1] = {0.8}, au2[3] = {0.8, 0.7, 0.9};

  PetscFunctionBegin;
  c->s = s;
  c->n = n;
  PetscCall(PetscMalloc3(n * s, &c->phi, n, &c->T, n, &c->o));
  for (PetscInt k = 0; k < n; k++) {
    PetscReal f = 0.01 + 0.49 * (PetscReal)((k * 7919) % n) / n;
    for (PetscInt i = 0; i < s; i++) c->phi[k * s + i] = f * (i == 0 ? 0.4 : 0.6) * (s == 1 ? 2.5 : 1);
    c->T[k] = 1e-7 * (1 + 0.5 * PetscSinReal(0.001 * k));
  }
  PetscCall(ImmixEnskogClosureSetUp(&c->cl, s, s == 1 ? sg + 1 : sg, s == 1 ? rh + 1 : rh, s == 1 ? au1 : au2));
  PetscCall(ImmixEnskogClosureEvaluate(&c->cl, n, c->phi, c->T, c->o)); /* first pass: touches the output pages (as the first time step of a CFD run) */
  PetscFunctionReturn(0);
}

static PetscErrorCode CellsDestroy(Cells *c)
{
  PetscFunctionBegin;
  PetscCall(PetscFree3(c->phi, c->T, c->o));
  PetscFunctionReturn(0);
}

/* one timed pass of immix's closure over the cells: CPU and wall seconds, checksum sum eta */
static PetscErrorCode ImmixPass(Cells *c, double *cpu, double *wall, double *sum)
{
  PetscLogDouble t0, t1;
  double         c0, c1;

  PetscFunctionBegin;
  PetscCall(PetscTime(&t0));
  c0 = CPUNow();
  PetscCall(ImmixEnskogClosureEvaluate(&c->cl, c->n, c->phi, c->T, c->o));
  c1 = CPUNow();
  PetscCall(PetscTime(&t1));
  *cpu  = c1 - c0;
  *wall = t1 - t0;
  *sum  = 0;
  for (PetscInt k = 0; k < c->n; k++) *sum += c->o[k].eta;
  PetscFunctionReturn(0);
}

static PetscErrorCode Run(Cells *c, const char *what, PetscReal goal)
{
  double cpu, wall, sum;

  PetscFunctionBegin;
  PetscCall(ImmixPass(c, &cpu, &wall, &sum));
  PetscCall(PetscPrintf(PETSC_COMM_SELF, "enskog closure %s: %" PetscInt_FMT " cells, wall %.3f s, CPU %.3f s: %.3g evaluations per CPU second (goal %.0e; %.3g per wall second on this shared machine)  [checksum eta %.6g]\n", what, c->n, wall, cpu, c->n / cpu, (double)goal, c->n / wall, sum));
  PetscFunctionReturn(0);
}

/* the cells in the format of ghd_bench.f90: "s n", sigma_i [m] rho_i [kg/m^3] alpha_ij (upper), "phi_1..phi_s T" per cell */
static PetscErrorCode WriteCells(const Cells *c, const char *path)
{
  const PetscReal sg[2] = {2e-3, 3e-3}, rh[2] = {2500, 1200};
  FILE           *f = fopen(path, "w");

  PetscFunctionBegin;
  PetscCheck(f, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "cannot write the cells file %s", path);
  fprintf(f, "%d %d\n", (int)c->s, (int)c->n);
  for (PetscInt i = 0; i < c->s; i++) fprintf(f, "%.17g ", (double)(c->s == 1 ? sg[1] : sg[i]));
  for (PetscInt i = 0; i < c->s; i++) fprintf(f, "%.17g ", (double)(c->s == 1 ? rh[1] : rh[i]));
  for (PetscInt i = 0; i < c->s; i++)
    for (PetscInt j = i; j < c->s; j++) fprintf(f, "%.17g ", (double)c->cl.alpha[i][j]);
  fprintf(f, "\n");
  for (PetscInt k = 0; k < c->n; k++) {
    for (PetscInt i = 0; i < c->s; i++) fprintf(f, "%.17g ", (double)c->phi[k * c->s + i]);
    fprintf(f, "%.17g\n", (double)c->T[k]);
  }
  PetscCheck(!fclose(f), PETSC_COMM_SELF, PETSC_ERR_FILE_WRITE, "cannot write the cells file %s", path);
  PetscFunctionReturn(0);
}

static double RelDiff(double a, double b) { return PetscAbsReal(a - b) / PetscMax(PetscAbsReal(b), 1e-300); }

static double PhiTotal(const Cells *c, PetscInt k)
{
  double f = 0;
  for (PetscInt i = 0; i < c->s; i++) f += c->phi[k * c->s + i];
  return f;
}

/* immix's outputs of the cells idx[0..NCHECK-1] against MFIX's (v: p eta kappa lambda zeta0 zetaU T_i DT_i),
   and the sums of eta over all cells (sum, msum); ok = PETSC_FALSE if p, eta, bulk, zeta0, T_i,
   D^T_i (binary), lambda (one species) or the sum of eta differ by more than 1e-8 */
static PetscErrorCode Compare(const Cells *c, const int *idx, const double *v, double sum, double msum, PetscBool *ok)
{
  const PetscInt s = c->s, nv = 6 + 2 * s;
  double         e[8] = {0}; /* p eta bulk zeta0 T_i DT_i lambda zetaU */

  PetscFunctionBegin;
  for (PetscInt k = 0; k < NCHECK; k++) {
    const ImmixEnskogSI *o = &c->o[idx[k]];
    const double        *w = v + k * nv;
    e[0] = PetscMax(e[0], RelDiff(o->p, w[0]));
    e[1] = PetscMax(e[1], RelDiff(o->eta, w[1]));
    e[2] = PetscMax(e[2], RelDiff(o->bulk, w[2]));
    e[3] = PetscMax(e[3], RelDiff(o->zeta0, w[4]));
    for (PetscInt i = 0; i < s; i++) e[4] = PetscMax(e[4], RelDiff(o->T[i], w[6 + i]));
    if (s > 1) /* one species: D^T = 0 (mass conservation), both sides give rounding noise */
      for (PetscInt i = 0; i < s; i++) e[5] = PetscMax(e[5], PetscAbsReal(o->DT[i] - w[6 + s + i]) / (PetscAbsReal(w[6 + s]) + PetscAbsReal(w[5 + 2 * s])));
    e[6] = PetscMax(e[6], RelDiff(o->lambda, w[3]));
    e[7] = PetscMax(e[7], RelDiff(o->zetaU, w[5]));
  }
  *ok = (PetscBool)(e[0] < 1e-8 && e[1] < 1e-8 && e[2] < 1e-8 && e[3] < 1e-8 && e[4] < 1e-8 && e[5] < 1e-8 && (s > 1 || e[6] < 1e-8) && RelDiff(sum, msum) < 1e-8);
  PetscCall(PetscPrintf(PETSC_COMM_SELF, "mfix_check s %" PetscInt_FMT ", cells %d %d %d (phi %.3g %.3g %.3g), immix vs MFIX (same routines), largest relative difference: p %.2g eta %.2g bulk %.2g zeta0 %.2g T_i %.2g D^T_i %s%.2g lambda %.2g%s zeta_U %.2g: %s\n", s, idx[0], idx[1], idx[2], PhiTotal(c, idx[0]), PhiTotal(c, idx[1]), PhiTotal(c, idx[2]), e[0], e[1], e[2], e[3], e[4], s > 1 ? "" : "(0 both, not compared) ", e[5], e[6], s > 1 ? " (MFIX's F_ij misprint, not compared)" : "", e[7], *ok ? "agree to 1e-8" : "DISAGREE (more than 1e-8)"));
  PetscCall(PetscPrintf(PETSC_COMM_SELF, "mfix_check s %" PetscInt_FMT " cell %d (phi %.3g): immix p %.10g Pa eta %.10g Pa s; MFIX p %.10g Pa eta %.10g Pa s; sum of eta over all %" PetscInt_FMT " cells immix %.12g MFIX %.12g (relative difference %.2g, must be < 1e-8)\n", s, idx[NCHECK - 1], PhiTotal(c, idx[NCHECK - 1]), (double)c->o[idx[NCHECK - 1]].p, (double)c->o[idx[NCHECK - 1]].eta, v[(NCHECK - 1) * nv], v[(NCHECK - 1) * nv + 1], c->n, sum, msum, RelDiff(sum, msum)));
  PetscFunctionReturn(0);
}

static void MedianRange(double *x, size_t n, double *med, double *lo, double *hi)
{
  gsl_sort(x, 1, n);
  *med = gsl_stats_median_from_sorted_data(x, 1, n);
  *lo  = x[0];
  *hi  = x[n - 1];
}

/* immix against MFIX's GHD routines on the cells of c, interleaved rounds */
static PetscErrorCode AgainstMfix(const char *drv, const char *dir, Cells *c, const char *what, PetscInt rounds, PetscBool *ok)
{
  char      cells[256];
  double    ri[64], rs[64], rf[64], qs[64], qf[64], v[NCHECK * 10], med[5], lo[5], hi[5];
  const int nv = 6 + 2 * (int)c->s;
  int       idx[NCHECK] = {0, 0, 0}; /* the cells compared: smallest phi, nearest 0.25, largest */

  PetscFunctionBegin;
  for (PetscInt k = 0; k < c->n; k++) {
    if (PhiTotal(c, k) < PhiTotal(c, idx[0])) idx[0] = (int)k;
    if (PetscAbsReal(PhiTotal(c, k) - 0.25) < PetscAbsReal(PhiTotal(c, idx[1]) - 0.25)) idx[1] = (int)k;
    if (PhiTotal(c, k) > PhiTotal(c, idx[2])) idx[2] = (int)k;
  }
  PetscCall(PetscSNPrintf(cells, sizeof(cells), "%s/cells_%d.txt", dir, (int)c->s));
  PetscCall(WriteCells(c, cells));
  for (PetscInt r = 0; r < rounds; r++) {
    double cpu, wall, sum, mcpu, msum, verify, fcpu, fsum, fverify;
    PetscCall(ImmixPass(c, &cpu, &wall, &sum));
    PetscCheck(!MfixRun(drv, "same", cells, NCHECK, idx, nv, &rs[r], &mcpu, &msum, v, &verify), PETSC_COMM_SELF, PETSC_ERR_SYS, "MFIX driver %s same did not run", drv);
    if (r == 0) {
      PetscCall(Compare(c, idx, v, sum, msum, ok));
      if (c->s > 1) PetscCall(PetscPrintf(PETSC_COMM_SELF, "mfix_check s %" PetscInt_FMT ": the timed routines with the driver's set-up vs GHD_MODEL itself, largest relative difference %.2g\n", c->s, verify));
    }
    {
      double w[NCHECK * 10];
      PetscCheck(!MfixRun(drv, "full", cells, NCHECK, idx, nv, &rf[r], &fcpu, &fsum, w, &fverify), PETSC_COMM_SELF, PETSC_ERR_SYS, "MFIX driver %s full did not run", drv);
    }
    ri[r] = c->n / cpu;
    qs[r] = ri[r] / rs[r];
    qf[r] = ri[r] / rf[r];
    PetscCall(PetscPrintf(PETSC_COMM_SELF, "mfix_round %" PetscInt_FMT " %s: evaluations per CPU second immix %.4g, MFIX same routines %.4g, MFIX GHD_MODEL %.4g; ratio immix/MFIX %.2f (same), %.2f (GHD_MODEL)  [checksum eta immix %.10g MFIX %.10g]\n", r, what, ri[r], rs[r], rf[r], qs[r], qf[r], sum, msum));
  }
  MedianRange(ri, (size_t)rounds, &med[0], &lo[0], &hi[0]);
  MedianRange(rs, (size_t)rounds, &med[1], &lo[1], &hi[1]);
  MedianRange(rf, (size_t)rounds, &med[2], &lo[2], &hi[2]);
  MedianRange(qs, (size_t)rounds, &med[3], &lo[3], &hi[3]);
  MedianRange(qf, (size_t)rounds, &med[4], &lo[4], &hi[4]);
  PetscCall(PetscPrintf(PETSC_COMM_SELF, "enskog_vs_mfix %s (%" PetscInt_FMT " cells, %" PetscInt_FMT " interleaved rounds, median [range]): evaluations per CPU second immix %.3g [%.3g, %.3g], MFIX same routines %.3g [%.3g, %.3g], MFIX GHD_MODEL %.3g [%.3g, %.3g]; ratio immix/MFIX %.2f [%.2f, %.2f] (same routines), %.2f [%.2f, %.2f] (GHD_MODEL); goal faster than MFIX: %s\n", what, c->n, rounds, med[0], lo[0], hi[0], med[1], lo[1], hi[1], med[2], lo[2], hi[2], med[3], lo[3], hi[3], med[4], lo[4], hi[4], !*ok ? "not-met (the outputs disagree: not like with like)" : med[3] > 1 ? "met" : "not-met"));
  PetscFunctionReturn(0);
}

int main(int argc, char **argv)
{
  PetscInt    n = 200000, rounds = 4;
  Cells       one, two;
  const char *mfix = getenv("MFIX");
  PetscBool   ok1 = PETSC_TRUE, ok2 = PETSC_TRUE;

  PetscCall(PetscInitialize(&argc, &argv, NULL, NULL));
  PetscCall(PetscOptionsGetInt(NULL, NULL, "-n", &n, NULL));
  PetscCall(PetscOptionsGetInt(NULL, NULL, "-bench_mfix_rounds", &rounds, NULL));
  PetscCheck(n >= NCHECK, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "-n %" PetscInt_FMT " cells: at least %d", n, NCHECK);
  PetscCheck(rounds >= 1 && rounds <= 64, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "-bench_mfix_rounds %" PetscInt_FMT " must be in [1, 64]", rounds);
  PetscCall(CellsCreate(1, n, &one));
  PetscCall(CellsCreate(2, n, &two));
  PetscCall(Run(&one, "one species", 1e6));
  PetscCall(Run(&two, "binary", 2e5));
  if (mfix && *mfix) {
    char dir[64], load0[64], load1[64];
    PetscCheck(access(mfix, X_OK) == 0, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "MFIX = %s: not an executable (MFIX names the timing driver docs/mfix/ghd_bench.f90 linked with MFIX's GHD routines, built outside this repository)", mfix);
    PetscCheck(!MfixTempDir(dir), PETSC_COMM_SELF, PETSC_ERR_SYS, "cannot create a temporary folder for the cells file");
    LoadAverage(load0, sizeof(load0));
    PetscCall(PetscPrintf(PETSC_COMM_SELF, "mfix: driver %s; load average %s\n", mfix, load0));
    PetscCall(AgainstMfix(mfix, dir, &one, "one species", rounds, &ok1));
    PetscCall(AgainstMfix(mfix, dir, &two, "binary", rounds, &ok2));
    LoadAverage(load1, sizeof(load1));
    PetscCall(PetscPrintf(PETSC_COMM_SELF, "mfix: load average at the start %s, at the end %s\n", load0, load1));
    MfixClean(dir);
  } else PetscCall(PetscPrintf(PETSC_COMM_SELF, "mfix: set MFIX to the timing driver (docs/mfix/ghd_bench.f90 linked with MFIX's GHD routines, built outside this repository) for MFIX side by side\n"));
  PetscCall(CellsDestroy(&one));
  PetscCall(CellsDestroy(&two));
  PetscCall(PetscFinalize());
  return (ok1 && ok2) ? 0 : 1;
}
