#!/bin/sh
# File safety (issue 19, item 3): symbolic links planted at every side file the program
# creates (temporary files, locks) are never followed; nothing outside the run's own
# files changes; -o onto a read-only file is refused in one line; file names of up to
# NAME_MAX bytes work; SIGINT/SIGTERM/SIGHUP during a write leave no temporary file.
cd "$(dirname "$0")/.." || exit 1
. tests/cli_lib.sh

run="$tmp/run"; out="$tmp/outside"; mkdir -p "$run" "$out"
echo "victim data" > "$out/victim"; chmod 644 "$out/victim"
snap() { (cd "$out" && find . -printf '%P %y %s %m %T@ %l\n' | sort && md5sum victim) > "$1"; }
snap "$tmp/before"
# plant: a link to the victim and a dangling link (its target would be created in $out)
plant() { for f in "$@"; do ln -sf "$out/victim" "$run/$f"; ln -sf "$out/new-$f" "$run/$f.dangling"; done; }
# every planted link is still a link to where it pointed; nothing in $out changed
unchanged() {
  snap "$tmp/after"
  if cmp -s "$tmp/before" "$tmp/after"; then ok "$1: nothing outside the run's files changed"
  else bad "$1: files outside changed: $(diff "$tmp/before" "$tmp/after" | head -4 | tr '\n' ' ')"; fi
}

# 1. immix dsmc -checkpoint: FILE.tmp and FILE.lock planted
DS="-d 3 -alpha 0.8 -mu 2 -x1 0.1 -N 2000 -tau_equil 2 -tau_sample 5 -replicas 1 -seed 3"
plant c.ck.tmp c.ck.0.tmp
$B dsmc $DS -checkpoint "$run/c.ck" -o "$run/d.tsv" 2> "$tmp/e"; rc=$?
[ $rc -eq 0 ] && [ -s "$run/c.ck" ] && [ -L "$run/c.ck.tmp" ] && ok "dsmc: a link at c.ck.tmp is left alone, the checkpoint written" || bad "dsmc with a link at c.ck.tmp (rc $rc): $(head -c 300 "$tmp/e")"
unchanged "dsmc -checkpoint with a link at FILE.tmp"
rm -f "$run/c.ck"
plant c.ck.lock
expect_error dsmc "$DS -checkpoint $run/c.ck -o $run/d.tsv" "lock file $run/c.ck.lock is a symbolic link"
unchanged "dsmc -checkpoint with a link at FILE.lock"
rm -f "$run/c.ck.lock"; ln -sf "$out/new-lock" "$run/c.ck.lock"
expect_error dsmc "$DS -checkpoint $run/c.ck -o $run/d.tsv" "is a symbolic link"
unchanged "dsmc -checkpoint with a dangling link at FILE.lock"
rm -f "$run/c.ck.lock"; ln "$out/victim" "$run/c.ck.lock" 2>/dev/null && {
  expect_error dsmc "$DS -checkpoint $run/c.ck -o $run/d.tsv" "not a regular file of its own"
  unchanged "dsmc -checkpoint with a hard link at FILE.lock"
  rm -f "$run/c.ck.lock"; }
# the checkpoint itself a link: refused (not replaced, not followed)
ln -sf "$out/victim" "$run/c.ck"
expect_error dsmc "$DS -checkpoint $run/c.ck -o $run/d.tsv" "not a regular file"
unchanged "dsmc -checkpoint that is a link"
rm -f "$run/c.ck"

# 2. immix dsmc-spatial -checkpoint (with -dsmcs_amp2: FILE.amp2 too, under the one FILE.lock), -dsmcs_curves
SP="-d 2 -alpha11 0.9 -alpha12 0.9 -alpha22 0.6 -mu 2 -x1 0.2 -N 2000 -replicas 2 -tau_equil 0.5 -tau_run 1 -dsmcs_L 12 -dsmcs_cells 20 -dsmcs_amp 0.05 -seed 3"
plant s.ck.tmp s.ck.amp2.tmp cur.dat.tmp
$B dsmc-spatial $SP -dsmcs_amp2 0.1 -checkpoint "$run/s.ck" -dsmcs_curves "$run/cur.dat" -o "$run/s.tsv" 2> "$tmp/e"; rc=$?
[ $rc -eq 0 ] && [ -s "$run/s.ck" ] && [ -s "$run/s.ck.amp2" ] && [ -s "$run/cur.dat" ] && [ -L "$run/s.ck.tmp" ] && ok "dsmc-spatial: links at s.ck.tmp, s.ck.amp2.tmp, cur.dat.tmp left alone; checkpoints and curves written" || bad "dsmc-spatial with planted links (rc $rc): $(head -c 300 "$tmp/e")"
unchanged "dsmc-spatial -checkpoint, -dsmcs_curves with links at the temporary files"
rm -f "$run/s.ck" "$run/s.ck.amp2"
plant s.ck.lock
expect_error dsmc-spatial "$SP -checkpoint $run/s.ck -o $run/s.tsv" "lock file $run/s.ck.lock is a symbolic link"
unchanged "dsmc-spatial -checkpoint with a link at FILE.lock"
rm -f "$run/s.ck.lock"

# 3. -o of every kind of command: a link at FILE.tmp is not followed
plant t.tsv.tmp
$B hcs -sweep mu -sweep_n 3 -o "$run/t.tsv" 2> "$tmp/e" && [ -L "$run/t.tsv.tmp" ] && [ "$(grep -vc '^#' "$run/t.tsv")" -eq 4 ] && ok "hcs -o: a link at FILE.tmp is left alone" || bad "hcs -o with a link at FILE.tmp: $(head -c 200 "$tmp/e")"
unchanged "-o with links at FILE.tmp"
[ -z "$(ls "$run" | grep '\.tmp[A-Za-z0-9]\{6\}$')" ] && ok "no temporary file left in the run's folder" || bad "temporary files left: $(ls "$run" | grep '\.tmp')"

