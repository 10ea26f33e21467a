"""The paper's first composition through hexdual's Python module: an atomic pillow on the top face of one
hex, then a face shrink of the face the original hex shares with the pillow, gives the 7-hex pillow, the
(0,3) side of Bern et al.'s (3,0)-(0,3) flip. Checks the result against that side built from the 4-cube,
smooths it valid for analysis, prints its quality and, given a file name, writes it. Exits 0 when every
check holds.

    PYTHONPATH=build/python python3 examples/pillow_then_shrink.py [OUT]
"""
import sys

import hexdual


def main(argv):
    mesh = hexdual.grid(1, 1, 1)  # one unit cube
    sheets_before = mesh.dual().num_sheets
    # After the pillow two quads lie on the top face's vertices; a point names the one on which a face
    # shrink applies (between the cube and the pillow).
    mesh.atomic_pillow("quad@0.5,0.5,1")
    sheets_after_pillow = mesh.dual().num_sheets
    mesh.face_shrink("quad@0.5,0.5,1")
    same_as_side = hexdual.isomorphic(mesh, hexdual.flip_side("03"))

    # Unsmoothed, the shrunk hexes are flat; smoothing the interior (the boundary fixed) makes them valid.
    result = mesh.smooth()
    report = mesh.validate()
    print(f"sheets: {sheets_before}, after the pillow {sheets_after_pillow}, after the face shrink "
          f"{mesh.dual().num_sheets}")
    print(f"hexes: {mesh.num_hexes}; the (0,3) side of the 4-cube: {'yes' if same_as_side else 'no'}")
    print(f"smoothed: invalid hexes {result['before']['invalid_hexes']} -> {result['after']['invalid_hexes']}, "
          f"smallest scaled Jacobian {result['before']['min_scaled_jacobian']:.3f} -> "
          f"{result['after']['min_scaled_jacobian']:.3f}; valid: {'yes' if report.valid else 'no'}")
    print("history:", "; ".join(mesh.history))
    if len(argv) > 1:
        mesh.write(argv[1])
    return 0 if same_as_side and sheets_after_pillow == sheets_before + 1 and report.valid else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
