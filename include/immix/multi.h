#ifndef IMMIX_MULTI_H
#define IMMIX_MULTI_H
/*
   Mixtures of s species (1 <= s <= IMMIX_MAXS): homogeneous cooling state and
   Navier-Stokes transport of the plain IMM (omega_ij = x_j nu, nu = A n sqrt(T)).
   Derivation: docs/multicomponent.md (labels M.n).  Units of every output:
   n = T = m_s = nu = 1 (so p = 1, rho = sum_i x_i m_i); species index 0 = species 1.

   Independent hydrodynamic fields: x_1, ..., x_{s-1} (x_s = 1 - sum), p, T, u.  Every
   x-derivative is taken at constant p, T and the other independent fractions, i.e.
   along the direction e_j - e_s of the simplex (M.4).

   Constitutive relations (M.7, M.11, M.14), i = 1..s, j = 1..s-1:
     j_i = -sum_j (m_i m_j n/rho) D_ij grad x_j - (rho/p) Dp_i grad p - (rho/T) DT_i grad T
           (sum_i j_i = 0:  sum_i m_i D_ij = 0, sum_i Dp_i = sum_i DT_i = 0)
     P   = p I - eta (grad u + grad u^T - (2/d) I div u),   eta = sum_i eta_i
     q   = -T^2 sum_j Dpp_j grad x_j - L grad p - kappa grad T,  q = sum_i q_i,
           Dpp_j = sum_i Dpp_ij, L = sum_i L_i, kappa = sum_i kappa_i.
   Binary (s = 2) map to immix/transport.h: D = mu D_11 = -D_21, Dp = Dp_1, D' = DT_1,
   D''_i = Dpp_i1, L_i, kappa_i, eta_i.
*/
#include <petscksp.h>
#include <immix/mixture.h>
#include <immix/dense.h>
#include <immix/transport.h> /* ImmixCumulant, ImmixCoefStatus */

/* ---------------- homogeneous cooling state (src/hcs/multi.c) ---------------- */
typedef struct {
  PetscInt  s;
  PetscReal lambda;                     /* T ∝ exp(lambda tau): largest eigenvalue of Q (M.2)   */
  PetscReal Q[IMMIX_MAXS][IMMIX_MAXS];  /* second-degree matrix, d p_i/d tau = sum_j Q_ij p_j      */
  PetscReal p[IMMIX_MAXS];              /* p_i* = n_i T_i/p, sum 1                                */
  PetscReal T[IMMIX_MAXS];              /* T_i/T (+inf: ordered impurity)                         */
  PetscReal lambda_own[IMMIX_MAXS];     /* Q_ii: eigenvalue of species i as an impurity (x_i = 0) */
  PetscReal lambda_gas;                 /* largest eigenvalue of the block of species with x_i > 0 */
  PetscBool impurity[IMMIX_MAXS];       /* x_i = 0                                                */
  PetscBool ordered[IMMIX_MAXS];        /* impurity whose own eigenvalue is lambda: p_i* > 0      */
  PetscBool degenerate;                 /* lambda is not simple (critical point, or ties)         */
  /* fourth degree (M.3) */
  PetscReal L[IMMIX_MAXS][IMMIX_MAXS];  /* d Lambda_i/d tau = sum_j L_ij Lambda_j + D_i           */
  PetscReal D[IMMIX_MAXS];
  PetscReal xi;                         /* largest real part of the eigenvalues of L              */
  PetscBool fourth_exists;              /* xi < 0: steady fourth moments                          */
  PetscReal Lambda4[IMMIX_MAXS];        /* x_i <V^4>_i/v0^4, v0^2 = 2T/mbar (+inf if !exists)     */
  PetscReal V4[IMMIX_MAXS];             /* per particle <V^4>_i/v0^4 (finite for disordered impurities) */
  /* fourth cumulants a2_i = d <V^4>_i / ((d+2) <V^2>_i^2) - 1 (per particle; 0 in the Maxwellian
     approximation; +inf where the fourth moment does not exist); every collision model fills it */
  PetscReal a2[IMMIX_MAXS];
} ImmixMultiHCS;

