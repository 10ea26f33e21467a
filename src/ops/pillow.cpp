#include "hexdual/ops/pillow.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cstdint>
#include <map>
#include <numeric>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "hexdual/ops/all_or_nothing.h"
#include "hexdual/ops/local_build.h"
#include "hexdual/ops/operation_error.h"
#include "hexdual/topology/hex_reference_element.h"

namespace hexdual {

namespace {

constexpr const char* op_name = "pillow";

std::string hex_name(HexHandle h) { return "hex " + std::to_string(h.index()); }
std::string vertex_name(VertexHandle v) { return "vertex " + std::to_string(v.index()); }

std::uint64_t pair_key(std::uint32_t a, std::uint32_t b) { return (std::uint64_t{a} << 32) | b; }

bool quad_has_vertex(const HexTopology& t, QuadHandle q, VertexHandle v) {
  const auto corners = t.quad_vertices(q);
  return std::find(corners.begin(), corners.end(), v) != corners.end();
}

bool edge_has_vertex(const HexTopology& t, EdgeHandle e, VertexHandle v) {
  const auto ends = t.edge_vertices(e);
  return ends[0] == v || ends[1] == v;
}

template <class H>
void add_once(std::vector<H>& list, H x) {
  if (std::find(list.begin(), list.end(), x) == list.end()) list.push_back(x);
}

// The outward normal of local face `face` of h (right-hand rule on its outward cycle), not normalised.
Vec3 hex_face_normal(const HexMesh& mesh, HexHandle h, int face) {
  const auto corners = mesh.topology().hex_vertices(h);
  const auto& cycle = reference_hex::face_corners[face];
  const Vec3 p0 = mesh.position(corners[cycle[0]]), p1 = mesh.position(corners[cycle[1]]);
  const Vec3 p2 = mesh.position(corners[cycle[2]]), p3 = mesh.position(corners[cycle[3]]);
  return (p2 - p0).cross(p3 - p1);
}

// A normal of quad q (right-hand rule on its cycle: either side), not normalised.
Vec3 quad_normal(const HexMesh& mesh, QuadHandle q) {
  const auto c = mesh.topology().quad_vertices(q);
  return (mesh.position(c[2]) - mesh.position(c[0])).cross(mesh.position(c[3]) - mesh.position(c[1]));
}

// A copy of a surface vertex: what one group of the set's hexes at it uses instead of it.
struct VertexCopy {
  VertexHandle original;
  Vec3 position;
  bool on_boundary;      // it stays on the boundary, and so keeps the original's label (a node set's)
  VertexHandle created;  // set when the plan is carried out
};

// Everything the pillow changes, found and checked before the first edit.
struct PillowPlan {
  std::unordered_set<std::uint32_t> in_set;
  std::vector<QuadHandle> surface;           // F
  std::vector<HexHandle> surface_hex;        // the hex of the set on each quad of F
  std::unordered_set<std::uint32_t> on_surface;  // F's quads, by index
  std::vector<VertexCopy> copies;
  std::unordered_map<std::uint64_t, std::uint32_t> copy_at;  // (hex, vertex) -> index in copies
  std::vector<HexHandle> rebuilt;            // hexes of the set with a copied corner, in the order given
};

// The groups of the set's hexes at v that meet through faces at v (a small union-find over them).
std::vector<std::vector<HexHandle>> groups_at(const HexTopology& t, const PillowPlan& plan, VertexHandle v) {
  std::vector<HexHandle> members;
  for (HexHandle h : t.hexes_at_vertex(v))
    if (plan.in_set.contains(h.index())) members.push_back(h);
  std::vector<std::size_t> parent(members.size());
  std::iota(parent.begin(), parent.end(), 0);
  const auto root = [&](std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (std::size_t i = 0; i < members.size(); ++i)
    for (QuadHandle q : t.hex_quads(members[i])) {
      if (!quad_has_vertex(t, q, v)) continue;
      const HexHandle other = t.other_hex(q, members[i]);
      const auto j = std::find(members.begin(), members.end(), other);
      if (j != members.end()) parent[root(i)] = root(static_cast<std::size_t>(j - members.begin()));
    }
  std::vector<std::vector<HexHandle>> groups;
  std::vector<std::size_t> group_of(members.size(), members.size());
  for (std::size_t i = 0; i < members.size(); ++i) {
    std::size_t& g = group_of[root(i)];
    if (g == members.size()) {
      g = groups.size();
      groups.emplace_back();
    }
    groups[g].push_back(members[i]);
  }
  return groups;
}

// Where the copy of v for a group goes: a quarter of the group's mean edge length at v from v, along the mean
// of the unit normals of the group's faces in F at v, pointing into the set (so that the pillow hexes on those
// faces have volume wherever one direction suits them all). A copy that stays on the boundary goes along the
// group's boundary edges that leave F (a quarter of the way to their mean end), or else along that direction
// laid into the plane of its boundary faces. Where the normals cancel, halfway to the group's mean centroid.
Vec3 copy_position(const HexMesh& mesh, VertexHandle v, const std::vector<HexHandle>& group, const Vec3& inward,
                   double edge_length, const std::vector<EdgeHandle>& leaving_on_boundary,
                   const std::vector<QuadHandle>& boundary_faces, bool stays_on_boundary) {
  const Vec3 at = mesh.position(v);
  if (stays_on_boundary && !leaving_on_boundary.empty()) {
    Vec3 towards = Vec3::Zero();
    for (EdgeHandle e : leaving_on_boundary) {
      const auto ends = mesh.topology().edge_vertices(e);
      towards += mesh.position(ends[0] == v ? ends[1] : ends[0]) / static_cast<double>(leaving_on_boundary.size());
    }
    return at + 0.25 * (towards - at);
  }
  Vec3 direction = inward;
  if (stays_on_boundary) {
    Vec3 normal = Vec3::Zero();
    for (QuadHandle q : boundary_faces) normal += quad_normal(mesh, q);
    if (normal.norm() > 0.0) direction -= direction.dot(normal.normalized()) * normal.normalized();
  }
  if (direction.norm() > 1e-9) return at + 0.25 * edge_length * direction.normalized();
  Vec3 centre = Vec3::Zero();
  for (HexHandle h : group) centre += mesh.centroid(h) / static_cast<double>(group.size());
  return at + 0.5 * (centre - at);
}

// Checks that one group at v is a disk around v and places its copy of v.
VertexCopy copy_for_group(const HexMesh& mesh, const PillowPlan& plan, VertexHandle v,
                          const std::vector<HexHandle>& group, PillowSurface surface) {
  const HexTopology& t = mesh.topology();
  // The group's cells in the link of v (the small sphere around it): a triangle per hex, an edge per quad at
  // v, a vertex per edge at v. Connected through edges by construction, it is a disk iff V - E + F = 1.
  std::vector<EdgeHandle> link_vertices;
  std::vector<QuadHandle> link_edges;
  std::vector<EdgeHandle> surface_edges;   // the edges at v of the group's faces in F
  std::vector<QuadHandle> boundary_faces;  // the group's faces at v on the mesh boundary, not in F
  std::vector<EdgeHandle> boundary_sides;  // their edges at v
  Vec3 inward = Vec3::Zero();  // the sum of the unit normals of the group's faces in F at v, into the set
  for (HexHandle h : group)
    for (QuadHandle q : t.hex_quads(h)) {
      if (!quad_has_vertex(t, q, v)) continue;
      add_once(link_edges, q);
      const bool in_surface = plan.on_surface.contains(q.index());
      if (in_surface) {
        const Vec3 out = hex_face_normal(mesh, h, t.local_face(h, q));
        if (out.norm() > 0.0) inward -= out.normalized();
      }
      const bool open_boundary = t.is_boundary(q) && !in_surface;
      if (open_boundary) add_once(boundary_faces, q);
      for (EdgeHandle e : t.quad_edges(q))
        if (edge_has_vertex(t, e, v)) {
          add_once(link_vertices, e);
          if (in_surface) add_once(surface_edges, e);
          if (open_boundary) add_once(boundary_sides, e);
        }
    }
  const auto euler = static_cast<long>(link_vertices.size()) - static_cast<long>(link_edges.size()) +
                     static_cast<long>(group.size());
  if (euler != 1)
    throw OperationError(op_name, "disk-at-vertex",
                         "the set's hexes at " + vertex_name(v) + " (" + hex_name(group.front()) +
                             " among them) do not form a disk around it (Euler characteristic " +
                             std::to_string(euler) + ", not 1): the new sheet would pinch there");
  // The boundary faces at v form paths in the boundary circle of the link; V - E counts them.
  const bool stays_on_boundary = surface == PillowSurface::toward_other_hexes && !boundary_faces.empty();
  if (stays_on_boundary && boundary_sides.size() > boundary_faces.size() + 1)
    throw OperationError(op_name, "one-strip-on-boundary",
                         "the set's hexes at " + vertex_name(v) + " (" + hex_name(group.front()) +
                             " among them) meet the mesh boundary in " +
                             std::to_string(boundary_sides.size() - boundary_faces.size()) +
                             " separate strips: the new sheet would pinch where it ends on the boundary");
  std::vector<EdgeHandle> leaving_on_boundary;
  for (EdgeHandle e : boundary_sides)
    if (std::find(surface_edges.begin(), surface_edges.end(), e) == surface_edges.end()) leaving_on_boundary.push_back(e);
  double edge_length = 0.0;
  for (EdgeHandle e : link_vertices)
    edge_length += (mesh.position(t.edge_vertices(e)[0]) - mesh.position(t.edge_vertices(e)[1])).norm() /
                   static_cast<double>(link_vertices.size());
  return VertexCopy{v,
                    copy_position(mesh, v, group, inward, edge_length, leaving_on_boundary, boundary_faces,
                                  stays_on_boundary),
                    stays_on_boundary, VertexHandle()};
}

PillowPlan pillow_plan(const HexMesh& mesh, std::span<const HexHandle> hexes, PillowSurface surface) {
  const HexTopology& t = mesh.topology();
  PillowPlan plan;
  if (hexes.empty()) throw OperationError(op_name, "hexes-given", "no hex to pillow");
  for (HexHandle h : hexes) {
    if (!t.is_alive(h)) throw OperationError(op_name, "hex-exists", hex_name(h) + " does not exist");
    if (!plan.in_set.insert(h.index()).second)
      throw OperationError(op_name, "hexes-distinct", hex_name(h) + " is listed twice");
  }
  for (HexHandle h : hexes)
    for (QuadHandle q : t.hex_quads(h)) {
      const HexHandle other = t.other_hex(q, h);
      const bool on_surface = other.is_valid() ? !plan.in_set.contains(other.index())
                                               : surface == PillowSurface::with_boundary;
      if (!on_surface) continue;
      plan.surface.push_back(q);
      plan.surface_hex.push_back(h);
      plan.on_surface.insert(q.index());
    }
  if (plan.surface.empty())
    throw OperationError(op_name, "surface-not-empty",
                         surface == PillowSurface::with_boundary
                             ? "the set is the whole mesh and has no boundary face"
                             : "the set has no face toward a hex outside it (it is the whole mesh, or whole pieces "
                               "of it: pillow its boundary instead)");
  std::vector<VertexHandle> surface_vertices;
  std::unordered_set<std::uint32_t> seen;
  for (QuadHandle q : plan.surface)
    for (VertexHandle v : t.quad_vertices(q))
      if (seen.insert(v.index()).second) surface_vertices.push_back(v);
  for (VertexHandle v : surface_vertices)
    for (const std::vector<HexHandle>& group : groups_at(t, plan, v)) {
      const bool touches_surface = std::any_of(group.begin(), group.end(), [&](HexHandle h) {
        const auto quads = t.hex_quads(h);
        return std::any_of(quads.begin(), quads.end(), [&](QuadHandle q) {
          return plan.on_surface.contains(q.index()) && quad_has_vertex(t, q, v);
        });
      });
      if (!touches_surface) continue;
      const auto index = static_cast<std::uint32_t>(plan.copies.size());
      plan.copies.push_back(copy_for_group(mesh, plan, v, group, surface));
      for (HexHandle h : group) plan.copy_at[pair_key(h.index(), v.index())] = index;
    }
  for (HexHandle h : hexes) {
    const auto corners = t.hex_vertices(h);
    if (std::any_of(corners.begin(), corners.end(),
                    [&](VertexHandle v) { return plan.copy_at.contains(pair_key(h.index(), v.index())); }))
      plan.rebuilt.push_back(h);
  }
  return plan;
}

// Carries out a checked plan. The kernel's checked add_* guard the construction: a failure there is a bug,
// and all_or_nothing undoes it.
class PillowBuild {
 public:
  PillowBuild(HexMesh& mesh, PillowPlan& plan) : mesh_(mesh), t_(mesh.topology()), plan_(plan) {}

  TopologyChange run() {
    for (VertexCopy& copy : plan_.copies) {
      copy.created = mesh_.add_vertex(copy.position, copy.on_boundary ? mesh_.vertex_label(copy.original) : 0);
      change_.created_vertices.push_back(copy.created);
    }
    // Every quad the new hexes need, made while the old hexes still hold their faces.
    std::vector<std::array<VertexHandle, 8>> rebuilt_corners;
    std::vector<std::array<QuadHandle, 6>> rebuilt_quads;
    for (HexHandle h : plan_.rebuilt) {
      rebuilt_corners.push_back(mapped_corners(h));
      std::array<QuadHandle, 6> quads;
      for (int face = 0; face < 6; ++face) quads[face] = rebuilt_face(h, t_.hex_quads(h)[face]);
      rebuilt_quads.push_back(quads);
    }
    struct PillowHex {
      std::array<VertexHandle, 8> corners;
      std::vector<QuadHandle> quads;
      int label;
    };
    std::vector<PillowHex> pillows;
    for (std::size_t i = 0; i < plan_.surface.size(); ++i) {
      const QuadHandle f = plan_.surface[i];
      const HexHandle h = plan_.surface_hex[i];
      const auto frame = ops_detail::corners_on_face(t_, h, t_.local_face(h, f));
      PillowHex p{{}, {f, mapped_quad(h, f)}, mesh_.hex_label(h)};
      for (int c = 0; c < 4; ++c) {
        p.corners[c] = frame[c];
        p.corners[4 + c] = copy_of(h, frame[c]);
      }
      const auto f_edges = t_.quad_edges(f);
      const std::array<EdgeHandle, 4> sides{f_edges[0], f_edges[1], f_edges[2], f_edges[3]};  // making quads moves the kernel's arrays
      for (EdgeHandle e : sides) p.quads.push_back(side_quad(h, f, e));
      pillows.push_back(std::move(p));
    }
    // The old hexes go, then their successors and the pillow hexes come.
    std::vector<int> labels;
    for (HexHandle h : plan_.rebuilt) {
      labels.push_back(mesh_.hex_label(h));
      mesh_.delete_hex(h);
      change_.deleted_hexes.push_back(h);
    }
    for (std::size_t i = 0; i < plan_.rebuilt.size(); ++i) {
      const HexHandle now = mesh_.add_hex(rebuilt_corners[i], rebuilt_quads[i], labels[i]);
      change_.created_hexes.push_back(now);
      change_.replaced_hexes.emplace_back(plan_.rebuilt[i], now);
    }
    for (const PillowHex& p : pillows)
      change_.created_hexes.push_back(
          mesh_.add_hex(p.corners, ops_detail::quads_of_hex(t_, p.quads, p.corners), p.label));
    // The faces the rebuilt hexes left, then the edges nothing uses any more.
    std::vector<EdgeHandle> freed_edges;
    std::unordered_set<std::uint32_t> listed;
    for (const auto& [old, now] : change_.replaced_quads) {
      for (EdgeHandle e : t_.quad_edges(old))
        if (listed.insert(e.index()).second) freed_edges.push_back(e);
      mesh_.delete_quad(old);
      change_.deleted_quads.push_back(old);
    }
    for (EdgeHandle e : freed_edges)
      if (t_.quads_at_edge(e).empty()) {
        mesh_.delete_edge(e);
        change_.deleted_edges.push_back(e);
      }
    return std::move(change_);
  }

 private:
  // The vertex hex h of the set uses instead of v: v's copy for h's group, or v itself.
  VertexHandle copy_of(HexHandle h, VertexHandle v) const {
    const auto found = plan_.copy_at.find(pair_key(h.index(), v.index()));
    return found == plan_.copy_at.end() ? v : plan_.copies[found->second].created;
  }

  std::array<VertexHandle, 8> mapped_corners(HexHandle h) const {
    std::array<VertexHandle, 8> corners;
    for (int c = 0; c < 8; ++c) corners[c] = copy_of(h, t_.hex_vertices(h)[c]);
    return corners;
  }

  // Edge e with the copies that h's group uses for its ends: e itself when neither end is copied. Made once
  // per edge and pair of ends (the kernel may hold two edges on one pair of vertices).
  EdgeHandle mapped_edge(HexHandle h, EdgeHandle e) {
    const auto ends = t_.edge_vertices(e);
    const VertexHandle a = copy_of(h, ends[0]);
    const VertexHandle b = copy_of(h, ends[1]);
    if (a == ends[0] && b == ends[1]) return e;
    const std::array<std::uint32_t, 3> key{e.index(), a.index(), b.index()};
    if (const auto found = edges_.find(key); found != edges_.end()) return found->second;
    const EdgeHandle made = ops_detail::add_edge_recorded(mesh_, change_, a, b);
    edges_[key] = made;
    return made;
  }

  // The edge from a surface vertex to its copy, along the new sheet (a copy belongs to one vertex).
  EdgeHandle sheet_edge(VertexHandle v, VertexHandle copy) {
    if (const auto found = sheet_edges_.find(copy.index()); found != sheet_edges_.end()) return found->second;
    const EdgeHandle made = ops_detail::add_edge_recorded(mesh_, change_, v, copy);
    sheet_edges_[copy.index()] = made;
    return made;
  }

  // Quad q of h with h's copies for its corners, made once for the (one or two) hexes of the set on it.
  QuadHandle mapped_quad(HexHandle h, QuadHandle q, int label = 0) {
    if (const auto found = quads_.find(q.index()); found != quads_.end()) return found->second;
    std::array<VertexHandle, 4> cycle = t_.quad_vertices(q);
    for (VertexHandle& v : cycle) v = copy_of(h, v);
    std::array<EdgeHandle, 4> sides;
    for (int i = 0; i < 4; ++i) sides[i] = mapped_edge(h, t_.quad_edges(q)[i]);
    const QuadHandle made = add_quad(cycle, sides, label);
    quads_[q.index()] = made;
    return made;
  }

  // The face of h's successor where h has quad q: F's copy, q rebuilt on copies, or q itself.
  QuadHandle rebuilt_face(HexHandle h, QuadHandle q) {
    if (plan_.on_surface.contains(q.index())) return mapped_quad(h, q);
    const auto corners = t_.quad_vertices(q);
    if (std::none_of(corners.begin(), corners.end(), [&](VertexHandle v) { return copy_of(h, v) != v; })) return q;
    const bool made_before = quads_.contains(q.index());
    const QuadHandle made = mapped_quad(h, q, mesh_.quad_label(q));
    if (!made_before) {
      change_.replaced_quads.emplace_back(q, made);
      mesh_.record_quad_successor(q, made);
    }
    return made;
  }

  // The side of the pillow hex on quad f (of h) along f's edge e: (a, b, b', a'), shared with the pillow hex
  // at the other end of h's fan of hexes of the set around e, or on the mesh boundary, where it takes the
  // label of the boundary face ending the fan.
  QuadHandle side_quad(HexHandle h, QuadHandle f, EdgeHandle e) {
    const auto ends = t_.edge_vertices(e);
    const VertexHandle a = ends[0];
    const VertexHandle b = ends[1];
    const VertexHandle a_copy = copy_of(h, a);
    const VertexHandle b_copy = copy_of(h, b);
    const std::uint64_t key = pair_key(e.index(), a_copy.index());
    if (const auto found = sides_.find(key); found != sides_.end()) return found->second;
    const std::array<EdgeHandle, 4> sides{e, sheet_edge(b, b_copy), mapped_edge(h, e), sheet_edge(a, a_copy)};
    const QuadHandle made = add_quad({a, b, b_copy, a_copy}, sides, fan_end_label(h, f, e));
    sides_[key] = made;
    return made;
  }

  // The label of the boundary face (not in F) that ends h's fan around e starting at f; 0 when the fan ends
  // in F.
  int fan_end_label(HexHandle h, QuadHandle f, EdgeHandle e) const {
    HexHandle hex = h;
    QuadHandle quad = f;
    for (std::size_t step = 0; step <= t_.edge_valence(e); ++step) {
      const QuadHandle next = t_.other_quad_at_edge(hex, quad, e);
      if (plan_.on_surface.contains(next.index())) return 0;
      if (t_.is_boundary(next)) return mesh_.quad_label(next);
      hex = t_.other_hex(next, hex);
      quad = next;
    }
    return 0;
  }

  QuadHandle add_quad(const std::array<VertexHandle, 4>& cycle, const std::array<EdgeHandle, 4>& sides, int label) {
    const QuadHandle q = mesh_.add_quad(cycle, sides, label);
    change_.created_quads.push_back(q);
    return q;
  }

  HexMesh& mesh_;
  const HexTopology& t_;
  PillowPlan& plan_;
  TopologyChange change_;
  std::map<std::array<std::uint32_t, 3>, EdgeHandle> edges_;  // a mapped edge, by (old edge, its new ends)
  std::unordered_map<std::uint32_t, EdgeHandle> sheet_edges_;  // by the copy it ends at
  std::unordered_map<std::uint32_t, QuadHandle> quads_;   // a mapped quad, by the quad it copies
  std::unordered_map<std::uint64_t, QuadHandle> sides_;   // by (edge of F, copy of its first end)
};

}  // namespace

void check_pillow(const HexMesh& mesh, std::span<const HexHandle> hexes, PillowSurface surface) {
  (void)pillow_plan(mesh, hexes, surface);
}

TopologyChange pillow(HexMesh& mesh, std::span<const HexHandle> hexes, PillowSurface surface) {
  return all_or_nothing(mesh, [&] {
    PillowPlan plan = pillow_plan(mesh, hexes, surface);
    return PillowBuild(mesh, plan).run();
  });
}

}  // namespace hexdual
