// Tests of the Gmsh .msh 4.1 reader and writer: round trips, physical tags as labels, sparse node tags,
// a file made by gmsh itself, and bad input.
#include "hexdual/generate/grid.h"
#include "hexdual/io/gmsh.h"

#include <gtest/gtest.h>

#include <array>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "io_test_helpers.h"
#include "test_support.h"

namespace hexdual {
namespace {

using test::expect_parse_error;
using test::replace_line;

// One cube in volume 3 (physical 42), sparse node tags, a quad on surface 1, an unknown $Section.
const std::string cube_msh =
    "$MeshFormat\n"                         // 1
    "4.1 0 8\n"                             // 2
    "$EndMeshFormat\n"                      // 3
    "$PhysicalNames\n1\n3 42 \"steel\"\n$EndPhysicalNames\n"  // 4-7
    "$Entities\n"                           // 8
    "0 0 1 1\n"                             // 9
    "1 0 0 0 1 1 0 0 0\n"                   // 10
    "3 0 0 0 1 1 1 1 42 1 1\n"              // 11
    "$EndEntities\n"                        // 12
    "$Nodes\n"                              // 13
    "2 8 10 1000\n"                         // 14
    "2 1 0 4\n"                             // 15
    "10\n20\n30\n40\n"                      // 16-19
    "0 0 0\n1 0 0\n1 1 0\n0 1 0\n"          // 20-23
    "3 3 1 4\n"                             // 24
    "500\n600\n700\n1000\n"                 // 25-28
    "0 0 1 0.1 0.2 0.3\n1 0 1 0 0 0\n1 1 1 0 0 0\n0 1 1 0 0 0\n"  // 29-32
    "$EndNodes\n"                           // 33
    "$Elements\n"                           // 34
    "2 2 1 2\n"                             // 35
    "2 1 3 1\n"                             // 36
    "1 10 20 30 40\n"                       // 37
    "3 3 5 1\n"                             // 38
    "2 10 20 30 40 500 600 700 1000\n"      // 39
    "$EndElements\n"                        // 40
    "$Comments\nanything $Here\n$EndComments\n";  // 41-43

TEST(Gmsh, ReadsSparseTagsPhysicalLabelsAndSkipsOtherElements) {
  const ReadResult result = read_gmsh(cube_msh, "cube.msh");
  EXPECT_EQ(result.report.format, "gmsh");
  ASSERT_EQ(result.mesh.topology().num_vertices(), 8u);
  ASSERT_EQ(result.mesh.topology().num_hexes(), 1u);
  EXPECT_EQ(result.mesh.hex_label(HexHandle(0)), 42);
  EXPECT_EQ(result.mesh.position(VertexHandle(4)), Vec3(0, 0, 1));
  const auto corners = result.mesh.topology().hex_vertices(HexHandle(0));
  for (std::uint32_t i = 0; i < 8; ++i) EXPECT_EQ(corners[i].index(), i);
  EXPECT_EQ(result.report.skipped.at("gmsh element type 3 (quad)"), 1u);
  EXPECT_EQ(result.report.skipped.at("gmsh section $Comments"), 1u);
  EXPECT_FALSE(result.report.skipped.contains("gmsh section $PhysicalNames"));
}

TEST(Gmsh, PhysicalNamesNameTheLabelsTheyGive) {
  const ReadResult result = read_gmsh(cube_msh, "cube.msh");
  EXPECT_EQ(result.report.label_names.hexes, (std::map<int, std::string>{{42, "steel"}}));
  EXPECT_EQ(result.report.named_labels, (std::map<std::string, int>{{"physical volume steel (hexes)", 42}}));
  // A name with blanks, a surface's name, and names of groups that label nothing kept (a curve; a volume
  // tag no entity has).
  std::string text = replace_line(cube_msh, 5, "4");
  text = replace_line(text, 6, "3 42   \"hot steel\"  \n2 7 \"the load\"\n1 3 \"an edge\"\n3 9 \"unused\"");
  text = replace_line(text, 13, "1 0 0 0 1 1 0 1 7 0");  // surface 1 (line 10 before) in physical group 7
  const ReadResult named = read_gmsh(text, "named.msh");
  EXPECT_EQ(named.report.label_names.hexes, (std::map<int, std::string>{{42, "hot steel"}}));
  EXPECT_EQ(named.report.label_names.quads, (std::map<int, std::string>{{7, "the load"}}));
  EXPECT_EQ(named.report.skipped.at("gmsh physical names of no volume or surface"), 2u);
  EXPECT_EQ(named.report.named_labels.at("physical surface the load (quads)"), 7);
}

TEST(Gmsh, APhysicalNameOutOfQuotesIsAnErrorOnItsLine) {
  expect_parse_error(read_gmsh, replace_line(cube_msh, 6, "3 42 steel"), 6, "double quotes");
  // As Gmsh reads them: the text up to the next quote, the rest of the line ignored; "" names nothing.
  for (const char* line : {"3 42 \"steel\" extra", "3 42 \"steel\" \"b\"", "3 42 \"steel\"b\"", "3 42 \"steel  "})
    EXPECT_EQ(read_gmsh(replace_line(cube_msh, 6, line), "t.msh").report.label_names.hexes.at(42), "steel") << line;
  EXPECT_TRUE(read_gmsh(replace_line(cube_msh, 6, "3 42 \"\""), "t.msh").report.label_names.hexes.empty());
  expect_parse_error(read_gmsh, replace_line(cube_msh, 6, "4 42 \"steel\""), 6, "dimension 4");
}

TEST(Gmsh, LabelNamesAreWrittenAsPhysicalNamesAndReadBack) {
  HexMesh mesh = read_gmsh(cube_msh, "cube.msh").mesh;
  WriteOptions options;
  options.label_names.hexes = {{42, "hot steel"}, {5, "no hex has label 5"}};
  options.label_names.quads = {{7, "bad \"quoted\" name"}};
  std::ostringstream out;
  write_gmsh(out, mesh, options);
  EXPECT_NE(out.str().find("$PhysicalNames\n1\n3 42 \"hot steel\"\n$EndPhysicalNames\n"), std::string::npos) << out.str();
  const ReadResult back = read_gmsh(out.str(), "back.msh");
  EXPECT_EQ(back.report.label_names.hexes, (std::map<int, std::string>{{42, "hot steel"}}));
  std::ostringstream unnamed;
  write_gmsh(unnamed, mesh, WriteOptions{});
  EXPECT_EQ(unnamed.str().find("$PhysicalNames"), std::string::npos);
  // A name Gmsh cannot hold is left out, with a warning.
  std::vector<std::string> warnings;
  options.warning = [&](const std::string& message) { warnings.push_back(message); };
  options.label_names.hexes = {{42, "a \"quoted\" name"}};
  std::ostringstream quoted;
  write_gmsh(quoted, mesh, options);
  EXPECT_EQ(quoted.str().find("$PhysicalNames"), std::string::npos);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0], "physical volume 42 is named 'a \"quoted\" name', which Gmsh cannot hold (at most 127 "
                         "characters, no double quote, line end or other control character): written without its name");
}

