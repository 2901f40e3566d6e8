#!/bin/sh
# No check that cannot fail (issue 21).  Greps the test sources for two concrete patterns:
#  C: a CheckTrue whose condition is a literal constant: CheckTrue(<anything>, 1), also with
#     PETSC_TRUE or true (the regular expression C_RE below, on one line);
#  shell: a PASS recorded unconditionally right after a loop: a statement-level line
#     `ok ...` (not after && / || / then / else) whose previous code line (comments and blank
#     lines skipped) closes a loop (`done`, possibly `...; done`), or `done; ok ...` on one
#     line (the awk program SH_AWK below).
# A finding fails the test and is named (file:line).  First the detector itself is run on a
# planted example of each pattern (and on their legitimate forms), so that this test fails if
# the detector stops detecting.  This file is skipped by the scan (it spells the patterns).
# Prints "N passed, M failed".
cd "$(dirname "$0")/.." || exit 1
. tests/cli_lib.sh

C_RE='CheckTrue\([^;]*,[[:space:]]*(1|PETSC_TRUE|true)[[:space:]]*\)[[:space:]]*;'
SH_AWK='FNR == 1 { prev = "" }
/^[ \t]*#/ || /^[ \t]*$/ { next }
{
  if ($0 ~ /^[ \t]*ok[ \t]/ && prev ~ /(^|[;& \t])done[ \t]*(;[ \t]*)?$/) print FILENAME ":" FNR ": " $0
  else if ($0 ~ /(^|[ \t;])done[ \t]*;[ \t]*ok[ \t]/) print FILENAME ":" FNR ": " $0
  prev = $0
}'
scan_c()  { grep -nE "$C_RE" "$@" /dev/null; }
scan_sh() { awk "$SH_AWK" "$@"; }

# 1. the detector on planted examples
cat > "$tmp/p.c" << 'EOF'
  CheckTrue("printed only", 1);
  CheckTrue(name, PETSC_TRUE);
  CheckTrue(name, x == 1);
  CheckTrue(name, ok && n == 1);
EOF
n=$(scan_c "$tmp/p.c" | wc -l)
[ "$n" -eq 2 ] && scan_c "$tmp/p.c" | grep -q '"printed only", 1' && ok "detector: C constant CheckTrue found 2 of 2 planted, the 2 real assertions not flagged" || bad "detector (C) found $n lines, want 2: $(scan_c "$tmp/p.c")"
cat > "$tmp/p.sh" << 'EOF'
for k in 1 2; do check $k || bad "no $k"; done
ok "unconditional after a loop"
for k in 1 2; do
  check $k || bad "no $k"
done

  ok "unconditional after a loop, blank line between"
for k in 1 2; do check $k || bad "no $k"; done; ok "same line"
for k in 1 2; do check $k || missing=1; done
[ -z "$missing" ] && ok "conditional" || bad "missing"
if [ -z "$missing" ]; then
  ok "conditional in an if"
fi
EOF
n=$(scan_sh "$tmp/p.sh" | wc -l)
[ "$n" -eq 3 ] && ok "detector: shell unconditional PASS after a loop found 3 of 3 planted, the 2 conditional ones not flagged" || bad "detector (shell) found $n lines, want 3: $(scan_sh "$tmp/p.sh")"

# 2. the test sources
files_c=$(ls tests/*.c tests/*.h 2> /dev/null)
files_sh=$(ls tests/*.sh | grep -v '^tests/cli_vacuous.sh$')
f=$(scan_c $files_c)
[ -z "$f" ] && ok "no CheckTrue(..., constant) in $(echo $files_c | wc -w) C test files" || bad "CheckTrue with a constant condition: $f"
f=$(scan_sh $files_sh)
[ -z "$f" ] && ok "no PASS recorded unconditionally after a loop in $(echo $files_sh | wc -w) shell tests" || bad "unconditional PASS after a loop: $f"
finish cli_vacuous
