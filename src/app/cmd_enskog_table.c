/*
   immix enskog-table: the Enskog closure (GHD, M = 1, d = 3; docs/enskog.md) tabulated on a
   (phi, T) grid in SI units, one plain whitespace-separated line per point, for CFD user routines
   (OpenFOAM, MFIX) to read.  Species: -sigma_m (diameters, m), -rho_s (material densities,
   kg/m^3), -restitution (upper triangle), -solids_fractions (each species' share of the solids
   volume, sum 1); grid: -phi_min -phi_max -phi_n, -T_min -T_max -T_n (granular temperature, J,
   geometric spacing); -o FILE (default stdout).
*/
#include "app.h"
#include "table.h"
#include <errno.h>
#include <string.h>
#include <immix/options.h>
#include <immix/enskog.h>

#define NS IMMIX_MAXS

/* a list option of exactly n values (PETSc's options block, so -help lists it) */
static PetscErrorCode List(PetscOptionItems *PetscOptionsObject, const char name[], const char text[], PetscInt n, PetscReal v[], PetscBool need)
{
  PetscInt  got = n;
  PetscBool set;

  PetscFunctionBegin;
  PetscCall(PetscOptionsRealArray(name, text, NULL, v, &got, &set));
  PetscCheck(set || !need, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "immix enskog-table: option %s is required (%" PetscInt_FMT " values)", name, n);
  PetscCheck(!set || got == n, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "option %s: %" PetscInt_FMT " values given, %" PetscInt_FMT " species need %" PetscInt_FMT, name, got, n, n);
  PetscFunctionReturn(0);
}

typedef struct {
  PetscInt            s, nphi, nT;
  PetscReal           sg[NS], rh[NS], fr[NS], pmin, pmax, Tmin, Tmax;
  ImmixEnskogClosure *cl;
  PetscErrorCode      ierr; /* the closure's error, if a point failed */
} Grid;

/* the table through the program's safe write (temporary file beside the target, renamed; a
   failed write or a failed point leaves nothing): 0 or an errno */
static int GridStream(FILE *f, void *ctx)
{
  Grid *g = (Grid *)ctx;

  errno = 0;
#define PUT(...) \
  do { \
    if (fprintf(f, __VA_ARGS__) < 0) return errno ? errno : EIO; \
  } while (0)
  PUT("# immix enskog-table: Enskog theory of GHD (Garzo, Hrenya & Dufty 2007), first Sonine, d = 3, Maxwellian HCS (docs/enskog.md)\n");
  PUT("# species %d; sigma_m, rho_s, solids share, in order:", (int)g->s);
  for (PetscInt i = 0; i < g->s; i++) PUT(" (%.6g m, %.6g kg/m^3, %.6g)", (double)g->sg[i], (double)g->rh[i], (double)g->fr[i]);
  PUT("\n# units: phi [1], T [J] (granular temperature, energy per particle), p [Pa], eta, bulk [Pa s], lambda [1/(m s)] (q = -lambda grad T), zeta0 [1/s], zetaU [1] (zeta = zeta0 + zetaU div u), DT_i [m^2/s] (j_i = -rho DT_i grad ln T), T_i [J]\n");
  PUT("# columns: phi T p eta bulk lambda zeta0 zetaU");
  for (PetscInt i = 0; i < g->s; i++) PUT(" DT_%d", (int)i + 1);
  for (PetscInt i = 0; i < g->s; i++) PUT(" T_%d", (int)i + 1);
  PUT("\n");
  for (PetscInt a = 0; a < g->nphi; a++)
    for (PetscInt b = 0; b < g->nT; b++) {
      PetscReal     phi = g->nphi > 1 ? g->pmin + (g->pmax - g->pmin) * a / (g->nphi - 1) : g->pmin, T = g->nT > 1 ? g->Tmin * PetscPowReal(g->Tmax / g->Tmin, (PetscReal)b / (g->nT - 1)) : g->Tmin, ph[NS];
      ImmixEnskogSI o;
      for (PetscInt i = 0; i < g->s; i++) ph[i] = g->fr[i] * phi;
      g->ierr = ImmixEnskogClosureEvaluate(g->cl, 1, ph, &T, &o);
      if (g->ierr) return EINVAL;
      PUT("%.10g %.10g %.10g %.10g %.10g %.10g %.10g %.10g", (double)phi, (double)T, (double)o.p, (double)o.eta, (double)o.bulk, (double)o.lambda, (double)o.zeta0, (double)o.zetaU);
      for (PetscInt i = 0; i < g->s; i++) PUT(" %.10g", (double)o.DT[i]);
      for (PetscInt i = 0; i < g->s; i++) PUT(" %.10g", (double)o.T[i]);
      PUT("\n");
    }
#undef PUT
  if (fflush(f) || ferror(f)) return errno ? errno : EIO;
  return 0;
}

