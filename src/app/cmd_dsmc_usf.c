/*
   immix dsmc-usf: homogeneous uniform shear flow of an s-species inelastic Maxwell mixture,
   the DSMC (src/dsmc/multi.c, USF.7) against the exact second-moment evolution
   (src/transport/usf.c, USF.1-USF.3) and the Chapman-Enskog eta (immix transport); with
   -collision hard_spheres (any -packing_fraction) the Enskog DSMC of USF (ESMC, docs/enskog.md
   part 3, ES.1-ES.5) against the Navier-Stokes eta (dilute hard spheres at phi = 0, Enskog at
   first Sonine, src/collision/enskog.c, at phi > 0).
   A command of its own: the table is a time series (one row per sampled tau) of one state
   point, unlike the one-row-per-state-point tables of immix dsmc.  docs/dsmc_usf.md.
*/
#include "app.h"
#include <string.h>
#include <immix/options.h>
#include <immix/usf.h>
#include <immix/multi.h>
#include <immix/dsmc_multi.h>
#include <immix/enskog.h>

static const char *const Protocols[] = {"physical", "reduced", "ImmixUSFProtocol", "IMMIX_USF_", NULL};

static PetscErrorCode Col(ImmixTable t, const char fmt[], PetscInt i, const char unit[])
{
  char name[32];

  PetscFunctionBegin;
  PetscCall(PetscSNPrintf(name, sizeof name, fmt, (int)i + 1));
  PetscCall(ImmixTableAddColumn(t, name, unit));
  PetscFunctionReturn(0);
}

static PetscErrorCode Set(ImmixTable t, const char fmt[], PetscInt i, PetscReal v)
{
  char name[32];

  PetscFunctionBegin;
  PetscCall(PetscSNPrintf(name, sizeof name, fmt, (int)i + 1));
  PetscCall(ImmixTableSetReal(t, name, v));
  PetscFunctionReturn(0);
}

/* -usf_ode_only: the exact evolution from the HCS (P_i = p_i* I) on the sample grid, no DSMC */
static PetscErrorCode ODEOnly(const ImmixMixture *mix, const ImmixUSF *u, const ImmixMultiCoefficients *c, PetscReal dt, PetscReal tau, const char out[])
{
  const PetscInt n = (PetscInt)llround(tau / dt) + 1, s = mix->s;
  PetscReal     *tt;
  ImmixUSFState *ode;
  ImmixTable     t;
  PetscErrorCode ierr;

  PetscFunctionBegin;
  PetscCall(PetscMalloc2(n, &tt, n, &ode));
  for (PetscInt k = 0; k < n; k++) tt[k] = k * dt;
  PetscCall(ImmixUSFEvolve(u, NULL, n, tt, ode));
  PetscCall(ImmixTableCreate(&t));
  PetscCall(ImmixTableAddComment(t, "immix dsmc-usf -usf_ode_only (s = %" PetscInt_FMT " species): exact second moments in uniform shear flow from the HCS (USF.1-USF.3), a*_0 = %g, %s protocol", s, (double)u->a0, u->protocol == IMMIX_USF_PHYSICAL ? "physical" : "reduced"));
  PetscCall(ImmixTableAddComment(t, "units: n = T(0) = m_s = 1, tau = int nu dt, nu = A n sqrt(T); a* = a/nu(T(tau)); eta_usf = -P_xy/(a* p) in units p/nu(T(tau)); CE eta (immix transport) = %.10g, lambda = %.10g", (double)c->eta, (double)c->lambda));
  PetscCall(ImmixAppAddSpeciesColumns(t, s, NULL));
  PetscCall(ImmixTableAddColumn(t, "tau", "time since the shear started"));
  PetscCall(ImmixTableAddColumn(t, "astar", "a* = a/nu(T)"));
  PetscCall(ImmixTableAddColumn(t, "T", "T/T(0)"));
  PetscCall(ImmixTableAddColumn(t, "Pxy", "P_xy/p"));
  PetscCall(ImmixTableAddColumn(t, "eta", "eta_usf, units p/nu(T)"));
  PetscCall(ImmixTableAddColumn(t, "eta_CE", "Chapman-Enskog eta, units p/nu"));
  for (PetscInt i = 0; i < s; i++) {
    PetscCall(Col(t, "eta_%d", i, "partial eta_usf,i = -P_i,xy/(a* p)"));
    PetscCall(Col(t, "eta_%d_CE", i, "CE partial eta_i"));
    PetscCall(Col(t, "p_%d", i, "trace share tr P_i/(d p)"));
  }
  for (PetscInt k = 0; k < n; k++) {
    PetscReal p = 0;
    for (PetscInt i = 0; i < s; i++) p += ImmixUSFPressure(mix->d, &ode[k].P[i]);
    PetscCall(ImmixTableBeginRow(t));
    PetscCall(ImmixAppSetSpeciesValues(t, mix, NULL));
    PetscCall(ImmixTableSetReal(t, "tau", tt[k]));
    PetscCall(ImmixTableSetReal(t, "astar", ode[k].astar));
    PetscCall(ImmixTableSetReal(t, "T", ode[k].T));
    PetscCall(ImmixTableSetReal(t, "Pxy", ode[k].Pxy));
    PetscCall(ImmixTableSetReal(t, "eta", ode[k].eta));
    PetscCall(ImmixTableSetReal(t, "eta_CE", c->eta));
    for (PetscInt i = 0; i < s; i++) {
      PetscCall(Set(t, "eta_%d", i, -ode[k].P[i].xy / (p * ode[k].astar)));
      PetscCall(Set(t, "eta_%d_CE", i, c->eta_i[i]));
      PetscCall(Set(t, "p_%d", i, ImmixUSFPressure(mix->d, &ode[k].P[i]) / p));
    }
    PetscCall(ImmixTableEndRow(t));
  }
  ierr = ImmixTableWrite(t, out);
  PetscCall(ImmixTableDestroy(&t));
  PetscCall(PetscFree2(tt, ode));
  PetscCall(ierr);
  PetscFunctionReturn(0);
}

