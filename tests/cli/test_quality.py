"""hexdual quality and the quality part of hexdual info, checked against VTK's vtkMeshQuality (Debian's
python3-vtk9, an independent implementation of Verdict) on the shared real meshes and on random hexes, and
against values worked out by hand.

Where the two deliberately differ, the comparison says so:
- A hex whose scaled Jacobian, edge ratio, skew or taper divides by a zero length gets VERDICT_DBL_MAX (1e30)
  from VTK, which reads as "perfect" in a minimum of scaled Jacobians; hexdual reports it as degenerate (null
  in JSON). The test checks that exactly those hexes are the ones VTK gives 1e30.
- VTK 9.1's edge ratio (its bundled Verdict) takes the longest of edges 0-5 only, not of all 12 as Verdict's
  documentation defines it (the shortest is over all 12). hexdual takes all 12. The edge ratio does not depend
  on how a hex's corners are listed, so VTK is asked about each hex re-listed by a rotation of the cube that
  brings its longest edge into edges 0-5, where the two definitions agree.
  Where the length is zero only up to rounding (a squashed hex whose top face lies on its bottom face), VTK
  9.1, which first centres and scales the corners, divides by the rounding noise and returns arbitrary skew
  and taper values. The test then checks by hand (numpy) that the principal axis is shorter than
  hexdual's threshold (1e-12 times the hex's bounding-box diagonal) instead of comparing values.
- Verdict's thresholds are absolute (1e-30), hexdual's relative to the hex's size; the hexes here are of unit
  size, where the two agree.
"""
import numpy as np
import pytest

from reference import read_medit_by_hand

try:
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy
except ImportError:  # the comparison needs Debian's python3-vtk9 (CI installs it, scripts/install-deps.sh)
    vtk = None

requires_vtk = pytest.mark.skipif(vtk is None, reason="python3-vtk9 is not installed: no VTK to compare with")

MEASURES = ["scaled_jacobian", "jacobian", "edge_ratio", "skew", "taper", "shape"]
VTK_SETTER = {"scaled_jacobian": "ScaledJacobian", "jacobian": "Jacobian", "edge_ratio": "EdgeRatio",
              "skew": "Skew", "taper": "Taper", "shape": "Shape"}
VERDICT_DBL_MAX = 1e30
# Measures for which hexdual reports "degenerate" where Verdict divides by zero.
CAN_BE_DEGENERATE = {"scaled_jacobian", "edge_ratio", "skew", "taper"}

UNIT_CUBE = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0, 0, 1], [1, 0, 1], [1, 1, 1], [0, 1, 1]], float)
EDGES = [(0, 1), (1, 2), (2, 3), (3, 0), (4, 5), (5, 6), (6, 7), (7, 4), (0, 4), (1, 5), (2, 6), (3, 7)]


def close(ours, theirs):
    return abs(ours - theirs) <= 1e-9 * max(1.0, abs(theirs))


def write_separate_hexes(path, hexes):
    """A MEDIT file with each hex on its own 8 vertices; repr() keeps every coordinate exact."""
    with open(path, "w") as f:
        f.write(f"MeshVersionFormatted 2\nDimension 3\nVertices\n{8 * len(hexes)}\n")
        for corners in hexes:
            for p in corners:
                f.write(f"{p[0]!r} {p[1]!r} {p[2]!r} 0\n")
        f.write(f"Hexahedra\n{len(hexes)}\n")
        for i in range(len(hexes)):
            f.write(" ".join(str(8 * i + c + 1) for c in range(8)) + " 0\n")
        f.write("End\n")


def cube_rotations():
    """The 24 rotations of the reference cube, each as the corner list perm with new corner i = old perm[i]."""
    index = {tuple(p): i for i, p in enumerate(UNIT_CUBE.astype(int))}
    about_z = lambda p: (1 - p[1], p[0], p[2])
    about_x = lambda p: (p[0], 1 - p[2], p[1])
    found, frontier = {tuple(range(8))}, [tuple(range(8))]
    while frontier:
        perm = frontier.pop()
        for turn in (about_z, about_x):
            new = tuple(perm[index[turn(tuple(UNIT_CUBE[i].astype(int)))]] for i in range(8))
            if new not in found:
                found.add(new)
                frontier.append(new)
    assert len(found) == 24
    return sorted(found)


