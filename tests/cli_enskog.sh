#!/bin/sh
# The dense homogeneous state in bin/immix (issue 18, docs/enskog.md): -packing_fraction, -rdf,
# the phi, chi_ij and pressure columns of immix hcs -collision hard_spheres, a sweep over phi,
# the homogeneous DSMC at phi > 0, and the one-line refusals.  Expected values are written
# here: Carnahan-Starling, Henderson, the one-species equations of state (Garzo-Dufty 1999).
cd "$(dirname "$0")/.." || exit 1
. tests/cli_lib.sh
HS="-collision hard_spheres"
help_lists hcs -packing_fraction -rdf
# one species (equivalent binary: equal masses, sizes, alphas) d = 3 at phi = 0.3: chi = CS,
# p = 1 + 2 (1+alpha) phi chi, lambda = chi lambda(0)
$B hcs $HS -alpha 0.7 -packing_fraction 0.3 > "$tmp/d.tsv" && $B hcs $HS -alpha 0.7 > "$tmp/0.tsv" || bad "hcs $HS -packing_fraction 0.3 failed"
cs=$(awk 'BEGIN{p=0.3; printf "%.15g", (1-p/2)/(1-p)^3}')
close "$(col "$tmp/d.tsv" chi_12)" "$cs" 1e-10 && ok "d = 3: chi_12 = Carnahan-Starling $cs" || bad "d = 3: chi_12 $(col "$tmp/d.tsv" chi_12) vs CS $cs"
close "$(col "$tmp/d.tsv" pressure)" "$(awk -v c="$cs" 'BEGIN{printf "%.15g", 1+2*1.7*0.3*c}')" 1e-10 && ok "d = 3: pressure = 1 + 2(1+alpha) phi chi" || bad "d = 3: pressure $(col "$tmp/d.tsv" pressure)"
close "$(col "$tmp/d.tsv" lambda)" "$(awk -v c="$cs" -v l="$(col "$tmp/0.tsv" lambda)" 'BEGIN{printf "%.15g", c*l}')" 1e-10 && ok "d = 3: lambda(phi) = chi lambda(0)" || bad "d = 3: lambda $(col "$tmp/d.tsv" lambda) vs chi x $(col "$tmp/0.tsv" lambda)"
[ "$(col "$tmp/0.tsv" pressure)" = 1 ] && [ "$(col "$tmp/0.tsv" chi_11)" = 1 ] && [ "$(col "$tmp/0.tsv" phi)" = 0 ] && ok "phi = 0: phi 0, chi 1, pressure 1" || bad "phi = 0 columns: $(col "$tmp/0.tsv" phi) $(col "$tmp/0.tsv" chi_11) $(col "$tmp/0.tsv" pressure)"
# d = 2: Henderson, p = 1 + (1+alpha) phi chi
$B hcs $HS -d 2 -alpha 0.7 -packing_fraction 0.3 > "$tmp/2.tsv" || bad "hcs -d 2 failed"
he=$(awk 'BEGIN{p=0.3; printf "%.15g", (1-7*p/16)/(1-p)^2}')
close "$(col "$tmp/2.tsv" chi_11)" "$he" 1e-10 && ok "d = 2: chi = Henderson $he (default -rdf jenkins_mancini)" || bad "d = 2: chi $(col "$tmp/2.tsv" chi_11) vs $he"
close "$(col "$tmp/2.tsv" pressure)" "$(awk -v c="$he" 'BEGIN{printf "%.15g", 1+1.7*0.3*c}')" 1e-10 && ok "d = 2: pressure = 1 + (1+alpha) phi chi" || bad "d = 2: pressure $(col "$tmp/2.tsv" pressure)"
# the unequal-diameter binary of the brief: a table, T_1/T_2 differs from the dilute one
$B hcs $HS -packing_fraction 0.25 -diameters 1,2 -mu 2 -alpha 0.8 > "$tmp/u.tsv" 2> "$tmp/err" && ok "hcs $HS -packing_fraction 0.25 -diameters 1,2: table" || bad "unequal diameters: $(head -c 300 "$tmp/err")"
$B hcs $HS -diameters 1,2 -mu 2 -alpha 0.8 > "$tmp/u0.tsv"
r=$(awk -v a="$(col "$tmp/u.tsv" T_1)" -v b="$(col "$tmp/u.tsv" T_2)" 'BEGIN{print a/b}'); r0=$(awk -v a="$(col "$tmp/u0.tsv" T_1)" -v b="$(col "$tmp/u0.tsv" T_2)" 'BEGIN{print a/b}')
awk -v r="$r" -v r0="$r0" 'BEGIN{exit !(r > r0 + 1e-3)}' && ok "sigma_1 < sigma_2: T_1/T_2 rises with phi ($r0 -> $r)" || bad "unequal diameters: T_1/T_2 $r0 -> $r"
grep -q '^# *pressure' "$tmp/u.tsv" && grep '^# *pressure' "$tmp/u.tsv" | grep -q 'p/(n T)' && ok "pressure column with its units in the header" || bad "no pressure unit line"
# a sweep over phi: 3 rows, phi as given
$B hcs $HS -sweep phi -sweep_min 0 -sweep_max 0.4 -sweep_n 3 > "$tmp/s.tsv" || bad "sweep over phi failed"
[ "$(grep -v '^#' "$tmp/s.tsv" | awk -F'\t' 'NR==1{for(i=1;i<=NF;i++) if($i=="phi") c=i} NR>1{printf "%s ", $c}')" = "0 0.2 0.4 " ] && ok "-sweep phi: rows at phi = 0, 0.2, 0.4" || bad "-sweep phi rows: $(grep -v '^#' "$tmp/s.tsv" | head -3)"
# -rdf explicit = default
$B hcs $HS -packing_fraction 0.3 -rdf bmcsl | grep -v '^#' > "$tmp/a"
$B hcs $HS -packing_fraction 0.3 | grep -v '^#' > "$tmp/b"
cmp -s "$tmp/a" "$tmp/b" && ok "-rdf bmcsl = the default of d = 3" || bad "-rdf bmcsl differs from the default"
# the homogeneous DSMC at phi > 0 (chi-scaled rates): runs, theory columns follow phi
$B dsmc $HS -packing_fraction 0.3 -N 400 -replicas 2 -tau_equil 1 -tau_sample 2 > "$tmp/m.tsv" 2> "$tmp/err" && ok "dsmc $HS -packing_fraction 0.3: table" || bad "dsmc at phi: $(head -c 300 "$tmp/err")"
$B hcs $HS -packing_fraction 0.3 > "$tmp/t.tsv"
close "$(col "$tmp/m.tsv" lambda_theory)" "$(col "$tmp/t.tsv" lambda)" 1e-9 && ok "dsmc theory column at phi = 0.3 = immix hcs at phi = 0.3" || bad "dsmc lambda_theory $(col "$tmp/m.tsv" lambda_theory) vs hcs $(col "$tmp/t.tsv" lambda)"
close "$(col "$tmp/m.tsv" pressure_theory)" "$(col "$tmp/t.tsv" pressure)" 1e-9 && ok "dsmc pressure_theory at phi = 0.3 = immix hcs pressure" || bad "dsmc pressure_theory $(col "$tmp/m.tsv" pressure_theory) vs hcs $(col "$tmp/t.tsv" pressure)"
# the virial of the simulated collisions: for equivalent species T_i = T, so E.3 is exact whatever
# the Sonine order; N = 4000, 8 replicas (seeds 1..8), tau 2 + 10, 4 sigma
$B dsmc $HS -packing_fraction 0.3 -N 4000 -replicas 8 -tau_equil 2 -tau_sample 10 > "$tmp/v.tsv" 2> "$tmp/err" || bad "dsmc virial run: $(head -c 300 "$tmp/err")"
awk -v p="$(col "$tmp/v.tsv" pressure)" -v e="$(col "$tmp/v.tsv" pressure_err)" -v t="$(col "$tmp/t.tsv" pressure)" 'BEGIN{d=p-t; if(d<0)d=-d; exit !(e>0 && d<4*e)}' && ok "dsmc virial pressure $(col "$tmp/v.tsv" pressure) +- $(col "$tmp/v.tsv" pressure_err) = E.3 $(col "$tmp/t.tsv" pressure) (4 sigma)" || bad "dsmc virial pressure $(col "$tmp/v.tsv" pressure) +- $(col "$tmp/v.tsv" pressure_err) vs E.3 $(col "$tmp/t.tsv" pressure)"
# refusals: one line each, exit 1, no table
expect_error hcs "$HS -packing_fraction -0.1" "packing_fraction"
expect_error hcs "$HS -packing_fraction 0.64" "close-packing limit 0.64"
expect_error hcs "$HS -d 2 -packing_fraction 0.82" "close-packing limit 0.82"
expect_error hcs "$HS -d 2 -packing_fraction 0.2 -rdf bmcsl" "rdf bmcsl: this pair correlation is defined for d = 3"
expect_error hcs "$HS -packing_fraction 0.2 -rdf jenkins_mancini" "defined for d = 2"
expect_error hcs "$HS -packing_fraction 0.2 -rdf nope" "unknown pair correlation"
expect_error hcs "$HS -d 4 -packing_fraction 0.2" "no pair correlation at contact is defined for d = 4"
expect_error hcs "-packing_fraction 0.2" "applies to -collision hard_spheres only"
expect_error hcs "-collision maxwell_improved -packing_fraction 0.2" "applies to -collision hard_spheres only"
expect_error dsmc "-packing_fraction 0.2" "applies to -collision hard_spheres only"
expect_error hcs "-sweep phi -sweep_min 0 -sweep_max 0.2" "applies to -collision hard_spheres only"
# the Enskog transport (first Sonine, d = 3; part 2 of docs/enskog.md) runs at phi > 0 (it was refused before it landed)
$B transport $HS -packing_fraction 0.2 > "$tmp/o" 2> "$tmp/err" && grep -q "eta" "$tmp/o" && ok "transport $HS -packing_fraction 0.2: the Enskog coefficients" || bad "transport at phi = 0.2: $(head -2 "$tmp/err")"
expect_error spatial "$HS -packing_fraction 0.2" "not implemented at phi > 0"
expect_error dsmc-spatial "$HS -packing_fraction 0.2" "not implemented at phi > 0"
# dsmc-usf has the Enskog DSMC of uniform shear flow (docs/enskog.md part 3): at phi > 0 it reaches its own option check
expect_error dsmc-usf "$HS -packing_fraction 0.2" "option -dsmc_shear"
expect_error spectrum "$HS -packing_fraction 0.2" "not implemented at phi > 0"
# phi = 0 is the dilute program: the same rows as without the option (the new columns aside)
$B hcs $HS -mu 2 -diameters 1,2 -alpha 0.8 -packing_fraction 0 | grep -v '^#' > "$tmp/a"
$B hcs $HS -mu 2 -diameters 1,2 -alpha 0.8 | grep -v '^#' > "$tmp/b"
cmp -s "$tmp/a" "$tmp/b" && ok "-packing_fraction 0 = dilute (same rows)" || bad "-packing_fraction 0 changes the table"
$B transport $HS -packing_fraction 0 > /dev/null 2> "$tmp/err" && ok "transport $HS -packing_fraction 0 runs (dilute)" || bad "transport at phi = 0 refused: $(cat "$tmp/err")"
finish cli_enskog
