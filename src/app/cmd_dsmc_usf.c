/*
   immix dsmc-usf: homogeneous uniform shear flow of an s-species inelastic Maxwell mixture,
   the DSMC (src/dsmc/multi.c, USF.7) against the exact second-moment evolution
   (src/transport/usf.c, USF.1-USF.3) and the Chapman-Enskog eta (immix transport).
   A command of its own: the table is a time series (one row per sampled tau) of one state
   point, unlike the one-row-per-state-point tables of immix dsmc.  docs/dsmc_usf.md.
*/
#include "app.h"
#include <immix/options.h>
#include <immix/usf.h>
#include <immix/multi.h>
#include <immix/dsmc_multi.h>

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

static PetscErrorCode Run(ImmixCollision coll)
{
  ImmixMixture              base, real;
  ImmixDSMCMultiParams      par;
  ImmixDSMCMultiShear       sh;
  ImmixDSMCMultiShearResult res;
  ImmixUSF                  u;
  ImmixUSFState            *ode = NULL;
  ImmixUSFTensor            P0[IMMIX_MAXS];
  ImmixTransportSolver       tr;
  ImmixMultiCoefficients    c;
  ImmixTable                t;
  char                      out[PETSC_MAX_PATH_LEN];
  PetscInt                  seed, s;
  PetscBool                 help, ode_only = PETSC_FALSE;
  PetscReal                 T0 = 0, worst = 0;

  PetscFunctionBegin;
  PetscCall(ImmixMixtureSetDefaults(&base));
  PetscCall(ImmixMixtureSetContext(&base, ImmixAppContext()));
  PetscCall(ImmixMixtureSetFromOptions(&base));
  s = base.s;
  PetscCall(ImmixDSMCMultiParamsSetDefaults(&par));
  par.N          = 20000;
  par.tau_equil  = 100;
  par.sample_dt  = 1;
  sh.a0          = 0;
  sh.protocol    = IMMIX_USF_PHYSICAL;
  sh.dt          = 0.05;
  sh.tau         = 50;
  sh.window[0]   = sh.window[1] = 0;
  seed           = (PetscInt)par.seed;
  PetscOptionsBegin(PETSC_COMM_WORLD, NULL, "Uniform shear flow: DSMC of s species against the exact second moments (immix dsmc-usf, docs/dsmc_usf.md)", NULL);
  PetscCall(ImmixOptionsIntMacro("-N", "Number of particles", 2, 100000000, &par.N, NULL));
  PetscCall(ImmixOptionsIntMacro("-replicas", "Independent replicas (error bars from their spread)", 2, 100000, &par.replicas, NULL));
  PetscCall(ImmixOptionsRealMacro("-tau_equil", "HCS equilibration before the shear starts, in tau", 0, PETSC_FALSE, 1e9, &par.tau_equil, NULL));
  PetscCall(ImmixOptionsRealMacro("-dsmc_sample_dt", "Interval (tau) of samples, rescalings and momentum removal (a multiple of -dsmc_shear_dt)", 0, PETSC_TRUE, 1e6, &par.sample_dt, NULL));
  PetscCall(ImmixOptionsIntMacro("-seed", "Seed of replica 0 (replica r uses seed + r)", 0, 2147483647, &seed, NULL));
  PetscCall(ImmixOptionsRealMacro("-dsmc_shear", "Reduced shear rate a*_0 = a/nu(T_0) at the start of the shear (required, > 0)", 0, PETSC_TRUE, 1e3, &sh.a0, NULL));
  PetscCall(ImmixOptionsRealMacro("-dsmc_shear_dt", "Shear step (tau) of the Strang split collide h/2 | shear h | collide h/2", 0, PETSC_TRUE, 1e3, &sh.dt, NULL));
  PetscCall(ImmixOptionsRealMacro("-dsmc_shear_tau", "Length (tau) of the sheared stage", 0, PETSC_TRUE, 1e7, &sh.tau, NULL));
  PetscCall(PetscOptionsEnum("-dsmc_shear_protocol", "physical: a constant in time, a* = a*_0 (T/T_0)^(-1/2) (the CE eta as a* -> 0); reduced: a* constant in tau", NULL, Protocols, (PetscEnum)sh.protocol, (PetscEnum *)&sh.protocol, NULL));
  {
    PetscInt nw = 2;
    PetscCall(PetscOptionsRealArray("-dsmc_shear_window", "w0,w1: average eta_usf over the samples with w0 <= tau <= w1 per replica (mean and error in the header)", NULL, sh.window, &nw, NULL));
  }
  PetscCall(PetscOptionsBool("-usf_ode_only", "Only the exact evolution from the HCS on the sample grid (no DSMC; the DSMC options are ignored)", NULL, ode_only, &ode_only, NULL));
  PetscOptionsEnd();
  par.seed = (unsigned long)seed;
  PetscCall(ImmixAppGetOutput(out, sizeof out));
  PetscCall(ImmixOptionsCheckUnused());
  PetscCall(ImmixAppHelpOnly(&help));
  if (help) PetscFunctionReturn(0);
  PetscCheck(sh.a0 > 0, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "option -dsmc_shear: give the reduced shear rate a*_0 > 0");

  if (!ode_only) { /* the gas (species, velocities; src/dsmc/multi.c), as immix dsmc estimates: refused before any allocation */
    const double per = sizeof(PetscInt) + (double)base.d * sizeof(double) + (par.msd_window > 0 ? (double)base.d * sizeof(double) + sizeof(double) : 0);
    char         detail[128];
    PetscCall(PetscSNPrintf(detail, sizeof(detail), "%.0f bytes per particle x N = %.4g", per, (double)par.N));
    PetscCall(ImmixAppCheckResources("dsmc-usf", per * (double)par.N + 1e6, detail, "-N", 0.5 * (double)par.N * (double)par.replicas * (double)(par.tau_equil + sh.tau)));
  }
  PetscCall(ImmixDSMCMultiRealisedMixture(&base, par.N, &real));
  PetscCall(ImmixUSFSetUp(&real, coll, sh.a0, sh.protocol, &u)); /* refuses non-Maxwell models before the run */
  PetscCall(ImmixTransportSolverCreate(PETSC_COMM_SELF, &tr));
  {
    PetscErrorCode ierr = ImmixTransportSolverSolve(tr, &real);
    if (!ierr) ierr = ImmixTransportSolverGetCoefficients(tr, &c);
    PetscCall(ImmixTransportSolverDestroy(&tr)); /* also on the error path */
    PetscCall(ierr);
  }
  if (ode_only) {
    PetscCall(ODEOnly(&real, &u, &c, par.sample_dt, sh.tau, out));
    PetscFunctionReturn(0);
  }

  PetscCall(ImmixDSMCMultiShearRun(&base, &par, &sh, &res));
  /* the exact evolution from the DSMC's own start: isotropic P_i = p_i I with the measured
     replica-mean trace shares at tau = 0 */
  for (PetscInt i = 0; i < s; i++) {
    P0[i].xx = P0[i].yy = P0[i].zz = res.p[i];
    P0[i].xy = 0;
    T0 += P0[i].xx;
  }
  for (PetscInt i = 0; i < s; i++) P0[i].xx = P0[i].yy = P0[i].zz = P0[i].xx / T0;
  {
    PetscErrorCode ierr = PetscMalloc1(res.n, &ode);
    if (!ierr) ierr = ImmixUSFEvolve(&u, P0, res.n, res.tau, ode);
    if (ierr) { /* the DSMC result and the ODE buffer are freed on the error path too */
      PetscCall(PetscFree(ode));
      PetscCall(ImmixDSMCMultiShearResultDestroy(&res));
      PetscCall(ierr);
    }
  }

  PetscCall(ImmixTableCreate(&t));
  PetscCall(ImmixTableAddComment(t, "immix dsmc-usf (s = %" PetscInt_FMT " species): uniform shear flow u_x = a y, DSMC vs the exact second moments (docs/dsmc_usf.md USF.1-USF.7)", s));
  {
    char *opts;
    PetscCall(PetscOptionsGetAll(NULL, &opts));
    PetscCall(ImmixTableAddComment(t, "options: %s", opts));
    PetscCall(PetscFree(opts));
  }
  PetscCall(ImmixTableAddComment(t, "units: n = T(0) = m_s = 1, tau = int nu dt with nu = A n sqrt(T) (counts collisions per particle); a* = a/nu(T(tau)); P*_xy = P_xy/p(tau); eta_usf = -P*_xy/a* in units p/nu(T(tau)) (immix transport's units)"));
  PetscCall(ImmixTableAddComment(t, "DSMC: N = %" PetscInt_FMT ", %" PetscInt_FMT " replicas (seeds %lu + r), HCS equilibration %g, shear a*_0 = %g (%s protocol), Strang step %g, samples every %g; mean and standard error over the replicas of per-replica values", par.N, par.replicas, par.seed, (double)par.tau_equil, (double)sh.a0, Protocols[sh.protocol], (double)sh.dt, (double)par.sample_dt));
  PetscCall(ImmixTableAddComment(t, "exact ODE (USF.1-USF.2, GSL rk8pd, rtol %g) from the DSMC's measured trace shares at tau = 0; CE: immix transport at the realised fractions x_k = N_k/N: eta = %.10g, lambda = %.10g, HCS p_1* = %.10g", (double)u.rtol, (double)c.eta, (double)c.lambda, (double)u.p0[0]));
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
  for (PetscInt k = 0; k < res.n; k++) {
    PetscReal pode = 0, nsd = 0, nsd_ode = 0;
    for (PetscInt i = 0; i < s; i++) pode += ImmixUSFPressure(real.d, &ode[k].P[i]);
    PetscCall(ImmixTableBeginRow(t));
    PetscCall(ImmixAppSetSpeciesValues(t, &real, NULL));
    PetscCall(ImmixTableSetReal(t, "tau", res.tau[k]));
    PetscCall(ImmixTableSetReal(t, "astar", res.astar[k]));
    PetscCall(ImmixTableSetReal(t, "astar_ode", ode[k].astar));
    PetscCall(ImmixTableSetReal(t, "T", res.T[k]));
    PetscCall(ImmixTableSetReal(t, "T_err", res.T_err[k]));
    PetscCall(ImmixTableSetReal(t, "T_ode", ode[k].T));
    PetscCall(ImmixTableSetReal(t, "Pxy", res.Pxy[k]));
    PetscCall(ImmixTableSetReal(t, "Pxy_err", res.Pxy_err[k]));
    PetscCall(ImmixTableSetReal(t, "Pxy_ode", ode[k].Pxy));
    PetscCall(ImmixTableSetReal(t, "eta", res.eta[k]));
    PetscCall(ImmixTableSetReal(t, "eta_err", res.eta_err[k]));
    PetscCall(ImmixTableSetReal(t, "eta_ode", ode[k].eta));
    PetscCall(ImmixTableSetReal(t, "eta_CE", c.eta));
    if (k > 0 && res.eta_err[k] > 0) {
      const PetscReal dv = (res.eta[k] - ode[k].eta) / res.eta_err[k];
      worst = PetscMax(worst, PetscAbsReal(dv));
      PetscCall(ImmixTableSetReal(t, "dev", dv));
    } else PetscCall(ImmixTableSetString(t, "dev", "-"));
    for (PetscInt i = 0; i < s; i++) {
      const ImmixUSFTensor *m = &res.P[k * s + i], *e = &res.P_err[k * s + i], *o = &ode[k].P[i];
      PetscCall(Set(t, "eta_%d", i, -m->xy / res.astar[k]));
      PetscCall(Set(t, "eta_%d_err", i, e->xy / res.astar[k]));
      PetscCall(Set(t, "eta_%d_ode", i, -o->xy / (pode * ode[k].astar)));
      PetscCall(Set(t, "eta_%d_CE", i, c.eta_i[i]));
      PetscCall(Set(t, "p_%d", i, res.p[k * s + i]));
      PetscCall(Set(t, "p_%d_err", i, res.p_err[k * s + i]));
      PetscCall(Set(t, "p_%d_ode", i, ImmixUSFPressure(real.d, o) / pode));
      nsd += m->xx - m->yy;
      nsd_ode += (o->xx - o->yy) / pode;
    }
    PetscCall(ImmixTableSetReal(t, "Pxx_Pyy", nsd));
    PetscCall(ImmixTableSetReal(t, "Pxx_Pyy_ode", nsd_ode));
    PetscCall(ImmixTableEndRow(t));
  }
  if (res.nwin > 0) {
    PetscReal ew = 0;
    for (PetscInt k = 0; k < res.n; k++)
      if (res.tau[k] >= sh.window[0] - 1e-9 && res.tau[k] <= sh.window[1] + 1e-9) ew += ode[k].eta / res.nwin;
    PetscCall(ImmixTableAddComment(t, "window %g <= tau <= %g (%" PetscInt_FMT " samples): eta_usf DSMC = %.5g +- %.2g, exact ODE = %.5g (%.2f sigma), CE eta = %.5g", (double)sh.window[0], (double)sh.window[1], res.nwin, (double)res.eta_win, (double)res.eta_win_err, (double)ew, (double)((res.eta_win - ew) / res.eta_win_err), (double)c.eta));
  }
  PetscCall(ImmixTableAddComment(t, "largest |eta - eta_ode|/eta_err over the samples tau > 0: %.2f sigma; %.3g collisions per second", (double)worst, (double)res.collisions_per_second));
  {
    PetscErrorCode ierr = ImmixTableWrite(t, out);
    PetscCall(ImmixTableDestroy(&t));
    PetscCall(PetscFree(ode));
    PetscCall(ImmixDSMCMultiShearResultDestroy(&res));
    PetscCall(ierr);
  }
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
