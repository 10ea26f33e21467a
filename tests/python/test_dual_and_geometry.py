"""Sheets, chords and sheet diagrams from Python, against hand counts on a block; quality against Verdict's
definitions computed here with numpy; smoothing."""
import re
import xml.etree.ElementTree as ElementTree

import numpy as np
import pytest

import hexdual
from conftest import fingerprint

# Verdict's hex corners: each corner's three edges, in the order that makes det > 0 for a valid hex.
CORNER_EDGES = [(1, 3, 4), (2, 0, 5), (3, 1, 6), (0, 2, 7), (7, 5, 0), (4, 6, 1), (5, 7, 2), (6, 4, 3)]


def verdict_scaled_jacobian(x):
    """Verdict's hex scaled Jacobian of 8 corners (VTK order): the least normalised det over the 8 corners
    and the principal axes at the centre."""
    frames = [np.array([x[a] - x[c], x[b] - x[c], x[d] - x[c]]) for c, (a, b, d) in enumerate(CORNER_EDGES)]
    frames.append(np.array([
        (x[1] - x[0]) + (x[2] - x[3]) + (x[5] - x[4]) + (x[6] - x[7]),
        (x[3] - x[0]) + (x[2] - x[1]) + (x[7] - x[4]) + (x[6] - x[5]),
        (x[4] - x[0]) + (x[5] - x[1]) + (x[6] - x[2]) + (x[7] - x[3]),
    ]))
    return min(np.linalg.det(f) / np.prod(np.linalg.norm(f, axis=1)) for f in frames)


def test_a_block_has_one_sheet_per_layer_and_one_chord_per_column():
    nx, ny, nz = 2, 3, 4
    mesh = hexdual.grid(nx, ny, nz)
    dual = mesh.dual()
    assert dual.num_sheets == nx + ny + nz
    assert dual.num_chords == nx * ny + ny * nz + nx * nz
    # A sheet across x crosses ny * nz hexes and holds (ny + 1) (nz + 1) edges: a disc meeting the boundary.
    sizes = sorted((len(s.hexes), len(s.edges)) for s in dual.sheets)
    expected = sorted([(ny * nz, (ny + 1) * (nz + 1))] * nx + [(nx * nz, (nx + 1) * (nz + 1))] * ny +
                      [(nx * ny, (nx + 1) * (ny + 1))] * nz)
    assert sizes == expected
    for sheet in dual.sheets:
        assert sheet.meets_boundary and sheet.orientable and not sheet.self_intersecting
        assert (sheet.euler_characteristic, sheet.boundary_loops) == (1, 1)
        for e in sheet.edges.tolist():
            assert dual.sheet_of(e) == sheet.id
    for chord in dual.chords:
        assert not chord.closed and len(chord.quads) == len(chord.hexes) + 1
        for q in chord.quads.tolist():
            assert dual.chord_of(q) == chord.id
        # Consecutive quads of a chord are opposite faces of the hex between them.
        for i, h in enumerate(chord.hexes.tolist()):
            faces = mesh.hex_quads(h)
            a, b = faces.index(chord.quads[i]), faces.index(chord.quads[i + 1])
            assert a ^ b == 1
    # Two sheets of different directions cross along one chord.
    crossings = dual.crossings()
    assert len(crossings) == nx * ny + ny * nz + nx * nz
    assert all(len(chords) == 1 and first != second for first, second, chords in crossings)


def test_a_dual_goes_stale_when_the_mesh_changes_but_keeps_its_sheets():
    mesh = hexdual.grid(2, 2, 2)
    dual = mesh.dual()
    svg = dual.sheet_diagram_svg(0)
    root = ElementTree.fromstring(svg)
    assert root.tag.endswith("svg")
    # A layer of a 2 x 2 x 2 block, counted by hand: a vertex per hex crossed (4) and per boundary quad met
    # (8); an edge per quad crossed (12) and per boundary edge in the sheet (8).
    dot = dual.sheet_diagram_dot(0)
    assert dot.startswith("graph ")
    assert len(re.findall(r"^  v\d+ \[", dot, re.M)) == 12 and dot.count(" -- ") == 20
    mesh.atomic_pillow("quad@0.5,0.5,0")
    with pytest.raises(RuntimeError, match="changed"):
        dual.sheet_of(0)
    with pytest.raises(RuntimeError, match="changed"):
        dual.sheet_diagram_svg(0)
    assert len(dual.sheets) == 6
    assert mesh.dual().num_sheets == 7
    with pytest.raises(IndexError):
        mesh.dual().sheet(7)


