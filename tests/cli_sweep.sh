#!/bin/sh
# The sweep grids of -sweep/-sweep_min/-sweep_max/-sweep_n/-sweep_log (src/app/sweep.c), exactly:
# the swept column printed at 17 digits must equal, as a double, the grid computed here in awk
#   linear: v_k = min + t_k (max - min),  log: v_k = exp(ln min + t_k (ln max - ln min)),
#   t_k = k/(n - 1), k = 0..n-1; the last point is max exactly; n = 1 is the single point min;
# for n = 1, 2, 3, 7 and 50, increasing and decreasing ranges.  Also: the first point is min to
# rounding (1e-15 relative; exactly for the linear grid), the spacing is uniform (linear) or the
# ratio constant (log) to 1e-12, and there are n rows.  Prints "N passed, M failed".
cd "$(dirname "$0")/.." || exit 1
. tests/cli_lib.sh

grid() { # grid CMD PARAM MIN MAX N LOG(0/1) EXTRA...: compares the printed column with awk's grid
  c=$1 p=$2 lo=$3 hi=$4 n=$5 lg=$6; shift 6
  lopt=; [ "$lg" = 1 ] && lopt=-sweep_log
  $B "$c" "$@" -sweep "$p" -sweep_min "$lo" -sweep_max "$hi" -sweep_n "$n" $lopt -table_digits 17 2> "$tmp/err" | grep -v '^#' > "$tmp/g"
  res=$(awk -F'\t' -v p="$p" -v lo="$lo" -v hi="$hi" -v n="$n" -v lg="$lg" '
    NR == 1 { for (i = 1; i <= NF; i++) if ($i == p) c = i; next }
    { k = NR - 2; t = (n > 1) ? k / (n - 1) : 0
      if (lg) w = exp(log(lo + 0) + t * (log(hi + 0) - log(lo + 0))); else w = lo + t * (hi - lo)
      if (n > 1 && k == n - 1) w = hi + 0
      v[k] = $c + 0
      if (v[k] != w) { bad++; if (!msg) msg = sprintf("row %d: %s, want %.17g", k, $c, w) } }
    END {
      rows = NR - 1
      if (!c) { print "no column " p; exit }
      if (rows != n) { print "rows " rows " != " n; exit }
      r0 = v[0] - lo; if (r0 < 0) r0 = -r0; s = lo < 0 ? -lo : lo
      if (r0 > 1e-15 * s || (!lg && v[0] != lo + 0)) { print "first point " v[0] " is not min " lo; exit }
      if (n > 1 && v[n - 1] != hi + 0) { print "last point " v[n - 1] " is not max " hi; exit }
      for (k = 1; k < n - 1; k++) {
        if (lg) { a = log(v[k + 1] / v[k]); b = log(v[1] / v[0]) } else { a = v[k + 1] - v[k]; b = v[1] - v[0] }
        e = a - b; if (e < 0) e = -e; sb = b < 0 ? -b : b
        if (e > 1e-12 * sb) { print "spacing not uniform at row " k; exit }
      }
      if (bad) print bad " of " rows " points differ (" msg ")"; else print "ok"
    }' "$tmp/g")
  if [ "$res" = ok ]; then ok "$c sweep $p $lo..$hi n = $n $([ "$lg" = 1 ] && echo log || echo linear): every point equals the grid exactly"
  else bad "$c sweep $p $lo..$hi n = $n log = $lg: $res $(head -c 200 "$tmp/err")"; fi
}

for lg in 0 1; do
  for n in 1 2 3 7 50; do
    grid hcs mu 0.3 7 "$n" "$lg" -d 3 -alpha 0.8 -x1 0.2
  done
  grid hcs mu 40 0.01 7 "$lg" -d 2 -alpha 0.9 -x1 1e-4     # decreasing range
  grid hcs x1 1e-3 1e-4 3 "$lg" -d 3 -alpha 0.9 -mu 12     # docs/dsmc.md's example
done
grid transport alpha11 0.5 0.95 6 0 -d 3 -mu 2 -x1 0.3
grid hcs alpha12 0.55 0.9 4 1 -d 2 -mu 2 -x1 0.3
finish cli_sweep
