# Spectrum of the linearised operator about the HCS against the mass ratio mu.
#   gnuplot -e "in='results/spectrum-fig3.tsv'; out='results/spectrum-fig3.png'" scripts/plots/spectrum.gp
# (or -e "dir='results'": then in = dir/spectrum-fig3.tsv, out = dir/spectrum-fig3.png; add
#  name='spectrum-fig2' for another table).  The input is a modes table of `immix spectrum`
# (one row per eigenvalue, a -sweep mu).  Top: every eigenvalue, hydrodynamic modes in
# colour, kinetic ones grey.  Bottom: the blocks that enter Navier-Stokes transport, with the
# temperature mode lambda/2; the dashed verticals are the critical mass ratios mu_pm (eq. 3.21).
if (!exists("name")) name = "spectrum-fig3"
if (exists("dir") && !exists("in")) in = dir."/".name.".tsv"
if (exists("dir") && !exists("out")) out = dir."/".name.".png"
if (!exists("in") || !exists("out")) { print "usage: gnuplot -e \"in='table.tsv'; out='figure.png'\" scripts/plots/spectrum.gp"; exit status 1 }

set terminal pngcairo size 1000,1100 enhanced font "Sans,12"
set output out
set datafile separator "\t"
set datafile columnheaders
set datafile missing "-"

stats in using (column("mu_plus")) nooutput
muplus = STATS_max
stats in using (column("mu_minus")) nooutput
muminus = STATS_max
stats in using (column("mu")) nooutput
mumin = STATS_min
mumax = STATS_max
stats in using (column("d")) nooutput
dim = STATS_max

is(k)        = strcol("kind") eq k
mode(m)      = strcol("mode") eq m
blk(q, l)    = column("degree") == q && column("ell") == l && is("kinetic")

set logscale x
set xrange [mumin:mumax]
set grid lc rgb "#dddddd"
set key outside right top box opaque
set arrow 1 from muplus, graph 0 to muplus, graph 1 nohead dt 2 lw 1.5 lc rgb "#aa0000"
if (muminus > mumin) set arrow 2 from muminus, graph 0 to muminus, graph 1 nohead dt 2 lw 1.5 lc rgb "#aa0000"
set arrow 3 from graph 0, first 0 to graph 1, first 0 nohead lc rgb "#888888"

set multiplot layout 2,1 title sprintf("Linearised IMM operator about the HCS, d = %d (rates in units of nu; dashed: mu_{HCS}^{(+-)})", dim)

set ylabel "Re (eigenvalue)"
set yrange [-0.8:0.25]
set title "all modes up to the truncation degree"
plot in using (column("mu")):(is("kinetic") ? column("re") : NaN) with points pt 7 ps 0.35 lc rgb "#9a9a9a" title "kinetic", \
     ''  using (column("mu")):(mode("density") ? column("re") : NaN) with points pt 7 ps 0.6 lc rgb "#000000" title "density (2)", \
     ''  using (column("mu")):(mode("momentum") ? column("re") : NaN) with points pt 7 ps 0.6 lc rgb "#1f77b4" title "momentum -lambda/2", \
     ''  using (column("mu")):(mode("temperature") ? column("re") : NaN) with points pt 7 ps 0.6 lc rgb "#d62728" title "temperature lambda/2"

set title "Navier-Stokes blocks: slowest kinetic modes vs the hydrodynamic rates"
set xlabel "mu = m_1/m_2"
set yrange [-0.45:0.15]
plot in using (column("mu")):(mode("temperature") ? column("re") : NaN) with points pt 7 ps 0.7 lc rgb "#d62728" title "temperature lambda/2", \
     ''  using (column("mu")):(mode("momentum") ? column("re") : NaN) with points pt 7 ps 0.7 lc rgb "#1f77b4" title "momentum -lambda/2", \
     ''  using (column("mu")):(blk(2,0) ? column("re") : NaN) with points pt 7 ps 0.5 lc rgb "#ff7f0e" title "(2,0) temperature ratio", \
     ''  using (column("mu")):(blk(1,1) ? column("re") : NaN) with points pt 5 ps 0.45 lc rgb "#2ca02c" title "(1,1) mass flux [D]", \
     ''  using (column("mu")):(blk(2,2) ? column("re") : NaN) with points pt 9 ps 0.5 lc rgb "#9467bd" title "(2,2) shear [eta]", \
     ''  using (column("mu")):(blk(3,1) ? column("re") : NaN) with points pt 11 ps 0.5 lc rgb "#8c564b" title "(3,1) heat flux [kappa]", \
     ''  using (column("mu")):(blk(4,0) ? column("re") : NaN) with points pt 13 ps 0.45 lc rgb "#e377c2" title "(4,0) fourth moment"
unset multiplot
