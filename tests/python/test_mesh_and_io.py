"""hexdual.Mesh from Python: counts by hand, arrays against meshio, files in and out, errors."""
import errno
import multiprocessing
import os
import pathlib
import pickle
import signal
import subprocess
import sys
import time
import warnings

import meshio
import numpy as np
import pytest

import hexdual
from conftest import fingerprint


def grid_counts(nx, ny, nz):
    """Vertices, edges, quads and hexes of an nx x ny x nz block, counted by hand."""
    vertices = (nx + 1) * (ny + 1) * (nz + 1)
    edges = nx * (ny + 1) * (nz + 1) + (nx + 1) * ny * (nz + 1) + (nx + 1) * (ny + 1) * nz
    quads = nx * ny * (nz + 1) + nx * (ny + 1) * nz + (nx + 1) * ny * nz
    return vertices, edges, quads, nx * ny * nz


@pytest.mark.parametrize("size", [(1, 1, 1), (2, 3, 4), (5, 1, 2)])
def test_a_grid_has_the_counts_of_a_block(size):
    mesh = hexdual.grid(*size)
    assert (mesh.num_vertices, mesh.num_edges, mesh.num_quads, mesh.num_hexes) == grid_counts(*size)
    nx, ny, nz = size
    stats = mesh.statistics()
    assert stats["boundary_quads"] == 2 * (nx * ny + ny * nz + nx * nz)
    assert stats["interior_vertices"] == (nx - 1) * (ny - 1) * (nz - 1)
    assert stats["euler_characteristic"] == 1  # a ball
    assert stats["components"] == 1
    assert stats["parity"] == ("even" if nx * ny * nz % 2 == 0 else "odd")
    assert [c["euler_characteristic"] for c in stats["boundary_components"]] == [2]  # a sphere
    assert stats["valid"] and stats["scaled_jacobian"]["min"] == pytest.approx(1.0)


def test_positions_and_hexes_are_the_grid_lattice():
    mesh = hexdual.grid(2, 1, 1, spacing=(0.5, 1.0, 2.0), origin=(1.0, 0.0, 0.0))
    points, hexes = mesh.to_arrays()
    assert points.shape == (12, 3) and hexes.shape == (2, 8)
    # Vertex (i, j, k) at origin + (i, j, k) * spacing, numbered i fastest.
    expected = [(1.0 + 0.5 * i, 1.0 * j, 2.0 * k) for k in range(2) for j in range(2) for i in range(3)]
    np.testing.assert_allclose(points, expected)
    # Hex 0's corners in VTK order: the bottom face counterclockwise from (0,0,0), then the top face.
    np.testing.assert_array_equal(hexes[0], [0, 1, 4, 3, 6, 7, 10, 9])
    assert mesh.hex_vertices(0) == [0, 1, 4, 3, 6, 7, 10, 9]


def test_files_hexdual_writes_are_read_by_meshio_with_the_same_points_and_hexes(tmp_path):
    mesh = hexdual.grid(2, 2, 1, jitter=0.1, seed=3)
    points, hexes = mesh.to_arrays()
    for name in ["m.mesh", "m.vtk", "m.vtu", "m.msh"]:
        mesh.write(tmp_path / name)
        other = meshio.read(tmp_path / name)
        np.testing.assert_allclose(other.points, points, rtol=0, atol=1e-12)
        np.testing.assert_array_equal(other.cells_dict["hexahedron"], hexes)


def test_files_meshio_writes_are_read_with_the_same_points_and_hexes(tmp_path):
    rng = np.random.default_rng(7)
    points = np.array([(i, j, k) for k in range(2) for j in range(2) for i in range(3)], dtype=float)
    points += rng.uniform(-0.05, 0.05, points.shape)
    hexes = np.array([[0, 1, 4, 3, 6, 7, 10, 9], [1, 2, 5, 4, 7, 8, 11, 10]])
    for name in ["o.mesh", "o.vtk"]:
        meshio.write(tmp_path / name, meshio.Mesh(points, [("hexahedron", hexes)]))
        mesh = hexdual.read(tmp_path / name)
        got_points, got_hexes = mesh.to_arrays()
        np.testing.assert_allclose(got_points, points, rtol=0, atol=1e-12)
        np.testing.assert_array_equal(got_hexes, hexes)
        assert mesh.source["format"] in ("medit", "vtk")


