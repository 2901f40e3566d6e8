#!/bin/sh
# The homogeneous Enskog check of docs/enskog.md (issue 18): the HCS of binary mixtures of
# inelastic hard spheres at packing fractions phi, simulated by the homogeneous DSMC with
# chi_ij-scaled pair rates (immix dsmc -collision hard_spheres -packing_fraction phi).
# Table 1, unequal diameters: DSMC against the theory at Sonine order M = 0 (Maxwellian) and
# M = 1 (first Sonine; the HCS at M >= 2 equals M = 1 in immix, docs/hard_spheres.md), and the
# relative residual DSMC/M1 - 1, which must not depend on phi if the DSMC and the theory carry
# the same chi_ij.  Table 2, equal diameters (chi_ij common): the DSMC at phi against the DSMC
# at phi = 0, a check free of any Sonine truncation: T1/T2 and a2 unchanged, lambda/chi equal.
# Table 1 also has the collisional pressure, the virial of the simulated collisions
# (docs/enskog.md E.5), against E.3 at the first-Sonine and at the measured temperatures.
# Four independent runs per point (seeds S..S+R-1, S = 1, 1001, 2001, 3001), combined: mean of
# the run means, error sqrt(sum err_k^2)/4.  Prints markdown tables.  ENSKOG_N, ENSKOG_R,
# ENSKOG_TAU, ENSKOG_EQUIL, ENSKOG_PHI, ENSKOG_MIX (table 1; table 2 uses it with
# -diameters 1,1), ENSKOG_DIAM (table 1's diameters, default 2,1) override the defaults;
# ENSKOG_TABLE2=0 skips table 2.  E.g. the ES-1/ES-2 binary at phi = 0.4 (docs/enskog.md part 3):
#   ENSKOG_PHI=0.4 ENSKOG_DIAM=1.5,1 ENSKOG_TABLE2=0 ENSKOG_MIX='-d 3 -mu 2 -x1 0.5 -alpha 0.7
#   -collision hard_spheres' sh scripts/enskog_dsmc.sh
cd "$(dirname "$0")/.." || exit 1
B=${IMMIX_BIN:-bin/immix}
N=${ENSKOG_N:-20000}; R=${ENSKOG_R:-4}; TAU=${ENSKOG_TAU:-100}; EQ=${ENSKOG_EQUIL:-10}
PHIS=${ENSKOG_PHI:-0 0.1 0.25 0.4}
MIX=${ENSKOG_MIX:--d 3 -mu 2 -x1 0.5 -alpha 0.8 -collision hard_spheres}
DIAM=${ENSKOG_DIAM:-2,1}
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
col() { awk -F'\t' -v c="$2" '/^#/ {next} !h {for (i = 1; i <= NF; i++) if ($i == c) k = i; h = 1; next} {print $k}' "$1"; }
# point DIAMETERS PHI: one line "phi chi11 chi12 chi22 p | T1 eT1 T2 lam elam a2_1 ea2_1 (per run) | T1 T2 lam (M=0) | T1 T2 lam (M=1)"
point() {
  line="$2"
  for M in 1; do $B hcs $MIX -diameters "$1" -packing_fraction "$2" -sonine_order $M > "$tmp/h$M.tsv" || exit 1; done
  line="$line $(col "$tmp/h1.tsv" chi_11) $(col "$tmp/h1.tsv" chi_12) $(col "$tmp/h1.tsv" chi_22) $(col "$tmp/h1.tsv" pressure)"
  for S in 1 1001 2001 3001; do
    $B dsmc $MIX -diameters "$1" -packing_fraction "$2" -N "$N" -replicas "$R" -tau_equil "$EQ" -tau_sample "$TAU" -seed "$S" > "$tmp/d.tsv" || exit 1
    for c in T_1 T_1_err T_2 lambda lambda_err a2_1 a2_1_err pressure pressure_err pressure_at_T; do line="$line $(col "$tmp/d.tsv" $c)"; done
  done
  $B hcs $MIX -diameters "$1" -packing_fraction "$2" -sonine_order 0 > "$tmp/h0.tsv" || exit 1
  for M in 0 1; do for c in T_1 T_2 lambda a2_1; do line="$line $(col "$tmp/h$M.tsv" $c)"; done; done
  echo "$line"
}
for phi in $PHIS; do point "$DIAM" "$phi"; done > "$tmp/t1"
if [ "${ENSKOG_TABLE2:-1}" != 0 ]; then for phi in $PHIS; do point 1,1 "$phi"; done; fi > "$tmp/t2"
echo "N = $N, $R replicas x 4 seeds (1, 1001, 2001, 3001 + r), tau $EQ + $TAU (unit 1/nu_HS), $MIX"
/usr/bin/python3 - "$tmp/t1" "$tmp/t2" "$DIAM" <<'PY'
import sys, math
def load(path):
    out = []
    for l in open(path):
        v = list(map(float, l.split()))
        phi, c11, c12, c22, p = v[:5]
        runs = [v[5 + 10 * k:15 + 10 * k] for k in range(4)]
        th = v[45:]
        n = len(runs)
        T1 = sum(r[0] for r in runs) / n; eT1 = math.sqrt(sum(r[1] ** 2 for r in runs)) / n
        T2 = sum(r[2] for r in runs) / n
        lam = sum(r[3] for r in runs) / n; elam = math.sqrt(sum(r[4] ** 2 for r in runs)) / n
        a2 = sum(r[5] for r in runs) / n; ea2 = math.sqrt(sum(r[6] ** 2 for r in runs)) / n
        pd = sum(r[7] for r in runs) / n; epd = math.sqrt(sum(r[8] ** 2 for r in runs)) / n
        pT = sum(r[9] for r in runs) / n
        g = T1 / T2; eg = eT1 * (1 / T2 + T1 / T2 ** 2)  # T1 + T2 = 2 (x1 = 1/2): dT2 = -dT1
        out.append(dict(phi=phi, c=(c11, c12, c22), p=p, pd=pd, epd=epd, pT=pT, g=g, eg=eg, lam=lam, elam=elam, a2=a2, ea2=ea2,
                        g0=th[0] / th[1], l0=th[2], g1=th[4] / th[5], l1=th[6], a21=th[7]))
    return out
