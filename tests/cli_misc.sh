#!/bin/sh
# bin/immix dsmc and spatial from the command line: bad input, -help, table shape.
cd "$(dirname "$0")/.." || exit 1
. tests/cli_lib.sh
expect_error dsmc "-N 50 -x1 0.001" "no impurity to simulate"
expect_error dsmc "-N abc" "option -N"
expect_error dsmc "-replicas 0" "option -replicas"
expect_error dsmc "-alpha 2" "option -alpha "
expect_error spatial "-k_n 0" "option -k_n"
expect_error spatial "-spatial_degree x" "option -spatial_degree"
expect_error spatial "-spatial_sector foo" "spatial_sector"
expect_error spatial "-kmax 1" "unknown option -kmax"
help_lists dsmc -d -mu -x1 -alpha -N -seed -tau_equil -tau_sample -replicas -checkpoint -checkpoint_interval -restart -dsmc_N1 -o
help_lists spatial -d -mu -x1 -spatial_degree -spatial_sector -spatial_table -k_min -k_max -k_n -eps_type -o
# spatial: k = 0 rows reproduce the exact hydrodynamic rates (densities 0, momentum -lambda/2,
# temperature lambda/2), and NS columns are there
$B spatial -d 3 -mu 2 -x1 0.3 -alpha 0.8 -k_n 3 -k_max 0.02 -o "$tmp/s.tsv"
lam=$($B hcs -d 3 -mu 2 -x1 0.3 -alpha 0.8 | grep -v '^#' | awk -F'\t' 'NR==1{for(i=1;i<=NF;i++) if($i=="lambda") c=i} NR==2{print $c}')
t0=$(grep -v '^#' "$tmp/s.tsv" | awk -F'\t' 'NR==1{for(i=1;i<=NF;i++){if($i=="mode")m=i; if($i=="k")k=i; if($i=="re")r=i}} NR>1 && $k==0 && $m=="temperature"{print $r}')
close "$t0" "$(awk -v l="$lam" 'BEGIN{printf "%.15g", l/2}')" 1e-10 && ok "spatial: k = 0 temperature mode = lambda/2 ($t0)" || bad "spatial: k = 0 temperature mode $t0 vs lambda/2 = $lam/2"
grep -v '^#' "$tmp/s.tsv" | head -1 | grep -q "ns_re" && ok "spatial: Navier-Stokes columns present" || bad "spatial: no ns_re column"
# dsmc: a small run writes every promised column, error bars included, no NaN
$B dsmc -d 3 -alpha 1 -mu 2 -x1 0.01 -N 4000 -tau_equil 10 -tau_sample 40 -replicas 2 -seed 3 -o "$tmp/d.tsv" 2>/dev/null
grep -v '^#' "$tmp/d.tsv" | head -1 | tr '\t' '\n' > "$tmp/cols"
m=""; for c in gamma gamma_err E1_E E1_E_err Lambda4_1 Lambda4_1_err Lambda4_2 Lambda4_2_err D_D0 D_D0_err collisions_per_second; do grep -qx "$c" "$tmp/cols" || m="$m $c"; done
[ -z "$m" ] && ok "dsmc: the issue's columns are all there" || bad "dsmc: missing columns$m"
grep -qi nan "$tmp/d.tsv" && bad "dsmc: NaN printed" || ok "dsmc: no NaN"
finish cli_misc