TEST(Gmsh, NodesAndElementsAreNamedByTheirTags) {
  const ReadResult result = read_gmsh(cube_msh, "cube.msh");
  EXPECT_EQ(result.report.vertex_numbers.name(0), "node 10");
  EXPECT_EQ(result.report.vertex_numbers.name(7), "node 1000");
  EXPECT_EQ(result.report.hex_numbers.name(0), "element 2");
}

// cube_msh with surface 1 in physical group 17 and a second quad block on surface 2 (physical 18) holding
// the top face, in reverse, and a quad on no face of the hex.
std::string cube_msh_with_labelled_quads() {
  std::string text = replace_line(cube_msh, 10, "1 0 0 0 1 1 0 1 17 0\n2 0 0 1 1 1 1 2 18 99 0");
  text = replace_line(text, 9, "0 0 2 1");
  text = replace_line(text, 36, "3 4 1 4");  // the $Elements header (line 35 before the extra entity)
  const std::string block = "2 1 3 1\n1 10 20 30 40\n";
  return text.replace(text.find(block), block.size(), block + "2 2 3 2\n3 1000 700 600 500\n4 10 30 700 500\n");
}

// Quad labels' names are physical surface names; a name with a tab is kept, one with a line end is not.
TEST(Gmsh, QuadLabelNamesAreWrittenAsPhysicalSurfaceNames) {
  const HexMesh mesh = read_gmsh(cube_msh_with_labelled_quads(), "cube.msh").mesh;  // quad labels 17 and 18
  WriteOptions options;
  options.label_names.quads = {{17, "inlet\twall"}, {18, "two\nlines"}};
  std::vector<std::string> warnings;
  options.warning = [&](const std::string& message) { warnings.push_back(message); };
  std::ostringstream out;
  write_gmsh(out, mesh, options);
  const ReadResult back = read_gmsh(out.str(), "back.msh");
  EXPECT_EQ(back.report.label_names.quads, (std::map<int, std::string>{{17, "inlet\twall"}}));
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("physical surface 18 is named"), std::string::npos) << warnings[0];
}

