#!/bin/sh
# Columns of the hcs, transport, spectrum and spatial tables that the program derives (or
# copies from the library) recomputed here from the options, the seed's closed forms and the
# other printed columns (17-digit tables), row by row, over sweeps through both phases, tracer
# and finite x1.  These are the independent checks named in tests/reference/README.md for the
# columns the stored reference tables guard; the library's values themselves are established
# by the C tests named there.  Prints "N passed, M failed".
#   hcs:  state columns = the options; p1 + p2 = 1; E1_E = p1; finite x1: gamma = x2 p1/(x1 p2);
#         mu_minus, mu_plus = eq. 3.21; phase = disordered iff mu_minus < mu < mu_plus;
#         relax_rate = |lambda1^(0) - lambda2^(0)| (eqs. 3.20.1, 3.21.1); tracer: lambda =
#         lambda2^(0) (disordered) or lambda1^(0) (ordered), gamma = inf in the ordered phase
#         and eq. 3.22 in the disordered one, Lambda4_2 = eq. 3.26 where steady; fourth = steady
#         iff xi < 0; critical = near iff |ln(mu/mu_pm)| < 0.01 (the default -near_critical)
#   transport: eta = eta1 + eta2, Dpp = Dpp1 + Dpp2, L = L1 + L2, kappa = kappa1 + kappa2;
#         D_D0 = D/D0, D0 = d/(2 mbar) (eq. 5.1); Dp_Dp0 = Dp/Dp0, Dp0 = d (1 - mu^2)/2;
#         eta_etadis = eta/eta_dis (eq. 4.16); zeta_U = varpi1 = varpi2 = 0 (T.10.4);
#         lambda, p1, phase = those of immix hcs; dp1_dx1, dlambda_dx1 = central differences
#         of immix hcs's p1 and lambda in x1; D_Del, Dp_Dpel, eta_etael = ratios to immix
#         transport at all alpha = 1; disordered tracer limit: Dself_D0 = D_D0 (docs)
#   spectrum: modes: gap = hydro_min - kinetic_max, hydro_min = smallest re of the hydrodynamic modes,
#         kinetic_max = largest re of the kinetic modes of the point, frozen = re + degree
#         lambda/2 (temperature mode: lambda); blocks: separation = hydro - kinetic,
#         sep_hydro_min = smallest hydro rate - kinetic, driver = density (1,1), momentum (2,2),
#         temperature (3,1), (2,0) (docs/spectrum.md), sep_driver = rate of that mode in the modes
#         table - kinetic; lambda, phase, mu_minus, mu_plus = immix hcs's; moments: degree 4 M1, M2, xi = immix hcs's
#         Lambda4_1, Lambda4_2, xi; steady = yes iff degree <= max_degree
#   spatial: k on the linear grid k_max j/(k_n - 1); c2 = (re - s0)/k^2, ns_c2 = (ns_re - s0)/k^2 (k > 0), s0 = the row's k = 0 value
cd "$(dirname "$0")/.." || exit 1
. tests/cli_lib.sh
D17="-table_digits 17"
rows() { grep -v '^#' "$1"; }
# verdict NAME FILE: awk printed "ok N" or a message
verdict() { case "$2" in ok*) ok "$1 (${2#ok })";; *) bad "$1: $2";; esac; }