DAMAGED = pathlib.Path(__file__).parents[1] / "io/data/exodus_libnetcdf_crashes"


@pytest.mark.filterwarnings("ignore:numpy.ndarray size changed")  # Debian's netCDF4 module, which meshio uses
def test_a_netcdf4_file_is_read_in_a_child_process_and_a_damaged_one_raises(tmp_path):
    """meshio writes Exodus as netCDF-4 (HDF5), which hexdual reads in a child process; HDF5 1.10.8 segfaults
    on the damaged file (tests/io/data/exodus_libnetcdf_crashes/README.md), which must not take the
    interpreter with it."""
    points = np.array([(i, j, k) for k in range(2) for j in range(2) for i in range(3)], dtype=float)
    hexes = np.array([[0, 1, 4, 3, 6, 7, 10, 9], [1, 2, 5, 4, 7, 8, 11, 10]])
    written = tmp_path / "meshio.exo"
    meshio.write(written, meshio.Mesh(points, [("hexahedron", hexes)]), file_format="exodus")
    assert written.read_bytes()[:4] == b"\x89HDF"
    fractions = []
    mesh = hexdual.read(written, progress=fractions.append)
    got_points, got_hexes = mesh.to_arrays()
    np.testing.assert_array_equal(got_points, points)
    np.testing.assert_array_equal(got_hexes, hexes)
    assert mesh.source["format"] == "exodus" and fractions[-1] == 1.0
    damaged = tmp_path / "damaged.exo"
    damaged.write_bytes((DAMAGED / "hdf5_segfault_one_byte.exo.hdf5").read_bytes())
    with pytest.raises(RuntimeError, match="damaged.exo"):
        hexdual.read(damaged)


def test_a_wait_for_a_file_that_hangs_hdf5_is_stopped_by_the_progress_callback(tmp_path):
    """HDF5 runs on for over a minute on this file; an exception from progress (as Ctrl-C raises one) ends
    the wait."""
    hangs = tmp_path / "hangs.exo"
    hangs.write_bytes((DAMAGED / "hdf5_hang_once.exo.hdf5").read_bytes())
    calls = []

    def progress(fraction):
        calls.append(fraction)
        if len(calls) == 2:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        hexdual.read(hangs, progress=progress)
    assert calls == [0.0, 0.0]


def test_ctrl_c_stops_the_wait_and_the_child(tmp_path):
    """A real SIGINT to an interpreter waiting for the child: KeyboardInterrupt within about a second, and
    no process is left reading the file."""
    hangs = tmp_path / "hangs.exo"
    hangs.write_bytes((DAMAGED / "hdf5_hang_once.exo.hdf5").read_bytes())
    script = ("import signal, sys; signal.signal(signal.SIGINT, signal.default_int_handler)\n"
              "import hexdual\n"
              "try:\n    hexdual.read(sys.argv[1])\nexcept KeyboardInterrupt:\n    print('interrupted')\n")
    waiting = subprocess.Popen([sys.executable, "-c", script, str(hangs)], stdout=subprocess.PIPE, text=True,
                               env=os.environ)
    time.sleep(2)
    waiting.send_signal(signal.SIGINT)
    out, _ = waiting.communicate(timeout=30)
    assert out.strip() == "interrupted"
    time.sleep(0.5)
    left = []
    for process in pathlib.Path("/proc").iterdir():
        try:
            if process.name.isdigit() and str(hangs).encode() in (process / "cmdline").read_bytes():
                left.append(process.name)
        except OSError:
            pass  # gone meanwhile
    assert left == []


def test_from_arrays_builds_every_adjacency():
    reference = hexdual.grid(2, 2, 2)
    points, hexes = reference.to_arrays()
    mesh = hexdual.Mesh.from_arrays(points, hexes, hex_labels=[1, 2, 3, 4, 5, 6, 7, 8])
    assert (mesh.num_edges, mesh.num_quads) == (reference.num_edges, reference.num_quads)
    assert mesh.hex_labels().tolist() == [1, 2, 3, 4, 5, 6, 7, 8]
    assert hexdual.isomorphic(mesh, reference, fix_boundary=True)
    # The edge at the middle of the block has 4 quads around it, in cyclic order: consecutive ones share a hex.
    middle = [e for e in mesh.edge_ids().tolist()
              if sorted(tuple(mesh.position(v)) for v in mesh.edge_vertices(e)) == [(1, 1, 0.0), (1, 1, 1)]]
    assert len(middle) == 1
    around = mesh.quads_at_edge(middle[0])
    assert len(around) == 4
    for a, b in zip(around, around[1:] + around[:1]):
        assert set(mesh.quad_hexes(a)) & set(mesh.quad_hexes(b))


