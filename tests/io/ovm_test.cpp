// Tests of the OpenVolumeMesh reader and writer: a real file, exact round trips of the states only this
// format holds (atomic pillows, deleted entities, dangling entities), and errors naming the right line.
#include "hexdual/io/ovm.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "hexdual/mesh/build_hex_mesh.h"
#include "hexdual/topology/hex_reference_element.h"
#include "io_test_helpers.h"
#include "test_support.h"

namespace hexdual {
namespace {

// A unit cube written by hand: faces outward by their halfedges, so the cell lists odd halffaces.
// Line numbers matter to the error tests: vertices on lines 4-11, edges 14-25, faces 28-33, the cell 36.
// clang-format off
const std::vector<std::string> cube_lines = {
    "OVM ASCII", "Vertices", "8",
    "0 0 0", "1 0 0", "1 1 0", "0 1 0", "0 0 1", "1 0 1", "1 1 1", "0 1 1",
    "Edges", "12",
    "0 1", "1 2", "2 3", "3 0", "4 5", "5 6", "6 7", "7 4", "0 4", "1 5", "2 6", "3 7",
    "Faces", "6",
    "4 16 15 23 6", "4 2 20 11 19", "4 0 18 9 17", "4 22 13 21 4", "4 7 5 3 1", "4 8 10 12 14",
    "Polyhedra", "1",
    "6 1 3 5 7 9 11"};
// clang-format on

std::string join(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& line : lines) text += line + "\n";
  return text;
}

// The cube file with line `number` (1-based) replaced.
std::string cube_with_line(std::size_t number, const std::string& replacement) {
  std::vector<std::string> lines = cube_lines;
  lines.at(number - 1) = replacement;
  return join(lines);
}

std::string written(const HexMesh& mesh) {
  std::ostringstream out;
  write_ovm(out, mesh);
  return out.str();
}

HexMesh round_trip(const HexMesh& mesh) { return read_ovm(written(mesh), "round-trip.ovm").mesh; }

// The ParseError line for `text`, or 0 when it reads.
std::size_t error_line(const std::string& text) {
  try {
    (void)read_ovm(text, "bad.ovm");
  } catch (const ParseError& e) {
    return e.line();
  }
  return 0;
}

template <class Span>
bool same_handles(const Span& a, const Span& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end());
}

// Entity by entity: both meshes must be densely numbered (compact a mesh with deletions first).
::testing::AssertionResult same_mesh(const HexMesh& a, const HexMesh& b) {
  const HexTopology& s = a.topology();
  const HexTopology& t = b.topology();
  if (s.num_vertices() != t.num_vertices() || s.num_edges() != t.num_edges() || s.num_quads() != t.num_quads() ||
      s.num_hexes() != t.num_hexes())
    return ::testing::AssertionFailure() << "counts differ";
  for (VertexHandle v : s.vertices())
    if (a.position(v) != b.position(v)) return ::testing::AssertionFailure() << "position of vertex " << v.index();
  for (EdgeHandle e : s.edges())
    if (s.edge_vertices(e) != t.edge_vertices(e)) return ::testing::AssertionFailure() << "edge " << e.index();
  for (QuadHandle q : s.quads())
    if (!same_handles(s.quad_vertices(q), t.quad_vertices(q)) || !same_handles(s.quad_edges(q), t.quad_edges(q)))
      return ::testing::AssertionFailure() << "quad " << q.index();
  for (HexHandle h : s.hexes())
    if (!same_handles(s.hex_vertices(h), t.hex_vertices(h)) || !same_handles(s.hex_quads(h), t.hex_quads(h)))
      return ::testing::AssertionFailure() << "hex " << h.index();
  for (VertexHandle v : s.vertices())
    if (a.vertex_label(v) != b.vertex_label(v)) return ::testing::AssertionFailure() << "label of vertex " << v.index();
  for (HexHandle h : s.hexes())
    if (a.hex_label(h) != b.hex_label(h)) return ::testing::AssertionFailure() << "label of hex " << h.index();
  for (QuadHandle q : s.quads())
    if (a.quad_label(q) != b.quad_label(q)) return ::testing::AssertionFailure() << "label of quad " << q.index();
  return ::testing::AssertionSuccess();
}

