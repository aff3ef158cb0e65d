# distributions.png, drawn by `sgfpt plot`. Restyle freely and redraw with `gnuplot distributions.gp`
# in this directory (the data are read by relative path); `gnuplot -e "fmt='svg'" distributions.gp`
# or fmt='pdf' draws distributions.svg or distributions.pdf.
if (!exists("fmt")) fmt = 'png'
if (!exists("out")) out = 'distributions'.'.'.fmt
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
  set terminal svg size 1350,1231 enhanced font 'Sans,12' linewidth 1.5 background '#ffffff'
} else { if (fmt eq 'pdf') {
  set terminal pdfcairo size 18.75in,17.09722222222222in enhanced font 'Sans,12' linewidth 1.5
} else {
  set terminal pngcairo size 1350,1231 enhanced font 'Sans,12' linewidth 1.5
} }
set output out
set multiplot layout 3,3 margins 0.07,0.98,0.08204711616571893,0.9309504467912266 spacing 0.07,0.1 title 'distribution per block over its ok runs: box q25-q75 with the median, whiskers 5th-95th percentile, circles min and max' noenhanced font ',15'
set format xy '%g'
set tics font ',10'
set logscale y
set xrange [-0.6:1.6]
set xtics ('nonadaptive' 0, 'adaptive' 1) noenhanced rotate by 25 right
unset mxtics
set grid noxtics ytics
set title 'max_abs_error (rad)' noenhanced
set key at screen 0.5,0.01 center bottom horizontal box opaque noenhanced font ',12' samplen 2 width 1
set yrange [5.3082334829745906e-06:0.017963736416090902]
set ytics ('10^{-5}' 1e-05, '10^{-4}' 0.0001, '10^{-3}' 0.001, '10^{-2}' 0.01)
plot 'distributions.dat' index 0 using 3:7:6:10:9:(0.315) with candlesticks whiskerbars 0.5 fs solid 0.3 border lc rgb '#0072b2' lc rgb '#0072b2' notitle, \
  'distributions.dat' index 0 using 3:8:8:8:8:(0.315) with candlesticks lw 2.5 lc rgb '#0072b2' notitle, \
  'distributions.dat' index 0 using 3:5 with points pt 6 ps 0.6 lc rgb '#0072b2' notitle, \
  'distributions.dat' index 0 using 3:11 with points pt 6 ps 0.6 lc rgb '#0072b2' notitle, \
  'distributions.dat' index 1 using 3:7:6:10:9:(0.315) with candlesticks whiskerbars 0.5 fs solid 0.3 border lc rgb '#d55e00' lc rgb '#d55e00' notitle, \
  'distributions.dat' index 1 using 3:8:8:8:8:(0.315) with candlesticks lw 2.5 lc rgb '#d55e00' notitle, \
  'distributions.dat' index 1 using 3:5 with points pt 6 ps 0.6 lc rgb '#d55e00' notitle, \
  'distributions.dat' index 1 using 3:11 with points pt 6 ps 0.6 lc rgb '#d55e00' notitle, \
  keyentry with boxes fs solid 0.3 lc rgb '#0072b2' title 'joint 1' noenhanced, \
  keyentry with boxes fs solid 0.3 lc rgb '#d55e00' title 'joint 2' noenhanced
set title 'rms_error (rad)' noenhanced
unset key
set yrange [2.4731931902368515e-06:0.00985423037647991]
set ytics ('10^{-5}' 1e-05, '10^{-4}' 0.0001, '10^{-3}' 0.001)
plot 'distributions.dat' index 2 using 3:7:6:10:9:(0.315) with candlesticks whiskerbars 0.5 fs solid 0.3 border lc rgb '#0072b2' lc rgb '#0072b2' notitle, \
  'distributions.dat' index 2 using 3:8:8:8:8:(0.315) with candlesticks lw 2.5 lc rgb '#0072b2' notitle, \
  'distributions.dat' index 2 using 3:5 with points pt 6 ps 0.6 lc rgb '#0072b2' notitle, \
  'distributions.dat' index 2 using 3:11 with points pt 6 ps 0.6 lc rgb '#0072b2' notitle, \
  'distributions.dat' index 3 using 3:7:6:10:9:(0.315) with candlesticks whiskerbars 0.5 fs solid 0.3 border lc rgb '#d55e00' lc rgb '#d55e00' notitle, \
  'distributions.dat' index 3 using 3:8:8:8:8:(0.315) with candlesticks lw 2.5 lc rgb '#d55e00' notitle, \
  'distributions.dat' index 3 using 3:5 with points pt 6 ps 0.6 lc rgb '#d55e00' notitle, \
  'distributions.dat' index 3 using 3:11 with points pt 6 ps 0.6 lc rgb '#d55e00' notitle