def test_from_arrays_refuses_bad_arrays_naming_the_problem():
    points, hexes = hexdual.grid(1, 1, 1).to_arrays()
    with pytest.raises(ValueError, match="hex 0 has corner index 8"):
        hexdual.Mesh.from_arrays(points, np.where(hexes == 7, 8, hexes))
    with pytest.raises(ValueError, match="shape"):
        hexdual.Mesh.from_arrays(points[:, :2], hexes)
    bad = points.copy()
    bad[3, 1] = np.nan
    with pytest.raises(ValueError, match="point 3"):
        hexdual.Mesh.from_arrays(bad, hexes)
    # Corner indices as floats are refused, not truncated (6.9 is no corner); lists of ints are taken.
    with pytest.raises(TypeError, match="integer corner indices, not float64"):
        hexdual.Mesh.from_arrays(points, hexes + 0.9)
    assert hexdual.Mesh.from_arrays(points.tolist(), hexes.tolist()).num_hexes == 1
    assert hexdual.Mesh.from_arrays(points, hexes.astype(np.uint8)).num_hexes == 1
    # A ragged list is no array of rows (review: pybind's "internal error").
    with pytest.raises(ValueError, match=r"shape \(m, 8\)"):
        hexdual.Mesh.from_arrays(points, [[0, 1, 2], list(range(8))])


def test_a_malformed_file_raises_parse_error_with_its_line(tmp_path):
    path = tmp_path / "bad.mesh"
    path.write_text("MeshVersionFormatted 2\nDimension 3\nVertices\n2\n0 0 0 0\n1 x 0 0\nEnd\n")
    with pytest.raises(hexdual.ParseError) as caught:
        hexdual.read(path)
    assert caught.value.line == 6 and caught.value.source == str(path)
    assert isinstance(caught.value, ValueError)
    with pytest.raises(ValueError, match="extension"):
        hexdual.read(tmp_path / "mesh.unknown")


def test_a_pillow_is_refused_by_vertex_list_formats_and_kept_exactly_by_ovm(tmp_path):
    mesh = hexdual.grid(1, 1, 2)
    interior = [q for q in mesh.quad_ids().tolist() if len(mesh.quad_hexes(q)) == 2]
    mesh.atomic_pillow(interior[0])
    with pytest.raises(hexdual.UnrepresentableError, match=r"\.ovm"):
        mesh.write(tmp_path / "pillow.mesh")
    assert not (tmp_path / "pillow.mesh").exists()
    mesh.write(tmp_path / "pillow.ovm")
    again = hexdual.read(tmp_path / "pillow.ovm")
    assert hexdual.isomorphic(again, mesh, fix_boundary=True)
    assert (again.num_vertices, again.num_edges, again.num_quads, again.num_hexes) == (
        mesh.num_vertices, mesh.num_edges, mesh.num_quads, mesh.num_hexes)


def one_hex_deck(element_set):
    """One unit cube as an Abaqus deck whose element is in the set `element_set` (bytes)."""
    points = hexdual.grid(1, 1, 1).positions().tolist()
    nodes = "".join(f"{i + 1}, {x}, {y}, {z}\n" for i, (x, y, z) in enumerate(points))
    return b"*NODE\n" + nodes.encode() + b"*ELEMENT, TYPE=C3D8, ELSET=" + element_set + b"\n1, 1, 2, 4, 3, 5, 6, 8, 7\n"


def test_what_a_format_cannot_keep_is_a_warning_and_the_file_is_written(tmp_path):
    name = "A_BLOCK_NAME_LONGER_THAN_EXODUS_HOLDS_IN_32"
    (tmp_path / "named.inp").write_bytes(one_hex_deck(name.encode()))
    named = hexdual.read(tmp_path / "named.inp")
    assert any(name in key for key in named.source["named_labels"])
    with pytest.warns(UserWarning, match="longer than Exodus's 32 characters"):
        named.write(tmp_path / "named.exo")
    assert hexdual.read(tmp_path / "named.exo").num_hexes == 1


