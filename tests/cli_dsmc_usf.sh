#!/bin/sh
# bin/immix dsmc-usf (docs/dsmc_usf.md): bad input in one line, the options listed by -help,
# units in the header, -usf_ode_only against immix transport's eta (linear limit USF.6), and a
# small DSMC run whose rows carry the exact ODE and the CE eta.
cd "$(dirname "$0")/.." || exit 1
. tests/cli_lib.sh
F3="-d 2 -alpha11 0.9 -alpha12 0.9 -alpha22 0.6 -mu 2 -x1 0.2"
expect_error dsmc-usf "$F3" "option -dsmc_shear"
expect_error dsmc-usf "$F3 -dsmc_shear 0.1 -collision hard_spheres" "hold for -collision maxwell only"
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
# a small DSMC run: every row has the ODE and CE columns, no NaN
$B dsmc-usf $F3 -N 4000 -replicas 4 -tau_equil 5 -dsmc_shear 0.1 -dsmc_shear_tau 4 -dsmc_shear_window 2,4 -o "$tmp/d.tsv" 2> "$tmp/err" || bad "dsmc-usf run failed: $(cat "$tmp/err")"
grep -qi nan "$tmp/d.tsv" && bad "dsmc-usf: NaN printed" || ok "dsmc-usf: no NaN"
m=""; for c in tau astar T T_err eta eta_err eta_ode eta_CE dev eta_1 eta_2_ode p_1 Pxx_Pyy_ode; do grep -v '^#' "$tmp/d.tsv" | head -1 | tr '\t' '\n' | grep -qx "$c" || m="$m $c"; done
[ -z "$m" ] && ok "dsmc-usf: DSMC, ODE and CE columns" || bad "dsmc-usf: missing$m"
grep -q "^# window 2 <= tau <= 4" "$tmp/d.tsv" && ok "dsmc-usf: window line in the header" || bad "dsmc-usf: no window line"
finish cli_dsmc_usf
