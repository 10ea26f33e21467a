#include "hexdual/search/boundary_labels.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace hexdual {

std::vector<std::uint8_t> boundary_vertex_flags(const HexTopology& topology) {
  std::vector<std::uint8_t> flags(topology.vertex_capacity(), 0);
  for (QuadHandle q : topology.quads())
    if (topology.is_boundary(q))
      for (VertexHandle v : topology.quad_vertices(q)) flags[v.index()] = 1;
  return flags;
}

BoundaryLabelling::BoundaryLabelling(const HexMesh& reference, double tolerance) : tolerance_(tolerance) {
  const std::vector<std::uint8_t> flags = boundary_vertex_flags(reference.topology());
  std::uint32_t next = 1;
  for (VertexHandle v : reference.topology().vertices())
    if (flags[v.index()]) positions_.emplace_back(reference.position(v), next++);
  std::sort(positions_.begin(), positions_.end(), [](const auto& a, const auto& b) { return a.first.x() < b.first.x(); });
}

std::uint32_t BoundaryLabelling::label_at(const Vec3& p) const {
  auto it = std::lower_bound(positions_.begin(), positions_.end(), p.x() - tolerance_,
                             [](const auto& entry, double x) { return entry.first.x() < x; });
  std::uint32_t found = 0;
  for (; it != positions_.end() && it->first.x() <= p.x() + tolerance_; ++it)
    if ((it->first - p).norm() <= tolerance_) {
      if (found != 0) return 0;
      found = it->second;
    }
  return found;
}

std::vector<std::uint32_t> BoundaryLabelling::labels(const HexMesh& mesh) const {
  const HexTopology& t = mesh.topology();
  const std::vector<std::uint8_t> flags = boundary_vertex_flags(t);
  std::vector<std::uint32_t> labels(t.vertex_capacity(), 0);
  std::vector<std::uint8_t> used(positions_.size() + 1, 0);
  std::size_t count = 0;
  for (VertexHandle v : t.vertices()) {
    if (!flags[v.index()]) continue;
    const std::uint32_t label = label_at(mesh.position(v));
    if (label == 0 || used[label])
      throw std::invalid_argument("boundary labels: boundary vertex " + std::to_string(v.index()) +
                                  (label == 0 ? " is at no single reference boundary position"
                                              : " shares its reference boundary position with another vertex"));
    used[label] = 1;
    labels[v.index()] = label;
    ++count;
  }
  if (count != positions_.size())
    throw std::invalid_argument("boundary labels: the mesh has " + std::to_string(count) +
                                " boundary vertices, the reference " + std::to_string(positions_.size()));
  return labels;
}

}  // namespace hexdual
