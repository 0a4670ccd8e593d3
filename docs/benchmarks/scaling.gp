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
14696 0.148923 0.00017 3.11227 0.361382 0.080591 0.552438 4.60273 43.4367
19816 0.144813 0.000231 3.05127 0.374589 0.080434 0.532019 4.57971 NaN
35176 0.150436 0.0003 3.03806 0.357397 0.079642 0.500799 4.53505 NaN
96616 0.1704 0.00019 3.07811 0.388807 0.079472 0.500089 4.57536 NaN
342376 0.148692 0.00015 3.14632 0.454731 0.101573 0.486473 4.65604 NaN
1325416 0.150345 0.00015 5.42352 0.457037 0.102765 0.486163 6.98783 NaN
EOD
set title 'bunny + far component, "GeoText" dynamic'
plot $far using 1:2 with linespoints lw 2 pt 7 title 'outline mapping (slope 0.004)', $far using 1:3 with linespoints lw 2 pt 7 title 'curve generation (slope -0.095)', $far using 1:4 with linespoints lw 2 pt 7 title 'text generation (slope 0.102)', $far using 1:5 with linespoints lw 2 pt 7 title 'self-intersection (slope 0.059)', $far using 1:6 with linespoints lw 2 pt 7 title 'collision (slope 0.064)', $far using 1:7 with linespoints lw 2 pt 7 title 'output copy (slope -0.025)', $far using 1:8 with linespoints lw 2 pt 7 title 'total (slope 0.076)', NaN notitle
$table << EOD
3072 0.077067 0.00022 3.1656 0.265312 0.077918 0.37396 4.24466 25.0537
14696 0.110259 0.00022 3.09715 0.323595 0.269462 0.535005 4.72344 43.4367
268686 0.268921 0.00027 7.53869 0.727428 0.855423 1.09882 11.4442 299.9
345928 0.209418 0.00026 5.28473 0.650624 0.829973 0.899047 9.05242 517.184
1383712 0.443132 0.00029 13.3615 1.01465 1.80335 1.8465 21.4354 2883.37
EOD
set title 'table models, "GeoText" static'
plot $table using 1:2 with linespoints lw 2 pt 7 title 'outline mapping (slope 0.273)', $table using 1:3 with linespoints lw 2 pt 7 title 'curve generation (slope 0.048)', $table using 1:4 with linespoints lw 2 pt 7 title 'text generation (slope 0.223)', $table using 1:5 with linespoints lw 2 pt 7 title 'self-intersection (slope 0.224)', $table using 1:6 with linespoints lw 2 pt 7 title 'collision (slope 0.484)', $table using 1:7 with linespoints lw 2 pt 7 title 'output copy (slope 0.242)', $table using 1:8 with linespoints lw 2 pt 7 title 'total (slope 0.252)', $table using 1:9 with linespoints lw 2 dt 2 pt 5 lc rgb 'black' title 'Boolean baseline total (slope 0.747)'
unset multiplot
