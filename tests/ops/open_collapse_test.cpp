// Tests of the Open-Collapse: deltas for k = 1, 2, 3, OC3 undoing OC1, OC2 undoing itself, the boundary
// form, all-or-nothing refusals, Figure 14's four-quad patch against OC1 + OC2, incidences after each step.
#include "hexdual/ops/open_collapse.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>

#include "hexdual/generate/bern_flip.h"
#include "hexdual/generate/grid.h"
#include "hexdual/mesh/mesh_isomorphism.h"
#include "hexdual/ops/atomic_pillow.h"
#include "hexdual/ops/face_shrink.h"
#include "hexdual/mesh/build_hex_mesh.h"
#include "hexdual/ops/operation_error.h"
#include "hexdual/validate/validate.h"

namespace hexdual {
namespace {

// ---- finding entities (tests only: by position and by vertex sets) -------------------------------------

VertexHandle vertex_at(const HexMesh& mesh, const Vec3& p) {
  for (VertexHandle v : mesh.topology().vertices())
    if ((mesh.position(v) - p).norm() < 1e-12) return v;
  return VertexHandle();
}

std::vector<QuadHandle> quads_on(const HexMesh& mesh, std::set<VertexHandle> vertices) {
  std::vector<QuadHandle> found;
  for (QuadHandle q : mesh.topology().quads()) {
    const auto cycle = mesh.topology().quad_vertices(q);
    if (std::set<VertexHandle>(cycle.begin(), cycle.end()) == vertices) found.push_back(q);
  }
  return found;
}

QuadHandle quad_at(const HexMesh& mesh, const std::array<Vec3, 4>& corners) {
  std::set<VertexHandle> vertices;
  for (const Vec3& p : corners) vertices.insert(vertex_at(mesh, p));
  const auto found = quads_on(mesh, vertices);
  return found.size() == 1 ? found.front() : QuadHandle();
}

struct Counts {
  long v, e, q, h;
  bool operator==(const Counts&) const = default;
};
Counts counts(const HexMesh& mesh) {
  const HexTopology& t = mesh.topology();
  return {static_cast<long>(t.num_vertices()), static_cast<long>(t.num_edges()), static_cast<long>(t.num_quads()),
          static_cast<long>(t.num_hexes())};
}
Counts delta(const Counts& before, const Counts& after) {
  return {after.v - before.v, after.e - before.e, after.q - before.q, after.h - before.h};
}
std::ostream& operator<<(std::ostream& os, const Counts& c) {
  return os << "(" << c.v << ", " << c.e << ", " << c.q << ", " << c.h << ")";
}

// ---- comparing meshes -------------------------------------------------------------------------------------

// Every live entity's handle and incidences, and every position: equal strings mean an unchanged mesh.
std::string fingerprint(const HexMesh& mesh) {
  const HexTopology& t = mesh.topology();
  std::ostringstream out;
  out.precision(17);
  for (VertexHandle v : t.vertices()) out << "v" << v.index() << ":" << mesh.position(v).transpose() << "\n";
  for (EdgeHandle e : t.edges()) out << "e" << e.index() << ":" << t.edge_vertices(e)[0].index() << "," << t.edge_vertices(e)[1].index() << "\n";
  for (QuadHandle q : t.quads()) {
    out << "q" << q.index() << ":";
    for (EdgeHandle e : t.quad_edges(q)) out << e.index() << ",";
    for (VertexHandle v : t.quad_vertices(q)) out << v.index() << ",";
    for (HexHandle h : t.quad_hexes(q)) out << (h.is_valid() ? static_cast<long>(h.index()) : -1L) << ",";
    out << "\n";
  }
  for (HexHandle h : t.hexes()) {
    out << "h" << h.index() << ":";
    for (VertexHandle v : t.hex_vertices(h)) out << v.index() << ",";
    for (QuadHandle q : t.hex_quads(h)) out << q.index() << ",";
    out << "\n";
  }
  return out.str();
}

std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

bool on_boundary(const HexTopology& t, VertexHandle v) {
  for (EdgeHandle e : t.edges_at_vertex(v))
    for (QuadHandle q : t.quads_at_edge(e))
      if (t.is_boundary(q)) return true;
  return false;
}

// Colour refinement (Weisfeiler-Leman) on the incidence graph, boundary vertices seeded with their
// positions: equal sorted colours are what isomorphism with the boundary fixed predicts (a strong check
// until an isomorphism test lands).
std::vector<std::uint64_t> refined_colours(const HexMesh& mesh) {
  const HexTopology& t = mesh.topology();
  std::vector<std::vector<std::size_t>> neighbours;
  std::vector<std::uint64_t> colour;
  std::unordered_map<std::uint32_t, std::size_t> vn, en, qn, hn;
  auto add_node = [&](std::uint64_t seed) {
    neighbours.emplace_back();
    colour.push_back(mix(seed));
    return colour.size() - 1;
  };
  auto link = [&](std::size_t a, std::size_t b) {
    neighbours[a].push_back(b);
    neighbours[b].push_back(a);
  };
  for (VertexHandle v : t.vertices()) {
    std::uint64_t seed = 1;
    if (on_boundary(t, v)) {
      const Vec3& p = mesh.position(v);
      for (int i = 0; i < 3; ++i) seed = mix(seed ^ static_cast<std::uint64_t>(std::llround(p[i] * 1e6)));
    }
    vn[v.index()] = add_node(seed);
  }
  for (EdgeHandle e : t.edges()) {
    en[e.index()] = add_node(2);
    for (VertexHandle v : t.edge_vertices(e)) link(en[e.index()], vn.at(v.index()));
  }
  for (QuadHandle q : t.quads()) {
    qn[q.index()] = add_node(t.is_boundary(q) ? 3 : 4);
    for (EdgeHandle e : t.quad_edges(q)) link(qn[q.index()], en.at(e.index()));
  }
  for (HexHandle h : t.hexes()) {
    hn[h.index()] = add_node(5);
    for (QuadHandle q : t.hex_quads(h)) link(hn[h.index()], qn.at(q.index()));
  }
  for (int round = 0; round < 16; ++round) {
    std::vector<std::uint64_t> next(colour.size());
    for (std::size_t n = 0; n < colour.size(); ++n) {
      std::vector<std::uint64_t> around;
      for (std::size_t m : neighbours[n]) around.push_back(colour[m]);
      std::sort(around.begin(), around.end());
      std::uint64_t c = mix(colour[n]);
      for (std::uint64_t a : around) c = mix(c ^ a);
      next[n] = c;
    }
    colour = std::move(next);
  }
  std::sort(colour.begin(), colour.end());
  return colour;
}

// The boundary's quads as sorted lists of corner positions.
std::multiset<std::vector<std::array<double, 3>>> boundary_shape(const HexMesh& mesh) {
  std::multiset<std::vector<std::array<double, 3>>> shape;
  for (QuadHandle q : mesh.topology().boundary_quads()) {
    std::vector<std::array<double, 3>> corners;
    for (VertexHandle v : mesh.topology().quad_vertices(q)) {
      const Vec3& p = mesh.position(v);
      corners.push_back({p.x(), p.y(), p.z()});
    }
    std::sort(corners.begin(), corners.end());
    shape.insert(corners);
  }
  return shape;
}

void expect_consistent_incidences(const HexMesh& mesh) {
  ValidateOptions options;
  options.check_geometry = false;
  const ValidationReport report = validate(mesh, options);
  for (const char* code : {"dead-handle", "quad-edge-mismatch", "hex-face-mismatch", "quad-hex-mismatch",
                           "upward-incidence-mismatch", "edge-repeated-vertex", "quad-repeated-vertex",
                           "hex-repeated-vertex", "dangling-vertex", "dangling-edge", "dangling-quad"})
    EXPECT_EQ(report.count(code), 0u) << code;
}

void expect_change_matches(const TopologyChange& change, const Counts& d) {
  EXPECT_EQ(static_cast<long>(change.created_vertices.size()) - static_cast<long>(change.deleted_vertices.size()), d.v);
  EXPECT_EQ(static_cast<long>(change.created_edges.size()) - static_cast<long>(change.deleted_edges.size()), d.e);
  EXPECT_EQ(static_cast<long>(change.created_quads.size()) - static_cast<long>(change.deleted_quads.size()), d.q);
  EXPECT_EQ(change.created_hexes.size(), change.deleted_hexes.size());
  // Each re-created hex is paired with the hex it was, one to one.
  std::vector<HexHandle> before, after;
  for (const auto& [old, now] : change.replaced_hexes) {
    before.push_back(old);
    after.push_back(now);
  }
  std::vector<HexHandle> deleted = change.deleted_hexes, created = change.created_hexes;
  for (auto* list : {&before, &after, &deleted, &created}) std::sort(list->begin(), list->end());
  EXPECT_EQ(before, deleted);
  EXPECT_EQ(after, created);
}

// ---- configurations ---------------------------------------------------------------------------------------

HexMesh grid4() {
  GridOptions options;
  options.nx = options.ny = options.nz = 4;
  return make_grid(options);
}

// Around the interior edge ab = (2,1,2)-(2,2,2) of the 4^3 grid, the quads below and above it in x = 2.
struct FlatPair {
  QuadHandle below, above;
};
FlatPair flat_pair(const HexMesh& mesh) {
  return {quad_at(mesh, {Vec3(2, 1, 2), Vec3(2, 2, 2), Vec3(2, 2, 1), Vec3(2, 1, 1)}),
          quad_at(mesh, {Vec3(2, 1, 2), Vec3(2, 2, 2), Vec3(2, 2, 3), Vec3(2, 1, 3)})};
}

// The other quad on the vertices of q: after an OC1, the kept quad and its copy share 3 edges.
QuadHandle twin_of(const HexMesh& mesh, QuadHandle q) {
  const auto cycle = mesh.topology().quad_vertices(q);
  for (QuadHandle other : quads_on(mesh, {cycle.begin(), cycle.end()}))
    if (other != q) return other;
  return QuadHandle();
}

// The one quad other than q that shares exactly `shared` edges with q (invalid when none or several).
QuadHandle sharing_edges(const HexMesh& mesh, QuadHandle q, int shared) {
  const HexTopology& t = mesh.topology();
  std::set<QuadHandle> found;
  for (EdgeHandle e : t.quad_edges(q))
    for (QuadHandle other : t.quads_at_edge(e)) {
      int n = 0;
      for (EdgeHandle f : t.quad_edges(other)) n += t.local_edge(q, f) >= 0;
      if (other != q && n == shared) found.insert(other);
    }
  return found.size() == 1 ? *found.begin() : QuadHandle();
}

// An L-shaped block: the 4 x 4 x 3 grid without the hexes with i >= 2 and j >= 2. Its edge (2,2,z) is a
// re-entrant boundary edge with 4 quads, so a boundary quad and an interior quad lie opposite around it.
HexMesh l_block() {
  HexMeshSource source;
  std::map<std::array<int, 3>, std::uint32_t> ids;
  auto id = [&](int i, int j, int k) {
    const auto [it, fresh] = ids.emplace(std::array<int, 3>{i, j, k}, static_cast<std::uint32_t>(source.points.size()));
    if (fresh) source.points.emplace_back(i, j, k);
    return it->second;
  };
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 4; ++i) {
        if (i >= 2 && j >= 2) continue;
        source.hexes.push_back({id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k),
                                id(i, j, k + 1), id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1)});
      }
  return build_hex_mesh(source).mesh;
}

