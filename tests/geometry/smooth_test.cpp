// Smoothing regions, the foldover-free energy and smooth_region's contract, on meshes whose answers are
// known by hand: grids (a region's counts), a folded grid (the perfect grid is the optimum), a stretched
// grid (step 1 would make it worse, so the input stays).
#include "hexdual/geometry/smooth.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "hexdual/generate/grid.h"
#include "hexdual/mesh/build_hex_mesh.h"
#include "hexdual/mesh/edit_log.h"
#include "hexdual/geometry/hex_quality.h"
#include "hexdual/geometry/region.h"
#include "hexdual/geometry/untangle.h"

namespace hexdual {
namespace {

HexHandle grid_hex(int n, int i, int j, int k) { return HexHandle(static_cast<std::uint32_t>(i + n * (j + n * k))); }

std::vector<Vec3> all_positions(const HexMesh& mesh) {
  std::vector<Vec3> p;
  for (VertexHandle v : mesh.topology().vertices()) p.push_back(mesh.position(v));
  return p;
}

// The vertex at exactly this position (a grid's vertices are at integer points).
VertexHandle vertex_at(const HexMesh& mesh, const Vec3& position) {
  for (VertexHandle v : mesh.topology().vertices())
    if (mesh.position(v) == position) return v;
  return {};
}

TEST(FoldoverEnergy, ChiIsPositiveAndTendsToTheDeterminant) {
  for (double det : {-10.0, -1.0, -1e-3, 0.0, 1e-3, 1.0, 10.0})
    for (double eps : {1.0, 1e-3, 1e-10}) {
      EXPECT_GT(foldover_chi(det, eps), 0.0) << det << " " << eps;
      // chi is the positive root of chi^2 - d chi - eps^2/4 = 0.
      const double c = foldover_chi(det, eps);
      EXPECT_NEAR(c * c - det * c, eps * eps / 4.0, 1e-12 * std::max(1.0, c * c));
    }
  EXPECT_NEAR(foldover_chi(2.0, 1e-10), 2.0, 1e-15);
  EXPECT_NEAR(foldover_chi(0.0, 0.5), 0.25, 1e-15);
}

TEST(FoldoverEnergy, UnitCubeCornerHasTheClosedFormValueAndZeroGradient) {
  // J = I: |J|^2 = 3, det = 1, chi -> 1, so F = (1 - theta) 3 + theta 2; the cube is the minimum.
  Eigen::Matrix3d gradient;
  const double value = foldover_frame_energy(Eigen::Matrix3d::Identity(), 1.0, 1e-12, 0.5, gradient);
  EXPECT_NEAR(value, 2.5, 1e-12);
  EXPECT_LT(gradient.norm(), 1e-10);
  // The same corner scaled by 2 in a hex of mean edge 2 is the same frame.
  const double scaled = foldover_frame_energy(2.0 * Eigen::Matrix3d::Identity(), 0.5, 1e-12, 0.5, gradient);
  EXPECT_NEAR(scaled, 2.5, 1e-12);
}

TEST(FoldoverEnergy, GradientMatchesFiniteDifferencesAlsoForFoldedFrames) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::Matrix3d e;
    for (int i = 0; i < 9; ++i) e(i / 3, i % 3) = u(rng);
    const double eps = trial % 2 == 0 ? 0.3 : 1e-2;
    const double inverse_size = 0.5 + 0.5 * (u(rng) + 1.0);
    Eigen::Matrix3d gradient, unused;
    foldover_frame_energy(e, inverse_size, eps, 0.5, gradient);
    for (int i = 0; i < 9; ++i) {
      const double h = 1e-6;
      Eigen::Matrix3d plus = e, minus = e;
      plus(i / 3, i % 3) += h;
      minus(i / 3, i % 3) -= h;
      const double numeric = (foldover_frame_energy(plus, inverse_size, eps, 0.5, unused) -
                              foldover_frame_energy(minus, inverse_size, eps, 0.5, unused)) / (2.0 * h);
      EXPECT_NEAR(gradient(i / 3, i % 3), numeric, 1e-5 * std::max(1.0, std::abs(numeric))) << trial << " " << i;
    }
  }
}

