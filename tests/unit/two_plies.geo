// Two plies (0.5 mm and 1 mm) of a 10 mm strip, quads; physical groups:
// surfaces 1 (bottom ply) and 2 (top ply), lines 10 (x = 0), 11 (x = 10).
Point(1) = {0, 0, 0}; Point(2) = {10, 0, 0}; Point(3) = {10, 0.5, 0};
Point(4) = {0, 0.5, 0}; Point(5) = {10, 1.5, 0}; Point(6) = {0, 1.5, 0};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Line(5) = {3, 5}; Line(6) = {5, 6}; Line(7) = {6, 4};
Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};
Curve Loop(2) = {-3, 5, 6, 7}; Plane Surface(2) = {2};
Transfinite Curve{1, 3, 6} = 11; Transfinite Curve{2, 4} = 2;
Transfinite Curve{5, 7} = 3;
Transfinite Surface{1, 2}; Recombine Surface{1, 2};
Physical Surface(1) = {1}; Physical Surface(2) = {2};
Physical Curve(10) = {4, 7}; Physical Curve(11) = {2, 5};
