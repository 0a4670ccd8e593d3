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
14696 0.148773 0.00015 6.96504 0.361868 0.080353 0.512031 8.58553 42.2305
19816 0.146336 0.000211 7.05322 0.375334 0.08018 0.591202 8.79318 NaN
35176 0.142931 0.000161 6.97127 0.366685 0.079933 0.628684 8.76266 NaN
96616 0.145044 0.00025 7.007 0.352311 0.078591 0.950083 9.0823 NaN
342376 0.156648 0.000201 7.0423 0.349958 0.078848 2.04956 10.2213 NaN
1325416 0.154513 0.000251 7.22693 0.377669 0.08323 7.51187 16.1397 NaN
EOD
set title 'bunny + far component, "GeoText" dynamic'
plot $far using 1:2 with linespoints lw 2 pt 7 title 'outline mapping (slope 0.015)', $far using 1:3 with linespoints lw 2 pt 7 title 'curve generation (slope 0.083)', $far using 1:4 with linespoints lw 2 pt 7 title 'text generation (slope 0.006)', $far using 1:5 with linespoints lw 2 pt 7 title 'self-intersection (slope 0.000)', $far using 1:6 with linespoints lw 2 pt 7 title 'collision (slope 0.005)', $far using 1:7 with linespoints lw 2 pt 7 title 'output copy (slope 0.572)', $far using 1:8 with linespoints lw 2 pt 7 title 'total (slope 0.123)', NaN notitle
$table << EOD
3072 0.084009 0.000231 5.85908 0.302714 0.085772 0.35792 7.08837 25.614
14696 0.116622 0.000181 7.02913 0.334295 0.271894 0.512793 8.79921 42.2305
268686 0.271244 0.000271 17.8875 0.571256 0.84786 2.69812 24.0688 322.307
345928 0.201701 0.000371 13.314 0.500399 0.728922 2.61977 19.1392 541.112
1383712 0.386874 0.000301 27.4699 0.71731 1.30538 8.95209 43.3081 2723.97
EOD
set title 'table models, "GeoText" static'
plot $table using 1:2 with linespoints lw 2 pt 7 title 'outline mapping (slope 0.241)', $table using 1:3 with linespoints lw 2 pt 7 title 'curve generation (slope 0.079)', $table using 1:4 with linespoints lw 2 pt 7 title 'text generation (slope 0.248)', $table using 1:5 with linespoints lw 2 pt 7 title 'self-intersection (slope 0.141)', $table using 1:6 with linespoints lw 2 pt 7 title 'collision (slope 0.428)', $table using 1:7 with linespoints lw 2 pt 7 title 'output copy (slope 0.519)', $table using 1:8 with linespoints lw 2 pt 7 title 'total (slope 0.288)', $table using 1:9 with linespoints lw 2 dt 2 pt 5 lc rgb 'black' title 'Boolean baseline total (slope 0.745)'
unset multiplot
