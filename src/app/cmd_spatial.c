/*
   immix spatial: k-dependent modes of the linearised Boltzmann equation about the HCS
   (include/immix/spatial.h, docs/spatial.md) over a sweep of the wave number k (units of
   the inverse mean free path 1/l, l = v0/nu; X.2), at one state point.

   Tables (-spatial_table):
     hydro  one row per hydrodynamic mode and k (default): Boltzmann eigenvalue (moments of
            degree <= N), the Navier-Stokes eigenvalue (X.7, transport module with the
            exact HCS fourth moments) and both k^2 coefficients (s - s(0))/k^2
     all    one row per eigenvalue of A(k) and k (hydrodynamic ones marked)
*/
#include "app.h"
#include <immix/options.h>
#include <immix/spatial.h>
#include <string.h>

typedef enum { TABLE_HYDRO, TABLE_ALL } TableKind;
static const char *const TableKinds[] = {"hydro", "all", "TableKind", "TABLE_", NULL};

static PetscErrorCode Write(ImmixSpatial, ImmixTable, TableKind, const ImmixMixture *, PetscInt, ImmixSpatialSector, PetscInt, const PetscReal[], ImmixSpatialHydro[], const char[]);

static PetscErrorCode Run(ImmixSpatial sp, ImmixTable t)
{
  ImmixMixture       mix;
  ImmixSpatialHydro *hm = NULL;
  ImmixSpatialSector sec;
  TableKind          kind = TABLE_HYDRO;
  PetscReal          kmin = 0, kmax = 0.5, *k = NULL;
  PetscInt           nk = 51, N;
  char               out[PETSC_MAX_PATH_LEN];
  PetscBool          help;

  PetscFunctionBegin;
  PetscCall(ImmixMixtureSetDefaults(&mix));
  PetscCall(ImmixMixtureSetContext(&mix, ImmixAppContext()));
  PetscCall(ImmixMixtureSetFromOptions(&mix));
  ImmixAppSetState(&mix); /* named by a solver failure's one-line message */
  {
    ImmixCollision coll; /* the operator is that of the plain IMM: only a model with its exact spectrum */
    PetscBool      plain;
    PetscCall(ImmixAppCollision("spatial", IMMIX_COLLISION_CAP_SPECTRUM, "the exact spectrum of the linearised operator (exact moments of every degree)", &coll, &plain));
    PetscCall(ImmixCollisionDestroy(&coll));
  }
  PetscCall(ImmixSpatialSetFromOptions(sp));
  PetscOptionsBegin(PETSC_COMM_WORLD, NULL, "immix spatial: wave-number sweep and output", NULL);
  PetscCall(ImmixOptionsRealMacro("-k_min", "Smallest wave number k l (units of the inverse mean free path, l = v0/nu)", 0, PETSC_FALSE, 1e3, &kmin, NULL));
  PetscCall(ImmixOptionsRealMacro("-k_max", "Largest wave number k l", 0, PETSC_FALSE, 1e3, &kmax, NULL));
  PetscCall(ImmixOptionsIntMacro("-k_n", "Number of wave numbers (linear grid, both ends included)", 1, 100000, &nk, NULL));
  PetscCall(PetscOptionsEnum("-spatial_table", "Table: hydro (hydrodynamic modes with the Navier-Stokes prediction) or all (every eigenvalue)", NULL, TableKinds, (PetscEnum)kind, (PetscEnum *)&kind, NULL));
  PetscOptionsEnd();
  PetscCheck(kmax >= kmin, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "-k_max must be >= -k_min");
  {
    ImmixSpatialSector s;
    PetscCall(ImmixSpatialGetSector(sp, &s));
    PetscCheck(kind == TABLE_ALL || s != IMMIX_SPATIAL_FULL, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "-spatial_table hydro needs -spatial_sector longitudinal or transverse (in the full sector momentum and shear start degenerate); use -spatial_table all for the full sector");
  }
  PetscCall(ImmixAppGetOutput(out, sizeof(out)));
  /* the binary Navier-Stokes comparison (ImmixSpatialSetState) solves the finite-x1 transport
     systems, which exist for 0 < x1 < 1 only: say so here, naming the option given (s != 2:
     the s-species systems, which hold zero fractions as impurities, M.18) */
  PetscCheck(!mix.tracer, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "option -tracer: immix spatial needs a finite mole fraction 0 < x1 < 1 (its Navier-Stokes comparison solves the finite-x1 transport systems); give a small -x1, e.g. -x1 1e-6, instead of -tracer");
  PetscCheck(mix.s != 2 || (mix.x1 > 0 && mix.x1 < 1), PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "option -x1 = %g: immix spatial needs 0 < x1 < 1 (its Navier-Stokes comparison solves the finite-x1 transport systems)", (double)mix.x1);
  PetscCall(ImmixSpatialSetState(sp, &mix)); /* creates the EPS: -eps_* are read here */
  PetscCall(ImmixOptionsCheckUnused());
  PetscCall(ImmixAppHelpOnly(&help));
  if (help) PetscFunctionReturn(0); /* -help: the options are listed, nothing is computed */
  PetscCall(ImmixSpatialGetDegree(sp, &N));
  PetscCall(ImmixSpatialGetSector(sp, &sec));

  PetscCall(PetscMalloc2(nk, &k, nk, &hm));
  for (PetscInt j = 0; j < nk; j++) k[j] = nk == 1 ? kmin : kmin + (kmax - kmin) * j / (nk - 1);
  {
    PetscErrorCode ierr = Write(sp, t, kind, &mix, N, sec, nk, k, hm, out);
    PetscCall(PetscFree2(k, hm)); /* freed also after an error in Write */
    PetscCall(ierr);
  }
  PetscFunctionReturn(0);
}

