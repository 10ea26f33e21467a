// The pillow: against the 4-cube's (0,3) side and the flip from (3,0), hand counts, grids it must equal,
// the preconditions (all-or-nothing), labels, undo, and random sets on grids and a real mesh.
#include "hexdual/ops/pillow.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <map>
#include <random>
#include <set>

#include "hexdual/dual/hex_dual.h"
#include "hexdual/flip/apply_flip.h"
#include "hexdual/flip/flip_place.h"
#include "hexdual/generate/bern_flip.h"
#include "hexdual/generate/grid.h"
#include "hexdual/generate/pad_boundary.h"
#include "hexdual/geometry/quality_summary.h"
#include "hexdual/geometry/region.h"
#include "hexdual/geometry/smooth.h"
#include "hexdual/io/mesh_io.h"
#include "hexdual/mesh/build_hex_mesh.h"
#include "hexdual/mesh/mesh_isomorphism.h"
#include "hexdual/ops/journal.h"
#include "hexdual/ops/operation_call.h"
#include "hexdual/ops/operation_error.h"
#include "ops_test_support.h"
#include "test_support.h"

namespace hexdual {
namespace {

using test::counts;
using test::fingerprint;
using test::topology_errors;

// The live hexes whose centroid passes `keep`.
std::vector<HexHandle> hexes_where(const HexMesh& mesh, const std::function<bool(const Vec3&)>& keep) {
  std::vector<HexHandle> hexes;
  for (HexHandle h : mesh.topology().hexes())
    if (keep(mesh.centroid(h))) hexes.push_back(h);
  return hexes;
}

void expect_all_hexes_valid(const HexMesh& mesh) {
  const QualitySummary quality = summarize_scaled_jacobian(mesh);
  EXPECT_EQ(quality.num_inverted, 0u);
  EXPECT_EQ(quality.num_degenerate, 0u);
  EXPECT_GT(quality.min_scaled_jacobian, 0.0);
}

std::string refused_precondition(HexMesh& mesh, const std::vector<HexHandle>& hexes, PillowSurface surface) {
  const std::string before = fingerprint(mesh);
  std::string precondition;
  try {
    check_pillow(mesh, hexes, surface);
  } catch (const OperationError& error) {
    precondition = error.precondition();
  }
  try {
    (void)pillow(mesh, hexes, surface);
    ADD_FAILURE() << "pillow went through where check_pillow refused " << precondition;
  } catch (const OperationError& error) {
    EXPECT_EQ(error.precondition(), precondition);
    EXPECT_EQ(error.operation(), "pillow");
  }
  EXPECT_EQ(fingerprint(mesh), before);
  return precondition;
}

TEST(Pillow, OfOneHexWithItsBoundaryIsThe4CubesSide03) {
  // The traditional pillow of one hex is Bern's (3,0)-(0,3) flip (paper, section 3.2): 1 hex -> 7.
  HexMesh mesh = make_bern_flip_side("30");
  const HexHandle hex[] = {HexHandle(0)};
  const TopologyChange change = pillow(mesh, hex, PillowSurface::with_boundary);
  const HexMesh side03 = make_bern_flip_side("03");
  EXPECT_EQ(counts(mesh), counts(side03));
  EXPECT_TRUE(find_isomorphism_fixing_boundary(mesh, side03, 1e-9).has_value());
  EXPECT_EQ(change.created_hexes.size(), 7u);  // the shrunk hex, then the 6 pillow hexes
  ASSERT_EQ(change.replaced_hexes.size(), 1u);
  EXPECT_EQ(change.replaced_hexes[0].first, HexHandle(0));
  EXPECT_EQ(change.replaced_hexes[0].second, change.created_hexes[0]);
  expect_all_hexes_valid(mesh);
}

TEST(Pillow, OfAHexInsideAGridIsTheFlipFrom30) {
  // The flip runs its recipe (an atomic pillow and a face shrink); the pillow builds the sheet directly.
  HexMesh pillowed = make_grid({.nx = 3, .ny = 3, .nz = 3});
  HexMesh flipped = pillowed;
  const HexHandle centre[] = {HexHandle(13)};
  (void)pillow(pillowed, centre);
  (void)apply_flip(flipped, find_flip_places(flipped, "30", centre).front());
  EXPECT_EQ(counts(pillowed), counts(flipped));
  EXPECT_TRUE(find_isomorphism_fixing_boundary(pillowed, flipped, 1e-9).has_value());
  EXPECT_TRUE(topology_errors(pillowed).empty());
  expect_all_hexes_valid(pillowed);
}

TEST(Pillow, OfABlockInsideAGridAddsTheHandCounts) {
  // The 2x2x2 block in the middle of a 4x4x4 grid. Its surface F: 24 quads on 26 vertices (a 3x3x3 lattice
  // less its centre) and 48 edges. New: 26 copies; 26 sheet edges, 48 copies of F's edges and 6 of the
  // edges from the centre to the face centres (whose old edges go: only the block's 12 inner quads, all
  // rebuilt, used them); 24 copies of F's quads, 48 side quads, 12 rebuilt inner quads (the old 12 go);
  // 24 pillow hexes (the 8 block hexes re-created).
  HexMesh mesh = make_grid({.nx = 4, .ny = 4, .nz = 4});
  const auto before = counts(mesh);
  const std::size_t sheets_before = HexDual::build(mesh.topology()).num_sheets();
  const std::size_t boundary_before = mesh.topology().boundary_quads().size();
  const auto block = hexes_where(mesh, [](const Vec3& c) { return (c.array() > 1.0).all() && (c.array() < 3.0).all(); });
  ASSERT_EQ(block.size(), 8u);
  const TopologyChange change = pillow(mesh, block);
  const auto after = counts(mesh);
  EXPECT_EQ(after[0] - before[0], 26);
  EXPECT_EQ(after[1] - before[1], 26 + 48 + 6 - 6);
  EXPECT_EQ(after[2] - before[2], 24 + 48 + 12 - 12);
  EXPECT_EQ(after[3] - before[3], 24);
  EXPECT_EQ(change.created_vertices.size(), 26u);
  EXPECT_EQ(change.deleted_edges.size(), 6u);
  EXPECT_EQ(change.replaced_hexes.size(), 8u);
  EXPECT_EQ(change.replaced_quads.size(), 12u);
  EXPECT_EQ(HexDual::build(mesh.topology()).num_sheets(), sheets_before + 1);
  EXPECT_EQ(mesh.topology().boundary_quads().size(), boundary_before);
  EXPECT_TRUE(topology_errors(mesh).empty());
  expect_all_hexes_valid(mesh);
}

TEST(Pillow, OfALayerOnTheBoundaryIsOneMoreLayerOfTheGrid) {
  // The bottom layer of a 3x3x3 grid pillowed toward the layer above: the new sheet ends on the four sides,
  // and the mesh is a 3x3x4 grid, its side vertices still on the sides.
  HexMesh mesh = make_grid({.nx = 3, .ny = 3, .nz = 3});
  const auto bottom = hexes_where(mesh, [](const Vec3& c) { return c.z() < 1.0; });
  (void)pillow(mesh, bottom);
  const HexMesh taller = make_grid({.nx = 3, .ny = 3, .nz = 4});
  EXPECT_EQ(counts(mesh), counts(taller));
  EXPECT_TRUE(find_isomorphism(mesh.topology(), taller.topology()).has_value());
  for (QuadHandle q : mesh.topology().boundary_quads())
    for (VertexHandle v : mesh.topology().quad_vertices(q)) {
      const Vec3 p = mesh.position(v);
      const bool on_side = std::min({p.x(), p.y(), p.z()}) == 0.0 || std::max({p.x(), p.y(), p.z()}) == 3.0;
      EXPECT_TRUE(on_side) << "boundary vertex " << v.index() << " at " << p.transpose();
    }
  expect_all_hexes_valid(mesh);
}

TEST(Pillow, WithBoundaryOfAWholeGridIsItsPadding) {
  // Every hex, and the whole boundary: a boundary pillow, as pad_boundary makes it (outside instead of inside).
  HexMesh mesh = make_grid({.nx = 2, .ny = 3, .nz = 2});
  const HexMesh padded = pad_boundary(mesh);
  std::vector<HexHandle> all(mesh.topology().hexes().begin(), mesh.topology().hexes().end());
  const TopologyChange change = pillow(mesh, all, PillowSurface::with_boundary);
  EXPECT_EQ(counts(mesh), counts(padded));
  EXPECT_TRUE(find_isomorphism(mesh.topology(), padded.topology()).has_value());
  // No hex of the set keeps a face on the boundary: every boundary quad is a pillow hex's.
  const std::set<HexHandle> pillow_hexes(change.created_hexes.begin() + static_cast<long>(all.size()),
                                         change.created_hexes.end());
  for (QuadHandle q : mesh.topology().boundary_quads())
    EXPECT_TRUE(pillow_hexes.contains(mesh.topology().quad_hexes(q)[0]));
  expect_all_hexes_valid(mesh);
}

TEST(Pillow, TwoHexesMeetingAtAnEdgeGetACopyEach) {
  // Two diagonal hexes of a 2x2x1 grid share only the middle edge: each has its own copies of its two
  // vertices, so the sheet does not pinch there. 10 surface vertices, 12 copies, 4 pillow hexes.
  HexMesh mesh = make_grid({.nx = 2, .ny = 2, .nz = 1});
  const std::vector<HexHandle> diagonal{HexHandle(0), HexHandle(3)};
  const auto before = counts(mesh);
  (void)pillow(mesh, diagonal);
  const auto after = counts(mesh);
  EXPECT_EQ(after[0] - before[0], 12);
  EXPECT_EQ(after[3] - before[3], 4);
  EXPECT_TRUE(topology_errors(mesh).empty());
  expect_all_hexes_valid(mesh);
}

TEST(Pillow, WorksOnTheStatesAnAtomicPillowLeaves) {
  // One hex of a pillow (two hexes on 8 vertices sharing 5 quads): its 6 faces are its surface (5 toward
  // the other pillow hex), 8 copies, 6 pillow hexes; the kernel's incidences stay exact, and undo is exact.
  test::PillowState state = test::pillow_state();
  const std::string before = fingerprint(state.mesh);
  const auto counts_before = counts(state.mesh);
  Journal journal;
  const HexHandle p1[] = {state.p1};
  journal.apply(state.mesh, "pillow", [&] { return pillow(state.mesh, p1); });
  const auto after = counts(state.mesh);
  EXPECT_EQ(after[0] - counts_before[0], 8);
  EXPECT_EQ(after[3] - counts_before[3], 6);
  EXPECT_TRUE(test::broken_incidences(state.mesh).empty());
  journal.undo(state.mesh);
  EXPECT_EQ(fingerprint(state.mesh), before);
}

TEST(Pillow, RefusesWhatItCannotDoAndChangesNothing) {
  HexMesh grid = make_grid({.nx = 2, .ny = 2, .nz = 2});
  std::vector<HexHandle> all(grid.topology().hexes().begin(), grid.topology().hexes().end());
  EXPECT_EQ(refused_precondition(grid, {}, PillowSurface::toward_other_hexes), "hexes-given");
  EXPECT_EQ(refused_precondition(grid, {HexHandle(99)}, PillowSurface::toward_other_hexes), "hex-exists");
  EXPECT_EQ(refused_precondition(grid, {HexHandle(1), HexHandle(1)}, PillowSurface::toward_other_hexes),
            "hexes-distinct");
  EXPECT_EQ(refused_precondition(grid, all, PillowSurface::toward_other_hexes), "surface-not-empty");
  // All but two opposite hexes around the centre: the set's hexes there form an annulus in the sphere around
  // it (Euler characteristic 0), and one copy of the centre would pinch the sheet.
  std::vector<HexHandle> annulus;
  for (int i = 1; i < 7; ++i) annulus.emplace_back(i);
  EXPECT_EQ(refused_precondition(grid, annulus, PillowSurface::toward_other_hexes), "disk-at-vertex");
}

TEST(Pillow, RefusesASetThatMeetsTheBoundaryInTwoStripsAtAVertex) {
  // An L-shaped block: a 2x2x2 grid less its two hexes at x, y in [1, 2], so that the edge x = y = 1 is a
  // reflex edge of the boundary. At its middle vertex, the set {hex (1,0,1), (0,0,1), (0,0,0), (0,1,0)}
  // winds from one wall to the other and has a boundary face on each: two strips, and the sheet would end
  // on the boundary in two pieces meeting at one point. With the boundary faces in the surface it is fine.
  HexMesh grid = make_grid({.nx = 2, .ny = 2, .nz = 2});
  HexMeshSource source;
  std::map<std::uint32_t, std::uint32_t> point_of;  // grid vertex -> point (the column x = y = 2 goes)
  for (HexHandle h : grid.topology().hexes()) {
    if (h.index() == 3 || h.index() == 7) continue;
    std::array<std::uint32_t, 8> corners;
    for (int c = 0; c < 8; ++c) {
      const VertexHandle v = grid.topology().hex_vertices(h)[c];
      const auto [at, added] = point_of.try_emplace(v.index(), static_cast<std::uint32_t>(source.points.size()));
      if (added) source.points.push_back(grid.position(v));
      corners[c] = at->second;
    }
    source.hexes.push_back(corners);
  }
  HexMesh mesh = build_hex_mesh(source).mesh;
  const auto at = [&](double x, double y, double z) {
    return hexes_where(mesh, [&](const Vec3& c) { return (c - Vec3(x, y, z)).norm() < 1e-9; }).front();
  };
  const std::vector<HexHandle> winding{at(1.5, 0.5, 1.5), at(0.5, 0.5, 1.5), at(0.5, 0.5, 0.5), at(0.5, 1.5, 0.5)};
  EXPECT_EQ(refused_precondition(mesh, winding, PillowSurface::toward_other_hexes), "one-strip-on-boundary");
  (void)pillow(mesh, winding, PillowSurface::with_boundary);
  const std::vector<std::string> errors = topology_errors(mesh);
  EXPECT_TRUE(errors.empty()) << errors.front();
}

TEST(Pillow, KeepsBoundaryAndMaterialLabels) {
  // Sides labelled 1..6; the bottom layer (material 7) pillowed toward the layer above. The side faces of
  // the layer are rebuilt on copies and keep their sides' labels, the new side faces on the boundary take
  // the label of the face they border, and nothing is lost.
  HexMesh mesh = make_grid({.nx = 3, .ny = 3, .nz = 3, .label_sides = true});
  const auto bottom = hexes_where(mesh, [](const Vec3& c) { return c.z() < 1.0; });
  for (HexHandle h : bottom) mesh.set_hex_label(h, 7);
  const TopologyChange change = pillow(mesh, bottom);
  EXPECT_TRUE(change.lost_quad_labels.empty());
  for (QuadHandle q : mesh.topology().boundary_quads())
    EXPECT_EQ(mesh.quad_label(q), test::grid_side_label(mesh.centroid(q), 3.0)) << "quad " << q.index();
  for (HexHandle h : change.created_hexes) EXPECT_EQ(mesh.hex_label(h), 7);
}

TEST(Pillow, WithTheBoundaryKeepsTheBoundaryLabelsAndGivesInteriorCopiesNoVertexLabel) {
  // Vertices on the side x = 0 carry label 5 (a node set). Pillowing the bottom layer toward the layer above
  // keeps the copies of its top vertices on that side, labelled; with its boundary faces, every copy is
  // inside and unlabelled, and the boundary is the old one, labels and all.
  for (const PillowSurface surface : {PillowSurface::toward_other_hexes, PillowSurface::with_boundary}) {
    HexMesh mesh = make_grid({.nx = 3, .ny = 3, .nz = 3, .label_sides = true});
    for (VertexHandle v : mesh.topology().vertices())
      if (mesh.position(v).x() == 0.0) mesh.set_vertex_label(v, 5);
    const auto bottom = hexes_where(mesh, [](const Vec3& c) { return c.z() < 1.0; });
    const std::size_t boundary_before = mesh.topology().boundary_quads().size();
    const TopologyChange change = pillow(mesh, bottom, surface);
    EXPECT_TRUE(change.lost_quad_labels.empty());
    std::size_t labelled = 0;
    for (VertexHandle v : mesh.topology().vertices()) {
      labelled += mesh.vertex_label(v) == 5;
      if (mesh.vertex_label(v) == 5) EXPECT_EQ(mesh.position(v).x(), 0.0);
    }
    const bool on_sides = surface == PillowSurface::toward_other_hexes;
    EXPECT_EQ(labelled, 16u + (on_sides ? 4u : 0u));
    if (!on_sides) {
      EXPECT_EQ(mesh.topology().boundary_quads().size(), boundary_before);
      for (QuadHandle q : mesh.topology().boundary_quads()) EXPECT_NE(mesh.quad_label(q), 0);
    }
  }
}

TEST(Pillow, IsUndoneExactlyByTheJournal) {
  HexMesh mesh = make_grid({.nx = 3, .ny = 3, .nz = 3, .jitter = 0.1, .seed = 3});
  const std::vector<HexHandle> set{HexHandle(4), HexHandle(13), HexHandle(14)};
  test::expect_exact_undo_redo(mesh, [&] { return pillow(mesh, set); });
}

TEST(Pillow, ByNameInAScript) {
  HexMesh mesh = make_grid({.nx = 3, .ny = 3, .nz = 3});
  const OperationCall call = parse_operation("pillow hex@1.5,1.5,1.5 hex:14");
  EXPECT_EQ(resolve_operation(mesh, call).text, "pillow hex:13 hex:14");
  const TopologyChange change = apply_operation(mesh, call);
  EXPECT_EQ(change.created_hexes.size(), 2u + 9u);  // two re-created; 5 + 4 faces toward other hexes (14 is on x = 3)
  HexMesh boundary = make_bern_flip_side("30");
  (void)apply_operation(boundary, parse_operation("pillow-boundary hex:0"));
  EXPECT_EQ(boundary.topology().num_hexes(), 7u);
  EXPECT_THROW((void)parse_operation("pillow"), std::invalid_argument);
  EXPECT_THROW((void)parse_operation("pillow quad:3"), std::invalid_argument);
  HexMesh one = make_bern_flip_side("30");
  EXPECT_THROW((void)apply_operation(one, parse_operation("pillow hex:0")), OperationError);
}

// A set of up to `size` hexes grown from a random one through faces, or through vertices (so that its hexes
// may meet only at edges and vertices).
std::vector<HexHandle> random_connected_set(const HexMesh& mesh, std::size_t size, std::mt19937_64& rng,
                                            bool through_vertices = false) {
  const HexTopology& t = mesh.topology();
  std::vector<HexHandle> live(t.hexes().begin(), t.hexes().end());
  std::vector<HexHandle> set{live[rng() % live.size()]};
  for (std::size_t tries = 0; set.size() < size && tries < 20 * size; ++tries) {
    const HexHandle from = set[rng() % set.size()];
    HexHandle next = t.other_hex(t.hex_quads(from)[rng() % 6], from);
    if (through_vertices) {
      const std::vector<HexHandle> around = t.hexes_at_vertex(t.hex_vertices(from)[rng() % 8]);
      next = around[rng() % around.size()];
    }
    if (next.is_valid() && std::find(set.begin(), set.end(), next) == set.end()) set.push_back(next);
  }
  return set;
}

// Pillows of random connected sets; with check_geometry, each smoothed around what it changed and then valid.
// (Without smoothing a set can have no valid copy: where two of its faces at a vertex face opposite ways,
// as at a vertex where hexes (0,0,0), (0,0,1), (1,0,0) and (0,1,1) of a grid meet, the copy has to be on
// both sides of the plane they share.)
void pillow_random_sets(HexMesh mesh, int rounds, std::size_t largest, std::uint64_t seed, bool check_geometry) {
  std::mt19937_64 rng(seed);
  int applied = 0;
  for (int round = 0; round < rounds; ++round) {
    const std::vector<HexHandle> set = random_connected_set(mesh, 1 + rng() % largest, rng, round % 2 == 1);
    const PillowSurface surface = rng() % 3 == 0 ? PillowSurface::with_boundary : PillowSurface::toward_other_hexes;
    const std::string before = fingerprint(mesh);
    TopologyChange change;
    try {
      change = pillow(mesh, set, surface);
      ++applied;
    } catch (const OperationError&) {
      EXPECT_EQ(fingerprint(mesh), before) << "round " << round;
      continue;
    }
    // A pillow of a legal set gives a conformal, manifold cell complex again.
    const std::vector<std::string> errors = topology_errors(mesh);
    ASSERT_TRUE(errors.empty()) << "round " << round << ": " << errors.front();
    if (check_geometry) {
      (void)smooth_region(mesh, region_of_change(mesh, change));
      SCOPED_TRACE("round " + std::to_string(round) + ", " + std::to_string(set.size()) + " hexes from hex " +
                   std::to_string(set.front().index()) +
                   (surface == PillowSurface::with_boundary ? ", with the boundary" : ""));
      expect_all_hexes_valid(mesh);
    }
  }
  EXPECT_GT(applied, rounds / 3);  // sets grown through vertices are refused more often
}

TEST(Pillow, RandomSetsOnAGridGiveCellComplexes) {
  pillow_random_sets(make_grid({.nx = 5, .ny = 4, .nz = 4, .jitter = 0.1, .seed = 11}), 60, 12, 1, false);
}

TEST(Pillow, OneRandomSetAtATimeOnAGridIsValidAfterSmoothing) {
  for (std::uint64_t seed = 0; seed < 60; ++seed)
    pillow_random_sets(make_grid({.nx = 4, .ny = 4, .nz = 4}), 1, 4, seed, true);
}

TEST(Pillow, RandomSetsOnTheRockerarmGiveCellComplexes) {
  HEXDUAL_REQUIRE_SHARED_DATA();
  pillow_random_sets(read_mesh(test::shared_data() / "real/rockerarm.mesh").mesh, 25, 30, 7, false);
}

}  // namespace
}  // namespace hexdual
