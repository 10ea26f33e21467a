#include "boundary_curves.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "hexdual/ops/operation_error.h"

namespace hexdual {

namespace {

// The boundary quads that have e as a side.
std::vector<QuadHandle> boundary_quads_at(const HexTopology& t, EdgeHandle e) {
  std::vector<QuadHandle> quads;
  for (QuadHandle q : t.quads_at_edge(e))
    if (t.is_boundary(q)) quads.push_back(q);
  return quads;
}

VertexHandle other_end(const HexTopology& t, EdgeHandle e, VertexHandle v) {
  const auto ends = t.edge_vertices(e);
  return ends[0] == v ? ends[1] : ends[0];
}

std::uint64_t key(QuadHandle q, VertexHandle v) { return (std::uint64_t{q.index()} << 32) | v.index(); }

}  // namespace

void check_feature_angle(const char* operation, double degrees) {
  if (!(degrees > 0.0 && degrees < 180.0))
    throw OperationError(operation, "feature-angle-in-range",
                         "the feature angle must be between 0 and 180 degrees, not " + std::to_string(degrees));
}

BoundaryCurves::BoundaryCurves(const HexMesh& mesh, double feature_angle_degrees)
    : mesh_(mesh), cos_feature_(std::cos(feature_angle_degrees * std::numbers::pi / 180.0)) {
  const HexTopology& t = mesh.topology();
  on_boundary_.assign(t.edge_capacity(), 0);
  crease_.assign(t.edge_capacity(), 0);
  std::vector<char> boundary_vertex(t.vertex_capacity(), 0);
  for (EdgeHandle e : t.edges()) {
    const std::vector<QuadHandle> quads = boundary_quads_at(t, e);
    if (quads.empty()) continue;
    on_boundary_[e.index()] = 1;
    for (VertexHandle v : t.edge_vertices(e)) boundary_vertex[v.index()] = 1;
    if (quads.size() != 2) {
      crease_[e.index()] = 1;
      continue;
    }
    const Vec3 a = outward_normal(quads[0]);
    const Vec3 b = outward_normal(quads[1]);
    const double norms = a.norm() * b.norm();
    crease_[e.index()] = norms == 0.0 || a.dot(b) < cos_feature_ * norms ? 1 : 0;
  }
  for (VertexHandle v : t.vertices())
    if (boundary_vertex[v.index()]) sum_normals_at(v);
}

// The boundary quads at v, joined across the smooth edges at v (a union-find over a few quads), and each
// group's normals summed.
void BoundaryCurves::sum_normals_at(VertexHandle v) {
  const HexTopology& t = mesh_.topology();
  std::vector<QuadHandle> quads;
  for (EdgeHandle e : t.edges_at_vertex(v))
    if (on_boundary_[e.index()])
      for (QuadHandle q : boundary_quads_at(t, e)) quads.push_back(q);
  std::sort(quads.begin(), quads.end());
  quads.erase(std::unique(quads.begin(), quads.end()), quads.end());
  std::vector<std::size_t> parent(quads.size());
  for (std::size_t i = 0; i < parent.size(); ++i) parent[i] = i;
  const auto root = [&](std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  const auto index = [&](QuadHandle q) { return static_cast<std::size_t>(std::lower_bound(quads.begin(), quads.end(), q) - quads.begin()); };
  for (EdgeHandle e : t.edges_at_vertex(v)) {
    if (!on_boundary_[e.index()] || is_crease(e)) continue;
    const std::vector<QuadHandle> pair = boundary_quads_at(t, e);  // two: a smooth edge
    parent[root(index(pair[0]))] = root(index(pair[1]));
  }
  std::vector<Vec3> sum(quads.size(), Vec3::Zero());
  for (std::size_t i = 0; i < quads.size(); ++i) sum[root(i)] += outward_normal(quads[i]);
  for (std::size_t i = 0; i < quads.size(); ++i) side_normal_[key(quads[i], v)] = sum[root(i)];
}

Vec3 BoundaryCurves::outward_normal(QuadHandle q) const {
  const HexTopology& t = mesh_.topology();
  const HexHandle h = t.quad_hexes(q)[0];
  const auto faces = t.hex_quads(h);
  const int f = static_cast<int>(std::find(faces.begin(), faces.end(), q) - faces.begin());
  const std::array<VertexHandle, 4> c = hex_face_vertices(t, h, f);  // outward by the right-hand rule
  return 0.5 * (mesh_.position(c[2]) - mesh_.position(c[0])).cross(mesh_.position(c[3]) - mesh_.position(c[1]));
}

Vec3 BoundaryCurves::tangent(EdgeHandle e, int end) const {
  const HexTopology& t = mesh_.topology();
  const VertexHandle at = t.edge_vertices(e)[end];
  const VertexHandle far = t.edge_vertices(e)[1 - end];
  const Vec3 chord = mesh_.position(far) - mesh_.position(at);
  if (!is_crease(e)) {
    const auto found = side_normal_.find(key(boundary_quads_at(t, e).front(), at));
    if (found == side_normal_.end() || found->second.squaredNorm() == 0.0) return chord;
    const Vec3 unit = found->second.normalized();
    return chord - chord.dot(unit) * unit;
  }
  EdgeHandle continuation;
  int creases = 0;
  for (EdgeHandle other : t.edges_at_vertex(at))
    if (other != e && on_boundary_[other.index()] && is_crease(other)) {
      continuation = other;
      ++creases;
    }
  if (creases != 1) return chord;  // a corner of the creases
  const Vec3 back = mesh_.position(at) - mesh_.position(other_end(t, continuation, at));
  const double norms = back.norm() * chord.norm();
  if (norms == 0.0 || back.dot(chord) < cos_feature_ * norms) return chord;  // a sharp turn: a corner too
  const Vec3 along = mesh_.position(far) - mesh_.position(other_end(t, continuation, at));
  return along.normalized() * chord.norm();
}

std::optional<BoundaryCurves::Cubic> BoundaryCurves::cubic(EdgeHandle e) const {
  if (!on_boundary_[e.index()]) return std::nullopt;
  const auto ends = mesh_.topology().edge_vertices(e);
  const Vec3 p0 = mesh_.position(ends[0]);
  const Vec3 p1 = mesh_.position(ends[1]);
  // t1 points from p1 into the edge.
  return Cubic{{p0, p0 + tangent(e, 0) / 3.0, p1 + tangent(e, 1) / 3.0, p1}};
}

}  // namespace hexdual