def test_names_that_are_not_utf8_are_read_and_written(tmp_path):
    (tmp_path / "latin1.inp").write_bytes(one_hex_deck(b"ST\xc4HL"))
    mesh = hexdual.read(tmp_path / "latin1.inp")
    assert any("\ufffd" in key for key in mesh.source["named_labels"])
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        mesh.write(tmp_path / "again.inp")
    assert hexdual.read(tmp_path / "again.inp").num_hexes == 1


def test_writing_and_reading_refuse_what_the_cli_refuses(tmp_path):
    mesh = hexdual.grid(1, 1, 1)
    with pytest.raises(ValueError, match="binary"):
        mesh.write(tmp_path / "cube.mesh", binary=True)
    assert not (tmp_path / "cube.mesh").exists()
    mesh.write(tmp_path / "cube.vtk", binary=True)
    assert b"BINARY" in (tmp_path / "cube.vtk").read_bytes()
    with pytest.raises(FileNotFoundError):
        hexdual.read(tmp_path / "absent.mesh")


def test_a_file_the_system_refuses_raises_the_oserror_of_its_errno(tmp_path):
    mesh = hexdual.grid(1, 1, 1)
    with pytest.raises(FileNotFoundError) as error:
        mesh.write(tmp_path / "no such folder" / "cube.mesh")
    assert error.value.errno == errno.ENOENT and error.value.filename.endswith("cube.mesh")
    (tmp_path / "folder.mesh").mkdir()
    with pytest.raises(IsADirectoryError):
        mesh.write(tmp_path / "folder.mesh")
    with pytest.raises(IsADirectoryError):
        hexdual.read(tmp_path / "folder.mesh")
    # A path through a file, not a folder: the system's reason, not "no such file".
    mesh.write(tmp_path / "plain.mesh")
    with pytest.raises(NotADirectoryError) as error:
        hexdual.read(tmp_path / "plain.mesh" / "cube.mesh")
    assert error.value.errno == errno.ENOTDIR and error.value.filename.endswith("cube.mesh")
    with pytest.raises(FileNotFoundError) as error:
        hexdual.read(tmp_path / "absent.mesh")
    assert error.value.errno == errno.ENOENT


def test_label_and_corner_arrays_follow_the_id_order():
    mesh = hexdual.grid(2, 1, 1, label_sides=True)
    quads = mesh.quad_vertex_array()
    assert quads.shape == (mesh.num_quads, 4)
    assert [list(row) for row in quads] == [mesh.quad_vertices(q) for q in mesh.quad_ids().tolist()]
    assert mesh.hex_vertex_array().tolist() == [mesh.hex_vertices(h) for h in mesh.hex_ids().tolist()]
    labels = mesh.quad_labels()
    assert labels.tolist() == [mesh.quad_label(q) for q in mesh.quad_ids().tolist()]
    # label_sides: 1..6 by side, 0 inside; a 2 x 1 x 1 block has 10 boundary quads and 1 interior one.
    assert sorted(labels.tolist()) == [0, 1, 2, 3, 3, 4, 4, 5, 5, 6, 6]
    assert mesh.vertex_labels().tolist() == [0] * 12


def test_setting_a_label_is_a_step_unless_it_is_the_labels_value():
    mesh = hexdual.grid(1, 1, 1, label_sides=True)
    bottom = mesh.select("quad@0.5,0.5,0")[0]
    mesh.set_quad_label(bottom, mesh.quad_label(bottom))
    mesh.set_hex_label(0, 0)
    assert mesh.history == []
    mesh.set_quad_label(bottom, 40)
    assert len(mesh.history) == 1 and mesh.quad_label(bottom) == 40
    mesh.undo()
    assert mesh.quad_label(bottom) == 5


def test_ids_are_checked():
    mesh = hexdual.grid(1, 1, 1)
    for call in (lambda: mesh.hex_vertices(1), lambda: mesh.quad_vertices(-1), lambda: mesh.position(8),
                 lambda: mesh.edge_vertices(12), lambda: mesh.set_hex_label(5, 1)):
        with pytest.raises(IndexError, match="does not exist"):
            call()


