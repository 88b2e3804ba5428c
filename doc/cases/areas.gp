# Delaminated and opened crack area over time from a run's statistics.csv
# (columns time_s, delaminated_area_mm2, opened_crack_area_mm2), times 4 for
# a quarter model (factor = 4).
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
plot csv skip 1 using ($2 * 1e6):(factor * $11) with lines lw 2 \
       title 'delaminated (sum over interfaces)', \
     csv skip 1 using ($2 * 1e6):(factor * $12) with lines lw 2 \
       title 'opened crack faces (sum over plies)'
