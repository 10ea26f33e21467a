"""hexdual flip: every recipe on the convex files against its partner (compare --fix-boundary), flips at
places chosen by point inside a grid, --list counts by hand, and refusals that write nothing."""
from pathlib import Path

import pytest

from reference import FLIP_SIDES

SIDES_WITH_RECIPES = ["30", "03", "20", "02", "10", "01", "21", "12", "11a", "11b", "00a", "00b"]
OTHER = {"30": "03", "03": "30", "20": "02", "02": "20", "10": "01", "01": "10", "21": "12", "12": "21",
         "11a": "11b", "11b": "11a", "00a": "00b", "00b": "00a"}


@pytest.mark.parametrize("side", SIDES_WITH_RECIPES)
def test_each_convex_side_flips_into_its_partner(hexdual, shared_data, tmp_path, side):
    source = shared_data / "bern-flips-convex" / f"side_{side}.mesh"
    partner = shared_data / "bern-flips-convex" / f"side_{OTHER[side]}.mesh"
    out = tmp_path / "out.mesh"
    hexdual("flip", source, "--from", side, "-o", out)
    assert hexdual("compare", out, partner, "--fix-boundary", check=False).returncode == 0
    info = hexdual.json("info", out, "--json")
    hexes, boundary_quads, interior_vertices, quads, edges, vertices = FLIP_SIDES[OTHER[side]]
    assert (info["vertices"], info["edges"], info["quads"], info["hexes"]) == (vertices, edges, quads, hexes)
    assert hexdual("validate", out, check=False).returncode == 0


def test_list_counts_places_in_a_grid_by_hand(hexdual, tmp_path):
    grid = tmp_path / "g.mesh"
    hexdual("generate", "grid", 3, 3, 3, "-o", grid)
    listing = hexdual.json("flip", grid, "--list", "--json")
    counts = listing["counts"]
    # Every hex; every interior quad (3 axes x 2 layers x 9); every row of three (3 axes x 9 lines).
    assert (counts["30"], counts["20"], counts["21"]) == (27, 54, 27)
    assert all(counts[s] == 0 for s in ("03", "02", "10", "01", "12", "11a", "00a"))
    first = listing["places"][0]
    assert first["flip"] == "30" and len(first["hexes"]) == 1 and len(first["centroids"][0]) == 3


def test_list_from_one_side_lists_only_its_places(hexdual, tmp_path):
    grid = tmp_path / "g.mesh"
    hexdual("generate", "grid", 3, 1, 1, "-o", grid)
    # A row of three hexes: 3 single hexes, 2 interior quads, 1 row of three (counted by hand).
    listing = hexdual.json("flip", grid, "--list", "--from", "20", "--json")
    assert listing["counts"] == {"20": 2}
    assert [place["flip"] for place in listing["places"]] == ["20", "20"]
    text = hexdual("flip", grid, "--list", "--from", "21").stdout
    assert "places: 21 1" in text and " 30 " not in text


def test_list_refuses_what_it_would_ignore(hexdual, tmp_path):
    grid = tmp_path / "g.mesh"
    hexdual("generate", "grid", 2, 1, 1, "-o", grid)
    out = tmp_path / "out.mesh"
    for extra in (["-o", out], ["--at", "hex:0"], ["--smooth"]):
        result = hexdual("flip", grid, "--list", *extra, check=False)
        assert result.returncode == 2 and "--list" in result.stderr, extra
    assert not out.exists()
    result = hexdual("flip", grid, "--list", "--from", "44", check=False)
    assert result.returncode == 2 and "44" in result.stderr
    result = hexdual("flip", grid, "--from", "30", "--at", "hex:0", "--json", "-o", out, check=False)
    assert result.returncode == 2 and "--json" in result.stderr and not out.exists()


