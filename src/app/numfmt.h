#ifndef IMMIX_APP_NUMFMT_H
#define IMMIX_APP_NUMFMT_H
/*
   Fast "%.<P>g" formatting of doubles for the output tables: the same characters as the C
   library's printf (correctly rounded, ties to even, the %g choice between fixed and
   exponent style, trailing zeros removed), without the printf machinery.  The exact
   value v = m 2^e (m < 2^53) is scaled by 10^-q in 128-bit integer arithmetic and rounded
   once; values whose scaling does not fit (decimal exponents beyond about +-25 at P = 12)
   and non-finite values are handed to snprintf.  tests/test_numfmt.c compares both on
   millions of values (random bit patterns, ties, powers of ten and their neighbours).
*/
#include <stddef.h>

#define IMMIX_NUMFMT_LEN 32 /* enough for any "%.17g" */

/* writes "%.<P>g" of v (1 <= P <= 17) into buf[IMMIX_NUMFMT_LEN]; returns the length */
int ImmixFormatG(double v, int P, char buf[]);

#endif
