/*
   The checkpoint engine (src/dsmc/checkpoint.c) and the estimators (src/dsmc/estimators.c):
   a framed file written and read back; a flipped byte, a truncated file and another magic
   refused; the option-table identity refuses a changed value by name; the text identity finds
   the first differing line; the lock refuses a second holder; the fits recover known lines.
*/
#include <immix/dsmc_checkpoint.h>
#include <immix/dsmc_estimators.h>
#include <stddef.h>
#include <string.h>
#include <unistd.h>
#include "check.h"

typedef struct {
  PetscInt  n;
  PetscReal x[3];
  PetscBool flag;
  char      name[32];
} Opts;

static const ImmixCheckpointField fields[] = {
  {"-n", IMMIX_CKPT_INT, offsetof(Opts, n), 1},
  {"-x", IMMIX_CKPT_REAL, offsetof(Opts, x), 3},
  {"-flag", IMMIX_CKPT_BOOL, offsetof(Opts, flag), 1},
  {"-name", IMMIX_CKPT_STR32, offsetof(Opts, name), 1},
};
static const ImmixCheckpointFormat fmt = {"IMMIX-TEST-CHECKPOINT-1", "test: ", "test: ", "checkpoint ", "a test"};

typedef struct {
  Opts  *o;
  double payload[100];
} Ctx;

static PetscErrorCode Body(void *p, ImmixDSMCStream *st)
{
  Ctx *c = (Ctx *)p;

  PetscFunctionBegin;
  PetscCall(ImmixCheckpointFieldsWrite(4, fields, c->o, st));
  PetscCall(ImmixDSMCStreamWrite(st, c->payload, sizeof(c->payload)));
  PetscFunctionReturn(0);
}

static PetscErrorCode Parse(void *p, ImmixDSMCStream *st)
{
  Ctx *c = (Ctx *)p;

  PetscFunctionBegin;
  PetscCall(ImmixCheckpointFieldsCompare(&fmt, 4, fields, c->o, st));
  PetscCall(ImmixDSMCStreamRead(st, c->payload, sizeof(c->payload)));
  PetscFunctionReturn(0);
}

/* reads name with the options o into c: the error code (0: read) */
static PetscErrorCode TryRead(const char name[], Opts *o, Ctx *c, PetscErrorCode *ierr)
{
  FILE *fp = fopen(name, "rb");

  PetscFunctionBegin;
  c->o = o;
  PetscCall(PetscPushErrorHandler(PetscReturnErrorHandler, NULL));
  *ierr = fp ? ImmixCheckpointRead(&fmt, fp, name, Parse, c) : PETSC_ERR_FILE_OPEN;
  PetscCall(PetscPopErrorHandler());
  if (fp) fclose(fp);
  PetscFunctionReturn(0);
}

/* a copy of src with byte k xor-ed by x (x = 0, cut >= 0: truncated to cut bytes) */
static void Damage(const char src[], const char dst[], long k, int x, long cut)
{
  FILE         *a = fopen(src, "rb"), *b = fopen(dst, "wb");
  int           ch;
  long          i = 0;
  for (; (ch = fgetc(a)) != EOF && (cut < 0 || i < cut); i++) fputc(i == k ? ch ^ x : ch, b);
  fclose(a);
  fclose(b);
}

static PetscErrorCode TestFile(void)
{
  char           dir[] = "/tmp/immix-test-ckpt-XXXXXX", name[256], bad[256];
  Opts           o = {7, {0.1, 2.5, -3}, PETSC_TRUE, "taus2"}, o2 = o;
  Ctx            w, r;
  PetscErrorCode ierr;
  ImmixCheckpointLock l1 = {-1, ""};

  PetscFunctionBegin;
  PetscCheck(mkdtemp(dir), PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN, "mkdtemp failed");
  PetscCall(PetscSNPrintf(name, sizeof(name), "%s/ck", dir));
  PetscCall(PetscSNPrintf(bad, sizeof(bad), "%s/bad", dir));
  w.o = &o;
  for (int i = 0; i < 100; i++) w.payload[i] = 1.0 / (i + 1);
  PetscCall(ImmixCheckpointWrite(&fmt, name, Body, &w));
  PetscCall(TryRead(name, &o, &r, &ierr));
  CheckTrue("checkpoint: written and read back, payload bit for bit", !ierr && !memcmp(r.payload, w.payload, sizeof(w.payload)));
  CheckTrue("checkpoint: ImmixCheckpointProbeRanks reads the first int64 of the payload (-n = 7)", ImmixCheckpointProbeRanks(&fmt, name) == 7);
  o2.x[1] = 2.75;
  PetscCall(TryRead(name, &o2, &r, &ierr));
  CheckTrue("checkpoint: a changed option value (-x, value 2) is refused (PETSC_ERR_USER_INPUT)", ierr == PETSC_ERR_USER_INPUT);
  o2 = o;
  PetscCall(PetscStrncpy(o2.name, "mt19937", sizeof(o2.name)));
  PetscCall(TryRead(name, &o2, &r, &ierr));
  CheckTrue("checkpoint: a changed string option is refused", ierr == PETSC_ERR_USER_INPUT);
  Damage(name, bad, 200, 0x10, -1);
  PetscCall(TryRead(bad, &o, &r, &ierr));
  CheckTrue("checkpoint: one flipped bit in the payload is refused (checksum)", ierr == PETSC_ERR_USER_INPUT);
  Damage(name, bad, -1, 0, 300);
  PetscCall(TryRead(bad, &o, &r, &ierr));
  CheckTrue("checkpoint: a truncated file is refused", ierr == PETSC_ERR_USER_INPUT);
  Damage(name, bad, 3, 0x01, -1);
  PetscCall(TryRead(bad, &o, &r, &ierr));
  CheckTrue("checkpoint: another magic is refused and not probed", ierr == PETSC_ERR_USER_INPUT && ImmixCheckpointProbeRanks(&fmt, bad) == -1);
  {
    int64_t s1, s2;
    ImmixCheckpointField f2[4];
    PetscCall(PetscArraycpy(f2, fields, 4));
    f2[1].n = 2;
    PetscCall(ImmixCheckpointFieldsSignature(4, fields, &s1));
    PetscCall(ImmixCheckpointFieldsSignature(4, f2, &s2));
    CheckTrue("checkpoint: the signature of an option table changes with an array length", s1 != s2);
  }
  PetscCall(ImmixCheckpointLockAcquire(name, &l1));
  { /* the second holder's refusal needs another process: tests/cli_dsmc_spatial.sh */
    FILE *fp  = fopen(l1.name, "r");
    long  pid = 0;
    if (fp) {
      if (fscanf(fp, "%ld", &pid) != 1) pid = 0;
      fclose(fp);
    }
    CheckTrue("checkpoint lock: NAME.lock holds this process's pid", l1.fd >= 0 && pid == (long)getpid());
  }
  ImmixCheckpointLockRelease(&l1);
  CheckTrue("checkpoint lock: released, NAME.lock removed", l1.fd == -1 && access(l1.name, F_OK) != 0);
  unlink(name);
  unlink(bad);
  rmdir(dir);
  PetscFunctionReturn(0);
}

