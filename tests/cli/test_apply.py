"""hexdual apply: operations by id or by point, scripts, failures that write nothing."""
from reference import FLIP_SIDES


def test_ap_then_fs_by_point_gives_the_seven_hex_pillow(hexdual, tmp_path):
    cube = tmp_path / "cube.mesh"
    hexdual("generate", "grid", 1, 1, 1, "-o", cube)
    out = tmp_path / "pillow.mesh"
    # After the AP two quads lie on the top face's vertices; FS is legal on one of them only.
    hexdual("apply", cube, "-o", out, "--op", "ap quad@0.5,0.5,1", "--op", "fs quad@0.5,0.5,1")
    info = hexdual.json("info", out, "--json")
    hexes, boundary_quads, interior_vertices, quads, edges, vertices = FLIP_SIDES["03"]
    assert (info["vertices"], info["edges"], info["quads"], info["hexes"]) == (vertices, edges, quads, hexes)
    assert info["interior_vertices"] == interior_vertices
    assert info["boundary_quads"] == boundary_quads


def test_fs_on_two_hexes_gives_side_02(hexdual, tmp_path):
    grid = tmp_path / "two.mesh"
    hexdual("generate", "grid", 2, 1, 1, "-o", grid)
    out = tmp_path / "out.mesh"
    hexdual("apply", grid, "-o", out, "--op", "fs quad@1,0.5,0.5")
    info = hexdual.json("info", out, "--json")
    hexes, boundary_quads, interior_vertices, quads, edges, vertices = FLIP_SIDES["02"]
    assert (info["vertices"], info["edges"], info["quads"], info["hexes"]) == (vertices, edges, quads, hexes)


def test_a_script_with_comments_runs_in_order(hexdual, tmp_path):
    grid = tmp_path / "two.mesh"
    hexdual("generate", "grid", 2, 1, 1, "-o", grid)
    script = tmp_path / "ops.txt"
    script.write_text("# shrink the middle face and undo it\nfs quad@1,0.5,0.5\n\nfs-inverse quad@1,0.5,0.5  # inner quad\n")
    out = tmp_path / "out.mesh"
    hexdual("apply", grid, "-o", out, "--script", script)
    info = hexdual.json("info", out, "--json")
    assert (info["vertices"], info["hexes"], info["valid"]) == (12, 2, True)


def test_a_failing_operation_stops_with_its_line_and_writes_nothing(hexdual, tmp_path):
    grid = tmp_path / "two.mesh"
    hexdual("generate", "grid", 2, 1, 1, "-o", grid)
    script = tmp_path / "ops.txt"
    script.write_text("fs quad@1,0.5,0.5\nfs quad@0,0.5,0.5\n")
    out = tmp_path / "out.mesh"
    result = hexdual("apply", grid, "-o", out, "--script", script, check=False)
    assert result.returncode == 1
    assert "ops.txt:2" in result.stderr
    assert "fs" in result.stderr and "interior" in result.stderr  # the failed precondition
    assert not out.exists()


def test_an_id_an_earlier_line_deleted_is_named_as_deleted_by_that_line(hexdual, tmp_path):
    """A face shrink deletes its quad (F* replaces it), so a second 'fs quad:24' names a quad that no longer
    exists: the message says which line deleted it (review: 'does not exist' read as a typo). An id that
    never existed gets no such note."""
    grid = tmp_path / "g3.mesh"
    hexdual("generate", "grid", 3, 3, 3, "-o", grid)
    out = tmp_path / "o.ovm"
    script = tmp_path / "s.txt"
    script.write_text("fs quad:24\nfs quad:24\n")
    result = hexdual("apply", grid, "-o", out, "--script", script, check=False)
    assert result.returncode == 1 and not out.exists()
    assert f"{script}:2: fs quad:24: " in result.stderr, result.stderr
    assert f"'quad:24' does not exist ({script}:1 fs quad:24 deleted quad:24;" in result.stderr, result.stderr
    result = hexdual("apply", grid, "-o", out, "--op", "fs quad:99999", check=False)
    assert result.returncode == 1 and "deleted" not in result.stderr, result.stderr


def test_a_bad_script_line_is_a_usage_error(hexdual, tmp_path):
    grid = tmp_path / "two.mesh"
    hexdual("generate", "grid", 2, 1, 1, "-o", grid)
    for bad in ("fly quad:1", "fs quad:x", "fs hex:1", "fs quad@1,2"):
        result = hexdual("apply", grid, "-o", tmp_path / "out.mesh", "--op", bad, check=False)
        assert result.returncode == 2, bad
        assert result.stderr.startswith("hexdual: ")


