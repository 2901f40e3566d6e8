#!/bin/sh
# The documentation cannot drift from the code: every Immix* name that README.md or docs/
# mention is declared in a header (scripts/docnames.py: include/ for the public API; the
# derivation documents may also cite private headers under src/).  The checker is shown to
# fail on a document that names a function that does not exist.
cd "$(dirname "$0")/.." || exit 1
. tests/cli_lib.sh
out=$(python3 scripts/docnames.py README.md docs/*.md 2>&1); rc=$?
if [ $rc -eq 0 ]; then ok "docs: $(echo "$out" | tail -n 1)"; else bad "docs: $(echo "$out" | tr '\n' ';')"; fi
# public API only in README.md's library examples: names there that are private are listed
printf 'Call `ImmixHCSSolverCreate`, then `ImmixNoSuchFunctionAnywhere` and `immix.ImmixError`.\n' > "$tmp/fake.md"
out=$(python3 scripts/docnames.py "$tmp/fake.md" 2>&1); rc=$?
case "$out" in
  *"undeclared: ImmixNoSuchFunctionAnywhere"*) [ $rc -ne 0 ] && ok "docs checker: a nonexistent name is refused (exit $rc), a declared one and a Python name pass" || bad "docs checker: exit 0 on a nonexistent name";;
  *) bad "docs checker: did not name the undeclared ImmixNoSuchFunctionAnywhere: $out";;
esac
case "$out" in *ImmixHCSSolverCreate*|*"immix.ImmixError"*) bad "docs checker: flagged a declared or Python name: $out";; esac
# include/immix.h is the one header of the library: every public header is included by it
missing=""
for h in include/immix/*.h; do grep -q "#include <immix/$(basename "$h")>" include/immix.h || missing="$missing $(basename "$h")"; done
if [ -z "$missing" ]; then ok "include/immix.h includes every public header ($(ls include/immix/*.h | wc -l))"; else bad "include/immix.h omits:$missing"; fi
# every public function carries a PETSc-style man page (/*@ ... @*/ above its definition,
# scripts/manpages.py); a ratchet: at most MANMAX lack one (lower it as pages are written)
MANMAX=91
out=$(python3 scripts/manpages.py --max $MANMAX 2>&1); rc=$?
if [ $rc -eq 0 ]; then ok "man pages: $(echo "$out" | tail -n 1) (ratchet $MANMAX)"; else bad "man pages: $(echo "$out" | tr '\n' ';')"; fi
# the man-page checker on a planted tree: a page naming its function counts, a plain comment,
# a page naming another function and a function without a definition do not
mkdir -p "$tmp/mp/include/immix" "$tmp/mp/src/core"
printf 'PetscErrorCode ImmixA(int);\nPetscReal ImmixB(void);\nvoid ImmixC(void);\nint ImmixD(void);\n' > "$tmp/mp/include/immix/x.h"
printf '/*@\n   ImmixA - has one\n@*/\nPetscErrorCode ImmixA(int k)\n{\n  return 0;\n}\n\n/* ImmixB - a plain comment */\nPetscReal ImmixB(void)\n{\n  return 0;\n}\n\n/*@\n   ImmixA - names another function\n@*/\nvoid ImmixC(void)\n{\n}\n' > "$tmp/mp/src/core/x.c"
here=$(pwd)
out=$(cd "$tmp/mp" && python3 "$here/scripts/manpages.py" --list --max 2 2>&1); rc=$?
case "$out" in
  *"4 public functions: 1 with a man page, 3 without"*) [ $rc -ne 0 ] && ok "man-page checker: planted tree 1 with, 3 without (plain comment, wrong name, no definition), --max 2 exits $rc" || bad "man-page checker: --max 2 passed with 3 missing";;
  *) bad "man-page checker on the planted tree: $(echo "$out" | tr '\n' ';')";;
esac
finish cli_docs
