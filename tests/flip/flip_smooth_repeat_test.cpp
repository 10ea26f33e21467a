// Repeated smoothing passes (SmoothOptions::max_passes) on hard flip histories in a 10^3 grid: random flips
// near the centre, each at a place with a hex of the previous flip's new side and each smoothed with one
// pass, then a last flip from a given side; its new side is smoothed once with one pass and once with the
// default passes, from the same mesh. Quality is measured here with hex_quality.h's scaled_jacobian over
// the whole mesh. Repeating must never end worse than one pass, must keep every hex valid where one pass
// did, and must end strictly better on a documented case (docs/smoothing.md, "Harder histories").
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <optional>
#include <ostream>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "hexdual/flip/apply_flip.h"
#include "hexdual/flip/flip_place.h"
#include "hexdual/generate/grid.h"
#include "hexdual/geometry/hex_quality.h"
#include "hexdual/geometry/smooth.h"
#include "flip/flip_test_support.h"

namespace hexdual {
namespace {

using test::places_near;
using test::sorted;

struct MeshQuality {
  std::size_t invalid = 0;  // degenerate or scaled Jacobian <= 0
  double min_scaled_jacobian = 1.0;
};

MeshQuality quality_of(const HexMesh& mesh) {
  MeshQuality q;
  for (HexHandle h : mesh.topology().hexes()) {
    const ScaledJacobian sj = scaled_jacobian(mesh.hex_corners(h));
    const double value = sj.degenerate ? 0.0 : sj.value;
    if (sj.degenerate || value <= 0.0) ++q.invalid;
    q.min_scaled_jacobian = std::min(q.min_scaled_jacobian, value);
  }
  return q;
}

SmoothOptions one_pass() {
  SmoothOptions options;
  options.max_passes = 1;
  return options;
}

SmoothOptions four_passes() {
  SmoothOptions options;
  options.max_passes = 4;
  return options;
}

// Flips at `place` and smooths its new side with one pass (rings 2, boundary fixed); returns the new side.
std::vector<HexHandle> flip_and_smooth_once(HexMesh& mesh, const FlipPlace& place) {
  const FlipResult flip = apply_flip(mesh, place);
  (void)smooth_region(mesh, make_region(mesh, flip.hexes), one_pass());
  return flip.hexes;
}

const HexHandle centre_hex(5 + 10 * (5 + 10 * 5));

struct Case {
  std::string name;
  std::vector<std::string> history;  // sides of the earlier flips, or empty for random ones
  std::string side;                  // the last flip goes from this side
  unsigned seed = 0;                 // for a random history
};

void PrintTo(const Case& c, std::ostream* out) { *out << c.name; }

// The mesh before the last flip and the place of the last flip, or nothing when the history has no such place.
struct History {
  HexMesh mesh;
  FlipPlace place;
};

// A named history: at each flip the first place (in find_flip_places's order) from which the rest runs.
std::optional<History> run_named(HexMesh mesh, std::span<const std::string> history, const std::string& side,
                               const std::vector<HexHandle>& near) {
  if (history.empty()) {
    std::vector<FlipPlace> places = places_near(mesh, side, near);
    if (places.empty()) return std::nullopt;
    return History{std::move(mesh), std::move(places.front())};
  }
  for (const FlipPlace& place : places_near(mesh, history.front(), near)) {
    HexMesh attempt = mesh;
    const std::vector<HexHandle> new_side = flip_and_smooth_once(attempt, place);
    if (std::optional<History> s = run_named(std::move(attempt), history.subspan(1), side, new_side)) return s;
  }
  return std::nullopt;
}

// A random history: flips of random sides (not 00a or 00b, which need a long history to appear) at random
// places near the previous new side, until at least two flips are done and a place of `side` is near the
// last new side (at most 16 flips).
std::optional<History> run_random(HexMesh mesh, const std::string& side, unsigned seed) {
  const std::vector<std::string> sides = {"30", "03", "20", "02", "21", "12", "10", "01", "11a", "11b"};
  std::mt19937 rng(seed);
  std::vector<HexHandle> near = {centre_hex};
  for (int done = 0; done < 16; ++done) {
    if (done >= 2) {
      std::vector<FlipPlace> places = places_near(mesh, side, near);
      if (!places.empty()) return History{std::move(mesh), std::move(places[rng() % places.size()])};
    }
    std::vector<FlipPlace> candidates;
    for (const std::string& s : sides)
      for (FlipPlace& p : places_near(mesh, s, near)) candidates.push_back(std::move(p));
    if (candidates.empty()) return std::nullopt;
    near = flip_and_smooth_once(mesh, candidates[rng() % candidates.size()]);
  }
  return std::nullopt;
}

class RepeatedSmoothingSlow : public testing::TestWithParam<Case> {};

TEST_P(RepeatedSmoothingSlow, EndsAtLeastAsGoodAsOnePass) {
  const Case& c = GetParam();
  const HexMesh grid = make_grid({.nx = 10, .ny = 10, .nz = 10});
  std::optional<History> setup = c.history.empty() ? run_random(grid, c.side, c.seed)
                                                 : run_named(grid, c.history, c.side, {centre_hex});
  ASSERT_TRUE(setup.has_value()) << "the history makes no place of side " << c.side;
  HexMesh flipped = setup->mesh;
  const FlipResult flip = apply_flip(flipped, setup->place);
  const SmoothingRegion region = make_region(flipped, flip.hexes);

  HexMesh once = flipped;
  const SmoothResult one = smooth_region(once, region, one_pass());
  HexMesh repeated = flipped;
  const SmoothResult many = smooth_region(repeated, region, four_passes());
  const MeshQuality q_once = quality_of(once);
  const MeshQuality q_many = quality_of(repeated);
  std::printf("%s: after the flip %.4f; one pass %.4f (%zu invalid; step 1 ended at eps %.3g after %d rounds), "
              "%d passes %.4f (%zu invalid)\n",
              c.name.c_str(), quality_of(flipped).min_scaled_jacobian, q_once.min_scaled_jacobian, q_once.invalid,
              one.untangle.final_eps, one.untangle.rounds, many.passes, q_many.min_scaled_jacobian, q_many.invalid);

  EXPECT_EQ(one.passes, 1);
  EXPECT_GE(many.passes, 1);
  EXPECT_LE(many.passes, four_passes().max_passes);
  // At least as good: no more invalid hexes, and with as many, a minimum at least as high.
  EXPECT_LE(q_many.invalid, q_once.invalid);
  if (q_many.invalid == q_once.invalid) EXPECT_GE(q_many.min_scaled_jacobian, q_once.min_scaled_jacobian);
  if (q_once.invalid == 0) EXPECT_EQ(q_many.invalid, 0u);
  // A second pass only runs when the first did not reach the target.
  if (q_once.invalid == 0 && q_once.min_scaled_jacobian >= four_passes().target) EXPECT_EQ(many.passes, 1);
  if (c.name == "documented_02_after_21_30_20") {
    // docs/smoothing.md: one pass used to end at 0.219 with an edge all but collapsed, and a second pass
    // reached 0.404; step 2 redone holding sizes (SmoothOptions::max_stretch) reaches the target in one.
    EXPECT_EQ(one.stretch, StepTwoStretch::redone);
    EXPECT_GE(q_once.min_scaled_jacobian, four_passes().target);
    EXPECT_EQ(many.passes, 1);
  }
  if (c.name == "random_21_seed_0") {
    // docs/smoothing.md: one pass 0.193, a second 0.305.
    EXPECT_GT(q_many.min_scaled_jacobian, q_once.min_scaled_jacobian + 0.05);
    EXPECT_EQ(q_many.invalid, 0u);
  }
}

std::vector<Case> cases() {
  std::vector<Case> all = {{"documented_02_after_21_30_20", {"21", "30", "20"}, "02", 0}};
  for (const char* side : {"02", "10", "03", "20", "21", "30"})
    for (unsigned seed = 0; seed < 6; ++seed)
      all.push_back({"random_" + std::string(side) + "_seed_" + std::to_string(seed), {}, side, seed});
  return all;
}

INSTANTIATE_TEST_SUITE_P(HardFlipHistories, RepeatedSmoothingSlow, testing::ValuesIn(cases()),
                         [](const testing::TestParamInfo<Case>& info) { return info.param.name; });

}  // namespace
}  // namespace hexdual
