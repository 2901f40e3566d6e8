/*
   Checks of the command line and of every -options_file, made before PetscInitialize.

   PETSc parses both inside PetscInitialize and reports a bad options file with a
   traceback (exit 62/83), while words that are not options ("foo", "-μ 2") are skipped
   silently.  Here every argument must be an option -name (ASCII letters, digits, _) or
   the value right after one; an options file must be a readable regular text file of
   lines "-name [value]" and # comments.  An option given more than once (on the command
   line, in files, or both) is worth one warning line: the last one wins.
*/
#include "app.h"
#include <ctype.h>
#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>

#define MAX_FILE_BYTES (1 << 20)
#define MAX_OPTIONS    480 /* distinct option names (PETSc 3.18 holds 512, some of its own) */
#define MAX_SHOW       40 /* characters of a bad token shown in a message */

typedef struct {
  char *name, *value, *where;
} Occurrence;

typedef struct {
  Occurrence *occ;
  int         n, max;
} Scan;

static int Fail(const char fmt[], ...)
{
  va_list ap;
  fprintf(stderr, "immix: error: ");
  va_start(ap, fmt);
  vfprintf(stderr, fmt, ap);
  va_end(ap);
  fprintf(stderr, "\n");
  return 1;
}

static char *Dup(const char *s, size_t n)
{
  char *d = malloc(n + 1);
  if (d) {
    memcpy(d, s, n);
    d[n] = 0;
  }
  return d;
}

/* PETSc's rule (PetscOptionsValidKey): "-x..." or "--x..." with x a letter, and not a number like -inf */
static int IsKey(const char *s)
{
  const char *k = s;
  char       *p;
  if (!s || s[0] != '-') return 0;
  if (k[1] == '-') k++;
  if (!isalpha((unsigned char)k[1])) return 0;
  (void)strtod(k, &p);
  if (p != k && !(*p == '_' || isalnum((unsigned char)*p))) return 0;
  return 1;
}

/* the name after the dash(es) is ASCII letters, digits and _ */
static int NameIsValid(const char *s)
{
  const char *k = s + (s[1] == '-' ? 2 : 1);
  if (!*k) return 0;
  for (; *k; k++)
    if (!(isalnum((unsigned char)*k) || *k == '_')) return 0;
  return 1;
}

/* an argument that was meant as an option name but is not a valid one ("-μ", "-mu=2") */
static int LooksLikeName(const char *s)
{
  const char *k;
  if (!s || s[0] != '-') return 0;
  k = s + (s[1] == '-' ? 2 : 1);
  if (!*k) return 0;
  if (IsKey(s)) return 1;
  return !(isdigit((unsigned char)*k) || *k == '.' || *k == '+' || *k == '-' || !strncasecmp(k, "inf", 3) || !strncasecmp(k, "nan", 3));
}

/* the token, shortened, for a message */
static const char *Show(const char *s, char buf[], size_t len)
{
  size_t n = strlen(s);
  if (n <= MAX_SHOW) snprintf(buf, len, "%s", s);
  else snprintf(buf, len, "%.*s...", MAX_SHOW, s);
  return buf;
}

static int BadName(const char *tok, const char *where)
{
  char b[MAX_SHOW + 8];
  return Fail("%s'%s' is not a valid option name: names are a dash and ASCII letters, digits and _ (give the value after a space: -name value)", where, Show(tok, b, sizeof(b)));
}

static int Record(Scan *s, const char *name, const char *value, const char *where)
{
  if (s->n == s->max) {
    int         max = s->max ? 2 * s->max : 64;
    Occurrence *o   = realloc(s->occ, sizeof(*o) * max);
    if (!o) return Fail("out of memory while reading the options");
    s->occ = o;
    s->max = max;
  }
  s->occ[s->n].name  = Dup(name, strlen(name));
  s->occ[s->n].value = value ? Dup(value, strlen(value)) : NULL;
  s->occ[s->n].where = Dup(where, strlen(where));
  if (!s->occ[s->n].name || !s->occ[s->n].where) return Fail("out of memory while reading the options");
  s->n++;
  return 0;
}

/* valid UTF-8 text without control characters other than tab, CR, LF; returns the offset of the first bad byte or -1 */
static long NotText(const unsigned char *b, long n)
{
  for (long i = 0; i < n;) {
    unsigned char c = b[i];
    int           extra;
    if (c < 0x80) {
      if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7f) return i;
      i++;
      continue;
    }
    if (c >= 0xc2 && c <= 0xdf) extra = 1;
    else if (c >= 0xe0 && c <= 0xef) extra = 2;
    else if (c >= 0xf0 && c <= 0xf4) extra = 3;
    else return i;
    for (int k = 1; k <= extra; k++)
      if (i + k >= n || (b[i + k] & 0xc0) != 0x80) return i;
    i += extra + 1;
  }
  return -1;
}

