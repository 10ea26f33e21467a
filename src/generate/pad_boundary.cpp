#include "hexdual/generate/pad_boundary.h"

#include <Eigen/Geometry>
#include <stdexcept>
#include <unordered_map>

#include "hexdual/mesh/build_hex_mesh.h"

namespace hexdual {

HexMesh pad_boundary(const HexMesh& mesh, double thickness) {
  if (!(thickness > 0.0)) throw std::invalid_argument("pad_boundary: the thickness must be > 0");
  const HexTopology& t = mesh.topology();
  HexMeshSource source;
  std::unordered_map<VertexHandle, std::uint32_t> index;
  for (VertexHandle v : t.vertices()) {
    index[v] = static_cast<std::uint32_t>(source.points.size());
    source.points.push_back(mesh.position(v));
  }
  for (HexHandle h : t.hexes()) {
    std::array<std::uint32_t, 8> corners;
    for (int c = 0; c < 8; ++c) corners[c] = index.at(t.hex_vertices(h)[c]);
    source.hexes.push_back(corners);
  }
  // Outward normals of the boundary quads, summed at their vertices.
  std::unordered_map<VertexHandle, Vec3> normal;
  std::vector<std::array<VertexHandle, 4>> cycles;
  double edge_sum = 0.0;
  std::size_t edge_count = 0;
  for (QuadHandle q : t.quads()) {
    if (!t.is_boundary(q)) continue;
    std::array<VertexHandle, 4> v = t.quad_vertices(q);
    const auto p = [&](int i) { return mesh.position(v[i]); };
    Vec3 n = (p(2) - p(0)).cross(p(3) - p(1));
    if (n.dot(mesh.centroid(q) - mesh.centroid(t.quad_hexes(q)[0])) < 0.0) {
      std::swap(v[1], v[3]);
      n = -n;
    }
    const double length = n.norm();
    for (int i = 0; i < 4; ++i) {
      auto& sum = normal.try_emplace(v[i], Vec3::Zero()).first->second;  // Eigen does not zero by itself
      if (length > 0.0) sum += n / length;
      edge_sum += (p((i + 1) % 4) - p(i)).norm();
      ++edge_count;
    }
    cycles.push_back(v);
  }
  const double offset = thickness * (edge_count > 0 ? edge_sum / static_cast<double>(edge_count) : 1.0);
  std::unordered_map<VertexHandle, std::uint32_t> moved;
  for (const auto& [v, n] : normal) {
    moved[v] = static_cast<std::uint32_t>(source.points.size());
    const double length = n.norm();
    source.points.push_back(mesh.position(v) + (length > 0.0 ? Vec3(n / length * offset) : Vec3::Zero()));
  }
  for (const auto& v : cycles)
    source.hexes.push_back({index.at(v[0]), index.at(v[1]), index.at(v[2]), index.at(v[3]), moved.at(v[0]),
                            moved.at(v[1]), moved.at(v[2]), moved.at(v[3])});
  BuildResult built = build_hex_mesh(source);
  if (built.mesh.topology().num_hexes() != source.hexes.size() || !built.findings.empty())
    throw std::invalid_argument("pad_boundary: the mesh is not a cell complex");
  return std::move(built.mesh);
}

}  // namespace hexdual
