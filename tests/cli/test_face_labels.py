"""Quad labels (a boundary face's boundary condition or named surface) checked against meshio, an
independent implementation: files meshio writes with labelled quad cells are read by hexdual with those
labels, and meshio reads hexdual's output with the quads and labels of the mesh meshio wrote first. The
reference labels are the ones written here, never hexdual's own output."""
import subprocess

import meshio
import numpy as np
import pytest

# Two unit cubes in a row along x, points numbered i fastest (i in 0..2), then j, then k.
POINTS = np.array([[i, j, k] for k in range(2) for j in range(2) for i in range(3)], dtype=float)


def index(i, j, k):
    return i + 3 * (j + 2 * k)


HEXES = np.array([[index(i, 0, 0), index(i + 1, 0, 0), index(i + 1, 1, 0), index(i, 1, 0),
                   index(i, 0, 1), index(i + 1, 0, 1), index(i + 1, 1, 1), index(i, 1, 1)] for i in range(2)])
HEX_LABELS = np.array([1, 2])
# Boundary faces, in either orientation: x = 0 (label 11), x = 2 (label 12), the tops of both cubes (13).
QUADS = np.array([[index(0, 0, 0), index(0, 1, 0), index(0, 1, 1), index(0, 0, 1)],
                  [index(2, 0, 0), index(2, 0, 1), index(2, 1, 1), index(2, 1, 0)],
                  [index(0, 0, 1), index(1, 0, 1), index(1, 1, 1), index(0, 1, 1)],
                  [index(2, 1, 1), index(1, 1, 1), index(1, 0, 1), index(2, 0, 1)]])
QUAD_LABELS = np.array([11, 12, 13, 13])


def by_coordinates(points, quads, labels):
    """{the quad's corner coordinates, sorted: label}, so that point numbering does not matter."""
    return {tuple(sorted(tuple(points[p]) for p in quad)): int(label) for quad, label in zip(quads, labels)}


EXPECTED = by_coordinates(POINTS, QUADS, QUAD_LABELS)


def blocks_of(mesh, cell_type, key):
    cells = [block.data for block in mesh.cells if block.type == cell_type]
    labels = [mesh.cell_data[key][i] for i, block in enumerate(mesh.cells) if block.type == cell_type]
    if not cells:
        return np.zeros((0, 8 if cell_type == "hexahedron" else 4), dtype=int), np.zeros(0, dtype=int)
    return np.concatenate(cells), np.concatenate(labels)


def label_key(path):
    return "gmsh:physical" if str(path).endswith(".msh") else "label"


def meshio_face_labels(path):
    mesh = meshio.read(path)
    quads, labels = blocks_of(mesh, "quad", label_key(path))
    hexes, hex_labels = blocks_of(mesh, "hexahedron", label_key(path))
    assert len(hexes) == 2
    assert sorted(hex_labels.astype(int)) == [1, 2]
    return by_coordinates(mesh.points, quads, labels)


def write_with_meshio(path, file_format, binary=False):
    """The two cubes and their labelled quads as meshio writes them in `file_format`."""
    cells = [("hexahedron", HEXES), ("quad", QUADS)]
    if file_format == "vtk":
        mesh = meshio.Mesh(POINTS, cells, cell_data={"label": [HEX_LABELS, QUAD_LABELS]})
        meshio.write(path, mesh, file_format="vtk", binary=binary)
    else:
        # Gmsh: one quad block per surface entity, each in the physical group of its label, and every entity
        # owning a node (meshio writes $Entities from the nodes' entities).
        cells = [("hexahedron", HEXES[:1]), ("hexahedron", HEXES[1:]), ("quad", QUADS[:1]), ("quad", QUADS[1:2]),
                 ("quad", QUADS[2:])]
        physical = [HEX_LABELS[:1], HEX_LABELS[1:], QUAD_LABELS[:1], QUAD_LABELS[1:2], QUAD_LABELS[2:]]
        geometrical = [np.array([1]), np.array([2]), np.array([1]), np.array([2]), np.array([3, 3])]
        dim_tags = np.array([[3, 1]] * len(POINTS))
        dim_tags[index(2, 1, 1)] = [3, 2]
        dim_tags[index(0, 0, 0)] = [2, 1]
        dim_tags[index(2, 0, 0)] = [2, 2]
        dim_tags[index(1, 0, 1)] = [2, 3]
        mesh = meshio.Mesh(POINTS, cells, point_data={"gmsh:dim_tags": dim_tags},
                           cell_data={"gmsh:physical": physical, "gmsh:geometrical": geometrical})
        meshio.write(path, mesh, file_format="gmsh", binary=False)


@pytest.mark.parametrize("name,file_format,binary", [("in.vtk", "vtk", False), ("in.vtk", "vtk", True),
                                                     ("in.msh", "gmsh", False)])
def test_hexdual_reads_the_face_labels_meshio_writes(hexdual, tmp_path, name, file_format, binary):
    written = tmp_path / name
    write_with_meshio(written, file_format, binary)
    # What hexdual read, seen through a file of another format that meshio reads.
    out = tmp_path / ("out.msh" if file_format != "gmsh" else "out.vtk")
    result = hexdual("convert", written, out)
    assert "face-not-on-mesh" not in result.stdout + result.stderr
    assert meshio_face_labels(out) == EXPECTED


@pytest.mark.parametrize("name,extra", [("out.vtk", []), ("out.vtk", ["--binary"]), ("out.vtu", []),
                                        ("out.msh", [])])
def test_meshio_reads_the_face_labels_hexdual_writes(hexdual, tmp_path, name, extra):
    source = tmp_path / "in.vtk"
    write_with_meshio(source, "vtk")
    out = tmp_path / name
    hexdual("convert", source, out, *extra)
    assert meshio_face_labels(out) == EXPECTED


def test_hex_labels_only_write_no_quads(hexdual, tmp_path):
    source = tmp_path / "in.vtk"
    meshio.write(source, meshio.Mesh(POINTS, [("hexahedron", HEXES)], cell_data={"label": [HEX_LABELS]}),
                 binary=False)
    for name in ("out.vtk", "out.vtu", "out.msh"):
        hexdual("convert", source, tmp_path / name)
        assert {block.type for block in meshio.read(tmp_path / name).cells} == {"hexahedron"}


def test_gmsh_loads_the_face_labels_hexdual_writes(hexdual, tmp_path):
    source = tmp_path / "in.vtk"
    write_with_meshio(source, "vtk")
    out = tmp_path / "out.msh"
    hexdual("convert", source, out)
    again = tmp_path / "again.msh"
    try:
        subprocess.run(["gmsh", "-0", str(out), "-format", "msh41", "-save_all", "-o", str(again)], check=True,
                       capture_output=True, timeout=120)
    except FileNotFoundError:
        pytest.skip("no gmsh")
    assert meshio_face_labels(again) == EXPECTED
