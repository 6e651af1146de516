# snowFoam: snow deposition on vehicles | GPL-3.0-or-later (see LICENSE)
# gnuplot -e "csv='work/points.csv'; out='../../docs/validation/fig_channelDeposition.png'" plot.gp
# V+ against tau+ from bench/channelDeposition/Allrun (check.py --csv lines:
# case tau+ V+ lo hi deposits) with the correlation band of Papavergos &
# Hedley 1984 and Wood 1981.  Points with no deposit are drawn at their 95 %
# upper bound (downward triangles).  The series *-crwF45 (h24) are snowCRW
# with snowCRWCoeffs { flatness 4.53; } (docs/validation.md).
set terminal pngcairo size 900,650 noenhanced
set output out
set logscale xy
set xrange [0.2:400]
set yrange [1e-6:1]
set xlabel "tau+ = tau_p u_tau^2/nu"
set ylabel "V+ = V_d/u_tau (triangles: 95 % upper bound, no deposit)"
set key left top
set grid
ph(x) = (x > 0.2 && x < 20) ? 3.5e-4*x*x : ((x >= 20 && x <= 100) ? 0.18 : 1/0)
wood(x) = (4.5e-4*x*x < 0.13) ? 4.5e-4*x*x : 0.13
sel(name) = sprintf("< grep '%s ' %s", name, csv)
plot ph(x) w l lw 2 lc rgb "black" t "Papavergos & Hedley 1984", \
     wood(x) w l lw 2 dt 2 lc rgb "black" t "Wood 1981", \
     sel("resolved-crw") u 2:($6 > 0 ? $3 : 1/0):4:5 w yerrorbars pt 7 lc rgb "blue" t "snowCRW, wall-resolved", \
     sel("resolved-crw") u 2:($6 == 0 ? $5 : 1/0) w p pt 11 lc rgb "blue" notitle, \
     sel("wallFunction-crw") u 2:($6 > 0 ? $3 : 1/0):4:5 w yerrorbars pt 5 lc rgb "dark-green" t "snowCRW, wall functions", \
     sel("wallFunction-crw") u 2:($6 == 0 ? $5 : 1/0) w p pt 11 lc rgb "dark-green" notitle, \
     sel("resolved-stock") u 2:($6 > 0 ? $3 : 1/0):4:5 w yerrorbars pt 6 lc rgb "red" t "stock, wall-resolved", \
     sel("resolved-stock") u 2:($6 == 0 ? $5 : 1/0) w p pt 10 lc rgb "red" notitle, \
     sel("wallFunction-stock") u 2:($6 > 0 ? $3 : 1/0):4:5 w yerrorbars pt 4 lc rgb "orange" t "stock, wall functions", \
     sel("wallFunction-stock") u 2:($6 == 0 ? $5 : 1/0) w p pt 10 lc rgb "orange" notitle, \
     sel("resolved-crwF45") u 2:($6 > 0 ? $3 : 1/0):4:5 w yerrorbars pt 9 lc rgb "purple" t "snowCRW flatness 4.53, wall-resolved", \
     sel("resolved-crwF45") u 2:($6 == 0 ? $5 : 1/0) w p pt 11 lc rgb "purple" notitle, \
     sel("wallFunction-crwF45") u 2:($6 > 0 ? $3 : 1/0):4:5 w yerrorbars pt 13 lc rgb "magenta" t "snowCRW flatness 4.53, wall functions", \
     sel("wallFunction-crwF45") u 2:($6 == 0 ? $5 : 1/0) w p pt 11 lc rgb "magenta" notitle