/* the inputs of one run */
typedef struct {
  ImmixMixture         base, real;
  ImmixDSMCMultiParams par;
  ImmixDSMCMultiShear  sh;
  char                 out[PETSC_MAX_PATH_LEN];
  PetscBool            help, ode_only, hs;
} Setup;

static PetscErrorCode GetOptions(Setup *S)
{
  PetscInt seed;
  PetscInt nw = 2;

  PetscFunctionBegin;
  PetscCall(ImmixMixtureSetDefaults(&S->base));
  PetscCall(ImmixMixtureSetContext(&S->base, ImmixAppContext()));
  PetscCall(ImmixMixtureSetFromOptions(&S->base));
  PetscCall(ImmixDSMCMultiParamsSetDefaults(&S->par));
  S->par.N         = 20000;
  S->par.tau_equil = 100;
  S->par.sample_dt = 1;
  S->sh.a0         = 0;
  S->sh.protocol   = IMMIX_USF_PHYSICAL;
  S->sh.dt         = 0.05;
  S->sh.tau        = 50;
  S->sh.window[0]  = S->sh.window[1] = 0;
  S->ode_only      = PETSC_FALSE;
  seed             = (PetscInt)S->par.seed;
  PetscOptionsBegin(PETSC_COMM_WORLD, NULL, "Uniform shear flow: DSMC of s species against the exact second moments (immix dsmc-usf, docs/dsmc_usf.md)", NULL);
  PetscCall(ImmixOptionsIntMacro("-N", "Number of particles", 2, 100000000, &S->par.N, NULL));
  PetscCall(ImmixOptionsIntMacro("-replicas", "Independent replicas (error bars from their spread)", 2, 100000, &S->par.replicas, NULL));
  PetscCall(ImmixOptionsRealMacro("-tau_equil", "HCS equilibration before the shear starts, in tau", 0, PETSC_FALSE, 1e9, &S->par.tau_equil, NULL));
  PetscCall(ImmixOptionsRealMacro("-dsmc_sample_dt", "Interval (tau) of samples, rescalings and momentum removal (a multiple of -dsmc_shear_dt)", 0, PETSC_TRUE, 1e6, &S->par.sample_dt, NULL));
  PetscCall(ImmixOptionsIntMacro("-seed", "Seed of replica 0 (replica r uses seed + r)", 0, 2147483647, &seed, NULL));
  PetscCall(ImmixOptionsRealMacro("-dsmc_shear", "Reduced shear rate a*_0 = a/nu(T_0) at the start of the shear (required, > 0)", 0, PETSC_TRUE, 1e3, &S->sh.a0, NULL));
  PetscCall(ImmixOptionsRealMacro("-dsmc_shear_dt", "Shear step (tau) of the Strang split collide h/2 | shear h | collide h/2", 0, PETSC_TRUE, 1e3, &S->sh.dt, NULL));
  PetscCall(ImmixOptionsRealMacro("-dsmc_shear_tau", "Length (tau) of the sheared stage", 0, PETSC_TRUE, 1e7, &S->sh.tau, NULL));
  PetscCall(PetscOptionsEnum("-dsmc_shear_protocol", "physical: a constant in time, a* = a*_0 (T/T_0)^(-1/2) (the CE eta as a* -> 0); reduced: a* constant in tau", NULL, Protocols, (PetscEnum)S->sh.protocol, (PetscEnum *)&S->sh.protocol, NULL));
  PetscCall(PetscOptionsRealArray("-dsmc_shear_window", "w0,w1: average eta_usf over the samples with w0 <= tau <= w1 per replica (mean and error in the header)", NULL, S->sh.window, &nw, NULL));
  PetscCall(PetscOptionsBool("-usf_ode_only", "Only the exact evolution from the HCS on the sample grid (no DSMC; the DSMC options are ignored)", NULL, S->ode_only, &S->ode_only, NULL));
  PetscOptionsEnd();
  S->par.seed = (unsigned long)seed;
  PetscCall(ImmixAppGetOutput(S->out, sizeof S->out));
  PetscCall(ImmixOptionsCheckUnused());
  PetscCall(ImmixAppHelpOnly(&S->help));
  if (S->help) PetscFunctionReturn(0);
  PetscCheck(S->sh.a0 > 0, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "option -dsmc_shear: give the reduced shear rate a*_0 > 0");
  if (!S->ode_only) { /* the gas (species, velocities; src/dsmc/multi.c), as immix dsmc estimates: refused before any allocation */
    const double per = sizeof(PetscInt) + (double)S->base.d * sizeof(double) + (S->par.msd_window > 0 ? (double)S->base.d * sizeof(double) + sizeof(double) : 0);
    char         detail[128];
    PetscCall(PetscSNPrintf(detail, sizeof(detail), "%.0f bytes per particle x N = %.4g", per, (double)S->par.N));
    PetscCall(ImmixAppCheckResources("dsmc-usf", per * (double)S->par.N + 1e6, detail, "-N", 0.5 * (double)S->par.N * (double)S->par.replicas * (double)(S->par.tau_equil + S->sh.tau)));
  }
  PetscCall(ImmixDSMCMultiRealisedMixture(&S->base, S->par.N, &S->real));
  PetscFunctionReturn(0);
}

