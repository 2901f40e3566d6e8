/* Mixture parameters, their validation and derived quantities (seed sect. 2). */
#include <immix/mixture.h>
#include <immix/options.h>
#include <immix/rdf.h>
#include "rdfimpl.h"
#include <errno.h>
#include <float.h>
#include <stdlib.h>
#include <string.h>


PetscErrorCode ImmixMixtureSetDefaults(ImmixMixture *mix)
{
  PetscFunctionBegin;
  PetscCall(PetscMemzero(mix, sizeof(*mix))); /* no context: ImmixMixtureSetContext afterwards */
  mix->d  = 3;
  mix->s  = 2;
  mix->mu = 1.0;
  mix->x1 = 0.5;
  for (int i = 0; i < IMMIX_MAXS; i++)
    for (int j = 0; j < IMMIX_MAXS; j++) mix->alpha[i][j] = 0.9;
  for (int i = 0; i < IMMIX_MAXS; i++) mix->sigma[i] = 1.0;
  mix->tracer = PETSC_FALSE;
  PetscCall(ImmixMixtureSetUp(mix));
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixMixtureSetValues(ImmixMixture *mix, PetscInt d, PetscReal mu, PetscReal x1, PetscReal alpha11, PetscReal alpha22, PetscReal alpha12)
{
  PetscFunctionBegin;
  PetscCall(ImmixMixtureSetDefaults(mix));
  mix->d           = d;
  mix->mu          = mu;
  mix->x1          = x1;
  mix->alpha[0][0] = alpha11;
  mix->alpha[1][1] = alpha22;
  mix->alpha[0][1] = mix->alpha[1][0] = alpha12;
  PetscCall(ImmixMixtureSetUp(mix));
  PetscFunctionReturn(0);
}

/* the s (s+1)/2 entries a11, a12, ..., a1s, a22, ..., ass into the symmetric matrix */
static void SetRestitutionUpper(ImmixMixture *mix, const PetscReal a[])
{
  PetscInt k = 0;
  for (PetscInt i = 0; i < mix->s; i++)
    for (PetscInt j = i; j < mix->s; j++, k++) mix->alpha[i][j] = mix->alpha[j][i] = a[k];
}

PetscErrorCode ImmixMixtureSetSpecies(ImmixMixture *mix, PetscInt d, PetscInt s, const PetscReal m[], const PetscReal x[], const PetscReal alpha_upper[])
{
  PetscFunctionBegin;
  PetscCall(ImmixMixtureSetDefaults(mix));
  PetscCheck(s >= 1 && s <= IMMIX_MAXS, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "number of species s = %" PetscInt_FMT " must be in [1, %d]", s, IMMIX_MAXS);
  mix->d = d;
  mix->s = s;
  for (PetscInt i = 0; i < s; i++) {
    mix->m[i] = m[i];
    mix->x[i] = x[i];
  }
  SetRestitutionUpper(mix, alpha_upper);
  if (s == 2) { /* the binary parameters are (mu, x1): derive them from the masses given */
    PetscCheck(m[0] > 0 && m[1] > 0 && PetscIsNormalReal(m[0] / m[1]), PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "masses must be positive numbers, got m_1 = %g, m_2 = %g", (double)m[0], (double)m[1]);
    PetscCheck(PetscAbsReal(x[0] + x[1] - 1) <= 1e-12, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "mole fractions must sum to 1, got %.15g", (double)(x[0] + x[1]));
    mix->mu = m[0] / m[1];
    mix->x1 = x[0];
  }
  PetscCall(ImmixMixtureSetUp(mix));
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixMixtureSetDiameters(ImmixMixture *mix, const PetscReal sigma[])
{
  PetscFunctionBegin;
  for (PetscInt i = 0; i < mix->s; i++) mix->sigma[i] = sigma[i];
  PetscCall(ImmixMixtureSetUp(mix));
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixMixtureSetContext(ImmixMixture *mix, ImmixContext ctx)
{
  PetscFunctionBegin;
  mix->ctx = ctx;
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixMixtureCheckBinary(const ImmixMixture *mix, const char module[])
{
  PetscFunctionBegin;
  PetscCheck(mix->s == 2, PETSC_COMM_SELF, PETSC_ERR_SUP, "%s supports binary mixtures only (this mixture has s = %" PetscInt_FMT " species)", module, mix->s);
  PetscFunctionReturn(0);
}

/* a comma-separated list of exactly n reals, each in [lo, hi] (lo exclusive if lo_open);
   parsed here for one-line errors, then registered with PETSc so that -help lists it */
static PetscErrorCode OptionsRealList(PetscOptionItems *PetscOptionsObject, const char name[], const char text[], PetscInt n, PetscReal lo, PetscBool lo_open, PetscReal hi, PetscReal v[], PetscBool *set)
{
  char      raw[4096], *p, *end;
  PetscInt  got = 0, nmax = IMMIX_MAXS * (IMMIX_MAXS + 1) / 2;
  PetscReal buf[IMMIX_MAXS * (IMMIX_MAXS + 1) / 2];

  PetscFunctionBegin;
  PetscCall(PetscOptionsGetString(NULL, PetscOptionsObject->prefix, name, raw, sizeof(raw), set));
  if (*set) {
    for (p = raw; *p && got < nmax; got++) {
      errno     = 0;
      buf[got]  = strtod(p, &end);
      PetscCheck(!(end != p && (*end == ',' || *end == 0) && errno == ERANGE && PetscAbsReal(buf[got]) < DBL_MIN), PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "option %s: value %" PetscInt_FMT " = %.*s is below the smallest normal double (%g): give 0 or a value of at least %g", name, got + 1, (int)(end - p), p, DBL_MIN, DBL_MIN);
      PetscCheck(!(end != p && (*end == ',' || *end == 0) && errno == ERANGE), PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "option %s: value %" PetscInt_FMT " = %.*s is beyond the largest double (%g)", name, got + 1, (int)(end - p), p, DBL_MAX);
      PetscCheck(end != p && (*end == ',' || *end == 0) && errno == 0 && isfinite(buf[got]), PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "option %s: '%s' is not a comma-separated list of numbers", name, raw);
      PetscCheck((lo_open ? buf[got] > lo : buf[got] >= lo) && buf[got] <= hi, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "option %s: value %" PetscInt_FMT " = %g is outside the allowed range %s%g, %s]", name, got + 1, (double)buf[got], lo_open ? "(" : "[", (double)lo, hi >= PETSC_MAX_REAL ? "inf" : (hi == 1.0 ? "1" : "hi"));
      p = *end ? end + 1 : end;
    }
    PetscCheck(got == n, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "option %s: %" PetscInt_FMT " values given, a mixture of %" PetscInt_FMT " species needs %" PetscInt_FMT, name, got, v == NULL ? 0 : n, n);
    for (PetscInt k = 0; k < n; k++) v[k] = buf[k];
  }
  got = nmax;
  PetscCall(PetscOptionsRealArray(name, text, NULL, buf, &got, NULL));
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixMixtureSetOptionsPrefix(ImmixMixture *mix, const char prefix[])
{
  size_t len;

  PetscFunctionBegin;
  PetscCall(PetscStrlen(prefix, &len));
  PetscCheck(len < sizeof(mix->prefix), PETSC_COMM_SELF, PETSC_ERR_ARG_SIZ, "options prefix '%s' is longer than %zu characters", prefix, sizeof(mix->prefix) - 1);
  PetscCheck(!len || prefix[0] != '-', PETSC_COMM_SELF, PETSC_ERR_ARG_WRONG, "options prefix '%s' must not begin with a hyphen", prefix);
  PetscCall(PetscStrncpy(mix->prefix, prefix ? prefix : "", sizeof(mix->prefix)));
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixMixtureSetFromOptions(ImmixMixture *mix)
{
  PetscReal a = mix->alpha[0][1];
  PetscBool set, setm, setx, seta;
  PetscInt  s = mix->s;

  PetscFunctionBegin;
  PetscOptionsBegin(PETSC_COMM_WORLD, mix->prefix[0] ? mix->prefix : NULL, "Mixture of inelastic Maxwell particles (species 1 = impurity, s = last species = gas, m_s = 1)", NULL);
  PetscCall(ImmixOptionsIntMacro("-d", "Spatial dimension", 1, IMMIX_MAXD, &mix->d, NULL));
  PetscCall(ImmixOptionsIntMacro("-species", "Number of species s (binary options -mu -x1 -alpha11 -alpha22 -alpha12 need s = 2)", 1, IMMIX_MAXS, &s, NULL));
  PetscCall(ImmixOptionsRealMacro("-alpha", "Common restitution coefficient (sets every alpha_ij)", 0.0, PETSC_FALSE, 1.0, &a, &set));
  if (set)
    for (int i = 0; i < IMMIX_MAXS; i++)
      for (int j = 0; j < IMMIX_MAXS; j++) mix->alpha[i][j] = a;
  if (s != mix->s) { /* a new number of species: equal masses and fractions unless given */
    mix->s = s;
    for (PetscInt i = 0; i < s; i++) {
      mix->m[i] = 1.0;
      mix->x[i] = 1.0 / s;
      mix->sigma[i] = 1.0;
    }
    if (s == 2) { mix->mu = 1.0; mix->x1 = 0.5; }
  }
  {
    PetscReal m[IMMIX_MAXS], x[IMMIX_MAXS], sg[IMMIX_MAXS], al[IMMIX_MAXS * (IMMIX_MAXS + 1) / 2];
    PetscBool setsg;
    PetscCall(OptionsRealList(PetscOptionsObject, "-masses", "Masses m_1,...,m_s (any unit; rescaled to m_s = 1)", s, 0.0, PETSC_TRUE, PETSC_MAX_REAL, m, &setm));
    PetscCall(OptionsRealList(PetscOptionsObject, "-x", "Mole fractions x_1,...,x_s (sum 1)", s, 0.0, PETSC_FALSE, 1.0, x, &setx));
    PetscCall(OptionsRealList(PetscOptionsObject, "-restitution", "Restitution coefficients a11,a12,...,a1s,a22,...,ass in [0, 1]", s * (s + 1) / 2, 0.0, PETSC_FALSE, 1.0, al, &seta));
    if (setm) {
      for (PetscInt i = 0; i < s; i++) mix->m[i] = m[i];
      if (s == 2) mix->mu = m[0] / m[1];
    }
    if (setx) {
      PetscReal sum = 0;
      for (PetscInt i = 0; i < s; i++) sum += x[i];
      PetscCheck(PetscAbsReal(sum - 1) <= 1e-12, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "option -x: mole fractions must sum to 1, got %.15g", (double)sum);
      for (PetscInt i = 0; i < s; i++) mix->x[i] = x[i];
      if (s == 2) mix->x1 = x[0];
    }
    PetscCall(OptionsRealList(PetscOptionsObject, "-diameters", "Diameters sigma_1,...,sigma_s (hard spheres, improved Maxwell model; any unit, rescaled to sigma_s = 1; default equal)", s, 0.0, PETSC_TRUE, PETSC_MAX_REAL, sg, &setsg));
    if (seta) SetRestitutionUpper(mix, al);
    if (setsg)
      for (PetscInt i = 0; i < s; i++) mix->sigma[i] = sg[i];
  }
  if (s == 2) {
    PetscCall(ImmixOptionsRealMacro("-mu", "Mass ratio m1/m2 (binary)", 0.0, PETSC_TRUE, PETSC_MAX_REAL, &mix->mu, NULL));
    PetscCall(ImmixOptionsRealMacro("-x1", "Mole fraction of species 1 (binary)", 0.0, PETSC_FALSE, 1.0, &mix->x1, NULL));
    PetscCall(ImmixOptionsRealMacro("-alpha11", "Restitution coefficient 1-1 (binary)", 0.0, PETSC_FALSE, 1.0, &mix->alpha[0][0], NULL));
    PetscCall(ImmixOptionsRealMacro("-alpha22", "Restitution coefficient 2-2 (binary)", 0.0, PETSC_FALSE, 1.0, &mix->alpha[1][1], NULL));
    PetscCall(ImmixOptionsRealMacro("-alpha12", "Restitution coefficient 1-2 (binary)", 0.0, PETSC_FALSE, 1.0, &mix->alpha[0][1], NULL));
    mix->alpha[1][0] = mix->alpha[0][1];
  }
  PetscCall(PetscOptionsBool("-tracer", "Use the tracer-limit (x1 -> 0) closed forms", NULL, mix->tracer, &mix->tracer, NULL));
  PetscCall(ImmixOptionsRealMacro("-packing_fraction", "Total solid packing fraction phi (Enskog theory, -collision hard_spheres; 0 = dilute; below the close-packing limit of -rdf; docs/enskog.md)", 0.0, PETSC_FALSE, 1.0, &mix->phi, NULL));
  PetscCall(PetscOptionsString("-rdf", "Pair correlation at contact chi_ij at phi > 0: bmcsl (d = 3), jenkins_mancini (d = 2); default: the one of the dimension (immix/rdf.h)", NULL, mix->rdf, mix->rdf, sizeof(mix->rdf), NULL));
  PetscOptionsEnd();
  PetscCall(ImmixMixtureSetUp(mix));
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixMixtureSetUp(ImmixMixture *mix)
{
  const PetscInt s = mix->s;
  PetscReal      sum = 0, mref;

  PetscFunctionBegin;
  PetscCheck(mix->d >= 1 && mix->d <= IMMIX_MAXD, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "dimension d = %" PetscInt_FMT " must be an integer in [1, %d]", mix->d, IMMIX_MAXD);
  PetscCheck(s >= 1 && s <= IMMIX_MAXS, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "number of species s = %" PetscInt_FMT " must be in [1, %d]", s, IMMIX_MAXS);
  if (s == 2) {
    PetscCheck(mix->mu > 0 && PetscIsNormalReal(mix->mu), PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "mass ratio mu = m1/m2 = %g must be a positive number", (double)mix->mu);
    PetscCheck(mix->x1 >= 0 && mix->x1 <= 1, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "mole fraction x1 = %g is outside [0, 1]", (double)mix->x1);
    mix->m[0] = mix->mu;
    mix->m[1] = 1.0;
    mix->x[0] = mix->x1;
    mix->x[1] = 1.0 - mix->x1;
  }
  for (PetscInt i = 0; i < s; i++) {
    PetscCheck(mix->m[i] > 0 && PetscIsNormalReal(mix->m[i]), PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "mass m_%" PetscInt_FMT " = %g must be a positive number", i + 1, (double)mix->m[i]);
    PetscCheck(mix->x[i] >= 0 && mix->x[i] <= 1, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "mole fraction x_%" PetscInt_FMT " = %g is outside [0, 1]", i + 1, (double)mix->x[i]);
    sum += mix->x[i];
  }
  PetscCheck(PetscAbsReal(sum - 1) <= 1e-12, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "mole fractions must sum to 1, got %.15g", (double)sum);
  for (PetscInt i = 0; i < s; i++)
    for (PetscInt j = 0; j < s; j++) {
      PetscCheck(mix->alpha[i][j] == mix->alpha[j][i], PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "restitution coefficients must be symmetric: alpha_%" PetscInt_FMT "%" PetscInt_FMT " = %g, alpha_%" PetscInt_FMT "%" PetscInt_FMT " = %g", i + 1, j + 1, (double)mix->alpha[i][j], j + 1, i + 1, (double)mix->alpha[j][i]);
      PetscCheck(mix->alpha[i][j] >= 0 && mix->alpha[i][j] <= 1, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "restitution coefficient alpha_%" PetscInt_FMT "%" PetscInt_FMT " = %g is outside [0, 1]", PetscMin(i, j) + 1, PetscMax(i, j) + 1, (double)mix->alpha[i][j]);
    }
  for (PetscInt i = 0; i < s; i++) PetscCheck(mix->sigma[i] > 0 && PetscIsNormalReal(mix->sigma[i]), PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "diameter sigma_%" PetscInt_FMT " = %g must be a positive number", i + 1, (double)mix->sigma[i]);
  mref = mix->sigma[s - 1]; /* length unit of the diameters: the last species */
  for (PetscInt i = 0; i < s; i++) mix->sigma[i] /= mref;
  for (PetscInt i = 0; i < s; i++)
    for (PetscInt j = 0; j < s; j++) mix->sigmaij[i][j] = 0.5 * (mix->sigma[i] + mix->sigma[j]);
  mref = mix->m[s - 1]; /* mass unit: the last species */
  for (PetscInt i = 0; i < s; i++) mix->m[i] /= mref;
  if (s != 2) {
    mix->mu = mix->m[0];
    mix->x1 = mix->x[0];
  }
  for (PetscInt i = 0; i < s; i++)
    for (PetscInt j = 0; j < s; j++) mix->mred[i][j] = mix->m[i] / (mix->m[i] + mix->m[j]);
  for (PetscInt i = 0; i < s; i++)
    for (PetscInt j = 0; j < s; j++) mix->beta[i][j] = 2.0 * mix->mred[j][i] * (1.0 + mix->alpha[i][j]) - 1.0; /* eq. 2.20 */
  mix->mbar = mix->m[0] * mix->m[s - 1] / (mix->m[0] + mix->m[s - 1]);
  mix->rho  = 0;
  for (PetscInt i = 0; i < s; i++) mix->rho += mix->x[i] * mix->m[i];
  PetscCall(ImmixMixtureSetUpDense(mix)); /* chi_ij, n sigma_s^d (src/core/rdf.c) */
  PetscFunctionReturn(0);
}

PetscReal ImmixMomentumFactor(const ImmixMixture *mix, PetscInt i, PetscInt j)
{
  return mix->mred[j][i] * (1.0 + mix->alpha[i][j]); /* a = mu_ji (1 + alpha_ij), eq. 2.4 */
}

/* Relabel species 1 <-> 2.  Masses stay in units of the (new) species 2, so the swapped
   mixture has mu' = 1/mu: every quantity of mass dimension must be rescaled by mu when it
   is compared with the original (see tests). */
PetscErrorCode ImmixMixtureSwapSpecies(const ImmixMixture *in, ImmixMixture *out)
{
  PetscFunctionBegin;
  PetscCall(ImmixMixtureCheckBinary(in, "swapping species 1 and 2"));
  *out             = *in;
  out->mu          = 1.0 / in->mu;
  out->x1          = 1.0 - in->x1;
  out->alpha[0][0] = in->alpha[1][1];
  out->alpha[1][1] = in->alpha[0][0];
  out->sigma[0]    = in->sigma[1];
  out->sigma[1]    = in->sigma[0];
  PetscCall(ImmixMixtureSetUp(out));
  PetscFunctionReturn(0);
}

/* "m_3" -> 2 (0-based) for prefix "m_" with one index in [1, s]; "alpha_13" -> (0, 2) for
   prefix "alpha_" with two one-digit indices (s <= 9) or two indices separated by ','
   ("alpha_3,12"); returns PETSC_FALSE when name does not have this form */
static PetscBool SpeciesIndices(const char name[], const char prefix[], PetscInt nidx, PetscInt s, PetscInt idx[2])
{
  size_t      lp = strlen(prefix);
  const char *p  = name + lp;
  char       *end;

  if (strncmp(name, prefix, lp) || !*p) return PETSC_FALSE;
  if (nidx == 1) {
    long i = strtol(p, &end, 10);
    if (*end || i < 1 || i > s) return PETSC_FALSE;
    idx[0] = (PetscInt)i - 1;
    return PETSC_TRUE;
  }
  if (strchr(p, ',')) {
    long i = strtol(p, &end, 10), j;
    if (*end != ',') return PETSC_FALSE;
    j = strtol(end + 1, &end, 10);
    if (*end || i < 1 || i > s || j < 1 || j > s) return PETSC_FALSE;
    idx[0] = (PetscInt)i - 1, idx[1] = (PetscInt)j - 1;
    return PETSC_TRUE;
  }
  if (strlen(p) != 2 || p[0] < '1' || p[0] > '9' || p[1] < '1' || p[1] > '9' || p[0] - '0' > s || p[1] - '0' > s) return PETSC_FALSE;
  idx[0] = p[0] - '1', idx[1] = p[1] - '1';
  return PETSC_TRUE;
}

/* the per-species parameters m_i, x_i, sigma_i (i < s: species s is the unit and takes the
   remaining fraction) and alpha_ij; PETSC_FALSE when name is none of them */
static PetscErrorCode SetSpeciesParameter(ImmixMixture *mix, const char name[], PetscReal v, PetscBool *done)
{
  const PetscInt s = mix->s;
  PetscInt       ij[2];

  PetscFunctionBegin;
  *done = PETSC_TRUE;
  if (SpeciesIndices(name, "alpha_", 2, s, ij)) {
    mix->alpha[ij[0]][ij[1]] = mix->alpha[ij[1]][ij[0]] = v;
    PetscFunctionReturn(0);
  }
  if (SpeciesIndices(name, "m_", 1, s, ij) || SpeciesIndices(name, "sigma_", 1, s, ij) || SpeciesIndices(name, "x_", 1, s, ij)) {
    PetscCheck(ij[0] < s - 1, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "option -sweep = %s: species %" PetscInt_FMT " (the last) is the unit of masses and diameters and takes the remaining mole fraction; vary species 1..%" PetscInt_FMT, name, s, s - 1);
    if (name[0] == 'm') mix->m[ij[0]] = v;
    else if (name[0] == 's') mix->sigma[ij[0]] = v;
    else {
      mix->x[s - 1] += mix->x[ij[0]] - v;
      mix->x[ij[0]] = v;
      PetscCheck(mix->x[s - 1] >= -1e-14, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "x_%" PetscInt_FMT " = %g leaves the last species a negative fraction %g", ij[0] + 1, (double)v, (double)mix->x[s - 1]);
      mix->x[s - 1] = PetscMax(mix->x[s - 1], 0);
    }
    if (s == 2) { /* the binary parameters follow */
      mix->mu = mix->m[0] / mix->m[1];
      mix->x1 = mix->x[0];
    }
    PetscFunctionReturn(0);
  }
  *done = PETSC_FALSE;
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixMixtureSetParameter(ImmixMixture *mix, const char name[], PetscReal v)
{
  PetscBool match;

  PetscFunctionBegin;
  PetscCall(SetSpeciesParameter(mix, name, v, &match));
  if (match) goto done;
  if (mix->s != 2) { /* s species: mu = m_1 (m_s = 1), x1 = x_1 (the last species takes the difference) */
    PetscCall(PetscStrcmp(name, "mu", &match));
    if (match) { mix->m[0] = v; goto done; }
    PetscCall(PetscStrcmp(name, "x1", &match));
    if (match) {
      PetscCheck(mix->s > 1, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "a single gas has no fraction x1 to vary");
      mix->x[mix->s - 1] += mix->x[0] - v;
      mix->x[0] = v;
      PetscCheck(mix->x[mix->s - 1] >= -1e-14, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "x_1 = %g leaves the last species a negative fraction %g", (double)v, (double)mix->x[mix->s - 1]);
      mix->x[mix->s - 1] = PetscMax(mix->x[mix->s - 1], 0);
      goto done;
    }
  }
  PetscCall(PetscStrcmp(name, "mu", &match));
  if (match) { mix->mu = v; goto done; }
  PetscCall(PetscStrcmp(name, "x1", &match));
  if (match) { mix->x1 = v; goto done; }
  PetscCall(PetscStrcmp(name, "alpha", &match));
  if (match) {
    for (PetscInt i = 0; i < IMMIX_MAXS; i++)
      for (PetscInt j = 0; j < IMMIX_MAXS; j++) mix->alpha[i][j] = v;
    goto done;
  }
  PetscCall(PetscStrcmp(name, "alpha11", &match));
  if (match) { mix->alpha[0][0] = v; goto done; }
  PetscCall(PetscStrcmp(name, "alpha22", &match));
  if (match) { mix->alpha[1][1] = v; goto done; }
  PetscCall(PetscStrcmp(name, "alpha12", &match));
  if (match) { mix->alpha[0][1] = mix->alpha[1][0] = v; goto done; }
  PetscCall(PetscStrcmp(name, "phi", &match));
  if (match) { mix->phi = v; goto done; }
  SETERRQ(PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "option -sweep = %s: allowed parameters are mu, x1, alpha, alpha11, alpha22, alpha12, phi (packing fraction) and, per species, m_i, x_i, sigma_i (i = 1..s-1) and alpha_ij (i, j = 1..s; alpha_i,j when s > 9)", name);
done:
  PetscCall(ImmixMixtureSetUp(mix));
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixMixtureGetParameter(const ImmixMixture *mix, const char name[], PetscReal *v)
{
  PetscBool match;

  PetscInt  ij[2];

  PetscFunctionBegin;
  *v = 0;
  if (SpeciesIndices(name, "alpha_", 2, mix->s, ij)) { *v = mix->alpha[ij[0]][ij[1]]; PetscFunctionReturn(0); }
  if (SpeciesIndices(name, "m_", 1, mix->s, ij)) { *v = mix->m[ij[0]]; PetscFunctionReturn(0); }
  if (SpeciesIndices(name, "x_", 1, mix->s, ij)) { *v = mix->x[ij[0]]; PetscFunctionReturn(0); }
  if (SpeciesIndices(name, "sigma_", 1, mix->s, ij)) { *v = mix->sigma[ij[0]]; PetscFunctionReturn(0); }
  PetscCall(PetscStrcmp(name, "mu", &match));
  if (match) { *v = mix->mu; PetscFunctionReturn(0); }
  PetscCall(PetscStrcmp(name, "x1", &match));
  if (match) { *v = mix->x1; PetscFunctionReturn(0); }
  PetscCall(PetscStrcmp(name, "alpha11", &match));
  if (match) { *v = mix->alpha[0][0]; PetscFunctionReturn(0); }
  PetscCall(PetscStrcmp(name, "alpha22", &match));
  if (match) { *v = mix->alpha[1][1]; PetscFunctionReturn(0); }
  PetscCall(PetscStrcmp(name, "phi", &match));
  if (match) { *v = mix->phi; PetscFunctionReturn(0); }
  *v = mix->alpha[0][1]; /* alpha, alpha12 */
  PetscFunctionReturn(0);
}

/* one line "name: v1, v2, ..." (the viewer's tab, then none inside the line) */
static PetscErrorCode ViewList(PetscViewer v, const char name[], PetscInt n, const PetscReal val[])
{
  PetscFunctionBegin;
  PetscCall(PetscViewerASCIIPrintf(v, "%s:", name));
  PetscCall(PetscViewerASCIIUseTabs(v, PETSC_FALSE));
  for (PetscInt k = 0; k < n; k++) PetscCall(PetscViewerASCIIPrintf(v, "%s %.15g", k ? "," : "", (double)val[k]));
  PetscCall(PetscViewerASCIIPrintf(v, "\n"));
  PetscCall(PetscViewerASCIIUseTabs(v, PETSC_TRUE));
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixMixtureView(const ImmixMixture *mix, PetscViewer v)
{
  PetscBool ascii;
  PetscReal upper[IMMIX_MAXS * (IMMIX_MAXS + 1) / 2];
  PetscInt  k = 0;

  PetscFunctionBegin;
  if (!v) v = PETSC_VIEWER_STDOUT_WORLD;
  PetscCall(PetscObjectTypeCompare((PetscObject)v, PETSCVIEWERASCII, &ascii));
  if (!ascii) PetscFunctionReturn(0);
  for (PetscInt i = 0; i < mix->s; i++)
    for (PetscInt j = i; j < mix->s; j++) upper[k++] = mix->alpha[i][j];
  PetscCall(PetscViewerASCIIPrintf(v, "ImmixMixture: %" PetscInt_FMT " species in d = %" PetscInt_FMT " (units n = T = m_s = 1; masses in units of m_s, diameters of sigma_s)%s\n", mix->s, mix->d, mix->tracer ? ", tracer limit (x1 -> 0)" : ""));
  PetscCall(PetscViewerASCIIPushTab(v));
  if (mix->s == 2) PetscCall(PetscViewerASCIIPrintf(v, "binary parameters: mu = m1/m2 = %.15g, x1 = %.15g\n", (double)mix->mu, (double)mix->x1));
  PetscCall(ViewList(v, "masses m_i/m_s", mix->s, mix->m));
  PetscCall(ViewList(v, "mole fractions x_i", mix->s, mix->x));
  PetscCall(ViewList(v, "restitution alpha_ij (a11, a12, ..., a1s, a22, ..., ass)", k, upper));
  PetscCall(ViewList(v, "diameters sigma_i/sigma_s (hard-sphere-based models)", mix->s, mix->sigma));
  if (mix->phi > 0 || mix->rdf[0]) {
    ImmixRDFType type = mix->rdf;
    PetscReal    chi[IMMIX_MAXS * (IMMIX_MAXS + 1) / 2];
    if (!type[0]) PetscCall(ImmixRDFGetDefault(mix->d, &type));
    PetscCall(PetscViewerASCIIPrintf(v, "packing fraction phi = %.15g, n sigma_s^d = %.15g, pair correlation at contact -rdf %s%s\n", (double)mix->phi, (double)mix->nsd, type ? type : "(none)", mix->rdf[0] ? "" : " (default of d)"));
    k = 0;
    for (PetscInt i = 0; i < mix->s; i++)
      for (PetscInt j = i; j < mix->s; j++) chi[k++] = mix->chi[i][j];
    PetscCall(ViewList(v, "chi_ij at contact (c11, c12, ..., c1s, c22, ..., css)", k, chi));
  }
  PetscCall(PetscViewerASCIIPopTab(v));
  PetscFunctionReturn(0);
}