TEST(FoldoverEnergy, ValueUsesTheExactCubeRoot) {
  // An independent evaluation of F with std::cbrt.
  Eigen::Matrix3d e;
  e << 1.0, 0.2, -0.1, 0.3, 0.7, 0.2, 0.0, 0.1, 1.3;
  for (double inverse_size : {1e-3, 0.7, 1.0, 40.0}) {
    const Eigen::Matrix3d j = e * inverse_size;
    const double det = j.determinant();
    const double chi = foldover_chi(det, 1e-4);
    const double expected = 0.5 * j.squaredNorm() / std::pow(std::cbrt(chi), 2) + 0.5 * (det * det + 1.0) / chi;
    Eigen::Matrix3d gradient;
    EXPECT_NEAR(foldover_frame_energy(e, inverse_size, 1e-4, 0.5, gradient), expected, 1e-13 * expected);
  }
}

TEST(SmoothingRegion, GrowsByVertexRings) {
  const HexMesh mesh = make_grid({.nx = 5, .ny = 5, .nz = 5});
  const std::vector<HexHandle> centre{grid_hex(5, 2, 2, 2)};
  EXPECT_EQ(grow_by_rings(mesh.topology(), centre, 0).size(), 1u);
  EXPECT_EQ(grow_by_rings(mesh.topology(), centre, 1).size(), 27u);   // the 3x3x3 block around it
  EXPECT_EQ(grow_by_rings(mesh.topology(), centre, 2).size(), 125u);  // the whole 5x5x5 grid
  const std::vector<HexHandle> corner{grid_hex(5, 0, 0, 0)};
  EXPECT_EQ(grow_by_rings(mesh.topology(), corner, 1).size(), 8u);
  EXPECT_THROW((void)grow_by_rings(mesh.topology(), corner, -1), std::invalid_argument);
}

TEST(SmoothingRegion, FreeVerticesAreInsideTheRimAndOffTheBoundary) {
  const HexMesh mesh = make_grid({.nx = 5, .ny = 5, .nz = 5});
  // The 3x3x3 block around the centre: its 4x4x4 vertices, of which the inner 2x2x2 are free.
  const std::vector<HexHandle> centre{grid_hex(5, 2, 2, 2)};
  const SmoothingRegion block = make_region(mesh, centre, {.rings = 1});
  EXPECT_EQ(block.free_vertices.size(), 8u);
  for (VertexHandle v : block.free_vertices) {
    const Vec3 p = mesh.position(v);
    for (int axis = 0; axis < 3; ++axis) EXPECT_TRUE(p[axis] == 2.0 || p[axis] == 3.0) << p.transpose();
  }
  // The 2x2x2 block at a corner: only its middle vertex (1,1,1) is off both the boundary and the rim.
  const std::vector<HexHandle> corner{grid_hex(5, 0, 0, 0)};
  const SmoothingRegion at_corner = make_region(mesh, corner, {.rings = 1});
  ASSERT_EQ(at_corner.free_vertices.size(), 1u);
  EXPECT_EQ(mesh.position(at_corner.free_vertices[0]), Vec3(1, 1, 1));
  EXPECT_TRUE(at_corner.sliding_vertices.empty());
}

TEST(SmoothingRegion, SlidingFollowsFacesAndEdgesAndFixesCorners) {
  const HexMesh mesh = make_grid({.nx = 3, .ny = 3, .nz = 3});
  const SmoothingRegion region = whole_mesh_region(mesh, {.slide_boundary = true});
  // 4^3 vertices: 8 interior, 24 inside the 6 faces (2 directions), 24 inside the 12 edges (1), 8 corners.
  EXPECT_EQ(region.hexes.size(), 27u);
  EXPECT_EQ(region.free_vertices.size(), 8u);
  std::size_t on_faces = 0, on_edges = 0;
  for (const SlidingVertex& s : region.sliding_vertices) {
    const Vec3 p = mesh.position(s.vertex);
    int on_boundary_planes = 0;
    for (int axis = 0; axis < 3; ++axis) on_boundary_planes += (p[axis] == 0.0 || p[axis] == 3.0);
    ASSERT_EQ(static_cast<int>(s.directions.size()), 3 - on_boundary_planes) << p.transpose();
    for (const Vec3& d : s.directions)
      for (int axis = 0; axis < 3; ++axis)
        if (p[axis] == 0.0 || p[axis] == 3.0) EXPECT_NEAR(d[axis], 0.0, 1e-12);  // stays in the face's plane
    (s.directions.size() == 2 ? on_faces : on_edges) += 1;
  }
  EXPECT_EQ(on_faces, 24u);
  EXPECT_EQ(on_edges, 24u);
  EXPECT_TRUE(whole_mesh_region(mesh).sliding_vertices.empty());  // fixed by default
}

