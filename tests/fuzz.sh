#!/bin/sh
# Seeded fuzz of bin/immix hcs, transport, spectrum, spatial (issue 10, item 6), and (issue
# 19) of every collision model (-collision maxwell | maxwell_improved | hard_spheres with
# -species 1..16, -sonine_order 0..8), short dsmc-spatial and dsmc-usf runs and the Python
# module (tests/fuzz_python.py).
#   sh tests/fuzz.sh [SETS] [SEED] [JOBS]   (defaults 3000, 20261215, 4; make fuzz: 100000)
# Random state points: d in 1..8 (and now and then 0, 9, -1, 100), mu log-uniform over
# 1e-4..1e4, x1 in {0, 1e-12, random, 1 - 1e-9, 1}, restitution coefficients 0, 1 or
# random, -tracer on and off.  One invocation covers many sets: -series mu with up to 64
# random mass ratios times a -sweep of a restitution coefficient (or of x1); a set is a
# distinct state (mu x1 alpha11 alpha22 alpha12 d) in a table.  Asserted per invocation:
# no signal, no hang (timeout), no NaN; exit 0 with a well-formed table (header, rows of
# its field count, nothing on stderr) or exit 1 with exactly one "immix: error:" line and
# no stdout; a row with inf must say why in its status column (not "ok"; hcs: fourth
# not steady or the tracer gamma, spectrum moments: steady = no; mu_plus: alpha22 = 1);
# no "ok" row with a result above 1e8 (tests/huge.awk); exit 0 may carry "immix: warning:"
# lines only (a sweep's failed point), never a PETSc traceback.
# Degrees are kept small (spectrum <= 4, spatial <= 3) for time; the spectrum moments
# table (degree 14) takes > 60 s per point at d = 8, so below 100000 sets it is fuzzed at
# d <= 6 only (reported as a known slow path).
cd "$(dirname "$0")/.." || exit 1
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
SETS=${1:-3000}; SEED=${2:-20261215}; JOBS=${3:-4}; TIMEOUT=${FUZZ_TIMEOUT:-60}
B=${IMMIX_BIN:-bin/immix}
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
start=$(date +%s)
echo "fuzz: seed $SEED, target $SETS parameter sets, $JOBS parallel jobs, timeout $TIMEOUT s per invocation"

# ---- the cases: one line per invocation, "planned_sets command options..." ----
awk -v seed="$SEED" -v target="$SETS" -v full="$([ "$SETS" -ge 100000 ] && echo 1 || echo 0)" '
function rnd() { state = (state * 48271) % 2147483647; return state / 2147483647 }
function pick(n) { return int(rnd() * n) }
function logu(lo, hi) { return sprintf("%.6g", exp(log(lo) + rnd() * (log(hi) - log(lo)))) }
function alpha() { r = rnd(); return r < 0.2 ? "0" : (r < 0.4 ? "1" : sprintf("%.6g", rnd())) }
function x1val() { r = pick(5); return r == 0 ? "0" : (r == 1 ? "1e-12" : (r == 2 ? sprintf("%.6g", rnd()) : (r == 3 ? "0.999999999" : "1"))) }
function mus(k,   s, i) { s = logu(1e-4, 1e4); for (i = 1; i < k; i++) s = s "," logu(1e-4, 1e4); return s }
function masses(n,   s, i) { s = (rnd() < 0.05 ? "1e9" : logu(1e-3, 1e3)); for (i = 1; i < n; i++) s = s "," logu(1e-3, 1e3); return s }
function fracs(n,   s, i, t, v) { t = 0; for (i = 0; i < n; i++) { v[i] = rnd() < 0.1 ? (rnd() < 0.5 ? 0 : 1e-12) : rnd() + 1e-3; t += v[i] }
  if (t == 0) { v[0] = 1; t = 1 }; fx = v[0] / t; s = sprintf("%.17g", v[0] / t); for (i = 1; i < n; i++) s = s "," sprintf("%.17g", v[i] / t); return s }
