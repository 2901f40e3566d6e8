#!/bin/sh
# make mutate: mutation testing of the library and the program (issue 21).
#
# Every mutant of tests/mutate/mutants.txt (file + exact text + replacement) is applied, one at
# a time, in a scratch copy of the tree made once (build/ and bin/ included, so that each
# rebuild is incremental; the working tree is never touched), the library, the program and the
# C tests that cover the file (tests/mutate/map.txt, or the mutant's own "tests:" line) are
# rebuilt, those tests are run, and the file is restored.  A mutant is
#   KILLED      a covering test fails (or exceeds MUTATE_TIMEOUT seconds),
#   SURVIVED    every covering test passes,
#   BUILD-FAIL  it does not compile (not a kill: mutants must compile),
#   ERROR       its text does not occur exactly once in the file (not a kill).
# Score = killed/(killed + survived).  Survivors are named with the reason stated in
# tests/mutate/survivors.txt (equivalent mutant, or a quantity no observable detects).
# Exit status 0 when the score is at least MUTATE_MIN (default 0.95), there is no ERROR and no
# BUILD-FAIL, and every survivor has a stated reason.
#
# Before the mutants, the union of the mapped tests runs once on the unmutated copy: a test
# that fails there would make its kills meaningless, so the run stops.
#
# Options (environment): MUTATE_ONLY=REGEX runs the mutants whose id matches (grep -E);
# MUTATE_CHECK=1 only checks that every pattern occurs exactly once (seconds); MUTATE_KEEP=1
# keeps the scratch copy; MUTATE_JOBS (default 2) for make -j; MUTATE_TIMEOUT (default 900).
#
# Run time: 16 min 38 s for the 63 mutants (997 s, of which 187 s the baseline run of the 38
# mapped tests), measured 2026-12-22 09:07-09:24 UTC on this machine kind (2 cores shared with
# two other developers' jobs, load average 4-9); limit: one hour.  Score then: 62/63 = 98.4%.
cd "$(dirname "$0")/.." || exit 1
root=$(pwd)
MUT=tests/mutate/mutants.txt
MAP=tests/mutate/map.txt
SURV=tests/mutate/survivors.txt
JOBS=${MUTATE_JOBS:-2}
TMO=${MUTATE_TIMEOUT:-900}
MIN=${MUTATE_MIN:-0.95}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
command -v python3 > /dev/null || { echo "make mutate: python3 is needed (exact text replacement)"; exit 2; }

# the records as one line each: id <TAB> file <TAB> find <TAB> repl <TAB> tests (tabs in the
# text are not allowed; the parser refuses them)
recs=$(mktemp)
python3 - "$MUT" > "$recs" << 'EOF' || { echo "make mutate: cannot parse $MUT"; exit 2; }
import sys
recs, cur = [], {}
def flush():
    global cur
    if cur:
        recs.append(cur)
    cur = {}
for line in open(sys.argv[1], encoding="utf-8"):
    line = line.rstrip("\n")
    if line.startswith("#"):
        continue
    if not line.strip():
        flush(); continue
    key, sep, val = line.partition(": ")
    if not sep or key not in ("id", "file", "find", "repl", "why", "tests"):
        sys.exit("bad line: " + line)
    if "\t" in val:
        sys.exit("tab in: " + line)
    cur[key] = val
flush()
ids = set()
for r in recs:
    for k in ("id", "file", "find", "repl"):
        if k not in r:
            sys.exit("record without %s: %r" % (k, r))
    if r["id"] in ids:
        sys.exit("duplicate id " + r["id"])
    ids.add(r["id"])
    print("\t".join([r["id"], r["file"], r["find"], r["repl"], r.get("tests", "")]))
EOF
[ -n "${MUTATE_ONLY:-}" ] && { grep -E "^(${MUTATE_ONLY})	" "$recs" > "$recs.o"; mv "$recs.o" "$recs"; }
total=$(wc -l < "$recs")

# tests covering a file: the line of tests/mutate/map.txt with the longest matching prefix
tests_for() {
  awk -v f="$1" '!/^#/ && NF >= 2 { if (index(f, $1) == 1 && length($1) > best) { best = length($1); t = ""; for (i = 2; i <= NF; i++) t = t " " $i } } END { print t }' "$MAP"
}

# occurrences of the exact text: count FILE FIND
count() { python3 -c 'import sys; print(open(sys.argv[1], encoding="utf-8").read().count(sys.argv[2]))' "$1" "$2"; }

if [ "${MUTATE_CHECK:-0}" = 1 ]; then
  bad=0
  while IFS='	' read -r id file find repl tl; do
    n=$(count "$file" "$find" 2> /dev/null || echo 0)
    [ -z "$tl" ] && tl=$(tests_for "$file")
    if [ "$n" != 1 ]; then echo "ERROR $id: pattern found $n times in $file"; bad=$((bad + 1))
    elif [ -z "$tl" ]; then echo "ERROR $id: no tests mapped to $file"; bad=$((bad + 1))
    else echo "ok    $id ($file; tests:$tl)"; fi
  done < "$recs"
  rm -f "$recs"
  echo "make mutate (check): $total mutants, $bad errors"
  [ $bad -eq 0 ]; exit
