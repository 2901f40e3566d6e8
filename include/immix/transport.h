#ifndef IMMIX_TRANSPORT_H
#define IMMIX_TRANSPORT_H
/*
   Navier-Stokes transport coefficients of the binary IMM mixture (seed sect. 4 and
   appendix; derivation of every system in docs/transport.md, cited there as "T.n").

   Units: n = T = m2 = nu = 1 (so p = 1, rho = x1 mu + x2).  Constitutive relations
   (seed eqs. 4.1-4.3):
     j1 = -(m1 m2 n/rho) D grad x1 - (rho/p) Dp grad p - (rho/T) D' grad T,   j2 = -j1
     P  = p I - eta (grad u + grad u^T - (2/d) I div u),  eta = eta1 + eta2
     q  = -T^2 D'' grad x1 - L grad p - kappa grad T,   D'' = D''_1 + D''_2, ...
   Three linear systems per state point (docs/transport.md, T.3-T.5):
     mass  (3x3):  X = (D, Dp, D'),
     visc  (2x2):  X = (eta1, eta2),
     heat  (6x6):  Sigma X = Y, X = (D''_1, D''_2, L_1, L_2, kappa_1, kappa_2),
                   Y of seed eqs. b16-b18 (exactly, for -hcs_cumulant gaussian).
   Every collisional coefficient comes from the moment engine (moments.h); the paper's
   closed forms (b4, b7-b8, b19, 4.23, 4.25.0, 4.26, ...) are tests.
*/
#include <petscksp.h>
#include <immix/mixture.h>
#include <immix/dense.h>
#include <immix/hcs.h>

typedef enum {
  IMMIX_CUMULANT_GAUSSIAN = 0, /* Y without the HCS fourth cumulant (paper, b16-b18) */
  IMMIX_CUMULANT_EXACT    = 1  /* Y with the exact HCS fourth moments (need xi < 0)  */
} ImmixCumulant;

/* per-coefficient status */
typedef enum {
  IMMIX_COEF_OK        = 0,
  IMMIX_COEF_DIVERGES  = 1, /* singular system / vanishing denominator / critical point / ordered tracer limit */
  IMMIX_COEF_NOT_EXIST = 2, /* exact cumulant requested where the HCS fourth moments do not exist (xi >= 0) */
  IMMIX_COEF_POLE      = 3  /* within the pole tolerance of a zero of an analytic determinant factor (docs sect. 11) */
} ImmixCoefStatus;

/*
   Poles (docs/transport.md sect. 11).  Every system is block triangular with blocks that
   are polynomials in one 2x2 collision matrix, so its determinant factorises into the
   real factors below (c_min <= c_max the eigenvalues of tau or chi; K = tr Q - lambda,
   the second eigenvalue of the HCS second-degree matrix):
     det T.3    = (m1 rho) (nu_D + lambda/2)^2 (nu_D + lambda)
     det T.4    = (tau_min + lambda/2)(tau_max + lambda/2)
     det T.5    = det(chi + 3 lambda/2)^2 det(chi + 2 lambda)
     det T.10.8 = (d/2)^3 (lambda - K)^2 (3 lambda/2 - K)
   The relative distance of a factor a + b is |a + b|/(|a| + |b|) (complex eigenvalues:
   moduli).  A coefficient whose denominator contains a factor within the pole tolerance
   is printed +inf with status IMMIX_COEF_POLE (the other coefficients of the system stay
   finite, with the same status).
*/
typedef enum {
  IMMIX_POLE_MASS_HALF = 0, /* nu_D + lambda/2      T.3: D (and D'' through Y_1,2)                 */
  IMMIX_POLE_MASS_FULL,     /* nu_D + lambda        T.3: D, Dp, D' (and all heat coefficients)     */
  IMMIX_POLE_VISC_MIN,      /* tau_min + lambda/2   T.4: eta1, eta2                                */
  IMMIX_POLE_VISC_MAX,      /* tau_max + lambda/2                                                  */
  IMMIX_POLE_HEAT32_MIN,    /* chi_min + 3lambda/2  T.5: D'', L, kappa                             */
  IMMIX_POLE_HEAT32_MAX,    /* chi_max + 3lambda/2                                                 */
  IMMIX_POLE_HEAT2_MIN,     /* chi_min + 2 lambda   T.5: D'', L, kappa                             */
  IMMIX_POLE_HEAT2_MAX,     /* chi_max + 2 lambda                                                  */
  IMMIX_POLE_COOL1,         /* lambda - K           T.10.8: zeta^(2) (zero only at lambda degenerate) */
  IMMIX_POLE_COOL32,        /* 3 lambda/2 - K       T.10.8: zeta^(2)                               */
  IMMIX_POLE_NFACTORS
} ImmixPoleFactor;

