#ifndef IMMIX_DSMC_CHECKPOINT_H
#define IMMIX_DSMC_CHECKPOINT_H
/*
   The checkpoint engine of the DSMC runs (src/dsmc/checkpoint.c), one for the homogeneous
   (immix dsmc) and the spatial (immix dsmc-spatial) runs:

   - the file of rank k of a run on P > 1 ranks is FILE.k (ImmixCheckpointName);
   - the framing: magic[32], uint64 file length, payload, uint64 checksum
     (ImmixDSMCStreamWriteFramed), written to a new FILE.tmpXXXXXX beside FILE, fsync'd,
     renamed over FILE and the folder fsync'd (ImmixCheckpointWrite): a failure at any point
     leaves the last good checkpoint;
   - the read (ImmixCheckpointRead): magic, length and checksum are verified over the whole
     file before anything in it is believed, then the payload is parsed by the caller and
     must end exactly before the checksum;
   - the lock (ImmixCheckpointLockAcquire): an fcntl write lock on FILE.lock that keeps a
     second run off the file; the kernel drops it when the holder dies;
   - the signals (ImmixCheckpointSignalsInstall): SIGINT, SIGTERM and SIGHUP set a flag
     that the run polls to write a last checkpoint and its statistics so far.

   - the identity check of a binary option table (ImmixCheckpointFields*): the values of the
     options that change the results, stored (not a hash) and compared on restart, the first
     that differs refused by name; a signature of the table (names, types, lengths) tells
     another layout from this one.  The spatial run stores its parameters as text instead
     (ImmixCheckpointTextDiff finds the first line that differs).  The caller's parse
     function reads the identity first.
*/
#include <immix/dsmc.h>
#include <signal.h>

/* the texts of the messages of one checkpoint format */
typedef struct {
  char        magic[32]; /* names the format and its version                                   */
  const char *wprefix;   /* before every write message ("" or "dsmc-spatial: ")               */
  const char *rprefix;   /* before every read message ("option -restart: ", "dsmc-spatial: ") */
  const char *rfile;     /* before the file name in read messages ("" or "checkpoint ")        */
  const char *kind;      /* "not KIND checkpoint": "an immix dsmc", "a dsmc-spatial"           */
} ImmixCheckpointFormat;

typedef PetscErrorCode (*ImmixCheckpointParseFn)(void *ctx, ImmixDSMCStream *);

PetscErrorCode ImmixCheckpointName(const char base[], PetscMPIInt size, PetscMPIInt rank, char name[], size_t len);
PetscErrorCode ImmixCheckpointWrite(const ImmixCheckpointFormat *, const char name[], ImmixDSMCStreamBodyFn body, void *ctx);
PetscErrorCode ImmixCheckpointRead(const ImmixCheckpointFormat *, FILE *fp, const char name[], ImmixCheckpointParseFn parse, void *ctx);
int            ImmixCheckpointProbeRanks(const ImmixCheckpointFormat *, const char name[]);

/* one stored option: the name the user sets it by (the refusal names it), its type, its
   offset in the caller's structure, n > 1: an array of n elements.  The type's number is part
   of the signature: do not reorder. */
typedef enum { IMMIX_CKPT_INT, IMMIX_CKPT_REAL, IMMIX_CKPT_BOOL, IMMIX_CKPT_STR32 } ImmixCheckpointFieldType;
typedef struct {
  const char              *option;
  ImmixCheckpointFieldType type;
  size_t                   off;
  PetscInt                 n;
} ImmixCheckpointField;
PetscErrorCode ImmixCheckpointFieldsSignature(PetscInt nf, const ImmixCheckpointField f[], int64_t *sig);
PetscErrorCode ImmixCheckpointFieldsWrite(PetscInt nf, const ImmixCheckpointField f[], const void *base, ImmixDSMCStream *);
PetscErrorCode ImmixCheckpointFieldsCompare(const ImmixCheckpointFormat *, PetscInt nf, const ImmixCheckpointField f[], const void *base, ImmixDSMCStream *);
void           ImmixCheckpointTextDiff(const char a[], const char b[], char la[], char lb[], size_t len);

/* the lock on NAME.lock: refused in one line naming NAME, the holder's pid and the lock
   file when another live process holds it.  Release removes the file (a no-op when not
   held: fd = -1). */
typedef struct {
  int  fd; /* -1: not held */
  char name[PETSC_MAX_PATH_LEN + 16];
} ImmixCheckpointLock;
PetscErrorCode ImmixCheckpointLockAcquire(const char name[], ImmixCheckpointLock *);
void           ImmixCheckpointLockRelease(ImmixCheckpointLock *);

/* SIGINT, SIGTERM and SIGHUP (a closed terminal: as SIGTERM) set the flag of
   ImmixCheckpointSignalFlag; Restore puts the previous handlers back (a no-op when not
   installed).  The flag is the process's: signal handlers are process-wide. */
typedef struct _n_ImmixCheckpointSignals *ImmixCheckpointSignals;
PetscErrorCode         ImmixCheckpointSignalsInstall(ImmixCheckpointSignals *);
void                   ImmixCheckpointSignalsRestore(ImmixCheckpointSignals *);
volatile sig_atomic_t *ImmixCheckpointSignalFlag(void);
const char            *ImmixCheckpointSignalName(int sig);

#endif
