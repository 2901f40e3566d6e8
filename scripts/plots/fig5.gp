load "scripts/plots/common.gp"
set output dir."/fig5.png"
set title "Fig. 5: reduced diffusion coefficient, d = 3, x_1 = 0.2 (IMM, exact)"
set xlabel "{/Symbol a}"
set ylabel "D({/Symbol a})/D(1)"
set xrange [0.5:1]
set key top right
plot for [m in "0.25 0.5 2 4 10"] dir."/fig5.tsv" using (column("mu") == real(m) ? column("alpha12") : NaN):"D_Del" with lines lw 2 title "{/Symbol m} = ".m