/* the systems whose coefficients a pole makes diverge (index of pole_dist[] below) */
typedef enum { IMMIX_POLESYS_MASS = 0, IMMIX_POLESYS_VISC, IMMIX_POLESYS_HEAT, IMMIX_POLESYS_COOLING2, IMMIX_POLESYS_N } ImmixPoleSystem;

#define IMMIX_TRANSPORT_POLE_TOL 1e-6 /* default relative pole tolerance (-pole_tol) */

typedef struct {
  PetscReal value[IMMIX_POLE_NFACTORS]; /* signed factor (real part if the eigenvalues are complex) */
  PetscReal dist[IMMIX_POLE_NFACTORS];  /* relative distance |a + b|/(|a| + |b|); inf if absent */
} ImmixTransportPoles;

/* Exact first x1-derivatives of the HCS (docs T.6), at constant p, T. */
typedef struct {
  PetscReal dp1_dx1;      /* (d p1^* / d x1)_{p,T}                                       */
  PetscReal dlambda_dx1;  /* (d lambda/d x1)_{p,T}                                    */
  PetscReal W[2];         /* W_i = (m_i/2d) int V^4 f_i^(0) (T.9), gaussian or exact   */
  PetscReal dW_dx1[2];    /* d W_i / d x1                                              */
  PetscBool fourth_exists;
  PetscReal Q[2][2];      /* the HCS second-degree matrix (T.6.2), kept for K (T.10.3, T.11.4) */
} ImmixHCSDerivs;

/* All matrices and right-hand sides of one state point (row-major, units above). */
typedef struct {
  ImmixHCS       hcs;
  ImmixHCSDerivs der;
  PetscReal      T[2];         /* partial temperatures T_i = p_i^* / x_i                     */
  /* engine-built collision matrices: int psi_i L f^(1) = nu sum_j M_ij <psi_j> (T.2)       */
  PetscReal      Lmass[2][2];  /* psi = m_i V (acting on j_1, j_2)                          */
  PetscReal      nuD;          /* Lmass[0][0] - Lmass[0][1]  (seed b4)                       */
  PetscReal      tau[2][2];    /* psi = m_i V1 V2 (acting on P_{12,j}): seed b7-b8           */
  PetscReal      chi[2][2];    /* psi = m_i V^2 V/2 (acting on q_j)                          */
  PetscReal      Bmass[2][2];  /* psi = m_i V^2 V/2 (acting on j_j)                          */
  PetscReal      B[2];         /* B_12 = Bmass[0][0]-Bmass[0][1], B_21 = Bmass[1][1]-Bmass[1][0] (seed b19) */
  /* systems */
  PetscReal      mass[3][3], massY[3];
  PetscReal      visc[2][2], viscY[2];
  PetscReal      heat[6][6], heatY0[6]; /* heatY = heatY0 - (B j) terms, see ImmixTransportHeatRHS */
  ImmixCumulant  cumulant;
} ImmixTransportSystems;

