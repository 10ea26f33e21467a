"""The dual operations from Python: their deltas (operations.md), the paper's claims, all or nothing,
undo and redo, scripts, and file numbers carried through edits."""
import pathlib
import re
import sys
import warnings

import numpy as np
import pytest

import hexdual
from conftest import fingerprint


def counts(mesh):
    return np.array([mesh.num_vertices, mesh.num_edges, mesh.num_quads, mesh.num_hexes])


def interior_quads(mesh):
    return [q for q in mesh.quad_ids().tolist() if len(mesh.quad_hexes(q)) == 2]


@pytest.mark.parametrize("where", ["interior", "boundary"])
def test_atomic_pillow_adds_4_8_6_2_and_one_sheet(where):
    mesh = hexdual.grid(2, 2, 2)
    quad = interior_quads(mesh)[0] if where == "interior" else mesh.boundary_quads()[0]
    before, sheets = counts(mesh), mesh.dual().num_sheets
    change = mesh.atomic_pillow(int(quad))
    assert (counts(mesh) - before).tolist() == [4, 8, 6, 2]
    assert mesh.dual().num_sheets == sheets + 1
    assert len(change.created_hexes) == 2
    # The pillow's two hexes are on the same 8 vertices and share 5 quads.
    p1, p2 = change.created_hexes
    assert sorted(mesh.hex_vertices(p1)) == sorted(mesh.hex_vertices(p2))
    assert len(set(mesh.hex_quads(p1)) & set(mesh.hex_quads(p2))) == 5
    report = mesh.validate()
    assert not report.valid and report.count("hexes-share-identical-vertices") >= 1
    assert report.count("quads-share-identical-vertices") >= 1


def test_face_shrink_adds_4_12_12_4_and_no_sheet():
    mesh = hexdual.grid(2, 2, 2)
    before, sheets = counts(mesh), mesh.dual().num_sheets
    change = mesh.face_shrink("quad@1,0.5,0.5")
    assert (counts(mesh) - before).tolist() == [4, 12, 12, 4]
    assert mesh.dual().num_sheets == sheets
    assert len(change.replaced_hexes) == 2 and len(change.created_hexes) == 6
    assert mesh.validate(check_geometry=False).valid


def quads_sharing_edges(mesh, k):
    """The pairs of quads that share exactly k edges."""
    shared = {}
    for e in mesh.edge_ids().tolist():
        around = sorted(mesh.quads_at_edge(e))
        for i, a in enumerate(around):
            for b in around[i + 1:]:
                shared[(a, b)] = shared.get((a, b), 0) + 1
    return [pair for pair, count in shared.items() if count == k]


def test_open_collapse_of_two_quads_sharing_an_edge_removes_2_vertices_and_2_edges():
    # k = 1: two quads opposite each other around the interior edge (2,2,1)-(2,2,2) of a 4x4x4 grid.
    start = hexdual.grid(4, 4, 4)
    mesh = start.copy()
    q1, q2 = mesh.select("quad@1.5,2,1.5"), mesh.select("quad@2.5,2,1.5")
    assert len(q1) == len(q2) == 1 and len(set(mesh.quad_edges(q1[0])) & set(mesh.quad_edges(q2[0]))) == 1
    mesh.open_collapse(q1[0], q2[0])
    assert (counts(mesh) - counts(start)).tolist() == [-2, -2, 0, 0]
    # Its result holds two quads sharing 3 edges, and the OC3 on them undoes it (operations.md).
    pairs = quads_sharing_edges(mesh, 3)
    assert pairs
    undone = []
    for a, b in pairs:
        attempt = mesh.copy()
        try:
            attempt.open_collapse_inverse(a, b)
        except hexdual.OperationError:
            continue
        undone.append(hexdual.isomorphic(attempt, start, fix_boundary=True))
    assert undone and all(undone)


def test_the_paper_pillow_then_shrink_gives_the_7_hex_pillow_and_two_shrinks_give_the_02_side():
    # Section 3.1: AP on a face of one hex, then FS on the face it shares with an AP hex: the 03 side.
    mesh = hexdual.flip_side("30")
    quad = mesh.boundary_quads()[0]
    change = mesh.atomic_pillow(int(quad))
    pillow_hex = change.created_hexes[0]
    outer = [q for q in mesh.hex_quads(pillow_hex) if len(mesh.quad_hexes(q)) == 2
             and set(mesh.quad_hexes(q)) - set(change.created_hexes)]
    assert len(outer) == 1
    mesh.face_shrink(outer[0])
    assert mesh.num_hexes == 7
    assert hexdual.isomorphic(mesh, hexdual.flip_side("03"))
    # FS on the quad between two hexes: the 02 side.
    two = hexdual.flip_side("20")
    two.face_shrink(interior_quads(two)[0])
    assert hexdual.isomorphic(two, hexdual.flip_side("02"))


