// The journal and all_or_nothing: undo restores a mesh exactly (handles included), redo replays exactly,
// and an edit that throws half-way leaves nothing behind.
#include "hexdual/ops/journal.h"

#include <gtest/gtest.h>

#include "hexdual/generate/grid.h"
#include "hexdual/ops/atomic_pillow.h"
#include "hexdual/ops/face_shrink.h"
#include "ops_test_support.h"

#include "test_support.h"

namespace hexdual {
namespace {

using test::quad_between;

TEST(Journal, UndoAndRedoAreExact) {
  HexMesh mesh = make_grid({.nx = 3, .ny = 2, .nz = 2, .jitter = 0.1, .seed = 5});
  Journal journal;
  const std::string original = test::fingerprint(mesh);
  const TopologyChange fs = journal.apply(mesh, "fs", [&] { return face_shrink(mesh, quad_between(mesh, HexHandle(0), HexHandle(1))); });
  const std::string after_fs = test::fingerprint(mesh);
  journal.apply(mesh, "ap", [&] { return atomic_pillow(mesh, fs.created_quads[0]); });
  const std::string after_ap = test::fingerprint(mesh);
  EXPECT_EQ(journal.num_applied(), 2u);
  journal.undo(mesh);
  EXPECT_EQ(test::fingerprint(mesh), after_fs);
  journal.undo(mesh);
  EXPECT_EQ(test::fingerprint(mesh), original);
  EXPECT_FALSE(journal.can_undo());
  EXPECT_THROW(journal.undo(mesh), std::logic_error);
  journal.redo(mesh);
  EXPECT_EQ(test::fingerprint(mesh), after_fs);
  journal.redo(mesh);
  EXPECT_EQ(test::fingerprint(mesh), after_ap);
  EXPECT_TRUE(test::broken_incidences(mesh).empty());
}

TEST(Journal, ANewStepAfterUndoDropsTheUndoneOnes) {
  HexMesh mesh = make_grid({.nx = 2});
  Journal journal;
  const QuadHandle shared = quad_between(mesh, HexHandle(0), HexHandle(1));
  journal.apply(mesh, "ap", [&] { return atomic_pillow(mesh, shared); });
  journal.undo(mesh);
  journal.apply(mesh, "fs", [&] { return face_shrink(mesh, shared); });
  EXPECT_EQ(journal.num_steps(), 1u);
  EXPECT_EQ(journal.description(0), "fs");
  EXPECT_FALSE(journal.can_redo());
}

TEST(AllOrNothing, AnEditThatThrowsHalfWayIsRolledBack) {
  HexMesh mesh = make_grid({.nx = 2, .ny = 2});
  const std::string before = test::fingerprint(mesh);
  EXPECT_THROW(all_or_nothing(mesh,
                              [&]() -> int {
                                face_shrink(mesh, quad_between(mesh, HexHandle(0), HexHandle(1)));
                                mesh.set_position(VertexHandle(0), Vec3(9, 9, 9));
                                mesh.delete_hex(HexHandle(3));
                                throw std::runtime_error("fails half-way");
                              }),
               std::runtime_error);
  EXPECT_EQ(test::fingerprint(mesh), before);
  EXPECT_EQ(mesh.edit_log(), nullptr);
}

}  // namespace
}  // namespace hexdual
