// update_dual after raw topology edits: the updated dual must equal a full rebuild, ids and all.
#include "hexdual/dual/dual_update.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <initializer_list>
#include <map>
#include <set>

#include "dual/dual_test_meshes.h"
#include "hexdual/generate/bern_flip.h"

namespace hexdual {
namespace {

/// Deletes h and every quad, edge and vertex only it used, recording the change.
void delete_hex_and_orphans(HexMesh& mesh, HexHandle h, TopologyChange& change, DualUpdateHints& hints) {
  const HexTopology& t = mesh.topology();
  const auto faces = t.hex_quads(h);
  const std::vector<QuadHandle> quads(faces.begin(), faces.end());
  mesh.delete_hex(h);
  change.deleted_hexes.push_back(h);
  std::set<EdgeHandle> edges;
  for (QuadHandle q : quads) {
    if (t.num_quad_hexes(q) > 0) {
      hints.modified_quads.push_back(q);
      continue;
    }
    for (EdgeHandle e : t.quad_edges(q)) edges.insert(e);
    mesh.delete_quad(q);
    change.deleted_quads.push_back(q);
  }
  std::set<VertexHandle> vertices;
  for (EdgeHandle e : edges) {
    if (t.edge_valence(e) > 0) {
      hints.modified_edges.push_back(e);
      continue;
    }
    for (VertexHandle v : t.edge_vertices(e)) vertices.insert(v);
    mesh.delete_edge(e);
    change.deleted_edges.push_back(e);
  }
  for (VertexHandle v : vertices)
    if (t.edges_at_vertex(v).empty()) {
      mesh.delete_vertex(v);
      change.deleted_vertices.push_back(v);
    }
}

/// Puts a unit hex on boundary quad q of an axis-aligned grid, outside the hex there, recording the change.
HexHandle add_hex_on(HexMesh& mesh, QuadHandle q, TopologyChange& change, DualUpdateHints& hints) {
  const HexTopology& t = mesh.topology();
  const HexHandle inside = t.quad_hexes(q)[0];
  const Vec3 out = mesh.centroid(q) - mesh.centroid(inside);
  const Vec3 step = 2.0 * out;
  // Bottom = q's cycle, oriented so that the new hex is positive: reverse it if its normal points out.
  std::array<VertexHandle, 4> bottom = t.quad_vertices(q);
  const Vec3 normal = (mesh.position(bottom[1]) - mesh.position(bottom[0]))
                          .cross(mesh.position(bottom[2]) - mesh.position(bottom[1]));
  if (normal.dot(out) < 0) std::reverse(bottom.begin(), bottom.end());
  std::array<VertexHandle, 4> top;
  for (int i = 0; i < 4; ++i) {
    top[i] = mesh.add_vertex(mesh.position(bottom[i]) + step);
    change.created_vertices.push_back(top[i]);
  }
  const auto edge_between = [&](VertexHandle a, VertexHandle b) {
    for (EdgeHandle e : t.edges_at_vertex(a)) {
      const auto ends = t.edge_vertices(e);
      if ((ends[0] == b || ends[1] == b)) return e;
    }
    const EdgeHandle e = mesh.add_edge(a, b);
    change.created_edges.push_back(e);
    return e;
  };
  const auto quad_on = [&](std::array<VertexHandle, 4> v) {
    const std::array<EdgeHandle, 4> e{edge_between(v[0], v[1]), edge_between(v[1], v[2]), edge_between(v[2], v[3]),
                                      edge_between(v[3], v[0])};
    const QuadHandle quad = mesh.add_quad(v, e);
    change.created_quads.push_back(quad);
    return quad;
  };
  const std::array<VertexHandle, 8> c{bottom[0], bottom[1], bottom[2], bottom[3], top[0], top[1], top[2], top[3]};
  std::array<QuadHandle, 6> faces;
  for (int f = 0; f < 6; ++f) {
    std::array<VertexHandle, 4> v;
    for (int k = 0; k < 4; ++k) v[k] = c[reference_hex::face_corners[f][k]];
    faces[f] = f == 4 ? q : quad_on(v);
  }
  for (EdgeHandle e : t.quad_edges(q)) hints.modified_edges.push_back(e);
  hints.modified_quads.push_back(q);
  const HexHandle h = mesh.add_hex(c, faces);
  change.created_hexes.push_back(h);
  return h;
}

// The partition into sheets and chords right after the update (ids not yet canonical) is a rebuild's up to
// renaming: two edges share a sheet exactly when they do in the rebuild, and likewise for quads.
template <class H, class Updated, class Rebuilt>
void expect_same_partition(std::uint32_t capacity, Updated updated, Rebuilt rebuilt) {
  std::map<std::uint32_t, std::uint32_t> forward, backward;
  for (std::uint32_t i = 0; i < capacity; ++i) {
    const auto a = updated(H(i));
    const auto b = rebuilt(H(i));
    ASSERT_EQ(a.is_valid(), b.is_valid()) << "handle " << i;
    if (!a.is_valid()) continue;
    EXPECT_EQ(forward.try_emplace(a.index(), b.index()).first->second, b.index()) << "handle " << i;
    EXPECT_EQ(backward.try_emplace(b.index(), a.index()).first->second, a.index()) << "handle " << i;
  }
}

void expect_update_matches_rebuild(const HexTopology& after, HexDual& dual, const TopologyChange& change,
                                   const DualUpdateHints& hints = {}) {
  update_dual(dual, after, change, hints);
  const HexDual rebuilt = HexDual::build(after);
  EXPECT_EQ(dual.num_sheets(), rebuilt.sheets().size());
  EXPECT_EQ(dual.num_chords(), rebuilt.chords().size());
  expect_same_partition<EdgeHandle>(after.edge_capacity(), [&](EdgeHandle e) { return dual.sheet_of(e); },
                                    [&](EdgeHandle e) { return rebuilt.sheet_of(e); });
  expect_same_partition<QuadHandle>(after.quad_capacity(), [&](QuadHandle q) { return dual.chord_of(q); },
                                    [&](QuadHandle q) { return rebuilt.chord_of(q); });
  dual.refresh(after);
  ASSERT_TRUE(dual.is_fresh());
  EXPECT_EQ(dual.sheets().size(), rebuilt.sheets().size());
  EXPECT_EQ(dual.chords().size(), rebuilt.chords().size());
  EXPECT_TRUE(dual == rebuilt);
}

/// Deletes `hexes` (and what only they held) from `mesh` in one edit, updates a dual built before it and
/// checks it against a rebuild; returns the refreshed dual. With `expect_search`, also checks that the update
/// had to search (a split shows only to a walk).
HexDual delete_in_one_edit(HexMesh& mesh, std::initializer_list<HexHandle> hexes, bool expect_search) {
  HexDual dual = HexDual::build(mesh.topology());
  TopologyChange change;
  DualUpdateHints hints;
  for (HexHandle h : hexes) delete_hex_and_orphans(mesh, h, change, hints);
  if (expect_search) {
    HexDual walked = dual;
    const DualUpdateReport report = update_dual(walked, mesh.topology(), change, hints);
    EXPECT_GT(report.edges_walked, 0u);
    EXPECT_GT(report.quads_walked, 0u);
  }
  expect_update_matches_rebuild(mesh.topology(), dual, change, hints);
  return dual;
}

TEST(DualUpdate, ReextractingEverythingLocallyGivesTheRebuild) {
  // Listing every quad as modified touches every sheet and chord: the local walks must give exactly what
  // the whole-mesh build gives, on every kind of sheet the tests know.
  std::vector<HexMesh> meshes;
  meshes.push_back(test::grid(3, 2, 4));
  meshes.push_back(test::pillow_mesh().mesh);
  meshes.push_back(test::twisted_ring(6, 2, 1, 2));
  meshes.push_back(test::twisted_ring(5, 1, 1, 1));
  for (const std::string& name : bern_flip_side_names()) meshes.push_back(make_bern_flip_side(name));
  for (const HexMesh& mesh : meshes) {
    const HexTopology& t = mesh.topology();
    HexDual dual = HexDual::build(t);
    TopologyChange change;
    DualUpdateHints hints;
    for (QuadHandle q : t.quads()) hints.modified_quads.push_back(q);
    expect_update_matches_rebuild(t, dual, change, hints);
  }
}

TEST(DualUpdate, AStaleDualRefusesToBeReadUntilRefreshed) {
  HexMesh mesh = test::grid(3, 3, 3);
  HexDual dual = HexDual::build(mesh.topology());
  TopologyChange change;
  DualUpdateHints hints;
  delete_hex_and_orphans(mesh, HexHandle(0), change, hints);
  update_dual(dual, mesh.topology(), change, hints);
  EXPECT_FALSE(dual.is_fresh());
  EXPECT_THROW((void)dual.sheets(), std::logic_error);
  EXPECT_THROW((void)dual.chord(ChordId(0)), std::logic_error);
  EXPECT_THROW((void)dual.crossings(), std::logic_error);
  dual.refresh(mesh.topology());
  EXPECT_TRUE(dual.is_fresh());
  EXPECT_EQ(dual.sheets().size(), 9u);
}

TEST(DualUpdate, NothingChangedKeepsTheDual) {
  const HexMesh mesh = test::grid(2, 2, 2);
  HexDual dual = HexDual::build(mesh.topology());
  expect_update_matches_rebuild(mesh.topology(), dual, {});
}

TEST(DualUpdate, DeletingACornerHex) {
  HexMesh mesh = test::grid(3, 3, 3);
  HexDual dual = HexDual::build(mesh.topology());
  TopologyChange change;
  DualUpdateHints hints;
  delete_hex_and_orphans(mesh, HexHandle(0), change, hints);
  EXPECT_EQ(change.deleted_quads.size(), 3u);
  EXPECT_EQ(change.deleted_vertices.size(), 1u);
  expect_update_matches_rebuild(mesh.topology(), dual, change, hints);
}

TEST(DualUpdate, DeletingAnInnerHexLeavesACavity) {
  HexMesh mesh = test::grid(3, 3, 3);
  HexDual dual = HexDual::build(mesh.topology());
  TopologyChange change;
  DualUpdateHints hints;
  delete_hex_and_orphans(mesh, HexHandle(13), change, hints);  // hex (1, 1, 1)
  EXPECT_EQ(hints.modified_quads.size(), 6u);
  expect_update_matches_rebuild(mesh.topology(), dual, change, hints);
  // The chords through the middle are cut in two: 27 + 3.
  EXPECT_EQ(dual.chords().size(), 27u + 3u);
}

TEST(DualUpdate, DeletingAMiddleSliceHexSplitsAndRenumbers) {
  // The x-chord and the sheets across the cut split, which only a walk can show.
  HexMesh mesh = test::grid(3, 1, 1);
  const HexDual dual = delete_in_one_edit(mesh, {HexHandle(1)}, true);
  // Two separate cubes: 6 sheets, 6 chords.
  EXPECT_EQ(dual.sheets().size(), 6u);
  EXPECT_EQ(dual.chords().size(), 6u);
}

TEST(DualUpdate, ABarCutTwiceInOneEditSplitsIntoThreePieces) {
  // Hexes 1 and 3 of a 5-hex bar go in one edit: the bar's chord and the sheets across it fall into three
  // pieces each (the search runs three fronts, two of which run dry).
  HexMesh mesh = test::grid(5, 1, 1);
  const HexDual dual = delete_in_one_edit(mesh, {HexHandle(1), HexHandle(3)}, true);
  // Three separate cubes: 3 sheets and 3 chords each.
  EXPECT_EQ(dual.sheets().size(), 9u);
  EXPECT_EQ(dual.chords().size(), 9u);
}

TEST(DualUpdate, SeveralHolesInOneEditSplitSomeClassesAndNotOthers) {
  // A 7 x 5 x 2 block (10 + 14 + 35 = 59 chords, 7 + 5 + 2 = 14 sheets) loses, in one edit, hexes x = 1,
  // 3, 5 of the row y = 2 at z = 0 and x = 3 above: the update must tell the classes that split from those
  // that stay connected around the holes. Chords: the row y = 2, z = 0 falls into 4 pieces (+3), the row
  // above into 2 (+1), the 4 columns along y through a hole into 2 each (+4), and the column along z at
  // x = 3, y = 2 loses all its quads (-1): 66. Sheets: the layers 3 < x < 4 and 2 < y < 3 lose the
  // quads at x = 3, y = 2 on both levels, so each splits in two; every other layer goes round its holes: 16.
  HexMesh mesh = test::grid(7, 5, 2);
  const auto hex = [](std::uint32_t x, std::uint32_t y, std::uint32_t z) { return HexHandle(x + 7 * (y + 5 * z)); };
  const HexDual dual = delete_in_one_edit(mesh, {hex(1, 2, 0), hex(3, 2, 0), hex(5, 2, 0), hex(3, 2, 1)}, true);
  EXPECT_EQ(dual.chords().size(), 66u);
  EXPECT_EQ(dual.sheets().size(), 16u);
}

TEST(DualUpdate, AddingHexesOnBoundaryQuads) {
  HexMesh mesh = test::grid(2, 2, 2);
  HexDual dual = HexDual::build(mesh.topology());
  for (int round = 0; round < 3; ++round) {
    const auto boundary = mesh.topology().boundary_quads();
    TopologyChange change;
    DualUpdateHints hints;
    add_hex_on(mesh, boundary[(5 * round + 1) % boundary.size()], change, hints);
    expect_update_matches_rebuild(mesh.topology(), dual, change, hints);
  }
}

TEST(DualUpdate, EditsInSequence) {
  HexMesh mesh = test::grid(4, 3, 2);
  HexDual dual = HexDual::build(mesh.topology());
  for (std::uint32_t h : {5U, 0U, 17U, 11U}) {
    TopologyChange change;
    DualUpdateHints hints;
    delete_hex_and_orphans(mesh, HexHandle(h), change, hints);
    expect_update_matches_rebuild(mesh.topology(), dual, change, hints);
    const auto boundary = mesh.topology().boundary_quads();
    TopologyChange grow;
    DualUpdateHints grow_hints;
    add_hex_on(mesh, boundary[h % boundary.size()], grow, grow_hints);
    expect_update_matches_rebuild(mesh.topology(), dual, grow, grow_hints);
  }
}

}  // namespace
}  // namespace hexdual
