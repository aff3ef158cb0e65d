# tracking.png, drawn by `sgfpt plot`. Restyle freely and redraw with `gnuplot tracking.gp`
# in this directory (the data are read by relative path).
if (!exists("out")) out = 'tracking.png'
set terminal pngcairo size 1200,800 enhanced font 'Sans,16' linewidth 2
set output out
set encoding utf8
set datafile separator ','
set grid
set key box opaque spacing 1.3
set multiplot layout 2,1 title 'affine_adaptive: trajectory tracking' noenhanced font ',17'
set lmargin at screen 0.12
set rmargin at screen 0.76
set key outside right top Left reverse
set ylabel 'q_j (rad)'
set format x ''
plot 'series.csv' using 't':'q1_nom' with lines lw 3.5 dt 2 lc rgb '#56b4e9' title 'q_1^N nominal', \
  '' using 't':'q1' with lines  lc rgb '#0072b2' title 'q_1 realized', \
  '' using 't':'q2_nom' with lines lw 3.5 dt 2 lc rgb '#e69f00' title 'q_2^N nominal', \
  '' using 't':'q2' with lines  lc rgb '#d55e00' title 'q_2 realized'
set format x '% g'
set xlabel 't (s)'
set ylabel 'e_j = q_j^N - q_j (rad)'
plot 'series.csv' using 't':(column('q1_nom')-column('q1')) with lines  lc rgb '#0072b2' title 'e_1', \
  '' using 't':(column('q2_nom')-column('q2')) with lines  lc rgb '#d55e00' title 'e_2'
unset multiplot
unset output
