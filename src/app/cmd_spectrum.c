/*
   immix spectrum: eigenvalues of the linearised scaled homogeneous Boltzmann operator
   about the HCS (include/immix/spectrum.h, docs/spectrum.md) over a sweep of one
   parameter, modes labelled hydrodynamic (densities, momentum, temperature) or kinetic.

   Tables (-spectrum_table):
     modes    one row per eigenvalue (default): degree ell re im kind mode ...
     blocks   one row per block (degree, ell): hydrodynamic rate, slowest kinetic rate,
              their separation, and the separation from the slowest hydrodynamic mode
     moments  the HCS scaled moments M_n^(i) of every degree 2n <= 14 and the largest
              eigenvalue xi_n of their matrix L_n (steady values exist iff xi_n < 0)
*/
#include "app.h"
#include <immix/hcs.h>
#include <immix/hierarchy.h>
#include <immix/options.h>
#include <immix/spectrum.h>
#include "sweep.h"
#include <string.h>

typedef enum { TABLE_MODES, TABLE_BLOCKS, TABLE_MOMENTS } TableKind;
static const char *const TableKinds[] = {"modes", "blocks", "moments", "TableKind", "TABLE_", NULL};

static PetscErrorCode CommonColumns(ImmixTable t)
{
  PetscFunctionBegin;
  PetscCall(ImmixAppAddStateColumns(t));
  PetscCall(ImmixTableAddColumn(t, "lambda", "T ∝ exp(lambda tau) (eq. 3.7), units nu"));
  PetscCall(ImmixTableAddColumn(t, "phase", "tracer-limit phase of this mass ratio (eq. 3.21): ordered iff lambda1^(0) > lambda2^(0)"));
  PetscCall(ImmixTableAddColumn(t, "mu_minus", "critical mass ratio mu_HCS^(-) (eq. 3.21; <= 0: none)"));
  PetscCall(ImmixTableAddColumn(t, "mu_plus", "critical mass ratio mu_HCS^(+) (eq. 3.21; inf: none, elastic gas alpha22 = 1)"));
  PetscFunctionReturn(0);
}

static PetscErrorCode CommonValues(ImmixTable t, const ImmixMixture *mix, PetscReal lambda, const ImmixHCS *h)
{
  PetscFunctionBegin;
  PetscCall(ImmixAppSetStateValues(t, mix));
  PetscCall(ImmixTableSetReal(t, "lambda", lambda));
  PetscCall(ImmixTableSetString(t, "phase", h->ordered ? "ordered" : "disordered"));
  PetscCall(ImmixTableSetReal(t, "mu_minus", h->mu_minus));
  PetscCall(ImmixTableSetReal(t, "mu_plus", h->mu_plus));
  PetscFunctionReturn(0);
}

static PetscErrorCode ModesColumns(ImmixTable t)
{
  PetscFunctionBegin;
  PetscCall(ImmixTableAddColumn(t, "degree", "degree q of the block (lowest degree in the eigenvector)"));
  PetscCall(ImmixTableAddColumn(t, "ell", "rotational sector (harmonic degree); -1: not resolved (cartesian assembly)"));
  PetscCall(ImmixTableAddColumn(t, "re", "real part of the eigenvalue (decay rate < 0), units nu; scaled frame of docs/spectrum.md"));
  PetscCall(ImmixTableAddColumn(t, "im", "imaginary part, units nu"));
  PetscCall(ImmixTableAddColumn(t, "kind", "hydrodynamic (densities, momentum, temperature) or kinetic"));
  PetscCall(ImmixTableAddColumn(t, "mode", "density|momentum|temperature|mass-flux|temperature-ratio|shear|heat-flux|kinetic"));
  PetscCall(ImmixTableAddColumn(t, "multiplicity", "copies in the full Cartesian basis: dimension of the harmonic space of degree ell"));
  PetscCall(ImmixTableAddColumn(t, "frozen", "eigenvalue of the unscaled operator at frozen nu: re + (degree/2) lambda; temperature mode: lambda (the HCS cooling rate); in the tracer limit the (2,0) kinetic value is the other cooling rate and crosses lambda at mu_pm (eq. 3.21)"));
  PetscCall(ImmixTableAddColumn(t, "hydro_min", "smallest hydrodynamic rate at this point (lambda/2, temperature mode, for N >= 2)"));
  PetscCall(ImmixTableAddColumn(t, "kinetic_max", "slowest kinetic rate at this point (largest real part)"));
  PetscCall(ImmixTableAddColumn(t, "gap", "hydro_min - kinetic_max: < 0 where a kinetic mode outlives a hydrodynamic one"));
  PetscFunctionReturn(0);
}