double smallest_corner_jacobian(const HexMesh& mesh, HexHandle h) {
  const auto p = mesh.hex_corners(h);
  double smallest = std::numeric_limits<double>::infinity();
  for (int c = 0; c < 8; ++c) {
    const auto& n = reference_hex::corner_neighbours[c];
    Eigen::Matrix3d frame;
    frame << p[n[0]] - p[c], p[n[1]] - p[c], p[n[2]] - p[c];
    smallest = std::min(smallest, frame.determinant());
  }
  return smallest;
}

HexMesh grid(int nx, int ny, int nz) {
  HexMeshSource source;
  auto id = [&](int i, int j, int k) { return static_cast<std::uint32_t>(i + (nx + 1) * (j + (ny + 1) * k)); };
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) source.points.emplace_back(0.1 * i, 1.0 / 3.0 * j, 1e-7 * k + k);
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        source.hexes.push_back({id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k), id(i, j, k + 1),
                                id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1)});
  return build_hex_mesh(source).mesh;
}

using Pillow = test::PillowState;
Pillow make_pillow() { return test::pillow_state(); }

// ---- a real file -----------------------------------------------------------------------------------------

ReadResult read_cylinder() { return read_ovm(test::file_text(test::shared_data() / "real/Cylinder.ovm"), "Cylinder.ovm"); }

TEST(Ovm, CylinderReadsWithTheFileCounts) {
  HEXDUAL_REQUIRE_SHARED_DATA();
  const ReadResult result = read_cylinder();
  EXPECT_EQ(result.report.format, "ovm");
  EXPECT_EQ(result.mesh.topology().num_vertices(), 399u);
  EXPECT_EQ(result.mesh.topology().num_edges(), 1070u);
  EXPECT_EQ(result.mesh.topology().num_quads(), 960u);
  EXPECT_EQ(result.mesh.topology().num_hexes(), 288u);
}

TEST(Ovm, CylinderHexesHavePositiveCornerJacobiansInVtkOrder) {
  HEXDUAL_REQUIRE_SHARED_DATA();
  const HexMesh mesh = read_cylinder().mesh;
  for (HexHandle h : mesh.topology().hexes()) EXPECT_GT(smallest_corner_jacobian(mesh, h), 0.0) << "hex " << h.index();
}

// Each cell's vertex set straight from the file's text, independently of the reader.
std::vector<std::set<std::uint32_t>> cell_vertex_sets(const std::string& text) {
  std::istringstream in(text);
  std::string word;
  std::size_t count = 0;
  in >> word >> word >> word >> count;  // OVM ASCII Vertices N
  for (std::size_t i = 0; i < 3 * count; ++i) in >> word;
  in >> word >> count;
  std::vector<std::array<std::uint32_t, 2>> edges(count);
  for (auto& edge : edges) in >> edge[0] >> edge[1];
  in >> word >> count;
  std::vector<std::set<std::uint32_t>> face_vertices(count);
  for (auto& face : face_vertices) {
    std::size_t k = 0, he = 0;
    in >> k;
    for (std::size_t i = 0; i < k; ++i) {
      in >> he;
      face.insert(edges[he / 2][he % 2]);  // where the halfedge starts
    }
  }
  in >> word >> count;
  std::vector<std::set<std::uint32_t>> cells(count);
  for (auto& cell : cells) {
    std::size_t k = 0, hf = 0;
    in >> k;
    for (std::size_t i = 0; i < k; ++i) {
      in >> hf;
      cell.insert(face_vertices[hf / 2].begin(), face_vertices[hf / 2].end());
    }
  }
  return cells;
}

