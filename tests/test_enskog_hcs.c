/*
   The dense homogeneous state (issue 18, docs/enskog.md): the pair correlations at contact of
   the -rdf registry, the Enskog HCS of inelastic hard spheres (pair rates times chi_ij) at
   Sonine orders 0 and 1, the equation of state, the homogeneous DSMC with chi_ij-scaled rates,
   and the refusals.  Every expected value is written here independently of src/: the
   single-species forms (Carnahan-Starling, Henderson), the mixture forms in the variables
   xi_l = v_d n sum_k x_k sigma_k^l of the literature, the exact limit of a point particle,
   the Maxwellian-approximation cooling rates with chi_ij, the virial with a quadrature of
   the angular integral.
*/
#include <immix/rdf.h>
#include <immix/collision.h>
#include <immix/hard_spheres.h>
#include <immix/dsmc_multi.h>
#include <immix/sys.h>
#include "check.h"

static PetscErrorCode Mix(PetscInt d, PetscInt s, const PetscReal m[], const PetscReal x[], const PetscReal au[], const PetscReal sg[], PetscReal phi, ImmixMixture *mix)
{
  PetscFunctionBegin;
  PetscCall(ImmixMixtureSetDefaults(mix));
  PetscCall(ImmixMixtureSetSpecies(mix, d, s, m, x, au));
  mix->phi = phi;
  PetscCall(ImmixMixtureSetDiameters(mix, sg));
  PetscFunctionReturn(0);
}

static PetscReal CarnahanStarling(PetscReal phi) { return (1 - phi / 2) / PetscPowRealInt(1 - phi, 3); }
static PetscReal Henderson(PetscReal phi) { return (1 - 7 * phi / 16) / PetscSqr(1 - phi); }

/* single species: the mixture forms reduce to CS (d = 3) and Henderson (d = 2), also for a
   binary of equal diameters (any masses); rounding only: 1e-14 relative */
static PetscErrorCode SingleSpecies(void)
{
  const PetscReal phis[] = {0.01, 0.1, 0.3, 0.5, 0.6};
  ImmixMixture    mix;
  char            name[128];

  PetscFunctionBegin;
  for (size_t k = 0; k < sizeof(phis) / sizeof(phis[0]); k++) {
    PetscCall(Mix(3, 1, (PetscReal[]){1}, (PetscReal[]){1}, (PetscReal[]){0.9}, (PetscReal[]){1}, phis[k], &mix));
    PetscCall(PetscSNPrintf(name, sizeof(name), "bmcsl one species phi = %g: Carnahan-Starling (1-phi/2)/(1-phi)^3", (double)phis[k]));
    CheckClose(name, mix.chi[0][0], CarnahanStarling(phis[k]), 1e-14, 0);
    PetscCall(Mix(2, 1, (PetscReal[]){1}, (PetscReal[]){1}, (PetscReal[]){0.9}, (PetscReal[]){1}, phis[k], &mix));
    PetscCall(PetscSNPrintf(name, sizeof(name), "jenkins_mancini one species phi = %g: Henderson (1-7phi/16)/(1-phi)^2", (double)phis[k]));
    CheckClose(name, mix.chi[0][0], Henderson(phis[k]), 1e-14, 0);
    PetscCall(Mix(3, 2, (PetscReal[]){3, 1}, (PetscReal[]){0.3, 0.7}, (PetscReal[]){0.9, 0.8, 0.7}, (PetscReal[]){2, 2}, phis[k], &mix));
    PetscCall(PetscSNPrintf(name, sizeof(name), "bmcsl equal diameters phi = %g: chi_12 = CS", (double)phis[k]));
    CheckClose(name, mix.chi[0][1], CarnahanStarling(phis[k]), 1e-14, 0);
  }
  /* the single-species number density: n sigma^3 = 6 phi/pi, n sigma^2 = 4 phi/pi */
  PetscCall(Mix(3, 1, (PetscReal[]){1}, (PetscReal[]){1}, (PetscReal[]){0.9}, (PetscReal[]){1}, 0.3, &mix));
  CheckClose("one species d = 3: n sigma^3 = 6 phi/pi", mix.nsd, 6 * 0.3 / PETSC_PI, 1e-14, 0);
  PetscCall(Mix(2, 1, (PetscReal[]){1}, (PetscReal[]){1}, (PetscReal[]){0.9}, (PetscReal[]){1}, 0.3, &mix));
  CheckClose("one species d = 2: n sigma^2 = 4 phi/pi", mix.nsd, 4 * 0.3 / PETSC_PI, 1e-14, 0);
  PetscFunctionReturn(0);
}

/* mixtures: the literature's forms in xi_l = v_d n sum_k x_k sigma_k^l (n from mix.nsd, so the
   density is checked too: xi_d must equal phi):
     d = 3 (Boublik; Mansoori et al.): 1/(1-xi3) + 3 xi2 S/(1-xi3)^2 + 2 xi2^2 S^2/(1-xi3)^3,
     d = 2 (Jenkins & Mancini):        1/(1-xi2) + (9/8) xi1 S/(1-xi2)^2,  S = s_i s_j/(s_i + s_j);
   and the exact limit of a point particle (sigma_1 -> 0) in a hard-sphere fluid,
   chi_1j -> 1/(1 - phi) (scaled-particle theory) */