TEST(Gmsh, QuadsOnPhysicalSurfacesAreQuadLabels) {
  const ReadResult result = read_gmsh(cube_msh_with_labelled_quads(), "cube.msh");
  ASSERT_EQ(result.mesh.topology().num_hexes(), 1u);
  EXPECT_EQ(result.mesh.hex_label(HexHandle(0)), 42);
  // Node tags 10 20 30 40 are points 0-3, 500 600 700 1000 points 4-7.
  const std::map<std::array<std::uint32_t, 4>, int> expected{{{0, 1, 2, 3}, 17}, {{4, 5, 6, 7}, 18}};
  EXPECT_EQ(test::face_labels_by_vertices(result.mesh), expected);
  EXPECT_EQ(result.report.skipped.count("gmsh element type 3 (quad)"), 0u);
  ASSERT_EQ(result.report.findings.size(), 1u);  // the quad on no face
  EXPECT_EQ(result.report.findings[0].code, "face-not-on-mesh");
  EXPECT_NE(result.report.findings[0].message.find("element 4 of the input"), std::string::npos)
      << result.report.findings[0].message;  // named by its element tag
}

TEST(Gmsh, RoundTripKeepsQuadLabels) {
  const HexMesh mesh = test::grid_with_face_labels();
  std::ostringstream out;
  write_gmsh(out, mesh);
  EXPECT_NE(out.str().find("$Entities\n0 0 3 4\n"), std::string::npos);  // a surface per face label
  const ReadResult back = read_gmsh(out.str(), "round.msh");
  test::expect_same_mesh(mesh, back.mesh);
  EXPECT_EQ(test::face_labels_by_vertices(back.mesh), test::face_labels_by_vertices(mesh));
  EXPECT_TRUE(back.report.skipped.empty());
  EXPECT_TRUE(back.report.findings.empty());
  std::ostringstream plain;
  write_gmsh(plain, test::labelled_grid());
  EXPECT_NE(plain.str().find("$Entities\n0 0 0 4\n"), std::string::npos);
}

