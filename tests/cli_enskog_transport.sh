#!/bin/sh
# immix transport -collision hard_spheres -packing_fraction phi (docs/enskog.md): the Enskog
# coefficients with their kinetic / collisional split, bulk viscosity and zeta_U, units in the
# header; one species against Garzo-Dufty 1999 closed forms computed here (awk); split
# parts add up; phi = 0 stays on the dilute table; bad input refused with one line.
cd "$(dirname "$0")/.." || exit 1
. tests/cli_lib.sh
$B transport -collision hard_spheres -species 1 -alpha 0.7 -packing_fraction 0.3 > "$tmp/one" 2> "$tmp/err" && ok "one species phi = 0.3: runs" || bad "one species failed: $(head -c 300 "$tmp/err")"
grep -q "^# shear viscosity \[nT/nu_HS\]" "$tmp/one" && grep -q "^# bulk viscosity" "$tmp/one" && grep -q "^# zeta_U" "$tmp/one" && ok "header names units, bulk viscosity, zeta_U" || bad "header lines missing"
# GD99 (d = 3, c = 0): eta* = eta_k*(1 + (4/5) phi chi (1+a)) + (3/5) kappa*, in units of eta_0 = (5/16) sqrt(2/pi)
awk -v a=0.7 -v f=0.3 '
  /^# shear viscosity/ { eta = $6; etak = $8; etac = $10 }
  /^# bulk viscosity/  { kb = $5 }
  /^# pressure/        { p = $5 }
  END {
    pi = atan2(0, -1); chi = (1 - f/2)/(1 - f)^3; xi = f*chi; e0 = 5/16*sqrt(2/pi)
    zs = 5/12*chi*(1 - a*a); nue = chi*(3 - a)*(1 + a)/4
    ek = (1 - 0.4*(1 + a)*(1 - 3*a)*xi)/(nue - zs/2); k = 128/(5*pi)*f*xi*(1 + a)
    want = (ek*(1 + 0.8*xi*(1 + a)) + 0.6*k)*e0
    ok = (eta - want)^2 < (1e-8*want)^2 && (kb - k*e0)^2 < (1e-8*kb)^2 && (p - 1 - 2*(1 + a)*xi)^2 < 1e-16 && (etak + etac - eta)^2 < (1e-8*eta)^2
    exit ok ? 0 : 1 }' "$tmp/one" && ok "one species: eta, bulk viscosity, p = GD99 closed forms (1e-8, the 10 printed digits)" || bad "one species: not GD99: $(grep '^# [spb]' "$tmp/one")"
# binary: species rows and their sum
$B transport -collision hard_spheres -mu 2 -x1 0.3 -diameters 1.5,1 -alpha 0.8 -packing_fraction 0.25 > "$tmp/bin" 2> "$tmp/err" && ok "binary phi = 0.25: runs" || bad "binary failed: $(head -c 300 "$tmp/err")"
awk '/^# shear viscosity/ { ek = $8 } /^# conductivity/ { lk = $10 } !/^#/ { se += $3; sd += $4; sl += $5 }
     END { exit ((se - ek)^2 < (1e-8*ek)^2 && sd^2 < 1e-16 && (sl - lk)^2 < (1e-8*lk)^2) ? 0 : 1 }' "$tmp/bin" && ok "binary: sum eta_i = eta_kin, sum D^T_i = 0, sum lambda_i = lambda_kin" || bad "binary: partial sums wrong"
