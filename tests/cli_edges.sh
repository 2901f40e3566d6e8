#!/bin/sh
# Edges of the command-line layer shared by hcs, transport, spectrum, spatial (issue 10,
# items 2, 4, 5, 6): no silent loss of output, every bad input is one line, -help helps;
# then the seeded fuzz (tests/fuzz.sh, >= 3000 parameter sets).
cd "$(dirname "$0")/.." || exit 1
. tests/cli_lib.sh

# ---- 2. no silent loss of output ------------------------------------------------------
expect_error hcs "-o /dev/full" "option -o: writing the table to /dev/full failed"
[ -f /proc/version ] && expect_error hcs "-o /proc/version" "option -o: /proc/version is read-only"
expect_error hcs "-o $tmp" "is a directory"
expect_error transport "-o /nonexistent-dir/t.tsv" "there is no folder /nonexistent-dir"
for c in hcs transport spectrum spatial; do
  $B $c -d 2 > /dev/full 2> "$tmp/err"; rc=$?
  [ $rc -eq 1 ] && [ "$(wc -l < "$tmp/err")" -eq 1 ] && grep -q "^immix: error: .*standard output" "$tmp/err" && ok "$c > /dev/full: exit 1, one line" || bad "$c > /dev/full: exit $rc, $(head -c 200 "$tmp/err")"
done
$B hcs -help > /dev/full 2> "$tmp/err"; rc=$?
[ $rc -eq 1 ] && [ "$(wc -l < "$tmp/err")" -eq 1 ] && ok "hcs -help > /dev/full: exit 1, one line" || bad "hcs -help > /dev/full: exit $rc, $(head -c 200 "$tmp/err")"
# a good -o: the table, no temporary file left, the old file's mode kept, a symbolic link followed
echo "old table" > "$tmp/keep.tsv"; chmod 640 "$tmp/keep.tsv"; ln -s keep.tsv "$tmp/link.tsv"
$B hcs -sweep mu -sweep_n 5 -o "$tmp/link.tsv"
[ -L "$tmp/link.tsv" ] && [ "$(grep -vc '^#' "$tmp/keep.tsv")" -eq 6 ] && ok "-o through a symbolic link replaces the file it points to" || bad "-o symlink: $(ls -l "$tmp" | tr '\n' ' ')"
[ "$(stat -c %a "$tmp/keep.tsv")" = 640 ] && ok "-o keeps the mode of the file it replaces" || bad "-o mode $(stat -c %a "$tmp/keep.tsv")"
[ -z "$(ls "$tmp" | grep '\.tmp')" ] && ok "-o leaves no temporary file" || bad "-o left $(ls "$tmp" | grep '\.tmp')"
# a write that fails half way (file size limit set on the running process after 1 s, SIGXFSZ
# ignored; 300000 rows take about 2.7 s on this machine kind, and the table is written at the end)
# leaves the old file as it was and no temporary file
echo "old table" > "$tmp/old.tsv"
( trap '' XFSZ; exec $B hcs -sweep mu -sweep_n 300000 -o "$tmp/old.tsv" ) 2> "$tmp/err" &
pid=$!
sleep 1
if prlimit --pid $pid --fsize=20000:20000 2> /dev/null; then
  wait $pid; rc=$?
  if [ $rc -eq 1 ] && [ "$(cat "$tmp/old.tsv")" = "old table" ] && [ -z "$(ls "$tmp" | grep 'old.tsv.tmp')" ] && [ "$(wc -l < "$tmp/err")" -eq 1 ] && grep -q "old file is unchanged" "$tmp/err"; then ok "write failing half way (file size limit): exit 1, one line, old file unchanged, no temporary file"
  else bad "failing write: exit $rc, old.tsv = '$(head -c 40 "$tmp/old.tsv")', files: $(ls "$tmp" | tr '\n' ' '), err: $(head -c 200 "$tmp/err")"; fi
else wait $pid; echo "SKIP failing write: prlimit could not limit the running process"; fi

