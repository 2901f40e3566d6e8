load "scripts/plots/common.gp"
set output dir."/fig7.png"
set title "Fig. 7: reduced shear viscosity, d = 3, x_1 = 0.2 (IMM, exact)"
set xlabel "{/Symbol a}"
set ylabel "{/Symbol h}({/Symbol a})/{/Symbol h}(1)"
set xrange [0.5:1]
set key top right
plot for [m in "0.25 0.5 2 4 10"] dir."/fig7.tsv" using (column("mu") == real(m) ? column("alpha12") : NaN):"eta_etael" with lines lw 2 title "{/Symbol m} = ".m
