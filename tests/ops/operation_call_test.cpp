// Selectors of operation calls: by id, by point and by the input file's number ("hex#1017"), which
// resolve_file_number turns into the id of the entity the file numbers so; and points that name several
// legal places, which are one place only when they make the same mesh.
#include "hexdual/ops/operation_call.h"

#include <gtest/gtest.h>

#include "hexdual/generate/grid.h"
#include "hexdual/mesh/mesh_isomorphism.h"
#include "hexdual/ops/operation_error.h"
#include "mesh_fingerprint.h"

namespace hexdual {
namespace {

TEST(Selector, ParsesIdsPointsAndFileNumbers) {
  const EntitySelector by_id = parse_selector("quad:12");
  EXPECT_EQ(by_id.kind, EntityKind::quad);
  EXPECT_EQ(by_id.id, 12u);
  const EntitySelector by_point = parse_selector("hex@0.5,1,-2");
  EXPECT_FALSE(by_point.id.has_value());
  EXPECT_EQ(by_point.point, Vec3(0.5, 1, -2));
  const EntitySelector by_number = parse_selector("hex#1017");
  EXPECT_EQ(by_number.kind, EntityKind::hex);
  EXPECT_EQ(by_number.file_number, 1017u);
  EXPECT_FALSE(by_number.id.has_value());
  EXPECT_EQ(parse_selector("vertex#9").file_number, 9u);
  for (const char* bad : {"quad#3", "edge#1", "hex#", "hex#-1", "hex#12a", "hex", "quad:+", "quad:++3", "quad:+-3"})
    EXPECT_THROW((void)parse_selector(bad), std::invalid_argument) << bad;
  // A '+' before a number, as people write it.
  EXPECT_EQ(parse_selector("quad:+12").id, 12u);
  EXPECT_EQ(parse_selector("hex@+0.5,1,+2").point, Vec3(0.5, 1, 2));
}

TEST(Selector, ANumberTooLargeIsCalledSo) {
  for (const char* text : {"quad:4294967296", "hex#99999999999999999999999"}) {
    try {
      (void)parse_selector(text);
      ADD_FAILURE() << text;
    } catch (const std::invalid_argument& error) {
      EXPECT_NE(std::string(error.what()).find("too large"), std::string::npos) << error.what();
    }
  }
  try {
    (void)parse_operation("dice-sheet edge:0 3000000000");
    ADD_FAILURE() << "parsed";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("'3000000000' is too large (or too small) for a number of sheets"),
              std::string::npos)
        << error.what();
  }
  EXPECT_EQ(parse_operation("dice-sheet edge:0 +3").parts, 3);
  // A coordinate too large for a double is called so; one too small to tell from 0 is taken.
  try {
    (void)parse_selector("quad@1e400,0,0");
    ADD_FAILURE() << "parsed";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("'1e400' is too large"), std::string::npos) << error.what();
  }
  EXPECT_LT(std::abs(parse_selector("quad@1e-400,0,0").point.x()), 1e-300);
}

TEST(Selector, FileNumbersResolveToTheEntityTheFileNumbersSo) {
  const HexMesh mesh = make_grid({.nx = 3});
  const FileNumbers hexes{"element", 0, {70, 5, 1017}};
  const FileNumbers vertices{"node", 1, {}};
  const EntitySelector hex = resolve_file_number(mesh, parse_selector("hex#1017"), vertices, hexes);
  EXPECT_EQ(hex.id, 2u);
  EXPECT_FALSE(hex.file_number.has_value());
  EXPECT_EQ(select_entities(mesh, hex), std::vector<std::uint32_t>{2});
  EXPECT_EQ(resolve_file_number(mesh, parse_selector("vertex#9"), vertices, hexes).id, 8u);
  // Other selectors are as they were; a number no entity has is an OperationError naming it.
  EXPECT_EQ(resolve_file_number(mesh, parse_selector("hex:1"), vertices, hexes).id, 1u);
  try {
    (void)resolve_file_number(mesh, parse_selector("hex#4"), vertices, hexes);
    ADD_FAILURE() << "hex#4 resolved";
  } catch (const OperationError& error) {
    EXPECT_NE(std::string(error.what()).find("no element 4 of the input file"), std::string::npos) << error.what();
  }
  // An unresolved file number is not guessed at.
  EXPECT_THROW((void)select_entities(mesh, parse_selector("hex#5")), OperationError);
}

