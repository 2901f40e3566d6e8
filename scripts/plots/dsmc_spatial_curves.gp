# Decay of the concentration waves (docs/dsmc_spatial.md sect. 6): replica-mean amplitude
# a_n(tau)/a_n(0) of the harmonics n = 1, 2, 3 against tau (mbar/2)(k_n l)^2 D_CE.  If the wave
# decays as D k^2 with the Chapman-Enskog D all harmonics fall on exp(-x) (solid); with the
# self-diffusion coefficient on exp(-x D_self/D) (dashed).  Dotted: ballistic flight of the
# impurities at the scaled velocities they had at the wave, <cos(k_n c_z tau)> (SD.11, columns
# ff_n of the curves file).
#   gnuplot -e "dir='build/experiment'" scripts/plots/dsmc_spatial_curves.gp
load "scripts/plots/common.gp"
if (!exists("outdir")) outdir = dir
if (!exists("A")) A = 0.3  # the amplitude of options/experiments/conc-*.opts
set output outdir."/dsmc_spatial_curves.png"
set terminal pngcairo size 1500,500 enhanced font "Sans,11"
set datafile columnheaders
set multiplot layout 1,3 title "concentration waves, fig. 3 system, x_1 = 10^{-3}: a_n({/Symbol t})/A vs the Chapman-Enskog decay variable (dotted: ballistic, each impurity keeps its scaled velocity)"
set logscale y
set format y "10^{%L}"
set xlabel "x = {/Symbol t} (m̄/2) (k_n l)^2 D_{CE}"
set key bottom left box opaque
do for [mu in "0.02 2 15"] {
  f = dir."/conc-mu".mu.".tsv"
  c = dir."/conc-mu".mu.".curves"
  set autoscale xy
  if (fexists(f) && fexists(c)) {
    stats f using (strcol("wave") eq "concentration" && column("n") > 0 ? column("exact") : NaN) nooutput
    D = STATS_max
    stats f using (strcol("wave") eq "concentration" && column("n") > 0 ? column("D_self") : NaN) nooutput
    Ds = STATS_max
    stats f using (strcol("wave") eq "concentration" && column("n") == 1 ? column("k") : NaN) nooutput
    k1 = STATS_max
    m = mu + 0.0
    g1 = 0.5 * m / (1 + m) * k1**2 * D
    set datafile nocolumnheaders
    stats c using ($1 > 0 ? column(5) / $1**2 : NaN) every ::2::2 nooutput
    cb = sqrt(STATS_max)
    xff = 3 * g1 / (k1 * cb)   # ballistic flight reaches exp(-4.5) there
    set xrange [0:(xff < 3 ? xff : 3)]
    set key bottom left
    set yrange [0.01:1.5]
    set title "{/Symbol m} = ".mu.sprintf(" (k_1 l = %.3g, D_{CE} = %.3g, D_{self} = %.3g)", k1, D, Ds)
    plot for [n=1:3] c using ($1*g1*n**2):(column(n+1)/A) with lines lw 2 lc n title sprintf("n = %d", n), \
         for [n=1:3] c using ($1*g1*n**2):(column(5+n)) with lines dt 3 lw 2 lc n title (n == 1 ? sprintf("ballistic (c_{z,rms} = %.3g)", cb) : ""), \
         exp(-x) with lines lw 2 lc rgb "black" title "CE: exp(-x)", \
         exp(-x*Ds/D) with lines dt 2 lw 2 lc rgb "#aa0000" title "D_{self}"
    set datafile columnheaders
  } else { unset logscale y; set format y "%g"; set xrange [0:1]; set yrange [0:1]; set title "{/Symbol m} = ".mu; set label 1 "no data" at graph 0.42, 0.5; unset key; plot -1 notitle; set key; unset label 1; set logscale y; set format y "10^{%L}" }
}
unset multiplot