TEST(Ovm, CylinderHexesMatchTheFileAndRebuildFromVertexLists) {
  HEXDUAL_REQUIRE_SHARED_DATA();
  const std::string text = test::file_text(test::shared_data() / "real/Cylinder.ovm");
  const HexMesh mesh = read_ovm(text, "Cylinder.ovm").mesh;
  const HexTopology& t = mesh.topology();
  const auto file_cells = cell_vertex_sets(text);
  ASSERT_EQ(file_cells.size(), t.num_hexes());
  HexMeshSource source;
  for (VertexHandle v : t.vertices()) source.points.push_back(mesh.position(v));
  for (HexHandle h : t.hexes()) {
    const auto corners = t.hex_vertices(h);
    std::set<std::uint32_t> ours;
    std::array<std::uint32_t, 8> list;
    for (int i = 0; i < 8; ++i) ours.insert(list[i] = corners[i].index());
    std::set<std::uint32_t> from_quads;
    for (QuadHandle q : t.hex_quads(h))
      for (VertexHandle v : t.quad_vertices(q)) from_quads.insert(v.index());
    EXPECT_EQ(ours, from_quads) << "hex " << h.index();
    EXPECT_EQ(ours, file_cells[h.index()]) << "hex " << h.index();
    source.hexes.push_back(list);
  }
  // Built from our corner lists alone, the same faces and edges come back: the VTK order is a true cube order.
  const BuildResult rebuilt = build_hex_mesh(source);
  EXPECT_TRUE(rebuilt.findings.empty());
  EXPECT_EQ(rebuilt.mesh.topology().num_edges(), t.num_edges());
  EXPECT_EQ(rebuilt.mesh.topology().num_quads(), t.num_quads());
  for (HexHandle h : t.hexes())
    for (int f = 0; f < 6; ++f)
      EXPECT_TRUE(same_cycle(t.quad_vertices(t.hex_quads(h)[f]), hex_face_vertices(rebuilt.mesh.topology(), h, f)));
}

TEST(Ovm, CylinderRoundTripsExactly) {
  HEXDUAL_REQUIRE_SHARED_DATA();
  const HexMesh mesh = read_cylinder().mesh;
  EXPECT_TRUE(same_mesh(mesh, round_trip(mesh)));
}

// ---- round trips -------------------------------------------------------------------------------------------

TEST(Ovm, HandWrittenCubeReadsAsThePositiveUnitCube) {
  const HexMesh mesh = read_ovm(join(cube_lines), "cube.ovm").mesh;
  ASSERT_EQ(mesh.topology().num_hexes(), 1u);
  const HexTopology& t = mesh.topology();
  // Listed in local face order, the faces keep it, and the corners come out as the file's vertices 0..7.
  for (int i = 0; i < 8; ++i) EXPECT_EQ(t.hex_vertices(HexHandle(0))[i], VertexHandle(i));
  for (int f = 0; f < 6; ++f) EXPECT_EQ(t.hex_quads(HexHandle(0))[f], QuadHandle(f));
  EXPECT_GT(smallest_corner_jacobian(mesh, HexHandle(0)), 0.0);
  EXPECT_EQ(t.boundary_quads().size(), 6u);
}

TEST(Ovm, HalffacesInAnotherOrderStillGiveAPositiveHex) {
  const HexMesh mesh = read_ovm(cube_with_line(36, "6 5 9 1 11 3 7"), "cube.ovm").mesh;
  ASSERT_EQ(mesh.topology().num_hexes(), 1u);
  EXPECT_GT(smallest_corner_jacobian(mesh, HexHandle(0)), 0.0);
}

TEST(Ovm, GridRoundTripsExactly) {
  const HexMesh mesh = grid(3, 2, 2);
  const HexMesh back = round_trip(mesh);
  EXPECT_TRUE(same_mesh(mesh, back));
  EXPECT_EQ(back.topology().boundary_quads().size(), mesh.topology().boundary_quads().size());
}

TEST(Ovm, PositionsKeepFullPrecision) {
  HexMesh mesh = test::unit_cube();
  mesh.set_position(VertexHandle(3), Vec3(0.1 + 0.2, -1e-300, 1.0 / 3.0));
  mesh.set_position(VertexHandle(5), Vec3(std::nextafter(1.0, 2.0), 6.02214076e23, -0.0));
  EXPECT_TRUE(same_mesh(mesh, round_trip(mesh)));
}

TEST(Ovm, AtomicPillowRoundTripsExactly) {
  const Pillow s = make_pillow();
  const HexMesh back = round_trip(s.mesh);
  EXPECT_TRUE(same_mesh(s.mesh, back));
  const HexTopology& t = back.topology();
  EXPECT_EQ(t.num_quads(), 12u);
  EXPECT_NE(s.q1, s.q2);
  EXPECT_TRUE(same_handles(t.quad_vertices(s.q1), t.quad_vertices(s.q2)));
  EXPECT_TRUE(t.is_boundary(s.q2));
  int shared = 0;
  for (QuadHandle q : t.hex_quads(s.p1)) shared += t.local_face(s.p2, q) >= 0;
  EXPECT_EQ(shared, 5);
  EXPECT_EQ(t.opposite_quad(s.p1, s.q1), t.opposite_quad(s.p2, s.q2));
}

