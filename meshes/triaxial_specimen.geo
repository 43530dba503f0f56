// Cylindrical triaxial specimen, D = 38 mm, H = 76 mm [m], axis z, base at
// z = 0; hexahedral O-grid (square core + 4 curved blocks).
// Boundary ids as femxdem's cylinder generator: 0 hull, 1 bottom (z=0),
// 2 top (z=H); material id 0.
// gmsh -3 -format msh22 triaxial_specimen.geo -o triaxial_specimen.msh
R = 0.019; H = 0.076;
a = 0.5 * R / Sqrt(2);          // half side of the core square
nc = 5;                          // nodes along a core edge (16 segments around)
nr = 3;                          // nodes across the ring
nz = 8;                          // layers along the axis
Point(1) = {0, 0, 0};
Point(2) = { a,  a, 0}; Point(3) = {-a,  a, 0}; Point(4) = {-a, -a, 0}; Point(5) = { a, -a, 0};
c = R / Sqrt(2);
Point(6) = { c,  c, 0}; Point(7) = {-c,  c, 0}; Point(8) = {-c, -c, 0}; Point(9) = { c, -c, 0};
Line(1) = {2, 3}; Line(2) = {3, 4}; Line(3) = {4, 5}; Line(4) = {5, 2};
Circle(5) = {6, 1, 7}; Circle(6) = {7, 1, 8}; Circle(7) = {8, 1, 9}; Circle(8) = {9, 1, 6};
Line(9) = {2, 6}; Line(10) = {3, 7}; Line(11) = {4, 8}; Line(12) = {5, 9};
Curve Loop(1) = {1, 2, 3, 4};      Plane Surface(1) = {1};
Curve Loop(2) = {9, 5, -10, -1};   Plane Surface(2) = {2};
Curve Loop(3) = {10, 6, -11, -2};  Plane Surface(3) = {3};
Curve Loop(4) = {11, 7, -12, -3};  Plane Surface(4) = {4};
Curve Loop(5) = {12, 8, -9, -4};   Plane Surface(5) = {5};
Transfinite Curve{1, 2, 3, 4, 5, 6, 7, 8} = nc;
Transfinite Curve{9, 10, 11, 12} = nr;
Transfinite Surface{1, 2, 3, 4, 5};
Recombine Surface{1, 2, 3, 4, 5};
e1[] = Extrude {0, 0, H} { Surface{1}; Layers{nz}; Recombine; };
e2[] = Extrude {0, 0, H} { Surface{2}; Layers{nz}; Recombine; };
e3[] = Extrude {0, 0, H} { Surface{3}; Layers{nz}; Recombine; };
e4[] = Extrude {0, 0, H} { Surface{4}; Layers{nz}; Recombine; };
e5[] = Extrude {0, 0, H} { Surface{5}; Layers{nz}; Recombine; };
// For the ring blocks the curve loop is {radial, arc, -radial, -core}: the
// extruded side along the arc is element [3].
Physical Surface(1) = {1, 2, 3, 4, 5};
Physical Surface(2) = {e1[0], e2[0], e3[0], e4[0], e5[0]};
Physical Surface(0) = {e2[3], e3[3], e4[3], e5[3]};
Physical Volume(0) = {e1[1], e2[1], e3[1], e4[1], e5[1]};
