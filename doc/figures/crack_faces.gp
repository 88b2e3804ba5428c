# The figure of doc/crack_faces.md. Data of panels 2 and 3: in an empty
# directory, PLYFRAC_FIGURE_DATA=1 build/tests/application/crack_faces.release/crack_faces.release
# writes seg90.dat and seg45.dat (the opened faces as segments, mm); run
# gnuplot on this file there.
set terminal pngcairo size 1500,520 font ",11"
set output "crack_faces.png"
set multiplot layout 1,3
h = 10./17
# Panel 1: crack tracking on a crack at 30 degrees to the mesh. The plane
# starts at the centre of cell (0,0); the cells it crosses (shaded)
# continue it; each opens its faces to neighbours whose centres lie on the
# other side of the plane (red): one connected staircase.
$rule << EOD
1 0
1 1

1 1
2 1

2 1
2 2

2 2
3 2

3 2
4 2

4 2
4 3

4 3
5 3

5 3
6 3
EOD
set title "tracking: faces between the two sides of the crack plane open"
set size ratio -1
unset key
set xrange [-0.2:6.2]
set yrange [-0.2:4.2]
unset xtics; unset ytics
crossed = "0 0 1 0 1 1 2 1 3 1 3 2 4 2 4 3 5 3"
do for [k=0:8] {
  i = word(crossed, 2*k+1) + 0
  j = word(crossed, 2*k+2) + 0
  set object (k+1) rect from i,j to i+1,j+1 fc rgb "#ffe9a8" fs solid 1 back
}
do for [i=0:6] { set arrow from i,0 to i,4 nohead lc rgb "grey70" lw 1 back }
do for [j=0:4] { set arrow from 0,j to 6,j nohead lc rgb "grey70" lw 1 back }
a = pi/6
set arrow from 0.5-0.6*cos(a),0.5-0.6*sin(a) to 0.5+6.2*cos(a),0.5+6.2*sin(a) nohead dt 2 lc rgb "blue" lw 1.5 front
set arrow from 0.5,0.5 to 0.5-0.5*sin(a),0.5+0.5*cos(a) head lc rgb "black" lw 2 front
set label "n" at 0.1,1.1 front
set label "crack plane (fibres)" at 3.3,3.7 tc rgb "blue" front
set object 20 circle at 0.5,0.5 size 0.05 fc rgb "black" fs solid front
plot $rule with lines lc rgb "red" lw 4
unset arrow; unset label; unset object
# Panels 2 and 3: the flawed plate of application/crack_faces.
set xrange [0:10]
set yrange [0:10]
set xtics 2; set ytics 2
set xlabel "x (mm), load along x"
set ylabel "y (mm)"
do for [i=0:17] {
  set arrow from i*h,0 to i*h,10 nohead lc rgb "grey85" lw 0.5 back
  set arrow from 0,i*h to 10,i*h nohead lc rgb "grey85" lw 0.5 back
}
set object 1 rect from 8*h,8*h to 9*h,9*h fc rgb "gold" fs solid 0.6 back
set title "90° ply (fibres along y): opened faces after 0.1125 mm"
plot "seg90.dat" with lines lc rgb "red" lw 3
set title "45° ply: opened faces (principal axis 48°; fibres dotted)"
set samples 400
plot for [c=-9:9] x + c dt 3 lc rgb "#7799cc" lw 1, \
     "seg45.dat" with lines lc rgb "red" lw 3
unset multiplot
