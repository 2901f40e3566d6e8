#!/bin/sh
# The decisive experiment's pipeline (scripts/experiment_decisive.sh, scripts/decisive_table.py;
# docs/dsmc_spatial.md sect. 6d): (1) the statistics of the table on synthetic runs whose
# combination is worked out by hand below; (2) a tiny real run of the pipeline: every run
# checkpointed and refitted over the window family, the table, resume without rerunning.
cd "$(dirname "$0")/.." || exit 1
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
. tests/cli_lib.sh
PY=/usr/bin/python3; [ -x "$PY" ] || PY=python3
# (1) two seeds of one concentration harmonic, nominal window and two windows of the family:
#   nominal: seed 1 rate -0.10 +- 0.01, seed 2 -0.14 +- 0.02, NS response -0.12 in both
#   weights 1e4, 2500: mean -0.108, error 1/sqrt(12500) = 0.008944; chi2 = 0.64 + 2.56 = 3.2 > 1
#   (dof), so the error is Birge-inflated by sqrt(3.2): 0.016
#   deviations from NS: nominal 0.02, -0.02 -> 0.012 (+- 0.016); window w0-1: 0.03, -0.01 -> 0.022;
#   window w1-1.5 = nominal -> 0.012: systematic (0.022 - 0.012)/2 = 0.005
#   sig_ns = 0.012/sqrt(0.016^2 + 0.005^2) = 0.7159
syn="$tmp/syn"
row() { # row FILE RATE ERR NSR
  { echo "# simulation: N = 1000 (N1 = 1), 56 cells, L = 14 l, 8 replicas"
    printf "mu\tx1\twave\tn\tk\trate\trate_err\tfit_end\tflags\tns_response\tdev_ns\n"
    printf "15\t0.001\tconcentration\t1\t0.45\t%s\t%s\t6\tok\t%s\t0\n" "$2" "$3" "$4"; } > "$1"; }
for s in 1 2; do mkdir -p "$syn/mu15-x1e-3-concentration-s$s"; done
row "$syn/mu15-x1e-3-concentration-s1/run.tsv" -0.10 0.01 -0.12
row "$syn/mu15-x1e-3-concentration-s2/run.tsv" -0.14 0.02 -0.12
row "$syn/mu15-x1e-3-concentration-s1/w0-1.tsv" -0.09 0.01 -0.12
row "$syn/mu15-x1e-3-concentration-s2/w0-1.tsv" -0.13 0.02 -0.12
row "$syn/mu15-x1e-3-concentration-s1/w1-1.5.tsv" -0.10 0.01 -0.12
row "$syn/mu15-x1e-3-concentration-s2/w1-1.5.tsv" -0.14 0.02 -0.12
printf '# lc\nmu\tx1\tseeds\tLc_seeds\tLc_errs\tLc\tLc_sem\tLc_ns\tratio\tLc_host\n15\t1e-3\t1\t17.5\t0.1\t17.5\t0.1\t49.7\t0.35\t18.1\n' > "$tmp/lc.tsv"
$PY scripts/decisive_table.py "$syn" "$tmp/lc.tsv" > /dev/null 2> "$tmp/e" || bad "decisive_table.py failed: $(head -3 "$tmp/e")"
t="$syn/decisive.tsv"
r=$(col "$t" rate); re=$(col "$t" rate_err); sy=$(col "$t" sys_ns); sg=$(col "$t" sig_ns); st=$(col "$t" stable); ns=$(col "$t" seeds)
if close "$r" -0.108 1e-3 && close "$re" 0.016 1e-3 && close "$sy" 0.005 1e-3 && close "$sg" 0.7159 1e-3 && [ "$st" = yes ] && [ "$ns" = 2 ]
then ok "table statistics: rate $r +- $re (Birge-inflated), window systematic $sy, sig_ns $sg, stable $st, seeds $ns (by hand: -0.108 +- 0.016, 0.005, 0.7159)"
else bad "table statistics: rate '$r' +- '$re', sys '$sy', sig '$sg', stable '$st', seeds '$ns' (by hand: -0.108 +- 0.016, 0.005, 0.7159, yes, 2)"; fi
n=$(grep -vc '^#' "$syn/seeds.tsv")
if [ "$n" -eq 3 ]; then ok "seeds.tsv: one row per seed (+ header)"; else bad "seeds.tsv has $n lines"; fi
# a box longer than 0.8 L_c is not stable
printf '# lc\nmu\tx1\tseeds\tLc_seeds\tLc_errs\tLc\tLc_sem\tLc_ns\tratio\tLc_host\n15\t1e-3\t1\t17\t0.1\t17\t0.1\t49.7\t0.34\t17.6\n' > "$tmp/lc2.tsv"
$PY scripts/decisive_table.py "$syn" "$tmp/lc2.tsv" > /dev/null 2>&1
st=$(col "$t" stable)
if [ "$st" = no ]; then ok "box 14 l > 0.8 x 17 l: stable = no"; else bad "box 14 l, L_c 17 l: stable '$st'"; fi
# the verdict rule with a Boltzmann response: rate -0.20 +- 0.01 (both seeds), NS -0.40, Boltzmann
# -0.21: NS 20 sigma off, Boltzmann 1 sigma -> kinetic; the same with errors 0.2: the error exceeds
# |NS - Boltzmann|/2 = 0.095 -> undecided
rowb() { # rowb FILE RATE ERR
  { echo "# simulation: N = 1000 (N1 = 1), 56 cells, L = 14 l, 8 replicas"
    printf "mu\tx1\twave\tn\tk\trate\trate_err\tfit_end\tflags\tns_response\tdev_ns\tboltz_response\tdev_boltz\n"
    printf "2\t0.001\tconcentration\t1\t0.45\t%s\t%s\t6\tok\t-0.40\t0\t-0.21\t0\n" "$2" "$3"; } > "$1"; }
