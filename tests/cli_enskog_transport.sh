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
refused "plain model with phi > 0" "needs -collision hard_spheres" $B transport -packing_fraction 0.2
refused "Sonine order 2 with phi > 0" "Sonine order 1 only" $B transport -collision hard_spheres -sonine_order 2 -packing_fraction 0.2
refused "d = 2 Enskog transport" "d = 3 only" $B transport -collision hard_spheres -d 2 -packing_fraction 0.2
refused "phi = 1" "packing fraction" $B transport -collision hard_spheres -packing_fraction 1
refused "d = 4 with phi > 0" "no pair correlation" $B transport -collision hard_spheres -d 4 -packing_fraction 0.1
finish cli_enskog_transport