BEGIN {
  state = seed % 2147483647; if (state <= 0) state = 1
  for (i = 0; i < 10; i++) rnd()
  sets = 0; n = 0
  dbad[0] = 0; dbad[1] = 9; dbad[2] = -1; dbad[3] = 100
  sw[0] = "alpha"; sw[1] = "alpha11"; sw[2] = "alpha22"; sw[3] = "alpha12"; sw[4] = "x1"
  while (sets < 1.4 * target || n < 160) { # errors and repeated states cover fewer sets than planned
    r = rnd()
    if (r < 0.3) { # a collision model (or the plain IMM) with s species: hcs or transport (issue 19)
      cmd = rnd() < 0.4 ? "hcs" : "transport"
      c = pick(3); coll = c == 0 ? "maxwell" : (c == 1 ? "maxwell_improved" : "hard_spheres")
      ns = 1 + pick(16); M = (cmd == "transport" ? 1 + pick(8) : pick(9))
      if (coll == "hard_spheres" && cmd == "transport" && ns > 4 && M > 2) M = 1 + pick(2) # s = 16 at M = 8 takes > 30 s
      if (coll == "hard_spheres" && cmd == "transport" && ns > 8) M = 1
      o = "-collision " coll " -d " (rnd() < 0.05 ? dbad[pick(4)] : 1 + pick(6)) " -species " ns " -masses " masses(ns) " -x " fracs(ns) " -alpha " alpha()
      if (coll == "hard_spheres") o = o " -sonine_order " M
      k = 1; m = 1
      if (ns >= 2) { k = 4; m = 4; o = o " -series m_1 -series_values " logu(1e-3, 1e3) "," logu(1e-3, 1e3) "," logu(1e-3, 1e3) "," logu(1e-3, 1e3) " -sweep x_1 -sweep_min " sprintf("%.6g", fx * rnd()) " -sweep_max " (rnd() < 0.2 ? "1e-9" : sprintf("%.6g", fx)) " -sweep_n 4" }
      if (ns > 8 && cmd == "transport") { k = 1; m = 1; sub(/ -series .*$/, "", o) }
      print k * m, cmd, o; sets += k * m; n++; continue
    }
    if (r < 0.34) { # short spatially resolved / shear-flow DSMC runs (one set each)
      if (rnd() < 0.6) {
        cmd = "dsmc-spatial"
        o = "-d " (2 + pick(2)) " -alpha " sprintf("%.3g", 0.5 + 0.5 * rnd()) " -mu " logu(0.2, 5) " -x1 " sprintf("%.3g", 0.1 + 0.8 * rnd()) " -N " (200 * (1 + pick(5))) " -replicas 2 -tau_equil 0.5 -tau_run 1 -dsmcs_cells " (4 + pick(30)) " -dsmcs_L " sprintf("%.3g", 2 + 18 * rnd()) " -dsmcs_amp " sprintf("%.3g", 0.01 + 0.1 * rnd())
        if (rnd() < 0.3) o = o " -collision hard_spheres -dsmcs_modes 1"
        if (rnd() < 0.2) o = o " -dsmcs_wave " (rnd() < 0.5 ? "concentration" : "heat")
      } else {
        cmd = "dsmc-usf"
        o = "-d " (2 + pick(2)) " -alpha " sprintf("%.3g", 0.5 + 0.5 * rnd()) " -dsmc_shear " sprintf("%.3g", 0.1 + 2 * rnd()) " -N " (400 * (1 + pick(5))) " -replicas 2 -tau_equil 1 -dsmc_shear_tau " (1 + pick(3))
      }
      print 1, cmd, o; sets += 1; n++; continue
    }
    r = rnd()
    cmd = r < 0.3 ? "hcs" : (r < 0.65 ? "transport" : (r < 0.9 ? "spectrum" : "spatial"))
    d = rnd() < 0.08 ? dbad[pick(4)] : 1 + pick(8)
    tracer = rnd() < (cmd == "spatial" ? 0.1 : 0.3)
    o = "-d " d " -alpha11 " alpha() " -alpha22 " alpha() " -alpha12 " alpha()
    if (tracer) o = o " -tracer"; else o = o " -x1 " x1val()
    if (cmd == "spatial") {
      o = o " -mu " logu(1e-4, 1e4) " -spatial_degree " (1 + pick(3)) " -k_n 3 -k_max " sprintf("%.4g", rnd())
      if (rnd() < 0.3) o = o " -spatial_sector full -spatial_table all"; else if (rnd() < 0.5) o = o " -spatial_sector transverse"
      k = 1; m = 1
    } else {
      if (cmd == "hcs") { k = 32; m = 12 } else if (cmd == "transport") { k = 16; m = 8 } else { k = 6; m = 3 }
      if (cmd == "spectrum") {
        t = pick(3); o = o " -degree " (1 + pick(4))
        if (t == 1) o = o " -spectrum_table blocks"
        if (t == 2) { o = o " -spectrum_table moments"; k = 2; m = 2; if (!full && d > 6) sub(/^-d [0-9]+/, "-d " (1 + pick(6)), o) }
      }
      if (cmd == "transport" && rnd() < 0.3) o = o " -elastic_reference"
      if (cmd == "transport" && rnd() < 0.2) o = o " -hcs_cumulant exact"
      if (cmd == "hcs" && rnd() < 0.1) { o = o " -relax -relax_n 5"; k = 1; m = 1 }
      else {
        s = sw[pick(tracer ? 4 : 5)]
        if (s == "x1") { lo = x1val(); hi = x1val() } else { lo = alpha(); hi = alpha() }
        o = o " -series mu -series_values " mus(k) " -sweep " s " -sweep_min " lo " -sweep_max " hi " -sweep_n " m
      }
    }
    print k * m, cmd, o
    sets += k * m; n++
  }
  print int(target / 20), "python", int(target / 15) # the Python module: calls, about 2 points each
}' > "$dir/cases"
ncases=$(wc -l < "$dir/cases")

