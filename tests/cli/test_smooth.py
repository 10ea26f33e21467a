"""hexdual smooth and apply --smooth: the targets measured by a scaled Jacobian written here from Verdict's
definition (not hexdual's), on files read back by meshio."""
import meshio
import numpy as np
import pytest

# Corner c's three neighbours along the hex's edges, right-handed in a positively oriented VTK hex.
CORNER_NEIGHBOURS = [(1, 3, 4), (2, 0, 5), (3, 1, 6), (0, 2, 7), (7, 5, 0), (4, 6, 1), (5, 7, 2), (6, 4, 3)]


def scaled_jacobian(p):
    """Verdict's hex scaled Jacobian: the smallest normalised determinant over the 8 corners and the centre."""
    frames = [[p[n] - p[c] for n in CORNER_NEIGHBOURS[c]] for c in range(8)]
    frames.append([(p[1] + p[2] + p[6] + p[5]) - (p[0] + p[3] + p[7] + p[4]),
                   (p[3] + p[2] + p[6] + p[7]) - (p[0] + p[1] + p[5] + p[4]),
                   (p[4] + p[5] + p[6] + p[7]) - (p[0] + p[1] + p[2] + p[3])])
    values = []
    for a, b, c in frames:
        lengths = np.linalg.norm(a) * np.linalg.norm(b) * np.linalg.norm(c)
        values.append(np.dot(a, np.cross(b, c)) / lengths if lengths > 0 else 0.0)
    return min(values)


def mesh_scaled_jacobians(path):
    mesh = meshio.read(path)
    hexes = np.concatenate([block.data for block in mesh.cells if block.type == "hexahedron"])
    return [scaled_jacobian(mesh.points[h]) for h in hexes]


def test_face_shrink_in_a_grid_then_smooth_reaches_the_target(hexdual, tmp_path):
    grid = tmp_path / "grid.mesh"
    hexdual("generate", "grid", 10, 10, 10, "-o", grid)
    out = tmp_path / "out.mesh"
    result = hexdual("apply", grid, "-o", out, "--op", "fs quad@5,4.5,4.5", "--smooth")
    assert "smoothed" in result.stdout
    values = mesh_scaled_jacobians(out)
    assert len(values) == 1004
    assert min(values) >= 0.3


def test_without_smooth_the_face_shrink_leaves_flat_ring_hexes(hexdual, tmp_path):
    grid = tmp_path / "grid.mesh"
    hexdual("generate", "grid", 4, 4, 4, "-o", grid)
    out = tmp_path / "out.mesh"
    hexdual("apply", grid, "-o", out, "--op", "fs quad@2,1.5,1.5")
    assert min(mesh_scaled_jacobians(out)) <= 1e-12


def test_the_seven_hex_pillow_reaches_point_five(hexdual, tmp_path):
    cube = tmp_path / "cube.mesh"
    hexdual("generate", "grid", 1, 1, 1, "-o", cube)
    out = tmp_path / "pillow.mesh"
    hexdual("apply", cube, "-o", out, "--op", "ap quad@0.5,0.5,1", "--op", "fs quad@0.5,0.5,1", "--smooth")
    values = mesh_scaled_jacobians(out)
    assert len(values) == 7
    assert min(values) >= 0.5


def test_smooth_unfolds_a_folded_grid_and_reports_before_and_after(hexdual, tmp_path):
    grid = tmp_path / "grid.vtk"
    hexdual("generate", "grid", 3, 3, 3, "-o", grid)
    mesh = meshio.read(grid)
    folded = int(np.argmin(np.linalg.norm(mesh.points - [1, 1, 1], axis=1)))
    mesh.points[folded] = [2.4, 2.3, 2.5]
    bad = tmp_path / "folded.vtk"
    meshio.write(bad, mesh, binary=False)
    before = mesh_scaled_jacobians(bad)
    out = tmp_path / "out.vtk"
    report = hexdual.json("smooth", bad, "-o", out, "--all", "--json")
    after = mesh_scaled_jacobians(out)
    assert report["outcome"] == "smoothed"
    assert report["before"]["invalid_hexes"] == sum(v <= 0 for v in before) > 0
    assert report["after"]["invalid_hexes"] == sum(v <= 0 for v in after) == 0
    assert report["before"]["min_scaled_jacobian"] == pytest.approx(min(before), abs=1e-9)
    assert report["after"]["min_scaled_jacobian"] == pytest.approx(min(after), abs=1e-9)
    assert min(after) > 0.95  # the unit grid (all cubes) is the optimum
    assert report["passes"] == 1


