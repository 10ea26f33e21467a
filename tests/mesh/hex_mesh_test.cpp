// HexMesh's setters check their handles: a dead, invalid or foreign one is a TopologyError, not a write past
// the arrays (review: set_hex_label(HexHandle(215)) on a one-hex mesh wrote into other memory).
#include <gtest/gtest.h>

#include "hexdual/generate/grid.h"
#include "hexdual/mesh/hex_mesh.h"
#include "hexdual/ops/face_shrink.h"
#include "mesh_fingerprint.h"

namespace hexdual {
namespace {

TEST(HexMesh, ASetterGivenAHandleThatIsNotLiveThrowsAndChangesNothing) {
  HexMesh mesh = make_grid({.nx = 1, .ny = 1, .nz = 2});
  const HexMesh before = mesh;
  EXPECT_THROW(mesh.set_hex_label(HexHandle(215), 3), TopologyError);
  EXPECT_THROW(mesh.set_quad_label(QuadHandle(), 3), TopologyError);
  EXPECT_THROW(mesh.set_vertex_label(VertexHandle(12), 3), TopologyError);  // 12 vertices: 0..11
  EXPECT_THROW(mesh.set_position(VertexHandle(), Vec3(1, 2, 3)), TopologyError);
  // A deleted entity's slot is not live either: face shrink deletes the quad between the two hexes.
  HexMesh shrunk = make_grid({.nx = 1, .ny = 1, .nz = 2});
  const QuadHandle middle = shrunk.topology().hex_quads(HexHandle(0))[5];
  ASSERT_FALSE(shrunk.topology().is_boundary(middle));
  (void)face_shrink(shrunk, middle);
  ASSERT_FALSE(shrunk.topology().is_alive(middle));
  try {
    shrunk.set_quad_label(middle, 7);
    ADD_FAILURE() << "a deleted quad took a label";
  } catch (const TopologyError& error) {
    EXPECT_EQ(std::string(error.what()), "set_quad_label: quad " + std::to_string(middle.index()) + " does not exist");
  }
  EXPECT_EQ(test::fingerprint(mesh), test::fingerprint(before));
  // A live handle still works.
  mesh.set_hex_label(HexHandle(1), 4);
  EXPECT_EQ(mesh.hex_label(HexHandle(1)), 4);
}

}  // namespace
}  // namespace hexdual
