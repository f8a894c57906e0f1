set terminal pngcairo size 1500,800 font ',10' noenhanced
set output 'bench/results/stress.png'
set datafile separator ','
set multiplot layout 2,3 title 'fluid-bench stress: energy growth above its value once nothing does work (fail above 1%)'
set logscale x 2
set xrange [20:360]
set xtics (30, 60, 120, 240)
set xlabel 'frames per second (1/dt)'
set ylabel 'energy growth [%]'
set yrange [0:*]
set key top left
set grid
set title 'dam_break'
plot 1 with lines dt 2 lc rgb 'red' title '1% limit', 'bench/results/stress.csv' using (strcol(1) eq 'dam_break' && $3 == 0.5 ? $2 : 1/0):(100*$12) with linespoints pt 7 title 'stiffness x0.5', 'bench/results/stress.csv' using (strcol(1) eq 'dam_break' && $3 == 1 ? $2 : 1/0):(100*$12) with linespoints pt 7 title 'stiffness x1', 'bench/results/stress.csv' using (strcol(1) eq 'dam_break' && $3 == 4 ? $2 : 1/0):(100*$12) with linespoints pt 7 title 'stiffness x4'
set title 'heavy_crate'
plot 1 with lines dt 2 lc rgb 'red' title '1% limit', 'bench/results/stress.csv' using (strcol(1) eq 'heavy_crate' && $3 == 0.5 ? $2 : 1/0):(100*$12) with linespoints pt 7 title 'stiffness x0.5', 'bench/results/stress.csv' using (strcol(1) eq 'heavy_crate' && $3 == 1 ? $2 : 1/0):(100*$12) with linespoints pt 7 title 'stiffness x1', 'bench/results/stress.csv' using (strcol(1) eq 'heavy_crate' && $3 == 4 ? $2 : 1/0):(100*$12) with linespoints pt 7 title 'stiffness x4'
set title 'projectile'
plot 1 with lines dt 2 lc rgb 'red' title '1% limit', 'bench/results/stress.csv' using (strcol(1) eq 'projectile' && $3 == 0.5 ? $2 : 1/0):(100*$12) with linespoints pt 7 title 'stiffness x0.5', 'bench/results/stress.csv' using (strcol(1) eq 'projectile' && $3 == 1 ? $2 : 1/0):(100*$12) with linespoints pt 7 title 'stiffness x1', 'bench/results/stress.csv' using (strcol(1) eq 'projectile' && $3 == 4 ? $2 : 1/0):(100*$12) with linespoints pt 7 title 'stiffness x4'
set title 'jelly_squeeze'
plot 1 with lines dt 2 lc rgb 'red' title '1% limit', 'bench/results/stress.csv' using (strcol(1) eq 'jelly_squeeze' && $3 == 0.5 ? $2 : 1/0):(100*$12) with linespoints pt 7 title 'stiffness x0.5', 'bench/results/stress.csv' using (strcol(1) eq 'jelly_squeeze' && $3 == 1 ? $2 : 1/0):(100*$12) with linespoints pt 7 title 'stiffness x1', 'bench/results/stress.csv' using (strcol(1) eq 'jelly_squeeze' && $3 == 4 ? $2 : 1/0):(100*$12) with linespoints pt 7 title 'stiffness x4'
set title 'far_dam_break'
plot 1 with lines dt 2 lc rgb 'red' title '1% limit', 'bench/results/stress.csv' using (strcol(1) eq 'far_dam_break' && $3 == 0.5 ? $2 : 1/0):(100*$12) with linespoints pt 7 title 'stiffness x0.5', 'bench/results/stress.csv' using (strcol(1) eq 'far_dam_break' && $3 == 1 ? $2 : 1/0):(100*$12) with linespoints pt 7 title 'stiffness x1', 'bench/results/stress.csv' using (strcol(1) eq 'far_dam_break' && $3 == 4 ? $2 : 1/0):(100*$12) with linespoints pt 7 title 'stiffness x4'
set title 'spawn_overlap'
plot 1 with lines dt 2 lc rgb 'red' title '1% limit', 'bench/results/stress.csv' using (strcol(1) eq 'spawn_overlap' && $3 == 0.5 ? $2 : 1/0):(100*$12) with linespoints pt 7 title 'stiffness x0.5', 'bench/results/stress.csv' using (strcol(1) eq 'spawn_overlap' && $3 == 1 ? $2 : 1/0):(100*$12) with linespoints pt 7 title 'stiffness x1', 'bench/results/stress.csv' using (strcol(1) eq 'spawn_overlap' && $3 == 4 ? $2 : 1/0):(100*$12) with linespoints pt 7 title 'stiffness x4'
unset multiplot
