# work_precision.png, drawn by `sgfpt plot`. Restyle freely and redraw with `gnuplot work_precision.gp`
# in this directory (the data are read by relative path); `gnuplot -e "fmt='svg'" work_precision.gp`
# or fmt='pdf' draws work_precision.svg or work_precision.pdf.
if (!exists("fmt")) fmt = 'png'
if (!exists("out")) out = 'work_precision'.'.'.fmt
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
set multiplot title 'fully_soft_adaptive: work-precision (error versus cost)' noenhanced font ',18'
set logscale xy
set format x '10^{%L}'
set format y '10^{%L}'
set ylabel 'max_k ||q_k - q_{ref,k}||_∞ (rad)'
unset key
set tmargin at screen 0.91
set bmargin at screen 0.21000000000000002
set label 1 'reference accuracy (closed_loop): 7.1e-06' at graph 0.02, first 7.088448879581655e-06 offset 0,0.6 font ',11' tc rgb '#000000' noenhanced
set label 2 'reference accuracy (open_loop): 7.6e-12' at graph 0.02, first 7.565031934220201e-12 offset 0,0.6 font ',11' tc rgb '#000000' noenhanced
set xlabel 'right-hand-side evaluations'
set lmargin at screen 0.11
set rmargin at screen 0.97
set label 3 'order 1' at 40000000, 8.482923932703751e-07 offset 0.5,-0.3 font ',12' tc rgb '#000000'
set label 4 'order 4' at 1484468.649951827, 6.987493916810193e-12 offset 0.5,-0.3 font ',12' tc rgb '#000000'
plot 'work_precision.dat' index 0 using 2:3 with linespoints pt 4 ps 1.5 dt 1 lc rgb '#0072b2' title 'euler (closed_loop)' noenhanced, \
  'work_precision.dat' index 1 using 2:3 with linespoints pt 5 ps 1.5 dt 4 lc rgb '#0072b2' title 'euler (open_loop)' noenhanced, \
  'work_precision.dat' index 2 using 2:3 with linespoints pt 6 ps 1.5 dt 1 lc rgb '#d55e00' title 'semi_implicit_euler (closed_loop)' noenhanced, \
  'work_precision.dat' index 3 using 2:3 with linespoints pt 7 ps 1.5 dt 4 lc rgb '#d55e00' title 'semi_implicit_euler (open_loop)' noenhanced, \
  'work_precision.dat' index 4 using 2:3 with linespoints pt 8 ps 1.5 dt 1 lc rgb '#009e73' title 'rk4 (closed_loop)' noenhanced, \
  'work_precision.dat' index 5 using 2:3 with linespoints pt 9 ps 1.5 dt 4 lc rgb '#009e73' title 'rk4 (open_loop)' noenhanced, \
  'work_precision.dat' index 6 using 2:3 with linespoints pt 10 ps 1.5 dt 1 lc rgb '#cc79a7' title 'cvode_adams (closed_loop)' noenhanced, \
  'work_precision.dat' index 7 using 2:3 with linespoints pt 11 ps 1.5 dt 4 lc rgb '#cc79a7' title 'cvode_adams (open_loop)' noenhanced, \
  'work_precision.dat' index 8 using 2:3 with linespoints pt 12 ps 1.5 dt 1 lc rgb '#e69f00' title 'cvode_bdf (closed_loop)' noenhanced, \
  'work_precision.dat' index 9 using 2:3 with linespoints pt 13 ps 1.5 dt 4 lc rgb '#e69f00' title 'cvode_bdf (open_loop)' noenhanced, \
  'work_precision.dat' index 10 using 2:3 with linespoints pt 4 ps 1.5 dt 1 lc rgb '#56b4e9' title 'arkode_dormand_prince_7_4_5 (closed_loop)' noenhanced, \
  'work_precision.dat' index 11 using 2:3 with linespoints pt 5 ps 1.5 dt 4 lc rgb '#56b4e9' title 'arkode_dormand_prince_7_4_5 (open_loop)' noenhanced, \
  'work_precision.dat' index 12 using 2:3 with lines dt 2 lw 1.5 lc rgb '#000000' notitle, \
  'work_precision.dat' index 13 using 2:3 with lines dt 2 lw 1.5 lc rgb '#000000' notitle, \
  7.088448879581655e-06 with lines dt 3 lw 1.5 lc rgb '#000000' notitle, \
  7.565031934220201e-12 with lines dt 3 lw 1.5 lc rgb '#000000' notitle
unset label
set lmargin at screen 0.02
set rmargin at screen 0.98
set tmargin at screen 0.11
set bmargin at screen 0.005
unset border
unset tics
unset xlabel
unset ylabel
unset grid
unset logscale
set xrange [0:1]
set yrange [0:1]
set key center center horizontal maxcols 4 Left reverse font ',12' samplen 3
plot NaN with linespoints pt 4 ps 1.5 lc rgb '#0072b2' title 'euler' noenhanced, \
  NaN with linespoints pt 6 ps 1.5 lc rgb '#d55e00' title 'semi_implicit_euler' noenhanced, \
  NaN with linespoints pt 8 ps 1.5 lc rgb '#009e73' title 'rk4' noenhanced, \
  NaN with linespoints pt 10 ps 1.5 lc rgb '#cc79a7' title 'cvode_adams' noenhanced, \
  NaN with linespoints pt 12 ps 1.5 lc rgb '#e69f00' title 'cvode_bdf' noenhanced, \
  NaN with linespoints pt 4 ps 1.5 lc rgb '#56b4e9' title 'arkode_dormand_prince_7_4_5' noenhanced, \
  NaN with lines dt 1 lc rgb '#000000' title 'closed_loop' noenhanced, \
  NaN with lines dt 4 lc rgb '#000000' title 'open_loop' noenhanced
unset multiplot
unset output