/* the Maxwell route: the exact ODE set-up and the CE coefficients at the realised fractions */
static PetscErrorCode MaxwellTheory(const Setup *S, ImmixCollision coll, ImmixUSF *u, ImmixMultiCoefficients *c)
{
  ImmixTransportSolver tr;
  PetscErrorCode      ierr;

  PetscFunctionBegin;
  PetscCall(ImmixUSFSetUp(&S->real, coll, S->sh.a0, S->sh.protocol, u)); /* refuses non-Maxwell models before the run */
  PetscCall(ImmixTransportSolverCreate(PETSC_COMM_SELF, &tr));
  ierr = ImmixTransportSolverSolve(tr, &S->real);
  if (!ierr) ierr = ImmixTransportSolverGetCoefficients(tr, c);
  PetscCall(ImmixTransportSolverDestroy(&tr)); /* also on the error path */
  PetscCall(ierr);
  PetscFunctionReturn(0);
}

/* the exact evolution from the DSMC's own start: isotropic P_i = p_i I with the measured
   replica-mean trace shares at tau = 0 */
static PetscErrorCode MaxwellODE(const ImmixUSF *u, const ImmixDSMCMultiShearResult *res, ImmixUSFState **ode)
{
  ImmixUSFTensor P0[IMMIX_MAXS];
  PetscReal      T0 = 0;
  PetscErrorCode ierr;

  PetscFunctionBegin;
  for (PetscInt i = 0; i < res->s; i++) {
    P0[i].xx = P0[i].yy = P0[i].zz = res->p[i];
    P0[i].xy = 0;
    T0 += P0[i].xx;
  }
  for (PetscInt i = 0; i < res->s; i++) P0[i].xx = P0[i].yy = P0[i].zz = P0[i].xx / T0;
  *ode = NULL;
  ierr = PetscMalloc1(res->n, ode);
  if (!ierr) ierr = ImmixUSFEvolve(u, P0, res->n, res->tau, *ode);
  if (ierr) PetscCall(PetscFree(*ode)); /* the caller frees the DSMC result */
  PetscCall(ierr);
  PetscFunctionReturn(0);
}

static PetscErrorCode AddOptionsComment(ImmixTable t)
{
  char *opts;

  PetscFunctionBegin;
  PetscCall(PetscOptionsGetAll(NULL, &opts));
  PetscCall(ImmixTableAddComment(t, "options: %s", opts));
  PetscCall(PetscFree(opts));
  PetscFunctionReturn(0);
}

