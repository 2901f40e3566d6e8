#!/bin/sh
# The user's documentation cannot go stale:
#  1. every command block of docs/guide.md, docs/findings.md and README.md runs and prints what the text shows
#     (scripts/doctest.py: words equal, numbers within the block's stated rtol/atol);
#  2. docs/reference.md is what scripts/reference.py generates from the program's -help and
#     the tables' column headers;
#  3. both checkers bite: a number of the guide changed beyond its tolerance fails (within it,
#     passes), a word changed fails, an edited reference fails.
# Prints "N passed, M failed".
cd "$(dirname "$0")/.." || exit 1
. tests/cli_lib.sh
PY=/usr/bin/python3
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
bin=; [ "$B" = bin/immix ] || bin="--bin $B"
for doc in docs/guide.md docs/findings.md README.md; do
  $PY scripts/doctest.py $bin "$doc" > "$tmp/dt" 2>&1; rc=$?
  sum=$(tail -n 1 "$tmp/dt")
  n=$(echo "$sum" | sed -n 's/^\([0-9]*\) passed, \([0-9]*\) failed$/\1 \2/p')
  set -- $n
  if [ $rc -eq 0 ] && [ -n "$1" ] && [ "$1" -gt 0 ] && [ "$2" -eq 0 ]; then ok "doc-tests of $doc: $1 commands give the output shown ($(sed -n 's/^doctest: //p' "$tmp/dt"))"
  else bad "doc-tests of $doc (exit $rc): $(grep '^FAIL' "$tmp/dt" | head -n 5 | tr '\n' ';') $sum"; fi
done
if $PY scripts/reference.py --bin "$B" --check > "$tmp/ref" 2>&1; then ok "docs/reference.md is generated from the program ($(tail -n 1 "$tmp/ref"))"
else bad "docs/reference.md differs from the program's -help and columns (regenerate: python3 scripts/reference.py): $(head -n 20 "$tmp/ref" | tr '\n' ';')"; fi

# 3. the checkers bite.  A one-block document from the guide's first numeric block (section 1),
# unchanged (passes), one number changed by 1e-6 relative (rtol there 1e-9: fails) and by
# 1e-11 (passes), one word changed (fails)
$PY - "$tmp" <<'PYEOF'
import re, sys
tmp = sys.argv[1]
text = open('docs/guide.md').read()
m = re.search(r'```console rtol=1e-9\n(\$ bin/immix hcs -d 2 .*?)```', text, re.S)
block = m.group(1)
head, _, out = block.partition('\n')
open(tmp + '/same.md', 'w').write('```console rtol=1e-9\n' + block + '```\n')
num = re.search(r'-0\.159737903983', out).group(0)   # lambda at mu = 1
for name, new in (('far', repr(float(num) * (1 + 1e-6))), ('near', repr(float(num) * (1 + 1e-11)))):
    open(tmp + '/%s.md' % name, 'w').write('```console rtol=1e-9\n' + head + '\n' + out.replace(num, new) + '```\n')
open(tmp + '/word.md', 'w').write('```console rtol=1e-9\n' + head + '\n' + out.replace('disordered', 'ordered', 1) + '```\n')
PYEOF
$PY scripts/doctest.py $bin "$tmp/same.md" > "$tmp/o1" 2>&1; r1=$?
$PY scripts/doctest.py $bin "$tmp/far.md" > "$tmp/o2" 2>&1; r2=$?
$PY scripts/doctest.py $bin "$tmp/near.md" > "$tmp/o3" 2>&1; r3=$?
$PY scripts/doctest.py $bin "$tmp/word.md" > "$tmp/o4" 2>&1; r4=$?
[ $r1 -eq 0 ] && grep -q '^1 passed, 0 failed' "$tmp/o1" && ok "doctest: the guide's block alone passes" || bad "doctest: the unchanged block fails: $(cat "$tmp/o1" | head -c 400)"
[ $r2 -ne 0 ] && grep -q '^FAIL.*line 4: got .*-0.159737903983' "$tmp/o2" && ok "doctest: lambda changed by 1e-6 relative (block rtol 1e-9) fails on that line" || bad "doctest: a changed number passed or was not named: $(cat "$tmp/o2" | head -c 400)"
[ $r3 -eq 0 ] && ok "doctest: lambda changed by 1e-11 relative (within rtol 1e-9) passes" || bad "doctest: a change within the tolerance failed: $(head -c 400 "$tmp/o3")"
[ $r4 -ne 0 ] && grep -q '^FAIL' "$tmp/o4" && ok "doctest: a changed word (disordered -> ordered) fails" || bad "doctest: a changed word passed"
# a doc whose block leaves out an output line and one with a sh block of "$ " commands fail
printf '```console\n$ echo a; echo b\na\n```\n```sh\n$ echo x\n```\n' > "$tmp/bad.md"
$PY scripts/doctest.py "$tmp/bad.md" > "$tmp/o5" 2>&1; r5=$?
[ $r5 -ne 0 ] && grep -q '^0 passed, 2 failed' "$tmp/o5" && ok "doctest: a missing output line and a sh block with \$ commands fail (2 of 2)" || bad "doctest: bad.md: $(tr '\n' ';' < "$tmp/o5")"
# the reference check on an edited copy
sed 's/| `-d` | 3 | \[1, 8\]/| `-d` | 4 | [1, 8]/' docs/reference.md > "$tmp/ref.md"
if cmp -s docs/reference.md "$tmp/ref.md"; then bad "reference mutation: the -d row was not found"
elif $PY scripts/reference.py --bin "$B" -o "$tmp/ref.md" --check > "$tmp/o6" 2>&1; then bad "reference check: an edited default passed"
else grep -q '^-| `-d` | 4' "$tmp/o6" && ok "reference check: an edited default (-d 4) fails, the diff names it" || bad "reference check failed without the diff line: $(head -c 300 "$tmp/o6")"; fi
finish cli_doctest
