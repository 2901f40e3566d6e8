# Shared helpers for the CLI tests (sourced by tests/cli_*.sh; tests/run.sh skips it).
B=${IMMIX_BIN:-bin/immix} # make sanitize: IMMIX_BIN=bin-san/immix
pass=0; fail=0
ok()  { pass=$((pass + 1)); echo "PASS $1"; }
bad() { fail=$((fail + 1)); echo "FAIL $1"; }
tmp=$(mktemp -d)
# expect_error COMMAND "options" "text the one-line message must contain"
expect_error() {
  $B $1 $2 > "$tmp/out" 2> "$tmp/err"; rc=$?
  lines=$(wc -l < "$tmp/err"); outl=$(wc -l < "$tmp/out")
  if [ $rc -ne 0 ] && [ "$lines" -eq 1 ] && [ "$outl" -eq 0 ] && grep -q -- "$3" "$tmp/err"; then ok "$1: bad input '$2' -> $(cat "$tmp/err")"
  else bad "$1: bad input '$2' (exit $rc, $lines stderr lines, $outl stdout lines): $(head -c 300 "$tmp/err")"; fi
}
# column VALUE of the first data row: col FILE NAME
col() { grep -v '^#' "$1" | awk -F'\t' -v n="$2" 'NR==1{for(i=1;i<=NF;i++) if($i==n) c=i} NR==2{print $c}'; }
# relative agreement: close A B RTOL
close() { awk -v a="$1" -v b="$2" -v r="$3" 'BEGIN{d=a-b; if(d<0)d=-d; s=b<0?-b:b; exit !(d<=r*s+1e-300)}'; }
# -help lists every option: help_lists COMMAND opt1 opt2 ...
help_lists() {
  c=$1; shift
  $B $c -help > "$tmp/h" 2>&1
  missing=""
  for o in "$@"; do grep -q -- "^ *$o[ :<]" "$tmp/h" || missing="$missing $o"; done
  if [ -z "$missing" ]; then ok "$c -help lists $*"; else bad "$c -help misses:$missing"; fi
}
finish() { rm -rf "$tmp"; echo "$1: $pass passed, $fail failed"; [ $fail -eq 0 ]; }
