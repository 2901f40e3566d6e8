/* placeholder: replaced by the transport module */
#include <immix/app.h>

PetscErrorCode ImmixCommandTransport(void)
{
  PetscFunctionBegin;
  SETERRQ(PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "command transport is not implemented yet");
}
