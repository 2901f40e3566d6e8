#!/bin/sh
# The library as a user gets it: `make install PREFIX=tmp`, then every examples/*.c
# compiled with plain `cc` and nothing but `pkg-config --cflags --libs immix`, linked
# against the installed shared library, run, and its output checked against an
# independent route (elastic limit, exact HCS rates, the DSMC's error bar).
cd "$(dirname "$0")/.." || exit 1
. tests/cli_lib.sh
pfx="$tmp/prefix"
if make -s install PREFIX="$pfx" > "$tmp/install.log" 2>&1; then ok "make install PREFIX=tmp"; else bad "make install: $(tail -n 3 "$tmp/install.log")"; fi
for f in include/immix.h lib/libimmix.a lib/libimmix.so lib/libimmix.so.0 lib/pkgconfig/immix.pc bin/immix; do
  [ -e "$pfx/$f" ] && ok "installed $f" || bad "not installed: $f"
done
# the Python module is installed beside the library and loads it from there (no path set);
# with PREFIX=/usr/local (the default) it lands in a folder on Debian's python3 sys.path
pyv=$(/usr/bin/python3 -c 'import sys; print("%d.%d" % sys.version_info[:2])')
pyd="$pfx/lib/python$pyv/dist-packages"
if [ -f "$pyd/immix/__init__.py" ] && out=$(cd "$tmp" && env -u IMMIX_LIBRARY PYTHONPATH="$pyd" /usr/bin/python3 -c "import immix; print(immix.library_path)" 2>&1) && [ "$out" = "$pfx/lib/libimmix.so" ]; then
  ok "python module installed in PREFIX/lib/python$pyv/dist-packages, loads PREFIX/lib/libimmix.so"
else bad "python module: not in $pyd or loads '$out' instead of $pfx/lib/libimmix.so"; fi
make -s install PREFIX=/usr/local DESTDIR="$tmp/dest" > "$tmp/install2.log" 2>&1
if [ -f "$tmp/dest/usr/local/lib/python$pyv/dist-packages/immix/__init__.py" ] && /usr/bin/python3 -c "import sys; sys.exit(0 if '/usr/local/lib/python$pyv/dist-packages' in sys.path else 1)"; then
  ok "make install (PREFIX=/usr/local): the module goes to /usr/local/lib/python$pyv/dist-packages, on /usr/bin/python3's sys.path"
