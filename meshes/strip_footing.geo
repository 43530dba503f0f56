// Strip footing on a cemented layer, plane strain: half-width model by
// symmetry, 1 m wide (x) x 0.5 m deep (z) x 0.05 m thick (y, one element)
// [m]; footing half-width B/2 = 0.1 m at x in [0, 0.1] on the top.
// Boundary ids: 0 x=0 (symmetry), 1 x=1 (far side), 2 y=0, 3 y=T (plane
// strain), 4 z=0 (base), 5 z=0.5 free top, 6 footing (top, x <= 0.1).
// Cells are graded towards the footing. Material id 0.
// gmsh -3 -format msh22 strip_footing.geo -o strip_footing.msh
L = 1.0; D = 0.5; T = 0.05; b = 0.1;
Point(1) = {0, 0, 0}; Point(2) = {b, 0, 0}; Point(3) = {L, 0, 0};
Point(4) = {L, 0, D}; Point(5) = {b, 0, D}; Point(6) = {0, 0, D};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 5};
Line(5) = {5, 6}; Line(6) = {6, 1}; Line(7) = {2, 5};
Curve Loop(1) = {1, 7, 5, 6}; Plane Surface(1) = {1};
Curve Loop(2) = {2, 3, 4, -7}; Plane Surface(2) = {2};
Transfinite Curve{1, 5} = 3;
Transfinite Curve{2} = 8 Using Progression 1.25;
Transfinite Curve{4} = 8 Using Progression 0.8;
Transfinite Curve{3, 7} = 7 Using Progression 0.8;
Transfinite Curve{6} = 7 Using Progression 1.25;
Transfinite Surface{1, 2};
Recombine Surface{1, 2};
o1[] = Extrude {0, T, 0} { Surface{1}; Layers{1}; Recombine; };
o2[] = Extrude {0, T, 0} { Surface{2}; Layers{1}; Recombine; };
// o1: [2] along line 1 (base), [3] line 7 (interface), [4] line 5 (footing), [5] line 6 (x=0)
// o2: [2] line 2 (base), [3] line 3 (x=L), [4] line 4 (top), [5] line -7 (interface)
Physical Surface(2) = {1, 2};
Physical Surface(3) = {o1[0], o2[0]};
Physical Surface(4) = {o1[2], o2[2]};
Physical Surface(0) = {o1[5]};
Physical Surface(1) = {o2[3]};
Physical Surface(5) = {o2[4]};
Physical Surface(6) = {o1[4]};
Physical Volume(0) = {o1[1], o2[1]};