/* splits a line (comment removed) into at most 4 tokens; "..." groups a value with blanks */
static int Tokens(char *line, char *tok[], int max)
{
  int   n = 0;
  char *p = line;
  while (*p) {
    while (*p == ' ' || *p == '\t' || *p == '\r') p++;
    if (!*p) break;
    if (n == max) return n + 1;
    if (*p == '"') {
      tok[n++] = ++p;
      while (*p && *p != '"') p++;
    } else {
      tok[n++] = p;
      while (*p && *p != ' ' && *p != '\t' && *p != '\r') p++;
    }
    if (*p) *p++ = 0;
  }
  return n;
}

static int CheckFile(Scan *s, const char *file)
{
  struct stat st;
  FILE       *fp;
  char       *buf, *line, where[4200];
  long        n, bad, lineno = 0;
  char        b[MAX_SHOW + 8];

  if (!file) return Fail("option -options_file needs a file name");
  if (stat(file, &st)) return Fail("option -options_file: cannot read %s: %s", file, strerror(errno));
  if (S_ISDIR(st.st_mode)) return Fail("option -options_file: %s is a directory, not an options file", file);
  if (!S_ISREG(st.st_mode)) return Fail("option -options_file: %s is not a regular file", file);
  if (st.st_size > MAX_FILE_BYTES) return Fail("option -options_file: %s has %lld bytes; an options file may have at most %d", file, (long long)st.st_size, MAX_FILE_BYTES);
  fp = fopen(file, "rb");
  if (!fp) return Fail("option -options_file: cannot read %s: %s", file, strerror(errno));
  buf = malloc((size_t)st.st_size + 1);
  if (!buf) {
    fclose(fp);
    return Fail("out of memory reading %s", file);
  }
  n = (long)fread(buf, 1, (size_t)st.st_size, fp);
  if (ferror(fp)) {
    int e = errno;
    fclose(fp);
    free(buf);
    return Fail("option -options_file: cannot read %s: %s", file, strerror(e));
  }
  fclose(fp);
  buf[n] = 0;
  bad    = NotText((const unsigned char *)buf, n);
  if (bad >= 0) {
    unsigned char c = (unsigned char)buf[bad];
    for (long i = 0; i < bad; i++) lineno += buf[i] == '\n';
    free(buf);
    return Fail("option -options_file: %s is not a text file (byte 0x%02x in line %ld); it must hold lines '-name value' and # comments", file, c, lineno + 1);
  }
  line = buf;
  while (line && *line) {
    char *next = strchr(line, '\n'), *hash, *tok[4];
    int   nt;
    if (next) *next++ = 0;
    lineno++;
    if ((hash = strchr(line, '#'))) *hash = 0;
    nt = Tokens(line, tok, 3);
    snprintf(where, sizeof(where), "%s line %ld", file, lineno);
    if (nt == 0) {
      line = next;
      continue;
    }
    if (!strcmp(tok[0], "alias") && nt == 3) {
      line = next;
      continue;
    }
    if (!IsKey(tok[0]) || !NameIsValid(tok[0])) {
      int r = LooksLikeName(tok[0]) ? Fail("option -options_file: %s: '%s' is not a valid option name (names are a dash and ASCII letters, digits and _)", where, Show(tok[0], b, sizeof(b))) : Fail("option -options_file: %s: '%s' is not an option; lines are '-name value' or # comments", where, Show(tok[0], b, sizeof(b)));
      free(buf);
      return r;
    }
    if (!strcasecmp(tok[0], "-options_file")) { /* PETSc does not read it there: it would be ignored silently */
      int r = Fail("option -options_file: %s: -options_file inside an options file is not read; give every -options_file on the command line", where);
      free(buf);
      return r;
    }
    if (nt > 2) {
      int r = Fail("option -options_file: %s: more than one value after %s (one option per line; quote a value with blanks)", where, tok[0]);
      free(buf);
      return r;
    }
    snprintf(where, sizeof(where), "in %s line %ld", file, lineno);
    if (strcasecmp(tok[0], "-prefix_push") && strcasecmp(tok[0], "-prefix_pop") && Record(s, tok[0], nt == 2 ? tok[1] : NULL, where)) {
      free(buf);
      return 1;
    }
    line = next;
  }
  free(buf);
  return 0;
}

static int Exempt(const char *name)
{
  const char *k = name + (name[1] == '-' ? 2 : 1);
  return !strcasecmp(k, "options_file") || !strcasecmp(k, "help") || !strcasecmp(k, "h");
}

