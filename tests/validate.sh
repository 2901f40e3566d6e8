#!/bin/sh
# make validate: long statistical DSMC validation (hours on 2 cores for the full set).
#   QUICK=1 sh tests/validate.sh   a shortened version (about 10 minutes on 2 cores; 4 replicas,
#                                  so a "3 sigma" check has a ~6% false-failure rate (Student t, 3 dof))
#   NP=4 sh tests/validate.sh      MPI ranks (default 2)
# Tables go to ${VALIDATE_OUT:-validate-results}/; a summary is printed at the end.
# Checks (each "PASS/FAIL" line names the seed and the error bar):
#   1. elastic limit d = 2, 3 at x1 = 1e-3: gamma = 1, Gaussian Lambda4, D/D0 = 1 (to O(x1))
#   2. disordered phase vs the finite-x1 theory (fig. 3 system, mu = 0.2, 1, 5)
#   3. ordered phase E1/E vs the finite-x1 theory and eq. 3.23, light impurities as a
#      function of the number of impurities N1 (slow finite-N1 convergence, docs/dsmc.md)
#   4. scaling study (issue item 7): D/D0 at x1 = 1e-3, 3e-4, 1e-4, 3e-5, 1e-5, two mass
#      ratios in each ordered region, fitted exponent a of D ~ x1^(-a) with its error
#   6. spatial DSMC, hard spheres: elastic d = 3 shear-wave viscosity vs the order-4 Sonine value
#   5. FIGURES=1: the long DSMC points of figs. 2, 3, 4, 9 (paper's x1 and tenfold smaller)
cd "$(dirname "$0")/.." || exit 1
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
NP=${NP:-2}
out=${VALIDATE_OUT:-validate-results}
mkdir -p "$out"
if [ -z "$VALIDATE_INNER" ]; then
  VALIDATE_INNER=1 sh "$0" "$@" 2>&1 | tee "$out/validate.log"
  p=$(grep -c '^PASS' "$out/validate.log"); f=$(grep -c '^FAIL' "$out/validate.log")
  echo "validate: $p passed, $f failed (light-impurity ordered E1/E at small N1 is expected to fail: docs/dsmc.md)"
  exit 0
fi
run() { name=$1; shift; echo "  running $name: immix dsmc $*" >&2; mpiexec -n "$NP" bin/immix dsmc "$@" -o "$out/$name.tsv" 2> "$out/$name.log"; }
# col FILE NAME: the column NAME of every data row
col() { grep -v '^#' "$1" | awk -F'\t' -v n="$2" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == n) c = i; next } { print $c }'; }
# z-test of column pairs: within FILE, |A - B| <= 3 A_err (+ extra absolute tolerance)
zcheck() {
  zf=$1; za=$2; zb=$3; extra=${4:-0}; label=$5
  paste "$(mktemp_col "$zf" "$za")" "$(mktemp_col "$zf" "${za}_err")" "$(mktemp_col "$zf" "$zb")" "$(mktemp_col "$zf" mu)" "$(mktemp_col "$zf" x1)" |
  while IFS="$(printf '\t')" read -r v e w mu x1; do
    r=$(awk -v v="$v" -v e="$e" -v w="$w" -v x="$extra" 'BEGIN { d = v - w; if (d < 0) d = -d; print (d <= 3 * e + x) ? "PASS" : "FAIL" }')
    echo "$r $label mu=$mu x1=$x1: $za = $v +- $e vs $zb = $w (|z| = $(awk -v v="$v" -v e="$e" -v w="$w" 'BEGIN { d = v - w; if (d < 0) d = -d; printf "%.2f", d / e }'))"
  done
}
mktemp_col() { t="$out/.col.$(basename "$1").$2"; col "$1" "$2" > "$t"; echo "$t"; }

if [ -n "$QUICK" ]; then R=4; TS=2000; NBIG=100000; XS_N=3; XMIN=1e-4; else R=16; TS=20000; NBIG=100000; XS_N=5; XMIN=1e-5; fi
FIG="-d 2 -alpha11 0.9 -alpha12 0.9 -alpha22 0.6"

# 1. elastic limit
run elastic-d3 -d 3 -alpha 1 -mu 3 -x1 1e-3 -N $NBIG -replicas $R -tau_sample $TS -seed 101
run elastic-d2 -d 2 -alpha 1 -mu 0.3 -x1 1e-3 -N $NBIG -replicas $R -tau_sample $TS -seed 102
for f in elastic-d3 elastic-d2; do
  zcheck "$out/$f.tsv" gamma gamma_theory 0 "$f (seeds 101/102, $R replicas)"
  zcheck "$out/$f.tsv" Lambda4_2 Lambda4_2_theory 0 "$f"
  zcheck "$out/$f.tsv" D_D0 D_D0_self_theory 0 "$f"
  zcheck "$out/$f.tsv" D_D0_vacf D_D0_self_theory 0 "$f"
done

# 2. disordered phase vs finite-x1 theory
run disordered $FIG -x1 1e-3 -N 20000 -sweep mu -sweep_min 0.2 -sweep_max 5 -sweep_n 3 -sweep_log -replicas $R -tau_sample $TS -seed 201
zcheck "$out/disordered.tsv" gamma gamma_theory 0 "disordered (seed 201, $R replicas)"
zcheck "$out/disordered.tsv" Lambda4_2 Lambda4_2_theory 0 "disordered"
zcheck "$out/disordered.tsv" D_D0 D_D0_self_theory 0 "disordered"
zcheck "$out/disordered.tsv" lambda lambda_theory 0 "disordered"

