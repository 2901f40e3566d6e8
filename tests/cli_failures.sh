#!/bin/sh
# Solver failures (issue 19, item 2): one line naming the command, the state and what
# failed, never PETSc's traceback; in a sweep a failing point gives its row the status
# "failed" (a WARNING comment and one warning line) and the sweep goes on.
cd "$(dirname "$0")/.." || exit 1
. tests/cli_lib.sh

expect_error hcs "-collision hard_spheres -mu 1e-5 -x1 0.99 -alpha22 0.5" "hcs at mu = 1e-05, x1 = 0.99, .*: hard-sphere HCS: equal cooling rates not reached"
expect_error spatial "-species 1 -masses 1 -x 1 -spatial_degree 1 -k_n 3" "spatial at d = 3, s = 1, .*fewer than the 3 hydrodynamic modes"
expect_error spatial "-d 7 -species 3 -masses 6.071431716972437,32.153517424398245,0.10562007110689522 -alpha 0.5340046930691505 -spatial_degree 3 -k_n 3 -k_max 0.6580923418929808" "spatial at d = 7, s = 3, .*LAPACK"
HS5="-collision hard_spheres -sonine_order 6 -species 5 -masses 261725.41249238738,1.7141862370879035,0.007284308931888246,0.024459397129131727,0.2774633434294931 -x 0.3493980203512059,0.18111382014353664,0.11688817320469264,3.5259998630091748e-301,0.3525999863005649"
expect_error transport "$HS5" "transport at d = 3, s = 5, .*singular Gram matrix"

# a sweep goes on past failing points
$B hcs -collision hard_spheres -x1 0.99 -alpha22 0.5 -sweep mu -sweep_min 1e-5 -sweep_max 1 -sweep_log -sweep_n 4 > "$tmp/h.tsv" 2> "$tmp/e"; rc=$?
nf=$(grep -v '^#' "$tmp/h.tsv" | grep -c 'failed'); nr=$(grep -vc '^#' "$tmp/h.tsv")
if [ $rc -eq 0 ] && [ "$nr" -eq 5 ] && [ "$nf" -eq 2 ] && [ "$(wc -l < "$tmp/e")" -eq 2 ] && ! grep -q PETSC "$tmp/e" && grep -q '^# WARNING: a row is marked failed: hcs at mu = 1e-05' "$tmp/h.tsv"; then ok "hcs sweep: 2 of 4 points failed, rows flagged failed, the sweep went on (2 warning lines)"
else bad "hcs sweep with failing points (rc $rc, $nr lines, $nf failed): $(head -c 300 "$tmp/e")"; fi
$B transport $HS5 -sweep x_4 -sweep_min 3.5259998630091748e-301 -sweep_max 0.01 -sweep_n 2 > "$tmp/t.tsv" 2> "$tmp/e"; rc=$?
row1=$(grep -v '^#' "$tmp/t.tsv" | sed -n 2p | awk -F'\t' '{print $(NF-2), $(NF-1), $NF}')
row2=$(grep -v '^#' "$tmp/t.tsv" | sed -n 3p | awk -F'\t' '{print $NF}')
if [ $rc -eq 0 ] && [ "$row1" = "failed failed failed" ] && [ -n "$row2" ] && [ "$row2" != failed ] && [ "$(wc -l < "$tmp/e")" -eq 1 ]; then ok "transport sweep: the singular point flagged failed, the next point computed ($row2)"
else bad "transport sweep (rc $rc): '$row1' '$row2' $(head -c 300 "$tmp/e")"; fi
finish cli_failures
