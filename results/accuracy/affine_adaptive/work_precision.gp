# work_precision.png, drawn by `sgfpt plot`. Restyle freely and redraw with `gnuplot work_precision.gp`
# in this directory (the data are read by relative path).
if (!exists("out")) out = 'work_precision.png'
set terminal pngcairo size 1200,800 enhanced font 'Sans,16' linewidth 2
set output out
set encoding utf8
set datafile separator ','
set grid
set key box opaque spacing 1.3
set multiplot title 'affine_adaptive: work-precision (error versus cost)' noenhanced font ',18'
set logscale xy
set format x '10^{%L}'
set format y '10^{%L}'
set ylabel 'max_k ||q_k - q_{ref,k}||_∞ (rad)'
unset key
set tmargin at screen 0.91
set bmargin at screen 0.43
set xlabel 'right-hand-side evaluations'
set lmargin at screen 0.11
set rmargin at screen 0.97
plot 'work_precision.dat' index 0 using 2:3 with linespoints pt 4 ps 1.5 dt 1 lc rgb '#0072b2' title 'euler (closed_loop)' noenhanced, \
  'work_precision.dat' index 1 using 2:3 with linespoints pt 5 ps 1.5 dt 2 lc rgb '#0072b2' title 'euler (open_loop)' noenhanced, \
  'work_precision.dat' index 2 using 2:3 with linespoints pt 6 ps 1.5 dt 1 lc rgb '#d55e00' title 'semi_implicit_euler (closed_loop)' noenhanced, \
  'work_precision.dat' index 3 using 2:3 with linespoints pt 7 ps 1.5 dt 2 lc rgb '#d55e00' title 'semi_implicit_euler (open_loop)' noenhanced, \
  'work_precision.dat' index 4 using 2:3 with linespoints pt 8 ps 1.5 dt 1 lc rgb '#009e73' title 'rk4 (closed_loop)' noenhanced, \
  'work_precision.dat' index 5 using 2:3 with linespoints pt 9 ps 1.5 dt 2 lc rgb '#009e73' title 'rk4 (open_loop)' noenhanced, \
  'work_precision.dat' index 6 using 2:3 with linespoints pt 10 ps 1.5 dt 1 lc rgb '#cc79a7' title 'cvode_adams (closed_loop)' noenhanced, \
  'work_precision.dat' index 7 using 2:3 with linespoints pt 11 ps 1.5 dt 2 lc rgb '#cc79a7' title 'cvode_adams (open_loop)' noenhanced, \
  'work_precision.dat' index 8 using 2:3 with linespoints pt 12 ps 1.5 dt 1 lc rgb '#e69f00' title 'cvode_bdf (closed_loop)' noenhanced, \
  'work_precision.dat' index 9 using 2:3 with linespoints pt 13 ps 1.5 dt 2 lc rgb '#e69f00' title 'cvode_bdf (open_loop)' noenhanced, \
  'work_precision.dat' index 10 using 2:3 with linespoints pt 4 ps 1.5 dt 1 lc rgb '#56b4e9' title 'arkode_dormand_prince_7_4_5 (closed_loop)' noenhanced, \
  'work_precision.dat' index 11 using 2:3 with linespoints pt 5 ps 1.5 dt 2 lc rgb '#56b4e9' title 'arkode_dormand_prince_7_4_5 (open_loop)' noenhanced
set lmargin at screen 0.02
set rmargin at screen 0.98
set tmargin at screen 0.31
set bmargin at screen 0.01
unset border
unset tics
unset xlabel
unset ylabel
unset grid
unset logscale
set xrange [0:1]
set yrange [0:1]
set key center center horizontal maxcols 2 Left reverse font ',13'
plot NaN with linespoints pt 4 ps 1.5 dt 1 lc rgb '#0072b2' title 'euler (closed_loop)' noenhanced, \
  NaN with linespoints pt 5 ps 1.5 dt 2 lc rgb '#0072b2' title 'euler (open_loop)' noenhanced, \
  NaN with linespoints pt 6 ps 1.5 dt 1 lc rgb '#d55e00' title 'semi_implicit_euler (closed_loop)' noenhanced, \
  NaN with linespoints pt 7 ps 1.5 dt 2 lc rgb '#d55e00' title 'semi_implicit_euler (open_loop)' noenhanced, \
  NaN with linespoints pt 8 ps 1.5 dt 1 lc rgb '#009e73' title 'rk4 (closed_loop)' noenhanced, \
  NaN with linespoints pt 9 ps 1.5 dt 2 lc rgb '#009e73' title 'rk4 (open_loop)' noenhanced, \
  NaN with linespoints pt 10 ps 1.5 dt 1 lc rgb '#cc79a7' title 'cvode_adams (closed_loop)' noenhanced, \
  NaN with linespoints pt 11 ps 1.5 dt 2 lc rgb '#cc79a7' title 'cvode_adams (open_loop)' noenhanced, \
  NaN with linespoints pt 12 ps 1.5 dt 1 lc rgb '#e69f00' title 'cvode_bdf (closed_loop)' noenhanced, \
  NaN with linespoints pt 13 ps 1.5 dt 2 lc rgb '#e69f00' title 'cvode_bdf (open_loop)' noenhanced, \
  NaN with linespoints pt 4 ps 1.5 dt 1 lc rgb '#56b4e9' title 'arkode_dormand_prince_7_4_5 (closed_loop)' noenhanced, \
  NaN with linespoints pt 5 ps 1.5 dt 2 lc rgb '#56b4e9' title 'arkode_dormand_prince_7_4_5 (open_loop)' noenhanced
unset multiplot
unset output
