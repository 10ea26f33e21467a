"""Files hexdual writes are read by meshio (an independent implementation) with the same points and hexes,
and files meshio writes are read by hexdual."""
import meshio
import numpy as np
import pytest

from reference import (assert_hexdual_reads_as_written, grid_hexes_as_coordinates, hexes_as_coordinates,
                       read_medit_by_hand)

GRID = (3, 2, 2)


def meshio_hexes(mesh):
    blocks = [block.data for block in mesh.cells if block.type == "hexahedron"]
    return np.concatenate(blocks) if blocks else np.zeros((0, 8), dtype=int)


@pytest.mark.parametrize("extension,extra", [(".mesh", []), (".vtk", []), (".vtk", ["--binary"]), (".vtu", []),
                                             (".msh", []), (".inp", [])])
def test_meshio_reads_what_hexdual_writes(hexdual, tmp_path, extension, extra):
    source = tmp_path / "grid.mesh"
    hexdual("generate", "grid", *GRID, "-o", source)
    out = tmp_path / f"grid{extension}"
    hexdual("convert", source, out, *extra)
    mesh = meshio.read(out)
    hexes = meshio_hexes(mesh)
    assert len(mesh.points) == (GRID[0] + 1) * (GRID[1] + 1) * (GRID[2] + 1)
    assert len(hexes) == GRID[0] * GRID[1] * GRID[2]
    assert hexes_as_coordinates(mesh.points, hexes) == grid_hexes_as_coordinates(*GRID)
    # Same corner order too: hexdual's own .mesh and the converted file list the same hexes in the same order.
    points, reference = read_medit_by_hand(source)
    np.testing.assert_allclose(mesh.points[hexes], points[reference])


def test_meshio_reads_a_msh_of_labelled_sides_with_its_hexes(hexdual, tmp_path):
    """Boundary-condition labels on the faces and none on the hexes: the hexes go into a physical volume of
    their own (meshio refuses a volume without one beside those with; Gmsh would not save its hexes), with
    a warning."""
    source = tmp_path / "sides.mesh"
    hexdual("generate", "grid", *GRID, "--label-sides", "-o", source)
    out = tmp_path / "sides.msh"
    result = hexdual("convert", source, out)
    assert "the hexes without a label (12) are written with label 1" in result.stderr
    mesh = meshio.read(out)
    assert len(meshio_hexes(mesh)) == GRID[0] * GRID[1] * GRID[2]
    physical = [tags for block, tags in zip(mesh.cells, mesh.cell_data["gmsh:physical"]) if block.type == "hexahedron"]
    assert sorted(set(np.concatenate(physical))) == [1]
    quads = [tags for block, tags in zip(mesh.cells, mesh.cell_data["gmsh:physical"]) if block.type == "quad"]
    assert sorted(set(np.concatenate(quads))) == [1, 2, 3, 4, 5, 6]


def jittered_meshio_mesh():
    """A 2 x 2 x 1 block with moved interior-free vertices, made with numpy alone."""
    rng = np.random.default_rng(7)
    index = lambda i, j, k: i + 3 * (j + 3 * k)
    points = np.array([[i, j, k] for k in range(2) for j in range(3) for i in range(3)], dtype=float)
    points += rng.uniform(-0.1, 0.1, points.shape)
    hexes = [[index(i, j, 0), index(i + 1, j, 0), index(i + 1, j + 1, 0), index(i, j + 1, 0),
              index(i, j, 1), index(i + 1, j, 1), index(i + 1, j + 1, 1), index(i, j + 1, 1)]
             for j in range(2) for i in range(2)]
    return meshio.Mesh(points, [("hexahedron", np.array(hexes))])


@pytest.mark.parametrize("extension,file_format", [(".mesh", "medit"), (".vtk", "vtk"), (".msh", "gmsh"),
                                                   (".inp", "abaqus")])
