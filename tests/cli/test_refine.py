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
