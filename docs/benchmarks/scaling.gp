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
14696 0.145266 0.00021 1.79941 0.38346 0.103249 0.32598 3.09712 41.9906
19816 0.150236 0.00021 1.82822 0.388589 0.105488 0.314878 3.14709 NaN
35176 0.151257 0.00021 1.81341 0.382136 0.104531 0.326181 3.17528 NaN
96616 0.150206 0.000212 1.80602 0.418948 0.102963 0.332383 3.14382 NaN
342376 0.151888 0.00022 2.19538 0.449475 0.101124 0.319277 3.57881 NaN
1325416 0.151967 0.00021 3.8781 0.455276 0.100639 0.333234 5.31361 NaN
EOD
set title 'bunny + far component, "GeoText" dynamic'
plot $far using 1:2 with linespoints lw 2 pt 7 title 'outline mapping (slope 0.006)', $far using 1:3 with linespoints lw 2 pt 7 title 'curve generation (slope 0.004)', $far using 1:4 with linespoints lw 2 pt 7 title 'text generation (slope 0.150)', $far using 1:5 with linespoints lw 2 pt 7 title 'self-intersection (slope 0.044)', $far using 1:6 with linespoints lw 2 pt 7 title 'collision (slope -0.009)', $far using 1:7 with linespoints lw 2 pt 7 title 'output copy (slope 0.005)', $far using 1:8 with linespoints lw 2 pt 7 title 'total (slope 0.105)', NaN notitle
$table << EOD
3072 0.078021 0.00021 2.32632 0.314588 0.068278 0.224387 3.24135 25.5483
14696 0.113454 0.000229 1.75597 0.368983 0.292317 0.330499 3.21253 41.9906
268686 0.283748 0.000219 4.30228 0.77247 1.0411 0.776848 8.20949 306.363
345928 0.203868 0.000204 3.27038 0.62648 0.858975 0.572859 6.54846 518.655
1383712 0.363351 0.000239 8.74866 0.96233 1.75347 1.21186 15.6554 2708.72
EOD
set title 'table models, "GeoText" static'
plot $table using 1:2 with linespoints lw 2 pt 7 title 'outline mapping (slope 0.248)', $table using 1:3 with linespoints lw 2 pt 7 title 'curve generation (slope 0.008)', $table using 1:4 with linespoints lw 2 pt 7 title 'text generation (slope 0.209)', $table using 1:5 with linespoints lw 2 pt 7 title 'self-intersection (slope 0.186)', $table using 1:6 with linespoints lw 2 pt 7 title 'collision (slope 0.503)', $table using 1:7 with linespoints lw 2 pt 7 title 'output copy (slope 0.260)', $table using 1:8 with linespoints lw 2 pt 7 title 'total (slope 0.250)', $table using 1:9 with linespoints lw 2 dt 2 pt 5 lc rgb 'black' title 'Boolean baseline total (slope 0.741)'
unset multiplot