def test_a_flip_by_point_in_a_grid_and_back(hexdual, tmp_path):
    grid = tmp_path / "g.mesh"
    hexdual("generate", "grid", 3, 3, 3, "-o", grid)
    pillowed = tmp_path / "p.mesh"
    hexdual("flip", grid, "--from", "30", "--at", "hex@1.5,1.5,1.5", "-o", pillowed)
    assert hexdual.json("info", pillowed, "--json")["hexes"] == 27 + 6
    assert hexdual("validate", pillowed, check=False).returncode == 0
    back = tmp_path / "b.mesh"
    hexdual("flip", pillowed, "--from", "03", "-o", back)  # the only (0,3) place
    assert hexdual("compare", back, grid, "--fix-boundary", check=False).returncode == 0


def test_an_ambiguous_flip_lists_the_places_and_writes_nothing(hexdual, tmp_path):
    grid = tmp_path / "g.mesh"
    hexdual("generate", "grid", 2, 1, 1, "-o", grid)
    out = tmp_path / "out.mesh"
    result = hexdual("flip", grid, "--from", "30", "-o", out, check=False)
    assert result.returncode == 1
    assert "occurs 2 times" in result.stderr and "hexes 0" in result.stderr and "hexes 1" in result.stderr
    assert not out.exists()
    result = hexdual("flip", grid, "--from", "10", "-o", out, check=False)
    assert result.returncode == 1 and "does not occur" in result.stderr
    assert not out.exists()


def test_refusals_name_the_problem(hexdual, tmp_path):
    grid = tmp_path / "g.mesh"
    hexdual("generate", "grid", 2, 1, 1, "-o", grid)
    out = tmp_path / "out.mesh"
    result = hexdual("flip", grid, "--from", "44", "-o", out, check=False)
    assert result.returncode == 2 and "44" in result.stderr
    result = hexdual("flip", grid, "--from", "20", "--at", "quad:0", "-o", out, check=False)
    assert result.returncode == 2 and "name a hex" in result.stderr
    side = tmp_path / "side.mesh"
    hexdual("generate", "flip", "10", "-o", side)
    wrong = tmp_path / "wrong.recipe"
    wrong.write_text("from 10\nfs quad(v4 v11 v13 v6)\n")  # stops half-way: not the other side
    result = hexdual("flip", side, "--from", "10", "--recipe", wrong, "-o", out, check=False)
    assert result.returncode == 1 and "did not give side 01" in result.stderr
    bad = tmp_path / "bad.recipe"
    bad.write_text("from 30\nap quad(v1 v2 v3)\n")
    result = hexdual("flip", grid, "--from", "30", "--at", "hex:0", "--recipe", bad, "-o", out, check=False)
    assert result.returncode == 2 and f"{bad}:2: " in result.stderr  # FILE:LINE, as documented
    assert not out.exists()


def test_recipes_print_and_reverse(hexdual, tmp_path):
    text = hexdual("flip", "--recipe-of", "10").stdout
    assert "from 10" in text and text.count("\n") >= 5
    recipe = tmp_path / "10.recipe"
    recipe.write_text(text)
    back = hexdual("flip", "--reverse-recipe", recipe).stdout
    assert "from 01" in back
    ops = [line.split()[0] for line in back.splitlines() if line and not line.startswith(("#", "from"))]
    assert ops[0] == "ap" and ops[-1] == "fs-inverse" and len(ops) == 5


def test_a_recipe_with_patch_open_collapses_reverses(hexdual, tmp_path):
    # 11a: FS, three 2+2 patch OCs, two AP^-1; the way back undoes them in reverse order.
    recipe = tmp_path / "11a.recipe"
    recipe.write_text(hexdual("flip", "--recipe-of", "11a").stdout)
    back = hexdual("flip", "--reverse-recipe", recipe).stdout
    assert "from 11b" in back
    ops = [line.split()[0] for line in back.splitlines() if line and not line.startswith(("#", "from"))]
    assert ops == ["ap", "ap", "oc-patch", "oc-patch", "oc-patch", "fs-inverse"]


