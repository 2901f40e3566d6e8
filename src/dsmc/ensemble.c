/*
   The ensemble of replicas of the homogeneous DSMC over MPI ranks (include/immix/dsmc_ensemble.h):
   the exact reduction of the per-task records and the gathering of the replicas with data of
   one state point for ImmixDSMCStatistics.  Moved from the program (src/app/cmd_dsmc.c).
*/
#include <immix/dsmc_ensemble.h>

/*@
   ImmixDSMCEnsembleReduce - sums the per-task records of every rank (each slot has one owner: the sums are exact)

   Collective

   Input Parameters:
+  comm - the communicator of the run
.  ntasks - the number of tasks (replicas x state points)
.  rsize - the doubles of a result record (ImmixDSMCResultSize())
-  interrupted - whether this rank was interrupted

   Input/Output Parameters:
+  res - ntasks records, this rank's slots filled, the others 0; on return every slot
.  coll, secs - collisions and seconds per task, likewise
-  status - 0 not started, 1 running, 2 done per task, likewise

   Output Parameter:
.  any_interrupted - 1 when any rank was interrupted

.seealso: ImmixDSMCEnsembleGather(), ImmixDSMCReplicaSeed()
@*/
PetscErrorCode ImmixDSMCEnsembleReduce(MPI_Comm comm, PetscInt ntasks, PetscInt rsize, double res[], double coll[], double secs[], PetscInt status[], PetscBool interrupted, PetscInt *any_interrupted)
{
  const PetscInt n = ntasks;

  PetscFunctionBegin;
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, res, (PetscMPIInt)((size_t)n * rsize), MPI_DOUBLE, MPI_SUM, comm));
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, coll, (PetscMPIInt)n, MPI_DOUBLE, MPI_SUM, comm));
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, secs, (PetscMPIInt)n, MPI_DOUBLE, MPI_SUM, comm));
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, status, (PetscMPIInt)n, MPIU_INT, MPI_SUM, comm));
  *any_interrupted = interrupted ? 1 : 0;
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, any_interrupted, 1, MPIU_INT, MPI_MAX, comm));
  PetscFunctionReturn(0);
}

/*@
   ImmixDSMCEnsembleGather - copies the records of the replicas of one state point that have data

   Not collective

   Input Parameters:
+  par - the parameters of the point (its nblocks)
.  R - replicas per point
.  rsize - the doubles of a record (ImmixDSMCResultSize())
.  p - the state point
.  res - the records of every task (after ImmixDSMCEnsembleReduce())
-  status - the status of every task

   Output Parameters:
+  pres - the records with data, contiguous (room for R records), for ImmixDSMCStatistics()
.  nr - their number
-  npartial - how many of them are of replicas not finished (interrupted)

   Notes:
   A replica has data when it has started and any of its blocks has impurity samples.

.seealso: ImmixDSMCStatistics(), ImmixDSMCEnsembleReduce()
@*/
PetscErrorCode ImmixDSMCEnsembleGather(const ImmixDSMCParams *par, PetscInt R, PetscInt rsize, PetscInt p, const double res[], const PetscInt status[], double pres[], PetscInt *nr, PetscInt *npartial)
{
  PetscFunctionBegin;
  *nr = *npartial = 0;
  for (PetscInt r = 0; r < R; r++) {
    const PetscInt t    = p * R + r;
    double         nimp = 0;
    if (status[t] < 1) continue;
    for (PetscInt b = 0; b < par->nblocks; b++) nimp += res[(size_t)t * rsize + (size_t)b * (rsize / par->nblocks) + IMMIX_DSMC_M_NIMP];
    if (nimp > 0) {
      PetscCall(PetscArraycpy(pres + (size_t)*nr * rsize, res + (size_t)t * rsize, rsize));
      (*nr)++;
      if (status[t] != 2) (*npartial)++;
    }
  }
  PetscFunctionReturn(0);
}