typedef struct {
  PetscReal       D, Dp, Dprime, eta, eta1, eta2;
  PetscReal       Dpp, Dpp1, Dpp2, L, L1, L2, kappa, kappa1, kappa2;
  PetscReal       D_D0, Dp_Dp0, eta_etadis; /* reduced: D0 eq. 5.1, Dp0 = d(1-mu^2)T/(2 m2 nu), eta_dis eq. 4.16 */
  ImmixCoefStatus mass_status, visc_status, heat_status;
  PetscBool       ordered;                  /* tracer-limit phase of this mass ratio */
  PetscReal       lambda, p1, dp1_dx1, dlambda_dx1; /* HCS inputs: eq. 3.7, p1*, exact x1-derivatives (T.6) */
  PetscReal       cond[3], resid[3];        /* condition estimate (1-norm) and relative residual of mass, visc, heat */
  ImmixCoefStatus cool2_status;             /* of zeta^(2) computed from this result (T.10.8): POLE near 3 lambda/2 = K */
  ImmixTransportPoles poles;                /* every analytic factor (sect. 11)                              */
  PetscReal       pole_dist;                /* min over the factors of the relative distance: nearest pole   */
  ImmixPoleFactor pole_nearest;             /* which factor                                                   */
  char            note[384];                /* human-readable status ("" when all fine); starts with pole:<system> at a pole */
  ImmixHCS        hcs;                      /* the HCS these coefficients were computed from (lambda, p1 above are its fields):
                                               finite x1 (solver, direct path) exactly ImmixHCSCompute(mix), bit for bit;
                                               tracer the closed forms ImmixHCSTracer(mix) -- no second HCS solve needed */
} ImmixTransport;

/* ---- building blocks (docs/transport.md) ---- */
PetscErrorCode ImmixTransportHCSDerivs(const ImmixMixture *, const ImmixHCS *, ImmixCumulant, ImmixHCSDerivs *);
PetscErrorCode ImmixTransportAssemble(const ImmixMixture *, ImmixCumulant, ImmixTransportSystems *);
/* Y of the heat system from the mass-flux solution (D, Dp, D') */
PetscErrorCode ImmixTransportHeatRHS(const ImmixMixture *, const ImmixTransportSystems *, const PetscReal Xmass[3], PetscReal Y[6]);
/* fills totals, reduced forms from (D,Dp,D'), (eta1,eta2), (D''_i, L_i, kappa_i) */
PetscErrorCode ImmixTransportFinish(const ImmixMixture *, const PetscReal Xm[3], const PetscReal Xv[2], const PetscReal Xh[6], ImmixTransport *);
PetscErrorCode ImmixTransportReduced(const ImmixMixture *, ImmixTransport *);

/* status, +inf for diverging coefficients, note; failed[k]: LU of system k failed;
   pole_tol: relative pole tolerance (sect. 11; 0 disables the pole flags) */
#define IMMIX_TRANSPORT_COND_MAX (1e-3 / PETSC_MACHINE_EPSILON)
PetscErrorCode ImmixTransportSetStatus(const ImmixMixture *, const ImmixTransportSystems *, const PetscBool failed[3], PetscReal pole_tol, ImmixTransport *);

/* ---- poles (sect. 11, src/transport/poles.c) ---- */
/* every factor of the finite-x1 systems (needs K: ImmixTransportScalarOperator) */
PetscErrorCode ImmixTransportPolesCompute(const ImmixMixture *, const ImmixTransportSystems *, ImmixTransportPoles *);
/* the factors of the tracer closed forms (absent factors: dist = inf) */
PetscErrorCode ImmixTransportTracerPolesCompute(const ImmixMixture *, const ImmixHCS *, ImmixTransportPoles *);
/* flag the factors of t->poles within pole_tol: statuses POLE, +inf where the factor is a
   denominator, note "pole:<system> ..."; fills pole_dist, pole_nearest */
