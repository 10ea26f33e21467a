"""Abaqus .inp checked against meshio, an independent reader and writer: meshio reads hexdual's .inp with
the points, hexes and named sets of the mesh written here, and hexdual reads the sets of a file meshio
wrote as labels. The reference values are the ones written here, never hexdual's own output. And gmsh's
.inp of a box with physical surfaces labels the same quads as gmsh's .msh of it."""
import pathlib
import pytest
import subprocess

import meshio
import numpy as np

# Two unit cubes in a row along x, points numbered i fastest (i in 0..2), then j, then k.
POINTS = np.array([[i, j, k] for k in range(2) for j in range(2) for i in range(3)], dtype=float)


def index(i, j, k):
    return i + 3 * (j + 2 * k)


HEXES = np.array([[index(i, 0, 0), index(i + 1, 0, 0), index(i + 1, 1, 0), index(i, 1, 0),
                   index(i, 0, 1), index(i + 1, 0, 1), index(i + 1, 1, 1), index(i, 1, 1)] for i in range(2)])
AT_X0 = [p for p in range(len(POINTS)) if POINTS[p][0] == 0]


def write_medit_by_hand(path, point_refs, hex_refs):
    lines = ["MeshVersionFormatted 2", "Dimension 3", "Vertices", str(len(POINTS))]
    lines += [f"{x} {y} {z} {ref}" for (x, y, z), ref in zip(POINTS, point_refs)]
    lines += ["Hexahedra", str(len(HEXES))]
    lines += [" ".join(str(c + 1) for c in hexa) + f" {ref}" for hexa, ref in zip(HEXES, hex_refs)]
    path.write_text("\n".join(lines + ["End"]) + "\n")


def read_medit_refs(path):
    """The refs of the vertices and hexes of a MEDIT file, read by hand."""
    tokens = path.read_text().split()
    point_refs, hex_refs, i = [], [], 0
    while i < len(tokens):
        word = tokens[i].lower()
        if word == "vertices":
            n = int(tokens[i + 1]); i += 2
            point_refs = [int(tokens[i + 4 * k + 3]) for k in range(n)]; i += 4 * n
        elif word == "hexahedra":
            n = int(tokens[i + 1]); i += 2
            hex_refs = [int(tokens[i + 9 * k + 8]) for k in range(n)]; i += 9 * n
        else:
            i += 1
    return point_refs, hex_refs


def test_meshio_reads_hexdual_inp_with_its_sets(hexdual, tmp_path):
    source = tmp_path / "two.mesh"
    write_medit_by_hand(source, [1 if p in AT_X0 else 0 for p in range(len(POINTS))], [3, 5])
    out = tmp_path / "two.inp"
    hexdual("convert", source, out)
    mesh = meshio.read(out)
    np.testing.assert_allclose(mesh.points, POINTS, rtol=0, atol=0)
    hexes = np.concatenate([block.data for block in mesh.cells if block.type == "hexahedron"])
    np.testing.assert_array_equal(hexes, HEXES)
    assert sorted(mesh.cell_sets) == ["LABEL_3", "LABEL_5"]
    assert [list(a) for a in mesh.cell_sets["LABEL_3"]] == [[0]]
    assert [list(a) for a in mesh.cell_sets["LABEL_5"]] == [[1]]
    assert sorted(mesh.point_sets["LABEL_1"]) == AT_X0


def test_hexdual_reads_meshio_sets_as_labels(hexdual, tmp_path):
    mesh = meshio.Mesh(POINTS, [("hexahedron", HEXES)], point_sets={"fixed": np.array(AT_X0)},
                       cell_sets={"steel": [np.array([1])], "all": [np.array([0, 1])]})
    written = tmp_path / "meshio.inp"
    meshio.write(written, mesh, file_format="abaqus")
    info = hexdual.json("info", written, "--json")
    # In file order, each kind from 1: element sets steel = 1, all = 2; node set fixed = 1.
    assert info["named_labels"] == {"element set steel (hexes)": 1, "element set all (hexes)": 2,
                                    "node set fixed (vertices)": 1}
    back = tmp_path / "back.mesh"
    converted = hexdual("convert", written, back)
    assert "labels of named sets:" in converted.stdout
    assert "element set steel (hexes) = 1" in converted.stdout
    point_refs, hex_refs = read_medit_refs(back)
    assert hex_refs == [2, 1]  # hex 1 is in steel, the smaller set
    assert point_refs == [1 if p in AT_X0 else 0 for p in range(len(POINTS))]


