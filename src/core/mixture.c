/* Mixture parameters, their validation and derived quantities (seed sect. 2). */
#include <immix/mixture.h>
#include <immix/options.h>

PetscErrorCode ImmixMixtureSetDefaults(ImmixMixture *mix)
{
  PetscFunctionBegin;
  PetscCall(PetscMemzero(mix, sizeof(*mix)));
  mix->d  = 3;
  mix->mu = 1.0;
  mix->x1 = 0.5;
  for (int i = 0; i < 2; i++)
    for (int j = 0; j < 2; j++) mix->alpha[i][j] = 0.9;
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

PetscErrorCode ImmixMixtureSetFromOptions(ImmixMixture *mix)
{
  PetscReal a = mix->alpha[0][1];
  PetscBool set;

  PetscFunctionBegin;
  PetscOptionsBegin(PETSC_COMM_WORLD, NULL, "Binary inelastic Maxwell mixture (species 1 = impurity, 2 = gas)", NULL);
  PetscCall(ImmixOptionsIntMacro("-d", "Spatial dimension", 1, 16, &mix->d, NULL));
  PetscCall(ImmixOptionsRealMacro("-mu", "Mass ratio m1/m2", 0.0, PETSC_TRUE, PETSC_MAX_REAL, &mix->mu, NULL));
  PetscCall(ImmixOptionsRealMacro("-x1", "Mole fraction of species 1", 0.0, PETSC_FALSE, 1.0, &mix->x1, NULL));
  PetscCall(ImmixOptionsRealMacro("-alpha", "Common restitution coefficient (sets alpha11, alpha22, alpha12)", 0.0, PETSC_FALSE, 1.0, &a, &set));
  if (set) mix->alpha[0][0] = mix->alpha[1][1] = mix->alpha[0][1] = mix->alpha[1][0] = a;
  PetscCall(ImmixOptionsRealMacro("-alpha11", "Restitution coefficient 1-1", 0.0, PETSC_FALSE, 1.0, &mix->alpha[0][0], NULL));
  PetscCall(ImmixOptionsRealMacro("-alpha22", "Restitution coefficient 2-2", 0.0, PETSC_FALSE, 1.0, &mix->alpha[1][1], NULL));
  PetscCall(ImmixOptionsRealMacro("-alpha12", "Restitution coefficient 1-2", 0.0, PETSC_FALSE, 1.0, &mix->alpha[0][1], NULL));
  mix->alpha[1][0] = mix->alpha[0][1];
  PetscCall(PetscOptionsBool("-tracer", "Use the tracer-limit (x1 -> 0) closed forms", NULL, mix->tracer, &mix->tracer, NULL));
  PetscOptionsEnd();
  PetscCall(ImmixMixtureSetUp(mix));
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixMixtureSetUp(ImmixMixture *mix)
{
  PetscFunctionBegin;
  PetscCheck(mix->d >= 1, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "option -d = %" PetscInt_FMT " must be a positive integer", mix->d);
  PetscCheck(mix->mu > 0 && PetscIsNormalReal(mix->mu), PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "option -mu = %g must be a positive number", (double)mix->mu);
  PetscCheck(mix->x1 >= 0 && mix->x1 <= 1, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "option -x1 = %g is outside the allowed range [0, 1]", (double)mix->x1);
  for (int i = 0; i < 2; i++)
    for (int j = 0; j < 2; j++) PetscCheck(mix->alpha[i][j] >= 0 && mix->alpha[i][j] <= 1, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "option -alpha%d%d = %g is outside the allowed range [0, 1]", PetscMin(i, j) + 1, PetscMax(i, j) + 1, (double)mix->alpha[i][j]);
  mix->m[0] = mix->mu;
  mix->m[1] = 1.0;
  mix->x[0] = mix->x1;
  mix->x[1] = 1.0 - mix->x1;
  for (int i = 0; i < 2; i++)
    for (int j = 0; j < 2; j++) mix->mred[i][j] = mix->m[i] / (mix->m[i] + mix->m[j]);
  for (int i = 0; i < 2; i++)
    for (int j = 0; j < 2; j++) mix->beta[i][j] = 2.0 * mix->mred[j][i] * (1.0 + mix->alpha[i][j]) - 1.0; /* eq. 2.20 */
  mix->mbar = mix->m[0] * mix->m[1] / (mix->m[0] + mix->m[1]);
  mix->rho  = mix->x[0] * mix->m[0] + mix->x[1] * mix->m[1];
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
  *out             = *in;
  out->mu          = 1.0 / in->mu;
  out->x1          = 1.0 - in->x1;
  out->alpha[0][0] = in->alpha[1][1];
  out->alpha[1][1] = in->alpha[0][0];
  PetscCall(ImmixMixtureSetUp(out));
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixMixtureSetParameter(ImmixMixture *mix, const char name[], PetscReal v)
{
  PetscBool match;

  PetscFunctionBegin;
  PetscCall(PetscStrcmp(name, "mu", &match));
  if (match) { mix->mu = v; goto done; }
  PetscCall(PetscStrcmp(name, "x1", &match));
  if (match) { mix->x1 = v; goto done; }
  PetscCall(PetscStrcmp(name, "alpha", &match));
  if (match) { mix->alpha[0][0] = mix->alpha[1][1] = mix->alpha[0][1] = mix->alpha[1][0] = v; goto done; }
  PetscCall(PetscStrcmp(name, "alpha11", &match));
  if (match) { mix->alpha[0][0] = v; goto done; }
  PetscCall(PetscStrcmp(name, "alpha22", &match));
  if (match) { mix->alpha[1][1] = v; goto done; }
  PetscCall(PetscStrcmp(name, "alpha12", &match));
  if (match) { mix->alpha[0][1] = mix->alpha[1][0] = v; goto done; }
  SETERRQ(PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "option -sweep = %s: allowed parameters are mu, x1, alpha, alpha11, alpha22, alpha12", name);
done:
  PetscCall(ImmixMixtureSetUp(mix));
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixMixtureGetParameter(const ImmixMixture *mix, const char name[], PetscReal *v)
{
  PetscBool match;

  PetscFunctionBegin;
  *v = 0;
  PetscCall(PetscStrcmp(name, "mu", &match));
  if (match) { *v = mix->mu; PetscFunctionReturn(0); }
  PetscCall(PetscStrcmp(name, "x1", &match));
  if (match) { *v = mix->x1; PetscFunctionReturn(0); }
  PetscCall(PetscStrcmp(name, "alpha11", &match));
  if (match) { *v = mix->alpha[0][0]; PetscFunctionReturn(0); }
  PetscCall(PetscStrcmp(name, "alpha22", &match));
  if (match) { *v = mix->alpha[1][1]; PetscFunctionReturn(0); }
  *v = mix->alpha[0][1]; /* alpha, alpha12 */
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixMixtureView(const ImmixMixture *mix, FILE *fp, const char prefix[])
{
  PetscFunctionBegin;
  PetscCall(PetscFPrintf(PETSC_COMM_WORLD, fp, "%sd = %" PetscInt_FMT ", mu = m1/m2 = %.12g, x1 = %.12g, alpha11 = %.12g, alpha22 = %.12g, alpha12 = %.12g%s\n", prefix, mix->d, (double)mix->mu, (double)mix->x1, (double)mix->alpha[0][0], (double)mix->alpha[1][1], (double)mix->alpha[0][1], mix->tracer ? ", tracer limit (x1 -> 0)" : ""));
  PetscFunctionReturn(0);
}
