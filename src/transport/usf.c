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

PetscErrorCode ImmixUSFRHS(const ImmixUSF *u, const ImmixUSFTensor P[], ImmixUSFTensor dP[])
{
  PetscFunctionBegin;
  RHS(u, AStar(u, 1, P), P, dP); /* T(0) = 1 */
  PetscFunctionReturn(0);
}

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