# ---------------------------------------------------------------- hcs
HCS_AWK='
function abs(x) { return x < 0 ? -x : x }
function near(a, b, r) { return abs(a - b) <= r * (abs(b) + 1e-300) + 1e-15 }
NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
{
  mu = $c["mu"]; x1 = $c["x1"]; a11 = $c["alpha11"]; a22 = $c["alpha22"]; a12 = $c["alpha12"]; d = $c["d"]
  n++
  if (d != D || a11 != A11 || a22 != A22 || a12 != A12 || (X1 != "sweep" && x1 != X1)) { msg = "state columns differ from the options in row " n; exit }
  p1 = $c["p1"]; p2 = $c["p2"]
  if (!near(p1 + p2, 1, 1e-14)) { msg = "p1 + p2 = " p1 + p2; exit }
  if (!near($c["E1_E"], p1, 1e-15)) { msg = "E1_E " $c["E1_E"] " != p1 " p1; exit }
  mu21 = 1 / (1 + mu); b12 = 2 * mu21 * (1 + a12) - 1; b21 = 2 * (mu / (1 + mu)) * (1 + a12) - 1
  r = sqrt((1 + a22 * a22) / 2); mum = (a12 - r) / (1 + r); mup = (a12 + r) / (1 - r)
  if (!near($c["mu_minus"], mum, 1e-13)) { msg = "mu_minus " $c["mu_minus"] " vs eq. 3.21 " mum; exit }
  if (a22 < 1 && !near($c["mu_plus"], mup, 1e-13)) { msg = "mu_plus " $c["mu_plus"] " vs eq. 3.21 " mup; exit }
  dis = (mu > mum && (a22 == 1 || mu < mup)); ph = dis ? "disordered" : "ordered"
  if ($c["phase"] != ph) { msg = "phase " $c["phase"] " at mu = " mu ", eq. 3.21 gives " ph; exit }
  l1 = -(1 + b12) * (3 - b12) / (4 * d); l2 = -(1 - a22 * a22) / (2 * d)
  if (!near($c["relax_rate"], abs(l1 - l2), 1e-13)) { msg = "relax_rate " $c["relax_rate"] " vs |lambda1^(0) - lambda2^(0)| " abs(l1 - l2); exit }
  dc = 1e300; if (mum > 0) dc = abs(log(mu / mum)); if (a22 < 1 && abs(log(mu / mup)) < dc) dc = abs(log(mu / mup))
  if ($c["critical"] != (dc < 0.01 ? "near" : "no")) { msg = "critical " $c["critical"] " at |ln(mu/mu_pm)| = " dc; exit }
  xi = $c["xi"]
  if ($c["fourth"] == "steady" && !(xi < 0)) { msg = "fourth steady with xi = " xi; exit }
  if (xi < 0 && $c["fourth"] != "steady") { msg = "xi = " xi " < 0 but fourth " $c["fourth"]; exit }
  if (X1 == 0) {
    if (!near($c["lambda"], dis ? l2 : l1, 1e-13)) { msg = "tracer lambda " $c["lambda"] " vs " (dis ? l2 : l1); exit }
    g = (1 + b12) * (1 + b21) / ((1 + b12) * (3 - b12) + 2 * (a22 * a22 - 1))
    cg = ((1 + b12) * (3 - b12) + 2 * abs(a22 * a22 - 1)) / abs((1 + b12) * (3 - b12) + 2 * (a22 * a22 - 1)) # condition of the denominator
    if (dis && !near($c["gamma"], g, 1e-14 * cg + 1e-14)) { msg = sprintf("tracer gamma %s vs eq. 3.22 %.17g (condition %g)", $c["gamma"], g, cg); exit }
    if (!dis && $c["gamma"] != "inf") { msg = "ordered tracer gamma " $c["gamma"]; exit }
    if (dis && $c["Lambda4_2"] != "inf") {
      m12 = mu / (1 + mu)
      L = d * (d + 2) / 4 * m12 * m12 * (3 * a22 * a22 - 6 * a22 + 4 * d - 1) / (6 * a22 - 3 * a22 * a22 + 4 * d - 7)
      if (!near($c["Lambda4_2"], L, 1e-13)) { msg = "tracer Lambda4_2 " $c["Lambda4_2"] " vs eq. 3.26 " L; exit }
      nL++
    }
  } else if (!near($c["gamma"], (1 - x1) * p1 / (x1 * p2), 1e-12)) { msg = "gamma " $c["gamma"] " vs x2 p1/(x1 p2)"; exit }
  nd += dis
}
END { if (msg) print msg; else if (n < 5) print "only " n " rows"; else printf "ok %d rows, %d disordered, %d Lambda4_2 by eq. 3.26\n", n, nd, nL }'
hcs_cols() { # d a11 a22 a12 x1 sweep-options...
  d=$1 a11=$2 a22=$3 a12=$4 x1=$5; shift 5
  $B hcs -d "$d" -alpha11 "$a11" -alpha22 "$a22" -alpha12 "$a12" -x1 "$x1" "$@" $D17 2> "$tmp/err" | grep -v '^#' > "$tmp/h.tsv"
  verdict "hcs d = $d alpha = $a11,$a22,$a12 x1 = $x1 $*: derived columns" "$(awk -F'\t' -v D="$d" -v A11="$a11" -v A22="$a22" -v A12="$a12" -v X1="$x1" "$HCS_AWK" "$tmp/h.tsv") $(head -c 200 "$tmp/err")"
}
# mu through both critical mass ratios (fig. 3 system: 0.041, 9.833) and near them
SW="-sweep mu -sweep_min 0.01 -sweep_max 40 -sweep_log -sweep_n 41"
hcs_cols 2 0.9 0.6 0.9 0 $SW
hcs_cols 2 0.9 0.6 0.9 0.3 $SW
hcs_cols 3 0.8 0.8 0.8 0 $SW
hcs_cols 3 0.7 0.9 0.6 0.05 $SW
hcs_cols 2 0.9 0.6 0.9 0 -sweep mu -sweep_min 9.7 -sweep_max 9.95 -sweep_n 11

