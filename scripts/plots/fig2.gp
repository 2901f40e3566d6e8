load "scripts/plots/common.gp"
set output dir."/fig2.png"
set title "Fig. 2: temperature ratio, d = 3, {/Symbol a}_{ij} = 0.8"
set xlabel "{/Symbol m} = m_1/m_2"
set ylabel "{/Symbol g} = T_1/T_2"
set logscale xy
stats dir."/fig2-tracer.tsv" using "mu_plus" nooutput
eval mark(STATS_max, "{/Symbol m}_{HCS}^{(+)}")
D = dsmcfile(dir."/dsmc-fig2.tsv")
plot dir."/fig2-tracer.tsv" using "mu":"gamma" with lines lw 2 lc rgb "black" title "tracer limit, eq. (3.22)", \
     dir."/fig2.tsv" using "mu":"gamma" with lines lw 1 dt 3 lc rgb "blue" title "exact, x_1 = 5{/Symbol \264}10^{-5}", \
     D using "mu":(good(column("gamma"), "T")):"gamma_err" with yerrorbars pt 7 lc rgb "red" title "DSMC", \
     D using "mu":(flagged(column("gamma"), "T")):"gamma_err" with yerrorbars pt 6 lc rgb "gray50" title "DSMC, flagged (see flags)"
