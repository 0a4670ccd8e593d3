set terminal pngcairo size 1500,640 font 'DejaVu Sans,10'
set output 'docs/benchmarks/scaling.png'
set logscale xy
set format x '10^{%L}'
set format y '10^{%L}'
set grid
set key top left opaque box font ',8' spacing 0.9
set xlabel 'mesh faces'
set ylabel 'ms (median)'
set multiplot layout 1,2
$far << EOD
14696 0.145674 0.00027 3.6804 0.347098 0.07906 0.501933 5.26965 41.7865
19816 0.141016 0.000251 3.66871 0.355172 0.078627 0.520838 5.25863 NaN
35176 0.143334 0.000231 3.63865 0.360366 0.082226 0.614355 5.42882 NaN
96616 0.144935 0.000261 3.65667 0.345547 0.077957 0.802924 5.5868 NaN
342376 0.188306 0.00027 4.83656 0.474871 0.106333 2.41848 8.56565 NaN
1325416 0.152811 0.00025 3.80859 0.360314 0.078868 6.64765 11.6292 NaN
EOD
set title 'bunny + far component, "GeoText" dynamic'
plot $far using 1:2 with linespoints lw 2 pt 7 title 'outline mapping (slope 0.035)', $far using 1:3 with linespoints lw 2 pt 7 title 'curve generation (slope 0.002)', $far using 1:4 with linespoints lw 2 pt 7 title 'text generation (slope 0.031)', $far using 1:5 with linespoints lw 2 pt 7 title 'self-intersection (slope 0.030)', $far using 1:6 with linespoints lw 2 pt 7 title 'collision (slope 0.024)', $far using 1:7 with linespoints lw 2 pt 7 title 'output copy (slope 0.580)', $far using 1:8 with linespoints lw 2 pt 7 title 'total (slope 0.181)', NaN notitle
$table << EOD
3072 0.075223 0.00025 3.22637 0.285263 0.080011 0.313595 4.28916 26.1532
14696 0.11015 0.00029 3.7186 0.320601 0.253803 0.558139 5.51154 41.7865
268686 0.233814 0.00027 8.86965 0.548752 0.814988 2.40293 14.6298 311.36
345928 0.193958 0.00035 6.55967 0.475605 0.704217 2.47894 12.2013 521.893
1383712 0.349863 0.000321 13.3471 0.705689 1.31475 8.30861 28.4912 2749.32
EOD
set title 'table models, "GeoText" static'
plot $table using 1:2 with linespoints lw 2 pt 7 title 'outline mapping (slope 0.240)', $table using 1:3 with linespoints lw 2 pt 7 title 'curve generation (slope 0.038)', $table using 1:4 with linespoints lw 2 pt 7 title 'text generation (slope 0.226)', $table using 1:5 with linespoints lw 2 pt 7 title 'self-intersection (slope 0.146)', $table using 1:6 with linespoints lw 2 pt 7 title 'collision (slope 0.439)', $table using 1:7 with linespoints lw 2 pt 7 title 'output copy (slope 0.514)', $table using 1:8 with linespoints lw 2 pt 7 title 'total (slope 0.297)', $table using 1:9 with linespoints lw 2 dt 2 pt 5 lc rgb 'black' title 'Boolean baseline total (slope 0.741)'
unset multiplot
