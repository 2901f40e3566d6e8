/*
   immix hcs: the homogeneous cooling state over a sweep of one parameter (seed sect. 3),
   or, with -relax, the relaxation of the fourth moments (eq. 3.18) at one state point.
*/
#include "app.h"
#include <immix/hcs.h>
#include <immix/options.h>
#include "sweep.h"

typedef struct {
  PetscBool relax;
  PetscReal relax_tau_max;
  PetscInt  relax_n;
  PetscReal M0[2];
  PetscBool M0_set;
  PetscReal near; /* relative distance in ln(mu) to mu± flagged as near-critical */
} HCSOptions;

static PetscErrorCode HCSOptionsSetFromOptions(HCSOptions *o)
{
  PetscInt two = 2;

  PetscFunctionBegin;
  o->relax         = PETSC_FALSE;
  o->relax_tau_max = 20;
  o->relax_n       = 101;
  o->near          = 0.01;
  o->M0_set        = PETSC_FALSE;
  o->M0[0] = o->M0[1] = 0;
  PetscOptionsBegin(PETSC_COMM_WORLD, NULL, "immix hcs: homogeneous cooling state", NULL);
  PetscCall(PetscOptionsBool("-relax", "Instead of the steady state, print Lambda4(tau) of eq. 3.18 at the base state point", NULL, o->relax, &o->relax, NULL));
  PetscCall(ImmixOptionsRealMacro("-relax_tau_max", "Last tau of the relaxation table", 0.0, PETSC_TRUE, PETSC_MAX_REAL, &o->relax_tau_max, NULL));
  PetscCall(ImmixOptionsIntMacro("-relax_n", "Number of tau points of the relaxation table", 2, 1000000, &o->relax_n, NULL));
  PetscCall(PetscOptionsRealArray("-relax_M0", "Initial Lambda4_1,Lambda4_2 (default: Maxwellians at the HCS partial temperatures)", NULL, o->M0, &two, &o->M0_set));
  PetscCheck(!o->M0_set || two == 2, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "option -relax_M0 needs two comma-separated numbers Lambda4_1,Lambda4_2");
  PetscCall(ImmixOptionsRealMacro("-near_critical", "Flag points with |ln(mu/mu_pm)| below this as near-critical", 0.0, PETSC_FALSE, PETSC_MAX_REAL, &o->near, NULL));
  PetscOptionsEnd();
  PetscFunctionReturn(0);
}

static PetscErrorCode AddColumns(ImmixTable t)
{
  PetscFunctionBegin;
  PetscCall(ImmixAppAddStateColumns(t));
  PetscCall(ImmixTableAddColumn(t, "lambda", "T ∝ exp(lambda tau); lambda = -zeta/nu (eq. 3.7), units nu"));
  PetscCall(ImmixTableAddColumn(t, "p1", "p1* = n1 T1/p (dimensionless)"));
  PetscCall(ImmixTableAddColumn(t, "p2", "p2* = n2 T2/p = 1 - p1*"));
  PetscCall(ImmixTableAddColumn(t, "gamma", "T1/T2 (inf: diverges, ordered tracer limit)"));
  PetscCall(ImmixTableAddColumn(t, "E1_E", "energy ratio E1/E = p1*"));
  PetscCall(ImmixTableAddColumn(t, "Lambda4_1", "<v^4>_1/(n v0^4), v0^2 = 2T/mbar; inf: no steady value (xi >= 0)"));
  PetscCall(ImmixTableAddColumn(t, "Lambda4_2", "<v^4>_2/(n v0^4); inf: no steady value (xi >= 0)"));
  PetscCall(ImmixTableAddColumn(t, "xi", "largest eigenvalue of the fourth-degree matrix L (eq. 3.20), units nu"));
  PetscCall(ImmixTableAddColumn(t, "fourth", "steady: Lambda4 tend to steady values; diverges: xi >= 0; impurity_diverges (tracer only): gas moment steady, impurity <V^4> grows"));
  PetscCall(ImmixTableAddColumn(t, "phase", "tracer-limit phase at this mass ratio: ordered iff lambda1^(0) > lambda2^(0)"));
  PetscCall(ImmixTableAddColumn(t, "mu_minus", "critical mass ratio mu_HCS^(-) (eq. 3.21; <= 0: no light-impurity ordered phase)"));
  PetscCall(ImmixTableAddColumn(t, "mu_plus", "critical mass ratio mu_HCS^(+) (eq. 3.21; inf: none, elastic gas alpha22 = 1)"));
  PetscCall(ImmixTableAddColumn(t, "critical", "near: |ln(mu/mu_pm)| < -near_critical (tracer quantities diverge there)"));
  PetscCall(ImmixTableAddColumn(t, "relax_rate", "|lambda1^(0) - lambda2^(0)|: impurity-temperature relaxation rate, units nu"));
  PetscFunctionReturn(0);
}

