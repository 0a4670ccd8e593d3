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
14696 0.14208 0.000211 5.15004 0.340757 0.07945 0.503816 6.71608 43.1723
19816 0.142082 0.000221 5.17607 0.341258 0.095943 0.515859 6.80095 NaN
35176 0.141652 0.00026 5.15464 0.341219 0.07927 0.601412 6.88769 NaN
96616 0.142231 0.00015 5.23738 0.342382 0.07888 0.789508 7.07205 NaN
342376 0.15802 0.000231 5.58463 0.378268 0.080025 2.17719 9.06784 NaN
1325416 0.149613 0.00022 5.23206 0.347664 0.079369 6.07792 12.4413 NaN
EOD
set title 'bunny + far component, "GeoText" dynamic'
plot $far using 1:2 with linespoints lw 2 pt 7 title 'outline mapping (slope 0.019)', $far using 1:3 with linespoints lw 2 pt 7 title 'curve generation (slope -0.004)', $far using 1:4 with linespoints lw 2 pt 7 title 'text generation (slope 0.009)', $far using 1:5 with linespoints lw 2 pt 7 title 'self-intersection (slope 0.013)', $far using 1:6 with linespoints lw 2 pt 7 title 'collision (slope -0.018)', $far using 1:7 with linespoints lw 2 pt 7 title 'output copy (slope 0.556)', $far using 1:8 with linespoints lw 2 pt 7 title 'total (slope 0.132)', NaN notitle
$table << EOD
3072 0.077397 0.00016 4.45563 0.256325 0.078329 0.367868 5.51982 26.1302
14696 0.10955 0.00019 5.20502 0.323405 0.253469 0.528523 6.97108 43.1723
268686 0.233292 0.00029 12.3204 0.561656 0.810406 2.0908 17.8019 301.102
345928 0.179591 0.00028 8.8618 0.4746 0.701221 2.23683 14.1265 511.922
1383712 0.288127 0.0002 17.7159 0.702633 1.31082 7.658 31.9511 2655.18
EOD
set title 'table models, "GeoText" static'
plot $table using 1:2 with linespoints lw 2 pt 7 title 'outline mapping (slope 0.211)', $table using 1:3 with linespoints lw 2 pt 7 title 'curve generation (slope 0.068)', $table using 1:4 with linespoints lw 2 pt 7 title 'text generation (slope 0.220)', $table using 1:5 with linespoints lw 2 pt 7 title 'self-intersection (slope 0.160)', $table using 1:6 with linespoints lw 2 pt 7 title 'collision (slope 0.441)', $table using 1:7 with linespoints lw 2 pt 7 title 'output copy (slope 0.477)', $table using 1:8 with linespoints lw 2 pt 7 title 'total (slope 0.276)', $table using 1:9 with linespoints lw 2 dt 2 pt 5 lc rgb 'black' title 'Boolean baseline total (slope 0.732)'
unset multiplot
