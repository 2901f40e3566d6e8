#ifndef IMMIX_FLAT_H
#define IMMIX_FLAT_H
/*
   A flat C interface for other languages (python/immix calls it through ctypes): plain
   ints, doubles and arrays, one call per state point, errors as return codes with a
   one-line message.  C programs should use the object interface (immix.h) instead.

   Mixture of s species: masses m[s] (any unit; rescaled to m_s = 1), mole fractions x[s]
   (sum 1), restitution coefficients alpha_upper[s (s+1)/2] = a11, a12, ..., a1s, a22, ...
   Units of every output: n = T = m_s = nu = 1.
*/
#include <immix/context.h>

/* the layouts of the output arrays (index names for the bindings) */
enum {
  IMMIX_FLAT_HCS_LAMBDA = 0, /* T ∝ exp(lambda tau)                                   */
  IMMIX_FLAT_HCS_XI,         /* largest eigenvalue of the fourth-degree matrix         */
  IMMIX_FLAT_HCS_FOURTH,     /* 1: steady fourth moments exist, 0: they diverge        */
  IMMIX_FLAT_HCS_NSCALAR     /* then p_i* (s), T_i/T (s), Lambda4_i (s)                 */
};
/* transport output of s species, in this order (immix/multi.h, docs/multicomponent.md):
   D_ij (s x (s-1), row-major), Dp_i (s), DT_i (s), eta, eta_i (s), Dpp_j (s-1), L, kappa,
   kappa_i (s): ImmixFlatTransportSize(s) doubles */
int ImmixFlatTransportSize(int s);

/* initialise PETSc/SLEPc (no command line) and create a context; *ctx is an opaque handle */
int ImmixFlatInitialize(ImmixContext *ctx);
int ImmixFlatFinalize(ImmixContext *ctx);
/* the message of the last failed call on this context ("" if none) */
const char *ImmixFlatLastError(ImmixContext ctx);
/* HCS: out[IMMIX_FLAT_HCS_NSCALAR + 3 s] */
int ImmixFlatHCS(ImmixContext ctx, int d, int s, const double m[], const double x[], const double alpha_upper[], double out[]);
/* Navier-Stokes coefficients (inf where a coefficient diverges): out[ImmixFlatTransportSize(s)],
   status[3] = mass, viscosity, heat system (0 ok, 1 diverges, 2 does not exist) */
int ImmixFlatTransport(ImmixContext ctx, int d, int s, const double m[], const double x[], const double alpha_upper[], double out[], int status[]);
/* the same with a collision model by name ("maxwell", "maxwell_improved", ...; docs/collision_models.md)
   and diameters sigma[s] (NULL: equal); units of the hard-sphere-based models: time 1/nu_HS */
int ImmixFlatHCSModel(ImmixContext ctx, const char model[], int d, int s, const double m[], const double x[], const double alpha_upper[], const double sigma[], double out[]);
int ImmixFlatTransportModel(ImmixContext ctx, const char model[], int d, int s, const double m[], const double x[], const double alpha_upper[], const double sigma[], double out[], int status[]);

/* many state points in one call, one model object (model NULL: the plain IMM) for all: point i
   reads m + i s, x + i s, alpha_upper + i s(s+1)/2, sigma + i s (sigma NULL: equal diameters)
   and writes out + i (IMMIX_FLAT_HCS_NSCALAR + 3 s, resp. ImmixFlatTransportSize(s), doubles;
   status + 3 i); err[i] is the point's error code (0: ok; its outputs are then not defined).
   Returns the first failing point's code (0: every point ok); ImmixFlatLastError names that
   point ("point i: ...").  s and the model are common to all points. */
int ImmixFlatHCSMany(ImmixContext ctx, const char model[], int d, int s, int n, const double m[], const double x[], const double alpha_upper[], const double sigma[], double out[], int err[]);
int ImmixFlatTransportMany(ImmixContext ctx, const char model[], int d, int s, int n, const double m[], const double x[], const double alpha_upper[], const double sigma[], double out[], int status[], int err[]);

/* the homogeneous DSMC of s species (immix/dsmc_multi.h): model NULL or "maxwell" (the pair
   rate does not depend on velocities) or "hard_spheres" (diameters sigma, NULL: equal); N
   particles, replicas (>= 2) with seeds seed + r, tau_equil + tau_sample collisions per
   particle each.  out[IMMIX_FLAT_DSMC_NSCALAR + 7 s]: the scalars below, then per species k
   N_k, T_k/T, its error, Lambda4_k, its error, a2_k, its error (errors: over the replicas) */
