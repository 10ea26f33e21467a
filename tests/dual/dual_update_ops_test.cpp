// After every operation, the dual brought up to date locally from the operation's edit log equals a full
// rebuild (issue: the dual kept up to date).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <ostream>
#include <map>

#include "hexdual/dual/dual_update.h"
#include "hexdual/generate/grid.h"
#include "hexdual/mesh/edit_log.h"
#include "hexdual/ops/atomic_pillow.h"
#include "hexdual/ops/dice_sheet.h"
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

TEST(DualUpdateAfterOperations, DicingASheetEqualsARebuild) {
  // Dicing adds sheets beside the diced one and lengthens every chord across it; on a grid, after an
  // atomic pillow, and on the diced sheet again. The update may search (the new sheets are as large as the
  // diced one), so only its result is checked.
  HexMesh mesh = make_grid({.nx = 3, .ny = 3, .nz = 3});
  HexDual dual = HexDual::build(mesh.topology());
  const std::size_t sheets = dual.num_sheets();
  const EdgeHandle x_edge = mesh.topology().find_edge(VertexHandle(1), VertexHandle(2));  // (1,0,0)-(2,0,0)
  ASSERT_TRUE(x_edge.is_valid());
  const TopologyChange diced = step(mesh, dual, [&] { return dice_sheet(mesh, x_edge, 3); }, false);
  EXPECT_EQ(dual.num_sheets(), sheets + 2);
  (void)step(mesh, dual, [&] { return atomic_pillow(mesh, quad_between(mesh, HexHandle(0), HexHandle(3))); });
  (void)step(mesh, dual, [&] { return dice_sheet(mesh, diced.created_edges.front(), 2); }, false);
  EXPECT_EQ(dual.num_sheets(), sheets + 4);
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
  // OC1 merges two sheets, and cuts the two chords through its quads, each into two halves that join the
  // other's halves (a real split of chords, so the update searches: not local). The OC3 that undoes it
  // splits the two sheets again, which only a search over one of them can show: the report says so.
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

// ---- Open-collapses in an n^3 grid, at two sizes ------------------------------------------------------------

// Vertex (i, j, k) of an n^3 grid, and the quad on four vertices.
VertexHandle grid_vertex(int n, int i, int j, int k) {
  return VertexHandle(static_cast<std::uint32_t>(i + (n + 1) * (j + (n + 1) * k)));
}
QuadHandle quad_on(const HexTopology& t, std::array<VertexHandle, 4> corners) {
  for (EdgeHandle e : t.edges_at_vertex(corners[0]))
    for (QuadHandle q : t.quads_at_edge(e)) {
      const auto cycle = t.quad_vertices(q);
      if (std::all_of(corners.begin(), corners.end(),
                      [&](VertexHandle v) { return std::find(cycle.begin(), cycle.end(), v) != cycle.end(); }))
        return q;
    }
  return QuadHandle();
}
// The quad OC created that holds all of `corners` (the copy of a kept quad), other than `kept`.
QuadHandle created_quad_holding(const HexTopology& t, const TopologyChange& change, QuadHandle kept,
                                std::initializer_list<VertexHandle> corners) {
  for (QuadHandle q : change.created_quads) {
    if (!t.is_alive(q) || q == kept) continue;
    const auto cycle = t.quad_vertices(q);
    if (std::all_of(corners.begin(), corners.end(),
                    [&](VertexHandle v) { return std::find(cycle.begin(), cycle.end(), v) != cycle.end(); }))
      return q;
  }
  return QuadHandle();
}

struct Walked {
  std::size_t edges, quads;
  bool operator==(const Walked&) const = default;
};
std::ostream& operator<<(std::ostream& os, const Walked& w) { return os << "(" << w.edges << ", " << w.quads << ")"; }

// Runs `operation` with a log, updates `dual`, checks it against a rebuild (partition and, on a refreshed
// copy, everything), and returns what the update walked.
template <class Operation>
Walked logged_step(HexMesh& mesh, HexDual& dual, Operation operation) {
  EditLog log;
  mesh.set_edit_log(&log);
  operation();
  mesh.set_edit_log(nullptr);
  const DualUpdateReport report = update_dual(dual, mesh.topology(), log);
  HexDual refreshed = dual;
  refreshed.refresh(mesh.topology());
  const HexDual rebuilt = HexDual::build(mesh.topology());
  EXPECT_TRUE(refreshed == rebuilt);
  EXPECT_EQ(dual.num_sheets(), rebuilt.sheets().size());
  EXPECT_EQ(dual.num_chords(), rebuilt.chords().size());
  return {report.edges_walked, report.quads_walked};
}

// In the plane x = i of an n^3 grid, around the edge (i,m,m)-(i,m+1,m) with m = n/2: OC1 on the quad below
// (z < m) and the quad above, then (oc3 = true) the OC3 on the kept quad and its copy, which undoes it.
struct OpenCollapseSite {
  HexMesh mesh;
  HexDual dual;
  int n, m;
  explicit OpenCollapseSite(int size)
      : mesh(make_grid({.nx = size, .ny = size, .nz = size})), dual(HexDual::build(mesh.topology())), n(size), m(size / 2) {}
  VertexHandle v(int i, int j, int k) const { return grid_vertex(n, i, j, k); }
  // Returns the OC1's walk and the OC3's arguments.
  std::pair<Walked, std::pair<QuadHandle, QuadHandle>> oc1(int i) {
    const HexTopology& t = mesh.topology();
    const QuadHandle below = quad_on(t, {v(i, m, m), v(i, m + 1, m), v(i, m + 1, m - 1), v(i, m, m - 1)});
    const QuadHandle above = quad_on(t, {v(i, m, m), v(i, m + 1, m), v(i, m + 1, m + 1), v(i, m, m + 1)});
    TopologyChange change;
    const Walked walked = logged_step(mesh, dual, [&] { change = open_collapse(mesh, below, above); });
    return {walked, {below, created_quad_holding(t, change, below, {v(i, m, m - 1), v(i, m + 1, m - 1), v(i, m, m)})}};
  }
  Walked oc(std::pair<QuadHandle, QuadHandle> quads) {
    return logged_step(mesh, dual, [&] { open_collapse(mesh, quads.first, quads.second); });
  }
  // Figure 14's patch in the plane x = i, around k = (i,m,m): A = {bkji, jkfg} (y < m), B = {bcdk, kdef};
  // returns its walk and the patch that undoes it (kept = A, merged = A's copies).
  std::pair<Walked, OpenCollapsePatch> patch(int i) {
    const HexTopology& t = mesh.topology();
    const auto at = [&](int dy, int dz) { return v(i, m + dy, m + dz); };
    const VertexHandle b = at(0, -1), k = at(0, 0), f = at(0, 1), iv = at(-1, -1), j = at(-1, 0), g = at(-1, 1);
    const VertexHandle c = at(1, -1), d = at(1, 0), e = at(1, 1);
    const QuadHandle bkji = quad_on(t, {b, k, j, iv}), jkfg = quad_on(t, {j, k, f, g});
    const QuadHandle bcdk = quad_on(t, {b, c, d, k}), kdef = quad_on(t, {k, d, e, f});
    TopologyChange change;
    const Walked walked = logged_step(mesh, dual, [&] { change = open_collapse_patch(mesh, {{bkji, jkfg}, {bcdk, kdef}, {}}); });
    return {walked, {{bkji, jkfg}, {created_quad_holding(t, change, bkji, {b, iv, j}), created_quad_holding(t, change, jkfg, {j, g, f})}, {}}};
  }
  Walked patch(const OpenCollapsePatch& p) {
    return logged_step(mesh, dual, [&] { open_collapse_patch(mesh, p); });
  }
};

// An OC1 two hexes beside an earlier one joins the same two sheets and cuts the same two chords: no sheet
// or chord of the mesh splits for good (the chords between the two sites close into a ring of a few
// quads). Its update and that of the OC3 undoing it must then cost the same on a 10^3 and a 20^3 grid (the
// search finds the pieces' connections, or a ring's end, within a few entities), where a walk of the
// touched sheets or chords would grow with the grid.
TEST(DualUpdateAfterOperations, OpenCollapseAndItsInverseUpdateLocally) {
  std::vector<std::array<Walked, 2>> walks;
  for (int n : {10, 20}) {
    OpenCollapseSite site(n);
    site.oc1(site.m);  // the earlier OC1: it joins the sheets and cuts the chords (a real split, searched)
    const auto [oc1, oc3_quads] = site.oc1(site.m + 2);
    ASSERT_TRUE(oc3_quads.second.is_valid());
    const Walked oc3 = site.oc(oc3_quads);
    walks.push_back({oc1, oc3});
  }
  EXPECT_EQ(walks[0][0], walks[1][0]);
  EXPECT_EQ(walks[0][1], walks[1][1]);
  for (const auto& w : walks[1]) EXPECT_LE(w.edges + w.quads, 16u);  // a few entities
}

TEST(DualUpdateAfterOperations, PatchOpenCollapseAndItsInverseUpdateLocally) {
  std::vector<std::array<Walked, 2>> walks;
  for (int n : {10, 20}) {
    OpenCollapseSite site(n);
    site.patch(site.m);
    const auto [patch, inverse] = site.patch(site.m + 2);
    ASSERT_TRUE(inverse.merged[0].is_valid() && inverse.merged[1].is_valid());
    const std::size_t sheets = site.dual.num_sheets();
    const Walked undo = site.patch(inverse);
    EXPECT_EQ(site.dual.num_sheets(), sheets);
    walks.push_back({patch, undo});
  }
  EXPECT_EQ(walks[0][0], walks[1][0]);
  EXPECT_EQ(walks[0][1], walks[1][1]);
  for (const auto& w : walks[1]) EXPECT_LE(w.edges + w.quads, 16u);
}

// After an OC1 (as in Figure 14), the quad beside the kept one and the quad beside the merged one share two
// edges. The OC2 on them cuts the two chords through them, each into halves that join the other's (a real
// split: on a fresh grid the update reads a chord's half, O(n)). Beside an earlier OC1 and OC2 on the same
// rows (two hexes away), the OC2 and the OC2 on the kept quad and its copy (which undoes it) update in the
// same few entities on a 10^3 and a 20^3 grid.
TEST(DualUpdateAfterOperations, Oc2AndTheOc2UndoingItUpdateLocally) {
  std::vector<std::array<Walked, 2>> walks;
  std::vector<std::size_t> fresh_quads;
  for (int n : {10, 20}) {
    OpenCollapseSite site(n);
    const int m = site.m;
    const HexTopology& t = site.mesh.topology();
    // The OC2 at x = i after an OC1 there: its walk, and the OC2 that undoes it.
    const auto oc2 = [&](int i) {
      const QuadHandle kept = quad_on(t, {site.v(i, m + 1, m - 1), site.v(i, m + 2, m - 1), site.v(i, m + 2, m), site.v(i, m + 1, m)});
      QuadHandle merged;
      for (EdgeHandle e : t.quad_edges(kept))  // the merged quad shares two of kept's edges
        for (QuadHandle r : t.quads_at_edge(e)) {
          const auto cycle = t.quad_vertices(r);
          const auto holds = [&](VertexHandle v) { return std::find(cycle.begin(), cycle.end(), v) != cycle.end(); };
          if (r != kept && holds(site.v(i, m + 2, m)) && holds(site.v(i, m + 2, m + 1)) && holds(site.v(i, m + 1, m)) &&
              holds(site.v(i, m + 1, m - 1)))
            merged = r;
        }
      EXPECT_TRUE(kept.is_valid() && merged.is_valid());
      TopologyChange change;
      const Walked walked = logged_step(site.mesh, site.dual, [&] { change = open_collapse(site.mesh, kept, merged); });
      const QuadHandle copy = created_quad_holding(t, change, kept, {site.v(i, m + 1, m - 1), site.v(i, m + 2, m - 1), site.v(i, m + 2, m)});
      EXPECT_TRUE(copy.is_valid());
      return std::pair{walked, std::pair{kept, copy}};
    };
    site.oc1(m);
    fresh_quads.push_back(oc2(m).first.quads);
    site.oc1(m + 2);
    const auto [forward, undo_quads] = oc2(m + 2);
    const Walked undo = site.oc(undo_quads);
    walks.push_back({forward, undo});
  }
  EXPECT_GT(fresh_quads[1], fresh_quads[0]);  // the real split on the fresh rows grows with the grid
  EXPECT_EQ(walks[0][0], walks[1][0]);
  EXPECT_EQ(walks[0][1], walks[1][1]);
  for (const auto& w : walks[1]) EXPECT_LE(w.edges + w.quads, 16u);
}

// The OC3 that undoes the only OC1 splits the joined sheet into the two grid layers it was: the update must
// find that (the sheet count goes back up, and the dual equals a rebuild), by a search over a whole layer,
// which grows with the grid. The same for the patch form.
TEST(DualUpdateAfterOperations, ARealSplitAfterAnOpenCollapseIsFound) {
  std::vector<std::size_t> oc3_edges, patch_edges;
  for (int n : {6, 12}) {
    OpenCollapseSite site(n);
    const std::size_t sheets = site.dual.num_sheets();
    EXPECT_EQ(sheets, 3u * n);  // an n^3 grid has 3n sheets
    const auto [oc1, oc3_quads] = site.oc1(site.m);
    EXPECT_EQ(site.dual.num_sheets(), sheets - 1);
    oc3_edges.push_back(site.oc(oc3_quads).edges);
    EXPECT_EQ(site.dual.num_sheets(), sheets);

    OpenCollapseSite patch_site(n);
    const auto [patch, inverse] = patch_site.patch(patch_site.m);
    EXPECT_EQ(patch_site.dual.num_sheets(), sheets - 1);
    patch_edges.push_back(patch_site.patch(inverse).edges);
    EXPECT_EQ(patch_site.dual.num_sheets(), sheets);
  }
  // A layer of an n^3 grid has (n+1)^2 edges in a direction: the search covers about one layer.
  EXPECT_GT(oc3_edges[1], oc3_edges[0]);
  EXPECT_GT(oc3_edges[1], 13u * 13u / 2);
  EXPECT_GT(patch_edges[1], patch_edges[0]);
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
