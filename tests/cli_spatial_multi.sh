#!/bin/sh
# bin/immix spatial for s species (-species -masses -x -restitution): the Navier-Stokes
# comparison columns for s != 2 (docs/spatial.md sect. 3), per-species state columns, units
# and the coefficient line in the header; s = 1 closed form; -species 2 through the lists
# equals the binary options; a ternary of identical species has the single gas's modes.
cd "$(dirname "$0")/.." || exit 1
. tests/cli_lib.sh
T3="-species 3 -masses 1,2,5 -x 0.2,0.3,0.5 -restitution 0.9,0.8,0.85,0.9,0.8,0.7"
expect_error spatial "-species 3 -masses 1,2 -x 0.2,0.3,0.5" "needs 3"
expect_error spatial "-species 3 -masses 1,2,5 -x 0.2,0.3,0.4" "sum to 1, got 0.9"
expect_error spatial "$T3 -x1 0.3" "unknown option -x1"
help_lists spatial -species -masses -x -restitution -spatial_degree -spatial_sector -k_max
# ternary hydro table: 3 + 2 longitudinal modes per k, every k > 0 row with a finite NS value
$B spatial $T3 -k_n 3 -k_max 0.02 -o "$tmp/t.tsv" 2> "$tmp/err" && ok "spatial s = 3: table written" || bad "spatial s = 3 failed: $(head -3 "$tmp/err")"
grep -qi nan "$tmp/t.tsv" && bad "spatial s = 3: NaN printed" || ok "spatial s = 3: no NaN"
grep -q "^# units: n = T = m_s = nu = 1" "$tmp/t.tsv" && ok "spatial s = 3: units line" || bad "spatial s = 3: no units line"
grep -q "^# Navier-Stokes (X.7, s = 3.*D_32 = .*Dp_3 = .*D''_2 = .*kappa = " "$tmp/t.tsv" && ok "spatial s = 3: NS coefficients per index in the header" || bad "spatial s = 3: no NS coefficient line"
m=""; for c in m_1 m_3 x_2 alpha_13 alpha_33 k mode re im ns_re ns_im ns_c2; do grep -v '^#' "$tmp/t.tsv" | head -1 | tr '\t' '\n' | grep -qx "$c" || m="$m $c"; done
[ -z "$m" ] && ok "spatial s = 3: per-species and NS columns" || bad "spatial s = 3: missing$m"
n=$(grep -v '^#' "$tmp/t.tsv" | awk -F'\t' 'NR==1{for(i=1;i<=NF;i++) c[$i]=i; next} $c["k"]>0 && $c["ns_re"]!="-" && $c["ns_c2"]!="-"' | wc -l)
[ "$n" -eq 10 ] && ok "spatial s = 3: 10 rows with k > 0 carry the NS prediction" || bad "spatial s = 3: $n rows with NS (want 10)"
nd=$(grep -v '^#' "$tmp/t.tsv" | awk -F'\t' 'NR==1{for(i=1;i<=NF;i++) c[$i]=i; next} $c["k"]==0.02 && ($c["mode"]=="diffusion" || $c["mode"]=="density")' | wc -l)
[ "$nd" -eq 3 ] && ok "spatial s = 3: 2 diffusion + 1 density mode per k" || bad "spatial s = 3: $nd density-origin modes"
# Boltzmann and NS k^2 coefficients of the momentum mode agree to 1 % at k = 0.01
awk -F'\t' '!/^#/{if(!h){for(i=1;i<=NF;i++) c[$i]=i; h=1; next} if ($c["k"]==0.01 && $c["mode"]=="momentum") {a=$c["c2"]; b=$c["ns_c2"]}} END{d=a-b; if(d<0)d=-d; s=b<0?-b:b; exit !(b!="" && d<0.01*s)}' "$tmp/t.tsv" && ok "spatial s = 3: momentum c2 Boltzmann vs NS within 1 % at k l = 0.01" || bad "spatial s = 3: momentum c2 differs"
# s = 1: shear ns_c2 = -eta mbar/(2 rho) = -eta/4 with eta = 1/(nu_eta - zeta/2) (d = 3, alpha = 0.8)
$B spatial -species 1 -restitution 0.8 -d 3 -spatial_sector transverse -k_n 2 -k_max 0.01 | grep -v '^#' > "$tmp/s1"
c2=$(awk -F'\t' 'NR==1{for(i=1;i<=NF;i++) c[$i]=i; next} $c["k"]>0{print $c["ns_c2"]}' "$tmp/s1")
want=$(awk 'BEGIN{a=0.8; d=3; z=(1-a*a)/(2*d); ne=(1+a)*(d+1-a)/(d*(d+2)); printf "%.15g", -0.25/(ne-z/2)}')
close "$c2" "$want" 1e-10 && ok "spatial s = 1: shear ns_c2 = -eta/4 = $want ($c2)" || bad "spatial s = 1: shear ns_c2 $c2, want $want"
# -species 2 through the lists = the binary options (data rows, the state columns aside)
$B spatial -species 2 -masses 6,2 -x 0.25,0.75 -alpha 0.8 -k_n 3 -k_max 0.02 | grep -v '^#' | awk -F'\t' '{for(i=7;i<=NF;i++) printf "%s%s", $i, (i<NF?"\t":"\n")}' > "$tmp/a"
$B spatial -mu 3 -x1 0.25 -alpha 0.8 -k_n 3 -k_max 0.02 | grep -v '^#' | awk -F'\t' '{for(i=7;i<=NF;i++) printf "%s%s", $i, (i<NF?"\t":"\n")}' > "$tmp/b"
cmp -s "$tmp/a" "$tmp/b" && [ -s "$tmp/a" ] && ok "spatial: -species 2 -masses 6,2 = -mu 3 (every NS and Boltzmann column)" || bad "spatial: -species 2 lists differ from the binary options"
# a ternary of three identical species has the single gas's momentum, temperature and shear modes
for sec in longitudinal transverse; do
  $B spatial -species 3 -masses 1,1,1 -x 0.2,0.3,0.5 -alpha 0.8 -spatial_sector $sec -k_n 2 -k_max 0.02 | grep -v '^#' > "$tmp/i3"
  $B spatial -species 1 -alpha 0.8 -spatial_sector $sec -k_n 2 -k_max 0.02 | grep -v '^#' > "$tmp/i1"
  for mode in momentum temperature shear; do
    a=$(awk -F'\t' -v m=$mode 'NR==1{for(i=1;i<=NF;i++) c[$i]=i; next} $c["k"]>0 && $c["mode"]==m{print $c["ns_re"]}' "$tmp/i3")
    b=$(awk -F'\t' -v m=$mode 'NR==1{for(i=1;i<=NF;i++) c[$i]=i; next} $c["k"]>0 && $c["mode"]==m{print $c["ns_re"]}' "$tmp/i1")
    [ -z "$b" ] && continue
    close "$a" "$b" 1e-10 && ok "spatial: identical ternary = single gas, $mode ns_re $a" || bad "spatial: identical ternary $mode ns_re $a vs single gas $b"
  done
done
finish cli_spatial_multi
