# compare.png, drawn by `sgfpt plot`. Restyle freely and redraw with `gnuplot compare.gp`
# in this directory (the data are read by relative path).
if (!exists("out")) out = 'compare.png'
set terminal pngcairo size 1200,800 enhanced font 'Sans,16' linewidth 2
set output out
set encoding utf8
set datafile separator ','
set grid
set key box opaque spacing 1.3
set title 'paired samples: each block against nonadaptive (below the diagonal: the block is better)' noenhanced
set logscale xy
set format x '10^{%L}'
set format y '10^{%L}'
set key top left
set xlabel 'nonadaptive (baseline)' noenhanced
set ylabel 'block' noenhanced
plot 'compare.dat' index 0 using 1:2 with points pt 7 ps 0.8 lc rgb '#0072b2' title 'adaptive max_abs_error_1' noenhanced, \
  'compare.dat' index 1 using 1:2 with points pt 7 ps 0.8 lc rgb '#d55e00' title 'adaptive max_abs_error_2' noenhanced, \
  'compare.dat' index 2 using 1:2 with points pt 7 ps 0.8 lc rgb '#009e73' title 'adaptive rms_error_1' noenhanced, \
  'compare.dat' index 3 using 1:2 with points pt 7 ps 0.8 lc rgb '#cc79a7' title 'adaptive rms_error_2' noenhanced, \
  'compare.dat' index 4 using 1:2 with points pt 7 ps 0.8 lc rgb '#e69f00' title 'adaptive iae_1' noenhanced, \
  'compare.dat' index 5 using 1:2 with points pt 7 ps 0.8 lc rgb '#56b4e9' title 'adaptive iae_2' noenhanced, \
  'compare.dat' index 6 using 1:2 with points pt 7 ps 0.8 lc rgb '#0072b2' title 'adaptive ise_1' noenhanced, \
  'compare.dat' index 7 using 1:2 with points pt 7 ps 0.8 lc rgb '#d55e00' title 'adaptive ise_2' noenhanced, \
  'compare.dat' index 8 using 1:2 with points pt 7 ps 0.8 lc rgb '#009e73' title 'adaptive effort_1' noenhanced, \
  'compare.dat' index 9 using 1:2 with points pt 7 ps 0.8 lc rgb '#cc79a7' title 'adaptive effort_2' noenhanced, \
  'compare.dat' index 10 using 1:2 with points pt 7 ps 0.8 lc rgb '#e69f00' title 'adaptive max_abs_torque_1' noenhanced, \
  'compare.dat' index 11 using 1:2 with points pt 7 ps 0.8 lc rgb '#56b4e9' title 'adaptive max_abs_torque_2' noenhanced, \
  'compare.dat' index 12 using 1:2 with points pt 7 ps 0.8 lc rgb '#0072b2' title 'adaptive torque_variation_1' noenhanced, \
  'compare.dat' index 13 using 1:2 with points pt 7 ps 0.8 lc rgb '#d55e00' title 'adaptive torque_variation_2' noenhanced, \
  x with lines dt 2 lc rgb '#000000' title 'equal'
unset output
