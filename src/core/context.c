/* ImmixContext: caches shared by the computations of one thread (include/immix/context.h). */
#include <immix/context.h>

struct _p_ImmixContext {
  MPI_Comm comm;
  void    *cache[IMMIX_CACHE_NSLOTS];
  PetscErrorCode (*destroy[IMMIX_CACHE_NSLOTS])(void *);
  PetscErrorCode (*view[IMMIX_CACHE_NSLOTS])(void *, PetscViewer);
};

PetscErrorCode ImmixContextCreate(MPI_Comm comm, ImmixContext *ctx)
{
  PetscFunctionBegin;
  PetscCall(PetscNew(ctx));
  (*ctx)->comm = comm;
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixContextDestroy(ImmixContext *ctx)
{
  PetscFunctionBegin;
  if (!*ctx) PetscFunctionReturn(0);
  for (PetscInt k = 0; k < IMMIX_CACHE_NSLOTS; k++)
    if ((*ctx)->cache[k] && (*ctx)->destroy[k]) PetscCall((*ctx)->destroy[k]((*ctx)->cache[k]));
  PetscCall(PetscFree(*ctx));
  PetscFunctionReturn(0);
}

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

PetscErrorCode ImmixContextGetCache(ImmixContext ctx, ImmixCacheSlot k, void **cache)
{
  PetscFunctionBegin;
  *cache = ctx ? ctx->cache[k] : NULL;
  PetscFunctionReturn(0);
}

PetscErrorCode ImmixContextSetCache(ImmixContext ctx, ImmixCacheSlot k, void *cache, PetscErrorCode (*destroy)(void *), PetscErrorCode (*view)(void *, PetscViewer))
{
  PetscFunctionBegin;
  PetscCheck(ctx, PETSC_COMM_SELF, PETSC_ERR_ARG_NULL, "no context to store the cache in");
  ctx->cache[k]   = cache;
  ctx->destroy[k] = destroy;
  ctx->view[k]    = view;
  PetscFunctionReturn(0);
}
