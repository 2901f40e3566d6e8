/*
   Spectrum of the linearised scaled homogeneous Boltzmann equation about the HCS
   (include/immix/spectrum.h; the operator and its derivation: docs/spectrum.md).

   Notation.  delta m_i[psi] = (1/n) int dv psi(c) delta f_i, c = V/v0, v0^2 = 2T/mbar,
   with T, v0, nu and tau of the reference HCS (T ∝ exp(lambda tau), eq. 3.8).  For a
   homogeneous polynomial psi of degree q the scaled Boltzmann equation (eq. 3.1 with
   omega_ij = x_j nu, eq. 2.21) gives, to first order,
     d delta m_i[psi]/d tau = sum_j Jlin_ij[psi] - (q/2) lambda delta m_i[psi]
                              + (1/2) (delta T/T) (q/2) lambda M_i[psi],                 (S.1)
   where Jlin_ij is the linearisation of the engine's bilinear form (moments.h),
   M_i[psi] = m_i[psi] of the HCS, and the last term is the change of the collision
   frequency nu = A n sqrt(T) (the HCS collision moment of psi equals (q/2) lambda M_i[psi]),
     delta T/T = (2/(d mbar)) sum_i m_i delta m_i[c^2] - sum_i delta m_i[1].            (S.2)
*/
#include "../core/immiximpl.h"
#include <immix/spectrum.h>
#include <immix/moments.h>
#include <immix/options.h>
#include "eps.h"

const char *const ImmixSpectrumAssemblies[] = {"block", "sector", "cartesian", "ImmixSpectrumAssembly", "IMMIX_ASSEMBLY_", NULL};
const char *const ImmixSpectrumBases[]      = {"sonine", "monomial", "ImmixSpectrumBasis", "IMMIX_BASIS_", NULL};

/* a PETSc object (PETSCHEADER: communicator, options prefix, references) */
struct _p_ImmixSpectrum {
  PETSCHEADER(struct _ImmixNoOps);
  PetscBool             view; /* -spectrum_view: view after each Compute */
  PetscInt              N;
  ImmixSpectrumAssembly assembly;
  ImmixSpectrumBasis    basis;
  PetscInt              d; /* dimension the objects were set up for (0: not set up) */
  PetscInt              s; /* number of species they were set up for                */
  /* block assembly: one s x s Mat and one EPS reused for every block and state point */
  Mat                   Ablock;
  EPS                   epsblock;
  /* sector assembly: one Mat/EPS per ell */
  PetscInt              nsector;
  Mat                  *Asec;
  EPS                  *epssec;
  /* cartesian assembly */
  PetscInt              csize;
  Mat                   Acart;
  EPS                   epscart;
  Vec                   cxr, cxi;
  PetscInt             *cdeg;
  /* results */
  ImmixHierarchy        H;
  ImmixMode            *modes;
  PetscInt              nmodes, maxmodes;
  ImmixBlockSummary    *blocks;
  PetscInt              nblocks, maxblocks;
};

/*@
   ImmixHarmonicDimension - the dimension of the space of harmonic polynomials of degree ell in d dimensions

   Not collective

   Input Parameters:
+  d - the dimension
-  ell - the degree

   Notes:
   C(ell+d-1, d-1) - C(ell+d-3, d-1); for d = 1: 1 for ell <= 1, else 0.  It is the
   multiplicity of each mode of sector ell (ImmixMode.multiplicity).

.seealso: ImmixSpectrumCompute(), ImmixMode
@*/
PetscInt ImmixHarmonicDimension(PetscInt d, PetscInt ell)
{
  if (d == 1) return ell <= 1 ? 1 : 0;
  return (PetscInt)(ImmixBinomial(ell + d - 1, d - 1) - ImmixBinomial(ell + d - 3, d - 1) + 0.5);
}

/* HCS moments with +inf replaced by 0: for coefficients that cannot involve them */
static void FiniteMoments(const ImmixHierarchy *H, PetscInt i, PetscReal out[])
{
  for (PetscInt n = 0; n <= IMMIX_HIERARCHY_MAXN; n++) out[n] = (n <= H->nmax && !PetscIsInfOrNanReal(H->M[i][n])) ? H->M[i][n] : 0;
}

/* scaled linearised collision moments of Y_ell c^(2k) for species i (row), S.1:
   R[k'][j] = coefficient of delta m_j[Y_ell c^(2k')], k' <= k */
static PetscErrorCode LinearRow(const ImmixMixture *mix, const PetscReal Mi[IMMIX_MAXS][IMMIX_HIERARCHY_MAXN + 1], PetscInt i, PetscInt ell, PetscInt k, PetscReal R[][IMMIX_MAXS])
{
  PetscReal P[IMMIX_HIERARCHY_MAXN + 9], Q[IMMIX_HIERARCHY_MAXN + 9];

  PetscFunctionBegin;
  for (PetscInt kp = 0; kp <= k; kp++)
    for (PetscInt j = 0; j < mix->s; j++) R[kp][j] = 0;
  for (PetscInt j = 0; j < mix->s; j++) {
    /* iso arrays are the total-normalised HCS moments: iso[0] = x, so the factors
       omega_ij n_i/(n nu) = x_i x_j of the scaled equation are absorbed exactly */
    PetscCall(ImmixCollisionMomentLinear(mix->ctx, mix->d, ImmixMomentumFactor(mix, i, j), ell, k, Mi[i], Mi[j], P, Q));
    for (PetscInt kp = 0; kp <= k; kp++) {
      R[kp][i] += P[kp];
      R[kp][j] += Q[kp]; /* j == i: same species, P + Q */
    }
  }
  PetscFunctionReturn(0);
}

/* collision part of the diagonal block in the Sonine basis (eq. Z.5): the top-degree
   coefficients of LinearRow, P and Q of eqs. Z.3-Z.4 weighted by the fractions M_0 = x */
static PetscErrorCode SonineBlock(const ImmixMixture *mix, PetscInt ell, PetscInt k, PetscReal A[IMMIX_MAXS][IMMIX_MAXS])
{
  const PetscInt s = mix->s;

  PetscFunctionBegin;
  for (PetscInt i = 0; i < s; i++)
    for (PetscInt j = 0; j < s; j++) A[i][j] = 0;
  for (PetscInt i = 0; i < s; i++)
    for (PetscInt j = 0; j < s; j++) {
      PetscReal P, Q;
      PetscCall(ImmixSpectrumTopCoefficients(mix->d, ImmixMomentumFactor(mix, i, j), ell, k, &P, &Q));
      A[i][i] += mix->x[j] * P;
      A[i][j] += mix->x[i] * Q; /* j == i: same species, P + Q */
    }
  PetscFunctionReturn(0);
}

