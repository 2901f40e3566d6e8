#!/bin/sh
# A thin program (issue "one house", item 4): src/app parses options, calls the library and
# writes tables; no function in src/app is longer than 80 lines (scripts/funclen.py: from the
# signature line to the closing brace).  Measured before the split: cmd_dsmc_spatial.c Run 323,
# cmd_dsmc_usf.c Run 186, cmd_species.c ImmixCommandTransportSpecies 108 and
# ImmixCommandDSMCSpecies 107, cmd_dsmc.c TableRow 108 and RunTasks 96, cmd_spectrum.c AddPoint 86.
cd "$(dirname "$0")/.." || exit 1
. tests/cli_lib.sh
MAXLEN=80
# No exceptions: cmd_dsmc_usf.c Run and cmd_species.c's two functions were split too.
out=$(python3 scripts/funclen.py --max $MAXLEN src/app 2>&1); rc=$?
if [ $rc -eq 0 ]; then ok "thin: $(echo "$out" | tail -n 1)"; else bad "thin: functions of src/app longer than $MAXLEN lines: $(echo "$out" | tr '\n' ';')"; fi
# the checker itself: a lower bound reports the long functions that exist, with their lengths
low=$(python3 scripts/funclen.py --max 60 src/app 2>&1); lrc=$?
n=$(echo "$low" | grep -c ' [0-9]*$')
if [ $lrc -ne 0 ] && [ "$n" -ge 1 ]; then ok "funclen checker: --max 60 reports $n functions of src/app and exits $lrc ($(echo "$low" | head -n 3 | tr '\n' ';'))"; else bad "funclen checker: --max 60 exit $lrc, $n functions: $low"; fi
# on a planted file: a 90-line function is reported with its length, an 80-line one and a
# prototype are not, an allowed one does not fail
mkdir -p "$tmp/f"
{ printf 'static int A(int x);\nstatic int A(int x)\n{\n'; i=0; while [ $i -lt 86 ]; do echo '  x++;'; i=$((i + 1)); done; printf '  return x;\n}\n\n'
  printf 'PetscErrorCode B(int x,\n                 int y)\n{\n'; i=0; while [ $i -lt 76 ]; do echo '  x++;'; i=$((i + 1)); done; printf '}\n'; } > "$tmp/f/p.c"
fake=$(python3 scripts/funclen.py --max 80 "$tmp/f/p.c" 2>&1); frc=$?
case "$fake" in
  *"p.c:2 A 90"*"2 functions in 1 files, 1 longer than 80 lines, 1 not allowed"*) [ $frc -ne 0 ] && ok "funclen checker: planted A (90 lines) reported, B (80 lines, two-line signature) not, exit $frc" || bad "funclen checker: exit 0 with a long function";;
  *) bad "funclen checker on the planted file: $(echo "$fake" | tr '\n' ';')";;
esac
python3 scripts/funclen.py --max 80 --allow p.c:A "$tmp/f/p.c" > /dev/null 2>&1 && ok "funclen checker: an allowed exception does not fail" || bad "funclen checker: --allow p.c:A still fails"
finish cli_thin
