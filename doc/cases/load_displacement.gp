# Load-displacement curve of a run with Path following = load point, from
# its statistics.csv (columns load_y_N and load_point_displacement_mm).
# Usage (gnuplot is the Debian package gnuplot-nox):
#   gnuplot -e "csv='output/bend_120/statistics.csv'; png='bend.png'" \
#     doc/cases/load_displacement.gp
# Several runs: csv2 and label/label2 add a second curve.
if (!exists("csv")) csv = 'output/bend_120/statistics.csv'
if (!exists("png")) png = 'load_displacement.png'
if (!exists("label")) label = 'plyfrac'
set datafile separator ','
set terminal pngcairo size 900,600 noenhanced
set output png
set xlabel 'load point displacement along the load (mm)'
set ylabel 'load (N)'
set grid
set key top left
# Column numbers from the header line.
col(name) = system("head -1 " . csv . " | tr ',' '\\n' | grep -n -x " . name . " | cut -d: -f1") + 0
cx = col('load_point_displacement_mm')
cy = col('load_y_N')
if (exists("csv2")) {
  plot csv using (column(cx)):(-column(cy)) every ::1 with linespoints pt 7 ps 0.5 title label, \
       csv2 using (column(cx)):(-column(cy)) every ::1 with linespoints pt 5 ps 0.5 title label2
} else {
  plot csv using (column(cx)):(-column(cy)) every ::1 with linespoints pt 7 ps 0.5 title label
}
