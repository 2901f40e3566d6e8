/*
   Dense mixtures (Enskog theory, docs/enskog.md): the registry of pair correlations at
   contact chi_ij (include/immix/rdf.h), the mixture's dense quantities (chi_ij, n sigma_s^d),
   the contact factor chi_ij sigma_ij^(d-1) of every hard-sphere pair rate and the equation of
   state.
*/
#include <immix/rdf.h>
#include "immiximpl.h"
#include <gsl/gsl_sf_gamma.h>
#include <string.h>

static PetscFunctionList ImmixRDFList       = NULL;
static PetscBool         ImmixRDFRegistered = PETSC_FALSE;

static PetscErrorCode ImmixRDFFinalizePackage(void)
{
  PetscFunctionBegin;
  PetscCall(PetscFunctionListDestroy(&ImmixRDFList));
  ImmixRDFRegistered = PETSC_FALSE;
  PetscFunctionReturn(0);
}

/* M_l = sum_k x_k sigma_k^l */
static PetscReal Moment(PetscInt s, const PetscReal x[], const PetscReal sigma[], PetscInt l)
{
  PetscReal M = 0;
  for (PetscInt k = 0; k < s; k++) M += x[k] * PetscPowRealInt(sigma[k], l);
  return M;
}

/* E.1 (d = 3, BMCSL; Boublik 1970, Mansoori et al. 1971; the form of GHD 2007 and MFIX):
   chi_ij = 1/(1-phi) + (3/2) phi z/(1-phi)^2 + (1/2) phi^2 z^2/(1-phi)^3, z = (s_i s_j/s_ij) M2/M3 */
static PetscErrorCode ContactBMCSL(PetscInt s, const PetscReal x[], const PetscReal sigma[], PetscReal phi, PetscReal chi[][IMMIX_MAXS])
{
  const PetscReal r = Moment(s, x, sigma, 2) / Moment(s, x, sigma, 3), e = 1 - phi;

  PetscFunctionBegin;
  for (PetscInt i = 0; i < s; i++)
    for (PetscInt j = 0; j < s; j++) {
      PetscReal z = sigma[i] * sigma[j] / (0.5 * (sigma[i] + sigma[j])) * r;
      chi[i][j]   = 1 / e + 1.5 * phi * z / (e * e) + 0.5 * phi * phi * z * z / (e * e * e);
    }
  PetscFunctionReturn(0);
}

/* E.2 (d = 2, Jenkins & Mancini 1987): chi_ij = 1/(1-phi) + (9/16) phi z/(1-phi)^2, z = (s_i s_j/s_ij) M1/M2 */
static PetscErrorCode ContactJenkinsMancini(PetscInt s, const PetscReal x[], const PetscReal sigma[], PetscReal phi, PetscReal chi[][IMMIX_MAXS])
{
  const PetscReal r = Moment(s, x, sigma, 1) / Moment(s, x, sigma, 2), e = 1 - phi;

  PetscFunctionBegin;
  for (PetscInt i = 0; i < s; i++)
    for (PetscInt j = 0; j < s; j++) {
      PetscReal z = sigma[i] * sigma[j] / (0.5 * (sigma[i] + sigma[j])) * r;
      chi[i][j]   = 1 / e + 0.5625 * phi * z / (e * e);
    }
  PetscFunctionReturn(0);
}

static PetscErrorCode ImmixRDFCreate_BMCSL(ImmixRDFOps *ops)
{
  PetscFunctionBegin;
  ops->d       = 3;
  ops->phi_max = 0.64; /* random close packing of spheres */
  ops->source  = "Boublik (1970), Mansoori, Carnahan, Starling & Leland (1971); as in Garzo, Hrenya & Dufty (2007) and MFIX";
  ops->contact = ContactBMCSL;
  PetscFunctionReturn(0);
}

static PetscErrorCode ImmixRDFCreate_JenkinsMancini(ImmixRDFOps *ops)
{
  PetscFunctionBegin;
  ops->d       = 2;
  ops->phi_max = 0.82; /* random close packing of disks */
  ops->source  = "Jenkins & Mancini, J. Appl. Mech. 54, 27 (1987); one species: Henderson (1975)";
  ops->contact = ContactJenkinsMancini;
  PetscFunctionReturn(0);
}

