/*
   Exact second-moment evolution of the s-species inelastic Maxwell mixture in uniform shear
   flow (include/immix/usf.h, docs/dsmc_usf.md USF.1-USF.3).  The collision coefficients are
   the library's: Q of M.2 (trace part) and tau of M.10 (traceless part).  By rotational
   invariance of the Maxwell kernel the collisional change of the tensor m_i <V_a V_b>_i is
   alpha T + beta tr(T) I, so the trace and the traceless parts decouple and are exactly the
   HCS energy balance and the viscosity sector.
*/
#include <immix/usf.h>
#include <immix/multi.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

/*@
   ImmixUSFSetUp - the coefficients of the exact second-moment equations of an s-species IMM in uniform shear flow (USF.1-USF.2)

   Not collective

   Input Parameters:
+  mix - the mixture, d >= 2
.  coll - NULL or a maxwell model (the equations are closed only for it)
.  a0 - the reduced shear rate a*(0) >= 0
-  protocol - IMMIX_USF_PHYSICAL (a constant in physical time, q = 1/2) or IMMIX_USF_REDUCED
              (a* constant in tau, q = 0)

   Output Parameter:
.  u - Q (M.2), tau_ij (M.10), the HCS p_i* and lambda, a0, the protocol, rtol = 1e-11;
       units n = T(0) = m_s = nu(T(0)) = 1

   Errors: PETSC_ERR_SUP for a model other than maxwell; PETSC_ERR_USER_INPUT for d < 2,
   a0 < 0 or an unknown protocol.

.seealso: ImmixUSFEvolve(), ImmixUSFRHS(), docs/dsmc_usf.md
@*/
PetscErrorCode ImmixUSFSetUp(const ImmixMixture *mix, ImmixCollision coll, PetscReal a0, ImmixUSFProtocol protocol, ImmixUSF *u)
{
  ImmixMultiSystems sys;
  const PetscInt    s = mix->s;

  PetscFunctionBegin;
  if (coll) {
    ImmixCollisionType type;
    PetscBool          maxwell;
    PetscCall(ImmixCollisionGetType(coll, &type));
    PetscCall(PetscStrcmp(type, IMMIX_COLLISION_MAXWELL, &maxwell));
    PetscCheck(maxwell, PETSC_COMM_SELF, PETSC_ERR_SUP, "usf: the closed second-moment equations (USF.1) hold for -collision maxwell only (pair rates independent of the velocities and of the partial temperatures), not %s", type);
  }
  PetscCheck(mix->d >= 2, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "usf: shear flow needs d >= 2, got d = %" PetscInt_FMT, mix->d);
  PetscCheck(a0 >= 0, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "usf: the shear rate a*_0 = %g must be >= 0", (double)a0);
  PetscCheck(protocol == IMMIX_USF_PHYSICAL || protocol == IMMIX_USF_REDUCED, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "usf: unknown protocol %d", (int)protocol);
  PetscCall(PetscMemzero(u, sizeof(*u)));
  u->s        = s;
  u->d        = mix->d;
  u->a0       = a0;
  u->protocol = protocol;
  u->rtol     = 1e-11;
  PetscCall(ImmixMultiHCSSecondDegreeMatrix(mix, u->Q));
  PetscCall(ImmixMultiSystemsCreate(s, &sys));
  PetscCall(ImmixMultiAssemble(mix, IMMIX_CUMULANT_GAUSSIAN, &sys));
  for (PetscInt i = 0; i < s; i++) {
    u->p0[i] = sys.hcs.p[i];
    for (PetscInt j = 0; j < s; j++) u->tau[i][j] = sys.tau[i][j];
  }
  u->lambda = sys.hcs.lambda;
  PetscCall(ImmixMultiSystemsDestroy(&sys));
  PetscFunctionReturn(0);
}

/* USF.1 with a* given */
static void RHS(const ImmixUSF *u, PetscReal astar, const ImmixUSFTensor P[], ImmixUSFTensor dP[])
{
  const PetscInt s = u->s, d = u->d;
  PetscReal      p[IMMIX_MAXS];
  for (PetscInt j = 0; j < s; j++) p[j] = ImmixUSFPressure(d, &P[j]);
  for (PetscInt i = 0; i < s; i++) {
    PetscReal iso = 0, xx = 0, xy = 0, yy = 0, zz = 0;
    for (PetscInt j = 0; j < s; j++) {
      iso += u->Q[i][j] * p[j];
      xx += u->tau[i][j] * (P[j].xx - p[j]);
      xy += u->tau[i][j] * P[j].xy;
      yy += u->tau[i][j] * (P[j].yy - p[j]);
      zz += u->tau[i][j] * (P[j].zz - p[j]);
    }
    dP[i].xx = iso - xx - 2 * astar * P[i].xy;
    dP[i].xy = -xy - astar * P[i].yy;
    dP[i].yy = iso - yy;
    dP[i].zz = d > 2 ? iso - zz : 0;
  }
}

typedef struct {
  const ImmixUSF *u;
  PetscReal       T0;
} Ctx;

/* USF.2: a* at the temperature ratio Trel = T/T(0) */
static PetscReal AStarAt(const ImmixUSF *u, PetscReal Trel)
{
  return u->protocol == IMMIX_USF_PHYSICAL ? u->a0 / PetscSqrtReal(Trel) : u->a0;
}

/* T = sum_i p_i (n = 1) */
static PetscReal Temperature(const ImmixUSF *u, const ImmixUSFTensor P[])
{
  PetscReal T = 0;
  for (PetscInt j = 0; j < u->s; j++) T += ImmixUSFPressure(u->d, &P[j]);
  return T;
}

static PetscReal AStar(const ImmixUSF *u, PetscReal T0, const ImmixUSFTensor P[])
{
  return AStarAt(u, Temperature(u, P) / T0);
}

