#!/bin/sh
# Derived columns of `immix dsmc` recomputed here from the printed columns and the options
# (short runs; the statistics themselves are tested elsewhere):
#   D_D0_eq52 = (2 mu_21/d) gamma/(nu_D + lambda0/2) (seed eq. 5.2), D_D0_eq52_err the same
#   times gamma_err, with mu_21 = m2/(m1+m2) = 1/(1+mu), nu_D = (1 + beta_12)/(2d),
#   beta_12 = 2 mu_21 (1 + alpha12) - 1 (eq. 2.20), lambda0 = lambda_2^(0) = -(1 - alpha22^2)/(2d)
#   in the disordered phase (eq. 3.20.1) and lambda_1^(0) = -(1 + beta_12)(3 - beta_12)/(4d) in
#   the ordered phase (eq. 3.21.1), at asymmetric mass ratios (mu = 1 cannot tell mu_21 from
#   mu_12), both phases, d = 2 and 3.  Prints "N passed, M failed".
cd "$(dirname "$0")/.." || exit 1
. tests/cli_lib.sh
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1

# eq52 D MU A11 A22 A12 WANT_PHASE
eq52() {
  d=$1 mu=$2 a11=$3 a22=$4 a12=$5 ph=$6
  $B dsmc -d "$d" -alpha11 "$a11" -alpha22 "$a22" -alpha12 "$a12" -mu "$mu" -x1 0.02 -N 1000 -tau_equil 2 -tau_sample 5 -replicas 2 -seed 3 -dsmc_track 0 -table_digits 17 -o "$tmp/t.tsv" 2> "$tmp/err"
  res=$(grep -v '^#' "$tmp/t.tsv" | awk -F'\t' -v d="$d" -v mu="$mu" -v a22="$a22" -v a12="$a12" -v ph="$ph" '
    NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
    NR == 2 {
      mu21 = 1 / (1 + mu); b12 = 2 * mu21 * (1 + a12) - 1; nuD = (1 + b12) / (2 * d)
      l0 = ($c["phase"] == "ordered") ? -(1 + b12) * (3 - b12) / (4 * d) : -(1 - a22 * a22) / (2 * d)
      f = 2 * mu21 / d / (nuD + l0 / 2)
      w = f * $c["gamma"]; we = f * $c["gamma_err"]; g = $c["D_D0_eq52"]; ge = $c["D_D0_eq52_err"]
      e = g - w; if (e < 0) e = -e; ee = ge - we; if (ee < 0) ee = -ee
      if ($c["phase"] != ph) print "phase " $c["phase"] ", want " ph
      else if (!(w > 0) || e > 1e-13 * w || ee > 1e-13 * we) printf "D_D0_eq52 %s +- %s, eq. 5.2 from gamma %s +- %s gives %.17g +- %.17g\n", g, ge, $c["gamma"], $c["gamma_err"], w, we
      else printf "ok %.10g\n", w
    }')
  case "$res" in
    ok*) ok "dsmc d = $d mu = $mu ($ph): D_D0_eq52 and its error = eq. 5.2 from the printed gamma (${res#ok })";;
    *) bad "dsmc d = $d mu = $mu: $res $(head -c 200 "$tmp/err")";;
  esac
}
eq52 2 2 0.9 0.6 0.9 disordered
eq52 2 0.3 0.9 0.6 0.9 disordered
eq52 3 0.5 0.8 0.8 0.8 disordered
eq52 2 15 0.9 0.6 0.9 ordered
eq52 2 0.02 0.9 0.6 0.9 ordered
finish cli_dsmc_columns