set title 'iae (rad·s)' noenhanced
unset key
set yrange [9.963517001849874e-06:0.04052658482128683]
set ytics ('10^{-5}' 1e-05, '10^{-4}' 0.0001, '10^{-3}' 0.001, '10^{-2}' 0.01)
plot 'distributions.dat' index 4 using 3:7:6:10:9:(0.315) with candlesticks whiskerbars 0.5 fs solid 0.3 border lc rgb '#0072b2' lc rgb '#0072b2' notitle, \
  'distributions.dat' index 4 using 3:8:8:8:8:(0.315) with candlesticks lw 2.5 lc rgb '#0072b2' notitle, \
  'distributions.dat' index 4 using 3:5 with points pt 6 ps 0.6 lc rgb '#0072b2' notitle, \
  'distributions.dat' index 4 using 3:11 with points pt 6 ps 0.6 lc rgb '#0072b2' notitle, \
  'distributions.dat' index 5 using 3:7:6:10:9:(0.315) with candlesticks whiskerbars 0.5 fs solid 0.3 border lc rgb '#d55e00' lc rgb '#d55e00' notitle, \
  'distributions.dat' index 5 using 3:8:8:8:8:(0.315) with candlesticks lw 2.5 lc rgb '#d55e00' notitle, \
  'distributions.dat' index 5 using 3:5 with points pt 6 ps 0.6 lc rgb '#d55e00' notitle, \
  'distributions.dat' index 5 using 3:11 with points pt 6 ps 0.6 lc rgb '#d55e00' notitle
set title 'ise (rad²·s)' noenhanced
unset key
set yrange [3.05834227811696e-11:0.0004855292815636962]
set ytics ('10^{-10}' 1e-10, '10^{-9}' 1e-09, '10^{-8}' 1e-08, '10^{-7}' 1e-07, '10^{-6}' 1e-06, '10^{-5}' 1e-05, '10^{-4}' 0.0001)
plot 'distributions.dat' index 6 using 3:7:6:10:9:(0.315) with candlesticks whiskerbars 0.5 fs solid 0.3 border lc rgb '#0072b2' lc rgb '#0072b2' notitle, \
  'distributions.dat' index 6 using 3:8:8:8:8:(0.315) with candlesticks lw 2.5 lc rgb '#0072b2' notitle, \
  'distributions.dat' index 6 using 3:5 with points pt 6 ps 0.6 lc rgb '#0072b2' notitle, \
  'distributions.dat' index 6 using 3:11 with points pt 6 ps 0.6 lc rgb '#0072b2' notitle, \
  'distributions.dat' index 7 using 3:7:6:10:9:(0.315) with candlesticks whiskerbars 0.5 fs solid 0.3 border lc rgb '#d55e00' lc rgb '#d55e00' notitle, \
  'distributions.dat' index 7 using 3:8:8:8:8:(0.315) with candlesticks lw 2.5 lc rgb '#d55e00' notitle, \
  'distributions.dat' index 7 using 3:5 with points pt 6 ps 0.6 lc rgb '#d55e00' notitle, \
  'distributions.dat' index 7 using 3:11 with points pt 6 ps 0.6 lc rgb '#d55e00' notitle
