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
14696 0.164215 0.000242 1.99968 0.374391 0.103107 0.368821 3.39825 40.8552
19816 0.148794 0.000268 1.9502 0.367197 0.104088 0.368973 3.3298 NaN
35176 0.152761 0.000241 1.99863 0.373172 0.103597 0.363071 3.35998 NaN
96616 0.149775 0.000233 1.95113 0.391346 0.102354 0.350526 3.35395 NaN
342376 0.148664 0.000231 2.20075 0.444826 0.100109 0.352871 3.59116 NaN
1325416 0.153341 0.000231 3.89717 0.447836 0.100442 0.353141 5.36727 NaN
EOD
set title 'bunny + far component, "GeoText" dynamic'
plot $far using 1:2 with linespoints lw 2 pt 7 title 'outline mapping (slope -0.008)', $far using 1:3 with linespoints lw 2 pt 7 title 'curve generation (slope -0.022)', $far using 1:4 with linespoints lw 2 pt 7 title 'text generation (slope 0.128)', $far using 1:5 with linespoints lw 2 pt 7 title 'self-intersection (slope 0.049)', $far using 1:6 with linespoints lw 2 pt 7 title 'collision (slope -0.008)', $far using 1:7 with linespoints lw 2 pt 7 title 'output copy (slope -0.011)', $far using 1:8 with linespoints lw 2 pt 7 title 'total (slope 0.088)', NaN notitle
$table << EOD
3072 0.075054 0.00023 3.21452 0.316411 0.065516 0.249594 4.10607 25.7227
14696 0.113044 0.000243 1.95261 0.345306 0.298715 0.340979 3.45102 40.8552
268686 0.281836 0.000239 4.91219 0.768039 1.04414 0.889701 8.82406 295
345928 0.199981 0.000228 3.68568 0.625048 0.843044 0.606734 7.08075 507.174
1383712 0.377108 0.000243 11.4332 0.943456 1.76347 1.2799 18.5967 2547.92
EOD
set title 'table models, "GeoText" static'
plot $table using 1:2 with linespoints lw 2 pt 7 title 'outline mapping (slope 0.256)', $table using 1:3 with linespoints lw 2 pt 7 title 'curve generation (slope 0.003)', $table using 1:4 with linespoints lw 2 pt 7 title 'text generation (slope 0.200)', $table using 1:5 with linespoints lw 2 pt 7 title 'self-intersection (slope 0.188)', $table using 1:6 with linespoints lw 2 pt 7 title 'collision (slope 0.507)', $table using 1:7 with linespoints lw 2 pt 7 title 'output copy (slope 0.258)', $table using 1:8 with linespoints lw 2 pt 7 title 'total (slope 0.239)', $table using 1:9 with linespoints lw 2 dt 2 pt 5 lc rgb 'black' title 'Boolean baseline total (slope 0.733)'
unset multiplot