def test_more_passes_stop_when_a_pass_cannot_improve(hexdual, tmp_path):
    # A face shrink whose quad has an edge on the boundary plane z = 0 (tests/ops/smooth_targets_test.cpp):
    # with the boundary fixed, 3 ring hexes stay exactly flat whatever moves. The first pass makes the rest
    # valid (fewer invalid hexes), so a second runs; it cannot unflatten those 3 nor raise the minimum (0),
    # so it is the last.
    grid = tmp_path / "grid.mesh"
    hexdual("generate", "grid", 10, 10, 10, "-o", grid)
    shrunk = tmp_path / "shrunk.mesh"
    hexdual("apply", grid, "-o", shrunk, "--op", "fs quad@5,4.5,0.5")
    before = mesh_scaled_jacobians(shrunk)
    once = tmp_path / "once.mesh"
    one = hexdual.json("smooth", shrunk, "-o", once, "--region", "hex@4.5,4.5,0.5", "--json")
    more = tmp_path / "more.mesh"
    four = hexdual.json("smooth", shrunk, "-o", more, "--region", "hex@4.5,4.5,0.5", "--passes", "4", "--json")
    flat_before = sum(v <= 0 for v in before)
    flat_once, flat_more = sum(v <= 0 for v in mesh_scaled_jacobians(once)), sum(v <= 0 for v in mesh_scaled_jacobians(more))
    assert flat_before > flat_once == flat_more == 3
    assert one["passes"] == 1
    assert four["passes"] == 2


def test_more_passes_stop_once_the_region_reaches_the_target(hexdual, tmp_path):
    # The folded grid above smooths back to nearly cubes (> 0.95 >= 0.3) in one pass: --passes 4 runs one.
    grid = tmp_path / "grid.vtk"
    hexdual("generate", "grid", 3, 3, 3, "-o", grid)
    mesh = meshio.read(grid)
    mesh.points[int(np.argmin(np.linalg.norm(mesh.points - [1, 1, 1], axis=1)))] = [2.4, 2.3, 2.5]
    bad = tmp_path / "folded.vtk"
    meshio.write(bad, mesh, binary=False)
    out = tmp_path / "out.vtk"
    report = hexdual.json("smooth", bad, "-o", out, "--all", "--passes", "4", "--json")
    assert report["passes"] == 1
    assert min(mesh_scaled_jacobians(out)) > 0.95


def test_a_region_by_id_and_by_point_moves_only_its_interior(hexdual, tmp_path):
    grid = tmp_path / "grid.vtk"
    hexdual("generate", "grid", 6, 6, 6, "-o", grid, "--jitter", "0.15", "--seed", "3")
    out = tmp_path / "out.vtk"
    report = hexdual.json("smooth", grid, "-o", out, "--region", "hex:0,hex@3.5,3.5,3.5", "--rings", "1", "--json")
    assert report["region_hexes"] == 8 + 27
    assert report["movable_vertices"] == 1 + 8
    moved = np.linalg.norm(meshio.read(out).points - meshio.read(grid).points, axis=1) > 0
    assert 0 < moved.sum() <= 9


@pytest.mark.parametrize("args", [
    ["--region", "quad:1"], ["--region", "hex:x"], ["--region", "hex:1", "--all"],
    ["--rings", "-1"], ["--passes", "0"], ["--passes", "x"],
    ["--shape-weight", "0"], ["--shape-weight", "nan"], ["--shape-weight", "inf"], ["--shape-weight", "x"],
])
def test_bad_smoothing_arguments_are_usage_errors(hexdual, tmp_path, args):
    # (a hex id the mesh lacks is a failed selection, exit 1 as in apply and flip: test_validate_and_errors.py)
    grid = tmp_path / "grid.mesh"
    hexdual("generate", "grid", 2, 2, 2, "-o", grid)
    out = tmp_path / "out.mesh"
    result = hexdual("smooth", grid, "-o", out, *args, check=False)
    assert result.returncode == 2, result.stderr
    assert result.stderr.startswith("hexdual: ") or "--" in result.stderr
    assert len(result.stderr) < 300, result.stderr  # no range printed as 300 digits
    assert not out.exists()


def test_flip_then_smooth_in_a_grid_reaches_the_target(hexdual, tmp_path):
    grid = tmp_path / "g.mesh"
    hexdual("generate", "grid", 10, 10, 10, "-o", grid)
    out = tmp_path / "f.mesh"
    result = hexdual("flip", grid, "--from", "20", "--at", "hex@5.5,5.5,5.5", "--at", "hex@6.5,5.5,5.5", "--smooth",
                     "-o", out)
    assert "smoothed" in result.stdout
    values = mesh_scaled_jacobians(out)
    assert len(values) == 1000 + 4
    assert min(values) >= 0.3


