"""Exodus II checked against two independent readers and one independent writer: the files hexdual writes
are read by meshio (through python3-netcdf4) and by VTK's vtkExodusIIReader (built on Sandia's exodus
library) with the same points, hexes, block ids, side sets and node sets; files meshio writes (netCDF-4,
the old single `coord` variable) are read by hexdual with the same points and hexes. The reference labels
are the ones meshio writes first (tests/cli/test_face_labels.py), never hexdual's own output."""
import pathlib

import meshio
import numpy as np
import pytest
import vtk
from vtk.util.numpy_support import vtk_to_numpy

from reference import (assert_hexdual_reads_as_written, grid_hexes_as_coordinates, hexes_as_coordinates,
                       read_medit_by_hand)
from test_face_labels import EXPECTED, HEX_LABELS, HEXES, POINTS, by_coordinates, write_with_meshio
from test_meshio_oracle import GRID, jittered_meshio_mesh, meshio_hexes


def vtk_exodus(path):
    """Blocks {id: (points, hexes)}, side sets {id: [quad corner coordinates]} and node sets {id: points}."""
    reader = vtk.vtkExodusIIReader()
    reader.SetFileName(str(path))
    reader.UpdateInformation()
    kinds = {"blocks": vtk.vtkExodusIIReader.ELEM_BLOCK, "side_sets": vtk.vtkExodusIIReader.SIDE_SET,
             "node_sets": vtk.vtkExodusIIReader.NODE_SET}
    ids = {}
    for name, kind in kinds.items():
        ids[name] = [reader.GetObjectId(kind, i) for i in range(reader.GetNumberOfObjects(kind))]
        for i in range(len(ids[name])):
            reader.SetObjectStatus(kind, i, 1)
    reader.Update()
    output = reader.GetOutput()
    result = {name: {} for name in kinds}
    for name, kind in kinds.items():
        # vtkExodusIIReader's output: one child per object kind, in the order of its kinds enum, each a
        # collection with one dataset per object, in the order of the ids above.
        child = output.GetBlock({"blocks": 0, "side_sets": 4, "node_sets": 7}[name])
        for i, object_id in enumerate(ids[name]):
            data = child.GetBlock(i)
            points = vtk_to_numpy(data.GetPoints().GetData()) if data.GetPoints() else np.zeros((0, 3))
            cells = [[data.GetCell(c).GetPointId(k) for k in range(data.GetCell(c).GetNumberOfPoints())]
                     for c in range(data.GetNumberOfCells())]
            types = {data.GetCellType(c) for c in range(data.GetNumberOfCells())}
            result[name][object_id] = (points, cells, types)
    return result


def convert_two_cubes(hexdual, tmp_path):
    """The two labelled cubes meshio writes as VTK, converted by hexdual to Exodus II."""
    source = tmp_path / "in.vtk"
    write_with_meshio(source, "vtk")
    out = tmp_path / "out.exo"
    hexdual("convert", source, out)
    return out


def test_meshio_reads_the_grid_hexdual_writes(hexdual, tmp_path):
    source = tmp_path / "grid.mesh"
    hexdual("generate", "grid", *GRID, "-o", source)
    out = tmp_path / "grid.exo"
    hexdual("convert", source, out)
    mesh = meshio.read(out)
    hexes = meshio_hexes(mesh)
    assert len(mesh.points) == (GRID[0] + 1) * (GRID[1] + 1) * (GRID[2] + 1)
    assert hexes_as_coordinates(mesh.points, hexes) == grid_hexes_as_coordinates(*GRID)
    # The same corners in the same order: one block (no labels), so the hexes keep their order too.
    points, reference = read_medit_by_hand(source)
    np.testing.assert_allclose(mesh.points[hexes], points[reference])


def test_vtk_reads_the_grid_hexdual_writes(hexdual, tmp_path):
    source = tmp_path / "grid.mesh"
    hexdual("generate", "grid", *GRID, "-o", source)
    out = tmp_path / "grid.exo"
    hexdual("convert", source, out)
    blocks = vtk_exodus(out)["blocks"]
    assert list(blocks) == [1]  # unlabelled hexes: the smallest free id
    points, cells, types = blocks[1]
    assert types == {vtk.VTK_HEXAHEDRON}
    reference_points, reference = read_medit_by_hand(source)
    np.testing.assert_allclose(points[np.array(cells)], reference_points[reference])


def test_both_readers_see_the_labels_hexdual_writes(hexdual, tmp_path):
    out = convert_two_cubes(hexdual, tmp_path)
    exodus = vtk_exodus(out)
    # Element blocks are the hex labels, each with its cube.
    assert sorted(exodus["blocks"]) == sorted(HEX_LABELS.tolist())
    for label, hexe in zip(HEX_LABELS, HEXES):
        points, cells, types = exodus["blocks"][label]
        assert types == {vtk.VTK_HEXAHEDRON}
        assert hexes_as_coordinates(points, cells) == hexes_as_coordinates(POINTS, [hexe])
    # Side sets are the quad labels: VTK turns each (element, side) into a quad through the exodus
    # library's own side table.
    seen = {}
    for set_id, (points, cells, types) in exodus["side_sets"].items():
        assert types == {vtk.VTK_QUAD}
        seen.update(by_coordinates(points, cells, [set_id] * len(cells)))
    assert seen == EXPECTED
    # meshio (which does not read side sets) reads the same points and hexes.
    mesh = meshio.read(out)
    assert hexes_as_coordinates(mesh.points, meshio_hexes(mesh)) == hexes_as_coordinates(POINTS, HEXES)


