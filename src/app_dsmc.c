/* placeholder: replaced by the dsmc module */
#include <immix/app.h>

PetscErrorCode ImmixCommandDSMC(void)
{
  PetscFunctionBegin;
  SETERRQ(PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "command dsmc is not implemented yet");
}
