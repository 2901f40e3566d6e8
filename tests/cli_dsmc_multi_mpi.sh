#!/bin/sh
# The s-species DSMC's replicas spread over 2 and 3 MPI ranks give the statistics of one rank,
# bit for bit (tests/test_dsmc_multi_ranks.c, run here under mpiexec).
cd "$(dirname "$0")/.." || exit 1
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
. tests/cli_lib.sh
T=${IMMIX_TESTS:-build/tests}/test_dsmc_multi_ranks
for n in 2 3; do
  out=$(mpiexec -n $n "$T" 2>&1); rc=$?
  line=$(echo "$out" | grep -E '^test_dsmc_multi_ranks: [0-9]+ passed, [0-9]+ failed' | head -n 1)
  case "$line" in
    *" 2 passed, 0 failed"*) [ $rc -eq 0 ] && ok "mpiexec -n $n: $(echo "$out" | grep -c '^PASS') checks of replicas over ranks = one rank" || bad "mpiexec -n $n: exit $rc";;
    *) bad "mpiexec -n $n: $(echo "$out" | grep -E 'FAIL|rror' | head -n 3 | tr '\n' ';') $line";;
  esac
done
# the program: immix dsmc -species 3 (Maxwell and hard-sphere kernels) on 2 ranks writes the
# 1-rank table, apart from the wall-clock rate (last numeric column) and the comments
for c in maxwell hard_spheres; do
  O="dsmc -species 3 -masses 1,2,5 -x 0.2,0.3,0.5 -alpha 0.8 -collision $c -N 3000 -replicas 5 -tau_equil 5 -tau_sample 10 -seed 11"
  $B $O 2> /dev/null | grep -v '^#' | awk -F'\t' 'NR==1{for(i=1;i<=NF;i++) if($i=="collisions_per_second") c=i} {if(c) $c=""; print}' > "$tmp/r1"
  mpiexec -n 2 $B $O 2> /dev/null | grep -v '^#' | awk -F'\t' 'NR==1{for(i=1;i<=NF;i++) if($i=="collisions_per_second") c=i} {if(c) $c=""; print}' > "$tmp/r2"
  if [ "$(wc -l < "$tmp/r1")" -ge 2 ] && cmp -s "$tmp/r1" "$tmp/r2"; then ok "immix dsmc -species 3 -collision $c: 5 replicas on 2 ranks = 1 rank (table less the wall-clock rate)"
  else bad "immix dsmc -species 3 -collision $c: 1 vs 2 ranks differ: $(diff "$tmp/r1" "$tmp/r2" | head -3)"; fi
done
finish cli_dsmc_multi_mpi