static PetscErrorCode BlocksColumns(ImmixTable t)
{
  PetscFunctionBegin;
  PetscCall(ImmixTableAddColumn(t, "degree", "degree q of the block"));
  PetscCall(ImmixTableAddColumn(t, "ell", "rotational sector (-1: cartesian, unresolved)"));
  PetscCall(ImmixTableAddColumn(t, "hydro", "hydrodynamic rate of the block (- if none), units nu"));
  PetscCall(ImmixTableAddColumn(t, "hydro_mode", "density|momentum|temperature|-"));
  PetscCall(ImmixTableAddColumn(t, "kinetic", "slowest kinetic rate of the block (- if none), units nu"));
  PetscCall(ImmixTableAddColumn(t, "separation", "hydro - kinetic within the block (> 0: hydrodynamic mode slower)"));
  PetscCall(ImmixTableAddColumn(t, "driver", "hydrodynamic field whose gradient drives this flux at Navier-Stokes order (docs/spectrum.md): (1,1) density [D], (2,2) momentum [eta], (3,1) temperature [kappa], (2,0) temperature"));
  PetscCall(ImmixTableAddColumn(t, "sep_driver", "rate(driver) - kinetic: the denominator of the Chapman-Enskog coefficient; <= 0: that coefficient does not exist"));
  PetscCall(ImmixTableAddColumn(t, "sep_hydro_min", "hydro_min - kinetic: separation from the smallest hydrodynamic rate (temperature mode lambda/2)"));
  PetscFunctionReturn(0);
}

static PetscErrorCode MomentsColumns(ImmixTable t)
{
  PetscFunctionBegin;
  PetscCall(ImmixTableAddColumn(t, "degree", "degree 2n of the isotropic moment"));
  PetscCall(ImmixTableAddColumn(t, "M1", "M_n^(1) = int (V/v0)^(2n) f_1 / n, v0^2 = 2T/mbar (inf: no steady value)"));
  PetscCall(ImmixTableAddColumn(t, "M2", "M_n^(2) (inf: no steady value); n = 2: Lambda4 of the hcs command"));
  PetscCall(ImmixTableAddColumn(t, "xi", "largest eigenvalue of L_n (docs/spectrum.md): steady iff < 0 (and all lower degrees steady)"));
  PetscCall(ImmixTableAddColumn(t, "L11", "(L_n)_11: impurity rate (at x1 -> 0 the eigenvalue of the impurity moment)"));
  PetscCall(ImmixTableAddColumn(t, "L22", "(L_n)_22: gas rate"));
  PetscCall(ImmixTableAddColumn(t, "steady", "yes|no"));
  PetscCall(ImmixTableAddColumn(t, "max_degree", "highest degree with steady scaled moments at this point (14: at least)"));
  PetscFunctionReturn(0);
}

/* the slowest hydrodynamic and the fastest kinetic rate of the spectrum (has: whether any) */
typedef struct {
  PetscReal hmin, kmax;
  PetscBool hh, hk;
} Extremes;

static Extremes SpectrumExtremes(PetscInt nm, const ImmixMode m[])
{
  Extremes e = {PETSC_MAX_REAL, -PETSC_MAX_REAL, PETSC_FALSE, PETSC_FALSE};
  for (PetscInt k = 0; k < nm; k++) {
    if (m[k].hydrodynamic) {
      e.hmin = PetscMin(e.hmin, m[k].re);
      e.hh   = PETSC_TRUE;
    } else {
      e.kmax = PetscMax(e.kmax, m[k].re);
      e.hk   = PETSC_TRUE;
    }
  }
  return e;
}

