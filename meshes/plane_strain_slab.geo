// Plane-strain biaxial slab: 50 mm wide (x) x 100 mm high (z) x 5 mm thick
// (y, one element) [m]. Boundary ids as deal.II's colorized box: 0 x=0,
// 1 x=W, 2 y=0, 3 y=T (plane strain: fix y on 2 and 3), 4 z=0, 5 z=H.
// Material id 0 everywhere except one weak cell (material id 1) at the
// left edge, mid-height, that triggers the shear band.
// gmsh -3 -format msh22 plane_strain_slab.geo -o plane_strain_slab.msh
W = 0.05; H = 0.1; T = 0.005;
nx = 10; nz = 20;
Point(1) = {0, 0, 0}; Point(2) = {W, 0, 0}; Point(3) = {W, 0, H}; Point(4) = {0, 0, H};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
Transfinite Curve{1, 3} = nx + 1;
Transfinite Curve{2, 4} = nz + 1;
Transfinite Surface{1};
Recombine Surface{1};
out[] = Extrude {0, T, 0} { Surface{1}; Layers{1}; Recombine; };
Physical Surface(2) = {1};
Physical Surface(3) = {out[0]};
Physical Surface(4) = {out[2]};
Physical Surface(1) = {out[3]};
Physical Surface(5) = {out[4]};
Physical Surface(0) = {out[5]};
Physical Volume(0) = {out[1]};
