"""hexdual validate's exit codes and findings, and the shape of errors on bad input."""
import json
import os
import re
import resource
import subprocess
import threading

import pytest

CUBE_POINTS = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)]


def medit(points, hexes):
    lines = ["MeshVersionFormatted 2", "Dimension 3", "Vertices", str(len(points))]
    lines += [f"{x} {y} {z} 0" for x, y, z in points]
    lines += ["Hexahedra", str(len(hexes))]
    lines += [" ".join(str(i + 1) for i in h) + " 0" for h in hexes]
    return "\n".join(lines + ["End", ""])


def two_cubes_sharing_an_edge():
    """Cube A at the origin and cube B shifted by (1, 1, 0): they share only the edge (1,1,0)-(1,1,1)."""
    b_points = [(x + 1, y + 1, z) for x, y, z in CUBE_POINTS]
    points = CUBE_POINTS + [p for p in b_points if p not in CUBE_POINTS]
    index = {p: i for i, p in enumerate(points)}
    return points, [list(range(8)), [index[p] for p in b_points]]


def test_valid_mesh_exits_0(hexdual, tmp_path):
    out = tmp_path / "grid.mesh"
    hexdual("generate", "grid", 2, 2, 2, "-o", out)
    result = hexdual("validate", out, check=False)
    assert result.returncode == 0, result.stdout + result.stderr


def test_non_manifold_edge_exits_1_and_names_it(hexdual, tmp_path):
    points, hexes = two_cubes_sharing_an_edge()
    path = tmp_path / "edge.mesh"
    path.write_text(medit(points, hexes))
    result = hexdual("validate", path, check=False)
    assert result.returncode == 1
    assert "edge" in result.stdout.lower()
    info = hexdual.json("info", path, "--json")
    assert info["valid"] is False
    assert any("manifold" in f["code"] for f in info["findings"])


def test_inverted_hex_exits_1(hexdual, tmp_path):
    path = tmp_path / "inverted.mesh"
    path.write_text(medit(CUBE_POINTS, [[4, 5, 6, 7, 0, 1, 2, 3]]))
    result = hexdual("validate", path, check=False)
    assert result.returncode == 1
    assert "invert" in result.stdout.lower()


def abaqus_two_bricks_second_inverted():
    """Two unit cubes along x as an Abaqus deck, nodes numbered from 101 and the bricks 1001 and 1017, the
    second listed top face first (inverted)."""
    points = CUBE_POINTS + [(2, 0, 0), (2, 1, 0), (2, 0, 1), (2, 1, 1)]
    lines = ["*NODE"] + [f"{101 + i}, {x}, {y}, {z}" for i, (x, y, z) in enumerate(points)]
    right = [1, 8, 9, 2, 5, 10, 11, 6]  # 0-based, the right cube in VTK order
    inverted = right[4:] + right[:4]
    lines += ["*ELEMENT, TYPE=C3D8", "1001, " + ", ".join(str(101 + i) for i in range(8)),
              "1017, " + ", ".join(str(101 + i) for i in inverted)]
    return "\n".join(lines + [""])


def test_findings_name_the_files_own_numbers(hexdual, tmp_path):
    path = tmp_path / "two.inp"
    path.write_text(abaqus_two_bricks_second_inverted())
    result = hexdual("validate", path, check=False)
    assert result.returncode == 1
    inverted = [line for line in result.stdout.splitlines() if "invert" in line]
    assert inverted and all("(in the file: element 1017" in line for line in inverted), result.stdout
    info = hexdual.json("info", path, "--json")
    assert info["file_numbers"] == {"vertices": "node", "hexes": "element"}
    numbered = [f["file_numbers"]["hexes"] for f in info["findings"] if "invert" in f["code"]]
    assert numbered and all(hexes == [1017] for hexes in numbered), info["findings"]
    # MEDIT numbers from 1: the second hexahedron is hex 1.
    medit_path = tmp_path / "inverted.mesh"
    right = [1, 8, 9, 2, 5, 10, 11, 6]
    medit_path.write_text(medit(CUBE_POINTS + [(2, 0, 0), (2, 1, 0), (2, 0, 1), (2, 1, 1)],
                                [list(range(8)), right[4:] + right[:4]]))
    result = hexdual("validate", medit_path, check=False)
    assert "(in the file: hexahedron 2" in result.stdout, result.stdout


