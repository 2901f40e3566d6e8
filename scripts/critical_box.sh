#!/bin/sh
# Critical box size of the HCS shear instability, measured (docs/dsmc_spatial.md sect. 6b):
# one `immix dsmc-spatial` run per box length (options/experiments/critical-box/base.opts,
# cells of 0.125 l), the measured rate s(k_1) of the shear harmonic, a weighted fit
# s = a - b k^2 over the boxes (SD.13), k_c = sqrt(a/b) with its standard error from the fit's
# covariance, against the NS instability length the command prints and the zero of the
# Boltzmann shear mode (`immix spatial`, transverse sector, degree 12).
# Usage: sh scripts/critical_box.sh [L ...]   (default 22 26 30.5 35 40; about 3 CPU minutes)
set -e
cd "$(dirname "$0")/.."
out=build/experiment/critical-box
mkdir -p "$out"
boxes="$*"
[ -n "$boxes" ] || boxes="22 26 30.5 35 40"
opts=options/experiments/critical-box/base.opts
for L in $boxes; do
  cells=$(awk -v L="$L" 'BEGIN { printf "%d", L / 0.125 + 0.5 }')
  nice -n 10 ./bin/immix dsmc-spatial -options_file "$opts" -dsmcs_L "$L" -dsmcs_cells "$cells" -o "$out/L$L.tsv"
done
# Boltzmann shear mode of the same gas near the NS k_c (the moment hierarchy converges in the
# degree there: zero at k l = 0.2150, 0.2131, 0.2140 for degree 10, 12, 14)
nice -n 10 ./bin/immix spatial -d 3 -mu 1 -x1 0.5 -alpha 0.8 -spatial_degree 12 -spatial_sector transverse -k_min 0.19 -k_max 0.24 -k_n 51 -o "$out/boltzmann.tsv"
res="$out/critical-box.tsv"
{
  echo "# Critical box size of the HCS shear instability (scripts/critical_box.sh; base options $opts)"
  echo "# units: lengths in l = v0/nu, rates in nu (scaled frame; the shear amplitude grows where rate > 0)"
  echo "# columns: L box length; k = 2 pi/L; rate, rate_err measured s(k_1) (jackknife over replicas); ns_rate the NS shear mode at k; boltz_rate the Boltzmann mode (degree 4, from the run); flags of the run"
  printf "L\tk\trate\trate_err\tns_rate\tboltz_rate\tflags\n"
  for L in $boxes; do
    awk -F'\t' -v L="$L" '!/^#/ && $7 == "shear" && $8 == 1 { printf "%s\t%s\t%s\t%s\t%s\t%s\t%s\n", L, $9, $10, $11, $13, $14, $22 }' "$out/L$L.tsv"
  done
} > "$res"
nsLc=$(sed -n 's/.*critical box length L_c = \([0-9.eE+-]*\) l.*/\1/p' "$out/L$(echo $boxes | cut -d' ' -f1).tsv" | head -n 1)
kb=$(awk -F'\t' '!/^#/ && $10 == "shear" { if (pk != "" && pr > 0 && $11 <= 0) { printf "%.5f", pk + ($9 - pk) * pr / (pr - $11); exit } pk = $9; pr = $11 }' "$out/boltzmann.tsv")
awk -F'\t' -v nsLc="$nsLc" -v kb="$kb" 'NR > 1 && !/^#/ && !/^L/ {
    w = 1 / ($4 * $4); x = -$2 * $2; S += w; Sx += w * x; Sy += w * $3; Sxx += w * x * x; Sxy += w * x * $3; n++
    k[n] = $2; s[n] = $3; e[n] = $4 }
  END {
    D = S * Sxx - Sx * Sx; a = (Sxx * Sy - Sx * Sxy) / D; b = (S * Sxy - Sx * Sy) / D
    Caa = Sxx / D; Cbb = S / D; Cab = -Sx / D
    if (a <= 0 || b <= 0) { print "# fit: no zero of a - b k^2 (a = " a ", b = " b "): no critical box measured"; exit }
    kc = sqrt(a / b); Ja = 0.5 / sqrt(a * b); Jb = -0.5 * sqrt(a) / (b * sqrt(b))
    ekc = sqrt(Ja * Ja * Caa + Jb * Jb * Cbb + 2 * Ja * Jb * Cab); pi = atan2(0, -1)
    for (i = 1; i <= n; i++) chi2 += ((s[i] - a + b * k[i] * k[i]) / e[i]) ^ 2
    printf "# fit s = a - b k^2 over %d boxes: a = %.5f +- %.5f, b = %.4f +- %.4f, chi2 = %.2f for %d degrees of freedom\n", n, a, sqrt(Caa), b, sqrt(Cbb), chi2, n - 2
    printf "# measured k_c l = %.4f +- %.4f, L_c = %.2f +- %.2f l\n", kc, ekc, 2 * pi / kc, 2 * pi / (kc * kc) * ekc
    printf "# NS (exact coefficients): L_c = %s l; Boltzmann shear mode (degree 12): k_c l = %s, L_c = %.2f l\n", nsLc, kb, 2 * pi / kb
  }' "$res" >> "$res"
cat "$res"
