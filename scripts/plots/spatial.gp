# Hydrodynamic modes vs wave number: Boltzmann (moment hierarchy, points) vs Navier-Stokes
# with the transport module's coefficients (lines).  Input: a hydro table of immix spatial.
#   gnuplot -e "dir='results'; name='spatial-fig3'" scripts/plots/spatial.gp
load "scripts/plots/common.gp"
if (!exists("name")) name = "spatial-fig3"
in = dir."/".name.".tsv"
set output dir."/".name.".png"
set terminal pngcairo size 1000,1000 enhanced font "Sans,12"
set multiplot layout 2,1 title "Hydrodynamic modes about the HCS (".name."): filled: Boltzmann, open black: Navier-Stokes"
set xlabel "k l  (l = v_0/{/Symbol n}, mean free path)"
set key outside right
modes = "diffusion density momentum temperature shear"
set ylabel "Re s / {/Symbol n}"
plot for [m in modes] in using (strcol("mode") eq m ? column("k") : NaN):"re" with points pt 7 ps 0.6 title m, \
     for [m in modes] in using (strcol("mode") eq m ? column("k") : NaN):(column("ns_re")) with points pt 6 ps 1.1 lc rgb "black" notitle
set ylabel "Im s / {/Symbol n}"
plot for [m in modes] in using (strcol("mode") eq m ? column("k") : NaN):"im" with points pt 7 ps 0.6 title m, \
     for [m in modes] in using (strcol("mode") eq m ? column("k") : NaN):(column("ns_im")) with points pt 6 ps 1.1 lc rgb "black" notitle
unset multiplot