fi

start=$(date +%s)
scratch=$(mktemp -d "${TMPDIR:-/tmp}/immix-mutate.XXXXXX")
trap 'rm -f "$recs"; [ "${MUTATE_KEEP:-0}" = 1 ] || rm -rf "$scratch"' EXIT
echo "make mutate: $total mutants; scratch copy $scratch"
# one copy of the tree with build/ and bin/ (mtimes kept: the rebuilds are incremental)
tar -C "$root" --exclude=./.git --exclude=./build-san --exclude=./bin-san -cf - . | tar -C "$scratch" -xf - || { echo "make mutate: cannot copy the tree"; exit 2; }
log=$scratch/.mutate.log
make -C "$scratch" -j"$JOBS" build > "$log" 2>&1 || { echo "make mutate: the unmutated copy does not build:"; tail -n 20 "$log"; exit 2; }

# run_tests "T1 T2 ...": runs them in the scratch copy; prints the first failing one
run_tests() {
  for t in $1; do
    case "$t" in
      *.sh) ( cd "$scratch" && timeout "$TMO" sh "$t" ) < /dev/null > "$log.t" 2>&1 ;;
      *)    ( cd "$scratch" && timeout "$TMO" "$t" ) < /dev/null > "$log.t" 2>&1 ;;
    esac
    rc=$?
    if [ $rc -ne 0 ]; then echo "$t"; return 1; fi
  done
  return 0
}
ctests() { for t in $1; do case "$t" in build/tests/*) echo "$t";; esac; done; }

# baseline: every mapped test on the unmutated copy
all=$( { cut -f5 "$recs"; cut -f2 "$recs" | while read -r f; do tests_for "$f"; done; } | tr ' ' '\n' | grep . | sort -u | tr '\n' ' ')
b0=$(date +%s)
if failed=$(run_tests "$all" 2> /dev/null); then echo "baseline: $(echo $all | wc -w) mapped tests pass on the unmutated copy ($(( $(date +%s) - b0 )) s)"
else echo "make mutate: baseline test $failed fails on the unmutated copy:"; tail -n 20 "$log.t"; exit 2; fi

killed=0; survived=0; bfail=0; err=0; slist=; nores=0
while IFS='	' read -r id file find repl tl; do
  t0=$(date +%s)
  [ -z "$tl" ] && tl=$(tests_for "$file")
  src=$scratch/$file
  n=$(count "$src" "$find" 2> /dev/null || echo 0)
  if [ "$n" != 1 ] || [ -z "$tl" ]; then
    echo "ERROR      $id: pattern found $n times in $file (or no tests mapped)"; err=$((err + 1)); continue
  fi
  cp -p "$src" "$src.orig"
  python3 -c 'import sys; p, a, b = sys.argv[1:4]; s = open(p, encoding="utf-8").read(); open(p, "w", encoding="utf-8").write(s.replace(a, b, 1))' "$src" "$find" "$repl"
  ct=$(ctests "$tl")
  ( cd "$scratch" && rm -f $ct && make -j"$JOBS" lib bin/immix $ct ) < /dev/null > "$log" 2>&1
  brc=$?
  if [ $brc -ne 0 ]; then
    echo "BUILD-FAIL $id ($file): $(grep -m1 -E 'error' "$log")"; bfail=$((bfail + 1))
  elif k=$(run_tests "$tl" 2> /dev/null); then
    survived=$((survived + 1)); slist="$slist $id"
    echo "SURVIVED   $id ($file; tests:$tl; $(( $(date +%s) - t0 )) s)"
  else
    killed=$((killed + 1))
    echo "KILLED     $id by $k ($(grep -m1 -E '^FAIL' "$log.t" | cut -c1-120); $(( $(date +%s) - t0 )) s)"
  fi
  # restore: a new mtime, so that the next build recompiles the file
  cat "$src.orig" > "$src" && rm -f "$src.orig"
  touch "$src"
done < "$recs"
# leave the copy built as the original (MUTATE_KEEP)
( cd "$scratch" && make -j"$JOBS" build ) > "$log" 2>&1

echo
echo "make mutate: $total mutants, $killed killed, $survived survived, $bfail build failures, $err pattern errors ($(( $(date +%s) - start )) s)"
score=$(awk -v k=$killed -v s=$survived 'BEGIN { printf "%.4f", (k + s) ? k / (k + s) : 0 }')
echo "score: $killed/$((killed + survived)) = $score (minimum $MIN)"
for id in $slist; do
  reason=$(awk -v id="$id" '!/^#/ && $1 == id ":" { sub(/^[^:]*: /, ""); print; exit }' "$SURV" 2> /dev/null)
  if [ -n "$reason" ]; then echo "survivor $id: $reason"; else echo "survivor $id: NO STATED REASON (tests/mutate/survivors.txt)"; nores=$((nores + 1)); fi
done
awk -v s=$score -v m=$MIN 'BEGIN { exit !(s >= m) }' && [ $err -eq 0 ] && [ $bfail -eq 0 ] && [ $nores -eq 0 ]