// A comment starts at a '#' at the start of a line or after a blank; inside a word it names a file number.
TEST(Selector, ScriptsTellFileNumbersFromComments) {
  const std::vector<OperationCall> calls = parse_script("# a comment\nap-inverse hex#12 # pillow\n  #\nfs quad:3\t# x\n");
  ASSERT_EQ(calls.size(), 2u);
  EXPECT_EQ(calls[0].line, 2u);
  EXPECT_EQ(calls[0].arguments[0].file_number, 12u);
  EXPECT_EQ(calls[1].line, 4u);
  EXPECT_THROW((void)parse_script("fs quad:3#x\n"), ScriptError);  // "quad:3#x" holds no comment
}

TopologyChange run(HexMesh& mesh, const std::string& line) { return apply_operation(mesh, parse_operation(line, 1)); }

std::string point_of(const Vec3& p) { return std::to_string(p.x()) + "," + std::to_string(p.y()) + "," + std::to_string(p.z()); }

// The two hexes of a pillow are on the same 8 vertices, so a point names both; either removes the pillow.
TEST(Selector, APointNamesAPillowForApInverse) {
  const HexMesh grid = make_grid({.nx = 3, .ny = 3, .nz = 3});
  HexMesh mesh = grid;
  const TopologyChange pillow = run(mesh, "ap quad@1.5,1.5,1");
  ASSERT_EQ(pillow.created_hexes.size(), 2u);  // operations.md: AP adds 2 hexes
  const Vec3 centre = mesh.centroid(pillow.created_hexes[0]);
  ASSERT_EQ(select_entities(mesh, parse_selector("hex@" + point_of(centre))).size(), 2u);
  (void)run(mesh, "ap-inverse hex@" + point_of(centre));
  EXPECT_EQ(mesh.topology().num_hexes(), grid.topology().num_hexes());
  EXPECT_TRUE(find_isomorphism_fixing_boundary(mesh, grid, 1e-9).has_value());
}

// After an OC1, the two quads of the doubled face have one centroid (with others of the collapsed region):
// of what "oc-inverse quad@P quad@P" names, the legal places are those two quads in both orders, which
// merge the same two quads.
TEST(Selector, APointNamesTheDoubledQuadsForOcInverse) {
  const HexMesh grid = make_grid({.nx = 4, .ny = 4, .nz = 4});
  HexMesh mesh = grid;
  (void)run(mesh, "oc quad@1.5,1.5,2 quad@1.5,2.5,2");
  ASSERT_GE(select_entities(mesh, parse_selector("quad@1.5,1.5,2")).size(), 2u);
  (void)run(mesh, "oc-inverse quad@1.5,1.5,2 quad@1.5,1.5,2");
  EXPECT_TRUE(find_isomorphism_fixing_boundary(mesh, grid, 1e-9).has_value());
}

// Places that make different meshes stay an ambiguity: the centre of the middle hex of a 3^3 grid is
// equally near its 6 faces, all interior, and a face shrink of each is a different mesh.
TEST(Selector, APointNamingDifferentLegalPlacesIsRefusedListingThem) {
  HexMesh mesh = make_grid({.nx = 3, .ny = 3, .nz = 3});
  const HexMesh before = mesh;
  try {
    (void)run(mesh, "fs quad@1.5,1.5,1.5");
    ADD_FAILURE() << "an ambiguous face shrink was applied";
  } catch (const OperationError& error) {
    EXPECT_EQ(error.precondition(), "unambiguous-selection");
    const std::string what = error.what();
    std::size_t places = 0;
    for (std::size_t at = what.find("quad:"); at != std::string::npos; at = what.find("quad:", at + 1)) ++places;
    EXPECT_EQ(places, 6u) << what;
  }
  EXPECT_EQ(mesh.topology().num_hexes(), before.topology().num_hexes());
  EXPECT_EQ(mesh.topology().quad_capacity(), before.topology().quad_capacity());
}

