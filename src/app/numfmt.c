/* "%.<P>g" without printf (numfmt.h): exact integer scaling, one rounding, %g layout. */
#include "numfmt.h"
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

typedef unsigned __int128 u128;

static const uint64_t pow10u[18] = {1ULL, 10ULL, 100ULL, 1000ULL, 10000ULL, 100000ULL, 1000000ULL, 10000000ULL, 100000000ULL, 1000000000ULL, 10000000000ULL, 100000000000ULL, 1000000000000ULL, 10000000000000ULL, 100000000000000ULL, 1000000000000000ULL, 10000000000000000ULL, 100000000000000000ULL};

static const char digits2[201] = "00010203040506070809101112131415161718192021222324252627282930313233343536373839404142434445464748495051525354555657585960616263646566676869707172737475767778798081828384858687888990919293949596979899";

#define POW5_MAX 27 /* 5^27 < 2^63 */

static const uint64_t pow5u[POW5_MAX + 1] = {1ULL, 5ULL, 25ULL, 125ULL, 625ULL, 3125ULL, 15625ULL, 78125ULL, 390625ULL, 1953125ULL, 9765625ULL, 48828125ULL, 244140625ULL, 1220703125ULL, 6103515625ULL, 30517578125ULL, 152587890625ULL, 762939453125ULL, 3814697265625ULL, 19073486328125ULL, 95367431640625ULL, 476837158203125ULL, 2384185791015625ULL, 11920928955078125ULL, 59604644775390625ULL, 298023223876953125ULL, 1490116119384765625ULL, 7450580596923828125ULL};

static int BitLength(u128 x)
{
  uint64_t hi = (uint64_t)(x >> 64), lo = (uint64_t)x;
  if (hi) return 128 - __builtin_clzll(hi);
  return lo ? 64 - __builtin_clzll(lo) : 0;
}

/* *N = m 2^e 10^-q rounded to the nearest integer, ties to even (the C library's rounding
   of the exact binary value); 0 when the scaling does not fit in 128 bits or N >= 2^64 */
static int ScaledRound(uint64_t m, int e, int q, uint64_t *N)
{
  u128 n, rem, half;

  if (q <= 0) { /* m 5^k 2^(e+k), k = -q */
    int k = -q, shift;
    u128 num;
    if (k > POW5_MAX) return 0;
    num   = (u128)m * pow5u[k];
    shift = e + k;
    if (shift >= 0) {
      if (BitLength(num) + shift > 64) return 0;
      *N = (uint64_t)(num << shift);
      return 1;
    }
    if (-shift >= 128) return 0;
    n    = num >> -shift;
    rem  = num - (n << -shift);
    half = (u128)1 << (-shift - 1);
    if (rem > half || (rem == half && (n & 1))) n++;
  } else { /* m 2^(e-q) / 5^q */
    int  shift = e - q;
    u128 num, den;
    if (q > POW5_MAX) return 0;
    den = pow5u[q];
    if (shift >= 0) {
      if (53 + shift > 127) return 0;
      num = (u128)m << shift;
    } else {
      if (BitLength(den) - shift > 126) return 0;
      den <<= -shift;
      num = m;
    }
    n   = num / den;
    rem = num - n * den;
    if (2 * rem > den || (2 * rem == den && (n & 1))) n++;
  }
  if (n >> 64) return 0;
  *N = (uint64_t)n;
  return 1;
}

int ImmixFormatG(double v, int P, char buf[])
{
  char     dig[20], *o = buf;
  int      E, X, nd, iter;
  uint64_t m, N = 0;
  double   a = fabs(v);

  if (!isfinite(v) || P < 1 || P > 17) return snprintf(buf, IMMIX_NUMFMT_LEN, "%.*g", P, v);
  if (v == 0) return snprintf(buf, IMMIX_NUMFMT_LEN, "%s", signbit(v) ? "-0" : "0");
  { /* a = m 2^(E-53) exactly, from the IEEE fields */
    uint64_t bits;
    memcpy(&bits, &a, sizeof(bits));
    E = (int)(bits >> 52);
    m = bits & ((1ULL << 52) - 1);
    if (E) m |= 1ULL << 52;
    else E = 1; /* subnormal */
    E -= 1022;
  }
  X = (int)floor(log10(a));               /* the decimal exponent, up to one off */
  for (iter = 0; iter < 4; iter++) {
    if (!ScaledRound(m, E - 53, X - (P - 1), &N)) return snprintf(buf, IMMIX_NUMFMT_LEN, "%.*g", P, v);
    if (N >= pow10u[P]) X++;          /* rounded up to 10^P, or X was low */
    else if (N < pow10u[P - 1]) X--;  /* X was high */
    else break;
  }
  if (iter == 4) return snprintf(buf, IMMIX_NUMFMT_LEN, "%.*g", P, v);
  { /* P digits of N, two at a time */
    int k = P;
    for (; k >= 2; k -= 2) {
      uint64_t q = N / 100;
      unsigned r = (unsigned)(N - 100 * q);
      dig[k - 2] = digits2[2 * r];
      dig[k - 1] = digits2[2 * r + 1];
      N          = q;
    }
    if (k) dig[0] = (char)('0' + N);
  }
  nd = P; /* significant digits after removing trailing zeros */
  while (nd > 1 && dig[nd - 1] == '0') nd--;
  if (v < 0) *o++ = '-';
  if (X < -4 || X >= P) { /* exponent style: d.ddd e+XX */
    int ax = X < 0 ? -X : X;
    *o++   = dig[0];
    if (nd > 1) {
      *o++ = '.';
      memcpy(o, dig + 1, (size_t)(nd - 1));
      o += nd - 1;
    }
    *o++ = 'e';
    *o++ = X < 0 ? '-' : '+';
    if (ax >= 100) *o++ = (char)('0' + ax / 100);
    *o++ = (char)('0' + (ax / 10) % 10);
    *o++ = (char)('0' + ax % 10);
  } else if (X >= 0) { /* fixed, X + 1 integer digits */
    memcpy(o, dig, (size_t)(X + 1));
    o += X + 1;
    if (nd > X + 1) {
      *o++ = '.';
      memcpy(o, dig + X + 1, (size_t)(nd - X - 1));
      o += nd - X - 1;
    }
  } else { /* fixed, 0.000ddd */
    *o++ = '0';
    *o++ = '.';
    for (int k = 0; k < -X - 1; k++) *o++ = '0';
    memcpy(o, dig, (size_t)nd);
    o += nd;
  }
  *o = 0;
  return (int)(o - buf);
}