// Once a file has a physical group, Gmsh saves only the elements in one (and meshio refuses a volume without
// one): unlabelled hexes beside labelled faces or hexes get the smallest free label, with a warning. A mesh
// with no label at all stays without physical groups, quietly.
TEST(Gmsh, UnlabelledHexesBesideLabelledFacesGetAPhysicalVolume) {
  const HexMesh sides = make_grid({.nx = 2, .ny = 1, .nz = 1, .label_sides = true});
  std::vector<std::string> warnings;
  WriteOptions options;
  options.warning = [&](const std::string& message) { warnings.push_back(message); };
  std::ostringstream out;
  write_gmsh(out, sides, options);
  ASSERT_EQ(warnings, std::vector<std::string>{"the hexes without a label (2) are written with label 1 (Gmsh and meshio keep "
                                               "only the elements of a physical group once a file has one); they read "
                                               "back with it"});
  // Six surfaces with their physical tags 1..6, then one volume with physical tag 1.
  EXPECT_NE(out.str().find("$Entities\n0 0 6 1\n"), std::string::npos);
  EXPECT_NE(out.str().find(" 1 1 0\n$EndEntities"), std::string::npos) << out.str().substr(0, 600);
  const ReadResult back = read_gmsh(out.str(), "sides.msh");
  for (HexHandle h : back.mesh.topology().hexes()) EXPECT_EQ(back.mesh.hex_label(h), 1);
  EXPECT_EQ(test::face_labels_by_vertices(back.mesh), test::face_labels_by_vertices(sides));

  HexMesh mixed = make_grid({.nx = 2, .ny = 1, .nz = 1});
  mixed.set_hex_label(HexHandle(0), 1);
  warnings.clear();
  std::ostringstream mixed_out;
  write_gmsh(mixed_out, mixed, options);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_TRUE(warnings[0].starts_with("the hexes without a label (1) are written with label 2")) << warnings[0];

  warnings.clear();
  std::ostringstream plain;
  write_gmsh(plain, make_grid({.nx = 2, .ny = 1, .nz = 1}), options);
  EXPECT_TRUE(warnings.empty());
  EXPECT_NE(plain.str().find(" 0 0\n$EndEntities"), std::string::npos);
}

TEST(Gmsh, RoundTripKeepsPointsHexesAndLabels) {
  const HexMesh mesh = test::labelled_grid();
  std::ostringstream out;
  write_gmsh(out, mesh);
  EXPECT_TRUE(out.str().starts_with("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n"));
  const ReadResult back = read_gmsh(out.str(), "round.msh");
  test::expect_same_mesh(mesh, back.mesh);  // vertex labels too, as the $NodeData view "label"
  EXPECT_NE(out.str().find("$NodeData\n1\n\"label\"\n"), std::string::npos);
  EXPECT_TRUE(back.report.skipped.empty());
}

// A "label" view written as floats (meshio writes 0.0, 1.0, ...) is taken when every value is whole;
// one that is not is read past and reported, never refused.
TEST(Gmsh, LabelViewsOfWholeFloatsAreLabelsAndOthersAreSkipped) {
  std::ostringstream out;
  write_gmsh(out, test::labelled_grid());
  const std::string text = out.str();
  const std::size_t view = text.find("$NodeData");
  ASSERT_NE(view, std::string::npos);
  std::string whole = text.substr(0, view) + "$NodeData\n1\n\"label\"\n1\n0.0\n3\n0\n1\n2\n1 4.0\n2 -3.0\n$EndNodeData\n";
  const ReadResult labels = read_gmsh(whole, "whole.msh");
  EXPECT_EQ(labels.mesh.vertex_label(VertexHandle(0)), 4);
  EXPECT_EQ(labels.mesh.vertex_label(VertexHandle(1)), -3);
  EXPECT_EQ(labels.mesh.vertex_label(VertexHandle(2)), 0);
  std::string fractional = whole;
  fractional.replace(fractional.find("2 -3.0"), 6, "2 -3.5");
  const ReadResult skipped = read_gmsh(fractional, "fractional.msh");
  EXPECT_EQ(skipped.report.skipped.at("gmsh $NodeData \"label\""), 1u);
  EXPECT_EQ(skipped.mesh.vertex_label(VertexHandle(0)), 0);
}