// ---- deltas ----------------------------------------------------------------------------------------------

TEST(OpenCollapse, FlatCaseK1HasDeltaMinus2Minus2) {
  HexMesh mesh = grid4();
  const FlatPair pair = flat_pair(mesh);
  ASSERT_TRUE(pair.below.is_valid() && pair.above.is_valid());
  const Counts before = counts(mesh);
  const HexMesh original = mesh;
  const TopologyChange change = open_collapse(mesh, pair.below, pair.above);
  const Counts d = delta(before, counts(mesh));
  EXPECT_EQ(d, (Counts{-2, -2, 0, 0}));
  expect_change_matches(change, d);
  expect_consistent_incidences(mesh);
  // A successor is its predecessor with the merged vertices replaced: the upper quad's two vertices off the
  // shared edge merge into the lower's, so at most two corners of a hex change.
  for (const auto& [old, now] : change.replaced_hexes) {
    const auto was = original.topology().hex_vertices(old), is = mesh.topology().hex_vertices(now);
    int same = 0;
    for (int c = 0; c < 8; ++c) same += was[c] == is[c];
    EXPECT_GE(same, 6) << old.index() << " -> " << now.index();
  }
  // The result holds two quads sharing 3 edges (the kept quad and its copy), with a doubled edge a-b.
  EXPECT_TRUE(mesh.topology().is_alive(pair.below));
  const QuadHandle twin = twin_of(mesh, pair.below);
  ASSERT_TRUE(twin.is_valid());
  int shared = 0;
  for (EdgeHandle e : mesh.topology().quad_edges(pair.below)) shared += mesh.topology().local_edge(twin, e) >= 0;
  EXPECT_EQ(shared, 3);
  for (VertexHandle v : mesh.topology().vertices()) EXPECT_TRUE(mesh.position(v).allFinite());
}

