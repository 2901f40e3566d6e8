# Shared gnuplot settings for immix figures; expects the variable dir (results folder).
set terminal pngcairo size 900,650 enhanced font "Sans,12"
set datafile separator "\t"
set datafile columnheaders
set datafile missing "-"
set key top left box opaque
set grid lc rgb "#dddddd"
# vertical dashed line marking a critical mass ratio
mark(x, label) = sprintf("set arrow from %g, graph 0 to %g, graph 1 nohead dt 2 lc rgb '#aa0000'; set label '%s' at %g, graph 0.95 offset 0.5,0 tc rgb '#aa0000'", x, x, label, x)
fexists(f) = system("[ -s '".f."' ] && echo 1 || echo 0") + 0
# DSMC tables: the file if make run produced it (else an empty stand-in).  Rows whose
# flags (docs/dsmc.md) invalidate an observable are drawn apart as open grey symbols, not
# presented as results: kind "T" (gamma, E1/E), "L4" (Lambda4), "D" (diffusion)
dsmcfile(f) = fexists(f) ? f : "/dev/null"
hasflag(t) = strstrt(strcol("flags"), t) > 0
isbad(k) = hasflag("shortEq") || hasflag("partial") || (k eq "L4" ? hasflag("L4") : (k eq "D" ? (hasflag("shortD") || hasflag("noD")) : hasflag("T1drift")))
good(v, k) = isbad(k) ? NaN : v
flagged(v, k) = isbad(k) ? v : NaN
