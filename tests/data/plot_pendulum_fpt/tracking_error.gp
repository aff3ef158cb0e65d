# tracking_error.png, drawn by `sgfpt plot`. Restyle freely and redraw with `gnuplot tracking_error.gp`
# in this directory (the data are read by relative path); `gnuplot -e "fmt='svg'" tracking_error.gp`
# or fmt='pdf' draws tracking_error.svg or tracking_error.pdf.
if (!exists("fmt")) fmt = 'png'
if (!exists("out")) out = 'tracking_error'.'.'.fmt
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
set title 'affine_adaptive: tracking error |q^N - q| (log scale)' noenhanced
set xrange [0:0.499]
emax = 0; emin = 1e300
stats [*:*][*:*] 'series.csv' using (v = abs(column('q1_nom')-column('q1')), emax = (v > emax ? v : emax), emin = (v > 0 && v < emin ? v : emin), 0) nooutput
stats [*:*][*:*] 'series.csv' using (v = abs(column('q2_nom')-column('q2')), emax = (v > emax ? v : emax), emin = (v > 0 && v < emin ? v : emin), 0) nooutput
ek = emax > 0 ? floor(log10(emax)/3.0) : 0
ek = ek < -4 ? -4 : (ek > 0 ? 0 : ek)
escale = 10.0**(-3*ek); eunit = word('prad nrad µrad mrad rad', 5 + ek)
elo = emin < 1e300 ? (emin > 1e-12 ? emin : 1e-12) : 1e-12
elo = 10.0**floor(log10(elo))
ehi = emax > elo ? 10.0**ceil(log10(emax)) : 10*elo
if (ehi <= elo) { ehi = 10*elo }
estep = 10.0**ceil(log10(ehi/elo)/5.0)
set logscale y
set yrange [elo:ehi]
set ytics elo, estep
set format y '10^{%L}'
set xlabel 't (s)'
set ylabel '|e_j| = |q_j^N - q_j| (rad)'
set key top right
set arrow 1 from 0.1, graph 0 to 0.1, graph 1 nohead dt 3 lw 1.5 lc rgb '#000000'
set label 1 'metrics from t = 0.1 s' at 0.1, graph 0.95 offset 0.5,0 left tc rgb '#000000'
plot 'series.csv' using 't':(abs(column('q1_nom')-column('q1'))) with lines  lc rgb '#0072b2' title '|e_1|', \
  '' using 't':(abs(column('q2_nom')-column('q2'))) with lines  lc rgb '#d55e00' title '|e_2|'
unset output