TEST(OpenCollapse, K3UndoesK1) {
  HexMesh mesh = grid4();
  const auto original = refined_colours(mesh);
  const Counts start = counts(mesh);
  const FlatPair pair = flat_pair(mesh);
  open_collapse(mesh, pair.below, pair.above);
  const QuadHandle twin = twin_of(mesh, pair.below);
  ASSERT_TRUE(twin.is_valid());
  const Counts before = counts(mesh);
  const TopologyChange change = open_collapse(mesh, pair.below, twin);
  const Counts d = delta(before, counts(mesh));
  EXPECT_EQ(d, (Counts{2, 2, 0, 0}));
  expect_change_matches(change, d);
  expect_consistent_incidences(mesh);
  EXPECT_EQ(counts(mesh), start);
  EXPECT_EQ(refined_colours(mesh), original);
}

// After OC1 on the lower pair of Figure 14's patch, the quads (j,k,f,g) and (k,j,e,f) share 2 edges.
struct Figure14 {
  HexMesh mesh = grid4();
  VertexHandle b, k, f, i, j, g, c, d, e;
  QuadHandle bkji, jkfg, bcdk, kdef;
  Figure14() {
    auto at = [&](double y, double z) { return vertex_at(mesh, Vec3(2, y, z)); };
    b = at(2, 1), k = at(2, 2), f = at(2, 3);
    i = at(1, 1), j = at(1, 2), g = at(1, 3);
    c = at(3, 1), d = at(3, 2), e = at(3, 3);
    bkji = quads_on(mesh, {b, k, j, i}).front();
    jkfg = quads_on(mesh, {j, k, f, g}).front();
    bcdk = quads_on(mesh, {b, c, d, k}).front();
    kdef = quads_on(mesh, {k, d, e, f}).front();
  }
};

