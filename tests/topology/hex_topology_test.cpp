// Tests of the topology kernel: incidences, the states the dual operations leave, deletion and compaction.
#include "hexdual/topology/hex_topology.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "hexdual/mesh/build_hex_mesh.h"
#include "hexdual/topology/hex_reference_element.h"
#include "test_support.h"

namespace hexdual {
namespace {

// The atomic-pillow state (tests/test_support.h), built by hand without vertex look-ups.
using test::PillowState;
PillowState make_pillow_state() { return test::pillow_state(); }

TEST(HexTopology, PillowStateIsHeldExactly) {
  PillowState s = make_pillow_state();
  const HexTopology& t = s.mesh.topology();
  // Counts by hand: 8+4 vertices, 12+8 edges, 6+6 quads, 3 hexes (operations.md: AP adds 4, 8, 6, 2).
  EXPECT_EQ(t.num_vertices(), 12u);
  EXPECT_EQ(t.num_edges(), 20u);
  EXPECT_EQ(t.num_quads(), 12u);
  EXPECT_EQ(t.num_hexes(), 3u);
  // Q1 and Q2: distinct quads on the same vertices and the same edges.
  EXPECT_NE(s.q1, s.q2);
  EXPECT_TRUE(std::equal(t.quad_edges(s.q1).begin(), t.quad_edges(s.q1).end(), t.quad_edges(s.q2).begin()));
  EXPECT_EQ(t.quad_hexes(s.q1)[0], s.cube);
  EXPECT_EQ(t.quad_hexes(s.q1)[1], s.p1);
  EXPECT_TRUE(t.is_boundary(s.q2));
  // P1 and P2 share 5 quads.
  int shared = 0;
  for (QuadHandle q : t.hex_quads(s.p1)) shared += t.local_face(s.p2, q) >= 0;
  EXPECT_EQ(shared, 5);
  // Opposite quads in the pillow hexes: Q1 -> top <- Q2.
  EXPECT_EQ(t.opposite_quad(s.p1, s.q1), t.opposite_quad(s.p2, s.q2));
  // Boundary: the cube's 5 other faces and Q2.
  EXPECT_EQ(t.boundary_quads().size(), 6u);
}

TEST(HexTopology, EdgeStarWalksCyclesAndFans) {
  PillowState s = make_pillow_state();
  const HexTopology& t = s.mesh.topology();
  // The cube's top edge 4-5 carries: the cube's y- face, Q1, Q2, and the pillow side (4,5,9,8).
  const EdgeHandle e45 = t.quad_edges(s.q1)[0];
  const EdgeStar star = t.edge_star(e45);
  EXPECT_FALSE(star.closed);
  EXPECT_TRUE(star.complete);
  ASSERT_EQ(star.quads.size(), 4u);
  EXPECT_EQ(star.hexes.size(), 3u);
  // The fan runs boundary quad -> cube -> Q1 -> P1 -> side -> P2 -> Q2 (or reversed).
  EXPECT_TRUE(t.is_boundary(star.quads.front()));
  EXPECT_TRUE(t.is_boundary(star.quads.back()));
  // An inner pillow edge 8-9 is interior: P1 and P2 around it, a cycle of two quads.
  const QuadHandle top = t.opposite_quad(s.p1, s.q1);
  const EdgeStar inner = t.edge_star(t.quad_edges(top)[0]);
  EXPECT_TRUE(inner.closed);
  EXPECT_EQ(inner.quads.size(), 2u);
  EXPECT_EQ(inner.hexes.size(), 2u);
}

TEST(HexTopology, EdgeStarIntoAReusedStarStartsAfresh) {
  PillowState s = make_pillow_state();
  const HexTopology& t = s.mesh.topology();
  const EdgeHandle fan_edge = t.quad_edges(s.q1)[0];
  const EdgeHandle cycle_edge = t.quad_edges(t.opposite_quad(s.p1, s.q1))[0];
  EdgeStar reused;
  t.edge_star(cycle_edge, reused);
  EXPECT_TRUE(reused.closed);
  t.edge_star(fan_edge, reused);  // after a cycle: not closed, and only the fan's entities
  const EdgeStar fresh = t.edge_star(fan_edge);
  EXPECT_EQ(reused.closed, fresh.closed);
  EXPECT_EQ(reused.complete, fresh.complete);
  EXPECT_EQ(reused.quads, fresh.quads);
  EXPECT_EQ(reused.hexes, fresh.hexes);
  EXPECT_FALSE(reused.closed);
  EXPECT_EQ(reused.quads.size(), 4u);
}

TEST(HexTopology, QueriesOnAGrid) {
  HexMeshSource source;
  // 2 x 1 x 1 hexes: points (i, j, k) for i in 0..2, j, k in 0..1.
  auto id = [](int i, int j, int k) { return static_cast<std::uint32_t>(i + 3 * (j + 2 * k)); };
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 3; ++i) source.points.emplace_back(i, j, k);
  for (int i = 0; i < 2; ++i)
    source.hexes.push_back({id(i, 0, 0), id(i + 1, 0, 0), id(i + 1, 1, 0), id(i, 1, 0), id(i, 0, 1),
                            id(i + 1, 0, 1), id(i + 1, 1, 1), id(i, 1, 1)});
  const BuildResult built = build_hex_mesh(source);
  const HexTopology& t = built.mesh.topology();
  EXPECT_TRUE(built.findings.empty());
  EXPECT_EQ(t.num_vertices(), 12u);
  EXPECT_EQ(t.num_edges(), 20u);
  EXPECT_EQ(t.num_quads(), 11u);
  EXPECT_EQ(t.num_hexes(), 2u);
  EXPECT_EQ(t.boundary_quads().size(), 10u);
  // The shared face is hex 0's x+ face and hex 1's x- face; chords pass straight through it.
  const QuadHandle shared = t.hex_quads(HexHandle(0))[1];
  EXPECT_EQ(t.hex_quads(HexHandle(1))[0], shared);
  EXPECT_EQ(t.other_hex(shared, HexHandle(0)), HexHandle(1));
  EXPECT_EQ(t.opposite_quad(HexHandle(1), shared), t.hex_quads(HexHandle(1))[1]);
  // The middle vertex (1,0,0) is on both hexes and on 4 edges (x-, x+, y, z).
  EXPECT_EQ(t.hexes_at_vertex(VertexHandle(id(1, 0, 0))).size(), 2u);
  EXPECT_EQ(t.edges_at_vertex(VertexHandle(id(1, 0, 0))).size(), 4u);
  // A sheet step: in the shared face, the edge opposite its bottom edge is its top edge.
  const auto sides = t.quad_edges(shared);
  EXPECT_EQ(t.opposite_edge(shared, sides[0]), sides[2]);
}

TEST(HexTopology, FindEdgeAndTheEdgesAtAVertex) {
  HexTopology t;
  const VertexHandle a = t.add_vertex(), b = t.add_vertex(), c = t.add_vertex();
  const EdgeHandle ab = t.add_edge(a, b), cb = t.add_edge(c, b);
  EXPECT_EQ(t.find_edge(a, b), ab);
  EXPECT_EQ(t.find_edge(b, a), ab);
  EXPECT_EQ(t.find_edge(b, c), cb);
  EXPECT_EQ(t.find_edge(c, b), cb);
  EXPECT_FALSE(t.find_edge(a, c).is_valid());
  EXPECT_EQ(t.edges_at_vertex(b).size(), 2u);
  EXPECT_TRUE(t.edges_at_vertex(a).to_vector() == std::vector<EdgeHandle>{ab});
  // side(): which end links the edge into the vertex's list (b is end 1 of ab and end 1 of cb).
  for (auto it = t.edges_at_vertex(b).begin(); it != t.edges_at_vertex(b).end(); ++it)
    EXPECT_EQ(t.edge_vertices(*it)[it.side()], b);
  t.delete_edge(ab);
  EXPECT_FALSE(t.find_edge(a, b).is_valid());
  EXPECT_TRUE(t.edges_at_vertex(a).empty());
}

TEST(HexTopology, DeleteAndCompactKeepHandlesUntilCompaction) {
  HexMesh mesh = test::unit_cube();
  const HexHandle h(0);
  const QuadHandle top = mesh.topology().hex_quads(h)[5];
  EXPECT_THROW(mesh.delete_quad(top), TopologyError);  // still on the hex: refused, nothing changed
  EXPECT_EQ(mesh.topology().num_quads(), 6u);
  mesh.delete_hex(h);
  mesh.delete_quad(top);
  EXPECT_FALSE(mesh.topology().is_alive(top));
  EXPECT_EQ(mesh.topology().num_hexes(), 0u);
  EXPECT_EQ(mesh.topology().num_quads(), 5u);
  const Vec3 last = mesh.position(VertexHandle(7));
  const CompactionMap map = mesh.compact();
  EXPECT_EQ(mesh.topology().quad_capacity(), 5u);
  EXPECT_FALSE(map.quads[top.index()].is_valid());
  EXPECT_EQ(mesh.position(map.vertices[7]), last);
}

TEST(HexTopology, RefusesBrokenEdits) {
  HexTopology t;
  const VertexHandle a = t.add_vertex();
  const VertexHandle b = t.add_vertex();
  EXPECT_THROW(t.add_edge(a, a), TopologyError);
  EXPECT_THROW(t.add_edge(a, VertexHandle(7)), TopologyError);
  const EdgeHandle ab = t.add_edge(a, b);
  EXPECT_THROW(t.delete_vertex(a), TopologyError);
  EXPECT_EQ(t.num_vertices(), 2u);
  EXPECT_EQ(t.num_edges(), 1u);
  t.delete_edge(ab);
  t.delete_vertex(a);
  EXPECT_EQ(t.num_vertices(), 1u);
}

}  // namespace
}  // namespace hexdual