# phi = 0: the dilute s-species table, unchanged
$B transport -collision hard_spheres -mu 2 -x1 0.3 > "$tmp/a"; $B transport -collision hard_spheres -mu 2 -x1 0.3 -packing_fraction 0 > "$tmp/b"
grep -v '^# options' "$tmp/a" > "$tmp/a2"; grep -v '^# options' "$tmp/b" > "$tmp/b2"
cmp -s "$tmp/a2" "$tmp/b2" && grep -q '^d	' "$tmp/a" && ok "-packing_fraction 0 = the dilute table" || bad "-packing_fraction 0 changes the dilute table"
# refused, one line each
refused() { # what, expected text, command...
  w=$1; t=$2; shift 2
  "$@" > "$tmp/o" 2> "$tmp/e"; rc=$?
  [ $rc -ne 0 ] && grep -q -- "$t" "$tmp/e" && [ "$(wc -l < "$tmp/e")" -le 2 ] && ! grep -q '^d	' "$tmp/o" && ok "$w refused" || bad "$w: rc $rc, $(head -c 300 "$tmp/e")"
}
refused "plain model with phi > 0" "applies to -collision hard_spheres only" $B transport -packing_fraction 0.2
refused "Sonine order 2 with phi > 0" "Sonine order 1 only" $B transport -collision hard_spheres -sonine_order 2 -packing_fraction 0.2
refused "d = 2 Enskog transport" "d = 3 only" $B transport -collision hard_spheres -d 2 -packing_fraction 0.2
refused "phi = 1" "packing fraction" $B transport -collision hard_spheres -packing_fraction 1
refused "d = 4 with phi > 0" "no pair correlation" $B transport -collision hard_spheres -d 4 -packing_fraction 0.1
# immix enskog-table: the SI grid; one species against GD99 in SI (eta_0 = (5/(16 sigma^2)) sqrt(m T/pi))
$B enskog-table -sigma_m 1e-3 -rho_s 2500 -restitution 0.8 -phi_min 0.1 -phi_max 0.4 -phi_n 4 -T_min 1e-9 -T_max 1e-7 -T_n 3 -o "$tmp/tab" 2> "$tmp/err" && ok "enskog-table: runs" || bad "enskog-table failed: $(head -c 300 "$tmp/err")"
[ "$(grep -vc '^#' "$tmp/tab")" = 12 ] && grep -q '^# units: .*\[Pa s\]' "$tmp/tab" && ok "enskog-table: 4 x 3 grid rows, units in the header" || bad "enskog-table: $(grep -vc '^#' "$tmp/tab") rows"
awk -v a=0.8 'BEGIN { pi = atan2(0, -1); m = 2500*pi/6*1e-9; bad = 0; n = 0 }
  !/^#/ { f = $1; T = $2; chi = (1 - f/2)/(1 - f)^3; xi = f*chi; e0 = 5/(16*1e-6)*sqrt(m*T/pi)
          zs = 5/12*chi*(1 - a*a); nue = chi*(3 - a)*(1 + a)/4
          ek = (1 - 0.4*(1 + a)*(1 - 3*a)*xi)/(nue - zs/2); k = 128/(5*pi)*f*xi*(1 + a); w = (ek*(1 + 0.8*xi*(1 + a)) + 0.6*k)*e0
          p = 6*f/(pi*1e-9)*T*(1 + 2*(1 + a)*xi); n++
          if ((($4 - w)/w)^2 > 1e-16 || (($3 - p)/p)^2 > 1e-16) bad++ }
  END { exit !(n == 12 && bad == 0) }' "$tmp/tab" && ok "enskog-table: one species eta and p = GD99 in SI at all 12 points (1e-8, the 10 printed digits)" || bad "enskog-table: not GD99: $(grep -v '^#' "$tmp/tab" | head -2)"
$B enskog-table -species 2 -sigma_m 1e-3,2e-3 -rho_s 2500,2500 -solids_fractions 0.3,0.7 -phi_n 2 -T_n 1 > "$tmp/tab2" 2> "$tmp/err" && awk '!/^#/ { n++; d = $9 + $10; if (d < 0) d = -d; a = $9 < 0 ? -$9 : $9; if (a == 0 || d > 1e-12 * a) bad++ } END { exit !(n == 2 && !bad) }' "$tmp/tab2" && ok "enskog-table binary: 2 rows, DT_1 + DT_2 = 0 (sum of mass fluxes)" || bad "enskog-table binary: $(cat "$tmp/err" "$tmp/tab2" | head -c 400)"
refused "enskog-table without -sigma_m" "sigma_m is required" $B enskog-table -rho_s 2500
refused "enskog-table shares not summing to 1" "must sum to 1" $B enskog-table -species 2 -sigma_m 1e-3,2e-3 -rho_s 2500,2500 -solids_fractions 0.3,0.6
refused "enskog-table phi_max >= 1" "phi_max" $B enskog-table -sigma_m 1e-3 -rho_s 2500 -phi_max 1
# -help lists every option of enskog-table (nothing is required then); -o goes through the safe
# write: a target in a missing directory fails with one line and leaves no file behind
help_lists enskog-table -species -sigma_m -rho_s -restitution -solids_fractions -phi_min -phi_max -phi_n -T_min -T_max -T_n -o
$B enskog-table -sigma_m 1e-3 -rho_s 2500 -phi_n 2 -T_n 1 -o "$tmp/nodir/tab" > /dev/null 2> "$tmp/err"; rc=$?
[ $rc -ne 0 ] && [ "$(wc -l < "$tmp/err")" -eq 1 ] && [ ! -e "$tmp/nodir" ] && ok "enskog-table -o into a missing directory: one line ($(cat "$tmp/err"))" || bad "enskog-table -o missing dir: rc $rc, $(head -c 200 "$tmp/err")"
finish cli_enskog_transport
