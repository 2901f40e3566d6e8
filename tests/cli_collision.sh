#!/bin/sh
# -collision / -sonine_order in immix hcs, transport, spectrum, spatial (docs/collision_models.md):
# -help lists them and the types; -collision maxwell is the default path (same numbers);
# maxwell_improved through the s-species tables (model, units, sigma_i, a2_i in the table)
# with checks that can fail (mechanically equal species = single gas, closed form; a
# diameter changes the improved model, not the plain one); commands a model cannot serve:
# one line naming -collision and the allowed types, exit 1, no table.
cd "$(dirname "$0")/.." || exit 1
. tests/cli_lib.sh
for c in hcs transport spectrum spatial; do
  help_lists $c -collision -sonine_order
  $B $c -help 2>&1 | grep -- "-collision" | grep -q "maxwell_improved" && ok "$c -help names the registered types" || bad "$c -help does not list maxwell_improved"
done
# the default path and -collision maxwell give the same table rows (s = 2 and s = 3)
for c in hcs transport; do
  for st in "-mu 3 -x1 0.3 -alpha 0.8" "-species 3 -masses 1,2,5 -x 0.2,0.3,0.5 -alpha 0.8"; do
    $B $c $st | grep -v '^#' > "$tmp/a"; $B $c $st -collision maxwell | grep -v '^#' > "$tmp/b"
    cmp -s "$tmp/a" "$tmp/b" && [ -s "$tmp/a" ] && ok "$c $st: -collision maxwell = default" || bad "$c $st: -collision maxwell differs from the default"
  done
done
# maxwell_improved: tables for s = 2 and s = 3, with model, units, diameters, a2
for c in hcs transport; do
  for st in "-mu 3 -x1 0.3 -alpha 0.8" "-species 3 -masses 1,2,5 -x 0.2,0.3,0.5 -alpha 0.8 -diameters 1,1.5,2"; do
    $B $c $st -collision maxwell_improved -o "$tmp/i.tsv" 2> "$tmp/err" && ok "$c $st -collision maxwell_improved: table" || bad "$c improved failed: $(head -c 300 "$tmp/err")"
    grep -q "^# collision model: maxwell_improved" "$tmp/i.tsv" && grep -q "^# units: .*nu_HS" "$tmp/i.tsv" && ok "$c improved: model and units nu_HS in the header" || bad "$c improved: no model/units line"
    grep -v '^#' "$tmp/i.tsv" | head -1 | tr '\t' '\n' | grep -qx sigma_1 && ok "$c improved: sigma_i columns" || bad "$c improved: no sigma_1 column"
    grep -qi nan "$tmp/i.tsv" && bad "$c improved: NaN printed" || ok "$c improved: no NaN"
  done
