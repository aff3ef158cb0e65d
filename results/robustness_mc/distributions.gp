# distributions.png, drawn by `sgfpt plot`. Restyle freely and redraw with `gnuplot distributions.gp`
# in this directory (the data are read by relative path).
if (!exists("out")) out = 'distributions.png'
set terminal pngcairo size 1200,800 enhanced font 'Sans,16' linewidth 2
set output out
set encoding utf8
set datafile separator ','
set grid
set key box opaque spacing 1.3
set terminal pngcairo size 1350,1231 enhanced font 'Sans,12' linewidth 1.5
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
set autoscale y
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
set autoscale y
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
set autoscale y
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
set autoscale y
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
set autoscale y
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
set autoscale y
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
set autoscale y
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
