"""hexdual dual and hexdual sheet-diagram, checked against closed forms, the pillow's known dual, and a union-find
over the real files written here from the files themselves (meshio reads them; nothing of hexdual's is trusted)."""
import math
import re
import shutil
import struct
import subprocess

import meshio
import pytest

REAL = ["rockerarm.mesh", "ellipsoid.mesh", "beam-hex.vtk", "fichera.vtk"]

# VTK hexahedron numbering: the six faces, each a cycle; faces 2k and 2k+1 are opposite.
HEX_FACES = [(0, 4, 7, 3), (1, 2, 6, 5), (0, 1, 5, 4), (3, 7, 6, 2), (0, 3, 2, 1), (4, 5, 6, 7)]


class UnionFind:
    def __init__(self):
        self.parent = {}

    def add(self, key):
        self.parent.setdefault(key, key)

    def find(self, key):
        root = key
        while self.parent[root] != root:
            root = self.parent[root]
        while self.parent[key] != root:
            self.parent[key], key = root, self.parent[key]
        return root

    def union(self, a, b):
        self.add(a)
        self.add(b)
        ra, rb = self.find(a), self.find(b)
        if ra != rb:
            self.parent[ra] = rb

    def classes(self):
        return len({self.find(key) for key in self.parent})


def edge_key(a, b):
    return (a, b) if a < b else (b, a)


def sheets_and_chords_by_union_find(hexes):
    """Sheets: edges linked by opposite edges of each hex face. Chords: faces linked by opposite faces of each hex."""
    edges, faces = UnionFind(), UnionFind()
    for hexe in hexes:
        corners = [int(v) for v in hexe]
        face_keys = []
        for face in HEX_FACES:
            f = [corners[i] for i in face]
            edges.union(edge_key(f[0], f[1]), edge_key(f[2], f[3]))
            edges.union(edge_key(f[1], f[2]), edge_key(f[3], f[0]))
            face_keys.append(tuple(sorted(f)))
        for k in range(0, 6, 2):
            faces.union(face_keys[k], face_keys[k + 1])
    return edges.classes(), faces.classes()


def hexes_of(path):
    mesh = meshio.read(path)
    return [hexe for block in mesh.cells if block.type == "hexahedron" for hexe in block.data]


def make_grid(hexdual, tmp_path, *size):
    out = tmp_path / "grid.mesh"
    hexdual("generate", "grid", *size, "-o", out)
    return out


def make_flip(hexdual, tmp_path, side):
    out = tmp_path / f"side_{side}.mesh"
    hexdual("generate", "flip", side, "-o", out)
    return out


# --- hexdual dual -------------------------------------------------------------------------------------------------

@pytest.mark.parametrize("size", [(1, 1, 1), (3, 2, 1), (2, 3, 4), (5, 5, 5)])
def test_grid_dual_matches_closed_forms(hexdual, tmp_path, size):
    n1, n2, n3 = size
    dual = hexdual.json("dual", make_grid(hexdual, tmp_path, *size), "--json")
    assert dual["sheets"] == n1 + n2 + n3
    assert dual["chords"] == n1 * n2 + n2 * n3 + n3 * n1
    assert len(dual["sheet_list"]) == dual["sheets"] and len(dual["chord_list"]) == dual["chords"]
    assert [sheet["id"] for sheet in dual["sheet_list"]] == list(range(dual["sheets"]))
    for sheet in dual["sheet_list"]:
        assert sheet["closed"] is False and sheet["meets_boundary"] is True
        assert sheet["self_intersecting"] is False
        assert sheet["boundary_loops"] == 1 and sheet["euler_characteristic"] == 1  # a disk
    for chord in dual["chord_list"]:
        assert chord["closed"] is False and chord["self_intersecting"] is False
        assert chord["quads"] == chord["passes"] + 1  # open: one more quad than passes
        assert chord["passes"] == chord["hexes"]  # a grid's chords pass through each hex once
        assert chord["sheets"][0] != chord["sheets"][1]
    # each hex lies on three chords and three sheets, one per direction, each crossing it once
    assert sum(chord["hexes"] for chord in dual["chord_list"]) == 3 * n1 * n2 * n3
    assert sum(sheet["hexes"] for sheet in dual["sheet_list"]) == 3 * n1 * n2 * n3
    # two sheets of different directions cross along exactly one chord; sheets of one direction never cross
    assert len(dual["crossings"]) == n1 * n2 + n2 * n3 + n3 * n1


