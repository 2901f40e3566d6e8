#ifndef IMMIX_RDF_H
#define IMMIX_RDF_H
/*
   Pair correlation at contact chi_ij of a dense mixture (Enskog theory, docs/enskog.md) as
   registered types, in the manner of KSPRegister: a PetscFunctionList of create functions,
   each filling the operations table of its type.  The mixture (immix/mixture.h) selects one
   with -rdf (field rdf[], "" = the default of its dimension) and ImmixMixtureSetUp fills
   mix->chi[i][j] from it at the packing fraction mix->phi.

   Types (docs/enskog.md gives the sources and the checks):
     bmcsl            d = 3, Boublik-Mansoori-Carnahan-Starling-Leland (the form of GHD and
                      MFIX): chi_ij = 1/(1-phi) + (3/2) phi z_ij/(1-phi)^2
                      + (1/2) phi^2 z_ij^2/(1-phi)^3, z_ij = (s_i s_j/s_ij) M2/M3;
                      one species: Carnahan-Starling (1 - phi/2)/(1-phi)^3
     jenkins_mancini  d = 2, Jenkins & Mancini (1987): chi_ij = 1/(1-phi)
                      + (9/16) phi z_ij/(1-phi)^2, z_ij = (s_i s_j/s_ij) M1/M2;
                      one species: Henderson (1 - 7 phi/16)/(1-phi)^2
   with M_l = sum_k x_k s_k^l, s_ij = (s_i + s_j)/2.  Each type is defined in one dimension
   and refuses packing fractions phi >= its limit phi_max (random close packing: 0.64 in
   d = 3, 0.82 in d = 2).
*/
#include <immix/mixture.h>

typedef const char *ImmixRDFType;
#define IMMIX_RDF_BMCSL           "bmcsl"
#define IMMIX_RDF_JENKINS_MANCINI "jenkins_mancini"

/* the operations table a type's create function fills */
typedef struct {
  PetscInt    d;       /* the dimension the form is defined in                          */
  PetscReal   phi_max; /* packing fractions phi >= phi_max are refused                  */
  const char *source;  /* one-line reference (shown by ImmixMixtureView)                */
  /* chi_ij (i, j < s) of s species with mole fractions x_k and diameters sigma_k (any
     common unit) at packing fraction phi, 0 <= phi < phi_max */
  PetscErrorCode (*contact)(PetscInt s, const PetscReal x[], const PetscReal sigma[], PetscReal phi, PetscReal chi[][IMMIX_MAXS]);
} ImmixRDFOps;

PetscErrorCode ImmixRDFRegister(const char name[], PetscErrorCode (*create)(ImmixRDFOps *));
PetscErrorCode ImmixRDFRegisterAll(void);
/* the operations of a registered type; an unknown name is an error naming the registered ones */
PetscErrorCode ImmixRDFGetOps(ImmixRDFType type, ImmixRDFOps *ops);
/* the default type of dimension d (bmcsl in d = 3, jenkins_mancini in d = 2); NULL if none */
PetscErrorCode ImmixRDFGetDefault(PetscInt d, ImmixRDFType *type);
/* chi_ij at contact by a type (NULL or "": the default of d), with the checks of the mixture:
   the type must exist and be defined in d, 0 <= phi < phi_max (one-line errors naming them) */
PetscErrorCode ImmixRDFContact(ImmixRDFType type, PetscInt d, PetscInt s, const PetscReal x[], const PetscReal sigma[], PetscReal phi, PetscReal chi[][IMMIX_MAXS]);

#endif
