/*
   The checkpoint engine of the DSMC runs (include/immix/dsmc_checkpoint.h): rank file names,
   the framed write through a temporary file, the verified read, the lock on FILE.lock and
   the signals that ask a run for a last checkpoint.  Used by immix dsmc (src/app/cmd_dsmc.c)
   and the spatial DSMC (src/dsmc/spatial.c); each keeps its own payload and identity check.

   The lock is an fcntl write lock on FILE.lock, held until ImmixCheckpointLockRelease; the
   kernel drops it when the process dies, so a killed run (a stale FILE.lock) never blocks
   its restart; the file records the holder's pid for the message of a second run.
*/
#include <immix/dsmc_checkpoint.h>
#include <immix/sys.h>
#include <stdio.h>
#include <string.h>
#include <errno.h>
#include <fcntl.h>
#include <unistd.h>
#include <sys/stat.h>
#include <stdlib.h>
#include <limits.h>
#ifndef NAME_MAX
  #define NAME_MAX 255
#endif

/*@
   ImmixCheckpointName - the checkpoint file of one rank: BASE on a single rank, BASE.k for rank k of several

   Not collective

   Input Parameters:
+  base - the file the user named (-checkpoint, -restart)
.  size - the number of ranks of the run
.  rank - this rank
-  len - the size of name

   Output Parameter:
.  name - the file of this rank

.seealso: ImmixCheckpointWrite(), ImmixCheckpointRead()
@*/
PetscErrorCode ImmixCheckpointName(const char base[], PetscMPIInt size, PetscMPIInt rank, char name[], size_t len)
{
  PetscFunctionBegin;
  if (size == 1) PetscCall(PetscStrncpy(name, base, len));
  else PetscCall(PetscSNPrintf(name, len, "%s.%d", base, (int)rank));
  PetscFunctionReturn(0);
}

typedef struct {
  const ImmixCheckpointFormat *f;
  ImmixDSMCStreamBodyFn        body;
  void                        *ctx;
} WriteCtx;

static PetscErrorCode WriteBody(FILE *fp, const char tmp[], void *p)
{
  const WriteCtx *c = (const WriteCtx *)p;

  PetscFunctionBegin;
  PetscCall(ImmixDSMCStreamWriteFramed(fp, tmp, c->f->magic, c->body, c->ctx));
  PetscFunctionReturn(0);
}

/* the rename itself reaches the disk with the folder (a folder that cannot be synced, EINVAL
   or EROFS, is accepted) */
static PetscErrorCode SyncFolder(const char name[])
{
  char dir[PETSC_MAX_PATH_LEN], *slash;
  int  fd, err;

  PetscFunctionBegin;
  PetscCall(PetscStrncpy(dir, name, sizeof(dir)));
  slash = strrchr(dir, '/');
  if (slash) *(slash == dir ? slash + 1 : slash) = 0;
  else PetscCall(PetscStrncpy(dir, ".", sizeof(dir)));
  fd = open(dir, O_RDONLY | O_CLOEXEC);
  if (fd >= 0) {
    err = fsync(fd) ? errno : 0;
    close(fd);
    PetscCheck(!err || err == EINVAL || err == EROFS, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "cannot sync the folder %s of the checkpoint: %s", dir, strerror(err));
  }
  PetscFunctionReturn(0);
}

/*@C
   ImmixCheckpointWrite - writes a framed checkpoint (magic, length, payload, checksum) safely over a file

   Not collective

   Input Parameters:
+  f - the format (magic and message prefixes)
.  name - the checkpoint file of this rank (ImmixCheckpointName())
.  body - writes the payload to the stream
-  ctx - its context

   Notes:
   The file is written to a new NAME.tmpXXXXXX in the same folder (ImmixTempWrite()), fsync'd,
   renamed over NAME, and the folder fsync'd: on any failure the last good checkpoint stays.

   Errors: PETSC_ERR_USER_INPUT when NAME exists and is not a regular file; PETSC_ERR_FILE_OPEN,
   naming the file and strerror(errno), when the temporary file cannot be created, opened or
   written, or the folder not synced.

.seealso: ImmixCheckpointRead(), ImmixDSMCStreamWriteFramed(), ImmixCheckpointLockAcquire()
@*/
PetscErrorCode ImmixCheckpointWrite(const ImmixCheckpointFormat *f, const char name[], ImmixDSMCStreamBodyFn body, void *ctx)
{
  char           tmp[PETSC_MAX_PATH_LEN + 32];
  struct stat    sb;
  ImmixTempStage stage;
  int            err;
  WriteCtx       c = {f, body, ctx};

  PetscFunctionBegin;
  PetscCheck(lstat(name, &sb) != 0 || S_ISREG(sb.st_mode), PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "%scheckpoint %s exists and is not a regular file", f->wprefix, name);
  PetscCall(ImmixTempWrite(name, WriteBody, &c, tmp, sizeof(tmp), &stage, &err)); /* the last good checkpoint stays on a failure */
  PetscCheck(stage != IMMIX_TEMP_CREATE, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "%scannot create a temporary checkpoint file beside %s: %s", f->wprefix, name, strerror(err));
  PetscCheck(stage != IMMIX_TEMP_OPEN, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "%scannot open the checkpoint file %s for writing: %s", f->wprefix, tmp, strerror(err));
  PetscCheck(!err, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "%scannot write the checkpoint %s: %s", f->wprefix, name, strerror(err));
  PetscCall(SyncFolder(name));
  PetscFunctionReturn(0);
}