def test_a_higher_shape_weight_stretches_less(hexdual, tmp_path):
    # A face shrink deep in a grid, smoothed with the default weight and with 30: both valid; 30 gives a
    # lower largest edge ratio (docs/smoothing.md: 8.35 against 4.65) and a lower, still good, worst scaled
    # Jacobian. The report's edge ratios are checked against hexdual quality's.
    grid, shrunk = tmp_path / "g.mesh", tmp_path / "fs.mesh"
    hexdual("generate", "grid", 10, 10, 10, "-o", grid)
    hexdual("apply", grid, "-o", shrunk, "--op", "fs quad@5,4.5,4.5")
    reports = {}
    for weight in ("3", "30"):
        out = tmp_path / f"w{weight}.mesh"
        reports[weight] = hexdual.json("smooth", shrunk, "-o", out, "--region", "hex@5,4.5,4.5",
                                       "--shape-weight", weight, "--json")
        quality = hexdual.json("quality", out, "--json")
        assert reports[weight]["after"]["invalid_hexes"] == 0
        assert abs(reports[weight]["after"]["max_edge_ratio"] - quality["measures"]["edge_ratio"]["max"]) < 1e-9
    assert reports["30"]["after"]["max_edge_ratio"] < 0.7 * reports["3"]["after"]["max_edge_ratio"]
    assert 0.5 < reports["30"]["after"]["min_scaled_jacobian"] < reports["3"]["after"]["min_scaled_jacobian"]
    assert hexdual("smooth", shrunk, "-o", tmp_path / "x.mesh", "--shape-weight", "0", check=False).returncode == 2


HEX_EDGES = [(0, 1), (1, 2), (2, 3), (3, 0), (4, 5), (5, 6), (6, 7), (7, 4), (0, 4), (1, 5), (2, 6), (3, 7)]


def max_edge_ratio_of_valid_hexes(path):
    """The largest longest-over-shortest edge of the hexes with a positive scaled Jacobian, by hand."""
    mesh = meshio.read(path)
    hexes = np.concatenate([block.data for block in mesh.cells if block.type == "hexahedron"])
    worst = 1.0
    for h in hexes:
        p = mesh.points[h]
        if scaled_jacobian(p) <= 0:
            continue
        lengths = [np.linalg.norm(p[a] - p[b]) for a, b in HEX_EDGES]
        worst = max(worst, max(lengths) / min(lengths))
    return worst


def test_smoothing_that_would_collapse_an_edge_keeps_the_input(hexdual, shared_data, tmp_path):
    # On the rockerarm, this face shrink's best untangling shortens an edge 10^4-fold (scaled Jacobian does
    # not see size): the result is refused and the input geometry kept, and the written mesh has no such hex.
    out = tmp_path / "r.mesh"
    result = hexdual("apply", shared_data / "real" / "rockerarm.mesh", "-o", out,
                     "--op", "fs quad@9.00238928,8.00862334,22.8115103", "--smooth")
    assert "kept_input" in result.stdout, result.stdout
    assert max_edge_ratio_of_valid_hexes(out) < 100


def test_a_face_shrink_at_a_concave_boundary_edge_needs_the_boundary_to_slide(hexdual, shared_data, tmp_path):
    """The quad's edge on the rockerarm's boundary leaves a ring hex with two boundary faces meeting at it,
    folded where the boundary is concave: stuck with the boundary fixed, and the report says what helps;
    sliding makes every hex valid (docs/smoothing.md, "Face shrinks at the boundary")."""
    source = shared_data / "real" / "rockerarm.mesh"
    shrink = "fs quad@-4.497554168876454,-5.304540872523262,-23.337122632270457"
    fixed = tmp_path / "fixed.mesh"
    result = hexdual("apply", source, "-o", fixed, "--op", shrink, "--smooth")
    assert "1 hex cannot become valid with these vertices fixed" in result.stdout, result.stdout
    assert "--slide-boundary lets boundary vertices move along the boundary" in result.stdout
    assert sum(sj <= 0 for sj in mesh_scaled_jacobians(fixed)) == 1
    slid = tmp_path / "slid.mesh"
    result = hexdual("apply", source, "-o", slid, "--op", shrink, "--smooth", "--slide-boundary")
    assert "cannot become valid" not in result.stdout, result.stdout
    assert min(mesh_scaled_jacobians(slid)) > 0


