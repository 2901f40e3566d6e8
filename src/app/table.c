/* TSV tables with unit comments, buffered so that no partial table is ever written. */
#include "table.h"
#include "numfmt.h"
#include "app.h"
#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include <immix/sys.h>

/* cell texts live in blocks of at least POOL_BLOCK bytes that are never moved (no copy
   when the table grows); a cell is a pointer into them */
#define POOL_BLOCK ((size_t)1 << 20)
#define ROW_BLOCK  1024

typedef struct _TablePool *TablePool;
struct _TablePool {
  TablePool next;
  size_t    used, size;
  char      text[];
};

struct _p_ImmixTable {
  PetscInt     ncomments, maxcomments;
  char       **comments;
  PetscInt     ncols, maxcols;
  char       **names, **units;
  PetscInt     nrows;
  PetscInt     nblocks, maxblocks;
  const char **(*rows); /* blocks of ROW_BLOCK rows x ncols texts (NULL: empty cell, written "-"), never moved */
  const char **row;     /* the texts of the current row */
  TablePool    pool;    /* the block being filled, then the older ones */
  PetscInt     hint;    /* the column after the last one set: rows are usually filled in order */
  char         unit_system[256]; /* the unit system of the columns (header line) */
  int          digits;           /* significant digits of real cells (-table_digits, default 12) */
  PetscBool    inrow;
};

