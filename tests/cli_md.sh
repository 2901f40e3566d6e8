#!/bin/sh
# The granular-MD check of the dense HCS (scripts/md_hcs.sh, docs/enskog_md.md) without LAMMPS:
# the log parser on a stored excerpt of a real run (tests/md/hcs_excerpt.log) against the same
# reduction written here in awk; the contact model (damped oscillator integrated here with RK4)
# against the restitution and contact time the script asks for; the script's BMCSL chi_ij
# against bin/immix; its straight-line fit on exact data; the one-line skip without LAMMPS.
cd "$(dirname "$0")/.." || exit 1
. tests/cli_lib.sh
PY=${PYTHON:-python3}
[ -x /usr/bin/python3 ] && [ -z "$PYTHON" ] && PY=/usr/bin/python3
MD=scripts/md/md_hcs.py
X=tests/md/hcs_excerpt.log

# 1. parser: 12 production blocks, one block per batch; awk recomputes T1/T2 and
#    lambda = -zeta/(n sqrt(2T)), zeta = (energy added by the rescalings)/(block time (3/2) N T)
got=$("$PY" $MD parse $X 12) || bad "md_hcs.py parse failed"
want=$(awk '/^MDHCS begin/ { N = $4; n = $6; dt = $8; nb = $12 }
  /^Step/ { h = 1; next }
  h && NF == 9 && $1 + 0 == $1 { if (k++ > 0) { T = $7; r[k] = $8 / $9; z = -($6 - f) / (nb * dt * 1.5 * N * T); l[k] = -z / (n * sqrt(2 * T)) } f = $6 }
  END { m = 0; q = 0; for (i = 2; i <= k; i++) { m += r[i]; q += l[i] } m /= k - 1; q /= k - 1
        s = 0; for (i = 2; i <= k; i++) s += (r[i] - m) ^ 2; e = sqrt(s / ((k - 1) * (k - 2)))
        printf "%d %.6f %.6f %.6f", k - 1, m, e, q }' $X)
set -- $want
[ "$(echo "$got" | awk '{print $2}')" = "$1" ] && ok "parse: $1 blocks in the excerpt" || bad "parse: blocks '$got' vs $1"
close "$(echo "$got" | awk '{print $8}')" "$2" 2e-6 && ok "parse: T1/T2 = $2 (awk)" || bad "parse: T1/T2 '$got' vs $2"
close "$(echo "$got" | awk '{print $10}')" "$3" 1e-4 && ok "parse: T1/T2 batch error = $3 (awk)" || bad "parse: error '$got' vs $3"
close "$(echo "$got" | awk '{print $12}')" "$4" 2e-6 && ok "parse: lambda = $4 (awk)" || bad "parse: lambda '$got' vs $4"
# the physics of the excerpt: lambda of the right sign and size (hard spheres, e = 0.9, mu = 4,
# phi = 0.2: -0.408 at first Sonine; a units check (a wrong factor sqrt 2, 3/2 or N is > 15%))
awk -v l="$4" 'BEGIN { exit !(l < -0.347 && l > -0.469) }' && ok "parse: lambda $4 within 15% of -0.408" || bad "parse: lambda $4 far from -0.408"

# 2. contact model: m x'' = -k x - eta m x' with k = m w0^2 from the script's (eta, w0), RK4 in
#    awk with 2e5 steps per contact; the contact ends when x returns to 0 (no force limit)
for case in "0.9 0.01" "0.8 0.003"; do
  set -- $case
  par=$("$PY" -c "import sys; sys.path.insert(0, 'scripts/md'); import md_hcs; print('%.17g %.17g' % md_hcs.contact_params($2, $1))")
  res=$(echo "$par" | awk -v tc="$2" '{ eta = $1; w2 = $2 * $2; h = tc / 200000; x = 0; v = -1; t = 0
    while (1) { k1x = v; k1v = -w2 * x - eta * v; x2 = x + h / 2 * k1x; v2 = v + h / 2 * k1v
      k2x = v2; k2v = -w2 * x2 - eta * v2; x3 = x + h / 2 * k2x; v3 = v + h / 2 * k2v
      k3x = v3; k3v = -w2 * x3 - eta * v3; x4 = x + h * k3x; v4 = v + h * k3v
      k4x = v4; k4v = -w2 * x4 - eta * v4
      xn = x + h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x); vn = v + h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v)
      if (xn >= 0 && t > 0) { f = x / (x - xn); printf "%.12g %.12g", v + f * (vn - v), t + f * h; exit }
      x = xn; v = vn; t += h } }')
  set -- $case $res
  close "$3" "$1" 1e-7 && ok "contact model: restitution $3 = $1 (RK4)" || bad "contact model: restitution $3 vs $1"
  close "$4" "$2" 1e-7 && ok "contact model: contact time $4 = $2 (RK4)" || bad "contact model: contact time $4 vs $2"
