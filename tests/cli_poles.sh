#!/bin/sh
# Poles and huge coefficients (issue 19, item 1): no "ok" row has a coefficient above 1e8
# unless a status says why (near_pole with the condition estimate, ordered_growth, small_x,
# mass_ratio, large), for every collision model (tests/huge.awk finds unflagged rows).
cd "$(dirname "$0")/.." || exit 1
. tests/cli_lib.sh
# unflagged NAME FILE: no ok row above 1e8; at least one row flagged with WHAT
flagged() {
  grep -v '^#' "$2" > "$tmp/t"
  res=$(awk -f tests/huge.awk "$tmp/t")
  if [ -z "$res" ] && grep -q "$3" "$tmp/t"; then ok "$1: no unflagged row above 1e8, $(grep -c "$3" "$tmp/t") rows flagged $3"
  else bad "$1: $(echo "$res" | head -3 | tr '\n' ' ') $(grep -c "$3" "$tmp/t") rows flagged $3"; fi
}
$B transport -d 2 -collision maxwell_improved -alpha11 0.9 -alpha12 0.9 -alpha22 0.6 -x1 1e-3 -sweep mu -sweep_min 11.43 -sweep_max 11.44 -sweep_n 400 > "$tmp/p.tsv" 2>/dev/null
flagged "maxwell_improved pole near mu = 11.43" "$tmp/p.tsv" "near_pole:cond="
np=$(grep -c near_pole "$tmp/p.tsv")
[ "$np" -ge 150 ] && ok "pole sweep: $np of 400 rows near_pole (condition estimate above 1e8 flags rows of 1e6 too)" || bad "pole sweep: only $np of 400 rows near_pole"
$B transport -d 3 -alpha11 0.9 -alpha12 0.9 -alpha22 0.6 -mu 20 -sweep x1 -sweep_min 1e-10 -sweep_max 1e-3 -sweep_log -sweep_n 8 > "$tmp/o.tsv" 2>/dev/null
flagged "ordered phase at small x1 (maxwell)" "$tmp/o.tsv" "ordered_growth:x1^-2"
[ "$(col "$tmp/o.tsv" status)" = "ordered_growth:x1^-2" ] && ok "x1 = 1e-10, ordered: status ordered_growth:x1^-2" || bad "x1 = 1e-10 status $(col "$tmp/o.tsv" status)"
$B transport -collision hard_spheres -sweep mu -sweep_min 1e-10 -sweep_max 1e10 -sweep_log -sweep_n 9 > "$tmp/h.tsv" 2>/dev/null
flagged "hard spheres, mass ratios 1e-10..1e10" "$tmp/h.tsv" "mass_ratio:"
$B transport -collision maxwell_improved -d 3 -alpha11 0.9 -alpha12 0.9 -alpha22 0.6 -mu 20 -sweep x1 -sweep_min 1e-10 -sweep_max 1e-3 -sweep_log -sweep_n 8 > "$tmp/i.tsv" 2>/dev/null
grep -v '^#' "$tmp/i.tsv" > "$tmp/t"; res=$(awk -f tests/huge.awk "$tmp/t")
[ -z "$res" ] && [ "$(grep -vc '^#' "$tmp/i.tsv")" -eq 9 ] && ok "maxwell_improved, x1 1e-10..1e-3 at mu = 20: no unflagged row above 1e8" || bad "maxwell_improved small x1: $res"
$B transport -d 3 -alpha11 0.636098 -alpha22 0.921356 -alpha12 0.258401 -x1 0.999999 -mu 0.00557092 > "$tmp/x.tsv" 2>/dev/null
[ "$(col "$tmp/x.tsv" status)" = "small_x:1e-06" ] && ok "x2 = 1e-6, coefficients 1e17: status small_x:1e-06" || bad "x2 = 1e-6: status $(col "$tmp/x.tsv" status)"
# ordinary rows keep "ok"
$B transport -collision hard_spheres -mu 2 -x1 0.3 > "$tmp/n.tsv" 2>/dev/null
[ "$(col "$tmp/n.tsv" heat_status)" = ok ] && ok "an ordinary hard-sphere row stays ok" || bad "ordinary row: $(col "$tmp/n.tsv" heat_status)"
finish cli_poles