PetscErrorCode ImmixCommandEnskogTable(void)
{
  Grid               g = {.s = 1, .nphi = 10, .nT = 5, .pmin = 0.05, .pmax = 0.5, .Tmin = 1e-9, .Tmax = 1e-6};
  PetscReal          au[NS * (NS + 1) / 2], sum = 0;
  char               out[PETSC_MAX_PATH_LEN] = "";
  PetscBool          help = PETSC_FALSE;
  ImmixEnskogClosure cl;

  PetscFunctionBegin;
  PetscCall(PetscOptionsHasHelp(NULL, &help)); /* -help lists every option; nothing is required then */
  PetscOptionsBegin(PETSC_COMM_WORLD, NULL, "immix enskog-table: the Enskog closure (GHD, first Sonine, d = 3) on a (phi, T) grid in SI units (docs/enskog.md)", NULL);
  PetscCall(ImmixOptionsIntMacro("-species", "Number of solid species s", 1, NS, &g.s, NULL));
  for (PetscInt i = 0; i < g.s; i++) g.fr[i] = 1.0 / g.s;
  for (PetscInt i = 0; i < g.s * (g.s + 1) / 2; i++) au[i] = 0.9;
  PetscCall(List(PetscOptionsObject, "-sigma_m", "Diameters sigma_1,...,sigma_s [m] (required)", g.s, g.sg, (PetscBool)!help));
  PetscCall(List(PetscOptionsObject, "-rho_s", "Material densities rho_1,...,rho_s [kg/m^3] (required)", g.s, g.rh, (PetscBool)!help));
  PetscCall(List(PetscOptionsObject, "-restitution", "Restitution coefficients a11,a12,...,a1s,a22,...,ass (default 0.9)", g.s * (g.s + 1) / 2, au, PETSC_FALSE));
  PetscCall(List(PetscOptionsObject, "-solids_fractions", "Each species' share of the solids volume, sum 1 (default equal)", g.s, g.fr, PETSC_FALSE));
  PetscCall(PetscOptionsReal("-phi_min", "Smallest total solids volume fraction of the grid", NULL, g.pmin, &g.pmin, NULL));
  PetscCall(PetscOptionsReal("-phi_max", "Largest total solids volume fraction (< 1; the pair correlation's close-packing limit applies)", NULL, g.pmax, &g.pmax, NULL));
  PetscCall(PetscOptionsInt("-phi_n", "Number of volume fractions (linear spacing)", NULL, g.nphi, &g.nphi, NULL));
  PetscCall(PetscOptionsReal("-T_min", "Smallest granular temperature [J] (energy per particle)", NULL, g.Tmin, &g.Tmin, NULL));
  PetscCall(PetscOptionsReal("-T_max", "Largest granular temperature [J]", NULL, g.Tmax, &g.Tmax, NULL));
  PetscCall(PetscOptionsInt("-T_n", "Number of temperatures (geometric spacing)", NULL, g.nT, &g.nT, NULL));
  PetscCall(PetscOptionsString("-o", "Write the table to this file instead of stdout", NULL, out, out, sizeof(out), NULL));
  PetscOptionsEnd();
  if (help) {
    PetscCall(ImmixAppHelpOnly(&help));
    PetscFunctionReturn(0);
  }
  for (PetscInt i = 0; i < g.s; i++) sum += g.fr[i];
  PetscCheck(PetscAbsReal(sum - 1) < 1e-12, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "option -solids_fractions: the shares must sum to 1, got %.15g", (double)sum);
  PetscCheck(g.pmin > 0 && g.pmax >= g.pmin && g.pmax < 1 && g.nphi >= 1, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "options -phi_min %g -phi_max %g -phi_n %" PetscInt_FMT ": need 0 < phi_min <= phi_max < 1, phi_n >= 1", (double)g.pmin, (double)g.pmax, g.nphi);
  PetscCheck(g.Tmin > 0 && g.Tmax >= g.Tmin && g.nT >= 1, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "options -T_min %g -T_max %g -T_n %" PetscInt_FMT ": need 0 < T_min <= T_max (J), T_n >= 1", (double)g.Tmin, (double)g.Tmax, g.nT);
  PetscCall(ImmixOptionsCheckUnused());
  PetscCall(ImmixAppHelpOnly(&help));
  if (help) PetscFunctionReturn(0);
  PetscCall(ImmixEnskogClosureSetUp(&cl, g.s, g.sg, g.rh, au));
  g.cl = &cl;
  if (out[0]) {
    PetscErrorCode ierr = ImmixWriteFileSafely(out, "-o", "the table", GridStream, (void *)&g);
    PetscCall(g.ierr); /* a failed point: its own message (the file was not written) */
    PetscCall(ierr);
  } else {
    int e = GridStream(stdout, &g);
    PetscCall(g.ierr);
    PetscCheck(!e, PETSC_COMM_SELF, PETSC_ERR_FILE_WRITE, "immix enskog-table: error writing the table to stdout: %s", strerror(e));
  }
  PetscFunctionReturn(0);
}
