# Delaminated, damaged and opened crack area over time from a run's
# statistics.csv (columns time_s, delaminated_area_mm2, damaged_area_mm2,
# opened_crack_area_mm2, found by name), times 4 for a quarter model
# (factor = 4).
# Usage: gnuplot -e "csv='output/plate_impact/statistics.csv'; \
#   png='areas.png'; factor=4" doc/cases/areas.gp
if (!exists("csv")) csv = 'output/plate_impact/statistics.csv'
if (!exists("png")) png = 'areas.png'
if (!exists("factor")) factor = 4
set datafile separator ','
set terminal pngcairo size 800,500 noenhanced
set output png
set xlabel 't (us)'
set ylabel 'area of the whole plate (mm^2)'
set key top left
set grid
# Column numbers from the header line.
col(name) = system("head -1 " . csv . " | tr ',' '\\n' | grep -n -x " . name . " | cut -d: -f1") + 0
ct = col('time_s')
cd = col('delaminated_area_mm2')
cs = col('damaged_area_mm2')
co = col('opened_crack_area_mm2')
plot csv every ::1 using (column(ct) * 1e6):(factor * column(cd)) with lines lw 2 \
       title 'delaminated: failed interlaminar faces', \
     csv every ::1 using (column(ct) * 1e6):(factor * column(cs)) with lines lw 2 \
       title 'damaged: softening interlaminar faces', \
     csv every ::1 using (column(ct) * 1e6):(factor * column(co)) with lines lw 2 \
       title 'opened crack faces (sum over plies)'