TEST(OpenCollapse, K2HasDeltaZeroAndUndoesItself) {
  Figure14 s;
  open_collapse(s.mesh, s.bkji, s.bcdk);  // merges c into i, d into j
  const auto q1 = quads_on(s.mesh, {s.j, s.k, s.f, s.g});
  const auto q2 = quads_on(s.mesh, {s.j, s.k, s.e, s.f});
  ASSERT_EQ(q1.size(), 1u);
  ASSERT_EQ(q2.size(), 1u);
  const auto before_colours = refined_colours(s.mesh);
  const HexMesh before_mesh = s.mesh;
  const Counts before = counts(s.mesh);
  const TopologyChange change = open_collapse(s.mesh, q1[0], q2[0]);
  const Counts d = delta(before, counts(s.mesh));
  EXPECT_EQ(d, (Counts{0, 0, 0, 0}));
  expect_change_matches(change, d);
  expect_consistent_incidences(s.mesh);
  // The result holds the kept quad and its copy sharing the 2 rim edges f-g and g-j: OC2 on them undoes it.
  const QuadHandle twin = sharing_edges(s.mesh, q1[0], 2);
  ASSERT_TRUE(twin.is_valid());
  open_collapse(s.mesh, q1[0], twin);
  expect_consistent_incidences(s.mesh);
  EXPECT_EQ(counts(s.mesh), before);
  EXPECT_EQ(refined_colours(s.mesh), before_colours);
  EXPECT_TRUE(find_isomorphism_fixing_boundary(s.mesh, before_mesh, 1e-9).has_value());
}

// ---- the boundary form -------------------------------------------------------------------------------------

TEST(OpenCollapse, BoundaryFormKeepsTheBoundary) {
  HexMesh mesh = l_block();
  ASSERT_EQ(mesh.topology().num_hexes(), 36u);
  const auto shape = boundary_shape(mesh);
  const auto original = refined_colours(mesh);
  const QuadHandle outer = quad_at(mesh, {Vec3(2, 2, 1), Vec3(2, 3, 1), Vec3(2, 3, 2), Vec3(2, 2, 2)});
  const QuadHandle inner = quad_at(mesh, {Vec3(2, 2, 1), Vec3(2, 1, 1), Vec3(2, 1, 2), Vec3(2, 2, 2)});
  ASSERT_TRUE(outer.is_valid() && inner.is_valid());
  ASSERT_TRUE(mesh.topology().is_boundary(outer));
  const Counts before = counts(mesh);
  open_collapse(mesh, outer, inner);
  EXPECT_EQ(delta(before, counts(mesh)), (Counts{-2, -2, 0, 0}));
  expect_consistent_incidences(mesh);
  EXPECT_EQ(boundary_shape(mesh), shape);
  // OC3 on the boundary quad and its interior copy undoes it, boundary still fixed.
  ASSERT_TRUE(mesh.topology().is_boundary(outer));
  const QuadHandle twin = twin_of(mesh, outer);
  ASSERT_TRUE(twin.is_valid());
  open_collapse(mesh, outer, twin);
  expect_consistent_incidences(mesh);
  EXPECT_EQ(counts(mesh), before);
  EXPECT_EQ(boundary_shape(mesh), shape);
  EXPECT_EQ(refined_colours(mesh), original);
  EXPECT_TRUE(find_isomorphism_fixing_boundary(mesh, l_block(), 1e-9).has_value());
}

