#!/bin/sh
# The decomposed spatial DSMC (-dsmcs_decompose, docs/dsmc_spatial.md sect. 9): the table is
# identical, byte for byte apart from the timing and layout comments, for 1, 2 and 3 MPI
# ranks (3 ranks: uneven cell ranges 14/13/13); shear, concentration and heat waves (the
# last two redraw positions from per-particle streams); conservation across 2 ranks per
# collision and streaming step (build/tests/test_dsmc_spatial_dm -conservation_only); the
# hard-sphere cells (SD.12) too, and their shear rate agrees with the single-rank gas's within
# the errors (other random streams); with -checkpoint, -restart or -dsmcs_interrupt_tau it is
# refused.
cd "$(dirname "$0")/.." || exit 1
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
. tests/cli_lib.sh
T=${IMMIX_TESTS:-build/tests}
F3="-d 2 -alpha11 0.9 -alpha12 0.9 -alpha22 0.6 -mu 2 -x1 0.2"
help_lists dsmc-spatial -dsmcs_decompose -dsmcs_migrate
strip() { grep -v '^# \(options\|measured\|timing\|decomposition\)' "$1"; }
same() { # same WAVE NRANKS...: every rank count gives the 1-rank table (MIG: extra options)
  w=$1; shift
  OPTS="$F3 -N 4000 -replicas 2 -tau_equil 1 -tau_run 3 -dsmcs_L 12 -dsmcs_cells 40 -dsmcs_amp 0.05 -seed 9 -dsmcs_wave $w -dsmcs_decompose $MIG"
  $B dsmc-spatial $OPTS -dsmcs_curves "$tmp/c1" -o "$tmp/n1.tsv" 2> "$tmp/e1" || { bad "$w: 1 rank failed: $(head -3 "$tmp/e1")"; return; }
  strip "$tmp/n1.tsv" > "$tmp/a"
  grep -q '^# decomposition: 1 ranks' "$tmp/n1.tsv" || bad "$w: no decomposition comment"
  for n in "$@"; do
    mpiexec -n $n $B dsmc-spatial $OPTS -dsmcs_curves "$tmp/c$n" -o "$tmp/n$n.tsv" 2> "$tmp/e$n"
    if [ -s "$tmp/n$n.tsv" ] && strip "$tmp/n$n.tsv" > "$tmp/b" && cmp -s "$tmp/a" "$tmp/b" && cmp -s "$tmp/c1" "$tmp/c$n"; then
      ok "$w wave${MIG:+ ($MIG)}: $n ranks give the 1-rank table and decay curves byte for byte ($(grep -c . "$tmp/b") lines; $(grep '^# decomposition' "$tmp/n$n.tsv" | sed 's/^# decomposition: //; s/, DMSwarm.*bytes (fields)//; s/ of the step.*//'))"
    else bad "$w wave: 1 vs $n ranks differ: $(diff "$tmp/a" "$tmp/b" | head -4) $(head -3 "$tmp/e$n")"; fi
  done
}
same shear 2 3
MIG="-dsmcs_migrate dmswarm" same shear 2 3
same concentration 2
same heat 2
MIG="-collision hard_spheres" same shear 2 3
# hard-sphere cells, decomposed (per-cell streams) against the single-rank gas: the same physics
HS="-collision hard_spheres -N 4000 -dsmcs_L 10 -dsmcs_cells 20 -seed 5 -replicas 2"
$B dsmc-spatial $HS -o "$tmp/hs1.tsv" 2> /dev/null; mpiexec -n 2 $B dsmc-spatial $HS -dsmcs_decompose -o "$tmp/hs2.tsv" 2> /dev/null
r1=$(col "$tmp/hs1.tsv" rate); e1=$(col "$tmp/hs1.tsv" rate_err); r2=$(col "$tmp/hs2.tsv" rate); e2=$(col "$tmp/hs2.tsv" rate_err)
awk -v a="$r1" -v b="$r2" -v ea="$e1" -v eb="$e2" 'BEGIN{d=a-b; if(d<0)d=-d; exit !(a != "" && b != "" && ea > 0 && eb > 0 && d <= 3*sqrt(ea*ea+eb*eb))}' && ok "hard-sphere cells: decomposed shear rate $r2 +- $e2 = single-rank $r1 +- $e1 (3 sigma)" || bad "hard-sphere cells: decomposed $r2 +- $e2 vs single-rank $r1 +- $e1"
# one cell per rank and flights longer than a cell: the neighbour exchange falls back to DMSwarmMigrate
O="-d 2 -N 3000 -replicas 2 -tau_equil 2 -tau_run 4 -dsmcs_dt 1 -dsmcs_sample_dt 1 -dsmcs_L 0.6 -dsmcs_cells 3 -dsmcs_wave none -seed 5 -dsmcs_decompose"
$B dsmc-spatial $O -o "$tmp/f1.tsv" 2> "$tmp/e1"; mpiexec -n 3 $B dsmc-spatial $O -o "$tmp/f3.tsv" 2> "$tmp/e3"
if [ -s "$tmp/f1.tsv" ] && strip "$tmp/f1.tsv" > "$tmp/a" && strip "$tmp/f3.tsv" > "$tmp/b" && cmp -s "$tmp/a" "$tmp/b"; then ok "3 cells on 3 ranks, flights of several cells (DMSwarmMigrate fallback): the 1-rank table"
else bad "fallback: 1 vs 3 ranks differ: $(diff "$tmp/a" "$tmp/b" | head -4) $(head -3 "$tmp/e3")"; fi
# the decomposed table is not the replica-per-rank one (other random streams), but a valid run
$B dsmc-spatial $F3 -N 4000 -replicas 2 -tau_equil 1 -tau_run 3 -dsmcs_L 12 -dsmcs_cells 40 -dsmcs_amp 0.05 -seed 9 -o "$tmp/plain.tsv" 2> /dev/null
strip "$tmp/plain.tsv" | grep -v '^#' > "$tmp/p"; strip "$tmp/n1.tsv" 2>/dev/null | grep -v '^#' > "$tmp/q"
cmp -s "$tmp/p" "$tmp/q" && bad "the decomposed run repeats the default run's numbers (streams not separate?)" || ok "decomposed and replica-per-rank runs use different random streams"
mpiexec -n 2 $B dsmc-spatial -N 4000 -replicas 2 -dsmcs_cells 1 -dsmcs_decompose -dsmcs_wave none > "$tmp/o" 2> "$tmp/e"
[ $? -ne 0 ] && [ ! -s "$tmp/o" ] && grep -q "1 cells for 2 ranks: every rank needs a cell" "$tmp/e" && ok "fewer cells than ranks: refused ($(grep -m1 'every rank' "$tmp/e"))" || bad "1 cell on 2 ranks not refused: $(head -3 "$tmp/e")"
# the decomposed gas has no checkpoints: refused in one line, exit 1
refuse() { # refuse "OPTIONS" NAMED: -dsmcs_decompose with OPTIONS is refused naming NAMED
  $B dsmc-spatial -N 2000 -replicas 2 -dsmcs_cells 10 -dsmcs_wave none -tau_equil 0.5 -tau_run 1 -dsmcs_decompose $1 > "$tmp/o" 2> "$tmp/e"; rc=$?
  if [ $rc -eq 1 ] && [ "$(wc -l < "$tmp/e")" -eq 1 ] && [ ! -s "$tmp/o" ] && grep -q -- "-dsmcs_decompose: not with $2 " "$tmp/e" && [ ! -e "$tmp/ckd" ]; then ok "-dsmcs_decompose $1: exit 1, one line: $(cat "$tmp/e")"
  else bad "-dsmcs_decompose $1 (exit $rc, $(wc -l < "$tmp/e") lines): $(head -c 300 "$tmp/e")"; fi
}
refuse "-checkpoint $tmp/ckd" "-checkpoint"
refuse "-restart $tmp/ckd" "-restart"
refuse "-dsmcs_interrupt_tau 0.5" "-dsmcs_interrupt_tau"
if mpiexec -n 2 "$T/test_dsmc_spatial_dm" -conservation_only > "$tmp/t" 2>&1 && ! grep -q '^FAIL' "$tmp/t" && [ "$(grep -c 'test_dsmc_spatial_dm: [0-9]* passed, 0 failed' "$tmp/t")" -eq 2 ]; then
  ok "2 ranks: conservation per collision and streaming step, all particles in their ranks' cells ($(grep -m1 'test_dsmc_spatial_dm:' "$tmp/t"))"
else bad "2-rank conservation test: $(grep -m3 '^FAIL' "$tmp/t") $(tail -3 "$tmp/t")"; fi
finish cli_dsmc_spatial_mpi
