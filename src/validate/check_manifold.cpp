// Manifold neighbourhoods. At an edge, the quads form one cycle through the hexes (interior edge) or one fan
// whose two end quads are boundary quads. At a vertex, the hexes form one ball: joined through the interior
// quads at that vertex they are one connected set (otherwise the vertex's dual cell is not simply connected).
#include <algorithm>
#include <span>
#include <string>
#include <vector>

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

/// (vertex, hex, hex) for each corner of each interior quad: the hexes it joins around that vertex.
struct Link {
  VertexHandle vertex;
  HexHandle first;
  HexHandle second;
  auto operator<=>(const Link&) const = default;
};

std::vector<Link> interior_quad_links(const HexTopology& t) {
  std::vector<Link> links;
  for (QuadHandle q : t.quads()) {
    const auto hexes = t.quad_hexes(q);
    if (!hexes[0].is_valid() || !hexes[1].is_valid()) continue;
    for (VertexHandle v : t.quad_vertices(q)) links.push_back({v, hexes[0], hexes[1]});
  }
  std::ranges::sort(links);
  return links;
}

std::uint32_t position_in(std::span<const HexHandle> sorted, HexHandle h) {
  return static_cast<std::uint32_t>(std::ranges::lower_bound(sorted, h) - sorted.begin());
}

/// Joins the two hexes of a link in the sets over `hexes` (skipping a hex that is not there, which only a
/// face mismatch, reported by the incidence checks, can cause).
void join(UnionFind& sets, std::span<const HexHandle> hexes, const Link& link) {
  const std::uint32_t first = position_in(hexes, link.first);
  const std::uint32_t second = position_in(hexes, link.second);
  if (first < hexes.size() && second < hexes.size() && hexes[first] == link.first && hexes[second] == link.second)
    sets.unite(first, second);
}

}  // namespace

void check_edge_manifold(const HexTopology& topology, FindingSink& sink) {
  for (EdgeHandle e : topology.edges()) {
    if (topology.edge_valence(e) == 0) continue;  // dangling: reported elsewhere
    const EdgeStar star = topology.edge_star(e);
    const std::string problem = star_problem(topology, star);
    if (problem.empty()) continue;
    sink.report("non-manifold-edge", Severity::error, [&](Finding& f) {
      f.edges = {e};
      f.quads = topology.quads_at_edge(e);
      f.message = name(e) + " is not manifold: " + problem;
    });
  }
}

void check_vertex_manifold(const HexTopology& topology, const VertexHexIndex& index, FindingSink& sink) {
  const std::vector<Link> links = interior_quad_links(topology);
  UnionFind sets;
  std::size_t next_link = 0;
  for (VertexHandle v : topology.vertices()) {
    const std::span<const HexHandle> hexes = index.hexes_at(v);
    while (next_link < links.size() && links[next_link].vertex < v) ++next_link;
    sets.reset(hexes.size());
    for (; next_link < links.size() && links[next_link].vertex == v; ++next_link)
      join(sets, hexes, links[next_link]);
    if (hexes.size() < 2 || sets.num_sets() == 1) continue;
    sink.report("non-manifold-vertex", Severity::error, [&](Finding& f) {
      f.vertices = {v};
      f.hexes.assign(hexes.begin(), hexes.end());
      f.message = "the hexes at " + name(v) + " form " + std::to_string(sets.num_sets()) +
                  " groups not joined through quads at that vertex";
    });
  }
}

}  // namespace hexdual::validation
