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
14696 0.152038 0.000221 1.81195 0.384952 0.105381 0.327724 3.17857 42.9874
19816 0.148624 0.00022 1.78931 0.365729 0.105001 0.325499 3.13693 NaN
35176 0.154763 0.0002 1.78733 0.382711 0.102105 0.314439 3.075 NaN
96616 0.150835 0.00021 1.79297 0.418857 0.102588 0.31584 3.1383 NaN
342376 0.151246 0.000213 2.24818 0.433186 0.101582 0.319157 3.61941 NaN
1325416 0.157978 0.000211 3.83093 0.461004 0.101544 0.341169 5.40185 NaN
EOD
set title 'bunny + far component, "GeoText" dynamic'
plot $far using 1:2 with linespoints lw 2 pt 7 title 'outline mapping (slope 0.007)', $far using 1:3 with linespoints lw 2 pt 7 title 'curve generation (slope -0.005)', $far using 1:4 with linespoints lw 2 pt 7 title 'text generation (slope 0.152)', $far using 1:5 with linespoints lw 2 pt 7 title 'self-intersection (slope 0.048)', $far using 1:6 with linespoints lw 2 pt 7 title 'collision (slope -0.008)', $far using 1:7 with linespoints lw 2 pt 7 title 'output copy (slope 0.008)', $far using 1:8 with linespoints lw 2 pt 7 title 'total (slope 0.108)', NaN notitle
$table << EOD
3072 0.077728 0.000212 2.31977 0.322541 0.066517 0.266134 3.28706 25.6355
14696 0.143985 0.000209 1.7548 0.368192 0.292209 0.316873 3.20431 42.9874
268686 0.325318 0.000221 4.28955 0.746171 1.01945 0.780425 8.05396 305.716
345928 0.20535 0.00021 3.32324 0.629296 0.860566 0.576857 6.6971 524.121
1383712 0.414446 0.000239 10.1334 0.941772 1.74911 1.54653 17.517 2606
EOD
set title 'table models, "GeoText" static'
plot $table using 1:2 with linespoints lw 2 pt 7 title 'outline mapping (slope 0.252)', $table using 1:3 with linespoints lw 2 pt 7 title 'curve generation (slope 0.015)', $table using 1:4 with linespoints lw 2 pt 7 title 'text generation (slope 0.226)', $table using 1:5 with linespoints lw 2 pt 7 title 'self-intersection (slope 0.179)', $table using 1:6 with linespoints lw 2 pt 7 title 'collision (slope 0.505)', $table using 1:7 with linespoints lw 2 pt 7 title 'output copy (slope 0.267)', $table using 1:8 with linespoints lw 2 pt 7 title 'total (slope 0.261)', $table using 1:9 with linespoints lw 2 dt 2 pt 5 lc rgb 'black' title 'Boolean baseline total (slope 0.735)'
unset multiplot