# ---------------------------------------------------------------- transport
TR_AWK='
function abs(x) { return x < 0 ? -x : x }
function fin(v) { return v != "inf" && v != "-inf" && v != "-" }
function near(a, b, r, t) { return abs(a - b) <= r * (abs(b) + t) + 1e-300 }
FNR == 1 { f++; for (i = 1; i <= NF; i++) c[f, $i] = i; next }
f == 1 { n++; for (k in want) ; for (i = 1; i <= NF; i++) T[n, i] = $i; next }  # transport
f == 2 { m2++; for (i = 1; i <= NF; i++) E[m2, i] = $i; next }                 # transport, all alpha = 1
f == 3 { m3++; for (i = 1; i <= NF; i++) H[m3, i] = $i; next }                 # hcs at x1
f == 4 { m4++; for (i = 1; i <= NF; i++) P[m4, i] = $i; next }                 # hcs at x1 + h
f == 5 { m5++; for (i = 1; i <= NF; i++) M[m5, i] = $i; next }                 # hcs at x1 - h
END {
  if (n < 3 || m2 != n || m3 != n || (X1 > 0 && (m4 != n || m5 != n))) { print "row counts " n " " m2 " " m3 " " m4 " " m5; exit }
  split("eta eta1 eta2 Dpp Dpp1 Dpp2 L L1 L2 kappa kappa1 kappa2", S, " ")
  for (r = 1; r <= n; r++) {
    mu = T[r, c[1, "mu"]]; d = T[r, c[1, "d"]]; a22 = T[r, c[1, "alpha22"]]
    for (s = 1; s <= 12; s += 3) {
      tot = T[r, c[1, S[s]]]; p = T[r, c[1, S[s + 1]]]; q = T[r, c[1, S[s + 2]]]
      if (fin(tot) && fin(p) && fin(q) && !near(tot, p + q, 1e-14, abs(p) + abs(q))) { print S[s] " = " tot " != " S[s + 1] " + " S[s + 2] " at mu = " mu; exit }
      if (!fin(tot) && fin(p) && fin(q)) { print S[s] " = " tot " with finite parts at mu = " mu; exit }
    }
    mbar = mu / (1 + mu); D = T[r, c[1, "D"]]
    if (fin(D) && !near(T[r, c[1, "D_D0"]], D * 2 * mbar / d, 1e-14, 0)) { print "D_D0 " T[r, c[1, "D_D0"]] " vs D/D0 at mu = " mu; exit }
    Dp = T[r, c[1, "Dp"]]; Dp0 = d * (1 - mu * mu) / 2
    if (fin(Dp) && Dp != 0 && Dp0 != 0 && !near(T[r, c[1, "Dp_Dp0"]], Dp / Dp0, 1e-14, 0)) { print "Dp_Dp0 vs Dp/Dp0 at mu = " mu; exit }
    ed = 4 * d * (d + 2) / (2 * (1 - a22 * a22) + d * (1 + a22) * (3 + a22)); eta = T[r, c[1, "eta"]]
    if (fin(eta) && !near(T[r, c[1, "eta_etadis"]], eta / ed, 1e-14, 0)) { print "eta_etadis vs eta/eq. 4.16 at mu = " mu; exit }
    for (s = 0; s < 3; s++) { v = T[r, c[1, s == 0 ? "zeta_U" : "varpi" s]]; if (abs(v) > 1e-12) { print "zeta_U/varpi not 0 at mu = " mu ": " v; exit } }
    if (!near(T[r, c[1, "lambda"]], H[r, c[3, "lambda"]], 1e-13, 1e-15) || !near(T[r, c[1, "p1"]], H[r, c[3, "p1"]], 1e-13, 1e-15) || T[r, c[1, "phase"]] != H[r, c[3, "phase"]]) { print "lambda/p1/phase differ from immix hcs at mu = " mu; exit }
    if (X1 > 0) {
      fd = (P[r, c[4, "p1"]] - M[r, c[5, "p1"]]) / (2 * HX); fl = (P[r, c[4, "lambda"]] - M[r, c[5, "lambda"]]) / (2 * HX)
      if (abs(T[r, c[1, "dp1_dx1"]] - fd) > 1e-6 * abs(fd) + 1e-9) { print "dp1_dx1 " T[r, c[1, "dp1_dx1"]] " vs central difference " fd " at mu = " mu; exit }
      if (abs(T[r, c[1, "dlambda_dx1"]] - fl) > 1e-6 * abs(fl) + 1e-9) { print "dlambda_dx1 " T[r, c[1, "dlambda_dx1"]] " vs central difference " fl " at mu = " mu; exit }
    } else if (T[r, c[1, "phase"]] == "disordered" && fin(D) && !near(T[r, c[1, "Dself_D0"]], T[r, c[1, "D_D0"]], 1e-10, 0)) { print "tracer disordered Dself_D0 " T[r, c[1, "Dself_D0"]] " != D_D0 at mu = " mu; exit }
    split("D Dp eta", Q, " "); split("D_Del Dp_Dpel eta_etael", R, " ")
    for (s = 1; s <= 3; s++) {
      a = T[r, c[1, Q[s]]]; b = E[r, c[2, Q[s]]]; v = T[r, c[1, R[s]]]
      if (fin(a) && fin(b) && b != 0 && !near(v, a / b, 1e-14, 0)) { print R[s] " " v " vs " Q[s] "/" Q[s] "(alpha = 1) " a / b " at mu = " mu; exit }
    }
    nd += (T[r, c[1, "phase"]] == "disordered")
  }
  printf "ok %d rows, %d disordered\n", n, nd
}'
tr_cols() { # d a x1 sweep...
  d=$1 a=$2 x1=$3; shift 3
  h=1e-5
  st="-d $d -alpha11 $a -alpha22 $a -alpha12 $a"
  tr=; [ "$x1" = 0 ] && tr=-tracer
  $B transport $st -x1 "$x1" $tr -elastic_reference "$@" $D17 2> "$tmp/err" | grep -v '^#' > "$tmp/t.tsv"
  $B transport -d "$d" -alpha 1 -x1 "$x1" $tr "$@" $D17 2>> "$tmp/err" | grep -v '^#' > "$tmp/e.tsv"
  $B hcs $st -x1 "$x1" "$@" $D17 2>> "$tmp/err" | grep -v '^#' > "$tmp/h0.tsv"
  if [ "$x1" != 0 ]; then
    xp=$(awk -v x="$x1" -v h=$h 'BEGIN { printf "%.17g", x + h }'); xm=$(awk -v x="$x1" -v h=$h 'BEGIN { printf "%.17g", x - h }')
    $B hcs $st -x1 "$xp" "$@" $D17 2>> "$tmp/err" | grep -v '^#' > "$tmp/hp.tsv"
    $B hcs $st -x1 "$xm" "$@" $D17 2>> "$tmp/err" | grep -v '^#' > "$tmp/hm.tsv"
  else : > "$tmp/hp.tsv"; : > "$tmp/hm.tsv"; fi
  verdict "transport d = $d alpha = $a x1 = $x1 $*: derived columns" "$(awk -F'\t' -v X1="$x1" -v HX=$h "$TR_AWK" "$tmp/t.tsv" "$tmp/e.tsv" "$tmp/h0.tsv" "$tmp/hp.tsv" "$tmp/hm.tsv") $(head -c 200 "$tmp/err")"
}
TSW="-sweep mu -sweep_min 0.05 -sweep_max 20 -sweep_log -sweep_n 13"
tr_cols 3 0.8 0 $TSW
tr_cols 3 0.8 0.2 $TSW
tr_cols 2 0.7 0.4 $TSW