static PetscErrorCode TestText(void)
{
  char la[64], lb[64];

  PetscFunctionBegin;
  ImmixCheckpointTextDiff("a = 1\nb = 2\nc = 3\n", "a = 1\nb = 5\nc = 3\n", la, lb, sizeof(la));
  CheckTrue("checkpoint text identity: the first differing line (b = 2 vs b = 5)", !strcmp(la, "b = 2") && !strcmp(lb, "b = 5"));
  ImmixCheckpointTextDiff("a = 1\n", "a = 1\n", la, lb, sizeof(la));
  CheckTrue("checkpoint text identity: equal texts give empty lines", !la[0] && !lb[0]);
  ImmixCheckpointTextDiff("a = 1\n", "a = 1\nd = 4\n", la, lb, sizeof(la));
  CheckTrue("checkpoint text identity: a line only in the second text", !la[0] && !strcmp(lb, "d = 4"));
  PetscFunctionReturn(0);
}

static PetscErrorCode TestFits(void)
{
  double x[4] = {1e-3, 1e-2, 0.1, 1}, y[4], e[4], a, ae, chi, k2[3] = {0.01, 0.04, 0.09}, v[3], ve[3] = {0.1, 0.1, 0.1}, v0, v0e, c, c2;

  PetscFunctionBegin;
  for (int i = 0; i < 4; i++) y[i] = 2.0 * pow(x[i], -0.3), e[i] = 0.01 * y[i];
  PetscCall(ImmixDSMCPowerLawFit(4, x, y, e, &a, &ae, &chi));
  CheckClose("power-law fit: y = 2 x^(-0.3) exactly: a = 0.3 (weighted)", a, 0.3, 1e-12, 0);
  CheckClose("power-law fit: chi2/dof of an exact power law is 0", chi, 0, 0, 1e-20);
  PetscCall(ImmixDSMCPowerLawFit(4, x, y, NULL, &a, &ae, &chi));
  CheckClose("power-law fit: a = 0.3 (unweighted)", a, 0.3, 1e-12, 0);
  for (int i = 0; i < 3; i++) v[i] = 1.5 - 4 * k2[i];
  PetscCall(ImmixDSMCExtrapolateK0(3, k2, v, ve, &v0, &v0e, &c, &c2));
  CheckClose("k -> 0 extrapolation: v = 1.5 - 4 k^2: v0 = 1.5", v0, 1.5, 1e-12, 0);
  CheckClose("k -> 0 extrapolation: slope -4", c, -4, 1e-10, 0);
  /* two points of error 0.1 at k2 = 0.01, 0.04: v0 = (4 v(0.01) - v(0.04))/3, sd = 0.1 sqrt(17)/3 */
  PetscCall(ImmixDSMCExtrapolateK0(2, k2, v, ve, &v0, &v0e, &c, &c2));
  CheckClose("k -> 0 extrapolation: the error of v0 from two points, 0.1 sqrt(17)/3", v0e, 0.1 * sqrt(17.0) / 3, 1e-12, 0);
  PetscFunctionReturn(0);
}

int main(int argc, char **argv)
{
  PetscCall(PetscInitialize(&argc, &argv, NULL, NULL));
  PetscCall(TestFile());
  PetscCall(TestText());
  PetscCall(TestFits());
  {
    int rc = CheckSummary("test_checkpoint");
    PetscCall(PetscFinalize());
    return rc;
  }
}
