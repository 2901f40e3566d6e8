#!/bin/sh
# Fault tests of `immix dsmc` checkpoints (docs/dsmc.md, "Checkpoints"): kill -9 at seeded
# random moments and restart bit for bit; truncated and bit-flipped checkpoints; a checkpoint
# that cannot be written; restarts with other options; two runs on one checkpoint; a
# checkpoint of another number of ranks; the memory estimate.  Every refusal must be one
# line on stderr ("immix: error: ..."), a nonzero exit status and no table.
# Prints "N passed, M failed".
cd "$(dirname "$0")/.." || exit 1
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
. tests/cli_lib.sh
SEED=${IMMIX_FAULT_SEED:-20261215}
# the table without comment lines and without the timing column
strip() { grep -v '^#' "$1" | awk -F'\t' 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "collisions_per_second") c = i } { s = ""; for (i = 1; i <= NF; i++) if (i != c) s = s $i "\t"; print s }'; }
# refused RC ERRFILE OUTFILE TEXT NAME: exit != 0, exactly one "immix: error:" line containing
# TEXT and nothing else from immix on stderr (mpiexec's own banner is allowed, and the
# warning that an option given twice takes its last value: these tests override options), no table
refused() {
  n=$(grep -c '^immix: error:' "$2"); other=$(grep -v '^immix: error:' "$2" | grep -c -v -e '^---' -e '^ *$' -e '^immix: warning: option .* is given [0-9]* times' -e 'Primary job' -e 'non-zero exit' -e 'has been aborted' -e 'mpiexec detected' -e 'the job to be terminated' -e 'Process name' -e 'Exit code')
  if [ "$1" -ne 0 ] && [ "$n" -eq 1 ] && [ "$other" -eq 0 ] && [ ! -s "$3" ] && grep -q -- "$4" "$2"; then ok "$5: $(grep '^immix: error:' "$2")"
  else bad "$5 (exit $1, $n error lines, $other other lines, table $( [ -s "$3" ] && echo written || echo absent)): $(head -c 400 "$2")"; fi
}
# flip bit BIT of byte OFFSET of FILE in place
flip() {
  b=$(od -An -tu1 -j "$2" -N1 "$1" | tr -d ' ')
  v=$(( b ^ (1 << $3) ))
  printf "$(printf '\\%03o' "$v")" | dd of="$1" bs=1 seek="$2" conv=notrunc 2> /dev/null
}
size() { wc -c < "$1" | tr -d ' '; }
# try COMMAND...: runs it with -o $tmp/o.tsv (removed first), stderr in $tmp/e, status in rc
try() { rm -f "$tmp/o.tsv"; "$@" -o "$tmp/o.tsv" 2> "$tmp/e"; rc=$?; }

# 1. kill -9 at seeded random moments, restart each time from the last checkpoint, finish:
#    the table equals the uninterrupted run's (checkpoints every 500 tau and after each replica)
K="-d 3 -alpha 0.8 -mu 2 -x1 0.01 -N 10000 -tau_equil 10 -tau_sample 3000 -replicas 3 -seed 11 -dsmc_lag_max 20 -dsmc_nlag 40"
$B dsmc $K -o "$tmp/k0.tsv" 2> "$tmp/ek0"
delays=$(awk -v s="$SEED" 'BEGIN { srand(s); for (i = 0; i < 4; i++) printf "%.2f ", 0.05 + 0.6 * rand() }')
kills=0; midrun=0
for dl in $delays; do
  if [ -s "$tmp/kc" ]; then r="-restart $tmp/kc"; else r="-checkpoint $tmp/kc"; fi
  $B dsmc $K $r -checkpoint_tau 500 -o "$tmp/k1.tsv" 2> "$tmp/ek1" &
  pid=$!
  # the delay counts from the moment this process holds the lock (set-up done), at most 60 s
  for i in $(seq 1 600); do [ "$(cat "$tmp/kc.lock" 2> /dev/null)" = "$pid" ] && break; kill -0 $pid 2> /dev/null || break; sleep 0.1; done
  sleep "$dl"
  if kill -9 $pid 2> /dev/null; then kills=$((kills + 1)); fi
  wait $pid 2> /dev/null; rc=$?
  [ $rc -eq 137 ] && [ -s "$tmp/kc" ] && [ -e "$tmp/kc.lock" ] && midrun=$((midrun + 1))