def test_a_bad_inp_is_refused_naming_its_line(hexdual, tmp_path):
    bad = tmp_path / "bad.inp"
    bad.write_text("*NODE\n1, 0, 0, 0\n*ELEMENT, TYPE=C3D8\n1, 1, 2, 3, 4, 5, 6, 7, 8\n")
    result = hexdual("info", bad, check=False)
    assert result.returncode == 2
    assert f"{bad}:4: element 1: node 2 is not defined" in result.stderr


def quad_label_partition(path):
    """The labelled quads of a mesh, by corner coordinates, grouped by label: {frozenset of quads}."""
    mesh = meshio.read(path)
    groups = {}
    for block, labels in zip(mesh.cells, mesh.cell_data["label"]):
        if block.type != "quad":
            continue
        for quad, label in zip(block.data, labels):
            key = tuple(sorted(tuple(np.round(mesh.points[p], 9)) for p in quad))  # .inp has 14 digits
            groups.setdefault(int(label), set()).add(key)
    return {frozenset(quads) for quads in groups.values()}


def test_gmsh_inp_labels_the_quads_of_its_physical_surfaces(hexdual, tmp_path):
    geo = pathlib.Path(__file__).parent.parent / "io" / "data" / "box_surfaces.geo"
    for fmt, name in (("inp", "box.inp"), ("msh41", "box.msh")):
        subprocess.run(["gmsh", "-3", "-format", fmt, str(geo), "-o", str(tmp_path / name)], check=True,
                       capture_output=True, timeout=300)
    # hexdual's VTU output of each, read by meshio: the same quads carry one label per physical surface.
    for name in ("box.inp", "box.msh"):
        hexdual("convert", tmp_path / name, tmp_path / f"{name}.vtu")
    from_inp = quad_label_partition(tmp_path / "box.inp.vtu")
    from_msh = quad_label_partition(tmp_path / "box.msh.vtu")
    # The .msh has physical surfaces 10, 20, 30 (two sides of the box) and 40; the .inp has gmsh's elementary
    # surfaces as element sets too, which yield to the physical groups: the same 4 groups of quads.
    assert len(from_msh) == 4
    assert from_inp == from_msh


def test_included_files_are_read_beside_the_file(hexdual, tmp_path):
    (tmp_path / "mesh").mkdir()
    (tmp_path / "mesh" / "nodes.inp").write_text(
        "".join(f"{p + 1}, {x}, {y}, {z}\n" for p, (x, y, z) in enumerate(POINTS)))
    (tmp_path / "mesh" / "bricks.inp").write_text(
        "".join(f"{h + 1}, " + ", ".join(str(c + 1) for c in hexa) + "\n" for h, hexa in enumerate(HEXES)))
    main = tmp_path / "model.inp"
    main.write_text("*HEADING\n*NODE\n*INCLUDE, INPUT=mesh/nodes.inp\n*ELEMENT, TYPE=C3D8R, INPUT=mesh/bricks.inp\n")
    back = tmp_path / "back.mesh"
    hexdual("convert", main, back)
    mesh = meshio.read(back)
    np.testing.assert_allclose(mesh.points, POINTS, rtol=0, atol=0)
    np.testing.assert_array_equal(mesh.cells_dict["hexahedron"], HEXES)
    (tmp_path / "mesh" / "bricks.inp").write_text("1, 1, 2, 5, 4, 7, 8, 11, 99\n")
    result = hexdual("info", main, check=False)
    assert result.returncode == 2
    assert "mesh/bricks.inp:1: element 1: node 99 is not defined" in result.stderr


