"""Run by build_example_against_install.cmake with PYTHONPATH set to the installed package's folder: the
module imports from there, and composes the paper's pillow (AP, then FS on the face an AP hex shares with the
old hex) into the 7-hex side of the 4-cube. Prints the module's file and version."""
import hexdual

mesh = hexdual.flip_side("30")
pillow = mesh.atomic_pillow(int(mesh.boundary_quads()[0]))
shared = [q for q in mesh.hex_quads(pillow.created_hexes[0])
          if len(mesh.quad_hexes(q)) == 2 and set(mesh.quad_hexes(q)) - set(pillow.created_hexes)]
mesh.face_shrink(shared[0])
assert hexdual.isomorphic(mesh, hexdual.flip_side("03")), "AP then FS is not the 7-hex pillow"
print(hexdual.__file__, hexdual.__version__)
