#include "hexdual/ops/atomic_pillow.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <string>

#include "hexdual/ops/all_or_nothing.h"
#include "hexdual/ops/local_build.h"
#include "hexdual/ops/operation_error.h"

namespace hexdual {

namespace {

constexpr const char* ap = "atomic-pillow";
constexpr const char* ap_inverse = "atomic-pillow-inverse";

std::string quad_name(QuadHandle q) { return "quad " + std::to_string(q.index()); }
std::string hex_name(HexHandle h) { return "hex " + std::to_string(h.index()); }

// The lifted, shrunk copies of the bottom cycle u[0..3] of a hex seen from inside (see atomic_pillow.h).
std::array<Vec3, 4> pillow_positions(const HexMesh& mesh, const std::array<VertexHandle, 8>& u) {
  std::array<Vec3, 4> p;
  Vec3 centroid = Vec3::Zero();
  double edge_sum = 0.0;
  for (int i = 0; i < 4; ++i) {
    centroid += mesh.position(u[i]) / 4.0;
    edge_sum += (mesh.position(u[(i + 1) % 4]) - mesh.position(u[i])).norm();
  }
  // The cycle u is seen from inside the first hex, so its right-hand normal points into that hex.
  const Vec3 inward = (mesh.position(u[2]) - mesh.position(u[0])).cross(mesh.position(u[3]) - mesh.position(u[1]));
  const double length = inward.norm();
  const Vec3 lift = length > 0.0 && std::isfinite(length) ? Vec3(-inward / length * (edge_sum / 16.0)) : Vec3::Zero();
  for (int i = 0; i < 4; ++i) p[i] = mesh.position(u[i]) + 0.5 * (centroid - mesh.position(u[i])) + lift;
  return p;
}

}  // namespace

void check_atomic_pillow(const HexMesh& mesh, QuadHandle q) {
  const HexTopology& t = mesh.topology();
  if (!t.is_alive(q)) throw OperationError(ap, "quad-exists", quad_name(q) + " does not exist");
  if (t.num_quad_hexes(q) == 0)
    throw OperationError(ap, "quad-on-a-hex", quad_name(q) + " is a face of no hex");
}

static TopologyChange atomic_pillow_edits(HexMesh& mesh, QuadHandle q) {
  check_atomic_pillow(mesh, q);
  const HexTopology& t = mesh.topology();
  TopologyChange change;
  const auto [first, second] = t.quad_hexes(q);
  const std::array<VertexHandle, 8> u = ops_detail::corners_on_face(t, first, t.local_face(first, q));
  const std::array<Vec3, 4> lifted = pillow_positions(mesh, u);

  std::array<VertexHandle, 4> inner;
  for (int i = 0; i < 4; ++i) {
    inner[i] = mesh.add_vertex(lifted[i]);
    change.created_vertices.push_back(inner[i]);
  }
  const auto quad_edges = t.quad_edges(q);
  std::vector<EdgeHandle> edges(quad_edges.begin(), quad_edges.end());
  for (int i = 0; i < 4; ++i) edges.push_back(ops_detail::add_edge_recorded(mesh, change, u[i], inner[i]));
  for (int i = 0; i < 4; ++i)
    edges.push_back(ops_detail::add_edge_recorded(mesh, change, inner[i], inner[(i + 1) % 4]));

  const QuadHandle q2 = ops_detail::add_quad_on(mesh, change, edges, t.quad_vertices(q));
  const QuadHandle top = ops_detail::add_quad_on(mesh, change, edges, inner);
  std::vector<QuadHandle> shared{top};
  for (int i = 0; i < 4; ++i) {
    const int j = (i + 1) % 4;
    shared.push_back(ops_detail::add_quad_on(mesh, change, edges, {u[i], u[j], inner[j], inner[i]}));
  }
  if (second.is_valid()) {
    mesh.replace_hex_quad(second, t.local_face(second, q), q2);
    change.modified_hexes.push_back(second);
  }
  // P1 lies across q from the first hex, so it sees the bottom cycle reversed; P2 is its mirror on q2.
  const std::array<VertexHandle, 8> p1_corners{u[0], u[3], u[2], u[1], inner[0], inner[3], inner[2], inner[1]};
  const std::array<VertexHandle, 8> p2_corners{u[0], u[1], u[2], u[3], inner[0], inner[1], inner[2], inner[3]};
  std::vector<QuadHandle> p1_quads = shared;
  p1_quads.push_back(q);
  std::vector<QuadHandle> p2_quads = shared;
  p2_quads.push_back(q2);
  // The pillow bulges into the second hex (out of the first): it takes that hex's label (material), or
  // the first hex's on the boundary.
  const int label = mesh.hex_label(second.is_valid() ? second : first);
  change.created_hexes.push_back(mesh.add_hex(p1_corners, ops_detail::quads_of_hex(t, p1_quads, p1_corners), label));
  change.created_hexes.push_back(mesh.add_hex(p2_corners, ops_detail::quads_of_hex(t, p2_quads, p2_corners), label));
  return change;
}

// ---- the inverse ----------------------------------------------------------------------------------------

namespace {

int shared_quads(const HexTopology& t, HexHandle a, HexHandle b) {
  int count = 0;
  for (QuadHandle q : t.hex_quads(a)) count += t.local_face(b, q) >= 0;
  return count;
}

// The pillow `pillow_hex` belongs to, with every precondition of its removal checked.
struct Pillow {
  HexHandle hexes[2];
  QuadHandle outer[2];   // each hex's quad that the other does not have
  QuadHandle top;        // the shared quad opposite the outer ones
  std::vector<QuadHandle> shared;
  std::vector<EdgeHandle> inner_edges;
  std::array<VertexHandle, 4> inner_vertices;
};

HexHandle pillow_partner(const HexTopology& t, HexHandle h) {
  HexHandle partner;
  for (QuadHandle q : t.hex_quads(h)) {
    const HexHandle other = t.other_hex(q, h);
    if (other.is_valid() && other != partner && shared_quads(t, h, other) == 5) {
      if (partner.is_valid())
        throw OperationError(ap_inverse, "one-pillow", hex_name(h) + " shares 5 quads with two hexes");
      partner = other;
    }
  }
  if (!partner.is_valid())
    throw OperationError(ap_inverse, "pillow-hex", hex_name(h) + " shares 5 quads with no other hex");
  return partner;
}

QuadHandle unshared_quad(const HexTopology& t, HexHandle h, HexHandle other) {
  for (QuadHandle q : t.hex_quads(h))
    if (t.local_face(other, q) < 0) return q;
  return QuadHandle();
}

bool same_edge_set(const HexTopology& t, QuadHandle a, QuadHandle b) {
  auto ea = t.quad_edges(a);
  auto eb = t.quad_edges(b);
  std::array<EdgeHandle, 4> sa{ea[0], ea[1], ea[2], ea[3]};
  std::array<EdgeHandle, 4> sb{eb[0], eb[1], eb[2], eb[3]};
  std::sort(sa.begin(), sa.end());
  std::sort(sb.begin(), sb.end());
  return sa == sb;
}

Pillow find_pillow(const HexMesh& mesh, HexHandle h) {
  const HexTopology& t = mesh.topology();
  if (!t.is_alive(h)) throw OperationError(ap_inverse, "hex-exists", hex_name(h) + " does not exist");
  Pillow p;
  p.hexes[0] = h;
  p.hexes[1] = pillow_partner(t, h);
  p.outer[0] = unshared_quad(t, p.hexes[0], p.hexes[1]);
  p.outer[1] = unshared_quad(t, p.hexes[1], p.hexes[0]);
  const std::string which = hex_name(p.hexes[0]) + " and " + hex_name(p.hexes[1]);
  if (!same_cycle(t.quad_vertices(p.outer[0]), t.quad_vertices(p.outer[1])) ||
      !same_edge_set(t, p.outer[0], p.outer[1]))
    throw OperationError(ap_inverse, "outer-quads-coincide",
                         "the unshared quads of " + which + " (" + quad_name(p.outer[0]) + ", " +
                             quad_name(p.outer[1]) + ") do not lie on the same vertices and edges");
  p.top = t.opposite_quad(p.hexes[0], p.outer[0]);
  if (t.opposite_quad(p.hexes[1], p.outer[1]) != p.top)
    throw OperationError(ap_inverse, "common-top", which + " have different quads opposite their outer quads");
  if (t.num_quad_hexes(p.outer[0]) + t.num_quad_hexes(p.outer[1]) < 3)
    throw OperationError(ap_inverse, "pillow-attached", "the pillow " + which + " is attached to no other hex");
  for (QuadHandle q : t.hex_quads(p.hexes[0]))
    if (q != p.outer[0]) p.shared.push_back(q);
  const auto top_vertices = t.quad_vertices(p.top);
  std::copy(top_vertices.begin(), top_vertices.end(), p.inner_vertices.begin());
  for (VertexHandle v : p.inner_vertices) {
    const std::vector<EdgeHandle> at_v = t.edges_at_vertex(v).to_vector();
    if (at_v.size() != 3)
      throw OperationError(ap_inverse, "inner-vertex-private",
                           "vertex " + std::to_string(v.index()) + " of the pillow's inner quad " +
                               quad_name(p.top) + " has " + std::to_string(at_v.size()) + " edges, not 3");
    for (EdgeHandle e : at_v) {
      for (QuadHandle q : t.quads_at_edge(e))
        if (std::find(p.shared.begin(), p.shared.end(), q) == p.shared.end())
          throw OperationError(ap_inverse, "inner-edge-private",
                               "edge " + std::to_string(e.index()) + " of the pillow is also on " + quad_name(q));
      if (std::find(p.inner_edges.begin(), p.inner_edges.end(), e) == p.inner_edges.end()) p.inner_edges.push_back(e);
    }
  }
  return p;
}

}  // namespace

void check_atomic_pillow_inverse(const HexMesh& mesh, HexHandle pillow_hex) { (void)find_pillow(mesh, pillow_hex); }

static TopologyChange atomic_pillow_inverse_edits(HexMesh& mesh, HexHandle pillow_hex) {
  const Pillow p = find_pillow(mesh, pillow_hex);
  const HexTopology& t = mesh.topology();
  TopologyChange change;
  for (HexHandle h : p.hexes) {
    mesh.delete_hex(h);
    change.deleted_hexes.push_back(h);
  }
  for (QuadHandle q : p.shared) {
    mesh.delete_quad(q);
    change.deleted_quads.push_back(q);
  }
  for (EdgeHandle e : p.inner_edges) {
    mesh.delete_edge(e);
    change.deleted_edges.push_back(e);
  }
  for (VertexHandle v : p.inner_vertices) {
    mesh.delete_vertex(v);
    change.deleted_vertices.push_back(v);
  }
  // Keep the outer quad that still has a hex; move the other's hex onto it.
  const bool keep_first = t.num_quad_hexes(p.outer[0]) > 0;
  const QuadHandle keep = keep_first ? p.outer[0] : p.outer[1];
  const QuadHandle drop = keep_first ? p.outer[1] : p.outer[0];
  const HexHandle moved = t.quad_hexes(drop)[0];
  if (moved.is_valid()) {
    mesh.replace_hex_quad(moved, t.local_face(moved, drop), keep);
    change.modified_hexes.push_back(moved);
  }
  mesh.delete_quad(drop);
  change.deleted_quads.push_back(drop);
  return change;
}

TopologyChange atomic_pillow(HexMesh& mesh, QuadHandle q) {
  return all_or_nothing(mesh, [&] { return atomic_pillow_edits(mesh, q); });
}

TopologyChange atomic_pillow_inverse(HexMesh& mesh, HexHandle pillow_hex) {
  return all_or_nothing(mesh, [&] { return atomic_pillow_inverse_edits(mesh, pillow_hex); });
}

}  // namespace hexdual