def test_gmsh_physical_names_survive_into_abaqus_exodus_and_back(hexdual, tmp_path):
    """gmsh writes the names of a .geo's physical groups; they name the sets of every format hexdual writes, and
    meshio (the oracle) reads them back from hexdual's .msh with their tags and dimensions."""
    geo = tmp_path / "named.geo"
    geo.write_text('SetFactory("OpenCASCADE");\nBox(1) = {0, 0, 0, 1, 2, 1};\nTransfinite Curve{:} = 3;\n'
                   'Transfinite Surface{:};\nRecombine Surface{:};\nTransfinite Volume{1};\n'
                   'Physical Surface("inlet", 10) = {1};\nPhysical Surface("outlet wall", 30) = {3, 4};\n'
                   'Physical Volume("steel", 100) = {1};\n')
    try:
        subprocess.run(["gmsh", "-3", "-format", "msh41", str(geo), "-o", str(tmp_path / "named.msh")], check=True,
                       capture_output=True, timeout=300)
    except FileNotFoundError:
        pytest.skip("no gmsh")
    info = hexdual.json("info", tmp_path / "named.msh", "--json")
    assert info["named_labels"] == {"physical surface inlet (quads)": 10,
                                    "physical surface outlet wall (quads)": 30, "physical volume steel (hexes)": 100}
    hexdual("convert", tmp_path / "named.msh", tmp_path / "named.inp")
    text = (tmp_path / "named.inp").read_text()
    assert "*ELSET, ELSET=steel\n" in text and '*SURFACE, TYPE=ELEMENT, NAME="outlet wall"\n' in text
    names = set(hexdual.json("info", tmp_path / "named.inp", "--json")["named_labels"])
    assert names == {"element set steel (hexes)", "surface inlet (quads)", "surface outlet wall (quads)"}
    hexdual("convert", tmp_path / "named.inp", tmp_path / "named.exo")
    names = set(hexdual.json("info", tmp_path / "named.exo", "--json")["named_labels"])
    assert names == {"element block steel (hexes)", "side set inlet (quads)", "side set outlet wall (quads)"}
    hexdual("convert", tmp_path / "named.exo", tmp_path / "back.msh")
    field_data = meshio.read(tmp_path / "back.msh").field_data
    assert {name: int(value[1]) for name, value in field_data.items()} == {"steel": 3, "inlet": 2, "outlet wall": 2}
    # Each name names the group of the same quads or hexes as in gmsh's own file.
    info_back = hexdual.json("info", tmp_path / "back.msh", "--json")
    assert set(info_back["named_labels"]) == set(info["named_labels"])


def test_a_name_a_format_cannot_hold_is_a_warning(hexdual, tmp_path):
    source = tmp_path / "long.inp"
    long_name = "a_very_long_name_for_the_element_set_of_steel"  # 45 characters: Exodus holds 32
    source.write_text("*NODE\n" + "".join(f"{p + 1}, {x}, {y}, {z}\n" for p, (x, y, z) in enumerate(POINTS)) +
                      "*ELEMENT, TYPE=C3D8\n" +
                      "".join(f"{h + 1}, " + ", ".join(str(c + 1) for c in hexa) + "\n" for h, hexa in enumerate(HEXES)) +
                      f"*ELSET, ELSET={long_name}\n1\n")
    result = hexdual("convert", source, tmp_path / "long.exo")
    assert (f"hexdual: warning: {tmp_path / 'long.exo'}: the element block with id 1 is named '{long_name}', but it "
            "is longer than Exodus's 32 characters: written as block_1") in result.stderr
    # Even with -q; the second warning is for element 2, in no set: it goes into a block of its own.
    assert hexdual("-q", "convert", source, tmp_path / "long2.exo").stderr.count("warning") == 2
    msh_warnings = [line for line in hexdual("convert", source, tmp_path / "long.msh").stderr.splitlines() if "warning" in line]
    assert len(msh_warnings) == 1 and "the hexes without a label (1) are written with label 2" in msh_warnings[0]


def test_names_a_format_has_no_place_for_are_a_warning(hexdual, tmp_path):
    """MEDIT, VTK, VTU and OVM keep labels but not their names: writing one says which names are lost and
    which formats keep them (review: STEEL became LABEL_1 on the way back without a word)."""
    source = tmp_path / "named.inp"
    source.write_text("*NODE\n" + "".join(f"{p + 1}, {x}, {y}, {z}\n" for p, (x, y, z) in enumerate(POINTS)) +
                      "*ELEMENT, TYPE=C3D8, ELSET=STEEL\n" +
                      "".join(f"{h + 1}, " + ", ".join(str(c + 1) for c in hexa) + "\n" for h, hexa in enumerate(HEXES)) +
                      "*NSET, NSET=FIXED\n1, 2\n")
    for extension in ("mesh", "vtk", "vtu", "ovm"):
        result = hexdual("convert", source, tmp_path / f"named.{extension}")
        warnings = [line for line in result.stderr.splitlines() if "warning" in line]
        assert len(warnings) == 1, result.stderr
        assert "the names of labels are not written" in warnings[0]
        assert "STEEL (hex label 1)" in warnings[0] and "FIXED (vertex label 1)" in warnings[0]
    for extension in ("inp", "exo"):
        assert "warning" not in hexdual("convert", source, tmp_path / f"named.{extension}").stderr
    assert "warning" not in hexdual("convert", tmp_path / "named.vtk", tmp_path / "again.vtk").stderr  # no names left