// The top of a 4x4x1 grid in two labelled halves (x < 2: label 1, x > 2: label 2), counted by hand: the 3
// vertices inside the outline x = 2 slide only along it (y), the other 6 inside the top in its plane, and
// the outline's two ends (where it meets the unlabelled sides) are fixed.
TEST(SmoothingRegion, SlidingKeepsTheOutlineBetweenQuadLabels) {
  HexMesh mesh = make_grid({.nx = 4, .ny = 4, .nz = 1});
  for (QuadHandle q : mesh.topology().boundary_quads()) {
    const Vec3 c = mesh.centroid(q);
    if (c.z() == 1.0) mesh.set_quad_label(q, c.x() < 2.0 ? 1 : 2);
  }
  const SmoothingRegion region = whole_mesh_region(mesh, {.slide_boundary = true});
  std::size_t on_outline = 0, in_top = 0;
  for (const SlidingVertex& s : region.sliding_vertices) {
    const Vec3 p = mesh.position(s.vertex);
    if (p.z() != 1.0 || p.x() == 0.0 || p.x() == 4.0 || p.y() == 0.0 || p.y() == 4.0) continue;
    if (p.x() == 2.0) {
      ASSERT_EQ(s.directions.size(), 1u) << p.transpose();
      EXPECT_NEAR(std::abs(s.directions[0].y()), 1.0, 1e-12);
      ++on_outline;
    } else {
      EXPECT_EQ(s.directions.size(), 2u) << p.transpose();
      ++in_top;
    }
  }
  EXPECT_EQ(on_outline, 3u);
  EXPECT_EQ(in_top, 6u);
  for (const SlidingVertex& s : region.sliding_vertices) {
    const Vec3 p = mesh.position(s.vertex);
    EXPECT_FALSE(p.z() == 1.0 && p.x() == 2.0 && (p.y() == 0.0 || p.y() == 4.0)) << "an outline end slides";
  }
}

// The same outline with its middle vertex moved off the line by 0.05 (a bend of about 3 degrees, well
// under the feature angle): sliding along a chord would move the outline, so the middle vertex and its
// two outline neighbours are fixed; the rest of the top still slides.
TEST(SmoothingRegion, ABentOutlineBetweenQuadLabelsIsFixed) {
  HexMesh mesh = make_grid({.nx = 4, .ny = 4, .nz = 1});
  for (QuadHandle q : mesh.topology().boundary_quads()) {
    const Vec3 c = mesh.centroid(q);
    if (c.z() == 1.0) mesh.set_quad_label(q, c.x() < 2.0 ? 1 : 2);
  }
  for (VertexHandle v : mesh.topology().vertices())
    if (mesh.position(v) == Vec3(2, 2, 1)) mesh.set_position(v, Vec3(2.05, 2, 1));
  const SmoothingRegion region = whole_mesh_region(mesh, {.slide_boundary = true});
  std::size_t in_top = 0;
  for (const SlidingVertex& s : region.sliding_vertices) {
    const Vec3 p = mesh.position(s.vertex);
    if (p.z() != 1.0 || p.x() == 0.0 || p.x() == 4.0 || p.y() == 0.0 || p.y() == 4.0) continue;
    EXPECT_GT(std::abs(p.x() - 2.0), 0.1) << "an outline vertex slides: " << p.transpose();
    ++in_top;
  }
  EXPECT_EQ(in_top, 6u);
}

