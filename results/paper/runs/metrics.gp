# metrics.png, drawn by `sgfpt plot`. Restyle freely and redraw with `gnuplot metrics.gp`
# in this directory (the data are read by relative path).
if (!exists("out")) out = 'metrics.png'
set terminal pngcairo size 1200,800 enhanced font 'Sans,16' linewidth 2
set output out
set encoding utf8
set datafile separator ','
set grid
set key box opaque spacing 1.3
set multiplot title 'paper: tracking error and cost per run' noenhanced font ',18'
set lmargin at screen 0.12
set rmargin at screen 0.80
set tmargin at screen 0.91
set bmargin at screen 0.52
set style fill solid 0.85 border -1
set key outside right top
set xrange [-0.6:5.6]
set xtics 1 noenhanced rotate by 45 right font ',11'
set format x ''
set logscale y
set format y '10^{%L}'
set ylabel 'tracking error (rad)'
plot 'metrics.dat' using ($1-0.30):3:(0.18) with boxes lc rgb '#0072b2' title 'max |e_1|', \
  'metrics.dat' using ($1-0.10):4:(0.18) with boxes lc rgb '#d55e00' title 'max |e_2|', \
  'metrics.dat' using ($1+0.10):5:(0.18) with boxes lc rgb '#009e73' title 'rms e_1', \
  'metrics.dat' using ($1+0.30):6:(0.18) with boxes lc rgb '#cc79a7' title 'rms e_2'
unset logscale y
set format y '%.3g'
set ylabel 'wall time (s)'
set yrange [0:*]
set format x '% g'
set tmargin at screen 0.47
stats 'metrics.dat' using 7 name 'W' nooutput
if (W_max > 0) { set ytics 10**floor(log10(W_max/2.5)) }
set bmargin at screen 0.24
set xlabel 'run'
plot 'metrics.dat' using 1:7:(0.6):xtic(2) with boxes lc rgb '#e69f00' title 'wall time'
unset multiplot
unset output