/* comment lines: the Navier-Stokes input of X.7 with its units; s = 2 as the binary
   module names it, s != 2 per species index (D_ij: species i, gradient of x_j) */
static PetscErrorCode NavierStokesComment(ImmixSpatial sp, ImmixTable t, const ImmixMixture *mix)
{
  const ImmixSpatialNSCoefficients *ns;
  const char                       *note;
  PetscBool                         ok;
  char                              buf[4096], *p = buf;
  size_t                            left = sizeof(buf), len;

  PetscFunctionBegin;
  PetscCall(ImmixSpatialGetNavierStokes(sp, &ns, &ok, &note));
  if (mix->s == 2) {
    const ImmixTransport *tr;
    PetscCall(ImmixSpatialGetTransport(sp, &tr, &ok));
    PetscCall(ImmixTableAddComment(t, "scaled frame: k = 0 values 0 (densities), -lambda/2 (momentum, shear), lambda/2 (temperature); lambda = %.12g", (double)tr->lambda));
    if (ok) PetscCall(ImmixTableAddComment(t, "Navier-Stokes (X.7): D = %.10g, Dp = %.10g, D' = %.10g, eta = %.10g, D'' = %.10g, L = %.10g, kappa = %.10g, dlambda/dx1 = %.10g (exact HCS fourth moments)", (double)tr->D, (double)tr->Dp, (double)tr->Dprime, (double)tr->eta, (double)tr->Dpp, (double)tr->L, (double)tr->kappa, (double)tr->dlambda_dx1));
    else PetscCall(ImmixTableAddComment(t, "Navier-Stokes prediction not available here (a transport coefficient diverges or does not exist): %s", tr->note));
    PetscFunctionReturn(0);
  }
  {
    const ImmixHierarchy *H;
    PetscCall(ImmixSpatialGetHierarchy(sp, &H));
    PetscCall(ImmixTableAddComment(t, "units: n = T = m_s = nu = 1 (so p = 1; m_s: mass of the last species); nu = A n sqrt(T); mbar = m_1 m_s/(m_1 + m_s) = %.12g sets v0 = sqrt(2T/mbar) and l = v0/nu", (double)mix->mbar));
    PetscCall(ImmixTableAddComment(t, "scaled frame: k = 0 values 0 (%" PetscInt_FMT " densities), -lambda/2 (momentum, shear), lambda/2 (temperature); lambda = %.12g", mix->s, (double)H->lambda));
  }
  if (!ok) {
    PetscCall(ImmixTableAddComment(t, "Navier-Stokes prediction not available here (a transport coefficient diverges or does not exist): %s", note));
    PetscFunctionReturn(0);
  }
#define ADD(...) \
  do { \
    PetscCall(PetscSNPrintf(p, left, __VA_ARGS__)); \
    PetscCall(PetscStrlen(p, &len)); \
    p += len, left -= len; \
  } while (0)
  ADD("Navier-Stokes (X.7, s = %" PetscInt_FMT ", exact HCS fourth moments; units n = T = m_s = nu = 1, D_ij: flux of i, gradient of x_j, j < s):", mix->s);
  for (PetscInt i = 0; i < mix->s; i++)
    for (PetscInt j = 0; j < mix->s - 1; j++) ADD(" D_%d%d = %.10g,", (int)i + 1, (int)j + 1, (double)ns->D[i][j]);
  for (PetscInt i = 0; i < mix->s; i++) ADD(" Dp_%d = %.10g,", (int)i + 1, (double)ns->Dp[i]);
  for (PetscInt i = 0; i < mix->s; i++) ADD(" DT_%d = %.10g,", (int)i + 1, (double)ns->DT[i]);
  ADD(" eta = %.10g,", (double)ns->eta);
  for (PetscInt j = 0; j < mix->s - 1; j++) ADD(" D''_%d = %.10g,", (int)j + 1, (double)ns->Dpp[j]);
  ADD(" L = %.10g, kappa = %.10g,", (double)ns->L, (double)ns->kappa);
  for (PetscInt j = 0; j < mix->s - 1; j++) ADD(" dlambda/dx_%d = %.10g,", (int)j + 1, (double)ns->dlambda[j]);
  ADD(" zeta_U = %.3g (first-order cooling, M.20)", (double)ns->zetaU);
#undef ADD
  PetscCall(ImmixTableAddComment(t, "%s", buf));
  PetscFunctionReturn(0);
}

