#!/bin/sh
# Critical box size of the HCS shear instability, measured (docs/dsmc_spatial.md sect. 6b, 6d):
# one `immix dsmc-spatial` run per box length (cells of CB_CELL l), the measured rate s(k_1) of
# the shear harmonic, a weighted fit s = a - b k^2 over the boxes (SD.13), k_c = sqrt(a/b) with
# its standard error from the fit's covariance, against the NS instability length the command
# prints and, where the moment hierarchy gives one, the zero of the Boltzmann shear mode
# (`immix spatial`, transverse sector).
# Usage: sh scripts/critical_box.sh [L ...]   (default 22 26 30.5 35 40; about 3 CPU minutes)
# Environment (defaults: the single gas of sect. 6b):
#   CB_BASE   base options file (options/experiments/critical-box/base.opts)
#   CB_ARGS   further options for every run (e.g. "-mu 15 -seed 7301")
#   CB_OUT    output folder (build/experiment/critical-box)
#   CB_BOLTZ  options of the `immix spatial` run for the Boltzmann mode; "none" skips it
#   CB_CELL   cell length in l (0.125)
set -e
cd "$(dirname "$0")/.."
out=${CB_OUT:-build/experiment/critical-box}
opts=${CB_BASE:-options/experiments/critical-box/base.opts}
args=${CB_ARGS:-}
mkdir -p "$out"
boxes="$*"
[ -n "$boxes" ] || boxes="22 26 30.5 35 40"
for L in $boxes; do
  cells=$(awk -v L="$L" -v h="${CB_CELL:-0.125}" 'BEGIN { printf "%d", L / h + 0.5 }')
  [ -s "$out/L$L.tsv" ] && continue # resume: a finished box is kept
  # shellcheck disable=SC2086
  nice -n 10 ./bin/immix dsmc-spatial -options_file "$opts" $args -dsmcs_L "$L" -dsmcs_cells "$cells" -o "$out/L$L.tsv"
done
# Boltzmann shear mode of the same gas near the NS k_c (single gas of 6b: the moment hierarchy
# converges in the degree there: zero at k l = 0.2150, 0.2131, 0.2140 for degree 10, 12, 14)
boltz=${CB_BOLTZ:--d 3 -mu 1 -x1 0.5 -alpha 0.8 -spatial_degree 12 -k_min 0.19 -k_max 0.24 -k_n 51}
kb=
if [ "$boltz" != none ]; then
  # shellcheck disable=SC2086
  nice -n 10 ./bin/immix spatial $boltz -spatial_sector transverse -o "$out/boltzmann.tsv"
  kb=$(awk -F'\t' '!/^#/ && $10 == "shear" { if (pk != "" && pr > 0 && $11 <= 0) { printf "%.5f", pk + ($9 - pk) * pr / (pr - $11); exit } pk = $9; pr = $11 }' "$out/boltzmann.tsv")
fi
res="$out/critical-box.tsv"
{
  echo "# Critical box size of the HCS shear instability (scripts/critical_box.sh; base options $opts; options $args)"
  echo "# units: lengths in l = v0/nu, rates in nu (scaled frame; the shear amplitude grows where rate > 0)"
  echo "# columns: L box length; k = 2 pi/L; rate, rate_err measured s(k_1) (jackknife over replicas); ns_rate the NS shear mode at k; boltz_rate the Boltzmann mode (degree 4, from the run); flags of the run"
  printf "L\tk\trate\trate_err\tns_rate\tboltz_rate\tflags\n"
  for L in $boxes; do
    awk -F'\t' -v L="$L" '!/^#/ && $7 == "shear" && $8 == 1 { printf "%s\t%s\t%s\t%s\t%s\t%s\t%s\n", L, $9, $10, $11, $13, $14, $22 }' "$out/L$L.tsv"
  done
} > "$res"
nsLc=$(sed -n 's/.*critical box length L_c = \([0-9.eE+-]*\) l.*/\1/p' "$out/L$(echo $boxes | cut -d' ' -f1).tsv" | head -n 1)
awk -F'\t' -v nsLc="$nsLc" -v kb="$kb" 'NR > 1 && !/^#/ && !/^L/ && $3 != "inf" && $4 != "inf" && $4 > 0 {
    w = 1 / ($4 * $4); x = -$2 * $2; S += w; Sx += w * x; Sy += w * $3; Sxx += w * x * x; Sxy += w * x * $3; n++
    k[n] = $2; s[n] = $3; e[n] = $4 }
  END {
    D = S * Sxx - Sx * Sx; a = (Sxx * Sy - Sx * Sxy) / D; b = (S * Sxy - Sx * Sy) / D
    Caa = Sxx / D; Cbb = S / D; Cab = -Sx / D
    if (a <= 0 || b <= 0) { print "# fit: no zero of a - b k^2 (a = " a ", b = " b "): no critical box measured"; exit }
    kc = sqrt(a / b); Ja = 0.5 / sqrt(a * b); Jb = -0.5 * sqrt(a) / (b * sqrt(b))
    ekc = sqrt(Ja * Ja * Caa + Jb * Jb * Cbb + 2 * Ja * Jb * Cab); pi = atan2(0, -1)
    for (i = 1; i <= n; i++) chi2 += ((s[i] - a + b * k[i] * k[i]) / e[i]) ^ 2
    if (n < 3) { print "# fit: fewer than 3 boxes with a measured rate: no critical box measured"; exit }
    printf "# fit s = a - b k^2 over %d boxes: a = %.5f +- %.5f, b = %.4f +- %.4f, chi2 = %.2f for %d degrees of freedom\n", n, a, sqrt(Caa), b, sqrt(Cbb), chi2, n - 2
    printf "# measured k_c l = %.5g +- %.2g, L_c = %.5g +- %.2g l\n", kc, ekc, 2 * pi / kc, 2 * pi / (kc * kc) * ekc
    if (kb != "") printf "# NS (exact coefficients): L_c = %s l; Boltzmann shear mode: k_c l = %s, L_c = %.2f l\n", nsLc, kb, 2 * pi / kb
    else printf "# NS (exact coefficients): L_c = %s l; Boltzmann shear mode: not computed\n", nsLc
  }' "$res" >> "$res"
cat "$res"
