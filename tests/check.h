#ifndef IMMIX_TESTS_CHECK_H
#define IMMIX_TESTS_CHECK_H
/*
   Minimal test harness.  Each check prints one line "PASS|FAIL name: detail"; the
   program ends with "<prog>: N passed, M failed" and exits nonzero on any failure.
   tests/run.sh adds the counts of all programs.
*/
#include <petscsys.h>
#include <math.h>

static int check_npass = 0, check_nfail = 0;

static inline int CheckRecord(int ok, const char *name, const char *fmt, double got, double want, double tol)
{
  if (ok) check_npass++;
  else check_nfail++;
  printf("%s %s: ", ok ? "PASS" : "FAIL", name);
  printf(fmt, got, want, tol);
  printf("\n");
  fflush(stdout);
  return ok;
}

/* |got - want| <= rtol |want| + atol */
static inline int CheckClose(const char *name, double got, double want, double rtol, double atol)
{
  double err = fabs(got - want);
  int    ok  = isfinite(got) && isfinite(want) && err <= rtol * fabs(want) + atol;
  return CheckRecord(ok, name, "got %.15g want %.15g (tol %.1e)", got, want, rtol * fabs(want) + atol);
}

static inline int CheckTrue(const char *name, int cond)
{
  if (cond) check_npass++; else check_nfail++;
  printf("%s %s\n", cond ? "PASS" : "FAIL", name);
  fflush(stdout);
  return cond;
}

static inline int CheckSummary(const char *prog)
{
  printf("%s: %d passed, %d failed\n", prog, check_npass, check_nfail);
  return check_nfail ? 1 : 0;
}

#endif
