# Map of the softening ply points of one field output (the
# <base>_fracture_<NNNN>.csv written with the fields; columns x_mm, y_mm,
# ..., fracture_indicator), coloured by the fracture indicator (0 at the
# peak of the softening law, 1 fully softened). For the bend the arcs
# r = 10, 11, 12, 13 mm (surfaces and 0/90 interfaces) are drawn.
# Usage (gnuplot is the Debian package gnuplot-nox):
#   gnuplot -e "csv='output/bend_120/solution_fracture_0005.csv'; \
#     png='fracture.png'; label='step 25'" doc/cases/fracture_map.gp
if (!exists("csv")) csv = 'output/bend_120/solution_fracture_0005.csv'
if (!exists("png")) png = 'fracture.png'
if (!exists("label")) label = csv
if (!exists("xmin")) xmin = 4
if (!exists("xmax")) xmax = 14
if (!exists("ymin")) ymin = -0.5
if (!exists("ymax")) ymax = 12
set datafile separator ','
set terminal pngcairo size 800,800 noenhanced
set output png
set title label
set xlabel 'x (mm)'
set ylabel 'y (mm)'
set size ratio -1
set xrange [xmin:xmax]
set yrange [ymin:ymax]
if (!exists("cbmax")) cbmax = 1
set cbrange [0:cbmax]
set cblabel 'fracture indicator'
set palette defined (0 '#ffe000', 0.5 '#ff6000', 1 '#a00000')
set parametric
set trange [0:2*pi/3]
set key off
plot 10*cos(t), 10*sin(t) lc rgb '#808080' dt 1, \
     11*cos(t), 11*sin(t) lc rgb '#808080' dt 2, \
     12*cos(t), 12*sin(t) lc rgb '#808080' dt 2, \
     13*cos(t), 13*sin(t) lc rgb '#808080' dt 1, \
     csv using 1:2:5 every ::1 with points pt 5 ps 0.6 lc palette
