/*
   Shared by the commands that write checkpoints (immix dsmc, immix dsmc-spatial): the lock
   that keeps a second run off a checkpoint file, and set-up steps that fail collectively.

   The lock is an fcntl write lock on FILE.lock, held until ImmixCheckpointLockRelease; the
   kernel drops it when the process dies, so a killed run (a stale FILE.lock) never blocks
   its restart; the file records the holder's pid for the message of a second run.
*/
#include "app.h"
#include <stdio.h>
#include <string.h>
#include <errno.h>
#include <fcntl.h>
#include <unistd.h>
#include <sys/stat.h>
#include <limits.h>
#ifndef NAME_MAX
  #define NAME_MAX 255
#endif

PetscErrorCode ImmixCheckpointLockAcquire(const char name[], ImmixCheckpointLock *lk)
{
  char        buf[64];
  struct stat sb, sl;

  PetscFunctionBegin;
  lk->fd = -1;
  PetscCheck(lstat(name, &sb) != 0 || S_ISREG(sb.st_mode), PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "option -checkpoint: %s exists and is not a regular file", name);
  { /* NAME.lock must fit in NAME_MAX: say so naming the option, not "File name too long" of open */
    const char *slash = strrchr(name, '/');
    size_t      blen  = strlen(slash ? slash + 1 : name);
    PetscCheck(blen + 5 <= NAME_MAX, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "option -checkpoint: the file name %s has %zu bytes; its lock file NAME.lock needs 5 more: at most %d bytes (NAME_MAX %d less 5)", slash ? slash + 1 : name, blen, NAME_MAX - 5, NAME_MAX);
  }
  PetscCall(PetscSNPrintf(lk->name, sizeof(lk->name), "%s.lock", name));
  for (int attempt = 0; attempt < 10; attempt++) {
    struct flock fl;
    int          fd = open(lk->name, O_RDWR | O_CREAT | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC, 0644); /* never through a planted link, never blocking on a fifo */
    PetscCheck(fd >= 0 || errno != ELOOP, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "option -checkpoint: the lock file %s is a symbolic link: not followed (remove it)", lk->name);
    PetscCheck(fd >= 0, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "option -checkpoint: cannot create the lock file %s: %s", lk->name, strerror(errno));
    /* a lock file that is not a plain file of its own (a device, a fifo, a hard link to another file) is never written */
    if (fstat(fd, &sb) != 0 || !S_ISREG(sb.st_mode) || sb.st_nlink != 1) {
      close(fd);
      SETERRQ(PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "option -checkpoint: the lock file %s is not a regular file of its own (a device, fifo or hard link): not written (remove it)", lk->name);
    }
    memset(&fl, 0, sizeof(fl));
    fl.l_type   = F_WRLCK;
    fl.l_whence = SEEK_SET;
    if (fcntl(fd, F_SETLK, &fl) == -1) {
      const int err = errno;
      ssize_t   n   = pread(fd, buf, sizeof(buf) - 1, 0);
      long      pid = 0;
      close(fd);
      buf[n > 0 ? n : 0] = 0;
      if (sscanf(buf, "%ld", &pid) != 1) pid = 0;
      PetscCheck(!(err == EACCES || err == EAGAIN), PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "option -checkpoint: %s is in use by another run (process %ld holds %s); wait for it or choose another file", name, pid, lk->name);
      SETERRQ(PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "option -checkpoint: cannot lock %s: %s", lk->name, strerror(err));
    }
    /* the holder before us may have removed the file after we opened it: lock what the name is */
    if (fstat(fd, &sb) == 0 && stat(lk->name, &sl) == 0 && sb.st_ino == sl.st_ino && sb.st_dev == sl.st_dev) {
      int len = snprintf(buf, sizeof(buf), "%ld\n", (long)getpid());
      if (!(ftruncate(fd, 0) == 0 && pwrite(fd, buf, (size_t)len, 0) == len)) {
        const int err = errno;
        close(fd);
        SETERRQ(PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "option -checkpoint: cannot write the lock file %s: %s", lk->name, strerror(err));
      }
      lk->fd = fd;
      PetscFunctionReturn(0);
    }
    close(fd);
  }
  SETERRQ(PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "option -checkpoint: cannot lock %s (it keeps being replaced)", lk->name);
}

void ImmixCheckpointLockRelease(ImmixCheckpointLock *lk)
{
  if (lk->fd < 0) return;
  unlink(lk->name); /* while still holding the lock */
  close(lk->fd);
  lk->fd = -1;
}

/* -------------------------------------------------------------- collective error handling */
typedef struct {
  PetscErrorCode code;
  char           msg[1024];
} Capture;

static PetscBool OneLineCode(PetscErrorCode n)
{
  return n == PETSC_ERR_USER_INPUT || n == PETSC_ERR_USER || n == PETSC_ERR_ARG_OUTOFRANGE || n == PETSC_ERR_FILE_OPEN || n == PETSC_ERR_SUP ? PETSC_TRUE : PETSC_FALSE;
}

/* records the first error instead of printing it (other errors also get PETSc's traceback) */
static PetscErrorCode CaptureHandler(MPI_Comm comm, int line, const char *fun, const char *file, PetscErrorCode n, PetscErrorType p, const char *mess, void *ctx)
{
  Capture *c = (Capture *)ctx;
  if (p == PETSC_ERROR_INITIAL && !c->code) {
    c->code = n;
    snprintf(c->msg, sizeof(c->msg), "%s", mess ? mess : "error");
  }
  if (!OneLineCode(n)) return PetscTraceBackErrorHandler(comm, line, fun, file, n, p, mess, NULL);
  return n;
}

PetscErrorCode ImmixAppCollective(MPI_Comm comm, const char who[], PetscErrorCode (*step)(void *), void *ctx)
{
  Capture        c = {0, ""};
  PetscErrorCode ierr;
  PetscMPIInt    bad, rank, size;

  PetscFunctionBegin;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  PetscCallMPI(MPI_Comm_size(comm, &size));
  PetscCall(PetscPushErrorHandler(CaptureHandler, &c));
  ierr = step(ctx);
  PetscCall(PetscPopErrorHandler());
  if (ierr && !c.code) {
    c.code = ierr;
    snprintf(c.msg, sizeof(c.msg), "%s: error %d", who, (int)ierr);
  }
  bad = ierr ? rank : size;
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, &bad, 1, MPI_INT, MPI_MIN, comm));
  if (bad == size) PetscFunctionReturn(0);
  PetscCallMPI(MPI_Bcast(&c, (PetscMPIInt)sizeof(c), MPI_BYTE, bad, comm));
  c.msg[sizeof(c.msg) - 1] = 0;
  SETERRQ(comm, c.code, "%s", c.msg);
}
