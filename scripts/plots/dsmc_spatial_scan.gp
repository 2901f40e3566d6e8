# Mass-ratio scan across mu_+ (docs/dsmc_spatial.md sect. 6c): the diffusion coefficient each
# measured concentration-wave decay implies, D(k_n) = -s/((mbar/2) k_n^2), relative to the
# Chapman-Enskog D at the simulated x1, for the harmonics n = 1, 2, 3 of the largest stable box
# at each mass ratio; the NS mode with all couplings (open squares) and D_self (dashed) on the
# same scale.  Input: build/experiment/conc-mu{2,15}.tsv, conc-scan-mu{4,8,10,12}.tsv.
#   gnuplot -e "dir='build/experiment'" scripts/plots/dsmc_spatial_scan.gp   (from the repository root)
load "scripts/plots/common.gp"
if (!exists("outdir")) outdir = dir
# mu_+ of the fig. 3 system (x1 = 1e-3) from immix hcs, unless given
if (!exists("mup")) mup = real(system("bin/immix hcs -d 2 -alpha11 0.9 -alpha12 0.9 -alpha22 0.6 -x1 1e-3 -mu 2 2>/dev/null | awk -F'\t' '!/^#/ { r++; if (r == 1) { for (i = 1; i <= NF; i++) if ($i == \"mu_plus\") c = i } else if (r == 2) print $c }'"))
set output outdir."/dsmc_spatial_scan.png"
set terminal pngcairo size 1000,700 enhanced font "Sans,11"
set title "fig. 3 system, x_1 = 10^{-3}, stable boxes: D implied by the concentration-wave decay / CE D"
set xlabel "mass ratio {/Symbol m} = m_1/m_2"
set ylabel "D(k_n) / D_{CE}"
set logscale xy
set format y "10^{%L}"
set xrange [1.6:19]
set xtics (2, 4, 8, 10, 12, 15)
set format x "%g"
set yrange [0.01:300]
set key top left box opaque font ",10"
if (mup > 0) { set arrow from mup, graph 0 to mup, graph 1 nohead dt 2 lc rgb "#aa0000"; set label "{/Symbol m}_+" at mup, graph 0.75 offset 0.5,0 tc rgb "#aa0000" }
files = "conc-mu2 conc-scan-mu4 conc-scan-mu8 conc-scan-mu10 conc-scan-mu12 conc-mu15"
row(n) = (strcol("wave") eq "concentration" && column("n") == n)
off(n) = 1 + 0.03 * (n - 2)
plot for [i = 1:words(files)] dsmcfile(dir."/".word(files, i).".tsv") using (row(1) ? column("mu") * off(1) : NaN):(column("value") / column("exact")):(column("value_err") / column("exact")) with yerrorbars pt 7 lc rgb "#0044aa" notitle, \
     for [i = 1:words(files)] dsmcfile(dir."/".word(files, i).".tsv") using (row(2) ? column("mu") * off(2) : NaN):(column("value") / column("exact")):(column("value_err") / column("exact")) with yerrorbars pt 5 lc rgb "#ff8800" notitle, \
     for [i = 1:words(files)] dsmcfile(dir."/".word(files, i).".tsv") using (row(3) ? column("mu") * off(3) : NaN):(column("value") / column("exact")):(column("value_err") / column("exact")) with yerrorbars pt 9 lc rgb "#008800" notitle, \
     for [i = 1:words(files)] dsmcfile(dir."/".word(files, i).".tsv") using (row(1) ? column("mu") : NaN):(column("ns_value") / column("exact")) with points pt 4 ps 1.5 lc rgb "black" notitle, \
     for [i = 1:words(files)] dsmcfile(dir."/".word(files, i).".tsv") using (row(1) ? column("mu") : NaN):(column("D_self") / column("exact")) with points pt 6 ps 1.3 lc rgb "#aa0000" notitle, \
     1 with lines lw 2 lc rgb "#008800" title "CE D", \
     keyentry with yerrorbars pt 7 lc rgb "#0044aa" title "DSMC, k_1 = 2{/Symbol p}/L", \
     keyentry with yerrorbars pt 5 lc rgb "#ff8800" title "DSMC, k_2", \
     keyentry with yerrorbars pt 9 lc rgb "#008800" title "DSMC, k_3", \
     keyentry with points pt 4 ps 1.5 lc rgb "black" title "NS mode at k_1 (all couplings)", \
     keyentry with points pt 6 ps 1.3 lc rgb "#aa0000" title "D_{self}"
