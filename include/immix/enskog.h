#ifndef IMMIX_ENSKOG_H
#define IMMIX_ENSKOG_H
/*
   Dense mixtures of inelastic hard spheres: the Enskog Navier-Stokes coefficients at packing
   fraction mix->phi (pair correlation at contact mix->chi, n sigma_s^3 = mix->nsd) in the first
   Sonine approximation (M = 1), d = 3: the theory of Garzo, Hrenya & Dufty (PRE 76, 031303 and
   031304, 2007, "GHD") with the Maxwellian HCS (partial temperatures of the chi-scaled
   hard-sphere HCS of order 0, a2_i = 0).  Derivation and sources: docs/enskog.md (labels EN.n).

   Units: those of immix/hard_spheres.h (n = T = m_s = sigma_s = 1, time 1/nu_HS,
   nu_HS = n sigma_s^2 sqrt(2T/m_s)); pressure in units n T; viscosities in n T/nu_HS;
   conductivity in n T/(nu_HS m_s) per unit T (as kappa of the dilute code); zeta_U dimensionless.
   Gradients: GHD's basis (grad T at constant densities n_j, grad u):
     j_i = -rho D^T_i grad ln T + ...,  P = p I - eta (grad u + grad u^T - (2/3) div u I) - kappa div u I,
     q = -lambda grad T + ...,  zeta = zeta0 + zeta_U div u.
   phi = 0: eta_i, D^T_i and lambda equal those of ImmixHardSpheresTransportTriangular(mix, 0, .)
   (eta_i, Dp_i + DT_i, kappa + L) to rounding (EN.9).
*/
#include <immix/mixture.h>

typedef struct {
  PetscInt  s;
  PetscReal phi, nsd;             /* packing fraction, n sigma_s^3                             */
  PetscReal T[IMMIX_MAXS];        /* HCS temperature ratios T_i/T (Maxwellian HCS at phi)      */
  PetscReal zeta0;                /* HCS cooling rate (units nu_HS)                            */
  PetscReal p, p_kin, p_col;      /* pressure p/(n T) = sum x_i T_i/T + collisional part       */
  PetscReal eta, eta_kin, eta_col;/* shear viscosity: total, kinetic, collisional transfer     */
  PetscReal eta_i[IMMIX_MAXS];    /* kinetic partial viscosities (sum = eta_kin)               */
  PetscReal bulk;                 /* bulk viscosity kappa (collisional, from f^(0))            */
  PetscReal zetaU, zeta10, zeta11;/* zeta_U = zeta10 (collisional, from f^(0)) + zeta11 (kinetic, from a2U) */
  PetscReal a2U[IMMIX_MAXS];      /* first-order S_2 amplitudes per unit div u (units 1/nu_HS): f_i^(1) = n_i a2U_i F_i S_2 div u */
  PetscReal DT[IMMIX_MAXS];       /* thermal diffusion D^T_i (grad T at constant n_j)          */
  PetscReal lambda, lambda_kin, lambda_col; /* thermal conductivity (grad T at constant n_j)   */
  PetscReal lambda_i[IMMIX_MAXS]; /* kinetic partial conductivities (sum = lambda_kin)         */
  PetscReal cond;                 /* largest 1-norm condition number of the linear systems     */
  char      note[160];
} ImmixEnskogCoefficients;

/*
   ImmixEnskogTransport - the Enskog Navier-Stokes coefficients of GHD at M = 1 (d = 3) of the
   mixture (mix->phi, mix->chi as set up by ImmixMixtureSetUp); phi = 0 gives the dilute values.
*/
PetscErrorCode ImmixEnskogTransport(const ImmixMixture *, ImmixEnskogCoefficients *);
/*
   ImmixEnskogPairSources - the collisional-transfer source terms of species i from collisions
   with j at the temperatures T[] (EN.12), per unit x_i x_j (n sigma_s^3) chi_ij sigma_ij^3:
   K[0] shear (test m_i V_x V_y, per unit d_x u_y + d_y u_x), K[1] grad ln T (m_i V_x),
   K[2] grad ln T (S_i = (m_i V^2/2 - (5/2) T_i) V_x), K[3] div u (S_2(m_i V^2/(2 T_i)))
*/
PetscErrorCode ImmixEnskogPairSources(const ImmixMixture *, const PetscReal T[], PetscInt i, PetscInt j, PetscReal K[4]);
/* ImmixEnskogView - the coefficients as a table with units (NULL viewer: stdout) */
PetscErrorCode ImmixEnskogView(const ImmixEnskogCoefficients *, PetscViewer);

/*
   ImmixEnskogTransportClosedForm - the same coefficients as ImmixEnskogTransport from GHD's closed
   forms of the collision frequencies and a Newton solve of the Maxwellian HCS (EN.13): no
   bracket polynomials, no allocation; agrees with ImmixEnskogTransport to rounding (tested)
*/
PetscErrorCode ImmixEnskogTransportClosedForm(const ImmixMixture *, ImmixEnskogCoefficients *);

/*
   The closure for CFD codes (issue 18 item 5): SI units, arrays of cells, no allocation per
   cell, thread-safe with one ImmixEnskogClosure per thread (it keeps the last HCS temperature
   ratios as the warm start of the next cell).  d = 3, M = 1 (GHD), s species.
     parameters: diameters sigma_i [m], material densities rho_i [kg/m^3] (m_i = rho_i pi sigma_i^3/6),
                 restitution alpha_ij (upper triangle row by row);
     per cell:   volume fractions phi_i (cell-major: phi[cell*s + i]), granular temperature T [J]
                 (T = sum_i n_i T_i / n, energy per particle; one species: T = m Theta, Theta in m^2/s^2);
     out:        ImmixEnskogSI per cell (zero where no species is present).
   A species with phi_i = 0 in a cell is left out of that cell's mixture.
*/
typedef struct {
  PetscInt  s;
  PetscReal sigma[IMMIX_MAXS], mass[IMMIX_MAXS], alpha[IMMIX_MAXS][IMMIX_MAXS];
  PetscReal ywarm[IMMIX_MAXS]; /* warm start ln(T_i/T_s) of the HCS */
} ImmixEnskogClosure;

typedef struct {
  PetscReal p;                 /* pressure [Pa]                                                  */
  PetscReal eta, bulk;         /* shear and bulk viscosity [Pa s]                                */
  PetscReal lambda;            /* thermal conductivity, q = -lambda grad T (T in J) [1/(m s)]    */
  PetscReal DT[IMMIX_MAXS];    /* thermal diffusion, j_i = -rho D^T_i grad ln T, rho = sum n_i m_i [m^2/s] */
  PetscReal T[IMMIX_MAXS];     /* HCS partial temperatures T_i [J]                               */
  PetscReal zeta0;             /* cooling rate [1/s]                                             */
  PetscReal zetaU;             /* zeta = zeta0 + zeta_U div u [1]                                */
} ImmixEnskogSI;

/* ImmixEnskogClosureSetUp - the closure's species: s, sigma_i [m], rho_i [kg/m^3], alpha upper triangle */
PetscErrorCode ImmixEnskogClosureSetUp(ImmixEnskogClosure *, PetscInt s, const PetscReal sigma[], const PetscReal rho_s[], const PetscReal alpha_upper[]);
/* ImmixEnskogClosureEvaluate - ncell cells: phi[ncell*s], T[ncell] in; out[ncell] */
PetscErrorCode ImmixEnskogClosureEvaluate(ImmixEnskogClosure *, PetscInt ncell, const PetscReal phi[], const PetscReal T[], ImmixEnskogSI out[]);

#endif
