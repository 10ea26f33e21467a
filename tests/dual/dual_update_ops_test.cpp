// After every operation, the dual brought up to date locally from the operation's edit log equals a full
// rebuild (issue: the dual kept up to date).
#include <gtest/gtest.h>

#include "hexdual/dual/dual_update.h"
#include "hexdual/generate/grid.h"
#include "hexdual/mesh/edit_log.h"
#include "hexdual/ops/atomic_pillow.h"
#include "hexdual/ops/face_shrink.h"
#include "hexdual/ops/open_collapse.h"

#include "test_support.h"

namespace hexdual {
namespace {

using test::quad_between;

// Runs `operation` with a log attached, updates `dual` from the log, and compares with a rebuild.
template <class Operation>
TopologyChange step(HexMesh& mesh, HexDual& dual, Operation operation) {
  EditLog log;
  mesh.set_edit_log(&log);
  const TopologyChange change = operation();
  mesh.set_edit_log(nullptr);
  update_dual(dual, mesh.topology(), log);
  EXPECT_TRUE(dual == HexDual::build(mesh.topology()));
  return change;
}

TEST(DualUpdateAfterOperations, EqualsARebuildAfterEveryStep) {
  // A 4x4x4 grid: vertex (i,j,k) is i + 5 (j + 5 k), hex (i,j,k) is i + 4 (j + 4 k).
  HexMesh mesh = make_grid({.nx = 4, .ny = 4, .nz = 4});
  HexDual dual = HexDual::build(mesh.topology());
  const std::size_t sheets_before = dual.sheets().size();
  // AP adds one sheet.
  const TopologyChange ap = step(mesh, dual, [&] { return atomic_pillow(mesh, quad_between(mesh, HexHandle(0), HexHandle(1))); });
  EXPECT_EQ(dual.sheets().size(), sheets_before + 1);
  // FS adds no sheet.
  const TopologyChange fs = step(mesh, dual, [&] { return face_shrink(mesh, quad_between(mesh, HexHandle(63), HexHandle(47))); });
  EXPECT_EQ(dual.sheets().size(), sheets_before + 1);
  // OC1 on the two quads opposite each other around the interior edge (1,2,2)-(2,2,2), then OC3 undoing it.
  EdgeHandle interior;
  for (EdgeHandle e : mesh.topology().edges_at_vertex(VertexHandle(61)))
    for (VertexHandle v : mesh.topology().edge_vertices(e))
      if (v == VertexHandle(62)) interior = e;
  ASSERT_TRUE(interior.is_valid());
  const EdgeStar star = mesh.topology().edge_star(interior);
  ASSERT_EQ(star.quads.size(), 4u);
  step(mesh, dual, [&] { return open_collapse(mesh, star.quads[0], star.quads[2]); });
  // Undo what can be undone: FS^-1 on the inner quad, AP^-1 on a pillow hex.
  step(mesh, dual, [&] { return face_shrink_inverse(mesh, fs.created_quads[0]); });
  step(mesh, dual, [&] { return atomic_pillow_inverse(mesh, ap.created_hexes[0]); });
}

}  // namespace
}  // namespace hexdual
