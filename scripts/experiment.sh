#!/bin/sh
# The decisive experiment of docs/dsmc_spatial.md (sect. 6) and the uniform shear flow runs of
# docs/dsmc_usf.md (usf-*.opts, immix dsmc-usf): one run per option file in
# options/experiments/ (under nice), tables and decay curves in build/experiment/, then the
# figure.  Usage: sh scripts/experiment.sh [name ...]   (default: every option file)
# Cost on a 2-core machine shared with other jobs: about 1-6 min per run (printed); with
# the full set also scripts/critical_box.sh (sect. 6b, about 2 CPU minutes).
set -e
cd "$(dirname "$0")/.."
out=build/experiment
mkdir -p "$out"
names="$*"
[ -n "$names" ] || names=$(cd options/experiments && ls *.opts | sed 's/\.opts$//')
for n in $names; do
  t0=$(date +%s)
  case $n in
    usf-*) nice -n 10 ./bin/immix dsmc-usf -options_file "options/experiments/$n.opts" -o "$out/$n.tsv" ;; # docs/dsmc_usf.md
    *) nice -n 10 ./bin/immix dsmc-spatial -options_file "options/experiments/$n.opts" -dsmcs_curves "$out/$n.curves" -o "$out/$n.tsv" ;;
  esac
  t1=$(date +%s)
  echo "experiment $n: $((t1 - t0)) s wall" | tee -a "$out/cost.log"
done
# the critical box size of the HCS instability (sect. 6b), with the full set only
[ -n "$*" ] || sh scripts/critical_box.sh
if command -v gnuplot >/dev/null 2>&1 && [ -f "$out/conc-mu2.tsv" ]; then
  gnuplot -e "dir='$out'" scripts/plots/dsmc_spatial.gp && echo "figure: $out/dsmc_spatial.png"
  gnuplot -e "dir='$out'" scripts/plots/dsmc_spatial_curves.gp && echo "figure: $out/dsmc_spatial_curves.png"
  gnuplot -e "dir='$out'" scripts/plots/dsmc_spatial_scan.gp && echo "figure: $out/dsmc_spatial_scan.png"
fi
