# compare.png, drawn by `sgfpt plot`. Restyle freely and redraw with `gnuplot compare.gp`
# in this directory (the data are read by relative path); `gnuplot -e "fmt='svg'" compare.gp`
# or fmt='pdf' draws compare.svg or compare.pdf.
if (!exists("fmt")) fmt = 'png'
if (!exists("out")) out = 'compare'.'.'.fmt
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
if (fmt eq 'svg') {
  set terminal svg size 1500,1231 enhanced font 'Sans,12' linewidth 1.5 background '#ffffff'
} else { if (fmt eq 'pdf') {
  set terminal pdfcairo size 20.833333333333332in,17.09722222222222in enhanced font 'Sans,12' linewidth 1.5
} else {
  set terminal pngcairo size 1500,1231 enhanced font 'Sans,12' linewidth 1.5
} }
set output out
set multiplot layout 3,3 margins 0.07,0.98,0.08204711616571893,0.9309504467912266 spacing 0.07,0.1 title 'paired samples against nonadaptive (below the diagonal: the block is better)' noenhanced font ',15'
set format xy '%g'
set tics font ',10'
set logscale xy
set xlabel 'nonadaptive (baseline)' noenhanced font ',11'
set ylabel 'adaptive' noenhanced font ',11'
set title 'max_abs_error (rad)' noenhanced
set xrange [5.3082334829745906e-06:0.017963736416090902]
set yrange [5.3082334829745906e-06:0.017963736416090902]
set xtics ('10^{-5}' 1e-05, '10^{-4}' 0.0001, '10^{-3}' 0.001, '10^{-2}' 0.01)
set ytics ('10^{-5}' 1e-05, '10^{-4}' 0.0001, '10^{-3}' 0.001, '10^{-2}' 0.01)
set key at screen 0.5,0.01 center bottom horizontal box opaque noenhanced font ',12' samplen 2 width 1
plot x with lines dt 2 lc rgb '#000000' notitle, \
  'compare.dat' index 0 using 1:2 with points pt 7 ps 0.7 lc rgb '#0072b2' notitle, \
  'compare.dat' index 1 using 1:2 with points pt 5 ps 0.7 lc rgb '#d55e00' notitle, \
  keyentry with points pt 7 ps 1.2 lc rgb '#0072b2' title 'joint 1' noenhanced, \
  keyentry with points pt 5 ps 1.2 lc rgb '#d55e00' title 'joint 2' noenhanced, \
  keyentry with lines dt 2 lc rgb '#000000' title 'y = x (equal)'
set title 'rms_error (rad)' noenhanced
set xrange [2.4731931902368515e-06:0.00985423037647991]
set yrange [2.4731931902368515e-06:0.00985423037647991]
set xtics ('10^{-5}' 1e-05, '10^{-4}' 0.0001, '10^{-3}' 0.001)
set ytics ('10^{-5}' 1e-05, '10^{-4}' 0.0001, '10^{-3}' 0.001)
unset key
plot x with lines dt 2 lc rgb '#000000' notitle, \
  'compare.dat' index 2 using 1:2 with points pt 7 ps 0.7 lc rgb '#0072b2' notitle, \
  'compare.dat' index 3 using 1:2 with points pt 5 ps 0.7 lc rgb '#d55e00' notitle
set title 'iae (rad·s)' noenhanced
set xrange [9.963517001849874e-06:0.04052658482128683]
set yrange [9.963517001849874e-06:0.04052658482128683]
set xtics ('10^{-5}' 1e-05, '10^{-4}' 0.0001, '10^{-3}' 0.001, '10^{-2}' 0.01)
set ytics ('10^{-5}' 1e-05, '10^{-4}' 0.0001, '10^{-3}' 0.001, '10^{-2}' 0.01)
unset key
plot x with lines dt 2 lc rgb '#000000' notitle, \
  'compare.dat' index 4 using 1:2 with points pt 7 ps 0.7 lc rgb '#0072b2' notitle, \
  'compare.dat' index 5 using 1:2 with points pt 5 ps 0.7 lc rgb '#d55e00' notitle
set title 'ise (rad²·s)' noenhanced
set xrange [3.05834227811696e-11:0.0004855292815636962]
set yrange [3.05834227811696e-11:0.0004855292815636962]
set xtics ('10^{-10}' 1e-10, '10^{-9}' 1e-09, '10^{-8}' 1e-08, '10^{-7}' 1e-07, '10^{-6}' 1e-06, '10^{-5}' 1e-05, '10^{-4}' 0.0001)
set ytics ('10^{-10}' 1e-10, '10^{-9}' 1e-09, '10^{-8}' 1e-08, '10^{-7}' 1e-07, '10^{-6}' 1e-06, '10^{-5}' 1e-05, '10^{-4}' 0.0001)
unset key
plot x with lines dt 2 lc rgb '#000000' notitle, \
  'compare.dat' index 6 using 1:2 with points pt 7 ps 0.7 lc rgb '#0072b2' notitle, \
  'compare.dat' index 7 using 1:2 with points pt 5 ps 0.7 lc rgb '#d55e00' notitle
set title 'effort ((N·m)²·s)' noenhanced
set xrange [0.05362753753262591:488.7766090543063]
set yrange [0.05362753753262591:488.7766090543063]
set xtics ('0.1' 0.1, '1' 1, '10' 10, '100' 100)
set ytics ('0.1' 0.1, '1' 1, '10' 10, '100' 100)
unset key
plot x with lines dt 2 lc rgb '#000000' notitle, \
  'compare.dat' index 8 using 1:2 with points pt 7 ps 0.7 lc rgb '#0072b2' notitle, \
  'compare.dat' index 9 using 1:2 with points pt 5 ps 0.7 lc rgb '#d55e00' notitle
set title 'max_abs_torque (N·m)' noenhanced
set xrange [0.16003091814362655:10.756922194974269]
set yrange [0.16003091814362655:10.756922194974269]
set xtics ('0.3' 0.3, '1' 1, '3' 3, '10' 10)
set ytics ('0.3' 0.3, '1' 1, '3' 3, '10' 10)
unset key
plot x with lines dt 2 lc rgb '#000000' notitle, \
  'compare.dat' index 10 using 1:2 with points pt 7 ps 0.7 lc rgb '#0072b2' notitle, \
  'compare.dat' index 11 using 1:2 with points pt 5 ps 0.7 lc rgb '#d55e00' notitle
set title 'torque_variation (N·m)' noenhanced
set xrange [0.5047551109489872:4.57053847474927]
set yrange [0.5047551109489872:4.57053847474927]
set xtics ('0.7' 0.7, '1' 1, '2' 2, '3' 3)
set ytics ('0.7' 0.7, '1' 1, '2' 2, '3' 3)
unset key
plot x with lines dt 2 lc rgb '#000000' notitle, \
  'compare.dat' index 12 using 1:2 with points pt 7 ps 0.7 lc rgb '#0072b2' notitle, \
  'compare.dat' index 13 using 1:2 with points pt 5 ps 0.7 lc rgb '#d55e00' notitle
unset multiplot
unset output
