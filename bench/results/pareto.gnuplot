set terminal pngcairo size 1500,900 font ',10' noenhanced
set output 'bench/results/pareto.png'
set datafile separator ','
set multiplot layout 2,3 title 'fluid-bench pareto: error against cost (ms of wall time per simulated second, one thread)'
set logscale xy
set grid
set key top right
set xlabel 'ms per simulated second'
set title 'compressibility: pool_at_rest, 20k'
set ylabel 'mean density error'
plot 'bench/results/pareto.csv' using 9:7 with points pt 7 title 'sweep point', '' using ($20 == 1 ? $9 : 1/0):7 with points pt 6 ps 2 lc rgb 'red' title 'Pareto front', '' using 9:7:1 with labels offset 0,1 font ',7' notitle
set title 'dam-break front, 10k, T <= 3'
set ylabel 'max relative deviation'
plot 'bench/results/pareto.csv' using 12:10 with points pt 7 title 'vs Koshizuka & Oka 1996', '' using 12:11 with points pt 5 title 'vs converged reference run'
set title 'buoyancy: floating_crates, 10k'
set ylabel 'max Archimedes error'
plot 'bench/results/pareto.csv' using 14:13 with points pt 7 notitle
set title 'elasticity: jelly_drop, 3k'
set ylabel 'max shape recovery error'
plot 'bench/results/pareto.csv' using 16:15 with points pt 7 notitle
set title 'momentum: zero_gravity, 3k'
set ylabel 'max momentum drift'
plot 'bench/results/pareto.csv' using 18:17 with points pt 7 notitle
unset multiplot
