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
14696 0.162808 0.000141 10.0053 0.453359 0.101436 0.584661 11.9857 53.6162
19816 0.171586 0.00019 9.97187 0.465396 0.104469 0.611172 12.0815 NaN
35176 0.160485 0.000131 9.87895 0.459201 0.100789 0.745828 12.072 NaN
96616 0.178169 0.00014 10.2068 0.461737 0.102565 1.03222 12.7145 NaN
342376 0.204931 0.00016 10.1324 0.470653 0.102053 2.93304 14.705 NaN
1325416 0.258679 0.00035 12.8065 0.629056 0.138352 298.425 313.72 NaN
EOD
set title 'bunny + far component, "GeoText" dynamic'
plot $far using 1:2 with linespoints lw 2 pt 7 title 'outline mapping (slope 0.098)', $far using 1:3 with linespoints lw 2 pt 7 title 'curve generation (slope 0.146)', $far using 1:4 with linespoints lw 2 pt 7 title 'text generation (slope 0.046)', $far using 1:5 with linespoints lw 2 pt 7 title 'self-intersection (slope 0.058)', $far using 1:6 with linespoints lw 2 pt 7 title 'collision (slope 0.053)', $far using 1:7 with linespoints lw 2 pt 7 title 'output copy (slope 1.22)', $far using 1:8 with linespoints lw 2 pt 7 title 'total (slope 0.591)', NaN notitle
$table << EOD
3072 0.075166 0.00014 7.7105 0.344097 0.065846 0.506193 9.16547 27.7215
14696 0.127693 0.000151 9.976 0.431358 0.529306 0.579702 12.2686 53.6162
268686 0.351409 0.00037 27.7191 0.875245 2.43563 2.81028 36.661 527.422
345928 0.307266 0.000291 21.3699 0.699067 1.63015 2.96683 29.4919 806.488
1383712 0.755595 0.000601 62.0481 1.5494 5.07927 192.094 262.32 4897.26
EOD
set title 'table models, "GeoText" static'
plot $table using 1:2 with linespoints lw 2 pt 7 title 'outline mapping (slope 0.356)', $table using 1:3 with linespoints lw 2 pt 7 title 'curve generation (slope 0.235)', $table using 1:4 with linespoints lw 2 pt 7 title 'text generation (slope 0.319)', $table using 1:5 with linespoints lw 2 pt 7 title 'self-intersection (slope 0.226)', $table using 1:6 with linespoints lw 2 pt 7 title 'collision (slope 0.652)', $table using 1:7 with linespoints lw 2 pt 7 title 'output copy (slope 0.805)', $table using 1:8 with linespoints lw 2 pt 7 title 'total (slope 0.467)', $table using 1:9 with linespoints lw 2 dt 2 pt 5 lc rgb 'black' title 'Boolean baseline total (slope 0.824)'
unset multiplot
