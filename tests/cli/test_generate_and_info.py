"""hexdual generate and info, checked against closed forms and the 4-cube table."""
import pytest

from reference import FLIP_SIDES, grid_counts, grid_hexes_as_coordinates, hexes_as_coordinates, read_medit_by_hand


@pytest.mark.parametrize("size", [(1, 1, 1), (3, 2, 1), (4, 4, 4)])
def test_grid_info_matches_closed_forms(hexdual, tmp_path, size):
    out = tmp_path / "grid.mesh"
    hexdual("generate", "grid", *size, "-o", out)
    info = hexdual.json("info", out, "--json")
    for key, value in grid_counts(*size).items():
        assert info[key] == value, key
    assert info["components"] == 1
    assert info["euler_characteristic"] == 1  # a ball
    assert info["parity"] == ("even" if (size[0] * size[1] * size[2]) % 2 == 0 else "odd")
    assert info["valid"] is True
    assert info["findings"] == []
    assert info["scaled_jacobian"]["min"] == pytest.approx(1.0)
    assert info["scaled_jacobian"]["mean"] == pytest.approx(1.0)


def test_grid_file_has_the_grid_hexes(hexdual, tmp_path):
    out = tmp_path / "grid.mesh"
    hexdual("generate", "grid", 3, 2, 2, "-o", out)
    points, hexes = read_medit_by_hand(out)
    assert hexes_as_coordinates(points, hexes) == grid_hexes_as_coordinates(3, 2, 2)


@pytest.mark.parametrize("side", sorted(FLIP_SIDES))
def test_flip_sides_match_the_4cube_table(hexdual, tmp_path, side):
    hexes, boundary_quads, interior_vertices, quads, edges, vertices = FLIP_SIDES[side]
    out = tmp_path / f"side_{side}.mesh"
    hexdual("generate", "flip", side, "-o", out)
    info = hexdual.json("info", out, "--json")
    assert (info["hexes"], info["boundary_quads"], info["interior_vertices"]) == (hexes, boundary_quads, interior_vertices)
    assert (info["quads"], info["edges"], info["vertices"]) == (quads, edges, vertices)
    assert info["valid"] is True
    assert info["components"] == 1
    assert info["parity"] == ("even" if hexes % 2 == 0 else "odd")


def test_unknown_flip_name_is_a_usage_error(hexdual, tmp_path):
    result = hexdual("generate", "flip", "42", "-o", tmp_path / "x.mesh", check=False)
    assert result.returncode == 2
    assert result.stderr.startswith("hexdual: ")
    assert "30" in result.stderr  # the valid names are listed
    assert not (tmp_path / "x.mesh").exists()


def test_bad_grid_size_is_a_usage_error(hexdual, tmp_path):
    result = hexdual("generate", "grid", 0, 2, 2, "-o", tmp_path / "x.mesh", check=False)
    assert result.returncode == 2
    assert not (tmp_path / "x.mesh").exists()


@pytest.mark.parametrize("jitter", ["0.4", "-0.1", "nan", "0.17"])
def test_a_jitter_out_of_range_is_a_usage_error_naming_the_flag(hexdual, tmp_path, jitter):
    result = hexdual("generate", "grid", 2, 2, 2, "--jitter", jitter, "-o", tmp_path / "x.mesh", check=False)
    assert result.returncode == 2
    assert result.stderr.startswith(f"hexdual: --jitter: {jitter} is not in [0, 1/6)"), result.stderr
    assert not (tmp_path / "x.mesh").exists()


@pytest.mark.parametrize("sizes", [(0, 2, 2), (2, -3, 2), (2, 2, 0)])
def test_a_grid_without_hexes_along_an_axis_is_refused_by_the_argument(hexdual, tmp_path, sizes):
    """The message names the argument, not the library function behind it (review: 'make_grid: nx = 0')."""
    out = tmp_path / "x.mesh"
    result = hexdual("generate", "grid", *sizes, "-o", out, check=False)
    axis = "NX NY NZ".split()[[n < 1 for n in sizes].index(True)]
    assert result.returncode == 2 and result.stderr.startswith(f"hexdual: {axis}: "), result.stderr
    assert "make_grid" not in result.stderr and not out.exists()


def test_info_text_output_names_the_counts(hexdual, tmp_path):
    out = tmp_path / "grid.mesh"
    hexdual("generate", "grid", 2, 2, 2, "-o", out)
    text = hexdual("info", out).stdout
    # Closed forms for n = 2: (n+1)^3 vertices, 3 n (n+1)^2 edges, 3 n^2 (n+1) quads, n^3 hexes, 6 n^2 on
    # the boundary, (n-1)^3 inside; V - E + F - H = 1.
    assert "vertices 27  edges 54  quads 36  hexes 8" in text, text
    assert "boundary quads 24  interior vertices 1" in text, text
    assert "euler characteristic 1  parity even" in text, text
    assert text.rstrip().endswith("valid yes"), text


def test_info_has_no_scaled_jacobian_figures_when_no_hex_can_be_measured(hexdual, tmp_path):
    """One hex with a collapsed edge: its scaled Jacobian is undefined (degenerate), so the summary has no
    minimum or mean (null, '-'), not 0 (review)."""
    import meshio
    import numpy as np
    points = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0, 0, 1], [1, 0, 1], [1, 1, 1], [0, 1, 1]], float)
    points[1] = points[0]  # edge 0-1 collapsed
    path = tmp_path / "degenerate.vtk"
    meshio.write(path, meshio.Mesh(points, [("hexahedron", np.array([list(range(8))]))]))
    info = hexdual.json("info", path, "--json")
    assert info["scaled_jacobian"]["min"] is None and info["scaled_jacobian"]["mean"] is None
    assert info["scaled_jacobian"]["degenerate"] == 1
    text = hexdual("info", path, check=False).stdout
    assert "scaled jacobian min -  mean -" in text
    cube = tmp_path / "cube.mesh"
    hexdual("generate", "grid", 1, 1, 1, "-o", cube)
    assert hexdual.json("info", cube, "--json")["scaled_jacobian"]["min"] == 1.0