def test_every_operation_followed_by_its_inverse_gives_the_mesh_back():
    start = hexdual.grid(2, 2, 2, jitter=0.1, seed=5)
    pillow = start.copy()
    change = pillow.atomic_pillow(interior_quads(pillow)[0])
    pillow.atomic_pillow_inverse(change.created_hexes[0])
    assert hexdual.isomorphic(pillow, start, fix_boundary=True)
    shrink = start.copy()
    change = shrink.face_shrink(interior_quads(shrink)[0])
    shrink.face_shrink_inverse(change.created_quads[0])
    assert hexdual.isomorphic(shrink, start, fix_boundary=True)


def test_a_refused_operation_names_its_precondition_and_changes_nothing():
    mesh = hexdual.grid(2, 1, 1)
    before = fingerprint(mesh)
    boundary = int(mesh.boundary_quads()[0])
    with pytest.raises(hexdual.OperationError) as caught:
        mesh.face_shrink(boundary)
    assert caught.value.operation == "face-shrink"
    assert caught.value.precondition == "quad-interior"
    assert f"quad {boundary}" in str(caught.value)
    with pytest.raises(hexdual.OperationError):
        mesh.atomic_pillow_inverse(0)  # no pillow
    with pytest.raises(hexdual.OperationError):
        mesh.atomic_pillow(999)
    with pytest.raises(ValueError):
        mesh.apply("fs hex:0")  # FS takes a quad
    with pytest.raises(TypeError):
        mesh.face_shrink(1.5)
    assert fingerprint(mesh) == before and not mesh.can_undo


@pytest.mark.filterwarnings("ignore:fs quad@0.5,0.5,1:UserWarning")  # a shrink that cannot end valid: not the point here
def test_undo_and_redo_walk_the_history_exactly():
    mesh = hexdual.grid(3, 3, 3, label_sides=True)
    states = [fingerprint(mesh)]
    mesh.face_shrink("quad@1.5,1.5,1")
    states.append(fingerprint(mesh))
    assert mesh.smooth()["outcome"] == "smoothed"
    states.append(fingerprint(mesh))
    mesh.atomic_pillow("quad@0.5,0.5,0")
    states.append(fingerprint(mesh))
    assert len(mesh.history) == 3
    for expected in reversed(states[:-1]):
        mesh.undo()
        assert fingerprint(mesh) == expected
    with pytest.raises(IndexError):
        mesh.undo()
    for expected in states[1:]:
        mesh.redo()
        assert fingerprint(mesh) == expected
    assert not mesh.can_redo
    mesh.undo()
    mesh.face_shrink("quad@0.5,0.5,1")  # a new step drops the undone one
    assert not mesh.can_redo and len(mesh.history) == 3


def test_a_point_names_the_quad_on_which_the_operation_applies():
    # After a pillow two quads share one centroid; FS applies only to the interior one.
    mesh = hexdual.grid(1, 1, 1)
    mesh.atomic_pillow("quad@0.5,0.5,0")
    assert len(mesh.select("quad@0.5,0.5,0")) == 2
    resolved = mesh.resolve("fs quad@0.5,0.5,0")
    assert re.fullmatch(r"fs quad:\d+", resolved)
    quad = int(resolved.split(":")[1])
    assert len(mesh.quad_hexes(quad)) == 2


def test_a_script_is_all_or_nothing_and_its_error_names_the_line():
    mesh = hexdual.grid(2, 2, 2)
    before = fingerprint(mesh)
    script = "# two shrinks, the second on a boundary quad\nfs quad@1,0.5,0.5\n\nfs quad@0.5,0.5,0\n"
    with pytest.raises(hexdual.OperationError, match=r"line 4: fs quad@0.5,0.5,0") as caught:
        mesh.apply_script(script)
    assert caught.value.precondition == "quad-interior"
    assert fingerprint(mesh) == before and not mesh.can_undo
    changes = mesh.apply_script("fs quad@1,0.5,0.5\nap quad@0.5,0.5,0\n")
    assert len(changes) == 2 and len(mesh.history) == 1
    assert (counts(mesh) - counts(hexdual.grid(2, 2, 2))).tolist() == [8, 20, 18, 6]
    with pytest.raises(ValueError, match="line 1"):
        mesh.apply_script("grow quad:1\n")


