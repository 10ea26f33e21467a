// Tests of the Abaqus .inp reader and writer: nodes and bricks, other elements skipped, continuation lines,
// named sets as labels, the brick sides S1-S6 (checked against the face table of Abaqus's manual by the
// faces' positions), an Abaqus/CAE part with a placed instance, round trips, and bad input.
#include "hexdual/io/abaqus.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <sstream>
#include <string>
#include <vector>

#include "io_test_helpers.h"
#include "test_support.h"

namespace hexdual {
namespace {

using test::expect_parse_error;
using test::replace_line;

// Two unit cubes in a row (x in [0,1] and [1,2]), sparse node numbers, a tet and a 20-node brick.
const std::string two_bricks =
    "*HEADING\n"                                    // 1
    "two bricks, a tet and a 20-node brick\n"       // 2
    "** a comment\n"                                // 3
    "*NODE, NSET=ALLNODES\n"                        // 4
    "10, 0., 0., 0.\n"                              // 5
    "20, 1., 0., 0.\n"                              // 6
    "30, 2., 0., 0.\n"                              // 7
    "40, 0., 1., 0.\n"                              // 8
    "50, 1., 1., 0.\n"                              // 9
    "60, 2., 1., 0.\n"                              // 10
    "70, 0., 0., 1.\n"                              // 11
    "80, 1., 0., 1.\n"                              // 12
    "90, 2., 0., 1.\n"                              // 13
    "100, 0., 1., 1.\n"                             // 14
    "110, 1., 1., 1.\n"                             // 15
    "120, 2.e0, +1.0, 1\n"                          // 16
    "*Element, type=C3D8R, elset=Left\n"            // 17
    "7, 10, 20, 50, 40, 70, 80, 110, 100\n"         // 18
    "*ELEMENT, TYPE=C3D8, ELSET=RIGHT\n"            // 19
    "3, 20, 30, 60, 50,\n"                          // 20
    "   80, 90, 120, 110\n"                         // 21
    "*ELEMENT, TYPE=C3D4\n"                         // 22
    "5, 10, 20, 40, 70\n"                           // 23
    "*ELEMENT, TYPE=C3D20R\n"                       // 24
    "9, 10, 20, 50, 40, 70, 80, 110, 100, 10, 20, 50, 40, 70, 80, 110,\n"  // 25
    "100, 10, 20, 50, 40\n"                         // 26
    "*MATERIAL, NAME=STEEL\n"                       // 27
    "*ELASTIC\n"                                    // 28
    "210000., 0.3\n";                               // 29

// The corners of the unit cube, numbered 1-8 in VTK's (and Abaqus's C3D8) order.
const std::string unit_cube_nodes =
    "*NODE\n1, 0, 0, 0\n2, 1, 0, 0\n3, 1, 1, 0\n4, 0, 1, 0\n5, 0, 0, 1\n6, 1, 0, 1\n7, 1, 1, 1\n8, 0, 1, 1\n";

// The unit cube as one C3D8 brick (11 lines).
const std::string cube = unit_cube_nodes + "*ELEMENT, TYPE=C3D8\n1, 1, 2, 3, 4, 5, 6, 7, 8\n";

std::vector<Vec3> corner_positions(const HexMesh& mesh, HexHandle h) {
  std::vector<Vec3> corners;
  for (VertexHandle v : mesh.topology().hex_vertices(h)) corners.push_back(mesh.position(v));
  return corners;
}

Vec3 centre(const HexMesh& mesh, QuadHandle q) {
  Vec3 sum = Vec3::Zero();
  for (VertexHandle v : mesh.topology().quad_vertices(q)) sum += mesh.position(v);
  return sum / 4;
}

// The label of the quad whose centre is `at`, or nullopt when there is none.
std::optional<int> label_of_quad_at(const HexMesh& mesh, const Vec3& at) {
  for (QuadHandle q : mesh.topology().quads())
    if ((centre(mesh, q) - at).norm() < 1e-12) return mesh.quad_label(q);
  return std::nullopt;
}

TEST(Abaqus, ReadsNodesAndBricksAndSkipsOtherElements) {
  const ReadResult result = read_abaqus(two_bricks, "two.inp");
  EXPECT_EQ(result.report.format, "abaqus");
  const HexMesh& mesh = result.mesh;
  ASSERT_EQ(mesh.topology().num_vertices(), 12u);
  ASSERT_EQ(mesh.topology().num_hexes(), 2u);
  const std::vector<Vec3> left{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  EXPECT_EQ(corner_positions(mesh, HexHandle(0)), left);  // element 7, first in the file
  std::vector<Vec3> right = left;
  for (Vec3& p : right) p.x() += 1;
  EXPECT_EQ(corner_positions(mesh, HexHandle(1)), right);  // element 3, its nodes over two lines
  EXPECT_EQ(mesh.position(VertexHandle(11)), Vec3(2, 1, 1));  // "2.e0, +1.0, 1"
  // 2 hexes sharing one face: 20 edges, 11 quads (hand count).
  EXPECT_EQ(mesh.topology().num_edges(), 20u);
  EXPECT_EQ(mesh.topology().num_quads(), 11u);
  const std::map<std::string, std::size_t> skipped{{"abaqus element type C3D4", 1},
                                                   {"abaqus element type C3D20R", 1},
                                                   {"abaqus keywords without mesh data", 2}};
  EXPECT_EQ(result.report.skipped, skipped);
}

TEST(Abaqus, CoordinatesMayHaveFortransDExponent) {
  const ReadResult result = read_abaqus(replace_line(two_bricks, 15, "110, 1.D0, 10.0d-1, 0.1D+1"), "d.inp");
  EXPECT_EQ(result.mesh.position(VertexHandle(10)), Vec3(1, 1, 1));
  expect_parse_error(read_abaqus, replace_line(two_bricks, 15, "110, 1.Q0, 1, 1"), 15, "'1.Q0' is not a coordinate");
  expect_parse_error(read_abaqus, replace_line(two_bricks, 15, "110, D, 1, 1"), 15, "'D' is not a coordinate");
  expect_parse_error(read_abaqus, replace_line(two_bricks, 15, "110, 1D999, 1, 1"), 15, "'1D999' is not a coordinate");
}

TEST(Abaqus, NodesAndElementsKeepTheirNumbersForReports) {
  const ReadResult result = read_abaqus(two_bricks, "two.inp");
  EXPECT_EQ(result.report.hex_numbers.name(0), "element 7");
  EXPECT_EQ(result.report.hex_numbers.name(1), "element 3");
  EXPECT_EQ(result.report.vertex_numbers.name(0), "node 10");
  EXPECT_EQ(result.report.vertex_numbers.name(11), "node 120");
  // A brick with a repeated node is left out and named by its number.
  const ReadResult bad = read_abaqus(replace_line(two_bricks, 18, "7, 10, 20, 50, 50, 70, 80, 110, 100"), "bad.inp");
  ASSERT_EQ(bad.mesh.topology().num_hexes(), 1u);
  EXPECT_EQ(bad.report.hex_numbers.name(0), "element 3");
  ASSERT_EQ(bad.report.findings.size(), 2u);  // and that C3D8R and C3D8 become one type
  EXPECT_EQ(bad.report.findings[0].code, "abaqus-brick-types");
  EXPECT_NE(bad.report.findings[1].message.find("element 7 of the input"), std::string::npos) << bad.report.findings[1].message;
  EXPECT_EQ(bad.report.findings[1].file_elements, std::vector<std::uint64_t>{7});
}

TEST(Abaqus, NamedSetsBecomeLabelsAndTheSmallestSetWins) {
  const std::string text = two_bricks +
                           "*ELSET, ELSET=EALL\n7, 3\n"
                           "*ELSET, ELSET=LABEL_7\n3\n"
                           "*NSET, NSET=BOTTOM, GENERATE\n10, 60, 10\n"
                           "*NSET, NSET=_HELPER, INTERNAL\n10\n"
                           "*ELSET, ELSET=BOTH\nLEFT, RIGHT\n";
  const ReadResult result = read_abaqus(text, "sets.inp");
  const HexMesh& mesh = result.mesh;
  // Element sets: Left {7} = 1, RIGHT {3} = 2, EALL = 3, LABEL_7 = 7, BOTH = 4. Element 3 is in RIGHT and
  // LABEL_7, both of one element: the later in the file wins.
  EXPECT_EQ(mesh.hex_label(HexHandle(0)), 1);
  EXPECT_EQ(mesh.hex_label(HexHandle(1)), 7);
  // Node sets: ALLNODES = 1, BOTTOM (the 6 nodes at z = 0) = 2; _HELPER is internal.
  for (VertexHandle v : mesh.topology().vertices())
    EXPECT_EQ(mesh.vertex_label(v), mesh.position(v).z() == 0 ? 2 : 1) << "vertex " << v.index();
  // Only the sets whose labels some entity kept, with what they label.
  const std::map<std::string, int> named{{"node set ALLNODES (vertices)", 1}, {"node set BOTTOM (vertices)", 2},
                                         {"element set Left (hexes)", 1}};
  EXPECT_EQ(result.report.named_labels, named);
  std::vector<std::string> overlaps;  // the start of each overlap warning
  for (const Finding& f : result.report.findings)
    if (f.code == "abaqus-overlapping-sets") overlaps.push_back(f.message.substr(0, f.message.find(';')));
  // RIGHT, EALL and BOTH keep no hex: a writer could not write them, which is said (review: an ELSET=ALL
  // over two material sets vanished from every output without a word).
  const std::vector<std::string> expected{
      "2 hexes are in several labelled sets (one is in EALL and BOTH)",
      "sets RIGHT, EALL, BOTH: each of their hexes kept the label of a smaller set (or a later one as large), so no "
      "file written from this mesh holds them",
      "6 vertices are in several labelled sets (one is in ALLNODES and BOTTOM)"};
  EXPECT_EQ(overlaps, expected);
}

// A unit cube with one surface per side: by Abaqus's face table S1 = nodes 1-2-3-4 (z = 0), S2 = 5-8-7-6
// (z = 1), S3 = 1-5-6-2 (y = 0), S4 = 2-6-7-3 (x = 1), S5 = 3-7-8-4 (y = 1), S6 = 4-8-5-1 (x = 0).
TEST(Abaqus, BrickSidesLabelTheQuadsOfAbaqussFaceTable) {
  std::string text =
      unit_cube_nodes +
      "*ELEMENT, TYPE=C3D8\n1, 1, 2, 3, 4, 5, 6, 7, 8\n"
      "*ELSET, ELSET=CUBE\n1\n"
      "*SURFACE, NAME=LABEL_1\n1, S1\n"
      "*SURFACE, TYPE=ELEMENT, NAME=LABEL_2\nCUBE, S2\n";
  for (int side = 3; side <= 6; ++side) text += fmt::format("*Surface, name=label_{}\n1, s{}\n", side, side);
  text += "*SURFACE, TYPE=NODE, NAME=NODES\n1, 1.0\n";
  const ReadResult result = read_abaqus(text, "cube.inp");
  const HexMesh& mesh = result.mesh;
  EXPECT_EQ(label_of_quad_at(mesh, {0.5, 0.5, 0}), 1);
  EXPECT_EQ(label_of_quad_at(mesh, {0.5, 0.5, 1}), 2);
  EXPECT_EQ(label_of_quad_at(mesh, {0.5, 0, 0.5}), 3);
  EXPECT_EQ(label_of_quad_at(mesh, {1, 0.5, 0.5}), 4);
  EXPECT_EQ(label_of_quad_at(mesh, {0.5, 1, 0.5}), 5);
  EXPECT_EQ(label_of_quad_at(mesh, {0, 0.5, 0.5}), 6);
  EXPECT_EQ(mesh.hex_label(HexHandle(0)), 7);  // CUBE: element sets and surfaces are numbered together
  EXPECT_EQ(result.report.skipped.at("abaqus surfaces of TYPE=NODE"), 1u);
  EXPECT_TRUE(result.report.findings.empty());  // every side goes around its quad
}

// Gmsh's way: boundary faces as 4-node elements (CPS4, S4R) in element sets; a quad in no set is skipped.
TEST(Abaqus, ElementSetsOfQuadElementsLabelTheirFaces) {
  const std::string text =
      unit_cube_nodes +
      "*ELEMENT, TYPE=CPS4, ELSET=Bottom\n11, 1, 4, 3, 2\n"
      "*ELEMENT, TYPE=S4R, ELSET=Top\n12, 5, 6, 7, 8\n"
      "*ELEMENT, TYPE=S4\n13, 1, 2, 6, 5\n"
      "*ELEMENT, TYPE=C3D8, ELSET=Volume\n1, 1, 2, 3, 4, 5, 6, 7, 8\n"
      "*ELSET, ELSET=Walls\nBottom, Top\n";
  const ReadResult result = read_abaqus(text, "quads.inp");
  const HexMesh& mesh = result.mesh;
  // Element sets in file order: Bottom = 1, Top = 2, Volume = 3, Walls = 4; Bottom and Top are smaller.
  EXPECT_EQ(label_of_quad_at(mesh, {0.5, 0.5, 0}), 1);
  EXPECT_EQ(label_of_quad_at(mesh, {0.5, 0.5, 1}), 2);
  EXPECT_EQ(label_of_quad_at(mesh, {0.5, 0, 0.5}), 0);  // element 13 is in no set
  EXPECT_EQ(mesh.hex_label(HexHandle(0)), 3);
  EXPECT_EQ(result.report.skipped.at("abaqus quad elements in no element set"), 1u);
  const std::map<std::string, int> named{{"element set Bottom (quads)", 1}, {"element set Top (quads)", 2},
                                         {"element set Volume (hexes)", 3}};
  EXPECT_EQ(result.report.named_labels, named);
  ASSERT_EQ(result.report.findings.size(), 2u);  // Bottom and Top are in Walls too, which keeps none
  EXPECT_EQ(result.report.findings[0].code, "abaqus-overlapping-sets");
  EXPECT_NE(result.report.findings[0].message.find("2 faces are in several"), std::string::npos);
  EXPECT_EQ(result.report.findings[1].code, "abaqus-overlapping-sets");
  EXPECT_EQ(result.report.findings[1].message,
            "set Walls: each of its faces kept the label of a smaller set (or a later one as large), so no file "
            "written from this mesh holds it");
}

// As Abaqus/CAE writes a model: a part, an instance of it translated by (10, 0, 0) and then turned by 90
// degrees about the vertical axis through (10, 0, 0), a reference point at assembly level, sets at
// assembly level, an internal element set for a surface, and the analysis keywords.
const std::string cae_model =
    "*Heading\n** Job name: Job-1 Model name: Model-1\n"
    "*Part, name=Block\n*Node\n"
    "      1,           0.,           0.,           0.\n      2,           1.,           0.,           0.\n"
    "      3,           1.,           1.,           0.\n      4,           0.,           1.,           0.\n"
    "      5,           0.,           0.,           1.\n      6,           1.,           0.,           1.\n"
    "      7,           1.,           1.,           1.\n      8,           0.,           1.,           1.\n"
    "*Element, type=C3D8R\n1, 1, 2, 3, 4, 5, 6, 7, 8\n"
    "*Nset, nset=Set-1, generate\n 1,  8,  1\n*Elset, elset=Set-1, generate\n 1,  1,  1\n"
    "** Section: Section-1\n*Solid Section, elset=Set-1, material=Steel\n,\n*End Part\n"
    "*Assembly, name=Assembly\n*Instance, name=Block-1, part=Block\n"
    "          10.,           0.,           0.\n"
    "          10.,           0.,           0.,          10.,           0.,           1.,          90.\n"
    "*End Instance\n*Node\n      1,          0.,           0.,           5.\n*Nset, nset=RP\n 1,\n"
    "*Nset, nset=Fixed, instance=Block-1\n 1, 4, 5, 8\n"
    "*Elset, elset=_Top_S2, internal, instance=Block-1\n 1,\n*Surface, type=ELEMENT, name=Top\n_Top_S2, S2\n"
    "*End Assembly\n*Material, name=Steel\n*Elastic\n210000., 0.3\n"
    "*Step, name=Step-1\n*Static\n*Boundary\nFixed, ENCASTRE\n*End Step\n";

TEST(Abaqus, ReadsAnAbaqusCaeModelWithItsInstancePlaced) {
  const ReadResult result = read_abaqus(cae_model, "cae.inp");
  const HexMesh& mesh = result.mesh;
  ASSERT_EQ(mesh.topology().num_vertices(), 8u);
  ASSERT_EQ(mesh.topology().num_hexes(), 1u);
  // (x, y, z) -> (10 - y, x, z): translated to (10 + x, y, z), then turned about x = 10, y = 0.
  const auto placed = [](double x, double y, double z) { return Vec3(10 - y, x, z); };
  const double corners[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  for (std::uint32_t v = 0; v < 8; ++v)
    EXPECT_LT((mesh.position(VertexHandle(v)) - placed(corners[v][0], corners[v][1], corners[v][2])).norm(), 1e-12) << v;
  // Set-1 (all nodes) = 1 and Fixed (nodes 1, 4, 5, 8: the part's x = 0 side) = 2; RP holds the
  // assembly's reference point, which is skipped.
  for (std::uint32_t v = 0; v < 8; ++v) EXPECT_EQ(mesh.vertex_label(VertexHandle(v)), corners[v][0] == 0 ? 2 : 1) << v;
  EXPECT_EQ(mesh.hex_label(HexHandle(0)), 1);
  // Top: side S2 (the part's z = 1), numbered after the element set Set-1.
  EXPECT_EQ(label_of_quad_at(mesh, placed(0.5, 0.5, 1)), 2);
  const std::map<std::string, int> named{{"node set Set-1 (vertices)", 1}, {"node set Fixed (vertices)", 2},
                                         {"element set Set-1 (hexes)", 1}, {"surface Top (quads)", 2}};
  EXPECT_EQ(result.report.named_labels, named);
  EXPECT_EQ(result.report.skipped.at("abaqus nodes at assembly level"), 1u);
  EXPECT_EQ(result.report.skipped.at("abaqus keywords without mesh data"), 7u);
}

// *INCLUDE puts a file's lines in its place (here inside *NODE's data); INPUT= on *ELEMENT reads its data
// from a file; errors there name the included file and its line.
TEST(Abaqus, IncludedFilesAreReadInPlace) {
  std::map<std::string, std::string> files{
      {"first_nodes.inp", "1, 0, 0, 0\n2, 1, 0, 0\n3, 1, 1, 0\n4, 0, 1, 0\n"},
      {"more.inp", "** the top\n5, 0, 0, 1\n6, 1, 0, 1\n7, 1, 1, 1\n8, 0, 1, 1\n*NSET, NSET=TOP\n5, 6, 7, 8\n"},
      {"bricks.inp", "1, 1, 2, 3, 4, 5, 6, 7, 8\n"},
      {"itself.inp", "*INCLUDE, INPUT=itself.inp\n"}};
  ReadOptions options;
  options.open_included = [&](const std::string& name) {
    const auto found = files.find(name);
    if (found == files.end()) throw std::runtime_error("cannot open '" + name + "' for reading");
    return found->second;
  };
  const std::string main = "*NODE\n*INCLUDE, INPUT=first_nodes.inp\n*Include, input=more.inp\n"
                           "*ELEMENT, TYPE=C3D8, INPUT=bricks.inp\n*ELSET, ELSET=ALL\n1\n";
  const ReadResult result = read_abaqus(main, "main.inp", options);
  ASSERT_EQ(result.mesh.topology().num_hexes(), 1u);
  EXPECT_EQ(result.mesh.position(VertexHandle(6)), Vec3(1, 1, 1));
  EXPECT_EQ(result.mesh.vertex_label(VertexHandle(6)), 1);  // TOP, from more.inp
  EXPECT_EQ(result.mesh.vertex_label(VertexHandle(0)), 0);
  EXPECT_EQ(result.mesh.hex_label(HexHandle(0)), 1);

  const auto expect_error = [&](const std::string& text, const std::string& source, std::size_t line, const std::string& fragment) {
    try {
      (void)read_abaqus(text, "main.inp", options);
      ADD_FAILURE() << "no ParseError for " << fragment;
    } catch (const ParseError& error) {
      EXPECT_EQ(error.source(), source) << error.what();
      EXPECT_EQ(error.line(), line) << error.what();
      EXPECT_NE(std::string(error.what()).find(fragment), std::string::npos) << error.what();
    }
  };
  files["bricks.inp"] = "1, 1, 2, 3, 4, 5, 6, 7, 9\n";
  expect_error(main, "bricks.inp", 1, "element 1: node 9 is not defined");
  files["more.inp"] = "** the top\n5, 0, 0, 1\n6, 1, 0, 1\n7, 1, 1, 1\n1, 0, 1, 1\n";
  expect_error(main, "more.inp", 5, "node 1 is defined twice (first on line 1 of first_nodes.inp)");
  expect_error("*NODE\n*INCLUDE, INPUT=missing.inp\n", "main.inp", 2, "*INCLUDE, INPUT=missing.inp: cannot open 'missing.inp'");
  expect_error("*NODE\n*INCLUDE, INPUT=itself.inp\n", "itself.inp", 1, "nested more than 16 deep");
  expect_error("*NODE\n*INCLUDE\n", "main.inp", 2, "*INCLUDE without INPUT=");
  // Nine small files each including the next ten times would open a billion files.
  for (int i = 1; i <= 8; ++i) {
    std::string text;
    for (int j = 0; j < 10; ++j) text += fmt::format("*INCLUDE, INPUT=f{}.inp\n", i + 1);
    files[fmt::format("f{}.inp", i)] = text;
  }
  files["f9.inp"] = "** leaf\n";
  expect_error(cube + "*INCLUDE, INPUT=f1.inp\n", "f8.inp", 6, "more than 1000 files opened");
  // A byte order mark, a continued or blank-spaced *INCLUDE line, a quoted name.
  files["sets.inp"] = "\xEF\xBB\xBF*ELSET, ELSET=STEEL\n1\n";
  files["with space.inp"] = "*NSET, NSET=ONE\n1\n";
  const ReadResult more = read_abaqus(cube + "*MATERIAL, NAME=M\n*INCLUDE,\n INPUT=sets.inp\n* include, input=\"with space.inp\"\n",
                                      "main.inp", options);
  EXPECT_EQ(more.mesh.hex_label(HexHandle(0)), 1);
  EXPECT_EQ(more.mesh.vertex_label(VertexHandle(0)), 1);
}

TEST(Abaqus, RoundTripKeepsPointsHexesAndAllLabels) {
  HexMesh mesh = test::grid_with_face_labels();
  // An interior quad labelled too (an internal surface).
  for (QuadHandle q : mesh.topology().quads())
    if (mesh.topology().num_quad_hexes(q) == 2) {
      mesh.set_quad_label(q, 11);
      break;
    }
  std::ostringstream out;
  write_abaqus(out, mesh);
  EXPECT_NE(out.str().find("*SURFACE, TYPE=ELEMENT, NAME=LABEL_-2\n"), std::string::npos);
  const ReadResult back = read_abaqus(out.str(), "round.inp");
  test::expect_same_mesh(mesh, back.mesh);
  EXPECT_EQ(test::face_labels_by_vertices(back.mesh), test::face_labels_by_vertices(mesh));
  EXPECT_TRUE(back.report.skipped.empty());
  EXPECT_TRUE(back.report.named_labels.empty());
  EXPECT_TRUE(back.report.findings.empty());
}

TEST(Abaqus, WritesTheNumbersItIsGivenWhereTheyCanNumber) {
  const ReadResult read = read_abaqus(two_bricks, "two.inp");
  WriteOptions keep;
  keep.vertex_numbers = read.report.vertex_numbers;
  keep.hex_numbers = read.report.hex_numbers;
  std::ostringstream out;
  write_abaqus(out, read.mesh, keep);
  // Node 10 is the first, element 7 the first brick, over the file's node numbers.
  EXPECT_NE(out.str().find("*NODE\n10, 0, 0, 0\n20, 1, 0, 0\n"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("\n7, 10, 20, 50, 40, 70, 80, 110, 100\n3, 20, 30, 60, 50, 80, 90, 120, 110\n"),
            std::string::npos) << out.str();
  const ReadResult back = read_abaqus(out.str(), "back.inp");
  test::expect_same_mesh(read.mesh, back.mesh);
  EXPECT_EQ(back.report.hex_numbers.numbers, read.report.hex_numbers.numbers);

  // A vertex made since gets the number after the largest, 121.
  HexMesh grown = read.mesh;
  grown.add_vertex(Vec3(5, 5, 5));
  std::ostringstream more;
  write_abaqus(more, grown, keep);
  EXPECT_NE(more.str().find("\n121, 5, 5, 5\n"), std::string::npos) << more.str();

  // A position marked FileNumbers::none has no number (an element made since): it is numbered after the
  // largest, 8, and the none is not taken for a number.
  WriteOptions one_unnumbered = keep;
  one_unnumbered.hex_numbers.numbers = {7, FileNumbers::none};
  std::ostringstream after;
  write_abaqus(after, read.mesh, one_unnumbered);
  EXPECT_NE(after.str().find("\n7, 10, 20, 50, 40, 70, 80, 110, 100\n8, 20, 30, 60, 50, 80, 90, 120, 110\n"),
            std::string::npos) << after.str();

  // Numbers that repeat, or a 0, cannot number: then 1, 2, ...
  for (const std::vector<std::uint64_t>& bad : {std::vector<std::uint64_t>{4, 4}, std::vector<std::uint64_t>{0, 9}}) {
    WriteOptions repeated = keep;
    repeated.hex_numbers.numbers = bad;
    std::ostringstream dense;
    write_abaqus(dense, read.mesh, repeated);
    EXPECT_NE(dense.str().find("*ELEMENT, TYPE=C3D8\n1, 10, 20, 50, 40, 70, 80, 110, 100\n2, "), std::string::npos)
        << dense.str();
  }
}

// The largest 64-bit number means "no number" inside hexdual (FileNumbers::none), so a file may not give it:
// it is refused by name rather than quietly renumbered.
TEST(Abaqus, ANumberOf2To64Minus1IsRefused) {
  std::string deck = two_bricks;
  const std::size_t at = deck.find("\n7, ");
  ASSERT_NE(at, std::string::npos);
  deck.replace(at, 4, "\n18446744073709551615, ");
  try {
    (void)read_abaqus(deck, "big.inp");
    ADD_FAILURE() << "element 18446744073709551615 was read";
  } catch (const ParseError& error) {
    EXPECT_NE(std::string(error.what()).find("element number 18446744073709551615 is too large"), std::string::npos)
        << error.what();
  }
  deck.replace(deck.find("\n18446744073709551615, "), 23, "\n18446744073709551614, ");
  EXPECT_EQ(read_abaqus(deck, "big.inp").report.hex_numbers.number(0), 18446744073709551614u);
}

TEST(Abaqus, WritesAnEmptyMesh) {
  std::ostringstream out;
  write_abaqus(out, HexMesh());
  EXPECT_EQ(out.str(), "*HEADING\nhexdual: 0 nodes, 0 hexes\n*NODE\n*ELEMENT, TYPE=C3D8\n");
}

TEST(Abaqus, BadInputNamesTheLine) {
  const auto read = [](const std::string& text, const std::string& source, const ReadOptions& options) {
    return read_abaqus(text, source, options);
  };
  expect_parse_error(read, replace_line(two_bricks, 18, "7, 10, 20, 50, 40, 70, 80, 110, 999"), 18, "node 999 is not defined");
  expect_parse_error(read, replace_line(two_bricks, 6, "10, 1., 0., 0."), 6, "node 10 is defined twice (first on line 5)");
  expect_parse_error(read, replace_line(two_bricks, 20, "7, 20, 30, 60, 50,"), 20, "element 7 is defined twice (first on line 18)");
  expect_parse_error(read, replace_line(two_bricks, 7, "30, 2., abc, 0."), 7, "'abc' is not a coordinate");
  expect_parse_error(read, replace_line(two_bricks, 7, "30, nan, 0, 0"), 7, "not finite");
  expect_parse_error(read, replace_line(two_bricks, 18, "7, 10, 20, 50, 40, 70, 80, 110"), 18, "lists 7 nodes, not 8");
  expect_parse_error(read, replace_line(two_bricks, 18, "7, 10, 20, 50, 40, 70, 80, 110, 100, 5"), 18, "lists 9 nodes, not 8");
  expect_parse_error(read, replace_line(two_bricks, 18, "0, 10, 20, 50, 40, 70, 80, 110, 100"), 18, "'0' is no element number");
  expect_parse_error(read, replace_line(two_bricks, 17, "*Element"), 17, "*ELEMENT without TYPE=");
  expect_parse_error(read, replace_line(two_bricks, 1, "1, 2, 3"), 1, "data before any keyword");
  expect_parse_error(read, replace_line(two_bricks, 27, "*INCLUDE, INPUT=mesh.inp"), 27,
                     "*INCLUDE, INPUT=mesh.inp: the file is not followed here");
  expect_parse_error(read, replace_line(two_bricks, 4, "*NODE, SYSTEM=C"), 4, "only rectangular coordinates");
  expect_parse_error(read, replace_line(two_bricks, 4, "*NODE, INPUT=nodes.inp"), 4, "INPUT=");
  expect_parse_error(read, two_bricks + "*NSET, NSET=X, GENERATE\n1, 99999999999, 1\n", 31, "larger than the file");
  expect_parse_error(read, two_bricks + "*ELSET, ELSET=X\nNOSUCH\n", 31, "'NOSUCH' is no element set defined before");
  std::string quadrupling = two_bricks + "*ELSET, ELSET=A\n7\n";  // each line quadruples A
  for (int i = 0; i < 40; ++i) quadrupling += "A, A\n";
  expect_parse_error(read, quadrupling, 38, "more entries than a file of this size can mean");
  expect_parse_error(read, std::string(""), 0, "no *NODE or *ELEMENT in the model or a part");
  expect_parse_error(read, std::string("*HEADING\nnot a mesh\n"), 0, "no *NODE or *ELEMENT in the model or a part");
  // An empty part and a reference point at assembly level: still no mesh.
  expect_parse_error(read, std::string("*Part, name=P\n*End Part\n*Assembly, name=A\n*Node\n1, 0., 0., 0.\n"
                                       "*End Assembly\n"),
                     0, "no *NODE or *ELEMENT in the model or a part");
  expect_parse_error(read, std::string("\x01\x02\xff*NODE\n\x7f"), 1, "data before any keyword");
  const std::size_t end_part = cae_model.find("*End Part");
  expect_parse_error(read, cae_model.substr(0, end_part) + "*End Part\n*Part, name=Other\n" + cae_model.substr(end_part + 10),
                     23, "a second part 'Other' (the first, 'Block', is on line 3)");
  const std::size_t end_instance = cae_model.find("*End Instance");
  expect_parse_error(read, cae_model.substr(0, end_instance) + "*End Instance\n*Instance, name=B2, part=Block\n" +
                               cae_model.substr(end_instance + 14),
                     28, "a second instance 'B2' (the first is on line 24)");
  std::string unknown_part = cae_model;
  unknown_part.replace(unknown_part.find("part=Block"), 10, "part=Wheel");
  expect_parse_error(read, unknown_part, 24, "*INSTANCE of part 'Wheel'");
}


// ---- corner cases a review found -----------------------------------------------------------------------

bool has_finding(const ReadResult& result, const std::string& code) {
  return std::any_of(result.report.findings.begin(), result.report.findings.end(),
                     [&](const Finding& f) { return f.code == code; });
}

TEST(Abaqus, AbbreviatedKeywordsParametersAndContinuedKeywordLines) {
  // Abaqus reads keywords and parameters from their first letters, and a keyword line ending in a comma
  // goes on on the next line.
  const ReadResult result = read_abaqus(unit_cube_nodes + "*ELEM, TYPE=C3D8,\n  ELSET=EALL\n1, 1, 2, 3, 4, 5, 6, 7, 8\n"
                                        "*NSET, NSET=A, GEN\n1, 8, 3\n", "abbreviated.inp");
  ASSERT_EQ(result.mesh.topology().num_hexes(), 1u);
  EXPECT_EQ(result.mesh.hex_label(HexHandle(0)), 1);  // EALL
  for (std::uint32_t v = 0; v < 8; ++v) EXPECT_EQ(result.mesh.vertex_label(VertexHandle(v)), v % 3 == 0 ? 1 : 0) << v;  // 1, 4, 7
}

TEST(Abaqus, GenerateRangesAtTheLargestNumbersEnd) {
  // first + step would wrap past 2^64: the range is counted, not stepped through.
  const ReadResult result = read_abaqus(cube + "*NSET, NSET=A, GENERATE\n18446744073709551610, 18446744073709551615, 4\n", "wrap.inp");
  EXPECT_TRUE(has_finding(result, "abaqus-set-member-missing"));
}

TEST(Abaqus, NodeSetsOfElementSetsAndSetsNamingInstanceSets) {
  const ReadResult nodes = read_abaqus(cube + "*ELSET, ELSET=E1\n1\n*NSET, NSET=NE1, ELSET=E1\n", "nodes_of.inp");
  for (std::uint32_t v = 0; v < 8; ++v) EXPECT_EQ(nodes.mesh.vertex_label(VertexHandle(v)), 1) << v;
  // Node sets of a large element set count against the entries a file of its size may hold.
  std::string many = cube + "*ELSET, ELSET=ALL, GENERATE\n1, 300\n";  // lines 12-13
  for (int i = 0; i < 20; ++i) many += fmt::format("*NSET, NSET=N{}, ELSET=ALL\n", i);
  const auto read = [](const std::string& text, const std::string& source, const ReadOptions& options) {
    return read_abaqus(text, source, options);
  };
  expect_parse_error(read, many, 17, "more entries than a file of this size can mean");  // the 4th
  // At assembly level: a set of the same name as a part set is another set, and a set without INSTANCE=
  // that names an instance's set labels what that set holds.
  std::string model = cae_model;
  model.replace(model.find("*Nset, nset=RP\n 1,\n"), 17,
                "*Nset, nset=Set-1\n 1,\n*Elset, elset=Both\nBlock-1.Set-1\n*Nset, nset=Corner\nBlock-1.7\n");
  const ReadResult result = read_abaqus(model, "cae.inp");
  for (std::uint32_t v = 0; v < 8; ++v) EXPECT_NE(result.mesh.vertex_label(VertexHandle(v)), 0) << v;  // the part's Set-1
  EXPECT_EQ(result.report.named_labels.at("element set Both (hexes)"), result.mesh.hex_label(HexHandle(0)));
  EXPECT_EQ(result.mesh.vertex_label(VertexHandle(6)), result.report.named_labels.at("node set Corner (vertices)"));
}

TEST(Abaqus, QuotedNamesKeepTheirCaseAndSpaces) {
  const ReadResult result = read_abaqus(cube + "*ELSET, ELSET=\"My Set\"\n1\n*SURFACE, NAME=S\n\"My Set\", S1\n"
                                        "*NSET, NSET=\"top\"\n5, 6\n*NSET, NSET=\"TOP\"\n7, 8\n", "quoted.inp");
  EXPECT_EQ(label_of_quad_at(result.mesh, {0.5, 0.5, 0}), result.report.named_labels.at("surface S (quads)"));
  EXPECT_EQ(result.report.named_labels.at("node set top (vertices)"), 1);
  EXPECT_EQ(result.report.named_labels.at("node set TOP (vertices)"), 2);
}

TEST(Abaqus, QuadLabelsOfElementSetsAndSurfacesNeverCollide) {
  const ReadResult result = read_abaqus(cube + "*ELEMENT, TYPE=S4R, ELSET=Inlet\n2, 1, 4, 3, 2\n*SURFACE, NAME=LABEL_1\n1, S2\n", "collide.inp");
  EXPECT_EQ(label_of_quad_at(result.mesh, {0.5, 0.5, 1}), 1);
  EXPECT_EQ(label_of_quad_at(result.mesh, {0.5, 0.5, 0}), 2);
}

TEST(Abaqus, GmshEntitySetsYieldToItsPhysicalGroups) {
  // As gmsh writes a physical surface "walls" of two elementary surfaces: each is smaller, yet "walls" wins.
  const ReadResult result = read_abaqus(cube + "*ELEMENT, TYPE=CPS4, ELSET=Surface1\n11, 1, 4, 3, 2\n"
                                        "*ELEMENT, TYPE=CPS4, ELSET=Surface2\n12, 5, 6, 7, 8\n*ELSET, ELSET=walls\n11, 12\n", "gmsh.inp");
  const int walls = result.report.named_labels.at("element set walls (quads)");
  EXPECT_EQ(walls, 1);  // the entity sets keep nothing and get no number
  EXPECT_EQ(label_of_quad_at(result.mesh, {0.5, 0.5, 0}), walls);
  EXPECT_EQ(label_of_quad_at(result.mesh, {0.5, 0.5, 1}), walls);
  EXPECT_FALSE(has_finding(result, "abaqus-overlapping-sets"));  // yielding is no overlap
}

TEST(Abaqus, OtherElementsAreOneLineAndOddInputIsNamed) {
  const ReadResult beams = read_abaqus(cube + "*ELEMENT, TYPE=B31\n2, 1, 2,\n3, 2, 3\n", "beams.inp");
  EXPECT_EQ(beams.report.skipped.at("abaqus element type B31"), 2u);
  const ReadResult marked = read_abaqus("\xEF\xBB\xBF" + replace_line(cube, 2, "+1, 0, 0, 0"), "bom.inp");
  EXPECT_EQ(marked.mesh.topology().num_hexes(), 1u);
  const auto read = [](const std::string& text, const std::string& source, const ReadOptions& options) {
    return read_abaqus(text, source, options);
  };
  expect_parse_error(read, unit_cube_nodes + "*ELEMENT, TYPE=C3D4\n1, 1, 2, 3, 5\n", 0, "none of the file's 1 elements is an 8-node brick: not a hex mesh");
  expect_parse_error(read, cube + "*SURFACE, NAME=S\n1, S7\n", 13, "S7 is no side");
  expect_parse_error(read, cube + "*SURFACE, NAME=S\n, S1\n", 13, "names an element or an element set first");
  // A quad element that is no face of a brick: its label is dropped, and so is its name.
  const ReadResult far = read_abaqus(replace_line(cube, 9, "8, 0, 1, 1\n9, 5, 5, 5\n10, 6, 5, 5\n11, 6, 6, 5\n12, 5, 6, 5") +
                                     "*ELEMENT, TYPE=S4R, ELSET=FAR\n2, 9, 10, 11, 12\n", "far.inp");
  EXPECT_TRUE(far.report.named_labels.empty());
  EXPECT_TRUE(has_finding(far, "face-not-on-mesh"));
  expect_parse_error(read, "*SYSTEM\n10, 0, 0\n" + cube, 1, "*SYSTEM makes or moves nodes");
  expect_parse_error(read, cube + "*ELGEN, ELSET=ALL\n1, 2, 4, 1\n", 12, "*ELGEN makes or moves");
  std::string rotated_first = cae_model;
  rotated_first.replace(rotated_first.find("          10.,           0.,           0.\n"), 42, "");
  expect_parse_error(read, rotated_first, 25, "a translation (3 numbers) and a rotation (7 numbers)");
  // Finite in the file, infinite once the instance is placed.
  std::string overflow = cae_model;
  overflow.replace(overflow.find("          10.,           0.,           0.\n"), 42, "1.7e308, 0, 0\n");
  overflow.replace(overflow.find("      2,           1.,"), 22, "      2,      1.7e308,");
  expect_parse_error(read, overflow, 0, "node 2 has a coordinate that is not finite");
  std::string mesh_in_instance = cae_model;
  mesh_in_instance.replace(mesh_in_instance.find("*End Instance"), 13, "*Node\n9, 0, 0, 0\n*End Instance");
  expect_parse_error(read, mesh_in_instance, 27, "*NODE inside *INSTANCE");
}

}  // namespace
}  // namespace hexdual

namespace hexdual {
namespace {

// An empty mesh is written as empty *NODE and *ELEMENT sections, which read back as an empty mesh.
TEST(Abaqus, AnEmptyMeshReadsBack) {
  std::ostringstream out;
  write_abaqus(out, HexMesh{}, WriteOptions{});
  const ReadResult back = read_abaqus(out.str(), "empty.inp");
  EXPECT_EQ(back.mesh.topology().num_vertices(), 0u);
  EXPECT_EQ(back.mesh.topology().num_hexes(), 0u);
}

// Sets are written under the names given for their labels: bare when Abaqus can take them so, else in
// quotes, unless another set of the kind has them (case-blind) or they read back as another label (LABEL_n
// means label n to the reader): then as LABEL_n, with a warning that says why.
TEST(Abaqus, SetsAreWrittenUnderTheNamesGiven) {
  WriteOptions options;
  options.label_names.hexes = {{1, "steel part"}, {2, "Steel"}, {3, "STEEL"}, {4, "LABEL_9"}};
  options.label_names.vertices = {{10, "FIXED"}, {11, "label_x"}, {12, "a, b"}, {13, "LABEL_13"}};
  std::vector<std::string> warnings;
  options.warning = [&](const std::string& message) { warnings.push_back(message); };
  std::ostringstream out;
  write_abaqus(out, test::labelled_grid(), options);  // hexes labelled 1..4, vertex labels 0..22
  const std::string text = out.str();
  for (const char* set : {"*ELSET, ELSET=\"steel part\"\n", "*ELSET, ELSET=Steel\n", "*ELSET, ELSET=LABEL_3\n",
                          "*ELSET, ELSET=LABEL_4\n", "*NSET, NSET=FIXED\n", "*NSET, NSET=label_x\n",
                          "*NSET, NSET=LABEL_12\n", "*NSET, NSET=LABEL_13\n"})
    EXPECT_NE(text.find(set), std::string::npos) << set;
  EXPECT_NE(text.find("*ELEMENT, TYPE=C3D8\n"), std::string::npos);
  const std::vector<std::string> expected{
      "the node set labelled 12 is named 'a, b', but Abaqus cannot hold it: written as LABEL_12",
      "the element set labelled 3 is named 'STEEL', but another set has it too (Abaqus names are case-blind): "
      "written as LABEL_3",
      "the element set labelled 4 is named 'LABEL_9', but it would read back as another label: written as LABEL_4"};
  EXPECT_EQ(warnings, expected);  // LABEL_13 for label 13 is the name it gets anyway: no warning
  const ReadResult back = read_abaqus(text, "named.inp");
  EXPECT_EQ(back.report.hex_element_type, "C3D8");
  std::set<std::string> hex_names;
  for (const auto& [label, name] : back.report.label_names.hexes) hex_names.insert(name);
  EXPECT_EQ(hex_names, (std::set<std::string>{"steel part", "Steel"}));
  EXPECT_EQ(back.report.label_names.vertices.size(), 2u);
}

}  // namespace
}  // namespace hexdual

namespace hexdual {
namespace {

// Reduced integration (C3D8R), incompatible modes (C3D8I): the analyst's choice, kept when the file gives
// all its bricks one type; several types are a warning, and C3D8 is written.
TEST(Abaqus, TheBricksElementTypeIsKept) {
  const auto deck = [](const std::string& types) {
    std::string text = "*NODE\n";
    for (int k = 0; k < 2; ++k)
      for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 3; ++i) text += fmt::format("{}, {}, {}, {}\n", 1 + i + 3 * j + 6 * k, i, j, k);
    const std::string first = "1, 1, 2, 5, 4, 7, 8, 11, 10\n", second = "2, 2, 3, 6, 5, 8, 9, 12, 11\n";
    const auto comma = types.find(',');
    if (comma == std::string::npos) return text + "*ELEMENT, TYPE=" + types + "\n" + first + second;
    return text + "*ELEMENT, TYPE=" + types.substr(0, comma) + "\n" + first + "*ELEMENT, TYPE=" + types.substr(comma + 1) +
           "\n" + second;
  };
  const ReadResult reduced = read_abaqus(deck("c3d8r"), "r.inp");
  EXPECT_EQ(reduced.report.hex_element_type, "C3D8R");
  WriteOptions options;
  options.hex_element_type = reduced.report.hex_element_type;
  std::ostringstream out;
  write_abaqus(out, reduced.mesh, options);
  EXPECT_NE(out.str().find("*ELEMENT, TYPE=C3D8R\n"), std::string::npos);
  const ReadResult mixed = read_abaqus(deck("C3D8R,C3D8I"), "m.inp");
  EXPECT_TRUE(mixed.report.hex_element_type.empty());
  EXPECT_TRUE(has_finding(mixed, "abaqus-brick-types"));
  options.hex_element_type = "C3D4";  // not a brick: C3D8
  std::ostringstream plain;
  write_abaqus(plain, reduced.mesh, options);
  EXPECT_NE(plain.str().find("*ELEMENT, TYPE=C3D8\n"), std::string::npos);
}

}  // namespace
}  // namespace hexdual
