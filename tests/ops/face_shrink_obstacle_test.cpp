// face_shrink_obstacle: the two configurations where a face shrink leaves no valid geometry, found where a
// hand construction in a 10^3 grid puts them, and not found on a plain grid quad.
#include "hexdual/ops/face_shrink_obstacle.h"

#include <gtest/gtest.h>

#include "hexdual/generate/grid.h"
#include "hexdual/ops/face_shrink.h"
#include "test_support.h"

namespace hexdual {
namespace {

using test::quad_between;
using Kind = FaceShrinkObstacle::Kind;

HexHandle grid_hex(int i, int j, int k) { return HexHandle(static_cast<std::uint32_t>(i + 10 * (j + 10 * k))); }

HexMesh grid10() { return make_grid({.nx = 10, .ny = 10, .nz = 10}); }

TEST(FaceShrinkObstacle, NoneOnAPlainGridQuad) {
  const HexMesh mesh = grid10();
  // Every edge of a quad deep inside a grid has 4 hexes, and nothing has been shrunk.
  EXPECT_EQ(face_shrink_obstacle(mesh, quad_between(mesh, grid_hex(4, 4, 4), grid_hex(5, 4, 4))).kind, Kind::none);
}

TEST(FaceShrinkObstacle, NoneOnABoundaryQuadOrAnEdgeOnTheBoundary) {
  const HexMesh mesh = grid10();
  const HexTopology& t = mesh.topology();
  for (QuadHandle q : t.hex_quads(grid_hex(0, 0, 0)))
    if (t.is_boundary(q)) EXPECT_FALSE(face_shrink_obstacle(mesh, q));
  // Between hexes (4,4,0) and (5,4,0): one edge lies on the face z = 0 (3 quads, 2 hexes). Whether that ring
  // hex can be valid depends on the boundary's shape, not on the topology: no obstacle here.
  EXPECT_FALSE(face_shrink_obstacle(mesh, quad_between(mesh, grid_hex(4, 4, 0), grid_hex(5, 4, 0))));
}

TEST(FaceShrinkObstacle, InnerQuadOfAShrinkHasAnEdgeWithThreeHexes) {
  HexMesh mesh = grid10();
  const TopologyChange first = face_shrink(mesh, quad_between(mesh, grid_hex(4, 4, 4), grid_hex(5, 4, 4)));
  const QuadHandle inner = first.created_quads.front();
  const FaceShrinkObstacle obstacle = face_shrink_obstacle(mesh, inner);
  ASSERT_EQ(obstacle.kind, Kind::valence_three_edge);
  // Hand count: an edge of the inner quad has H', K' and one ring hex around it.
  const auto edges = mesh.topology().quad_edges(inner);
  EXPECT_NE(std::ranges::find(edges, obstacle.edge), edges.end());
  EXPECT_EQ(mesh.topology().quads_at_edge(obstacle.edge).size(), 3u);
  EXPECT_NE(describe(obstacle).find("edge " + std::to_string(obstacle.edge.index())), std::string::npos);
}

TEST(FaceShrinkObstacle, CornerOfAnEarlierShrinkDiagonallyNextToItIsDoubled) {
  // The quad between hexes (4,5,5) and (5,5,5) and the quad between (4,4,4) and (5,4,4) lie in the plane
  // x = 5 and share only the vertex (5,5,5). Both shrinks would give that vertex a cap quad spanning its edges
  // to (4,5,5) and (6,5,5): after the first, the second finds the corner doubled.
  HexMesh mesh = grid10();
  face_shrink(mesh, quad_between(mesh, grid_hex(4, 5, 5), grid_hex(5, 5, 5)));
  const QuadHandle f = quad_between(mesh, grid_hex(4, 4, 4), grid_hex(5, 4, 4));
  for (EdgeHandle e : mesh.topology().quad_edges(f)) EXPECT_EQ(mesh.topology().quads_at_edge(e).size(), 4u);
  const FaceShrinkObstacle obstacle = face_shrink_obstacle(mesh, f);
  ASSERT_EQ(obstacle.kind, Kind::doubled_corner);
  EXPECT_TRUE(mesh.position(obstacle.corner).isApprox(Vec3(5, 5, 5)));
  // The quad on the other side of the first shrink, sharing no vertex with it, is free.
  EXPECT_FALSE(face_shrink_obstacle(mesh, quad_between(mesh, grid_hex(4, 2, 2), grid_hex(5, 2, 2))));
}

}  // namespace
}  // namespace hexdual