// Other node-data views (results, as gmsh or a solver writes them) are read past and reported.
TEST(Gmsh, OtherNodeDataViewsAreReadPastAndReported) {
  std::ostringstream out;
  write_gmsh(out, test::labelled_grid());
  std::string text = out.str();
  text += "$NodeData\n1\n\"temperature\"\n1\n0.5\n3\n2\n3\n2\n1 0 0 1\n7 1 1 1\n$EndNodeData\n";
  const ReadResult result = read_gmsh(text, "results.msh");
  EXPECT_EQ(result.report.skipped.at("gmsh $NodeData \"temperature\""), 1u);
  test::expect_same_mesh(test::labelled_grid(), result.mesh);
}

TEST(Gmsh, WritesTheNumbersItIsGivenAndFallsBackWhenTheQuadsWouldNotFit) {
  const HexMesh mesh = test::grid_with_face_labels();
  const std::size_t hexes = mesh.topology().num_hexes();
  WriteOptions options;
  options.hex_numbers = {"element", 0, {}};
  for (std::size_t i = 0; i < hexes; ++i) options.hex_numbers.numbers.push_back(1000 + 10 * i);
  std::ostringstream numbered;
  write_gmsh(numbered, mesh, options);
  const ReadResult back = read_gmsh(numbered.str(), "numbered.msh");
  EXPECT_EQ(back.report.hex_numbers.number(0), 1000u);
  EXPECT_EQ(test::face_labels_by_vertices(back.mesh), test::face_labels_by_vertices(mesh));
  // The largest number leaves no room for the quads' tags after it: elements are numbered 1, 2, ...
  options.hex_numbers.numbers.back() = std::numeric_limits<std::uint64_t>::max() - 1;  // max() is FileNumbers::none
  std::ostringstream full;
  write_gmsh(full, mesh, options);
  const std::string text = full.str();
  const std::size_t at = text.find("$Elements\n");
  std::istringstream header(text.substr(at + 10));
  std::size_t blocks = 0, count = 0, low = 0, high = 0;
  header >> blocks >> count >> low >> high;
  EXPECT_EQ(low, 1u);
  EXPECT_EQ(high, count);
  const ReadResult dense = read_gmsh(text, "dense.msh");
  EXPECT_EQ(dense.report.hex_numbers.name(0), "element 1");
  EXPECT_EQ(test::face_labels_by_vertices(dense.mesh), test::face_labels_by_vertices(mesh));
}

TEST(Gmsh, WritesAnEmptyMesh) {
  const ReadResult back = read_gmsh([] {
    std::ostringstream out;
    write_gmsh(out, HexMesh());
    return out.str();
  }(), "empty.msh");
  EXPECT_EQ(back.mesh.topology().num_vertices(), 0u);
}

// The same box cut into 2 partitions by gmsh (-part 2): its element blocks refer to the partitioned
// entities of $PartitionedEntities, whose physical tags label the hexes as in the unpartitioned file.
TEST(Gmsh, ReadsAPartitionedGmshFileWithItsPhysicalTags) {
  const std::string text = test::project_file("tests/io/data/box_partitioned.msh");
  ASSERT_FALSE(text.empty());
  const ReadResult result = read_gmsh(text, "box_partitioned.msh");
  EXPECT_EQ(result.mesh.topology().num_hexes(), 368u);
  for (HexHandle h : result.mesh.topology().hexes()) ASSERT_EQ(result.mesh.hex_label(h), 7) << h.index();
  EXPECT_FALSE(result.report.skipped.contains("gmsh section $PartitionedEntities"));
  EXPECT_FALSE(has_errors(result.report.findings));
}

