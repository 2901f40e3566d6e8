#!/bin/sh
# make bench, second part: the program of this commit against the program of BENCH_BASE (default
# HEAD~1: the commit before), built side by side from `git archive` in a scratch folder, on the
# same workloads in interleaved rounds (old, new, old, new, ...), so that a ratio new/old comes
# from one run on one machine state.  Prints per workload the rates of each round and the
# median ratio with its range.  BENCH_ROUNDS (default 3) rounds.  Nothing is written in the tree.
cd "$(dirname "$0")/.." || exit 1
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
base=${BENCH_BASE:-HEAD~1}
R=${BENCH_ROUNDS:-3}
rev=$(git rev-parse --verify -q "$base^{commit}") || { echo "bench_compare: no commit '$base' (set BENCH_BASE)"; exit 1; }
[ "$rev" = "$(git rev-parse HEAD)" ] && { echo "bench_compare: BENCH_BASE is HEAD, nothing to compare"; exit 0; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT INT TERM HUP
mkdir -p "$tmp/base"
git archive "$rev" | tar -x -C "$tmp/base" || { echo "bench_compare: git archive $rev failed"; exit 1; }
echo "bench_compare: building $base ($(git log -1 --format='%h %s' "$rev" | cut -c1-70)) in a scratch folder"
(cd "$tmp/base" && make -s -j2 bin/immix > "$tmp/build.log" 2>&1) || { echo "bench_compare: the base does not build:"; tail -n 5 "$tmp/build.log"; exit 1; }
OLD="$tmp/base/bin/immix" NEW=bin/immix
[ -x "$NEW" ] || { echo "bench_compare: build this commit first (make build)"; exit 1; }
# column NAME of the first data row of a table on stdin
colv() { grep -v '^#' | awk -F'\t' -v n="$1" 'NR==1{for(i=1;i<=NF;i++) if($i==n) c=i} NR==2{print $c}'; }
# seconds of a command (wall clock)
secs() { t0=$(date +%s.%N); "$@" > /dev/null 2>&1; t1=$(date +%s.%N); echo "$t0 $t1" | awk '{printf "%.6f", $2 - $1}'; }
# the workloads: a rate (larger is faster) from binary B
w_dsmc2() { "$1" dsmc -mu 2 -x1 0.3 -alpha 1 -N 100000 -tau_sample 50 -replicas 2 -seed 1 2>/dev/null | colv collisions_per_second; }
w_dsmc3() { "$1" dsmc -species 3 -masses 1,2,5 -x 0.2,0.3,0.5 -alpha 1 -N 100000 -tau_sample 50 -replicas 2 -seed 1 2>/dev/null | colv collisions_per_second; }
w_dsmchs() { "$1" dsmc -collision hard_spheres -species 3 -masses 1,2,5 -x 0.2,0.3,0.5 -alpha 1 -N 100000 -tau_sample 20 -replicas 2 -seed 1 2>/dev/null | colv collisions_per_second; }
w_sweep() { # transport sweep points/s, net of start-up
  a=$(secs "$1" transport -d 3 -x1 0.2 -alpha 0.8 -sweep mu -sweep_min 0.1 -sweep_max 10 -sweep_n 2)
  b=$(secs "$1" transport -d 3 -x1 0.2 -alpha 0.8 -sweep mu -sweep_min 0.1 -sweep_max 10 -sweep_n 100000)
  echo "$a $b" | awk '{printf "%.6g", 99998 / ($2 - $1)}'; }
w_spectrum() { t=$(secs "$1" spectrum -degree 8 -sweep mu -sweep_min 0.1 -sweep_max 10 -sweep_n 200); echo "$t" | awk '{printf "%.6g", 200 / $1}'; }
w_spatial() { t=$(secs "$1" dsmc-spatial -N 200000 -replicas 2 -tau_equil 1 -tau_run 4 -dsmcs_L 25 -dsmcs_cells 100 -seed 3); echo "$t" | awk '{printf "%.6g", 2 * 200000 * 50 / $1}'; }
units() { case $1 in dsmc*) echo "collisions/s";; sweep) echo "points/s";; spectrum) echo "points/s";; spatial) echo "particle-steps/s";; esac; }
echo "bench_compare: new = $(git log -1 --format='%h' HEAD) against old = $(git log -1 --format='%h' "$rev"), $R interleaved rounds, load $(cut -d' ' -f1-3 /proc/loadavg)"
for w in dsmc2 dsmc3 dsmchs sweep spectrum spatial; do
  ratios=""; line=""
  for r in $(seq 1 "$R"); do
    o=$(w_$w "$OLD"); n=$(w_$w "$NEW")
    ratio=$(echo "$n $o" | awk '{ if ($1 > 0 && $2 > 0) printf "%.3f", $1 / $2; else print "nan" }')
    ratios="$ratios $ratio"; line="$line $(echo "$o $n" | awk '{printf "%.3g/%.3g", $1, $2}')"
  done
  med=$(echo "$ratios" | tr ' ' '\n' | grep -v '^$' | sort -g | awk '{a[NR]=$1} END{print a[int((NR+1)/2)]}')
  rng=$(echo "$ratios" | tr ' ' '\n' | grep -v '^$' | sort -g | awk 'NR==1{lo=$1} {hi=$1} END{print lo "-" hi}')
  printf "%-9s new/old median %s (range %s); old/new %s per round:%s\n" "$w" "$med" "$rng" "$(units $w)" "$line"
done
