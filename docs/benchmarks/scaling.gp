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
14696 0.138121 0.00017 6.96737 0.344324 0.073467 0.495932 8.5255 41.5581
19816 0.157641 0.00018 7.54983 0.38489 0.081204 0.489289 9.22201 NaN
35176 0.169451 0.00018 7.2305 0.399106 0.078298 0.587947 9.01434 NaN
96616 0.168701 0.000281 9.00601 0.423501 0.085673 1.2773 11.8432 NaN
342376 0.173649 0.00018 7.58471 0.401002 0.084882 1.93309 10.8309 NaN
1325416 0.169234 0.00032 9.26221 0.440385 0.08915 9.14269 20.1211 NaN
EOD
set title 'bunny + far component, "GeoText" dynamic'
plot $far using 1:2 with linespoints lw 2 pt 7 title 'outline mapping (slope 0.032)', $far using 1:3 with linespoints lw 2 pt 7 title 'curve generation (slope 0.110)', $far using 1:4 with linespoints lw 2 pt 7 title 'text generation (slope 0.049)', $far using 1:5 with linespoints lw 2 pt 7 title 'self-intersection (slope 0.039)', $far using 1:6 with linespoints lw 2 pt 7 title 'collision (slope 0.034)', $far using 1:7 with linespoints lw 2 pt 7 title 'output copy (slope 0.629)', $far using 1:8 with linespoints lw 2 pt 7 title 'total (slope 0.163)', NaN notitle
$table << EOD
3072 0.075162 0.00014 5.51699 0.264882 0.082727 0.3321 6.54575 25.5623
14696 0.106462 0.00025 6.95944 0.320319 0.466456 0.517431 8.96628 41.5581
268686 0.222232 0.00023 17.3693 0.552709 1.78672 1.95499 23.6274 294.202
345928 0.188607 0.00018 12.5226 0.468989 1.19419 2.12186 18.2012 496.281
1383712 0.388727 0.00019 27.0287 0.72169 2.45118 8.90629 44.4471 2597.27
EOD
set title 'table models, "GeoText" static'
plot $table using 1:2 with linespoints lw 2 pt 7 title 'outline mapping (slope 0.250)', $table using 1:3 with linespoints lw 2 pt 7 title 'curve generation (slope 0.027)', $table using 1:4 with linespoints lw 2 pt 7 title 'text generation (slope 0.250)', $table using 1:5 with linespoints lw 2 pt 7 title 'self-intersection (slope 0.158)', $table using 1:6 with linespoints lw 2 pt 7 title 'collision (slope 0.521)', $table using 1:7 with linespoints lw 2 pt 7 title 'output copy (slope 0.502)', $table using 1:8 with linespoints lw 2 pt 7 title 'total (slope 0.296)', $table using 1:9 with linespoints lw 2 dt 2 pt 5 lc rgb 'black' title 'Boolean baseline total (slope 0.733)'
unset multiplot
