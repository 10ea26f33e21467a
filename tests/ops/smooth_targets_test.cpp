// The smoothing targets of issue 6 after the dual operations: Face Shrink in a 10x10x10 grid (>= 0.3), the
// 7-hex pillow from one hex (>= 0.5), and 100 local face shrinks on each real mesh (every hex valid). The
// minimum scaled Jacobian is measured with hex_quality.h's scaled_jacobian over the whole mesh.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <span>
#include <string>
#include <random>

#include "hexdual/flip/apply_flip.h"
#include "hexdual/flip/flip_place.h"
#include "hexdual/generate/grid.h"
#include "hexdual/geometry/hex_jacobian.h"
#include "hexdual/geometry/hex_quality.h"
#include "hexdual/geometry/smooth.h"
#include "hexdual/io/mesh_io.h"
#include "hexdual/ops/atomic_pillow.h"
#include "hexdual/ops/face_shrink.h"
#include "hexdual/ops/face_shrink_obstacle.h"
#include "hexdual/ops/operation_error.h"
#include "hexdual/topology/hex_reference_element.h"
#include "test_support.h"

namespace hexdual {
namespace {

using test::quad_between;

HexHandle grid_hex(int i, int j, int k) { return HexHandle(static_cast<std::uint32_t>(i + 10 * (j + 10 * k))); }

struct MeshQuality {
  double min = 1.0;
  std::size_t invalid = 0;
};

MeshQuality quality_of(const HexMesh& mesh, const std::vector<HexHandle>& skip = {}) {
  MeshQuality q;
  for (HexHandle h : mesh.topology().hexes()) {
    if (std::ranges::find(skip, h) != skip.end()) continue;
    const ScaledJacobian sj = scaled_jacobian(mesh.hex_corners(h));
    const double value = sj.degenerate ? 0.0 : sj.value;
    q.min = std::min(q.min, value);
    q.invalid += value <= 0.0;
  }
  return q;
}

// A face shrink on the quad between grid hexes a and b, then smoothing around what it changed.
struct ShrunkGrid {
  HexMesh mesh;
  SmoothResult result;
};

ShrunkGrid shrink_and_smooth(std::array<int, 3> a, std::array<int, 3> b, const RegionOptions& region_options = {}) {
  ShrunkGrid s{make_grid({.nx = 10, .ny = 10, .nz = 10}), {}};
  const QuadHandle f = quad_between(s.mesh, grid_hex(a[0], a[1], a[2]), grid_hex(b[0], b[1], b[2]));
  const TopologyChange change = face_shrink(s.mesh, f);
  s.result = smooth_region(s.mesh, region_of_change(s.mesh, change, region_options));
  return s;
}

TEST(SmoothTargets, FaceShrinkOnInteriorQuadsOfAGridReachesPointThree) {
  // Quads deep inside, next to the boundary (a hex of the pair has a boundary face), along each axis.
  const std::vector<std::pair<std::array<int, 3>, std::array<int, 3>>> quads{
      {{4, 4, 4}, {5, 4, 4}}, {{4, 4, 4}, {4, 5, 4}}, {{4, 4, 4}, {4, 4, 5}}, {{1, 1, 1}, {2, 1, 1}},
      {{0, 4, 4}, {1, 4, 4}}, {{4, 4, 0}, {4, 4, 1}}, {{8, 3, 6}, {9, 3, 6}}, {{1, 1, 1}, {1, 1, 2}}};
  for (const auto& [a, b] : quads) {
    const ShrunkGrid s = shrink_and_smooth(a, b);
    const MeshQuality q = quality_of(s.mesh);
    std::printf("FS between (%d,%d,%d) and (%d,%d,%d): min scaled Jacobian %.4f -> %.4f, invalid %zu -> %zu\n", a[0],
                a[1], a[2], b[0], b[1], b[2], s.result.before.min_scaled_jacobian, q.min, s.result.before.num_invalid,
                q.invalid);
    EXPECT_EQ(s.result.outcome, SmoothOutcome::smoothed);
    EXPECT_EQ(q.invalid, 0u);
    EXPECT_GE(q.min, 0.3);
  }
}

TEST(SmoothTargets, FaceShrinkOnAQuadWithABoundaryEdgeCannotReachTheTarget) {
  // F between (4,4,0) and (5,4,0) has its bottom edge on the boundary plane z = 0. The ring hex on that
  // edge has two faces in that plane meeting at the edge, so its two corners on the edge are flat whatever
  // moves in the plane: the target (>= 0.3) cannot be met there without bending the boundary. With the
  // boundary fixed, the two ring hexes on F's vertical edges are flat too (their corner on the boundary
  // sits on a fixed straight line); sliding frees them. Every other hex must still reach 0.3.
  for (bool slide : {false, true}) {
    ShrunkGrid s{make_grid({.nx = 10, .ny = 10, .nz = 10}), {}};
    const TopologyChange change = face_shrink(s.mesh, quad_between(s.mesh, grid_hex(4, 4, 0), grid_hex(5, 4, 0)));
    s.result = smooth_region(s.mesh, region_of_change(s.mesh, change, {.slide_boundary = slide}));
    const std::size_t stuck_expected = slide ? 1 : 3;
    EXPECT_EQ(s.result.num_stuck_hexes, stuck_expected);
    std::vector<HexHandle> flat;
    for (HexHandle h : s.mesh.topology().hexes())
      if (scaled_jacobian(s.mesh.hex_corners(h)).value <= 0.0) flat.push_back(h);
    EXPECT_EQ(flat.size(), stuck_expected);
    for (HexHandle h : flat)  // only ring hexes are flat, and exactly flat (not folded)
      EXPECT_NEAR(scaled_jacobian(s.mesh.hex_corners(h)).value, 0.0, 1e-12);
    const MeshQuality others = quality_of(s.mesh, flat);
    std::printf("FS with a boundary edge (%s boundary): %zu flat ring hexes, the others >= %.4f\n",
                slide ? "sliding" : "fixed", flat.size(), others.min);
    EXPECT_GE(others.min, 0.3);
  }
}

TEST(SmoothTargets, SevenHexPillowFromOneHexReachesPointFive) {
  // Paper, section 3.2: AP on a face of the unit cube, then FS on the quad between the cube and the pillow
  // hex on it. The boundary (the cube's faces) stays; the optimum is 1/sqrt(3) = 0.577 (every corner of an
  // outer hex at a cube corner sees two cube edges and the diagonal).
  HexMesh mesh = make_grid({});
  const QuadHandle top = mesh.topology().hex_quads(HexHandle(0))[5];
  atomic_pillow(mesh, top);
  const TopologyChange change = face_shrink(mesh, top);
  ASSERT_EQ(mesh.topology().num_hexes(), 7u);
  const SmoothResult result = smooth_region(mesh, region_of_change(mesh, change));
  const MeshQuality q = quality_of(mesh);
  std::printf("7-hex pillow: min scaled Jacobian %.4f -> %.4f\n", result.before.min_scaled_jacobian, q.min);
  EXPECT_EQ(q.invalid, 0u);
  EXPECT_GE(q.min, 0.5);
  EXPECT_LE(q.min, 1.0 / std::sqrt(3.0) + 1e-9);
}

TEST(SmoothTargets, FaceShrinkOnAQuadWithAValenceThreeEdgeCannotEndValid) {
  // The inner quad F* of a face shrink has 3 hexes at each edge (H', K' and a ring hex). A face shrink on
  // F* leaves 2 at each: the two hexes share both faces at the edge, so at each end of it their corner
  // frames hold the same three vectors in opposite orders, and one of the two is invalid whatever moves.
  HexMesh mesh = make_grid({.nx = 10, .ny = 10, .nz = 10});
  const TopologyChange first = face_shrink(mesh, quad_between(mesh, grid_hex(4, 4, 4), grid_hex(5, 4, 4)));
  smooth_region(mesh, region_of_change(mesh, first));
  const QuadHandle inner = first.created_quads.front();
  EXPECT_EQ(face_shrink_obstacle(mesh, inner).kind, FaceShrinkObstacle::Kind::valence_three_edge);
  const TopologyChange second = face_shrink(mesh, inner);
  SmoothOptions short_run;  // the identity below holds for every geometry; a short run keeps the test fast
  short_run.untangle.max_rounds = 10;
  smooth_region(mesh, region_of_change(mesh, second), short_run);
  const HexTopology& t = mesh.topology();
  int edges_of_two = 0;
  for (EdgeHandle e : t.edges()) {
    if (!t.is_alive(e)) continue;
    const EdgeStar star = t.edge_star(e);
    if (!star.closed || star.hexes.size() != 2) continue;
    ++edges_of_two;
    for (VertexHandle v : t.edge_vertices(e)) {
      std::array<double, 2> det{};
      for (int i = 0; i < 2; ++i) {
        const auto corners = t.hex_vertices(star.hexes[i]);
        const int c = static_cast<int>(std::ranges::find(corners, v) - corners.begin());
        det[i] = corner_jacobians(mesh.hex_corners(star.hexes[i]))[c];
      }
      EXPECT_NEAR(det[0], -det[1], 1e-12);
      EXPECT_LE(std::min(det[0], det[1]), 0.0);
    }
  }
  EXPECT_EQ(edges_of_two, 4);
  EXPECT_GE(quality_of(mesh).invalid, 1u);
}

// The largest longest-over-shortest edge of the given hexes that are valid, from their 12 edges here.
double worst_edge_ratio(const HexMesh& mesh, std::span<const HexHandle> hexes) {
  double worst = 1.0;
  for (HexHandle h : hexes) {
    if (!mesh.topology().is_alive(h)) continue;
    const auto corners = mesh.hex_corners(h);
    const ScaledJacobian sj = scaled_jacobian(corners);
    if (sj.degenerate || sj.value <= 0.0) continue;
    double shortest = std::numeric_limits<double>::infinity(), longest = 0.0;
    for (const auto& [a, b] : reference_hex::edge_corners) {
      const double length = (corners[a] - corners[b]).norm();
      shortest = std::min(shortest, length);
      longest = std::max(longest, length);
    }
    worst = std::max(worst, longest / shortest);
  }
  return worst;
}

// Raising the worst scaled Jacobian must not buy it with size (the scaled Jacobian does not see an edge
// collapsing). Face shrinks, each alone on the Cylinder, at its first 30 interior places (quad order, no
// boundary vertex, no obstacle): smoothed with the defaults, every region ends valid and its worst edge
// ratio at most 3 times what the face shrink left (the default SmoothOptions::max_stretch is per hex and
// against step 1's result; this bound is looser). Before max_stretch, 13 of these 30 ended past 3 times,
// one at 2e4 (4 of the first 10, which is all a sanitizer build takes: it runs some 100 times slower). With
// no limit (infinity) step 2 is never redone, and some place ends past it: the limit is what holds them.
TEST(SmoothTargets, FaceShrinksOnARealMeshDoNotStretchEdges) {
  HEXDUAL_REQUIRE_SHARED_DATA();
  const HexMesh cylinder = read_mesh(test::shared_data() / "real" / "Cylinder.ovm").mesh;
  const HexTopology& t = cylinder.topology();
  std::vector<bool> on_boundary(t.vertex_capacity(), false);
  for (QuadHandle b : t.boundary_quads())
    for (VertexHandle v : t.quad_vertices(b)) on_boundary[v.index()] = true;
#if defined(__SANITIZE_ADDRESS__)
  constexpr int wanted = 10;
#else
  constexpr int wanted = 30;
#endif
  int places = 0, refused = 0, past_the_limit_without_it = 0;
  for (std::uint32_t i = 0; i < t.quad_capacity() && places < wanted; ++i) {
    const QuadHandle q(i);
    if (!t.is_alive(q) || t.is_boundary(q)) continue;
    if (std::ranges::any_of(t.quad_vertices(q), [&](VertexHandle v) { return on_boundary[v.index()]; })) continue;
    try {
      check_face_shrink(cylinder, q);
    } catch (const OperationError&) {
      continue;
    }
    if (face_shrink_obstacle(cylinder, q)) continue;
    ++places;
    for (const bool limited : {true, false}) {
      HexMesh mesh = cylinder;
      const SmoothingRegion region = region_of_change(mesh, face_shrink(mesh, q));
      const double placed = worst_edge_ratio(mesh, region.hexes);
      SmoothOptions options;
      if (!limited) options.max_stretch = std::numeric_limits<double>::infinity();
      const SmoothResult result = smooth_region(mesh, region, options);
      const double smoothed = worst_edge_ratio(mesh, region.hexes);
      if (limited) {
        EXPECT_EQ(result.after.num_invalid, 0u) << "quad " << i;
        EXPECT_LE(smoothed, 3.0 * placed) << "quad " << i;
        refused += result.stretch != StepTwoStretch::within_limit;
      } else {
        past_the_limit_without_it += smoothed > 3.0 * placed;
      }
    }
  }
  EXPECT_EQ(SmoothOptions{}.max_stretch, 3.0);
  EXPECT_EQ(places, wanted);
  EXPECT_GT(refused, 0);
  EXPECT_GT(past_the_limit_without_it, 0);
  std::printf("%d places: step 2 redone holding sizes at %d; with no limit %d end past 3 times\n", places, refused,
              past_the_limit_without_it);
}

// The limit's contract, hex by hex: after smoothing, no hex's edge ratio is more than max_stretch times
// what step 1 alone (maximise_worst = false, the same region from the same start) left it. Two face
// shrinks whose step 2 stretches without the limit (the Cylinder's quad 200, where an edge collapses, and
// one deep in a grid, 2.99 -> 8.35 over the region), at limits 1, 1.5, 3 and none; edge ratios from here.
TEST(SmoothTargets, NoHexStretchesPastTheLimitOverStepOne) {
  HEXDUAL_REQUIRE_SHARED_DATA();
  HexMesh grid = make_grid({.nx = 10, .ny = 10, .nz = 10});
  const QuadHandle deep = quad_between(grid, grid_hex(4, 4, 4), grid_hex(5, 4, 4));
  const std::pair<HexMesh, QuadHandle> cases[] = {
      {read_mesh(test::shared_data() / "real" / "Cylinder.ovm").mesh, QuadHandle(200)}, {std::move(grid), deep}};
  for (const auto& [input, quad] : cases) {
    HexMesh shrunk = input;
    const SmoothingRegion region = region_of_change(shrunk, face_shrink(shrunk, quad));
    HexMesh untangled = shrunk;
    SmoothOptions step_one;
    step_one.maximise_worst = false;
    ASSERT_TRUE(smooth_region(untangled, region, step_one).untangle.untangled);
    int stretched_without_limit = 0;
    for (const double limit : {1.0, 1.5, 3.0, std::numeric_limits<double>::infinity()}) {
      HexMesh mesh = shrunk;
      SmoothOptions options;
      options.max_stretch = limit;
      const SmoothResult result = smooth_region(mesh, region, options);
      ASSERT_EQ(result.outcome, SmoothOutcome::smoothed);
      EXPECT_EQ(result.after.num_invalid, 0u);
      for (HexHandle h : region.hexes) {
        const double after = worst_edge_ratio(mesh, std::span(&h, 1));
        const double before = std::max(worst_edge_ratio(untangled, std::span(&h, 1)), 1.0);
        if (std::isinf(limit)) stretched_without_limit += after > 1.5 * before;
        else EXPECT_LE(after, limit * before * (1 + 1e-12)) << "hex " << h.index() << ", limit " << limit;
      }
    }
    EXPECT_GT(stretched_without_limit, 0);  // the limits above did something
  }
}

// 100 face shrinks at random interior places of a real mesh, each smoothed around what it changed, must
// leave every hex valid. A place is an interior quad none of whose vertices is on the boundary (at a quad
// with a boundary edge the ring hex on that edge keeps two boundary faces meeting at the boundary's own
// angle, flat on a smooth boundary) and whose face shrink has a valid geometry at all (face_shrink_obstacle; the
// random picks without one are counted and printed). beam-hex.vtk and fichera.vtk have no interior vertex,
// so no place. Too slow for the sanitizer pass: CTest runs it as smooth_real_meshes with the label slow.
TEST(SmoothTargetsSlow, HundredFaceShrinksOnEachRealMeshEndValid) {
  HEXDUAL_REQUIRE_SHARED_DATA();
  if (std::getenv("HEXDUAL_SLOW_TESTS") == nullptr) GTEST_SKIP() << "set HEXDUAL_SLOW_TESTS=1 (ctest -L slow)";
  const char* only = std::getenv("HEXDUAL_SMOOTH_MESH");
  const int rings = std::getenv("HEXDUAL_SMOOTH_RINGS") ? std::atoi(std::getenv("HEXDUAL_SMOOTH_RINGS")) : 2;
  for (const char* name : {"Cylinder.ovm", "ellipsoid.mesh", "rockerarm.mesh", "beam-hex.vtk", "fichera.vtk"}) {
    if (only && std::string(only) != name) continue;
    HexMesh mesh = read_mesh(test::shared_data() / "real" / name).mesh;
    const MeshQuality input = quality_of(mesh);
    std::vector<bool> on_boundary(mesh.topology().vertex_capacity(), false);
    for (QuadHandle b : mesh.topology().boundary_quads())
      for (VertexHandle v : mesh.topology().quad_vertices(b)) on_boundary[v.index()] = true;
    std::mt19937_64 rng(2026);
    int done = 0, attempts = 0, kept = 0, valence_three = 0, doubled = 0;
    while (done < 100 && attempts < 20000) {
      ++attempts;
      const std::uint32_t capacity = mesh.topology().quad_capacity();
      const QuadHandle q(static_cast<std::uint32_t>(rng() % capacity));
      if (!mesh.topology().is_alive(q) || mesh.topology().is_boundary(q)) continue;
      const auto corners = mesh.topology().quad_vertices(q);
      if (std::ranges::any_of(corners, [&](VertexHandle v) { return v.index() < on_boundary.size() && on_boundary[v.index()]; }))
        continue;
      try {
        check_face_shrink(mesh, q);
      } catch (const OperationError&) {
        continue;
      }
      const FaceShrinkObstacle obstacle = face_shrink_obstacle(mesh, q);
      valence_three += obstacle.kind == FaceShrinkObstacle::Kind::valence_three_edge;
      doubled += obstacle.kind == FaceShrinkObstacle::Kind::doubled_corner;
      if (obstacle) continue;
      const TopologyChange change = face_shrink(mesh, q);
      const SmoothResult result = smooth_region(mesh, region_of_change(mesh, change, {.rings = rings}));
      kept += result.outcome == SmoothOutcome::kept_input;
      // All-or-nothing: never more invalid hexes nor a lower minimum than the operation left.
      EXPECT_LE(result.after.num_invalid, result.before.num_invalid) << name << " operation " << done;
      EXPECT_GE(result.after.min_scaled_jacobian, result.before.min_scaled_jacobian) << name << " operation " << done;
      EXPECT_EQ(result.after.num_invalid, 0u) << name << " operation " << done << " at quad " << q.index();
      ++done;
    }
    const MeshQuality q = quality_of(mesh);
    std::printf("%s: %d face shrinks (%d kept the input; %d random picks with a valence-3 edge and %d with a "
                "doubled corner left out), min scaled Jacobian %.4f before, %.4f after, %zu invalid\n",
                name, done, kept, valence_three, doubled, input.min, q.min, q.invalid);
    RecordProperty(std::string(name) + "_min_scaled_jacobian", std::to_string(q.min));
    const bool has_interior_places = std::string(name) != "beam-hex.vtk" && std::string(name) != "fichera.vtk";
    if (!has_interior_places) {  // every quad touches the boundary: no place, nothing to check
      EXPECT_EQ(done, 0) << name;
      continue;
    }
    EXPECT_EQ(done, 100) << name;
    EXPECT_EQ(q.invalid, 0u) << name;
    EXPECT_GT(q.min, 0.0) << name;
  }
}

// The same with flips mixed in: each operation is, at random, a face shrink as above or a flip from side 30
// (one hex becomes the 7-hex pillow) or 20 (two hexes become 6) at a random place whose vertices are all
// interior, smoothed around the flip's new hexes.
TEST(SmoothTargetsSlow, HundredFlipsOrFaceShrinksOnEachRealMeshEndValid) {
  HEXDUAL_REQUIRE_SHARED_DATA();
  if (std::getenv("HEXDUAL_SLOW_TESTS") == nullptr) GTEST_SKIP() << "set HEXDUAL_SLOW_TESTS=1 (ctest -L slow)";
  const char* only = std::getenv("HEXDUAL_SMOOTH_MESH");
  for (const char* name : {"Cylinder.ovm", "ellipsoid.mesh", "rockerarm.mesh"}) {
    if (only && std::string(only) != name) continue;
    HexMesh mesh = read_mesh(test::shared_data() / "real" / name).mesh;
    std::vector<bool> on_boundary(mesh.topology().vertex_capacity(), false);
    for (QuadHandle b : mesh.topology().boundary_quads())
      for (VertexHandle v : mesh.topology().quad_vertices(b)) on_boundary[v.index()] = true;
    auto boundary = [&](VertexHandle v) { return v.index() < on_boundary.size() && on_boundary[v.index()]; };
    std::mt19937_64 rng(7);
    int flips = 0, shrinks = 0, attempts = 0;
    while (flips + shrinks < 100 && attempts < 20000) {
      ++attempts;
      if (rng() % 2 == 0) {
        const HexHandle h(static_cast<std::uint32_t>(rng() % mesh.topology().hex_capacity()));
        if (!mesh.topology().is_alive(h)) continue;
        const HexHandle containing[] = {h};
        const std::vector<FlipPlace> places = find_flip_places(mesh, rng() % 2 ? "30" : "20", containing);
        if (places.empty()) continue;
        const FlipPlace& place = places[rng() % places.size()];
        if (std::ranges::any_of(place.vertices, boundary)) continue;
        const FlipResult flip = apply_flip(mesh, place);
        const SmoothResult result = smooth_region(mesh, make_region(mesh, flip.hexes));
        EXPECT_EQ(result.after.num_invalid, 0u) << name << " flip " << place.side << " at hex " << h.index();
        ++flips;
      } else {
        const QuadHandle q(static_cast<std::uint32_t>(rng() % mesh.topology().quad_capacity()));
        if (!mesh.topology().is_alive(q) || mesh.topology().is_boundary(q)) continue;
        if (std::ranges::any_of(mesh.topology().quad_vertices(q), boundary)) continue;
        try {
          check_face_shrink(mesh, q);
        } catch (const OperationError&) {
          continue;
        }
        if (face_shrink_obstacle(mesh, q)) continue;
        const TopologyChange change = face_shrink(mesh, q);
        const SmoothResult result = smooth_region(mesh, region_of_change(mesh, change));
        EXPECT_EQ(result.after.num_invalid, 0u) << name << " face shrink at quad " << q.index();
        ++shrinks;
      }
    }
    const MeshQuality q = quality_of(mesh);
    std::printf("%s: %d flips and %d face shrinks, min scaled Jacobian %.4f after, %zu invalid\n", name, flips,
                shrinks, q.min, q.invalid);
    EXPECT_EQ(flips + shrinks, 100) << name;
    EXPECT_GT(flips, 0) << name;  // both kinds ran: a mix, not face shrinks alone
    EXPECT_GT(shrinks, 0) << name;
    EXPECT_EQ(q.invalid, 0u) << name;
  }
}

}  // namespace
}  // namespace hexdual