def test_numpy_ids_name_entities_and_impossible_ids_are_index_errors():
    mesh = hexdual.grid(2, 2, 2)
    quad = mesh.quad_ids()[interior_quads(mesh)[0]]  # a numpy.uint32, as the module's arrays hold ids
    assert isinstance(quad, np.integer)
    mesh.face_shrink(quad)
    before = fingerprint(mesh)
    for wrong in (2**63, -1, 2**32):
        with pytest.raises(IndexError, match="does not exist"):
            mesh.atomic_pillow(wrong)
    with pytest.raises(TypeError):
        mesh.atomic_pillow(True)
    assert fingerprint(mesh) == before


def test_a_warning_raised_as_an_error_leaves_the_mesh_as_it_was():
    mesh = hexdual.grid(2, 2, 2, label_sides=True)
    top = mesh.select("quad@0.5,0.5,2")[0]
    pillow = mesh.atomic_pillow(top)
    mesh.set_quad_label(top, 9)
    before, history = fingerprint(mesh), mesh.history
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with pytest.raises(UserWarning, match="lost their label"):
            mesh.atomic_pillow_inverse(pillow.created_hexes[0])
    assert fingerprint(mesh) == before and mesh.history == history
    # The ids the refused step took are given back: the next pillow gets the ids it gets on a copy.
    copy = mesh.copy()
    assert mesh.atomic_pillow(0).created_hexes == copy.atomic_pillow(0).created_hexes
    mesh.undo()
    with pytest.warns(UserWarning, match=r"lost their label \(9\)"):
        change = mesh.atomic_pillow_inverse(pillow.created_hexes[0])
    assert change.lost_quad_labels == [9]


def test_a_step_taken_back_for_its_warning_leaves_the_redo_history_as_it_was(tmp_path):
    # A labelled 2x2x2 grid read from Abaqus: a pillow on a top quad, the quad labelled 9 (the pillow's
    # inverse would lose it), a pillow on a bottom quad undone, so that it can be redone. The inverse,
    # refused for its warning, is taken back: the bottom pillow can still be redone, with the file's element
    # numbers as before.
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the sides' labels are written as surfaces without names
        hexdual.grid(2, 2, 2, label_sides=True).write(tmp_path / "grid.inp")
    mesh = hexdual.read(tmp_path / "grid.inp")
    top = mesh.select("quad@0.5,0.5,2")[0]
    pillow = mesh.atomic_pillow(top)
    mesh.set_quad_label(top, 9)
    mesh.atomic_pillow("quad@0.5,0.5,0")
    after, history = fingerprint(mesh), mesh.history
    numbers = [mesh.hex_file_number(h) for h in mesh.hex_ids().tolist()]
    assert sorted(n for n in numbers if n is not None) == list(range(1, 9))
    mesh.undo()
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with pytest.raises(UserWarning, match="lost their label"):
            mesh.atomic_pillow_inverse(pillow.created_hexes[0])
    assert mesh.can_redo
    mesh.redo()
    assert fingerprint(mesh) == after and mesh.history == history
    assert [mesh.hex_file_number(h) for h in mesh.hex_ids().tolist()] == numbers


def test_the_clis_warnings_before_an_operation_are_python_warnings():
    """A point far outside the quad nearest to it, and a face shrink that no geometry can make valid: the
    operation runs, with a warning; raised as an error, the warning stops it before anything changes."""
    mesh = hexdual.grid(2, 2, 2)
    with pytest.warns(UserWarning, match=r"'quad@0.5,0.5,40' is .* from the nearest quad .*far outside"):
        mesh.apply("ap quad@0.5,0.5,40")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        mesh.apply("ap quad@0.5,0.5,0")  # near its quad: no warning
    # In a 4 x 3 x 3 block the quad at x = 2 shrinks without a warning; its inner quad, at the same centroid,
    # has an edge with 3 hexes (H', K' and a ring hex), so shrinking it cannot end valid.
    block = hexdual.grid(4, 3, 3)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        block.face_shrink("quad@2,1.5,1.5")
    before, history = fingerprint(block), block.history
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with pytest.raises(UserWarning, match="has 3 hexes"):
            block.face_shrink("quad@2,1.5,1.5")
    assert fingerprint(block) == before and block.history == history
    with pytest.warns(UserWarning, match="line 2: fs quad@2,1.5,1.5: .*has 3 hexes"):
        block.apply_script("# the inner quad again\nfs quad@2,1.5,1.5\n")
    assert block.num_hexes == 36 + 8
    # Raised as an error inside a script, the warning takes the whole script back.
    again = hexdual.grid(4, 3, 3)
    before = fingerprint(again)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with pytest.raises(UserWarning, match="line 2"):
            again.apply_script("fs quad@2,1.5,1.5\nfs quad@2,1.5,1.5\n")
    assert fingerprint(again) == before and not again.can_undo


