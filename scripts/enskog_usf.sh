#!/bin/sh
# The dense uniform-shear-flow viscosity by the Enskog DSMC (ESMC) against the Enskog theory
# (docs/enskog.md part 3, table ES-1).  Every state point is run at two reduced shear rates and
# eta is extrapolated linearly in a*^2 to a* = 0 (eta(a*) = eta0 + b a*^2, the first non-Newtonian
# correction); a* is the replica-mean a* of the window.  Cases (d = 3, physical protocol):
#   elastic one species (two identical halves) at phi = 0, 0.1, 0.2, 0.3, a* = 0.2 and 0.4;
#   alpha = 0.8 one species at phi = 0.2, a*_0 = 0.05 and 0.1 (a* grows as the gas cools);
#   binary mu = 2, sigma_1/sigma_2 = 1.5, x1 = 0.5, alpha = 0.9 at phi = 0.2, a*_0 = 0.05 and 0.1.
# Two runs at a time under nice -n 10 (about 10 min CPU; 20 min wall on the shared machine).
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
EOF
start=$(date +%s)
# the runs, two at a time
[ -n "$SUMMARY_ONLY" ] || grep -E "^(${ONLY:-.*})\|" "$out/cases" | sed 's/|/\t/g' | while IFS="$(printf '\t')" read -r name state run; do
  echo "nice -n 10 $B dsmc-usf -collision hard_spheres -d 3 $state $run -o $out/$name.tsv"
done | xargs -P 2 -I CMD sh -c CMD || { echo "enskog_usf: a run failed" >&2; exit 1; }
# one line per run: a*, eta, eta_k, eta_c, p_c (window means and errors), theory
win() { # file -> "astar eta err etak errk etac errc pc errpc etaNS etakNS etacNS"
  sed -n 's/^# window .*a\* = \([0-9.e+-]*\)): eta DSMC = \([0-9.e+-]*\) +- \([0-9.e+-]*\) (kinetic \([0-9.e+-]*\) +- \([0-9.e+-]*\), collisional \([0-9.e+-]*\) +- \([0-9.e+-]*\)), p_c\/(nT) = \([0-9.e+-]*\) +- \([0-9.e+-]*\);.*/\1 \2 \3 \4 \5 \6 \7 \8 \9/p' "$1"
  sed -n 's/^# theory: .*eta = \([0-9.e+-]*\) (kinetic \([0-9.e+-]*\), collisional \([0-9.e+-]*\)), p\/(nT) = \([0-9.e+-]*\).*/\1 \2 \3 \4/p' "$1"
}
echo "# scripts/enskog_usf.sh: ESMC uniform shear flow, d = 3, physical protocol; $(($(date +%s) - start)) s wall"
echo "# case a* eta +- err eta_k +- err eta_c +- err p_c +- err | theory eta eta_k eta_c p/(nT) | (DSMC - theory)/sigma"
for f in $(cut -d'|' -f1 "$out/cases"); do
  echo "$f $(win "$out/$f.tsv" | tr '\n' ' ')" | awk '{printf "%s a*=%.4f eta=%.5f+-%.5f eta_k=%.5f+-%.5f eta_c=%.5f+-%.5f pc=%.5f+-%.5f | %.5f %.5f %.5f %.5f | %+.2f\n", $1, $2, $3, $4, $5, $6, $7, $8, $9, $10, $11, $12, $13, $14, ($3 - $11)/$4}'
done
echo "# extrapolation eta0 = (a2^2 eta(a1) - a1^2 eta(a2))/(a2^2 - a1^2), the same for eta_k and eta_c"
for p in el0 el1 el2 el3 in8 bin9; do
  case $p in el*) a=$out/${p}_a2.tsv; b=$out/${p}_a4.tsv;; *) a=$out/${p}_a05.tsv; b=$out/${p}_a1.tsv;; esac
  echo "$p $(win "$a" | tr '\n' ' ') $(win "$b" | tr '\n' ' ')" | awk '{
    a1=$2*$2; a2=$15*$15; w1=a2/(a2-a1); w2=-a1/(a2-a1);
    e=w1*$3+w2*$16; ee=sqrt((w1*$4)^2+(w2*$17)^2);
    k=w1*$5+w2*$18; ke=sqrt((w1*$6)^2+(w2*$19)^2);
    c=w1*$7+w2*$20; ce=sqrt((w1*$8)^2+(w2*$21)^2);
    p=w1*$9+w2*$22; pe=sqrt((w1*$10)^2+(w2*$23)^2);
    printf "%s eta0=%.5f+-%.5f (theory %.5f: %+.2f sigma, %+.2f%%) eta_k0=%.5f+-%.5f (%.5f: %+.2f) eta_c0=%.5f+-%.5f (%.5f: %+.2f) pc0=%.5f+-%.5f (theory %.5f: %+.2f)\n", $1, e, ee, $11, (e-$11)/ee, 100*(e/$11-1), k, ke, $12, (k-$12)/ke, c, ce, $13, (c-$13)/(ce>0?ce:1), p, pe, $14-1, (p-$14+1)/(pe>0?pe:1)}'
done
# elastic: Chapman & Cowling's second approximation, eta_CC2 = eta_E1 + (f - 1)(eta_E1 - (3/5) kappa),
# f = eta0(M = 3)/eta0(M = 1) of the dilute gas (their 1.016 multiplies everything but the bulk-viscosity term)
f=$($B transport -collision hard_spheres -d 3 -alpha 1 -sonine_order 3 | grep -v '^#' | awk -F'\t' 'NR==1{for(i=1;i<=NF;i++) c[$i]=i; next}{print $c["eta"]}')
f1=$($B transport -collision hard_spheres -d 3 -alpha 1 -sonine_order 1 | grep -v '^#' | awk -F'\t' 'NR==1{for(i=1;i<=NF;i++) c[$i]=i; next}{print $c["eta"]}')
echo "# elastic: eta_CC2 with f = $f/$f1 (DSMC extrapolated eta0 against it)"
for p in el0:0 el1:0.1 el2:0.2 el3:0.3; do
  phi=${p#*:}; n=${p%:*}
  kap=0; [ "$phi" = 0 ] || kap=$($B transport -collision hard_spheres -d 3 -alpha 1 -packing_fraction "$phi" | sed -n 's/^# bulk viscosity \[nT\/nu_HS\]: \([0-9.e+-]*\).*/\1/p')
  echo "$n $(win "$out/${n}_a2.tsv" | tr '\n' ' ') $(win "$out/${n}_a4.tsv" | tr '\n' ' ')" | awk -v f="$f" -v f1="$f1" -v kap="$kap" -v phi="$phi" '{
    a1=$2*$2; a2=$15*$15; w1=a2/(a2-a1); w2=-a1/(a2-a1); e=w1*$3+w2*$16; ee=sqrt((w1*$4)^2+(w2*$17)^2);
    cc=$11 + (f/f1 - 1)*($11 - 0.6*kap);
    printf "%s phi=%s eta0=%.5f+-%.5f E1=%.5f (%+.2f sigma) CC2=%.5f (%+.2f sigma, %+.2f%%)\n", $1, phi, e, ee, $11, (e-$11)/ee, cc, (e-cc)/ee, 100*(e/cc-1)}'
done
