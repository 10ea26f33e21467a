// Manifold neighbourhoods. At an edge, the quads form one cycle through the hexes (interior edge) or one fan
// whose two end quads are boundary quads. At a vertex, the hexes form one ball: joined through the interior
// quads at that vertex they are one connected set (otherwise the vertex's dual cell is not simply connected).
#include <algorithm>
#include <array>
#include <span>
#include <string>
#include <vector>

#include "hexdual/topology/hex_reference_element.h"
#include "union_find.h"
#include "validate_checks.h"

namespace hexdual::validation {

namespace {

std::string star_problem(const HexTopology& t, const EdgeStar& star) {
  if (!star.complete) return "its quads do not form one cycle or one fan (several fans meet there)";
  if (star.closed) return {};
  if (!t.is_boundary(star.quads.front()) || !t.is_boundary(star.quads.back()))
    return "its fan of quads does not end in two boundary quads";
  return {};
}

/// The three local faces of the reference hex at each corner.
constexpr std::array<std::array<int, 3>, 8> faces_at_corner() {
  std::array<std::array<int, 3>, 8> result{};
  std::array<int, 8> found{};
  for (int f = 0; f < 6; ++f)
    for (int c : reference_hex::face_corners[f]) result[c][found[c]++] = f;
  return result;
}

int local_corner(const HexTopology& t, HexHandle h, VertexHandle v) {
  const auto corners = t.hex_vertices(h);
  for (int c = 0; c < 8; ++c)
    if (corners[c] == v) return c;
  return -1;
}

/// Position of h in the sorted hexes, or hexes.size() when it is not there.
std::size_t position_in(std::span<const HexHandle> sorted, HexHandle h) {
  const auto it = std::ranges::lower_bound(sorted, h);
  return it != sorted.end() && *it == h ? static_cast<std::size_t>(it - sorted.begin()) : sorted.size();
}

/// The hexes at v joined through the quads at v that two of them share; returns the number of groups.
std::size_t count_hex_groups(const HexTopology& t, VertexHandle v, std::span<const HexHandle> hexes, UnionFind& sets) {
  static constexpr auto corner_faces = faces_at_corner();
  sets.reset(hexes.size());
  for (std::size_t i = 0; i < hexes.size(); ++i) {
    const int corner = local_corner(t, hexes[i], v);
    if (corner < 0) continue;
    for (int face : corner_faces[corner]) {
      const HexHandle across = t.other_hex(t.hex_quads(hexes[i])[face], hexes[i]);
      if (!across.is_valid()) continue;
      const std::size_t j = position_in(hexes, across);
      if (j < hexes.size()) sets.unite(static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j));
    }
  }
  return sets.num_sets();
}

}  // namespace

void check_edge_manifold(const HexTopology& topology, FindingSink& sink) {
  EdgeStar star;
  for (EdgeHandle e : topology.edges()) {
    if (topology.edge_valence(e) == 0) continue;  // dangling: reported elsewhere
    topology.edge_star(e, star);
    const std::string problem = star_problem(topology, star);
    if (problem.empty()) continue;
    sink.report("non-manifold-edge", Severity::error, [&](Finding& f) {
      f.edges = {e};
      f.quads = topology.quads_at_edge(e).to_vector();
      f.message = name(e) + " is not manifold: " + problem;
    });
  }
}

void check_vertex_manifold(const HexTopology& topology, const VertexHexIndex& index, FindingSink& sink) {
  UnionFind sets;
  for (VertexHandle v : topology.vertices()) {
    const std::span<const HexHandle> hexes = index.hexes_at(v);
    if (hexes.size() < 2) continue;
    const std::size_t groups = count_hex_groups(topology, v, hexes, sets);
    if (groups == 1) continue;
    sink.report("non-manifold-vertex", Severity::error, [&](Finding& f) {
      f.vertices = {v};
      f.hexes.assign(hexes.begin(), hexes.end());
      f.message = "the hexes at " + name(v) + " form " + std::to_string(groups) +
                  " groups not joined through quads at that vertex";
    });
  }
}

}  // namespace hexdual::validation