// box_surfaces.geo: a 3x3x3 box with physical surfaces 10, 20, 30 (two faces) and 40 and volume 100, meshed
// by gmsh whole and in 2 partitions. The quads of the cut between the partitions lie on surfaces whose parent
// is the volume: they carry its physical tag 100, which must not label them. Both files must give the same
// labels at the same places, 9 quads a face (counted: 3 x 3), the sixth face unlabelled.
TEST(Gmsh, APartitionedFileGivesTheSameFaceLabelsAsTheWholeOne) {
  const auto labels_by_position = [](const HexMesh& mesh) {
    std::map<std::array<long, 3>, int> labels;
    for (QuadHandle q : mesh.topology().quads()) {
      if (mesh.quad_label(q) == 0) continue;
      const Vec3 c = mesh.centroid(q) * 1e6;
      labels[{std::lround(c.x()), std::lround(c.y()), std::lround(c.z())}] = mesh.quad_label(q);
    }
    return labels;
  };
  const ReadResult whole = read_gmsh(test::project_file("tests/io/data/box_surfaces.msh"), "box_surfaces.msh");
  const ReadResult parts =
      read_gmsh(test::project_file("tests/io/data/box_surfaces_partitioned.msh"), "box_surfaces_partitioned.msh");
  const auto expected = labels_by_position(whole.mesh);
  EXPECT_EQ(expected.size(), 45u);
  std::map<int, int> per_label;
  for (const auto& [at, label] : expected) ++per_label[label];
  EXPECT_EQ(per_label, (std::map<int, int>{{10, 9}, {20, 9}, {30, 18}, {40, 9}}));
  EXPECT_EQ(labels_by_position(parts.mesh), expected);
  for (QuadHandle q : parts.mesh.topology().quads())
    if (!parts.mesh.topology().is_boundary(q)) EXPECT_EQ(parts.mesh.quad_label(q), 0) << "quad " << q.index();
}

TEST(Gmsh, ReadsAGmshMadeFile) {
  const std::string text = test::file_text(std::filesystem::path(HEXDUAL_SOURCE_DIR) / "tests/io/data/box.msh");
  ASSERT_FALSE(text.empty());
  const ReadResult result = read_gmsh(text, "box.msh");
  // Counted in the file: $Nodes "27 539 1 539"; element blocks of 8 points, 56 lines, 6 x 42 quads, 368 hexes.
  EXPECT_EQ(result.mesh.topology().num_vertices(), 539u);
  EXPECT_EQ(result.mesh.topology().num_hexes(), 368u);
  EXPECT_EQ(result.report.skipped.at("gmsh element type 15 (point)"), 8u);
  EXPECT_EQ(result.report.skipped.at("gmsh element type 1 (line)"), 56u);
  EXPECT_EQ(result.report.skipped.at("gmsh element type 3 (quad)"), 252u);
  EXPECT_EQ(result.report.skipped.size(), 3u);
  EXPECT_FALSE(has_errors(result.report.findings));
  EXPECT_EQ(result.mesh.hex_label(HexHandle(0)), 7);  // Physical Volume(7) in box.geo
  // The box's surface is the 252 quads gmsh wrote.
  EXPECT_EQ(result.mesh.topology().boundary_quads().size(), 252u);
}

// gmsh itself writes a larger total than its blocks hold when it rewrites a mesh with quads on a surface
// entity (`gmsh -0` of hexdual's output declares 16 nodes for 8): the blocks are read, with a warning.
TEST(Gmsh, ATotalNodeCountTheBlocksDoNotHoldIsAWarning) {
  for (const char* header : {"2 16 10 1000", "2 7 10 1000", "2 99999999999 10 1000"}) {
    const ReadResult result = read_gmsh(replace_line(cube_msh, 14, header), "total.msh");
    EXPECT_EQ(result.mesh.topology().num_vertices(), 8u);
    EXPECT_EQ(result.mesh.topology().num_hexes(), 1u);
    ASSERT_EQ(result.report.findings.size(), 1u) << header;
    EXPECT_EQ(result.report.findings[0].code, "gmsh-node-count");
    EXPECT_EQ(result.report.findings[0].severity, Severity::warning);
  }
}