else bad "make install PREFIX=/usr/local DESTDIR: module not in a folder of /usr/bin/python3's sys.path ($(tail -n 2 "$tmp/install2.log"))"; fi
soname=$(objdump -p "$pfx/lib/libimmix.so" 2>/dev/null | awk '$1=="SONAME"{print $2}')
[ "$soname" = libimmix.so.0 ] && ok "soname $soname" || bad "soname '$soname'"
export PKG_CONFIG_PATH="$pfx/lib/pkgconfig${PKG_CONFIG_PATH:+:$PKG_CONFIG_PATH}"
pkg-config --print-requires immix | grep -q PETSc && ok "immix.pc requires PETSc" || bad "immix.pc does not list PETSc"
for src in examples/*.c; do
  e=$(basename "$src" .c)
  if cc "$src" $(pkg-config --cflags --libs immix) -o "$tmp/$e" 2> "$tmp/$e.cc"; then ok "$e builds with cc and pkg-config only"
  else bad "$e does not build: $(head -c 300 "$tmp/$e.cc")"; fi
done
# value of "key value" lines: val FILE KEY
val() { awk -v k="$2" '$1==k{print $2; exit}' "$1"; }
ldd "$tmp/ex2_transport" 2>/dev/null | grep -q "$pfx/lib/libimmix.so.0" && ok "ex2 links the installed shared library" || bad "ex2 does not use $pfx/lib/libimmix.so.0"
# ex1: ternary HCS from an ImmixHCSSolver: zeta = -lambda of bin/immix hcs -species 3 (maxwell
# and hard spheres); sum_i x_i T_i/T = 1; a heavy impurity is ordered; hard spheres give no xi
lam_of() { bin/immix hcs -species 3 -masses 1,2,5 -x 0.2,0.3,0.5 -alpha 0.9 "$@" | grep -v '^#' | awk -F'\t' 'NR==1{for(i=1;i<=NF;i++) if($i=="lambda") c=i} NR==2{printf "%.15g", -$c}'; }
"$tmp/ex1_hcs" -masses 1,2,5 -x 0.2,0.3,0.5 -alpha 0.9 > "$tmp/ex1" 2>&1
lam3=$(lam_of)
close "$(val "$tmp/ex1" zeta)" "$lam3" 1e-10 && ok "ex1: ternary zeta $(val "$tmp/ex1" zeta) = -lambda of bin/immix hcs -species 3" || bad "ex1: zeta '$(val "$tmp/ex1" zeta)' vs -lambda '$lam3'"
close "$(val "$tmp/ex1" sum_x_T)" 1 1e-12 && ok "ex1: sum x_i T_i/T = 1" || bad "ex1: sum x_i T_i/T = '$(val "$tmp/ex1" sum_x_T)'"
"$tmp/ex1_hcs" -masses 1,2,5 -x 0.2,0.3,0.5 -alpha 0.9 -collision hard_spheres > "$tmp/ex1h" 2>&1
lamh=$(lam_of -collision hard_spheres)
close "$(val "$tmp/ex1h" zeta)" "$lamh" 1e-10 && ! grep -q '^xi' "$tmp/ex1h" && ok "ex1 -collision hard_spheres: zeta $(val "$tmp/ex1h" zeta) = -lambda of bin/immix hcs -collision hard_spheres, no xi line" || bad "ex1 -collision hard_spheres: zeta '$(val "$tmp/ex1h" zeta)' vs '$lamh' or an xi line: $(grep '^xi' "$tmp/ex1h")"
"$tmp/ex1_hcs" -masses 40,0.4,1 -x 0,0.5,0.5 -alpha 0.9 > "$tmp/ex1o" 2>&1
grep -q "species 1: .* T inf .* phase ordered" "$tmp/ex1o" && ok "ex1: heavy impurity at x_1 = 0 reported ordered (T_1/T = inf)" || bad "ex1: no ordered impurity line: $(grep 'species 1' "$tmp/ex1o")"
# ex2: elastic mixture D = D0 exactly (seed eq. 5.1); equivalent species: Dp = 0
"$tmp/ex2_transport" -d 3 -mu 3 -x1 0.3 -alpha 1 > "$tmp/ex2a" 2>&1
close "$(val "$tmp/ex2a" D_D0)" 1 1e-10 && ok "ex2: elastic D/D0 = $(val "$tmp/ex2a" D_D0)" || bad "ex2: elastic D/D0 = '$(val "$tmp/ex2a" D_D0)' (want 1)"
"$tmp/ex2_transport" -d 2 -mu 1 -x1 0.4 -alpha 0.7 > "$tmp/ex2b" 2>&1
awk -v v="$(val "$tmp/ex2b" Dp)" 'BEGIN{exit !(v != "" && v+0 < 1e-12 && v+0 > -1e-12)}' && ok "ex2: equivalent species Dp = $(val "$tmp/ex2b" Dp)" || bad "ex2: equivalent species Dp = '$(val "$tmp/ex2b" Dp)' (want 0)"
grep -q "^status mass 0 visc 0 heat 0" "$tmp/ex2b" && ok "ex2: status ok" || bad "ex2: status line: $(grep status "$tmp/ex2b")"
# ex3: the temperature mode equals lambda/2 of the HCS (from bin/immix hcs)
opts="-d 2 -alpha11 0.9 -alpha12 0.9 -alpha22 0.6 -x1 1e-3 -mu 2"
"$tmp/ex3_spectrum" $opts -degree 4 > "$tmp/ex3" 2>&1
lam=$(bin/immix hcs $opts | grep -v '^#' | awk -F'\t' 'NR==1{for(i=1;i<=NF;i++) if($i=="lambda") c=i} NR==2{print $c}')
close "$(val "$tmp/ex3" temperature)" "$(awk -v l="$lam" 'BEGIN{printf "%.15g", l/2}')" 1e-10 && ok "ex3: temperature mode $(val "$tmp/ex3" temperature) = lambda/2" || bad "ex3: temperature mode '$(val "$tmp/ex3" temperature)' vs lambda/2 = $lam/2"
[ "$(val "$tmp/ex3" scale_separation)" = yes ] && ok "ex3: kinetic modes faster than the temperature mode at mu = 2 (disordered)" || bad "ex3: scale_separation '$(val "$tmp/ex3" scale_separation)'"
# ex4: DSMC temperature ratio within 3 sigma of the exact HCS value (seed 7, N = 20000)
"$tmp/ex4_dsmc" -d 3 -mu 2 -x1 0.2 -alpha 0.8 -N 20000 -tau 80 -seed 7 > "$tmp/ex4" 2>&1
g=$(val "$tmp/ex4" gamma_dsmc); ge=$(val "$tmp/ex4" gamma_err); gt=$(val "$tmp/ex4" gamma_theory)
awk -v g="$g" -v e="$ge" -v t="$gt" 'BEGIN{d=g-t; if(d<0)d=-d; exit !(g != "" && e > 0 && d <= 3*e)}' && ok "ex4: DSMC gamma $g +- $ge vs exact $gt (3 sigma, seed 7)" || bad "ex4: DSMC gamma '$g' +- '$ge' vs exact '$gt'"
# ex6: mechanically equivalent species (mu = 1, one alpha): the concentration wave is the
# decoupled counter-diffusion eigenvector (docs/spatial.md X.9), so the NS response fitted over
# any window decays at the eigenvalue ns_rate; in the fig. 3 gas at x1 = 0.2 it does not (couplings)
"$tmp/ex6_ns_wave_response" -d 3 -mu 1 -x1 0.5 -alpha 0.9 -modes 2 -t0 1 > "$tmp/ex6" 2>&1
r6=$(grep -v '^#' "$tmp/ex6" | awk -F'\t' '{d=$7-1; if(d<0)d=-d; if(d>m)m=d; n++} END{if(n==2) printf "%.3g", m; else print "none"}')
awk -v m="$r6" 'BEGIN{exit !(m != "none" && m+0 < 1e-5)}' && ok "ex6: equivalent species, fitted NS response / eigenvalue - 1 = $r6 at k_1, k_2" || bad "ex6: equivalent species ratio off by '$r6': $(head -c 300 "$tmp/ex6")"
"$tmp/ex6_ns_wave_response" -d 2 -alpha11 0.9 -alpha12 0.9 -alpha22 0.6 -mu 2 -x1 0.2 -modes 1 -t0 10 -tmax 60 > "$tmp/ex6b" 2>&1
r6b=$(grep -v '^#' "$tmp/ex6b" | awk -F'\t' 'NF>=7{print $7}')
awk -v r="$r6b" 'BEGIN{exit !(r != "" && (r > 1.05 || r < 0.95))}' && ok "ex6: fig. 3 gas, x1 = 0.2, k_1 l = 0.126, window 10-60: NS response / eigenvalue = $r6b (coupled modes)" || bad "ex6: fig. 3 gas ratio '$r6b'"
# ex5 spreads its replicas over MPI ranks: the table is the same for 1 and 2 ranks, byte for byte
O5="-d 2 -alpha11 0.9 -alpha12 0.9 -alpha22 0.6 -mu 15 -x1 1e-3 -N 10000 -R 40 -tau 20 -seed 7"
"$tmp/ex5_dsmc_ensemble" $O5 -o "$tmp/e5a.tsv" > "$tmp/e5a" 2>&1
OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1 mpiexec -n 2 "$tmp/ex5_dsmc_ensemble" $O5 -o "$tmp/e5b.tsv" > "$tmp/e5b" 2>&1
if [ -s "$tmp/e5a.tsv" ] && cmp -s "$tmp/e5a.tsv" "$tmp/e5b.tsv" && cmp -s "$tmp/e5a" "$tmp/e5b" && grep -q '^E1_E_annealed' "$tmp/e5a"; then ok "ex5: 1 and 2 MPI ranks give the same table and summary ($(grep -c . "$tmp/e5a.tsv") lines)"
else bad "ex5: 1 vs 2 ranks differ: $(diff "$tmp/e5a" "$tmp/e5b" | head -4)"; fi
# ex7: the Enskog closure over a field; its one-species cell against Garzo-Dufty 1999 (c = 0)
# closed forms computed here: eta/eta_0 = eta_k*(1 + (4/5) phi chi (1+a)) + (3/5) kappa*
"$tmp/ex7_enskog_closure" -n 20000 -alpha 0.9 > "$tmp/ex7" 2>&1
e7=$(val "$tmp/ex7" single_eta_over_eta0); b7=$(val "$tmp/ex7" single_bulk_over_eta0)
awk -v e="$e7" -v b="$b7" -v f="$(val "$tmp/ex7" single_phi)" -v a="$(val "$tmp/ex7" single_alpha)" 'BEGIN {
  pi = atan2(0, -1); chi = (1 - f/2)/(1 - f)^3; xi = f*chi; zs = 5/12*chi*(1 - a*a); nue = chi*(3 - a)*(1 + a)/4
  ek = (1 - 0.4*(1 + a)*(1 - 3*a)*xi)/(nue - zs/2); k = 128/(5*pi)*f*xi*(1 + a); w = ek*(1 + 0.8*xi*(1 + a)) + 0.6*k
  exit !(e != "" && (e - w)^2 < (1e-10*w)^2 && (b - k)^2 < (1e-10*k)^2) }' && ok "ex7: one-species cell eta/eta_0 = $e7, bulk/eta_0 = $b7 = GD99 closed forms" || bad "ex7: eta/eta_0 '$e7', bulk '$b7' not GD99: $(head -c 300 "$tmp/ex7")"
awk -v r="$(val "$tmp/ex7" mid_T1_T2)" -v p="$(val "$tmp/ex7" mid_p_Pa)" 'BEGIN{exit !(r != "" && r != 1 && p > 0)}' && ok "ex7: binary cell T1/T2 = $(val "$tmp/ex7" mid_T1_T2) (unequal sizes: not 1), p > 0" || bad "ex7: binary cell: $(grep mid "$tmp/ex7" | tr '\n' ' ')"
finish cli_examples
