// operation_warnings: a far point and a face shrink without a valid geometry are warned about; ids, file
// numbers, near points and plain shrinks are not. Distances are measured by hand on the unit grid.
#include "hexdual/ops/operation_warnings.h"

#include <gtest/gtest.h>

#include "hexdual/generate/grid.h"
#include "hexdual/ops/atomic_pillow.h"
#include "hexdual/ops/face_shrink.h"
#include "hexdual/ops/face_shrink_obstacle.h"
#include "hexdual/ops/operation_error.h"

namespace hexdual {
namespace {

TEST(OperationWarnings, APointFarOutsideItsEntityIsNamedWithTheDistance) {
  const HexMesh mesh = make_grid({.nx = 2, .ny = 2, .nz = 2});
  // The nearest quad to (0.5, 0.5, 12) is the top one at (0.5, 0.5, 2), 10 away; its radius is sqrt(2)/2.
  const std::optional<std::string> far = far_point_warning(mesh, parse_selector("quad@0.5,0.5,12"));
  ASSERT_TRUE(far.has_value());
  EXPECT_NE(far->find("'quad@0.5,0.5,12' is 10 from the nearest quad (quad:"), std::string::npos) << *far;
  EXPECT_NE(far->find("its radius is 0.707"), std::string::npos) << *far;
  // Within twice the radius (1.414): no warning; ids, vertices and file numbers are never far.
  EXPECT_FALSE(far_point_warning(mesh, parse_selector("quad@0.5,0.5,3.4")));
  EXPECT_TRUE(far_point_warning(mesh, parse_selector("quad@0.5,0.5,3.5")));
  EXPECT_FALSE(far_point_warning(mesh, parse_selector("quad:3")));
  EXPECT_FALSE(far_point_warning(mesh, parse_selector("vertex@9,9,9")));
  EXPECT_FALSE(far_point_warning(mesh, parse_selector("hex#3")));
  // Hexes and edges too: the centre hex of the 2^3 block at (0.5, 0.5, 0.5), radius sqrt(3)/2.
  EXPECT_TRUE(far_point_warning(mesh, parse_selector("hex@0.5,0.5,-2")));
  EXPECT_FALSE(far_point_warning(mesh, parse_selector("edge@0.5,0,0")));
}

TEST(OperationWarnings, AFaceShrinkOfAShrinksInnerQuadIsWarnedAboutWithTheCall) {
  HexMesh mesh = make_grid({.nx = 4, .ny = 3, .nz = 3});
  const OperationCall call = parse_operation("fs quad@2,1.5,1.5");
  EXPECT_TRUE(operation_warnings(mesh, call).empty());
  (void)apply_operation(mesh, resolve_operation(mesh, call));
  // The inner quad (at the same centroid, so the same point picks it) has an edge with 3 hexes.
  const std::vector<std::string> warnings = operation_warnings(mesh, call);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0].rfind("fs quad@2,1.5,1.5: edge ", 0), 0u) << warnings[0];
  EXPECT_NE(warnings[0].find("has 3 hexes"), std::string::npos) << warnings[0];
  // Named by id, the same quad gets the same warning; other operations on it get none.
  const OperationCall by_id = resolve_operation(mesh, call);
  ASSERT_NE(by_id.text, call.text);
  EXPECT_EQ(operation_warnings(mesh, by_id).size(), 1u);
  EXPECT_TRUE(operation_warnings(mesh, parse_operation("ap quad@2,1.5,1.5")).empty());
  // A selector that names nothing warns about nothing: the operation reports it.
  EXPECT_TRUE(operation_warnings(mesh, parse_operation("fs quad:100000")).empty());
}

// Between the two hexes of an atomic pillow (they share 5 quads) face shrink is refused
// (hexes-share-only-the-quad); a warning that its geometry cannot be valid would contradict the refusal
// that follows it (review), so there is none.
TEST(OperationWarnings, AFaceShrinkThatWillBeRefusedGetsNoGeometryWarning) {
  HexMesh mesh = make_grid({.nx = 3, .ny = 3, .nz = 3});
  const TopologyChange ap = atomic_pillow(mesh, mesh.topology().hex_quads(HexHandle(13))[1]);
  QuadHandle shared;  // a side quad both pillow hexes have
  for (QuadHandle q : ap.created_quads)
    if (mesh.topology().num_quad_hexes(q) == 2) shared = q;
  ASSERT_TRUE(shared.is_valid());
  const OperationCall call = parse_operation("fs quad:" + std::to_string(shared.index()));
  EXPECT_THROW(check_face_shrink(mesh, shared), OperationError);
  EXPECT_TRUE(face_shrink_obstacle(mesh, shared));  // what the warning would have said
  EXPECT_TRUE(operation_warnings(mesh, call).empty());
}

}  // namespace
}  // namespace hexdual
