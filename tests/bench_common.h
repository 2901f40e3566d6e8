/* Shared by the benchmark programs: CPU clocks, one run of a SPARTA deck, one run of the MFIX timing driver. */
#ifndef IMMIX_BENCH_COMMON_H
#define IMMIX_BENCH_COMMON_H
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>
#include <sys/resource.h>

/* CPU seconds of this process (the machine may be shared: wall-clock rates are printed too) */
static inline double CPUNow(void)
{
  struct timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* CPU seconds (user + system) of the finished child processes */
static inline double ChildrenCPU(void)
{
  struct rusage u;
  getrusage(RUSAGE_CHILDREN, &u);
  return (double)u.ru_utime.tv_sec + 1e-6 * (double)u.ru_utime.tv_usec + (double)u.ru_stime.tv_sec + 1e-6 * (double)u.ru_stime.tv_usec;
}

/* runs SPARTA binary bin on tests/sparta/<deck> (with hs.species, hs.vss, mm.vss) in a temporary
   folder; gives "Collide occurs", "Loop time of" (0 if absent) and the child's CPU seconds
   (set-up included); 0 on success */
static inline int SpartaRun(const char *bin, const char *deck, double *occurs, double *loop, double *cpu)
{
  char   dir[] = "/tmp/immix-sparta-XXXXXX", cmd[4096], line[512];
  double c0 = ChildrenCPU();
  FILE  *p;
  *occurs = *loop = *cpu = 0;
  if (!mkdtemp(dir)) return 1;
  snprintf(cmd, sizeof(cmd), "cp tests/sparta/%s tests/sparta/hs.species tests/sparta/hs.vss tests/sparta/mm.vss %s/ && cd %s && '%s' -in %s -log none 2>&1", deck, dir, dir, bin, deck);
  p = popen(cmd, "r");
  if (!p) return 1;
  while (fgets(line, sizeof(line), p)) {
    if (!strncmp(line, "Loop time of ", 13)) *loop = atof(line + 13);
    if (!strncmp(line, "Collide occurs", 14)) *occurs = atof(strchr(line, '=') + 1);
  }
  pclose(p);
  *cpu = ChildrenCPU() - c0;
  snprintf(cmd, sizeof(cmd), "rm -rf %s", dir);
  return system(cmd) ? 1 : 0;
}

/* the load averages (1, 5, 15 min) of /proc/loadavg as text, "n/a" elsewhere */
static inline void LoadAverage(char *buf, size_t len)
{
  FILE  *f = fopen("/proc/loadavg", "r");
  double a = 0, b = 0, c = 0;
  if (f && fscanf(f, "%lf %lf %lf", &a, &b, &c) == 3) snprintf(buf, len, "%.2f %.2f %.2f", a, b, c);
  else snprintf(buf, len, "n/a");
  if (f) fclose(f);
}

/* a temporary folder dir (char[64]) for the cells file of the MFIX comparison; 0 on success */
static inline int MfixTempDir(char *dir)
{
  strcpy(dir, "/tmp/immix-mfix-XXXXXX");
  return mkdtemp(dir) ? 0 : 1;
}

/* runs the timing driver drv (docs/mfix/ghd_bench.f90 linked with MFIX's routines, built by the
   user outside this repository) as `drv mode cells idx...` on a cells file: MFIX's
   evaluations per CPU second and CPU seconds of its timed pass, the checksum (sum of eta), the
   outputs of the cells idx[0..ncheck-1] (0-based, ncheck <= 8; v[c*nv + q], nv = 6 + 2 s) and,
   mode same, the driver's check against GHD_MODEL itself (verify, -1 if absent); 0 on success */
static inline int MfixRun(const char *drv, const char *mode, const char *cells, int ncheck, const int *idx, int nv, double *rate, double *cpu, double *checksum, double *v, double *verify)
{
  char   cmd[4096], line[8192];
  FILE  *p;
  int    got = 0;
  size_t k;
  *rate = *cpu = *checksum = 0;
  *verify = -1;
  k = (size_t)snprintf(cmd, sizeof(cmd), "'%s' %s '%s'", drv, mode, cells);
  for (int c = 0; c < ncheck && k < sizeof(cmd); c++) k += (size_t)snprintf(cmd + k, sizeof(cmd) - k, " %d", idx[c]);
  if (k < sizeof(cmd)) k += (size_t)snprintf(cmd + k, sizeof(cmd) - k, " 2>&1");
  if (k >= sizeof(cmd)) return 1;
  p = popen(cmd, "r");
  if (!p) return 1;
  while (fgets(line, sizeof(line), p)) {
    if (!strncmp(line, "mfix ", 5)) {
      const char *c = strstr(line, " cpu "), *r = strstr(line, " rate "), *s = strstr(line, " checksum ");
      if (c && r && s) {
        *cpu = atof(c + 5);
        *rate = atof(r + 6);
        *checksum = atof(s + 10);
      }
    } else if (!strncmp(line, "cell ", 5)) {
      char *e, *q = line + 5;
      long  K = strtol(q, &e, 10);
      int   c = 0;
      while (c < ncheck && idx[c] != K) c++;
      if (c == ncheck) continue;
      q = e;
      for (int i = 0; i < nv; i++) {
        v[c * nv + i] = strtod(q, &e);
        if (e == q) break;
        q = e;
        if (i == nv - 1) got++;
      }
    } else if (!strncmp(line, "verify ", 7)) *verify = atof(line + 7);
    else fputs(line, stdout); /* anything else (an error of the driver) is shown */
  }
  if (pclose(p)) return 1;
  return (*rate > 0 && got == ncheck) ? 0 : 1;
}

/* removes the folder of MfixTempDir */
static inline void MfixClean(const char *dir)
{
  char cmd[256];
  snprintf(cmd, sizeof(cmd), "rm -rf %s", dir);
  if (system(cmd)) fprintf(stderr, "could not remove %s\n", dir);
}
#endif