static PetscErrorCode MixtureForms(void)
{
  const PetscReal m[3] = {0.5, 4, 1}, x[3] = {0.2, 0.3, 0.5}, au[6] = {0.9, 0.8, 0.7, 0.6, 0.95, 0.85}, sg[3] = {0.6, 2.5, 1};
  ImmixMixture    mix;
  PetscReal       worst = 0, phi = 0.35;

  PetscFunctionBegin;
  for (PetscInt d = 2; d <= 3; d++) {
    PetscReal xi[4] = {0, 0, 0, 0}, vd = d == 3 ? PETSC_PI / 6 : PETSC_PI / 4;
    char      name[128];
    PetscCall(Mix(d, 3, m, x, au, sg, phi, &mix));
    for (PetscInt l = 1; l <= d; l++)
      for (PetscInt k = 0; k < 3; k++) xi[l] += vd * mix.nsd * x[k] * PetscPowRealInt(mix.sigma[k], l);
    PetscCall(PetscSNPrintf(name, sizeof(name), "d = %d: xi_d = v_d n sum x_k sigma_k^d = phi", (int)d));
    CheckClose(name, xi[d], phi, 1e-14, 0);
    worst = 0;
    for (PetscInt i = 0; i < 3; i++)
      for (PetscInt j = 0; j < 3; j++) {
        PetscReal S = mix.sigma[i] * mix.sigma[j] / (mix.sigma[i] + mix.sigma[j]), e = 1 - xi[d], want;
        want        = d == 3 ? 1 / e + 3 * xi[2] * S / (e * e) + 2 * xi[2] * xi[2] * S * S / (e * e * e) : 1 / e + 9.0 / 8 * xi[1] * S / (e * e);
        worst       = PetscMax(worst, PetscAbsReal(mix.chi[i][j] / want - 1));
      }
    PetscCall(PetscSNPrintf(name, sizeof(name), "d = %d ternary: every chi_ij equals the %s form in xi_l (max rel. dev. %.1e)", (int)d, d == 3 ? "Boublik-Mansoori" : "Jenkins-Mancini", (double)worst));
    CheckTrue(name, worst < 1e-13);
    /* a point particle: relative deviation O(sigma_1) = 1e-9 */
    PetscCall(Mix(d, 2, (PetscReal[]){1, 1}, (PetscReal[]){0.5, 0.5}, (PetscReal[]){0.9, 0.9, 0.9}, (PetscReal[]){1e-9, 1}, phi, &mix));
    PetscCall(PetscSNPrintf(name, sizeof(name), "d = %d: point particle sigma_1 -> 0: chi_12 -> 1/(1-phi) (exact)", (int)d));
    CheckClose(name, mix.chi[0][1], 1 / (1 - phi), 1e-8, 0);
    PetscCall(PetscSNPrintf(name, sizeof(name), "d = %d: chi symmetric, chi_22 > chi_12 > chi_11 for sigma_2 > sigma_1", (int)d));
    CheckTrue(name, mix.chi[0][1] == mix.chi[1][0] && mix.chi[1][1] > mix.chi[0][1] && mix.chi[0][1] > mix.chi[0][0]);
  }
  PetscFunctionReturn(0);
}

/* Maxwellian-approximation cooling rate of species i with chi_ij, written out (HS.1 of
   src/collision/pair_frequency.c with the Enskog factor), units n = T = m_s = sigma_s = 1, time 1/nu_HS:
     zeta_i = K_d sum_j x_j mu_ji chi_ij sigma_ij^(d-1) (1+alpha_ij) sqrt(T_i/m_i + T_j/m_j)
              [1 - (mu_ji/2)(1+alpha_ij)(1 + m_i T_j/(m_j T_i))] */
static PetscReal ZetaMaxwellian(const ImmixMixture *mix, const PetscReal T[], PetscInt i)
{
  const PetscInt d  = mix->d;
  PetscReal      Kd = d == 3 ? 8 * PetscSqrtReal(PETSC_PI) / 3 : 2 * PetscSqrtReal(PETSC_PI), z = 0;
  for (PetscInt j = 0; j < mix->s; j++) {
    PetscReal mji = mix->m[j] / (mix->m[i] + mix->m[j]), a = 1 + mix->alpha[i][j], sij = 0.5 * (mix->sigma[i] + mix->sigma[j]);
    z += mix->x[j] * mji * mix->chi[i][j] * PetscPowRealInt(sij, d - 1) * a * PetscSqrtReal(T[i] / mix->m[i] + T[j] / mix->m[j]) * (1 - 0.5 * mji * a * (1 + mix->m[i] * T[j] / (mix->m[j] * T[i])));
  }
  return Kd * z;
}

/* phi -> 0 is the dilute code; equal diameters: chi common, T ratio and a2 independent of
   phi, zeta scaled by chi; unequal: the ratio moves in the direction of the chi weights */
