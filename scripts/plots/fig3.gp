load "scripts/plots/common.gp"
set output dir."/fig3.png"
set title "Fig. 3: energy ratio, d = 2, {/Symbol a}_{11} = {/Symbol a}_{12} = 0.9, {/Symbol a}_{22} = 0.6"
set xlabel "{/Symbol m} = m_1/m_2"
set ylabel "E_1/E"
set logscale x
set key top center
stats dir."/fig3-tracer.tsv" using "mu_minus" nooutput
eval mark(STATS_max, "{/Symbol m}^{(-)}")
stats dir."/fig3-tracer.tsv" using "mu_plus" nooutput
eval mark(STATS_max, "{/Symbol m}^{(+)}")
D = dsmcfile(dir."/dsmc-fig3.tsv")
plot dir."/fig3-tracer.tsv" using "mu":"E1_E" with lines lw 2 lc rgb "black" title "tracer limit, eq. (3.23)", \
     dir."/fig3.tsv" using "mu":"E1_E" with lines lw 1 dt 3 lc rgb "blue" title "exact, x_1 = 10^{-4}", \
     D using "mu":(good(column("E1_E"), "T")):"E1_E_err" with yerrorbars pt 7 lc rgb "red" title "DSMC", \
     D using "mu":(flagged(column("E1_E"), "T")):"E1_E_err" with yerrorbars pt 6 lc rgb "gray50" title "DSMC, flagged (see flags)"