def longest_edge_first(hexes):
    """Each hex of an (n, 8, 3) array re-listed so that its longest edge is one of edges 0-5 (see the module
    docstring)."""
    result = hexes.copy()
    todo = np.ones(len(hexes), dtype=bool)
    for perm in cube_rotations():
        relisted = hexes[:, list(perm)]
        lengths = np.stack([np.linalg.norm(relisted[:, b] - relisted[:, a], axis=1) for a, b in EDGES], axis=1)
        fits = todo & (lengths[:, :6].max(axis=1) == lengths.max(axis=1))
        result[fits] = relisted[fits]
        todo &= ~fits
    assert not todo.any(), "no rotation brings the longest edge into edges 0-5"
    return result


def vtk_quality(hexes, measure):
    """vtkMeshQuality's value of `measure` for each hex (an (n, 8, 3) array), with double-precision points."""
    grid = vtk.vtkUnstructuredGrid()
    points = vtk.vtkPoints()
    points.SetDataTypeToDouble()
    for corners in hexes:
        for p in corners:
            points.InsertNextPoint(*p)
    grid.SetPoints(points)
    for i in range(len(hexes)):
        grid.InsertNextCell(vtk.VTK_HEXAHEDRON, 8, list(range(8 * i, 8 * i + 8)))
    quality = vtk.vtkMeshQuality()
    quality.SetInputData(grid)
    getattr(quality, "SetHexQualityMeasureTo" + VTK_SETTER[measure])()
    quality.Update()
    return vtk_to_numpy(quality.GetOutput().GetCellData().GetArray("Quality")).astype(float)


SIGNS = 2 * UNIT_CUBE - 1  # the side of each corner in each reference direction


def principal_axis_collapsed(corners):
    """By hand: some principal axis (sum over corners of side * corner / 4) is below hexdual's threshold."""
    diagonal = np.linalg.norm(corners.max(axis=0) - corners.min(axis=0))
    axes = SIGNS.T @ corners / 4.0
    return np.linalg.norm(axes, axis=1).min() <= 1e-12 * diagonal


def compare_with_vtk(hexdual_values, hexes, measure):
    """Asserts hexdual's per-hex values equal VTK's, or where hexdual says degenerate that VTK does too (see
    the module docstring)."""
    if measure == "edge_ratio":
        hexes = longest_edge_first(hexes)
    theirs = vtk_quality(hexes, measure)
    assert len(theirs) == len(hexdual_values)
    bad = []
    for i, (ours, expected) in enumerate(zip(hexdual_values, theirs)):
        if measure in CAN_BE_DEGENERATE and (ours is None or expected >= VERDICT_DBL_MAX):
            vtk_says_degenerate = expected >= VERDICT_DBL_MAX or (
                measure in ("skew", "taper") and principal_axis_collapsed(hexes[i]))
            if not (ours is None and vtk_says_degenerate):
                bad.append((i, ours, expected))
        elif ours is None or not close(ours, expected):
            bad.append((i, ours, expected))
    assert not bad, f"{measure}: {len(bad)} hexes differ from VTK, first (hex, hexdual, vtk): {bad[:5]}"


def hexdual_per_hex(hexdual, path):
    report = hexdual.json("quality", path, "--json", "--per-hex")
    return report, report["per_hex"]


def random_hexes(seed=2026):
    """Unit-size hexes of every kind: jittered cubes, random corners (mostly inverted or self-crossing),
    mirrored cubes, sheared and stretched boxes, collapsed edges, collapsed faces, flat, squashed and twisted hexes."""
    rng = np.random.default_rng(seed)
    hexes = []
    for _ in range(300):
        hexes.append(UNIT_CUBE + rng.uniform(-0.3, 0.3, (8, 3)))
    for _ in range(200):
        hexes.append(rng.uniform(0, 1, (8, 3)))
    for _ in range(100):
        hexes.append(UNIT_CUBE * [-1, 1, 1] + rng.uniform(-0.2, 0.2, (8, 3)))
    for _ in range(100):
        a = rng.uniform(-2, 2, (3, 3))
        hexes.append(UNIT_CUBE @ a.T + rng.uniform(-1, 1, 3))
    for _ in range(100):
        hexes.append(UNIT_CUBE * rng.uniform(0.01, 10, 3))
    for _ in range(100):  # one edge collapsed: a corner moved onto a neighbour
        h = UNIT_CUBE + rng.uniform(-0.2, 0.2, (8, 3))
        a, b = EDGES[rng.integers(12)]
        h[b] = h[a]
        hexes.append(h)
    for _ in range(50):  # a face collapsed onto one of its edges
        h = UNIT_CUBE + rng.uniform(-0.2, 0.2, (8, 3))
        h[5], h[6] = h[4], h[7]
        hexes.append(h)
    for _ in range(50):  # flat: all corners on the plane z = 0
        h = UNIT_CUBE + rng.uniform(-0.2, 0.2, (8, 3))
        h[:, 2] = 0.0
        hexes.append(h)
    for _ in range(50):  # squashed: the top face on the bottom face, the vertical principal axis zero
        h = UNIT_CUBE + rng.uniform(-0.2, 0.2, (8, 3))
        h[4:] = h[:4]
        hexes.append(h)
    for _ in range(50):  # twisted: the top face turned about the vertical axis
        t = rng.uniform(-np.pi, np.pi)
        h = UNIT_CUBE.copy() - [0.5, 0.5, 0]
        r = np.array([[np.cos(t), -np.sin(t), 0], [np.sin(t), np.cos(t), 0], [0, 0, 1]])
        h[4:] = h[4:] @ r.T
        hexes.append(h)
    return np.array(hexes)