TEST(Ovm, DeletedEntitiesAreLeftOutAndTheRestRenumbered) {
  HexMesh mesh = grid(2, 2, 1);
  const HexHandle gone(1);
  const std::array<QuadHandle, 6> faces = [&] {
    std::array<QuadHandle, 6> q;
    std::copy_n(mesh.topology().hex_quads(gone).begin(), 6, q.begin());
    return q;
  }();
  mesh.delete_hex(gone);
  const auto loose =
      std::find_if(faces.begin(), faces.end(), [&](QuadHandle q) { return mesh.topology().num_quad_hexes(q) == 0; });
  ASSERT_NE(loose, faces.end());
  mesh.delete_quad(*loose);
  const HexMesh back = round_trip(mesh);
  HexMesh dense = mesh;
  dense.compact();
  EXPECT_TRUE(same_mesh(dense, back));
  EXPECT_EQ(back.topology().num_hexes(), 3u);
}

TEST(Ovm, DanglingEntitiesArePreserved) {
  HexMesh mesh = test::unit_cube();
  const VertexHandle far = mesh.add_vertex(Vec3(5, 5, 5));
  mesh.add_vertex(Vec3(6, 6, 6));  // on nothing at all
  mesh.add_edge(VertexHandle(0), far);
  mesh.add_edge(VertexHandle(6), VertexHandle(0));  // a diagonal on no quad
  const auto cube = mesh.topology().hex_quads(HexHandle(0));
  const auto v = mesh.topology().quad_vertices(cube[5]);
  const auto e = mesh.topology().quad_edges(cube[5]);
  mesh.add_quad({v[0], v[1], v[2], v[3]}, {e[0], e[1], e[2], e[3]});  // a second quad on the top, on no hex
  EXPECT_TRUE(same_mesh(mesh, round_trip(mesh)));
}

TEST(Ovm, EmptyMeshRoundTrips) { EXPECT_TRUE(same_mesh(HexMesh(), round_trip(HexMesh()))); }

// Labels travel as OpenVolumeMesh properties, VProp and CProp int "label", written only when not all 0;
// so the lossless format keeps them, through an atomic pillow too.
TEST(Ovm, VertexAndHexLabelsRoundTripAsProperties) {
  HexMesh mesh = test::labelled_grid();
  const std::string text = written(mesh);
  EXPECT_NE(text.find("\nVProp int \"label\"\n"), std::string::npos);
  EXPECT_NE(text.find("\nCProp int \"label\"\n"), std::string::npos);
  EXPECT_TRUE(same_mesh(mesh, round_trip(mesh)));
  EXPECT_EQ(round_trip(mesh).hex_label(HexHandle(3)), 4);
  test::PillowState s = test::pillow_state();
  s.mesh.set_hex_label(s.cube, 9);
  s.mesh.set_hex_label(s.p1, 9);
  s.mesh.set_hex_label(s.p2, 9);
  EXPECT_TRUE(same_mesh(s.mesh, round_trip(s.mesh)));
  EXPECT_EQ(written(test::pillow_state().mesh).find("Prop"), std::string::npos);
}

// Quad labels travel as `FProp int "label"`, one per face of the file: on boundary and interior quads, and
// on each of the two quads of an atomic pillow on the same vertices, which vertex lists could not tell apart.
TEST(Ovm, QuadLabelsRoundTripAsAFaceProperty) {
  HexMesh mesh = test::grid_with_face_labels();
  mesh.set_quad_label(test::quad_between(mesh, HexHandle(0), HexHandle(1)), 99);  // an interior quad
  const std::string text = written(mesh);
  EXPECT_NE(text.find("\nFProp int \"label\"\n"), std::string::npos);
  const HexMesh back = round_trip(mesh);
  EXPECT_TRUE(same_mesh(mesh, back));
  EXPECT_EQ(test::face_labels_by_vertices(back), test::face_labels_by_vertices(mesh));
  test::PillowState s = test::pillow_state();
  s.mesh.set_quad_label(s.q1, 5);
  s.mesh.set_quad_label(s.q2, 6);
  const HexMesh pillow = round_trip(s.mesh);
  EXPECT_TRUE(same_mesh(s.mesh, pillow));
  EXPECT_EQ(pillow.quad_label(s.q1), 5);
  EXPECT_EQ(pillow.quad_label(s.q2), 6);
  s.mesh.set_quad_label(s.q1, 0);
  s.mesh.set_quad_label(s.q2, 0);
  EXPECT_EQ(written(s.mesh).find("FProp"), std::string::npos);  // all 0: nothing written
}

