#!/bin/sh
# The dense uniform-shear-flow viscosity by the Enskog DSMC (ESMC) against the Enskog theory
# (docs/enskog.md part 3, table ES-1).  Every state point is run at two reduced shear rates and
# eta is extrapolated linearly in a*^2 to a* = 0 (eta(a*) = eta0 + b a*^2, the first non-Newtonian
# correction); a* is the replica-mean a* of the window.  Cases (d = 3, physical protocol):
#   elastic one species (two identical halves) at phi = 0, 0.1, 0.2, 0.3, a* = 0.2 and 0.4;
#   alpha = 0.8 one species at phi = 0.2, a*_0 = 0.05 and 0.1 (a* grows as the gas cools);
#   binary mu = 2, sigma_1/sigma_2 = 1.5, x1 = 0.5, alpha = 0.9 at phi = 0.2, a*_0 = 0.05 and 0.1;
#   the phi-alpha scan of that binary (cases s*: docs/enskog.md part 3, table ES-2): phi = 0.1,
#   0.25, 0.4 and alpha = 0.9, 0.7, 480 replicas at the low a* (it dominates the
#   extrapolation: weight 4/3), 160 at the high one; the times scale with the collision rate
#   (1/zeta0(phi, 0.9) relative to phi = 0.2), the alpha = 0.7 windows are shorter and start
#   at a*_0 = 0.035, 0.07 so that the window a* is about 0.1 and 0.2 as for alpha = 0.9;
#   elastic one species at phi = 0.4 (el4), a* = 0.2 and 0.4.
# Two runs at a time under nice -n 10 (ES-1: about 10 min CPU, 8-20 min wall on the shared
# machine; the scan: about 25 min CPU, 15 min wall).  Every pair of runs present in outdir is
# also written, one row per state point, to docs/enskog/esmc.tsv (ESMC_TSV=file overrides;
# ESMC_TSV=- skips it), the table of scripts/plots/esmc.gp (make run draws it from that file).
# usage: sh scripts/enskog_usf.sh [outdir]   (default build/enskog_usf); summary on stdout;
# SUMMARY_ONLY=1 prints the summary of the tables already in outdir; ONLY=REGEX runs only the
# cases whose name matches (grep -E) and then prints the summary of all.
cd "$(dirname "$0")/.." || exit 1
out=${1:-build/enskog_usf}
mkdir -p "$out"
B=./bin/immix
# name | state options | run options
cat > "$out/cases" <<'EOF'
el0_a2|-alpha 1 -packing_fraction 0|-N 20000 -replicas 16 -seed 101 -dsmc_shear 0.2 -dsmc_shear_dt 0.05 -dsmc_sample_dt 0.5 -tau_equil 2 -dsmc_shear_tau 12 -dsmc_shear_window 2,12
el0_a4|-alpha 1 -packing_fraction 0|-N 20000 -replicas 8 -seed 201 -dsmc_shear 0.4 -dsmc_shear_dt 0.05 -dsmc_sample_dt 0.5 -tau_equil 2 -dsmc_shear_tau 12 -dsmc_shear_window 2,12
el1_a2|-alpha 1 -packing_fraction 0.1|-N 20000 -replicas 16 -seed 102 -dsmc_shear 0.2 -dsmc_shear_dt 0.025 -dsmc_sample_dt 0.5 -tau_equil 2 -dsmc_shear_tau 12 -dsmc_shear_window 2,12
el1_a4|-alpha 1 -packing_fraction 0.1|-N 20000 -replicas 8 -seed 202 -dsmc_shear 0.4 -dsmc_shear_dt 0.025 -dsmc_sample_dt 0.5 -tau_equil 2 -dsmc_shear_tau 12 -dsmc_shear_window 2,12
el2_a2|-alpha 1 -packing_fraction 0.2|-N 20000 -replicas 16 -seed 103 -dsmc_shear 0.2 -dsmc_shear_dt 0.025 -dsmc_sample_dt 0.5 -tau_equil 2 -dsmc_shear_tau 12 -dsmc_shear_window 2,12
el2_a4|-alpha 1 -packing_fraction 0.2|-N 20000 -replicas 8 -seed 203 -dsmc_shear 0.4 -dsmc_shear_dt 0.025 -dsmc_sample_dt 0.5 -tau_equil 2 -dsmc_shear_tau 12 -dsmc_shear_window 2,12
el3_a2|-alpha 1 -packing_fraction 0.3|-N 20000 -replicas 16 -seed 104 -dsmc_shear 0.2 -dsmc_shear_dt 0.025 -dsmc_sample_dt 0.5 -tau_equil 2 -dsmc_shear_tau 12 -dsmc_shear_window 2,12
el3_a4|-alpha 1 -packing_fraction 0.3|-N 20000 -replicas 8 -seed 204 -dsmc_shear 0.4 -dsmc_shear_dt 0.025 -dsmc_sample_dt 0.5 -tau_equil 2 -dsmc_shear_tau 12 -dsmc_shear_window 2,12
in8_a05|-alpha 0.8 -packing_fraction 0.2|-N 20000 -replicas 64 -seed 305 -dsmc_shear 0.05 -dsmc_shear_dt 0.025 -dsmc_sample_dt 0.25 -tau_equil 3 -dsmc_shear_tau 2 -dsmc_shear_window 1,2
in8_a1|-alpha 0.8 -packing_fraction 0.2|-N 20000 -replicas 64 -seed 405 -dsmc_shear 0.1 -dsmc_shear_dt 0.025 -dsmc_sample_dt 0.25 -tau_equil 3 -dsmc_shear_tau 2 -dsmc_shear_window 1,2
bin9_a05|-mu 2 -x1 0.5 -diameters 1.5,1 -alpha 0.9 -packing_fraction 0.2|-N 20000 -replicas 64 -seed 306 -dsmc_shear 0.05 -dsmc_shear_dt 0.025 -dsmc_sample_dt 0.25 -tau_equil 3 -dsmc_shear_tau 3 -dsmc_shear_window 1,3
bin9_a1|-mu 2 -x1 0.5 -diameters 1.5,1 -alpha 0.9 -packing_fraction 0.2|-N 20000 -replicas 64 -seed 406 -dsmc_shear 0.1 -dsmc_shear_dt 0.025 -dsmc_sample_dt 0.25 -tau_equil 3 -dsmc_shear_tau 3 -dsmc_shear_window 1,3
s1a9_lo|-mu 2 -x1 0.5 -diameters 1.5,1 -alpha 0.9 -packing_fraction 0.1|-N 20000 -replicas 480 -seed 11000 -dsmc_shear 0.05 -dsmc_shear_dt 0.025 -dsmc_sample_dt 0.25 -tau_equil 4 -dsmc_shear_tau 4 -dsmc_shear_window 1.25,4
s1a9_hi|-mu 2 -x1 0.5 -diameters 1.5,1 -alpha 0.9 -packing_fraction 0.1|-N 20000 -replicas 160 -seed 12000 -dsmc_shear 0.1 -dsmc_shear_dt 0.025 -dsmc_sample_dt 0.25 -tau_equil 4 -dsmc_shear_tau 4 -dsmc_shear_window 1.25,4
s1a7_lo|-mu 2 -x1 0.5 -diameters 1.5,1 -alpha 0.7 -packing_fraction 0.1|-N 20000 -replicas 480 -seed 13000 -dsmc_shear 0.035 -dsmc_shear_dt 0.025 -dsmc_sample_dt 0.25 -tau_equil 3.5 -dsmc_shear_tau 2 -dsmc_shear_window 1,2
s1a7_hi|-mu 2 -x1 0.5 -diameters 1.5,1 -alpha 0.7 -packing_fraction 0.1|-N 20000 -replicas 160 -seed 14000 -dsmc_shear 0.07 -dsmc_shear_dt 0.025 -dsmc_sample_dt 0.25 -tau_equil 3.5 -dsmc_shear_tau 2 -dsmc_shear_window 1,2
s25a9_lo|-mu 2 -x1 0.5 -diameters 1.5,1 -alpha 0.9 -packing_fraction 0.25|-N 20000 -replicas 480 -seed 15000 -dsmc_shear 0.05 -dsmc_shear_dt 0.025 -dsmc_sample_dt 0.25 -tau_equil 2.5 -dsmc_shear_tau 2.5 -dsmc_shear_window 0.75,2.5
s25a9_hi|-mu 2 -x1 0.5 -diameters 1.5,1 -alpha 0.9 -packing_fraction 0.25|-N 20000 -replicas 160 -seed 16000 -dsmc_shear 0.1 -dsmc_shear_dt 0.025 -dsmc_sample_dt 0.25 -tau_equil 2.5 -dsmc_shear_tau 2.5 -dsmc_shear_window 0.75,2.5
s25a7_lo|-mu 2 -x1 0.5 -diameters 1.5,1 -alpha 0.7 -packing_fraction 0.25|-N 20000 -replicas 480 -seed 17000 -dsmc_shear 0.035 -dsmc_shear_dt 0.025 -dsmc_sample_dt 0.125 -tau_equil 2.25 -dsmc_shear_tau 1.25 -dsmc_shear_window 0.625,1.25
s25a7_hi|-mu 2 -x1 0.5 -diameters 1.5,1 -alpha 0.7 -packing_fraction 0.25|-N 20000 -replicas 160 -seed 18000 -dsmc_shear 0.07 -dsmc_shear_dt 0.025 -dsmc_sample_dt 0.125 -tau_equil 2.25 -dsmc_shear_tau 1.25 -dsmc_shear_window 0.625,1.25
s4a9_lo|-mu 2 -x1 0.5 -diameters 1.5,1 -alpha 0.9 -packing_fraction 0.4|-N 20000 -replicas 480 -seed 19000 -dsmc_shear 0.05 -dsmc_shear_dt 0.025 -dsmc_sample_dt 0.125 -tau_equil 1.5 -dsmc_shear_tau 1.5 -dsmc_shear_window 0.5,1.5
s4a9_hi|-mu 2 -x1 0.5 -diameters 1.5,1 -alpha 0.9 -packing_fraction 0.4|-N 20000 -replicas 160 -seed 20000 -dsmc_shear 0.1 -dsmc_shear_dt 0.025 -dsmc_sample_dt 0.125 -tau_equil 1.5 -dsmc_shear_tau 1.5 -dsmc_shear_window 0.5,1.5
s4a7_lo|-mu 2 -x1 0.5 -diameters 1.5,1 -alpha 0.7 -packing_fraction 0.4|-N 20000 -replicas 480 -seed 21000 -dsmc_shear 0.035 -dsmc_shear_dt 0.025 -dsmc_sample_dt 0.075 -tau_equil 1.25 -dsmc_shear_tau 0.75 -dsmc_shear_window 0.375,0.75
s4a7_hi|-mu 2 -x1 0.5 -diameters 1.5,1 -alpha 0.7 -packing_fraction 0.4|-N 20000 -replicas 160 -seed 22000 -dsmc_shear 0.07 -dsmc_shear_dt 0.025 -dsmc_sample_dt 0.075 -tau_equil 1.25 -dsmc_shear_tau 0.75 -dsmc_shear_window 0.375,0.75
el4_lo|-alpha 1 -packing_fraction 0.4|-N 20000 -replicas 32 -seed 7001 -dsmc_shear 0.2 -dsmc_shear_dt 0.025 -dsmc_sample_dt 0.25 -tau_equil 1.5 -dsmc_shear_tau 8 -dsmc_shear_window 1.5,8
el4_hi|-alpha 1 -packing_fraction 0.4|-N 20000 -replicas 16 -seed 8001 -dsmc_shear 0.4 -dsmc_shear_dt 0.025 -dsmc_sample_dt 0.25 -tau_equil 1.5 -dsmc_shear_tau 8 -dsmc_shear_window 1.5,8
EOF
start=$(date +%s)
# the runs, two at a time
[ -n "$SUMMARY_ONLY" ] || grep -E "^(${ONLY:-.*})\|" "$out/cases" | sed 's/|/\t/g' | while IFS="$(printf '\t')" read -r name state run; do
  echo "nice -n 10 $B dsmc-usf -collision hard_spheres -d 3 $state $run -o $out/$name.tsv"