PetscErrorCode  ImmixTransportFlagPoles(PetscReal pole_tol, ImmixTransport *);
/* reach[sys]: a factor within tol makes a coefficient of that system diverge */
void            ImmixTransportPolesReach(const ImmixTransportPoles *, PetscReal tol, PetscBool reach[IMMIX_POLESYS_N]);
const char     *ImmixTransportPoleName(ImmixPoleFactor);     /* e.g. "nu_D+lambda"           */
ImmixPoleSystem ImmixTransportPoleSystem(ImmixPoleFactor);   /* the system whose determinant has it */
const char     *ImmixTransportPoleSystemName(ImmixPoleSystem); /* "mass", "visc", "heat", "cooling2" */
/* eigenvalues of a real 2x2 matrix: c[0] <= c[1] if real (*complex = FALSE), else c[0] +- i c[1] */
void            ImmixTransportEig2(const PetscReal A[2][2], PetscReal c[2], PetscBool *complex_pair);
/* s = 1^T Q (1,-1) and K = tr Q - lambda of the HCS second-degree matrix Q with HCS p* (T.10.3) */
void            ImmixTransportScalarOperator(const ImmixMixture *, const PetscReal Q[2][2], const PetscReal p[2], PetscReal *s, PetscReal *K);

/* ---- direct path: same assembly, the dense LU of immix/dense.h ---- */
PetscErrorCode ImmixTransportComputeDirect(const ImmixMixture *, ImmixCumulant, ImmixTransport *); /* pole tol IMMIX_TRANSPORT_POLE_TOL */
PetscErrorCode ImmixTransportComputeDirectTol(const ImmixMixture *, ImmixCumulant, PetscReal pole_tol, ImmixTransport *);

/* ---- the one transport solver (src/transport/solver.c): any s, any registered model ----
   One Mat/Vec/KSP per system (mass, visc, heat), created when s changes, reused over a sweep.
   Options (after the object's prefix): -hcs_cumulant gaussian|exact, -transport_monitor,
   -transport_view, -ksp_view; the KSPs read the plain options (-ksp_type, -pc_type, ...; all
   three systems) and then the prefixed ones (-mass_, -visc_, -heat_), which take precedence.
   Default: -ksp_type preonly -pc_type lu.  The s-species results: ImmixTransportSolverGet-
   Coefficients/GetHCS/SetRates (immix/multi.h) and GetDiffusion/GetViscosity/GetHeat below;
   the s = 2 special case (binary unknowns, pole factors): ImmixTransportSolverGetBinary. */
typedef struct _p_ImmixTransportSolver *ImmixTransportSolver;
PetscErrorCode ImmixTransportSolverCreate(MPI_Comm, ImmixTransportSolver *);
PetscErrorCode ImmixTransportSolverSetOptionsPrefix(ImmixTransportSolver, const char[]);
PetscErrorCode ImmixTransportSolverSetFromOptions(ImmixTransportSolver);
PetscErrorCode ImmixTransportSolverSetCumulant(ImmixTransportSolver, ImmixCumulant);
PetscErrorCode ImmixTransportSolverGetCumulant(ImmixTransportSolver, ImmixCumulant *);
PetscErrorCode ImmixTransportSolverSetMonitor(ImmixTransportSolver, PetscBool);
PetscErrorCode ImmixTransportSolverGetMonitor(ImmixTransportSolver, PetscBool *);
PetscErrorCode ImmixTransportSolverSetPoleTolerance(ImmixTransportSolver, PetscReal); /* default IMMIX_TRANSPORT_POLE_TOL */
PetscErrorCode ImmixTransportSolverGetPoleTolerance(ImmixTransportSolver, PetscReal *);
PetscErrorCode ImmixTransportSolverSolve(ImmixTransportSolver, const ImmixMixture *);
/* s = 2, plain IMM, 0 < x1 < 1: the binary result (D, D', D'', L, kappa, poles); refuses anything else */
PetscErrorCode ImmixTransportSolverGetBinary(ImmixTransportSolver, ImmixTransport *);
/* arrays: D row-major s x (s-1), Dp, DT length s; eta_i length s; Dpp_i row-major s x (s-1), L_i, kappa_i length s (NULL: skip) */
PetscErrorCode ImmixTransportSolverGetDiffusion(ImmixTransportSolver, PetscReal D[], PetscReal Dp[], PetscReal DT[], ImmixCoefStatus *);
PetscErrorCode ImmixTransportSolverGetViscosity(ImmixTransportSolver, PetscReal *eta, PetscReal eta_i[], ImmixCoefStatus *);
PetscErrorCode ImmixTransportSolverGetHeat(ImmixTransportSolver, PetscReal Dpp[], PetscReal *L, PetscReal *kappa, PetscReal Dpp_i[], PetscReal L_i[], PetscReal kappa_i[], ImmixCoefStatus *);
PetscErrorCode ImmixTransportSolverView(ImmixTransportSolver, PetscViewer);
PetscErrorCode ImmixTransportSolverDestroy(ImmixTransportSolver *);

