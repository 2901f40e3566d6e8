#!/bin/sh
# CLI tests of `immix dsmc-spatial` (docs/dsmc_spatial.md): bad input in one line, -help,
# the warnings + flags (box longer than the instability length or not checkable, amplitude outside the
# linear regime, too few particles per cell), no NaN, 1 and 2 MPI ranks identical.
cd "$(dirname "$0")/.." || exit 1
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
. tests/cli_lib.sh
F3="-d 2 -alpha11 0.9 -alpha12 0.9 -alpha22 0.6 -mu 2 -x1 0.2"
SMALL="-N 4000 -replicas 2 -tau_equil 1 -tau_run 6 -dsmcs_sample_dt 0.5"
expect_error dsmc-spatial "$SMALL -dsmcs_amp 0.6 -dsmcs_modes 2" "exceeds 1"
expect_error dsmc-spatial "-N 4000 -replicas 1" "option -replicas"
expect_error dsmc-spatial "$SMALL -dsmcs_wave sheer" "dsmcs_wave"
expect_error dsmc-spatial "$SMALL -d 1 -dsmcs_wave shear" "needs d >= 2"
expect_error dsmc-spatial "$SMALL -x1 1e-5" "round(x N) = 0 particles"
expect_error dsmc-spatial "-N 4000 -replicas 2 -tau_run 1 -dsmcs_sample_dt 0.01 -dsmcs_dt 0.1" "shorter than the step"
help_lists dsmc-spatial -checkpoint -checkpoint_interval -restart -dsmcs_interrupt_tau -N -dsmcs_cells -dsmcs_L -replicas -dsmcs_dt -tau_equil -tau_run -dsmcs_wave -dsmcs_modes -dsmcs_amp -dsmcs_amp2 -dsmcs_theta_tau -dsmcs_fit_t0 -dsmcs_min_ppc -dsmcs_curves -seed
# flags: a box of 40 l > the shear instability length (21.5 l at this state), 10 per cell, A x 2 = 0.4
$B dsmc-spatial $F3 $SMALL -dsmcs_L 40 -dsmcs_cells 400 -dsmcs_amp 0.2 -o "$tmp/f.tsv" 2> "$tmp/e" || bad "flag run failed: $(head -3 "$tmp/e")"
grep -q "^# WARNING: the box L = 40 l is longer than the shear instability length" "$tmp/f.tsv" && ok "warning: box longer than the instability length" || bad "no instability warning"
grep -q "^# WARNING: 10 particles per cell, below 20: .* by 3/(4 d (N_c - 1)) = 4.17%" "$tmp/f.tsv" && ok "warning: too few particles per cell, with the SD.10 bias 3/(4 d (N_c - 1)) = 4.17% at d = 2" || bad "no fewppc warning"
fl=$(grep -v '^#' "$tmp/f.tsv" | awk -F'\t' 'NR==1{for(i=1;i<=NF;i++) c[$i]=i; next} $c["wave"]=="msd"{print $c["flags"]}')
case "$fl" in *unstable*fewppc*) ok "msd row flagged too: $fl";; *) bad "msd row flags '$fl'";; esac
# no NS theory (s = 3): the box cannot be checked against the instability length: a warning and a flag
$B dsmc-spatial -species 3 -masses 1,2,3 -x 0.3,0.3,0.4 -N 3000 -replicas 2 -tau_equil 1 -tau_run 4 -dsmcs_L 12 -dsmcs_cells 40 -dsmcs_amp 0.05 -o "$tmp/s3.tsv" 2> "$tmp/e" || bad "s = 3 run failed: $(head -3 "$tmp/e")"
grep -q "^# WARNING: without the NS coefficients the instability length is unknown" "$tmp/s3.tsv" && [ "$(grep -v '^#' "$tmp/s3.tsv" | awk -F'\t' 'NR==1{for(i=1;i<=NF;i++) if($i=="flags") c=i; next} $c!~/Lunchecked/{b=1} END{print b+0}')" = 0 ] && ok "s = 3: warning and flag Lunchecked on every row" || bad "s = 3: no Lunchecked warning/flag"

