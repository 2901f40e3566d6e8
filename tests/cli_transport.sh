#!/bin/sh
# bin/immix transport from the command line: bad input, KSP options as PETSc users
# expect them, monitor, diverging coefficients reported as such.
cd "$(dirname "$0")/.." || exit 1
. tests/cli_lib.sh
expect_error transport "-x1 0" "use -tracer"
expect_error transport "-x1 1" "0 < x1 < 1"
expect_error transport "-alpha 1.2" "option -alpha "
expect_error transport "-mu abc" "option -mu"
expect_error transport "-hcs_cumulant foo" "hcs_cumulant"
expect_error transport "-tracer -hcs_cumulant exact" "hcs_cumulant exact"
expect_error transport "-ksp_typo gmres" "unknown option -ksp_typo"
# LU (default) and unpreconditioned GMRES give the same coefficients
P="-d 3 -mu 4 -x1 0.3 -alpha11 0.7 -alpha22 0.9 -alpha12 0.8"
$B transport $P -o "$tmp/lu.tsv" 2>/dev/null
$B transport $P -ksp_type gmres -pc_type none -ksp_rtol 1e-13 -o "$tmp/gm.tsv" 2>/dev/null
$B transport $P -heat_ksp_type gmres -heat_pc_type jacobi -heat_ksp_rtol 1e-13 -o "$tmp/hg.tsv" 2>/dev/null
allok=1
for c in D Dp Dprime eta Dpp L kappa; do
  close "$(col "$tmp/gm.tsv" $c)" "$(col "$tmp/lu.tsv" $c)" 1e-9 || allok=0
  close "$(col "$tmp/hg.tsv" $c)" "$(col "$tmp/lu.tsv" $c)" 1e-9 || allok=0
done
[ $allok = 1 ] && ok "transport: -ksp_type gmres -pc_type none and -heat_ksp_type gmres agree with LU to 1e-9 (D Dp Dprime eta Dpp L kappa)" || bad "transport: Krylov and LU disagree"
n=$($B transport $P -ksp_type gmres -pc_type none -ksp_monitor 2>&1 | grep -c "KSP Residual norm")
[ "$n" -gt 3 ] && ok "transport: -ksp_monitor prints residuals ($n lines)" || bad "transport: -ksp_monitor ($n lines)"
n=$($B transport $P -ksp_view 2>&1 | grep -c "KSP Object")
[ "$n" -eq 3 ] && ok "transport: -ksp_view shows the three systems' KSP" || bad "transport: -ksp_view shows $n KSPs"
$B transport $P -transport_monitor > "$tmp/m" 2>&1
grep -qi "cond" "$tmp/m" && ok "transport: -transport_monitor reports condition estimates" || bad "transport: -transport_monitor"
# ordered tracer phase: heat coefficients diverge -> inf with a status, never a huge finite number
$B transport -tracer -d 2 -alpha11 0.9 -alpha12 0.9 -alpha22 0.6 -mu 20 -o "$tmp/o.tsv"
[ "$(col "$tmp/o.tsv" kappa)" = inf ] && [ "$(col "$tmp/o.tsv" Dpp)" = inf ] && ok "transport: ordered tracer kappa, D'' = inf" || bad "transport: ordered tracer heat coefficients: $(col "$tmp/o.tsv" kappa)"
# elastic tracer: D/D0 = 1 exactly (eq. 5.1)
$B transport -tracer -alpha 1 -mu 3.7 -d 3 -o "$tmp/e.tsv"
close "$(col "$tmp/e.tsv" D_D0)" 1 1e-12 && ok "transport: elastic tracer D/D0 = 1" || bad "transport: elastic D/D0 = $(col "$tmp/e.tsv" D_D0)"
help_lists transport -d -mu -x1 -alpha -tracer -sweep -hcs_cumulant -transport_monitor -elastic_reference -ksp_type -pc_type -o
if ! grep -qi nan "$tmp/o.tsv" "$tmp/lu.tsv"; then ok "transport: no NaN"; else bad "transport: NaN printed"; fi
finish cli_transport
