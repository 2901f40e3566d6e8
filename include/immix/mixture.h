#ifndef IMMIX_MIXTURE_H
#define IMMIX_MIXTURE_H
/*
   Mixture of inelastic Maxwell particles (seed sect. 2), any number of species.

   Species index 0 is species 1 of the paper (impurity / tracer), index s-1 the last
   species (for s = 2 the gas, species 2).  Units: m_s = 1, n = 1, T = 1, nu = 1 (so p = 1);
   the collision rate of a particle of species i with particles of species j is
   omega_ij = x_j nu (eq. 2.21).
*/
#include <petscsys.h>
#include <immix/context.h>
#include <math.h>

/* IEEE infinity: marks a quantity that diverges (PETSC_INFINITY is only a large finite number) */
#define IMMIX_INF ((PetscReal)INFINITY)

#define IMMIX_MAXD 8  /* largest dimension the moment engine handles */
#define IMMIX_MAXS 16 /* largest number of species (MFIX-type polydisperse mixtures carry up to 15) */

/*
   A mixture of s >= 1 species.  Parameters: dimension d, masses m_i, mole fractions x_i
   (sum 1), the symmetric matrix of restitution coefficients alpha_ij in [0, 1].
   Mass unit: the last species, m_s = 1 (ImmixMixtureSetUp rescales the masses given), so
   the binary mixture of the seed keeps m2 = 1.  Units of every output: n = T = m_s = nu = 1.

   Binary parameters: for s = 2 the seed's (mu = m1/m2, x1) are the parameters and
   m = (mu, 1), x = (x1, 1 - x1) follow from them; for s != 2, m[] and x[] are the
   parameters and mu = m_1/m_s, x1 = x_1 are only reported.
*/
typedef struct {
  /* parameters */
  PetscInt  d;           /* spatial dimension, d >= 1                                  */
  PetscInt  s;           /* number of species, 1 <= s <= IMMIX_MAXS                     */
  PetscReal mu;          /* s = 2: mass ratio m1/m2 > 0 (parameter); else m_1/m_s       */
  PetscReal x1;          /* s = 2: mole fraction of species 1 (parameter); else x_1     */
  PetscReal m[IMMIX_MAXS];                /* masses (s != 2: parameters; rescaled to m_s = 1) */
  PetscReal x[IMMIX_MAXS];                /* mole fractions (s != 2: parameters)        */
  PetscReal alpha[IMMIX_MAXS][IMMIX_MAXS];/* restitution coefficients, symmetric        */
  PetscReal sigma[IMMIX_MAXS];            /* diameters (hard spheres, improved Maxwell model; the plain
                                             IMM ignores them), any positive unit: rescaled to sigma_s = 1 */
  PetscBool tracer;      /* use the x1 -> 0 closed forms where a module offers them    */
  ImmixContext ctx;      /* caches (borrowed, may be NULL): ImmixMixtureSetContext      */
  char      prefix[64];  /* options prefix of ImmixMixtureSetFromOptions ("" = none)    */
  /* derived by ImmixMixtureSetUp() */
  PetscReal mred[IMMIX_MAXS][IMMIX_MAXS]; /* mu_ij = m_i/(m_i+m_j)                      */
  PetscReal beta[IMMIX_MAXS][IMMIX_MAXS]; /* beta_ij = 2 mu_ji (1 + alpha_ij) - 1 (eq. 2.20) */
  PetscReal sigmaij[IMMIX_MAXS][IMMIX_MAXS]; /* sigma_ij = (sigma_i + sigma_j)/2 (unit sigma_s = 1)  */
  PetscReal phi;         /* total packing fraction (Enskog; option -packing_fraction, default 0 = dilute) */
  char      rdf[32];     /* pair correlation at contact type (option -rdf; "" = the default of d)   */
  PetscReal chi[IMMIX_MAXS][IMMIX_MAXS]; /* pair correlation at contact chi_ij (1 at phi = 0)        */
  PetscReal nsd;         /* n sigma_s^d = phi/(v_d sum_i x_i sigma_i^d), v_d the unit-diameter d-ball volume */
  PetscReal mbar;        /* velocity unit mass: m_1 m_s/(m_1 + m_s) (the binary reduced mass; m/2 for s = 1) */
  PetscReal rho;         /* mass density sum_i x_i m_i (n = 1)                          */
} ImmixMixture;

PetscErrorCode ImmixMixtureSetDefaults(ImmixMixture *);
PetscErrorCode ImmixMixtureSetFromOptions(ImmixMixture *);
/* options prefix for ImmixMixtureSetFromOptions (-gas_mu, -gas_x ...), so that two mixtures
   of one program read their own options; ImmixMixtureSetDefaults clears it */
PetscErrorCode ImmixMixtureSetOptionsPrefix(ImmixMixture *, const char prefix[]);
PetscErrorCode ImmixMixtureSetUp(ImmixMixture *);
/* the context whose caches the computations on this mixture use (not owned) */
PetscErrorCode ImmixMixtureSetContext(ImmixMixture *, ImmixContext);
/* defaults, then the given parameters (alpha12 = alpha21), then ImmixMixtureSetUp() */
PetscErrorCode ImmixMixtureSetValues(ImmixMixture *, PetscInt d, PetscReal mu, PetscReal x1, PetscReal alpha11, PetscReal alpha22, PetscReal alpha12);
/* momentum-transfer factor a = mu_ji (1 + alpha_ij) of the collision rule (eq. 2.4): the
   engine's parameter for collisions of species i with j (mu_ii = 1/2) */
PetscReal      ImmixMomentumFactor(const ImmixMixture *, PetscInt i, PetscInt j);
/* any s: masses (any positive unit; rescaled to m_s = 1), fractions (sum 1), the
   upper triangle of alpha row by row (a11, a12, ..., a1s, a22, ..., ass) */
PetscErrorCode ImmixMixtureSetSpecies(ImmixMixture *, PetscInt d, PetscInt s, const PetscReal m[], const PetscReal x[], const PetscReal alpha_upper[]);
/* diameters sigma_1..sigma_s (any positive unit; rescaled to sigma_s = 1), then ImmixMixtureSetUp() */
PetscErrorCode ImmixMixtureSetDiameters(ImmixMixture *, const PetscReal sigma[]);
/* error (one line, naming the module) unless the mixture has exactly two species */
PetscErrorCode ImmixMixtureCheckBinary(const ImmixMixture *, const char module[]);
PetscErrorCode ImmixMixtureSwapSpecies(const ImmixMixture *, ImmixMixture *);
PetscErrorCode ImmixMixtureSetParameter(ImmixMixture *, const char name[], PetscReal value);
PetscErrorCode ImmixMixtureGetParameter(const ImmixMixture *, const char name[], PetscReal *value);
/* ASCII: species, masses, fractions, restitution, diameters (NULL: PETSC_VIEWER_STDOUT_WORLD) */
PetscErrorCode ImmixMixtureView(const ImmixMixture *, PetscViewer);

#endif