TEST(SmoothRegion, UnfoldsAFoldedGridBackToCubes) {
  HexMesh mesh = make_grid({.nx = 3, .ny = 3, .nz = 3});
  // Push interior vertex (1,1,1) through to beyond (2,2,2): several hexes fold.
  const VertexHandle folded = vertex_at(mesh, Vec3(1, 1, 1));
  mesh.set_position(folded, Vec3(2.4, 2.3, 2.5));
  const SmoothingRegion region = whole_mesh_region(mesh);
  const SmoothResult result = smooth_region(mesh, region);
  EXPECT_GT(result.before.num_invalid, 0u);
  EXPECT_EQ(result.outcome, SmoothOutcome::smoothed);
  EXPECT_EQ(result.after.num_invalid, 0u);
  // The unit grid is the optimum (every hex a cube): the result must come close to it.
  for (HexHandle h : mesh.topology().hexes()) EXPECT_GT(scaled_jacobian(mesh.hex_corners(h)).value, 0.95);
  EXPECT_EQ(result.after.min_scaled_jacobian, region_quality(mesh, region.hexes).min_scaled_jacobian);
}

TEST(SmoothRegion, LeavesAPerfectGridAsItIs) {
  HexMesh mesh = make_grid({.nx = 3, .ny = 3, .nz = 3});
  const auto before = all_positions(mesh);
  SmoothOptions options;
  options.max_passes = 4;
  const SmoothResult result = smooth_region(mesh, whole_mesh_region(mesh), options);
  EXPECT_EQ(result.after.num_invalid, 0u);
  EXPECT_EQ(result.after.min_scaled_jacobian, 1.0);
  EXPECT_EQ(result.passes, 1);  // at the target after one pass: no second one
  const auto after = all_positions(mesh);
  for (std::size_t i = 0; i < before.size(); ++i) EXPECT_LT((after[i] - before[i]).norm(), 1e-9);
  // Nothing moved at all (cubes are the optimum), so nothing was written: no edit for a journal to record.
  EXPECT_EQ(result.outcome, SmoothOutcome::unchanged);
  EditLog log;
  mesh.set_edit_log(&log);
  EXPECT_EQ(smooth_region(mesh, whole_mesh_region(mesh), options).outcome, SmoothOutcome::unchanged);
  EXPECT_TRUE(log.edits().empty());
  mesh.set_edit_log(nullptr);
}

TEST(SmoothRegion, KeepsTheInputWhenTheResultIsWorse) {
  // A 3x3x3 grid whose middle column of hexes is 3 long: every hex is a box (scaled Jacobian 1), but the
  // foldover-free energy wants the long boxes bigger (their reference cube has the mean edge, 5/3), so
  // step 1 alone bends them: worse than the input, which must stay exactly as it was.
  HexMesh mesh = make_grid({.nx = 3, .ny = 3, .nz = 3});
  for (VertexHandle v : mesh.topology().vertices()) {
    Vec3 p = mesh.position(v);
    p.x() = p.x() == 2.0 ? 4.0 : (p.x() == 3.0 ? 5.0 : p.x());
    mesh.set_position(v, p);
  }
  const auto before = all_positions(mesh);
  SmoothOptions options;
  options.maximise_worst = false;
  options.max_passes = 4;
  const SmoothResult result = smooth_region(mesh, whole_mesh_region(mesh), options);
  EXPECT_EQ(result.before.min_scaled_jacobian, 1.0);
  EXPECT_LT(result.attempted.min_scaled_jacobian, 1.0);
  EXPECT_EQ(result.outcome, SmoothOutcome::kept_input);
  EXPECT_EQ(all_positions(mesh), before);
  EXPECT_EQ(result.after.min_scaled_jacobian, 1.0);
  EXPECT_EQ(result.passes, 1);  // the pass made it worse: no second pass from there
}

TEST(SmoothRegion, RepeatsPassesOnlyWhileTheyImproveAndSumsTheirWork) {
  // A jittered grid, with a target no hex can reach (a scaled Jacobian is at most 1): passes run while they
  // raise the minimum, at most max_passes, each from the previous result.
  const HexMesh input = make_grid({.nx = 3, .ny = 3, .nz = 3, .jitter = 0.16, .seed = 11});
  const SmoothingRegion region = whole_mesh_region(input);
  SmoothOptions once;
  once.max_passes = 1;
  HexMesh a = input;
  const SmoothResult one = smooth_region(a, region, once);
  SmoothOptions repeated;
  repeated.target = 2.0;
  repeated.max_passes = 3;
  HexMesh b = input;
  const SmoothResult many = smooth_region(b, region, repeated);
  EXPECT_EQ(one.passes, 1);
  EXPECT_GE(many.passes, 1);
  EXPECT_LE(many.passes, 3);
  EXPECT_EQ(many.before.min_scaled_jacobian, one.before.min_scaled_jacobian);  // before is the input
  EXPECT_EQ(many.after.min_scaled_jacobian, region_quality(b, region.hexes).min_scaled_jacobian);
  EXPECT_GE(many.after.min_scaled_jacobian, one.after.min_scaled_jacobian);
  EXPECT_EQ(many.after.num_invalid, 0u);
  // The first pass improves on the input, so a second one runs; when the first already reached 1 (every
  // hex a box), the second cannot raise the minimum and is the last.
  EXPECT_GT(one.after.min_scaled_jacobian, one.before.min_scaled_jacobian);
  EXPECT_GE(many.passes, 2);
  if (one.after.min_scaled_jacobian > 1.0 - repeated.min_pass_gain) EXPECT_EQ(many.passes, 2);
  EXPECT_GT(many.evaluations, one.evaluations);  // summed over the passes
}

