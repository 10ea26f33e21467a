"""hexdual apply with pillow and pillow-boundary: sets by label and by box, checked with meshio."""
import meshio
import numpy as np


def labelled_grid(hexdual, tmp_path):
    """A 4x4x4 grid whose bottom layer is material 2, written by meshio (MEDIT refs)."""
    grid = tmp_path / "grid.mesh"
    hexdual("generate", "grid", 4, 4, 4, "-o", grid)
    mesh = meshio.read(grid)
    hexes = mesh.cells_dict["hexahedron"]
    centroid_z = mesh.points[hexes].mean(axis=1)[:, 2]
    labelled = tmp_path / "labelled.mesh"
    meshio.write(labelled, meshio.Mesh(mesh.points, [("hexahedron", hexes)],
                                       cell_data={"medit:ref": [np.where(centroid_z < 1, 2, 1)]}))
    return labelled


def test_pillow_of_a_material_adds_a_layer_of_its_label(hexdual, tmp_path):
    out = tmp_path / "out.mesh"
    hexdual("apply", labelled_grid(hexdual, tmp_path), "-o", out, "--op", "pillow label=2")
    mesh = meshio.read(out)
    # The bottom layer's 16 faces toward the layer above get a hex each, on 25 copies of their vertices.
    assert len(mesh.points) == 125 + 25
    assert len(mesh.cells_dict["hexahedron"]) == 64 + 16
    refs = mesh.cell_data_dict["medit:ref"]["hexahedron"]
    assert (refs == 2).sum() == 16 + 16
    # The copies on the sides stay there: every point is still in the box.
    assert mesh.points.min() >= 0 and mesh.points.max() <= 4
    assert hexdual.json("info", out, "--json")["valid"]


def test_pillow_boundary_of_a_box_with_smoothing_is_valid(hexdual, tmp_path):
    grid = tmp_path / "grid.mesh"
    hexdual("generate", "grid", 3, 3, 3, "-o", grid)
    out = tmp_path / "out.vtk"
    hexdual("apply", grid, "-o", out, "--op", "pillow-boundary box=0,0,0,3,3,3", "--smooth")
    info = hexdual.json("info", out, "--json")
    assert info["hexes"] == 27 + 54  # one hex on each of the 54 boundary quads
    assert info["boundary_quads"] == 54 and info["valid"]
    assert len(meshio.read(out).cells_dict["hexahedron"]) == 81


def test_a_pillow_that_would_pinch_names_the_vertex_and_writes_nothing(hexdual, tmp_path):
    grid = tmp_path / "grid.mesh"
    hexdual("generate", "grid", 2, 2, 2, "-o", grid)
    out = tmp_path / "out.mesh"
    # Six of the eight hexes around the centre, all but two opposite ones: an annulus around it.
    six = " ".join(f"hex:{i}" for i in range(1, 7))
    result = hexdual("apply", grid, "-o", out, "--op", "pillow " + six, check=False)
    assert result.returncode == 1
    assert "disk-at-vertex" in result.stderr and "vertex 13" in result.stderr
    assert not out.exists()
    result = hexdual("apply", grid, "-o", out, "--op", "pillow label=5", check=False)
    assert result.returncode == 1 and "names no hex" in result.stderr
    result = hexdual("apply", grid, "-o", out, "--op", "pillow", check=False)
    assert result.returncode == 2 and "give the hexes" in result.stderr
    assert not out.exists()


def test_extract_sheet_takes_a_pillow_back_and_a_layer_out(hexdual, tmp_path):
    grid = tmp_path / "grid.mesh"
    hexdual("generate", "grid", 3, 3, 3, "-o", grid)
    back = tmp_path / "back.mesh"
    hexdual("apply", grid, "-o", back, "--op", "pillow hex@1.5,1.5,1.5", "--op", "extract-sheet edge@1.1,1.1,1.1")
    assert hexdual("compare", back, grid, "--fix-boundary").returncode == 0
    thinner = tmp_path / "thinner.mesh"
    hexdual("apply", grid, "-o", thinner, "--op", "extract-sheet edge@0,0,1.5")  # the layer 1 < z < 2
    mesh = meshio.read(thinner)
    assert len(mesh.cells_dict["hexahedron"]) == 18 and len(mesh.points) == 48
    assert sorted(set(np.round(mesh.points[:, 2], 9))) == [0, 1.5, 3]
    result = hexdual("apply", grid, "-o", tmp_path / "x.mesh", "--op", "extract-sheet edge:999", check=False)
    assert result.returncode == 1 and "does not exist" in result.stderr
