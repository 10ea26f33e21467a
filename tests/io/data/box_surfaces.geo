// A 3 x 3 x 3 structured box whose faces are physical surfaces (boundary conditions), for the reader tests.
// Regenerate: gmsh -3 -format msh41 box_surfaces.geo -o box_surfaces.msh
// && gmsh -3 -format msh41 -part 2 box_surfaces.geo -o box_surfaces_partitioned.msh
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 1, 2, 1};
Transfinite Curve{:} = 4;
Transfinite Surface{:};
Recombine Surface{:};
Transfinite Volume{1};
Physical Surface(10) = {1};
Physical Surface(20) = {2};
Physical Surface(30) = {3, 4};
Physical Surface(40) = {5};
Physical Volume(100) = {1};