def test_set_positions_is_one_step_that_undo_takes_back():
    mesh = hexdual.grid(2, 2, 2)
    before = fingerprint(mesh)
    moved = mesh.positions() * 2.0
    mesh.set_positions(moved)
    np.testing.assert_array_equal(mesh.positions(), moved)
    assert mesh.history == ["set positions"]
    mesh.undo()
    assert fingerprint(mesh) == before
    mesh.redo()
    np.testing.assert_array_equal(mesh.positions(), moved)
    with pytest.raises(ValueError, match="shape"):
        mesh.set_positions(moved[:-1])
    with pytest.raises(ValueError, match="not finite"):
        mesh.set_positions(np.full_like(moved, np.inf))
    mesh.set_positions(mesh.positions())  # the same positions: no step, as for a label set to its value
    assert mesh.history == ["set positions"] and not mesh.can_redo


def test_a_copy_is_independent():
    mesh = hexdual.grid(1, 1, 2)
    copy = mesh.copy()
    mesh.face_shrink("quad@0.5,0.5,1")
    assert (copy.num_hexes, mesh.num_hexes) == (2, 6)
    assert not copy.can_undo


def test_a_pickled_mesh_comes_back_exactly_even_a_pillow():
    # Spacings with no short decimal form: the positions must come back to the last bit.
    mesh = hexdual.grid(1, 1, 2, spacing=(0.1, 1 / 3, 2 ** 0.5), origin=(-1e-300, 7e22, 0), label_sides=True)
    mesh.set_vertex_label(3, 7)
    mesh.set_hex_label(1, 2)
    interior = [q for q in mesh.quad_ids().tolist() if len(mesh.quad_hexes(q)) == 2]
    mesh.atomic_pillow(interior[0])  # two hexes on one vertex set, sharing 5 quads
    dense = [ids.tolist() == list(range(len(ids))) for ids in
             (mesh.vertex_ids(), mesh.edge_ids(), mesh.quad_ids(), mesh.hex_ids())]
    assert all(dense)  # nothing was deleted, so even the ids must come back
    again = pickle.loads(pickle.dumps(mesh))
    assert fingerprint(again) == fingerprint(mesh)
    assert again.history == [] and again.vertex_label(3) == 7
    assert [repr(f) for f in again.validate(check_geometry=False).findings] == \
        [repr(f) for f in mesh.validate(check_geometry=False).findings]


def test_a_pickled_mesh_with_deleted_entities_comes_back_as_compact_leaves_it():
    mesh = hexdual.grid(1, 1, 2)
    mesh.face_shrink("quad@0.5,0.5,1")
    again = pickle.loads(pickle.dumps(mesh))
    assert hexdual.isomorphic(again, mesh, fix_boundary=True)
    assert again.hex_ids().tolist() == list(range(6))
    mesh.compact()
    assert fingerprint(again) == fingerprint(mesh)


def test_a_pickled_mesh_keeps_the_names_and_numbers_of_its_file(tmp_path):
    # Nodes numbered from 101 and the element 7 in the set STEEL: a pickle writes back the same deck.
    points = hexdual.grid(1, 1, 1).positions().tolist()
    nodes = "".join(f"{i + 101}, {x}, {y}, {z}\n" for i, (x, y, z) in enumerate(points))
    (tmp_path / "deck.inp").write_text("*NODE\n" + nodes + "*ELEMENT, TYPE=C3D8R, ELSET=STEEL\n"
                                       "7, 101, 102, 104, 103, 105, 106, 108, 107\n")
    mesh = hexdual.read(tmp_path / "deck.inp")
    again = pickle.loads(pickle.dumps(mesh))
    assert again.source == mesh.source
    mesh.write(tmp_path / "original.inp")
    again.write(tmp_path / "unpickled.inp")
    written = (tmp_path / "unpickled.inp").read_text()
    assert written == (tmp_path / "original.inp").read_text()
    assert "STEEL" in written and "C3D8R" in written and "\n7, 101," in written


def shrink_in_worker(mesh):
    mesh.face_shrink("quad@0.5,0.5,1")
    return mesh


def test_meshes_pass_to_and_from_worker_processes():
    meshes = [hexdual.grid(1, 1, 2), hexdual.grid(2, 1, 2)]
    with multiprocessing.get_context("fork").Pool(2) as pool:
        shrunk = pool.map(shrink_in_worker, meshes)
    assert [m.num_hexes for m in shrunk] == [6, 8]
    assert [m.num_hexes for m in meshes] == [2, 4]  # the workers changed copies
    assert all(m.validate(check_geometry=False).valid for m in shrunk)


def test_every_pickle_protocol_works():
    mesh = hexdual.grid(1, 1, 2, label_sides=True)
    for protocol in range(pickle.HIGHEST_PROTOCOL + 1):
        assert fingerprint(pickle.loads(pickle.dumps(mesh, protocol=protocol))) == fingerprint(mesh), protocol