# ---- one invocation: prints "RESULT sets errors" or FUZZFAIL lines ----
check() { # check N planned cmd options...
  i=$1; shift; shift
  cmd=$1
  t0=$(date +%s%N)
  if [ "$cmd" = python ]; then
    timeout "$((TIMEOUT * 5))" ${PYTHON:-/usr/bin/python3} tests/fuzz_python.py "$SEED" "$2" > "$dir/out.$i" 2> "$dir/err.$i"; rc=$?
    echo "TIME $(( ($(date +%s%N) - t0) / 1000000 )) $i python $2 calls" >> "$dir/times"
    if [ $rc -ne 0 ] || [ -s "$dir/err.$i" ]; then echo "FUZZFAIL python module (exit $rc): $(head -c 300 "$dir/err.$i" | tr '\n' '|')"; fi
    cat "$dir/out.$i"; rm -f "$dir/out.$i" "$dir/err.$i"; return
  fi
  timeout "$TIMEOUT" $B "$@" < /dev/null > "$dir/out.$i" 2> "$dir/err.$i"; rc=$?
  echo "TIME $(( ($(date +%s%N) - t0) / 1000000 )) $i $*" >> "$dir/times"
  what="case $i: immix $*"
  if [ $rc -eq 124 ]; then echo "FUZZFAIL hang (> $TIMEOUT s): $what"; return; fi
  if [ $rc -gt 128 ]; then echo "FUZZFAIL signal $((rc - 128)): $what"; return; fi
  if grep -v '^#' "$dir/out.$i" | tr '\t' '\n' | grep -qix -- '-\{0,1\}nan'; then echo "FUZZFAIL NaN in the table: $what"; return; fi
  if [ $rc -eq 1 ]; then
    if [ -s "$dir/out.$i" ] || [ "$(wc -l < "$dir/err.$i")" -ne 1 ] || ! grep -q '^immix: error: ' "$dir/err.$i"; then
      echo "FUZZFAIL exit 1 without exactly one error line ($(wc -l < "$dir/err.$i") stderr lines, $(wc -l < "$dir/out.$i") stdout lines: $(head -c 300 "$dir/err.$i" | tr '\n' '|')): $what"; return
    fi
    echo "RESULT 0 1 $cmd $(cut -c 1-80 "$dir/err.$i")"; return
  fi
  if [ $rc -ne 0 ]; then echo "FUZZFAIL exit $rc: $what: $(head -c 300 "$dir/err.$i" | tr '\n' '|')"; return; fi
  if grep -q 'PETSC ERROR' "$dir/err.$i"; then echo "FUZZFAIL traceback: $what: $(grep -m 3 'PETSC ERROR' "$dir/err.$i" | tr '\n' '|')"; return; fi
  if grep -qv '^immix: warning: ' "$dir/err.$i"; then echo "FUZZFAIL exit 0 with stderr output ($(head -c 200 "$dir/err.$i" | tr '\n' '|')): $what"; return; fi
  if ! grep -v '^#' "$dir/out.$i" | awk -f tests/huge.awk > "$dir/huge.$i"; then echo "FUZZFAIL unflagged ok row above 1e8 ($(head -n 1 "$dir/huge.$i")): $what"; rm -f "$dir/huge.$i"; return; fi
  rm -f "$dir/huge.$i"
  grep -v '^#' "$dir/out.$i" | awk -F'\t' -v what="$what" -v cmd="$cmd" '
    NR == 1 { nf = NF; for (c = 1; c <= NF; c++) { col[$c] = c; name[c] = $c }; nk = ("lambda" in col) && col["lambda"] > 7 ? col["lambda"] - 1 : 6; next }
    NF != nf { printf "FUZZFAIL row %d has %d fields, header %d: %s\n", NR - 1, NF, nf, what; bad = 1; exit }
    { key = $1; for (c = 2; c <= nk; c++) key = key FS $c; if (!(key in seen)) { seen[key] = 1; nsets++ }; rows++
      for (c = 1; c <= NF; c++) {
        if ($c !~ /^-?inf$/) continue
        reason = 0
        if ("status" in col) reason = $(col["status"]) != "ok"
        else if ("heat_status" in col) reason = $(col["mass_status"]) != "ok" || $(col["visc_status"]) != "ok" || $(col["heat_status"]) != "ok"
        else if (cmd == "hcs" && name[c] ~ /^T_[0-9]+$/) { j = substr(name[c], 3); reason = $(col["x_" j]) == 0 }
        else if (cmd == "hcs" && name[c] ~ /^(Lambda4|a2)_[0-9]+$/) reason = $(col["fourth"]) != "steady"
        else if ("flags" in col) reason = $(col["flags"]) != "ok"
        else if (cmd == "hcs" && ($c ~ /Lambda4/ || c == col["Lambda4_1"] || c == col["Lambda4_2"])) reason = $(col["fourth"]) != "steady"
        else if (cmd == "hcs" && c == col["gamma"]) reason = $(col["x1"]) == 0
        else if (cmd == "spectrum" && (c == col["M1"] || c == col["M2"])) reason = $(col["steady"]) == "no"
        if (c == col["mu_plus"]) reason = $(col["alpha22"]) == 1
        if (!reason) { printf "FUZZFAIL inf in column %s without a reason in the row (%s): %s\n", (c in name ? name[c] : c), $0, what; bad = 1; exit }
      }
    }
    END { if (bad) exit; if (!("mu" in col)) nsets = 1; if (!rows) { printf "FUZZFAIL exit 0 without rows: %s\n", what; exit } printf "RESULT %d 0 %s\n", nsets, cmd }' 
  rm -f "$dir/out.$i" "$dir/err.$i"
}

