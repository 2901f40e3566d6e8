load "scripts/plots/common.gp"
set output dir."/fig4.png"
set terminal pngcairo size 900,800 enhanced font "Sans,12"
set output dir."/fig4.png"
set title "Fig. 4: scaled fourth moments, system of fig. 3\n{/*0.8 at finite x_1 no steady moments where {/Symbol x} > 0 (the dashed curves end there)}"
set xlabel "{/Symbol m} = m_1/m_2"
set ylabel "{/Symbol L}_4^{(i)}"
set logscale xy
set format y "10^{%L}"
set format x "10^{%L}"
set key outside below box opaque
stats dir."/fig4-tracer.tsv" using "mu_minus" nooutput
eval mark(STATS_max, "{/Symbol m}^{(-)}")
stats dir."/fig4-tracer.tsv" using "mu_plus" nooutput
eval mark(STATS_max, "{/Symbol m}^{(+)}")
D = dsmcfile(dir."/dsmc-fig4.tsv")
plot dir."/fig4-tracer.tsv" using "mu":(strcol("fourth") ne "diverges" ? column("Lambda4_2") : NaN) with lines lw 2 lc rgb "black" title "{/Symbol L}_4^{(2)} tracer, eq. (3.26) (x_1 -> 0 first)", \
     dir."/fig4.tsv" using "mu":(strcol("fourth") eq "steady" ? column("Lambda4_2") : NaN) with lines dt 3 lw 1 lc rgb "blue" title "{/Symbol L}_4^{(2)} exact, x_1 = 10^{-4}", \
     dir."/fig4.tsv" using "mu":(strcol("fourth") eq "steady" ? column("Lambda4_1") : NaN) with lines dt 2 lw 1 lc rgb "dark-green" title "{/Symbol L}_4^{(1)} exact, x_1 = 10^{-4}", \
     D using "mu":(good(column("Lambda4_1"), "L4")):"Lambda4_1_err" with yerrorbars pt 7 lc rgb "red" title "DSMC {/Symbol L}_4^{(1)}", \
     D using "mu":(flagged(column("Lambda4_1"), "L4")):"Lambda4_1_err" with yerrorbars pt 6 lc rgb "gray50" title "DSMC {/Symbol L}_4^{(1)}, flagged (see flags)", \
     D using "mu":(good(column("Lambda4_2"), "L4")):"Lambda4_2_err" with yerrorbars pt 9 lc rgb "orange" title "DSMC {/Symbol L}_4^{(2)}", \
     D using "mu":(flagged(column("Lambda4_2"), "L4")):"Lambda4_2_err" with yerrorbars pt 8 lc rgb "gray50" title "DSMC {/Symbol L}_4^{(2)}, flagged (see flags)"
