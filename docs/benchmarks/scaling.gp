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
14696 0.147541 0.000141 2.91831 0.360142 0.077346 0.515269 4.34935 41.2133
19816 0.123394 0.000151 2.83702 0.308113 0.071426 0.475533 4.15316 NaN
35176 0.124134 0.00014 2.93496 0.322463 0.071525 0.472417 4.22882 NaN
96616 0.138592 0.00014 2.9746 0.383768 0.071136 0.473349 4.34922 NaN
342376 0.157339 0.00014 3.21519 0.465492 0.10495 0.493267 4.84721 NaN
1325416 0.162559 0.00018 5.54333 0.451595 0.10672 0.487525 7.19921 NaN
EOD
set title 'bunny + far component, "GeoText" dynamic'
plot $far using 1:2 with linespoints lw 2 pt 7 title 'outline mapping (slope 0.050)', $far using 1:3 with linespoints lw 2 pt 7 title 'curve generation (slope 0.036)', $far using 1:4 with linespoints lw 2 pt 7 title 'text generation (slope 0.124)', $far using 1:5 with linespoints lw 2 pt 7 title 'self-intersection (slope 0.084)', $far using 1:6 with linespoints lw 2 pt 7 title 'collision (slope 0.095)', $far using 1:7 with linespoints lw 2 pt 7 title 'output copy (slope -0.001)', $far using 1:8 with linespoints lw 2 pt 7 title 'total (slope 0.104)', NaN notitle
$table << EOD
3072 0.077048 0.000201 2.9554 0.261387 0.080754 0.330898 3.9796 25.7658
14696 0.113573 0.000201 2.95524 0.317871 0.254291 0.512352 4.51886 41.2133
268686 0.271786 0.00015 7.664 0.733733 0.836329 1.11536 11.5316 304.453
345928 0.203637 0.00018 5.26975 0.644864 0.801621 0.88522 8.89755 508.799
1383712 0.377565 0.000141 12.8936 0.952539 1.73588 1.75339 20.4299 2705.83
EOD
set title 'table models, "GeoText" static'
plot $table using 1:2 with linespoints lw 2 pt 7 title 'outline mapping (slope 0.252)', $table using 1:3 with linespoints lw 2 pt 7 title 'curve generation (slope -0.057)', $table using 1:4 with linespoints lw 2 pt 7 title 'text generation (slope 0.233)', $table using 1:5 with linespoints lw 2 pt 7 title 'self-intersection (slope 0.220)', $table using 1:6 with linespoints lw 2 pt 7 title 'collision (slope 0.476)', $table using 1:7 with linespoints lw 2 pt 7 title 'output copy (slope 0.256)', $table using 1:8 with linespoints lw 2 pt 7 title 'total (slope 0.258)', $table using 1:9 with linespoints lw 2 dt 2 pt 5 lc rgb 'black' title 'Boolean baseline total (slope 0.740)'
unset multiplot
