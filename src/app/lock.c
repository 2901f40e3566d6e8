/*
   Set-up steps that fail collectively (immix dsmc, immix dsmc-spatial): every rank fails
   with the message of the lowest failing rank, printed once.  The checkpoint lock that used
   to live here is the library's (ImmixCheckpointLockAcquire, src/dsmc/checkpoint.c).
*/
#include "app.h"
#include <stdio.h>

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