# ---- run: JOBS workers, case i goes to worker i % JOBS ----
w=0
while [ $w -lt "$JOBS" ]; do
  ( i=0; while read -r line; do
      if [ $((i % JOBS)) -eq $w ]; then check $i $line; fi
      i=$((i + 1))
    done < "$dir/cases" > "$dir/res.$w" ) &
  w=$((w + 1))
done
wait
cat "$dir"/res.* > "$dir/all"
grep '^FUZZFAIL' "$dir/all"
nfail=$(grep -c '^FUZZFAIL' "$dir/all")
nsets=$(awk '/^RESULT/{s += $2} END{print s + 0}' "$dir/all")
nerr=$(awk '/^RESULT/{e += $3} END{print e + 0}' "$dir/all")
percmd=$(awk '/^RESULT/{n[$4]++; s[$4] += $2} END{for (c in n) printf "%s %d/%d sets, ", c, n[c], s[c]}' "$dir/all")
echo "fuzz: one-line errors: $(awk '/^RESULT 0 1/{ c = $4; sub(/^.*immix: error: /, ""); m[c ": " substr($0, 1, 50)]++ } END{for (k in m) printf "[%s] x%d; ", k, m[k]}' "$dir/all")"
echo "fuzz: slowest invocations (ms): $(sort -k2,2nr "$dir/times" | head -n 3 | cut -c 6-200 | tr '\n' '|')"
el=$(( $(date +%s) - start ))
if [ "$nfail" -eq 0 ] && [ "$nsets" -ge "$SETS" ]; then
  echo "fuzz: seed $SEED: $ncases invocations ($percmd) cover $nsets parameter sets in tables, $nerr one-line errors, 0 failures, $el s"
else
  echo "fuzz: seed $SEED: $ncases invocations ($percmd) cover $nsets parameter sets (target $SETS), $nerr one-line errors, $nfail FAILURES, $el s"
  exit 1
fi