/*@
   ImmixSpectrumDiagonalBlock - the s x s diagonal block (q, ell) of the linearised operator A

   Not collective

   Input Parameters:
+  mix - the mixture
.  H - its HCS moment hierarchy (ImmixHierarchyCompute(); lambda and the lowest moments enter)
.  basis - IMMIX_BASIS_SONINE (closed-form top coefficients, Z.5) or IMMIX_BASIS_MONOMIAL
           (the monomial engine)
.  q - the degree (0 <= q <= IMMIX_SPECTRUM_MAXDEGREE, resp. IMMIX_SPECTRUM_MONOMIAL_MAXDEGREE)
-  ell - the rotational sector, ell <= q, q - ell even

   Output Parameter:
.  A - the block in the basis delta m_i[Y_ell c^(q-ell)], species i = 1..s; rates in units nu

   Notes:
   The collision part, minus (q/2) lambda on the diagonal (scaling by v0^q), plus the
   perturbation of nu in block (2, 0) (docs/spectrum.md S.1-S.2).  The block is the same in
   the Sonine basis (the change of basis is triangular in the degree).

   Errors: PETSC_ERR_ARG_OUTOFRANGE for a (q, ell) that is not a block of the basis, or
   ell >= 2 in d = 1.

.seealso: ImmixSpectrumTopCoefficients(), ImmixSpectrumSectorMatrix(), ImmixSpectrumCompute()
@*/
PetscErrorCode ImmixSpectrumDiagonalBlock(const ImmixMixture *mix, const ImmixHierarchy *H, ImmixSpectrumBasis basis, PetscInt q, PetscInt ell, PetscReal A[IMMIX_MAXS][IMMIX_MAXS])
{
  PetscReal      M[IMMIX_MAXS][IMMIX_HIERARCHY_MAXN + 1];
  PetscReal      R[IMMIX_SPECTRUM_MAXDEGREE + 1][IMMIX_MAXS];
  const PetscInt s    = mix->s;
  PetscInt       k    = (q - ell) / 2;
  const PetscInt qmax = basis == IMMIX_BASIS_SONINE ? IMMIX_SPECTRUM_MAXDEGREE : IMMIX_SPECTRUM_MONOMIAL_MAXDEGREE;

  PetscFunctionBegin;
  PetscCheck(q >= 0 && q <= qmax && ell >= 0 && ell <= q && (q - ell) % 2 == 0, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "no block (q, ell) = (%" PetscInt_FMT ", %" PetscInt_FMT ") in the %s basis (degree <= %" PetscInt_FMT ")", q, ell, ImmixSpectrumBases[basis], qmax);
  PetscCheck(mix->d >= 2 || ell <= 1, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "sector ell = %" PetscInt_FMT " needs d >= 2", ell);
  if (basis == IMMIX_BASIS_SONINE) PetscCall(SonineBlock(mix, ell, k, A));
  else {
    for (PetscInt i = 0; i < s; i++) FiniteMoments(H, i, M[i]); /* the diagonal block needs only M_0 = x */
    for (PetscInt i = 0; i < s; i++) {
      PetscCall(LinearRow(mix, (const PetscReal(*)[IMMIX_HIERARCHY_MAXN + 1])M, i, ell, k, R));
      for (PetscInt j = 0; j < s; j++) A[i][j] = R[k][j];
    }
  }
  for (PetscInt i = 0; i < s; i++) A[i][i] -= 0.5 * q * H->lambda; /* scaling by v0(tau)^q, S.1 */
  if (q == 2 && ell == 0) /* nu perturbation, S.1-S.2: (lambda/2) M_1^(i) (2 m_j/(d mbar)) */
    for (PetscInt i = 0; i < s; i++)
      for (PetscInt j = 0; j < s; j++) A[i][j] += 0.5 * H->lambda * H->M[i][1] * 2.0 * mix->m[j] / (mix->d * mix->mbar);
  PetscFunctionReturn(0);
}

/*@
   ImmixSpectrumSectorSize - the size of the sector matrix of ell up to degree N: s ((N - ell)/2 + 1), 0 if N < ell

   Not collective

   Input Parameters:
+  s - the number of species
.  ell - the sector
-  N - the degree

.seealso: ImmixSpectrumSectorMatrix()
@*/
PetscInt ImmixSpectrumSectorSize(PetscInt s, PetscInt ell, PetscInt N)
{
  return N < ell ? 0 : s * ((N - ell) / 2 + 1);
}

/*@
   ImmixSpectrumSectorMatrix - the full lower-triangular matrix of sector ell, every degree q = ell + 2k <= N and every species

   Not collective

   Input Parameters:
+  mix - the mixture
.  H - its HCS moment hierarchy, with the moments up to degree N - ell
.  ell - the sector
.  N - the truncation degree (ell <= N <= IMMIX_SPECTRUM_MONOMIAL_MAXDEGREE)
-  A - a Mat of size ImmixSpectrumSectorSize(s, ell, N), zeroed and filled

   Notes:
   Row/column index s k + i.  Built with the monomial engine (docs/spectrum.md S.1-S.2),
   so its eigenvectors are complete.

   Errors: PETSC_ERR_ARG_OUTOFRANGE for N outside [ell, 15]; PETSC_ERR_USER_INPUT when the
   HCS moments needed do not exist (steady only to a lower degree; the message proposes
   -spectrum_assembly block).

.seealso: ImmixSpectrumSectorSize(), ImmixSpectrumDiagonalBlock()
@*/
PetscErrorCode ImmixSpectrumSectorMatrix(const ImmixMixture *mix, const ImmixHierarchy *H, PetscInt ell, PetscInt N, Mat A)
{
  PetscInt       K = (N - ell) / 2;
  PetscReal      R[IMMIX_SPECTRUM_MAXDEGREE + 1][IMMIX_MAXS];
  const PetscInt s = mix->s;

  PetscFunctionBegin;
  PetscCheck(N >= ell && N <= IMMIX_SPECTRUM_MONOMIAL_MAXDEGREE, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "sector ell = %" PetscInt_FMT " needs ell <= N <= %d", ell, IMMIX_SPECTRUM_MONOMIAL_MAXDEGREE);
  PetscCheck(K <= H->nexist && K <= H->nmax, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "sector ell = %" PetscInt_FMT " up to degree %" PetscInt_FMT " needs the HCS moments of degree %" PetscInt_FMT ", which do not exist here (steady only up to degree %" PetscInt_FMT "); use -spectrum_assembly block", ell, N, 2 * K, 2 * H->nexist);
  PetscCall(MatZeroEntries(A));
  for (PetscInt k = 0; k <= K; k++) {
    PetscInt q = ell + 2 * k;
    for (PetscInt i = 0; i < s; i++) {
      PetscInt row = s * k + i;
      PetscCall(LinearRow(mix, (const PetscReal(*)[IMMIX_HIERARCHY_MAXN + 1])H->M, i, ell, k, R));
      for (PetscInt kp = 0; kp <= k; kp++)
        for (PetscInt j = 0; j < s; j++) {
          PetscInt    col = s * kp + j;
          PetscScalar v   = R[kp][j] - (kp == k && j == i ? 0.5 * q * H->lambda : 0);
          PetscCall(MatSetValues(A, 1, &row, 1, &col, &v, ADD_VALUES));
        }
      if (ell == 0 && k >= 1) /* nu perturbation, S.1-S.2 */
        for (PetscInt j = 0; j < s; j++) {
          PetscReal   f  = 0.5 * k * H->lambda * H->M[i][k];
          PetscInt    c1 = s + j, c0 = j;
          PetscScalar v1 = f * 2.0 * mix->m[j] / (mix->d * mix->mbar), v0 = -f;
          PetscCall(MatSetValues(A, 1, &row, 1, &c1, &v1, ADD_VALUES));
          PetscCall(MatSetValues(A, 1, &row, 1, &c0, &v0, ADD_VALUES));
        }
    }
  }
  PetscCall(MatAssemblyBegin(A, MAT_FINAL_ASSEMBLY));
  PetscCall(MatAssemblyEnd(A, MAT_FINAL_ASSEMBLY));
  PetscFunctionReturn(0);
}

