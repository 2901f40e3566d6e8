#!/bin/sh
# Regression guard (not evidence; the independent check of each column: tests/reference/README.md).
# Binary results unchanged: every deterministic paper table and a few hundred random
# state points (tests/reference/points.txt) agree in every column
#  - with the tables stored before the N-species rewrite (tests/reference/*.tsv, printed
#    with 12 digits): to 1e-12 relative / 1e-14 absolute or one unit in the 12th digit, the
#    resolution of those tables;
#  - with the same tables at 17 digits (tests/reference/full/*.tsv, written by the code of
#    commit "tables: -table_digits", which reproduced every 12-digit table digit for digit):
#    to 1e-12 relative or 1e-14 absolute.
cd "$(dirname "$0")/.." || exit 1
. tests/cli_lib.sh
R=tests/reference
check_ref() { # name command options...
  n=$1; shift
  $B "$@" 2> "$tmp/err" | grep -v '^#' > "$tmp/new.tsv"
  res=$(awk -v q=12 -f $R/compare.awk "$R/$n.tsv" "$tmp/new.tsv")
  case "$res" in *"ok "*) ok "$n: $(echo "$res" | tail -n 1) values agree to 12 digits ($*)";; *) bad "$n: $(echo "$res" | tr '\n' ';') ($*)";; esac
  $B "$@" -table_digits 17 2> "$tmp/err" | grep -v '^#' > "$tmp/new.tsv"
  res=$(awk -f $R/compare.awk "$R/full/$n.tsv" "$tmp/new.tsv")
  case "$res" in *"ok "*) ok "$n: $(echo "$res" | tail -n 1) values agree at 17 digits to 1e-12 ($*)";; *) bad "$n (17 digits): $(echo "$res" | tr '\n' ';') ($*)";; esac
}
for f in options/paper/*.opts; do
  n=$(basename "$f" .opts); c=$(sed -n '1s/^# command: *//p' "$f")
  [ "$c" = dsmc ] && continue
  [ -f "$R/$n.tsv" ] || continue # option files added after the rewrite (other models) have no stored table
  # the stored spectrum tables come from the monomial route, which reproduces them exactly;
  # the default sonine route equals it to 1e-10 (last-digit rounding in the blocks and modes,
  # the monomial engine's own error in the moments: tests/test_spectrum_basis.c)
  if [ "$c" = spectrum ]; then check_ref "$n" "$c" -options_file "$f" -spectrum_basis monomial
  else check_ref "$n" "$c" -options_file "$f"; fi
done
i=0
grep -v '^#' $R/points.txt > "$tmp/points"
while read -r c opts; do
  i=$((i + 1))
  check_ref "point$i" "$c" $opts
done < "$tmp/points"
finish cli_reference
