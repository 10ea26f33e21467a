#include "boundary_surface.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <set>

namespace hexdual::smoothing_detail {

namespace {

constexpr double cos_facing = 0.5;         // cos 60 degrees: a quad of the vertex's own side of a crease
constexpr double cos_along = 0.8660254;    // cos 30 degrees: an edge along the crease direction
constexpr double cos_crease = 0.9396926;   // cos 20 degrees: normals further apart make a crease edge

std::array<Vec3, 4> quad_points(const HexMesh& mesh, QuadHandle q) {
  const auto v = mesh.topology().quad_vertices(q);
  return {mesh.position(v[0]), mesh.position(v[1]), mesh.position(v[2]), mesh.position(v[3])};
}

// The unit normal of a quad (up to sign: boundary quads need not be ordered outward), if it has area.
std::optional<Vec3> quad_normal(const std::array<Vec3, 4>& p) {
  const Vec3 n = (p[2] - p[0]).cross(p[3] - p[1]);
  const double length = n.norm();
  if (!(length > 0.0) || !std::isfinite(length)) return std::nullopt;
  return n / length;
}

std::vector<QuadHandle> boundary_quads_at(const HexTopology& t, VertexHandle v) {
  std::vector<QuadHandle> quads;
  for (EdgeHandle e : t.edges_at_vertex(v))
    for (QuadHandle q : t.quads_at_edge(e))
      if (t.is_boundary(q)) quads.push_back(q);
  std::ranges::sort(quads);
  quads.erase(std::unique(quads.begin(), quads.end()), quads.end());
  return quads;
}

// The boundary quads within two rings of v: those at v, and those at their vertices.
std::set<QuadHandle> boundary_quads_near(const HexTopology& t, VertexHandle v) {
  std::set<QuadHandle> near;
  for (QuadHandle q : boundary_quads_at(t, v)) {
    near.insert(q);
    for (VertexHandle w : t.quad_vertices(q))
      for (QuadHandle r : boundary_quads_at(t, w)) near.insert(r);
  }
  return near;
}

// Whether boundary edge e is a crease: its two boundary quads' normals are more than 20 degrees apart.
bool is_crease(const HexMesh& mesh, EdgeHandle e) {
  std::vector<Vec3> normals;
  for (QuadHandle q : mesh.topology().quads_at_edge(e))
    if (mesh.topology().is_boundary(q))
      if (const auto n = quad_normal(quad_points(mesh, q))) normals.push_back(*n);
  return normals.size() == 2 && std::abs(normals[0].dot(normals[1])) < cos_crease;
}

Vec3 nearest_on_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double length2 = ab.squaredNorm();
  if (!(length2 > 0.0)) return a;
  return a + std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) * ab;
}

// The point of triangle abc nearest to p, by the regions of the triangle's plane (Ericson, Real-Time
// Collision Detection, 5.1.5).
Vec3 nearest_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return a + (d1 / (d1 - d3)) * ab;
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const double denominator = va + vb + vc;
  if (!(std::abs(denominator) > 0.0)) return nearest_on_segment(p, a, b);  // a degenerate triangle
  return a + (vb / denominator) * ab + (vc / denominator) * ac;
}

}  // namespace

BoundarySurface::BoundarySurface(const HexMesh& mesh, const SmoothingRegion& region) {
  const HexTopology& t = mesh.topology();
  patches_.resize(region.sliding_vertices.size());
  for (std::size_t i = 0; i < region.sliding_vertices.size(); ++i) {
    const SlidingVertex& s = region.sliding_vertices[i];
    Patch& patch = patches_[i];
    const std::set<QuadHandle> near = boundary_quads_near(t, s.vertex);
    if (s.directions.size() == 2) {
      const Vec3 normal = s.directions[0].cross(s.directions[1]).normalized();
      for (QuadHandle q : near) {
        const std::array<Vec3, 4> p = quad_points(mesh, q);
        const auto n = quad_normal(p);
        if (!n || std::abs(n->dot(normal)) < cos_facing) continue;
        const Vec3 centre = (p[0] + p[1] + p[2] + p[3]) / 4.0;
        for (int k = 0; k < 4; ++k) patch.triangles.push_back({p[k], p[(k + 1) % 4], centre});
      }
    } else if (s.directions.size() == 1) {
      // The crease edges along its direction, and of those only the ones joined to the vertex by a path of
      // them: its own crease, not a parallel one nearby.
      std::set<EdgeHandle> along;
      for (QuadHandle q : near)
        for (EdgeHandle e : t.quad_edges(q)) {
          const auto ends = t.edge_vertices(e);
          const Vec3 a = mesh.position(ends[0]), b = mesh.position(ends[1]);
          const double length = (b - a).norm();
          if (length > 0.0 && std::abs((b - a).dot(s.directions[0])) >= cos_along * length && is_crease(mesh, e))
            along.insert(e);
        }
      std::set<VertexHandle> reached{s.vertex};
      std::set<EdgeHandle> own;
      for (int step = 0; step < 3; ++step)
        for (EdgeHandle e : along) {
          const auto ends = t.edge_vertices(e);
          if (own.contains(e) || (!reached.contains(ends[0]) && !reached.contains(ends[1]))) continue;
          own.insert(e);
          reached.insert(ends[0]);
          reached.insert(ends[1]);
        }
      for (EdgeHandle e : own) {
        const auto ends = t.edge_vertices(e);
        patch.segments.push_back({mesh.position(ends[0]), mesh.position(ends[1])});
      }
    }
  }
}

Vec3 BoundarySurface::project(std::size_t i, const Vec3& p) const {
  const Patch& patch = patches_[i];
  Vec3 nearest = p;
  double best = std::numeric_limits<double>::infinity();
  const auto consider = [&](const Vec3& q) {
    const double d = (q - p).squaredNorm();
    if (d < best) {
      best = d;
      nearest = q;
    }
  };
  for (const auto& tri : patch.triangles) consider(nearest_on_triangle(p, tri[0], tri[1], tri[2]));
  for (const auto& seg : patch.segments) consider(nearest_on_segment(p, seg[0], seg[1]));
  return nearest;
}

}  // namespace hexdual::smoothing_detail