# ---------------------------------------------------------------- spectrum
SPM_AWK='
function abs(x) { return x < 0 ? -x : x }
function near(a, b, t) { return abs(a - b) <= t }
NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
{
  n++; lam = $c["lambda"]; q = $c["degree"]; re = $c["re"]; key = $c["mu"]
  if ($c["mode"] == "temperature") { if (!near($c["frozen"], lam, 1e-15)) { msg = "frozen of the temperature mode " $c["frozen"] " != lambda " lam; exit } }
  else if (!near($c["frozen"], re + 0.5 * q * lam, 1e-14)) { msg = "frozen " $c["frozen"] " != re + degree lambda/2 at mu = " key; exit }
  if ($c["kind"] == "kinetic" && (!(key in km) || re > km[key])) km[key] = re
  if ($c["kind"] == "hydrodynamic" && (!(key in hh) || re < hh[key])) hh[key] = re
  kmax[key] = $c["kinetic_max"]; gap[key] = $c["gap"]; hm[key] = $c["hydro_min"]
}
END {
  if (msg) { print msg; exit }
  for (k in km) { np++
    if (!near(kmax[k], km[k], 1e-15)) { print "kinetic_max " kmax[k] " != largest kinetic re " km[k] " at mu = " k; exit }
    if (!near(hm[k], hh[k], 1e-15)) { print "hydro_min " hm[k] " != smallest hydrodynamic re " hh[k] " at mu = " k; exit }
    if (!near(gap[k], hm[k] - kmax[k], 1e-14)) { print "gap != hydro_min - kinetic_max at mu = " k; exit }
  }
  printf "ok %d modes at %d points\n", n, np
}'
SPB_AWK='
function abs(x) { return x < 0 ? -x : x }
FNR == 1 { f++; for (i = 1; i <= NF; i++) c[f, $i] = i; next }
f == 1 { if ($c[1, "kind"] == "hydrodynamic") rate[$c[1, "mu"], $c[1, "mode"]] = $c[1, "re"]; next }  # the modes table
{ n++; key = $c[2, "mu"]; row[n] = $0; mk[n] = key; q = $c[2, "degree"]; l = $c[2, "ell"]
  if ($c[2, "hydro"] != "-" && (!(key in hh) || $c[2, "hydro"] < hh[key])) hh[key] = $c[2, "hydro"]
  if ($c[2, "hydro"] != "-" && $c[2, "kinetic"] != "-" && abs($c[2, "separation"] - ($c[2, "hydro"] - $c[2, "kinetic"])) > 1e-14) { print "separation != hydro - kinetic in row " n; bad = 1; exit }
  drv = (q == 1 && l == 1) ? "density" : ((q == 2 && l == 2) ? "momentum" : (((q == 3 && l == 1) || (q == 2 && l == 0)) ? "temperature" : "-"))
  if ($c[2, "driver"] != drv) { print "driver " $c[2, "driver"] " of block (" q "," l "), docs/spectrum.md: " drv; bad = 1; exit }
  if (drv != "-" && $c[2, "kinetic"] != "-") { nd++
    if (!((key, drv) in rate)) { print "no hydrodynamic " drv " mode in the modes table at mu = " key; bad = 1; exit }
    if (abs($c[2, "sep_driver"] - (rate[key, drv] - $c[2, "kinetic"])) > 1e-14) { print "sep_driver != rate of the " drv " mode - kinetic in row " n; bad = 1; exit } }
}
END { if (bad) exit
  for (r = 1; r <= n; r++) { split(row[r], F, "\t")
    if (F[c[2, "kinetic"]] != "-") { ns++; if (abs(F[c[2, "sep_hydro_min"]] - (hh[mk[r]] - F[c[2, "kinetic"]])) > 1e-14) { print "sep_hydro_min != smallest hydro rate - kinetic in row " r; exit } } }
  printf "ok %d blocks, %d with a kinetic rate, %d with a driver\n", n, ns, nd }'