// ---- all or nothing ----------------------------------------------------------------------------------------

std::string refusal(HexMesh& mesh, QuadHandle q1, QuadHandle q2) {
  const std::string before = fingerprint(mesh);
  std::string code = "none";
  try {
    open_collapse(mesh, q1, q2);
  } catch (const OperationError& error) {
    EXPECT_EQ(error.operation(), "open-collapse");
    code = error.precondition();
  }
  EXPECT_EQ(fingerprint(mesh), before) << code;
  return code;
}

std::string patch_refusal(HexMesh& mesh, const OpenCollapsePatch& patch) {
  const std::string before = fingerprint(mesh);
  std::string code = "none";
  try {
    open_collapse_patch(mesh, patch);
  } catch (const OperationError& error) {
    code = error.precondition();
  }
  EXPECT_EQ(fingerprint(mesh), before) << code;
  return code;
}

TEST(OpenCollapse, RefusalsLeaveTheMeshUnchanged) {
  HexMesh mesh = grid4();
  const FlatPair pair = flat_pair(mesh);
  const QuadHandle far = quad_at(mesh, {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)});
  const QuadHandle next_to_far = quad_at(mesh, {Vec3(1, 0, 0), Vec3(2, 0, 0), Vec3(2, 1, 0), Vec3(1, 1, 0)});
  // A face of the hex below `pair.below` in x: (2,1,1)-(2,2,1) is shared with the bottom face.
  const QuadHandle same_hex = quad_at(mesh, {Vec3(1, 1, 1), Vec3(2, 1, 1), Vec3(2, 2, 1), Vec3(1, 2, 1)});
  EXPECT_EQ(refusal(mesh, pair.below, far), "no-shared-edge");
  EXPECT_EQ(refusal(mesh, far, next_to_far), "both-on-boundary");
  EXPECT_EQ(refusal(mesh, pair.below, same_hex), "quads-share-a-hex");
  EXPECT_EQ(refusal(mesh, pair.below, QuadHandle(999999)), "quad-exists");
  EXPECT_EQ(refusal(mesh, pair.below, pair.below), "same-quad");
  // check_* refuses the same way and never edits.
  EXPECT_THROW(check_open_collapse(mesh, pair.below, far), OperationError);
  EXPECT_NO_THROW(check_open_collapse(mesh, pair.below, pair.above));
  // Patches: a path that is not the shared edges; groups that are not equivalent; a patch that is no disc.
  const QuadHandle beside = quad_at(mesh, {Vec3(2, 2, 2), Vec3(2, 3, 2), Vec3(2, 3, 1), Vec3(2, 2, 1)});
  EXPECT_EQ(patch_refusal(mesh, {{pair.below}, {pair.above}, {mesh.topology().quad_edges(far)[0]}}), "path-mismatch");
  EXPECT_EQ(patch_refusal(mesh, {{pair.below, beside}, {pair.above}, {}}), "groups-not-equivalent");
  EXPECT_EQ(patch_refusal(mesh, {{pair.below}, {far}, {}}), "patch-not-a-disc");
  // keep_side must be a live hex too (review: a dead one fell back to the default side without a word).
  EXPECT_EQ(patch_refusal(mesh, {{pair.below}, {pair.above}, {}, HexHandle(5000)}), "hex-exists");
  // The messages say what is wrong: quads that are not connected; groups of different sizes.
  try {
    (void)open_collapse_patch(mesh, {{pair.below}, {far}, {}});
    ADD_FAILURE() << "a patch of unconnected quads was collapsed";
  } catch (const OperationError& error) {
    EXPECT_NE(std::string(error.what()).find("not connected through shared edges"), std::string::npos) << error.what();
  }
  try {
    (void)open_collapse_patch(mesh, {{pair.below, beside}, {pair.above}, {}});
    ADD_FAILURE() << "groups of 2 and 1 quads were collapsed";
  } catch (const OperationError& error) {
    EXPECT_NE(std::string(error.what()).find("the kept group has 2 quads and the merged group 1"), std::string::npos)
        << error.what();
  }
  EXPECT_EQ(patch_refusal(mesh, {{}, {far}, {}}), "empty-group");
  EXPECT_EQ(patch_refusal(mesh, {{pair.below}, {pair.below}, {}}), "quad-repeated");
}

