// Selectors of operation calls: by id, by point and by the input file's number ("hex#1017"), which
// resolve_file_number turns into the id of the entity the file numbers so.
#include "hexdual/ops/operation_call.h"

#include <gtest/gtest.h>

#include "hexdual/generate/grid.h"
#include "hexdual/ops/operation_error.h"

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
  for (const char* bad : {"quad#3", "edge#1", "hex#", "hex#-1", "hex#12a", "hex"})
    EXPECT_THROW((void)parse_selector(bad), std::invalid_argument) << bad;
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

}  // namespace
}  // namespace hexdual