set title 'effort ((N·m)²·s)' noenhanced
unset key
set yrange [0.05362753753262591:488.7766090543063]
set ytics ('0.1' 0.1, '1' 1, '10' 10, '100' 100)
plot 'distributions.dat' index 8 using 3:7:6:10:9:(0.315) with candlesticks whiskerbars 0.5 fs solid 0.3 border lc rgb '#0072b2' lc rgb '#0072b2' notitle, \
  'distributions.dat' index 8 using 3:8:8:8:8:(0.315) with candlesticks lw 2.5 lc rgb '#0072b2' notitle, \
  'distributions.dat' index 8 using 3:5 with points pt 6 ps 0.6 lc rgb '#0072b2' notitle, \
  'distributions.dat' index 8 using 3:11 with points pt 6 ps 0.6 lc rgb '#0072b2' notitle, \
  'distributions.dat' index 9 using 3:7:6:10:9:(0.315) with candlesticks whiskerbars 0.5 fs solid 0.3 border lc rgb '#d55e00' lc rgb '#d55e00' notitle, \
  'distributions.dat' index 9 using 3:8:8:8:8:(0.315) with candlesticks lw 2.5 lc rgb '#d55e00' notitle, \
  'distributions.dat' index 9 using 3:5 with points pt 6 ps 0.6 lc rgb '#d55e00' notitle, \
  'distributions.dat' index 9 using 3:11 with points pt 6 ps 0.6 lc rgb '#d55e00' notitle
set title 'max_abs_torque (N·m)' noenhanced
unset key
set yrange [0.16003091814362655:10.756922194974269]
set ytics ('0.3' 0.3, '1' 1, '3' 3, '10' 10)
plot 'distributions.dat' index 10 using 3:7:6:10:9:(0.315) with candlesticks whiskerbars 0.5 fs solid 0.3 border lc rgb '#0072b2' lc rgb '#0072b2' notitle, \
  'distributions.dat' index 10 using 3:8:8:8:8:(0.315) with candlesticks lw 2.5 lc rgb '#0072b2' notitle, \
  'distributions.dat' index 10 using 3:5 with points pt 6 ps 0.6 lc rgb '#0072b2' notitle, \
  'distributions.dat' index 10 using 3:11 with points pt 6 ps 0.6 lc rgb '#0072b2' notitle, \
  'distributions.dat' index 11 using 3:7:6:10:9:(0.315) with candlesticks whiskerbars 0.5 fs solid 0.3 border lc rgb '#d55e00' lc rgb '#d55e00' notitle, \
  'distributions.dat' index 11 using 3:8:8:8:8:(0.315) with candlesticks lw 2.5 lc rgb '#d55e00' notitle, \
  'distributions.dat' index 11 using 3:5 with points pt 6 ps 0.6 lc rgb '#d55e00' notitle, \
  'distributions.dat' index 11 using 3:11 with points pt 6 ps 0.6 lc rgb '#d55e00' notitle
set title 'torque_variation (N·m)' noenhanced
unset key
set yrange [0.5267009853380736:4.380099371634717]
set ytics ('0.7' 0.7, '1' 1, '2' 2, '3' 3)
plot 'distributions.dat' index 12 using 3:7:6:10:9:(0.315) with candlesticks whiskerbars 0.5 fs solid 0.3 border lc rgb '#0072b2' lc rgb '#0072b2' notitle, \
  'distributions.dat' index 12 using 3:8:8:8:8:(0.315) with candlesticks lw 2.5 lc rgb '#0072b2' notitle, \
  'distributions.dat' index 12 using 3:5 with points pt 6 ps 0.6 lc rgb '#0072b2' notitle, \
  'distributions.dat' index 12 using 3:11 with points pt 6 ps 0.6 lc rgb '#0072b2' notitle, \
  'distributions.dat' index 13 using 3:7:6:10:9:(0.315) with candlesticks whiskerbars 0.5 fs solid 0.3 border lc rgb '#d55e00' lc rgb '#d55e00' notitle, \
  'distributions.dat' index 13 using 3:8:8:8:8:(0.315) with candlesticks lw 2.5 lc rgb '#d55e00' notitle, \
  'distributions.dat' index 13 using 3:5 with points pt 6 ps 0.6 lc rgb '#d55e00' notitle, \
  'distributions.dat' index 13 using 3:11 with points pt 6 ps 0.6 lc rgb '#d55e00' notitle
unset multiplot
unset output
