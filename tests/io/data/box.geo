// A coarse all-hex box for the reader tests: tetrahedra subdivided into hexahedra, every element saved.
// Regenerate: gmsh -3 -format msh41 box.geo -o box.msh && gmsh -3 -format vtk box.geo -o box.vtk
// && gmsh -3 -format msh41 -part 2 box.geo -o box_partitioned.msh
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 1, 2, 1};
Physical Volume(7) = {1};
Mesh.MeshSizeMin = 0.7;
Mesh.MeshSizeMax = 0.7;
Mesh.SubdivisionAlgorithm = 2;
Mesh.SaveAll = 1;