/* occurrences ordered by name (case-insensitive, without the dashes), then by position */
static const Scan *sort_scan;
static const char *Bare(const char *name)
{
  return name + (name[1] == '-' ? 2 : 1);
}
static int ByName(const void *a, const void *b)
{
  int i = *(const int *)a, j = *(const int *)b, c = strcasecmp(Bare(sort_scan->occ[i].name), Bare(sort_scan->occ[j].name));
  return c ? c : (i > j) - (i < j);
}

/* one warning per option given more than once, in the order of the first occurrences
   (sorting: n log n, so that a file of 10^5 repeated lines is read in a moment); returns
   the number of distinct options (the exempt ones not counted), or -1 out of memory */
static int WarnDuplicates(const Scan *s)
{
  int *ord = malloc(sizeof(int) * (size_t)(s->n ? s->n : 1)), *first = malloc(sizeof(int) * (size_t)(s->n ? s->n : 1)), *last = malloc(sizeof(int) * (size_t)(s->n ? s->n : 1)), *count = malloc(sizeof(int) * (size_t)(s->n ? s->n : 1));
  int  distinct = 0;

  if (!ord || !first || !last || !count) {
    free(ord), free(first), free(last), free(count);
    return -1;
  }
  for (int i = 0; i < s->n; i++) ord[i] = i, count[i] = 0;
  sort_scan = s;
  qsort(ord, (size_t)s->n, sizeof(int), ByName);
  for (int a = 0; a < s->n;) {
    int b = a + 1;
    while (b < s->n && !strcasecmp(Bare(s->occ[ord[a]].name), Bare(s->occ[ord[b]].name))) b++;
    first[ord[a]] = ord[a];
    last[ord[a]]  = ord[b - 1];
    count[ord[a]] = b - a;
    if (!Exempt(s->occ[ord[a]].name)) distinct++;
    a = b;
  }
  for (int i = 0; i < s->n; i++) {
    int l = last[i], f = i;
    if (count[i] < 2 || Exempt(s->occ[i].name)) continue;
    fprintf(stderr, "immix: warning: option -%s is given %d times (first '%s' %s, last '%s' %s): the last one wins\n", Bare(s->occ[i].name), count[i], s->occ[f].value ? s->occ[f].value : "", s->occ[f].where, s->occ[l].value ? s->occ[l].value : "", s->occ[l].where);
  }
  free(ord), free(first), free(last), free(count);
  return distinct;
}

int ImmixArgsCheck(int *argc, char **argv, ImmixHelpMode *help)
{
  Scan s = {NULL, 0, 0};
  int  out = 1, rc = 0;
  char b[MAX_SHOW + 8];

  *help = IMMIX_HELP_NONE;
  for (int i = 1; i < *argc && !rc; i++) {
    const char *tok = argv[i], *val = (i + 1 < *argc && !IsKey(argv[i + 1])) ? argv[i + 1] : NULL;
    if (!IsKey(tok)) {
      if (LooksLikeName(tok)) rc = BadName(tok, "");
      else rc = Fail("'%s' is not an option: options are -name value (a value follows its option)", Show(tok, b, sizeof(b)));
      break;
    }
    if (!NameIsValid(tok)) {
      rc = BadName(tok, "");
      break;
    }
    if (!strcasecmp(tok, "-help") || !strcasecmp(tok, "--help") || !strcmp(tok, "-h")) {
      if (val && !strcasecmp(val, "petsc")) {
        *help      = IMMIX_HELP_PETSC;
        argv[out++] = (char *)"-help"; /* PETSc's own -help: its generic options first, then every object's */
      } else if (*help == IMMIX_HELP_NONE) *help = IMMIX_HELP_IMMIX;
      if (val) i++;
      continue;
    }
    if (!strcasecmp(tok, "-options_file")) {
      if (!val) {
        rc = Fail("option -options_file needs a file name");
        break;
      }
      rc = CheckFile(&s, val);
    } else rc = Record(&s, tok, val, "on the command line");
    argv[out++] = argv[i];
    if (val) argv[out++] = argv[++i];
  }
  if (!rc) {
    int distinct = WarnDuplicates(&s);
    if (distinct < 0) rc = Fail("out of memory while reading the options");
    /* PETSc's options table holds 512 names (more: its "Out of memory" traceback) */
    else if (distinct > MAX_OPTIONS) rc = Fail("%d distinct options given; at most %d are allowed (immix COMMAND -help lists the options of a command)", distinct, MAX_OPTIONS);
    argv[out] = NULL;
    *argc     = out;
  }
  for (int i = 0; i < s.n; i++) {
    free(s.occ[i].name);
    free(s.occ[i].value);
    free(s.occ[i].where);
  }
  free(s.occ);
  return rc;
}