TEST(OpenCollapse, MergingTwoBoundaryVerticesIsRefused) {
  // In a 2 x 1 x 2 grid, the quads below and above the middle edge merge boundary vertices.
  GridOptions options;
  options.nx = 2, options.ny = 1, options.nz = 2;
  HexMesh mesh = make_grid(options);
  const QuadHandle below = quad_at(mesh, {Vec3(1, 0, 1), Vec3(1, 1, 1), Vec3(1, 1, 0), Vec3(1, 0, 0)});
  const QuadHandle above = quad_at(mesh, {Vec3(1, 0, 1), Vec3(1, 1, 1), Vec3(1, 1, 2), Vec3(1, 0, 2)});
  EXPECT_EQ(refusal(mesh, below, above), "boundary-merge");
}

// ---- Figure 14: one OC on a four-quad patch is an OC1 followed by an OC2 -----------------------------------

TEST(OpenCollapse, Figure14PatchEqualsOc1ThenOc2) {
  Figure14 one_step;
  const Counts start = counts(one_step.mesh);
  const OpenCollapsePatch patch{{one_step.bkji, one_step.jkfg}, {one_step.bcdk, one_step.kdef}, {}, HexHandle()};
  EXPECT_NO_THROW(check_open_collapse_patch(one_step.mesh, patch));
  const TopologyChange change = open_collapse_patch(one_step.mesh, patch);
  const Counts d = delta(start, counts(one_step.mesh));
  EXPECT_EQ(d, (Counts{-2, -2, 0, 0}));
  expect_change_matches(change, d);
  expect_consistent_incidences(one_step.mesh);

  Figure14 two_steps;
  open_collapse(two_steps.mesh, two_steps.bkji, two_steps.bcdk);
  const auto q1 = quads_on(two_steps.mesh, {two_steps.j, two_steps.k, two_steps.f, two_steps.g});
  const auto q2 = quads_on(two_steps.mesh, {two_steps.j, two_steps.k, two_steps.e, two_steps.f});
  ASSERT_EQ(q1.size(), 1u);
  ASSERT_EQ(q2.size(), 1u);
  open_collapse(two_steps.mesh, q1[0], q2[0]);
  expect_consistent_incidences(two_steps.mesh);
  EXPECT_EQ(counts(two_steps.mesh), counts(one_step.mesh));
  EXPECT_EQ(refined_colours(two_steps.mesh), refined_colours(one_step.mesh));
  EXPECT_TRUE(find_isomorphism_fixing_boundary(two_steps.mesh, one_step.mesh, 1e-9).has_value());
}

// The inverse of a patch OC: kept = the surviving kept quads, merged = their copies across the patch.
TEST(OpenCollapse, Figure14PatchIsUndoneByThePatchOcOnItsCopies) {
  Figure14 s;
  const HexMesh original = grid4();
  open_collapse_patch(s.mesh, {{s.bkji, s.jkfg}, {s.bcdk, s.kdef}, {}});
  ASSERT_TRUE(s.mesh.topology().is_alive(s.bkji) && s.mesh.topology().is_alive(s.jkfg));
  auto copy_of = [&](QuadHandle q, std::set<VertexHandle> rim) {
    for (QuadHandle other : s.mesh.topology().quads()) {
      const auto cycle = s.mesh.topology().quad_vertices(other);
      const bool holds_rim = std::all_of(rim.begin(), rim.end(), [&](VertexHandle x) {
        return std::find(cycle.begin(), cycle.end(), x) != cycle.end();
      });
      if (other != q && holds_rim) return other;
    }
    return QuadHandle();
  };
  const QuadHandle bkji_copy = copy_of(s.bkji, {s.b, s.i, s.j});
  const QuadHandle jkfg_copy = copy_of(s.jkfg, {s.j, s.g, s.f});
  ASSERT_TRUE(bkji_copy.is_valid() && jkfg_copy.is_valid());
  const Counts before = counts(s.mesh);
  open_collapse_patch(s.mesh, {{s.bkji, s.jkfg}, {bkji_copy, jkfg_copy}, {}});
  EXPECT_EQ(delta(before, counts(s.mesh)), (Counts{2, 2, 0, 0}));
  expect_consistent_incidences(s.mesh);
  EXPECT_TRUE(find_isomorphism_fixing_boundary(s.mesh, original, 1e-9).has_value());
}