def test_quality_is_verdicts_scaled_jacobian_hex_by_hex():
    mesh = hexdual.grid(3, 3, 3, jitter=0.15, seed=11)
    points = {v: np.array(mesh.position(v)) for v in mesh.vertex_ids().tolist()}
    values = mesh.quality("scaled_jacobian")
    assert values.shape == (27,)
    for h, value in zip(mesh.hex_ids().tolist(), values):
        corners = np.array([points[v] for v in mesh.hex_vertices(h)])
        assert value == pytest.approx(verdict_scaled_jacobian(corners), abs=1e-12)
    # Edge ratio: longest over shortest of the 12 edges.
    edges = [(0, 1), (1, 2), (2, 3), (3, 0), (4, 5), (5, 6), (6, 7), (7, 4), (0, 4), (1, 5), (2, 6), (3, 7)]
    for h, value in zip(mesh.hex_ids().tolist(), mesh.quality("edge_ratio")):
        corners = np.array([points[v] for v in mesh.hex_vertices(h)])
        lengths = [np.linalg.norm(corners[a] - corners[b]) for a, b in edges]
        assert value == pytest.approx(max(lengths) / min(lengths), rel=1e-12)
    assert set(hexdual.quality_measures) >= {"scaled_jacobian", "edge_ratio", "skew", "taper", "shape", "jacobian"}
    with pytest.raises(ValueError, match="scaled_jacobian"):
        mesh.quality("beauty")


def test_smoothing_after_a_face_shrink_makes_every_hex_valid_and_undo_takes_it_back():
    mesh = hexdual.grid(3, 3, 3, jitter=0.1, seed=2)
    change = mesh.face_shrink("quad@1.5,1.5,1")
    before = fingerprint(mesh)
    assert np.nanmin(mesh.quality()) <= 0.0  # the shrink's ring hexes are flat until smoothed
    fractions = []
    result = mesh.smooth(around=change, progress=fractions.append)
    assert result["outcome"] == "smoothed" and result["after"]["invalid_hexes"] == 0
    assert result["step_two_stretch"] in ("within_limit", "redone", "refused")
    assert np.nanmin(mesh.quality()) > 0.0
    assert mesh.validate().valid
    assert fractions and all(0.0 <= f <= 1.0 for f in fractions)
    # The boundary stays put.
    boundary = {v for q in mesh.boundary_quads().tolist() for v in mesh.quad_vertices(q)}
    mesh.undo()
    assert fingerprint(mesh) == before
    mesh.redo()
    moved = mesh.positions()
    mesh.undo()
    unmoved = mesh.positions()
    ids = mesh.vertex_ids().tolist()
    for row, v in enumerate(ids):
        if v in boundary:
            np.testing.assert_array_equal(moved[row], unmoved[row])


def test_smoothing_takes_what_edits_return_and_records_only_a_change():
    mesh = hexdual.grid(3, 3, 3, jitter=0.1, seed=4)
    changes = mesh.apply_script("fs quad@1.5,1.5,1\nfs quad@1.5,1.5,2\n")
    assert mesh.smooth(around=changes)["after"]["invalid_hexes"] == 0
    # The (3,0) flip at the centre of a 5 x 5 x 5 block: its 7 hexes and the hexes sharing a vertex with
    # them, the 3 x 3 x 3 hexes around the centre less the centre, 26 (one ring).
    flipped = hexdual.grid(5, 5, 5)
    result = flipped.flip("30", containing=[62])
    assert len(result.hexes) == 7
    assert flipped.smooth(around=result, rings=1)["before"]["hexes"] == 7 + 26
    with pytest.raises(ValueError):
        flipped.smooth(around="abc")  # not a selector
    with pytest.raises(ValueError, match="not a hex"):
        flipped.smooth(around="quad:3")
    with pytest.raises(TypeError, match="around"):
        flipped.smooth(around=[1.5])
    with pytest.raises(TypeError, match="not bytes"):
        flipped.smooth(around=b"hex:0")  # iterated, the hexes 104, 101, 120, ...
    # Nothing can move in one hex, nothing moves in a block of cubes (the optimum): no step.
    for block in (hexdual.grid(1, 1, 1), hexdual.grid(3, 3, 3)):
        assert block.smooth()["outcome"] == "unchanged" and not block.can_undo


def test_a_change_of_another_mesh_or_from_before_compact_is_refused():
    """A Change names ids: on a copy, or after compact() renumbered them, they would name other hexes."""
    mesh = hexdual.grid(3, 3, 3, jitter=0.1, seed=4)
    change = mesh.face_shrink("quad@1.5,1.5,1")
    script = mesh.apply_script("fs quad@1.5,1.5,2\n")
    copy = mesh.copy()
    before = fingerprint(copy)
    for stale in (change, script, script[0]):
        with pytest.raises(ValueError, match="another mesh"):
            copy.smooth(around=stale)
    assert fingerprint(copy) == before and not copy.can_undo
    assert mesh.smooth(around=[change] + script)["after"]["invalid_hexes"] == 0
    mesh.compact()
    with pytest.raises(ValueError, match="before compact"):
        mesh.smooth(around=change)
    flipped = hexdual.grid(5, 5, 5)
    result = flipped.flip("30", containing=[62])
    assert flipped.smooth(around=result.change, rings=1)["before"]["hexes"] == 7 + 26
    flipped.compact()
    for stale in (result, result.change):
        with pytest.raises(ValueError, match="before compact"):
            flipped.smooth(around=stale)