@pytest.mark.parametrize("text,line", [
    ("MeshVersionFormatted 2\nDimension 3\nVertices\n2\n0 0 0 0\n1 1 1 0\nHexahedra\n1\n1 2 3 4 5 6 7 8 0\nEnd\n", 9),
    ("MeshVersionFormatted 2\nDimension 3\nVertices\n1\n0 nan 0 0\nEnd\n", 5),
])
def test_unreadable_file_exits_2_with_file_and_line(hexdual, tmp_path, text, line):
    path = tmp_path / "broken.mesh"
    path.write_text(text)
    result = hexdual("validate", path, check=False)
    assert result.returncode == 2
    assert re.match(rf"hexdual: .*broken\.mesh:{line}: \S", result.stderr), result.stderr


def test_missing_file_exits_2(hexdual, tmp_path):
    result = hexdual("info", tmp_path / "nothing.mesh", check=False)
    assert result.returncode == 2
    assert result.stderr.startswith("hexdual: ")


@pytest.mark.skipif(os.environ.get("HEXDUAL_SANITIZED") == "1",
                    reason="AddressSanitizer needs more address space than the limit leaves")
@pytest.mark.parametrize("command", [["generate", "grid", 200, 200, 200, "-o", "OUT"], ["convert", "IN", "OUT"]],
                         ids=["generate", "convert"])
def test_out_of_memory_exits_4_and_writes_nothing(hexdual, hexdual_bin, tmp_path, command):
    """With 300 MiB of address space, building 8M hexes (or reading a 1M-hex file) runs out of memory."""
    source = tmp_path / "in" / "grid.mesh"
    source.parent.mkdir()
    if "IN" in command:
        hexdual("generate", "grid", 100, 100, 100, "-o", source)
    out = tmp_path / "out" / "grid.mesh"
    out.parent.mkdir()
    args = [{"IN": source, "OUT": out}.get(a, a) for a in command]
    limit = 300 * 2**20

    def limit_address_space():
        resource.setrlimit(resource.RLIMIT_AS, (limit, limit))

    result = subprocess.run([hexdual_bin, "--quiet", *map(str, args)], preexec_fn=limit_address_space,
                            capture_output=True, text=True, timeout=600)
    assert result.returncode == 4, result.stderr
    assert result.stderr == "hexdual: out of memory\n"
    assert list(out.parent.iterdir()) == []


def test_unknown_extension_exits_2(hexdual, tmp_path):
    out = tmp_path / "grid.mesh"
    hexdual("generate", "grid", 1, 1, 1, "-o", out)
    result = hexdual("convert", out, tmp_path / "grid.stl", check=False)
    assert result.returncode == 2
    assert ".stl" in result.stderr


PILLOW_OVM = """OVM ASCII
Vertices
12
0 0 0
1 0 0
1 1 0
0 1 0
0 0 1
1 0 1
1 1 1
0 1 1
0.25 0.25 1.5
0.75 0.25 1.5
0.75 0.75 1.5
0.25 0.75 1.5
"""


def pillow_ovm():
    """The atomic-pillow state on the top face of a unit cube, written by hand in OVM's format."""
    edges = [(0, 1), (1, 2), (2, 3), (3, 0), (4, 5), (5, 6), (6, 7), (7, 4), (0, 4), (1, 5), (2, 6), (3, 7),
             (4, 8), (5, 9), (6, 10), (7, 11), (8, 9), (9, 10), (10, 11), (11, 8)]

    def face(cycle):
        halfedges = []
        for a, b in zip(cycle, cycle[1:] + cycle[:1]):
            if (a, b) in edges:
                halfedges.append(2 * edges.index((a, b)))
            else:
                halfedges.append(2 * edges.index((b, a)) + 1)
        return "4 " + " ".join(map(str, halfedges))

    # Faces of the cube, with outward normals; then the second copy of its top, then the pillow's 5 faces.
    faces = [face([0, 3, 2, 1]), face([4, 5, 6, 7]), face([0, 1, 5, 4]), face([1, 2, 6, 5]), face([2, 3, 7, 6]),
             face([3, 0, 4, 7]), face([4, 5, 6, 7]), face([8, 9, 10, 11]), face([4, 5, 9, 8]), face([5, 6, 10, 9]),
             face([6, 7, 11, 10]), face([7, 4, 8, 11])]
    # Halfface 2f is face f as listed, 2f+1 reversed. Cube: all as listed. P1 on face 1 (seen from above,
    # so reversed); P2 lies across the 5 shared faces from P1, so it takes their opposite halffaces and
    # face 6 as listed (P2 is then inverted: no placement makes both pillow hexes positive).
    cube = "6 0 2 4 6 8 10"
    p1 = "6 3 14 16 18 20 22"
    p2 = "6 12 15 17 19 21 23"
    text = PILLOW_OVM + f"Edges\n{len(edges)}\n" + "".join(f"{a} {b}\n" for a, b in edges)
    text += f"Faces\n{len(faces)}\n" + "".join(f + "\n" for f in faces)
    text += "Polyhedra\n3\n" + "\n".join([cube, p1, p2]) + "\n"
    return text