done
if [ -s "$tmp/kc" ]; then r="-restart $tmp/kc"; else r="-checkpoint $tmp/kc"; fi
$B dsmc $K $r -o "$tmp/k2.tsv" 2> "$tmp/ek2"; rc=$?
if [ $rc -eq 0 ] && [ $midrun -ge 1 ] && strip "$tmp/k0.tsv" > "$tmp/a" && strip "$tmp/k2.tsv" > "$tmp/b" && [ -s "$tmp/a" ] && cmp -s "$tmp/a" "$tmp/b"; then
  ok "dsmc: $kills x kill -9 (delays $delays s, seed $SEED; $midrun left a checkpoint and a stale lock), restart: table equal to the uninterrupted run bit for bit"
else bad "dsmc: kill -9 restarts (rc $rc, kills $kills, midrun $midrun): $(diff "$tmp/a" "$tmp/b" | head -4) $(head -3 "$tmp/ek2")"; fi

# a checkpoint with a replica mid-run (interrupted at tau 35 of replica 1) and a finished one
O="-d 3 -alpha 0.8 -mu 2 -x1 0.01 -N 4000 -tau_equil 10 -tau_sample 60 -replicas 2 -seed 5 -dsmc_lag_max 20 -dsmc_nlag 40"
$B dsmc $O -checkpoint "$tmp/mid" -dsmc_interrupt_tau 35 -o "$tmp/mid.tsv" 2> /dev/null
$B dsmc $O -checkpoint "$tmp/fin" -o "$tmp/fin.tsv" 2> /dev/null
if [ -s "$tmp/mid" ] && [ -s "$tmp/fin" ] && [ ! -e "$tmp/mid.lock" ] && [ ! -e "$tmp/fin.lock" ] && [ ! -e "$tmp/mid.tmp" ]; then ok "dsmc: checkpoints written, no lock or temporary file left ($(size "$tmp/mid") and $(size "$tmp/fin") bytes)"
else bad "dsmc: checkpoint files: $(ls "$tmp")"; fi

# 2. truncation: every cut is refused with one line
len=$(size "$tmp/mid")
for cut in $((len / 2)) $((len - 1)) 20; do
  head -c "$cut" "$tmp/mid" > "$tmp/cut"
  try $B dsmc $O -restart "$tmp/cut"
  refused $rc "$tmp/e" "$tmp/o.tsv" "truncated" "dsmc: checkpoint cut to $cut of $len bytes refused"
done