static PetscErrorCode AddRow(ImmixTable t, const ImmixMixture *mix, const ImmixHCS *h, const HCSOptions *o)
{
  PetscFunctionBegin;
  PetscCall(ImmixTableBeginRow(t));
  PetscCall(ImmixAppSetStateValues(t, mix));
  PetscCall(ImmixTableSetReal(t, "lambda", h->lambda));
  PetscCall(ImmixTableSetReal(t, "p1", h->p[0]));
  PetscCall(ImmixTableSetReal(t, "p2", h->p[1]));
  /* at a critical point the tracer gamma (eq. 3.22) is 1/0: print inf, never rounding noise */
  PetscCall(ImmixTableSetReal(t, "gamma", mix->tracer && PetscAbsReal(h->lambda0[0] - h->lambda0[1]) <= 1e-10 * PetscAbsReal(h->lambda0[1]) ? IMMIX_INF : h->gamma));
  PetscCall(ImmixTableSetReal(t, "E1_E", h->E1_E));
  PetscCall(ImmixTableSetReal(t, "Lambda4_1", h->Lambda4[0]));
  PetscCall(ImmixTableSetReal(t, "Lambda4_2", h->Lambda4[1]));
  PetscCall(ImmixTableSetReal(t, "xi", h->xi));
  PetscCall(ImmixTableSetString(t, "fourth", h->fourth_exists ? "steady" : (h->Lambda4_gas_steady ? "impurity_diverges" : "diverges")));
  PetscCall(ImmixTableSetString(t, "phase", h->ordered ? "ordered" : "disordered"));
  PetscCall(ImmixTableSetReal(t, "mu_minus", h->mu_minus));
  PetscCall(ImmixTableSetReal(t, "mu_plus", h->mu_plus));
  PetscCall(ImmixTableSetString(t, "critical", h->dist_critical < o->near ? "near" : "no"));
  PetscCall(ImmixTableSetReal(t, "relax_rate", PetscAbsReal(h->lambda0[0] - h->lambda0[1])));
  PetscCall(ImmixTableEndRow(t));
  PetscFunctionReturn(0);
}

static PetscErrorCode RelaxationTable(ImmixTable t, const ImmixMixture *mix, const HCSOptions *o)
{
  ImmixHCS  h;
  PetscReal M0[2];

  PetscFunctionBegin;
  PetscCheck(!mix->tracer, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "option -relax needs a finite x1 (not -tracer)");
  PetscCall(ImmixHCSCompute(mix, &h));
  if (o->M0_set) {
    M0[0] = o->M0[0];
    M0[1] = o->M0[1];
  } else
    for (int i = 0; i < 2; i++) { /* Maxwellian: x_i d(d+2) (T_i/m_i)^2 / v0^4, T_i = p_i/x_i */
      PetscReal Ti = mix->x[i] > 0 ? h.p[i] / mix->x[i] : 1, v0sq = 2.0 / mix->mbar;
      M0[i]        = mix->x[i] * mix->d * (mix->d + 2) * PetscSqr(Ti / mix->m[i]) / PetscSqr(v0sq);
    }
  PetscCall(ImmixTableAddComment(t, "relaxation of the scaled fourth moments, eq. 3.18, from Lambda4(0) = (%.12g, %.12g)%s", (double)M0[0], (double)M0[1], o->M0_set ? "" : " (Maxwellians at the HCS partial temperatures)"));
  PetscCall(ImmixTableAddComment(t, "xi = %.12g: %s", (double)h.xi, h.fourth_exists ? "the moments tend to steady values" : "WARNING: xi >= 0, the moments grow without bound"));
  PetscCall(ImmixTableAddColumn(t, "tau", "collisions per particle, tau = int nu dt"));
  PetscCall(ImmixTableAddColumn(t, "Lambda4_1", "<v^4>_1/(n v0^4)"));
  PetscCall(ImmixTableAddColumn(t, "Lambda4_2", "<v^4>_2/(n v0^4)"));
  for (PetscInt k = 0; k < o->relax_n; k++) {
    PetscReal tau = o->relax_tau_max * k / (o->relax_n - 1), M[2];
    PetscCall(ImmixHCSFourthRelax(&h, M0, tau, M));
    PetscCall(ImmixTableBeginRow(t));
    PetscCall(ImmixTableSetReal(t, "tau", tau));
    PetscCall(ImmixTableSetReal(t, "Lambda4_1", M[0]));
    PetscCall(ImmixTableSetReal(t, "Lambda4_2", M[1]));
    PetscCall(ImmixTableEndRow(t));
  }
  PetscFunctionReturn(0);
}

