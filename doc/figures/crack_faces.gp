set terminal pngcairo size 1500,520 font ",11"
set output "/work/main/doc/figures/crack_faces.png"
set multiplot layout 1,3
h = 10./17
# Panel 1: the rule on a 45-degree crack (crack normal n, faces within 45
# degrees of it open: an L per cell; diagonal cells join into a staircase).
set title "rule: faces within 45° of the crack normal n open"
set size ratio -1
unset key
set xrange [-0.2:3.4]
set yrange [-0.2:3.4]
unset xtics; unset ytics
do for [i=0:3] {
  set arrow from i,0 to i,3 nohead lc rgb "grey70" lw 1 back
  set arrow from 0,i to 3,i nohead lc rgb "grey70" lw 1 back
}
do for [k=0:2] {
  set arrow from k,k to k+1,k nohead lc rgb "red" lw 4 front
  set arrow from k+1,k to k+1,k+1 nohead lc rgb "red" lw 4 front
  set object circle at k+0.5,k+0.5 size 0.04 fc rgb "black" fs solid front
  set arrow from k+0.5,k+0.5 to k+0.5+0.3,k+0.5-0.3 head lc rgb "black" lw 2 front
  set label "n" at k+0.85,k+0.15 front
}
set arrow from -0.1,-0.1 to 3.2,3.2 nohead dt 2 lc rgb "blue" lw 1.5 front
set label "fibres / crack plane" at 1.7,2.9 tc rgb "blue" front
plot NaN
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
plot "seg90.dat" with lines lc rgb "red" lw 3, \
     "lam90.dat" with lines lc rgb "blue" lw 3
set title "45° ply: opened faces zig-zag (principal axis 63°)"
set samples 400
plot for [c=-9:9] x + c dt 3 lc rgb "#7799cc" lw 1, \
     "seg45.dat" with lines lc rgb "red" lw 3, \
     "lam45.dat" with lines lc rgb "blue" lw 3
unset multiplot
