// Issue 6's flip target: each flip whose side occurs inside a 10x10x10 grid, applied at the centre and
// smoothed around the other side: minimum scaled Jacobian >= 0.3 (hex_quality.h's scaled_jacobian).
#include <gtest/gtest.h>

#include <cstdio>

#include "hexdual/flip/apply_flip.h"
#include "hexdual/generate/grid.h"
#include "hexdual/geometry/hex_quality.h"
#include "hexdual/geometry/smooth.h"

namespace hexdual {
namespace {

TEST(FlipSmooth, FlipsInsideAGridThenSmoothingReachPointThree) {
  int tried = 0;
  for (const char* side : {"30", "20", "10", "21", "11a", "11b", "00a", "00b"}) {
    HexMesh mesh = make_grid({.nx = 10, .ny = 10, .nz = 10});
    const std::vector<HexHandle> centre{HexHandle(5 + 10 * (5 + 10 * 5))};
    const std::vector<FlipPlace> places = find_flip_places(mesh, side, centre);
    if (places.empty()) continue;
    const FlipResult flip = apply_flip(mesh, places.front());
    const SmoothResult result = smooth_region(mesh, make_region(mesh, flip.hexes));
    double worst = 1.0;
    for (HexHandle h : mesh.topology().hexes()) worst = std::min(worst, scaled_jacobian(mesh.hex_corners(h)).value);
    std::printf("flip from side %s in a 10^3 grid: min scaled Jacobian %.4f -> %.4f\n", side,
                result.before.min_scaled_jacobian, worst);
    EXPECT_GE(worst, 0.3) << side;
    ++tried;
  }
  EXPECT_GE(tried, 2);  // at least sides 30 and 20 occur in any grid
}

}  // namespace
}  // namespace hexdual
