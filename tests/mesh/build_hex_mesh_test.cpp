// build_hex_mesh on input that is not a plain conformal mesh: the findings it reports and the quads it
// makes. Expected counts are by hand from the hexes' corner lists.
#include "hexdual/mesh/build_hex_mesh.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>

namespace hexdual {
namespace {

// A column of unit cubes: points (i, j, k) for i, j in {0, 1}, k in 0..levels, numbered 4k + (i, j) in
// VTK order of the square: (0,0), (1,0), (1,1), (0,1).
HexMeshSource column(int levels) {
  HexMeshSource source;
  for (int k = 0; k <= levels; ++k) {
    source.points.emplace_back(0, 0, k);
    source.points.emplace_back(1, 0, k);
    source.points.emplace_back(1, 1, k);
    source.points.emplace_back(0, 1, k);
  }
  return source;
}

std::array<std::uint32_t, 8> cube(std::uint32_t bottom, std::uint32_t top) {
  return {bottom, bottom + 1, bottom + 2, bottom + 3, top, top + 1, top + 2, top + 3};
}

std::set<VertexHandle> vertex_set(const HexTopology& t, QuadHandle q) {
  const auto v = t.quad_vertices(q);
  return {v.begin(), v.end()};
}

std::vector<QuadHandle> quads_on(const HexTopology& t, const std::set<VertexHandle>& vertices) {
  std::vector<QuadHandle> result;
  for (QuadHandle q : t.quads())
    if (vertex_set(t, q) == vertices) result.push_back(q);
  return result;
}

const std::set<VertexHandle> middle_square{VertexHandle(4), VertexHandle(5), VertexHandle(6), VertexHandle(7)};

// No two edges on the same two vertices: the builder makes one edge per pair of hex-edge corners.
void expect_one_edge_per_vertex_pair(const HexTopology& t) {
  std::set<std::pair<VertexHandle, VertexHandle>> pairs;
  for (EdgeHandle e : t.edges()) {
    const auto ends = t.edge_vertices(e);
    EXPECT_TRUE(pairs.emplace(std::min(ends[0], ends[1]), std::max(ends[0], ends[1])).second);
  }
}

// `built` has exactly one finding, with `code`, naming input hex `hex`.
void expect_one_finding(const BuildResult& built, const std::string& code, std::size_t hex) {
  ASSERT_EQ(built.findings.size(), 1u);
  EXPECT_EQ(built.findings[0].code, code);
  EXPECT_EQ(built.findings[0].file_elements, std::vector<std::size_t>{hex});
}

TEST(BuildHexMesh, TwoStackedCubesShareOneQuad) {
  HexMeshSource source = column(2);
  source.hexes = {cube(0, 4), cube(4, 8)};
  const BuildResult built = build_hex_mesh(source);
  const HexTopology& t = built.mesh.topology();
  EXPECT_TRUE(built.findings.empty());
  EXPECT_EQ(t.num_vertices(), 12u);
  EXPECT_EQ(t.num_edges(), 20u);  // 3 squares of 4, 2 levels of 4 verticals
  EXPECT_EQ(t.num_quads(), 11u);
  const std::vector<QuadHandle> middle = quads_on(t, middle_square);
  ASSERT_EQ(middle.size(), 1u);
  EXPECT_EQ(t.num_quad_hexes(middle[0]), 2);
  EXPECT_EQ(t.hex_quads(HexHandle(0))[5], middle[0]);  // z+ of the lower cube
  EXPECT_EQ(t.hex_quads(HexHandle(1))[4], middle[0]);  // z- of the upper one
  expect_one_edge_per_vertex_pair(t);
}

TEST(BuildHexMesh, AFaceOnAThirdHexGetsAQuadOfItsOwn) {
  HexMeshSource source = column(3);
  // The third cube stands on the middle square too, its top at level 3.
  source.hexes = {cube(0, 4), cube(4, 8), cube(4, 12)};
  const BuildResult built = build_hex_mesh(source);
  const HexTopology& t = built.mesh.topology();
  expect_one_finding(built, "face-on-more-than-two-hexes", 2);
  if (built.findings.empty()) return;
  const Finding& finding = built.findings[0];
  EXPECT_EQ(t.num_hexes(), 3u);
  // The third cube adds 4 verticals and 4 top edges, and all 6 of its faces as new quads.
  EXPECT_EQ(t.num_edges(), 28u);
  EXPECT_EQ(t.num_quads(), 17u);
  const std::vector<QuadHandle> middle = quads_on(t, middle_square);
  ASSERT_EQ(middle.size(), 2u);
  const QuadHandle shared = t.hex_quads(HexHandle(0))[5];
  const QuadHandle own = t.hex_quads(HexHandle(2))[4];
  EXPECT_EQ(t.hex_quads(HexHandle(1))[4], shared);
  EXPECT_NE(own, shared);
  EXPECT_EQ(t.num_quad_hexes(shared), 2);
  EXPECT_EQ(t.num_quad_hexes(own), 1);
  EXPECT_EQ(finding.quads, (std::vector<QuadHandle>{shared, own}));
  expect_one_edge_per_vertex_pair(t);
}

// The upper cube's bottom (face 4: corners 0, 3, 2, 1) on the middle square's vertices in another cycle
// than the lower cube's top 4 5 6 7: the same vertex set, not the same face. Two such cycles share two
// opposite sides; the two cases put the side of the lower top first (4 7 5 6: edges 4-7, 7-5, 5-6, 6-4) or
// last (4 6 7 5: 4-6, 6-7, 7-5, 5-4) in the upper face's cycle.
class OtherCycle : public ::testing::TestWithParam<std::array<std::uint32_t, 4>> {};

TEST_P(OtherCycle, IsAnotherQuadWithAFinding) {
  HexMeshSource source = column(2);
  const auto& bottom = GetParam();
  source.hexes = {cube(0, 4), {bottom[0], bottom[1], bottom[2], bottom[3], 8, 9, 10, 11}};
  const BuildResult built = build_hex_mesh(source);
  const HexTopology& t = built.mesh.topology();
  expect_one_finding(built, "face-vertex-order-mismatch", 1);
  if (built.findings.empty()) return;
  const Finding& finding = built.findings[0];
  const std::vector<QuadHandle> middle = quads_on(t, middle_square);
  ASSERT_EQ(middle.size(), 2u);
  const QuadHandle lower_top = t.hex_quads(HexHandle(0))[5];
  const QuadHandle upper_bottom = t.hex_quads(HexHandle(1))[4];
  EXPECT_NE(lower_top, upper_bottom);
  EXPECT_EQ(t.num_quad_hexes(lower_top), 1);
  EXPECT_EQ(t.num_quad_hexes(upper_bottom), 1);
  EXPECT_EQ(finding.quads, (std::vector<QuadHandle>{lower_top, upper_bottom}));
  // The cycles share two sides; the other two of the upper one are diagonals of the lower top: 12 + 8 + 2.
  EXPECT_EQ(t.num_edges(), 22u);
  EXPECT_EQ(t.num_quads(), 12u);
  expect_one_edge_per_vertex_pair(t);
}

INSTANTIATE_TEST_SUITE_P(BuildHexMesh, OtherCycle,
                         ::testing::Values(std::array<std::uint32_t, 4>{4, 6, 5, 7},    // cycle 4 7 5 6
                                           std::array<std::uint32_t, 4>{4, 5, 7, 6}));  // cycle 4 6 7 5

TEST(BuildHexMesh, TheSameCycleReversedIsTheSameFace) {
  HexMeshSource source = column(2);
  // The upper cube mirrored (corners 0-3 listed the other way round): its bottom is the cycle 4 7 6 5,
  // the lower cube's top reversed, which is the same quad.
  source.hexes = {cube(0, 4), {4, 7, 6, 5, 8, 11, 10, 9}};
  const BuildResult built = build_hex_mesh(source);
  const HexTopology& t = built.mesh.topology();
  EXPECT_TRUE(built.findings.empty());
  EXPECT_EQ(t.num_quads(), 11u);
  EXPECT_EQ(quads_on(t, middle_square).size(), 1u);
}

TEST(BuildHexMesh, AHexWithARepeatedCornerIsLeftOutAndTheLabelsFollow) {
  HexMeshSource source = column(3);
  source.hexes = {cube(0, 4), {4, 5, 6, 6, 8, 9, 10, 11}, cube(8, 12)};
  source.hex_labels = {7, 8, 9};
  const BuildResult built = build_hex_mesh(source);
  expect_one_finding(built, "hex-repeated-vertex", 1);
  const HexMesh& mesh = built.mesh;
  ASSERT_EQ(mesh.topology().num_hexes(), 2u);
  EXPECT_EQ(mesh.hex_label(HexHandle(0)), 7);
  EXPECT_EQ(mesh.hex_label(HexHandle(1)), 9);
  EXPECT_EQ(mesh.topology().num_vertices(), 16u);  // one vertex per point, used or not
  EXPECT_EQ(mesh.topology().num_quads(), 12u);     // two separate cubes
}

TEST(BuildHexMesh, FindingsAndNumbersFollowTheFilesNumbering) {
  HexMeshSource source = column(3);
  source.hexes = {cube(0, 4), {4, 5, 6, 6, 8, 9, 10, 11}, cube(8, 12)};
  source.hex_numbers = {"element", 0, {1001, 1017, 1005}};
  source.point_numbers = {"node", 1, {}};
  BuildResult built = build_hex_mesh(source);
  expect_one_finding(built, "hex-repeated-vertex", 1017);
  EXPECT_NE(built.findings[0].message.find("element 1017 of the input"), std::string::npos) << built.findings[0].message;
  // Hex handles 0 and 1 are elements 1001 and 1005; vertex handle 5 is node 6.
  ASSERT_TRUE(built.hex_numbers.covers(1));
  EXPECT_FALSE(built.hex_numbers.covers(2));
  EXPECT_EQ(built.hex_numbers.name(0), "element 1001");
  EXPECT_EQ(built.hex_numbers.name(1), "element 1005");
  EXPECT_EQ(built.vertex_numbers.name(5), "node 6");

  // Numbered by position from 1, as MEDIT does: the hex after the one left out keeps its number 3.
  source.hex_numbers = {"hexahedron", 1, {}};
  built = build_hex_mesh(std::move(source));
  EXPECT_EQ(built.findings[0].file_elements, std::vector<std::uint64_t>{2});
  EXPECT_EQ(built.hex_numbers.name(1), "hexahedron 3");
  EXPECT_EQ(built.vertex_numbers.name(0), "node 1");

  // Numbers that run on by one keep no list.
  HexMeshSource tagged = column(2);
  tagged.hexes = {cube(0, 4), cube(4, 8)};
  tagged.hex_numbers = {"element", 0, {7, 8}};
  EXPECT_EQ(without_a_list_if_consecutive(tagged.hex_numbers, 2).numbers.size(), 0u);
  const BuildResult consecutive = build_hex_mesh(tagged);
  EXPECT_TRUE(consecutive.hex_numbers.numbers.empty());
  EXPECT_EQ(consecutive.hex_numbers.name(1), "element 8");
  // They number the hexes and points the file had, not those an edit adds.
  EXPECT_FALSE(consecutive.hex_numbers.covers(2));
  ASSERT_EQ(tagged.points.size(), 12u);
  EXPECT_TRUE(consecutive.vertex_numbers.covers(11));
  EXPECT_FALSE(consecutive.vertex_numbers.covers(12));
}

TEST(BuildHexMesh, NumbersOfTheWrongLengthAreRefused) {
  HexMeshSource source = column(1);
  source.hexes = {cube(0, 4)};
  source.hex_numbers = {"element", 0, {1, 2}};
  EXPECT_THROW((void)build_hex_mesh(source), std::invalid_argument);
  source.hex_numbers = {"element", 0, {7}};
  source.point_numbers = {"node", 0, {1, 2, 3}};
  EXPECT_THROW((void)build_hex_mesh(source), std::invalid_argument);
}

TEST(BuildHexMesh, ALongBarGrowsBeyondTheCubeShapedReservation) {
  // 1 x 1 x 50: 5 quads per hex plus one, where a cube-shaped mesh has about 3.
  const int n = 50;
  HexMeshSource source = column(n);
  for (int k = 0; k < n; ++k) source.hexes.push_back(cube(4 * k, 4 * (k + 1)));
  const BuildResult built = build_hex_mesh(source);
  const HexTopology& t = built.mesh.topology();
  EXPECT_TRUE(built.findings.empty());
  EXPECT_EQ(t.num_quads(), 5u * n + 1);
  EXPECT_EQ(t.num_edges(), 4u * (n + 1) + 4u * n);
  for (int k = 0; k + 1 < n; ++k)
    EXPECT_EQ(t.hex_quads(HexHandle(k))[5], t.hex_quads(HexHandle(k + 1))[4]) << "level " << k + 1;
}

TEST(BuildHexMesh, MovingTheSourceGivesTheSameMesh) {
  HexMeshSource source = column(2);
  source.hexes = {cube(0, 4), cube(4, 8)};
  source.point_labels.assign(source.points.size(), 0);
  source.point_labels[5] = 3;
  source.hex_labels = {1, 2};
  const HexMeshSource kept = source;
  const BuildResult copied = build_hex_mesh(kept);
  const BuildResult moved = build_hex_mesh(std::move(source));
  const HexTopology& t = moved.mesh.topology();
  ASSERT_EQ(t.num_vertices(), kept.points.size());
  for (VertexHandle v : t.vertices()) {
    EXPECT_EQ(moved.mesh.position(v), kept.points[v.index()]);
    EXPECT_EQ(moved.mesh.vertex_label(v), kept.point_labels[v.index()]);
    EXPECT_EQ(copied.mesh.position(v), kept.points[v.index()]);
  }
  EXPECT_EQ(moved.mesh.hex_label(HexHandle(1)), 2);
  EXPECT_EQ(t.num_quads(), copied.mesh.topology().num_quads());
  for (HexHandle h : t.hexes())
    for (int f = 0; f < 6; ++f) EXPECT_EQ(t.hex_quads(h)[f], copied.mesh.topology().hex_quads(h)[f]);
}

}  // namespace
}  // namespace hexdual