/* exact x_j-derivatives at constant p, T along e_j - e_s, j = 0..s-2 (M.4) */
typedef struct {
  PetscInt  s;
  PetscReal dp[IMMIX_MAXS][IMMIX_MAXS]; /* dp[j][i] = d p_i^* / d x_j                               */
  PetscReal dlambda[IMMIX_MAXS];        /* d lambda/d x_j                                        */
  PetscReal W[IMMIX_MAXS];              /* W_i = (m_i/2d) int V^4 f_i^(0) (Gaussian or exact)    */
  PetscReal dW[IMMIX_MAXS][IMMIX_MAXS]; /* dW[j][i] = d W_i/d x_j                                */
  PetscBool fourth_exists;              /* always true for the Gaussian cumulant                 */
  PetscReal dT[IMMIX_MAXS][IMMIX_MAXS]; /* dT[j][i] = d(T_i/T)/d x_j (temperature-dependent rates only; else 0) */
} ImmixMultiHCSDerivs;

/* any s, any d, any x_i in [0, 1] (zero fractions = impurities) */
PetscErrorCode ImmixMultiHCSCompute(const ImmixMixture *, ImmixMultiHCS *);
PetscErrorCode ImmixMultiHCSDerivatives(const ImmixMixture *, const ImmixMultiHCS *, ImmixCumulant, ImmixMultiHCSDerivs *);
/* the second-degree matrix Q of M.2 (plain IMM), d p_i/d tau = sum_j Q_ij p_j */
PetscErrorCode ImmixMultiHCSSecondDegreeMatrix(const ImmixMixture *, PetscReal Q[IMMIX_MAXS][IMMIX_MAXS]);
PetscErrorCode ImmixMultiHCSView(const ImmixMixture *, const ImmixMultiHCS *, PetscViewer);

/*
   General pair rates (docs/collision_models.md, MR.1-MR.5): an IMM whose frequencies are
   omega_ij = x_j w_ij nu with a symmetric matrix w_ij that may depend on the temperature
   ratios T_i/T (the improved Maxwell model); dwdT[i][j] = d w_ij/d(T_i/T) at fixed T_j for
   i != j, dwdT[i][i] = d w_ii/d(T_i/T).  rates = NULL is the plain IMM (w_ij = 1) and every
   function below then gives bit for bit the result of its rate-free form.
*/
typedef struct {
  PetscReal w[IMMIX_MAXS][IMMIX_MAXS];
  PetscReal dwdT[IMMIX_MAXS][IMMIX_MAXS];
} ImmixMultiRates;
/* rates at the temperature ratios T[] */
typedef PetscErrorCode (*ImmixMultiRatesFn)(void *ctx, const ImmixMixture *, const PetscReal T[], ImmixMultiRates *);

/* HCS at fixed rates (Perron pair of M.2 with omega_ij = x_j w_ij; fourth degree M.3) */
PetscErrorCode ImmixMultiHCSComputeRates(const ImmixMixture *, const ImmixMultiRates *, ImmixMultiHCS *);
/* HCS with rates w(T): Newton on the temperature ratios to the relative residual tol (MR.5); rates out: w(T*) */
PetscErrorCode ImmixMultiHCSSolveRates(const ImmixMixture *, ImmixMultiRatesFn, void *ctx, PetscReal tol, ImmixMultiRates *, ImmixMultiHCS *);
/* max residual of the HCS equations MR.2 at h->T, h->lambda (each equation relative to the size of its terms) */
PetscErrorCode ImmixMultiHCSResidualRates(const ImmixMixture *, const ImmixMultiRates *, const ImmixMultiHCS *, PetscReal *);
/* x-derivatives with rates (MR.4: the temperature form; includes dw/dx through T'); needs finite T_i */
PetscErrorCode ImmixMultiHCSDerivativesRates(const ImmixMixture *, const ImmixMultiRates *, const ImmixMultiHCS *, ImmixCumulant, ImmixMultiHCSDerivs *);

/* isotropic HCS moments of any degree for s species: ImmixHierarchyCompute (immix/hierarchy.h) */

/* small dense linear algebra: immix/dense.h (ImmixDenseSolve, ImmixDenseEigenMax) */

/* ---------------- Navier-Stokes coefficients (src/transport/multi_*.c) ---------------- */
typedef struct {
  PetscInt        s;
  PetscReal       D[IMMIX_MAXS][IMMIX_MAXS];   /* D_ij, i < s, j < s-1                        */
  PetscReal       Dp[IMMIX_MAXS], DT[IMMIX_MAXS]; /* pressure and thermal diffusion           */
  PetscReal       eta, eta_i[IMMIX_MAXS];       /* shear viscosity and partial eta_i           */
  PetscReal       Dpp[IMMIX_MAXS];              /* Dufour D''_j, j < s-1                       */
  PetscReal       Dpp_i[IMMIX_MAXS][IMMIX_MAXS];/* partial D''_ij (species i, gradient j)      */
  PetscReal       L, L_i[IMMIX_MAXS];           /* pressure-energy coefficient                 */
  PetscReal       kappa, kappa_i[IMMIX_MAXS];   /* thermal conductivity                        */
  ImmixCoefStatus mass_status, visc_status, heat_status;
  PetscReal       cond[3];                      /* 1-norm condition of mass, visc, heat        */
  PetscReal       lambda;
  char            note[256];
} ImmixMultiCoefficients;