def test_raising_the_worst_scaled_jacobian_does_not_collapse_edges(hexdual, shared_data, tmp_path):
    # A face shrink on the Cylinder: step 1 leaves every hex valid at a large eps, where the size term has no
    # barrier, and step 2's first result reaches 0.39 with two vertices 2e-5 apart (edge ratio 1.65e4). It
    # is refused (a hex past --max-stretch, default 3, times its edge ratio after step 1) and redone holding
    # sizes. Edge ratios by hand from the files; --max-stretch inf lets the first result stand.
    placed, out, loose = tmp_path / "fs.vtk", tmp_path / "out.vtk", tmp_path / "loose.vtk"
    op = "fs quad@4.8257775,1.5035625,0.91987275"
    cylinder = shared_data / "real" / "Cylinder.ovm"
    hexdual("apply", cylinder, "-o", placed, "--op", op)
    result = hexdual("apply", cylinder, "-o", out, "--op", op, "--smooth")
    assert "past 3 times its untangled edge ratio: redone holding sizes\n" in result.stdout, result.stdout
    assert min(mesh_scaled_jacobians(out)) > 0.25
    assert max_edge_ratio_of_valid_hexes(out) <= 3 * max_edge_ratio_of_valid_hexes(placed)
    report = hexdual.json("smooth", placed, "-o", tmp_path / "again.vtk", "--region", "hex@4.8,1.5,0.9", "--json")
    assert report["step_two_stretch"] == "redone"
    report = hexdual.json("smooth", placed, "-o", loose, "--region", "hex@4.8,1.5,0.9", "--json",
                          "--max-stretch", "inf")
    assert report["step_two_stretch"] == "within_limit"
    assert report["after"]["invalid_hexes"] == 0
    assert max_edge_ratio_of_valid_hexes(loose) > 100 * max_edge_ratio_of_valid_hexes(placed)


@pytest.mark.parametrize("value", ["0.5", "0.999", "nan", "-inf", "x"])
def test_max_stretch_below_one_is_refused_naming_the_option(hexdual, tmp_path, value):
    grid, out = tmp_path / "grid.mesh", tmp_path / "out.mesh"
    hexdual("generate", "grid", 2, 2, 2, "-o", grid)
    result = hexdual("smooth", grid, "-o", out, "--max-stretch", value, check=False)
    assert result.returncode == 2
    assert "--max-stretch" in result.stderr and ("at least 1" in result.stderr or "not a number" in result.stderr)
    assert not out.exists()


def test_max_stretch_one_and_infinity_are_accepted(hexdual, tmp_path):
    grid = tmp_path / "grid.mesh"
    hexdual("generate", "grid", 4, 4, 4, "-o", grid)
    for value in ("1", "inf"):
        out = tmp_path / f"out_{value}.mesh"
        report = hexdual.json("smooth", grid, "-o", out, "--max-stretch", value, "--json")
        assert report["step_two_stretch"] in ("within_limit", "redone", "refused")
        assert out.exists()


def test_a_hex_listed_inside_out_is_refused_not_smoothed_over_its_neighbours(hexdual, tmp_path):
    """A hex whose corners a bad conversion listed top first: untangling it would make every Jacobian positive
    with the hex turned inside out in space, over its neighbours (review). smooth refuses, exit 1, no output;
    validate names the pair."""
    n = 4
    index = lambda i, j, k: i + (n + 1) * (j + (n + 1) * k)
    points = np.array([[i, j, k] for k in range(n + 1) for j in range(n + 1) for i in range(n + 1)], dtype=float)
    hexes = np.array([[index(i, j, k), index(i + 1, j, k), index(i + 1, j + 1, k), index(i, j + 1, k),
                       index(i, j, k + 1), index(i + 1, j, k + 1), index(i + 1, j + 1, k + 1), index(i, j + 1, k + 1)]
                      for k in range(n) for j in range(n) for i in range(n)])
    centre = 1 + n * (1 + n * 1)
    hexes[centre] = np.concatenate([hexes[centre][4:], hexes[centre][:4]])
    source = tmp_path / "inside_out.vtk"
    meshio.write(source, meshio.Mesh(points, [("hexahedron", hexes)]))
    for args in (["smooth", source, "-o", tmp_path / "out.vtk"], ["smooth", source, "-o", tmp_path / "out.vtk", "--all"],
                 ["smooth", source, "-o", tmp_path / "out.vtk", "--region", f"hex:{centre}"]):
        result = hexdual(*args, check=False)
        assert result.returncode == 1, result.stderr
        assert f"hex {centre}" in result.stderr and "inside out" in result.stderr
        assert not (tmp_path / "out.vtk").exists()
    report = hexdual("validate", source, check=False)
    assert report.returncode == 1 and "inconsistent-orientation" in report.stdout + report.stderr
