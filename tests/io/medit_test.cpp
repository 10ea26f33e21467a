// Tests of the MEDIT .mesh reader and writer: round trips, the real cinolib files, skipped sections, and
// bad input giving a ParseError at the right line.
#include "hexdual/io/medit.h"

#include <gtest/gtest.h>

#include <map>
#include <set>
#include <sstream>

#include "io_test_helpers.h"
#include "test_support.h"

namespace hexdual {
namespace {

using test::expect_parse_error;
using test::replace_line;

const std::string cube_mesh =
    "MeshVersionFormatted 1\n"   // 1
    "Dimension 3\n"              // 2
    "Vertices\n"                 // 3
    "8\n"                        // 4
    "0 0 0 1\n"                  // 5
    "1 0 0 1\n"                  // 6
    "1 1 0 1\n"                  // 7
    "0 1 0 1\n"                  // 8
    "0 0 1 2\n"                  // 9
    "1 0 1 2\n"                  // 10
    "1 1 1 2\n"                  // 11
    "0 1 1 2\n"                  // 12
    "Hexahedra\n"                // 13
    "1\n"                        // 14
    "1 2 3 4 5 6 7 8 7\n"        // 15
    "End\n";                     // 16

TEST(Medit, ReadsACube) {
  const ReadResult result = read_medit(cube_mesh, "cube.mesh");
  EXPECT_EQ(result.report.format, "medit");
  EXPECT_EQ(result.mesh.topology().num_vertices(), 8u);
  EXPECT_EQ(result.mesh.topology().num_hexes(), 1u);
  EXPECT_EQ(result.mesh.topology().num_quads(), 6u);
  EXPECT_EQ(result.mesh.hex_label(HexHandle(0)), 7);
  EXPECT_EQ(result.mesh.vertex_label(VertexHandle(4)), 2);
  EXPECT_EQ(result.mesh.position(VertexHandle(2)), Vec3(1, 1, 0));
  EXPECT_TRUE(result.report.skipped.empty());
  // MEDIT numbers from 1.
  EXPECT_EQ(result.report.vertex_numbers.name(0), "vertex 1");
  EXPECT_EQ(result.report.hex_numbers.name(0), "hexahedron 1");
}

TEST(Medit, KeywordsAnyCaseCountsOnTheirOwnLinesCommentsAndSkippedSections) {
  const std::string text =
      "# a comment\nmeshversionformatted\n2\nDIMENSION\n3\n"
      "Vertices 8 # eight\n0 0 0 0\n1 0 0 0\n1 1 0 0\n0 1 0 0\n0 0 1 0\n1 0 1 0\n1 1 1 0\n0 1 1 0\n"
      "Edges\n2\n1 2 0\n2 3 0\n"
      "Quadrilaterals 2\n1 2 3 4 5\n5 6 7 8 5\n"
      "Corners 1\n1\nRidges\n1 2\n"
      "hexahedra\n1\n1 2 3 4 5 6 7 8 0\n"
      "Triangles 1\n1 2 3 0\nEND\n";
  const ReadResult result = read_medit(text, "t.mesh");
  EXPECT_EQ(result.mesh.topology().num_hexes(), 1u);
  // The two Quadrilaterals are the hex's bottom and top faces: their refs label those quads.
  EXPECT_FALSE(result.report.skipped.contains("medit Quadrilaterals"));
  int labelled = 0;
  for (QuadHandle q : result.mesh.topology().quads()) labelled += result.mesh.quad_label(q) == 5;
  EXPECT_EQ(labelled, 2);
  EXPECT_EQ(result.report.skipped.at("medit Edges"), 2u);
  EXPECT_EQ(result.report.skipped.at("medit Corners"), 1u);
  EXPECT_EQ(result.report.skipped.at("medit Ridges"), 1u);
  EXPECT_EQ(result.report.skipped.at("medit Triangles"), 1u);
}

// MEDIT's string sections and geometry links, and one Hexahedra section per cell block as meshio writes
// them: all read, the hexes of later sections numbered after the earlier ones.
TEST(Medit, StringSectionsGeometryLinksAndSeveralHexahedraSectionsAreRead) {
  const std::string text =
      "MeshVersionFormatted 2\nIdentifier\n\"block # of two\"\nGeometry \"box.meshb\"\nDimension 3\n"
      "Vertices 12\n0 0 0 1\n1 0 0 1\n1 1 0 1\n0 1 0 1\n0 0 1 1\n1 0 1 1\n1 1 1 1\n0 1 1 1\n"
      "2 0 0 2\n2 1 0 2\n2 0 1 2\n2 1 1 2\n"
      "Hexahedra 1\n1 2 3 4 5 6 7 8 4\n"
      "VertexOnGeometricVertex 1\n1 1\nVertexOnGeometricEdge 1\n2 1 0.5\nVertexOnGeometricTriangle 1\n3 1 0.5 0.5\n"
      "RequiredHexahedra 1\n1\nTetrahedra 0\n"
      "Hexahedra\n1\n2 9 10 3 6 11 12 7 9\nEnd\n";
  const ReadResult result = read_medit(text, "blocks.mesh");
  ASSERT_EQ(result.mesh.topology().num_hexes(), 2u);
  EXPECT_EQ(result.mesh.hex_label(HexHandle(0)), 4);
  EXPECT_EQ(result.mesh.hex_label(HexHandle(1)), 9);
  EXPECT_EQ(result.mesh.topology().hex_vertices(HexHandle(1))[1], VertexHandle(8));
  const std::map<std::string, std::size_t> skipped{{"medit Identifier", 1},
                                                   {"medit Geometry", 1},
                                                   {"medit VertexOnGeometricVertex", 1},
                                                   {"medit VertexOnGeometricEdge", 1},
                                                   {"medit VertexOnGeometricTriangle", 1},
                                                   {"medit RequiredHexahedra", 1}};
  EXPECT_EQ(result.report.skipped, skipped);
  expect_parse_error(read_medit, "MeshVersionFormatted 2\nIdentifier \"never closed\nDimension 3\n", 2, "closing");
}

// libMeshb's geometry links in both of its entry sizes (version 7 writes VerticesOnGeometricVertices with
// 2 numbers, version 6 with 3; both write VerticesOnGeometricEdges with 4), one entry a line as libMeshb
// writes them: each section's size comes from its first entry, and everything after them is read. (Line
// numbers: the cube's text takes lines 1-13.)
TEST(Medit, LibMeshbGeometryLinksOfEitherEntrySizeAreReadPast) {
  const std::string cube =
      "MeshVersionFormatted 2\nDimension\n3\nVertices\n8\n0 0 0 0\n1 0 0 0\n1 1 0 0\n0 1 0 0\n0 0 1 0\n"
      "1 0 1 0\n1 1 1 0\n0 1 1 0\n";
  const std::string hexes = "Hexahedra\n1\n1 2 3 4 5 6 7 8 3\nEnd\n";
  for (const std::string links :
       {std::string("VerticesOnGeometricVertices\n2\n1 1\n2 2\nVerticesOnGeometricEdges\n2\n1 1 0 0\n2 1 1 0\n"
                    "EdgesOnGeometricEdges\n1\n1 1\n"),
        std::string("VerticesOnGeometricVertices\n2\n1 1 0\n2 2 0\nVerticesOnGeometricEdges\n2\n1 1 0 0\n"
                    "2 1 1 0\nEdgesOnGeometricEdges 1 1 1 0\n")}) {
    const ReadResult result = read_medit(cube + links + hexes, "links.meshb.mesh");
    ASSERT_EQ(result.mesh.topology().num_hexes(), 1u);
    EXPECT_EQ(result.mesh.hex_label(HexHandle(0)), 3);
    const std::map<std::string, std::size_t> skipped{{"medit VerticesOnGeometricVertices", 2},
                                                     {"medit VerticesOnGeometricEdges", 2},
                                                     {"medit EdgesOnGeometricEdges", 1}};
    EXPECT_EQ(result.report.skipped, skipped);
  }
  expect_parse_error(read_medit, cube + "VerticesOnGeometricEdges\n2\n1 1 0 0 0 0\n2 1 1 0\n" + hexes, 16,
                     "the first entry of VerticesOnGeometricEdges has 6 numbers");
  expect_parse_error(read_medit, cube + "VerticesOnGeometricEdges\n2\n1 1 0 x\n" + hexes, 16,
                     "expected a number in VerticesOnGeometricEdges (entry 1 of 2), found 'x'");
  expect_parse_error(read_medit, cube + "VerticesOnGeometricEdges\n3\n1 1 0 0\n2 1 1 0\n" + hexes, 18,
                     "expected a number in VerticesOnGeometricEdges (entry 3 of 3), found 'Hexahedra'");
}

TEST(Medit, RoundTripKeepsPointsHexesAndLabelsExactly) {
  const HexMesh mesh = test::labelled_grid();
  std::ostringstream out;
  write_medit(out, mesh);
  EXPECT_TRUE(out.str().starts_with("MeshVersionFormatted 2\n"));
  const ReadResult back = read_medit(out.str(), "round.mesh");
  test::expect_same_mesh(mesh, back.mesh);
}

TEST(Medit, WriterRenumbersLiveVerticesDensely) {
  // A cube whose points start with an unused one; deleting it leaves a hole at handle 0.
  HexMeshSource source;
  source.points = {{-1, -1, -1}, {0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  source.hexes = {{1, 2, 3, 4, 5, 6, 7, 8}};
  HexMesh mesh = build_hex_mesh(source).mesh;
  mesh.delete_vertex(VertexHandle(0));
  std::ostringstream out;
  write_medit(out, mesh);
  EXPECT_NE(out.str().find("\n1 2 3 4 5 6 7 8 0\n"), std::string::npos) << out.str();
  const ReadResult back = read_medit(out.str(), "holed.mesh");
  ASSERT_EQ(back.mesh.topology().num_vertices(), 8u);
  EXPECT_EQ(back.mesh.position(VertexHandle(0)), Vec3(0, 0, 0));
  EXPECT_EQ(back.mesh.position(VertexHandle(7)), Vec3(0, 1, 1));
}

TEST(Medit, ReadsRockerarm) {
  HEXDUAL_REQUIRE_SHARED_DATA();
  const std::string text = test::file_text(test::shared_data() / "real/rockerarm.mesh");
  const ReadResult result = read_medit(text, "rockerarm.mesh");
  EXPECT_EQ(result.mesh.topology().num_vertices(), 12751u);
  EXPECT_EQ(result.mesh.topology().num_hexes(), 10600u);
  // The Quadrilaterals section (its count on the line after its keyword, line 12757) is read: its 4076
  // boundary faces all have ref 0 (counted with awk), so no quad gets a label, and they are reported.
  EXPECT_EQ(result.report.skipped, (std::map<std::string, std::size_t>{{"medit Quadrilaterals with ref 0", 4076}}));
  EXPECT_FALSE(result.mesh.has_quad_labels());
  EXPECT_FALSE(has_errors(result.report.findings));
}

TEST(Medit, ReadsEllipsoidAndReportsProgress) {
  HEXDUAL_REQUIRE_SHARED_DATA();
  const std::string text = test::file_text(test::shared_data() / "real/ellipsoid.mesh");
  std::vector<double> fractions;
  ReadOptions options;
  options.progress = [&](double f) { fractions.push_back(f); };
  const ReadResult result = read_medit(text, "ellipsoid.mesh", options);
  EXPECT_EQ(result.mesh.topology().num_vertices(), 7293u);
  EXPECT_EQ(result.mesh.topology().num_hexes(), 6816u);
  ASSERT_GE(fractions.size(), 50u);
  EXPECT_TRUE(std::is_sorted(fractions.begin(), fractions.end()));
  EXPECT_EQ(fractions.back(), 1.0);
}

TEST(Medit, BadInputNamesTheLine) {
  expect_parse_error(read_medit, replace_line(cube_mesh, 15, "0 2 3 4 5 6 7 8 7"), 15, "MEDIT indices are 1-based");
  expect_parse_error(read_medit, replace_line(cube_mesh, 15, "1 2 3 4 5 6 7 9 7"), 15, "out of range");
  expect_parse_error(read_medit, replace_line(cube_mesh, 15, "1 2 3 4 5 6 -7 8 7"), 15, "negative");
  expect_parse_error(read_medit, replace_line(cube_mesh, 7, "1 nan 0 1"), 7, "not finite");
  expect_parse_error(read_medit, replace_line(cube_mesh, 7, "1 inf 0 1"), 7, "not finite");
  expect_parse_error(read_medit, replace_line(cube_mesh, 7, "1 1e999 0 1"), 7, "out of range");
  expect_parse_error(read_medit, replace_line(cube_mesh, 7, "1 x 0 1"), 7, "a vertex y coordinate");
  expect_parse_error(read_medit, replace_line(cube_mesh, 4, "9"), 13, "Hexahedra");  // 9th vertex is "Hexahedra"
  expect_parse_error(read_medit, replace_line(cube_mesh, 4, "99999999999999"), 4, "more than the rest of the file");
  expect_parse_error(read_medit, replace_line(cube_mesh, 14, "123456789"), 14, "more than the rest of the file");
  expect_parse_error(read_medit, replace_line(cube_mesh, 14, "-1"), 14, "negative");
  expect_parse_error(read_medit, replace_line(cube_mesh, 2, "Dimension 2"), 2, "only Dimension 3");
  expect_parse_error(read_medit, replace_line(cube_mesh, 13, "Bogus"), 13, "unknown MEDIT keyword 'Bogus'");
  expect_parse_error(read_medit, replace_line(cube_mesh, 1, "Hello"), 1, "not a MEDIT");
  expect_parse_error(read_medit, std::string(""), 1, "empty file");
  expect_parse_error(read_medit, cube_mesh.substr(0, cube_mesh.find("5 6 7 8 7")), 14, "more than the rest of the file");
  expect_parse_error(read_medit, std::string("MeshVersionFormatted 1\nDimension 3\nVertices\n2\n0 0 0 0\n1 0 0"), 6,
                     "unexpected end of file");
  expect_parse_error(read_medit, std::string("MeshVersionFormatted 1\nVertices\n1\n0 0 0 0\n"), 2, "before Dimension");
  expect_parse_error(read_medit, std::string("MeshVersionFormatted 1\nDimension 3\nQuadrilaterals 2\n1 2 3 4 0\nHexahedra 0\nEnd\n"), 5,
                     "expected a vertex index");
  expect_parse_error(read_medit, std::string("MeshVersionFormatted 1\nDimension 3\nQuadrilaterals 1\n0 1 2 3 7\nEnd\n"), 4,
                     "vertex index 0 in quadrilateral 1: MEDIT indices are 1-based");
  expect_parse_error(read_medit, std::string("\x01\x02\xff garbage\0\0", 14), 1, "not a MEDIT");
}

TEST(Medit, HexahedraBeforeVerticesAreCheckedAtTheEnd) {
  const std::string text =
      "MeshVersionFormatted 1\nDimension 3\nHexahedra\n1\n1 2 3 4 5 6 7 9 0\n"
      "Vertices\n8\n0 0 0 0\n1 0 0 0\n1 1 0 0\n0 1 0 0\n0 0 1 0\n1 0 1 0\n1 1 1 0\n0 1 1 0\nEnd\n";
  expect_parse_error(read_medit, text, 3, "vertex index 9 in hexahedron 1 is out of range");
}

// Boundary faces with refs, written by hand: a 2x1x1 block's x = 0 face (ref 3) and x = 2 face (ref 4).
// Each ref labels the boundary quad on those 4 vertices, a face on no hex is reported, and a written file
// holds them as a Quadrilaterals section that reads back to the same labels.
TEST(Medit, QuadrilateralRefsLabelTheBoundaryQuadsAndRoundTrip) {
  const std::string text =
      "MeshVersionFormatted 2\nDimension 3\nVertices\n12\n"
      "0 0 0 0\n1 0 0 0\n2 0 0 0\n0 1 0 0\n1 1 0 0\n2 1 0 0\n0 0 1 0\n1 0 1 0\n2 0 1 0\n0 1 1 0\n1 1 1 0\n2 1 1 0\n"
      "Hexahedra\n2\n1 2 5 4 7 8 11 10 1\n2 3 6 5 8 9 12 11 1\n"
      "Quadrilaterals\n3\n1 4 10 7 3\n3 9 12 6 4\n1 3 9 7 8\nEnd\n";  // the third is no face of a hex
  const ReadResult result = read_medit(text, "block.mesh");
  const HexMesh& mesh = result.mesh;
  std::map<double, int> label_at_x;  // boundary quads with all 4 corners at one x
  for (QuadHandle q : mesh.topology().boundary_quads()) {
    const auto v = mesh.topology().quad_vertices(q);
    const double x = mesh.position(v[0]).x();
    bool flat = true;
    for (VertexHandle u : v) flat = flat && mesh.position(u).x() == x;
    if (flat) label_at_x[x] = mesh.quad_label(q);
    else EXPECT_EQ(mesh.quad_label(q), 0);
  }
  EXPECT_EQ(label_at_x, (std::map<double, int>{{0.0, 3}, {2.0, 4}}));
  ASSERT_EQ(result.report.findings.size(), 1u);
  EXPECT_EQ(result.report.findings[0].code, "face-not-on-mesh");
  EXPECT_NE(result.report.findings[0].message.find("quadrilateral 3 of the input (label 8)"), std::string::npos);

  std::ostringstream written;
  write_medit(written, mesh);
  EXPECT_NE(written.str().find("Quadrilaterals\n2\n"), std::string::npos);
  const ReadResult again = read_medit(written.str(), "again.mesh");
  EXPECT_TRUE(again.report.findings.empty());
  std::multiset<int> labels;
  for (QuadHandle q : again.mesh.topology().quads())
    if (again.mesh.quad_label(q) != 0) labels.insert(again.mesh.quad_label(q));
  EXPECT_EQ(labels, (std::multiset<int>{3, 4}));
}

// Two faces of one quad with different refs (conflicting boundary conditions), and a face whose corners do
// not go around its quad (the bottom 1 2 3 4 given as the bow tie 1 3 2 4): each a warning naming the
// faces as MEDIT numbers them, from 1.
TEST(Medit, ConflictingAndOutOfOrderFacesAreWarnedAbout) {
  const std::string cube =
      "MeshVersionFormatted 2\nDimension 3\nVertices\n8\n0 0 0 0\n1 0 0 0\n1 1 0 0\n0 1 0 0\n0 0 1 0\n"
      "1 0 1 0\n1 1 1 0\n0 1 1 0\nHexahedra\n1\n1 2 3 4 5 6 7 8 0\n";
  const ReadResult twice = read_medit(cube + "Quadrilaterals\n2\n1 4 3 2 5\n2 3 4 1 9\nEnd\n", "twice.mesh");
  ASSERT_EQ(twice.report.findings.size(), 1u);
  EXPECT_EQ(twice.report.findings[0].code, "face-labelled-twice");
  EXPECT_NE(twice.report.findings[0].message.find("quadrilateral 2 of the input (label 9) labels the same quad as "
                                                  "quadrilateral 1 (label 5)"),
            std::string::npos)
      << twice.report.findings[0].message;
  const ReadResult bow_tie = read_medit(cube + "Quadrilaterals\n1\n1 3 2 4 5\nEnd\n", "bow_tie.mesh");
  ASSERT_EQ(bow_tie.report.findings.size(), 1u);
  EXPECT_EQ(bow_tie.report.findings[0].code, "face-vertex-order");
  EXPECT_TRUE(bow_tie.mesh.has_quad_labels());  // labelled anyway: the vertex set names one quad
}

TEST(Medit, QuadrilateralsBeforeVerticesAreCheckedAtTheEnd) {
  const std::string text =
      "MeshVersionFormatted 1\nDimension 3\nQuadrilaterals\n1\n1 2 3 99 2\nHexahedra\n1\n1 2 3 4 5 6 7 8 0\n"
      "Vertices\n8\n0 0 0 0\n1 0 0 0\n1 1 0 0\n0 1 0 0\n0 0 1 0\n1 0 1 0\n1 1 1 0\n0 1 1 0\nEnd\n";
  expect_parse_error(read_medit, text, 3, "vertex index 99 in quadrilateral 1 is out of range");
}

}  // namespace
}  // namespace hexdual