def test_warnings_name_the_line_that_called_the_module():
    """So that warnings filters by module and the once-per-place default work: the line of the call."""
    mesh = hexdual.grid(2, 2, 2, label_sides=True)
    top = mesh.select("quad@0.5,0.5,2")[0]
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        line = sys._getframe().f_lineno + 1
        pillow = mesh.apply("ap quad@0.5,0.5,40")
        mesh.set_quad_label(top, 9)
        mesh.atomic_pillow_inverse(pillow.created_hexes[0])  # label 9, now inside, is lost: a second warning
    assert [(pathlib.Path(w.filename).name, w.lineno) for w in caught] == [
        ("test_operations.py", line), ("test_operations.py", line + 2)]


def test_a_bad_file_number_in_a_script_names_its_line(tmp_path):
    deck = tmp_path / "block.inp"
    hexdual.grid(2, 2, 2).write(deck)
    mesh = hexdual.read(deck)
    with pytest.raises(hexdual.OperationError, match=r"no element 999 of the input file \(line 2: ap-inverse hex#999\)"):
        mesh.apply_script("fs quad@1,0.5,0.5\nap-inverse hex#999\n")
    assert not mesh.can_undo


def test_an_empty_script_is_refused():
    mesh = hexdual.grid(1, 1, 1)
    for script in ("", "\n", "# nothing\n"):
        with pytest.raises(ValueError, match="no operation"):
            mesh.apply_script(script)
    assert not mesh.can_undo


def test_apply_takes_one_operation_with_any_selector_and_returns_its_change():
    mesh = hexdual.grid(1, 1, 2)
    change = mesh.apply("ap quad@0.5,0.5,0  # a comment after the operation")
    assert isinstance(change, hexdual.Change) and len(change.created_hexes) == 2
    with pytest.raises(ValueError, match="apply_script"):
        mesh.apply("fs quad@0.5,0.5,1\nfs quad@0.5,0.5,1.5")
    assert len(mesh.history) == 1


def abaqus_column(nz, first_node=101, first_element=5001):
    """A 1 x 1 x nz column of hexes as an Abaqus deck with its own node and element numbers."""
    grid = hexdual.grid(1, 1, nz)
    points, hexes = grid.to_arrays()
    lines = ["*NODE"]
    lines += [f"{first_node + i}, {x}, {y}, {z}" for i, (x, y, z) in enumerate(points.tolist())]
    lines.append("*ELEMENT, TYPE=C3D8R, ELSET=COLUMN")
    lines += [f"{first_element + i}, " + ", ".join(str(first_node + c) for c in row) for i, row in enumerate(hexes.tolist())]
    return "\n".join(lines) + "\n"


def written_elements(path):
    """Element number -> node numbers, from an Abaqus deck."""
    elements, in_elements = {}, False
    for line in path.read_text().splitlines():
        if line.startswith("*"):
            in_elements = line.upper().startswith("*ELEMENT")
            continue
        if in_elements and line.strip():
            numbers = [int(n) for n in line.replace(",", " ").split()]
            elements[numbers[0]] = numbers[1:]
    return elements


