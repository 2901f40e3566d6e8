/*
   The Maxwellian-approximation pair frequency of inelastic hard spheres (d >= 2): the one
   place this formula lives.  The hard-sphere type uses it for the Maxwellian-approximation
   cooling rates and the improved Maxwell model as its collision frequencies (GA05).

   For Maxwellians f_i, f_j at temperatures T_i, T_j the hard-sphere partial cooling rate is
     zeta_i = K_d sum_j n_j mu_ji sigma_ij^(d-1) (1+alpha_ij) sqrt(2 (T_i/m_i + T_j/m_j))
              [1 - (mu_ji/2)(1+alpha_ij)(1 + m_i T_j/(m_j T_i))],
     K_d = 4 pi^((d-1)/2) / (d Gamma(d/2)),
   and an IMM with pair frequencies omega_ij has zeta_i = (2/d) sum_j omega_ij mu_ji (1+alpha_ij)
   [the same bracket].  Term by term:
     omega_ij = (d/2) K_d n_j sigma_ij^(d-1) sqrt(2 (T_i/m_i + T_j/m_j)),
   which in the units n = T = m_s = sigma_s = 1, time 1/nu_HS, nu_HS = n sigma_s^(d-1) sqrt(2T/m_s)
   (immix/collision.h) is
     omega_ij = (d/2) K_d x_j sigma_ij^(d-1) sqrt(T_i/m_i + T_j/m_j).          (HS.1)
*/
#include <immix/collision.h>
#include <gsl/gsl_sf_gamma.h>

/* K_d = 4 pi^((d-1)/2) / (d Gamma(d/2)): d = 2 gives 2 sqrt(pi), d = 3 gives 8 sqrt(pi)/3 */
PetscReal ImmixHardSpheresKd(PetscInt d)
{
  return 4.0 * PetscPowReal(PETSC_PI, 0.5 * (d - 1)) / (d * gsl_sf_gamma(0.5 * d));
}

/* w_ij = omega_ij/x_j of HS.1 and its temperature derivatives (the improved Maxwell model's
   rates, immix/multi.h): with S_ij = T_i/m_i + T_j/m_j,
     d w_ij/d T_i = w_ij/(2 m_i S_ij)  (i != j, T_j fixed),   d w_ii/d T_i = w_ii/(2 T_i).     (HS.2) */
PetscErrorCode ImmixHardSpheresPairRates(const ImmixMixture *mix, const PetscReal T[], ImmixMultiRates *r)
{
  const PetscInt s = mix->s, d = mix->d;
  PetscReal      Kd;

  PetscFunctionBegin;
  PetscCheck(d >= 2, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "option -d %" PetscInt_FMT ": hard-sphere pair frequencies (hard spheres, improved Maxwell model) need dimension d >= 2", d);
  Kd = ImmixHardSpheresKd(d);
  for (PetscInt i = 0; i < s; i++) {
    PetscCheck(T[i] > 0 && PetscIsNormalReal(T[i]), PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "hard-sphere pair frequency: temperature T_%" PetscInt_FMT "/T = %g must be positive and finite", i + 1, (double)T[i]);
    for (PetscInt j = 0; j < s; j++) {
      PetscReal S = T[i] / mix->m[i] + T[j] / mix->m[j];
      r->w[i][j]    = 0.5 * d * Kd * mix->chi[i][j] * PetscPowRealInt(mix->sigmaij[i][j], d - 1) * PetscSqrtReal(S); /* HS.1 / x_j */
      r->dwdT[i][j] = i == j ? r->w[i][j] / (2 * T[i]) : r->w[i][j] / (2 * mix->m[i] * S);           /* HS.2 */
    }
  }
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixHardSpheresPairFrequencies(const ImmixMixture *mix, const PetscReal T[], PetscReal omega[][IMMIX_MAXS])
{
  ImmixMultiRates r;

  PetscFunctionBegin;
  PetscCall(ImmixHardSpheresPairRates(mix, T, &r));
  for (PetscInt i = 0; i < mix->s; i++)
    for (PetscInt j = 0; j < mix->s; j++) omega[i][j] = mix->x[j] * r.w[i][j]; /* HS.1 */
  PetscFunctionReturn(0);
}
