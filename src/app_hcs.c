#include <immix/app.h>
PetscErrorCode ImmixCommandHCS(void)
{
  PetscFunctionBegin;
  SETERRQ(PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "command hcs is not implemented yet");
}
