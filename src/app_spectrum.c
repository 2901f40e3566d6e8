/* placeholder: replaced by the spectrum module */
#include <immix/app.h>

PetscErrorCode ImmixCommandSpectrum(void)
{
  PetscFunctionBegin;
  SETERRQ(PETSC_COMM_SELF, PETSC_ERR_USER_INPUT, "command spectrum is not implemented yet");
}