// A hand-written face property: its values label the faces in file order, the kind in any case.
TEST(Ovm, AFacePropertyLabelsTheFacesInFileOrder) {
  std::vector<std::string> lines = cube_lines;
  lines.push_back("fprop int \"label\"");
  for (const char* value : {"0", "3", "0", "-4", "0", "12"}) lines.push_back(value);
  const ReadResult result = read_ovm(join(lines), "cube.ovm");
  const std::array<int, 6> expected{0, 3, 0, -4, 0, 12};
  for (std::uint32_t i = 0; i < 6; ++i) EXPECT_EQ(result.mesh.quad_label(QuadHandle(i)), expected[i]) << i;
  EXPECT_TRUE(result.report.skipped.empty());
  lines.resize(cube_lines.size() + 3);  // a value missing
  EXPECT_EQ(error_line(join(lines)), cube_lines.size() + 4);
}

// ---- leniency ------------------------------------------------------------------------------------------------

TEST(Ovm, BlankLinesCaseAndPropertyBlocksAreTolerated) {
  std::string text = join(cube_lines);
  text.replace(0, 9, "ovm ascii\r\n\n");
  text.replace(text.find("Edges\n12"), 8, "EDGES 12");
  text += "\nVertex_Property\ndouble\n\"weight\"\n0 1 2 3 4 5 6 7\nCell_Property\nint\n\"block\"\n1\n";
  const ReadResult result = read_ovm(text, "cube.ovm");
  EXPECT_TRUE(same_mesh(result.mesh, read_ovm(join(cube_lines), "cube.ovm").mesh));
  EXPECT_EQ(result.report.skipped.size(), 2u);
}

// As OpenVolumeMesh writes and reads them: '#' comment lines anywhere, and property blocks (a header line,
// then one value a line per entity of its kind), read past and reported unless they are the labels.
TEST(Ovm, CommentLinesAndOpenVolumeMeshPropertiesAreReadAndReported) {
  std::vector<std::string> lines = cube_lines;
  lines.insert(lines.begin() + 1, "# written by OpenVolumeMesh");
  lines.insert(lines.begin() + 13, "   # a comment between sections");
  lines.push_back("EProp double \"weight of the edge\"");
  for (int i = 0; i < 12; ++i) lines.push_back("0.5");
  lines.push_back("HFProp vec3d \"normal\"");
  for (int i = 0; i < 12; ++i) lines.push_back("0 0 1");
  lines.push_back("cprop int \"label\"");  // OpenVolumeMesh reads the kind in any case
  lines.push_back("-7");
  lines.push_back("MProp std::string \"author\"");
  lines.push_back("someone");
  const ReadResult result = read_ovm(join(lines), "cube.ovm");
  EXPECT_EQ(result.mesh.topology().num_hexes(), 1u);
  EXPECT_EQ(result.mesh.hex_label(HexHandle(0)), -7);
  const std::map<std::string, std::size_t> skipped{{"ovm EProp double \"weight of the edge\"", 1},
                                                   {"ovm HFProp vec3d \"normal\"", 1},
                                                   {"ovm MProp std::string \"author\"", 1}};
  EXPECT_EQ(result.report.skipped, skipped);
}

TEST(Ovm, BadPropertiesNameTheLine) {
  std::vector<std::string> lines = cube_lines;
  lines.push_back("CProp int \"label\"");  // line 37
  lines.push_back("x");
  EXPECT_EQ(error_line(join(lines)), 38u);
  lines.back() = "3";
  lines.push_back("VProp int \"label\"");  // 8 values declared by the 8 vertices; 2 given
  lines.push_back("1");
  lines.push_back("2");
  EXPECT_EQ(error_line(join(lines)), 42u);
  lines.resize(37);
  lines.back() = "CProp int label";
  EXPECT_EQ(error_line(join(lines)), 37u);
}

