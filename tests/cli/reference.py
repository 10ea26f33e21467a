"""Reference values from independent sources: closed forms for grids, the 4-cube table of bern-flips.md,
and small readers written here so that tests do not trust hexdual's own parsing."""
import numpy as np

# ../shared/docs/bern-flips.md, table "Bern et al.'s six flips": side -> (hexes, boundary quads,
# interior vertices, quads, edges, vertices).
FLIP_SIDES = {
    "30": (1, 6, 0, 6, 12, 8), "03": (7, 6, 8, 24, 32, 16),
    "20": (2, 10, 0, 11, 20, 12), "02": (6, 10, 4, 23, 32, 16),
    "10": (3, 12, 0, 15, 25, 14), "01": (5, 12, 2, 21, 31, 16),
    "21": (3, 14, 0, 16, 28, 16), "12": (5, 14, 0, 22, 32, 16),
    "11a": (4, 14, 0, 19, 30, 16), "11b": (4, 14, 0, 19, 30, 16),
    "00a": (4, 12, 1, 18, 28, 15), "00b": (4, 12, 1, 18, 28, 15),
}


def grid_counts(nx, ny, nz):
    """Closed forms for an nx x ny x nz block of hexes."""
    vertices = (nx + 1) * (ny + 1) * (nz + 1)
    edges = nx * (ny + 1) * (nz + 1) + (nx + 1) * ny * (nz + 1) + (nx + 1) * (ny + 1) * nz
    quads = nx * ny * (nz + 1) + nx * (ny + 1) * nz + (nx + 1) * ny * nz
    boundary_quads = 2 * (nx * ny + ny * nz + nz * nx)
    interior_vertices = max(nx - 1, 0) * max(ny - 1, 0) * max(nz - 1, 0)
    return dict(vertices=vertices, edges=edges, quads=quads, hexes=nx * ny * nz,
                boundary_quads=boundary_quads, interior_vertices=interior_vertices)


def grid_hexes_as_coordinates(nx, ny, nz):
    """The set of hexes of a unit-spaced grid at the origin, each as a frozenset of corner coordinates."""
    result = set()
    for k in range(nz):
        for j in range(ny):
            for i in range(nx):
                result.add(frozenset((i + a, j + b, k + c) for a in (0, 1) for b in (0, 1) for c in (0, 1)))
    return result


def hexes_as_coordinates(points, hexes):
    """Each hex as the frozenset of its corners' coordinates, rounded to 9 digits."""
    return {frozenset(tuple(round(float(x), 9) for x in points[i]) for i in hexe) for hexe in hexes}


def read_medit_by_hand(path):
    """A minimal MEDIT reader (Vertices and Hexahedra only), independent of hexdual."""
    tokens = open(path).read().split()
    points, hexes, i = [], [], 0
    while i < len(tokens):
        word = tokens[i].lower()
        if word == "vertices":
            n = int(tokens[i + 1]); i += 2
            points = [[float(tokens[i + 4 * k + c]) for c in range(3)] for k in range(n)]; i += 4 * n
        elif word == "hexahedra":
            n = int(tokens[i + 1]); i += 2
            hexes = [[int(tokens[i + 9 * k + c]) - 1 for c in range(8)] for k in range(n)]; i += 9 * n
        else:
            i += 1
    return np.array(points), np.array(hexes, dtype=int)


def assert_hexdual_reads_as_written(hexdual, written, points, hexes, tmp_path):
    """hexdual converts `written` (a file another program wrote) to MEDIT with exactly these points and hex
    corner lists, read back by hand."""
    back = tmp_path / "back.mesh"
    hexdual("convert", written, back)
    read_points, read_hexes = read_medit_by_hand(back)
    np.testing.assert_allclose(read_points, points, rtol=0, atol=1e-12)
    np.testing.assert_array_equal(read_hexes, hexes)
