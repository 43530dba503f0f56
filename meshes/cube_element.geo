// One hexahedron, the unit cube [0,1]^3 [m]. Boundary ids as deal.II's
// colorized box: 0 x=0, 1 x=1, 2 y=0, 3 y=1, 4 z=0, 5 z=1; material id 0.
// gmsh -3 -format msh22 cube_element.geo -o cube_element.msh
Point(1) = {0, 0, 0}; Point(2) = {1, 0, 0}; Point(3) = {1, 1, 0}; Point(4) = {0, 1, 0};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
Transfinite Curve{1, 2, 3, 4} = 2;
Transfinite Surface{1};
Recombine Surface{1};
out[] = Extrude {0, 0, 1} { Surface{1}; Layers{1}; Recombine; };
// out[0] top, out[1] volume, out[2..5] sides along lines 1..4 (y=0, x=1, y=1, x=0)
Physical Surface(4) = {1};
Physical Surface(5) = {out[0]};
Physical Surface(2) = {out[2]};
Physical Surface(1) = {out[3]};
Physical Surface(3) = {out[4]};
Physical Surface(0) = {out[5]};
Physical Volume(0) = {out[1]};
