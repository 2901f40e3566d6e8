#!/bin/sh
# make run: every option file under options/paper/ (its first line "# command: NAME"
# names the immix command), tables into results/, then every figure script under
# scripts/plots/ into results/*.png.  RESULTS=dir overrides the folder.
cd "$(dirname "$0")/.." || exit 1
out=${RESULTS:-results}
mkdir -p "$out"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
status=0
for f in options/paper/*.opts; do
  name=$(basename "$f" .opts)
  cmd=$(sed -n '1s/^# command: *//p' "$f")
  [ -n "$cmd" ] || { echo "skip $f: first line must be '# command: NAME'"; continue; }
  start=$(date +%s)
  if bin/immix "$cmd" -options_file "$f" -o "$out/$name.tsv" 2> "$out/$name.log"; then
    echo "  $out/$name.tsv  ($cmd, $(( $(date +%s) - start )) s)"
  else
    echo "FAILED: bin/immix $cmd -options_file $f  (see $out/$name.log)"; status=1
  fi
done
plot() { # plot SCRIPT LOGNAME [gnuplot -e assignments]
  if gnuplot -e "dir='$out'; $3" "$1" 2> "$out/$2-plot.log"; then :; else
    echo "FAILED: gnuplot $1 (see $out/$2-plot.log)"; status=1
  fi
}
for g in scripts/plots/fig*.gp; do
  [ -e "$g" ] && plot "$g" "$(basename "$g" .gp)"
done
# ESMC vs theory (docs/enskog.md part 3): drawn from the stored table docs/enskog/esmc.tsv, which
# sh scripts/enskog_usf.sh regenerates (about 25 min; make run does not rerun the DSMC)
[ -s docs/enskog/esmc.tsv ] && plot scripts/plots/esmc.gp esmc "tsv='docs/enskog/esmc.tsv'"
for name in spectrum-fig2 spectrum-fig3; do
  [ -s "$out/$name.tsv" ] && plot scripts/plots/spectrum.gp "$name" "name='$name'"
done
for name in spatial-fig3 spatial-single; do
  [ -s "$out/$name.tsv" ] && plot scripts/plots/spatial.gp "$name" "name='$name'"
done
# the spatially resolved DSMC figure from the tables of make experiment, if present (drawn only)
[ -s build/experiment/conc-mu2.tsv ] && plot scripts/plots/dsmc_spatial.gp dsmc_spatial "dir='build/experiment'; outdir='$out'" && plot scripts/plots/dsmc_spatial_curves.gp dsmc_spatial_curves "dir='build/experiment'; outdir='$out'"
# the mass-ratio scan (docs/dsmc_spatial.md sect. 6c), likewise
[ -s build/experiment/conc-scan-mu8.tsv ] && plot scripts/plots/dsmc_spatial_scan.gp dsmc_spatial_scan "dir='build/experiment'; outdir='$out'"
echo "immix: results in $out/:"
ls "$out"/*.png 2>/dev/null | sed 's/^/  /'
exit $status
