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
14696 0.162468 0.000169 6.66565 0.373757 0.079423 0.555113 8.44415 44.4703
19816 0.154874 0.000231 6.7465 0.36441 0.080322 0.630597 8.5777 NaN
35176 0.149516 0.000181 6.46691 0.354942 0.078958 0.614646 8.21093 NaN
96616 0.147842 0.00017 6.4701 0.347129 0.080775 0.815668 8.40916 NaN
342376 0.149796 0.000161 6.43145 0.347448 0.080842 2.00266 9.58218 NaN
1325416 0.162127 0.000251 6.58001 0.372649 0.081015 6.73084 14.5386 NaN
EOD
set title 'bunny + far component, "GeoText" dynamic'
plot $far using 1:2 with linespoints lw 2 pt 7 title 'outline mapping (slope 0.001)', $far using 1:3 with linespoints lw 2 pt 7 title 'curve generation (slope 0.031)', $far using 1:4 with linespoints lw 2 pt 7 title 'text generation (slope -0.005)', $far using 1:5 with linespoints lw 2 pt 7 title 'self-intersection (slope -0.002)', $far using 1:6 with linespoints lw 2 pt 7 title 'collision (slope 0.004)', $far using 1:7 with linespoints lw 2 pt 7 title 'output copy (slope 0.535)', $far using 1:8 with linespoints lw 2 pt 7 title 'total (slope 0.107)', NaN notitle
$table << EOD
3072 0.078422 0.00026 5.17732 0.265335 0.082557 0.383438 6.38598 26.4246
14696 0.115952 0.000331 6.68254 0.361886 0.267175 0.666675 8.76679 44.4703
268686 0.279281 0.00035 17.438 0.559765 0.838933 2.64485 23.6337 335.285
345928 0.197124 0.000271 12.6158 0.495901 0.718786 2.76791 18.5964 621.526
1383712 0.397836 0.00042 28.0812 0.781933 1.3788 10.0318 45.4333 2938.07
EOD
set title 'table models, "GeoText" static'
plot $table using 1:2 with linespoints lw 2 pt 7 title 'outline mapping (slope 0.253)', $table using 1:3 with linespoints lw 2 pt 7 title 'curve generation (slope 0.050)', $table using 1:4 with linespoints lw 2 pt 7 title 'text generation (slope 0.266)', $table using 1:5 with linespoints lw 2 pt 7 title 'self-intersection (slope 0.161)', $table using 1:6 with linespoints lw 2 pt 7 title 'collision (slope 0.439)', $table using 1:7 with linespoints lw 2 pt 7 title 'output copy (slope 0.505)', $table using 1:8 with linespoints lw 2 pt 7 title 'total (slope 0.305)', $table using 1:9 with linespoints lw 2 dt 2 pt 5 lc rgb 'black' title 'Boolean baseline total (slope 0.755)'
unset multiplot