def test_one_hex_dual(hexdual, tmp_path):
    dual = hexdual.json("dual", make_flip(hexdual, tmp_path, "30"), "--json")
    assert (dual["sheets"], dual["chords"]) == (3, 3)
    assert all(sheet["edges"] == 4 and sheet["hexes"] == 1 for sheet in dual["sheet_list"])
    assert all(chord["quads"] == 2 and chord["hexes"] == 1 for chord in dual["chord_list"])
    assert sorted(tuple(c["sheets"]) for c in dual["crossings"]) == [(0, 1), (0, 2), (1, 2)]


def test_pillow_dual(hexdual, tmp_path):
    dual = hexdual.json("dual", make_flip(hexdual, tmp_path, "03"), "--json")
    assert (dual["sheets"], dual["chords"]) == (4, 6)
    closed = [sheet for sheet in dual["sheet_list"] if sheet["closed"]]
    assert len(closed) == 1
    assert closed[0]["euler_characteristic"] == 2 and closed[0]["boundary_loops"] == 0  # a sphere
    assert closed[0]["meets_boundary"] is False and closed[0]["orientable"] is True
    open_chords = sorted(chord["hexes"] for chord in dual["chord_list"] if not chord["closed"])
    closed_chords = sorted(chord["hexes"] for chord in dual["chord_list"] if chord["closed"])
    assert open_chords == [3, 3, 3]
    assert closed_chords == [4, 4, 4]
    for chord in dual["chord_list"]:
        assert chord["self_intersecting"] is False
        assert chord["quads"] == (chord["hexes"] if chord["closed"] else chord["hexes"] + 1)


def test_dual_text_output(hexdual, tmp_path):
    text = hexdual("dual", make_flip(hexdual, tmp_path, "03")).stdout
    assert "4 sheets, 6 chords" in text
    assert text.count("  sheet ") == 4
    assert "3 open, 3 closed, 0 self-intersecting" in text
    assert text.count("  chord ") == 6  # at most 50 chords: one line each


def test_dual_text_output_does_not_list_many_chords(hexdual, tmp_path):
    text = hexdual("dual", make_grid(hexdual, tmp_path, 6, 6, 6)).stdout  # 108 chords
    assert "18 sheets, 108 chords" in text
    assert text.count("  sheet ") == 18
    assert "  chord " not in text


@pytest.mark.parametrize("name", REAL)
def test_real_file_dual_counts_match_a_union_find(hexdual, shared_data, name):
    path = shared_data / "real" / name
    if not path.exists():
        pytest.skip(f"{name} is absent")
    sheets, chords = sheets_and_chords_by_union_find(hexes_of(path))
    dual = hexdual.json("dual", path, "--json")
    assert (dual["sheets"], dual["chords"]) == (sheets, chords)


def test_dual_vtu_export_is_read_by_meshio(hexdual, tmp_path):
    mesh = make_grid(hexdual, tmp_path, 3, 2, 2)
    prefix = tmp_path / "out"
    result = hexdual("dual", mesh, "--vtu", prefix)
    written = [tmp_path / "out.vtu", tmp_path / "out_sheets.vtu", tmp_path / "out_chords.vtu"]
    for path in written:
        assert path.exists()
        assert str(path) in result.stdout
    volume = meshio.read(written[0])
    hexes = [block for block in volume.cells if block.type == "hexahedron"]
    assert sum(len(block.data) for block in hexes) == 12
    for name in ("sheet_0", "sheet_1", "sheet_2"):
        assert name in volume.cell_data
        values = {int(v) for block in volume.cell_data[name] for v in block}
        assert values and min(values) >= 0 and max(values) < 3 + 2 + 2
    sheets = meshio.read(written[1])
    assert sum(len(block.data) for block in sheets.cells if block.type == "quad") == 3 * 12
    chords = meshio.read(written[2])
    assert sum(len(block.data) for block in chords.cells if block.type == "line") > 0


def test_dual_vtu_with_json_keeps_stdout_json(hexdual, tmp_path):
    dual = hexdual.json("dual", make_flip(hexdual, tmp_path, "30"), "--json", "--vtu", tmp_path / "one.vtu")
    assert dual["sheets"] == 3
    assert (tmp_path / "one.vtu").exists() and (tmp_path / "one_sheets.vtu").exists()


def test_dual_of_a_missing_file_is_exit_2(hexdual, tmp_path):
    result = hexdual("dual", tmp_path / "nothing.mesh", check=False)
    assert result.returncode == 2
    assert result.stderr.startswith("hexdual: ")


