#!/bin/sh
# make bench: every benchmark program build/tests/bench_* prints its own measured numbers
# and ratios (all measured in the same run, on this machine).  bench_dsmc runs SPARTA on
# tests/sparta/in.mm_single_cell (interleaved rounds, per-core ratio), bench_dsmc_hs
# SPARTA on tests/sparta/in.hs_single_cell, bench_dsmc_spatial on in.mm_periodic_1d and
# in.hs_periodic_1d, when SPARTA names its binary (SPARTA=/path/spa_serial); without it they
# print the ratios to immix's homogeneous kernels only.  bench_enskog runs MFIX's GHD routines
# side by side when MFIX names the timing driver docs/mfix/ghd_bench.f90 linked with them, built
# outside this repository (MFIX=/path/to/ghd_bench; docs/mfix/README.md sect. 7).
cd "$(dirname "$0")/.." || exit 1
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
status=0
for b in build/tests/bench_*; do
  [ -x "$b" ] || continue
  echo "== $(basename "$b")"
  "$b" || status=1
  case "$b" in */bench_dsmc) echo "== bench_dsmc -d 2"; SPARTA= "$b" -d 2 || status=1;; esac
  case "$b" in */bench_dsmc_hs) echo "== bench_dsmc_hs -d 2"; SPARTA= "$b" -d 2 || status=1;; esac
done
# the command line: a 20000-point transport sweep, net of start-up (a 2-point sweep), in one run
if [ -x bin/immix ]; then
  echo "== immix transport -sweep (command line, table written)"
  out=$(mktemp)
  t0=$(date +%s.%N); bin/immix transport -d 3 -x1 0.2 -alpha 0.8 -sweep mu -sweep_min 0.1 -sweep_max 10 -sweep_n 2 -o "$out" || status=1
  t1=$(date +%s.%N); bin/immix transport -d 3 -x1 0.2 -alpha 0.8 -sweep mu -sweep_min 0.1 -sweep_max 10 -sweep_n 20000 -o "$out" || status=1
  t2=$(date +%s.%N)
  awk -v a="$t0" -v b="$t1" -v c="$t2" 'BEGIN { net = (c - b) - (b - a); printf "cli transport sweep: 20000 points in %.3f s, start-up %.3f s, net %.0f points/s (goal 5e4)\n", c - b, b - a, 19998 / net }'
  rm -f "$out"
fi
exit $status
