set terminal pngcairo size 1500,760 font 'DejaVu Sans,10'
set output 'docs/benchmarks/scaling.png'
set logscale xy
set format x '10^{%L}'
set format y '10^{%L}'
set grid
set key outside below center maxcols 3 font ',8' spacing 0.9
set xlabel 'mesh faces'
set ylabel 'ms (median)'
set multiplot layout 1,2
$far << EOD
14696 0.124428 0.000222 1.67987 0.349472 0.100813 0.276065 2.8326 42.0671 2.59006
19816 0.12522 0.000201 1.67759 0.328534 0.100159 0.279462 2.82547 NaN 2.79712
35176 0.138315 0.000211 1.67519 0.329991 0.100341 0.279141 2.83552 NaN 2.58208
96616 0.13759 0.00022 1.68862 0.387919 0.099659 0.309118 2.92264 NaN 2.72184
342376 0.150214 0.000201 2.09219 0.453133 0.10083 0.290733 3.39576 NaN 2.60583
1325416 0.152088 0.000222 3.71685 0.451457 0.101535 0.309779 5.07169 NaN 2.62064
EOD
set title 'bunny + far component, "GeoText" dynamic'
plot $far using 1:2 with linespoints lw 2 pt 7 title 'outline mapping (slope 0.046)', $far using 1:3 with linespoints lw 2 pt 7 title 'curve generation (slope 0.004)', $far using 1:4 with linespoints lw 2 pt 7 title 'text generation (slope 0.159)', $far using 1:5 with linespoints lw 2 pt 7 title 'self-intersection (slope 0.078)', $far using 1:6 with linespoints lw 2 pt 7 title 'collision (slope 0.002)', $far using 1:7 with linespoints lw 2 pt 7 title 'output copy (slope 0.024)', $far using 1:8 with linespoints lw 2 pt 7 title 'total (slope 0.119)', $far using 1:10 with linespoints lw 2 dt 3 pt 9 lc rgb 'dark-green' title 'total, no output (slope -0.004)', NaN notitle
$table << EOD
3072 0.06694 0.000214 2.16081 0.290092 0.063922 0.187498 2.96878 25.959 2.81948
14696 0.099949 0.000221 1.60453 0.310271 0.271846 0.28402 2.89494 42.0671 2.6399
268686 0.296406 0.00022 4.27707 0.759234 1.03804 0.693841 7.85395 312.227 6.72446
345928 0.21022 0.000229 3.13134 0.611044 0.854734 0.485925 6.27637 533.97 5.39579
1383712 0.455174 0.000261 9.07513 0.987428 1.8133 0.970123 15.8525 2753.22 11.9898
EOD
set title 'table models, "GeoText" static'
plot $table using 1:2 with linespoints lw 2 pt 7 title 'outline mapping (slope 0.306)', $table using 1:3 with linespoints lw 2 pt 7 title 'curve generation (slope 0.024)', $table using 1:4 with linespoints lw 2 pt 7 title 'text generation (slope 0.227)', $table using 1:5 with linespoints lw 2 pt 7 title 'self-intersection (slope 0.210)', $table using 1:6 with linespoints lw 2 pt 7 title 'collision (slope 0.520)', $table using 1:7 with linespoints lw 2 pt 7 title 'output copy (slope 0.257)', $table using 1:8 with linespoints lw 2 pt 7 title 'total (slope 0.266)', $table using 1:10 with linespoints lw 2 dt 3 pt 9 lc rgb 'dark-green' title 'total, no output (slope 0.235)', $table using 1:9 with linespoints lw 2 dt 2 pt 5 lc rgb 'black' title 'Boolean baseline total (slope 0.743)'
unset multiplot
