"""hexdual compose: the shortest composition between two flip sides, replayed with apply and compared."""
import json


def sides(hexdual, tmp_path, a, b, ext="vtk"):
    pa, pb = tmp_path / f"side_{a}.{ext}", tmp_path / f"side_{b}.{ext}"
    hexdual("generate", "flip", a, "-o", pa)
    hexdual("generate", "flip", b, "-o", pb)
    return pa, pb


def test_three_zero_flip_is_found_in_two_operations_and_the_script_replays(hexdual, tmp_path):
    a, b = sides(hexdual, tmp_path, "30", "03")
    script = tmp_path / "flip.txt"
    result = hexdual("compose", a, b, "-o", script)
    # Reference (bern-flips.md, the paper): AP on a face of the hex, then FS.
    assert "2 operations" in result.stdout
    lines = [l.split("#")[0].split() for l in script.read_text().splitlines()]
    names = [l[0] for l in lines if l]
    assert sorted(names) == ["ap", "fs"]
    out = tmp_path / "out.ovm"
    hexdual("apply", a, "-o", out, "--script", script)
    assert hexdual("compare", out, b, "--fix-boundary", check=False).returncode == 0


def test_json_and_the_reverse_direction(hexdual, tmp_path):
    a, b = sides(hexdual, tmp_path, "02", "20", ext="mesh")
    data = json.loads(hexdual("compose", b, a, "--json").stdout)
    assert data["found"] is True and data["length"] == 1
    assert data["operations"][0]["name"] == "FS" and data["operations"][0]["script"].startswith("fs quad:")
    back = json.loads(hexdual("compose", a, b, "--json").stdout)
    assert back["length"] == 1 and back["operations"][0]["name"] == "FS^-1"


def test_none_within_the_bound_exits_1_and_says_so(hexdual, tmp_path):
    a, b = sides(hexdual, tmp_path, "30", "03")
    result = hexdual("compose", a, b, "--max-depth", "1", check=False)
    assert result.returncode == 1
    assert "no sequence of 1 or fewer operations from {ap,fs,oc}" in result.stdout
    # Without FS the hex count 1 -> 7 needs three APs and then OCs: not within 2.
    result = hexdual("compose", a, b, "--max-depth", "2", "--ops", "ap,oc", "--json", check=False)
    assert result.returncode == 1
    assert json.loads(result.stdout)["found"] is False


def test_the_script_is_never_written_over_an_input_mesh(hexdual, tmp_path):
    """-o naming A or B would replace a mesh by a script: refused before the search, both meshes intact
    (review)."""
    a, b = sides(hexdual, tmp_path, "20", "02")
    before = {path: path.read_bytes() for path in (a, b)}
    for target in (a, b):
        result = hexdual("compose", a, b, "--max-depth", "1", "-o", target, check=False)
        assert result.returncode == 2 and "is the input mesh" in result.stderr, result.stderr
    assert all(path.read_bytes() == data for path, data in before.items())


def test_different_boundaries_are_refused(hexdual, tmp_path):
    a, _ = sides(hexdual, tmp_path, "30", "03")
    _, c = sides(hexdual, tmp_path, "20", "02")
    result = hexdual("compose", a, c, check=False)
    assert result.returncode == 1
    assert "do not have the same boundary" in result.stderr
    # Why: the one hex has 8 boundary vertices; side 02 has 16 vertices (bern-flips.md), of which the 4 a face
    # shrink of two hexes makes are inside, so 12 on its boundary.
    assert "has 8 boundary vertices" in result.stderr and "has 12" in result.stderr, result.stderr


