# tracking_error.png, drawn by `sgfpt plot`. Restyle freely and redraw with `gnuplot tracking_error.gp`
# in this directory (the data are read by relative path).
if (!exists("out")) out = 'tracking_error.png'
set terminal pngcairo size 1200,800 enhanced font 'Sans,16' linewidth 2
set output out
set encoding utf8
set datafile separator ','
set grid
set key box opaque spacing 1.3
set title 'affine_adaptive: tracking error |q^N - q| (log scale)' noenhanced
set logscale y
set format y '10^{%L}'
set xlabel 't (s)'
set ylabel '|e_j| = |q_j^N - q_j| (rad)'
set key top right
set arrow 1 from 0.1, graph 0 to 0.1, graph 1 nohead dt 3 lw 1.5 lc rgb '#555555'
set label 1 'metrics from t = 0.1 s' at 0.1, graph 0.95 offset 0.5,0 left tc rgb '#555555'
plot 'series.csv' using 't':(abs(column('q1_nom')-column('q1'))) with lines  lc rgb '#0072b2' title '|e_1|', \
  '' using 't':(abs(column('q2_nom')-column('q2'))) with lines  lc rgb '#d55e00' title '|e_2|'
unset output
