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
14696 0.153442 0.000221 1.90632 0.36778 0.105119 0.347901 3.25402 41.8026
19816 0.147982 0.000248 1.95768 0.383841 0.103937 0.359103 3.31894 NaN
35176 0.15263 0.000222 1.95792 0.372846 0.103513 0.340808 3.30958 NaN
96616 0.149245 0.000241 1.91985 0.410473 0.102986 0.346599 3.28686 NaN
342376 0.150709 0.000223 2.1601 0.43044 0.100991 0.333424 3.58611 NaN
1325416 0.153773 0.000244 3.76081 0.456325 0.102915 0.329397 5.17765 NaN
EOD
set title 'bunny + far component, "GeoText" dynamic'
plot $far using 1:2 with linespoints lw 2 pt 7 title 'outline mapping (slope 0.002)', $far using 1:3 with linespoints lw 2 pt 7 title 'curve generation (slope 0.007)', $far using 1:4 with linespoints lw 2 pt 7 title 'text generation (slope 0.126)', $far using 1:5 with linespoints lw 2 pt 7 title 'self-intersection (slope 0.048)', $far using 1:6 with linespoints lw 2 pt 7 title 'collision (slope -0.005)', $far using 1:7 with linespoints lw 2 pt 7 title 'output copy (slope -0.015)', $far using 1:8 with linespoints lw 2 pt 7 title 'total (slope 0.087)', NaN notitle
$table << EOD
3072 0.076946 0.000221 2.48802 0.309598 0.066556 0.235438 3.40776 25.7491
14696 0.112616 0.00023 1.91366 0.345507 0.305211 0.356438 3.37766 41.8026
268686 0.287185 0.000232 4.72968 0.771357 1.03718 0.862389 8.54069 304.672
345928 0.222052 0.000249 3.59087 0.614717 0.864553 0.593949 6.96297 488.882
1383712 0.375362 0.000261 9.46254 0.935539 1.75635 1.19574 16.2846 2536.94
EOD
set title 'table models, "GeoText" static'
plot $table using 1:2 with linespoints lw 2 pt 7 title 'outline mapping (slope 0.259)', $table using 1:3 with linespoints lw 2 pt 7 title 'curve generation (slope 0.024)', $table using 1:4 with linespoints lw 2 pt 7 title 'text generation (slope 0.212)', $table using 1:5 with linespoints lw 2 pt 7 title 'self-intersection (slope 0.189)', $table using 1:6 with linespoints lw 2 pt 7 title 'collision (slope 0.504)', $table using 1:7 with linespoints lw 2 pt 7 title 'output copy (slope 0.253)', $table using 1:8 with linespoints lw 2 pt 7 title 'total (slope 0.249)', $table using 1:9 with linespoints lw 2 dt 2 pt 5 lc rgb 'black' title 'Boolean baseline total (slope 0.730)'
unset multiplot
