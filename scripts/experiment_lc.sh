#!/bin/sh
# Measured instability lengths of the decisive experiment (docs/dsmc_spatial.md sect. 6d):
# scripts/critical_box.sh on the fig. 3 system (options/experiments/critical-box/fig3.opts) for
# every mass ratio and x1 of the scan, with independent seeds, and the critical box L_c of each
# seed, their mean, standard error over seeds and the NS value, in build/experiment/lc/lc.tsv.
# Finished boxes are kept (an interrupted scan resumes).  Usage: sh scripts/experiment_lc.sh
# Environment: LC_MU (default "0.02 2 15"), LC_X1 ("1e-2 1e-3"), LC_SEEDS ("7301 7302 7303 7304"),
# LC_BOXES ("12 13 14 15 16 18 20 22"). Cost: about 6 CPU s per box and seed.
set -e
cd "$(dirname "$0")/.."
mus=${LC_MU:-0.02 2 15}
x1s=${LC_X1:-1e-2 1e-3}
seeds=${LC_SEEDS:-7301 7302 7303 7304}
boxes=${LC_BOXES:-12 13 14 15 16 18 20 22}
top=build/experiment/lc
mkdir -p "$top"
for mu in $mus; do
  for x1 in $x1s; do
    for seed in $seeds; do
      CB_BASE=options/experiments/critical-box/fig3.opts CB_OUT="$top/mu$mu-x$x1-s$seed" \
        CB_ARGS="-mu $mu -x1 $x1 -seed $seed" CB_BOLTZ=none sh scripts/critical_box.sh $boxes > /dev/null
    done
  done
done
res="$top/lc.tsv"
{
  echo "# Measured critical box L_c of the HCS shear instability, fig. 3 system (d = 2, alpha11 = alpha12 = 0.9, alpha22 = 0.6)"
  echo "# scripts/experiment_lc.sh: boxes $boxes l, seeds $seeds (one scripts/critical_box.sh fit per seed; N = 50000, 16 replicas)"
  echo "# units: lengths in l = v0/nu. columns: mu, x1; Lc_<seed> per seed (fit error); Lc mean over seeds, Lc_sem its standard error (spread/sqrt(n)); Lc_ns the NS value; ratio Lc/Lc_ns"
  printf "mu\tx1"; for seed in $seeds; do printf "\tLc_%s\terr_%s" "$seed" "$seed"; done; printf "\tLc\tLc_sem\tLc_ns\tratio\n"
  for mu in $mus; do
    for x1 in $x1s; do
      printf "%s\t%s" "$mu" "$x1"
      vals=
      for seed in $seeds; do
        f="$top/mu$mu-x$x1-s$seed/critical-box.tsv"
        v=$(sed -n 's/^# measured k_c l = .*, L_c = \([0-9.]*\) +- \([0-9.]*\) l$/\1\t\2/p' "$f")
        [ -n "$v" ] || v="inf	inf"
        printf "\t%s" "$v"
        vals="$vals $(echo "$v" | cut -f1)"
        ns=$(sed -n 's/^# NS (exact coefficients): L_c = \([0-9.eE+-]*\) l.*/\1/p' "$f")
      done
      echo "$vals" | awk -v ns="$ns" '{ n = 0; for (i = 1; i <= NF; i++) if ($i != "inf") { n++; s += $i; q += $i * $i }
        if (n < 2) { printf "\tinf\tinf\t%s\tinf\n", ns; exit }
        m = s / n; v = (q - n * m * m) / (n - 1); if (v < 0) v = 0
        printf "\t%.3f\t%.3f\t%s\t%.4f\n", m, sqrt(v / n), ns, m / ns }'
    done
  done
} > "$res"
cat "$res"
