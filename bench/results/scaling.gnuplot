set terminal pngcairo size 1200,500 font ',10' noenhanced
set output 'bench/results/scaling.png'
set datafile separator ','
set multiplot layout 1,2 title 'fluid-bench scaling (one thread)'
set logscale xy
set grid
set key top left
set xlabel 'particles'
set title 'adaptive substeps: cost of a 1/60 s frame'
set ylabel 'ms per step'
plot 'bench/results/scaling.csv' using (strcol(1) eq 'dam_break' && $3 == 0 ? $4 : 1/0):5 with linespoints pt 7 title 'dam_break', \
     '' using (strcol(1) eq 'floating_crates' && $3 == 0 ? $4 : 1/0):5 with linespoints pt 5 title 'floating_crates, 20 crates'
set title 'fixed substeps: cost of one substep'
set ylabel 'ms per substep'
plot 'bench/results/scaling.csv' using (strcol(1) eq 'dam_break' && $3 > 0 ? $4 : 1/0):7 with linespoints pt 7 title 'dam_break', \
     '' using (strcol(1) eq 'floating_crates' && $3 > 0 ? $4 : 1/0):7 with linespoints pt 5 title 'floating_crates, 20 crates', \
     [5000:100000] x * 1e-4 with lines dt 2 lc rgb 'gray' title 'linear (slope 1)'
unset multiplot
