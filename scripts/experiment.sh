#!/bin/sh
# make experiment: the decisive experiment of docs/dsmc_spatial.md sect. 6d (issue 20):
#   1. scripts/experiment_lc.sh       measured instability lengths (per mass ratio, x1, seed)
#   2. scripts/experiment_decisive.sh concentration and shear waves in boxes of 0.8 L_c,
#      4 seeds, fit-window family, NS and Boltzmann responses, the table and one figure per phase
#   (build/experiment/lc/lc.tsv, build/experiment/decisive/{decisive,seeds}.tsv, decisive-mu*.png;
#   every run checkpointed or kept: an interrupted experiment resumes where it stopped)
# and, last, the total CPU time (build/experiment/cost.log).
# The earlier single runs (one option file of options/experiments/ each, docs/dsmc_spatial.md
# sect. 5-6c, docs/dsmc_usf.md): sh scripts/experiment.sh NAME ...  (e.g. conc-mu15, usf-mu2), or
# sh scripts/experiment.sh all for every option file.  About 1-6 min per run.
set -e
cd "$(dirname "$0")/.."
out=build/experiment
mkdir -p "$out"
if [ $# -eq 0 ]; then
  t0=$(date +%s)
  sh scripts/experiment_lc.sh
  sh scripts/experiment_decisive.sh
  # CPU of this shell's children (the runs): user and system seconds
  cpu=$(times | tail -n 1 | awk '{ split($1, u, "m"); split($2, s, "m"); printf "%.0f", u[1] * 60 + u[2] + s[1] * 60 + s[2] }')
  echo "make experiment: $cpu s CPU (children), $(( $(date +%s) - t0 )) s wall ($(date -u +%Y-%m-%d))" | tee -a "$out/cost.log"
  exit 0
fi
names="$*"
[ "$names" != all ] || names=$(cd options/experiments && ls *.opts | sed 's/\.opts$//')
for n in $names; do
  t0=$(date +%s)
  case $n in
    usf-*) nice -n 10 ./bin/immix dsmc-usf -options_file "options/experiments/$n.opts" -o "$out/$n.tsv" ;; # docs/dsmc_usf.md
    *) nice -n 10 ./bin/immix dsmc-spatial -options_file "options/experiments/$n.opts" -dsmcs_curves "$out/$n.curves" -o "$out/$n.tsv" ;;
  esac
  t1=$(date +%s)
  echo "experiment $n: $((t1 - t0)) s wall" | tee -a "$out/cost.log"
done
# the critical box size of the single gas (sect. 6b), with the full set only
[ "$*" != all ] || sh scripts/critical_box.sh
if command -v gnuplot >/dev/null 2>&1 && [ -f "$out/conc-mu2.tsv" ]; then
  gnuplot -e "dir='$out'" scripts/plots/dsmc_spatial.gp && echo "figure: $out/dsmc_spatial.png"
  gnuplot -e "dir='$out'" scripts/plots/dsmc_spatial_curves.gp && echo "figure: $out/dsmc_spatial_curves.png"
  gnuplot -e "dir='$out'" scripts/plots/dsmc_spatial_scan.gp && echo "figure: $out/dsmc_spatial_scan.png"
fi