def test_file_numbers_go_through_edits_undo_and_redo(tmp_path):
    deck = tmp_path / "column.inp"
    deck.write_text(abaqus_column(3))
    mesh = hexdual.read(deck)
    bottom = {101, 102, 103, 104}  # the z = 0 nodes: corners of element 5001 only
    mesh.face_shrink("quad@0.5,0.5,1")  # between 5001 and 5002
    mesh.write(tmp_path / "shrunk.inp")
    elements = written_elements(tmp_path / "shrunk.inp")
    assert sorted(elements) == [5001, 5002, 5003, 5004, 5005, 5006, 5007]
    assert bottom <= set(elements[5001])  # H's successor kept H's number
    assert "C3D8R" in (tmp_path / "shrunk.inp").read_text()
    # Undo gives the file's numbers back; a pillow's hexes are new and have none.
    mesh.undo()
    assert [mesh.hex_file_number(h) for h in mesh.hex_ids().tolist()] == [5001, 5002, 5003]
    change = mesh.atomic_pillow("quad@0.5,0.5,3")
    assert [mesh.hex_file_number(h) for h in change.created_hexes] == [None, None]
    assert sorted(mesh.hex_file_number(h) for h in mesh.hex_ids().tolist() if h not in change.created_hexes) == [
        5001, 5002, 5003]
    assert mesh.vertex_file_number(0) == 101
    mesh.undo()
    mesh.redo()
    mesh.undo()
    mesh.face_shrink("quad@0.5,0.5,2")  # between 5002 and 5003
    mesh.write(tmp_path / "again.inp")
    elements = written_elements(tmp_path / "again.inp")
    assert sorted(elements) == [5001, 5002, 5003, 5004, 5005, 5006, 5007]
    assert elements[5001] == [101, 102, 104, 103, 105, 106, 108, 107]  # untouched
    # A file number names the hex it numbers, and its successor after an edit.
    assert mesh.select("hex#5003") and mesh.hex_vertices(mesh.select("hex#5003")[0])
    mesh.undo()
    mesh.redo()
    mesh.write(tmp_path / "redone.inp")
    assert written_elements(tmp_path / "redone.inp") == elements
    # Vertices made since the read have no node number, and none names them, also after compaction.
    new_vertex = max(mesh.vertex_ids().tolist())
    assert mesh.vertex_file_number(new_vertex) is None
    with pytest.raises(hexdual.OperationError):
        mesh.select(f"vertex#{max(mesh.vertex_file_number(v) or 0 for v in mesh.vertex_ids().tolist()) + 1}")
    mesh.compact()
    numbers = [mesh.vertex_file_number(v) for v in mesh.vertex_ids().tolist()]
    assert sorted(n for n in numbers if n is not None) == list(range(101, 117)) and numbers.count(None) == 4
    assert sorted(n for n in (mesh.hex_file_number(h) for h in mesh.hex_ids().tolist()) if n) == [5001, 5002, 5003]


def test_numbers_of_hexes_deleted_before_compact_are_never_given_again(tmp_path):
    """A (3,0) flip replaces element 36, the last of a 4 x 3 x 3 block written as Abaqus (elements 1..36 in
    the grid's order): after compact() its 7 hexes are still numbered after it, 37..43, as the CLI numbers
    them (it never compacts)."""
    deck = tmp_path / "block.inp"
    hexdual.grid(4, 3, 3).write(deck)
    mesh = hexdual.read(deck)
    mesh.flip("30", containing=["hex#36"])
    mesh.compact()
    mesh.write(tmp_path / "flipped.inp")
    assert sorted(written_elements(tmp_path / "flipped.inp")) == list(range(1, 36)) + list(range(37, 44))


def test_pillow_of_a_box_and_of_ids_and_undo():
    mesh = hexdual.grid(4, 4, 4)
    before, sheets = fingerprint(mesh), mesh.dual().num_sheets
    change = mesh.pillow("box=1,1,1,3,3,3")  # the 2x2x2 block in the middle
    assert (counts(mesh) - np.array([125, 300, 240, 64])).tolist() == [26, 74, 72, 24]
    assert len(change.replaced_hexes) == 8 and len(change.replaced_quads) == 12
    assert mesh.dual().num_sheets == sheets + 1 and mesh.validate().valid
    mesh.undo()
    assert fingerprint(mesh) == before
    one = hexdual.grid(1, 1, 1)
    one.pillow([0], boundary=True)
    assert one.num_hexes == 7 and one.validate().valid


def test_a_pillow_that_would_pinch_raises_and_changes_nothing():
    mesh = hexdual.grid(2, 2, 2)
    before = fingerprint(mesh)
    with pytest.raises(hexdual.OperationError) as error:
        mesh.pillow([1, 2, 3, 4, 5, 6])
    assert error.value.precondition == "disk-at-vertex"
    assert fingerprint(mesh) == before and not mesh.can_undo
    # Bytes iterate as numbers: b"hex:0" would pillow hexes 104, 101, 120, ... (review).
    for wrong in (b"hex:0", bytearray(b"hex:0")):
        with pytest.raises(TypeError, match="not bytes"):
            mesh.pillow(wrong)
    assert fingerprint(mesh) == before and not mesh.can_undo