def test_hexdual_reads_what_meshio_writes(hexdual, tmp_path, extension, file_format):
    mesh = jittered_meshio_mesh()
    written = tmp_path / f"meshio{extension}"
    if file_format == "gmsh":
        meshio.write(written, mesh, file_format="gmsh", binary=False)
    elif file_format == "vtk":
        meshio.write(written, mesh, file_format="vtk", binary=False)
    else:
        meshio.write(written, mesh, file_format=file_format)
    assert_hexdual_reads_as_written(hexdual, written, mesh.points, meshio_hexes(mesh), tmp_path)


def test_hexdual_reads_binary_vtk_from_meshio(hexdual, tmp_path):
    mesh = jittered_meshio_mesh()
    written = tmp_path / "meshio_binary.vtk"
    meshio.write(written, mesh, file_format="vtk", binary=True)
    assert_hexdual_reads_as_written(hexdual, written, mesh.points, meshio_hexes(mesh), tmp_path)


def two_unit_cubes_in_a_row():
    """12 points and 2 hexes (VTK corner order): the unit cubes at x = 0 and x = 1."""
    points = np.array([[i, j, k] for k in range(2) for j in range(2) for i in range(3)], dtype=float)
    index = lambda i, j, k: i + 3 * (j + 2 * k)
    hexes = [[index(i, 0, 0), index(i + 1, 0, 0), index(i + 1, 1, 0), index(i, 1, 0),
              index(i, 0, 1), index(i + 1, 0, 1), index(i + 1, 1, 1), index(i, 1, 1)] for i in range(2)]
    return points, hexes


def test_labels_survive_the_lossless_format_and_an_atomic_pillow(hexdual, tmp_path):
    # meshio writes a 2 x 1 x 1 block with hex refs 4 and 9 and vertex refs 0..11; through .ovm and back
    # they are the same (meshio reads the result), and a (3,0) flip of hex 1 (AP, then FS) gives its
    # 7 hexes ref 9.
    points, hexes = two_unit_cubes_in_a_row()
    source = tmp_path / "block.mesh"
    meshio.write(source, meshio.Mesh(points, [("hexahedron", np.array(hexes))],
                                     point_data={"medit:ref": np.arange(12)},
                                     cell_data={"medit:ref": [np.array([4, 9])]}))
    lossless, back = tmp_path / "block.ovm", tmp_path / "back.mesh"
    hexdual("convert", source, lossless)
    hexdual("convert", lossless, back)
    mesh = meshio.read(back)
    assert list(mesh.cell_data["medit:ref"][0]) == [4, 9]
    assert list(mesh.point_data["medit:ref"]) == list(range(12))
    flipped = tmp_path / "flipped.mesh"
    hexdual("flip", source, "--from", "30", "--at", "hex@1.5,0.5,0.5", "-o", flipped)
    refs = sorted(int(r) for r in meshio.read(flipped).cell_data["medit:ref"][0])
    assert refs == [4] + [9] * 7


def test_a_medit_file_meshio_writes_with_two_hex_blocks_is_read_whole(hexdual, tmp_path):
    # meshio writes one Hexahedra section per cell block; hexdual reads them in order, with their refs.
    points, hexes = two_unit_cubes_in_a_row()
    source = tmp_path / "blocks.mesh"
    meshio.write(source, meshio.Mesh(points, [("hexahedron", np.array(hexes[:1])),
                                              ("hexahedron", np.array(hexes[1:]))],
                                     cell_data={"medit:ref": [np.array([3]), np.array([8])]}))
    assert open(source).read().count("Hexahedra") == 2
    info = hexdual.json("info", source, "--json")
    assert info["hexes"] == 2 and info["valid"]
    back = tmp_path / "back.mesh"
    hexdual("convert", source, back)
    assert list(meshio.read(back).cell_data["medit:ref"][0]) == [3, 8]


def test_binary_is_refused_for_formats_other_than_legacy_vtk(hexdual, tmp_path):
    source, out = tmp_path / "g.mesh", tmp_path / "g.msh"
    hexdual("generate", "grid", 1, 1, 1, "-o", source)
    result = hexdual("convert", source, out, "--binary", check=False)
    assert result.returncode == 2 and ".vtk" in result.stderr and not out.exists()
