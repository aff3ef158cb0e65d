# pendulum: sensor delay, no noise; data delay_rms_error.dat (index 2*(law*2 + joint) lines, +1 diverged)
set terminal pngcairo size 1360,480 font 'DejaVu Sans,10'
set output 'delay_rms_error.png'
set multiplot layout 1,2 title 'pendulum: sensor delay, no noise' noenhanced
set logscale y
set yrange [1e-07:0.3]
set format y '10^{%T}'
set xlabel 'delay d [control cycles of 1 ms]' noenhanced
set ylabel 'rms e [rad]'
set grid
set key outside right top vertical font ',9'
set xrange [-0.5:10.5]
set xtics ('0' 0, '1' 1, '2' 2, '3' 3, '5' 5, '10' 10)
set arrow from graph 0, first 0.0555556 to graph 1, first 0.0555556 nohead dt 3 lc rgb '#777777'
set label 'diverged' at graph 0.99, first 0.16 right tc rgb '#555555'
set title 'joint 1'
plot 'delay_rms_error.dat' index 0 using 1:2:3:4 with yerrorlines lc rgb '#E69F00' dt 1 pt 5 lw 1.5 title 'fpt_none' noenhanced, \
     'delay_rms_error.dat' index 4 using 1:2:3:4 with yerrorlines lc rgb '#009E73' dt 2 pt 9 lw 1.5 title 'fpt_sgfpt' noenhanced, \
     'delay_rms_error.dat' index 8 using 1:2:3:4 with yerrorlines lc rgb '#0072B2' dt 1 pt 4 lw 1.5 title 'fpt_sgfpt_tuner' noenhanced, \
     'delay_rms_error.dat' index 12 using 1:2:3:4 with yerrorlines lc rgb '#D55E00' dt 4 pt 7 lw 1.5 title 'slotine_li' noenhanced, \
     'delay_rms_error.dat' index 13 using 1:2 with points lc rgb '#D55E00' pt 2 ps 1.5 lw 2 notitle, \
     'delay_rms_error.dat' index 16 using 1:2:3:4 with yerrorlines lc rgb '#CC79A7' dt 5 pt 13 lw 1.5 title 'sliding_mode' noenhanced, \
     'delay_rms_error.dat' index 20 using 1:2 with lines lc rgb '#000000' dt 3 lw 1.5 title 'd T max|dq_N| / sqrt 2' noenhanced
set title 'joint 2'
plot 'delay_rms_error.dat' index 2 using 1:2:3:4 with yerrorlines lc rgb '#E69F00' dt 1 pt 5 lw 1.5 title 'fpt_none' noenhanced, \
     'delay_rms_error.dat' index 6 using 1:2:3:4 with yerrorlines lc rgb '#009E73' dt 2 pt 9 lw 1.5 title 'fpt_sgfpt' noenhanced, \
     'delay_rms_error.dat' index 10 using 1:2:3:4 with yerrorlines lc rgb '#0072B2' dt 1 pt 4 lw 1.5 title 'fpt_sgfpt_tuner' noenhanced, \
     'delay_rms_error.dat' index 14 using 1:2:3:4 with yerrorlines lc rgb '#D55E00' dt 4 pt 7 lw 1.5 title 'slotine_li' noenhanced, \
     'delay_rms_error.dat' index 15 using 1:2 with points lc rgb '#D55E00' pt 2 ps 1.5 lw 2 notitle, \
     'delay_rms_error.dat' index 18 using 1:2:3:4 with yerrorlines lc rgb '#CC79A7' dt 5 pt 13 lw 1.5 title 'sliding_mode' noenhanced, \
     'delay_rms_error.dat' index 21 using 1:2 with lines lc rgb '#000000' dt 3 lw 1.5 title 'd T max|dq_N| / sqrt 2' noenhanced
unset multiplot