done | xargs -P 2 -I CMD sh -c CMD || { echo "enskog_usf: a run failed" >&2; exit 1; }
# state points: name | low-a* run | high-a* run | phi | alpha | species (1: two identical halves)
cat > "$out/pairs" <<'EOF'
el0|el0_a2|el0_a4|0|1|1
el1|el1_a2|el1_a4|0.1|1|1
el2|el2_a2|el2_a4|0.2|1|1
el3|el3_a2|el3_a4|0.3|1|1
el4|el4_lo|el4_hi|0.4|1|1
in8|in8_a05|in8_a1|0.2|0.8|1
bin9|bin9_a05|bin9_a1|0.2|0.9|2
s1a9|s1a9_lo|s1a9_hi|0.1|0.9|2
s25a9|s25a9_lo|s25a9_hi|0.25|0.9|2
s4a9|s4a9_lo|s4a9_hi|0.4|0.9|2
s1a7|s1a7_lo|s1a7_hi|0.1|0.7|2
s25a7|s25a7_lo|s25a7_hi|0.25|0.7|2
s4a7|s4a7_lo|s4a7_hi|0.4|0.7|2
EOF
# one line per run: a*, eta, eta_k, eta_c, p_c (window means and errors), theory
win() { # file -> "astar eta err etak errk etac errc pc errpc etaNS etakNS etacNS"
  sed -n 's/^# window .*a\* = \([0-9.e+-]*\)): eta DSMC = \([0-9.e+-]*\) +- \([0-9.e+-]*\) (kinetic \([0-9.e+-]*\) +- \([0-9.e+-]*\), collisional \([0-9.e+-]*\) +- \([0-9.e+-]*\)), p_c\/(nT) = \([0-9.e+-]*\) +- \([0-9.e+-]*\);.*/\1 \2 \3 \4 \5 \6 \7 \8 \9/p' "$1"
  sed -n 's/^# theory: .*eta = \([0-9.e+-]*\) (kinetic \([0-9.e+-]*\), collisional \([0-9.e+-]*\)), p\/(nT) = \([0-9.e+-]*\).*/\1 \2 \3 \4/p' "$1"
}
echo "# scripts/enskog_usf.sh: ESMC uniform shear flow, d = 3, physical protocol; $(($(date +%s) - start)) s wall"
echo "# case a* eta +- err eta_k +- err eta_c +- err p_c +- err | theory eta eta_k eta_c p/(nT) | (DSMC - theory)/sigma"
for f in $(cut -d'|' -f1 "$out/cases"); do
  [ -s "$out/$f.tsv" ] || continue
  echo "$f $(win "$out/$f.tsv" | tr '\n' ' ')" | awk '{printf "%s a*=%.4f eta=%.5f+-%.5f eta_k=%.5f+-%.5f eta_c=%.5f+-%.5f pc=%.5f+-%.5f | %.5f %.5f %.5f %.5f | %+.2f\n", $1, $2, $3, $4, $5, $6, $7, $8, $9, $10, $11, $12, $13, $14, ($3 - $11)/$4}'