static PetscErrorCode ModeRows(ImmixTable t, const ImmixMixture *mix, const ImmixHCS *h, const ImmixHierarchy *H, PetscInt nm, const ImmixMode m[], Extremes e)
{
  PetscFunctionBegin;
  for (PetscInt k = 0; k < nm; k++) {
    PetscCall(ImmixTableBeginRow(t));
    PetscCall(CommonValues(t, mix, H->lambda, h));
    PetscCall(ImmixTableSetInt(t, "degree", m[k].degree));
    PetscCall(ImmixTableSetInt(t, "ell", m[k].ell));
    PetscCall(ImmixTableSetReal(t, "re", m[k].re));
    PetscCall(ImmixTableSetReal(t, "im", m[k].im));
    PetscCall(ImmixTableSetString(t, "kind", m[k].hydrodynamic ? "hydrodynamic" : "kinetic"));
    PetscCall(ImmixTableSetString(t, "mode", m[k].name));
    PetscCall(ImmixTableSetInt(t, "multiplicity", m[k].multiplicity));
    PetscCall(ImmixTableSetReal(t, "frozen", !strcmp(m[k].name, "temperature") ? H->lambda : m[k].re + 0.5 * m[k].degree * H->lambda));
    if (e.hh) PetscCall(ImmixTableSetReal(t, "hydro_min", e.hmin));
    if (e.hk) PetscCall(ImmixTableSetReal(t, "kinetic_max", e.kmax));
    if (e.hh && e.hk) PetscCall(ImmixTableSetReal(t, "gap", e.hmin - e.kmax));
    PetscCall(ImmixTableEndRow(t));
  }
  PetscFunctionReturn(0);
}

/* the hydrodynamic field a block drives and its rate in the scaled frame (docs/spectrum.md) */
static const char *BlockDriver(const ImmixBlockSummary *b, PetscReal lambda, PetscReal *rate)
{
  *rate = 0;
  if (b->degree == 1 && b->ell == 1) return "density";
  if (b->degree == 2 && b->ell == 2) return *rate = -0.5 * lambda, "momentum";
  if ((b->degree == 3 && b->ell == 1) || (b->degree == 2 && b->ell == 0)) return *rate = 0.5 * lambda, "temperature";
  return "-";
}

static PetscErrorCode BlockRows(ImmixTable t, const ImmixMixture *mix, const ImmixHCS *h, const ImmixHierarchy *H, PetscInt nm, const ImmixMode m[], PetscInt nb, const ImmixBlockSummary b[], Extremes e)
{
  PetscFunctionBegin;
  for (PetscInt k = 0; k < nb; k++) {
    const char *hname = "-", *drv;
    PetscReal   rate;
    for (PetscInt s = 0; s < nm; s++)
      if (m[s].hydrodynamic && m[s].degree == b[k].degree && m[s].ell == b[k].ell) hname = m[s].name;
    PetscCall(ImmixTableBeginRow(t));
    PetscCall(CommonValues(t, mix, H->lambda, h));
    PetscCall(ImmixTableSetInt(t, "degree", b[k].degree));
    PetscCall(ImmixTableSetInt(t, "ell", b[k].ell));
    PetscCall(ImmixTableSetString(t, "hydro_mode", hname));
    if (b[k].has_hydro) PetscCall(ImmixTableSetReal(t, "hydro", b[k].hydro));
    if (b[k].has_kinetic) PetscCall(ImmixTableSetReal(t, "kinetic", b[k].kinetic));
    if (b[k].has_hydro && b[k].has_kinetic) PetscCall(ImmixTableSetReal(t, "separation", b[k].hydro - b[k].kinetic));
    if (e.hh && b[k].has_kinetic) PetscCall(ImmixTableSetReal(t, "sep_hydro_min", e.hmin - b[k].kinetic));
    drv = BlockDriver(&b[k], H->lambda, &rate);
    PetscCall(ImmixTableSetString(t, "driver", drv));
    if (drv[0] != '-' && b[k].has_kinetic) PetscCall(ImmixTableSetReal(t, "sep_driver", rate - b[k].kinetic));
    PetscCall(ImmixTableEndRow(t));
  }
  PetscFunctionReturn(0);
}

