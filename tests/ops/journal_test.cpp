// The journal, the edit log and all_or_nothing: undo restores a mesh exactly (handles included), redo
// replays exactly, a replacement of the whole mesh is one edit like any other, and an edit that throws
// half-way leaves nothing behind.
#include "hexdual/ops/journal.h"

#include <gtest/gtest.h>

#include "hexdual/generate/grid.h"
#include "hexdual/mesh/edit_log.h"
#include "hexdual/ops/atomic_pillow.h"
#include "hexdual/ops/face_shrink.h"
#include "ops_test_support.h"

#include "test_support.h"

namespace hexdual {
namespace {

using test::quad_between;

TEST(EditLog, AReplacementOfTheWholeMeshIsUndoneAndRedoneInPlace) {
  HexMesh mesh = make_grid({.nx = 2, .ny = 1, .nz = 1});
  const std::string original = test::fingerprint(mesh);
  EditLog log;
  mesh.set_edit_log(&log);
  mesh.set_position(VertexHandle(0), Vec3(-0.1, 0, 0));  // edits before and after the replacement
  const std::string moved = test::fingerprint(mesh);
  mesh.replace_with(make_grid({.nx = 1, .ny = 3, .nz = 2}));
  EXPECT_EQ(mesh.edit_log(), &log);  // the mesh keeps its log
  const std::string replaced = test::fingerprint(mesh);
  (void)mesh.add_vertex(Vec3(5, 5, 5));
  const std::string last = test::fingerprint(mesh);
  mesh.set_edit_log(nullptr);
  EXPECT_TRUE(log.replaces_mesh());
  EXPECT_EQ(log.edits_since_replacement().size(), 1u);
  undo_edits(mesh, log);
  EXPECT_EQ(test::fingerprint(mesh), original);
  redo_edits(mesh, log);
  EXPECT_EQ(test::fingerprint(mesh), last);
  undo_edits(mesh, log);
  redo_edits(mesh, log);
  EXPECT_EQ(test::fingerprint(mesh), last);
  // Dropping records drops the states only they held.
  undo_edits(mesh, log);
  log.truncate(2);
  redo_edits(mesh, log);
  EXPECT_EQ(test::fingerprint(mesh), replaced);
  undo_edits(mesh, log);
  log.truncate(1);
  EXPECT_FALSE(log.replaces_mesh());
  redo_edits(mesh, log);
  EXPECT_EQ(test::fingerprint(mesh), moved);
}

TEST(EditLog, ACopyOfALogWithAReplacementIsIndependent) {
  HexMesh mesh = make_grid({.nx = 1, .ny = 1, .nz = 1});
  const std::string original = test::fingerprint(mesh);
  EditLog log;
  mesh.set_edit_log(&log);
  mesh.replace_with(make_grid({.nx = 2, .ny = 2, .nz = 1}));
  mesh.set_edit_log(nullptr);
  const std::string replaced = test::fingerprint(mesh);
  // The copy and the original log each undo their own mesh.
  const EditLog copy = log;
  HexMesh preview = mesh;
  undo_edits(preview, copy);
  EXPECT_EQ(test::fingerprint(preview), original);
  undo_edits(mesh, log);
  EXPECT_EQ(test::fingerprint(mesh), original);
  // Undoing it twice, or redoing it while applied, is refused and changes nothing.
  EXPECT_THROW(undo_edits(mesh, log), std::logic_error);
  EXPECT_EQ(test::fingerprint(mesh), original);
  redo_edits(mesh, log);
  EXPECT_EQ(test::fingerprint(mesh), replaced);
  EXPECT_THROW(redo_edits(mesh, log), std::logic_error);
  EXPECT_EQ(test::fingerprint(mesh), replaced);
}

TEST(EditLog, AppendedLogsKeepEachReplacementsState) {
  HexMesh mesh = make_grid({.nx = 1, .ny = 1, .nz = 1});
  const std::string first = test::fingerprint(mesh);
  EditLog one, two, both;
  mesh.set_edit_log(&one);
  mesh.replace_with(make_grid({.nx = 2, .ny = 1, .nz = 1}));
  const std::string second = test::fingerprint(mesh);
  mesh.set_edit_log(&two);
  mesh.replace_with(make_grid({.nx = 3, .ny = 1, .nz = 1}));
  const std::string third = test::fingerprint(mesh);
  mesh.set_edit_log(nullptr);
  both.append(one);
  both.append(two);
  ASSERT_EQ(both.edits().size(), 2u);
  undo_edits(mesh, both);
  EXPECT_EQ(test::fingerprint(mesh), first);
  redo_edits(mesh, one);  // the logs share the states, so each undoes and redoes its own part
  EXPECT_EQ(test::fingerprint(mesh), second);
  redo_edits(mesh, two);
  EXPECT_EQ(test::fingerprint(mesh), third);
}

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

// Assigning another mesh inside a step is an edit as replace_with is: undo brings the old one back, redo
// the assigned one (a move-assignment used to take the other mesh's null log pointer: nothing was recorded).
TEST(Journal, AnAssignmentInsideAStepIsUndoneAndRedone) {
  HexMesh mesh = make_grid({.nx = 2, .ny = 1, .nz = 1, .jitter = 0.1, .seed = 3});
  const std::string original = test::fingerprint(mesh);
  Journal journal;
  journal.apply(mesh, "move", [&] {
    mesh = make_grid({.nx = 1, .ny = 2, .nz = 3});
    return TopologyChange{};
  });
  const std::string moved = test::fingerprint(mesh);
  const HexMesh other = make_grid({.nx = 3, .ny = 1, .nz = 1});
  journal.apply(mesh, "copy", [&] {
    mesh = other;
    return TopologyChange{};
  });
  EXPECT_EQ(test::fingerprint(mesh), test::fingerprint(other));
  EXPECT_EQ(mesh.edit_log(), nullptr);  // the journal detached its log after each step
  journal.undo(mesh);
  EXPECT_EQ(test::fingerprint(mesh), moved);
  journal.undo(mesh);
  EXPECT_EQ(test::fingerprint(mesh), original);
  journal.redo(mesh);
  journal.redo(mesh);
  EXPECT_EQ(test::fingerprint(mesh), test::fingerprint(other));
}

// Without a log, assignment is a plain copy or move, and a copy is never attached to the original's log.
TEST(EditLog, AssignmentWithoutALogRecordsNothingAndKeepsNoLog) {
  HexMesh mesh = make_grid({.nx = 1, .ny = 1, .nz = 1});
  EditLog log;
  mesh.set_edit_log(&log);
  HexMesh copy = mesh;
  EXPECT_EQ(copy.edit_log(), nullptr);
  HexMesh target;
  target = mesh;
  EXPECT_EQ(target.edit_log(), nullptr);
  EXPECT_EQ(test::fingerprint(target), test::fingerprint(mesh));
  target = make_grid({.nx = 2, .ny = 2, .nz = 2});
  EXPECT_EQ(target.topology().num_hexes(), 8u);
  EXPECT_EQ(log.edits().size(), 0u);
  mesh.set_edit_log(nullptr);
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

// An edit outside the journal that creates or deletes entities makes its records unfit: undo, redo and
// take_back refuse, changing nothing (review: undo threw half-way and left a broken mesh); a new step drops
// the older ones. Compacting inside a step is refused before anything changes.
TEST(Journal, AnEditOutsideTheJournalIsNoticedBeforeUndoChangesAnything) {
  HexMesh mesh = make_grid({.nx = 3, .ny = 2, .nz = 2});
  Journal journal;
  const TopologyChange fs = journal.apply(mesh, "fs", [&] { return face_shrink(mesh, quad_between(mesh, HexHandle(0), HexHandle(1))); });
  (void)atomic_pillow(mesh, fs.created_quads[1]);  // outside the journal
  const std::string edited = test::fingerprint(mesh);
  for (const char* what : {"undo", "take back"}) {
    try {
      if (std::string(what) == "undo") journal.undo(mesh);
      else (void)journal.take_back(mesh);
      ADD_FAILURE() << what << " went ahead";
    } catch (const std::logic_error& error) {
      EXPECT_NE(std::string(error.what()).find("edited outside the journal"), std::string::npos) << error.what();
    }
    EXPECT_EQ(test::fingerprint(mesh), edited) << what;
    EXPECT_EQ(journal.num_applied(), 1u) << what;
  }
  // A new step drops the older one, which can no longer be undone, and is itself undone exactly.
  const std::string before_ap = test::fingerprint(mesh);
  journal.apply(mesh, "ap", [&] { return atomic_pillow(mesh, mesh.topology().hex_quads(HexHandle(2))[1]); });
  EXPECT_EQ(journal.num_steps(), 1u);
  EXPECT_EQ(journal.description(0), "ap");
  journal.undo(mesh);
  EXPECT_EQ(test::fingerprint(mesh), before_ap);
  EXPECT_FALSE(journal.can_undo());
  EXPECT_TRUE(test::broken_incidences(mesh).empty());
  // compact() inside a step: refused, the mesh and the journal as they were.
  EXPECT_THROW(journal.apply(mesh, "compact", [&] { return mesh.compact(); }), std::logic_error);
  EXPECT_EQ(test::fingerprint(mesh), before_ap);
  EXPECT_EQ(journal.num_steps(), 1u);
}

TEST(Journal, TakeBackUndoesTheNewestStepAndForgetsIt) {
  HexMesh mesh = make_grid({.nx = 2});
  Journal journal;
  const std::string original = test::fingerprint(mesh);
  const QuadHandle shared = quad_between(mesh, HexHandle(0), HexHandle(1));
  journal.apply(mesh, "fs", [&] { return face_shrink(mesh, shared); });
  const std::string after_fs = test::fingerprint(mesh);
  const HexTopology::Capacities before_ap = mesh.topology().capacities();
  const TopologyChange ap = journal.apply(mesh, "ap", [&] { return atomic_pillow(mesh, QuadHandle(0)); });
  journal.take_back(mesh);
  EXPECT_EQ(test::fingerprint(mesh), after_fs);
  EXPECT_EQ(mesh.topology().capacities(), before_ap);  // its slots are given back: the same ids come next
  EXPECT_EQ(journal.apply(mesh, "ap", [&] { return atomic_pillow(mesh, QuadHandle(0)); }).created_hexes,
            ap.created_hexes);
  journal.take_back(mesh);
  EXPECT_EQ(journal.num_steps(), 1u);
  EXPECT_FALSE(journal.can_redo());
  journal.undo(mesh);
  EXPECT_EQ(test::fingerprint(mesh), original);
  EXPECT_THROW(journal.take_back(mesh), std::logic_error);
}

TEST(Journal, TakingBackTheLatestStepGivesBackTheRedoHistoryItDropped) {
  HexMesh mesh = make_grid({.nx = 2});
  Journal journal;
  const QuadHandle shared = quad_between(mesh, HexHandle(0), HexHandle(1));
  journal.apply(mesh, "fs", [&] { return face_shrink(mesh, shared); });
  const std::string after_fs = test::fingerprint(mesh);
  journal.apply(mesh, "ap", [&] { return atomic_pillow(mesh, QuadHandle(0)); });
  const std::string after_ap = test::fingerprint(mesh);
  journal.undo(mesh);  // "ap" can be redone
  const QuadHandle other = mesh.topology().boundary_quads().back();
  journal.apply(mesh, "ap 1", [&] { return atomic_pillow(mesh, other); });  // drops it
  EXPECT_FALSE(journal.can_redo());
  EXPECT_EQ(journal.take_back(mesh), 1u);  // as if "ap 1" had never run: "ap" can be redone again
  EXPECT_EQ(test::fingerprint(mesh), after_fs);
  ASSERT_TRUE(journal.can_redo());
  EXPECT_EQ(journal.description(1), "ap");
  journal.redo(mesh);
  EXPECT_EQ(test::fingerprint(mesh), after_ap);
  // Only the step applied last gives them back: after an undo, taking back an older step does not.
  journal.undo(mesh);
  journal.apply(mesh, "ap 1", [&] { return atomic_pillow(mesh, other); });
  journal.undo(mesh);
  EXPECT_EQ(journal.take_back(mesh), 0u);  // takes back "fs", and forgets what came after it
  EXPECT_EQ(journal.num_steps(), 0u);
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

TEST(AllOrNothing, ARolledBackRunGivesBackTheHandlesItTook) {
  HexMesh mesh = make_grid({.nx = 2, .ny = 2, .nz = 2});
  mesh.set_quad_label(QuadHandle(0), 4);  // labels are kept per slot too
  HexMesh untouched = mesh;
  const HexTopology::Capacities before = mesh.topology().capacities();
  const QuadHandle shared = quad_between(mesh, HexHandle(0), HexHandle(1));
  EXPECT_THROW(all_or_nothing(mesh,
                              [&]() -> int {
                                face_shrink(mesh, shared);  // 4 hexes, 8 vertices ... beyond the old ends
                                atomic_pillow(mesh, QuadHandle(0));
                                throw std::runtime_error("a later step is refused");
                              }),
               std::runtime_error);
  EXPECT_EQ(mesh.topology().capacities(), before);
  // The next operation makes what it makes on a mesh that never saw the failed run, handles and all.
  face_shrink(mesh, shared);
  face_shrink(untouched, shared);
  EXPECT_EQ(test::fingerprint(mesh), test::fingerprint(untouched));
  EXPECT_TRUE(test::broken_incidences(mesh).empty());
}

TEST(AllOrNothing, ANestedRunThatFailsGivesBackOnlyItsOwnHandles) {
  HexMesh mesh = make_grid({.nx = 2, .ny = 2});
  const QuadHandle shared = quad_between(mesh, HexHandle(0), HexHandle(1));
  HexTopology::Capacities after_outer_fs;
  all_or_nothing(mesh, [&] {
    face_shrink(mesh, shared);
    after_outer_fs = mesh.topology().capacities();
    EXPECT_THROW(all_or_nothing(mesh,
                                [&]() -> int {
                                  atomic_pillow(mesh, QuadHandle(0));
                                  throw std::runtime_error("inner step refused");
                                }),
                 std::runtime_error);
    EXPECT_EQ(mesh.topology().capacities(), after_outer_fs);
    return 0;
  });
  EXPECT_EQ(mesh.topology().capacities(), after_outer_fs);
  EXPECT_TRUE(test::broken_incidences(mesh).empty());
}

}  // namespace
}  // namespace hexdual
