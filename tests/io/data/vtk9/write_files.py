"""Writes the legacy VTK files of this folder with VTK's own writer (Debian's python3-vtk9, VTK 9.1): four
hexes in a 2 x 2 x 1 block with cell labels 5..8 and the arrays VTK writes with type names that other
writers do not use (vtkIdType, signed_char, string, the strings with a component name and so a METADATA
block) plus a 3-component point array with component names (another METADATA block), in file versions 4.2 and 5.1, ASCII and BINARY. Run from this folder."""
import vtk

points = vtk.vtkPoints()
for k in range(2):
    for j in range(3):
        for i in range(3):
            points.InsertNextPoint(i, j, k)
grid = vtk.vtkUnstructuredGrid()
grid.SetPoints(points)


def corner(i, j, k):
    return i + 3 * (j + 3 * k)


for j in range(2):
    for i in range(2):
        hexahedron = vtk.vtkHexahedron()
        ring = [(i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)]
        for n, (a, b) in enumerate(ring + ring):
            hexahedron.GetPointIds().SetId(n, corner(a, b, 0 if n < 4 else 1))
        grid.InsertNextCell(hexahedron.GetCellType(), hexahedron.GetPointIds())


def cell_array(array, name, values):
    array.SetName(name)
    for value in values:
        array.InsertNextValue(value)
    grid.GetCellData().AddArray(array)


cell_array(vtk.vtkIntArray(), "label", [5, 6, 7, 8])
cell_array(vtk.vtkIdTypeArray(), "vtkOriginalCellIds", range(4))
cell_array(vtk.vtkSignedCharArray(), "flags", range(4))
names = vtk.vtkStringArray()
names.SetComponentName(0, "name")  # makes VTK write a METADATA block after the strings
cell_array(names, "names", ["hex 0", "", "hex 2", "hex 3"])  # an empty string is an empty line in ASCII
displacement = vtk.vtkDoubleArray()
displacement.SetName("disp")
displacement.SetNumberOfComponents(3)
for c, name in enumerate(("dx", "dy", "dz")):
    displacement.SetComponentName(c, name)
for p in range(18):
    displacement.InsertNextTuple3(p, p, p)
grid.GetPointData().AddArray(displacement)

for version in (42, 51):
    for binary in (False, True):
        writer = vtk.vtkUnstructuredGridWriter()
        writer.SetInputData(grid)
        writer.SetFileName(f"vtk{version}_{'binary' if binary else 'ascii'}.vtk")
        writer.SetFileVersion(version)
        if binary:
            writer.SetFileTypeToBinary()
        writer.Write()