static PetscErrorCode MaxwellColumns(ImmixTable t, PetscInt s)
{
  PetscFunctionBegin;
  PetscCall(ImmixAppAddSpeciesColumns(t, s, NULL));
  PetscCall(ImmixTableAddColumn(t, "tau", "time since the shear started (collisions per particle)"));
  PetscCall(ImmixTableAddColumn(t, "astar", "a* = a/nu(T) of the DSMC (replica mean)"));
  PetscCall(ImmixTableAddColumn(t, "astar_ode", "a* of the exact ODE"));
  PetscCall(ImmixTableAddColumn(t, "T", "T/T(0) DSMC"));
  PetscCall(ImmixTableAddColumn(t, "T_err", "standard error"));
  PetscCall(ImmixTableAddColumn(t, "T_ode", "T/T(0) exact ODE"));
  PetscCall(ImmixTableAddColumn(t, "Pxy", "P*_xy = P_xy/p DSMC (dimensionless)"));
  PetscCall(ImmixTableAddColumn(t, "Pxy_err", "standard error"));
  PetscCall(ImmixTableAddColumn(t, "Pxy_ode", "P*_xy exact ODE"));
  PetscCall(ImmixTableAddColumn(t, "eta", "eta_usf = -P*_xy/a*, units p/nu(T) (DSMC)"));
  PetscCall(ImmixTableAddColumn(t, "eta_err", "standard error"));
  PetscCall(ImmixTableAddColumn(t, "eta_ode", "eta_usf exact ODE"));
  PetscCall(ImmixTableAddColumn(t, "eta_CE", "Chapman-Enskog eta (immix transport), units p/nu"));
  PetscCall(ImmixTableAddColumn(t, "dev", "(eta - eta_ode)/eta_err (sigmas; '-' at tau = 0)"));
  for (PetscInt i = 0; i < s; i++) {
    PetscCall(Col(t, "eta_%d", i, "partial eta_usf,i = -P*_i,xy/a* DSMC (replica means of P*_i,xy and a*), units p/nu(T)"));
    PetscCall(Col(t, "eta_%d_err", i, "standard error"));
    PetscCall(Col(t, "eta_%d_ode", i, "exact ODE"));
    PetscCall(Col(t, "eta_%d_CE", i, "CE partial eta_i"));
    PetscCall(Col(t, "p_%d", i, "trace share tr P_i/(d p) DSMC"));
    PetscCall(Col(t, "p_%d_err", i, "standard error"));
    PetscCall(Col(t, "p_%d_ode", i, "exact ODE"));
  }
  PetscCall(ImmixTableAddColumn(t, "Pxx_Pyy", "(P_xx - P_yy)/p DSMC (normal stress difference)"));
  PetscCall(ImmixTableAddColumn(t, "Pxx_Pyy_ode", "exact ODE"));
  PetscFunctionReturn(0);
}

/* row k of the Maxwell table; *worst collects the largest |dev| */
static PetscErrorCode MaxwellRow(ImmixTable t, const Setup *S, const ImmixDSMCMultiShearResult *res, const ImmixUSFState *ode, const ImmixMultiCoefficients *c, PetscInt k, PetscReal *worst)
{
  const PetscInt s = res->s;
  PetscReal      pode = 0, nsd = 0, nsd_ode = 0;

  PetscFunctionBegin;
  for (PetscInt i = 0; i < s; i++) pode += ImmixUSFPressure(S->real.d, &ode[k].P[i]);
  PetscCall(ImmixTableBeginRow(t));
  PetscCall(ImmixAppSetSpeciesValues(t, &S->real, NULL));
  PetscCall(ImmixTableSetReal(t, "tau", res->tau[k]));
  PetscCall(ImmixTableSetReal(t, "astar", res->astar[k]));
  PetscCall(ImmixTableSetReal(t, "astar_ode", ode[k].astar));
  PetscCall(ImmixTableSetReal(t, "T", res->T[k]));
  PetscCall(ImmixTableSetReal(t, "T_err", res->T_err[k]));
  PetscCall(ImmixTableSetReal(t, "T_ode", ode[k].T));
  PetscCall(ImmixTableSetReal(t, "Pxy", res->Pxy[k]));
  PetscCall(ImmixTableSetReal(t, "Pxy_err", res->Pxy_err[k]));
  PetscCall(ImmixTableSetReal(t, "Pxy_ode", ode[k].Pxy));
  PetscCall(ImmixTableSetReal(t, "eta", res->eta[k]));
  PetscCall(ImmixTableSetReal(t, "eta_err", res->eta_err[k]));
  PetscCall(ImmixTableSetReal(t, "eta_ode", ode[k].eta));
  PetscCall(ImmixTableSetReal(t, "eta_CE", c->eta));
  if (k > 0 && res->eta_err[k] > 0) {
    const PetscReal dv = (res->eta[k] - ode[k].eta) / res->eta_err[k];
    *worst = PetscMax(*worst, PetscAbsReal(dv));
    PetscCall(ImmixTableSetReal(t, "dev", dv));
  } else PetscCall(ImmixTableSetString(t, "dev", "-"));
  for (PetscInt i = 0; i < s; i++) {
    const ImmixUSFTensor *m = &res->P[k * s + i], *e = &res->P_err[k * s + i], *o = &ode[k].P[i];
    PetscCall(Set(t, "eta_%d", i, -m->xy / res->astar[k]));
    PetscCall(Set(t, "eta_%d_err", i, e->xy / res->astar[k]));
    PetscCall(Set(t, "eta_%d_ode", i, -o->xy / (pode * ode[k].astar)));
    PetscCall(Set(t, "eta_%d_CE", i, c->eta_i[i]));
    PetscCall(Set(t, "p_%d", i, res->p[k * s + i]));
    PetscCall(Set(t, "p_%d_err", i, res->p_err[k * s + i]));
    PetscCall(Set(t, "p_%d_ode", i, ImmixUSFPressure(S->real.d, o) / pode));
    nsd += m->xx - m->yy;
    nsd_ode += (o->xx - o->yy) / pode;
  }
  PetscCall(ImmixTableSetReal(t, "Pxx_Pyy", nsd));
  PetscCall(ImmixTableSetReal(t, "Pxx_Pyy_ode", nsd_ode));
  PetscCall(ImmixTableEndRow(t));
  PetscFunctionReturn(0);
}