def test_node_sets_reach_meshio_and_vtk(hexdual, tmp_path):
    """Vertex labels (MEDIT vertex refs here) become one node set per label."""
    source = tmp_path / "in.mesh"
    hexdual("generate", "grid", 1, 1, 1, "-o", source)
    text = open(source).read().split("\n")
    start = text.index("Vertices") + 2
    # Label the first vertex 5 and the last two 8, by their MEDIT refs.
    for offset, ref in [(0, 5), (6, 8), (7, 8)]:
        fields = text[start + offset].split()
        text[start + offset] = " ".join(fields[:3] + [str(ref)])
    open(source, "w").write("\n".join(text))
    out = tmp_path / "out.exo"
    hexdual("convert", source, out)
    node_sets = vtk_exodus(out)["node_sets"]
    assert sorted(node_sets) == [5, 8]
    assert len(node_sets[5][0]) == 1 and len(node_sets[8][0]) == 2
    point_sets = meshio.read(out).point_sets
    assert sorted(len(nodes) for nodes in point_sets.values()) == [1, 2]
    assert sorted(tuple(sorted(nodes.tolist())) for nodes in point_sets.values()) == [(0,), (6, 7)]


def test_hexdual_reads_what_meshio_writes(hexdual, tmp_path):
    """meshio writes netCDF-4 (HDF5) with the single `coord` variable and block ids 0, 1, ..."""
    mesh = jittered_meshio_mesh()
    written = tmp_path / "meshio.exo"
    meshio.write(written, mesh, file_format="exodus")
    assert_hexdual_reads_as_written(hexdual, written, mesh.points, meshio_hexes(mesh), tmp_path)


def test_hexdual_reads_the_node_sets_meshio_writes_and_skips_its_tets(hexdual, tmp_path):
    mesh = jittered_meshio_mesh()
    tets = np.array([[0, 1, 3, 9]])
    mixed = meshio.Mesh(mesh.points, [("tetra", tets), ("hexahedron", mesh.cells[0].data)],
                        point_sets={"a": np.array([0, 1]), "b": np.array([17])})
    written = tmp_path / "mixed.e"
    meshio.write(written, mixed, file_format="exodus")
    info = hexdual.json("info", written, "--json")
    assert info["hexes"] == 4
    # meshio writes one dummy time step.
    assert info["skipped"] == {"exodus element type TETRA4": 1, "exodus time steps": 1}
    # meshio gives blocks and node sets the ids 0, 1, ...: an id 0 takes the smallest id no other has, so the
    # hex block (id 1) labels its hexes 1, and the node sets stay two labels: a (id 0 -> 2) its 2 nodes, b (id
    # 1) its 1.
    assert info["labels"]["hexes"] == {"1": 4}
    assert info["labels"]["vertices"] == {"2": 2, "1": 1}
    assert sum(f["code"] == "exodus-id-0" for f in info["findings"]) == 2  # the tet block's and set a's


@pytest.mark.parametrize("content", [b"", b"not a mesh at all", b"CDF\x01\x00\x00\x00\x00", b"\x89HDF\r\n\x1a\n junk"])
def test_unreadable_files_exit_2_with_a_message(hexdual, tmp_path, content):
    bad = tmp_path / "bad.exo"
    bad.write_bytes(content)
    result = hexdual("validate", bad, check=False)
    assert result.returncode == 2
    assert "bad.exo" in result.stderr
    assert "Traceback" not in result.stderr and "HDF5-DIAG" not in result.stderr


def test_a_netcdf4_file_that_crashes_hdf5_is_an_error_not_a_crash(hexdual, tmp_path):
    """HDF5 1.10.8 segfaults on this damaged meshio file (tests/io/data/exodus_libnetcdf_crashes/README.md);
    the CLI reads HDF5 files in a child process, so hexdual itself exits 2 with a message."""
    damaged = pathlib.Path(__file__).parents[1] / "io/data/exodus_libnetcdf_crashes/hdf5_segfault_one_byte.exo.hdf5"
    copy = tmp_path / "damaged.exo"
    copy.write_bytes(damaged.read_bytes())
    result = hexdual("info", copy, check=False)
    assert result.returncode == 2, result.stderr
    assert "damaged.exo" in result.stderr


def test_findings_read_through_the_child_process_name_the_files_element_numbers(hexdual, tmp_path):
    """meshio writes netCDF-4, which the CLI reads in a child process: the numbers come back with the mesh.
    A tet block first makes the hexes elements 2 to 5 of the file; the last one is turned inside out."""
    mesh = jittered_meshio_mesh()
    hexes = mesh.cells[0].data.copy()
    hexes[-1] = np.concatenate([hexes[-1][4:], hexes[-1][:4]])
    mixed = meshio.Mesh(mesh.points, [("tetra", np.array([[0, 1, 3, 9]])), ("hexahedron", hexes)])
    written = tmp_path / "inverted.exo"
    meshio.write(written, mixed, file_format="exodus")
    assert written.read_bytes()[:4] == b"\x89HDF"
    result = hexdual("validate", written, check=False)
    assert result.returncode == 1
    inverted = [line for line in result.stdout.splitlines() if line.startswith("error inverted-hex")]
    assert len(inverted) == 1 and "(in the file: element 5)" in inverted[0], result.stdout
