set terminal pngcairo size 1200,450 font ',10' noenhanced
set output 'bench/results/soak.png'
set datafile separator ','
set multiplot layout 1,2 title 'fluid-bench soak: soak_tank'
set grid
set xlabel 'simulated time [s]'
set ylabel 'J per metre of depth'
plot 'bench/results/soak.csv' using 2:3 with lines title 'mechanical energy', '' using 2:4 with lines title 'kinetic'
set ylabel 'MB'
plot 'bench/results/soak.csv' using 2:($5/1e6) with lines title 'heap in use'
unset multiplot