def test_a_change_of_a_freed_mesh_is_refused_by_a_mesh_made_after_it():
    """The Change knows its mesh by a weak reference: a later mesh (perhaps at the freed one's address, with
    hexes of the same ids) refuses it (review: a Change tagged by the address was accepted)."""
    import gc
    for _ in range(5):
        first = hexdual.grid(3, 3, 3)
        change = first.face_shrink("quad@1.5,1.5,1")
        del first
        gc.collect()
        later = hexdual.grid(3, 3, 3)
        later.refine(2)  # hexes 27..32, the change's, exist here too
        before = fingerprint(later)
        with pytest.raises(ValueError, match="another mesh"):
            later.smooth(around=change, rings=0)
        assert fingerprint(later) == before


def test_smoothing_takes_hex_selectors_as_the_cli_takes_them(tmp_path):
    """"hex@x,y,z" names the hex nearest the point, "hex#N" the file's element N: the same region as the ids."""
    shrunk = hexdual.grid(3, 3, 3, jitter=0.1, seed=4)
    shrunk.face_shrink("quad@1.5,1.5,1")
    by_id, by_point = shrunk.copy(), shrunk.copy()
    centre = shrunk.select("hex@1.5,1.5,1.5")
    assert len(centre) == 1
    by_id.smooth(around=centre, rings=1)
    by_point.smooth(around="hex@1.5,1.5,1.5", rings=1)
    np.testing.assert_array_equal(by_point.positions(), by_id.positions())
    assert not np.array_equal(by_point.positions(), shrunk.positions())
    with pytest.warns(UserWarning, match="far outside"):
        shrunk.copy().smooth(around="hex@40,40,40", rings=0)
    # Elements 1..27 of a MEDIT file: element 14 is the centre hex.
    path = tmp_path / "grid.mesh"
    hexdual.grid(3, 3, 3, jitter=0.1, seed=4).write(path)
    read = hexdual.read(path)
    assert read.select("hex#14") == read.select("hex@1.5,1.5,1.5")
    report = read.smooth(around="hex#14", rings=0)
    assert report["before"]["hexes"] == 1


def test_a_progress_callback_cannot_change_the_mesh_being_edited():
    mesh = hexdual.grid(3, 3, 3, jitter=0.1, seed=2)
    change = mesh.face_shrink("quad@1.5,1.5,1")
    before, history = fingerprint(mesh), mesh.history

    def edit(_):
        mesh.face_shrink("quad@1.5,1.5,2")

    with pytest.raises(RuntimeError, match="being edited"):
        mesh.smooth(around=change, progress=edit)
    with pytest.raises(RuntimeError, match="being edited"):
        mesh.smooth(around=change, progress=lambda _: mesh.compact())
    with pytest.raises(RuntimeError, match="being edited"):
        mesh.smooth(around=change, progress=lambda _: mesh.undo())
    assert fingerprint(mesh) == before and mesh.history == history
    # Reading it meanwhile is fine.
    seen = []
    mesh.smooth(around=change, progress=lambda _: seen.append(mesh.num_hexes))
    assert seen and set(seen) == {mesh.num_hexes}


def test_smoothing_refuses_bad_options_and_changes_nothing():
    mesh = hexdual.grid(2, 2, 2)
    before = fingerprint(mesh)
    with pytest.raises(ValueError, match="stretch"):
        mesh.smooth(max_stretch=0.5)
    with pytest.raises(ValueError, match="rings"):
        mesh.smooth(around=[0], rings=-1)
    with pytest.raises(ValueError, match="rings"):
        mesh.smooth(rings=-1)
    with pytest.raises(IndexError):
        mesh.smooth(around=[99])
    for bad in (dict(shape_weight=float("nan")), dict(shape_weight=0.0), dict(max_passes=0), dict(target=float("inf"))):
        with pytest.raises(ValueError):
            mesh.smooth(**bad)
    with pytest.raises(ValueError, match="tolerance"):
        hexdual.isomorphism(mesh, mesh, fix_boundary=True, tolerance=-1.0)
    with pytest.raises(ValueError, match="max_depth"):
        hexdual.find_composition(mesh, mesh, max_depth=-1)
    with pytest.raises(ValueError, match="width"):
        mesh.dual().sheet_diagram_svg(0, width=-5)
    assert fingerprint(mesh) == before and not mesh.can_undo


def test_smoothing_refuses_a_hex_listed_inside_out_and_changes_nothing():
    """Corners listed top first: untangling would turn the hex inside out over its neighbours (review)."""
    points, hexes = hexdual.grid(3, 3, 3).to_arrays()
    hexes[13] = np.concatenate([hexes[13][4:], hexes[13][:4]])
    mesh = hexdual.Mesh.from_arrays(points, hexes)
    before = fingerprint(mesh)
    with pytest.raises(ValueError, match="inside out"):
        mesh.smooth()
    assert fingerprint(mesh) == before and not mesh.can_undo
