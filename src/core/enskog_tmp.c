/*
   TEMPORARY (branch enskog-ns): the pair correlation at contact chi_ij and n sigma_s^d of a
   mixture at packing fraction phi, so that the Enskog transport can be coded before the
   registered -rdf types of branch enskog-hcs land.  At the merge this whole file is replaced
   by that branch's RDF (ImmixMixtureSetUp calls ImmixEnskogTmpSetChi only).

     d = 3 (BMCSL type, the chi_ij of GHD / MFIX chi_ij_GHD.f):
       chi_ij = 1/(1-phi) + (3/2) phi/(1-phi)^2 (s_i s_j/s_ij) M2/M3
                + (1/2) phi^2/(1-phi)^3 (s_i s_j/s_ij)^2 (M2/M3)^2,   M_l = sum_k x_k s_k^l;
     d = 2 (Jenkins & Mancini 1987):
       chi_ij = 1/(1-phi) + (9/16) phi/(1-phi)^2 (s_i s_j M1)/(s_ij M2).
   One species: Carnahan-Starling (1 - phi/2)/(1-phi)^3 and Henderson (1 - 7 phi/16)/(1-phi)^2.
   n sigma_s^d = phi/(v_d sum_i x_i s_i^d), v_d = pi^(d/2)/(2^d Gamma(d/2+1)).
*/
#include "enskog_tmp.h"
#include <gsl/gsl_sf_gamma.h>

PetscErrorCode ImmixEnskogTmpSetChi(ImmixMixture *mix)
{
  const PetscInt s = mix->s, d = mix->d;
  const PetscReal phi = mix->phi;
  PetscReal      M[4] = {0, 0, 0, 0}, Md = 0, vd;

  PetscFunctionBegin;
  PetscCheck(phi >= 0 && phi < 1, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "packing fraction phi = %g must be in [0, 1)", (double)phi);
  PetscCheck(phi == 0 || d == 2 || d == 3, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "packing fraction phi = %g: no pair correlation at contact in dimension d = %" PetscInt_FMT " (d = 2, 3)", (double)phi, d);
  for (PetscInt k = 0; k < s; k++) {
    for (PetscInt l = 1; l <= 3; l++) M[l] += mix->x[k] * PetscPowRealInt(mix->sigma[k], l);
    Md += mix->x[k] * PetscPowRealInt(mix->sigma[k], d);
  }
  vd       = d == 3 ? PETSC_PI / 6 : (d == 2 ? PETSC_PI / 4 : PetscPowReal(PETSC_PI, 0.5 * d) / (PetscPowRealInt(2.0, d) * gsl_sf_gamma(0.5 * d + 1)));
  mix->nsd = phi / (vd * Md);
  for (PetscInt i = 0; i < s; i++)
    for (PetscInt j = 0; j < s; j++) {
      PetscReal g = mix->sigma[i] * mix->sigma[j] / mix->sigmaij[i][j], e = 1 - phi;
      if (phi == 0) mix->chi[i][j] = 1;
      else if (d == 3) {
        PetscReal z = g * M[2] / M[3];
        mix->chi[i][j] = 1 / e + 1.5 * phi / (e * e) * z + 0.5 * phi * phi / (e * e * e) * z * z;
      } else mix->chi[i][j] = 1 / e + 9.0 / 16.0 * phi / (e * e) * g * M[1] / M[2];
    }
  PetscFunctionReturn(0);
}