t1, t2 = load(sys.argv[1]), load(sys.argv[2])
z = lambda v, e, t: "%+.1f" % ((v - t) / e)
dm = [float(x) for x in sys.argv[3].split(",")]
print("\nTable 1: sigma_1/sigma_2 = %g.  (z) = (DSMC - theory)/sigma; res = DSMC/M1 - 1 in units of 1e-3\n" % (dm[0] / dm[1]))
print("| phi | chi_11 | chi_12 | chi_22 | p/(nT) DSMC (virial) | E.3 at M=1 (z) | E.3 at DSMC T_i (z) | T1/T2 DSMC | M=0 (z) | M=1 (z) | res | lambda DSMC | M=0 (z) | M=1 (z) | res | a2_1 DSMC | a2_1 M=1 |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
for r in t1:
    zp = "%+.1f" % ((r['pd'] - r['p']) / r['epd']) if r['epd'] > 0 else "-"
    zT = "%+.1f" % ((r['pd'] - r['pT']) / r['epd']) if r['epd'] > 0 else "-"
    print("| %g | %.4f | %.4f | %.4f | %.5f ± %.5f | %.5f (%s) | %.5f (%s) | %.5f ± %.5f | %.5f (%s) | %.5f (%s) | %+.2f ± %.2f | %.5f ± %.5f | %.5f (%s) | %.5f (%s) | %+.2f ± %.2f | %.4f ± %.4f | %.4f |" % (
        r['phi'], *r['c'], r['pd'], r['epd'], r['p'], zp, r['pT'], zT, r['g'], r['eg'], r['g0'], z(r['g'], r['eg'], r['g0']), r['g1'], z(r['g'], r['eg'], r['g1']),
        1e3 * (r['g'] / r['g1'] - 1), 1e3 * r['eg'] / r['g1'], r['lam'], r['elam'], r['l0'], z(r['lam'], r['elam'], r['l0']),
        r['l1'], z(r['lam'], r['elam'], r['l1']), 1e3 * (r['lam'] / r['l1'] - 1), 1e3 * r['elam'] / abs(r['l1']), r['a2'], r['ea2'], r['a21']))
if not t2:
    sys.exit(0)
b = t2[0]
print("\nTable 2: equal diameters (chi_ij = chi for all pairs), DSMC at phi against the DSMC at phi = 0; (z) = difference/sigma\n")
print("| phi | chi | T1/T2 DSMC | T1/T2 (phi = 0) (z) | lambda DSMC | lambda/chi | lambda(phi = 0) (z) | a2_1 DSMC | a2_1 (phi = 0) (z) | lambda M=1 |")
print("|---|---|---|---|---|---|---|---|---|---|")
for r in t2:
    c = r['c'][0]
    print("| %g | %.4f | %.5f ± %.5f | %.5f (%s) | %.5f ± %.5f | %.5f ± %.5f | %.5f (%s) | %.4f ± %.4f | %.4f (%s) | %.5f |" % (
        r['phi'], c, r['g'], r['eg'], b['g'], "%+.1f" % ((r['g'] - b['g']) / math.hypot(r['eg'], b['eg'])) if r is not b else "-",
        r['lam'], r['elam'], r['lam'] / c, r['elam'] / c, b['lam'], "%+.1f" % ((r['lam'] / c - b['lam']) / math.hypot(r['elam'] / c, b['elam'])) if r is not b else "-",
        r['a2'], r['ea2'], b['a2'], "%+.1f" % ((r['a2'] - b['a2']) / math.hypot(r['ea2'], b['ea2'])) if r is not b else "-", r['l1']))
PY
