"""hexdual refine: every hex into K^3, checked with meshio and against the finer grid."""
import meshio
import numpy as np


def test_refine_gives_the_finer_grid_with_its_labels(hexdual, tmp_path):
    grid = tmp_path / "grid.mesh"
    hexdual("generate", "grid", 2, 2, 1, "--label-sides", "-o", grid)
    fine = tmp_path / "fine.mesh"
    result = hexdual("refine", grid, "-o", fine, "--parts", 3)
    assert "refined 4 hexes into 108 hexes" in result.stdout
    mesh = meshio.read(fine)
    assert len(mesh.cells_dict["hexahedron"]) == 4 * 27 and len(mesh.points) == 7 * 7 * 4
    assert sorted(set(np.round(mesh.points[:, 2], 9))) == [0, round(1 / 3, 9), round(2 / 3, 9), 1]
    refs = mesh.cell_data_dict["medit:ref"]["quad"]  # every boundary face of the 6x6x3 grid, labelled
    assert len(refs) == 2 * (36 + 18 + 18) and (refs > 0).all()
    finer = tmp_path / "finer.mesh"
    hexdual("generate", "grid", 6, 6, 3, "-o", finer)
    assert hexdual("compare", fine, finer).returncode == 0


def test_refine_refuses_a_bad_count_and_writes_nothing(hexdual, tmp_path):
    grid = tmp_path / "grid.mesh"
    hexdual("generate", "grid", 1, 1, 1, "-o", grid)
    out = tmp_path / "out.mesh"
    result = hexdual("refine", grid, "-o", out, "--parts", 11, check=False)
    assert result.returncode == 2 and "--parts" in result.stderr  # the command line is wrong
    assert not out.exists()


def annulus_points_and_hexes(n):
    """A ring of n hexes between the cylinders r = 1 and r = 1.5, from z = 0 to 0.5."""
    points = []
    for z in range(2):
        for r in range(2):
            for i in range(n):
                angle = 2 * np.pi * i / n
                points.append(((1 + 0.5 * r) * np.cos(angle), (1 + 0.5 * r) * np.sin(angle), 0.5 * z))
    index = lambda i, r, z: i % n + n * (r + 2 * z)
    hexes = [[index(i, 0, 0), index(i, 1, 0), index(i + 1, 1, 0), index(i + 1, 0, 0),
              index(i, 0, 1), index(i, 1, 1), index(i + 1, 1, 1), index(i + 1, 0, 1)] for i in range(n)]
    return np.array(points), np.array(hexes)


def test_curved_refinement_puts_new_boundary_vertices_on_the_curved_surface(hexdual, tmp_path):
    # The ring written by meshio, refined by hexdual, read back by meshio: with --curved, every vertex
    # that is not a hex centre is on a cylinder or a cap to within 1e-3 (the straight refinement cuts the
    # outer cylinder's chords, 1.5 (1 - cos(pi / 16)) = 0.029 deep); the caps stay flat.
    points, hexes = annulus_points_and_hexes(16)
    ring = tmp_path / "ring.vtk"
    meshio.write(ring, meshio.Mesh(points, [("hexahedron", hexes)]))

    def distance_off_the_ring(path):
        p = meshio.read(path).points
        r, z = np.hypot(p[:, 0], p[:, 1]), p[:, 2]
        on_surface = ~((abs(r - 1.25) < 0.1) & (abs(z - 0.25) < 0.1))
        off = np.minimum(np.minimum(abs(r - 1), abs(r - 1.5)), np.minimum(abs(z), abs(z - 0.5)))
        return off[on_surface].max(), sorted(set(np.round(z, 9)))

    straight, curved = tmp_path / "straight.vtk", tmp_path / "curved.vtk"
    hexdual("refine", ring, "-o", straight)
    result = hexdual("refine", ring, "-o", curved, "--curved")
    assert "refined 16 hexes into 128 hexes" in result.stdout and "invalid" not in result.stderr
    off_straight, _ = distance_off_the_ring(straight)
    off_curved, heights = distance_off_the_ring(curved)
    assert off_straight > 0.02 and off_curved < 1e-3
    assert heights == [0, 0.25, 0.5]
    # Creases at 10 degrees: the cylinders' edges (22.5 degrees apart) are creases now, and each vertex
    # has 3 or more of them (a corner), so the edges stay straight.
    flat = tmp_path / "flat.vtk"
    hexdual("refine", ring, "-o", flat, "--curved", "--feature-angle", 10)
    assert distance_off_the_ring(flat)[0] > 0.02
    bad = hexdual("refine", ring, "-o", tmp_path / "bad.vtk", "--curved", "--feature-angle", 200, check=False)
    assert bad.returncode == 2 and "--feature-angle" in bad.stderr


def test_refine_runs_as_an_operation_of_apply_after_others(hexdual, tmp_path):
    # "refine K" in a script is the refine command: the same mesh, and the same as refining after the pillow.
    grid = tmp_path / "grid.mesh"
    hexdual("generate", "grid", 2, 1, 1, "--label-sides", "-o", grid)
    by_command, by_op = tmp_path / "command.mesh", tmp_path / "op.mesh"
    hexdual("refine", grid, "-o", by_command, "--parts", 2)
    result = hexdual("apply", grid, "-o", by_op, "--op", "refine 2")
    assert "refine 2 (+16 -2 hexes" in result.stdout
    assert by_op.read_bytes() == by_command.read_bytes()
    pillowed, script = tmp_path / "pillowed.ovm", tmp_path / "script.txt"
    script.write_text("ap quad@0,0.5,0.5  # a pillow on the x = 0 side\nrefine 2 curved\n")
    both = tmp_path / "both.ovm"
    hexdual("apply", grid, "-o", pillowed, "--op", "ap quad@0,0.5,0.5")
    then = tmp_path / "then.ovm"
    hexdual("refine", pillowed, "-o", then, "--parts", 2, "--curved")
    hexdual("apply", grid, "-o", both, "--script", script)
    assert both.read_bytes() == then.read_bytes()
    refused = hexdual("apply", grid, "-o", tmp_path / "no.mesh", "--op", "refine 11", check=False)
    assert refused.returncode == 1 and "parts-in-range" in refused.stderr and not (tmp_path / "no.mesh").exists()