@pytest.mark.parametrize("side", ["11a", "11b"])
def test_the_one_one_flip_with_two_quad_open_collapses_only(hexdual, tmp_path, side):
    # data/flips/two-quad-oc/: 9 steps, no patch OC; the result is the other side with the boundary fixed.
    recipe = Path(__file__).resolve().parents[2] / "data" / "flips" / "two-quad-oc" / f"{side}.recipe"
    source, partner, out = tmp_path / "side.mesh", tmp_path / "partner.mesh", tmp_path / "out.ovm"
    hexdual("generate", "flip", side, "-o", source)
    hexdual("generate", "flip", OTHER[side], "-o", partner)
    run = hexdual("flip", source, "--from", side, "--recipe", recipe, "-o", out)
    steps = [line for line in run.stdout.splitlines() if line.startswith("step ")]
    assert len(steps) == 9 and not any("oc-patch" in line for line in steps)
    assert hexdual("compare", out, partner, "--fix-boundary", check=False).returncode == 0
    assert hexdual("validate", out, check=False).returncode == 0
    # The way back, derived from it, has 9 steps too.
    back = hexdual("flip", "--reverse-recipe", recipe).stdout
    ops = [line.split()[0] for line in back.splitlines() if line and not line.startswith(("#", "from"))]
    assert len(ops) == 9 and ops[0] == "ap" and ops[-1] == "fs-inverse"


def test_recipe_steps_are_written_with_their_sheet_diagrams(hexdual, tmp_path):
    folder = tmp_path / "steps"
    hexdual("flip", "--recipe-of", "30", "--steps", folder)
    lines = [l for l in (folder / "steps.md").read_text().splitlines() if l[:1].isdigit()]
    assert len(lines) == 3  # the side, AP, FS
    # AP adds a sheet (one hex: 3 sheets, then 4); FS adds none.
    assert "3 sheets" in lines[0] and "4 sheets" in lines[1] and "4 sheets" in lines[2]
    assert len(list((folder / "step_1_sheets").glob("sheet_*.svg"))) == 4
    assert hexdual.json("info", folder / "step_2.ovm", "--json")["hexes"] == 7


def test_recipe_modes_refuse_what_they_would_ignore(hexdual, tmp_path):
    """--recipe-of, --reverse-recipe and --script-to-recipe read no mesh and write none: a mesh, a place or an
    output given with them was silently ignored (review); --steps belongs to --recipe-of. Exit 2, nothing
    written."""
    mesh = tmp_path / "side_30.mesh"
    hexdual("generate", "flip", "30", "-o", mesh)
    out = tmp_path / "out.vtk"
    recipe = tmp_path / "r30.recipe"
    recipe.write_text(hexdual("flip", "--recipe-of", "30").stdout)
    for args in (["flip", mesh, "--from", "30", "--at", "hex:0", "--recipe-of", "20", "-o", out],
                 ["flip", "--recipe-of", "20", "-o", out],
                 ["flip", mesh, "--reverse-recipe", recipe],
                 ["flip", "--recipe-of", "30", "--reverse-recipe", recipe],
                 ["flip", mesh, "--from", "30", "-o", out, "--steps", tmp_path / "steps"]):
        result = hexdual(*args, check=False)
        assert result.returncode == 2, (args, result.stderr)
        assert "excludes" in result.stderr or "requires" in result.stderr, result.stderr
    assert not out.exists() and not (tmp_path / "steps").exists()