def test_names_that_are_not_utf8_survive_a_pickle(tmp_path):
    # A Gmsh physical name in Latin-1, which Gmsh files keep byte for byte: so does a pickle.
    (tmp_path / "deck.inp").write_bytes(one_hex_deck(b"STEEL"))
    hexdual.read(tmp_path / "deck.inp").write(tmp_path / "named.msh")
    text = (tmp_path / "named.msh").read_bytes()
    assert b"STEEL" in text
    (tmp_path / "latin1.msh").write_bytes(text.replace(b"STEEL", b"ST\xc4EL"))
    mesh = hexdual.read(tmp_path / "latin1.msh")
    mesh.write(tmp_path / "original.msh")
    pickle.loads(pickle.dumps(mesh)).write(tmp_path / "unpickled.msh")
    written = (tmp_path / "unpickled.msh").read_bytes()
    assert written == (tmp_path / "original.msh").read_bytes() and b"ST\xc4EL" in written


def test_a_state_that_is_not_a_pickled_mesh_is_refused():
    rebuild, (state,) = hexdual.grid(1, 1, 1).__reduce__()
    assert fingerprint(rebuild(state)) == fingerprint(hexdual.grid(1, 1, 1))
    numbers = state[8][:2] + (np.arange(3, dtype=np.uint64),) + state[8][3:]  # 3 numbers for 1 hex
    for bad in [(), (2,) + state[1:], (True,) + state[1:], (2 ** 70,) + state[1:], state[:5],
                state[:2] + (3,) + state[3:], state[:1] + ("text",) + state[2:], state[:8] + (numbers,) + state[9:],
                state[:9] + (1,) + state[10:], state[:3] + (None,) + state[4:], state[:5] + (None,) + state[6:],
                state[:7] + (None,) + state[8:], None, list(state), "state"]:
        with pytest.raises(ValueError, match="not the state of a hexdual.Mesh"):
            rebuild(bad)
    with pytest.raises(hexdual.ParseError, match="pickled hexdual.Mesh"):
        rebuild(state[:1] + (b"Vertices\nnonsense",) + state[2:])


def instances_of_every_class():
    """One instance of each class the module binds, made as a user makes them."""
    mesh = hexdual.grid(1, 1, 2)
    dual = mesh.dual()
    flipped = hexdual.flip_side("30")
    return {"Mesh": mesh, "Dual": dual, "Sheet": dual.sheets[0], "Chord": dual.chords[0],
            "Change": mesh.copy().atomic_pillow("quad@0.5,0.5,1"), "Finding": hexdual.Mesh.from_arrays(
                [[0, 0, 0]] * 8, [[0, 0, 0, 0, 0, 0, 0, 0]]).source_findings[0],
            "ValidationReport": mesh.validate(), "FlipPlace": flipped.flip_places("30")[0],
            "FlipResult": flipped.flip("30")}


def run_apart(script):
    """Runs `script` in another interpreter, so that an abort fails this test instead of the whole run."""
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=120,
                          env=dict(os.environ, PYTHONPATH=os.pathsep.join(sys.path)))
    assert done.returncode == 0, done.stderr
    return done.stdout


def test_every_class_is_covered_by_the_instances():
    bound = {name for name in dir(hexdual) if isinstance(getattr(hexdual, name), type)
             and not issubclass(getattr(hexdual, name), BaseException)}
    assert bound == set(instances_of_every_class())


def test_pickling_or_copying_what_cannot_be_pickled_is_a_type_error():
    # pickle's protocols 0 and 1 used to abort the interpreter on a Dual, Sheet, Change... (pybind11 calls
    # its base class on the instance).
    out = run_apart("""
import copy, pickle, sys
sys.path.insert(0, %r)
from test_mesh_and_io import instances_of_every_class
for name, value in instances_of_every_class().items():
    if name == "Mesh":
        continue
    for attempt in [lambda p=p: pickle.dumps(value, protocol=p) for p in range(pickle.HIGHEST_PROTOCOL + 1)] + [
            lambda: copy.copy(value), lambda: copy.deepcopy(value), value.__reduce__, lambda: value.__reduce_ex__(0)]:
        try:
            attempt()
            raise SystemExit(name + " was pickled")
        except TypeError as error:
            assert str(error) == "cannot pickle 'hexdual.%%s' object" %% name, error
print("refused")
""" % os.path.dirname(__file__))
    assert out.strip() == "refused"