/* the Maxwell table: DSMC, exact ODE, CE */
static PetscErrorCode MaxwellTable(const Setup *S, const ImmixUSF *u, const ImmixMultiCoefficients *c, const ImmixDSMCMultiShearResult *res, const ImmixUSFState *ode)
{
  ImmixTable     t;
  PetscReal      worst = 0;
  PetscErrorCode ierr;

  PetscFunctionBegin;
  PetscCall(ImmixTableCreate(&t));
  PetscCall(ImmixTableAddComment(t, "immix dsmc-usf (s = %" PetscInt_FMT " species): uniform shear flow u_x = a y, DSMC vs the exact second moments (docs/dsmc_usf.md USF.1-USF.7)", res->s));
  PetscCall(AddOptionsComment(t));
  PetscCall(ImmixTableAddComment(t, "units: n = T(0) = m_s = 1, tau = int nu dt with nu = A n sqrt(T) (counts collisions per particle); a* = a/nu(T(tau)); P*_xy = P_xy/p(tau); eta_usf = -P*_xy/a* in units p/nu(T(tau)) (immix transport's units)"));
  PetscCall(ImmixTableAddComment(t, "DSMC: N = %" PetscInt_FMT ", %" PetscInt_FMT " replicas (seeds %lu + r), HCS equilibration %g, shear a*_0 = %g (%s protocol), Strang step %g, samples every %g; mean and standard error over the replicas of per-replica values", S->par.N, S->par.replicas, S->par.seed, (double)S->par.tau_equil, (double)S->sh.a0, Protocols[S->sh.protocol], (double)S->sh.dt, (double)S->par.sample_dt));
  PetscCall(ImmixTableAddComment(t, "exact ODE (USF.1-USF.2, GSL rk8pd, rtol %g) from the DSMC's measured trace shares at tau = 0; CE: immix transport at the realised fractions x_k = N_k/N: eta = %.10g, lambda = %.10g, HCS p_1* = %.10g", (double)u->rtol, (double)c->eta, (double)c->lambda, (double)u->p0[0]));
  PetscCall(MaxwellColumns(t, res->s));
  for (PetscInt k = 0; k < res->n; k++) PetscCall(MaxwellRow(t, S, res, ode, c, k, &worst));
  if (res->nwin > 0) {
    PetscReal *v, ew;
    PetscCall(PetscMalloc1(res->n, &v));
    for (PetscInt k = 0; k < res->n; k++) v[k] = ode[k].eta;
    PetscCall(ImmixDSMCMultiShearWindowMean(&S->sh, res, v, &ew));
    PetscCall(PetscFree(v));
    PetscCall(ImmixTableAddComment(t, "window %g <= tau <= %g (%" PetscInt_FMT " samples): eta_usf DSMC = %.5g +- %.2g, exact ODE = %.5g (%.2f sigma), CE eta = %.5g", (double)S->sh.window[0], (double)S->sh.window[1], res->nwin, (double)res->eta_win, (double)res->eta_win_err, (double)ew, (double)((res->eta_win - ew) / res->eta_win_err), (double)c->eta));
  }
  PetscCall(ImmixTableAddComment(t, "largest |eta - eta_ode|/eta_err over the samples tau > 0: %.2f sigma; %.3g collisions per second", (double)worst, (double)res->collisions_per_second));
  ierr = ImmixTableWrite(t, S->out);
  PetscCall(ImmixTableDestroy(&t));
  PetscCall(ierr);
  PetscFunctionReturn(0);
}