namespace hexdual {
namespace {

// For every face, the re-listed corners put that face at the bottom and keep the hex positively oriented:
// checked on the unit cube by the sign of the triple product at corner 0, computed here by hand.
TEST(HexReference, FrameOnFaceIsAProperRotation) {
  const std::array<std::array<double, 3>, 8> cube{{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                                   {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}};
  for (int face = 0; face < 6; ++face) {
    const auto frame = reference_hex::frame_on_face(face);
    std::array<int, 8> sorted = frame;
    std::sort(sorted.begin(), sorted.end());
    EXPECT_EQ(sorted, (std::array<int, 8>{0, 1, 2, 3, 4, 5, 6, 7})) << "face " << face;
    // The bottom four are exactly the face's corners.
    for (int i = 0; i < 4; ++i)
      EXPECT_NE(std::find(reference_hex::face_corners[face].begin(), reference_hex::face_corners[face].end(), frame[i]),
                reference_hex::face_corners[face].end());
    auto vec = [&](int from, int to) {
      return std::array<double, 3>{cube[frame[to]][0] - cube[frame[from]][0], cube[frame[to]][1] - cube[frame[from]][1],
                                   cube[frame[to]][2] - cube[frame[from]][2]};
    };
    const auto a = vec(0, 1), b = vec(0, 3), c = vec(0, 4);
    const double det = a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
                       a[2] * (b[0] * c[1] - b[1] * c[0]);
    EXPECT_DOUBLE_EQ(det, 1.0) << "face " << face;
  }
}

TEST(HexTopology, ReplaceHexQuadMovesTheHexToTheNewQuad) {
  HexMesh mesh = test::unit_cube();
  const HexHandle h(0);
  const QuadHandle top = mesh.topology().hex_quads(h)[5];
  const auto v = mesh.topology().quad_vertices(top);
  const auto e = mesh.topology().quad_edges(top);
  const QuadHandle copy = mesh.add_quad(v, {e[0], e[1], e[2], e[3]});
  const QuadHandle bottom = mesh.topology().hex_quads(h)[4];
  EXPECT_THROW(mesh.replace_hex_quad(h, 4, copy), TopologyError);  // wrong face: nothing changes
  EXPECT_EQ(mesh.topology().hex_quads(h)[4], bottom);
  EXPECT_EQ(mesh.topology().num_quad_hexes(copy), 0);
  mesh.replace_hex_quad(h, 5, copy);
  EXPECT_EQ(mesh.topology().hex_quads(h)[5], copy);
  EXPECT_EQ(mesh.topology().num_quad_hexes(top), 0);
  EXPECT_EQ(mesh.topology().quad_hexes(copy)[0], h);
}

}  // namespace
}  // namespace hexdual