@requires_vtk
@pytest.mark.parametrize("name", ["Cylinder.ovm", "beam-hex.vtk", "ellipsoid.mesh", "fichera.vtk", "rockerarm.mesh"])
def test_real_meshes_match_vtk(hexdual, shared_data, tmp_path, name):
    source = shared_data / "real" / name
    # The coordinates and corner order as hexdual read them, through hexdual's own exact MEDIT writer.
    copy = tmp_path / "copy.mesh"
    hexdual("convert", source, copy)
    points, hex_indices = read_medit_by_hand(copy)
    hexes = points[hex_indices]
    report, per_hex = hexdual_per_hex(hexdual, source)
    assert report["hexes"] == len(hexes)
    assert per_hex["hex"] == list(range(len(hexes)))
    for measure in MEASURES:
        compare_with_vtk(per_hex[measure], hexes, measure)


@requires_vtk
def test_real_mesh_summary_matches_vtk_values(hexdual, shared_data, tmp_path):
    source = shared_data / "real" / "rockerarm.mesh"
    report = hexdual.json("quality", source, "--json")
    assert hexdual.json("info", source, "--json")["quality"] == report["measures"]
    copy = tmp_path / "copy.mesh"
    hexdual("convert", source, copy)
    points, hex_indices = read_medit_by_hand(copy)
    hexes = points[hex_indices]
    # Minimum, maximum and mean of VTK's own values (no hex of this mesh is degenerate).
    for measure in ["scaled_jacobian", "jacobian", "skew", "taper", "shape"]:
        theirs = vtk_quality(hexes, measure)
        summary = report["measures"][measure]
        assert (summary["measured"], summary["degenerate"]) == (len(hexes), 0), measure
        assert close(summary["min"], theirs.min()), measure
        assert close(summary["max"], theirs.max()), measure
        assert close(summary["mean"], theirs.mean()), measure


@requires_vtk
def test_random_hexes_match_vtk(hexdual, tmp_path):
    hexes = random_hexes()
    path = tmp_path / "random.mesh"
    write_separate_hexes(path, hexes)
    report, per_hex = hexdual_per_hex(hexdual, path)
    assert report["hexes"] == len(hexes)
    for measure in MEASURES:
        compare_with_vtk(per_hex[measure], hexes, measure)
    # The random set does exercise the special cases.
    assert report["inverted"] > 100
    assert report["measures"]["scaled_jacobian"]["degenerate"] >= 150
    assert report["measures"]["skew"]["degenerate"] >= 50  # the squashed hexes
    assert report["measures"]["shape"]["degenerate"] == 0


def test_vtk_conventions_documented_above_hold():
    """What the comparison relies on about VTK 9.1 itself, checked on hexes worked out by hand."""
    if vtk is None:
        pytest.skip("python3-vtk9 is not installed: no VTK to compare with")
    collapsed = UNIT_CUBE.copy()
    collapsed[7] = collapsed[6]
    tall = UNIT_CUBE * [1, 1, 5]  # longest edges 8-11 (vertical), length 5
    assert vtk_quality(np.array([collapsed]), "scaled_jacobian")[0] == VERDICT_DBL_MAX
    assert vtk_quality(np.array([tall]), "edge_ratio")[0] == 1.0  # the vertical edges are not looked at
    assert vtk_quality(longest_edge_first(np.array([tall])), "edge_ratio")[0] == pytest.approx(5.0)


def test_unit_grid_is_perfect(hexdual, tmp_path):
    out = tmp_path / "grid.mesh"
    hexdual("generate", "grid", 3, 2, 2, "-o", out)
    report = hexdual.json("quality", out, "--json")
    assert report["hexes"] == 12
    assert report["inverted"] == 0
    expected = {"scaled_jacobian": 1.0, "jacobian": 1.0, "edge_ratio": 1.0, "skew": 0.0, "taper": 0.0, "shape": 1.0}
    for measure, value in expected.items():
        summary = report["measures"][measure]
        assert (summary["min"], summary["max"], summary["mean"]) == (value, value, value), measure
        assert summary["measured"] == 12 and summary["degenerate"] == 0
        assert sum(summary["histogram"]["counts"]) == 12
    histogram = report["measures"]["scaled_jacobian"]["histogram"]
    assert (histogram["low"], histogram["high"], len(histogram["counts"])) == (-1.0, 1.0, 20)
    assert histogram["counts"][-1] == 12


