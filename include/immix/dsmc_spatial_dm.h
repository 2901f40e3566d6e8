#ifndef IMMIX_DSMC_SPATIAL_DM_H
#define IMMIX_DSMC_SPATIAL_DM_H
/*
   The spatially resolved DSMC (include/immix/dsmc_spatial.h) with the box decomposed over
   the ranks of a communicator (docs/dsmc_spatial.md sect. 9): the z-cells are a periodic
   1-D DMDA (each rank owns a contiguous range of cells and their smoothed temperatures), the
   particles live in a DMSwarm (fields z, u[d], dz, cz, species and DMSwarm's pid) and move
   to the rank owning their new cell after each streaming step (a neighbour exchange, or
   DMSwarmMigrate: ImmixDSMCSpatialMigrate).  Collisions
   are the cell kernel of the single-rank gas, on each cell's particles sorted by id, with
   random numbers from one counter-based stream per (seed, cell, step); global sums are
   per-cell partial sums added on rank 0 in cell order.  Results are therefore identical,
   to the last bit, for any number of ranks; they differ from the single-rank gas's (other
   random streams, the same algorithm).
*/
#include <immix/dsmc_spatial.h>

typedef struct _p_ImmixDSMCSpatialSwarm *ImmixDSMCSpatialSwarm;
/* how particles change rank: neighbour = one message to each neighbouring rank, the swarm
   resized once (falls back to DMSwarmMigrate in a step where a particle goes further);
   dmswarm = DMSwarmMigrate with the DMSwarm_rank field (sect. 9 measures both) */
typedef enum { IMMIX_DSMCS_MIGRATE_NEIGHBOUR, IMMIX_DSMCS_MIGRATE_DMSWARM } ImmixDSMCSpatialMigrate;
extern const char *const ImmixDSMCSpatialMigrates[];

typedef struct {
  PetscMPIInt size;            /* ranks                                                      */
  PetscInt    cells_min, cells_max;   /* cells per rank                                   */
  double      steps;           /* streaming steps counted                                    */
  double      sent;            /* particles sent to another rank, summed over steps and ranks */
  double      bytes_per_point; /* bytes of one particle in DMSwarm's packed migration buffer  */
  double      bytes_fields;    /* bytes of one particle in the swarm's fields (all of them)   */
  double      seconds_migrate; /* wall time in DMSwarmMigrate (rank 0)                        */
  double      seconds_reduce;  /* wall time in the per-cell reductions of the steps (rank 0)  */
  double      bytes_reduce;    /* bytes rank 0 sent into the per-cell gathers                 */
  double      seconds;         /* wall time of the steps (rank 0)                             */
} ImmixDSMCSpatialSwarmStats;

PetscErrorCode ImmixDSMCSpatialSwarmCreate(MPI_Comm, const ImmixMixture *, const ImmixDSMCSpatialParams *, ImmixDSMCSpatialMigrate, unsigned long seed, ImmixDSMCSpatialSwarm *);
PetscErrorCode ImmixDSMCSpatialSwarmDestroy(ImmixDSMCSpatialSwarm *);
/* free streaming over h (SD.1), then migration to the owners of the new cells and the sort
   into cells by particle id */
PetscErrorCode ImmixDSMCSpatialSwarmStream(ImmixDSMCSpatialSwarm, PetscReal h, PetscReal lambda);
/* cell temperatures and collisions of one step (SD.2-SD.3); *ncoll: pairs, all ranks */
PetscErrorCode ImmixDSMCSpatialSwarmCollide(ImmixDSMCSpatialSwarm, PetscReal h, PetscReal *ncoll);
/* remove the total momentum and rescale to T = 1; returns T before */
PetscErrorCode ImmixDSMCSpatialSwarmRescale(ImmixDSMCSpatialSwarm, PetscReal *T);
/* global totals as ImmixDSMCSpatialGasTotals, the same on every rank and for any layout */
PetscErrorCode ImmixDSMCSpatialSwarmTotals(ImmixDSMCSpatialSwarm, PetscReal *M, PetscReal P[], PetscReal *E, PetscReal *Elost);
PetscErrorCode ImmixDSMCSpatialSwarmImposeWave(ImmixDSMCSpatialSwarm);
/* particles on this rank and whether each lies in a cell this rank owns */
PetscErrorCode ImmixDSMCSpatialSwarmLocalCheck(ImmixDSMCSpatialSwarm, PetscInt *nlocal, PetscBool *owned);
PetscErrorCode ImmixDSMCSpatialSwarmGetStats(ImmixDSMCSpatialSwarm, ImmixDSMCSpatialSwarmStats *);

/* as ImmixDSMCSpatialRun, every replica on the whole communicator, one after the other;
   stats (may be NULL) of the last replica */
PetscErrorCode ImmixDSMCSpatialRunDecomposed(MPI_Comm, const ImmixMixture *, const ImmixDSMCSpatialParams *, ImmixDSMCSpatialMigrate, ImmixDSMCSpatialData *, ImmixDSMCSpatialSwarmStats *);

#endif