def test_flips_with_smooth_in_a_grid_reach_point_three(hexdual, tmp_path):
    # Issue 6's flip target through the command line: the (2,0) flip at the centre of a grid, then the (1,0)
    # flip at a place its six hexes made, each with --smooth; the whole mesh ends valid with a minimum scaled
    # Jacobian >= 0.3 (hexdual quality). A 6^3 grid keeps it quick under the sanitizers; the 10^3 grid and
    # all 12 directed flips are in tests/flip/flip_smooth_test.cpp.
    grid = tmp_path / "g.mesh"
    hexdual("generate", "grid", 6, 6, 6, "-o", grid)
    first = tmp_path / "a.mesh"
    printed = hexdual("flip", grid, "--from", "20", "--at", "hex@2.5,2.5,2.5", "--at", "hex@3.5,2.5,2.5",
                      "--smooth", "-o", first).stdout
    assert "smoothed" in printed and "0 invalid" in printed
    listing = hexdual.json("flip", first, "--list", "--json")
    assert listing["counts"]["10"] > 0  # a grid has none; the (0,2) side has some
    place = next(p for p in listing["places"] if p["flip"] == "10")
    second = tmp_path / "b.mesh"
    at = [arg for h in place["hexes"] for arg in ("--at", f"hex:{h}")]
    hexdual("flip", first, "--from", "10", *at, "--smooth", "-o", second)
    quality = hexdual.json("quality", second, "--json")
    assert quality["hexes"] == 216 + 4 + 2  # 2 -> 6, then 3 -> 5
    assert quality["inverted"] == 0
    assert quality["measures"]["scaled_jacobian"]["min"] >= 0.3
    assert hexdual("validate", second, check=False).returncode == 0


def test_a_point_far_outside_every_hex_is_warned_about(hexdual, tmp_path):
    # hex@1000,1000,1000 still names the nearest hex (the documented rule), but the user hears of it.
    grid, out = tmp_path / "g.mesh", tmp_path / "far.mesh"
    hexdual("generate", "grid", 3, 3, 3, "-o", grid)
    result = hexdual("flip", grid, "--from", "30", "--at", "hex@1000,1000,1000", "-o", out)
    assert "warning" in result.stderr and "far outside" in result.stderr and "hex:26" in result.stderr
    result = hexdual("flip", grid, "--from", "30", "--at", "hex@1.5,1.5,1.5", "-o", out)
    assert "warning" not in result.stderr


def test_a_folder_or_an_empty_file_as_recipe_or_script_is_named(hexdual, tmp_path):
    side, out, empty = tmp_path / "side.mesh", tmp_path / "out.mesh", tmp_path / "empty.recipe"
    hexdual("generate", "flip", "10", "-o", side)
    empty.write_text("\n")
    for args in (["flip", side, "--from", "10", "--recipe", tmp_path, "-o", out],
                 ["flip", "--reverse-recipe", tmp_path], ["flip", "--from", "10", "--script-to-recipe", tmp_path]):
        result = hexdual(*args, check=False)
        assert result.returncode == 2 and "is a folder" in result.stderr, args
    for args in (["flip", side, "--from", "10", "--recipe", empty, "-o", out],
                 ["flip", "--from", "10", "--script-to-recipe", empty]):
        result = hexdual(*args, check=False)
        assert result.returncode == 2 and "is empty" in result.stderr, args
    assert not out.exists()


def test_a_place_that_occurs_but_is_refused_says_why(hexdual, tmp_path):
    # In the 7-hex pillow every pair of hexes across a quad is a (2,0) configuration whose quad's edges have
    # 3 hexes: the flip is refused there, and the message says so instead of "does not occur".
    pillow = tmp_path / "s03.mesh"
    hexdual("generate", "flip", "03", "-o", pillow)
    out = tmp_path / "out.mesh"
    result = hexdual("flip", pillow, "--from", "20", "-o", out, check=False)
    assert result.returncode == 1 and not out.exists()
    assert "occurs, but its surroundings do not allow the flip" in result.stderr, result.stderr
    assert "no common face" in result.stderr and "does not occur" not in result.stderr
    listed = hexdual.json("flip", pillow, "--list", "--from", "20", "--json")
    assert listed["counts"]["20"] == 0 and listed["refused_counts"]["20"] == 18  # its 18 interior quads
    assert all(len(r["hexes"]) == 2 and "no common face" in r["reason"] for r in listed["refused"])
    # A side that is not there at all still does not occur: a grid has no edge of 3 hexes.
    grid = tmp_path / "g.mesh"
    hexdual("generate", "grid", 2, 2, 2, "-o", grid)
    result = hexdual("flip", grid, "--from", "10", "-o", out, check=False)
    assert result.returncode == 1 and "does not occur" in result.stderr, result.stderr
