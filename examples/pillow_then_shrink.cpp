// The paper's first composition through hexdual's library: an atomic pillow on the top face of one hex, then
// a face shrink of the face the original hex shares with the pillow, gives the 7-hex pillow, the (0,3) side
// of Bern et al.'s (3,0)-(0,3) flip. The program checks the result against that side built from the 4-cube
// (a combinatorial isomorphism: the 4-cube's side has other coordinates), smooths its interior so that every hex is valid for analysis,
// validates it and, given a file name, writes it (the extension picks the format). It exits 0 when every
// check holds.
//
//   pillow_then_shrink [OUT]
#include <cstdio>
#include <exception>

#include "hexdual/dual/hex_dual.h"
#include "hexdual/generate/bern_flip.h"
#include "hexdual/generate/grid.h"
#include "hexdual/geometry/region.h"
#include "hexdual/geometry/smooth.h"
#include "hexdual/io/mesh_io.h"
#include "hexdual/ops/atomic_pillow.h"
#include "hexdual/ops/face_shrink.h"
#include "hexdual/topology/isomorphism.h"
#include "hexdual/validate/validate.h"

namespace {

int run(int argc, char** argv) {
  using namespace hexdual;
  HexMesh mesh = make_grid({});  // one unit cube
  const std::size_t sheets_before = HexDual::build(mesh.topology()).num_sheets();

  // Local face 5 of a hex is its top (z = 1). After the pillow two quads lie on its vertices: the original
  // one, now between the cube and the pillow, is the one to shrink.
  const QuadHandle top = mesh.topology().hex_quads(HexHandle(0))[5];
  atomic_pillow(mesh, top);
  const std::size_t sheets_after_pillow = HexDual::build(mesh.topology()).num_sheets();
  face_shrink(mesh, top);

  const HexMesh side = make_bern_flip_side("03");
  const bool same_as_side = find_isomorphism(mesh.topology(), side.topology()).has_value();

  // Unsmoothed, the shrunk hexes are flat (FS places the inner quad in the plane of the old one). Smoothing
  // the interior, with the boundary fixed, makes them valid.
  const SmoothResult smoothed = smooth_region(mesh, whole_mesh_region(mesh));
  const ValidationReport report = validate(mesh);
  std::printf("sheets: %zu, after the pillow %zu, after the face shrink %zu\n", sheets_before,
              sheets_after_pillow, HexDual::build(mesh.topology()).num_sheets());
  std::printf("hexes: %zu; the (0,3) side of the 4-cube: %s\n", mesh.topology().num_hexes(),
              same_as_side ? "yes" : "no");
  std::printf("smoothed: invalid hexes %zu -> %zu, smallest scaled Jacobian %.3f -> %.3f; valid: %s\n",
              smoothed.before.num_invalid, smoothed.after.num_invalid, smoothed.before.min_scaled_jacobian,
              smoothed.after.min_scaled_jacobian, report.valid ? "yes" : "no");
  if (argc > 1) write_mesh(argv[1], mesh);
  return same_as_side && sheets_after_pillow == sheets_before + 1 && report.valid ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "pillow_then_shrink: %s\n", error.what());
    return 2;
  }
}
