#!/bin/sh
# The decisive experiment to a referee's standard (docs/dsmc_spatial.md sect. 6d; issue 20):
# concentration and shear waves of the fig. 3 system (options/experiments/decisive/*.opts) for
# every mass ratio and x1 of the scan, in boxes of 0.8 of the measured instability length
# (build/experiment/lc/lc.tsv from scripts/experiment_lc.sh, run first when missing), with
# independent seeds; each run checkpointed and refitted over a family of fit windows from its
# checkpoint; then the table and figures (scripts/decisive_table.py, scripts/plots/decisive.gp)
# in build/experiment/decisive/.  Finished runs are kept: an interrupted experiment resumes.
# Usage: sh scripts/experiment_decisive.sh
# Environment: EX_MU ("15 0.02 2"), EX_X1 ("1e-2 1e-3"), EX_WAVES ("concentration shear"),
# EX_SEEDS ("1 2 3 4": seed s runs the seeds 100000 s + r), EX_BOX (0.8), EX_N1 (100: at least
# this many species-1 particles; N = max(1e5, EX_N1/x1)), EX_T0 ("0 1 2 4") and EX_DECAY
# ("1 1.5 2"): the window family (nominal: the options file's -dsmcs_fit_t0 1, -dsmcs_fit_decay 1.5);
# EX_OUT (build/experiment/decisive), EX_LC (build/experiment/lc/lc.tsv), EX_OPTS (the folder of
# the wave option files, options/experiments/decisive), EX_ARGS (further options of every run).
set -e
cd "$(dirname "$0")/.."
mus=${EX_MU:-15 0.02 2}
x1s=${EX_X1:-1e-2 1e-3}
waves=${EX_WAVES:-concentration shear}
seeds=${EX_SEEDS:-1 2 3 4}
box=${EX_BOX:-0.8}
n1=${EX_N1:-100}
t0s=${EX_T0:-0 1 2 4}
decays=${EX_DECAY:-1 1.5 2}
top=${EX_OUT:-build/experiment/decisive}
lc=${EX_LC:-build/experiment/lc/lc.tsv}
odir=${EX_OPTS:-options/experiments/decisive}
extra=${EX_ARGS:-}
mkdir -p "$top"
[ -s "$lc" ] || LC_MU="$mus" LC_X1="$x1s" sh scripts/experiment_lc.sh > /dev/null
for mu in $mus; do
  for x1 in $x1s; do
    Lc=$(awk -F'\t' -v mu="$mu" -v x="$x1" '!/^#/ && $1 == mu && $2 == x { print $6 }' "$lc")
    [ -n "$Lc" ] && [ "$Lc" != inf ] || { echo "experiment: no measured L_c for mu = $mu, x1 = $x1 in $lc" >&2; exit 1; }
    # box: EX_BOX of the measured L_c, in whole cells of 1/4 of the fig. 3 cell (0.25 l_2 in the host's unit)
    h=$(awk -v mu="$mu" 'BEGIN { printf "%.6g", 0.25 * sqrt(mu / (1 + mu)) }')
    cells=$(awk -v L="$Lc" -v b="$box" -v h="$h" 'BEGIN { printf "%d", b * L / h }')
    L=$(awk -v c="$cells" -v h="$h" 'BEGIN { printf "%.6g", c * h }')
    N=$(awk -v x="$x1" -v n1="$n1" 'BEGIN { n = n1 / x; if (n < 100000) n = 100000; printf "%d", n }')
    for wave in $waves; do
      for s in $seeds; do
        d="$top/mu$mu-x$x1-$wave-s$s"
        mkdir -p "$d"
        opts="-options_file $odir/$wave.opts -mu $mu -x1 $x1 -N $N -dsmcs_L $L -dsmcs_cells $cells -seed $((100000 * s)) $extra"
        if [ ! -s "$d/run.tsv" ]; then
          t1=$(date +%s)
          # shellcheck disable=SC2086
          nice -n 10 ./bin/immix dsmc-spatial $opts -checkpoint "$d/ck" -checkpoint_interval 300 \
            $( [ -f "$d/ck" ] && echo "-restart $d/ck" ) -dsmcs_curves "$d/curves" -o "$d/run.tsv"
          echo "mu $mu x1 $x1 $wave seed $s: $(( $(date +%s) - t1 )) s wall, L = $L l, N = $N" | tee -a "$top/cost.log"
        fi
        for t0 in $t0s; do
          for dc in $decays; do
            f="$d/w$t0-$dc.tsv"
            # shellcheck disable=SC2086
            [ -s "$f" ] || ./bin/immix dsmc-spatial $opts -restart "$d/ck" -dsmcs_fit_t0 "$t0" -dsmcs_fit_decay "$dc" -o "$f" 2> /dev/null
          done
        done
      done
    done
  done
done
/usr/bin/env python3 scripts/decisive_table.py "$top" "$lc"
if command -v gnuplot >/dev/null 2>&1; then
  for mu in $mus; do
    gnuplot -e "dir='$top'; mu='$mu'; x1s='$x1s'" scripts/plots/decisive.gp && echo "figure: $top/decisive-mu$mu.png"
  done
fi