# 3. ordered phase: heavy (mu = 20) and light (mu = 0.02) impurities, E1/E vs N1 at x1 = 2e-3
for N in 5000 20000 100000; do
  run ordered-N$N $FIG -x1 2e-3 -N $N -sweep mu -sweep_min 0.02 -sweep_max 20 -sweep_n 2 -sweep_log -replicas $R -tau_sample $TS -dsmc_track 0 -seed 301
  zcheck "$out/ordered-N$N.tsv" E1_E E1_E_theory 0 "ordered N1=$((N / 500)) (seed 301, $R replicas; light impurities expected to FAIL at small N1)"
done

# 4. scaling study in the ordered phase: N1 = 10 impurities at every x1 (-dsmc_N1), the
#    command fits D ~ x1^(-a) over the x1 sweep (gsl_fit_wlinear) and writes it as a comment
for mu in 0.01 0.02 12 20; do
  case $mu in 0.0*) ts=$TS; xmin=$XMIN; n=$XS_N;; *) ts=$((TS * 25)); if [ -n "$QUICK" ]; then xmin=3e-4; n=2; else xmin=$XMIN; n=$XS_N; fi;; esac
  run scaling-mu$mu $FIG -mu $mu -sweep x1 -sweep_min 1e-3 -sweep_max $xmin -sweep_n $n -sweep_log -dsmc_N1 10 -replicas $R -tau_sample $ts -seed 401
  echo "RESULT mu=$mu: $(grep '^# scaling fit' "$out/scaling-mu$mu.tsv" | sed 's/^# //')"
  grep -v '^#' "$out/scaling-mu$mu.tsv" | awk -F'\t' 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i } { printf "   %s %s %s %s %s %s %s\n", $c["x1"], $c["N"], $c["E1_E"], $c["D_D0"], $c["D_D0_err"], $c["D_D0_self_theory"], $c["flags"] }'
done

# 6. spatially resolved DSMC, hard-sphere cell kernel (docs/dsmc_spatial.md SD.12): elastic d = 3
#    shear-wave viscosity against -collision hard_spheres at Sonine order 4 (Chapman-Cowling:
#    1.016 x the first Sonine value), every wave number and the k -> 0 row, 3 sigma
if [ -n "$QUICK" ]; then HR=8; HN=40000; else HR=32; HN=100000; fi
echo "  running hs-shear: immix dsmc-spatial -collision hard_spheres ..." >&2
mpiexec -n "$NP" bin/immix dsmc-spatial -collision hard_spheres -sonine_order 4 -d 3 -alpha 1 -mu 1 -x1 0.5 -N $HN -replicas $HR -dsmcs_cells 240 -dsmcs_L 12 -dsmcs_dt 0.05 -tau_equil 1 -tau_run 30 -dsmcs_sample_dt 0.25 -dsmcs_modes 3 -dsmcs_amp 0.04 -seed 601 -o "$out/hs-shear.tsv" 2> "$out/hs-shear.log"
grep -v '^#' "$out/hs-shear.tsv" | awk -F'\t' -v R=$HR 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next } $c["wave"] == "shear" { v = $c["value"]; e = $c["value_err"]; w = $c["exact"]; d = v - w; if (d < 0) d = -d; printf "%s hs-shear (seeds 601+r, %d replicas) n=%s k=%s: eta = %s +- %s vs order-4 %s (|z| = %.2f)\n", (d <= 3 * e) ? "PASS" : "FAIL", R, $c["n"], $c["k"], v, e, w, d / e }'

# 5. the long versions of the DSMC figure points (FIGURES=1; many hours on 2 cores): the
#    option files of make run with the overrides named in their "LONG version" comments,
#    at the paper's x1 and at a tenfold smaller x1 (N scaled to keep N1)
if [ -n "$FIGURES" ]; then
  for f in fig2 fig3 fig4 fig9; do
    long=$(sed -n 's/^# LONG version[^:]*: *\(-[^(,;]*\).*/\1/p' options/paper/dsmc-$f.opts)
    x1=$(sed -n 's/^-x1 *//p' options/paper/dsmc-$f.opts); N=$(sed -n 's/^-N *//p' options/paper/dsmc-$f.opts)
    run dsmc-$f-long -options_file options/paper/dsmc-$f.opts $long
    run dsmc-$f-long-x10 -options_file options/paper/dsmc-$f.opts $long -x1 "$(awk -v x="$x1" 'BEGIN{print x/10}')" -N $((N * 10))
  done
fi

echo "tables in $out/"

# 7. optional: granular MD (LAMMPS) of the dense HCS of a binary mixture against immix hcs
#    (scripts/md_hcs.sh, docs/enskog_md.md; about 13 CPU minutes, QUICK: 4); one line and no
#    check when LAMMPS is missing.  PASS/FAIL: the low-density anchor (phi = 0.05) within 3 sigma
#    of first Sonine; RESULT lines: the dense points (MD - theory)/sigma, no verdict (they measure
#    the beyond-Enskog deviations, docs/enskog_md.md)
if [ -n "$QUICK" ]; then MDQ=1; else MDQ=; fi
QUICK=$MDQ sh scripts/md_hcs.sh "$out/md" | grep -E '^(PASS|FAIL|RESULT|md_hcs)'