grep -q "^# WARNING: amplitude 0.2 x 2 above" "$tmp/f.tsv" && ok "warning: amplitude outside the checked linear regime" || bad "no amplitude warning"
fl=$(col "$tmp/f.tsv" flags)
case "$fl" in *unstable*nonlinear*fewppc*) ok "flags column: $fl";; *) bad "flags column '$fl'";; esac
# a second amplitude far outside the linear regime (shear A = 0.9 v0 heats the gas): measured nonlinear
$B dsmc-spatial $F3 -N 20000 -replicas 4 -tau_equil 1 -tau_run 8 -dsmcs_L 12 -dsmcs_cells 40 -dsmcs_modes 1 -dsmcs_amp 0.05 -dsmcs_amp2 0.9 -o "$tmp/nl.tsv" 2> "$tmp/e" || bad "amp2 run failed: $(head -3 "$tmp/e")"
grep -q "^# WARNING: the rates at A = 0.05 and A = 0.9 differ by more than 3 sigma" "$tmp/nl.tsv" && [ "$(col "$tmp/nl.tsv" flags)" = nonlinear ] && ok "-dsmcs_amp2 0.9: $(grep -m1 '^# linearity' "$tmp/nl.tsv" | cut -c3-): warning and flag nonlinear" || bad "amp2 0.9 not flagged: $(grep linearity "$tmp/nl.tsv") flags $(col "$tmp/nl.tsv" flags)"
grep -qi nan "$tmp/f.tsv" && bad "NaN printed" || ok "no NaN in the table"
# a clean run: flags ok, the k -> 0 row and the msd row
$B dsmc-spatial $F3 $SMALL -dsmcs_L 12 -dsmcs_cells 40 -dsmcs_amp 0.05 -o "$tmp/c.tsv" 2> "$tmp/e" || bad "clean run failed: $(head -3 "$tmp/e")"
[ "$(col "$tmp/c.tsv" flags)" = ok ] && ok "stable box, 100 per cell, small amplitude: flags ok" || bad "clean run flags '$(col "$tmp/c.tsv" flags)'"
grep -v '^#' "$tmp/c.tsv" | awk -F'\t' 'NR==1{for(i=1;i<=NF;i++) c[$i]=i; next} $c["n"]==0 && $c["wave"]=="shear"{a=1} $c["wave"]=="msd"{b=1} END{exit !(a&&b)}' && ok "k -> 0 row and msd row present" || bad "missing k -> 0 or msd row"
# MPI: replicas spread over ranks, identical rows
OPTS="$F3 -N 4000 -replicas 4 -tau_equil 1 -tau_run 4 -dsmcs_L 12 -dsmcs_cells 40 -dsmcs_amp 0.05 -seed 9"
strip() { grep -v '^# \(options\|measured\|simulation\|timing\)' "$1"; }
$B dsmc-spatial $OPTS -o "$tmp/n1.tsv" 2> "$tmp/e1"
mpiexec -n 2 $B dsmc-spatial $OPTS -o "$tmp/n2.tsv" 2> "$tmp/e2"
if [ -s "$tmp/n1.tsv" ] && strip "$tmp/n1.tsv" > "$tmp/a" && strip "$tmp/n2.tsv" > "$tmp/b" && cmp -s "$tmp/a" "$tmp/b"; then ok "1 and 2 MPI ranks: identical rows (4 replicas, seed 9)"; else bad "1 vs 2 ranks differ: $(diff "$tmp/a" "$tmp/b" | head -4) $(head -3 "$tmp/e2")"; fi
# interrupted runs (docs/dsmc_spatial.md, "Checkpoints"): the table without the lines that name
# files or wall time
strip2() { grep -v '^# \(options\|timing\)' "$1"; }
CK="$F3 -N 4000 -replicas 3 -tau_equil 1 -tau_run 6 -dsmcs_L 12 -dsmcs_cells 40 -dsmcs_amp 0.05 -seed 3"
$B dsmc-spatial $CK -o "$tmp/s.tsv" 2> "$tmp/e" || bad "straight run failed: $(head -3 "$tmp/e")"
# 1. stop in replica 1 at tau 4 (the run is 7 tau per replica), restart: identical bytes
$B dsmc-spatial $CK -checkpoint "$tmp/ck" -dsmcs_interrupt_tau 4 -o "$tmp/i.tsv" 2> "$tmp/ei"; rc=$?
if [ $rc -ne 0 ] && [ -s "$tmp/ck" ] && [ ! -e "$tmp/ck.tmp" ] && grep -q '^# INCOMPLETE: interrupted (tau 4 ' "$tmp/i.tsv" && [ "$(col "$tmp/i.tsv" flags)" = "nofit,incomplete" ] && [ "$(wc -l < "$tmp/ei")" -eq 1 ]; then ok "interruption at tau 4: exit $rc, one line, checkpoint written, table marked INCOMPLETE (flags nofit,incomplete)"; else bad "interruption (rc $rc): $(head -3 "$tmp/ei") flags '$(col "$tmp/i.tsv" flags)'"; fi
$B dsmc-spatial $CK -restart "$tmp/ck" -o "$tmp/r.tsv" 2> "$tmp/er"
if strip2 "$tmp/s.tsv" > "$tmp/a" && strip2 "$tmp/r.tsv" > "$tmp/b" && cmp -s "$tmp/a" "$tmp/b"; then ok "restart after the interruption: table identical to the straight run, byte for byte (3 replicas, seed 3)"; else bad "restart differs: $(diff "$tmp/a" "$tmp/b" | head -4) $(head -3 "$tmp/er")"; fi
[ ! -e "$tmp/ck.lock" ] && ok "lock: none left after the interrupted run and after the restart's normal end" || bad "lock $tmp/ck.lock left after a run"
# 2. refusals, one line each: another parameter, another seed, a cut or flipped file, another number of ranks
expect_error dsmc-spatial "$(echo "$CK" | sed 's/-dsmcs_L 12/-dsmcs_L 13/') -restart $tmp/ck" "was written with L = 12, this run has L = 13"
expect_error dsmc-spatial "$(echo "$CK" | sed 's/-seed 3/-seed 4/') -restart $tmp/ck" "was written with seed = 3, this run has seed = 4"
expect_error dsmc-spatial "$(echo "$CK" | sed "s/-mu 2/-mu 3/") -restart $tmp/ck" "was written with m_1 = 2, this run has m_1 = 3"
len=$(wc -c < "$tmp/ck")
head -c $((len / 2)) "$tmp/ck" > "$tmp/cut"
expect_error dsmc-spatial "$CK -restart $tmp/cut" "truncated or damaged"
cp "$tmp/ck" "$tmp/flip"
printf '\001' | dd of="$tmp/flip" bs=1 seek=$((len / 3)) conv=notrunc 2> /dev/null
cmp -s "$tmp/ck" "$tmp/flip" && { cp "$tmp/ck" "$tmp/flip"; printf '\002' | dd of="$tmp/flip" bs=1 seek=$((len / 3)) conv=notrunc 2> /dev/null; }
expect_error dsmc-spatial "$CK -restart $tmp/flip" "corrupted (checksum mismatch)"
[ ! -e "$tmp/ck.lock" ] && [ ! -e "$tmp/cut.lock" ] && [ ! -e "$tmp/flip.lock" ] && ok "lock: the refused restarts (error paths) leave none" || bad "lock left by a refused restart: $(ls "$tmp"/*.lock 2> /dev/null)"
mpiexec -n 2 $B dsmc-spatial $CK -restart "$tmp/ck" > /dev/null 2> "$tmp/e"; rc=$?
[ $rc -ne 0 ] && grep -q "written by 1 rank, this run has 2" "$tmp/e" && ok "a 1-rank checkpoint on 2 ranks refused: $(grep -m1 'immix: error' "$tmp/e")" || bad "1-rank checkpoint on 2 ranks (rc $rc): $(head -2 "$tmp/e")"
# 3. two ranks: interrupted on both, restart on two: identical to the straight 1-rank run
mpiexec -n 2 $B dsmc-spatial $CK -checkpoint "$tmp/ck2" -dsmcs_interrupt_tau 4 -o "$tmp/i2.tsv" 2> /dev/null
mpiexec -n 2 $B dsmc-spatial $CK -restart "$tmp/ck2" -o "$tmp/r2.tsv" 2> "$tmp/e"
if [ -s "$tmp/ck2.0" ] && [ -s "$tmp/ck2.1" ] && grep -q INCOMPLETE "$tmp/i2.tsv" && strip "$tmp/s.tsv" > "$tmp/a" && strip "$tmp/r2.tsv" > "$tmp/b" && cmp -s "$tmp/a" "$tmp/b"; then ok "2 ranks: interrupted (FILE.0, FILE.1), restarted on 2 ranks: rows identical to the 1-rank straight run"; else bad "2-rank interruption/restart: $(diff "$tmp/a" "$tmp/b" | head -4) $(head -3 "$tmp/e")"; fi
# 4. a second amplitude (-dsmcs_amp2: FILE.amp2) interrupted in the first run, restarted
A2="$CK -dsmcs_amp2 0.1"
$B dsmc-spatial $A2 -o "$tmp/s2.tsv" 2> /dev/null
$B dsmc-spatial $A2 -checkpoint "$tmp/ck3" -dsmcs_interrupt_tau 4 -o /dev/null 2> /dev/null
$B dsmc-spatial $A2 -restart "$tmp/ck3" -o "$tmp/r3.tsv" 2> "$tmp/e"
if [ -s "$tmp/ck3.amp2" ] && strip2 "$tmp/s2.tsv" > "$tmp/a" && strip2 "$tmp/r3.tsv" > "$tmp/b" && cmp -s "$tmp/a" "$tmp/b"; then ok "-dsmcs_amp2: interrupted, restarted: identical to the straight run"; else bad "amp2 restart: $(diff "$tmp/a" "$tmp/b" | head -4) $(head -3 "$tmp/e")"; fi
# 4b. hard-sphere cells: interrupted, restarted: identical; a restart without -collision hard_spheres refused
HK="-collision hard_spheres -d 3 -alpha 0.9 -mu 2 -x1 0.3 -N 3000 -replicas 2 -dsmcs_cells 30 -dsmcs_L 2 -dsmcs_dt 0.05 -tau_equil 1 -tau_run 3 -dsmcs_modes 1 -dsmcs_amp 0.1 -seed 5"
$B dsmc-spatial $HK -o "$tmp/h0.tsv" 2> /dev/null
$B dsmc-spatial $HK -checkpoint "$tmp/hk" -dsmcs_interrupt_tau 2 -o /dev/null 2> /dev/null
$B dsmc-spatial $HK -restart "$tmp/hk" -o "$tmp/h1.tsv" 2> "$tmp/e"
if [ -s "$tmp/h0.tsv" ] && strip2 "$tmp/h0.tsv" > "$tmp/a" && strip2 "$tmp/h1.tsv" > "$tmp/b" && cmp -s "$tmp/a" "$tmp/b"; then ok "hard-sphere cells: interrupted at tau 2, restarted: identical to the straight run"; else bad "hard-sphere restart: $(diff "$tmp/a" "$tmp/b" | head -4) $(head -3 "$tmp/e")"; fi
expect_error dsmc-spatial "$(echo "$HK" | sed 's/-collision hard_spheres//') -restart $tmp/hk" "was written with kernel = hard_spheres, this run has kernel = maxwell"
# 5. a real SIGINT mid-run: a valid checkpoint and a table marked INCOMPLETE; the restart equals the straight run
LONG="$F3 -N 20000 -replicas 2 -tau_equil 1 -tau_run 80 -dsmcs_L 12 -dsmcs_cells 40 -dsmcs_amp 0.05 -seed 7"
$B dsmc-spatial $LONG -checkpoint "$tmp/ck4" -o "$tmp/l1.tsv" 2> "$tmp/el" &
pid=$!
n=0; while [ ! -s "$tmp/ck4" ] && [ $n -lt 200 ]; do sleep 0.05; n=$((n + 1)); done
sleep 0.5; kill -INT $pid 2> /dev/null; wait $pid; rc=$?
if grep -q '^# INCOMPLETE' "$tmp/l1.tsv" 2> /dev/null; then
  $B dsmc-spatial $LONG -restart "$tmp/ck4" -o "$tmp/l2.tsv" 2> /dev/null
  $B dsmc-spatial $LONG -o "$tmp/l0.tsv" 2> /dev/null
  if [ $rc -ne 0 ] && strip2 "$tmp/l0.tsv" > "$tmp/a" && strip2 "$tmp/l2.tsv" > "$tmp/b" && cmp -s "$tmp/a" "$tmp/b"; then ok "SIGINT mid-run (exit $rc): checkpoint and INCOMPLETE table written; restart identical to the straight run"; else bad "SIGINT restart (rc $rc) differs: $(diff "$tmp/a" "$tmp/b" | head -4)"; fi