done
# extrapolation to a* = 0 of every state point whose two runs are present: one line of 38 fields (4 + 13 + 13 + 8)
# "name phi alpha species | 13 fields of the low run | 13 of the high run | eta0 err eta_k0 err eta_c0 err pc0 err"
sed 's/|/ /g' "$out/pairs" | while read -r p lo hi phi al sp; do
  [ -s "$out/$lo.tsv" ] && [ -s "$out/$hi.tsv" ] || continue
  echo "$p $phi $al $sp $(win "$out/$lo.tsv" | tr '\n' ' ') $(win "$out/$hi.tsv" | tr '\n' ' ')" | awk '{
    a1=$5*$5; a2=$18*$18; w1=a2/(a2-a1); w2=-a1/(a2-a1); printf "%s", $0;
    for (k = 0; k < 4; k++) { i = 6 + 2*k; printf " %.6g %.6g", w1*$i+w2*$(i+13), sqrt((w1*$(i+1))^2+(w2*$(i+14))^2) }
    printf "\n"}'
done > "$out/extrap"
echo "# extrapolation eta0 = (a2^2 eta(a1) - a1^2 eta(a2))/(a2^2 - a1^2), the same for eta_k, eta_c, p_c"
awk '{e=$31; ee=$32; t=$14; printf "%s eta0=%.5f+-%.5f (theory %.5f: %+.2f sigma, %+.2f%%) eta_k0=%.5f+-%.5f (%.5f: %+.2f) eta_c0=%.5f+-%.5f (%.5f: %+.2f) pc0=%.5f+-%.5f (theory %.5f: %+.2f)\n", $1, e, ee, t, (e-t)/ee, 100*(e/t-1), $33, $34, $15, ($33-$15)/$34, $35, $36, $16, ($35-$16)/($36>0?$36:1), $37, $38, $17-1, ($37-$17+1)/($38>0?$38:1)}' "$out/extrap"
# the table of docs/enskog.md (ES-1, ES-2) and of scripts/plots/esmc.gp
tsv=${ESMC_TSV:-docs/enskog/esmc.tsv}
if [ "$tsv" != - ] && [ -s "$out/extrap" ]; then
  mkdir -p "$(dirname "$tsv")"
  { echo "# ESMC (immix dsmc-usf -collision hard_spheres, d = 3, physical protocol) against Enskog first Sonine (immix transport -collision hard_spheres -packing_fraction PHI, M = 1); written by sh scripts/enskog_usf.sh ($(date -u +%Y-%m-%d)); runs and seeds: the case list at the top of the script"
    echo "# units: eta in nT/nu_HS(T) (nu_HS = n sigma_s^2 sqrt(2T/m_s) of immix transport's hard-sphere units, no chi), p_c in nT, a* = a/nu_HS(T); species 1 = one species (two identical halves), 2 = the binary mu = 2, sigma_1/sigma_2 = 1.5, x1 = 0.5, alpha_ij = alpha"
    echo "# eta0 = the two window means extrapolated linearly in a*^2 to a* = 0; z = (eta0 - eta_E)/err; ratio = eta0/eta_E; p_c0 the virial extrapolated likewise, p_c_EOS = the collisional pressure of the equation of state E.3 at the theory's (Maxwellian-HCS) temperatures; z_pc = (p_c0 - p_c_EOS)/err"
    printf "# case\tphi\talpha\tspecies\tastar_lo\tastar_hi\teta_lo\teta_lo_err\teta_hi\teta_hi_err\teta0\teta0_err\teta_k0\teta_k0_err\teta_c0\teta_c0_err\teta_E\teta_k_E\teta_c_E\tz\tratio\tratio_err\tp_c0\tp_c0_err\tp_c_EOS\tz_pc\n"
    awk '{t=$14; zp=($38>0)?sprintf("%.2f",($37-$17+1)/$38):"-";
      printf "%s\t%s\t%s\t%s\t%.4f\t%.4f\t%.5f\t%.5f\t%.5f\t%.5f\t%.5f\t%.5f\t%.5f\t%.5f\t%.5f\t%.5f\t%.5f\t%.5f\t%.5f\t%.2f\t%.5f\t%.5f\t%.5f\t%.5f\t%.5f\t%s\n",
        $1, $2, $3, $4, $5, $18, $6, $7, $19, $20, $31, $32, $33, $34, $35, $36, t, $15, $16, ($31-t)/$32, $31/t, $32/t, $37, $38, $17-1, zp}' "$out/extrap"
  } > "$tsv"
  echo "# wrote $tsv"