/* first pass: length and checksum over the whole file, before anything in it is believed */
static PetscErrorCode Verify(const ImmixCheckpointFormat *f, FILE *fp, const char name[])
{
  char            magic[32];
  unsigned char   buf[65536];
  uint64_t        len, sum, left;
  struct stat     sb;
  ImmixDSMCStream st;
  const char     *P = f->rprefix, *F = f->rfile;

  PetscFunctionBegin;
  PetscCheck(fstat(fileno(fp), &sb) == 0, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "%scannot read %s%s: %s", P, F, name, strerror(errno));
  PetscCheck((uint64_t)sb.st_size >= sizeof(magic) + 3 * sizeof(len), PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "%s%s%s is truncated (%lld bytes)", P, F, name, (long long)sb.st_size);
  PetscCheck(fread(magic, 1, sizeof(magic), fp) == sizeof(magic) && !strncmp(magic, f->magic, sizeof(magic)), PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "%s%s is not %s checkpoint (or one of another version)", P, name, f->kind);
  PetscCheck(fread(&len, sizeof(len), 1, fp) == 1, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "%s%s%s is truncated (%lld bytes)", P, F, name, (long long)sb.st_size);
  PetscCheck(len == (uint64_t)sb.st_size, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "%s%s%s is truncated or damaged (%lld bytes, its header says %llu)", P, F, name, (long long)sb.st_size, (unsigned long long)len);
  PetscCall(ImmixDSMCStreamInit(&st, fp, name));
  for (left = len - sizeof(magic) - 2 * sizeof(len); left > 0;) {
    const size_t n = (size_t)PetscMin((uint64_t)sizeof(buf), left);
    PetscCall(ImmixDSMCStreamRead(&st, buf, n));
    left -= n;
  }
  PetscCheck(fread(&sum, sizeof(sum), 1, fp) == 1, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "%s%s%s is truncated", P, F, name);
  ImmixDSMCStreamHash(&st, magic, sizeof(magic));
  ImmixDSMCStreamHash(&st, &len, sizeof(len));
  PetscCheck(ImmixDSMCStreamChecksum(&st) == sum, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "%s%s%s is corrupted (checksum mismatch)", P, F, name);
  PetscFunctionReturn(0);
}

/*@C
   ImmixCheckpointRead - verifies a framed checkpoint and parses its payload

   Not collective

   Input Parameters:
+  f - the format (magic and message prefixes)
.  fp - the file, open for reading (the caller opens and closes it)
.  name - its name for messages
.  parse - reads the payload from the stream (the identity check first)
-  ctx - its context

   Notes:
   Two passes: the magic, the length against the file size and the checksum over the whole
   file first, then parse() on the payload, which must end exactly before the checksum.

   Errors: PETSC_ERR_USER_INPUT, one line naming the file: not a checkpoint of this format,
   truncated, damaged, corrupted (checksum mismatch), an unexpected layout; the errors of parse().

.seealso: ImmixCheckpointWrite(), ImmixCheckpointName()
@*/
PetscErrorCode ImmixCheckpointRead(const ImmixCheckpointFormat *f, FILE *fp, const char name[], ImmixCheckpointParseFn parse, void *ctx)
{
  ImmixDSMCStream st;
  uint64_t        sum;

  PetscFunctionBegin;
  PetscCall(Verify(f, fp, name));
  PetscCheck(fseek(fp, 32 + sizeof(uint64_t), SEEK_SET) == 0, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "%scannot read %s%s: %s", f->rprefix, f->rfile, name, strerror(errno));
  PetscCall(ImmixDSMCStreamInit(&st, fp, name));
  PetscCall(parse(ctx, &st));
  PetscCheck(fread(&sum, sizeof(sum), 1, fp) == 1 && fgetc(fp) == EOF, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "%s%s%s has an unexpected layout (another version?)", f->rprefix, f->rfile, name);
  PetscFunctionReturn(0);
}