def test_extract_sheet_undoes_a_pillow():
    mesh = hexdual.grid(3, 3, 3)
    before = counts(mesh)
    mesh.pillow(["hex@1.5,1.5,1.5"])
    # The edge from the centre hex's corner (1,1,1) to its copy, a quarter of the way in.
    change = mesh.extract_sheet("edge@1.1,1.1,1.1")
    assert counts(mesh).tolist() == before.tolist() and mesh.validate().valid
    assert len(change.deleted_hexes) - len(change.created_hexes) == 6
    with pytest.raises(hexdual.OperationError) as error:
        hexdual.grid(1, 1, 1).extract_sheet(0)
    assert error.value.precondition == "sheet-leaves-entities"


def test_dice_sheet_cuts_a_layer_and_undoes():
    mesh = hexdual.grid(2, 2, 2)
    before = counts(mesh)
    # The x-layer 0 < x < 1 (9 edges, 12 side quads, 4 hexes) into 3: by hand, +2 * (9, 9 + 12, 12 + 4, 4).
    change = mesh.dice_sheet("edge@0.5,0,0", 3)
    assert (counts(mesh) - before).tolist() == [18, 42, 32, 8]
    assert len(change.deleted_hexes) == 4 and len(change.created_hexes) == 12
    assert mesh.validate().valid
    mesh.undo()
    assert counts(mesh).tolist() == before.tolist()
    with pytest.raises(hexdual.OperationError) as error:
        mesh.dice_sheet(0, 1)
    assert error.value.precondition == "parts-in-range"


def test_dice_sheet_graded_from_a_vertex():
    mesh = hexdual.grid(2, 2, 2)
    mesh.dice_sheet("edge@0,0,0.5", [1, 2.5, 4], from_vertex="vertex@0,0,1")  # the thinnest at z = 1
    heights = sorted(set(np.round(mesh.positions()[:, 2], 9)))
    assert heights == [0, round(1 - 3.5 / 7.5, 9), round(1 - 1 / 7.5, 9), 1, 2]
    with pytest.raises(ValueError):
        mesh.dice_sheet(0, [1, 2])  # not symmetric: which end is first must be said


def ring(n=16, radii=(1.0, 1.5)):
    """n hexes around between two cylinders, z from 0 to 0.5: every vertex on the exact surfaces."""
    angles = 2 * np.pi * np.arange(n) / n
    points = [(r * np.cos(a), r * np.sin(a), z) for z in (0, 0.5) for r in radii for a in angles]
    p = lambda i, r, z: i % n + n * (r + 2 * z)
    hexes = [[p(i, 0, 0), p(i, 1, 0), p(i + 1, 1, 0), p(i + 1, 0, 0), p(i, 0, 1), p(i, 1, 1), p(i + 1, 1, 1), p(i + 1, 0, 1)]
             for i in range(n)]
    return hexdual.Mesh.from_arrays(np.array(points), np.array(hexes))


def edge_around(mesh):
    """The edge of ring() from (1, 0, 0) to the next vertex around the inner cylinder at z = 0."""
    for e in mesh.edge_ids().tolist():
        a, b = (np.array(mesh.position(v)) for v in mesh.edge_vertices(e))
        if a[2] == b[2] == 0 and {tuple(np.round(a, 9)), tuple(np.round(b, 9))} >= {(1.0, 0.0, 0.0)} and \
                abs(np.hypot(*a[:2]) - np.hypot(*b[:2])) < 1e-12:
            return e
    raise AssertionError("no edge around")