fi
# elastic: Chapman & Cowling's second approximation, eta_CC2 = eta_E1 + (f - 1)(eta_E1 - (3/5) kappa),
# f = eta0(M = 3)/eta0(M = 1) of the dilute gas (their 1.016 multiplies everything but the bulk-viscosity term)
f=$($B transport -collision hard_spheres -d 3 -alpha 1 -sonine_order 3 | grep -v '^#' | awk -F'\t' 'NR==1{for(i=1;i<=NF;i++) c[$i]=i; next}{print $c["eta"]}')
f1=$($B transport -collision hard_spheres -d 3 -alpha 1 -sonine_order 1 | grep -v '^#' | awk -F'\t' 'NR==1{for(i=1;i<=NF;i++) c[$i]=i; next}{print $c["eta"]}')
echo "# elastic: eta_CC2 with f = $f/$f1 (DSMC extrapolated eta0 against it)"
awk '$3 == 1' "$out/extrap" | while read -r n phi rest; do
  kap=0; [ "$phi" = 0 ] || kap=$($B transport -collision hard_spheres -d 3 -alpha 1 -packing_fraction "$phi" | sed -n 's/^# bulk viscosity \[nT\/nu_HS\]: \([0-9.e+-]*\).*/\1/p')
  grep "^$n " "$out/extrap" | awk -v f="$f" -v f1="$f1" -v kap="$kap" '{
    e=$31; ee=$32; cc=$14 + (f/f1 - 1)*($14 - 0.6*kap);
    printf "%s phi=%s eta0=%.5f+-%.5f E1=%.5f (%+.2f sigma) CC2=%.5f (%+.2f sigma, %+.2f%%)\n", $1, $2, e, ee, $14, (e-$14)/ee, cc, (e-cc)/ee, 100*(e/cc-1)}'
done