TEST(SmoothRegion, RefusesNonFinitePositionsAndChangesNothing) {
  HexMesh mesh = make_grid({.nx = 2, .ny = 2, .nz = 2});
  const VertexHandle centre = vertex_at(mesh, Vec3(1, 1, 1));
  VertexHandle corner(0);
  mesh.set_position(corner, Vec3(std::numeric_limits<double>::quiet_NaN(), 0, 0));
  const SmoothingRegion region = whole_mesh_region(mesh);
  mesh.set_position(centre, Vec3(1.5, 1.2, 0.9));
  EXPECT_THROW(smooth_region(mesh, region), std::invalid_argument);
  EXPECT_EQ(mesh.position(centre), Vec3(1.5, 1.2, 0.9));
}

// An n^3 grid of unit cubes whose hex `inside_out` lists its top corners first (4-7, then 0-3), as a bad
// conversion leaves it: every corner Jacobian of it is negative, and it sees its 6 faces with the normals
// of its neighbours.
HexMesh grid_with_a_hex_inside_out(int n, std::size_t inside_out) {
  HexMeshSource source;
  const auto index = [n](int i, int j, int k) { return static_cast<std::uint32_t>(i + (n + 1) * (j + (n + 1) * k)); };
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) source.points.emplace_back(i, j, k);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        source.hexes.push_back({index(i, j, k), index(i + 1, j, k), index(i + 1, j + 1, k), index(i, j + 1, k),
                                index(i, j, k + 1), index(i + 1, j, k + 1), index(i + 1, j + 1, k + 1), index(i, j + 1, k + 1)});
  auto& h = source.hexes[inside_out];
  std::rotate(h.begin(), h.begin() + 4, h.end());
  return build_hex_mesh(source).mesh;
}

TEST(SmoothRegion, RefusesAHexInsideOutRelativeToItsNeighboursAndChangesNothing) {
  // Untangling would turn the centre hex inside out in space, over its neighbours: every Jacobian positive,
  // the hexes overlapping (review). An error of order, which smoothing must refuse.
  HexMesh mesh = grid_with_a_hex_inside_out(3, 13);
  const HexTopology& t = mesh.topology();
  int inconsistent = 0;
  for (QuadHandle q : t.quads()) inconsistent += !hexes_oriented_alike(t, q);
  EXPECT_EQ(inconsistent, 6);  // the centre hex's 6 faces, each shared with a neighbour
  const auto before = all_positions(mesh);
  try {
    (void)smooth_region(mesh, whole_mesh_region(mesh));
    ADD_FAILURE() << "smoothed";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("inside out"), std::string::npos) << error.what();
  }
  EXPECT_EQ(all_positions(mesh), before);
  const HexMesh plain = make_grid({.nx = 3, .ny = 3, .nz = 3});
  for (QuadHandle q : plain.topology().quads()) EXPECT_TRUE(hexes_oriented_alike(plain.topology(), q));
}