for e in 0.01 0.2; do
  sb="$tmp/synb$e"
  for sd in 1 2; do mkdir -p "$sb/mu2-x1e-3-concentration-s$sd"; rowb "$sb/mu2-x1e-3-concentration-s$sd/run.tsv" -0.20 "$e"; rowb "$sb/mu2-x1e-3-concentration-s$sd/w0-1.tsv" -0.20 "$e"; rowb "$sb/mu2-x1e-3-concentration-s$sd/w1-1.5.tsv" -0.20 "$e"; done
  printf '# lc\nmu\tx1\tseeds\tLc_seeds\tLc_errs\tLc\tLc_sem\tLc_ns\tratio\tLc_host\n2\t1e-3\t1\t17.5\t0.1\t17.5\t0.1\t20\t0.8\t21\n' > "$sb/lc.tsv"
  $PY scripts/decisive_table.py "$sb" "$sb/lc.tsv" > /dev/null 2>&1
  eval "v_$(echo $e | tr -d .)=\"\$(grep -v '^#' "$sb/decisive.tsv" | tail -1 | awk -F'\t' '{print \$NF}')\""
done
if [ "$v_001" = "kinetic: Boltzmann, not NS" ] && [ "$v_02" = "undecided: error > |NS - Boltzmann|/2" ]; then ok "verdicts: '$v_001' (error 0.01), '$v_02' (error 0.2)"
else bad "verdicts: '$v_001' (error 0.01; want kinetic), '$v_02' (error 0.2; want undecided)"; fi
# (2) a tiny real run: 2 seeds, 2 windows of each kind, the shear wave only
out="$tmp/ex"
EX_OUT="$out" EX_LC="$tmp/lc.tsv" EX_MU=15 EX_X1=1e-3 EX_WAVES=shear EX_SEEDS="1 2" EX_T0="0 1" EX_DECAY="1 2" \
  EX_ARGS="-N 3000 -replicas 2 -tau_equil 1 -tau_run 4 -dsmcs_sample_dt 0.2 -dsmcs_amp2 0" sh scripts/experiment_decisive.sh > "$tmp/o" 2> "$tmp/e"
rc=$?
nw=$(ls "$out"/mu15-x1e-3-shear-s1/w*.tsv 2> /dev/null | wc -l)
if [ $rc -eq 0 ] && [ -s "$out/decisive.tsv" ] && [ "$nw" -eq 4 ] && [ -s "$out/mu15-x1e-3-shear-s1/ck" ] && grep -q "ns_1" "$out/mu15-x1e-3-shear-s1/curves"
then ok "pipeline: runs checkpointed, 4 windows refitted from the checkpoint, curves with the NS response, table"
else bad "pipeline (exit $rc, $nw window files): $(tail -3 "$tmp/e")"; fi
rows=$(grep -v '^#' "$out/decisive.tsv" | tail -n +2 | wc -l)
if [ "$rows" -eq 2 ]; then ok "table: one row per harmonic (2)"; else bad "table: $rows rows"; fi
c1=$(wc -l < "$out/cost.log")
EX_OUT="$out" EX_LC="$tmp/lc.tsv" EX_MU=15 EX_X1=1e-3 EX_WAVES=shear EX_SEEDS="1 2" EX_T0="0 1" EX_DECAY="1 2" \
  EX_ARGS="-N 3000 -replicas 2 -tau_equil 1 -tau_run 4 -dsmcs_sample_dt 0.2 -dsmcs_amp2 0" sh scripts/experiment_decisive.sh > /dev/null 2>&1
c2=$(wc -l < "$out/cost.log")
if [ "$c1" -eq 2 ] && [ "$c2" -eq 2 ]; then ok "resume: a second call reruns nothing (cost.log $c1 -> $c2 lines)"; else bad "resume: cost.log $c1 -> $c2 lines"; fi
finish cli_experiment
