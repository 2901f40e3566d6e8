load "scripts/plots/common.gp"
set output dir."/fig4.png"
set title "Fig. 4: scaled fourth moments, system of fig. 3"
set xlabel "{/Symbol m} = m_1/m_2"
set ylabel "{/Symbol L}_4^{(i)}"
set logscale xy
set key bottom right
stats dir."/fig4-tracer.tsv" using "mu_minus" nooutput
eval mark(STATS_max, "{/Symbol m}^{(-)}")
stats dir."/fig4-tracer.tsv" using "mu_plus" nooutput
eval mark(STATS_max, "{/Symbol m}^{(+)}")
set label "steady moments do not exist where {/Symbol x} > 0 (curves end)" at graph 0.02, graph 0.05
dsmc = dir."/dsmc-fig4.tsv"
plot dir."/fig4-tracer.tsv" using "mu":(strcol("fourth") eq "steady" ? column("Lambda4_2") : NaN) with lines lw 2 lc rgb "black" title "{/Symbol L}_4^{(2)} tracer, eq. (3.26)", \
     dir."/fig4.tsv" using "mu":(strcol("fourth") eq "steady" ? column("Lambda4_2") : NaN) with lines dt 3 lw 1 lc rgb "blue" title "{/Symbol L}_4^{(2)} exact, x_1 = 10^{-4}", \
     dir."/fig4.tsv" using "mu":(strcol("fourth") eq "steady" ? column("Lambda4_1") : NaN) with lines dt 2 lw 1 lc rgb "dark-green" title "{/Symbol L}_4^{(1)} exact, x_1 = 10^{-4}", \
     (fexists(dsmc) ? dsmc : dir."/fig4.tsv") using "mu":(fexists(dsmc) ? column("Lambda4_1") : NaN):(fexists(dsmc) ? column("Lambda4_1_err") : NaN) with yerrorbars pt 7 lc rgb "red" title (fexists(dsmc) ? "DSMC {/Symbol L}_4^{(1)}" : ""), \
     (fexists(dsmc) ? dsmc : dir."/fig4.tsv") using "mu":(fexists(dsmc) ? column("Lambda4_2") : NaN):(fexists(dsmc) ? column("Lambda4_2_err") : NaN) with yerrorbars pt 9 lc rgb "orange" title (fexists(dsmc) ? "DSMC {/Symbol L}_4^{(2)}" : "")