static PetscErrorCode HCS(void)
{
  const PetscReal m[2] = {2.5, 1}, x[2] = {0.35, 0.65}, au[3] = {0.75, 0.85, 0.65};
  ImmixMixture    mix, dil;
  ImmixMultiHCS   h, h0;
  char            name[160];

  PetscFunctionBegin;
  for (PetscInt d = 2; d <= 3; d++)
    for (PetscInt M = 0; M <= 1; M++) {
      PetscReal chi;
      /* phi = 1e-15 against phi = 0: chi - 1 = O(1e-15), relative changes of that order */
      PetscCall(Mix(d, 2, m, x, au, (PetscReal[]){1.6, 1}, 0, &dil));
      PetscCall(Mix(d, 2, m, x, au, (PetscReal[]){1.6, 1}, 1e-15, &mix));
      PetscCall(ImmixHardSpheresHCS(&dil, M, &h0));
      PetscCall(ImmixHardSpheresHCS(&mix, M, &h));
      PetscCall(PetscSNPrintf(name, sizeof(name), "d = %d M = %d: phi -> 0 gives the dilute lambda, T_i, a2_i to 1e-12", (int)d, (int)M));
      CheckTrue(name, PetscAbsReal(h.lambda / h0.lambda - 1) < 1e-12 && PetscAbsReal(h.T[0] - h0.T[0]) < 1e-12 && PetscAbsReal(h.a2[0] - h0.a2[0]) < 1e-12 && PetscAbsReal(h.a2[1] - h0.a2[1]) < 1e-12);
      /* equal diameters at phi = 0.3 */
      PetscCall(Mix(d, 2, m, x, au, (PetscReal[]){1, 1}, 0, &dil));
      PetscCall(Mix(d, 2, m, x, au, (PetscReal[]){1, 1}, 0.3, &mix));
      chi = d == 3 ? CarnahanStarling(0.3) : Henderson(0.3);
      PetscCall(ImmixHardSpheresHCS(&dil, M, &h0));
      PetscCall(ImmixHardSpheresHCS(&mix, M, &h));
      PetscCall(PetscSNPrintf(name, sizeof(name), "d = %d M = %d equal diameters: T_1/T_2 independent of phi", (int)d, (int)M));
      CheckClose(name, h.T[0] / h.T[1], h0.T[0] / h0.T[1], 1e-12, 0);
      PetscCall(PetscSNPrintf(name, sizeof(name), "d = %d M = %d equal diameters: zeta(phi = 0.3) = chi zeta(0)", (int)d, (int)M));
      CheckClose(name, h.lambda, chi * h0.lambda, 1e-12, 0);
      PetscCall(PetscSNPrintf(name, sizeof(name), "d = %d M = %d equal diameters: a2_i independent of phi", (int)d, (int)M));
      CheckTrue(name, PetscAbsReal(h.a2[0] - h0.a2[0]) < 1e-12 && PetscAbsReal(h.a2[1] - h0.a2[1]) < 1e-12);
      /* unequal diameters at phi = 0.3: the Maxwellian cooling rates with chi (M = 0) */
      PetscCall(Mix(d, 2, m, x, au, (PetscReal[]){1.6, 1}, 0.3, &mix));
      PetscCall(ImmixHardSpheresHCS(&mix, M, &h));
      if (M == 0) {
        PetscCall(PetscSNPrintf(name, sizeof(name), "d = %d M = 0 phi = 0.3, sigma 1.6:1: zeta_1 = zeta_2 = -lambda of the closed form with chi_ij", (int)d));
        CheckTrue(name, PetscAbsReal(ZetaMaxwellian(&mix, h.T, 0) + h.lambda) < 1e-10 * PetscAbsReal(h.lambda) && PetscAbsReal(ZetaMaxwellian(&mix, h.T, 1) + h.lambda) < 1e-10 * PetscAbsReal(h.lambda));
      }
      /* direction: sigma_1 > sigma_2 raises chi_11/chi_12 and lowers chi_22/chi_12 with phi: more
         self-cooling of species 1, less of species 2, so T_1/T_2 falls; the reverse for sigma_1 < sigma_2 */
      {
        ImmixMultiHCS ha, hb;
        ImmixMixture  a, b;
        PetscCall(Mix(d, 2, m, x, au, (PetscReal[]){1.6, 1}, 0.2, &a));
        PetscCall(Mix(d, 2, m, x, au, (PetscReal[]){1.6, 1}, 0.4, &b));
        PetscCall(ImmixHardSpheresHCS(&a, M, &ha));
        PetscCall(ImmixHardSpheresHCS(&b, M, &hb));
        PetscCall(PetscSNPrintf(name, sizeof(name), "d = %d M = %d sigma_1/sigma_2 = 1.6: T_1/T_2 falls from phi = 0.2 (%.6f) to 0.4 (%.6f)", (int)d, (int)M, (double)(ha.T[0] / ha.T[1]), (double)(hb.T[0] / hb.T[1])));
        CheckTrue(name, hb.T[0] / hb.T[1] < ha.T[0] / ha.T[1] - 1e-4);
        PetscCall(Mix(d, 2, m, x, au, (PetscReal[]){0.6, 1}, 0.2, &a));
        PetscCall(Mix(d, 2, m, x, au, (PetscReal[]){0.6, 1}, 0.4, &b));
        PetscCall(ImmixHardSpheresHCS(&a, M, &ha));
        PetscCall(ImmixHardSpheresHCS(&b, M, &hb));
        PetscCall(PetscSNPrintf(name, sizeof(name), "d = %d M = %d sigma_1/sigma_2 = 0.6: T_1/T_2 rises from phi = 0.2 (%.6f) to 0.4 (%.6f)", (int)d, (int)M, (double)(ha.T[0] / ha.T[1]), (double)(hb.T[0] / hb.T[1])));
        CheckTrue(name, hb.T[0] / hb.T[1] > ha.T[0] / ha.T[1] + 1e-4);
      }
    }
  PetscFunctionReturn(0);
}