TEST(SmoothRegion, KeepsTheInputWhenAHexThatCannotBeMadeValidWouldSpoilTheOthers) {
  // A 2x2x2 grid with its corner (0,0,0) moved to a fixed place inside: hex 0 stays invalid whatever the
  // centre does. Pulling the centre after it leaves as many invalid hexes and the same minimum, and only
  // makes the 7 cubes worse: that is no result (review). Moved far enough that the centre can help hex 0
  // (its minimum rises), the result is kept.
  for (const auto& [corner, kept] : {std::pair{Vec3(1.2, 1.2, 1.2), true}, std::pair{Vec3(1.0, 1.0, 1.9), true},
                                     std::pair{Vec3(1.6, 1.6, 1.6), false}}) {
    HexMesh mesh = make_grid({.nx = 2, .ny = 2, .nz = 2});
    mesh.set_position(VertexHandle(0), corner);
    const auto before = all_positions(mesh);
    const SmoothResult result = smooth_region(mesh, whole_mesh_region(mesh));
    EXPECT_EQ(result.before.num_invalid, 1u);
    if (kept) {
      EXPECT_EQ(result.outcome, SmoothOutcome::kept_input) << corner.transpose();
      EXPECT_EQ(all_positions(mesh), before);
      EXPECT_EQ(result.before.min_valid_scaled_jacobian, 1.0);
      EXPECT_LT(result.attempted.min_valid_scaled_jacobian, 1.0);
    } else {
      EXPECT_EQ(result.outcome, SmoothOutcome::smoothed) << corner.transpose();
      EXPECT_GT(result.after.min_scaled_jacobian, result.before.min_scaled_jacobian);
    }
  }
}

// max_stretch is a factor on the worst edge ratio: below 1 (or nan) it would refuse every step 2.
TEST(SmoothRegion, RefusesAMaxStretchBelowOneAndChangesNothing) {
  HexMesh mesh = make_grid({.nx = 2, .ny = 2, .nz = 2});
  const VertexHandle centre = vertex_at(mesh, Vec3(1, 1, 1));
  mesh.set_position(centre, Vec3(1.5, 1.2, 0.9));
  const SmoothingRegion region = whole_mesh_region(mesh);
  for (const double bad : {0.0, 0.999, -1.0, std::numeric_limits<double>::quiet_NaN()}) {
    SmoothOptions options;
    options.max_stretch = bad;
    EXPECT_THROW(smooth_region(mesh, region, options), std::invalid_argument) << bad;
    EXPECT_EQ(mesh.position(centre), Vec3(1.5, 1.2, 0.9));
  }
}

// Options out of range are refused before anything moves, naming the option (review: max_iterations 0 was
// no limit to LBFGSpp, -1 a swallowed exception and no smoothing; a nan shape_weight or weak_margin turned
// step 2 off without a word, a negative min_pass_gain counted worse passes as gains; zero passes did one).
TEST(SmoothRegion, RefusesOptionsOutOfRangeNamingThemAndChangesNothing) {
  HexMesh mesh = make_grid({.nx = 2, .ny = 2, .nz = 2});
  const VertexHandle centre = vertex_at(mesh, Vec3(1, 1, 1));
  mesh.set_position(centre, Vec3(1.5, 1.2, 0.9));
  const SmoothingRegion region = whole_mesh_region(mesh);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<std::pair<std::string, std::function<void(SmoothOptions&)>>> bad{
      {"max_passes", [](SmoothOptions& o) { o.max_passes = 0; }},
      {"max_passes", [](SmoothOptions& o) { o.max_passes = -1; }},
      {"max_rounds", [](SmoothOptions& o) { o.max_rounds = 0; }},
      {"max_iterations", [](SmoothOptions& o) { o.max_iterations = 0; }},
      {"max_evaluations", [](SmoothOptions& o) { o.max_evaluations = -5; }},
      {"shape_weight", [nan](SmoothOptions& o) { o.shape_weight = nan; }},
      {"shape_weight", [](SmoothOptions& o) { o.shape_weight = -3; }},
      {"weak_margin", [nan](SmoothOptions& o) { o.weak_margin = nan; }},
      {"target", [nan](SmoothOptions& o) { o.target = nan; }},
      {"min_pass_gain", [](SmoothOptions& o) { o.min_pass_gain = -1e-3; }},
      {"untangle: max_iterations", [](SmoothOptions& o) { o.untangle.max_iterations = 0; }},
      {"untangle: max_iterations", [](SmoothOptions& o) { o.untangle.max_iterations = -1; }},
      {"untangle: max_rounds", [](SmoothOptions& o) { o.untangle.max_rounds = 0; }},
      {"untangle: energy_tolerance", [nan](SmoothOptions& o) { o.untangle.energy_tolerance = nan; }},
      {"untangle: theta", [](SmoothOptions& o) { o.untangle.theta = 1.0; }},
  };
  for (const auto& [name, spoil] : bad) {
    SmoothOptions options;
    spoil(options);
    try {
      (void)smooth_region(mesh, region, options);
      ADD_FAILURE() << name << " was accepted";
    } catch (const std::invalid_argument& error) {
      EXPECT_NE(std::string(error.what()).find(name + " must"), std::string::npos) << error.what();
    }
    EXPECT_EQ(mesh.position(centre), Vec3(1.5, 1.2, 0.9)) << name;
  }
  UntangleOptions untangle;
  untangle.max_iterations = 0;
  EXPECT_THROW((void)untangle_region(mesh, region, untangle), std::invalid_argument);
  EXPECT_EQ(mesh.position(centre), Vec3(1.5, 1.2, 0.9));
}

