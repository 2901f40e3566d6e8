load "scripts/plots/common.gp"
set output dir."/fig1.png"
set title "Fig. 1: temperature ratio, d = 3, x_1 = 0.5 (IMM, exact)"
set xlabel "{/Symbol a}"
set ylabel "{/Symbol g} = T_1/T_2"
set xrange [0:1]
plot for [m in "0.5 4 10"] dir."/fig1.tsv" using (column("mu") == real(m) ? column("alpha12") : NaN):"gamma" with lines lw 2 title "{/Symbol m} = ".m
