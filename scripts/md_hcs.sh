#!/bin/sh
# Granular MD (LAMMPS, GRANULAR package) of the dense homogeneous cooling state of a binary
# hard-sphere mixture, against immix hcs -collision hard_spheres -packing_fraction phi at Sonine
# orders 0, 1, 2 (docs/enskog_md.md).  A validation tool: nothing in make test needs LAMMPS.
#   sh scripts/md_hcs.sh [OUT]      OUT defaults to md-results/; tables in OUT/md_hcs.tsv
#   QUICK=1    a shortened version (60 instead of 200 collision times per run)
#   LMP=path   the LAMMPS binary (default: the first of lmp, lmp_serial, lmp_stable on PATH)
#   NPROC=n    runs at once (default 2, at most 2 on a shared machine); every run is nice -n 10
#   STAGE=table  only recombine the logs already in OUT
# Full version: 184 runs, 3.9e7 time steps, about 13 CPU minutes (docs/enskog_md.md).
cd "$(dirname "$0")/.." || exit 1
out=${1:-md-results}
if [ -z "$LMP" ]; then
  for b in lmp lmp_serial lmp_stable; do
    if command -v "$b" > /dev/null 2>&1; then LMP=$b; break; fi
  done
fi
if [ -z "$LMP" ] || ! command -v "$LMP" > /dev/null 2>&1; then
  echo "md_hcs: LAMMPS is missing (no lmp, lmp_serial or lmp_stable on PATH; Debian: apt-get install lammps): MD check skipped"
  exit 0
fi
if ! "$LMP" -h 2>/dev/null | grep -q 'granular'; then
  echo "md_hcs: $LMP has no pair_style granular (GRANULAR package): MD check skipped"
  exit 0
fi
PY=${PYTHON:-python3}
[ -x /usr/bin/python3 ] && [ -z "$PYTHON" ] && PY=/usr/bin/python3
export LMP
mkdir -p "$out" || exit 1
NPROC=${NPROC:-2}
[ "$NPROC" -gt 2 ] && NPROC=2
if [ "$STAGE" != table ]; then
  echo "md_hcs: $("$LMP" -h | sed -n "s/^Large-scale Atomic.Molecular Massively Parallel Simulator - /LAMMPS /p"), $NPROC at once, output in $out/"
  "$PY" scripts/md/md_hcs.py e2 "$out" || exit 1
  "$PY" scripts/md/md_hcs.py plan "$out" || exit 1
  # the longest runs first; skip runs whose log is complete
  sort -t'	' -k9,9nr "$out/plan.tsv" | grep -v '^tag' | cut -f1 | while read -r t; do
    if ! grep -q '^MDHCS end' "$out/$t.log" 2>/dev/null; then grep " -log [^ ]*/$t.log " "$out/jobs.txt"; fi
  done > "$out/todo.txt"
  echo "md_hcs: $(wc -l < "$out/todo.txt") runs to do"
  tr '\n' '\0' < "$out/todo.txt" | xargs -0 -P "$NPROC" -I{} sh -c 'nice -n 10 {}' || { echo "md_hcs: a LAMMPS run failed (see $out/*.log)"; exit 1; }
fi
"$PY" scripts/md/md_hcs.py table "$out"
