# C-scan view of a quarter-plate run: the interlaminar points past their
# onset (<base>_delamination_<NNNN>.csv, written with the fields; columns
# x_mm, y_mm, z_mm, damage, status, area_mm2) projected on the plate's
# plane and mirrored about the symmetry planes x = 0 and y = 0, coloured
# by damage (0 at onset, 1 fully delaminated; the largest over the
# interfaces is drawn last).
# Usage (gnuplot is the Debian package gnuplot-nox):
#   gnuplot -e "csv='output/plate_impact/solution_delamination_0005.csv'; \
#     png='cscan.png'; label='t = 10 us'" doc/cases/cscan.gp
if (!exists("csv")) csv = 'output/plate_impact/solution_delamination_0005.csv'
if (!exists("png")) png = 'cscan.png'
if (!exists("label")) label = csv
if (!exists("half")) half = 10
set datafile separator ','
set terminal pngcairo size 700,640 noenhanced
set output png
set title label
set xlabel 'x (mm)'
set ylabel 'y (mm)'
set size ratio -1
set xrange [-half:half]
set yrange [-half:half]
set cbrange [0:1]
set cblabel 'damage'
set palette defined (0 '#ffe000', 0.5 '#ff6000', 1 '#a00000')
set grid
plot for [sx in "1 -1"] for [sy in "1 -1"] \
  csv skip 1 using (sx * $1):(sy * $2):4 with points pt 5 ps 1.2 \
  palette notitle