def test_curved_dicing_puts_the_new_rim_vertices_on_the_circles():
    straight, curved = ring(), ring()
    # The sheet of the edges around between angles 0 and 2 pi / 16: it cuts the 4 rims (creases).
    straight.dice_sheet(edge_around(straight), 2)
    curved.dice_sheet(edge_around(curved), 2, curved=True, feature_angle=45)
    assert curved.history[-1].endswith(" 2 curved=45")

    def off(mesh):  # the farthest a vertex is from the nearer cylinder
        r = np.hypot(mesh.positions()[:, 0], mesh.positions()[:, 1])
        return np.max(np.minimum(abs(r - 1.0), abs(r - 1.5)))
    # A chord's midpoint is R (1 - cos(pi / 16)) = 0.029 inside the outer circle.
    assert off(straight) > 0.02 and off(curved) < 1e-3
    assert curved.validate().valid
    with pytest.raises(ValueError, match="feature_angle needs curved=True"):
        curved.dice_sheet(0, 2, feature_angle=45)
    with pytest.raises(hexdual.OperationError) as error:
        curved.dice_sheet(0, 2, curved=True, feature_angle=200)
    assert error.value.precondition == "feature-angle-in-range"
    with pytest.raises(TypeError):
        curved.dice_sheet(0, 2, None, True)  # curved is keyword-only
    for not_a_number in (float("nan"), float("inf")):
        with pytest.raises(ValueError, match="finite"):
            curved.dice_sheet(0, 2, curved=True, feature_angle=not_a_number)
        with pytest.raises(ValueError, match="finite"):
            curved.refine(2, curved=True, feature_angle=not_a_number)


def test_refine_cuts_every_hex_into_parts_cubed_and_undoes():
    mesh = hexdual.grid(2, 1, 1, label_sides=True)
    before = counts(mesh)
    change = mesh.refine(3)
    assert mesh.num_hexes == 2 * 27 and len(change.deleted_hexes) == 2 and mesh.validate().valid
    # The 2 x 1 x 1 grid refined by 3 is the 6 x 3 x 3 grid: 7 * 4 * 4 vertices.
    assert mesh.num_vertices == 7 * 4 * 4
    mesh.undo()
    assert counts(mesh).tolist() == before.tolist()
    with pytest.raises(hexdual.OperationError) as error:
        mesh.refine(11)
    assert error.value.precondition == "parts-in-range"


def test_curved_refinement_keeps_a_box_as_it_is_and_refuses_a_bad_angle():
    # A box's faces are flat and its creases straight: curved and straight refinement agree.
    straight, curved = hexdual.grid(2, 2, 1), hexdual.grid(2, 2, 1)
    straight.refine(2)
    curved.refine(2, curved=True, feature_angle=45.0)
    assert np.allclose(straight.positions(), curved.positions(), atol=1e-12)
    assert curved.history[-1] == "refine 2 curved=45"  # as dice-sheet's script text names it
    with pytest.raises(hexdual.OperationError) as error:
        curved.refine(2, curved=True, feature_angle=0.0)
    assert error.value.precondition == "feature-angle-in-range"
    with pytest.raises(TypeError):
        curved.refine(2, True)  # curved is keyword-only
    # An angle without curved would be ignored: refused, the mesh unchanged (as the CLI refuses it).
    before = curved.positions()
    with pytest.raises(ValueError, match="feature_angle needs curved=True"):
        curved.refine(2, feature_angle=45.0)
    assert np.array_equal(curved.positions(), before) and curved.history[-1] == "refine 2 curved=45"


def test_refine_is_a_script_line_and_its_history_line_replays_it():
    # refine(...) and apply("refine ...") are one operation; the history's line applies again as it stands.
    for call, line in [(lambda m: m.refine(2), "refine 2"),
                       (lambda m: m.refine(3, curved=True), "refine 3 curved"),
                       (lambda m: m.refine(2, curved=True, feature_angle=22.5), "refine 2 curved=22.5")]:
        by_method, by_line = hexdual.grid(2, 1, 1, label_sides=True), hexdual.grid(2, 1, 1, label_sides=True)
        call(by_method)
        assert by_method.history[-1] == line
        by_line.apply(by_method.history[-1])
        assert by_line.history[-1] == line
        assert fingerprint(by_line) == fingerprint(by_method)
    mesh = hexdual.grid(1, 1, 1)
    for bad in ["refine", "refine 2 3", "refine 2 flat"]:
        with pytest.raises(ValueError):
            mesh.apply(bad)
    with pytest.raises(hexdual.OperationError) as error:
        mesh.apply("refine 11")
    assert error.value.precondition == "parts-in-range" and mesh.num_hexes == 1 and mesh.history == []
    assert "refine" in hexdual.operation_names


