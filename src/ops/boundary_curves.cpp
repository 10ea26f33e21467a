#include "boundary_curves.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numbers>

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

}  // namespace

BoundaryCurves::BoundaryCurves(const HexMesh& mesh, double feature_angle_degrees)
    : mesh_(mesh), cos_feature_(std::cos(feature_angle_degrees * std::numbers::pi / 180.0)) {
  const HexTopology& t = mesh.topology();
  on_boundary_.assign(t.edge_capacity(), 0);
  crease_.assign(t.edge_capacity(), 0);
  for (EdgeHandle e : t.edges()) {
    const std::vector<QuadHandle> quads = boundary_quads_at(t, e);
    if (quads.empty()) continue;
    on_boundary_[e.index()] = 1;
    if (quads.size() != 2) {
      crease_[e.index()] = 1;
      continue;
    }
    const Vec3 a = outward_normal(quads[0]);
    const Vec3 b = outward_normal(quads[1]);
    const double norms = a.norm() * b.norm();
    crease_[e.index()] = norms == 0.0 || a.dot(b) < cos_feature_ * norms ? 1 : 0;
  }
}

Vec3 BoundaryCurves::outward_normal(QuadHandle q) const {
  const HexTopology& t = mesh_.topology();
  const HexHandle h = t.quad_hexes(q)[0];
  const auto faces = t.hex_quads(h);
  const int f = static_cast<int>(std::find(faces.begin(), faces.end(), q) - faces.begin());
  const std::array<VertexHandle, 4> c = hex_face_vertices(t, h, f);  // outward by the right-hand rule
  return 0.5 * (mesh_.position(c[2]) - mesh_.position(c[0])).cross(mesh_.position(c[3]) - mesh_.position(c[1]));
}

bool BoundaryCurves::is_crease(EdgeHandle e) const { return crease_[e.index()] != 0; }

Vec3 BoundaryCurves::surface_normal(EdgeHandle e, VertexHandle at) const {
  const HexTopology& t = mesh_.topology();
  std::vector<QuadHandle> group = boundary_quads_at(t, e);
  for (std::size_t i = 0; i < group.size(); ++i) {
    const auto sides = t.quad_edges(group[i]);
    for (EdgeHandle side : sides) {
      const auto ends = t.edge_vertices(side);
      if ((ends[0] != at && ends[1] != at) || is_crease(side)) continue;
      for (QuadHandle next : boundary_quads_at(t, side))
        if (std::find(group.begin(), group.end(), next) == group.end()) group.push_back(next);
    }
  }
  Vec3 sum = Vec3::Zero();
  for (QuadHandle q : group) sum += outward_normal(q);
  return sum;
}

Vec3 BoundaryCurves::tangent(EdgeHandle e, int end) const {
  const HexTopology& t = mesh_.topology();
  const VertexHandle at = t.edge_vertices(e)[end];
  const VertexHandle far = t.edge_vertices(e)[1 - end];
  const Vec3 chord = mesh_.position(far) - mesh_.position(at);
  if (!is_crease(e)) {
    const Vec3 n = surface_normal(e, at);
    if (n.squaredNorm() == 0.0) return chord;
    const Vec3 unit = n.normalized();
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
  const Vec3 along = mesh_.position(far) - mesh_.position(other_end(t, continuation, at));
  if (along.squaredNorm() == 0.0) return chord;
  return along.normalized() * chord.norm();
}

Vec3 BoundaryCurves::point(EdgeHandle e, double s) const {
  const HexTopology& t = mesh_.topology();
  const auto ends = t.edge_vertices(e);
  const Vec3 p0 = mesh_.position(ends[0]);
  const Vec3 p1 = mesh_.position(ends[1]);
  if (!on_boundary_[e.index()]) return p0 + (p1 - p0) * s;
  // The cubic Bezier p0, p0 + t0 / 3, p1 + t1 / 3, p1 (t1 points from p1 into the edge).
  const Vec3 b1 = p0 + tangent(e, 0) / 3.0;
  const Vec3 b2 = p1 + tangent(e, 1) / 3.0;
  const double r = 1.0 - s;
  return r * r * r * p0 + 3.0 * r * r * s * b1 + 3.0 * r * s * s * b2 + s * s * s * p1;
}

}  // namespace hexdual