TEST(SmoothRegion, ReportsProgressFromZeroToOne) {
  HexMesh mesh = make_grid({.nx = 3, .ny = 3, .nz = 3, .jitter = 0.15, .seed = 5});
  std::vector<double> seen;
  SmoothOptions options;
  options.progress = [&](double f) { seen.push_back(f); };
  smooth_region(mesh, whole_mesh_region(mesh), options);
  ASSERT_FALSE(seen.empty());
  EXPECT_EQ(seen.back(), 1.0);
  for (std::size_t i = 0; i < seen.size(); ++i) {
    EXPECT_GE(seen[i], 0.0);
    EXPECT_LE(seen[i], 1.0);
    if (i > 0) EXPECT_GE(seen[i], seen[i - 1]);
  }
}

TEST(SmoothRegion, NothingMovableChangesNothing) {
  HexMesh mesh = make_grid({.nx = 2, .ny = 2, .nz = 2});
  const SmoothResult result = smooth_region(mesh, make_region(mesh, std::vector<HexHandle>{HexHandle(0)}, {.rings = 0}));
  EXPECT_EQ(result.outcome, SmoothOutcome::unchanged);
  EXPECT_EQ(result.num_movable, 0u);
}

}  // namespace
}  // namespace hexdual

namespace hexdual {
namespace {

// A quarter of a thick cylinder (radii 1 to 2, 6 hexes around, heights 0 to 1), faceted: each boundary quad
// on a radius is a flat rectangle, whose plane is at r cos(dtheta / 2) from the axis along its middle
// angle. The reference below is that formula, not the projection's own code.
constexpr double shell_dtheta = std::numbers::pi / 2.0 / 6.0;

HexMesh cylinder_shell() {
  HexMesh mesh = make_grid({.nx = 4, .ny = 6, .nz = 2});
  for (VertexHandle v : mesh.topology().vertices()) {
    const Vec3 p = mesh.position(v);  // integer grid coordinates
    const double r = 1.0 + 0.25 * p.x(), theta = shell_dtheta * p.y();
    mesh.set_position(v, Vec3(r * std::cos(theta), r * std::sin(theta), 0.5 * p.z()));
  }
  return mesh;
}

// How far p is from the faceted cylinder of radius r, measured in the plane of the facet over p's angle.
double off_faceted_cylinder(const Vec3& p, double r) {
  const double theta = std::atan2(p.y(), p.x());
  const int facet = std::clamp(static_cast<int>(std::floor(theta / shell_dtheta)), 0, 5);
  const double middle = (facet + 0.5) * shell_dtheta;
  return std::abs(p.x() * std::cos(middle) + p.y() * std::sin(middle) - r * std::cos(shell_dtheta / 2.0));
}

// Sliding moves a vertex in its tangent plane, off a curved boundary; smooth_region puts it back onto the
// boundary as it was: every outer vertex the smoothing moved lies on the original facets (to rounding),
// and the flat sides stay flat.
TEST(SmoothRegion, SlidingVerticesEndOnTheOriginalCurvedBoundary) {
  HexMesh mesh = cylinder_shell();
  std::vector<VertexHandle> outer;
  for (VertexHandle v : mesh.topology().vertices()) {
    const Vec3 p = mesh.position(v);
    if (std::abs(std::hypot(p.x(), p.y()) - 2.0) < 1e-12) outer.push_back(v);
  }
  // Squash the layer of hexes under the outer surface: the inner vertices of the layer (r = 1.75) move out
  // to r = 1.95 in the middle, so that smoothing evens the layers out, sliding outer vertices to do so.
  for (VertexHandle v : mesh.topology().vertices()) {
    const Vec3 p = mesh.position(v);
    const double r = std::hypot(p.x(), p.y()), theta = std::atan2(p.y(), p.x());
    if (std::abs(r - 1.75) > 1e-12 || p.z() != 0.5 || theta < 1e-9 || theta > 6 * shell_dtheta - 1e-9) continue;
    const double bulge = 1.75 + 0.2 * std::sin(theta * 2.0);  // 1.75 at the flat sides, 1.95 in the middle
    mesh.set_position(v, Vec3(bulge * std::cos(theta + 0.3 * shell_dtheta), bulge * std::sin(theta + 0.3 * shell_dtheta), 0.5));
  }
  const std::vector<Vec3> before = all_positions(mesh);
  const SmoothingRegion region = whole_mesh_region(mesh, {.slide_boundary = true});
  const SmoothResult result = smooth_region(mesh, region);
  ASSERT_EQ(result.outcome, SmoothOutcome::smoothed);
  EXPECT_GT(result.max_off_surface, 1e-5);  // sliding alone would have left the surface
  EXPECT_GT(result.num_projected, 0u);
  EXPECT_EQ(result.max_left_off_surface, 0.0);
  std::size_t moved = 0;
  for (VertexHandle v : outer) {
    const Vec3 p = mesh.position(v);
    if ((p - before[v.index()]).norm() > 1e-6) ++moved;
    EXPECT_LT(off_faceted_cylinder(p, 2.0), 1e-12) << p.transpose();
  }
  EXPECT_GE(moved, 10u);
  for (VertexHandle v : mesh.topology().vertices()) {
    const Vec3 p = before[v.index()], q = mesh.position(v);
    if (p.z() == 0.0 || p.z() == 1.0) EXPECT_EQ(q.z(), p.z());  // the flat ends stay flat
    if (std::abs(p.y()) < 1e-15) EXPECT_NEAR(q.y(), 0.0, 1e-12);
  }
}

}  // namespace
}  // namespace hexdual