done

# 3. chi_ij of the script (its own BMCSL) = bin/immix hcs at sigma 2:1, phi = 0.3; one species = CS
$B hcs -collision hard_spheres -d 3 -mu 8 -x1 0.5 -diameters 2,1 -alpha 0.9 -packing_fraction 0.3 > "$tmp/h.tsv" || bad "immix hcs failed"
for ij in "0 0 11" "0 1 12" "1 1 22"; do
  set -- $ij
  c=$("$PY" -c "import sys; sys.path.insert(0, 'scripts/md'); import md_hcs; print('%.15g' % md_hcs.chi_bmcsl(0.3, 0.5, 2.0)[($1, $2)])")
  close "$c" "$(col "$tmp/h.tsv" chi_$3)" 1e-10 && ok "chi_$3 of md_hcs.py = immix ($c)" || bad "chi_$3: md_hcs.py $c vs immix $(col "$tmp/h.tsv" chi_$3)"
done
c=$("$PY" -c "import sys; sys.path.insert(0, 'scripts/md'); import md_hcs; print('%.15g' % md_hcs.chi_bmcsl(0.2, 0.5, 1.0)[(0, 1)])")
close "$c" "$(awk 'BEGIN { p = 0.2; printf "%.15g", (1 - p / 2) / (1 - p) ^ 3 }')" 1e-12 && ok "chi of md_hcs.py at equal diameters = Carnahan-Starling" || bad "chi equal diameters $c vs CS"

# 4. the t_c -> 0 fit: exact straight line y = 1.2 - 0.5 x (intercept 1.2, chi^2 0)
f=$("$PY" -c "import sys; sys.path.insert(0, 'scripts/md'); import md_hcs; a, ae, b, c2 = md_hcs.wfit([0.015, 0.03, 0.06], [1.2 - 0.5 * 0.015, 1.2 - 0.5 * 0.03, 1.2 - 0.5 * 0.06], [0.01, 0.02, 0.01]); print('%.15g %.15g %.3g' % (a, b, c2))")
set -- $f
close "$1" 1.2 1e-12 && close "$2" -0.5 1e-10 && ok "wfit: intercept 1.2, slope -0.5 of an exact line" || bad "wfit: $f"

# 5. no LAMMPS: one line, exit 0, nothing run
LMP=/nonexistent/lmp sh scripts/md_hcs.sh "$tmp/out" > "$tmp/skip" 2>&1; rc=$?
[ $rc -eq 0 ] && [ "$(wc -l < "$tmp/skip")" -eq 1 ] && grep -q "LAMMPS is missing" "$tmp/skip" && [ ! -e "$tmp/out" ] && ok "md_hcs.sh without LAMMPS: one line, exit 0 ($(cat "$tmp/skip"))" || bad "md_hcs.sh without LAMMPS: exit $rc, $(head -c 300 "$tmp/skip")"
finish cli_md
