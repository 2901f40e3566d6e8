#!/bin/sh
# Measured instability lengths of the decisive experiment (docs/dsmc_spatial.md sect. 6d):
# scripts/critical_box.sh on the fig. 3 system (options/experiments/critical-box/fig3.opts) for
# every mass ratio and x1 of the scan, with independent seeds, and the critical box L_c of each
# seed, their mean, standard error over seeds and the NS value, in build/experiment/lc/lc.tsv.
# Finished boxes are kept (an interrupted scan resumes).  Usage: sh scripts/experiment_lc.sh
# Environment: LC_MU (default "0.02 2 15"), LC_X1 ("1e-2 1e-3"), LC_SEEDS ("7301 7302 7303 7304"),
# LC_BOXES ("14.5 15.5 16.5 18.5 20.5 22.5", in units of the host gas's length
# l_2 = sqrt(2T/m_2)/nu, the same physical boxes for every mass ratio: the program's unit
# l = v0/nu, v0 = sqrt(2T/mbar), mbar = m1 m2/(m1 + m2), is l_2 sqrt(m_2/mbar); cells of 0.125 l_2).
# Cost: about 6 CPU s per box and seed.
set -e
cd "$(dirname "$0")/.."
mus=${LC_MU:-0.02 2 15}
x1s=${LC_X1:-1e-2 1e-3}
seeds=${LC_SEEDS:-7301 7302 7303 7304}
boxes=${LC_BOXES:-14.5 15.5 16.5 18.5 20.5 22.5}
# f = l_2/l = sqrt(mbar/m_2) = sqrt(mu/(1 + mu)): box L l_2 is L f in the program's unit
scale() { awk -v mu="$1" -v L="$2" 'BEGIN { printf "%.4g", L * sqrt(mu / (1 + mu)) }'; }
top=build/experiment/lc
mkdir -p "$top"
for mu in $mus; do
  for x1 in $x1s; do
    for seed in $seeds; do
      lb=; for L in $boxes; do lb="$lb $(scale "$mu" "$L")"; done
      CB_BASE=options/experiments/critical-box/fig3.opts CB_OUT="$top/mu$mu-x$x1-s$seed" CB_CELL=$(scale "$mu" 0.125) \
        CB_ARGS="-mu $mu -x1 $x1 -seed $seed" CB_BOLTZ=none sh scripts/critical_box.sh $lb > /dev/null 2>&1
    done
  done
done
res="$top/lc.tsv"
# rows of an earlier scan for other (mu, x1) are kept
old=$(grep -v '^#' "$res" 2> /dev/null | tail -n +2 | awk -F'\t' -v mus=" $mus " -v x1s=" $x1s " 'index(mus, " " $1 " ") == 0 || index(x1s, " " $2 " ") == 0') || true
{
  echo "# Measured critical box L_c of the HCS shear instability, fig. 3 system (d = 2, alpha11 = alpha12 = 0.9, alpha22 = 0.6)"
  echo "# scripts/experiment_lc.sh: boxes $boxes l_2 per seed, one scripts/critical_box.sh fit per seed (N = 50000, 16 replicas, options/experiments/critical-box/fig3.opts)"
  echo "# units: lengths in l = v0/nu (v0 = sqrt(2T/mbar), mbar = m1 m2/(m1+m2)); Lc_host in l_2 = sqrt(2T/m_2)/nu"
  echo "# columns: mu, x1; seeds; Lc_seeds, Lc_errs the fit of each seed; Lc mean over seeds, Lc_sem its standard error (spread/sqrt(n)); Lc_ns the NS value; ratio Lc/Lc_ns; Lc_host = Lc in l_2"
  printf "mu\tx1\tseeds\tLc_seeds\tLc_errs\tLc\tLc_sem\tLc_ns\tratio\tLc_host\n"
  for mu in $mus; do
    for x1 in $x1s; do
      vals=; errs=; ns=inf
      for seed in $seeds; do
        f="$top/mu$mu-x$x1-s$seed/critical-box.tsv"
        v=$(sed -n 's/^# measured k_c l = .*, L_c = \([0-9.eE+-]*\) +- \([0-9.eE+-]*\) l$/\1 \2/p' "$f")
        [ -n "$v" ] || v="inf inf"
        vals="$vals${vals:+,}${v%% *}"; errs="$errs${errs:+,}${v#* }"
        n=$(sed -n 's/^# NS (exact coefficients): L_c = \([0-9.eE+-]*\) l.*/\1/p' "$f")
        [ -z "$n" ] || ns=$n
      done
      echo "$vals" | awk -F, -v ns="$ns" -v mu="$mu" -v x1="$x1" -v seeds="$(echo $seeds | tr ' ' ,)" -v vals="$vals" -v errs="$errs" '{
        n = 0; for (i = 1; i <= NF; i++) if ($i != "inf") { n++; s += $i; q += $i * $i }
        printf "%s\t%s\t%s\t%s\t%s", mu, x1, seeds, vals, errs
        if (n < 2) { printf "\tinf\tinf\t%s\tinf\tinf\n", ns; exit }
        m = s / n; v = (q - n * m * m) / (n - 1); if (v < 0) v = 0
        printf "\t%.5g\t%.2g\t%s\t%.4f\t%.5g\n", m, sqrt(v / n), ns, m / ns, m / sqrt(mu / (1 + mu)) }'
    done
  done
  [ -z "$old" ] || echo "$old"
} > "$res.tmp"
mv "$res.tmp" "$res"
cat "$res"