/*@
   ImmixCheckpointProbeRanks - the number of ranks that wrote a checkpoint, from its header

   Not collective

   Input Parameters:
+  f - the format (its magic)
-  name - the file

   Notes:
   Reads the first int64 of the payload (the payload of every format starts with the number
   of ranks); -1 when the file cannot be opened or is not a checkpoint of this format.

.seealso: ImmixCheckpointRead()
@*/
int ImmixCheckpointProbeRanks(const ImmixCheckpointFormat *f, const char name[])
{
  char    magic[32];
  int64_t v[2];
  FILE   *fp = fopen(name, "rb");
  int     n  = -1;
  if (!fp) return -1;
  if (fread(magic, 1, 32, fp) == 32 && !strncmp(magic, f->magic, 32) && fread(v, sizeof(int64_t), 2, fp) == 2 && v[1] >= 1 && v[1] < 1000000) n = (int)v[1];
  fclose(fp);
  return n;
}

/* ---------------------------------------------------------------- identity: option tables */
/* option k, element e as 32 bytes (numbers: 8 bytes, zero padded) */
static void FieldEncode(const ImmixCheckpointField *f, const void *base, PetscInt e, unsigned char v[32])
{
  const char *p = (const char *)base + f->off;
  int64_t     i;
  double      x;
  memset(v, 0, 32);
  switch (f->type) {
  case IMMIX_CKPT_INT: i = ((const PetscInt *)p)[e], memcpy(v, &i, 8); break;
  case IMMIX_CKPT_BOOL: i = ((const PetscBool *)p)[e] ? 1 : 0, memcpy(v, &i, 8); break;
  case IMMIX_CKPT_REAL: x = (double)((const PetscReal *)p)[e], memcpy(v, &x, 8); break;
  case IMMIX_CKPT_STR32: memcpy(v, p + 32 * e, 31); break;
  }
}

/* shortest %g that reads back as the same double */
static void FormatReal(double x, char buf[], size_t len)
{
  for (int p = 6; p <= 17; p++) {
    snprintf(buf, len, "%.*g", p, x);
    if (strtod(buf, NULL) == x) return;
  }
}

static void FieldFormat(const ImmixCheckpointField *f, const unsigned char v[32], char buf[], size_t len)
{
  int64_t i;
  double  x;
  switch (f->type) {
  case IMMIX_CKPT_INT: memcpy(&i, v, 8), snprintf(buf, len, "%lld", (long long)i); break;
  case IMMIX_CKPT_BOOL: memcpy(&i, v, 8), snprintf(buf, len, "%s", i ? "true" : "false"); break;
  case IMMIX_CKPT_REAL: memcpy(&x, v, 8), FormatReal(x, buf, len); break;
  case IMMIX_CKPT_STR32: snprintf(buf, len, "%.31s", (const char *)v); break;
  }
}

static size_t FieldSize(const ImmixCheckpointField *f)
{
  return f->type == IMMIX_CKPT_STR32 ? 32 : 8;
}

/*@
   ImmixCheckpointFieldsSignature - a signature of an option table (names, types, lengths): another layout is another version

   Not collective

   Input Parameters:
+  nf - the number of options
-  f - the table

   Output Parameter:
.  sig - the signature (the checksum of ImmixDSMCStream over the names and (type, n) pairs)

.seealso: ImmixCheckpointFieldsWrite(), ImmixCheckpointFieldsCompare()
@*/
PetscErrorCode ImmixCheckpointFieldsSignature(PetscInt nf, const ImmixCheckpointField f[], int64_t *sig)
{
  ImmixDSMCStream h;

  PetscFunctionBegin;
  PetscCall(ImmixDSMCStreamInit(&h, NULL, NULL));
  for (PetscInt k = 0; k < nf; k++) {
    int64_t tn[2] = {f[k].type, f[k].n};
    ImmixDSMCStreamHash(&h, f[k].option, strlen(f[k].option));
    ImmixDSMCStreamHash(&h, tn, sizeof(tn));
  }
  *sig = (int64_t)ImmixDSMCStreamChecksum(&h);
  PetscFunctionReturn(0);
}

