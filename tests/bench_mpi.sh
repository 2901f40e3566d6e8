#!/bin/sh
# make bench-mpi: the speed-up of `immix dsmc` on 2 MPI ranks over 1 rank on one problem
# (4 replicas of N = 1e5 in d = 3; 4 x 6020 tau x 5e4 = 1.2e9 collisions, about 35 s on one
# idle core), the two runs alternated ROUNDS times (default 2) and the best wall time of
# each kept; prints the load average next to every run, the speed-up (goal 1.8), the
# per-core rates of the table (collisions_per_second) and checks that the two tables agree
# in every statistics column (the replicas' seeds do not depend on the number of ranks).
# Where /usr/bin/time exists it also prints the CPU seconds of each run and their ratio
# (cpu 1 rank / cpu 2 ranks: the per-core efficiency with both cores busy, which the load
# of other jobs disturbs less than the wall time; speed-up <= 2 x that ratio).
# Options through the environment: ROUNDS, TAU (tau_sample, 6000), N (1e5).
cd "$(dirname "$0")/.." || exit 1
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
ROUNDS=${ROUNDS:-2}; TAU=${TAU:-6000}; NP=${N:-100000}
OPTS="-d 3 -mu 2 -x1 0.01 -N $NP -replicas 4 -tau_equil 20 -tau_sample $TAU -dsmc_track 0 -seed 5 -dsmc_progress 0"
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
best1=; best2=; cpu1=; cpu2=; status=0
TIMER=; [ -x /usr/bin/time ] && TIMER="/usr/bin/time -f %U+%S -o $tmp/cpu"
Min() { awk -v a="$1" -v b="$2" 'BEGIN { print (a == "" || b + 0 < a + 0) ? b : a }'; }
for k in $(seq 1 "$ROUNDS"); do
  for n in 1 2; do
    l0=$(cut -d' ' -f1-3 /proc/loadavg)
    t0=$(date +%s.%N)
    echo 0+0 >"$tmp/cpu"
    $TIMER mpiexec -n $n bin/immix dsmc $OPTS -o "$tmp/out$n.txt" 2>"$tmp/err$n.txt" || { cat "$tmp/err$n.txt"; exit 1; }
    t1=$(date +%s.%N)
    w=$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.2f", b - a }')
    c=$(awk -F+ '{ printf "%.2f", $1 + $2 }' "$tmp/cpu")
    rate=$(grep -v '^#' "$tmp/out$n.txt" | awk -F'\t' 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "collisions_per_second") c = i } NR == 2 { print $c }')
    echo "dsmc_mpi round $k ranks $n wall_s $w cpu_s $c per_core_collisions_per_second $rate load_before $l0 load_after $(cut -d' ' -f1-3 /proc/loadavg)"
    if [ $n = 1 ]; then best1=$(Min "$best1" "$w"); cpu1=$(Min "$cpu1" "$c"); else best2=$(Min "$best2" "$w"); cpu2=$(Min "$cpu2" "$c"); fi
  done
done
# the statistics columns (all but the timing column) of the two tables must agree
strip() { grep -v '^#' "$1" | awk -F'\t' 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "collisions_per_second") c = i } { $c = ""; print }'; }
if [ "$(strip "$tmp/out1.txt")" = "$(strip "$tmp/out2.txt")" ]; then same=identical; else same=DIFFERENT; status=1; fi
awk -v a="$best1" -v b="$best2" -v s="$same" 'BEGIN { r = a / b; printf "dsmc_mpi_speedup_2_ranks %.3f (best wall %.2f s on 1 rank, %.2f s on 2) goal_1.8 %s; statistics %s\n", r, a, b, (r >= 1.8 ? "met" : "not-met"), s }'
[ -n "$TIMER" ] && awk -v a="$cpu1" -v b="$cpu2" 'BEGIN { if (b > 0) printf "dsmc_mpi_cpu_ratio %.3f (best cpu %.2f s on 1 rank, %.2f s on 2 ranks; 1.000 = no loss per core)\n", a / b, a, b }'
exit $status