# --- hexdual sheet-diagram ----------------------------------------------------------------------------------------

def test_sheet_diagram_all_on_one_hex(hexdual, tmp_path):
    folder = tmp_path / "diagrams" / "nested"
    result = hexdual("sheet-diagram", make_flip(hexdual, tmp_path, "30"), "--all", "-o", folder)
    files = sorted(folder.glob("*.svg"))
    assert [f.name for f in files] == ["sheet_0.svg", "sheet_1.svg", "sheet_2.svg"]
    for path in files:
        assert str(path) in result.stdout
        svg = path.read_text()
        assert svg.count('class="vertex"') == 1
        assert svg.count('class="boundary-vertex"') == 4


def rotations_at_hexes(svg_text):
    """The chords of the crossings at each hex vertex of a diagram, in the angular order the picture draws
    them: a line leaves toward its other end, a bowed edge toward its control point."""
    hexes = {}
    for m in re.finditer(r'<circle class="vertex" cx="([-\d.]+)" cy="([-\d.]+)"[^>]*><title>hex (\d+), direction (\w)', svg_text):
        hexes[(m.group(1), m.group(2))] = f"hex {m.group(3)} {m.group(4)}"
    leaving = {}
    number = r"([-\d.]+)"
    title = r'[^>]*><title>q(\d+): crosses sheet \d+, chord (\d+)'
    for m in re.finditer(rf'<line class="edge" x1="{number}" y1="{number}" x2="{number}" y2="{number}"{title}', svg_text):
        x1, y1, x2, y2 = m.group(1, 2, 3, 4)
        leaving.setdefault((x1, y1), []).append(((float(x2), float(y2)), int(m.group(6))))
        leaving.setdefault((x2, y2), []).append(((float(x1), float(y1)), int(m.group(6))))
    for m in re.finditer(rf'<path class="edge" d="M {number} {number} Q {number} {number} {number} {number}"{title}', svg_text):
        x1, y1, cx, cy, x2, y2 = m.group(1, 2, 3, 4, 5, 6)
        for end in [(x1, y1), (x2, y2)]:
            leaving.setdefault(end, []).append(((float(cx), float(cy)), int(m.group(8))))
    rotations = {}
    for (x, y), name in hexes.items():
        toward = leaving.get((x, y), [])
        toward.sort(key=lambda t: math.atan2(t[0][1] - float(y), t[0][0] - float(x)))
        rotations[name] = [chord for _, chord in toward]
    return rotations


def test_a_chord_goes_straight_through_each_hex_of_a_sheet_diagram(hexdual, tmp_path):
    """Opposite crossings of a hex are quads of one chord: drawn around the hex, the chords alternate. After an
    atomic pillow and along flip recipes the two pillow hexes share several quads, and the parallel crossings
    used to be stacked in quad-id order, so that a chord looked tangent to the loop it crosses (review).
    Surfaces the picture cannot draw without overlaps (say so on the picture) are left out."""
    pillowed = tmp_path / "pillowed.ovm"
    hexdual("apply", make_flip(hexdual, tmp_path, "30"), "--op", "ap quad@2,0,0", "-o", pillowed, "-q")
    pictures = []
    hexdual("sheet-diagram", pillowed, "--all", "-o", tmp_path / "pillowed_sheets", "-q")
    pictures += sorted((tmp_path / "pillowed_sheets").glob("*.svg"))
    for side in ["30", "10", "00a"]:
        hexdual("flip", "--recipe-of", side, "--steps", tmp_path / f"steps{side}", "-q")
        pictures += sorted((tmp_path / f"steps{side}").glob("step_*_sheets/*.svg"))
    checked = 0
    for picture in pictures:
        text = picture.read_text()
        if 'class="warning"' in text:
            continue
        for hex_name, chords in rotations_at_hexes(text).items():
            assert len(chords) == 4, (picture, hex_name, chords)
            assert chords[0] == chords[2] and chords[1] == chords[3], (picture.name, hex_name, chords)
            checked += 1
    assert checked >= 150, checked


