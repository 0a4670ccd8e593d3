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
14696 0.141657 0.000221 6.97353 0.368819 0.07372 0.517994 8.71778 45.8713
19816 0.144911 0.00019 7.03848 0.348487 0.07415 0.536999 8.75003 NaN
35176 0.14138 0.00019 6.97895 0.345114 0.074562 0.620638 8.72829 NaN
96616 0.143722 0.00025 6.92844 0.345325 0.074221 0.759822 8.78944 NaN
342376 0.160466 0.00029 7.03177 0.346484 0.072536 1.73565 9.94309 NaN
1325416 0.148934 0.000291 7.14029 0.370424 0.07401 6.22679 14.5416 NaN
EOD
set title 'bunny + far component, "GeoText" dynamic'
plot $far using 1:2 with linespoints lw 2 pt 7 title 'outline mapping (slope 0.018)', $far using 1:3 with linespoints lw 2 pt 7 title 'curve generation (slope 0.096)', $far using 1:4 with linespoints lw 2 pt 7 title 'text generation (slope 0.004)', $far using 1:5 with linespoints lw 2 pt 7 title 'self-intersection (slope 0.004)', $far using 1:6 with linespoints lw 2 pt 7 title 'collision (slope -0.002)', $far using 1:7 with linespoints lw 2 pt 7 title 'output copy (slope 0.532)', $far using 1:8 with linespoints lw 2 pt 7 title 'total (slope 0.101)', NaN notitle
$table << EOD
3072 0.078281 0.000231 5.69486 0.264689 0.082087 0.845866 7.29896 26.2867
14696 0.109528 0.000251 7.0102 0.32663 0.472386 0.533441 8.98821 45.8713
268686 0.228582 0.000351 17.8027 0.559151 1.79099 2.16409 24.3283 302.936
345928 0.180511 0.00049 12.6387 0.4576 1.21964 2.12375 18.3023 565.639
1383712 0.339685 0.00049 26.977 0.734603 2.44989 7.63342 42.9101 2831.32
EOD
set title 'table models, "GeoText" static'
plot $table using 1:2 with linespoints lw 2 pt 7 title 'outline mapping (slope 0.227)', $table using 1:3 with linespoints lw 2 pt 7 title 'curve generation (slope 0.134)', $table using 1:4 with linespoints lw 2 pt 7 title 'text generation (slope 0.247)', $table using 1:5 with linespoints lw 2 pt 7 title 'self-intersection (slope 0.158)', $table using 1:6 with linespoints lw 2 pt 7 title 'collision (slope 0.523)', $table using 1:7 with linespoints lw 2 pt 7 title 'output copy (slope 0.363)', $table using 1:8 with linespoints lw 2 pt 7 title 'total (slope 0.279)', $table using 1:9 with linespoints lw 2 dt 2 pt 5 lc rgb 'black' title 'Boolean baseline total (slope 0.740)'
unset multiplot