def test_a_script_that_refines_after_a_pillow_keeps_the_labels_separate_steps_keep():
    # The atomic pillow's new boundary quad takes the side's label at the end of the pillow; inside one
    # script the refinement that follows must see it too, so that every boundary piece is labelled.
    separate, script = hexdual.grid(2, 1, 1, label_sides=True), hexdual.grid(2, 1, 1, label_sides=True)
    separate.apply("ap quad@0,0.5,0.5")
    separate.apply("refine 2")
    changes = script.apply_script("ap quad@0,0.5,0.5\nrefine 2\n")
    assert len(changes) == 2 and len(script.history) == 1
    assert fingerprint(script) == fingerprint(separate)
    boundary = [q for q in script.quad_ids().tolist() if len(script.quad_hexes(q)) == 1]
    assert boundary and all(script.quad_label(q) > 0 for q in boundary)
    script.undo()
    assert script.num_hexes == 2
    # A label a line before the refinement loses is the script's, warned of once; no Change lists it.
    mesh = hexdual.grid(3, 2, 2, label_sides=True)
    mesh.set_quad_label(mesh.select("quad@2,1.5,1.5")[0], 4)  # an internal surface the face shrink removes
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        changes = mesh.apply_script("fs quad@2,1.5,1.5\nrefine 2")
    assert [list(c.lost_quad_labels) for c in changes] == [[], []]
    lost = [str(w.message) for w in caught if "lost their label" in str(w.message)]
    assert len(lost) == 1 and lost[0].startswith("script: 1 labelled quad(s) lost their label (4)")


def test_a_script_gives_what_its_lines_give_one_by_one_labels_included():
    # Each line carries its labels at its end, as alone: carried once over the whole script, quad 35 (the
    # dicing's piece of the pillow's new boundary quad) came out unlabelled.
    def labelled():
        mesh = hexdual.grid(2, 2, 1, label_sides=True)
        mesh.set_quad_label(8, 9)
        return mesh
    lines = ["ap quad:8", "dice-sheet edge:29 2", "extract-sheet edge:74", "refine 2"]
    one_by_one, script = labelled(), labelled()
    for line in lines:
        one_by_one.apply(line)
    script.apply_script("\n".join(lines))
    assert fingerprint(script) == fingerprint(one_by_one)
    script.undo()
    assert fingerprint(script) == fingerprint(labelled())


def test_dice_sheet_takes_a_whole_number_or_a_list_of_thicknesses():
    mesh = hexdual.grid(2, 1, 1)
    mesh.dice_sheet(0, np.int64(2))
    assert mesh.num_hexes == 3
    for wrong in ["11", 3.0, None]:
        with pytest.raises(TypeError):
            mesh.dice_sheet(0, wrong)
    with pytest.raises(hexdual.OperationError) as error:
        hexdual.grid(1, 1, 1).dice_sheet(0, [3])  # one thickness: one sheet
    assert error.value.precondition == "parts-in-range"
    # numpy arrays as their lists, a 0-d one as its number (review: an array passed as an index and gave
    # "'<NULL>' is not a number of sheets").
    graded = hexdual.grid(2, 1, 1)
    graded.dice_sheet(0, np.array([1.0, 2.0]), from_vertex=graded.edge_vertices(0)[0])
    assert graded.history == ["dice-sheet edge:0 1.0,2.0 from=vertex:0"]
    whole = hexdual.grid(2, 1, 1)
    whole.dice_sheet(0, np.array(3))
    assert whole.history == ["dice-sheet edge:0 3"]
    with pytest.raises(TypeError):
        hexdual.grid(2, 1, 1).dice_sheet(0, np.array(2.5))
    # A bad thickness is named as such, with or without from_vertex (it was "not symmetric" without), and one
    # too thin beside the others to give its layer any thickness in double precision is refused (review).
    for thicknesses, start in (([1, -1], None), ([1, -1], 0), ([1e-300, 1], 0)):
        mesh = hexdual.grid(2, 1, 1)
        before = fingerprint(mesh)
        with pytest.raises(hexdual.OperationError) as error:
            mesh.dice_sheet(0, thicknesses, start)
        assert error.value.precondition == "thicknesses-positive" and fingerprint(mesh) == before


def test_resolve_takes_one_operation_and_messages_show_control_characters():
    """resolve, like apply, takes one operation; a NUL in a line is shown as \\x00 rather than ending the
    message there (review)."""
    mesh = hexdual.grid(2, 2, 2)
    with pytest.raises(ValueError, match="resolve takes one operation"):
        mesh.resolve("ap quad:0\nap quad:1")
    assert mesh.resolve("ap quad:0  # a comment") == "ap quad:0"
    with pytest.raises(ValueError) as error:
        mesh.apply("ap quad:0\x00junk")
    assert "'0\\x00junk' is not an id" in str(error.value)
