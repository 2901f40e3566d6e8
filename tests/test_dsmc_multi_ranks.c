/*
   The s-species DSMC's replicas over MPI ranks (ImmixDSMCMultiParams.comm): replica r runs on
   rank r mod size with seed + r, so the statistics over PETSC_COMM_WORLD equal, bit for bit,
   those of one rank running every replica (PETSC_COMM_SELF), for the Maxwell and the
   hard-sphere kernels.  Meaningful on more than one rank: tests/cli_dsmc_multi_mpi.sh runs it
   under mpiexec -n 2 (and 3: replicas not a multiple of the ranks); on one rank it checks the
   same identity trivially.
*/
#include <immix/dsmc_multi.h>
#include <string.h>
#include "check.h"

static PetscErrorCode Compare(const char *label, ImmixDSMCKernel kernel)
{
  const PetscReal      m[3] = {1, 2, 5}, x[3] = {0.2, 0.3, 0.5}, a[6] = {0.9, 0.8, 0.7, 0.85, 0.75, 0.6};
  ImmixMixture         mix;
  ImmixDSMCMultiParams par;
  ImmixDSMCMultiStats  one, all;
  PetscMPIInt          size;
  char                 name[256];
  PetscInt             nbad = 0;

  PetscFunctionBegin;
  PetscCall(MPI_Comm_size(PETSC_COMM_WORLD, &size));
  PetscCall(ImmixMixtureSetSpecies(&mix, 3, 3, m, x, a));
  PetscCall(ImmixDSMCMultiParamsSetDefaults(&par));
  par.N = 3000, par.replicas = 5, par.tau_equil = 5, par.tau_sample = 10, par.seed = 77, par.kernel = kernel;
  if (kernel == IMMIX_DSMC_KERNEL_HARD_SPHERES) par.msd_window = 2;
  par.comm = PETSC_COMM_SELF;
  PetscCall(ImmixDSMCMultiRun(&mix, &par, &one));
  par.comm = PETSC_COMM_WORLD;
  PetscCall(ImmixDSMCMultiRun(&mix, &par, &all));
  for (PetscInt k = 0; k < 3; k++) {
    nbad += one.T[k] != all.T[k] || one.T_err[k] != all.T_err[k] || one.Lambda4[k] != all.Lambda4[k] || one.Lambda4_err[k] != all.Lambda4_err[k];
    nbad += one.a2[k] != all.a2[k] || one.a2_err[k] != all.a2_err[k] || one.D[k] != all.D[k] || one.D_err[k] != all.D_err[k];
  }
  nbad += one.lambda != all.lambda || one.lambda_err != all.lambda_err || one.rate != all.rate || one.rate_err != all.rate_err;
  nbad += one.candidates != all.candidates || one.accepted != all.accepted || one.exceeded != all.exceeded || one.majorant_raised != all.majorant_raised;
  PetscCall(PetscSNPrintf(name, sizeof(name), "%s: 5 replicas on %d rank(s) = on one rank, bit for bit (T_k, Lambda4_k, a2_k, D_k, lambda, rate with errors; collision counts)", label, (int)size));
  CheckTrue(name, nbad == 0 && one.nrep == 5 && all.nrep == 5);
  PetscFunctionReturn(0);
}

int main(int argc, char **argv)
{
  PetscFunctionBeginUser;
  PetscCall(PetscInitialize(&argc, &argv, NULL, NULL));
  PetscCall(Compare("maxwell kernel", IMMIX_DSMC_KERNEL_MAXWELL));
  PetscCall(Compare("hard-sphere kernel with MSD", IMMIX_DSMC_KERNEL_HARD_SPHERES));
  PetscCall(PetscFinalize());
  return CheckSummary("test_dsmc_multi_ranks");
}
