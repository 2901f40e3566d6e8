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
  /* streaming (ImmixTableStream): past STREAM_ROWS rows the header and every row go out as
     they end, so that memory does not grow with the row count */
  PetscBool    stream;           /* requested */
  PetscBool    streaming;        /* header written, rows go out at ImmixTableEndRow */
  PetscBool    discard;          /* a rank that writes nothing: rows are not kept */
  char         stream_name[PETSC_MAX_PATH_LEN];
  PetscInt     ncomments_out;    /* comments already written */
  PetscInt     total;            /* rows ended so far (streamed or kept) */
  void        *out;              /* the open output (struct Out) while streaming */
};

#define STREAM_ROWS 4096 /* rows kept before a streamed table starts writing */

typedef struct Out Out;
static void OutAbort(Out *, PetscInt);
static PetscErrorCode RowsOut(ImmixTable);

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

/* significant digits of table cells: -table_digits (range checked where -help lists it, in
   ImmixAppGetOutput; checked again here for tables made without it) */
PetscErrorCode ImmixAppTableDigits(int *digits)
{
  PetscInt  n = IMMIX_TABLE_DIGITS;
  PetscBool set;

  PetscFunctionBegin;
  PetscCall(PetscOptionsGetInt(NULL, NULL, "-table_digits", &n, &set));
  PetscCheck(n >= 1 && n <= 17, PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "option -table_digits: %" PetscInt_FMT " digits; allowed 1..17", n);
  *digits = (int)n;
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
  if ((*t)->out) { /* a streamed table never finished (an error): no partial file */
    OutAbort((Out *)(*t)->out, (*t)->total);
    PetscCall(PetscFree((*t)->out));
  }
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
  t->total++;
  if (t->stream && (t->streaming || t->discard || t->nrows >= STREAM_ROWS)) PetscCall(RowsOut(t));
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixTableGetNumRows(ImmixTable t, PetscInt *n)
{
  PetscFunctionBegin;
  *n = t->total;
  PetscFunctionReturn(0);
}

/* The comments, the column lines and the header line; 0 or an errno. */
static int WriteHeader(ImmixTable t, FILE *fp)
{
  errno = 0;
#define PUT(...) \
  do { \
    if (fprintf(fp, __VA_ARGS__) < 0) return errno ? errno : EIO; \
  } while (0)
  for (PetscInt i = 0; i < t->ncomments; i++) PUT("# %s\n", t->comments[i]);
  t->ncomments_out = t->ncomments;
  PUT("# columns (units %s, unless stated):\n", t->unit_system);
  for (PetscInt c = 0; c < t->ncols; c++) PUT("#   %-14s %s\n", t->names[c], t->units[c]);
  for (PetscInt c = 0; c < t->ncols; c++) PUT("%s%s", c ? "\t" : "", t->names[c]);
  PUT("\n");
#undef PUT
  return 0;
}

/* The rows kept in memory; 0 or an errno. */
static int WriteRows(ImmixTable t, FILE *fp)
{
  errno = 0;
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
  return 0;
}

/* Comments added after the header was written (a streamed table): after the rows. */
static int WriteTrailer(ImmixTable t, FILE *fp)
{
  errno = 0;
  for (PetscInt i = t->ncomments_out; i < t->ncomments; i++)
    if (fprintf(fp, "# %s\n", t->comments[i]) < 0) return errno ? errno : EIO;
  t->ncomments_out = t->ncomments;
  return 0;
}

/* Writes the whole table to fp; returns 0 or the errno of the first failure. */
static int WriteStream(ImmixTable t, FILE *fp)
{
  int err = WriteHeader(t, fp);
  if (!err) err = WriteRows(t, fp);
  if (!err && (fflush(fp) || ferror(fp))) err = errno ? errno : EIO;
  return err;
}

/* An output file being written: in place (a device or pipe), or a temporary file beside the
   target that OutClose renames over it. */
struct Out {
  FILE  *fp;
  int    fd, exists, inplace, tostdout;
  mode_t mode;
  char   tmp[PETSC_MAX_PATH_LEN + 32], target[PETSC_MAX_PATH_LEN];
  char   name[PETSC_MAX_PATH_LEN], opt[32], what[32];
};

/* Rank 0's opening of name (opt, what: for messages): on failure a one-line reason in msg
   (else msg[0] = 0) */
static void OutOpen(Out *o, const char name[], const char opt[], const char what[], char msg[], size_t len)
{
  struct stat st;
  char        real[PETSC_MAX_PATH_LEN];
  int         err;
  mode_t      mask;

  msg[0] = 0;
  memset(o, 0, sizeof(*o));
  o->fd = -1;
  snprintf(o->name, sizeof(o->name), "%s", name ? name : "");
  snprintf(o->opt, sizeof(o->opt), "%s", opt);
  snprintf(o->what, sizeof(o->what), "%s", what);
  if (!name || !name[0] || !strcmp(name, "-")) { /* standard output */
    o->fp       = stdout;
    o->tostdout = 1;
    return;
  }
  o->exists = stat(name, &st) == 0;
  if (o->exists && S_ISDIR(st.st_mode)) {
    snprintf(msg, len, "option %s: %s is a directory", opt, name);
    return;
  }
  if (o->exists && !S_ISREG(st.st_mode)) { /* a device or pipe (/dev/null, /dev/stdout, a fifo): written in place, never replaced */
    o->fp = fopen(name, "w");
    if (!o->fp) snprintf(msg, len, "option %s: cannot open %s for writing: %s", opt, name, strerror(errno));
    o->inplace = 1;
    return;
  }
  /* a read-only file is not replaced (as cp and sort -o refuse it; also for root, who may
     write anything: a file without any write permission bit is read-only) */
  if (o->exists && (access(name, W_OK) != 0 || !(st.st_mode & 0222))) {
    snprintf(msg, len, "option %s: %s is read-only (mode %04o): not replaced", opt, name, (unsigned)(st.st_mode & 07777));
    return;
  }
  /* a regular file (or none yet): write a temporary file beside it (ImmixTempCreate: a new
     file, never through a planted link, its name within NAME_MAX), then rename, so that a
     failure leaves the old file (or none), never part of a table; a symbolic link at name is
     followed */
  snprintf(o->target, sizeof(o->target), "%s", o->exists && realpath(name, real) ? real : name);
  o->fd = ImmixTempCreate(o->target, o->tmp, sizeof(o->tmp));
  if (o->fd < 0) {
    err = errno;
    if (err == ENAMETOOLONG) snprintf(msg, len, "option %s: file name too long (%zu characters)", opt, strlen(o->target));
    else snprintf(msg, len, "option %s: cannot write %s: cannot create a file in its folder (%s)", opt, name, strerror(err));
    return;
  }
  mask = umask(0);
  umask(mask);
  o->mode = o->exists ? (st.st_mode & 07777) : (0666 & ~mask);
  o->fp   = fdopen(o->fd, "w");
  if (!o->fp) {
    err = errno;
    close(o->fd);
    unlink(o->tmp);
    ImmixTempRelease(o->tmp);
    o->fd = -1;
    snprintf(msg, len, "option %s: cannot write %s: %s", opt, name, strerror(err));
  }
}

/* the message of a failed write (err: an errno) */
static void OutFailed(const Out *o, int err, char msg[], size_t len)
{
  if (o->tostdout) snprintf(msg, len, "writing %s to standard output failed: %s (use -o FILE to write a file)", o->what, strerror(err));
  else if (o->inplace) snprintf(msg, len, "option %s: writing %s to %s failed: %s", o->opt, o->what, o->name, strerror(err));
  else snprintf(msg, len, "option %s: writing %s to %s failed: %s%s", o->opt, o->what, o->name, strerror(err), o->exists ? " (the old file is unchanged)" : " (no file written)");
}

/* Closes o after the content was written with error err (0: none): flush, sync, mode, rename
   over the target; on failure (err or its own) the temporary file is removed and msg says why */
static void OutClose(Out *o, int err, char msg[], size_t len)
{
  msg[0] = 0;
  if (o->tostdout) {
    if (!err && (fflush(stdout) || ferror(stdout))) err = errno ? errno : EIO;
    if (err) OutFailed(o, err, msg, len);
    return;
  }
  if (!err && (fflush(o->fp) || ferror(o->fp))) err = errno ? errno : EIO;
  if (o->inplace) {
    if (fclose(o->fp) && !err) err = errno ? errno : EIO;
    o->fp = NULL;
    if (err) OutFailed(o, err, msg, len);
    return;
  }
  if (!err && fsync(o->fd)) err = errno;
  if (!err && fchmod(o->fd, o->mode)) err = errno;
  if (fclose(o->fp) && !err) err = errno ? errno : EIO;
  o->fp = NULL;
  if (!err && rename(o->tmp, o->target)) err = errno;
  if (err) unlink(o->tmp);
  ImmixTempRelease(o->tmp);
  if (err) OutFailed(o, err, msg, len);
}

/* an output abandoned after an error: the temporary file removed (a pipe or stdout: a last
   comment says the table is incomplete) */
static void OutAbort(Out *o, PetscInt rows)
{
  if (o->tostdout || o->inplace) {
    if (o->fp) {
      fprintf(o->fp, "# INCOMPLETE: the run stopped with an error after %" PetscInt_FMT " rows (see the error message)\n", rows);
      fflush(o->fp);
      if (o->inplace) fclose(o->fp);
    }
    o->fp = NULL;
    return;
  }
  if (o->fp) fclose(o->fp);
  o->fp = NULL;
  unlink(o->tmp);
  ImmixTempRelease(o->tmp);
}

/* Rank 0's part of ImmixTableWrite and ImmixWriteFileSafely: on failure a one-line reason
   in msg (else msg[0] = 0); opt names the option of the file in messages. */
static void WriteFile(const char name[], const char opt[], const char what[], int (*write)(FILE *, void *), void *ctx, char msg[], size_t len)
{
  Out o;
  int err;

  OutOpen(&o, name, opt, what, msg, len);
  if (msg[0]) return;
  err = write(o.fp, ctx);
  OutClose(&o, err, msg, len);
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
  char        msg[2 * PETSC_MAX_PATH_LEN + 128];

  PetscFunctionBegin;
  PetscCallMPI(MPI_Comm_rank(PETSC_COMM_WORLD, &rank));
  if (rank) PetscFunctionReturn(0);
  if (t->streaming) { /* the header and the rows are out: the trailing comments, then the rename */
    Out *o   = (Out *)t->out;
    int  err = WriteRows(t, o->fp);
    if (!err) err = WriteTrailer(t, o->fp);
    OutClose(o, err, msg, sizeof(msg));
    PetscCall(PetscFree(t->out));
    t->streaming = PETSC_FALSE;
    PetscCheck(!msg[0], PETSC_COMM_SELF, PETSC_ERR_FILE_WRITE, "%s", msg);
    PetscFunctionReturn(0);
  }
  WriteFile(name, "-o", "the table", WriteTable, t, msg, sizeof(msg));
  PetscCheck(!msg[0], PETSC_COMM_SELF, PETSC_ERR_FILE_WRITE, "%s", msg);
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixTableStream(ImmixTable t, const char name[])
{
  PetscMPIInt rank;

  PetscFunctionBegin;
  PetscCheck(!t->total && !t->inrow, PETSC_COMM_SELF, PETSC_ERR_ORDER, "ImmixTableStream before the first row");
  PetscCallMPI(MPI_Comm_rank(PETSC_COMM_WORLD, &rank));
  t->stream  = PETSC_TRUE;
  t->discard = rank ? PETSC_TRUE : PETSC_FALSE;
  PetscCall(PetscStrncpy(t->stream_name, name ? name : "", sizeof(t->stream_name)));
  PetscFunctionReturn(0);
}

/* the rows kept are written (a streamed table): their memory is reused */
static PetscErrorCode RowsOut(ImmixTable t)
{
  PetscFunctionBegin;
  if (!t->discard) {
    char msg[2 * PETSC_MAX_PATH_LEN + 128];
    Out *o = (Out *)t->out;
    int  err;
    if (!t->streaming) { /* the first time: open the output, the header */
      PetscCall(PetscNew(&o));
      OutOpen(o, t->stream_name, "-o", "the table", msg, sizeof(msg));
      if (msg[0]) {
        PetscCall(PetscFree(o));
        SETERRQ(PETSC_COMM_SELF, PETSC_ERR_FILE_WRITE, "%s", msg);
      }
      t->out       = o;
      t->streaming = PETSC_TRUE;
      err          = WriteHeader(t, o->fp);
    } else err = 0;
    if (!err) err = WriteRows(t, o->fp);
    if (err) {
      OutFailed(o, err, msg, sizeof(msg));
      SETERRQ(PETSC_COMM_SELF, PETSC_ERR_FILE_WRITE, "%s", msg); /* ImmixTableDestroy removes the temporary file */
    }
  }
  /* keep the first block of rows and the newest pool block, empty */
  for (PetscInt b = 1; b < t->nblocks; b++) PetscCall(PetscFree(t->rows[b]));
  t->nblocks = PetscMin(t->nblocks, 1);
  t->nrows   = 0;
  if (t->pool) {
    TablePool keep = t->pool, b = keep->next;
    while (b) {
      TablePool next = b->next;
      PetscCall(PetscFree(b));
      b = next;
    }
    keep->next = NULL;
    keep->used = 0;
  }
  PetscFunctionReturn(0);
}