static PetscErrorCode Rows(ImmixTable, const ImmixMixture *, const ImmixSweep *, const HCSOptions *, const char[]);

PetscErrorCode ImmixCommandHCS(void)
{
  ImmixMixture base;
  ImmixSweep   sweep;
  HCSOptions   o;
  ImmixTable   t;
  char         out[PETSC_MAX_PATH_LEN];
  PetscBool    help;
  PetscErrorCode ierr;

  PetscFunctionBegin;
  PetscCall(ImmixMixtureSetDefaults(&base));
  PetscCall(ImmixMixtureSetContext(&base, ImmixAppContext()));
  PetscCall(ImmixMixtureSetFromOptions(&base));
  {
    ImmixCollision coll;
    PetscBool      plain;
    PetscCall(ImmixAppCollision("hcs", IMMIX_COLLISION_CAP_HCS, "the homogeneous cooling state", &coll, &plain));
    if (base.s != 2 || !plain) { /* s species or another collision model: the general command */
      ierr = ImmixCommandHCSSpecies(&base, coll);
      PetscCall(ImmixCollisionDestroy(&coll));
      PetscCall(ierr);
      PetscFunctionReturn(0);
    }
  }
  PetscCall(ImmixSweepSetFromOptions(&sweep));
  PetscCall(HCSOptionsSetFromOptions(&o));
  PetscCall(ImmixAppGetOutput(out, sizeof(out)));
  PetscCall(ImmixOptionsCheckUnused());
  PetscCall(ImmixAppHelpOnly(&help));
  if (help) PetscFunctionReturn(0); /* -help: the options are listed, nothing is computed */

  PetscCall(ImmixTableCreate(&t));
  ierr = ImmixAppTableHeader(t, "hcs", &base);
  if (!ierr) ierr = Rows(t, &base, &sweep, &o, out);
  if (ierr) { /* the table (a streamed one: its temporary file) is freed on the error path too */
    PetscCall(ImmixTableDestroy(&t));
    PetscCall(ierr);
  }
  ierr = ImmixTableWrite(t, out); /* the table is freed also when the write fails */
  PetscCall(ImmixTableDestroy(&t));
  PetscCall(ierr);
  PetscFunctionReturn(0);
}

static PetscErrorCode Rows(ImmixTable t, const ImmixMixture *basep, const ImmixSweep *sweepp, const HCSOptions *op, const char out[])
{
  const ImmixMixture base = *basep;
  const ImmixSweep   sweep = *sweepp;
  const HCSOptions   o = *op;
  ImmixMixture       mix;
  PetscInt           n;
  char               sw[256];

  PetscFunctionBegin;
  if (o.relax) PetscCall(RelaxationTable(t, &base, &o));
  else {
    PetscCall(ImmixSweepComment(&sweep, sw, sizeof(sw)));
    PetscCall(ImmixTableAddComment(t, "%s", sw));
    PetscCall(ImmixTableAddComment(t, "%s", base.tracer ? "tracer limit x1 -> 0: closed forms of seed sect. 3.1 (eqs. 3.20.1-3.26)" : "exact finite-x1 solution (eqs. 3.4-3.20, p2* = 1 - p1*, M(inf) = -L^{-1} D)"));
    PetscCall(AddColumns(t));
    PetscCall(ImmixTableStream(t, out)); /* a long sweep streams its rows: memory independent of -sweep_n */
    PetscCall(ImmixSweepGetSize(&sweep, &n));
    for (PetscInt k = 0; k < n; k++) {
      ImmixHCS h;
      PetscCall(ImmixSweepGetPoint(&sweep, &base, k, &mix));
      if (mix.tracer) PetscCall(ImmixHCSTracer(&mix, &h));
      else PetscCall(ImmixHCSCompute(&mix, &h));
      PetscCall(AddRow(t, &mix, &h, &o));
    }
  }
  PetscFunctionReturn(0);
}
