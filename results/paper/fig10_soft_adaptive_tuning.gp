# fig10_soft_adaptive_tuning.png, drawn by `sgfpt plot`. Restyle freely and redraw with `gnuplot fig10_soft_adaptive_tuning.gp`
# in this directory (the data are read by relative path); `gnuplot -e "fmt='svg'" fig10_soft_adaptive_tuning.gp`
# or fmt='pdf' draws fig10_soft_adaptive_tuning.svg or fig10_soft_adaptive_tuning.pdf.
if (!exists("fmt")) fmt = 'png'
if (!exists("out")) out = 'fig10_soft_adaptive_tuning'.'.'.fmt
if (fmt eq 'svg') {
  set terminal svg size 1200,800 enhanced font 'Sans,16' linewidth 2 background '#ffffff'
} else { if (fmt eq 'pdf') {
  set terminal pdfcairo size 16.666666666666668in,11.11111111111111in enhanced font 'Sans,16' linewidth 2
} else {
  set terminal pngcairo size 1200,800 enhanced font 'Sans,16' linewidth 2
} }
set output out
set encoding utf8
set datafile separator ','
set grid
set key box opaque spacing 1.3
set multiplot layout 2,1 title 'Fig. 10, soft_adaptive: tuned parameters and forgetting buffer' noenhanced font ',17'
set lmargin at screen 0.12
set rmargin at screen 0.76
set key at screen 0.78, graph 1 left top Left reverse
set xrange [0:9.999]
amax = 0
stats [*:*][*:*] 'data/soft_adaptive.csv' using 'alpha1' name 'A1' nooutput
amax = A1_max > amax ? A1_max : amax
stats [*:*][*:*] 'data/soft_adaptive.csv' using 'alpha2' name 'A2' nooutput
amax = A2_max > amax ? A2_max : amax
set format x ''
set ylabel 'α_j (dimensionless)'
set yrange [0:(amax > 0 ? 1.08*amax : 1)]
plot 'data/soft_adaptive.csv' using 't':'alpha1' with lines  lc rgb '#0072b2' title 'α_1', \
  '' using 't':'alpha2' with lines  lc rgb '#d55e00' title 'α_2'
stats [*:*][*:*] 'data/soft_adaptive.csv' using 't' name 'T' nooutput
stats [*:*][*:*] 'data/soft_adaptive.csv' using (column('t') >= T_min + 0.1*(T_max - T_min) ? column('buffer1') : NaN) name 'B1' nooutput
stats [*:*][*:*] 'data/soft_adaptive.csv' using (column('t') >= T_min + 0.1*(T_max - T_min) ? column('buffer2') : NaN) name 'B2' nooutput
lo = B1_min < B2_min ? B1_min : B2_min; hi = B1_max > B2_max ? B1_max : B2_max
bm = abs(lo) > abs(hi) ? abs(lo) : abs(hi)
bk = bm > 0 ? floor(log10(bm)) : 0
bscale = 10.0**(-bk)
set ylabel (bk == 0 ? 'b_j ((rad/s^2)^2)' : sprintf('b_j (10^{%d} (rad/s^2)^2)', bk))
set style textbox opaque noborder
set label 3 'forgetting buffer b_j ← β b_j + d_{k,j} d_{k-1,j},  d_k = r_k - r_{k-1}' at graph 0.01, graph 0.9 left front boxed font ',13'
if (hi > lo) { pad = 0.08*(hi - lo); set yrange [bscale*(lo - pad):bscale*(hi + pad)]; set label 2 'start-up transient clipped' at graph 0.99, graph 0.9 right front boxed font ',13' tc rgb '#000000' } else { set yrange [bscale*lo - 1:bscale*hi + 1] }
set format x '% g'
set xlabel 't (s)'
set format y '% g'
plot 'data/soft_adaptive.csv' using 't':(bscale*column('buffer1')) with lines  lc rgb '#009e73' title 'b_1', \
  '' using 't':(bscale*column('buffer2')) with lines  lc rgb '#cc79a7' title 'b_2'
unset multiplot
unset output