/* ---- unreduced Cartesian basis ---- */
typedef struct {
  PetscInt  d, N, n, base, nkey;
  PetscInt *exps;  /* n x d */
  PetscInt *index; /* key -> index, -1 if degree > N */
} MonomialList;

static PetscInt MonoKey(const MonomialList *L, const PetscInt e[])
{
  PetscInt key = 0;
  for (PetscInt k = L->d - 1; k >= 0; k--) key = key * L->base + e[k];
  return key;
}

static PetscErrorCode MonomialListCreate(PetscInt d, PetscInt N, MonomialList *L)
{
  PetscInt e[IMMIX_MAXD] = {0};

  PetscFunctionBegin;
  L->d    = d;
  L->N    = N;
  L->base = N + 1;
  L->nkey = 1;
  for (PetscInt k = 0; k < d; k++) {
    PetscCheck(L->nkey <= 100000000 / L->base, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "cartesian assembly: (N+1)^d too large");
    L->nkey *= L->base;
  }
  L->n = (PetscInt)(ImmixBinomial(N + d, d) + 0.5);
  PetscCall(PetscMalloc1(L->n * d, &L->exps));
  PetscCall(PetscMalloc1(L->nkey, &L->index));
  for (PetscInt t = 0; t < L->nkey; t++) L->index[t] = -1;
  {
    PetscInt cnt = 0;
    for (PetscInt q = 0; q <= N; q++) { /* ordered by degree */
      for (PetscInt t = 0; t < L->nkey; t++) {
        PetscInt s = 0, r = t;
        for (PetscInt k = 0; k < d; k++) {
          e[k] = r % L->base;
          r /= L->base;
          s += e[k];
        }
        if (s != q) continue;
        for (PetscInt k = 0; k < d; k++) L->exps[cnt * d + k] = e[k];
        L->index[t] = cnt++;
      }
    }
    PetscCheck(cnt == L->n, PETSC_COMM_SELF, PETSC_ERR_PLIB, "monomial count");
  }
  PetscFunctionReturn(0);
}

static PetscErrorCode MonomialListDestroy(MonomialList *L)
{
  PetscFunctionBegin;
  PetscCall(PetscFree(L->exps));
  PetscCall(PetscFree(L->index));
  PetscFunctionReturn(0);
}

/*@
   ImmixSpectrumCartesianSize - the size of the unreduced Cartesian matrix: s C(N + d, d)

   Not collective

   Input Parameters:
+  s - the number of species
.  d - the dimension
-  N - the degree

   Output Parameter:
.  size - s times the number of monomials of degree <= N in d variables

.seealso: ImmixSpectrumCartesianMatrix(), ImmixSpectrumCartesianMonomials()
@*/
PetscErrorCode ImmixSpectrumCartesianSize(PetscInt s, PetscInt d, PetscInt N, PetscInt *size)
{
  PetscFunctionBegin;
  *size = s * (PetscInt)(ImmixBinomial(N + d, d) + 0.5);
  PetscFunctionReturn(0);
}

/*@
   ImmixSpectrumCartesianMonomials - the monomial of each row pair of the Cartesian matrix

   Not collective

   Input Parameters:
+  d - the dimension
-  N - the degree

   Output Parameter:
.  exps - exps[r d + k] is the exponent of c_k in monomial r, r = 0 .. size/s - 1 (rows s r + i),
          in the order of ImmixSpectrumCartesianMatrix()

.seealso: ImmixSpectrumCartesianSize(), ImmixSpectrumCartesianMatrix()
@*/
PetscErrorCode ImmixSpectrumCartesianMonomials(PetscInt d, PetscInt N, PetscInt exps[])
{
  MonomialList L;

  PetscFunctionBegin;
  PetscCall(MonomialListCreate(d, N, &L));
  for (PetscInt t = 0; t < L.n * d; t++) exps[t] = L.exps[t];
  PetscCall(MonomialListDestroy(&L));
  PetscFunctionReturn(0);
}

/*@
   ImmixSpectrumCartesianMatrix - the unreduced matrix of A on every Cartesian monomial c^e, |e| <= N, of every species

   Not collective

   Input Parameters:
+  mix - the mixture
.  H - its HCS moment hierarchy, with the moments up to degree N
.  N - the degree (<= IMMIX_SPECTRUM_MONOMIAL_MAXDEGREE)
-  A - a Mat of size ImmixSpectrumCartesianSize(), zeroed and filled

   Output Parameter:
.  degree_of_row - the degree |e| of each row (may be NULL)

   Notes:
   Row s r + i for monomial r of ImmixSpectrumCartesianMonomials() and species i: the
   linearised engine moments, the scaling term and the perturbation of nu (docs/spectrum.md
   S.1-S.2), without the rotational reduction; a check of the block and sector assemblies.

   Errors: PETSC_ERR_ARG_OUTOFRANGE for N > 15; PETSC_ERR_USER_INPUT when the HCS moments of
   degree N do not exist.

.seealso: ImmixSpectrumCartesianSize(), ImmixSpectrumSectorMatrix()
@*/
PetscErrorCode ImmixSpectrumCartesianMatrix(const ImmixMixture *mix, const ImmixHierarchy *H, PetscInt N, Mat A, PetscInt degree_of_row[])
{
  MonomialList   L;
  PetscInt       d = mix->d;
  const PetscInt s = mix->s;

  PetscFunctionBegin;
  PetscCheck(N <= IMMIX_SPECTRUM_MONOMIAL_MAXDEGREE, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "cartesian assembly: degree N = %" PetscInt_FMT " > %d (monomial engine)", N, IMMIX_SPECTRUM_MONOMIAL_MAXDEGREE);
  PetscCheck(N / 2 <= H->nexist && N / 2 <= H->nmax, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "cartesian assembly up to degree %" PetscInt_FMT " needs HCS moments of degree %" PetscInt_FMT ", which do not exist here (steady only up to degree %" PetscInt_FMT "); use -spectrum_assembly block", N, 2 * (N / 2), 2 * H->nexist);
  PetscCall(MonomialListCreate(d, N, &L));
  PetscCall(MatZeroEntries(A));
  for (PetscInt r = 0; r < L.n; r++) {
    const PetscInt *e = &L.exps[r * d];
    PetscInt        q = 0;
    for (PetscInt k = 0; k < d; k++) q += e[k];
    for (PetscInt i = 0; i < s; i++) {
      PetscInt row = s * r + i;
      if (degree_of_row) degree_of_row[row] = q;
      for (PetscInt j = 0; j < s; j++) {
        ImmixBilinear B;
        PetscCall(ImmixCollisionMomentMonomial(d, ImmixMomentumFactor(mix, i, j), e, &B));
        for (PetscInt t = 0; t < B.nterms; t++) {
          const PetscInt *b = &B.b[t * d], *c = &B.c[t * d];
          PetscReal       Hj, Hi;
          PetscInt        cb = s * L.index[MonoKey(&L, b)] + i, cc = s * L.index[MonoKey(&L, c)] + j;
          PetscScalar     v;
          /* coef <c^b>_i <c^c>_j, linearised: delta m_i[b] M_j[c] + M_i[b] delta m_j[c] */
          PetscCall(ImmixHierarchyCartesianMoment(H, d, j, c, &Hj));
          PetscCall(ImmixHierarchyCartesianMoment(H, d, i, b, &Hi));
          if (Hj != 0) {
            v = B.coef[t] * Hj;
            PetscCall(MatSetValues(A, 1, &row, 1, &cb, &v, ADD_VALUES));
          }
          if (Hi != 0) {
            v = B.coef[t] * Hi;
            PetscCall(MatSetValues(A, 1, &row, 1, &cc, &v, ADD_VALUES));
          }
        }
        PetscCall(ImmixBilinearDestroy(&B));
      }
      {
        PetscScalar v = -0.5 * q * H->lambda; /* scaling, S.1 */
        PetscReal   Me;
        PetscCall(MatSetValues(A, 1, &row, 1, &row, &v, ADD_VALUES));
        PetscCall(ImmixHierarchyCartesianMoment(H, d, i, e, &Me));
        if (q > 0 && Me != 0) { /* nu perturbation, S.1-S.2 */
          PetscReal f = 0.5 * 0.5 * q * H->lambda * Me;
          for (PetscInt j = 0; j < s; j++) {
            PetscInt    e2[IMMIX_MAXD] = {0}, col;
            PetscScalar w              = -f;
            col                        = s * L.index[MonoKey(&L, e2)] + j;
            PetscCall(MatSetValues(A, 1, &row, 1, &col, &w, ADD_VALUES));
            w = f * 2.0 * mix->m[j] / (d * mix->mbar);
            for (PetscInt k = 0; k < d; k++) {
              e2[k] = 2;
              col   = s * L.index[MonoKey(&L, e2)] + j;
              e2[k] = 0;
              PetscCall(MatSetValues(A, 1, &row, 1, &col, &w, ADD_VALUES));
            }
          }
        }
      }
    }
  }
  PetscCall(MatAssemblyBegin(A, MAT_FINAL_ASSEMBLY));
  PetscCall(MatAssemblyEnd(A, MAT_FINAL_ASSEMBLY));
  PetscCall(MonomialListDestroy(&L));
  PetscFunctionReturn(0);
}

