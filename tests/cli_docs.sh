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
MANMAX=274
out=$(python3 scripts/manpages.py --max $MANMAX 2>&1); rc=$?
if [ $rc -eq 0 ]; then ok "man pages: $(echo "$out" | tail -n 1) (ratchet $MANMAX)"; else bad "man pages: $(echo "$out" | tr '\n' ';')"; fi
finish cli_docs
