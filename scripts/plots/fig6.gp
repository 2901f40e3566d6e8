load "scripts/plots/common.gp"
set output dir."/fig6.png"
set title "Fig. 6: reduced pressure diffusion coefficient, d = 3, x_1 = 0.2 (IMM, exact)"
set xlabel "{/Symbol a}"
set ylabel "D_p({/Symbol a})/D_p(1)"
set xrange [0.5:1]
set key top right
plot for [m in "0.25 0.5 2 4 10"] dir."/fig6.tsv" using (column("mu") == real(m) ? column("alpha12") : NaN):"Dp_Dpel" with lines lw 2 title "{/Symbol m} = ".m