static PetscErrorCode HierarchyRows(ImmixTable t, ImmixSpectrum sp, const ImmixMixture *mix, const ImmixHCS *h)
{
  ImmixHierarchy     Hm;
  ImmixSpectrumBasis basis;

  PetscFunctionBegin;
  PetscCall(ImmixSpectrumGetBasis(sp, &basis)); /* monomial: the engine's coefficients, as before */
  if (basis == IMMIX_BASIS_MONOMIAL) PetscCall(ImmixHierarchyComputeMonomial(mix, IMMIX_HIERARCHY_MAXN, &Hm));
  else PetscCall(ImmixHierarchyCompute(mix, IMMIX_HIERARCHY_MAXN, &Hm));
  for (PetscInt n = 1; n <= Hm.nmax; n++) {
    PetscCall(ImmixTableBeginRow(t));
    PetscCall(CommonValues(t, mix, Hm.lambda, h));
    PetscCall(ImmixTableSetInt(t, "degree", 2 * n));
    PetscCall(ImmixTableSetReal(t, "M1", Hm.M[0][n]));
    PetscCall(ImmixTableSetReal(t, "M2", Hm.M[1][n]));
    PetscCall(ImmixTableSetReal(t, "xi", Hm.xi[n]));
    PetscCall(ImmixTableSetReal(t, "L11", Hm.L[n][0][0]));
    PetscCall(ImmixTableSetReal(t, "L22", Hm.L[n][1][1]));
    PetscCall(ImmixTableSetString(t, "steady", n <= Hm.nexist ? "yes" : "no"));
    PetscCall(ImmixTableSetInt(t, "max_degree", 2 * Hm.nexist));
    PetscCall(ImmixTableEndRow(t));
  }
  PetscFunctionReturn(0);
}

static PetscErrorCode AddPoint(ImmixTable t, TableKind kind, ImmixSpectrum sp, const ImmixMixture *mix, const ImmixHCS *h)
{
  const ImmixHierarchy    *H;
  const ImmixMode         *m;
  const ImmixBlockSummary *b;
  PetscInt                 nm, nb;

  PetscFunctionBegin;
  PetscCall(ImmixSpectrumGetHierarchy(sp, &H));
  PetscCall(ImmixSpectrumGetModes(sp, &nm, &m));
  PetscCall(ImmixSpectrumGetBlocks(sp, &nb, &b));
  if (kind == TABLE_MODES) PetscCall(ModeRows(t, mix, h, H, nm, m, SpectrumExtremes(nm, m)));
  else if (kind == TABLE_BLOCKS) PetscCall(BlockRows(t, mix, h, H, nm, m, nb, b, SpectrumExtremes(nm, m)));
  else PetscCall(HierarchyRows(t, sp, mix, h));
  PetscFunctionReturn(0);
}

