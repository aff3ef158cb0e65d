# fig13_fully_soft_adaptive_accelerations.png, drawn by `sgfpt plot`. Restyle freely and redraw with `gnuplot fig13_fully_soft_adaptive_accelerations.gp`
# in this directory (the data are read by relative path); `gnuplot -e "fmt='svg'" fig13_fully_soft_adaptive_accelerations.gp`
# or fmt='pdf' draws fig13_fully_soft_adaptive_accelerations.svg or fig13_fully_soft_adaptive_accelerations.pdf.
if (!exists("fmt")) fmt = 'png'
if (!exists("out")) out = 'fig13_fully_soft_adaptive_accelerations'.'.'.fmt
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
set multiplot layout 2,1 title 'Fig. 13, fully_soft_adaptive: accelerations: desired, deformed, realized' noenhanced font ',17'
set lmargin at screen 0.12
set rmargin at screen 0.76
set key at screen 0.78, graph 1 left top Left reverse
set xrange [0:9.999]
set format x ''
set ylabel 'joint 1 (rad/s^2)'
plot 'data/fully_soft_adaptive.csv' using 't':'ddq1_des' with lines lw 3 lc rgb '#000000' title 'ddq_1^{Des}', \
  '' using 't':'ddq1_def' with lines lw 1.5 lc rgb '#0072b2' title 'ddq_1^{Def} (r)', \
  '' using 't':'ddq1_real' with lines lw 1 dt 2 lc rgb '#d55e00' title 'ddq_1^{Real} (f)'
set format x '% g'
set xlabel 't (s)'
set ylabel 'joint 2 (rad/s^2)'
plot 'data/fully_soft_adaptive.csv' using 't':'ddq2_des' with lines lw 3 lc rgb '#000000' title 'ddq_2^{Des}', \
  '' using 't':'ddq2_def' with lines lw 1.5 lc rgb '#0072b2' title 'ddq_2^{Def} (r)', \
  '' using 't':'ddq2_real' with lines lw 1 dt 2 lc rgb '#d55e00' title 'ddq_2^{Real} (f)'
unset multiplot
unset output