namespace hexdual {
namespace {

// A thin labelled strip (x <= 0.05) on the top of a plate, beside the crease at x = 0: the vertices on the
// strip's outline slide only along it and must stay on x = 0.05, not be put onto the nearby parallel crease
// (an earlier version of the projection did that).
TEST(SmoothRegion, PuttingBackKeepsALabelOutlineBesideACrease) {
  HexMesh mesh = make_grid({.nx = 7, .ny = 6, .nz = 2});
  const std::array<double, 8> xs{0.0, 0.05, 1, 2, 3, 4, 5, 6};
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  for (VertexHandle v : mesh.topology().vertices()) {
    const Vec3 p = mesh.position(v);
    Vec3 q(xs[static_cast<std::size_t>(p.x())], p.y(), p.z());
    if (p.z() == 1.0 && p.x() > 0 && p.x() < 7 && p.y() > 0 && p.y() < 6) {
      q.z() += jitter(random);
      q.y() += jitter(random);
      if (p.x() >= 2) q.x() += jitter(random);
    }
    mesh.set_position(v, q);
  }
  for (QuadHandle q : mesh.topology().boundary_quads()) {
    const Vec3 c = mesh.centroid(q);
    mesh.set_quad_label(q, c.z() == 2.0 && c.x() < 0.05 ? 2 : 1);
  }
  std::vector<VertexHandle> outline;
  for (VertexHandle v : mesh.topology().vertices())
    if (mesh.position(v).x() == 0.05 && mesh.position(v).z() == 2.0) outline.push_back(v);
  ASSERT_EQ(outline.size(), 7u);
  const SmoothResult result = smooth_region(mesh, whole_mesh_region(mesh, {.slide_boundary = true}));
  ASSERT_EQ(result.outcome, SmoothOutcome::smoothed);
  for (VertexHandle v : outline) {
    EXPECT_EQ(mesh.position(v).x(), 0.05) << mesh.position(v).transpose();
    EXPECT_EQ(mesh.position(v).z(), 2.0) << mesh.position(v).transpose();
  }
}

}  // namespace
}  // namespace hexdual
