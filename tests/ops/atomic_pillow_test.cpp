// Atomic Pillow and its inverse: counts from operations.md, the pillow's shape, inverse, all-or-nothing.
#include "hexdual/ops/atomic_pillow.h"

#include <gtest/gtest.h>

#include "hexdual/generate/grid.h"
#include "hexdual/ops/operation_error.h"
#include "ops_test_support.h"

namespace hexdual {
namespace {

int shared_quads(const HexTopology& t, HexHandle a, HexHandle b) {
  int n = 0;
  for (QuadHandle q : t.hex_quads(a)) n += t.local_face(b, q) >= 0;
  return n;
}

QuadHandle interior_quad(const HexMesh& mesh) {
  for (QuadHandle q : mesh.topology().quads())
    if (mesh.topology().num_quad_hexes(q) == 2) return q;
  return QuadHandle();
}

TEST(AtomicPillow, OnAnInteriorQuadAddsTheCountsOfOperationsMd) {
  HexMesh mesh = make_grid({.nx = 2});
  const QuadHandle q = interior_quad(mesh);
  const auto before = test::counts(mesh);
  const auto [h1, h2] = mesh.topology().quad_hexes(q);
  const TopologyChange change = atomic_pillow(mesh, q);
  const auto after = test::counts(mesh);
  EXPECT_EQ(after[0] - before[0], 4);
  EXPECT_EQ(after[1] - before[1], 8);
  EXPECT_EQ(after[2] - before[2], 6);
  EXPECT_EQ(after[3] - before[3], 2);
  EXPECT_TRUE(test::broken_incidences(mesh).empty());
  const HexTopology& t = mesh.topology();
  ASSERT_EQ(change.created_hexes.size(), 2u);
  const HexHandle p1 = change.created_hexes[0];
  const HexHandle p2 = change.created_hexes[1];
  EXPECT_EQ(shared_quads(t, p1, p2), 5);
  // Q1 = q keeps h1 and gets P1; Q2 is new, on the same vertices and edges, with h2 and P2.
  const QuadHandle q2 = change.created_quads[0];
  EXPECT_TRUE(same_cycle(t.quad_vertices(q), t.quad_vertices(q2)));
  EXPECT_TRUE(std::is_permutation(t.quad_edges(q).begin(), t.quad_edges(q).end(), t.quad_edges(q2).begin()));
  EXPECT_EQ(t.other_hex(q, h1), p1);
  EXPECT_EQ(t.other_hex(q2, h2), p2);
  // Not a cell complex: the validator says two hexes lie on the same 8 vertices.
  const ValidationReport report = validate(mesh);
  EXPECT_TRUE(report.has("hexes-share-identical-vertices"));
  EXPECT_TRUE(report.has("quads-share-identical-vertices"));
}

TEST(AtomicPillow, OnABoundaryQuadLeavesTheNewQuadOnTheBoundary) {
  HexMesh mesh = make_grid({});
  const QuadHandle q = mesh.topology().hex_quads(HexHandle(0))[5];
  const TopologyChange change = atomic_pillow(mesh, q);
  const HexTopology& t = mesh.topology();
  EXPECT_EQ(test::counts(mesh), (std::array<long long, 4>{12, 20, 12, 3}));
  const QuadHandle q2 = change.created_quads[0];
  EXPECT_TRUE(t.is_boundary(q2));
  EXPECT_FALSE(t.is_boundary(q));
  EXPECT_EQ(t.boundary_quads().size(), 6u);
  EXPECT_TRUE(test::broken_incidences(mesh).empty());
  for (VertexHandle v : change.created_vertices) EXPECT_TRUE(mesh.position(v).allFinite());
}

// The pillow belongs to the region it bulges into: the second hex's label inside, the only hex's on the
// boundary. Labels elsewhere do not change.
TEST(AtomicPillow, PillowHexesTakeTheLabelOfTheHexTheyBulgeInto) {
  HexMesh mesh = make_grid({.nx = 2});
  const QuadHandle q = interior_quad(mesh);
  const auto [h1, h2] = mesh.topology().quad_hexes(q);
  mesh.set_hex_label(h1, 3);
  mesh.set_hex_label(h2, 7);
  const TopologyChange inside = atomic_pillow(mesh, q);
  for (HexHandle p : inside.created_hexes) EXPECT_EQ(mesh.hex_label(p), 7);
  // The pillow's inner vertices lie on h2's side of q.
  const auto centroid = [&](HexHandle h) {
    Vec3 c = Vec3::Zero();
    for (VertexHandle v : mesh.topology().hex_vertices(h)) c += mesh.position(v) / 8.0;
    return c;
  };
  const Vec3 to_h2 = centroid(h2) - centroid(h1);
  for (VertexHandle v : inside.created_vertices)
    EXPECT_GT((mesh.position(v) - mesh.position(mesh.topology().quad_vertices(q)[0])).dot(to_h2), 0.0);
  EXPECT_EQ(mesh.hex_label(h1), 3);
  EXPECT_EQ(mesh.hex_label(h2), 7);
  const QuadHandle top = mesh.topology().hex_quads(h1)[5];
  ASSERT_TRUE(mesh.topology().is_boundary(top));
  const TopologyChange boundary = atomic_pillow(mesh, top);
  for (HexHandle p : boundary.created_hexes) EXPECT_EQ(mesh.hex_label(p), 3);
}

TEST(AtomicPillow, InverseGivesBackTheMesh) {
  for (bool interior : {true, false}) {
    HexMesh mesh = make_grid({.nx = 2, .ny = 2});
    const QuadHandle q = interior ? interior_quad(mesh) : mesh.topology().hex_quads(HexHandle(0))[4];
    const auto before = test::counts(mesh);
    const auto shape = test::hexes_by_position(mesh);
    const TopologyChange change = atomic_pillow(mesh, q);
    for (HexHandle pillow_hex : {change.created_hexes[1], change.created_hexes[0]}) {
      HexMesh copy = mesh;
      atomic_pillow_inverse(copy, pillow_hex);
      EXPECT_EQ(test::counts(copy), before);
      EXPECT_EQ(test::hexes_by_position(copy), shape);
      EXPECT_TRUE(test::topology_errors(copy).empty());
      EXPECT_TRUE(test::broken_incidences(copy).empty());
    }
  }
}

TEST(AtomicPillow, RefusedCallsChangeNothing) {
  HexMesh mesh = make_grid({.nx = 2});
  const std::string before = test::fingerprint(mesh);
  EXPECT_THROW(atomic_pillow(mesh, QuadHandle(999)), OperationError);
  EXPECT_THROW(atomic_pillow_inverse(mesh, HexHandle(0)), OperationError);  // not a pillow
  EXPECT_THROW(atomic_pillow_inverse(mesh, HexHandle(77)), OperationError);
  EXPECT_EQ(test::fingerprint(mesh), before);
  try {
    atomic_pillow_inverse(mesh, HexHandle(1));
    FAIL();
  } catch (const OperationError& error) {
    EXPECT_EQ(error.precondition(), "pillow-hex");
    EXPECT_NE(std::string(error.what()).find("hex 1"), std::string::npos);
  }
}

TEST(AtomicPillow, TwoPillowsOnOneQuadAreRemovedOneAtATime) {
  HexMesh mesh = make_grid({.nx = 2});
  const QuadHandle q = interior_quad(mesh);
  const auto before = test::counts(mesh);
  const TopologyChange first = atomic_pillow(mesh, q);
  const TopologyChange second = atomic_pillow(mesh, q);  // q now lies between hex 0 and the first pillow
  EXPECT_TRUE(test::broken_incidences(mesh).empty());
  atomic_pillow_inverse(mesh, first.created_hexes[0]);
  atomic_pillow_inverse(mesh, second.created_hexes[1]);
  EXPECT_EQ(test::counts(mesh), before);
  EXPECT_TRUE(test::topology_errors(mesh).empty());
}

}  // namespace
}  // namespace hexdual