# ---- 4. every bad input is one line ---------------------------------------------------
head -c 300 /dev/urandom > "$tmp/garbage.opts"
printf -- '-mu 2\n\001\002binary\n' > "$tmp/ctrl.opts"
printf -- '-mu 2\nthis is not an option\n' > "$tmp/words.opts"
printf -- '-mu 2 3\n' > "$tmp/two.opts"
printf -- '-\316\274 2\n' > "$tmp/utf.opts"
printf -- '-d 2 # dimension\n\n   # only a comment\n-series_values "0.5, 2"\n-series mu\n' > "$tmp/good.opts"
for c in hcs transport spectrum spatial; do
  expect_error $c "-options_file $tmp/garbage.opts" "option -options_file: $tmp/garbage.opts is not a text file"
  expect_error $c "-options_file $tmp/nonexistent.opts" "option -options_file: cannot read"
  expect_error $c "-options_file $tmp" "is a directory"
  expect_error $c "-μ 2" "'-μ' is not a valid option name"
  expect_error $c "-d 9" "option -d = 9 is outside the allowed range \[1, 8\]"
done
expect_error hcs "-options_file $tmp/ctrl.opts" "not a text file (byte 0x01 in line 2)"
expect_error hcs "-options_file $tmp/words.opts" "line 2: 'this' is not an option"
expect_error hcs "-options_file $tmp/two.opts" "line 1: more than one value after -mu"
expect_error hcs "-options_file $tmp/utf.opts" "is not a valid option name"
expect_error hcs "-options_file" "option -options_file needs a file name"
printf -- '-options_file %s\n' "$tmp/good.opts" > "$tmp/nested.opts"
expect_error hcs "-options_file $tmp/nested.opts" "line 1: -options_file inside an options file is not read"
expect_error hcs "-mu 2 stray" "'stray' is not an option"
expect_error hcs "-mu=2" "'-mu=2' is not a valid option name"
expect_error hcs "-d 0" "option -d = 0 is outside the allowed range \[1, 8\]"
long=$(awk 'BEGIN{s="1"; for(i=0;i<100000;i++) s=s "0"; print s}')
expect_error hcs "-mu $long" "option -mu: the value '1000"
expect_error hcs "-d $long" "option -d: the value"
expect_error transport "-sweep_n $long" "option -sweep_n: the value"
expect_error hcs "-series mu -series_values 2,abc" "option -series_values: 'abc' is not a number"
expect_error transport "-series mu -series_values 2,$long" "option -series_values: '1000"
expect_error hcs "-series mu -series_values $(awk 'BEGIN{for(i=1;i<=65;i++) printf "%s%d", (i > 1 ? "," : ""), i}')" "65 values given, at most 64"
expect_error hcs "-mu 1$(awk 'BEGIN{for(i=0;i<300;i++) printf "0"}')" "has 301 characters"
# a good option file with comments, blank lines, a quoted value
$B hcs -options_file "$tmp/good.opts" > "$tmp/t" 2> "$tmp/err"; rc=$?
[ $rc -eq 0 ] && [ ! -s "$tmp/err" ] && [ "$(grep -vc '^#' "$tmp/t")" -eq 3 ] && ok "option file with comments, blank lines and a quoted list" || bad "good option file: exit $rc, $(head -c 200 "$tmp/err")"
# an option given twice: one warning line, the last one wins, the table is written
$B hcs -mu 2 -x1 0.3 -mu 3 > "$tmp/t" 2> "$tmp/err"; rc=$?
[ $rc -eq 0 ] && [ "$(wc -l < "$tmp/err")" -eq 1 ] && grep -q "^immix: warning: option -mu is given 2 times.*last one wins" "$tmp/err" && [ "$(col "$tmp/t" mu)" = 3 ] && ok "-mu twice: one warning line, mu = 3 used" || bad "-mu twice: exit $rc, mu = $(col "$tmp/t" mu), $(head -c 300 "$tmp/err")"
printf -- '-mu 5\n-x1 0.2\n' > "$tmp/mu.opts"
$B transport -options_file "$tmp/mu.opts" -mu 7 > "$tmp/t" 2> "$tmp/err"; rc=$?
[ $rc -eq 0 ] && [ "$(wc -l < "$tmp/err")" -eq 1 ] && grep -q "warning: option -mu .*$tmp/mu.opts line 1.*on the command line.*last one wins" "$tmp/err" && [ "$(col "$tmp/t" mu)" = 7 ] && ok "-mu in a file and on the command line: one warning line naming both, mu = 7 used" || bad "-mu file + command line: exit $rc, mu = $(col "$tmp/t" mu), $(head -c 300 "$tmp/err")"
# spatial names the option given, never suggests -tracer to who gave it
$B spatial -tracer > "$tmp/out" 2> "$tmp/err"; rc=$?
[ $rc -eq 1 ] && [ "$(wc -l < "$tmp/err")" -eq 1 ] && grep -q "option -tracer" "$tmp/err" && ! grep -q "use -tracer" "$tmp/err" && ok "spatial -tracer: one line naming -tracer, no 'use -tracer'" || bad "spatial -tracer: exit $rc, $(head -c 300 "$tmp/err")"
expect_error spatial "-x1 0" "option -x1 = 0"
expect_error spatial "-x1 1" "option -x1 = 1"
# the ordered phase: the spatial hierarchy needs HCS moments of degree N, steady only up to 2 here;
# the message names the spatial command's own remedy (not immix spectrum's -spectrum_assembly)
expect_error spatial "-d 2 -mu 15 -x1 1e-3 -alpha11 0.9 -alpha12 0.9 -alpha22 0.6 -spatial_degree 4" "spatial: the moment hierarchy of degree 4 does not exist for this mixture: .*steady only up to degree 2 here (ordered phase.*lower -spatial_degree to 3 or less"
grep -q spectrum_assembly "$tmp/err" && bad "spatial: the ordered-phase message names -spectrum_assembly, an option of immix spectrum" || ok "spatial: the ordered-phase message does not name -spectrum_assembly"