def test_state_a_vertex_list_format_cannot_hold_is_refused(hexdual, tmp_path):
    source = tmp_path / "pillow.ovm"
    source.write_text(pillow_ovm())
    info = hexdual.json("info", source, "--json")
    assert (info["vertices"], info["edges"], info["quads"], info["hexes"]) == (12, 20, 12, 3)
    assert info["valid"] is False  # two hexes on the same 8 vertices: not a cell complex
    for extension in (".mesh", ".vtk", ".vtu", ".msh"):
        out = tmp_path / f"pillow{extension}"
        result = hexdual("convert", source, out, check=False)
        assert result.returncode == 1, extension
        assert ".ovm" in result.stderr
        assert "quad" in result.stderr
        assert not out.exists()
    # The lossless format keeps it.
    again = tmp_path / "again.ovm"
    hexdual("convert", source, again)
    info_again = hexdual.json("info", again, "--json")
    assert (info_again["vertices"], info_again["edges"], info_again["quads"], info_again["hexes"]) == (12, 20, 12, 3)


def test_a_hex_left_out_on_reading_is_warned_about_when_the_mesh_is_used(hexdual, tmp_path):
    # The second hex repeats a corner: the reader leaves it out. convert says so on stderr and info lists it.
    points = CUBE_POINTS + [(2, 0, 0)]
    source = tmp_path / "repeated.mesh"
    source.write_text(medit(points, [list(range(8)), [1, 8, 8, 2, 5, 8, 8, 6]]))
    out = tmp_path / "out.mesh"
    result = hexdual("convert", source, out)
    assert "hexdual: warning:" in result.stderr and "left out" in result.stderr
    info = hexdual("info", source, check=False).stdout
    assert "hex-repeated-vertex: 1" in info


def test_compare_refuses_a_bad_tolerance_and_says_when_boundaries_do_not_pair(hexdual, tmp_path):
    a, b = tmp_path / "a.ovm", tmp_path / "b.msh"
    hexdual("generate", "grid", 2, 2, 2, "-o", a)
    hexdual("generate", "grid", 2, 2, 2, "-o", b)
    for bad in ("-1", "nan", "inf"):
        assert hexdual("compare", a, b, "--fix-boundary", "--tolerance", bad, check=False).returncode == 2, bad
    assert hexdual("compare", a, b, "--tolerance", "0.1", check=False).returncode == 2  # needs --fix-boundary
    result = hexdual("compare", a, b, "--fix-boundary", "--tolerance", "1", check=False)
    assert result.returncode == 1 and "do not pair one to one" in result.stdout
    assert hexdual("compare", a, b, "--fix-boundary", "--tolerance", "0.4", check=False).returncode == 0


def test_folders_and_unknown_commands_get_plain_messages(hexdual, tmp_path):
    grid = tmp_path / "g.mesh"
    hexdual("generate", "grid", 1, 1, 1, "-o", grid)
    folder = tmp_path / "folder.mesh"
    folder.mkdir()
    result = hexdual("info", folder, check=False)
    assert result.returncode == 2 and "is a folder" in result.stderr
    result = hexdual("convert", grid, folder, check=False)
    assert result.returncode == 2 and "is a folder" in result.stderr and "filesystem error" not in result.stderr
    assert sorted(tmp_path.iterdir()) == sorted([grid, folder])  # no temporary file left behind
    result = hexdual("frobnicate", check=False)
    assert result.returncode == 2 and result.stderr.startswith("hexdual: unknown command 'frobnicate'")
    result = hexdual("convert", grid, tmp_path / "out.xyz", check=False)
    assert result.returncode == 2 and result.stderr.count("out.xyz") == 1