SPO_AWK='
function abs(x) { return x < 0 ? -x : x }
FNR == 1 { f++; for (i = 1; i <= NF; i++) c[f, $i] = i; next }
f == 1 { h[$c[1, "mu"]] = $0; next }
{ n++; split(h[$c[2, "mu"]], H, "\t")
  split("lambda phase mu_minus mu_plus", C, " ")
  for (s = 1; s <= 4; s++) { a = $c[2, C[s]]; b = H[c[1, C[s]]]; if (a != b && (C[s] == "phase" || abs(a - b) > 1e-13 * (abs(b) + 1e-15))) { print C[s] " " a " vs immix hcs " b " at mu = " $c[2, "mu"]; exit } }
  if (($c[2, "steady"] == "yes") != ($c[2, "degree"] <= $c[2, "max_degree"])) { print "steady " $c[2, "steady"] " at degree " $c[2, "degree"] ", max_degree " $c[2, "max_degree"]; exit }
  if ($c[2, "degree"] == 4) { m++
    split("M1 Lambda4_1 M2 Lambda4_2 xi xi", P, " ")
    for (s = 1; s <= 6; s += 2) { a = $c[2, P[s]]; b = H[c[1, P[s + 1]]]
      if (a == "inf" || b == "inf") { if (P[s] != "xi" && a != b && $c[2, "steady"] == "yes") { print P[s] " " a " vs hcs " b; exit } continue }
      if (abs(a - b) > 1e-11 * (abs(b) + 1e-12)) { print P[s] " " a " vs hcs " P[s + 1] " " b " at mu = " $c[2, "mu"]; exit } }
  }
}
END { printf "ok %d moment rows, %d at degree 4\n", n, m }'
SP="-d 3 -alpha 0.8 -x1 0.05 -sweep mu -sweep_min 0.1 -sweep_max 20 -sweep_log -sweep_n 5"
$B spectrum $SP -degree 4 $D17 2> "$tmp/err" | grep -v '^#' > "$tmp/s.tsv"
verdict "spectrum modes $SP: frozen, hydro_min, kinetic_max, gap" "$(awk -F'\t' "$SPM_AWK" "$tmp/s.tsv") $(head -c 200 "$tmp/err")"
$B spectrum $SP -degree 4 -spectrum_table blocks $D17 2> "$tmp/err" | grep -v '^#' > "$tmp/b.tsv"
verdict "spectrum blocks $SP: separation, sep_hydro_min, driver, sep_driver (rates of the modes table)" "$(awk -F'\t' "$SPB_AWK" "$tmp/s.tsv" "$tmp/b.tsv") $(head -c 200 "$tmp/err")"
$B spectrum $SP -spectrum_table moments $D17 2> "$tmp/err" | grep -v '^#' > "$tmp/m.tsv"
$B hcs $SP $D17 2>> "$tmp/err" | grep -v '^#' > "$tmp/hh.tsv"
verdict "spectrum moments $SP: degree 4 = immix hcs Lambda4_1, Lambda4_2, xi; steady iff degree <= max_degree" "$(awk -F'\t' "$SPO_AWK" "$tmp/hh.tsv" "$tmp/m.tsv") $(head -c 200 "$tmp/err")"

