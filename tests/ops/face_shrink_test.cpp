// Face Shrink and its inverse: counts, the (2,0)-(0,2) and (3,0)-(0,3) claims of the paper, inverse,
// all-or-nothing.
#include "hexdual/ops/face_shrink.h"

#include <gtest/gtest.h>

#include "hexdual/generate/bern_flip.h"
#include "hexdual/generate/grid.h"
#include "hexdual/ops/atomic_pillow.h"
#include "hexdual/ops/operation_error.h"
#include "ops_test_support.h"

#include "test_support.h"

namespace hexdual {
namespace {

using test::quad_between;

TEST(FaceShrink, OnTwoHexesGivesTheCountsOfSide02) {
  // bern-flips.md: side 20 (two hexes sharing a quad) and side 02 (6 hexes): (V,E,Q,H) 12,20,11,2 -> 16,32,23,6.
  HexMesh mesh = make_grid({.nx = 2});
  face_shrink(mesh, quad_between(mesh, HexHandle(0), HexHandle(1)));
  EXPECT_EQ(test::counts(mesh), (std::array<long long, 4>{16, 32, 23, 6}));
  EXPECT_TRUE(test::topology_errors(mesh).empty());
  EXPECT_EQ(mesh.topology().boundary_quads().size(), 10u);
}

TEST(FaceShrink, AddsTheCountsOfOperationsMdInsideAGrid) {
  HexMesh mesh = make_grid({.nx = 3, .ny = 3, .nz = 3});
  const auto before = test::counts(mesh);
  const auto boundary_before = mesh.topology().boundary_quads().size();
  // Hexes 13 (the centre) and 14 (its x+ neighbour).
  const TopologyChange change = face_shrink(mesh, quad_between(mesh, HexHandle(13), HexHandle(14)));
  const auto after = test::counts(mesh);
  EXPECT_EQ(after[0] - before[0], 4);
  EXPECT_EQ(after[1] - before[1], 12);
  EXPECT_EQ(after[2] - before[2], 12);
  EXPECT_EQ(after[3] - before[3], 4);
  EXPECT_EQ(change.created_hexes.size(), 6u);
  EXPECT_EQ(change.deleted_hexes.size(), 2u);
  EXPECT_EQ(mesh.topology().boundary_quads().size(), boundary_before);
  EXPECT_TRUE(test::topology_errors(mesh).empty());
}

// H' and K' are H and K shrunk, not new elements: replaced_hexes pairs them, and each keeps its far face.
TEST(FaceShrink, PairsHAndKWithTheirShrunkCopiesBothWays) {
  HexMesh mesh = make_grid({.nx = 3, .ny = 3, .nz = 3});
  const HexTopology& t = mesh.topology();
  const HexHandle h(13), k(14);
  const QuadHandle f = quad_between(mesh, h, k);
  const QuadHandle h_far = t.opposite_quad(h, f), k_far = t.opposite_quad(k, f);
  const TopologyChange change = face_shrink(mesh, f);
  ASSERT_EQ(change.replaced_hexes.size(), 2u);
  EXPECT_EQ(change.replaced_hexes[0], std::make_pair(h, change.created_hexes[0]));
  EXPECT_EQ(change.replaced_hexes[1], std::make_pair(k, change.created_hexes[1]));
  EXPECT_GE(t.local_face(change.created_hexes[0], h_far), 0);
  EXPECT_GE(t.local_face(change.created_hexes[1], k_far), 0);
  const HexHandle h_shrunk = change.created_hexes[0], k_shrunk = change.created_hexes[1];
  const TopologyChange back = face_shrink_inverse(mesh, change.created_quads[0]);
  ASSERT_EQ(back.replaced_hexes.size(), 2u);
  EXPECT_EQ(back.replaced_hexes[0], std::make_pair(h_shrunk, back.created_hexes[0]));
  EXPECT_EQ(back.replaced_hexes[1], std::make_pair(k_shrunk, back.created_hexes[1]));
  EXPECT_GE(t.local_face(back.created_hexes[0], h_far), 0);
  EXPECT_GE(t.local_face(back.created_hexes[1], k_far), 0);
}

TEST(FaceShrink, InverseGivesBackTheHexes) {
  HexMesh mesh = make_grid({.nx = 3, .ny = 3, .nz = 3, .jitter = 0.1, .seed = 3});
  const auto before = test::counts(mesh);
  const auto shape = test::hexes_by_position(mesh);
  const TopologyChange change = face_shrink(mesh, quad_between(mesh, HexHandle(13), HexHandle(16)));
  const QuadHandle inner = change.created_quads[0];
  face_shrink_inverse(mesh, inner);
  EXPECT_EQ(test::counts(mesh), before);
  EXPECT_EQ(test::hexes_by_position(mesh), shape);
  EXPECT_TRUE(test::topology_errors(mesh).empty());
  const ValidationReport report = validate(mesh);
  EXPECT_TRUE(report.valid);
}

TEST(FaceShrink, APThenFSGivesTheSevenHexPillow) {
  // Paper, section 3.2: AP on a face of one hex, then FS on the face the hex shares with an AP hex.
  HexMesh mesh = make_grid({});
  const QuadHandle top = mesh.topology().hex_quads(HexHandle(0))[5];
  const TopologyChange pillow = atomic_pillow(mesh, top);
  // top now lies between the cube and P1.
  face_shrink(mesh, top);
  // Side 03 of bern-flips.md: 16 vertices, 32 edges, 24 quads, 7 hexes, 6 boundary quads, 8 interior vertices.
  EXPECT_EQ(test::counts(mesh), (std::array<long long, 4>{16, 32, 24, 7}));
  EXPECT_EQ(mesh.topology().boundary_quads().size(), 6u);
  EXPECT_TRUE(test::topology_errors(mesh).empty()) << ::testing::PrintToString(test::topology_errors(mesh));
  EXPECT_EQ(validate(mesh).statistics.num_interior_vertices, 8u);
  (void)pillow;
}

TEST(FaceShrink, BetweenThePillowHexesIsRefused) {
  HexMesh mesh = make_grid({});
  const TopologyChange pillow = atomic_pillow(mesh, mesh.topology().hex_quads(HexHandle(0))[5]);
  const std::string before = test::fingerprint(mesh);
  const QuadHandle shared = mesh.topology().opposite_quad(pillow.created_hexes[0], mesh.topology().hex_quads(HexHandle(0))[5]);
  try {
    face_shrink(mesh, shared);
    FAIL() << "FS between the two pillow hexes must be refused";
  } catch (const OperationError& error) {
    EXPECT_EQ(error.precondition(), "hexes-share-only-the-quad");
  }
  EXPECT_EQ(test::fingerprint(mesh), before);
}

TEST(FaceShrink, RefusedCallsChangeNothing) {
  HexMesh mesh = make_grid({.nx = 2, .ny = 2});
  const std::string before = test::fingerprint(mesh);
  EXPECT_THROW(face_shrink(mesh, mesh.topology().boundary_quads()[0]), OperationError);
  EXPECT_THROW(face_shrink(mesh, QuadHandle(12345)), OperationError);
  EXPECT_THROW(face_shrink_inverse(mesh, quad_between(mesh, HexHandle(0), HexHandle(1))), OperationError);
  EXPECT_THROW(face_shrink_inverse(mesh, mesh.topology().boundary_quads()[0]), OperationError);
  EXPECT_EQ(test::fingerprint(mesh), before);
}

TEST(FaceShrink, TwiceOnTheSameSpotAndBack) {
  HexMesh mesh = make_grid({.nx = 2});
  const auto shape = test::hexes_by_position(mesh);
  const TopologyChange first = face_shrink(mesh, quad_between(mesh, HexHandle(0), HexHandle(1)));
  const TopologyChange second = face_shrink(mesh, first.created_quads[0]);
  EXPECT_EQ(test::counts(mesh), (std::array<long long, 4>{20, 44, 35, 10}));  // FS(FS(O)), bern-flips.md 4.2
  // Each old ring hex now shares two quads with a new one: not a cell complex, but consistent.
  EXPECT_TRUE(test::broken_incidences(mesh).empty());
  EXPECT_TRUE(validate(mesh).has("hexes-meet-in-more-than-one-cell"));
  const TopologyChange undone = face_shrink_inverse(mesh, second.created_quads[0]);
  // The inverse re-creates the quad between the once-shrunk hexes under a new handle.
  face_shrink_inverse(mesh, undone.created_quads[0]);
  EXPECT_EQ(test::hexes_by_position(mesh), shape);
}

}  // namespace
}  // namespace hexdual
