# fig06_fuzzy_sin_cos.png, drawn by `sgfpt plot`. Restyle freely and redraw with `gnuplot fig06_fuzzy_sin_cos.gp`
# in this directory (the data are read by relative path); `gnuplot -e "fmt='svg'" fig06_fuzzy_sin_cos.gp`
# or fmt='pdf' draws fig06_fuzzy_sin_cos.svg or fig06_fuzzy_sin_cos.pdf.
if (!exists("fmt")) fmt = 'png'
if (!exists("out")) out = 'fig06_fuzzy_sin_cos'.'.'.fmt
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
# Fig. 6 of the paper
set label 10 'sin(x), μs(x), cos(x), μc(x): 9 triangle rules on [-3.14, 3.14]' at screen 0.5, screen 0.955 center noenhanced font ',17'
set xlabel 'x (rad)'
set ylabel 'function value (dimensionless)'
set key outside right top
set rmargin at screen 0.74
set tmargin at screen 0.90
set xrange [-3.141592653589793:3.141592653589793]
set yrange [-1.15:1.15]
plot 'fig06_fuzzy_sin_cos.dat' using 1:2 with lines lw 3 lc rgb '#000000' title 'sin(x)', \
  'fig06_fuzzy_sin_cos.dat' using 1:3 with lines lw 1.5 lc rgb '#0072b2' title 'μ_s(x)', \
  'fig06_fuzzy_sin_cos_nodes.dat' index 0 using 1:2 with points pt 7 ps 1.2 lc rgb '#0072b2' title 'μ_s rule nodes', \
  'fig06_fuzzy_sin_cos.dat' using 1:4 with lines lw 3 dt 2 lc rgb '#009e73' title 'cos(x)', \
  'fig06_fuzzy_sin_cos.dat' using 1:5 with lines lw 1.5 lc rgb '#d55e00' title 'μ_c(x)', \
  'fig06_fuzzy_sin_cos_nodes.dat' index 1 using 1:2 with points pt 5 ps 1.2 lc rgb '#d55e00' title 'μ_c rule nodes'
unset output