TEST(OpenCollapse, PatchWithGivenPathEqualsDerivedPath) {
  Figure14 s;
  const HexTopology& t = s.mesh.topology();
  std::vector<EdgeHandle> path;
  for (EdgeHandle e : t.quad_edges(s.bkji))
    if (t.local_edge(s.bcdk, e) >= 0) path.push_back(e);
  for (EdgeHandle e : t.quad_edges(s.jkfg))
    if (t.local_edge(s.kdef, e) >= 0) path.push_back(e);
  ASSERT_EQ(path.size(), 2u);
  EXPECT_NO_THROW(check_open_collapse_patch(s.mesh, {{s.bkji, s.jkfg}, {s.bcdk, s.kdef}, path}));
  // Given or derived, the path is the same: both runs leave the same mesh, handles and all. Vertices: k
  // splits (+1), c, d and e merge into i, j and g (-3); the edges change as much, minus the inverse's
  // (Figure14PatchIsUndoneByThePatchOcOnItsCopies gives the grid back with +2 edges): (-2, -2, 0, 0).
  Figure14 derived;
  const Counts before = counts(s.mesh);
  open_collapse_patch(s.mesh, {{s.bkji, s.jkfg}, {s.bcdk, s.kdef}, path});
  open_collapse_patch(derived.mesh, {{derived.bkji, derived.jkfg}, {derived.bcdk, derived.kdef}, {}});
  EXPECT_EQ(delta(before, counts(s.mesh)), (Counts{-2, -2, 0, 0}));
  EXPECT_EQ(fingerprint(s.mesh), fingerprint(derived.mesh));
}

// ---- Bern's (1,0)-(0,1) flip: FS, OC1, OC3, OC3, AP^-1 (docs/bern-flips.md) ------------------------------

VertexHandle v(int n) { return VertexHandle(static_cast<std::uint32_t>(n - 1)); }

HexHandle created_hex_with(const HexMesh& mesh, const TopologyChange& change, std::initializer_list<VertexHandle> corners) {
  for (HexHandle h : change.created_hexes) {
    const auto hv = mesh.topology().hex_vertices(h);
    if (std::all_of(corners.begin(), corners.end(), [&](VertexHandle c) { return std::find(hv.begin(), hv.end(), c) != hv.end(); }))
      return h;
  }
  return HexHandle();
}

QuadHandle common_quad(const HexTopology& t, HexHandle a, HexHandle b) {
  for (QuadHandle q : t.hex_quads(a))
    if (t.local_face(b, q) >= 0) return q;
  return QuadHandle();
}

// The boundary quad and the interior quad on the same 4 vertices, in that order.
std::pair<QuadHandle, QuadHandle> boundary_and_twin(const HexMesh& mesh, std::set<VertexHandle> vertices) {
  const auto found = quads_on(mesh, vertices);
  if (found.size() != 2) return {};
  const bool first_outer = mesh.topology().is_boundary(found[0]);
  return first_outer ? std::pair{found[0], found[1]} : std::pair{found[1], found[0]};
}

HexHandle hex_of_a_pillow(const HexTopology& t) {
  for (HexHandle h : t.hexes())
    for (HexHandle other : t.hexes()) {
      if (other == h) continue;
      int shared = 0;
      for (QuadHandle q : t.hex_quads(h)) shared += t.local_face(other, q) >= 0;
      if (shared == 5) return h;
    }
  return HexHandle();
}

TEST(OpenCollapse, BernFlip10To01) {
  HexMesh mesh = make_bern_flip_side("10");
  const HexTopology& t = mesh.topology();
  // 1. FS on the quad between H0 and H2; N3 is the ring hex on edge v6-v13, H0' the shrunk H0 (it keeps v5).
  const auto f = quads_on(mesh, {v(4), v(11), v(13), v(6)});
  ASSERT_EQ(f.size(), 1u);
  const TopologyChange shrink = face_shrink(mesh, f[0]);
  const HexHandle n3 = created_hex_with(mesh, shrink, {v(6), v(13)});
  const HexHandle h0 = created_hex_with(mesh, shrink, {v(5), v(7), v(14), v(12)});
  ASSERT_TRUE(n3.is_valid() && h0.is_valid());
  // 2. OC1 on H1's boundary quad (v3 v10 v14 v7) and the quad between H0' and N3.
  const auto outer = quads_on(mesh, {v(3), v(10), v(14), v(7)});
  ASSERT_EQ(outer.size(), 1u);
  const QuadHandle between = common_quad(t, h0, n3);
  ASSERT_TRUE(between.is_valid());
  open_collapse(mesh, outer[0], between);
  expect_consistent_incidences(mesh);
  // 3, 4. OC3 on H1's boundary quads (v6 v2 v3 v7) and (v2 v9 v10 v3) with the quads on the same vertices.
  for (const std::set<VertexHandle>& vertices : {std::set{v(6), v(2), v(3), v(7)}, std::set{v(2), v(9), v(10), v(3)}}) {
    const auto [boundary, twin] = boundary_and_twin(mesh, vertices);
    ASSERT_TRUE(boundary.is_valid() && twin.is_valid());
    open_collapse(mesh, boundary, twin);
    expect_consistent_incidences(mesh);
  }
  // 5. AP^-1 on H1 and N3, which now share 5 quads.
  const HexHandle pillow = hex_of_a_pillow(t);
  ASSERT_TRUE(pillow.is_valid());
  atomic_pillow_inverse(mesh, pillow);
  expect_consistent_incidences(mesh);
  EXPECT_EQ(counts(mesh), (Counts{16, 31, 21, 5}));
  const HexMesh side01 = make_bern_flip_side("01");
  EXPECT_TRUE(find_isomorphism_fixing_boundary(mesh, side01, 1e-9).has_value());
}