static int GSLRHS(double t, const double y[], double f[], void *ctx)
{
  const Ctx *c = (const Ctx *)ctx;
  (void)t;
  RHS(c->u, AStar(c->u, c->T0, (const ImmixUSFTensor *)y), (const ImmixUSFTensor *)y, (ImmixUSFTensor *)f);
  return GSL_SUCCESS;
}

/*@
   ImmixUSFRHS - the right-hand side of USF.1-USF.2 at a state

   Not collective

   Input Parameters:
+  u - the coefficients (ImmixUSFSetUp())
-  P - the tensors of the s species, T(0) taken as 1 for a*

   Output Parameter:
.  dP - dP_i,ab/dtau = delta_ab sum_j Q_ij p_j - sum_j tau_ij Pi_j,ab - a* (delta_ax P_i,yb +
        delta_bx P_i,ya)

.seealso: ImmixUSFEvolve()
@*/
PetscErrorCode ImmixUSFRHS(const ImmixUSF *u, const ImmixUSFTensor P[], ImmixUSFTensor dP[])
{
  PetscFunctionBegin;
  RHS(u, AStar(u, 1, P), P, dP); /* T(0) = 1 */
  PetscFunctionReturn(0);
}

/*@
   ImmixUSFStateFinish - a*, P*_xy and eta_usf of a state from its tensors and T/T(0)

   Not collective

   Input Parameters:
+  u - the coefficients
-  st - a state with P[] and T = T/T(0) set

   Output Parameter:
.  st - astar = a*(T) (USF.2), Pxy = sum_i P_i,xy/p, eta = -Pxy/a* (USF.3; NaN where a* = 0),
        units p/nu(T(tau))

.seealso: ImmixUSFEvolve()
@*/
PetscErrorCode ImmixUSFStateFinish(const ImmixUSF *u, ImmixUSFState *st)
{
  PetscReal p, Pxy = 0;

  PetscFunctionBegin;
  p = Temperature(u, st->P);
  for (PetscInt j = 0; j < u->s; j++) Pxy += st->P[j].xy;
  st->Pxy = Pxy / p;
  /* st->T = T/T(0) is given */
  st->astar = AStarAt(u, st->T);
  st->eta   = st->astar > 0 ? -st->Pxy / st->astar : (PetscReal)NAN;
  PetscFunctionReturn(0);
}

/*@
   ImmixUSFEvolve - integrates the USF second moments to the given times

   Not collective

   Input Parameters:
+  u - the coefficients
.  P0 - the initial tensors (NULL: the HCS, P_i = p_i* I)
.  n - the number of output times
-  tau - the times, >= 0 and increasing

   Output Parameter:
.  out - out[k] at tau[k]: the tensors, T/T(0), a*, P*_xy, eta_usf

   Notes:
   GSL odeiv2 rk8pd with relative tolerance u->rtol.  Tends to the Chapman-Enskog eta for the
   physical protocol as a*_0 -> 0 after the stress transient.

   Errors: PETSC_ERR_USER_INPUT for a non-positive initial temperature or times not
   increasing; PETSC_ERR_LIB if the integrator fails; PETSC_ERR_MEM without a driver.

.seealso: ImmixUSFSetUp(), ImmixUSFStateFinish()
@*/
PetscErrorCode ImmixUSFEvolve(const ImmixUSF *u, const ImmixUSFTensor P0[], PetscInt n, const PetscReal tau[], ImmixUSFState out[])
{
  const PetscInt     s = u->s;
  ImmixUSFTensor     y[IMMIX_MAXS];
  Ctx                c = {u, 0};
  gsl_odeiv2_system  sys;
  gsl_odeiv2_driver *drv;
  double             t = 0;
  int                status = GSL_SUCCESS;

  PetscFunctionBegin;
  for (PetscInt i = 0; i < s; i++) {
    if (P0) y[i] = P0[i];
    else {
      y[i].xx = y[i].yy = y[i].zz = u->p0[i];
      y[i].xy                     = 0;
    }
  }
  c.T0 = Temperature(u, y);
  PetscCheck(c.T0 > 0, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "usf: the initial temperature %g is not positive", (double)c.T0);
  for (PetscInt k = 0; k < n; k++) PetscCheck(tau[k] >= 0 && (k == 0 || tau[k] >= tau[k - 1]), PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "usf: the output times must be >= 0 and increasing (tau[%" PetscInt_FMT "] = %g)", k, (double)tau[k]);
  sys.function  = GSLRHS;
  sys.jacobian  = NULL;
  sys.dimension = (size_t)(4 * s);
  sys.params    = &c;
  drv           = gsl_odeiv2_driver_alloc_y_new(&sys, gsl_odeiv2_step_rk8pd, 1e-3, 0.0, u->rtol);
  PetscCheck(drv, PETSC_COMM_SELF, PETSC_ERR_MEM, "usf: no GSL ODE driver");
  for (PetscInt k = 0; k < n && status == GSL_SUCCESS; k++) {
    if (tau[k] > t) status = gsl_odeiv2_driver_apply(drv, &t, tau[k], (double *)y);
    if (status != GSL_SUCCESS) break;
    out[k].tau = tau[k];
    for (PetscInt i = 0; i < s; i++) out[k].P[i] = y[i];
    out[k].T = Temperature(u, y) / c.T0;
    PetscCall(ImmixUSFStateFinish(u, &out[k]));
  }
  gsl_odeiv2_driver_free(drv);
  PetscCheck(status == GSL_SUCCESS, PETSC_COMM_SELF, PETSC_ERR_LIB, "usf: GSL odeiv2 failed (%s) before tau = %g", gsl_strerror(status), (double)t);
  PetscFunctionReturn(0);
}
