"""Other people's files read as they are: counts checked against the files themselves, parsed here."""
import subprocess

import meshio
import numpy as np
import pytest

from reference import FLIP_SIDES

REAL = ["rockerarm.mesh", "ellipsoid.mesh", "beam-hex.vtk", "fichera.vtk"]


@pytest.mark.parametrize("name", REAL)
def test_real_files_read_with_their_own_counts(hexdual, shared_data, name):
    path = shared_data / "real" / name
    reference = meshio.read(path)
    hexes = sum(len(block.data) for block in reference.cells if block.type == "hexahedron")
    info = hexdual.json("info", path, "--json")
    assert info["vertices"] == len(reference.points)
    assert info["hexes"] == hexes


def test_cylinder_ovm_reads(hexdual, shared_data):
    path = shared_data / "real" / "Cylinder.ovm"
    lines = path.read_text().split("\n")
    declared = {lines[i].strip(): int(lines[i + 1]) for i in range(len(lines) - 1)
                if lines[i].strip() in ("Vertices", "Edges", "Faces", "Polyhedra")}
    info = hexdual.json("info", path, "--json")
    assert (info["vertices"], info["edges"], info["quads"], info["hexes"]) == (
        declared["Vertices"], declared["Edges"], declared["Faces"], declared["Polyhedra"])


MOAB_PAIRS = {"hex30": "30", "hex03": "03", "hex20": "20", "hex02": "02", "hex10": "10", "hex01": "01",
              "hex21": "21", "hex12": "12", "hex111": "11a", "hex112": "11b", "hex001": "00a", "hex002": "00b"}


@pytest.mark.parametrize("name", sorted(MOAB_PAIRS))
def test_moab_flip_meshes_read_with_the_table_counts(hexdual, shared_data, name):
    hexes, boundary_quads, interior_vertices, quads, edges, vertices = FLIP_SIDES[MOAB_PAIRS[name]]
    info = hexdual.json("info", shared_data / "bern-flips-moab" / f"{name}.vtk", "--json")
    assert (info["hexes"], info["quads"], info["edges"], info["vertices"]) == (hexes, quads, edges, vertices)
    assert info["boundary_quads"] == boundary_quads


GEO = """
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 1, 1, 1};
Mesh.MeshSizeMax = 0.5;
Mesh.SubdivisionAlgorithm = 2;
"""


@pytest.mark.parametrize("extension", [".msh", ".vtk", ".inp"])
def test_all_hex_mesh_made_by_gmsh(hexdual, tmp_path, extension):
    geo = tmp_path / "box.geo"
    geo.write_text(GEO)
    out = tmp_path / f"box{extension}"
    fmt = {".msh": "msh41", ".vtk": "vtk", ".inp": "inp"}[extension]
    subprocess.run(["gmsh", "-3", "-format", fmt, str(geo), "-o", str(out)], check=True, capture_output=True,
                   timeout=300)
    reference = meshio.read(out)
    types = {block.type for block in reference.cells}
    assert "hexahedron" in types and len(types) > 1  # gmsh writes lines, quads and hexes into one file
    hexes = sum(len(block.data) for block in reference.cells if block.type == "hexahedron")
    info = hexdual.json("info", out, "--json")
    assert info["hexes"] == hexes
    assert sum(info["skipped"].values()) > 0
    # The points hexdual keeps are those of the file (unused ones are kept too).
    assert info["vertices"] == len(reference.points)
    assert info["valid"] is True