// The one interior quad holding `vertices` (and, when `both_created`, lying between two hexes FS made).
QuadHandle interior_quad_holding(const HexMesh& mesh, std::set<VertexHandle> vertices, const std::set<HexHandle>& made) {
  const HexTopology& t = mesh.topology();
  std::vector<QuadHandle> found;
  for (QuadHandle q : t.quads()) {
    const auto cycle = t.quad_vertices(q);
    const bool holds = std::all_of(vertices.begin(), vertices.end(), [&](VertexHandle x) {
      return std::find(cycle.begin(), cycle.end(), x) != cycle.end();
    });
    const auto hexes = t.quad_hexes(q);
    const bool between_made = made.empty() || (made.contains(hexes[0]) && made.contains(hexes[1]));
    if (holds && !t.is_boundary(q) && between_made) found.push_back(q);
  }
  return found.size() == 1 ? found.front() : QuadHandle();
}

QuadHandle boundary_quad_on(const HexMesh& mesh, std::set<VertexHandle> vertices) {
  for (QuadHandle q : quads_on(mesh, vertices))
    if (mesh.topology().is_boundary(q)) return q;
  return QuadHandle();
}

TEST(OpenCollapse, BernFlip21To12) {
  HexMesh mesh = make_bern_flip_side("21");
  const auto f = quads_on(mesh, {v(3), v(7), v(15), v(11)});
  ASSERT_EQ(f.size(), 1u);
  const TopologyChange shrink = face_shrink(mesh, f[0]);
  const std::set<HexHandle> made(shrink.created_hexes.begin(), shrink.created_hexes.end());
  // 2. OC1 on H0's boundary quad (v9 v1 v2 v10) and the quad between H2' and N4 along v1-v9.
  const QuadHandle step2 = interior_quad_holding(mesh, {v(1), v(9)}, made);
  ASSERT_TRUE(step2.is_valid());
  open_collapse(mesh, boundary_quad_on(mesh, {v(9), v(1), v(2), v(10)}), step2);
  expect_consistent_incidences(mesh);
  // 3, 4. OC2 on H0's boundary quads and the quads that now hold three of their vertices.
  const std::array<std::pair<std::set<VertexHandle>, std::set<VertexHandle>>, 2> oc2{{
      {{v(13), v(9), v(10), v(14)}, {v(10), v(9), v(13)}},
      {{v(5), v(13), v(14), v(6)}, {v(14), v(13), v(5)}}}};
  for (const auto& [outer, inner] : oc2) {
    const QuadHandle q1 = boundary_quad_on(mesh, outer);
    const QuadHandle q2 = interior_quad_holding(mesh, inner, {});
    ASSERT_TRUE(q1.is_valid() && q2.is_valid());
    open_collapse(mesh, q1, q2);
    expect_consistent_incidences(mesh);
  }
  // 5. OC3 on H0's boundary quad (v2 v6 v14 v10) and the quad on the same 4 vertices.
  const auto [boundary, twin] = boundary_and_twin(mesh, {v(2), v(6), v(14), v(10)});
  ASSERT_TRUE(boundary.is_valid() && twin.is_valid());
  open_collapse(mesh, boundary, twin);
  expect_consistent_incidences(mesh);
  // 6. AP^-1 on H0 and H2.
  const HexHandle pillow = hex_of_a_pillow(mesh.topology());
  ASSERT_TRUE(pillow.is_valid());
  atomic_pillow_inverse(mesh, pillow);
  expect_consistent_incidences(mesh);
  EXPECT_EQ(counts(mesh), (Counts{16, 32, 22, 5}));
  EXPECT_TRUE(find_isomorphism_fixing_boundary(mesh, make_bern_flip_side("12"), 1e-9).has_value());
}

TEST(OpenCollapse, ExactIsomorphismAfterOc1ThenOc3) {
  HexMesh original = grid4();
  HexMesh mesh = grid4();
  const FlatPair pair = flat_pair(mesh);
  open_collapse(mesh, pair.below, pair.above);
  open_collapse(mesh, pair.below, twin_of(mesh, pair.below));
  EXPECT_TRUE(find_isomorphism_fixing_boundary(mesh, original, 1e-9).has_value());
}

}  // namespace
}  // namespace hexdual
