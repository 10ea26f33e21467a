// Every operation is all-or-nothing even when an allocation fails half-way: each allocation an operation
// (or a dual update, a journal's undo and redo, a flip) makes is made to fail in turn, and after each
// failure the mesh, the dual or the journal must be exactly as before; then the call runs through and its
// result is checked against a reference (a rebuild of the dual, the fingerprint of an undisturbed run).
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>

#include "allocation_failure.h"
#include "hexdual/dual/dual_update.h"
#include "hexdual/dual/hex_dual.h"
#include "hexdual/flip/apply_flip.h"
#include "hexdual/flip/flip_place.h"
#include "hexdual/generate/bern_flip.h"
#include "hexdual/generate/grid.h"
#include "hexdual/geometry/region.h"
#include "hexdual/geometry/smooth.h"
#include "hexdual/geometry/untangle.h"
#include "hexdual/mesh/edit_log.h"
#include "hexdual/ops/atomic_pillow.h"
#include "hexdual/ops/face_shrink.h"
#include "hexdual/ops/journal.h"
#include "hexdual/ops/open_collapse.h"
#include "hexdual/ops/refine_uniformly.h"
#include "ops/ops_test_support.h"
#include "test_support.h"

namespace hexdual {
namespace {

using test::fail_each_allocation_in_turn;
using test::fingerprint;
using test::quad_between;
using test::Shortage;

// A 3x3x3 grid with jittered interior vertices: hex (i,j,k) is i + 3 (j + 3 k), hex 13 the centre one.
HexMesh grid3() { return make_grid({.nx = 3, .ny = 3, .nz = 3, .jitter = 0.1, .seed = 3}); }

// The two quads opposite each other around an interior edge of `mesh` that meet hex `h` (for an OC1).
std::pair<QuadHandle, QuadHandle> opposite_quads_at_an_interior_edge(const HexMesh& mesh, HexHandle h) {
  const HexTopology& t = mesh.topology();
  for (QuadHandle q : t.hex_quads(h))
    for (EdgeHandle e : t.quad_edges(q)) {
      const EdgeStar star = t.edge_star(e);
      if (star.quads.size() == 4 && star.hexes.size() == 4) return {star.quads[0], star.quads[2]};
    }
  return {};
}

// The quad `q` shares exactly `shared` edges with, other than itself, or invalid.
QuadHandle quad_sharing_edges(const HexTopology& t, QuadHandle q, int shared) {
  for (QuadHandle r : t.quads()) {
    if (r == q) continue;
    const auto re = t.quad_edges(r);
    const auto n = std::count_if(re.begin(), re.end(), [&](EdgeHandle e) { return t.local_edge(q, e) >= 0; });
    if (n == shared) return r;
  }
  return {};
}

// Runs `operation` on `mesh` with each of its allocations failing in turn, memory short once and then from
// the failure on (so rolling back must need none): the mesh must not change (every live entity, handle,
// incidence, position and label, and the upward incidences consistent). Then it runs through, and must give
// exactly the mesh a run without failures gives, handles included: a failed run gives back the handles it
// took. Returns the failures injected in each of the two runs.
template <class Operation>
std::size_t expect_all_or_nothing(HexMesh& mesh, Operation operation) {
  HexMesh undisturbed = mesh;
  operation(undisturbed);
  const HexMesh start = mesh;
  const std::string before = fingerprint(mesh);
  std::size_t failures = 0;
  for (const Shortage shortage : {Shortage::from_then_on, Shortage::once}) {
    mesh = start;
    failures = fail_each_allocation_in_turn([&] { operation(mesh); },
                                            [&] {
                                              ASSERT_EQ(fingerprint(mesh), before);
                                              ASSERT_EQ(test::broken_incidences(mesh), std::vector<std::string>{});
                                            },
                                            200000, 1, shortage);
    EXPECT_EQ(test::counts(mesh), test::counts(undisturbed));
    EXPECT_EQ(test::hexes_by_position(mesh), test::hexes_by_position(undisturbed));
    EXPECT_EQ(fingerprint(mesh), fingerprint(undisturbed));
    EXPECT_EQ(mesh.topology().capacities(), undisturbed.topology().capacities());
    EXPECT_TRUE(test::broken_incidences(mesh).empty());
  }
  return failures;
}

TEST(AllocationFailure, AtomicPillowAndItsInverseChangeNothingWhenAnAllocationFails) {
  HexMesh mesh = grid3();
  const QuadHandle interior = quad_between(mesh, HexHandle(13), HexHandle(14));
  EXPECT_GT(expect_all_or_nothing(mesh, [&](HexMesh& m) { atomic_pillow(m, interior); }), 10u);
  QuadHandle boundary;
  for (QuadHandle q : mesh.topology().quads())
    if (mesh.topology().is_boundary(q)) boundary = q;
  TopologyChange ap;  // from the last run, the one that went through
  EXPECT_GT(expect_all_or_nothing(mesh, [&](HexMesh& m) { ap = atomic_pillow(m, boundary); }), 10u);
  const HexHandle pillow = ap.created_hexes.front();
  EXPECT_GT(expect_all_or_nothing(mesh, [&](HexMesh& m) { atomic_pillow_inverse(m, pillow); }), 0u);
}

TEST(AllocationFailure, FaceShrinkAndItsInverseChangeNothingWhenAnAllocationFails) {
  HexMesh mesh = grid3();
  const QuadHandle shrunk = quad_between(mesh, HexHandle(13), HexHandle(22));
  TopologyChange fs;  // from the last run, the one that went through
  EXPECT_GT(expect_all_or_nothing(mesh, [&](HexMesh& m) { fs = face_shrink(m, shrunk); }), 10u);
  const QuadHandle inner = fs.created_quads.front();  // on the two hexes the 4 new ones ring
  EXPECT_GT(expect_all_or_nothing(mesh, [&](HexMesh& m) { face_shrink_inverse(m, inner); }), 0u);
}

TEST(AllocationFailure, OpenCollapsesChangeNothingWhenAnAllocationFails) {
  HexMesh mesh = grid3();
  const auto [q1, q2] = opposite_quads_at_an_interior_edge(mesh, HexHandle(13));
  ASSERT_TRUE(q1.is_valid());
  EXPECT_GT(expect_all_or_nothing(mesh, [&](HexMesh& m) { open_collapse(m, q1, q2); }), 10u);
  // OC1 leaves the kept quad and its copy sharing 3 edges: the OC3 on them undoes it.
  const QuadHandle twin = quad_sharing_edges(mesh.topology(), q1, 3);
  ASSERT_TRUE(twin.is_valid());
  EXPECT_GT(expect_all_or_nothing(mesh, [&](HexMesh& m) { open_collapse(m, q1, twin); }), 10u);
  // The same OC1 as a patch OC, on a fresh grid.
  mesh = grid3();
  EXPECT_GT(expect_all_or_nothing(mesh, [&](HexMesh& m) {
              open_collapse_patch(m, open_collapse_two_quad_patch(m, q1, q2));
            }),
            10u);
}

TEST(AllocationFailure, AFlipChangesNothingWhenAnAllocationFails) {
  HexMesh mesh = make_bern_flip_side("02");
  const std::vector<FlipPlace> places = find_flip_places(mesh, "02");
  ASSERT_EQ(places.size(), 1u);
  EXPECT_GT(expect_all_or_nothing(mesh, [&](HexMesh& m) { (void)apply_flip(m, places.front()); }), 10u);
}

// With boundary-face labels the operations also carry them (carry_quad_labels allocates inside the run).
TEST(AllocationFailure, OperationsOnAMeshWithQuadLabelsChangeNothingWhenAnAllocationFails) {
  HexMesh mesh = grid3();
  int label = 0;
  for (QuadHandle q : mesh.topology().boundary_quads()) mesh.set_quad_label(q, ++label);
  const QuadHandle boundary = mesh.topology().boundary_quads().front();
  TopologyChange ap;
  EXPECT_GT(expect_all_or_nothing(mesh, [&](HexMesh& m) { ap = atomic_pillow(m, boundary); }), 10u);
  EXPECT_TRUE(ap.lost_quad_labels.empty());
  const HexHandle pillow = ap.created_hexes.front();
  EXPECT_GT(expect_all_or_nothing(mesh, [&](HexMesh& m) { atomic_pillow_inverse(m, pillow); }), 0u);
  HexMesh side = make_bern_flip_side("02");
  for (QuadHandle q : side.topology().boundary_quads()) side.set_quad_label(q, 1 + static_cast<int>(q.index()));
  const std::vector<FlipPlace> places = find_flip_places(side, "02");
  ASSERT_EQ(places.size(), 1u);
  EXPECT_GT(expect_all_or_nothing(side, [&](HexMesh& m) { (void)apply_flip(m, places.front()); }), 10u);
}

TEST(AllocationFailure, RefinementChangesNothingWhenAnAllocationFails) {
  HexMesh mesh = make_grid({.nx = 2, .ny = 2, .nz = 1, .jitter = 0.1, .seed = 3, .label_sides = true});
  EXPECT_GT(expect_all_or_nothing(mesh, [](HexMesh& m) { (void)refine_uniformly(m, 2); }), 10u);
}

TEST(AllocationFailure, CompactionChangesNothingWhenAnAllocationFails) {
  // After an FS and an AP^-1 there are dead slots to compact away; labels ride along.
  HexMesh mesh = grid3();
  mesh.set_hex_label(HexHandle(5), 7);
  mesh.set_vertex_label(VertexHandle(9), 3);
  mesh.set_quad_label(mesh.topology().boundary_quads().back(), 4);
  const TopologyChange ap = atomic_pillow(mesh, quad_between(mesh, HexHandle(13), HexHandle(14)));
  (void)atomic_pillow_inverse(mesh, ap.created_hexes.front());
  (void)face_shrink(mesh, quad_between(mesh, HexHandle(4), HexHandle(13)));
  HexMesh undisturbed = mesh;
  (void)undisturbed.compact();
  const std::string before = fingerprint(mesh);
  EXPECT_GT(fail_each_allocation_in_turn([&] { (void)mesh.compact(); }, [&] { ASSERT_EQ(fingerprint(mesh), before); }),
            10u);
  EXPECT_EQ(fingerprint(mesh), fingerprint(undisturbed));
  EXPECT_EQ(mesh.topology().vertex_capacity(), mesh.topology().num_vertices());
}

TEST(AllocationFailure, TheJournalKeepsItsStateWhenAnAllocationFails) {
  HexMesh mesh = grid3();
  Journal journal;
  EditLog outer;  // a log around the journal (an enclosing all_or_nothing), which must not keep a failed step
  mesh.set_edit_log(&outer);
  const QuadHandle shrunk = quad_between(mesh, HexHandle(13), HexHandle(22));
  const std::string original = fingerprint(mesh);
  fail_each_allocation_in_turn([&] { journal.apply(mesh, "fs", [&] { return face_shrink(mesh, shrunk); }); },
                               [&] {
                                 ASSERT_EQ(fingerprint(mesh), original);
                                 ASSERT_EQ(journal.num_steps(), 0u);
                                 ASSERT_TRUE(outer.empty());
                                 ASSERT_EQ(mesh.edit_log(), &outer);
                               },
                               200000, 1, Shortage::from_then_on);
  EXPECT_FALSE(outer.empty());
  mesh.set_edit_log(nullptr);
  const std::string shrunk_state = fingerprint(mesh);
  // Undo, then redo: each leaves the mesh and the journal's position as they were when it fails.
  const auto expect_step_all_or_nothing = [&](const std::function<void()>& step, const std::string& from,
                                              std::size_t applied) {
    ASSERT_EQ(journal.num_applied(), applied);
    fail_each_allocation_in_turn(step,
                                 [&] {
                                   ASSERT_EQ(fingerprint(mesh), from);
                                   ASSERT_EQ(journal.num_applied(), applied);
                                 },
                                 200000, 1, Shortage::from_then_on);
  };
  expect_step_all_or_nothing([&] { journal.undo(mesh); }, shrunk_state, 1);
  EXPECT_EQ(fingerprint(mesh), original);
  expect_step_all_or_nothing([&] { journal.redo(mesh); }, original, 0);
  EXPECT_EQ(fingerprint(mesh), shrunk_state);
}

TEST(AllocationFailure, SmoothingChangesNothingWhenAnAllocationFails) {
  // A 3x3x3 grid with an inner vertex pushed out of place (hexes fold); smoothing writes the 8 inner
  // positions, with a log attached as an operation or the journal attaches it, and without one.
  for (const bool logged : {false, true}) {
    HexMesh mesh = make_grid({.nx = 3, .ny = 3, .nz = 3});
    for (VertexHandle v : mesh.topology().vertices())
      if (mesh.position(v) == Vec3(1, 1, 1)) mesh.set_position(v, Vec3(2.4, 2.3, 2.5));
    const SmoothingRegion region = whole_mesh_region(mesh);
    EditLog log;
    if (logged) mesh.set_edit_log(&log);
    const std::string before = fingerprint(mesh);
    SmoothResult result;
    const auto unchanged = [&] {
      ASSERT_EQ(fingerprint(mesh), before);
      ASSERT_TRUE(log.empty());
    };
    // Memory short from the failure on: every 5th allocation (each attempt reruns the smoothing).
    EXPECT_GT(fail_each_allocation_in_turn([&] { result = smooth_region(mesh, region); }, unchanged, 200000, 5,
                                           Shortage::from_then_on),
              20u);
    mesh = make_grid({.nx = 3, .ny = 3, .nz = 3});
    for (VertexHandle v : mesh.topology().vertices())
      if (mesh.position(v) == Vec3(1, 1, 1)) mesh.set_position(v, Vec3(2.4, 2.3, 2.5));
    log.clear();
    if (logged) mesh.set_edit_log(&log);
    const std::size_t failures = fail_each_allocation_in_turn([&] { result = smooth_region(mesh, region); },
                                                              unchanged, 200000, 1);
    EXPECT_GT(failures, 100u);
    EXPECT_EQ(result.outcome, SmoothOutcome::smoothed);
    EXPECT_EQ(result.after.num_invalid, 0u);
    // Untangling alone, from the same folded start.
    mesh = make_grid({.nx = 3, .ny = 3, .nz = 3});
    for (VertexHandle v : mesh.topology().vertices())
      if (mesh.position(v) == Vec3(1, 1, 1)) mesh.set_position(v, Vec3(2.4, 2.3, 2.5));
    EditLog untangle_log;  // a fresh one, whose growth the writes meet
    if (logged) mesh.set_edit_log(&untangle_log);
    const std::string folded = fingerprint(mesh);
    UntangleResult untangled;
    EXPECT_GT(fail_each_allocation_in_turn([&] { untangled = untangle_region(mesh, region); },
                                           [&] { ASSERT_EQ(fingerprint(mesh), folded); }),
              100u);
    EXPECT_TRUE(untangled.untangled);
    mesh.set_edit_log(nullptr);
  }
}

// Runs `operation` with a log, then update_dual with each of its allocations failing in turn (memory short
// once, and from then on): the dual must stay what it was. Then the update runs through and (`refresh`),
// refreshed, must equal a rebuild.
template <class Operation>
std::size_t expect_dual_update_all_or_nothing(HexMesh& mesh, HexDual& dual, Operation operation, bool refresh = true) {
  EditLog log;
  mesh.set_edit_log(&log);
  operation();
  mesh.set_edit_log(nullptr);
  const HexDual before = dual;
  const HexTopology& t = mesh.topology();
  std::size_t failures = 0;
  for (const Shortage shortage : {Shortage::from_then_on, Shortage::once}) {
    dual = before;
    failures = fail_each_allocation_in_turn(
        [&] { update_dual(dual, t, log); },
        [&] {
          // Every handle's label, dead ones and those of entities the edit created included.
          for (std::uint32_t e = 0; e < t.edge_capacity(); ++e)
            ASSERT_EQ(dual.sheet_of(EdgeHandle(e)), before.sheet_of(EdgeHandle(e))) << "edge " << e;
          for (std::uint32_t q = 0; q < t.quad_capacity(); ++q)
            ASSERT_EQ(dual.chord_of(QuadHandle(q)), before.chord_of(QuadHandle(q))) << "quad " << q;
          ASSERT_EQ(dual.is_fresh(), before.is_fresh());
          if (before.is_fresh()) ASSERT_TRUE(dual == before);
        },
        200000, 1, shortage);
  }
  if (refresh) {
    dual.refresh(t);
    EXPECT_TRUE(dual == HexDual::build(t));
  }
  return failures;
}

// On a fresh grid: OC1 at an edge of the centre hex (both ends inside; it merges two sheets and cuts chords,
// so the update searches), then the OC3 undoing it (it splits the sheets again), with a refresh between or not.
void expect_oc1_then_oc3_updates_all_or_nothing(HexMesh& mesh, HexDual& dual, bool refresh_between) {
  const auto [q1, q2] = opposite_quads_at_an_interior_edge(mesh, HexHandle(13));
  ASSERT_TRUE(q1.is_valid());
  EXPECT_GT(expect_dual_update_all_or_nothing(mesh, dual, [&] { open_collapse(mesh, q1, q2); }, refresh_between),
            10u);
  EXPECT_EQ(dual.is_fresh(), refresh_between);
  const QuadHandle twin = quad_sharing_edges(mesh.topology(), q1, 3);
  ASSERT_TRUE(twin.is_valid());
  EXPECT_GT(expect_dual_update_all_or_nothing(mesh, dual, [&] { open_collapse(mesh, q1, twin); }), 10u);
}

TEST(AllocationFailure, ADualUpdateChangesNothingWhenAnAllocationFails) {
  HexMesh mesh = grid3();
  HexDual dual = HexDual::build(mesh.topology());
  const QuadHandle interior = quad_between(mesh, HexHandle(13), HexHandle(14));
  EXPECT_GT(expect_dual_update_all_or_nothing(mesh, dual, [&] { atomic_pillow(mesh, interior); }), 10u);
  const QuadHandle shrunk = quad_between(mesh, HexHandle(4), HexHandle(13));
  EXPECT_GT(expect_dual_update_all_or_nothing(mesh, dual, [&] { face_shrink(mesh, shrunk); }), 10u);
  mesh = grid3();
  dual = HexDual::build(mesh.topology());
  expect_oc1_then_oc3_updates_all_or_nothing(mesh, dual, true);
}

TEST(AllocationFailure, ADualUpdateOfAStaleDualChangesNothingWhenAnAllocationFails) {
  // No refresh between: the second update starts from stale marks and freed ids (the sheet OC1 merged
  // away), and takes a freed id for the sheet it splits off again.
  HexMesh mesh = grid3();
  HexDual dual = HexDual::build(mesh.topology());
  expect_oc1_then_oc3_updates_all_or_nothing(mesh, dual, false);
}

TEST(AllocationFailure, ARefreshChangesNothingWhenAnAllocationFails) {
  HexMesh mesh = grid3();
  HexDual dual = HexDual::build(mesh.topology());
  EditLog log;
  mesh.set_edit_log(&log);
  face_shrink(mesh, quad_between(mesh, HexHandle(13), HexHandle(14)));
  mesh.set_edit_log(nullptr);
  update_dual(dual, mesh.topology(), log);
  ASSERT_FALSE(dual.is_fresh());
  const HexDual stale = dual;
  const std::size_t failures = fail_each_allocation_in_turn(
      [&] { dual.refresh(mesh.topology()); },
      [&] {
        for (EdgeHandle e : mesh.topology().edges()) ASSERT_EQ(dual.sheet_of(e), stale.sheet_of(e));
        for (QuadHandle q : mesh.topology().quads()) ASSERT_EQ(dual.chord_of(q), stale.chord_of(q));
        // What it still has to recompute is still marked: refreshing a copy gives the rebuild.
        HexDual copy = dual;
        copy.refresh(mesh.topology());
        ASSERT_TRUE(copy == HexDual::build(mesh.topology()));
      });
  EXPECT_GT(failures, 5u);
  EXPECT_TRUE(dual == HexDual::build(mesh.topology()));
}

}  // namespace
}  // namespace hexdual
