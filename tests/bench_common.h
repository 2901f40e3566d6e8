/* Shared by the benchmark programs: CPU clocks and one run of a SPARTA deck. */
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
#endif