/* inelastic Maxwell models: DSMC against the exact ODE and CE (docs/dsmc_usf.md) */
static PetscErrorCode RunMaxwell(const Setup *S, ImmixCollision coll)
{
  ImmixUSF                  u;
  ImmixUSFState            *ode = NULL;
  ImmixMultiCoefficients    c;
  ImmixDSMCMultiShearResult res;
  PetscErrorCode            ierr;

  PetscFunctionBegin;
  PetscCall(MaxwellTheory(S, coll, &u, &c));
  if (S->ode_only) {
    PetscCall(ODEOnly(&S->real, &u, &c, S->par.sample_dt, S->sh.tau, S->out));
    PetscFunctionReturn(0);
  }
  PetscCall(ImmixDSMCMultiShearRun(&S->base, &S->par, &S->sh, &res));
  ierr = MaxwellODE(&u, &res, &ode);
  if (!ierr) ierr = MaxwellTable(S, &u, &c, &res, ode);
  PetscCall(PetscFree(ode)); /* the DSMC result and the ODE buffer are freed on the error path too */
  PetscCall(ImmixDSMCMultiShearResultDestroy(&res));
  PetscCall(ierr);
  PetscFunctionReturn(0);
}

/* the hard-sphere Navier-Stokes shear viscosity of the realised mixture: dilute (the model's
   transport, its Sonine order) at phi = 0, Enskog (M = 1, d = 3) at phi > 0; units nT/nu_HS */
typedef struct {
  PetscReal eta, eta_k, eta_c, p;
  char      what[160];
} HSTheory;

static PetscErrorCode GetHSTheory(const Setup *S, ImmixCollision coll, HSTheory *th)
{
  PetscFunctionBegin;
  if (S->real.phi > 0) {
    ImmixEnskogCoefficients e;
    PetscCheck(S->real.d == 3, PETSC_COMM_SELF, PETSC_ERR_SUP, "immix dsmc-usf -collision hard_spheres at phi > 0: the Enskog viscosity it is compared with exists for d = 3 only, not d = %" PetscInt_FMT, S->real.d);
    PetscCall(ImmixEnskogTransport(&S->real, &e));
    th->eta = e.eta, th->eta_k = e.eta_kin, th->eta_c = e.eta_col, th->p = e.p;
    PetscCall(PetscSNPrintf(th->what, sizeof th->what, "Enskog NS (GHD, first Sonine, Maxwellian HCS; src/collision/enskog.c) at phi = %g", (double)S->real.phi));
  } else {
    ImmixMultiCoefficients c;
    PetscInt               M;
    PetscCall(ImmixCollisionTransport(coll, &S->real, &c));
    PetscCall(ImmixCollisionGetSonineOrder(coll, &M));
    th->eta = c.eta, th->eta_k = c.eta, th->eta_c = 0, th->p = 1;
    PetscCall(PetscSNPrintf(th->what, sizeof th->what, "dilute hard-sphere NS (immix transport -collision hard_spheres, Sonine order %" PetscInt_FMT ")", M));
  }
  PetscFunctionReturn(0);
}

static PetscErrorCode HSColumns(ImmixTable t, ImmixCollision coll, PetscInt s)
{
  PetscFunctionBegin;
  PetscCall(ImmixAppAddSpeciesColumns(t, s, coll));
  PetscCall(ImmixTableAddColumn(t, "phi", "packing fraction"));
  PetscCall(ImmixTableAddColumn(t, "tau", "time since the shear started, units 1/nu_HS"));
  PetscCall(ImmixTableAddColumn(t, "astar", "a* = a/nu_HS(T) (replica mean)"));
  PetscCall(ImmixTableAddColumn(t, "T", "T/T(0)"));
  PetscCall(ImmixTableAddColumn(t, "T_err", "standard error"));
  PetscCall(ImmixTableAddColumn(t, "Pxy_k", "kinetic P^k_xy/(nT) = sum m V_x V_y/(N T) at the sample"));
  PetscCall(ImmixTableAddColumn(t, "Pxy_k_err", "standard error"));
  PetscCall(ImmixTableAddColumn(t, "Pxy_c", "collisional P^c_xy/(nT) (ES.3), average over the interval before the sample"));
  PetscCall(ImmixTableAddColumn(t, "Pxy_c_err", "standard error"));
  PetscCall(ImmixTableAddColumn(t, "eta", "eta = eta_k + eta_c = -(P^k_xy + P^c_xy)/(nT a*), units nT/nu_HS(T)"));
  PetscCall(ImmixTableAddColumn(t, "eta_err", "standard error"));
  PetscCall(ImmixTableAddColumn(t, "eta_k", "kinetic eta_k = -P^k_xy/(nT a*)"));
  PetscCall(ImmixTableAddColumn(t, "eta_k_err", "standard error"));
  PetscCall(ImmixTableAddColumn(t, "eta_c", "collisional eta_c = -P^c_xy/(nT a*) (ES.5)"));
  PetscCall(ImmixTableAddColumn(t, "eta_c_err", "standard error"));
  PetscCall(ImmixTableAddColumn(t, "pc", "collisional pressure p_c/(nT) (virial, E.5)"));
  PetscCall(ImmixTableAddColumn(t, "pc_err", "standard error"));
  PetscCall(ImmixTableAddColumn(t, "eta_NS", "Navier-Stokes eta of the header, units nT/nu_HS"));
  PetscCall(ImmixTableAddColumn(t, "eta_k_NS", "its kinetic part"));
  PetscCall(ImmixTableAddColumn(t, "eta_c_NS", "its collisional part"));
  PetscCall(ImmixTableAddColumn(t, "dev", "(eta - eta_NS)/eta_err (sigmas; '-' at tau = 0)"));
  PetscFunctionReturn(0);
}