/* ---- object ---- */
/*@
   ImmixSpectrumCreate - the spectrum of the linearised homogeneous Boltzmann operator about the HCS, as an object (class IMMIX_SPECTRUM_CLASSID)

   Collective

   Input Parameter:
.  comm - the communicator (the Mats and EPSs are sequential)

   Output Parameter:
.  sp - the object: degree 4, block assembly, sonine basis; destroy with ImmixSpectrumDestroy()

.seealso: ImmixSpectrumSetFromOptions(), ImmixSpectrumCompute(), ImmixSpectrumGetModes()
@*/
PetscErrorCode ImmixSpectrumCreate(MPI_Comm comm, ImmixSpectrum *sp)
{
  PetscFunctionBegin;
  PetscValidPointer(sp, 2);
  *sp = NULL;
  PetscCall(ImmixInitializePackage());
  PetscCall(PetscHeaderCreate(*sp, IMMIX_SPECTRUM_CLASSID, "ImmixSpectrum", "immix spectrum: linearised operator about the HCS", "ImmixSpectrum", comm, ImmixSpectrumDestroy, ImmixSpectrumView));
  (*sp)->N        = 4;
  (*sp)->assembly = IMMIX_ASSEMBLY_BLOCK;
  (*sp)->s        = 2;
  PetscFunctionReturn(0);
}

static PetscErrorCode DestroyObjects(ImmixSpectrum sp)
{
  PetscFunctionBegin;
  PetscCall(MatDestroy(&sp->Ablock));
  PetscCall(EPSDestroy(&sp->epsblock));
  for (PetscInt l = 0; l < sp->nsector; l++) {
    PetscCall(MatDestroy(&sp->Asec[l]));
    PetscCall(EPSDestroy(&sp->epssec[l]));
  }
  PetscCall(PetscFree(sp->Asec));
  PetscCall(PetscFree(sp->epssec));
  sp->nsector = 0;
  PetscCall(MatDestroy(&sp->Acart));
  PetscCall(EPSDestroy(&sp->epscart));
  PetscCall(VecDestroy(&sp->cxr));
  PetscCall(VecDestroy(&sp->cxi));
  PetscCall(PetscFree(sp->cdeg));
  sp->d = 0;
  PetscFunctionReturn(0);
}

/*@
   ImmixSpectrumDestroy - drops one reference; the last frees the Mats, EPSs and results

   Collective

   Input Parameter:
.  sp - the object; set to NULL (NULL is a no-op)

.seealso: ImmixSpectrumCreate()
@*/
PetscErrorCode ImmixSpectrumDestroy(ImmixSpectrum *sp)
{
  PetscFunctionBegin;
  ImmixObjectDereference(sp, IMMIX_SPECTRUM_CLASSID);
  PetscCall(DestroyObjects(*sp));
  PetscCall(PetscFree((*sp)->modes));
  PetscCall(PetscFree((*sp)->blocks));
  PetscCall(PetscHeaderDestroy(sp));
  PetscFunctionReturn(0);
}

/*@
   ImmixSpectrumSetDegree - the truncation: moments of degree <= N of every species

   Logically collective

   Input Parameters:
+  sp - the object
-  N - 0 <= N <= IMMIX_SPECTRUM_MAXDEGREE (N > 15 only with the block assembly in the sonine basis)

   Notes:
   A changed degree frees the Mat/EPS objects; the next Compute recreates them.

   Errors: PETSC_ERR_USER_INPUT for N outside [0, IMMIX_SPECTRUM_MAXDEGREE].

.seealso: ImmixSpectrumGetDegree(), ImmixSpectrumSetFromOptions() (-degree)
@*/
PetscErrorCode ImmixSpectrumSetDegree(ImmixSpectrum sp, PetscInt N)
{
  PetscFunctionBegin;
  PetscCheck(N >= 0 && N <= IMMIX_SPECTRUM_MAXDEGREE, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "degree N = %" PetscInt_FMT " outside [0, %d]", N, IMMIX_SPECTRUM_MAXDEGREE);
  if (N != sp->N) PetscCall(DestroyObjects(sp));
  sp->N = N;
  PetscFunctionReturn(0);
}

/*@
   ImmixSpectrumSetAssembly - how A is assembled: block, sector or cartesian

   Logically collective

   Input Parameters:
+  sp - the object
-  a - IMMIX_ASSEMBLY_BLOCK (one s x s matrix per (q, ell), the default), IMMIX_ASSEMBLY_SECTOR
       (one lower-triangular matrix per ell) or IMMIX_ASSEMBLY_CARTESIAN (every monomial,
       no reduction)

   Notes:
   A changed assembly frees the Mat/EPS objects.

.seealso: ImmixSpectrumGetAssembly(), ImmixSpectrumSetBasis(), -spectrum_assembly
@*/
PetscErrorCode ImmixSpectrumSetAssembly(ImmixSpectrum sp, ImmixSpectrumAssembly a)
{
  PetscFunctionBegin;
  if (a != sp->assembly) PetscCall(DestroyObjects(sp));
  sp->assembly = a;
  PetscFunctionReturn(0);
}