/* p/(nT) by the virial, a route of its own: each collision i-j transfers the impulse
   m_ij (1+alpha_ij) |g.k| along k across the distance sigma_ij, at the rate n_i n_j chi_ij
   sigma_ij^(d-1) |g.k| per solid angle dk (1/2 for unordered pairs), so
     p_c = (1/(2d)) sum_ij n_i n_j chi_ij sigma_ij^d m_ij (1+alpha_ij) <g^2> A_d,
     A_d = int_{g.k > 0} dk (ghat.k)^2 (midpoint quadrature here),  <g^2> = d (T_i/m_i + T_j/m_j) */
static PetscReal VirialPressure(const ImmixMixture *mix, const PetscReal T[])
{
  const PetscInt d = mix->d, nq = 200000;
  PetscReal      A = 0, p = 0;
  for (PetscInt q = 0; q < nq; q++) { /* theta in (0, pi/2); d = 2: 2 int cos^2, d = 3: 2 pi int cos^2 sin */
    PetscReal t = (q + 0.5) * (0.5 * PETSC_PI / nq), c = PetscCosReal(t);
    A += (d == 2 ? 2 * c * c : 2 * PETSC_PI * c * c * PetscSinReal(t)) * (0.5 * PETSC_PI / nq);
  }
  for (PetscInt i = 0; i < mix->s; i++) {
    p += mix->x[i] * T[i];
    for (PetscInt j = 0; j < mix->s; j++) {
      PetscReal mij = mix->m[i] * mix->m[j] / (mix->m[i] + mix->m[j]), sij = 0.5 * (mix->sigma[i] + mix->sigma[j]);
      p += 1.0 / (2 * d) * mix->x[i] * mix->x[j] * mix->nsd * mix->chi[i][j] * PetscPowRealInt(sij, d) * mij * (1 + mix->alpha[i][j]) * d * (T[i] / mix->m[i] + T[j] / mix->m[j]) * A;
    }
  }
  return p;
}

static PetscErrorCode Pressure(void)
{
  ImmixMixture  mix;
  ImmixMultiHCS h;
  PetscReal     p, kin, one = 1;
  const PetscReal phi = 0.3, alpha = 0.7;

  PetscFunctionBegin;
  PetscCall(Mix(3, 1, (PetscReal[]){1}, (PetscReal[]){1}, (PetscReal[]){1}, (PetscReal[]){1}, phi, &mix));
  PetscCall(ImmixMixturePressure(&mix, &one, &p, &kin));
  CheckClose("EOS one species elastic d = 3: 1 + 4 phi chi_CS", p, 1 + 4 * phi * CarnahanStarling(phi), 1e-14, 0);
  CheckClose("EOS: kinetic part sum_i x_i T_i = 1", kin, 1, 1e-15, 0);
  PetscCall(Mix(3, 1, (PetscReal[]){1}, (PetscReal[]){1}, (PetscReal[]){alpha}, (PetscReal[]){1}, phi, &mix));
  PetscCall(ImmixMixturePressure(&mix, &one, &p, NULL));
  CheckClose("EOS one species d = 3 (Garzo-Dufty 1999): 1 + 2 (1+alpha) phi chi_CS", p, 1 + 2 * (1 + alpha) * phi * CarnahanStarling(phi), 1e-14, 0);
  PetscCall(Mix(2, 1, (PetscReal[]){1}, (PetscReal[]){1}, (PetscReal[]){alpha}, (PetscReal[]){1}, phi, &mix));
  PetscCall(ImmixMixturePressure(&mix, &one, &p, NULL));
  CheckClose("EOS one species d = 2: 1 + (1+alpha) phi chi_Henderson", p, 1 + (1 + alpha) * phi * Henderson(phi), 1e-14, 0);
  PetscCall(Mix(3, 1, (PetscReal[]){1}, (PetscReal[]){1}, (PetscReal[]){alpha}, (PetscReal[]){1}, 0, &mix));
  PetscCall(ImmixMixturePressure(&mix, &one, &p, NULL));
  CheckClose("EOS phi = 0: p = nT", p, 1, 1e-15, 0);
  /* a ternary at its HCS partial temperatures against the virial (quadrature error ~1e-11) */
  for (PetscInt d = 2; d <= 3; d++) {
    char name[128];
    PetscCall(Mix(d, 3, (PetscReal[]){0.5, 4, 1}, (PetscReal[]){0.2, 0.3, 0.5}, (PetscReal[]){0.9, 0.8, 0.7, 0.6, 0.95, 0.85}, (PetscReal[]){0.6, 2.5, 1}, 0.25, &mix));
    PetscCall(ImmixHardSpheresHCS(&mix, 1, &h));
    PetscCall(ImmixMixturePressure(&mix, h.T, &p, NULL));
    PetscCall(PetscSNPrintf(name, sizeof(name), "EOS d = %d ternary at the HCS T_i: the virial with the symmetric m_ij (T_i/m_i + T_j/m_j) form", (int)d));
    CheckClose(name, p, VirialPressure(&mix, h.T), 1e-9, 0);
  }
  PetscFunctionReturn(0);
}