def test_pillow_state_written_as_ovm_and_removed_again(hexdual, tmp_path):
    grid = tmp_path / "two.mesh"
    hexdual("generate", "grid", 2, 1, 1, "-o", grid)
    pillowed = tmp_path / "pillowed.ovm"
    hexdual("apply", grid, "-o", pillowed, "--op", "ap quad@1,0.5,0.5")
    info = hexdual.json("info", pillowed, "--json")
    assert (info["vertices"], info["edges"], info["quads"], info["hexes"]) == (16, 28, 17, 4)
    refused = hexdual("apply", grid, "-o", tmp_path / "pillowed.mesh", "--op", "ap quad@1,0.5,0.5", check=False)
    assert refused.returncode == 1 and ".ovm" in refused.stderr
    back = tmp_path / "back.mesh"
    # The pillow hexes' centroids lie near the pulled-in quad; name one by id instead: hexes 2 and 3 are new.
    hexdual("apply", pillowed, "-o", back, "--op", "ap-inverse hex:2")
    info = hexdual.json("info", back, "--json")
    assert (info["vertices"], info["edges"], info["quads"], info["hexes"], info["valid"]) == (12, 20, 11, 2, True)


def test_compare_tells_the_4_4_flip_sides_apart_only_with_the_boundary_fixed(hexdual, tmp_path):
    # bern-flips.md: the two sides of a 4-4 flip are isomorphic as complexes, not with the boundary fixed.
    a, b = tmp_path / "a.mesh", tmp_path / "b.mesh"
    hexdual("generate", "flip", "11a", "-o", a)
    hexdual("generate", "flip", "11b", "-o", b)
    assert hexdual("compare", a, b, check=False).returncode == 0
    assert hexdual("compare", a, b, "--fix-boundary", check=False).returncode == 1
    assert hexdual("compare", a, a, "--fix-boundary", check=False).returncode == 0


def test_ap_then_fs_is_the_side_03(hexdual, tmp_path):
    cube, pillow, side = tmp_path / "cube.mesh", tmp_path / "pillow.mesh", tmp_path / "side.mesh"
    hexdual("generate", "grid", 1, 1, 1, "-o", cube)
    hexdual("apply", cube, "-o", pillow, "--op", "ap quad@0.5,0.5,1", "--op", "fs quad@0.5,0.5,1")
    hexdual("generate", "flip", "03", "-o", side)
    assert hexdual("compare", pillow, side, check=False).returncode == 0
    hexdual("generate", "flip", "21", "-o", tmp_path / "other.mesh")
    assert hexdual("compare", pillow, tmp_path / "other.mesh", check=False).returncode == 1


def test_a_face_shrink_without_a_valid_geometry_is_warned_about_and_still_runs(hexdual, tmp_path):
    grid = tmp_path / "grid.mesh"
    hexdual("generate", "grid", 4, 3, 3, "-o", grid)
    out = tmp_path / "out.ovm"
    # The quad x = 2 between the middle hexes has 4 hexes at each edge: no warning for the first shrink. Its
    # inner quad, at the same centroid, has 3 (H', K' and a ring hex): shrinking it leaves two hexes sharing
    # both faces at an edge.
    first = hexdual("apply", grid, "-o", out, "--op", "fs quad@2,1.5,1.5")
    assert "--op" not in first.stderr
    # Unsmoothed, the ring hexes are flat (the inner quad is placed in F's plane): said about the output.
    assert f"warning: {out}: 4 of its 40 hexes are inverted or degenerate" in first.stderr, first.stderr
    assert "--smooth" in first.stderr
    second = hexdual("--quiet", "apply", grid, "-o", out, "--op", "fs quad@2,1.5,1.5", "--op", "fs quad@2,1.5,1.5")
    assert second.stderr.count("--op 'fs quad@2,1.5,1.5'") == 1
    assert "--op 'fs quad@2,1.5,1.5'" in second.stderr and "has 3 hexes" in second.stderr
    assert hexdual.json("info", out, "--json")["hexes"] == 36 + 8


def test_script_errors_name_the_file_and_line_and_an_empty_script_is_refused(hexdual, tmp_path):
    grid = tmp_path / "two.mesh"
    hexdual("generate", "grid", 2, 1, 1, "-o", grid)
    out = tmp_path / "out.mesh"
    script = tmp_path / "s.txt"
    script.write_text("# a script\nfs quad@1,0.5,0.5\nfs quad:abc\n")
    result = hexdual("apply", grid, "-o", out, "--script", script, check=False)
    assert result.returncode == 2 and result.stderr.startswith(f"hexdual: {script}:3: ")
    for text in ("", "# only a comment\n\n"):
        script.write_text(text)
        result = hexdual("apply", grid, "-o", out, "--script", script, check=False)
        assert result.returncode == 2 and "holds no operation" in result.stderr
    result = hexdual("apply", grid, "-o", out, "--script", tmp_path, check=False)
    assert result.returncode == 2 and "is a folder" in result.stderr
    assert not out.exists()


