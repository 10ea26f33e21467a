"""Bern's flips and the search for compositions from Python, against the 4-cube's sides; the Python example."""
import os
import pathlib
import subprocess
import sys

import pytest

import hexdual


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


def test_the_python_example_runs_and_its_checks_hold(tmp_path):
    example = pathlib.Path(__file__).parents[2] / "examples" / "pillow_then_shrink.py"
    out = tmp_path / "pillow.ovm"
    result = subprocess.run([sys.executable, str(example), str(out)], capture_output=True, text=True,
                            env=dict(os.environ), timeout=300)
    assert result.returncode == 0, result.stdout + result.stderr
    assert "the (0,3) side of the 4-cube: yes" in result.stdout and "valid: yes" in result.stdout
    assert hexdual.isomorphic(hexdual.read(out), hexdual.flip_side("03"))