/* species 1 split into two identical halves (40/60) and the halves permuted: chi, T_i,
   lambda, a2_i and p unchanged (the moments M_l of chi are those of the binary) */
static PetscErrorCode SplitAndPermute(void)
{
  const PetscReal a11 = 0.75, a12 = 0.85, a22 = 0.65, x1 = 0.35, phi = 0.3;
  ImmixMixture    b, t, tp;
  ImmixMultiHCS   hb, ht, htp;
  PetscReal       pb, pt, ptp;

  PetscFunctionBegin;
  PetscCall(Mix(3, 2, (PetscReal[]){2.5, 1}, (PetscReal[]){x1, 1 - x1}, (PetscReal[]){a11, a12, a22}, (PetscReal[]){1.6, 1}, phi, &b));
  PetscCall(Mix(3, 3, (PetscReal[]){2.5, 2.5, 1}, (PetscReal[]){0.4 * x1, 0.6 * x1, 1 - x1}, (PetscReal[]){a11, a11, a12, a11, a12, a22}, (PetscReal[]){1.6, 1.6, 1}, phi, &t));
  PetscCall(Mix(3, 3, (PetscReal[]){1, 2.5, 2.5}, (PetscReal[]){1 - x1, 0.6 * x1, 0.4 * x1}, (PetscReal[]){a22, a12, a12, a11, a11, a11}, (PetscReal[]){1, 1.6, 1.6}, phi, &tp));
  CheckClose("split: chi_11 of the halves = chi_11 of the binary", t.chi[0][1], b.chi[0][0], 1e-14, 0);
  CheckClose("split: chi_13 = chi_12 of the binary", t.chi[1][2], b.chi[0][1], 1e-14, 0);
  CheckClose("permuted: chi_11 (the old species 3) = chi_22 of the binary", tp.chi[0][0], b.chi[1][1], 1e-14, 0);
  for (PetscInt M = 0; M <= 1; M++) {
    char name[160];
    PetscCall(ImmixHardSpheresHCS(&b, M, &hb));
    PetscCall(ImmixHardSpheresHCS(&t, M, &ht));
    PetscCall(ImmixHardSpheresHCS(&tp, M, &htp));
    PetscCall(ImmixMixturePressure(&b, hb.T, &pb, NULL));
    PetscCall(ImmixMixturePressure(&t, ht.T, &pt, NULL));
    PetscCall(ImmixMixturePressure(&tp, htp.T, &ptp, NULL));
    PetscCall(PetscSNPrintf(name, sizeof(name), "phi = 0.3 M = %d split: lambda, T_i, a2_i, p = binary's", (int)M));
    CheckTrue(name, PetscAbsReal(ht.lambda / hb.lambda - 1) < 1e-12 && PetscAbsReal(ht.T[0] - hb.T[0]) < 1e-12 && PetscAbsReal(ht.T[1] - hb.T[0]) < 1e-12 && PetscAbsReal(ht.T[2] - hb.T[1]) < 1e-12 && PetscAbsReal(ht.a2[1] - hb.a2[0]) < 1e-12 && PetscAbsReal(pt - pb) < 1e-12 * pb);
    /* the permuted ternary has its mass unit on a species of mass 2.5: T_i/T and p/(nT) are unit free */
    PetscCall(PetscSNPrintf(name, sizeof(name), "phi = 0.3 M = %d permuted: T_i, a2_i, p follow the species; lambda scaled by the time unit", (int)M));
    CheckTrue(name, PetscAbsReal(htp.T[0] - ht.T[2]) < 1e-12 && PetscAbsReal(htp.T[1] - ht.T[1]) < 1e-12 && PetscAbsReal(htp.T[2] - ht.T[0]) < 1e-12 && PetscAbsReal(htp.a2[0] - ht.a2[2]) < 1e-12 && PetscAbsReal(ptp - pt) < 1e-12 * pt);
    /* time unit 1/nu_HS with nu_HS = n sigma_s^(d-1) sqrt(2T/m_s): the permuted mixture's m_s is 2.5/1
       and sigma_s 1.6: lambda' = lambda sqrt(m_s'/m_s) / sigma_s'^(d-1) in the old units -> ratio */
    PetscCall(PetscSNPrintf(name, sizeof(name), "phi = 0.3 M = %d permuted: lambda' = lambda sqrt(2.5)/1.6^2 (time unit nu_HS of the new last species)", (int)M));
    CheckClose(name, htp.lambda, ht.lambda * PetscSqrtReal(2.5) / PetscSqr(1.6), 1e-12, 0);
  }
  PetscFunctionReturn(0);
}

