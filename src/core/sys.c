/* ImmixInitialize / ImmixFinalize (include/immix/sys.h). */
#include <immix.h>
#include <slepcsys.h>
#include <gsl/gsl_errno.h>
#include <errno.h>
#include <limits.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <sys/stat.h>
#ifndef NAME_MAX
  #define NAME_MAX 255
#endif

#define IMMIX_STR2(x) #x
#define IMMIX_STR(x)  IMMIX_STR2(x)

PetscErrorCode ImmixInitialize(int *argc, char ***argv, const char file[], const char help[])
{
  PetscBool slepc;

  PetscFunctionBegin;
  /* GSL: return error codes (every GSL call in immix checks its status) */
  gsl_set_error_handler_off();
  PetscCall(SlepcInitialized(&slepc));
  if (!slepc) PetscCall(SlepcInitialize(argc, argv, file, help));
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixFinalize(void)
{
  PetscFunctionBegin;
  PetscCall(SlepcFinalize());
  PetscFunctionReturn(0);
}

const char *ImmixVersion(void)
{
  return IMMIX_STR(IMMIX_VERSION_MAJOR) "." IMMIX_STR(IMMIX_VERSION_MINOR) "." IMMIX_STR(IMMIX_VERSION_PATCH);
}

/* ---------------------------------------------------------------- temporary files */
#define TEMP_SLOTS 8
static char                  temp_name[TEMP_SLOTS][PETSC_MAX_PATH_LEN + 32];
static volatile sig_atomic_t temp_used[TEMP_SLOTS];

int ImmixTempCreate(const char target[], char tmp[], size_t len)
{
  const char *slash = strrchr(target, '/'), *base = slash ? slash + 1 : target;
  size_t      dlen = slash ? (size_t)(slash - target) + 1 : 0, blen = strlen(base);
  int         fd, slot = -1, n;

  if (blen > NAME_MAX - 10) blen = NAME_MAX - 10; /* + ".tmpXXXXXX" */
  n = snprintf(tmp, len, "%.*s%.*s.tmpXXXXXX", (int)dlen, target, (int)blen, base);
  if (n < 0 || (size_t)n >= len || (size_t)n >= sizeof(temp_name[0])) {
    errno = ENAMETOOLONG;
    return -1;
  }
  for (int i = 0; i < TEMP_SLOTS; i++)
    if (!temp_used[i]) {
      slot = i;
      break;
    }
  fd = mkstemp(tmp);
  if (fd < 0) return -1;
  {
    mode_t mask = umask(0);
    umask(mask);
    (void)fchmod(fd, 0644 & ~mask); /* as open(..., 0644) would make it (mkstemp: 0600) */
  }
  if (slot >= 0) {
    memcpy(temp_name[slot], tmp, (size_t)n + 1);
    temp_used[slot] = 1;
  }
  return fd;
}

void ImmixTempRelease(const char tmp[])
{
  for (int i = 0; i < TEMP_SLOTS; i++)
    if (temp_used[i] && !strcmp(temp_name[i], tmp)) temp_used[i] = 0;
}

void ImmixTempRemoveAll(void)
{
  for (int i = 0; i < TEMP_SLOTS; i++)
    if (temp_used[i]) {
      unlink(temp_name[i]);
      temp_used[i] = 0;
    }
}

/* the write-then-rename of a side file, once for every checkpoint writer: a new temporary
   beside target (ImmixTempCreate), body(fp, tmp, ctx), fclose, rename over target; on any
   failure the temporary is removed and target (the last good file) stays */
PetscErrorCode ImmixTempWrite(const char target[], PetscErrorCode (*body)(FILE *, const char[], void *), void *ctx, char tmp[], size_t len, ImmixTempStage *stage, int *err)
{
  FILE          *fp;
  int            fd;
  PetscErrorCode ierr;

  PetscFunctionBegin;
  *stage = IMMIX_TEMP_CREATE;
  *err   = 0;
  fd     = ImmixTempCreate(target, tmp, len); /* O_EXCL: never a planted link's target */
  if (fd < 0) {
    *err = errno;
    PetscFunctionReturn(0);
  }
  *stage = IMMIX_TEMP_OPEN;
  fp     = fdopen(fd, "wb");
  if (!fp) {
    *err = errno;
    close(fd);
    unlink(tmp);
    ImmixTempRelease(tmp);
    PetscFunctionReturn(0);
  }
  *stage = IMMIX_TEMP_WRITE;
  ierr   = (*body)(fp, tmp, ctx);
  *err   = fclose(fp) ? errno : 0;
  if (!ierr && !*err && rename(tmp, target)) *err = errno;
  if (ierr || *err) unlink(tmp);
  ImmixTempRelease(tmp);
  PetscCall(ierr);
  if (!*err) *stage = IMMIX_TEMP_DONE;
  PetscFunctionReturn(0);
}