// ---- errors, each naming its line --------------------------------------------------------------------------

TEST(Ovm, TruncatedFilesNameTheLine) {
  std::vector<std::string> lines = cube_lines;
  lines.back() = "6 1 3 5";
  EXPECT_EQ(error_line(join(lines)), 36u);
  lines.pop_back();
  EXPECT_EQ(error_line(join(lines)), 35u);  // one polyhedron declared, nothing left to hold it
  lines.resize(20);
  EXPECT_EQ(error_line(join(lines)), 21u);  // the file ends after 7 of the 12 edges
  lines.resize(13);
  EXPECT_EQ(error_line(join(lines)), 13u);  // 12 edges declared and nothing left to hold them
  EXPECT_EQ(error_line(""), 1u);
  EXPECT_EQ(error_line("OVM ASCII\nVertices\n"), 3u);
}

TEST(Ovm, BadCountsNameTheLine) {
  EXPECT_EQ(error_line(cube_with_line(3, "-1")), 3u);
  EXPECT_EQ(error_line(cube_with_line(3, "eight")), 3u);
  EXPECT_EQ(error_line(cube_with_line(3, "99999999999999999999999")), 3u);
  EXPECT_EQ(error_line(cube_with_line(3, "4000000000")), 3u);
  EXPECT_EQ(error_line(cube_with_line(3, "7")), 11u);  // "Edges" expected where the eighth vertex is
  EXPECT_EQ(error_line(cube_with_line(27, "5 1")), 27u);
}

TEST(Ovm, IndicesOutOfRangeNameTheLine) {
  EXPECT_EQ(error_line(cube_with_line(14, "0 8")), 14u);
  EXPECT_EQ(error_line(cube_with_line(14, "0 0")), 14u);  // an edge from a vertex to itself
  EXPECT_EQ(error_line(cube_with_line(28, "4 16 15 23 24")), 28u);
  EXPECT_EQ(error_line(cube_with_line(36, "6 1 3 5 7 9 12")), 36u);
  EXPECT_EQ(error_line(cube_with_line(36, "6 1 3 5 7 9 -1")), 36u);
}

TEST(Ovm, NonQuadFacesAndNonHexCellsNameTheLine) {
  EXPECT_EQ(error_line(cube_with_line(28, "3 16 15 23")), 28u);
  EXPECT_EQ(error_line(cube_with_line(36, "5 1 3 5 7 9")), 36u);
  EXPECT_EQ(error_line(cube_with_line(36, "6 1 3 5 7 9 9")), 36u);   // a face twice
  EXPECT_EQ(error_line(cube_with_line(36, "6 0 3 5 7 9 11")), 36u);  // one face turned the wrong way
}

TEST(Ovm, OpenHalfedgeCycleNamesTheLine) { EXPECT_EQ(error_line(cube_with_line(28, "4 16 15 23 7")), 28u); }

TEST(Ovm, NonFiniteCoordinatesNameTheLine) {
  EXPECT_EQ(error_line(cube_with_line(6, "1 nan 0")), 6u);
  EXPECT_EQ(error_line(cube_with_line(7, "0 1 -inf")), 7u);
  EXPECT_EQ(error_line(cube_with_line(8, "0 0 1e999")), 8u);
  EXPECT_EQ(error_line(cube_with_line(9, "1 0")), 9u);
  EXPECT_EQ(error_line(cube_with_line(9, "1 0 1 1")), 9u);
}

TEST(Ovm, AFaceOnThreeCellsNamesTheFaceAndTheCells) {
  std::vector<std::string> lines = cube_lines;
  lines[34] = "3";
  lines.push_back(lines[35]);
  lines.push_back(lines[35]);
  try {
    (void)read_ovm(join(lines), "three.ovm");
    FAIL() << "expected a ParseError";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.line(), 38u);
    EXPECT_NE(e.message().find("face 0 is on polyhedra 0, 1 and 2"), std::string::npos) << e.what();
  }
}

TEST(Ovm, OtherHeadersAreRejected) {
  EXPECT_EQ(error_line(cube_with_line(1, "OVM BINARY")), 1u);
  EXPECT_EQ(error_line(cube_with_line(2, "Points")), 2u);
  EXPECT_EQ(error_line("\n\nsolid cube\n"), 3u);
}

}  // namespace
}  // namespace hexdual
