load "scripts/plots/common.gp"
set output dir."/fig8.png"
set multiplot layout 2,1 title "Fig. 8: tracer limit, d = 3, {/Symbol a}_{ij} = 0.8 (system of fig. 2)"
set xlabel "{/Symbol m} = m_1/m_2"
set logscale x
stats dir."/fig8.tsv" using "mu" nooutput
mup = system("grep -v '^#' ".dir."/fig2-tracer.tsv | awk -F'\t' 'NR==1{for(i=1;i<=NF;i++) if($i==\"mu_plus\") c=i} NR==2{print $c}'") + 0
eval mark(mup, "{/Symbol m}^{(+)}")
set ylabel "D_p/D_{p0}"
plot dir."/fig8.tsv" using "mu":"Dp_Dp0" with lines lw 2 lc rgb "black" title "tracer limit (eqs. 4.14, D_p = 0 disordered)"
set ylabel "{/Symbol h}/{/Symbol h}_{dis}"
plot dir."/fig8.tsv" using "mu":"eta_etadis" with lines lw 2 lc rgb "black" title "tracer limit (eqs. 4.16-4.20)"
unset multiplot