static PetscErrorCode Run(ImmixSpectrum sp, ImmixTable t)
{
  ImmixMixture          base, mix;
  ImmixSweep            sweep;
  TableKind             kind = TABLE_MODES;
  ImmixSpectrumAssembly asmb;
  char                  out[PETSC_MAX_PATH_LEN], sw[256];
  PetscInt              n, N;
  PetscBool             help;

  PetscFunctionBegin;
  PetscCall(ImmixMixtureSetDefaults(&base));
  PetscCall(ImmixMixtureSetContext(&base, ImmixAppContext()));
  PetscCall(ImmixMixtureSetFromOptions(&base));
  {
    ImmixCollision coll; /* the operator is that of the plain IMM: only a model with its exact spectrum */
    PetscBool      plain;
    PetscCall(ImmixAppCollision("spectrum", IMMIX_COLLISION_CAP_SPECTRUM, "the exact spectrum of the linearised operator (exact moments of every degree)", &coll, &plain));
    PetscCall(ImmixCollisionDestroy(&coll));
  }
  if (base.s != 2) { /* s species: the general table */
    PetscCall(ImmixCommandSpectrumSpecies(&base, sp));
    PetscFunctionReturn(0);
  }
  PetscCall(ImmixSweepSetFromOptions(&sweep));
  PetscCall(ImmixSpectrumSetFromOptions(sp));
  PetscOptionsBegin(PETSC_COMM_WORLD, NULL, "immix spectrum: output", NULL);
  PetscCall(PetscOptionsEnum("-spectrum_table", "Table: modes (one row per eigenvalue), blocks (per-block summary), moments (HCS moments of every degree)", NULL, TableKinds, (PetscEnum)kind, (PetscEnum *)&kind, NULL));
  PetscOptionsEnd();
  PetscCall(ImmixSpectrumSetUp(sp, base.d)); /* EPSSetFromOptions: -eps_* are read here */
  PetscCall(ImmixAppGetOutput(out, sizeof(out)));
  PetscCall(ImmixOptionsCheckUnused());
  PetscCall(ImmixAppHelpOnly(&help));
  if (help) PetscFunctionReturn(0); /* -help: the options are listed, nothing is computed */

  PetscCall(ImmixSpectrumGetDegree(sp, &N));
  PetscCall(ImmixSpectrumGetAssembly(sp, &asmb));
  PetscCall(ImmixAppTableHeader(t, "spectrum", &base));
  PetscCall(ImmixSweepComment(&sweep, sw, sizeof(sw)));
  PetscCall(ImmixTableAddComment(t, "%s", sw));
  PetscCall(ImmixTableAddComment(t, "operator: linearised scaled homogeneous Boltzmann equation about the HCS, moments of degree <= %" PetscInt_FMT " of both species, %s assembly, SLEPc EPS (docs/spectrum.md)", N, ImmixSpectrumAssemblies[asmb]));
  PetscCall(ImmixTableAddComment(t, "scaled frame: moments in units of v0(tau)^q of the reference HCS; hydrodynamic values exactly 0 (densities), -lambda/2 (momentum), lambda/2 (temperature)"));
  if (base.tracer) PetscCall(ImmixTableAddComment(t, "tracer limit: computed at x1 = 0 exactly"));
  PetscCall(CommonColumns(t));
  if (kind == TABLE_MODES) PetscCall(ModesColumns(t));
  else if (kind == TABLE_BLOCKS) PetscCall(BlocksColumns(t));
  else PetscCall(MomentsColumns(t));
  PetscCall(ImmixSweepGetSize(&sweep, &n));
  for (PetscInt k = 0; k < n; k++) {
    ImmixHCS h;
    PetscCall(ImmixSweepGetPoint(&sweep, &base, k, &mix));
    if (mix.tracer) {
      mix.x1 = 0;
      PetscCall(ImmixMixtureSetUp(&mix));
    }
    PetscCall(ImmixHCSCompute(&mix, &h));
    if (kind != TABLE_MOMENTS) PetscCall(ImmixSpectrumCompute(sp, &mix)); /* the moments table needs only the hierarchy */
    PetscCall(AddPoint(t, kind, sp, &mix, &h));
  }
  PetscCall(ImmixTableWrite(t, out));
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixCommandSpectrum(void)
{
  ImmixSpectrum  sp = NULL;
  ImmixTable     t  = NULL;
  PetscErrorCode ierr;

  PetscFunctionBegin;
  ierr = ImmixSpectrumCreate(PETSC_COMM_SELF, &sp);
  if (!ierr) ierr = ImmixTableCreate(&t);
  if (!ierr) ierr = Run(sp, t);
  /* objects are destroyed on every path, also after an error in Run */
  PetscCall(ImmixTableDestroy(&t));
  PetscCall(ImmixSpectrumDestroy(&sp));
  PetscCall(ierr);
  PetscFunctionReturn(0);
}
