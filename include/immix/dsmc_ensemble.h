#ifndef IMMIX_DSMC_ENSEMBLE_H
#define IMMIX_DSMC_ENSEMBLE_H
/*
   The ensemble of independent replicas of the homogeneous DSMC over MPI ranks
   (src/dsmc/ensemble.c).  Work units ("tasks"): task t = p R + r is replica r of state point
   p; rank t % size runs it, with the seed ImmixDSMCReplicaSeed(seed, t), so the statistics do
   not depend on the number of ranks.  Each result slot has a single owner, so the sums over
   the ranks are exact.
*/
#include <immix/dsmc.h>

PetscErrorCode ImmixDSMCEnsembleReduce(MPI_Comm, PetscInt ntasks, PetscInt rsize, double res[], double coll[], double secs[], PetscInt status[], PetscBool interrupted, PetscInt *any_interrupted);
PetscErrorCode ImmixDSMCEnsembleGather(const ImmixDSMCParams *, PetscInt R, PetscInt rsize, PetscInt p, const double res[], const PetscInt status[], double pres[], PetscInt *nr, PetscInt *npartial);

#endif
