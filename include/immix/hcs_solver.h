#ifndef IMMIX_HCS_SOLVER_H
#define IMMIX_HCS_SOLVER_H
/*
   ImmixHCSSolver: the homogeneous cooling state of a mixture of s >= 1 species as an object
   in the PETSc manner, for every registered collision model (immix/collision.h):

     ImmixHCSSolver hcs;
     ImmixHCSSolverCreate(PETSC_COMM_WORLD, &hcs);
     ImmixHCSSolverSetFromOptions(hcs);          -collision, -sonine_order, -hcs_view
     ImmixHCSSolverSolve(hcs, &mix);
     ImmixHCSSolverGetTemperatures(hcs, T, Tstatus);
     ImmixHCSSolverGetCoolingRate(hcs, &zeta);
     ImmixHCSSolverView(hcs, PETSC_VIEWER_STDOUT_WORLD);
     ImmixHCSSolverDestroy(&hcs);

   The solve is the collision model's HCS operation (ImmixCollisionHCS): the exact Perron
   state of the plain IMM (maxwell, ImmixMultiHCSCompute, docs/multicomponent.md M.2-M.3),
   the fixed point in the temperature ratios of the improved Maxwell model (maxwell_improved,
   ImmixMultiHCSSolveRates, MR.5), or inelastic hard spheres in the Maxwellian or first
   Sonine approximation (hard_spheres, -sonine_order 0 or 1, HS.8-HS.9).  The object asks
   the model what it provides (ImmixCollisionHas), never which model it is.

   Units: n = T = m_s = 1 and the time unit of the model: 1/nu (maxwell), 1/nu_HS
   (maxwell_improved, hard_spheres; immix/collision.h).  zeta* = zeta/nu: T ∝ exp(-zeta* tau).
   Quantities that do not exist come back with a status (ImmixCoefStatus) and +inf, never
   as a magic number.
*/
#include <immix/collision.h>
#include <immix/multi.h>
#include <immix/transport.h> /* ImmixCoefStatus */
#include <petscviewer.h>

typedef struct _p_ImmixHCSSolver *ImmixHCSSolver;

/* phase of a species in the HCS (seed sect. 3.1; docs/multicomponent.md M.2.2) */
typedef enum {
  IMMIX_HCS_PHASE_GAS         = 0, /* x_i > 0                                                         */
  IMMIX_HCS_PHASE_DISORDERED  = 1, /* impurity (x_i = 0) with a finite T_i/T: p_i* = 0                  */
  IMMIX_HCS_PHASE_ORDERED     = 2, /* impurity whose own rate is the cooling rate: T_i/T = inf, p_i* > 0 */
  IMMIX_HCS_PHASE_CRITICAL    = 3  /* impurity at a degenerate cooling rate (critical point): T_i/T = inf */
} ImmixHCSPhase;
extern const char *const ImmixHCSPhases[]; /* "gas", "disordered", "ordered", "critical" */

PetscErrorCode ImmixHCSSolverCreate(MPI_Comm, ImmixHCSSolver *);
PetscErrorCode ImmixHCSSolverSetOptionsPrefix(ImmixHCSSolver, const char prefix[]);
PetscErrorCode ImmixHCSSolverGetOptionsPrefix(ImmixHCSSolver, const char *prefix[]);
/* the collision model: referenced (ImmixCollisionReference), so the caller may destroy its
   own reference at once, and used as configured.  Without one, GetCollision, SetFromOptions
   or Solve creates a maxwell model under the solver's prefix, which SetFromOptions
   configures from the options (-collision, -sonine_order, ...) */
PetscErrorCode ImmixHCSSolverSetCollision(ImmixHCSSolver, ImmixCollision);
/* borrowed (do not destroy); created (unconfigured, type maxwell) if there is none yet */
PetscErrorCode ImmixHCSSolverGetCollision(ImmixHCSSolver, ImmixCollision *);
/* -hcs_view (view after each solve) and the collision model's options */
PetscErrorCode ImmixHCSSolverSetFromOptions(ImmixHCSSolver);
/* error (naming the model and what it lacks) when the model provides no HCS; the mixture is
   copied, so it may change after the call */
PetscErrorCode ImmixHCSSolverSolve(ImmixHCSSolver, const ImmixMixture *);

/* getters: errors (PETSC_ERR_ORDER) before the first successful Solve; arrays of length s,
   status arrays may be NULL */
PetscErrorCode ImmixHCSSolverGetNumSpecies(ImmixHCSSolver, PetscInt *s);
/* T_i/T; +inf with status IMMIX_COEF_DIVERGES for an ordered or critical impurity */
PetscErrorCode ImmixHCSSolverGetTemperatures(ImmixHCSSolver, PetscReal T[], ImmixCoefStatus status[]);
/* p_i* = n_i T_i/p (sum 1; an ordered impurity carries a finite share) */
PetscErrorCode ImmixHCSSolverGetPressures(ImmixHCSSolver, PetscReal p[]);
/* zeta* = zeta/nu = -lambda (T ∝ exp(-zeta* tau), tau counted in the model's time unit) */
PetscErrorCode ImmixHCSSolverGetCoolingRate(ImmixHCSSolver, PetscReal *zeta);
PetscErrorCode ImmixHCSSolverGetPhases(ImmixHCSSolver, ImmixHCSPhase phase[]);
/* a2_i = d <V^4>_i/((d+2) <V^2>_i^2) - 1 per particle (exact for the Maxwell types; the
   Sonine approximation of the model otherwise, 0 at order 0); +inf with status
   IMMIX_COEF_NOT_EXIST where the steady fourth moments do not exist (xi >= 0), with
   IMMIX_COEF_DIVERGES where T_i/T = inf */
PetscErrorCode ImmixHCSSolverGetCumulants(ImmixHCSSolver, PetscReal a2[], ImmixCoefStatus status[]);
/* largest real part xi of the eigenvalues of the fourth-degree matrix (M.3) and the status
   of the steady fourth moments: IMMIX_COEF_OK (xi < 0) or IMMIX_COEF_NOT_EXIST (xi >= 0);
   an error naming the model where it provides no fourth-degree matrix
   (IMMIX_COLLISION_CAP_FOURTH) */
PetscErrorCode ImmixHCSSolverGetFourthEigenvalue(ImmixHCSSolver, PetscReal *xi, ImmixCoefStatus *status);
/* every field of the solved state (immix/multi.h) */
PetscErrorCode ImmixHCSSolverGetMultiHCS(ImmixHCSSolver, ImmixMultiHCS *);
/* ASCII: the model, the mixture (ImmixMixtureView) and, once solved, the state with units */
PetscErrorCode ImmixHCSSolverView(ImmixHCSSolver, PetscViewer);
PetscErrorCode ImmixHCSSolverDestroy(ImmixHCSSolver *);

#endif
