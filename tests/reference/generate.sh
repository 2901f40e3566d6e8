#!/bin/sh
# REGRESSION GUARDS, NOT EVIDENCE: the tables written here record what the program printed
# when they were generated; tests/cli_reference.sh shows that the numbers did not change, not
# that they are right.  Every column they guard is established by an independent check (a
# closed form, limit, symmetry, other route or recomputation), named column by column in
# tests/reference/README.md; a new column needs such a check there before it is stored here.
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
# Second exception, values: point2 and point12 (transport at x1 = 0.999999, d = 3 and 5), in
# both the 12-digit tables and full/, were rewritten when the pressure source of the mass
# system, R^B_1 = -x1 (T1 - m1/rho), was formed from the sum rule over the other species for
# x1 > 1/2 (src/transport/multi_assemble.c, docs/multicomponent.md sect. 7): the old form
# cancels as x1 -> 1 and the stored Dp, D', Dp_Dp0 carried its error (up to 2.6e-9 and 7.3e-9
# relative against the species-swapped mixture, x1' = 1e-6, where there is no cancellation;
# now 8e-14 and 3e-14), with it L2, kappa2 (1.1e-9 and 4.5e-10; now 2.5e-11 and 5e-12, the
# rest being the double LU of the heat system: tests/test_transport_swap.c).  Columns as in
# the other stored tables; in full/ the other columns moved by rounding only (<= 5.3e-14
# relative).  Every other table is unchanged (tests/cli_reference.sh passes them as stored).
# full/: the same tables at 17 significant digits (-table_digits 17), written once by the code of
# the commit that added -table_digits, which reproduced every 12-digit table above digit for
# digit; the 12-digit tables cannot resolve 1e-12 relative (one unit in the 12th digit is up to
# 1e-11), the 17-digit ones can.  Spectrum tables through -spectrum_basis monomial, as in
# tests/cli_reference.sh.  Run with FULL=1 to write full/ instead of the 12-digit tables.
cd "$(dirname "$0")/../.." || exit 1
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
out=tests/reference; extra=
[ "${FULL:-0}" = 1 ] && { out=tests/reference/full; extra="-table_digits 17"; mkdir -p "$out"; }
for f in options/paper/*.opts; do
  n=$(basename "$f" .opts); c=$(sed -n '1s/^# command: *//p' "$f")
  [ "$c" = dsmc ] && continue
  [ -f "tests/reference/$n.tsv" ] || continue
  b=; [ "$c" = spectrum ] && [ -n "$extra" ] && b="-spectrum_basis monomial"
  bin/immix "$c" -options_file "$f" $b $extra | grep -v '^#' > "$out/$n.tsv"
done
i=0
grep -v '^#' tests/reference/points.txt | while read -r c opts; do
  i=$((i + 1))
  bin/immix "$c" $opts $extra | grep -v '^#' > "$out/point$i.tsv"
done
