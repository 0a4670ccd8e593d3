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
14696 0.179701 0.000181 10.7878 0.59016 0.11061 0.621261 13.2139 57.638
19816 0.202265 0.00035 11.1015 0.640005 0.112683 0.712744 13.8193 NaN
35176 0.186224 0.00023 10.8711 0.587837 0.109281 0.824227 13.6595 NaN
96616 0.180214 0.00018 10.296 0.575035 0.107867 1.18868 13.3011 NaN
342376 0.188227 0.00017 10.8512 0.606732 0.111302 2.77189 15.4917 NaN
1325416 0.212595 0.00018 11.0317 0.587585 0.110018 271.828 284.912 NaN
EOD
set title 'bunny + far component, "GeoText" dynamic'
plot $far using 1:2 with linespoints lw 2 pt 7 title 'outline mapping (slope 0.020)', $far using 1:3 with linespoints lw 2 pt 7 title 'curve generation (slope -0.084)', $far using 1:4 with linespoints lw 2 pt 7 title 'text generation (slope 0.001)', $far using 1:5 with linespoints lw 2 pt 7 title 'self-intersection (slope -0.006)', $far using 1:6 with linespoints lw 2 pt 7 title 'collision (slope -0.002)', $far using 1:7 with linespoints lw 2 pt 7 title 'output copy (slope 1.17)', $far using 1:8 with linespoints lw 2 pt 7 title 'total (slope 0.547)', NaN notitle
$table << EOD
3072 0.149403 0.000441 11.617 0.643013 0.104668 0.817053 14.059 44.6282
14696 0.152651 0.000191 10.7894 0.575214 0.59926 0.673 13.7375 57.638
268686 0.375244 0.000471 29.1048 1.1425 2.59949 2.83065 39.4113 705.227
345928 0.388959 0.000492 29.3054 1.27396 2.29456 4.17625 42.3665 1146.98
1383712 0.642633 0.000551 51.8991 1.45064 4.00769 180.557 251.817 4330.05
EOD
set title 'table models, "GeoText" static'
plot $table using 1:2 with linespoints lw 2 pt 7 title 'outline mapping (slope 0.249)', $table using 1:3 with linespoints lw 2 pt 7 title 'curve generation (slope 0.093)', $table using 1:4 with linespoints lw 2 pt 7 title 'text generation (slope 0.258)', $table using 1:5 with linespoints lw 2 pt 7 title 'self-intersection (slope 0.158)', $table using 1:6 with linespoints lw 2 pt 7 title 'collision (slope 0.576)', $table using 1:7 with linespoints lw 2 pt 7 title 'output copy (slope 0.742)', $table using 1:8 with linespoints lw 2 pt 7 title 'total (slope 0.419)', $table using 1:9 with linespoints lw 2 dt 2 pt 5 lc rgb 'black' title 'Boolean baseline total (slope 0.773)'
unset multiplot
