#include "hexdual/mesh/mesh_isomorphism.h"

#include <algorithm>

namespace hexdual {
namespace {

std::vector<VertexHandle> boundary_vertices(const HexTopology& t) {
  std::vector<std::uint8_t> on_boundary(t.vertex_capacity(), 0);
  for (QuadHandle q : t.quads())
    if (t.is_boundary(q))
      for (VertexHandle v : t.quad_vertices(q)) on_boundary[v.index()] = 1;
  std::vector<VertexHandle> out;
  for (VertexHandle v : t.vertices())
    if (on_boundary[v.index()]) out.push_back(v);
  return out;
}

}  // namespace

std::optional<std::vector<std::pair<VertexHandle, VertexHandle>>> pair_boundary_vertices(const HexMesh& a, const HexMesh& b,
                                                                                         double tolerance) {
  const std::vector<VertexHandle> from = boundary_vertices(a.topology());
  std::vector<VertexHandle> to = boundary_vertices(b.topology());
  if (from.size() != to.size()) return std::nullopt;
  // b's boundary vertices sorted by x: the partners of a point lie in a window of width 2 * tolerance.
  std::sort(to.begin(), to.end(), [&](VertexHandle x, VertexHandle y) { return b.position(x).x() < b.position(y).x(); });
  std::vector<std::uint8_t> used(b.topology().vertex_capacity(), 0);
  std::vector<std::pair<VertexHandle, VertexHandle>> pairs;
  pairs.reserve(from.size());
  for (VertexHandle v : from) {
    const Vec3& p = a.position(v);
    auto it = std::lower_bound(to.begin(), to.end(), p.x() - tolerance,
                               [&](VertexHandle w, double x) { return b.position(w).x() < x; });
    VertexHandle partner;
    int partners = 0;
    for (; it != to.end() && b.position(*it).x() <= p.x() + tolerance; ++it)
      if ((b.position(*it) - p).norm() <= tolerance) {
        partner = *it;
        ++partners;
      }
    if (partners != 1 || used[partner.index()]) return std::nullopt;
    used[partner.index()] = 1;
    pairs.emplace_back(v, partner);
  }
  return pairs;
}

std::optional<IsomorphismMap> find_isomorphism_fixing_boundary(const HexMesh& a, const HexMesh& b, double tolerance,
                                                               IsomorphismOptions options) {
  const auto pairs = pair_boundary_vertices(a, b, tolerance);
  if (!pairs) return std::nullopt;
  options.fixed_vertices.insert(options.fixed_vertices.end(), pairs->begin(), pairs->end());
  return find_isomorphism(a.topology(), b.topology(), options);
}

}  // namespace hexdual
