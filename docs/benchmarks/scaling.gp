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
14696 0.146838 0.000171 6.80721 0.359581 0.098005 0.561886 8.47429 48.7856
19816 0.146449 0.000251 6.83432 0.358677 0.097644 0.545996 8.54149 NaN
35176 0.147809 0.000161 6.7962 0.352598 0.098437 0.579791 8.51686 NaN
96616 0.174202 0.0002 7.0137 0.390901 0.100691 1.09768 9.51762 NaN
342376 0.171818 0.000171 7.07786 0.386518 0.099871 2.61025 11.1128 NaN
1325416 0.17472 0.00017 7.17971 0.407846 0.101032 149.235 157.799 NaN
EOD
set title 'bunny + far component, "GeoText" dynamic'
plot $far using 1:2 with linespoints lw 2 pt 7 title 'outline mapping (slope 0.045)', $far using 1:3 with linespoints lw 2 pt 7 title 'curve generation (slope -0.033)', $far using 1:4 with linespoints lw 2 pt 7 title 'text generation (slope 0.013)', $far using 1:5 with linespoints lw 2 pt 7 title 'self-intersection (slope 0.030)', $far using 1:6 with linespoints lw 2 pt 7 title 'collision (slope 0.007)', $far using 1:7 with linespoints lw 2 pt 7 title 'output copy (slope 1.12)', $far using 1:8 with linespoints lw 2 pt 7 title 'total (slope 0.537)', NaN notitle
$table << EOD
3072 0.072367 0.000201 5.52491 0.297825 0.065374 0.780321 7.06696 25.7314
14696 0.12141 0.00019 6.81964 0.340004 0.531585 0.555184 8.94286 48.7856
268686 0.349063 0.000361 17.851 0.625608 2.30668 2.60832 25.8039 453.703
345928 0.258238 0.00026 12.7361 0.546915 1.49218 2.57065 19.5963 694.501
1383712 0.506732 0.000332 27.3105 0.883599 3.5027 148.081 185.957 3533.97
EOD
set title 'table models, "GeoText" static'
plot $table using 1:2 with linespoints lw 2 pt 7 title 'outline mapping (slope 0.311)', $table using 1:3 with linespoints lw 2 pt 7 title 'curve generation (slope 0.098)', $table using 1:4 with linespoints lw 2 pt 7 title 'text generation (slope 0.255)', $table using 1:5 with linespoints lw 2 pt 7 title 'self-intersection (slope 0.174)', $table using 1:6 with linespoints lw 2 pt 7 title 'collision (slope 0.605)', $table using 1:7 with linespoints lw 2 pt 7 title 'output copy (slope 0.711)', $table using 1:8 with linespoints lw 2 pt 7 title 'total (slope 0.450)', $table using 1:9 with linespoints lw 2 dt 2 pt 5 lc rgb 'black' title 'Boolean baseline total (slope 0.791)'
unset multiplot