done
$B hcs -mu 3 -x1 0.3 -alpha 0.8 -collision maxwell_improved -o "$tmp/i.tsv"
missing=
for k in 1 2; do grep -v '^#' "$tmp/i.tsv" | head -1 | tr '\t' '\n' | grep -qx a2_$k || missing="$missing a2_$k"; done
if [ -z "$missing" ] && [ -s "$tmp/i.tsv" ]; then ok "hcs improved: a2_i columns"; else bad "hcs improved: no column$missing"; fi
# mechanically equal species (mu = 1, common alpha, equal diameters): one gas, T_i = 1 and
# lambda = -K_d sqrt(2) (1 - alpha^2)/4 (d = 3: K_3 = 8 sqrt(pi)/3)
$B hcs -mu 1 -x1 0.3 -alpha 0.8 -d 3 -collision maxwell_improved > "$tmp/e.tsv"
want=$(awk 'BEGIN{printf "%.15g", -8*sqrt(atan2(0,-1))/3*sqrt(2)*(1-0.64)/4}')
close "$(col "$tmp/e.tsv" lambda)" "$want" 1e-11 && close "$(col "$tmp/e.tsv" T_1)" 1 1e-12 && ok "improved, equal species: lambda $(col "$tmp/e.tsv" lambda) = -K_3 sqrt2 (1-alpha^2)/4 = $want, T_1 = 1" || bad "improved, equal species: lambda $(col "$tmp/e.tsv" lambda) want $want, T_1 $(col "$tmp/e.tsv" T_1)"
# diameters change the improved model, not the plain IMM
a=$($B hcs -mu 3 -x1 0.3 -alpha 0.8 -collision maxwell_improved | grep -v '^#' | awk -F'\t' 'NR==1{for(i=1;i<=NF;i++) if($i=="T_1") c=i} NR==2{print $c}')
b=$($B hcs -mu 3 -x1 0.3 -alpha 0.8 -collision maxwell_improved -diameters 2,1 | grep -v '^#' | awk -F'\t' 'NR==1{for(i=1;i<=NF;i++) if($i=="T_1") c=i} NR==2{print $c}')
p=$($B hcs -mu 3 -x1 0.3 -alpha 0.8 -diameters 2,1 | grep -v '^#' | awk -F'\t' 'NR==1{for(i=1;i<=NF;i++) if($i=="gamma") c=i} NR==2{print $c}')
q=$($B hcs -mu 3 -x1 0.3 -alpha 0.8 | grep -v '^#' | awk -F'\t' 'NR==1{for(i=1;i<=NF;i++) if($i=="gamma") c=i} NR==2{print $c}')
[ "$a" != "$b" ] && [ "$p" = "$q" ] && ok "-diameters 2,1: improved T_1 $a -> $b, plain gamma unchanged $p" || bad "-diameters: improved $a/$b, plain $p/$q"
# the ordered tracer phase of the plain IMM (fig. 2 system, mu = 40 > mu_+ = 18.06) has a finite T_1 in the improved model
$B hcs -d 3 -alpha 0.8 -x1 0 -mu 40 -collision maxwell_improved > "$tmp/t.tsv"
t1=$(col "$tmp/t.tsv" T_1)
awk -v t="$t1" 'BEGIN{exit !(t > 1 && t < 1e6)}' && [ "$(col "$tmp/t.tsv" phase_1)" = disordered ] && ok "improved tracer x1 = 0, mu = 40 (plain IMM ordered): T_1/T = $t1 finite, disordered" || bad "improved tracer mu = 40: T_1 '$t1' phase '$(col "$tmp/t.tsv" phase_1)'"
# hard spheres have no fourth-degree matrix: xi is '-' and fourth says where a2 comes from (no invented 0)
$B hcs -d 3 -mu 2 -x1 0.5 -collision hard_spheres > "$tmp/t.tsv"
[ "$(col "$tmp/t.tsv" xi)" = "-" ] && [ "$(col "$tmp/t.tsv" fourth)" = sonine ] && ok "hard_spheres hcs: xi '-', fourth sonine" || bad "hard_spheres hcs: xi '$(col "$tmp/t.tsv" xi)' fourth '$(col "$tmp/t.tsv" fourth)'"
$B hcs -d 3 -mu 2 -x1 0.5 -collision maxwell_improved > "$tmp/t.tsv"
awk -v v="$(col "$tmp/t.tsv" xi)" 'BEGIN{exit !(v + 0 < 0)}' && [ "$(col "$tmp/t.tsv" fourth)" = steady ] && ok "maxwell_improved hcs: xi $(col "$tmp/t.tsv" xi) < 0, steady" || bad "maxwell_improved hcs: xi '$(col "$tmp/t.tsv" xi)'"
# errors: one line, no table
expect_error hcs "-collision no_such" "registered: maxwell, maxwell_improved"
expect_error hcs "-collision maxwell_improved -sonine_order 9" "option\|-sonine_order 9"
expect_error spectrum "-collision maxwell_improved" "-collision maxwell_improved: immix spectrum needs .* allowed: maxwell"
expect_error spatial "-collision maxwell_improved" "-collision maxwell_improved: immix spatial needs .* allowed: maxwell"
expect_error hcs "-collision maxwell_improved -tracer" "option -tracer"
expect_error transport "-collision maxwell_improved -d 1" "option -d 1"
expect_error transport "-collision maxwell_improved -improved_hcs_tol 1" "-improved_hcs_tol"
# hard_spheres (another branch): when registered, hcs/transport serve it and spectrum refuses it
if $B hcs -collision hard_spheres -mu 2 -x1 0.5 > "$tmp/hs.tsv" 2> "$tmp/err"; then
  grep -q "^# collision model: hard_spheres" "$tmp/hs.tsv" && ok "hcs -collision hard_spheres: table with the model" || bad "hcs hard_spheres: no model line"
  $B transport -collision hard_spheres -mu 2 -x1 0.5 > /dev/null 2> "$tmp/err" && ok "transport -collision hard_spheres runs" || bad "transport hard_spheres: $(head -c 300 "$tmp/err")"
  expect_error spectrum "-collision hard_spheres" "allowed: maxwell"
  # the hard-sphere DSMC through the model (binary options): T_1/T and lambda within 4 sigma of the first-Sonine HCS
  $B dsmc -collision hard_spheres -d 3 -mu 4 -x1 0.5 -alpha 0.8 -N 20000 -replicas 4 -tau_equil 5 -tau_sample 20 > "$tmp/hd.tsv" 2> "$tmp/err" || bad "dsmc -collision hard_spheres: $(head -c 300 "$tmp/err")"
  for q in T_1 lambda; do
    v=$(col "$tmp/hd.tsv" $q); e=$(col "$tmp/hd.tsv" ${q}_err); th=$(col "$tmp/hd.tsv" ${q}_theory)
    awk -v v="$v" -v e="$e" -v t="$th" 'BEGIN{d=v-t; if(d<0)d=-d; exit !(v != "" && e > 0 && d <= 4*e)}' && ok "dsmc -collision hard_spheres (seeds 1..4): $q = $v +- $e vs first Sonine $th (4 sigma)" || bad "dsmc hard_spheres: $q = '$v' +- '$e' vs '$th'"
  done
  expect_error dsmc "-collision maxwell_improved" "no DSMC kernel\|needs a DSMC collision kernel"
else
  grep -q "unknown collision model" "$tmp/err" && echo "SKIP -collision hard_spheres: type not registered in this build ($(cat "$tmp/err"))" || bad "hcs -collision hard_spheres: $(head -c 300 "$tmp/err")"
fi
finish cli_collision
