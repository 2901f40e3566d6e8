#!/bin/sh
# The s-species DSMC's replicas spread over 2 and 3 MPI ranks give the statistics of one rank,
# bit for bit (tests/test_dsmc_multi_ranks.c, run here under mpiexec).
cd "$(dirname "$0")/.." || exit 1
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
finish cli_dsmc_multi_mpi