static PetscErrorCode HSRow(ImmixTable t, const Setup *S, ImmixCollision coll, const ImmixDSMCMultiShearResult *res, const HSTheory *th, PetscInt k)
{
  const PetscReal *v[16] = {res->astar, res->T, res->T_err, res->Pxy_k, res->Pxy_k_err, res->Pxy_c, res->Pxy_c_err, res->eta, res->eta_err, res->eta_k, res->eta_k_err, res->eta_c, res->eta_c_err, res->pc, res->pc_err};
  const char      *name[16] = {"astar", "T", "T_err", "Pxy_k", "Pxy_k_err", "Pxy_c", "Pxy_c_err", "eta", "eta_err", "eta_k", "eta_k_err", "eta_c", "eta_c_err", "pc", "pc_err"};

  PetscFunctionBegin;
  PetscCall(ImmixTableBeginRow(t));
  PetscCall(ImmixAppSetSpeciesValues(t, &S->real, coll));
  PetscCall(ImmixTableSetReal(t, "phi", S->real.phi));
  PetscCall(ImmixTableSetReal(t, "tau", res->tau[k]));
  for (PetscInt c = 0; c < 15; c++)
    if (v[c]) PetscCall(ImmixTableSetReal(t, name[c], v[c][k]));
  PetscCall(ImmixTableSetReal(t, "eta_NS", th->eta));
  PetscCall(ImmixTableSetReal(t, "eta_k_NS", th->eta_k));
  PetscCall(ImmixTableSetReal(t, "eta_c_NS", th->eta_c));
  if (k > 0 && res->eta_err[k] > 0) PetscCall(ImmixTableSetReal(t, "dev", (res->eta[k] - th->eta) / res->eta_err[k]));
  else PetscCall(ImmixTableSetString(t, "dev", "-"));
  PetscCall(ImmixTableEndRow(t));
  PetscFunctionReturn(0);
}
/* the hard-sphere table: ESMC against the NS viscosity */
static PetscErrorCode HSTable(const Setup *S, ImmixCollision coll, const HSTheory *th, const ImmixDSMCMultiShearResult *res)
{
  ImmixTable     t;
  PetscReal      worst = 0;
  PetscErrorCode ierr;

  PetscFunctionBegin;
  PetscCall(ImmixTableCreate(&t));
  PetscCall(ImmixTableAddComment(t, "immix dsmc-usf -collision hard_spheres (s = %" PetscInt_FMT " species, phi = %g): uniform shear flow u_x = a y, Enskog DSMC (ESMC, docs/enskog.md ES.1-ES.5) vs the Navier-Stokes eta", res->s, (double)S->real.phi));
  PetscCall(AddOptionsComment(t));
  PetscCall(ImmixTableAddComment(t, "units: n = T(0) = m_s = sigma_s = 1, tau = int nu_HS dt with nu_HS = n sigma_s^(d-1) sqrt(2T/m_s) (no chi); a* = a/nu_HS(T(tau)); pressures in units of the kinetic pressure nT(tau); eta = -P_xy/(nT a*) in units nT/nu_HS(T(tau)) (immix transport's units)"));
  PetscCall(ImmixTableAddComment(t, "DSMC: N = %" PetscInt_FMT ", %" PetscInt_FMT " replicas (seeds %lu + r), HCS equilibration %g, shear a*_0 = %g (%s protocol), Strang step %g, samples every %g; mean and standard error over the replicas of per-replica values", S->par.N, S->par.replicas, S->par.seed, (double)S->par.tau_equil, (double)S->sh.a0, Protocols[S->sh.protocol], (double)S->sh.dt, (double)S->par.sample_dt));
  PetscCall(ImmixTableAddComment(t, "theory: %s at the realised fractions x_k = N_k/N: eta = %.10g (kinetic %.10g, collisional %.10g), p/(nT) = %.10g", th->what, (double)th->eta, (double)th->eta_k, (double)th->eta_c, (double)th->p));
  PetscCall(HSColumns(t, coll, res->s));
  for (PetscInt k = 0; k < res->n; k++) {
    PetscCall(HSRow(t, S, coll, res, th, k));
    if (k > 0 && res->eta_err[k] > 0) worst = PetscMax(worst, PetscAbsReal(res->eta[k] - th->eta) / res->eta_err[k]);
  }
  if (res->nwin > 0) PetscCall(ImmixTableAddComment(t, "window %g <= tau <= %g (%" PetscInt_FMT " samples, a* = %.4g): eta DSMC = %.5g +- %.2g (kinetic %.5g +- %.2g, collisional %.5g +- %.2g), p_c/(nT) = %.5g +- %.2g; NS eta = %.5g (%.5g + %.5g): %.2f sigma", (double)S->sh.window[0], (double)S->sh.window[1], res->nwin, (double)res->astar_win, (double)res->eta_win, (double)res->eta_win_err, (double)res->eta_k_win, (double)res->eta_k_win_err, (double)res->eta_c_win, (double)res->eta_c_win_err, (double)res->pc_win, (double)res->pc_win_err, (double)th->eta, (double)th->eta_k, (double)th->eta_c, (double)((res->eta_win - th->eta) / res->eta_win_err)));
  PetscCall(ImmixTableAddComment(t, "largest |eta - eta_NS|/eta_err over the samples tau > 0: %.2f sigma (the transient and O(a*^2) included); %.3g collisions per second", (double)worst, (double)res->collisions_per_second));
  ierr = ImmixTableWrite(t, S->out);
  PetscCall(ImmixTableDestroy(&t));
  PetscCall(ierr);
  PetscFunctionReturn(0);
}

