/*
   immix hcs / immix transport for mixtures of s != 2 species (-species s -masses ...
   -x ... -restitution ...): one row per state point, per-species columns named by index
   (T_1 ... T_s), per-pair columns D_ij.  The binary commands (cmd_hcs.c, cmd_transport.c)
   hand over here when the mixture does not have two species, or (any s) when the collision
   model (-collision) is not the plain IMM: then through ImmixCollisionHCS/Transport, with the
   model, its units and the diameters sigma_i in the table.  Units n = T = m_s = nu = 1
   (collision models based on hard spheres: also sigma_s = 1 and nu = nu_HS).
*/
#include "app.h"
#include "sweep.h"
#include <immix/multi.h>
#include <immix/options.h>
#include <immix/dsmc_multi.h>

/* the name of a per-species (j < 0) or per-pair column: fmt with the 1-based indices */
static PetscErrorCode ColumnName(const char fmt[], PetscInt i, PetscInt j, char name[], size_t len)
{
  PetscFunctionBegin;
  if (j >= 0) PetscCall(PetscSNPrintf(name, len, fmt, (int)i + 1, (int)j + 1));
  else PetscCall(PetscSNPrintf(name, len, fmt, (int)i + 1));
  PetscFunctionReturn(0);
}

static PetscErrorCode Column(ImmixTable t, const char fmt[], PetscInt i, PetscInt j, const char unit[])
{
  char name[32];

  PetscFunctionBegin;
  PetscCall(ColumnName(fmt, i, j, name, sizeof(name)));
  PetscCall(ImmixTableAddColumn(t, name, unit));
  PetscFunctionReturn(0);
}

static PetscErrorCode SetColumn(ImmixTable t, const char fmt[], PetscInt i, PetscInt j, PetscReal v)
{
  char name[32];

  PetscFunctionBegin;
  PetscCall(ColumnName(fmt, i, j, name, sizeof(name)));
  PetscCall(ImmixTableSetReal(t, name, v));
  PetscFunctionReturn(0);
}

/* state columns of an s-species mixture: d, m_i, x_i, alpha_ij (upper triangle); with a
   collision model other than the plain IMM also the diameters sigma_i */