# ---- 5. -help helps -------------------------------------------------------------------
# options that would take minutes to compute: -help must list and exit 0 at once
heavy_hcs="-sweep mu -sweep_n 10000000"; heavy_transport="-sweep mu -sweep_n 2000000"
heavy_spectrum="-sweep mu -sweep_n 1000000"; heavy_spatial="-k_n 100000 -spatial_degree 8"
for c in hcs transport spectrum spatial; do
  eval "heavy=\$heavy_$c"
  start=$(date +%s)
  timeout 30 $B $c $heavy -help > "$tmp/h" 2> "$tmp/err"; rc=$?
  el=$(( $(date +%s) - start ))
  [ $rc -eq 0 ] && [ $el -le 10 ] && [ ! -s "$tmp/err" ] && ! grep -q "^mu	" "$tmp/h" && ok "$c -help: exit 0 in $el s, no table, nothing on stderr" || bad "$c -help: exit $rc in $el s, $(grep -c "^mu	" "$tmp/h") table headers, $(head -c 200 "$tmp/err")"
  first=$(grep -m1 '^ *-[a-z]' "$tmp/h")
  case "$first" in "  -d <"*) ok "$c -help: immix's options first ($first)";; *) bad "$c -help: first option line is '$first'";; esac
  grep -q -- "-on_error_attach_debugger" "$tmp/h" && bad "$c -help shows PETSc's generic options" || ok "$c -help: no PETSc generic options"
  grep -q "^  -d <3 : 3>: Spatial dimension; allowed \[1, 8\]$" "$tmp/h" || grep -q "^  -d <now 3 : formerly 3>: Spatial dimension; allowed \[1, 8\]$" "$tmp/h" && ok "$c -help: -d with default, meaning and range" || bad "$c -help: -d line $(grep -- '^  -d ' "$tmp/h")"
  timeout 30 $B $c -help petsc > "$tmp/hp" 2>&1; rc=$?
  [ $rc -eq 0 ] && grep -q -- "-on_error_attach_debugger" "$tmp/hp" && grep -q -- "^  -d <" "$tmp/hp" && ok "$c -help petsc: PETSc's generic list and immix's options" || bad "$c -help petsc: exit $rc"
