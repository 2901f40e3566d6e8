#ifndef IMMIX_TABLE_H
#define IMMIX_TABLE_H
/*
   TSV output tables.  Format: comment lines beginning with '#' (parameters, units,
   warnings), one header line of column names, then one line per row.  Reals are
   written with 12 significant digits; +-inf is written "inf"/"-inf".  A NaN is refused
   (an error): modules must flag a quantity that does not exist instead of printing it.
   Rows are buffered and written only by ImmixTableWrite(), so an error never leaves a
   partial table (a streamed table, ImmixTableStream: a partial file never replaces the old
   one; on standard output the rows so far end with an "# INCOMPLETE" line).
*/
#include <petscsys.h>
#include <stdio.h>

typedef struct _p_ImmixTable *ImmixTable;

PetscErrorCode ImmixTableCreate(ImmixTable *);
PetscErrorCode ImmixTableDestroy(ImmixTable *);
PetscErrorCode ImmixTableAddComment(ImmixTable, const char fmt[], ...);
/* the unit system named in the column header line (default "n = T = m2 = nu = 1, so p = 1",
   the binary IMM's) */
PetscErrorCode ImmixTableSetUnits(ImmixTable, const char units[]);
/* declare a column; unit text goes into the header comments ("# name: unit") */
PetscErrorCode ImmixTableAddColumn(ImmixTable, const char name[], const char unit[]);
PetscErrorCode ImmixTableBeginRow(ImmixTable);
PetscErrorCode ImmixTableSetReal(ImmixTable, const char name[], PetscReal);
PetscErrorCode ImmixTableSetInt(ImmixTable, const char name[], PetscInt);
PetscErrorCode ImmixTableSetString(ImmixTable, const char name[], const char value[]);
PetscErrorCode ImmixTableEndRow(ImmixTable);
PetscErrorCode ImmixTableGetNumRows(ImmixTable, PetscInt *);
/* The one table writer of every command: to file name, or to stdout when name is NULL or
   empty or "-" (rank 0 writes; other ranks return at once).  Every write, the flush and
   the close are checked: a failure is an error (PETSC_ERR_FILE_WRITE, one line naming the
   file and the reason).  A regular file is written to a new NAME.tmpXXXXXX in the same folder
   (ImmixTempCreate: never through a planted link, NAME up to NAME_MAX bytes; removed on
   SIGINT/SIGTERM/SIGHUP) and renamed over NAME (symbolic links at NAME followed, the old
   file's mode kept; a read-only NAME refused, not replaced), so a full
   disk leaves the old file or none, never part of a table; a device or pipe (/dev/null,
   /dev/stdout) is written in place. */
PetscErrorCode ImmixTableWrite(ImmixTable, const char name[]);
/* Before the first row: the table will be written to name (as ImmixTableWrite, which must
   follow with the same name) and, past a few thousand rows, streamed: the header and every
   row go out as the row ends, so that memory does not grow with the number of rows.  A file
   is still written to a temporary file renamed at ImmixTableWrite (an error, then
   ImmixTableDestroy, removes it: no partial file); standard output then carries the rows so
   far and a last "# INCOMPLETE" line.  Comments added after streaming began follow the rows. */
PetscErrorCode ImmixTableStream(ImmixTable, const char name[]);
/* The same safe write for any file (called on the writing rank only): write(fp, ctx)
   returns 0 or an errno; opt and what ("the curves") name the file in the one-line error.  A read-only regular
   file is refused, not replaced. */
PetscErrorCode ImmixWriteFileSafely(const char name[], const char opt[], const char what[], int (*write)(FILE *, void *), void *ctx);

#endif
