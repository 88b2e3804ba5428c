# Hoffman failure surface of T300/1034-C (design.md section 3) for the seed's
# Yc = Zc = 26.8 MPa and for Yc = Zc = 268 MPa. Run: gnuplot hoffman_surface.gp
# (writes hoffman_surface.png). Stresses in MPa; f = 1 is the initial surface.
Xt = 1730.; Xc = 1380.; Yt = 66.5; Zt = 66.5; S12 = 133.7
x(Yc) = 1./(Xt*Xc)
y(Yc) = 1./(Yt*Yc)
C1(Yc) = 0.5*(2.*y(Yc) - x(Yc))
C2(Yc) = 0.5*x(Yc)
C3(Yc) = 0.5*x(Yc)
C4 = 1./Xt - 1./Xc
C5(Yc) = 1./Yt - 1./Yc
# s11 = s33 = 0 (s22 - s12 plane)
f_a(s2, t, Yc) = (C1(Yc) + C3(Yc))*s2**2 + C5(Yc)*s2 + (t/S12)**2
# s11 = 0 (s22 - s33 plane, s12 = 0)
f_b(s2, s3, Yc) = C1(Yc)*(s2 - s3)**2 + C2(Yc)*s3**2 + C3(Yc)*s2**2 \
                  + C5(Yc)*(s2 + s3)
# s11 - s22 plane (s33 = 0, s12 = 0)
f_c(s1, s2, Yc) = C2(Yc)*s1**2 + C3(Yc)*(s1 - s2)**2 + C1(Yc)*s2**2 \
                  + C4*s1 + C5(Yc)*s2

set contour base
set cntrparam levels discrete 1
unset surface
set view map
set isosamples 300, 300
set table 'a268.dat'
splot [-300:100][-200:200] f_a(x, y, 268.)
unset table
set table 'a26.dat'
splot [-300:100][-200:200] f_a(x, y, 26.8)
unset table
set table 'b268.dat'
splot [-400:400][-400:400] f_b(x, y, 268.)
unset table
set table 'b26.dat'
splot [-400:400][-400:400] f_b(x, y, 26.8)
unset table
set table 'c268.dat'
splot [-1700:2100][-300:100] f_c(x, y, 268.)
unset table
set table 'c26.dat'
splot [-1700:2100][-300:100] f_c(x, y, 26.8)
unset table

reset
set terminal pngcairo size 1500,500 font ",10"
set output 'hoffman_surface.png'
set multiplot layout 1,3 title "Hoffman surface f = 1, T300/1034-C (MPa)"
set grid
set key bottom right
set xlabel "sigma22"; set ylabel "sigma12"
set title "sigma11 = sigma33 = 0"
plot 'a26.dat' w l lw 2 t "Yc = 26.8", 'a268.dat' w l lw 2 dt 2 t "Yc = 268"
set xlabel "sigma22"; set ylabel "sigma33"
set title "sigma11 = 0, shear = 0: elongated along s22 = s33"
set size ratio -1
plot 'b26.dat' w l lw 2 t "Yc = 26.8", 'b268.dat' w l lw 2 dt 2 t "Yc = 268"
set size noratio
set xlabel "sigma11"; set ylabel "sigma22"
set title "sigma33 = 0, shear = 0"
plot 'c26.dat' w l lw 2 t "Yc = 26.8", 'c268.dat' w l lw 2 dt 2 t "Yc = 268"
unset multiplot
system('rm -f a26.dat a268.dat b26.dat b268.dat c26.dat c268.dat')