static PetscErrorCode Write(ImmixSpatial sp, ImmixTable t, TableKind kind, const ImmixMixture *mixp, PetscInt N, ImmixSpatialSector sec, PetscInt nk, const PetscReal k[], ImmixSpatialHydro hm[], const char out[])
{
  const ImmixMixture mix = *mixp;

  PetscFunctionBegin;
  if (sec != IMMIX_SPATIAL_FULL) PetscCall(ImmixSpatialHydroModes(sp, nk, k, hm));
  else
    for (PetscInt j = 0; j < nk; j++) hm[j].n = 0; /* full sector: eigenvalues only (spatial.h) */

  if (mix.s == 2) PetscCall(ImmixAppTableHeader(t, "spatial", &mix));
  else { /* s species: the state is in the per-species columns (m_i, x_i, alpha_ij) */
    char *opts;
    PetscCall(ImmixTableAddComment(t, "immix spatial (s = %" PetscInt_FMT " species)", mix.s));
    PetscCall(PetscOptionsGetAll(NULL, &opts));
    PetscCall(ImmixTableAddComment(t, "options: %s", opts));
    PetscCall(PetscFree(opts));
  }
  PetscCall(ImmixTableAddComment(t, "operator: A(k) = A0 - i k S (docs/spatial.md X.1), A0 = linearised scaled homogeneous operator about the HCS (docs/spectrum.md), moments of degree <= %" PetscInt_FMT " of %s, sector %s, SLEPc EPS", N, mix.s == 2 ? "both species" : "every species", ImmixSpatialSectors[sec]));
  PetscCall(ImmixTableAddComment(t, "k: wave number in units of 1/l, l = v0/nu = sqrt(2T/mbar)/nu (constant in the HCS); physical k_phys^2/nu^2 = (mbar/2) k^2 in units T = 1"));
  PetscCall(NavierStokesComment(sp, t, &mix));
  if (mix.s == 2) PetscCall(ImmixAppAddStateColumns(t));
  else PetscCall(ImmixAppAddSpeciesColumns(t, mix.s, NULL));
  PetscCall(ImmixTableAddColumn(t, "N", "truncation degree"));
  PetscCall(ImmixTableAddColumn(t, "sector", "longitudinal|transverse|full"));
  PetscCall(ImmixTableAddColumn(t, "k", "wave number k l (units of the inverse mean free path)"));
  PetscCall(ImmixTableAddColumn(t, "mode", "hydrodynamic mode followed from k = 0 (diffusion|density|momentum|temperature|shear), or kinetic (table all)"));
  PetscCall(ImmixTableAddColumn(t, "re", "real part of the eigenvalue, units nu (scaled frame)"));
  PetscCall(ImmixTableAddColumn(t, "im", "imaginary part, units nu"));
  if (kind == TABLE_HYDRO) {
    PetscCall(ImmixTableAddColumn(t, "s0", "exact k = 0 value"));
    PetscCall(ImmixTableAddColumn(t, "c2", "(re - s0)/k^2 (k > 0), units nu l^2"));
    PetscCall(ImmixTableAddColumn(t, "ns_re", "Navier-Stokes eigenvalue, real part (X.7), units nu; '-' where the prediction is not available (see the Navier-Stokes comment)"));
    PetscCall(ImmixTableAddColumn(t, "ns_im", "Navier-Stokes eigenvalue, imaginary part, units nu"));
    PetscCall(ImmixTableAddColumn(t, "ns_c2", "(ns_re - s0)/k^2 (k > 0), units nu l^2"));
  }
  for (PetscInt j = 0; j < nk; j++) {
    if (kind == TABLE_HYDRO)
      for (PetscInt h = 0; h < hm[j].n; h++) {
        PetscCall(ImmixTableBeginRow(t));
        if (mix.s == 2) PetscCall(ImmixAppSetStateValues(t, &mix));
        else PetscCall(ImmixAppSetSpeciesValues(t, &mix, NULL));
        PetscCall(ImmixTableSetInt(t, "N", N));
        PetscCall(ImmixTableSetString(t, "sector", ImmixSpatialSectors[sec]));
        PetscCall(ImmixTableSetReal(t, "k", k[j]));
        PetscCall(ImmixTableSetString(t, "mode", hm[j].name[h]));
        PetscCall(ImmixTableSetReal(t, "re", hm[j].re[h]));
        PetscCall(ImmixTableSetReal(t, "im", hm[j].im[h]));
        PetscCall(ImmixTableSetReal(t, "s0", hm[j].s0[h]));
        if (k[j] > 0) PetscCall(ImmixTableSetReal(t, "c2", (hm[j].re[h] - hm[j].s0[h]) / (k[j] * k[j])));
        if (hm[j].has_ns) {
          PetscCall(ImmixTableSetReal(t, "ns_re", hm[j].ns_re[h]));
          PetscCall(ImmixTableSetReal(t, "ns_im", hm[j].ns_im[h]));
          if (k[j] > 0) PetscCall(ImmixTableSetReal(t, "ns_c2", (hm[j].ns_re[h] - hm[j].s0[h]) / (k[j] * k[j])));
        }
        PetscCall(ImmixTableEndRow(t));
      }
    else {
      PetscInt         n;
      const PetscReal *re, *im;
      PetscCall(ImmixSpatialSolve(sp, k[j], &n, &re, &im));
      for (PetscInt e = 0; e < n; e++) {
        const char *name = "kinetic";
        for (PetscInt h = 0; h < hm[j].n; h++)
          if (re[e] == hm[j].re[h] && im[e] == hm[j].im[h]) name = hm[j].name[h];
        PetscCall(ImmixTableBeginRow(t));
        if (mix.s == 2) PetscCall(ImmixAppSetStateValues(t, &mix));
        else PetscCall(ImmixAppSetSpeciesValues(t, &mix, NULL));
        PetscCall(ImmixTableSetInt(t, "N", N));
        PetscCall(ImmixTableSetString(t, "sector", ImmixSpatialSectors[sec]));
        PetscCall(ImmixTableSetReal(t, "k", k[j]));
        PetscCall(ImmixTableSetString(t, "mode", name));
        PetscCall(ImmixTableSetReal(t, "re", re[e]));
        PetscCall(ImmixTableSetReal(t, "im", im[e]));
        PetscCall(ImmixTableEndRow(t));
      }
    }
  }
  PetscCall(ImmixTableWrite(t, out));
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixCommandSpatial(void)
{
  ImmixSpatial   sp = NULL;
  ImmixTable     t  = NULL;
  PetscErrorCode ierr;

  PetscFunctionBegin;
  ierr = ImmixSpatialCreate(PETSC_COMM_SELF, &sp);
  if (!ierr) ierr = ImmixTableCreate(&t);
  if (!ierr) ierr = Run(sp, t);
  /* objects are destroyed on every path, also after an error in Run */
  PetscCall(ImmixTableDestroy(&t));
  PetscCall(ImmixSpatialDestroy(&sp));
  PetscCall(ierr);
  PetscFunctionReturn(0);
}
