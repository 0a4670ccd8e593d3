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
14696 0.145387 0.000271 3.70788 0.365532 0.07968 0.531999 5.49022 42.4767
19816 0.1416 0.00022 3.67592 0.351036 0.081284 0.52234 5.30028 NaN
35176 0.145637 0.000241 3.66456 0.350435 0.077928 0.523474 5.27669 NaN
96616 0.154302 0.000171 3.7296 0.430545 0.081266 0.578066 5.47847 NaN
342376 0.148152 0.00014 3.64377 0.450767 0.102254 0.91686 5.69617 NaN
1325416 0.152339 0.000141 5.68571 0.451787 0.104286 2.25921 9.19209 NaN
EOD
set title 'bunny + far component, "GeoText" dynamic'
plot $far using 1:2 with linespoints lw 2 pt 7 title 'outline mapping (slope 0.013)', $far using 1:3 with linespoints lw 2 pt 7 title 'curve generation (slope -0.149)', $far using 1:4 with linespoints lw 2 pt 7 title 'text generation (slope 0.075)', $far using 1:5 with linespoints lw 2 pt 7 title 'self-intersection (slope 0.063)', $far using 1:6 with linespoints lw 2 pt 7 title 'collision (slope 0.069)', $far using 1:7 with linespoints lw 2 pt 7 title 'output copy (slope 0.305)', $far using 1:8 with linespoints lw 2 pt 7 title 'total (slope 0.099)', NaN notitle
$table << EOD
3072 0.081425 0.00026 3.57608 0.295782 0.081063 0.359412 4.71182 26.4714
14696 0.114126 0.00027 3.78938 0.351167 0.258239 0.5167 5.54256 42.4767
268686 0.314038 0.00032 9.07551 0.711701 0.848608 1.42251 14.2455 320.23
345928 0.219006 0.000291 6.43271 0.643401 0.728133 1.3088 10.951 548.852
1383712 0.350625 0.00017 14.9624 0.961106 1.75312 3.4219 26.363 2733.74
EOD
set title 'table models, "GeoText" static'
plot $table using 1:2 with linespoints lw 2 pt 7 title 'outline mapping (slope 0.246)', $table using 1:3 with linespoints lw 2 pt 7 title 'curve generation (slope -0.034)', $table using 1:4 with linespoints lw 2 pt 7 title 'text generation (slope 0.224)', $table using 1:5 with linespoints lw 2 pt 7 title 'self-intersection (slope 0.196)', $table using 1:6 with linespoints lw 2 pt 7 title 'collision (slope 0.471)', $table using 1:7 with linespoints lw 2 pt 7 title 'output copy (slope 0.348)', $table using 1:8 with linespoints lw 2 pt 7 title 'total (slope 0.269)', $table using 1:9 with linespoints lw 2 dt 2 pt 5 lc rgb 'black' title 'Boolean baseline total (slope 0.741)'
unset multiplot