/*@C
   ImmixRDFRegisterAll - registers the built-in pair correlations at contact (-rdf types:
   bmcsl in d = 3, jenkins_mancini in d = 2); called once by ImmixInitializePackage()

   Not collective

.seealso: ImmixRDFContact()
@*/
PetscErrorCode ImmixRDFRegisterAll(void)
{
  PetscFunctionBegin;
  if (ImmixRDFRegistered) PetscFunctionReturn(0);
  ImmixRDFRegistered = PETSC_TRUE;
  PetscCall(PetscRegisterFinalize(ImmixRDFFinalizePackage));
  PetscCall(PetscFunctionListAdd(&ImmixRDFList, IMMIX_RDF_BMCSL, ImmixRDFCreate_BMCSL));
  PetscCall(PetscFunctionListAdd(&ImmixRDFList, IMMIX_RDF_JENKINS_MANCINI, ImmixRDFCreate_JenkinsMancini));
  PetscFunctionReturn(0);
}

/*@C
   ImmixRDFRegister - adds a pair correlation at contact, selectable by -rdf name

   Input: name - its name; create - fills the operations table (immix/rdf.h ImmixRDFOps)
@*/
PetscErrorCode ImmixRDFRegister(const char name[], PetscErrorCode (*create)(ImmixRDFOps *))
{
  PetscFunctionBegin;
  PetscCall(ImmixRDFRegisterAll()); /* the list is freed at PetscFinalize from the first registration on */
  PetscCall(PetscFunctionListAdd(&ImmixRDFList, name, create));
  PetscFunctionReturn(0);
}

/* "name (d = D)" of a registered type, for error messages */
static PetscErrorCode TypeLabel(const char name[], char buf[], size_t len)
{
  PetscErrorCode (*create)(ImmixRDFOps *) = NULL;
  ImmixRDFOps ops;

  PetscFunctionBegin;
  PetscCall(PetscFunctionListFind(ImmixRDFList, name, &create));
  PetscCall(PetscMemzero(&ops, sizeof(ops)));
  if (create) PetscCall((*create)(&ops));
  PetscCall(PetscSNPrintf(buf, len, "%s (d = %" PetscInt_FMT ")", name, ops.d));
  PetscFunctionReturn(0);
}

static PetscErrorCode TypeNames(char names[], size_t len)
{
  PetscFunctionBegin;
  PetscCall(ImmixFunctionListNames(ImmixRDFList, TypeLabel, names, len));
  PetscFunctionReturn(0);
}

/*@C
   ImmixRDFGetOps - the operations table of a registered pair correlation

   Errors: PETSC_ERR_USER_INPUT for a name not registered, naming the registered ones
@*/
PetscErrorCode ImmixRDFGetOps(ImmixRDFType type, ImmixRDFOps *ops)
{
  PetscErrorCode (*create)(ImmixRDFOps *) = NULL;

  PetscFunctionBegin;
  PetscCall(ImmixRDFRegisterAll());
  PetscCall(PetscMemzero(ops, sizeof(*ops)));
  PetscCall(PetscFunctionListFind(ImmixRDFList, type, &create));
  if (!create) {
    char names[256];
    PetscCall(TypeNames(names, sizeof(names)));
    SETERRQ(PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "-rdf %s: unknown pair correlation at contact; registered: %s", type, names);
  }
  PetscCall((*create)(ops));
  PetscFunctionReturn(0);
}

/*@C
   ImmixRDFGetDefault - the pair correlation used in dimension d when -rdf is not given:
   bmcsl for d = 3, jenkins_mancini for d = 2, NULL for other dimensions
@*/
PetscErrorCode ImmixRDFGetDefault(PetscInt d, ImmixRDFType *type)
{
  PetscFunctionBegin;
  *type = d == 3 ? IMMIX_RDF_BMCSL : (d == 2 ? IMMIX_RDF_JENKINS_MANCINI : NULL);
  PetscFunctionReturn(0);
}

