#ifndef IMMIX_DSMC_RNG_H
#define IMMIX_DSMC_RNG_H
/*
   Private: fast draws from a GSL generator for the DSMC hot loops.  The generator's get
   is called through GSL's public function pointer (cached once per loop) and its 32-bit
   words are converted here (docs/dsmc.md, "Random numbers"; the generator must return
   full 32-bit words, as gsl_rng_taus2 does).  The one home of these conversions: the
   binary DSMC (src/dsmc/dsmc.c) and the s-species DSMC (src/dsmc/multi.c) include it, and
   both collision loops draw their pairs and directions through DrawN below.
*/
#include <gsl/gsl_rng.h>
#include <gsl/gsl_randist.h>
#include <stdint.h>
#include <math.h>

#if defined(__GNUC__)
  #define DSMCRNG_INLINE   static inline __attribute__((always_inline))
  #define DSMCRNG_UNLIKELY(x) __builtin_expect(!!(x), 0)
  #define DSMCRNG_UNROLL _Pragma("GCC unroll 8")
#else
  #define DSMCRNG_UNROLL
  #define DSMCRNG_INLINE   static inline
  #define DSMCRNG_UNLIKELY(x) (x)
#endif

typedef unsigned long (*DSMCRngGet)(void *);

/* uniform integer in [0, n), n >= 1, without bias (Lemire's multiply-shift with rejection) */
DSMCRNG_INLINE uint32_t DSMCRandBelow(DSMCRngGet get, void *st, uint32_t n)
{
  uint64_t m = (uint64_t)(uint32_t)get(st) * n;
  uint32_t l = (uint32_t)m;
  if (DSMCRNG_UNLIKELY(l < n)) {
    uint32_t t = (uint32_t)(-n) % n;
    while (l < t) {
      m = (uint64_t)(uint32_t)get(st) * n;
      l = (uint32_t)m;
    }
  }
  return (uint32_t)(m >> 32);
}

/* uniform in (0, 1): (k + 1/2) 2^-32 */
DSMCRNG_INLINE double DSMCRandOpen(DSMCRngGet get, void *st)
{
  return ((double)(uint32_t)get(st) + 0.5) * 0x1p-32;
}

/* uniform in [-1, 1) on a lattice of spacing 2^-31 */
DSMCRNG_INLINE double DSMCRandSym(DSMCRngGet get, void *st)
{
  return (double)(int32_t)(uint32_t)get(st) * 0x1p-31;
}

/* uniform direction: d = 3 Marsaglia (1972), d = 2 von Neumann (what gsl_ran_dir_3d/2d do),
   other d gsl_ran_dir_nd */
DSMCRNG_INLINE void DSMCRandSphere(DSMCRngGet get, void *st, gsl_rng *rng, const int D, double s[])
{
  double x, y, q;
  if (D == 3) {
    do {
      x = DSMCRandSym(get, st);
      y = DSMCRandSym(get, st);
      q = x * x + y * y;
    } while (q >= 1.0);
    const double f = 2.0 * sqrt(1.0 - q);
    s[0]           = f * x;
    s[1]           = f * y;
    s[2]           = 1.0 - 2.0 * q;
  } else if (D == 2) {
    do {
      x = DSMCRandSym(get, st);
      y = DSMCRandSym(get, st);
      q = x * x + y * y;
    } while (q >= 1.0 || q == 0.0);
    const double iq = 1.0 / q;
    s[0]            = (x * x - y * y) * iq;
    s[1]            = 2.0 * x * y * iq;
  } else gsl_ran_dir_nd(rng, (size_t)D, s);
}

/* ---- the pipelined draws of the collision loops (docs/dsmc.md, Performance): pairs and
   directions of the next block of collisions are drawn while the current block collides and
   the velocities of the next are prefetched.  The draws do not depend on the velocities, so
   drawing ahead changes neither the random stream nor the arithmetic. ---- */
#ifndef DSMC_BLOCK
  #define DSMC_BLOCK 64 /* collisions per block (-DDSMC_BLOCK=1 for the benchmark comparison: one collision ahead) */
#endif
DSMCRNG_INLINE void Draw(DSMCRngGet get, void *st, gsl_rng *rng, uint32_t N, const int D, uint32_t *i, uint32_t *j, double sg[])
{
  *i = DSMCRandBelow(get, st, N);
  *j = DSMCRandBelow(get, st, N - 1);
  *j += (*j >= *i);
  DSMCRandSphere(get, st, rng, D, sg);
}

/* the next nb collisions: pairs and directions (sg: D numbers per collision) */
typedef struct {
  uint32_t i[DSMC_BLOCK], j[DSMC_BLOCK];
  double   sg[DSMC_BLOCK * 8];
} DrawBlock;

DSMCRNG_INLINE void DrawN(DSMCRngGet get, void *st, gsl_rng *rng, uint32_t N, const int D, unsigned nb, DrawBlock *b)
{
  for (unsigned c = 0; c < nb; c++) Draw(get, st, rng, N, D, &b->i[c], &b->j[c], b->sg + c * D);
}

DSMCRNG_INLINE void Prefetch(const double *u, const int ST, const DrawBlock *b, unsigned c)
{
  __builtin_prefetch(u + (size_t)b->i[c] * ST, 1);
  __builtin_prefetch(u + (size_t)b->j[c] * ST, 1);
}

#endif