/* hard spheres at any phi: the ESMC against the NS viscosity (docs/enskog.md part 3) */
static PetscErrorCode RunHS(Setup *S, ImmixCollision coll)
{
  HSTheory                  th;
  ImmixDSMCMultiShearResult res;
  PetscErrorCode            ierr;

  PetscFunctionBegin;
  PetscCheck(!S->ode_only, PETSC_COMM_SELF, PETSC_ERR_SUP, "immix dsmc-usf -usf_ode_only: the closed second-moment equations (USF.1) hold for -collision maxwell only, not hard_spheres");
  PetscCall(GetHSTheory(S, coll, &th));
  S->par.kernel = IMMIX_DSMC_KERNEL_HARD_SPHERES;
  PetscCall(ImmixDSMCMultiShearRun(&S->base, &S->par, &S->sh, &res));
  ierr = HSTable(S, coll, &th, &res);
  PetscCall(ImmixDSMCMultiShearResultDestroy(&res));
  PetscCall(ierr);
  PetscFunctionReturn(0);
}

static PetscErrorCode Run(ImmixCollision coll)
{
  Setup           S;
  ImmixDSMCKernel kernel = IMMIX_DSMC_KERNEL_MAXWELL;

  PetscFunctionBegin;
  PetscCall(GetOptions(&S));
  if (S.help) PetscFunctionReturn(0);
  if (coll) { /* the hard-sphere kernel for its model; every other model goes to the Maxwell route, whose ODE set-up names what it accepts */
    ImmixCollisionType type;
    PetscCall(ImmixCollisionGetType(coll, &type));
    if (!strcmp(type, IMMIX_COLLISION_HARD_SPHERES)) PetscCall(ImmixCollisionGetDSMCKernel(coll, &kernel));
  }
  if (kernel == IMMIX_DSMC_KERNEL_HARD_SPHERES) PetscCall(RunHS(&S, coll));
  else PetscCall(RunMaxwell(&S, coll));
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixCommandDSMCUSF(void)
{
  ImmixCollision coll;
  PetscBool      plain;
  PetscErrorCode ierr;

  PetscFunctionBegin;
  PetscCall(ImmixAppCollision("dsmc-usf", IMMIX_COLLISION_CAP_HCS, "a collision model", &coll, &plain));
  ierr = Run(plain ? NULL : coll);
  PetscCall(ImmixCollisionDestroy(&coll));
  PetscCall(ierr);
  PetscFunctionReturn(0);
}
