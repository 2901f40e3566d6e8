# The decisive experiment (docs/dsmc_spatial.md sect. 6d), one figure per phase (mass ratio mu):
# rows x1, columns the waves; points: the seed-mean DSMC decay a_n(tau)/a_n(0) (error bars: the
# standard error over the seeds), solid: the Navier-Stokes initial-value response of the same
# observable from the same initial state (every coupled mode), dashed: the linearised Boltzmann
# response (absent where the HCS moments it needs do not exist).  Files of scripts/decisive_table.py.
#   gnuplot -e "dir='build/experiment/decisive'; mu='15'; x1s='1e-2 1e-3'" scripts/plots/decisive.gp
load "scripts/plots/common.gp"
if (!exists("x1s")) x1s = "1e-2 1e-3"
if (!exists("waves")) waves = "concentration shear"
set output dir."/decisive-mu".mu.".png"
nx = words(x1s); nw = words(waves)
set terminal pngcairo size 700*nw,420*nx enhanced font "Sans,10"
set datafile columnheaders
set datafile missing "inf"
set multiplot layout nx,nw title "decisive experiment, fig. 3 system, {/Symbol m} = ".mu.": DSMC (points, seeds' mean), NS response (solid), Boltzmann response (dashed)"
set yrange [-0.4:1.3]  # linear: the decays are short and noisy (a log axis drops the negative samples); NS/Boltzmann curves that grow leave the frame
set xzeroaxis
set xlabel "{/Symbol t} after the wave (collisions per particle)"
set ylabel "a_n({/Symbol t})/a_n(0)"
set key bottom left box opaque
do for [x1 in x1s] {
  do for [w in waves] {
    f = dir."/curves-mu".mu."-x".x1."-".w.".tsv"
    set title w.", x_1 = ".x1
    if (system("test -s ".f." && echo 1") eq "1") {
      nm = (w eq "concentration") ? 3 : 2
      plot for [n=1:nm] f using 1:(column(2+4*(n-1))):(column(3+4*(n-1))) every 2 with yerrorbars lc n pt 7 ps 0.4 title sprintf("DSMC n = %d", n), \
           for [n=1:nm] f using 1:(column(4+4*(n-1))) with lines lc n lw 2 notitle, \
           for [n=1:nm] f using 1:(column(5+4*(n-1))) with lines lc n dt 2 lw 2 notitle
    } else {
      set label 1 "no runs" at graph 0.4, graph 0.5
      plot 1 notitle
      unset label 1
    }
  }
}
unset multiplot