@pytest.mark.parametrize("make_command", [
    lambda grid, out: ["apply", grid, "-o", out, "--op", "ap quad:0"],
    lambda grid, out: ["smooth", grid, "-o", out],
    lambda grid, out: ["flip", grid, "--from", "30", "--at", "hex:0", "-o", out],
    lambda grid, out: ["convert", grid, out],
    lambda grid, out: ["generate", "grid", 1, 1, 1, "-o", out],
])
def test_an_output_that_cannot_be_written_is_refused_before_any_work(hexdual, tmp_path, make_command):
    grid = tmp_path / "g.mesh"
    hexdual("generate", "grid", 2, 1, 1, "-o", grid)
    for out, says in ((tmp_path / "picture.png", ".png"), ("", "file name is empty"),
                      (tmp_path / "no-such-folder" / "out.mesh", "does not exist")):
        result = hexdual(*make_command(grid, out), check=False)
        named = says in result.stderr or (out == "" and "give -o" in result.stderr)  # flip: -o '' is no -o
        assert result.returncode == 2 and named, (out, result.stderr)
        assert result.stdout == "", result.stdout  # nothing was run: no operation or smoothing report
    assert sorted(tmp_path.iterdir()) == [grid]


def test_a_missing_entity_fails_the_same_way_in_every_command(hexdual, tmp_path):
    grid = tmp_path / "g.mesh"
    hexdual("generate", "grid", 2, 1, 1, "-o", grid)
    out = tmp_path / "out.mesh"
    for command in (["apply", grid, "-o", out, "--op", "fs quad:9999"],
                    ["flip", grid, "--from", "30", "--at", "hex:9999", "-o", out],
                    ["smooth", grid, "-o", out, "--region", "hex:9999"]):
        result = hexdual(*command, check=False)
        assert result.returncode == 1 and "9999" in result.stderr and "does not exist" in result.stderr, command
    assert not out.exists()


def test_counts_of_one_are_singular(hexdual, tmp_path):
    out = tmp_path / "one.mesh"
    assert "(1 hex)" in hexdual("generate", "grid", 1, 1, 1, "-o", out).stdout
    assert "1 hex," in hexdual("quality", out).stdout


def test_quiet_goes_before_or_after_the_command_and_validate_answers_by_exit_code(hexdual, tmp_path):
    grid = tmp_path / "g.mesh"
    for args in (["-q", "generate", "grid", 2, 1, 1, "-o", grid], ["generate", "grid", 2, 1, 1, "-o", grid, "-q"]):
        result = hexdual(*args)
        assert result.stdout == "" and result.stderr == "", args
    assert hexdual("validate", grid, "-q").stdout == ""
    invalid = tmp_path / "inverted.vtk"
    invalid.write_text("# vtk DataFile Version 3.0\nx\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 8 double\n"
                       "0 0 0 1 0 0 1 1 0 0 1 0 0 0 1 1 0 1 1 1 1 0 1 1\nCELLS 1 9\n8 4 5 6 7 0 1 2 3\n"
                       "CELL_TYPES 1\n12\n")  # corners 0-3 and 4-7 swapped: inverted
    result = hexdual("validate", "-q", invalid, check=False)
    assert result.returncode == 1 and result.stdout == ""
    assert hexdual("validate", invalid, check=False).stdout != ""


def test_a_device_is_refused_and_a_mesh_of_other_cells_is_no_hex_mesh(hexdual, tmp_path):
    zero = tmp_path / "zero.mesh"
    zero.symlink_to("/dev/zero")
    result = hexdual("info", zero, check=False)
    assert result.returncode == 2 and "is a device, not a mesh file" in result.stderr, result.stderr
    tets = tmp_path / "tets.vtk"
    tets.write_text("# vtk DataFile Version 3.0\ntets\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 5 double\n"
                    "0 0 0\n1 0 0\n0 1 0\n0 0 1\n1 1 1\nCELLS 2 10\n4 0 1 2 3\n4 1 2 3 4\nCELL_TYPES 2\n10\n10\n")
    out = tmp_path / "out.vtk"
    result = hexdual("convert", tets, out, check=False)
    assert result.returncode == 2 and "no hexahedron: not a hex mesh" in result.stderr, result.stderr
    assert not out.exists()


def test_compose_refuses_a_mesh_with_a_vertex_on_no_hex(hexdual, tmp_path):
    grid = tmp_path / "g.mesh"
    hexdual("generate", "grid", 2, 1, 1, "-o", grid)
    text = grid.read_text().replace("Vertices\n12", "Vertices\n13").replace("\nHexahedra", "\n9 9 9 0\nHexahedra", 1)
    extra = tmp_path / "extra.mesh"
    extra.write_text(text)
    result = hexdual("compose", extra, extra, check=False)
    assert result.returncode == 1, result.stderr
    assert f"{extra}: compose needs every vertex, edge and quad on a hex: vertex 12 lies on no hex" in result.stderr