# ---------------------------------------------------------------- spatial
SPA_AWK='
function abs(x) { return x < 0 ? -x : x }
NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
{ k = $c["k"]; i = -1; for (j = 0; j < KN; j++) if (k == KMAX * j / (KN - 1)) i = j
  if (i < 0 && k != KMAX) { print "k = " k " is not on the grid k_max j/(k_n - 1)"; exit }
  if (k == 0) next; n++
  if ($c["c2"] != "-" && abs($c["c2"] - ($c["re"] - $c["s0"]) / (k * k)) > 1e-12 * (abs($c["c2"]) + 1e-3)) { print "c2 != (re - s0)/k^2 at k = " k " " $c["mode"]; exit }
  if ($c["ns_c2"] != "-" && $c["ns_re"] != "-" && abs($c["ns_c2"] - ($c["ns_re"] - $c["s0"]) / (k * k)) > 1e-12 * (abs($c["ns_c2"]) + 1e-3)) { print "ns_c2 != (ns_re - s0)/k^2 at k = " k " " $c["mode"]; exit }
  nn += ($c["ns_re"] != "-") }
END { printf "ok %d rows k > 0, %d with a Navier-Stokes value\n", n, nn }'
$B spatial -d 3 -alpha 0.8 -mu 2 -x1 0.2 -k_max 0.2 -k_n 5 $D17 2> "$tmp/err" | grep -v '^#' > "$tmp/x.tsv"
verdict "spatial d = 3 mu = 2 x1 = 0.2: k on the grid, c2, ns_c2 from re, ns_re, s0" "$(awk -F'\t' -v KMAX=0.2 -v KN=5 "$SPA_AWK" "$tmp/x.tsv") $(head -c 200 "$tmp/err")"
finish cli_columns
