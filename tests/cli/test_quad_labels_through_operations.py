"""Boundary-face labels (MEDIT Quadrilaterals refs: boundary conditions) through hexdual: info counts them,
a flip at the boundary keeps each on its face, and meshio (an independent reader) sees them in the output.
A label that an operation cannot carry is warned about."""
import meshio
import numpy as np

# A 2x1x1 block, by hand: its x = 0 face has ref 3, its x = 2 face ref 4, the interior face x = 1 ref 7.
BLOCK = """MeshVersionFormatted 2
Dimension 3
Vertices
12
0 0 0 0
1 0 0 0
2 0 0 0
0 1 0 0
1 1 0 0
2 1 0 0
0 0 1 0
1 0 1 0
2 0 1 0
0 1 1 0
1 1 1 0
2 1 1 0
Hexahedra
2
1 2 5 4 7 8 11 10 1
2 3 6 5 8 9 12 11 1
Quadrilaterals
3
1 4 10 7 3
3 9 12 6 4
2 5 11 8 7
End
"""


def write_block(tmp_path):
    path = tmp_path / "block.mesh"
    path.write_text(BLOCK)
    return path


def labels_by_face_x(path):
    """meshio's view: {x of the quad's plane: its medit:ref} for every quad cell, all corners at one x."""
    mesh = meshio.read(path)
    labels = {}
    for block, refs in zip(mesh.cells, mesh.cell_data["medit:ref"]):
        if block.type != "quad":
            continue
        for quad, ref in zip(block.data, refs):
            xs = mesh.points[quad][:, 0]
            assert np.ptp(xs) == 0, "a labelled quad that is not an x = const face"
            labels[float(xs[0])] = int(ref)
    return labels


def test_info_counts_the_labels(hexdual, tmp_path):
    info = hexdual.json("info", write_block(tmp_path), "--json")
    assert info["labels"]["quads"] == {"3": 1, "4": 1, "7": 1}
    assert info["labels"]["hexes"] == {"1": 2}
    assert info["labels"]["interior_quads"] == 1  # the face x = 1 between the two hexes
    assert "medit Quadrilaterals" not in info["skipped"]


def test_a_flip_at_the_boundary_keeps_each_label_on_its_face(hexdual, tmp_path):
    out = tmp_path / "flipped.mesh"
    result = hexdual("flip", write_block(tmp_path), "--from", "30", "--at", "hex@0.5,0.5,0.5", "-o", out)
    assert "warning" not in result.stderr
    assert meshio.read(out).cells_dict["hexahedron"].shape == (8, 8)
    assert labels_by_face_x(out) == {0.0: 3, 2.0: 4, 1.0: 7}


def test_a_pillow_on_a_labelled_boundary_face_and_back_keeps_its_label(hexdual, tmp_path):
    out = tmp_path / "back.mesh"
    hexdual("apply", write_block(tmp_path), "-o", out, "--op", "ap quad@0,0.5,0.5",
            "--op", "ap-inverse hex:2")  # hex 2 and hex 3, the pillow, share their centroid
    assert labels_by_face_x(out) == {0.0: 3, 2.0: 4, 1.0: 7}


def test_a_label_an_operation_cannot_carry_is_warned_about(hexdual, tmp_path):
    out = tmp_path / "shrunk.mesh"
    result = hexdual("apply", write_block(tmp_path), "-o", out, "--op", "fs quad@1,0.5,0.5")
    assert "warning" in result.stderr and "1 labelled quad lost its label (7)" in result.stderr
    assert labels_by_face_x(out) == {0.0: 3, 2.0: 4}


def test_info_lists_the_first_labels_and_json_all_of_them(hexdual, tmp_path):
    # A 4 x 4 x 1 block written by meshio, its 16 bottom faces each with a label of its own (21..36).
    n = 4
    points = np.array([[i, j, k] for k in range(2) for j in range(n + 1) for i in range(n + 1)], dtype=float)
    at = lambda i, j, k: i + (n + 1) * (j + (n + 1) * k)  # noqa: E731
    hexes = [[at(i, j, 0), at(i + 1, j, 0), at(i + 1, j + 1, 0), at(i, j + 1, 0),
              at(i, j, 1), at(i + 1, j, 1), at(i + 1, j + 1, 1), at(i, j + 1, 1)] for j in range(n) for i in range(n)]
    bottoms = [[h[0], h[3], h[2], h[1]] for h in hexes]
    path = tmp_path / "block.mesh"
    meshio.write(path, meshio.Mesh(points, [("hexahedron", np.array(hexes)), ("quad", np.array(bottoms))],
                                   cell_data={"medit:ref": [np.zeros(16, dtype=int), np.arange(21, 37)]}))
    text = hexdual("info", path).stdout
    line = next(l for l in text.splitlines() if l.startswith("labels of quads"))
    assert "21: 1" in line and "32: 1" in line and "33: 1" not in line and "and 4 more labels" in line
    assert hexdual.json("info", path, "--json")["labels"]["quads"] == {str(label): 1 for label in range(21, 37)}
