// Tests of the legacy VTK reader and writer: ASCII and BINARY round trips, the VTK 5.1 cell layout, data
// sections read past or taken as labels, the real MFEM and MOAB files, a Gmsh-made file, and bad input.
#include "hexdual/io/vtk.h"

#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <map>
#include <sstream>

#include "io_test_helpers.h"
#include "test_support.h"

namespace hexdual {
namespace {

using test::expect_parse_error;
using test::replace_line;

const std::string cube_vtk =
    "# vtk DataFile Version 3.0\n"          // 1
    "cube\n"                                // 2
    "ASCII\n"                               // 3
    "DATASET UNSTRUCTURED_GRID\n"           // 4
    "POINTS 9 float\n"                      // 5
    "0 0 0\n1 0 0\n1 1 0\n0 1 0\n"          // 6-9
    "0 0 1\n1 0 1\n1 1 1\n0 1 1\n"          // 10-13
    "5 5 5\n"                               // 14
    "CELLS 3 16\n"                          // 15
    "8 0 1 2 3 4 5 6 7\n"                   // 16
    "4 0 1 2 3\n"                           // 17
    "1 8\n"                                 // 18
    "CELL_TYPES 3\n"                        // 19
    "12\n9\n1\n"                            // 20-22
    "POINT_DATA 9\n"                        // 23
    "VECTORS velocity float\n"              // 24
    "0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0\n"  // 25
    "CELL_DATA 3\n"                         // 26
    "SCALARS pressure double 2\n"           // 27
    "LOOKUP_TABLE default\n"                // 28
    "1 2 3 4 5 6\n"                         // 29
    "FIELD FieldData 2\n"                   // 30
    "weight 1 3 float\n0.5 0.5 0.5\n"       // 31-32
    "gmsh:physical 1 3 int\n4 5 6\n";       // 33-34

// How many points the file declares, read independently of the reader.
std::size_t declared_points(const std::string& text) {
  const std::size_t at = text.find("POINTS ");
  return std::stoul(text.substr(at + 7));
}

// The quad of cube_vtk on these points (its bottom, cell 1) has label 5 in the gmsh:physical field.
const std::map<std::array<std::uint32_t, 4>, int> cube_vtk_face_labels{{{0, 1, 2, 3}, 5}};

TEST(Vtk, ReadsHexesAndLabelledQuadsSkipsOtherCellsAndTakesLabelsFromAField) {
  const ReadResult result = read_vtk(cube_vtk, "cube.vtk");
  EXPECT_EQ(result.report.format, "vtk");
  EXPECT_EQ(result.mesh.topology().num_vertices(), 9u);
  ASSERT_EQ(result.mesh.topology().num_hexes(), 1u);
  EXPECT_EQ(result.mesh.hex_label(HexHandle(0)), 4);
  EXPECT_EQ(test::face_labels_by_vertices(result.mesh), cube_vtk_face_labels);
  EXPECT_EQ(result.report.skipped.count("vtk cell type 9 (quad)"), 0u);  // its label was taken
  EXPECT_EQ(result.report.skipped.at("vtk cell type 1 (vertex)"), 1u);
  // Every attribute read past is reported too; the label field is not.
  EXPECT_EQ(result.report.skipped.at("vtk point data VECTORS 'velocity'"), 1u);
  EXPECT_EQ(result.report.skipped.at("vtk cell data SCALARS 'pressure'"), 1u);
  EXPECT_EQ(result.report.skipped.at("vtk cell data FIELD array 'weight'"), 1u);
  EXPECT_EQ(result.report.skipped.size(), 4u);
  EXPECT_TRUE(result.report.findings.empty());
}

// Two hexes side by side (x 0..2) and five quads: labelled ones on the boundary (given in another cyclic
// order and orientation than the hexes' faces), one with label 0 (nothing to keep: skipped), one on the
// interior face (a label there is kept too) and one on no hex face (reported, its label dropped).
const std::string two_hexes_with_quads_vtk =
    "# vtk DataFile Version 3.0\n"
    "two hexes and their boundary conditions\n"
    "ASCII\n"
    "DATASET UNSTRUCTURED_GRID\n"
    "POINTS 12 double\n"
    "0 0 0\n1 0 0\n2 0 0\n0 1 0\n1 1 0\n2 1 0\n"
    "0 0 1\n1 0 1\n2 0 1\n0 1 1\n1 1 1\n2 1 1\n"
    "CELLS 8 48\n"
    "8 0 1 4 3 6 7 10 9\n"
    "4 0 3 9 6\n"      // x = 0, label 11
    "8 1 2 5 4 7 8 11 10\n"
    "4 8 2 5 11\n"     // x = 2, label 12
    "4 6 7 10 9\n"     // top of the first hex, label 0
    "4 1 4 10 7\n"     // x = 1, between the hexes, label 13
    "4 0 1 8 2\n"      // no hex face, label 14
    "4 2 8 7 1\n"      // y = 0 of the second hex, label -3
    "CELL_TYPES 8\n12\n9\n12\n9\n9\n9\n9\n9\n"
    "CELL_DATA 8\n"
    "SCALARS material int 1\nLOOKUP_TABLE default\n"
    "1\n11\n2\n12\n0\n13\n14\n-3\n";

TEST(Vtk, HexesAreNumberedAsCellsOfTheFile) {
  const ReadResult result = read_vtk(two_hexes_with_quads_vtk, "two.vtk");
  ASSERT_EQ(result.mesh.topology().num_hexes(), 2u);
  EXPECT_EQ(result.report.hex_numbers.name(0), "cell 0");
  EXPECT_EQ(result.report.hex_numbers.name(1), "cell 2");  // cell 1 is a quad
  EXPECT_EQ(result.report.vertex_numbers.name(5), "point 5");
  // Hexes before the other cells are numbered as their handles, and no list is kept for that.
  const ReadResult cube = read_vtk(cube_vtk, "cube.vtk");
  EXPECT_TRUE(cube.report.hex_numbers.numbers.empty());
  EXPECT_EQ(cube.report.hex_numbers.name(0), "cell 0");
}

TEST(Vtk, QuadCellsWithALabelBecomeQuadLabels) {
  const ReadResult result = read_vtk(two_hexes_with_quads_vtk, "two.vtk");
  ASSERT_EQ(result.mesh.topology().num_hexes(), 2u);
  EXPECT_EQ(result.mesh.hex_label(HexHandle(1)), 2);
  const std::map<std::array<std::uint32_t, 4>, int> expected{
      {{0, 3, 6, 9}, 11}, {{2, 5, 8, 11}, 12}, {{1, 4, 7, 10}, 13}, {{1, 2, 7, 8}, -3}};
  EXPECT_EQ(test::face_labels_by_vertices(result.mesh), expected);
  EXPECT_EQ(result.report.skipped.at("vtk cell type 9 (quad)"), 1u);  // the one with label 0
  EXPECT_EQ(result.report.skipped.size(), 1u);
  ASSERT_EQ(result.report.findings.size(), 1u);
  EXPECT_EQ(result.report.findings[0].code, "face-not-on-mesh");
  EXPECT_NE(result.report.findings[0].message.find("cell 6 of the input (label 14)"), std::string::npos)
      << result.report.findings[0].message;  // named as the file numbers its cells
}

// A label array with a value that is no label (2.5) is read past, and the labels it held are lost: said
// in a warning that names the value, since the file meant them as labels.
TEST(Vtk, ALabelArrayWithAFractionIsNotTakenAndWarnedAbout) {
  std::string text = two_hexes_with_quads_vtk;
  text.replace(text.find("SCALARS material int 1"), 22, "SCALARS material double 1");
  text.replace(text.rfind("14\n"), 3, "2.5\n");
  const ReadResult result = read_vtk(text, "two.vtk");
  EXPECT_FALSE(result.mesh.has_hex_labels());
  EXPECT_FALSE(result.mesh.has_quad_labels());
  const auto warning = std::find_if(result.report.findings.begin(), result.report.findings.end(),
                                    [](const Finding& f) { return f.code == "labels-not-taken"; });
  ASSERT_NE(warning, result.report.findings.end());
  EXPECT_EQ(warning->severity, Severity::warning);
  EXPECT_NE(warning->message.find("cell data 'material'"), std::string::npos) << warning->message;
  EXPECT_NE(warning->message.find("cell 6 is 2.5"), std::string::npos) << warning->message;
}

TEST(Vtk, QuadCellsWithoutALabelArrayAreSkipped) {
  const std::string text = two_hexes_with_quads_vtk.substr(0, two_hexes_with_quads_vtk.find("CELL_DATA"));
  const ReadResult result = read_vtk(text, "two.vtk");
  EXPECT_EQ(result.mesh.topology().num_hexes(), 2u);
  EXPECT_FALSE(result.mesh.has_quad_labels());
  EXPECT_EQ(result.report.skipped.at("vtk cell type 9 (quad)"), 6u);
  EXPECT_TRUE(result.report.findings.empty());
}

TEST(Vtk, ReadsTheVtk51OffsetsLayout) {
  const std::string text =
      "# vtk DataFile Version 5.1\nv51\nASCII\nDATASET UNSTRUCTURED_GRID\n"
      "POINTS 8 double\n0 0 0 1 0 0 1 1 0 0 1 0 0 0 1 1 0 1 1 1 1 0 1 1\n"
      "METADATA\nINFORMATION 0\n\n"
      "CELLS 3 12\nOFFSETS vtktypeint64\n0 8 12\nCONNECTIVITY vtktypeint64\n0 1 2 3 4 5 6 7 4 5 6 7\n"
      "CELL_TYPES 2\n12\n9\nCELL_DATA 2\nSCALARS material int 1\nLOOKUP_TABLE default\n3 4\n";
  const ReadResult result = read_vtk(text, "v51.vtk");
  ASSERT_EQ(result.mesh.topology().num_hexes(), 1u);
  EXPECT_EQ(result.mesh.hex_label(HexHandle(0)), 3);
  const std::map<std::array<std::uint32_t, 4>, int> top{{{4, 5, 6, 7}, 4}};
  EXPECT_EQ(test::face_labels_by_vertices(result.mesh), top);
  EXPECT_TRUE(result.report.skipped.empty());
}

TEST(Vtk, AsciiAndBinaryRoundTrips) {
  const HexMesh mesh = test::labelled_grid();
  for (const bool binary : {false, true}) {
    std::ostringstream out;
    WriteOptions options;
    options.binary = binary;
    write_vtk(out, mesh, options);
    EXPECT_NE(out.str().find(binary ? "\nBINARY\n" : "\nASCII\n"), std::string::npos);
    const ReadResult back = read_vtk(out.str(), binary ? "binary.vtk" : "ascii.vtk");
    test::expect_same_mesh(mesh, back.mesh);
    EXPECT_TRUE(back.report.skipped.empty());
  }
}

TEST(Vtk, QuadLabelsRoundTripAsQuadCellsAfterTheHexes) {
  const HexMesh mesh = test::grid_with_face_labels();
  const auto labels = test::face_labels_by_vertices(mesh);
  ASSERT_EQ(labels.size(), 10u);
  for (const bool binary : {false, true}) {
    std::ostringstream out;
    WriteOptions options;
    options.binary = binary;
    write_vtk(out, mesh, options);
    EXPECT_NE(out.str().find("CELLS 14 86\n"), std::string::npos);  // 4 x 9 + 10 x 5
    EXPECT_NE(out.str().find("CELL_DATA 14\n"), std::string::npos);
    const ReadResult back = read_vtk(out.str(), binary ? "binary.vtk" : "ascii.vtk");
    test::expect_same_mesh(mesh, back.mesh);
    EXPECT_EQ(test::face_labels_by_vertices(back.mesh), labels);
    EXPECT_TRUE(back.report.skipped.empty());
    EXPECT_TRUE(back.report.findings.empty());
  }
}

// Without quad labels nothing changes: the same bytes as a mesh that never had any.
TEST(Vtk, NoQuadLabelsNoQuadCells) {
  HexMesh mesh = test::labelled_grid();
  std::ostringstream before;
  write_vtk(before, mesh);
  mesh.set_quad_label(mesh.topology().boundary_quads()[0], 5);
  mesh.set_quad_label(mesh.topology().boundary_quads()[0], 0);
  std::ostringstream after;
  write_vtk(after, mesh);
  EXPECT_EQ(before.str(), after.str());
  EXPECT_EQ(before.str().find("\n9\n"), std::string::npos);
}

// The numbers of a file that names its entities itself (an Abaqus deck, a Gmsh file) are written as
// GlobalNodeId and GlobalElementId, as ParaView's Exodus reader names them, and read back as the file's
// ids; labelled faces are numbered after the largest hex number. Without numbers none are written.
TEST(Vtk, FileNumbersAreWrittenAsGlobalIdsAndReadBack) {
  const HexMesh mesh = test::grid_with_face_labels();  // 18 points, 4 hexes, 10 labelled faces
  WriteOptions options;
  options.vertex_numbers = {"node", 0, {}};
  for (std::uint64_t i = 0; i < 18; ++i) options.vertex_numbers.numbers.push_back(100 + 7 * i);
  options.hex_numbers = {"element", 0, {9, 3, 5000000000, 12}};  // one past 2^32: written in 8 bytes
  for (const bool binary : {false, true}) {
    options.binary = binary;
    std::ostringstream out;
    write_vtk(out, mesh, options);
    const std::string text = out.str();
    EXPECT_NE(text.find("SCALARS GlobalElementId vtktypeint64 1\n"), std::string::npos);
    EXPECT_NE(text.find("SCALARS GlobalNodeId int 1\n"), std::string::npos);
    EXPECT_EQ(text.find("POINT_DATA"), text.rfind("POINT_DATA"));  // one section holds labels and numbers
    if (!binary) EXPECT_NE(text.find("\n9\n3\n5000000000\n12\n5000000001\n"), std::string::npos);
    const ReadResult back = read_vtk(text, "numbered.vtk");
    test::expect_same_mesh(mesh, back.mesh);
    EXPECT_TRUE(back.report.findings.empty());
    EXPECT_TRUE(back.report.skipped.empty());
    EXPECT_TRUE(back.report.vertex_numbers_are_ids);
    EXPECT_TRUE(back.report.hex_numbers_are_ids);
    EXPECT_EQ(back.report.vertex_numbers.name(17), "node 219");
    EXPECT_EQ(back.report.hex_numbers.name(2), "element 5000000000");
    EXPECT_EQ(back.report.hex_numbers.numbers, options.hex_numbers.numbers);
  }
  options.hex_numbers = {"element", 0, {9, 3, (std::uint64_t{1} << 63) + 5, 12}};  // no signed type holds it
  std::ostringstream huge;
  write_vtk(huge, mesh, options);
  EXPECT_EQ(huge.str().find("GlobalElementId"), std::string::npos);
  EXPECT_NE(huge.str().find("GlobalNodeId"), std::string::npos);
  std::ostringstream plain;
  write_vtk(plain, mesh);
  EXPECT_EQ(plain.str().find("Global"), std::string::npos);
  const ReadResult back = read_vtk(plain.str(), "plain.vtk");
  EXPECT_FALSE(back.report.vertex_numbers_are_ids);
  EXPECT_FALSE(back.report.hex_numbers_are_ids);
  EXPECT_EQ(back.report.hex_numbers.name(3), "cell 3");
}

// GlobalElementId in a file written by hand, as a FIELD array: the hexes take it as their numbers (cell 1,
// a quad, has one too); ids below 1 (negative, or 0-based) are not taken, with a warning.
TEST(Vtk, GlobalElementIdFromAFieldArrayNamesTheHexes) {
  std::string text = two_hexes_with_quads_vtk + "FIELD f 1\nGlobalElementId 1 8 vtktypeint64\n41 42 43 44 45 46 47 48\n";
  const ReadResult result = read_vtk(text, "ids.vtk");
  EXPECT_EQ(result.report.hex_numbers.name(0), "element 41");
  EXPECT_EQ(result.report.hex_numbers.name(1), "element 43");
  EXPECT_FALSE(result.report.vertex_numbers_are_ids);
  EXPECT_TRUE(result.report.hex_numbers_are_ids);
  text.replace(text.find("41 42 43"), 8, "41 42 -3");
  const ReadResult negative = read_vtk(text, "negative.vtk");
  EXPECT_EQ(negative.report.hex_numbers.name(1), "cell 2");
  EXPECT_FALSE(negative.report.hex_numbers_are_ids);
  const auto warning = std::find_if(negative.report.findings.begin(), negative.report.findings.end(),
                                    [](const Finding& f) { return f.code == "numbers-not-taken"; });
  ASSERT_NE(warning, negative.report.findings.end());
  EXPECT_NE(warning->message.find("entry 2 is -3"), std::string::npos) << warning->message;
  EXPECT_EQ(negative.report.skipped.at("vtk cell data FIELD array 'GlobalElementId'"), 1u);
  text.replace(text.find("41 42 -3"), 8, "0 1 2");  // 0-based
  EXPECT_FALSE(read_vtk(text, "zero.vtk").report.hex_numbers_are_ids);
}

// A BINARY file written here, not by write_vtk: float points, VTK 5.1 cells with 64-bit offsets, data after.
TEST(Vtk, ReadsBinaryFloatPointsAnd64BitOffsets) {
  std::string text = "# vtk DataFile Version 5.1\nb\nBINARY\nDATASET UNSTRUCTURED_GRID\nPOINTS 8 float\n";
  auto put = [&text](std::uint64_t bits, int bytes) {
    for (int i = bytes - 1; i >= 0; --i) text.push_back(static_cast<char>((bits >> (8 * i)) & 0xff));
  };
  const float corners[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  for (const auto& c : corners)
    for (float x : c) put(std::bit_cast<std::uint32_t>(x * 0.5f), 4);
  text += "\nCELLS 2 8\nOFFSETS vtktypeint64\n";
  put(0, 8);
  put(8, 8);
  text += "\nCONNECTIVITY vtktypeint64\n";
  for (int i = 0; i < 8; ++i) put(i, 8);
  text += "\nCELL_TYPES 1\n";
  put(12, 4);
  text += "\nCELL_DATA 1\nSCALARS CellEntityIds int 1\nLOOKUP_TABLE default\n";
  put(static_cast<std::uint32_t>(-3), 4);
  text += "\n";
  const ReadResult result = read_vtk(text, "b.vtk");
  ASSERT_EQ(result.mesh.topology().num_hexes(), 1u);
  EXPECT_EQ(result.mesh.position(VertexHandle(6)), Vec3(0.5, 0.5, 0.5));
  EXPECT_EQ(result.mesh.hex_label(HexHandle(0)), -3);
}

TEST(Vtk, ReadsBeamHexWithMaterials) {
  HEXDUAL_REQUIRE_SHARED_DATA();
  const ReadResult result = read_vtk(test::file_text(test::shared_data() / "real/beam-hex.vtk"), "beam-hex.vtk");
  EXPECT_EQ(result.mesh.topology().num_vertices(), 36u);
  ASSERT_EQ(result.mesh.topology().num_hexes(), 8u);
  for (std::uint32_t h = 0; h < 8; ++h) EXPECT_EQ(result.mesh.hex_label(HexHandle(h)), h < 4 ? 1 : 2);
  // A row of 8 cubes: 8*6 - 7 shared quads.
  EXPECT_EQ(result.mesh.topology().num_quads(), 41u);
}

TEST(Vtk, ReadsFichera) {
  HEXDUAL_REQUIRE_SHARED_DATA();
  const ReadResult result = read_vtk(test::file_text(test::shared_data() / "real/fichera.vtk"), "fichera.vtk");
  EXPECT_EQ(result.mesh.topology().num_vertices(), 26u);
  EXPECT_EQ(result.mesh.topology().num_hexes(), 7u);
}

TEST(Vtk, ReadsTheTwelveMoabFlipFiles) {
  HEXDUAL_REQUIRE_SHARED_DATA();
  // Hex counts from the pair names (../shared/docs/bern-flips.md): hexPQ before, hexQP after.
  const std::vector<std::pair<std::string, std::size_t>> files = {
      {"hex30", 1}, {"hex03", 7}, {"hex20", 2}, {"hex02", 6}, {"hex10", 3},  {"hex01", 5},
      {"hex21", 3}, {"hex12", 5}, {"hex111", 4}, {"hex112", 4}, {"hex001", 4}, {"hex002", 4}};
  for (const auto& [name, hexes] : files) {
    const std::string text = test::file_text(test::shared_data() / "bern-flips-moab" / (name + ".vtk"));
    const ReadResult result = read_vtk(text, name + ".vtk");
    EXPECT_EQ(result.mesh.topology().num_hexes(), hexes) << name;
    EXPECT_EQ(result.mesh.topology().num_vertices(), declared_points(text)) << name;
    EXPECT_FALSE(has_errors(result.report.findings)) << name;
  }
}

// Files written by VTK 9.1's own vtkUnstructuredGridWriter (tests/io/data/vtk9/write_files.py): arrays
// typed vtkIdType, signed_char and string are read past, in file versions 4.2 and 5.1, ASCII and BINARY.
TEST(Vtk, ReadsFilesWrittenByVtkItselfWithEveryArrayType) {
  for (const std::string name : {"vtk42_ascii.vtk", "vtk42_binary.vtk", "vtk51_ascii.vtk", "vtk51_binary.vtk"}) {
    const std::string text = test::project_file("tests/io/data/vtk9/" + name);
    ASSERT_FALSE(text.empty()) << name;
    const ReadResult result = read_vtk(text, name);
    EXPECT_EQ(result.mesh.topology().num_vertices(), 18u) << name;
    ASSERT_EQ(result.mesh.topology().num_hexes(), 4u) << name;
    for (std::uint32_t h = 0; h < 4; ++h) EXPECT_EQ(result.mesh.hex_label(HexHandle(h)), int(5 + h)) << name;
    EXPECT_EQ(result.mesh.position(VertexHandle(17)), Vec3(2, 2, 1)) << name;
    const std::map<std::string, std::size_t> skipped{{"vtk cell data FIELD array 'vtkOriginalCellIds'", 1},
                                                     {"vtk cell data FIELD array 'flags'", 1},
                                                     {"vtk cell data FIELD array of strings 'names'", 1},
                                                     {"vtk point data FIELD array 'disp'", 1}};
    EXPECT_EQ(result.report.skipped, skipped) << name;
    EXPECT_FALSE(has_errors(result.report.findings)) << name;
  }
}

// Strings in BINARY: each after a length whose top two bits give its size; a length past the end is refused.
TEST(Vtk, BinaryStringLengthsOfEverySizeAreReadPast) {
  std::string text = test::project_file("tests/io/data/vtk9/vtk42_binary.vtk");
  const std::size_t at = text.find("names 1 4 string\n");
  ASSERT_NE(at, std::string::npos);
  const std::size_t data = at + std::string("names 1 4 string\n").size();
  // The strings are "hex 0", "" and "hex 2" (1-byte lengths 0xC5, 0xC0, 0xC5): rewrite the first with a
  // 2-byte length, the empty one with an 8-byte one and the third with a 4-byte one.
  ASSERT_EQ(static_cast<unsigned char>(text[data]), 0xC5);
  text.replace(data, 1, std::string("\x80\x05", 2));
  ASSERT_EQ(static_cast<unsigned char>(text[data + 7]), 0xC0);
  text.replace(data + 7, 1, std::string(8, '\0'));
  ASSERT_EQ(static_cast<unsigned char>(text[data + 15]), 0xC5);
  text.replace(data + 15, 1, std::string("\x40\x00\x00\x05", 4));
  const ReadResult result = read_vtk(text, "lengths.vtk");
  EXPECT_EQ(result.mesh.topology().num_hexes(), 4u);
  EXPECT_EQ(result.report.skipped.at("vtk cell data FIELD array of strings 'names'"), 1u);
  text.replace(data, 2, std::string("\xBF\xFF", 2));  // 16383 bytes: more than the file holds
  EXPECT_THROW((void)read_vtk(text, "long.vtk"), ParseError);
}

TEST(Vtk, ReadsAGmshMadeFile) {
  const std::string text = test::file_text(std::filesystem::path(HEXDUAL_SOURCE_DIR) / "tests/io/data/box.vtk");
  ASSERT_FALSE(text.empty());
  const ReadResult result = read_vtk(text, "box.vtk");
  // Counted in the file: CELL_TYPES holds 368 x 12, 252 x 9, 56 x 3 and 8 x 1.
  EXPECT_EQ(result.mesh.topology().num_vertices(), 539u);
  EXPECT_EQ(result.mesh.topology().num_hexes(), 368u);
  EXPECT_EQ(result.report.skipped.at("vtk cell type 3 (line)"), 56u);
  EXPECT_EQ(result.report.skipped.at("vtk cell type 1 (vertex)"), 8u);
  EXPECT_TRUE(result.report.findings.empty());
  // CellEntityIds: gmsh writes the physical tag, Physical Volume(7) in box.geo, and -1 on the elements in
  // no physical group (all 252 quads, every one on the boundary): no label, so those quads are skipped.
  EXPECT_EQ(result.mesh.hex_label(HexHandle(0)), 7);
  EXPECT_FALSE(result.mesh.has_quad_labels());
  EXPECT_EQ(result.report.skipped.at("vtk cell type 9 (quad)"), 252u);
  EXPECT_EQ(result.mesh.topology().boundary_quads().size(), 252u);
}

TEST(Vtk, UnknownDataAfterTheCellsIsIgnored) {
  const std::string text = cube_vtk.substr(0, cube_vtk.find("POINT_DATA")) + "FROBNICATE 3\n\x01\x02 whatever\n";
  const ReadResult result = read_vtk(text, "t.vtk");
  EXPECT_EQ(result.mesh.topology().num_hexes(), 1u);
  EXPECT_EQ(result.report.skipped.at("vtk data after unknown keyword 'FROBNICATE'"), 1u);
}

TEST(Vtk, BadInputNamesTheLine) {
  expect_parse_error(read_vtk, replace_line(cube_vtk, 1, "# not vtk"), 1, "not a legacy VTK file");
  expect_parse_error(read_vtk, replace_line(cube_vtk, 3, "TEXT"), 3, "ASCII or BINARY");
  expect_parse_error(read_vtk, replace_line(cube_vtk, 4, "DATASET POLYDATA"), 4, "UNSTRUCTURED_GRID");
  expect_parse_error(read_vtk, replace_line(cube_vtk, 8, "1 nan 0"), 8, "not finite");
  expect_parse_error(read_vtk, replace_line(cube_vtk, 8, "1 -inf 0"), 8, "not finite");
  expect_parse_error(read_vtk, replace_line(cube_vtk, 5, "POINTS 9 complex"), 5, "unknown VTK data type");
  expect_parse_error(read_vtk, replace_line(cube_vtk, 5, "POINTS 99999999999 float"), 5, "more than the rest");
  expect_parse_error(read_vtk, replace_line(cube_vtk, 16, "8 0 1 2 3 4 5 6 9"), 16, "refers to point 9");
  expect_parse_error(read_vtk, replace_line(cube_vtk, 16, "8 0 1 2 3 4 5 6 -1"), 16, "refers to point -1");
  expect_parse_error(read_vtk, replace_line(cube_vtk, 17, "4 0 1 2 9"), 17, "refers to point 9");
  expect_parse_error(read_vtk, replace_line(cube_vtk, 17, "4 0 -1 2 3"), 17, "refers to point -1");
  expect_parse_error(read_vtk, replace_line(replace_line(cube_vtk, 17, "3 0 1 2"), 15, "CELLS 3 15"), 17,
                     "quad (type 9) with 3 points");
  expect_parse_error(read_vtk, replace_line(cube_vtk, 16, "9 0 1 2 3 4 5 6 7"), 17, "cell list");
  expect_parse_error(read_vtk, replace_line(cube_vtk, 16, "7 0 1 2 3 4 5 6 7"), 18, "cell list");
  expect_parse_error(read_vtk, replace_line(replace_line(cube_vtk, 16, "7 0 1 2 3 4 5 6"), 15, "CELLS 3 15"), 16,
                     "hexahedron (type 12) with 7 points");
  expect_parse_error(read_vtk, replace_line(cube_vtk, 19, "CELL_TYPES 2"), 19, "CELL_TYPES has 2 entries but CELLS has 3");
  expect_parse_error(read_vtk, replace_line(cube_vtk, 21, "x"), 21, "cell types");
  expect_parse_error(read_vtk, replace_line(cube_vtk, 26, "CELL_DATA 4"), 26, "does not match");
  expect_parse_error(read_vtk, replace_line(cube_vtk, 14, "STUFF"), 14, "point coordinates");
  expect_parse_error(read_vtk, cube_vtk.substr(0, cube_vtk.find("1 2 3 4 5 6\n")) + "1 2 3              ", 29,
                     "unexpected end of file");
  expect_parse_error(read_vtk, std::string("# vtk DataFile Version 3.0\nx\nASCII\nDATASET UNSTRUCTURED_GRID\nBOGUS 3\n"), 5,
                     "unknown VTK keyword 'BOGUS'");
  expect_parse_error(read_vtk, std::string("# vtk DataFile Version 3.0\nx\nBINARY\nDATASET UNSTRUCTURED_GRID\nPOINTS 2 double\n\x01\x02\x03"),
                     6, "more than the rest");
}

// A mesh of other cells is no hex mesh: refused, naming what was read past. A file with no points and no
// cells is an empty mesh.
TEST(Vtk, AFileWithoutHexahedraIsNoHexMesh) {
  const std::string tets =
      "# vtk DataFile Version 3.0\ntets\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 5 double\n"
      "0 0 0\n1 0 0\n0 1 0\n0 0 1\n1 1 1\nCELLS 2 10\n4 0 1 2 3\n4 1 2 3 4\nCELL_TYPES 2\n10\n10\n";
  expect_parse_error(read_vtk, tets, 0, "the file has 5 points but no hexahedron: not a hex mesh (read past: 2 x vtk cell type 10 (tetra))");
  const ReadResult empty = read_vtk("# vtk DataFile Version 3.0\ne\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 0 double\n", "e.vtk");
  EXPECT_EQ(empty.mesh.topology().num_vertices(), 0u);
}

TEST(Vtk, BinaryNanIsRefusedNamingWhereItIs) {
  std::string text = "# vtk DataFile Version 3.0\nx\nBINARY\nDATASET UNSTRUCTURED_GRID\nPOINTS 1 double\n";
  const std::size_t data_at = text.size();
  text += std::string(8, '\0');
  for (int i = 0; i < 2; ++i) text += std::string("\x7f\xf8\0\0\0\0\0\0", 8);
  // The data starts on line 6; entry 1 (the y of point 0) is the first NaN, 8 bytes in.
  expect_parse_error(read_vtk, text, 6,
                     "not finite: binary entry 1, at byte " + std::to_string(data_at + 8) + " of the file");
}

// A hexahedron with the wrong number of points is named on its own line when each cell has one.
TEST(Vtk, ACellWithTheWrongPointCountIsNamedOnItsLine) {
  std::string text = replace_line(cube_vtk, 15, "CELLS 3 15");
  text = replace_line(text, 16, "7 0 1 2 3 4 5 6");
  expect_parse_error(read_vtk, text, 16, "cell 0 is a hexahedron (type 12) with 7 points instead of 8");
  // Cells over several lines: only the CELLS line is known.
  text = replace_line(text, 16, "7 0 1 2\n3 4 5 6");
  expect_parse_error(read_vtk, text, 15, "cell 0 is a hexahedron (type 12) with 7 points instead of 8");
}

}  // namespace
}  // namespace hexdual