// Two points near one quad's centroid pick that quad twice: the refusal names both selectors and the quad
// (review: "quad 24 is given twice" read as a typo in the script). The same selector twice keeps the plain
// message.
TEST(Selector, TwoSelectorsPickingOneQuadAreNamedInTheRefusal) {
  HexMesh mesh = make_grid({.nx = 3, .ny = 3, .nz = 3});
  const std::string before = test::fingerprint(mesh);
  try {
    (void)run(mesh, "oc quad@1.5,1.5,1 quad@1.4,1.6,1.05");
    ADD_FAILURE() << "an open-collapse of one quad with itself ran";
  } catch (const OperationError& error) {
    EXPECT_EQ(error.precondition(), "same-quad");
    EXPECT_NE(std::string(error.what()).find("'quad@1.5,1.5,1' and 'quad@1.4,1.6,1.05' both select quad "),
              std::string::npos)
        << error.what();
  }
  try {
    (void)run(mesh, "oc quad:24 quad:24");
    ADD_FAILURE() << "an open-collapse of one quad with itself ran";
  } catch (const OperationError& error) {
    EXPECT_NE(std::string(error.what()).find("quad 24 is given twice"), std::string::npos) << error.what();
  }
  EXPECT_EQ(test::fingerprint(mesh), before);
}

// resolve_operation names the place by ids: after a pillow on the top face of a cube, "fs quad@top" can only
// mean the original quad (the pillow's copy lies between the two pillow hexes, which share 5 quads).
TEST(Selector, ResolvingACallNamesThePlaceItChangesById) {
  HexMesh mesh = make_grid({});
  const QuadHandle top = mesh.topology().hex_quads(HexHandle(0))[5];
  (void)run(mesh, "ap quad:" + std::to_string(top.index()));
  const OperationCall resolved = resolve_operation(mesh, parse_operation("fs quad@0.5,0.5,1"));
  EXPECT_EQ(resolved.text, "fs quad:" + std::to_string(top.index()));
  ASSERT_EQ(resolved.arguments.size(), 1u);
  EXPECT_EQ(resolved.arguments[0].id, top.index());
  // The patch form keeps its "/".
  const HexMesh grid = make_grid({.nx = 3, .ny = 3, .nz = 3});
  const OperationCall patch =
      resolve_operation(grid, parse_operation("oc-patch quad@1.5,1.5,1 quad@0.5,1.5,1 / quad@1.5,2.5,1 quad@0.5,2.5,1"));
  EXPECT_EQ(std::count(patch.text.begin(), patch.text.end(), '/'), 1) << patch.text;
  EXPECT_EQ(patch.text.substr(0, 14), "oc-patch quad:") << patch.text;
  const OperationCall again = parse_operation(patch.text);
  EXPECT_EQ(again.kept_count, 2u);
  EXPECT_EQ(again.arguments.size(), 4u);
  // apply_operation hands out the call it resolved before it changed the mesh: the same text.
  OperationCall as_run;
  const TopologyChange change = apply_operation(mesh, parse_operation("fs quad@0.5,0.5,1"), &as_run);
  EXPECT_EQ(as_run.text, "fs quad:" + std::to_string(top.index()));
  // A face shrink (operations.md): the ring of 4, and the two hexes of the quad re-made on its copy.
  EXPECT_EQ(change.created_hexes.size(), 4u + 2u);
  EXPECT_EQ(change.deleted_hexes.size(), 2u);
}

}  // namespace
}  // namespace hexdual
