/* TSV tables with unit comments, buffered so that no partial table is ever written. */
#include "table.h"
#include <stdarg.h>
#include <string.h>

#define NUM_LEN 32 /* enough for "%.12g" */

struct _p_ImmixTable {
  PetscInt ncomments, maxcomments;
  char   **comments;
  PetscInt ncols, maxcols;
  char   **names, **units;
  PetscInt nrows, maxrows;
  char   **cells;   /* nrows x ncols strings (NULL: empty cell, written "-") */
  PetscBool inrow;
};

PetscErrorCode ImmixTableCreate(ImmixTable *t)
{
  PetscFunctionBegin;
  PetscCall(PetscNew(t));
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
  for (size_t i = 0; i < (size_t)(*t)->nrows * (*t)->ncols; i++) PetscCall(PetscFree((*t)->cells[i]));
  PetscCall(PetscFree((*t)->comments));
  PetscCall(PetscFree((*t)->names));
  PetscCall(PetscFree((*t)->units));
  PetscCall(PetscFree((*t)->cells));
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
  if (t->nrows >= t->maxrows) {
    t->maxrows = PetscMax(64, 2 * t->maxrows);
    PetscCall(PetscRealloc(sizeof(char *) * (size_t)t->maxrows * t->ncols, &t->cells));
  }
  for (PetscInt c = 0; c < t->ncols; c++) t->cells[(size_t)t->nrows * t->ncols + c] = NULL;
  t->inrow = PETSC_TRUE;
  PetscFunctionReturn(0);
}

static PetscErrorCode CellFor(ImmixTable t, const char name[], char ***cell)
{
  PetscBool match;

  PetscFunctionBegin;
  PetscCheck(t->inrow, PETSC_COMM_SELF, PETSC_ERR_ORDER, "No row begun");
  for (PetscInt c = 0; c < t->ncols; c++) {
    PetscCall(PetscStrcmp(t->names[c], name, &match));
    if (match) {
      *cell = &t->cells[(size_t)t->nrows * t->ncols + c];
      PetscCall(PetscFree(**cell));
      PetscFunctionReturn(0);
    }
  }
  SETERRQ(PETSC_COMM_SELF, PETSC_ERR_ARG_WRONG, "Table has no column %s", name);
}

PetscErrorCode ImmixTableSetReal(ImmixTable t, const char name[], PetscReal v)
{
  char buf[NUM_LEN];

  PetscFunctionBegin;
  PetscCheck(!PetscIsNanReal(v), PETSC_COMM_SELF, PETSC_ERR_FP, "Column %s received NaN: refusing to print a meaningless number", name);
  if (PetscIsInfReal(v)) PetscCall(PetscStrcpy(buf, v > 0 ? "inf" : "-inf"));
  else snprintf(buf, sizeof(buf), "%.12g", v == 0 ? 0.0 : (double)v); /* no "-0"; C formatting: PETSc's adds a '.' to integers */
  PetscCall(ImmixTableSetString(t, name, buf));
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixTableSetInt(ImmixTable t, const char name[], PetscInt v)
{
  char buf[NUM_LEN];

  PetscFunctionBegin;
  PetscCall(PetscSNPrintf(buf, sizeof(buf), "%" PetscInt_FMT, v));
  PetscCall(ImmixTableSetString(t, name, buf));
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixTableSetString(ImmixTable t, const char name[], const char v[])
{
  char **cell = NULL;

  PetscFunctionBegin;
  PetscCall(CellFor(t, name, &cell));
  PetscCall(PetscStrallocpy(v, cell));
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

PetscErrorCode ImmixTableWrite(ImmixTable t, const char name[])
{
  FILE       *fp = stdout;
  PetscMPIInt rank;
  PetscBool   tostdout = (!name || !name[0] || !strcmp(name, "-")) ? PETSC_TRUE : PETSC_FALSE;

  PetscFunctionBegin;
  PetscCallMPI(MPI_Comm_rank(PETSC_COMM_WORLD, &rank));
  if (rank) PetscFunctionReturn(0);
  if (!tostdout) {
    fp = fopen(name, "w");
    PetscCheck(fp, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "option -o: cannot open %s for writing", name);
  }
  for (PetscInt i = 0; i < t->ncomments; i++) fprintf(fp, "# %s\n", t->comments[i]);
  fprintf(fp, "# columns (units n = T = m2 = nu = 1, so p = 1, unless stated):\n");
  for (PetscInt c = 0; c < t->ncols; c++) fprintf(fp, "#   %-14s %s\n", t->names[c], t->units[c]);
  for (PetscInt c = 0; c < t->ncols; c++) fprintf(fp, "%s%s", c ? "\t" : "", t->names[c]);
  fprintf(fp, "\n");
  for (PetscInt r = 0; r < t->nrows; r++) {
    for (PetscInt c = 0; c < t->ncols; c++) {
      const char *cell = t->cells[(size_t)r * t->ncols + c];
      fprintf(fp, "%s%s", c ? "\t" : "", cell ? cell : "-");
    }
    fprintf(fp, "\n");
  }
  if (!tostdout) fclose(fp);
  else fflush(fp);
  PetscFunctionReturn(0);
}