/*@
   ImmixSpectrumSetBasis - the basis of the diagonal blocks: sonine (closed form, degree <= 60) or monomial (the engine, degree <= 15)

   Logically collective

   Input Parameters:
+  sp - the object
-  b - IMMIX_BASIS_SONINE or IMMIX_BASIS_MONOMIAL

   Notes:
   The sector and cartesian assemblies always use the engine.

.seealso: ImmixSpectrumGetBasis(), ImmixSpectrumDiagonalBlock(), -spectrum_basis
@*/
PetscErrorCode ImmixSpectrumSetBasis(ImmixSpectrum sp, ImmixSpectrumBasis b)
{
  PetscFunctionBegin;
  sp->basis = b;
  PetscFunctionReturn(0);
}

/*@
   ImmixSpectrumGetBasis - the basis of the diagonal blocks

   Not collective

   Input Parameter:
.  sp - the object

   Output Parameter:
.  b - IMMIX_BASIS_SONINE or IMMIX_BASIS_MONOMIAL

.seealso: ImmixSpectrumSetBasis()
@*/
PetscErrorCode ImmixSpectrumGetBasis(ImmixSpectrum sp, ImmixSpectrumBasis *b)
{
  PetscFunctionBegin;
  *b = sp->basis;
  PetscFunctionReturn(0);
}

/*@
   ImmixSpectrumGetDegree - the truncation degree N

   Not collective

   Input Parameter:
.  sp - the object

   Output Parameter:
.  N - the degree

.seealso: ImmixSpectrumSetDegree()
@*/
PetscErrorCode ImmixSpectrumGetDegree(ImmixSpectrum sp, PetscInt *N)
{
  PetscFunctionBegin;
  *N = sp->N;
  PetscFunctionReturn(0);
}

/*@
   ImmixSpectrumGetAssembly - the assembly of A

   Not collective

   Input Parameter:
.  sp - the object

   Output Parameter:
.  a - IMMIX_ASSEMBLY_BLOCK, _SECTOR or _CARTESIAN

.seealso: ImmixSpectrumSetAssembly()
@*/
PetscErrorCode ImmixSpectrumGetAssembly(ImmixSpectrum sp, ImmixSpectrumAssembly *a)
{
  PetscFunctionBegin;
  *a = sp->assembly;
  PetscFunctionReturn(0);
}

