#!/bin/sh
# Runs every test program in build/tests and every shell test tests/*.sh (except this
# runner, bench.sh and validate.sh); prints the per-program lines and, last, the total
# "N passed, M failed".  Exit status is nonzero when anything failed.
# IMMIX_TESTS (default build/tests) and IMMIX_BIN (default bin/immix, read by the CLI tests)
# select another build, e.g. make sanitize's build-san/tests and bin-san/immix;
# IMMIX_CLI=no runs the test programs only (make sanitize-unit).
cd "$(dirname "$0")/.." || exit 1
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
log=$(mktemp)
pass=0; fail=0
IMMIX_TESTS=${IMMIX_TESTS:-build/tests}
export IMMIX_BIN=${IMMIX_BIN:-bin/immix}
clis=tests/cli_*.sh
[ "${IMMIX_CLI:-yes}" = no ] && clis=
for t in "$IMMIX_TESTS"/test_* $clis; do
  case "$t" in */cli_lib.sh) continue;; esac
  [ -e "$t" ] || continue
  case "$t" in *.sh) cmd="sh $t";; *) cmd="$t";; esac
  name=$(basename "$t")
  start=$(date +%s)
  $cmd > "$log" 2>&1
  rc=$?
  grep -E '^(FAIL|SKIP)' "$log"
  line=$(grep -E '[0-9]+ passed, [0-9]+ failed' "$log" | tail -n 1)
  p=$(echo "$line" | sed -E 's/^(.*[^0-9])?([0-9]+) passed, ([0-9]+) failed.*$/\2/')
  f=$(echo "$line" | sed -E 's/^(.*[^0-9])?([0-9]+) passed, ([0-9]+) failed.*$/\3/')
  [ -n "$line" ] || { p=0; f=1; echo "FAIL $name: no summary line (exit $rc)"; tail -n 20 "$log"; }
  if [ "$rc" -ne 0 ] && [ "$f" -eq 0 ]; then f=1; echo "FAIL $name: exit status $rc"; tail -n 20 "$log"; fi
  echo "$name: $p passed, $f failed ($(( $(date +%s) - start )) s)"
  pass=$((pass + p)); fail=$((fail + f))
done
rm -f "$log"
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
