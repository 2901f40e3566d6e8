/*
   Spatial modes of the linearised Boltzmann equation about the HCS (include/immix/spatial.h;
   derivation, frame and the Navier-Stokes comparison: docs/spatial.md, "X.n").

   A(k) = A0 + k Sr (X.3) on the moments c^e of degree <= N, both species, restricted to
   one reflection-parity sector.  A0 is the homogeneous operator of docs/spectrum.md
   (S.1-S.2), taken unchanged from ImmixSpectrumCartesianMatrix; only the streaming block
   Sr is new.  The k-independent parts are assembled once per state point; each wave number
   costs one dense copy and one EPSSolve.
*/
#include "../core/immiximpl.h"
#include <immix/spatial.h>
#include <immix/spectrum.h>
#include <immix/dense.h>
#include "eps.h"
#include <immix/options.h>
#include <gsl/gsl_eigen.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include <string.h>

const char *const ImmixSpatialSectors[] = {"longitudinal", "transverse", "full", "ImmixSpatialSector", "IMMIX_SPATIAL_", NULL};
const char *const ImmixSpatialClosures[] = {"zero", "hermite", "ImmixSpatialClosure", "IMMIX_SPATIAL_CLOSURE_", NULL};

/* a PETSc object (PETSCHEADER: communicator, options prefix, references) */
struct _p_ImmixSpatial {
  PETSCHEADER(struct _ImmixNoOps);
  PetscInt           N;
  ImmixSpatialSector sector;
  PetscReal          track_dk;
  /* objects for (d, N, sector) */
  PetscInt           d;     /* 0: not set up */
  PetscInt           s;     /* number of species the objects were set up for */
  PetscInt           csize; /* full Cartesian size 2 C(N+d, d)  */
  Mat                Acart; /* full homogeneous operator A0 (spectrum.c) */
  PetscInt           n;     /* sector size */
  PetscInt          *rows;  /* sector index -> Cartesian row (2 r + i) */
  PetscInt          *scol;  /* streaming: sector column of c_1 c^e (same species), -1 beyond N */
  PetscReal         *ssign; /* X.3: +1 if e_1 odd, -1 if even */
  PetscReal         *S;     /* streaming with the closure, row-major n x n (X.3, X.11) */
  ImmixSpatialClosure closure;
  PetscInt          *sspc;  /* sector index -> species (0-based) */
  PetscInt          *sexp;  /* sector index -> monomial exponents, n x d */
  PetscReal         *A0;    /* n x n, column-major (the layout of MATSEQDENSE) */
  Mat                A;
  EPS                eps;
  PetscReal         *re, *im;
  PetscInt           nconv;
  /* state */
  ImmixMixture       mix;
  ImmixHierarchy     H;
  ImmixTransport     tr;    /* s = 2: the binary module's result                       */
  ImmixTransportSolver mt;   /* s != 2: the s-species transport (created when first needed) */
  ImmixSpatialNSCoefficients ns; /* input of X.7, any s                                   */
  char               ns_note[384];
  PetscBool          have_state, ns_ok;
};

PetscErrorCode ImmixSpatialCreate(MPI_Comm comm, ImmixSpatial *sp)
{
  PetscFunctionBegin;
  PetscValidPointer(sp, 2);
  *sp = NULL;
  PetscCall(ImmixInitializePackage());
  PetscCall(PetscHeaderCreate(*sp, IMMIX_SPATIAL_CLASSID, "ImmixSpatial", "immix spatial: linearised Boltzmann operator about the HCS with streaming", "ImmixSpatial", comm, ImmixSpatialDestroy, NULL));
  (*sp)->N        = 4;
  (*sp)->sector   = IMMIX_SPATIAL_LONGITUDINAL;
  (*sp)->track_dk = 0.01;
  PetscFunctionReturn(0);
}

