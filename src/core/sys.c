/* ImmixInitialize / ImmixFinalize (include/immix/sys.h). */
#include <immix.h>
#include <slepcsys.h>
#include <gsl/gsl_errno.h>

#define IMMIX_STR2(x) #x
#define IMMIX_STR(x)  IMMIX_STR2(x)

PetscErrorCode ImmixInitialize(int *argc, char ***argv, const char file[], const char help[])
{
  PetscBool slepc;

  PetscFunctionBegin;
  /* GSL: return error codes (every GSL call in immix checks its status) */
  gsl_set_error_handler_off();
  PetscCall(SlepcInitialized(&slepc));
  if (!slepc) PetscCall(SlepcInitialize(argc, argv, file, help));
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixFinalize(void)
{
  PetscFunctionBegin;
  PetscCall(SlepcFinalize());
  PetscFunctionReturn(0);
}

const char *ImmixVersion(void)
{
  return IMMIX_STR(IMMIX_VERSION_MAJOR) "." IMMIX_STR(IMMIX_VERSION_MINOR) "." IMMIX_STR(IMMIX_VERSION_PATCH);
}