elif [ -s "$tmp/l1.tsv" ]; then ok "SIGINT: the run finished before the signal (machine fast); nothing to restart"
else bad "SIGINT left no table (rc $rc): $(head -3 "$tmp/el")"; fi
# 6. the checkpoint lock (src/dsmc/checkpoint.c, shared with immix dsmc): a second run on the file is refused in one
#    line naming the file and the holder; SIGINT of the holder removes it; a stale lock (kill -9) does not block
LK="$F3 -N 20000 -replicas 2 -tau_equil 1 -tau_run 5000 -dsmcs_L 12 -dsmcs_cells 40 -dsmcs_amp 0.05 -seed 7"
waitlock() { n=0; while [ "$(cat "$1" 2> /dev/null)" != "$2" ] && [ $n -lt 600 ]; do sleep 0.05; n=$((n + 1)); done; }
$B dsmc-spatial $LK -checkpoint "$tmp/lk" -o "$tmp/lk1.tsv" 2> "$tmp/elk" &
pid=$!
waitlock "$tmp/lk.lock" $pid
expect_error dsmc-spatial "$LK -checkpoint $tmp/lk" "$tmp/lk is in use by another run (process $pid holds $tmp/lk.lock)"
expect_error dsmc-spatial "$LK -restart $tmp/lk" "$tmp/lk is in use by another run (process $pid holds"
[ "$(cat "$tmp/lk.lock" 2> /dev/null)" = $pid ] && ok "lock: the refused runs leave the holder's lock in place" || bad "lock: the refused runs touched the holder's lock"
kill -INT $pid; wait $pid; rc=$?
if [ $rc -ne 0 ] && [ ! -e "$tmp/lk.lock" ] && [ -s "$tmp/lk" ] && grep -q '^# INCOMPLETE' "$tmp/lk1.tsv"; then ok "lock: SIGINT of the holder (exit $rc): INCOMPLETE table, checkpoint kept, lock removed"; else bad "lock after SIGINT (rc $rc): lock $(ls "$tmp/lk.lock" 2> /dev/null), $(head -2 "$tmp/elk")"; fi
$B dsmc-spatial $LK -checkpoint "$tmp/st" -o /dev/null 2> /dev/null &
pid=$!
waitlock "$tmp/st.lock" $pid
kill -9 $pid; wait $pid 2> /dev/null
if [ "$(cat "$tmp/st.lock" 2> /dev/null)" = $pid ] && $B dsmc-spatial $CK -checkpoint "$tmp/st" -o "$tmp/st.tsv" 2> "$tmp/e" && [ -s "$tmp/st.tsv" ] && [ ! -e "$tmp/st.lock" ]; then ok "lock: a stale lock of a killed run (kill -9, pid $pid) does not block the next run, which removes it"; else bad "stale lock: $(head -2 "$tmp/e")"; fi
# on P ranks each rank locks FILE.k; a 3-rank run against a 2-rank holder fails on every rank (rank 2 got its lock and drops it)
mpiexec -n 2 $B dsmc-spatial $LK -checkpoint "$tmp/lm" -o /dev/null 2> /dev/null &
mpid=$!
n=0; while { [ ! -s "$tmp/lm.0.lock" ] || [ ! -s "$tmp/lm.1.lock" ]; } && [ $n -lt 600 ]; do sleep 0.05; n=$((n + 1)); done
h0=$(cat "$tmp/lm.0.lock" 2> /dev/null)
timeout 120 mpiexec -n 3 $B dsmc-spatial $LK -checkpoint "$tmp/lm" -o "$tmp/lm3.tsv" > /dev/null 2> "$tmp/e"; rc=$?
if [ $rc -ne 0 ] && [ $rc -ne 124 ] && grep -q "$tmp/lm.0 is in use by another run (process $h0 holds $tmp/lm.0.lock)" "$tmp/e" && [ "$(grep -c 'immix: error' "$tmp/e")" -eq 1 ] && [ ! -e "$tmp/lm.2.lock" ]; then ok "lock on 2 ranks: a 3-rank run refused in one line ($(grep -m1 'immix: error' "$tmp/e" | cut -c1-90)...), rank 2's lock dropped"; else bad "3-rank run against a 2-rank holder (rc $rc): $(head -3 "$tmp/e")"; fi
kill -TERM $mpid 2> /dev/null; wait $mpid 2> /dev/null
expect_error dsmc-spatial "-collision maxwell_improved" "cell kernels of maxwell and hard_spheres only (this model has no DSMC kernel)"
expect_error dsmc-spatial "-collision hard_spheres -d 1 -dsmcs_wave none -N 4000 -replicas 2" "hard spheres: dimension d = 1 not allowed"
# hard spheres (SD.12): the theory header of the collision model and its eta in the exact column;
# the run is short, so its fit window (tau 2 to 3) is flagged shortfit
$B dsmc-spatial -collision hard_spheres -d 3 -alpha 1 -mu 1 -x1 0.5 -N 4000 -replicas 2 -dsmcs_cells 40 -dsmcs_L 4 -dsmcs_dt 0.05 -tau_equil 0.5 -tau_run 3 -dsmcs_modes 1 -dsmcs_amp 0.1 -o "$tmp/hs.tsv" 2> "$tmp/e" || bad "hard-sphere run failed: $(head -3 "$tmp/e")"
eta=$($B transport -collision hard_spheres -d 3 -alpha 1 -mu 1 -x1 0.5 2> /dev/null | grep -v '^#' | awk -F'\t' 'NR==1{for(i=1;i<=NF;i++) if($i=="eta") c=i; next} {print $c}')
if grep -q "^# hard-sphere cell kernel (SD.12" "$tmp/hs.tsv" && [ -n "$eta" ] && close "$(col "$tmp/hs.tsv" exact)" "$eta" 1e-9 && [ "$(col "$tmp/hs.tsv" flags)" = shortfit ]; then ok "-collision hard_spheres: cell kernel run, exact column = immix transport -collision hard_spheres eta = $eta, flags shortfit (a 1-tau window: -tau_run 3 after -dsmcs_fit_t0 2)"; else bad "hard-sphere run: exact '$(col "$tmp/hs.tsv" exact)' vs '$eta', flags '$(col "$tmp/hs.tsv" flags)'"; fi
# heat waves (SD.14): a coefficient only for an elastic gas of equivalent species; the cooling
# mixture's heat rows keep the rate, print no kappa_eff and are flagged nocoef with a warning
$B dsmc-spatial $F3 $SMALL -dsmcs_L 10 -dsmcs_cells 20 -dsmcs_wave heat -dsmcs_modes 1 -dsmcs_amp 0.05 -o "$tmp/h3.tsv" 2> "$tmp/e" || bad "heat run failed: $(head -3 "$tmp/e")"
hv=$(grep -v '^#' "$tmp/h3.tsv" | awk -F'\t' 'NR==1{for(i=1;i<=NF;i++) c[$i]=i; next} $c["wave"]=="heat"{print $c["rate"], $c["value"], $c["exact"], $c["ns_value"], $c["flags"]}')
case "$hv" in *" inf inf inf "*nocoef*) if grep -q "^# WARNING: heat wave in a cooling gas" "$tmp/h3.tsv" && [ "$(echo "$hv" | cut -d' ' -f1)" != inf ]; then ok "heat wave of the cooling mixture: rate kept, no kappa_eff, flag nocoef, warning ($hv)"; else bad "heat wave of the mixture: no warning or no rate ($hv)"; fi;; *) bad "heat wave of the mixture: '$hv'";; esac
$B dsmc-spatial -d 3 -mu 1 -x1 0.5 -alpha 1 $SMALL -dsmcs_L 10 -dsmcs_cells 20 -dsmcs_wave heat -dsmcs_modes 1 -dsmcs_amp 0.05 -o "$tmp/he.tsv" 2> "$tmp/e" || bad "elastic heat run failed: $(head -3 "$tmp/e")"
hv=$(grep -v '^#' "$tmp/he.tsv" | awk -F'\t' 'NR==1{for(i=1;i<=NF;i++) c[$i]=i; next} $c["wave"]=="heat"{print $c["value"], $c["exact"], $c["flags"]}')
case "$hv" in inf*|*nocoef*) bad "elastic equivalent species: heat coefficient missing ($hv)";; *" 9.375 "*) ok "elastic gas of equivalent species: kappa_eff printed against 75/8 ($hv)";; *) bad "elastic heat row '$hv'";; esac
# the NS response column (ImmixDSMCSpatialTheoryResponseRate over the fit's samples): for equivalent
# species the concentration wave is one NS mode, so ns_response = ns_rate; dev_ns recomputed
$B dsmc-spatial -d 3 -mu 1 -x1 0.5 -alpha 0.9 -N 8000 -replicas 2 -dsmcs_wave concentration -dsmcs_L 20 -dsmcs_cells 40 -tau_equil 1 -tau_run 12 -seed 4 -o "$tmp/eq.tsv" 2> /dev/null
nr=$(col "$tmp/eq.tsv" ns_response); ne=$(col "$tmp/eq.tsv" ns_rate); r=$(col "$tmp/eq.tsv" rate); re=$(col "$tmp/eq.tsv" rate_err); dv=$(col "$tmp/eq.tsv" dev_ns)
if [ -n "$nr" ] && close "$nr" "$ne" 1e-8 && awk -v r="$r" -v re="$re" -v nr="$nr" -v dv="$dv" 'BEGIN{w=(r-nr)/re; d=w-dv; if(d<0)d=-d; exit !(re > 0 && d <= 1e-6*(w<0?-w:w)+1e-9)}'; then ok "ns_response: equivalent species, concentration = the NS eigenvalue ($nr), dev_ns = (rate - ns_response)/rate_err = $dv"
else bad "ns_response '$nr' vs ns_rate '$ne', dev_ns '$dv' (rate $r +- $re)"; fi
# the NS response curves of -dsmcs_curves (ns_n): equivalent species, concentration = one NS mode,
# so ns_1(tau) = exp(ns_rate tau) at every sample; the second harmonic's column too
$B dsmc-spatial -d 3 -mu 1 -x1 0.5 -alpha 0.9 -N 8000 -replicas 2 -dsmcs_wave concentration -dsmcs_modes 2 -dsmcs_L 20 -dsmcs_cells 40 -tau_equil 1 -tau_run 6 -seed 5 -dsmcs_curves "$tmp/eq.curves" -o "$tmp/eq2.tsv" 2> /dev/null
nr1=$(grep -v '^#' "$tmp/eq2.tsv" | awk -F'\t' 'NR==1{for(i=1;i<=NF;i++) c[$i]=i; next} $c["n"]==1{print $c["ns_rate"]}')
nr2=$(grep -v '^#' "$tmp/eq2.tsv" | awk -F'\t' 'NR==1{for(i=1;i<=NF;i++) c[$i]=i; next} $c["n"]==2{print $c["ns_rate"]}')
if [ -n "$nr1" ] && [ -n "$nr2" ] && grep -q "ns_1	ns_2	bz_1	bz_2$" "$tmp/eq.curves" && awk -F'\t' -v r1="$nr1" -v r2="$nr2" '!/^#/ { n++; e1 = $7 - exp(r1 * $1); e2 = $8 - exp(r2 * $1); if (e1 < 0) e1 = -e1; if (e2 < 0) e2 = -e2; if (e1 > m) m = e1; if (e2 > m) m = e2 } END { exit !(n >= 10 && m < 1e-8) }' "$tmp/eq.curves"
then ok "curves: ns_n(tau) = exp(ns_rate tau) for equivalent species (rates $nr1, $nr2)"
else bad "curves: ns_n columns differ from exp(ns_rate tau) (rates '$nr1' '$nr2'): $(sed -n 2,4p "$tmp/eq.curves")"; fi
# bz_n: the least-squares slope of ln bz_1 over the fit window's samples [t0 = 2, fit_end] is the
# table's boltz_response (the same estimator, two output routes); bz_n(0) = 1
br1=$(grep -v '^#' "$tmp/eq2.tsv" | awk -F'\t' 'NR==1{for(i=1;i<=NF;i++) c[$i]=i; next} $c["n"]==1{print $c["boltz_response"], $c["fit_end"]}')
sl=$(awk -F'\t' -v te="${br1#* }" '!/^#/ { if ($1 == 0 && ($9 != 1 || $10 != 1)) bad0 = 1; if ($1 >= 2 - 1e-9 && $1 <= te + 1e-9) { n++; x = $1; y = log($9); Sx += x; Sy += y; Sxx += x * x; Sxy += x * y } }
  END { if (bad0 || n < 3) print "none"; else printf "%.12g", (n * Sxy - Sx * Sy) / (n * Sxx - Sx * Sx) }' "$tmp/eq.curves")
if [ "$sl" != none ] && close "$sl" "${br1% *}" 1e-6; then ok "curves: bz_n(0) = 1, slope of ln bz_1 over the window = boltz_response ($sl, ${br1% *})"
else bad "curves: bz_1 slope '$sl' vs boltz_response '${br1% *}' (window end ${br1#* })"; fi
# the Boltzmann response columns (ImmixDSMCSpatialBoltzmannResponseRate over the same samples) come
# after every earlier column (scripts read positions up to 24); dev_boltz recomputed; at k l = 0.31 the
# hierarchy is converged in the degree (4 and 6 agree to 1e-3; measured 3e-4); in the ordered phase
# (mu = 15) the hierarchy of degree 4 does not exist (inf) while degree 3 does
hdr=$(grep -v '^#' "$tmp/eq.tsv" | head -1 | tr '\t' ' ')
want="mu x1 alpha11 alpha22 alpha12 d wave n k rate rate_err fit_end ns_rate boltz_rate coef value value_err exact ns_value D_self z_exact flags ns_response dev_ns boltz_response dev_boltz"
[ "$hdr" = "$want" ] && ok "columns: 1-24 unchanged, boltz_response and dev_boltz at 25, 26" || bad "columns '$hdr'"
br=$(col "$tmp/eq.tsv" boltz_response); db=$(col "$tmp/eq.tsv" dev_boltz)
if [ -n "$br" ] && [ "$br" != inf ] && awk -v r="$r" -v re="$re" -v b="$br" -v dv="$db" 'BEGIN{w=(r-b)/re; d=w-dv; if(d<0)d=-d; exit !(re > 0 && d <= 1e-6*(w<0?-w:w)+1e-9)}'; then ok "boltz_response $br (ns_response $nr), dev_boltz = (rate - boltz_response)/rate_err = $db"
else bad "boltz_response '$br', dev_boltz '$db' (rate $r +- $re)"; fi
grep -q '^# Boltzmann modes: .*boltz_response: the same hierarchy with the Hermite closure' "$tmp/eq.tsv" && ok "header documents boltz_response" || bad "no boltz_response header line"
$B dsmc-spatial -d 3 -mu 1 -x1 0.5 -alpha 0.9 -N 8000 -replicas 2 -dsmcs_wave concentration -dsmcs_L 20 -dsmcs_cells 40 -tau_equil 1 -tau_run 12 -seed 4 -dsmcs_boltz_degree 6 -o "$tmp/eq6.tsv" 2> /dev/null
b6=$(col "$tmp/eq6.tsv" boltz_response)
[ -n "$b6" ] && close "$b6" "$br" 1e-3 && [ "$b6" != "$br" ] && ok "-dsmcs_boltz_degree 6: boltz_response $b6 against $br at degree 4 (converged at k l = 0.31)" || bad "degree 6 boltz_response '$b6' vs degree 4 '$br'"
ORD="-d 2 -alpha11 0.9 -alpha12 0.9 -alpha22 0.6 -mu 15 -x1 0.01 -N 4000 -replicas 2 -tau_equil 1 -tau_run 6 -dsmcs_sample_dt 0.5 -dsmcs_wave shear -dsmcs_L 12 -dsmcs_cells 40 -dsmcs_amp 0.1 -dsmcs_modes 1 -dsmcs_fit_t0 0"
$B dsmc-spatial $ORD -dsmcs_boltz_degree 4 -o "$tmp/o4.tsv" 2> /dev/null; $B dsmc-spatial $ORD -dsmcs_boltz_degree 3 -o "$tmp/o3.tsv" 2> /dev/null
o4=$(col "$tmp/o4.tsv" boltz_response); d4=$(col "$tmp/o4.tsv" dev_boltz); o3=$(col "$tmp/o3.tsv" boltz_response); r4=$(col "$tmp/o4.tsv" rate)
if [ "$o4" = inf ] && [ "$d4" = inf ] && [ -n "$o3" ] && [ "$o3" != inf ] && [ "$r4" != inf ]; then ok "ordered phase mu = 15: boltz_response inf at degree 4 (no steady HCS moments of degree 4), $o3 at degree 3 (rate $r4)"
else bad "ordered phase: boltz_response '$o4' (dev '$d4') at degree 4, '$o3' at 3, rate '$r4'"; fi
# near mu+ (mu = 9, x1 = 0.01) the HCS moments stop at degree 4: -dsmcs_boltz_degree 6 prints inf in both
# Boltzmann columns instead of failing after the run (it did: the eigenvalue column checked the fourth moments only)
$B dsmc-spatial -d 2 -alpha11 0.9 -alpha12 0.9 -alpha22 0.6 -mu 9 -x1 0.01 -N 4000 -replicas 2 -tau_equil 1 -tau_run 4 -dsmcs_L 12 -dsmcs_cells 40 -dsmcs_amp 0.05 -dsmcs_boltz_degree 6 -o "$tmp/m9.tsv" 2> "$tmp/e"; rc=$?
if [ $rc -eq 0 ] && [ "$(col "$tmp/m9.tsv" boltz_rate)" = inf ] && [ "$(col "$tmp/m9.tsv" boltz_response)" = inf ] && grep -q "^# note: no Boltzmann hierarchy of degree 6 here: the HCS moments are steady only up to degree 4" "$tmp/m9.tsv"; then ok "mu = 9 (HCS moments steady up to degree 4), -dsmcs_boltz_degree 6: boltz_rate and boltz_response inf, the run completes"
else bad "mu = 9, degree 6: exit $rc, boltz_rate '$(col "$tmp/m9.tsv" boltz_rate)', boltz_response '$(col "$tmp/m9.tsv" boltz_response)': $(head -2 "$tmp/e")"; fi
finish cli_dsmc_spatial