/* the type to use ("" or NULL: the default of d) and its operations, checked against d */
static PetscErrorCode ResolveType(ImmixRDFType type, PetscInt d, ImmixRDFType *used, ImmixRDFOps *ops)
{
  PetscFunctionBegin;
  *used = type;
  if (!type || !type[0]) {
    char names[256];
    PetscCall(ImmixRDFGetDefault(d, used));
    if (!*used) {
      PetscCall(ImmixRDFRegisterAll());
      PetscCall(TypeNames(names, sizeof(names)));
      SETERRQ(PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "-packing_fraction: no pair correlation at contact is defined for d = %" PetscInt_FMT "; registered: %s", d, names);
    }
  }
  PetscCall(ImmixRDFGetOps(*used, ops));
  PetscCheck(ops->d == d, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "-rdf %s: this pair correlation is defined for d = %" PetscInt_FMT " only, not d = %" PetscInt_FMT, *used, ops->d, d);
  PetscFunctionReturn(0);
}

static PetscErrorCode CheckPhi(ImmixRDFType used, const ImmixRDFOps *ops, PetscInt d, PetscReal phi)
{
  PetscFunctionBegin;
  PetscCheck(phi >= 0 && PetscIsNormalReal(phi + 1), PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "packing fraction phi = %g must be a number >= 0 (-packing_fraction)", (double)phi);
  PetscCheck(phi < ops->phi_max, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "packing fraction phi = %g is at or above the close-packing limit %g of -rdf %s (d = %" PetscInt_FMT ")", (double)phi, (double)ops->phi_max, used, d);
  PetscFunctionReturn(0);
}

/*@C
   ImmixRDFContact - the pair correlation at contact chi_ij of an s-species mixture of hard
   disks or spheres at packing fraction phi

   Not collective

   Input Parameters:
+  type - the -rdf type (empty: the default of the dimension)
.  d - dimension
.  s - number of species
.  x - mole fractions
.  sigma - diameters
-  phi - the total packing fraction, 0 <= phi < the type's close-packing limit

   Output Parameter:
.  chi - chi_ij (symmetric; 1 at phi = 0)

   Errors: PETSC_ERR_USER_INPUT for an unknown type, a type not defined in dimension d, phi < 0
   or phi at or above the close-packing limit (one line naming the quantity)

.seealso: ImmixMixtureContactFactor(), docs/enskog.md E.1
@*/
PetscErrorCode ImmixRDFContact(ImmixRDFType type, PetscInt d, PetscInt s, const PetscReal x[], const PetscReal sigma[], PetscReal phi, PetscReal chi[][IMMIX_MAXS])
{
  ImmixRDFOps  ops;
  ImmixRDFType used;

  PetscFunctionBegin;
  PetscCall(ResolveType(type, d, &used, &ops));
  PetscCall(CheckPhi(used, &ops, d, phi));
  PetscCall((*ops.contact)(s, x, sigma, phi, chi));
  PetscFunctionReturn(0);
}

/* v_d, the volume of a sphere of unit diameter in d dimensions: pi^(d/2)/(2^d Gamma(d/2+1)) */
static PetscReal UnitSphereVolume(PetscInt d)
{
  return PetscPowReal(PETSC_PI, 0.5 * d) / (PetscPowRealInt(2.0, d) * gsl_sf_gamma(0.5 * d + 1));
}

/* called by ImmixMixtureSetUp (diameters already in units of sigma_s): chi_ij and
   n sigma_s^d.  The dilute mixture (phi = 0) needs no pair correlation and works in any d;
   an -rdf given explicitly is checked against d even then. */
PetscErrorCode ImmixMixtureSetUpDense(ImmixMixture *mix)
{
  const PetscInt s = mix->s, d = mix->d;

  PetscFunctionBegin;
  PetscCheck(mix->phi >= 0 && PetscIsNormalReal(mix->phi + 1), PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "packing fraction phi = %g must be a number >= 0 (-packing_fraction)", (double)mix->phi);
  for (PetscInt i = 0; i < IMMIX_MAXS; i++)
    for (PetscInt j = 0; j < IMMIX_MAXS; j++) mix->chi[i][j] = 1;
  mix->nsd = 0;
  if (mix->phi == 0) {
    if (mix->rdf[0]) {
      ImmixRDFOps  ops;
      ImmixRDFType used;
      PetscCall(ResolveType(mix->rdf, d, &used, &ops));
    }
    PetscFunctionReturn(0);
  }
  PetscCall(ImmixRDFContact(mix->rdf, d, s, mix->x, mix->sigma, mix->phi, mix->chi));
  mix->nsd = mix->phi / (UnitSphereVolume(d) * Moment(s, mix->x, mix->sigma, d));
  PetscFunctionReturn(0);
}