done
for c in hcs transport spectrum; do # the s-species commands too
  timeout 30 $B $c -species 3 -sweep mu -sweep_n 2000000 -help > "$tmp/h3" 2> "$tmp/err"; rc=$?
  [ $rc -eq 0 ] && [ ! -s "$tmp/err" ] && ! grep -q "^mu	" "$tmp/h3" && grep -q "^  -species <" "$tmp/h3" && ok "$c -species 3 -help: exit 0, options listed, no table" || bad "$c -species 3 -help: exit $rc, $(head -c 200 "$tmp/err")"
done
grep -q "^  -mu <1 : 1>: Mass ratio m1/m2 (binary); allowed (0, inf)$" "$tmp/h" && ok "-help: -mu shows default, meaning, range (0, inf)" || bad "-help -mu line: $(grep -- '^  -mu ' "$tmp/h")"
mix="-d -species -alpha -masses -x -restitution -mu -x1 -alpha11 -alpha22 -alpha12 -tracer"
sweep="-sweep -sweep_min -sweep_max -sweep_n -sweep_log -series -series_values"
help_lists hcs $mix $sweep -relax -relax_tau_max -relax_n -relax_M0 -near_critical -o
help_lists transport $mix $sweep -transport_critical_tol -elastic_reference -hcs_cumulant -transport_monitor -ksp_view -ksp_type -pc_type -o
help_lists spectrum $mix $sweep -degree -spectrum_assembly -spectrum_table -eps_type -st_type -o
help_lists spatial $mix -spatial_degree -spatial_sector -spatial_table -spatial_track_dk -k_min -k_max -k_n -eps_type -st_type -o
# -transport_monitor: to stderr, never into stdout or the table
P="-d 2 -mu 2 -x1 0.3 -sweep mu -sweep_n 3"
$B transport $P -transport_monitor -o "$tmp/m.tsv" > "$tmp/out" 2> "$tmp/err"; rc=$?
[ $rc -eq 0 ] && [ ! -s "$tmp/out" ] && [ "$(grep -c '^# transport_monitor point' "$tmp/err")" -eq 3 ] && ! grep -q 'transport_monitor point' "$tmp/m.tsv" && ok "-transport_monitor -o: 3 monitor lines on stderr, stdout empty, none in the table" || bad "-transport_monitor -o: exit $rc, stdout $(wc -l < "$tmp/out") lines, stderr $(grep -c 'transport_monitor point' "$tmp/err") monitor lines"
$B transport $P -transport_monitor > "$tmp/out" 2> "$tmp/err"
! grep -q 'transport_monitor point' "$tmp/out" && [ "$(grep -c '^# transport_monitor point' "$tmp/err")" -eq 3 ] && [ "$(grep -vc '^#' "$tmp/out")" -eq 4 ] && ok "-transport_monitor to stdout: the table only on stdout, the monitor on stderr" || bad "-transport_monitor stdout: $(grep -c 'transport_monitor point' "$tmp/out") monitor lines in stdout"

# ---- 6. the seeded fuzz (>= 3000 parameter sets, every command and collision model, the Python module) --
if sh tests/fuzz.sh > "$tmp/fuzz" 2>&1; then ok "$(tail -n 1 "$tmp/fuzz")"; else grep '^FUZZFAIL' "$tmp/fuzz" | head -n 20 | sed 's/^/FAIL /'; bad "$(tail -n 1 "$tmp/fuzz")"; fi
cat "$tmp/fuzz" | grep -v '^FUZZFAIL' | sed 's/^/  /'
finish cli_edges