static PetscErrorCode CustomContact(PetscInt s, const PetscReal x[], const PetscReal sigma[], PetscReal phi, PetscReal chi[][IMMIX_MAXS])
{
  PetscFunctionBegin;
  for (PetscInt i = 0; i < s; i++)
    for (PetscInt j = 0; j < s; j++) chi[i][j] = 1 / (1 - phi); /* the first term only */
  PetscFunctionReturn(0);
}

static PetscErrorCode CreateCustom(ImmixRDFOps *ops)
{
  PetscFunctionBegin;
  ops->d       = 3;
  ops->phi_max = 0.5;
  ops->source  = "test";
  ops->contact = CustomContact;
  PetscFunctionReturn(0);
}

typedef struct {
  PetscInt    d;
  PetscReal   phi;
  const char *rdf, *what;
} Bad;

static PetscErrorCode SetUpBad(const Bad *b, PetscErrorCode *err)
{
  ImmixMixture mix;

  PetscFunctionBegin;
  PetscCall(ImmixMixtureSetDefaults(&mix));
  mix.d   = b->d;
  mix.phi = b->phi;
  PetscCall(PetscStrncpy(mix.rdf, b->rdf, sizeof(mix.rdf)));
  PetscCall(PetscPushErrorHandler(PetscReturnErrorHandler, NULL));
  *err = ImmixMixtureSetUp(&mix);
  PetscCall(PetscPopErrorHandler());
  PetscFunctionReturn(0);
}

static PetscErrorCode Refusals(void)
{
  const Bad cases[] = {
    {3, -0.1,  "",                "phi < 0"                        },
    {3, 0.64,  "",                "phi = 0.64 (random close packing, d = 3)"},
    {2, 0.82,  "",                "phi = 0.82 (random close packing, d = 2)"},
    {3, 0.2,   "jenkins_mancini", "jenkins_mancini in d = 3"        },
    {2, 0.2,   "bmcsl",           "bmcsl in d = 2"                  },
    {2, 0,     "bmcsl",           "bmcsl in d = 2 also at phi = 0"  },
    {4, 0.2,   "",                "phi > 0 in d = 4 (no rdf there)" },
    {3, 0.2,   "no_such_rdf",     "an unknown rdf"                  },
  };
  const Bad fine[] = {
    {2, 0.8,  "", "phi = 0.8 in d = 2"},
    {4, 0,    "", "phi = 0 in d = 4 (dilute: no rdf needed)"},
    {1, 0,    "", "phi = 0 in d = 1"},
  };
  PetscErrorCode err;
  char           name[160];

  PetscFunctionBegin;
  for (size_t k = 0; k < sizeof(cases) / sizeof(cases[0]); k++) {
    PetscCall(SetUpBad(&cases[k], &err));
    PetscCall(PetscSNPrintf(name, sizeof(name), "refused: %s (user-input error)", cases[k].what));
    CheckTrue(name, err == PETSC_ERR_USER_INPUT);
  }
  for (size_t k = 0; k < sizeof(fine) / sizeof(fine[0]); k++) {
    PetscCall(SetUpBad(&fine[k], &err));
    PetscCall(PetscSNPrintf(name, sizeof(name), "accepted: %s", fine[k].what));
    CheckTrue(name, err == 0);
  }
  { /* models without a dense form, and the dilute-only parts */
    ImmixMixture           mix;
    ImmixCollision         coll;
    ImmixMultiHCS          h;
    ImmixMultiCoefficients c;
    ImmixDSMCMultiParams   par;
    ImmixDSMCMultiStats    st;
    const char            *types[] = {IMMIX_COLLISION_MAXWELL, IMMIX_COLLISION_MAXWELL_IMPROVED};
    PetscCall(Mix(3, 2, (PetscReal[]){2, 1}, (PetscReal[]){0.5, 0.5}, (PetscReal[]){0.8, 0.8, 0.8}, (PetscReal[]){2, 1}, 0.25, &mix));
    PetscCall(ImmixCollisionCreate(PETSC_COMM_SELF, &coll));
    for (int k = 0; k < 2; k++) {
      PetscCall(ImmixCollisionSetType(coll, types[k]));
      PetscCall(PetscPushErrorHandler(PetscReturnErrorHandler, NULL));
      err = ImmixCollisionHCS(coll, &mix, &h);
      PetscCall(PetscPopErrorHandler());
      PetscCall(PetscSNPrintf(name, sizeof(name), "refused: -collision %s at phi = 0.25 (HCS)", types[k]));
      CheckTrue(name, err == PETSC_ERR_USER_INPUT);
    }
    PetscCall(ImmixCollisionSetType(coll, IMMIX_COLLISION_HARD_SPHERES));
    PetscCall(ImmixCollisionHCS(coll, &mix, &h));
    PetscCall(PetscPushErrorHandler(PetscReturnErrorHandler, NULL));
    err = ImmixCollisionTransport(coll, &mix, &c);
    PetscCall(PetscPopErrorHandler());
    CheckTrue("refused: hard-sphere transport at phi = 0.25 (Enskog transport not implemented)", err == PETSC_ERR_SUP);
    PetscCall(ImmixCollisionDestroy(&coll));
    PetscCall(ImmixDSMCMultiParamsSetDefaults(&par));
    par.N = 100, par.replicas = 2, par.tau_sample = 1;
    PetscCall(PetscPushErrorHandler(PetscReturnErrorHandler, NULL));
    err = ImmixDSMCMultiRun(&mix, &par, &st);
    PetscCall(PetscPopErrorHandler());
    CheckTrue("refused: the Maxwell DSMC kernel at phi = 0.25", err == PETSC_ERR_USER_INPUT);
  }
  { /* the registry: a type added by ImmixRDFRegister is used through mix.rdf */
    ImmixMixture mix;
    PetscCall(ImmixRDFRegister("test_first_term", CreateCustom));
    PetscCall(ImmixMixtureSetDefaults(&mix));
    mix.phi = 0.3;
    PetscCall(PetscStrncpy(mix.rdf, "test_first_term", sizeof(mix.rdf)));
    PetscCall(ImmixMixtureSetUp(&mix));
    CheckClose("registry: a registered rdf gives its chi", mix.chi[0][1], 1 / 0.7, 1e-15, 0);
    mix.phi = 0.5;
    PetscCall(PetscPushErrorHandler(PetscReturnErrorHandler, NULL));
    err = ImmixMixtureSetUp(&mix);
    PetscCall(PetscPopErrorHandler());
    CheckTrue("registry: its own phi_max 0.5 is enforced", err == PETSC_ERR_USER_INPUT);
  }
  { /* the sweep parameter */
    ImmixMixture mix;
    PetscReal    v;
    PetscCall(ImmixMixtureSetDefaults(&mix));
    PetscCall(ImmixMixtureSetParameter(&mix, "phi", 0.2));
    PetscCall(ImmixMixtureGetParameter(&mix, "phi", &v));
    CheckTrue("sweep parameter phi: set, read back, chi from it", v == 0.2 && PetscAbsReal(mix.chi[0][0] - CarnahanStarling(0.2)) < 1e-14);
    PetscCall(ImmixMixtureView(&mix, PETSC_VIEWER_STDOUT_SELF)); /* phi, n sigma_s^d, rdf, chi_ij lines */
  }
  PetscFunctionReturn(0);
}

