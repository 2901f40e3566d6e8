/* ImmixContext: caches shared by the computations of one thread (include/immix/context.h). */
#include <immix/context.h>

struct _p_ImmixContext {
  MPI_Comm comm;
  void    *cache[IMMIX_CACHE_NSLOTS];
  PetscErrorCode (*destroy[IMMIX_CACHE_NSLOTS])(void *);
  PetscErrorCode (*view[IMMIX_CACHE_NSLOTS])(void *, PetscViewer);
};

/*@
   ImmixContextCreate - the caches a computation shares (moment-engine tables, hard-sphere brackets), like SUNDIALS' SUNContext

   Not collective

   Input Parameter:
.  comm - the communicator (used by ImmixContextView())

   Output Parameter:
.  ctx - the context, empty; destroy it with ImmixContextDestroy()

   Notes:
   One per thread (or per program), handed to every mixture (ImmixMixtureSetContext()).  Two
   mixtures may share a context, two threads need two.  A NULL context is allowed
   everywhere: the engine then expands each moment anew (exact, only slower).

.seealso: ImmixContextDestroy(), ImmixMixtureSetContext(), ImmixContextView()
@*/
PetscErrorCode ImmixContextCreate(MPI_Comm comm, ImmixContext *ctx)
{
  PetscFunctionBegin;
  PetscCall(PetscNew(ctx));
  (*ctx)->comm = comm;
  PetscFunctionReturn(0);
}

/*@
   ImmixContextDestroy - frees the context and every cache stored in it (by the cache's destroy function)

   Not collective

   Input Parameter:
.  ctx - the context; NULL is a no-op

.seealso: ImmixContextCreate(), ImmixContextSetCache()
@*/
PetscErrorCode ImmixContextDestroy(ImmixContext *ctx)
{
  PetscFunctionBegin;
  if (!*ctx) PetscFunctionReturn(0);
  for (PetscInt k = 0; k < IMMIX_CACHE_NSLOTS; k++)
    if ((*ctx)->cache[k] && (*ctx)->destroy[k]) PetscCall((*ctx)->destroy[k]((*ctx)->cache[k]));
  PetscCall(PetscFree(*ctx));
  PetscFunctionReturn(0);
}

/*@
   ImmixContextView - prints the caches held (each by its own view function: the number of tables and their memory)

   Collective

   Input Parameters:
+  ctx - the context
-  v - an ASCII viewer (NULL: PETSC_VIEWER_STDOUT_ of the context's communicator)

.seealso: ImmixContextCreate()
@*/
PetscErrorCode ImmixContextView(ImmixContext ctx, PetscViewer v)
{
  PetscFunctionBegin;
  if (!v) v = PETSC_VIEWER_STDOUT_(ctx->comm);
  PetscCall(PetscViewerASCIIPrintf(v, "ImmixContext\n"));
  PetscCall(PetscViewerASCIIPushTab(v));
  for (PetscInt k = 0; k < IMMIX_CACHE_NSLOTS; k++)
    if (ctx->cache[k] && ctx->view[k]) PetscCall(ctx->view[k](ctx->cache[k], v));
  PetscCall(PetscViewerASCIIPopTab(v));
  PetscFunctionReturn(0);
}

/*@
   ImmixContextGetCache - the cache a layer keeps in a slot of the context

   Not collective

   Input Parameters:
+  ctx - the context (may be NULL)
-  k - the slot (IMMIX_CACHE_MOMENTS, IMMIX_CACHE_ERRORS, IMMIX_CACHE_HARD_SPHERES)

   Output Parameter:
.  cache - the cache (borrowed), NULL if none is stored or ctx is NULL

.seealso: ImmixContextSetCache()
@*/
PetscErrorCode ImmixContextGetCache(ImmixContext ctx, ImmixCacheSlot k, void **cache)
{
  PetscFunctionBegin;
  *cache = ctx ? ctx->cache[k] : NULL;
  PetscFunctionReturn(0);
}

/*@C
   ImmixContextSetCache - stores a layer's cache in a slot of the context

   Not collective

   Input Parameters:
+  ctx - the context
.  k - the slot
.  cache - the cache; the context owns it from now on
.  destroy - frees it at ImmixContextDestroy() (may be NULL)
-  view - prints it at ImmixContextView() (may be NULL)

   Notes:
   A cache already in the slot is replaced, not freed.

   Errors: PETSC_ERR_ARG_NULL for a NULL context.

.seealso: ImmixContextGetCache(), ImmixContextDestroy()
@*/
PetscErrorCode ImmixContextSetCache(ImmixContext ctx, ImmixCacheSlot k, void *cache, PetscErrorCode (*destroy)(void *), PetscErrorCode (*view)(void *, PetscViewer))
{
  PetscFunctionBegin;
  PetscCheck(ctx, PETSC_COMM_SELF, PETSC_ERR_ARG_NULL, "no context to store the cache in");
  ctx->cache[k]   = cache;
  ctx->destroy[k] = destroy;
  ctx->view[k]    = view;
  PetscFunctionReturn(0);
}
