"""hexdual apply with dice-sheet: a layer of a grid cut into several, checked with meshio and by isomorphism."""
import meshio
import numpy as np


def test_dicing_a_layer_gives_the_finer_grid(hexdual, tmp_path):
    grid = tmp_path / "grid.mesh"
    hexdual("generate", "grid", 3, 3, 3, "--label-sides", "-o", grid)
    diced = tmp_path / "diced.mesh"
    hexdual("apply", grid, "-o", diced, "--op", "dice-sheet edge@0,0,1.5 4")  # the layer 1 < z < 2, into 4
    mesh = meshio.read(diced)
    assert len(mesh.cells_dict["hexahedron"]) == 27 - 9 + 4 * 9
    assert len(mesh.points) == 64 + 3 * 16
    assert sorted(set(np.round(mesh.points[:, 2], 9))) == [0, 1, 1.25, 1.5, 1.75, 2, 3]
    # Every boundary face keeps its side's label: a 3x3x6 grid has 2 * (9 + 18 + 18) of them.
    refs = mesh.cell_data_dict["medit:ref"]["quad"]
    assert len(refs) == 90 and (refs > 0).all()
    finer = tmp_path / "finer.mesh"
    hexdual("generate", "grid", 3, 3, 6, "-o", finer)
    assert hexdual("compare", diced, finer).returncode == 0
    info = hexdual.json("info", diced, "--json")
    assert info["valid"] and info["scaled_jacobian"]["min"] == 1


def test_dicing_in_a_script_then_extracting_a_new_sheet(hexdual, tmp_path):
    grid = tmp_path / "grid.vtk"
    hexdual("generate", "grid", 2, 2, 2, "-o", grid)
    script = tmp_path / "ops.txt"
    script.write_text("# cut the x-layer 0 < x < 1 into 3, then take one of the three out\n"
                      "dice-sheet edge@0.5,0,0 3\n"
                      "extract-sheet edge@0.5,0,0  # the middle piece of the edge that was cut\n")
    out = tmp_path / "out.vtk"
    hexdual("apply", grid, "-o", out, "--script", script)
    assert len(meshio.read(out).cells_dict["hexahedron"]) == 8 + 2 * 4 - 4
    back = tmp_path / "back.vtk"
    hexdual("generate", "grid", 3, 2, 2, "-o", back)
    assert hexdual("compare", out, back).returncode == 0


def test_a_bad_dice_call_names_the_problem_and_writes_nothing(hexdual, tmp_path):
    grid = tmp_path / "grid.mesh"
    hexdual("generate", "grid", 2, 2, 2, "-o", grid)
    out = tmp_path / "out.mesh"
    result = hexdual("apply", grid, "-o", out, "--op", "dice-sheet edge@0.5,0,0", check=False)
    assert result.returncode == 2 and "a number of sheets" in result.stderr
    result = hexdual("apply", grid, "-o", out, "--op", "dice-sheet edge@0.5,0,0 1", check=False)
    assert result.returncode == 1 and "parts-in-range" in result.stderr
    result = hexdual("apply", grid, "-o", out, "--op", "dice-sheet edge:999 2", check=False)
    assert result.returncode == 1 and "does not exist" in result.stderr
    assert not out.exists()


def test_graded_dicing_of_a_boundary_layer(hexdual, tmp_path):
    # The layer at the wall z = 0 into sheets 1 : 2 : 4 thick, the thinnest at the wall.
    grid = tmp_path / "grid.mesh"
    hexdual("generate", "grid", 2, 2, 2, "-o", grid)
    out = tmp_path / "graded.mesh"
    hexdual("apply", grid, "-o", out, "--op", "dice-sheet edge@0,0,0.5 1,2,4 from=vertex@0,0,0")
    heights = sorted(set(np.round(meshio.read(out).points[:, 2], 9)))
    assert heights == [0, round(1 / 7, 9), round(3 / 7, 9), 1, 2]
    result = hexdual("apply", grid, "-o", out, "--op", "dice-sheet edge@0,0,0.5 1,2,4", check=False)
    assert result.returncode == 2 and "from=VERTEX" in result.stderr


def test_curved_dicing_puts_the_new_rim_vertices_on_the_circles(hexdual, tmp_path):
    # 16 hexes around between the cylinders r = 1 and 1.5, written by meshio; the sheet of the edges around
    # between angles 0 and 2 pi / 16 (the edge at (1, 0.1, 0) names it) cuts the 4 rims.
    n = 16
    angles = 2 * np.pi * np.arange(n) / n
    points = np.array([(r * np.cos(a), r * np.sin(a), z) for z in (0, 0.5) for r in (1.0, 1.5) for a in angles])
    p = lambda i, r, z: i % n + n * (r + 2 * z)
    hexes = [[p(i, 0, 0), p(i, 1, 0), p(i + 1, 1, 0), p(i + 1, 0, 0), p(i, 0, 1), p(i, 1, 1), p(i + 1, 1, 1),
              p(i + 1, 0, 1)] for i in range(n)]
    ring = tmp_path / "ring.vtk"
    meshio.write(ring, meshio.Mesh(points, [("hexahedron", np.array(hexes))]), binary=False)

    def off_the_cylinders(path):
        r = np.hypot(*meshio.read(path).points[:, :2].T)
        return np.max(np.minimum(abs(r - 1.0), abs(r - 1.5)))
    for call, off in [("2", lambda d: d > 0.02), ("2 curved", lambda d: d < 1e-3), ("1,1 curved=40", lambda d: d < 1e-3)]:
        out = tmp_path / "diced.vtk"
        hexdual("apply", ring, "-o", out, "--op", "dice-sheet edge@1,0.1,0 " + call)
        assert len(meshio.read(out).cells_dict["hexahedron"]) == n + 1
        assert off(off_the_cylinders(out)), call
        assert hexdual.json("info", out, "--json")["valid"]
    result = hexdual("apply", ring, "-o", tmp_path / "bad.vtk", "--op", "dice-sheet edge@1,0.1,0 2 curved=180",
                     check=False)
    assert result.returncode == 1 and "feature-angle-in-range" in result.stderr
    assert not (tmp_path / "bad.vtk").exists()