/* The homogeneous DSMC with chi_ij-scaled rates, seconds: equal diameters at phi = 0.3 against
   phi = 0 (other seeds: independent), the collision rate per particle scales by chi and the
   cooling rate by chi, the temperature ratio not; tolerance 4 standard errors of the
   difference.  Unequal diameters (sigma 2:1, m 2:1, alpha 0.8, phi = 0.25) against the first-
   Sonine theory: the Sonine error of T_1 (|M=1 - M=0| = 0.0015 here) is below the DSMC error
   of this short run, so 4 sigma. */
static PetscErrorCode DSMC(void)
{
  ImmixMixture         mix, dil;
  ImmixDSMCMultiParams par;
  ImmixDSMCMultiStats  s0, s1;
  ImmixMultiHCS        h;
  const PetscReal      chi = CarnahanStarling(0.3);
  char                 name[200];

  PetscFunctionBegin;
  PetscCall(ImmixDSMCMultiParamsSetDefaults(&par));
  par.kernel     = IMMIX_DSMC_KERNEL_HARD_SPHERES;
  par.N          = 2000;
  par.replicas   = 4;
  par.tau_equil  = 3;
  par.tau_sample = 15;
  par.seed       = 101;
  PetscCall(Mix(3, 2, (PetscReal[]){2, 1}, (PetscReal[]){0.5, 0.5}, (PetscReal[]){0.8, 0.8, 0.8}, (PetscReal[]){1, 1}, 0, &dil));
  PetscCall(Mix(3, 2, (PetscReal[]){2, 1}, (PetscReal[]){0.5, 0.5}, (PetscReal[]){0.8, 0.8, 0.8}, (PetscReal[]){1, 1}, 0.3, &mix));
  PetscCall(ImmixDSMCMultiRun(&dil, &par, &s0));
  par.seed = 201;
  PetscCall(ImmixDSMCMultiRun(&mix, &par, &s1));
  PetscCall(PetscSNPrintf(name, sizeof(name), "DSMC equal diameters: collision rate(phi = 0.3) = chi rate(0): %.5f(%.5f) vs %.5f(%.5f)", (double)s1.rate, (double)s1.rate_err, (double)(chi * s0.rate), (double)(chi * s0.rate_err)));
  CheckTrue(name, PetscAbsReal(s1.rate - chi * s0.rate) < 4 * PetscSqrtReal(PetscSqr(s1.rate_err) + PetscSqr(chi * s0.rate_err)));
  PetscCall(PetscSNPrintf(name, sizeof(name), "DSMC equal diameters: lambda(phi = 0.3) = chi lambda(0): %.5f(%.5f) vs %.5f(%.5f)", (double)s1.lambda, (double)s1.lambda_err, (double)(chi * s0.lambda), (double)(chi * s0.lambda_err)));
  CheckTrue(name, PetscAbsReal(s1.lambda - chi * s0.lambda) < 4 * PetscSqrtReal(PetscSqr(s1.lambda_err) + PetscSqr(chi * s0.lambda_err)));
  PetscCall(PetscSNPrintf(name, sizeof(name), "DSMC equal diameters: T_1 independent of phi: %.5f(%.5f) vs %.5f(%.5f)", (double)s1.T[0], (double)s1.T_err[0], (double)s0.T[0], (double)s0.T_err[0]));
  CheckTrue(name, PetscAbsReal(s1.T[0] - s0.T[0]) < 4 * PetscSqrtReal(PetscSqr(s1.T_err[0]) + PetscSqr(s0.T_err[0])));
  PetscCall(Mix(3, 2, (PetscReal[]){2, 1}, (PetscReal[]){0.5, 0.5}, (PetscReal[]){0.8, 0.8, 0.8}, (PetscReal[]){2, 1}, 0.25, &mix));
  par.seed = 301;
  PetscCall(ImmixDSMCMultiRun(&mix, &par, &s1));
  PetscCall(ImmixHardSpheresHCS(&mix, 1, &h));
  PetscCall(PetscSNPrintf(name, sizeof(name), "DSMC sigma 2:1, phi = 0.25: T_1 %.5f(%.5f) vs first Sonine %.5f", (double)s1.T[0], (double)s1.T_err[0], (double)h.T[0]));
  CheckTrue(name, PetscAbsReal(s1.T[0] - h.T[0]) < 4 * s1.T_err[0]);
  PetscCall(PetscSNPrintf(name, sizeof(name), "DSMC sigma 2:1, phi = 0.25: lambda %.5f(%.5f) vs first Sonine %.5f", (double)s1.lambda, (double)s1.lambda_err, (double)h.lambda));
  CheckTrue(name, PetscAbsReal(s1.lambda - h.lambda) < 4 * s1.lambda_err);
  /* the collisional pressure from the virial of the simulated collisions against E.3 at the
     simulated partial temperatures: E.3 holds for any isotropic distributions (the a2_i of
     the DSMC are not those of first Sonine), so no Sonine allowance, 4 sigma; d = 3 and 2 */
  {
    PetscReal p, kin;
    PetscCall(ImmixMixturePressure(&mix, s1.T, &p, &kin));
    PetscCall(PetscSNPrintf(name, sizeof(name), "DSMC d = 3 sigma 2:1, phi = 0.25: virial p_c/(nT) %.5f(%.5f) vs E.3 at the DSMC's T_i %.5f", (double)s1.pc, (double)s1.pc_err, (double)(p - kin)));
    CheckTrue(name, s1.pc_err > 0 && PetscAbsReal(s1.pc - (p - kin)) < 4 * s1.pc_err);
    PetscCall(Mix(2, 3, (PetscReal[]){0.5, 4, 1}, (PetscReal[]){0.2, 0.3, 0.5}, (PetscReal[]){0.9, 0.8, 0.7, 0.6, 0.95, 0.85}, (PetscReal[]){0.6, 2.5, 1}, 0.3, &mix));
    par.seed = 401;
    PetscCall(ImmixDSMCMultiRun(&mix, &par, &s1));
    PetscCall(ImmixMixturePressure(&mix, s1.T, &p, &kin));
    PetscCall(PetscSNPrintf(name, sizeof(name), "DSMC d = 2 ternary, phi = 0.3: virial p_c/(nT) %.5f(%.5f) vs E.3 at the DSMC's T_i %.5f", (double)s1.pc, (double)s1.pc_err, (double)(p - kin)));
    CheckTrue(name, s1.pc_err > 0 && PetscAbsReal(s1.pc - (p - kin)) < 4 * s1.pc_err);
    PetscCall(ImmixDSMCMultiRun(&dil, &par, &s0));
    CheckTrue("DSMC phi = 0: no collisional pressure (virial 0)", s0.pc == 0);
  }
  PetscFunctionReturn(0);
}

int main(int argc, char **argv)
{
  PetscFunctionBeginUser;
  PetscCall(ImmixInitialize(&argc, &argv, NULL, NULL));
  PetscCall(SingleSpecies());
  PetscCall(MixtureForms());
  PetscCall(HCS());
  PetscCall(Pressure());
  PetscCall(SplitAndPermute());
  PetscCall(Refusals());
  PetscCall(DSMC());
  PetscCall(ImmixFinalize());
  return CheckSummary("test_enskog_hcs");
}
