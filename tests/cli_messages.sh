#!/bin/sh
# Messages (issue 19, item 5): options of another path are "not available with ...", not
# unknown; a number below the smallest normal double is named so; a folder given to
# -restart is reported as -restart.
cd "$(dirname "$0")/.." || exit 1
. tests/cli_lib.sh
S3="-species 3 -masses 1,2,3 -x 0.3,0.3,0.4"
expect_error dsmc "-collision hard_spheres -checkpoint $tmp/c.ck" "option -checkpoint is not available with -collision hard_spheres"
expect_error dsmc "$S3 -checkpoint $tmp/c.ck" "option -checkpoint is not available with -species 3"
expect_error dsmc "-collision hard_spheres -restart $tmp/c.ck" "option -restart is not available with -collision hard_spheres"
expect_error transport "-collision hard_spheres -elastic_reference" "option -elastic_reference is not available with -collision hard_spheres"
expect_error transport "-collision hard_spheres -hcs_cumulant exact" "option -hcs_cumulant is not available with -collision hard_spheres"
# one vocabulary: -hcs_cumulant applies on the s-species and improved-model paths (the heat
# coefficients change with the exact fourth moments, the viscosity does not)
for O in "$S3" "-collision maxwell_improved"; do
  $B transport $O 2> /dev/null > "$tmp/g.tsv"; $B transport $O -hcs_cumulant exact 2> /dev/null > "$tmp/e.tsv"
  if [ -n "$(col "$tmp/g.tsv" kappa)" ] && [ "$(col "$tmp/g.tsv" eta)" = "$(col "$tmp/e.tsv" eta)" ] && [ "$(col "$tmp/g.tsv" kappa)" != "$(col "$tmp/e.tsv" kappa)" ]; then ok "transport $O -hcs_cumulant exact: applied (kappa $(col "$tmp/g.tsv" kappa) -> $(col "$tmp/e.tsv" kappa), eta unchanged)"
  else bad "transport $O -hcs_cumulant exact: kappa '$(col "$tmp/g.tsv" kappa)' -> '$(col "$tmp/e.tsv" kappa)', eta '$(col "$tmp/g.tsv" eta)' -> '$(col "$tmp/e.tsv" eta)'"; fi
done
expect_error spectrum "$S3 -spectrum_table modes" "option -spectrum_table is not available with -species 3"
expect_error hcs "-collision hard_spheres -relax" "option -relax is not available with -collision hard_spheres"
expect_error transport "-multi_monitor" "option -multi_monitor was renamed -transport_monitor"
expect_error transport "$S3 -multi_heat_ksp_type gmres" "option -multi_heat_ksp_type was renamed -heat_ksp_type"
expect_error transport "-collision hard_spheres -elastic_reference -foo 1" "unknown option -foo .*; option -elastic_reference is not available"
expect_error hcs "-checkpoint 1" "unknown option -checkpoint"
expect_error hcs "-x1 1e-320" "option -x1 = 1e-320 is below the smallest normal double"
expect_error transport "-mu 1e400" "option -mu = 1e400 is beyond the largest double"
expect_error transport "-species 3 -masses 1,2,3 -x 0.3,1e-320,0.7" "option -x: value 2 = 1e-320 is below the smallest normal double"
expect_error hcs "-series mu -series_values 1,1e-320" "option -series_values: 1e-320 is below the smallest normal double"
mkdir -p "$tmp/dir"
expect_error dsmc "-x1 0.1 -N 2000 -restart $tmp/dir" "option -restart: $tmp/dir is a directory"
expect_error dsmc-spatial "-restart $tmp/dir" "option -restart: $tmp/dir is a directory"
finish cli_messages