// Element tags are Gmsh's own numbers for the elements: one that two kept elements share is a warning
// naming it; hexdual's handles are not affected.
TEST(Gmsh, AnElementTagGivenTwiceIsAWarning) {
  const auto repeated_tags = [](const ReadResult& result) {
    std::vector<Finding> found;
    for (const Finding& finding : result.report.findings)
      if (finding.code == "gmsh-element-tag-repeated") found.push_back(finding);
    return found;
  };
  const std::string labelled = cube_msh_with_labelled_quads();  // element tags 1, 2, 3, 4
  EXPECT_TRUE(repeated_tags(read_gmsh(labelled, "ok.msh")).empty());
  // The hex (tag 2) takes the tag of the labelled quad 3 1000 700 600 500 (tag 3).
  const std::string hex_line = "2 10 20 30 40 500 600 700 1000\n";
  std::string text = labelled;
  text.replace(text.find(hex_line), hex_line.size(), "3 10 20 30 40 500 600 700 1000\n");
  const ReadResult result = read_gmsh(text, "twice.msh");
  const std::vector<Finding> found = repeated_tags(result);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].severity, Severity::warning);
  EXPECT_EQ(found[0].file_elements, std::vector<std::uint64_t>{3});
  EXPECT_NE(found[0].message.find("element tag 3"), std::string::npos);
  EXPECT_EQ(result.mesh.topology().num_hexes(), 1u);
  EXPECT_TRUE(result.report.hex_numbers_are_ids);  // the hexes' own tags are distinct: a writer keeps them
  EXPECT_TRUE(read_gmsh(labelled, "ok.msh").report.hex_numbers_are_ids);
  // An unlabelled quad is not kept: cube_msh's quad may share the hex's tag without a warning.
  EXPECT_TRUE(read_gmsh(replace_line(cube_msh, 37, "2 10 20 30 40"), "skipped.msh").report.findings.empty());
}

TEST(Gmsh, BadInputNamesTheLine) {
  expect_parse_error(read_gmsh, replace_line(cube_msh, 2, "2.2 0 8"), 2, "version 2.2 is not supported");
  expect_parse_error(read_gmsh, replace_line(cube_msh, 2, "4.1 1 8"), 2, "binary Gmsh files are not supported");
  expect_parse_error(read_gmsh, replace_line(cube_msh, 1, "$Nodes"), 1, "must start with $MeshFormat");
  expect_parse_error(read_gmsh, replace_line(cube_msh, 21, "1 nan 0"), 21, "not finite");
  expect_parse_error(read_gmsh, replace_line(cube_msh, 39, "2 10 20 30 40 500 600 700 999"), 39, "node tag 999 is not in $Nodes");
  expect_parse_error(read_gmsh, replace_line(cube_msh, 37, "1 10 20 30 999"), 37, "node tag 999 is not in $Nodes");
  expect_parse_error(read_gmsh, replace_line(cube_msh, 28, "500"), 32, "node tag 500 is used twice");
  expect_parse_error(read_gmsh, replace_line(cube_msh, 39, "0 10 20 30 40 500 600 700 1000"), 39, "element tag 0");
  expect_parse_error(read_gmsh, replace_line(cube_msh, 37, "0 10 20 30 40"), 37, "element tag 0");
  expect_parse_error(read_gmsh, replace_line(cube_msh, 24, "3 3 1 99999999999"), 24, "more than the rest");
  expect_parse_error(read_gmsh, replace_line(cube_msh, 33, "$EndNode"), 33, "expected $EndNodes");
  expect_parse_error(read_gmsh, replace_line(cube_msh, 43, "$EndComment"), 41, "$Comments has no $EndComments");
  expect_parse_error(read_gmsh, replace_line(cube_msh, 38, "2 3 5 1"), 38, "hexahedra in an entity of dimension 2");
  expect_parse_error(read_gmsh, std::string("garbage\n"), 1, "expected a $Section");
  expect_parse_error(read_gmsh, std::string(""), 1, "no $MeshFormat");
  expect_parse_error(read_gmsh, cube_msh.substr(0, cube_msh.find("$Nodes")), 13, "no $Nodes");
}

}  // namespace
}  // namespace hexdual
