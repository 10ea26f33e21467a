// The dual complex of a 2 x 1 x 1 grid, counted and checked by hand.
#include "hexdual/dual/dual_complex.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "dual/dual_test_meshes.h"

namespace hexdual {
namespace {

TEST(DualComplex, TwoHexGridCountsAndIncidences) {
  const HexMesh mesh = test::grid(2, 1, 1);
  const HexTopology& t = mesh.topology();
  const DualComplex d = DualComplex::build(t);
  // 2 hexes + 10 boundary quads; 11 quads; 8 + 6 + 6 edges; 3 * 2 * 2 vertices.
  EXPECT_EQ(d.num_vertices(), 12u);
  EXPECT_EQ(d.num_edges(), 11u);
  EXPECT_EQ(d.num_faces(), 20u);
  EXPECT_EQ(d.num_cells(), 12u);
  EXPECT_EQ(d.hex_of(d.vertex_of(HexHandle(1))), HexHandle(1));

  // The shared quad x = 1: its dual edge joins the two hexes' dual vertices.
  QuadHandle shared;
  for (QuadHandle q : t.quads())
    if (t.num_quad_hexes(q) == 2) shared = q;
  ASSERT_TRUE(shared.is_valid());
  const DualEdgeId middle = d.edge_of(shared);
  EXPECT_EQ(d.quad_of(middle), shared);
  auto ends = d.edge_vertices(middle);
  std::sort(ends.begin(), ends.end());
  EXPECT_EQ(ends[0], d.vertex_of(HexHandle(0)));
  EXPECT_EQ(ends[1], d.vertex_of(HexHandle(1)));

  // A boundary quad's dual edge joins its hex to its own dual vertex.
  for (QuadHandle q : t.quads()) {
    if (q == shared) continue;
    const auto e = d.edge_vertices(d.edge_of(q));
    EXPECT_EQ(d.hex_of(e[0]), t.quad_hexes(q)[0]);
    EXPECT_EQ(d.boundary_quad_of(e[1]), q);
    EXPECT_EQ(d.vertex_of_boundary_quad(q), e[1]);
  }

  // Every edge is on the boundary: every dual 2-cell is a fan. The 4 edges of the shared quad have fans
  // of 3 dual edges with the shared quad's in the middle; the others, fans of 2.
  int fans_of_three = 0;
  for (EdgeHandle e : t.edges()) {
    const DualFaceId f = d.face_of(e);
    EXPECT_EQ(d.edge_of(f), e);
    EXPECT_FALSE(d.face_closed(f));
    const auto around = d.face_edges(f);
    if (around.size() == 3) {
      ++fans_of_three;
      EXPECT_EQ(around[1], middle);
    } else {
      EXPECT_EQ(around.size(), 2u);
    }
  }
  EXPECT_EQ(fans_of_three, 4);

  // Vertex (0,0,0) has 3 edges, vertex (1,0,0) 4: dual 3-cells with 3 and 4 dual 2-cells.
  EXPECT_EQ(d.cell_faces(d.cell_of(VertexHandle(0))).size(), 3u);
  const auto faces = d.cell_faces(d.cell_of(VertexHandle(1)));
  EXPECT_EQ(faces.size(), 4u);
  EXPECT_EQ(d.vertex_of(d.cell_of(VertexHandle(1))), VertexHandle(1));
  for (DualFaceId f : faces) {
    const auto ends_of_edge = t.edge_vertices(d.edge_of(f));
    EXPECT_TRUE(ends_of_edge[0] == VertexHandle(1) || ends_of_edge[1] == VertexHandle(1));
  }
}

TEST(DualComplex, InteriorEdgesHaveClosedCycles) {
  const HexMesh mesh = test::grid(2, 2, 2);
  const HexTopology& t = mesh.topology();
  const DualComplex d = DualComplex::build(t);
  // 8 hexes + 24 boundary quads, 36 quads, 54 edges, 27 vertices.
  EXPECT_EQ(d.num_vertices(), 32u);
  EXPECT_EQ(d.num_edges(), 36u);
  EXPECT_EQ(d.num_faces(), 54u);
  EXPECT_EQ(d.num_cells(), 27u);
  int cycles = 0;
  for (EdgeHandle e : t.edges()) {
    const DualFaceId f = d.face_of(e);
    if (!d.face_closed(f)) continue;
    ++cycles;
    EXPECT_EQ(d.face_edges(f).size(), 4u);  // an interior edge of a 2x2x2 grid has 4 hexes around it
  }
  EXPECT_EQ(cycles, 6);  // the 6 edges at the centre vertex
  EXPECT_EQ(d.cell_faces(d.cell_of(VertexHandle(13))).size(), 6u);
}

}  // namespace
}  // namespace hexdual
