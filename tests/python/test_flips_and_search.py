"""Bern's flips and the search for compositions from Python, against the 4-cube's sides; the Python example."""
import os
import pathlib
import re
import subprocess
import sys

import numpy as np
import pytest

import hexdual
from conftest import fingerprint


@pytest.mark.parametrize("side", ["30", "03", "20", "02", "10", "01", "21", "12", "11a", "11b", "00a", "00b"])
def test_flipping_a_side_gives_the_other_side_with_the_boundary_fixed(side):
    mesh = hexdual.flip_side(side)
    places = mesh.flip_places(side)
    assert len(places) == 1 and sorted(places[0].hexes) == mesh.hex_ids().tolist()
    result = mesh.flip(side)
    other = hexdual.flip_side(hexdual.other_flip_side(side))
    assert mesh.num_hexes == other.num_hexes == len(result.hexes)
    assert hexdual.isomorphic(mesh, other, fix_boundary=True)
    assert result.steps  # the dual operations it ran
    mesh.undo()
    assert hexdual.isomorphic(mesh, hexdual.flip_side(side), fix_boundary=True)


def test_the_side_names_and_their_hex_counts_are_the_4_cube_table():
    # A side "pq" has 4 - p + q hexes (bern-flips.md); the 4-4 flips' sides have 4 each.
    for name in hexdual.flip_side_names():
        p, q = int(name[0]), int(name[1])
        assert hexdual.flip_side(name).num_hexes == 4 - p + q
    with pytest.raises(ValueError, match="30"):
        hexdual.flip_side("40")


def test_a_flip_without_a_unique_place_is_refused_naming_what_there_is():
    mesh = hexdual.grid(2, 1, 1)
    with pytest.raises(ValueError, match="occurs at 2 places"):
        mesh.flip("30")
    places = mesh.flip_places("30")
    assert len(places) == 2
    assert mesh.flip_places("30", containing=[1])[0].hexes == [1]
    with pytest.raises(ValueError, match="occurs nowhere"):
        mesh.flip("03")
    with pytest.raises(TypeError):
        mesh.flip(3)
    with pytest.raises(ValueError, match="containing"):
        mesh.flip(places[0], containing=[0])
    # Selectors name the hexes as the CLI's --at does; one naming several equally near hexes is refused.
    assert mesh.flip_places("30", containing=["hex@1.5,0.5,0.5"])[0].hexes == [1]
    assert mesh.flip("30", containing=["hex:0"]).hexes != []
    pillowed = hexdual.grid(1, 1, 1)
    pillowed.atomic_pillow("quad@0.5,0.5,0")  # two hexes on the same 8 vertices, below z = 0
    with pytest.raises(ValueError, match="names 2 hexes equally near"):
        pillowed.flip_places("30", containing=["hex@0.5,0.5,-0.125"])


def test_a_place_from_another_mesh_from_before_an_edit_or_refused_is_not_flipped():
    # A place whose ids are far beyond this mesh's (the kernel's accessors do not check ids).
    points, hexes = hexdual.grid(1, 1, 1).to_arrays()
    far = np.zeros((10**5 + 8, 3))
    far[10**5:] = points
    foreign = hexdual.Mesh.from_arrays(far, hexes + 10**5).flip_places("30")[0]
    mesh = hexdual.flip_side("30")
    before = fingerprint(mesh)
    with pytest.raises(hexdual.OperationError, match="does not exist") as caught:
        mesh.flip(foreign)
    assert caught.value.precondition == "place-exists"
    # A place of a grid, after an edit that put it in a configuration no flip may replace.
    grid = hexdual.grid(3, 3, 3)
    grid.face_shrink("quad@1.5,1.5,1")
    refused, reason = grid.refused_flip_places("20")[0]
    grid_before = fingerprint(grid)
    with pytest.raises(hexdual.OperationError, match="may not be flipped: " + re.escape(reason)) as caught:
        grid.flip(refused)
    assert caught.value.precondition == "place-valid"
    # A place from before an edit: its hexes are alive, but a pillow now parts them.
    other = hexdual.grid(2, 1, 1)
    stale = other.flip_places("20")[0]
    other.atomic_pillow("quad@1,0.5,0.5")
    other_before = fingerprint(other)
    with pytest.raises(hexdual.OperationError, match="is no place of that side"):
        other.flip(stale)
    other.face_shrink(other.select("quad@1,0.5,0.5")[0])  # one of the two quads the pillow left there
    with pytest.raises(hexdual.OperationError, match="does not exist"):
        other.flip(stale)
    other.undo()
    assert fingerprint(mesh) == before and fingerprint(grid) == grid_before and fingerprint(other) == other_before
    assert not mesh.can_undo


def test_a_flip_that_loses_labels_warns():
    mesh = hexdual.flip_side("20")
    for q in mesh.quad_ids().tolist():
        mesh.set_quad_label(q, 7)
    with pytest.warns(UserWarning, match="lost their label"):
        result = mesh.flip("20")
    assert result.change.lost_quad_labels


def test_a_flip_result_says_what_it_replaced():
    # Side 30 is one hex, side 03 the 7-hex pillow; the recipe is the paper's AP then FS.
    assert repr(hexdual.flip_side("30").flip("30")) == "<hexdual.FlipResult: 1 hex replaced by 7 in 2 steps>"


def test_the_search_finds_the_paper_composition_of_the_pillow():
    # Section 3.1: the 1-hex side becomes the 7-hex pillow by AP then FS.
    start, goal = hexdual.flip_side("30"), hexdual.flip_side("03")
    result = hexdual.find_composition(start, goal, operations="ap,fs", max_depth=3)
    assert result["found"] and len(result["moves"]) == 2
    replayed = start.copy()
    replayed.apply_script("\n".join(result["moves"]))
    assert hexdual.isomorphic(replayed, goal, fix_boundary=True)
    nothing = hexdual.find_composition(start, goal, operations="ap", max_depth=2)
    assert not nothing["found"] and nothing["exhausted_depth"] == 2
    with pytest.raises(ValueError, match="grow"):
        hexdual.find_composition(start, goal, operations="ap,grow")
    # Stopped at its limit: neither an answer nor the caller's mistake (review: it was a ValueError).
    with pytest.raises(RuntimeError, match="more than 10 states"):
        hexdual.find_composition(hexdual.flip_side("00a"), hexdual.flip_side("00b"), max_states=10)


def test_a_search_progress_callback_cannot_change_its_meshes():
    start, goal = hexdual.flip_side("30"), hexdual.flip_side("03")
    with pytest.raises(RuntimeError, match="being edited or searched"):
        hexdual.find_composition(start, goal, operations="ap,fs", max_depth=3,
                                 progress=lambda _: start.atomic_pillow(0))
    assert start.num_hexes == 1 and not start.can_undo
    assert hexdual.find_composition(start, start, operations="ap", max_depth=1)["found"]


def test_the_python_example_runs_and_its_checks_hold(tmp_path):
    example = pathlib.Path(__file__).parents[2] / "examples" / "pillow_then_shrink.py"
    out = tmp_path / "pillow.ovm"
    result = subprocess.run([sys.executable, str(example), str(out)], capture_output=True, text=True,
                            env=dict(os.environ), timeout=300)
    assert result.returncode == 0, result.stdout + result.stderr
    assert "the (0,3) side of the 4-cube: yes" in result.stdout and "valid: yes" in result.stdout
    assert hexdual.isomorphic(hexdual.read(out), hexdual.flip_side("03"))