enum {
  IMMIX_FLAT_DSMC_LAMBDA = 0, /* d ln T/d tau                          */
  IMMIX_FLAT_DSMC_LAMBDA_ERR,
  IMMIX_FLAT_DSMC_RATE,       /* collisions per particle per tau        */
  IMMIX_FLAT_DSMC_RATE_ERR,
  IMMIX_FLAT_DSMC_SPEED,      /* collisions per wall-clock second       */
  IMMIX_FLAT_DSMC_NSCALAR
};
/* the spectrum of the linearised homogeneous operator (immix/spectrum.h, block assembly in the
   Sonine basis) of the plain IMM, moments of degree <= degree: *nmodes eigenvalues re + i im
   (units nu) with info[4 r ..] = degree q, sector ell, hydrodynamic (1) or kinetic (0),
   multiplicity; maxmodes >= ImmixFlatSpectrumSize(s, degree) */
int ImmixFlatSpectrumSize(int s, int degree);
int ImmixFlatSpectrum(ImmixContext ctx, int d, int s, const double m[], const double x[], const double alpha_upper[], int degree, int maxmodes, int *nmodes, double re[], double im[], int info[]);
int ImmixFlatDSMC(ImmixContext ctx, const char model[], int d, int s, const double m[], const double x[], const double alpha_upper[], const double sigma[], int N, int replicas, double tau_equil, double tau_sample, unsigned long seed, double out[]);
/* the hydrodynamic modes of the linearised Boltzmann hierarchy of the plain IMM at nk
   increasing wave numbers k[] (units 1/l, as `immix spatial`), truncation degree, sector 0
   longitudinal / 1 transverse: nmodes[nk], code[nk MAXMODES] (0 diffusion, 1 density,
   2 momentum, 3 temperature, 4 shear), out[nk MAXMODES NVALUES] (units nu; NS_* NaN where the
   Navier-Stokes prediction is not available) */
#define IMMIX_FLAT_SPATIAL_MAXMODES (16 + 8 + 1)
enum {
  IMMIX_FLAT_SPATIAL_RE = 0, /* eigenvalue of the truncated hierarchy, real part      */
  IMMIX_FLAT_SPATIAL_IM,     /* imaginary part                                        */
  IMMIX_FLAT_SPATIAL_S0,     /* exact k = 0 value                                     */
  IMMIX_FLAT_SPATIAL_NS_RE,  /* Navier-Stokes eigenvalue (X.7), real part             */
  IMMIX_FLAT_SPATIAL_NS_IM,  /* imaginary part                                        */
  IMMIX_FLAT_SPATIAL_NVALUES
};
int ImmixFlatSpatialModes(ImmixContext ctx, int d, int s, const double m[], const double x[], const double alpha_upper[], int degree, int sector, int nk, const double k[], int nmodes[], int code[], double out[]);
/* The Enskog (GHD, first Sonine, d = 3) closure for CFD codes in SI units (immix/enskog.h,
   docs/enskog.md): s solid species of diameters sigma[s] [m], material densities rho_s[s]
   [kg/m^3], restitution alpha_upper; ncell cells of volume fractions phi[ncell s] (cell-major)
   and granular temperature T[ncell] [J]; out[ncell (IMMIX_FLAT_ENSKOG_NSCALAR + 2 s)]: per cell
   the scalars below, then D^T_i [m^2/s] (s) and T_i [J] (s) */
enum {
  IMMIX_FLAT_ENSKOG_P = 0, /* pressure [Pa]                     */
  IMMIX_FLAT_ENSKOG_ETA,   /* shear viscosity [Pa s]            */
  IMMIX_FLAT_ENSKOG_BULK,  /* bulk viscosity [Pa s]             */
  IMMIX_FLAT_ENSKOG_LAMBDA,/* conductivity [1/(m s)], q = -lambda grad T (T in J) */
  IMMIX_FLAT_ENSKOG_ZETA0, /* cooling rate [1/s]                */
  IMMIX_FLAT_ENSKOG_ZETAU, /* zeta = zeta0 + zeta_U div u [1]   */
  IMMIX_FLAT_ENSKOG_NSCALAR
};
int ImmixFlatEnskogClosure(ImmixContext ctx, int s, const double sigma[], const double rho_s[], const double alpha_upper[], int ncell, const double phi[], const double T[], double out[]);

#endif
