#!/bin/sh
# bin/immix dsmc-usf (docs/dsmc_usf.md): bad input in one line, the options listed by -help,
# units in the header, -usf_ode_only against immix transport's eta (linear limit USF.6), and a
# small DSMC run whose rows carry the exact ODE and the CE eta.
cd "$(dirname "$0")/.." || exit 1
. tests/cli_lib.sh
F3="-d 2 -alpha11 0.9 -alpha12 0.9 -alpha22 0.6 -mu 2 -x1 0.2"
expect_error dsmc-usf "$F3" "option -dsmc_shear"
expect_error dsmc-usf "$F3 -dsmc_shear 0.1 -collision maxwell_improved" "hold for -collision maxwell only"
expect_error dsmc-usf "$F3 -dsmc_shear 0.1 -collision hard_spheres -usf_ode_only" "hold for -collision maxwell only"
expect_error dsmc-usf "-d 2 -dsmc_shear 0.1 -collision hard_spheres -packing_fraction 0.2" "exists for d = 3 only"
expect_error dsmc-usf "$F3 -dsmc_shear 0.1 -dsmc_shear_dt 0.03 -dsmc_sample_dt 1" "multiple of the shear step"
expect_error dsmc-usf "$F3 -dsmc_shear 0.1 -dsmc_shear_protocol sideways" "dsmc_shear_protocol"
$B dsmc-usf -help > "$tmp/help" 2>&1
m=""; for o in -dsmc_shear -dsmc_shear_dt -dsmc_shear_tau -dsmc_shear_protocol -dsmc_shear_window -usf_ode_only; do grep -q -- "$o[ :]" "$tmp/help" || m="$m $o"; done
[ -z "$m" ] && ok "-help lists the shear options" || bad "-help misses$m"
# ODE only, tiny a*: the plateau equals immix transport's eta (relative 1e-4)
$B dsmc-usf $F3 -usf_ode_only -dsmc_shear 1e-5 -dsmc_sample_dt 5 -dsmc_shear_tau 100 -o "$tmp/ode.tsv" 2> "$tmp/err" || bad "ode only failed: $(cat "$tmp/err")"
ce=$($B transport $F3 | grep -v '^#' | awk -F'\t' 'NR==1{for(i=1;i<=NF;i++) c[$i]=i; next}{print $c["eta"]}')
grep -v '^#' "$tmp/ode.tsv" | awk -F'\t' -v ce="$ce" 'NR==1{for(i=1;i<=NF;i++) c[$i]=i; next} $c["tau"]==100{d=$c["eta"]/ce-1; exit (d<-1e-4||d>1e-4)}' && ok "ode only: eta_usf(tau = 100, a* ~ 3e-5) = immix transport eta = $ce" || bad "ode only: plateau differs from eta = $ce"
grep -q "^# units: n = T(0) = m_s = 1" "$tmp/ode.tsv" && ok "ode only: units in the header" || bad "ode only: no units line"
# a small DSMC run: every row has the ODE and CE columns, no NaN, none of the hard-sphere columns
$B dsmc-usf $F3 -N 4000 -replicas 4 -tau_equil 5 -dsmc_shear 0.1 -dsmc_shear_tau 4 -dsmc_shear_window 2,4 -o "$tmp/d.tsv" 2> "$tmp/err" || bad "dsmc-usf run failed: $(cat "$tmp/err")"
grep -qi nan "$tmp/d.tsv" && bad "dsmc-usf: NaN printed" || ok "dsmc-usf: no NaN"
m=""; for c in tau astar T T_err eta eta_err eta_ode eta_CE dev eta_1 eta_2_ode p_1 Pxx_Pyy_ode; do grep -v '^#' "$tmp/d.tsv" | head -1 | tr '\t' '\n' | grep -qx "$c" || m="$m $c"; done
[ -z "$m" ] && ok "dsmc-usf: DSMC, ODE and CE columns" || bad "dsmc-usf: missing$m"
grep -q "^# window 2 <= tau <= 4" "$tmp/d.tsv" && ok "dsmc-usf: window line in the header" || bad "dsmc-usf: no window line"
grep -v '^#' "$tmp/d.tsv" | head -1 | tr '\t' '\n' | grep -qx "Pxy_c" && bad "dsmc-usf (Maxwell): a hard-sphere column" || ok "dsmc-usf (Maxwell): no hard-sphere column"
# the Enskog DSMC (ESMC, docs/enskog.md part 3): alpha = 0.8, phi = 0.2, short run
HS="-collision hard_spheres -d 3 -alpha 0.8 -packing_fraction 0.2"
$B dsmc-usf $HS -N 4000 -replicas 4 -tau_equil 2 -dsmc_shear 0.1 -dsmc_shear_dt 0.025 -dsmc_sample_dt 0.25 -dsmc_shear_tau 2 -dsmc_shear_window 1,2 -seed 5 -o "$tmp/h.tsv" 2> "$tmp/err" || bad "dsmc-usf hard_spheres failed: $(cat "$tmp/err")"
m=""; for c in tau astar T Pxy_k Pxy_c eta eta_err eta_k eta_c pc eta_NS eta_k_NS eta_c_NS dev sigma_1 phi; do grep -v '^#' "$tmp/h.tsv" | head -1 | tr '\t' '\n' | grep -qx "$c" || m="$m $c"; done
[ -z "$m" ] && ok "dsmc-usf hard_spheres: kinetic, collisional and NS columns" || bad "dsmc-usf hard_spheres: missing$m"
grep -q "^# units: n = T(0) = m_s = sigma_s = 1, tau = int nu_HS dt" "$tmp/h.tsv" && ok "dsmc-usf hard_spheres: units in the header" || bad "dsmc-usf hard_spheres: no units line"
# the theory line against immix transport (another route: the transport command's Enskog path)
tr_eta=$($B transport $HS | sed -n 's/^# shear viscosity \[nT\/nu_HS\]: total \([0-9.e+-]*\) .*/\1/p')
th_eta=$(sed -n 's/^# theory: .* eta = \([0-9.e+-]*\) (kinetic.*/\1/p' "$tmp/h.tsv")
awk -v a="$tr_eta" -v b="$th_eta" 'BEGIN{exit !(a > 0 && b/a - 1 < 1e-9 && a/b - 1 < 1e-9)}' && ok "dsmc-usf hard_spheres: NS eta $th_eta = immix transport's Enskog eta $tr_eta" || bad "dsmc-usf hard_spheres: NS eta '$th_eta' vs transport '$tr_eta'"
# the window: eta within 4 sigma of Enskog, the collisional part positive and most of it (phi = 0.2: 0.6 in theory)
sed -n 's/^# window .*eta DSMC = \([0-9.e+-]*\) +- \([0-9.e+-]*\) (kinetic [0-9.e+-]* +- [0-9.e+-]*, collisional \([0-9.e+-]*\) +- .*/\1 \2 \3/p' "$tmp/h.tsv" > "$tmp/w"
awk -v t="$th_eta" '{exit !(NF == 3 && ($1 - t < 4 * $2) && (t - $1 < 4 * $2) && $3 > 0.4 * $1)}' "$tmp/w" && ok "dsmc-usf hard_spheres: window eta and collisional part ($(cat "$tmp/w")) vs Enskog $th_eta within 4 sigma" || bad "dsmc-usf hard_spheres: window '$(cat "$tmp/w")' vs Enskog $th_eta"
# phi = 0: the dilute theory, no collisional transfer
$B dsmc-usf -collision hard_spheres -d 3 -N 2000 -replicas 2 -tau_equil 1 -dsmc_shear 0.3 -dsmc_shear_tau 1 -o "$tmp/h0.tsv" 2> "$tmp/err" || bad "dsmc-usf hard_spheres phi = 0 failed: $(cat "$tmp/err")"
grep -q "^# theory: dilute hard-sphere NS" "$tmp/h0.tsv" && grep -v '^#' "$tmp/h0.tsv" | awk -F'\t' 'NR==1{for(i=1;i<=NF;i++) c[$i]=i; next}{if ($c["Pxy_c"] != 0 || $c["eta_c"] != 0 || $c["pc"] != 0) bad=1; n++} END{exit bad || n != 2}' && ok "dsmc-usf hard_spheres phi = 0: dilute theory, collisional columns 0" || bad "dsmc-usf hard_spheres phi = 0: theory or collisional columns"
finish cli_dsmc_usf