def test_tolerance_says_how_near_boundary_vertices_must_be(hexdual, tmp_path):
    cube = tmp_path / "cube.mesh"
    hexdual("generate", "grid", 1, 1, 1, "-o", cube)
    # The same cube moved by 1e-7 along x: its boundary is not the same within the default 1e-9.
    moved = tmp_path / "moved.mesh"
    hexdual("generate", "grid", 1, 1, 1, "-o", moved)
    text = moved.read_text().split("\n")
    at = text.index("Vertices") + 2
    for i in range(at, at + 8):
        x, y, z, ref = text[i].split()
        text[i] = f"{float(x) + 1e-7!r} {y} {z} {ref}"
    moved.write_text("\n".join(text))
    result = hexdual("compose", cube, moved, check=False)
    assert result.returncode == 1 and "has no boundary vertex of" in result.stderr and "within 1e-09" in result.stderr
    assert "at (0, 0, 0)" in result.stderr, result.stderr
    assert hexdual("compose", cube, moved, "--tolerance", "1e-6").returncode == 0
    result = hexdual("compose", cube, moved, "--tolerance", "nan", check=False)
    assert result.returncode == 2 and "finite number above 0" in result.stderr


def test_a_bad_operation_list_is_a_command_line_error(hexdual, tmp_path):
    a, b = sides(hexdual, tmp_path, "30", "03")
    result = hexdual("compose", a, b, "--ops", "ap,xx", check=False)
    assert result.returncode == 2
    assert "unknown operation 'xx'" in result.stderr


def test_quiet_prints_nothing_and_still_writes_the_script(hexdual, tmp_path):
    a, b = sides(hexdual, tmp_path, "20", "02")
    script = tmp_path / "s.txt"
    result = hexdual("-q", "compose", a, b, "-o", script)
    assert result.stdout == "" and result.stderr == ""
    assert script.read_text().count("fs quad:") == 1


def test_quiet_still_prints_the_json_result(hexdual, tmp_path):
    # --quiet silences progress and text, not a result asked for with --json (as in every other command).
    a, b = sides(hexdual, tmp_path, "20", "02")
    result = hexdual("-q", "compose", a, b, "--json")
    assert result.stderr == "" and json.loads(result.stdout)["found"] is True


def test_composing_a_mesh_with_itself_writes_a_script_of_comments_over_an_older_one(hexdual, tmp_path):
    """Zero operations: the script says so in comments, so that an older script at the path is not applied as
    this answer (review: it was left there, exit 0); apply refuses a script without operations."""
    a = tmp_path / "a.mesh"
    hexdual("generate", "flip", "30", "-o", a)
    script = tmp_path / "s.txt"
    script.write_text("ap quad:0\n")  # an older answer
    result = hexdual("compose", a, a, "-o", script)
    assert "already isomorphic" in result.stderr, result.stderr
    lines = script.read_text().splitlines()
    assert lines and all(line.startswith("#") for line in lines), lines
    applied = hexdual("apply", a, "--script", script, "-o", tmp_path / "out.mesh", check=False)
    assert applied.returncode == 2 and "holds no operation" in applied.stderr


def test_a_search_stopped_by_max_states_is_neither_yes_nor_no(hexdual, tmp_path):
    """Exit 5, and under --json an answer whose found is null (review: exit 1, 'no', and no JSON)."""
    a, b = tmp_path / "a.mesh", tmp_path / "b.mesh"
    hexdual("generate", "flip", "00a", "-o", a)
    hexdual("generate", "flip", "00b", "-o", b)
    result = hexdual("compose", a, b, "--max-states", 1000, "--json", check=False)
    assert result.returncode == 5, result.stderr
    answer = json.loads(result.stdout)
    assert answer["found"] is None and answer["stopped"] == "max-states" and answer["max_states"] == 1000
    assert "raise --max-states" in result.stderr
    text = hexdual("compose", a, b, "--max-states", 1000, check=False)
    assert text.returncode == 5 and text.stdout == "" and "more than 1000 states" in text.stderr
    assert "5  a search stopped at its limit" in hexdual("--help").stdout


def test_an_unwritable_script_path_is_refused_before_the_search(hexdual, tmp_path):
    a, b = tmp_path / "a.mesh", tmp_path / "b.mesh"
    hexdual("generate", "flip", "20", "-o", a)
    hexdual("generate", "flip", "02", "-o", b)
    result = hexdual("compose", a, b, "-o", tmp_path / "missing" / "s.txt", check=False)
    assert result.returncode == 2 and "does not exist" in result.stderr
    assert result.stdout == ""  # no search ran: nothing was found to print
    result = hexdual("compose", a, b, "-o", tmp_path, check=False)
    assert result.returncode == 2 and "it is a folder" in result.stderr

