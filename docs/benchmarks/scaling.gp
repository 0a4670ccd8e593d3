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
14696 0.11672 0.00016 2.24011 0.295992 0.072065 0.466645 3.51744 42.1303
19816 0.13208 0.00016 2.24242 0.296895 0.071837 0.469451 3.54405 NaN
35176 0.128665 0.00016 2.23171 0.296902 0.071005 0.470222 3.53374 NaN
96616 0.132721 0.00013 2.22083 0.355756 0.070884 0.467737 3.56812 NaN
342376 0.149561 0.000151 2.44536 0.438584 0.103728 0.473178 3.94546 NaN
1325416 0.15787 0.00017 4.37802 0.462217 0.10481 0.48494 6.0433 NaN
EOD
set title 'bunny + far component, "GeoText" dynamic'
plot $far using 1:2 with linespoints lw 2 pt 7 title 'outline mapping (slope 0.058)', $far using 1:3 with linespoints lw 2 pt 7 title 'curve generation (slope 0.004)', $far using 1:4 with linespoints lw 2 pt 7 title 'text generation (slope 0.125)', $far using 1:5 with linespoints lw 2 pt 7 title 'self-intersection (slope 0.114)', $far using 1:6 with linespoints lw 2 pt 7 title 'collision (slope 0.099)', $far using 1:7 with linespoints lw 2 pt 7 title 'output copy (slope 0.007)', $far using 1:8 with linespoints lw 2 pt 7 title 'total (slope 0.104)', NaN notitle
$table << EOD
3072 0.058473 0.00015 2.68556 0.21969 0.05883 0.312072 3.58079 25.643
14696 0.090543 0.000161 2.33737 0.290881 0.205089 0.460534 3.68448 42.1303
268686 0.254714 0.0002 6.02232 0.686792 0.740057 1.09375 9.67369 303.998
345928 0.199299 0.000181 4.36513 0.613604 0.71181 0.826017 7.81024 516.339
1383712 0.389611 0.00022 10.3874 1.00454 1.79886 1.58144 17.8741 2611.03
EOD
set title 'table models, "GeoText" static'
plot $table using 1:2 with linespoints lw 2 pt 7 title 'outline mapping (slope 0.305)', $table using 1:3 with linespoints lw 2 pt 7 title 'curve generation (slope 0.059)', $table using 1:4 with linespoints lw 2 pt 7 title 'text generation (slope 0.218)', $table using 1:5 with linespoints lw 2 pt 7 title 'self-intersection (slope 0.250)', $table using 1:6 with linespoints lw 2 pt 7 title 'collision (slope 0.526)', $table using 1:7 with linespoints lw 2 pt 7 title 'output copy (slope 0.255)', $table using 1:8 with linespoints lw 2 pt 7 title 'total (slope 0.258)', $table using 1:9 with linespoints lw 2 dt 2 pt 5 lc rgb 'black' title 'Boolean baseline total (slope 0.736)'
unset multiplot
