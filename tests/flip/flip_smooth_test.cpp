// Issue 6's flip target: each of the 12 directed flips applied inside a 10x10x10 grid, then smoothed around
// the new side (as `hexdual flip --smooth` does): minimum scaled Jacobian over the whole mesh >= 0.3
// (hex_quality.h's scaled_jacobian).
//
// Sides 30, 20 and 21 occur in a grid; the others are made by earlier flips near the centre, each smoothed
// the same way: the partner flip leaves the other side where it was, a (2,0) flip leaves (1,0) places among
// its six hexes, a (2,1) flip (1,1) places, and two (1,0) flips after a (2,0) one a (0,0) place.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "hexdual/flip/apply_flip.h"
#include "hexdual/flip/flip_place.h"
#include "hexdual/generate/bern_flip.h"
#include "hexdual/generate/grid.h"
#include "hexdual/geometry/hex_quality.h"
#include "hexdual/geometry/smooth.h"
#include "flip/flip_test_support.h"
#include "ops/ops_test_support.h"

namespace hexdual {
namespace {

using test::places_near;
using test::sorted;

double worst_scaled_jacobian(const HexMesh& mesh) {
  double worst = 1.0;
  for (HexHandle h : mesh.topology().hexes()) worst = std::min(worst, scaled_jacobian(mesh.hex_corners(h)).value);
  return worst;
}

// Side "pq" has 4 - p + q hexes (the 4-cube construction, generate/bern_flip.h); the 4-4 sides have 4.
std::size_t hex_count_of_side(const std::string& side) {
  return static_cast<std::size_t>(4 - (side[0] - '0') + (side[1] - '0'));
}

struct FlipMeasure {
  double before_smoothing = 0;  // whole mesh, right after the flip
  double after_smoothing = 0;   // whole mesh, after smoothing around the new side
  std::size_t hexes_before = 0, hexes_after = 0;
  std::vector<HexHandle> new_side;
};

FlipMeasure flip_and_smooth(HexMesh& mesh, const FlipPlace& place) {
  FlipMeasure m;
  m.hexes_before = mesh.topology().num_hexes();
  const FlipResult flip = apply_flip(mesh, place);
  m.hexes_after = mesh.topology().num_hexes();
  m.before_smoothing = worst_scaled_jacobian(mesh);
  (void)smooth_region(mesh, make_region(mesh, flip.hexes));
  m.after_smoothing = worst_scaled_jacobian(mesh);
  m.new_side = flip.hexes;
  return m;
}

// Runs the flips of `chain` one after the other, each smoothed: the first at a place containing the grid's
// centre hex, each next one at a place with a hex of the previous flip's new side; at each step the first
// such place (in find_flip_places's order) from which the rest of the chain can be run. Returns the last
// flip's measure, or nothing when the chain cannot be run.
std::optional<FlipMeasure> run_chain(HexMesh& mesh, std::span<const std::string> chain, const std::vector<HexHandle>& near) {
  const std::vector<FlipPlace> places = places_near(mesh, chain.front(), near);
  if (chain.size() == 1) {
    if (places.empty()) return std::nullopt;
    return flip_and_smooth(mesh, places.front());
  }
  for (const FlipPlace& place : places) {
    HexMesh attempt = mesh;
    const FlipMeasure m = flip_and_smooth(attempt, place);
    if (std::optional<FlipMeasure> last = run_chain(attempt, chain.subspan(1), m.new_side)) {
      mesh = std::move(attempt);
      return last;
    }
  }
  return std::nullopt;
}

struct DirectedFlip {
  std::string side;                 // the flip goes from this side to its partner
  std::vector<std::string> before;  // the flips that make its place
};

// Under the sanitizers (Debug) each case takes 3 to 40 s (about 0.05 to 0.25 s in Release): a Slow suite, run
// by CTest in the Release pass only.
class FlipSmoothSlow : public testing::TestWithParam<DirectedFlip> {};

TEST_P(FlipSmoothSlow, InsideAGridThenSmoothingReachesPointThree) {
  const DirectedFlip& f = GetParam();
  HexMesh mesh = make_grid({.nx = 10, .ny = 10, .nz = 10});
  std::vector<std::string> chain = f.before;
  chain.push_back(f.side);
  const std::optional<FlipMeasure> m = run_chain(mesh, chain, {HexHandle(5 + 10 * (5 + 10 * 5))});
  ASSERT_TRUE(m.has_value()) << "no place of side " << f.side << " after the flips that should make one";

  // It is the flip from f.side: the hex count changes as the 4-cube sides differ, the new side is a place of
  // the partner side, and the mesh is a valid cell complex.
  const std::string other(bern_flip_other_side(f.side));
  EXPECT_EQ(m->hexes_after + hex_count_of_side(f.side), m->hexes_before + hex_count_of_side(other));
  bool new_side_is_partner = false;
  for (const FlipPlace& p : find_flip_places(mesh, other, m->new_side))
    new_side_is_partner = new_side_is_partner || sorted(p.hexes) == sorted(m->new_side);
  EXPECT_TRUE(new_side_is_partner) << "the new side is not a place of side " << other;
  EXPECT_TRUE(test::topology_errors(mesh).empty()) << testing::PrintToString(test::topology_errors(mesh));

  std::printf("flip from side %s in a 10^3 grid: min scaled Jacobian %.4f after the flip, %.4f smoothed\n",
              f.side.c_str(), m->before_smoothing, m->after_smoothing);
  EXPECT_GE(m->after_smoothing, 0.3) << f.side;
}

std::string name_of(const testing::TestParamInfo<DirectedFlip>& info) { return "side_" + info.param.side; }

INSTANTIATE_TEST_SUITE_P(AllTwelve, FlipSmoothSlow,
                         testing::Values(DirectedFlip{"30", {}}, DirectedFlip{"03", {"30"}},
                                         DirectedFlip{"20", {}}, DirectedFlip{"02", {"20"}},
                                         DirectedFlip{"21", {}}, DirectedFlip{"12", {"21"}},
                                         DirectedFlip{"10", {"20"}}, DirectedFlip{"01", {"20", "10"}},
                                         DirectedFlip{"11a", {"21"}}, DirectedFlip{"11b", {"21", "11a"}},
                                         DirectedFlip{"00a", {"20", "10", "10"}},
                                         DirectedFlip{"00b", {"20", "10", "10", "00a"}}),
                         name_of);

}  // namespace
}  // namespace hexdual
