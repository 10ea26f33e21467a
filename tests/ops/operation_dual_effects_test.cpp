// What each operation does to the dual (operations.md, open-collapse.md), and the paper's section 3.2
// claims checked by exact isomorphism against the sides built from the 4-cube.
#include <gtest/gtest.h>

#include "hexdual/dual/hex_dual.h"
#include "hexdual/generate/bern_flip.h"
#include "hexdual/generate/grid.h"
#include "hexdual/ops/atomic_pillow.h"
#include "hexdual/ops/face_shrink.h"
#include "hexdual/ops/open_collapse.h"
#include "hexdual/topology/isomorphism.h"

#include "test_support.h"

namespace hexdual {
namespace {

using test::quad_between;

TEST(OperationDualEffects, APAddsOneClosedSheetThroughTheTwoPillowHexes) {
  HexMesh mesh = make_grid({.nx = 2, .ny = 2, .nz = 2});
  const std::size_t before = HexDual::build(mesh.topology()).sheets().size();
  const TopologyChange change = atomic_pillow(mesh, quad_between(mesh, HexHandle(0), HexHandle(1)));
  const HexDual dual = HexDual::build(mesh.topology());
  ASSERT_EQ(dual.sheets().size(), before + 1);
  const Sheet& pillow = dual.sheet(dual.sheet_of(change.created_edges[0]));  // the first vertical edge
  EXPECT_TRUE(pillow.closed());
  EXPECT_EQ(pillow.euler_characteristic, 2);
  EXPECT_EQ(pillow.hexes.size(), 2u);
}

TEST(OperationDualEffects, FSAddsFourHexesAndNoSheet) {
  HexMesh mesh = make_grid({.nx = 3, .ny = 3, .nz = 3});
  const HexDual before = HexDual::build(mesh.topology());
  face_shrink(mesh, quad_between(mesh, HexHandle(13), HexHandle(14)));
  const HexDual after = HexDual::build(mesh.topology());
  EXPECT_EQ(after.sheets().size(), before.sheets().size());
  EXPECT_EQ(mesh.topology().num_hexes(), 27u + 4u);
}

TEST(OperationDualEffects, OC1MergesTheSheetsOfTheEdgesItIdentifies) {
  // 4x4x4 grid, vertex (i,j,k) = i + 5 (j + 5 k). Around the interior edge a-b = (1,2,2)-(2,2,2) the quads
  // towards +y and -y are opposite; OC1 merges f~h and e~g, so edge a-f (a y-edge in the layer 2 < y < 3)
  // is identified with a-h (in 1 < y < 2): their two sheets, discs of 25 edges each, become one of
  // 25 + 25 - 2 edges: 12 sheets become 11. OC3 splits them again.
  HexMesh mesh = make_grid({.nx = 4, .ny = 4, .nz = 4});
  const HexTopology& t = mesh.topology();
  EdgeHandle ab;
  for (EdgeHandle e : t.edges_at_vertex(VertexHandle(61)))
    if (t.edge_vertices(e)[0] == VertexHandle(62) || t.edge_vertices(e)[1] == VertexHandle(62)) ab = e;
  ASSERT_TRUE(ab.is_valid());
  QuadHandle up, down;
  for (QuadHandle q : t.quads_at_edge(ab)) {
    const double y = mesh.centroid(q).y();
    if (y > 2.25) up = q;
    if (y < 1.75) down = q;
  }
  ASSERT_TRUE(up.is_valid() && down.is_valid());
  EXPECT_EQ(HexDual::build(t).sheets().size(), 12u);
  open_collapse(mesh, up, down);
  const HexDual merged = HexDual::build(t);
  EXPECT_EQ(merged.sheets().size(), 11u);
  std::size_t largest = 0;
  for (const Sheet& s : merged.sheets()) largest = std::max(largest, s.edges.size());
  EXPECT_EQ(largest, 48u);
  // The OC3 that undoes it: the surviving quad and the quad now on the same vertices, sharing 3 edges.
  QuadHandle kept, twin;
  for (QuadHandle q : t.quads())
    for (QuadHandle r : t.quads())
      if (q < r && t.num_quad_hexes(q) == 2 && t.num_quad_hexes(r) == 2 &&
          same_cycle(t.quad_vertices(q), t.quad_vertices(r))) {
        kept = q;
        twin = r;
      }
  ASSERT_TRUE(kept.is_valid());
  open_collapse(mesh, kept, twin);
  EXPECT_EQ(HexDual::build(t).sheets().size(), 12u);
}

TEST(OperationDualEffects, APThenFSIsTheSide03OfThe4Cube) {
  HexMesh mesh = make_grid({});
  const QuadHandle top = mesh.topology().hex_quads(HexHandle(0))[5];
  atomic_pillow(mesh, top);
  face_shrink(mesh, top);
  const HexMesh side = make_bern_flip_side("03");
  EXPECT_TRUE(find_isomorphism(mesh.topology(), side.topology()).has_value());
  // And not by accident: the 4-cube's side 30 (one hex) and the grid of 7 hexes in a row are different.
  EXPECT_FALSE(find_isomorphism(mesh.topology(), make_grid({.nx = 7}).topology()).has_value());
}

TEST(OperationDualEffects, FSOnTwoHexesIsTheSide02OfThe4Cube) {
  HexMesh mesh = make_grid({.nx = 2});
  face_shrink(mesh, quad_between(mesh, HexHandle(0), HexHandle(1)));
  EXPECT_TRUE(find_isomorphism(mesh.topology(), make_bern_flip_side("02").topology()).has_value());
}

}  // namespace
}  // namespace hexdual
