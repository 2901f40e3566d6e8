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

/*@C
   ImmixInitialize - starts a program that uses libimmix: SLEPc (and with it PETSc and MPI) and GSL's error handling

   Collective

   Input Parameters:
+  argc, argv - the command line (may be NULL)
.  file - an options file (may be NULL)
-  help - the help text (may be NULL)

   Notes:
   Switches GSL's abort-on-error handler off, so that a library error is returned as an
   error code and never aborts the host program (every GSL call in immix checks its status),
   and calls SlepcInitialize() unless SLEPc is already initialised: a host that initialises
   PETSc/SLEPc itself may call it afterwards, and then only the GSL part is done.

.seealso: ImmixFinalize(), ImmixFlatInitialize(), ImmixInitializePackage()
@*/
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

/*@
   ImmixFinalize - ends a program that uses libimmix (SlepcFinalize())

   Collective

.seealso: ImmixInitialize()
@*/
PetscErrorCode ImmixFinalize(void)
{
  PetscFunctionBegin;
  PetscCall(SlepcFinalize());
  PetscFunctionReturn(0);
}

/*@C
   ImmixVersion - the library version as "major.minor.patch"

   Not collective

   Notes:
   A static string, from IMMIX_VERSION_MAJOR, _MINOR, _PATCH at build time.

.seealso: ImmixInitialize()
@*/
const char *ImmixVersion(void)
{
  return IMMIX_STR(IMMIX_VERSION_MAJOR) "." IMMIX_STR(IMMIX_VERSION_MINOR) "." IMMIX_STR(IMMIX_VERSION_PATCH);
}

/* ---------------------------------------------------------------- temporary files */
#define TEMP_SLOTS 8
static char                  temp_name[TEMP_SLOTS][PETSC_MAX_PATH_LEN + 32];
static volatile sig_atomic_t temp_used[TEMP_SLOTS];

/*@C
   ImmixTempCreate - creates a temporary file beside a target, to be renamed over it

   Not collective

   Input Parameters:
+  target - the file to be replaced
-  len - the size of tmp

   Output Parameter:
.  tmp - the name DIR/BASE.tmpXXXXXX in the target's folder, BASE cut so that the name stays
         within NAME_MAX

   Notes:
   Returns the descriptor, or -1 with errno set (ENAMETOOLONG: tmp too short).  mkstemp()
   (O_CREAT|O_EXCL: never an existing file, never through a symbolic link), then mode 0644
   less the umask.  The name stays registered (up to 8 at a time) until ImmixTempRelease(),
   so that a signal handler can remove every temporary file with ImmixTempRemoveAll().

.seealso: ImmixTempWrite(), ImmixTempRelease(), ImmixTempRemoveAll()
@*/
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

/*@C
   ImmixTempRelease - unregisters a temporary file, after the rename or after unlinking it

   Not collective

   Input Parameter:
.  tmp - the name given by ImmixTempCreate()

.seealso: ImmixTempCreate(), ImmixTempRemoveAll()
@*/
void ImmixTempRelease(const char tmp[])
{
  for (int i = 0; i < TEMP_SLOTS; i++)
    if (temp_used[i] && !strcmp(temp_name[i], tmp)) temp_used[i] = 0;
}

/*@
   ImmixTempRemoveAll - unlinks every registered temporary file (for a host's signal handler)

   Not collective

   Notes:
   Async-signal-safe: only unlink() and flags.

.seealso: ImmixTempCreate(), ImmixTempRelease()
@*/
void ImmixTempRemoveAll(void)
{
  for (int i = 0; i < TEMP_SLOTS; i++)
    if (temp_used[i]) {
      unlink(temp_name[i]);
      temp_used[i] = 0;
    }
}

/*@C
   ImmixTempWrite - writes a file through a temporary beside it, then renames it over the target

   Not collective

   Input Parameters:
+  target - the file to write
.  body - writes the content: body(fp, tmp, ctx)
.  ctx - body's context
-  len - the size of tmp

   Output Parameters:
+  tmp - the temporary's name
.  stage - where it stopped: IMMIX_TEMP_CREATE, IMMIX_TEMP_OPEN, IMMIX_TEMP_WRITE, or
           IMMIX_TEMP_DONE when written
-  err - the errno of that failure (0 if none)

   Notes:
   A new temporary (ImmixTempCreate(): O_EXCL, never a planted link's target), body, fclose,
   rename over target.  On any failure the temporary is removed and target, the last good
   file, stays.  A failure of the file system is reported by stage and err, not as an error;
   an error of body is returned after the clean-up.  The checkpoint writers share it.

.seealso: ImmixTempCreate(), ImmixDSMCStreamWriteFramed()
@*/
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
