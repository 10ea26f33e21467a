#include "hexdual/validate/mesh_statistics.h"

#include <algorithm>
#include <cstdint>
#include <vector>

#include "union_find.h"

namespace hexdual {

namespace {

using validation::UnionFind;

std::size_t count_boundary_quads(const HexTopology& t) {
  std::size_t count = 0;
  for (QuadHandle q : t.quads()) count += t.is_boundary(q);
  return count;
}

std::size_t count_interior_vertices(const HexTopology& t) {
  std::vector<std::uint8_t> on_boundary(t.vertex_capacity(), 0);
  for (QuadHandle q : t.quads())
    if (t.is_boundary(q))
      for (VertexHandle v : t.quad_vertices(q)) on_boundary[v.index()] = 1;
  std::size_t count = 0;
  for (VertexHandle v : t.vertices()) count += !on_boundary[v.index()];
  return count;
}

std::size_t count_hex_components(const HexTopology& t) {
  UnionFind sets(t.hex_capacity());
  for (QuadHandle q : t.quads()) {
    const auto hexes = t.quad_hexes(q);
    if (hexes[0].is_valid() && hexes[1].is_valid()) sets.unite(hexes[0].index(), hexes[1].index());
  }
  std::size_t count = 0;
  for (HexHandle h : t.hexes()) count += sets.find(h.index()) == h.index();
  return count;
}

void count_entities_off_hexes(const HexTopology& t, MeshStatistics& s) {
  std::vector<std::uint8_t> vertex_on_hex(t.vertex_capacity(), 0);
  std::vector<std::uint8_t> edge_on_hex(t.edge_capacity(), 0);
  for (HexHandle h : t.hexes())
    for (VertexHandle v : t.hex_vertices(h)) vertex_on_hex[v.index()] = 1;
  for (QuadHandle q : t.quads()) {
    if (t.num_quad_hexes(q) == 0) {
      ++s.num_quads_off_hexes;
      continue;
    }
    for (EdgeHandle e : t.quad_edges(q)) edge_on_hex[e.index()] = 1;
  }
  for (VertexHandle v : t.vertices()) s.num_vertices_off_hexes += !vertex_on_hex[v.index()];
  for (EdgeHandle e : t.edges()) s.num_edges_off_hexes += !edge_on_hex[e.index()];
}

/// Component number of each boundary quad (quads joined through shared edges), numbered in the order of
/// their smallest quad; -1 for other quads. Returns the number of components.
std::uint32_t number_boundary_components(const HexTopology& t, std::vector<std::int64_t>& component_of) {
  std::vector<std::uint64_t> edge_quad;  // (edge << 32) | quad
  for (QuadHandle q : t.quads())
    if (t.is_boundary(q))
      for (EdgeHandle e : t.quad_edges(q)) edge_quad.push_back((std::uint64_t{e.index()} << 32) | q.index());
  std::ranges::sort(edge_quad);
  UnionFind sets(t.quad_capacity());
  for (std::size_t i = 1; i < edge_quad.size(); ++i)
    if (edge_quad[i] >> 32 == edge_quad[i - 1] >> 32)
      sets.unite(static_cast<std::uint32_t>(edge_quad[i]), static_cast<std::uint32_t>(edge_quad[i - 1]));
  component_of.assign(t.quad_capacity(), -1);
  std::vector<std::int64_t> component_of_root(t.quad_capacity(), -1);
  std::uint32_t count = 0;
  for (QuadHandle q : t.quads()) {
    if (!t.is_boundary(q)) continue;
    std::int64_t& id = component_of_root[sets.find(q.index())];
    if (id < 0) id = count++;
    component_of[q.index()] = id;
  }
  return count;
}

/// Number of distinct entities per component, from (component, entity) pairs.
std::vector<std::size_t> distinct_per_component(std::vector<std::uint64_t>& pairs, std::uint32_t components) {
  std::ranges::sort(pairs);
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  std::vector<std::size_t> counts(components, 0);
  for (std::uint64_t p : pairs) ++counts[p >> 32];
  return counts;
}

std::vector<BoundaryComponentStatistics> boundary_components(const HexTopology& t) {
  std::vector<std::int64_t> component_of;
  const std::uint32_t count = number_boundary_components(t, component_of);
  std::vector<BoundaryComponentStatistics> result(count);
  std::vector<std::uint64_t> vertex_pairs;
  std::vector<std::uint64_t> edge_pairs;
  for (QuadHandle q : t.quads()) {
    if (component_of[q.index()] < 0) continue;
    const std::uint64_t c = static_cast<std::uint64_t>(component_of[q.index()]);
    ++result[c].num_quads;
    for (VertexHandle v : t.quad_vertices(q)) vertex_pairs.push_back((c << 32) | v.index());
    for (EdgeHandle e : t.quad_edges(q)) edge_pairs.push_back((c << 32) | e.index());
  }
  const std::vector<std::size_t> vertices = distinct_per_component(vertex_pairs, count);
  const std::vector<std::size_t> edges = distinct_per_component(edge_pairs, count);
  for (std::uint32_t c = 0; c < count; ++c) {
    result[c].num_vertices = vertices[c];
    result[c].num_edges = edges[c];
    result[c].euler_characteristic = static_cast<long long>(vertices[c]) - static_cast<long long>(edges[c]) +
                                     static_cast<long long>(result[c].num_quads);
  }
  return result;
}

}  // namespace

MeshStatistics compute_entity_counts(const HexMesh& mesh) {
  const HexTopology& t = mesh.topology();
  MeshStatistics s;
  s.num_vertices = t.num_vertices();
  s.num_edges = t.num_edges();
  s.num_quads = t.num_quads();
  s.num_hexes = t.num_hexes();
  s.euler_characteristic = static_cast<long long>(s.num_vertices) - static_cast<long long>(s.num_edges) +
                           static_cast<long long>(s.num_quads) - static_cast<long long>(s.num_hexes);
  s.hex_parity = s.num_hexes % 2 == 0 ? "even" : "odd";
  return s;
}

MeshStatistics compute_mesh_statistics(const HexMesh& mesh, bool with_quality) {
  const HexTopology& t = mesh.topology();
  MeshStatistics s = compute_entity_counts(mesh);
  s.num_boundary_quads = count_boundary_quads(t);
  s.num_interior_vertices = count_interior_vertices(t);
  s.num_components = count_hex_components(t);
  count_entities_off_hexes(t, s);
  s.boundary_components = boundary_components(t);
  if (with_quality) s.quality = summarize_scaled_jacobian(mesh);
  return s;
}

}  // namespace hexdual