def test_smoothing_options_without_smooth_are_refused(hexdual, tmp_path):
    grid = tmp_path / "two.mesh"
    hexdual("generate", "grid", 2, 1, 1, "-o", grid)
    for option in (["--rings", "1"], ["--passes", "2"], ["--shape-weight", "30"], ["--max-stretch", "2"],
                   ["--slide-boundary"]):
        result = hexdual("apply", grid, "-o", tmp_path / "o.mesh", "--op", "ap quad:0", *option, check=False)
        assert result.returncode == 2 and "requires --smooth" in result.stderr, option


def test_a_script_saved_with_a_byte_order_mark_runs(hexdual, tmp_path):
    grid, out, script = tmp_path / "two.mesh", tmp_path / "out.ovm", tmp_path / "s.txt"
    hexdual("generate", "grid", 2, 1, 1, "-o", grid)
    script.write_bytes(b"\xef\xbb\xbfap quad:0\n")
    hexdual("apply", grid, "-o", out, "--script", script)
    assert hexdual.json("info", out, "--json")["hexes"] == 4


def test_a_script_names_hexes_by_the_files_numbers(hexdual, tmp_path):
    # '#' starts a comment only at the start of a line or after a blank: hex#N inside a call is a selector.
    # Element 1 of the deck is hex 0, and no pillow: the call parses and then fails its precondition there.
    deck = tmp_path / "g.inp"
    hexdual("generate", "grid", 2, 2, 2, "-o", deck)
    script = tmp_path / "s.txt"
    script.write_text("# undo a pillow\nap-inverse hex#1  # element 1\n")
    result = hexdual("apply", deck, "-o", tmp_path / "o.inp", "--script", script, check=False)
    assert result.returncode == 1, result.stderr
    assert f"{script}:2: ap-inverse hex#1: atomic-pillow-inverse: pillow-hex: hex 0 " in result.stderr, result.stderr


def test_a_bad_op_is_named_as_the_op_even_with_a_script(hexdual, tmp_path):
    grid = tmp_path / "two.mesh"
    hexdual("generate", "grid", 2, 1, 1, "-o", grid)
    script = tmp_path / "s.txt"
    script.write_text("ap quad:0\n")
    result = hexdual("apply", grid, "-o", tmp_path / "o.ovm", "--script", script, "--op", "zz quad:1", check=False)
    assert result.returncode == 2 and result.stderr.startswith("hexdual: --op 'zz quad:1': unknown operation"), result.stderr
    # A huge token is not echoed whole.
    result = hexdual("apply", grid, "-o", tmp_path / "o.ovm", "--op", "fs quad:" + "9" * 100000, check=False)
    assert result.returncode == 2 and len(result.stderr) < 1000, len(result.stderr)
    script.write_text("a" * 100000 + "\n")
    result = hexdual("apply", grid, "-o", tmp_path / "o.ovm", "--script", script, check=False)
    assert result.returncode == 2 and len(result.stderr) < 1000, len(result.stderr)


def test_apply_shows_the_ids_its_points_named(hexdual, tmp_path):
    # After the pillow two quads lie on the top face's vertices; the face shrink is legal on one only. The
    # progress line names it by id, and that id run instead of the point gives the same file.
    cube = tmp_path / "cube.mesh"
    hexdual("generate", "grid", 1, 1, 1, "-o", cube)
    by_point, by_id = tmp_path / "p.ovm", tmp_path / "i.ovm"
    text = hexdual("apply", cube, "-o", by_point, "--op", "ap quad@0.5,0.5,1", "--op", "fs quad@0.5,0.5,1").stdout
    lines = [line for line in text.splitlines() if line.startswith("--op")]
    assert len(lines) == 2 and all(" = " in line for line in lines), text
    calls = [line.split(" = ")[1].split(" (")[0] for line in lines]
    assert calls[0].startswith("ap quad:") and calls[1].startswith("fs quad:"), calls
    text = hexdual("apply", cube, "-o", by_id, "--op", calls[0], "--op", calls[1]).stdout
    assert " = " not in text  # ids are shown as given
    assert by_point.read_bytes() == by_id.read_bytes()
    # A long patch call is shown whole (its last quad too).
    grid = tmp_path / "g3.mesh"
    hexdual("generate", "grid", 3, 3, 3, "-o", grid)
    call = "oc-patch quad@1.5,1.5,1 quad@0.5,1.5,1 / quad@1.5,2.5,1 quad@0.5,2.5,1"
    result = hexdual("apply", grid, "-o", tmp_path / "e.mesh", "--op", call, check=False)
    assert "quad@0.5,2.5,1" in result.stdout + result.stderr, result.stdout + result.stderr