# 3. bit flips at seeded random offsets (header, options, replica state, checksum) refused
offs=$(awk -v s="$SEED" -v n="$len" 'BEGIN { srand(s + 1); printf "32 %d %d ", 45, n - 1; for (i = 0; i < 3; i++) printf "%d:%d ", 48 + int(rand() * (n - 48)), int(rand() * 8) }')
for ob in $offs; do
  off=${ob%%:*}; bit=0; case "$ob" in *:*) bit=${ob##*:};; esac
  cp "$tmp/mid" "$tmp/flip"; flip "$tmp/flip" "$off" "$bit"
  if cmp -s "$tmp/mid" "$tmp/flip"; then bad "dsmc: bit flip at byte $off did not change the file"; continue; fi
  try $B dsmc $O -restart "$tmp/flip"
  refused $rc "$tmp/e" "$tmp/o.tsv" "option -restart: $tmp/flip" "dsmc: bit $bit of byte $off of $len flipped: refused"
done
# the untouched file still restarts and completes the run of the interrupted one
try $B dsmc $O -restart "$tmp/mid" -checkpoint "$tmp/mid2"
if [ $rc -eq 0 ] && strip "$tmp/o.tsv" > "$tmp/a" && strip "$tmp/fin.tsv" > "$tmp/b" && cmp -s "$tmp/a" "$tmp/b"; then ok "dsmc: the intact checkpoint restarts (to another -checkpoint file) and equals the uninterrupted run"; else bad "dsmc: intact restart (rc $rc): $(head -3 "$tmp/e")"; fi

# 4. a checkpoint that cannot be written is refused before any work, the last good one stays
try $B dsmc $O -checkpoint /dev/full
refused $rc "$tmp/e" "$tmp/o.tsv" "not a regular file" "dsmc: -checkpoint /dev/full refused"
try $B dsmc $O -checkpoint "$tmp/nodir/ck"
refused $rc "$tmp/e" "$tmp/o.tsv" "No such file or directory" "dsmc: -checkpoint in a missing folder refused"
# an unwritable folder: mode 555 (root ignores modes, so for root /proc, where nobody creates files)
mkdir "$tmp/ro"; chmod 555 "$tmp/ro"; ro="$tmp/ro"; [ "$(id -u)" -eq 0 ] && ro=/proc
try $B dsmc $O -checkpoint "$ro/immix-fault-ck"
refused $rc "$tmp/e" "$tmp/o.tsv" "cannot create the lock file $ro/immix-fault-ck.lock" "dsmc: -checkpoint in an unwritable folder ($ro) refused"
# a write that fails in the middle (file size limit 32 MB, state 96 MB, SIGXFSZ ignored: EFBIG)
W="-d 3 -mu 2 -x1 0.01 -N 3000000 -tau_equil 0.5 -tau_sample 0.2 -replicas 1 -dsmc_nlag 10"
rm -f "$tmp/o.tsv"; sh -c "trap '' XFSZ; ulimit -f 65536; exec $B dsmc $W -dsmc_interrupt_tau 0.05 -checkpoint $tmp/big -o $tmp/o.tsv" 2> "$tmp/e"; rc=$?
refused $rc "$tmp/e" "$tmp/o.tsv" "cannot write the checkpoint $tmp/big.tmp" "dsmc: a checkpoint write failing mid-file (EFBIG)"
if [ -s "$tmp/big" ] && [ ! -e "$tmp/big.tmp" ] && [ ! -e "$tmp/big.lock" ] && $B dsmc $W -restart "$tmp/big" -checkpoint "$tmp/big2" -o /dev/null 2> /dev/null; then
  ok "dsmc: after the failed write the first checkpoint stays valid, no temporary file or lock is left"
else bad "dsmc: after the failed write: $(ls "$tmp" | tr '\n' ' ')"; fi

# 5. a restart with other physics or numerics is refused, naming the option (finished and
#    mid-run checkpoints)
# (the option is changed in place, not given twice)
sub() { echo " $O " | sed "s/ $1 / $2 /"; }
for c in "-mu 2:-mu 3:-mu =:fin mid" "-alpha 0.8:-alpha 0.5:-alpha11 (or -alpha) =:fin mid" "-seed 5:-seed 6:-seed =:fin mid" "-N 4000:-N 4001:-N =:fin mid" "-x1 0.01:-x1 0.02:-x1 =:mid" "-tau_sample 60:-tau_sample 70:-tau_sample =:mid" "-replicas 2:-replicas 3:-replicas =:fin" "-d 3:-d 3 -dsmc_rng mt19937:-dsmc_rng =:mid" "-dsmc_nlag 40:-dsmc_nlag 41:-dsmc_nlag =:fin"; do
  from=${c%%:*}; rest=${c#*:}; to=${rest%%:*}; rest=${rest#*:}; want=${rest%%:*}; files=${rest#*:}
  for f in $files; do
    try $B dsmc $(sub "$from" "$to") -restart "$tmp/$f"
    refused $rc "$tmp/e" "$tmp/o.tsv" "written with $want" "dsmc: $to on the $f checkpoint refused"
  done
done
# options that do not change the results may change
$B dsmc $O -restart "$tmp/fin" -checkpoint_interval 5 -dsmc_progress -o "$tmp/o.tsv" 2> /dev/null; rc=$?
if [ $rc -eq 0 ] && strip "$tmp/o.tsv" > "$tmp/a" && strip "$tmp/fin.tsv" > "$tmp/b" && cmp -s "$tmp/a" "$tmp/b"; then ok "dsmc: a restart with other I/O options (-checkpoint_interval, -dsmc_progress) is accepted"; else bad "dsmc: restart with I/O options (rc $rc)"; fi

# 6. a second run on the same checkpoint is refused while the first runs
L="-d 3 -alpha 0.8 -mu 2 -x1 0.01 -N 10000 -tau_equil 10 -tau_sample 100000 -replicas 1 -seed 6"
$B dsmc $L -checkpoint "$tmp/cc" -o "$tmp/l1.tsv" 2> "$tmp/el" &
pid=$!
for i in $(seq 1 300); do [ -s "$tmp/cc" ] && break; sleep 0.1; done
try $B dsmc $L -checkpoint "$tmp/cc"
refused $rc "$tmp/e" "$tmp/o.tsv" "in use by another run (process $pid holds" "dsmc: a second run on the checkpoint of a running one"
try $B dsmc $L -restart "$tmp/cc"
refused $rc "$tmp/e" "$tmp/o.tsv" "in use by another run" "dsmc: a -restart from the checkpoint of a running one"
kill -TERM $pid; wait $pid; rc=$?
if [ $rc -ne 0 ] && [ ! -e "$tmp/cc.lock" ] && grep -q INTERRUPTED "$tmp/l1.tsv"; then ok "dsmc: SIGTERM ends the first run (exit $rc) with its table; its lock is gone"; else bad "dsmc: SIGTERM of the first run (rc $rc)"; fi

# 7. a checkpoint of another number of ranks says what it needs
$B dsmc $O -checkpoint "$tmp/r1" -dsmc_interrupt_tau 35 -o /dev/null 2> /dev/null
mpiexec -n 2 $B dsmc $O -checkpoint "$tmp/r2" -dsmc_interrupt_tau 35 -o /dev/null 2> /dev/null
try $B dsmc $O -restart "$tmp/r2"
refused $rc "$tmp/e" "$tmp/o.tsv" "written by 2 ranks.*restart with mpiexec -n 2" "dsmc: serial restart of a 2-rank checkpoint"
try mpiexec -n 2 $B dsmc $O -restart "$tmp/r1"
refused $rc "$tmp/e" "$tmp/o.tsv" "written by 1 rank: restart without mpiexec" "dsmc: 2-rank restart of a serial checkpoint"
try mpiexec -n 2 $B dsmc $(sub "-mu 2" "-mu 3") -restart "$tmp/r2"
refused $rc "$tmp/e" "$tmp/o.tsv" "written with -mu =" "dsmc: 2-rank restart with another -mu (one line from 2 ranks)"

# 8. memory: N = 2e9 is refused up front with the estimate
try $B dsmc -d 3 -N 2000000000 -x1 0.01
refused $rc "$tmp/e" "$tmp/o.tsv" "needs about [0-9.]* GB of memory (32 bytes per particle x N = 2e+09" "dsmc: -N 2000000000 refused with the memory estimate"
try $B dsmc $(sub "-dsmc_nlag 40" "-dsmc_nlag 100000") -dsmc_blocks 10000
refused $rc "$tmp/e" "$tmp/o.tsv" "32-bit index range" "dsmc: result records beyond the index range refused"
finish cli_faults