def test_sheet_diagram_one_sheet_svg_and_dot(hexdual, tmp_path):
    mesh = make_flip(hexdual, tmp_path, "03")
    svg = tmp_path / "s.svg"
    result = hexdual("sheet-diagram", mesh, "--sheet", 1, "-o", svg)
    assert str(svg) in result.stdout
    assert svg.read_text().lstrip().startswith(("<?xml", "<svg"))
    by_extension = tmp_path / "s.dot"
    hexdual("sheet-diagram", mesh, "--sheet", 1, "-o", by_extension)
    by_flag = tmp_path / "s_dot.txt"
    hexdual("sheet-diagram", mesh, "--sheet", 1, "--dot", "-o", by_flag)
    for path in (by_extension, by_flag):
        assert "graph" in path.read_text().split("{")[0]
    assert by_extension.read_text() == by_flag.read_text()
    png = tmp_path / "s.png"  # not a format hexdual writes: refused, not SVG under another name
    result = hexdual("sheet-diagram", mesh, "--sheet", 1, "-o", png, check=False)
    assert result.returncode == 2 and "SVG" in result.stderr and not png.exists()
    dot_as_svg = tmp_path / "dot.svg"  # DOT text under an SVG name: refused
    result = hexdual("sheet-diagram", mesh, "--sheet", 1, "--dot", "-o", dot_as_svg, check=False)
    assert result.returncode == 2 and ".dot" in result.stderr and not dot_as_svg.exists()
    # Nor under a mesh's name, least of all the input's: the mesh would be replaced by text (review).
    before = mesh.read_bytes()
    for target in (tmp_path / "other.mesh", mesh):
        result = hexdual("sheet-diagram", mesh, "--sheet", 1, "--dot", "-o", target, check=False)
        assert result.returncode == 2 and ".dot" in result.stderr, result.stderr
    assert not (tmp_path / "other.mesh").exists() and mesh.read_bytes() == before


@pytest.mark.parametrize("sheet", [3, 99, -1])
def test_sheet_diagram_bad_sheet_id_is_exit_1(hexdual, tmp_path, sheet):
    """A sheet the mesh does not have: exit 1, as for an entity an operation names that does not exist."""
    out = tmp_path / "x.svg"
    result = hexdual("sheet-diagram", make_flip(hexdual, tmp_path, "30"), "--sheet", sheet, "-o", out, check=False)
    assert result.returncode == 1
    assert result.stderr.startswith("hexdual: ")
    assert "0 to 2" in result.stderr  # the valid range is named
    assert not out.exists()


def test_sheet_diagram_needs_sheet_or_all(hexdual, tmp_path):
    mesh = make_flip(hexdual, tmp_path, "30")
    assert hexdual("sheet-diagram", mesh, "-o", tmp_path / "x.svg", check=False).returncode == 2
    both = hexdual("sheet-diagram", mesh, "--all", "--sheet", 0, "-o", tmp_path / "x", check=False)
    assert both.returncode == 2


def png_size(path):
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    assert data[12:16] == b"IHDR"
    return struct.unpack(">II", data[16:24])


def svg_size(svg_text):
    head = svg_text[svg_text.index("<svg"):]
    head = head[:head.index(">")]
    attribute = lambda name: int(float(head.split(f' {name}="')[1].split('"')[0]))
    return attribute("width"), attribute("height")


def test_sheet_diagram_renders_with_rsvg(hexdual, tmp_path):
    if shutil.which("rsvg-convert") is None:
        pytest.skip("rsvg-convert (librsvg2-bin) is absent")
    svg = tmp_path / "pillow.svg"
    hexdual("sheet-diagram", make_flip(hexdual, tmp_path, "03"), "--sheet", 0, "-o", svg)
    width, height = svg_size(svg.read_text())
    png = tmp_path / "pillow.png"
    subprocess.run(["rsvg-convert", "-o", png, svg], check=True, timeout=120)
    assert png_size(png) == (width, height)
    blank_svg = tmp_path / "blank.svg"
    blank_svg.write_text(f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}"/>')
    blank_png = tmp_path / "blank.png"
    subprocess.run(["rsvg-convert", "-o", blank_png, blank_svg], check=True, timeout=120)
    assert png_size(blank_png) == (width, height)
    assert png.stat().st_size > 5 * blank_png.stat().st_size


def test_dual_vtu_needs_a_file_name(hexdual, tmp_path):
    result = hexdual("dual", make_flip(hexdual, tmp_path, "30"), "--vtu", "", check=False)
    assert result.returncode == 2 and "--vtu" in result.stderr and "file name" in result.stderr


