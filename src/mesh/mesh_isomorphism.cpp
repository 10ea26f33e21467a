#include "hexdual/mesh/mesh_isomorphism.h"

#include <fmt/format.h>

#include <algorithm>
#include <limits>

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

namespace {

// Pairs the boundary vertices as pair_boundary_vertices documents; on failure `problem` says why.
std::optional<std::vector<std::pair<VertexHandle, VertexHandle>>> pair_or_explain(const HexMesh& a, const HexMesh& b,
                                                                                  double tolerance,
                                                                                  std::string* problem,
                                                                                  const std::string& a_name,
                                                                                  const std::string& b_name) {
  const std::vector<VertexHandle> from = boundary_vertices(a.topology());
  std::vector<VertexHandle> to = boundary_vertices(b.topology());
  const auto fail = [&](std::string why) {
    if (problem != nullptr) *problem = std::move(why);
    return std::nullopt;
  };
  if (from.size() != to.size())
    return fail(fmt::format("{} has {} boundary vertices, {} has {}", a_name, from.size(), b_name, to.size()));
  // b's boundary vertices sorted by x: the partners of a point lie in a window of width 2 * tolerance.
  std::sort(to.begin(), to.end(), [&](VertexHandle x, VertexHandle y) { return b.position(x).x() < b.position(y).x(); });
  std::vector<std::uint32_t> taken_by(b.topology().vertex_capacity(), std::numeric_limits<std::uint32_t>::max());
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
    const auto where = [&] {  // only on failure: this loop runs over every boundary vertex
      return fmt::format("boundary vertex {} of {}, at ({:g}, {:g}, {:g}),", v.index(), a_name, p.x() + 0.0,
                         p.y() + 0.0, p.z() + 0.0);
    };
    const std::uint32_t other = partners == 1 ? taken_by[partner.index()] : 0;
    if (partners == 0)
      return fail(fmt::format("{} has no boundary vertex of {} within {:g}", where(), b_name, tolerance));
    if (partners > 1)
      return fail(fmt::format("{} has {} boundary vertices of {} within {:g} (a smaller tolerance?)", where(),
                              partners, b_name, tolerance));
    if (other != std::numeric_limits<std::uint32_t>::max())
      return fail(fmt::format("{} and boundary vertex {} of {} are both at boundary vertex {} of {}", where(), other,
                              a_name, partner.index(), b_name));
    taken_by[partner.index()] = v.index();
    pairs.emplace_back(v, partner);
  }
  return pairs;
}

}  // namespace

std::optional<std::vector<std::pair<VertexHandle, VertexHandle>>> pair_boundary_vertices(const HexMesh& a, const HexMesh& b,
                                                                                         double tolerance) {
  return pair_or_explain(a, b, tolerance, nullptr, "", "");
}

std::string boundary_pairing_problem(const HexMesh& a, const HexMesh& b, double tolerance, const std::string& a_name,
                                     const std::string& b_name) {
  std::string problem;
  (void)pair_or_explain(a, b, tolerance, &problem, a_name, b_name);
  return problem;
}

std::optional<IsomorphismMap> find_isomorphism_fixing_boundary(const HexMesh& a, const HexMesh& b, double tolerance,
                                                               IsomorphismOptions options) {
  const auto pairs = pair_boundary_vertices(a, b, tolerance);
  if (!pairs) return std::nullopt;
  options.fixed_vertices.insert(options.fixed_vertices.end(), pairs->begin(), pairs->end());
  return find_isomorphism(a.topology(), b.topology(), options);
}

}  // namespace hexdual
