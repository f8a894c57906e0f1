set terminal pngcairo size 1200,500 font ',10' noenhanced
set output 'bench/results/scaling.png'
set datafile separator ','
set multiplot layout 1,2 title 'fluid-bench scaling (filled: 1 thread, open: 2 threads)'
set logscale xy
set grid
set key top left
set xlabel 'particles'
set title 'adaptive substeps: cost of a 1/60 s frame'
set ylabel 'ms per step'
plot 'bench/results/scaling.csv' using (strcol(1) eq 'dam_break' && $3 == 0 && $4 == 1 ? $5 : 1/0):6 with linespoints pt 7 lc 1 title 'dam_break', \
     '' using (strcol(1) eq 'floating_crates' && $3 == 0 && $4 == 1 ? $5 : 1/0):6 with linespoints pt 5 lc 2 title 'floating_crates, 20 crates', \
     '' using (strcol(1) eq 'dam_break' && $3 == 0 && $4 == 2 ? $5 : 1/0):6 with linespoints pt 6 lc 1 notitle, \
     '' using (strcol(1) eq 'floating_crates' && $3 == 0 && $4 == 2 ? $5 : 1/0):6 with linespoints pt 4 lc 2 notitle
set title 'fixed substeps: cost of one substep'
set ylabel 'ms per substep'
plot 'bench/results/scaling.csv' using (strcol(1) eq 'dam_break' && $3 > 0 && $4 == 1 ? $5 : 1/0):8 with linespoints pt 7 lc 1 title 'dam_break', \
     '' using (strcol(1) eq 'floating_crates' && $3 > 0 && $4 == 1 ? $5 : 1/0):8 with linespoints pt 5 lc 2 title 'floating_crates, 20 crates', \
     '' using (strcol(1) eq 'dam_break' && $3 > 0 && $4 == 2 ? $5 : 1/0):8 with linespoints pt 6 lc 1 notitle, \
     '' using (strcol(1) eq 'floating_crates' && $3 > 0 && $4 == 2 ? $5 : 1/0):8 with linespoints pt 4 lc 2 notitle, \
     [5000:100000] x * 1e-4 with lines dt 2 lc rgb 'gray' title 'linear (slope 1)'
unset multiplot
