/*
   The table's number formatter (src/app/numfmt.c) against the C library's printf, byte for
   byte: "%.12g" (the tables' format) and every other precision 1..17, on
   - random bit patterns (every exponent, subnormals included),
   - log-uniform magnitudes 1e-30..1e30 of both signs,
   - random integers up to 2^53 and exact ties (13-digit integers ending in 5, k + 1/2),
   - the neighbours of powers of ten and of the rounding boundaries 9.99..95 10^k,
   - decimals with 12 and 13 significant digits read back by strtod.
   Fixed seed (xorshift64*), about 2e6 values.
*/
#include "app/numfmt.c"
#include "check.h"
#include <stdlib.h>

static unsigned long long state = 20261215ULL;
static unsigned long long Next(void)
{
  state ^= state >> 12;
  state ^= state << 25;
  state ^= state >> 27;
  return state * 2685821657736338717ULL;
}
static double Rand01(void) { return (double)(Next() >> 11) * (1.0 / 9007199254740992.0); }

typedef struct {
  long n, bad;
  char first[160];
} Count;

static void One(Count *c, double v, int P)
{
  char a[IMMIX_NUMFMT_LEN], b[64];
  int  la = ImmixFormatG(v, P, a), lb = snprintf(b, sizeof(b), "%.*g", P, v);
  c->n++;
  if (la != lb || strcmp(a, b)) {
    if (!c->bad) snprintf(c->first, sizeof(c->first), "first difference: %a P = %d: '%s' vs printf '%s'", v, P, a, b);
    c->bad++;
  }
}

static void Report(const char *name, const Count *c)
{
  char msg[400];
  snprintf(msg, sizeof(msg), "%s: %ld values, %ld differ from printf%s%s", name, c->n, c->bad, c->bad ? "; " : "", c->bad ? c->first : "");
  CheckTrue(msg, c->bad == 0 && c->n > 0);
}

int main(void)
{
  Count c;

  memset(&c, 0, sizeof(c));
  for (int k = 0; k < 500000; k++) {
    unsigned long long bits = Next();
    double             v;
    memcpy(&v, &bits, sizeof(v));
    if (isfinite(v)) One(&c, v, 12);
  }
  Report("%.12g, random bit patterns", &c);

  memset(&c, 0, sizeof(c));
  for (int k = 0; k < 500000; k++) {
    double v = pow(10.0, -30 + 60 * Rand01());
    One(&c, (k & 1) ? -v : v, 12);
  }
  Report("%.12g, log-uniform 1e-30..1e30, both signs", &c);

  memset(&c, 0, sizeof(c));
  for (int k = 0; k < 200000; k++) {
    double i = (double)(Next() >> 11);                            /* integer < 2^53 */
    double t = (double)((Next() % 900000000000ULL + 100000000000ULL) * 10ULL + 5ULL); /* 13 digits ending in 5: exact tie */
    One(&c, i, 12);
    One(&c, t, 12);
    One(&c, floor(1e6 * Rand01()) + 0.5, 1 + (int)(Next() % 7)); /* k + 1/2 at few digits: ties */
  }
  Report("%.12g integers < 2^53, exact ties (13-digit integers ending in 5, k + 1/2 at P = 1..7)", &c);

  memset(&c, 0, sizeof(c));
  for (int e = -40; e <= 40; e++) {
    double p = pow(10.0, e), b = 9.999999999995 * pow(10.0, e), v;
    v = p;
    for (int s = 0; s < 50; s++) v = nextafter(v, 0);
    for (int s = 0; s < 100; s++, v = nextafter(v, INFINITY)) One(&c, v, 12);
    v = b;
    for (int s = 0; s < 50; s++) v = nextafter(v, 0);
    for (int s = 0; s < 100; s++, v = nextafter(v, INFINITY)) One(&c, v, 12);
    One(&c, 1e-5 * p, 12);
    One(&c, 0.0001 * p, 12);
  }
  One(&c, 0.0, 12);
  One(&c, -0.0, 12);
  One(&c, 5e-324, 12);
  One(&c, 1.7976931348623157e308, 12);
  Report("%.12g, neighbours of 10^k and of 9.999999999995 10^k, k = -40..40; 0, -0, extremes", &c);

  memset(&c, 0, sizeof(c));
  for (int k = 0; k < 200000; k++) {
    char   s[64];
    double v = pow(10.0, -8 + 16 * Rand01());
    snprintf(s, sizeof(s), "%.*e", 11 + (int)(k % 2), v); /* 12 and 13 significant digits */
    One(&c, strtod(s, NULL), 12);
  }
  Report("%.12g, decimals of 12 and 13 digits read back", &c);

  memset(&c, 0, sizeof(c));
  for (int k = 0; k < 400000; k++) {
    double v = pow(10.0, -25 + 50 * Rand01());
    One(&c, v, 1 + (int)(k % 17));
  }
  Report("%.Pg, P = 1..17, log-uniform 1e-25..1e25", &c);
  return CheckSummary("test_numfmt");
}
