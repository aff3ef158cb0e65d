# tuning.png, drawn by `sgfpt plot`. Restyle freely and redraw with `gnuplot tuning.gp`
# in this directory (the data are read by relative path).
if (!exists("out")) out = 'tuning.png'
set terminal pngcairo size 1200,800 enhanced font 'Sans,16' linewidth 2
set output out
set encoding utf8
set datafile separator ','
set grid
set key box opaque spacing 1.3
set multiplot layout 2,1 title 'affine_adaptive: tuned parameters and forgetting buffer' noenhanced font ',17'
set lmargin at screen 0.12
set rmargin at screen 0.76
set key outside right top Left reverse
set format x ''
set ylabel 'α_j (s^2/rad)'
set yrange [0:*]
plot 'series.csv' using 't':'alpha1' with lines  lc rgb '#0072b2' title 'α_1', \
  '' using 't':'alpha2' with lines  lc rgb '#d55e00' title 'α_2'
set format x '% g'
set xlabel 't (s)'
set ylabel 'buffer b_j (rad^2/s^4)'
set yrange [*:*]
stats 'series.csv' using 't' name 'T' nooutput
stats 'series.csv' using (column('t') >= 0.1*T_max ? column('buffer1') : NaN) name 'B1' nooutput
stats 'series.csv' using (column('t') >= 0.1*T_max ? column('buffer2') : NaN) name 'B2' nooutput
lo = B1_min < B2_min ? B1_min : B2_min; hi = B1_max > B2_max ? B1_max : B2_max
if (hi > lo) { pad = 0.08*(hi - lo); set yrange [lo - pad:hi + pad]; set style textbox opaque noborder; set label 2 'start-up transient clipped' at graph 0.01, graph 0.92 left front boxed tc rgb '#555555' } else { set yrange [lo - 1:hi + 1] }
set format y '%.1t×10^{%T}'
plot 'series.csv' using 't':'buffer1' with lines  lc rgb '#009e73' title 'b_1', \
  '' using 't':'buffer2' with lines  lc rgb '#cc79a7' title 'b_2'
unset multiplot
unset output
