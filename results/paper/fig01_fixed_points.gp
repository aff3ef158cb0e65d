# fig01_fixed_points.png, drawn by `sgfpt plot`. Restyle freely and redraw with `gnuplot fig01_fixed_points.gp`
# in this directory (the data are read by relative path); `gnuplot -e "fmt='svg'" fig01_fixed_points.gp`
# or fmt='pdf' draws fig01_fixed_points.svg or fig01_fixed_points.pdf.
if (!exists("fmt")) fmt = 'png'
if (!exists("out")) out = 'fig01_fixed_points'.'.'.fmt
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
# Fig. 1 of the paper
set label 10 'Fixed points of F(x) = atanh(tanh(x) - K) + D, K = 0.5, D = 0.6 (tanh_generated)' at screen 0.5, screen 0.955 center noenhanced font ',17'
set xlabel 'x (dimensionless)'
set ylabel 'F(x) (dimensionless)'
set lmargin at screen 0.09
set rmargin at screen 0.97
set tmargin at screen 0.90
set bmargin at screen 0.12
set key inside bottom right Left reverse opaque box
set xrange [-0.4130913716914226:1.0130913716914223]
set yrange [-0.8786505199258912:1.0681906500880431]
plot 'fig01_fixed_points.dat' using 1:2 with lines lw 2.5 lc rgb '#0072b2' title 'F(x)', \
  'fig01_fixed_points.dat' using 1:1 with lines dt 2 lc rgb '#000000' title 'identity y = x', \
  'fig01_fixed_points_points.dat' every ::0::0 using 1:1 with points pt 6 ps 3 lc rgb '#000000' title 'repelling: x* = -0.1131, F'' = 1.580', \
  'fig01_fixed_points_points.dat' every ::1::1 using 1:1 with points pt 7 ps 3 lc rgb '#d55e00' title 'contractive: x* = 0.7131, F'' = 0.633'
unset output
