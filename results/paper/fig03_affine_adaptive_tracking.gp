# fig03_affine_adaptive_tracking.png, drawn by `sgfpt plot`. Restyle freely and redraw with `gnuplot fig03_affine_adaptive_tracking.gp`
# in this directory (the data are read by relative path); `gnuplot -e "fmt='svg'" fig03_affine_adaptive_tracking.gp`
# or fmt='pdf' draws fig03_affine_adaptive_tracking.svg or fig03_affine_adaptive_tracking.pdf.
if (!exists("fmt")) fmt = 'png'
if (!exists("out")) out = 'fig03_affine_adaptive_tracking'.'.'.fmt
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
set multiplot layout 3,1 title 'Fig. 3, affine_adaptive: trajectory tracking' noenhanced font ',17'
set lmargin at screen 0.12
set rmargin at screen 0.76
set key at screen 0.78, graph 1 left top Left reverse
set xrange [0:9.999]
emax = 0; emin = 1e300
stats [*:*][*:*] 'data/affine_adaptive.csv' using (v = abs(column('q1_nom')-column('q1')), emax = (v > emax ? v : emax), emin = (v > 0 && v < emin ? v : emin), 0) nooutput
stats [*:*][*:*] 'data/affine_adaptive.csv' using (v = abs(column('q2_nom')-column('q2')), emax = (v > emax ? v : emax), emin = (v > 0 && v < emin ? v : emin), 0) nooutput
ek = emax > 0 ? floor(log10(emax)/3.0) : 0
ek = ek < -4 ? -4 : (ek > 0 ? 0 : ek)
escale = 10.0**(-3*ek); eunit = word('prad nrad µrad mrad rad', 5 + ek)
elo = emin < 1e300 ? (emin > 1e-12 ? emin : 1e-12) : 1e-12
elo = 10.0**floor(log10(elo))
ehi = emax > elo ? 10.0**ceil(log10(emax)) : 10*elo
if (ehi <= elo) { ehi = 10*elo }
estep = 10.0**ceil(log10(ehi/elo)/5.0)
set ylabel 'q_j (rad)'
set format x ''
plot 'data/affine_adaptive.csv' using 't':'q1_nom' with lines lw 3.5 dt 2 lc rgb '#56b4e9' title 'q_1^N nominal', \
  '' using 't':'q1' with lines  lc rgb '#0072b2' title 'q_1 realized', \
  '' using 't':'q2_nom' with lines lw 3.5 dt 2 lc rgb '#e69f00' title 'q_2^N nominal', \
  '' using 't':'q2' with lines  lc rgb '#d55e00' title 'q_2 realized'
set ylabel sprintf('e_j = q_j^N - q_j (%s)', eunit)
set format y '% g'
plot 'data/affine_adaptive.csv' using 't':(escale*(column('q1_nom')-column('q1'))) with lines  lc rgb '#0072b2' title 'e_1', \
  '' using 't':(escale*(column('q2_nom')-column('q2'))) with lines  lc rgb '#d55e00' title 'e_2'
set format x '% g'
set xlabel 't (s)'
set ylabel '|e_j| (rad)'
set logscale y
set yrange [elo:ehi]
set ytics elo, estep
set format y '10^{%L}'
set arrow 1 from 5, graph 0 to 5, graph 1 nohead dt 3 lw 1.5 lc rgb '#000000'
set label 1 'metrics from t = 5 s' at 5, graph 0.95 offset 0.5,0 left tc rgb '#000000'
plot 'data/affine_adaptive.csv' using 't':(abs(column('q1_nom')-column('q1'))) with lines  lc rgb '#0072b2' title '|e_1|', \
  '' using 't':(abs(column('q2_nom')-column('q2'))) with lines  lc rgb '#d55e00' title '|e_2|'
unset multiplot
unset output
