#!/bin/sh
# The homogeneous Enskog check of docs/enskog.md (issue 18): the HCS of a binary mixture of
# inelastic hard spheres of unequal diameters at packing fractions phi, DSMC with chi_ij-scaled
# pair rates (immix dsmc -collision hard_spheres -packing_fraction phi) against the theory at
# Sonine order M = 0 (Maxwellian) and M = 1 (first Sonine; the HCS at M >= 2 equals M = 1 in
# immix, docs/hard_spheres.md).  Four independent runs per phi (seeds S, S+1, ..., S+R-1 with
# S = 1, 1001, 2001, 3001), combined: mean of the run means, error sqrt(sum err_k^2)/4.
# Prints a markdown table.  ENSKOG_N, ENSKOG_R, ENSKOG_TAU, ENSKOG_EQUIL, ENSKOG_PHI,
# ENSKOG_MIX override the defaults (about 20 minutes on one shared core).
cd "$(dirname "$0")/.." || exit 1
B=${IMMIX_BIN:-bin/immix}
N=${ENSKOG_N:-20000}; R=${ENSKOG_R:-4}; TAU=${ENSKOG_TAU:-100}; EQ=${ENSKOG_EQUIL:-10}
PHIS=${ENSKOG_PHI:-0 0.1 0.25 0.4}
MIX=${ENSKOG_MIX:--d 3 -mu 2 -x1 0.5 -diameters 2,1 -alpha 0.8 -collision hard_spheres}
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
col() { awk -F'\t' -v c="$2" '/^#/ {next} !h {for (i = 1; i <= NF; i++) if ($i == c) k = i; h = 1; next} {print $k}' "$1"; }
echo "| phi | chi_11 | chi_12 | chi_22 | T1/T2 DSMC | M=0 | M=1 | lambda DSMC | M=0 | M=1 | p/(nT) (M=1) |"
echo "|---|---|---|---|---|---|---|---|---|---|---|"
for phi in $PHIS; do
  for S in 1 1001 2001 3001; do
    $B dsmc $MIX -packing_fraction "$phi" -N "$N" -replicas "$R" -tau_equil "$EQ" -tau_sample "$TAU" -seed "$S" > "$tmp/d$S.tsv" || exit 1
  done
  for M in 0 1; do $B hcs $MIX -packing_fraction "$phi" -sonine_order $M > "$tmp/h$M.tsv" || exit 1; done
  for S in 1 1001 2001 3001; do
    printf '%s %s %s %s %s\n' "$(col "$tmp/d$S.tsv" T_1)" "$(col "$tmp/d$S.tsv" T_1_err)" "$(col "$tmp/d$S.tsv" T_2)" "$(col "$tmp/d$S.tsv" lambda)" "$(col "$tmp/d$S.tsv" lambda_err)"
  done > "$tmp/runs"
  /usr/bin/python3 - "$tmp/runs" "$phi" \
    "$(col "$tmp/h0.tsv" T_1) $(col "$tmp/h0.tsv" T_2) $(col "$tmp/h0.tsv" lambda)" \
    "$(col "$tmp/h1.tsv" T_1) $(col "$tmp/h1.tsv" T_2) $(col "$tmp/h1.tsv" lambda) $(col "$tmp/h1.tsv" chi_11) $(col "$tmp/h1.tsv" chi_12) $(col "$tmp/h1.tsv" chi_22) $(col "$tmp/h1.tsv" pressure)" <<'PY'
import sys, math
rows = [list(map(float, l.split())) for l in open(sys.argv[1])]
phi = sys.argv[2]
t0 = list(map(float, sys.argv[3].split())); t1 = list(map(float, sys.argv[4].split()))
n = len(rows)
# T_1 + T_2 = 2 (x1 = 1/2): the ratio g = T1/T2 = T1/(2 - T1), dg/dT1 = 2/(2 - T1)^2
T1 = sum(r[0] for r in rows) / n; eT1 = math.sqrt(sum(r[1] ** 2 for r in rows)) / n
lam = sum(r[3] for r in rows) / n; elam = math.sqrt(sum(r[4] ** 2 for r in rows)) / n
T2 = sum(r[2] for r in rows) / n
g = T1 / T2; eg = eT1 * (1 / T2 + T1 / T2 ** 2)
spread = max(r[0] / r[2] for r in rows) - min(r[0] / r[2] for r in rows)
f = lambda v, e, th: "%.2f" % ((v - th) / e)
print("| %s | %.4f | %.4f | %.4f | %.5f(%d) | %.5f (%s) | %.5f (%s) | %.5f(%d) | %.5f (%s) | %.5f (%s) | %.4f |" % (
    phi, t1[3], t1[4], t1[5], g, round(eg * 1e5), t0[0] / t0[1], f(g, eg, t0[0] / t0[1]), t1[0] / t1[1], f(g, eg, t1[0] / t1[1]),
    lam, round(elam * 1e5), t0[2], f(lam, elam, t0[2]), t1[2], f(lam, elam, t1[2]), t1[6]))
PY
done
