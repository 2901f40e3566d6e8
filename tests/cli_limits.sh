#!/bin/sh
# Resources (issue 19, items 2 and 4): too many options refused in one line; an options
# file of 10^5 repeated lines read in linear time; the spatial and shear-flow DSMCs refuse
# a run that does not fit in memory and announce a long one, as immix dsmc does.
cd "$(dirname "$0")/.." || exit 1
. tests/cli_lib.sh

i=0; opts=""; while [ $i -lt 600 ]; do opts="$opts -opt$i 1"; i=$((i + 1)); done
expect_error hcs "$opts" "600 distinct options given; at most 480"
awk 'BEGIN{for(i=0;i<600;i++) print "-opt" i " 1"}' > "$tmp/many.opts"
expect_error hcs "-options_file $tmp/many.opts" "600 distinct options given"
# 131,000 repeated lines (under the 1 MiB cap): quadratic before, > 60 s
awk 'BEGIN{for(i=0;i<131000;i++) print "-mu " (i%7+1)}' > "$tmp/rep.opts"
start=$(date +%s)
timeout 20 $B hcs -options_file "$tmp/rep.opts" > "$tmp/o" 2> "$tmp/e"; rc=$?
el=$(( $(date +%s) - start ))
[ $rc -eq 0 ] && [ $el -le 10 ] && [ "$(wc -l < "$tmp/e")" -eq 1 ] && grep -q "option -mu is given 131000 times" "$tmp/e" && ok "options file of 131000 repeated lines: $el s, one warning" || bad "options file of 131000 lines: rc $rc, $el s, $(head -c 200 "$tmp/e")"

expect_error dsmc-spatial "-N 2000000000" "dsmc-spatial: the run needs about .* of memory (.* bytes per particle x N = 2e+09"
# announced before the run (stopped as soon as the announcement is there; the issue's
# -N 1e8 and -dsmcs_cells 1e8 allocate gigabytes, so longer runs of small ones stand in)
for c in "dsmc-usf -dsmc_shear 0.5 -N 2000000 -dsmc_shear_tau 10000" "dsmc-spatial -dsmcs_cells 10000000 -tau_run 1000"; do
  $B $c -o /dev/null 2> "$tmp/e" > /dev/null & p=$!
  i=0; while ! grep -q estimate "$tmp/e" && kill -0 $p 2>/dev/null && [ $i -lt 1200 ]; do sleep 0.05; i=$((i + 1)); done
  kill $p 2>/dev/null; wait $p
  head -1 "$tmp/e" | grep -q "estimate: about .* of memory .*roughly" && ok "$c: announced: $(head -1 "$tmp/e" | cut -c1-150)" || bad "$c: no estimate: $(head -c 200 "$tmp/e")"
done
# a long sweep streams its rows: peak memory independent of -sweep_n (before: 411 MB at 1e6 rows)
if [ -x /usr/bin/time ]; then
  for c in hcs transport; do
    n=1000000; [ $c = transport ] && n=300000
    /usr/bin/time -f %M $B $c -sweep mu -sweep_min 0.5 -sweep_max 5 -sweep_n $n -o "$tmp/big.tsv" 2> "$tmp/rss"; rc=$?
    kb=$(tail -1 "$tmp/rss"); rows=$(grep -vc '^#' "$tmp/big.tsv")
    [ $rc -eq 0 ] && [ "$rows" -eq $((n + 1)) ] && [ "$kb" -lt 100000 ] && ok "$c -sweep_n $n: $rows lines, peak RSS $kb kB (streamed)" || bad "$c -sweep_n $n: rc $rc, $rows lines, peak RSS $kb kB"
  done
  rm -f "$tmp/big.tsv"
fi
# streamed and kept tables are the same table (stdout and -o; 5000 rows pass the 4096 kept)
$B hcs -sweep mu -sweep_n 5000 -o "$tmp/s.tsv" 2> /dev/null; $B hcs -sweep mu -sweep_n 5000 > "$tmp/o.tsv" 2> /dev/null
[ "$(grep -v '^# options' "$tmp/s.tsv" | md5sum)" = "$(grep -v '^# options' "$tmp/o.tsv" | md5sum)" ] && [ "$(grep -vc '^#' "$tmp/s.tsv")" -eq 5001 ] && ok "streamed table: -o and stdout agree, 5000 rows" || bad "streamed -o and stdout differ"
$B hcs -sweep mu -sweep_n 4000 -o "$tmp/k.tsv" 2> /dev/null
[ "$(grep -v '^#' "$tmp/k.tsv" | head -4001 | md5sum)" = "$(awk 'BEGIN{FS="\t"}' /dev/null; $B hcs -sweep mu -sweep_n 4000 2>/dev/null | grep -v '^#' | md5sum)" ] && ok "a table below the streaming threshold unchanged" || bad "kept table differs"
finish cli_limits