def test_warnings_of_lost_cells_and_invalid_results_survive_quiet(hexdual, tmp_path):
    # A hex and a pyramid (cell type 14): the pyramid is not carried, and -q does not hide that.
    mixed = tmp_path / "mixed.vtk"
    mixed.write_text("# vtk DataFile Version 3.0\nm\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 9 double\n"
                     "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n0.5 0.5 2\n"
                     "CELLS 2 15\n8 0 1 2 3 4 5 6 7\n5 4 5 6 7 8\nCELL_TYPES 2\n12\n14\n")
    result = hexdual("--quiet", "convert", mixed, tmp_path / "out.mesh")
    assert result.stdout == ""
    assert f"warning: {mixed}: read past: 1 x vtk cell type 14 (pyramid)" in result.stderr, result.stderr
    # The paper's AP then FS on one cube, unsmoothed: one hex is inverted, said on stderr even with -q.
    cube = tmp_path / "cube.mesh"
    hexdual("generate", "grid", 1, 1, 1, "-o", cube)
    out = tmp_path / "seven.mesh"
    result = hexdual("--quiet", "apply", cube, "-o", out, "--op", "ap quad@0.5,0.5,1", "--op", "fs quad@0.5,0.5,1")
    assert result.stdout == ""
    assert f"warning: {out}: 1 of its 7 hexes is inverted or degenerate" in result.stderr, result.stderr
    assert hexdual("validate", out, check=False).returncode == 1


def test_every_text_format_reads_past_a_byte_order_mark(hexdual, tmp_path):
    grid = tmp_path / "g.mesh"
    hexdual("generate", "grid", 2, 1, 1, "-o", grid)
    for extension in (".mesh", ".vtk", ".msh", ".ovm", ".inp"):
        plain = tmp_path / ("plain" + extension)
        hexdual("convert", grid, plain)
        marked = tmp_path / ("marked" + extension)
        marked.write_bytes(b"\xef\xbb\xbf" + plain.read_bytes())
        assert hexdual.json("info", marked, "--json")["hexes"] == 2, extension


def test_version_and_exit_code_2_for_writes(hexdual, tmp_path):
    result = hexdual("--version")
    assert result.stdout.startswith("hexdual ") and result.stdout.strip().split()[1][0].isdigit(), result.stdout
    assert "2  a file cannot be read or written" in hexdual("--help").stdout
    grid = tmp_path / "g.mesh"
    hexdual("generate", "grid", 1, 1, 1, "-o", grid)
    result = hexdual("convert", grid, "/proc/g.mesh", check=False)
    assert result.returncode == 2 and "cannot open '/proc/g.mesh' for writing: " in result.stderr, result.stderr


def test_a_mesh_read_from_a_named_pipe_is_read_once(hexdual, tmp_path):
    # The file is written into the pipe once; a reader that opened it twice would wait for a second writer.
    cube = tmp_path / "cube.vtk"
    hexdual("generate", "grid", 1, 1, 1, "-o", cube)
    fifo = tmp_path / "pipe.vtk"
    os.mkfifo(fifo)
    data = cube.read_bytes()

    def write_once():
        with open(fifo, "wb") as out:
            out.write(data)

    writer = threading.Thread(target=write_once, daemon=True)
    writer.start()
    result = subprocess.run([hexdual.binary, "info", str(fifo), "--json"], capture_output=True, text=True, timeout=60)
    assert result.returncode == 0, result.stderr
    assert json.loads(result.stdout)["hexes"] == 1
    writer.join(timeout=10)


def stderr_on_a_terminal(hexdual_bin, *args, timeout=120):
    """What hexdual writes to stderr when stderr is a terminal (a pseudo-terminal here)."""
    import pty
    main, secondary = pty.openpty()
    try:
        done = subprocess.run([hexdual_bin, *map(str, args)], stdout=subprocess.DEVNULL, stderr=secondary,
                              timeout=timeout)
        os.close(secondary)
        secondary = None
        seen = b""
        while True:
            try:
                chunk = os.read(main, 4096)
            except OSError:  # the terminal's other end is closed: all is read
                break
            if not chunk:
                break
            seen += chunk
        return done.returncode, seen.decode(errors="replace")
    finally:
        if secondary is not None:
            os.close(secondary)
        os.close(main)


def test_quick_work_on_a_terminal_draws_no_progress_line(hexdual, hexdual_bin, tmp_path):
    """Reading a 1 KB file used to redraw 'reading ...: NN%' about 60 times (review): progress waits until
    the work has taken a moment."""
    mesh = tmp_path / "cube.mesh"
    hexdual("generate", "grid", 2, 2, 2, "-o", mesh)
    code, seen = stderr_on_a_terminal(hexdual_bin, "validate", mesh)
    assert code == 0 and "%" not in seen and "\r" not in seen, repr(seen)
