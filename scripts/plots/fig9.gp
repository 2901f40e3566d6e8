load "scripts/plots/common.gp"
set output dir."/fig9.png"
set terminal pngcairo size 950,1250 enhanced font "Sans,12"
set multiplot layout 2,1
set title "Fig. 9: tracer diffusion, d = 2, {/Symbol a}_{11} = {/Symbol a}_{12} = 0.9, {/Symbol a}_{22} = 0.6"
set xlabel "{/Symbol m} = m_1/m_2"
set ylabel "D/D_0"
set logscale x
set yrange [-2:12]
set key outside below box opaque
mum = system("grep -v '^#' ".dir."/fig3-tracer.tsv | awk -F'\t' 'NR==1{for(i=1;i<=NF;i++) if($i==\"mu_minus\") c=i} NR==2{print $c}'") + 0
mup = system("grep -v '^#' ".dir."/fig3-tracer.tsv | awk -F'\t' 'NR==1{for(i=1;i<=NF;i++) if($i==\"mu_plus\") c=i} NR==2{print $c}'") + 0
eval mark(mum, "{/Symbol m}^{(-)}")
eval mark(mup, "{/Symbol m}^{(+)}")
D = dsmcfile(dir."/dsmc-fig9.tsv")
plot dir."/fig9.tsv" using "mu":"D_D0" with lines lw 2 lc rgb "black" title "tracer limit, eqs. (4.4), (4.13)", \
     dir."/fig9-x1e-4.tsv" using "mu":"D_D0" with lines dt 3 lc rgb "blue" title "exact, x_1 = 10^{-4}", \
     D using "mu":(good(column("D_D0"), "D")):"D_D0_err" with yerrorbars pt 7 lc rgb "red" title "DSMC (mean-square displacement)", \
     D using "mu":(flagged(column("D_D0"), "D")):"D_D0_err" with yerrorbars pt 6 lc rgb "gray50" title "DSMC (mean-square displacement), flagged (see flags)", \
     D using "mu":(good(column("D_D0_eq52"), "T")):"D_D0_eq52_err" with yerrorbars pt 5 lc rgb "dark-green" title "eq. (5.2) with simulated {/Symbol g}", \
     D using "mu":(flagged(column("D_D0_eq52"), "T")):"D_D0_eq52_err" with yerrorbars pt 4 lc rgb "gray50" title "eq. (5.2) with simulated {/Symbol g}, flagged (see flags)"
set title "logarithmic axis: the simulated D is the self-diffusion coefficient, which grows as 1/x_1 in the ordered phases"
set logscale y
set format y "10^{%L}"
set yrange [0.5:*]
set key outside below box opaque
plot dir."/fig9.tsv" using "mu":"D_D0" with lines lw 2 lc rgb "black" title "tracer limit, eqs. (4.4), (4.13)", \
     dir."/fig9-x1e-4.tsv" using "mu":"D_D0" with lines dt 3 lc rgb "blue" title "exact, x_1 = 10^{-4}", \
     dir."/fig9-x1e-4.tsv" using "mu":"Dself_D0" with lines lw 2 lc rgb "purple" title "self-diffusion of tagged impurities (what the MSD measures), exact, x_1 = 10^{-4}", \
     dir."/fig9-x5e-5.tsv" using "mu":"Dself_D0" with lines lw 1 dt 2 lc rgb "purple" title "same, x_1 = 5{/Symbol \264}10^{-5}", \
     D using "mu":(good(column("D_D0"), "D")):"D_D0_err" with yerrorbars pt 7 lc rgb "red" title "DSMC (mean-square displacement)", \
     D using "mu":(flagged(column("D_D0"), "D")):"D_D0_err" with yerrorbars pt 6 lc rgb "gray50" title "DSMC (mean-square displacement), flagged (see flags)", \
     D using "mu":(good(column("D_D0_eq52"), "T")):"D_D0_eq52_err" with yerrorbars pt 5 lc rgb "dark-green" title "eq. (5.2) with simulated {/Symbol g}", \
     D using "mu":(flagged(column("D_D0_eq52"), "T")):"D_D0_eq52_err" with yerrorbars pt 4 lc rgb "gray50" title "eq. (5.2) with simulated {/Symbol g}, flagged (see flags)"
unset multiplot