/* ---- tracer limit x1 -> 0: closed forms of seed sect. 4 (corrected, docs sect. 8) ----
   crit_tol: points with |ln(mu/mu_pm)| < crit_tol are reported as diverging (D, D'');
   pole_tol: relative distance to a zero of a denominator of the closed forms (sect. 11). */
PetscErrorCode ImmixTransportTracer(const ImmixMixture *, PetscReal crit_tol, ImmixTransport *); /* pole tol IMMIX_TRANSPORT_POLE_TOL */
PetscErrorCode ImmixTransportTracerTol(const ImmixMixture *, PetscReal crit_tol, PetscReal pole_tol, ImmixTransport *);
/* tracer D/D0: eq. 4.4 (disordered), eq. 4.13 (ordered), D0 = d p/(2 mbar nu) (eq. 5.1);
   +inf at the critical mass ratios */
PetscErrorCode ImmixTransportTracerDiffusion(const ImmixMixture *, PetscReal *D_D0);

/* elastic and reference values (units n = T = m2 = nu = 1) */
PetscReal ImmixTransportD0(const ImmixMixture *);     /* eq. 5.1                       */
PetscReal ImmixTransportDp0(const ImmixMixture *);    /* d (1 - mu^2)/2, sect. 4 text  */
PetscReal ImmixTransportEtaDis(const ImmixMixture *); /* eq. 4.16 (gas species 2)      */

/* ---- scalar (ell = 0) Chapman-Enskog parts (docs/transport.md sect. 10, src/transport/cooling.c) ----
   First order: zeta^(1) = zeta_U div u, T_i^(1) = varpi_i div u (x1 varpi_1 + x2 varpi_2 = 0);
   units nu = T = 1 (zeta_U dimensionless, varpi_i in units T/nu).  Exact, stable as x1 -> 0. */
/* self-diffusion of tagged impurities, D_self/D0, and the velocity correlation time
   1/(r + lambda/2) (inf where r + lambda/2 <= 0); T1_T = T1/T (src/transport/self_diffusion.c) */
PetscErrorCode ImmixTransportSelfDiffusion(const ImmixMixture *, PetscReal lambda, PetscReal T1_T, PetscReal *Dself_D0, PetscReal *tcorr);
PetscErrorCode ImmixTransportFirstOrderCooling(const ImmixMixture *, const ImmixHCS *, PetscReal *zetaU, PetscReal varpi[2]);
/* Second order, linear part: zeta^(2) = Z[0] lap x1 + Z[1] lap p/p + Z[2] lap T/T (units
   p = T = nu = 1; T.10.9), delta p_1^(2) = y[0] lap x1 + y[1] lap p + y[2] lap T; needs the
   partial coefficients (D''_1, L_1, kappa_1) and D, Dp, D' of a computed ImmixTransport. */
PetscErrorCode ImmixTransportSecondOrderCooling(const ImmixMixture *, const ImmixTransport *, PetscReal Z[3], PetscReal y[3]);
/* the same with a pole tolerance: within pole_tol of 3 lambda/2 = K or lambda = K (T.10.8),
   or where tr's coefficients are not ok, Z = y = +inf and *status is not ok */
PetscErrorCode ImmixTransportSecondOrderCoolingTol(const ImmixMixture *, const ImmixTransport *, PetscReal pole_tol, PetscReal Z[3], PetscReal y[3], ImmixCoefStatus *status);

/* small dense solves: ImmixDenseSolve (immix/dense.h) */

#endif
