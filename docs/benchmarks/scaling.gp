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
14696 0.112363 0.00015 2.1742 0.297286 0.069633 0.36945 3.41711 41.0229
19816 0.129457 0.000131 2.10369 0.292995 0.069692 0.343131 3.25471 NaN
35176 0.123031 0.000151 2.13742 0.295683 0.069884 0.330227 3.27847 NaN
96616 0.124505 0.00013 2.12047 0.366224 0.069765 0.349122 3.33502 NaN
342376 0.147881 0.00018 2.30928 0.469799 0.103178 0.332261 3.62785 NaN
1325416 0.173802 0.000161 4.46857 0.460909 0.109095 0.39484 6.09599 NaN
EOD
set title 'bunny + far component, "GeoText" dynamic'
plot $far using 1:2 with linespoints lw 2 pt 7 title 'outline mapping (slope 0.083)', $far using 1:3 with linespoints lw 2 pt 7 title 'curve generation (slope 0.040)', $far using 1:4 with linespoints lw 2 pt 7 title 'text generation (slope 0.136)', $far using 1:5 with linespoints lw 2 pt 7 title 'self-intersection (slope 0.120)', $far using 1:6 with linespoints lw 2 pt 7 title 'collision (slope 0.113)', $far using 1:7 with linespoints lw 2 pt 7 title 'output copy (slope 0.016)', $far using 1:8 with linespoints lw 2 pt 7 title 'total (slope 0.114)', NaN notitle
$table << EOD
3072 0.055245 0.000131 2.51596 0.216391 0.057839 0.231299 3.26677 25.1823
14696 0.087585 0.00015 2.12353 0.272857 0.199098 0.345004 3.33412 41.0229
268686 0.252339 0.00019 5.75093 0.670814 0.740885 0.849422 9.16433 294.496
345928 0.205281 0.00018 4.0891 0.637009 0.663289 0.593005 7.24849 512.093
1383712 0.520278 0.000531 10.4547 1.07292 1.94173 1.28567 18.3257 2575.04
EOD
set title 'table models, "GeoText" static'
plot $table using 1:2 with linespoints lw 2 pt 7 title 'outline mapping (slope 0.347)', $table using 1:3 with linespoints lw 2 pt 7 title 'curve generation (slope 0.176)', $table using 1:4 with linespoints lw 2 pt 7 title 'text generation (slope 0.229)', $table using 1:5 with linespoints lw 2 pt 7 title 'self-intersection (slope 0.265)', $table using 1:6 with linespoints lw 2 pt 7 title 'collision (slope 0.535)', $table using 1:7 with linespoints lw 2 pt 7 title 'output copy (slope 0.265)', $table using 1:8 with linespoints lw 2 pt 7 title 'total (slope 0.274)', $table using 1:9 with linespoints lw 2 dt 2 pt 5 lc rgb 'black' title 'Boolean baseline total (slope 0.737)'
unset multiplot
