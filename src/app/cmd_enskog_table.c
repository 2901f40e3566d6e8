/*
   immix enskog-table: the Enskog closure (GHD, M = 1, d = 3; docs/enskog.md) tabulated on a
   (phi, T) grid in SI units, one plain whitespace-separated line per point, for CFD user routines
   (OpenFOAM, MFIX) to read.  Species: -sigma_m (diameters, m), -rho_s (material densities,
   kg/m^3), -restitution (upper triangle), -solids_fractions (each species' share of the solids
   volume, sum 1); grid: -phi_min -phi_max -phi_n, -T_min -T_max -T_n (granular temperature, J,
   geometric spacing); -o FILE (default stdout).
*/
#include "app.h"
#include <immix/options.h>
#include <immix/enskog.h>

#define NS IMMIX_MAXS

static PetscErrorCode List(const char name[], PetscInt n, PetscReal v[], PetscBool need)
{
  PetscInt  got = n;
  PetscBool set;

  PetscFunctionBegin;
  PetscCall(PetscOptionsGetRealArray(NULL, NULL, name, v, &got, &set));
  PetscCheck(set || !need, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "immix enskog-table: option %s is required (%" PetscInt_FMT " values)", name, n);
  PetscCheck(!set || got == n, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "option %s: %" PetscInt_FMT " values given, %" PetscInt_FMT " species need %" PetscInt_FMT, name, got, n, n);
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixCommandEnskogTable(void)
{
  PetscInt           s = 1, nphi = 10, nT = 5;
  PetscReal          sg[NS], rh[NS], au[NS * (NS + 1) / 2], fr[NS], pmin = 0.05, pmax = 0.5, Tmin = 1e-9, Tmax = 1e-6, sum = 0;
  char               out[PETSC_MAX_PATH_LEN] = "";
  PetscBool          help = PETSC_FALSE;
  ImmixEnskogClosure cl;
  FILE              *fp = stdout;

  PetscFunctionBegin;
  PetscCall(PetscOptionsGetInt(NULL, NULL, "-species", &s, NULL));
  PetscCheck(s >= 1 && s <= NS, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "option -species %" PetscInt_FMT ": 1..%d", s, NS);
  for (PetscInt i = 0; i < s; i++) fr[i] = 1.0 / s;
  for (PetscInt i = 0; i < s * (s + 1) / 2; i++) au[i] = 0.9;
  PetscCall(List("-sigma_m", s, sg, PETSC_TRUE));
  PetscCall(List("-rho_s", s, rh, PETSC_TRUE));
  PetscCall(List("-restitution", s * (s + 1) / 2, au, PETSC_FALSE));
  PetscCall(List("-solids_fractions", s, fr, PETSC_FALSE));
  for (PetscInt i = 0; i < s; i++) sum += fr[i];
  PetscCheck(PetscAbsReal(sum - 1) < 1e-12, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "option -solids_fractions: the shares must sum to 1, got %.15g", (double)sum);
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-phi_min", &pmin, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-phi_max", &pmax, NULL));
  PetscCall(PetscOptionsGetInt(NULL, NULL, "-phi_n", &nphi, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-T_min", &Tmin, NULL));
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-T_max", &Tmax, NULL));
  PetscCall(PetscOptionsGetInt(NULL, NULL, "-T_n", &nT, NULL));
  PetscCall(PetscOptionsGetString(NULL, NULL, "-o", out, sizeof(out), NULL));
  PetscCheck(pmin > 0 && pmax >= pmin && pmax < 1 && nphi >= 1, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "options -phi_min %g -phi_max %g -phi_n %" PetscInt_FMT ": need 0 < phi_min <= phi_max < 1, phi_n >= 1", (double)pmin, (double)pmax, nphi);
  PetscCheck(Tmin > 0 && Tmax >= Tmin && nT >= 1, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "options -T_min %g -T_max %g -T_n %" PetscInt_FMT ": need 0 < T_min <= T_max (J), T_n >= 1", (double)Tmin, (double)Tmax, nT);
  PetscCall(ImmixOptionsCheckUnused());
  PetscCall(ImmixAppHelpOnly(&help));
  if (help) PetscFunctionReturn(0);
  PetscCall(ImmixEnskogClosureSetUp(&cl, s, sg, rh, au));
  if (out[0]) {
    fp = fopen(out, "w");
    PetscCheck(fp, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "immix enskog-table: cannot write %s", out);
  }
  fprintf(fp, "# immix enskog-table: Enskog theory of GHD (Garzo, Hrenya & Dufty 2007), first Sonine, d = 3, Maxwellian HCS (docs/enskog.md)\n");
  fprintf(fp, "# species %d; sigma_m, rho_s, solids share, in order:", (int)s);
  for (PetscInt i = 0; i < s; i++) fprintf(fp, " (%.6g m, %.6g kg/m^3, %.6g)", (double)sg[i], (double)rh[i], (double)fr[i]);
  fprintf(fp, "\n# units: phi [1], T [J] (granular temperature, energy per particle), p [Pa], eta, bulk [Pa s], lambda [1/(m s)] (q = -lambda grad T), zeta0 [1/s], zetaU [1] (zeta = zeta0 + zetaU div u), DT_i [m^2/s] (j_i = -rho DT_i grad ln T), T_i [J]\n");
  fprintf(fp, "# columns: phi T p eta bulk lambda zeta0 zetaU");
  for (PetscInt i = 0; i < s; i++) fprintf(fp, " DT_%d", (int)i + 1);
  for (PetscInt i = 0; i < s; i++) fprintf(fp, " T_%d", (int)i + 1);
  fprintf(fp, "\n");
  for (PetscInt a = 0; a < nphi; a++)
    for (PetscInt b = 0; b < nT; b++) {
      PetscReal     phi = nphi > 1 ? pmin + (pmax - pmin) * a / (nphi - 1) : pmin, T = nT > 1 ? Tmin * PetscPowReal(Tmax / Tmin, (PetscReal)b / (nT - 1)) : Tmin, ph[NS];
      ImmixEnskogSI o;
      for (PetscInt i = 0; i < s; i++) ph[i] = fr[i] * phi;
      PetscCall(ImmixEnskogClosureEvaluate(&cl, 1, ph, &T, &o));
      fprintf(fp, "%.10g %.10g %.10g %.10g %.10g %.10g %.10g %.10g", (double)phi, (double)T, (double)o.p, (double)o.eta, (double)o.bulk, (double)o.lambda, (double)o.zeta0, (double)o.zetaU);
      for (PetscInt i = 0; i < s; i++) fprintf(fp, " %.10g", (double)o.DT[i]);
      for (PetscInt i = 0; i < s; i++) fprintf(fp, " %.10g", (double)o.T[i]);
      fprintf(fp, "\n");
    }
  if (fp != stdout) PetscCheck(fclose(fp) == 0, PETSC_COMM_SELF, PETSC_ERR_FILE_WRITE, "immix enskog-table: error writing %s", out);
  PetscFunctionReturn(0);
}