/*@
   ImmixCheckpointFieldsWrite - writes the values of an option table to a checkpoint stream

   Not collective

   Input Parameters:
+  nf - the number of options
.  f - the table
.  base - the structure the offsets refer to
-  st - the stream

   Notes:
   Numbers as 8 bytes (PetscInt and PetscBool as int64, PetscReal as double), strings as 32 bytes.

.seealso: ImmixCheckpointFieldsCompare(), ImmixCheckpointFieldsSignature()
@*/
PetscErrorCode ImmixCheckpointFieldsWrite(PetscInt nf, const ImmixCheckpointField f[], const void *base, ImmixDSMCStream *st)
{
  unsigned char v[32];

  PetscFunctionBegin;
  for (PetscInt k = 0; k < nf; k++)
    for (PetscInt e = 0; e < f[k].n; e++) {
      FieldEncode(&f[k], base, e, v);
      PetscCall(ImmixDSMCStreamWrite(st, v, FieldSize(&f[k])));
    }
  PetscFunctionReturn(0);
}

/*@
   ImmixCheckpointFieldsCompare - reads the stored values of an option table and refuses the first that differs from this run's

   Not collective

   Input Parameters:
+  fmt - the format (the prefix of the message)
.  nf - the number of options
.  f - the table
.  base - this run's structure
-  st - the stream (its name is the file's)

   Errors: PETSC_ERR_USER_INPUT naming the file, the option (and element), the stored and this
   run's values.

.seealso: ImmixCheckpointFieldsWrite()
@*/
PetscErrorCode ImmixCheckpointFieldsCompare(const ImmixCheckpointFormat *fmt, PetscInt nf, const ImmixCheckpointField f[], const void *base, ImmixDSMCStream *st)
{
  unsigned char v[32], w[32];

  PetscFunctionBegin;
  for (PetscInt k = 0; k < nf; k++)
    for (PetscInt e = 0; e < f[k].n; e++) {
      memset(v, 0, sizeof(v));
      PetscCall(ImmixDSMCStreamRead(st, v, FieldSize(&f[k])));
      FieldEncode(&f[k], base, e, w);
      if (memcmp(v, w, FieldSize(&f[k]))) {
        char a[64], b[64], el[32] = "";
        FieldFormat(&f[k], v, a, sizeof(a));
        FieldFormat(&f[k], w, b, sizeof(b));
        if (f[k].n > 1) snprintf(el, sizeof(el), " (value %d)", (int)e + 1);
        SETERRQ(PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "%s%s was written with %s%s = %s, this run has %s; a restart must use the options of the original run", fmt->rprefix, st->name, f[k].option, el, a, b);
      }
    }
  PetscFunctionReturn(0);
}

/*@C
   ImmixCheckpointTextDiff - the first line where two parameter texts differ (empty strings: none)

   Not collective

   Input Parameters:
+  a - the stored text
.  b - this run's text
-  len - the size of la and lb

   Output Parameters:
+  la - the first differing line of a
-  lb - the same line of b

.seealso: ImmixCheckpointFieldsCompare()
@*/
void ImmixCheckpointTextDiff(const char a[], const char b[], char la[], char lb[], size_t len)
{
  while (*a || *b) {
    const char *ea = strchr(a, '\n'), *eb = strchr(b, '\n');
    size_t      na = ea ? (size_t)(ea - a) : strlen(a), nb = eb ? (size_t)(eb - b) : strlen(b);
    if (na != nb || strncmp(a, b, na)) {
      snprintf(la, len, "%.*s", (int)na, a);
      snprintf(lb, len, "%.*s", (int)nb, b);
      return;
    }
    a += na + (ea ? 1 : 0);
    b += nb + (eb ? 1 : 0);
  }
  la[0] = lb[0] = 0;
}

/*@
   ImmixCheckpointLockAcquire - takes the lock NAME.lock that keeps a second run off the checkpoint NAME

   Not collective

   Input Parameter:
.  name - the checkpoint file of this rank

   Output Parameter:
.  lk - the lock (fd -1 on failure)

   Notes:
   An fcntl write lock, held until ImmixCheckpointLockRelease(); the kernel drops it when the
   process dies, so a stale NAME.lock never blocks a restart.  The file records the holder's
   pid.  Never follows a symbolic link, never writes a device, fifo or hard link.

   Errors: PETSC_ERR_USER_INPUT when another live process holds the lock (naming NAME, its pid
   and the lock file), NAME is not a regular file or NAME.lock exceeds NAME_MAX;
   PETSC_ERR_FILE_OPEN when the lock file cannot be created, locked or written.

.seealso: ImmixCheckpointLockRelease(), ImmixCheckpointWrite()
@*/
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