static PetscErrorCode DestroyObjects(ImmixSpatial sp)
{
  PetscFunctionBegin;
  PetscCall(MatDestroy(&sp->Acart));
  PetscCall(MatDestroy(&sp->A));
  PetscCall(EPSDestroy(&sp->eps));
  PetscCall(PetscFree(sp->rows));
  PetscCall(PetscFree(sp->scol));
  PetscCall(PetscFree(sp->ssign));
  PetscCall(PetscFree(sp->sspc));
  PetscCall(PetscFree(sp->S));
  PetscCall(PetscFree(sp->sexp));
  PetscCall(PetscFree(sp->A0));
  PetscCall(PetscFree(sp->re));
  PetscCall(PetscFree(sp->im));
  sp->d          = 0;
  sp->n          = 0;
  sp->have_state = PETSC_FALSE;
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixSpatialDestroy(ImmixSpatial *sp)
{
  PetscFunctionBegin;
  ImmixObjectDereference(sp, IMMIX_SPATIAL_CLASSID);
  PetscCall(DestroyObjects(*sp));
  PetscCall(ImmixTransportSolverDestroy(&(*sp)->mt));
  PetscCall(PetscHeaderDestroy(sp));
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixSpatialSetDegree(ImmixSpatial sp, PetscInt N)
{
  PetscFunctionBegin;
  PetscCheck(N >= 1 && N <= IMMIX_SPECTRUM_MONOMIAL_MAXDEGREE - 1, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "spatial: degree N = %" PetscInt_FMT " outside [1, %d]", N, IMMIX_SPECTRUM_MONOMIAL_MAXDEGREE - 1);
  if (N != sp->N) PetscCall(DestroyObjects(sp));
  sp->N = N;
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixSpatialGetDegree(ImmixSpatial sp, PetscInt *N)
{
  PetscFunctionBegin;
  *N = sp->N;
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixSpatialSetSector(ImmixSpatial sp, ImmixSpatialSector s)
{
  PetscFunctionBegin;
  if (s != sp->sector) PetscCall(DestroyObjects(sp));
  sp->sector = s;
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixSpatialGetSector(ImmixSpatial sp, ImmixSpatialSector *s)
{
  PetscFunctionBegin;
  *s = sp->sector;
  PetscFunctionReturn(0);
}

/*@
   ImmixSpatialSetClosure - how the hierarchy of degree N closes the streaming term, which
   couples degree N to N + 1

   Not collective

   Input Parameters:
+  sp - the spatial-modes object
-  c - IMMIX_SPATIAL_CLOSURE_ZERO (moments of degree N + 1 set to zero; the default and the
       eigenvalues of immix spatial) or the Hermite (Grad) closure (docs/spatial.md X.11; the
       Boltzmann initial-value response uses it)

   Options Database Key:
.  -spatial_closure zero|hermite

.seealso: ImmixSpatialGetClosure(), ImmixSpatialSetDegree(), ImmixSpatialEvolve()
@*/
PetscErrorCode ImmixSpatialSetClosure(ImmixSpatial sp, ImmixSpatialClosure c)
{
  PetscFunctionBegin;
  if (c != sp->closure) sp->have_state = PETSC_FALSE; /* the streaming matrix is rebuilt by ImmixSpatialSetState */
  sp->closure = c;
  PetscFunctionReturn(0);
}

/*@
   ImmixSpatialGetClosure - the closure of the hierarchy (ImmixSpatialSetClosure())

   Not collective

   Input Parameter:
.  sp - the spatial-modes object

   Output Parameter:
.  c - the closure

.seealso: ImmixSpatialSetClosure()
@*/
PetscErrorCode ImmixSpatialGetClosure(ImmixSpatial sp, ImmixSpatialClosure *c)
{
  PetscFunctionBegin;
  *c = sp->closure;
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixSpatialSetTrackStep(ImmixSpatial sp, PetscReal dk)
{
  PetscFunctionBegin;
  PetscCheck(dk > 0, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "spatial: track step must be > 0");
  sp->track_dk = dk;
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixSpatialSetFromOptions(ImmixSpatial sp)
{
  PetscInt           N  = sp->N;
  ImmixSpatialSector s  = sp->sector;
  PetscReal          dk = sp->track_dk;
  ImmixSpatialClosure cl = sp->closure;

  PetscFunctionBegin;
  PetscValidHeaderSpecific(sp, IMMIX_SPATIAL_CLASSID, 1);
  PetscOptionsBegin(PetscObjectComm((PetscObject)sp), NULL, "immix spatial: linearised Boltzmann operator about the HCS with streaming, A(k) = A0 - i k S", NULL);
  PetscCall(ImmixOptionsIntMacro("-spatial_degree", "Truncation: moments of degree <= N (both species); the streaming term couples degree N to N + 1, which is dropped", 1, IMMIX_SPECTRUM_MONOMIAL_MAXDEGREE - 1, &N, NULL));
  PetscCall(PetscOptionsEnum("-spatial_sector", "Reflection-parity sector (k along axis 1): longitudinal (transverse exponents even), transverse (e_2 odd: shear), full", "ImmixSpatialSetSector", ImmixSpatialSectors, (PetscEnum)s, (PetscEnum *)&s, NULL));
  PetscCall(PetscOptionsEnum("-spatial_closure", "Closure of the streaming term at degree N: zero (moments of degree N + 1 set to zero) or hermite (their Hermite part of degree N + 1 about each species' Maxwellian set to zero, X.11)", "ImmixSpatialSetClosure", ImmixSpatialClosures, (PetscEnum)cl, (PetscEnum *)&cl, NULL));
  PetscCall(ImmixOptionsRealMacro("-spatial_track_dk", "Largest k step of the continuation that follows the hydrodynamic modes from k = 0", 0, PETSC_TRUE, 1, &dk, NULL));
  PetscOptionsEnd();
  PetscCall(ImmixSpatialSetDegree(sp, N));
  PetscCall(ImmixSpatialSetSector(sp, s));
  PetscCall(ImmixSpatialSetTrackStep(sp, dk));
  PetscCall(ImmixSpatialSetClosure(sp, cl));
  PetscFunctionReturn(0);
}

/* does the monomial e belong to the sector? (reflection parities of c_2 .. c_d) */
static PetscBool InSector(ImmixSpatialSector s, PetscInt d, const PetscInt e[])
{
  if (s == IMMIX_SPATIAL_FULL) return PETSC_TRUE;
  for (PetscInt j = 1; j < d; j++) {
    PetscBool odd = (PetscBool)(e[j] % 2);
    if (j == 1 && s == IMMIX_SPATIAL_TRANSVERSE) {
      if (!odd) return PETSC_FALSE;
    } else if (odd) return PETSC_FALSE;
  }
  return PETSC_TRUE;
}

/* objects for (d, N, sector): sector basis, streaming map (X.3), Mat, EPS */
static PetscErrorCode SetUpObjects(ImmixSpatial sp, PetscInt d, PetscInt s)
{
  PetscInt *exps, nmono, cnt = 0;

  PetscFunctionBegin;
  if (sp->d == d && sp->s == s) PetscFunctionReturn(0);
  PetscCall(DestroyObjects(sp));
  sp->s = s;
  PetscCheck(d >= 1 && d <= IMMIX_MAXD, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "spatial: d = %" PetscInt_FMT " outside [1, %d]", d, IMMIX_MAXD);
  PetscCheck(sp->sector != IMMIX_SPATIAL_TRANSVERSE || d >= 2, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "spatial: the transverse sector needs d >= 2");
  PetscCall(ImmixSpectrumCartesianSize(s, d, sp->N, &sp->csize));
  nmono = sp->csize / s;
  PetscCall(PetscMalloc1(nmono * d, &exps));
  PetscCall(ImmixSpectrumCartesianMonomials(d, sp->N, exps));
  PetscCall(PetscMalloc1(sp->csize, &sp->rows));
  for (PetscInt r = 0; r < nmono; r++)
    if (InSector(sp->sector, d, &exps[r * d]))
      for (PetscInt i = 0; i < s; i++) sp->rows[cnt++] = s * r + i;
  sp->n = cnt;
  PetscCall(PetscMalloc1(sp->n, &sp->scol));
  PetscCall(PetscMalloc1(sp->n, &sp->ssign));
  PetscCall(PetscMalloc1(sp->n, &sp->sspc));
  PetscCall(PetscMalloc1(sp->n * d, &sp->sexp));
  for (PetscInt a = 0; a < sp->n; a++) {
    PetscInt        r = sp->rows[a] / s, i = sp->rows[a] % s, q = 0;
    const PetscInt *e = &exps[r * d];
    sp->sspc[a] = i;
    for (PetscInt j = 0; j < d; j++) sp->sexp[a * d + j] = e[j];
    for (PetscInt j = 0; j < d; j++) q += e[j];
    sp->scol[a]  = -1;
    sp->ssign[a] = (e[0] % 2) ? 1.0 : -1.0;
    if (q == sp->N) continue; /* c_1 c^e has degree N + 1: truncated */
    for (PetscInt b = 0; b < sp->n; b++) {
      PetscInt        rb = sp->rows[b] / s, ib = sp->rows[b] % s;
      const PetscInt *f  = &exps[rb * d];
      PetscBool       eq = (PetscBool)(ib == i && f[0] == e[0] + 1);
      for (PetscInt j = 1; j < d && eq; j++) eq = (PetscBool)(f[j] == e[j]);
      if (eq) {
        sp->scol[a] = b;
        break;
      }
    }
    PetscCheck(sp->scol[a] >= 0, PETSC_COMM_SELF, PETSC_ERR_PLIB, "streaming target not in the sector");
  }
  PetscCall(PetscFree(exps));
  PetscCall(PetscMalloc1(sp->n * sp->n, &sp->A0));
  PetscCall(PetscMalloc1(sp->n * sp->n, &sp->S));
  PetscCall(PetscMalloc1(sp->n, &sp->re));
  PetscCall(PetscMalloc1(sp->n, &sp->im));
  PetscCall(MatCreateSeqDense(PETSC_COMM_SELF, sp->csize, sp->csize, NULL, &sp->Acart));
  PetscCall(MatCreateSeqDense(PETSC_COMM_SELF, sp->n, sp->n, NULL, &sp->A));
  PetscCall(MatAssemblyBegin(sp->A, MAT_FINAL_ASSEMBLY));
  PetscCall(MatAssemblyEnd(sp->A, MAT_FINAL_ASSEMBLY));
  PetscCall(ImmixEPSCreateDense(sp->A, sp->n, &sp->eps));
  sp->d = d;
  PetscFunctionReturn(0);
}

/* the input of X.7 (docs/spatial.md sect. 3): s = 2 from the binary transport module, whose
   statuses and pole flags decide availability as before; s != 2 from ImmixTransportSolver
   (statuses of M.15); zeta_U from T.10.5 or M.20 */
static PetscErrorCode SetNavierStokes(ImmixSpatial sp, const ImmixMixture *mix)
{
  PetscFunctionBegin;
  sp->ns_note[0] = 0;
  if (mix->s == 2) {
    PetscCall(ImmixTransportComputeDirect(mix, IMMIX_CUMULANT_EXACT, &sp->tr));
    sp->ns_ok = (PetscBool)(sp->tr.mass_status == IMMIX_COEF_OK && sp->tr.visc_status == IMMIX_COEF_OK && sp->tr.heat_status == IMMIX_COEF_OK);
    PetscCall(PetscStrncpy(sp->ns_note, sp->tr.note, sizeof(sp->ns_note)));
    if (sp->ns_ok) {
      ImmixHCS  h;
      PetscReal zetaU, varpi[2];
      PetscCall(ImmixHCSCompute(mix, &h));
      PetscCall(ImmixTransportFirstOrderCooling(mix, &h, &zetaU, varpi));
      PetscCall(ImmixSpatialNSFromBinary(mix, &sp->tr, zetaU, &sp->ns));
    }
  } else {
    ImmixMultiCoefficients c;
    ImmixMultiHCS          h;
    ImmixMultiHCSDerivs    der;
    PetscReal              zetaU, delta[IMMIX_MAXS];
    if (!sp->mt) {
      PetscCall(ImmixTransportSolverCreate(PETSC_COMM_SELF, &sp->mt));
      PetscCall(ImmixTransportSolverSetCumulant(sp->mt, IMMIX_CUMULANT_EXACT));
    }
    PetscCall(ImmixTransportSolverSolve(sp->mt, mix));
    PetscCall(ImmixTransportSolverGetCoefficients(sp->mt, &c));
    PetscCall(ImmixTransportSolverGetHCS(sp->mt, &h));
    sp->ns_ok = (PetscBool)(c.mass_status == IMMIX_COEF_OK && c.visc_status == IMMIX_COEF_OK && c.heat_status == IMMIX_COEF_OK);
    PetscCall(PetscStrncpy(sp->ns_note, c.note, sizeof(sp->ns_note)));
    if (sp->ns_ok) {
      PetscCall(ImmixMultiHCSDerivatives(mix, &h, IMMIX_CUMULANT_EXACT, &der));
      PetscCall(ImmixMultiFirstOrderCooling(mix, &h, &zetaU, delta));
      PetscCall(ImmixSpatialNSFromMulti(mix, &c, &der, zetaU, &sp->ns));
    }
  }
  PetscFunctionReturn(0);
}

static PetscErrorCode IndexOf(ImmixSpatial sp, PetscInt species, const PetscInt e[], PetscInt *a)
{
  PetscFunctionBegin;
  *a = -1;
  for (PetscInt b = 0; b < sp->n && *a < 0; b++) {
    PetscBool eq = (PetscBool)(sp->sspc[b] == species);
    for (PetscInt j = 0; j < sp->d && eq; j++) eq = (PetscBool)(sp->sexp[b * sp->d + j] == e[j]);
    if (eq) *a = b;
  }
  PetscFunctionReturn(0);
}

/* coefficient of sigma^(2m) c^(n-2m) in sigma^n He_n(c/sigma) (probabilists' Hermite):
   (-1)^m n!/(m! 2^m (n-2m)!) */
static PetscReal HermiteCoefficient(PetscInt n, PetscInt m)
{
  PetscReal v = (m % 2) ? -1 : 1;
  for (PetscInt t = n - 2 * m + 1; t <= n; t++) v *= t;
  for (PetscInt t = 1; t <= m; t++) v /= 2.0 * t;
  return v;
}

/* the streaming matrix Sr of X.3 with the closure of the rows of degree N (X.11): the
   dropped moment delta m_i[c^E], E = e + e_1 of degree N + 1, is zero (closure zero) or, with
   the Hermite part of degree N + 1 about species i's Maxwellian (variance sigma_i^2 =
   <c_j^2>_i = M_1^(i)/(d x_i) per component; the gas temperature mbar/(2 m_i) at x_i = 0) set
   to zero, delta m_i[c^E] = sum_{m != 0, 2m <= E} -prod_j h(E_j, m_j) sigma_i^(2|m|)
   delta m_i[c^(E - 2m)] (closure hermite; degrees N - 1, N - 3, ...: Grad's closure) */
static PetscErrorCode BuildStreaming(ImmixSpatial sp)
{
  const PetscInt n = sp->n, d = sp->d;

  PetscFunctionBegin;
  for (PetscInt t = 0; t < n * n; t++) sp->S[t] = 0;
  for (PetscInt a = 0; a < n; a++) {
    const PetscInt  i = sp->sspc[a], *e = &sp->sexp[a * d];
    PetscInt        E[IMMIX_MAXD], m[IMMIX_MAXD] = {0}, f[IMMIX_MAXD];
    PetscReal       s2;
    if (sp->scol[a] >= 0) {
      sp->S[a * n + sp->scol[a]] = sp->ssign[a];
      continue;
    }
    if (sp->closure == IMMIX_SPATIAL_CLOSURE_ZERO) continue;
    s2 = sp->mix.x[i] > 0 ? sp->H.M[i][1] / (d * sp->mix.x[i]) : sp->mix.mbar / (2 * sp->mix.m[i]);
    for (PetscInt j = 0; j < d; j++) E[j] = e[j] + (j == 0);
    for (;;) { /* every m with 0 <= 2 m_j <= E_j, m != 0 */
      PetscInt j = 0, mm = 0, b;
      while (j < d && 2 * (m[j] + 1) > E[j]) m[j++] = 0;
      if (j == d) break;
      m[j]++;
      {
        PetscReal c = -1;
        for (PetscInt l = 0; l < d; l++) c *= HermiteCoefficient(E[l], m[l]), mm += m[l], f[l] = E[l] - 2 * m[l];
        c *= PetscPowRealInt(s2, mm);
        PetscCall(IndexOf(sp, i, f, &b));
        PetscCheck(b >= 0, PETSC_COMM_SELF, PETSC_ERR_PLIB, "spatial: Hermite closure term not in the sector");
        sp->S[a * n + b] += sp->ssign[a] * c;
      }
    }
  }
  PetscFunctionReturn(0);
}

/* the HCS moments of the hierarchy of degree N (the monomial engine's route, degree <= N) */
static PetscErrorCode SpatialHierarchy(const ImmixMixture *mix, PetscInt N, ImmixHierarchy *H)
{
  PetscFunctionBegin;
  PetscCall(ImmixHierarchyComputeMonomial(mix, PetscMin(IMMIX_HIERARCHY_MAXN, PetscMax(1, N / 2)), H));
  PetscFunctionReturn(0);
}

/*@C
   ImmixSpatialExists - whether the moment hierarchy of degree N exists for a mixture: its
   matrix needs the steady HCS moments up to degree N (even part), which diverge beyond
   degree 2 in the ordered phase and near mu+- (docs/spectrum.md sect. 1)

   Output: exists - PETSC_TRUE if ImmixSpatialSetState() can build A(k) at degree N;
           steady - highest degree with steady HCS moments (may be NULL)
@*/
PetscErrorCode ImmixSpatialExists(const ImmixMixture *mix, PetscInt N, PetscBool *exists, PetscInt *steady)
{
  ImmixHierarchy H;

  PetscFunctionBegin;
  PetscCheck(N >= 1 && N <= IMMIX_SPECTRUM_MONOMIAL_MAXDEGREE - 1, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "spatial: degree N = %" PetscInt_FMT " outside [1, %d]", N, IMMIX_SPECTRUM_MONOMIAL_MAXDEGREE - 1);
  PetscCall(SpatialHierarchy(mix, N, &H));
  *exists = (PetscBool)(N / 2 <= H.nexist);
  if (steady) *steady = 2 * H.nexist;
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixSpatialSetState(ImmixSpatial sp, const ImmixMixture *mix)
{
  const PetscScalar *a;

  PetscFunctionBegin;
  PetscCall(SetUpObjects(sp, mix->d, mix->s));
  sp->mix = *mix;
  /* the whole matrix comes from the monomial engine (degree <= 15): so do the HCS moments */
  PetscCall(SpatialHierarchy(mix, sp->N, &sp->H));
  PetscCheck(sp->N / 2 <= sp->H.nexist, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "spatial: the moment hierarchy of degree %" PetscInt_FMT " does not exist for this mixture: it needs steady HCS moments of degree %" PetscInt_FMT ", and they are steady only up to degree %" PetscInt_FMT " here (ordered phase or near mu+-, docs/spectrum.md sect. 1); lower -spatial_degree to %" PetscInt_FMT " or less", sp->N, 2 * (sp->N / 2), 2 * sp->H.nexist, 2 * sp->H.nexist + 1);
  /* A0 exactly as the homogeneous spectrum defines it (S.1-S.2) */
  PetscCall(ImmixSpectrumCartesianMatrix(mix, &sp->H, sp->N, sp->Acart, NULL));
  PetscCall(MatDenseGetArrayRead(sp->Acart, &a));
  for (PetscInt c = 0; c < sp->n; c++)
    for (PetscInt r = 0; r < sp->n; r++) sp->A0[c * sp->n + r] = PetscRealPart(a[sp->rows[c] * sp->csize + sp->rows[r]]);
  PetscCall(MatDenseRestoreArrayRead(sp->Acart, &a));
  PetscCall(BuildStreaming(sp));
  /* Navier-Stokes coefficients with the exact HCS fourth moments (the Boltzmann operator
     uses the exact HCS moments; docs/spatial.md, "Navier-Stokes") */
  PetscCall(SetNavierStokes(sp, mix));
  sp->have_state = PETSC_TRUE;
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixSpatialGetSize(ImmixSpatial sp, PetscInt *n)
{
  PetscFunctionBegin;
  *n = sp->n;
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixSpatialGetHierarchy(ImmixSpatial sp, const ImmixHierarchy **H)
{
  PetscFunctionBegin;
  PetscCheck(sp->have_state, PETSC_COMM_SELF, PETSC_ERR_ORDER, "ImmixSpatialSetState first");
  *H = &sp->H;
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixSpatialGetTransport(ImmixSpatial sp, const ImmixTransport **tr, PetscBool *ok)
{
  PetscFunctionBegin;
  PetscCheck(sp->have_state, PETSC_COMM_SELF, PETSC_ERR_ORDER, "ImmixSpatialSetState first");
  PetscCheck(sp->s == 2, PETSC_COMM_SELF, PETSC_ERR_ARG_WRONGSTATE, "spatial: the binary transport result exists for 2 species only (this state has %" PetscInt_FMT "); ImmixSpatialGetNavierStokes gives the coefficients for any s", sp->s);
  *tr = &sp->tr;
  if (ok) *ok = sp->ns_ok;
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixSpatialGetNavierStokes(ImmixSpatial sp, const ImmixSpatialNSCoefficients **ns, PetscBool *ok, const char **note)
{
  PetscFunctionBegin;
  PetscCheck(sp->have_state, PETSC_COMM_SELF, PETSC_ERR_ORDER, "ImmixSpatialSetState first");
  *ns = &sp->ns;
  if (ok) *ok = sp->ns_ok;
  if (note) *note = sp->ns_note;
  PetscFunctionReturn(0);
}

/* entry (r, c) of A(k) = A0 + k Sr (X.3) in the sector basis */
static inline PetscReal Entry(ImmixSpatial sp, PetscReal k, PetscInt r, PetscInt c)
{
  return sp->A0[c * sp->n + r] + k * sp->S[r * sp->n + c];
}

PetscErrorCode ImmixSpatialSolve(ImmixSpatial sp, PetscReal k, PetscInt *n, const PetscReal **re, const PetscReal **im)
{
  PetscScalar *a;

  PetscFunctionBegin;
  PetscValidHeaderSpecific(sp, IMMIX_SPATIAL_CLASSID, 1);
  PetscCheck(sp->have_state, PETSC_COMM_SELF, PETSC_ERR_ORDER, "ImmixSpatialSetState first");
  PetscCall(PetscLogEventBegin(IMMIX_SPATIAL_Solve, sp, 0, 0, 0));
  PetscCall(MatDenseGetArrayWrite(sp->A, &a));
  for (PetscInt c = 0; c < sp->n; c++)
    for (PetscInt r = 0; r < sp->n; r++) a[c * sp->n + r] = Entry(sp, k, r, c);
  PetscCall(MatDenseRestoreArrayWrite(sp->A, &a));
  PetscCall(MatAssemblyBegin(sp->A, MAT_FINAL_ASSEMBLY));
  PetscCall(MatAssemblyEnd(sp->A, MAT_FINAL_ASSEMBLY));
  PetscCall(EPSSetOperators(sp->eps, sp->A, NULL));
  PetscCall(EPSSolve(sp->eps));
  PetscCall(EPSGetConverged(sp->eps, &sp->nconv));
  for (PetscInt t = 0; t < PetscMin(sp->nconv, sp->n); t++) {
    PetscScalar kr, ki;
    PetscCall(EPSGetEigenvalue(sp->eps, t, &kr, &ki));
#if defined(PETSC_USE_COMPLEX)
    sp->re[t] = PetscRealPart(kr);
    sp->im[t] = PetscImaginaryPart(kr);
#else
    sp->re[t] = kr;
    sp->im[t] = ki;
#endif
  }
  PetscCall(PetscLogEventEnd(IMMIX_SPATIAL_Solve, sp, 0, 0, 0));
  *n  = PetscMin(sp->nconv, sp->n);
  *re = sp->re;
  *im = sp->im;
  PetscFunctionReturn(0);
}

/* ---- the hierarchy as a linear system: basis, matrix, initial vectors, evolution ---- */
/*@C
   ImmixSpatialGetBasis - the basis of the sector: index a = 0..n-1 holds the moment of species
   species[a] (0-based) of the monomial c^e, e = exps[a*d .. a*d+d-1] (c_1 along k), in the
   real form of X.3: y_a = delta m_i[c^e] for e_1 even, i delta m_i[c^e] for e_1 odd, with
   delta m_i[psi] = (1/n) int dv psi(V/v0) delta f_i (per unit total density, docs/spatial.md)

   Output: n - sector size; species, exps - arrays owned by the object (valid until the degree,
           sector, d or s change)

   Errors: PETSC_ERR_ORDER before ImmixSpatialSetState()
@*/
PetscErrorCode ImmixSpatialGetBasis(ImmixSpatial sp, PetscInt *n, const PetscInt **species, const PetscInt **exps)
{
  PetscFunctionBegin;
  PetscCheck(sp->have_state, PETSC_COMM_SELF, PETSC_ERR_ORDER, "ImmixSpatialSetState first");
  *n = sp->n;
  if (species) *species = sp->sspc;
  if (exps) *exps = sp->sexp;
  PetscFunctionReturn(0);
}

/*@C
   ImmixSpatialGetIndex - the sector index of the moment delta m_i[c^e]

   Output: a - its index in the basis of ImmixSpatialGetBasis(); -1 if the monomial is not in
           the sector or above the degree
@*/
PetscErrorCode ImmixSpatialGetIndex(ImmixSpatial sp, PetscInt species, const PetscInt e[], PetscInt *a)
{
  PetscFunctionBegin;
  PetscCheck(sp->have_state, PETSC_COMM_SELF, PETSC_ERR_ORDER, "ImmixSpatialSetState first");
  PetscCall(IndexOf(sp, species, e, a));
  PetscFunctionReturn(0);
}

/*@C
   ImmixSpatialGetMatrix - the hierarchy matrix A(k) = A0 + k Sr of X.3 at wave number k l in
   the basis of ImmixSpatialGetBasis() (the matrix ImmixSpatialSolve() diagonalises)

   Output: A[] - row-major n x n (n of ImmixSpatialGetSize()), caller's storage
@*/
PetscErrorCode ImmixSpatialGetMatrix(ImmixSpatial sp, PetscReal k, PetscReal A[])
{
  PetscFunctionBegin;
  PetscCheck(sp->have_state, PETSC_COMM_SELF, PETSC_ERR_ORDER, "ImmixSpatialSetState first");
  for (PetscInt r = 0; r < sp->n; r++)
    for (PetscInt c = 0; c < sp->n; c++) A[r * sp->n + c] = Entry(sp, k, r, c);
  PetscFunctionReturn(0);
}

/*@C
   ImmixSpatialInitialVector - the moment vector of a deformation of the HCS (X.10):
     delta f_i = [dn_i + dT_i (-(d/2) - (1/2) c.grad_c) - sum_j u_j d/dc_j] f_i^HCS,
   i.e. each species' HCS distribution with its density changed by dn_i = delta n_i/n_i, its
   velocities scaled by sqrt(1 + dT_i) (delta T_i/T_i = dT_i at fixed n_i) and shifted by u
   (units v0), all with the same spatial profile; moments
     delta m_i[c^e] = (dn_i + (q/2) dT_i) M_i[c^e] + sum_j u_j e_j M_i[c^(e - e_j)],  q = |e|,
   with the HCS moments M_i of ImmixHierarchyCartesianMoment().  u[0] (along k) is W = i u_1/v0
   of X.7: the real form X.3 carries the factor i on the moments odd in c_1

   Input: p - the deformation (dn, dT per species, u[d]); components outside the sector are
          refused (dn, dT, u[0]: longitudinal; u[1]: transverse; u[j >= 2]: full only)
   Output: y[] - n entries in the basis of ImmixSpatialGetBasis()
@*/
PetscErrorCode ImmixSpatialInitialVector(ImmixSpatial sp, const ImmixSpatialPerturbation *p, PetscReal y[])
{
  const PetscInt d = sp->d;
  PetscBool      lon = PETSC_FALSE, tra = PETSC_FALSE, oth = PETSC_FALSE;

  PetscFunctionBegin;
  PetscCheck(sp->have_state, PETSC_COMM_SELF, PETSC_ERR_ORDER, "ImmixSpatialSetState first");
  for (PetscInt i = 0; i < sp->s; i++) lon = (PetscBool)(lon || p->dn[i] != 0 || p->dT[i] != 0);
  lon = (PetscBool)(lon || p->u[0] != 0);
  if (d >= 2) tra = (PetscBool)(p->u[1] != 0);
  for (PetscInt j = 2; j < d; j++) oth = (PetscBool)(oth || p->u[j] != 0);
  PetscCheck(sp->sector == IMMIX_SPATIAL_FULL || ((!lon || sp->sector == IMMIX_SPATIAL_LONGITUDINAL) && (!tra || sp->sector == IMMIX_SPATIAL_TRANSVERSE) && !oth), PETSC_COMM_SELF, PETSC_ERR_ARG_WRONG, "spatial: the perturbation has components outside the %s sector (density/temperature/u_1: longitudinal, u_2: transverse, u_3..: full)", ImmixSpatialSectors[sp->sector]);
  for (PetscInt a = 0; a < sp->n; a++) {
    const PetscInt  i = sp->sspc[a], *e = &sp->sexp[a * d];
    PetscInt        q = 0, f[IMMIX_MAXD];
    PetscReal       M, v;
    for (PetscInt j = 0; j < d; j++) q += e[j], f[j] = e[j];
    PetscCall(ImmixHierarchyCartesianMoment(&sp->H, d, i, e, &M));
    v = (p->dn[i] + 0.5 * q * p->dT[i]) * M;
    for (PetscInt j = 0; j < d; j++) {
      if (!e[j] || p->u[j] == 0) continue;
      f[j]--;
      PetscCall(ImmixHierarchyCartesianMoment(&sp->H, d, i, f, &M));
      f[j]++;
      v += p->u[j] * e[j] * M;
    }
    y[a] = v;
  }
  PetscFunctionReturn(0);
}

/* ---- evolution of d y/d tau = A y ---- */
typedef struct {
  PetscInt         n;
  const PetscReal *A;
} Linear;

static int LinearRhs(double t, const double y[], double f[], void *ctx)
{
  const Linear *l = (const Linear *)ctx;
  (void)t;
  for (PetscInt r = 0; r < l->n; r++) {
    double v = 0;
    for (PetscInt c = 0; c < l->n; c++) v += l->A[r * l->n + c] * y[c];
    f[r] = v;
  }
  return GSL_SUCCESS;
}

const char *const ImmixSpatialPropagators[] = {"expm", "ode", "ImmixSpatialPropagator", "IMMIX_SPATIAL_", NULL};

/*@C
   ImmixSpatialEvolve - the solution y(tau) = exp(A(k) tau) y0 of the truncated hierarchy
   (X.1, real form X.3) at the times t[]

   Input: k - wave number k l; prop - IMMIX_SPATIAL_EXPM (matrix exponential ImmixDenseExpm,
          Pade scaling and squaring, one per distinct time step, applied step by step) or
          IMMIX_SPATIAL_ODE (GSL rk8pd, relative tolerance 1e-12, absolute 1e-14 of max|y0|);
          y0[n]; nt, t[] - times, >= 0 and increasing
   Output: Y[] - nt x n, row i = y(t[i])

   Errors: PETSC_ERR_ARG_OUTOFRANGE for negative or decreasing times; PETSC_ERR_LIB if the ODE
   driver fails
@*/
PetscErrorCode ImmixSpatialEvolve(ImmixSpatial sp, PetscReal k, ImmixSpatialPropagator prop, const PetscReal y0[], PetscInt nt, const PetscReal t[], PetscReal Y[])
{
  const PetscInt n = sp->n;
  PetscReal     *A, *y, *E = NULL, *W = NULL, tc = 0, hprev = -1, ymax = 0;

  PetscFunctionBegin;
  PetscCheck(sp->have_state, PETSC_COMM_SELF, PETSC_ERR_ORDER, "ImmixSpatialSetState first");
  for (PetscInt i = 0; i < nt; i++) PetscCheck(t[i] >= 0 && (i == 0 || t[i] >= t[i - 1]), PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "spatial: times must be >= 0 and increasing (t[%" PetscInt_FMT "] = %g)", i, (double)t[i]);
  PetscCall(PetscMalloc2(n * n, &A, n, &y));
  PetscCall(ImmixSpatialGetMatrix(sp, k, A));
  for (PetscInt r = 0; r < n; r++) y[r] = y0[r], ymax = PetscMax(ymax, PetscAbsReal(y0[r]));
  if (prop == IMMIX_SPATIAL_EXPM) {
    PetscCall(PetscMalloc2(n * n, &E, n, &W));
    for (PetscInt i = 0; i < nt; i++) {
      const PetscReal h = t[i] - tc;
      if (h > 0) {
        if (PetscAbsReal(h - hprev) > 1e-13 * h) { /* equal steps: one exponential */
          PetscCall(ImmixDenseExpm(n, A, h, E));
          hprev = h;
        }
        for (PetscInt r = 0; r < n; r++) {
          PetscReal v = 0;
          for (PetscInt c = 0; c < n; c++) v += E[r * n + c] * y[c];
          W[r] = v;
        }
        for (PetscInt r = 0; r < n; r++) y[r] = W[r];
        tc = t[i];
      }
      for (PetscInt r = 0; r < n; r++) Y[i * n + r] = y[r];
    }
    PetscCall(PetscFree2(E, W));
  } else {
    Linear             lin = {n, A};
    gsl_odeiv2_system  sys = {LinearRhs, NULL, (size_t)n, &lin};
    gsl_odeiv2_driver *drv = gsl_odeiv2_driver_alloc_y_new(&sys, gsl_odeiv2_step_rk8pd, 1e-3, 1e-14 * (ymax > 0 ? ymax : 1), 1e-12);
    int                st  = GSL_SUCCESS;
    double             tt  = 0;
    PetscCheck(drv, PETSC_COMM_SELF, PETSC_ERR_MEM, "spatial: no GSL ODE driver");
    for (PetscInt i = 0; i < nt && st == GSL_SUCCESS; i++) {
      if (t[i] > tt) st = gsl_odeiv2_driver_apply(drv, &tt, t[i], y);
      for (PetscInt r = 0; r < n; r++) Y[i * n + r] = y[r];
    }
    gsl_odeiv2_driver_free(drv);
    if (st != GSL_SUCCESS) PetscCall(PetscFree2(A, y));
    PetscCheck(st == GSL_SUCCESS, PETSC_COMM_SELF, PETSC_ERR_LIB, "spatial: GSL's ODE driver failed (%s) at k l = %g", gsl_strerror(st), (double)k);
  }
  PetscCall(PetscFree2(A, y));
  PetscFunctionReturn(0);
}

/* ---- Navier-Stokes (X.7) ---- */
PetscErrorCode ImmixSpatialNSFromMulti(const ImmixMixture *mix, const ImmixMultiCoefficients *c, const ImmixMultiHCSDerivs *der, PetscReal zetaU, ImmixSpatialNSCoefficients *ns)
{
  const PetscInt s = mix->s;

  PetscFunctionBegin;
  PetscCheck(c->s == s && der->s == s, PETSC_COMM_SELF, PETSC_ERR_ARG_INCOMP, "spatial: transport of %" PetscInt_FMT " species for a mixture of %" PetscInt_FMT, c->s, s);
  PetscCall(PetscMemzero(ns, sizeof(*ns)));
  ns->s      = s;
  ns->lambda = c->lambda;
  ns->zetaU  = zetaU;
  ns->eta    = c->eta;
  ns->L      = c->L;
  ns->kappa  = c->kappa;
  for (PetscInt i = 0; i < s; i++) {
    ns->Dp[i] = c->Dp[i];
    ns->DT[i] = c->DT[i];
    for (PetscInt j = 0; j < s - 1; j++) ns->D[i][j] = c->D[i][j];
  }
  for (PetscInt j = 0; j < s - 1; j++) {
    ns->Dpp[j]     = c->Dpp[j];
    ns->dlambda[j] = der->dlambda[j];
  }
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixSpatialNSFromBinary(const ImmixMixture *mix, const ImmixTransport *tr, PetscReal zetaU, ImmixSpatialNSCoefficients *ns)
{
  PetscFunctionBegin;
  PetscCall(ImmixMixtureCheckBinary(mix, "the binary Navier-Stokes coefficients"));
  PetscCall(PetscMemzero(ns, sizeof(*ns)));
  ns->s          = 2;
  ns->lambda     = tr->lambda;
  ns->dlambda[0] = tr->dlambda_dx1;
  ns->zetaU      = zetaU;
  ns->D[0][0]    = tr->D / mix->mu; /* D = mu D_11 = -D_21 (multi.h) */
  ns->D[1][0]    = -tr->D;
  ns->Dp[0]      = tr->Dp;
  ns->Dp[1]      = -tr->Dp;
  ns->DT[0]      = tr->Dprime;
  ns->DT[1]      = -tr->Dprime;
  ns->eta        = tr->eta;
  ns->Dpp[0]     = tr->Dpp;
  ns->L          = tr->L;
  ns->kappa      = tr->kappa;
  PetscFunctionReturn(0);
}

/*
   X.7 for s species on y = (x_1..x_{s-1}, rn, pi, W) (docs/spatial.md sect. 3, X.7a-X.7d):
   J_i = k^-2 div j_i (units n = T = nu = 1, X.7.1) acts on (x, rn, pi) through theta = pi - rn,
     J_i = sum_j (m_i m_j/rho) D_ij x_j + rho Dp_i pi + rho DT_i theta,
   and the concentration and density rows are
     d x_i/d tau = -g [ J_i/m_i - x_i sum_k J_k/m_k ],   d rn/d tau = -k W - g sum_k J_k/m_k.
*/
PetscErrorCode ImmixSpatialNavierStokesMatrixMulti(const ImmixMixture *mix, const ImmixSpatialNSCoefficients *c, ImmixSpatialSector sec, PetscReal k, PetscInt *n, PetscReal A[])
{
  const PetscInt s = mix->s, r = s - 1; /* r independent fractions; rn, pi, W at r, r+1, r+2 */
  PetscReal      d = mix->d, rho = mix->rho, mb = mix->mbar, lam = c->lambda;
  PetscReal      g = 0.5 * mb * k * k; /* k_phys^2/nu in units n = T = nu = 1, X.2 */
  PetscReal      a = 0.5 * mb / rho;
  PetscInt       nl = 0, nt;

  PetscFunctionBegin;
  PetscCheck(c->s == s, PETSC_COMM_SELF, PETSC_ERR_ARG_INCOMP, "spatial: Navier-Stokes coefficients of %" PetscInt_FMT " species for a mixture of %" PetscInt_FMT, c->s, s);
  nt = (sec == IMMIX_SPATIAL_TRANSVERSE) ? 1 : (sec == IMMIX_SPATIAL_FULL ? mix->d - 1 : 0);
  if (sec != IMMIX_SPATIAL_TRANSVERSE) nl = s + 2;
  *n = nl + nt;
  PetscCheck(*n <= IMMIX_SPATIAL_MAXHYDRO, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "spatial: Navier-Stokes system of size %" PetscInt_FMT " > %d", *n, IMMIX_SPATIAL_MAXHYDRO);
  for (PetscInt t = 0; t < (*n) * (*n); t++) A[t] = 0;
#define NS(i, j) A[(i) * (*n) + (j)]
  if (nl) {
    PetscReal J[IMMIX_MAXS][IMMIX_MAXS + 2], Jm[IMMIX_MAXS + 2]; /* J[i][col], Jm = sum_k J_k/m_k */
    PetscReal etal = 2.0 * (1.0 - 1.0 / d) * c->eta;
    for (PetscInt col = 0; col < r + 2; col++) Jm[col] = 0;
    for (PetscInt i = 0; i < s; i++) { /* X.7.1 */
      for (PetscInt j = 0; j < r; j++) J[i][j] = mix->m[i] * mix->m[j] / rho * c->D[i][j];
      J[i][r]     = -rho * c->DT[i];
      J[i][r + 1] = rho * (c->Dp[i] + c->DT[i]);
      for (PetscInt col = 0; col < r + 2; col++) Jm[col] += J[i][col] / mix->m[i];
    }
    for (PetscInt i = 0; i < r; i++) /* X.7a */
      for (PetscInt col = 0; col < r + 2; col++) NS(i, col) = -g * (J[i][col] / mix->m[i] - mix->x[i] * Jm[col]);
    for (PetscInt col = 0; col < r + 2; col++) NS(r, col) = -g * Jm[col]; /* X.7b */
    NS(r, r + 2) = -k;
    /* X.7c  d pi/d tau = sum_j lambda'_j x_j + lambda pi - (lambda/2) theta - ((d+2)/d + zeta_U) k W
                         - (2 g/d)(sum_j D''_j x_j + L pi + kappa theta)
       (-zeta^(1)/nu = -zeta_U div u/nu = -zeta_U k W in the scaled frame, T.10.5, M.20)     */
    for (PetscInt j = 0; j < r; j++) NS(r + 1, j) = c->dlambda[j] - 2 * g / d * c->Dpp[j];
    NS(r + 1, r)     = 0.5 * lam + 2 * g / d * c->kappa;
    NS(r + 1, r + 1) = 0.5 * lam - 2 * g / d * (c->L + c->kappa);
    NS(r + 1, r + 2) = -((d + 2) / d + c->zetaU) * k;
    /* X.7d  d W/d tau = k (mbar/(2 rho)) pi - (lambda/2) W - eta_l (mbar/(2 rho)) k^2 W   */
    NS(r + 2, r + 1) = k * a;
    NS(r + 2, r + 2) = -0.5 * lam - etal * a * k * k;
  }
  for (PetscInt t = 0; t < nt; t++) NS(nl + t, nl + t) = -0.5 * lam - c->eta * 0.5 * mb / rho * k * k; /* X.6 */
#undef NS
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixSpatialNavierStokesMatrix(const ImmixMixture *mix, const ImmixTransport *tr, ImmixSpatialSector sec, PetscReal k, PetscInt *n, PetscReal A[])
{
  ImmixSpatialNSCoefficients c;
  PetscReal                  zetaU = 0, varpi[2];

  PetscFunctionBegin;
  if (sec != IMMIX_SPATIAL_TRANSVERSE) { /* T.10.5 (zero for IMM; kept so the energy balance is the complete NS one) */
    ImmixHCS h;
    PetscCall(ImmixHCSCompute(mix, &h));
    PetscCall(ImmixTransportFirstOrderCooling(mix, &h, &zetaU, varpi));
  }
  PetscCall(ImmixSpatialNSFromBinary(mix, tr, zetaU, &c));
  PetscCall(ImmixSpatialNavierStokesMatrixMulti(mix, &c, sec, k, n, A));
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixSpatialEig(PetscInt n, const PetscReal A[], PetscReal re[], PetscReal im[], PetscReal vr[], PetscReal vi[])
{
  gsl_matrix                *M = gsl_matrix_alloc(n, n), *Z = gsl_matrix_alloc(n, n);
  gsl_vector_complex        *ev = gsl_vector_complex_alloc(n);
  gsl_matrix_complex        *V  = gsl_matrix_complex_alloc(n, n);
  gsl_eigen_nonsymmv_workspace *w = gsl_eigen_nonsymmv_alloc(n);
  int                        st;

  PetscFunctionBegin;
  PetscCheck(M && Z && ev && V && w, PETSC_COMM_SELF, PETSC_ERR_MEM, "GSL allocation");
  for (PetscInt i = 0; i < n; i++)
    for (PetscInt j = 0; j < n; j++) gsl_matrix_set(M, i, j, A[i * n + j]);
  (void)Z;
  st = gsl_eigen_nonsymmv(M, ev, V, w);
  if (!st)
    for (PetscInt j = 0; j < n; j++) {
      gsl_complex z = gsl_vector_complex_get(ev, j);
      re[j]         = GSL_REAL(z);
      im[j]         = GSL_IMAG(z);
      for (PetscInt i = 0; i < n; i++) {
        gsl_complex v = gsl_matrix_complex_get(V, i, j);
        if (vr) vr[i * n + j] = GSL_REAL(v);
        if (vi) vi[i * n + j] = GSL_IMAG(v);
      }
    }
  gsl_eigen_nonsymmv_free(w);
  gsl_matrix_complex_free(V);
  gsl_vector_complex_free(ev);
  gsl_matrix_free(Z);
  gsl_matrix_free(M);
  PetscCheck(!st, PETSC_COMM_SELF, PETSC_ERR_LIB, "GSL nonsymmetric eigensolver failed (%d)", st);
  PetscFunctionReturn(0);
}

/* ---- continuation (docs/spatial.md, "Labels") ---- */
/* assign to each tracked value (tre, tim)[nh] the nearest distinct candidate, greedily by
   increasing distance; the tracked values are replaced by the assigned candidates */
static PetscErrorCode Follow(PetscInt nh, PetscReal tre[], PetscReal tim[], PetscInt nc, const PetscReal cre[], const PetscReal cim[])
{
  PetscBool usedh[IMMIX_SPATIAL_MAXHYDRO] = {PETSC_FALSE}, *usedc;
  PetscReal nre[IMMIX_SPATIAL_MAXHYDRO], nim[IMMIX_SPATIAL_MAXHYDRO];

  PetscFunctionBegin;
  PetscCheck(nc >= nh, PETSC_COMM_SELF, PETSC_ERR_LIB, "spatial: %" PetscInt_FMT " converged eigenvalues, fewer than the %" PetscInt_FMT " hydrodynamic modes (use all eigenvalues: -eps_nev)", nc, nh);
  PetscCall(PetscCalloc1(nc, &usedc));
  for (PetscInt step = 0; step < nh; step++) {
    PetscReal best = PETSC_MAX_REAL;
    PetscInt  bh = -1, bc = -1;
    for (PetscInt h = 0; h < nh; h++) {
      if (usedh[h]) continue;
      for (PetscInt c = 0; c < nc; c++) {
        PetscReal dist;
        if (usedc[c]) continue;
        dist = PetscSqr(cre[c] - tre[h]) + PetscSqr(cim[c] - tim[h]);
        if (dist < best) best = dist, bh = h, bc = c;
      }
    }
    usedh[bh] = usedc[bc] = PETSC_TRUE;
    nre[bh]   = cre[bc];
    nim[bh]   = cim[bc];
  }
  for (PetscInt h = 0; h < nh; h++) tre[h] = nre[h], tim[h] = nim[h];
  PetscCall(PetscFree(usedc));
  PetscFunctionReturn(0);
}

/* predictor of the continuation: the spectrum is even in k, so the real part of each tracked
   value is extrapolated linearly in k^2 from the last two steps (ka2, a) and (kb2, b)
   (before the second step: constant).  A mode that starts as s0 + c2 k^2 is predicted to O(k^4), so the
   s degenerate density modes are told apart after their first step (docs/spatial.md X.8). */
static void Predict(PetscInt nh, PetscBool have_a, PetscReal ka2, const PetscReal are[], const PetscReal aim[], PetscReal kb2, const PetscReal bre[], const PetscReal bim[], PetscReal k2, PetscReal pre[], PetscReal pim[])
{
  PetscReal f = (have_a && kb2 > ka2) ? (k2 - kb2) / (kb2 - ka2) : 0;
  for (PetscInt h = 0; h < nh; h++) {
    pre[h] = bre[h] + (have_a ? f * (bre[h] - are[h]) : 0);
    pim[h] = bim[h]; /* imaginary parts: the last value (a pair born at a merge takes its sign by the nearest-value tie rule, as before) */
  }
}

/* sign convention of a complex pair (X.8): when two tracked modes h1 < h2 (order map[])
   hold a conjugate pair, h1 takes the positive imaginary part (which of the two merging
   real modes continues to +i is otherwise decided by a distance tie) */
static void ConjugateConvention(PetscInt nh, const PetscInt map[], PetscReal re[], PetscReal im[])
{
  for (PetscInt a = 0; a < nh; a++)
    for (PetscInt b = a + 1; b < nh; b++) {
      PetscInt h1 = map[a], h2 = map[b];
      if (im[h1] < 0 && im[h2] == -im[h1] && re[h1] == re[h2]) im[h1] = -im[h1], im[h2] = -im[h2];
    }
}

/* exact k = 0 hydrodynamic values of the sector (docs/spectrum.md, "Hydrodynamic modes") */
static PetscErrorCode HydroStart(ImmixSpatialSector s, PetscInt d, PetscInt ns, PetscReal lambda, PetscInt *n, PetscReal s0[], char name[][16])
{
  PetscFunctionBegin;
  *n = 0;
  if (s != IMMIX_SPATIAL_TRANSVERSE) { /* one density per species, momentum, temperature */
    for (PetscInt t = 0; t < ns + 2; t++) {
      s0[*n] = t < ns ? 0 : (t == ns ? -0.5 * lambda : 0.5 * lambda);
      PetscCall(PetscStrcpy(name[(*n)++], t < ns ? "density" : (t == ns ? "momentum" : "temperature")));
    }
  }
  if (s != IMMIX_SPATIAL_LONGITUDINAL)
    for (PetscInt t = 0; t < (s == IMMIX_SPATIAL_FULL ? d - 1 : 1); t++) {
      s0[*n] = -0.5 * lambda;
      PetscCall(PetscStrcpy(name[(*n)++], "shear"));
    }
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixSpatialHydroModes(ImmixSpatial sp, PetscInt nk, const PetscReal k[], ImmixSpatialHydro out[])
{
  PetscReal bre[IMMIX_SPATIAL_MAXHYDRO], bim[IMMIX_SPATIAL_MAXHYDRO] = {0};
  PetscReal nre[IMMIX_SPATIAL_MAXHYDRO], nim[IMMIX_SPATIAL_MAXHYDRO] = {0};
  PetscReal s0[IMMIX_SPATIAL_MAXHYDRO], kprev = 0;
  PetscReal bare[IMMIX_SPATIAL_MAXHYDRO], baim[IMMIX_SPATIAL_MAXHYDRO], nare[IMMIX_SPATIAL_MAXHYDRO], naim[IMMIX_SPATIAL_MAXHYDRO]; /* previous step */
  PetscReal ka2 = 0, kb2 = 0; /* k^2 of the previous two steps */
  char      name[IMMIX_SPATIAL_MAXHYDRO][16];
  PetscInt  nh, perm[IMMIX_SPATIAL_MAXHYDRO], idm[IMMIX_SPATIAL_MAXHYDRO];
  PetscBool paired = PETSC_FALSE, have_a = PETSC_FALSE;

  PetscFunctionBegin;
  PetscCheck(sp->have_state, PETSC_COMM_SELF, PETSC_ERR_ORDER, "ImmixSpatialSetState first");
  /* in the full sector momentum and the d - 1 shear modes start degenerate at -lambda/2 and
     cannot be told apart by continuity: labels need a parity sector */
  PetscCheck(sp->sector != IMMIX_SPATIAL_FULL, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "spatial: hydrodynamic modes are followed per parity sector; use -spatial_sector longitudinal or transverse (the full sector is for the all-eigenvalue table)");
  PetscCall(HydroStart(sp->sector, sp->d, sp->s, sp->H.lambda, &nh, s0, name));
  for (PetscInt h = 0; h < nh; h++) bre[h] = nre[h] = s0[h], perm[h] = idm[h] = h;
  for (PetscInt t = 0; t < nk; t++) {
    PetscInt nsub;
    PetscCheck(k[t] >= kprev, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "spatial: wave numbers must be >= 0 and increasing");
    nsub = (PetscInt)PetscCeilReal((k[t] - kprev) / sp->track_dk - 1e-9);
    if (nsub < 1) nsub = 1;
    for (PetscInt u = 1; u <= nsub; u++) {
      PetscReal        kk = kprev + (k[t] - kprev) * u / nsub;
      PetscInt         nc, nn;
      const PetscReal *cre, *cim;
      PetscReal        Ans[IMMIX_SPATIAL_MAXHYDRO * IMMIX_SPATIAL_MAXHYDRO], ere[IMMIX_SPATIAL_MAXHYDRO], eim[IMMIX_SPATIAL_MAXHYDRO], vr[IMMIX_SPATIAL_MAXHYDRO * IMMIX_SPATIAL_MAXHYDRO];
      PetscReal        pre[IMMIX_SPATIAL_MAXHYDRO], pim[IMMIX_SPATIAL_MAXHYDRO], obre[IMMIX_SPATIAL_MAXHYDRO], obim[IMMIX_SPATIAL_MAXHYDRO], onre[IMMIX_SPATIAL_MAXHYDRO], onim[IMMIX_SPATIAL_MAXHYDRO];
      for (PetscInt h = 0; h < nh; h++) obre[h] = bre[h], obim[h] = bim[h], onre[h] = nre[h], onim[h] = nim[h];
      PetscCall(ImmixSpatialSolve(sp, kk, &nc, &cre, &cim));
      Predict(nh, have_a, ka2, bare, baim, kb2, bre, bim, kk * kk, pre, pim);
      PetscCall(Follow(nh, pre, pim, nc, cre, cim));
      for (PetscInt h = 0; h < nh; h++) bre[h] = pre[h], bim[h] = pim[h];
      ConjugateConvention(nh, idm, bre, bim);
      if (sp->ns_ok) {
        PetscCall(ImmixSpatialNavierStokesMatrixMulti(&sp->mix, &sp->ns, sp->sector, kk, &nn, Ans));
        PetscCheck(nn == nh, PETSC_COMM_SELF, PETSC_ERR_PLIB, "NS size");
        PetscCall(ImmixSpatialEig(nn, Ans, ere, eim, vr, NULL));
        Predict(nh, have_a, ka2, nare, naim, kb2, nre, nim, kk * kk, pre, pim);
        PetscCall(Follow(nh, pre, pim, nn, ere, eim));
        for (PetscInt h = 0; h < nh; h++) nre[h] = pre[h], nim[h] = pim[h];
        ConjugateConvention(nh, perm, nre, nim); /* in the order of the Boltzmann modes they are paired with */
        if (!paired && kk > 0) {
          /* first k > 0: pair each Boltzmann mode with the nearest Navier-Stokes one (the
             s density modes are degenerate at k = 0), and name the s - 1 density-origin NS
             modes with the larger concentration content "diffusion" (X.8) */
          PetscReal tre[IMMIX_SPATIAL_MAXHYDRO], tim[IMMIX_SPATIAL_MAXHYDRO], pre[IMMIX_SPATIAL_MAXHYDRO], pim[IMMIX_SPATIAL_MAXHYDRO];
          PetscInt  dens[IMMIX_MAXS], nd = 0;
          for (PetscInt h = 0; h < nh; h++) tre[h] = bre[h], tim[h] = bim[h];
          PetscCall(Follow(nh, tre, tim, nh, nre, nim)); /* tre[h]: NS value paired with Boltzmann h */
          for (PetscInt h = 0; h < nh; h++) pre[h] = nre[h], pim[h] = nim[h]; /* all of them before the search below */
          for (PetscInt h = 0; h < nh; h++)
            for (PetscInt g = 0; g < nh; g++)
              if (tre[h] == pre[g] && tim[h] == pim[g]) perm[h] = g;
          for (PetscInt h = 0; h < nh; h++)
            if (!strcmp(name[h], "density")) dens[nd++] = h;
          if (nd >= 2) {
            PetscReal frac[IMMIX_MAXS];
            for (PetscInt q = 0; q < nd; q++) { /* concentration share |(delta x_1..x_{s-1})|/|v| of the NS eigenvector */
              PetscInt  g = perm[dens[q]], col = -1;
              PetscReal best = PETSC_MAX_REAL, nv = 0, nx = 0;
              for (PetscInt j = 0; j < nn; j++) /* the eigenvector of NS value g */
                if (PetscAbsReal(ere[j] - nre[g]) + PetscAbsReal(eim[j] - nim[g]) < best) best = PetscAbsReal(ere[j] - nre[g]) + PetscAbsReal(eim[j] - nim[g]), col = j;
              for (PetscInt i = 0; i < nn; i++) nv += PetscSqr(vr[i * nn + col]);
              for (PetscInt i = 0; i < nd - 1; i++) nx += PetscSqr(vr[i * nn + col]);
              frac[q] = PetscSqrtReal(nx) / PetscSqrtReal(nv);
            }
            /* deterministic order (all start degenerate at 0): decreasing concentration share,
               the s - 1 first are "diffusion", the last (least concentration) "density" */
            for (PetscInt q = 0; q < nd - 1; q++) {
              PetscInt b = q;
              for (PetscInt u = q + 1; u < nd; u++)
                if (frac[u] > frac[b]) b = u;
              if (b != q) {
                PetscReal r = bre[dens[q]], i = bim[dens[q]], f = frac[q];
                PetscInt  p = perm[dens[q]];
                bre[dens[q]] = bre[dens[b]], bim[dens[q]] = bim[dens[b]], perm[dens[q]] = perm[dens[b]], frac[q] = frac[b];
                bre[dens[b]] = r, bim[dens[b]] = i, perm[dens[b]] = p, frac[b] = f;
              }
              PetscCall(PetscStrcpy(name[dens[q]], "diffusion"));
            }
          }
          paired = PETSC_TRUE;
        }
      }
      for (PetscInt h = 0; h < nh; h++) bare[h] = obre[h], baim[h] = obim[h], nare[h] = onre[h], naim[h] = onim[h];
      ka2    = kb2;
      kb2    = kk * kk;
      have_a = PETSC_TRUE;
    }
    out[t].n      = nh;
    out[t].has_ns = sp->ns_ok;
    for (PetscInt h = 0; h < nh; h++) {
      PetscCall(PetscStrcpy(out[t].name[h], name[h]));
      out[t].s0[h]    = s0[h];
      out[t].re[h]    = bre[h];
      out[t].im[h]    = bim[h];
      out[t].ns_re[h] = sp->ns_ok ? nre[perm[h]] : 0;
      out[t].ns_im[h] = sp->ns_ok ? nim[perm[h]] : 0;
    }
    kprev = k[t];
  }
  PetscFunctionReturn(0);
}