/* room for len bytes at the end of the current block (a new block if needed) */
static PetscErrorCode PoolReserve(ImmixTable t, size_t len, char **at)
{
  PetscFunctionBegin;
  if (!t->pool || t->pool->size - t->pool->used < len) {
    size_t    size = PetscMax(POOL_BLOCK, len);
    TablePool b;
    PetscCall(PetscMalloc(sizeof(struct _TablePool) + size, &b));
    b->next = t->pool;
    b->used = 0;
    b->size = size;
    t->pool = b;
  }
  *at = t->pool->text + t->pool->used;
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixTableCreate(ImmixTable *t)
{
  PetscFunctionBegin;
  PetscCall(PetscNew(t));
  PetscCall(ImmixAppTableDigits(&(*t)->digits));
  PetscCall(PetscStrncpy((*t)->unit_system, "n = T = m2 = nu = 1, so p = 1", sizeof((*t)->unit_system)));
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixTableDestroy(ImmixTable *t)
{
  PetscFunctionBegin;
  if (!*t) PetscFunctionReturn(0);
  for (PetscInt i = 0; i < (*t)->ncomments; i++) PetscCall(PetscFree((*t)->comments[i]));
  for (PetscInt i = 0; i < (*t)->ncols; i++) {
    PetscCall(PetscFree((*t)->names[i]));
    PetscCall(PetscFree((*t)->units[i]));
  }
  while ((*t)->pool) {
    TablePool next = (*t)->pool->next;
    PetscCall(PetscFree((*t)->pool));
    (*t)->pool = next;
  }
  PetscCall(PetscFree((*t)->comments));
  PetscCall(PetscFree((*t)->names));
  PetscCall(PetscFree((*t)->units));
  for (PetscInt b = 0; b < (*t)->nblocks; b++) PetscCall(PetscFree((*t)->rows[b]));
  PetscCall(PetscFree((*t)->rows));
  PetscCall(PetscFree(*t));
  PetscFunctionReturn(0);
}

static PetscErrorCode GrowPointers(char ***a, PetscInt n, PetscInt *max)
{
  PetscFunctionBegin;
  if (n < *max) PetscFunctionReturn(0);
  *max = PetscMax(16, 2 * (*max));
  PetscCall(PetscRealloc(sizeof(char *) * (*max), a));
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixTableAddComment(ImmixTable t, const char fmt[], ...)
{
  char    buf[1024];
  va_list ap;

  PetscFunctionBegin;
  va_start(ap, fmt);
  vsnprintf(buf, sizeof(buf), fmt, ap);
  va_end(ap);
  PetscCall(GrowPointers(&t->comments, t->ncomments, &t->maxcomments));
  PetscCall(PetscStrallocpy(buf, &t->comments[t->ncomments++]));
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixTableSetUnits(ImmixTable t, const char units[])
{
  PetscFunctionBegin;
  PetscCall(PetscStrncpy(t->unit_system, units, sizeof(t->unit_system)));
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixTableAddColumn(ImmixTable t, const char name[], const char unit[])
{
  PetscInt mc = t->maxcols;

  PetscFunctionBegin;
  PetscCheck(!t->nrows && !t->inrow, PETSC_COMM_SELF, PETSC_ERR_ORDER, "Columns must be declared before the first row");
  PetscCall(GrowPointers(&t->names, t->ncols, &t->maxcols));
  PetscCall(GrowPointers(&t->units, t->ncols, &mc));
  PetscCall(PetscStrallocpy(name, &t->names[t->ncols]));
  PetscCall(PetscStrallocpy(unit ? unit : "", &t->units[t->ncols]));
  t->ncols++;
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixTableBeginRow(ImmixTable t)
{
  PetscFunctionBegin;
  PetscCheck(!t->inrow, PETSC_COMM_SELF, PETSC_ERR_ORDER, "Row already begun");
  if (t->nrows == t->nblocks * ROW_BLOCK) { /* a new block of rows */
    if (t->nblocks == t->maxblocks) {
      t->maxblocks = PetscMax(16, 2 * t->maxblocks);
      PetscCall(PetscRealloc(sizeof(const char **) * (size_t)t->maxblocks, &t->rows));
    }
    PetscCall(PetscMalloc1((size_t)ROW_BLOCK * t->ncols, &t->rows[t->nblocks]));
    t->nblocks++;
  }
  t->row = t->rows[t->nrows / ROW_BLOCK] + (size_t)(t->nrows % ROW_BLOCK) * t->ncols;
  for (PetscInt c = 0; c < t->ncols; c++) t->row[c] = NULL;
  t->inrow = PETSC_TRUE;
  t->hint  = 0;
  PetscFunctionReturn(0);
}

/* the index of column name, searched from the hint on (then from the start) */
static PetscErrorCode ColumnIndex(ImmixTable t, const char name[], PetscInt *col)
{
  PetscFunctionBegin;
  PetscCheck(t->inrow, PETSC_COMM_SELF, PETSC_ERR_ORDER, "No row begun");
  for (PetscInt k = 0; k < t->ncols; k++) {
    PetscInt c = (t->hint + k) % t->ncols;
    if (!strcmp(t->names[c], name)) {
      *col    = c;
      t->hint = c + 1;
      PetscFunctionReturn(0);
    }
  }
  SETERRQ(PETSC_COMM_SELF, PETSC_ERR_ARG_WRONG, "Table has no column %s", name);
}

PetscErrorCode ImmixTableSetReal(ImmixTable t, const char name[], PetscReal v)
{
  PetscInt c;
  char    *at;
  int      len;

  PetscFunctionBegin;
  PetscCheck(!PetscIsNanReal(v), PETSC_COMM_SELF, PETSC_ERR_FP, "Column %s received NaN: refusing to print a meaningless number", name);
  PetscCall(ColumnIndex(t, name, &c));
  PetscCall(PoolReserve(t, IMMIX_NUMFMT_LEN, &at));
  if (PetscIsInfReal(v)) len = (int)strlen(strcpy(at, v > 0 ? "inf" : "-inf"));
  else len = ImmixFormatG(v == 0 ? 0.0 : (double)v, t->digits, at); /* "%.12g" by default, no "-0" (numfmt.h; PETSc's formatting adds a '.' to integers) */
  t->row[c] = at; /* a cell set twice keeps its old text in the pool, unused */
  t->pool->used += (size_t)len + 1;
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixTableSetInt(ImmixTable t, const char name[], PetscInt v)
{
  char buf[IMMIX_NUMFMT_LEN];

  PetscFunctionBegin;
  PetscCall(PetscSNPrintf(buf, sizeof(buf), "%" PetscInt_FMT, v));
  PetscCall(ImmixTableSetString(t, name, buf));
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixTableSetString(ImmixTable t, const char name[], const char v[])
{
  PetscInt c;
  size_t   len = strlen(v) + 1;
  char    *at;

  PetscFunctionBegin;
  PetscCall(ColumnIndex(t, name, &c));
  PetscCall(PoolReserve(t, len, &at));
  PetscCall(PetscMemcpy(at, v, len));
  t->row[c] = at; /* a cell set twice keeps its old text in the pool, unused */
  t->pool->used += len;
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixTableEndRow(ImmixTable t)
{
  PetscFunctionBegin;
  PetscCheck(t->inrow, PETSC_COMM_SELF, PETSC_ERR_ORDER, "No row begun");
  t->inrow = PETSC_FALSE;
  t->nrows++;
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixTableGetNumRows(ImmixTable t, PetscInt *n)
{
  PetscFunctionBegin;
  *n = t->nrows;
  PetscFunctionReturn(0);
}

/* Writes the whole table to fp; returns 0 or the errno of the first failure. */
static int WriteStream(ImmixTable t, FILE *fp)
{
  errno = 0;
#define PUT(...) \
  do { \
    if (fprintf(fp, __VA_ARGS__) < 0) return errno ? errno : EIO; \
  } while (0)
  for (PetscInt i = 0; i < t->ncomments; i++) PUT("# %s\n", t->comments[i]);
  PUT("# columns (units %s, unless stated):\n", t->unit_system);
  for (PetscInt c = 0; c < t->ncols; c++) PUT("#   %-14s %s\n", t->names[c], t->units[c]);
  for (PetscInt c = 0; c < t->ncols; c++) PUT("%s%s", c ? "\t" : "", t->names[c]);
  PUT("\n");
  { /* the rows through a buffer of whole cells: one fwrite per 64 kB */
    char   buf[1 << 16];
    size_t n = 0;
#define FLUSH() \
  do { \
    if (n && fwrite(buf, 1, n, fp) != n) return errno ? errno : EIO; \
    n = 0; \
  } while (0)
    for (PetscInt r = 0; r < t->nrows; r++) {
      const char **row = t->rows[r / ROW_BLOCK] + (size_t)(r % ROW_BLOCK) * t->ncols;
      for (PetscInt c = 0; c < t->ncols; c++) {
        const char *cell = row[c] ? row[c] : "-";
        size_t      len  = strlen(cell);
        if (n + len + 1 > sizeof(buf)) FLUSH();
        if (len + 1 > sizeof(buf)) { /* a cell longer than the buffer: written directly */
          if ((c && putc('\t', fp) == EOF) || fputs(cell, fp) == EOF) return errno ? errno : EIO;
          continue;
        }
        if (c) buf[n++] = '\t';
        memcpy(buf + n, cell, len);
        n += len;
      }
      if (n + 1 > sizeof(buf)) FLUSH();
      buf[n++] = '\n';
    }
    FLUSH();
#undef FLUSH
  }
#undef PUT
  if (fflush(fp) || ferror(fp)) return errno ? errno : EIO;
  return 0;
}

/* Rank 0's part of ImmixTableWrite and ImmixWriteFileSafely: on failure a one-line reason
   in msg (else msg[0] = 0); opt names the option of the file in messages. */
static void WriteFile(const char name[], const char opt[], const char what[], int (*write)(FILE *, void *), void *ctx, char msg[], size_t len)
{
  struct stat st;
  char        real[PETSC_MAX_PATH_LEN], tmp[PETSC_MAX_PATH_LEN + 32];
  const char *target = name;
  int         fd, err, exists;
  FILE       *fp;
  mode_t      mode, mask;

  msg[0] = 0;
  exists = stat(name, &st) == 0;
  if (exists && S_ISDIR(st.st_mode)) {
    snprintf(msg, len, "option %s: %s is a directory", opt, name);
    return;
  }
  if (exists && !S_ISREG(st.st_mode)) { /* a device or pipe (/dev/null, /dev/stdout, a fifo): written in place, never replaced */
    fp = fopen(name, "w");
    if (!fp) {
      snprintf(msg, len, "option %s: cannot open %s for writing: %s", opt, name, strerror(errno));
      return;
    }
    err = write(fp, ctx);
    if (fclose(fp) && !err) err = errno ? errno : EIO;
    if (err) snprintf(msg, len, "option %s: writing %s to %s failed: %s", opt, what, name, strerror(err));
    return;
  }
  /* a read-only file is not replaced (as cp and sort -o refuse it; also for root, who may
     write anything: a file without any write permission bit is read-only) */
  if (exists && (access(name, W_OK) != 0 || !(st.st_mode & 0222))) {
    snprintf(msg, len, "option %s: %s is read-only (mode %04o): not replaced", opt, name, (unsigned)(st.st_mode & 07777));
    return;
  }
  /* a regular file (or none yet): write a temporary file beside it (ImmixTempCreate: a new
     file, never through a planted link, its name within NAME_MAX), then rename, so that a
     failure leaves the old file (or none), never part of a table; a symbolic link at name is
     followed */
  if (exists && realpath(name, real)) target = real;
  fd = ImmixTempCreate(target, tmp, sizeof(tmp));
  if (fd < 0) {
    err = errno;
    if (err == ENAMETOOLONG) snprintf(msg, len, "option %s: file name too long (%zu characters)", opt, strlen(target));
    else snprintf(msg, len, "option %s: cannot write %s: cannot create a file in its folder (%s)", opt, name, strerror(err));
    return;
  }
  mask = umask(0);
  umask(mask);
  mode = exists ? (st.st_mode & 07777) : (0666 & ~mask);
  fp   = fdopen(fd, "w");
  if (!fp) {
    err = errno;
    close(fd);
    unlink(tmp);
    ImmixTempRelease(tmp);
    snprintf(msg, len, "option %s: cannot write %s: %s", opt, name, strerror(err));
    return;
  }
  err = write(fp, ctx);
  if (!err && fsync(fd)) err = errno;
  if (!err && fchmod(fd, mode)) err = errno;
  if (fclose(fp) && !err) err = errno ? errno : EIO;
  if (!err && rename(tmp, target)) err = errno;
  if (err) unlink(tmp);
  ImmixTempRelease(tmp);
  if (err) snprintf(msg, len, "option %s: writing %s to %s failed: %s%s", opt, what, name, strerror(err), exists ? " (the old file is unchanged)" : " (no file written)");
}

static int WriteTable(FILE *fp, void *ctx)
{
  return WriteStream((ImmixTable)ctx, fp);
}

PetscErrorCode ImmixWriteFileSafely(const char name[], const char opt[], const char what[], int (*write)(FILE *, void *), void *ctx)
{
  char msg[2 * PETSC_MAX_PATH_LEN + 128];

  PetscFunctionBegin;
  WriteFile(name, opt, what, write, ctx, msg, sizeof(msg));
  PetscCheck(!msg[0], PETSC_COMM_SELF, PETSC_ERR_FILE_WRITE, "%s", msg);
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixTableWrite(ImmixTable t, const char name[])
{
  PetscMPIInt rank;
  PetscBool   tostdout = (!name || !name[0] || !strcmp(name, "-")) ? PETSC_TRUE : PETSC_FALSE;
  char        msg[2 * PETSC_MAX_PATH_LEN + 128];

  PetscFunctionBegin;
  PetscCallMPI(MPI_Comm_rank(PETSC_COMM_WORLD, &rank));
  if (rank) PetscFunctionReturn(0);
  if (tostdout) {
    int err = WriteStream(t, stdout);
    PetscCheck(!err, PETSC_COMM_SELF, PETSC_ERR_FILE_WRITE, "writing the table to standard output failed: %s (use -o FILE to write a file)", strerror(err));
    PetscFunctionReturn(0);
  }
  WriteFile(name, "-o", "the table", WriteTable, t, msg, sizeof(msg));
  PetscCheck(!msg[0], PETSC_COMM_SELF, PETSC_ERR_FILE_WRITE, "%s", msg);
  PetscFunctionReturn(0);
}