def test_an_instance_made_by_new_without_init_is_a_type_error_not_garbage():
    # Its storage is allocated, not constructed: every method and property refuses it.
    out = run_apart("""
import sys
sys.path.insert(0, %r)
from test_mesh_and_io import instances_of_every_class
tried = 0
for name, value in instances_of_every_class().items():
    cls = type(value)
    empty = cls.__new__(cls)
    for attribute, member in vars(cls).items():  # its own: object's __repr__ reads nothing of C++
        if attribute.startswith("__") and attribute not in ("__repr__", "__len__", "__copy__", "__reduce__"):
            continue
        if isinstance(member, (staticmethod, classmethod)):
            continue  # a static method or class method: no instance
        try:
            got = getattr(empty, attribute)
            if callable(got):
                got()
        except TypeError as error:
            if "incompatible function arguments" in str(error):
                continue  # arguments were missing: the instance was never read
            assert "was made by __new__ without __init__" in str(error) or name != "Mesh" and \
                "cannot pickle" in str(error), (name, attribute, error)
            tried += 1
            continue
        raise SystemExit(name + "." + attribute + " used an uninitialised instance")
print(tried)
""" % os.path.dirname(__file__))
    assert int(out) >= 40  # properties and argument-free methods of the nine classes


def test_compact_renumbers_densely_and_returns_the_maps():
    mesh = hexdual.grid(1, 1, 2)
    change = mesh.face_shrink("quad@0.5,0.5,1")
    assert max(mesh.hex_ids()) >= mesh.num_hexes  # H and K are gone, their successors are new ids
    maps = mesh.compact()
    assert mesh.hex_ids().tolist() == list(range(6))
    for old in change.deleted_hexes:
        assert maps["hexes"][old] == -1
    assert sorted(maps["hexes"][h] for h in change.created_hexes) == list(range(6))
    assert not mesh.can_undo
    assert mesh.validate(check_geometry=False).valid


def test_reading_reports_progress_for_a_real_mesh(shared_data):
    fractions = []
    mesh = hexdual.read(shared_data / "real" / "rockerarm.mesh", progress=fractions.append)
    reference = meshio.read(shared_data / "real" / "rockerarm.mesh")
    assert mesh.num_hexes == len(reference.cells_dict["hexahedron"])
    assert fractions and all(0.0 <= f <= 1.0 for f in fractions) and fractions == sorted(fractions)


def test_the_readme_example_runs(tmp_path, monkeypatch):
    """The README's snippet runs as printed, from any directory (it builds its mesh): the face shrink and its
    smoothing are undone back to the 6^3 grid, 216 hexes, and the sheet diagram is written."""
    readme = (pathlib.Path(__file__).parents[2] / "README.md").read_text()
    section = readme.split("## Using the Python module", 1)[1]
    code = section.split("```python", 1)[1].split("```", 1)[0]
    monkeypatch.chdir(tmp_path)
    namespace = {}
    exec(compile(code, "README.md", "exec"), namespace)  # noqa: S102 - our own README
    mesh = namespace["mesh"]
    assert mesh.num_hexes == 6**3
    assert len(namespace["sheets"]) == 3 * 6  # one sheet per layer of hexes along each axis
    assert not mesh.can_undo and (tmp_path / "sheet0.svg").read_text().startswith("<")


def test_accessors_check_ids_as_the_operations_do():
    """Accessors and the dual take an int or a numpy integer: a bool or a float is a TypeError, an id past 64
    bits an IndexError like any id no entity has (review: pybind's 'incompatible function arguments', and
    position(True) was vertex 1)."""
    mesh = hexdual.grid(2, 2, 2)
    dual = mesh.dual()
    assert mesh.position(np.uint32(3)) == mesh.position(3)
    for accessor in (mesh.position, mesh.quad_label, mesh.hex_vertices, mesh.edges_at_vertex, dual.sheet):
        for wrong in (True, 1.0, "1"):
            with pytest.raises(TypeError, match="id is an int"):
                accessor(wrong)
        for missing in (-1, 10**6, 2**70):
            with pytest.raises(IndexError, match="does not exist"):
                accessor(missing)
    with pytest.raises(IndexError):
        mesh.set_quad_label(2**40, 3)
    assert not mesh.can_undo
