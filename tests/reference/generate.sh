#!/bin/sh
# Writes the reference tables of tests/cli_reference.sh: every deterministic option file
# of options/paper (hcs, transport, spectrum, spatial) and the random state points of
# points.txt.  They were generated once, with the binary code (commit 75c20b7 and the
# layout commit after it), BEFORE the N-species rewrite; do not regenerate them to make
# a test pass — a difference is a change of the numbers.
# One exception, labels only: spatial-fig3.tsv and spatial-single.tsv were rewritten with the
# k^2 predictor of the mode continuation (src/spectrum/spatial.c, docs/spatial.md X.8), which
# fixed mislabelled rows of the stored tables (fig. 3 system: "diffusion" and "density"
# swapped for k >= 0.02, so that "diffusion" formed the sound pair; single gas: the NS
# diffusion and momentum modes swapped at k = 0.25-0.29).  Every k keeps the same set of
# Boltzmann and Navier-Stokes eigenvalues (re, |im|), byte for byte; only which row names
# which value changed (checked when the tables were rewritten).
cd "$(dirname "$0")/../.." || exit 1
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
out=tests/reference
for f in options/paper/*.opts; do
  n=$(basename "$f" .opts); c=$(sed -n '1s/^# command: *//p' "$f")
  [ "$c" = dsmc ] && continue
  bin/immix "$c" -options_file "$f" | grep -v '^#' > "$out/$n.tsv"
done
i=0
grep -v '^#' "$out/points.txt" | while read -r c opts; do
  i=$((i + 1))
  bin/immix "$c" $opts | grep -v '^#' > "$out/point$i.tsv"
done
