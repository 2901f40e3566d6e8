# The decisive experiment (docs/dsmc_spatial.md sect. 6): the coefficient each measured wave
# decay implies, D(k) = -s/((mbar/2) k^2) and eta(k), against k^2, with the Chapman-Enskog
# value (solid), the self-diffusion coefficient of tagged impurities (dashed) and the NS mode
# at each k (open squares).  Input: build/experiment/{conc,shear}-mu*.tsv (immix dsmc-spatial).
#   gnuplot -e "dir='build/experiment'" scripts/plots/dsmc_spatial.gp
load "scripts/plots/common.gp"
if (!exists("outdir")) outdir = dir
set output outdir."/dsmc_spatial.png"
set terminal pngcairo size 1500,900 enhanced font "Sans,11"
set multiplot layout 2,3 title "fig. 3 system (d = 2, {/Symbol a}_{11} = {/Symbol a}_{12} = 0.9, {/Symbol a}_{22} = 0.6), x_1 = 10^{-3}: coefficients from wave decays (DSMC, error bars: replicas)"
set xlabel "(k l)^2"
set key top left box opaque font ",9"
set logscale y
set format y "10^{%L}"
isrow(w) = (strcol("wave") eq w && column("n") > 0)
do for [mu in "0.02 2 15"] {
  f = dir."/conc-mu".mu.".tsv"
  set autoscale xy
  if (fexists(f)) {
    stats f using (isrow("concentration") ? column("exact") : NaN) nooutput
    ce = STATS_max
    stats f using (isrow("concentration") ? column("D_self") : NaN) nooutput
    ds = STATS_max
    set logscale x
    set format x "10^{%L}"
    set xrange [*:*]
    set yrange [ce/10:ds*300]
    set ylabel "D (units n = T = m_2 = {/Symbol n} = 1)"
    set title "concentration wave, {/Symbol m} = ".mu
    fl = dsmcfile(dir."/conc-mu".mu."-long.tsv")
    plot f using (isrow("concentration") ? column("k")**2 : NaN):"value":"value_err" with yerrorbars pt 7 lc rgb "#0044aa" title "DSMC -s/((m̄/2) k^2), stable box", \
         fl using (isrow("concentration") ? column("k")**2 : NaN):"value":"value_err" with yerrorbars pt 9 lc rgb "#ff8800" title "DSMC, box > L_c (flag unstable)", \
         f using (isrow("concentration") ? column("k")**2 : NaN):"ns_value" with points pt 4 ps 1.4 lc rgb "black" title "NS mode at k (X.7)", \
         ce with lines lw 2 lc rgb "#008800" title sprintf("CE D = %.3g", ce), \
         ds with lines lw 2 dt 2 lc rgb "#aa0000" title sprintf("D_{self} = %.3g", ds)
  } else { set title "concentration, {/Symbol m} = ".mu; unset logscale xy; set format x "%g"; set format y "%g"; set ylabel "D (units n = T = m_2 = {/Symbol n} = 1)"; set xrange [0:1]; set yrange [0:1]; set label 1 "no data" at graph 0.42, 0.5; unset key; plot -1 notitle; set key; unset label 1; set logscale y; set format y "10^{%L}" }
}
unset logscale xy
set format y "%g"
set format x "%g"
do for [mu in "0.02 2 15"] {
  f = dir."/shear-mu".mu.".tsv"
  set autoscale xy
  if (fexists(f)) {
    stats f using (isrow("shear") ? column("exact") : NaN) nooutput
    ex = STATS_max
    stats f using (isrow("shear") ? column("k")**2 : NaN) nooutput
    set xrange [-0.02*STATS_max:STATS_max*1.15]
    stats f using (isrow("shear") ? column("value") + column("value_err") : NaN) nooutput
    set yrange [0:1.25*(STATS_max > ex ? STATS_max : ex)]
    set ylabel "{/Symbol h} (units n = T = m_2 = {/Symbol n} = 1)"
    set key top right
    set title "shear wave, {/Symbol m} = ".mu
    fl = dsmcfile(dir."/shear-mu".mu."-long.tsv")
    plot f using (isrow("shear") ? column("k")**2 : NaN):"value":"value_err" with yerrorbars pt 7 lc rgb "#0044aa" title "DSMC, stable box", \
         fl using (isrow("shear") ? column("k")**2 : NaN):"value":"value_err" with yerrorbars pt 9 lc rgb "#ff8800" title "DSMC, box > L_c (flag unstable)", \
         f using (strcol("wave") eq "shear" && column("n") == 0 ? 0 : NaN):"value":"value_err" with yerrorbars pt 5 lc rgb "#aa00aa" title "k -> 0 (linear in k^2)", \
         ex with lines lw 2 lc rgb "#008800" title sprintf("CE {/Symbol h} = %.3g", ex)
  } else { set title "shear wave, {/Symbol m} = ".mu; set ylabel "{/Symbol h} (units n = T = m_2 = {/Symbol n} = 1)"; set xrange [0:1]; set yrange [0:1]; set label 1 "no data" at graph 0.42, 0.5; unset key; plot -1 notitle; set key; unset label 1 }
}
unset multiplot