/*@
   ImmixSpectrumSetFromOptions - reads the truncation, assembly, basis and view options

   Collective

   Input Parameter:
.  sp - the object

   Options Database Keys:
+  -degree <N> - moments of degree <= N (0..60)
.  -spectrum_assembly <block,sector,cartesian> - the assembly
.  -spectrum_basis <sonine,monomial> - the basis of the diagonal blocks
-  -spectrum_view - view the modes after each ImmixSpectrumCompute()

   Notes:
   The EPS objects read -eps_* when they are created (at the first Compute).

   Errors: PETSC_ERR_USER_INPUT for -degree > 15 other than with the block assembly in the
   sonine basis.

.seealso: ImmixSpectrumSetDegree(), ImmixSpectrumSetAssembly(), ImmixSpectrumSetBasis()
@*/
PetscErrorCode ImmixSpectrumSetFromOptions(ImmixSpectrum sp)
{
  PetscInt              N = sp->N;
  ImmixSpectrumAssembly a = sp->assembly;
  ImmixSpectrumBasis    b = sp->basis;

  PetscFunctionBegin;
  PetscValidHeaderSpecific(sp, IMMIX_SPECTRUM_CLASSID, 1);
  PetscObjectOptionsBegin((PetscObject)sp);
  PetscCall(ImmixOptionsIntMacro("-degree", "Truncation: moments of degree <= N (all species); N > 15 needs -spectrum_assembly block -spectrum_basis sonine", 0, IMMIX_SPECTRUM_MAXDEGREE, &N, NULL));
  PetscCall(PetscOptionsEnum("-spectrum_assembly", "block: s x s diagonal blocks (q, ell); sector: one matrix per ell; cartesian: unreduced monomial basis", "ImmixSpectrumSetAssembly", ImmixSpectrumAssemblies, (PetscEnum)a, (PetscEnum *)&a, NULL));
  PetscCall(PetscOptionsEnum("-spectrum_basis", "diagonal blocks from: sonine (Sonine x harmonic basis, closed-form Funk-Hecke coefficients, degree <= 60); monomial (the monomial engine, degree <= 15)", "ImmixSpectrumSetBasis", ImmixSpectrumBases, (PetscEnum)b, (PetscEnum *)&b, NULL));
  PetscCall(PetscOptionsName("-spectrum_view", "View the spectrum (ImmixSpectrumView: modes by block) after each computation", "ImmixSpectrumView", &sp->view));
  PetscOptionsEnd();
  PetscCheck(N <= IMMIX_SPECTRUM_MONOMIAL_MAXDEGREE || (a == IMMIX_ASSEMBLY_BLOCK && b == IMMIX_BASIS_SONINE), PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "-degree %" PetscInt_FMT " > %d needs -spectrum_assembly block -spectrum_basis sonine (given: %s, %s; the monomial engine handles degree < 16)", N, IMMIX_SPECTRUM_MONOMIAL_MAXDEGREE, ImmixSpectrumAssemblies[a], ImmixSpectrumBases[b]);
  PetscCall(ImmixSpectrumSetDegree(sp, N));
  PetscCall(ImmixSpectrumSetAssembly(sp, a));
  PetscCall(ImmixSpectrumSetBasis(sp, b));
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixEPSCreateDense(Mat A, PetscInt n, EPS *eps)
{
  PetscFunctionBegin;
  PetscCall(EPSCreate(PETSC_COMM_SELF, eps));
  PetscCall(EPSSetOperators(*eps, A, NULL));
  PetscCall(EPSSetProblemType(*eps, EPS_NHEP));
  PetscCall(EPSSetType(*eps, EPSLAPACK));
  PetscCall(EPSSetDimensions(*eps, n, PETSC_DEFAULT, PETSC_DEFAULT));
  PetscCall(EPSSetWhichEigenpairs(*eps, EPS_LARGEST_REAL));
  PetscCall(EPSSetFromOptions(*eps));
  PetscFunctionReturn(0);
}

/* the objects for dimension d and s species (recreated when either changes) */
static PetscErrorCode SpectrumSetUp(ImmixSpectrum sp, PetscInt d, PetscInt s)
{
  PetscFunctionBegin;
  if (sp->d == d && sp->s == s) PetscFunctionReturn(0);
  PetscCall(DestroyObjects(sp));
  sp->s = s;
  PetscCheck(d >= 1 && d <= IMMIX_MAXD, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "spectrum: d = %" PetscInt_FMT " outside [1, %d] (moment engine)", d, IMMIX_MAXD);
  PetscCheck(sp->N <= IMMIX_SPECTRUM_MONOMIAL_MAXDEGREE || (sp->assembly == IMMIX_ASSEMBLY_BLOCK && sp->basis == IMMIX_BASIS_SONINE), PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "spectrum: degree %" PetscInt_FMT " > %d needs the block assembly in the sonine basis (the monomial engine handles degree < 16)", sp->N, IMMIX_SPECTRUM_MONOMIAL_MAXDEGREE);
  switch (sp->assembly) {
  case IMMIX_ASSEMBLY_BLOCK:
    PetscCall(MatCreateSeqDense(PETSC_COMM_SELF, s, s, NULL, &sp->Ablock));
    PetscCall(MatAssemblyBegin(sp->Ablock, MAT_FINAL_ASSEMBLY));
    PetscCall(MatAssemblyEnd(sp->Ablock, MAT_FINAL_ASSEMBLY));
    PetscCall(ImmixEPSCreateDense(sp->Ablock, s, &sp->epsblock));
    break;
  case IMMIX_ASSEMBLY_SECTOR:
    sp->nsector = PetscMin(sp->N, d == 1 ? 1 : sp->N) + 1;
    PetscCall(PetscCalloc1(sp->nsector, &sp->Asec));
    PetscCall(PetscCalloc1(sp->nsector, &sp->epssec));
    for (PetscInt l = 0; l < sp->nsector; l++) {
      PetscInt n = ImmixSpectrumSectorSize(s, l, sp->N);
      PetscCall(MatCreateSeqDense(PETSC_COMM_SELF, n, n, NULL, &sp->Asec[l]));
      PetscCall(MatAssemblyBegin(sp->Asec[l], MAT_FINAL_ASSEMBLY));
      PetscCall(MatAssemblyEnd(sp->Asec[l], MAT_FINAL_ASSEMBLY));
      PetscCall(ImmixEPSCreateDense(sp->Asec[l], n, &sp->epssec[l]));
    }
    break;
  case IMMIX_ASSEMBLY_CARTESIAN:
    PetscCall(ImmixSpectrumCartesianSize(s, d, sp->N, &sp->csize));
    PetscCall(MatCreateSeqDense(PETSC_COMM_SELF, sp->csize, sp->csize, NULL, &sp->Acart));
    PetscCall(MatAssemblyBegin(sp->Acart, MAT_FINAL_ASSEMBLY));
    PetscCall(MatAssemblyEnd(sp->Acart, MAT_FINAL_ASSEMBLY));
    PetscCall(MatCreateVecs(sp->Acart, &sp->cxr, &sp->cxi));
    PetscCall(PetscMalloc1(sp->csize, &sp->cdeg));
    PetscCall(ImmixEPSCreateDense(sp->Acart, sp->csize, &sp->epscart));
    break;
  }
  sp->d = d;
  PetscFunctionReturn(0);
}

/*@
   ImmixSpectrumSetUp - creates the Mat/EPS objects of the assembly for dimension d

   Collective

   Input Parameters:
+  sp - the object
-  d - the dimension (1..IMMIX_MAXD)

   Notes:
   Called by ImmixSpectrumCompute() when needed; the objects are recreated when d or the
   number of species changes.  Each EPS is a dense nonsymmetric LAPACK solve of all
   eigenvalues, then configured from -eps_*.

   Errors: PETSC_ERR_USER_INPUT for d outside [1, IMMIX_MAXD] or a degree > 15 other than
   with the block assembly in the sonine basis.

.seealso: ImmixSpectrumCompute()
@*/
PetscErrorCode ImmixSpectrumSetUp(ImmixSpectrum sp, PetscInt d)
{
  PetscFunctionBegin;
  PetscCall(SpectrumSetUp(sp, d, sp->s));
  PetscFunctionReturn(0);
}

static PetscErrorCode PushMode(ImmixSpectrum sp, PetscInt q, PetscInt ell, PetscReal re, PetscReal im, PetscInt mult)
{
  ImmixMode *m;

  PetscFunctionBegin;
  if (sp->nmodes == sp->maxmodes) {
    sp->maxmodes = PetscMax(64, 2 * sp->maxmodes);
    PetscCall(PetscRealloc(sizeof(ImmixMode) * sp->maxmodes, &sp->modes));
  }
  m = &sp->modes[sp->nmodes++];
  PetscCall(PetscMemzero(m, sizeof(*m)));
  m->degree       = q;
  m->ell          = ell;
  m->re           = re;
  m->im           = im;
  m->multiplicity = mult;
  PetscCall(PetscStrcpy(m->name, "kinetic"));
  PetscFunctionReturn(0);
}

static PetscErrorCode SolveEPS(EPS eps, ImmixSpectrum sp, PetscInt q, PetscInt ell, PetscInt mult)
{
  PetscInt nconv;

  PetscFunctionBegin;
  PetscCall(EPSSolve(eps));
  PetscCall(EPSGetConverged(eps, &nconv));
  for (PetscInt k = 0; k < nconv; k++) {
    PetscScalar kr, ki;
    PetscCall(EPSGetEigenvalue(eps, k, &kr, &ki));
    PetscCall(PushMode(sp, q, ell, PetscRealPart(kr), PetscRealPart(ki), mult));
  }
  PetscFunctionReturn(0);
}

/* exact hydrodynamic values of block (q, ell) (docs/spectrum.md, "Hydrodynamic modes") */
static PetscInt HydroValues(PetscReal lambda, PetscInt s, PetscInt q, PetscInt ell, PetscInt d, PetscReal h[], const char *name[], PetscInt count[])
{
  if (q == 0) { /* one density per species */
    h[0]     = 0;
    name[0]  = "density";
    count[0] = s;
    return 1;
  }
  if (q == 1 && ell == 1) {
    h[0]     = -0.5 * lambda;
    name[0]  = "momentum";
    count[0] = 1;
    return 1;
  }
  if (q == 2 && ell == 0) {
    h[0]     = 0.5 * lambda;
    name[0]  = "temperature";
    count[0] = 1;
    return 1;
  }
  return 0;
}

static const char *KineticName(PetscInt q, PetscInt ell)
{
  if (q == 1 && ell == 1) return "mass-flux";
  if (q == 2 && ell == 0) return "temperature-ratio";
  if (q == 2 && ell == 2) return "shear";
  if (q == 3 && ell == 1) return "heat-flux";
  return "kinetic";
}

/* label modes [first, last) of one block; count[] scales with multiplicity in cartesian */
static PetscErrorCode LabelBlock(ImmixSpectrum sp, PetscInt first, PetscInt last, PetscInt q, PetscInt ell, PetscInt copies)
{
  PetscReal   h[2];
  const char *nm[2];
  PetscInt    cnt[2], nh = HydroValues(sp->H.lambda, sp->s, q, ell, sp->d, h, nm, cnt);

  PetscFunctionBegin;
  for (PetscInt t = first; t < last; t++) PetscCall(PetscStrcpy(sp->modes[t].name, KineticName(q, ell)));
  for (PetscInt s = 0; s < nh; s++)
    for (PetscInt c = 0; c < cnt[s] * copies; c++) {
      PetscInt  best = -1;
      PetscReal bd   = PETSC_MAX_REAL;
      for (PetscInt t = first; t < last; t++) {
        PetscReal dist = PetscAbsReal(sp->modes[t].re - h[s]) + PetscAbsReal(sp->modes[t].im);
        if (!sp->modes[t].hydrodynamic && dist < bd) {
          bd   = dist;
          best = t;
        }
      }
      if (best >= 0) {
        sp->modes[best].hydrodynamic = PETSC_TRUE;
        PetscCall(PetscStrcpy(sp->modes[best].name, nm[s]));
      }
    }
  PetscFunctionReturn(0);
}

static PetscErrorCode Summarise(ImmixSpectrum sp)
{
  PetscFunctionBegin;
  sp->nblocks = 0;
  for (PetscInt t = 0; t < sp->nmodes; t++) {
    ImmixMode         *m = &sp->modes[t];
    ImmixBlockSummary *b = NULL;
    for (PetscInt s = 0; s < sp->nblocks; s++)
      if (sp->blocks[s].degree == m->degree && sp->blocks[s].ell == m->ell) b = &sp->blocks[s];
    if (!b) {
      if (sp->nblocks == sp->maxblocks) {
        sp->maxblocks = PetscMax(32, 2 * sp->maxblocks);
        PetscCall(PetscRealloc(sizeof(ImmixBlockSummary) * sp->maxblocks, &sp->blocks));
      }
      b = &sp->blocks[sp->nblocks++];
      PetscCall(PetscMemzero(b, sizeof(*b)));
      b->degree = m->degree;
      b->ell    = m->ell;
    }
    if (m->hydrodynamic) {
      b->hydro     = b->has_hydro ? PetscMax(b->hydro, m->re) : m->re;
      b->has_hydro = PETSC_TRUE;
    } else {
      b->kinetic     = b->has_kinetic ? PetscMax(b->kinetic, m->re) : m->re;
      b->has_kinetic = PETSC_TRUE;
    }
  }
  PetscFunctionReturn(0);
}

/*@
   ImmixSpectrumCompute - assembles and diagonalises A at a state point (logged as ImmixSpectrumSolve)

   Collective

   Input Parameters:
+  sp - the object
-  mix - the mixture

   Notes:
   Computes the HCS moment hierarchy, then the eigenvalues of every diagonal block (block),
   of every sector matrix (sector; the degree of a mode is matched to the diagonal blocks)
   or of the Cartesian matrix (cartesian; degree from the eigenvector, ell unresolved).
   Each mode is labelled: in each block the modes nearest the exact hydrodynamic values
   (density 0, momentum -lambda/2, temperature lambda/2) are the hydrodynamic ones, every
   other one is kinetic, named by its block (docs/spectrum.md).  Rates in units nu.  The objects are reused across calls.
   -spectrum_view views the result.

   Errors: those of ImmixSpectrumSetUp(), ImmixSpectrumSectorMatrix() and
   ImmixSpectrumCartesianMatrix() (moments that do not exist at this state point).

.seealso: ImmixSpectrumGetModes(), ImmixSpectrumGetBlocks(), ImmixSpectrumView()
@*/
PetscErrorCode ImmixSpectrumCompute(ImmixSpectrum sp, const ImmixMixture *mix)
{
  PetscInt nmax = PetscMin(IMMIX_HIERARCHY_MAXN, PetscMax(1, sp->N / 2)), lmax = mix->d == 1 ? PetscMin(1, sp->N) : sp->N;

  PetscFunctionBegin;
  PetscValidHeaderSpecific(sp, IMMIX_SPECTRUM_CLASSID, 1);
  PetscCall(PetscLogEventBegin(IMMIX_SPECTRUM_Solve, sp, 0, 0, 0));
  PetscCall(SpectrumSetUp(sp, mix->d, mix->s));
  if (sp->basis == IMMIX_BASIS_MONOMIAL) PetscCall(ImmixHierarchyComputeMonomial(mix, nmax, &sp->H)); /* the engine throughout */
  else PetscCall(ImmixHierarchyCompute(mix, nmax, &sp->H));
  sp->nmodes = 0;
  switch (sp->assembly) {
  case IMMIX_ASSEMBLY_BLOCK:
    for (PetscInt q = 0; q <= sp->N; q++)
      for (PetscInt ell = q % 2; ell <= PetscMin(q, lmax); ell += 2) {
        PetscReal A[IMMIX_MAXS][IMMIX_MAXS];
        PetscInt  first = sp->nmodes;
        PetscCall(ImmixSpectrumDiagonalBlock(mix, &sp->H, sp->basis, q, ell, A));
        for (PetscInt i = 0; i < mix->s; i++)
          for (PetscInt j = 0; j < mix->s; j++) PetscCall(MatSetValue(sp->Ablock, i, j, A[i][j], INSERT_VALUES));
        PetscCall(MatAssemblyBegin(sp->Ablock, MAT_FINAL_ASSEMBLY));
        PetscCall(MatAssemblyEnd(sp->Ablock, MAT_FINAL_ASSEMBLY));
        PetscCall(EPSSetOperators(sp->epsblock, sp->Ablock, NULL));
        PetscCall(SolveEPS(sp->epsblock, sp, q, ell, ImmixHarmonicDimension(mix->d, ell)));
        PetscCall(LabelBlock(sp, first, sp->nmodes, q, ell, 1));
      }
    break;
  case IMMIX_ASSEMBLY_SECTOR:
    for (PetscInt ell = 0; ell <= lmax; ell++) {
      PetscInt first = sp->nmodes;
      PetscCall(ImmixSpectrumSectorMatrix(mix, &sp->H, ell, sp->N, sp->Asec[ell]));
      PetscCall(EPSSetOperators(sp->epssec[ell], sp->Asec[ell], NULL));
      PetscCall(SolveEPS(sp->epssec[ell], sp, -1, ell, ImmixHarmonicDimension(mix->d, ell)));
      /* the degree of an eigenvalue: the lowest degree present in its eigenvector (the
         matrix is lower triangular by degree); found by matching with the diagonal blocks */
      for (PetscInt t = first; t < sp->nmodes; t++) {
        PetscReal bd = PETSC_MAX_REAL;
        for (PetscInt q = ell; q <= sp->N; q += 2) {
          PetscReal A[IMMIX_MAXS][IMMIX_MAXS], ev[IMMIX_MAXS], im[IMMIX_MAXS];
          PetscCall(ImmixSpectrumDiagonalBlock(mix, &sp->H, sp->basis, q, ell, A));
          PetscCall(ImmixEigenvalues(mix->s, IMMIX_MAXS, &A[0][0], ev, im));
          for (PetscInt s = 0; s < mix->s; s++) {
            PetscReal dist = PetscAbsReal(ev[s] - sp->modes[t].re) + PetscAbsReal(PetscAbsReal(im[s]) - PetscAbsReal(sp->modes[t].im));
            if (dist < bd) {
              bd                    = dist;
              sp->modes[t].degree = q;
            }
          }
        }
      }
      /* sort the sector's modes by degree (stable) so each block is contiguous */
      for (PetscInt t = first + 1; t < sp->nmodes; t++)
        for (PetscInt u = t; u > first && sp->modes[u - 1].degree > sp->modes[u].degree; u--) {
          ImmixMode tmp     = sp->modes[u];
          sp->modes[u]      = sp->modes[u - 1];
          sp->modes[u - 1]  = tmp;
        }
      for (PetscInt t = first; t < sp->nmodes;) {
        PetscInt u = t;
        while (u < sp->nmodes && sp->modes[u].degree == sp->modes[t].degree) u++;
        PetscCall(LabelBlock(sp, t, u, sp->modes[t].degree, ell, 1));
        t = u;
      }
    }
    break;
  case IMMIX_ASSEMBLY_CARTESIAN: {
    PetscInt nconv, first = 0;
    PetscCall(ImmixSpectrumCartesianMatrix(mix, &sp->H, sp->N, sp->Acart, sp->cdeg));
    PetscCall(EPSSetOperators(sp->epscart, sp->Acart, NULL));
    PetscCall(EPSSolve(sp->epscart));
    PetscCall(EPSGetConverged(sp->epscart, &nconv));
    for (PetscInt k = 0; k < nconv; k++) {
      PetscScalar        kr, ki;
      const PetscScalar *xr, *xi;
      PetscReal          vmax = 0;
      PetscInt           q    = sp->N;
      PetscCall(EPSGetEigenpair(sp->epscart, k, &kr, &ki, sp->cxr, sp->cxi));
      PetscCall(VecGetArrayRead(sp->cxr, &xr));
      PetscCall(VecGetArrayRead(sp->cxi, &xi));
      for (PetscInt r = 0; r < sp->csize; r++) vmax = PetscMax(vmax, PetscAbsScalar(xr[r]) + PetscAbsScalar(xi[r]));
      for (PetscInt r = 0; r < sp->csize; r++) /* lowest degree present in the eigenvector */
        if (PetscAbsScalar(xr[r]) + PetscAbsScalar(xi[r]) > 1e-8 * vmax) q = PetscMin(q, sp->cdeg[r]);
      PetscCall(VecRestoreArrayRead(sp->cxr, &xr));
      PetscCall(VecRestoreArrayRead(sp->cxi, &xi));
      PetscCall(PushMode(sp, q, -1, PetscRealPart(kr), PetscRealPart(ki), 1));
    }
    /* sort by degree, label per degree (momentum: d copies; ell unresolved) */
    for (PetscInt t = 1; t < sp->nmodes; t++)
      for (PetscInt u = t; u > 0 && sp->modes[u - 1].degree > sp->modes[u].degree; u--) {
        ImmixMode tmp    = sp->modes[u];
        sp->modes[u]     = sp->modes[u - 1];
        sp->modes[u - 1] = tmp;
      }
    for (PetscInt t = first; t < sp->nmodes;) {
      PetscInt u = t, q = sp->modes[t].degree;
      while (u < sp->nmodes && sp->modes[u].degree == q) u++;
      PetscCall(LabelBlock(sp, t, u, q, q == 2 ? 0 : q % 2, q == 1 ? mix->d : 1));
      for (PetscInt s = t; s < u; s++)
        if (!sp->modes[s].hydrodynamic) PetscCall(PetscStrcpy(sp->modes[s].name, "kinetic"));
      t = u;
    }
  } break;
  }
  PetscCall(Summarise(sp));
  PetscCall(PetscLogEventEnd(IMMIX_SPECTRUM_Solve, sp, 0, 0, 0));
  if (sp->view) PetscCall(PetscObjectViewFromOptions((PetscObject)sp, NULL, "-spectrum_view"));
  PetscFunctionReturn(0);
}

/*@C
   ImmixSpectrumView - prints the truncation (degree, assembly, basis) and, once computed, every mode

   Collective

   Input Parameters:
+  sp - the spectrum
-  v - an ASCII viewer (NULL: standard output of its communicator)

   Notes:
   One line per mode: block q, ell, the eigenvalue in units nu, the label and whether it is
   hydrodynamic.  -spectrum_view calls it after each ImmixSpectrumCompute().

.seealso: ImmixSpectrumCompute(), ImmixSpectrumGetModes(), ImmixSpectrumSetFromOptions()
@*/
PetscErrorCode ImmixSpectrumView(ImmixSpectrum sp, PetscViewer v)
{
  PetscBool ascii;

  PetscFunctionBegin;
  PetscValidHeaderSpecific(sp, IMMIX_SPECTRUM_CLASSID, 1);
  if (!v) v = PETSC_VIEWER_STDOUT_(PetscObjectComm((PetscObject)sp));
  PetscCall(PetscObjectTypeCompare((PetscObject)v, PETSCVIEWERASCII, &ascii));
  if (!ascii) PetscFunctionReturn(0);
  PetscCall(PetscViewerASCIIPrintf(v, "ImmixSpectrum: degree <= %" PetscInt_FMT ", %s assembly, %s basis; %" PetscInt_FMT " modes (eigenvalues in units nu)\n", sp->N, ImmixSpectrumAssemblies[sp->assembly], ImmixSpectrumBases[sp->basis], sp->nmodes));
  PetscCall(PetscViewerASCIIPushTab(v));
  for (PetscInt k = 0; k < sp->nmodes; k++) {
    const ImmixMode *m = &sp->modes[k];
    PetscCall(PetscViewerASCIIPrintf(v, "q = %" PetscInt_FMT " ell = %" PetscInt_FMT ": %.12g%+.12gi  %s%s\n", m->degree, m->ell, (double)m->re, (double)m->im, m->name, m->hydrodynamic ? " (hydrodynamic)" : ""));
  }
  PetscCall(PetscViewerASCIIPopTab(v));
  PetscFunctionReturn(0);
}

/*@
   ImmixSpectrumGetModes - the modes of the last ImmixSpectrumCompute()

   Not collective

   Input Parameter:
.  sp - the object

   Output Parameters:
+  n - the number of modes
-  m - the modes (borrowed; valid until the next Compute or Destroy): block (q, ell),
       eigenvalue re + i im in units nu, hydrodynamic flag, name, multiplicity

.seealso: ImmixSpectrumCompute(), ImmixSpectrumGetBlocks()
@*/
PetscErrorCode ImmixSpectrumGetModes(ImmixSpectrum sp, PetscInt *n, const ImmixMode **m)
{
  PetscFunctionBegin;
  *n = sp->nmodes;
  *m = sp->modes;
  PetscFunctionReturn(0);
}

/*@
   ImmixSpectrumGetBlocks - one summary per block (q, ell) of the last ImmixSpectrumCompute()

   Not collective

   Input Parameter:
.  sp - the object

   Output Parameters:
+  n - the number of blocks
-  b - the summaries (borrowed): the block's hydrodynamic rate (the slowest if several) and
       its slowest kinetic rate (largest real part), each with a flag

.seealso: ImmixSpectrumGetModes()
@*/
PetscErrorCode ImmixSpectrumGetBlocks(ImmixSpectrum sp, PetscInt *n, const ImmixBlockSummary **b)
{
  PetscFunctionBegin;
  *n = sp->nblocks;
  *b = sp->blocks;
  PetscFunctionReturn(0);
}

/*@
   ImmixSpectrumGetHierarchy - the HCS moment hierarchy of the last ImmixSpectrumCompute()

   Not collective

   Input Parameter:
.  sp - the object

   Output Parameter:
.  H - the hierarchy (borrowed)

.seealso: ImmixHierarchyCompute(), ImmixSpectrumCompute()
@*/
PetscErrorCode ImmixSpectrumGetHierarchy(ImmixSpectrum sp, const ImmixHierarchy **H)
{
  PetscFunctionBegin;
  *H = &sp->H;
  PetscFunctionReturn(0);
}
