// After every operation, the dual brought up to date locally from the operation's edit log equals a full
// rebuild (issue: the dual kept up to date).
#include <gtest/gtest.h>

#include <algorithm>
#include <map>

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

// Runs `operation` with a log attached, updates `dual` from the log, and compares with a rebuild: first the
// partition (sheet_of and chord_of, up to renaming, since ids are canonical only after refresh), then,
// refreshed, everything. `local` says the update must have done without walking any sheet or chord whole.
template <class Operation>
TopologyChange step(HexMesh& mesh, HexDual& dual, Operation operation, bool local = true) {
  EditLog log;
  mesh.set_edit_log(&log);
  const TopologyChange change = operation();
  mesh.set_edit_log(nullptr);
  const DualUpdateReport report = update_dual(dual, mesh.topology(), log);
  if (local) {
    EXPECT_EQ(report.edges_walked, 0u);
    EXPECT_EQ(report.quads_walked, 0u);
  }
  const HexTopology& t = mesh.topology();
  const HexDual rebuilt = HexDual::build(t);
  EXPECT_EQ(dual.num_sheets(), rebuilt.sheets().size());
  EXPECT_EQ(dual.num_chords(), rebuilt.chords().size());
  std::map<std::uint32_t, std::uint32_t> sheet_map, chord_map;
  for (EdgeHandle e : t.edges()) {
    EXPECT_EQ(dual.sheet_of(e).is_valid(), rebuilt.sheet_of(e).is_valid());
    if (dual.sheet_of(e).is_valid() && rebuilt.sheet_of(e).is_valid())
      EXPECT_EQ(sheet_map.try_emplace(rebuilt.sheet_of(e).index(), dual.sheet_of(e).index()).first->second,
                dual.sheet_of(e).index());
  }
  for (QuadHandle q : t.quads()) {
    EXPECT_EQ(dual.chord_of(q).is_valid(), rebuilt.chord_of(q).is_valid());
    if (dual.chord_of(q).is_valid() && rebuilt.chord_of(q).is_valid())
      EXPECT_EQ(chord_map.try_emplace(rebuilt.chord_of(q).index(), dual.chord_of(q).index()).first->second,
                dual.chord_of(q).index());
  }
  EXPECT_EQ(sheet_map.size(), rebuilt.sheets().size());  // distinct rebuilt sheets have distinct ids
  EXPECT_EQ(chord_map.size(), rebuilt.chords().size());
  dual.refresh(t);
  EXPECT_TRUE(dual == rebuilt);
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
  // OC1 merges two sheets (it deletes and recreates the quads around the merged edges, so the local check
  // does not always suffice and the update may walk). The OC3 that undoes it splits them again, which only
  // a walk can show: the report says it walked.
  const std::size_t before_oc = dual.num_sheets();
  step(mesh, dual, [&] { return open_collapse(mesh, star.quads[0], star.quads[2]); }, false);
  EXPECT_EQ(dual.num_sheets(), before_oc - 1);
  const HexTopology& t = mesh.topology();
  QuadHandle kept, twin;  // the two quads on one vertex cycle sharing 3 edges (AP's two share all 4)
  for (QuadHandle q : t.quads())
    for (QuadHandle r : t.quads()) {
      if (!(q < r) || t.num_quad_hexes(q) != 2 || t.num_quad_hexes(r) != 2) continue;
      const auto qe = t.quad_edges(q);
      const auto shared = std::count_if(qe.begin(), qe.end(), [&](EdgeHandle e) { return t.local_edge(r, e) >= 0; });
      if (shared == 3) {
        kept = q;
        twin = r;
      }
    }
  ASSERT_TRUE(kept.is_valid());
  EditLog oc3;
  mesh.set_edit_log(&oc3);
  open_collapse(mesh, kept, twin);
  mesh.set_edit_log(nullptr);
  EXPECT_GT(update_dual(dual, t, oc3).edges_walked, 0u);
  EXPECT_EQ(dual.num_sheets(), before_oc);
  dual.refresh(t);
  EXPECT_TRUE(dual == HexDual::build(t));
  // Undo what can be undone: FS^-1 on the inner quad, AP^-1 on a pillow hex.
  step(mesh, dual, [&] { return face_shrink_inverse(mesh, fs.created_quads[0]); });
  step(mesh, dual, [&] { return atomic_pillow_inverse(mesh, ap.created_hexes[0]); });
}

TEST(DualUpdateAfterOperations, RepeatedOperationsWithoutRefreshDoNotGrowTheDual) {
  // Ids of vanished sheets and chords are given to new ones, and a stale id is listed once: pillowing and
  // unpillowing one quad many times without a refresh keeps the dual's size.
  HexMesh mesh = make_grid({.nx = 3, .ny = 3, .nz = 3});
  HexDual dual = HexDual::build(mesh.topology());
  const QuadHandle q = quad_between(mesh, HexHandle(13), HexHandle(14));
  const auto cycle = [&] {
    EditLog log;
    mesh.set_edit_log(&log);
    const TopologyChange pillow = atomic_pillow(mesh, q);
    atomic_pillow_inverse(mesh, pillow.created_hexes[0]);
    mesh.set_edit_log(nullptr);
    update_dual(dual, mesh.topology(), log);
  };
  for (int i = 0; i < 3; ++i) cycle();
  const std::size_t bytes = dual.memory_bytes();
  for (int i = 0; i < 50; ++i) cycle();
  // The kernel does not reuse handles, so the per-edge and per-quad labels grow with its capacity (at most
  // twice, by doubling); nothing else may. A slot per pillow sheet and its chords would add 50 * (one Sheet
  // and three Chords).
  const HexTopology& t = mesh.topology();
  const std::size_t labels = 2 * sizeof(std::uint32_t) * (t.edge_capacity() + t.quad_capacity());
  EXPECT_LE(dual.memory_bytes(), bytes + labels);
  EXPECT_GT(50 * (sizeof(Sheet) + 3 * sizeof(Chord)), labels);  // so the bound above can fail
  dual.refresh(mesh.topology());
  EXPECT_TRUE(dual == HexDual::build(mesh.topology()));
}

}  // namespace
}  // namespace hexdual