/* All systems of one state point, row-major, sizes nm = (s+1)(s-1), nv = s, nh = s(s+1) (M.8-M.13) */
typedef struct {
  PetscInt            s, nm, nv, nh;
  ImmixMultiHCS       hcs;
  ImmixMultiHCSDerivs der;
  PetscReal           Lmass[IMMIX_MAXS][IMMIX_MAXS]; /* ell = 1, n = 0: on j_k           */
  PetscReal           tau[IMMIX_MAXS][IMMIX_MAXS];   /* ell = 2, n = 0: on P_xy,k        */
  PetscReal           chi[IMMIX_MAXS][IMMIX_MAXS];   /* ell = 1, n = 1: on q_k           */
  PetscReal           Bmass[IMMIX_MAXS][IMMIX_MAXS]; /* ell = 1, n = 1: on j_k           */
  PetscReal          *mass, *massY;                  /* nm x nm, nm; unknowns: fluxes j   */
  PetscReal          *visc, *viscY;                  /* nv x nv                          */
  PetscReal          *heat, *heatY0;                 /* nh x nh; Y = Y0 - Bmass j        */
  PetscBool           mass_defined;                  /* false: degenerate lambda (critical impurity) */
  PetscBool           heat_defined;                  /* false: ordered impurity (T_i = inf) or no steady moments */
  ImmixCumulant       cumulant;
} ImmixMultiSystems;

PetscErrorCode ImmixMultiSystemsCreate(PetscInt smax, ImmixMultiSystems *);
PetscErrorCode ImmixMultiSystemsDestroy(ImmixMultiSystems *);
PetscErrorCode ImmixMultiAssemble(const ImmixMixture *, ImmixCumulant, ImmixMultiSystems *);
/* the same with pair rates and their HCS (from ImmixMultiHCSSolveRates); rates = NULL: ImmixMultiAssemble */
PetscErrorCode ImmixMultiAssembleRates(const ImmixMixture *, const ImmixMultiRates *, const ImmixMultiHCS *, ImmixCumulant, ImmixMultiSystems *);
/* Y of the heat system from the flux solution Xm (layout of the mass system) */
PetscErrorCode ImmixMultiHeatRHS(const ImmixMixture *, const ImmixMultiSystems *, const PetscReal Xm[], PetscReal Y[]);
/* coefficients from the three solutions (flux moments), M.7, M.11, M.14 */
PetscErrorCode ImmixMultiFinish(const ImmixMixture *, const ImmixMultiSystems *, const PetscReal Xm[], const PetscReal Xv[], const PetscReal Xh[], ImmixMultiCoefficients *);

/* the transport solver of any s is ImmixTransportSolver (immix/transport.h); its accessors
   with the s-species types: */
/* temperature-dependent rates: each Solve gets the HCS and its rates from ImmixMultiHCSSolveRates(fn, ctx, tol) */
PetscErrorCode ImmixTransportSolverSetRates(ImmixTransportSolver, ImmixMultiRatesFn fn, void *ctx, PetscReal tol);
PetscErrorCode ImmixTransportSolverGetCoefficients(ImmixTransportSolver, ImmixMultiCoefficients *);
PetscErrorCode ImmixTransportSolverGetHCS(ImmixTransportSolver, ImmixMultiHCS *);

/* ---------------- first-order cooling rate (src/transport/multi_cooling.c, M.19-M.21) ----------------
   zeta^(1) = zeta_U div u and the first-order partial pressures delta_i = n_i T_i^(1) = x_i varpi_i
   (per unit div u; sum_i delta_i = 0); identically 0 for the IMM (M.19).  zeta_U dimensionless,
   delta_i in units p/nu.  An ordered impurity at x_i = 0 (n_i T_i undefined): +inf. */
PetscErrorCode ImmixMultiFirstOrderCooling(const ImmixMixture *, const ImmixMultiHCS *, PetscReal *zetaU, PetscReal delta[]);
/* the scalar system (M.21) for a sum-free source S[] (length s): delta[] and zeta_U (M.20) */
PetscErrorCode ImmixMultiFirstOrderScalarSolve(const ImmixMixture *, const ImmixMultiHCS *, const PetscReal S[], PetscReal delta[], PetscReal *zetaU);

#endif