def test_hand_built_hexes_per_hex(hexdual, tmp_path):
    # A unit cube, a mirrored cube, a cube with corner 7 moved onto corner 6, a 2 x 1 x 1 box.
    collapsed = UNIT_CUBE.copy()
    collapsed[7] = collapsed[6]
    hexes = [UNIT_CUBE, UNIT_CUBE * [-1, 1, 1], collapsed, UNIT_CUBE * [2, 1, 1]]
    path = tmp_path / "hand.mesh"
    write_separate_hexes(path, hexes)
    report, per_hex = hexdual_per_hex(hexdual, path)
    assert per_hex["scaled_jacobian"] == [1.0, -1.0, None, 1.0]
    assert per_hex["jacobian"] == [1.0, -1.0, 0.0, 2.0]
    assert per_hex["edge_ratio"] == [1.0, 1.0, None, 2.0]
    assert per_hex["shape"][:3] == [1.0, 0.0, 0.0]
    # Box 2 x 1 x 1: at each corner 3 (det 2)^(2/3) / (4 + 1 + 1).
    assert per_hex["shape"][3] == pytest.approx(3 * 2 ** (2 / 3) / 6, abs=1e-15)
    assert report["inverted"] == 1
    summary = report["measures"]["scaled_jacobian"]
    assert (summary["measured"], summary["degenerate"], summary["min"], summary["max"]) == (3, 1, -1.0, 1.0)
    assert summary["mean"] == pytest.approx(1 / 3)
    assert summary["histogram"]["counts"][0] == 1 and summary["histogram"]["counts"][-1] == 2


def test_measure_option_selects(hexdual, tmp_path):
    out = tmp_path / "grid.mesh"
    hexdual("generate", "grid", 1, 1, 1, "-o", out)
    # One name per --measure, so the file may come after it.
    report = hexdual.json("quality", "--measure", "skew", out, "--json", "--measure", "shape", "--per-hex")
    assert set(report["measures"]) == {"shape", "skew"}
    assert set(report["per_hex"]) == {"hex", "skew", "shape"}
    assert report["per_hex"]["skew"] == [0.0]


def test_unknown_measure_is_a_usage_error(hexdual, tmp_path):
    out = tmp_path / "grid.mesh"
    hexdual("generate", "grid", 1, 1, 1, "-o", out)
    result = hexdual("quality", out, "--measure", "beauty", check=False)
    assert result.returncode == 2
    assert result.stderr.startswith("hexdual: ")
    assert "beauty" in result.stderr
    for measure in MEASURES:
        assert measure in result.stderr  # the valid names are listed


def test_unreadable_file_exits_2(hexdual, tmp_path):
    result = hexdual("quality", tmp_path / "absent.mesh", check=False)
    assert result.returncode == 2
    assert result.stderr.startswith("hexdual: ")


def test_text_output(hexdual, tmp_path):
    collapsed = UNIT_CUBE.copy()
    collapsed[7] = collapsed[6]
    path = tmp_path / "two.mesh"
    write_separate_hexes(path, [UNIT_CUBE, collapsed])
    text = hexdual("quality", path, "--per-hex").stdout
    lines = text.splitlines()
    assert lines[0].split() == ["hex", *MEASURES]
    assert lines[1].split()[:2] == ["0", "1"]
    assert lines[2].split()[:2] == ["1", "degenerate"]
    assert "2 hexes, 0 inverted" in text
    assert "scaled_jacobian histogram:" in text
    assert hexdual("-q", "quality", path).stdout == ""


def test_info_reports_every_measure(hexdual, tmp_path):
    out = tmp_path / "grid.mesh"
    hexdual("generate", "grid", 2, 2, 2, "--jitter", "0.15", "--seed", "3", "-o", out)
    info = hexdual.json("info", out, "--json")
    report = hexdual.json("quality", out, "--json")
    assert set(info["quality"]) == set(MEASURES)
    assert info["quality"] == report["measures"]
    assert info["quality"]["scaled_jacobian"]["min"] == info["scaled_jacobian"]["min"]
    text = hexdual("info", out).stdout
    for measure in MEASURES:
        assert measure in text
    assert "scaled_jacobian histogram:" in text