# 4. -o onto a read-only file: refused in one line, the file unchanged
echo "read-only table" > "$tmp/ro.tsv"; chmod 444 "$tmp/ro.tsv"
expect_error hcs "-o $tmp/ro.tsv" "option -o: $tmp/ro.tsv is read-only"
[ "$(cat "$tmp/ro.tsv")" = "read-only table" ] && ok "-o: the read-only file is unchanged" || bad "-o replaced a read-only file"
chmod 644 "$tmp/ro.tsv"; ln -s ro.tsv "$tmp/rolink.tsv"; chmod 444 "$tmp/ro.tsv"
expect_error transport "-o $tmp/rolink.tsv" "is read-only"
echo "curves" > "$tmp/ro.dat"; chmod 444 "$tmp/ro.dat"
expect_error dsmc-spatial "$SP -dsmcs_curves $tmp/ro.dat -o /dev/null" "option -dsmcs_curves: $tmp/ro.dat is read-only"

# 5. file names of 246..255 bytes (NAME_MAX): written, no temporary left
for n in 246 250 255; do
  f=$(printf "%0${n}d" 0)
  $B hcs -o "$tmp/$f" 2> "$tmp/e"; rc=$?
  [ $rc -eq 0 ] && [ "$(grep -vc '^#' "$tmp/$f")" -eq 2 ] && [ -z "$(ls "$tmp" | grep '\.tmp')" ] && ok "-o with a file name of $n bytes" || bad "-o name of $n bytes (rc $rc): $(head -c 200 "$tmp/e")"
  rm -f "$tmp/$f"
done

# a checkpoint name of 250 bytes works (lock and temporary file within NAME_MAX); 252 is refused in one line
f=$(printf "%0250d" 0)
$B dsmc $DS -checkpoint "$run/$f" -o /dev/null 2> "$tmp/e"; rc=$?
[ $rc -eq 0 ] && [ -s "$run/$f" ] && [ -z "$(ls "$run" | grep "^$f\.")" ] && ok "dsmc -checkpoint with a name of 250 bytes: written, no lock or temporary left" || bad "-checkpoint 250 bytes (rc $rc): $(head -c 200 "$tmp/e")"
rm -f "$run/$f"
expect_error dsmc "$DS -checkpoint $run/$(printf "%0252d" 0) -o /dev/null" "has 252 bytes; its lock file NAME.lock needs 5 more: at most 250 bytes"

# 6. a signal during the write of a large table: no temporary file left, one line, exit 128+sig
for s in INT TERM HUP; do
  d="$tmp/sig$s"; mkdir -p "$d"
  $B hcs -sweep mu -sweep_n 3000000 -o "$d/big.tsv" 2> "$tmp/e" & p=$!
  i=0; while ! ls "$d" | grep -q 'big.tsv.tmp' && [ $i -lt 3000 ]; do sleep 0.01; i=$((i + 1)); done
  kill -$s $p; wait $p; rc=$?
  if [ $i -ge 3000 ]; then bad "SIG$s: no temporary file seen"
  elif [ -z "$(ls "$d")" ] && [ $rc -gt 128 ] && [ "$(wc -l < "$tmp/e")" -eq 1 ] && grep -q "stopped by SIG$s" "$tmp/e"; then ok "SIG$s during a table write: exit $rc, one line, no temporary file"
  else bad "SIG$s during a write (rc $rc): left '$(ls "$d")', $(head -c 300 "$tmp/e")"; fi
done
# 7. SIGHUP (a closed terminal) during a DSMC run: as SIGTERM, a last checkpoint and the statistics so far
d="$tmp/hup"; mkdir -p "$d"
$B dsmc -d 3 -alpha 0.8 -mu 2 -x1 0.01 -N 200000 -tau_equil 10 -tau_sample 600 -replicas 4 -seed 5 -checkpoint "$d/k.ck" -o "$d/k.tsv" 2> "$tmp/e" & p=$!
sleep 2; kill -HUP $p; wait $p; rc=$?
[ $rc -eq 1 ] && [ -s "$d/k.ck" ] && grep -q INTERRUPTED "$d/k.tsv" && grep -q "SIGHUP received" "$tmp/e" && ! grep -q PETSC "$tmp/e" && ok "dsmc: SIGHUP writes a checkpoint and the statistics so far (exit 1)" || bad "dsmc SIGHUP (rc $rc): $(head -c 300 "$tmp/e")"
$B dsmc-spatial -N 40000 -replicas 3 -tau_equil 1 -tau_run 300 -checkpoint "$d/s.ck" -o "$d/s.tsv" 2> "$tmp/e" & p=$!
sleep 2; kill -HUP $p; wait $p; rc=$?
[ $rc -eq 1 ] && [ -s "$d/s.ck" ] && grep -q INCOMPLETE "$d/s.tsv" && [ "$(wc -l < "$tmp/e")" -eq 1 ] && ok "dsmc-spatial: SIGHUP writes a checkpoint, the table marked INCOMPLETE (exit 1, one line)" || bad "dsmc-spatial SIGHUP (rc $rc): $(head -c 300 "$tmp/e")"
[ -z "$(ls "$d" | grep '\.tmp')" ] && ok "SIGHUP during DSMC: no temporary file left" || bad "SIGHUP left $(ls "$d")"
finish cli_files
