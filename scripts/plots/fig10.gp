# Fig. 10 (issue 18; docs/enskog.md): dense/dilute ratios of the Enskog (GHD, first Sonine,
# d = 3) shear viscosity and thermal conductivity against the solids volume fraction, in the
# manner of Murray, Hrenya & Garzo (2012): immix enskog-table at one granular temperature, each
# curve divided by its own first row (phi = 1e-6, the dilute value); one species (sigma = 1 mm)
# and a binary (1 and 2 mm, equal solids volumes), alpha = 0.9 and 0.5 (options/paper/enskog-*.opts).
load "scripts/plots/common.gp"
set output dir."/fig10.png"
set terminal pngcairo size 1300,560 enhanced font "Sans,12"
set multiplot layout 1,2 title "Fig. 10: Enskog (GHD, first Sonine) dense/dilute ratios, glass beads, d = 3"
set xlabel "solids volume fraction {/Symbol f}"
set logscale y
set datafile separator whitespace
unset datafile columnheaders
set key top left box opaque
f(n) = dir."/enskog-".n.".tsv"
first(n, c) = real(system("grep -v '^#' ".f(n)." | head -1 | awk '{print $".c."}'"))
do for [c in "4 6"] {
  set ylabel (c eq "4") ? "{/Symbol h}({/Symbol f}) / {/Symbol h}(0)" : "{/Symbol l}({/Symbol f}) / {/Symbol l}(0)"
  set title (c eq "4") ? "shear viscosity" : "thermal conductivity"
  e1 = first("mono-a0.9", c); e2 = first("mono-a0.5", c); e3 = first("binary-a0.9", c); e4 = first("binary-a0.5", c)
  plot f("mono-a0.9") using 1:(column(c+0)/e1) with lines lw 2 lc 1 title "one species, {/Symbol a} = 0.9", \
       f("mono-a0.5") using 1:(column(c+0)/e2) with lines lw 2 lc 1 dt 2 title "one species, {/Symbol a} = 0.5", \
       f("binary-a0.9") using 1:(column(c+0)/e3) with lines lw 2 lc 2 title "binary 1:2 mm, {/Symbol a} = 0.9", \
       f("binary-a0.5") using 1:(column(c+0)/e4) with lines lw 2 lc 2 dt 2 title "binary 1:2 mm, {/Symbol a} = 0.5"
}
unset multiplot