def test_a_file_in_the_way_leaves_no_partial_set_of_outputs(hexdual, tmp_path):
    grid = tmp_path / "g.mesh"
    hexdual("generate", "grid", 3, 3, 3, "-o", grid)
    (tmp_path / "x_sheets.vtu").mkdir()
    result = hexdual("dual", grid, "--vtu", tmp_path / "x", check=False)
    assert result.returncode == 2 and "x_sheets.vtu" in result.stderr and "folder" in result.stderr, result.stderr
    assert not (tmp_path / "x.vtu").exists()
    folder = tmp_path / "d"
    (folder / "sheet_3.svg").mkdir(parents=True)
    result = hexdual("sheet-diagram", grid, "--all", "-o", folder, check=False)
    assert result.returncode == 2 and "sheet_3.svg" in result.stderr, result.stderr
    assert sorted(p.name for p in folder.iterdir()) == ["sheet_3.svg"]


def test_members_list_every_edge_and_quad_once_and_chords_in_order(hexdual, tmp_path):
    # Two unit cubes along x (V, E, Q, H = 12, 20, 11, 2). By hand: the x-edges of each cube are a sheet of
    # 4 edges and 1 hex (the quads between them hold no edge of the other cube); the y- and z-edges are one
    # sheet each, of 6 edges through both hexes. The chord along x runs through 3 quads and both hexes.
    dual = hexdual.json("dual", make_grid(hexdual, tmp_path, 2, 1, 1), "--json", "--members")
    sheets, chords = dual["sheet_list"], dual["chord_list"]
    assert sorted((len(s["edge_ids"]), len(s["hex_ids"])) for s in sheets) == [(4, 1), (4, 1), (6, 2), (6, 2)]
    assert sorted(e for s in sheets for e in s["edge_ids"]) == list(range(20))
    assert sorted(q for c in chords for q in c["quad_ids"]) == list(range(11))
    along_x = [c for c in chords if len(c["quad_ids"]) == 3]
    assert len(along_x) == 1 and sorted(along_x[0]["pass_hex_ids"]) == [0, 1]
    for chord in chords:
        assert chord["passes"] == len(chord["pass_hex_ids"]) and chord["hexes"] == len(set(chord["pass_hex_ids"]))
    # Without --members the lists are not printed; --members needs --json.
    assert "edge_ids" not in hexdual.json("dual", tmp_path / "grid.mesh", "--json")["sheet_list"][0]
    assert hexdual("dual", tmp_path / "grid.mesh", "--members", check=False).returncode != 0


def test_a_chord_through_a_hex_twice_counts_passes_and_hexes(hexdual, tmp_path):
    # A face shrink in a 4^3 grid, then an open-collapse of a quad below it with a side quad of its ring (a
    # researcher's case): a chord passes twice through a hex.
    grid = tmp_path / "g.mesh"
    hexdual("generate", "grid", 4, 4, 4, "-o", grid)
    out = tmp_path / "si.ovm"
    hexdual("apply", grid, "-o", out, "--op", "fs quad@1.5,1.5,2", "--op", "oc quad@1.5,0.5,1 quad@1.5,1.125,1.5")
    chords = hexdual.json("dual", out, "--json", "--members")["chord_list"]
    twice = [c for c in chords if c["passes"] > c["hexes"]]
    assert twice and all(c["self_intersecting"] for c in twice)
    # Counted by an independent script of the reviewer's: 6 quads, 5 passes, through 4 distinct hexes.
    assert [(c["quads"], c["passes"], c["hexes"]) for c in twice] == [(6, 5, 4)]
    text = hexdual("dual", out).stdout
    assert any(f"{c['passes']} passes through {c['hexes']} hexes" in text for c in twice), text


def test_each_sheet_is_named_by_an_edge_that_dicing_and_extraction_take(hexdual, tmp_path):
    grid = tmp_path / "grid.mesh"
    hexdual("generate", "grid", 3, 2, 1, "-o", grid)
    dual = hexdual.json("dual", grid, "--json", "--members")
    assert dual["sheets"] == 3 + 2 + 1
    for sheet in dual["sheet_list"]:
        assert sheet["edge"] in sheet["edge_ids"] and sheet["edge"] == min(sheet["edge_ids"])
        at = ",".join(repr(c) for c in sheet["edge_at"])
        diced = tmp_path / f"diced_{sheet['id']}.mesh"
        hexdual("apply", grid, "-o", diced, "--op", f"dice-sheet edge@{at} 2")
        assert hexdual.json("info", diced, "--json")["hexes"] == 6 + sheet["hexes"]
    text = hexdual("dual", grid).stdout
    assert f"through edge:{dual['sheet_list'][0]['edge']} at (" in text