/*@
   ImmixCheckpointLockRelease - removes the lock file and drops the lock (a no-op when not held)

   Not collective

   Input Parameter:
.  lk - the lock

.seealso: ImmixCheckpointLockAcquire()
@*/
void ImmixCheckpointLockRelease(ImmixCheckpointLock *lk)
{
  if (lk->fd < 0) return;
  unlink(lk->name); /* while still holding the lock */
  close(lk->fd);
  lk->fd = -1;
}

/* ---------------------------------------------------------------- signals
   A signal handler can only set a flag of the process: this one static is the state signal
   handlers share by nature; the previous handlers live in the object. */
static volatile sig_atomic_t checkpoint_signal = 0;
static void                  OnSignal(int sig)
{
  checkpoint_signal = sig;
}

struct _n_ImmixCheckpointSignals {
  struct sigaction old_int, old_term, old_hup;
};

/*@
   ImmixCheckpointSignalsInstall - SIGINT, SIGTERM and SIGHUP set the checkpoint signal flag instead of ending the process

   Not collective

   Output Parameter:
.  sg - the previous handlers (ImmixCheckpointSignalsRestore() puts them back and frees sg)

   Notes:
   Clears the flag (ImmixCheckpointSignalFlag()); a run polls it, writes a last checkpoint and
   its statistics so far, and returns.  SIGHUP (a closed terminal) acts as SIGTERM.

   Errors: PETSC_ERR_SYS when sigaction fails (the handlers installed so far are restored).

.seealso: ImmixCheckpointSignalsRestore(), ImmixCheckpointSignalFlag()
@*/
PetscErrorCode ImmixCheckpointSignalsInstall(ImmixCheckpointSignals *sg)
{
  struct sigaction       sa;
  ImmixCheckpointSignals s;

  PetscFunctionBegin;
  *sg = NULL;
  PetscCall(PetscNew(&s));
  checkpoint_signal = 0;
  memset(&sa, 0, sizeof(sa));
  sa.sa_handler = OnSignal;
  sigemptyset(&sa.sa_mask);
  if (sigaction(SIGINT, &sa, &s->old_int) != 0) {
    PetscCall(PetscFree(s));
    SETERRQ(PETSC_COMM_SELF, PETSC_ERR_SYS, "sigaction failed");
  }
  if (sigaction(SIGTERM, &sa, &s->old_term) != 0) {
    sigaction(SIGINT, &s->old_int, NULL);
    PetscCall(PetscFree(s));
    SETERRQ(PETSC_COMM_SELF, PETSC_ERR_SYS, "sigaction failed");
  }
  if (sigaction(SIGHUP, &sa, &s->old_hup) != 0) {
    sigaction(SIGINT, &s->old_int, NULL);
    sigaction(SIGTERM, &s->old_term, NULL);
    PetscCall(PetscFree(s));
    SETERRQ(PETSC_COMM_SELF, PETSC_ERR_SYS, "sigaction failed");
  }
  *sg = s;
  PetscFunctionReturn(0);
}

/*@
   ImmixCheckpointSignalsRestore - puts the handlers of before ImmixCheckpointSignalsInstall() back

   Not collective

   Input Parameter:
.  sg - the saved handlers (NULL: a no-op); set to NULL

.seealso: ImmixCheckpointSignalsInstall()
@*/
void ImmixCheckpointSignalsRestore(ImmixCheckpointSignals *sg)
{
  if (!sg || !*sg) return;
  sigaction(SIGINT, &(*sg)->old_int, NULL);
  sigaction(SIGTERM, &(*sg)->old_term, NULL);
  sigaction(SIGHUP, &(*sg)->old_hup, NULL);
  (void)PetscFree(*sg);
  *sg = NULL;
}

/*@C
   ImmixCheckpointSignalFlag - the flag the checkpoint signal handlers set: 0, or the signal received

   Not collective

   Notes:
   A run polls it (ImmixDSMCSpatialControl's stop points to it); a testing interruption may set
   it to SIGINT itself.

.seealso: ImmixCheckpointSignalsInstall(), ImmixCheckpointSignalName()
@*/
volatile sig_atomic_t *ImmixCheckpointSignalFlag(void)
{
  return &checkpoint_signal;
}

/*@C
   ImmixCheckpointSignalName - "SIGINT", "SIGTERM" or "SIGHUP" for a signal of the flag

   Not collective

   Input Parameter:
.  sig - the signal

.seealso: ImmixCheckpointSignalFlag()
@*/
const char *ImmixCheckpointSignalName(int sig)
{
  return sig == SIGTERM ? "SIGTERM" : (sig == SIGHUP ? "SIGHUP" : "SIGINT");
}