/*@
   ImmixMixtureContactFactor - the pair prefactor chi_ij sigma_ij^(d-1) of every hard-sphere
   collision rate (the dilute sigma_ij^(d-1) times the pair correlation at contact)

   Not collective

   Input Parameters:
+  mix - the mixture after ImmixMixtureSetUp() (chi_ij = 1 at phi = 0)
-  i, j - species (0-based)

   Notes:
   The one place of this formula: hs_integrals.c, pair_frequency.c and the DSMC kernels use it
   (docs/enskog.md E.2).

.seealso: ImmixRDFContact(), ImmixMixturePressure()
@*/
PetscReal ImmixMixtureContactFactor(const ImmixMixture *mix, PetscInt i, PetscInt j)
{
  return mix->chi[i][j] * PetscPowRealInt(mix->sigmaij[i][j], mix->d - 1); /* the dilute factor sigma_ij^(d-1) times chi_ij */
}

/*@
   ImmixMixturePressure - the Enskog equation of state p/(nT), kinetic plus collisional transfer,
   at given partial temperatures

   Not collective

   Input Parameters:
+  mix - the mixture after ImmixMixtureSetUp()
-  T - the partial temperatures T_i/T (impurities, x_i = 0, are skipped)

   Output Parameters:
+  p - p/(nT) = sum_i x_i T_i + B n sigma_s^d sum_ij mu_ji (1 + alpha_ij) x_i x_j sigma_ij^d chi_ij T_i,
       B = pi^(d/2)/(d Gamma(d/2)) (docs/enskog.md E.3, derived from the virial)
-  kin - the kinetic part sum_i x_i T_i (may be NULL)

   Errors: PETSC_ERR_ARG_OUTOFRANGE for a negative or non-finite T_i of a species with x_i > 0

.seealso: ImmixMixtureContactFactor()
@*/
PetscErrorCode ImmixMixturePressure(const ImmixMixture *mix, const PetscReal T[], PetscReal *p, PetscReal *kin)
{
  const PetscInt d = mix->d;
  PetscReal      pk = 0, pc = 0, B;

  PetscFunctionBegin;
  for (PetscInt i = 0; i < mix->s; i++) {
    if (mix->x[i] == 0) continue; /* an impurity carries no pressure (its T_i may be inf: ordered phase) */
    PetscCheck(T[i] >= 0 && PetscIsNormalReal(T[i] + 1), PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "pressure: partial temperature T_%" PetscInt_FMT "/T = %g must be finite and >= 0", i + 1, (double)T[i]);
    pk += mix->x[i] * T[i];
    for (PetscInt j = 0; j < mix->s; j++) pc += mix->mred[j][i] * (1 + mix->alpha[i][j]) * mix->x[i] * mix->x[j] * PetscPowRealInt(mix->sigmaij[i][j], d) * mix->chi[i][j] * T[i];
  }
  B  = PetscPowReal(PETSC_PI, 0.5 * d) / (d * gsl_sf_gamma(0.5 * d)); /* E.3 */
  *p = pk + B * mix->nsd * pc;
  if (kin) *kin = pk;
  PetscFunctionReturn(0);
}

/*@C
   ImmixMixtureCheckDilute - refuses a dense mixture (phi > 0) where a computation has no
   Enskog form yet

   Not collective

   Input Parameters:
+  mix - the mixture
-  what - the computation, for the one-line message

   Errors: PETSC_ERR_USER_INPUT naming -packing_fraction and what

.seealso: ImmixCollisionCheckPackingFraction()
@*/
PetscErrorCode ImmixMixtureCheckDilute(const ImmixMixture *mix, const char what[])
{
  PetscFunctionBegin;
  PetscCheck(mix->phi == 0, PETSC_COMM_SELF, PETSC_ERR_SUP, "%s not implemented at phi > 0 (-packing_fraction %g); at phi > 0 immix computes the homogeneous cooling state, the pressure and its DSMC (immix hcs, immix dsmc with -collision hard_spheres)", what, (double)mix->phi);
  PetscFunctionReturn(0);
}
