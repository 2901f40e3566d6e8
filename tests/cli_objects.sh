#!/bin/sh
# immix's solvers are PETSc objects: -log_view counts them per class and times one event per
# solve (the number of events equals the number of state points solved); the -xxx_view options
# view them.  (PetscHeaderCreate, PetscLogEvent: docs/library.md "Objects".)
cd "$(dirname "$0")/.." || exit 1
. tests/cli_lib.sh
# count of an event in a -log_view report: ev FILE NAME
ev() { awk -v n="$2" '$1==n{print $2; exit}' "$1"; }
$B transport -mu 2 -x1 0.3 -sweep mu -sweep_min 1 -sweep_max 3 -sweep_n 17 -log_view > "$tmp/lv" 2>&1
[ "$(ev "$tmp/lv" ImmixTransportSolve)" = 17 ] && ok "-log_view: ImmixTransportSolve counted 17 times for a 17-point binary sweep" || bad "-log_view: ImmixTransportSolve '$(ev "$tmp/lv" ImmixTransportSolve)' (want 17)"
grep -q "^Immix Transport Solver *1 *1" "$tmp/lv" && ok "-log_view: one Immix Transport Solver created and destroyed" || bad "-log_view: object counts $(grep '^Immix' "$tmp/lv" | tr '\n' ';')"
$B hcs -species 3 -masses 1,2,5 -x 0.2,0.3,0.5 -alpha 0.9 -collision hard_spheres -sweep x1 -sweep_min 0.1 -sweep_max 0.3 -sweep_n 7 -log_view > "$tmp/lv" 2>&1
[ "$(ev "$tmp/lv" ImmixHCSSolve)" = 7 ] && ok "-log_view: ImmixHCSSolve counted 7 times for a 7-point hard-sphere HCS sweep" || bad "-log_view: ImmixHCSSolve '$(ev "$tmp/lv" ImmixHCSSolve)' (want 7)"
$B transport -species 3 -masses 1,2,5 -x 0.2,0.3,0.5 -alpha 0.9 -collision maxwell_improved -sweep x1 -sweep_min 0.1 -sweep_max 0.3 -sweep_n 5 -log_view > "$tmp/lv" 2>&1
[ "$(ev "$tmp/lv" ImmixTransportSolve)" = 5 ] && ok "-log_view: ImmixTransportSolve counted 5 times (maxwell_improved, s = 3)" || bad "-log_view: maxwell_improved ImmixTransportSolve '$(ev "$tmp/lv" ImmixTransportSolve)' (want 5)"
$B spectrum -degree 4 -log_view > "$tmp/lv" 2>&1
[ "$(ev "$tmp/lv" ImmixSpectrumSolve)" = 1 ] && ok "-log_view: ImmixSpectrumSolve once for one point" || bad "-log_view: ImmixSpectrumSolve '$(ev "$tmp/lv" ImmixSpectrumSolve)'"
$B dsmc -N 2000 -tau_sample 5 -replicas 1 -seed 3 -log_view > "$tmp/lv" 2>&1
n=$(ev "$tmp/lv" ImmixDSMCRun)
[ -n "$n" ] && [ "$n" -ge 1 ] && ok "-log_view: ImmixDSMCRun logged ($n chunks)" || bad "-log_view: no ImmixDSMCRun event"
# views: the object's own viewer, through PetscObjectViewFromOptions
$B hcs -species 3 -masses 1,2,5 -x 0.2,0.3,0.5 -alpha 0.9 -collision hard_spheres -sonine_order 1 -collision_view > "$tmp/v" 2>&1
grep -q "^ImmixCollision: type hard_spheres, Sonine order 1" "$tmp/v" && ok "-collision_view views the model" || bad "-collision_view: $(head -c 300 "$tmp/v")"
$B spectrum -degree 2 -spectrum_view > "$tmp/v" 2>&1
nm=$(grep -c "^  q = " "$tmp/v")
grep -q "^ImmixSpectrum: degree <= 2, block assembly, sonine basis; $nm modes" "$tmp/v" && [ "$nm" -gt 0 ] && ok "-spectrum_view lists the $nm modes it announces" || bad "-spectrum_view: $(head -c 300 "$tmp/v")"
$B transport -species 3 -masses 1,2,5 -x 0.2,0.3,0.5 -alpha 0.9 -transport_view > "$tmp/v" 2>&1
grep -q "^ImmixTransportSolver: Gaussian cumulant, 1 points solved" "$tmp/v" && ok "-transport_view views the s-species solver after its solve" || bad "-transport_view: $(head -c 300 "$tmp/v")"
finish cli_objects