PetscErrorCode ImmixAppAddSpeciesColumns(ImmixTable t, PetscInt s, ImmixCollision coll)
{
  PetscFunctionBegin;
  PetscCall(ImmixTableAddColumn(t, "d", "dimension"));
  for (PetscInt i = 0; i < s; i++) PetscCall(Column(t, "m_%d", i, -1, "mass of species i, units m_s"));
  for (PetscInt i = 0; i < s; i++) PetscCall(Column(t, "x_%d", i, -1, "mole fraction of species i (0: impurity)"));
  for (PetscInt i = 0; i < s; i++)
    for (PetscInt j = i; j < s; j++) PetscCall(Column(t, "alpha_%d%d", i, j, "restitution coefficient i-j"));
  if (coll)
    for (PetscInt i = 0; i < s; i++) PetscCall(Column(t, "sigma_%d", i, -1, "diameter of species i, units sigma_s"));
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixAppSetSpeciesValues(ImmixTable t, const ImmixMixture *mix, ImmixCollision coll)
{
  PetscFunctionBegin;
  PetscCall(ImmixTableSetInt(t, "d", mix->d));
  for (PetscInt i = 0; i < mix->s; i++) PetscCall(SetColumn(t, "m_%d", i, -1, mix->m[i]));
  for (PetscInt i = 0; i < mix->s; i++) PetscCall(SetColumn(t, "x_%d", i, -1, mix->x[i]));
  for (PetscInt i = 0; i < mix->s; i++)
    for (PetscInt j = i; j < mix->s; j++) PetscCall(SetColumn(t, "alpha_%d%d", i, j, mix->alpha[i][j]));
  if (coll)
    for (PetscInt i = 0; i < mix->s; i++) PetscCall(SetColumn(t, "sigma_%d", i, -1, mix->sigma[i]));
  PetscFunctionReturn(0);
}

static PetscErrorCode Header(ImmixTable t, const char command[], const ImmixMixture *mix, const ImmixSweep *sweep, ImmixCollision coll)
{
  char *opts, sw[256];

  PetscFunctionBegin;
  PetscCall(ImmixTableAddComment(t, "immix %s (s = %" PetscInt_FMT " species)", command, mix->s));
  PetscCall(PetscOptionsGetAll(NULL, &opts));
  PetscCall(ImmixTableAddComment(t, "options: %s", opts));
  PetscCall(PetscFree(opts));
  PetscCall(ImmixSweepComment(sweep, sw, sizeof(sw)));
  PetscCall(ImmixTableAddComment(t, "%s", sw));
  if (coll) {
    ImmixCollisionType type;
    PetscCall(ImmixCollisionGetType(coll, &type));
    PetscCall(ImmixTableAddComment(t, "collision model: %s (docs/collision_models.md)", type));
    PetscCall(ImmixTableAddComment(t, "units: n = T = m_s = sigma_s = 1 (so p = 1; m_s, sigma_s: mass and diameter of the last species); every nu in the column units is nu_HS = n sigma_s^(d-1) sqrt(2T/m_s); tau = int nu_HS dt"));
  } else PetscCall(ImmixTableAddComment(t, "units: n = T = m_s = nu = 1 (so p = 1; m_s: mass of the last species); nu = A n sqrt(T) (plain vanilla model, seed eq. 2.21); tau counts collisions per particle"));
  PetscFunctionReturn(0);
}

/* after every SetFromOptions of the command: -o, the unknown-option check, -help (then
   *t = NULL: nothing is computed), the table with its header, state columns and lambda */
static PetscErrorCode BeginTable(const char command[], const ImmixMixture *base, const ImmixSweep *sweep, ImmixCollision coll, const char comment[], char out[], size_t len, ImmixTable *t)
{
  PetscBool help;

  PetscFunctionBegin;
  *t = NULL;
  PetscCall(ImmixAppGetOutput(out, len));
  PetscCall(ImmixOptionsCheckUnused());
  PetscCall(ImmixAppHelpOnly(&help));
  if (help) PetscFunctionReturn(0); /* -help: the options are listed, nothing is computed */
  PetscCall(ImmixTableCreate(t));
  PetscCall(Header(*t, command, base, sweep, coll));
  PetscCall(ImmixTableAddComment(*t, "%s", comment));
  PetscCall(ImmixAppAddSpeciesColumns(*t, base->s, coll));
  PetscCall(ImmixTableAddColumn(*t, "lambda", "HCS: T ∝ exp(lambda tau), lambda = -zeta/nu"));
  PetscFunctionReturn(0);
}

static PetscErrorCode EndTable(ImmixTable *t, const char out[])
{
  PetscErrorCode ierr;

  PetscFunctionBegin;
  ierr = ImmixTableWrite(*t, out); /* the table is freed also when the write fails */
  PetscCall(ImmixTableDestroy(t));
  PetscCall(ierr);
  PetscFunctionReturn(0);
}

static const char *CoefStatus(ImmixCoefStatus st)
{
  return st == IMMIX_COEF_OK ? "ok" : (st == IMMIX_COEF_DIVERGES ? "diverges" : "does_not_exist");
}

/* the status of one group of coefficients (mass, visc, heat): a condition estimate above 1e8
   (fewer than 8 reliable digits) is near_pole at any size; "ok" with a coefficient above
   IMMIX_APP_HUGE says why (issue 19): an ill-conditioned system (condition estimate above
   1e6: near a pole of the model's moment equations), a species below 1e-6 (an impurity's
   coefficients grow as 1/x_i), a mass ratio of 1e9 or more, or else "large" */
static void GroupStatus(const ImmixMixture *mix, ImmixCoefStatus st, PetscReal cond, PetscInt n, const PetscReal v[], char buf[], size_t len)
{
  PetscReal big = 0, xmin = 1, mmin = PETSC_MAX_REAL, mmax = 0;

  snprintf(buf, len, "%s", CoefStatus(st));
  if (st != IMMIX_COEF_OK) return;
  if (cond > 1e8) { /* fewer than 8 of the 16 digits survive the solve: near a pole, whatever the size */
    snprintf(buf, len, "near_pole:cond=%.2g", (double)cond);
    return;
  }
  for (PetscInt k = 0; k < n; k++)
    if (!PetscIsNanReal(v[k])) big = PetscMax(big, PetscAbsReal(v[k]));
  if (!(big > IMMIX_APP_HUGE)) return;
  for (PetscInt i = 0; i < mix->s; i++) {
    xmin = PetscMin(xmin, mix->x[i]);
    mmin = PetscMin(mmin, mix->m[i]);
    mmax = PetscMax(mmax, mix->m[i]);
  }
  if (cond > 1e6) snprintf(buf, len, "near_pole:cond=%.2g", (double)cond);
  else if (xmin < 1.000001e-6) snprintf(buf, len, "small_x:%.3g", (double)xmin);
  else if (mmax >= 1e9 * mmin) snprintf(buf, len, "mass_ratio:%.3g", (double)(mmax / mmin));
  else snprintf(buf, len, "large");
}

/* the closed forms of -tracer exist for the plain IMM only */
static PetscErrorCode CheckTracer(const ImmixMixture *base, ImmixCollision coll)
{
  ImmixCollisionType type;

  PetscFunctionBegin;
  if (!coll || !base->tracer) PetscFunctionReturn(0);
  PetscCall(ImmixCollisionGetType(coll, &type));
  SETERRQ(PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "option -tracer: the tracer closed forms exist for -collision maxwell only; with -collision %s give -x1 0 (an impurity, solved exactly)", type);
}

/* one point of a sweep, through ImmixAppTryPoint (a solver failure flags the row) */
typedef struct {
  ImmixCollision         coll;
  ImmixTransportSolver   tr;
  const ImmixMixture    *mix;
  ImmixMultiHCS          h;
  ImmixMultiCoefficients c;
} Point;

static PetscErrorCode HCSPoint(void *ctx)
{
  Point *pt = (Point *)ctx;

  PetscFunctionBegin;
  if (pt->coll) PetscCall(ImmixCollisionHCS(pt->coll, pt->mix, &pt->h));
  else PetscCall(ImmixMultiHCSCompute(pt->mix, &pt->h));
  PetscFunctionReturn(0);
}

static PetscErrorCode TransportPoint(void *ctx)
{
  Point *pt = (Point *)ctx;

  PetscFunctionBegin;
  if (pt->coll) PetscCall(ImmixCollisionTransport(pt->coll, pt->mix, &pt->c));
  else {
    PetscCall(ImmixTransportSolverSolve(pt->tr, pt->mix));
    PetscCall(ImmixTransportSolverGetCoefficients(pt->tr, &pt->c));
  }
  PetscFunctionReturn(0);
}

/* the row of a failed point: its state, the status columns "failed", the rest '-' */
static PetscErrorCode FailedRow(ImmixTable t, const ImmixMixture *mix, ImmixCollision coll, const char *status[], const char msg[])
{
  PetscFunctionBegin;
  PetscCall(ImmixTableBeginRow(t));
  PetscCall(ImmixAppSetSpeciesValues(t, mix, coll));
  for (PetscInt i = 0; status[i]; i++) PetscCall(ImmixTableSetString(t, status[i], "failed"));
  PetscCall(ImmixTableEndRow(t));
  PetscCall(ImmixTableAddComment(t, "WARNING: a row is marked failed: %s", msg));
  PetscFunctionReturn(0);
}

/* a model with a dense (Enskog) form: the packing fraction, chi_ij at contact and the
   equation of state at the HCS partial temperatures (docs/enskog.md) */
static PetscErrorCode DenseColumns(ImmixTable t, PetscInt s)
{
  PetscFunctionBegin;
  PetscCall(ImmixTableAddColumn(t, "phi", "total solid packing fraction (-packing_fraction; 0: dilute)"));
  for (PetscInt i = 0; i < s; i++)
    for (PetscInt j = i; j < s; j++) PetscCall(Column(t, "chi_%d%d", i, j, "pair correlation at contact chi_ij (-rdf; 1 at phi = 0)"));
  PetscCall(ImmixTableAddColumn(t, "pressure", "p/(n T): kinetic sum_i x_i T_i/T = 1 plus collisional transfer (Enskog equation of state, docs/enskog.md E.3)"));
  PetscFunctionReturn(0);
}

static PetscErrorCode DenseValues(ImmixTable t, const ImmixMixture *mix, const ImmixMultiHCS *h)
{
  PetscReal p;

  PetscFunctionBegin;
  PetscCall(ImmixTableSetReal(t, "phi", mix->phi));
  for (PetscInt i = 0; i < mix->s; i++)
    for (PetscInt j = i; j < mix->s; j++) PetscCall(SetColumn(t, "chi_%d%d", i, j, mix->chi[i][j]));
  PetscCall(ImmixMixturePressure(mix, h->T, &p, NULL));
  PetscCall(ImmixTableSetReal(t, "pressure", p));
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixCommandHCSSpecies(const ImmixMixture *base, ImmixCollision coll)
{
  ImmixSweep sweep;
  ImmixTable t;
  char       out[PETSC_MAX_PATH_LEN];
  PetscInt   n, s = base->s;
  PetscBool  fourth_matrix = PETSC_TRUE, dense = PETSC_FALSE;

  PetscFunctionBegin;
  PetscCall(CheckTracer(base, coll));
  if (coll) PetscCall(ImmixCollisionHasDenseForm(coll, &dense)); /* phi, chi_ij, pressure columns */
  PetscCall(ImmixSweepSetFromOptions(&sweep));
  PetscCall(BeginTable("hcs", base, &sweep, coll, coll ? "HCS of the collision model (docs/collision_models.md): for maxwell_improved the fixed point of the temperature ratios (Newton, MR.5), then the Perron pair at the converged rates and the exact fourth moments of that IMM" : "exact HCS of s species (docs/multicomponent.md M.2-M.3): Perron pair of the second-degree matrix, fourth moments -L^{-1} D where xi < 0", out, sizeof(out), &t));
  if (!t) PetscFunctionReturn(0);
  for (PetscInt i = 0; i < s; i++) PetscCall(Column(t, "p_%d", i, -1, "p_i* = n_i T_i/p (sum 1) = energy fraction of species i"));
  for (PetscInt i = 0; i < s; i++) PetscCall(Column(t, "T_%d", i, -1, "T_i/T (inf: ordered impurity, x_i = 0)"));
  for (PetscInt i = 0; i < s; i++) PetscCall(Column(t, "Lambda4_%d", i, -1, "x_i <V^4>_i/v0^4, v0^2 = 2T/mbar, mbar = m_1 m_s/(m_1+m_s); inf where no steady value"));
  PetscCall(ImmixTableAddColumn(t, "xi", "largest real part of the eigenvalues of the fourth-degree matrix (steady fourth moments iff < 0); '-': the model has no such matrix (hard spheres: fourth moments from the Sonine approximation)"));
  PetscCall(ImmixTableAddColumn(t, "fourth", "steady | diverges | sonine (hard spheres: a2_i of the Sonine approximation, no stability statement) | failed (the solver failed at this point of a sweep: see the WARNING comment)"));
  for (PetscInt i = 0; i < s; i++) PetscCall(Column(t, "phase_%d", i, -1, "species with x_i = 0: ordered | disordered (tracer-limit phase); '-' for x_i > 0"));
  if (coll)
    for (PetscInt i = 0; i < s; i++) PetscCall(Column(t, "a2_%d", i, -1, "fourth cumulant d <V^4>_i/((d+2) <V^2>_i^2) - 1 (dimensionless; inf: fourth moment does not exist)"));
  if (coll) PetscCall(ImmixCollisionHas(coll, IMMIX_COLLISION_CAP_FOURTH, &fourth_matrix));
  if (dense) PetscCall(DenseColumns(t, s));
  PetscCall(ImmixTableStream(t, out)); /* a long sweep streams its rows: memory independent of -sweep_n */
  PetscCall(ImmixSweepGetSize(&sweep, &n));
  for (PetscInt k = 0; k < n; k++) {
    ImmixMixture  mix;
    ImmixMultiHCS h;
    Point         pt;
    PetscBool     failed;
    char          msg[2048];
    PetscCall(ImmixSweepGetPoint(&sweep, base, k, &mix));
    pt.coll = coll;
    pt.mix  = &mix;
    PetscCall(ImmixAppTryPoint(n > 1 ? PETSC_TRUE : PETSC_FALSE, HCSPoint, &pt, &failed, msg, sizeof(msg)));
    if (failed) {
      const char *status[] = {"fourth", NULL};
      PetscCall(FailedRow(t, &mix, coll, status, msg));
      continue;
    }
    h = pt.h;
    PetscCall(ImmixTableBeginRow(t));
    PetscCall(ImmixAppSetSpeciesValues(t, &mix, coll));
    if (coll)
      for (PetscInt i = 0; i < s; i++) PetscCall(SetColumn(t, "a2_%d", i, -1, h.a2[i]));
    if (dense) PetscCall(DenseValues(t, &mix, &h));
    PetscCall(ImmixTableSetReal(t, "lambda", h.lambda));
    for (PetscInt i = 0; i < s; i++) {
      char nm[32];
      PetscCall(SetColumn(t, "p_%d", i, -1, h.p[i]));
      PetscCall(SetColumn(t, "T_%d", i, -1, h.T[i]));
      PetscCall(SetColumn(t, "Lambda4_%d", i, -1, h.fourth_exists ? h.Lambda4[i] : IMMIX_INF));
      PetscCall(PetscSNPrintf(nm, sizeof(nm), "phase_%d", (int)i + 1));
      PetscCall(ImmixTableSetString(t, nm, h.impurity[i] ? (h.ordered[i] ? "ordered" : "disordered") : "-"));
    }
    if (fourth_matrix) {
      PetscCall(ImmixTableSetReal(t, "xi", h.xi));
      PetscCall(ImmixTableSetString(t, "fourth", h.fourth_exists ? "steady" : "diverges"));
    } else {
      PetscCall(ImmixTableSetString(t, "xi", "-"));
      PetscCall(ImmixTableSetString(t, "fourth", "sonine"));
    }
    PetscCall(ImmixTableEndRow(t));
  }
  PetscCall(EndTable(&t, out));
  PetscFunctionReturn(0);
}

/* the solver of the plain IMM (also with a model: -hcs_cumulant, -transport_monitor and the
   KSP options are read, and listed, once, here); a model that solves its own systems (hard
   spheres) has no cumulant choice and no KSPs */
static PetscErrorCode TransportSolverCreate(ImmixCollision coll, ImmixTransportSolver *tr)
{
  ImmixMultiRatesFn  fn;
  void              *ctx;
  PetscReal          tol;
  PetscBool          imm, given;
  ImmixCollisionType type;

  PetscFunctionBegin;
  PetscCall(ImmixTransportSolverCreate(PETSC_COMM_SELF, tr));
  PetscCall(ImmixTransportSolverSetFromOptions(*tr));
  if (!coll) PetscFunctionReturn(0);
  PetscCall(ImmixCollisionGetRates(coll, &fn, &ctx, &tol, &imm));
  PetscCall(PetscOptionsHasName(NULL, NULL, "-hcs_cumulant", &given));
  if (imm || !given) PetscFunctionReturn(0);
  PetscCall(ImmixCollisionGetType(coll, &type));
  PetscCall(ImmixTransportSolverDestroy(tr));
  SETERRQ(PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "option -hcs_cumulant is not available with -collision %s (its Sonine solution has no cumulant choice)", type);
}

static PetscErrorCode TransportColumns(ImmixTable t, PetscInt s)
{
  PetscFunctionBegin;
  for (PetscInt i = 0; i < s; i++)
    for (PetscInt j = 0; j < s - 1; j++) PetscCall(Column(t, "D_%d%d", i, j, "diffusion matrix D_ij, units T/(m_s nu)"));
  for (PetscInt i = 0; i < s; i++) PetscCall(Column(t, "Dp_%d", i, -1, "pressure diffusion Dp_i, units T/(m_s nu)"));
  for (PetscInt i = 0; i < s; i++) PetscCall(Column(t, "DT_%d", i, -1, "thermal diffusion DT_i, units T/(m_s nu)"));
  PetscCall(ImmixTableAddColumn(t, "eta", "shear viscosity sum_i eta_i, units p/nu"));
  for (PetscInt i = 0; i < s; i++) PetscCall(Column(t, "eta_%d", i, -1, "partial shear viscosity, units p/nu"));
  for (PetscInt j = 0; j < s - 1; j++) PetscCall(Column(t, "Dpp_%d", j, -1, "Dufour coefficient of grad x_j, units n/(m_s nu)"));
  PetscCall(ImmixTableAddColumn(t, "L", "pressure-energy coefficient, units T/(m_s nu)"));
  PetscCall(ImmixTableAddColumn(t, "kappa", "thermal conductivity, units p/(m_s nu)"));
  for (PetscInt i = 0; i < s; i++) PetscCall(Column(t, "kappa_%d", i, -1, "partial thermal conductivity, units p/(m_s nu)"));
  PetscCall(ImmixTableAddColumn(t, "mass_status", "ok | diverges | does_not_exist | failed (the solver failed at this point of a sweep: see the WARNING comment); near_pole:cond=C (condition estimate above 1e8, or above 1e6 with a coefficient of the group above 1e8), with a coefficient above 1e8 otherwise small_x:X (a species below 1e-6), mass_ratio:R (>= 1e9) or large"));
  PetscCall(ImmixTableAddColumn(t, "visc_status", "ok | diverges | does_not_exist | failed"));
  PetscCall(ImmixTableAddColumn(t, "heat_status", "ok | diverges | does_not_exist | failed"));
  PetscFunctionReturn(0);
}

/* the three status columns of one row (GroupStatus over each group's coefficients) */
static PetscErrorCode TransportStatuses(ImmixTable t, const ImmixMixture *mix, const ImmixMultiCoefficients *c)
{
  const PetscInt s = mix->s;
  PetscReal      v[IMMIX_MAXS * IMMIX_MAXS + 2 * IMMIX_MAXS + 2];
  PetscInt       nv = 0;
  char           st[64];

  PetscFunctionBegin;
  for (PetscInt i = 0; i < s; i++) {
    for (PetscInt j = 0; j < s - 1; j++) v[nv++] = c->D[i][j];
    v[nv++] = c->Dp[i];
    v[nv++] = c->DT[i];
  }
  GroupStatus(mix, c->mass_status, c->cond[0], nv, v, st, sizeof(st));
  PetscCall(ImmixTableSetString(t, "mass_status", st));
  nv      = 0;
  v[nv++] = c->eta;
  for (PetscInt i = 0; i < s; i++) v[nv++] = c->eta_i[i];
  GroupStatus(mix, c->visc_status, c->cond[1], nv, v, st, sizeof(st));
  PetscCall(ImmixTableSetString(t, "visc_status", st));
  nv      = 0;
  v[nv++] = c->L;
  v[nv++] = c->kappa;
  for (PetscInt j = 0; j < s - 1; j++) v[nv++] = c->Dpp[j];
  for (PetscInt i = 0; i < s; i++) v[nv++] = c->kappa_i[i];
  GroupStatus(mix, c->heat_status, PetscMax(c->cond[0], c->cond[2]), nv, v, st, sizeof(st));
  PetscCall(ImmixTableSetString(t, "heat_status", st));
  PetscFunctionReturn(0);
}

static PetscErrorCode TransportRow(ImmixTable t, const ImmixMixture *mix, ImmixCollision coll, const ImmixMultiCoefficients *c)
{
  const PetscInt s = mix->s;

  PetscFunctionBegin;
  PetscCall(ImmixTableBeginRow(t));
  PetscCall(ImmixAppSetSpeciesValues(t, mix, coll));
  PetscCall(ImmixTableSetReal(t, "lambda", c->lambda));
  for (PetscInt i = 0; i < s; i++) {
    for (PetscInt j = 0; j < s - 1; j++) PetscCall(SetColumn(t, "D_%d%d", i, j, c->D[i][j]));
    PetscCall(SetColumn(t, "Dp_%d", i, -1, c->Dp[i]));
    PetscCall(SetColumn(t, "DT_%d", i, -1, c->DT[i]));
    PetscCall(SetColumn(t, "eta_%d", i, -1, c->eta_i[i]));
    PetscCall(SetColumn(t, "kappa_%d", i, -1, c->kappa_i[i]));
  }
  for (PetscInt j = 0; j < s - 1; j++) PetscCall(SetColumn(t, "Dpp_%d", j, -1, c->Dpp[j]));
  PetscCall(ImmixTableSetReal(t, "eta", c->eta));
  PetscCall(ImmixTableSetReal(t, "L", c->L));
  PetscCall(ImmixTableSetReal(t, "kappa", c->kappa));
  PetscCall(TransportStatuses(t, mix, c));
  PetscCall(ImmixTableEndRow(t));
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixCommandTransportSpecies(const ImmixMixture *base, ImmixCollision coll)
{
  ImmixSweep           sweep;
  ImmixTable           t;
  ImmixTransportSolver tr;
  char                 out[PETSC_MAX_PATH_LEN];
  PetscInt             n;

  PetscFunctionBegin;
  PetscCall(CheckTracer(base, coll));
  PetscCall(ImmixSweepSetFromOptions(&sweep));
  PetscCall(TransportSolverCreate(coll, &tr));
  PetscCall(BeginTable("transport", base, &sweep, coll, "j_i = -sum_j (m_i m_j n/rho) D_ij grad x_j - (rho/p) Dp_i grad p - (rho/T) DT_i grad T (j = 1..s-1, x_s = 1 - sum); q = -T^2 sum_j Dpp_j grad x_j - L grad p - kappa grad T (docs/multicomponent.md)", out, sizeof(out), &t));
  if (!t) { /* -help */
    PetscCall(ImmixTransportSolverDestroy(&tr));
    PetscFunctionReturn(0);
  }
  PetscCall(TransportColumns(t, base->s));
  PetscCall(ImmixTableStream(t, out)); /* a long sweep streams its rows: memory independent of -sweep_n */
  PetscCall(ImmixSweepGetSize(&sweep, &n));
  for (PetscInt k = 0; k < n; k++) {
    ImmixMixture mix;
    Point        pt;
    PetscBool    failed;
    char         msg[2048];
    PetscCall(ImmixSweepGetPoint(&sweep, base, k, &mix));
    pt.coll = coll;
    pt.tr   = tr;
    pt.mix  = &mix;
    PetscCall(ImmixAppTryPoint(n > 1 ? PETSC_TRUE : PETSC_FALSE, TransportPoint, &pt, &failed, msg, sizeof(msg)));
    if (failed) {
      const char *status[] = {"mass_status", "visc_status", "heat_status", NULL};
      PetscCall(FailedRow(t, &mix, coll, status, msg));
      continue;
    }
    PetscCall(TransportRow(t, &mix, coll, &pt.c));
  }
  PetscCall(EndTable(&t, out));
  PetscCall(ImmixTransportSolverDestroy(&tr));
  PetscFunctionReturn(0);
}

/* immix spectrum for s != 2: one row per eigenvalue of the linearised operator */
PetscErrorCode ImmixCommandSpectrumSpecies(const ImmixMixture *base, ImmixSpectrum sp)
{
  ImmixSweep sweep;
  ImmixTable t;
  char       out[PETSC_MAX_PATH_LEN];
  PetscInt   n;

  PetscFunctionBegin;
  PetscCall(ImmixSweepSetFromOptions(&sweep));
  PetscCall(ImmixSpectrumSetFromOptions(sp));
  PetscCall(BeginTable("spectrum", base, &sweep, NULL, "eigenvalues of the linearised scaled Boltzmann operator about the HCS (docs/spectrum.md), s species: s density modes (0), momentum (-lambda/2), temperature (lambda/2)", out, sizeof(out), &t));
  if (!t) PetscFunctionReturn(0);
  PetscCall(ImmixTableAddColumn(t, "degree", "polynomial degree q of the block"));
  PetscCall(ImmixTableAddColumn(t, "ell", "rotational sector (-1: cartesian, not resolved)"));
  PetscCall(ImmixTableAddColumn(t, "re", "real part of the eigenvalue, units nu"));
  PetscCall(ImmixTableAddColumn(t, "im", "imaginary part, units nu"));
  PetscCall(ImmixTableAddColumn(t, "kind", "hydrodynamic | kinetic"));
  PetscCall(ImmixTableAddColumn(t, "mode", "density | momentum | temperature | mass-flux | temperature-ratio | shear | heat-flux | kinetic"));
  PetscCall(ImmixTableAddColumn(t, "multiplicity", "dimension of the harmonic space of degree ell"));
  PetscCall(ImmixSweepGetSize(&sweep, &n));
  for (PetscInt k = 0; k < n; k++) {
    ImmixMixture          mix;
    const ImmixMode      *m;
    const ImmixHierarchy *H;
    PetscInt              nm;
    PetscCall(ImmixSweepGetPoint(&sweep, base, k, &mix));
    PetscCall(ImmixSpectrumCompute(sp, &mix));
    PetscCall(ImmixSpectrumGetModes(sp, &nm, &m));
    PetscCall(ImmixSpectrumGetHierarchy(sp, &H));
    for (PetscInt r = 0; r < nm; r++) {
      PetscCall(ImmixTableBeginRow(t));
      PetscCall(ImmixAppSetSpeciesValues(t, &mix, NULL));
      PetscCall(ImmixTableSetReal(t, "lambda", H->lambda));
      PetscCall(ImmixTableSetInt(t, "degree", m[r].degree));
      PetscCall(ImmixTableSetInt(t, "ell", m[r].ell));
      PetscCall(ImmixTableSetReal(t, "re", m[r].re));
      PetscCall(ImmixTableSetReal(t, "im", m[r].im));
      PetscCall(ImmixTableSetString(t, "kind", m[r].hydrodynamic ? "hydrodynamic" : "kinetic"));
      PetscCall(ImmixTableSetString(t, "mode", m[r].name));
      PetscCall(ImmixTableSetInt(t, "multiplicity", m[r].multiplicity));
      PetscCall(ImmixTableEndRow(t));
    }
  }
  PetscCall(EndTable(&t, out));
  PetscFunctionReturn(0);
}

/* the mixture, the sweep and the DSMC parameters of immix dsmc -species s, and the comment of its table */
static PetscErrorCode DSMCSpeciesSetFromOptions(ImmixCollision coll, ImmixMixture *base, ImmixSweep *sweep, ImmixDSMCMultiParams *par, char comment[], size_t len)
{
  PetscInt           seed;
  ImmixCollisionType type = IMMIX_COLLISION_MAXWELL;

  PetscFunctionBegin;
  PetscCall(ImmixMixtureSetDefaults(base));
  PetscCall(ImmixMixtureSetContext(base, ImmixAppContext()));
  PetscCall(ImmixMixtureSetFromOptions(base));
  PetscCall(ImmixSweepSetFromOptions(sweep));
  PetscCall(ImmixDSMCMultiParamsSetDefaults(par));
  if (coll) { /* the model supplies the collision rule and rate (NULL: the plain IMM) */
    PetscCall(ImmixCollisionGetDSMCKernel(coll, &par->kernel));
    PetscCall(ImmixCollisionGetType(coll, &type));
  }
  seed = (PetscInt)par->seed;
  PetscOptionsBegin(PETSC_COMM_WORLD, NULL, "DSMC of the homogeneous mixture of s species (immix dsmc -species s, or -collision hard_spheres)", NULL);
  PetscCall(ImmixOptionsIntMacro("-N", "Number of particles", 2, 100000000, &par->N, NULL));
  PetscCall(ImmixOptionsIntMacro("-replicas", "Independent replicas (error bars from their spread)", 2, 100000, &par->replicas, NULL));
  PetscCall(ImmixOptionsRealMacro("-tau_equil", "Equilibration length in tau", 0, PETSC_FALSE, 1e9, &par->tau_equil, NULL));
  PetscCall(ImmixOptionsRealMacro("-tau_sample", "Sampling length in tau (per replica)", 0, PETSC_TRUE, 1e9, &par->tau_sample, NULL));
  PetscCall(ImmixOptionsRealMacro("-dsmc_sample_dt", "Interval (tau) of samples, rescalings and momentum removal", 0, PETSC_TRUE, 1e6, &par->sample_dt, NULL));
  PetscCall(ImmixOptionsIntMacro("-seed", "Seed of replica 0 (replica r uses seed + r)", 0, 2147483647, &seed, NULL));
  PetscOptionsEnd();
  par->seed = (unsigned long)seed;
  par->comm = PETSC_COMM_WORLD; /* replicas spread over the ranks; the statistics do not depend on their number */
  if (par->kernel == IMMIX_DSMC_KERNEL_MAXWELL) PetscCall(PetscSNPrintf(comment, len, "DSMC of s species (docs/dsmc.md): N = %" PetscInt_FMT ", %" PetscInt_FMT " replicas, tau %g + %g, seeds %lu + r; theory: exact HCS at the realised fractions x_k = N_k/N", par->N, par->replicas, (double)par->tau_equil, (double)par->tau_sample, par->seed));
  else {
    PetscInt M;
    PetscCall(ImmixCollisionGetSonineOrder(coll, &M));
    PetscCall(PetscSNPrintf(comment, len, "DSMC of s species, %s kernel (docs/dsmc_hard_spheres.md): N = %" PetscInt_FMT ", %" PetscInt_FMT " replicas, tau %g + %g (unit 1/nu_HS, lambda = -zeta*), seeds %lu + r; theory columns: the model's HCS (%s) at the realised fractions", type, par->N, par->replicas, (double)par->tau_equil, (double)par->tau_sample, par->seed, M == 0 ? "Maxwellian approximation, -sonine_order 0" : "first Sonine approximation, a2_k linear"));
  }
  PetscFunctionReturn(0);
}

static PetscErrorCode DSMCSpeciesColumns(ImmixTable t, PetscInt s, PetscBool dense)
{
  PetscFunctionBegin;
  PetscCall(ImmixTableAddColumn(t, "lambda_err", "standard error of lambda over the replicas"));
  PetscCall(ImmixTableAddColumn(t, "lambda_theory", "HCS lambda of the theory"));
  for (PetscInt k = 0; k < s; k++) {
    PetscCall(Column(t, "N_%d", k, -1, "particles of species k"));
    PetscCall(Column(t, "T_%d", k, -1, "T_k/T measured"));
    PetscCall(Column(t, "T_%d_err", k, -1, "standard error over the replicas"));
    PetscCall(Column(t, "T_%d_theory", k, -1, "T_k/T of the theory"));
    PetscCall(Column(t, "Lambda4_%d", k, -1, "x_k <V^4>_k/v0^4 measured"));
    PetscCall(Column(t, "Lambda4_%d_err", k, -1, "standard error over the replicas"));
    PetscCall(Column(t, "Lambda4_%d_theory", k, -1, "theory (inf: no steady fourth moments)"));
    PetscCall(Column(t, "a2_%d", k, -1, "fourth cumulant a2_k = d <V^4>_k/((d+2) <V^2>_k^2) - 1 measured (dimensionless)"));
    PetscCall(Column(t, "a2_%d_err", k, -1, "standard error over the replicas"));
    PetscCall(Column(t, "a2_%d_theory", k, -1, "a2_k of the theory (inf: fourth moment does not exist)"));
  }
  if (dense) {
    PetscCall(ImmixTableAddColumn(t, "phi", "total solid packing fraction (-packing_fraction)"));
    PetscCall(ImmixTableAddColumn(t, "pressure", "p/(n T) = 1 + collisional virial of the simulated collisions (docs/enskog.md E.3; 1 at phi = 0)"));
    PetscCall(ImmixTableAddColumn(t, "pressure_err", "standard error over the replicas"));
    PetscCall(ImmixTableAddColumn(t, "pressure_theory", "E.3 at the theory's partial temperatures"));
    PetscCall(ImmixTableAddColumn(t, "pressure_at_T", "E.3 at the measured partial temperatures T_k (E.3 holds for any isotropic distributions)"));
  }
  PetscCall(ImmixTableAddColumn(t, "collisions_per_second", "wall-clock rate of this run"));
  PetscFunctionReturn(0);
}

/* one point: the run, the theory at the realised fractions, the row */
static PetscErrorCode DSMCSpeciesRow(ImmixTable t, ImmixCollision coll, const ImmixMixture *mix, const ImmixDSMCMultiParams *par, PetscBool dense)
{
  ImmixMixture        real;
  ImmixDSMCMultiStats st;
  ImmixMultiHCS       h;

  PetscFunctionBegin;
  PetscCall(ImmixDSMCMultiRun(mix, par, &st));
  PetscCall(ImmixDSMCMultiRealisedMixture(mix, par->N, &real));
  if (coll) PetscCall(ImmixCollisionHCS(coll, &real, &h));
  else PetscCall(ImmixMultiHCSCompute(&real, &h));
  PetscCall(ImmixTableBeginRow(t));
  PetscCall(ImmixAppSetSpeciesValues(t, &real, coll));
  PetscCall(ImmixTableSetReal(t, "lambda", st.lambda));
  PetscCall(ImmixTableSetReal(t, "lambda_err", st.lambda_err));
  PetscCall(ImmixTableSetReal(t, "lambda_theory", h.lambda));
  for (PetscInt k = 0; k < mix->s; k++) {
    PetscCall(SetColumn(t, "N_%d", k, -1, (PetscReal)st.Nk[k]));
    PetscCall(SetColumn(t, "T_%d", k, -1, st.T[k]));
    PetscCall(SetColumn(t, "T_%d_err", k, -1, st.T_err[k]));
    PetscCall(SetColumn(t, "T_%d_theory", k, -1, h.T[k]));
    PetscCall(SetColumn(t, "Lambda4_%d", k, -1, st.Lambda4[k]));
    PetscCall(SetColumn(t, "Lambda4_%d_err", k, -1, st.Lambda4_err[k]));
    PetscCall(SetColumn(t, "Lambda4_%d_theory", k, -1, h.fourth_exists ? h.Lambda4[k] : IMMIX_INF));
    PetscCall(SetColumn(t, "a2_%d", k, -1, st.a2[k]));
    PetscCall(SetColumn(t, "a2_%d_err", k, -1, st.a2_err[k]));
    PetscCall(SetColumn(t, "a2_%d_theory", k, -1, h.a2[k]));
  }
  if (dense) {
    PetscReal pth;
    PetscCall(ImmixMixturePressure(&real, h.T, &pth, NULL));
    PetscCall(ImmixTableSetReal(t, "phi", real.phi));
    PetscCall(ImmixTableSetReal(t, "pressure", 1 + st.pc));
    PetscCall(ImmixTableSetReal(t, "pressure_err", st.pc_err));
    PetscCall(ImmixTableSetReal(t, "pressure_theory", pth));
    PetscCall(ImmixMixturePressure(&real, st.T, &pth, NULL));
    PetscCall(ImmixTableSetReal(t, "pressure_at_T", pth));
  }
  PetscCall(ImmixTableSetReal(t, "collisions_per_second", st.collisions_per_second));
  PetscCall(ImmixTableEndRow(t));
  PetscFunctionReturn(0);
}

/* immix dsmc -species s (s != 2): the s-species DSMC (src/dsmc/multi.c) against the exact
   HCS at the realised fractions, per species with error bars from independent replicas */
PetscErrorCode ImmixCommandDSMCSpecies(ImmixCollision coll)
{
  ImmixMixture         base;
  ImmixSweep           sweep;
  ImmixTable           t;
  ImmixDSMCMultiParams par;
  char                 out[PETSC_MAX_PATH_LEN], comment[512];
  PetscInt             n;
  PetscBool            dense = PETSC_FALSE;

  PetscFunctionBegin;
  if (coll) PetscCall(ImmixCollisionHasDenseForm(coll, &dense)); /* phi and the virial pressure columns */
  PetscCall(DSMCSpeciesSetFromOptions(coll, &base, &sweep, &par, comment, sizeof(comment)));
  PetscCall(BeginTable("dsmc", &base, &sweep, coll, comment, out, sizeof(out), &t));
  if (!t) PetscFunctionReturn(0);
  PetscCall(DSMCSpeciesColumns(t, base.s, dense));
  PetscCall(ImmixSweepGetSize(&sweep, &n));
  for (PetscInt p = 0; p < n; p++) {
    ImmixMixture mix;
    PetscCall(ImmixSweepGetPoint(&sweep, &base, p, &mix));
    PetscCall(DSMCSpeciesRow(t, coll, &mix, &par, dense));
  }
  PetscCall(EndTable(&t, out));
  PetscFunctionReturn(0);
}
