# pendulum: sensor noise, median over 20 seeds (95 % CI); data noise_max_abs_error.dat (index 2*(law*2 + joint) lines, +1 diverged)
set terminal pngcairo size 1360,480 font 'DejaVu Sans,10'
set output 'noise_max_abs_error.png'
set multiplot layout 1,2 title 'pendulum: sensor noise, median over 20 seeds (95 % CI)' noenhanced
set logscale y
set yrange [1e-06:3]
set format y '10^{%T}'
set xlabel 'sigma_q [rad]  (sigma_dq = 16 sigma_q/s, sigma_ddq = 1400 sigma_q/s^2)' noenhanced
set ylabel 'max |e| [rad]'
set grid
set key outside right top vertical font ',9'
set logscale x
set xrange [1.5e-06:0.002]
set xtics ('0' 3e-06, '1e-5' 1e-05, '3e-5' 3e-05, '1e-4' 0.0001, '3e-4' 0.0003, '1e-3' 0.001)
set arrow from graph 0, first 0.555556 to graph 1, first 0.555556 nohead dt 3 lc rgb '#777777'
set label 'diverged' at graph 0.99, first 1.6 right tc rgb '#555555'
set title 'joint 1'
plot 'noise_max_abs_error.dat' index 0 using 1:2:3:4 with yerrorlines lc rgb '#E69F00' dt 1 pt 5 lw 1.5 title 'fpt_none' noenhanced, \
     'noise_max_abs_error.dat' index 4 using 1:2:3:4 with yerrorlines lc rgb '#009E73' dt 2 pt 9 lw 1.5 title 'fpt_sgfpt' noenhanced, \
     'noise_max_abs_error.dat' index 8 using 1:2:3:4 with yerrorlines lc rgb '#0072B2' dt 1 pt 4 lw 1.5 title 'fpt_sgfpt_tuner' noenhanced, \
     'noise_max_abs_error.dat' index 12 using 1:2:3:4 with yerrorlines lc rgb '#D55E00' dt 4 pt 7 lw 1.5 title 'slotine_li' noenhanced, \
     'noise_max_abs_error.dat' index 16 using 1:2:3:4 with yerrorlines lc rgb '#CC79A7' dt 5 pt 13 lw 1.5 title 'sliding_mode' noenhanced
set title 'joint 2'
plot 'noise_max_abs_error.dat' index 2 using 1:2:3:4 with yerrorlines lc rgb '#E69F00' dt 1 pt 5 lw 1.5 title 'fpt_none' noenhanced, \
     'noise_max_abs_error.dat' index 6 using 1:2:3:4 with yerrorlines lc rgb '#009E73' dt 2 pt 9 lw 1.5 title 'fpt_sgfpt' noenhanced, \
     'noise_max_abs_error.dat' index 10 using 1:2:3:4 with yerrorlines lc rgb '#0072B2' dt 1 pt 4 lw 1.5 title 'fpt_sgfpt_tuner' noenhanced, \
     'noise_max_abs_error.dat' index 14 using 1:2:3:4 with yerrorlines lc rgb '#D55E00' dt 4 pt 7 lw 1.5 title 'slotine_li' noenhanced, \
     'noise_max_abs_error.dat' index 18 using 1:2:3:4 with yerrorlines lc rgb '#CC79A7' dt 5 pt 13 lw 1.5 title 'sliding_mode' noenhanced
unset multiplot
